r"""Book-only presentation: text that only the Jupyter Book pages display (MyST Markdown).

This is the top floor of ttlib: it imports the library and is imported by no
module of it.  Nothing here computes; it only formats what other modules
computed, in the MyST dialect of the book (roles such as ``{ref}``).
"""
from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

from .errata import ERRATA, Erratum

if TYPE_CHECKING:
    from pandas import DataFrame
    from pandas.io.formats.style import Styler

__all__ = ["errata_table", "dataframe_table"]


def errata_table(records: tuple[Erratum, ...] = ERRATA, link: bool = True) -> str:
    r"""A Markdown table of the records: place, formula, verdict, correction.

    Parameters
    ----------
    records : tuple of Erratum
    link : bool
        Link each erratum's verdict to its appendix section ``errata-<id>``
        (MyST ``{ref}`` role).

    Returns
    -------
    str
        The table, one row per record (header and separator first); ``|`` inside
        formulas written as ``\vert``.

    Examples
    --------
    >>> from ttlib.errata import by_id
    >>> print(errata_table((by_id("list-b-g"),), link=False).splitlines()[0])
    | id | section | place | formula | verdict | corrected |
    """
    rows = ["| id | section | place | formula | verdict | corrected |", "|---|---|---|---|---|---|"]
    for r in records:
        sec = r.section.split(" ")[0]
        verdict = r.verdict
        if link and r.is_erratum:
            verdict = f"**{r.verdict}** ({{ref}}`evidence <errata-{r.id}>`)"
        corr = f"${r.corrected}$" if r.corrected else ""
        printed = f"${r.printed}$".replace("|", r"\vert ")
        corr = corr.replace("|", r"\vert ")
        rows.append(f"| `{r.id}` | {sec} | {r.label}: {r.locator} | {printed} | {verdict} | {corr} |"
                    .replace("\n", " "))
    return "\n".join(rows)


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
