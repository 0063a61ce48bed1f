"""Cohesive wedge-splitting test by the sequentially linear solver (thesis 4.3.2, 4.4.2.1, 4.4).

The specimen, materials and contacts are those of :func:`dem.experiments.wst_cohesive.run_cohesive`
(:func:`dem.specimens.wst_interface.build_wst_interface`, :func:`dem.experiments.wst_cohesive.cohesive_contacts`);
:class:`dem.solver.sequentially_linear.SequentiallyLinear` traces the quasi-static path without time:

- **Load pattern.** The loading plates (rigid particle groups, rotation held) move apart by -/+ 1/2 m per
  unit load factor (pattern 0), so the load factor is the opening delta_h [m], and both move vertically
  together by -1 m per unit weight of pattern 1. At every solve the weight r of pattern 1 is the one
  that gives F_v = F_h tan(phi / 2) on the current network (``wedge_half_angle``, default
  :data:`dem.experiments.wst_cohesive.WEDGE_HALF_ANGLE`, the owner the explicit servo of eq 4.15 reads):
  with F = F^(0) + r F^(1) for both forces, r = (t F_h^(0) - F_v^(0)) / (F_v^(1) - t F_h^(1)). The ratio is
  then exact at every point (no servo); F_h = (F_x,left - F_x,right) / 2 and F_v = (F_y,left + F_y,right) / 2
  as in the explicit run. The support holds y.
- **Plates** (``plate_contact = "frictional"``): the plates touch the specimen through compression-only,
  frictionless normal springs (law LINEAR with mu = 0: the explicit engine's law (a) contacts, k_n of
  eq 3.5 with the AC's E_cmod), one per pair of a plate particle and a specimen particle that touch
  (to rounding, :data:`TOUCH_GAP`) at the start; each solve is repeated until no such contact changes
  state (closed when its normal displacement is < 0). A plate friction ``plate_mu`` > 0 (or None: the
  AC's mu) ends with a :class:`dem.errors.ConfigError` naming ``cohesive_law.plate_mu``: only the explicit solver has it.
  ``"bonded"`` plates keep their cohesive bonds (no compression-only contact).
- **Cohesive contacts** step down one tooth of the energy-regularised saw-tooth per event
  (:mod:`dem.laws.sawtooth`, ``n_teeth``, default :data:`DEFAULT_N_TEETH` from the convergence study of
  docs/quasi_static.md), where the bilinear law at the contact's current force direction would damage it
  (``tooth_criterion = "law"``, :data:`DEFAULT_TOOTH_CRITERION`; "energy" makes the released energy of a
  ruptured contact exactly its U_c); broken contacts that close act as frictionless compression-only springs
  (``closure``, :mod:`dem.solver.sequentially_linear`).
- **Outputs** with the explicit run's meaning: ``delta_h``, ``force_h``, ``force_v`` of the envelope a
  displacement-controlled test records (at each event the contact steps down at the held opening, the
  force drops), ``path_*`` the equilibrium path (it snaps back where the load factor of an event is below
  the one before); the events in order (contact, particles, position, mode, damage after) and the breaks
  in the explicit solver's format; ``energy_released`` per event, the energy the contact's springs lose
  at its drop (Y dD, :func:`dem.laws.cohesive.damage_dissipation`, the explicit solver's fracture account),
  summed per contact in ``contact_dissipation``; ``G_IC`` as the explicit analysis computes it: the area
  under F_h(delta_h) of the envelope over (H - a) t (:func:`dem.experiments.wst_cohesive.released_energy`).
- **Stops** as the explicit run: after the first event at which F_h has fallen below ``stop_fraction`` x
  F_h,max, or before the opening exceeds ``delta_max`` (default 5 % of the ligament, as there). The plate,
  broken and damaged contacts' states are found by a descent of the convex energy that cannot cycle
  (:mod:`dem.solver.sequentially_linear`, "Closure"); the path still ends before an event whose states that
  descent does not settle within ``max_closure_iterations`` steps (``"closure_cycle"``) or whose
  minimum-energy state under the wedge's load does not open the plates (``"closure_no_opening"``); the
  rupture result's ``stop_message`` says why.
- **Window**: with ``stop_opening_factor`` (and ``window_force_fraction``) the path ends where the explicit
  run's window would end it (``"opening"``): the solver stops there (``SequentiallyLinear.run``'s
  ``window``), and :func:`window` cuts a traced path by the same rule (the reference the tests hold it
  to). The interface sweeps' IM fits read the same part of the softening branch from either solver.

Units: SI (m, N, J).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from dem import detection
from dem.errors import ConfigError
from dem.experiments.wst_cohesive import (DEFAULT_PLATE_MU, WEDGE_HALF_ANGLE, CohesiveMaterial, check_window,
                                          cohesive_contacts, released_energy, resultant_height)
from dem.laws import LINEAR
from dem.laws.cohesive import DEFAULT_ENERGY_WIDTH, U_C
from dem.solver.implicit import SingularSystemError
from dem.solver.sequentially_linear import EventStates, RuptureResult, SequentiallyLinear, intact_load_check
from dem.specimens.wst_interface import CohesiveSpecimen
from dem.state import Contacts

#: teeth of the saw-tooth per cohesive contact: the convergence study of docs/quasi_static.md (the peak and the
#: released energy of a small cohesive WST change by <= 1 % when the teeth double from here)
DEFAULT_N_TEETH = 64
#: the teeth's peaks on the softening line (dem.laws.sawtooth.PEAKS; the faster of the two in that study)
DEFAULT_TOOTH_PEAKS = "line"
#: when a contact steps down (dem.solver.sequentially_linear.TOOTH_CRITERIA): "law", the bilinear law at the
#: contact's current direction, the criterion that meets the explicit engine's peak (docs/quasi_static.md)
DEFAULT_TOOTH_CRITERION = "law"
#: steps of the closure's energy descent per solve (dem.solver.sequentially_linear): the path ends
#: ("closure_cycle") when the contact states still change after these
MAX_CLOSURE_ITERATIONS = 400
#: the tests the quasi-static path traces (dem.experiments.wst_cohesive.run_cohesive's ``test``)
QS_TESTS = ("wst", "dtt")
#: a plate particle and a specimen particle touch when their gap is <= this x the mean radius (rounding)
TOUCH_GAP = 1e-9
#: largest |F_v - F_h tan(phi / 2)| of an accepted unit solution, over tan(phi / 2) x the intact unit solution's
#: F_h, before the run stops with an error: far above the closure's stalls (about 1e-7 of F_h,max), far below
#: plates that do not load the groove faces (their pairs that touch at the start cannot hold the ratio)
LOAD_RATIO_TOL = 1e-3
#: what a WST whose plates do not load it needs (the end of the errors that say so)
PLATES_HINT = ("the plates' contacts are the pairs that touch at the start ({n} here), and these do not press on "
               "the groove faces as the test needs (a packing whose groove faces the plates do not touch): the "
               "explicit solver (solver: explicit) forms the contacts as the plates move")


@dataclass
class CohesiveQSResult:
    """One quasi-static cohesive WST (module docstring). Envelope arrays (points of the displacement-controlled
    record, from the origin): delta_h [m], force_h [N], force_v [N], uy_plates [m] (mean vertical
    displacement of the plates), y_load [m] (the height of the plates' F_h resultant above the bottom face, as
    the explicit run's; at the origin that of the first solve). Path arrays (one per event, just before it):
    path_delta_h, path_force_h,
    path_force_v. f_max [N] (the envelope's and the path's peak), delta_at_peak [m], g_ic [N/m], work [J] (the
    area under the envelope's F_h(delta_h)). Events, in order: event_contact, event_i, event_j, event_x,
    event_y [m], event_mode (BREAK_TENSION / BREAK_SHEAR), event_damage [-], energy_released [J];
    contact_dissipation [J] per initial contact; u_c [J] per contact (0 for the plate contacts);
    is_cohesive: bool per contact. breaks: the broken contacts in the explicit solver's format.
    plate_fn_max, plate_fn_min: per event, the largest and smallest normal force of a plate contact in the
    unit solution before it [N per m of opening] (tension > 0; 0 where none is closed).
    stop_reason: "force" | "opening" | "delta_max" | "unloaded" | "max_events" | "closure_cycle" (the
    closure's descent did not settle: the path ends before that event) | "closure_no_opening" (its minimum
    does not open the specimen); the reason in ``rupture.stop_message``. rupture: the solver's result."""

    delta_h: np.ndarray
    force_h: np.ndarray
    force_v: np.ndarray
    uy_plates: np.ndarray
    y_load: np.ndarray
    path_delta_h: np.ndarray
    path_force_h: np.ndarray
    path_force_v: np.ndarray
    f_max: float
    delta_at_peak: float
    g_ic: float
    work: float
    event_contact: np.ndarray
    event_i: np.ndarray
    event_j: np.ndarray
    event_x: np.ndarray
    event_y: np.ndarray
    event_mode: np.ndarray
    event_damage: np.ndarray
    energy_released: np.ndarray
    contact_dissipation: np.ndarray
    u_c: np.ndarray
    is_cohesive: np.ndarray
    breaks: dict
    stop_reason: str
    n_particles: int
    n_contacts: int
    n_plate_contacts: int
    n_interface_contacts: int
    n_ruptured: int
    n_teeth: int
    wedge_half_angle: float
    ligament: float
    thickness: float
    plate_fn_max: np.ndarray
    plate_fn_min: np.ndarray
    rupture: RuptureResult = field(repr=False)

    @property
    def fracture_energy(self) -> float:
        """Energy the cohesive contacts dissipated [J]: the sum of energy_released."""
        return float(self.energy_released.sum())

    def u_c_ruptured(self) -> float:
        """Sum of U_c over the contacts that ruptured [J]."""
        return float(self.u_c[self.event_contact[self.event_damage >= 1.0]].sum())


def plate_contacts(spec: CohesiveSpecimen, ac: CohesiveMaterial, energy_width=DEFAULT_ENERGY_WIDTH) -> Contacts:
    """Compression-only frictionless contacts (law LINEAR, mu = 0) between each plate and the specimen: the
    pairs of one plate particle and one other particle that touch (gap <= TOUCH_GAP x the mean radius: the
    rounding of a packing's contact distances) and are not bonded, with the
    k_n, k_s of :func:`dem.experiments.wst_cohesive.cohesive_contacts` for the AC (eq 3.5, as the explicit
    engine's law (a) contacts of material 2)."""
    p = spec.particles
    ci, cj = detection.candidate_pairs(p.x, p.y, p.r, TOUCH_GAP * float(np.mean(p.r)))
    plate = np.zeros(p.n, bool)
    plate[spec.left] = True
    plate[spec.right] = True
    cross = plate[ci] ^ plate[cj]
    bi, bj = spec.pairs
    n = np.int64(p.n)
    bonded = np.isin(np.minimum(ci, cj) * n + np.maximum(ci, cj), np.minimum(bi, bj) * n + np.maximum(bi, bj))
    keep = cross & ~bonded
    ci, cj = ci[keep], cj[keep]
    stiff = cohesive_contacts(p, ci, cj, np.zeros(ci.size, bool), ac, None, energy_width)
    return Contacts(ci, cj, LINEAR, stiff.kn, stiff.ks, mu=np.zeros(ci.size), material=np.full(ci.size, 2, np.int16))


def check_supported(*, test="wst", plate_mu=DEFAULT_PLATE_MU, plate_rotation="held"):
    """The explicit run's options the quasi-static path does not have end here (the keys they come from). The
    DTT has no plates: plate_mu and plate_rotation are not its options (the explicit run ignores them too)."""
    if test not in QS_TESTS:
        raise ConfigError(f"test = {test!r}; allowed: {', '.join(QS_TESTS)}")
    if test == "dtt":
        return
    if plate_mu is None or not plate_mu == 0:
        raise ConfigError(f"cohesive_law.plate_mu = {plate_mu!r}: the quasi-static solver supports frictionless "
                          f"plates only (plate_mu = 0); plate friction needs the explicit solver "
                          f"(solver: explicit, dem.experiments.wst_cohesive.run_cohesive)")
    if plate_rotation != "held":
        raise ConfigError(f"plate_rotation = {plate_rotation!r}: the quasi-static solver supports held plates only; "
                          f"the hinged plates ('free') need the explicit solver")


def run_wst_quasi_static(spec: CohesiveSpecimen, ac: CohesiveMaterial, itf: CohesiveMaterial | None, *,
                         test="wst", plate_mu=DEFAULT_PLATE_MU, plate_rotation="held", n_teeth=DEFAULT_N_TEETH,
                         **options) -> CohesiveQSResult:
    """:func:`run_cohesive_quasi_static` for what it is validated on against the explicit engine
    (docs/quasi_static.md): the WST, homogeneous (``itf`` None) or with an interface band, with frictionless
    held plates; anything else ends with a ConfigError that names the option and the solver that supports it
    (the ``wst-cohesive --solver quasi-static`` path)."""
    check_supported(test=test, plate_mu=plate_mu, plate_rotation=plate_rotation)
    if not (isinstance(n_teeth, (int, np.integer)) and n_teeth >= 1):
        raise ConfigError(f"--n-teeth = {n_teeth!r}; allowed: an integer >= 1")
    return run_cohesive_quasi_static(spec, ac, itf, test=test, plate_mu=plate_mu, plate_rotation=plate_rotation,
                                     n_teeth=int(n_teeth), **options)


def run_cohesive_quasi_static(spec: CohesiveSpecimen, ac: CohesiveMaterial, itf: CohesiveMaterial | None, *,
                              test="wst", stop_fraction=0.02, delta_max=None, energy_width=DEFAULT_ENERGY_WIDTH,
                              plate_rotation="held", plate_mu=DEFAULT_PLATE_MU,
                              wedge_half_angle=WEDGE_HALF_ANGLE, n_teeth=DEFAULT_N_TEETH,
                              tooth_peaks=DEFAULT_TOOTH_PEAKS, tooth_criterion=DEFAULT_TOOTH_CRITERION,
                              closure="normal", max_events=None, stop_opening_factor=None,
                              window_force_fraction=None, save_states_every=None,
                              **solver_options) -> CohesiveQSResult:
    """The cohesive WST of :func:`dem.experiments.wst_cohesive.run_cohesive` traced quasi-statically (module
    docstring). The arguments shared with it have its meaning and defaults; wedge_half_angle [rad];
    n_teeth, tooth_peaks, tooth_criterion: the saw-tooth of every contact (:mod:`dem.laws.sawtooth`) and when
    it steps down (:class:`dem.solver.sequentially_linear.SequentiallyLinear`); closure: broken contacts in compression
    (:data:`dem.solver.sequentially_linear.CLOSURES`); stop_opening_factor, window_force_fraction: the explicit
    run's window of the softening branch (:func:`dem.experiments.wst_cohesive.run_cohesive`), where the
    solver stops (the rule of :func:`window`); save_states_every: events between saved states besides the peak
    and the end (:class:`dem.solver.sequentially_linear.EventStates`; None: those two); solver_options: of
    :class:`dem.solver.sequentially_linear.SequentiallyLinear` (refactor_iters, max_columns, cg_rtol)."""
    check_supported(test=test, plate_mu=plate_mu, plate_rotation=plate_rotation)
    if not 0 < stop_fraction < 1:
        raise ConfigError(f"stop_fraction = {stop_fraction!r}; allowed: 0 < stop_fraction < 1")
    check_window(stop_fraction, stop_opening_factor, window_force_fraction)
    states = EventStates(save_states_every)
    if not (0 <= wedge_half_angle < 0.5 * math.pi):
        raise ConfigError(f"wedge_half_angle = {wedge_half_angle!r} rad; allowed: 0 <= angle < pi / 2")
    ac.validate("ac")
    if itf is not None:
        itf.validate("interface")
    if delta_max is None:
        delta_max = 0.05 * spec.ligament
    if not delta_max > 0:
        raise ConfigError(f"delta_max = {delta_max!r} m; it must be > 0")
    p = spec.particles
    ci, cj = spec.pairs
    coh = cohesive_contacts(p, ci, cj, spec.interface_contact, ac, itf, energy_width)
    wst = test == "wst"
    plates = plate_contacts(spec, ac, energy_width) if wst else Contacts.empty()
    contacts = Contacts.concat([coh, plates]) if wst else coh
    solver_options.setdefault("max_closure_iterations", MAX_CLOSURE_ITERATIONS)
    sla = SequentiallyLinear(p, contacts, closure=closure, n_teeth=n_teeth, tooth_peaks=tooth_peaks,
                             tooth_criterion=tooth_criterion, **solver_options)
    sla.add_group("left", spec.left)
    sla.add_group("right", spec.right)
    if wst:
        sla.add_group("support", spec.support)
        sla.prescribe("left", ux=-0.5, uy=0.0, rotation=0.0)
        sla.prescribe("right", ux=0.5, uy=0.0, rotation=0.0)
        sla.prescribe("left", uy=-1.0, pattern=1)
        sla.prescribe("right", uy=-1.0, pattern=1)
        sla.fix("support", x=False, y=True, rotation=False)
    else:  # the DTT's grips as the explicit run's: translation prescribed, each particle's own rotation free
        sla.prescribe("left", ux=-0.5, uy=0.0)
        sla.prescribe("right", ux=0.5, uy=0.0)
    tan_w = math.tan(wedge_half_angle)

    def force_h(sol):
        return 0.5 * (sol.reaction("left")[0] - sol.reaction("right")[0])

    mix, monitor, intact = (_wst_mix_and_monitor(spec, force_h, tan_w, np.arange(coh.m, contacts.m),
                                                 float(np.median(coh.kn))) if wst else (None, None, {}))
    res = sla.run(force_h, stop_fraction=stop_fraction, max_events=max_events, mix=mix, monitor=monitor,
                  max_load_factor=delta_max,
                  window=None if stop_opening_factor is None else (stop_opening_factor, window_force_fraction),
                  states=states)
    if res.n_events == 0:
        load = f" (the unit opening gives F_h = {intact['f_ref']:.6g} N per metre)" if intact.get("f_ref") else ""
        raise SingularSystemError(
            f"no contact of the {test.upper()} reached its strength up to delta_max = {delta_max:.6g} m{load}: the "
            f"specimen is not loaded as the test needs" + (f"; {PLATES_HINT.format(n=plates.m)}" if wst else ""))
    return _result(spec, contacts, res, coh.m, plates.m, n_teeth, wedge_half_angle, delta_max)


def _wst_mix_and_monitor(spec: CohesiveSpecimen, force_h, tan_w, on_plate, kn_median):
    """The WST's mix (the weight of the vertical pattern that holds F_v = F_h tan(phi / 2)) and monitor of
    :meth:`dem.solver.sequentially_linear.SequentiallyLinear.run`, and the monitor's record (``f_ref``: F_h of
    the intact unit solution [N per m of opening]; ``events``); force_h(sol) [N per unit opening], tan_w =
    tan(phi / 2), on_plate: the plate contacts' indices, kn_median: the specimen contacts' median k_n [N/m]."""
    p = spec.particles
    y_bottom = float(np.min(p.y - p.r))
    plate_y = [p.y[spec.left], p.y[spec.right]]
    ratio_check = {"f_ref": None, "events": 0}  # the intact unit solution's F_h [N/m]; events since

    def force_v(sol):
        return 0.5 * (sol.reaction("left")[1] + sol.reaction("right")[1])

    def mix(sol0, sol1):
        den = force_v(sol1) - tan_w * force_h(sol1)
        return (tan_w * force_h(sol0) - force_v(sol0)) / den if den != 0.0 else math.nan

    intact = intact_load_check(force_h, kn_median, lambda f: (
        f"the unit opening of the plates does not load the intact WST: F_h = {f:.6g} N per metre of opening (its "
        f"contacts' median k_n: {kn_median:.6g} N/m); {PLATES_HINT.format(n=on_plate.size)}"))

    def monitor(sol):
        """F_v, the height of the plates' F_h resultant (as the explicit run's y_load) and the largest normal
        force of a plate contact (tension > 0; 0 when none is closed). An intact specimen that the unit opening
        does not load (:func:`dem.solver.sequentially_linear.intact_load_check`: F_h <= LOAD_STIFFNESS_TOL x
        kn_median per metre), or a unit solution that misses F_v = F_h tan(phi / 2) by more than
        LOAD_RATIO_TOL x tan(phi / 2) x the intact F_h, ends the run with an error."""
        intact(sol)
        fh, fv = force_h(sol), force_v(sol)
        if ratio_check["f_ref"] is None:  # the intact network's unit solution: the check's force scale
            ratio_check["f_ref"] = fh
        f_ref = ratio_check["f_ref"]
        if not abs(fv - tan_w * fh) <= LOAD_RATIO_TOL * tan_w * f_ref:
            raise SingularSystemError(
                f"the plates do not hold the WST's load ratio: per metre of opening F_h = {fh:.6g} N, F_v = "
                f"{fv:.6g} N (F_v / F_h must be tan(phi / 2) = {tan_w:.6g}; the intact specimen's F_h is "
                f"{f_ref:.6g} N) after {ratio_check['events']} event(s); {PLATES_HINT.format(n=on_plate.size)}")
        ratio_check["events"] += 1
        y_load = resultant_height([sol.force[spec.left, 0], sol.force[spec.right, 0]], plate_y, y_bottom)
        return {"force_v": fv, "y_load": y_load,
                "plate_fn_max": float(np.max(sol.fn[on_plate], initial=0.0)),
                "plate_fn_min": float(np.min(sol.fn[on_plate], initial=0.0))}

    return mix, monitor, ratio_check


def window(res: RuptureResult, stop_opening_factor=None, window_force_fraction=None) -> RuptureResult:
    """The traced path up to where the explicit run's window would end it (``"opening"``): the first event
    after a rupture at which the envelope's opening has reached stop_opening_factor x its opening at
    F_h,max and (window_force_fraction given) its force after the drop is at most that fraction of F_h,max.
    The events after it are dropped (the path before an event does not depend on the events after it);
    stopped_by becomes "opening". Unchanged where the path ends first, or stop_opening_factor is None."""
    if stop_opening_factor is None or res.n_events == 0 or res.peak_index < 0:
        return res
    d = res.envelope_factor
    ok = (np.arange(res.n_events) > res.peak_index) & (d >= stop_opening_factor * d[res.peak_index])
    ok &= np.cumsum(res.is_break) > 0
    if window_force_fraction is not None:
        ok &= res.envelope_force_after <= window_force_fraction * res.peak_force
    if not ok.any():
        return res
    n = int(np.argmax(ok)) + 1
    if n == res.n_events and res.stopped_by != "closure_cycle":
        return replace(res, stopped_by="opening")

    def cut(v):
        if isinstance(v, np.ndarray) and v.ndim >= 1 and v.shape[0] == res.n_events:
            return v[:n]
        if isinstance(v, dict):
            return {k: cut(x) for k, x in v.items()}
        return v

    kept = res.detached_event < n
    return replace(res, **{c.name: cut(getattr(res, c.name)) for c in fields(res)
                           if c.name not in ("detached_particles", "detached_event", "stopped_by")},
                   detached_particles=res.detached_particles[kept], detached_event=res.detached_event[kept],
                   stopped_by="opening")


def _result(spec, contacts, res: RuptureResult, n_coh, n_plate, n_teeth, wedge_half_angle, delta_max):
    d, f = res.envelope()
    fv_b = res.monitor_before.get("force_v", np.zeros(res.n_events))
    fv_a = res.monitor_after.get("force_v", np.zeros(res.n_events))
    fv = np.concatenate([[0.0], np.column_stack([res.envelope_factor * fv_b, res.envelope_factor * fv_a]).ravel()])
    uy = np.concatenate([[0.0], np.column_stack([-res.envelope_factor * res.mix_before,
                                                 -res.envelope_factor * res.mix_after]).ravel()])
    yl_b = res.monitor_before.get("y_load", np.full(res.n_events, np.nan))
    yl_a = res.monitor_after.get("y_load", np.full(res.n_events, np.nan))
    y_load = np.concatenate([yl_b[:1] if res.n_events else [np.nan], np.column_stack([yl_b, yl_a]).ravel()])
    stop = {"stop_fraction": "force", "max_load_factor": "delta_max"}.get(res.stopped_by, res.stopped_by)
    if stop == "delta_max" and res.n_events:  # the held network opens elastically on to delta_max
        k = res.n_events - 1
        d = np.append(d, delta_max)
        f = np.append(f, delta_max * res.force_unit_after[k])
        fv = np.append(fv, delta_max * fv_a[k])
        uy = np.append(uy, -delta_max * res.mix_after[k])
        y_load = np.append(y_load, yl_a[k])
    p = spec.particles
    work = released_energy(d[1:], f[1:])
    m = contacts.m
    dissipation = np.bincount(res.break_contact, res.energy_released, minlength=m)
    is_coh = np.zeros(m, bool)
    is_coh[:n_coh] = True
    k = res.peak_index
    return CohesiveQSResult(
        delta_h=d, force_h=f, force_v=fv, uy_plates=uy, y_load=y_load, path_delta_h=res.load_factor,
        path_force_h=res.force,
        path_force_v=res.load_factor * fv_b, f_max=res.peak_force,
        delta_at_peak=float(res.load_factor[k]) if k >= 0 else math.nan,
        g_ic=work / (spec.ligament * p.thickness), work=work, event_contact=res.break_contact,
        event_i=res.break_i, event_j=res.break_j, event_x=res.break_x, event_y=res.break_y,
        event_mode=res.break_mode, event_damage=res.event_damage, energy_released=res.energy_released,
        contact_dissipation=dissipation, u_c=np.where(is_coh, contacts.param[:, U_C], 0.0), is_cohesive=is_coh,
        breaks=res.breaks(), stop_reason=stop, n_particles=p.n, n_contacts=n_coh, n_plate_contacts=n_plate,
        n_interface_contacts=int(np.count_nonzero(spec.interface_contact)), n_ruptured=int(res.is_break.sum()),
        n_teeth=int(n_teeth), wedge_half_angle=float(wedge_half_angle), ligament=spec.ligament,
        thickness=p.thickness, plate_fn_max=res.monitor_before.get("plate_fn_max", np.zeros(0)),
        plate_fn_min=res.monitor_before.get("plate_fn_min", np.zeros(0)), rupture=res)


__all__ = ["CohesiveQSResult", "DEFAULT_N_TEETH", "DEFAULT_TOOTH_CRITERION", "DEFAULT_TOOTH_PEAKS", "check_supported",
           "plate_contacts", "run_cohesive_quasi_static", "run_wst_quasi_static", "window"]
