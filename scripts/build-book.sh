#!/usr/bin/env bash
# Build the book:  bash scripts/build-book.sh
#   Every notebook is re-executed (_config.yml: execute_notebooks: force), so
#   the book shows what the code produces now; any Sphinx warning, nitpicky
#   reference warning or notebook execution error makes this exit non-zero.
#
# bash scripts/build-book.sh --stored-outputs
#   Renders the outputs stored in the notebooks, without executing them
#   (execute_notebooks: off, from a copy of _config.yml written to
#   _build/_config.stored-outputs.yml).  scripts/run-tests.sh builds this way
#   right after its nbval stage has re-executed every notebook and compared
#   each output with the stored one, so each notebook is executed once per
#   test run.  On its own it proves nothing about the outputs: use the plain
#   command to read a book you changed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

unset PYTHONDONTWRITEBYTECODE   # bytecode written once, on first import: see scripts/setup-env.sh

config=()
case "${1:-}" in
    "") ;;
    --stored-outputs) config=(--config "$ROOT/_build/_config.stored-outputs.yml") ;;
    *) echo "usage: bash scripts/build-book.sh [--stored-outputs]" >&2; exit 2 ;;
esac

bash scripts/setup-env.sh
export PATH="$ROOT/.venv/bin:$PATH"

# Start from an empty _build/html so that pages of removed or renamed sources
# do not linger there (the browser check visits every .html file).
rm -rf _build/html

if [[ ${#config[@]} -gt 0 ]]; then
    mkdir -p _build
    "$ROOT/.venv/bin/python" - <<'PY'
import os
import yaml
with open("_config.yml") as f:
    cfg = yaml.safe_load(f)
cfg["execute"]["execute_notebooks"] = "off"
# local extension folders are relative to the config file: keep them pointing at the book's
local = cfg.get("sphinx", {}).get("local_extensions") or {}
cfg["sphinx"]["local_extensions"] = {k: os.path.abspath(v) for k, v in local.items()}
with open("_build/_config.stored-outputs.yml", "w") as f:
    f.write("# written by scripts/build-book.sh --stored-outputs from _config.yml; do not edit\n")
    yaml.safe_dump(cfg, f, sort_keys=False, allow_unicode=True)
PY
    echo "[build-book] rendering the stored outputs (execute_notebooks: off)"
fi

# --all: re-read every page (a fresh Sphinx environment), so that warnings of
# pages unchanged since the previous build are raised again instead of being
# silently skipped by the incremental build.
status=0
"$ROOT/.venv/bin/jupyter-book" build . -W -n --keep-going --all "${config[@]}" || status=$?

if [[ $status -ne 0 ]]; then
    echo "[build-book] FAILED (exit $status): see the warnings/errors above" >&2
    exit "$status"
fi
if [[ ! -f _build/html/index.html ]]; then
    echo "[build-book] FAILED: _build/html/index.html was not produced" >&2
    exit 1
fi
echo "[build-book] the book is at $ROOT/_build/html/index.html"
echo "[build-book] view it with: python3 -m http.server -d _build/html 8000  (then open http://127.0.0.1:8000)"
