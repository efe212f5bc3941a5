#!/usr/bin/env bash
# Build the book: bash scripts/build-book.sh
# Every notebook is re-executed (execute_notebooks: force); any Sphinx warning,
# nitpicky reference warning or notebook execution error makes this exit non-zero.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup-env.sh
export PATH="$ROOT/.venv/bin:$PATH"

# Start from an empty _build/html so that pages of removed or renamed sources
# do not linger there (the browser check visits every .html file).
rm -rf _build/html

# --all: re-read every page (a fresh Sphinx environment), so that warnings of
# pages unchanged since the previous build are raised again instead of being
# silently skipped by the incremental build.
status=0
"$ROOT/.venv/bin/jupyter-book" build . -W -n --keep-going --all || status=$?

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
