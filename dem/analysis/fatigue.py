"""Fatigue campaign analysis (thesis Sections 5.4-5.7): the dataset of one L2R fatigue run, and the campaign's
aggregate dataset with its scorecard metrics (config/reference.yaml ids ``fatigue.*``).

A run dataset holds, per damage step, n_cycles [cycles], force [N] (F_v per load point, or F_h), ratio = F/F0,
d_max, d_mean, n_broken; per contact the particle indices, the contact point [m], the intact strain amplitude
eps0 and the damage at the first step at or below F/F0 = 0.7 and 0.4 (damage_0.7, damage_0.4; nan when not
reached) and at the end; per particle x, y, r [m]; scalars F0 [N], cycles_to_stop (N at F/F0 = stop_ratio)
and the run's settings as attributes.

The role spec (``fatigue-aggregate --spec``, built by :mod:`dem.campaigns.fatigue`) names the run of each
role: {'default': tag, 'minus': tag, 'r29': tag, 'eps115': tag, 'default_seeds': [tags], 'eps115_seeds':
[tags], 'r29_seeds': [tags], 'dnc': {dN: tag}, 'dnc_cycle1': {dN: tag}, 'c': {C: tag}, 'c_forward': {C: tag},
'alpha': {alpha: tag}, 'beta': {beta: tag}, 'eps': {eps: tag}, 'tc': [tags], 'calibration': {eps: [tags]}};
a missing role gives no metric.
"""
from __future__ import annotations

import json

import numpy as np

from dem.errors import ConfigError

#: F/F0 levels whose damage field a run keeps
SNAPSHOT_LEVELS = (0.7, 0.4)
#: the settings of a run recorded as attributes of its dataset (besides the integrator's parameters)
_RUN_SETTINGS = ("e_cmod", "k_ratio", "eps_max", "direction")


def run_dataset(res, info, settings, seed, title, command, extra=None):
    """The dataset of one fatigue run (module docstring).

    res: :class:`dem.solver.fatigue_cycles.FatigueResult`; info: the set-up's info (contacts, layout,
    particles, counts); settings: the run's settings (CLI options: e_cmod [Pa], k_ratio, eps_max, direction
    and the rest, all recorded in the provenance); extra: scalar variables (name -> number)."""
    import xarray as xr

    from dem.provenance import provenance

    c = info["contacts"]
    lay = info["layout"]
    p = info["particles"]
    data = {
        "n_cycles": (("step",), res.n_cycles, {"units": "cycles"}),
        "force": (("step",), res.force, {"units": "N", "long_name": "measured force (F_v per load point / F_h)"}),
        "ratio": (("step",), res.ratio, {"units": "1", "long_name": "F / F0"}),
        "d_max": (("step",), res.d_max, {"units": "1"}),
        "d_mean": (("step",), res.d_mean, {"units": "1"}),
        "n_broken": (("step",), res.n_broken, {"units": "1", "long_name": "contacts with D = 1"}),
        "broken_force_fraction": (("step",), res.broken_force_fraction, {"units": "1"}),
        "contact_i": (("contact",), c.i), "contact_j": (("contact",), c.j),
        "contact_x": (("contact",), lay["contact_x"], {"units": "m"}),
        "contact_y": (("contact",), lay["contact_y"], {"units": "m"}),
        "eps0": (("contact",), res.eps0, {"units": "1", "long_name": "strain amplitude of the intact specimen"}),
        "damage_end": (("contact",), res.damage, {"units": "1"}),
        "x": (("particle",), p.x, {"units": "m"}), "y": (("particle",), p.y, {"units": "m"}),
        "r": (("particle",), p.r, {"units": "m"}),
        "F0": ((), float(res.force[0]), {"units": "N"}),
        "cycles_to_stop": ((), float(res.cycles_to_stop), {"units": "cycles"}),
    }
    if "active" in lay:
        data["active"] = (("contact",), lay["active"].astype(np.int8))
    for lvl in SNAPSHOT_LEVELS:
        snap = res.snapshots.get(lvl)
        data[f"damage_{lvl}"] = (("contact",), snap[1] if snap else np.full(c.m, np.nan), {"units": "1"})
        data[f"cycles_{lvl}"] = ((), float(res.cycles_at(lvl)), {"units": "cycles"})
    for k, v in (extra or {}).items():
        data[k] = ((), float(v))
    pr = res.params
    attrs = {"title": title, "seed": int(seed), **{k: settings[k] for k in _RUN_SETTINGS},
             "c": pr.c, "alpha": pr.alpha, "beta": pr.beta,
             "integrator": pr.integrator, "dn_cycles": pr.dn_cycles, "tol": pr.tol, "stop_ratio": pr.stop_ratio,
             "forward_start": pr.forward_start, "residual_stiffness": pr.residual_stiffness,
             "stopped_by": res.stopped_by, "n_solves": res.n_solves, "n_factorisations": res.n_factorisations,
             "n_particles": int(info["n_particles"]), "n_removed": int(info["n_removed"]),
             "n_contacts": int(info["n_contacts"]), "thickness": float(p.thickness),
             "r_mean": float(np.mean(p.r))}
    ds = xr.Dataset(data, attrs=attrs)
    ds.attrs.update(provenance(settings, seed, command))
    return ds


def curve(ds):
    """(N [cycles], F/F0) of a run dataset."""
    return ds["n_cycles"].values, ds["ratio"].values


def fatigue_metrics(runs, spec, young=11e9):
    """Scorecard metrics (config/reference.yaml ids fatigue.*) from run datasets keyed by tag and the role
    spec (module docstring). young: E [Pa] of the beam-theory force (Section 5.5.1).

    fatigue.Fv0_vs_beam, fatigue.N04_150, fatigue.N04_115 and fatigue.N04_150_r2.9 are seed ensembles
    (dem.ensemble) over the beams of the roles default_seeds, eps115_seeds and r29_seeds (one packing each),
    else the single run of default, eps115, r29. The sweeps' rows are one packing's (the role default's): the
    symmetry and the collapses are identities of the law on any one packing, and the Delta_N_C ratios compare
    runs on the same packing, so a seed spread would only repeat them."""
    from dem.analysis.beam import collapse_spread, curve_difference, mean_at_equal_ratio
    from dem.ensemble import ensemble
    from dem.specimens.beam import beam_theory_force

    m = {}

    def get(tag):
        if tag not in runs:
            raise ConfigError(f"--spec names run {tag!r}, which is not among the run files")
        return runs[tag]

    def fv0_over_beam(d):
        return float(d["F0"]) / beam_theory_force(young, float(d.attrs["thickness"]), float(d.attrs["height"]),
                                                  float(d.attrs["span"]), float(d.attrs["eps_max"]))

    def life(d):
        return float(d["cycles_to_stop"])

    def over_seeds(role, single, of, note):
        """An ensemble of of(run) over the role's runs (one per packing seed), else of(the single run)."""
        tags = spec.get(role) or []
        if tags:
            ds = [get(t) for t in tags]
            return ensemble([of(d) for d in ds], [int(d.attrs["seed"]) for d in ds], note)
        return of(get(spec[single])) if spec.get(single) else None

    beams = "one beam per packing seed"
    for key, role, single, of in (("fatigue.Fv0_vs_beam", "default_seeds", "default", fv0_over_beam),
                                  ("fatigue.N04_150", "default_seeds", "default", life),
                                  ("fatigue.N04_115", "eps115_seeds", "eps115", life),
                                  ("fatigue.N04_150_r2.9", "r29_seeds", "r29", life)):
        v = over_seeds(role, single, of, beams)
        if v is not None:
            m[key] = v
    n_default = None
    if spec.get("default"):
        d = get(spec["default"])
        n_default = life(d)  # the sweeps' packing: the Delta_N_C runs below compare with it
        m["fatigue.default.N04_150"] = n_default
        m["fatigue.default.F_v0_N"] = float(d["F0"])
        m["fatigue.default.F_v0_over_timoshenko"] = float(d["F0"]) / float(d["F_timoshenko"])
        if spec.get("minus"):
            m["fatigue.symmetry"] = curve_difference(*curve(d), *curve(get(spec["minus"])))
    dnc = {float(k): v for k, v in (spec.get("dnc") or {}).items()}
    if 100.0 in dnc:
        n100 = life(get(dnc[100.0]))
        diffs = [abs(life(get(t)) / n100 - 1) for k, t in dnc.items() if k < 1000 and k != 100]
        if diffs:
            m["fatigue.dNc_stable"] = max(diffs)
        for k, t in dnc.items():
            m[f"fatigue.dNc{k:g}.life_over_dNc100"] = life(get(t)) / n100
        if n_default is not None:
            m["fatigue.forward100_over_adaptive"] = n100 / n_default
    if n_default is not None:
        for k, t in (spec.get("dnc_cycle1") or {}).items():
            m[f"fatigue.dNc{float(k):g}_cycle1.life_over_adaptive"] = life(get(t)) / n_default
    cs = {float(k): v for k, v in (spec.get("c") or {}).items()}
    if len(cs) >= 2:
        m["fatigue.C_collapse"] = collapse_spread([curve(get(t)) for t in cs.values()], list(cs))
    cf = {float(k): v for k, v in (spec.get("c_forward") or {}).items()}
    if len(cf) >= 2:   # the thesis's scheme: the collapse is only approximate (Figure 5.14a)
        m["fatigue.C_collapse_forward"] = collapse_spread([curve(get(t)) for t in cf.values()], list(cf))
    es = {float(k): v for k, v in (spec.get("eps") or {}).items()}
    if len(es) >= 2:
        beta = float(get(next(iter(es.values()))).attrs["beta"])
        m["fatigue.eps_collapse"] = collapse_spread([curve(get(t)) for t in es.values()],
                                                    [e ** (1 + beta) for e in es])
        if 115e-6 in es and 150e-6 in es:
            m["fatigue.life_ratio_115_150"] = life(get(es[115e-6])) / life(get(es[150e-6]))
    tcs = spec.get("tc") or []
    if tcs:
        phases = [int(get(t)["n_phases"]) for t in tcs]
        m["fatigue.three_phases_tc"] = float(np.bincount(phases).argmax())
        for k, t in enumerate(tcs):
            m[f"fatigue.tc{k + 1}.n_phases"] = float(phases[k])
            m[f"fatigue.tc{k + 1}.N04"] = life(get(t))
    for eps, tags in (spec.get("calibration") or {}).items():
        curves = [curve(get(t)) for t in tags]
        m[f"fatigue.calibration.N04_{float(eps) * 1e6:g}"] = float(mean_at_equal_ratio(curves, [0.4])[0])
    return m


def aggregate(runs, spec, young=11e9):
    """(dataset, metrics) of the campaign: every run's curves (dims run x step, padded with nan), its scalars
    and settings, and :func:`fatigue_metrics`. runs: tag -> run dataset; spec: the role spec."""
    import xarray as xr

    tags = sorted(runs)
    n_step = max(runs[t].sizes["step"] for t in tags)

    def pad(v):
        out = np.full(n_step, np.nan)
        out[: v.size] = v
        return out

    data = {k: (("run", "step"), np.array([pad(runs[t][k].values.astype(float)) for t in tags]))
            for k in ("n_cycles", "force", "ratio", "d_max", "n_broken")}
    for k in ("F0", "cycles_to_stop", "cycles_0.7", "cycles_0.4"):
        data[k] = (("run",), np.array([float(runs[t][k]) for t in tags]))
    coords = {"run": tags}
    for k in ("c", "alpha", "beta", "eps_max", "integrator", "dn_cycles", "tol", "direction", "seed", "r_mean",
              "n_particles", "title"):
        coords[k] = ("run", [runs[t].attrs.get(k) for t in tags])
    ds = xr.Dataset(data, coords=coords, attrs={"title": "Fatigue campaign (thesis Sections 5.4-5.7)",
                                                "spec": json.dumps(spec, sort_keys=True)})
    return ds, fatigue_metrics(runs, spec, young)
