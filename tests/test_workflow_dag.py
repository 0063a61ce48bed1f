"""The workflow's configuration and DAG, without running a job: both configs valid, bad values named with
their key, value and range before any job runs, the thesis-scale dry run's job counts, one target's chain,
and options that must reach the runs. Each test works in a temporary copy of the workflow
(tests/workflow_copy.py); the reduced end-to-end run is tests/test_workflow.py."""
from pathlib import Path

import pytest

from dem.campaigns import wst_cohesive as wstc_campaign
from dem.campaigns import wst_interface as wsti_campaign
from dem.config import check_config, deep_merge, load_config, read_yaml
from dem.errors import ConfigError
from workflow_copy import copy_workflow, job_counts, snakemake

ROOT = Path(__file__).resolve().parent.parent


# --- configuration -------------------------------------------------------------------------------------

def test_both_configs_are_valid():
    thesis = load_config(ROOT / "config" / "config.yaml")
    ci = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
    assert thesis["packings"]["elastic"]["width"] == 0.32 and thesis["elastic"]["seeds"] == [1, 2, 3, 4, 5]
    assert thesis["elastic"]["e_cmod_sweep"]["e_cmod"] == [1e9, 5e9, 10e9, 20e9, 50e9]
    assert thesis["elastic"]["k_ratio_sweep"]["k_ratio"] == [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5]
    assert ci["packings"]["elastic"]["ratio"] == 1.6 and len(ci["elastic"]["seeds"]) == 2


@pytest.mark.parametrize("overlay, message", [
    ({"elastic": {"e_cmod_sweep": {"e_cmod": [1.0e9, 10.0]}}},
     "elastic.e_cmod_sweep.e_cmod[1] = 10.0 Pa; must be >= 1e+06 Pa"),
    ({"elastic": {"sigma_yy": "1e5"}}, "elastic.sigma_yy = '1e5'; must be of type number"),
    ({"engine": {"thikness": 1.0}}, "unknown key engine.thikness"),
    ({"engine": {"solver": "newton"}}, "engine.solver = 'newton'; must be one of 'implicit', 'explicit'"),
    ({"calibration": {"nu": 0.6}}, "calibration.nu = 0.6; must be > 0 and < 0.5"),
    ({"packings": {"elastic": {"width": 0.005}}}, "packings.elastic.width = 0.005 m; must exceed"),
    ({"elastic": {"seeds": [1, 1]}}, "elastic.seeds = [1, 1]; items must be unique"),
])
def test_bad_values_name_the_key_value_and_range(overlay, message):
    cfg = deep_merge(read_yaml(ROOT / "config" / "config.yaml"), overlay)
    with pytest.raises(ConfigError) as e:
        check_config(cfg, ROOT / "workflow" / "schemas" / "config.schema.yaml")
    assert message in str(e.value)


@pytest.mark.parametrize("overlay, message", [
    ("elastic:\n  k_ratio_sweep:\n    k_ratio: [1.0, -2.0]\n", "elastic.k_ratio_sweep.k_ratio[1] = -2.0"),
    ("elastic:\n  seedz: [1]\n", "unknown key elastic.seedz"),
    ("wst_interface:\n  im_load_point: pivot\n", "needs wst_interface.plate_rotation = 'free'"),
])
def test_bad_config_fails_before_any_job_runs(tmp_path, overlay, message):
    copy_workflow(tmp_path)
    (tmp_path / "bad.yaml").write_text(overlay)
    p = snakemake(tmp_path, "-j1", "--configfile", "bad.yaml")
    assert p.returncode != 0
    assert message in p.output
    assert not (tmp_path / "results").exists(), "a job ran before the config was rejected"


# --- dry runs ---------------------------------------------------------------------------------------------

def test_thesis_scale_dry_run(tmp_path):
    copy_workflow(tmp_path)
    p = snakemake(tmp_path, "-n")
    assert p.returncode == 0, p.output[-3000:]
    counts = job_counts(p.output)
    # 5 seeds of 3 packing families (elastic, cracked plate, brittle WST); fatigue: 5 beams and 5 beams of
    # 2.9 mm (fatigue.ensemble_seeds), 3 tension-compression bars; cohesive WST (issue 5): 4 radii x 3 seeds,
    # the AC block (1 seed) and the interface specimen (3 seeds)
    assert counts["packing"] + counts["packing_calibration"] == 15 + 13 + 16
    # the packings of the calibration chains that gate the interface campaign start first (order only):
    # elastic (5 seeds), the AC calibration's block (1) and WST (wst_coh_r2: 3 seeds), the interface (3)
    assert counts["packing_calibration"] == 5 + 1 + 3 + 3
    # one wst-cohesive job per run of the Chapter 4 run matrices (their design: tests/test_campaigns_wst_interface.py),
    # a mean curve per point and the servo check's, the band check's im-band reading
    cfg = load_config(ROOT / "config" / "config.yaml")
    matrix = {**wstc_campaign.runs(cfg, "calibration.json"), **wsti_campaign.runs(cfg, "fit.json")}
    assert counts["wst_cohesive_run"] == len(matrix)
    assert counts["wst_int_mean"] == len(wsti_campaign.mean_inputs(cfg)) and counts["wst_int_band_im"] == 1
    # 5 E_cmod values at k_ratio = 1 and 8 k_ratio values at 10 GPa share one point: 12 points x 5 seeds
    assert counts["elastic_ctt"] == 60
    # 12 crack lengths x 5 seeds (thesis 3.5.3.1); 6 a/b x 5 seeds (thesis 3.6)
    assert counts["cracked_plate_run"] == 60 and counts["wst_brittle_run"] == 30
    # the rate checks by the explicit engine: the plates at a = 0, 7 and 38.5 mm (the strength's and the
    # toughness's range), the brittle WSTs at a/b = 0.3 and 0.7, seed 1
    assert counts["cracked_plate_half_rate"] == 3 and counts["wst_brittle_half_rate"] == 2
    for rule in ("elastic_aggregate", "elastic_fit", "elastic_figures", "elastic_calibration",
                 "cracked_plate_aggregate", "cracked_plate_fit", "cracked_plate_figures",
                 "wst_brittle_aggregate", "wst_brittle_figures", "scorecard", "all"):
        assert counts[rule] == 1


def test_one_target_builds_only_its_chain(tmp_path):
    copy_workflow(tmp_path)
    # targets go before --configfile, which takes several files
    p = snakemake(tmp_path, "-n", "-j1", "results/elastic/fit.json", "--configfile", "config/ci.yaml")
    assert p.returncode == 0, p.output[-3000:]
    assert job_counts(p.output) == {"packing_calibration": 2, "elastic_ctt": 10, "elastic_aggregate": 1,
                                    "elastic_fit": 1}


def test_hinged_plates_reach_the_runs_and_the_fits(tmp_path):
    """wst_interface.plate_rotation: free and im_load_point: pivot reach the WST runs (and the servo check)
    and the IM fits; the DTTs and the specimen readers (crack-plane) take neither."""
    copy_workflow(tmp_path)
    # hinged plates are a diagnostic of the explicit engine (the quasi-static solver holds the plates)
    (tmp_path / "hinged.yaml").write_text("wst_interface:\n  solver: explicit\n  plate_rotation: free\n"
                                          "  im_load_point: pivot\n")
    p = snakemake(tmp_path, "-n", "-p", "-j1", "--configfile", "config/ci.yaml", "hinged.yaml")
    assert p.returncode == 0, p.output[-3000:]
    runs = [ln for ln in p.output.splitlines() if "python -m dem wst-cohesive " in ln
            and "results/wst_interface/" in ln and "--test dtt" not in ln]  # the WSTs, not the band or DTT check
    assert runs and all("--plate-rotation free" in ln for ln in runs)
    fits = [ln for ln in p.output.splitlines() if "python -m dem im-fit " in ln and "wst_interface" in ln]
    assert fits and all("--load-point pivot" in ln for ln in fits)
    assert not [ln for ln in p.output.splitlines() if "--plate-rotation" in ln
                and ("--test dtt" in ln or "crack-plane" in ln)]


def test_schema_outside_a_source_checkout_is_asked_for(monkeypatch, tmp_path):
    """An installed package has no workflow folder: validating without a schema says what to pass."""
    import dem.config

    monkeypatch.setattr(dem.config, "DEFAULT_SCHEMA", tmp_path / "workflow" / "schemas" / "config.schema.yaml")
    with pytest.raises(ConfigError, match="no config schema given.*pass schema="):
        check_config({})
    check_config(read_yaml(ROOT / "config" / "config.yaml"), ROOT / "workflow" / "schemas" / "config.schema.yaml")
