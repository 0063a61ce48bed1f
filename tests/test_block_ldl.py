"""The block L D L^T of dem.solver.block_ldl against SciPy (spsolve, SuperLU) and the Python CG reference."""
import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from dem.solver.block_ldl import BlockLDL, BlockPattern, _l_to_blocks


def _particle_matrix(n_nodes, seed):
    """SPD stiffness of a random particle graph: every edge a rank-2 PSD 3 x 3 coupling (like a contact),
    plus a small diagonal; 3 unknowns per particle, particle-major."""
    rng = np.random.default_rng(seed)
    rows, cols, vals = [], [], []
    for a in range(n_nodes):
        for b in rng.choice(n_nodes, 3, replace=False):
            if a == b:
                continue
            bn = np.zeros(3 * n_nodes)
            bs = np.zeros(3 * n_nodes)
            bn[3 * a:3 * a + 3] = rng.standard_normal(3) * [1, 1, 0]
            bn[3 * b:3 * b + 3] = -bn[3 * a:3 * a + 3]
            bs[3 * a:3 * a + 3] = rng.standard_normal(3)
            bs[3 * b:3 * b + 3] = rng.standard_normal(3)
            for v in (bn, bs):
                nz = np.nonzero(v)[0]
                rr, cc = np.meshgrid(nz, nz, indexing="ij")
                rows.append(rr.ravel())
                cols.append(cc.ravel())
                vals.append(np.outer(v[nz], v[nz]).ravel() * rng.uniform(0.5, 2.0))
    k = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(3 * n_nodes, 3 * n_nodes)).tocsc()
    return (k + 0.05 * sp.identity(3 * n_nodes)).tocsc()


def _free_block(k, n_nodes, seed):
    rng = np.random.default_rng(seed)
    free = np.sort(rng.choice(3 * n_nodes, 3 * n_nodes - 7, replace=False))  # 7 prescribed unknowns
    kff = k[free][:, free].tocsc()
    kff.sort_indices()
    return free, kff


@pytest.mark.parametrize("n_nodes, seed", [(12, 1), (150, 2)])
def test_block_solve_matches_spsolve(n_nodes, seed):
    k = _particle_matrix(n_nodes, seed)
    free, kff = _free_block(k, n_nodes, seed)
    pat = BlockPattern(n_nodes, free, kff.indptr, kff.indices)
    fact = BlockLDL.factorise(pat, kff)
    assert fact is not None
    b = np.random.default_rng(seed + 5).standard_normal(free.size)
    x = fact.solve(b)
    ref = spla.spsolve(kff, b)
    assert np.abs(x - ref).max() <= 1e-10 * np.abs(ref).max()
    # the pivots are those of an L D L^T of K_ff: their product is det(K_ff)
    sign, logdet = np.linalg.slogdet(kff.toarray())
    assert sign > 0 and np.isclose(np.log(fact.pivots).sum(), logdet, rtol=1e-10)


def test_block_cg_converges_with_an_old_factorisation_like_the_reference():
    from dem.solver.implicit import QuasiStaticSolver

    n_nodes = 150
    k = _particle_matrix(n_nodes, 3)
    free, kff = _free_block(k, n_nodes, 3)
    pat = BlockPattern(n_nodes, free, kff.indptr, kff.indices)
    fact = BlockLDL.factorise(pat, kff)
    rng = np.random.default_rng(4)
    k2 = kff.copy()
    k2.data = k2.data * (1.0 + 0.05 * rng.random(k2.nnz))  # a nearby matrix, same pattern
    k2 = ((k2 + k2.T) * 0.5).tocsc()
    k2.sort_indices()
    assert np.array_equal(k2.indices, kff.indices)
    b = rng.standard_normal(free.size)
    bnorm = np.linalg.norm(b)
    for x0 in (None, np.zeros(free.size)):
        x, it = fact.pcg(k2, b, x0, 1e-12 * bnorm, 50)
        assert x is not None and 1 < it < 50
        assert np.linalg.norm(k2 @ x - b) <= 1e-12 * bnorm
    # the Python loop of QuasiStaticSolver._pcg with SuperLU's factorisation of the same K_ff: same count
    lu = spla.splu(kff, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    ref = QuasiStaticSolver.__new__(QuasiStaticSolver)
    ref.cg_rtol, ref.refactor_iters = 1e-12, 12
    x_ref, it_ref = QuasiStaticSolver._pcg(ref, k2, b, lu)
    x_blk, it_blk = fact.pcg(k2, b, None, 1e-12 * bnorm, 50)
    assert abs(it_ref - it_blk) <= 1 and np.abs(x_ref - x_blk).max() <= 1e-9 * np.abs(x_ref).max()


def test_block_cg_refuses_an_indefinite_matrix():
    n_nodes = 12
    k = _particle_matrix(n_nodes, 5)
    free, kff = _free_block(k, n_nodes, 5)
    fact = BlockLDL.factorise(BlockPattern(n_nodes, free, kff.indptr, kff.indices), kff)
    bad = kff.copy()
    bad.data = -bad.data                       # negative definite: no positive curvature
    x, _ = fact.pcg(bad, np.ones(free.size), None, 1e-12, 50)
    assert x is None


def test_l_to_blocks_rejects_a_factor_that_is_not_block_lower():
    # 2 blocks; an entry above the diagonal inside diagonal block 0 (row 0, column 1)
    dense = np.eye(6)
    dense[4, 1] = 0.5
    dense[0, 1] = 0.25
    m = sp.csc_matrix(dense)
    *_, ok = _l_to_blocks(m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data, 2)
    assert not ok
    dense[0, 1] = 0.0
    m = sp.csc_matrix(dense)
    ptr, idx, blk, dblk, ok = _l_to_blocks(m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data, 2)
    assert ok and list(ptr) == [0, 1, 1] and list(idx) == [1] and blk[0, 1, 1] == 0.5
