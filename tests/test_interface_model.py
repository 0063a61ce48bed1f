"""Interface model IM (thesis 4.4.3, 4.5) and the LEFM limits of Section 4.2 (eq 4.1, 4.2)."""
from dataclasses import replace

import numpy as np
import pytest

from dem.analysis import interface_model as imod
from dem.analysis import lefm
from dem.analysis.interface_model import IM

# Figure 4.18: H = 200 mm, 2 w_i = 4 mm, a = 56 mm, E_i = 2e6 Pa, Sigma_i = 1.4e4 Pa, G_i = 15 N/m, t = 1 m
FIG418 = IM(H=0.2, a=0.056, t=1.0, E_i_over_w_i=2e6 / 0.002, Sigma_i=1.4e4, G_i=15.0, n_springs=24)


def test_spring_law_eq417_419():
    im = replace(FIG418, n_springs=72)
    b_i = 0.144 / 72
    assert im.k_i == pytest.approx(1e9 * b_i * 1.0)            # eq 4.17
    assert im.f_max == pytest.approx(1.4e4 * b_i * 1.0)        # eq 4.18
    # eq 4.19: G_i = f_max delta_max n / (2 t (H - a))
    assert im.f_max * im.delta_max * 72 / (2 * 1.0 * 0.144) == pytest.approx(15.0)
    assert im.delta_max == pytest.approx(2 * 15 / 1.4e4) and im.delta_e == pytest.approx(1.4e-5)


def test_elastic_slope_discrete_and_continuum_closed_forms():
    d = np.linspace(0.0, 0.5 * FIG418.delta_e, 5)      # every spring elastic (the top one opens the most)
    for vf in ("wedge", "none"):
        im = replace(FIG418, vertical_force=vf)
        c = imod.im_curve(im, d)
        assert c.F_h[1:] / d[1:] == pytest.approx(im.elastic_slope(), rel=1e-9)
    # n -> infinity: kappa (L - A1 B / A2); y_e = y_f for F_v = 0, by hand: kappa L^4 / (12 A2)
    L, yf = 0.144, 0.2
    A2 = (yf**3 - (yf - L) ** 3) / 3
    assert imod.continuum_elastic_slope(0.2, 0.056, 1.0, 1e9) == pytest.approx(1e9 * L**4 / (12 * A2), rel=1e-12)
    fine = replace(FIG418, n_springs=400, vertical_force="none")
    assert fine.elastic_slope() == pytest.approx(imod.continuum_elastic_slope(0.2, 0.056, 1.0, 1e9), rel=1e-4)


def test_kernel_equals_python_reference():
    im = replace(FIG418, n_springs=12)
    d = imod.default_openings(im, n_steps=120)
    for vf in ("wedge", "opening_angle"):
        c = imod.im_curve(replace(im, vertical_force=vf), d)
        F, T, kappa = imod.im_path_reference(d, replace(im, vertical_force=vf))
        np.testing.assert_allclose(c.F_h, F, rtol=0, atol=1e-9 * c.peak)
        np.testing.assert_allclose(c.tan_theta, T, rtol=1e-12, atol=0)
        np.testing.assert_allclose(c.kappa, kappa, rtol=1e-12)


def test_force_and_moment_balance_hold_along_the_curve():
    im = replace(FIG418, n_springs=30)
    c = imod.im_curve(im, n_steps=120)
    _, cv = im.mode_c
    y = im.y_springs
    for k in (1, int(np.argmax(c.F_h)), 40, 90):  # rising, peak, softening, tail
        _, _, kappa_before = imod.im_path_reference(c.delta_h[:k], im)  # the history before step k
        dj = c.delta_h[k] - (im.load_height - y) * c.tan_theta[k]      # eq 4.20
        f = np.array([imod._spring_force(dd, kk, im.k_i, im.k_i, im.f_max, im.delta_e, im.delta_max)
                      for dd, kk in zip(dj, kappa_before)])
        assert f.sum() == pytest.approx(c.F_h[k], rel=1e-9)                              # eq 4.21
        fv = cv * f.sum()
        assert im.load_height * f.sum() + im.x_f * fv == pytest.approx((f * y).sum(), rel=1e-9)  # eq 4.22
        assert (f < 0).any() and (f > 0).any()  # a hinge: tension above, compression below
    # after separation the forces vanish; the bottom spring, at the hinge, is the only unbroken one
    assert c.F_h[-1] == pytest.approx(0.0, abs=1e-9 * c.peak)
    assert np.count_nonzero(c.kappa < im.delta_max) == 1 and c.kappa[0] < im.delta_max


def test_energy_balance_and_fracture_energy():
    # F_v does no work (vertical_force none): area under F_h(delta_h) = dissipated = G_i (H - a) t (1 - 1/n)
    im = replace(FIG418, n_springs=24, vertical_force="none")
    c = imod.im_curve(im, n_steps=2000)
    assert c.dissipated == pytest.approx(im.fracture_energy() * (1 - 1 / 24), rel=1e-9)
    assert c.work() == pytest.approx(c.dissipated, rel=2e-3)
    # with the wedge, the work of F_v closes the balance; the F_h area alone is smaller
    w = imod.im_curve(replace(im, vertical_force="wedge"), n_steps=2000)
    assert w.work() + w.work_vertical() == pytest.approx(w.dissipated, rel=2e-3)
    assert w.work() < 0.99 * w.dissipated
    # n -> infinity: the whole interface, G_i (H - a) t
    big = imod.im_curve(replace(im, n_springs=200), n_steps=1500)
    assert big.work() == pytest.approx(im.fracture_energy(), rel=8e-3)


def test_weighted_springs():
    """Spring weights (an interface whose strength varies along the ligament): equal weights change
    nothing, weights 2 double every force, the kernel equals its reference, the balances (4.21, 4.22)
    and the energy (sum of w_j U_i) hold, and a profile moved towards the tip raises the peak."""
    im = replace(FIG418, n_springs=12, vertical_force="none")
    d = imod.default_openings(im, n_steps=300)
    base = imod.im_curve(im, d)
    np.testing.assert_array_equal(imod.im_curve(replace(im, weights=(1.0,) * 12), d).F_h, base.F_h)
    np.testing.assert_allclose(imod.im_curve(replace(im, weights=(2.0,) * 12), d).F_h, 2 * base.F_h, rtol=1e-12)
    w = np.linspace(0.5, 1.5, 12)  # stronger towards the tip
    wim = replace(im, weights=tuple(w))
    c = imod.im_curve(wim, d)
    F, T, kappa = imod.im_path_reference(d, wim)
    np.testing.assert_allclose(c.F_h, F, rtol=0, atol=1e-9 * c.peak)
    np.testing.assert_allclose(c.tan_theta, T, rtol=1e-12, atol=0)
    k = int(np.argmax(c.F_h))
    _, _, kap = imod.im_path_reference(d[:k], wim)
    y = im.y_springs
    dj = d[k] - (im.load_height - y) * c.tan_theta[k]
    f = w * np.array([imod._spring_force(a, b, im.k_i, im.k_i, im.f_max, im.delta_e, im.delta_max)
                      for a, b in zip(dj, kap)])
    assert f.sum() == pytest.approx(c.F_h[k], rel=1e-9)                              # eq 4.21
    assert im.load_height * f.sum() == pytest.approx((f * y).sum(), rel=1e-9)          # eq 4.22, F_v = 0
    small = np.linspace(0.0, 0.5 * im.delta_e, 4)  # every spring elastic
    assert imod.im_curve(wim, small).F_h[1:] / small[1:] == pytest.approx(wim.elastic_slope(), rel=1e-9)
    # complete separation: every spring but the bottom one dissipates w_j U_i
    u_i = im.G_i * im.b_i * im.t
    assert c.dissipated == pytest.approx(u_i * w[1:].sum(), rel=1e-9)
    assert wim.fracture_energy() == pytest.approx(u_i * w.sum(), rel=1e-12)
    assert c.peak > base.peak
    # weights from a profile: the force per unit height of the bin holding each spring, mean 1
    e = np.array([0.0, 0.072, 0.144])
    wp = imod.weights_from_profile(im, e, [1.0, 3.0])
    np.testing.assert_allclose(wp, [0.5] * 6 + [1.5] * 6)
    wa = imod.weights_from_profile(im, e, [0.072 * 7e3, 0.072 * 2.1e4], stress=1.4e4)  # t = 1 m
    np.testing.assert_allclose(wa, [0.5] * 6 + [1.5] * 6)
    with pytest.raises(ValueError, match="weights"):
        replace(im, weights=(1.0,) * 5)
    with pytest.raises(ValueError, match="weights"):
        replace(im, weights=(-1.0,) + (1.0,) * 11)
    with pytest.raises(ValueError, match="edges"):
        imod.weights_from_profile(im, e, [1.0])


def test_band_law_from_a_uniform_opening_curve():
    """The bilinear law of Figure 4.17 read back from the homogeneous curve it makes (thesis 4.5)."""
    L, t = 0.22, 1.0
    d = np.linspace(0.0, 2 * 5.0 / 1.4e4 * 1.02, 3000)
    f = imod.homogeneous_curve(d, L, t, 3e8, 1.4e4, 5.0)
    law = imod.band_law_from_curve(d, f, L, t)
    assert law["E_i_over_w_i"] == pytest.approx(3e8, rel=1e-9)
    assert law["Sigma_i"] == pytest.approx(1.4e4, rel=1e-3)
    assert law["G_i"] == pytest.approx(5.0, rel=1e-3)
    assert law["end_fraction"] == 0.0
    with pytest.raises(ValueError, match="rising"):
        imod.band_law_from_curve(d[:2].tolist() + [1.0], [0.0, 1.0, 2.0], L, t)


def test_convergence_in_n_is_monotone_and_reaches_one_percent():
    r = imod.convergence_study(FIG418, [4, 8, 16, 32, 64], n_ref=256, n_points=200)
    l2 = [row["l2"] for row in r["rows"]]
    assert all(b < a for a, b in zip(l2, l2[1:]))  # finer is closer to the reference
    assert l2[0] > 0.05 and l2[-1] < 0.01
    assert r["converged_n"] in (16, 32)


def test_fit_recovers_parameters_from_a_noisy_synthetic_curve():
    true = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=4e8, Sigma_i=1.16e4, G_i=6.6, n_springs=72)
    d = np.linspace(0, 0.006, 250)
    c = imod.im_curve(true, d)
    F = c.F_h + np.random.default_rng(7).normal(0, 0.01 * c.peak, d.size)
    r = imod.fit_im(d, F, 0.22, 0.056, 1.0, n_springs=72, w_i=0.002)
    assert r["success"]
    assert r["E_i_over_w_i"] == pytest.approx(4e8, rel=0.03)
    assert r["Sigma_i"] == pytest.approx(1.16e4, rel=0.01)
    assert r["G_i"] == pytest.approx(6.6, rel=0.02)
    assert r["E_i"] == pytest.approx(8e5, rel=0.03)
    assert r["residual"] == pytest.approx(0.01, rel=0.2)  # the noise level, nothing left unexplained


def test_homogeneous_im_is_the_spring_triangle():
    L, t = 0.22, 1.0
    d = np.linspace(0, 2 * 5 / 1.4e4 * 1.01, 20001)
    F = imod.homogeneous_curve(d, L, t, 1e6 / 0.002, 1.4e4, 5.0)
    assert F.max() == pytest.approx(1.4e4 * L * t, rel=1e-3)         # peak Sigma_i L t
    assert np.trapezoid(F, d) == pytest.approx(5.0 * L * t, rel=1e-4)  # area G_i L t
    assert F[-1] == 0.0
    # the WST IM (crack propagation) peaks far below the homogeneous one with the same parameters
    wst = imod.im_curve(IM(H=0.22, a=0.0, t=t, E_i_over_w_i=5e8, Sigma_i=1.4e4, G_i=5.0, n_springs=40), n_steps=300)
    assert wst.peak < 0.5 * F.max()


def test_linear_relation_table_4_2():
    # Table 4.2: Sigma_int -> Sigma_i; through the origin the slope is the thesis's 1.16
    x = np.array([0.6, 1.0, 1.4, 1.8, 2.2]) * 1e4
    y = np.array([0.70, 1.16, 1.62, 2.10, 2.56]) * 1e4
    r = imod.linear_relation(x, y)
    assert r["slope"] == pytest.approx(float(x @ y / (x @ x)), rel=1e-12)
    assert r["slope"] == pytest.approx(1.163, abs=0.002) and 0 < r["stderr"] < 0.01
    exact = imod.linear_relation(x, 2 * x + 3, through_origin=False)
    assert exact["slope"] == pytest.approx(2) and exact["intercept"] == pytest.approx(3)
    assert exact["stderr"] == pytest.approx(0, abs=1e-9)
    # Table 4.3 (G_int, G_i): 872 / 751 through the origin; a non-finite pair (a failed fit) is left out
    g_int, g_i = [1, 5, 10, 15, 20, 25], [1.5, 6.0, 11.8, 17.5, 23.0, float("nan")]
    r = imod.linear_relation(g_int, g_i)
    assert (r["slope"], r["n"]) == (pytest.approx(872.0 / 751, rel=1e-12), 5)
    # one point through the origin: its own ratio, no error estimate; none, or a free line of two, is refused
    one = imod.linear_relation([8e5], [9.2e5])
    assert one["slope"] == pytest.approx(1.15, rel=1e-15) and np.isnan(one["stderr"])
    with pytest.raises(ValueError):
        imod.linear_relation([float("nan")], [1.0])
    with pytest.raises(ValueError):
        imod.linear_relation([1.0, 2.0], [1.0, 2.0], through_origin=False)


def test_bad_parameters_name_the_key():
    with pytest.raises(ValueError, match="IM.a"):
        replace(FIG418, a=0.3)
    with pytest.raises(ValueError, match="IM.vertical_force"):
        replace(FIG418, vertical_force="up")
    with pytest.raises(ValueError, match="delta_max"):
        replace(FIG418, G_i=1e-6)


# ------------------------------------------------------------------------------------- LEFM (Section 4.2)
def test_eq41_hand_value_kim():
    # a/b = 27.5/110 = 0.25: f = 2.25/0.75^1.5 (0.76 + 1.2 - 0.72375 + 0.178594 - 0.0159375) = 4.84595
    f = 2.25 / 0.75**1.5 * (0.76 + 4.8 * 0.25 - 11.58 * 0.0625 + 11.43 * 0.015625 - 4.08 * 0.00390625)
    assert lefm.wst_f_eq41(0.25) == pytest.approx(f, rel=1e-12)
    k = lefm.k_eq41(2800.0, 0.0275, 0.11, 0.05)
    assert k == pytest.approx(2800 * f / (0.05 * np.sqrt(0.11)), rel=1e-12)
    assert k == pytest.approx(0.82e6, rel=0.005)                     # the thesis's 0.82 MPa m^0.5
    assert lefm.force_eq41(k, 0.0275, 0.11, 0.05) == pytest.approx(2800.0)


def test_lefm_gamma_curve_releases_gamma_k2_over_e():
    k, E, b, a0, t = 0.82e6, 11e9, 0.11, 0.0275, 0.05
    for gamma in (1.0, 6.0):
        d, F, a = lefm.lefm_gamma_curve(k, E, b, a0, t, gamma=gamma, n=600)
        released = np.trapezoid(F, d) - 0.5 * F[-1] * d[-1]     # loading path minus what unloading returns
        assert released == pytest.approx(gamma * k**2 / E * t * (a[-1] - a0), rel=2e-3)
        assert F[1] == pytest.approx(lefm.force_eq41(k, a0, b, t))
    d1, _, _ = lefm.lefm_gamma_curve(k, E, b, a0, t, gamma=1.0)
    d6, _, _ = lefm.lefm_gamma_curve(k, E, b, a0, t, gamma=6.0)
    assert d6[1] == pytest.approx(d1[1]) and d6[-1] > 4 * d1[-1]  # same elastic line, 6x the dissipation
