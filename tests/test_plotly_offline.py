"""ttlib.presentation (plotly): plotly figures that load the book's one local copy of plotly.js."""
from __future__ import annotations

import posixpath
import re
from pathlib import Path

import plotly.graph_objects as go
import plotly.offline
import pytest
import yaml

from ttlib.presentation import BOOK_PLOTLY_SRC, PLOTLY_JS_VERSION, plotly_html

ROOT = Path(__file__).resolve().parents[1]


def _fig() -> go.Figure:
    return go.Figure(go.Scatter3d(x=[0.0, 1.0], y=[1.0, 0.0], z=[0.5, 0.25], mode="lines"))


def test_version_is_the_one_the_pinned_plotly_bundles():
    assert PLOTLY_JS_VERSION == plotly.offline.get_plotlyjs_version()


def test_setup_env_fetches_that_version():
    text = (ROOT / "scripts" / "setup-env.sh").read_text()
    assert re.search(r'^PLOTLY_JS_VERSION="([^"]+)"', text, re.M).group(1) == PLOTLY_JS_VERSION


def test_vendored_file_is_that_version():
    js = ROOT / "_vendor" / "plotly" / "plotly.min.js"
    if not js.is_file():
        pytest.fail(f"{js} is missing: run `bash scripts/setup-env.sh`, which vendors plotly.js")
    assert f"plotly.js v{PLOTLY_JS_VERSION}" in js.read_text(errors="replace")[:200]


def test_book_src_resolves_to_the_copied_file():
    # book pages are _build/html/book/NAME.html; _vendor/ is copied to the root of _build/html
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert "_vendor" in cfg["sphinx"]["config"]["html_extra_path"]
    assert posixpath.normpath(posixpath.join("book", BOOK_PLOTLY_SRC)) == "plotly/plotly.min.js"


def test_html_loads_plotly_js_and_does_not_inline_it():
    html = plotly_html(_fig(), "atlas-3d")
    assert html.count(f'src="{BOOK_PLOTLY_SRC}"') == 1
    assert 'id="atlas-3d"' in html and "Plotly.newPlot" in html and '"scatter3d"' in html
    inline = plotly.offline.get_plotlyjs()
    assert len(html) < len(inline) / 100 and inline[:2000] not in html


def test_html_is_deterministic_and_src_is_configurable():
    assert plotly_html(_fig(), "x1") == plotly_html(_fig(), "x1")
    html = plotly_html(_fig(), "x1", src="plotly/plotly.min.js", config={"displaylogo": False})
    assert 'src="plotly/plotly.min.js"' in html and '"displaylogo": false' in html


@pytest.mark.parametrize("div_id", ["", "1abc", "has space", "quote\"", None])
def test_bad_div_id(div_id):
    with pytest.raises(ValueError, match="div_id: must start with a letter"):
        plotly_html(_fig(), div_id)


@pytest.mark.parametrize("src", ["", "../plotly/plotly.min", None, "https://cdn.plot.ly/plotly.min.css"])
def test_bad_src(src):
    with pytest.raises(ValueError, match="src: must be the URL of plotly.js"):
        plotly_html(_fig(), "ok", src=src)
