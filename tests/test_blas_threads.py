"""The command line runs BLAS single-threaded unless NUMBA_NUM_THREADS or the user's variable asks."""
import os
import subprocess
import sys

from dem.blas_threads import BLAS_VARIABLES, default_blas_threads

PROBE = "import dem.cli, os; print(os.environ['OPENBLAS_NUM_THREADS'], os.environ['MKL_NUM_THREADS'])"


def test_defaults_follow_numba_threads_and_keep_user_values():
    assert default_blas_threads({}) == {k: "1" for k in BLAS_VARIABLES}
    assert default_blas_threads({"NUMBA_NUM_THREADS": "2"}) == {k: "2" for k in BLAS_VARIABLES}
    env = {"NUMBA_NUM_THREADS": "2", "OPENBLAS_NUM_THREADS": "4"}
    assert default_blas_threads(env) == {"OPENBLAS_NUM_THREADS": "4", "MKL_NUM_THREADS": "2"}


def _probe(**extra):
    env = {k: v for k, v in os.environ.items() if k not in BLAS_VARIABLES + ("NUMBA_NUM_THREADS",)}
    env.update(extra)
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    return out.stdout.split()


def test_cli_import_sets_them_before_numpy():
    assert _probe() == ["1", "1"]
    assert _probe(NUMBA_NUM_THREADS="2") == ["2", "2"]
    assert _probe(OPENBLAS_NUM_THREADS="3") == ["3", "1"]
