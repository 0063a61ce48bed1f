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
"""
from __future__ import annotations

import numpy as np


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
