r"""The errata appendix in MyST Markdown: the tables of the records, each erratum's displays and its check.

The records of :mod:`ttlib.errata` as the overview table, one table per section of the
paper, the printed and the corrected formula as stacked displays (broken over aligned
lines by :func:`ttlib.presentation.errata_wrap`) and the evidence of each check.
"""
from __future__ import annotations

from ..errata import ERRATA, Erratum
from .tex_displays import ERRATA_DISPLAY_EM, errata_wrap

__all__ = ["errata_table", "errata_plain", "errata_cite", "errata_place", "errata_overview", "errata_by_section",
           "errata_formulas", "errata_reproduced", "errata_evidence", "errata_counts"]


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


# =========================================================================== the errata appendix
# The appendix shows the records in three forms that fit the book's 730 px column: an overview
# table of the errata, one section per erratum with the printed and the corrected formula as
# stacked displays (long formulas broken over aligned lines) and its check, and one table per
# section of the paper listing every record.  Places are cited by the paper's published numbers.

_GREEK = {"theta_dot": "θ̇", "phi_dot": "φ̇", "psi_dot": "ψ̇", "theta_ddot": "θ̈",
          "theta_1": "θ₁", "theta_2": "θ₂", "theta_0": "θ₀", "theta_c": "θ_c", "theta": "θ",
          "phi": "φ", "psi": "ψ", "omega3": "ω₃", "omega_3": "ω₃", "omega": "ω",
          "lambda_c": "λ_c", "lambda": "λ", "alpha": "α", "beta": "β", "gamma": "γ", "mu": "μ",
          "pi": "π", "zhat": "ẑ", "sqrt(d)": "√d", "L3": "L₃", "I1": "I₁", "I3": "I₃",
          "e3": "ê₃", "omega3_c": "ω₃,c", "<=": "≤", ">=": "≥", "^{-1}": "⁻¹", "^2": "²",
          "^3": "³"}
_GREEK_RE = None


def errata_plain(text: str) -> str:
    """Plain-text names of the records (``phi_dot``, ``alpha``, ``<=``) as Unicode symbols.

    Parameters
    ----------
    text : str
        A record's description, locator, note or method (no LaTeX).

    Returns
    -------
    str

    Examples
    --------
    >>> errata_plain("phi_dot in terms of D and lambda")
    'φ̇ in terms of D and λ'
    >>> errata_plain("the alphabet")
    'the alphabet'
    >>> errata_plain("I^{-1} L, sin^2(theta), d^{1/2}")
    'I⁻¹ L, sin²(θ), d^(1/2)'
    """
    import re
    global _GREEK_RE
    if _GREEK_RE is None:
        keys = sorted(_GREEK, key=len, reverse=True)
        _GREEK_RE = re.compile("|".join(r"(?<![A-Za-z_])" + re.escape(k) + r"(?![A-Za-z_0-9])"
                                        if k[0].isalpha() else re.escape(k) for k in keys))
    text = _GREEK_RE.sub(lambda m: _GREEK[m.group(0)], text)
    return re.sub(r"\^\{([^{}]*)\}", r"^(\1)", text)


def errata_cite(text: str, numbers: dict[str, str] | None = None) -> str:
    r"""Replace the paper's equation labels ``(sepeq)`` in ``text`` by their published numbers ``(9)``.

    Parameters
    ----------
    text : str
        Text naming equations by their ``\label`` (with or without the ``eq:`` prefix).
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Ranges ``(a)-(b)`` become ``(a)–(b)``; ``Prop.`` becomes ``Proposition``.

    Other parenthesised words are left as they are.

    Examples
    --------
    >>> errata_cite("(submanifold1)-(submanifold3) and (sepeq)")
    '(2a)–(2c) and (9)'
    >>> errata_cite("list c) (lambda = 0)")
    'list c) (lambda = 0)'
    """
    import re

    from ..paper import equation_numbers
    numbers = equation_numbers() if numbers is None else numbers

    def sub(m):
        name = m.group(1)
        for key in (name, "eq:" + name):
            if key in numbers:
                return f"({numbers[key]})"
        return m.group(0)

    out = re.sub(r"\(([A-Za-z][A-Za-z0-9]*)\)", sub, text)
    out = re.sub(r"(\(\d+(?:\.\d+)?[a-z]?\))-(\(\d+(?:\.\d+)?[a-z]?\))", "\\1–\\2", out)
    return re.sub(r"\bProp\. ", "Proposition ", out)


def errata_place(record: Erratum, numbers: dict[str, str] | None = None) -> str:
    """Where the record's formula stands in the paper, by the published equation numbers.

    Parameters
    ----------
    record : Erratum
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Plain text (Unicode symbols), without the section.

    Examples
    --------
    >>> from ttlib.errata import by_id
    >>> errata_place(by_id("eq-ttnewton-ttdynamic"))
    '(1a), (1b)'
    >>> errata_place(by_id("list-c-d2v"))
    'list c), convexity'
    >>> errata_place(by_id("intro-jellett"))
    'in the text, paragraph 5'
    """
    import re
    label = errata_cite(record.label, numbers)
    loc = errata_cite(record.locator, numbers)
    if re.search(r"\(\d+(?:\.\d+)?[a-z]?\)", label):  # a numbered display
        place = label
        if record.locator.startswith("proof"):
            place += ", " + loc
    elif record.label == "inline":
        place = "in the text, " + loc
    elif record.label == "display":
        place = "unnumbered display"
    elif record.label == "claim":
        place = "claim " + loc
    else:
        place = f"{label.replace('LT list', 'Lagrange-top list')}, {loc}"
    return errata_plain(place)


def _section(record: Erratum) -> int:
    return int(record.section.split(" ")[0])


def _verdict(record: Erratum, link: bool) -> str:
    if record.is_erratum:
        return f"**{record.verdict}**" + (f" ({{ref}}`evidence <errata-{record.id}>`)" if link else "")
    return record.verdict


def errata_overview(records: tuple[Erratum, ...] | None = None,
                    numbers: dict[str, str] | None = None) -> str:
    """A narrow MyST table of the errata: section, place, what (linked to its section), verdict.

    Parameters
    ----------
    records : tuple of Erratum, optional
        Default: the errata among :data:`ttlib.errata.ERRATA` (:func:`ttlib.errata.errata_only`).
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Markdown, one row per record after the header.

    Examples
    --------
    >>> from ttlib.errata import by_id
    >>> print(errata_overview((by_id("list-b-g"),)).splitlines()[2])
    | 4 | list b), planar pendulum | {ref}`kinetic coefficient g <errata-list-b-g>` | wrong |
    """
    from ..errata import errata_only
    records = tuple(errata_only()) if records is None else records
    rows = ["| § | place in the paper | what | verdict |", "|---|---|---|---|"]
    for r in records:
        what = errata_plain(r.description)
        if r.is_erratum:
            what = f"{{ref}}`{what} <errata-{r.id}>`"
        rows.append(f"| {_section(r)} | {errata_place(r, numbers)} | {what} | {r.verdict} |")
    return "\n".join(rows)


def errata_by_section(records: tuple[Erratum, ...] = ERRATA,
                      numbers: dict[str, str] | None = None) -> str:
    """Every record, one captioned MyST table per section of the paper: place, what, verdict.

    Parameters
    ----------
    records : tuple of Erratum
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Markdown: a ``{table}`` directive per section (caption: number, title and
        the count of records), errata in bold and linked to their sections.

    Examples
    --------
    >>> from ttlib.errata import by_id
    >>> print(errata_by_section((by_id("list-b-g"),)).splitlines()[0])
    :::{table} Section 4, Separation equations for rTT: 1 record, 1 erratum
    """
    from ..paper import sections
    titles = sections()
    out = []
    for n in sorted({_section(r) for r in records}):
        rs = [r for r in records if _section(r) == n]
        bad = sum(r.is_erratum for r in rs)
        out.append(f":::{{table}} Section {n}, {titles[n]}: {len(rs)} record{'s' * (len(rs) != 1)}, "
                   f"{bad or 'no'} errat{'um' if bad == 1 else 'a'}")
        out.append(":widths: 30 45 25\n")
        out.append("| place | what | verdict |")
        out.append("|---|---|---|")
        for r in rs:
            what = errata_plain(r.description)
            if r.is_erratum:
                what = f"{{ref}}`{what} <errata-{r.id}>`"
            out.append(f"| {errata_place(r, numbers)} | {what} | {_verdict(r, False)} |")
        out.append(":::\n")
    return "\n".join(out)


def errata_formulas(record: Erratum, width: float = ERRATA_DISPLAY_EM,
                    numbers: dict[str, str] | None = None) -> str:
    """The place, the formula as printed and the corrected formula, as stacked MyST displays.

    Parameters
    ----------
    record : Erratum
    width : float
        Width budget of a display in em (:func:`errata_wrap`).
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Markdown.

    Examples
    --------
    >>> from ttlib.errata import by_id
    >>> print(errata_formulas(by_id("list-d-d")).splitlines()[0])
    **Paper:** Section 4, list d), spherical pendulum.
    """
    corr = "claim" if record.verdict.startswith("claim") else "formula"
    out = [f"**Paper:** Section {_section(record)}, {errata_place(record, numbers)}.", "",
           "As printed:", "", "$$", errata_wrap(record.printed, width), "$$", ""]
    if record.corrected is not None:
        out += [f"Corrected {corr}:", "", "$$", errata_wrap(record.corrected, width), "$$", ""]
    return "\n".join(out)


def _residual(x: float | None) -> str:
    from ..errata.evaluation import TOL
    if x is None:
        return ""
    if x == 0:
        return "exactly (residual 0)"
    return f"to 50 digits (residual below {TOL:.0e})" if x <= TOL else f"(relative residual {x:.3g})"


def errata_reproduced(record: Erratum, evidence) -> bool:
    """True when the recomputed evidence gives the record's verdict.

    Parameters
    ----------
    record : Erratum
    evidence : Evidence
        What ``record.check()`` returned.

    Returns
    -------
    bool
        For *correct*/*claim holds*: the printed form agrees; for
        *wrong*/*claim fails*: the printed form disagrees and the corrected one agrees.
    """
    if record.is_erratum:
        return (not evidence.printed_ok) and bool(evidence.corrected_ok)
    return bool(evidence.printed_ok)


def errata_evidence(record: Erratum, evidence, numbers: dict[str, str] | None = None) -> str:
    """The check of one record as a MyST definition list: method, what was computed, outcome.

    Parameters
    ----------
    record : Erratum
    evidence : Evidence
        What ``record.check()`` returned.
    numbers : dict, optional
        ``{label: number}``; default :func:`ttlib.paper.equation_numbers`.

    Returns
    -------
    str
        Markdown.
    """
    ev = evidence

    def agrees(ok, res):
        if ok:
            return "agrees " + _residual(res) if res is not None else "holds"
        return "disagrees " + _residual(res) if res is not None else "fails"

    def agrees_claim(ok, res):
        return agrees(ok, res) if res is not None else ("holds" if ok else "fails")

    outcome = f"the printed form {agrees_claim(ev.printed_ok, ev.printed_residual)}"
    if ev.corrected_ok is not None:
        outcome += f"; the corrected form {agrees_claim(ev.corrected_ok, ev.corrected_residual)}"
    outcome += f"; {ev.n} cases.  Verdict *{record.verdict}*: " + (
        "reproduced." if errata_reproduced(record, ev) else "NOT reproduced.")
    return "\n".join([
        "Method", f": {errata_plain(errata_cite(record.method, numbers))}", "",
        "Computed", f": {errata_plain(errata_cite(ev.detail, numbers))}", "",
        "Outcome", f": {outcome[0].upper() + outcome[1:]}", ""])


def errata_counts(records: tuple[Erratum, ...], evidence: dict):
    """A table of the verdicts: how many records have each, and how many checks reproduce it.

    Parameters
    ----------
    records : tuple of Erratum
    evidence : dict
        ``{id: Evidence}`` (:func:`ttlib.errata.check_all`).

    Returns
    -------
    pandas.DataFrame
        Columns ``verdict``, ``records``, ``reproduced by its check``; a last row ``all``.
    """
    import pandas as pd

    from ..errata import VERDICTS
    rows = []
    for v in VERDICTS:
        rs = [r for r in records if r.verdict == v]
        rows.append((v, len(rs), sum(errata_reproduced(r, evidence[r.id]) for r in rs)))
    rows.append(("all", len(records), sum(errata_reproduced(r, evidence[r.id]) for r in records)))
    return pd.DataFrame(rows, columns=["verdict", "records", "reproduced by its check"])
