"""Cyclic tension-compression fatigue test with the L2R law (thesis Section 5.4, Figures 5.7-5.9).

A rectangular bonded bar (:func:`dem.specimens.beam.tension_compression_layout`), length 320 mm so that
delta_h,max = 0.048 mm gives 150 um/m; the left end is held in x, the right end moved by delta_h (the
static-loading hypothesis, 5.3.2.3: the amplitude of the centred cycle); F_h = horizontal support force on
the right end. *Choice*: the thesis does not print the width (Figure 5.7a is not in the text); we take
80 mm (a quarter of the length), a config key. Damage is active everywhere.

Phases (Figure 5.8): the single-contact law 1 - D(N) of eq 5.7 is convex in N everywhere (two regimes);
a sample shows a third phase when F_h/F_h0 turns concave. :func:`curvature_phases` counts the sign
changes of the curvature of F_h/F_h0(N_C), smoothed over ``window`` points of a uniform N grid, and
reports where they are.
"""
from __future__ import annotations

import math

import numpy as np

from dem.errors import ConfigError
from dem.experiments.fatigue4pb import SOLVER_OPTIONS, prune_loose
from dem.solver.fatigue_cycles import FatigueParams, ImplicitProblem, run_fatigue
from dem.specimens.beam import tension_compression_layout


def setup_tc(particles, *, e_cmod, k_ratio, eps_max=150e-6, direction=1.0, bond_gap=None, band=None):
    """Build the fatigue problem of one tension-compression bar. Returns (problem, info)."""
    from dem.solver.implicit import QuasiStaticSolver

    if not (math.isfinite(eps_max) and eps_max > 0):
        raise ConfigError(f"eps_max = {eps_max!r}; it must be > 0 (a strain, e.g. 150e-6)")
    p, c, n_removed = prune_loose(particles, e_cmod, k_ratio, bond_gap)
    lay = tension_compression_layout(p, c, band=band)
    dh = float(direction) * eps_max * lay["length"]
    s = QuasiStaticSolver(p, c, **SOLVER_OPTIONS)
    s.add_group("left", lay["left"])
    s.add_group("right", lay["right"])
    s.add_group("pin", [lay["pin"]])
    s.prescribe("left", ux=0.0)
    s.prescribe("right", ux=dh)
    s.prescribe("pin", uy=0.0)

    def measure(sol):
        return -sol.reaction("right")[0]

    info = {"delta_h": dh, "eps_max": eps_max, "n_particles": p.n, "n_removed": n_removed, "n_contacts": c.m,
            "length": lay["length"], "width": lay["width"], "layout": lay, "contacts": c, "particles": p}
    return ImplicitProblem(s, measure), info


def run_tc(particles, params: FatigueParams, **kw):
    params.validate()
    problem, info = setup_tc(particles, **kw)
    return run_fatigue(problem, params), info


def curvature_phases(n_cycles, ratio, n_grid=100, half_window=10, min_run=15, rel_threshold=0.02):
    """Phases of F/F0(N_C) counted as the thesis counts them (Section 5.4, Figure 5.8).

    The L2R law alone, 1 - D(N) of eq 5.7, is convex in N everywhere and the thesis calls that two phases
    (I: fast initial decrease, II: stable decrease); a third phase is an accelerating decrease, i.e. the
    curve turning concave. We count ``2 + the number of convex-to-concave changes`` of the curvature.
    Curvature: on a uniform grid of n_grid points over [0, N_end], the second derivative of a local
    quadratic least-squares fit over +-half_window points (a Savitzky-Golay filter, which removes the
    steps that single contact failures make); signs with |d2| < rel_threshold max|d2| are neutral and runs
    of one sign shorter than min_run grid points are merged into their neighbours.
    Returns (number of phases, N at each convex-to-concave change).
    """
    n = np.asarray(n_cycles, float)
    r = np.asarray(ratio, float)
    if n.size < 5 or not n[-1] > n[0]:
        return 2, []
    grid = np.linspace(n[0], n[-1], n_grid)
    y = np.interp(grid, n, r)
    d2 = np.empty(n_grid)
    for k in range(n_grid):
        lo, hi = max(0, k - half_window), min(n_grid, k + half_window + 1)
        t = (grid[lo:hi] - grid[k]) / (grid[-1] - grid[0])
        d2[k] = 2.0 * np.polyfit(t, y[lo:hi], 2)[0]
    scale = float(np.max(np.abs(d2)))
    sign = np.where(np.abs(d2) > rel_threshold * scale, np.sign(d2), 0.0)
    # runs of equal sign; short runs take the sign of the previous run
    runs = []
    for s_ in sign:
        if runs and runs[-1][0] == s_:
            runs[-1][1] += 1
        else:
            runs.append([s_, 1])
    merged = []
    for s_, length in runs:
        if s_ == 0 or (length < min_run and merged):
            if merged:
                merged[-1][1] += length
            continue
        if merged and merged[-1][0] == s_:
            merged[-1][1] += length
        else:
            merged.append([s_, length])
    changes = []
    pos = 0
    for a, b in zip(merged[:-1], merged[1:]):
        pos += a[1]
        if a[0] > 0 > b[0]:
            changes.append(float(grid[min(pos, n_grid - 1)]))
    return 2 + len(changes), changes
