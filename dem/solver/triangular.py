"""Triangular solves with a SuperLU factorisation's L and U in Numba: the CG preconditioner of the
implicit solver (:mod:`dem.solver.implicit`).

SciPy's ``SuperLU.solve`` is supernodal; on the 2D contact networks of this project (24,112 free degrees
of freedom and 1.5e6 entries in L + U for the thesis-scale 4PB beam) its supernodes are small and one
solve measured 10-14 ms, 85 % of a fatigue damage step (docs/fatigue.md, benchmarks/README.md). The same
two substitutions over plain CSC arrays take a few milliseconds. :class:`LUSolve` keeps L (unit lower)
and U (upper) of ``scipy.sparse.linalg.splu`` as CSC arrays and solves ``A x = b`` from

    Pr A Pc = L U   (SciPy's convention; Pr[perm_r[j], j] = 1, Pc[i, perm_c[i]] = 1)
    x = Pc U^-1 L^-1 Pr b:   y[perm_r] = b;  y <- L^-1 y;  y <- U^-1 y;  x = y[perm_c]

``SuperLU.solve`` stays the reference (tests/test_triangular.py compares the two).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numba import njit


@njit(cache=True)
def unit_lower_solve_csc(indptr, indices, data, x):
    """In place: x <- L^-1 x for unit lower-triangular L in CSC holding its strictly lower entries."""
    n = x.size
    for j in range(n):
        xj = x[j]
        if xj != 0.0:
            for k in range(indptr[j], indptr[j + 1]):
                x[indices[k]] -= data[k] * xj


@njit(cache=True)
def upper_solve_csc(indptr, indices, data, inv_diag, x):
    """In place: x <- U^-1 x for upper-triangular U in CSC holding its strictly upper entries, with
    ``inv_diag`` = 1 / diagonal of U."""
    n = x.size
    for j in range(n - 1, -1, -1):
        xj = x[j] * inv_diag[j]
        x[j] = xj
        if xj != 0.0:
            for k in range(indptr[j], indptr[j + 1]):
                x[indices[k]] -= data[k] * xj


def _strict(m, lower):
    """CSC arrays (int32 indices: less memory traffic) of the strictly lower (or upper) part of the CSC
    matrix m, and m's diagonal."""
    m = m.tocsc()
    n = m.shape[1]
    indptr, indices = m.indptr, m.indices
    col = np.repeat(np.arange(n, dtype=indices.dtype), np.diff(indptr))
    keep = indices > col if lower else indices < col
    counts = np.add.reduceat(keep.astype(np.int64), indptr[:-1]) if keep.size else np.zeros(n, np.int64)
    counts[np.diff(indptr) == 0] = 0  # reduceat returns the next element for empty columns
    new_ptr = np.zeros(n + 1, np.int64)
    np.cumsum(counts, out=new_ptr[1:])
    diag = np.zeros(n)
    on = indices == col
    diag[col[on]] = m.data[on]
    arrays = (new_ptr, indices[keep].astype(np.int32), m.data[keep].astype(np.float64))
    return arrays, diag


class LUSolve:
    """``solve(b)`` with the L, U, perm_r, perm_c of a SuperLU object, by Numba substitutions."""

    def __init__(self, lu):
        self._l, l_diag = _strict(lu.L, lower=True)
        if not np.all(l_diag == 1.0):
            raise ValueError("L is not unit lower-triangular")
        self._u, self._d = _strict(lu.U, lower=False)
        if not np.all(np.isfinite(self._d)) or np.any(self._d == 0.0):
            raise ValueError("U has a zero or non-finite pivot")
        self._inv_d = 1.0 / self._d
        self.perm_r = np.asarray(lu.perm_r, dtype=np.int64)
        self.perm_c = np.asarray(lu.perm_c, dtype=np.int64)
        self.shape = lu.shape
        self.U = lu.U  # the pivot checks of the caller read U's diagonal

    def solve(self, b):
        b = np.asarray(b, dtype=np.float64)
        y = np.empty_like(b)
        y[self.perm_r] = b
        unit_lower_solve_csc(*self._l, y)
        upper_solve_csc(*self._u, self._inv_d, y)
        return y[self.perm_c]
