"""Compare cohesive WST runs of one specimen by either solver (issue 25's validation of the interface WST).

The runs are netCDF files of ``python -m dem wst-cohesive`` on the same packing and arguments, by the explicit
engine at several rates (``--v-h``) and by the quasi-static solver (``--solver quasi-static``, ``--n-teeth``).
The reference is the slowest explicit run. Reported per run: F_h,max and its change against the reference, the
opening at the peak, the work of F_h per ligament area over the window every run covers (the smallest last
opening: the runs end by the same window rule but not at the same opening), the largest difference of the
curves over that window (over the reference's peak), and the Jaccard index of the first 80 % of the ruptured
contacts (in rupture order; of the smaller count) against the reference's.

Outputs under ``--out``: ``<name>.json`` (every row, with provenance), ``<name>.md`` (the table) and
``<name>.png`` (the curves, and the ruptured contacts of the reference and of each quasi-static run).

  python benchmarks/rupture_validation_runs.py ex_1mm.nc ex_0.5mm.nc qs64.nc qs128.nc \\
      --out results/benchmarks/rupture_validation_interface --name rupture_validation_interface
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: share of the ruptured contacts (in order) whose sets are compared
JACCARD_SHARE = 0.8


def read_run(path) -> dict:
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as d:
        a = dict(d.attrs)
        run = {"path": str(path), "delta_h": d["delta_h"].values.copy(), "F_h": d["F_h"].values.copy(),
               "break_i": d["break_i"].values.copy() if "break_i" in d else np.zeros(0, int),
               "break_j": d["break_j"].values.copy() if "break_j" in d else np.zeros(0, int),
               "break_x": d["break_x"].values.copy(), "break_y": d["break_y"].values.copy(), "attrs": a}
    solver = str(a.get("solver", "explicit"))
    run["label"] = (f"quasi-static, {int(a['n_teeth'])} teeth" if solver == "quasi_static"
                    else f"explicit, {1e3 * float(a['v_h']):g} mm/s")
    run["solver"] = solver
    return run


def work_to(run, end) -> float:
    """Work of F_h [J] from the origin to the opening end [m] (trapezoids; the curve interpolated at end)."""
    d = np.concatenate([[0.0], run["delta_h"]])
    f = np.concatenate([[0.0], run["F_h"]])
    keep = d <= end
    dd = np.concatenate([d[keep], [end]])
    ff = np.concatenate([f[keep], [np.interp(end, d, f)]])
    return float(np.trapezoid(ff, dd))


def ruptured_pairs(run, share=JACCARD_SHARE, n=None) -> set:
    """The first share x n ruptured contacts (pairs of particle ids, in rupture order)."""
    pairs = [tuple(sorted((int(i), int(j)))) for i, j in zip(run["break_i"], run["break_j"])]
    n = len(pairs) if n is None else n
    return set(pairs[:int(share * n)])


def jaccard(a, b, share=JACCARD_SHARE) -> float:
    n = min(len(a["break_i"]), len(b["break_i"]))
    sa, sb = ruptured_pairs(a, share, n), ruptured_pairs(b, share, n)
    return len(sa & sb) / len(sa | sb) if sa | sb else float("nan")


def compare(runs) -> tuple:
    """(rows, the reference run, the window end [m]): one row per run against the slowest explicit run."""
    explicit = [r for r in runs if r["solver"] != "quasi_static"]
    if not explicit:
        raise SystemExit("error: give at least one explicit run (the reference)")
    ref = min(explicit, key=lambda r: float(r["attrs"]["v_h"]))
    end = min(float(r["delta_h"][-1]) for r in runs)
    grid = np.linspace(0.0, end, 400)
    f_ref = np.interp(grid, ref["delta_h"], ref["F_h"])
    area = float(ref["attrs"]["ligament"]) * float(ref["attrs"]["t"])
    rows = []
    for r in runs:
        a = r["attrs"]
        f_max = float(np.max(r["F_h"]))
        rows.append({
            "run": r["label"], "path": r["path"], "solver": r["solver"], "f_max": f_max,
            "f_max_vs_reference": f_max / float(np.max(ref["F_h"])) - 1,
            "delta_at_peak": float(r["delta_h"][int(np.argmax(r["F_h"]))]),
            "G_window": work_to(r, end) / area, "G_window_vs_reference": work_to(r, end) / work_to(ref, end) - 1,
            "curve_difference": float(np.max(np.abs(np.interp(grid, r["delta_h"], r["F_h"]) - f_ref))
                                      / np.max(ref["F_h"])),
            "n_ruptured": int(len(r["break_i"])), "jaccard_vs_reference": jaccard(r, ref),
            "stop_reason": str(a.get("stop_reason", "")), "end_delta_h": float(r["delta_h"][-1]),
            "n_steps": int(a.get("n_steps", 0)), "n_events": int(a.get("n_events", 0)),
            "reference": r is ref})
    return rows, ref, end


def main(argv=None) -> int:
    from dem.io import write_json
    from dem.plotting import save_figure
    from dem.provenance import provenance

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="wst-cohesive run files of one specimen")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="rupture_validation_runs")
    args = ap.parse_args(argv)
    runs = [read_run(p) for p in args.runs]
    rows, ref, end = compare(runs)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / f"{args.name}.json", {"rows": rows, "window_end_delta_h": end,
                                            "provenance": provenance(command=" ".join(sys.argv))})
    lines = [f"Window of the work: delta_h <= {1e3 * end:.3f} mm; reference: {ref['label']}.", "",
             "| run | F_h,max [N] | vs reference | delta_h at peak [mm] | G over the window [N/m] | vs reference | "
             "max curve difference | ruptured | Jaccard (first 80 %) | stop |", "|---" * 10 + "|"]
    for r in rows:
        lines.append(f"| {r['run']} | {r['f_max']:.4g} | {100 * r['f_max_vs_reference']:+.2f} % | "
                     f"{1e3 * r['delta_at_peak']:.3f} | {r['G_window']:.4g} | "
                     f"{100 * r['G_window_vs_reference']:+.2f} % | "
                     f"{100 * r['curve_difference']:.1f} % | {r['n_ruptured']} | {r['jaccard_vs_reference']:.2f} | "
                     f"{r['stop_reason']} |")
    (out / f"{args.name}.md").write_text("\n".join(lines) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    maps = [ref] + [r for r in runs if r["solver"] == "quasi_static"]
    fig, axes = plt.subplots(1, 1 + len(maps), figsize=(5 + 3 * len(maps), 4.2))
    for r in runs:
        axes[0].plot(1e3 * r["delta_h"], r["F_h"], lw=1.0, label=r["label"])
    axes[0].set_xlabel("delta_h [mm]")
    axes[0].set_ylabel("F_h [N]")
    axes[0].legend(fontsize=7)
    for ax, r in zip(axes[1:], maps):
        ax.plot(1e3 * r["break_x"], 1e3 * r["break_y"], "r.", ms=2)
        ax.set_title(f"{r['label']}: {len(r['break_x'])} ruptured", fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlim(0, 1e3 * float(r["attrs"]["W"]))
        ax.set_ylim(0, 1e3 * float(r["attrs"]["H"]))
        ax.set_xlabel("x [mm]")
    save_figure(fig, out / f"{args.name}.png")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
