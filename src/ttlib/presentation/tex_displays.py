r"""The width of a TeX display, and long displays broken over aligned lines to fit the book's column."""
from __future__ import annotations

__all__ = ["ERRATA_DISPLAY_EM", "errata_tex_width", "errata_wrap"]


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


def _control_word_end(tex: str, i: int) -> int:
    """The index after the letters of the control word whose backslash is ``tex[i]`` (``i + 1`` if none)."""
    j = i + 1
    while j < len(tex) and tex[j].isalpha():
        j += 1
    return j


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
        j = _control_word_end(tex, i)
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
            j = _control_word_end(tex, i)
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
            j = _control_word_end(tex, i)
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
