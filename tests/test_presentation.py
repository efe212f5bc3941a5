"""The errata appendix's presentation helpers (ttlib.presentation): line breaks that keep the
formula, places by the paper's published numbers, tables with the right rows."""
import re

import pandas as pd
import pytest
import sympy as sp

from ttlib import errata, paper, presentation, stability
from ttlib.errata import Evidence
from ttlib.presentation import foundations_table
from ttlib.presentation import (
    ERRATA_DISPLAY_EM, errata_by_section, errata_cite, errata_counts, errata_evidence,
    errata_formulas, errata_overview, errata_place, errata_plain, errata_reproduced,
    errata_tex_width, errata_wrap,
)

FORMULAS = [(r.id, t) for r in errata.ERRATA for t in (r.printed, r.corrected) if t is not None]


def _strip(tex):
    """The formula without layout: aligned, &, line breaks, indents, spacing, blanks."""
    tex = tex.replace(r"\begin{aligned}", "").replace(r"\end{aligned}", "")
    for s in (r"\\", "&", r"\qquad", r"\quad", r"\ ", "{}", " "):
        tex = tex.replace(s, "")
    return tex


def _balanced(line):
    depth = 0
    for m in re.finditer(r"\\[{}]|[{}]", line):
        if m.group(0) in "{}":
            depth += 1 if m.group(0) == "{" else -1
            if depth < 0:
                return False
    return depth == 0 and line.count(r"\left") == line.count(r"\right")


@pytest.mark.parametrize("rid, tex", FORMULAS)
def test_wrap_keeps_the_formula_and_fits(rid, tex):
    out = errata_wrap(tex)
    assert _strip(out) == _strip(tex), rid
    if out == tex:
        assert errata_tex_width(tex) <= ERRATA_DISPLAY_EM
        return
    lines = out[len(r"\begin{aligned}"):-len(r"\end{aligned}")].split(r" \\")
    assert len(lines) >= 2
    for line in lines:
        assert _balanced(line), (rid, line)
        assert errata_tex_width(line.replace("&", "")) <= ERRATA_DISPLAY_EM + 2.5, (rid, line)


def test_wrap_width_estimate_and_errors():
    # a fraction is as wide as its wider part; a script smaller than its base; fonts are free
    assert errata_tex_width(r"\frac{abc}{d}") > errata_tex_width(r"\frac{a}{d}")
    assert errata_tex_width("x^{abc}") < errata_tex_width("xabc")
    assert errata_tex_width(r"\boldsymbol\omega") == errata_tex_width(r"\omega")
    with pytest.raises(ValueError, match="width: must be positive"):
        errata_wrap("a + b", width=0)
    # no break inside braces or \left ... \right, nor at a unary sign or a subscript sign
    out = errata_wrap(r"\left(a + b + c + d\right) = {e + f + g} + k_\pm", width=3)
    assert all(_balanced(ln) for ln in out.split(r" \\"))
    assert r"k_\pm" in out


def test_cite_uses_the_published_numbers():
    numbers = paper.equation_numbers()
    for label, number in numbers.items():
        assert errata_cite(f"({label.removeprefix('eq:')})") == f"({number})"
    assert errata_cite("(submanifold1)-(submanifold3)") == "(2a)–(2c)"
    assert errata_cite("proof of Prop. 2") == "proof of Proposition 2"
    assert errata_cite("rotation (e3) about (x)") == "rotation (e3) about (x)"


def test_places_carry_published_numbers_and_no_tex_labels():
    numbers = paper.equation_numbers()
    labels = {lab.removeprefix("eq:") for lab in numbers}
    for r in errata.ERRATA:
        place = errata_place(r)
        assert not any(f"({lab})" in place for lab in labels), (r.id, place)
        if r.tex_labels and r.label.startswith("("):
            assert any(f"({numbers[lab]})" in place for lab in r.tex_labels), (r.id, place)


def test_plain_symbols():
    assert errata_plain("theta_2 and phi_dot, sqrt(d) <= 1") == "θ₂ and φ̇, √d ≤ 1"
    assert errata_plain("alphabet, pivot") == "alphabet, pivot"


def test_overview_and_sections_list_every_record_once():
    rows = errata_overview().splitlines()[2:]
    bad = errata.errata_only()
    assert len(rows) == len(bad)
    for r, row in zip(bad, rows):
        assert f"<errata-{r.id}>" in row and row.count("|") == 5
    text = errata_by_section()
    for r in errata.ERRATA:
        assert text.count(f"| {errata_place(r)} | ") >= 1
    body = [ln for ln in text.splitlines() if ln.startswith("| ") and not ln.startswith("| place")]
    assert len(body) == len(errata.ERRATA)
    assert all(ln.count("|") == 4 for ln in body)
    counts = re.findall(r"Section \d, [^:]*: (\d+) records?", text)
    assert sum(map(int, counts)) == len(errata.ERRATA)
    bads = re.findall(r"records?, (\d+|no) errat", text)
    assert sum(int(b) for b in bads if b != "no") == len(bad)


def _ev(printed_ok, corrected_ok, pr=None, cr=None):
    return Evidence(printed_ok, corrected_ok, pr, cr, 3, "what was computed")


def test_reproduced_and_counts():
    wrong, right = errata.by_id("list-b-g"), errata.by_id("eq-routh")
    assert errata_reproduced(wrong, _ev(False, True, 0.5, 0.0))
    assert not errata_reproduced(wrong, _ev(False, False, 0.5, 0.5))
    assert not errata_reproduced(wrong, _ev(True, True, 0.0, 0.0))
    assert errata_reproduced(right, _ev(True, None, 0.0))
    assert not errata_reproduced(right, _ev(False, None, 0.3))
    ev = {wrong.id: _ev(False, True, 0.5, 0.0), right.id: _ev(False, None, 0.3)}
    df = errata_counts((wrong, right), ev)
    assert list(df["verdict"]) == list(errata.VERDICTS) + ["all"]
    assert df.set_index("verdict").loc["all"].tolist() == [2, 1]
    assert df.set_index("verdict").loc["wrong"].tolist() == [1, 1]


def test_evidence_and_formulas_text():
    r = errata.by_id("list-b-g")
    text = errata_evidence(r, _ev(False, True, 0.5, 0.0))
    assert "disagrees (relative residual 0.5)" in text and "agrees exactly" in text
    assert "Verdict *wrong*: reproduced." in text
    assert "NOT reproduced" in errata_evidence(r, _ev(True, True, 0.0, 0.0))
    f = errata_formulas(r)
    assert f.count("$$") == 4 and "Corrected formula:" in f
    assert errata_formulas(errata.by_id("eq-routh")).count("$$") == 2




def test_foundations_table_shows_rows_without_index_and_is_reproducible():
    rows = [("mass", 0.02, "kg"), ("radius", 0.02, "m")]
    html = foundations_table(rows, ["quantity", "value", "unit"], "t").to_html()
    assert html == foundations_table(rows, ["quantity", "value", "unit"], "t").to_html()
    assert html.count("<tr>") == 3                      # header and two rows
    assert "mass" in html and "radius" in html and "unit" in html
    assert "row_heading" not in html                     # no index column
    assert "T_t" in html                                 # the fixed id prefix


def test_foundations_table_accepts_two_level_headers():
    cols = pd.MultiIndex.from_tuples([("evaluations", "vector"), ("evaluations", "Euler")])
    html = foundations_table([(960, 9400)], cols, "u").to_html()
    assert html.count("evaluations") == 1 and "Euler" in html

@pytest.mark.parametrize("sigma", [1, -1])
def test_feasibility_in_K_J_substitutes_back(sigma):
    """Chapter 7's K, J form of the vertical-spin Jacobian and threshold equals the sympy original."""
    char = stability.vertical_spin_characteristic(sigma)
    exprs = [char["p"], char["q"], *char["jacobian"]]
    if sigma == -1:
        exprs.append(stability.vertical_spin_threshold_symbolic(sigma))
    K, J = sp.symbols("K J", positive=True)
    for e in exprs:
        short = presentation.feasibility_in_K_J(e, sigma)
        names = {s.name: s for s in e.free_symbols}
        if not short.free_symbols & {K, J} and e.free_symbols & {names.get("I_1"), names.get("I_3")}:
            raise AssertionError(f"no K or J in {short}")
        m, R, al = names.get("m", 0), names.get("R", 0), names.get("alpha", 0)
        I1 = names.get("I_1", sp.Symbol("I_1", positive=True))
        I3 = names.get("I_3", sp.Symbol("I_3", positive=True))
        back = short.subs({K: I1 + m * R**2 * (al - sigma) ** 2, J: I3 + m * R**2 * (1 - sigma * al)})
        assert sp.simplify(back - e) == 0


def test_feasibility_in_K_J_p_is_the_printed_formula():
    """p = (J^2 w^2 + 2 sigma m g R alpha K) / K^2 and q = (m g R alpha / K)^2, as in eq-fr-charpoly."""
    K, J = sp.symbols("K J", positive=True)
    for sigma in (1, -1):
        char = stability.vertical_spin_characteristic(sigma)
        names = {s.name: s for s in char["p"].free_symbols}
        m, g, R, al, w = (names[k] for k in ("m", "g", "R", "alpha", "omega_3"))
        p = presentation.feasibility_in_K_J(char["p"], sigma)
        q = presentation.feasibility_in_K_J(char["q"], sigma)
        assert sp.simplify(p - (J**2 * w**2 + 2 * sigma * m * g * R * al * K) / K**2) == 0
        assert sp.simplify(q - (m * g * R * al / K) ** 2) == 0


def test_feasibility_in_K_J_rejects_a_bad_pole():
    with pytest.raises(ValueError, match="sigma must be 1 or -1"):
        presentation.feasibility_in_K_J(sp.Symbol("x"), 0)
