"""Energies of the current configuration [J], evaluated from the geometry (not from stored forces).

Used by the divergence check: at the start of a run the stored contact forces may be stale (a new or
rescaled packing), so the potential energy is computed from the positions.
"""
import numpy as np
from numba import njit

from dem.laws import BAR, BOND, COHESIVE, LINEAR
from dem.laws.bar import REST_LENGTH
from dem.laws.geometry import kinematics


@njit(cache=True)
def potential_energy(x, y, r, ci, cj, law, kn, ks, fs, param, wnx, wny, woff, wkn):
    """Elastic energy of contacts (normal from the geometry, shear from the stored fs) and walls [J]."""
    e = 0.0
    for c in range(ci.size):
        i = ci[c]
        j = cj[c]
        nx, ny, d, delta_n, a_i, a_j = kinematics(x[i], y[i], x[j], y[j], r[i], r[j])
        lw = law[c]
        if lw == BOND:
            e += 0.5 * kn[c] * delta_n * delta_n
        elif lw == LINEAR:
            if delta_n < 0.0:
                e += 0.5 * kn[c] * delta_n * delta_n
        elif lw == COHESIVE:
            # undamaged spring (an upper bound of the secant (1 - D) kn energy): this feeds only the
            # energy budget of the divergence check
            e += 0.5 * kn[c] * delta_n * delta_n
        elif lw == BAR:
            s = d - param[c, REST_LENGTH]
            e += 0.5 * kn[c] * s * s
        if ks[c] > 0.0 and lw != BAR:
            e += 0.5 * fs[c] * fs[c] / ks[c]
    for p in range(x.size):
        for k in range(wnx.size):
            gap = wnx[k] * x[p] + wny[k] * y[p] - woff[k] - r[p]
            if gap < 0.0:
                e += 0.5 * wkn[k] * gap * gap
    return e


def kinetic_energy(mass, inertia, vx, vy, omega) -> float:
    return float(0.5 * np.sum(mass * (vx**2 + vy**2)) + 0.5 * np.sum(inertia * omega**2))
