"""The browser check (tests/tools/browser_check.py) catches every kind of fault.

A tiny static site is written to tmp_path: plain HTML pages that load the
vendored MathJax (_vendor/mathjax/, made by scripts/setup-env.sh) with the very
mathjax3_config of _config.yml.  Each faulty page plants one fault; the clean
pages must pass.  Needs Debian's chromium + chromedriver: scripts/run-tests.sh
installs them.
"""

from __future__ import annotations

import base64
import importlib.util
import json
import os
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
MATHJAX = ROOT / "_vendor" / "mathjax"

_spec = importlib.util.spec_from_file_location("browser_check", ROOT / "tests" / "tools" / "browser_check.py")
browser_check = importlib.util.module_from_spec(_spec)
sys.modules["browser_check"] = browser_check  # dataclasses need the module registered
_spec.loader.exec_module(browser_check)

# A valid 1x1 PNG.
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg=="
)


def _mathjax3_config() -> dict:
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    return cfg["sphinx"]["config"]["mathjax3_config"]


def _page(title: str, body: str, *, mathjax: bool = True) -> str:
    head = ""
    if mathjax:
        head = (
            f"<script>window.MathJax = {json.dumps(_mathjax3_config())}</script>\n"
            '<script defer src="mathjax/tex-chtml.js"></script>\n'
        )
    return f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>{title}</title>\n{head}</head>\n<body>\n{body}\n</body></html>\n"


# The way Sphinx writes math.
INLINE = '<span class="math notranslate nohighlight">\\({}\\)</span>'
DISPLAY = '<div class="math notranslate nohighlight">\\[{}\\]</div>'

CLEAN = _page(
    "clean",
    "<h1 id='top-heading'>Clean</h1>\n"
    + "<p>Spin " + INLINE.format(r"\boldsymbol{\omega}") + " and energy</p>\n"
    + DISPLAY.format(r"E = \tfrac12 \langle \boldsymbol{\omega}, I\boldsymbol{\omega}\rangle + m g \ell \cos\theta")
    + "\n<p><img src='img/dot.png' alt='dot'></p>\n"
    + "<p><a href='#top-heading'>self</a> <a href='other.html#sec-2'>other</a> "
    + "<a href='sub/'>folder index</a> <a name='legacy'></a><a href='#legacy'>legacy anchor</a> "
    + "<a href='https://doi.org/10.3842/SIGMA.2007.041'>external link (not fetched)</a> "
    + "<a href='mailto:someone@example.org'>mail</a></p>",
)
OTHER = _page("other", "<h2 id='sec-2'>Section 2</h2><p>No math here. <a href='clean.html'>back</a></p>", mathjax=False)
# A nested page: MathJax and links relative to the parent folder.
SUB_INDEX = _page(
    "sub", "<p>" + INLINE.format("a^2+b^2=c^2") + " <a href='../clean.html#top-heading'>up</a></p>"
).replace('src="mathjax/tex-chtml.js"', 'src="../mathjax/tex-chtml.js"')

# plotly.js as the book embeds it (from the pinned plotly package); a 3-D figure needs WebGL
PLOTLY_JS = Path(importlib.util.find_spec("plotly").origin).parent / "package_data" / "plotly.min.js"
PLOT = _page(
    "plot",
    "<script src='plotly.min.js'></script>\n<div id='good-plot' class='plotly-graph-div' style='width:400px;height:300px'></div>\n"
    "<script>Plotly.newPlot('good-plot', [{type: 'scatter3d', mode: 'lines', x: [0, 1, 2], y: [0, 1, 0], z: [1, 0, 1]}]);</script>",
    mathjax=False,
)

FAULTS = {
    # page name: (html, category that must be reported, text the report must contain)
    "merror.html": (_page("merror", "<p>" + INLINE.format(r"\mathbbm{1}_A") + "</p>"), "math", "mathbbm"),
    "untypeset.html": (_page("untypeset", '<p><span class="math">no delimiters</span></p>'), "math", "not typeset"),
    "nomathjax.html": (_page("nomathjax", "<p>" + INLINE.format("x") + "</p>", mathjax=False), "math", "not loaded"),
    "noimage.html": (_page("noimage", "<img src='img/missing.png' alt='missing'>", mathjax=False), "image", "missing.png"),
    "noiframe.html": (_page("noiframe", "<iframe src='nowhere.html'></iframe>", mathjax=False), "image", "nowhere.html"),
    "badanchor.html": (_page("badanchor", "<a href='other.html#no-such-id'>x</a>", mathjax=False), "link", "no-such-id"),
    "badlocal.html": (_page("badlocal", "<p id='here'><a href='#not-here'>x</a></p>", mathjax=False), "link", "not-here"),
    "badpage.html": (_page("badpage", "<a href='no/such/page.html'>x</a>", mathjax=False), "link", "does not exist"),
    "external.html": (
        _page("external", "<script>fetch('http://example.com/x.js').catch(() => {});</script>", mathjax=False),
        "network",
        "http://example.com/x.js",
    ),
    "console.html": (_page("console", "<script>console.error('planted console error');</script>", mathjax=False),
                     "console", "planted console error"),
    "noplot.html": (_page("noplot", "<div id='lost-plot' class='plotly-graph-div'></div>", mathjax=False),
                    "plot", "lost-plot"),
}


def _write_site(root: Path, faults: bool) -> Path:
    if not (MATHJAX / "tex-chtml.js").is_file():
        pytest.fail(f"{MATHJAX} is missing: run `bash scripts/run-tests.sh` (or scripts/setup-env.sh), which vendors MathJax")
    root.mkdir()
    (root / "mathjax").symlink_to(MATHJAX, target_is_directory=True)
    (root / "img").mkdir()
    (root / "img" / "dot.png").write_bytes(PNG)
    (root / "sub").mkdir()
    (root / "clean.html").write_text(CLEAN)
    (root / "other.html").write_text(OTHER)
    (root / "sub" / "index.html").write_text(SUB_INDEX)
    if faults:
        (root / "plotly.min.js").symlink_to(PLOTLY_JS)
        (root / "plot.html").write_text(PLOT)
        for name, (html, _, _) in FAULTS.items():
            (root / name).write_text(html)
    return root


@pytest.fixture(scope="module")
def browser():
    missing = [p for p in (browser_check.CHROMIUM, browser_check.CHROMEDRIVER) if not os.access(p, os.X_OK)]
    if missing:
        pytest.fail(
            f"{', '.join(missing)} missing: the browser check needs Debian's chromium and "
            "chromium-driver. Run `bash scripts/run-tests.sh`, which installs them."
        )


@pytest.fixture(scope="module")
def report(browser, tmp_path_factory):
    site = _write_site(tmp_path_factory.mktemp("site") / "html", faults=True)
    return browser_check.check_site(site)


def test_all_pages_visited(report):
    expected = {"clean.html", "other.html", "sub/index.html", "plot.html", *FAULTS}
    assert set(report.pages) == expected


@pytest.mark.parametrize("page", ["clean.html", "other.html", "sub/index.html", "plot.html"])
def test_clean_pages_pass(report, page):
    res = report.pages[page]
    assert res.failures == [], report.format()


def test_a_drawn_3d_plot_is_counted(report):
    assert report.pages["plot.html"].plot_count == 1


def test_clean_page_really_typeset_and_loaded(report):
    res = report.pages["clean.html"]
    assert res.math_count == 2 and res.img_count == 1 and res.link_count >= 5
    assert res.request_count > 3  # the page, MathJax, its fonts/extensions, the image


@pytest.mark.parametrize("page", sorted(FAULTS))
def test_planted_fault_is_reported(report, page):
    _, category, needle = FAULTS[page]
    found = report.failures(page, category)
    assert any(needle in f.message for f in found), (
        f"{page}: expected a [{category}] failure mentioning {needle!r}\n{report.format()}"
    )


def test_fault_report_and_exit_codes(report, tmp_path, capsys):
    text = report.format()
    assert "FAIL merror.html" in text and "ok   clean.html" in text
    assert not report.ok
    clean_site = _write_site(tmp_path / "clean", faults=False)
    assert browser_check.main([str(clean_site)]) == 0
    assert "browser check passed: 3 pages" in capsys.readouterr().out
    (clean_site / "console.html").write_text(FAULTS["console.html"][0])
    assert browser_check.main([str(clean_site)]) == 1
    assert "planted console error" in capsys.readouterr().out
