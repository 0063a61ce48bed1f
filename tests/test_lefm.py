"""LEFM helpers: Tada's correction, the energetic model and its fit, WST formulas (thesis 3.5, 3.6, App. B)."""
import numpy as np
import pytest

from dem.analysis import lefm


def test_tada_limits_and_known_value():
    assert lefm.tada_F(0.0) == 1.0
    # Tada's formula at a/b = 0.5: (1 - 0.025/4 + 0.06/16) sqrt(sec(pi/4)) = 0.9975 * 1.18921
    assert lefm.tada_F(0.5) == pytest.approx((1 - 0.00625 + 0.00375) * 2 ** 0.25, rel=1e-12)
    assert lefm.tada_F(0.9) > 2.0  # diverges as the ligament vanishes
    with pytest.raises(ValueError):
        lefm.tada_F(1.0)


def test_energetic_model_asymptotes():
    st, k, b = 2.4e6, 0.4e6, 0.048
    assert lefm.energetic_strength(st, k, 2.5, 1e-9, b) == pytest.approx(st, rel=1e-6)
    a = 0.03
    assert lefm.energetic_strength(st, k, 8.0, a, b) == pytest.approx(lefm.lefm_strength(k, a, b), rel=2e-2)
    # always below both criteria
    aa = np.linspace(1e-4, 0.04, 50)
    s = lefm.energetic_strength(st, k, 2.5, aa, b)
    assert np.all(s <= st) and np.all(s <= lefm.lefm_strength(k, aa, b))


def test_transition_length_thesis_numbers():
    # Sigma^t = 2.4 MPa, K_IC = 0.4 MPa m^0.5 -> a_t = 7 mm (thesis 3.5.3.1)
    assert lefm.transition_length(2.4e6, 0.4e6) == pytest.approx(7.0e-3, rel=0.02)


def test_alpha_beta_thesis_numbers():
    # thesis: alpha = 0.20 and beta = 1.36 for fn_max = 7.2 kN, R = 0.6 mm, t = 1 m
    assert lefm.alpha_from_strength(2.4e6, 7.2e3, 0.6e-3, 1.0) == pytest.approx(0.20, abs=0.005)
    assert lefm.beta_from_toughness(0.4e6, 7.2e3, 0.6e-3, 1.0) == pytest.approx(1.36, abs=0.005)
    # the brittle WST of 3.6: 6 kN, R = 1.5 mm, beta = 1.29 gives about 0.2 MPa m^0.5 (the thesis prints 2.0)
    assert lefm.toughness_from_beta(1.29, 6e3, 1.5e-3, 1.0) == pytest.approx(0.2e6, rel=0.01)


def test_fit_recovers_synthetic_parameters():
    b = 0.048
    a = np.array([0.0005, 0.002, 0.004, 0.006, 0.008, 0.011, 0.015, 0.019, 0.024, 0.029, 0.034, 0.0385])
    s = lefm.energetic_strength(2.4e6, 0.4e6, 2.5, a, b)
    fit = lefm.fit_cracked_plate(a, s, b, short_max=0.001, long_min=0.024)
    assert fit["K_IC"] == pytest.approx(0.4e6, rel=0.02)  # long cracks sit close to LEFM
    assert fit["sigma_t"] == pytest.approx(2.4e6, rel=0.01)
    assert fit["r"] == pytest.approx(2.5, rel=0.1)
    auto = lefm.fit_cracked_plate(a, s, b)
    assert auto["n_short"] >= 1 and auto["n_long"] >= 2


def test_wst_formulas_consistent():
    k, b, a = 0.2e6, 0.1, 0.05
    f = lefm.wst_peak_force(k, a, b)
    # eq 3.20 back: K = F/b sqrt(a) f(a/b)
    assert f / b * np.sqrt(a) * lefm.wst_f(a / b) == pytest.approx(k, rel=1e-12)
    d, F = lefm.wst_lefm_curve(k, 11e9, b, a)
    assert F[1] == pytest.approx(f) and np.all(np.diff(F[1:]) < 0) and np.all(np.diff(d[1:]) > 0)
    # the thesis's printed 12.129 against the standard 12.219: V differs by 0.09 x ((1+x)/(1-x))^2
    x = 0.5
    diff = lefm.wst_V(x) - lefm.wst_V(x, lefm.V_COEFF_THESIS)
    assert diff == pytest.approx(0.09 * x * ((1 + x) / (1 - x)) ** 2, rel=1e-9)
