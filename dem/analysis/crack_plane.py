"""Energy a straight crack releases in a cohesive packing: the contacts that cross the crack plane.

With the cohesive law of thesis Section 4.3.1 each contact dissipates U_c = G_c t min(R_i, R_j) (eq 4.12,
4.13) when it fails. A crack that runs straight along the plane x = x0 breaks exactly the contacts whose
line of centres crosses that plane, so it releases per unit crack area

    G_straight / G_c = sum_crossing min(R_i, R_j) / length          [-]

This is a property of the packing alone (its coordination number, solid fraction and size spread), not
of the loading: for a square lattice of equal disks it is 1/2, for a hexagonal lattice 2/sqrt(3) = 1.155
(rows along the crack: one row-bond and one diagonal bond cross per row spacing sqrt(3) R), for an
isotropic random packing about 2 Z phi <min R>/(pi^2 <R>) (Z bonds per particle, phi solid fraction). A
measured G_IC above G_straight comes from a rough crack path, damage off the path and damping. Used to
read the interface WST's G_IC/G_int (docs/cohesive.md). With the other reading of eq 4.13
(``energy_width = "diameter"``, :mod:`dem.laws.cohesive`: U_c = G_c 2 t min(R_i, R_j)) every ratio doubles.

The same plane carries the load: :func:`plane_force_profile` adds up, per bin of height, the horizontal
force of the contacts that cross it, the DEM's counterpart of the interface model's spring forces
(thesis 4.4.3), recorded along the cohesive WST and DTT runs (``profile_bins``,
:func:`dem.experiments.wst_cohesive.run_cohesive`).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit


def crossing_contacts(x, y, ci, cj, x0, y_max=np.inf, y_min=-np.inf):
    """Mask of the contacts whose line of centres crosses x = x0 with the lower centre in [y_min, y_max]."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    ylow = np.minimum(y[ci], y[cj])
    return ((x[ci] - x0) * (x[cj] - x0) < 0) & (ylow <= y_max) & (ylow >= y_min)


def straight_crack_release_ratio(r, ci, cj, crossing, length) -> float:
    """G_straight / G_c = sum over the crossing contacts of min(R_i, R_j) / length [-] (length in m)."""
    if not length > 0:
        raise ValueError(f"length = {length!r} m; it must be > 0")
    r = np.asarray(r, float)
    return float(np.minimum(r[ci], r[cj])[crossing].sum() / length)


@njit(cache=True)
def plane_force_profile(ci, cj, fn, fs, x, y, x0, y_lo, y_hi, n_bins):
    """Horizontal force carried across the plane x = x0, per bin of height [N] (n_bins equal bins on
    [y_lo, y_hi) [m]): for each contact whose line of centres crosses the plane (current positions), the
    x component of the force its right-hand particle exerts on its left-hand one (> 0: tension, the
    plane's halves pulled together), binned at the height where the line of centres crosses x0.

    Contact forces as in :class:`dem.state.Contacts`: fn, fs on particle i, normal n from i to j, tangent
    t = (-n_y, n_x). In a quasi-static state the sum over the bins is the horizontal force that opens the
    plane (F_h of a WST or DTT). Returns (forces per bin [N], number of crossing contacts per bin)."""
    out = np.zeros(n_bins)
    count = np.zeros(n_bins, np.int64)
    width = (y_hi - y_lo) / n_bins
    for k in range(ci.shape[0]):
        i = ci[k]
        j = cj[k]
        si = x[i] - x0
        sj = x[j] - x0
        if si * sj >= 0.0:
            continue
        dx = x[j] - x[i]
        dy = y[j] - y[i]
        yc = y[i] + dy * (x0 - x[i]) / dx
        b = int(math.floor((yc - y_lo) / width))
        if b < 0 or b >= n_bins:
            continue
        d = math.sqrt(dx * dx + dy * dy)
        fx_i = (fn[k] * dx - fs[k] * dy) / d  # (fn n + fs t) . e_x on particle i
        out[b] += fx_i if si < 0.0 else -fx_i  # on the left-hand particle
        count[b] += 1
    return out, count


def plane_force_profile_reference(ci, cj, fn, fs, x, y, x0, y_lo, y_hi, n_bins):
    """NumPy reference of :func:`plane_force_profile`."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    si, sj = x[ci] - x0, x[cj] - x0
    cross = si * sj < 0
    dx, dy = (x[cj] - x[ci])[cross], (y[cj] - y[ci])[cross]
    yc = y[ci][cross] + dy * (x0 - x[ci][cross]) / dx
    d = np.hypot(dx, dy)
    fx_i = (fn[cross] * dx - fs[cross] * dy) / d
    f_left = np.where(si[cross] < 0, fx_i, -fx_i)
    inside = (yc >= y_lo) & (yc < y_hi)
    b = np.clip(np.floor((yc - y_lo) / ((y_hi - y_lo) / n_bins)).astype(np.int64), 0, n_bins - 1)
    return (np.bincount(b[inside], weights=f_left[inside], minlength=n_bins),
            np.bincount(b[inside], minlength=n_bins))
