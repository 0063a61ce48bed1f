"""Fatigue commands (thesis Sections 5.4-5.7): ``fatigue-4pb``, ``fatigue-tc``, ``fatigue-aggregate``,
``fatigue-figures``.

Examples::

    python -m dem fatigue-4pb --packing beam.h5 --e-cmod 2e10 --k-ratio 4.5 --eps-max 150e-6 --out run.nc
    python -m dem fatigue-tc --packing bar.h5 --e-cmod 2e10 --k-ratio 4.5 --out tc.nc
    python -m dem fatigue-aggregate --out fatigue.nc --metrics metrics.json --runs-json runs.json RUN.nc ...
    python -m dem fatigue-figures --data fatigue.nc --outdir figures/ RUN.nc ...

A run file (netCDF) holds, per damage step, n_cycles [cycles], force [N] (F_v per load point, or F_h),
ratio = F/F0, d_max, d_mean, n_broken; per contact the particle indices, the contact point [m], the
intact strain amplitude eps0 and the damage at the first step at or below F/F0 = 0.7 and 0.4
(damage_0.7, damage_0.4; nan when not reached) and at the end; per particle x, y, r [m]; scalars F0 [N],
cycles_to_stop (N at F/F0 = stop_ratio), the beam-theory force and the run's settings as attributes.
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from dem.errors import ConfigError
from dem.solver.fatigue_cycles import DEFAULT_FORWARD_START, FORWARD_STARTS, INTEGRATORS, FatigueParams


def _law_arguments(p):
    p.add_argument("--packing", required=True, help="packing HDF5 file (python -m dem pack)")
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus E_cmod [Pa] (eq 3.5)")
    p.add_argument("--k-ratio", type=float, required=True, help="stiffness ratio kn/ks [-]")
    p.add_argument("--eps-max", type=float, default=150e-6, help="strain amplitude eps_max [-] (default 150e-6)")
    p.add_argument("--direction", type=float, default=1.0, choices=(1.0, -1.0),
                   help="sign of the imposed amplitude (+1 default, -1: Section 5.5.2's symmetry check)")
    p.add_argument("--c", type=float, default=1e9, help="L2R C [-] (eq 5.6; default 1e9)")
    p.add_argument("--alpha", type=float, default=-2.0, help="L2R alpha [-] (default -2)")
    p.add_argument("--beta", type=float, default=3.0, help="L2R beta [-] (default 3)")
    p.add_argument("--integrator", choices=INTEGRATORS, default="adaptive",
                   help="adaptive (exact step, default) or forward (eq 5.11, fixed --dn-cycles)")
    p.add_argument("--dn-cycles", type=float, default=100.0, help="forward: cycle jump dN_C (default 100)")
    p.add_argument("--forward-start", choices=FORWARD_STARTS, default=DEFAULT_FORWARD_START,
                   help="forward: cycle1 = eq 5.9 at N = 1 (thesis); jump = eq 5.7 at N = dN_C")
    p.add_argument("--tol", type=float, default=0.02,
                   help="adaptive: largest damage increment per step (default 0.02)")
    p.add_argument("--stop-ratio", type=float, default=0.4, help="stop at F/F0 <= this (default 0.4)")
    p.add_argument("--residual-stiffness", type=float, default=1e-6,
                   help="stiffness scale of D = 1 contacts (default 1e-6; 0 refuses singular systems)")
    p.add_argument("--max-steps", type=int, default=200_000, help="safety limit on damage steps")
    p.add_argument("--thickness", type=float, default=None, help="disk thickness t [m] (default: the packing's)")
    p.add_argument("--out", required=True, help="output netCDF file")


def add_run4pb_arguments(p):
    _law_arguments(p)
    p.add_argument("--span", type=float, default=0.2, help="distance A between adjacent supports [m]")
    p.add_argument("--overhang", type=float, default=0.015, help="x of the first support [m]")
    p.add_argument("--support-length", type=float, default=0.010, help="support group length along x [m]")
    p.add_argument("--support-band", type=float, default=0.006, help="support group height across y [m]")
    p.add_argument("--zone-length", type=float, default=0.010, help="damage-free zone length along x [m]")
    p.add_argument("--zone-height", type=float, default=0.015, help="damage-free zone height across y [m]")
    p.add_argument("--young", type=float, default=11e9,
                   help="E [Pa] of the beam-theory comparison force (default 11 GPa, the thesis's)")


def add_runtc_arguments(p):
    _law_arguments(p)
    p.add_argument("--band", type=float, default=None,
                   help="end groups: particles whose edge is within this of the end [m] (default 0.5 r_mean)")


def _params(args):
    return FatigueParams(c=args.c, alpha=args.alpha, beta=args.beta, integrator=args.integrator,
                         dn_cycles=args.dn_cycles, tol=args.tol, stop_ratio=args.stop_ratio,
                         residual_stiffness=args.residual_stiffness, max_steps=args.max_steps,
                         forward_start=args.forward_start).validate()


def _load(args):
    from dem.packing import load_packing

    if not Path(args.packing).is_file():
        raise ConfigError(f"--packing {str(args.packing)!r}: no such file")
    pk = load_packing(args.packing)
    seed = pk.params.get("seed", pk.stats.get("seed"))
    seed = int(seed) if seed is not None else -1
    p = pk.particles
    if args.thickness is not None:
        if not (args.thickness > 0 and math.isfinite(args.thickness)):
            raise ConfigError(f"--thickness = {args.thickness!r} m; it must be > 0")
        p.thickness = float(args.thickness)
    return pk, p, seed


def _dataset(res, info, args, seed, title, command, extra=None):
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
    for lvl in (0.7, 0.4):
        snap = res.snapshots.get(lvl)
        data[f"damage_{lvl}"] = (("contact",), snap[1] if snap else np.full(c.m, np.nan), {"units": "1"})
        data[f"cycles_{lvl}"] = ((), float(res.cycles_at(lvl)), {"units": "cycles"})
    for k, v in (extra or {}).items():
        data[k] = ((), float(v))
    pr = res.params
    attrs = {"title": title, "seed": int(seed), "e_cmod": args.e_cmod, "k_ratio": args.k_ratio,
             "eps_max": args.eps_max, "direction": args.direction, "c": pr.c, "alpha": pr.alpha, "beta": pr.beta,
             "integrator": pr.integrator, "dn_cycles": pr.dn_cycles, "tol": pr.tol, "stop_ratio": pr.stop_ratio,
             "forward_start": pr.forward_start, "residual_stiffness": pr.residual_stiffness,
             "stopped_by": res.stopped_by, "n_solves": res.n_solves, "n_factorisations": res.n_factorisations,
             "n_particles": int(info["n_particles"]), "n_removed": int(info["n_removed"]),
             "n_contacts": int(info["n_contacts"]), "thickness": float(p.thickness),
             "r_mean": float(np.mean(p.r))}
    ds = xr.Dataset(data, attrs=attrs)
    config = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    ds.attrs.update(provenance(config, seed, command))
    return ds


def run4pb_main(args) -> int:
    from dem.experiments.fatigue4pb import setup_4pb
    from dem.solver.fatigue_cycles import run_fatigue
    from dem.io import write_netcdf
    from dem.specimens.beam import beam_theory_force, timoshenko_force

    params = _params(args)
    pk, p, seed = _load(args)
    layout = {"length": float(pk.width), "height": float(pk.height), "span": args.span,
              "overhang": args.overhang, "support_length": args.support_length,
              "support_band": args.support_band, "zone_length": args.zone_length, "zone_height": args.zone_height}
    problem, info = setup_4pb(p, e_cmod=args.e_cmod, k_ratio=args.k_ratio, eps_max=args.eps_max,
                              direction=args.direction, layout=layout)
    res = run_fatigue(problem, params)
    h, a = layout["height"], layout["span"]
    f_eb = beam_theory_force(args.young, p.thickness, h, a, args.eps_max)
    extra = {"delta_v": info["delta_v"], "F_beam_theory": f_eb,
             "F_timoshenko": timoshenko_force(args.young, 0.34, p.thickness, h, a, args.eps_max),
             **{f"support{k + 1}_count": n for k, n in enumerate(info["support_counts"])},
             "n_damage_free": info["n_damage_free"]}  # run times go to the log only (bit-identical outputs)
    ds = _dataset(res, info, args, seed, "4-point-bending fatigue test, L2R (thesis Section 5.5)", "fatigue-4pb",
                  extra)
    ds.attrs.update({k: v for k, v in layout.items()})
    write_netcdf(ds, args.out)
    print(f"wrote {args.out}: F_v0 = {res.force[0]:.6g} N ({res.force[0] / f_eb:.4f} of beam theory), "
          f"N(F/F0={params.stop_ratio}) = {res.cycles_to_stop:.6g}, {res.n_solves} solves, "
          f"{res.wall_s:.1f} s ({res.cpu_s:.1f} s CPU), supports {info['support_counts']}, stopped by {res.stopped_by}", file=sys.stderr)
    return 0 if res.stopped_by == "stop_ratio" else 1


def runtc_main(args) -> int:
    from dem.experiments.tension_compression import curvature_phases, setup_tc
    from dem.solver.fatigue_cycles import run_fatigue
    from dem.io import write_netcdf

    params = _params(args)
    _, p, seed = _load(args)
    problem, info = setup_tc(p, e_cmod=args.e_cmod, k_ratio=args.k_ratio, eps_max=args.eps_max,
                             direction=args.direction, band=args.band)
    res = run_fatigue(problem, params)
    n_ph, where = curvature_phases(res.n_cycles, res.ratio)
    extra = {"delta_h": info["delta_h"], "width": info["width"], "length": info["length"], "n_phases": n_ph}
    ds = _dataset(res, info, args, seed, "Tension-compression fatigue test, L2R (thesis Section 5.4)", "fatigue-tc",
                  extra)
    ds.attrs["curvature_changes_cycles"] = json.dumps(where)
    write_netcdf(ds, args.out)
    print(f"wrote {args.out}: F_h0 = {res.force[0]:.6g} N, N(F/F0={params.stop_ratio}) = {res.cycles_to_stop:.6g}, "
          f"{n_ph} phases (curvature changes at N = {where}), {res.n_solves} solves, {res.wall_s:.1f} s",
          file=sys.stderr)
    return 0 if res.stopped_by == "stop_ratio" else 1


# ---------------------------------------------------------------------------------------------- aggregate
def add_aggregate_arguments(p):
    p.add_argument("--out", required=True, help="aggregated netCDF (dims run x step)")
    p.add_argument("--metrics", required=True, help="scorecard metrics JSON (row id -> number)")
    p.add_argument("--spec", required=True,
                   help="JSON: the role of each run tag: {'default': tag, 'minus': tag, 'r29': tag, 'eps115': "
                        "tag, 'default_seeds': [tags], 'eps115_seeds': [tags], 'r29_seeds': [tags] (the same "
                        "beam on several packings: seed ensembles), 'dnc': {dN: tag}, 'c': {C: tag}, "
                        "'eps': {eps: tag}, 'tc': [tags], 'calibration': {eps: [tags]}} (missing roles give no "
                        "metric)")
    p.add_argument("--young", type=float, default=11e9, help="E [Pa] of the beam-theory force (default 11 GPa)")
    p.add_argument("runs", nargs="+", help="run netCDF files; the tag of a run is its file name without .nc")


def _read_runs(paths):
    import xarray as xr

    runs = {}
    for path in paths:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"run file {str(path)!r}: no such file")
        with xr.open_dataset(p, engine="h5netcdf") as d:
            runs[p.stem] = d.load()
    return runs


def _curve(ds):
    return ds["n_cycles"].values, ds["ratio"].values


def fatigue_metrics(runs, spec, young=11e9):
    """Scorecard metrics (config/reference.yaml ids fatigue.*) and supplementary figures, from run datasets
    keyed by tag and the role spec (see ``fatigue-aggregate --spec``).

    fatigue.Fv0_vs_beam, fatigue.N04_150, fatigue.N04_115 and fatigue.N04_150_r2.9 are seed ensembles
    (dem.ensemble) over the beams of the roles default_seeds, eps115_seeds and r29_seeds (one packing each),
    else the single run of default, eps115, r29. The sweeps' rows are one packing's (the role default's): the
    symmetry and the collapses are identities of the law on any one packing, and the Delta_N_C ratios compare
    runs on the same packing, so a seed spread would only repeat them."""
    from dem.analysis.beam import collapse_spread, curve_difference, mean_at_equal_ratio
    from dem.ensemble import ensemble

    m = {}

    def get(tag):
        if tag not in runs:
            raise ConfigError(f"--spec names run {tag!r}, which is not among the run files")
        return runs[tag]

    def fv0_over_beam(d):
        h, a, t = float(d.attrs["height"]), float(d.attrs["span"]), float(d.attrs["thickness"])
        return float(d["F0"]) / (2.0 * young * t * h**3 / 12.0 * float(d.attrs["eps_max"]) / (a * h))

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
            dm = get(spec["minus"])
            m["fatigue.symmetry"] = curve_difference(*_curve(d), *_curve(dm))
    dnc = {float(k): v for k, v in (spec.get("dnc") or {}).items()}
    if 100.0 in dnc:
        n100 = float(get(dnc[100.0])["cycles_to_stop"])
        diffs = [abs(float(get(t)["cycles_to_stop"]) / n100 - 1) for k, t in dnc.items() if k < 1000 and k != 100]
        if diffs:
            m["fatigue.dNc_stable"] = max(diffs)
        for k, t in dnc.items():
            m[f"fatigue.dNc{k:g}.life_over_dNc100"] = float(get(t)["cycles_to_stop"]) / n100
        if n_default is not None:
            m["fatigue.forward100_over_adaptive"] = n100 / n_default
    if n_default is not None:
        for k, t in (spec.get("dnc_cycle1") or {}).items():
            m[f"fatigue.dNc{float(k):g}_cycle1.life_over_adaptive"] = (float(get(t)["cycles_to_stop"])
                                                                      / n_default)
    cs = {float(k): v for k, v in (spec.get("c") or {}).items()}
    if len(cs) >= 2:
        m["fatigue.C_collapse"] = collapse_spread([_curve(get(t)) for t in cs.values()], list(cs))
    cf = {float(k): v for k, v in (spec.get("c_forward") or {}).items()}
    if len(cf) >= 2:   # the thesis's scheme: the collapse is only approximate (Figure 5.14a)
        m["fatigue.C_collapse_forward"] = collapse_spread([_curve(get(t)) for t in cf.values()], list(cf))
    es = {float(k): v for k, v in (spec.get("eps") or {}).items()}
    if len(es) >= 2:
        beta = float(get(next(iter(es.values()))).attrs["beta"])
        m["fatigue.eps_collapse"] = collapse_spread([_curve(get(t)) for t in es.values()],
                                                    [e ** (1 + beta) for e in es])
        if 115e-6 in es and 150e-6 in es:
            n115 = float(get(es[115e-6])["cycles_to_stop"])
            n150 = float(get(es[150e-6])["cycles_to_stop"])
            m["fatigue.life_ratio_115_150"] = n115 / n150
    tcs = spec.get("tc") or []
    if tcs:
        phases = [int(get(t)["n_phases"]) for t in tcs]
        m["fatigue.three_phases_tc"] = float(np.bincount(phases).argmax())
        for k, t in enumerate(tcs):
            m[f"fatigue.tc{k + 1}.n_phases"] = float(phases[k])
            m[f"fatigue.tc{k + 1}.N04"] = float(get(t)["cycles_to_stop"])
    for eps, tags in (spec.get("calibration") or {}).items():
        curves = [_curve(get(t)) for t in tags]
        m[f"fatigue.calibration.N04_{float(eps) * 1e6:g}"] = float(mean_at_equal_ratio(curves, [0.4])[0])
    return m


def aggregate_main(args) -> int:
    import xarray as xr

    from dem.io import atomic_path, write_netcdf
    from dem.provenance import provenance

    try:
        spec = json.loads(args.spec)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--spec is not JSON: {e}") from None
    runs = _read_runs(args.runs)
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
                                                "spec": args.spec})
    ds.attrs.update(provenance({"spec": spec, "runs": list(args.runs)}, None, "fatigue-aggregate"))
    metrics = fatigue_metrics(runs, spec, args.young)
    write_netcdf(ds, args.out)
    with atomic_path(args.metrics) as tmp:
        Path(tmp).write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    def show(v):
        return f"{v['mean']:.6g} +- {v['std'] or 0:.3g} (n = {v['n']})" if isinstance(v, dict) else f"{v:.6g}"

    print(f"wrote {args.out} ({len(tags)} runs) and {args.metrics}: " + ", ".join(
        f"{k} = {show(v)}" for k, v in sorted(metrics.items()) if k.count(".") == 1), file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--spec", required=True, help="the JSON of fatigue-aggregate --spec (plus 'alpha', 'beta')")
    p.add_argument("--outdir", required=True, help="directory of the PNG files")
    p.add_argument("runs", nargs="+", help="run netCDF files")


def draw_damage_network(ax, ds, damage, title=""):
    """Damage map as a coloured contact network (Figures 5.9, 5.21, 5.23): each bond a segment between the
    two centres, coloured by D (0 light grey to 1 black-red), damage-free contacts dotted blue. Lengths mm."""
    from matplotlib.collections import LineCollection

    x, y = ds["x"].values * 1e3, ds["y"].values * 1e3
    i, j = ds["contact_i"].values, ds["contact_j"].values
    seg = np.stack([np.column_stack([x[i], y[i]]), np.column_stack([x[j], y[j]])], axis=1)
    d = np.nan_to_num(np.asarray(damage, float))
    order = np.argsort(d)
    lc = LineCollection(seg[order], array=d[order], cmap="inferno_r", norm=None, linewidths=0.3 + 1.2 * d[order])
    lc.set_clim(0.0, 1.0)
    ax.add_collection(lc)
    if "active" in ds:
        off = ds["active"].values == 0
        ax.plot(ds["contact_x"].values[off] * 1e3, ds["contact_y"].values[off] * 1e3, ".", ms=1, color="C0")
    ax.set_xlim(x.min() - 2, x.max() + 2)
    ax.set_ylim(y.min() - 2, y.max() + 2)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    if title:
        ax.set_title(title, fontsize=8)
    return lc


def figures_main(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dem.analysis.beam import mean_at_equal_ratio, normalised_cycles
    from dem.io import atomic_path
    from dem.laws import l2r

    spec = json.loads(args.spec)
    runs = _read_runs(args.runs)
    out = Path(args.outdir)
    written = []

    def save(fig, name):
        fig.tight_layout()
        with atomic_path(out / name) as tmp:
            fig.savefig(tmp, dpi=130, format="png")
        plt.close(fig)
        written.append(name)

    def group(key):
        return {float(k): runs[v] for k, v in (spec.get(key) or {}).items() if v in runs}

    def law_curve(ax, c, a, b, eps, n_max, **kw):
        n = np.linspace(0, n_max, 400)
        ax.plot(n, [1 - l2r.damage_constant_strain(v, eps, c, a, b) for v in n], **kw)

    # Figures 5.13, 5.14: dN_C and C
    dnc, cs = group("dnc"), group("c")
    if dnc or cs:
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        for k, d in sorted(dnc.items()):
            axs[0].plot(d["n_cycles"], d["ratio"], label=f"forward, $\\Delta N_C$ = {k:g}")
        for k, d in sorted(group("dnc_cycle1").items()):
            axs[0].plot(d["n_cycles"], d["ratio"], ":", label=f"forward (start eq 5.9 at N = 1), $\\Delta N_C$ = {k:g}")
        if spec.get("default") in runs:
            d = runs[spec["default"]]
            axs[0].plot(d["n_cycles"], d["ratio"], "k--", label=f"adaptive, tol {d.attrs['tol']:g}")
        for k, d in sorted(cs.items()):
            axs[1].plot(d["n_cycles"], d["ratio"], label=f"C = {k:g}")
            axs[2].plot(d["n_cycles"] * k, d["ratio"], label=f"C = {k:g}")
        for k, d in sorted(group("c_forward").items()):
            axs[2].plot(d["n_cycles"] * k, d["ratio"], ":", label=f"C = {k:g}, forward")
        for ax, xl, t in zip(axs, ("$N_C$", "$N_C$", "$N_C C$"), ("5.13a", "5.13b", "5.14a")):
            ax.set_xlabel(xl)
            ax.set_ylabel("$F_v/F_{v0}$")
            ax.set_title(f"cf. thesis Figure {t}", fontsize=8)
            ax.legend(fontsize=7)
        save(fig, "fatigue_dnc_c.png")
    # Figures 5.15-5.20: alpha, beta, eps with the constant-strain law and N_C,norm
    for key, name, figs in (("alpha", "alpha", "5.15/5.16"), ("beta", "beta", "5.17/5.18"),
                            ("eps", "eps_max", "5.19/5.20")):
        g = group(key)
        if not g:
            continue
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        for k, d in sorted(g.items()):
            c, a, b = float(d.attrs["c"]), float(d.attrs["alpha"]), float(d.attrs["beta"])
            eps_law = 1e-4 if key != "eps" else k
            n_law = (1 + b) / ((1 - a) * c * eps_law ** (1 + b))
            law_curve(axs[0], c, a, b, eps_law, n_law, label=f"{name} = {k:g}")
            n, r = d["n_cycles"].values, d["ratio"].values
            axs[1].plot(n, r, label=f"{name} = {k:g}")
            if key == "eps":
                axs[2].plot(n * k ** (1 + b), r, label=f"{name} = {k:g}")
            else:
                axs[2].plot(normalised_cycles(n, r), r, label=f"{name} = {k:g}")
        axs[0].set_ylabel("$1 - D$ (single contact, eq 5.7)")
        eps_lab = "1e-4" if key != "eps" else "$\\varepsilon_{max}$"
        axs[0].set_title("constant strain $\\varepsilon_a$ = " + eps_lab, fontsize=8)
        axs[1].set_ylabel("$F_v/F_{v0}$")
        axs[2].set_ylabel("$F_v/F_{v0}$")
        axs[0].set_xlabel("$N_C$")
        axs[1].set_xlabel("$N_C$")
        axs[2].set_xlabel("$\\varepsilon_{max}^{1+\\beta} N_C$" if key == "eps" else "$N_{C,norm}$ (eq 5.16)")
        axs[1].set_title(f"4PB, cf. thesis Figures {figs}", fontsize=8)
        for ax in axs:
            ax.legend(fontsize=7)
        save(fig, f"fatigue_{key}.png")
    # Figure 5.11: symmetry
    if spec.get("default") in runs and spec.get("minus") in runs:
        fig, ax = plt.subplots(figsize=(5, 3.8))
        for tag, lab, st in ((spec["default"], "$+\\delta_v$", "-"), (spec["minus"], "$-\\delta_v$", "--")):
            ax.plot(runs[tag]["n_cycles"], runs[tag]["ratio"], st, label=lab)
        ax.set_xlabel("$N_C$")
        ax.set_ylabel("$F_v/F_{v0}$")
        ax.set_title("cf. thesis Figure 5.11", fontsize=8)
        ax.legend()
        save(fig, "fatigue_symmetry.png")
    # Figures 5.8, 5.9: tension-compression
    tcs = [runs[t] for t in (spec.get("tc") or []) if t in runs]
    if tcs:
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        d0 = tcs[0]
        c, a, b, e = (float(d0.attrs[k]) for k in ("c", "alpha", "beta", "eps_max"))
        law_curve(axs[0], c, a, b, e, (1 + b) / ((1 - a) * c * e ** (1 + b)), color="k")
        axs[0].set_xlabel("$N_C$")
        axs[0].set_ylabel("$1 - D$ (eq 5.7)")
        axs[0].set_title("cf. thesis Figure 5.8a", fontsize=8)
        for k, d in enumerate(tcs):
            axs[1].plot(d["n_cycles"], d["ratio"], label=f"sample {k + 1} ({int(d['n_phases'])} phases)")
        axs[1].set_xlabel("$N_C$")
        axs[1].set_ylabel("$F_h/F_{h0}$")
        axs[1].set_title("cf. thesis Figure 5.8b", fontsize=8)
        axs[1].legend(fontsize=7)
        save(fig, "fatigue_tc.png")
        fig, axs = plt.subplots(3, 1, figsize=(8, 7))
        for ax, (lab, dmg) in zip(axs, (("intact", np.zeros(d0.sizes["contact"])),
                                        ("F/F0 = 0.7", d0["damage_0.7"].values),
                                        ("F/F0 = 0.4", d0["damage_0.4"].values))):
            lc = draw_damage_network(ax, d0, dmg, f"sample 1, {lab}")
        fig.colorbar(lc, ax=axs, label="D", shrink=0.6)
        with atomic_path(out / "fatigue_tc_damage.png") as tmp:
            fig.savefig(tmp, dpi=150, format="png")
        plt.close(fig)
        written.append("fatigue_tc_damage.png")
    # Figures 5.12, 5.21, 5.23: damage maps of beams
    maps = [(spec.get("default"), "0.7"), (spec.get("default"), "0.4"), (spec.get("eps115"), "0.4"),
            (spec.get("r29"), "0.4")]
    maps = [(t, lv) for t, lv in maps if t in runs]
    if maps:
        fig, axs = plt.subplots(len(maps), 1, figsize=(10, 2.6 * len(maps)))
        axs = np.atleast_1d(axs)
        for ax, (t, lv) in zip(axs, maps):
            d = runs[t]
            lc = draw_damage_network(ax, d, d[f"damage_{lv}"].values,
                                     f"{t}: F_v/F_v0 = {lv} at N_C = {float(d['cycles_' + lv]):.4g}, "
                                     f"eps_max = {float(d.attrs['eps_max']) * 1e6:g} um/m")
        fig.colorbar(lc, ax=list(axs), label="D", shrink=0.6)
        with atomic_path(out / "fatigue_damage_maps.png") as tmp:
            fig.savefig(tmp, dpi=150, format="png")
        plt.close(fig)
        written.append("fatigue_damage_maps.png")
    # Figures 5.22, 5.24: calibration, mean curves at equal F/F0
    cal = spec.get("calibration") or {}
    if cal:
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        levels = np.linspace(0.99, 0.4, 60)
        for k, (eps, tags) in enumerate(sorted(cal.items(), key=lambda kv: float(kv[0]))):
            curves = [_curve(runs[t]) for t in tags if t in runs]
            if not curves:
                continue
            for n, r in curves:
                axs[0].plot(n, r, color=f"C{k}", lw=0.5, alpha=0.5)
            nm = mean_at_equal_ratio(curves, levels)
            e = float(eps)
            b = float(runs[tags[0]].attrs["beta"])
            axs[0].plot(nm, levels, color=f"C{k}", lw=2, label=f"{e * 1e6:g} um/m (mean of {len(curves)})")
            axs[1].plot(nm * e ** (1 + b), levels, color=f"C{k}", lw=2, label=f"{e * 1e6:g} um/m")
        axs[0].set_xlabel("$N_C$")
        axs[1].set_xlabel("$\\varepsilon_{max}^{1+\\beta} N_C$")
        for ax in axs:
            ax.set_ylabel("$F_v/F_{v0}$")
            ax.legend(fontsize=7)
        axs[0].set_title("calibration C = 8.7e8, cf. thesis Figures 5.22, 5.24 (DEM only)", fontsize=8)
        save(fig, "fatigue_calibration.png")
    print(f"wrote {len(written)} figures to {out}: {', '.join(written)}", file=sys.stderr)
    return 0
