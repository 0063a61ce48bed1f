"""Seeded radius-expansion packing generator (thesis Section 3.3, after Potyondy's procedure).

Steps, all frictionless (f_s = 0: contact material mu = 0) with Cundall local damping (Appendix A.2):

1. **Particle generation.** ``N`` radii uniform in [R_min, R_max] with R_max / R_min = ``ratio`` and mean
   (R_min + R_max) / 2 = ``r_mean``. ``N`` is chosen, as Potyondy does from a porosity, so that the disks at
   their drawn radii cover ``solid_fraction`` of the box: N = round(phi W H / (pi E[R^2])), with
   E[R^2] = r_mean^2 + (R_max - R_min)^2 / 12. (``n_particles`` overrides it.)
   *Choice*: the thesis gives 429 particles in 40 mm x 40 mm at 1 mm (phi = 0.857) and 0.866-0.870 for its
   other specimens, but not the rule; ``solid_fraction`` defaults to 0.86. This phi is the *initial*
   (overlapping) one: the stress-control loop then shrinks all radii by 1.5-4 % (seeds 1-5 of the
   40 mm square), so the final, touching solid fraction is lower (0.82-0.83, reported in
   ``stats['solid_fraction']``) and the achieved mean radius about 2 % below ``r_mean``
   (``stats['r_mean_achieved']``). Frictionless disks jam near 0.82-0.84, so an initial 0.86 is what
   gives the "high-overlap" start of 3.3.1 (h_r ~ 2e-2 here, 1.37e-2 in Figure 3.3a).
2. **High-overlap initial assembly.** Disks at ``placement_radius_factor`` (0.5) times their radii are
   placed at random without overlap inside fixed walls (``Walls.box``), then expanded to their full radii,
   which overlaps them strongly, and relaxed (Potyondy's compaction in a vessel).
3. **Internal stress control, eq 3.6-3.8.** h_r = mean overlap / mean radius, over particle-particle
   contacts (overlap > 0) and all particles' radii; every radius is multiplied by
   X_R = eta (h_r^T - h_r) + 1, the assembly relaxed, until |h_r - h_r^T| / h_r^T < tolerance.
   *Choice*: the thesis writes eq 3.8 without the absolute value; we use it (a state far below the
   target would otherwise pass).
4. **Floater elimination, 3.3.2.** A floater has fewer than ``min_contacts`` (3) contacts. With all other
   particles frozen it grows (steps of ``floater_growth`` r) and moves until it touches at least 3,
   then shrinks until its mean overlap equals the assembly's; repeated until none is left. *Choice*:
   walls count as contacts (``count_wall_contacts=True``), as in PFC where a ball-wall contact is a
   contact: a disk held by two disks and a wall is stable. A floater would exceed R_max (the scaled upper
   bound of the distribution, times ``floater_max_radius_factor``) is removed (``stats['n_removed']``,
   typically 0-2), which keeps every radius in the distribution's bounds. Then h_r is checked again; if it left the
   tolerance, steps 3-4 are repeated (``max_rounds``).

Relaxation: a dedicated Numba kernel (:func:`dem.packing_kernels.relax_chunk`) doing what
:class:`~dem.solver.explicit.Simulation` would do with mu = 0 (central differences, walls, Cundall local
damping ``alpha``) without the rotations, shear springs and bond logic that are all zero here. After
each scaling it runs until the mean unbalanced force over the mean contact force falls below
``relax_ratio`` (at least ``relax_min_steps``, at most ``relax_max_steps`` steps). *Choice*:
far from the target ~150-300 steps reach 1e-2, but close to h_r^T the assembly is at the edge of
jamming and relaxation slows down (thousands of steps, often never reaching 1e-2 for 20,000 disks
within 20,000 steps);
since each iteration starts from the previous state, capping the steps per iteration just makes the
shrink more gradual, and eq 3.7's feedback corrects the h_r it measures. If a shrink unjams the assembly
(h_r < ``collapse_fraction`` h_r^T), the state before it is restored and the step halved (a safeguard not
in the thesis: eq 3.7 alone would regrow radii by only eta h_r^T per iteration). The generation
stiffness ``e_cmod`` does not change the geometry: with linear springs the dynamics is scale-free (time
unit sqrt(m/k)), so it only fixes the time unit.

Floaters that cannot reach 3 contacts below the radius cap are removed, at most ``max_removed_fraction``
of N (else ConfigError: removing a disk can make its neighbours floaters, and without wall contacts
this erodes the packing from the walls inwards).

Units: SI (m, kg/m^3). The box is [0, width] x [0, height].
"""
from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field

import numpy as np

from dem import detection
from dem import packing_kernels as pk
from dem.errors import ConfigError
from dem.state import Particles, Walls

#: every generation option beyond the positional ones, with its default (documented in the module doc)
DEFAULTS = {
    "ratio": 1.6,                      # R_max / R_min [-] (thesis 3.3.3)
    "target_overlap": 1e-9,            # h_r^T [-] (thesis 3.3.1, Figure 3.3)
    "eta": 0.1,                        # hysteresis factor of eq 3.7 [-]
    "tolerance": 0.2,                  # eq 3.8 [-]
    "thickness": 1.0,                  # disk thickness t [m]
    "rho": 2400.0,                     # density [kg/m^3] (not in the thesis)
    "solid_fraction": 0.86,            # initial solid fraction that sets N [-]
    "n_particles": None,               # explicit N (overrides solid_fraction)
    "placement_radius_factor": 0.5,    # radii used for the non-overlapping placement [-] (Potyondy)
    "alpha": 0.7,                      # local damping during relaxation [-] (Appendix A.2)
    "e_cmod": 1e9,                     # generation contact modulus [Pa]; geometry does not depend on it
    "relax_ratio": 1e-2,               # unbalanced force ratio ending each relaxation [-]
    "relax_min_steps": 50,             # minimum steps per relaxation
    "relax_max_steps": 2000,           # maximum steps per relaxation (see module docstring)
    "final_relax_max_steps": 0,        # steps settling the assembly once h_r is within tolerance (0: off)
    "verlet_skin": 0.2,                # Verlet skin of the relaxation / r_mean [-]
    "initial_relax_ratio": 1e-2,       # unbalanced force ratio ending the initial relaxation [-]
    "initial_relax_max_steps": 200000,  # maximum steps of the initial relaxation
    "max_iterations": 1000,            # maximum scaling iterations per round
    "max_rounds": 10,                  # maximum (scaling, floater) rounds
    "collapse_fraction": 0.1,          # h_r below this times h_r^T after a shrink: unjammed, step back
    "max_backtracks": 5,               # maximum such step-backs
    "min_contacts": 3,                 # a floater has fewer contacts than this (thesis 3.3.2)
    "count_wall_contacts": True,       # walls count as contacts for floaters
    "floater_growth": 1e-3,            # floater growth step / radius [-]
    "floater_max_radius_factor": 1.0,  # floater radius cap / scaled R_max [-]
    "max_removed_fraction": 0.02,      # floaters that cannot be fixed within the cap may be removed, at
                                       # most this fraction of N (else ConfigError) [-]
}

_KEYS = ("width", "height", "r_mean", "seed") + tuple(DEFAULTS)


@dataclass
class Packing:
    """A generated packing: the particles, the box [0, width] x [0, height] [m], the generation
    parameters (``params``, every key incl. the seed) and the achieved statistics (``stats``)."""

    particles: Particles
    width: float
    height: float
    params: dict = field(default_factory=dict)
    stats: dict = field(default_factory=dict)
    history: dict = field(default_factory=dict)  # per scaling iteration: h_r, X_R, relaxation steps


# ------------------------------------------------------------------------------------------------ checks
def _positive(name, value, unit, allow_zero=False):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError(f"{name} = {value!r}; must be a number in {unit}") from None
    if not math.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ConfigError(f"{name} = {value!r} {unit}; must be a finite number "
                          f"{'>= 0' if allow_zero else '> 0'}")
    return v


def _integer(name, value, minimum):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) and not (
            isinstance(value, float) and value.is_integer()):
        raise ConfigError(f"{name} = {value!r}; must be an integer >= {minimum}")
    v = int(value)
    if v < minimum:
        raise ConfigError(f"{name} = {value!r}; must be an integer >= {minimum}")
    return v


def radius_bounds(r_mean: float, ratio: float) -> tuple[float, float]:
    """R_min, R_max [m] of the uniform distribution with mean r_mean and R_max / R_min = ratio."""
    r_min = 2.0 * r_mean / (1.0 + ratio)
    return r_min, ratio * r_min


def particle_count(width, height, r_mean, ratio, solid_fraction) -> int:
    """N such that the disks cover solid_fraction of the box on average (Potyondy's rule from a porosity)."""
    r_min, r_max = radius_bounds(r_mean, ratio)
    er2 = r_mean**2 + (r_max - r_min) ** 2 / 12.0
    return int(round(solid_fraction * width * height / (math.pi * er2)))


def validate_params(width, height, r_mean, seed, **options) -> dict:
    """Check every generation parameter; return the full dict (defaults filled in).

    Raises ConfigError naming the key, the value and what is allowed.
    """
    unknown = sorted(set(options) - set(DEFAULTS))
    if unknown:
        raise ConfigError(f"unknown packing key(s) {', '.join(unknown)}; allowed keys: "
                          f"{', '.join(_KEYS)}")
    p = dict(DEFAULTS)
    p.update(options)
    p["width"] = _positive("width", width, "m")
    p["height"] = _positive("height", height, "m")
    p["r_mean"] = _positive("r_mean", r_mean, "m")
    p["seed"] = _integer("seed", seed, 0)
    ratio = p["ratio"] = _positive("ratio", p["ratio"], "(R_max/R_min)")
    if ratio < 1.0:
        raise ConfigError(f"ratio = {ratio!r}; R_max/R_min must be >= 1")
    h = p["target_overlap"] = _positive("target_overlap", p["target_overlap"], "(h_r^T)")
    if h >= 0.1:
        raise ConfigError(f"target_overlap = {h!r}; h_r^T must be > 0 and < 0.1 (a small overlap ratio)")
    eta = p["eta"] = _positive("eta", p["eta"], "")
    if eta > 5.0:
        raise ConfigError(f"eta = {eta!r}; must be > 0 and <= 5 (the thesis uses 0.1)")
    tol = p["tolerance"] = _positive("tolerance", p["tolerance"], "")
    if tol >= 1.0:
        raise ConfigError(f"tolerance = {tol!r}; must be > 0 and < 1 (relative error of h_r, eq 3.8)")
    p["thickness"] = _positive("thickness", p["thickness"], "m")
    p["rho"] = _positive("rho", p["rho"], "kg/m^3")
    sf = p["solid_fraction"] = _positive("solid_fraction", p["solid_fraction"], "")
    if sf >= 0.9:
        raise ConfigError(f"solid_fraction = {sf!r}; must be > 0 and < 0.9 (hexagonal packing is 0.907)")
    pf = p["placement_radius_factor"] = _positive("placement_radius_factor", p["placement_radius_factor"], "")
    if pf > 1.0 or pf * pf * sf > 0.4:
        raise ConfigError(f"placement_radius_factor = {pf!r}; must be in (0, 1] with "
                          f"placement_radius_factor^2 * solid_fraction <= 0.4 (random placement without "
                          f"overlap jams near 0.55)")
    alpha = p["alpha"] = float(p["alpha"])
    if not 0.0 < alpha < 1.0:
        raise ConfigError(f"alpha = {alpha!r}; local damping must be in (0, 1)")
    p["e_cmod"] = _positive("e_cmod", p["e_cmod"], "Pa")
    p["relax_ratio"] = _positive("relax_ratio", p["relax_ratio"], "")
    sk = p["verlet_skin"] = _positive("verlet_skin", p["verlet_skin"], "")
    if sk > 1.0:
        raise ConfigError(f"verlet_skin = {sk!r}; must be > 0 and <= 1 (skin / r_mean)")
    cf = p["collapse_fraction"] = _positive("collapse_fraction", p["collapse_fraction"], "", allow_zero=True)
    if cf >= 1.0 - tol:
        raise ConfigError(f"collapse_fraction = {cf!r}; must be >= 0 and < 1 - tolerance = {1 - tol:g}")
    p["initial_relax_ratio"] = _positive("initial_relax_ratio", p["initial_relax_ratio"], "")
    for k, lo in (("relax_min_steps", 0), ("relax_max_steps", 1), ("initial_relax_max_steps", 1),
                  ("final_relax_max_steps", 0),
                  ("max_iterations", 1), ("max_rounds", 1), ("min_contacts", 1),
                  ("max_backtracks", 0)):
        p[k] = _integer(k, p[k], lo)
    if p["relax_min_steps"] > p["relax_max_steps"]:
        raise ConfigError(f"relax_min_steps = {p['relax_min_steps']} must be <= relax_max_steps = "
                          f"{p['relax_max_steps']}")
    if not isinstance(p["count_wall_contacts"], (bool, np.bool_, int)) or p["count_wall_contacts"] not in (0, 1):
        raise ConfigError(f"count_wall_contacts = {p['count_wall_contacts']!r}; must be true or false")
    p["count_wall_contacts"] = bool(p["count_wall_contacts"])
    g = p["floater_growth"] = _positive("floater_growth", p["floater_growth"], "")
    if g > 0.1:
        raise ConfigError(f"floater_growth = {g!r}; must be > 0 and <= 0.1 (radius step / radius)")
    mr = p["max_removed_fraction"] = _positive("max_removed_fraction", p["max_removed_fraction"], "",
                                               allow_zero=True)
    if mr > 0.5:
        raise ConfigError(f"max_removed_fraction = {mr!r}; must be >= 0 and <= 0.5")
    fm = p["floater_max_radius_factor"] = _positive("floater_max_radius_factor",
                                                    p["floater_max_radius_factor"], "")
    if fm < 1.0:
        raise ConfigError(f"floater_max_radius_factor = {fm!r}; must be >= 1 (cap / R_max)")
    r_min, r_max = radius_bounds(p["r_mean"], ratio)
    side = min(p["width"], p["height"])
    if side < 4.0 * r_max:
        raise ConfigError(f"box {p['width']!r} m x {p['height']!r} m is too small for particles of "
                          f"R_max = {r_max:.4g} m (r_mean = {p['r_mean']!r} m, ratio = {ratio!r}); "
                          f"width and height must be >= 4 R_max = {4 * r_max:.4g} m")
    if p["n_particles"] is None:
        n = particle_count(p["width"], p["height"], p["r_mean"], ratio, sf)
    else:
        n = p["n_particles"] = _integer("n_particles", p["n_particles"], 2)
        phi = n * math.pi * (p["r_mean"] ** 2 + (r_max - r_min) ** 2 / 12.0) / (p["width"] * p["height"])
        if phi * pf * pf > 0.4 or phi >= 0.9:
            raise ConfigError(f"n_particles = {n} gives a solid fraction {phi:.3f} in the box; it must stay "
                              f"< 0.9 and placement_radius_factor^2 times it <= 0.4")
    if n < 2:
        raise ConfigError(f"the box {p['width']!r} m x {p['height']!r} m holds only {n} particle(s) of "
                          f"mean radius {p['r_mean']!r} m; make the box larger or r_mean smaller")
    return p


# ------------------------------------------------------------------------------------------------ geometry
def contact_pairs(x, y, r):
    """Particle-particle contacts (overlap > 0): (i, j, overlap [m]) sorted by (i, j)."""
    if x.size < 2:
        z = np.zeros(0, np.int64)
        return z, z, np.zeros(0)
    ci, cj = detection.candidate_pairs(x, y, r, 1e-6 * float(np.mean(r)))
    ov = pk.pair_overlaps(x, y, r, ci, cj)
    keep = ov > 0.0
    return ci[keep], cj[keep], ov[keep]


def overlap_ratio(x, y, r) -> float:
    """h_r = mean overlap / mean radius over particle-particle contacts (eq 3.6); 0 without contacts."""
    _, _, ov = contact_pairs(x, y, r)
    return float(np.mean(ov) / np.mean(r)) if ov.size else 0.0


def contact_counts(x, y, r, width, height, count_wall_contacts=True):
    """Contacts of each particle (particle contacts plus, if asked, wall contacts) and the pair list."""
    ci, cj, ov = contact_pairs(x, y, r)
    n = x.size
    counts = np.bincount(ci, minlength=n) + np.bincount(cj, minlength=n)
    wov = pk.wall_overlaps(x, y, r, width, height)
    nwall = np.count_nonzero(wov > 0.0, axis=1)
    if count_wall_contacts:
        counts = counts + nwall
    return counts, (ci, cj, ov), wov


def packing_statistics(x, y, r, width, height, *, thickness=1.0, count_wall_contacts=True,
                       min_contacts=3) -> dict:
    """Statistics of a packing from its arrays alone (used by the generator and by ``dem inspect``).

    n_contacts: particle-particle contacts (overlap > 0); n_wall_contacts; mean_coordination =
    2 n_contacts / N (particle contacts only); overlap_ratio h_r (eq 3.6); n_floaters (fewer than
    min_contacts contacts, walls counted if count_wall_contacts); solid_fraction = sum(pi r^2) / (W H)
    (lens overlaps neglected, they are ~h_r) and porosity = 1 - solid_fraction; radii [m].
    """
    x = np.ascontiguousarray(x, np.float64)
    y = np.ascontiguousarray(y, np.float64)
    r = np.ascontiguousarray(r, np.float64)
    n = int(x.size)
    counts, (ci, cj, ov), wov = contact_counts(x, y, r, width, height, count_wall_contacts)
    solid = float(np.sum(np.pi * r * r) / (width * height))
    return {
        "n_particles": n,
        "n_contacts": int(ci.size),
        "n_wall_contacts": int(np.count_nonzero(wov > 0.0)),
        "mean_coordination": 2.0 * ci.size / n if n else 0.0,
        "overlap_ratio": float(np.mean(ov) / np.mean(r)) if ov.size else 0.0,
        "max_overlap_ratio": float(np.max(ov) / np.mean(r)) if ov.size else 0.0,
        "n_floaters": int(np.count_nonzero(counts < min_contacts)),
        "solid_fraction": solid,
        "porosity": 1.0 - solid,
        "r_mean_achieved": float(np.mean(r)) if n else 0.0,
        "r_min_achieved": float(np.min(r)) if n else 0.0,
        "r_max_achieved": float(np.max(r)) if n else 0.0,
        "max_wall_overlap": float(max(np.max(wov), 0.0)) if n else 0.0,
    }


# ------------------------------------------------------------------------------------------------ steps
def _place(r, width, height, rng):
    """Non-overlapping random sequential placement of disks of radius r (Numba kernel), seeded by rng."""
    n = r.size
    cell = 2.0 * float(r.max())
    ncx = max(1, int(width / cell))
    ncy = max(1, int(height / cell))
    cell = max(width / ncx, height / ncy)
    x = np.zeros(n)
    y = np.zeros(n)
    head = np.full(ncx * ncy, -1, np.int64)
    nxt = np.full(n, -1, np.int64)
    k = 0
    drawn = 0
    while k < n:
        batch = max(2 * (n - k), 64)
        u = rng.random(batch)
        v = rng.random(batch)
        k, _ = pk.place_sequential(r, width, height, u, v, k, 0, x, y, head, nxt, cell, ncx, ncy)
        drawn += batch
        if drawn > 2000 * n + 10000:
            raise ConfigError(f"could not place {n} particles without overlap in {width} m x {height} m "
                              f"(placed {k}); lower solid_fraction or placement_radius_factor")
    return x, y


class _Relaxer:
    """Frictionless relaxation of the packing among fixed walls (dedicated kernel, see
    :func:`dem.packing_kernels.relax_chunk`): normal springs only, no rotation, local damping.

    The generic :class:`dem.solver.explicit.Simulation` would do the same with mu = 0 but also integrates
    rotations, shear springs and bond logic that are all zero here; this kernel does about half the work
    per step. Holds views of the particle arrays x, y, r (edited in place)."""

    def __init__(self, x, y, r, width, height, params):
        self.x, self.y, self.r = x, y, r
        self.width, self.height = width, height
        self.kn = params["e_cmod"] * params["thickness"]  # eq 3.5 prefactor; walls take the same kn
        self.alpha = params["alpha"]
        self.rho_t = params["rho"] * params["thickness"]
        self.skin = params["verlet_skin"] * params["r_mean"]
        self.vx = np.zeros_like(x)
        self.vy = np.zeros_like(x)
        self.force = np.zeros((x.size, 2))
        self.steps = 0
        self.rebuild()

    def rebuild(self):
        """New Verlet list (pairs with gap <= skin), stiffnesses, masses and time step."""
        self.ci, self.cj = detection.candidate_pairs(self.x, self.y, self.r, self.skin)
        self.kpair = pk.pair_stiffness(self.r, self.ci, self.cj, self.kn)
        self.mass = self.rho_t * np.pi * self.r**2
        self.dt = pk.time_step(self.mass, self.ci, self.cj, self.kpair, self.kn, 0.8)
        self.x_ref = self.x.copy()
        self.y_ref = self.y.copy()

    def scaled(self, factor):
        """All radii were just multiplied by ``factor``. A shrink keeps the Verlet list valid (gaps only
        open) and eq 3.5 stiffnesses unchanged; masses scale by factor^2 and the time step by factor.
        A growth rebuilds."""
        if factor > 1.0:
            self.rebuild()
        else:
            self.mass *= factor * factor
            self.dt *= factor

    def overlap_ratio(self):
        """h_r (eq 3.6) from the Verlet list; equal to :func:`overlap_ratio` while the list is valid."""
        ov = pk.pair_overlaps(self.x, self.y, self.r, self.ci, self.cj)
        ov = ov[ov > 0.0]
        return float(np.mean(ov) / np.mean(self.r)) if ov.size else 0.0

    def relax(self, ratio, min_steps, max_steps, check_every=25):
        """Step until the mean unbalanced force over the mean contact force < ratio (after at least
        min_steps) or max_steps; returns the number of steps."""
        done = 0
        half_skin2 = (0.5 * self.skin) ** 2
        while done < max_steps:
            want = min(check_every, max_steps - done)
            k, moved, s_unb, s_fc, n_act = pk.relax_chunk(
                want, self.dt, self.alpha, self.x, self.y, self.vx, self.vy, self.r, self.mass,
                self.ci, self.cj, self.kpair, self.kn, self.width, self.height, self.x_ref, self.y_ref,
                half_skin2, self.force)
            done += k
            if moved:
                self.rebuild()
                continue
            unbalanced = (s_unb / self.x.size) / (s_fc / n_act) if s_fc > 0.0 else 0.0
            if done >= min_steps and unbalanced < ratio:
                break
        self.steps += done
        return done

    def stop(self):
        self.vx[:] = 0.0
        self.vy[:] = 0.0


class _Progress:
    def __init__(self, progress):
        from dem.progress import terminal_bar

        self.bar = terminal_bar(None, "packing", enabled=progress)

    def update(self, text):
        if self.bar is not None:
            self.bar.set_postfix_str(text, refresh=False)
            self.bar.update(1)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def _eliminate_floaters(x, y, r, width, height, params, delta_target, r_cap):
    """One pass over the floaters in index order (others frozen). Returns (fixed, removed mask)."""
    min_c = params["min_contacts"]
    use_walls = params["count_wall_contacts"]
    counts, _, _ = contact_counts(x, y, r, width, height, use_walls)
    floaters = np.nonzero(counts < min_c)[0]
    removed = np.zeros(x.size, bool)
    if floaters.size == 0:
        return 0, removed
    search = 2.0 * r_cap
    ci, cj = detection.candidate_pairs(x, y, r, search)
    kn = params["e_cmod"] * params["thickness"]
    fixed = 0
    nbr_i = np.concatenate([ci, cj])
    nbr_j = np.concatenate([cj, ci])
    order = np.argsort(nbr_i, kind="stable")
    nbr_i, nbr_j = nbr_i[order], nbr_j[order]
    start = np.searchsorted(nbr_i, np.arange(x.size + 1))
    for i in floaters:
        nb = nbr_j[start[i]:start[i + 1]]
        nb = nb[~removed[nb]]
        # recount: an earlier floater may have grown into this one
        cnt = pk_count(i, x, y, r, nb, width, height, use_walls)
        if cnt >= min_c:
            continue
        mass = params["rho"] * math.pi * r[i] ** 2 * params["thickness"]
        for growth in (params["floater_growth"], 0.1 * params["floater_growth"],
                       0.01 * params["floater_growth"]):
            code = pk.eliminate_floater(int(i), x, y, r, nb, width, height, use_walls, kn, kn, mass,
                                        params["alpha"], delta_target, growth, r_cap, min_c, 100000,
                                        0.5 * search)
            if code not in (3, 4):  # 3, 4: shrinking failed; retry with a finer growth step
                break
        if code == 0:
            fixed += 1
        else:
            removed[i] = True
    return fixed, removed


def pk_count(i, x, y, r, nb, width, height, use_walls):
    """Contacts of particle i with the listed neighbours (and walls if use_walls)."""
    _, _, count, _, _ = pk._floater_state(int(i), x[i], y[i], r[i], x, y, r, nb, width, height, use_walls,
                                          1.0, 1.0, 0.0)
    return count


# ------------------------------------------------------------------------------------------------ driver
def generate_packing(width, height, r_mean, seed, *, ratio=1.6, target_overlap=1e-9, eta=0.1,
                     tolerance=0.2, thickness=1.0, rho=2400.0, progress=None, **options) -> Packing:
    """Generate a seeded packing of disks in [0, width] x [0, height] (thesis Section 3.3).

    width, height, r_mean [m]; seed: int >= 0 (numpy Generator). ratio = R_max/R_min; target_overlap =
    h_r^T; eta (eq 3.7); tolerance (eq 3.8); thickness [m]; rho [kg/m^3]; progress: tqdm bar on stderr
    (None: when stderr is a terminal). Other keys: see ``DEFAULTS`` and the module docstring.
    The same seed and parameters give bit-identical arrays. Raises ConfigError for bad input.
    """
    t0 = time.perf_counter()
    params = validate_params(width, height, r_mean, seed, ratio=ratio, target_overlap=target_overlap,
                             eta=eta, tolerance=tolerance, thickness=thickness, rho=rho, **options)
    W, H = params["width"], params["height"]
    h_t, tol = params["target_overlap"], params["tolerance"]
    r_min, r_max = radius_bounds(params["r_mean"], params["ratio"])
    n = params["n_particles"] or particle_count(W, H, params["r_mean"], params["ratio"],
                                                params["solid_fraction"])
    rng = np.random.default_rng(params["seed"])
    r = rng.uniform(r_min, r_max, n) if r_max > r_min else np.full(n, r_min)
    pf = params["placement_radius_factor"]
    x, y = _place(pf * r, W, H, rng)
    # number the particles row by row (rows 4 r_mean high, by x within a row): neighbours get nearby
    # indices, so the relaxation's pair loop reads memory in order (cache locality, ~1.3x faster)
    order = np.lexsort((x, np.floor(y / (4.0 * params["r_mean"]))))
    x, y, r = x[order], y[order], r[order]
    timing = {"placement_s": time.perf_counter() - t0}
    # the placed disks fit inside the box at pf * r; expanded about their centres to r they overlap each
    # other and may cross the walls, which push them back during the first relaxation.
    relaxer = _Relaxer(x, y, r, W, H, params)
    bar = _Progress(progress)
    t1 = time.perf_counter()
    steps_total = relaxer.relax(params["initial_relax_ratio"], 0, params["initial_relax_max_steps"])
    timing["initial_relaxation_s"] = time.perf_counter() - t1
    timing["initial_relaxation_steps"] = steps_total
    timing["scaling_s"] = 0.0
    timing["floaters_s"] = 0.0
    h_initial = overlap_ratio(x, y, r)
    iterations = 0
    rounds = 0
    fixed_total = 0
    removed_total = 0
    backtracks = 0
    scale = 1.0  # product of all X_R
    history = {"h_r": [], "x_r": [], "steps": [], "timing": timing}
    while True:
        rounds += 1
        if rounds > params["max_rounds"]:
            raise ConfigError(f"packing did not converge in max_rounds = {params['max_rounds']} rounds of "
                              f"scaling and floater elimination (h_r = {h_r:.3e}, target {h_t:.3e})")
        # ---- stress control, eq 3.6-3.8
        t1 = time.perf_counter()
        it_round = 0
        step_factor = 1.0
        saved = None
        settled = False
        while True:
            h_r = relaxer.overlap_ratio()
            if (saved is not None and h_r < params["collapse_fraction"] * h_t
                    and backtracks < params["max_backtracks"]):
                # Safeguard (not in the thesis): the last shrink unjammed the assembly. Eq 3.7 would then
                # grow radii by only eta * h_r^T per iteration, far too little to jam it again, so go back
                # to the state before that shrink and take half the step.
                x[:], y[:], r[:], scale, h_r = saved
                relaxer.stop()
                relaxer.rebuild()
                step_factor *= 0.5
                backtracks += 1
                settled = False
            if abs(h_r - h_t) / h_t < tol:  # eq 3.8 (with |.|)
                if settled or params["final_relax_max_steps"] == 0:
                    break
                # the capped relaxations leave the assembly moving; settle it before accepting h_r
                steps_total += relaxer.relax(params["relax_ratio"], 0, params["final_relax_max_steps"])
                settled = True
                continue
            settled = False
            it_round += 1
            iterations += 1
            if it_round > params["max_iterations"]:
                raise ConfigError(f"stress control did not reach h_r within tolerance {tol} of "
                                  f"{h_t:.3e} in max_iterations = {params['max_iterations']} "
                                  f"(h_r = {h_r:.3e}); raise max_iterations or relax more (relax_ratio)")
            x_r = step_factor * params["eta"] * (h_t - h_r) + 1.0  # eq 3.7
            # the state before a shrink from above the target, to go back to if that shrink unjams
            saved = (x.copy(), y.copy(), r.copy(), scale, h_r) if h_r > h_t else None
            r *= x_r
            scale *= x_r
            relaxer.scaled(x_r)
            k = relaxer.relax(params["relax_ratio"], params["relax_min_steps"], params["relax_max_steps"])
            steps_total += k
            history["h_r"].append(h_r)
            history["x_r"].append(x_r)
            history["steps"].append(k)
            if step_factor < 1.0 and h_r > h_t:
                step_factor = min(1.0, 2.0 * step_factor)
            bar.update(f"h_r={h_r:.2e}")
        # ---- floater elimination, 3.3.2 (others frozen; positions and radii edited in place)
        t2 = time.perf_counter()
        timing["scaling_s"] += t2 - t1
        relaxer.stop()
        r_cap = params["floater_max_radius_factor"] * r_max * scale
        min_c = params["min_contacts"]
        _, _, ov = contact_pairs(x, y, r)
        delta_target = float(np.mean(ov)) if ov.size else h_t * float(np.mean(r))
        for _ in range(100):
            fixed, removed = _eliminate_floaters(x, y, r, W, H, params, delta_target, r_cap)
            fixed_total += fixed
            if removed.any():
                removed_total += int(removed.sum())
                if removed_total > params["max_removed_fraction"] * n:
                    raise ConfigError(
                        f"floater elimination would remove {removed_total} of {n} particles (more than "
                        f"max_removed_fraction = {params['max_removed_fraction']:g}): floaters cannot "
                        f"reach min_contacts = {min_c} contacts within the radius cap "
                        f"{r_cap:.4g} m (count_wall_contacts = {params['count_wall_contacts']}); count "
                        f"wall contacts, lower min_contacts or raise floater_max_radius_factor")
                keep = ~removed
                x, y, r = x[keep].copy(), y[keep].copy(), r[keep].copy()
                relaxer = _Relaxer(x, y, r, W, H, params)
            if fixed == 0 and not removed.any():
                break
        relaxer.rebuild()
        timing["floaters_s"] += time.perf_counter() - t2
        h_r = overlap_ratio(x, y, r)
        bar.update(f"floaters fixed {fixed_total}, h_r={h_r:.2e}")
        if abs(h_r - h_t) / h_t < tol:
            break
    bar.close()
    stats = packing_statistics(x, y, r, W, H, thickness=params["thickness"],
                               count_wall_contacts=params["count_wall_contacts"],
                               min_contacts=params["min_contacts"])
    stats.update({
        "seed": params["seed"],
        "initial_overlap_ratio": h_initial,
        "radius_scale": scale,
        "r_min_bound": r_min * scale,
        "r_max_bound": r_max * scale,
        "iterations": iterations,
        "rounds": rounds,
        "relaxation_steps": int(steps_total),
        "n_backtracks": backtracks,
        "n_floaters_fixed": fixed_total,
        "n_removed": removed_total,
        "wall_time_s": time.perf_counter() - t0,
    })
    particles = Particles(x.copy(), y.copy(), r.copy(), params["thickness"], params["rho"])
    return Packing(particles, W, H, params, stats, history)


# ------------------------------------------------------------------------------------------------ files
_NON_DETERMINISTIC = ("wall_time_s",)
_STAT_KEYS = ("n_particles", "n_contacts", "n_wall_contacts", "mean_coordination", "overlap_ratio",
              "max_overlap_ratio", "n_floaters", "solid_fraction", "porosity", "r_mean_achieved",
              "r_min_achieved", "r_max_achieved", "max_wall_overlap", "seed", "initial_overlap_ratio",
              "radius_scale", "r_min_bound", "r_max_bound", "iterations", "rounds", "relaxation_steps",
              "n_backtracks", "n_floaters_fixed", "n_removed")


def save_packing(packing: Packing, path, config=None, command=None):
    """Write x, y, r [m] and, as attributes, every parameter, every stat (except wall time, so that the
    file is bit-identical for the same seed) and provenance, atomically (dem.io.write_h5)."""
    from dem.io import write_h5
    from dem.provenance import provenance

    params = packing.params
    attrs = {"title": "DEM packing (thesis Section 3.3)", "width": float(packing.width),
             "height": float(packing.height)}
    for k, v in params.items():
        attrs[k] = v
    attrs["params_json"] = json.dumps(params, sort_keys=True)
    for k, v in packing.stats.items():
        if k not in _NON_DETERMINISTIC:
            attrs[k] = v
    attrs.update(provenance(config if config is not None else params, params.get("seed"), command))
    p = packing.particles
    write_h5(path, {"x": p.x, "y": p.y, "r": p.r}, attrs, units={"x": "m", "y": "m", "r": "m"})


def load_packing(path) -> Packing:
    """Read a packing written by :func:`save_packing`."""
    from dem.io import read_h5

    try:
        arrays, attrs = read_h5(path)
    except (OSError, KeyError) as e:
        raise ConfigError(f"packing file {str(path)!r} cannot be read as HDF5: {e}") from None
    for k in ("x", "y", "r"):
        if k not in arrays:
            raise ConfigError(f"packing file {str(path)!r} has no dataset {k!r}")
    params = json.loads(attrs["params_json"]) if "params_json" in attrs else {}
    width = float(attrs.get("width", params.get("width", np.nan)))
    height = float(attrs.get("height", params.get("height", np.nan)))
    stat_keys = set(_STAT_KEYS)
    stats = {k: (v.item() if isinstance(v, np.generic) else v) for k, v in attrs.items() if k in stat_keys}
    particles = Particles(arrays["x"], arrays["y"], arrays["r"], float(params.get("thickness", 1.0)),
                          float(params.get("rho", 2400.0)))
    return Packing(particles, width, height, params, stats)
