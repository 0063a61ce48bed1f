"""Commands that read cohesive WST and DTT runs (thesis 4.3.2, 4.4.2.1, 4.4.4): the mean curve of a point,
the loading-rate and particle-size checks, and the AC calibration from its measured ratios.

  python -m dem wst-cohesive-mean --out mean_curve.nc --metrics point.json RUN.nc ...
  python -m dem wst-cohesive-checks --rate RUN.nc ... --size RUN.nc ... --out checks.json --metrics m.json
  python -m dem wst-cohesive-calibrate --dtt RUN.nc ... --wst RUN.nc ... --calibration calibration.json
                                       --target-sigma S --target-gic G --out ac_contact.json --metrics m.json

The runs are written by ``python -m dem wst-cohesive`` (dem.commands.wst_cohesive); the analysis is
dem.analysis.wst_cohesive.
"""
from __future__ import annotations

from dem.commands import require_positive


# ------------------------------------------------------------------------------------------------ mean
def add_mean_arguments(p):
    p.add_argument("--out", required=True, help="mean_curve.nc")
    p.add_argument("--metrics", required=True, help="JSON of this point (G_IC, F_v/F_h band, peak)")
    p.add_argument("--points", type=int, default=400)
    p.add_argument("runs", nargs="+")


def mean_main(args) -> int:
    from dem.analysis.wst_cohesive import mean_point, read_curve
    from dem.io import write_json, write_netcdf
    from dem.provenance import provenance

    ds, metrics = mean_point([read_curve(r) for r in args.runs], args.points)
    ds.attrs.update(provenance({"runs": list(args.runs)}))
    write_netcdf(ds, args.out)
    write_json(args.metrics, metrics)
    return 0


# ------------------------------------------------------------------------------------------------ checks
def add_checks_arguments(p):
    p.add_argument("--rate", nargs="+", required=True, help="one run per loading rate (same specimen)")
    p.add_argument("--size", nargs="+", required=True, help="runs of several mean radii and seeds")
    p.add_argument("--out", required=True, help="checks.json (every number of the checks)")
    p.add_argument("--metrics", required=True)


def checks_main(args) -> int:
    from dem.analysis.wst_cohesive import checks, read_curve
    from dem.io import write_json

    out, metrics = checks([read_curve(r) for r in args.rate], [read_curve(r) for r in args.size])
    write_json(args.out, out)
    write_json(args.metrics, metrics)
    return 0


# ------------------------------------------------------------------------------------------------ calibration
def add_calibrate_arguments(p):
    p.add_argument("--dtt", nargs="+", required=True, help="AC direct tension runs (grip edges, no crack)")
    p.add_argument("--wst", nargs="+", required=True, help="AC wedge-splitting runs (no interface)")
    p.add_argument("--calibration", required=True, help="calibration.json of (E, nu) -> (E_cmod, k_ratio)")
    p.add_argument("--target-sigma", type=float, required=True, help="AC tensile strength Sigma^t [Pa]")
    p.add_argument("--target-gic", type=float, required=True, help="AC G_IC [N/m]")
    p.add_argument("--out", required=True, help="the AC contact parameters (JSON)")
    p.add_argument("--metrics", required=True)


def calibrate_main(args) -> int:
    """AC contact strength and energy from measured Sigma^t/sigma_n, G_IC/G_c (analysis.wst_cohesive.ac_calibration)."""
    from dem.analysis.wst_cohesive import ac_calibration, read_curve
    from dem.io import read_json, write_json

    require_positive(args, "target_sigma", "target_gic")
    calibration = read_json(args.calibration, "--calibration", numbers=("e_cmod", "k_ratio"))
    dtt, wst = ([read_curve(r)["attrs"] for r in runs] for runs in (args.dtt, args.wst))
    out, metrics = ac_calibration(dtt, wst, calibration, args.target_sigma, args.target_gic)
    write_json(args.out, out)
    write_json(args.metrics, metrics)
    return 0
