r"""An on-disk cache of slow symbolic derivations.

Some derivations of :mod:`ttlib.symbolic` and :mod:`ttlib.kane` take several
seconds (solving and simplifying the rolling equations, differentiating the
integrals along them).  :func:`cached` stores their results as
``sympy.srepr`` text in JSON files under ``ttlib/_derivations/`` and reads
them back on later runs.

Each file records a *fingerprint*: the sympy version and a SHA-256 hash of the
code (its tokens, without docstrings and comments) of the deriving function and
of the functions it depends on.  A
file whose fingerprint differs from the current one is *stale*: the result is
derived afresh (and the file rewritten when the directory is writable), so an
edit of the derivation can never be answered by an old result.

Values that can be stored: sympy objects (expressions, matrices) whose
``srepr`` evaluates back to them (checked when storing), and tuples, lists
and ``str``-keyed dicts of them (nested).
"""
from __future__ import annotations

import ast
import hashlib
import inspect
import io
import textwrap
import tokenize
import json
from pathlib import Path
from typing import Any, Callable, Iterable

import sympy as sp

__all__ = ["CACHE_DIR", "fingerprint", "encode", "decode", "cached", "cache_path"]

#: default directory of the cache files (inside the package), a :class:`pathlib.Path`
CACHE_DIR = Path(__file__).resolve().parent / "_derivations"

_NAMESPACE: dict[str, Any] = {}
exec("from sympy import *", _NAMESPACE)  # noqa: S102 - the namespace in which srepr text is evaluated


def fingerprint(derive: Callable[[], Any], depends: Iterable[Callable] = ()) -> str:
    """SHA-256 of the sympy version and the code of ``derive`` and ``depends``.

    The hash runs over the text ``"sympy <version>"`` and, for each function,
    its qualified name and its code: the tokens of its source
    (:func:`inspect.getsource`) without docstrings, comments or layout, the same
    on every Python version, so that editing a docstring or a comment leaves the
    cache valid while any change of the code makes it stale.

    Parameters
    ----------
    derive : callable
        The deriving function (its ``__wrapped__`` is used when it is
        decorated, e.g. by :func:`functools.lru_cache`).
    depends : iterable of callables
        Functions whose result the derivation uses; their source enters the hash.

    Returns
    -------
    str
        64 hexadecimal digits.

    Raises
    ------
    OSError
        If the source of a function cannot be found (from :func:`inspect.getsource`).
    TypeError
        If ``derive`` or a dependency is not a Python function (e.g. a builtin).

    Examples
    --------
    >>> from ttlib import symbolic
    >>> fp = fingerprint(symbolic.frame_vectors)
    >>> len(fp), fp == fingerprint(symbolic.frame_vectors)
    (64, True)
    >>> fp == fingerprint(symbolic.frame_vectors, depends=[symbolic.separation])
    False
    """
    h = hashlib.sha256()
    h.update(f"sympy {sp.__version__}\n".encode())
    for f in (derive, *depends):
        f = getattr(f, "__wrapped__", f)
        h.update(f"{f.__module__}.{f.__qualname__}\n".encode())
        h.update(_code_of(f).encode())
    return h.hexdigest()


def _code_of(f: Callable) -> str:
    """A function's code tokens, without docstrings, comments or layout.

    The docstrings are found in the syntax tree and cut out of the source; the
    rest is tokenized and its tokens joined, so the text is the same on every
    Python version (an ``ast.dump`` is not: its fields change between versions).
    """
    source = textwrap.dedent(inspect.getsource(f))
    lines = source.splitlines(keepends=True)
    offsets = [0]
    for line in lines:
        offsets.append(offsets[-1] + len(line))
    cuts = []
    for node in ast.walk(ast.parse(source)):
        body = getattr(node, "body", None)
        if (isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Module))
                and body and isinstance(body[0], ast.Expr)
                and isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str)):
            doc = body[0]
            cuts.append((offsets[doc.lineno - 1] + doc.col_offset,
                         offsets[doc.end_lineno - 1] + doc.end_col_offset))
    for start, end in sorted(cuts, reverse=True):
        source = source[:start] + "pass" + source[end:]
    skip = {tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT,
            tokenize.ENCODING, tokenize.ENDMARKER}
    tokens = tokenize.generate_tokens(io.StringIO(source).readline)
    return " ".join(t.string for t in tokens if t.type not in skip)


def encode(value: Any) -> Any:
    """A JSON-serialisable form of ``value`` (sympy objects as ``srepr`` text).

    Parameters
    ----------
    value : object
        What to store: a sympy object, or a tuple, list or str-keyed dict
        of such values (nested).

    Returns
    -------
    dict
        One key naming the kind (``"expr"``, ``"matrix"``, ``"dict"``,
        ``"tuple"``, ``"list"``) and its content.

    Raises
    ------
    ValueError
        If a dict has a key that is not a ``str``, an object has another
        type (also a plain ``int`` or ``float``: use sympy numbers), or a
        sympy object's ``srepr`` does not evaluate back to it (e.g. an
        undefined function with assumptions, such as the Euler angles of
        :mod:`ttlib.symbolic`).

    See Also
    --------
    decode : The inverse.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x", positive=True)
    >>> encode((x**2, sp.Matrix([[1, x]])))
    {'tuple': [{'expr': "Pow(Symbol('x', positive=True), Integer(2))"}, {'matrix': "ImmutableDenseMatrix([[Integer(1), Symbol('x', positive=True)]])"}]}
    >>> encode({1: x})
    Traceback (most recent call last):
    ...
    ValueError: value: dict keys must be str
    """
    if isinstance(value, sp.MatrixBase):
        return {"matrix": _srepr(sp.ImmutableMatrix(value))}
    if isinstance(value, sp.Basic):
        return {"expr": _srepr(value)}
    if isinstance(value, dict):
        if not all(isinstance(k, str) for k in value):
            raise ValueError("value: dict keys must be str")
        return {"dict": {k: encode(v) for k, v in value.items()}}
    if isinstance(value, (tuple, list)):
        return {"tuple" if isinstance(value, tuple) else "list": [encode(v) for v in value]}
    raise ValueError(f"value: cannot store an object of type {type(value).__name__}")


def _srepr(value: sp.Basic) -> str:
    """``srepr`` text, verified to evaluate back to ``value``.

    (``srepr`` drops e.g. the assumptions of undefined functions,
    ``Function("f", real=True)``; such values are refused.)
    """
    text = sp.srepr(value)
    if eval(text, dict(_NAMESPACE)) != value:  # noqa: S307
        raise ValueError("value: its srepr does not evaluate back to it "
                         "(assumptions of an undefined function?)")
    return text


def decode(data: Any) -> Any:
    """Inverse of :func:`encode`.

    Parameters
    ----------
    data : dict
        A result of :func:`encode` (e.g. read back from JSON).

    Returns
    -------
    object
        The stored value; matrices come back as mutable ``sympy.Matrix``.

    Raises
    ------
    ValueError
        If ``data`` is not a one-key dict or names an unknown kind.

    See Also
    --------
    encode : The inverse.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x", real=True)
    >>> value = {"e": sp.sin(x) / x, "m": sp.Matrix([x, 1]), "t": (x, [sp.Integer(2)])}
    >>> decode(encode(value)) == value
    True
    """
    if not isinstance(data, dict) or len(data) != 1:
        raise ValueError("data: not an encoded derivation")
    (kind, body), = data.items()
    if kind == "expr":
        return eval(body, dict(_NAMESPACE))  # noqa: S307 - our own srepr text
    if kind == "matrix":
        return sp.Matrix(eval(body, dict(_NAMESPACE)))  # noqa: S307
    if kind == "dict":
        return {k: decode(v) for k, v in body.items()}
    if kind == "tuple":
        return tuple(decode(v) for v in body)
    if kind == "list":
        return [decode(v) for v in body]
    raise ValueError(f"data: unknown kind {kind!r}")


def cache_path(name: str, directory: Path | str | None = None) -> Path:
    """The file of the derivation ``name``.

    Parameters
    ----------
    name : str
        A non-empty identifier of letters, digits and underscores.
    directory : path, optional
        Cache directory; default :data:`CACHE_DIR`.

    Returns
    -------
    pathlib.Path
        ``directory / f"{name}.json"``.

    Raises
    ------
    ValueError
        If ``name`` is empty or has characters other than letters, digits
        and underscores.

    Examples
    --------
    >>> cache_path("kane_accelerations", "/tmp/cache").as_posix()
    '/tmp/cache/kane_accelerations.json'
    >>> cache_path("../etc")
    Traceback (most recent call last):
    ...
    ValueError: name: must be a non-empty identifier, got '../etc'
    """
    if not name or not name.replace("_", "").isalnum():
        raise ValueError(f"name: must be a non-empty identifier, got {name!r}")
    return Path(CACHE_DIR if directory is None else directory) / f"{name}.json"


def cached(name: str, derive: Callable[[], Any], depends: Iterable[Callable] = (),
           directory: Path | str | None = None, write: bool = True) -> Any:
    """The result of ``derive()``, read from the cache when its fingerprint is current.

    A missing, unreadable or stale file (different :func:`fingerprint`) makes
    it call ``derive()``; the fresh result is written when ``write`` is true
    and the directory is writable.

    Parameters
    ----------
    name : str
        File name (without ``.json``) of the derivation.
    derive : callable
        Computes the result from scratch (no arguments).
    depends : iterable of callables
        Functions whose source is part of the fingerprint (see :func:`fingerprint`).
    directory : path, optional
        Cache directory; default :data:`CACHE_DIR`.
    write : bool, optional
        Write a fresh result to the cache (default true; ignored if the
        directory is not writable).

    Returns
    -------
    object
        What ``derive()`` returns (sympy matrices come back mutable).

    Raises
    ------
    ValueError
        If ``name`` is not an identifier (:func:`cache_path`), or a fresh
        result cannot be stored (:func:`encode`) while ``write`` is true.

    Examples
    --------
    The second call reads the file instead of deriving:

    >>> import tempfile
    >>> import sympy as sp
    >>> calls = []
    >>> def derive():
    ...     calls.append(1)
    ...     return sp.expand((sp.Symbol("x") + 1) ** 5)
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     first = cached("a_vector", derive, directory=tmp)
    ...     second = cached("a_vector", derive, directory=tmp)
    >>> len(calls), first == second
    (1, True)
    """
    depends = tuple(depends)
    fp = fingerprint(derive, depends)
    path = cache_path(name, directory)
    try:
        stored = json.loads(path.read_text())
        if stored.get("fingerprint") == fp:
            return decode(stored["value"])
    except (OSError, ValueError, KeyError, SyntaxError):
        pass
    value = derive()
    if write:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps({"name": name, "fingerprint": fp, "sympy": sp.__version__,
                                        "value": encode(value)}, indent=1) + "\n")
        except OSError:
            pass
    return value
