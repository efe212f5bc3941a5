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


def _small_notebook(path: Path) -> Path:
    """Write and execute (in place, at full speed, as the README says) the small notebook."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("A small page."), nbformat.v4.new_code_cell(SMALL_SOURCE)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    subprocess.run([str(ROOT / ".venv" / "bin" / "jupyter"), "nbconvert", "--to", "notebook", "--execute",
                    "--inplace", str(path)], check=True, capture_output=True, env=_env(), timeout=300)
    return path


@pytest.fixture
def tmp_path():
    """A fresh folder inside the checkout (under the ignored _build/), so that the stage's pytest
    finds the project's pytest.ini and rootdir exactly as for book/; outside its rootdir nbval
    gives every notebook the same node ids ("::Cell 0")."""
    base = ROOT / "_build" / "nbval-stage-tests"
    base.mkdir(parents=True, exist_ok=True)
    d = Path(tempfile.mkdtemp(dir=base))
    yield d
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


def test_unchanged_copies_pass_each_on_one_worker(tmp_path):
    a = _small_notebook(tmp_path / "intro_a.ipynb")
    b = tmp_path / "intro_b.ipynb"
    shutil.copy(a, b)
    r = nbval_stage(a, b)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "[nbval] environment: NPY_DISABLE_CPU_FEATURES=" in r.stdout
    assert "OPENBLAS_NUM_THREADS=1" in r.stdout
    assert "[nbval-workers] ok: each of the 2 notebooks ran on one worker" in r.stdout


def test_a_stored_output_changed_by_one_digit_fails(tmp_path):
    nb = json.loads(_small_notebook(tmp_path / "stored.ipynb").read_text())
    changed = False
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            text = "".join(out.get("text", ""))
            if not changed and "3.008e-06" in text:
                out["text"] = text.replace("3.008e-06", "3.009e-06", 1)
                changed = True
    assert changed, "the small notebook no longer prints I1 = 3.008e-06: choose another digit to change"
    p = tmp_path / "intro.ipynb"
    p.write_text(json.dumps(nb, indent=1))
    r = nbval_stage(p)
    assert r.returncode != 0
    assert "3.009e-06" in r.stdout and "FAILED" in r.stdout and "intro.ipynb::Cell 0" in r.stdout
    assert "Cell execution caused an exception" not in r.stdout


ROUND_OFF = """\
import numpy as np
A = np.sin(np.arange(300 * 300, dtype=float)).reshape(300, 300)
blas = A @ A                                              # OpenBLAS, kernel chosen for the CPU
plain = (A[:, :, None] * A[None, :, :]).sum(axis=1)        # NumPy's own pairwise sums
print(repr(float(np.abs(blas - plain).max())), repr(float(blas.sum())))
"""


def test_round_off_printed_at_full_precision_fails_the_stage(tmp_path):
    p = tmp_path / "roundoff.ipynb"
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(ROUND_OFF)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, p)
    # the README's refresh command: execute in place at full speed
    subprocess.run([str(ROOT / ".venv" / "bin" / "jupyter"), "nbconvert", "--to", "notebook", "--execute",
                    "--inplace", str(p)], check=True, capture_output=True, env=_env(), timeout=300)
    stored = "".join(nbformat.read(p, 4).cells[0].outputs[0]["text"])
    assert "e-" in stored                                      # a round-off-level number was stored
    # at full speed, strict nbval reproduces it: the fault shows only on another machine ...
    plain = subprocess.run([PYTHON, "-m", "pytest", "-p", "no:cacheprovider", "-q", "--nbval", "--nbval-current-env",
                            str(p)],
                           cwd=ROOT, capture_output=True, text=True, env=_env(), timeout=300)
    assert plain.returncode == 0, plain.stdout[-3000:]
    # ... which the nbval stage plays
    r = nbval_stage(p, workers=1)
    assert r.returncode != 0
    assert "FAILED" in r.stdout and "roundoff.ipynb::Cell 0" in r.stdout
    assert "Cell execution caused an exception" not in r.stdout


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
