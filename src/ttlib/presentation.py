r"""Book-only presentation: text that only the Jupyter Book pages display (MyST Markdown).

This is the top floor of ttlib: it imports the library and is imported by no
module of it.  Nothing here computes; it only formats what other modules
computed, in the MyST dialect of the book (roles such as ``{ref}``).
"""
from __future__ import annotations

from .errata import ERRATA, Erratum

__all__ = ["errata_table"]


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
