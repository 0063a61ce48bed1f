"""Block LDL^T solves and conjugate gradients on 3 x 3 particle blocks: the fast path of the implicit solver
(:mod:`dem.solver.implicit`, ``lu_solve="block"``).

Every particle has three degrees of freedom (x, y, rotation) and the stiffness couples them as dense 3 x 3
blocks, so the factor ``L`` of ``K = L D L^T`` is a matrix of dense 3 x 3 blocks too, provided the
ordering keeps a particle's three unknowns together. :class:`BlockPattern` therefore orders *particles*
(minimum degree on the particle graph, SuperLU's ``MMD_AT_PLUS_A`` applied to it), expands that order to
the degrees of freedom, and embeds the free-free block ``K_ff`` in the full 3n space with a decoupled unit
row for every prescribed degree of freedom (its unknown stays 0). SuperLU factorises that matrix in this
order (``permc_spec="NATURAL"``, diagonal pivots, symmetric mode), so ``P A P^T = L U`` with ``U = D L^T``
up to rounding (tests/test_block_ldl.py checks the solves against SciPy's). Only ``L`` (as 3 x 3 blocks)
and ``D`` are kept:

    solve:  y = P b;  y <- L^-1 y (block columns, scattered);  y <- D^-1 y;  y <- L^-T y (gathered);  x = P^T y

Against the row-oriented CSR substitutions over L and U of :mod:`dem.solver.triangular` (the reference
kept for the tests), the block substitutions read a third of the bytes (one index per 9 entries, L only)
and run nine-wide inner loops. :func:`pcg_block` runs the whole preconditioned conjugate-gradient loop
in that ordering (block matrix-vector product of ``K``, the two substitutions and the vector updates in
one Numba call), with the stopping test of :meth:`dem.solver.implicit.QuasiStaticSolver._pcg`, which
stays the reference.

When SuperLU does not keep the blocks aligned (its column post-order could in principle split a
particle's unknowns), :meth:`BlockLDL.factorise` returns None and the caller falls back to the CSR path.
"""
from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numba import njit


# --------------------------------------------------------------------------- kernels
@njit(cache=True)
def block_lower_solve(ptr, idx, blk, dblk, x):
    """In place: x <- L^-1 x, L unit lower-triangular in 3 x 3 blocks stored by block column (``blk[k]``
    is block (idx[k], J) for k in ptr[J]:ptr[J+1], all below the diagonal; ``dblk[J]`` the strictly lower
    part of the diagonal block J)."""
    nb = ptr.size - 1
    for jb in range(nb):
        b0 = 3 * jb
        a0 = x[b0]
        a1 = x[b0 + 1] - dblk[jb, 1, 0] * a0
        a2 = x[b0 + 2] - dblk[jb, 2, 0] * a0 - dblk[jb, 2, 1] * a1
        x[b0 + 1] = a1
        x[b0 + 2] = a2
        for k in range(ptr[jb], ptr[jb + 1]):
            i0 = 3 * idx[k]
            x[i0] -= blk[k, 0, 0] * a0 + blk[k, 0, 1] * a1 + blk[k, 0, 2] * a2
            x[i0 + 1] -= blk[k, 1, 0] * a0 + blk[k, 1, 1] * a1 + blk[k, 1, 2] * a2
            x[i0 + 2] -= blk[k, 2, 0] * a0 + blk[k, 2, 1] * a1 + blk[k, 2, 2] * a2


@njit(cache=True)
def block_upper_solve(ptr, idx, blk, dblk, inv_d, x):
    """In place: x <- L^-T D^-1 x for the L of :func:`block_lower_solve` and ``inv_d`` = 1 / D. The blocks are
    read in descending order (within a column too): one backward stream through memory, which the hardware
    prefetches better than forward runs inside the backward sweep over the columns."""
    nb = ptr.size - 1
    for jb in range(nb - 1, -1, -1):
        b0 = 3 * jb
        a0 = x[b0] * inv_d[b0]
        a1 = x[b0 + 1] * inv_d[b0 + 1]
        a2 = x[b0 + 2] * inv_d[b0 + 2]
        for k in range(ptr[jb + 1] - 1, ptr[jb] - 1, -1):
            i0 = 3 * idx[k]
            y0 = x[i0]
            y1 = x[i0 + 1]
            y2 = x[i0 + 2]
            a0 -= blk[k, 0, 0] * y0 + blk[k, 1, 0] * y1 + blk[k, 2, 0] * y2
            a1 -= blk[k, 0, 1] * y0 + blk[k, 1, 1] * y1 + blk[k, 2, 1] * y2
            a2 -= blk[k, 0, 2] * y0 + blk[k, 1, 2] * y1 + blk[k, 2, 2] * y2
        a1 -= dblk[jb, 2, 1] * a2
        a0 -= dblk[jb, 1, 0] * a1 + dblk[jb, 2, 0] * a2
        x[b0] = a0
        x[b0 + 1] = a1
        x[b0 + 2] = a2


@njit(cache=True)
def block_matvec(ptr, idx, blk, x, y):
    """y <- A x for A in 3 x 3 blocks stored by block row (``blk[k]`` is block (I, idx[k]))."""
    nb = ptr.size - 1
    for ib in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        for k in range(ptr[ib], ptr[ib + 1]):
            j0 = 3 * idx[k]
            x0 = x[j0]
            x1 = x[j0 + 1]
            x2 = x[j0 + 2]
            s0 += blk[k, 0, 0] * x0 + blk[k, 0, 1] * x1 + blk[k, 0, 2] * x2
            s1 += blk[k, 1, 0] * x0 + blk[k, 1, 1] * x1 + blk[k, 1, 2] * x2
            s2 += blk[k, 2, 0] * x0 + blk[k, 2, 1] * x1 + blk[k, 2, 2] * x2
        y[3 * ib] = s0
        y[3 * ib + 1] = s1
        y[3 * ib + 2] = s2


@njit(cache=True)
def _dot(a, b):
    s = 0.0
    for i in range(a.size):
        s += a[i] * b[i]
    return s


@njit(cache=True)
def pcg_block(a_ptr, a_idx, a_blk, l_ptr, l_idx, l_blk, l_dblk, inv_d, b, x, start_from_x, tol, maxiter):
    """Preconditioned conjugate gradients on A x = b (A in blocks by row, preconditioner L D L^T), in place
    on x. start_from_x: False starts from the preconditioner's solution of b. Stops when |r| <= tol.
    Returns the iterations (>= 0) on convergence, -1 when the search direction loses positive curvature
    or maxiter passes without convergence (the same test and count as QuasiStaticSolver._pcg)."""
    n = b.size
    if not start_from_x:
        for i in range(n):
            x[i] = b[i]
        block_lower_solve(l_ptr, l_idx, l_blk, l_dblk, x)
        block_upper_solve(l_ptr, l_idx, l_blk, l_dblk, inv_d, x)
    q = np.empty(n)
    block_matvec(a_ptr, a_idx, a_blk, x, q)
    r = b - q
    z = r.copy()
    block_lower_solve(l_ptr, l_idx, l_blk, l_dblk, z)
    block_upper_solve(l_ptr, l_idx, l_blk, l_dblk, inv_d, z)
    d = z.copy()
    rz = _dot(r, z)
    for it in range(1, maxiter + 1):
        if math.sqrt(_dot(r, r)) <= tol:
            return it - 1
        block_matvec(a_ptr, a_idx, a_blk, d, q)
        dq = _dot(d, q)
        if not dq > 0.0:
            return -1
        alpha = rz / dq
        for i in range(n):
            x[i] += alpha * d[i]
            r[i] -= alpha * q[i]
            z[i] = r[i]
        block_lower_solve(l_ptr, l_idx, l_blk, l_dblk, z)
        block_upper_solve(l_ptr, l_idx, l_blk, l_dblk, inv_d, z)
        rz_new = _dot(r, z)
        beta = rz_new / rz
        for i in range(n):
            d[i] = z[i] + beta * d[i]
        rz = rz_new
    if math.sqrt(_dot(r, r)) <= tol:
        for i in range(n):
            if not math.isfinite(x[i]):
                return -1
        return maxiter
    return -1


@njit(cache=True)
def _l_to_blocks(indptr, indices, data, nb):
    """Unit lower-triangular L (CSC, factor order) -> (ptr, idx, blk, dblk, ok): blocks below the diagonal
    by block column and the strictly lower parts of the diagonal blocks. ok is False when L has an entry
    above the diagonal inside a diagonal block (not a block factor)."""
    mark = np.full(nb, -1, np.int64)
    count = np.zeros(nb + 1, np.int64)
    for jb in range(nb):
        for c in range(3 * jb, 3 * jb + 3):
            for k in range(indptr[c], indptr[c + 1]):
                ib = indices[k] // 3
                if ib > jb and mark[ib] != jb:
                    mark[ib] = jb
                    count[jb + 1] += 1
    ptr = np.cumsum(count)
    idx = np.empty(ptr[nb], np.int32)
    blk = np.zeros((ptr[nb], 3, 3))
    dblk = np.zeros((nb, 3, 3))
    slot = np.full(nb, -1, np.int64)
    mark[:] = -1
    ok = True
    for jb in range(nb):
        nxt = ptr[jb]
        for c in range(3 * jb, 3 * jb + 3):
            cc = c - 3 * jb
            for k in range(indptr[c], indptr[c + 1]):
                row = indices[k]
                ib = row // 3
                rr = row - 3 * ib
                if ib > jb:
                    if mark[ib] != jb:
                        mark[ib] = jb
                        slot[ib] = nxt
                        idx[nxt] = ib
                        nxt += 1
                    blk[slot[ib], rr, cc] = data[k]
                elif ib == jb:
                    if rr > cc:
                        dblk[jb, rr, cc] = data[k]
                    elif rr < cc and data[k] != 0.0:
                        ok = False
    return ptr, idx, blk, dblk, ok


@njit(cache=True)
def _scatter(dst, pos, src):
    for k in range(pos.size):
        dst[pos[k]] = src[k]


# --------------------------------------------------------------------------- orderings and patterns
def particle_ordering(n_nodes, rows, cols):
    """Minimum-degree order of the particle graph with edges (rows[k], cols[k]): node at each position.

    SuperLU computes it (``MMD_AT_PLUS_A`` on a diagonally dominant matrix with that pattern; the
    factorisation of this small matrix is a by-product and is discarded)."""
    g = sp.coo_matrix((np.ones(rows.size), (rows, cols)), shape=(n_nodes, n_nodes)).tocsc()
    g = g + g.T
    g.data[:] = -1.0
    deg = -np.asarray(g.sum(axis=1)).ravel()
    g = (g + sp.diags(deg + 1.0)).tocsc()
    lu = spla.splu(g, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    return np.argsort(np.asarray(lu.perm_c))


class BlockPattern:
    """Everything about a free-free pattern that does not depend on the stiffness values.

    free: global degrees of freedom (3 per particle, particle-major) of the free unknowns; k_indptr,
    k_indices: CSC pattern of K_ff over them. Builds the particle ordering, the pattern of the embedded,
    permuted matrix handed to SuperLU and the map of K_ff's entries into it.
    """

    def __init__(self, n_nodes, free, k_indptr, k_indices):
        self.n_nodes = int(n_nodes)
        n3 = 3 * self.n_nodes
        self.free = np.asarray(free, np.int64)
        nf = self.free.size
        col = np.repeat(np.arange(nf), np.diff(k_indptr))
        g_row = self.free[np.asarray(k_indices, np.int64)]
        g_col = self.free[col]
        order = particle_ordering(self.n_nodes, g_row // 3, g_col // 3)
        dof_at = (3 * order[:, None] + np.arange(3)).ravel()
        self.pos = np.empty(n3, np.int64)
        self.pos[dof_at] = np.arange(n3)
        is_free = np.zeros(n3, bool)
        is_free[self.free] = True
        self.pres_pos = self.pos[~is_free]
        # SuperLU's matrix: K_ff's entries at (pos[row], pos[col]) and a unit diagonal for prescribed dofs
        r = np.concatenate([self.pos[g_row], self.pres_pos])
        c = np.concatenate([self.pos[g_col], self.pres_pos])
        perm = np.lexsort((r, c))
        self.a_perm = perm
        self.a_indices = r[perm].astype(np.int32)
        self.a_indptr = np.searchsorted(c[perm], np.arange(n3 + 1)).astype(np.int32)
        self.free_pos = self.pos[self.free]
        self._cg = {}

    def superlu_matrix(self, k_data, unit):
        data = np.concatenate([k_data, np.full(self.pres_pos.size, unit)])[self.a_perm]
        n3 = 3 * self.n_nodes
        return sp.csc_matrix((data, self.a_indices, self.a_indptr), shape=(n3, n3))

    def cg_pattern(self, fpos, k_indptr, k_indices):
        """Block-row pattern of K in the factor order ``fpos`` (dof -> factor position) and the map of
        K_ff's data into its (nblk, 3, 3) array (cached per ordering)."""
        key = fpos.tobytes()
        hit = self._cg.get(key)
        if hit is not None:
            return hit
        nf = self.free.size
        col = np.repeat(np.arange(nf), np.diff(k_indptr))
        fr = fpos[self.free[np.asarray(k_indices, np.int64)]]
        fc = fpos[self.free[col]]
        nb = self.n_nodes
        diag = np.arange(nb)
        bi = np.concatenate([fr // 3, diag])
        bj = np.concatenate([fc // 3, diag])
        keys, inv = np.unique(bi * nb + bj, return_inverse=True)
        inv = inv.ravel()
        ptr = np.searchsorted(keys // nb, np.arange(nb + 1)).astype(np.int64)
        idx = (keys % nb).astype(np.int32)
        kmap = inv[: fr.size] * 9 + 3 * (fr % 3) + (fc % 3)
        hit = (ptr, idx, kmap.astype(np.int64), keys.size)
        self._cg = {key: hit}
        return hit


class BlockLDL:
    """The block L D L^T of one K_ff (see the module docstring); ``solve(b)`` in the free unknowns,
    ``pivots`` (D of the free unknowns) for the caller's singularity test, ``pcg`` for the whole CG loop."""

    def __init__(self, pattern, k_indptr, k_indices, ptr, idx, blk, dblk, d, fpos):
        self.pattern = pattern
        self._k_pattern = (k_indptr, k_indices)
        self._l = (ptr, idx, blk, dblk)
        self._inv_d = 1.0 / d
        self.fpos = fpos
        self.free_fpos = fpos[pattern.free]
        self.n3 = d.size
        self.pivots = d[self.free_fpos]

    @classmethod
    def factorise(cls, pattern, k_ff):
        """Factorise K_ff (CSC on pattern's free unknowns); None when SuperLU's order splits a particle's
        block. Raises RuntimeError (SuperLU: exactly singular) like splu."""
        unit = float(np.abs(k_ff.diagonal()).mean()) if k_ff.shape[0] else 1.0
        a = pattern.superlu_matrix(k_ff.data, unit if unit > 0 else 1.0)
        lu = spla.splu(a, permc_spec="NATURAL", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
        perm_c = np.asarray(lu.perm_c, np.int64)
        if not np.array_equal(perm_c, np.asarray(lu.perm_r, np.int64)):
            return None
        fpos = perm_c[pattern.pos]   # dof -> factor position
        f3 = fpos.reshape(-1, 3)
        if not (np.all(f3[:, 0] % 3 == 0) and np.all(f3 - f3[:, :1] == np.arange(3))):
            return None
        low = lu.L
        ptr, idx, blk, dblk, ok = _l_to_blocks(low.indptr.astype(np.int64), low.indices.astype(np.int64),
                                               low.data, pattern.n_nodes)
        if not ok:
            return None
        d = np.asarray(lu.U.diagonal(), np.float64).copy()
        return cls(pattern, k_ff.indptr, k_ff.indices, ptr, idx, blk, dblk, d, fpos)

    def _to_factor(self, v):
        y = np.zeros(self.n3)
        y[self.free_fpos] = v
        return y

    def solve(self, b):
        """x = K_ff^-1 b (the factorised matrix) for b over the free unknowns."""
        y = self._to_factor(np.asarray(b, np.float64))
        ptr, idx, blk, dblk = self._l
        block_lower_solve(ptr, idx, blk, dblk, y)
        block_upper_solve(ptr, idx, blk, dblk, self._inv_d, y)
        return y[self.free_fpos]

    def pcg(self, k_ff, rhs, x0, tol, maxiter):
        """Conjugate gradients on k_ff u = rhs (same pattern as the factorised matrix) preconditioned by this
        factorisation: (u or None, iterations), as QuasiStaticSolver._pcg."""
        a_ptr, a_idx, kmap, nblk = self.pattern.cg_pattern(self.fpos, *self._k_pattern)
        if k_ff.nnz != kmap.size:
            raise ValueError(f"pcg: K_ff has {k_ff.nnz} entries; the factorised pattern has {kmap.size}")
        a_blk = np.zeros((nblk, 3, 3))
        _scatter(a_blk.reshape(-1), kmap, k_ff.data)
        b = self._to_factor(rhs)
        x = self._to_factor(x0) if x0 is not None else np.zeros(self.n3)
        ptr, idx, blk, dblk = self._l
        it = pcg_block(a_ptr, a_idx, a_blk, ptr, idx, blk, dblk, self._inv_d, b, x, x0 is not None,
                       float(tol), int(maxiter))
        if it < 0:
            return None, maxiter
        return x[self.free_fpos], it
