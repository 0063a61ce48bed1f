"""Commands of the interface WST campaign's numbers (thesis 4.4.2.2, eq 4.15; 4.4.4; 4.5).

  python -m dem wst-interface-metrics --servo-point point.json --points point.json ... --fast-runs RUN.nc ...
                                      --slow-runs RUN.nc ... [--dtt-runs RUN.nc ... --dtt-check-runs RUN.nc ...]
                                      [--wedge-angle-deg 14] --out metrics.json
  python -m dem wst-interface-table --points SWEEP=MEAN.nc=IM_FIT.json ... [--dtt RUN.nc ...]
                                    [--dtt-reference IM_FIT.json] --outdir DIR --metrics metrics_im.json

wst-interface-metrics: the F_v/F_h band of the servo check and of every sweep point, and the default point's
rate check (its runs at the campaign's rate against the servo check's runs at the thesis's 1 mm/s), and the
DTTs' (the campaign's DTTs against the explicit engine at the DTT rate check's rate).
wst-interface-table: Tables 4.1-4.4 (DEM inputs against the IM outputs fitted to the mean curves) with their
slopes through the origin, and the DTT's best crack length. The analysis is dem.analysis.wst_interface.
"""
from __future__ import annotations

import json
import math
from pathlib import Path


def add_arguments(p):
    p.add_argument("--servo-point", required=True, help="point.json of the servo check (the thesis's rate)")
    p.add_argument("--points", nargs="+", required=True, help="point.json of every sweep point")
    p.add_argument("--fast-runs", nargs="+", required=True, help="the default point's runs at the campaign rate")
    p.add_argument("--slow-runs", nargs="+", required=True, help="the servo check's runs (same specimens)")
    p.add_argument("--dtt-runs", nargs="*", default=[], help="the campaign's DTTs of the DTT rate check's specimens")
    p.add_argument("--dtt-check-runs", nargs="*", default=[], help="the DTT rate check's explicit runs (same specimens)")
    p.add_argument("--wedge-angle-deg", type=float, default=None,
                   help="full wedge angle phi [deg] of the runs' servo: the band is read against tan(phi / 2) "
                        "(default: the library's, 14 deg)")
    p.add_argument("--out", required=True, help="metrics.json")


def _peaks(paths):
    import xarray as xr

    out = {}
    for path in paths:
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            out[int(ds.attrs["seed"])] = float(ds.attrs["f_max"])
    return out


def main(args) -> int:
    from dem.analysis.wst_interface import fv_band_metrics, rate_change
    from dem.experiments.wst_cohesive import WEDGE_HALF_ANGLE
    from dem.io import write_json

    def read(paths):
        return [json.loads(Path(p).read_text()) for p in paths]

    half = WEDGE_HALF_ANGLE if args.wedge_angle_deg is None else 0.5 * math.radians(args.wedge_angle_deg)
    out = fv_band_metrics({"": read([args.servo_point]), "_campaign": read(args.points)}, math.tan(half))
    out.update(rate_change(_peaks(args.fast_runs), _peaks(args.slow_runs)))
    if args.dtt_runs or args.dtt_check_runs:
        out.update(rate_change(_peaks(args.dtt_runs), _peaks(args.dtt_check_runs), name="dtt"))
    write_json(args.out, out)
    print(f"wst_int.rate_change = {out['wst_int.rate_change']:.4g}")
    return 0


# ------------------------------------------------------------------------------------ wst-interface-table
def add_table_arguments(p):
    p.add_argument("--points", nargs="+", required=True, metavar="SWEEP=MEAN.nc=IM_FIT.json",
                   help="per sweep point: the sweep name (E, Sigma, G, w), its mean curve and its IM fit "
                        "(python -m dem im-fit: keys E_i_over_w_i, Sigma_i, G_i)")
    p.add_argument("--dtt", nargs="*", default=[], help="DTT runs (Section 4.5)")
    p.add_argument("--dtt-reference", default=None, help="IM fit of the WST point of the DTT's interface: its "
                   "Sigma_i is the other reference of the DTT peak stresses (dtt.best_a_vs_Sigma_i); dtt.best_a "
                   "compares them with the DTT runs' own interface strength Sigma^t_int")
    p.add_argument("--outdir", required=True, help="results/wst_interface: tables (CSV)")
    p.add_argument("--metrics", required=True)


def table_main(args) -> int:
    """Tables 4.1-4.4 (DEM inputs against IM outputs) and their linear relations; DTT best crack length."""
    from dem.analysis.wst_cohesive import read_curve
    from dem.analysis.wst_interface import TABLE_COLUMNS, TABLES, dtt_metrics, table_metrics, table_row
    from dem.io import write_csv, write_json

    rows = []
    for item in args.points:
        name, mean, fit = item.split("=")
        rows.append(table_row(name, read_curve(mean)["attrs"], json.loads(Path(fit).read_text())))
    for name, table in TABLES.items():
        write_csv(Path(args.outdir) / f"{table}.csv", TABLE_COLUMNS, [r for r in rows if r["sweep"] == name])
    metrics = table_metrics(rows)
    if args.dtt:
        ref = None if not args.dtt_reference else float(json.loads(Path(args.dtt_reference).read_text())["Sigma_i"])
        metrics.update(dtt_metrics([read_curve(r) for r in args.dtt], ref))
    write_json(args.metrics, metrics)
    return 0
