"""Two-particle forces and moments against hand formulas (thesis Section 3.2, eq 3.1-3.5)."""
import numpy as np
import pytest

from dem.laws import BAR, BOND, BREAK_SHEAR, BREAK_TENSION, LINEAR
from dem.laws import bond, linear
from dem.laws.geometry import kinematics, relative_velocity
from dem.solver import kernels
from dem.state import Contacts

R = 1e-3
E = 20e9
KR = 3.5
KN = E * 1.0 * 2 * R / (2 * R)  # eq 3.5, t = 1 m, equal radii
KS = KN / KR


def one_step(xj, vj=(0.0, 0.0), wi=0.0, wj=0.0, law=BOND, fs0=0.0, fn_max=np.inf, fs_max=np.inf,
             dt=1e-7, mu=0.5, r=(R, R), kn=KN, ks=KS, param0=0.0):
    """Evaluate the force loop once for particle i at the origin and j at xj; returns (contacts, force,
    (the break buffers, the energy accounts))."""
    x = np.array([0.0, xj[0]])
    y = np.array([0.0, xj[1]])
    vx = np.array([0.0, vj[0]])
    vy = np.array([0.0, vj[1]])
    w = np.array([wi, wj])
    rr = np.array(r)
    mass = 2400 * np.pi * rr**2
    c = Contacts([0], [1], law, [kn], [ks], fs=[fs0], fn_max=[fn_max], fs_max=[fs_max], mu=[mu])
    c.param[0, 0] = param0
    force = np.zeros((2, 3))
    bi = np.zeros(1, np.int64); bs = np.zeros(1, np.int64); bm = np.zeros(1, np.int8)
    bx = np.zeros(1); by = np.zeros(1); bc = np.zeros(1, np.int64)
    energy = np.zeros(kernels.N_ENERGY)
    z = np.zeros(2)
    particles = (x, y, z, vx, vy, w, rr, mass, z, force, np.zeros((2, 3)), np.zeros((2, 3), np.int8),
                 np.zeros((2, 3)), x.copy(), y.copy())
    kernels.contact_forces(7, dt, 0.0, particles, tuple(getattr(c, f) for f in Contacts.FIELDS),
                           (bi, bs, bm, bx, by, bc), energy)
    return c, force, (bi, bs, bm, bx, by, bc, energy)


def test_stiffness_eq_3_5_unequal_radii():
    kn, ks = bond.stiffness(E, 0.5, 1e-3, 1.6e-3, KR)
    assert kn == pytest.approx(E * 0.5 * 2e-3 / 2.6e-3, rel=1e-14)
    assert ks == pytest.approx(kn / KR, rel=1e-14)
    assert bond.strength_from_stress(4e6, 1.0, 1e-3, 1.6e-3) == pytest.approx(4e6 * 2e-3, rel=1e-14)


def test_kinematics_and_relative_velocity():
    nx, ny, d, dn, ai, aj = kinematics(0.0, 0.0, 3e-3, 4e-3, 2e-3, 2.5e-3)
    assert (nx, ny, d) == pytest.approx((0.6, 0.8, 5e-3))
    assert dn == pytest.approx(0.5e-3) and ai == pytest.approx(2.25e-3) and aj == pytest.approx(2.75e-3)
    # j translating along t = (-0.8, 0.6) at 1 m/s, i spinning at 10 rad/s
    vn, vt = relative_velocity(nx, ny, 0.0, 0.0, 10.0, -0.8, 0.6, 0.0, ai, aj)
    assert vn == pytest.approx(0.0, abs=1e-15) and vt == pytest.approx(1.0 - 10.0 * ai)


def test_bond_normal_shear_and_moments_hand_formulas():
    dt, un, v, wi, wj = 1e-7, 2e-7, 0.3, 5.0, -2.0
    c, f, _ = one_step((2 * R + un, 0.0), vj=(0.0, v), wi=wi, wj=wj, dt=dt)
    a = R + un / 2
    fn = KN * un                        # tension, pulls i towards +x
    fs = KS * (v - wi * a - wj * a) * dt
    assert c.fn[0] == pytest.approx(fn, rel=1e-12)
    assert c.fs[0] == pytest.approx(fs, rel=1e-12)
    np.testing.assert_allclose(f[0], [fn, fs, a * fs], rtol=1e-12)
    np.testing.assert_allclose(f[1], [-fn, -fs, a * fs], rtol=1e-12)
    assert c.law[0] == BOND


def test_shear_force_is_incremental():
    dt = 1e-7
    c, _, _ = one_step((2 * R, 0.0), vj=(0.0, 0.1), fs0=12.5, dt=dt)
    assert c.fs[0] == pytest.approx(12.5 + KS * 0.1 * dt, rel=1e-12)


def test_bond_breaks_exactly_at_fn_max_in_tension():
    fn_max = 7.2e3
    c, _, brk = one_step((2 * R + 0.999 * fn_max / KN, 0.0), fn_max=fn_max, fs_max=fn_max)
    assert c.law[0] == BOND and brk[5][0] == 0 and c.fn[0] == pytest.approx(0.999 * fn_max)
    c, f, brk = one_step((2 * R + 1.001 * fn_max / KN, 0.0), fn_max=fn_max, fs_max=fn_max)
    assert c.law[0] == LINEAR and brk[5][0] == 1 and brk[2][0] == BREAK_TENSION and brk[1][0] == 7
    assert c.fn[0] == 0.0 and c.fs[0] == 0.0 and np.all(f == 0.0)
    assert brk[3][0] == pytest.approx(R + 0.5005 * fn_max / KN)  # break position: the contact point
    # the bond's spring energy at its rupture is booked as dissipated by rupture, nothing else
    e = brk[6]
    assert e[kernels.E_BOND] == pytest.approx(0.5 * (1.001 * fn_max) ** 2 / KN, rel=1e-9)
    assert e[kernels.E_FRICTION] == e[kernels.E_COHESIVE] == e[kernels.E_DASHPOT] == 0.0


def test_bond_breaks_exactly_at_fs_max_in_shear():
    fs_max, dt = 6e3, 1e-7
    v = 0.0  # no increment: preload the shear force
    c, _, brk = one_step((2 * R, 0.0), vj=(0.0, v), fs0=0.999 * fs_max, fs_max=fs_max, fn_max=1e9, dt=dt)
    assert c.law[0] == BOND and brk[5][0] == 0
    c, _, brk = one_step((2 * R, 0.0), vj=(0.0, -v), fs0=-1.001 * fs_max, fs_max=fs_max, fn_max=1e9, dt=dt)
    assert c.law[0] == LINEAR and brk[2][0] == BREAK_SHEAR and c.fs[0] == 0.0
    assert brk[6][kernels.E_BOND] == pytest.approx(0.5 * (1.001 * fs_max) ** 2 / KS, rel=1e-12)
    # an increment that carries |fs| over fs_max breaks it too
    inc = 0.002 * fs_max / (KS * dt)
    c, _, brk = one_step((2 * R, 0.0), vj=(0.0, inc), fs0=0.999 * fs_max, fs_max=fs_max, fn_max=1e9, dt=dt)
    assert c.law[0] == LINEAR and brk[2][0] == BREAK_SHEAR


def test_broken_bond_carries_no_tension_but_compression():
    c, f, brk = one_step((2 * R + 1e-6, 0.0), law=LINEAR)
    assert c.fn[0] == 0.0 and c.fs[0] == 0.0 and np.all(f == 0)
    assert brk[6][kernels.E_FRICTION] == 0.0  # it held no shear force
    # an opening contact forgets its shear force: the spring's energy is booked with friction
    c, _, brk = one_step((2 * R + 1e-6, 0.0), law=LINEAR, fs0=40.0)
    assert c.fs[0] == 0.0 and brk[6][kernels.E_FRICTION] == pytest.approx(0.5 * 40.0**2 / KS, rel=1e-14)
    c, f, _ = one_step((2 * R - 1e-7, 0.0), law=LINEAR)
    assert c.fn[0] == pytest.approx(-KN * 1e-7, rel=1e-8)
    assert f[0, 0] == pytest.approx(-KN * 1e-7, rel=1e-8)  # i pushed towards -x


def test_linear_coulomb_limit():
    dt = 1e-7
    c, _, brk = one_step((2 * R - 1e-7, 0.0), vj=(0.0, 10.0), law=LINEAR, mu=0.5, dt=dt)
    assert c.fs[0] == pytest.approx(0.5 * KN * 1e-7, rel=1e-8)  # KS*10*dt = 5.7e3 N > mu|fn| = 1e3 N
    # slip dissipates the step's mean shear force (from 0 to the cap) times the slip (trial - cap) / ks
    trial = KS * 10.0 * dt
    assert brk[6][kernels.E_FRICTION] == pytest.approx(0.5 * c.fs[0] * (trial - c.fs[0]) / KS, rel=1e-6)
    # a sticking contact dissipates nothing
    _, _, brk = one_step((2 * R - 1e-7, 0.0), vj=(0.0, 0.01), law=LINEAR, mu=0.5, dt=dt)
    assert brk[6][kernels.E_FRICTION] == 0.0
    assert linear.shear_force(KS, 0.5, 0.0, -1.0, -100.0) == -50.0
    assert linear.shear_force(KS, 0.5, 3.0, 0.0, 0.0) == 0.0


def test_bar_works_in_tension_and_compression():
    l0 = 2.1e-3
    for d in (2.2e-3, 2.0e-3):
        c, f, _ = one_step((d, 0.0), law=BAR, kn=1e6, ks=0.0, param0=l0)
        assert c.fn[0] == pytest.approx(1e6 * (d - l0), rel=1e-12) and f[0, 2] == 0.0


def test_break_mode_order():
    assert bond.break_mode(10.0, 10.0, 10.0, 10.0) == BREAK_TENSION
    assert bond.break_mode(-5.0, -10.0, 10.0, 10.0) == BREAK_SHEAR
    assert bond.break_mode(9.9, 9.9, 10.0, 10.0) == 0
