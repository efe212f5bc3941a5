#!/usr/bin/env bash
# Prepare everything the book and the tests need, idempotently:
#   0. the interpreter is checked first: Python 3.11 to 3.13 ($PYTHON, default
#      python3; or .venv/bin/python if .venv exists);
#   1. .venv/ (created with $PYTHON if missing) with the exact pins of
#      requirements.txt and ttlib installed editable from src/ (by uv, itself
#      pinned there and installed by pip; pip if uv fails); the bytecode of the
#      installed packages is written when they are first imported, not
#      compiled for all of them at install (see PYTHONDONTWRITEBYTECODE below);
#   2. MathJax 3.2.2 (from the npm registry, integrity-checked) in
#      _vendor/mathjax/, which Sphinx copies to _build/html/mathjax/.
# A second run only compares two stamp files and does nothing else.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# Python writes the bytecode of what it imports (under .venv/, src/ and tests/, all
# ignored by git): each module is compiled once, by the first process that
# imports it, instead of at install for every file of every package (3 s of
# compiling instead of 20 s of CPU) or, with PYTHONDONTWRITEBYTECODE set by the
# caller, again in every test worker, kernel and build.
unset PYTHONDONTWRITEBYTECODE

PYTHON="${PYTHON:-python3}"
VENV="$ROOT/.venv"

# ------------------------------------------------------- 0. the interpreter
# The supported range, as in pyproject.toml's requires-python (the pins of
# requirements.txt need 3.11 or newer; 3.11, 3.12 and 3.13 are the ones tried).
PY_MIN="3.11"
PY_MAX="3.13"
# The interpreter that will run: the venv's if it exists, else $PYTHON.
if [[ -x "$VENV/bin/python" ]]; then PY_CHECK="$VENV/bin/python"; else PY_CHECK="$PYTHON"; fi
py_found="$("$PY_CHECK" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])' 2>/dev/null || true)"
if [[ -z "$py_found" ]] || ! "$PY_CHECK" -c "import sys; sys.exit(not ((${PY_MIN/./,}) <= sys.version_info[:2] <= (${PY_MAX/./,})))" 2>/dev/null; then
    printf '[setup-env] ERROR: %s is Python %s, but Python %s to %s is needed; choose another with e.g. %sPYTHON=/path/to/python3.13 bash scripts/run-tests.sh\n' \
        "$PY_CHECK" "${py_found:-(not found)}" "$PY_MIN" "$PY_MAX" \
        "$([[ "$PY_CHECK" == "$VENV/bin/python" ]] && echo "rm -rf .venv; ")" >&2
    exit 1
fi

MATHJAX_VERSION="3.2.2"
# dist.integrity of mathjax@3.2.2 as published on the npm registry
MATHJAX_INTEGRITY="sha512-Bt+SSVU8eBG27zChVewOicYs7Xsdt40qm4+UpHyX7k0/O9NliPc+x77k1/FEsPsjKPZGJvtRZM1vO+geW0OhGw=="
MATHJAX_DEST="$ROOT/_vendor/mathjax"
MATHJAX_STAMP="$ROOT/_vendor/.mathjax.stamp"   # kept out of the HTML by exclude_patterns

log() { printf '[setup-env] %s\n' "$*"; }

# ---------------------------------------------------------------- 1. venv
if [[ ! -x "$VENV/bin/python" ]]; then
    log "creating $VENV with $($PYTHON --version 2>&1)"
    "$PYTHON" -m venv "$VENV"
fi

hash_inputs() {
    # Everything that changes what must be installed.
    cat requirements.txt pyproject.toml | "$VENV/bin/python" -c \
        'import hashlib,sys; print(hashlib.sha256(sys.stdin.buffer.read()).hexdigest())'
}

PIP_STAMP="$VENV/.ttlib-book-requirements.sha256"
want="$(hash_inputs)"
have="$(cat "$PIP_STAMP" 2>/dev/null || true)"

# The editable install must point at *this* checkout (a copied venv would not).
editable_ok() {
    "$VENV/bin/python" - "$ROOT" <<'EOF' 2>/dev/null
import importlib.util, os, sys
spec = importlib.util.find_spec("ttlib")   # locates the package without importing it
root = os.path.realpath(sys.argv[1])
ok = spec is not None and spec.origin and \
    os.path.realpath(spec.origin).startswith(os.path.join(root, "src") + os.sep)
sys.exit(0 if ok else 1)
EOF
}

# The installer: uv (pinned in requirements.txt like every package, so the venv
# holds the same packages either way), installed first with pip; it installs the
# same exact pins several times faster than pip (downloads in parallel, its own
# cache in ~/.cache/uv, or $UV_CACHE_DIR).  uv reads no pip configuration: if it
# fails (e.g. an index that only pip's configuration names), pip installs
# instead.  TTLIB_INSTALLER=pip skips uv.
install_requirements() {
    export PIP_DISABLE_PIP_VERSION_CHECK=1
    local uv_pin
    uv_pin="$(grep -E '^uv==' requirements.txt || true)"
    if [[ "${TTLIB_INSTALLER:-uv}" == uv && -n "$uv_pin" ]]; then
        log "installing $uv_pin, then requirements.txt with it"
        if "$VENV/bin/python" -m pip install --quiet --no-input "$uv_pin" &&
           "$VENV/bin/uv" pip install --quiet --python "$VENV/bin/python" -r requirements.txt &&
           "$VENV/bin/uv" pip install --quiet --python "$VENV/bin/python" --no-deps -e .; then
            return 0
        fi
        log "uv failed: installing with pip instead"
    fi
    log "installing requirements.txt into .venv (pip)"
    "$VENV/bin/python" -m pip install --quiet --no-input -r requirements.txt
    log "installing ttlib (editable, --no-deps)"
    "$VENV/bin/python" -m pip install --quiet --no-input --no-deps -e .
}

if [[ "$want" != "$have" ]] || ! editable_ok; then
    install_requirements
    editable_ok || { log "ERROR: ttlib does not import from $ROOT/src"; exit 1; }
    echo "$want" > "$PIP_STAMP"
else
    log ".venv up to date (requirements.txt unchanged)"
fi

# ------------------------------------------------- npm packages, checked by hash
# npm_tarball NAME VERSION INTEGRITY: the path of NAME-VERSION.tgz in the cache,
# fetched from the npm registry if it is not there, and checked against its
# published dist.integrity (sha512) either way.  It runs in $(...): its messages go
# to stderr, and its exit ends the script (set -e).
NPM_CACHE="${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/ttlib-book"

tgz_ok() {  # tgz_ok FILE INTEGRITY
    [[ -f "$1" ]] && [[ "$("$VENV/bin/python" -c '
import base64, hashlib, sys
print("sha512-" + base64.b64encode(hashlib.sha512(open(sys.argv[1], "rb").read()).digest()).decode())
' "$1")" == "$2" ]]
}

npm_tarball() {
    local name="$1" version="$2" integrity="$3"
    local tgz="$NPM_CACHE/$name-$version.tgz" tmp
    if ! tgz_ok "$tgz" "$integrity"; then
        command -v npm >/dev/null || { log "ERROR: npm is needed to fetch $name (apt-get install npm)" >&2; exit 1; }
        mkdir -p "$NPM_CACHE"
        log "fetching $name@$version from the npm registry" >&2
        tmp="$(mktemp -d)"
        (cd "$tmp" && npm pack "$name@$version" --silent >/dev/null)
        tgz_ok "$tmp/$name-$version.tgz" "$integrity" \
            || { log "ERROR: integrity mismatch for $name-$version.tgz" >&2; rm -rf "$tmp"; exit 1; }
        mv "$tmp/$name-$version.tgz" "$tgz"
        rm -rf "$tmp"
    fi
    echo "$tgz"
}

# ------------------------------------------------------------- 2. MathJax
if [[ -f "$MATHJAX_DEST/tex-chtml.js" && "$(cat "$MATHJAX_STAMP" 2>/dev/null || true)" == "mathjax@$MATHJAX_VERSION $MATHJAX_INTEGRITY" ]]; then
    log "MathJax $MATHJAX_VERSION already in _vendor/mathjax"
else
    tgz="$(npm_tarball mathjax "$MATHJAX_VERSION" "$MATHJAX_INTEGRITY")"
    log "unpacking MathJax $MATHJAX_VERSION es5/ into _vendor/mathjax"
    tmp="$(mktemp -d)"
    tar -xzf "$tgz" -C "$tmp" package/es5 package/LICENSE
    rm -rf "$MATHJAX_DEST"
    mkdir -p "$(dirname "$MATHJAX_DEST")"
    cp -r "$tmp/package/es5" "$MATHJAX_DEST"
    cp "$tmp/package/LICENSE" "$MATHJAX_DEST/LICENSE"
    rm -rf "$tmp"
    echo "mathjax@$MATHJAX_VERSION $MATHJAX_INTEGRITY" > "$MATHJAX_STAMP"
fi

# ------------------------------------------------------------- 3. plotly.js
# One local copy of plotly.js for every interactive figure of the book (the
# pages load it with <script src>, see ttlib.presentation.plotly_html), instead of 4.8 MB
# inlined into each page.  The version is the one the pinned plotly Python
# package bundles (plotly.offline.get_plotlyjs_version()); Sphinx copies
# _vendor/plotly/ to _build/html/plotly/.
PLOTLY_JS_VERSION="4.1.1"
# dist.integrity of plotly.js-dist-min@4.1.1 as published on the npm registry
PLOTLY_JS_INTEGRITY="sha512-4Jg6n9FKcn5WBuqHESZmueEBYOLjGlsz8ivzMCl03WCX+GAAOgIALvdONwIi54JDMq0tkxbu+vs5Yj7QSPQtgg=="
PLOTLY_JS_DEST="$ROOT/_vendor/plotly"
PLOTLY_JS_STAMP="$ROOT/_vendor/.plotly.stamp"   # kept out of the HTML by exclude_patterns

if [[ -f "$PLOTLY_JS_DEST/plotly.min.js" && "$(cat "$PLOTLY_JS_STAMP" 2>/dev/null || true)" == "plotly.js-dist-min@$PLOTLY_JS_VERSION $PLOTLY_JS_INTEGRITY" ]]; then
    log "plotly.js $PLOTLY_JS_VERSION already in _vendor/plotly"
else
    tgz="$(npm_tarball plotly.js-dist-min "$PLOTLY_JS_VERSION" "$PLOTLY_JS_INTEGRITY")"
    log "unpacking plotly.js $PLOTLY_JS_VERSION into _vendor/plotly"
    tmp="$(mktemp -d)"
    tar -xzf "$tgz" -C "$tmp" package/plotly.min.js package/LICENSE
    rm -rf "$PLOTLY_JS_DEST"
    mkdir -p "$PLOTLY_JS_DEST"
    cp "$tmp/package/plotly.min.js" "$PLOTLY_JS_DEST/plotly.min.js"
    cp "$tmp/package/LICENSE" "$PLOTLY_JS_DEST/LICENSE"
    rm -rf "$tmp"
    echo "plotly.js-dist-min@$PLOTLY_JS_VERSION $PLOTLY_JS_INTEGRITY" > "$PLOTLY_JS_STAMP"
fi
