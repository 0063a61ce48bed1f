"""Cyclic 4-point-bending fatigue test with the L2R contact law (thesis Sections 5.5, 5.6, 5.7).

The beam (:mod:`dem.specimens.beam`) is bonded (eq 3.5: kn from E_cmod, ks = kn / k_ratio, unbreakable
bonds: the only degradation is the L2R damage), the driven supports are moved by the amplitude delta_v
(eq 5.15, sign ``direction``) and the damage is integrated by :func:`dem.solver.fatigue_cycles.run_fatigue` at the
imposed amplitude (static-loading hypothesis, Section 5.3.2.3).

Backends:

* ``implicit`` (default): :class:`dem.solver.fatigue_cycles.ImplicitProblem`, one sparse linear solve per damage step.
* ``explicit`` (cross-check only): the explicit engine with every contact a BOND of stiffness
  (1 - D) kn, (1 - D) ks and infinite strength, brought to equilibrium with
  :meth:`dem.solver.explicit.Simulation.run_until_equilibrium` after every damage step (the thesis's way,
  thousands of explicit steps per damage step). The accumulated shear force is rescaled with the stiffness
  (the damaged force is secant, eq 5.12).
"""
from __future__ import annotations

import math

import numpy as np

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.solver.fatigue_cycles import FatigueParams, ImplicitProblem, run_fatigue
from dem.specimens.beam import DRIVEN, SUPPORT_NAMES, delta_v_from_strain, four_point_bending_layout

BACKENDS = ("implicit", "explicit")
#: implicit solver settings of the fatigue runs: a looser CG tolerance than the solver's default (F/F0
#: unchanged to 1e-4 on the thesis-scale beam) and a refactorisation once CG needs more than 8 iterations
#: (on that beam a factorisation costs tens of preconditioned iterations).
SOLVER_OPTIONS = {"cg_rtol": 1e-10, "refactor_iters": 8}


def bonded_contacts(particles, e_cmod, k_ratio, bond_gap=None):
    """Unbreakable bonds (eq 3.5) between touching particles."""
    if not (math.isfinite(e_cmod) and e_cmod > 0):
        raise ConfigError(f"e_cmod = {e_cmod!r} Pa; it must be > 0")
    if not (math.isfinite(k_ratio) and k_ratio > 0):
        raise ConfigError(f"k_ratio = {k_ratio!r}; kn/ks must be > 0")
    return make_bonds(particles, e_cmod, k_ratio, fn_max=np.inf, fs_max=np.inf, bond_gap=bond_gap)


def prune_loose(particles, e_cmod, k_ratio, bond_gap=None):
    """Drop particles that a bonded specimen cannot hold, repeated until none is left: fewer than 2 bonds
    (a disk with one bond has a zero-energy mode, rotation with sliding about the bond), outside the
    largest bonded cluster, or in a thread of 3 or more consecutive 2-bond disks (a bond holds the relative
    displacement of its contact point, a pin joint: k such disks have 3k degrees of freedom against the
    2(k + 1) of their k + 1 bonds, a mechanism for k >= 3; a straight thread of 2 is one too, left to the
    solver's singularity check, which names it). *Choice*: the packing generator counts wall contacts
    (Section 3.3.2), so a few disks of a packing touch only one or two other disks; in a bonded specimen
    without walls they would make K singular. Returns (particles, contacts, n_removed)."""
    from dem.state import Particles

    p = particles
    removed = 0
    while True:
        c = bonded_contacts(p, e_cmod, k_ratio, bond_gap)
        keep = holdable(p.n, c.i, c.j)
        if keep.all():
            return p, c, removed
        removed += int((~keep).sum())
        p = Particles(p.x[keep], p.y[keep], p.r[keep], p.thickness, p.rho)


#: a thread of this many consecutive 2-bond disks is a mechanism (:func:`prune_loose`)
THREAD_MECHANISM = 3


def holdable(n, i, j):
    """Mask [n] of the particles :func:`prune_loose` keeps in one pass, for bonds (i, j): at least 2 bonds,
    in the largest bonded cluster, not in a thread of ``THREAD_MECHANISM`` or more 2-bond disks (the
    connected components of the bonds joining two 2-bond disks)."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    deg = np.bincount(i, minlength=n) + np.bincount(j, minlength=n)
    g = sp.coo_matrix((np.ones(i.size), (i, j)), shape=(n, n))
    _, label = connected_components(g, directed=False)
    keep = (deg >= 2) & (label == np.argmax(np.bincount(label)))
    two = deg == 2
    inner = two[i] & two[j]
    t = sp.coo_matrix((np.ones(int(inner.sum())), (i[inner], j[inner])), shape=(n, n))
    _, thread = connected_components(t, directed=False)
    size = np.bincount(thread[two], minlength=thread.max() + 1)
    keep &= ~(two & (size[thread] >= THREAD_MECHANISM))
    return keep


class ExplicitProblem:
    """The same linear problem on the explicit engine (module docstring); for cross-checks on small specimens.

    prescribed: {group: (ux or None, uy or None)} [m]; measure(sim) -> force [N]; equilibrium_ratio: stop
    criterion of every re-equilibration.
    """

    def __init__(self, particles, contacts, groups, prescribed, measure, active, *, e_cmod,
                 equilibrium_ratio=1e-7, ramp_steps=2000, max_steps=2_000_000):
        from dem.solver.explicit import ContactMaterial, Simulation

        self.p = particles.copy()
        self.c0 = contacts
        self.kn = contacts.kn.copy()
        self.ks = contacts.ks.copy()
        self.m = contacts.m
        self.r_i = particles.r[contacts.i]
        self.r_j = particles.r[contacts.j]
        self.active = np.asarray(active, bool)
        self.measure = measure
        self.ratio = float(equilibrium_ratio)
        self.max_steps = int(max_steps)
        c = type(contacts)(**{k: getattr(contacts, k).copy() for k in contacts.FIELDS})
        # contacts that detection creates between unbonded neighbours (closing gaps in the compressed
        # zone) get a negligible stiffness: the implicit model has none, and the check compares integrators
        self.sim = Simulation(self.p, c, materials=ContactMaterial(1e-9 * e_cmod, 1.0), progress=False,
                              record_every=0)
        for name, idx in groups.items():
            self.sim.add_group(name, idx)
        dt = self.sim.dt
        for name, (ux, uy) in prescribed.items():
            self.sim.set_velocity(name, vx=None if ux is None else ux / (ramp_steps * dt),
                                  vy=None if uy is None else uy / (ramp_steps * dt))
        self.sim.run(ramp_steps)
        for name, (ux, uy) in prescribed.items():
            self.sim.set_velocity(name, vx=None if ux is None else 0.0, vy=None if uy is None else 0.0)
        self.scale = np.ones(self.m)
        self.steps = 0

    def _bond_index(self):
        """Positions of the specimen's bonds in the engine's contact list (detection adds frictional
        contacts between unbonded neighbours and re-sorts the list on every rebuild)."""
        c = self.sim.c
        n = self.p.n
        keys = c.i * n + c.j
        want = self.c0.i * n + self.c0.j
        pos = np.searchsorted(keys, want)
        if not (np.all(pos < keys.size) and np.array_equal(keys[np.minimum(pos, keys.size - 1)], want)):
            raise RuntimeError("explicit cross-check: a bond of the specimen is missing from the engine")
        return pos

    def solve(self, scale):
        c = self.sim.c
        k = self._bond_index()
        old = self.scale
        c.kn[k] = scale * self.kn
        c.ks[k] = scale * self.ks
        c.fs[k] *= scale / old          # secant shear force: fs = s ks delta_s
        self.scale = np.array(scale, dtype=np.float64)
        self.steps += self.sim.run_until_equilibrium(self.ratio, max_steps=self.max_steps)
        c = self.sim.c
        k = self._bond_index()
        dn = c.fn[k] / c.kn[k]
        ds = c.fs[k] / c.ks[k]
        return dn, ds, float(self.measure(self.sim)), np.abs(c.fn[k]) + np.abs(c.fs[k])


def support_force(sol):
    """F_v [N]: the force per driven support (mean of support2 and support3), minus the contact force on the
    group; ``sol`` is an implicit solution or the explicit simulation (both have ``reaction(name)``)."""
    return -0.5 * (sol.reaction("support2")[1] + sol.reaction("support3")[1])


def implicit_4pb_problem(particles, contacts, layout, delta_v, active, method="auto"):
    """The implicit 4PB problem on a built beam (shared by the fatigue and the fiber campaigns): the
    supports of ``layout`` (:func:`dem.specimens.beam.four_point_bending_layout`) held (outer) or moved by
    ``delta_v`` [m] (driven) vertically, the pin held in x, the fatigue campaign's solver settings;
    ``active``: per-contact damage switch. Returns a :class:`dem.solver.fatigue_cycles.ImplicitProblem`."""
    from dem.solver.implicit import QuasiStaticSolver

    s = QuasiStaticSolver(particles, contacts, **SOLVER_OPTIONS)
    for name in SUPPORT_NAMES:
        s.add_group(name, layout[name])
        s.prescribe(name, uy=float(delta_v) if name in DRIVEN else 0.0)
    s.add_group("pin", [layout["pin"]])
    s.prescribe("pin", ux=0.0)
    return ImplicitProblem(s, support_force, active, method=method)


def setup_4pb(particles, *, e_cmod, k_ratio, eps_max=150e-6, direction=1.0, backend="implicit",
              bond_gap=None, layout=None, equilibrium_ratio=1e-7):
    """Build the fatigue problem of one 4PB beam. layout: keyword arguments of
    :func:`dem.specimens.beam.four_point_bending_layout` (lengths [m]). Returns (problem, info dict)."""
    if backend not in BACKENDS:
        raise ConfigError(f"backend = {backend!r}; allowed: {', '.join(BACKENDS)}")
    if not (math.isfinite(eps_max) and eps_max > 0):
        raise ConfigError(f"eps_max = {eps_max!r}; it must be > 0 (a strain, e.g. 150e-6)")
    if direction not in (1, -1, 1.0, -1.0):
        raise ConfigError(f"direction = {direction!r}; allowed: +1 (delta_v > 0), -1")
    layout = dict(layout or {})
    particles, c, n_removed = prune_loose(particles, e_cmod, k_ratio, bond_gap)
    lay = four_point_bending_layout(particles, c, **layout)
    length = layout.get("length", 0.63)
    height = layout.get("height", 0.1)
    span = layout.get("span", 0.2)
    dv = float(direction) * delta_v_from_strain(eps_max, span, height)
    info = {"delta_v": dv, "eps_max": eps_max, "support_counts": lay["counts"], "n_particles": particles.n,
            "n_removed": n_removed, "particles": particles,
            "n_contacts": c.m, "n_damage_free": int((~lay["active"]).sum()), "layout": lay,
            "contacts": c, "length": length, "height": height, "span": span}
    if backend == "implicit":
        return implicit_4pb_problem(particles, c, lay, dv, lay["active"]), info
    groups = {name: lay[name] for name in SUPPORT_NAMES}
    groups["pin"] = np.array([lay["pin"]])
    prescribed = {name: (None, dv if name in DRIVEN else 0.0) for name in SUPPORT_NAMES}
    prescribed["pin"] = (0.0, None)

    problem = ExplicitProblem(particles, c, groups, prescribed, support_force, lay["active"], e_cmod=e_cmod,
                              equilibrium_ratio=equilibrium_ratio)
    return problem, info


def run_4pb(particles, params: FatigueParams, **kw):
    """Set up (:func:`setup_4pb`) and integrate one 4PB fatigue test; returns (FatigueResult, info)."""
    params.validate()
    problem, info = setup_4pb(particles, **kw)
    res = run_fatigue(problem, params)
    return res, info
