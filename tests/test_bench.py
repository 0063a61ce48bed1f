"""Smoke test of ``python -m dem bench``: it runs on a tiny lattice and reports positive figures.

Speed targets belong to the benchmark itself (benchmarks/README.md), never to timed tests.
"""
import json

import numpy as np
import pytest

from dem import bench, cli


def test_engine_case_runs_on_a_tiny_lattice_and_reports_positive_figures(capsys):
    assert cli.main(["bench", "--json", "--sizes", "6x6,8x5", "--steps", "30", "--repeat", "1"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["case"] == "engine"
    assert set(out["sizes"]) == {"36", "40"}
    # the result carries its provenance (commit, package versions, the arguments)
    assert {"git_commit", "package_versions"} <= set(out["provenance"])
    assert json.loads(out["provenance"]["config"])["steps"] == 30
    for size, fig in out["sizes"].items():
        assert fig["n_particles"] == int(size)
        assert fig["n_contacts"] > fig["n_particles"]  # a bonded triangular lattice: about 3 per particle
        assert fig["steps"] == 30
        for key in ("wall_s", "contact_steps_per_s", "particle_steps_per_s"):
            assert fig[key] > 0
    machine = out["machine"]
    assert machine["cpu_model"] and machine["numba"] and machine["numba_num_threads"] >= 1


def test_lattice_is_fully_bonded_with_fixed_bottom_and_pulled_top():
    sim = bench.bonded_lattice(5, 4)
    n_cols, n_rows = 5, 4
    # interior disks of a triangular lattice touch 6 neighbours: 3 bonds per disk away from the edges
    assert sim.c.m == (n_cols - 1) * n_rows + (2 * n_cols - 1) * (n_rows - 1)
    assert np.all(sim.c.law == 1)
    bottom, top = sim.groups["bottom"].index, sim.groups["top"].index
    assert np.all(sim.dof_value[bottom] == 0.0) and np.all(sim.dof_mode[bottom] == 1)
    assert np.all(sim.dof_value[top, 1] > 0.0)


def test_bad_sizes_are_refused_with_exit_code_2(capsys):
    assert cli.main(["bench", "--sizes", "12", "--steps", "5"]) == 2
    assert "--sizes" in capsys.readouterr().err


def test_packing_case_reports_wall_time_and_particle_count(capsys, monkeypatch):
    monkeypatch.setitem(bench.PACKING_CASE, "width", 0.01)  # a tiny box instead of the 96 mm x 288 mm plate
    monkeypatch.setitem(bench.PACKING_CASE, "height", 0.01)
    monkeypatch.setitem(bench.PACKING_CASE, "r_mean", 0.001)
    assert cli.main(["bench", "--case", "packing", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["case"] == "packing" and out["wall_s"] > 0 and out["n_particles"] > 10
    assert out["params"]["width"] == 0.01


def test_wst_cohesive_case_times_a_fixed_number_of_steps(capsys, monkeypatch):
    for k, v in {"width": 0.04, "height": 0.044, "r_mean": 0.0012, "crack_length": 0.014, "groove_width": 0.008,
                 "groove_depth": 0.008}.items():  # a small specimen instead of the 200 mm WST of 4.3.2
        monkeypatch.setitem(bench.WST_CASE, k, v)
    assert cli.main(["bench", "--case", "wst_cohesive", "--wst-steps", "300", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["case"] == "wst_cohesive" and out["steps"] == 300 and out["n_particles"] > 50
    assert out["steps_per_s"] == pytest.approx(300 / out["wall_s"])
    assert cli.main(["bench", "--case", "wst_cohesive", "--wst-steps", "0"]) == 2
