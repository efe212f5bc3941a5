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

unit_tests() { .venv/bin/python -m pytest tests/; }

notebook_tests() {
    # Strict nbval: the outputs stored in every notebook under book/ must be
    # reproduced (pytest.ini keeps _build/ copies out of the collection).
    shopt -s nullglob globstar
    local nbs=(book/**/*.ipynb)
    shopt -u nullglob globstar
    if [[ ${#nbs[@]} -eq 0 ]]; then
        echo "no notebooks under book/: nothing for nbval to check" >&2
        return 1
    fi
    .venv/bin/python -m pytest --nbval --nbval-current-env \
        --nbval-sanitize-with tests/nbval_sanitize.cfg book/
}

build_book() { bash scripts/build-book.sh; }

browser_check() { .venv/bin/python tests/tools/browser_check.py _build/html; }

stage "setup-env" setup_env
# The browser is installed before the unit tests because tests/test_browser_check.py
# drives it too.
stage "browser-deps (chromium, chromedriver)" browser_deps
stage "pytest tests/ (unit and property tests)" unit_tests
stage "pytest --nbval book/ (stored notebook outputs)" notebook_tests
stage "jupyter-book build (-W -n --keep-going)" build_book
stage "browser check of _build/html" browser_check

printf '\n======== [run-tests] summary ========\n'
for i in "${!names[@]}"; do
    printf '  %-50s %6ss  %s\n' "${names[$i]}" "${times[$i]}" "${results[$i]}"
done
passed=$(( ${#names[@]} - failed ))
echo "stages: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
