"""The Numba kernels of the explicit step against the pure-Python reference (dem/solver/reference.py).

Random small systems mixing every law (LINEAR open and closed, BOND intact and breaking in tension and
in shear, BAR, COHESIVE intact, softening, unloading and rupturing), walls, fixed and driven degrees of freedom, external forces, local and viscous damping.
The optimized loop works in blocks of contacts and in runs of equal i; the systems hold more contacts
than one block so the block edges are crossed.
"""
import math

import numpy as np
import pytest

from dem.laws import BAR, BOND, BREAK_SHEAR, BREAK_TENSION, COHESIVE, LINEAR
from dem.laws.geometry import kinematics, relative_velocity
from dem.solver import kernels, reference
from dem.state import Contacts, Walls

RTOL = 1e-12


def random_system(seed, n_side=11, radius=1e-3, law_p=(0.4, 0.45, 0.15), cohesive_p=0.0):
    """A jittered triangular lattice of disks (n_side^2 particles, about 3 contacts each) with mixed laws
    (probabilities law_p of LINEAR, BOND, BAR; then a fraction cohesive_p of all contacts is COHESIVE,
    with strengths and energies spread so that within a few steps some soften, some rupture, some hold,
    and some start damaged)."""
    rng = np.random.default_rng(seed)
    gx, gy = np.meshgrid(np.arange(n_side), np.arange(n_side))
    n = n_side * n_side
    r = radius * rng.uniform(0.8, 1.2, n)
    x = (2.0 * radius * (gx + 0.5 * (gy % 2))).ravel() + rng.uniform(-0.15, 0.15, n) * radius
    y = (math.sqrt(3.0) * radius * gy).ravel() + rng.uniform(-0.15, 0.15, n) * radius
    ii, jj = [], []
    for a in range(n):
        for b in range(a + 1, n):
            if math.hypot(x[b] - x[a], y[b] - y[a]) <= r[a] + r[b] + 0.3 * radius:
                ii.append(a)
                jj.append(b)
    ci, cj = np.array(ii, np.int64), np.array(jj, np.int64)
    m = ci.size
    law = rng.choice(np.array([LINEAR, BOND, BAR], np.int8), m, p=list(law_p))
    kn = rng.uniform(0.5e8, 2e8, m)
    ks = kn / rng.uniform(1.0, 4.0, m)
    dist = np.hypot(x[cj] - x[ci], y[cj] - y[ci])
    delta0 = dist - r[ci] - r[cj]
    # bonds: a third breaks early in tension (fn_max just above the initial tension), a third in shear
    fn_max = np.full(m, np.inf)
    fs_max = np.full(m, np.inf)
    kind = rng.integers(0, 3, m)
    fn_max[kind == 0] = np.maximum(kn * delta0, 0.0)[kind == 0] + rng.uniform(1.0, 30.0, m)[kind == 0]
    fs_max[kind == 1] = rng.uniform(1.0, 20.0, m)[kind == 1]
    fn_max[kind == 2] = 1e9
    fs_max[kind == 2] = 1e9
    fs = rng.normal(0.0, 5.0, m)
    fn = np.zeros(m)
    mu = rng.uniform(0.2, 0.8, m)
    param = np.zeros((m, 4))
    param[:, 0] = dist * rng.uniform(0.99, 1.01, m)  # bar rest lengths
    damage = np.zeros(m)
    coh = rng.random(m) < cohesive_p
    if coh.any():
        law[coh] = COHESIVE
        nc = int(coh.sum())
        # peak forces around the initial forces, U_c from brittle (delta_max ~ delta_e) to ductile
        f0 = np.abs(kn * delta0)[coh] + 1.0
        fn_max[coh] = f0 * rng.uniform(0.3, 3.0, nc)
        fs_max[coh] = f0 * rng.uniform(0.3, 3.0, nc)
        param[coh, 0] = rng.normal(0.0, 2e-7, nc)  # accumulated shear displacement
        param[coh, 1] = 0.5 * fn_max[coh] ** 2 / kn[coh] * rng.uniform(0.5, 20.0, nc)  # U_c
        damage[coh] = np.where(rng.random(nc) < 0.3, rng.uniform(0.0, 0.9, nc), 0.0)
    material = rng.integers(0, 3, m).astype(np.int16)  # 1: the second cohesive account
    mass = 2400.0 * np.pi * r * r
    inertia = 0.5 * mass * r * r
    v_scale = 0.05
    vx, vy = rng.normal(0.0, v_scale, n), rng.normal(0.0, v_scale, n)
    w = rng.normal(0.0, v_scale / radius, n)
    vx[rng.random(n) < 0.05] = 0.0  # v == 0 exactly: no local damping
    th = rng.uniform(-1.0, 1.0, n)
    dof_mode = np.zeros((n, 3), np.int8)
    dof_value = np.zeros((n, 3))
    f_ext = np.zeros((n, 3))
    driven = rng.random((n, 3)) < 0.08
    dof_mode[driven] = kernels.VELOCITY
    dof_value[driven] = rng.normal(0.0, v_scale, driven.sum())
    dof_value[driven & (rng.random((n, 3)) < 0.5)] = 0.0  # fixed components
    loaded = (rng.random((n, 3)) < 0.08) & ~driven
    f_ext[loaded] = rng.normal(0.0, 10.0, loaded.sum())
    width = 2.0 * radius * (n_side - 0.5)
    height = math.sqrt(3.0) * radius * (n_side - 1)
    walls = Walls.box(width + 0.6 * radius, height + 0.6 * radius, kn=1e8, x0=-0.3 * radius, y0=-0.3 * radius)
    dt = 0.1 * math.sqrt(mass.min() / (4 * kn.max()))
    return dict(x=x, y=y, th=th, vx=vx, vy=vy, w=w, r=r, mass=mass, inertia=inertia,
                force=np.zeros((n, 3)), f_ext=f_ext, dof_mode=dof_mode, dof_value=dof_value,
                ci=ci, cj=cj, law=law, kn=kn, ks=ks, fn=fn, fs=fs, fn_max=fn_max, fs_max=fs_max, mu=mu,
                param=param, damage=damage, material=material, wnx=walls.nx, wny=walls.ny, woff=walls.offset, wkn=walls.kn,
                wall_force=np.zeros((walls.n, 2)), x_ref=x.copy(), y_ref=y.copy(), energy=np.zeros(kernels.N_ENERGY),
                dt=dt)


def copy_system(s):
    return {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in s.items()}


STATE = ("x", "y", "th", "vx", "vy", "w", "force", "fn", "fs", "wall_force", "energy", "param", "damage")


def assert_same(a, b, keys=STATE):
    for k in keys:
        scale = float(np.max(np.abs(b[k]))) if b[k].size else 0.0
        np.testing.assert_allclose(a[k], b[k], rtol=RTOL, atol=RTOL * scale, err_msg=k)


PARTICLES = ("x", "y", "th", "vx", "vy", "w", "r", "mass", "inertia", "force", "f_ext", "dof_mode", "dof_value",
             "x_ref", "y_ref")
CONTACTS = ("ci", "cj", "law", "kn", "ks", "fn", "fs", "fn_max", "fs_max", "mu", "damage", "material", "param")
WALLS = ("wnx", "wny", "woff", "wkn", "wall_force")


def groups(s):
    """The kernels' argument groups (particles, contacts, walls) of system s (dem.solver.kernels)."""
    return tuple(tuple(s[k] for k in keys) for keys in (PARTICLES, CONTACTS, WALLS))


def run_kernel(s, n_steps, step0, alpha, beta_visc, half_skin2):
    nb = max(int(np.count_nonzero((s["law"] == BOND) | (s["law"] == COHESIVE))), 1)
    buf = dict(brk_idx=np.zeros(nb, np.int64), brk_step=np.zeros(nb, np.int64), brk_mode=np.zeros(nb, np.int8),
               brk_x=np.zeros(nb), brk_y=np.zeros(nb), brk_count=np.zeros(1, np.int64))
    done = kernels.run_chunk(n_steps, step0, s["dt"], alpha, beta_visc, half_skin2, *groups(s), tuple(buf.values()),
                             s["energy"])
    k = int(buf["brk_count"][0])
    breaks = [(int(buf["brk_idx"][q]), int(buf["brk_step"][q]), int(buf["brk_mode"][q]), buf["brk_x"][q],
               buf["brk_y"][q]) for q in range(k)]
    return done, breaks


def run_reference(s, n_steps, step0, alpha, beta_visc, half_skin2):
    breaks = []
    done = reference.run_steps(n_steps, step0, s["dt"], alpha, beta_visc, half_skin2, *groups(s), breaks, s["energy"])
    return done, breaks


@pytest.mark.parametrize("seed, alpha, beta_visc", [(1, 0.7, 0.0), (2, 0.7, 0.05), (3, 0.0, 0.02), (4, 0.3, 0.0)])
def test_run_chunk_matches_reference(seed, alpha, beta_visc):
    s = random_system(seed)
    assert s["ci"].size > 2 * kernels.BLOCK  # the loop crosses block edges
    ker, ref = copy_system(s), copy_system(s)
    done_k, breaks_k = run_kernel(ker, 25, 100, alpha, beta_visc, 1e9)
    done_r, breaks_r = run_reference(ref, 25, 100, alpha, beta_visc, 1e9)
    assert done_k == done_r == (25, False)
    assert_same(ker, ref)
    np.testing.assert_array_equal(ker["law"], ref["law"])
    # the systems exercise what they claim: breaks of both modes, open and closed linear contacts, bars
    modes = {b[2] for b in breaks_r}
    assert modes == {BREAK_TENSION, BREAK_SHEAR}
    assert np.any(s["law"] == BAR) and np.any(ref["law"] == BOND)
    assert len(breaks_k) == len(breaks_r)
    for bk, br in zip(breaks_k, breaks_r):
        assert bk[:3] == br[:3]
        np.testing.assert_allclose(bk[3:], br[3:], rtol=RTOL)
    assert ref["energy"][2] > 0.0 if alpha > 0 else ref["energy"][2] == 0.0
    assert ref["energy"][0] > 0.0
    # the laws' dissipation accounts are exercised: bonds breaking, Coulomb slip, dashpots
    e = ref["energy"]
    assert e[kernels.E_BOND] > 0.0 and e[kernels.E_FRICTION] > 0.0
    assert e[kernels.E_DASHPOT] > 0.0 if beta_visc > 0 else e[kernels.E_DASHPOT] == 0.0
    assert e[kernels.E_COHESIVE] == e[kernels.E_COHESIVE_1] == 0.0  # no cohesive contact here


@pytest.mark.parametrize("beta_visc", [0.0, 0.03])
def test_all_bond_blocks_match_reference(beta_visc):
    """Blocks made only of bonds take a vectorized fast path while they hold, the general one when one
    of their bonds breaks: here the bonds of the first block are strong, the others break on the way."""
    s = random_system(8, law_p=(0.0, 1.0, 0.0))
    first = slice(0, kernels.BLOCK)
    s["fn_max"][first] = 1e12
    s["fs_max"][first] = 1e12
    ker, ref = copy_system(s), copy_system(s)
    _, breaks_k = run_kernel(ker, 25, 0, 0.7, beta_visc, 1e9)
    _, breaks_r = run_reference(ref, 25, 0, 0.7, beta_visc, 1e9)
    assert_same(ker, ref)
    np.testing.assert_array_equal(ker["law"], ref["law"])
    assert np.all(ref["law"][first] == BOND) and np.any(ref["law"] == LINEAR)
    assert [b[:3] for b in breaks_k] == [b[:3] for b in breaks_r]


def test_run_chunk_stops_where_the_reference_stops():
    s = random_system(5)
    ker, ref = copy_system(s), copy_system(s)
    half_skin2 = (0.5 * 2e-6) ** 2  # a fast particle leaves its skin after a few steps
    done_k, _ = run_kernel(ker, 50, 0, 0.7, 0.0, half_skin2)
    done_r, _ = run_reference(ref, 50, 0, 0.7, 0.0, half_skin2)
    assert 1 <= done_r[0] < 50 and done_r[1]
    assert done_k == done_r
    assert_same(ker, ref)
    # a chunk that ends exactly on that step still asks for the rebuild (a servo's one-step chunks)
    again = copy_system(s)
    assert run_kernel(again, done_r[0], 0, 0.7, 0.0, half_skin2)[0] == (done_r[0], True)
    assert run_kernel(copy_system(s), done_r[0] - 1, 0, 0.7, 0.0, half_skin2)[0] == (done_r[0] - 1, False)


def test_contact_forces_and_integrate_alone_match_reference():
    s = random_system(6)
    ker, ref = copy_system(s), copy_system(s)
    nb = s["ci"].size
    bufs = (np.zeros(nb, np.int64), np.zeros(nb, np.int64), np.zeros(nb, np.int8), np.zeros(nb), np.zeros(nb),
            np.zeros(1, np.int64))
    kernels.contact_forces(3, s["dt"], 0.01, *groups(ker)[:2], bufs, ker["energy"])
    reference.contact_forces(3, s["dt"], 0.01, *groups(ref)[:2], [], ref["energy"])
    assert_same(ker, ref, ("force", "fn", "fs", "energy"))
    mk = kernels.integrate(s["dt"], 0.7, 1e9, groups(ker)[0], ker["energy"])
    mr = reference.integrate(s["dt"], 0.7, 1e9, groups(ref)[0], ref["energy"])
    assert mk == mr
    assert_same(ker, ref)


def test_contact_order_does_not_change_the_result():
    """Runs of equal i are summed in registers; an unsorted list must give the same forces."""
    s = random_system(7)
    perm = np.random.default_rng(0).permutation(s["ci"].size)
    shuffled = copy_system(s)
    for k in ("ci", "cj", "law", "kn", "ks", "fn", "fs", "fn_max", "fs_max", "mu", "param", "damage", "material"):
        shuffled[k] = s[k][perm].copy()
    ref = copy_system(shuffled)
    run_kernel(shuffled, 10, 0, 0.7, 0.0, 1e9)
    run_reference(ref, 10, 0, 0.7, 0.0, 1e9)
    assert_same(shuffled, ref)


def test_vector_geometry_pass_is_bit_identical_to_the_law_functions():
    rng = np.random.default_rng(3)
    m = kernels.BLOCK + 37  # a full block and a partial one
    n = 50
    x, y = rng.normal(0.0, 1e-3, n), rng.normal(0.0, 1e-3, n)
    vx, vy, w = rng.normal(0, 1, n), rng.normal(0, 1, n), rng.normal(0, 1e3, n)
    r = rng.uniform(0.5e-3, 1.5e-3, n)
    ci = rng.integers(0, n // 2, m).astype(np.int64)
    cj = (ci + rng.integers(1, n // 2, m)).astype(np.int64)
    buf = np.zeros(kernels._N_ROWS * kernels.BLOCK)
    B = kernels.BLOCK
    for c0 in (0, B):
        nb = min(B, m - c0)
        kernels._gather_block(np.uint64(c0), np.uint64(nb), x, y, vx, vy, w, r, ci.view(np.uint64),
                              cj.view(np.uint64), buf)
        kernels._geometry_block(np.uint64(nb), buf)
        for k in range(nb):
            i, j = ci[c0 + k], cj[c0 + k]
            nx, ny, d, delta_n, a_i, a_j = kinematics(x[i], y[i], x[j], y[j], r[i], r[j])
            vn, vt = relative_velocity(nx, ny, vx[i], vy[i], w[i], vx[j], vy[j], w[j], a_i, a_j)
            got = [buf[int(row) + k] for row in (kernels._NX, kernels._NY, kernels._D, kernels._DN, kernels._AI,
                                                 kernels._AJ, kernels._VN, kernels._VT)]
            assert got == [nx, ny, d, delta_n, a_i, a_j, vn, vt]


def test_coincident_centres_raise_as_the_scalar_law_does():
    x = np.array([0.0, 0.0])
    y = np.array([0.0, 0.0])
    z = np.zeros(2)
    r = np.full(2, 1e-3)
    one = np.ones(1)
    c = Contacts([0], [1], BOND, one, one)
    particles = (x, y, z, z, z, z, r, np.ones(2), np.ones(2), np.zeros((2, 3)), np.zeros((2, 3)),
                 np.zeros((2, 3), np.int8), np.zeros((2, 3)), x.copy(), y.copy())
    breaks = (np.zeros(1, np.int64), np.zeros(1, np.int64), np.zeros(1, np.int8), np.zeros(1), np.zeros(1),
              np.zeros(1, np.int64))
    with pytest.raises(ZeroDivisionError):
        kernels.contact_forces(0, 1e-6, 0.0, particles, tuple(getattr(c, f) for f in Contacts.FIELDS), breaks,
                               np.zeros(kernels.N_ENERGY))


@pytest.mark.parametrize("seed, alpha, beta_visc", [(11, 0.7, 0.0), (12, 0.3, 0.03)])
def test_cohesive_contacts_match_reference(seed, alpha, beta_visc):
    """Cohesive contacts among the other laws: damage, shear accumulator and ruptures bit-identical."""
    s = random_system(seed, law_p=(0.3, 0.4, 0.3), cohesive_p=0.5)
    coh0 = s["law"] == COHESIVE
    assert s["ci"].size > 2 * kernels.BLOCK and coh0.sum() > 60
    ker, ref = copy_system(s), copy_system(s)
    done_k, breaks_k = run_kernel(ker, 30, 0, alpha, beta_visc, 1e9)
    done_r, breaks_r = run_reference(ref, 30, 0, alpha, beta_visc, 1e9)
    assert done_k == done_r == (30, False)
    assert_same(ker, ref)
    np.testing.assert_array_equal(ker["law"], ref["law"])
    np.testing.assert_array_equal(ker["damage"], ref["damage"])
    assert [b[:3] for b in breaks_k] == [b[:3] for b in breaks_r]
    # the system exercises what it claims: ruptures (switched to LINEAR), growing damage, intact contacts
    ruptured = coh0 & (ref["law"] == LINEAR)
    still = coh0 & (ref["law"] == COHESIVE)
    assert ruptured.any() and np.all(ref["damage"][ruptured] == 1.0)
    assert np.any(ref["damage"][still] > s["damage"][still]) and np.any(ref["damage"][still] == 0.0)
    assert {b[0] for b in breaks_r if coh0[b[0]]} == set(np.nonzero(ruptured)[0])
    assert np.all(ref["damage"][coh0] >= s["damage"][coh0])  # damage never decreases
    # both cohesive accounts (material 1 and the others) take the damage's dissipation
    assert ref["energy"][kernels.E_COHESIVE] > 0.0 and ref["energy"][kernels.E_COHESIVE_1] > 0.0
