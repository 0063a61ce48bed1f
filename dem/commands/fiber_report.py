"""Fiber campaign reports: the aggregate dataset with the scorecard metrics, and the figures (thesis 5.8).

  python -m dem fiber-aggregate --monotonic M.nc ... --shear S.nc ... --fit fit.json --fv0 F.nc ...
                                --fatigue RUN.nc ... --out fiber.nc --metrics metrics.json
                                --fv0-table fv0_sweep.md
  python -m dem fiber-figures --data fiber.nc --outdir results/figures/fiber

The analysis: :mod:`dem.analysis.fiber`; the figures: :mod:`dem.analysis.fiber_figures`. Separate from
:mod:`dem.commands.fiber` (the runs) so that editing a report does not change the code version of the runs
(workflow/rules/common.smk) and rerun them.
"""
from __future__ import annotations

import sys


# ---------------------------------------------------------------------------------------------- aggregate
def add_aggregate_arguments(p):
    p.add_argument("--monotonic", nargs="*", default=[])
    p.add_argument("--shear", nargs="*", default=[])
    p.add_argument("--fit", required=True)
    p.add_argument("--fv0", nargs="*", default=[])
    p.add_argument("--fatigue", nargs="*", default=[])
    p.add_argument("--eq520-reading", default="consistent", help="consistent | literal (dem.analysis.composite)")
    p.add_argument("--out", required=True)
    p.add_argument("--metrics", required=True)
    p.add_argument("--fv0-table", default=None,
                   help="Markdown table of F_v0(k_n,int) / F_v0(bonded) per seed (the fiber-fv0 --kn-sweep)")


def _read(paths):
    import xarray as xr

    out = []
    for path in paths:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            out.append(d.load())
    return out


def _settings(args):
    """The command's options (recorded in the provenance)."""
    return {k: v for k, v in vars(args).items() if not k.startswith("_")}


def aggregate_main(args) -> int:
    from dem.analysis.fiber import aggregate, read_fit
    from dem.analysis.fiber_fv0_sweep import fv0_table
    from dem.io import atomic_path, write_json, write_netcdf
    from dem.provenance import provenance

    fit = read_fit(args.fit)
    ds, metrics = aggregate(fit, monotonic=_read(args.monotonic), shear=_read(args.shear), fv0=_read(args.fv0),
                            fatigue=_read(args.fatigue), eq520_reading=args.eq520_reading)
    ds.attrs.update(provenance(_settings(args)))
    if args.fv0 and args.fv0_table:
        with atomic_path(args.fv0_table) as tmp:
            tmp.write_text(fv0_table(ds, fit))
    write_netcdf(ds, args.out)
    write_json(args.metrics, metrics)
    for k, v in sorted(metrics.items()):
        print(f"{k} = {v}", file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--data", required=True, help="fiber.nc of fiber-aggregate")
    p.add_argument("--outdir", required=True)


def figures_main(args) -> int:
    import xarray as xr

    from dem.analysis.fiber_figures import figures

    with xr.open_dataset(args.data, engine="h5netcdf") as d:
        figures(d.load(), args.outdir)
    return 0
