"""The start of an explicit rupture run at its elastic limit: the static state below the first break.

A bonded packing is linear elastic until its first bond breaks. An explicit run from rest spends most of its
steps loading that linear network at the test's rate, where the result is the static solution to the rate's
lag. :func:`static_start` finds the first break's load factor lambda_1 of the same specimen and load pattern
by the sequentially linear solver (:class:`dem.solver.sequentially_linear.SequentiallyLinear`, one event),
and :func:`apply` puts an explicit :class:`dem.solver.explicit.Simulation` into the static state at
``fraction`` x lambda_1:

- positions x0 + lambda u, rotations theta0 + lambda u_theta (u: the unit solution of the intact network;
  a particle the solver removed before the first event, which no load path holds, e.g. a disk on a single
  bond, moves rigidly with a bonded neighbour: its bonds carry nothing, as in the static solution);
- velocities rate x u: the steady state of a test loaded at the rate d lambda / dt (the driven degrees of
  freedom keep their prescribed velocities, which this field equals on them);
- the bonds' shear springs lambda f_s (the explicit law's shear force is incremental; its normal force
  follows the positions);
- the clock at lambda / rate; the start's elastic and kinetic energy booked as the boundary's work.

The explicit run then computes what its dynamics decide: the last (1 - fraction) of the elastic loading,
the breaks and their cascades. ``fraction`` = 0 is the run from rest (the thesis's procedure) and does not
call these functions. The run's curve below the start is the static line from the origin to the start
point (:meth:`StaticStart.prepend`). Units: SI; the load factor's unit is the pattern's (a strain for the
cracked plate, an opening [m] for the WST).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dem.errors import ConfigError
from dem.solver.sequentially_linear import EventStates


def check_fraction(fraction, key="start_fraction"):
    """0 <= fraction < 1, or a ConfigError that names ``key``."""
    if not (isinstance(fraction, (int, float)) and 0.0 <= fraction < 1.0):
        raise ConfigError(f"{key} = {fraction!r}; allowed: 0 <= {key} < 1 (the fraction of the first break's "
                          f"load factor where the explicit run starts from the static state; 0: from rest)")
    return float(fraction)


@dataclass
class StaticStart:
    """The static state at ``load_factor`` = fraction x ``first_break`` of a specimen (module docstring).

    ux, uy [m], utheta [rad]: the intact network's unit solution (per unit load factor); keys: the bonds'
    pair keys i n + j (i < j, sorted) and fs_unit [N per unit load factor] their shear forces; force_unit:
    the run's measured force per unit load factor [N]; monitor_unit: the monitor's values per unit load
    factor (first solution)."""

    fraction: float
    first_break: float
    load_factor: float
    ux: np.ndarray
    uy: np.ndarray
    utheta: np.ndarray
    keys: np.ndarray
    fs_unit: np.ndarray
    force_unit: float
    monitor_unit: dict = field(default_factory=dict)

    @property
    def static_load(self) -> np.ndarray:
        """The load factors of the static line a started run's curve begins with: the origin and the start."""
        return np.array([0.0, self.load_factor])

    def prepend(self, step, load, force, per_unit=None):
        """A started run's (step, load factor, measured force) records with the static line in front (step 0:
        the explicit run's clock starts at the start); per_unit: the force's value per unit load factor
        (default force_unit; e.g. force_unit / area for a stress)."""
        lam = self.static_load
        per_unit = self.force_unit if per_unit is None else per_unit
        return (np.concatenate([np.zeros(lam.size, np.asarray(step).dtype), step]), np.concatenate([lam, load]),
                np.concatenate([lam * per_unit, force]))


def static_start(sla, measure, fraction, *, monitor=None) -> StaticStart:
    """The static state at ``fraction`` x the first break's load factor of the specimen ``sla`` (a
    :class:`dem.solver.sequentially_linear.SequentiallyLinear` of the explicit run's particles and bonds, its
    loading groups prescribed as the explicit run drives them), ``measure`` its force of a unit solution;
    ``monitor``: the run's monitor (e.g. :func:`dem.solver.sequentially_linear.intact_load_check`)."""
    fraction = check_fraction(fraction)
    res = sla.run(measure, max_events=1, states=EventStates(every=1), monitor=monitor)
    if res.n_events == 0:
        raise ConfigError("start_fraction > 0: no bond of the specimen reaches its strength under the load "
                          "pattern, so it has no first break to start below; start from rest (start_fraction 0)")
    first = [s for s in res.states.states if s.step == 0][0]
    states = res.states
    lam1 = float(res.load_factor[0])
    c = first.contacts
    n = states.x0.size
    keys = c["i"].astype(np.int64) * np.int64(n) + c["j"].astype(np.int64)
    order = np.argsort(keys, kind="stable")
    u = [(first.x - states.x0) / lam1, (first.y - states.y0) / lam1, (first.theta - states.theta0) / lam1]
    held = np.ones(n, bool)
    held[res.detached_particles[res.detached_event < 0]] = False
    follow_rigidly(*u, held, states.x0, states.y0, sla.bonds.i, sla.bonds.j)
    return StaticStart(fraction, lam1, fraction * lam1, *u, keys[order], np.asarray(c["fs"], float)[order] / lam1,
                       float(res.force_unit_before[0]),
                       {k: float(v[0]) for k, v in res.monitor_before.items()})


def follow_rigidly(ux, uy, utheta, held, x, y, ci, cj):
    """Give every particle not ``held`` (no load path holds it: no stiffness of its own) the small rigid
    motion of a bonded neighbour's, through chains of such particles; a cluster with no bond to a held
    particle stays at rest. ux, uy, utheta are changed in place; x, y: the stress-free centres [m]; ci, cj:
    the bonds' particles."""
    done = held.copy()
    while True:
        grow = False
        for a, b in ((ci, cj), (cj, ci)):
            new = np.nonzero(done[a] & ~done[b])[0]
            if new.size == 0:
                continue
            # one neighbour per new particle (the first bond that reaches it)
            b_new, first = np.unique(b[new], return_index=True)
            a_new = a[new[first]]
            t = utheta[a_new]
            ux[b_new] = ux[a_new] - t * (y[b_new] - y[a_new])
            uy[b_new] = uy[a_new] + t * (x[b_new] - x[a_new])
            utheta[b_new] = t
            done[b_new] = True
            grow = True
        if not grow:
            return


def apply(sim, start: StaticStart, rate):
    """Put the explicit ``sim`` (built on the stress-free particles, its groups defined and driven) into
    ``start``'s state, loaded at ``rate`` = d lambda / dt [load factor per s] (module docstring)."""
    from dem.solver import kernels
    from dem.solver.explicit import VELOCITY

    if not rate > 0:
        raise ConfigError(f"rate = {rate!r}; the loading rate of a started run must be > 0")
    p, c = sim.p, sim.c
    lam = start.load_factor
    p.x += lam * start.ux
    p.y += lam * start.uy
    p.theta += lam * start.utheta
    for k, (vel, u) in enumerate(((p.vx, start.ux), (p.vy, start.uy), (p.omega, start.utheta))):
        vel[:] = rate * u
        driven = sim.dof_mode[:, k] == VELOCITY
        vel[driven] = sim.dof_value[driven, k]
    keys = c.keys(p.n)
    pos = np.minimum(np.searchsorted(start.keys, keys), max(start.keys.size - 1, 0))
    bonded = (start.keys[pos] == keys) if start.keys.size else np.zeros(c.m, bool)
    c.fs[bonded] = lam * start.fs_unit[pos[bonded]]
    sim.time = lam / rate
    sim.rebuild()
    sim.energy[kernels.E_WORK] = sim.potential_energy() + sim.kinetic_energy()
