"""Benchmark of ttlib.separation: accuracy and cost of the nutation period by
quadrature, and the speed of the vectorised V and turning points.

Run from the repository root:

    .venv/bin/python benchmarks/bench_separation.py

It prints three tables and writes ``benchmarks/results_separation.json``
(next to this script).  It takes well under two minutes on a 2-core machine.

1. accuracy   ``nutation_period`` against the mean spacing of the minima of
              theta(t) (``axis_turning_times``, DOP853 at tolerance 1e-13) over
              >= 50 periods, for fixed initial states of ``DEFAULT_TOP``;
              target: relative difference <= 1e-10.
2. cost       wall time of one ``nutation_period`` call against the wall time
              of a simulation over a few (3.5) periods with
              ``axis_turning_times`` (median of repeats, ``time.perf_counter``).
3. vectorised ``separation.V`` and ``separation.turning_points`` on 10^5 (D, lam, E) triples
              from random physical states (theta0 = the states' theta); on
              1000 of them the turning points must bracket theta.

The states are fixed (not tuned to the results): a state whose quadrature
fails is reported as a failure, with its exact state, not dropped.
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import statistics
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import scipy

import ttlib
from ttlib import DEFAULT_TOP
from ttlib import separation
from ttlib.integrals import integrals
from ttlib.separation import V_theta
from ttlib.simulation import axis_turning_times

HERE = Path(__file__).resolve().parent
OUT = HERE / "results_separation.json"

TARGET_REL = 1e-10            # accuracy target of nutation_period
N_PERIODS_REF = 50            # the reference simulation covers >= 50 periods
FEW_PERIODS = 3.5             # the "cost" simulation: t_end = 3.5 T (2-3 spacings)
REPEAT_QUAD = 7               # repeats for the medians
REPEAT_SIM = 5
N_RANDOM = 100_000            # size of the vectorisation benchmark
N_CHECK = 1000                # states whose turning points are checked
SEED = 20261214

top = DEFAULT_TOP

# Euler states (theta, phi, psi, theta_dot, phi_dot, omega3) [rad, rad/s].
# All nutate between two latitudes away from the poles.  The "small amplitude"
# states were built once as follows (and are stored here as literals so that
# the benchmark does not depend on the code it measures): take the integrals
# D, lam of the state (theta_b, 0, 0, 0, phi_dot_b, omega3_b), find the
# minimum theta_m of V(cos theta, D, lam), and put the top at theta_m with
# E = E_min + V''(theta_m) a^2 / 2 (ttlib.separation.state_from_integrals),
# so that it nutates with amplitude ~a about theta_m:
#   omega3 > 0: (theta_b, phi_dot_b, omega3_b) = (1.2, 5, 80),   a = 1e-2, 1e-3, 1e-4
#   omega3 < 0: (theta_b, phi_dot_b, omega3_b) = (2.0, -10, -50), a = 1e-2, 1e-3, 1e-4
STATES = [
    ("large, theta 0.39..2.59", [1.6, 0.0, 0.0, 20.0, 0.0, 10.0]),
    ("large, w3 > 0", [2.0, 0.0, 0.0, 15.0, -5.0, 40.0]),
    ("medium, w3 < 0", [1.5, 0.0, 0.0, 8.0, 3.0, -30.0]),
    ("medium, w3 > 0", [2.5, 0.0, 0.0, 1.0, -20.0, 60.0]),
    ("medium, w3 < 0, high", [0.5, 0.0, 0.0, 5.0, 30.0, -60.0]),
    ("small-medium, w3 > 0", [0.8, 0.0, 0.0, 3.0, 10.0, 100.0]),
    ("small-medium, w3 < 0, low", [2.8, 0.0, 0.0, 2.0, 10.0, -100.0]),
    ("small a=1e-2, w3 > 0", [1.1316175222673803, 0.0, 0.0, 0.8802293334658656,
                              -1.4191648820004301, 81.18712691051606]),
    ("small a=1e-3, w3 > 0", [1.1316175222673803, 0.0, 0.0, 0.08802293334658656,
                              -1.4191648820004301, 81.18712691051606]),
    ("small a=1e-4, w3 > 0", [1.1316175222673803, 0.0, 0.0, 0.008802293334658656,
                              -1.4191648820004301, 81.18712691051606]),
    ("small a=1e-2, w3 < 0", [1.7757741271114034, 0.0, 0.0, 0.47760791675535985,
                              1.9614960289657, -52.16570242826058]),
    ("small a=1e-3, w3 < 0", [1.7757741271114034, 0.0, 0.0, 0.047760791675535985,
                              1.9614960289657, -52.16570242826058]),
    ("small a=1e-4, w3 < 0", [1.7757741271114034, 0.0, 0.0, 0.0047760791675535985,
                              1.9614960289657, -52.16570242826058]),
]


# ----------------------------------------------------------------------------- helpers
def median_time(fn, repeat):
    """Median wall time [s] of ``fn()`` over ``repeat`` calls, and its last result."""
    times = []
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def integrals_of(y):
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    return float(D), float(lam), float(E)


def quad_period(y):
    """nutation_period for the state y, with the warnings it raised; never raises."""
    D, lam, E = integrals_of(y)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            T = float(separation.nutation_period(top, D, lam, E, theta0=y[0]))
            err = None
        except Exception as exc:              # a failure is a result, not a crash
            T, err = float("nan"), f"{type(exc).__name__}: {exc}"
    msgs = sorted({f"{w.category.__name__}: {str(w.message).splitlines()[0]}" for w in caught})
    return T, err, msgs


def simulated_period(y, T_guess, n_periods):
    """Mean spacing of the minima of theta(t) over >= n_periods periods.

    T_guess sets the length of the simulation; if it is not a usable number
    (the quadrature failed), a 1 s probe simulation provides it.
    """
    if not (np.isfinite(T_guess) and T_guess > 0):
        probe = axis_turning_times(top, y, 1.0)
        if len(probe) < 2:
            raise RuntimeError(f"fewer than two minima of theta in 1 s for state {y}")
        T_guess = (probe[-1] - probe[0]) / (len(probe) - 1)
    ev = axis_turning_times(top, y, (n_periods + 1.5) * T_guess)
    return (ev[-1] - ev[0]) / (len(ev) - 1), len(ev) - 1


def git_commit():
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=HERE, capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "src"], cwd=HERE,
                               capture_output=True, text=True, check=True).stdout.strip()
        return rev + ("+dirty(src)" if dirty else "")
    except Exception:                          # not a git checkout
        return None


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or None


def machine_info():
    return {
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "cpu": cpu_model(),
        "nproc": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "ttlib": ttlib.__version__,
        "git_commit": git_commit(),
        "load_average_at_start": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
    }


def strict_json(x):
    """Replace non-finite floats by the strings "inf", "-inf", "nan" (strict JSON has none)."""
    if isinstance(x, dict):
        return {k: strict_json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [strict_json(v) for v in x]
    if isinstance(x, float) and not np.isfinite(x):
        return str(x)
    return x


def fmt(x, spec):
    return format(x, spec) if np.isfinite(x) else str(x)


# ----------------------------------------------------------------------------- 1. accuracy
def bench_accuracy():
    rows = []
    for name, y in STATES:
        y = np.array(y, dtype=float)
        D, lam, E = integrals_of(y)
        th1, th2 = (float(v) for v in separation.turning_points(top, D, lam, E, theta0=y[0]))
        T, err, msgs = quad_period(y)
        t0 = time.perf_counter()
        T_sim, n = simulated_period(y, T, N_PERIODS_REF)
        t_sim = time.perf_counter() - t0
        rel = abs(T - T_sim) / T_sim if np.isfinite(T) else float("inf")
        rows.append(dict(name=name, state=[float(v) for v in y], D=D, lam=lam, E=E,
                         theta1=th1, theta2=th2, amplitude=(th2 - th1) / 2,
                         T_quad=T, T_sim=float(T_sim), n_periods_sim=int(n), rel_diff=rel,
                         passed=bool(rel <= TARGET_REL), error=err, warnings=msgs,
                         sim_seconds=t_sim))
    print(f"\n1. Accuracy: nutation_period vs mean spacing of axis_turning_times over >= "
          f"{N_PERIODS_REF} periods (target rel <= {TARGET_REL:g})")
    print(f"{'state':28s} {'theta1':>8s} {'theta2':>8s} {'ampl':>8s} {'T_quad [s]':>18s} "
          f"{'T_sim [s]':>18s} {'n':>3s} {'rel diff':>9s}  ok")
    for r in rows:
        print(f"{r['name']:28s} {r['theta1']:8.5f} {r['theta2']:8.5f} {r['amplitude']:8.2e} "
              f"{fmt(r['T_quad'], '18.15f'):>18s} {r['T_sim']:18.15f} {r['n_periods_sim']:3d} "
              f"{fmt(r['rel_diff'], '9.2e'):>9s}  {'yes' if r['passed'] else 'NO'}")
    fails = [r for r in rows if not r["passed"]]
    for r in fails:
        print(f"  FAILED {r['name']}: y0 = {r['state']!r}; nutation_period -> {r['T_quad']!r} "
              f"({r['error'] or '; '.join(r['warnings']) or 'no warning'})")
    worst = max(rows, key=lambda r: r["rel_diff"])
    ok = [r for r in rows if r["passed"]]
    worst_ok = max(ok, key=lambda r: r["rel_diff"]) if ok else None
    summary = dict(target=TARGET_REL, n_states=len(rows), n_passed=len(ok),
                   worst_rel_diff=worst["rel_diff"], worst_state=worst["name"],
                   worst_rel_diff_among_passed=worst_ok["rel_diff"] if worst_ok else None,
                   failed_states=[dict(name=r["name"], state=r["state"], T_quad=r["T_quad"],
                                       T_sim=r["T_sim"], warnings=r["warnings"], error=r["error"])
                                  for r in fails])
    print(f"worst rel diff: {fmt(worst['rel_diff'], '.2e')} ({worst['name']}); "
          f"{len(ok)}/{len(rows)} states meet the target"
          + (f"; worst among those: {worst_ok['rel_diff']:.2e}" if worst_ok else ""))
    return dict(summary=summary, states=rows)


# ----------------------------------------------------------------------------- 2. cost
def bench_cost(acc_rows):
    # warm-up (imports, lru caches of the grid coefficients)
    y = np.array(STATES[0][1])
    quad_period(y)
    axis_turning_times(top, y, 0.1)
    rows = []
    for r in acc_rows:
        if not r["passed"]:
            continue                  # no meaningful comparison where the quadrature failed
        y = np.array(r["state"])
        D, lam, E = r["D"], r["lam"], r["E"]
        with warnings.catch_warnings():     # already recorded by bench_accuracy
            warnings.simplefilter("ignore")
            t_quad, T = median_time(lambda: separation.nutation_period(top, D, lam, E, theta0=y[0]), REPEAT_QUAD)
        t_end = FEW_PERIODS * T
        t_sim, ev = median_time(lambda: axis_turning_times(top, y, t_end), REPEAT_SIM)
        T_few = (ev[-1] - ev[0]) / (len(ev) - 1)
        rows.append(dict(name=r["name"], quad_seconds=t_quad, sim_seconds=t_sim,
                         sim_t_end_over_T=FEW_PERIODS, sim_spacings=len(ev) - 1,
                         # accuracy of the short simulation against the >= 50-period one
                         sim_rel_diff=abs(T_few - r["T_sim"]) / r["T_sim"],
                         quad_rel_diff=r["rel_diff"], ratio_sim_over_quad=t_sim / t_quad,
                         ref_sim_seconds=r["sim_seconds"], ref_sim_periods=r["n_periods_sim"]))
    print(f"\n2. Cost: one nutation_period call vs a simulation over {FEW_PERIODS} periods with "
          f"axis_turning_times (medians of {REPEAT_QUAD} / {REPEAT_SIM})")
    print("(rel err: against the >= 50-period simulation of benchmark 1)")
    print(f"{'state':28s} {'quad [ms]':>10s} {'sim [ms]':>10s} {'sim/quad':>9s} "
          f"{'quad rel err':>12s} {'sim rel err':>11s} {'50-period sim [s]':>18s}")
    for c in rows:
        print(f"{c['name']:28s} {1e3 * c['quad_seconds']:10.1f} {1e3 * c['sim_seconds']:10.1f} "
              f"{c['ratio_sim_over_quad']:9.2f} {c['quad_rel_diff']:12.1e} {c['sim_rel_diff']:11.1e} "
              f"{c['ref_sim_seconds']:18.2f}")
    ratios = [c["ratio_sim_over_quad"] for c in rows]
    summary = dict(median_quad_seconds=statistics.median(c["quad_seconds"] for c in rows),
                   median_sim_seconds=statistics.median(c["sim_seconds"] for c in rows),
                   median_ratio=statistics.median(ratios), min_ratio=min(ratios), max_ratio=max(ratios),
                   worst_sim_rel_diff=max(c["sim_rel_diff"] for c in rows))
    print(f"ratio sim/quad: median {summary['median_ratio']:.2f} (range {min(ratios):.2f} .. "
          f"{max(ratios):.2f}); the short simulations agree with the long ones to "
          f"<= {summary['worst_sim_rel_diff']:.1e}")
    return dict(summary=summary, states=rows)


# ----------------------------------------------------------------------------- 3. vectorisation
def bench_vectorised():
    rng = np.random.default_rng(SEED)
    w = np.sqrt(top.g / top.R)                       # ~22 rad/s
    theta = rng.uniform(0.1, 3.0, N_RANDOM)
    theta_dot = rng.uniform(-w, w, N_RANDOM)
    phi_dot = rng.uniform(-w, w, N_RANDOM)
    omega3 = rng.uniform(-100.0, 100.0, N_RANDOM)
    D, lam, E = integrals(top, theta, theta_dot, phi_dot, omega3)
    z = np.cos(theta)

    separation.V(top, z[:10], D[:10], lam[:10])                  # warm-up
    separation.turning_points(top, D[:10], lam[:10], E[:10], theta0=theta[:10])
    t_int, _ = median_time(lambda: integrals(top, theta, theta_dot, phi_dot, omega3), 5)
    t_V, Vz = median_time(lambda: separation.V(top, z, D, lam), 5)
    t_tp, (th1, th2) = median_time(lambda: separation.turning_points(top, D, lam, E, theta0=theta), 3)

    # V at the state's own z must not exceed E (E - V = g(z) theta_dot^2 >= 0)
    V_excess = float(np.max((Vz - E) / np.abs(E)))
    idx = rng.choice(N_RANDOM, N_CHECK, replace=False)
    t1, t2, th = th1[idx], th2[idx], theta[idx]
    n_bracket = int(np.sum((t1 <= th) & (th <= t2)))
    # the turning points are roots of E = V: residual relative to E (only those off the poles),
    # with V as a function of theta (V_theta, what turning_points solves; V(cos theta) loses
    # digits near the poles, where 1 - z^2 cancels)
    inner1, inner2 = t1 > 0, t2 < np.pi
    Ei, Di, li = E[idx], D[idx], lam[idx]
    res1 = np.abs(Ei[inner1] - V_theta(top, t1[inner1], Di[inner1], li[inner1])) / np.abs(Ei[inner1])
    res2 = np.abs(Ei[inner2] - V_theta(top, t2[inner2], Di[inner2], li[inner2])) / np.abs(Ei[inner2])
    out = dict(n=N_RANDOM, seed=SEED,
               sampling="theta ~ U(0.1, 3.0), theta_dot, phi_dot ~ U(-sqrt(g/R), sqrt(g/R)), "
                        "omega3 ~ U(-100, 100) rad/s",
               integrals_seconds=t_int, V_seconds=t_V, turning_points_seconds=t_tp,
               V_per_triple_seconds=t_V / N_RANDOM, turning_points_per_triple_seconds=t_tp / N_RANDOM,
               V_at_state_max_excess_over_E_rel=V_excess,
               check_n=N_CHECK, check_bracketed=n_bracket,
               check_max_residual_rel=float(max(res1.max(initial=0.0), res2.max(initial=0.0))),
               all_bracketed=int(np.sum((th1 <= theta) & (theta <= th2))),
               all_min_gap_to_turning_point=float(min(np.min(theta - th1), np.min(th2 - theta))),
               n_theta1_at_pole=int(np.sum(th1 == 0.0)), n_theta2_at_pole=int(np.sum(th2 == np.pi)))
    print(f"\n3. Vectorisation on {N_RANDOM} random (D, lam, E) triples (theta0 = the states' theta)")
    print(f"{'call':34s} {'wall [s]':>10s} {'per triple [us]':>16s}")
    print(f"{'integrals (for reference)':34s} {t_int:10.3f} {1e6 * t_int / N_RANDOM:16.3f}")
    print(f"{'separation.V(top, z, D, lam)':34s} {t_V:10.3f} {1e6 * t_V / N_RANDOM:16.3f}")
    print(f"{'separation.turning_points(top, D, lam, E, th)':34s} {t_tp:10.3f} {1e6 * t_tp / N_RANDOM:16.3f}")
    print(f"turning points bracket theta: {n_bracket}/{N_CHECK} checked "
          f"(all {N_RANDOM}: {out['all_bracketed']}); max |E - V_theta(theta_i)|/E = "
          f"{out['check_max_residual_rel']:.1e}; max (V(state) - E)/E = {V_excess:.1e}; "
          f"turning points at a pole: {out['n_theta1_at_pole']} + {out['n_theta2_at_pole']}")
    return out


def main():
    t_start = time.perf_counter()
    info = machine_info()
    print(f"ttlib separation benchmark — {info['date']}, {info['platform']}, {info['cpu']}, "
          f"nproc={info['nproc']}, python {info['python']}, numpy {info['numpy']}, "
          f"scipy {info['scipy']}, commit {info['git_commit']}")
    acc = bench_accuracy()
    cost = bench_cost(acc["states"])
    vec = bench_vectorised()
    total = time.perf_counter() - t_start
    print(f"\ntotal run time: {total:.1f} s")
    result = dict(benchmark="ttlib.separation", script="benchmarks/bench_separation.py",
                  machine=info, top=dict(m=top.m, R=top.R, alpha=top.alpha, I1=top.I1, I3=top.I3, g=top.g),
                  accuracy=acc, cost=cost, vectorised=vec, total_seconds=total)
    OUT.write_text(json.dumps(strict_json(result), indent=2, allow_nan=False) + "\n")
    print(f"wrote {OUT.relative_to(HERE.parent) if OUT.is_relative_to(HERE.parent) else OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
