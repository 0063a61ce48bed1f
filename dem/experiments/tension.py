"""Uniaxial tension of a (cracked) bonded plate by prescribed boundary velocity (thesis 3.5.3.1, Fig. 3.10).

Boundary realisation (a choice; the thesis only says "a tension stress Sigma is applied"): the particles of
a band at the bottom and at the top of the plate are moved apart along y at -v/2 and +v/2, so the plate is
loaded symmetrically and the crack stays at rest in the middle. ``ends="clamped"`` (default) also holds
their x motion and rotation (grips); ``ends="free"`` leaves x and rotation free (a uniform displacement
along y only, closer to the remote uniform stress that Tada's F(a/b) assumes). The plate
is 3 times as tall as it is wide so that the clamped ends do not disturb the crack (thesis, after [112, 113]).

Nominal stress Sigma = (F_top - F_bottom) / 2 / (W t) with F the y-reaction of the band [N], W the plate
width and t the thickness; nominal strain eps = (u_top - u_bottom) / L0 with L0 the distance between the
band centroids. The run stops when, after the peak, Sigma has fallen below ``stop_fraction`` x Sigma_max.
Uncracked plates also give the 2D modulus E_2D = dSigma/deps and Poisson's ratio nu_2D = -eps_xx/eps_yy
from the elastic part; eps_xx is the least-squares slope of u_x against x over the particles of the middle
half of the plate (edge particles alone are too few and too loosely held to measure it).
Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.solver.explicit import ContactMaterial, Simulation
from dem.specimens import cracks
from dem.state import Particles


@dataclass
class TensionResult:
    """Time series and peak of one tension run. strain [-], stress [Pa], step [-]; sigma_max [Pa]."""

    step: np.ndarray
    strain: np.ndarray
    stress: np.ndarray
    lateral_strain: np.ndarray
    sigma_max: float
    strain_at_peak: float
    e_2d: float
    nu_2d: float
    n_bonds: int
    n_cut: int
    mean_coordination: float
    breaks: dict = field(default_factory=dict)
    dt: float = 0.0
    n_steps: int = 0
    wall_s: float = 0.0
    states: object = None  #: saved states (dem.states.States): the peak, the end, every N-th record
    start_strain: float = 0.0  #: the strain the explicit run started at from the static state (0: from rest)


def _check(name, value, cond, allowed):
    if not cond:
        raise ConfigError(f"{name} = {value!r}; {allowed}")


def uniaxial_tension(particles: Particles, width, height, *, e_cmod, k_ratio, fn_max, fs_max, half_crack=0.0,
                     velocity=0.01, band_thickness=None, alpha=0.7, mu=0.5, beta_visc=0.0, bond_gap=None,
                     record_every=200, stop_fraction=0.5, elastic_fraction=0.4, max_steps=2_000_000,
                     dt_safety=0.8, ends="clamped", progress=None, save_states_every=None,
                     start_fraction=0.0) -> TensionResult:
    """Pull a bonded plate in y until it breaks; returns its Sigma(eps) curve and the peak.

    velocity: relative velocity of the two bands [m/s] (each moves at velocity/2).
    band_thickness: height of the clamped bands [m] (default 2 x the largest diameter).
    elastic_fraction: E_2D and nu_2D are fitted on the part of the curve below this fraction of Sigma_max.
    ends: "clamped" (x and rotation of the bands held) or "free" (only y prescribed).
    save_states_every: records between saved states (dem.states) besides the peak and the end; None: those two.
    alpha: local damping; beta_visc: critical damping ratio of the contact dashpots (thesis eq 3.1-3.2: 0.003).
    start_fraction: 0 starts from rest; f in (0, 1) starts from the static state at f x the first break's
    strain (:mod:`dem.solver.static_start`): the curve below it is the static line, E_2D and nu_2D are the
    intact network's static ones.
    """
    import time

    from dem.states import StateRecorder, check_every

    check_every(save_states_every)
    if start_fraction != 0:  # a run from rest does not import the quasi-static path (dem.campaigns)
        from dem.solver.static_start import check_fraction

        start_fraction = check_fraction(start_fraction)
    _check("velocity", velocity, velocity > 0, "the loading velocity must be > 0 m/s")
    _check("stop_fraction", stop_fraction, 0 < stop_fraction < 1, "allowed: 0 < stop_fraction < 1")
    _check("ends", ends, ends in ("clamped", "free"), "allowed: 'clamped', 'free'")
    _check("half_crack", half_crack, 0 <= half_crack < 0.5 * width,
           f"the half crack length must be >= 0 m and < half the plate width {0.5 * width} m")
    p = particles.copy()
    r_max = float(p.r.max())
    band_thickness = 4.0 * r_max if band_thickness is None else float(band_thickness)
    _check("band_thickness", band_thickness, 0 < band_thickness < 0.25 * height,
           f"the clamped bands must be > 0 m and < a quarter of the plate height {0.25 * height} m")
    bonds = make_bonds(p, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max, bond_gap=bond_gap, mu=mu)
    n_bonds = bonds.m
    bonds, n_cut = cracks.centre_crack(p, bonds, half_crack, width, height)
    sim = Simulation(p, bonds, materials=ContactMaterial(e_cmod, k_ratio, mu), alpha=alpha, beta_visc=beta_visc,
                     dt_safety=dt_safety, record_every=record_every, progress=progress)
    coordination = sim.coordination_number(bonded_only=True)
    bot = cracks.band(p, "y", "min", band_thickness)
    top = cracks.band(p, "y", "max", band_thickness)
    mid = np.nonzero(np.abs(p.y - 0.5 * height) <= 0.25 * height)[0]
    x_mid0 = p.x[mid].copy()
    sim.add_group("bottom", bot)
    sim.add_group("top", top)
    held = 0.0 if ends == "clamped" else None
    sim.set_velocity("bottom", vx=held, vy=-0.5 * velocity, omega=held)
    sim.set_velocity("top", vx=held, vy=0.5 * velocity, omega=held)
    if ends == "free":  # one particle of the bottom band keeps x, so the plate cannot drift sideways
        anchor = bot[np.argmin(np.abs(p.x[bot] - 0.5 * width))]
        sim.add_group("anchor", [anchor])
        sim.set_velocity("anchor", vx=0.0)
    l0 = float(np.mean(p.y[top]) - np.mean(p.y[bot]))
    lateral_series = []
    area = width * p.thickness

    def series():
        h = sim.history
        fy_t = np.asarray(h["top.fy"])
        fy_b = np.asarray(h["bottom.fy"])
        stress = (fy_b - fy_t) / 2.0 / area  # the bands pull: the plate's reaction on the top band is -y
        strain = (np.asarray(h["top.uy"]) - np.asarray(h["bottom.uy"])) / l0
        return np.asarray(h["step"]), strain, stress, np.asarray(lateral_series[:strain.size])

    state = {"peak": 0.0}
    states = StateRecorder(sim, save_states_every)
    start = None
    if start_fraction > 0:
        start = _static_start(particles, width, height, start_fraction, e_cmod=e_cmod, k_ratio=k_ratio,
                              fn_max=fn_max, fs_max=fs_max, half_crack=half_crack, band_thickness=band_thickness,
                              mu=mu, bond_gap=bond_gap, ends=ends)
        from dem.solver.static_start import apply

        apply(sim, start, velocity / l0)

    def stop(s):
        # called right after each record (check_every = record_every): the lateral strain of that record
        lateral_series.append(float(np.polyfit(x_mid0, s.p.x[mid] - x_mid0, 1)[0]))
        _, _, stress, _ = series()
        if stress.size == 0:
            return False
        state["peak"] = max(state["peak"], float(stress.max()))
        states.at_record(s, float(stress[-1]))
        return state["peak"] > 0 and stress[-1] < stop_fraction * state["peak"] and len(s.breaks["step"]) > 0

    t0 = time.perf_counter()
    done = sim.run_until(stop, max_steps, check_every=record_every, desc="tension")
    wall = time.perf_counter() - t0
    step, strain, stress, lateral = series()
    if start is not None:  # the static line below the start: the origin and the start point
        slope = float(np.polyfit(x_mid0, start.ux[mid], 1)[0])  # lateral strain per unit axial strain
        step, strain, stress = start.prepend(step, strain, stress, per_unit=start.force_unit / area)
        lateral = np.concatenate([start.static_load * slope, lateral])
    if not done:
        raise RuntimeError(f"tension run: no post-peak drop to {stop_fraction} x Sigma_max within {max_steps} "
                           f"steps (Sigma_max so far {stress.max(initial=0):.4g} Pa); raise max_steps or velocity")
    k = int(np.argmax(stress))
    sigma_max = float(stress[k])
    el = (stress > 0) & (stress <= elastic_fraction * sigma_max) & (np.arange(stress.size) < k)
    if start is not None:  # the static network's constants (what the fit of the elastic part estimates)
        e_2d, nu_2d = start.force_unit / area, -slope
    elif np.count_nonzero(el) >= 3:
        e_2d = float(np.polyfit(strain[el], stress[el], 1)[0])
        nu_2d = float(-np.polyfit(strain[el], lateral[el], 1)[0])
    else:
        e_2d = nu_2d = float("nan")
    saved = states.finish(sim)
    if start is not None:  # a state's record indexes the curve, which starts with the static line's points
        for st in saved.states:
            st.record += start.static_load.size
    return TensionResult(step, strain, stress, lateral, sigma_max, float(strain[k]), e_2d, nu_2d, n_bonds, n_cut,
                         coordination, {k_: list(v) for k_, v in sim.breaks.items()}, sim.dt, sim.step, wall,
                         saved, 0.0 if start is None else start.load_factor)


def _static_start(particles, width, height, fraction, **law):
    """The static state of the plate at ``fraction`` x its first break's strain (dem.solver.static_start), by
    the quasi-static plate's problem (the same bonds, crack and bands; a cut plate ends with its error)."""
    from dem.experiments.tension_quasi_static import plate_load_check, plate_problem
    from dem.solver.static_start import static_start

    sla, measure, info = plate_problem(particles, width, height, **law)
    return static_start(sla, measure, fraction, monitor=plate_load_check(measure, info, law["half_crack"]))
