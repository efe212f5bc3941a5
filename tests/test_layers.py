"""The structure of ttlib: the import-linter layers contract, and no private names across modules."""
import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "ttlib"
LINT = Path(sys.executable).with_name("lint-imports")


def _lint(src_parent: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(src_parent)}
    return subprocess.run([str(LINT), "--config", str(ROOT / "pyproject.toml"), "--no-cache"],
                          cwd=ROOT, env=env, capture_output=True, text=True)


def test_the_layers_contract_is_kept():
    out = _lint(SRC.parent)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "1 kept, 0 broken" in out.stdout


@pytest.mark.parametrize("module, line", [
    ("top.py", "from . import atlas  # the ground reaching the top floor\n"),
    ("atlas/surface.py", "from .. import friction  # a floor looking up\n"),
    ("separation/turning.py", "from .. import sliding  # two modules of one floor\n"),
])
def test_a_planted_upward_import_breaks_the_contract(tmp_path, module, line):
    shutil.copytree(SRC, tmp_path / "ttlib", ignore=shutil.ignore_patterns("__pycache__", "_derivations"))
    target = tmp_path / "ttlib" / module
    target.write_text(target.read_text() + "\n" + line)
    out = _lint(tmp_path)
    assert out.returncode != 0
    assert "BROKEN" in out.stdout


def _private_imports(path: Path):
    """(module, name) for every `from <ttlib module> import _name` in a file."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level > 0 or (node.module or "").startswith("ttlib")):
            for alias in node.names:
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    yield node.module, alias.name
        if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
            if isinstance(node.value, ast.Name) and node.value.id in _module_aliases(tree):
                yield node.value.id, node.attr


def _module_aliases(tree):
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level > 0 or (node.module or "").startswith("ttlib")):
            for alias in node.names:
                if not alias.name.startswith("_") and alias.name.islower():
                    names.add(alias.asname or alias.name)
    return names


def _is_module_of_own_package(path: Path, module: str | None, name: str) -> bool:
    # a subpackage's own private modules (e.g. ttlib/lagrange/_x.py) may be imported inside it
    return (path.parent / f"{name}.py").exists() or (module is not None and module.startswith("_"))


def test_no_module_imports_another_modules_private_names():
    found = []
    for path in sorted(SRC.rglob("*.py")):
        for module, name in _private_imports(path):
            if not _is_module_of_own_package(path, module, name):
                found.append(f"{path.relative_to(SRC)}: {module}.{name}")
    assert found == []


def test_the_private_name_scan_finds_a_planted_one(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from .separation import _grid\nfrom . import atlas\nx = atlas._helper\n")
    assert sorted(n for _, n in _private_imports(bad)) == ["_grid", "_helper"]
