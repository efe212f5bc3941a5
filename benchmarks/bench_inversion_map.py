"""Benchmark of ttlib.inversion_map: a 64 x 64 outcome map of the default top, against solve_ivp.

Run from the repository root:

    .venv/bin/python benchmarks/bench_inversion_map.py

It writes ``benchmarks/results_inversion_map.json`` (next to this script).

1. batch     ``inversion_map`` over omega3 in linspace(20, 200, 64) rad/s and mu in
             geomspace(0.05, 2, 64) s/m (viscous law, theta0 = 0.1, window 8 s, the module's
             default tolerances rtol = 1e-8, atol = 1e-10), one call, wall time; target <= 60 s.
2. solve_ivp the same runs one by one with ``scipy.integrate.solve_ivp`` (DOP853, the same
             tolerances, the same kernel ``ttlib.sliding.sliding_kernel``, terminal events at
             theta = pi - 0.1, g_n = 0 and the Painleve margin, so that each run stops where the
             batch stops it) on N_SUB random grid points; the mean time per run times 4096 is the
             extrapolated time of the map.  The outcomes and crossing times of those points are
             compared with the batch's.
3. library   ``ttlib.sliding.simulate_sliding`` with its defaults (rtol = atol = 1e-13, the whole
             trajectory sampled every 1 ms over the window) on the first N_LIB of those points: the
             cost of a map made of the library's single runs as they are.

Wall times (``time.perf_counter``) on a shared machine vary from run to run; the load average at the
start and the end is recorded.
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import scipy
from scipy.integrate import solve_ivp

import ttlib
from ttlib import DEFAULT_TOP
from ttlib.inversion_map import INVERTED_THETA, OUTCOMES, inversion_map
from ttlib.kinematics import euler_to_vector
from ttlib.sliding import SINGULAR_MARGIN, simulate_sliding, sliding_kernel

HERE = Path(__file__).resolve().parent
OUT = HERE / "results_inversion_map.json"

N = 64
OMEGA3 = np.linspace(20.0, 200.0, N)        # rad/s
MU = np.geomspace(0.05, 2.0, N)             # s/m (viscous law)
T_END = 8.0                                 # s
THETA0 = 0.1                                # rad
RTOL, ATOL = 1e-8, 1e-10                    # the module's defaults
N_SUB = 16                                  # solve_ivp runs timed
N_LIB = 3                                   # simulate_sliding runs timed
SEED = 20261215
TARGET_S = 60.0

top = DEFAULT_TOP


def machine() -> dict:
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=HERE, capture_output=True,
                                text=True).stdout.strip()
    except OSError:
        commit = ""
    cpu = ""
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
            "platform": platform.platform(), "cpu": cpu, "nproc": os.cpu_count(),
            "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
            "ttlib": ttlib.__version__, "git_commit": commit}


def one_run_solve_ivp(omega3: float, mu: float) -> dict:
    """One run of the map with solve_ivp: the same start, kernel, tolerances and stopping rules as the batch."""
    y = euler_to_vector([THETA0, 0.0, 0.0, 0.0, 0.0, omega3])
    a = top.R * (top.alpha * y[3:] - np.array([0.0, 0.0, 1.0]))
    x0 = np.concatenate([y, np.zeros(5), -np.cross(y[:3], a)[:2]])
    f = sliding_kernel(top, mu)

    def half(_t, x):
        return x[5]

    def inverted(_t, x):
        return x[5] - np.cos(INVERTED_THETA)
    inverted.terminal = True

    def lift(_t, x):
        return f(x)[1]
    lift.terminal = True

    def singular(_t, x):
        return f(x)[2] - SINGULAR_MARGIN
    singular.terminal = True
    for ev in (half, inverted, lift, singular):
        ev.direction = -1
    sol = solve_ivp(lambda _t, x: f(x)[0], (0.0, T_END), x0, method="DOP853", rtol=RTOL, atol=ATOL,
                    events=[half, inverted, lift, singular])
    te = sol.t_events
    outcome = ("inverted" if te[1].size else "lift-off" if te[2].size else "singular" if te[3].size
               else "not inverted")
    return {"outcome": outcome, "t_half": float(te[0][0]) if te[0].size else None,
            "t_inverted": float(te[1][0]) if te[1].size else None, "nfev": int(sol.nfev)}


def main() -> None:
    info = machine()
    info["load_average_at_start"] = list(os.getloadavg())
    print(f"machine: {info['cpu']}, nproc {info['nproc']}, load {info['load_average_at_start']}")

    t0 = time.perf_counter()
    grid = inversion_map(top, OMEGA3, MU, t_end=T_END, theta0=THETA0, rtol=RTOL, atol=ATOL)
    t_batch = time.perf_counter() - t0
    counts = {name: int(np.sum(grid.outcome == k)) for k, name in enumerate(OUTCOMES)}
    print(f"batch {N} x {N}: {t_batch:.1f} s  outcomes {counts}  steps: max {grid.n_steps.max()}, "
          f"mean {grid.n_steps.mean():.0f}")

    rng = np.random.default_rng(SEED)
    picks = rng.choice(N * N, size=N_SUB, replace=False)
    rows = []
    t_sub = 0.0
    for p in picks:
        i, j = divmod(int(p), N)
        t1 = time.perf_counter()
        ref = one_run_solve_ivp(OMEGA3[i], MU[j])
        dt = time.perf_counter() - t1
        t_sub += dt
        got = {"outcome": OUTCOMES[grid.outcome[i, j]], "t_half": grid.t_half[i, j],
               "t_inverted": grid.t_inverted[i, j]}
        diffs = [abs(got[k] - ref[k]) for k in ("t_half", "t_inverted") if ref[k] is not None and np.isfinite(got[k])]
        same_missing = all((ref[k] is None) == (not np.isfinite(got[k])) for k in ("t_half", "t_inverted"))
        rows.append({"omega3": float(OMEGA3[i]), "mu": float(MU[j]), "seconds": dt, "solve_ivp": ref,
                     "batch_outcome": got["outcome"], "same_outcome": got["outcome"] == ref["outcome"],
                     "same_crossings_reached": bool(same_missing),
                     "max_time_difference_s": max(diffs) if diffs else None})
        print(f"  omega3 {OMEGA3[i]:7.2f}  mu {MU[j]:.4f}  {dt:5.2f} s  {ref['outcome']:12s} batch {got['outcome']}")
    per_run = t_sub / N_SUB
    t_extrapolated = per_run * N * N
    agree = sum(r["same_outcome"] and r["same_crossings_reached"] for r in rows)
    tdiffs = [r["max_time_difference_s"] for r in rows if r["max_time_difference_s"] is not None]
    t_lib = 0.0
    for p in picks[:N_LIB]:
        i, j = divmod(int(p), N)
        t1 = time.perf_counter()
        simulate_sliding(top, [THETA0, 0, 0, 0, 0, OMEGA3[i]], np.arange(0.0, T_END + 5e-4, 1e-3), MU[j])
        t_lib += time.perf_counter() - t1
    lib_per_run = t_lib / N_LIB
    print(f"simulate_sliding (defaults, whole trajectory): {lib_per_run:.2f} s per run, "
          f"{lib_per_run * N * N / 3600:.1f} h for the map (extrapolated)")
    info["load_average_at_end"] = list(os.getloadavg())
    summary = {
        "batch_seconds": t_batch, "target_seconds": TARGET_S, "meets_target": bool(t_batch <= TARGET_S),
        "solve_ivp_seconds_per_run": per_run, "solve_ivp_runs_timed": N_SUB,
        "solve_ivp_extrapolated_seconds": t_extrapolated, "speed_up": t_extrapolated / t_batch,
        "simulate_sliding_seconds_per_run": lib_per_run, "simulate_sliding_runs_timed": N_LIB,
        "simulate_sliding_extrapolated_seconds": lib_per_run * N * N,
        "outcome_counts": counts, "batch_steps_max": int(grid.n_steps.max()),
        "batch_steps_mean": float(grid.n_steps.mean()),
        "subsample_agreeing": f"{agree} of {N_SUB}",
        "subsample_max_time_difference_s": max(tdiffs) if tdiffs else None,
    }
    print(f"solve_ivp: {per_run:.2f} s per run, {t_extrapolated:.0f} s for the map (extrapolated); "
          f"speed-up {summary['speed_up']:.0f}x; {agree}/{N_SUB} agree, largest time difference "
          f"{summary['subsample_max_time_difference_s']}")
    result = {"benchmark": "ttlib.inversion_map", "script": "benchmarks/bench_inversion_map.py",
              "machine": info, "top": {k: getattr(top, k) for k in ("m", "R", "alpha", "I1", "I3", "g")},
              "grid": {"omega3": [OMEGA3[0], OMEGA3[-1], N, "linspace"], "mu": [MU[0], MU[-1], N, "geomspace"],
                       "friction": "viscous", "t_end": T_END, "theta0": THETA0, "rtol": RTOL, "atol": ATOL},
              "summary": summary, "subsample": rows}
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {OUT.relative_to(HERE.parent)}")


if __name__ == "__main__":
    sys.exit(main())
