"""The Numba substitutions of dem.solver.triangular against SuperLU's own solve (the reference)."""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from dem.solver.triangular import LUSolve


def _spd(n, seed):
    rng = np.random.default_rng(seed)
    a = sp.random(n, n, density=0.05, random_state=rng, format="csr")
    return (a @ a.T + sp.identity(n) * n * 0.1).tocsc()


def test_matches_superlu_and_solves_the_system():
    for seed, n in ((1, 40), (2, 300)):
        k = _spd(n, seed)
        lu = spla.splu(k, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
        fast = LUSolve(lu)
        b = np.random.default_rng(seed + 10).standard_normal(n)
        x = fast.solve(b)
        ref = lu.solve(b)
        assert np.allclose(x, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())
        assert np.linalg.norm(k @ x - b) <= 1e-10 * np.linalg.norm(b)


def test_unsymmetric_with_pivoting():
    # a general (non-symmetric) matrix with row pivoting: the permutations are not trivial
    rng = np.random.default_rng(3)
    k = (sp.random(60, 60, density=0.1, random_state=rng) + sp.identity(60)).tocsc()
    lu = spla.splu(k)
    assert not np.array_equal(lu.perm_r, np.arange(60)) or not np.array_equal(lu.perm_c, np.arange(60))
    b = rng.standard_normal(60)
    assert np.allclose(LUSolve(lu).solve(b), lu.solve(b), rtol=1e-9, atol=1e-12)
