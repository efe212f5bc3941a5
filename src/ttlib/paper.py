r"""The paper's numbering: equation and proposition numbers as printed, read from its LaTeX source.

The book cites the displays of Glad, Petersson and Rauch-Wojciechowski, SIGMA 3
(2007) 041, by the numbers a reader finds in the published paper, not by the
``\label`` names of its source (``paper/glad-petersson-rauch-wojciechowski-2007.tex``).
This module recomputes those numbers the way LaTeX does:

* equations are numbered through the paper, ``(1)``, ``(2)``, ...: the source
  calls no ``\numberwithin`` and ``sigma.cls`` only defines that command
  (``within_section=True`` gives the ``(section.n)`` numbers a source with
  ``\numberwithin{equation}{section}`` would print);
* every line of a ``gather``/``align``/``eqnarray`` gets a number unless it
  carries ``\nonumber`` or ``\notag`` (or the environment is starred); an
  ``equation`` or ``multline`` gets one; ``\tag{x}`` replaces the number;
* a ``subequations`` block takes one number, ``(1)``, and its lines are
  ``(1a)``, ``(1b)``, ...; a ``\label`` in the block before its first
  line names the block;
* propositions are numbered through the paper, 1, 2, ... (``sigma.cls``
  declares ``\newtheorem{proposition}{Proposition}``).

Only the parsing lives here; what the book says about each display is in
:mod:`ttlib.errata` (the verdicts) and in the book's paper-to-book map.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["PAPER_TEX", "Display", "Proposition", "displays", "propositions", "equation_numbers",
           "sections"]

#: the paper's LaTeX source, kept unchanged in the repository's ``paper/`` folder
#: (override with the environment variable TTLIB_PAPER_TEX)
PAPER_TEX = Path(os.environ.get(
    "TTLIB_PAPER_TEX",
    Path(__file__).resolve().parents[2] / "paper" / "glad-petersson-rauch-wojciechowski-2007.tex"))

_NUMBERED_LINES = ("gather", "align", "eqnarray", "alignat", "flalign")
_ONE_NUMBER = ("equation", "multline")
_ENV = re.compile(r"\\(begin|end)\{([A-Za-z]+\*?)\}")
_SECTION = re.compile(r"\\section(\*?)\s*(?:\[[^\]]*\])?\s*\{")
_LABEL = re.compile(r"\\label\{([^}]*)\}")
_TAG = re.compile(r"\\tag\*?\{([^}]*)\}")
_NONUMBER = re.compile(r"\\(?:nonumber|notag)\b")


@dataclass(frozen=True)
class Display:
    r"""One numbered display (a line, a one-number environment, or a subequations block).

    Attributes
    ----------
    number : str
        The number as printed, without parentheses: ``"1"``, ``"1a"``, ``"7"``.
    labels : tuple of str
        The ``\label`` names attached to it (possibly none).
    section : int
        The number of the section it is in (0 before the first section).
    kind : str
        ``"line"`` for a numbered line or equation, ``"block"`` for a
        ``subequations`` block (its lines are separate displays).
    tex : str
        The LaTeX of the line (or of the whole block), whitespace collapsed.
    """

    number: str
    labels: tuple[str, ...]
    section: int
    kind: str
    tex: str


@dataclass(frozen=True)
class Proposition:
    """A proposition of the paper: its number, section and opening words.

    Attributes
    ----------
    number : int
        The number as printed, 1, 2, ... through the paper.
    section : int
        The number of the section it is in.
    text : str
        Its opening words (LaTeX, whitespace collapsed).
    """

    number: int
    section: int
    text: str


def _source(path: Path | str | None) -> str:
    path = Path(PAPER_TEX if path is None else path)
    if not path.is_file():
        raise ValueError(f"path: the paper's source {path} does not exist")
    text = path.read_text()
    text = re.sub(r"(?<!\\)%.*", "", text)  # comments
    m = re.search(r"\\begin\{document\}", text)
    return text[m.end():] if m else text


def _split_lines(body: str) -> list[str]:
    r"""Split an alignment body at ``\\`` outside nested environments and braces."""
    out, depth_env, depth_brace, start, i = [], 0, 0, 0, 0
    while i < len(body):
        if body.startswith("\\begin{", i):
            depth_env += 1
        elif body.startswith("\\end{", i):
            depth_env -= 1
        elif body[i] == "{" and (i == 0 or body[i - 1] != "\\"):
            depth_brace += 1
        elif body[i] == "}" and (i == 0 or body[i - 1] != "\\"):
            depth_brace -= 1
        elif body.startswith("\\\\", i):
            if depth_env == 0 and depth_brace == 0:
                out.append(body[start:i])
                i += 2
                start = i
                continue
            i += 2
            continue
        elif body[i] == "\\":
            i += 2  # skip the escaped character (\{, \}, \%, ...)
            continue
        i += 1
    out.append(body[start:])
    return [ln for ln in out if ln.strip()]


def _squash(tex: str) -> str:
    return re.sub(r"\s+", " ", tex).strip()


def _alph(n: int) -> str:
    if not 1 <= n <= 26:
        raise ValueError(f"n: a subequation letter needs 1 <= n <= 26, got {n}")
    return "abcdefghijklmnopqrstuvwxyz"[n - 1]


def _scan(text: str, within_section: bool):
    """Walk the document: yields displays and propositions in order."""
    section = 0
    eq = 0
    prop = 0
    items: list[Display | Proposition] = []
    sub: dict | None = None  # the open subequations block: parent number, letters, labels, start
    pos = 0
    events = []
    for m in _SECTION.finditer(text):
        events.append((m.start(), "section", m))
    for m in _ENV.finditer(text):
        events.append((m.start(), m.group(1), m))
    events.sort(key=lambda e: e[0])
    skip_until = -1

    def number(n: int, letter: str = "") -> str:
        return (f"{section}.{n}" if within_section else f"{n}") + letter

    def next_number(tex: str) -> str | None:
        nonlocal eq
        tag = _TAG.search(tex)
        if tag:
            return tag.group(1)
        if _NONUMBER.search(tex):
            return None
        if sub is not None:
            sub["letters"] += 1
            return number(sub["parent"], _alph(sub["letters"]))
        eq += 1
        return number(eq)

    for start, kind, m in events:
        if start < skip_until:
            continue
        if kind == "section":
            if m.group(1) == "":
                section += 1
                if within_section:
                    eq = 0
            continue
        env = m.group(2)
        base = env.rstrip("*")
        starred = env.endswith("*")
        if kind == "begin" and base == "subequations":
            eq += 1
            sub = {"parent": eq, "letters": 0, "start": m.end(), "labels": []}
            continue
        if kind == "end" and base == "subequations":
            block = text[sub["start"]:start]
            items.append(Display(number(sub["parent"]), tuple(sub["labels"]), section, "block", _squash(block)))
            sub = None
            continue
        if kind == "begin" and base == "proposition":
            prop += 1
            end = text.find("\\end{proposition}", m.end())
            items.append(Proposition(prop, section, _squash(text[m.end():end])[:160]))
            continue
        if kind == "begin" and base in _NUMBERED_LINES + _ONE_NUMBER:
            close = re.compile(r"\\end\{" + re.escape(env) + r"\}")
            endm = close.search(text, m.end())
            if endm is None:
                raise ValueError(f"path: \\begin{{{env}}} at offset {start} is never closed")
            body = text[m.end():endm.start()]
            skip_until = endm.end()
            if sub is not None and not sub["letters"]:
                # a label between \begin{subequations} and its first line names the block
                head = text[sub["start"]:start]
                sub["labels"] += _LABEL.findall(head)
            if starred:
                continue
            lines = _split_lines(body) if base in _NUMBERED_LINES else [body]
            pending: list[str] = []  # unnumbered lines continue the next numbered one
            for ln in lines:
                num = next_number(ln)
                labels = tuple(_LABEL.findall(ln))
                if num is None:
                    if labels:
                        raise ValueError(f"path: label {labels} on an unnumbered line")
                    pending.append(_NONUMBER.sub("", ln))
                    continue
                items.append(Display(num, labels, section, "line", _squash(" \\\\ ".join(pending + [ln]))))
                pending = []
            continue
    return items


def displays(path: Path | str | None = None, *, within_section: bool = False) -> list[Display]:
    """Every numbered display of the paper, in order, with its printed number.

    Parameters
    ----------
    path : path, optional
        The LaTeX source; default :data:`PAPER_TEX`.
    within_section : bool
        Number ``(n)`` through the paper, as the published paper prints
        (default), or ``(section.n)``.

    Returns
    -------
    list of Display
        Subequations blocks come after their lines.

    Raises
    ------
    ValueError
        If the source does not exist, an environment is never closed, a label
        sits on an unnumbered line, or a subequations block has more than 26 lines.

    Examples
    --------
    >>> [d.number for d in displays() if "eq:sepeq" in d.labels]
    ['9']
    """
    return [d for d in _scan(_source(path), within_section) if isinstance(d, Display)]


def propositions(path: Path | str | None = None) -> list[Proposition]:
    """The paper's propositions, numbered 1, 2, ... through the paper.

    Parameters
    ----------
    path : path, optional
        The LaTeX source; default :data:`PAPER_TEX`.

    Returns
    -------
    list of Proposition
        In the order of the paper.

    Raises
    ------
    ValueError
        If the source does not exist, an environment is never closed, a label
        sits on an unnumbered line, or a subequations block has more than 26 lines.

    Examples
    --------
    >>> [(p.number, p.section) for p in propositions()]
    [(1, 2), (2, 3)]
    """
    return [p for p in _scan(_source(path), True) if isinstance(p, Proposition)]


def equation_numbers(path: Path | str | None = None, *, within_section: bool = False) -> dict[str, str]:
    r"""``{label: printed number}`` for every ``\label`` of a numbered display.

    Parameters
    ----------
    path : path, optional
        The LaTeX source; default :data:`PAPER_TEX`.
    within_section : bool
        Number ``(n)`` through the paper, as the published paper prints
        (default), or ``(section.n)``.

    Returns
    -------
    dict of str to str
        The printed number of each label, without parentheses (``"1a"``).

    Raises
    ------
    ValueError
        If the source does not exist, an environment is never closed, a label
        sits on an unnumbered line or is defined twice, or a subequations block
        has more than 26 lines.

    Examples
    --------
    >>> n = equation_numbers()
    >>> n["eq:TTnewtondyn"], n["eq:TTnewton"], n["eq:routh"]
    ('1', '1a', '8a')
    """
    out: dict[str, str] = {}
    for d in displays(path, within_section=within_section):
        for lab in d.labels:
            if lab in out:
                raise ValueError(f"path: label {lab!r} is defined twice")
            out[lab] = d.number
    return out


def sections(path: Path | str | None = None) -> dict[int, str]:
    r"""``{number: title}`` of the paper's numbered sections.

    Parameters
    ----------
    path : path, optional
        The LaTeX source; default :data:`PAPER_TEX`.

    Returns
    -------
    dict of int to str
        The title of each numbered section (``\section*`` is skipped), LaTeX
        line breaks replaced by spaces.

    Raises
    ------
    ValueError
        If the source does not exist.

    Examples
    --------
    >>> sections()[4]
    'Separation equations for rTT'
    """
    text = _source(path)
    out, n = {}, 0
    for m in _SECTION.finditer(text):
        if m.group(1):
            continue
        depth, i = 1, m.end()
        while depth:
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        n += 1
        out[n] = _squash(text[m.end():i - 1].replace("\\\\", " "))
    return out
