"""Wedge-splitting test (WST) specimen on a rectangular packing (thesis 3.6, Figure 3.12; 4.4.2, Figure 4.11).

The thesis shows its geometry only in figures (ASTM-type WST), so every dimension here is a documented
choice and a keyword:

- The packing fills [0, W] x [0, H].
- **Groove**: a rectangular slot of width ``groove_width`` and depth ``groove_depth`` at the top centre;
  the particles whose centres lie in it are removed.
- **Loading groups** ("plates"), chosen by ``loading``:

  * ``"load_line"`` (default): the particles whose surface lies within ``plate_reach`` of a groove face and
    whose centre lies within ``plate_height``/2 of the load-line height ``height - load_line_depth``
    (default: the middle of the groove face). Only their horizontal velocity is prescribed; their vertical
    motion and rotation stay free, so the two arms can rotate about the crack tip as they do on the
    thesis's circular loading walls (3.6.1) or the rollers of a wedge.
  * ``"groove_face"``: the particles within ``plate_reach`` of a groove face over the whole groove depth,
    rigid (every degree of freedom prescribed). It holds the groove faces parallel, so the arms cannot
    rotate: it adds a clamping moment, tears bonds off at the lower corner of the rigid group and raises the
    peak to 1.1-4.9 x the LEFM value (docs/rupture.md). Kept for comparison.
- **Load line**: the mean height of the loading groups, y_L. Following the compact-tension formulas of
  eq 3.20-3.21 (K_I = F_h / (t sqrt(b)) g(a/b)), **b is the distance from the load line to the bottom
  face** and **the crack length a is measured from the load line**. The starter crack is the segment
  from the groove bottom down to y_L - a (all bonds crossing it are cut). It requires a > y_L - (H - groove_depth).
- **Support**: the particles within ``support_width``/2 of the centre line whose surface is within one mean
  diameter of the bottom face; their vertical motion is blocked (they move freely horizontally, 4.4.2.2).
- F_h: the horizontal force the specimen opposes to the plates, (F_x,left - F_x,right)/2 of the reactions;
  delta_h: the relative horizontal displacement of the plates (load-line opening). Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem.errors import ConfigError
from dem.specimens import cracks
from dem.state import Contacts, Particles


@dataclass
class WSTGeometry:
    """Dimensions of the WST specimen [m] (defaults: the 200 mm x 200 mm specimens of thesis 4.3.2)."""

    width: float = 0.2
    height: float = 0.2
    groove_width: float = 0.03
    groove_depth: float = 0.04
    plate_reach: float | None = None  # default: one largest particle diameter
    support_width: float = 0.008
    loading: str = "load_line"  #: "load_line" | "groove_face" (see the module docstring)
    load_line_depth: float | None = None  # [m] below the top face; default: groove_depth / 2
    plate_height: float | None = None  # [m] height of a load-line group; default: 6 mean radii

    def validate(self):
        for k in ("width", "height", "groove_width", "groove_depth", "support_width"):
            v = getattr(self, k)
            if not v > 0:
                raise ConfigError(f"wst.{k} = {v!r} m; it must be > 0")
        if not self.groove_width < 0.5 * self.width:
            raise ConfigError(f"wst.groove_width = {self.groove_width!r} m must be < half the width {self.width / 2} m")
        if self.loading not in ("load_line", "groove_face"):
            raise ConfigError(f"wst.loading = {self.loading!r}; allowed: 'load_line', 'groove_face'")
        for k in ("load_line_depth", "plate_height", "plate_reach"):
            v = getattr(self, k)
            if v is not None and not v > 0:
                raise ConfigError(f"wst.{k} = {v!r} m; it must be > 0 (or omitted for the default)")
        if self.load_line_depth is not None and not self.load_line_depth < self.groove_depth:
            raise ConfigError(f"wst.load_line_depth = {self.load_line_depth!r} m must be < the groove depth "
                              f"{self.groove_depth!r} m (the load acts on the groove faces)")
        if not self.groove_depth < 0.5 * self.height:
            raise ConfigError(f"wst.groove_depth = {self.groove_depth!r} m must be < half the height "
                              f"{self.height / 2} m")


@dataclass
class WSTSpecimen:
    particles: Particles
    contacts: Contacts
    left: np.ndarray
    right: np.ndarray
    support: np.ndarray
    load_line: float  #: y_L [m]
    b: float  #: load line to bottom face [m]
    a: float  #: initial crack length from the load line [m]
    n_cut: int
    geometry: WSTGeometry


def remove_particles(particles: Particles, contacts: Contacts, keep: np.ndarray):
    """Keep the particles flagged in ``keep`` (bool mask); renumber the contacts between kept particles."""
    new_index = -np.ones(particles.n, np.int64)
    new_index[keep] = np.arange(int(np.count_nonzero(keep)))
    p = Particles(particles.x[keep], particles.y[keep], particles.r[keep], particles.thickness, particles.rho,
                  particles.theta[keep], particles.vx[keep], particles.vy[keep], particles.omega[keep],
                  particles.material[keep])
    both = keep[contacts.i] & keep[contacts.j]
    c = contacts.take(np.nonzero(both)[0])
    c.i = new_index[c.i]
    c.j = new_index[c.j]
    return p, c


def build_wst(particles: Particles, contacts: Contacts, geometry: WSTGeometry, a_over_b: float) -> WSTSpecimen:
    """Cut the groove and the starter crack of length a = a_over_b * b into a bonded packing."""
    g = geometry
    g.validate()
    p0 = particles
    xc = 0.5 * g.width
    in_groove = (np.abs(p0.x - xc) < 0.5 * g.groove_width) & (p0.y > g.height - g.groove_depth)
    p, c = remove_particles(p0, contacts, ~in_groove)
    reach = 2.0 * float(p.r.max()) if g.plate_reach is None else g.plate_reach
    upper = p.y > g.height - g.groove_depth
    if g.loading == "load_line":
        depth = 0.5 * g.groove_depth if g.load_line_depth is None else g.load_line_depth
        half = 0.5 * (6.0 * float(p.r.mean()) if g.plate_height is None else g.plate_height)
        upper &= np.abs(p.y - (g.height - depth)) <= half
    left = np.nonzero(upper & (p.x < xc) & (xc - 0.5 * g.groove_width - (p.x + p.r) <= reach))[0]
    right = np.nonzero(upper & (p.x > xc) & ((p.x - p.r) - (xc + 0.5 * g.groove_width) <= reach))[0]
    if left.size < 2 or right.size < 2:
        raise ConfigError(f"wst: the loading groups hold {left.size} and {right.size} particles; "
                          "increase wst.plate_reach, wst.plate_height or the groove depth")
    y_l = float(0.5 * (p.y[left].mean() + p.y[right].mean()))
    b = y_l - float(np.min(p.y - p.r))
    if not 0.0 < a_over_b < 1.0:
        raise ConfigError(f"wst.a_over_b = {a_over_b!r}; allowed: 0 < a/b < 1")
    a = a_over_b * b
    groove_bottom = g.height - g.groove_depth
    if y_l - a >= groove_bottom:
        raise ConfigError(f"wst.a_over_b = {a_over_b!r} puts the crack tip (y = {y_l - a:.4g} m) above the groove "
                          f"bottom ({groove_bottom:.4g} m); the smallest a/b for this groove is "
                          f"{(y_l - groove_bottom) / b:.3f}")
    c, n_cut = cracks.cut(p, c, (xc, groove_bottom + 0.5 * g.groove_depth), (xc, y_l - a))
    bottom = float(np.min(p.y - p.r))
    support = np.nonzero((np.abs(p.x - xc) <= 0.5 * g.support_width)
                         & (p.y - p.r - bottom <= 2.0 * float(np.mean(p.r))))[0]
    if support.size == 0:
        raise ConfigError(f"wst.support_width = {g.support_width!r} m holds no particle")
    return WSTSpecimen(p, c, left, right, support, y_l, b, a, n_cut, g)
