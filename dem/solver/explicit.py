"""Explicit DEM solver (thesis Appendix A, PFC's cycle): orchestration in plain Python around the kernels.

A :class:`Simulation` owns the particles, the contact list (a Verlet list: every pair closer than a skin
plus every persistent contact), the walls and the boundary groups. ``run(n_steps)`` and
``run_until_equilibrium(ratio)`` advance it; group reactions and displacements are recorded every
``record_every`` steps in ``history``; bond breaks are appended to ``breaks``.

Divergence is caught, not written: after every chunk the state is checked for non-finite values and for
kinetic energy beyond what the run can have received (initial energy plus boundary work); either raises
:class:`~dem.errors.DivergenceError` with the time step and its ratio to the critical one.
"""
from __future__ import annotations

import math
import operator
import sys
from dataclasses import dataclass, field

import numpy as np

from dem import detection
from dem.errors import ConfigError, DivergenceError
from dem.laws import BOND, BREAK_SHEAR, BREAK_TENSION, LINEAR
from dem.progress import terminal_bar
from dem.solver import energy as _energy
from dem.solver import kernels
from dem.solver.kernels import FREE, VELOCITY
from dem.state import Contacts, Particles, Walls


@dataclass
class ContactMaterial:
    """Parameters given to contacts that detection creates (law (a)), per material id.

    e_cmod [Pa] and k_ratio [-] set kn, ks through eq 3.5; mu [-] is the Coulomb friction coefficient.
    """

    e_cmod: float
    k_ratio: float = 1.0
    mu: float = 0.5

    def __post_init__(self):
        if not self.e_cmod > 0:
            raise ValueError(f"e_cmod must be > 0 Pa, got {self.e_cmod!r}")
        if not self.k_ratio > 0:
            raise ValueError(f"k_ratio = kn/ks must be > 0, got {self.k_ratio!r}")
        if not self.mu >= 0:
            raise ValueError(f"mu must be >= 0, got {self.mu!r}")


@dataclass
class Group:
    """A named set of particles that the boundary conditions act on and whose reaction is recorded."""

    name: str
    index: np.ndarray
    x0: np.ndarray = field(default=None, repr=False)
    y0: np.ndarray = field(default=None, repr=False)


#: the arrays of a Contacts in the order of Contacts.FIELDS (one C call: a generator of getattr costs ~50 x more)
_CONTACT_ARRAYS = operator.attrgetter(*Contacts.FIELDS)


def _progress(total, enabled, desc):
    return terminal_bar(total, desc, unit="step", enabled=bool(enabled))


class Simulation:
    """Explicit 2D DEM model.

    Parameters
    ----------
    particles, contacts, walls: the state (contacts default to none; detection adds law (a) contacts).
    materials: ContactMaterial per material id (a single one is allowed), for detected contacts; a pair of
        particles with different materials takes the larger id (the interface material).
    alpha: local damping factor (thesis: 0.7). beta_visc: critical ratio of contact dashpots (0 = none).
    dt: time step [s]; None computes ``dt_safety * dt_crit`` (see :meth:`critical_time_step`).
    skin: Verlet skin [m] (default: 0.1 * mean radius).
    ke_runaway_factor: kinetic energy above this factor times the energy budget stops the run.
    check_every: steps between two calls of a run's ``stop`` callback (and of the divergence checks);
    divergence_every: the divergence checks (non-finite state, runaway kinetic energy: O(n) NumPy work)
        run at most this often [steps] when ``check_every`` is smaller (a servo asking every step), and
        always before ``stop`` ends a run, at every neighbour-list rebuild and at the end of a run.
    progress: show a tqdm bar on stderr (None: only when stderr is a terminal).

    ``chunk_kernel`` (attribute, None by default): a function of the argument tuple of
    :func:`dem.solver.kernels.run_chunk` that runs a chunk in its place and returns (steps done, rebuild)
    as it does: the same steps plus per-step work of its own compiled in the loop (the WST's plate servo,
    :func:`dem.experiments.wst_cohesive.run_cohesive`), which a ``stop`` callback would otherwise do in
    Python after every one-step chunk.
    """

    def __init__(self, particles: Particles, contacts: Contacts | None = None, walls: Walls | None = None,
                 *, materials=None, alpha=0.7, beta_visc=0.0, dt=None, dt_safety=0.8, skin=None,
                 record_every=100, check_every=100, divergence_every=100, ke_runaway_factor=10.0,
                 progress=None):
        if not 0.0 <= alpha < 1.0:
            raise ConfigError(f"alpha = {alpha!r}; allowed: 0 <= alpha < 1 (local damping)")
        if not beta_visc >= 0.0:
            raise ConfigError(f"beta_visc = {beta_visc!r}; allowed: >= 0 (critical damping ratio of the contact "
                              "dashpots)")
        if not 0.0 < dt_safety <= 1.0:
            raise ValueError(f"dt_safety must be in (0, 1], got {dt_safety!r}")
        if dt is not None and not dt > 0:
            raise ValueError(f"dt must be > 0 s, got {dt!r}")
        self.p = particles
        self.c = contacts if contacts is not None else Contacts.empty()
        self.walls = walls if walls is not None else Walls()
        if materials is None:
            materials = [ContactMaterial(e_cmod=1e9)]
        elif isinstance(materials, ContactMaterial):
            materials = [materials]
        self.materials = list(materials)
        self.alpha = float(alpha)
        self.beta_visc = float(beta_visc)
        self.dt_safety = float(dt_safety)
        self._dt_user = dt
        self.skin = float(skin) if skin is not None else 0.1 * float(np.mean(particles.r))
        self.record_every = int(record_every)
        self.check_every = int(check_every)
        if int(divergence_every) < 1:
            raise ValueError(f"divergence_every must be an integer >= 1, got {divergence_every!r}")
        self.divergence_every = int(divergence_every)
        self.ke_runaway_factor = float(ke_runaway_factor)
        self.progress = sys.stderr.isatty() if progress is None else bool(progress)
        n = particles.n
        self.force = np.zeros((n, 3))
        self.f_ext = np.zeros((n, 3))
        self.dof_mode = np.zeros((n, 3), np.int8)
        self.dof_value = np.zeros((n, 3))
        self.wall_force = np.zeros((self.walls.n, 2))
        self.energy = np.zeros(kernels.N_ENERGY)  # the solver's energy accounts [J] (kernels.E_*)
        self.step = 0
        self.time = 0.0
        self.groups: dict[str, Group] = {}
        self.history: dict[str, list] = {"step": [], "time": []}
        self.breaks = {"contact_i": [], "contact_j": [], "step": [], "mode": [], "x": [], "y": []}
        self.n_rebuilds = 0
        self._rebuild_due = False  # set by each chunk: the kernel asks for a neighbour-list rebuild
        self.chunk_kernel = None  # None: kernels.run_chunk (class docstring)
        self._x_ref = np.zeros(n)
        self._y_ref = np.zeros(n)
        self.rebuild()

    # ------------------------------------------------------------------ contacts
    def new_contacts(self, ci, cj) -> Contacts:
        """Law (a) contacts for the given pairs, with kn, ks from eq 3.5 and the pair's material."""
        p = self.p
        mat = np.maximum(p.material[ci], p.material[cj]).astype(np.int16)
        if mat.size and mat.max() >= len(self.materials):
            raise ValueError(f"particle material id {int(mat.max())} has no ContactMaterial "
                             f"({len(self.materials)} given)")
        e = np.array([m.e_cmod for m in self.materials])[mat]
        kr = np.array([m.k_ratio for m in self.materials])[mat]
        mu = np.array([m.mu for m in self.materials])[mat]
        ri, rj = p.r[ci], p.r[cj]
        kn = e * p.thickness * 2.0 * np.minimum(ri, rj) / (ri + rj)
        return Contacts(ci, cj, LINEAR, kn, kn / kr, mu=mu, material=mat)

    def rebuild(self):
        """Rebuild the Verlet list, keeping the history of pairs already in it and every persistent contact."""
        p = self.p
        n = p.n
        ci, cj = detection.candidate_pairs(p.x, p.y, p.r, self.skin)
        old = self.c
        old_keys = old.keys(n)
        new_keys = ci * np.int64(n) + cj
        if old.m:
            order = np.argsort(old_keys, kind="stable")
            pos = np.searchsorted(old_keys[order], new_keys)
            pos = np.minimum(pos, old.m - 1)
            found = old_keys[order][pos] == new_keys
            kept_idx = order[pos[found]]
            fresh = self.new_contacts(ci[~found], cj[~found])
            in_new = np.zeros(old.m, bool)
            in_new[kept_idx] = True
            stay = np.nonzero(old.persistent & ~in_new)[0]
            merged = Contacts.concat([old.take(kept_idx), fresh, old.take(stay)])
        else:
            merged = self.new_contacts(ci, cj)
        order = np.argsort(merged.keys(n), kind="stable")
        self.c = merged.take(order)
        self._x_ref = p.x.copy()
        self._y_ref = p.y.copy()
        self.n_rebuilds += 1
        self._dt = None

    def add_contacts(self, contacts: Contacts):
        """Add contacts that detection does not create (bonds, bars); they must be persistent."""
        if contacts.m and np.any(contacts.law == LINEAR):
            raise ValueError("added contacts must be persistent (law != LINEAR)")
        n = self.p.n
        keys = contacts.keys(n)
        drop = np.isin(self.c.keys(n), keys) & ~self.c.persistent
        merged = Contacts.concat([self.c.take(np.nonzero(~drop)[0]), contacts])
        self.c = merged.take(np.argsort(merged.keys(n), kind="stable"))
        self._dt = None

    # ------------------------------------------------------------------ time step
    def critical_time_step(self) -> float:
        """min over particles of sqrt(m / sum(kn + ks)) and sqrt(I / sum(ks r^2)) [s] (thesis A.3, PFC)."""
        p, c = self.p, self.c
        kt, kr = kernels.stiffness_per_particle(p.n, c.i, c.j, c.law, c.kn, c.ks, p.r,
                                                self.walls.nx, self.walls.kn)
        m, inertia = p.mass, p.inertia
        with np.errstate(divide="ignore"):
            t1 = np.where(kt > 0, np.sqrt(m / np.where(kt > 0, kt, 1.0)), np.inf)
            t2 = np.where(kr > 0, np.sqrt(inertia / np.where(kr > 0, kr, 1.0)), np.inf)
        t = float(min(t1.min(initial=np.inf), t2.min(initial=np.inf)))
        if not np.isfinite(t):  # no contact at all: any step is stable; take the free-particle scale
            kmax = max([mat.e_cmod for mat in self.materials]) * p.thickness
            t = float(np.sqrt(m.min() / kmax))
        return t

    @property
    def dt(self) -> float:
        if self._dt_user is not None:
            return float(self._dt_user)
        if self._dt is None:
            self._dt = self.dt_safety * self.critical_time_step()
        return self._dt

    @dt.setter
    def dt(self, value):
        if value is not None and not value > 0:
            raise ValueError(f"dt must be > 0 s, got {value!r}")
        self._dt_user = value

    # ------------------------------------------------------------------ boundary groups
    def add_group(self, name: str, index) -> Group:
        index = np.unique(np.asarray(index, dtype=np.int64))
        if index.size == 0:
            raise ValueError(f"group {name!r} holds no particle")
        if index.min() < 0 or index.max() >= self.p.n:
            raise ValueError(f"group {name!r}: particle index out of range [0, {self.p.n})")
        g = Group(name, index, self.p.x[index].copy(), self.p.y[index].copy())
        self.groups[name] = g
        for key in ("fx", "fy", "moment", "ux", "uy"):
            self.history[f"{name}.{key}"] = [np.nan] * len(self.history["step"])
        return g

    def _group(self, name) -> Group:
        try:
            return self.groups[name]
        except KeyError:
            raise KeyError(f"no boundary group {name!r}; groups: {sorted(self.groups)}") from None

    def fix(self, name, x=True, y=True, rotation=True):
        """Hold the chosen degrees of freedom of a group at zero velocity."""
        self.set_velocity(name, vx=0.0 if x else None, vy=0.0 if y else None,
                          omega=0.0 if rotation else None)

    def set_velocity(self, name, vx=None, vy=None, omega=None):
        """Drive components at a prescribed velocity [m/s, rad/s]; None leaves a component as it is."""
        idx = self._group(name).index
        for c, v in enumerate((vx, vy, omega)):
            if v is not None:  # one compiled pass (a servo sets velocities at every step)
                kernels.set_dof(idx, c, VELOCITY, float(v), self.dof_mode, self.dof_value,
                                (self.p.vx, self.p.vy, self.p.omega)[c])

    def set_force(self, name, fx=None, fy=None, moment=None):
        """Load a group by a total force [N] (moment [N m]), shared equally by its particles; frees the
        loaded components."""
        idx = self._group(name).index
        for c, f in enumerate((fx, fy, moment)):
            if f is not None:
                self.dof_mode[idx, c] = FREE
                self.f_ext[idx, c] = float(f) / idx.size

    def release(self, name, x=True, y=True, rotation=True):
        idx = self._group(name).index
        for c, on in enumerate((x, y, rotation)):
            if on:
                self.dof_mode[idx, c] = FREE
                self.f_ext[idx, c] = 0.0

    def reaction(self, name):
        """Total contact + wall force and moment on the group (fx, fy, moment) [N, N m], last step."""
        fx, fy, mz = kernels.group_sum(self.force, self._group(name).index)
        return float(fx), float(fy), float(mz)

    def displacement(self, name):
        """Mean displacement of the group since it was defined (ux, uy) [m]."""
        g = self._group(name)
        return float(np.mean(self.p.x[g.index] - g.x0)), float(np.mean(self.p.y[g.index] - g.y0))

    def record(self):
        self.history["step"].append(self.step)
        self.history["time"].append(self.time)
        for name in self.groups:
            fx, fy, mz = self.reaction(name)
            ux, uy = self.displacement(name)
            for key, v in (("fx", fx), ("fy", fy), ("moment", mz), ("ux", ux), ("uy", uy)):
                self.history[f"{name}.{key}"].append(v)

    # ------------------------------------------------------------------ diagnostics
    def kinetic_energy(self) -> float:
        p = self.p
        return float(0.5 * np.sum(p.mass * (p.vx**2 + p.vy**2)) + 0.5 * np.sum(p.inertia * p.omega**2))

    def strain_energy(self) -> float:
        """Energy in the contact springs from the forces of the last step [J]."""
        c = self.c
        return float(kernels.strain_energy(c.law, c.kn, c.ks, c.fn, c.fs, c.damage))

    def potential_energy(self) -> float:
        """Elastic energy of the current configuration (contacts and walls), from the geometry [J]."""
        p, c, w = self.p, self.c, self.walls
        return float(_energy.potential_energy(p.x, p.y, p.r, c.i, c.j, c.law, c.kn, c.ks, c.fs, c.param,
                                              w.nx, w.ny, w.offset, w.kn))

    def unbalanced_force_ratio(self) -> float:
        """Mean unbalanced force on free particles over mean contact force (PFC's equilibrium ratio)."""
        f = self.force[:, :2] + self.f_ext[:, :2]
        free = np.any(self.dof_mode[:, :2] == FREE, axis=1)
        if not free.any():
            return 0.0
        fu = np.where(self.dof_mode[:, :2] == FREE, f, 0.0)[free]
        unbalanced = float(np.mean(np.hypot(fu[:, 0], fu[:, 1])))
        fmag = np.hypot(self.c.fn, self.c.fs)
        active = fmag > 0
        if not active.any():
            return 0.0 if unbalanced == 0.0 else np.inf
        return unbalanced / float(np.mean(fmag[active]))

    def coordination_number(self, bonded_only=False) -> float:
        c = self.c
        if bonded_only:
            k = int(np.count_nonzero(c.law == BOND))
        else:
            k = int(np.count_nonzero((c.law != LINEAR) | (c.fn < 0)))
        return 2.0 * k / self.p.n if self.p.n else 0.0

    def _dt_message(self):
        crit = self.critical_time_step()
        return (f"time step dt = {self.dt:.3e} s is {self.dt / crit:.3g} times the critical time step "
                f"{crit:.3e} s (sqrt(m/k) over the contacts); use dt <= {crit:.3e} s or leave dt unset")

    def _check(self, budget):
        p = self.p
        if not (np.all(np.isfinite(p.x)) and np.all(np.isfinite(p.y)) and np.all(np.isfinite(p.vx))
                and np.all(np.isfinite(p.vy)) and np.all(np.isfinite(p.omega))):
            raise DivergenceError(f"explicit run diverged at step {self.step}: non-finite positions or "
                                  f"velocities (NaN/inf); {self._dt_message()}")
        ke = self.kinetic_energy()
        limit = self.ke_runaway_factor * (budget + self.energy[0])
        if ke > limit and ke > 0:
            raise DivergenceError(f"explicit run diverged at step {self.step}: runaway kinetic energy "
                                  f"{ke:.3e} J exceeds {self.ke_runaway_factor:g} x the energy the run "
                                  f"received ({budget + self.energy[0]:.3e} J); {self._dt_message()}")

    # ------------------------------------------------------------------ running
    def _chunk(self, n_steps) -> int:
        c = self.c
        # break buffers: room for every bond and cohesive contact of the chunk (each breaks at most once), kept between chunks
        # (sized by the number of contacts, a bound that needs no pass over the laws at every chunk)
        nb = max(int(c.m), 1)
        bufs = self.__dict__.get("_brk_buffers")
        if bufs is None or bufs[0].size < nb:
            bufs = (np.empty(nb, np.int64), np.empty(nb, np.int64), np.empty(nb, np.int8), np.empty(nb),
                    np.empty(nb), np.zeros(1, np.int64))
            self._brk_buffers = bufs
        brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count = bufs
        brk_count[0] = 0
        dt = self.dt
        args = (n_steps, self.step, dt, self.alpha, self.beta_visc, (0.5 * self.skin) ** 2, *self.kernel_groups(),
                bufs, self.energy)
        if self.chunk_kernel is None:
            done, rebuild = kernels.run_chunk_flat(*args[:6], *(a for group in args[6:10] for a in group), args[10])
        else:
            done, rebuild = self.chunk_kernel(args)
        k = int(brk_count[0])
        if k:
            idx = brk_idx[:k]
            self.breaks["contact_i"].extend(c.i[idx].tolist())
            self.breaks["contact_j"].extend(c.j[idx].tolist())
            self.breaks["step"].extend(brk_step[:k].tolist())
            self.breaks["mode"].extend(["tension" if m == BREAK_TENSION else "shear" if m == BREAK_SHEAR
                                        else "?" for m in brk_mode[:k]])
            self.breaks["x"].extend(brk_x[:k].tolist())
            self.breaks["y"].extend(brk_y[:k].tolist())
        self.step += done
        self.time += done * dt
        self._rebuild_due = bool(rebuild)
        return done

    def kernel_groups(self):
        """(particles, contacts, walls): the argument groups of the step kernels (:mod:`dem.solver.kernels`),
        views of the state; the masses and inertias are those cached at the start of a run."""
        p, c, w = self.p, self.c, self.walls
        particles = (p.x, p.y, p.theta, p.vx, p.vy, p.omega, p.r, self._mass, self._inertia, self.force, self.f_ext,
                     self.dof_mode, self.dof_value, self._x_ref, self._y_ref)
        return particles, _CONTACT_ARRAYS(c), (w.nx, w.ny, w.offset, w.kn, self.wall_force)

    def _advance(self, n_steps, bar=None, stop=None):
        """Advance n_steps (rebuilding the neighbour list as needed), recording and checking on the way.
        ``stop(sim)`` is called at each check; returning True ends the run early."""
        self._mass = self.p.mass
        self._inertia = self.p.inertia
        budget = self.kinetic_energy() + self.potential_energy() + 1e-300
        self.energy[0] = 0.0
        left = int(n_steps)
        next_rec = self.record_every - (self.step % self.record_every) if self.record_every > 0 else None
        next_chk = self.check_every
        since_div = 0  # steps since the last divergence check
        while left > 0:
            want = min(left, next_chk)
            if next_rec is not None:
                want = min(want, next_rec)
            done = self._chunk(want)
            left -= done
            next_chk -= done
            since_div += done
            if bar is not None:
                bar.update(done)
            # a particle moved beyond skin / 2 in the chunk's last step (the kernel's flag, not done < want:
            # a servo's one-step chunks are always done whole)
            if self._rebuild_due:
                self._check(budget)
                since_div = 0
                self.rebuild()
                self._mass = self.p.mass
                self._inertia = self.p.inertia
            if next_rec is not None:
                next_rec -= done
                if next_rec <= 0:
                    self.record()
                    next_rec = self.record_every
            if next_chk <= 0:
                if since_div >= self.divergence_every:
                    self._check(budget)
                    since_div = 0
                next_chk = self.check_every
                if stop is not None and stop(self):
                    self._check(budget)  # a diverged state never ends a run as if it were done
                    return True
        self._check(budget)
        return False

    def run(self, n_steps: int, desc="dem run"):
        """Advance exactly n_steps explicit steps."""
        if n_steps < 0:
            raise ValueError(f"n_steps must be >= 0, got {n_steps!r}")
        bar = _progress(n_steps, self.progress, desc)
        try:
            self._advance(n_steps, bar)
        finally:
            if bar is not None:
                bar.close()
        return self

    def run_until(self, stop, max_steps: int, check_every=None, desc="dem run"):
        """Step until ``stop(sim)`` returns True (asked every check_every steps) or max_steps pass.

        Returns True if ``stop`` ended the run."""
        if max_steps < 0:
            raise ValueError(f"max_steps must be >= 0, got {max_steps!r}")
        old = self.check_every
        if check_every is not None:
            self.check_every = int(check_every)
        bar = _progress(max_steps, self.progress, desc)
        try:
            return self._advance(max_steps, bar, stop=stop)
        finally:
            self.check_every = old
            if bar is not None:
                bar.close()

    def run_until_equilibrium(self, ratio=1e-4, max_steps=1_000_000, check_every=None, desc="equilibrium"):
        """Step until the mean unbalanced force over the mean contact force falls below ``ratio``.

        Returns the number of steps taken; raises RuntimeError if max_steps pass first.
        """
        if not ratio > 0:
            raise ValueError(f"equilibrium ratio must be > 0, got {ratio!r}")
        old = self.check_every
        if check_every is not None:
            self.check_every = int(check_every)
        start = self.step
        bar = _progress(max_steps, self.progress, desc)
        try:
            ok = self._advance(max_steps, bar, stop=lambda s: s.unbalanced_force_ratio() < ratio)
        finally:
            self.check_every = old
            if bar is not None:
                bar.close()
        if not ok and self.unbalanced_force_ratio() >= ratio:
            raise RuntimeError(f"no equilibrium after {max_steps} steps: unbalanced force ratio "
                               f"{self.unbalanced_force_ratio():.3e} >= {ratio:g}")
        return self.step - start

    def history_arrays(self) -> dict:
        return {k: np.asarray(v) for k, v in self.history.items()}
