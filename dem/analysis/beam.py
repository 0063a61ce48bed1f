"""Analysis of fatigue curves F/F0(N_C) (thesis Sections 5.5.2, 5.6, 5.7): symmetry, collapses, averaging
at equal stiffness fraction, fatigue life. Pure functions of arrays; no I/O."""
from __future__ import annotations

import numpy as np


def cycles_at(n_cycles, ratio, level):
    """First N at which the (decreasing) curve reaches ``level`` (linear between points; nan if never)."""
    n = np.asarray(n_cycles, float)
    r = np.asarray(ratio, float)
    below = np.nonzero(r <= level)[0]
    if below.size == 0:
        return float("nan")
    k = int(below[0])
    if k == 0:
        return float(n[0])
    w = (r[k - 1] - level) / (r[k - 1] - r[k]) if r[k - 1] != r[k] else 1.0
    return float(n[k - 1] + w * (n[k] - n[k - 1]))


def curve_difference(n_a, r_a, n_b, r_b, n_grid=400):
    """Largest |r_a - r_b| over the common range of N (both curves interpolated linearly in N)."""
    hi = min(np.max(n_a), np.max(n_b))
    grid = np.linspace(0.0, hi, n_grid)
    return float(np.max(np.abs(np.interp(grid, n_a, r_a) - np.interp(grid, n_b, r_b))))


def collapse_spread(curves, scales, n_grid=400):
    """Largest spread (max - min) of F/F0 between curves plotted against scale_k * N (Figures 5.14, 5.20).

    curves: list of (n_cycles, ratio); scales: the factor of each (C, or eps_max^(1+beta)).
    Evaluated over the common range of the scaled abscissa.
    """
    xs = [np.asarray(n, float) * s for (n, _), s in zip(curves, scales)]
    hi = min(float(x.max()) for x in xs)
    grid = np.linspace(0.0, hi, n_grid)
    ys = np.array([np.interp(grid, x, r) for x, (_, r) in zip(xs, curves)])
    return float(np.max(ys.max(axis=0) - ys.min(axis=0)))


def mean_at_equal_ratio(curves, levels):
    """Section 5.7: N_C averaged over samples at equal F/F0. curves: list of (n, ratio); levels: the F/F0
    values (decreasing). Returns the mean N at each level (nan where a sample never reaches it)."""
    out = []
    for lv in levels:
        out.append(float(np.mean([cycles_at(n, r, lv) for n, r in curves])))
    return np.array(out)


def normalised_cycles(n_cycles, ratio, level=0.4):
    """Eq 5.16: N_C / N_C,0.4."""
    return np.asarray(n_cycles, float) / cycles_at(n_cycles, ratio, level)
