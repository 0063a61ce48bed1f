"""``python -m dem wst-cohesive-figures``: the DEM side of thesis Figures 4.6, 4.7, 4.12-4.14b, 4.19a-4.21a, 4.23
and 4.25 (dem.analysis.wst_cohesive_figures) from the runs and mean curves of the cohesive and interface WSTs.

  python -m dem wst-cohesive-figures --outdir DIR [--rate RUN.nc ...] [--size RUN.nc ...] [--default-runs ...]
                                     [--sweep NAME=MEAN.nc ...] [--dtt RUN.nc ...] [--dtt-reference IM_FIT.json]
"""
from __future__ import annotations

import math


def add_figures_arguments(p):
    p.add_argument("--outdir", required=True)
    p.add_argument("--rate", nargs="*", default=[], help="rate-check runs (Figure 4.6)")
    p.add_argument("--size", nargs="*", default=[], help="size-check runs (Figure 4.7)")
    p.add_argument("--default-runs", nargs="*", default=[], help="runs of the default interface point "
                   "(Figures 4.12, 4.13, 4.14b)")
    p.add_argument("--sweep", nargs="*", default=[], metavar="NAME=MEAN.nc",
                   help="mean curves of the sweeps, NAME in E, Sigma, G, w (Figures 4.19a-4.21a, 4.23)")
    p.add_argument("--dtt", nargs="*", default=[], help="DTT runs (Figure 4.25)")
    p.add_argument("--dtt-reference", default=None, help="IM fit (im_fit.json) of the WST point whose "
                   "interface the DTT carries: its homogeneous IM (every spring at the same opening) is drawn "
                   "beside the DTT curves (Figure 4.25)")
    p.add_argument("--wedge-angle-deg", type=float, default=None,
                   help="full wedge angle [deg] of the runs' servo (default: the library's, 14 deg)")


def figures_main(args) -> int:
    from dem.analysis.wst_cohesive_figures import figures

    kw = {} if args.wedge_angle_deg is None else {"wedge_half_angle": 0.5 * math.radians(args.wedge_angle_deg)}
    figures(args.outdir, rate=args.rate, size=args.size, default_runs=args.default_runs, sweep=args.sweep,
            dtt=args.dtt, dtt_reference=args.dtt_reference, **kw)
    return 0
