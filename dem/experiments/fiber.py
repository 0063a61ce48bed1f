"""4PB beams with fiber glass grids: bars, interface layers, shear test (thesis Section 5.8).

Built on the fatigue campaign's beam (:mod:`dem.experiments.fatigue4pb`, :mod:`dem.specimens.beam`): the
same bonded, pruned specimen, supports, damage-free zones and measured force F_v (mean of the two driven
supports, per load point), plus the grids of :mod:`dem.specimens.fiber`:

* ``bars``: BAR contacts along the given lines (eq 5.17), appended after the bonds; never damaged;
* ``interface``: the bonds crossing the interface lines get k_n,int, k_n,int / k_ratio_int; never damaged.

The damage switch of :class:`dem.solver.fatigue_cycles.ImplicitProblem` is the beam's (off in the support zones) and
also off on the interface contacts and the bars, so that :func:`dem.solver.fatigue_cycles.run_fatigue` integrates the
L2R damage of the asphalt contacts only. The implicit solver assembles BAR contacts with kn only (no
shear stiffness), as :mod:`dem.laws.bar` prescribes.

Shear test (Figure 5.29b, eq 5.21), K_t = F_s / (2 L t delta_s). The thesis shows the test only in a
figure this text lacks; *choice* (config key ``fiber.shear_test.setup``, default ``double_lap``, the
evidence in docs/fiber.md):

* ``double_lap`` (default): the middle layer (particle centres between the interface lines) is pushed by
  delta_s along x at its left end (the middle-layer particles whose edge lies within ``band`` of the left
  end), the two outer layers are held in x at their right ends (same band): a double-lap joint whose two
  interfaces carry F_s over the beam length L. The layers' own axial compliance is in series with the
  interfaces, so K_t saturates; its limit, the intact beam's K_t,max, is bounded by the homogeneous bar
  (:func:`bar_kt_bound`).
* ``rigid_layers``: every particle is moved rigidly with its layer (middle layer by delta_s, outer layers
  held; rotations free), so that only the interface contacts deform: K_t is the interfaces' own stiffness,
  :func:`interface_kt` (linear in k_n,int), an upper bound of every set-up's K_t.
* ``layer_ends``: the middle layer pushed at both ends, the outer layers held at both ends.

F_s: the horizontal force on the pushed particles. Units: m, N, Pa.
"""
from __future__ import annotations

import math

import numpy as np

from dem.errors import ConfigError
from dem.experiments.fatigue4pb import implicit_4pb_problem, prune_loose
from dem.solver.implicit import QuasiStaticSolver
from dem.specimens.beam import DRIVEN, delta_v_from_strain, four_point_bending_layout
from dem.specimens.fiber import bar_contacts, crossing_mask, grid_lines, with_interface
from dem.state import Contacts

SHEAR_SETUPS = ("layer_ends", "double_lap", "rigid_layers")


def build_beam(particles, *, e_cmod, k_ratio, height, bars=None, e_f=73e9, a_f=1.2e-4, interface=None,
               interface_lines=None, k_ratio_int=4.5, bond_gap=None):
    """The bonded beam with grids. bars: bar line heights [m] or None; interface: k_n,int [N/m] or None
    (interface_lines default: h/4, 3h/4). Returns (particles, contacts, info) with info: n_bonds,
    n_bars, bar (mask), interface (mask), n_removed."""
    p, c, n_removed = prune_loose(particles, e_cmod, k_ratio, bond_gap)
    n_bonds = c.m
    iface = np.zeros(n_bonds, bool)
    if interface is not None:
        lines = grid_lines(height) if interface_lines is None else tuple(interface_lines)
        iface = crossing_mask(p, c, lines)
        if not iface.any():
            raise ConfigError(f"interface lines {lines} cross no bonded contact")
        c = with_interface(c, iface, float(interface), float(k_ratio_int))
    n_bars = 0
    if bars is not None and len(bars):
        b = bar_contacts(p, tuple(bars), float(e_f), float(a_f))
        n_bars = b.m
        c = Contacts.concat([c, b])
    bar = np.zeros(c.m, bool)
    bar[n_bonds:] = True
    info = {"n_bonds": n_bonds, "n_bars": n_bars, "bar": bar, "interface": np.concatenate([iface, np.zeros(n_bars, bool)]),
            "n_interface": int(iface.sum()), "n_removed": n_removed}
    return p, c, info


def setup_fiber_4pb(particles, *, e_cmod, k_ratio, eps_max=150e-6, delta_v=None, layout=None, bars=None,
                    e_f=73e9, a_f=1.2e-4, interface=None, interface_lines=None, k_ratio_int=4.5,
                    bond_gap=None, method="auto"):
    """The 4PB fatigue problem of a beam with grids (module docstring). delta_v [m] overrides eq 5.15's
    value for eps_max. layout: keywords of :func:`dem.specimens.beam.four_point_bending_layout` [m].
    Returns (ImplicitProblem, info dict)."""
    layout = dict(layout or {})
    length = layout.get("length", 0.63)
    height = layout.get("height", 0.1)
    span = layout.get("span", 0.2)
    if delta_v is None:
        if not (math.isfinite(eps_max) and eps_max > 0):
            raise ConfigError(f"eps_max = {eps_max!r}; it must be > 0 (a strain, e.g. 150e-6)")
        delta_v = delta_v_from_strain(eps_max, span, height)
    if not (math.isfinite(delta_v) and delta_v != 0):
        raise ConfigError(f"delta_v = {delta_v!r} m; it must be finite and non-zero")
    p, c, binfo = build_beam(particles, e_cmod=e_cmod, k_ratio=k_ratio, height=height, bars=bars, e_f=e_f,
                             a_f=a_f, interface=interface, interface_lines=interface_lines,
                             k_ratio_int=k_ratio_int, bond_gap=bond_gap)
    nb = binfo["n_bonds"]
    lay = four_point_bending_layout(p, c.take(np.arange(nb)), **layout)
    active = np.zeros(c.m, bool)
    active[:nb] = lay["active"] & ~binfo["interface"][:nb]
    info = dict(binfo, delta_v=float(delta_v), eps_max=eps_max, particles=p, contacts=c, layout=lay,
                length=length, height=height, span=span, n_particles=p.n, support_counts=lay["counts"],
                n_damage_free=int((~active).sum()))
    # contact points of every contact (bars: midpoint of the segment)
    d = np.hypot(p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i])
    a_i = np.where(binfo["bar"], 0.5 * d, p.r[c.i] + 0.5 * (d - p.r[c.i] - p.r[c.j]))
    info["contact_x"] = p.x[c.i] + a_i * (p.x[c.j] - p.x[c.i]) / d
    info["contact_y"] = p.y[c.i] + a_i * (p.y[c.j] - p.y[c.i]) / d
    return implicit_4pb_problem(p, c, lay, delta_v, active, method=method), info


def initial_force(problem):
    """F_v0 [N]: the measured force of the intact beam (one solve)."""
    return float(problem.solve(np.ones(problem.m))[2])


def monotonic_forces(particles, delta_vs, **kw):
    """F_v [N] per load point of the intact beam at each delta_v [m] (one factorisation, reused)."""
    problem, info = setup_fiber_4pb(particles, delta_v=float(delta_vs[0]), **kw)
    s = problem.solver
    out = []
    for dv in delta_vs:
        for name in DRIVEN:
            s.prescribe(name, uy=float(dv))
        out.append(initial_force(problem))
    return np.array(out), info


def shear_test(particles, kn_ints, *, e_cmod, k_ratio, length=0.63, height=0.1, delta_s=0.4e-3,
               setup="double_lap", band=None, k_ratio_int=4.5, bond_gap=None):
    """K_t [Pa/m] of eq 5.21 for each interface stiffness kn_int [N/m] (module docstring).

    band: end band of double_lap and layer_ends [m] (default: the mean radius). Returns (K_t array, info
    dict with F_s [N], kt_interface (:func:`interface_kt` of each kn_int [Pa/m]), kt_intact (K_t of the
    intact beam, whose interface contacts keep the bonds' stiffness: the thesis's K_t,max [Pa/m]),
    n_interface, group sizes)."""
    if setup not in SHEAR_SETUPS:
        raise ConfigError(f"fiber.shear_test.setup = {setup!r}; allowed: {', '.join(SHEAR_SETUPS)}")
    if not (math.isfinite(delta_s) and delta_s > 0):
        raise ConfigError(f"fiber.shear_test.delta_s = {delta_s!r} m; it must be > 0")
    kn_ints = [float(k) for k in kn_ints]
    p, c0, _ = prune_loose(particles, e_cmod, k_ratio, bond_gap)
    lines = grid_lines(height)
    mask = crossing_mask(p, c0, lines)
    if not mask.any():
        raise ConfigError("shear test: the interface lines cross no bonded contact")
    middle = (p.y > lines[0]) & (p.y < lines[1])
    outer = ~middle
    band = float(np.mean(p.r)) if band is None else float(band)
    if not band > 0:
        raise ConfigError(f"fiber.shear_test.band = {band!r} m; it must be > 0")
    x0, x1 = float(np.min(p.x - p.r)), float(np.max(p.x + p.r))
    left = p.x - p.r <= x0 + band
    right = p.x + p.r >= x1 - band
    pin = int(np.argmin((p.x - 0.5 * (x0 + x1)) ** 2 + (p.y - 0.5 * height) ** 2))
    if setup == "layer_ends":
        push = np.nonzero(middle & (left | right))[0]
        hold = np.nonzero(outer & (left | right))[0]
    elif setup == "double_lap":
        push = np.nonzero(middle & (p.x - p.r <= x0 + band))[0]
        hold = np.nonzero(outer & (p.x + p.r >= x1 - band))[0]
    else:
        push = np.nonzero(middle)[0]
        hold = np.nonzero(outer)[0]
        pin = None
    if push.size == 0 or hold.size == 0:
        raise ConfigError(f"shear test: empty end group (push {push.size}, hold {hold.size} particles); "
                          f"enlarge fiber.shear_test.band = {band!r} m")
    kt, fs, kt_int = [], [], []
    for kn in kn_ints + [None]:          # the last: the intact beam (interface contacts = bonds), K_t,max
        c = c0 if kn is None else with_interface(c0, mask, kn, k_ratio_int)
        kt_int.append(interface_kt(p, c, mask, length))
        s = QuasiStaticSolver(p, c)
        s.add_group("push", push)
        s.add_group("hold", hold)
        if setup != "rigid_layers":
            s.prescribe("push", ux=delta_s)
            s.prescribe("hold", ux=0.0)
            s.add_group("pin", [pin])
            s.prescribe("pin", uy=0.0)
        else:
            s.prescribe("push", ux=delta_s, uy=0.0)
            s.prescribe("hold", ux=0.0, uy=0.0)
        f_s = -s.solve().reaction("push")[0]
        fs.append(f_s)
        kt.append(f_s / (2.0 * length * p.thickness * delta_s))
    return np.array(kt[:-1]), {"f_s": np.array(fs[:-1]), "kt_interface": np.array(kt_int[:-1]),
                               "kt_intact": kt[-1], "n_interface": int(mask.sum()), "n_push": int(push.size),
                               "n_hold": int(hold.size), "n_particles": p.n}


def interface_kt(particles, contacts, mask, length):
    """The interfaces' own shear stiffness K_t [Pa/m] (eq 5.21 with rigid layers): a relative displacement
    delta_s of the middle layer stretches each interface contact by delta_s n_x along its normal and
    delta_s n_y across it, so F_s = delta_s sum (k_n n_x^2 + k_s n_y^2) over the masked contacts, and
    K_t = F_s / (2 L t delta_s). length: L [m]; the sum runs over both interface lines."""
    p, c = particles, contacts
    dx, dy = p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i]
    d2 = dx * dx + dy * dy
    k = (c.kn * dx * dx + c.ks * dy * dy) / d2
    return float(np.sum(k[mask]) / (2.0 * length * p.thickness))


def bar_kt_bound(particles, *, e_cmod, k_ratio, length=0.63, delta_s=0.4e-3, band=None, bond_gap=None):
    """Upper bound [Pa/m] of the double lap's K_t for every interface no stiffer than the bonds: the intact
    beam pushed by delta_s on its whole left end band and held on its whole right end band, F / (2 L t
    delta_s). The double lap prescribes the same displacements on a subset of these particles, so its
    minimum energy, hence its K_t, is lower; about E h / (2 L^2) for a bar of modulus E and height h."""
    p, c, _ = prune_loose(particles, e_cmod, k_ratio, bond_gap)
    band = float(np.mean(p.r)) if band is None else float(band)
    x0, x1 = float(np.min(p.x - p.r)), float(np.max(p.x + p.r))
    s = QuasiStaticSolver(p, c)
    s.add_group("push", np.nonzero(p.x - p.r <= x0 + band)[0])
    s.add_group("hold", np.nonzero(p.x + p.r >= x1 - band)[0])
    s.add_group("pin", [int(np.argmin((p.x - 0.5 * (x0 + x1)) ** 2 + (p.y - np.mean(p.y)) ** 2))])
    s.prescribe("push", ux=delta_s)
    s.prescribe("hold", ux=0.0)
    s.prescribe("pin", uy=0.0)
    return -s.solve().reaction("push")[0] / (2.0 * length * p.thickness * delta_s)


# ---------------------------------------------------------------------------------------------- cases
BARS = ("none", "grid", "coupled")


def kn_for_kt(fit, kt):
    """k_n,int [N/m] that gives the interface shear stiffness kt [Pa/m] by our fitted curve (fit.json of
    ``fiber-fit``: log10 K_t as a cubic in log10 k_n,int, inverted by bisection inside the measured range);
    None when kt lies outside the range the sweep reached."""
    coef = np.asarray(fit["coef_log10"], dtype=np.float64)
    lo, hi = float(fit["log10_kn_min"]), float(fit["log10_kn_max"])
    target = math.log10(kt)
    f = lambda x: float(np.polyval(coef, x)) - target  # noqa: E731
    flo, fhi = f(lo), f(hi)
    if flo > 0 or fhi < 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 10.0 ** (0.5 * (lo + hi))


def check_case(name, case):
    """Validate one case of the config (fiber.cases.NAME: bars, kt [Pa/m] or null, eps_max)."""
    where = f"fiber.cases.{name}"
    if not isinstance(case, dict) or set(case) - {"bars", "kt", "eps_max"}:
        raise ConfigError(f"{where} = {case!r}; keys: bars ({', '.join(BARS)}), kt (Pa/m or null), eps_max")
    if case.get("bars", "none") not in BARS:
        raise ConfigError(f"{where}.bars = {case.get('bars')!r}; allowed: {', '.join(BARS)}")
    kt = case.get("kt")
    if kt is not None and not (isinstance(kt, (int, float)) and math.isfinite(kt) and kt > 0):
        raise ConfigError(f"{where}.kt = {kt!r} Pa/m; it must be > 0 or null (no interface)")
    e = case.get("eps_max")
    if not (isinstance(e, (int, float)) and math.isfinite(e) and e > 0):
        raise ConfigError(f"{where}.eps_max = {e!r}; it must be > 0 (a strain, e.g. 1.5e-4)")
    return case


def setup_case(particles, case, *, fit=None, e_cmod, k_ratio, layout=None, e_f=73e9, a_f=1.2e-4,
               coupled_bar_offset=0.0029, k_ratio_int=4.5):
    """The 4PB problem of one case (check_case). Returns (problem, info) or (None, info) when the case's
    K_t is outside the reach of the fitted curve (info['unreachable'] True)."""
    layout = dict(layout or {})
    height = layout.get("height", 0.1)
    bars = {"none": None, "grid": grid_lines(height),
            "coupled": grid_lines(height, coupled_bar_offset)}[case.get("bars", "none")]
    kn_int = None
    if case.get("kt") is not None:
        if fit is None:
            raise ConfigError("a case with an interface (kt) needs the fit of the shear test (--fit)")
        kn_int = kn_for_kt(fit, float(case["kt"]))
        if kn_int is None:
            return None, {"unreachable": True, "kn_int": float("nan")}
    problem, info = setup_fiber_4pb(particles, e_cmod=e_cmod, k_ratio=k_ratio, eps_max=float(case["eps_max"]),
                                    layout=layout, bars=bars, e_f=e_f, a_f=a_f, interface=kn_int,
                                    k_ratio_int=k_ratio_int)
    info["unreachable"] = False
    info["kn_int"] = float("nan") if kn_int is None else kn_int
    return problem, info


#: the beams of the F_v0(k_n,int) sweep: bars of each (check_case's ``bars``: none | coupled)
SWEEP_BARS = ("none", "coupled")


def fv0_kn_sweep(particles, kn_ints, *, eps_max, e_cmod, k_ratio, layout=None, e_f=73e9, a_f=1.2e-4,
                 coupled_bar_offset=0.0029, k_ratio_int=4.5):
    """F_v0 [N] (per load point, eq 5.15's delta_v for eps_max) of the interface beam (no bars) and of the
    coupled beam (bars ``coupled_bar_offset`` [m] inside the middle layer, Section 5.8.3) with interface
    contacts of k_n,int = each of kn_ints [N/m], and of both beams bonded (no interface).

    Returns {"bonded": array (SWEEP_BARS), "interface": array (SWEEP_BARS, kn_ints)}; F_v0(k_n,int) /
    F_v0(bonded, no bars) is the stiffness ratio of Table 5.1 as a function of the interface stiffness."""
    layout = dict(layout or {})
    height = layout.get("height", 0.1)
    bars_of = {"none": None, "coupled": grid_lines(height, coupled_bar_offset)}
    kw = dict(e_cmod=e_cmod, k_ratio=k_ratio, eps_max=eps_max, layout=layout, e_f=e_f, a_f=a_f,
              k_ratio_int=k_ratio_int)
    bonded = np.zeros(len(SWEEP_BARS))
    sweep = np.zeros((len(SWEEP_BARS), len(kn_ints)))
    for a, name in enumerate(SWEEP_BARS):
        bonded[a] = initial_force(setup_fiber_4pb(particles, bars=bars_of[name], **kw)[0])
        for k, kn in enumerate(kn_ints):
            sweep[a, k] = initial_force(setup_fiber_4pb(particles, bars=bars_of[name], interface=float(kn), **kw)[0])
    return {"bonded": bonded, "interface": sweep}

def fit_kt_curve(kn, kt, degree=3):
    """Least-squares fit of log10 K_t as a polynomial of log10 k_n,int (our K_t(k_n,int) curve).

    kn [N/m], kt [Pa/m]: 1-D arrays (means over the seeds). Returns a dict with coef_log10 (numpy.polyval
    order), the measured range, the largest relative residual and whether the fit is monotone on it."""
    x = np.log10(np.asarray(kn, dtype=np.float64))
    y = np.log10(np.asarray(kt, dtype=np.float64))
    deg = int(min(degree, x.size - 1))
    coef = np.polyfit(x, y, deg)
    resid = 10 ** (np.polyval(coef, x) - y) - 1.0
    grid = np.linspace(x.min(), x.max(), 401)
    mono = bool(np.all(np.diff(np.polyval(coef, grid)) > 0))
    return {"coef_log10": [float(c) for c in coef], "degree": deg, "log10_kn_min": float(x.min()),
            "log10_kn_max": float(x.max()), "kt_min": float(10 ** np.polyval(coef, x.min())),
            "kt_max": float(10 ** np.polyval(coef, x.max())), "max_rel_residual": float(np.max(np.abs(resid))),
            "monotone": mono}


def reach_fraction(kt_lo, kt_hi, target_lo, target_hi):
    """Fraction of [target_lo, target_hi] inside [kt_lo, kt_hi] (all Pa/m)."""
    lo, hi = max(kt_lo, target_lo), min(kt_hi, target_hi)
    return max(0.0, hi - lo) / (target_hi - target_lo)
