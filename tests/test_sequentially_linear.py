"""Sequentially linear rupture solver (dem.solver.sequentially_linear): physics checks on small specimens."""
import math
import numpy as np
import pytest

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.laws import BREAK_SHEAR, BREAK_TENSION
from dem.solver.implicit import SingularSystemError
from dem.solver.sequentially_linear import (SequentiallyLinear, add_contact_block, add_contact_block_reference,
                                            critical_factors, critical_factors_reference, lost_load_paths,
                                            lost_load_paths_reference)
from dem.state import Contacts, Particles

R = 1e-3
E_CMOD = 20e9
K_RATIO = 3.5
KN = E_CMOD * 1.0 * 2 * R / (2 * R)  # eq 3.5, t = 1 m, equal radii: 2e10 N/m


def pair(fn_max=7.2e3, fs_max=7.2e3, **kw):
    p = Particles(x=[0.0, 2 * R], y=[0.0, 0.0], r=[R, R])
    c = make_bonds(p, E_CMOD, K_RATIO, fn_max=fn_max, fs_max=fs_max, bond_gap=1e-12)
    assert c.m == 1
    sla = SequentiallyLinear(p, c, **kw)
    sla.add_group("i", [0])
    sla.add_group("j", [1])
    sla.fix("i")
    return sla


def test_single_bond_in_tension_breaks_at_fn_max_and_the_load_drops_to_zero():
    sla = pair()
    sla.prescribe("j", ux=1e-6, uy=0.0, rotation=0.0)  # unit pattern: open the bond by 1 um
    res = sla.run(lambda sol: sol.reaction("j")[0] * -1.0)  # the support pulls j along +x
    assert res.n_events == 1 and res.stopped_by == "stop_fraction"
    assert res.break_mode[0] == BREAK_TENSION
    # lambda = fn_max / (kn * 1 um); the force at break is fn_max; nothing is left after it
    assert res.load_factor[0] == pytest.approx(7.2e3 / (KN * 1e-6), rel=1e-12)
    assert res.peak_force == pytest.approx(7.2e3, rel=1e-12)
    assert res.break_fn[0] == pytest.approx(7.2e3, rel=1e-12)
    assert res.force_unit_after[0] == 0.0
    # released energy = fn_max^2 / (2 kn) = all the energy the pair held
    e = 7.2e3**2 / (2 * KN)
    assert res.energy_released[0] == pytest.approx(e, rel=1e-12)
    assert res.energy_drop()[0] == pytest.approx(e, rel=1e-12)
    assert res.break_x[0] == pytest.approx(R) and res.break_y[0] == pytest.approx(0.0, abs=1e-15)


def test_single_bond_in_shear_breaks_at_fs_max():
    sla = pair(fs_max=3.0e3)
    sla.prescribe("j", ux=0.0, uy=1e-6, rotation=0.0)  # slide j along t = (0, 1)
    res = sla.run(lambda sol: -sol.reaction("j")[1])
    ks = KN / K_RATIO
    assert res.break_mode[0] == BREAK_SHEAR
    assert res.load_factor[0] == pytest.approx(3.0e3 / (ks * 1e-6), rel=1e-12)
    assert abs(res.break_fs[0]) == pytest.approx(3.0e3, rel=1e-12)
    assert res.energy_released[0] == pytest.approx(3.0e3**2 / (2 * ks), rel=1e-12)


def test_criterion_matches_the_bond_law():
    rng = np.random.default_rng(3)
    m = 500
    fn1 = rng.normal(size=m)
    fs1 = rng.normal(size=m)
    fs1[:20] = 0.0
    fn1[20:40] = 0.0
    fn_max = rng.uniform(0.5, 2, m)
    fs_max = rng.uniform(0.5, 2, m)
    intact = rng.random(m) < 0.9
    lam, mode = critical_factors(fn1, fs1, fn_max, fs_max, intact)
    lam_r, mode_r = critical_factors_reference(fn1, fs1, fn_max, fs_max, intact)
    np.testing.assert_array_equal(mode, mode_r)
    np.testing.assert_allclose(lam, lam_r, rtol=1e-15)
    from dem.laws import bond
    for c in np.nonzero(np.isfinite(lam))[0][:100]:  # just below: holds; at lambda: breaks in that mode
        assert bond.break_mode(lam[c] * (1 - 1e-9) * fn1[c], lam[c] * (1 - 1e-9) * fs1[c], fn_max[c], fs_max[c]) == 0
        assert bond.break_mode(lam[c] * (1 + 1e-12) * fn1[c], lam[c] * (1 + 1e-12) * fs1[c], fn_max[c],
                               fs_max[c]) == mode[c]


def chain(fn_max):
    """A straight chain of len(fn_max) + 1 disks along x, every disk's y and rotation held."""
    n = len(fn_max) + 1
    p = Particles(x=2 * R * np.arange(n), y=np.zeros(n), r=np.full(n, R))
    c = make_bonds(p, E_CMOD, K_RATIO, fn_max=1.0, fs_max=1e9, bond_gap=1e-12)
    assert c.m == n - 1
    c.fn_max[:] = fn_max
    sla = SequentiallyLinear(p, c)
    sla.add_group("left", [0])
    sla.add_group("right", [n - 1])
    sla.add_group("guides", np.arange(1, n - 1))
    sla.fix("left")
    sla.prescribe("guides", uy=0.0, rotation=0.0)
    sla.prescribe("right", ux=1e-6, uy=0.0, rotation=0.0)
    return sla, c


def test_a_chain_breaks_at_its_weakest_link():
    fn_max = [7.0e3, 6.5e3, 5.0e3, 6.9e3]
    sla, c = chain(fn_max)
    res = sla.run(lambda sol: -sol.reaction("right")[0])
    assert res.n_events == 1 and res.break_contact[0] == 2
    # in series every link carries the same force: the chain fails at min(fn_max) = 5 kN
    assert res.peak_force == pytest.approx(5.0e3, rel=1e-10)
    assert res.load_factor[0] == pytest.approx(5.0e3 / (KN / 4) / 1e-6, rel=1e-10)
    assert res.force_unit_after[0] == pytest.approx(0.0, abs=1e-6 * res.force_unit_before[0])
    # the weakest link releases its own fn^2/(2 kn); the chain loses the energy of all four links
    e1 = 5.0e3**2 / (2 * KN)
    assert res.energy_released[0] == pytest.approx(e1, rel=1e-10)
    assert res.energy_drop()[0] == pytest.approx(4 * e1, rel=1e-10)


@pytest.fixture(scope="module")
def small_plate():
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static
    from dem.packing import generate_packing

    pk = generate_packing(0.012, 0.036, 0.0008, seed=1, progress=False)
    res = uniaxial_tension_quasi_static(pk.particles, pk.width, pk.height, e_cmod=2e10, k_ratio=3.5,
                                        fn_max=7.2e3, fs_max=7.2e3, half_crack=0.002)
    return pk, res


def test_released_energy_identities_on_a_small_plate(small_plate):
    _, res = small_plate
    r = res.rupture
    assert r.n_events >= 3 and r.stopped_by == "stop_fraction"
    # Clapeyron at every event: the contacts' energy = the supports' work on the prescribed displacements
    np.testing.assert_allclose(r.energy_unit_before, r.work_unit_before, rtol=1e-8)
    np.testing.assert_allclose(r.energy_unit_before, 0.5 * r.force_unit_before * res.l0, rtol=1e-8)
    # each break at fixed load releases at least its own bond's spring energy (its share of the drop)
    assert np.all(r.energy_drop() >= r.energy_released * (1 - 1e-9))
    assert np.all(r.energy_released > 0)
    # envelope: work of the supports (area under Sigma-eps times the volume) = stored energy at the end +
    # the drops at the breaks
    d, f = r.envelope()
    work = res.l0 * float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d)))
    stored_end = r.envelope_factor[-1] ** 2 * r.energy_unit_after[-1]
    assert work == pytest.approx(stored_end + r.energy_drop(envelope=True).sum(), rel=1e-9)
    # the equilibrium path and the envelope share the peak
    assert r.peak_force == pytest.approx(float(np.max(r.envelope_force_before)), rel=1e-12)


def test_a_tolerance_cg_cannot_reach_falls_back_to_the_floor(small_plate):
    """A CG tolerance that no solve can reach (0: an exact residual) is not met on a fresh factorisation, as
    the rounding floor of an ill-conditioned stiffness is not: every solve is repeated at CG_RTOL_FLOOR
    (counted), and the path is the default tolerance's."""
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static

    pk, res = small_plate
    floor = uniaxial_tension_quasi_static(pk.particles, pk.width, pk.height, e_cmod=2e10, k_ratio=3.5, fn_max=7.2e3,
                                          fs_max=7.2e3, half_crack=0.002, cg_rtol=0.0)
    assert res.rupture.n_floor_solves == 0 and 0 < floor.rupture.n_floor_solves <= floor.rupture.n_solves
    assert floor.rupture.n_events == res.rupture.n_events
    assert floor.sigma_max == pytest.approx(res.sigma_max, rel=1e-8)


def test_lost_load_path_search_matches_brute_force():
    rng = np.random.default_rng(7)
    for trial in range(12):
        n = 40
        m = 70
        i = rng.integers(0, n, m)
        j = rng.integers(0, n, m)
        ok = i != j
        i, j = np.minimum(i, j)[ok], np.maximum(i, j)[ok]
        m = i.size
        intact = rng.random(m) < 0.8
        held = rng.random(n) < 0.1
        removed = np.zeros(n, bool)
        ends = np.concatenate([i, j])
        order = np.argsort(ends, kind="stable")
        ptr = np.searchsorted(ends[order], np.arange(n + 1)).astype(np.int64)
        adj_c = np.concatenate([np.arange(m), np.arange(m)])[order]
        adj_o = np.concatenate([j, i])[order]
        got = lost_load_paths(ptr, adj_c, adj_o, intact, held, removed)
        want = lost_load_paths_reference(n, i, j, intact, held, removed)
        np.testing.assert_array_equal(got, want)


def test_dangling_particle_is_removed_not_solved_into_nan():
    # a held pair pulled apart plus a third disk hanging from one of them by a single bond: a mechanism
    # (it rolls about the contact point); the solver removes it and says so
    p = Particles(x=[0.0, 2 * R, 0.0], y=[0.0, 0.0, 2 * R], r=[R, R, R])
    c = make_bonds(p, E_CMOD, K_RATIO, fn_max=7.2e3, fs_max=7.2e3, bond_gap=1e-12)
    assert c.m == 2
    sla = SequentiallyLinear(p, c)
    sla.add_group("i", [0])
    sla.add_group("j", [1])
    sla.fix("i")
    sla.prescribe("j", ux=1e-6, uy=0.0, rotation=0.0)
    res = sla.run(lambda sol: -sol.reaction("j")[0])
    assert res.detached_particles.tolist() == [2] and res.detached_event.tolist() == [-1]
    assert res.peak_force == pytest.approx(7.2e3, rel=1e-12) and np.isfinite(res.force).all()


def test_cluster_cut_loose_by_a_break_is_removed():
    # 0 fixed, 1 pulled along x, both through disk 2 (bonds 0-2, 2-1); a triangle 2-3-4 sits on 2. When the
    # weakest bond 0-2 breaks, {2, 3, 4} hangs from 1 by the single bond 2-1 (a mechanism): it is removed
    from dem.laws import BOND
    x = [0.0, 4 * R, 2 * R, 2 * R, 2 * R + np.sqrt(3) * R]
    y = [0.0, 0.0, 0.0, 2 * R, 3 * R]
    p = Particles(x=x, y=y, r=np.full(5, R))
    i = np.array([0, 1, 2, 2, 3])
    j = np.array([2, 2, 3, 4, 4])
    c = Contacts(i, j, BOND, np.full(5, KN), np.full(5, KN / K_RATIO), fn_max=[5.0e3, 7.2e3, 7.2e3, 7.2e3, 7.2e3],
                 fs_max=np.full(5, 7.2e3))
    sla = SequentiallyLinear(p, c)
    sla.add_group("i", [0])
    sla.add_group("j", [1])
    sla.fix("i")
    sla.prescribe("j", ux=1e-6, uy=0.0, rotation=0.0)
    res = sla.run(lambda sol: -sol.reaction("j")[0])
    assert res.n_events == 1 and res.break_contact[0] == 0
    assert res.peak_force == pytest.approx(5.0e3, rel=1e-10)
    assert sorted(res.detached_particles.tolist()) == [2, 3, 4] and set(res.detached_event.tolist()) == {0}
    assert res.force_unit_after[0] == 0.0 and np.isfinite(res.force).all()


def test_a_mechanism_is_solved_with_exact_forces():
    # j held along x only: its y and rotation are free with one bond (one shear equation for two
    # unknowns, a disk free to roll about i): K_ff is singular, the system consistent, the forces unique
    sla = pair()
    sla.prescribe("j", ux=1e-6)
    res = sla.run(lambda sol: -sol.reaction("j")[0])
    assert res.n_events == 1 and res.break_mode[0] == BREAK_TENSION
    assert res.load_factor[0] == pytest.approx(7.2e3 / (KN * 1e-6), rel=1e-9)
    assert res.break_fs[0] == pytest.approx(0.0, abs=1e-6)


def test_a_solve_that_fails_is_a_clear_error_not_a_nan(monkeypatch):
    from dem.solver import sequentially_linear

    def broken_pcg(matvec, precond, b, x0, tol, maxiter):
        return np.full(b.size, np.nan), 1

    sla, _ = chain([7.0e3, 6.0e3])
    monkeypatch.setattr(sequentially_linear, "pcg", broken_pcg)
    with pytest.raises(SingularSystemError, match="residual"):
        sla.run(lambda sol: -sol.reaction("right")[0])


def test_unsupported_laws_and_bad_keys_are_config_errors():
    p = Particles(x=[0.0, 2 * R], y=[0.0, 0.0], r=[R, R])
    c = make_bonds(p, E_CMOD, K_RATIO, fn_max=7.2e3, fs_max=7.2e3, bond_gap=1e-12)
    c2 = Contacts(c.i, c.j, 3, c.kn, c.ks, fn_max=c.fn_max, fs_max=c.fs_max)  # L2R fatigue law
    with pytest.raises(ConfigError, match="explicit"):
        SequentiallyLinear(p, c2)
    with pytest.raises(ConfigError, match="closure"):
        SequentiallyLinear(p, c, closure="friction")
    sla = SequentiallyLinear(p, c)
    with pytest.raises(ConfigError, match="prescribed"):
        sla.run(lambda sol: 0.0)


def test_in_place_block_update_matches_reference():
    rng = np.random.default_rng(1)
    data = rng.normal(size=50)
    d2 = data.copy()
    pos = rng.integers(-1, 50, size=(6, 6))
    pn = rng.normal(size=(6, 6))
    ps = rng.normal(size=(6, 6))
    add_contact_block(data, pos, 2.0, 3.0, pn, ps)
    add_contact_block_reference(d2, pos, 2.0, 3.0, pn, ps)
    np.testing.assert_allclose(data, d2, rtol=1e-14)


# ----------------------------------------------------------------------------- saw-tooth (eq 4.6-4.14)
def test_sawtooth_conserves_u_c_and_its_envelope_tends_to_the_bilinear_law():
    from dem.laws.sawtooth import envelope_error, teeth

    k_e, f_max = 2e10, 100.0                 # delta_e = 5 nm
    u_c = 0.3 * 2 * 1.0 * 1e-3               # G_c 0.3 N/m on a 2 mm section: 6e-4 J, delta_max = 12 um
    errs = []
    stretch = []
    for n in (8, 16, 32, 64, 128, 256):
        t = teeth(k_e, f_max, u_c, n)
        # the area under the saw-tooth path = the energy of its drops = U_c of the bilinear law
        d, f = t.path()
        area = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d)))
        assert area == pytest.approx(u_c, rel=1e-10)
        assert t.drops().sum() == pytest.approx(u_c, rel=1e-10)
        assert t.force_peak[0] == f_max and t.scale[0] == 1.0 and t.scale[-1] == 0.0
        assert np.all(np.diff(t.scale) < 0) and np.all(np.diff(t.force_peak) <= 0)
        errs.append(envelope_error(t))
        stretch.append(t.delta_u / (2 * u_c / f_max) - 1)
    # doubling the teeth halves the envelope's distance to the law (the ripple, first order in 1 / N;
    # measured 0.82, 0.38, 0.17, 0.077, 0.035, 0.016 of f_max for delta_max / delta_e = 2400) and quarters
    # the stretch of the teeth's end over delta_max (second order: 1.19, 0.30, 0.081, 0.022, 0.006, 0.0016)
    for a, b in zip(errs, errs[1:]):
        assert b < 0.6 * a
    for a, b in zip(stretch, stretch[1:]):
        assert b < 0.35 * a
    assert errs[-1] < 0.02 and stretch[-1] < 0.002


def test_sawtooth_brittle_contact_is_one_tooth():
    from dem.laws.sawtooth import teeth

    t = teeth(2e10, 100.0, 0.4 * 100.0 * 100.0 / 2e10, 8)   # U_c below f_max delta_e / 2
    assert t.n_teeth == 1 and t.scale.tolist() == [1.0, 0.0]
    with pytest.raises(ConfigError, match="n_teeth"):
        teeth(2e10, 100.0, 1e-3, 1)


def cohesive_pair(n_teeth, u_c, fn_max=100.0, fs_max=100.0):
    from dem.laws import COHESIVE

    p = Particles(x=[0.0, 2 * R], y=[0.0, 0.0], r=[R, R])
    param = np.zeros((1, 4))
    param[0, 1] = u_c
    c = Contacts([0], [1], COHESIVE, [KN], [KN / K_RATIO], fn_max=[fn_max], fs_max=[fs_max], param=param)
    sla = SequentiallyLinear(p, c, n_teeth=n_teeth)
    sla.add_group("i", [0])
    sla.add_group("j", [1])
    sla.fix("i")
    return sla


@pytest.mark.parametrize("direction", ["tension", "shear"])
def test_two_particle_cohesive_sawtooth_dissipates_u_c(direction):
    from dem.laws.sawtooth import teeth

    u_c = 6e-4  # J: delta_max = 12 um >> delta_e = 5 nm
    for n in (8, 16):
        sla = cohesive_pair(n, u_c, fs_max=60.0)
        if direction == "tension":
            sla.prescribe("j", ux=1e-6, uy=0.0, rotation=0.0)
            k_e, f_max, comp = KN, 100.0, 0
        else:
            sla.prescribe("j", ux=0.0, uy=1e-6, rotation=0.0)
            k_e, f_max, comp = KN / K_RATIO, 60.0, 1
        res = sla.run(lambda sol: -sol.reaction("j")[comp], stop_fraction=1e-9)
        t = teeth(k_e, f_max, u_c, n)
        assert res.n_events == n and res.is_break.tolist() == [False] * (n - 1) + [True]
        # the path's peaks are the teeth's, the energy released over the teeth is U_c
        np.testing.assert_allclose(np.abs(res.force), t.force_peak, rtol=1e-9)
        np.testing.assert_allclose(res.load_factor * 1e-6, t.delta_peak, rtol=1e-9)
        assert res.energy_released.sum() == pytest.approx(u_c, rel=1e-9)
        # the envelope's work (the area under F - delta) is U_c too: nothing is left stored at the end
        d, f = res.envelope()
        work = 1e-6 * float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d)))
        assert work == pytest.approx(u_c, rel=1e-9)


def test_bench_rupture_case_on_a_small_plate(capsys, monkeypatch):
    import json

    from dem import bench, cli

    for k, v in {"width": 0.012, "height": 0.036, "r_mean": 0.0008, "half_crack": 0.002}.items():
        monkeypatch.setitem(bench.RUPTURE_CASE, k, v)  # a small plate instead of the 96 mm x 288 mm one
    # and the reduced config's 60 mm x 66 mm interface WST (about 270 disks) instead of the 200 mm x 220 mm one
    for k, v in {"width": 0.06, "height": 0.066, "crack_length": 0.02, "groove_width": 0.012,
                 "groove_depth": 0.012, "w_i": 0.003}.items():
        monkeypatch.setitem(bench.RUPTURE_WST_CASE, k, v)
    assert cli.main(["bench", "--case", "rupture", "--rupture-velocity", "0.05", "--rupture-wst-v-h", "0.1",
                     "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    q, e = out["quasi_static"], out["explicit"]
    assert out["case"] == "rupture" and q["n_events"] >= 1 and q["n_factorisations"] >= 1
    assert abs(out["sigma_max_difference"]) < 0.1 and e["n_steps"] > 0
    w = out["wst_interface"]
    assert w["n_particles"] < 400 and w["n_interface_contacts"] > 0
    assert w["quasi_static"]["n_events"] >= 1 and w["quasi_static"]["stop_reason"] == "opening"
    assert w["explicit"]["n_steps"] > 0
    assert w["quasi_static"]["f_max"] > 0 and w["explicit"]["f_max"] > 0


def test_small_cracked_plate_matches_the_converged_explicit_engine(small_plate):
    # the 12 mm x 36 mm plate (182 disks, a = 2 mm) pulled by the explicit engine at 5 and 2.5 mm/s: the
    # rate is converged (halving it moves Sigma_max by < 0.5 %) and the sequentially linear solver gives
    # its Sigma_max within 3 % and the same broken bonds (issue 25: Jaccard of the first 80 % >= 0.8);
    # measured: +0.25 %, Jaccard 1, the same breaks in the same order
    from dem.experiments.tension import uniaxial_tension

    pk, qs = small_plate
    ex = {v: uniaxial_tension(pk.particles, pk.width, pk.height, e_cmod=2e10, k_ratio=3.5, fn_max=7.2e3,
                              fs_max=7.2e3, half_crack=0.002, velocity=v, progress=False) for v in (0.005, 0.0025)}
    assert abs(ex[0.0025].sigma_max / ex[0.005].sigma_max - 1) < 0.005
    assert abs(qs.sigma_max / ex[0.0025].sigma_max - 1) < 0.03
    qb = qs.rupture.breaks()
    eb = ex[0.0025].breaks
    n = int(0.8 * min(len(qb["contact_i"]), len(eb["contact_i"])))
    assert n >= 3
    a = set(zip(qb["contact_i"][:n], qb["contact_j"][:n]))
    b = set(zip(eb["contact_i"][:n], eb["contact_j"][:n]))
    assert len(a & b) / len(a | b) >= 0.8


def test_small_brittle_wst_matches_the_explicit_engine():
    # the reduced campaign's brittle WST (60 mm square, R 1.5 mm, 429 disks, a/b = 0.4) opened by the explicit
    # engine at 10 mm/s (measured: F_h,max 6,647 / 6,433 / 6,430 N at 20 / 10 / 5 mm/s: converged to 0.06 %)
    from dem.experiments.wst import run_brittle_wst
    from dem.experiments.wst_quasi_static import brittle_wst_quasi_static
    from dem.packing import generate_packing
    from dem.specimens.wst import WSTGeometry

    pk = generate_packing(0.06, 0.06, 0.0015, seed=1, progress=False)
    g = WSTGeometry(width=0.06, height=0.06, groove_width=0.009, groove_depth=0.012, load_line_depth=0.006,
                    plate_height=0.006)
    c = dict(e_cmod=2e10, k_ratio=3.5, fn_max=6e3, fs_max=6e3)
    qs = brittle_wst_quasi_static(pk.particles, g, 0.4, stop_fraction=0.35, **c)
    ex = run_brittle_wst(pk.particles, g, 0.4, v_h=0.01, stop_fraction=0.35, progress=False, **c)
    assert abs(qs.f_max / ex.f_max - 1) < 0.03            # measured -0.15 %
    qb = qs.rupture.breaks()
    n = int(0.8 * min(len(qb["contact_i"]), len(ex.breaks["contact_i"])))
    a = set(zip(qb["contact_i"][:n], qb["contact_j"][:n]))
    b = set(zip(ex.breaks["contact_i"][:n], ex.breaks["contact_j"][:n]))
    assert len(a & b) / len(a | b) >= 0.7                 # measured 0.78 (16 bonds compared)


def test_cohesive_plate_energy_identities():
    # the small plate with cohesive contacts (sigma = 4 MPa on the 2 t min R section, G_c = 100 N/m on the
    # same section, eq 4.11, 4.13 with the "diameter" reading): every tooth releases its own Y dD and at
    # least that much leaves the structure; the envelope's work = the drops + the energy stored at the end
    from dem.bonding import make_bonds
    from dem.experiments.tension_quasi_static import plate_problem
    from dem.laws import COHESIVE
    from dem.packing import generate_packing

    pk = generate_packing(0.012, 0.036, 0.0008, seed=1, progress=False)
    b = make_bonds(pk.particles, 2e10, 3.5, sigma_n=4e6, sigma_s=4e6)
    r = pk.particles.r
    param = np.zeros((b.m, 4))
    param[:, 1] = 100.0 * 2 * pk.particles.thickness * np.minimum(r[b.i], r[b.j])
    coh = Contacts(b.i, b.j, COHESIVE, b.kn, b.ks, fn_max=b.fn_max, fs_max=b.fs_max, param=param)
    sla, measure, info = plate_problem(pk.particles, pk.width, pk.height, e_cmod=2e10, k_ratio=3.5, fn_max=1.0,
                                       fs_max=1.0, half_crack=0.002, n_teeth=8)
    from dem.specimens import cracks
    coh, _ = cracks.centre_crack(info["particles"], coh, 0.002, pk.width, pk.height)
    sla2 = SequentiallyLinear(info["particles"], coh, n_teeth=8)
    for name in ("bottom", "top"):
        sla2.add_group(name, sla.groups[name])
    sla2.prescribe("bottom", ux=0.0, uy=-0.5 * info["l0"], rotation=0.0)
    sla2.prescribe("top", ux=0.0, uy=0.5 * info["l0"], rotation=0.0)
    res = sla2.run(measure, stop_fraction=0.5)
    assert res.n_events > 8 and np.all(res.event_damage > 0)
    np.testing.assert_allclose(res.energy_unit_before, res.work_unit_before, rtol=1e-8)
    assert np.all(res.energy_released > 0)
    assert np.all(res.energy_drop() >= res.energy_released * (1 - 1e-9))
    d, f = res.envelope()
    work = info["l0"] * float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d)))
    stored_end = res.envelope_factor[-1] ** 2 * res.energy_unit_after[-1]
    assert work == pytest.approx(stored_end + res.energy_drop(envelope=True).sum(), rel=1e-9)


def test_plate_result_converts_to_the_explicit_format(small_plate):
    from dem.experiments.tension import TensionResult

    _, res = small_plate
    t = res.as_tension_result()
    assert isinstance(t, TensionResult) and t.sigma_max == res.sigma_max
    assert t.stress.max() == pytest.approx(res.sigma_max, rel=1e-12) and t.strain.size == t.stress.size
    assert len(t.breaks["x"]) == res.rupture.n_events and set(t.breaks) >= {"contact_i", "contact_j", "mode", "step"}


def test_kernels_match_the_implicit_solver_and_the_cohesive_law(small_plate):
    from dem.laws import cohesive
    from dem.solver.implicit import QuasiStaticSolver
    from dem.solver.sequentially_linear import along_direction, particle_forces, relative_displacements

    pk, _ = small_plate
    c = make_bonds(pk.particles, 2e10, 3.5, fn_max=7.2e3, fs_max=7.2e3)
    qs = QuasiStaticSolver(pk.particles, c)
    qs.add_group("bottom", np.argsort(pk.particles.y)[:8])
    qs.add_group("top", np.argsort(pk.particles.y)[-8:])
    qs.fix("bottom")
    qs.prescribe("top", ux=1e-7, uy=1e-6, rotation=1e-4)
    sol = qs.solve()
    dn_ref, ds_ref = qs.relative_displacements(sol)
    u = sol.u.copy()
    u[:, 2] *= qs.l_ref
    dn = np.empty(c.m)
    ds = np.empty(c.m)
    relative_displacements(qs._dofs, qs.Bn, qs.Bs, u.ravel(), dn, ds)
    np.testing.assert_allclose(dn, dn_ref, rtol=1e-12, atol=1e-12 * np.abs(dn_ref).max())
    np.testing.assert_allclose(ds, ds_ref, rtol=1e-12, atol=1e-12 * np.abs(ds_ref).max())
    f = particle_forces(c.i, c.j, qs.nx, qs.ny, qs.a_i, qs.a_j, sol.fn, sol.fs, pk.particles.n)
    np.testing.assert_allclose(f, sol.force, rtol=1e-12, atol=1e-9 * np.abs(sol.force).max())
    along = along_direction(c.kn, c.ks, dn, ds)
    ref = np.array([cohesive.direction(c.kn[k], c.ks[k], dn[k], ds[k])[1] for k in range(c.m)])
    np.testing.assert_allclose(along, ref, rtol=1e-12, atol=1e-15)


@pytest.fixture(scope="module")
def rotating_wst():
    """A 50 mm square cohesive WST on a triangular lattice of 2 mm disks (162 disks, a = 17.5 mm, groove
    10 x 10 mm, 4 teeth) opened to delta_max = 0.2 mm. In its tail the halves rotate on few plate contacts;
    switching every contact that disagrees with its sign at once cycled there (after 98 events, F_h at
    9.6 % of the peak)."""
    import math

    from dem.experiments.wst_cohesive import CohesiveMaterial
    from dem.experiments.wst_cohesive_quasi_static import run_cohesive_quasi_static
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    r, width = 0.002, 0.05
    xs, ys = [], []
    for row in range(int(width / (math.sqrt(3) * r)) + 1):
        y = r + row * math.sqrt(3) * r
        x = r + (row % 2) * r
        while y <= width - r + 1e-12 and x <= width - r + 1e-12:
            xs.append(x)
            ys.append(y)
            x += 2 * r
    p = Particles(x=xs, y=ys, r=np.full(len(xs), r))
    g = InterfaceGeometry(width=width, height=width, crack_length=0.35 * width, w_i=0.0, groove_width=0.2 * width,
                          groove_depth=0.2 * width)
    spec = build_wst_interface(p, g)
    ac = CohesiveMaterial(1e10, 4.5, 5e4, 5e4, 0.3, 0.5)  # the 4.3.2 contact values
    return spec, run_cohesive_quasi_static(spec, ac, None, n_teeth=4, delta_max=2e-4)


def test_closure_of_rotating_halves_reaches_the_stop(rotating_wst):
    import math

    from dem.experiments.wst_cohesive import WEDGE_HALF_ANGLE

    spec, res = rotating_wst
    ru = res.rupture
    assert spec.particles.n == 162 and res.n_plate_contacts > 0
    # the energy descent finds the consistent contact states at every event, to the end of the window
    assert res.stop_reason == "delta_max" and ru.n_events > 98 and ru.stop_message == ""
    assert res.delta_h[-1] == pytest.approx(2e-4, rel=1e-12) and res.force_h[-1] < 0.05 * res.f_max
    assert ru.closure_iterations > 0
    # the load ratio F_v = F_h tan(phi / 2) holds exactly at every point of the path and the envelope
    t = math.tan(WEDGE_HALF_ANGLE)
    np.testing.assert_allclose(res.path_force_v, t * res.path_force_h, rtol=0, atol=1e-12 * res.f_max)
    np.testing.assert_allclose(res.force_v, t * res.force_h, rtol=0, atol=1e-12 * res.f_max)
    # closed plate contacts push, never pull (beyond the rounding SWITCH_TOL leaves)
    assert np.all(res.plate_fn_max <= 1e-9 * np.abs(res.plate_fn_min).max())


def test_closure_of_rotating_halves_keeps_the_energy_identities(rotating_wst):
    _, res = rotating_wst
    ru = res.rupture
    # Clapeyron at every event: the contacts' energy = the work of the plates and the support
    np.testing.assert_allclose(ru.energy_unit_before, ru.work_unit_before, rtol=1e-8)
    # each tooth releases its Y dD > 0, and the account sums per contact to what the events released
    assert np.all(ru.energy_released > 0) and np.count_nonzero(res.event_damage >= 1.0) > 0
    assert res.fracture_energy == pytest.approx(res.contact_dissipation.sum(), rel=1e-12)


def test_law_factors_kernel_is_its_numpy_reference():
    """The compiled tooth factors of tooth_criterion "law" equal the NumPy form bit for bit, over random
    contacts in every regime: tension, compression, pure shear, no displacement, damaged teeth."""
    from dem.solver.sequentially_linear import law_factors, law_factors_reference

    rng = np.random.default_rng(7)
    m = 4000
    kn = rng.uniform(1e6, 1e9, m)
    ks = kn / rng.uniform(1.0, 5.0, m)
    fn_max = rng.uniform(1.0, 1e3, m)
    fs_max = fn_max * rng.uniform(0.5, 2.0, m)
    dn = rng.normal(0.0, 1e-6, m)
    ds = rng.normal(0.0, 1e-6, m)
    dn[:50], ds[:50] = 0.0, 0.0            # no displacement: never the next event
    dn[50:100] = -np.abs(dn[50:100])       # compression with shear
    ds[100:150] = 0.0                      # pure opening
    dn[150:200], ds[150:200] = -1e-6, 0.0  # pure compression
    param = np.zeros((m, 4))
    param[:, 1] = rng.uniform(1e-6, 1e-3, m)
    stretch = rng.uniform(1.0, 1.5, m)
    tooth = rng.integers(0, 8, m)
    scale = np.sort(rng.uniform(0.0, 1.0, (m, 9)), axis=1)[:, ::-1].copy()
    coh = np.sort(rng.choice(m, 3000, replace=False))
    lam = np.full(m, -1.0)
    law_factors(kn, ks, fn_max, fs_max, dn, ds, param, 1, stretch, scale, tooth, coh, lam)
    ref = law_factors_reference(kn[coh], ks[coh], fn_max[coh], fs_max[coh], dn[coh], ds[coh], param[coh, 1],
                                stretch[coh], scale[coh, tooth[coh]])
    assert np.array_equal(lam[coh].view(np.uint64), ref.view(np.uint64))
    assert np.all(lam[np.setdiff1d(np.arange(m), coh)] == -1.0)  # only the contacts asked for
    assert np.isinf(lam[coh][np.isin(coh, np.arange(50))]).all() and np.isfinite(ref).sum() > 2000


def test_saved_states_only_read_the_path_and_follow_its_events():
    """EventStates: a run saving every event's state gives the same path as one saving none; the state of
    event k holds the breaks before it (the point just before its break) at lambda_k, the end the last
    network at the last envelope factor; the peak flag is on the path's largest force."""
    from dem.experiments.tension_quasi_static import plate_problem
    from dem.packing import generate_packing
    from dem.solver.sequentially_linear import EventStates

    pk = generate_packing(0.012, 0.036, 0.0008, seed=1, progress=False)

    def run(states):
        sla, measure, _ = plate_problem(pk.particles, pk.width, pk.height, e_cmod=E_CMOD, k_ratio=K_RATIO,
                                        fn_max=7.2e3, fs_max=7.2e3, half_crack=0.002)
        return sla.run(measure, stop_fraction=0.3, states=states)

    plain, saved = run(None), run(EventStates(every=1))
    assert plain.states is None and plain.n_events >= 4
    for name in ("load_factor", "force", "break_contact", "energy_released", "envelope_factor"):
        np.testing.assert_array_equal(getattr(plain, name), getattr(saved, name))
    st = saved.states
    k_end = saved.n_events
    assert [s.step for s in st.states] == list(range(k_end + 1))
    assert st.end.tolist() == [False] * k_end + [True]
    assert np.nonzero(st.peak)[0].tolist() == [saved.peak_index]
    broken_before = [int(np.count_nonzero(saved.is_break[:k])) for k in range(k_end + 1)]
    assert [int(s.contacts["broken"].sum()) for s in st.states] == broken_before
    assert all(math.isnan(s.time) for s in st.states) and [s.record for s in st.states][-1] == 2 * k_end
    # event k's state is where its bond reaches its strength: that bond carries the break's forces there
    for k, s in enumerate(st.states[:-1]):
        i, j = saved.break_i[k], saved.break_j[k]
        at = np.nonzero((s.contacts["i"] == min(i, j)) & (s.contacts["j"] == max(i, j)))[0]
        assert at.size == 1 and s.contacts["broken"][at[0]] == 0
        assert s.contacts["fn"][at[0]] == pytest.approx(saved.break_fn[k], rel=1e-12)
        assert s.contacts["fs"][at[0]] == pytest.approx(saved.break_fs[k], rel=1e-12, abs=1e-12 * 7.2e3)
    with pytest.raises(ConfigError, match="save_states_every"):
        EventStates(every=0)


def test_an_event_the_path_ends_before_is_not_the_saved_peak():
    """When the closure finds no state after an event, run() ends the path before it (EventStates.drop): a
    peak it had set goes back to the largest of the events before."""
    from dem.solver.sequentially_linear import EventStates

    sla, _ = chain([7.0e3, 6.0e3])
    res = sla.run(lambda sol: -sol.reaction("right")[0])
    n = sla.p.n
    rec = EventStates()
    rec.start(sla)
    u = np.zeros(3 * n)
    f = np.zeros(sla.m)
    rec.solved(u, f, f)
    rec.event(0, 1.0, 5.0)
    rec.event(1, 2.0, 7.0)
    rec.drop(1)
    st = rec.finish(1, 1.0)
    assert [s.step for s in st.states] == [0, 1] and st.peak.tolist() == [True, False]
    assert res.n_events == 1
