"""Brittle wedge-splitting test by the sequentially linear solver (thesis 3.6).

The specimen and its boundary are those of :func:`dem.experiments.wst.run_brittle_wst`
(:func:`dem.specimens.wst.build_wst`: groove, starter crack, loading groups, support), loaded by the
proportional pattern of the loading groups' horizontal displacements instead of a velocity: they move
apart by -/+ 1/2 m per unit load factor, so the load factor is the load-line opening delta_h [m], and
F_h = (F_left,x - F_right,x) / 2 as there. ``loading == "load_line"`` prescribes only their x
displacement, ``"groove_face"`` also holds their y and rotation; the support holds y.
:class:`dem.solver.sequentially_linear.SequentiallyLinear` traces the breaks; ``delta_h`` / ``force_h``
are its displacement-controlled envelope (what the explicit run records), ``path_*`` the equilibrium path.
Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem.bonding import make_bonds
from dem.solver.sequentially_linear import RuptureResult, SequentiallyLinear, intact_load_check
from dem.specimens.wst import WSTGeometry, WSTSpecimen, build_wst
from dem.state import Particles


@dataclass
class WSTQSResult:
    """delta_h [m], force_h [N] of the envelope; path_delta_h, path_force_h of the equilibrium path;
    f_max [N]; delta_at_peak [m]; a, b [m]; rupture: the solver's result; specimen: the built specimen
    (:class:`dem.specimens.wst.WSTSpecimen`, None when not kept)."""

    delta_h: np.ndarray
    force_h: np.ndarray
    path_delta_h: np.ndarray
    path_force_h: np.ndarray
    f_max: float
    delta_at_peak: float
    a: float
    b: float
    n_bonds: int
    rupture: RuptureResult
    specimen: WSTSpecimen | None = None

    def as_wst_result(self):
        """The explicit run's :class:`dem.experiments.wst.WSTResult` with this run's envelope: ``step`` is the
        point index (two per event), ``breaks`` the solver's (event numbers for steps), dt = 0 and n_steps =
        the events. force_v: 0 N with ``loading = "load_line"`` (the groups' y is free); with
        ``"groove_face"`` the reaction of their held y is not measured (nan)."""
        from dem.experiments.wst import WSTResult

        s, r = self.specimen, self.rupture
        n = self.delta_h.size
        fv = np.zeros(n) if s.geometry.loading == "load_line" else np.full(n, np.nan)
        return WSTResult(np.arange(n), self.delta_h, self.force_h, fv, self.f_max, self.delta_at_peak, self.a,
                         self.b, s.load_line, s.particles.n, self.n_bonds, s.n_cut, s.support.size,
                         (s.left.size, s.right.size), r.breaks(), 0.0, r.n_events, r.wall_s, s.particles)


def wst_problem(spec: WSTSpecimen, a_over_b, **solver_options):
    """(solver, measure, monitor) of a built brittle WST (module docstring): the loading groups open by -/+ 1/2 m
    per unit load factor, measure is F_h [N per m of opening], monitor records F_v (``fv``: the groups' mean
    y-reaction, 0 with free y) and ends a WST whose intact network the opening does not load with a
    SingularSystemError (:func:`dem.solver.sequentially_linear.intact_load_check`)."""
    sla = SequentiallyLinear(spec.particles, spec.contacts, **solver_options)
    sla.add_group("left", spec.left)
    sla.add_group("right", spec.right)
    sla.add_group("support", spec.support)
    rigid = spec.geometry.loading == "groove_face"
    sla.prescribe("left", ux=-0.5, uy=0.0 if rigid else None, rotation=0.0 if rigid else None)
    sla.prescribe("right", ux=0.5, uy=0.0 if rigid else None, rotation=0.0 if rigid else None)
    sla.fix("support", x=False, y=True, rotation=False)

    def measure(sol):
        """F_h of the unit opening [N per m]."""
        return 0.5 * (sol.reaction("left")[0] - sol.reaction("right")[0])

    scale = float(np.median(spec.contacts.kn)) if spec.contacts.m else 0.0

    def why(value):
        return (f"the loading groups' unit opening does not load the intact WST: F_h = {value:.6g} N per metre of "
                f"opening (its bonds' median k_n: {scale:.6g} N/m); the groove, the starter crack (a/b = "
                f"{a_over_b}) or the packing leaves no bond path between the groups and the support")

    check = intact_load_check(measure, scale, why)

    def monitor(sol):
        check(sol)
        return {"fv": 0.5 * (sol.reaction("left")[1] + sol.reaction("right")[1])}

    return sla, measure, monitor


def brittle_wst_quasi_static(particles: Particles, geometry: WSTGeometry, a_over_b, *, e_cmod, k_ratio, fn_max,
                             fs_max, mu=0.5, bond_gap=None, stop_fraction=0.2, max_events=None,
                             **solver_options) -> WSTQSResult:
    """F_h(delta_h) of a brittle WST to ``stop_fraction`` x F_h,max after the peak (module docstring). A WST whose
    intact network the groups' opening does not load ends with a SingularSystemError
    (:func:`dem.solver.sequentially_linear.intact_load_check`)."""
    bonds = make_bonds(particles, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max, bond_gap=bond_gap, mu=mu)
    spec = build_wst(particles, bonds, geometry, a_over_b)
    sla, measure, monitor = wst_problem(spec, a_over_b, **solver_options)
    res = sla.run(measure, stop_fraction=stop_fraction, max_events=max_events, monitor=monitor)
    d, f = res.envelope()
    k = res.peak_index
    return WSTQSResult(d, f, res.load_factor, res.force, res.peak_force, float(res.load_factor[k]), spec.a, spec.b,
                       bonds.m, res, spec)
