"""The nbval stage (scripts/nbval.sh, as scripts/run-tests.sh calls it) catches planted faults.

- a stored output changed by one digit fails it (issue 13: no loss of checking);
- a cell that prints a round-off-level number at full precision, stored by the
  README's refresh command (full SIMD dispatch), fails it, because the stage runs
  with NumPy's dispatch limited to the baseline and OpenBLAS on one thread with an
  older core type; plain nbval at full speed passes the same notebook (issue 14);
- unchanged notebooks pass, each on one xdist worker.
"""
from __future__ import annotations

import importlib.util
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
PYTHON = str(ROOT / ".venv" / "bin" / "python") if (ROOT / ".venv" / "bin" / "python").exists() else sys.executable
#: a small notebook with stored outputs, as the book's chapters are stored: the top's I1 printed
#: with a fixed number of digits (written by the README's refresh command in the tests below)
SMALL_SOURCE = """\
from ttlib import DEFAULT_TOP
print(f"I1 = {DEFAULT_TOP.I1:.4g} kg m^2")
"""


def _new_notebook(path: Path, source: str, markdown: str | None = None) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = ([nbformat.v4.new_markdown_cell(markdown)] if markdown else []) + [nbformat.v4.new_code_cell(source)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    return path


ROUND_OFF = """\
import numpy as np
A = np.sin(np.arange(300 * 300, dtype=float)).reshape(300, 300)
blas = A @ A                                              # OpenBLAS, kernel chosen for the CPU
plain = (A[:, :, None] * A[None, :, :]).sum(axis=1)        # NumPy's own pairwise sums
print(repr(float(np.abs(blas - plain).max())), repr(float(blas.sum())))
"""


@pytest.fixture(scope="module")
def stored():
    """A fresh folder inside the checkout (under the ignored _build/), so that the stage's pytest
    finds the project's pytest.ini and rootdir exactly as for book/ (outside its rootdir nbval
    gives every notebook the same node ids, "::Cell 0"), with two notebooks written and executed
    in place at full speed (the README's refresh command, one nbconvert for both): the small one
    (``small``) and one that prints a round-off-level number at full precision (``roundoff``)."""
    base = ROOT / "_build" / "nbval-stage-tests"
    base.mkdir(parents=True, exist_ok=True)
    d = Path(tempfile.mkdtemp(dir=base))
    small = _new_notebook(d / "small.ipynb", SMALL_SOURCE, "A small page.")
    roundoff = _new_notebook(d / "roundoff.ipynb", ROUND_OFF)
    subprocess.run([str(ROOT / ".venv" / "bin" / "jupyter"), "nbconvert", "--to", "notebook", "--execute",
                    "--inplace", str(small), str(roundoff)], check=True, capture_output=True, env=_env(),
                   timeout=300)
    yield {"dir": d, "small": small, "roundoff": roundoff}
    shutil.rmtree(d, ignore_errors=True)


def nbval_stage(*notebooks: Path, workers: int = 2) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", str(ROOT / "scripts" / "nbval.sh"), *map(str, notebooks)], cwd=ROOT,
                          capture_output=True, text=True, timeout=600,
                          env={**_env(), "TEST_WORKERS": str(workers)})


def _env() -> dict[str, str]:
    import os
    env = dict(os.environ)
    for k in ("NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        env.pop(k, None)
    return env


def _failed_cells(stdout: str) -> set[str]:
    """The node ids that pytest's short summary (-ra) lists as FAILED, by file name: {"x.ipynb::Cell 0", ...}."""
    return {Path(m.group(1)).name for m in re.finditer(r"^FAILED (\S+::Cell \d+)", stdout, re.MULTILINE)}


def test_planted_faults_fail_the_stage_and_unchanged_copies_pass(stored):
    """One run of the stage on four notebooks, two unchanged copies and two faulty ones; exactly the
    faulty ones' cells are reported FAILED, and each notebook runs on one worker:

    - a stored output changed by one digit (issue 13: no loss of checking);
    - a round-off-level number printed at full precision and stored by the README's refresh command
      (full SIMD dispatch), which plain nbval at full speed reproduces (issue 14).
    """
    copies = [stored["dir"] / "intro_a.ipynb", stored["dir"] / "intro_b.ipynb"]
    for c in copies:
        shutil.copy(stored["small"], c)
    nb = json.loads(stored["small"].read_text())
    changed = False
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            text = "".join(out.get("text", ""))
            if not changed and "3.008e-06" in text:
                out["text"] = text.replace("3.008e-06", "3.009e-06", 1)
                changed = True
    assert changed, "the small notebook no longer prints I1 = 3.008e-06: choose another digit to change"
    digit = stored["dir"] / "intro.ipynb"
    digit.write_text(json.dumps(nb, indent=1))
    roundoff = stored["roundoff"]
    printed = "".join(nbformat.read(roundoff, 4).cells[0].outputs[0]["text"])
    assert "e-" in printed                                     # a round-off-level number was stored
    # at full speed, strict nbval reproduces it: the fault shows only on another machine ...
    plain = subprocess.run([PYTHON, "-m", "pytest", "-p", "no:cacheprovider", "-q", "--nbval", "--nbval-current-env",
                            str(roundoff)],
                           cwd=ROOT, capture_output=True, text=True, env=_env(), timeout=300)
    assert plain.returncode == 0, plain.stdout[-3000:]
    # ... which the nbval stage plays; the changed digit fails it too, and the unchanged copies pass
    r = nbval_stage(*copies, digit, roundoff)
    assert r.returncode != 0
    assert _failed_cells(r.stdout) == {"intro.ipynb::Cell 0", "roundoff.ipynb::Cell 0"}, r.stdout[-3000:]
    assert re.search(r"\b2 failed, 2 passed\b", r.stdout), r.stdout[-3000:]
    assert "3.009e-06" in r.stdout
    assert "Cell execution caused an exception" not in r.stdout
    assert "[nbval] environment: NPY_DISABLE_CPU_FEATURES=" in r.stdout
    assert "OPENBLAS_NUM_THREADS=1" in r.stdout
    assert "[nbval-workers] ok: each of the 4 notebooks ran on one worker" in r.stdout


def _workers_module():
    spec = importlib.util.spec_from_file_location("nbval_workers", ROOT / "scripts" / "nbval_workers.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_worker_check_fails_a_notebook_split_over_two_workers():
    mod = _workers_module()
    ok, lines = mod.verdict({"book/a.ipynb": {"gw0"}, "book/b.ipynb": {"gw1"}}, True)
    assert ok and lines == ["[nbval-workers] ok: each of the 2 notebooks ran on one worker (2 workers used)"]
    ok, lines = mod.verdict({"book/a.ipynb": {"gw0", "gw1"}, "book/b.ipynb": {"gw1"}}, True)
    assert not ok and lines == ["[nbval-workers] FAILED: the cells of book/a.ipynb ran on gw0, gw1"]
    ok, lines = mod.verdict({}, True)                         # no xdist report: cannot tell
    assert not ok and "no report from an xdist worker" in lines[0]
    ok, lines = mod.verdict({"a.ipynb": {"gw0"}}, True, collected=6, reported=3)
    assert not ok and lines == ["[nbval-workers] FAILED: 6 tests collected but 3 distinct node ids reported "
                                "(duplicate node ids?)"]
    mod.record("book/c.ipynb::Cell 0", "gw0")
    mod.record("book/c.ipynb::Cell 1", "gw1")
    assert mod.verdict(mod._seen, True)[0] is False
