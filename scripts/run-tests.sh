#!/usr/bin/env bash
# The one test command: bash scripts/run-tests.sh
# Runs every stage even after a failure, prints a summary, and exits non-zero
# if any stage failed.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

names=()
results=()
times=()
failed=0

stage() {  # stage NAME COMMAND...
    local name="$1"; shift
    local t0=$SECONDS rc=0
    printf '\n======== [run-tests] %s ========\n' "$name"
    "$@" || rc=$?
    local dt=$((SECONDS - t0))
    names+=("$name"); times+=("$dt")
    if [[ $rc -eq 0 ]]; then
        results+=("ok")
    else
        failed=$((failed + 1))
        if [[ $rc -eq 5 && "$name" == pytest* ]]; then
            results+=("FAILED (pytest exit 5: no tests were collected)")
        else
            results+=("FAILED (exit $rc)")
        fi
    fi
    printf '======== [run-tests] %s: %s (%ss) ========\n' "$name" "${results[-1]}" "$dt"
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

# The notebooks were executed once, by nbval, which proved their stored outputs
# reproduced: the book is built from those stored outputs without executing them
# again (bash scripts/build-book.sh --stored-outputs).  This stage runs, and
# reports, even if nbval failed.
build_book() { bash scripts/build-book.sh --stored-outputs; }

browser_check() { .venv/bin/python tests/tools/browser_check.py _build/html; }

# The floors of ttlib (the import-linter contract in pyproject.toml).
import_layers() { .venv/bin/lint-imports --config pyproject.toml; }

stage "setup-env" setup_env
# The browser is installed before the unit tests because tests/test_browser_check.py
# drives it too.
stage "browser-deps (chromium, chromedriver)" browser_deps
stage "lint-imports (the floors of ttlib)" import_layers
stage "pytest tests/ src/ttlib (unit, property, doctests)" unit_tests
stage "pytest --nbval book/ (stored notebook outputs)" notebook_tests
stage "jupyter-book build of the stored outputs" build_book
stage "browser check of _build/html" browser_check

printf '\n======== [run-tests] summary ========\n'
for i in "${!names[@]}"; do
    printf '  %-50s %6ss  %s\n' "${names[$i]}" "${times[$i]}" "${results[$i]}"
done
passed=$(( ${#names[@]} - failed ))
echo "stages: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
