r"""An on-disk cache of slow symbolic derivations.

Some derivations of :mod:`ttlib.symbolic` and :mod:`ttlib.kane` take several
seconds (solving and simplifying the rolling equations, differentiating the
integrals along them).  :func:`cached` stores their results as
``sympy.srepr`` text in JSON files under ``ttlib/_derivations/`` and reads
them back on later runs.

Each file records a *fingerprint*: the sympy version and a SHA-256 hash of the
source text of the deriving function and of the functions it depends on.  A
file whose fingerprint differs from the current one is *stale*: the result is
derived afresh (and the file rewritten when the directory is writable), so an
edit of the derivation can never be answered by an old result.

Values that can be stored: sympy objects (expressions, matrices) whose
``srepr`` evaluates back to them (checked when storing), and tuples, lists
and ``str``-keyed dicts of them (nested).
"""
from __future__ import annotations

import hashlib
import inspect
import json
from pathlib import Path
from typing import Any, Callable, Iterable

import sympy as sp

__all__ = ["CACHE_DIR", "fingerprint", "encode", "decode", "cached", "cache_path"]

#: default directory of the cache files (inside the package)
CACHE_DIR = Path(__file__).resolve().parent / "_derivations"

_NAMESPACE: dict[str, Any] = {}
exec("from sympy import *", _NAMESPACE)  # noqa: S102 - the namespace in which srepr text is evaluated


def fingerprint(derive: Callable[[], Any], depends: Iterable[Callable] = ()) -> str:
    """SHA-256 of the sympy version and the source of ``derive`` and ``depends``.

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
    """
    h = hashlib.sha256()
    h.update(f"sympy {sp.__version__}\n".encode())
    for f in (derive, *depends):
        f = getattr(f, "__wrapped__", f)
        h.update(f"{f.__module__}.{f.__qualname__}\n".encode())
        h.update(inspect.getsource(f).encode())
    return h.hexdigest()


def encode(value: Any) -> Any:
    """A JSON-serialisable form of ``value`` (sympy objects as ``srepr`` text)."""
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
    """Inverse of :func:`encode`."""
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
    """The file of the derivation ``name``."""
    if not name or not name.replace("_", "").isalnum():
        raise ValueError(f"name: must be a non-empty identifier, got {name!r}")
    return Path(CACHE_DIR if directory is None else directory) / f"{name}.json"


def cached(name: str, derive: Callable[[], Any], depends: Iterable[Callable] = (),
           directory: Path | str | None = None, write: bool = True) -> Any:
    """The result of ``derive()``, read from the cache when its fingerprint is current.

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
    write : bool
        Write a fresh result to the cache (ignored if the directory is not writable).

    Returns
    -------
    object
        What ``derive()`` returns (sympy matrices come back mutable).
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
