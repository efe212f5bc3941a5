r"""The chapters' tables: pandas Stylers that render as HTML tables with stable ids."""
from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from pandas import DataFrame
    from pandas.io.formats.style import Styler

__all__ = ["foundations_table", "dataframe_table"]


def foundations_table(rows, columns, uuid: str):
    r"""A computed table of the introduction and chapters 1–3, as a pandas Styler.

    The rows are shown without the DataFrame's index, left-aligned, with some
    padding and a rule under the header, so that the page shows a real HTML
    table instead of printed lines.

    Parameters
    ----------
    rows : sequence of sequences
        The table's rows (values as they are to be shown; format numbers first).
    columns : sequence of str or pandas.MultiIndex
        The column headers.
    uuid : str
        The id prefix of the generated HTML; fixed, so that the output is the
        same on every run (pandas would otherwise draw a random one).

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

    frame = pd.DataFrame(list(rows), columns=columns)
    styles = [
        {"selector": "th, td", "props": "padding: 0.15em 0.8em; text-align: left;"},
        {"selector": "thead th", "props": "border-bottom: 1px solid #888;"},
    ]
    return frame.style.hide(axis="index").set_uuid(uuid).set_table_styles(styles)


def dataframe_table(frame: "DataFrame", caption: str | None = None) -> "Styler":
    r"""A DataFrame as a table of the book: no index column, the theme's table style.

    The returned Styler renders as an HTML table with the class ``dataframe``
    (which the book's theme styles like pandas' own output) and an ``id`` made
    from the table's content, so that re-executing a notebook writes the same
    HTML (pandas would draw a random one).  Math in cells or headers is written
    ``\(...\)``; MathJax typesets it in the page.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table; its index is not shown.
    caption : str, optional
        A caption shown above the table (plain text).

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
    """
    key = frame.to_csv() + (caption or "")
    uuid = "tt" + hashlib.sha1(key.encode()).hexdigest()[:10]
    styler = frame.style.hide(axis="index").set_uuid(uuid)
    styler = styler.set_table_attributes('class="dataframe"')
    return styler.set_caption(caption) if caption is not None else styler
