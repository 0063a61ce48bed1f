"""Your own asphalt: the run matrix and its argument strings against the commands' parsers, the example configs,
the summary's lives and ratios on hand-made runs (the reduced example end to end through Snakemake:
tests/test_workflow.py, on the reduced run's results)."""
import copy
import json
import math
import shlex
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from dem.analysis.own_material import markdown, read_run, summarize
from dem.campaigns import own_material as om
from dem.cli import build_parser
from dem.cli import main as cli
from dem.config import check_config, load_config
from dem.errors import ConfigError
from dem.io import write_netcdf

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "config"


@pytest.fixture(scope="module")
def thesis_cfg():
    return load_config(CONFIG / "config.yaml", CONFIG / "examples" / "my_mix.yaml")


@pytest.fixture(scope="module")
def ci_cfg():
    return load_config(CONFIG / "config.yaml", CONFIG / "ci.yaml", CONFIG / "examples" / "my_mix_ci.yaml")


def parse(command, args):
    return build_parser().parse_args([command, *shlex.split(args)])


def test_examples_are_valid_and_a_bad_value_is_named(thesis_cfg, ci_cfg):
    own = thesis_cfg["own_material"]
    assert own["name"] == "my_mix" and own["elastic_fit"] == "results/elastic/fit.json"
    assert ci_cfg["own_material"]["seeds"] == [1] and ci_cfg["own_material"]["ac_fit"] is None
    bad = copy.deepcopy(thesis_cfg)
    bad["own_material"]["nu"] = 0.6
    with pytest.raises(ConfigError, match=r"own_material\.nu = 0\.6"):
        check_config(bad, ROOT / "workflow" / "schemas" / "config.schema.yaml")


def test_run_matrix(thesis_cfg):
    own = thesis_cfg["own_material"]
    runs = om.runs(own)
    assert len(runs) == 3 * len(own["seeds"]) == 9
    assert runs["grid_kt_seed2"] == {"case": "grid_kt", "seed": 2}
    cases = om.cases(own)
    assert cases == {"no_grid": {"bars": "none", "kt": None, "eps_max": 1.5e-4},
                     "grid": {"bars": "grid", "kt": None, "eps_max": 1.5e-4},
                     "grid_kt": {"bars": "coupled", "kt": 1e9, "eps_max": 1.5e-4}}
    p = om.paths(own)
    assert p["summary"] == "results/my_mix/summary.md" and len(p["runs"]) == 9 and len(p["shear"]) == 3
    for name in ("fiber", "../x", ""):
        with pytest.raises(ConfigError, match="own_material.name"):
            om.out_dir({**own, "name": name})


def test_argument_strings_parse_with_the_commands(thesis_cfg):
    own, fiber = thesis_cfg["own_material"], thesis_cfg["fiber"]
    contact = "--packing p.h5 --e-cmod 2e10 --k-ratio 4.5"
    a = parse("fiber-fatigue", f"{contact} --fit f.json {om.fatigue_args(own, fiber, 'grid_kt')} --out r.nc")
    assert a.case == "grid_kt" and json.loads(a.cases) == json.loads(json.dumps(om.cases(own)))
    assert (a.e_f, a.a_f, a.c, a.stop_ratio) == (7.3e10, 1.2e-4, fiber["fatigue"]["c"], 0.4)
    assert json.loads(a.layout) == fiber["layout"]
    s = parse("fiber-shear", f"{contact} {om.shear_args(own, fiber)} --out s.nc")
    assert s.kn_int == fiber["shear_test"]["kn_int"] and s.setups == [fiber["shear_test"]["setup"]]
    f = parse("fiber-fit", f"{om.fit_args(fiber)} --out k.json s.nc")
    assert f.setup == fiber["shear_test"]["setup"]
    c = parse("calibrate", om.calibrate_args(own))
    assert (c.E, c.nu, c.tensile_strength, c.G_IC) == (11e9, 0.34, 2e6, 120.0)
    assert c.fit == "results/elastic/fit.json" and c.ac_fit == "results/wst_cohesive/ac_contact.json"
    # thesis coefficients and no AC calibration: (E, nu) only
    c = parse("calibrate", om.calibrate_args({**own, "elastic_fit": "thesis", "ac_fit": None}))
    assert c.thesis and c.tensile_strength is None and c.G_IC is None
    assert om.fit_inputs({**own, "elastic_fit": "thesis", "ac_fit": None}) == {}
    with pytest.raises(ConfigError, match="case 'bonded'"):
        om.fatigue_args(own, fiber, "bonded")


def fake_run(path, case, seed, life, fv0, stopped_by="stop_ratio"):
    """A fiber-fatigue file: F/F_0 falls linearly in log N from 1 at N = 1 to 0.4 at N = life."""
    n = np.logspace(0, math.log10(life), 20)
    ratio = 1 - 0.6 * np.log(n) / math.log(life)
    ds = xr.Dataset({"n_cycles": ("step", n), "ratio": ("step", ratio), "force": ("step", fv0 * ratio)},
                    attrs={"case": case, "seed": seed, "cycles_to_stop": life if stopped_by == "stop_ratio"
                           else float("nan"), "stopped_by": stopped_by, "fv0": fv0, "kn_int": float("nan")})
    write_netcdf(ds, path)
    return str(path)


CAL = {"e_cmod": 2.05e10, "k_ratio": 4.5, "sigma_n": 4e6, "g_c": 200.0, "source": "fit.json",
       "ac_source": "ac.json", "extrapolated": False}


def test_summary_lives_and_ratios(tmp_path, thesis_cfg):
    own = thesis_cfg["own_material"]
    lives = {"no_grid": (1e5, 2e5), "grid": (4e5, 4e5), "grid_kt": (1e6, 3e6)}
    runs = [read_run(fake_run(tmp_path / f"{c}_{s}.nc", c, s, lv[s - 1], 3000.0 + s))
            for c, lv in lives.items() for s in (1, 2)]
    s = summarize(runs, CAL, own)
    assert s["cases"]["no_grid"]["life"] == pytest.approx(1.5e5)
    assert s["cases"]["grid"]["life_ratio"] == pytest.approx(4e5 / 1.5e5, rel=1e-12)
    assert s["cases"]["grid_kt"]["life_ratio"] == pytest.approx(2e6 / 1.5e5, rel=1e-12)
    assert s["cases"]["grid_kt"]["life_ratio_per_seed"] == pytest.approx([10.0, 15.0])
    assert s["cases"]["grid"]["fv0"] == pytest.approx(3001.5)
    md = markdown(s)
    assert "| bonded grid | 3002 | 4e+05 |" in md and "2.667" in md and "E_cmod = 2.05e+10 Pa" in md
    # a run that never reached the stop ratio has no life, and the page says why
    runs[1] = read_run(fake_run(tmp_path / "ng2.nc", "no_grid", 2, 2e5, 3002.0, stopped_by="max_cycles"))
    s = summarize(runs, CAL, own)
    assert math.isnan(s["cases"]["no_grid"]["life"]) and math.isnan(s["cases"]["grid"]["life_ratio"])
    assert "- (max_cycles)" in markdown(s)
    with pytest.raises(ConfigError, match="no run of case grid_kt"):
        summarize([r for r in runs if r["case"] != "grid_kt"], CAL, own)


def test_summary_command(tmp_path, thesis_cfg):
    own = thesis_cfg["own_material"]
    runs = [fake_run(tmp_path / f"{c}.nc", c, 1, lv, 3000.0) for c, lv in
            (("no_grid", 1e5), ("grid", 3e5), ("grid_kt", 2e6))]
    cal = tmp_path / "calibration.json"
    cal.write_text(json.dumps(CAL))
    out = tmp_path / "out"
    assert cli(["own-material-summary", "--calibration", str(cal), "--material", json.dumps(own), "--runs", *runs,
                "--out-md", str(out / "summary.md"), "--out-fig", str(out / "summary.png"),
                "--out-json", str(out / "summary.json")]) == 0
    d = json.loads((out / "summary.json").read_text())
    assert [d["cases"][c]["life"] for c in om.CASES] == [1e5, 3e5, 2e6]
    assert d["cases"]["grid"]["life_ratio"] == pytest.approx(3.0) and d["provenance"]["git_commit"]
    assert (out / "summary.png").stat().st_size > 0 and "| grid on an interface of K_t |" in (
        out / "summary.md").read_text()


def test_args_command(tmp_path, capsys):
    cal = tmp_path / "calibration.json"
    cal.write_text(json.dumps(CAL))
    assert cli(["own-material-args", "--calibration", str(cal)]) == 0
    assert capsys.readouterr().out.split() == ["--e-cmod", "20500000000.0", "--k-ratio", "4.5"]
    assert cli(["own-material-args", "--calibration", str(tmp_path / "none.json")]) == 2
