"""Benchmark of the test loop (issue 13): each stage of the test command against one sequential
pass over the notebooks, measured in the same run.

Run: .venv/bin/python benchmarks/bench_test_loop.py [--fresh-clone]
     (writes benchmarks/results_test_loop.json; takes 5-10 minutes)

1. One sequential pass: every notebook under book/ executed once, one after the other, at full
   speed (``jupyter nbconvert --execute`` into a temporary folder), as a reader would.
2. The test command ``bash scripts/run-tests.sh`` on this checkout after set-up (.venv present):
   the stage times of its summary, the wall time and the CPU time of all its processes.
   Target: at most 2x the sequential pass.
3. With ``--fresh-clone``: ``git clone`` of HEAD into a temporary folder and the same command
   there, set-up from nothing included.  Target: under 3.5 minutes on the 2-core machine.

The load average is recorded before and after each phase: the machine may be shared.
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
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results_test_loop.json"


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(cmd: list[str], cwd: Path, log: Path | None = None) -> dict:
    """Run ``cmd``; wall and CPU seconds (all descendants), exit code, load average before/after."""
    load0, cpu0, t0 = os.getloadavg(), _children_cpu(), time.perf_counter()
    with open(log or os.devnull, "w") as f:
        rc = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT).returncode
    return {"cmd": " ".join(cmd), "returncode": rc, "wall_s": round(time.perf_counter() - t0, 1),
            "cpu_s": round(_children_cpu() - cpu0, 1), "loadavg_before": [round(x, 2) for x in load0],
            "loadavg_after": [round(x, 2) for x in os.getloadavg()]}


def sequential_pass(root: Path) -> dict:
    notebooks = sorted(glob.glob(str(root / "book" / "**" / "*.ipynb"), recursive=True))
    out = Path(tempfile.mkdtemp(prefix="bench-seq-"))
    per = {}
    load0, cpu0, t0 = os.getloadavg(), _children_cpu(), time.perf_counter()
    for nb in notebooks:
        t = time.perf_counter()
        subprocess.run([str(root / ".venv" / "bin" / "jupyter"), "nbconvert", "--to", "notebook", "--execute",
                        "--ExecutePreprocessor.timeout=600", "--output-dir", str(out), nb],
                       cwd=Path(nb).parent, check=True, capture_output=True)
        per[os.path.relpath(nb, root)] = round(time.perf_counter() - t, 1)
    res = {"wall_s": round(time.perf_counter() - t0, 1), "cpu_s": round(_children_cpu() - cpu0, 1),
           "per_notebook_s": per, "loadavg_before": [round(x, 2) for x in load0],
           "loadavg_after": [round(x, 2) for x in os.getloadavg()]}
    shutil.rmtree(out, ignore_errors=True)
    return res


STAGE = re.compile(r"^  (.+?)\s+(\d+)s  (ok|FAILED.*)$")


def stage_times(log: Path) -> dict[str, dict]:
    """The summary of scripts/run-tests.sh: stage name -> seconds and result."""
    stages = {}
    text = log.read_text(errors="replace")
    summary = text[text.rfind("[run-tests] summary"):]
    for line in summary.splitlines():
        m = STAGE.match(line)
        if m:
            stages[m.group(1)] = {"s": int(m.group(2)), "result": m.group(3)}
    return stages


def test_command(root: Path, log: Path) -> dict:
    res = timed(["bash", "scripts/run-tests.sh"], root, log)
    res["stages"] = stage_times(log)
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
    after_setup = sum(v["s"] for k, v in run["stages"].items() if k != "setup-env")
    run["ratio_to_sequential_pass"] = round(run["wall_s"] / seq["wall_s"], 2)
    print(f"   {run['wall_s']} s wall ({run['ratio_to_sequential_pass']}x the sequential pass; target <= 2), "
          f"{run['cpu_s']} s CPU, exit {run['returncode']}, load {run['loadavg_before']}", flush=True)
    for k, v in run["stages"].items():
        print(f"     {k:55s} {v['s']:4d} s  {v['result']}")
    print(f"     stages after set-up: {after_setup} s")
    if fresh:
        print("3. fresh clone: git clone + bash scripts/run-tests.sh ...", flush=True)
        clone = Path(tempfile.mkdtemp(prefix="bench-clone-")) / "tippe-top"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        subprocess.run(["git", "checkout", "-q", result["machine"]["git_commit"]], cwd=clone, check=True)
        fr = result["fresh_clone"] = test_command(clone, logs / "fresh.log")
        print(f"   {fr['wall_s']} s wall (target < 210 s), {fr['cpu_s']} s CPU, exit {fr['returncode']}, "
              f"load {fr['loadavg_before']}", flush=True)
        for k, v in fr["stages"].items():
            print(f"     {k:55s} {v['s']:4d} s  {v['result']}")
        shutil.rmtree(clone.parent, ignore_errors=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    print(f"written {OUT.relative_to(ROOT)}; logs in {logs}")


if __name__ == "__main__":
    main()
