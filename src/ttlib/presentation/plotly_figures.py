r"""Interactive plotly figures that load the book's one copy of plotly.js."""
from __future__ import annotations

import re
from typing import Any

__all__ = ["PLOTLY_JS_VERSION", "BOOK_PLOTLY_SRC", "plotly_html"]


# =========================================================================== plotly figures
# Interactive plotly figures in the book, with plotly.js served from one local file.
#
# A plotly figure written with ``fig.to_html(include_plotlyjs=True)`` carries the
# whole of plotly.js (4.8 MB) inside the page.  The book instead serves one copy,
# ``_build/html/plotly/plotly.min.js``: ``scripts/setup-env.sh`` fetches
# ``plotly.js-dist-min`` (version :data:`PLOTLY_JS_VERSION`, the one the pinned
# plotly Python package bundles) from the npm registry, checks its integrity hash
# and unpacks it into ``_vendor/plotly/``, which Sphinx copies to the root of the
# HTML output (``html_extra_path``).  Each page then only loads it, with a
# ``<script src>`` relative to the page.  Nothing is downloaded when the page is
# read, so the book stays usable offline.
#
# Book pages live in ``_build/html/book/NAME.html``, hence the default
# :data:`BOOK_PLOTLY_SRC` = ``"../plotly/plotly.min.js"``.

#: the plotly.js version fetched by scripts/setup-env.sh (= plotly.offline.get_plotlyjs_version()
#: of the pinned plotly package; tests/test_plotly_offline.py checks both)
PLOTLY_JS_VERSION = "4.1.1"

#: plotly.js as seen from a page of the book (``_build/html/book/NAME.html``)
BOOK_PLOTLY_SRC = "../plotly/plotly.min.js"

_HTML_ID = re.compile(r"[A-Za-z][A-Za-z0-9_:.-]*")


def plotly_html(fig: Any, div_id: str, *, src: str = BOOK_PLOTLY_SRC,
                config: dict | None = None) -> str:
    """HTML of a plotly figure that loads plotly.js from ``src`` instead of inlining it.

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        The figure (anything with plotly's ``to_html``).
    div_id : str
        The ``id`` of the figure's ``<div>``: fixed, so that the stored notebook
        output does not change from run to run (plotly's default is a random id).
        Letters, digits, ``-``, ``_``, ``:``, ``.``; starting with a letter.
    src : str
        URL of plotly.js relative to the page; default :data:`BOOK_PLOTLY_SRC`
        (a page in ``book/``).  Must end in ``.js``.
    config : dict, optional
        plotly's display options (e.g. ``{"displaylogo": False}``).

    Returns
    -------
    str
        A ``<div>`` with a ``<script src="...">`` for plotly.js and the script
        that draws the figure.  Show it with ``IPython.display.HTML``.

    Raises
    ------
    ValueError
        If ``div_id`` is not a valid id or ``src`` does not end in ``.js``.

    Examples
    --------
    >>> import plotly.graph_objects as go
    >>> html = plotly_html(go.Figure(go.Scatter(x=[0, 1], y=[1, 0])), "demo-figure")
    >>> '<script charset="utf-8" src="../plotly/plotly.min.js"></script>' in html
    True
    >>> len(html) < 20_000     # plotly.js itself (4.8 MB) is not inside
    True
    """
    if not isinstance(div_id, str) or not _HTML_ID.fullmatch(div_id):
        raise ValueError(f"div_id: must start with a letter and contain only letters, digits, '-', '_', ':', '.'; "
                         f"got {div_id!r}")
    if not isinstance(src, str) or not src.endswith(".js"):
        raise ValueError(f"src: must be the URL of plotly.js, ending in '.js'; got {src!r}")
    # plotly writes <script src=...> itself when include_plotlyjs is a path ending in .js
    return fig.to_html(full_html=False, include_plotlyjs=src, include_mathjax=False,
                       div_id=div_id, config=config)
