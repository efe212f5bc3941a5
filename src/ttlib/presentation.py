r"""Book-only presentation: what only the Jupyter Book pages display.

This is the top floor of ttlib: it imports the library and is imported by no
module of it.  Nothing here computes; it only formats what other modules
computed: the errata appendix in the MyST dialect of the book (roles such as
``{ref}``), the chapters' tables (pandas Stylers with stable ids), and
interactive plotly figures that load the book's one copy of plotly.js.
"""
from __future__ import annotations

import hashlib
import re
from typing import TYPE_CHECKING, Any

from .errata import ERRATA, Erratum

if TYPE_CHECKING:
    from pandas import DataFrame
    from pandas.io.formats.style import Styler

__all__ = ["errata_table", "errata_tex_width", "errata_wrap", "errata_plain", "errata_cite",
           "errata_place", "errata_overview", "errata_by_section", "errata_formulas",
           "errata_reproduced", "errata_evidence", "errata_counts", "ERRATA_DISPLAY_EM",
           "foundations_table", "dataframe_table",
           "feasibility_in_K_J", "PLOTLY_JS_VERSION", "BOOK_PLOTLY_SRC", "plotly_html"]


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

#: width budget of a display in the units of :func:`errata_tex_width`: one unit is about 24 px
#: in the book's displays, whose box at 1400 px is 772 px wide (31 units); 28 leaves a margin
ERRATA_DISPLAY_EM = 28.0

_ZERO = {"boldsymbol", "mathbf", "mathrm", "rm", "bf", "mathbb", "mathcal", "operatorname",
         "displaystyle", "textstyle", "left", "right", "big", "Big", "bigg", "Bigg", "bigl",
         "bigr", "Bigl", "Bigr", "nonumber", "notag", "limits", "hat", "dot", "ddot", "bar",
         "tilde", "vec", "widehat", "mathit"}
_SPACE = {",": 0.17, ":": 0.22, ";": 0.28, " ": 0.33, "!": -0.17, "quad": 1.0, "qquad": 2.0}
_REL = ("=", "<", ">", r"\le", r"\ge", r"\leq", r"\geq", r"\approx", r"\equiv", r"\ne")
_BIN = ("+", "-", r"\pm", r"\mp")
_OPEN = ("(", "[", r"\{", r"\langle", r"\lbrack")
_CLOSE = (")", "]", r"\}", r"\rangle", r"\rbrack")


def _group(tex: str, i: int) -> tuple[str, int]:
    """The argument starting at ``tex[i]`` (a ``{...}`` group or one token) and the index after it."""
    while i < len(tex) and tex[i] == " ":
        i += 1
    if i >= len(tex):
        return "", i
    if tex[i] == "{":
        depth, j = 1, i + 1
        while j < len(tex) and depth:
            if tex[j] == "\\":
                j += 2
                continue
            depth += {"{": 1, "}": -1}.get(tex[j], 0)
            j += 1
        return tex[i + 1:j - 1], j
    if tex[i] == "\\":
        j = i + 1
        while j < len(tex) and tex[j].isalpha():
            j += 1
        return tex[i:max(j, i + 2)], max(j, i + 2)
    return tex[i], i + 1


def errata_tex_width(tex: str) -> float:
    r"""Estimated typeset width of a LaTeX formula, in em (for choosing line breaks).

    A letter counts about half an em, a relation or binary operator with its
    spacing more than one, a fraction the wider of its numerator and
    denominator, a script 70 % of its base size; font switches and accents
    add nothing.

    Parameters
    ----------
    tex : str
        Math-mode LaTeX.

    Returns
    -------
    float
        Width in em (a rough estimate, good to about 20 %).

    Examples
    --------
    >>> errata_tex_width(r"\frac{a+b}{c}") == errata_tex_width("a+b") + 0.2
    True
    >>> errata_tex_width(r"\boldsymbol L") == errata_tex_width("L")
    True
    """
    w, i = 0.0, 0
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            j = i + 1
            while j < len(tex) and tex[j].isalpha():
                j += 1
            name = tex[i + 1:j] if j > i + 1 else tex[i + 1:i + 2]
            i = j if j > i + 1 else i + 2
            if name in _SPACE:
                w += _SPACE[name]
            elif name in ("frac", "tfrac", "dfrac"):
                num, i = _group(tex, i)
                den, i = _group(tex, i)
                scale = 0.7 if name == "tfrac" else 1.0
                w += scale * max(errata_tex_width(num), errata_tex_width(den)) + 0.2
            elif name == "sqrt":
                arg, i = _group(tex, i)
                w += 0.8 + errata_tex_width(arg)
            elif name in ("text", "mbox", "textrm", "textit"):
                arg, i = _group(tex, i)
                w += 0.45 * len(arg)
            elif name == "phantom":
                arg, i = _group(tex, i)
                w += errata_tex_width(arg)
            elif name in _ZERO:
                pass
            elif "\\" + name in _REL or "\\" + name in _BIN:
                w += 1.3
            else:
                w += 0.75 if len(name) > 1 else 0.4   # a symbol such as \alpha, or \{, \|
        elif c in "^_":
            arg, i = _group(tex, i + 1)
            w += 0.7 * errata_tex_width(arg)
        elif c in "{}":
            i += 1
        elif c == " ":
            i += 1
        elif c in "=<>":
            w, i = w + 1.4, i + 1
        elif c in "+-":
            w, i = w + 1.3, i + 1
        elif c in "()[]|,.;:'!":
            w, i = w + 0.35, i + 1
        else:
            w, i = w + 0.55, i + 1
    return w


def _break_points(tex: str) -> list[tuple[int, int, int, str]]:
    """Where a formula may be broken: ``(start, end, paren depth, kind)`` at brace depth 0.

    ``kind`` is ``"rel"`` (break before a relation), ``"bin"`` (before a binary
    operator), ``"sep"`` (after a ``,\\ `` / ``;\\quad`` list separator; the
    spacing ``tex[start:end]`` is dropped) or ``"text"`` (before ``\\ \\text``).
    """
    out, brace, lr, paren, i, prev = [], 0, 0, 0, 0, ""
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            j = i + 1
            while j < len(tex) and tex[j].isalpha():
                j += 1
            tok = tex[i:max(j, i + 2)]
        else:
            tok = c
        top = brace == 0 and lr == 0
        if tok == "{":
            brace += 1
        elif tok == "}":
            brace -= 1
        elif tok == r"\left":
            lr += 1
        elif tok == r"\right":
            lr -= 1
        elif top and tok in _OPEN:
            paren += 1
        elif top and tok in _CLOSE:
            paren -= 1
        elif top and tok in _REL and i > 0:
            out.append((i, i, paren, "rel"))
        elif top and tok in _BIN and prev not in ("", "(", "[", "{", "=", ",", "&", "rel", "open",
                                                  "^", "_"):
            out.append((i, i, paren, "bin"))
        elif top and tok in (",", ";"):
            rest = tex[i + 1:]
            m = next((s for s in (r"\qquad", r"\quad", r"\ ") if rest.lstrip(" ").startswith(s)), None)
            if m is not None:
                skip = len(rest) - len(rest.lstrip(" ")) + len(m)
                out.append((i + 1, i + 1 + skip, paren, "sep"))
        elif top and tok == r"\ " and tex[i + 2:].lstrip(" ").startswith(r"\text"):
            out.append((i, i + 2, paren, "text"))
        if tok != " ":
            prev = ("rel" if tok in _REL else "open" if tok in _OPEN or tok.startswith(r"\Big")
                    or tok.startswith(r"\big") else tok)
        i += len(tok)
    return out


def errata_wrap(tex: str, width: float = ERRATA_DISPLAY_EM) -> str:
    r"""A display formula broken over left-aligned lines so that each fits ``width`` em.

    A formula that fits is returned unchanged.  Otherwise it is broken before
    relations (``=``, ``<``, ...) and binary ``+``/``-``, and after list
    separators such as ``,\ `` (preferred where a line is full), preferring
    breaks outside parentheses and brackets; breaks never fall inside braces or a ``\left ... \right`` pair
    (``\Big[`` ... ``\Big]`` may span lines).  The lines form a
    ``\begin{aligned} ... \end{aligned}`` block, continuation lines indented.

    Parameters
    ----------
    tex : str
        Math-mode LaTeX of one display (no ``\\`` line breaks of its own).
    width : float
        Width budget in em (see :func:`errata_tex_width`).

    Returns
    -------
    str
        LaTeX for a ``$$ ... $$`` display.

    Raises
    ------
    ValueError
        If ``width`` is not positive.

    Examples
    --------
    >>> errata_wrap("a = b")
    'a = b'
    >>> print(errata_wrap("a + b + c + d = e + f", width=6))
    \begin{aligned}&a + b + c \\&\qquad{}+ d = e \\&\qquad{}+ f\end{aligned}
    """
    if not width > 0:
        raise ValueError(f"width: must be positive, got {width!r}")
    if errata_tex_width(tex) <= width:
        return tex
    points = _break_points(tex)
    lines: list[str] = []
    for depth in range(0, max((p[2] for p in points), default=0) + 1):
        cand = [p for p in points if p[2] <= depth]
        lines = _pack(tex, cand, width)
        if all(errata_tex_width(ln) <= width for ln in lines):
            break
    if len(lines) <= 1:
        return tex
    body = [lines[0]] + [(r"\quad{}" if _starts_rel(ln) else r"\qquad{}" if _starts_bin(ln)
                          else r"\quad ") + ln for ln in lines[1:]]
    return r"\begin{aligned}" + r" \\".join("&" + ln for ln in body) + r"\end{aligned}"


def _starts_rel(line: str) -> bool:
    return line.startswith(_REL)


def _starts_bin(line: str) -> bool:
    return line.startswith(_BIN)


def _pack(tex: str, points, width: float) -> list[str]:
    """Greedy packing of the text between break points into lines of at most ``width`` em.

    A line is an unchanged slice of ``tex``.  When a line is full it ends at
    the last list separator that fits (the spacing after it is dropped), or
    else at the last break point that fits.
    """
    lines: list[str] = []
    begin = 0                 # start of the current line in tex
    last = sep = None         # the last break point, and the last separator, that fit
    for start, end, _, kind in points + [(len(tex), len(tex), 0, "end")]:
        indent = 0.0 if not lines else (1.0 if _starts_rel(tex[begin:].lstrip()) else 2.0)
        if errata_tex_width(tex[begin:start]) + indent > width and last is not None:
            cut = sep or last
            lines.append(tex[begin:cut[0]].strip())
            begin, last, sep = cut[1], None, None
        if start > begin:
            last = (start, end)
            if kind == "sep":
                sep = (start, end)
    lines.append(tex[begin:].strip())
    return [ln for ln in lines if ln]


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

    from .paper import equation_numbers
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
    from .errata import errata_only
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
    from .paper import sections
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
    from .errata.evaluation import TOL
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

    from .errata import VERDICTS
    rows = []
    for v in VERDICTS:
        rs = [r for r in records if r.verdict == v]
        rows.append((v, len(rs), sum(errata_reproduced(r, evidence[r.id]) for r in rs)))
    rows.append(("all", len(records), sum(errata_reproduced(r, evidence[r.id]) for r in records)))
    return pd.DataFrame(rows, columns=["verdict", "records", "reproduced by its check"])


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


def feasibility_in_K_J(expr, sigma: int):
    r"""Rewrite a vertical-spin expression of chapter 7 in the abbreviations K and J.

    At the pole :math:`\hat 3 = \sigma\hat z` the linearised rolling equations
    contain :math:`K = I_1 + mR^2(\alpha - \sigma)^2` and
    :math:`J = I_3 + mR^2(1 - \sigma\alpha)`; the book prints its sympy results
    with these two symbols so that they fit the page.

    Parameters
    ----------
    expr : sympy expression or Matrix
        In the symbols ``I_1, I_3, m, R, alpha`` (and any others).
    sigma : {1, -1}
        The pole: +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    sympy expression or Matrix
        The same expression, factored, with ``I_1`` and ``I_3`` replaced by
        ``K`` and ``J``; substituting back gives ``expr``.

    Raises
    ------
    ValueError
        If ``sigma`` is not ±1.

    Examples
    --------
    >>> import sympy as sp
    >>> I1, m, R, a = sp.symbols("I_1 m R alpha", positive=True)
    >>> feasibility_in_K_J(1 / (I1 + m * R**2 * (a + 1)**2), -1)
    1/K
    """
    import sympy as sp

    if sigma not in (1, -1):
        raise ValueError(f"sigma must be 1 or -1, got {sigma!r}")
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: feasibility_in_K_J(e, sigma))
    names = {s.name: s for s in sp.sympify(expr).free_symbols}
    I1 = names.get("I_1", sp.Symbol("I_1", positive=True))
    I3 = names.get("I_3", sp.Symbol("I_3", positive=True))
    m = names.get("m", sp.Symbol("m", positive=True))
    R = names.get("R", sp.Symbol("R", positive=True))
    al = names.get("alpha", sp.Symbol("alpha", positive=True))
    K, J = sp.symbols("K J", positive=True)
    back = {I1: K - m * R**2 * (al - sigma) ** 2, I3: J - m * R**2 * (1 - sigma * al)}
    num, den = sp.fraction(sp.together(sp.factor(expr)))
    return sp.factor(sp.expand(num.subs(back))) / sp.factor(sp.expand(den.subs(back)))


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
