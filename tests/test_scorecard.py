"""Scorecard rows (dem.scorecard): PASS / FAIL / MISSING for every tolerance kind, and the reference file."""
import csv
import json
import math
from pathlib import Path

import pytest

from dem import scorecard as sc
from dem.errors import ConfigError

ROOT = Path(__file__).resolve().parent.parent


def row(kind, thesis=0.30, **tol):
    return sc.check_row({"id": "t.x", "quantity": "q", "thesis": thesis, "unit": "1",
                         "tolerance": {"kind": kind, **tol}, "section": "3.4", "why": "w"})


@pytest.mark.parametrize("ours, expected", [
    (0.30, "PASS"), (0.309, "PASS"), (0.291, "PASS"), (0.311, "FAIL"), (0.289, "FAIL"), (None, "MISSING"),
])
def test_absolute(ours, expected):
    assert sc.status(row("absolute", 0.30, value=0.01), ours) == expected


@pytest.mark.parametrize("ours, expected", [
    (0.582, "PASS"), (0.582 * 1.019, "PASS"), (0.582 * 0.981, "PASS"), (0.582 * 1.021, "FAIL"),
    (0.582 * 0.979, "FAIL"), (None, "MISSING"),
])
def test_relative(ours, expected):
    # 2 % of 0.582 is 0.01164
    assert sc.status(row("relative", 0.582, value=0.02), ours) == expected


def test_relative_uses_the_magnitude_of_a_negative_thesis_value():
    r = row("relative", -0.1793, value=0.05)
    assert sc.status(r, -0.18) == "PASS" and sc.status(r, -0.19) == "FAIL" and sc.status(r, 0.1793) == "FAIL"


@pytest.mark.parametrize("ours, expected", [(0.9995, "PASS"), (0.999, "PASS"), (0.998, "FAIL")])
def test_min(ours, expected):
    assert sc.status(row("min", "linear", value=0.999), ours) == expected


@pytest.mark.parametrize("ours, expected", [(0.004, "PASS"), (0.01, "PASS"), (0.0101, "FAIL"), (0.0, "PASS")])
def test_max(ours, expected):
    assert sc.status(row("max", 0.005, value=0.01), ours) == expected


@pytest.mark.parametrize("ours, expected", [
    (0.11, "PASS"), (0.12, "PASS"), (0.13, "PASS"), (0.109, "FAIL"), (0.131, "FAIL"), (None, "MISSING"),
])
def test_range(ours, expected):
    assert sc.status(row("range", 0.1228, low=0.11, high=0.13), ours) == expected


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_value_fails_rather_than_missing(bad):
    assert sc.status(row("max", 0.005, value=0.01), bad) == "FAIL"


def test_evaluate_row_formats_columns():
    r = sc.evaluate_row(row("relative", 0.582, value=0.02), {"t.x": 0.58})
    assert list(r) == list(sc.COLUMNS)
    assert (r["thesis"], r["ours"], r["status"], r["tolerance"]) == ("0.582", 0.58, "PASS", "+-2 % (relative)")
    assert sc.evaluate_row(row("range", 0.3, low=0.25, high=0.35), {})["status"] == "MISSING"


@pytest.mark.parametrize("patch, key", [
    ({"tolerance": {"kind": "percent", "value": 1}}, "rows[0].tolerance.kind"),
    ({"tolerance": {"kind": "absolute"}}, "rows[0].tolerance.value"),
    ({"tolerance": {"kind": "range", "low": 2.0, "high": 1.0}}, "rows[0].tolerance"),
    ({"tolerance": {"kind": "relative", "value": 0.1}, "thesis": "linear"}, "rows[0].thesis"),
    ({"tolerance": {"kind": "absolute", "value": "1e9"}}, "rows[0].tolerance.value"),
    ({"colour": "red"}, "rows[0].colour"),
    ({"why": ""}, "rows[0].why"),
])
def test_bad_reference_rows_name_the_key(patch, key):
    base = {"id": "t.x", "quantity": "q", "thesis": 0.3, "unit": "1",
            "tolerance": {"kind": "absolute", "value": 0.01}, "section": "3.4", "why": "w"}
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]").replace(".", r"\.")):
        sc.parse_reference({"rows": [{**base, **patch}]})


def test_duplicate_ids_are_rejected():
    r = {"id": "t.x", "quantity": "q", "thesis": 0.3, "unit": "1",
         "tolerance": {"kind": "absolute", "value": 0.01}, "section": "3.4", "why": "w"}
    with pytest.raises(ConfigError, match=r"rows\[1\]\.id = 't\.x' repeats rows\[0\]"):
        sc.parse_reference({"rows": [r, dict(r)]})


def test_reference_file_holds_every_issue_row():
    rows = sc.load_reference(ROOT / "config" / "reference.yaml")
    ids = {r["id"] for r in rows}
    elastic = {"elastic.nu_kr3.5", "elastic.E_over_Ecmod_kr3.5", "elastic.nu_kr4.5", "elastic.E_over_Ecmod_kr4.5",
               "elastic.E_linear_in_Ecmod", "elastic.seed_spread_E", "elastic.nu_independent_of_Ecmod"}
    later = {"crack.sigma_t", "crack.K_IC", "crack.alpha", "crack.beta", "crack.r", "crack.a_t", "crack.E",
             "crack.nu", "wst_brittle.peak_over_lefm", "wst_coh.rate_converged", "wst_coh.size_spread_GIC",
             "wst_coh.GIC_over_Gc", "wst_int.Fv_over_Fh_band", "wst_int.Ei_slope", "wst_int.Sigma_slope",
             "wst_int.G_slope", "im.converged_n", "dtt.best_a", "kim.K_IC", "fatigue.symmetry",
             "fatigue.Fv0_vs_beam", "fatigue.N04_150", "fatigue.N04_150_r2.9", "fatigue.N04_115",
             "fatigue.dNc_stable", "fatigue.C_collapse", "fatigue.eps_collapse", "fatigue.three_phases_tc",
             "fiber.EI_vs_composite_theory", "interface.Kt_range", "interface.Fv0_loss_Kt0.47",
             "coupled.Fv0_R_150_Kt1.48", "coupled.Fv0_R_150_Kt1.38", "coupled.Fv0_R_135_Kt1.48",
             "coupled.Fv0_R_135_Kt1.38", "coupled.life_ratio_smooth", "fiber.life_ratio_stiff"}
    assert elastic | later <= ids
    # the thesis's own numbers, as the issue states them
    by_id = {r["id"]: r for r in rows}
    assert by_id["elastic.nu_kr3.5"]["thesis"] == pytest.approx(0.1645 * math.log(3.5) + 0.0913, abs=5e-4)
    assert by_id["elastic.E_over_Ecmod_kr4.5"]["thesis"] == pytest.approx(-0.1793 * math.log(4.5) + 0.807,
                                                                          abs=5e-4)
    assert by_id["wst_int.Fv_over_Fh_band"]["tolerance"] == {"kind": "range", "low": 0.11, "high": 0.13}


def test_duplicate_metric_across_files_names_both(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps({"t.x": 1.0}))
    b.write_text(json.dumps({"t.x": 2.0}))
    with pytest.raises(ConfigError, match="a.json and .*b.json"):
        sc.load_metrics([a, b])


def test_command_writes_csv_and_markdown(tmp_path):
    import argparse
    ref = tmp_path / "ref.yaml"
    ref.write_text(
        "rows:\n"
        "  - {id: t.a, quantity: qa, thesis: 0.3, unit: '1', tolerance: {kind: absolute, value: 0.01},"
        " section: '3.4', why: w}\n"
        "  - {id: t.b, quantity: qb, thesis: 2.4e+6, unit: Pa, tolerance: {kind: relative, value: 0.05},"
        " section: '3.5', why: w}\n"
        "  - {id: t.c, quantity: qc, thesis: linear, unit: '1', tolerance: {kind: min, value: 0.999},"
        " section: '3.4', why: w}\n")
    m = tmp_path / "m.json"
    m.write_text(json.dumps({"t.a": 0.305, "t.b": 3.0e6, "t.unknown": 1.0}))
    p = argparse.ArgumentParser()
    sc.add_arguments(p)
    args = p.parse_args(["--reference", str(ref), "--out-csv", str(tmp_path / "s.csv"),
                         "--out-md", str(tmp_path / "s.md"), str(m)])
    assert sc.main(args) == 0
    with open(tmp_path / "s.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == list(sc.COLUMNS)
    assert [r["status"] for r in rows] == ["PASS", "FAIL", "MISSING"]
    assert rows[1]["thesis"] == "2.4e+06" and rows[1]["ours"] == "3e+06"
    md = (tmp_path / "s.md").read_text()
    assert "1 PASS, 1 FAIL, 1 MISSING of 3" in md and "t.unknown" in md
    assert not list(tmp_path.glob(".*.tmp"))
