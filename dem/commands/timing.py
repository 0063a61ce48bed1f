"""Cost of the reproduction per campaign, from the benchmark tables the workflow's jobs write.

Every rule of the workflow has a ``benchmark:`` file, ``results/benchmarks/<campaign>/.../<job>.tsv``: the
table Snakemake writes for each job (header ``s  h:m:s  max_rss  max_vms  max_uss  max_pss  io_in  io_out
mean_load  cpu_time``; wall ``s`` and ``cpu_time`` in seconds, memory in MB). This command sums them per
campaign (the first folder under the benchmarks folder) and writes a CSV and a Markdown table; the
Snakefile's ``onsuccess`` handler runs it after every successful invocation, so ``results/timing.md`` always
describes the jobs that made the results now on disk (each job's last run, whichever invocation ran it).

Job-seconds are not the wall time of a parallel run: at ``-jN`` a campaign takes at least its job-seconds
over N and at least its longest job. The invocation's own wall time (``--invocation-wall-s``, given by the
Snakefile) is the measured total of that invocation only. Timings depend on the machine and on what else
ran beside the jobs: they are a record, not a result (nothing else reads them, and they are not
bit-identical between runs).
"""
from __future__ import annotations

import csv
import datetime as _dt
import math
import os
import platform
from pathlib import Path

from dem import io
from dem.errors import ConfigError
from dem.provenance import git_commit

#: columns of the per-campaign table
COLUMNS = ("campaign", "jobs", "wall_s", "cpu_s", "longest_job", "longest_s", "max_rss_mb")


def read_benchmark(path) -> dict:
    """One Snakemake benchmark table -> {'s': wall [s], 'cpu_time': [s], 'max_rss': [MB]}.

    A table with several lines (``repeat()``) gives the mean of its lines. Missing or non-numeric cells
    (Snakemake writes ``-`` where it could not measure) count as 0.
    """
    path = Path(path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    if not rows or "s" not in rows[0]:
        raise ConfigError(f"{path}: not a Snakemake benchmark table (no 's' column in its header)")

    def mean(key):
        vals = []
        for r in rows:
            try:
                v = float(r.get(key, "nan"))
            except (TypeError, ValueError):
                v = math.nan
            vals.append(v if math.isfinite(v) else 0.0)
        return sum(vals) / len(vals)

    return {"s": mean("s"), "cpu_time": mean("cpu_time"), "max_rss": mean("max_rss")}


def collect(bench_dir) -> list[dict]:
    """Per-campaign sums of every ``*.tsv`` under ``bench_dir``, in campaign order, then a total row."""
    bench_dir = Path(bench_dir)
    if not bench_dir.is_dir():
        raise ConfigError(f"--benchmarks: {str(bench_dir)!r} is not a folder (it holds the jobs' benchmark "
                          "tables, results/benchmarks)")
    groups: dict[str, list[tuple[str, dict]]] = {}
    for path in sorted(bench_dir.rglob("*.tsv")):
        rel = path.relative_to(bench_dir)
        campaign = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        groups.setdefault(campaign, []).append((str(rel.with_suffix("")), read_benchmark(path)))
    rows = []
    for campaign in sorted(groups):
        rows.append(_summarise(campaign, groups[campaign]))
    if rows:
        rows.append(_summarise("total", [j for g in groups.values() for j in g]))
    return rows


def _summarise(campaign, jobs) -> dict:
    longest_name, longest = max(jobs, key=lambda j: (j[1]["s"], j[0]))
    return {"campaign": campaign, "jobs": len(jobs),
            "wall_s": sum(j["s"] for _, j in jobs), "cpu_s": sum(j["cpu_time"] for _, j in jobs),
            "longest_job": longest_name, "longest_s": longest["s"],
            "max_rss_mb": max(j["max_rss"] for _, j in jobs)}


def machine() -> str:
    """CPU model and logical CPU count of this machine, e.g. 'AMD EPYC, 2 logical CPUs'."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical CPUs"


def write_csv(rows, out):
    io.write_csv(out, COLUMNS, ({**r, "wall_s": f"{r['wall_s']:.1f}", "cpu_s": f"{r['cpu_s']:.1f}",
                                 "longest_s": f"{r['longest_s']:.1f}", "max_rss_mb": f"{r['max_rss_mb']:.0f}"}
                                for r in rows))


def write_markdown(rows, out, *, invocation_wall_s=None, jobs=None):
    lines = ["# Cost of the reproduction per campaign", "",
             f"Machine: {machine()}. Code: {git_commit()}. Written "
             f"{_dt.datetime.now(_dt.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}.", "",
             "Sums over each job's benchmark table (`results/benchmarks/`; each job's last run). Job-seconds "
             "are not a parallel run's wall time: at -jN a campaign takes at least its job-seconds over N "
             "and at least its longest job; jobs that ran beside others took longer than alone.", ""]
    if invocation_wall_s is not None:
        j = f" at -j{jobs}" if jobs else ""
        lines += [f"**Last invocation{j}: {invocation_wall_s:.0f} s wall ({invocation_wall_s / 3600:.2f} h)** "
                  "(only the jobs it ran; earlier invocations made the rest).", ""]
    lines += ["| campaign | jobs | wall (job-s) | CPU (s) | longest job | its wall (s) | max RSS (MB) |",
              "|---|---|---|---|---|---|---|"]
    for r in rows:
        name = f"**{r['campaign']}**" if r["campaign"] == "total" else r["campaign"]
        lines.append(f"| {name} | {r['jobs']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | `{r['longest_job']}` | "
                     f"{r['longest_s']:.0f} | {r['max_rss_mb']:.0f} |")
    if not rows:
        lines.append("| (no benchmark tables yet) | 0 | | | | | |")
    with io.atomic_path(out) as tmp:
        Path(tmp).write_text("\n".join(lines) + "\n")


def add_arguments(parser):
    parser.add_argument("--benchmarks", default="results/benchmarks",
                        help="folder of the jobs' Snakemake benchmark tables (default: results/benchmarks)")
    parser.add_argument("--out-csv", required=True, help="per-campaign table (CSV)")
    parser.add_argument("--out-md", required=True, help="per-campaign table with the machine (Markdown)")
    parser.add_argument("--invocation-wall-s", type=float, default=None,
                        help="wall time of the Snakemake invocation that just ended [s] (the Snakefile gives it)")
    parser.add_argument("--jobs", type=int, default=None, help="its -j (for the record)")


def main(args) -> int:
    if args.invocation_wall_s is not None and not args.invocation_wall_s >= 0:
        raise ConfigError(f"--invocation-wall-s must be >= 0 s, got {args.invocation_wall_s!r}")
    rows = collect(args.benchmarks)
    write_csv(rows, args.out_csv)
    write_markdown(rows, args.out_md, invocation_wall_s=args.invocation_wall_s, jobs=args.jobs)
    total = rows[-1] if rows else None
    if total:
        print(f"{total['jobs']} jobs, {total['wall_s']:.0f} job-seconds of wall, {total['cpu_s']:.0f} CPU s")
    return 0
