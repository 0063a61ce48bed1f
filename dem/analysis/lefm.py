"""Linear elastic fracture mechanics used to read the rupture campaigns (thesis 2.4.2, 3.5, 3.6, App. B).

- Centre-cracked plate of width 2b (Tada's finite-width correction): K_I = Sigma sqrt(pi a) F(a/b),
  F(l) = (1 - 0.025 l^2 + 0.06 l^4) sqrt(sec(pi l / 2)).
- Strength and toughness of a bonded packing (eq 3.18, 3.19): Sigma^t = alpha fn_max / (R t),
  K_IC = beta fn_max / (t sqrt(R)).
- Energetic transition (Appendix B, eq B.1 with G/G_c = (K_I/K_IC)^2):
  (Sigma_N / Sigma^t)^(2r) + (K_I(Sigma_N, a) / K_IC)^(2r) = 1, solved in closed form for Sigma_N.
- Transition length as the thesis defines it: a_t = K_IC^2 / ((1.12 Sigma^t)^2 pi).
- Wedge-splitting / compact-tension formulas (eq 3.20, 3.21).
Units: Pa, m, Pa m^0.5, N.
"""
from __future__ import annotations

import numpy as np
from scipy import optimize


def tada_F(l):
    """Tada's finite-width correction F(a/b) of the centre-cracked plate (l = a/b, 0 <= l < 1)."""
    l = np.asarray(l, dtype=float)
    if np.any((l < 0) | (l >= 1)):
        raise ValueError(f"a/b must be in [0, 1), got {l!r}")
    return (1.0 - 0.025 * l**2 + 0.06 * l**4) * np.sqrt(1.0 / np.cos(np.pi * l / 2.0))


def k_center_crack(sigma, a, b):
    """K_I [Pa m^0.5] of a centre crack of half length a [m] in a plate of half width b [m] under sigma [Pa]."""
    a = np.asarray(a, dtype=float)
    return np.asarray(sigma) * np.sqrt(np.pi * a) * tada_F(a / b)


def lefm_strength(k_ic, a, b):
    """Nominal strength Sigma_max = K_IC / (sqrt(pi a) F(a/b)) [Pa] predicted by LEFM (inf at a = 0)."""
    a = np.asarray(a, dtype=float)
    with np.errstate(divide="ignore"):
        return k_ic / (np.sqrt(np.pi * a) * tada_F(a / b))


def energetic_strength(sigma_t, k_ic, r, a, b):
    """Sigma_N solving (Sigma_N/Sigma^t)^(2r) + (Sigma_N sqrt(pi a) F / K_IC)^(2r) = 1 [Pa] (Appendix B)."""
    a = np.asarray(a, dtype=float)
    x = sigma_t * np.sqrt(np.pi * a) * tada_F(a / b) / k_ic  # Sigma^t / Sigma_LEFM, dimensionless
    return sigma_t * (1.0 + x ** (2.0 * r)) ** (-1.0 / (2.0 * r))


def transition_length(sigma_t, k_ic):
    """a_t = K_IC^2 / ((1.12 Sigma^t)^2 pi) [m], the thesis's definition (Section 3.5.3.1)."""
    return k_ic**2 / ((1.12 * sigma_t) ** 2 * np.pi)


def alpha_from_strength(sigma_t, fn_max, r_mean, thickness):
    """Eq 3.18 inverted: alpha = Sigma^t R t / fn_max [-]."""
    return sigma_t * r_mean * thickness / fn_max


def beta_from_toughness(k_ic, fn_max, r_mean, thickness):
    """Eq 3.19 inverted: beta = K_IC t sqrt(R) / fn_max [-]."""
    return k_ic * thickness * np.sqrt(r_mean) / fn_max


def toughness_from_beta(beta, fn_max, r_mean, thickness):
    """Eq 3.19: K_IC = beta fn_max / (t sqrt(R)) [Pa m^0.5]."""
    return beta * fn_max / (thickness * np.sqrt(r_mean))


def fit_cracked_plate(a, sigma_max, b, *, short_max=None, long_min=None, r0=2.0):
    """Identify Sigma^t (short cracks), K_IC (long cracks) and r (energetic model) from Sigma_max(a).

    a: half crack lengths [m]; sigma_max: peak nominal stresses [Pa] (same shape; NaN ignored); b: half width.
    short_max, long_min [m]: the cracks used for the strength (a <= short_max, mean of Sigma_max) and the
    toughness (a >= long_min, least squares of Sigma_max against K_IC / (sqrt(pi a) F)). Defaults: a first
    joint fit of the energetic model gives a_t; short cracks are a <= a_t / 2, long cracks a >= 2 a_t
    (falling back to the smallest / three largest crack lengths when a class is empty).
    Returns a dict with sigma_t, K_IC, r, a_t, the crack classes used, and joint_sigma_t, joint_K_IC,
    joint_r: the three parameters of the energetic model fitted together on all the points.
    """
    a = np.asarray(a, dtype=float).ravel()
    s = np.asarray(sigma_max, dtype=float).ravel()
    ok = np.isfinite(a) & np.isfinite(s)
    a, s = a[ok], s[ok]
    if a.size < 3:
        raise ValueError(f"need at least 3 (a, Sigma_max) points, got {a.size}")
    st0 = float(np.max(s))
    long0 = a > np.median(a)
    k0 = float(np.mean(s[long0] * np.sqrt(np.pi * a[long0]) * tada_F(a[long0] / b)))
    # joint least-squares fit of the energetic model (Sigma^t, K_IC, r together): used for the crack classes
    # and reported next to the asymptotic identification (which is the thesis's procedure, 3.5.3.1)
    joint, _ = optimize.curve_fit(lambda aa, st, kk, rr: energetic_strength(st, kk, rr, aa, b), a, s,
                                  p0=(st0, k0, r0), bounds=([0, 0, 0.2], [np.inf, np.inf, 50.0]))
    if short_max is None or long_min is None:
        at0 = transition_length(joint[0], joint[1])
        short_max = 0.5 * at0 if short_max is None else short_max
        long_min = 2.0 * at0 if long_min is None else long_min
    short = a <= short_max
    if not short.any():
        short = a == a.min()
    long_ = a >= long_min
    if np.count_nonzero(long_) < 2:
        long_ = a >= np.sort(np.unique(a))[-min(3, np.unique(a).size)]
    sigma_t = float(np.mean(s[short]))
    g = 1.0 / (np.sqrt(np.pi * a[long_]) * tada_F(a[long_] / b))  # Sigma = K_IC * g
    k_ic = float(np.sum(s[long_] * g) / np.sum(g * g))
    res = optimize.minimize_scalar(lambda rr: np.sum((energetic_strength(sigma_t, k_ic, rr, a, b) - s) ** 2),
                                   bounds=(0.2, 50.0), method="bounded")
    return {"sigma_t": sigma_t, "K_IC": k_ic, "r": float(res.x), "a_t": float(transition_length(sigma_t, k_ic)),
            "short_max": float(short_max), "long_min": float(long_min),
            "n_short": int(np.count_nonzero(short)), "n_long": int(np.count_nonzero(long_)),
            "joint_sigma_t": float(joint[0]), "joint_K_IC": float(joint[1]), "joint_r": float(joint[2])}


# --------------------------------------------------------------------------- wedge splitting (eq 3.20, 3.21)
#: the thesis prints 12.129 for the second coefficient of V(a/b) (eq 3.21); the compact-tension compliance
#: it comes from (Saxena & Hudak 1978, ASTM E399/E647) has 12.219. Choice: 12.219 by default, selectable.
V_COEFF_THESIS = (2.1630, 12.129, -20.065, -0.9925, 20.609, -9.9314)
V_COEFF_STANDARD = (2.1630, 12.219, -20.065, -0.9925, 20.609, -9.9314)


def wst_f(ab):
    """Geometry factor f(a/b) of eq 3.20 (0.5 % accurate for a/b > 0.2)."""
    x = np.asarray(ab, dtype=float)
    if np.any((x <= 0) | (x >= 1)):
        raise ValueError(f"a/b must be in (0, 1), got {x!r}")
    poly = 0.443 + 2.32 * x - 6.66 * x**2 + 7.36 * x**3 - 2.8 * x**4
    return 2.0 * (2.0 + x) / (1.0 - x) ** 1.5 / np.sqrt(x) * poly


def wst_V(ab, coefficients=V_COEFF_STANDARD):
    """Load-line compliance factor V(a/b) of eq 3.21 (0.5 % accurate for 0.2 < a/b < 0.95)."""
    x = np.asarray(ab, dtype=float)
    c = coefficients
    poly = c[0] + c[1] * x + c[2] * x**2 + c[3] * x**3 + c[4] * x**4 + c[5] * x**5
    return ((1.0 + x) / (1.0 - x)) ** 2 * poly


def wst_peak_force(k_ic, a, b, thickness=1.0):
    """F_h at which K_I = K_IC (eq 3.20): F = K_IC b t / (sqrt(a) f(a/b)) [N].

    Eq 3.20 is written per unit thickness (K_I = F/b sqrt(a) f); the thickness t [m] restores the force.
    """
    return k_ic * b * thickness / (np.sqrt(a) * wst_f(a / b))


def wst_opening(force, e_prime, ab, thickness=1.0, coefficients=V_COEFF_STANDARD):
    """Load-line opening delta_h = F V(a/b) / (E' t) [m] (eq 3.21, per unit thickness in the thesis)."""
    return force * wst_V(ab, coefficients) / (e_prime * thickness)


def wst_lefm_curve(k_ic, e_prime, b, a0, a_max=None, n=200, thickness=1.0, coefficients=V_COEFF_STANDARD):
    """LEFM F_h-delta_h curve: the elastic line up to the peak at a0, then crack growth a0 -> a_max at K_I = K_IC.

    Returns (delta_h [m], F_h [N]).
    """
    a_max = 0.95 * b if a_max is None else a_max
    a = np.linspace(a0, a_max, n)
    f = wst_peak_force(k_ic, a, b, thickness)
    d = wst_opening(f, e_prime, a / b, thickness, coefficients)
    return np.concatenate([[0.0], d]), np.concatenate([[0.0], f])


# ------------------------------------------------------------- asphalt-concrete WST, Section 4.2 (eq 4.1, 4.2)
# Eq 4.1 is not eq 3.20: K_I = F_h f(a/b) / (t sqrt(b)) with the disk-shaped compact-tension polynomial
# (0.76, 4.8, -11.58, 11.43, -4.08) of Kim's tests (ASTM D7313's form), no sqrt(a) factor. Kept separate.
DCT_COEFF = (0.76, 4.8, -11.58, 11.43, -4.08)


def wst_f_eq41(ab):
    """Geometry factor f(a/b) of eq 4.1 [-]: (2 + x)/(1 - x)^1.5 (0.76 + 4.8x - 11.58x^2 + 11.43x^3 - 4.08x^4)."""
    x = np.asarray(ab, dtype=float)
    if np.any((x < 0) | (x >= 1)):
        raise ValueError(f"a/b must be in [0, 1), got {x!r}")
    c = DCT_COEFF
    poly = c[0] + c[1] * x + c[2] * x**2 + c[3] * x**3 + c[4] * x**4
    return (2.0 + x) / (1.0 - x) ** 1.5 * poly


def k_eq41(force, a, b, thickness):
    """Eq 4.1: K_I = F_h f(a/b) / (t sqrt(b)) [Pa m^0.5]; force [N], a, b, thickness [m]."""
    return np.asarray(force, dtype=float) * wst_f_eq41(np.asarray(a, dtype=float) / b) / (thickness * np.sqrt(b))


def force_eq41(k, a, b, thickness):
    """Eq 4.1 inverted: the F_h [N] at which K_I = k [Pa m^0.5]."""
    return k * thickness * np.sqrt(b) / wst_f_eq41(np.asarray(a, dtype=float) / b)


def compliance_eq41(ab, e_modulus, thickness, a0_over_b=None, gamma=1.0, n=2001):
    """Load-line compliance S(a/b) [m/N] from the energy method (eq 2.27) with eq 4.1 and G = Gamma K^2/E (4.2).

    G t da = F^2 dS / 2 with K = F f / (t sqrt(b)) gives dS/d(a/b) = 2 Gamma f(a/b)^2 / (t E). Choices (the
    thesis only names eq 2.28): the uncracked compliance is neglected (S(0) = 0, the crack-free body rigid),
    eq 4.1 is integrated from a/b = 0 although it is fitted for longer cracks, and Gamma applies to the crack
    growth beyond a0 only (below a0_over_b the body is linear elastic, Gamma = 1; a0_over_b None: everywhere).
    """
    x = np.atleast_1d(np.asarray(ab, dtype=float))
    xs = np.linspace(0.0, float(x.max()), n)
    if a0_over_b is not None:  # a grid node on a0, where the integrand jumps by the factor Gamma
        xs = np.union1d(xs, [min(float(a0_over_b), float(x.max()))])
    g = np.ones_like(xs) if a0_over_b is None else np.where(xs > a0_over_b, gamma, 1.0)
    if a0_over_b is None:
        g = g * gamma
    integrand = 2.0 * g * wst_f_eq41(xs) ** 2 / (thickness * e_modulus)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(xs))])
    return np.interp(x, xs, s)


def lefm_gamma_curve(k_ic, e_modulus, b, a0, thickness, gamma=1.0, a_max=None, n=300):
    """LEFM F_h-delta_h curve of a WST with G = Gamma K^2/E (thesis 4.2, eq 4.1, 4.2, 2.27).

    The elastic line S(a0) F up to the peak F(a0) = force_eq41(K_IC, a0), then crack growth a0 -> a_max at
    K_I = K_IC: F(a) from eq 4.1, delta = S(a) F with S from compliance_eq41 (Gamma beyond a0).
    Released energy from a0 to a: Gamma K_IC^2 / E t (a - a0). Returns (delta_h [m], F_h [N], a [m]).
    """
    a_max = 0.9 * b if a_max is None else a_max
    a = np.linspace(a0, a_max, n)
    f = force_eq41(k_ic, a, b, thickness)
    s = compliance_eq41(a / b, e_modulus, thickness, a0_over_b=a0 / b, gamma=gamma, n=max(4 * n, 2001))
    return np.concatenate([[0.0], s * f]), np.concatenate([[0.0], f]), np.concatenate([[0.0], a])
