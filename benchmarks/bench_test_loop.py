"""Benchmark of the test loop (issue 13): each stage of the test command against one sequential
pass over the notebooks, measured in the same run.

Run: .venv/bin/python benchmarks/bench_test_loop.py [--fresh-clone [--cold-uv-cache]]
     (writes benchmarks/results_test_loop.json; takes 5-10 minutes)

1. One sequential pass: every notebook under book/ executed once, one after the other, at full
   speed (``jupyter nbconvert --execute`` into a temporary folder), as a reader would.
2. The test command ``bash scripts/run-tests.sh`` on this checkout after set-up (.venv present):
   the stage times of its summary, the wall time and the CPU time of all its processes.
   Target: at most 2x the sequential pass.
3. With ``--fresh-clone``: ``git clone`` of HEAD into a temporary folder and the same command
   there, set-up from nothing included.  Target: under 3.5 minutes on the 2-core machine.
   With ``--cold-uv-cache`` as well, uv's cache is an empty folder (``UV_CACHE_DIR``), as on a
   machine that never installed these packages with uv.

The test command runs its stages after set-up side by side; the stage times of its summary
overlap, so the time after set-up is the command's wall time less its set-up.
The load average is recorded before and after each phase, and sampled every 5 s during it
(mean and maximum of the 1-minute average): the machine may be shared.
"""
from __future__ import annotations

import glob
import json
import os
import platform
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results_test_loop.json"


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class LoadSampler:
    """Samples the 1-minute load average every ``every`` seconds while in a ``with`` block."""

    def __init__(self, every: float = 5.0):
        self.every, self.samples, self._stop = every, [], threading.Event()

    def _run(self) -> None:
        while not self._stop.wait(self.every):
            self.samples.append(os.getloadavg()[0])

    def __enter__(self) -> "LoadSampler":
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()

    def summary(self) -> dict:
        s = self.samples or [os.getloadavg()[0]]
        return {"loadavg_1min_mean": round(sum(s) / len(s), 2), "loadavg_1min_max": round(max(s), 2)}


def timed(cmd: list[str], cwd: Path, log: Path | None = None, env: dict | None = None) -> dict:
    """Run ``cmd``; wall and CPU seconds (all descendants), exit code, load average before/after/during."""
    load0, cpu0, t0 = os.getloadavg(), _children_cpu(), time.perf_counter()
    with open(log or os.devnull, "w") as f, LoadSampler() as load:
        rc = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env).returncode
    return {"cmd": " ".join(cmd), "returncode": rc, "wall_s": round(time.perf_counter() - t0, 1),
            "cpu_s": round(_children_cpu() - cpu0, 1), "loadavg_before": [round(x, 2) for x in load0],
            "loadavg_after": [round(x, 2) for x in os.getloadavg()], **load.summary()}


def sequential_pass(root: Path) -> dict:
    notebooks = sorted(glob.glob(str(root / "book" / "**" / "*.ipynb"), recursive=True))
    out = Path(tempfile.mkdtemp(prefix="bench-seq-"))
    per = {}
    load0, cpu0, t0 = os.getloadavg(), _children_cpu(), time.perf_counter()
    with LoadSampler() as load:
        for nb in notebooks:
            t = time.perf_counter()
            subprocess.run([str(root / ".venv" / "bin" / "jupyter"), "nbconvert", "--to", "notebook", "--execute",
                            "--ExecutePreprocessor.timeout=600", "--output-dir", str(out), nb],
                           cwd=Path(nb).parent, check=True, capture_output=True)
            per[os.path.relpath(nb, root)] = round(time.perf_counter() - t, 1)
    res = {"wall_s": round(time.perf_counter() - t0, 1), "cpu_s": round(_children_cpu() - cpu0, 1),
           "per_notebook_s": per, "loadavg_before": [round(x, 2) for x in load0],
           "loadavg_after": [round(x, 2) for x in os.getloadavg()], **load.summary()}
    shutil.rmtree(out, ignore_errors=True)
    return res


STAGE = re.compile(r"^  (.+?)\s+(\d+)s  (ok|FAILED.*)$")
WALL = re.compile(r"^  wall time: (\d+)s \(set-up (\d+)s")


def stage_times(log: Path) -> tuple[dict[str, dict], dict]:
    """The summary of scripts/run-tests.sh: stage name -> seconds and result; its wall and set-up seconds."""
    stages, total = {}, {}
    text = log.read_text(errors="replace")
    summary = text[text.rfind("[run-tests] summary"):]
    for line in summary.splitlines():
        m = STAGE.match(line)
        if m:
            stages[m.group(1)] = {"s": int(m.group(2)), "result": m.group(3)}
        m = WALL.match(line)
        if m:
            total = {"wall_s": int(m.group(1)), "setup_s": int(m.group(2))}
    return stages, total


def test_command(root: Path, log: Path, env: dict | None = None) -> dict:
    res = timed(["bash", "scripts/run-tests.sh"], root, log, env)
    res["stages"], summary = stage_times(log)
    res["after_setup_s"] = summary.get("wall_s", 0) - summary.get("setup_s", 0)
    return res


def main() -> None:
    fresh = "--fresh-clone" in sys.argv[1:]
    subprocess.run(["bash", "scripts/setup-env.sh"], cwd=ROOT, check=True, capture_output=True)
    logs = Path(tempfile.mkdtemp(prefix="bench-loop-"))
    result = {
        "machine": {"platform": platform.platform(), "cpu": platform.processor() or platform.machine(),
                    "nproc": os.cpu_count(), "python": platform.python_version(),
                    "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True,
                                                 text=True).stdout.strip(),
                    "date": time.strftime("%Y-%m-%dT%H:%M:%S%z")},
    }
    print("1. one sequential pass over the notebooks ...", flush=True)
    seq = result["sequential_pass"] = sequential_pass(ROOT)
    print(f"   {seq['wall_s']} s wall, {seq['cpu_s']} s CPU, load {seq['loadavg_before']}", flush=True)
    print("2. bash scripts/run-tests.sh after set-up ...", flush=True)
    run = result["test_command_after_setup"] = test_command(ROOT, logs / "run-tests.log")
    run["ratio_to_sequential_pass"] = round(run["wall_s"] / seq["wall_s"], 2)
    run["cpu_ratio_to_sequential_pass"] = round(run["cpu_s"] / seq["cpu_s"], 2)
    print(f"   {run['wall_s']} s wall ({run['ratio_to_sequential_pass']}x the sequential pass; target <= 2), "
          f"{run['cpu_s']} s CPU ({run['cpu_ratio_to_sequential_pass']}x), exit {run['returncode']}, "
          f"load {run['loadavg_before']}, mean {run['loadavg_1min_mean']}", flush=True)
    for k, v in run["stages"].items():
        print(f"     {k:55s} {v['s']:4d} s  {v['result']}")
    print(f"     after set-up (the stages side by side): {run['after_setup_s']} s")
    if fresh:
        cold = "--cold-uv-cache" in sys.argv[1:]
        print(f"3. fresh clone{' (cold uv cache)' if cold else ''}: git clone + bash scripts/run-tests.sh ...",
              flush=True)
        clone = Path(tempfile.mkdtemp(prefix="bench-clone-")) / "tippe-top"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        subprocess.run(["git", "checkout", "-q", result["machine"]["git_commit"]], cwd=clone, check=True)
        env = {**os.environ, "UV_CACHE_DIR": str(clone.parent / "uv-cache")} if cold else None
        fr = result["fresh_clone"] = test_command(clone, logs / "fresh.log", env)
        fr["cold_uv_cache"] = cold
        print(f"   {fr['wall_s']} s wall (target < 210 s), {fr['cpu_s']} s CPU, exit {fr['returncode']}, "
              f"load {fr['loadavg_before']}, mean {fr['loadavg_1min_mean']}", flush=True)
        for k, v in fr["stages"].items():
            print(f"     {k:55s} {v['s']:4d} s  {v['result']}")
        shutil.rmtree(clone.parent, ignore_errors=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    print(f"written {OUT.relative_to(ROOT)}; logs in {logs}")


if __name__ == "__main__":
    main()
