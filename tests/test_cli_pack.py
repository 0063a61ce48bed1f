"""``python -m dem pack`` and ``python -m dem inspect``: round trip, and bad arguments (exit 2, no file)."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent


def _dem(*args):
    return subprocess.run([sys.executable, "-m", "dem", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=300)


def test_pack_inspect_round_trip(tmp_path):
    out = tmp_path / "p.h5"
    res = _dem("pack", "--width", "0.02", "--height", "0.03", "--rmean", "0.001", "--seed", "3",
               "--out", str(out), "--quiet")
    assert res.returncode == 0, res.stderr
    assert out.is_file()
    res = _dem("inspect", str(out), "--json")
    assert res.returncode == 0, res.stderr
    s = json.loads(res.stdout)
    for k in ("n_particles", "n_contacts", "mean_coordination", "overlap_ratio", "n_floaters", "porosity",
              "seed"):
        assert k in s, k
    assert s["seed"] == 3
    assert s["n_floaters"] == 0
    assert abs(s["overlap_ratio"] - 1e-9) < 0.2e-9
    assert s["mean_coordination"] == pytest.approx(2 * s["n_contacts"] / s["n_particles"])
    # inspect recomputes from the arrays: compare with the file's arrays and the generator's stats
    from dem.packing import load_packing

    pk = load_packing(out)
    assert s["n_particles"] == pk.particles.n == pk.stats["n_particles"]
    phi = float(np.sum(np.pi * pk.particles.r**2)) / (0.02 * 0.03)
    assert s["porosity"] == pytest.approx(1 - phi, rel=1e-12)
    for k in ("n_contacts", "overlap_ratio", "n_floaters"):
        assert s[k] == pk.stats[k]


@pytest.mark.parametrize("args, words", [
    (["--rmean", "-0.001"], ["rmean", "-0.001", "> 0"]),
    (["--ratio", "0.5"], ["ratio", "0.5", ">= 1"]),
    (["--width", "0.001"], ["box", "0.001", "R_max"]),
    (["--set", "not_a_key=3"], ["unknown", "not_a_key", "allowed"]),
    (["--bogus", "1"], ["unrecognized", "--bogus"]),
])
def test_bad_arguments_exit_2_no_file(tmp_path, args, words):
    out = tmp_path / "bad.h5"
    base = {"--width": "0.02", "--height": "0.02", "--rmean": "0.001", "--seed": "1"}
    for k, v in zip(args[::2], args[1::2]):
        if k in base:
            base[k] = v
    extra = [a for k, v in zip(args[::2], args[1::2]) if k not in base for a in (k, v)]
    cli = ["pack"] + [a for kv in base.items() for a in kv] + extra + ["--out", str(out), "--quiet"]
    res = _dem(*cli)
    assert res.returncode == 2, (res.returncode, res.stderr)
    for w in words:
        assert w in res.stderr, (w, res.stderr)
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_inspect_missing_file_exit_2(tmp_path):
    res = _dem("inspect", str(tmp_path / "none.h5"), "--json")
    assert res.returncode == 2
    assert "none.h5" in res.stderr
