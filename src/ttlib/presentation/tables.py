r"""The chapters' tables: pandas Stylers that render as HTML tables with stable ids."""
from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING, Sequence

if TYPE_CHECKING:
    from pandas import DataFrame
    from pandas.io.formats.style import Styler

__all__ = ["dataframe_table", "foundations_table", "COMPACT_STYLES"]

#: the table style of the introduction and chapters 1–3 (CSS of :meth:`pandas.io.formats.style.Styler.set_table_styles`):
#: left-aligned cells with some padding and a rule under the header
COMPACT_STYLES: tuple[dict[str, str], ...] = (
    {"selector": "th, td", "props": "padding: 0.15em 0.8em; text-align: left;"},
    {"selector": "thead th", "props": "border-bottom: 1px solid #888;"},
)


def dataframe_table(frame: "DataFrame", caption: str | None = None, *, uuid: str | None = None,
                    styles: Sequence[dict] | None = None) -> "Styler":
    r"""A DataFrame as a table of the book: no index column, a stable id, the theme's or a given style.

    The returned Styler renders as an HTML table with an ``id`` that is the same on
    every run (pandas would draw a random one), so that re-executing a notebook
    writes the same HTML: ``uuid`` if given, else one made from the table's content.
    Without ``styles`` the table has the class ``dataframe``, which the book's theme
    styles like pandas' own output; with ``styles`` (e.g. :data:`COMPACT_STYLES`) it
    carries those CSS rules instead.  Math in cells or headers is written ``\(...\)``;
    MathJax typesets it in the page.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table; its index is not shown.
    caption : str, optional
        A caption shown above the table (plain text).
    uuid : str, optional
        The id prefix of the generated HTML; default ``"tt"`` and 10 hex digits of the
        SHA-1 of the content and caption.
    styles : sequence of dict, optional
        Table styles for ``Styler.set_table_styles``; default none (the theme's class).

    Returns
    -------
    pandas.io.formats.style.Styler
        Display it (the last expression of a cell, or ``display(...)``).

    Examples
    --------
    >>> import pandas as pd
    >>> html = dataframe_table(pd.DataFrame({"a": [1]}), caption="one").to_html()
    >>> 'class="dataframe"' in html, "<caption>one</caption>" in html
    (True, True)
    >>> html = dataframe_table(pd.DataFrame({"a": [1]}), uuid="doc", styles=COMPACT_STYLES).to_html()
    >>> "T_doc" in html, 'class="dataframe"' in html, "padding" in html
    (True, False, True)
    """
    if uuid is None:
        key = frame.to_csv() + (caption or "")
        uuid = "tt" + hashlib.sha1(key.encode()).hexdigest()[:10]
    styler = frame.style.hide(axis="index").set_uuid(uuid)
    if styles is None:
        styler = styler.set_table_attributes('class="dataframe"')
    else:
        styler = styler.set_table_styles(list(styles))
    return styler.set_caption(caption) if caption is not None else styler


def foundations_table(rows, columns, uuid: str) -> "Styler":
    r"""A computed table of the introduction and chapters 1–3: :func:`dataframe_table` of the rows, compact.

    The rows are shown without an index, in :data:`COMPACT_STYLES` (left-aligned, some
    padding, a rule under the header), so that the page shows a real HTML table instead
    of printed lines.

    Parameters
    ----------
    rows : sequence of sequences
        The table's rows (values as they are to be shown; format numbers first).
    columns : sequence of str or pandas.MultiIndex
        The column headers.
    uuid : str
        The id prefix of the generated HTML (fixed, so that the output is the same on every run).

    Returns
    -------
    pandas.io.formats.style.Styler

    Examples
    --------
    >>> html = foundations_table([("m", "0.02")], ["symbol", "value"], "doc").to_html()
    >>> "T_doc" in html and "<th" in html
    True
    """
    import pandas as pd

    return dataframe_table(pd.DataFrame(list(rows), columns=columns), uuid=uuid, styles=COMPACT_STYLES)
