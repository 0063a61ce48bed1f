#!/usr/bin/env bash
# Run every benchmark case single-threaded and keep the JSON figures in benchmarks/results/.
# Usage: benchmarks/run_all.sh [python]   (default: .venv/bin/python, else python3)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${1:-$( [ -x .venv/bin/python ] && echo .venv/bin/python || echo python3 )}
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
mkdir -p benchmarks/results
for case in engine packing wst_cohesive; do
    echo "== $case" >&2
    "$PY" -m dem bench --case "$case" --json | tee "benchmarks/results/$case.json"
done
