r"""Book-only presentation: text that only the Jupyter Book pages display (MyST Markdown).

This is the top floor of ttlib: it imports the library and is imported by no
module of it.  Nothing here computes; it only formats what other modules
computed, in the MyST dialect of the book (roles such as ``{ref}``).
"""
from __future__ import annotations

from .errata import ERRATA, Erratum

__all__ = ["errata_table", "foundations_table"]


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
