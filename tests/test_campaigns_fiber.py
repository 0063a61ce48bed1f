"""The run matrix of the fiber campaign (dem.campaigns.fiber) from a small config: which runs exist, how many,
the arguments each command gets, and the contradictions it refuses. No Snakemake, no DEM."""
import copy
import json
import shlex

import pytest

from dem.campaigns import fiber as B
from dem.errors import ConfigError

FIBER = {
    "packing": "fatigue4pb", "seeds": [1, 2], "e_cmod": 2e10, "k_ratio": 4.5, "e_f": 7.3e10, "a_f": 1.2e-4,
    "coupled_bar_offset": 0.0029, "k_ratio_int": 4.5, "eq520_reading": "consistent",
    "layout": {"length": 0.63, "height": 0.1, "span": 0.2},
    "monotonic": {"delta_v": [7.67e-5, 1e-4]},
    "shear_test": {"setup": "double_lap", "setups": ["rigid_layers", "double_lap"], "delta_s": 4e-4,
                   "kn_int": [2e6, 2e8], "degree": 3},
    "fv0_sweep": {"kn_int": [2e6, 2e9], "eps_max": 1.5e-4},
    "fatigue": {"c": 8.7e8, "alpha": -2.0, "beta": 3.0, "integrator": "adaptive", "tol": 0.05,
                "stop_ratio": 0.4, "max_cycles": 1e9},
    "cases": {"NR_150": {"bars": "none", "kt": None, "eps_max": 1.5e-4},
              "kt0.47_R_150": {"bars": "coupled", "kt": 0.47e9, "eps_max": 1.5e-4}},
    "fatigue_runs": [{"case": "NR_150", "seeds": [1, 2]}, {"case": "kt0.47_R_150", "seeds": [2]}],
}


def words(args):
    return shlex.split(args)


def values(args, flag):
    """The words after ``flag`` up to the next flag."""
    w = words(args)
    k = w.index(flag) + 1
    out = []
    while k < len(w) and not w[k].startswith("--"):
        out.append(w[k])
        k += 1
    return out


def test_runs_and_files():
    assert B.fatigue_runs(FIBER) == [("NR_150", 1), ("NR_150", 2), ("kt0.47_R_150", 2)]
    out = B.outputs(FIBER)
    assert out["monotonic"] == ["results/fiber/monotonic/seed1.nc", "results/fiber/monotonic/seed2.nc"]
    assert len(out["shear"]) == len(out["fv0"]) == 2 and out["fit"] == "results/fiber/kt_fit.json"
    assert out["fatigue"] == ["results/fiber/fatigue/NR_150_seed1.nc", "results/fiber/fatigue/NR_150_seed2.nc",
                              "results/fiber/fatigue/kt0.47_R_150_seed2.nc"]


def test_arguments_carry_the_config_values():
    mono = B.monotonic_args(FIBER)
    assert [float(v) for v in values(mono, "--delta-v")] == [7.67e-5, 1e-4]
    assert json.loads(values(mono, "--layout")[0]) == FIBER["layout"] and "--quiet" in words(mono)
    assert float(values(mono, "--coupled-bar-offset")[0]) == 0.0029
    shear = B.shear_args(FIBER)
    assert [float(v) for v in values(shear, "--kn-int")] == [2e6, 2e8]
    assert values(shear, "--setups") == ["rigid_layers", "double_lap"] and float(values(shear, "--length")[0]) == 0.63
    assert words(B.fit_args(FIBER)) == ["--setup", "double_lap", "--degree", "3"]
    fv0 = B.fv0_args(FIBER)
    assert json.loads(values(fv0, "--cases")[0]) == FIBER["cases"]
    assert [float(v) for v in values(fv0, "--kn-sweep")] == [2e6, 2e9]
    fat = B.fatigue_args(FIBER, "kt0.47_R_150")
    assert values(fat, "--case") == ["kt0.47_R_150"] and float(values(fat, "--c")[0]) == 8.7e8
    assert float(values(fat, "--max-cycles")[0]) == 1e9 and values(fat, "--integrator") == ["adaptive"]


@pytest.mark.parametrize("edit, key", [
    (lambda f: f["fatigue_runs"].append({"case": "nope", "seeds": [1]}), "nope"),
    (lambda f: f["fatigue_runs"].append({"case": "NR_150", "seeds": [7]}), "seed 7"),
    (lambda f: f["shear_test"].update(setup="layer_ends"), "fiber.shear_test.setup"),
])
def test_contradictions_name_the_key(edit, key):
    bad = copy.deepcopy(FIBER)
    edit(bad)
    with pytest.raises(ConfigError, match=key):
        B.check(bad)
    with pytest.raises(ConfigError, match="nope"):
        B.fatigue_args(FIBER, "nope")
