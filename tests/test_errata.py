"""The errata list (ttlib.errata): every record well-formed, every verdict recomputed.

The checks compare the paper's formulas with the independent Kane derivation
(ttlib.kane) at exact rational states, so a verdict cannot drift: a formula
marked correct must agree exactly, a formula marked wrong must disagree by far
more than round-off while its corrected form agrees.
"""
import json
from pathlib import Path

import pytest
import sympy as sp

from ttlib import errata as E
from ttlib.errata import evaluation as X
from ttlib.presentation import errata_table

BOOK = Path(__file__).resolve().parents[1] / "book"
REQUIRED = ("id", "section", "label", "locator", "description", "printed", "verdict", "method")


@pytest.fixture(scope="module")
def evidence():
    return E.check_all()


def test_records_have_required_fields():
    for r in E.ERRATA:
        for f in REQUIRED:
            assert isinstance(getattr(r, f), str) and getattr(r, f).strip(), (r.id, f)
        assert r.verdict in E.VERDICTS
        assert callable(r.check)
        assert (r.corrected is not None) == r.is_erratum
        assert r.section.split(" ")[0] in {"1", "2", "3", "4", "5"}


def test_ids_unique():
    ids = [r.id for r in E.ERRATA]
    assert len(ids) == len(set(ids))


@pytest.mark.parametrize("record", E.ERRATA, ids=lambda r: r.id)
def test_verdict_recomputed(record, evidence):
    ev = evidence[record.id]
    assert isinstance(ev, X.Evidence) and ev.n >= 1 and ev.detail
    if record.verdict in ("correct", "claim holds"):
        assert ev.printed_ok, ev.summary()
        if ev.printed_residual is not None:
            assert ev.printed_residual <= X.TOL
    else:
        # wrong as printed, by far more than round-off, and the correction agrees
        assert not ev.printed_ok, ev.summary()
        assert ev.corrected_ok, ev.summary()
        if ev.printed_residual is not None:
            assert ev.printed_residual > 1e-6
            assert ev.corrected_residual <= X.TOL


def test_every_equation_label_of_the_paper_is_covered():
    found = E.paper_equation_labels()
    assert found == E.PAPER_EQUATION_LABELS
    covered = {lab for r in E.ERRATA for lab in r.tex_labels}
    assert found <= covered, sorted(found - covered)
    assert covered <= found, sorted(covered - found)


def test_every_display_environment_of_the_paper_is_counted():
    """Each displayed math environment of the paper has at least one record per section."""
    text = E.PAPER_TEX.read_text()
    sections = text.split(r"\section{")[1:]
    import re
    for i, body in enumerate(sections[:4], start=1):
        n_disp = len(re.findall(r"\\begin\{(equation|gather|align|multline)\*?\}", body))
        n_rec = sum(r.section.startswith(f"{i} ") for r in E.ERRATA)
        assert n_rec >= n_disp, (i, n_disp, n_rec)


def test_checks_can_fail():
    """A formula off by a relative 1e-30 is detected (exact arithmetic, TOL = 1e-40)."""
    ev = X.compare(lambda c: c.E, lambda c: c.E * (1 + sp.Rational(1, 10**30)))
    assert not ev.printed_ok and ev.printed_residual > X.TOL
    ev = X.compare(lambda c: c.E, lambda c: c.E, lambda c: -c.E)
    assert ev.printed_ok and ev.printed_residual == 0 and not ev.corrected_ok


def test_by_id_and_errata_only():
    assert E.by_id("list-b-g").verdict == "wrong"
    assert all(r.is_erratum for r in E.errata_only())
    with pytest.raises(ValueError, match="id: no erratum"):
        E.by_id("no-such-formula")


def test_record_validation():
    kw = dict(section="1 x", label="inline", locator="l", description="d", printed="p",
              method="m", check=lambda: None)
    with pytest.raises(ValueError, match="verdict: must be one of"):
        E.Erratum("a-b", corrected=None, verdict="maybe", **kw)
    with pytest.raises(ValueError, match="id: must be lower-case"):
        E.Erratum("A b", corrected=None, verdict="correct", **kw)
    with pytest.raises(ValueError, match="corrected: required exactly"):
        E.Erratum("a-b", corrected=None, verdict="wrong", **kw)
    with pytest.raises(ValueError, match="corrected: required exactly"):
        E.Erratum("a-b", corrected="x", verdict="correct", **kw)


def test_paper_labels_missing_file(tmp_path):
    with pytest.raises(ValueError, match="path: the paper's source"):
        E.paper_equation_labels(tmp_path / "missing.tex")


def test_residual_shapes():
    with pytest.raises(ValueError, match="same number of components"):
        X.residual((1, 2), (1,))
    assert X.residual(sp.Rational(1, 3), sp.Rational(1, 3)) == 0.0
    assert X.residual(sp.sqrt(2) ** 2, 2) == 0.0
    assert abs(X.residual(sp.sqrt(2), 1) - (2**0.5 - 1)) < 1e-15


def test_errata_table():
    table = errata_table()
    lines = table.splitlines()
    assert len(lines) == 2 + len(E.ERRATA)
    for r in E.ERRATA:
        assert f"`{r.id}`" in table
        assert (f"<errata-{r.id}>" in table) == r.is_erratum
    # every row has the 6 columns (no stray '|' from LaTeX)
    for line in lines:
        assert line.count("|") == 7, line


def test_appendix_has_a_section_per_erratum():
    nb = json.loads((BOOK / "appendix_errata.ipynb").read_text())
    md = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    assert "(errata)=" in md
    for r in E.errata_only():
        assert f"(errata-{r.id})=" in md, r.id
