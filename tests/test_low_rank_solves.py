"""The low-rank (Sherman-Morrison-Woodbury) correction of the sequentially linear solver's kept factorisation,
with the changes of one stiffness term merged into one column, against dense linear algebra."""
import numpy as np
import scipy.sparse as sp

from dem.solver.block_ldl import BlockLDL, BlockPattern
from dem.solver.sequentially_linear import LowRankPreconditioner, column_products

N_NODES = 40


def _stiffness(seed):
    """SPD stiffness of a random particle graph (3 unknowns per particle, particle-major) and its free
    unknowns (4 prescribed): every edge a rank-1 coupling, plus a small diagonal."""
    rng = np.random.default_rng(seed)
    n = 3 * N_NODES
    rows, cols, vals = [], [], []
    for a in range(N_NODES):
        for b in rng.choice(N_NODES, 3, replace=False):
            if a == b:
                continue
            v = np.zeros(n)
            v[3 * a:3 * a + 3] = rng.standard_normal(3)
            v[3 * b:3 * b + 3] = rng.standard_normal(3)
            nz = np.nonzero(v)[0]
            rr, cc = np.meshgrid(nz, nz, indexing="ij")
            rows.append(rr.ravel())
            cols.append(cc.ravel())
            vals.append(np.outer(v[nz], v[nz]).ravel())
    k = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    k = (k.tocsc() + 0.1 * sp.identity(n)).tocsc()
    free = np.sort(rng.choice(n, n - 4, replace=False))
    kff = k[free][:, free].tocsc()
    kff.sort_indices()
    return kff, BlockLDL.factorise(BlockPattern(N_NODES, free, kff.indptr, kff.indices), kff)


def test_merged_low_rank_changes_invert_the_changed_matrix():
    kff, fact = _stiffness(3)
    nf = kff.shape[0]
    rng = np.random.default_rng(4)
    prec = LowRankPreconditioner(fact, nf, capacity=8)
    dense = kff.toarray()
    # a key's column is fixed (a contact's B vector); a and b change twice (merged), c and then -c: no change
    cols = {key: (np.sort(rng.choice(nf, 6, replace=False)), rng.standard_normal(6)) for key in "abc"}
    steps = [("a", -0.3), ("b", 0.5), ("a", -0.2), ("c", 0.7), ("b", -0.1), ("c", -0.7)]
    for n_step, (key, d) in enumerate(steps, 1):
        idx, val = cols[key]
        prec.add([(key, idx, val, d)])
        u = np.zeros(nf)
        u[idx] = val
        dense = dense + d * np.outer(u, u)
        assert prec.k == len({s[0] for s in steps[:n_step]})  # one column per key
        assert prec.regular()
        r = rng.standard_normal(nf)
        want = np.linalg.solve(dense, r)
        assert np.abs(prec.solve(r) - want).max() <= 1e-10 * np.abs(want).max()
    # c's weights cancel: the correction is that of a and b alone, as dense shows
    assert prec.w[prec.slot["c"]] == 0.0


class _CountedSolves:
    """The factorisation, counting its solves."""

    def __init__(self, fact):
        self.fact = fact
        self.calls = 0

    def solve(self, b):
        self.calls += 1
        return self.fact.solve(b)


def test_a_kept_load_is_the_solve_without_a_triangular_solve():
    kff, fact = _stiffness(7)
    nf = kff.shape[0]
    rng = np.random.default_rng(8)
    counted = _CountedSolves(fact)
    prec = LowRankPreconditioner(counted, nf, capacity=4)
    changes = {"a": (np.array([0, 5]), np.array([1.0, -0.5]), -0.4),
               "b": (np.array([2, 9]), np.array([0.3, 1.0]), 0.6)}
    b0, b1 = rng.standard_normal(nf), rng.standard_normal(nf)
    prec.add([("a",) + changes["a"]])
    for b in (b0, b1):
        assert np.array_equal(prec.solve_load(b), prec.solve(b))
    prec.add([("b",) + changes["b"]])  # a change of the stiffness, not of b
    calls = counted.calls  # with the new column's solve
    for b in (b0, b1, b0):
        assert np.array_equal(prec.solve_load(b.copy()), prec.solve(b))
    assert counted.calls == calls + 3  # only solve() met the factorisation: both loads were kept
    # a load that differs in one entry by one rounding unit is a new load
    b2 = b0.copy()
    b2[3] = np.nextafter(b2[3], np.inf)
    assert np.array_equal(prec.solve_load(b2), prec.solve(b2))
    assert counted.calls == calls + 5
    dense = kff.toarray()
    for idx, val, d in changes.values():
        u = np.zeros(nf)
        u[idx] = val
        dense += d * np.outer(u, u)
    want = np.linalg.solve(dense, b2)
    assert np.abs(prec.solve_load(b2) - want).max() <= 1e-10 * np.abs(want).max()

def test_room_counts_only_new_keys():
    kff, fact = _stiffness(5)
    prec = LowRankPreconditioner(fact, kff.shape[0], capacity=2)
    idx, val = np.array([0, 1]), np.array([1.0, -1.0])
    prec.add([("a", idx, val, 1.0), ("b", idx + 3, val, 1.0)])
    assert prec.room(["a", "b", "a"]) and not prec.room(["a", "c"])


def test_column_products_is_u_transpose_y():
    rng = np.random.default_rng(6)
    nf, k = 30, 4
    uidx = np.full((k, 6), nf, np.int64)
    uval = np.zeros((k, 6))
    u = np.zeros((nf, k))
    for l in range(k):
        n = 1 + l
        idx = rng.choice(nf, n, replace=False)
        uidx[l, :n] = idx
        uval[l, :n] = rng.standard_normal(n)
        u[idx, l] = uval[l, :n]
    y = rng.standard_normal(nf)
    assert np.allclose(column_products(uidx, uval, k, y), u.T @ y, rtol=1e-14, atol=1e-14)


def test_a_cohesive_contact_keeps_one_column_through_its_teeth():
    """64 teeth of one cohesive contact (its normal and shear terms change at each) fit a correction of two
    columns: one factorisation for the whole path, whose points are those of a new factorisation at every
    event (max_columns too small for any change to fit). Three disks in a row: 0 fixed, 1 free, 2 pulled;
    the contact 0-1 is the weak one."""
    from dem.laws import COHESIVE
    from dem.solver.sequentially_linear import SequentiallyLinear
    from dem.state import Contacts, Particles

    r, kn = 1e-3, 2e10
    u_c = 6e-4

    def path(max_columns):
        p = Particles(x=[0.0, 2 * r, 4 * r], y=[0.0, 0.0, 0.0], r=[r, r, r])
        param = np.zeros((2, 4))
        param[:, 1] = u_c
        c = Contacts([0, 1], [1, 2], COHESIVE, [kn, kn], [kn / 3.5, kn / 3.5], fn_max=[100.0, 1e9],
                     fs_max=[60.0, 1e9], param=param)
        sla = SequentiallyLinear(p, c, n_teeth=64)
        sla.max_columns = max_columns  # 1: below the smallest allowed, room for no change at all
        for name, idx in (("i", [0]), ("j", [2])):
            sla.add_group(name, idx)
        sla.fix("i")
        sla.prescribe("j", ux=1e-6, uy=0.4e-6, rotation=0.0)
        res = sla.run(lambda sol: -sol.reaction("j")[0], stop_fraction=1e-9)
        return res, sla.n_factorisations

    merged, n_merged = path(2)
    fresh, n_fresh = path(1)
    assert merged.n_events == fresh.n_events == 64 and merged.is_break[-1]
    assert n_merged == 1 and n_fresh == 64
    np.testing.assert_allclose(merged.force, fresh.force, rtol=1e-9)
    np.testing.assert_allclose(merged.energy_released, fresh.energy_released, rtol=1e-9)
