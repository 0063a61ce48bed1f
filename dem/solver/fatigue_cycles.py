"""Cycle integration of the L2R contact damage law (thesis Sections 5.3.2.2-5.3.2.4, 5.6.1).

Static-loading hypothesis (Section 5.3.2.3): the structure is linear elastic (eq 5.12 is linear in the
displacements for a fixed D) and the cyclic load is centred, so the strain amplitude of every contact is
the strain under the static load at the imposed amplitude. One damage step is therefore

1. solve the linear quasi-static problem K(D) u = f at the imposed amplitude (:class:`ImplicitProblem`,
   :class:`dem.solver.implicit.QuasiStaticSolver`: the free-free factorisation is kept and used as the
   conjugate-gradient preconditioner while D changes, refactorising only when CG slows down);
2. eps_a of every contact (eq 5.10, 5.14) and the measured force F (F_v of a beam, F_h of a bar);
3. advance D on the contacts whose switch is on (:mod:`dem.laws.l2r`) by dN cycles.

Two integrators (``integrator``):

* ``"forward"``: the thesis's scheme. N = 1: D(1) from eq 5.9; then N += dN_C with eq 5.11, a first-order
  (explicit Euler) step with a fixed cycle jump ``dn_cycles``. *Note* (measured, not tuned): eq 5.8's
  rate D^alpha is singular at D = 0 for alpha < 0, so the first jump from D(1) overshoots: at constant
  strain it gives D = D(1) (1 + dN_C/(1 - alpha)) for any eps_a, i.e. the equivalent of
  (1 + dN_C/(1 - alpha))^(1 - alpha) cycles instead of 1 + dN_C (alpha = -2, dN_C = 100: ~42,900 cycles
  in one step of 100; dN_C = 1000: D(1) x 334, every contact above ~0.52 eps_max fails at once).
  ``forward_start = "jump"`` (default, :data:`DEFAULT_FORWARD_START`) starts the forward steps from
  D(dN_C) of eq 5.7 (exact at constant strain); ``"cycle1"`` is the literal text (eq 5.9 at N = 1, then
  eq 5.11). The thesis reports stable lives for dN_C < 1000 (5.6.1.1), which the literal start cannot give
  (at dN_C = 500 its first jump breaks every contact strained above 0.86 eps_max: the 4PB beam's life is
  about 500 cycles); so its own stability claim says its scheme did not start that way (docs/fatigue.md).
* ``"adaptive"``: the step that is exact at constant strain, D^(1-alpha) += (1-alpha) C eps_a^(1+beta) dN
  / (1+beta), from N = 0, with dN chosen at every step so that no contact's D grows by more than
  ``tol`` (or past 1: a contact reaching 1 lands on it exactly). Its only error is the change of the
  strain field during a step, which vanishes as tol -> 0.

Fully damaged contacts (D = 1) carry nothing and can leave particles without support; then K is singular.
Handling (``residual_stiffness``, a config key): the stiffness scale of a contact is max(1 - D, r) with r
= 1e-6 by default, so K stays regular (the pivot test of the solver keeps watching); a D = 1 contact then
carries at most r kn delta, and the force it carries is reported (``broken_force_fraction``: its share of
the sum of |contact forces|). With r = 0 the solver's structural checks refuse a singular system with
:class:`dem.solver.implicit.SingularSystemError` (never a silently wrong force) and the run stops there.

Outputs (:class:`FatigueResult`): per step N [cycles], F [N], F/F0, largest and mean D, number of D = 1
contacts; the cycles to reach ``stop_ratio`` (linear interpolation in N between the two steps around
it); D at the first step at or below each of ``snapshot_ratios``; solve and wall-time counters.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from dem.analysis import beam as curves
from dem.errors import ConfigError
from dem.laws import l2r

INTEGRATORS = ("forward", "adaptive")
FORWARD_STARTS = ("cycle1", "jump")
#: the start of the forward scheme (module docstring: the thesis's stable lives rule out "cycle1")
DEFAULT_FORWARD_START = "jump"


@dataclass
class FatigueParams:
    """L2R parameters (eq 5.6-5.11) and integration settings (module docstring).

    c [-], alpha [-], beta [-]; integrator "forward" | "adaptive"; dn_cycles: fixed jump dN_C of the
    forward scheme [cycles]; tol: largest D increment per adaptive step [-]; stop_ratio: stop once
    F/F0 <= this; max_steps, max_cycles: safety limits (the run stops, ``stopped_by`` says why);
    residual_stiffness: stiffness floor of D = 1 contacts [-]; snapshot_ratios: F/F0 levels whose
    damage field is kept; forward_start: "cycle1" | "jump".
    """

    c: float = 1e9
    alpha: float = -2.0
    beta: float = 3.0
    integrator: str = "adaptive"
    dn_cycles: float = 100.0
    tol: float = 0.05
    stop_ratio: float = 0.4
    max_steps: int = 200_000
    max_cycles: float = 1e9
    residual_stiffness: float = 1e-6
    snapshot_ratios: tuple = (0.7, 0.4)
    forward_start: str = DEFAULT_FORWARD_START

    def validate(self):
        l2r.check_parameters(self.c, self.alpha, self.beta)
        if self.integrator not in INTEGRATORS:
            raise ConfigError(f"integrator = {self.integrator!r}; allowed: {', '.join(INTEGRATORS)}")
        if self.forward_start not in FORWARD_STARTS:
            raise ConfigError(f"forward_start = {self.forward_start!r}; allowed: {', '.join(FORWARD_STARTS)}")
        if not (math.isfinite(self.dn_cycles) and self.dn_cycles >= 1):
            raise ConfigError(f"dn_cycles = {self.dn_cycles!r}; it must be >= 1 cycle")
        if not (0 < self.tol <= 1):
            raise ConfigError(f"tol = {self.tol!r}; the largest damage increment per step must be in (0, 1]")
        if not (0 < self.stop_ratio < 1):
            raise ConfigError(f"stop_ratio = {self.stop_ratio!r}; it must be in (0, 1)")
        if not (0 <= self.residual_stiffness < 1):
            raise ConfigError(f"residual_stiffness = {self.residual_stiffness!r}; it must be in [0, 1)")
        if not (int(self.max_steps) >= 1 and self.max_cycles > 0):
            raise ConfigError(f"max_steps = {self.max_steps!r}, max_cycles = {self.max_cycles!r}; both must be > 0")
        for r in self.snapshot_ratios:
            if not 0 < r < 1:
                raise ConfigError(f"snapshot_ratios: {r!r}; each must be in (0, 1)")
        return self


class ImplicitProblem:
    """A linear specimen solved by :class:`dem.solver.implicit.QuasiStaticSolver` at the imposed amplitude.

    solver: boundary conditions already set (prescribed displacements = the amplitude); measure(sol) ->
    the measured force [N]; active: per-contact damage switch (False: damage-free zone); method and
    warm_start: passed to ``solver.solve`` (default "extrapolate": CG starts from the linear extrapolation
    of the last two damage steps' solutions; True: from the last one).
    """

    def __init__(self, solver, measure, active=None, method="auto", warm_start="extrapolate"):
        self.solver = solver
        self.measure = measure
        c = solver.c
        self.m = c.m
        self.kn = c.kn
        self.ks = solver.ks_eff
        r = solver.p.r
        self.r_i = r[c.i]
        self.r_j = r[c.j]
        self.active = np.ones(self.m, bool) if active is None else np.asarray(active, bool).copy()
        if self.active.shape != (self.m,):
            raise ConfigError(f"active has shape {self.active.shape}; expected ({self.m},)")
        self.method = method
        self.warm_start = warm_start
        self.last = None

    def solve(self, scale):
        """(delta_n, delta_s [m] per contact, measured force [N], |fn| + |fs| per contact [N])."""
        sol = self.solver.solve(scale, method=self.method, warm_start=self.warm_start)
        self.last = sol
        dn, ds = self.solver.relative_displacements(sol)
        return dn, ds, float(self.measure(sol)), np.abs(sol.fn) + np.abs(sol.fs)


@dataclass
class FatigueResult:
    """History of one fatigue run (module docstring); arrays indexed by step (step 0: N = 0, D = 0)."""

    n_cycles: np.ndarray
    force: np.ndarray
    ratio: np.ndarray
    d_max: np.ndarray
    d_mean: np.ndarray
    n_broken: np.ndarray
    broken_force_fraction: np.ndarray
    cycles_to_stop: float
    stopped_by: str
    snapshots: dict = field(default_factory=dict)    # ratio -> (N [cycles], D array)
    damage: np.ndarray = None                         # final D
    eps0: np.ndarray = None                           # eps_a of the intact specimen
    n_solves: int = 0
    n_factorisations: int = 0
    cg_iterations: int = 0
    wall_s: float = 0.0
    cpu_s: float = 0.0                                # process CPU time of the integration [s]
    params: FatigueParams = None

    def cycles_at(self, ratio):
        """Cycles at which F/F0 first falls to ``ratio`` (linear in N between steps; nan if never)."""
        return curves.cycles_at(self.n_cycles, self.ratio, ratio)

    def curve_at(self, n_query):
        """F/F0 at the given cycles (linear interpolation; nan beyond the last step)."""
        return np.interp(n_query, self.n_cycles, self.ratio, right=np.nan)


def run_fatigue(problem, params: FatigueParams, damage=None, progress=None) -> FatigueResult:
    """Integrate the L2R damage of ``problem`` (an :class:`ImplicitProblem` or any object with the same
    ``m, kn, ks, r_i, r_j, active, solve(scale)``) until F/F0 <= stop_ratio (module docstring).

    damage: initial D (default 0). progress: callable(step, N, ratio) called after every solve; None: a
    terminal bar (:class:`dem.progress.FatigueBar`) when stderr is a terminal; False: nothing.
    Raises SingularSystemError (from the solver) when residual_stiffness = 0 and K becomes singular.
    """
    params.validate()
    bar = None
    if progress is None:
        from dem.progress import FatigueBar

        bar = FatigueBar(params.stop_ratio)
        progress = bar if bar.bar is not None else False
    try:
        return _run_fatigue(problem, params, damage, progress or None)
    finally:
        if bar is not None:
            bar.close()


def _run_fatigue(problem, params, damage, progress):
    t0 = time.perf_counter()
    c0 = time.process_time()
    m = problem.m
    d = np.zeros(m) if damage is None else np.array(damage, dtype=np.float64)
    active = np.asarray(problem.active, bool)
    eps = np.zeros(m)
    c, alpha, beta = float(params.c), float(params.alpha), float(params.beta)
    r_res = float(params.residual_stiffness)
    hist = {k: [] for k in ("n", "f", "dmax", "dmean", "nb", "bff")}
    snaps = {}
    pending = sorted(set(float(r) for r in params.snapshot_ratios), reverse=True)
    n_cycles = 0.0
    f0 = None
    step = 0
    stopped_by = "max_steps"
    n_solves = 0
    solver = getattr(problem, "solver", None)
    fact0 = getattr(solver, "n_factorisations", 0)
    cg_its = 0
    eps0 = None
    dmg = active.any()
    while True:
        scale = np.maximum(1.0 - d, r_res)
        dn, ds, f, fabs = problem.solve(scale)
        n_solves += 1
        last = getattr(problem, "last", None)
        cg_its += int(getattr(last, "cg_iterations", 0) or 0)
        l2r.equivalent_strains(dn, ds, problem.kn, problem.ks, problem.r_i, problem.r_j, eps)
        if f0 is None:
            if not (f != 0 and math.isfinite(f)):
                raise ConfigError(f"the intact specimen carries F0 = {f!r} N; the load does not reach the "
                                  f"measured supports")
            f0 = f
            eps0 = eps.copy()
        ratio = f / f0
        broken = d >= 1.0
        hist["n"].append(n_cycles)
        hist["f"].append(f)
        hist["dmax"].append(float(d.max(initial=0.0)))
        hist["dmean"].append(float(d.mean()) if m else 0.0)
        hist["nb"].append(int(broken.sum()))
        tot = float(fabs.sum())
        hist["bff"].append(float(fabs[broken].sum()) / tot if tot > 0 else 0.0)
        while pending and ratio <= pending[0]:
            snaps[pending.pop(0)] = (n_cycles, d.copy())
        if progress is not None:
            progress(step, n_cycles, ratio)
        if ratio <= params.stop_ratio:
            stopped_by = "stop_ratio"
            break
        if step >= params.max_steps:
            stopped_by = "max_steps"
            break
        if n_cycles >= params.max_cycles:
            stopped_by = "max_cycles"
            break
        switch = active & (d < 1.0)
        if not dmg or not switch.any():
            stopped_by = "no_damageable_contact"
            break
        # ---- damage step
        if params.integrator == "adaptive":
            dn_c = l2r.adaptive_cycles(d, eps, switch, float(params.tol), c, alpha, beta)
            if not math.isfinite(dn_c):
                stopped_by = "no_strained_contact"
                break
            l2r.update_damage(d, eps, switch, dn_c, 1, False, c, alpha, beta)
            # contacts that were meant to land on 1 exactly (rounding)
            d[switch & (d > 1.0 - 1e-9)] = 1.0
        elif step == 0:
            if params.forward_start == "cycle1":
                dn_c = 1.0
                l2r.update_damage(d, eps, switch, 1.0, 0, True, c, alpha, beta)
            else:
                dn_c = float(params.dn_cycles)
                l2r.update_damage(d, eps, switch, dn_c, 1, False, c, alpha, beta)
        else:
            dn_c = float(params.dn_cycles)
            l2r.update_damage(d, eps, switch, dn_c, 0, False, c, alpha, beta)
        n_cycles += dn_c
        step += 1
    n_arr = np.array(hist["n"])
    f_arr = np.array(hist["f"])
    ratio_arr = f_arr / f0
    res = FatigueResult(
        n_cycles=n_arr, force=f_arr, ratio=ratio_arr, d_max=np.array(hist["dmax"]),
        d_mean=np.array(hist["dmean"]), n_broken=np.array(hist["nb"], dtype=np.int64),
        broken_force_fraction=np.array(hist["bff"]),
        cycles_to_stop=curves.cycles_at(n_arr, ratio_arr, params.stop_ratio), stopped_by=stopped_by,
        snapshots=snaps, damage=d, eps0=eps0, n_solves=n_solves,
        n_factorisations=getattr(solver, "n_factorisations", 0) - fact0, cg_iterations=cg_its,
        wall_s=time.perf_counter() - t0, cpu_s=time.process_time() - c0, params=params)
    return res
