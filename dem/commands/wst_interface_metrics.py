"""``python -m dem wst-interface-metrics``: the interface WST campaign's scorecard metrics (thesis 4.4.2.2,
eq 4.15): the F_v/F_h band of the servo check and of every sweep point, and the default point's rate check
(its runs at the campaign's rate against the servo check's runs at the thesis's 1 mm/s)."""
from __future__ import annotations

import json
import math
from pathlib import Path


def add_arguments(p):
    p.add_argument("--servo-point", required=True, help="point.json of the servo check (the thesis's rate)")
    p.add_argument("--points", nargs="+", required=True, help="point.json of every sweep point")
    p.add_argument("--fast-runs", nargs="+", required=True, help="the default point's runs at the campaign rate")
    p.add_argument("--slow-runs", nargs="+", required=True, help="the servo check's runs (same specimens)")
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
    from dem.io import atomic_path

    def read(paths):
        return [json.loads(Path(p).read_text()) for p in paths]

    out = fv_band_metrics({"": read([args.servo_point]), "_campaign": read(args.points)}, math.tan(WEDGE_HALF_ANGLE))
    out.update(rate_change(_peaks(args.fast_runs), _peaks(args.slow_runs)))
    with atomic_path(args.out) as tmp:
        tmp.write_text(json.dumps(out, indent=2, sort_keys=True) + "\n")
    print(f"wst_int.rate_change = {out['wst_int.rate_change']:.4g}")
    return 0
