"""ttlib.sweep: the same sweep on a plain loop, in-process, on a process pool and on a dask cluster."""
import contextlib
import functools
import logging
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import cloudpickle
import numpy as np
import psutil
import pytest
import xarray as xr

import ttlib
from ttlib import DEFAULT_TOP, TippeTop
from ttlib.integrals import integrals
from ttlib.separation import nutation_period
from ttlib.stability import vertical_spin_threshold
from ttlib.sweep import SerialExecutor, load, process_pool, save, sweep

# dask workers are fresh processes that may not find this test file on their path: ship its
# functions by value
cloudpickle.register_pickle_by_value(sys.modules[__name__])

GRID = {"x": np.array([0.5, 1.0, 2.0]), "y": np.array([-1.0, 0.0, 3.0, 4.0])}


def closed_form(x, y):
    """Named scalars and an array: a closed-form function of the grid point."""
    return {"r": math.hypot(x, y), "atan": math.atan2(y, x), "powers": x ** np.arange(3) + y}


def threshold_of(alpha, gamma):
    """The critical spin of the inverted vertical spin of a top of the default mass, radius and I3."""
    top = TippeTop(m=DEFAULT_TOP.m, R=DEFAULT_TOP.R, alpha=alpha, I1=gamma * DEFAULT_TOP.I3, I3=DEFAULT_TOP.I3)
    return vertical_spin_threshold(top, pole=-1)


def omega_c(alpha, gamma):
    """The same threshold written out: 2 sqrt(m g R alpha (I1 + m R^2 (1+alpha)^2)) / (I3 + m R^2 (1+alpha))."""
    m, R, g, I3 = DEFAULT_TOP.m, DEFAULT_TOP.R, DEFAULT_TOP.g, DEFAULT_TOP.I3
    I1 = gamma * I3
    return 2 * math.sqrt(m * g * R * alpha * (I1 + m * R**2 * (1 + alpha) ** 2)) / (I3 + m * R**2 * (1 + alpha))


TOPS = {"alpha": np.array([0.1, 0.3, 0.5]), "gamma": np.array([0.8, 0.94, 1.2])}
# three nutating motions of the default top given by their integrals (D, lam, E), as explicit points,
# from Euler states (theta, theta_dot, phi_dot, omega3), the rates in units of sqrt(g/R)
_W = math.sqrt(DEFAULT_TOP.g / DEFAULT_TOP.R)
_DLE = np.array([integrals(DEFAULT_TOP, th, a * _W, b * _W, c * _W)
                 for th, a, b, c in [(1.0, 0.5, 1.0, 5.0), (1.5, 1.0, -0.5, 3.0), (0.6, 0.0, 2.0, -4.0)]], float)
POINTS = {"D": _DLE[:, 0], "lam": _DLE[:, 1], "E": _DLE[:, 2]}


def loop(func, grid):
    """The serial reference, written without ttlib.sweep: one call per point, in C order."""
    names = list(grid)
    shape = tuple(len(grid[n]) for n in names)
    out = {}
    for idx in np.ndindex(*shape):
        res = func(**{n: grid[n][i].item() for n, i in zip(names, idx)})
        for k, v in (res.items() if isinstance(res, dict) else [("value", res)]):
            out.setdefault(k, np.empty(shape + np.shape(v)))[idx] = v
    return out


def listening(proc):
    """The (host, port) pairs on which a process listens."""
    return {c.laddr[:2] for c in proc.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN}


@contextlib.contextmanager
def dask_executor():
    """A dask cluster of two worker processes on the loopback interface, as an Executor; on exit, that
    no worker process survives.  Used by one test only, so that the cluster starts once whichever
    xdist worker runs it."""
    from distributed import Client, LocalCluster     # here: the processes that import this file need not

    # the scheduler's HTTP server (no dashboard: bokeh is not installed) on a free loopback port, not 8787
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0",
                      host="127.0.0.1", scheduler_port=0, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        workers = [psutil.Process(pid) for pid in client.run(os.getpid).values()]
        assert len(workers) == 2 and os.getpid() not in {w.pid for w in workers}
        hosts = {h for p in [psutil.Process(), *workers] for h, _ in listening(p)}
        assert hosts == {"127.0.0.1"}, hosts
        yield client.get_executor()
    gone, alive = psutil.wait_procs(workers, timeout=10)
    assert alive == [], f"worker processes left running: {alive}"


@pytest.fixture(scope="module")
def executors():
    """The local executors: in-process, two processes, two threads."""
    with process_pool(2) as processes, ThreadPoolExecutor(max_workers=2) as threads:
        yield {"serial": SerialExecutor(), "processes": processes, "threads": threads}


def test_the_same_sweeps_on_a_dask_cluster_equal_the_loop_and_the_local_executors(executors, tmp_path):
    nutation = functools.partial(nutation_period, DEFAULT_TOP)
    cases = [(closed_form, GRID, {}), (threshold_of, TOPS, {"names": "omega_c", "chunksize": 2}),
             (nutation, POINTS, {"product": False, "names": "T"})]
    with dask_executor() as dask:
        on_dask = [sweep(f, grid, dask, **kw) for f, grid, kw in cases]
        with pytest.raises(ZeroDivisionError, match="no motion here") as info:
            sweep(fails_at_two, GRID, dask, chunksize=5)
    assert "raised by test_sweep.fails_at_two at the grid point x=2.0, y=3.0" in info.value.__notes__
    for ds, (f, grid, kw) in zip(on_dask, cases):
        for name, ex in executors.items():
            local = sweep(f, grid, ex, **kw)
            if f is nutation:
                # the period's quadrature uses BLAS, which dask's workers run on one thread
                # (distributed's default OPENBLAS_NUM_THREADS=1) and the local pools on all:
                # equal to rounding, not to the bit
                xr.testing.assert_allclose(ds, local, rtol=1e-12, atol=0.0)
                assert ds.attrs == local.attrs
            else:
                xr.testing.assert_identical(ds, local)
    closed, thresholds, periods = on_dask
    ref = loop(closed_form, GRID)
    for k in ("r", "atan", "powers"):
        np.testing.assert_array_equal(closed[k].values, ref[k])
    assert closed["r"].sel(x=2.0, y=3.0).item() == math.hypot(2.0, 3.0)
    np.testing.assert_array_equal(thresholds["omega_c"].values, loop(threshold_of, TOPS)["value"])
    T = [nutation_period(DEFAULT_TOP, *p) for p in zip(POINTS["D"].tolist(), POINTS["lam"].tolist(),
                                                       POINTS["E"].tolist())]
    np.testing.assert_array_equal(periods["T"].values, T)
    xr.testing.assert_identical(load(save(closed, tmp_path / "dask.nc")), closed)


@pytest.mark.parametrize("where", ["serial", "processes", "threads"])
def test_a_closed_form_sweep_equals_the_loop(executors, where):
    ds = sweep(closed_form, GRID, executors[where])
    ref = loop(closed_form, GRID)
    assert list(ds.sizes) == ["x", "y", "powers_dim_0"]
    assert ds["r"].dims == ("x", "y") and ds["powers"].dims == ("x", "y", "powers_dim_0")
    np.testing.assert_array_equal(ds["x"].values, GRID["x"])
    np.testing.assert_array_equal(ds["y"].values, GRID["y"])
    for k in ("r", "atan", "powers"):
        np.testing.assert_array_equal(ds[k].values, ref[k], err_msg=k)
    np.testing.assert_array_equal(ds["powers"].sel(powers_dim_0=0).values, np.broadcast_to(1.0 + GRID["y"], (3, 4)))
    assert ds.attrs["sweep_function"] == "test_sweep.closed_form"
    assert ds.attrs["ttlib_version"] == ttlib.__version__
    assert ds.attrs["sweep_product"] == 1


@pytest.mark.parametrize("where", ["serial", "processes"])
def test_the_vertical_spin_threshold_over_tops_equals_its_formula(executors, where):
    ref = np.array([[omega_c(a, g) for g in TOPS["gamma"]] for a in TOPS["alpha"]])
    ds = sweep(threshold_of, TOPS, executors[where], names="omega_c", chunksize=2)
    assert ds["omega_c"].dims == ("alpha", "gamma")
    np.testing.assert_allclose(ds["omega_c"].values, ref, rtol=1e-13)


@pytest.mark.parametrize("where", ["serial", "processes"])
def test_nutation_periods_at_explicit_points_equal_the_loop(executors, where):
    func = functools.partial(nutation_period, DEFAULT_TOP)
    ref = np.array([nutation_period(DEFAULT_TOP, *p) for p in zip(*(POINTS[k].tolist() for k in "D lam E".split()))])
    assert np.all(np.isfinite(ref) & (ref > 0))
    ds = sweep(func, POINTS, executors[where], product=False, names="T")
    assert ds["T"].dims == ("point",)
    for k in POINTS:
        assert ds[k].dims == ("point",)
        np.testing.assert_array_equal(ds[k].values, POINTS[k])
    np.testing.assert_array_equal(ds["T"].values, ref)
    assert ds.attrs["sweep_function"].startswith("functools.partial(ttlib.separation.periods.nutation_period, ")
    assert ds.attrs["sweep_product"] == 0


def where(x):
    return {"pid": os.getpid(), "parent": os.getppid()}


def test_the_default_executor_runs_in_processes_that_are_not_forked_from_this_one():
    ds = sweep(where, {"x": np.arange(8.0)})
    assert os.getpid() not in set(ds["pid"].values.tolist())
    # forkserver: the workers' parent is the fork server, not this (multi-threaded) process
    assert os.getpid() not in set(ds["parent"].values.tolist())


def test_chunks_of_any_size_give_the_same_dataset():
    with ThreadPoolExecutor(2) as ex:
        dss = [sweep(closed_form, GRID, ex, chunksize=c) for c in (1, 5, 12, 100)]
    for ds in dss[1:]:
        xr.testing.assert_identical(ds, dss[0])


def pair(x, y):
    return x - y, x * y


def test_a_tuple_result_gives_one_variable_per_output():
    ds = sweep(pair, GRID, SerialExecutor())
    assert list(ds.data_vars) == ["pair_0", "pair_1"]
    ds = sweep(pair, GRID, SerialExecutor(), names=["difference", "product"])
    np.testing.assert_array_equal(ds["product"].values, np.outer(GRID["x"], GRID["y"]))
    np.testing.assert_array_equal(ds["difference"].values, GRID["x"][:, None] - GRID["y"][None, :])


def test_the_netcdf_round_trip_is_identical(tmp_path, executors):
    ds = sweep(closed_form, GRID, executors["processes"], output_dims={"powers": ["k"]},
               attrs={"note": "round trip"})
    back = load(save(ds, tmp_path / "sweep.nc"))
    xr.testing.assert_identical(back, ds)
    assert back.attrs["note"] == "round trip" and back["powers"].dims == ("x", "y", "k")


def label(law, mu):
    return {"f": mu * (2.0 if law == "coulomb" else 1.0), "ok": mu > 0.15}


def test_string_coordinates_and_booleans_survive_the_round_trip(tmp_path):
    ds = sweep(label, {"law": ["viscous", "coulomb"], "mu": [0.1, 0.2]}, SerialExecutor())
    assert ds["ok"].dtype == bool
    back = load(save(ds, tmp_path / "laws.nc"))
    xr.testing.assert_identical(back, ds)
    assert back["f"].sel(law="coulomb", mu=0.2).item() == 0.4


# --- errors -------------------------------------------------------------------------------

@pytest.mark.parametrize("grid, match", [
    ({}, "grid must name at least one parameter"),
    ({"x": []}, r"grid\['x'\] is empty"),
    ({"x": [[1.0, 2.0], [3.0, 4.0]]}, r"grid\['x'\] must be 1-D, got shape \(2, 2\)"),
    ({"x": 1.0}, r"grid\['x'\] must be 1-D, got shape \(\)"),
    ([("x", [1.0]), ("x", [2.0])], "duplicate name 'x'"),
    ({"x": [1.0, 2.0, 1.0]}, r"grid\['x'\] has duplicate values"),
    ({"": [1.0]}, "non-empty strings"),
    ([("x", [1.0], 3)], "sequence of \\(name, values\\) pairs"),
])
def test_a_bad_grid_is_refused(grid, match):
    with pytest.raises(ValueError, match=match):
        sweep(closed_form, grid, SerialExecutor())


def test_explicit_points_of_unequal_length_are_refused():
    with pytest.raises(ValueError, match="equal length: x has 2, y has 3"):
        sweep(closed_form, {"x": [1.0, 2.0], "y": [1.0, 2.0, 3.0]}, SerialExecutor(), product=False)
    with pytest.raises(ValueError, match="'point' is the dimension of explicit points"):
        sweep(where, {"point": [1.0]}, SerialExecutor(), product=False)


def ragged(x, y):
    return {"v": np.zeros(2 if x < 1.5 else 3)}


def test_a_result_of_inconsistent_shape_names_the_grid_point():
    with pytest.raises(ValueError, match=r"'v' of shape \(3,\)\) at the grid point x=2\.0, y=-1\.0, "
                                         r"but .*'v' of shape \(2,\)\) at the first point x=0\.5, y=-1\.0"):
        sweep(ragged, GRID, SerialExecutor())


def sometimes_a_dict(x, y):
    return {"r": x} if y < 3 else x


def test_a_result_of_another_structure_names_the_grid_point():
    with pytest.raises(ValueError, match="a single result .* at the grid point x=0.5, y=3.0"):
        sweep(sometimes_a_dict, GRID, SerialExecutor())


def named_like_the_grid(x, y):
    return {"x": x}


@pytest.mark.parametrize("kwargs, func, match", [
    ({}, named_like_the_grid, r"output names \['x'\] duplicate grid names"),
    ({"names": ["a", "a"]}, pair, "duplicate names"),
    ({"names": ["a"]}, pair, "one name for each of the 2 outputs"),
    ({"names": "a"}, closed_form, "names is for a function that returns a scalar"),
    ({"output_dims": {"powers": ["x"]}}, closed_form, r"output 'powers' duplicate names: \['x'\]"),
    ({"output_dims": {"powers": ["k", "l"]}}, closed_form, r"output_dims\['powers'\] must name 1 dimensions"),
    ({"output_dims": {"nope": ["k"]}}, closed_form, r"does not return: \['nope'\]"),
    ({"chunksize": 0}, closed_form, "chunksize must be a positive integer, got 0"),
])
def test_bad_names_and_options_are_refused(kwargs, func, match):
    with pytest.raises(ValueError, match=match):
        sweep(func, GRID, SerialExecutor(), **kwargs)


def test_a_process_pool_of_a_bad_size_is_refused():
    for bad in (0, 1.5, True):
        with pytest.raises(ValueError, match="max_workers must be a positive integer"):
            process_pool(bad)


def test_an_object_that_is_no_executor_is_refused():
    with pytest.raises(ValueError, match="executor must be a concurrent.futures.Executor"):
        sweep(closed_form, GRID, executor=object())


def text(x):
    return "a"


def nothing(x):
    return {}


def test_a_non_numeric_or_empty_result_is_refused():
    with pytest.raises(ValueError, match="output 'text' must be numbers"):
        sweep(text, {"x": [1.0]}, SerialExecutor())
    with pytest.raises(ValueError, match=r"no output \(an empty dict\) at the first grid point x=1.0"):
        sweep(nothing, {"x": [1.0]}, SerialExecutor())


def fails_at_two(x, y):
    if x == 2.0 and y == 3.0:
        raise ZeroDivisionError("no motion here")
    return x


@pytest.mark.parametrize("where", ["serial", "processes", "threads"])
def test_an_exception_of_func_propagates_with_its_grid_point(executors, where):
    with pytest.raises(ZeroDivisionError, match="no motion here") as info:
        sweep(fails_at_two, GRID, executors[where])
    assert any("at the grid point x=2.0, y=3.0" in note for note in getattr(info.value, "__notes__", []))


def test_a_real_function_out_of_its_domain_names_the_point():
    func = functools.partial(nutation_period, DEFAULT_TOP)
    with pytest.raises(ValueError, match="at the grid point D=0.0005, lam=0.0001, E=-1.0"):
        sweep(func, {"D": [5e-4], "lam": [1e-4], "E": [-1.0]}, SerialExecutor())
