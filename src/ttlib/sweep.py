r"""Parameter sweeps on any executor: local processes, threads, or a dask cluster.

:func:`sweep` evaluates a function at every point of a parameter grid and
returns the results as a labelled :class:`xarray.Dataset`; :func:`save` and
:func:`load` store it as netCDF.  The points are cut into chunks (one task per
chunk) and submitted to any :class:`concurrent.futures.Executor`:

- by default a :class:`~concurrent.futures.ProcessPoolExecutor` with one
  process per core of this machine (:func:`process_pool`);
- a :class:`~concurrent.futures.ThreadPoolExecutor`, or :class:`SerialExecutor`
  (in the calling process, for debugging);
- a dask cluster: ``client.get_executor()`` of a ``dask.distributed.Client``.

The same call runs on each of them and returns the same Dataset.

This module is generic: it imports nothing of ttlib, and sits on the ground
floor beside :mod:`ttlib.top`.
"""
from __future__ import annotations

import concurrent.futures as cf
import functools
import importlib.metadata
import itertools
import math
import multiprocessing
import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike

__all__ = ["sweep", "save", "load", "process_pool", "SerialExecutor"]

#: the dimension of the points of an explicit grid (``product=False``)
POINT_DIM = "point"
#: chunks per local core of the default process pool (a few, so that uneven tasks balance)
CHUNKS_PER_CORE = 4
#: most tasks made for an executor given by the caller (its number of workers is unknown)
MAX_TASKS = 256


class SerialExecutor(cf.Executor):
    """An executor that runs each task at once in the calling process.

    For debugging (breakpoints and tracebacks in ``func`` work as usual) and as
    the serial reference of a sweep.

    Examples
    --------
    >>> SerialExecutor().submit(pow, 2, 10).result()
    1024
    """

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> cf.Future:
        """Run ``fn(*args, **kwargs)`` now, in this process.

        Parameters
        ----------
        fn : callable
            The task.
        *args, **kwargs
            Its arguments.

        Returns
        -------
        concurrent.futures.Future
            Done: holding the result, or the exception ``fn`` raised.
        """
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001  (handed to the caller through the future)
            future.set_exception(exc)
        return future


def _local_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def process_pool(max_workers: int | None = None) -> cf.ProcessPoolExecutor:
    """The default executor of :func:`sweep`: a process pool, one process per core.

    Its processes are started by the ``forkserver`` method (``spawn`` where there is
    none), not by ``fork``: forking a process that runs threads (a dask client, a
    thread pool, the test runner) can deadlock the child, and Python 3.12+ warns
    of it.  Each process imports the swept function's modules once.

    Parameters
    ----------
    max_workers : int, optional
        The number of processes (default: the cores this process may run on).

    Returns
    -------
    concurrent.futures.ProcessPoolExecutor
        A new pool; shut it down after use (``with process_pool() as pool: ...``).

    Raises
    ------
    ValueError
        If ``max_workers`` is not a positive integer.
    """
    if max_workers is None:
        max_workers = _local_cores()
    if isinstance(max_workers, bool) or not isinstance(max_workers, int) or max_workers < 1:
        raise ValueError(f"max_workers must be a positive integer, got {max_workers!r}")
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    return cf.ProcessPoolExecutor(max_workers=max_workers, mp_context=multiprocessing.get_context(method))


def _point_text(names: Sequence[str], values: Sequence[Any]) -> str:
    return ", ".join(f"{n}={v!r}" for n, v in zip(names, values))


def _qualified_name(func: Callable[..., Any]) -> str:
    if isinstance(func, functools.partial):
        args = [repr(a) for a in func.args] + [f"{k}={v!r}" for k, v in func.keywords.items()]
        return f"functools.partial({_qualified_name(func.func)}, {', '.join(args)})"
    module = getattr(func, "__module__", None)
    qualname = getattr(func, "__qualname__", None) or type(func).__qualname__
    return f"{module}.{qualname}" if module else qualname


def _default_name(func: Callable[..., Any]) -> str:
    while isinstance(func, functools.partial):
        func = func.func
    name = getattr(func, "__name__", "")
    return name if name.isidentifier() else "result"


def _grid_axes(grid: Mapping[str, ArrayLike] | Sequence[tuple[str, ArrayLike]],
               product: bool) -> tuple[list[str], list[np.ndarray]]:
    pairs = list(grid.items()) if isinstance(grid, Mapping) else list(grid)
    if not pairs:
        raise ValueError("grid must name at least one parameter, got an empty grid")
    names: list[str] = []
    axes: list[np.ndarray] = []
    for pair in pairs:
        if not (isinstance(pair, tuple) and len(pair) == 2):
            raise ValueError(f"grid must be a mapping or a sequence of (name, values) pairs, got {pair!r}")
        name, values = pair
        if not (isinstance(name, str) and name):
            raise ValueError(f"grid names must be non-empty strings, got {name!r}")
        if name in names:
            raise ValueError(f"grid has the duplicate name {name!r}")
        if not product and name == POINT_DIM:
            raise ValueError(f"grid name {POINT_DIM!r} is the dimension of explicit points; rename it")
        arr = np.asarray(values)
        if arr.ndim != 1:
            raise ValueError(f"grid[{name!r}] must be 1-D, got shape {arr.shape}")
        if arr.size == 0:
            raise ValueError(f"grid[{name!r}] is empty")
        if arr.dtype == object:
            raise ValueError(f"grid[{name!r}] must be numbers or strings, got dtype object")
        if product and np.unique(arr).size != arr.size:
            raise ValueError(f"grid[{name!r}] has duplicate values: a Cartesian product needs distinct ones")
        names.append(name)
        axes.append(arr)
    if not product and len({a.size for a in axes}) > 1:
        sizes = ", ".join(f"{n} has {a.size}" for n, a in zip(names, axes))
        raise ValueError(f"explicit points (product=False) need values of equal length: {sizes}")
    return names, axes


def _evaluate(func: Callable[..., Any], names: Sequence[str], points: Sequence[tuple]) -> list[Any]:
    """One task: ``func(**point)`` for each point of a chunk (the exception names its point)."""
    results = []
    for values in points:
        try:
            results.append(func(**dict(zip(names, values))))
        except Exception as exc:
            exc.add_note(f"raised by {_qualified_name(func)} at the grid point {_point_text(names, values)}")
            raise
    return results


def _outputs(result: Any, names: Sequence[str] | str | None, default: str) -> tuple[str, dict[str, np.ndarray]]:
    """(kind, {output name: array}) of one result of ``func``."""
    if isinstance(result, Mapping):
        if names is not None:
            raise ValueError("names is for a function that returns a scalar, an array or a tuple; "
                             "this one returns a dict, whose keys name its outputs")
        bad = [k for k in result if not (isinstance(k, str) and k)]
        if bad:
            raise ValueError(f"the keys of the dict that func returns must be non-empty strings, got {bad!r}")
        return "dict", {k: np.asarray(v) for k, v in result.items()}
    if isinstance(result, tuple):
        if names is None:
            labels = [f"{default}_{i}" for i in range(len(result))]
        elif isinstance(names, str) or len(names) != len(result):
            raise ValueError(f"names must give one name for each of the {len(result)} outputs of func, "
                             f"got {names!r}")
        else:
            labels = list(names)
        if len(set(labels)) != len(labels):
            raise ValueError(f"names has duplicate names: {labels!r}")
        return "tuple", {k: np.asarray(v) for k, v in zip(labels, result)}
    if names is not None and not isinstance(names, str):
        raise ValueError(f"names must be one string for a function with one output, got {names!r}")
    return "single", {names or default: np.asarray(result)}


def _signature(kind: str, out: dict[str, np.ndarray]) -> tuple:
    return kind, tuple((k, v.shape) for k, v in out.items())


def _describe(kind: str, out: dict[str, np.ndarray]) -> str:
    shapes = ", ".join(f"{k!r} of shape {v.shape}" for k, v in out.items())
    return f"a {kind} result ({shapes})"


def sweep(func: Callable[..., Any],
          grid: Mapping[str, ArrayLike] | Sequence[tuple[str, ArrayLike]],
          executor: cf.Executor | None = None, *,
          product: bool = True,
          names: str | Sequence[str] | None = None,
          output_dims: Mapping[str, Sequence[str]] | None = None,
          chunksize: int | None = None,
          attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    r"""Evaluate ``func(**point)`` at every point of a grid, on any executor, as a Dataset.

    Parameters
    ----------
    func : callable
        Called with one keyword argument per grid name, e.g. ``func(omega3=..., mu=...)``
        (fix other arguments with :func:`functools.partial`).  Returns a scalar or an
        array (one output), a tuple (several outputs), or a dict of named scalars or
        arrays; every point must return the same structure and shapes.  For a process
        pool or a cluster, ``func`` must be picklable (a module-level function or a
        ``partial`` of one).
    grid : mapping or sequence
        The parameters, ``{name: values}`` or ``[(name, values), ...]``, each
        with a 1-D array of values (numbers or strings).  With
        ``product=True`` the points are the Cartesian product of the values (distinct
        within each parameter); with ``product=False`` the arrays, of equal length,
        list the points one by one.
    executor : concurrent.futures.Executor, optional
        Where the chunks run.  Default: a new :func:`process_pool`, one process per
        core, shut down on return.  An executor given is used and left running; for
        a dask cluster pass ``client.get_executor()``.
    product : bool, default True
        Cartesian product (True) or explicit points (False).
    names : str or sequence of str, optional
        The name of the one output, or of each output of a tuple (default: the
        function's ``__name__``, and ``<name>_0``, ``<name>_1``, ... for a tuple).
        Not for a dict, whose keys are the names.
    output_dims : mapping of str to sequence of str, optional
        Dimension names of the array outputs (default ``<output>_dim_0``, ...).
    chunksize : int, optional
        Points per task.  Default: about ``CHUNKS_PER_CORE`` (4) tasks per core for the
        default process pool, so that short tasks are not dominated by the cost of
        shipping them; at most ``MAX_TASKS`` (256) tasks for an executor given.
    attrs : mapping, optional
        More attributes for the Dataset (strings or numbers, to keep it storable).

    Returns
    -------
    xarray.Dataset
        One data variable per output.  For a product, dimensions named after the grid
        names in their order, each with its values as coordinate; for explicit points,
        the dimension ``"point"`` with one coordinate per grid name along it.  Array
        outputs add their own dimensions after the grid's.  ``attrs`` records
        ``sweep_function`` (the function's qualified name), ``ttlib_version`` and
        ``sweep_product``.

    Raises
    ------
    ValueError
        For an empty grid or an empty or non-1-D parameter, duplicate names (grid
        names, output names, or an output named like a grid name), duplicate values in
        a product, explicit points of unequal length, a non-positive ``chunksize``, an
        executor that is not a ``concurrent.futures.Executor``, no output or a
        non-numeric one, or a result whose structure or shape differs from that at the
        first point (the message names both points).
    Exception
        Whatever ``func`` raises, with a note naming the grid point.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> def f(x, y):
    ...     return {"sum": x + y, "product": x * y}
    >>> with ThreadPoolExecutor(2) as ex:
    ...     ds = sweep(f, {"x": [1.0, 2.0, 3.0], "y": [10.0, 20.0]}, executor=ex)
    >>> dict(ds.sizes)
    {'x': 3, 'y': 2}
    >>> ds["product"].sel(x=3.0, y=20.0).item()
    60.0
    >>> ds.attrs["sweep_function"]
    'ttlib.sweep.f'

    Explicit points, in the calling process:

    >>> ds = sweep(f, {"x": [1.0, 2.0], "y": [5.0, 7.0]}, SerialExecutor(), product=False)
    >>> ds["sum"].values
    array([6., 9.])
    """
    axis_names, axes = _grid_axes(grid, product)
    if chunksize is not None and (isinstance(chunksize, bool) or not isinstance(chunksize, int)
                                  or chunksize < 1):
        raise ValueError(f"chunksize must be a positive integer, got {chunksize!r}")
    if executor is not None and not isinstance(executor, cf.Executor):
        raise ValueError("executor must be a concurrent.futures.Executor "
                         f"(for dask: client.get_executor()), got {type(executor).__name__}")
    if product:
        shape = tuple(a.size for a in axes)
        points = list(itertools.product(*[a.tolist() for a in axes]))
    else:
        shape = (axes[0].size,)
        points = list(zip(*[a.tolist() for a in axes]))
    n = len(points)
    if chunksize is None:
        tasks = CHUNKS_PER_CORE * _local_cores() if executor is None else MAX_TASKS
        chunksize = math.ceil(n / min(n, tasks))
    chunks = [points[i:i + chunksize] for i in range(0, n, chunksize)]

    if executor is None:
        with process_pool() as pool:
            results = _run(pool, func, axis_names, chunks)
    else:
        results = _run(executor, func, axis_names, chunks)

    default = _default_name(func)
    first = _outputs(results[0], names, default)
    if not first[1]:
        raise ValueError(f"func returned no output (an empty {first[0]}) at the first grid point "
                         f"{_point_text(axis_names, points[0])}")
    arrays: dict[str, list[np.ndarray]] = {k: [] for k in first[1]}
    for i, result in enumerate(results):
        out = _outputs(result, names, default)
        if _signature(*out) != _signature(*first):
            raise ValueError(f"func returned {_describe(*out)} at the grid point "
                             f"{_point_text(axis_names, points[i])}, but {_describe(*first)} at the first "
                             f"point {_point_text(axis_names, points[0])}")
        for k, v in out[1].items():
            arrays[k].append(v)

    grid_dims = tuple(axis_names) if product else (POINT_DIM,)
    output_dims = dict(output_dims or {})
    unknown = set(output_dims) - set(arrays)
    if unknown:
        raise ValueError(f"output_dims names outputs that func does not return: {sorted(unknown)}")
    clash = sorted(set(arrays) & (set(axis_names) | set(grid_dims)))
    if clash:
        raise ValueError(f"output names {clash} duplicate grid names; rename the outputs")
    data_vars = {}
    for k, vals in arrays.items():
        stacked = np.stack(vals)
        if stacked.dtype == object or stacked.dtype.kind not in "biufcmM":
            raise ValueError(f"output {k!r} must be numbers or arrays of numbers, got dtype {stacked.dtype}")
        extra = tuple(output_dims.get(k, [f"{k}_dim_{j}" for j in range(stacked.ndim - 1)]))
        if len(extra) != stacked.ndim - 1:
            raise ValueError(f"output_dims[{k!r}] must name {stacked.ndim - 1} dimensions, got {extra!r}")
        dup = sorted(set(extra) & set(grid_dims)) or sorted({d for d in extra if extra.count(d) > 1})
        if dup:
            raise ValueError(f"the dimensions of output {k!r} duplicate names: {dup}")
        data_vars[k] = (grid_dims + extra, stacked.reshape(shape + stacked.shape[1:]))
    if product:
        coords = {k: (k, a) for k, a in zip(axis_names, axes)}
    else:
        coords = {k: (POINT_DIM, a) for k, a in zip(axis_names, axes)}
    meta = {"sweep_function": _qualified_name(func), "ttlib_version": _ttlib_version(),
            "sweep_product": int(product)}
    return xr.Dataset(data_vars, coords=coords, attrs={**meta, **dict(attrs or {})})


def _ttlib_version() -> str:
    try:
        return importlib.metadata.version("ttlib")
    except importlib.metadata.PackageNotFoundError:  # run from a source tree that is not installed
        return "unknown"


def _run(executor: cf.Executor, func: Callable[..., Any], names: list[str],
         chunks: list[list[tuple]]) -> list[Any]:
    futures = [executor.submit(_evaluate, func, names, chunk) for chunk in chunks]
    results: list[Any] = []
    try:
        for future in futures:
            results.extend(future.result())
    except BaseException:
        for future in futures:
            future.cancel()
        raise
    return results


def save(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write a sweep's Dataset to a netCDF-3 file (xarray's scipy backend).

    Parameters
    ----------
    ds : xarray.Dataset
        A result of :func:`sweep` (or any Dataset that netCDF-3 can hold: real
        numbers, strings, booleans).  64-bit integers are stored, and read back, as
        32-bit ones (xarray refuses those that do not fit); complex outputs are
        refused (return their real and imaginary parts as two outputs).
    path : str or os.PathLike
        The file to write (overwritten).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    ValueError
        From xarray, for data that netCDF-3 cannot hold.

    Examples
    --------
    >>> import tempfile
    >>> ds = sweep(lambda x: x**2, {"x": [1.0, 2.0]}, SerialExecutor(), names="square")
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     back = load(save(ds, Path(tmp) / "squares.nc"))
    >>> back.identical(ds)
    True
    """
    path = Path(path)
    ds.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")
    return path


def load(path: str | os.PathLike) -> xr.Dataset:
    """Read a Dataset written by :func:`save`, into memory (the file is closed on return).

    Parameters
    ----------
    path : str or os.PathLike
        A netCDF-3 file.

    Returns
    -------
    xarray.Dataset
        The stored Dataset, with its coordinates and attributes.
    """
    return xr.load_dataset(Path(path), engine="scipy")
