"""Fatigue cycle integration (thesis 5.3.2, 5.5, 5.6.1) on small 4PB beams: convergence of the thesis's
forward step to the exact adaptive step, the C collapse, +/- delta_v symmetry, explicit vs implicit,
singular stiffness at D = 1, and F_v0 against beam theory."""
import numpy as np
import pytest

from dem.errors import ConfigError
from dem.experiments.fatigue4pb import bonded_contacts, prune_loose, setup_4pb
from dem.solver.fatigue_cycles import FatigueParams, ImplicitProblem, run_fatigue
from dem.packing import generate_packing
from dem.solver.implicit import QuasiStaticSolver, SingularSystemError
from dem.specimens.beam import (beam_theory_force, delta_v_from_strain, fibre_strain,
                                tension_compression_layout, timoshenko_force)
from dem.state import Contacts, Particles

from small_beam import A, H, L, LAYOUT, MAT, OV, small_beam_particles  # noqa: E402


@pytest.fixture(scope="module")
def beam():
    return small_beam_particles()


def _run(p, backend="implicit", direction=1.0, **kw):
    prob, info = setup_4pb(p, layout=LAYOUT, backend=backend, direction=direction, **MAT)
    return run_fatigue(prob, FatigueParams(**kw)), info


def test_eq515_and_beam_formula_hand_values():
    assert delta_v_from_strain(150e-6, 0.2, 0.1) == pytest.approx(100e-6)
    assert delta_v_from_strain(115e-6, 0.2, 0.1) == pytest.approx(76.667e-6, rel=1e-4)
    assert beam_theory_force(11e9, 1.0, 0.1, 0.2, 150e-6) == pytest.approx(13750.0)


def test_symmetry_plus_minus_delta_v(beam):
    """Section 5.5.2: +delta_v and -delta_v give the same F_v/F_v0 curve (eq 5.14 and eq 5.12's symmetry)."""
    plus, _ = _run(beam, c=1e10, tol=0.1, stop_ratio=0.5)
    minus, _ = _run(beam, direction=-1.0, c=1e10, tol=0.1, stop_ratio=0.5)
    assert plus.force[0] > 0 > minus.force[0]
    assert plus.ratio.size == minus.ratio.size
    assert np.max(np.abs(plus.ratio - minus.ratio)) < 1e-9
    assert np.allclose(plus.n_cycles, minus.n_cycles, rtol=1e-9)


def test_forward_converges_to_adaptive(beam):
    """(a) fixed dN_C (eq 5.11) and (b) the adaptive exact step converge to the same life as the step falls."""
    common = dict(c=1e10, stop_ratio=0.7)
    ref, _ = _run(beam, tol=0.004, **common)
    n_ref = ref.cycles_to_stop
    err_f = [abs(_run(beam, integrator="forward", forward_start="jump", dn_cycles=dn, **common)[0].cycles_to_stop
                 / n_ref - 1) for dn in (2000.0, 250.0)]
    err_a = [abs(_run(beam, tol=tol, **common)[0].cycles_to_stop / n_ref - 1) for tol in (0.04, 0.01)]
    assert err_f[1] < err_f[0] and err_a[1] < err_a[0]
    assert err_f[1] < 0.015 and err_a[1] < 0.025
    # the thesis's literal start (eq 5.9 at N = 1, then jumps of dN_C): its first jump is worth
    # (1 + dN_C/3)^3 ~ 42,900 cycles at dN_C = 100 (dem.solver.fatigue_cycles), more than this beam's life at C = 1e10
    lit, _ = _run(beam, integrator="forward", forward_start="cycle1", dn_cycles=100.0, **common)
    assert lit.cycles_to_stop < 0.8 * n_ref


def test_adaptive_collapses_in_c_and_forward_drifts(beam):
    """Figure 5.14: F_v/F_v0 against N_C C. The exact adaptive step makes the same D sequence for every C
    (dN scales as 1/C), so the collapse is exact; the fixed-dN_C forward step drifts with C dN_C."""
    r1, _ = _run(beam, c=1e10, tol=0.1, stop_ratio=0.5)
    r4, _ = _run(beam, c=4e10, tol=0.1, stop_ratio=0.5)
    assert np.allclose(r1.ratio, r4.ratio, rtol=0, atol=1e-9)
    assert np.allclose(r1.n_cycles * 1e10, r4.n_cycles * 4e10, rtol=1e-9)
    f1, _ = _run(beam, integrator="forward", forward_start="jump", c=1e10, dn_cycles=2000.0, stop_ratio=0.5)
    f4, _ = _run(beam, integrator="forward", forward_start="jump", c=4e10, dn_cycles=2000.0, stop_ratio=0.5)
    drift = abs(f1.cycles_to_stop * 1e10 / (f4.cycles_to_stop * 4e10) - 1)
    assert drift > 0.01


def test_explicit_engine_agrees_with_implicit(beam):
    """The same damage steps on the explicit engine (bonds of stiffness (1-D) k, run to equilibrium)."""
    kw = dict(c=1e10, integrator="forward", forward_start="jump", dn_cycles=10000.0, stop_ratio=0.7)
    imp, _ = _run(beam, **kw)
    exp_, _ = _run(beam, backend="explicit", **kw)
    assert imp.ratio.size == exp_.ratio.size >= 4
    assert exp_.force[0] == pytest.approx(imp.force[0], rel=1e-3)
    assert np.max(np.abs(imp.ratio - exp_.ratio)) < 0.01


def _chain():
    """Three disks in a row: 0 fixed, 2 pulled in x, 1 free, held by two equally strained bonds."""
    p = Particles([0.0, 2e-3, 4e-3], [0.0, 0.0, 0.0], [1e-3, 1e-3, 1e-3])
    c = Contacts([0, 1], [1, 2], 1, [2e10, 2e10], [2e10 / 4.5, 2e10 / 4.5])
    s = QuasiStaticSolver(p, c)
    s.add_group("left", [0])
    s.add_group("right", [2])
    s.fix("left")
    s.prescribe("right", ux=6e-7, uy=0.0, rotation=0.0)
    return ImplicitProblem(s, lambda sol: -sol.reaction("right")[0])


def test_total_damage_singular_stiffness_is_refused_or_regularised():
    """Both bonds reach D = 1 in the same step and the middle disk floats: with no residual stiffness the
    solve is refused (never a wrong force); with the documented residual it goes on and the force is r F0."""
    with pytest.raises(SingularSystemError):
        run_fatigue(_chain(), FatigueParams(c=1e10, tol=0.2, stop_ratio=0.01, residual_stiffness=0.0))
    res = run_fatigue(_chain(), FatigueParams(c=1e10, tol=0.2, stop_ratio=0.01, residual_stiffness=1e-6))
    assert res.stopped_by == "stop_ratio" and res.n_broken[-1] == 2
    assert res.ratio[-1] == pytest.approx(1e-6, rel=1e-6)
    # the life of the chain is the single-contact life at its strain (eq 5.7 with D = 1)
    eps = 6e-7 / 2 / 2e-3
    assert res.n_cycles[-1] == pytest.approx(4.0 / (3.0 * 1e10 * eps**4), rel=1e-9)


def test_residual_stiffness_does_not_change_the_curve(beam):
    r6, _ = _run(beam, c=1e10, tol=0.05, stop_ratio=0.3, residual_stiffness=1e-6)
    r8, _ = _run(beam, c=1e10, tol=0.05, stop_ratio=0.3, residual_stiffness=1e-8)
    assert r6.n_broken[-1] > 0
    assert r6.broken_force_fraction.max() < 1e-5
    k = min(r6.ratio.size, r8.ratio.size)
    assert np.max(np.abs(r6.ratio[:k] - r8.ratio[:k])) < 1e-3
    assert abs(r6.cycles_to_stop / r8.cycles_to_stop - 1) < 1e-3


def test_fv0_against_beam_theory():
    """F_v0 of a small beam (20 disks across the height) against Timoshenko beam theory with the E and the
    thickness of the same packing (E from a tension test of the beam itself), and against Euler-Bernoulli."""
    p = generate_packing(L, H, 0.001, 3, progress=False).particles
    q, c, _ = prune_loose(p, **MAT)
    lay = tension_compression_layout(q, c)
    s = QuasiStaticSolver(q, c)
    s.add_group("l", lay["left"])
    s.add_group("r", lay["right"])
    s.add_group("pin", [lay["pin"]])
    s.prescribe("l", ux=0.0)
    s.prescribe("r", ux=1e-6 * lay["length"])
    s.prescribe("pin", uy=0.0)
    e_young = -s.solve().reaction("r")[0] / (lay["width"] * q.thickness) / 1e-6
    assert 8e9 < e_young < 12e9
    layout = dict(LAYOUT, support_length=0.004, support_band=0.0022)
    prob, info = setup_4pb(p, layout=layout, **MAT)
    f0 = prob.solve(np.ones(prob.m))[2]
    assert min(info["support_counts"]) >= 1
    assert f0 / timoshenko_force(e_young, 0.34, q.thickness, H, A, 150e-6) == pytest.approx(1.0, abs=0.08)
    assert 0.8 < f0 / beam_theory_force(e_young, q.thickness, H, A, 150e-6) < 1.0


def test_fibre_strain_exact_on_a_bending_field():
    """fibre_strain recovers the extreme-fibre strains of an exact bilinear field u_x = e0 x - k (y - y0) x."""
    rng = np.random.default_rng(0)
    x = rng.uniform(0.0, 0.63, 500)
    y = rng.uniform(0.0, 0.1, 500)
    ux = 1e-6 + 2e-6 * y + 1e-5 * x - 3e-3 * (y - 0.05) * x
    bottom, top = fibre_strain(x, y, ux, x_centre=0.315, half_width=0.05, height=0.1)
    assert bottom == pytest.approx(1e-5 + 1.5e-4, rel=1e-9)
    assert top == pytest.approx(1e-5 - 1.5e-4, rel=1e-9)
    with pytest.raises(ConfigError, match="half_width"):
        fibre_strain(x, y, ux, x_centre=0.315, half_width=1e-6, height=0.1)


def test_bad_input_names_the_key(beam):
    with pytest.raises(ConfigError, match="integrator"):
        FatigueParams(integrator="rk4").validate()
    with pytest.raises(ConfigError, match="support_band"):
        setup_4pb(beam, layout=dict(LAYOUT, support_band=1e-5, support_length=1e-5), **MAT)
    with pytest.raises(ConfigError, match="eps_max"):
        setup_4pb(beam, layout=LAYOUT, eps_max=-1.0, **MAT)


def test_warm_start_and_determinism(beam):
    """Warm-started CG gives the same solution as a cold one; the same run twice is bit-identical."""
    prob, _ = setup_4pb(beam, layout=LAYOUT, **MAT)
    s = prob.solver
    s.solve(np.ones(prob.m))
    scale = np.linspace(0.7, 1.0, prob.m)
    cold = s.solve(scale, warm_start=False)
    warm = s.solve(scale * (1 + 1e-12), warm_start=True)
    assert np.max(np.abs(warm.fn - cold.fn)) <= 1e-8 * np.max(np.abs(cold.fn))
    a, _ = _run(beam, c=1e10, tol=0.1, stop_ratio=0.6)
    b, _ = _run(beam, c=1e10, tol=0.1, stop_ratio=0.6)
    assert np.array_equal(a.ratio, b.ratio) and np.array_equal(a.damage, b.damage)


def test_curvature_phases_counts_like_the_thesis():
    from dem.experiments.tension_compression import curvature_phases
    from dem.laws import l2r

    n = np.linspace(0.0, 4.0 / (3.0 * 1e9 * 1.5e-4**4), 300)
    single = [1.0 - l2r.damage_constant_strain(v, 1.5e-4, 1e9, -2.0, 3.0) for v in n]
    assert curvature_phases(n, single) == (2, [])          # L2R alone: phases I and II
    x = np.linspace(0.0, 1.0, 300)
    three = 1.0 - 0.4 * x ** (1 / 3) - 0.5 * x**4          # fast, stable, then accelerating decrease
    ph, where = curvature_phases(x, three)
    assert ph == 3 and 0.2 < where[0] < 0.9


def test_terminal_bar_follows_the_run_and_changes_nothing(capsys):
    """A fatigue run shows its bar only on a terminal: under a redirected stderr (the workflow's logs,
    pytest) the default writes nothing; a bar asked for follows F/F0 from 1 to stop_ratio and the run's
    results are those of a run without it."""
    from dem.progress import FatigueBar

    params = FatigueParams(c=1e10, tol=0.05, stop_ratio=0.5, residual_stiffness=1e-6)
    quiet = run_fatigue(_chain(), params)
    assert capsys.readouterr().err == ""
    bar = FatigueBar(params.stop_ratio, enabled=True)
    seen = []
    shown = run_fatigue(_chain(), params, progress=lambda s, n, r: (seen.append((bar.bar.n, r)), bar(s, n, r)))
    bar(len(seen), shown.n_cycles[-1], shown.ratio[-1])
    assert bar.bar.n == 100
    bar.close()
    assert "fatigue" in capsys.readouterr().err
    # the bar's share is the way F/F0 has gone from 1 to stop_ratio, never back
    assert [n for n, _ in seen] == sorted(n for n, _ in seen) and seen[0] == (0, 1.0)
    np.testing.assert_array_equal(quiet.n_cycles, shown.n_cycles)
    np.testing.assert_array_equal(quiet.force, shown.force)


def _lattice_with_thread(n_thread):
    """A triangular lattice of touching disks (5 rows of 12) and, above its top row, an arch of
    ``n_thread`` 2-bond disks from top-row disk 4 to top-row disk 4 + n_thread over the gap left by removing
    the top-row disks between them. Returns (particles, indices of the arch's disks, the first two disks of
    the lattice's top row)."""
    r = 0.001
    h = np.sqrt(3.0) * r
    x, y, top = [], [], []
    for row in range(5):
        for k in range(12):
            if row == 4 and 5 <= k < 4 + n_thread:
                continue
            if row == 4 and k < 2:
                top.append(len(x))
            x.append(2 * r * k + (row % 2) * r)
            y.append(row * h)
    thread = np.arange(len(x), len(x) + n_thread)
    for m in range(n_thread):
        x.append(9 * r + 2 * r * m)
        y.append(5 * h)
    n = len(x)
    return Particles(np.array(x), np.array(y), np.full(n, r)), thread, np.array(top)


def _solve_lattice(p, c, top):
    """The lattice's bottom row held, the two ``top`` disks pulled up by 1 um."""
    s = QuasiStaticSolver(p, c)
    s.add_group("base", np.nonzero(p.y < 1e-9)[0])
    s.prescribe("base", ux=0.0, uy=0.0, rotation=0.0)
    s.add_group("top", top)
    s.prescribe("top", uy=1e-6)
    return s.solve()


@pytest.mark.parametrize("n_thread", [1, 2, 3, 4])
def test_prune_loose_removes_threads_that_are_mechanisms(n_thread):
    """A bond holds the relative displacement of its contact point (a pin joint), so an arch of k 2-bond
    disks between two anchors has 3k degrees of freedom against 2(k + 1) constraints: k = 1, 2 (a triangle
    with the ground) are rigid and kept, k >= 3 (a four-bar linkage and longer) is a mechanism, K singular,
    and ``prune_loose`` removes it, after which the specimen solves."""
    p, thread, top = _lattice_with_thread(n_thread)
    c = bonded_contacts(p, **MAT)
    deg = np.bincount(c.i, minlength=p.n) + np.bincount(c.j, minlength=p.n)
    assert np.all(deg[thread] == 2)
    q, cq, n_removed = prune_loose(p, **MAT)
    if n_thread < 3:
        assert n_removed == 0
        assert np.all(np.isfinite(_solve_lattice(p, c, top).u))
        return
    with pytest.raises(SingularSystemError):
        _solve_lattice(p, c, top)
    assert n_removed == n_thread
    kept = np.ones(p.n, bool)
    kept[thread] = False
    assert np.array_equal(q.x, p.x[kept]) and np.array_equal(q.y, p.y[kept])
    top_q = np.cumsum(kept)[top] - 1  # the top disks' indices among the kept ones (none is removed)
    assert np.all(np.isfinite(_solve_lattice(q, cq, top_q).u))
