"""Benchmark of the minimal surface (ttlib.atlas.minimal_surface), the speed target of issue #4.

Run: .venv/bin/python benchmarks/bench_atlas.py   (writes benchmarks/results_atlas.json)

1. Time of the minimal surface on a 512 x 512 (D, lambda) grid of the default top.
2. The same minima by a loop of scipy.optimize.minimize_scalar (bounded, xatol=1e-12) over a
   random subset of grid points, timed in the same run and extrapolated per point.
3. Accuracy: relative error of E_min against a 30-digit mpmath minimisation at sample points.
4. classify on 10^4 random triples in one call, against scalar calls.
"""
from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import mpmath
import numpy as np
import scipy
from scipy.optimize import minimize_scalar

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_atlas import _reference_minimum  # noqa: E402  (the test's 30-digit reference)

from ttlib import DEFAULT_TOP  # noqa: E402
from ttlib import atlas as A  # noqa: E402
from ttlib import separation as S  # noqa: E402
from ttlib.integrals import integrals  # noqa: E402


def main() -> None:
    top = DEFAULT_TOP
    D, lam = np.meshgrid(np.linspace(-2e-3, 2e-3, 512), np.linspace(-1e-3, 1e-3, 512))
    A.minimal_surface(top, 1e-4, 1e-4)          # warm the per-top caches
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        E, th = A.minimal_surface(top, D, lam)
        times.append(time.perf_counter() - t0)
    t_surface = float(np.median(times))

    rng = np.random.default_rng(4)
    idx = rng.choice(D.size, 2000, replace=False)
    t0 = time.perf_counter()
    E_loop = np.empty(idx.size)
    for j, i in enumerate(idx):
        d, l = D.flat[i], lam.flat[i]
        res = minimize_scalar(lambda x: S.V_theta(top, x, d, l), bounds=(1e-9, np.pi - 1e-9),
                              method="bounded", options={"xatol": 1e-12})
        E_loop[j] = res.fun
    t_loop_per_point = (time.perf_counter() - t0) / idx.size
    t_loop_full = t_loop_per_point * D.size
    loop_rel = (E_loop - E.flat[idx]) / E.flat[idx]

    sample = rng.choice(D.size, 25, replace=False)
    errs = []
    for i in sample:
        ref = _reference_minimum(top, D.flat[i], lam.flat[i])
        errs.append(abs(E.flat[i] - ref) / abs(ref))

    # 4. classify, vectorised over triples, against a loop of scalar calls
    y = np.stack([rng.uniform(0.1, 3.0, 10_000), rng.uniform(-22, 22, 10_000),
                  rng.uniform(-22, 22, 10_000), rng.uniform(-100, 100, 10_000)])
    Dc, lc, Ec = integrals(top, y[0], y[1], y[2], y[3])
    t0 = time.perf_counter()
    cls = A.classify(top, Dc, lc, Ec)
    t_classify = time.perf_counter() - t0
    t0 = time.perf_counter()
    for i in range(200):
        A.classify(top, Dc[i], lc[i], Ec[i])
    t_classify_loop = (time.perf_counter() - t0) / 200
    kinds = {k: int(np.sum(cls.kind == k)) for k in A.KINDS}

    out = {
        "machine": {"platform": platform.platform(), "nproc": os.cpu_count(), "python": platform.python_version(),
                    "numpy": np.__version__, "scipy": scipy.__version__, "mpmath": mpmath.__version__,
                    "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                                                 cwd=Path(__file__).parent).stdout.strip(),
                    "date": time.strftime("%Y-%m-%dT%H:%M:%S%z")},
        "grid": [512, 512],
        "minimal_surface_seconds_median_of_3": t_surface,
        "minimize_scalar_loop_seconds_per_point": t_loop_per_point,
        "minimize_scalar_loop_extrapolated_seconds": t_loop_full,
        "speedup": t_loop_full / t_surface,
        "minimize_scalar_minus_surface_relative": {"min": float(loop_rel.min()), "max": float(loop_rel.max())},
        "max_relative_error_vs_30_digit_reference": float(max(errs)),
        "reference_points": int(len(errs)),
        "classify_10000_triples_seconds": t_classify,
        "classify_scalar_call_seconds": t_classify_loop,
        "classify_kinds": kinds,
    }
    print(f"minimal surface 512x512: {t_surface:.3f} s (median of 3)")
    print(f"minimize_scalar loop: {t_loop_per_point * 1e3:.3f} ms per point -> {t_loop_full:.1f} s for 512x512")
    print(f"speed-up: {out['speedup']:.0f}x")
    print(f"minimize_scalar E - surface E (relative): {loop_rel.min():.2e} .. {loop_rel.max():.2e}"
          " (positive: minimize_scalar found a higher point, e.g. a local minimum)")
    print(f"max relative error against the 30-digit reference ({len(errs)} points): {max(errs):.2e}")
    print(f"classify: 10^4 triples in {t_classify:.2f} s ({t_classify / 1e4 * 1e6:.0f} us per triple); "
          f"one scalar call {t_classify_loop * 1e3:.1f} ms; kinds {kinds}")
    Path(__file__).with_name("results_atlas.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
