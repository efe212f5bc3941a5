#!/usr/bin/env python3
"""Check a built static HTML site in a real (headless) browser.

Usage::

    .venv/bin/python tests/tools/browser_check.py _build/html

The folder is served by Python's http.server on 127.0.0.1 (a random free port,
in a thread) and every ``.html`` page under it is opened in Debian's
``/usr/bin/chromium``, driven by Selenium through ``/usr/bin/chromedriver``
(never Selenium Manager, which would try to download a driver).  A page fails on

``math``      an element of class ``math`` without an ``mjx-container`` after
              ``MathJax.startup.promise`` resolved, any ``mjx-merror`` (a TeX
              error such as an undefined ``\\mathbbm``), or math on a page where
              MathJax did not load;
``image``     an ``<img>`` that did not load (``naturalWidth == 0``), or an
              ``<iframe>``/``<object>``/``<embed>`` whose target is missing;
``plot``      a plotly figure (``.plotly-graph-div``) that plotly did not draw,
              or a 3-D one drawn without a WebGL canvas;
``link``      an internal ``<a href>`` whose target file is not in the build,
              or whose ``#anchor`` is no ``id`` (nor ``<a name>``) in the
              rendered DOM of the target page;
``network``   a request (``Network.requestWillBeSent`` in the performance log)
              to anything but ``http://127.0.0.1:<port>/`` (``data:``,
              ``blob:`` and ``about:`` are fine);
``console``   a console message of level SEVERE;
``table``     raw Markdown table text in the rendered page: a paragraph, list
              item or table cell whose text has a line ``| ... |`` with at least
              two cells, or a Markdown delimiter row ``|---|---|`` anywhere in a
              paragraph or in a cell's printed output (tables must be real HTML
              tables);
``tex``       raw TeX in the rendered text: outside typeset math, code and
              scripts, visible text containing a TeX command (``\\tfrac``,
              ``\\theta``, ... any backslash followed by letters), a math
              delimiter ``\\(``, ``\\[``, ``$$``, or a ``$...$`` pair whose
              content has ``\\``, ``^``, ``_``, ``{`` or ``=``;
``overflow``  at a 1400 px wide window, a box that needs a sideways scroll (or
              is clipped): a display equation (``div.math``), a table, a cell's
              output or a code cell whose own ``scrollWidth`` exceeds its
              ``clientWidth``, or that holds a scrolling/clipping element doing
              so, or that sticks out of the main column; reported with the
              content width and the visible width in px;
``figure``    an image in a cell's output, or a plotly figure, that is not
              inside a ``<figure>`` whose ``<figcaption>`` starts with a number
              ("Fig. 6.1") and has a caption text after it (myst-nb writes
              such a figure for a cell with the metadata
              ``mystnb: {figure: {caption: ..., name: ...}}``);
``animation`` a plotly figure with animation frames (or a Play button) whose
              Play does not advance it: within 1.5 s of clicking its Play
              button, no trace's coordinates have changed (a slider
              moving over frames that show nothing new is no animation; also
              reported: a Play button with no frames);
``weight``    a page heavier than 1.5 MB (1 500 000 bytes): the size of its
              HTML file plus the sizes of every local file it requests outside
              the book's shared asset folders (``_static/``,
              ``_sphinx_design_static/``, ``mathjax/``, ``plotly/``; these are
              loaded once and cached for every page), i.e. its images, inlined
              scripts and data are counted, the theme, MathJax and plotly.js
              are not; reported with the largest parts.

Nothing can leave the machine while checking: Chromium is pointed at a dead
proxy on 127.0.0.1 and resolves no host name, so an external request is
recorded (and reported) but never sent.

The pages are shared out among several browser sessions that check them side
by side (``--sessions N``; default one per CPU, at most 4); each page is checked
by ``_check_page`` in one session, the ``#anchor`` targets once all are done.

Also importable: ``check_site(folder)`` returns a :class:`Report`;
``with Browsers(n) as drivers:`` starts sessions that several ``check_site(...,
drivers=drivers)`` calls can share.
"""

from __future__ import annotations

import argparse
import functools
import http.server
import json
import os
import posixpath
import queue
import re
import shutil
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote, unquote, urljoin, urlsplit

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

CATEGORIES = ("math", "image", "plot", "link", "network", "console", "table", "tex", "overflow",
              "figure", "animation", "weight", "load")

#: the window in which the page is checked (the overflow check depends on it)
WINDOW_WIDTH, WINDOW_HEIGHT = 1400, 1000
#: the weight limit of a page, in bytes (see ``weight`` above)
MAX_PAGE_BYTES = 1_500_000
#: folders (first path segment) of assets shared by every page, not counted in a page's weight
SHARED_ASSET_DIRS = ("_static", "_sphinx_design_static", "mathjax", "plotly")


@dataclass
class Failure:
    category: str
    message: str

    def __str__(self) -> str:
        return f"[{self.category}] {self.message}"


@dataclass
class PageResult:
    page: str  # path relative to the site root, with "/" separators
    failures: list[Failure] = field(default_factory=list)
    math_count: int = 0
    img_count: int = 0
    plot_count: int = 0
    link_count: int = 0
    request_count: int = 0
    page_bytes: int = 0  # HTML + page-specific local files (see ``weight``)
    output_figure_count: int = 0  # output images and plotly figures (see ``figure``)

    @property
    def ok(self) -> bool:
        return not self.failures


@dataclass
class Report:
    root: Path
    pages: dict[str, PageResult]

    @property
    def ok(self) -> bool:
        return all(p.ok for p in self.pages.values())

    def failures(self, page: str | None = None, category: str | None = None) -> list[Failure]:
        pages = [self.pages[page]] if page is not None else list(self.pages.values())
        return [f for p in pages for f in p.failures if category is None or f.category == category]

    def counts(self) -> dict[str, dict[str, int]]:
        """``{page: {category: number of failures}}`` for the pages that fail."""
        out: dict[str, dict[str, int]] = {}
        for name in sorted(self.pages):
            for f in self.pages[name].failures:
                out.setdefault(name, {}).setdefault(f.category, 0)
                out[name][f.category] += 1
        return out

    def format_counts(self) -> str:
        """A table of failure counts: one row per failing page, one column per category."""
        counts = self.counts()
        cats = [c for c in CATEGORIES if any(c in row for row in counts.values())]
        if not cats:
            return "failures per page and category: none"
        width = max(len(p) for p in counts)
        head = "  ".join(f"{c:>8}" for c in cats)
        lines = ["failures per page and category:", f"  {'page':<{width}}  {head}"]
        for page, row in counts.items():
            lines.append(f"  {page:<{width}}  " + "  ".join(f"{row.get(c, 0):>8}" for c in cats))
        total = "  ".join(f"{sum(r.get(c, 0) for r in counts.values()):>8}" for c in cats)
        lines.append(f"  {'total':<{width}}  {total}")
        return "\n".join(lines)

    def format(self) -> str:
        lines = [f"Browser check of {self.root} ({len(self.pages)} pages)"]
        for name in sorted(self.pages):
            p = self.pages[name]
            status = "ok  " if p.ok else "FAIL"
            lines.append(
                f"  {status} {name}  (math: {p.math_count}, img: {p.img_count}, plots: {p.plot_count}, "
                f"links: {p.link_count}, requests: {p.request_count}, weight: {p.page_bytes / 1e6:.2f} MB)"
            )
            for f in p.failures:
                lines.append(f"         {f}")
        lines.append("")
        lines.append(self.format_counts())
        bad = sum(not p.ok for p in self.pages.values())
        n_fail = sum(len(p.failures) for p in self.pages.values())
        if bad:
            lines.append(f"browser check FAILED: {bad} of {len(self.pages)} pages, {n_fail} problems")
        else:
            lines.append(f"browser check passed: {len(self.pages)} pages, no problems")
        return "\n".join(lines)


# --------------------------------------------------------------------- server
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - signature of the base class
        pass


class _Server:
    """http.server on 127.0.0.1, random free port, serving ``root`` in a thread."""

    def __init__(self, root: Path):
        handler = functools.partial(_QuietHandler, directory=str(root))
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.httpd.daemon_threads = True
        self.port = self.httpd.server_address[1]
        self.base = f"http://127.0.0.1:{self.port}/"
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    def __enter__(self) -> "_Server":
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=10)


# -------------------------------------------------------------------- browser
def _require_browser(chromium: str, chromedriver: str) -> None:
    missing = [p for p in (chromium, chromedriver) if not (os.path.isfile(p) and os.access(p, os.X_OK))]
    if missing:
        raise RuntimeError(
            f"{' and '.join(missing)} not found. The browser check uses Debian's chromium "
            "and chromium-driver packages: run `bash scripts/run-tests.sh`, which installs "
            "them (apt-get install chromium chromium-driver)."
        )


def _start_driver(chromium: str, chromedriver: str, profile_dir: str):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for arg in (
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-dev-shm-usage",
        f"--user-data-dir={profile_dir}",
        f"--window-size={WINDOW_WIDTH},{WINDOW_HEIGHT}",
        # Belt and braces: nothing may leave the machine.  Non-loopback traffic
        # goes to a proxy on 127.0.0.1 where nothing listens (loopback itself
        # always bypasses proxies), and no host name resolves.  Requests still
        # appear in the performance log, which is what the check reports.
        "--proxy-server=http://127.0.0.1:9",
        "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
    ):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    service = Service(executable_path=chromedriver)
    driver = webdriver.Chrome(service=service, options=opts)
    driver.set_page_load_timeout(120)
    driver.set_script_timeout(120)
    return driver


# Waits for MathJax (if any) and makes lazy images load; returns a summary.
_JS_SETTLE = r"""
const done = arguments[arguments.length - 1];
(async () => {
  const out = {hasMath: document.querySelector('.math') !== null,
               mathjaxLoaded: false, mathjaxError: null};
  const MJ = window.MathJax;
  if (MJ && MJ.startup && MJ.startup.promise) {
    out.mathjaxLoaded = true;
    try { await MJ.startup.promise; } catch (e) { out.mathjaxError = String(e); }
  }
  // plotly figures: wait until each has been drawn (Plotly sets _fullLayout when done)
  const plots = Array.from(document.querySelectorAll('.plotly-graph-div'));
  const t0 = Date.now();
  while (plots.some(p => !p._fullLayout) && window.Plotly && Date.now() - t0 < 20000) {
    await new Promise(r => setTimeout(r, 100));
  }
  const imgs = Array.from(document.images);
  await Promise.all(imgs.map(img => {
    if (img.loading === 'lazy') img.loading = 'eager';
    if (img.complete) return Promise.resolve();
    return new Promise(res => {
      img.addEventListener('load', res, {once: true});
      img.addEventListener('error', res, {once: true});
      setTimeout(res, 30000);
    });
  }));
  return out;
})().then(done, e => done({error: String(e)}));
"""

# Collects everything the checks need from the rendered DOM.
_JS_COLLECT = r"""
const snip = (el) => (el.outerHTML || '').replace(/\s+/g, ' ').slice(0, 160);
const maths = Array.from(document.querySelectorAll('.math'));
return {
  mathCount: maths.length,
  untypeset: maths.filter(e => !e.querySelector('mjx-container')).map(snip),
  merrors: Array.from(document.querySelectorAll('mjx-merror')).map(e => {
    const msg = (e.getAttribute('data-mjx-error') || e.textContent || '').slice(0, 200);
    // the TeX source, from MathJax's list of the typeset expressions
    let tex = '';
    const box = e.closest('mjx-container');
    try {
      for (const item of window.MathJax.startup.document.math) {
        if (item.typesetRoot === box) { tex = String(item.math).slice(0, 200); break; }
      }
    } catch (err) {}
    return tex ? `${msg} in ${JSON.stringify(tex)}` : msg;
  }),
  imgs: Array.from(document.images).map(i => ({src: i.currentSrc || i.src, raw: i.getAttribute('src'),
                                               ok: i.complete && i.naturalWidth > 0})),
  embeds: Array.from(document.querySelectorAll('iframe[src], object[data], embed[src]')).map(e => ({
    tag: e.tagName.toLowerCase(),
    raw: e.getAttribute(e.tagName.toLowerCase() === 'object' ? 'data' : 'src'),
    url: e.tagName.toLowerCase() === 'object' ? e.data : e.src})),
  links: Array.from(document.querySelectorAll('a[href]')).map(a => ({raw: a.getAttribute('href'), url: a.href})),
  declaresIcon: document.querySelector('link[rel~="icon"]') !== null,
  plots: Array.from(document.querySelectorAll('.plotly-graph-div')).map(d => ({
    id: d.id,
    drawn: Boolean(d._fullLayout) && d.classList.contains('js-plotly-plot'),
    // a 3-D scene draws into a WebGL canvas; without WebGL plotly writes a notice instead
    canvas: d.querySelector('.gl-container canvas, canvas') !== null,
    svg: d.querySelector('svg.main-svg') !== null,
    scene: Boolean(d._fullLayout && Object.keys(d._fullLayout).some(k => /^scene\d*$/.test(k))),
    notice: (d.querySelector('.no-webgl, .gl-container + div') || {}).textContent || ''})),
  ids: Array.from(document.querySelectorAll('[id]')).map(e => e.id)
        .concat(Array.from(document.querySelectorAll('a[name]')).map(e => e.getAttribute('name'))),
};
"""

# What a reader sees: raw Markdown tables, raw TeX, boxes needing a sideways
# scroll, output images outside numbered figures (see the module docstring).
_JS_READER = r"""
const clip = (t, n) => { t = (t || '').replace(/\s+/g, ' ').trim(); return t.length > n ? t.slice(0, n) + '…' : t; };
const where = (el) => {
  // the nearest id (a section, a figure, an equation) and the heading above the element
  let id = '';
  for (let e = el; e && e !== document.body; e = e.parentElement) { if (e.id) { id = e.id; break; } }
  let sec = el.closest('section');
  let h = sec ? sec.querySelector('h1, h2, h3, h4') : null;
  const head = h ? clip(h.textContent.replace(/#$/, ''), 50) : '';
  return (id ? '#' + id : '') + (head ? ` (section "${head}")` : '');
};
// not displayed, not in a closed <details> (a folded code cell), not invisible
const visible = (el) => el && el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden' &&
  (!el.checkVisibility || el.checkVisibility({contentVisibilityAuto: true})) && !el.closest('details:not([open]) > :not(summary)');
const SKIP = 'script, style, noscript, template, pre, code, kbd, samp, textarea, mjx-container, .math, ' +
             '.highlight, .MathJax, mjx-assistive-mml, svg, .plotly-graph-div, title';
const root = document.querySelector('main') || document.body;

// --- raw Markdown tables
const tables = [];
const ROW = /^\s*\|(?:[^|\n]*\|){2,}\s*$/m;          // | a | b |
const DELIM = /\|\s*:?-{3,}:?\s*\|/;                  // |---|
for (const el of root.querySelectorAll('p, li, dd, td, th, figcaption, div.cell_output pre, div.output pre')) {
  if (el.closest('div.cell_input, div.highlight') || !visible(el)) continue;
  const isOut = el.matches('pre');
  const txt = el.innerText || '';
  if ((isOut && DELIM.test(txt)) || (!isOut && (ROW.test(txt) || DELIM.test(txt)))) {
    if (!isOut && el.querySelector('p, li')) continue;   // reported on the inner element
    tables.push(`${isOut ? 'printed output' : '<' + el.tagName.toLowerCase() + '>'} at ${where(el)}: ${JSON.stringify(clip(txt, 120))}`);
  }
}

// --- raw TeX outside typeset math
const tex = [];
const TEXCMD = /\\[A-Za-z]{2,}|\\[()\[\]]|\$\$|\$[^$\n]*[\\^_{=][^$\n]*\$/;
const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
const seen = new Set();
for (let n = walker.nextNode(); n; n = walker.nextNode()) {
  const par = n.parentElement;
  if (!par || par.closest(SKIP) || seen.has(par)) continue;
  const t = n.textContent;
  if (!TEXCMD.test(t)) continue;
  if (!visible(par)) continue;
  seen.add(par);
  const block = par.closest('p, li, dd, dt, td, th, h1, h2, h3, h4, h5, h6, figcaption, caption, div') || par;
  const m = t.match(TEXCMD);
  // the words around the match, not the whole block
  const at = Math.max(0, m.index - 50);
  const context = (at > 0 ? '…' : '') + clip(t.slice(at), 120);
  tex.push(`${JSON.stringify(m[0])} in <${block.tagName.toLowerCase()}> at ${where(par)}: ${JSON.stringify(context)}`);
}

// --- boxes that need a sideways scroll
const col = document.querySelector('article.bd-article, main .bd-article, [role=main], main') || document.body;
const colRect = col.getBoundingClientRect();
const over = [];
const KINDS = [['display equation', 'div.math, mjx-container[display="true"]'],
               ['table', '.pst-scrollable-table-container, .table-wrapper, table'],
               ['output', 'div.cell_output > *, div.output'],
               ['code cell', 'div.cell_input, div.highlight']];
const reported = [];
const scrolls = (e) => e.scrollWidth > e.clientWidth + 1 && e.clientWidth > 0;
for (const [kind, sel] of KINDS) {
  for (const box of root.querySelectorAll(sel)) {
    if (!visible(box) || reported.some(r => r.contains(box) || box.contains(r))) continue;
    if (kind === 'display equation' && box.closest('div.cell_output')) continue;  // counted as output
    if (kind === 'table' && box.closest('div.cell_output')) continue;
    if (kind === 'code cell' && box.closest('div.cell_output')) continue;
    let culprit = scrolls(box) ? box : null;
    if (!culprit) {
      for (const e of box.querySelectorAll('*')) {
        if (!scrolls(e)) continue;
        // inline math clips its own box by a few px (MathJax's spacing): not a sideways scroll
        if (e.closest('span.math, mjx-container:not([display="true"])')) continue;
        const ox = getComputedStyle(e).overflowX;
        if (ox !== 'visible') { culprit = e; break; }
      }
    }
    const r = box.getBoundingClientRect();
    const sticks = r.right > colRect.right + 1 || r.left < colRect.left - 1;
    if (!culprit && !sticks) continue;
    reported.push(box);
    const label = ((box.querySelector('.eqno') || {}).textContent || '').replace(/[#¶\s]/g, '');
    const what = kind === 'code cell' ? clip((box.innerText || '').split('\n').sort((a, b) => b.length - a.length)[0], 70)
                                      : clip(box.innerText || box.textContent, 70);
    const size = culprit ? `content ${culprit.scrollWidth} px wide in a ${culprit.clientWidth} px box`
                         : `box ${Math.round(r.width)} px wide, the column ${Math.round(colRect.width)} px`;
    over.push(`${kind}${label ? ' ' + clip(label, 12) : ''} at ${where(box)}: ${size}: ${JSON.stringify(what)}`);
  }
}

// --- output images (and plotly figures) outside numbered, captioned figures
const figs = [];
const items = [...root.querySelectorAll('div.cell_output img, div.output img')]
  .concat([...root.querySelectorAll('.plotly-graph-div')]);
let nOut = 0;
for (const el of items) {
  if (el.tagName === 'IMG' && el.closest('.plotly-graph-div')) continue;
  nOut += 1;
  const kind = el.tagName === 'IMG' ? `output image ${JSON.stringify(clip(el.getAttribute('src') || '', 60))}`
                                    : `plotly figure #${el.id}`;
  const fig = el.closest('figure');
  const cap = fig ? fig.querySelector('figcaption') : null;
  if (!fig) { figs.push(`${kind} at ${where(el)}: not inside a <figure> (no number, no caption)`); continue; }
  if (!cap) { figs.push(`${kind} at ${where(el)}: its <figure> has no caption`); continue; }
  const ct = clip(cap.innerText, 80);
  const m = ct.match(/^(Fig(?:ure)?\.?\s*[0-9]+(?:\.[0-9]+)*)\s*\S/);
  if (!m) figs.push(`${kind} at ${where(el)}: caption not numbered or empty: ${JSON.stringify(ct)}`);
}
return {tables, tex, over, figs, nOut};
"""


def _local_target(url: str, base: str, root: Path) -> tuple[Path, str] | None:
    """(file in the site, fragment) for a same-origin URL, else None."""
    if not url.startswith(base):
        return None
    parts = urlsplit(url)
    rel = unquote(parts.path).lstrip("/")
    norm = posixpath.normpath(rel) if rel else ""
    if norm.startswith(".."):
        norm = ""
    target = root / norm if norm not in ("", ".") else root
    if rel.endswith("/") or target.is_dir():
        target = target / "index.html"
    return target, unquote(parts.fragment)


# Folders whose .html files are not pages of the site: Sphinx themes copy their
# Jinja macro files (e.g. _static/webpack-macros.html, full of unrendered
# "{{ pathto(...) }}") into _static/, and _sources/ holds copies of sources.
NOT_PAGES = ("_static", "_sources")


def find_pages(root: Path) -> list[Path]:
    """Every .html page of the site under ``root``."""
    return sorted(p for p in root.rglob("*.html") if p.relative_to(root).parts[0] not in NOT_PAGES)


def _page_name(path: Path, root: Path) -> str:
    return path.relative_to(root).as_posix()


def _is_allowed_request(url: str, base: str) -> bool:
    return url.startswith(base) or url.split(":", 1)[0].lower() in ("data", "blob", "about")


def default_sessions(n_pages: int) -> int:
    """How many browser sessions check ``n_pages`` pages: one per CPU, at most 4, at most one per page."""
    return max(1, min(os.cpu_count() or 1, 4, n_pages))


class Browsers:
    """``n`` headless Chromium sessions (each with its own profile), started together, quit on exit.

    ``with Browsers(2) as drivers: check_site(site, drivers=drivers)``: sessions can be shared by
    several :func:`check_site` calls (each starts by emptying the logs of its drivers).
    """

    def __init__(self, n: int, chromium: str = CHROMIUM, chromedriver: str = CHROMEDRIVER):
        if n < 1:
            raise ValueError(f"n must be at least 1 browser session, got {n}")
        self.n, self.chromium, self.chromedriver = n, chromium, chromedriver
        self.drivers: list = []
        self.profiles: list[str] = []

    def __enter__(self) -> list:
        _require_browser(self.chromium, self.chromedriver)
        self.profiles = [tempfile.mkdtemp(prefix="browser-check-profile-") for _ in range(self.n)]
        # chromium takes about a second to start: start the sessions side by side
        with ThreadPoolExecutor(self.n) as pool:
            futures = [pool.submit(_start_driver, self.chromium, self.chromedriver, p) for p in self.profiles]
        self.drivers = [f.result() for f in futures if f.exception() is None]
        errors = [f.exception() for f in futures if f.exception() is not None]
        if errors:
            self.__exit__()
            raise errors[0]
        return self.drivers

    def __exit__(self, *exc) -> None:
        for driver in self.drivers:
            try:
                driver.quit()
            except Exception:
                pass
        self.drivers = []
        for p in self.profiles:
            shutil.rmtree(p, ignore_errors=True)
        self.profiles = []


def check_site(
    root: str | os.PathLike,
    *,
    chromium: str = CHROMIUM,
    chromedriver: str = CHROMEDRIVER,
    pages: list[str] | None = None,
    sessions: int | None = None,
    drivers: list | None = None,
) -> Report:
    """Open every .html page under ``root`` (or only ``pages``) and check it.

    The pages are shared out among browser sessions that check them side by side, each
    page in one session by :func:`_check_page`: ``drivers`` (already started, e.g. by
    :class:`Browsers`, left running), or else ``sessions`` new ones (default
    :func:`default_sessions`), quit at the end.  The cross-page checks (``#anchor``
    targets) run once all pages are done.
    """
    root = Path(root).resolve()
    if not root.is_dir():
        raise FileNotFoundError(f"{root} is not a folder (was the book built?)")
    if drivers is None:
        _require_browser(chromium, chromedriver)
    html_files = find_pages(root) if pages is None else [root / p for p in pages]
    if not html_files:
        raise FileNotFoundError(f"no .html pages under {root}")
    if drivers is None:
        with Browsers(sessions or default_sessions(len(html_files)), chromium, chromedriver) as started:
            return check_site(root, pages=[_page_name(p, root) for p in html_files], drivers=started)

    results: dict[str, PageResult] = {_page_name(p, root): PageResult(_page_name(p, root)) for p in html_files}
    ids: dict[Path, set[str]] = {}
    pending_anchors: list[tuple[str, str, Path, str]] = []  # page, href, target, fragment
    todo: queue.SimpleQueue[Path] = queue.SimpleQueue()
    for path in html_files:
        todo.put(path)

    def session(driver, base: str) -> None:
        # Forget what the browser logged before the first page (its start page, an earlier site).
        driver.get("about:blank")
        driver.get_log("browser")
        driver.get_log("performance")
        while True:
            try:
                path = todo.get_nowait()
            except queue.Empty:
                return
            name = _page_name(path, root)
            res = results[name]
            url = base + "/".join(map(_quote_segment, name.split("/")))
            try:
                _check_page(driver, url, base, root, path, res, ids, pending_anchors)
            except Exception as exc:  # a page that cannot even be checked fails
                res.failures.append(Failure("load", f"could not check {url}: {exc!r}"))
                try:  # drop logs of the broken page
                    driver.get_log("browser")
                    driver.get_log("performance")
                except Exception:
                    pass

    with _Server(root) as server:
        with ThreadPoolExecutor(len(drivers)) as pool:
            for f in [pool.submit(session, d, server.base) for d in drivers]:
                f.result()

    for page, href, target, frag in pending_anchors:
        if target not in ids:  # a page not visited (pages= given): read it now is not possible
            continue
        if frag not in ids[target] and frag.lower() != "top":
            results[page].failures.append(
                Failure("link", f"broken anchor: {href!r} -> no id {frag!r} in {_page_name(target, root)}")
            )
    return Report(root, dict(sorted(results.items())))


def _quote_segment(s: str) -> str:
    return quote(s)


_META_REFRESH = re.compile(
    r"""<meta\s[^>]*http-equiv\s*=\s*["']?refresh["']?[^>]*content\s*=\s*["']\s*\d+\s*;\s*url\s*=\s*([^"'>]+)""",
    re.IGNORECASE,
)


def _wait_ready(driver, res, seconds=60) -> None:
    deadline = time.monotonic() + seconds
    while True:
        try:
            if driver.execute_script("return document.readyState") == "complete":
                return
        except Exception:  # navigating: no document to ask yet
            pass
        if time.monotonic() > deadline:
            res.failures.append(Failure("load", "document.readyState never became 'complete'"))
            return
        time.sleep(0.05)


def _check_page(driver, url, base, root, path, res, ids, pending_anchors) -> None:
    # A pure redirect page (Jupyter Book's root index.html): its target must
    # exist; the browser then follows it and the checks run on the target.
    m = _META_REFRESH.search(path.read_text(errors="replace")[:4096])
    driver.get(url)
    if m:
        target_url = urljoin(url, m.group(1).strip())
        tgt = _local_target(target_url, base, root)
        if tgt is None or not tgt[0].is_file():
            res.failures.append(Failure("link", f"redirect to a missing page: {m.group(1).strip()!r}"))
        else:
            deadline = time.monotonic() + 10
            while driver.current_url.split("#")[0] == url and time.monotonic() < deadline:
                time.sleep(0.05)
    _wait_ready(driver, res)

    settle = driver.execute_async_script(_JS_SETTLE)
    if settle.get("error"):
        res.failures.append(Failure("load", f"page script failed: {settle['error']}"))
    info = driver.execute_script(_JS_COLLECT)
    # let late requests (fonts, autoloaded MathJax extensions, ...) show up in the logs
    time.sleep(0.3)

    # (a) math
    res.math_count = info["mathCount"]
    if settle.get("hasMath") and not settle.get("mathjaxLoaded"):
        res.failures.append(Failure("math", "page has math but MathJax is not loaded (window.MathJax.startup missing)"))
    if settle.get("mathjaxError"):
        res.failures.append(Failure("math", f"MathJax.startup.promise rejected: {settle['mathjaxError']}"))
    for snippet in info["untypeset"]:
        res.failures.append(Failure("math", f"not typeset by MathJax: {snippet}"))
    for msg in info["merrors"]:
        res.failures.append(Failure("math", f"MathJax error (mjx-merror): {msg}"))

    # (b) images and embedded documents
    res.img_count = len(info["imgs"])
    for img in info["imgs"]:
        if not img["ok"]:
            res.failures.append(Failure("image", f"image did not load: {img['raw']!r} ({img['src']})"))
    for emb in info["embeds"]:
        tgt = _local_target(emb["url"], base, root)
        if tgt is None:
            res.failures.append(Failure("image", f"<{emb['tag']}> points outside the site: {emb['raw']!r}"))
        elif not tgt[0].is_file():
            res.failures.append(Failure("image", f"<{emb['tag']}> target missing: {emb['raw']!r}"))

    # (b') interactive figures: every plotly figure must have been drawn, a 3-D one into a canvas
    res.plot_count = len(info["plots"])
    for plot in info["plots"]:
        if not plot["drawn"] or not (plot["svg"] or plot["canvas"]):
            res.failures.append(Failure("plot", f"plotly figure not drawn: #{plot['id']}"))
        elif plot["scene"] and not plot["canvas"]:
            res.failures.append(Failure("plot", f"3-D plotly figure without a WebGL canvas: #{plot['id']}"))

    # (c) internal links
    ids[path] = set(info["ids"])
    res.link_count = len(info["links"])
    for link in info["links"]:
        raw, absu = link["raw"], link["url"]
        scheme = urlsplit(absu).scheme.lower()
        if scheme not in ("http", "https"):
            continue  # mailto:, javascript:, data:, ...
        tgt = _local_target(absu, base, root)
        if tgt is None:
            continue  # external link: not a request, not checked here
        target, frag = tgt
        if not target.is_file():
            res.failures.append(Failure("link", f"broken link: {raw!r} -> {_page_name_safe(target, root)} does not exist"))
            continue
        if frag and target.suffix == ".html":
            pending_anchors.append((res.page, raw, target, frag))

    # (f) what a reader sees: raw Markdown tables, raw TeX, sideways scrolls, unnumbered figures
    reader = driver.execute_script(_JS_READER)
    for msg in reader["tables"]:
        res.failures.append(Failure("table", f"raw Markdown table: {msg}"))
    for msg in reader["tex"]:
        res.failures.append(Failure("tex", f"raw TeX {msg}"))
    for msg in reader["over"]:
        res.failures.append(Failure("overflow", f"needs a sideways scroll at {WINDOW_WIDTH} px: {msg}"))
    for msg in reader["figs"]:
        res.failures.append(Failure("figure", msg))
    res.output_figure_count = reader["nOut"]

    _check_animations(driver, res)

    # (d) network, (e) console, (g) weight
    local_files: set[Path] = set()
    for entry in driver.get_log("performance"):
        try:
            msg = json.loads(entry["message"])["message"]
        except (KeyError, ValueError):
            continue
        if msg.get("method") != "Network.requestWillBeSent":
            continue
        req_url = msg.get("params", {}).get("request", {}).get("url", "")
        res.request_count += 1
        if not _is_allowed_request(req_url, base):
            res.failures.append(Failure("network", f"request outside the local server: {req_url}"))
            continue
        tgt = _local_target(req_url, base, root)
        if tgt is not None and tgt[0].is_file():
            local_files.add(tgt[0])
    _check_weight(res, path, root, local_files)
    for entry in driver.get_log("browser"):
        if entry.get("level") != "SEVERE":
            continue
        message = entry.get("message", "")
        # Chromium asks every new origin for /favicon.ico by itself when a page
        # declares no icon; that 404 is the browser's, not the page's.
        if message.startswith(base + "favicon.ico ") and not info.get("declaresIcon"):
            continue
        res.failures.append(Failure("console", f"SEVERE: {message[:300]}"))


# The plotly figures with animation frames or a Play button, and a fingerprint of what they show.
_JS_ANIMATIONS = r"""
const out = [];
for (const d of document.querySelectorAll('.plotly-graph-div')) {
  if (!d._fullLayout) continue;
  const menus = (d.layout && d.layout.updatemenus) || [];
  const play = menus.flatMap(m => m.buttons || []).some(b => b.method === 'animate' && b.args && b.args[0] === null);
  const frames = (d._transitionData && d._transitionData._frames) ? d._transitionData._frames.length : 0;
  if (!play && !frames) continue;
  out.push({id: d.id, play: play, frames: frames});
}
return out;
"""

_JS_PLAY = r"""
const [id, wait] = [arguments[0], arguments[1]];
const done = arguments[arguments.length - 1];
const d = document.getElementById(id);
// what the reader sees move: the coordinates of the traces (a slider that moves over frames that
// show nothing new is no animation)
const state = () => JSON.stringify((d.data || []).map(t => [t.x, t.y, t.z]));
const before = state();
// plotly rejects the promise of an animation that another one interrupts with no reason at all;
// such a rejection is plotly's bookkeeping, not a fault of the page (others still reach the console)
window.addEventListener('unhandledrejection', e => { if (e.reason === undefined) e.preventDefault(); });
// the Play button as a reader clicks it: the first animate button with no frame list
const btn = Array.from(d.querySelectorAll('.updatemenu-button')).find(
  b => (b.textContent || '').trim().toLowerCase().startsWith('play'));
const click = (el) => el.dispatchEvent(new MouseEvent('click', {bubbles: true, cancelable: true, view: window}));
if (btn) click(btn); else Plotly.animate(d, null, {frame: {duration: 50, redraw: true}, fromcurrent: true});
// done as soon as the coordinates change (or after `wait` ms); then paused, as the Pause button does,
// so that the animation does not go on drawing while the rest of the page is checked
const t0 = Date.now();
const poll = () => {
  const changed = state() !== before;
  if (!changed && Date.now() - t0 < wait) { setTimeout(poll, 50); return; }
  Plotly.animate(d, [null], {mode: 'immediate', transition: {duration: 0}, frame: {duration: 0, redraw: false}});
  done({clicked: Boolean(btn), changed: changed});
};
setTimeout(poll, 50);
"""


def _check_animations(driver, res: PageResult, wait_ms: int = 1500) -> None:
    """``animation``: on every plotly figure with frames or a Play button, clicking Play must advance it."""
    for anim in driver.execute_script(_JS_ANIMATIONS):
        if anim["frames"] < 2:
            res.failures.append(Failure("animation", f"plotly figure #{anim['id']} has a Play button but "
                                                     f"{anim['frames']} animation frames"))
            continue
        got = driver.execute_async_script(_JS_PLAY, anim["id"], wait_ms)
        if not got.get("changed"):
            how = "clicking Play" if got.get("clicked") else "Plotly.animate (no Play button found)"
            res.failures.append(Failure("animation", f"plotly figure #{anim['id']}: {how} did not advance it "
                                                     f"in {wait_ms / 1000:g} s (no trace's coordinates changed)"))


def page_weight(path: Path, root: Path, files: set[Path]) -> tuple[int, list[tuple[str, int]]]:
    """Bytes of the page ``path`` and of the page-specific ``files`` it loaded.

    ``files`` are paths below ``root`` (as built by :func:`_local_target`,
    symbolic links not resolved).  Files under :data:`SHARED_ASSET_DIRS` (the
    first folder below ``root``) are shared by all pages and not counted.  Returns the total and the counted
    parts, largest first, as ``(name, bytes)``.
    """
    parts = {path: path.stat().st_size}
    for f in files:
        try:
            rel = f.relative_to(root)
        except ValueError:
            continue
        if rel.parts and rel.parts[0] in SHARED_ASSET_DIRS:
            continue
        parts[f] = f.stat().st_size
    named = sorted(((_page_name_safe(f, root), n) for f, n in parts.items()), key=lambda t: -t[1])
    return sum(parts.values()), named


def _check_weight(res: PageResult, path: Path, root: Path, files: set[Path]) -> None:
    total, named = page_weight(path, root, files)
    res.page_bytes = total
    if total > MAX_PAGE_BYTES:
        top = ", ".join(f"{name} {n / 1e6:.2f} MB" for name, n in named[:3])
        res.failures.append(Failure(
            "weight", f"page weighs {total / 1e6:.2f} MB (limit {MAX_PAGE_BYTES / 1e6:.1f} MB, HTML plus "
                      f"page-specific files); largest: {top}"))


def _page_name_safe(target: Path, root: Path) -> str:
    try:
        return _page_name(target, root)
    except ValueError:
        return str(target)


def main(argv: list[str] | None = None, drivers: list | None = None) -> int:
    """The command line; ``drivers``: browser sessions to use instead of starting new ones."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("site", nargs="?", default="_build/html", help="built HTML folder (default: _build/html)")
    ap.add_argument("--chromium", default=CHROMIUM)
    ap.add_argument("--chromedriver", default=CHROMEDRIVER)
    ap.add_argument("--sessions", type=int, default=None,
                    help="browser sessions checking pages side by side (default: one per CPU, at most 4)")
    args = ap.parse_args(argv)
    if args.sessions is not None and args.sessions < 1:
        ap.error(f"--sessions must be at least 1, got {args.sessions}")
    try:
        report = check_site(args.site, chromium=args.chromium, chromedriver=args.chromedriver,
                            sessions=args.sessions, drivers=drivers)
    except (RuntimeError, FileNotFoundError) as exc:
        print(f"browser check FAILED: {exc}", file=sys.stderr)
        return 2
    print(report.format())
    return 0 if report.ok else 1


if __name__ == "__main__":
    sys.exit(main())
