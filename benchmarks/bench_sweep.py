"""Benchmark of ttlib.sweep: what chunking saves on small tasks, and the speed-up on real ones.

Run: .venv/bin/python benchmarks/bench_sweep.py   (writes benchmarks/results_sweep.json; about a minute)

1. Small tasks: a closed form (a few microseconds a point) over a 200 x 100 grid, in the calling
   process (SerialExecutor) and on a process pool of every core, with the default chunks (4 per
   core) and with one point per task (chunksize=1).
2. Real tasks: the nutation period of the default top (ttlib.separation.nutation_period, a
   quadrature) at 64 explicit (D, lambda, E) points, serially and on the default pool.
Each on a pool already started (its start-up is timed apart), best of 3 wall times.
"""
from __future__ import annotations

import functools
import json
import math
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np
import xarray as xr

from ttlib import DEFAULT_TOP
from ttlib.integrals import integrals
from ttlib.separation import nutation_period
from ttlib.sweep import SerialExecutor, process_pool, sweep


def closed_form(x: float, y: float) -> dict:
    return {"r": math.hypot(x, y), "atan": math.atan2(y, x)}


def best_of(n: int, f):
    times, out = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main() -> None:
    cores = len(os.sched_getaffinity(0))
    grid = {"x": np.linspace(0.1, 2.0, 200), "y": np.linspace(-1.0, 1.0, 100)}
    w = math.sqrt(DEFAULT_TOP.g / DEFAULT_TOP.R)
    rng = np.random.default_rng(20261215)
    states = [(rng.uniform(0.4, 2.2), rng.uniform(-1, 1) * w, rng.uniform(0.5, 2) * w, rng.uniform(3, 8) * w)
              for _ in range(64)]
    DLE = np.array([integrals(DEFAULT_TOP, *s) for s in states], float)
    points = {"D": DLE[:, 0], "lam": DLE[:, 1], "E": DLE[:, 2]}
    period = functools.partial(nutation_period, DEFAULT_TOP)

    t0 = time.perf_counter()
    with process_pool() as pool:
        # start every process and import this script in each
        sweep(closed_form, {"x": np.arange(1.0, 4 * cores + 1), "y": [1.0]}, pool, chunksize=1)
        t_start = time.perf_counter() - t0
        t_small_serial, ref = best_of(3, lambda: sweep(closed_form, grid, SerialExecutor()))
        t_small_chunked, ds1 = best_of(3, lambda: sweep(closed_form, grid, pool,
                                                         chunksize=math.ceil(20000 / (4 * cores))))
        t_small_single, ds2 = best_of(1, lambda: sweep(closed_form, grid, pool, chunksize=1))
        t_real_serial, ref_T = best_of(3, lambda: sweep(period, points, SerialExecutor(), product=False))
        t_real_pool, ds_T = best_of(3, lambda: sweep(period, points, pool, product=False,
                                                     chunksize=math.ceil(64 / (4 * cores))))
    for ds in (ds1, ds2):
        xr.testing.assert_identical(ds, ref)
    xr.testing.assert_identical(ds_T, ref_T)

    out = {
        "machine": {"platform": platform.platform(), "cores": cores, "python": platform.python_version(),
                    "load_average_at_start": os.getloadavg(),
                    "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                                                 cwd=Path(__file__).parent).stdout.strip(),
                    "date": time.strftime("%Y-%m-%dT%H:%M:%S%z")},
        "pool_start_seconds": t_start,
        "small_tasks_points": 20000,
        "small_tasks_serial_seconds": t_small_serial,
        "small_tasks_pool_default_chunks_seconds": t_small_chunked,
        "small_tasks_pool_one_point_per_task_seconds": t_small_single,
        "real_tasks_points": 64,
        "real_tasks_serial_seconds": t_real_serial,
        "real_tasks_pool_seconds": t_real_pool,
        "real_tasks_speedup": t_real_serial / t_real_pool,
    }
    print(f"pool of {cores} processes started in {t_start:.2f} s")
    print(f"20000 small tasks: serial {t_small_serial:.2f} s, pool with 4 chunks per core {t_small_chunked:.2f} s, "
          f"pool with one point per task {t_small_single:.2f} s")
    print(f"64 nutation periods: serial {t_real_serial:.2f} s, pool {t_real_pool:.2f} s "
          f"(speed-up {out['real_tasks_speedup']:.2f} on {cores} cores)")
    Path(__file__).with_name("results_sweep.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
