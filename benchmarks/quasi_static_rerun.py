"""Rerun a finished workflow's explicit rupture runs by the sequentially linear solver and compare.

Every explicit run file of ``cracked-plate``, ``wst-brittle`` and ``wst-cohesive`` (WST) under RESULTS carries
the arguments it ran with (its provenance attribute ``config``). This script runs the same command with the
same arguments and ``--solver quasi-static`` (the explicit-only options, a rate, damping, records, left out:
the command refuses them), writes the run under ``--out`` at the same relative path, and tables, per run:

- the peak (Sigma_max of a plate, F_h,max of a WST) by each solver and their relative difference;
- for the cohesive WST and DTT, the work of F_h over delta_h per ligament area up to the smaller of the two
  runs' last openings (G over the common window, like with like) by each solver;
- the crack: the Jaccard index of the first 80 % of each run's broken contacts (as many from each, in
  rupture order; the validation criterion of docs/quasi_static.md and docs/rupture.md);
- the quasi-static run's events, closure stalls and wall time.

So the validation matrix of the quasi-static solver is the reproduction's own: every crack length and seed
of the plates, every a/b of the brittle WSTs, the AC calibration WST and the size and rate checks of the
cohesive WST, against explicit runs at the campaigns' own rates (their ``converged`` flags say how far these
are from the rate limit). Run it from the workflow's folder, after the explicit runs exist:

  .venv/bin/python benchmarks/quasi_static_rerun.py results --out results/benchmarks/quasi_static_rerun
  .venv/bin/python benchmarks/quasi_static_rerun.py results --glob 'cracked_plate/runs/*.nc' --out /tmp/qs

Outputs under ``--out``: the quasi-static run files, ``quasi_static_rerun.json`` (every row) and
``quasi_static_rerun.md`` (the table). Runs whose options the quasi-static solver does not have (plate
friction, hinged plates) are listed as skipped with the command's reason.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

COMMANDS = ("cracked-plate", "wst-brittle", "wst-cohesive")
#: options of a run's config that are not command-line options (or that this script sets itself; saved
#: states count records in an explicit run and events in a quasi-static one)
NOT_OPTIONS = {"command", "out", "quiet", "solver", "_main", "save_states_every"}


def explicit_only(command: str) -> set:
    """The options only the explicit engine has, for ``command`` (the command modules' own tables)."""
    if command == "cracked-plate":
        from dem.commands.cracked_plate import EXPLICIT_ONLY
    elif command == "wst-brittle":
        from dem.commands.wst_brittle import EXPLICIT_ONLY
    else:
        from dem.commands.wst_cohesive import EXPLICIT_ONLY
    return set(EXPLICIT_ONLY)


def argv_of(config: dict, command: str) -> list:
    """The command line of a run's config (argparse dests -> options), without its explicit-only options."""
    skip = NOT_OPTIONS | explicit_only(command)
    argv = [command]
    for key in sorted(config):
        value = config[key]
        if key in skip or value is None or value is False:
            continue
        flag = "--" + key.replace("_", "-")
        if value is True:
            argv.append(flag)
        elif isinstance(value, (list, tuple)):
            argv += [flag, *(str(v) for v in value)]
        else:
            argv += [flag, repr(value) if isinstance(value, float) else str(value)]
    return argv


def peak(ds, command: str) -> float:
    if command == "cracked-plate":
        return float(ds["sigma_max"])
    if command == "wst-brittle":
        return float(ds["f_max"])
    return float(ds.attrs["f_max"])


def work_per_area(ds, delta_end: float) -> float:
    """Work of F_h over delta_h from 0 to delta_end, per ligament area (H - a) t [N/m]: the cohesive WST's G."""
    d = np.concatenate([[0.0], np.asarray(ds["delta_h"], float)])
    f = np.concatenate([[0.0], np.asarray(ds["F_h"], float)])
    keep = d <= delta_end
    d_cut, f_cut = d[keep], f[keep]
    if d_cut[-1] < delta_end and keep.sum() < d.size:  # the window ends between two records
        f_end = np.interp(delta_end, d, f)
        d_cut, f_cut = np.append(d_cut, delta_end), np.append(f_cut, f_end)
    area = float(ds.attrs["ligament"]) * float(ds.attrs["t"])
    return float(np.trapezoid(f_cut, d_cut)) / area


def crack_jaccard(a, b, fraction=0.8) -> float:
    """Jaccard index |A & B| / |A | B| of the first ``fraction`` of the broken contacts of two runs: k =
    ceil(fraction x the smaller count) contacts of each, in rupture order, as unordered particle pairs (NaN
    when either run broke none)."""
    pairs = [[tuple(sorted(ij)) for ij in zip(np.asarray(d["break_i"]).tolist(), np.asarray(d["break_j"]).tolist())]
             for d in (a, b)]
    k = math.ceil(fraction * min(len(pairs[0]), len(pairs[1])))
    if k == 0:
        return math.nan
    sa, sb = set(pairs[0][:k]), set(pairs[1][:k])
    return len(sa & sb) / len(sa | sb)


def compare(explicit_path: Path, qs_path: Path, command: str) -> dict:
    import xarray as xr

    with xr.open_dataset(explicit_path, engine="h5netcdf") as ex, xr.open_dataset(qs_path, engine="h5netcdf") as qs:
        p_ex, p_qs = peak(ex, command), peak(qs, command)
        row = {"peak_explicit": p_ex, "peak_quasi_static": p_qs, "peak_difference": p_qs / p_ex - 1.0,
               "crack_jaccard": crack_jaccard(ex, qs), "n_events": int(qs.attrs.get("n_events", -1)),
               "closure_stalls": int(qs.attrs.get("n_closure_stalls", -1))}
        if command == "wst-cohesive":
            end = min(float(ex["delta_h"][-1]), float(qs["delta_h"][-1]))
            g_ex, g_qs = work_per_area(ex, end), work_per_area(qs, end)
            row.update({"window_delta_h": end, "G_explicit": g_ex, "G_quasi_static": g_qs,
                        "G_difference": g_qs / g_ex - 1.0, "v_h_explicit": float(ex.attrs.get("v_h", math.nan))})
    return row


def explicit_runs(results: Path, pattern: str):
    """(path, command, config) of the explicit run files of the rupture commands under ``results``."""
    import xarray as xr

    for path in sorted(results.glob(pattern)):
        if not path.is_file() or path.suffix != ".nc":
            continue
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            attrs = dict(ds.attrs)
        if attrs.get("solver") != "explicit" or "config" not in attrs:
            continue
        config = json.loads(attrs["config"])
        if config.get("command") in COMMANDS:
            yield path, config["command"], config


def table(rows) -> str:
    lines = ["| run | command | peak explicit | peak quasi-static | difference | G explicit | G quasi-static | "
             "difference | crack Jaccard | events | stalls | wall [s] |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "skipped" in r:
            lines.append(f"| {r['run']} | {r['command']} | skipped: {r['skipped']} ||||||||||")
            continue
        g = (f"{r['G_explicit']:.4g} | {r['G_quasi_static']:.4g} | {100 * r['G_difference']:+.2f} %"
             if "G_explicit" in r else "| |")
        lines.append(f"| {r['run']} | {r['command']} | {r['peak_explicit']:.5g} | {r['peak_quasi_static']:.5g} | "
                     f"{100 * r['peak_difference']:+.2f} % | {g} | {r['crack_jaccard']:.2f} | {r['n_events']} | "
                     f"{r['closure_stalls']} | "
                     f"{r['wall_s']:.1f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", help="the workflow's results folder (run from the workflow's folder)")
    ap.add_argument("--glob", default="**/*.nc", help="run files under RESULTS (default: all)")
    ap.add_argument("--out", required=True, help="folder of the quasi-static runs and the table")
    ap.add_argument("--limit", type=int, default=None, help="at most this many runs")
    args = ap.parse_args(argv)
    from dem.cli import main as dem_main
    from dem.errors import ConfigError
    from dem.io import atomic_path, write_json

    results, out = Path(args.results), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for k, (path, command, config) in enumerate(explicit_runs(results, args.glob)):
        if args.limit is not None and k >= args.limit:
            break
        rel = path.relative_to(results)
        qs_path = out / rel
        qs_path.parent.mkdir(parents=True, exist_ok=True)
        cmd = argv_of(config, command) + ["--solver", "quasi-static", "--quiet", "--out", str(qs_path)]
        t0 = time.perf_counter()
        err = io.StringIO()
        try:
            with contextlib.redirect_stderr(err):
                rc = dem_main(cmd)
        except ConfigError as e:
            rc, err = 2, io.StringIO(str(e))
        wall = time.perf_counter() - t0
        if rc != 0:
            said = [ln for ln in err.getvalue().splitlines() if ln.strip() and not ln.startswith(("start:", "end:"))]
            reason = said[-1] if said else f"exit {rc}"
            rows.append({"run": str(rel), "command": command, "skipped": reason})
        else:
            rows.append({"run": str(rel), "command": command, "wall_s": wall, **compare(path, qs_path, command)})
        last = rows[-1]
        print(f"{rel}: " + (f"skipped ({last['skipped']})" if "skipped" in last
                            else f"peak {100 * last['peak_difference']:+.2f} %"), file=sys.stderr)
    write_json(out / "quasi_static_rerun.json", {"results": str(results), "rows": rows})
    with atomic_path(out / "quasi_static_rerun.md") as tmp:
        Path(tmp).write_text(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
