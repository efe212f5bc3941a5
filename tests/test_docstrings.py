"""The documented public API of ttlib: numpydoc sections on every public callable, and the API page.

A *public callable* is a function or class named in a module's ``__all__`` (or, for a
module without ``__all__``, a name without leading underscore defined in ttlib), and
every public method of such a class (properties are attributes, not callables).  Each
one is parsed with :mod:`numpydoc.docscrape` and must have

* a docstring;
* a ``Parameters`` section naming every parameter of its signature but ``self``/``cls``
  (a class: its constructor's public ones, in ``Parameters`` or, for a record, ``Attributes``);
* a ``Returns`` (or ``Yields``) section unless it returns None: annotated ``-> None``,
  or unannotated with no ``return <value>`` in its body.

At least 30 distinct public callables carry an ``Examples`` section (their doctests run
with ``pytest --doctest-modules src/ttlib``).  The checker is run on a planted module too,
so that it is known to fail where it should.  Finally the book's API reference
(``book/api.md``) documents exactly the public modules of ttlib, floor by floor as in the
import-linter layers of ``pyproject.toml``.
"""
from __future__ import annotations

import ast
import importlib
import importlib.util
import inspect
import pkgutil
import re
import sys
import textwrap
import tomllib
import warnings
from pathlib import Path

import pytest
from numpydoc.docscrape import NumpyDocString

import ttlib

ROOT = Path(__file__).resolve().parents[1]
MIN_EXAMPLES = 30


# ----------------------------------------------------------------------------- collecting
def public_modules(package=ttlib) -> list:
    """The package and every module under it whose dotted name has no private part."""
    mods = [package]
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            mods.append(importlib.import_module(info.name))
    return mods


def _target(obj):
    """The function or class behind ``obj`` (``functools.lru_cache`` and similar wrappers unwrapped)."""
    if isinstance(obj, (staticmethod, classmethod)):
        obj = obj.__func__
    if callable(obj) and not inspect.isclass(obj):
        obj = inspect.unwrap(obj)
    return obj if inspect.isfunction(obj) or inspect.isclass(obj) else None


def public_callables(modules, root: str = "ttlib") -> dict[str, object]:
    """``{qualified name: function or class}`` of the public callables of ``modules``, each once."""
    found: dict[int, tuple[str, object]] = {}
    for mod in modules:
        names = getattr(mod, "__all__", None)
        if names is None:
            names = [n for n in vars(mod) if not n.startswith("_")]
        for name in names:
            obj = _target(getattr(mod, name))
            if obj is None or not obj.__module__.startswith(root):
                continue
            found.setdefault(id(obj), (f"{obj.__module__}.{obj.__qualname__}", obj))
            if inspect.isclass(obj):
                for attr, value in vars(obj).items():
                    meth = _target(value) if not attr.startswith("_") else None
                    if meth is not None and not inspect.isclass(meth):
                        found.setdefault(id(meth), (f"{meth.__module__}.{meth.__qualname__}", meth))
    return dict(found.values())


# ----------------------------------------------------------------------------- checking
def _parse(obj) -> NumpyDocString:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # numpydoc warns on unknown sections; the checks below decide
        return NumpyDocString(inspect.getdoc(obj) or "")


def _parameters(obj) -> list[str]:
    """Names of the signature's parameters, ``*args``/``**kwargs`` with their stars, without self/cls."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):          # pragma: no cover - every ttlib callable has a signature
        return []
    out = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        star = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        out.append(star + p.name)
    return out


def _documented(doc: NumpyDocString, sections: tuple[str, ...] = ("Parameters",)) -> set[str]:
    """The names in the given sections (``D, lam : float`` documents both)."""
    names = set()
    for section in sections:
        for p in doc[section]:
            for n in p.name.split(","):
                names.add(n.strip())
    return names


def _returns_value(func) -> bool:
    """Whether a function returns something: annotation, else a ``return <value>`` or ``yield`` in its body."""
    ann = inspect.signature(func).return_annotation
    if ann is not inspect.Signature.empty:
        return ann not in (None, "None")
    tree = ast.parse(textwrap.dedent(inspect.getsource(func)))
    fdef = tree.body[0]
    stack = list(fdef.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue                          # a nested scope's returns are not this function's
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
        if isinstance(node, (ast.Yield, ast.YieldFrom)):
            return True
        stack.extend(ast.iter_child_nodes(node))
    return False


def problems(obj) -> list[str]:
    """What the docstring of ``obj`` lacks (empty if nothing)."""
    if not (inspect.getdoc(obj) or "").strip():
        return ["no docstring"]
    doc = _parse(obj)
    out = []
    params = _parameters(obj)
    # a class documents its constructor's parameters; a record (dataclass) may do so as Attributes
    sections = ("Parameters", "Attributes") if inspect.isclass(obj) else ("Parameters",)
    if inspect.isclass(obj):
        params = [p for p in params if not p.startswith("_")]    # private fields are no API
    if params:
        documented = _documented(doc, sections)
        if inspect.isclass(obj):          # a subclass documents what it adds to its ttlib bases
            for base in obj.__mro__[1:]:
                if base.__module__.startswith(obj.__module__.split(".")[0]):
                    documented |= _documented(_parse(base), sections)
        if not documented:
            out.append("no Parameters section")
        else:
            missing = [p for p in params if p not in documented and p.lstrip("*") not in documented]
            if missing:
                out.append(f"Parameters does not document {', '.join(missing)}")
    if not inspect.isclass(obj) and _returns_value(obj) and not (doc["Returns"] or doc["Yields"]):
        out.append("no Returns section")
    return out


def has_examples(obj) -> bool:
    return bool("".join(_parse(obj)["Examples"]).strip())


# ----------------------------------------------------------------------------- ttlib
CALLABLES = public_callables(public_modules())


def test_the_walk_finds_the_api():
    """The walk sees every module and the callables re-exported by the packages, lru_cache'd ones too."""
    names = set(CALLABLES)
    for expected in ("ttlib.top.TippeTop", "ttlib.top.TippeTop.from_ratios",
                     "ttlib.stability.precessions.tumbling_rates",       # through the stability package
                     "ttlib.stability.vertical_spins.vertical_spin_characteristic",  # an lru_cache wrapper
                     "ttlib.atlas.surface.minimal_surface",               # through the atlas package
                     "ttlib.lagrange.special.spherical_pendulum",         # also a method of LagrangeTop
                     "ttlib.simulation.trajectory.Trajectory.nutation_count"):  # a method
        assert expected in names
    assert len(CALLABLES) > 250


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_public_callable_has_numpydoc_sections(name):
    assert problems(CALLABLES[name]) == []


def test_at_least_30_public_callables_have_examples():
    with_examples = [n for n, obj in CALLABLES.items() if has_examples(obj)]
    assert len(with_examples) >= MIN_EXAMPLES, with_examples


# ----------------------------------------------------------------------------- a planted module
PLANTED = '''
"""A planted module."""
__all__ = ["undocumented", "no_parameters", "half_parameters", "no_returns", "unannotated_returns",
           "fine", "returns_none", "Record", "Thing", "Sub", "BadSub"]


def undocumented(x):
    return x


def no_parameters(x: float) -> float:
    """Twice x.

    Returns
    -------
    float
    """
    return 2 * x


def half_parameters(x: float, y: float) -> float:
    """x + y.

    Parameters
    ----------
    x : float

    Returns
    -------
    float
    """
    return x + y


def no_returns(x: float) -> float:
    """Twice x.

    Parameters
    ----------
    x : float
    """
    return 2 * x


def unannotated_returns(x):
    """Twice x.

    Parameters
    ----------
    x : float
    """
    def inner():
        return None
    return 2 * x


def fine(x: float, *args, **kwargs) -> float:
    """Twice x.

    Parameters
    ----------
    x : float
        A number.
    *args, **kwargs
        Ignored.

    Returns
    -------
    float

    Examples
    --------
    >>> fine(1.0)
    2.0
    """
    return 2 * x


def returns_none(x):
    """Nothing.

    Parameters
    ----------
    x : float
    """
    def inner():
        return x
    return None


class Record:
    """A record without its Parameters."""

    def __init__(self, a: int):
        self.a = a

    def value(self) -> int:
        """The value, without Returns."""
        return self.a


class Thing:
    """A thing.

    Parameters
    ----------
    a : int
    """

    def __init__(self, a: int):
        self.a = a

    @property
    def doubled(self) -> int:
        """2 a (a property: an attribute)."""
        return 2 * self.a


class Sub(Thing):
    """A thing with b (a documents its base).

    Attributes
    ----------
    b : int
    """

    def __init__(self, a: int, b: int):
        super().__init__(a)
        self.b = b


class BadSub(Thing):
    """A thing with an undocumented c.

    Parameters
    ----------
    b : int
    """

    def __init__(self, a: int, b: int, c: int):
        super().__init__(a)
        self.b, self.c = b, c
'''


def _planted(tmp_path):
    path = tmp_path / "planted_api.py"
    path.write_text(PLANTED)
    spec = importlib.util.spec_from_file_location("planted_api", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["planted_api"] = mod
    try:
        spec.loader.exec_module(mod)
        return public_callables([mod], root="planted_api")
    finally:
        del sys.modules["planted_api"]


def test_the_checker_finds_the_planted_faults(tmp_path):
    found = {name.split(".", 1)[1]: problems(obj) for name, obj in _planted(tmp_path).items()}
    assert found == {
        "undocumented": ["no docstring"],
        "no_parameters": ["no Parameters section"],
        "half_parameters": ["Parameters does not document y"],
        "no_returns": ["no Returns section"],
        "unannotated_returns": ["no Returns section"],
        "fine": [],
        "returns_none": [],
        "Record": ["no Parameters section"],
        "Record.value": ["no Returns section"],
        "Thing": [],
        "Sub": [],
        "BadSub": ["Parameters does not document c"],
    }


def test_the_examples_count_sees_the_planted_example(tmp_path):
    planted = _planted(tmp_path)
    assert [n for n, obj in planted.items() if has_examples(obj)] == ["planted_api.fine"]


# ----------------------------------------------------------------------------- the API page
def _floors() -> list[set[str]]:
    """The import-linter layers of pyproject.toml, ground floor first, as sets of module names."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    (contract,) = [c for c in config["tool"]["importlinter"]["contracts"] if c["type"] == "layers"]
    return [{m.strip() for m in layer.split("|")} for layer in reversed(contract["layers"])]


def _api_page_sections(text: str) -> list[list[str]]:
    """The ``automodule`` names of book/api.md, grouped by its level-2 headings."""
    groups: list[list[str]] = []
    for line in text.splitlines():
        if line.startswith("## "):
            groups.append([])
        m = re.match(r"\.\. automodule:: ttlib\.(\S+)", line.strip())
        if m:
            assert groups, "an automodule before the first floor heading"
            groups[-1].append(m.group(1))
    return groups


def api_page_faults(text: str, modules: list[str], floors: list[set[str]]) -> list[str]:
    """What is wrong with the API page ``text``: modules missing, unknown or twice, floors out of order."""
    sections = _api_page_sections(text)
    documented = [m for group in sections for m in group]
    faults = [f"ttlib.{m} is not documented" for m in sorted(set(modules) - set(documented))]
    faults += [f"ttlib.{m} is not a public module" for m in sorted(set(documented) - set(modules))]
    faults += [f"ttlib.{m} is documented twice" for m in sorted({m for m in documented if documented.count(m) > 1})]
    if [set(g) for g in sections] != floors:
        faults.append("the level-2 sections are not the floors of pyproject.toml, ground floor first")
    return faults


#: the API reference: an overview page and three pages of floors, read in this order
API_PAGES = [ROOT / "book" / f"{name}.md" for name in ("api", "api_foundations", "api_motions", "api_applications")]
TOP_LEVEL = sorted(info.name for info in pkgutil.iter_modules(ttlib.__path__) if not info.name.startswith("_"))


def _api_text() -> str:
    return "\n".join(page.read_text() for page in API_PAGES)


def test_the_api_page_documents_every_public_module_floor_by_floor():
    assert api_page_faults(_api_text(), TOP_LEVEL, _floors()) == []


def test_the_api_page_check_finds_planted_faults():
    text = _api_text()
    missing = text.replace(".. automodule:: ttlib.stability", "")
    assert api_page_faults(missing, TOP_LEVEL, _floors())[0] == "ttlib.stability is not documented"
    gone = text + "\n.. automodule:: ttlib.errata_checks\n"
    assert api_page_faults(gone, TOP_LEVEL, _floors()) == ["ttlib.errata_checks is not a public module",
                                                          "the level-2 sections are not the floors of "
                                                          "pyproject.toml, ground floor first"]
    floors = _floors()
    swapped = [floors[1], floors[0]] + floors[2:]
    assert api_page_faults(text, TOP_LEVEL, swapped) == [
        "the level-2 sections are not the floors of pyproject.toml, ground floor first"]
