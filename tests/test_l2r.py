"""L2R contact damage law (thesis Section 5.3, eq 5.6-5.14): hand values and the closed form eq 5.7."""
import math

import numpy as np
import pytest

from dem.errors import ConfigError
from dem.laws import l2r

C, ALPHA, BETA = 1e9, -2.0, 3.0
EPS = 150e-6


def test_first_cycle_hand_value():
    # eq 5.9: D(1) = (C (1 - alpha) eps^(1+beta) / (1 + beta))^(1/(1-alpha)) = (1e9 * 3 / 4 * 1.5e-4^4)^(1/3)
    k = 1e9 * 3.0 / 4.0 * 1.5e-4**4  # 3.796875e-7
    assert l2r.first_cycle_damage(EPS, C, ALPHA, BETA) == pytest.approx(k ** (1 / 3), rel=1e-12)
    assert l2r.first_cycle_damage(EPS, C, ALPHA, BETA) == pytest.approx(0.0072410, rel=1e-4)


def test_exact_step_reproduces_closed_form_eq57():
    # from D = 0, exact steps of any sizes at constant strain land on eq 5.7
    d = 0.0
    n = 0.0
    for dn in (1.0, 10.0, 300.0, 5000.0, 2.5e4, 1e5):
        d = l2r.exact_step(d, EPS, dn, C, ALPHA, BETA)
        n += dn
        assert d == pytest.approx(l2r.damage_constant_strain(n, EPS, C, ALPHA, BETA), rel=1e-12)
    # life of a single contact: D = 1 at N = (1 + beta) / (C (1 - alpha) eps^(1+beta))
    n1 = 4.0 / (3.0 * 1e9 * EPS**4)
    assert l2r.damage_constant_strain(0.999999 * n1, EPS, C, ALPHA, BETA) < 1.0
    assert l2r.damage_constant_strain(n1 * 1.000001, EPS, C, ALPHA, BETA) == 1.0
    assert l2r.cycles_to_reach(0.0, 1.0, EPS, C, ALPHA, BETA) == pytest.approx(n1, rel=1e-12)


def test_forward_step_eq511_hand_value_and_first_jump_overshoot():
    d1 = l2r.first_cycle_damage(EPS, C, ALPHA, BETA)
    rate = d1**-2 * 1e9 / 4.0 * EPS**4
    assert l2r.damage_rate(d1, EPS, C, ALPHA, BETA) == pytest.approx(rate, rel=1e-12)
    assert l2r.forward_step(d1, EPS, 100.0, C, ALPHA, BETA) == pytest.approx(d1 + 100.0 * rate, rel=1e-12)
    # documented overshoot of the first jump: D(1) (1 + dN / (1 - alpha)), whatever the strain
    for eps in (50e-6, 150e-6):
        d1 = l2r.first_cycle_damage(eps, C, ALPHA, BETA)
        assert l2r.forward_step(d1, eps, 100.0, C, ALPHA, BETA) == pytest.approx(d1 * (1 + 100 / 3), rel=1e-12)
    # capped at 1
    assert l2r.forward_step(0.99, 1e-3, 1e6, C, ALPHA, BETA) == 1.0


def test_forward_converges_to_closed_form_as_dn_falls():
    n_end = 2e5
    exact = l2r.damage_constant_strain(n_end, EPS, C, ALPHA, BETA)
    errs = []
    for dn in (1000.0, 100.0, 10.0):
        d = l2r.first_cycle_damage(EPS, C, ALPHA, BETA)
        n = 1.0
        while n + dn <= n_end + 1e-9:
            d = l2r.forward_step(d, EPS, dn, C, ALPHA, BETA)
            n += dn
        d = l2r.forward_step(d, EPS, n_end - n, C, ALPHA, BETA)
        errs.append(abs(d - exact))
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.01 * exact


def test_equivalent_strain_eq510():
    kn, ks, ri, rj = 2e10, 2e10 / 4.5, 1e-3, 1.5e-3
    # pure normal opening: eps = delta_n / (Ri + Rj); the same in compression (eq 5.14)
    assert l2r.equivalent_strain(1e-7, 0.0, kn, ks, ri, rj) == pytest.approx(1e-7 / 2.5e-3, rel=1e-12)
    assert l2r.strain_amplitude(l2r.equivalent_strain(-1e-7, 0.0, kn, ks, ri, rj)) == pytest.approx(
        1e-7 / 2.5e-3, rel=1e-12)
    # general: projection of (delta_n, delta_s) on the force direction (sin theta = fn/|f|)
    dn, ds = 2e-8, -3e-8
    fn, fs = kn * dn, ks * ds
    f = math.hypot(fn, fs)
    expect = (dn * fn / f + ds * fs / f) / (ri + rj)
    assert l2r.equivalent_strain(dn, ds, kn, ks, ri, rj) == pytest.approx(expect, rel=1e-12)
    # the sign of the displacement does not matter (tension = compression, Section 5.5.2)
    assert l2r.equivalent_strain(-dn, -ds, kn, ks, ri, rj) == pytest.approx(expect, rel=1e-12)
    assert l2r.equivalent_strain(0.0, 0.0, kn, ks, ri, rj) == 0.0


def test_forces_eq512_and_switch():
    fn, fs = l2r.forces(1e10, 2e9, 0.25, -1e-7, 2e-7)
    assert (fn, fs) == (pytest.approx(-750.0), pytest.approx(300.0))
    d = np.array([0.0, 0.3, 1.0, 0.3])
    eps = np.full(4, EPS)
    active = np.array([True, True, True, False])
    inc = l2r.update_damage(d, eps, active, 1000.0, 1, False, C, ALPHA, BETA)
    assert d[2] == 1.0 and d[3] == 0.3          # D = 1 and a damage-free contact stay unchanged
    assert d[0] == pytest.approx(l2r.damage_constant_strain(1000.0, EPS, C, ALPHA, BETA))
    assert inc == pytest.approx(max(d[0], d[1] - 0.3))


def test_adaptive_cycles_bounds_the_increment():
    d = np.array([0.0, 0.5, 0.98, 0.2])
    eps = np.array([EPS, EPS, EPS, 2 * EPS])
    active = np.ones(4, bool)
    dn = l2r.adaptive_cycles(d, eps, active, 0.05, C, ALPHA, BETA)
    before = d.copy()
    inc = l2r.update_damage(d, eps, active, dn, 1, False, C, ALPHA, BETA)
    assert inc <= 0.05 + 1e-12
    assert np.max(d - before) == pytest.approx(inc)
    assert np.any(np.isclose(d - before, 0.05) | np.isclose(d, 1.0))


def test_parameter_domain():
    for c, a, b in ((0.0, -2, 3), (1e9, 1.0, 3), (1e9, -2, -1.0), (np.nan, -2, 3)):
        with pytest.raises(ConfigError):
            l2r.check_parameters(c, a, b)
