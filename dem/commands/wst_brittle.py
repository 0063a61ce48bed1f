"""Brittle wedge-splitting tests (thesis 3.6) against LEFM (eq 3.20, 3.21).

  python -m dem wst-brittle --packing P.h5 --a-over-b 0.5 --e-cmod E --k-ratio K --fn-max F --fs-max F
                            [--solver quasi-static|explicit] [--v-h V] [geometry options] --out RUN.nc
  python -m dem wst-brittle-aggregate --crack-fit fit.json --out wst_brittle.nc --metrics metrics.json RUN.nc ...
  python -m dem wst-brittle-figures --data wst_brittle.nc --outdir results/figures

The LEFM prediction uses K_IC from eq 3.19 with *this repository's* beta (from the cracked-plate fit) and
E' = the plane 2D modulus of the uncracked plates. The thesis prints K_IC = 2.0 (and 2.1) MPa m^0.5 for
this case, which does not follow from eq 3.19 with its own numbers (6 kN, R = 1.5 mm, beta = 1.29 give
about 0.2 MPa m^0.5); we use the computed value.

``--solver``: ``explicit`` (the reference, :func:`dem.experiments.wst.run_brittle_wst`, opened at ``--v-h``)
or ``quasi-static`` (the sequentially linear solver, :mod:`dem.experiments.wst_quasi_static`: no time, no
rate, no damping); both write the same variables (:func:`dem.analysis.wst_brittle.run_dataset`). The
analysis is :mod:`dem.analysis.wst_brittle`.
"""
from __future__ import annotations

import sys

from dem.commands import add_damping_arguments, explicit_only, require_positive
from dem.commands.cracked_plate import add_solver_argument, add_start_argument

#: the options only the explicit engine has: name -> (default, why)
EXPLICIT_ONLY = {"v_h": (1e-4, "an opening rate"), "alpha": (0.7, "velocity-dependent local damping"),
                 "beta_visc": (0.0, "velocity-dependent contact dashpots"), "record_every": (200, "time-step records"),
                 "start_fraction": (0.0, "the start of a time run")}


def _geometry_args(p):
    from dem.specimens.wst import WSTGeometry

    d = WSTGeometry()
    p.add_argument("--width", type=float, default=None, help="specimen width [m] (default: the packing's)")
    p.add_argument("--height", type=float, default=None, help="specimen height [m] (default: the packing's)")
    p.add_argument("--groove-width", type=float, default=d.groove_width, help="groove width [m]")
    p.add_argument("--groove-depth", type=float, default=d.groove_depth, help="groove depth [m]")
    p.add_argument("--support-width", type=float, default=d.support_width, help="bottom support width [m]")
    p.add_argument("--loading", choices=("load_line", "groove_face"), default=d.loading,
                   help="loading groups: short groups at the load line (arms free to rotate) or the whole "
                        "groove faces, rigid")
    p.add_argument("--load-line-depth", type=float, default=None,
                   help="load line depth below the top face [m] (default: half the groove depth)")
    p.add_argument("--plate-height", type=float, default=None,
                   help="height of each load-line group [m] (default: 6 mean radii)")


def add_run_arguments(p):
    p.add_argument("--packing", required=True)
    p.add_argument("--a-over-b", type=float, required=True, help="initial crack ratio a/b [-]")
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus [Pa]")
    p.add_argument("--k-ratio", type=float, required=True, help="kn/ks [-]")
    p.add_argument("--fn-max", type=float, required=True, help="normal bond strength [N]")
    p.add_argument("--fs-max", type=float, required=True, help="shear bond strength [N]")
    add_solver_argument(p)
    p.add_argument("--v-h", type=float, default=None, help="explicit: opening rate of the plates [m/s] (default 1e-4)")
    add_damping_arguments(p)
    p.set_defaults(alpha=None, beta_visc=None)   # explicit defaults 0.7 and 0 (EXPLICIT_ONLY)
    p.add_argument("--stop-fraction", type=float, default=0.2, help="stop when F_h < this x F_h,max")
    p.add_argument("--record-every", type=int, default=None, help="explicit: steps between records (default 200)")
    add_start_argument(p, "opening")
    _geometry_args(p)
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def run_main(args) -> int:
    from dem.analysis.wst_brittle import run_dataset
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.specimens.wst import WSTGeometry

    explicit_only(args, "wst_brittle.solver", EXPLICIT_ONLY)
    require_positive(args, "e_cmod", "k_ratio", "fn_max", "fs_max")
    pk = load_packing(args.packing)
    g = WSTGeometry(width=args.width or pk.width, height=args.height or pk.height, groove_width=args.groove_width,
                    groove_depth=args.groove_depth, support_width=args.support_width, loading=args.loading,
                    load_line_depth=args.load_line_depth, plate_height=args.plate_height)
    law = dict(e_cmod=args.e_cmod, k_ratio=args.k_ratio, fn_max=args.fn_max, fs_max=args.fs_max,
               stop_fraction=args.stop_fraction)
    if args.solver == "explicit":
        from dem.experiments.wst import run_brittle_wst

        require_positive(args, "v_h")
        res = run_brittle_wst(pk.particles, g, args.a_over_b, v_h=args.v_h, alpha=args.alpha,
                              beta_visc=args.beta_visc, record_every=args.record_every,
                              progress=False if args.quiet else None, start_fraction=args.start_fraction, **law)
        counters = {"steps": int(res.n_steps), "breaks": len(res.breaks["step"])}
    else:
        from dem.experiments.wst_quasi_static import brittle_wst_quasi_static

        qs = brittle_wst_quasi_static(pk.particles, g, args.a_over_b, **law)
        res = qs.as_wst_result()
        counters = {"breaks": len(res.breaks["step"]), **qs.rupture.counters()}
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    ds = run_dataset(res, cfg, a_over_b=args.a_over_b, fn_max=args.fn_max, seed=seed,
                     solver=args.solver.replace("-", "_"), counters=counters)
    write_netcdf(ds, args.out)
    print(f"a/b = {args.a_over_b:g}  F_max = {res.f_max:.4g} N  solver = {args.solver}  "
          + "  ".join(f"{k} = {v}" for k, v in counters.items()) + f"  wall = {res.wall_s:.1f} s", file=sys.stderr)
    return 0


def add_aggregate_arguments(p):
    p.add_argument("--crack-fit", required=True, help="fit.json of the cracked-plate campaign (beta, E_2d)")
    p.add_argument("--out", required=True)
    p.add_argument("--metrics", required=True)
    p.add_argument("--rate-check", nargs="+", metavar="RUN.nc", default=None,
                   help="pairs RUN.nc RUN_CHECK.nc: a campaign specimen and the same specimen by the explicit "
                        "engine at half the campaign's rate (the quasi-static check); the metric is the worst")
    p.add_argument("runs", nargs="+")


def aggregate_main(args) -> int:
    from dem.analysis.wst_brittle import aggregate
    from dem.io import write_json, write_netcdf

    ds, metrics = aggregate(args.runs, args.crack_fit, args.rate_check)
    write_netcdf(ds, args.out)
    write_json(args.metrics, metrics)
    return 0


def add_figures_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--outdir", required=True)


def figures_main(args) -> int:
    from pathlib import Path

    from dem.analysis.wst_brittle import broken_figure, lefm_figure

    runs = lefm_figure(args.data, Path(args.outdir) / "wst_brittle_lefm.png")
    broken_figure(runs[0], Path(args.outdir) / "wst_brittle_broken.png")
    return 0
