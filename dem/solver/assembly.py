"""Numba scatter of the contact stiffnesses into a fixed CSC pattern (the implicit solver's K_ff).

``K = sum_c s_c (kn_c B_n^T B_n + ks_c B_s^T B_s)`` (:mod:`dem.solver.implicit`): each contact adds a 6 x 6
block; ``pos[c, a, b]`` is the position of its entry (a, b) in the CSC data array of the free-free block,
-1 where a row or column is prescribed. The reference is the NumPy ``bincount`` over the same map
(``QuasiStaticSolver._free_stiffness_reference``); this loop avoids the (m, 6, 6) temporaries, which cost
10 ms per damage step on the thesis-scale 4PB beam (15,901 contacts).
"""
import numpy as np
from numba import njit


@njit(cache=True)
def scatter_stiffness(pos, kn, ks, pn, ps, nnz):
    """CSC data [N/m] of sum_c kn[c] pn[c] + ks[c] ps[c] over the entries with pos >= 0."""
    data = np.zeros(nnz)
    m = kn.size
    for c in range(m):
        a_n = kn[c]
        a_s = ks[c]
        if a_n == 0.0 and a_s == 0.0:
            continue
        for a in range(6):
            for b in range(6):
                k = pos[c, a, b]
                if k >= 0:
                    data[k] += a_n * pn[c, a, b] + a_s * ps[c, a, b]
    return data
