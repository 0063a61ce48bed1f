"""Elastic bar between two particles (fiber-glass yarn, thesis Section 5.8.1, eq 5.17).

A bar works in tension and compression along the line of centres: ``fn = kn * (d - l0)`` with ``l0`` the
rest length (stored in ``param[:, 0]``) and ``kn = E_f A_f / l0``; it carries no shear and no moment, never
breaks and is never created by detection (it is a persistent element). Units: N, m.
"""
from numba import njit


@njit(cache=True)
def normal_force(kn, d, l0):
    """Axial force [N] on particle i along n (> 0 tension) at centre distance d [m], rest length l0 [m]."""
    return kn * (d - l0)
