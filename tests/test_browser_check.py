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

import plotly.graph_objects as go
import pytest
import yaml

from ttlib.presentation import plotly_html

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
# The way Sphinx writes a numbered figure's caption.
CAPTION = ("<figcaption><p><span class='caption-number'>Fig. {n} </span>"
           "<span class='caption-text'>{text}</span></p></figcaption>")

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

# A 3-D plotly figure as the book writes it (ttlib.presentation.plotly_html), loading the vendored
# plotly.js (_vendor/plotly/, made by scripts/setup-env.sh) from the shared folder plotly/;
# a 3-D figure needs WebGL.
PLOTLY_JS = ROOT / "_vendor" / "plotly" / "plotly.min.js"
_FIG3D = go.Figure(go.Scatter3d(mode="lines", x=[0, 1, 2], y=[0, 1, 0], z=[1, 0, 1]),
                   layout=dict(width=400, height=300))
PLOT = _page(
    "plot",
    "<figure id='fig-plot'>" + plotly_html(_FIG3D, "good-plot", src="plotly/plotly.min.js")
    + CAPTION.format(n="6.2", text="A curve in space.") + "</figure>",
    mathjax=False,
)

# Animations (ttlib.animation's controls): one that advances when Play is clicked, one whose Play button
# has no frames, one whose frames show what is already shown (Play changes nothing).
from ttlib.animation import play_controls  # noqa: E402


def _animated(frames_xy, div_id, *, controls=True):
    fig = go.Figure(go.Scatter(x=[0.0], y=[0.0], mode="markers"),
                    layout=dict(width=400, height=300, xaxis=dict(range=[-1, 10]), yaxis=dict(range=[-1, 10])))
    names = [str(k) for k in range(max(len(frames_xy), 2))]
    fig.frames = [go.Frame(name=n, data=[go.Scatter(x=[x], y=[y])]) for n, (x, y) in zip(names, frames_xy)]
    if controls:
        fig.update_layout(**play_controls(names, 60, redraw=False))
    return _page("anim", "<figure id='fig-anim'>" + plotly_html(fig, div_id, src="plotly/plotly.min.js")
                 + CAPTION.format(n="11.1", text="A point that moves.") + "</figure>", mathjax=False)


ANIMATED = _animated([(k, k) for k in range(10)], "good-animation")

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
    "noframes.html": (_animated([], "frameless-animation"), "animation", "0 animation frames"),
    "stuck.html": (_animated([(0.0, 0.0)] * 10, "stuck-animation"), "animation", "did not advance"),
}

# ---------------------------------------------------------------- what a reader sees
# The book's layout in miniature: a 730 px column (sphinx-book-theme's at a 1400 px
# window) whose boxes scroll sideways when their content is too wide, as the theme's do.
LAYOUT_CSS = """<style>
  main { width: 730px; margin-left: 300px; }
  span.math { display: inline-flex; max-width: 100%; overflow: hidden; }  /* as pydata-sphinx-theme */
  div.math, div.highlight pre, div.cell_output pre, .pst-scrollable-table-container { overflow-x: auto; }
  pre { margin: 0; } table { border-collapse: collapse; } td, th { border: 1px solid #999; padding: 2px 6px; }
</style>"""


def _col(title: str, body: str, *, mathjax: bool = True, head: str = "") -> str:
    page = _page(title, f"<main><article class='bd-article'><section id='s1'><h2>Section one</h2>\n{body}\n"
                        "</section></article></main>", mathjax=mathjax)
    return page.replace("</head>", LAYOUT_CSS + head + "</head>", 1)


LONG = "x_{1} + " * 90 + "x_{91}"
READER_CLEAN = _col(
    "reader-clean",
    "<p>Inline " + INLINE.format(r"	frac12 m v^2") + ", a bar | in prose, a price of $5 and 3 $ coins.</p>\n"
    + '<div class="math notranslate nohighlight" id="equation-short"><span class="eqno">(2.1)</span>'
    + "\\[E = \\tfrac12 I_1 \\dot\\theta^2 + m g R (1 - \\alpha\\cos\\theta)\\]</div>\n"
    + "<div class='pst-scrollable-table-container'><table><tr><th>a</th><th>b</th></tr>"
    + "<tr><td>" + INLINE.format(r"E_{\min}(D, \lambda)") + "</td><td>2</td></tr></table></div>\n"
    # a folded code cell may be long: the reader sees it only on request
    + "<details><summary>Show code cell source</summary><div class='cell_input'><div class='highlight'>"
    + "<pre>" + "folded_argument, " * 40 + "</pre></div></div></details>\n"
    + "<div class='cell docutils container'><div class='cell_input docutils container'><div class='highlight'>"
    + "<pre>from ttlib import DEFAULT_TOP  # a short line</pre></div></div>\n"
    + "<div class='cell_output docutils container'><div class='output stream highlight-myst-ansi'><div class='highlight'>"
    + "<pre>D = 1.23e-4 kg m^2/s | a bar in printed text</pre></div></div>\n"
    + "<figure class='align-default' id='fig-dot'><img alt='dot' src='img/dot.png'>"
    + CAPTION.format(n="6.1", text="A dot, numbered and captioned.") + "</figure></div></div>\n"
    + "<div style='display:none'>\\theta hidden text is not seen</div>"
    + "<pre>\\theta in a code block is code</pre>",
    # a large file of the shared assets (as plotly.js): not part of the page's weight
    head="<script src='_static/big.js'></script>",
)

READER_FAULTS = {
    # page name: (html, category, text the report must contain)
    "rawtable.html": (_col("rawtable", "<p>| case | verdict |\n|---|---|\n| (a) | holds |</p>", mathjax=False),
                      "table", "| case | verdict |"),
    "rawtable_out.html": (_col("rawtable-out", "<div class='cell_output'><div class='output stream'><pre>"
                               "| D | E |\n|---|---|\n| 1 | 2 |</pre></div></div>", mathjax=False),
                          "table", "printed output"),
    "rawtex.html": (_col("rawtex", "<p>The energy $E_f = \\tfrac12 m v^2$ is lost</p>"), "tex", "tfrac12"),
    "rawdelim.html": (_col("rawdelim", "<p>Unparsed \\(x\\) here</p>", mathjax=False), "tex", "\\\\("),
    "widemath.html": (_col("widemath", '<div class="math notranslate nohighlight" id="equation-long">'
                           '<span class="eqno">(4.4)</span>\\[V = ' + LONG + '\\]</div>'),
                      "overflow", "display equation (4.4)"),
    "widetable.html": (_col("widetable", "<div class='pst-scrollable-table-container'><table><tr>"
                            + "".join(f"<th>column_heading_number_{i}</th>" for i in range(12))
                            + "</tr></table></div>", mathjax=False), "overflow", "table"),
    "wideoutput.html": (_col("wideoutput", "<div class='cell_output'><div class='output stream'><div class='highlight'>"
                             "<pre>" + "True " * 80 + "</pre></div></div></div>", mathjax=False),
                        "overflow", "output"),
    "widecode.html": (_col("widecode", "<div class='cell_input'><div class='highlight'><pre>"
                           "fig = plot(" + "argument, " * 40 + ")</pre></div></div>", mathjax=False),
                      "overflow", "code cell"),
    "sticksout.html": (_col("sticksout", "<div class='cell_output'><div style='width: 1200px'>wide</div></div>",
                            mathjax=False), "overflow", "the column 730 px"),
    "nofigure.html": (_col("nofigure", "<div class='cell_output'><img alt='bare' src='img/dot.png'></div>",
                           mathjax=False), "figure", "not inside a <figure>"),
    "unnumbered.html": (_col("unnumbered", "<div class='cell_output'><figure><img alt='x' src='img/dot.png'>"
                             "<figcaption><p>A caption without its number</p></figcaption></figure></div>",
                             mathjax=False), "figure", "not numbered"),
    "nocaption.html": (_col("nocaption", "<div class='cell_output'><figure><img alt='x' src='img/dot.png'></figure></div>",
                            mathjax=False), "figure", "no caption"),
    "heavy.html": (_col("heavy", "<div class='cell_output'><figure><img alt='big' src='img/big.png'>"
                        + CAPTION.format(n="1", text="A heavy image.") + "</figure></div>", mathjax=False),
                   "weight", "img/big.png"),
    "heavyinline.html": (_col("heavyinline", "<p>data</p><!--" + "x" * 1_600_000 + "-->", mathjax=False),
                         "weight", "heavyinline.html 1.6"),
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
    (root / "_static").mkdir()
    (root / "_static" / "big.js").write_text("/*" + "x" * 2_000_000 + "*/\n")
    (root / "reader_clean.html").write_text(READER_CLEAN)
    if faults:
        (root / "img" / "big.png").write_bytes(PNG + bytes(1_600_000))  # a PNG with trailing bytes
        for name, (html, _, _) in READER_FAULTS.items():
            (root / name).write_text(html)
        (root / "plotly").mkdir()  # where the book serves it from (a shared asset: not weighed)
        (root / "plotly" / "plotly.min.js").symlink_to(PLOTLY_JS)
        (root / "plot.html").write_text(PLOT)
        (root / "animated.html").write_text(ANIMATED)
        for name, (html, _, _) in FAULTS.items():
            (root / name).write_text(html)
    return root


@pytest.fixture(scope="module")
def browser():
    """Two browser sessions, shared by the tests of this file (the pages are split between them)."""
    missing = [p for p in (browser_check.CHROMIUM, browser_check.CHROMEDRIVER) if not os.access(p, os.X_OK)]
    if missing:
        pytest.fail(
            f"{', '.join(missing)} missing: the browser check needs Debian's chromium and "
            "chromium-driver. Run `bash scripts/run-tests.sh`, which installs them."
        )
    with browser_check.Browsers(2) as drivers:
        yield drivers


@pytest.fixture(scope="module")
def report(browser, tmp_path_factory):
    site = _write_site(tmp_path_factory.mktemp("site") / "html", faults=True)
    return browser_check.check_site(site, drivers=browser)


def test_all_pages_visited(report):
    expected = {"clean.html", "other.html", "sub/index.html", "plot.html", "animated.html", "reader_clean.html", *FAULTS,
                *READER_FAULTS}
    assert set(report.pages) == expected


@pytest.mark.parametrize("page", ["clean.html", "other.html", "sub/index.html", "plot.html", "animated.html",
                                  "reader_clean.html"])
def test_clean_pages_pass(report, page):
    res = report.pages[page]
    assert res.failures == [], report.format()


def test_a_drawn_3d_plot_is_counted(report):
    assert report.pages["plot.html"].plot_count == 1


@pytest.mark.parametrize("page", ["noframes.html", "stuck.html"])
def test_a_faulty_animation_is_its_only_fault(report, page):
    """A page whose animation cannot play, or plays without changing anything, fails in [animation] only."""
    assert {f.category for f in report.pages[page].failures} == {"animation"}, report.format()


def test_clean_page_really_typeset_and_loaded(report):
    res = report.pages["clean.html"]
    assert res.math_count == 2 and res.img_count == 1 and res.link_count >= 5
    assert res.request_count > 3  # the page, MathJax, its fonts/extensions, the image


@pytest.mark.parametrize("page", sorted(FAULTS) + sorted(READER_FAULTS))
def test_planted_fault_is_reported(report, page):
    _, category, needle = {**FAULTS, **READER_FAULTS}[page]
    found = report.failures(page, category)
    assert any(needle in f.message for f in found), (
        f"{page}: expected a [{category}] failure mentioning {needle!r}\n{report.format()}"
    )


def test_fault_report_and_exit_codes(report, browser, tmp_path, capsys):
    text = report.format()
    assert "FAIL merror.html" in text and "ok   clean.html" in text
    assert not report.ok
    clean_site = _write_site(tmp_path / "clean", faults=False)
    assert browser_check.main([str(clean_site), "--sessions", "1"]) == 0      # starts its own browser
    assert "browser check passed: 4 pages" in capsys.readouterr().out
    faulty_site = tmp_path / "faulty"
    faulty_site.mkdir()
    (faulty_site / "console.html").write_text(FAULTS["console.html"][0])
    assert browser_check.main([str(faulty_site)], drivers=browser) == 1       # reuses the shared ones
    assert "planted console error" in capsys.readouterr().out


def test_bad_session_counts():
    with pytest.raises(ValueError, match="n must be at least 1 browser session, got 0"):
        browser_check.Browsers(0)
    with pytest.raises(SystemExit):
        browser_check.main(["_build/html", "--sessions", "0"])
    assert browser_check.default_sessions(1) == 1 and 1 <= browser_check.default_sessions(100) <= 4


def test_reader_clean_page_really_measured(report):
    """The clean page of the reader checks has what the checks look at, and the shared file is not weighed."""
    res = report.pages["reader_clean.html"]
    assert res.output_figure_count == 1 and res.math_count == 3
    assert 0 < res.page_bytes < 100_000  # _static/big.js (2 MB) is loaded but shared


@pytest.mark.parametrize("page", sorted(READER_FAULTS))
def test_reader_fault_is_its_only_kind(report, page):
    """Each planted reader fault is reported in its own category only (no false alarms in the others)."""
    _, category, _ = READER_FAULTS[page]
    assert {f.category for f in report.pages[page].failures} == {category}, report.format()


def test_counts_table(report):
    counts = report.counts()
    assert counts["widemath.html"] == {"overflow": 1} and "reader_clean.html" not in counts
    text = report.format_counts()
    assert "overflow" in text.splitlines()[1] and "widemath.html" in text
