"""The Snakemake workflow's reduced end-to-end run: its outputs, no-op reruns, reruns on config and code
changes, the report in Chromium and the own-material path on its results. It works in a temporary copy of
Snakefile, workflow/ and config/ (tests/workflow_copy.py), never in the repository itself, and imports a
snapshot of the dem package taken when it starts, so that edits made to dem/ while the suite runs cannot
change its code versions; the code-change test edits a copy. The DAG and config tests without a run are
tests/test_workflow_dag.py.
"""
import ast
import csv
import json
import re
import shutil
import sys
import types
from pathlib import Path

import pytest

from dem.config import read_yaml
from workflow_copy import IGNORE, copy_workflow, job_counts, logs_of, snakemake

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
import report_check  # noqa: E402  (benchmarks/report_check.py: the Chromium helpers)


# --- end to end (reduced config) ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def e2e(tmp_path_factory):
    work = copy_workflow(tmp_path_factory.mktemp("e2e"))
    snapshot = tmp_path_factory.mktemp("pkg")
    shutil.copytree(ROOT / "dem", snapshot / "dem", ignore=IGNORE)
    p = snakemake(work, "-j2", "--configfile", "config/ci.yaml", package_root=snapshot, timeout=900)
    assert p.returncode == 0, f"{p.output[-4000:]}\n{logs_of(work)}"
    # a plain `snakemake` run reads profiles/default (its scheduler setting, docs/workflow.md)
    assert "Using workflow specific profile profiles/default" in p.output, p.output[:2000]
    return types.SimpleNamespace(dir=work, package=snapshot)


def test_e2e_outputs_exist_and_parse(e2e):
    import xarray as xr

    res = e2e.dir / "results"
    with xr.open_dataset(res / "elastic" / "elastic.nc", engine="h5netcdf") as ds:
        assert {"seed", "e_cmod", "k_ratio"} <= set(ds.dims)
        for v in ("E", "nu"):
            assert "units" in ds[v].attrs and "long_name" in ds[v].attrs
        assert ds.attrs  # provenance
    fit = json.loads((res / "elastic" / "fit.json").read_text())
    assert {"nu_a", "nu_b", "e_c", "e_d"} <= set(fit)
    metrics = json.loads((res / "elastic" / "metrics.json").read_text())
    assert all(v is None or isinstance(v, (int, float)) or {"mean", "std", "n"} <= set(v) for v in metrics.values())
    assert isinstance(json.loads((res / "elastic" / "calibration.json").read_text()), dict)
    assert len([f for f in (res / "figures" / "elastic").iterdir() if f.is_file()]) >= 3  # Figures 3.5-3.7

    with open(res / "scorecard.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["id", "quantity", "unit", "thesis", "thesis_specimens", "ours", "ours_std", "n_seeds",
                             "tolerance", "status", "by_tolerance", "converged", "rate_check", "section", "reason"]
    assert {r["status"] for r in rows} <= {"PASS", "FAIL", "INFO", "MISSING"}
    assert {r["converged"] for r in rows} <= {"yes", "no", "n.a."}
    ref_ids = [r["id"] for r in read_yaml(e2e.dir / "config" / "reference.yaml")["rows"]]
    assert [r["id"] for r in rows] == ref_ids
    elastic = {r["id"]: r["status"] for r in rows if r["id"].startswith("elastic.")}
    assert len(elastic) == 7 and "MISSING" not in elastic.values(), elastic  # the campaign fills its rows
    assert re.search(r"\d+ PASS, \d+ FAIL, \d+ INFO, \d+ MISSING of \d+", (res / "scorecard.md").read_text())
    for log in ("scorecard.log", "elastic/fit.log", "packings/elastic/seed1.log"):
        assert (res / "logs" / log).exists()
    # the band check: the IM's three readings of the servo check's WST, and the crack plane's forces of both runs
    band = json.loads((res / "wst_interface" / "band_check" / "im_band_seed1.json").read_text())
    assert set(band["im_peak_over_dem"]) == {"uniform", "profile", "profile_dem_lever"}
    ratios = band["im_peak_over_dem"]
    assert 0 < ratios["uniform"] < 10 and 0 < ratios["profile"] < 10, ratios
    # on the tiny CI specimen the crossing forces' resultant may sit inside the ligament: then not computed
    assert (ratios["profile_dem_lever"] is None) == bool(band["note"]), band
    with xr.open_dataset(res / "wst_interface" / "servo_check" / "seed1.nc", engine="h5netcdf") as ds:
        assert ds["F_plane"].dims == ("step", "y_plane") and ds["F_v_plate"].dims == ("step", "plate")
    # the cost record: every job's benchmark table, summed per campaign after the run (the Snakefile's onsuccess)
    tables = list((res / "benchmarks").rglob("*.tsv"))
    with open(res / "timing.csv") as f:
        timing = {r["campaign"]: r for r in csv.DictReader(f)}
    assert int(timing["total"]["jobs"]) == len(tables) > 0, timing
    assert {"packings", "elastic", "wst_interface", "scorecard", "total"} <= set(timing), timing
    assert float(timing["total"]["wall_s"]) > 0
    assert "Last invocation at -j2" in (res / "timing.md").read_text()


def test_config_change_reruns_what_it_affects(e2e):
    """A config value that a rule's params format reruns that rule and what reads its output (Snakemake's
    rerun trigger "params": it records only params that do not depend on the job's input files)."""
    overlay = e2e.dir / "overlay_band.yaml"
    overlay.write_text("wst_interface:\n  band_check:\n    delta_max: 0.0016\n")
    try:
        p = snakemake(e2e.dir, "-n", "--configfile", "config/ci.yaml", overlay.name, package_root=e2e.package)
    finally:
        overlay.unlink()
    assert p.returncode == 0, p.output[-3000:]
    assert "Params have changed" in p.output
    assert job_counts(p.output) == {"wst_cohesive_run": 1, "wst_int_band_im": 1, "scorecard": 1, "all": 1}, \
        p.output[-3000:]


def test_second_run_does_nothing(e2e):
    p = snakemake(e2e.dir, "-n", "--configfile", "config/ci.yaml", package_root=e2e.package)
    assert p.returncode == 0 and "Nothing to be done" in p.output, p.output[-3000:]


def _command_module(work: Path, command: str) -> Path:
    tree = ast.parse((work / "dem" / "cli.py").read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "COMMANDS" for t in node.targets):
            module = ast.literal_eval(node.value)[command][0]
            return work.joinpath(*module.split(".")).with_suffix(".py")
    raise AssertionError("no COMMANDS in dem/cli.py")


@pytest.mark.parametrize("command, expected", [
    ("scorecard", {"scorecard": 1, "all": 1}),
    ("ctt", {"elastic_ctt": 10, "elastic_aggregate": 1, "elastic_fit": 1, "elastic_figures": 1,
             "elastic_calibration": 1, "scorecard": 1, "all": 1,
             # issue 5: the cohesive campaigns take the AC contact parameters from the elastic calibration
             # the runs: the AC calibration's DTT and WST, its solver check's two WSTs, 2 DTTs, 4 interface
             # points, the servo check's WST, the band check's DTT and the DTTs' rate check
             "wst_cohesive_run": 2 + 2 + 2 + 4 + 1 + 1 + 1, "wst_coh_ac_calibrate": 1, "wst_coh_ac_check": 1,
             "wst_int_mean": 4 + 1, "wst_int_metrics": 1, "wst_cohesive_figures": 1,
             # and the interface-model fits of the interface WST's mean curves (wst_interface.im_fit)
             "wst_int_im_fit": 4, "wst_int_table": 1,
             # and the band check's im-band reading
             "wst_int_band_im": 1}),
])
def test_code_change_reruns_what_it_affects(e2e, tmp_path, command, expected):
    # An identical copy of the package has the same code versions (they hash contents, not paths or times),
    # so the finished run is up to date for it; then one edit in the copy reruns what imports the file.
    shutil.copytree(e2e.package / "dem", tmp_path / "dem", ignore=IGNORE)
    p = snakemake(e2e.dir, "-n", "--configfile", "config/ci.yaml", package_root=tmp_path)
    assert "Nothing to be done" in p.output, p.output[-3000:]
    src = _command_module(tmp_path, command)
    src.write_text(src.read_text() + "\nA_CHANGE = 1\n")  # code (a comment would change nothing that runs)
    p = snakemake(e2e.dir, "-n", "--configfile", "config/ci.yaml", package_root=tmp_path)
    assert p.returncode == 0, p.output[-3000:]
    assert job_counts(p.output) == expected, p.output[-3000:]
    assert "Params have changed" in p.output


@pytest.mark.skipif(report_check.chromium() is None, reason="no Chromium on PATH (Debian: apt-get install chromium)")
def test_e2e_report_opens_in_chromium_with_the_scorecard_and_figures(e2e):
    """Snakemake's report of the reduced run, rendered by headless Chromium: the scorecard table (one status
    cell per reference row) and the figures are in the page (benchmarks/report_check.py)."""
    seen, bad = report_check.check(e2e.dir, ["config/ci.yaml"])
    assert not bad, (bad, seen)


def test_e2e_own_material_path_runs_on_the_reduced_results(e2e):
    """README's "Your own asphalt" in its reduced form (config/examples/my_mix_ci.yaml) on the reduced run:
    calibrate with the run's elastic fit and AC calibration, then the 4PB fatigue of the material without
    grid, with a bonded grid and with the grid on an interface of K_t; summary.md holds the three lives."""
    overlay = e2e.dir / "config" / "examples" / "my_mix_ci_e2e.yaml"
    text = (e2e.dir / "config" / "examples" / "my_mix_ci.yaml").read_text()
    overlay.write_text(text.replace("elastic_fit: thesis", "elastic_fit: results/elastic/fit.json")
                       .replace("ac_fit: null", "ac_fit: results/wst_cohesive/ac_contact.json"))
    p = snakemake(e2e.dir, "-j2", "own_material", "--configfile", "config/ci.yaml", str(overlay.relative_to(e2e.dir)),
                  package_root=e2e.package, timeout=600)
    assert p.returncode == 0, f"{p.output[-4000:]}\n{logs_of(e2e.dir)}"
    out = e2e.dir / "results" / "my_mix_ci"
    summary = json.loads((out / "summary.json").read_text())
    lives = [case["life"] for case in summary["cases"].values()]
    assert len(lives) == 3 and all(v is not None and v > 0 for v in lives), summary["cases"]
    md = (out / "summary.md").read_text()
    assert all(f"{v:.4g}" in md for v in lives)
    ac = json.loads((e2e.dir / "results" / "wst_cohesive" / "ac_contact.json").read_text())
    assert summary["contact"]["g_c"] == pytest.approx(120.0 / ac["GIC_over_Gc"])   # the run's own AC ratio
