"""Cohesive wedge-splitting and direct tension specimens, with an optional interface band (thesis 4.3.2,
4.4.1-4.4.4, Figures 4.5, 4.10, 4.11; Section 4.5, Figure 4.24).

The thesis shows these geometries only in figures; every dimension is a documented choice and a keyword
(:class:`InterfaceGeometry`). The packing fills [0, W] x [0, H], x_c = W / 2 is the crack plane.

- **Crack length a is measured from the top face** (y = H): the crack tip is at y_tip = H - a and the
  ligament, the interface length of the interface model (IM, 4.4.3), is H - a (the thesis's b = H - a).
- **Groove** (WST only): a rectangular slot ``groove_width`` x ``groove_depth`` at the top centre (the
  particles whose centres lie in it are removed). Gharbi's specimens have a semicircular groove of 56 mm
  diameter (28 mm deep) and a sawn pre-crack to a = 56-58 mm; we keep a rectangular groove of the brittle
  WST (:mod:`dem.specimens.wst`) and cut the starter crack from the groove bottom down to y_tip (all
  contacts whose line of centres crosses it are removed). ``a`` must exceed ``groove_depth``.
- **Interface band** (4.4.1, Figure 4.10): the particles whose centres lie within ``w_i`` of the crack
  plane, |x - x_c| <= w_i, and below the crack tip (y <= y_tip) are interface particles (material 1);
  **a contact takes the interface properties when both its particles are interface particles**
  (``interface_rule = "both"``), or when at least one is (``"either"``, a thicker effective band), and
  in both cases when its line of centres crosses the crack plane below the tip (no AC bridge).
  Every other contact has the asphalt-concrete (AC) properties (material 0).
- **WST loading plates** (4.4.2.2): the particles whose surface lies within ``plate_reach`` (default
  one largest diameter) of a groove face, over the groove depth, left and right; they are rigid (one
  prescribed velocity, no rotation). ``plate_contact`` says how a plate holds the specimen:
  ``"frictional"`` (default): the plate is not bonded to the specimen; it pushes on it through law (a)
  contacts (compression and Coulomb friction, the AC's k_n), like the walls of PFC that the thesis's
  "stiffness between the loading plates and the AC particles" of eq 4.15 implies, so each half can
  rotate against its plate and the interface opens like a hinge, as in the IM of 4.4.3. ``"bonded"``:
  the plate particles keep their cohesive AC bonds; the rigid, non-rotating plate then clamps the top of
  each half (docs/cohesive.md, tests/test_wst_cohesive.py): with an interface ~1e4 times softer than the AC, bonded plates keep the
  halves from rotating and the interface opens almost uniformly, like a direct tension test (at thesis
  scale the IM then fits a 3-4 x stiffer, 4-6 x stronger interface than the DEM input).
- **WST support**: the particles within ``support_width`` / 2 (8 mm wide) of x_c whose surface is
  within 2 mean radii of the bottom face; their vertical motion is blocked.
- **DTT loading** (4.5, Figure 4.24): ``dtt_grip = "mid"``: two pins, the particles of the left and
  right outer faces (surface within one largest diameter of the face) whose centres lie within
  ``pin_height`` / 2 of mid-height y = H / 2; ``"edges"``: the whole outer face bands (a uniform grip,
  used for the strength calibration). No groove; the crack (a >= 0) runs from the top face.
Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem.errors import ConfigError
from dem.specimens import cracks
from dem.specimens.wst import remove_particles
from dem.state import Contacts, Particles

INTERFACE_RULES = ("both", "either")
DTT_GRIPS = ("mid", "edges", "point")
PLATE_CONTACTS = ("frictional", "bonded")


@dataclass
class InterfaceGeometry:
    """Dimensions [m] of the cohesive WST / DTT specimen (defaults: thesis 4.4.4, W = 200, H = 220 mm,
    a = 56 mm, 2 w_i = 4 mm)."""

    width: float = 0.2
    height: float = 0.22
    crack_length: float = 0.056      #: a, from the top face [m]
    w_i: float = 0.002               #: interface half-thickness [m]; 0 = homogeneous AC specimen
    groove_width: float = 0.03
    groove_depth: float = 0.028
    support_width: float = 0.008
    plate_reach: float | None = None
    interface_rule: str = "both"
    pin_height: float = 0.004        #: DTT pins [m]
    plate_contact: str = "frictional"  #: WST plates: "frictional" (PFC walls) or "bonded" (clamp the halves)

    def validate(self, kind="wst"):
        for k in ("width", "height", "groove_width", "groove_depth", "support_width", "pin_height"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and v > 0):
                raise ConfigError(f"{kind}.{k} = {v!r} m; it must be > 0")
        if not self.w_i >= 0:
            raise ConfigError(f"{kind}.w_i = {self.w_i!r} m; the interface half-thickness must be >= 0")
        if not 2 * self.w_i < 0.5 * self.width:
            raise ConfigError(f"{kind}.w_i = {self.w_i!r} m; the band must be narrower than half the width")
        if self.plate_contact not in PLATE_CONTACTS:
            raise ConfigError(f"{kind}.plate_contact = {self.plate_contact!r}; allowed: {', '.join(PLATE_CONTACTS)}")
        if self.interface_rule not in INTERFACE_RULES:
            raise ConfigError(f"{kind}.interface_rule = {self.interface_rule!r}; allowed: {', '.join(INTERFACE_RULES)}")
        if kind == "wst":
            if not self.groove_width < 0.5 * self.width:
                raise ConfigError(f"wst.groove_width = {self.groove_width!r} m must be < half the width")
            if not self.groove_depth < self.crack_length < self.height:
                raise ConfigError(f"wst.crack_length = {self.crack_length!r} m; it must lie between the groove "
                                  f"depth {self.groove_depth!r} m and the height {self.height!r} m")
        elif not 0 <= self.crack_length < self.height:
            raise ConfigError(f"dtt.crack_length = {self.crack_length!r} m; allowed: 0 <= a < height "
                              f"{self.height!r} m")


@dataclass
class CohesiveSpecimen:
    particles: Particles          #: material 0 = AC, 1 = interface band
    pairs: tuple                  #: (ci, cj) of the contacts to bond (after groove and crack)
    interface_contact: np.ndarray  #: bool per pair: takes the interface properties
    left: np.ndarray
    right: np.ndarray
    support: np.ndarray           #: empty for the DTT
    y_tip: float                  #: crack tip height [m]
    ligament: float               #: H - a [m]
    n_cut: int
    geometry: InterfaceGeometry


def _interface_marks(p: Particles, ci, cj, g: InterfaceGeometry, y_tip):
    """(band particles, interface contacts): see the module docstring. Besides the rule, every contact
    whose line of centres crosses the crack plane x = x_c below the tip is an interface contact, so that
    the band always separates the two AC halves (with 2 w_i = 4 mm and R up to 1.25 mm, a contact can
    bridge the plane from a particle outside the band, and such AC bridges carry about 10 x the
    interface's force)."""
    xc = 0.5 * g.width
    if g.w_i <= 0:
        return np.zeros(p.n, bool), np.zeros(ci.size, bool)
    band = (np.abs(p.x - xc) <= g.w_i) & (p.y <= y_tip)
    if g.interface_rule == "both":
        coh = band[ci] & band[cj]
    else:
        coh = band[ci] | band[cj]
    crossing = ((p.x[ci] - xc) * (p.x[cj] - xc) < 0) & (np.minimum(p.y[ci], p.y[cj]) <= y_tip)
    return band, coh | crossing


def _touching_pairs(p: Particles, gap):
    from dem import detection

    return detection.candidate_pairs(p.x, p.y, p.r, gap)


def build_wst_interface(particles: Particles, geometry: InterfaceGeometry, bond_gap=None) -> CohesiveSpecimen:
    """Groove, starter crack, interface band, plates and support of the cohesive WST (thesis 4.4.2)."""
    g = geometry
    g.validate("wst")
    xc = 0.5 * g.width
    groove_bottom = g.height - g.groove_depth
    keep = ~((np.abs(particles.x - xc) < 0.5 * g.groove_width) & (particles.y > groove_bottom))
    gap = 1e-6 * float(np.mean(particles.r)) if bond_gap is None else bond_gap
    p, _ = remove_particles(particles, Contacts.empty(), keep)
    ci, cj = _touching_pairs(p, gap)
    y_tip = g.height - g.crack_length
    tmp = Contacts(ci, cj, 0, np.zeros(ci.size), np.zeros(ci.size))
    tmp, n_cut = cracks.cut(p, tmp, (xc, groove_bottom + 0.5 * g.groove_depth), (xc, y_tip))
    ci, cj = tmp.i, tmp.j
    band, coh = _interface_marks(p, ci, cj, g, y_tip)
    p.material = band.astype(np.int16)
    reach = 2.0 * float(p.r.max()) if g.plate_reach is None else g.plate_reach
    upper = p.y > groove_bottom
    left = np.nonzero(upper & (p.x < xc) & (xc - 0.5 * g.groove_width - (p.x + p.r) <= reach))[0]
    right = np.nonzero(upper & (p.x > xc) & ((p.x - p.r) - (xc + 0.5 * g.groove_width) <= reach))[0]
    if left.size < 2 or right.size < 2:
        raise ConfigError(f"wst: the loading plates hold {left.size} and {right.size} particles; increase "
                          "plate_reach or the groove depth")
    if g.plate_contact == "frictional":
        # no bond between a plate and the specimen: contact detection gives them law (a) contacts
        plate = np.zeros(p.n, bool)
        plate[left] = True
        plate[right] = True
        keep = ~(plate[ci] ^ plate[cj])
        ci, cj, coh = ci[keep], cj[keep], coh[keep]
    bottom = float(np.min(p.y - p.r))
    support = np.nonzero((np.abs(p.x - xc) <= 0.5 * g.support_width)
                         & (p.y - p.r - bottom <= 2.0 * float(np.mean(p.r))))[0]
    if support.size == 0:
        raise ConfigError(f"wst.support_width = {g.support_width!r} m holds no particle")
    return CohesiveSpecimen(p, (ci, cj), coh, left, right, support, y_tip, y_tip - bottom, n_cut, g)


def build_dtt(particles: Particles, geometry: InterfaceGeometry, grip="mid", bond_gap=None) -> CohesiveSpecimen:
    """Direct tension test specimen (thesis 4.5, Figure 4.24): interface band from the crack tip to the
    bottom, a crack of length a from the top face, loading pins at mid-height (or whole-face grips).

    grip: ``mid``, the face particles within pin_height/2 of mid-height (a pin of several particles, which
    translate as one and can resist a couple); ``point``, on each face the one face particle nearest to
    mid-height (its own rotation free: a hinge that passes a force and no couple); ``edges``, the whole
    faces (the strength calibration's grips)."""
    g = geometry
    g.validate("dtt")
    if grip not in DTT_GRIPS:
        raise ConfigError(f"dtt.grip = {grip!r}; allowed: {', '.join(DTT_GRIPS)}")
    p = particles.copy()
    xc = 0.5 * g.width
    gap = 1e-6 * float(np.mean(p.r)) if bond_gap is None else bond_gap
    ci, cj = _touching_pairs(p, gap)
    y_top = float(np.max(p.y + p.r))
    y_tip = y_top - g.crack_length
    n_cut = 0
    if g.crack_length > 0:
        tmp = Contacts(ci, cj, 0, np.zeros(ci.size), np.zeros(ci.size))
        tmp, n_cut = cracks.cut(p, tmp, (xc, y_top + p.r.max()), (xc, y_tip))
        ci, cj = tmp.i, tmp.j
    band, coh = _interface_marks(p, ci, cj, g, y_tip)
    p.material = band.astype(np.int16)
    reach = 2.0 * float(p.r.max())
    x_min, x_max = float(np.min(p.x - p.r)), float(np.max(p.x + p.r))
    left_face = p.x - p.r - x_min <= reach
    right_face = x_max - (p.x + p.r) <= reach
    if grip == "mid":
        mid = np.abs(p.y - 0.5 * g.height) <= 0.5 * g.pin_height
        left_face &= mid
        right_face &= mid
    left, right = np.nonzero(left_face)[0], np.nonzero(right_face)[0]
    if grip == "point":  # nearest to mid-height, then to the face (deterministic: index order breaks ties)
        def nearest(idx, depth):
            key = np.lexsort((depth[idx], np.abs(p.y[idx] - 0.5 * g.height)))
            return idx[key[:1]]
        left = nearest(left, p.x - p.r - x_min)
        right = nearest(right, x_max - (p.x + p.r))
    if left.size < 1 or right.size < 1:
        raise ConfigError(f"dtt.pin_height = {g.pin_height!r} m holds no particle on a face")
    bottom = float(np.min(p.y - p.r))
    return CohesiveSpecimen(p, (ci, cj), coh, left, right, np.zeros(0, np.int64), y_tip, y_tip - bottom, n_cut, g)
