"""Sphinx settings for the book's API reference (book/api.md), in one place.

Loaded through ``sphinx.local_extensions`` in _config.yml.  It

* tells nitpicky mode (``-n``) which docstring types are not cross-references of
  this book: numpy, scipy, sympy, matplotlib and plotly types (the build has no
  network, so no intersphinx inventories), numpydoc's ``shape (N, 6)`` and prose
  in type fields, and private helpers named in docstrings (not documented);
* escapes a bare ``|x|`` in docstrings (an absolute value written in plain text),
  which reStructuredText would read as an undefined substitution.
"""
from __future__ import annotations

import re

NITPICK_IGNORE_REGEX = [
    # other libraries' types (no intersphinx without network)
    ("py:(class|func|meth|data|obj|attr|exc)",
     r"(numpy|np|scipy|sympy|sp|matplotlib|mpl_toolkits|plotly|pathlib|functools|typing|collections|os)(\..*)?"),
    ("py:class", r"ndarray|NDArray|ArrayLike|array_like|array-like|array|scalar|optional|callables?|"
                 r"sequence|iterable|mapping|path|path-like|Axes|Axes3D|Figure|dict-like|Expr|Symbol"),
    # numpydoc type specs: "ndarray, shape (N, 6)", "{+1, -1}", "float or ndarray", words of prose
    ("py:class", r"shape.*|.*\s.*|[-+]?\d+\}?|\{.*|.*\}|[A-Za-z]"),
    # private helpers named in docstrings are not part of the API
    ("py:(func|meth|data|obj|attr|class)", r"(.*\.)?_[A-Za-z0-9].*"),
]

#: public names that docstrings refer to but that have no docstring themselves (autodoc
#: skips them): give each a ``#:`` comment or a docstring, then delete it here
KNOWN_UNDOCUMENTED = [
    ("py:data", "KINDS"),          # ttlib.atlas.KINDS
    ("py:data", "VERDICTS"),       # ttlib.errata.VERDICTS
    ("py:func", "acc_symbols"),    # ttlib.errata_checks.acc_symbols (not in __all__)
]

_BARS = re.compile(r"(?<![\\|`])\|(?=[^\s|`])([^|`\n]*?[^\s|\\`])\|(?![|_`])")
_LITERAL = re.compile(r"(:[a-z:]+:`[^`]*`|``[^`]*``|`[^`]*`)")


def _escape_bars(line: str) -> str:
    if line.lstrip().startswith(("| ", "+-", "+=", ">>>", "...")) or line.strip() == "|":
        return line  # grid tables, line blocks and doctest lines stay as they are
    parts = _LITERAL.split(line)
    return "".join(p if i % 2 else _BARS.sub(r"\\|\1\\|", p) for i, p in enumerate(parts))


def _process_docstring(app, what, name, obj, options, lines):
    lines[:] = [_escape_bars(ln) for ln in lines]


def _config_inited(app, config):
    config.nitpick_ignore_regex = list(config.nitpick_ignore_regex or []) + NITPICK_IGNORE_REGEX
    config.nitpick_ignore = list(config.nitpick_ignore or []) + KNOWN_UNDOCUMENTED


def setup(app):
    app.connect("config-inited", _config_inited)
    app.connect("autodoc-process-docstring", _process_docstring)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
