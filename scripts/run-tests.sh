#!/usr/bin/env bash
# The one test command: bash scripts/run-tests.sh
# Runs every stage even after a failure, prints a summary, and exits non-zero
# if any stage failed.
#
# After set-up, the stages that do not depend on each other run side by side
# (both cores stay busy while one stage waits or runs on one core): the unit
# tests, nbval, lint-imports, and the book build followed by the browser check.
# Each stage's output goes to its own log, printed whole when the stage ends;
# TEST_SEQUENTIAL=1 runs them one after another instead (e.g. to time each alone).
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

unset PYTHONDONTWRITEBYTECODE   # bytecode written once, on first import: see scripts/setup-env.sh

LOGS="$(mktemp -d)"
trap 'rm -rf "$LOGS"' EXIT
T_START=$SECONDS
n_stages=0

# stage NAME COMMAND...: run one stage, its output in $LOGS/<k>.log, printed when it ends
# (under a lock, so that stages ending together do not interleave); its result and time
# go to $LOGS/<k>.result and $LOGS/<k>.s for the summary.
stage() {
    local name="$1"; shift
    n_stages=$((n_stages + 1))
    local k; k=$(printf '%02d' "$n_stages")
    echo "$name" > "$LOGS/$k.name"
    local t0=$SECONDS rc=0 result
    "$@" > "$LOGS/$k.log" 2>&1 < /dev/null || rc=$?
    local dt=$((SECONDS - t0))
    if [[ $rc -eq 0 ]]; then
        result="ok"
    elif [[ $rc -eq 5 && "$name" == pytest* ]]; then
        result="FAILED (pytest exit 5: no tests were collected)"
    else
        result="FAILED (exit $rc)"
    fi
    echo "$result" > "$LOGS/$k.result"
    echo "$dt" > "$LOGS/$k.s"
    {
        flock 9 2>/dev/null || true
        printf '\n======== [run-tests] %s ========\n' "$name"
        cat "$LOGS/$k.log"
        printf '======== [run-tests] %s: %s (%ss, ended %ss after the start) ========\n' \
            "$name" "$result" "$dt" "$((SECONDS - T_START))"
    } 9> "$LOGS/print.lock"
}

setup_env() { bash scripts/setup-env.sh; }

browser_deps() {
    # Debian's chromium + chromedriver (never Selenium Manager, which would download).
    if [[ -x /usr/bin/chromium && -x /usr/bin/chromedriver ]]; then
        echo "chromium and chromedriver already installed: $(/usr/bin/chromium --version 2>/dev/null)"
        return 0
    fi
    local sudo=()
    if [[ $(id -u) -ne 0 ]]; then
        command -v sudo >/dev/null || { echo "need root (or sudo) to apt-get install chromium" >&2; return 1; }
        sudo=(sudo)
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -q &&
    "${sudo[@]}" apt-get install -y -q --no-install-recommends chromium chromium-driver fonts-dejavu-core &&
    /usr/bin/chromium --version
}

# Both cores busy: pytest-xdist with one worker per logical CPU (TEST_WORKERS=N
# to choose).  --dist loadgroup: each test goes to whichever worker is idle,
# except that tests/conftest.py keeps the tests of a file that share a module or
# session fixture on one worker (the fixture is computed once).  The nbval
# stage keeps all the cells of one notebook on one worker (scripts/nbval.sh).
WORKERS="${TEST_WORKERS:-logical}"

# Unit and property tests, and the doctests of the library (--doctest-modules).
unit_tests() {
    .venv/bin/python -m pytest -n "$WORKERS" --dist loadgroup --doctest-modules tests/ src/ttlib
}

# Strict nbval of every notebook under book/, on every CPU, with NumPy's SIMD
# dispatch limited to its baseline and OpenBLAS on one thread with an older core
# type (see scripts/nbval.sh).
notebook_tests() { bash scripts/nbval.sh; }

# The notebooks are executed once, by nbval, which proves their stored outputs
# reproduced: the book is built from those stored outputs without executing them
# again (bash scripts/build-book.sh --stored-outputs), side by side with nbval
# (both only read the notebooks), so it reports even if nbval fails.
build_book() { bash scripts/build-book.sh --stored-outputs; }

browser_check() { .venv/bin/python tests/tools/browser_check.py _build/html; }

# The floors of ttlib (the import-linter contract in pyproject.toml).
import_layers() { .venv/bin/lint-imports --config pyproject.toml; }

stage "setup-env" setup_env
# The browser is installed before the unit tests because tests/test_browser_check.py
# drives it too.
stage "browser-deps (chromium, chromedriver)" browser_deps
T_SETUP=$((SECONDS - T_START))

if [[ "${TEST_SEQUENTIAL:-0}" == 1 ]]; then
    stage "lint-imports (the floors of ttlib)" import_layers
    stage "pytest tests/ src/ttlib (unit, property, doctests)" unit_tests
    stage "pytest --nbval book/ (stored notebook outputs)" notebook_tests
    stage "jupyter-book build of the stored outputs" build_book
    stage "browser check of _build/html" browser_check
else
    # each background stage gets its number (the order of the summary) before it starts
    n_stages=2; stage "lint-imports (the floors of ttlib)" import_layers &
    n_stages=3; stage "pytest tests/ src/ttlib (unit, property, doctests)" unit_tests &
    n_stages=4; stage "pytest --nbval book/ (stored notebook outputs)" notebook_tests &
    n_stages=5; { stage "jupyter-book build of the stored outputs" build_book
                  stage "browser check of _build/html" browser_check; } &
    wait
fi

printf '\n======== [run-tests] summary ========\n'
failed=0
total=0
for f in "$LOGS"/*.name; do
    k="$(basename "$f" .name)"
    name="$(cat "$f")"
    result="$(cat "$LOGS/$k.result" 2>/dev/null || echo "FAILED (did not finish)")"
    printf '  %-50s %6ss  %s\n' "$name" "$(cat "$LOGS/$k.s" 2>/dev/null || echo '?')" "$result"
    total=$((total + 1))
    [[ "$result" == ok ]] || failed=$((failed + 1))
done
mode="side by side"; [[ "${TEST_SEQUENTIAL:-0}" == 1 ]] && mode="one after another"
printf '  wall time: %ss (set-up %ss, then the other stages %s)\n' "$((SECONDS - T_START))" "$T_SETUP" "$mode"
echo "stages: $((total - failed)) passed, $failed failed"
[[ $failed -eq 0 ]]
