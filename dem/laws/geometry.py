"""Contact kinematics of two disks (thesis Figure 3.1c), shared by every law.

Sign convention and units: see :mod:`dem.laws`.
"""
import math

from numba import njit


@njit(cache=True)
def kinematics(xi, yi, xj, yj, ri, rj):
    """Return (nx, ny, d, delta_n, a_i, a_j) of the pair.

    n points from i to j, d is the centre distance [m], delta_n = d - (ri + rj) [m] (> 0 open),
    a_i = ri + delta_n / 2 and a_j = rj + delta_n / 2 are the lever arms to the contact point [m].
    """
    dx = xj - xi
    dy = yj - yi
    d = math.sqrt(dx * dx + dy * dy)
    nx = dx / d
    ny = dy / d
    delta_n = d - (ri + rj)
    return nx, ny, d, delta_n, ri + 0.5 * delta_n, rj + 0.5 * delta_n


@njit(cache=True)
def relative_velocity(nx, ny, vxi, vyi, wi, vxj, vyj, wj, a_i, a_j):
    """Relative velocity of j's contact point with respect to i's: (normal, tangential) [m/s]."""
    dvx = vxj - vxi
    dvy = vyj - vyi
    vn = dvx * nx + dvy * ny
    vt = -dvx * ny + dvy * nx - wi * a_i - wj * a_j
    return vn, vt
