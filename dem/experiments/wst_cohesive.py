"""Cohesive wedge-splitting test with the vertical servo of eq 4.15, and the direct tension test (thesis
4.3.2, 4.4.2.2, 4.5). Contacts follow the bilinear cohesive law (:mod:`dem.laws.cohesive`).

WST boundary conditions (4.4.2.2): the two loading plates (rigid particle groups, rotation held unless
``plate_rotation`` is "free") open at +-v_h / 2 horizontally (relative rate v_h); their common vertical
velocity is set by the servo of eq 4.15,

    v_v = eta (F_v - F_h tan(phi / 2)) / (k_n dt_s),    phi = 14 deg (the wedge angle), eta = 0.5,

so that F_v / F_h stays at tan 7 deg = 0.1228. F_h = (F_x,left - F_x,right) / 2 is the horizontal force the
specimen opposes to the plates, F_v = (F_y,left + F_y,right) / 2 the upward force of the specimen on the
plates (the wedge pushes the specimen down). Choices (the thesis is silent):

- k_n, "the stiffness between the loading plates and the AC particles": ``servo_k = "active"``
  (default) is the plate's current vertical stiffness on the specimen, the sum over its load-carrying
  contacts (bonded ones, law (a) ones in compression) of kn n_y^2 + ks n_x^2, recomputed at every servo
  update: the gain of PFC's wall servo (average contact stiffness x the number of contacts on the wall
  now), which the thesis's PFC walls used. With eta = 0.5 each update then removes about half the force
  error whatever the number of contacts. Measured at thesis scale with unbonded (``frictional``) plates,
  the default of :mod:`dem.specimens.wst_interface` (docs/cohesive.md): F_v/F_h in 0.075-0.129 over the
  whole interface WST at 10 mm/s (0.104-0.129 after half the peak) and in 0.095-0.127 over the whole AC
  WST at 5 mm/s. The alternatives, fixed at the start: ``"contact"``, the mean kn of one plate contact
  (the thesis's words taken literally): with many contacts on the plate, eta x N > 2, it oscillates
  (measured -0.55 to 0.64 over the interface WST, -0.50 to 0.72 over the AC WST; it holds only after the
  peak, when the rotating halves leave few contacts on the plates); ``"sum"``, the sum of kn over all
  the plate's initial contacts (what the campaigns with bonded plates used): it never overshoots but
  lags, by about v_needed k_n dt / eta, and with frictional plates, whose contacts open as the halves
  rotate, F_v/F_h fell to -0.01 after the peak.
- The servo is updated every ``servo_every`` steps; dt_s in eq 4.15 is that interval (servo_every x dt).
- ``plate_rotation``: ``"held"`` (default) translates each plate as a rigid column with its rotation
  held, like the thesis's PFC walls ("the loading is entirely controlled by imposed velocities"); such a
  plate resists the rotation of its half with a couple of its contact forces (docs/cohesive.md, "The IM's
  assumptions one at a time"). ``"free"`` makes each plate a hinge at its pivot, the centroid of its
  particles: the pivot translates as a held plate does (ramp, servo of eq 4.15) and the plate turns
  about it, rigidly, by the angle that cancels the moment of the specimen's forces about the pivot, by
  a servo of the form of eq 4.15, omega = eta M / (k_rot dt_s), k_rot the plate's current rotational
  contact stiffness about the pivot. The plate then passes a force through its pivot and no couple, as
  the IM's point load (eq 4.20-4.22). Not in the thesis: a diagnostic of the lever of the plates.
- The support (8 mm wide, bottom centre) blocks vertical motion only.
- The opening velocity ramps linearly from 0 to v_h over ``ramp_steps`` steps, or until the opening
  reaches ``ramp_opening`` [m] when that is given: rigid plates started at v_h hit the stiff AC with an
  impact force rho c v_h A (measured: 4.8 kN at 50 mm/s on a 60 mm specimen, above the interface's
  peak); then setting the halves (mass M) in motion over a ramp of opening d costs about M v_h^2 / (2 d)
  (measured: about 1 kN at 20 mm/s with a 2,000-step ramp on the 200 x 220 mm specimen).

The run stops (``CohesiveResult.stop_reason``) when F_h has fallen below ``stop_fraction`` x F_h,max
after the peak and after some contact has ruptured (``"force"``: complete rupture), when delta_h
reaches ``stop_opening_factor`` x the opening at the largest F_h so far, after some contact has
ruptured and, if ``window_force_fraction`` is given, once F_h has fallen to that fraction of F_h,max
(``"opening"``: a window of the softening branch), or when delta_h reaches ``delta_max``
(``"delta_max"``). The force condition makes every window hold the softening branch down to that
fraction of the peak: a window that ends higher leaves the IM's G_i undetermined (docs/cohesive.md). The opening rule is for WSTs whose halves rotate (frictional plates): the
interface then opens like a hinge and its last contacts, near the pivot, open about theta x their
distance to it, so complete separation of a ductile interface needs openings of many mm (4.4.4 interface, G_c / sigma = 0.39 mm per contact: delta_h of
order 0.39 mm x H / R); F_h decays slowly instead of dropping below a few percent.

DTT (4.5): the two pins (or face grips) open at +-v_h / 2 horizontally; their vertical motion is held,
each of their particles' own rotation is free. A pin of several particles translates as one, so it can
resist a couple of a few mm lever: it is not a hinge (docs/cohesive.md, Specimens). Units: SI.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from dem.analysis.crack_plane import plane_force_profile
from dem.errors import ConfigError
from dem.laws import COHESIVE, LINEAR
from dem.laws.cohesive import DEFAULT_ENERGY_WIDTH, DISSIPATED, U_C, energy_width_factor
from dem.laws.registry import energy_slot
from dem.solver import kernels
from dem.solver.explicit import ContactMaterial, Simulation
from dem.specimens.wst_interface import CohesiveSpecimen
from dem.state import Contacts

WEDGE_HALF_ANGLE = math.radians(7.0)  #: eq 4.15: tan(14 deg / 2)


@dataclass
class CohesiveMaterial:
    """Contact parameters of the cohesive law: E_cmod [Pa], k_ratio [-], sigma_n, sigma_s [Pa] (eq 4.11),
    G_c [N/m] (eq 4.13), mu [-] (friction after rupture)."""

    e_cmod: float
    k_ratio: float
    sigma_n: float
    sigma_s: float
    g_c: float
    mu: float = 0.5

    def validate(self, name="material"):
        for k in ("e_cmod", "k_ratio", "sigma_n", "sigma_s", "g_c"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and v > 0 and math.isfinite(v)):
                raise ConfigError(f"{name}.{k} = {v!r}; it must be a finite number > 0")
        if not self.mu >= 0:
            raise ConfigError(f"{name}.mu = {self.mu!r}; it must be >= 0")


def cohesive_contacts(p, ci, cj, interface, ac: CohesiveMaterial, itf: CohesiveMaterial | None,
                      energy_width=DEFAULT_ENERGY_WIDTH) -> Contacts:
    """Cohesive contacts (law COHESIVE) for the pairs: kn, ks by eq 3.5, fn_max, fs_max by eq 4.11,
    U_c = G_c c t min(R_i, R_j) (eq 4.13; c = 1 for ``energy_width`` "radius", 2 for "diameter":
    :mod:`dem.laws.cohesive`) in param[:, U_C], delta_s = param[:, DELTA_S] = 0 (no shear displacement yet)."""
    width = energy_width_factor(energy_width)
    m = ci.size
    mats = [ac, itf if itf is not None else ac]
    sel = np.asarray(interface, bool).astype(np.int64)

    def pick(k):
        return np.array([getattr(mats[0], k), getattr(mats[1], k)])[sel]

    r_min = np.minimum(p.r[ci], p.r[cj])
    kn = pick("e_cmod") * p.thickness * 2.0 * r_min / (p.r[ci] + p.r[cj])
    area = 2.0 * p.thickness * r_min
    c = Contacts(ci, cj, COHESIVE, kn, kn / pick("k_ratio"), fn_max=pick("sigma_n") * area,
                 fs_max=pick("sigma_s") * area, mu=pick("mu"), material=sel.astype(np.int16))
    c.param[:, U_C] = pick("g_c") * width * p.thickness * r_min
    return c


@dataclass
class CohesiveResult:
    step: np.ndarray
    delta_h: np.ndarray   #: relative horizontal displacement of the loading groups [m]
    force_h: np.ndarray   #: F_h [N]
    force_v: np.ndarray   #: F_v [N] (WST: the servo-controlled vertical force; DTT: 0)
    uy_plates: np.ndarray  #: mean vertical displacement of the loading groups [m]
    f_max: float
    n_particles: int
    n_contacts: int
    n_interface_contacts: int
    n_cut: int
    n_ruptured: int
    dt: float
    n_steps: int
    wall_s: float
    k_servo: float = 0.0  #: the fixed gain of eq 4.15 [N/m] (servo_k "active": its fallback, one contact's k_n)
    stop_reason: str = ""  #: "force" (F_h < stop_fraction F_max), "opening" (stop_opening_factor) or "delta_max"
    breaks: dict = field(default_factory=dict)
    particles: object = None
    y_load: np.ndarray | None = None  #: per record, height of the plates' F_h resultant (load_height) [m]
    m_support: np.ndarray | None = None  #: per record, the support's resisting moment (support_moment) [N m]
    plane_force: np.ndarray | None = None  #: (records, profile_bins): force across the crack plane per bin [N]
    plane_count: np.ndarray | None = None  #: (records, profile_bins): contacts crossing it per bin
    plane_edges: np.ndarray | None = None  #: profile_bins + 1 bin edges, height above the bottom face [m]
    force_v_plates: np.ndarray | None = None  #: (records, 2): F_v of the left and the right plate [N] (wst)
    plate_rotation: str = "held"  #: "held" or "free" (the plates' rotation, module docstring)
    plate_theta: np.ndarray | None = None  #: (records, 2): rotation of each plate [rad, counter-clockwise] (wst)
    #: (records, 2): moment [N m, counter-clockwise] of the specimen's forces on each plate about its pivot
    #: (wst; held plates: their couple about their centroid, which their held rotation carries)
    plate_moment: np.ndarray | None = None
    pivot: np.ndarray | None = None  #: (records, 2, 2): (x, y) of each plate's pivot, its centroid [m] (wst)
    #: (records, 2): energy [J] the cohesive contacts have dissipated by damage since the run's start, AC
    #: (material 0 and the plates') and interface (material 1): the solver's exact account, summed step by
    #: step in the force loop (dem.laws.cohesive.damage_dissipation; any path, mixed-mode included)
    fracture_energy: np.ndarray | None = None
    #: per record: elastic energy of the contact springs (secant springs of damaged contacts) plus the
    #: kinetic energy [J]
    stored_energy: np.ndarray | None = None
    #: friction coefficient of the contacts between the loading plates and the specimen (wst: plate_mu, or
    #: the AC's mu when plate_mu is None; dtt: nan, its pins are bonded)
    plate_mu: float = math.nan
    #: the solver's exact accounts over the run [J] (dem.solver.kernels.E_*): the work of every driven
    #: degree of freedom on the specimen (summed step by step; the plates', the support does none), what
    #: local damping, friction (Coulomb slip and the shear springs of contacts that open: the ruptured
    #: contacts, the plates') and the contact dashpots dissipated
    boundary_work: float = math.nan
    damping_energy: float = math.nan
    friction_energy: float = math.nan
    dashpot_energy: float = math.nan
    #: (2,) AC, interface: of fracture_energy at the end, the part dissipated by the contacts that still hold
    #: (D < 1, diffuse damage) [J]; the rest was dissipated by the contacts that ruptured
    fracture_holding: np.ndarray | None = None
    #: (2,) AC, interface: sum of U_c (eq 4.13) over the contacts that ruptured [J], what they would have
    #: dissipated had each followed the envelope of one mode (Figure C.1)
    u_c_ruptured: np.ndarray | None = None
    #: saved states (dem.states.States): the peak of F_h, the end and every save_states_every-th record
    states: object = None


def _series(sim):
    h = sim.history
    fh = 0.5 * (np.asarray(h["left.fx"]) - np.asarray(h["right.fx"]))
    fv_plates = np.column_stack([np.asarray(h["left.fy"], float), np.asarray(h["right.fy"], float)])
    fv = 0.5 * (fv_plates[:, 0] + fv_plates[:, 1])
    dh = np.asarray(h["right.ux"]) - np.asarray(h["left.ux"])
    uy = 0.5 * (np.asarray(h["left.uy"]) + np.asarray(h["right.uy"]))
    return np.asarray(h["step"]), dh, fh, fv, fv_plates, uy


SERVO_K = ("contact", "sum", "active")


def _plate_stiffness(sim, inside, mode="contact"):
    """Mean (mode "contact") or sum (mode "sum") of kn over the contacts between the plate ``inside``
    (bool per particle) and the other particles [N/m]."""
    c = sim.c
    cross = inside[c.i] ^ inside[c.j]
    if not cross.any():
        raise ConfigError("wst: a loading plate has no contact with the specimen")
    return float(np.mean(c.kn[cross]) if mode == "contact" else np.sum(c.kn[cross]))


@njit(cache=True)
def _plates_vertical_stiffness_kernel(plate, ci, cj, law, kn, ks, fn, x, y, linear):
    """Both plates in one pass: ``plate`` is 0 (specimen), 1 (left) or 2 (right) per particle; returns
    (k_left, k_right): for each plate the sum over its load-carrying contacts with the other particles in
    contact order (:func:`_plate_vertical_stiffness`)."""
    s1 = 0.0
    s2 = 0.0
    for c in range(ci.size):
        a = plate[ci[c]]
        b = plate[cj[c]]
        if a != b and (law[c] != linear or fn[c] < 0.0):
            dx = x[cj[c]] - x[ci[c]]
            dy = y[cj[c]] - y[ci[c]]
            k = (kn[c] * dy * dy + ks[c] * dx * dx) / (dx * dx + dy * dy)
            if a == 1 or b == 1:
                s1 += k
            if a == 2 or b == 2:
                s2 += k
    return s1, s2


@njit(cache=True)
def _servo_chunk_kernel(n_steps, step0, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks, energy,
                        servo):
    """:func:`dem.solver.kernels.run_chunk` with the held plates' ramp and servo of eq 4.15 after every
    step whose number from ``run_start`` is a multiple of ``servo_every``: the same operations, in the
    same order, as the Python servo of :func:`run_cohesive` (``servo_in_kernel=False``), which is its
    reference (bit-identical runs, tests/test_wst_cohesive.py). The argument groups are those of run_chunk;
    ``servo`` is the tuple (left, right, plate, linear, run_start, servo_every, ramp, ramped, v_h, eta,
    tan_w, dt_servo, k_fixed, active). ``left``, ``right``: the plates' particles; ``plate``: 0 / 1 / 2 per
    particle; ``ramped``: int64[1], 1 once the opening ramp (``ramp`` steps) is done; ``active``: the gain
    is the plates' current vertical stiffness (:func:`_plates_vertical_stiffness_kernel`, ``k_fixed`` where
    it is 0), else ``k_fixed``.
    Returns (steps done, rebuild) as run_chunk."""
    left, right, plate, linear, run_start, servo_every, ramp, ramped, v_h, eta, tan_w, dt_servo, k_fixed, active = servo
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, damage, material, param = contacts
    buf, plain = kernels.step_buffers(particles)  # the plates' dof_mode stays VELOCITY
    for s in range(n_steps):
        moved = kernels.one_step(step0 + s, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks,
                                 energy, buf, plain)
        step = step0 + s + 1
        if (step - run_start) % servo_every == 0:
            if ramped[0] == 0:  # opening velocity ramped up from 0 (no impact of the rigid plates)
                frac = min(1.0, (step - run_start) / ramp)
                kernels.set_dof(left, 0, kernels.VELOCITY, -0.5 * v_h * frac, dof_mode, dof_value, vx)
                kernels.set_dof(right, 0, kernels.VELOCITY, 0.5 * v_h * frac, dof_mode, dof_value, vx)
                if frac >= 1.0:
                    ramped[0] = 1
            fxl, fyl, _ = kernels.group_sum(force, left)
            fxr, fyr, _ = kernels.group_sum(force, right)
            fh = 0.5 * (fxl - fxr)
            fv = 0.5 * (fyl + fyr)
            k = k_fixed
            if active:  # the plates' current vertical stiffness (k_fixed if they touch nothing)
                kl, kr = _plates_vertical_stiffness_kernel(plate, ci, cj, law, kn, ks, fn, x, y, linear)
                k = 0.5 * (kl + kr)
                if not k > 0:
                    k = k_fixed
            vv = eta * (fv - fh * tan_w) / (k * dt_servo)  # eq 4.15
            kernels.set_dof(left, 1, kernels.VELOCITY, vv, dof_mode, dof_value, vy)
            kernels.set_dof(right, 1, kernels.VELOCITY, vv, dof_mode, dof_value, vy)
        if moved:
            return s + 1, True
    return n_steps, False


def _plate_vertical_stiffness(sim, inside):
    """Vertical stiffness of the plate ``inside`` (bool per particle) on the specimen now [N/m]: the sum
    over its load-carrying contacts with the other particles (bonded ones, and law (a) ones in
    compression) of kn n_y^2 + ks n_x^2, n the contact normal; 0 when the plate touches nothing.
    One compiled pass over the contacts (the servo asks at every step); the NumPy form
    :func:`_plate_vertical_stiffness_reference` is the reference of the tests."""
    c, p = sim.c, sim.p
    plate = np.asarray(inside, bool).astype(np.int8)  # the plate as "left" of the two-plate pass
    return float(_plates_vertical_stiffness_kernel(plate, c.i, c.j, c.law, c.kn, c.ks, c.fn, p.x, p.y,
                                                   np.int8(LINEAR))[0])


def _plate_vertical_stiffness_reference(sim, inside):
    """:func:`_plate_vertical_stiffness` in NumPy."""
    c, p = sim.c, sim.p
    on = (inside[c.i] ^ inside[c.j]) & ((c.law != LINEAR) | (c.fn < 0))
    if not on.any():
        return 0.0
    i, j = c.i[on], c.j[on]
    dx, dy = p.x[j] - p.x[i], p.y[j] - p.y[i]
    d2 = dx * dx + dy * dy
    return float(np.sum((c.kn[on] * dy * dy + c.ks[on] * dx * dx) / d2))


PLATE_ROTATIONS = ("held", "free")
#: friction coefficient between the WST's loading plates and the specimen: 0, the thesis's PFC walls (it gives
#: them no friction, and PFC's linear wall contact has fric = 0 unless set); docs/cohesive.md
DEFAULT_PLATE_MU = 0.0


@njit(cache=True)
def _plates_rotational_stiffness_kernel(plate, px, py, ci, cj, law, kn, ks, fn, x, y, r, linear):
    """(k_left, k_right): for each plate (``plate`` 1 or 2 per particle, 0 the specimen) the rotational
    stiffness about its pivot (px[k - 1], py[k - 1]) of its load-carrying contacts with the other particles
    (bonded ones, law (a) ones in compression), sum of kn (n . u)^2 + ks (s . u)^2 with u = e_z x (c - P),
    the velocity per unit rotation rate of the plate's material point at the contact point c (on the line of
    centres, r_i / (r_i + r_j) of the way from particle i), n the normal, s the tangent [N m / rad]."""
    k1 = 0.0
    k2 = 0.0
    for c in range(ci.size):
        i = ci[c]
        j = cj[c]
        a = plate[i]
        b = plate[j]
        if a != b and (law[c] != linear or fn[c] < 0.0):
            dx = x[j] - x[i]
            dy = y[j] - y[i]
            d = math.sqrt(dx * dx + dy * dy)
            nx = dx / d
            ny = dy / d
            f = r[i] / (r[i] + r[j])
            cx = x[i] + f * dx
            cy = y[i] + f * dy
            for k in (a, b):
                if k == 0:
                    continue
                ux = -(cy - py[k - 1])
                uy = cx - px[k - 1]
                un = ux * nx + uy * ny
                us = -ux * ny + uy * nx
                kr = kn[c] * un * un + ks[c] * us * us
                if k == 1:
                    k1 += kr
                else:
                    k2 += kr
    return k1, k2


def plate_moment(sim, idx, px, py) -> float:
    """Moment [N m, counter-clockwise] about (px, py) of the forces and moments the other particles put on
    the particles ``idx`` (the forces of the last step; the contacts among them cancel)."""
    f = sim.force[idx]
    return float(np.sum((sim.p.x[idx] - px) * f[:, 1] - (sim.p.y[idx] - py) * f[:, 0]) + np.sum(f[:, 2]))


def check_window(stop_fraction, stop_opening_factor, window_force_fraction) -> None:
    """ConfigError where the window of the softening branch (module docstring: the ``"opening"`` stop) is not
    well posed: stop_opening_factor > 1 or None; window_force_fraction in (stop_fraction, 1), with an opening
    factor, or None."""
    if stop_opening_factor is not None and not (stop_opening_factor > 1 and math.isfinite(stop_opening_factor)):
        raise ConfigError(f"stop_opening_factor = {stop_opening_factor!r}; allowed: a number > 1 (or none)")
    if window_force_fraction is not None:
        if not 0 < window_force_fraction < 1:
            raise ConfigError(f"window_force_fraction = {window_force_fraction!r}; allowed: 0 < f < 1 (or none)")
        if stop_opening_factor is None:
            raise ConfigError("window_force_fraction is a condition of the opening rule; give stop_opening_factor too")
        if not window_force_fraction > stop_fraction:
            raise ConfigError(f"window_force_fraction = {window_force_fraction!r} must be > stop_fraction = "
                              f"{stop_fraction!r} (the force rule would end the run first)")


def run_cohesive(spec: CohesiveSpecimen, ac: CohesiveMaterial, itf: CohesiveMaterial | None, *, test="wst",
                 v_h=1e-3, eta=0.5, servo=True, servo_every=1, servo_k="active", ramp_steps=2000, ramp_opening=None,
                 alpha=0.7, beta_visc=0.0, record_every=200, stop_fraction=0.02,
                 stop_opening_factor=None, window_force_fraction=None, delta_max=None, max_steps=20_000_000,
                 progress=None, energy_width=DEFAULT_ENERGY_WIDTH, profile_bins=0, plate_rotation="held",
                 plate_mu=DEFAULT_PLATE_MU, servo_in_kernel=True, save_states_every=None,
                 wedge_half_angle=WEDGE_HALF_ANGLE) -> CohesiveResult:
    """Open a cohesive WST (servo of eq 4.15) or DTT specimen at v_h [m/s] until rupture, or until delta_h
    reaches ``stop_opening_factor`` (> 1, None: off) x the opening at the largest F_h so far and F_h is at
    most ``window_force_fraction`` (0 < f < 1; None: no force condition) x F_h,max, or ``delta_max`` [m]
    (module docstring). ``energy_width``: the section of eq 4.13 (:mod:`dem.laws.cohesive`).
    ``profile_bins`` > 0: at every record, the horizontal force carried across the crack plane x = W/2 in
    that many equal bins of height from the bottom face to the crack tip
    (:func:`dem.analysis.crack_plane.plane_force_profile`); 0: not recorded. ``alpha``: local damping;
    ``beta_visc``: critical damping ratio of the contact dashpots (thesis eq 3.1-3.2: 0.003; 0: none).
    ``plate_rotation``: "held" (the thesis's walls) or "free" (hinged plates, WST only; module docstring).
    ``plate_mu``: friction coefficient of the contacts between the WST's loading plates and the specimen
    (default :data:`DEFAULT_PLATE_MU`; None: the AC's mu. A number gives the plate particles material id 2,
    whose contact material differs from the AC's only in mu. Ignored by the DTT, whose pins are bonded).
    ``servo_in_kernel``: held plates under the servo run their ramp and eq 4.15 compiled inside each chunk
    of steps (``_servo_chunk_kernel``); False runs them in Python after every step, the reference that the
    tests compare with (bit-identical and slower).
    ``save_states_every``: records between saved states (:mod:`dem.states`) besides the peak of F_h and
    the end; None: those two. ``wedge_half_angle`` [rad]: phi / 2 of eq 4.15, the ratio F_v / F_h =
    tan(phi / 2) the servo keeps (WST only)."""
    from dem.states import StateRecorder, check_every

    check_every(save_states_every)
    if test not in ("wst", "dtt"):
        raise ConfigError(f"test = {test!r}; allowed: wst, dtt")
    if not (v_h > 0 and math.isfinite(v_h)):
        raise ConfigError(f"v_h = {v_h!r} m/s; the opening rate must be > 0")
    if not 0 < stop_fraction < 1:
        raise ConfigError(f"stop_fraction = {stop_fraction!r}; allowed: 0 < stop_fraction < 1")
    if not eta > 0:
        raise ConfigError(f"eta = {eta!r}; the servo factor of eq 4.15 must be > 0")
    if int(ramp_steps) < 0:
        raise ConfigError(f"ramp_steps = {ramp_steps!r}; it must be an integer >= 0")
    check_window(stop_fraction, stop_opening_factor, window_force_fraction)
    if plate_mu is not None and not (plate_mu >= 0 and math.isfinite(plate_mu)):
        raise ConfigError(f"plate_mu = {plate_mu!r}; the plates' friction coefficient must be a number >= 0")
    if plate_rotation not in PLATE_ROTATIONS:
        raise ConfigError(f"plate_rotation = {plate_rotation!r}; allowed: {', '.join(PLATE_ROTATIONS)}")
    if plate_rotation == "free" and test != "wst":
        raise ConfigError(f"plate_rotation = 'free' is for the WST's plates; test = {test!r} (the DTT's point "
                          "grip is the hinge there)")
    if servo_k not in SERVO_K:
        raise ConfigError(f"servo_k = {servo_k!r}; allowed: {', '.join(SERVO_K)}")
    if int(servo_every) < 1:
        raise ConfigError(f"servo_every = {servo_every!r}; it must be an integer >= 1")
    if not (isinstance(profile_bins, (int, np.integer)) and profile_bins >= 0):
        raise ConfigError(f"profile_bins = {profile_bins!r}; allowed: an integer >= 0 (0: no profile)")
    ac.validate("ac")
    if itf is not None:
        itf.validate("interface")
    p = spec.particles.copy()  # the run moves its own copy: the specimen can be run again from its start
    ci, cj = spec.pairs
    contacts = cohesive_contacts(p, ci, cj, spec.interface_contact, ac, itf, energy_width)
    mats = [ContactMaterial(ac.e_cmod, ac.k_ratio, ac.mu)]
    if itf is not None:
        mats.append(ContactMaterial(itf.e_cmod, itf.k_ratio, itf.mu))
    else:
        mats.append(mats[0])
    if test == "wst" and plate_mu is not None:  # detection gives a pair the larger material id: plate contacts
        mats.append(ContactMaterial(ac.e_cmod, ac.k_ratio, float(plate_mu)))
        p.material[spec.left] = 2
        p.material[spec.right] = 2
    sim = Simulation(p, contacts, materials=mats, alpha=alpha, beta_visc=beta_visc, record_every=record_every,
                     progress=progress)
    sim.add_group("left", spec.left)
    sim.add_group("right", spec.right)
    if test == "wst":
        sim.add_group("support", spec.support)
        sim.fix("support", x=False, y=True, rotation=False)
        sim.set_velocity("left", vx=0.0, vy=0.0, omega=0.0)
        sim.set_velocity("right", vx=0.0, vy=0.0, omega=0.0)
        plates = []
        for g in (spec.left, spec.right):
            inside = np.zeros(sim.p.n, bool)
            inside[g] = True
            plates.append(inside)
        plate_id = plates[0].astype(np.int8) + 2 * plates[1].astype(np.int8)  # 0 specimen, 1 left, 2 right
        fixed = "contact" if servo_k == "active" else servo_k  # "active": one contact's k_n is the fallback
        k_servo = 0.5 * (_plate_stiffness(sim, plates[0], fixed) + _plate_stiffness(sim, plates[1], fixed))
    else:
        for name in ("left", "right"):
            idx = sim.groups[name].index
            sim.dof_mode[idx, 2] = 0  # rotations free (FREE)
        sim.set_velocity("left", vx=0.0, vy=0.0)
        sim.set_velocity("right", vx=0.0, vy=0.0)
        k_servo = 0.0
    free = test == "wst" and plate_rotation == "free"
    plate_idx = [sim.groups[name].index for name in ("left", "right")]
    # hinged plates (free): pivot (x, y) of each plate, its particles' offsets from it at the start, the
    # plate's rotation and the translation velocity of its pivot (ramp and servo of eq 4.15)
    pivot = np.array([[p.x[i].mean(), p.y[i].mean()] for i in plate_idx])
    offsets = [(p.x[i] - pivot[k, 0], p.y[i] - pivot[k, 1]) for k, i in enumerate(plate_idx)]
    theta = np.zeros(2)
    plate_vel = np.zeros((2, 2))
    moment_now = np.zeros(2)
    if delta_max is None:
        delta_max = 0.05 * spec.ligament
    if not 0 < wedge_half_angle < 0.5 * math.pi:
        raise ConfigError(f"wedge_half_angle = {wedge_half_angle!r} rad; allowed: 0 < phi / 2 < pi / 2")
    tan_w = math.tan(wedge_half_angle)
    dt_servo = int(servo_every) * sim.dt
    n_coh0 = contacts.m
    # U_c and material of every initial cohesive pair (a ruptured contact turns law (a), and detection drops it
    # once its particles part): for the ruptured contacts' U_c at the end
    u_c_of = {(int(a), int(b)): (float(u), int(mt)) for a, b, u, mt in
              zip(contacts.i, contacts.j, contacts.param[:, U_C], contacts.material)}

    state = {"fmax": 0.0, "d_at_fmax": 0.0, "ramped": False, "reason": ""}
    y_bottom = float(np.min(p.y - p.r))
    y_load = []  # per record: height of the plates' F_h resultant above the bottom face [m] (wst)
    m_support = []  # per record: moment of the support's vertical reactions about the crack plane's foot [N m]
    x_plane = 0.5 * spec.geometry.width  # the crack plane of the specimen (dem.specimens.wst_interface)
    plane_force, plane_count = [], []  # per record (profile_bins > 0)
    rec_theta, rec_moment, rec_pivot = [], [], []  # per record (wst): the plates' rotation, moment, pivot
    # the fracture-energy record: the solver's exact accounts of the cohesive contacts' damage (AC,
    # interface), from the start of this run
    e_start = sim.energy.copy()
    rec_fracture = []
    rec_stored = []  # per record: elastic energy of the contact springs plus kinetic energy [J]
    states = StateRecorder(sim, save_states_every)

    def record_extras(s, n_records):
        """Extend the per-record extras to n_records entries with the current state: y_load and m_support
        (wst), the crack plane's force profile (profile_bins > 0), the energy account."""
        if test == "wst" and n_records > len(y_load):
            k = n_records - len(y_load)
            y_load.extend([load_height(s, ("left", "right"), y_bottom)] * k)
            m_support.extend([support_moment(s, "support", x_plane)] * k)
        if profile_bins and n_records > len(plane_force):
            k = n_records - len(plane_force)
            c = s.c
            f, n = plane_force_profile(c.i, c.j, c.fn, c.fs, s.p.x, s.p.y, x_plane, y_bottom, spec.y_tip,
                                       int(profile_bins))
            plane_force.extend([f] * k)
            plane_count.extend([n] * k)
        if n_records > len(rec_fracture):
            k = n_records - len(rec_fracture)
            e = s.energy - e_start
            rec_fracture.extend([np.array([e[energy_slot(COHESIVE, 0)], e[energy_slot(COHESIVE, 1)]])] * k)
            rec_stored.extend([s.strain_energy() + s.kinetic_energy()] * k)
        if test == "wst" and n_records > len(rec_theta):
            k = n_records - len(rec_theta)
            if not free:  # held plates: the pivot is the centroid, the moment about it the plate's couple
                for q, idx in enumerate(plate_idx):
                    pivot[q] = s.p.x[idx].mean(), s.p.y[idx].mean()
                    moment_now[q] = plate_moment(s, idx, pivot[q, 0], pivot[q, 1])
            rec_theta.extend([theta.copy()] * k)
            rec_moment.extend([moment_now.copy()] * k)
            rec_pivot.extend([pivot.copy()] * k)

    def turn_plates(s):
        """Hinged plates: the rotation servo (omega = eta M / (k_rot dt_s)) and the rigid motion of each
        plate over the next dt_s, as the per-particle velocities that take its particles exactly to their
        rigid positions (no drift of the plate's shape)."""
        c = s.c
        k_rot = _plates_rotational_stiffness_kernel(plate_id, pivot[:, 0].copy(), pivot[:, 1].copy(), c.i, c.j,
                                                    c.law, c.kn, c.ks, c.fn, s.p.x, s.p.y, s.p.r, np.int8(LINEAR))
        for k, idx in enumerate(plate_idx):
            m = plate_moment(s, idx, pivot[k, 0], pivot[k, 1])
            moment_now[k] = m
            w = eta * m / (k_rot[k] * dt_servo) if k_rot[k] > 0 else 0.0
            theta[k] += w * dt_servo
            pivot[k] += plate_vel[k] * dt_servo
            cs, sn = math.cos(theta[k]), math.sin(theta[k])
            rx, ry = offsets[k]
            vx = (pivot[k, 0] + cs * rx - sn * ry - s.p.x[idx]) / dt_servo
            vy = (pivot[k, 1] + sn * rx + cs * ry - s.p.y[idx]) / dt_servo
            s.dof_value[idx, 0] = vx
            s.p.vx[idx] = vx
            s.dof_value[idx, 1] = vy
            s.p.vy[idx] = vy
            s.dof_value[idx, 2] = w
            s.p.omega[idx] = w
    step0 = sim.step
    ramp = max(int(ramp_steps), 1)
    if ramp_opening is not None:  # the ramp ends when the opening reaches ramp_opening
        if not ramp_opening >= 0:
            raise ConfigError(f"ramp_opening = {ramp_opening!r} m; it must be >= 0")
        ramp = max(int(math.ceil(2.0 * ramp_opening / (v_h * sim.dt))), 1)

    # held plates under the servo: the ramp and eq 4.15 run compiled inside every chunk (_servo_chunk_kernel),
    # so that stop only reads the records; servo_in_kernel=False keeps them here, in Python (the reference)
    compiled = bool(servo_in_kernel) and test == "wst" and servo and not free
    if compiled:
        run_start = np.int64(step0)
        left_idx, right_idx = plate_idx
        ramped = np.zeros(1, np.int64)
        gain = (left_idx, right_idx, plate_id, np.int8(LINEAR), run_start, np.int64(servo_every), np.int64(ramp),
                ramped, float(v_h), float(eta), tan_w, dt_servo, float(k_servo), servo_k == "active")
        sim.chunk_kernel = lambda args: _servo_chunk_kernel(*args, gain)

    def stop(s):
        if not compiled and not state["ramped"]:  # opening velocity ramped up from 0 (no impact of the plates)
            frac = min(1.0, (s.step - step0) / ramp)
            plate_vel[0, 0], plate_vel[1, 0] = -0.5 * v_h * frac, 0.5 * v_h * frac
            if not free:
                s.set_velocity("left", vx=plate_vel[0, 0])
                s.set_velocity("right", vx=plate_vel[1, 0])
            state["ramped"] = frac >= 1.0
        if test == "wst" and servo and not compiled:
            fxl, fyl, _ = s.reaction("left")
            fxr, fyr, _ = s.reaction("right")
            fh = 0.5 * (fxl - fxr)
            fv = 0.5 * (fyl + fyr)
            k = k_servo
            if servo_k == "active":  # the plates' current vertical stiffness (one contact's k_n if none)
                c = s.c
                kl, kr = _plates_vertical_stiffness_kernel(plate_id, c.i, c.j, c.law, c.kn, c.ks, c.fn, s.p.x,
                                                           s.p.y, np.int8(LINEAR))
                k = 0.5 * (kl + kr)
                k = k if k > 0 else k_servo
            vv = eta * (fv - fh * tan_w) / (k * dt_servo)  # eq 4.15
            plate_vel[:, 1] = vv
            if not free:
                s.set_velocity("left", vy=vv)
                s.set_velocity("right", vy=vv)
        if free:
            turn_plates(s)
        h = s.history
        if not h["step"]:
            return False
        record_extras(s, len(h["step"]))  # a new record: where F_h acts on the plates, the plane's profile
        states.at_record(s, 0.5 * (h["left.fx"][-1] - h["right.fx"][-1]))  # F_h: the peak's state
        dh = h["right.ux"][-1] - h["left.ux"][-1]
        if dh >= delta_max:
            state["reason"] = "delta_max"
            return True
        fh = 0.5 * (h["left.fx"][-1] - h["right.fx"][-1])
        if fh > state["fmax"]:
            state["fmax"], state["d_at_fmax"] = fh, dh
        if state["fmax"] > 0 and fh < stop_fraction * state["fmax"] and len(s.breaks["step"]) > 0:
            state["reason"] = "force"
            return True
        # the opening rule: once some contact has ruptured (an early dynamic spike of F_h cannot end the run)
        if (stop_opening_factor is not None and state["d_at_fmax"] > 0 and len(s.breaks["step"]) > 0
                and dh >= stop_opening_factor * state["d_at_fmax"]
                and (window_force_fraction is None or fh <= window_force_fraction * state["fmax"])):
            state["reason"] = "opening"
            return True
        return False

    t0 = time.perf_counter()
    check = int(servo_every) if test == "wst" and (servo or free) else min(int(servo_every) * 10, 100)
    if compiled and check == 1 and int(record_every) > 0:
        # the stop rules read the records only, so asking at each record ends a run at the step at which
        # asking after every step would (servo_every > 1 keeps its steps: a run ends at one of them)
        check = int(record_every)
    done = sim.run_until(stop, max_steps, check_every=check, desc=test)
    wall = time.perf_counter() - t0
    step, dh, fh, fv, fv_plates, uy = _series(sim)
    if not done:
        where = (f"delta_h = {dh[-1]:.4g} m, F_h = {fh[-1]:.4g} N of F_h,max {fh.max():.4g} N" if dh.size
                 else "nothing recorded yet")
        raise RuntimeError(f"{test}: no complete rupture within {max_steps} steps ({where})")
    n_rupt = len(sim.breaks["step"])
    record_extras(sim, step.size)  # the last record can come after the last stop call
    c = sim.c
    holding = c.law == COHESIVE
    itf_c = c.material == 1
    fracture_holding = np.array([float(np.sum(c.param[holding & ~itf_c, DISSIPATED])),
                                 float(np.sum(c.param[holding & itf_c, DISSIPATED]))])
    u_c_ruptured = np.zeros(2)
    for a, b in zip(sim.breaks["contact_i"], sim.breaks["contact_j"]):
        u, mt = u_c_of.get((min(a, b), max(a, b)), (0.0, 0))
        u_c_ruptured[1 if mt == 1 else 0] += u
    return CohesiveResult(step, dh, fh, fv, uy, float(fh.max(initial=0.0)), p.n, n_coh0,
                          int(np.count_nonzero(spec.interface_contact)), spec.n_cut, n_rupt, sim.dt, sim.step, wall,
                          k_servo, state["reason"], {k: list(v) for k, v in sim.breaks.items()}, p,
                          np.asarray(y_load[:step.size], float) if test == "wst" else np.full(step.size, np.nan),
                          np.asarray(m_support[:step.size], float) if test == "wst" else np.full(step.size, np.nan),
                          np.asarray(plane_force[:step.size], float) if profile_bins else None,
                          np.asarray(plane_count[:step.size], np.int64) if profile_bins else None,
                          np.linspace(0.0, spec.ligament, int(profile_bins) + 1) if profile_bins else None,
                          fv_plates if test == "wst" else None, plate_rotation,
                          np.asarray(rec_theta[:step.size], float) if test == "wst" else None,
                          np.asarray(rec_moment[:step.size], float) if test == "wst" else None,
                          np.asarray(rec_pivot[:step.size], float) if test == "wst" else None,
                          np.asarray(rec_fracture[:step.size], float).reshape(-1, 2),
                          np.asarray(rec_stored[:step.size], float),
                          (ac.mu if plate_mu is None else float(plate_mu)) if test == "wst" else math.nan,
                          *(float(sim.energy[k] - e_start[k]) for k in (kernels.E_WORK, kernels.E_DAMPING,
                                                                        kernels.E_FRICTION, kernels.E_DASHPOT)),
                          fracture_holding, u_c_ruptured, states.finish(sim))


def support_moment(sim, group, x_plane) -> float:
    """Moment [N m] about the foot of the crack plane (x = x_plane) of the vertical forces the specimen
    puts on the support group, sum_i (x_i - x_plane) f_y,i, taken for the left half (x_i < x_plane)
    minus that of the right half, halved: the moment with which the support resists the opening of one
    half (positive when it resists it). The support blocks vertical motion only (4.4.2.2) but, being
    bonded to both halves, it can pull as well as push; the IM (eq 4.22) takes no moment there."""
    idx = sim.groups[group].index
    dx = sim.p.x[idx] - x_plane
    fy = sim.force[idx, 1]
    left = dx < 0
    # the reaction on the specimen is -force; a half opening (left: counter-clockwise) is resisted by a
    # clockwise reaction moment on it
    return 0.5 * (float(np.sum(dx[left] * fy[left])) - float(np.sum(dx[~left] * fy[~left])))


def load_height(sim, groups, y_bottom) -> float:
    """Height above the bottom face y_bottom [m] of the line of action of the horizontal force the
    specimen puts on the loading groups: sum_i y_i |f_x,i| / sum_i |f_x,i| over their particles (forces at
    the particle centres, the groups' contacts among themselves carry nothing: they move rigidly) [m];
    NaN when no horizontal force acts. The IM refers F_h and delta_h to one load point at height y_f
    (eq 4.20-4.22); this is the DEM's."""
    idx = [sim.groups[name].index for name in groups]
    return resultant_height([sim.force[i, 0] for i in idx], [sim.p.y[i] for i in idx], y_bottom)


def resultant_height(force_x, y, y_bottom) -> float:
    """Height above y_bottom [m] of the resultant of horizontal forces: sum_i y_i |f_x,i| / sum_i |f_x,i| over
    the groups of arrays force_x [N] at heights y [m] (summed group by group); NaN when no force acts."""
    num = den = 0.0
    for fx, yy in zip(force_x, y):
        fx = np.abs(fx)
        num += float(np.dot(yy, fx))
        den += float(fx.sum())
    return num / den - y_bottom if den > 0 else math.nan


def energy_budget(res: "CohesiveResult") -> dict:
    """The energy account of a run at its last record [J].

    ``work``: of the loading groups on the specimen from the records (F_h d delta_h, plus for a WST the
    plates' vertical work -2 F_v d u_y: F_v is the mean upward force of the specimen on each plate; the
    trapezoid rule over the records); ``boundary_work``: the same work summed step by step by the solver.
    What the solver's force loop and integration dissipated, each summed step by step
    (:mod:`dem.solver.kernels`): ``fracture`` (the cohesive contacts' damage, ``fracture_ac`` +
    ``fracture_interface``; of these, ``fracture_ruptured_ac`` / ``_interface`` by the contacts that ruptured,
    against ``u_c_ruptured_ac`` / ``_interface``, the sum of their U_c, and ``fracture_holding_ac`` /
    ``_interface`` by those that still hold), ``friction`` (Coulomb slip, and the shear springs of contacts that open),
    ``dashpot`` (the contact dashpots), ``damping`` (local damping). ``stored``: elastic energy of the contact
    springs plus kinetic energy at the end. ``other`` = work - fracture - stored (friction, dashpots, damping
    and the records' trapezoid error); ``residual`` = boundary_work - every account - stored: the error of
    the time integration (the forces' work over a step against the energy they store), which closes the
    account, small against the work (tests/test_wst_cohesive.py)."""
    mats = ("ac", "interface")
    if res.step.size == 0:
        return {k: math.nan for k in ("work", "fracture", "fracture_ac", "fracture_interface", "stored", "other",
                                      "boundary_work", "damping", "friction", "dashpot", "residual")
                + tuple(f"{k}_{m}" for k in ("fracture_ruptured", "u_c_ruptured", "fracture_holding") for m in mats)}
    w = released_energy(res.delta_h, res.force_h)
    if res.force_v_plates is not None:  # wst: both plates move vertically by uy_plates
        w -= released_energy(res.uy_plates, 2.0 * np.asarray(res.force_v, float))
    frac = float(res.fracture_energy[-1].sum())
    stored = float(res.stored_energy[-1])
    dissipated = frac + res.friction_energy + res.dashpot_energy + res.damping_energy
    out = {"work": w, "fracture": frac, "fracture_ac": float(res.fracture_energy[-1, 0]),
           "fracture_interface": float(res.fracture_energy[-1, 1]), "stored": stored, "other": w - frac - stored,
           "boundary_work": res.boundary_work, "damping": res.damping_energy, "friction": res.friction_energy,
           "dashpot": res.dashpot_energy, "residual": res.boundary_work - dissipated - stored}
    for k, m in enumerate(mats):
        out[f"fracture_ruptured_{m}"] = float(res.fracture_energy[-1, k] - res.fracture_holding[k])
        out[f"u_c_ruptured_{m}"] = float(res.u_c_ruptured[k])
        out[f"fracture_holding_{m}"] = float(res.fracture_holding[k])
    return out


def released_energy(delta_h, force_h) -> float:
    """Area under F_h(delta_h) [J] (trapezoid rule, from the origin)."""
    d = np.concatenate([[0.0], np.asarray(delta_h, float)])
    f = np.concatenate([[0.0], np.asarray(force_h, float)])
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d)))
