"""Scorecard rows (dem.scorecard): PASS / FAIL / MISSING / INFO for every tolerance kind, seed ensembles, the
converged flag, bad input, and the reference file."""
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
                         "tolerance": {"kind": kind, **tol}, "section": "3.4", "why": "w", "converged": "n.a."})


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
    assert set(sc.COLUMNS) <= set(r)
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
    ({"converged": "maybe"}, "rows[0].converged"),
    ({"converged": {"metric": "t.rate"}}, "rows[0].converged.max"),
    ({"converged": {"metric": "t.rate", "max": 0.02, "min": 0}}, "rows[0].converged.min"),
    ({"thesis_specimens": 0}, "rows[0].thesis_specimens"),
    ({"thesis_specimens": 1.0}, "rows[0].thesis_specimens"),
    ({"reading": "the literal one"}, "rows[0].reading"),
    ({"reading": {"sentence": '"a sentence"'}}, "rows[0].reading.tested"),
    ({"reading": {"sentence": "s", "tested": "t", "colour": "red"}}, "rows[0].reading.colour"),
    ({"info": " "}, "rows[0].info"),
    ({"single": ""}, "rows[0].single"),
])
def test_bad_reference_rows_name_the_key(patch, key):
    base = {"id": "t.x", "quantity": "q", "thesis": 0.3, "unit": "1",
            "tolerance": {"kind": "absolute", "value": 0.01}, "section": "3.4", "why": "w", "converged": "n.a."}
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]").replace(".", r"\.")):
        sc.parse_reference({"rows": [{**base, **patch}]})


def test_duplicate_ids_are_rejected():
    r = {"id": "t.x", "quantity": "q", "thesis": 0.3, "unit": "1",
         "tolerance": {"kind": "absolute", "value": 0.01}, "section": "3.4", "why": "w", "converged": "n.a."}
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
        " section: '3.4', why: w, converged: n.a.}\n"
        "  - {id: t.b, quantity: qb, thesis: 2.4e+6, unit: Pa, tolerance: {kind: relative, value: 0.05},"
        " section: '3.5', why: w, converged: n.a.}\n"
        "  - {id: t.c, quantity: qc, thesis: linear, unit: '1', tolerance: {kind: min, value: 0.999},"
        " section: '3.4', why: w, converged: n.a.}\n")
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
    assert [r["converged"] for r in rows] == ["n.a."] * 3
    md = (tmp_path / "s.md").read_text()
    assert "1 PASS, 1 FAIL, 0 INFO, 1 MISSING of 3" in md and "t.unknown" in md
    assert not list(tmp_path.glob(".*.tmp"))


# --- INFO, ensembles, the converged flag ------------------------------------------------------------------

def full_row(**over):
    base = {"id": "t.x", "quantity": "q", "thesis": 100.0, "unit": "1",
            "tolerance": {"kind": "relative", "value": 0.1}, "section": "5.5", "why": "First. Second.",
            "converged": "n.a."}
    return sc.check_row({**base, **over})


def test_info_row_is_shown_with_its_verdict_but_not_counted():
    r = full_row(info="The thesis's text makes this number impossible. Details.")
    assert sc.status(r, 100.0) == "INFO" and sc.status(r, 500.0) == "INFO" and sc.status(r, None) == "INFO"
    line = sc.evaluate_row(r, {"t.x": 500.0})
    assert (line["status"], line["by_tolerance"]) == ("INFO", "FAIL")
    assert line["reason"] == "The thesis's text makes this number impossible"
    ok = sc.evaluate_row(full_row(id="t.y"), {"t.y": 105.0})
    c = sc.summary([line, ok])
    assert (c["PASS"], c["FAIL"], c["INFO"], c["MISSING"], c["total"]) == (1, 0, 1, 0, 2)
    assert sc.summary_line([line, ok]) == "1 PASS, 0 FAIL, 1 INFO, 0 MISSING of 2 thesis numbers"


def test_ensemble_mean_and_std_of_a_synthetic_metrics_file(tmp_path):
    from dem.ensemble import ensemble

    # five seeds: mean 104, sample std sqrt(((-4)^2 + (-2)^2 + 0 + 2^2 + 4^2) / 4) = sqrt(10) = 3.1623
    e = ensemble([100.0, 102.0, 104.0, 106.0, 108.0], seeds=[1, 2, 3, 4, 5], note="one beam per seed")
    assert e["mean"] == pytest.approx(104.0) and e["std"] == pytest.approx(math.sqrt(10.0)) and e["n"] == 5
    m = tmp_path / "m.json"
    m.write_text(json.dumps({"t.x": e, "t.y": 3.0}))
    metrics = sc.load_metrics([m])
    line = sc.evaluate_row(full_row(thesis_specimens=1), metrics)
    assert line["ours"] == pytest.approx(104.0) and line["status"] == "PASS"       # |104 - 100| <= 10
    assert float(line["ours_std"]) == pytest.approx(3.16228, rel=1e-5) and line["n_seeds"] == "5"
    assert line["thesis_specimens"] == "1"
    assert "ours - thesis = +1.3 seed std" in line["reason"]                      # 4 / 3.162 = 1.26
    assert sc.format_value(metrics["t.x"]) == "104 ± 3.2 (n = 5)"
    # a plain number keeps its old form
    assert sc.evaluate_row(full_row(id="t.y", thesis=3.0), metrics)["n_seeds"] == ""
    # the mean decides: the spread of the seeds never widens the tolerance
    wide = ensemble([80.0, 150.0])
    assert wide["mean"] == pytest.approx(115.0) and sc.status(full_row(), wide) == "FAIL"


def test_ensemble_leaves_out_seeds_without_a_value():
    from dem.ensemble import ensemble

    e = ensemble([1.0, math.nan, 3.0], seeds=[1, 2, 3])
    assert (e["mean"], e["std"], e["n"], e["seeds"]) == (2.0, pytest.approx(math.sqrt(2.0)), 2, [1, 3])
    assert "seed(s) [2]" in e["note"]
    one = ensemble([5.0])
    assert (one["mean"], one["std"], one["n"]) == (5.0, None, 1)
    none = ensemble([math.nan])
    assert math.isnan(none["mean"]) and none["n"] == 0 and sc.status(full_row(), sc.check_metric("k", none)) == "FAIL"


@pytest.mark.parametrize("value, message", [
    ({"mean": 1.0, "std": 0.1}, "the ensemble has no key 'n'"),
    ({"mean": 1.0, "std": 0.1, "n": 3, "sd": 1}, "unknown ensemble key 'sd'; allowed: mean, std, n, seeds, note"),
    ({"mean": "1.0", "std": 0.1, "n": 3}, "mean = '1.0'; must be a number or null"),
    ({"mean": 1.0, "std": 0.1, "n": 2.5}, "n = 2.5; must be an integer >= 0"),
    ({"mean": 1.0, "std": 0.1, "n": True}, "n = True; must be an integer >= 0"),
    ({"mean": 1.0, "std": None, "n": 3}, "std = null with n = 3"),
    ({"mean": 1.0, "std": -0.1, "n": 3}, "std = -0.1; must be a number >= 0"),
    ({"mean": 1.0, "std": 0.1, "n": 3, "seeds": [1, 2]}, "seeds = [1, 2]; must be a list of n = 3 integers"),
    ({"mean": 1.0, "std": None, "n": 0}, "with n = 0"),
    ([1.0, 2.0], "must be a number, null or an ensemble"),
    ("0.3", "must be a number, null or an ensemble"),
])
def test_bad_metrics_values_name_the_key_and_what_is_allowed(tmp_path, value, message):
    m = tmp_path / "bad.json"
    m.write_text(json.dumps({"t.x": value}))
    with pytest.raises(ConfigError, match="metric 't.x' in .*bad.json") as e:
        sc.load_metrics([m])
    assert message in str(e.value)


def test_converged_flag_from_the_rate_check_metric():
    r = full_row(converged={"metric": "t.rate_change", "max": 0.02})
    yes = sc.evaluate_row(r, {"t.x": 100.0, "t.rate_change": 0.009})
    assert (yes["status"], yes["converged"], yes["rate_check"]) == ("PASS", "yes", "t.rate_change = 0.009 <= 0.02")
    no = sc.evaluate_row(r, {"t.x": 100.0, "t.rate_change": {"mean": 0.031, "std": None, "n": 1}})
    assert (no["status"], no["converged"]) == ("PASS", "no") and "0.031 > 0.02" in no["rate_check"]
    missing = sc.evaluate_row(r, {"t.x": 100.0})
    assert missing["converged"] == "no" and missing["rate_check"] == "t.rate_change not computed"
    assert sc.evaluate_row(r, {"t.x": 100.0, "t.rate_change": math.nan})["converged"] == "no"
    assert sc.evaluate_row(full_row(), {"t.x": 100.0})["converged"] == "n.a."
    assert sc.summary([yes, no, missing])["pass_not_converged"] == ["t.x", "t.x"]
    assert "PASS rows not shown converged: `t.x`" in sc.converged_line([yes, no])


def test_markdown_shows_ensembles_flags_readings_and_info(tmp_path):
    rows = [full_row(id="t.a", converged={"metric": "t.rate", "max": 0.02}, thesis_specimens=1),
            full_row(id="t.b", info="Impossible by the thesis's own counts. More."),
            full_row(id="t.c", reading={"sentence": '"about 0.3"', "tested": "the loss", "other": "the ratio",
                                        "other_metric": "t.c_other"}, single="a fit to the mean curve")]
    metrics = {"t.a": {"mean": 104.0, "std": 3.0, "n": 5}, "t.rate": 0.05, "t.b": 1.0, "t.c": 100.0,
               "t.c_other": 0.7}
    out = tmp_path / "s.md"
    sc.write_markdown(sc.evaluate(rows, metrics), out, rows=rows, metrics=metrics)
    md = out.read_text()
    assert "**2 PASS, 0 FAIL, 1 INFO, 0 MISSING of 3 thesis numbers**" in md
    assert "| t.a | 100 (1 specimen) | 104 ± 3 (n = 5) | 1 | +-10 % (relative) | PASS | no (t.rate = 0.05 > 0.02) |" in md
    assert "INFO (by its tolerance: FAIL)" in md
    assert "PASS rows not shown converged: `t.a`" in md
    assert '`t.c`: the thesis: "about 0.3" Tested: the loss Other reading: the ratio (`t.c_other` = 0.7)' in md
    assert "`t.b`: Impossible by the thesis's own counts. More." in md
    assert "- `t.c`: a fit to the mean curve" in md


def test_first_sentence():
    assert sc.first_sentence("One sentence, eq 4.11. Then another.") == "One sentence, eq 4.11"
    assert sc.first_sentence("Just one.") == "Just one"
    assert sc.first_sentence('"Almost identical": a line width. More.') == '"Almost identical": a line width'


def test_reference_rows_state_flags_readings_and_the_impossible_row():
    by_id = {r["id"]: r for r in sc.load_reference(ROOT / "config" / "reference.yaml")}
    # 8,282 disks of R_mean = 2.9 mm (R uniform over [R_min, 1.6 R_min]) in a 630 mm x 100 mm beam
    r_min = 2.9e-3 / 1.3
    r_max = 1.6 * r_min
    mean_r2 = (r_max**3 - r_min**3) / (3.0 * (r_max - r_min))
    assert 8282 * math.pi * mean_r2 / (0.63 * 0.1) > 3.5                        # 3.53 times the beam's area
    assert by_id["fatigue.N04_150_r2.9"].get("info") and "3.5" in by_id["fatigue.N04_150_r2.9"]["info"]
    # "A convergent result is obtained for more than 20 springs" and the same "for n equal to 10 to 25"
    assert by_id["im.converged_n"]["tolerance"] == {"kind": "range", "low": 21, "high": 25}
    for rid in ("im.converged_n", "interface.Fv0_loss_Kt0.47", "dtt.best_a"):
        assert "reading" in by_id[rid], rid
    for rid in ("fatigue.Fv0_vs_beam", "fatigue.N04_150", "fatigue.N04_115"):
        assert by_id[rid]["thesis_specimens"] == 1, rid
    # every rupture row fitted on the cracked plates is flagged by their rate check
    for rid in ("crack.sigma_t", "crack.K_IC", "crack.alpha", "crack.beta", "crack.r", "crack.a_t"):
        assert by_id[rid]["converged"] == {"metric": "crack.rate_change", "max": 0.02}, rid
