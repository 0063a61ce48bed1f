"""Uniaxial tension of a (cracked) bonded plate by the sequentially linear solver (thesis 3.5.3.1).

The specimen and its boundary are those of :func:`dem.experiments.tension.uniaxial_tension` (the same
bonds, crack and bands: a band of ``band_thickness`` at the bottom and at the top, moved apart along y,
``ends="clamped"`` also holding their x and rotation), loaded by the proportional pattern of the bands'
displacements instead of a velocity: the bands move by -/+ L0 / 2 per unit load factor, so the load factor
is the nominal strain eps = (u_top - u_bottom) / L0 and Sigma = (F_bottom - F_top) / 2 / (W t) as there.
:class:`dem.solver.sequentially_linear.SequentiallyLinear` traces the breaks; ``stress`` / ``strain`` are
its displacement-controlled envelope (what the explicit run records), ``path_*`` the equilibrium path.
Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.solver.sequentially_linear import EventStates, RuptureResult, SequentiallyLinear, intact_load_check
from dem.specimens import cracks
from dem.state import Particles


@dataclass
class TensionQSResult:
    """strain [-], stress [Pa] of the envelope; path_strain, path_stress of the equilibrium path; sigma_max
    [Pa]; strain_at_peak [-]; e_2d [Pa]: Sigma / eps of the intact network; n_bonds, n_cut; rupture: the
    solver's result (breaks, energies, counters); l0 [m]; area [m^2] = W t."""

    strain: np.ndarray
    stress: np.ndarray
    path_strain: np.ndarray
    path_stress: np.ndarray
    sigma_max: float
    strain_at_peak: float
    e_2d: float
    n_bonds: int
    n_cut: int
    rupture: RuptureResult
    l0: float
    area: float
    mean_coordination: float = float("nan")

    def as_tension_result(self):
        """The explicit run's :class:`dem.experiments.tension.TensionResult` with this run's envelope: ``step``
        is the point index of the envelope (two per event), ``breaks`` the solver's breaks (event numbers for
        steps); the lateral strain and nu_2d are not computed (nan), dt = 0 and n_steps = the events; states: the
        solver's saved states of the peak and the end (:class:`dem.solver.sequentially_linear.EventStates`)."""
        from dem.experiments.tension import TensionResult

        r = self.rupture
        return TensionResult(np.arange(self.strain.size), self.strain, self.stress, np.full(self.strain.size, np.nan),
                             self.sigma_max, self.strain_at_peak, self.e_2d, float("nan"), self.n_bonds, self.n_cut,
                             self.mean_coordination, r.breaks(), 0.0, r.n_events, r.wall_s, r.states)


def plate_problem(particles: Particles, width, height, *, e_cmod, k_ratio, fn_max, fs_max, half_crack=0.0,
                  band_thickness=None, mu=0.5, bond_gap=None, ends="clamped", **solver_options):
    """(solver, measure, info) of a bonded, centrally cracked plate pulled by its end bands (module docstring)."""
    if ends not in ("clamped", "free"):
        raise ConfigError(f"ends = {ends!r}; allowed: 'clamped', 'free'")
    if not 0 <= half_crack < 0.5 * width:
        raise ConfigError(f"half_crack = {half_crack!r} m; the half crack length must be >= 0 m and < half "
                          f"the plate width {0.5 * width} m")
    p = particles.copy()
    r_max = float(p.r.max())
    band_thickness = 4.0 * r_max if band_thickness is None else float(band_thickness)
    if not 0 < band_thickness < 0.25 * height:
        raise ConfigError(f"band_thickness = {band_thickness!r} m; it must be > 0 m and < a quarter of the "
                          f"plate height {0.25 * height} m")
    bonds = make_bonds(p, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max, bond_gap=bond_gap, mu=mu)
    n_bonds = bonds.m
    bonds, n_cut = cracks.centre_crack(p, bonds, half_crack, width, height)
    bot = cracks.band(p, "y", "min", band_thickness)
    top = cracks.band(p, "y", "max", band_thickness)
    l0 = float(np.mean(p.y[top]) - np.mean(p.y[bot]))
    sla = SequentiallyLinear(p, bonds, **solver_options)
    sla.add_group("bottom", bot)
    sla.add_group("top", top)
    held = 0.0 if ends == "clamped" else None
    sla.prescribe("bottom", ux=held, uy=-0.5 * l0, rotation=held)
    sla.prescribe("top", ux=held, uy=0.5 * l0, rotation=held)
    if ends == "free":
        anchor = bot[np.argmin(np.abs(p.x[bot] - 0.5 * width))]
        sla.add_group("anchor", [anchor])
        sla.prescribe("anchor", ux=0.0)
    area = width * p.thickness

    def measure(sol):
        """Sigma / eps of the unit solution times the area: (F_bottom - F_top) / 2 [N]."""
        return 0.5 * (sol.reaction("bottom")[1] - sol.reaction("top")[1])

    info = {"n_bonds": n_bonds, "n_cut": n_cut, "l0": l0, "area": area, "particles": p, "bonds": bonds}
    return sla, measure, info


def plate_load_check(measure, info, half_crack):
    """The run's monitor that ends a plate whose intact network its bands do not load (a crack that cuts it)
    with a SingularSystemError (:func:`dem.solver.sequentially_linear.intact_load_check`); info: of
    :func:`plate_problem`."""
    area = info["area"]
    bonds = info["bonds"]
    scale = float(np.median(bonds.kn)) * info["l0"] if bonds.m else 0.0

    def why(value):
        return (f"the intact plate does not carry the load of its bands: Sigma / eps = {value / area:.6g} Pa (its "
                f"bonds' median k_n x L0 / (W t) is {scale / area:.6g} Pa); the crack (half length {half_crack} m, "
                f"{info['n_cut']} bonds cut) or the packing leaves no bond path between the bands: a shorter crack, "
                f"a wider plate or another packing")

    return intact_load_check(measure, scale, why)


def uniaxial_tension_quasi_static(particles: Particles, width, height, *, e_cmod, k_ratio, fn_max, fs_max,
                                  half_crack=0.0, band_thickness=None, mu=0.5, bond_gap=None,
                                  stop_fraction=0.5, ends="clamped", max_events=None, save_states_every=None,
                                  **solver_options) -> TensionQSResult:
    """Sigma(eps) of a cracked plate to ``stop_fraction`` x Sigma_max after the peak (module docstring). A plate
    whose intact network the bands do not load (a crack that cuts it) ends with a SingularSystemError
    (:func:`dem.solver.sequentially_linear.intact_load_check`).

    save_states_every: events between saved states besides the peak and the end (:class:`EventStates`; None:
    those two); solver_options: closure, refactor_iters, cg_rtol of :class:`SequentiallyLinear`.
    """
    states = EventStates(save_states_every)
    sla, measure, info = plate_problem(particles, width, height, e_cmod=e_cmod, k_ratio=k_ratio, fn_max=fn_max,
                                       fs_max=fs_max, half_crack=half_crack, band_thickness=band_thickness,
                                       mu=mu, bond_gap=bond_gap, ends=ends, **solver_options)
    area = info["area"]
    res = sla.run(measure, stop_fraction=stop_fraction, max_events=max_events, states=states,
                  monitor=plate_load_check(measure, info, half_crack))
    d, f = res.envelope()
    k = res.peak_index
    return TensionQSResult(strain=d, stress=f / area, path_strain=res.load_factor, path_stress=res.force / area,
                           sigma_max=res.peak_force / area, strain_at_peak=float(res.load_factor[k]),
                           e_2d=float(res.force_unit_before[0] / area) if res.n_events else float("nan"),
                           n_bonds=info["n_bonds"], n_cut=info["n_cut"], rupture=res, l0=info["l0"], area=area,
                           mean_coordination=2.0 * info["bonds"].m / info["particles"].n)
