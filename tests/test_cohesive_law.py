"""Cohesive bilinear law (thesis 4.3.1): energy U_c under f-delta, unload-reload on the damaged slope."""
import math

import numpy as np
import pytest

from dem.laws import cohesive

KN, KR = 2e10, 4.5
KS = KN / KR
FN, FS = 8e3, 8e3
UC = 100.0 * 1.0 * 1e-3  # G_c = 100 N/m, t = 1 m, R = 1 mm (eq 4.13)


def work_along(path_n, path_s):
    """Work of the contact force along a displacement path (trapezoid rule) and the final damage."""
    d = 0.0
    w = 0.0
    f_prev = np.zeros(2)
    for k in range(1, len(path_n)):
        fn, fs, d = cohesive.forces(KN, KS, FN, FS, UC, path_n[k], path_s[k], d)
        f = np.array([fn, fs])
        w += 0.5 * np.dot(f + f_prev, [path_n[k] - path_n[k - 1], path_s[k] - path_s[k - 1]])
        f_prev = f
    return w, d


@pytest.mark.parametrize("angle", [90.0, 0.0, 30.0, 60.0])  # 90: pure tension, 0: pure shear
def test_area_under_curve_is_fracture_energy(angle):
    th = math.radians(angle)
    # drive along a fixed force direction: delta_n / delta_s chosen so that atan(kn dn / ks ds) = theta
    dirn = np.array([math.sin(th) / KN, math.cos(th) / KS])
    dirn /= np.linalg.norm(dirn)
    ke = cohesive.effective_stiffness(KN, KS, th)
    fmax = cohesive.peak_force(FN, FS, th)
    dmax = 2 * UC / fmax
    s = np.linspace(0, 1.2 * dmax / max(dirn @ [math.sin(th), math.cos(th)], 1e-12), 20_001)
    w, d = work_along(s * dirn[0], s * dirn[1])
    assert d == 1.0
    assert w == pytest.approx(UC, rel=2e-4)  # trapezoid error at the two kinks, O(1/n)
    assert fmax / ke < dmax  # softening branch exists for these numbers


@pytest.mark.parametrize("angle, ke_hand, fmax_hand", [
    # eq 4.9, 4.10 by hand for fn_max = 8 kN, fs_max = 4 kN, k_s = k_n / 4.5:
    # 45 deg: k_e = 2 kn ks / (kn + ks), f_max = 2 fn fs / (fn + fs) = 5,333.3 N
    (45.0, 2 * KN * KS / (KN + KS), 2 * 8e3 * 4e3 / 12e3),
    # 30 deg (cos^2 = 3/4, sin^2 = 1/4): k_e = kn ks / (0.75 kn + 0.25 ks), f_max = 32e6 / 7e3 = 4,571.4 N
    (30.0, KN * KS / (0.75 * KN + 0.25 * KS), 8e3 * 4e3 / (0.75 * 8e3 + 0.25 * 4e3)),
])
def test_mixed_mode_peak_and_slope_with_unequal_strengths(angle, ke_hand, fmax_hand):
    """The force a contact reaches along a fixed mixed-mode direction is eq 4.10's f_max, on the slope of
    eq 4.9, and the area under |f| - delta (eq 4.8) is U_c: with fn_max != fs_max and k_n != k_s, so that a
    wrong interpolation in theta (e.g. fn sin^2 + fs cos^2) fails."""
    fn_max, fs_max = 8e3, 4e3
    th = math.radians(angle)
    dirn = np.array([math.sin(th) / KN, math.cos(th) / KS])  # k_n dn : k_s ds = sin : cos
    dirn /= np.linalg.norm(dirn)
    dmax = 2 * UC / fmax_hand
    s = np.linspace(0.0, 1.5 * dmax / (dirn @ [math.sin(th), math.cos(th)]), 40_001)
    d = 0.0
    f_mag = np.empty(s.size)
    along = np.empty(s.size)
    for k, sk in enumerate(s):
        dn, ds = sk * dirn
        fn, fs, d = cohesive.forces(KN, KS, fn_max, fs_max, UC, dn, ds, d)
        f_mag[k] = math.hypot(fn, fs)
        along[k] = dn * math.sin(th) + ds * math.cos(th)  # eq 4.8
        if k:  # the force keeps the direction theta of eq 4.7 while it softens
            assert math.atan2(fn, fs) == pytest.approx(th, abs=1e-9) or f_mag[k] == 0.0
    assert d == 1.0
    assert f_mag.max() == pytest.approx(fmax_hand, rel=1e-4)
    k1 = np.searchsorted(along, 0.5 * fmax_hand / ke_hand)  # on the elastic branch
    assert f_mag[k1] / along[k1] == pytest.approx(ke_hand, rel=1e-9)
    # delta_e = f_max / k_e, to one step of the path
    assert along[np.argmax(f_mag)] == pytest.approx(fmax_hand / ke_hand, abs=1.01 * (along[1] - along[0]))
    assert np.trapezoid(f_mag, along) == pytest.approx(UC, rel=2e-4)  # eq 4.12: 0.5 f_max delta_max = U_c


def test_unload_reload_follows_damaged_slope_and_dissipates_nothing():
    dn_e = FN / KN
    dmax = 2 * UC / FN
    # load in pure tension into softening, unload to zero, reload to the same point
    up = np.linspace(0, 0.5 * (dn_e + dmax), 2001)
    fn, _, d1 = cohesive.forces(KN, KS, FN, FS, UC, up[-1], 0.0, 0.0)
    assert 0 < d1 < 1
    for x in np.linspace(up[-1], 0.0, 50):  # unloading: secant (1-D) kn, D unchanged
        f, _, d = cohesive.forces(KN, KS, FN, FS, UC, x, 0.0, d1)
        assert d == d1 and f == pytest.approx(KN * (1 - d1) * x, rel=1e-12)
    path = np.concatenate([np.linspace(up[-1], 0.0, 201), np.linspace(0.0, up[-1], 201)])
    d = d1
    w = 0.0
    fp = cohesive.forces(KN, KS, FN, FS, UC, path[0], 0.0, d)[0]
    for k in range(1, path.size):
        f, _, d = cohesive.forces(KN, KS, FN, FS, UC, path[k], 0.0, d)
        w += 0.5 * (f + fp) * (path[k] - path[k - 1])
        fp = f
    assert d == d1 and abs(w) < 1e-9 * UC  # a closed elastic cycle
    # past the previous peak, damage grows again
    assert cohesive.forces(KN, KS, FN, FS, UC, 1.01 * up[-1], 0.0, d1)[2] > d1


def test_compression_does_not_damage():
    f, fs, d = cohesive.forces(KN, KS, FN, FS, UC, -1e-3, 0.0, 0.0)
    assert d == 0.0 and f == pytest.approx(-KN * 1e-3)
    f, fs, d = cohesive.forces(KN, KS, FN, FS, UC, -1e-6, 0.0, 0.7)
    assert f == pytest.approx(-KN * 1e-6) and d == 0.7


def test_eq_4_9_4_10_limits():
    assert cohesive.effective_stiffness(KN, KS, math.pi / 2) == pytest.approx(KN)
    assert cohesive.effective_stiffness(KN, KS, 0.0) == pytest.approx(KS)
    assert cohesive.peak_force(1.0, 2.0, math.pi / 2) == pytest.approx(1.0)
    assert cohesive.peak_force(1.0, 2.0, 0.0) == pytest.approx(2.0)
    assert cohesive.fracture_energy(120.0, 1.0, 1e-3, 2e-3) == pytest.approx(0.12)
    # the other reading of eq 4.13 (the section 2 t min R of eq 4.11): twice the energy
    assert cohesive.fracture_energy(120.0, 1.0, 1e-3, 2e-3, cohesive.energy_width_factor("diameter")) == \
        pytest.approx(0.24)


def test_energy_width_is_checked():
    from dem.errors import ConfigError

    assert cohesive.energy_width_factor("radius") == 1.0
    with pytest.raises(ConfigError, match="energy_width = 'area'.*radius, diameter"):
        cohesive.energy_width_factor("area")


@pytest.mark.parametrize("angle", [90.0, 60.0, 20.0])  # 90: pure tension; 60, 20: mixed mode (force direction)
def test_engine_two_particles_dissipate_u_c(angle):
    """Through the explicit engine (kernels + Simulation): particle j driven away from a fixed particle i
    along a fixed force direction; the work of the driving force until rupture equals U_c (eq 4.12-4.13),
    the contact is then reported broken and follows the linear law."""
    from dem.laws import COHESIVE, LINEAR
    from dem.solver.explicit import Simulation
    from dem.state import Contacts, Particles

    r = 1e-3
    p = Particles(np.array([0.0, 2 * r]), np.array([0.0, 0.0]), np.array([r, r]), thickness=1.0)
    c = Contacts([0], [1], COHESIVE, [KN], [KS], fn_max=[FN], fs_max=[FS])
    c.param[0, 1] = UC
    sim = Simulation(p, c, alpha=0.0, dt=1e-7, record_every=1, check_every=10_000, progress=False)
    sim.add_group("i", [0])
    sim.add_group("j", [1])
    th = math.radians(angle)
    # displacement direction of j (normal = +x, tangential = +y) that keeps the force angle at theta
    u = np.array([math.sin(th) / KN, math.cos(th) / KS])
    u /= np.linalg.norm(u)
    fmax = cohesive.peak_force(FN, FS, th)
    dmax = 2 * UC / fmax
    s_end = 1.3 * dmax / (u @ [math.sin(th), math.cos(th)])
    n = 4000
    v = s_end / (n * sim.dt)
    sim.fix("i")
    sim.set_velocity("j", vx=v * u[0], vy=v * u[1], omega=0.0)
    sim.run(n)
    h = sim.history_arrays()
    fx, fy = h["j.fx"], h["j.fy"]  # force of the contact on j
    ux, uy = h["j.ux"], h["j.uy"]
    # work done by the driver against the contact: -int F_contact . du (trapezoid)
    w = -np.sum(0.5 * (fx[1:] + fx[:-1]) * np.diff(ux) + 0.5 * (fy[1:] + fy[:-1]) * np.diff(uy))
    w -= 0.5 * (fx[0] * ux[0] + fy[0] * uy[0])  # first recorded step from the rest state
    assert w == pytest.approx(UC, rel=5e-3)
    assert sim.c.law[0] == LINEAR and sim.c.damage[0] == 1.0
    assert len(sim.breaks["step"]) == 1
    assert sim.breaks["mode"][0] == ("tension" if angle > 45.0 else "shear")
    assert abs(fx[-1]) + abs(fy[-1]) == 0.0


@pytest.mark.parametrize("energy_width, c_factor", [("radius", 1.0), ("diameter", 2.0)])
def test_sections_of_eq_4_11_and_4_13_on_two_unequal_disks(energy_width, c_factor):
    """Two disks R_i = 1 mm, R_j = 1.5 mm, t = 0.5 m, built by the campaigns' contact builder and pulled
    apart in pure tension through the engine: the peak force is sigma_n 2 t min(R_i, R_j) (eq 4.11) and the
    area under f-delta is G_c c t min(R_i, R_j) (eq 4.12-4.13), c = 1 (radius) or 2 (diameter)."""
    from dem.experiments.wst_cohesive import CohesiveMaterial, cohesive_contacts
    from dem.solver.explicit import Simulation
    from dem.state import Particles

    r_i, r_j, t = 1e-3, 1.5e-3, 0.5
    sigma, g_c = 4e6, 100.0
    p = Particles(np.array([0.0, r_i + r_j]), np.array([0.0, 0.0]), np.array([r_i, r_j]), thickness=t)
    mat = CohesiveMaterial(2e10, 4.5, sigma, sigma, g_c)
    c = cohesive_contacts(p, np.array([0]), np.array([1]), np.array([False]), mat, None, energy_width)
    fn_max_hand = sigma * 2 * t * 1e-3                   # 4,000 N
    u_c_hand = g_c * c_factor * t * 1e-3                 # 0.05 J (radius) or 0.1 J (diameter)
    assert c.fn_max[0] == pytest.approx(fn_max_hand, rel=1e-14)
    assert c.param[0, 1] == pytest.approx(u_c_hand, rel=1e-14)
    sim = Simulation(p, c, alpha=0.0, dt=1e-7, record_every=1, check_every=10_000, progress=False)
    sim.add_group("i", [0])
    sim.add_group("j", [1])
    d_max = 2 * u_c_hand / fn_max_hand                 # eq 4.12: 25 um or 50 um
    n = 4000
    sim.fix("i")
    sim.set_velocity("j", vx=1.3 * d_max / (n * sim.dt), vy=0.0, omega=0.0)
    sim.run(n)
    h = sim.history_arrays()
    fx, ux = h["j.fx"], h["j.ux"]
    area = -np.sum(0.5 * (fx[1:] + fx[:-1]) * np.diff(ux)) - 0.5 * fx[0] * ux[0]
    assert -fx.min() == pytest.approx(fn_max_hand, rel=2e-3)   # one displacement step of 4000 past the peak
    assert area == pytest.approx(u_c_hand, rel=5e-3)
    assert sim.c.damage[0] == 1.0 and fx[-1] == 0.0


def test_trig_free_forces_equal_the_theta_form():
    """cohesive.forces (no trigonometry, the kernels' law) against forces_theta (eq 4.7-4.10 with theta)
    over random tension / compression / shear / mixed states, damaged or not, and the degenerate cases."""
    rng = np.random.default_rng(7)
    dmax = 2 * UC / min(FN, FS)
    cases = [(0.0, 0.0, 0.0), (0.0, 0.0, 0.4), (-1e-4, 0.0, 0.0), (1e-7, 0.0, 0.0), (0.0, -1e-7, 0.2)]
    for _ in range(5000):
        dn = rng.uniform(-1.0, 1.5) * dmax * rng.choice([1e-4, 1e-2, 1.0])
        ds = rng.uniform(-1.5, 1.5) * dmax * rng.choice([0.0, 1e-4, 1e-2, 1.0])
        cases.append((dn, ds, rng.choice([0.0, rng.uniform(0, 1)])))
    for dn, ds, d0 in cases:
        for kn, ks, fnm, fsm, uc in ((KN, KS, FN, FS, UC), (KN, KN, FN, 0.3 * FS, 1e-9)):  # also brittle
            fast = cohesive.forces(kn, ks, fnm, fsm, uc, dn, ds, d0)
            ref = cohesive.forces_theta(kn, ks, fnm, fsm, uc, dn, ds, d0)
            scale = max(abs(kn * dn), abs(ks * ds), 1e-300)
            assert abs(fast[0] - ref[0]) <= 1e-12 * scale and abs(fast[1] - ref[1]) <= 1e-12 * scale
            assert abs(fast[2] - ref[2]) <= 1e-12


@pytest.mark.parametrize("angle", [90.0, 0.0, 45.0])
@pytest.mark.parametrize("frac", [0.3, 0.7, 0.95])
def test_dissipated_energy_is_the_work_of_a_load_unload_cycle(angle, frac):
    """dissipated_energy(D) = the work of loading a contact (along a fixed force direction) into the
    softening branch and unloading it to zero along its secant (the energy not given back)."""
    th = math.radians(angle)
    dirn = np.array([math.sin(th) / KN, math.cos(th) / KS])
    dirn /= np.linalg.norm(dirn)
    proj = dirn @ [math.sin(th), math.cos(th)]  # displacement along the force per unit of path
    ke = cohesive.effective_stiffness(KN, KS, th)
    fmax = cohesive.peak_force(FN, FS, th)
    d_e, d_max = fmax / ke, 2 * UC / fmax
    kappa = d_e + frac * (d_max - d_e)
    s = np.concatenate([np.linspace(0, kappa / proj, 20_001), np.linspace(kappa / proj, 0, 2_001)[1:]])
    w, d = work_along(s * dirn[0], s * dirn[1])
    assert 0 < d < 1
    fn, fs, _ = cohesive.forces(KN, KS, FN, FS, UC, kappa / proj * dirn[0], kappa / proj * dirn[1], d)
    e = cohesive.dissipated_energy(KN, KS, FN, FS, UC, fn, fs, d)
    assert e == pytest.approx(w, rel=5e-4)
    # the ends: nothing before damage, U_c once broken
    assert cohesive.dissipated_energy(KN, KS, FN, FS, UC, fn, fs, 0.0) == 0.0
    assert cohesive.dissipated_energy(KN, KS, FN, FS, UC, 0.0, 0.0, 1.0) == UC


def path_account(path_n, path_s):
    """(work of the contact force along the path by the trapezoid rule, damage dissipation summed step by
    step (damage_dissipation), free energy psi at the end, final damage) for a displacement path."""
    d = 0.0
    w = diss = 0.0
    f_prev = np.zeros(2)
    for k in range(1, len(path_n)):
        fn, fs, d_new = cohesive.forces(KN, KS, FN, FS, UC, path_n[k], path_s[k], d)
        diss += cohesive.damage_dissipation(KN, KS, path_n[k], path_s[k], d, d_new)
        d = d_new
        f = np.array([fn, fs])
        w += 0.5 * np.dot(f + f_prev, [path_n[k] - path_n[k - 1], path_s[k] - path_s[k - 1]])
        f_prev = f
    dn, ds = path_n[-1], path_s[-1]
    psi = 0.5 * (1 - d) * (KN * max(dn, 0.0) ** 2 + KS * ds**2) + 0.5 * KN * min(dn, 0.0) ** 2
    return w, diss, psi, d


@pytest.mark.parametrize("angle", [90.0, 0.0, 30.0, 60.0])
def test_damage_dissipation_of_a_fixed_mode_path(angle):
    """Summed over a path of fixed mode, the free-energy drop Y dD is the area of Figure C.1: U_c at
    rupture, and at any intermediate damage the closed form dissipated_energy (0.5 kappa f_max D)."""
    th = math.radians(angle)
    dirn = np.array([math.sin(th) / KN, math.cos(th) / KS])
    dirn /= np.linalg.norm(dirn)
    fmax = cohesive.peak_force(FN, FS, th)
    s = np.linspace(0, 1.2 * (2 * UC / fmax) / (dirn @ [math.sin(th), math.cos(th)]), 20_001)
    w, diss, psi, d = path_account(s * dirn[0], s * dirn[1])
    assert d == 1.0 and psi == 0.0
    assert diss == pytest.approx(UC, rel=5e-4)  # O(1/n) at the kinks, as the work
    assert diss == pytest.approx(w, rel=5e-4)
    part = s[: s.size // 4]  # into softening, not broken
    w, diss, psi, d = path_account(part * dirn[0], part * dirn[1])
    assert 0.5 < d < 1.0
    fn, fs, _ = cohesive.forces(KN, KS, FN, FS, UC, part[-1] * dirn[0], part[-1] * dirn[1], d)
    assert diss == pytest.approx(cohesive.dissipated_energy(KN, KS, FN, FS, UC, fn, fs, d), rel=2e-3)
    assert w == pytest.approx(diss + psi, rel=1e-3)  # work = dissipated + stored (O(1/n) steps)


def test_damage_dissipation_follows_a_change_of_mode():
    """Tension into softening, then shear at a held opening until rupture: the damage was driven by two
    modes, and the work done on the contact (all dissipated: psi = 0 at D = 1) is not U_c. The step sum
    follows the work; the closed form of dissipated_energy, which books U_c at rupture, does not."""
    n = 20_001
    dmax = 2 * UC / FN
    a = np.linspace(0.0, 0.3 * dmax, n)
    path_n = np.concatenate([a, np.full(n, a[-1])])
    path_s = np.concatenate([np.zeros(n), np.linspace(0.0, 6 * UC / FS, n)])
    w, diss, psi, d = path_account(path_n, path_s)
    assert d == 1.0 and psi == 0.0
    assert diss == pytest.approx(w, rel=5e-4)
    assert diss < 0.9 * UC  # measured 0.808 U_c: the mode change lowered the energy to rupture


def test_damage_dissipation_is_zero_off_the_envelope():
    """Unloading and reloading inside the envelope leave D alone: no dissipation; compression neither."""
    dn_e = FN / KN
    dmax = 2 * UC / FN
    peak = 0.5 * (dn_e + dmax)
    _, _, d1 = cohesive.forces(KN, KS, FN, FS, UC, peak, 0.0, 0.0)
    for x in np.concatenate([np.linspace(peak, -peak, 51), np.linspace(-peak, peak, 51)]):
        _, _, d = cohesive.forces(KN, KS, FN, FS, UC, x, 0.0, d1)
        assert cohesive.damage_dissipation(KN, KS, x, 0.0, d1, d) == 0.0
    assert cohesive.damage_dissipation(KN, KS, -1e-3, 0.0, 0.2, 0.5) == pytest.approx(0.0)  # no tensile part
    assert cohesive.damage_dissipation(KN, KS, 1e-6, 2e-6, 0.2, 0.5) == pytest.approx(
        0.5 * (KN * 1e-12 + KS * 4e-12) * 0.3, rel=1e-12)
