"""Constrained tensile test (CTT, thesis Section 3.4.1, Figure 3.4, eq 3.9-3.10).

A square bonded sample is pulled in y with the lateral strain held at zero:

* boundary realisation (our choice; the thesis shows the conditions, not how they are applied): four
  groups of boundary particles, those whose edge lies within ``band`` (default half the mean radius) of
  the sample's extent. Left and right: ``u_x = 0`` (frictionless lateral walls: ``u_y`` and rotation
  free). Bottom: ``u_y = 0`` (roller: ``u_x`` and rotation free). Top: a rigid platen, every top particle
  has the same ``u_y`` (``u_x`` and rotation free). Corner particles get both conditions. This is the
  continuum problem of Figure 3.4b: uniform uniaxial strain, no shear on any boundary.
* loading: the response is linear (bonds of unlimited strength, small strain), so the platen is moved by a
  trial displacement, its reaction gives ``sigma_yy`` and the whole solution is scaled to the imposed
  ``sigma_yy`` [Pa]: this *is* the stress-imposed test on a rigid platen, with ``eps_yy = Delta L / L``
  exact (``Delta L`` = platen displacement).
* measurement: ``sigma_yy`` = vertical support force on the top platen / (L_x t), ``sigma_xx`` =
  horizontal support force on the right boundary / (L_y t) (the left one is recorded too), then eq 3.10:
  ``nu* = sigma_xx / sigma_yy`` and ``E* = sigma_yy / eps_yy * (1 - nu*^2)``.

Plane convention (eq 3.9). The thesis writes ``E* = E, nu* = nu`` in plane stress and
``E* = E / (1 - nu^2), nu* = nu / (1 - nu^2)`` in plane strain; the second is a misprint: Hooke's law in
plane strain gives ``nu* = nu / (1 - nu)``. We report by default the *2D (plane-stress form) moduli*,
``E = E*, nu = nu*``: a layer of disks of thickness t is a 2D medium whose in-plane law is exactly
eq 3.9 with E*, nu*, and nothing in the model says how it would deform out of plane, which the
plane-strain reading needs. ``plane="strain"`` converts with the standard relations
(``nu = nu*/(1 + nu*)``, ``E = E* (1 - nu^2)``); ``plane="strain-thesis"`` inverts the thesis's printed
``nu* = nu / (1 - nu^2)``, only to compare with it.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.laws import BOND
from dem.state import Particles

PLANES = ("stress", "strain", "strain-thesis")
SOLVERS = ("implicit", "explicit")


# ---------------------------------------------------------------------------------------- moduli
def moduli_from_ctt(sigma_xx, sigma_yy, eps_yy, plane="stress"):
    """Eq 3.10 then eq 3.9's convention: returns (E [Pa], nu [-], E_star [Pa], nu_star [-]).

    nu* = sigma_xx / sigma_yy; E* = sigma_yy / eps_yy * (1 - nu*^2).
    plane "stress" (default): E = E*, nu = nu* (the 2D moduli). "strain": standard plane strain,
    nu = nu* / (1 + nu*), E = E* (1 - nu^2). "strain-thesis": the thesis's printed nu* = nu / (1 - nu^2)
    (a misprint, kept for comparison): nu = (sqrt(1 + 4 nu*^2) - 1) / (2 nu*), E = E* (1 - nu^2).
    """
    if plane not in PLANES:
        raise ConfigError(f"plane = {plane!r}; allowed: {', '.join(PLANES)}")
    if not (sigma_yy != 0 and eps_yy != 0):
        raise ConfigError(f"sigma_yy = {sigma_yy!r} Pa and eps_yy = {eps_yy!r} must be non-zero")
    nu_s = sigma_xx / sigma_yy
    e_s = sigma_yy / eps_yy * (1.0 - nu_s**2)
    # Eq 3.9 of the thesis prints nu* = nu / (1 - nu^2) for plane strain; Hooke's law gives nu / (1 - nu)
    # (and E* = E / (1 - nu^2)), so "strain" uses the standard relation and "strain-thesis" the printed
    # one. The default "stress" reports the 2D moduli themselves: a layer of disks is a 2D medium and the
    # model says nothing about out-of-plane strain. Measured on the thesis-scale CTT (5 x ~6,900 disks,
    # seed means): the 2D reading gives nu = 0.095 at k_ratio 1 and 0.349 at 4.5 against eq 3.11's 0.091
    # and 0.339, while the standard plane-strain reading would give 0.087 and 0.259: the thesis's
    # coefficients are 2D (plane-stress form) values.
    if plane == "stress":
        nu = nu_s
    elif plane == "strain":
        nu = nu_s / (1.0 + nu_s)
    else:
        nu = (math.sqrt(1.0 + 4.0 * nu_s**2) - 1.0) / (2.0 * nu_s) if nu_s != 0 else 0.0
    e = e_s if plane == "stress" else e_s * (1.0 - nu**2)
    return float(e), float(nu), float(e_s), float(nu_s)


# ---------------------------------------------------------------------------------------- specimen
def deposition_packing(width, height, r_mean, seed, *, ratio=1.6, thickness=1.0) -> Particles:
    """Small disordered packing whose contacts touch *exactly* (zero initial bond forces), for tests.

    Greedy sequential deposition in the box [0, width] x [0, height]: each disk (radius uniform in
    [r_min, r_max], r_max / r_min = ratio, mean r_mean) goes to the lowest position inside the box where it
    touches two disks, or a disk and the floor y = 0, without overlap (never a side wall only, so every disk
    above the floor row has at least two bonds); filling stops when the next disk would cross y = height. Not the thesis generator (:mod:`dem.packing`); O(n^2), keep n < ~1000.
    """
    for key, v in (("width", width), ("height", height), ("r_mean", r_mean)):
        if not v > 0:
            raise ConfigError(f"{key} = {v!r} m; it must be > 0")
    if not ratio >= 1:
        raise ConfigError(f"ratio = {ratio!r}; r_max / r_min must be >= 1")
    rng = np.random.default_rng(seed)
    r_min = 2.0 * r_mean / (1.0 + ratio)
    r_max = ratio * r_min
    xs, ys, rs = [], [], []
    eps = 1e-12 * r_mean
    while True:
        r = float(rng.uniform(r_min, r_max))
        X = np.array(xs)
        Y = np.array(ys)
        Rr = np.array(rs)
        Xa, Ya, Ra = X, Y, Rr
        if X.size:  # the lowest free spots lie near the front: candidates from disks near the last one
            near = Y >= ys[-1] - 6.0 * r_max
            X, Y, Rr = X[near], Y[near], Rr[near]
        cand = [(r, r)] if not xs else []
        if X.size:
            # disk + floor, disk + wall
            s = (r + Rr) ** 2 - (r - Y) ** 2
            ok = s >= 0
            q = np.sqrt(np.where(ok, s, 0.0))
            cand += list(zip(X[ok] + q[ok], np.full(ok.sum(), r))) + list(zip(X[ok] - q[ok], np.full(ok.sum(), r)))
            # disk + disk: upper intersection of the circles of radii r + R_a, r + R_b
            dx = X[None, :] - X[:, None]
            dy = Y[None, :] - Y[:, None]
            d = np.hypot(dx, dy)
            ia, ib = np.nonzero(np.triu(d < Rr[:, None] + Rr[None, :] + 2 * r, 1))
            if ia.size:
                d_ab = d[ia, ib]
                ra, rb = Rr[ia] + r, Rr[ib] + r
                aa = (ra**2 - rb**2 + d_ab**2) / (2 * d_ab)
                h2 = ra**2 - aa**2
                ok = h2 >= 0
                ia, ib, d_ab, aa, h = ia[ok], ib[ok], d_ab[ok], aa[ok], np.sqrt(h2[ok])
                ex, ey = dx[ia, ib] / d_ab, dy[ia, ib] / d_ab
                px, py = X[ia] + aa * ex, Y[ia] + aa * ey
                for sgn in (1.0, -1.0):
                    cand += list(zip(px - sgn * h * ey, py + sgn * h * ex))
        C = np.array(cand)
        inside = (C[:, 0] >= r - eps) & (C[:, 0] <= width - r + eps) & (C[:, 1] >= r - eps)
        C = C[inside]
        if Xa.size:
            dd = np.hypot(C[:, 0:1] - Xa[None, :], C[:, 1:2] - Ya[None, :]) - (Ra[None, :] + r)
            C = C[np.all(dd >= -1e-9 * r_mean, axis=1)]
        if C.size == 0:
            break
        k = int(np.argmin(C[:, 1] + 1e-9 * r_mean * rng.random(C.shape[0])))
        cx, cy = C[k]
        if cy + r > height:
            break
        xs.append(float(cx))
        ys.append(float(cy))
        rs.append(r)
    return Particles(np.array(xs), np.array(ys), np.array(rs), thickness=thickness)


def boundary_groups(particles: Particles, band=None):
    """Indices of the boundary particles of a rectangular sample and its extent.

    A particle belongs to the left group when x - r <= x_min + band, etc., with x_min = min(x - r) over
    the sample (and likewise right, bottom, top). band [m] defaults to half the mean radius.
    Returns (groups dict name -> indices, extent dict x_min, x_max, y_min, y_max [m]).
    """
    p = particles
    if band is None:
        band = 0.5 * float(np.mean(p.r))
    if not band > 0:
        raise ConfigError(f"band = {band!r} m; it must be > 0")
    ext = {"x_min": float(np.min(p.x - p.r)), "x_max": float(np.max(p.x + p.r)),
           "y_min": float(np.min(p.y - p.r)), "y_max": float(np.max(p.y + p.r))}
    groups = {
        "left": np.nonzero(p.x - p.r <= ext["x_min"] + band)[0],
        "right": np.nonzero(p.x + p.r >= ext["x_max"] - band)[0],
        "bottom": np.nonzero(p.y - p.r <= ext["y_min"] + band)[0],
        "top": np.nonzero(p.y + p.r >= ext["y_max"] - band)[0],
    }
    for k, v in groups.items():
        if v.size == 0:
            raise ConfigError(f"CTT boundary group {k!r} is empty (band = {band!r} m)")
    return groups, ext


# ---------------------------------------------------------------------------------------- the test
@dataclass
class CTTResult:
    """Outcome of one CTT. Stresses [Pa] are support force / (length * thickness), tension > 0."""

    E: float
    nu: float
    E_star: float
    nu_star: float
    sigma_xx: float          #: from the right boundary [Pa]
    sigma_xx_left: float     #: from the left boundary [Pa]
    sigma_yy: float          #: imposed, from the top platen [Pa]
    sigma_yy_bottom: float   #: from the bottom boundary [Pa] (equals sigma_yy at equilibrium)
    eps_yy: float            #: Delta L / L [-]
    plane: str
    solver: str
    e_cmod: float
    k_ratio: float
    thickness: float
    length_x: float
    length_y: float
    n_particles: int
    n_contacts: int          #: bonds
    mean_coordination: float  #: 2 * bonds / particles
    wall_time_s: float
    explicit_steps: int = 0

    def to_dict(self):
        return asdict(self)


def _check_inputs(e_cmod, k_ratio, sigma_yy, solver, plane):
    if not (e_cmod > 0 and math.isfinite(e_cmod)):
        raise ConfigError(f"e_cmod = {e_cmod!r} Pa; it must be > 0")
    if not (k_ratio > 0 and math.isfinite(k_ratio)):
        raise ConfigError(f"k_ratio = {k_ratio!r}; kn/ks must be > 0")
    if not (sigma_yy != 0 and math.isfinite(sigma_yy)):
        raise ConfigError(f"sigma_yy = {sigma_yy!r} Pa; it must be finite and non-zero (> 0 pulls)")
    if solver not in SOLVERS:
        raise ConfigError(f"solver = {solver!r}; allowed: {', '.join(SOLVERS)}")
    if plane not in PLANES:
        raise ConfigError(f"plane = {plane!r}; allowed: {', '.join(PLANES)}")


def constrained_tensile_test(particles: Particles, e_cmod, k_ratio, *, sigma_yy=1e6, solver="implicit",
                             plane="stress", bond_gap=None, band=None, eps_trial=1e-6,
                             equilibrium_ratio=1e-7, max_steps=2_000_000) -> CTTResult:
    """Run the CTT of Figure 3.4 on a packing (boundary realisation and convention: module docstring).

    particles: the packing (its thickness t [m] is used); e_cmod [Pa], k_ratio [-]: bond stiffness
    (eq 3.5); sigma_yy [Pa]: imposed vertical stress; solver: "implicit" (one sparse solve) or "explicit"
    (run to equilibrium: first with the boundaries held, to relax any initial bond force, then after
    moving the platen; the differences are used); bond_gap [m]: passed to make_bonds; eps_trial: trial
    platen strain (explicit: keep it small, the explicit solver is geometrically nonlinear);
    equilibrium_ratio: explicit stop criterion (mean unbalanced / mean contact force).
    Returns a :class:`CTTResult` with E, nu from eq 3.10 in the chosen plane convention.
    """
    _check_inputs(e_cmod, k_ratio, sigma_yy, solver, plane)
    t0 = time.perf_counter()
    p = particles.copy()
    c = make_bonds(p, e_cmod, k_ratio, fn_max=np.inf, fs_max=np.inf, bond_gap=bond_gap)
    n_bonds = int(np.count_nonzero(c.law == BOND))
    groups, ext = boundary_groups(p, band)
    lx = ext["x_max"] - ext["x_min"]
    ly = ext["y_max"] - ext["y_min"]
    thick = p.thickness
    u_trial = eps_trial * ly
    steps = 0
    if solver == "implicit":
        from dem.solver.implicit import QuasiStaticSolver
        s = QuasiStaticSolver(p, c)
        for k, idx in groups.items():
            s.add_group(k, idx)
        s.prescribe("left", ux=0.0)
        s.prescribe("right", ux=0.0)
        s.prescribe("bottom", uy=0.0)
        s.prescribe("top", uy=u_trial)
        sol = s.solve()
        react = {k: sol.reaction(k) for k in groups}
        react0 = {k: (0.0, 0.0, 0.0) for k in groups}
        du = u_trial
    else:
        from dem.solver.explicit import ContactMaterial, Simulation
        sim = Simulation(p, c, materials=ContactMaterial(e_cmod, k_ratio), progress=False, record_every=0)
        for k, idx in groups.items():
            sim.add_group(k, idx)
        sim.set_velocity("left", vx=0.0)
        sim.set_velocity("right", vx=0.0)
        sim.set_velocity("bottom", vy=0.0)
        sim.set_velocity("top", vy=0.0)
        # relax initial bond forces (bonds installed across small gaps or overlaps) with the boundaries
        # held; skipped when they are negligible next to the trial load (exactly touching packings)
        dn = np.hypot(p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i]) - (p.r[c.i] + p.r[c.j])
        f_init = float(np.max(np.abs(c.kn * dn), initial=0.0))
        f_trial = e_cmod * thick * eps_trial * 2.0 * float(np.mean(p.r))
        if f_init > 1e-6 * f_trial:
            steps += sim.run_until_equilibrium(equilibrium_ratio, max_steps=max_steps)
        react0 = {k: sim.reaction(k) for k in groups}
        y0 = sim.displacement("top")[1]
        n_ramp = 2000
        sim.set_velocity("top", vy=u_trial / (n_ramp * sim.dt))
        sim.run(n_ramp)
        steps += n_ramp
        sim.set_velocity("top", vy=0.0)
        steps += sim.run_until_equilibrium(equilibrium_ratio, max_steps=max_steps)
        react = {k: sim.reaction(k) for k in groups}
        du = sim.displacement("top")[1] - y0
    # support force = - contact force on the group; difference to the held state
    sup = {k: tuple(-(a - b) for a, b in zip(react[k], react0[k])) for k in groups}
    syy_trial = sup["top"][1] / (lx * thick)
    if not syy_trial > 0:
        raise ConfigError(f"CTT: the platen reaction {sup['top'][1]!r} N is not tensile; the packing is not "
                          f"a connected bonded sample (check bond_gap)")
    scale = sigma_yy / syy_trial
    sxx = scale * sup["right"][0] / (ly * thick)
    sxx_left = -scale * sup["left"][0] / (ly * thick)
    syy_bot = -scale * sup["bottom"][1] / (lx * thick)
    eps_yy = scale * du / ly
    e, nu, e_s, nu_s = moduli_from_ctt(sxx, sigma_yy, eps_yy, plane)
    return CTTResult(E=e, nu=nu, E_star=e_s, nu_star=nu_s, sigma_xx=sxx, sigma_xx_left=sxx_left,
                     sigma_yy=float(sigma_yy), sigma_yy_bottom=syy_bot, eps_yy=eps_yy, plane=plane,
                     solver=solver, e_cmod=float(e_cmod), k_ratio=float(k_ratio), thickness=float(thick),
                     length_x=lx, length_y=ly, n_particles=int(p.n), n_contacts=n_bonds,
                     mean_coordination=2.0 * n_bonds / p.n, wall_time_s=time.perf_counter() - t0,
                     explicit_steps=steps)
