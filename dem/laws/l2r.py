"""L2R fatigue damage law of a contact (thesis Section 5.3, after Bodin and Paas; eq 5.6-5.14).

Per contact, a damage ``D`` in [0, 1] scales the intact stiffnesses (eq 5.12), identically in tension and
compression and also after total damage (Section 5.5.2):

    fn = (1 - D) kn delta_n,   fs = (1 - D) ks delta_s                                     (5.12)

The local equivalent strain is the relative displacement projected on the direction of the contact force,
over the length R_i + R_j (eq 5.10), and under the static-loading hypothesis its amplitude is its absolute
value at the imposed amplitude of the cyclic load (eq 5.13, 5.14):

    eps = (delta_n sin(theta) + delta_s cos(theta)) / (R_i + R_j),   eps_a = |eps|

with ``theta`` the angle of the force with the tangential direction: sin(theta) = fn / |f|,
cos(theta) = fs / |f|. *Choice*: theta is taken from the intact forces (kn delta_n, ks delta_s), which
have the direction of the damaged ones for every D < 1 (the factor 1 - D cancels) and stay defined at
D = 1 where the damaged force vanishes. With theta the full (oriented) angle of the force, eps is
(kn delta_n^2 + ks delta_s^2) / (|f| (R_i + R_j)) >= 0, so eq 5.14's absolute value changes nothing;
eps = 0 for a contact without relative displacement.

Damage growth per cycle at constant amplitude, from dD/dN = C D^alpha eps_a^(1+beta) / (1 + beta) (5.8):

    D(N)^(1-alpha) / (1 - alpha) = N C eps_a^(1+beta) / (1 + beta)                        (5.6)
    D(N) = (C (1 - alpha) eps_a^(1+beta) N / (1 + beta))^(1/(1-alpha))                   (5.7)
    D(1) = (C (1 - alpha) eps_a^(1+beta) / (1 + beta))^(1/(1-alpha))                      (5.9)
    D(N + dN) = D(N) + dN D^alpha C eps_a^(1+beta) / (1 + beta)       forward step      (5.11)
    D(N + dN)^(1-alpha) = D(N)^(1-alpha) + (1-alpha) C eps_a^(1+beta) dN / (1+beta)  exact step

The exact step integrates eq 5.8 exactly over dN cycles at constant eps_a (it is eq 5.6 restarted from
D(N)); from D = 0 and dN = 1 it is eq 5.9. Both steps stop at D = 1. The law requires alpha < 1 (so that
1 - alpha > 0), beta > -1 and C > 0; units: eps [-], C [-] (cycles^-1), N [cycles].

A per-contact switch (eq 5.11 is skipped where it is off) keeps D unchanged in damage-free zones and once D
has reached 1 (Section 5.3.2.4). Functions are pure and scalar (``@njit(cache=True)``) plus array loops
over the contacts; sign convention and units: see :mod:`dem.laws`.
"""
import math

import numpy as np
from numba import njit


@njit(cache=True)
def equivalent_strain(delta_n, delta_s, kn, ks, r_i, r_j):
    """Eq 5.10 with theta from the intact force (kn delta_n, ks delta_s): eps [-] (>= 0, module docstring)."""
    fn = kn * delta_n
    fs = ks * delta_s
    f = math.sqrt(fn * fn + fs * fs)
    if f == 0.0:
        return 0.0
    return (delta_n * fn + delta_s * fs) / (f * (r_i + r_j))


@njit(cache=True)
def strain_amplitude(eps):
    """Eq 5.13-5.14 under the static-loading hypothesis: eps_a = |eps| [-]."""
    return abs(eps)


@njit(cache=True)
def damage_constant_strain(n_cycles, eps_a, c, alpha, beta):
    """Eq 5.7: D after n_cycles [cycles] at constant amplitude eps_a [-], capped at 1."""
    if n_cycles <= 0.0 or eps_a <= 0.0:
        return 0.0
    d = (c * (1.0 - alpha) / (1.0 + beta) * eps_a ** (1.0 + beta) * n_cycles) ** (1.0 / (1.0 - alpha))
    return d if d < 1.0 else 1.0


@njit(cache=True)
def first_cycle_damage(eps_a, c, alpha, beta):
    """Eq 5.9: D(1) = eq 5.7 at N = 1 [-]."""
    return damage_constant_strain(1.0, eps_a, c, alpha, beta)


@njit(cache=True)
def damage_rate(d, eps_a, c, alpha, beta):
    """Eq 5.8: dD/dN = D^alpha C eps_a^(1+beta) / (1 + beta) [1/cycle] (needs D > 0 when alpha < 0)."""
    return d**alpha * c / (1.0 + beta) * eps_a ** (1.0 + beta)


@njit(cache=True)
def forward_step(d, eps_a, dn_cycles, c, alpha, beta):
    """Eq 5.11: D + dN dD/dN(D), capped at 1. D = 0 (no first cycle yet) stays 0 for alpha < 0."""
    if d <= 0.0 or eps_a <= 0.0:
        return d
    d_new = d + dn_cycles * damage_rate(d, eps_a, c, alpha, beta)
    return d_new if d_new < 1.0 else 1.0


@njit(cache=True)
def exact_step(d, eps_a, dn_cycles, c, alpha, beta):
    """Exact at constant eps_a (eq 5.6 from D): D^(1-a) += (1-a) C eps_a^(1+b) dN / (1+b), capped at 1."""
    if eps_a <= 0.0 or dn_cycles <= 0.0:
        return d
    e = 1.0 - alpha
    z = d**e + e * c / (1.0 + beta) * eps_a ** (1.0 + beta) * dn_cycles
    d_new = z ** (1.0 / e)
    return d_new if d_new < 1.0 else 1.0


@njit(cache=True)
def cycles_to_reach(d, d_target, eps_a, c, alpha, beta):
    """Cycles for the exact step to take D to d_target (<= 1) at constant eps_a; inf when eps_a = 0."""
    if eps_a <= 0.0:
        return np.inf
    e = 1.0 - alpha
    return (d_target**e - d**e) * (1.0 + beta) / (e * c * eps_a ** (1.0 + beta))


@njit(cache=True)
def forces(kn, ks, d, delta_n, delta_s):
    """Eq 5.12: damaged forces (fn, fs) [N] on particle i, the same in tension and compression."""
    s = 1.0 - d
    return s * kn * delta_n, s * ks * delta_s


# ---------------------------------------------------------------------------------------- array loops
@njit(cache=True)
def equivalent_strains(delta_n, delta_s, kn, ks, r_i, r_j, out):
    """Eq 5.10, 5.14 per contact: out[k] = eps_a [-]."""
    for k in range(delta_n.size):
        out[k] = strain_amplitude(equivalent_strain(delta_n[k], delta_s[k], kn[k], ks[k], r_i[k], r_j[k]))
    return out


@njit(cache=True)
def update_damage(d, eps_a, active, dn_cycles, scheme, first, c, alpha, beta):
    """Advance D in place by dn_cycles on the contacts whose switch is on (active and D < 1).

    scheme 0: forward step (eq 5.11); 1: exact step. first: True for the first cycle of the forward
    scheme (eq 5.9, dn_cycles ignored). Returns the largest increment of D.
    """
    dmax = 0.0
    for k in range(d.size):
        if not active[k] or d[k] >= 1.0:
            continue
        old = d[k]
        if scheme == 0:
            if first:
                new = first_cycle_damage(eps_a[k], c, alpha, beta)
            else:
                new = forward_step(old, eps_a[k], dn_cycles, c, alpha, beta)
        else:
            new = exact_step(old, eps_a[k], dn_cycles, c, alpha, beta)
        d[k] = new
        if new - old > dmax:
            dmax = new - old
    return dmax


@njit(cache=True)
def adaptive_cycles(d, eps_a, active, tol, c, alpha, beta):
    """Largest dN for which no switched-on contact's exact step raises D by more than tol (or past 1)."""
    best = np.inf
    for k in range(d.size):
        if not active[k] or d[k] >= 1.0 or eps_a[k] <= 0.0:
            continue
        target = d[k] + tol
        if target > 1.0:
            target = 1.0
        n = cycles_to_reach(d[k], target, eps_a[k], c, alpha, beta)
        if n < best:
            best = n
    return best


def check_parameters(c, alpha, beta):
    """Raise ConfigError unless C > 0, alpha < 1 and beta > -1 (the domain of eq 5.6-5.9)."""
    from dem.errors import ConfigError

    if not (np.isfinite(c) and c > 0):
        raise ConfigError(f"fatigue C = {c!r}; it must be finite and > 0")
    if not (np.isfinite(alpha) and alpha < 1):
        raise ConfigError(f"fatigue alpha = {alpha!r}; it must be < 1 (eq 5.6 divides by 1 - alpha)")
    if not (np.isfinite(beta) and beta > -1):
        raise ConfigError(f"fatigue beta = {beta!r}; it must be > -1 (eq 5.6 divides by 1 + beta)")
