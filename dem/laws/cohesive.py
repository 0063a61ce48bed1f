"""Bilinear cohesive contact law (thesis Section 4.3.1, eq 4.6-4.14; Appendix C, Figure C.1).

Forces f_n = k_n (1 - D) delta_n and f_s = k_s (1 - D) delta_s share one damage D (0 intact, 1 broken),
driven by the displacement along the force direction, delta = delta_n sin(theta) + delta_s cos(theta) with
theta = arctan(f_n / f_s) (eq 4.7, 4.8). The effective stiffness k_e (eq 4.9) and peak force f_max (eq 4.10)
interpolate between the normal and shear values with theta; delta_e = f_max / k_e is the elastic limit,
delta_max = 2 U_c / f_max the rupture displacement (eq 4.12) with U_c = G_c t min(R_i, R_j) (eq 4.13), and
D(delta) = (delta_max / delta) (delta - delta_e) / (delta_max - delta_e) (eq 4.14), never decreasing, so that
unloading and reloading follow (1 - D) k_e.

Choices (the thesis is silent):
- **Compression does not damage the contact.** Only the tensile part of the normal displacement,
  delta_n+ = max(delta_n, 0), enters theta and delta; a compressed contact carries f_n = k_n delta_n with
  the full stiffness (as after rupture, "only the elasticity in compression remains"), and its shear
  f_s = k_s (1 - D) delta_s.
- theta uses |f_s|, so that theta is in [0, pi/2] and the law is symmetric in the sign of shear.
- If 2 U_c / f_max <= delta_e (an energy below the elastic energy) the contact is brittle: delta_max = delta_e.
- At D = 1 the contact becomes a linear frictional contact (law (a)) with the inherited k_n, k_s.

Ambiguity of eq 4.11 against eq 4.13 (the thesis is explicit but not consistent): the strength divides the
peak force by the contact's cross-section 2 t min(R_i, R_j) (eq 4.11), the energy release rate divides U_c
by t min(R_i, R_j) (eq 4.13), half that section. The thesis's own data read both on one section: its IM
fits give G_i/G_int = 1.18-1.20 where Sigma_i/Sigma_int = 1.16 (Tables 4.1-4.4), and G_c = 100 N/m
"corresponding to" G_IC = 120 N/m (4.4.2.1), while with the section of eq 4.13 as printed the energy factor
is half the strength factor whatever the fabric (the same contacts break across the plane, with the same
min R weights). The choice is ``energy_width`` (config key ``cohesive_law.energy_width``): ``"diameter"``
(default, :data:`DEFAULT_ENERGY_WIDTH`: U_c = G_c 2 t min(R_i, R_j), the section of eq 4.11) or
``"radius"`` (eq 4.13 as printed). Evidence and measurements in docs/cohesive.md.

Sign convention (dem.laws): delta_n > 0 opens the contact; f_n > 0 is tension. Units: N, m, J.
Per-contact storage: the columns :data:`PARAM` of ``Contacts.param``: ``param[:, DELTA_S]`` accumulated
shear displacement delta_s [m], ``param[:, U_C]`` U_c [J], ``param[:, DISSIPATED]`` the energy the contact
has dissipated by damage so far [J] (the solver's account, :func:`damage_dissipation` summed step by step).
"""
import math

from numba import njit

from dem.laws import BREAK_SHEAR, BREAK_TENSION

#: the law's columns of ``Contacts.param``, in column order (the registry, :mod:`dem.laws.registry`)
PARAM = ("delta_s", "u_c", "dissipated")
DELTA_S, U_C, DISSIPATED = 0, 1, 2  #: column of delta_s [m], U_c [J], the damage dissipated so far [J]


@njit(cache=True)
def effective_stiffness(kn, ks, theta):
    """Eq 4.9: k_e = kn ks / (kn cos^2 theta + ks sin^2 theta) [N/m]; theta = pi/2 is pure tension."""
    c = math.cos(theta)
    s = math.sin(theta)
    return kn * ks / (kn * c * c + ks * s * s)


@njit(cache=True)
def peak_force(fn_max, fs_max, theta):
    """Eq 4.10: f_max = fn_max fs_max / (fn_max cos^2 theta + fs_max sin^2 theta) [N]."""
    c = math.cos(theta)
    s = math.sin(theta)
    return fn_max * fs_max / (fn_max * c * c + fs_max * s * s)


@njit(cache=True)
def damage(delta, delta_e, delta_max, d_old):
    """Eq 4.14; never decreases. delta: displacement along the force direction [m]."""
    if delta <= delta_e:
        return d_old
    if delta >= delta_max:
        return 1.0
    d = (delta_max / delta) * (delta - delta_e) / (delta_max - delta_e)
    return d if d > d_old else d_old


@njit(cache=True)
def direction(kn, ks, delta_n, delta_s):
    """(theta, delta): force direction [rad] and displacement along it [m] for the tensile part of delta_n."""
    dn = delta_n if delta_n > 0.0 else 0.0
    fn = kn * dn
    fs = ks * abs(delta_s)
    if fn == 0.0 and fs == 0.0:
        return 0.5 * math.pi, 0.0
    theta = math.atan2(fn, fs)
    return theta, dn * math.sin(theta) + abs(delta_s) * math.cos(theta)


@njit(cache=True)
def _mode_values(kn, ks, fn_max, fs_max, a_n, a_s):
    """(k_e, f_max, h^2) of eq 4.9, 4.10 for the force direction of the tensile and shear components a_n,
    a_s >= 0 (any common scale: sin(theta) = a_n / h, cos(theta) = a_s / h, h^2 = a_n^2 + a_s^2); h^2 = 0
    (no force direction) gives pure tension, theta = pi/2."""
    n2 = a_n * a_n
    s2 = a_s * a_s
    h2 = n2 + s2
    if h2 == 0.0:
        return kn, fn_max, h2
    # eq 4.9, 4.10 multiplied through by h^2
    return kn * ks * h2 / (kn * s2 + ks * n2), fn_max * fs_max * h2 / (fn_max * s2 + fs_max * n2), h2


@njit(cache=True)
def forces(kn, ks, fn_max, fs_max, u_c, delta_n, delta_s, d_old):
    """Return (f_n, f_s, D) [N, N, -] for normal displacement delta_n and shear displacement delta_s [m].

    The arithmetic of :func:`forces_theta` (eq 4.7-4.14 written with theta) without trigonometry: with
    a_n = k_n delta_n+ and a_s = k_s |delta_s| the undamaged force components and h^2 = a_n^2 + a_s^2,
    sin(theta) = a_n / h and cos(theta) = a_s / h, so eq 4.8-4.10 need one square root and three
    divisions instead of an arctangent and three sine-cosine pairs (the law runs for every cohesive
    contact at every explicit step). Equal to forces_theta to rounding (tests/test_cohesive_law.py).
    Forces below ~1e-154 N square to 0 and count as no displacement (no damage), as they would anyway."""
    dn = delta_n if delta_n > 0.0 else 0.0
    ads = abs(delta_s)
    a_n = kn * dn
    a_s = ks * ads
    ke, fmax, h2 = _mode_values(kn, ks, fn_max, fs_max, a_n, a_s)
    # no tensile or shear displacement: theta = pi/2 by convention (direction), delta = 0; else eq 4.8 / h
    delta = 0.0 if h2 == 0.0 else (dn * a_n + ads * a_s) / math.sqrt(h2)
    return _finish(kn, ks, u_c, delta_n, delta_s, d_old, ke, fmax, delta)


@njit(cache=True)
def forces_theta(kn, ks, fn_max, fs_max, u_c, delta_n, delta_s, d_old):
    """:func:`forces` written literally with theta (eq 4.7-4.10 through :func:`direction`,
    :func:`effective_stiffness`, :func:`peak_force`): the reference of the tests."""
    theta, delta = direction(kn, ks, delta_n, delta_s)
    ke = effective_stiffness(kn, ks, theta)
    fmax = peak_force(fn_max, fs_max, theta)
    return _finish(kn, ks, u_c, delta_n, delta_s, d_old, ke, fmax, delta)


@njit(cache=True)
def _finish(kn, ks, u_c, delta_n, delta_s, d_old, ke, fmax, delta):
    """Eq 4.12-4.14 and the forces (4.6) from k_e, f_max and delta."""
    delta_e = fmax / ke
    delta_max = 2.0 * u_c / fmax
    if delta_max < delta_e:
        delta_max = delta_e
    d = damage(delta, delta_e, delta_max, d_old) if delta > 0.0 else d_old
    if delta_max == delta_e and delta >= delta_e:
        d = 1.0
    f_s = ks * (1.0 - d) * delta_s
    if delta_n > 0.0:
        f_n = kn * (1.0 - d) * delta_n
    else:
        f_n = kn * delta_n
    return f_n, f_s, d


@njit(cache=True)
def damage_dissipation(kn, ks, delta_n, delta_s, d_old, d_new):
    """Energy [J] a cohesive contact dissipates when its damage grows from d_old to d_new at the
    displacements delta_n, delta_s [m]: the drop of the contact's free energy
    psi = 0.5 (1 - D) (kn delta_n+^2 + ks delta_s^2) + 0.5 kn delta_n-^2 at fixed displacement,
    Y (d_new - d_old) with Y = 0.5 (kn delta_n+^2 + ks delta_s^2) the energy the undamaged springs would
    hold. psi is the potential of the law's forces (eq 4.6 with the undamaged compression of the module
    docstring: f = d psi / d delta), so the work of the contact forces is d psi + Y dD along any path,
    mixed-mode or not: summed over the steps, the exact dissipation (to the time step), which for a
    path of fixed mode reaches U_c at D = 1 (the area of Figure C.1). Not in the thesis: the solver's
    fracture-energy account (:mod:`dem.solver.kernels`, docs/cohesive.md)."""
    if not d_new > d_old:
        return 0.0
    dn = delta_n if delta_n > 0.0 else 0.0
    return 0.5 * (kn * dn * dn + ks * delta_s * delta_s) * (d_new - d_old)


@njit(cache=True)
def dissipated_energy(kn, ks, fn_max, fs_max, u_c, f_n, f_s, d):
    """Energy [J] a cohesive contact of damage d has dissipated: the area between the envelope of
    Figure C.1 (rise to f_max at delta_e, linear softening to 0 at delta_max) and the secant (1 - d) k_e
    it unloads along, 0.5 kappa f_max d, with kappa the largest displacement along the force direction,
    kappa = delta_max delta_e / (delta_max - d (delta_max - delta_e)) (eq 4.14 solved for delta). The mode
    (theta, eq 4.7) is read from the current forces f_n, f_s [N] (a compressed contact: pure shear; no
    force: pure tension): exact for a path of fixed mode, and d = 1 gives U_c; a contact whose mode
    changed along its path dissipated something else, which only the step-by-step sum of
    :func:`damage_dissipation` (the solver's account) follows. Not in the thesis; the closed form the
    tests hold that sum to (docs/cohesive.md)."""
    if d <= 0.0:
        return 0.0
    if d >= 1.0:
        return u_c
    # the damaged forces share the factor (1 - d): their direction is the undamaged one
    ke, fmax, _ = _mode_values(kn, ks, fn_max, fs_max, f_n if f_n > 0.0 else 0.0, abs(f_s))
    delta_e = fmax / ke
    delta_max = 2.0 * u_c / fmax
    if delta_max <= delta_e:  # brittle: nothing between intact and broken
        return 0.0
    kappa = delta_max * delta_e / (delta_max - d * (delta_max - delta_e))
    return 0.5 * kappa * fmax * d


@njit(cache=True)
def break_mode(kn, ks, delta_n, delta_s):
    """Break mode recorded for a cohesive contact reaching D = 1: BREAK_TENSION when the tensile normal
    force dominates the undamaged force direction (theta >= 45 deg, eq 4.8), else BREAK_SHEAR."""
    dn = delta_n if delta_n > 0.0 else 0.0
    return BREAK_TENSION if kn * dn >= ks * abs(delta_s) else BREAK_SHEAR


def reference(c, ct, d, delta_n, d_delta_s):
    """Pure-Python reference of the force loop's cohesive branch for contact c (``ct``: the contact
    arrays by name, updated in place; d: centre distance, d_delta_s: the step's shear increment [m]).
    Returns (f_n, f_s, active, mode, dissipated [J]); mode != 0: D reached 1 (thesis 4.3.1.4)."""
    param = ct["param"]
    kn, ks = ct["kn"][c], ct["ks"][c]
    delta_s = param[c, DELTA_S] + d_delta_s
    param[c, DELTA_S] = delta_s
    d_old = ct["damage"][c]
    f_n, f_s, dmg = forces.py_func(kn, ks, ct["fn_max"][c], ct["fs_max"][c], param[c, U_C], delta_n, delta_s,
                                   d_old)
    e = damage_dissipation.py_func(kn, ks, delta_n, delta_s, d_old, dmg)
    param[c, DISSIPATED] += e
    ct["damage"][c] = dmg
    mode = break_mode.py_func(kn, ks, delta_n, delta_s) if dmg >= 1.0 else 0
    return f_n, f_s, True, mode, e


#: the width of the section whose area divides U_c in eq 4.13, in units of min(R_i, R_j) (module docstring)
ENERGY_WIDTHS = {"radius": 1.0, "diameter": 2.0}
#: the default reading: the section of eq 4.11, as the thesis's Tables 4.1-4.4 and 4.4.2.1 read it
DEFAULT_ENERGY_WIDTH = "diameter"


def energy_width_factor(energy_width: str) -> float:
    """The factor c of U_c = G_c c t min(R_i, R_j): 1 for ``"radius"`` (eq 4.13), 2 for ``"diameter"``."""
    from dem.errors import ConfigError

    if energy_width not in ENERGY_WIDTHS:
        raise ConfigError(f"energy_width = {energy_width!r}; allowed: {', '.join(ENERGY_WIDTHS)} "
                          "(the section of eq 4.13: t min(R_i, R_j), or t 2 min(R_i, R_j) as in eq 4.11)")
    return ENERGY_WIDTHS[energy_width]


@njit(cache=True)
def fracture_energy(g_c, thickness, r_i, r_j, width_factor=1.0):
    """Eq 4.13 inverted: U_c = G_c c t min(R_i, R_j) [J] from G_c [J/m^2 = N/m]; c = ``width_factor``
    (1: eq 4.13 as printed; 2: the section 2 t min(R_i, R_j) of eq 4.11, see the module docstring)."""
    return g_c * width_factor * thickness * (r_i if r_i < r_j else r_j)
