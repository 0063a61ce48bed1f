"""Triangular solves with a SuperLU factorisation's L and U in Numba: the CG preconditioner of the
implicit solver (:mod:`dem.solver.implicit`).

SciPy's ``SuperLU.solve`` is supernodal; on the 2D contact networks of this project its supernodes are
small, and its solve dominates a fatigue damage step. The same two substitutions over plain arrays are
several times faster; row-oriented (CSR, each unknown gathered in a register) beats column-oriented (CSC,
scattered updates), which is why they are kept row-oriented. :class:`LUSolve` keeps L (unit lower) and U
(upper) of ``scipy.sparse.linalg.splu`` as CSR arrays and solves ``A x = b`` from

    Pr A Pc = L U   (SciPy's convention; Pr[perm_r[j], j] = 1, Pc[i, perm_c[i]] = 1)
    x = Pc U^-1 L^-1 Pr b:   y[perm_r] = b;  y <- L^-1 y;  y <- U^-1 y;  x = y[perm_c]

``SuperLU.solve`` stays the reference (tests/test_triangular.py compares the two).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numba import njit


@njit(cache=True)
def unit_lower_solve_csr(indptr, indices, data, x):
    """In place: x <- L^-1 x for unit lower-triangular L in CSR holding its strictly lower entries
    (row-oriented: each x[i] is gathered in a register and written once)."""
    n = x.size
    for i in range(n):
        acc = x[i]
        for k in range(indptr[i], indptr[i + 1]):
            acc -= data[k] * x[indices[k]]
        x[i] = acc


@njit(cache=True)
def upper_solve_csr(indptr, indices, data, inv_diag, x):
    """In place: x <- U^-1 x for upper-triangular U in CSR holding its strictly upper entries, with
    ``inv_diag`` = 1 / diagonal of U."""
    n = x.size
    for i in range(n - 1, -1, -1):
        acc = x[i]
        for k in range(indptr[i], indptr[i + 1]):
            acc -= data[k] * x[indices[k]]
        x[i] = acc * inv_diag[i]


def _strict(m, lower):
    """CSR arrays (int32 column indices: less memory traffic) of the strictly lower (or upper) part of the
    sparse matrix m, and m's diagonal."""
    m = sp.csr_matrix(m)
    m.sort_indices()
    n = m.shape[0]
    row = np.repeat(np.arange(n, dtype=np.int64), np.diff(m.indptr))
    col = m.indices.astype(np.int64)
    keep = col < row if lower else col > row
    new_ptr = np.zeros(n + 1, np.int64)
    np.cumsum(np.bincount(row[keep], minlength=n), out=new_ptr[1:])
    diag = np.zeros(n)
    on = col == row
    diag[row[on]] = m.data[on]
    arrays = (new_ptr, col[keep].astype(np.int32), m.data[keep].astype(np.float64))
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
        unit_lower_solve_csr(*self._l, y)
        upper_solve_csr(*self._u, self._inv_d, y)
        return y[self.perm_c]
