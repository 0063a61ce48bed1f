"""benchmarks/quasi_static_rerun.py rebuilds a run's command line from its provenance config: the rebuilt
line parses to the same arguments, less the explicit-only ones (the quasi-static solver refuses them)."""
import importlib.util
from pathlib import Path

import pytest

from dem.cli import build_parser

SPEC = importlib.util.spec_from_file_location(
    "quasi_static_rerun", Path(__file__).resolve().parent.parent / "benchmarks" / "quasi_static_rerun.py")
rerun = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(rerun)

LINES = {
    "cracked-plate": ["--packing", "p.h5", "--half-crack", "0.0105", "--e-cmod", "2e10", "--k-ratio", "3.5",
                      "--fn-max", "7200.0", "--fs-max", "7200.0", "--velocity", "0.01", "--record-every", "100",
                      "--ends", "free"],
    "wst-brittle": ["--packing", "p.h5", "--a-over-b", "0.7", "--e-cmod", "2e10", "--k-ratio", "3.5",
                    "--fn-max", "6000.0", "--fs-max", "6000.0", "--v-h", "0.002"],
    "wst-cohesive": ["--packing", "p.h5", "--ac-e-cmod", "2.046e10", "--ac-k-ratio", "4.28", "--ac-sigma", "4e6",
                     "--ac-g-c", "100", "--w-i", "0.002", "--int-E", "8e5", "--thesis-fit", "--v-h", "0.001",
                     "--delta-max", "0.0008", "--energy-width", "diameter"],
}


@pytest.mark.parametrize("command", sorted(LINES))
def test_rebuilt_line_parses_to_the_run_arguments(command):
    parser = build_parser()
    ran = vars(parser.parse_args([command, *LINES[command], "--out", "x.nc"]))
    config = {k: v for k, v in ran.items() if not k.startswith("_")}
    again = vars(parser.parse_args(rerun.argv_of(config, command) + ["--out", "y.nc"]))
    dropped = rerun.explicit_only(command)
    for key, value in config.items():
        if key in dropped or key in rerun.NOT_OPTIONS:
            continue
        assert again[key] == value, key
    # the explicit-only options are not passed on: the commands leave them unset (None), which the
    # quasi-static solver accepts
    assert config["record_every" if command == "cracked-plate" else "v_h"] is not None
    assert all(again[k] is None for k in dropped if k in again)


def test_crack_jaccard_reads_the_first_80_percent_of_each_crack_as_unordered_pairs():
    import math

    import numpy as np

    a = {"break_i": np.array([1, 3, 5, 7, 9]), "break_j": np.array([2, 4, 6, 8, 10])}
    # the same first contacts, one written (j, i), then a different tail: k = ceil(0.8 x 4) = 4 of each
    b = {"break_i": np.array([2, 3, 5, 11]), "break_j": np.array([1, 4, 12, 13])}
    # A = {12, 34, 56, 78}, B = {12, 34, 5-12, 11-13}: 2 shared of 6
    assert rerun.crack_jaccard(a, b) == pytest.approx(2 / 6)
    assert rerun.crack_jaccard(a, a) == 1.0
    assert math.isnan(rerun.crack_jaccard(a, {"break_i": np.zeros(0, int), "break_j": np.zeros(0, int)}))
