"""Implicit quasi-static solver: hand formulas, agreement with the explicit solver, uniform strain gives
uniform stress, rigid-body motions are force-free, factorisation reuse, singular systems refused."""
import numpy as np
import pytest

from dem.analysis.stress import love_weber_stress
from dem.bonding import make_bonds
from dem.experiments.ctt import boundary_groups, deposition_packing
from dem.solver.explicit import ContactMaterial, Simulation
from dem.solver.implicit import QuasiStaticSolver, SingularSystemError
from dem.state import Particles

R = 1e-3
E_CMOD = 10e9


def bonded(p, k_ratio=2.0):
    # deposition packings touch exactly: a tiny bond_gap picks the touching pairs only
    return make_bonds(p, E_CMOD, k_ratio, fn_max=np.inf, fs_max=np.inf, bond_gap=1e-9 * R)


@pytest.fixture(scope="module")
def specimen():
    p = deposition_packing(0.02, 0.02, R, seed=3)
    return p, bonded(p)


def test_two_disks_hand_formulas():
    p = Particles([0.0, 2 * R], [0.0, 0.0], [R, R])
    c = bonded(p, k_ratio=2.5)
    kn = E_CMOD * 1.0 * 2 * R / (2 * R)  # eq 3.5, t = 1 m
    s = QuasiStaticSolver(p, c)
    s.add_group("i", [0])
    s.add_group("j", [1])
    s.fix("i")
    s.prescribe("j", ux=1e-9, uy=2e-9, rotation=0.0)
    sol = s.solve()
    assert sol.fn[0] == pytest.approx(kn * 1e-9, rel=1e-12)          # opening -> tension on i along +x
    assert sol.fs[0] == pytest.approx(kn / 2.5 * 2e-9, rel=1e-12)    # slip along t = (0, 1)
    fx, fy, m = sol.reaction("i")
    assert (fx, fy) == pytest.approx((kn * 1e-9, kn / 2.5 * 2e-9), rel=1e-12)
    assert m == pytest.approx(R * kn / 2.5 * 2e-9, rel=1e-12)        # a_i fs
    # a rotation of j alone: delta_s = -a_j theta_j, the contact point of j moves by -R theta along t
    s.prescribe("j", ux=0.0, uy=0.0, rotation=1e-6)
    sol = s.solve()
    assert sol.fs[0] == pytest.approx(-kn / 2.5 * R * 1e-6, rel=1e-12)
    assert sol.reaction("j")[2] == pytest.approx(R * sol.fs[0], rel=1e-12)


def _explicit_vs_implicit(p, c, load):
    groups, _ = boundary_groups(p)
    mid = np.argsort(np.hypot(p.x - p.x.mean(), p.y - p.y.mean()))[:3]
    # implicit
    s = QuasiStaticSolver(p, c)
    for k in ("bottom", "top"):
        s.add_group(k, groups[k])
    s.add_group("mid", mid)
    s.fix("bottom")
    s.prescribe("top", ux=load[0], uy=load[1])
    s.set_force("mid", fx=load[2])
    sol = s.solve()
    # explicit: drive the top group to the same displacement, then hold it and run to equilibrium
    sim = Simulation(p.copy(), c.take(np.arange(c.m)), materials=ContactMaterial(E_CMOD, 2.0), progress=False,
                     record_every=0)
    for k in ("bottom", "top"):
        sim.add_group(k, groups[k])
    sim.add_group("mid", mid)
    sim.fix("bottom")
    n_ramp = 2000
    sim.set_velocity("top", vx=load[0] / (n_ramp * sim.dt), vy=load[1] / (n_ramp * sim.dt))
    sim.set_force("mid", fx=load[2])
    sim.run(n_ramp)
    sim.set_velocity("top", vx=0.0, vy=0.0)
    sim.run_until_equilibrium(1e-9, max_steps=500_000)
    return s, sol, sim, groups


def test_implicit_equals_explicit_equilibrium(specimen):
    p, c = specimen
    load = (3e-9, 2e-8, 5.0)   # top platen shear and pull [m], a point load on three middle disks [N]
    s, sol, sim, groups = _explicit_vs_implicit(p, c, load)
    assert np.allclose(sim.displacement("top"), (load[0], load[1]), rtol=1e-9)
    for g in ("bottom", "top", "mid"):
        ri = np.array(sol.reaction(g))
        re = np.array(sim.reaction(g))
        scale = np.abs(np.array(sol.reaction("top"))[:2]).max()
        assert np.abs(re[:2] - ri[:2]).max() < 1e-4 * scale, (g, ri, re)
        assert abs(re[2] - ri[2]) < 1e-4 * scale * R
    # contact forces, matched by (i, j)
    n = p.n
    ke = sim.c.keys(n)
    ki = c.keys(n)
    pos = np.searchsorted(ke, ki)
    assert np.array_equal(ke[pos], ki)
    fmax = np.abs(sol.fn).max()
    assert np.abs(sim.c.fn[pos] - sol.fn).max() < 1e-4 * fmax
    assert np.abs(sim.c.fs[pos] - sol.fs).max() < 1e-4 * fmax
    # global equilibrium of the implicit solution: supports + applied load balance
    total = sum(np.array(sol.reaction(g)) for g in ("bottom", "top"))
    assert abs(total[0] + sol.reaction("mid")[0]) < 1e-9 * fmax   # mid carries -fx of contacts = +load
    assert sol.reaction("mid")[0] == pytest.approx(-load[2], rel=1e-9)


def test_rigid_body_motion_gives_no_force(specimen):
    p, c = specimen
    s = QuasiStaticSolver(p, c)
    groups, _ = boundary_groups(p)
    b = np.unique(np.concatenate([groups["bottom"], groups["left"]]))
    s.add_group("b", b)
    omega = 1e-6
    xc, yc = p.x.mean(), p.y.mean()
    s.dof_mode[b, :] = 1
    s.dof_value[b, 0] = 2e-8 - omega * (p.y[b] - yc)
    s.dof_value[b, 1] = -1e-8 + omega * (p.x[b] - xc)
    s.dof_value[b, 2] = omega
    sol = s.solve()
    kn = c.kn.mean()
    f_ref = kn * omega * R   # force scale of a deformation of the same size
    assert np.abs(sol.fn).max() < 1e-9 * f_ref
    assert np.abs(sol.fs).max() < 1e-9 * f_ref
    # the free particles followed the rigid motion
    assert np.allclose(sol.u[:, 2], omega, rtol=1e-8)
    assert np.allclose(sol.u[:, 0], 2e-8 - omega * (p.y - yc), atol=1e-8 * omega * R)


def _affine(s, idx, p, exx, eyy, exy, hold_rotation=False):
    s.dof_mode[:] = 0
    s.dof_mode[idx, :3 if hold_rotation else 2] = 1
    s.dof_value[idx, 2] = 0.0
    s.dof_value[idx, 0] = exx * p.x[idx] + exy * p.y[idx]
    s.dof_value[idx, 1] = exy * p.x[idx] + eyy * p.y[idx]


def test_uniform_strain_on_hexagonal_lattice_gives_identical_particle_stress():
    nx_, ny_ = 16, 14
    ii, jj = np.meshgrid(np.arange(nx_), np.arange(ny_))
    x = (2 * R * (ii + 0.5 * (jj % 2))).ravel()
    y = (np.sqrt(3) * R * jj).ravel()
    p = Particles(x, y, np.full(x.size, R))
    c = bonded(p, k_ratio=3.0)
    deg = np.bincount(c.i, minlength=p.n) + np.bincount(c.j, minlength=p.n)
    b = np.nonzero(deg < 6)[0]             # the rim: every disk that lacks a neighbour is driven
    s = QuasiStaticSolver(p, c)
    _affine(s, b, p, 1e-5, -3e-6, 2e-6, hold_rotation=True)
    sol = s.solve()
    inner = np.setdiff1d(np.arange(p.n), b)
    assert inner.size > 100
    a_cell = 2 * np.sqrt(3) * R**2
    per = np.array([love_weber_stress(p, c, sol.fn, sol.fs, np.isin(np.arange(p.n), [k]), a_cell) for k in inner])
    ref = per.mean(axis=0)
    assert np.abs(per - ref).max() < 1e-9 * np.abs(ref).max()
    # and equal to the hand value: kn, ks springs of length 2R on 6 neighbours; rotations vanish
    kn, ks = c.kn[0], c.ks[0]
    eps = np.array([[1e-5, 2e-6], [2e-6, -3e-6]])
    sig = np.zeros((2, 2))
    for k in range(6):
        n = np.array([np.cos(k * np.pi / 3), np.sin(k * np.pi / 3)])
        t = np.array([-n[1], n[0]])
        f = kn * 2 * R * (n @ eps @ n) * n + ks * 2 * R * (t @ eps @ n) * t
        sig += 0.5 * 2 * R * np.outer(n, f) / a_cell
    assert ref[:3] == pytest.approx([sig[0, 0], sig[1, 1], sig[0, 1]], rel=1e-9)
    assert np.abs(sol.u[inner, 2]).max() < 1e-9 * 1e-5


def test_uniform_strain_on_disordered_packing_gives_uniform_stress():
    p = deposition_packing(0.03, 0.03, R, seed=2)
    c = bonded(p)
    groups, ext = boundary_groups(p)
    b = np.unique(np.concatenate(list(groups.values())))
    s = QuasiStaticSolver(p, c)
    L = ext["x_max"] - ext["x_min"]
    H = ext["y_max"] - ext["y_min"]
    for exx, eyy, exy in ((1e-5, 0.0, 0.0), (0.0, 1e-5, 0.0), (0.0, 0.0, 1e-5)):
        _affine(s, b, p, exx, eyy, exy)
        sol = s.solve()
        # exact identity: the assembly's Love-Weber sum equals the boundary forces' first moment
        lw = love_weber_stress(p, c, sol.fn, sol.fs, np.ones(p.n, bool), 1.0)
        sup = -sol.force[b, :2]
        mom = np.array([np.sum(p.x[b] * sup[:, 0]), np.sum(p.y[b] * sup[:, 1]),
                        np.sum(p.x[b] * sup[:, 1]), np.sum(p.y[b] * sup[:, 0])])
        assert np.allclose(lw, mom, rtol=1e-9, atol=1e-9 * np.abs(mom).max())
        mean = lw / (L * H)
        # four inner sub-regions (30 % of the side each, ~20 disks): same stress within the scatter of a
        # disordered packing (10-15 % measured); a wrong or non-uniform solution is off by O(1)
        m = 0.2
        big = np.abs(mean).max()
        for qx in (0, 1):
            for qy in (0, 1):
                x0 = ext["x_min"] + L * (m + qx * (0.5 - m))
                y0 = ext["y_min"] + H * (m + qy * (0.5 - m))
                w, h = L * (0.5 - m), H * (0.5 - m)
                inr = (p.x >= x0) & (p.x < x0 + w) & (p.y >= y0) & (p.y < y0 + h)
                sq = love_weber_stress(p, c, sol.fn, sol.fs, inr, w * h)
                assert np.abs(sq - mean).max() < 0.3 * big, (exx, eyy, exy, sq, mean)


def test_factorisation_reuse_gives_the_fresh_answer(specimen):
    p, c = specimen
    groups, _ = boundary_groups(p)

    def setup():
        s = QuasiStaticSolver(p, c)
        s.add_group("bottom", groups["bottom"])
        s.add_group("top", groups["top"])
        s.fix("bottom")
        return s

    s = setup()
    s.prescribe("top", ux=0.0, uy=1e-8)   # the same components stay prescribed below, with new values
    s.solve()
    assert s.n_factorisations == 1
    s.prescribe("top", ux=-4e-9, uy=3e-8)
    reused = s.solve()
    assert s.n_factorisations == 1 and reused.cg_iterations == 0
    fresh_s = setup()
    fresh_s.prescribe("top", ux=-4e-9, uy=3e-8)
    fresh = fresh_s.solve()
    assert np.array_equal(reused.u, fresh.u) and np.array_equal(reused.fn, fresh.fn)
    # damage: new stiffness values, same pattern -> CG preconditioned by the kept factorisation
    rng = np.random.default_rng(0)
    scale = 1.0 - 0.5 * rng.random(c.m) * (rng.random(c.m) < 0.1)
    cg = s.solve(scale)
    assert cg.cg_iterations > 0 and s.n_factorisations == 1
    fresh_s = setup()
    fresh_s.prescribe("top", ux=-4e-9, uy=3e-8)
    direct = fresh_s.solve(scale)
    fmax = np.abs(direct.fn).max()
    assert np.abs(cg.fn - direct.fn).max() < 1e-9 * fmax
    assert np.abs(cg.fs - direct.fs).max() < 1e-9 * fmax


def test_singular_systems_are_refused(specimen):
    p, c = specimen
    groups, _ = boundary_groups(p)
    s = QuasiStaticSolver(p, c)
    with pytest.raises(SingularSystemError, match="floating"):   # nothing held
        s.solve()
    s.add_group("bottom", groups["bottom"])
    s.fix("bottom")
    s.solve()
    # cut every bond of one free particle but one: it hangs by a single contact (a mechanism)
    free = np.setdiff1d(np.arange(p.n), groups["bottom"])
    k = free[len(free) // 2]
    mine = np.nonzero((c.i == k) | (c.j == k))[0]
    scale = np.ones(c.m)
    scale[mine[1:]] = 0.0
    with pytest.raises(SingularSystemError, match="fewer than 2"):
        s.solve(scale)
    scale[mine] = 0.0
    with pytest.raises(SingularSystemError, match="floating"):
        s.solve(scale)
    # a singular system never poisons the kept factorisation
    assert np.all(np.isfinite(s.solve().fn))


def test_bad_input_names_the_key(specimen):
    p, c = specimen
    s = QuasiStaticSolver(p, c)
    from dem.errors import ConfigError
    with pytest.raises(ConfigError, match="stiffness_scale"):
        s.solve(np.ones(3))
    with pytest.raises(ConfigError, match="method"):
        s.solve(method="lu")
    with pytest.raises(ConfigError, match="no boundary group"):
        s.fix("nope")


def test_block_numba_and_superlu_solves_agree(specimen):
    """lu_solve="block" (dem.solver.block_ldl) and "numba" (dem.solver.triangular) against SciPy's
    SuperLU.solve, direct and through CG."""
    from dem.solver.block_ldl import BlockLDL

    p, c = specimen
    groups, _ = boundary_groups(p)
    rng = np.random.default_rng(1)
    scale = 1.0 - 0.5 * rng.random(c.m) * (rng.random(c.m) < 0.1)
    out = {}
    for how in ("block", "numba", "superlu"):
        s = QuasiStaticSolver(p, c, lu_solve=how)
        s.add_group("bottom", groups["bottom"])
        s.add_group("top", groups["top"])
        s.fix("bottom")
        s.prescribe("top", ux=-4e-9, uy=3e-8)
        first = s.solve()
        damaged = s.solve(scale)
        out[how] = (first, damaged)
        assert damaged.cg_iterations > 0 and s.n_factorisations == 1
        assert isinstance(s._fact[2], BlockLDL) == (how == "block")  # no silent fallback on this specimen
    fmax = np.abs(out["superlu"][0].fn).max()
    for how in ("block", "numba"):
        for a, b in zip(out[how], out["superlu"]):
            assert np.abs(a.fn - b.fn).max() < 1e-10 * fmax and np.abs(a.fs - b.fs).max() < 1e-10 * fmax
        assert abs(out[how][1].cg_iterations - out["superlu"][1].cg_iterations) <= 1
    with pytest.raises(Exception, match="lu_solve"):
        QuasiStaticSolver(p, c, lu_solve="cholesky")


def test_block_path_falls_back_to_csr_when_superlu_splits_a_block(specimen, monkeypatch):
    from dem.solver import block_ldl
    from dem.solver.triangular import LUSolve

    p, c = specimen
    groups, _ = boundary_groups(p)
    answers = []
    for split in (False, True):
        if split:  # as if SuperLU's post-order had separated a particle's unknowns
            monkeypatch.setattr(block_ldl.BlockLDL, "factorise", classmethod(lambda cls, pat, k: None))
        s = QuasiStaticSolver(p, c)
        s.add_group("bottom", groups["bottom"])
        s.add_group("top", groups["top"])
        s.fix("bottom")
        s.prescribe("top", uy=3e-8)
        answers.append(s.solve().fn)
        assert isinstance(s._fact[2], LUSolve) == split
    assert np.abs(answers[0] - answers[1]).max() <= 1e-10 * np.abs(answers[1]).max()


def test_numba_assembly_equals_the_numpy_reference(specimen):
    import scipy.sparse.linalg as spla

    from dem.solver.implicit import _norm1

    p, c = specimen
    groups, _ = boundary_groups(p)
    s = QuasiStaticSolver(p, c)
    s.add_group("bottom", groups["bottom"])
    s.fix("bottom")
    rng = np.random.default_rng(2)
    scale = s._scale(np.where(rng.random(c.m) < 0.1, 0.0, 1.0 - 0.5 * rng.random(c.m)))
    mode = s.dof_mode.ravel()
    fast = s._free_stiffness(scale, mode)
    ref = s._free_stiffness_reference(scale, mode)
    assert fast.shape == ref.shape and np.array_equal(fast.indices, ref.indices)
    assert np.abs(fast.data - ref.data).max() <= 1e-13 * np.abs(ref.data).max()
    assert abs(_norm1(fast) - spla.norm(ref, 1)) <= 1e-13 * spla.norm(ref, 1)
    # empty columns (first, middle, last) do not leak into their neighbours' sums
    import scipy.sparse as sp
    m = sp.csc_matrix(np.array([[0.0, 1.0, 0.0, -2.0, 0.0], [0.0, 3.0, 0.0, 0.5, 0.0]]))
    assert _norm1(m) == 4.0 and _norm1(sp.csc_matrix((2, 3))) == 0.0


def test_warm_starts_give_the_fresh_answer(specimen):
    """A sequence of slowly damaged stiffnesses (the fatigue integrator's use): CG from the last solution
    and from the extrapolation of the last two give the solution of a fresh factorisation."""
    p, c = specimen
    groups, _ = boundary_groups(p)
    rng = np.random.default_rng(4)
    rate = 0.02 * rng.random(c.m)

    def pulled(**kw):
        s = QuasiStaticSolver(p, c, **kw)
        s.add_group("bottom", groups["bottom"])
        s.add_group("top", groups["top"])
        s.fix("bottom")
        s.prescribe("top", uy=3e-8)
        return s

    runs = {}
    for warm in (False, True, "extrapolate"):
        s = pulled(refactor_iters=1000)   # never refactorise: every damaged solve is CG
        runs[warm] = [s.solve(1.0 - k * rate, warm_start=warm) for k in range(6)]
        assert s.n_factorisations == 1
    for k in range(6):
        ref = pulled().solve(1.0 - k * rate)
        fmax = np.abs(ref.fn).max()
        for warm, sols in runs.items():
            assert np.abs(sols[k].fn - ref.fn).max() < 1e-8 * fmax, (warm, k)
    it = {w: sum(sol.cg_iterations for sol in sols) for w, sols in runs.items()}
    assert it["extrapolate"] <= it[True] <= it[False]
    with pytest.raises(Exception, match="warm_start"):
        s.solve(warm_start="quadratic")
