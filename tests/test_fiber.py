"""Fiber glass grids in 4PB (thesis Section 5.8): bars (eq 5.17), interface layers, shear test (eq 5.21),
composite beam theory (eq 5.18-5.20). Small beams of the thesis's proportions (0.4 scale)."""
import json
import math

import numpy as np
import pytest

from dem.analysis.composite import composite_ei, eq520_ei, eq520_force, fiber_inertia
from dem.cli import main as cli_main
from dem.errors import ConfigError
from dem.experiments.fatigue4pb import prune_loose
from dem.experiments.fiber import (SWEEP_BARS, bar_kt_bound, check_case, fit_kt_curve, fv0_kn_sweep,
                                   interface_kt, kn_for_kt, monotonic_forces, reach_fraction, setup_fiber_4pb,
                                   shear_test)
from dem.solver.fatigue_cycles import FatigueParams, run_fatigue
from dem.packing import generate_packing, save_packing
from dem.solver.implicit import QuasiStaticSolver
from dem.specimens.beam import beam_theory_force, delta_v_from_strain
from dem.specimens.fiber import bar_contacts, crossing_mask, grid_lines, line_particles, with_interface
from dem.state import Particles

from small_beam import A, H, L, LAYOUT, MAT, OV, small_beam_particles  # noqa: E402


@pytest.fixture(scope="module")
def beam():
    return small_beam_particles()


def test_bar_stiffness_eq517_two_particles():
    """Two disks 7 mm apart (gap 2.8 mm): k_f = E_f A_f t / l; the bar works in tension and compression
    along the line of centres and carries nothing across it."""
    p = Particles(np.array([0.0, 0.006]), np.array([0.0, 0.0036]), np.array([2e-3, 2.2e-3]), 0.5)
    c = bar_contacts(p, [0.0018], 73e9, 1.2e-4)      # the line y = 1.8 mm crosses both disks
    l0 = math.hypot(0.006, 0.0036)
    assert c.m == 1 and c.ks[0] == 0.0 and c.param[0, 0] == pytest.approx(l0)
    assert c.kn[0] == pytest.approx(73e9 * 1.2e-4 * 0.5 / l0, rel=1e-14)
    n = np.array([0.006, 0.0036]) / l0
    for u in (1e-6, -2e-6):                       # along the bar: force kn u, sign = tension / compression
        s = QuasiStaticSolver(p, c)
        s.add_group("a", [0])
        s.add_group("b", [1])
        s.fix("a")
        s.prescribe("b", ux=u * n[0], uy=u * n[1], rotation=0.0)
        sol = s.solve()
        assert sol.fn[0] == pytest.approx(c.kn[0] * u, rel=1e-10)
        fx, fy, _ = sol.reaction("b")
        assert np.hypot(fx, fy) == pytest.approx(abs(c.kn[0] * u), rel=1e-10)
    s = QuasiStaticSolver(p, c)                    # across the bar: nothing
    s.add_group("a", [0])
    s.add_group("b", [1])
    s.fix("a")
    s.prescribe("b", ux=-1e-6 * n[1], uy=1e-6 * n[0], rotation=0.0)
    assert abs(s.solve().fn[0]) < 1e-12 * c.kn[0] * 1e-6 + 1e-18


def test_bars_link_consecutive_particles_on_each_grid_line(beam):
    lines = grid_lines(H)
    c = bar_contacts(beam, lines, 73e9, 1.2e-4)
    on = [line_particles(beam, y) for y in lines]
    assert c.m == sum(k.size - 1 for k in on)
    pairs = {(int(i), int(j)) for i, j in zip(c.i, c.j)}
    for y, idx in zip(lines, on):
        crossed = np.nonzero(np.abs(beam.y - y) <= beam.r)[0]
        assert set(idx.tolist()) == set(crossed.tolist())       # exactly the disks the line crosses
        assert np.all(np.diff(beam.x[idx]) >= 0)                  # sorted along the beam
        for a, b in zip(idx[:-1], idx[1:]):                       # each linked to the next one
            assert (int(min(a, b)), int(max(a, b))) in pairs
        assert beam.x[idx[0]] < 4e-3 and beam.x[idx[-1]] > L - 4e-3   # the chain spans the beam
    d = np.hypot(beam.x[c.j] - beam.x[c.i], beam.y[c.j] - beam.y[c.i])
    assert np.allclose(c.kn * d, 73e9 * 1.2e-4 * beam.thickness, rtol=1e-14)


def test_eq520_consistent_reading_is_the_beam_formula():
    """Eq 5.20 with L = 3A and the total force is Euler-Bernoulli's F = 2 E I eps / (A h) per load point."""
    e, t, h, a, eps = 11e9, 1.0, 0.1, 0.2, 150e-6
    ei = e * t * h**3 / 12
    dv = delta_v_from_strain(eps, a, h)
    assert eq520_force(ei, dv, span=a) == pytest.approx(beam_theory_force(e, t, h, a, eps), rel=2e-3)
    assert eq520_ei(eq520_force(ei, dv, span=a), dv, span=a) == pytest.approx(ei, rel=1e-14)
    # the literal reading (L = 0.63 m, force per load point) identifies a 1.73 times smaller EI
    f = eq520_force(ei, dv, span=a)
    assert eq520_ei(f, dv, span=a) / eq520_ei(f, dv, span=a, reading="literal") == pytest.approx(
        2 * (0.6 / 0.63) ** 3, rel=1e-12)
    assert fiber_inertia(1.2e-4, 0.05) == pytest.approx(2 * 1.2e-4 * 0.025**2)
    with pytest.raises(ConfigError, match="eq520_reading"):
        eq520_force(ei, dv, reading="thesis")


def test_composite_beam_theory_small_beam(beam):
    """Bars at h/4, 3h/4 (E-glass, and twice as stiff; E_f I_f / EI = 3 % here): F_v stays linear in
    delta_v; the measured EI gain is a fraction of E_f I_f (beam theory ignores the beam's shear compliance
    and the zigzag of the bar chain) and scales with E_f; EI_R is within 2 % of EI + E_f I_f."""
    dv = np.array([0.4 * 76.7e-6, 0.4 * 100e-6])
    kw = dict(layout=LAYOUT, **MAT)
    f_nr, _ = monotonic_forces(beam, dv, **kw)
    gains = []
    for e_f in (73e9, 2 * 73e9):
        f_r, info = monotonic_forces(beam, dv, bars=grid_lines(H), e_f=e_f, a_f=1.2e-4, **kw)
        assert f_r[1] / f_r[0] == pytest.approx(dv[1] / dv[0], rel=1e-9)
        ei_nr = eq520_ei(f_nr[0], dv[0], span=A)
        ei_r = eq520_ei(f_r[0], dv[0], span=A)
        ei_th = composite_ei(ei_nr, e_f, 1.2e-4 * beam.thickness, H / 2)
        gains.append((ei_r - ei_nr) / (ei_th - ei_nr))
        assert 0.5 < gains[-1] < 1.0
        assert abs(ei_r - ei_th) / ei_th < 0.02
    assert gains[1] == pytest.approx(gains[0], rel=0.1)


def test_interface_contacts_get_kn_int_and_shear_force_is_exact(beam):
    """Rigid layers with rotations held: F_s = delta_s * sum over interface contacts (kn nx^2 + ks ny^2)."""
    p, c0, _ = prune_loose(beam, **MAT)
    lines = grid_lines(H)
    mask = crossing_mask(p, c0, lines)
    yi, yj = p.y[c0.i], p.y[c0.j]
    assert np.array_equal(mask, ((yi - lines[0]) * (yj - lines[0]) < 0) | ((yi - lines[1]) * (yj - lines[1]) < 0))
    c = with_interface(c0, mask, 2e7, 4.5)
    assert np.all(c.kn[mask] == 2e7) and np.allclose(c.ks[mask], 2e7 / 4.5)
    assert np.array_equal(c.kn[~mask], c0.kn[~mask])
    middle = (p.y > lines[0]) & (p.y < lines[1])
    s = QuasiStaticSolver(p, c)
    s.add_group("m", np.nonzero(middle)[0])
    s.add_group("o", np.nonzero(~middle)[0])
    d = 1e-5
    s.prescribe("m", ux=d, uy=0.0, rotation=0.0)
    s.prescribe("o", ux=0.0, uy=0.0, rotation=0.0)
    fx = -s.solve().reaction("m")[0]
    dx, dy = p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i]
    dd = np.hypot(dx, dy)
    nx, ny = dx / dd, dy / dd
    expect = d * np.sum((c.kn * nx**2 + c.ks * ny**2)[mask])
    assert fx == pytest.approx(expect, rel=1e-9)


def test_kt_monotone_in_kn_int(beam):
    kns = [2e6, 2e7, 2e8, 2e9]
    for setup in ("rigid_layers", "double_lap", "layer_ends"):
        kt, info = shear_test(beam, kns, length=L, height=H, setup=setup, **MAT)
        assert np.all(np.diff(kt) > 0), setup
        assert info["n_interface"] > 0
    # rigid layers: only the interface deforms, so K_t is nearly proportional to kn_int (rotations free)
    kt, _ = shear_test(beam, [2e6, 2e7], length=L, height=H, setup="rigid_layers", **MAT)
    assert kt[1] / kt[0] == pytest.approx(10.0, rel=0.02)
    # a double lap saturates: the layers' own compliance is in series with the interfaces
    kt, _ = shear_test(beam, [2e9, 2e10, 2e11], length=L, height=H, setup="double_lap", **MAT)
    assert kt[2] / kt[1] < 1.3


def test_shear_test_kt_against_hand_values(beam):
    """Eq 5.21 on the small beam. Rigid layers (soft interface, every particle moved with its layer): K_t is
    the interface contacts' own stiffness per length, sum (k_n n_x^2 + k_s n_y^2) / (2 L t), by hand. The
    double lap (the default set-up) stays below it and below the intact bar pushed on its whole end faces,
    K_bar = E h / (2 L^2) with E of the packing (thesis 11 GPa; this coarse packing is softer), to which it
    saturates for interfaces as stiff as the bonds (their k_n >= 2e10 x 2 / 2.6 = 1.54e10 N/m)."""
    p, c0, _ = prune_loose(beam, **MAT)
    mask = crossing_mask(p, c0, grid_lines(H))
    dx, dy = p.x[c0.j] - p.x[c0.i], p.y[c0.j] - p.y[c0.i]
    n_x2 = (dx**2 / (dx**2 + dy**2))[mask]
    kns = np.array([2e4, 2e7, 2e9, 1.5e10])
    hand = np.array([np.sum(kn * n_x2 + kn / 4.5 * (1 - n_x2)) / (2 * L * p.thickness) for kn in kns])
    kt_rigid, info = shear_test(beam, kns[:2], length=L, height=H, setup="rigid_layers", **MAT)
    assert kt_rigid[0] == pytest.approx(hand[0], rel=1e-6)        # rotations free: they barely move,
    assert kt_rigid[1] == pytest.approx(hand[1], rel=1e-3)        # a little more for a stiffer interface
    assert info["kt_interface"] == pytest.approx(hand[:2], rel=1e-12)
    assert interface_kt(p, with_interface(c0, mask, 2e7, 4.5), mask, L) == pytest.approx(hand[1], rel=1e-12)
    kt, info = shear_test(beam, kns, length=L, height=H, **MAT)    # the function's default: double_lap
    k_bar = bar_kt_bound(beam, length=L, **MAT)
    assert 0.8 * 11e9 < k_bar * 2 * L**2 / H < 1.0 * 11e9          # E = 9.4 GPa for R_mean = 2 mm
    assert np.all(kt < hand) and np.all(kt <= k_bar)
    assert np.all(np.diff(kt) > 0) and kt[-1] > 0.8 * k_bar        # saturates at the bar's stiffness
    assert kt[-1] / kt[-2] < 1.5 and hand[-1] / hand[-2] == pytest.approx(7.5)
    assert info["f_s"] == pytest.approx(kt * 2 * L * p.thickness * 0.4e-3, rel=1e-12)


def test_fv0_kn_sweep(beam):
    """F_v0(k_n,int) of the interface and coupled beams rises with k_n,int towards the bonded beam's; the
    bars add stiffness at every k_n,int; a bonded beam with bars is stiffer than without."""
    kns = [2e6, 2e8, 2e10]
    out = fv0_kn_sweep(beam, kns, eps_max=150e-6, layout=LAYOUT, coupled_bar_offset=0.004, **MAT)
    none, coupled = SWEEP_BARS.index("none"), SWEEP_BARS.index("coupled")
    ratio = out["interface"] / out["bonded"][none]
    assert out["bonded"][coupled] > out["bonded"][none]
    assert np.all(np.diff(ratio, axis=1) > 0) and np.all(ratio[:, 0] < 0.5)
    assert np.all(out["interface"][coupled] > out["interface"][none])
    assert ratio[none, -1] == pytest.approx(1.0, abs=0.1)
    prob, _ = setup_fiber_4pb(beam, layout=LAYOUT, interface=2e8, eps_max=150e-6, **MAT)
    assert out["interface"][none, 1] == pytest.approx(prob.solve(np.ones(prob.m))[2], rel=1e-9)


def test_interface_lowers_fv0(beam):
    """F_v0 falls monotonically with kn_int; an interface as stiff as the bonds changes it by < 10 %. (The
    thesis's I_min/I_max = 5/32 is not a lower bound of this model: the supports hold the middle layer only
    and the interface's normal stiffness falls with its shear stiffness, so very soft interfaces go below
    it; docs/fiber.md.)"""
    fs = []
    for kn in (None, 2e10, 2e9, 2e7, 2e5):
        prob, _ = setup_fiber_4pb(beam, layout=LAYOUT, interface=kn, **MAT)
        fs.append(prob.solve(np.ones(prob.m))[2])
    assert fs[1] == pytest.approx(fs[0], rel=0.1)
    assert fs[1] > fs[2] > fs[3] > fs[4] > 0


def test_interface_and_bars_never_damaged(beam):
    prob, info = setup_fiber_4pb(beam, layout=LAYOUT, interface=2e7, bars=grid_lines(H, 0.003), **MAT)
    iface, bar = info["interface"], info["bar"]
    assert iface.sum() > 0 and bar.sum() == info["n_bars"] > 0
    assert not prob.active[iface].any() and not prob.active[bar].any()
    res = run_fatigue(prob, FatigueParams(c=8.7e8, tol=0.2, stop_ratio=0.6))
    assert res.stopped_by == "stop_ratio"
    assert np.all(res.damage[iface] == 0) and np.all(res.damage[bar] == 0)
    assert res.damage[prob.active].max() > 0.5


def test_kt_fit_inverts_and_reports_reach():
    kn = np.array([1e6, 1e7, 1e8, 1e9])
    kt = 3e8 * (kn / 1e6) ** 0.3
    fit = fit_kt_curve(kn, kt)
    assert fit["max_rel_residual"] < 1e-10 and fit["monotone"]
    assert kn_for_kt(fit, 3e8 * 10**0.3) == pytest.approx(1e7, rel=1e-9)
    assert kn_for_kt(fit, 1e8) is None and kn_for_kt(fit, 1e10) is None
    assert reach_fraction(0.3e9, 1.0e9, 0.47e9, 1.63e9) == pytest.approx(0.53 / 1.16)
    assert reach_fraction(0.1e9, 5e9, 0.47e9, 1.63e9) == 1.0


def test_bad_input_names_the_key(beam):
    with pytest.raises(ConfigError, match="bars"):
        check_case("x", {"bars": "steel", "kt": None, "eps_max": 1.5e-4})
    with pytest.raises(ConfigError, match="eps_max"):
        check_case("x", {"bars": "grid", "kt": None, "eps_max": -1})
    with pytest.raises(ConfigError, match="offset"):
        grid_lines(0.1, 0.03)
    with pytest.raises(ConfigError, match="e_f"):
        bar_contacts(beam, [0.01], -1.0, 1e-4)
    with pytest.raises(ConfigError, match="setup"):
        shear_test(beam, [1e7], setup="torsion", **MAT)


def test_cli_fatigue_is_deterministic_and_bad_input_exits_2(tmp_path, capsys):
    pk = generate_packing(L, H, 0.002, 1, progress=False)
    save_packing(pk, tmp_path / "p.h5")
    cases = json.dumps({"g": {"bars": "grid", "kt": None, "eps_max": 1.5e-4}})
    base = ["fiber-fatigue", "--packing", str(tmp_path / "p.h5"), "--e-cmod", "2e10",
            "--k-ratio", "4.5", "--layout", json.dumps(LAYOUT), "--cases", cases, "--case", "g", "--tol", "0.3",
            "--quiet"]
    outs = []
    out = tmp_path / "r.nc"          # the same path: the output path is part of the recorded config
    for _ in range(2):
        assert cli_main(base + ["--out", str(out)]) == 0
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    assert cli_main(base + ["--case", "nope", "--out", str(tmp_path / "x.nc")]) == 2
    assert "nope" in capsys.readouterr().err
