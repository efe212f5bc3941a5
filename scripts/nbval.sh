#!/usr/bin/env bash
# The nbval stage of scripts/run-tests.sh:  bash scripts/nbval.sh [NOTEBOOK...]
# (default: every notebook under book/).  Needs .venv (scripts/setup-env.sh).
#
# Strict nbval: each notebook is re-executed and every code cell's output must
# equal the output stored in it (tests/nbval_sanitize.cfg masks only memory
# addresses and ipykernel temp-file paths).
#
# It runs on a deliberately plain machine: NumPy's SIMD dispatch limited to its
# baseline (every dispatched feature named in NPY_DISABLE_CPU_FEATURES), OpenBLAS
# on one thread with an older core type (OPENBLAS_CORETYPE=Prescott on x86-64).
# The stored outputs are written at full speed (README: re-execute in place), so
# an output whose digits depend on the CPU's SIMD level, the BLAS kernel or the
# thread count fails here, not on a reader's machine.
#
# pytest-xdist runs the notebooks on every logical CPU (TEST_WORKERS=N to
# choose); --dist loadfile keeps all the cells of one notebook on one worker
# (one kernel, cells in order), which the plugin scripts/nbval_workers.py checks.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

nbs=("$@")
if [[ ${#nbs[@]} -eq 0 ]]; then
    shopt -s nullglob globstar
    nbs=(book/**/*.ipynb)
    shopt -u nullglob globstar
fi
if [[ ${#nbs[@]} -eq 0 ]]; then
    echo "no notebooks under book/: nothing for nbval to check" >&2
    exit 1
fi

dispatched="$(.venv/bin/python -c '
from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
print(" ".join(f for f in __cpu_dispatch__ if __cpu_features__.get(f)))')" || exit 1
env_=("NPY_DISABLE_CPU_FEATURES=$dispatched" OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1)
case "$(uname -m)" in
    x86_64|amd64) env_+=(OPENBLAS_CORETYPE=Prescott) ;;
    aarch64|arm64) env_+=(OPENBLAS_CORETYPE=ARMV8) ;;
esac
echo "[nbval] environment: ${env_[*]}"

env "${env_[@]}" PYTHONPATH="$ROOT/scripts${PYTHONPATH:+:$PYTHONPATH}" \
    .venv/bin/python -m pytest -ra -p no:cacheprovider -p nbval_workers \
    -n "${TEST_WORKERS:-logical}" --dist loadfile \
    --nbval --nbval-current-env --nbval-sanitize-with "$ROOT/tests/nbval_sanitize.cfg" \
    "${nbs[@]}"
