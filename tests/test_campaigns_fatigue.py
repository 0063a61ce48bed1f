"""The run matrix of the fatigue campaign (dem.campaigns.fatigue) from a small config: which runs exist, how
many, their tags, roles and arguments. No Snakemake, no DEM."""
import copy
import shlex

import pytest

from dem.campaigns import fatigue as F
from dem.errors import ConfigError

CONFIG = {
    "engine": {"thickness": 1.0},
    "packings": {k: {} for k in ("fatigue4pb", "fatigue4pb_r2.9", "fatigue_tc")},
    "fatigue": {
        "e_cmod": 2e10, "k_ratio": 4.5, "young": 11e9, "c": 1e9, "alpha": -2.0, "beta": 3.0, "eps_max": 1.5e-4,
        "integrator": "adaptive", "tol": 0.02, "dn_cycles": 100.0, "forward_start": "jump", "stop_ratio": 0.4,
        "residual_stiffness": 1e-6,
        "beam": {"span": 0.2, "overhang": 0.015, "support_length": 0.01, "support_band": 0.006,
                 "zone_length": 0.01, "zone_height": 0.015},
        "seed": 1, "ensemble_seeds": [1, 2], "symmetry": True, "coarse_packing": "fatigue4pb_r2.9",
        "sweeps": {"dn_cycles": [100.0, 1000.0], "dn_cycles_cycle1": [100.0], "c": [1e9, 1e10],
                   "c_forward": [], "alpha": [-1.0, -2.0], "beta": [3.0], "eps_max": [1.15e-4, 1.5e-4]},
        "calibration": {"c": 8.7e8, "seeds": [1, 2], "eps_max": [1.5e-4]},
        "tc": {"seeds": [1, 2]},
    },
}
DEFAULT = "fatigue4pb_s1_tol0.02_c1e+09_a-2_b3_e150"


def options(args):
    """{flag: value or True} of a command line."""
    out, words = {}, shlex.split(args)
    for k, w in enumerate(words):
        if w.startswith("--"):
            nxt = words[k + 1] if k + 1 < len(words) else "--"
            out[w] = True if nxt.startswith("--") and not nxt[2:3].isdigit() else nxt
    return out


def test_tags_spell_every_parameter():
    p = {"c": 1e10, "alpha": -2.5, "beta": 3.2, "eps_max": 1.15e-4, "integrator": "adaptive", "tol": 0.05,
         "dn_cycles": 100.0, "forward_start": "jump", "direction": 1.0}
    assert F.run_tag("fatigue4pb", 3, p) == "fatigue4pb_s3_tol0.05_c1e+10_a-2.5_b3.2_e115"
    fw = {**p, "integrator": "forward", "dn_cycles": 500.0}
    assert F.run_tag("fatigue4pb", 3, fw) == "fatigue4pb_s3_fw500j_c1e+10_a-2.5_b3.2_e115"
    assert F.run_tag("fatigue4pb", 3, {**fw, "forward_start": "cycle1"}).startswith("fatigue4pb_s3_fw500_c")
    assert F.run_tag("fatigue4pb", 3, {**p, "direction": -1.0}).endswith("_e115_minus")


def test_sweeps_share_their_common_points():
    spec, runs = F.spec_and_runs(CONFIG)
    assert spec["default"] == DEFAULT
    # the default is the C = 1e9 point, the alpha = -2 point, the beta = 3 point and the 150 um/m point
    assert spec["c"]["1000000000.0"] == spec["alpha"]["-2.0"] == spec["beta"]["3.0"] == spec["eps"]["0.00015"]
    assert spec["c"]["1000000000.0"] == DEFAULT and spec["default_seeds"][0] == DEFAULT
    assert spec["eps115"] == spec["eps"]["0.000115"] == spec["eps115_seeds"][0]
    # default, minus, r29, 2 dnc, 1 dnc_cycle1, C 1e10, alpha -1, eps 115, seed 2 of default / eps115 / r29,
    # 2 calibration beams, 2 bars
    assert len(runs) == 16
    assert sum(r["kind"] == "tc" for r in runs.values()) == 2
    assert spec["minus"].endswith("_minus") and spec["r29"].startswith("fatigue4pb_r2.9_s1_")
    assert spec["dnc"]["100.0"].split("_")[2] == "fw100j" and spec["dnc_cycle1"]["100.0"].split("_")[2] == "fw100"
    assert [runs[t]["seed"] for t in spec["calibration"]["0.00015"]] == [1, 2]
    assert spec["tc"] == ["fatigue_tc_s1_tol0.02_c1e+09_a-2_b3_e150", "fatigue_tc_s2_tol0.02_c1e+09_a-2_b3_e150"]


def test_run_arguments():
    _, runs = F.spec_and_runs(CONFIG)
    run = runs[DEFAULT]
    assert run["packing"] == "results/packings/fatigue4pb/seed1.h5"
    o = options(run["args"])
    assert float(o["--eps-max"]) == 1.5e-4 and float(o["--c"]) == 1e9 and o["--integrator"] == "adaptive"
    assert float(o["--span"]) == 0.2 and float(o["--young"]) == 11e9 and float(o["--thickness"]) == 1.0
    assert float(o["--direction"]) == 1.0 and float(o["--residual-stiffness"]) == 1e-6
    tc = runs["fatigue_tc_s2_tol0.02_c1e+09_a-2_b3_e150"]
    assert tc["packing"] == "results/packings/fatigue_tc/seed2.h5"
    assert "--span" not in options(tc["args"]) and "--young" not in options(tc["args"])
    cal = options(runs[F.spec_and_runs(CONFIG)[0]["calibration"]["0.00015"][1]]["args"])
    assert float(cal["--c"]) == 8.7e8


def test_outputs_are_sorted_by_kind_then_tag():
    _, runs = F.spec_and_runs(CONFIG)
    files = F.outputs(runs)
    beams = [f for f in files if f.startswith("results/fatigue/runs/")]
    assert files[: len(beams)] == sorted(beams) and len(files) == len(runs)
    assert files[len(beams):] == [f"results/fatigue/tc/fatigue_tc_s{s}_tol0.02_c1e+09_a-2_b3_e150.nc" for s in (1, 2)]


def test_optional_roles_and_an_unknown_packing():
    cfg = copy.deepcopy(CONFIG)
    cfg["fatigue"].update(symmetry=False, coarse_packing=None)
    cfg["fatigue"]["sweeps"]["eps_max"] = [1.5e-4]
    spec, runs = F.spec_and_runs(cfg)
    assert not {"minus", "r29", "r29_seeds", "eps115", "eps115_seeds"} & set(spec)
    cfg["fatigue"]["coarse_packing"] = "nope"
    with pytest.raises(ConfigError, match="nope"):
        F.spec_and_runs(cfg)
