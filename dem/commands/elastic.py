"""Elastic calibration commands (thesis Section 3.4): ``elastic-aggregate``, ``elastic-fit``, ``elastic-figures``.

    python -m dem elastic-aggregate --out results/elastic/elastic.nc RUN.nc [RUN.nc ...]
    python -m dem elastic-fit --data elastic.nc --out fit.json --metrics metrics.json [--e-cmod PA]
    python -m dem elastic-figures --data elastic.nc --fit fit.json --outdir results/figures

See :mod:`dem.analysis.elastic` for what each computes.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from dem.errors import ConfigError


def _open(path):
    import xarray as xr

    if not Path(path).is_file():
        raise ConfigError(f"--data {str(path)!r}: no such file (python -m dem elastic-aggregate)")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


# ---------------------------------------------------------------- aggregate
def add_aggregate_arguments(parser):
    parser.add_argument("--out", required=True, help="output netCDF (results/elastic/elastic.nc)")
    parser.add_argument("runs", nargs="+", help="CTT run files (python -m dem ctt)")


def aggregate_main(args) -> int:
    from dem.analysis.elastic import aggregate
    from dem.io import write_netcdf

    ds = aggregate(args.runs)
    write_netcdf(ds, args.out)
    print(f"wrote {args.out}: {ds.attrs['n_runs']} runs, seeds {list(map(int, ds.seed.values))}, "
          f"e_cmod {[float(v) for v in ds.e_cmod.values]} Pa, k_ratio {[float(v) for v in ds.k_ratio.values]}",
          file=sys.stderr)
    return 0


# ---------------------------------------------------------------- fit
def add_fit_arguments(parser):
    parser.add_argument("--data", required=True, help="elastic.nc of elastic-aggregate")
    parser.add_argument("--out", required=True, help="fit.json")
    parser.add_argument("--metrics", default=None, help="metrics.json (scorecard rows)")
    parser.add_argument("--e-cmod", type=float, default=None,
                        help="E_cmod of the k_ratio sweep [Pa] (default: the one with most k_ratio values)")


def fit_main(args) -> int:
    from dem.analysis.elastic import fit, metrics
    from dem.io import write_json
    from dem.provenance import provenance

    ds = _open(args.data)
    f = fit(ds, args.e_cmod)
    f["provenance"] = provenance({"data": str(args.data), "e_cmod": args.e_cmod})
    write_json(args.out, f)
    if args.metrics:
        write_json(args.metrics, metrics(ds, f))
    print(f"wrote {args.out}: nu = {f['nu_a']:.4f} ln k + {f['nu_b']:.4f}, E/E_cmod = {f['e_c']:.4f} ln k + "
          f"{f['e_d']:.4f} ({f['n_seeds']} seeds; thesis 0.1645, 0.0913, -0.1793, 0.807)", file=sys.stderr)
    return 0


# ---------------------------------------------------------------- figures
def add_figures_arguments(parser):
    parser.add_argument("--data", required=True, help="elastic.nc of elastic-aggregate")
    parser.add_argument("--fit", required=True, help="fit.json of elastic-fit")
    parser.add_argument("--outdir", required=True, help="folder for the PNG files")


def figures_main(args) -> int:
    from dem.analysis.elastic import figures

    ds = _open(args.data)
    if not Path(args.fit).is_file():
        raise ConfigError(f"--fit {args.fit!r}: no such file (python -m dem elastic-fit)")
    f = json.loads(Path(args.fit).read_text())
    for name in figures(ds, f, args.outdir):
        print(f"wrote {name}", file=sys.stderr)
    return 0
