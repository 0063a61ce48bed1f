"""`python -m dem timing`: the per-campaign sums of the jobs' Snakemake benchmark tables."""
import csv

import pytest

from dem.cli import main
from dem.commands.timing import collect, read_benchmark
from dem.errors import ConfigError

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def _table(path, *lines):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + "".join(f"{s}\t0:00:00\t{rss}\t1\t1\t1\t0\t0\t99\t{cpu}\n" for s, rss, cpu in lines))


def test_sums_per_campaign_with_total(tmp_path):
    b = tmp_path / "benchmarks"
    _table(b / "elastic" / "runs" / "p1_seed1.tsv", (10.0, 100, 9.5))
    _table(b / "elastic" / "fit.tsv", (2.0, 50, 1.5))
    _table(b / "wst_cohesive" / "rate" / "v1mm_s.tsv", (300.0, 400, 290.0))
    _table(b / "scorecard.tsv", (1.0, 30, 0.5))
    rows = {r["campaign"]: r for r in collect(b)}
    assert list(rows) == ["elastic", "scorecard", "wst_cohesive", "total"]
    assert rows["elastic"]["jobs"] == 2 and rows["elastic"]["wall_s"] == pytest.approx(12.0)
    assert rows["elastic"]["cpu_s"] == pytest.approx(11.0)
    assert rows["elastic"]["longest_job"] == "elastic/runs/p1_seed1" and rows["elastic"]["longest_s"] == 10.0
    assert rows["elastic"]["max_rss_mb"] == 100
    t = rows["total"]
    assert t["jobs"] == 4 and t["wall_s"] == pytest.approx(313.0) and t["cpu_s"] == pytest.approx(301.5)
    assert t["longest_job"] == "wst_cohesive/rate/v1mm_s" and t["max_rss_mb"] == 400


def test_repeats_average_and_unmeasured_cells_count_zero(tmp_path):
    p = tmp_path / "a.tsv"
    _table(p, (4.0, 10, "-"), (6.0, 30, 2.0))
    r = read_benchmark(p)
    assert r["s"] == pytest.approx(5.0) and r["max_rss"] == pytest.approx(20.0) and r["cpu_time"] == 1.0


def test_bad_input_names_what_is_wrong(tmp_path):
    with pytest.raises(ConfigError, match="not a folder"):
        collect(tmp_path / "missing")
    bad = tmp_path / "b" / "x.tsv"
    bad.parent.mkdir()
    bad.write_text("wall\n3\n")
    with pytest.raises(ConfigError, match="not a Snakemake benchmark table"):
        collect(tmp_path / "b")


def test_cli_writes_both_tables(tmp_path):
    b = tmp_path / "benchmarks"
    _table(b / "fatigue" / "runs" / "x.tsv", (20.0, 200, 19.0))
    out_csv, out_md = tmp_path / "t.csv", tmp_path / "t.md"
    assert main(["timing", "--benchmarks", str(b), "--out-csv", str(out_csv), "--out-md", str(out_md),
                 "--invocation-wall-s", "7200", "--jobs", "2"]) == 0
    rows = list(csv.DictReader(open(out_csv)))
    assert [r["campaign"] for r in rows] == ["fatigue", "total"] and rows[1]["wall_s"] == "20.0"
    md = out_md.read_text()
    assert "7200 s wall (2.00 h)" in md and "at -j2" in md and "| fatigue | 1 | 20 |" in md
    assert main(["timing", "--benchmarks", str(b), "--out-csv", str(out_csv), "--out-md", str(out_md),
                 "--invocation-wall-s", "-1"]) == 2
