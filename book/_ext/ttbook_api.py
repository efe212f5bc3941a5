"""Sphinx settings for the book's API reference (book/api.md and its three pages of floors), in one place.

Loaded through ``sphinx.local_extensions`` in _config.yml.  It

* tells nitpicky mode (``-n``) which docstring types are not cross-references of
  this book: numpy, scipy, sympy, matplotlib and plotly types (the build has no
  network, so no intersphinx inventories), numpydoc's ``shape (N, 6)`` and prose
  in type fields, and private helpers named in docstrings (not documented);
* wraps long docstring example lines (``static/ttbook_api.css``) instead of a sideways scroll;
* escapes a bare ``|x|`` in docstrings (an absolute value written in plain text),
  which reStructuredText would read as an undefined substitution;
* documents each name once: a package (``ttlib.atlas``, ``ttlib.separation``, ...)
  re-exports names of its own modules and of :mod:`ttlib.potential`.  The page documents
  a package's names in the package's section; a constant there keeps the ``#:`` comment
  written where it is defined (:func:`_package_constant_comments`).  A reference to a name
  that the page documents elsewhere (``ttlib.separation.V``, defined and documented in
  ``ttlib.potential``), or to a module of a package (``ttlib.atlas.surface``), is resolved
  to where it is documented (:func:`_missing_reference`).
"""
from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path

NITPICK_IGNORE_REGEX = [
    # other libraries' types (no intersphinx without network)
    ("py:(class|func|meth|data|obj|attr|exc)",
     r"(numpy|np|scipy|sympy|sp|matplotlib|mpl_toolkits|plotly|pathlib|functools|typing|collections|os|"
     r"inspect|pandas|ast|xarray|concurrent|dask)(\..*)?"),
    ("py:class", r"ndarray|NDArray|ArrayLike|array_like|array-like|array|scalar|optional|callables?|"
                 r"sequence|iterable|mapping|path|path-like|Axes|Axes3D|Figure|dict-like|Expr|Symbol|"
                 r"OdeResult|real|Matrix|sequences"),
    # numpydoc type specs: "ndarray, shape (N, 6)", "shape (3, *S)", "{+1, -1}", "float or ndarray",
    # words of prose
    ("py:class", r"shape.*|.*\s.*|[-+]?\d+\}?|\{.*|.*\}|\*?[A-Za-z]\)?"),
    # private helpers named in docstrings are not part of the API
    ("py:(func|meth|data|obj|attr|class)", r"(.*\.)?_[A-Za-z0-9].*"),
]

#: public names that docstrings refer to but that have no docstring themselves (autodoc
#: skips them): none.  A name that appears here must get a ``#:`` comment or a docstring.
KNOWN_UNDOCUMENTED: list[tuple[str, str]] = []

_BARS = re.compile(r"(?<![\\|`])\|(?=[^\s|`])([^|`\n]*?[^\s|\\`])\|(?![|_`])")
_LITERAL = re.compile(r"(:[a-z:]+:`[^`]*`|``[^`]*``|`[^`]*`)")


def _escape_bars(line: str) -> str:
    if line.lstrip().startswith(("| ", "+-", "+=", ">>>", "...")) or line.strip() == "|":
        return line  # grid tables, line blocks and doctest lines stay as they are
    parts = _LITERAL.split(line)
    return "".join(p if i % 2 else _BARS.sub(r"\\|\1\\|", p) for i, p in enumerate(parts))


def _top_level_modules() -> list[str]:
    import ttlib
    return [f"ttlib.{m.name}" for m in pkgutil.iter_modules(ttlib.__path__) if not m.name.startswith("_")]


def _package_constant_comments(app) -> None:
    """Give each constant a package re-exports (in its ``__all__``) the ``#:`` comment of its module.

    autodoc reads ``#:`` comments from the source of the module it documents, here the
    package's ``__init__.py``, which only imports the constant; the comment sits in the
    module that defines it.  The package's analyzer (cached by Sphinx) gets that comment.
    """
    from sphinx.pycode import ModuleAnalyzer
    for name in _top_level_modules():
        pkg = importlib.import_module(name)
        if not hasattr(pkg, "__path__"):
            continue
        analyzer = ModuleAnalyzer.for_module(name)
        analyzer.analyze()
        subs = [importlib.import_module(m.name) for m in pkgutil.iter_modules(pkg.__path__, name + ".")]
        for attr in getattr(pkg, "__all__", []):
            if ("", attr) in analyzer.attr_docs:
                continue
            for sub in subs:
                if attr in vars(sub) and vars(sub)[attr] is getattr(pkg, attr):
                    comment = ModuleAnalyzer.for_module(sub.__name__).find_attr_docs().get(("", attr))
                    if comment:
                        analyzer.attr_docs[("", attr)] = comment
                        break


def _missing_reference(app, env, node, contnode):
    """Resolve ``ttlib.<package>.<name>`` to the module that documents it, and a package's modules."""
    if node.get("refdomain") != "py":
        return None
    domain = env.get_domain("py")
    target, modname = node.get("reftarget", ""), node.get("py:module")
    candidates = [target] + ([f"{modname}.{target}"] if modname and not target.startswith("ttlib") else [])
    for cand in candidates:
        parts = cand.split(".")
        if parts[0] != "ttlib" or len(parts) < 3:
            continue
        if node.get("reftype") == "mod":
            homes = [".".join(parts[:2])]                   # ttlib.atlas.surface -> the ttlib.atlas section
        else:
            try:
                owner = importlib.import_module(".".join(parts[:-1]))
            except ImportError:
                continue
            obj = getattr(owner, parts[-1], None)
            if obj is None:
                continue
            # the modules whose section may document obj: every other one that exports it
            homes = [f"{home}.{parts[-1]}" for home in _top_level_modules()
                     if home != owner.__name__ and parts[-1] in getattr(importlib.import_module(home), "__all__", ())
                     and getattr(importlib.import_module(home), parts[-1]) is obj]
        for new in homes:
            resolved = domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], new, node, contnode)
            if resolved is not None:
                return resolved
    return None


def _process_docstring(app, what, name, obj, options, lines):
    out, in_doctest = [], False
    for ln in lines:
        if ln.lstrip().startswith(">>>"):
            in_doctest = True           # a doctest block runs to the next blank line, output included
        elif not ln.strip():
            in_doctest = False
        out.append(ln if in_doctest else _escape_bars(ln))
    lines[:] = out


def _config_inited(app, config):
    config.nitpick_ignore_regex = list(config.nitpick_ignore_regex or []) + NITPICK_IGNORE_REGEX
    config.nitpick_ignore = list(config.nitpick_ignore or []) + KNOWN_UNDOCUMENTED
    config.html_static_path = list(config.html_static_path or []) + [str(Path(__file__).parent / "static")]


def setup(app):
    app.connect("config-inited", _config_inited)
    app.add_css_file("ttbook_api.css")
    app.connect("builder-inited", _package_constant_comments)
    app.connect("missing-reference", _missing_reference)
    app.connect("autodoc-process-docstring", _process_docstring)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
