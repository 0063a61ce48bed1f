"""Saved states of a run: where the particles are and what the contacts carry at a few records (the peak,
the end and, on request, every N-th record), for ParaView (:mod:`dem.vtk_export`).

A state holds every particle (x, y [m], rotation theta [rad]) and the contacts that carry or have carried
load: the persistent ones (bonds, cohesive contacts, bars: law != LINEAR), the law (a) contacts whose disks
overlap, and every pair whose bond or cohesive contact has broken so far (``broken`` = 1), kept after its
particles have parted (then with law (a), zero forces), so that the crack stays visible as the broken
contacts. Neighbour-list entries whose disks do not touch are left out. Per contact: the particle indices
i < j, the law id (:mod:`dem.laws`), the contact material id, the normal and shear spring forces fn, fs on
i [N] (fn > 0 tension; the dashpots' forces are not in them), the damage D [-] (cohesive law; a broken
contact counts as D = 1, an intact bond as 0) and the broken flag.

A state is taken at the first stop check at or after its record (the record's own step when the run checks
at every record, as the cracked plate and the WST do). It only reads the simulation: a run with or without
saved states computes the same numbers.

In a run's netCDF file (:func:`variables`): dimensions ``state`` (by step), ``particle`` and
``state_contact`` (the contacts of all states one after another, CF's contiguous ragged array:
``state_contact_count`` per state), every variable named ``state_*`` or ``particle_*``. Units: SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem.errors import ConfigError
from dem.laws import LINEAR

#: per-contact fields of a state: name -> (dtype, attributes)
CONTACT_FIELDS = {
    "i": (np.int32, {"long_name": "first particle of the contact (index along particle)"}),
    "j": (np.int32, {"long_name": "second particle of the contact (i < j)"}),
    "law": (np.int8, {"long_name": "contact law id", "flag_values": "0 1 2 3 4",
                      "flag_meanings": "linear bond cohesive l2r bar"}),
    "material": (np.int16, {"long_name": "contact material id"}),
    "fn": (np.float64, {"units": "N", "long_name": "normal spring force on i, > 0 tension"}),
    "fs": (np.float64, {"units": "N", "long_name": "shear spring force on i along t = (-n_y, n_x)"}),
    "damage": (np.float64, {"units": "1", "long_name": "damage D (cohesive law; 1 when broken)"}),
    "broken": (np.int8, {"long_name": "1: the bond or cohesive contact of this pair has broken", "flag_values": "0 1",
                         "flag_meanings": "intact broken"}),
}


@dataclass
class State:
    """One saved state. step [-], time [s], record: index of its record; x, y [m], theta [rad] per particle;
    the contact arrays of :data:`CONTACT_FIELDS` in ``contacts``."""

    step: int
    time: float
    record: int
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    contacts: dict


@dataclass
class States:
    """The saved states of a run (by step) and its particles' constants. r [m], material id, x0, y0 [m] and
    theta0 [rad]: the start of the run (the displacements' origin); peak, end: bool per state."""

    r: np.ndarray
    material: np.ndarray
    x0: np.ndarray
    y0: np.ndarray
    theta0: np.ndarray
    states: list
    peak: np.ndarray
    end: np.ndarray


def check_every(every):
    """``every`` (records between saved states) or None; ConfigError unless None or an integer >= 1."""
    if every is None:
        return None
    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ConfigError(f"save_states_every = {every!r}; allowed: an integer >= 1 (records between saved states) "
                          "or none (the peak and the end only)")
    return int(every)


class StateRecorder:
    """Takes states of a :class:`~dem.solver.explicit.Simulation` during a run: call :meth:`at_record` from
    the run's stop check with the record's load measure (the peak is its record of the largest value, the
    first one if several), :meth:`finish` after the run. ``every``: also every that many records (records
    0, every, 2 every, ...); None: the peak and the end only."""

    def __init__(self, sim, every=None):
        self.every = check_every(every)
        p, c = sim.p, sim.c
        self.n = p.n
        self.r, self.material = p.r.copy(), p.material.copy()
        self.x0, self.y0, self.theta0 = p.x.copy(), p.y.copy(), p.theta.copy()
        keys = c.keys(self.n)
        order = np.argsort(keys, kind="stable")
        self._keys0, self._material0 = keys[order], c.material[order].copy()
        self._last = -1
        self._peak_value = -np.inf
        self._peak = None
        self._saved = []

    def _broken_keys(self, breaks, n_breaks):
        """Sorted keys i n + j of the first ``n_breaks`` broken pairs."""
        ci = np.asarray(breaks["contact_i"][:n_breaks], np.int64)
        cj = np.asarray(breaks["contact_j"][:n_breaks], np.int64)
        return np.unique(np.minimum(ci, cj) * np.int64(self.n) + np.maximum(ci, cj))

    def snapshot(self, sim):
        """The current state as plain copies of the arrays (cheap: the peak so far is taken at every record
        of the rising branch and most are overtaken); :meth:`_state` makes a State of one."""
        p, c = sim.p, sim.c
        return (int(sim.step), float(sim.time), len(sim.history["step"]) - 1, len(sim.breaks["step"]),
                p.x.copy(), p.y.copy(), p.theta.copy(),
                # i, j and material change only by a new contact list (a rebuild makes new arrays): shared
                {**{k: getattr(c, k) for k in ("i", "j", "material")},
                 **{k: getattr(c, k).copy() for k in ("law", "fn", "fs", "damage")}})

    def _state(self, raw, breaks) -> State:
        step, time, record, n_breaks, x, y, theta, c = raw
        broken_keys = self._broken_keys(breaks, n_breaks)
        keys = c["i"] * np.int64(self.n) + c["j"]
        broken = np.isin(keys, broken_keys)
        gap = np.hypot(x[c["j"]] - x[c["i"]], y[c["j"]] - y[c["i"]]) - (self.r[c["i"]] + self.r[c["j"]])
        keep = np.nonzero((c["law"] != LINEAR) | (gap < 0.0) | broken)[0]
        parted = np.setdiff1d(broken_keys, keys[keep], assume_unique=True)  # broken, no longer in the list
        pos = np.minimum(np.searchsorted(self._keys0, parted), max(self._keys0.size - 1, 0))
        mat0 = self._material0[pos] if self._keys0.size else np.zeros(parted.size, np.int16)
        zero = np.zeros(parted.size)
        cols = {"i": (c["i"][keep], parted // self.n), "j": (c["j"][keep], parted % self.n),
                "law": (c["law"][keep], np.full(parted.size, LINEAR)), "material": (c["material"][keep], mat0),
                "fn": (c["fn"][keep], zero), "fs": (c["fs"][keep], zero),
                "damage": (np.where(broken[keep], 1.0, c["damage"][keep]), zero + 1.0),
                "broken": (broken[keep], np.ones(parted.size, bool))}
        merged = {k: np.concatenate(v).astype(CONTACT_FIELDS[k][0]) for k, v in cols.items()}
        order = np.lexsort((merged["j"], merged["i"]))
        return State(step, time, record, x, y, theta, {k: v[order] for k, v in merged.items()})

    def at_record(self, sim, value):
        """After a record (once per record; later calls before the next one do nothing): keep the state if
        ``value`` (the record's load measure) is the largest so far or the record is an ``every``-th one."""
        k = len(sim.history["step"]) - 1
        if k < 0 or k == self._last:
            return
        self._last = k
        raw = None
        if value > self._peak_value:
            self._peak_value = value
            raw = self._peak = self.snapshot(sim)
        if self.every is not None and k % self.every == 0:
            self._saved.append(self._state(raw or self.snapshot(sim), sim.breaks))

    def finish(self, sim) -> States:
        """The saved states, by step: the peak, the end (the current state) and the every-th records."""
        by_step = {q.step: q for q in self._saved}
        end = self._state(self.snapshot(sim), sim.breaks)
        by_step[end.step] = end
        peak_step = end.step if self._peak is None else self._peak[0]
        if peak_step not in by_step:
            by_step[peak_step] = self._state(self._peak, sim.breaks)
        steps = sorted(by_step)
        return States(self.r, self.material, self.x0, self.y0, self.theta0, [by_step[s] for s in steps],
                      np.array([s == peak_step for s in steps]), np.array([s == end.step for s in steps]))


def _compressed(dims, data, attrs):
    """An xarray variable tuple, gzip-compressed (deterministic) when it holds data."""
    data = np.asarray(data)
    enc = {"zlib": True, "complevel": 4, "shuffle": True} if data.size else {}
    return dims, data, attrs, enc


def variables(states: States | None) -> dict:
    """The netCDF variables of a run's saved states (module docstring); {} for None."""
    if states is None:
        return {}
    s = states.states
    out = {
        "particle_r": _compressed("particle", states.r, {"units": "m", "long_name": "particle radius"}),
        "particle_material": _compressed("particle", states.material.astype(np.int16),
                                         {"long_name": "particle material id"}),
        "particle_x0": _compressed("particle", states.x0, {"units": "m", "long_name": "x at the start of the run"}),
        "particle_y0": _compressed("particle", states.y0, {"units": "m", "long_name": "y at the start of the run"}),
        "particle_theta0": _compressed("particle", states.theta0,
                                       {"units": "rad", "long_name": "rotation at the start of the run"}),
        "state_step": ("state", np.array([q.step for q in s], np.int64), {"long_name": "step of the saved state"}),
        "state_time": ("state", np.array([q.time for q in s]), {"units": "s", "long_name": "time of the saved state"}),
        "state_record": ("state", np.array([q.record for q in s], np.int64),
                         {"long_name": "index of the state's record (the run's record dimension)"}),
        "state_is_peak": ("state", states.peak.astype(np.int8), {"long_name": "1: the state of the peak load"}),
        "state_is_end": ("state", states.end.astype(np.int8), {"long_name": "1: the state at the end of the run"}),
        "state_x": _compressed(("state", "particle"), np.array([q.x for q in s]), {"units": "m", "long_name": "x"}),
        "state_y": _compressed(("state", "particle"), np.array([q.y for q in s]), {"units": "m", "long_name": "y"}),
        "state_theta": _compressed(("state", "particle"), np.array([q.theta for q in s]),
                                   {"units": "rad", "long_name": "rotation, counter-clockwise"}),
        "state_contact_count": ("state", np.array([q.contacts["i"].size for q in s], np.int64),
                                {"long_name": "contacts of each state", "sample_dimension": "state_contact"}),
    }
    for name, (dtype, attrs) in CONTACT_FIELDS.items():
        data = np.concatenate([q.contacts[name] for q in s]).astype(dtype)
        out[f"state_contact_{name}"] = _compressed("state_contact", data, attrs)
    return out


def read(ds):
    """The saved states of an open run dataset (xarray) as a States; ConfigError when it has none."""
    if "state_step" not in ds.variables:
        raise ConfigError("the run file has no saved states (variables state_*): rerun it with this version of "
                          "its run command (cracked-plate, wst-cohesive), which saves the peak and the end")
    count = ds["state_contact_count"].values
    start = np.concatenate([[0], np.cumsum(count)])
    cols = {k: ds[f"state_contact_{k}"].values for k in CONTACT_FIELDS}
    x, y, th = ds["state_x"].values, ds["state_y"].values, ds["state_theta"].values
    states = [State(int(st), float(tm), int(rc), x[k], y[k], th[k],
                    {n: v[start[k]:start[k + 1]] for n, v in cols.items()})
              for k, (st, tm, rc) in enumerate(zip(ds["state_step"].values, ds["state_time"].values,
                                                   ds["state_record"].values))]
    return States(ds["particle_r"].values, ds["particle_material"].values, ds["particle_x0"].values,
                  ds["particle_y0"].values, ds["particle_theta0"].values, states,
                  ds["state_is_peak"].values.astype(bool), ds["state_is_end"].values.astype(bool))
