"""Fatigue commands (thesis Sections 5.4-5.7): ``fatigue-4pb``, ``fatigue-tc``, ``fatigue-aggregate``,
``fatigue-figures``. The run datasets, the aggregate and the metrics: :mod:`dem.analysis.fatigue`; the
figures: :mod:`dem.analysis.fatigue_figures`.

Examples::

    python -m dem fatigue-4pb --packing beam.h5 --e-cmod 2e10 --k-ratio 4.5 --eps-max 150e-6 --out run.nc
    python -m dem fatigue-tc --packing bar.h5 --e-cmod 2e10 --k-ratio 4.5 --out tc.nc
    python -m dem fatigue-aggregate --spec SPEC_JSON --out fatigue.nc --metrics metrics.json RUN.nc ...
    python -m dem fatigue-figures --spec SPEC_JSON --outdir figures/ RUN.nc ...
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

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


def _settings(args):
    """The run's CLI options (recorded in its provenance)."""
    return {k: v for k, v in vars(args).items() if not k.startswith("_")}


def run4pb_main(args) -> int:
    from dem.analysis.fatigue import run_dataset
    from dem.experiments.fatigue4pb import setup_4pb
    from dem.io import write_netcdf
    from dem.solver.fatigue_cycles import run_fatigue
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
    ds = run_dataset(res, info, _settings(args), seed, "4-point-bending fatigue test, L2R (thesis Section 5.5)",
                     "fatigue-4pb", extra)
    ds.attrs.update({k: v for k, v in layout.items()})
    write_netcdf(ds, args.out)
    print(f"wrote {args.out}: F_v0 = {res.force[0]:.6g} N ({res.force[0] / f_eb:.4f} of beam theory), "
          f"N(F/F0={params.stop_ratio}) = {res.cycles_to_stop:.6g}, {res.n_solves} solves, "
          f"{res.wall_s:.1f} s ({res.cpu_s:.1f} s CPU), supports {info['support_counts']}, "
          f"stopped by {res.stopped_by}", file=sys.stderr)
    return 0 if res.stopped_by == "stop_ratio" else 1


def runtc_main(args) -> int:
    from dem.analysis.fatigue import run_dataset
    from dem.experiments.tension_compression import curvature_phases, setup_tc
    from dem.io import write_netcdf
    from dem.solver.fatigue_cycles import run_fatigue

    params = _params(args)
    _, p, seed = _load(args)
    problem, info = setup_tc(p, e_cmod=args.e_cmod, k_ratio=args.k_ratio, eps_max=args.eps_max,
                             direction=args.direction, band=args.band)
    res = run_fatigue(problem, params)
    n_ph, where = curvature_phases(res.n_cycles, res.ratio)
    extra = {"delta_h": info["delta_h"], "width": info["width"], "length": info["length"], "n_phases": n_ph}
    ds = run_dataset(res, info, _settings(args), seed, "Tension-compression fatigue test, L2R (thesis Section 5.4)",
                     "fatigue-tc", extra)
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
    """tag (file name without .nc) -> loaded run dataset."""
    import xarray as xr

    runs = {}
    for path in paths:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"run file {str(path)!r}: no such file")
        with xr.open_dataset(p, engine="h5netcdf") as d:
            runs[p.stem] = d.load()
    return runs


def _spec(text):
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--spec is not JSON: {e}") from None


def aggregate_main(args) -> int:
    from dem.analysis.fatigue import aggregate
    from dem.io import write_json, write_netcdf
    from dem.provenance import provenance

    spec = _spec(args.spec)
    ds, metrics = aggregate(_read_runs(args.runs), spec, args.young)
    ds.attrs.update(provenance({"spec": spec, "runs": list(args.runs)}, None, "fatigue-aggregate"))
    write_netcdf(ds, args.out)
    write_json(args.metrics, metrics)

    def show(v):
        return f"{v['mean']:.6g} +- {v['std'] or 0:.3g} (n = {v['n']})" if isinstance(v, dict) else f"{v:.6g}"

    print(f"wrote {args.out} ({ds.sizes['run']} runs) and {args.metrics}: " + ", ".join(
        f"{k} = {show(v)}" for k, v in sorted(metrics.items()) if k.count(".") == 1), file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--spec", required=True, help="the JSON of fatigue-aggregate --spec (plus 'alpha', 'beta')")
    p.add_argument("--outdir", required=True, help="directory of the PNG files")
    p.add_argument("runs", nargs="+", help="run netCDF files")


def figures_main(args) -> int:
    from dem.analysis.fatigue_figures import figures

    written = figures(_read_runs(args.runs), _spec(args.spec), args.outdir)
    print(f"wrote {len(written)} figures to {args.outdir}: {', '.join(written)}", file=sys.stderr)
    return 0
