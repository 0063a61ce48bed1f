"""Wedge-splitting test, brittle bonded material (thesis 3.6): opening of two loading groups at v_h.

The specimen is :func:`dem.specimens.wst.build_wst`; the loading groups move apart horizontally at
+-v_h/2 (relative opening rate v_h). With ``geometry.loading == "load_line"`` (default) only their
horizontal velocity is prescribed (the thesis's brittle WST is loaded by two circular walls on the groove,
which push horizontally and let the arms rotate); with ``"groove_face"`` the groups are rigid (vertical
motion and rotation held too). The support under the ligament blocks vertical motion.
The run stops once F_h has fallen below ``stop_fraction`` x F_h,max after the peak, or at ``delta_max``.
Units: SI.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.solver.explicit import ContactMaterial, Simulation
from dem.specimens.wst import WSTGeometry, build_wst
from dem.state import Particles


@dataclass
class WSTResult:
    step: np.ndarray
    delta_h: np.ndarray  #: load-line opening [m]
    force_h: np.ndarray  #: horizontal splitting force F_h [N]
    force_v: np.ndarray  #: vertical force on the plates [N]
    f_max: float
    delta_at_peak: float
    a: float
    b: float
    load_line: float
    n_particles: int
    n_bonds: int
    n_cut: int
    n_support: int
    n_plate: tuple
    breaks: dict = field(default_factory=dict)
    dt: float = 0.0
    n_steps: int = 0
    wall_s: float = 0.0
    particles: Particles | None = None
    contact_law: np.ndarray | None = None
    contact_i: np.ndarray | None = None
    contact_j: np.ndarray | None = None
    start_opening: float = 0.0  #: the opening [m] the explicit run started at from the static state (0: from rest)


def run_brittle_wst(particles: Particles, geometry: WSTGeometry, a_over_b, *, e_cmod, k_ratio, fn_max, fs_max,
                    v_h=1e-4, alpha=0.7, beta_visc=0.0, mu=0.5, bond_gap=None, record_every=200, stop_fraction=0.2,
                    delta_max=None, max_steps=5_000_000, time_scale=1.0, progress=None,
                    start_fraction=0.0) -> WSTResult:
    """Split a bonded specimen; returns F_h(delta_h).

    time_scale: multiplies v_h (a documented speed-up knob: the quasi-static check of the campaign must
    show that the peak does not change when it is reduced). alpha: local damping; beta_visc: critical
    damping ratio of the contact dashpots (thesis eq 3.1-3.2: 0.003). start_fraction: 0 starts from rest;
    f in (0, 1) starts from the static state at f x the first break's opening (:mod:`dem.solver.static_start`;
    the curve below it is the static line).
    """
    if start_fraction != 0:  # a run from rest does not import the quasi-static path (dem.campaigns)
        from dem.solver.static_start import check_fraction

        start_fraction = check_fraction(start_fraction)
    if not v_h > 0:
        raise ConfigError(f"v_h = {v_h!r} m/s; the opening rate must be > 0")
    if not 0 < stop_fraction < 1:
        raise ConfigError(f"stop_fraction = {stop_fraction!r}; allowed: 0 < stop_fraction < 1")
    bonds = make_bonds(particles, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max, bond_gap=bond_gap, mu=mu)
    spec = build_wst(particles, bonds, geometry, a_over_b)
    p = spec.particles
    sim = Simulation(p, spec.contacts, materials=ContactMaterial(e_cmod, k_ratio, mu), alpha=alpha,
                     beta_visc=beta_visc,
                     record_every=record_every, progress=progress)
    sim.add_group("left", spec.left)
    sim.add_group("right", spec.right)
    sim.add_group("support", spec.support)
    v = v_h * time_scale
    rigid = geometry.loading == "groove_face"
    sim.set_velocity("left", vx=-0.5 * v, vy=0.0 if rigid else None, omega=0.0 if rigid else None)
    sim.set_velocity("right", vx=0.5 * v, vy=0.0 if rigid else None, omega=0.0 if rigid else None)
    sim.fix("support", x=False, y=True, rotation=False)
    delta_max = 0.05 * spec.b if delta_max is None else delta_max
    start = None
    if start_fraction > 0:
        from dem.experiments.wst_quasi_static import wst_problem
        from dem.solver.static_start import apply, static_start

        # the same specimen built again for the static solve, which shares no array with this run's
        qs_spec = build_wst(particles, make_bonds(particles, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max,
                                                  bond_gap=bond_gap, mu=mu), geometry, a_over_b)
        sla, measure, monitor = wst_problem(qs_spec, a_over_b)
        start = static_start(sla, measure, start_fraction, monitor=monitor)
        apply(sim, start, v)

    def series():
        h = sim.history
        fh = 0.5 * (np.asarray(h["left.fx"]) - np.asarray(h["right.fx"]))
        fv = 0.5 * (np.asarray(h["left.fy"]) + np.asarray(h["right.fy"]))
        dh = np.asarray(h["right.ux"]) - np.asarray(h["left.ux"])
        return np.asarray(h["step"]), dh, fh, fv

    def stop(s):
        _, dh, fh, _ = series()
        if fh.size == 0:
            return False
        if dh[-1] >= delta_max:
            return True
        # the post-peak drop counts only once bonds have broken: before that, F_h can dip while the
        # elastic response of a long ligament builds up (seen at a/b >= 0.7 on thesis-size specimens)
        fmax = float(fh.max())
        return fmax > 0 and fh[-1] < stop_fraction * fmax and len(s.breaks["step"]) > 0

    t0 = time.perf_counter()
    done = sim.run_until(stop, max_steps, check_every=record_every, desc="wst")
    wall = time.perf_counter() - t0
    step, dh, fh, fv = series()
    if start is not None:  # the static line below the start: the origin and the start point
        step, dh, fh = start.prepend(step, dh, fh)
        fv = np.concatenate([start.static_load * start.monitor_unit["fv"], fv])
    if done and not sim.breaks["step"]:
        raise RuntimeError(f"wst: the opening reached delta_max = {delta_max:.4g} m without any bond breaking")
    if not done:
        raise RuntimeError(f"wst: no post-peak drop within {max_steps} steps (F_h,max so far {fh.max(initial=0):.4g} N)")
    k = int(np.argmax(fh))
    return WSTResult(step, dh, fh, fv, float(fh[k]), float(dh[k]), spec.a, spec.b, spec.load_line, p.n, bonds.m,
                     spec.n_cut, spec.support.size, (spec.left.size, spec.right.size),
                     {k_: list(v_) for k_, v_ in sim.breaks.items()}, sim.dt, sim.step, wall, p,
                     sim.c.law.copy(), sim.c.i.copy(), sim.c.j.copy(), 0.0 if start is None else start.load_factor)
