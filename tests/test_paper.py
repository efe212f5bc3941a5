r"""ttlib.paper: the paper's printed numbers, against facts read off its LaTeX source by hand.

The hand-checked facts (paper/glad-petersson-rauch-wojciechowski-2007.tex):
section 2 opens with a subequations block \label{eq:TTnewtondyn} holding a
two-line gather (eq:TTnewton, eq:TTdynamic) and an unlabelled equation, so
(2.1) = (2.1a-c); then submanifold (2.2a-c) and eq:proprTT (2.3a, b) inside
Proposition 1.  Section 3 has an unlabelled subequations block with
eq:firstcomp..eq:thirdcomp (3.1a-c), eq:theequations (3.2a-c), the unlabelled
integrals of Proposition 2 (3.3a-c) and the single eq:deriverouth (3.4).
Section 4: eq:constmotionrTT (4.1a-c), eq:sepeq (4.2), eq:constmotionHST (4.3a-c).
"""
from __future__ import annotations

import pytest

from ttlib import errata, paper

HAND_CHECKED = {
    "eq:TTnewtondyn": "2.1", "eq:TTnewton": "2.1a", "eq:TTdynamic": "2.1b",
    "submanifold": "2.2", "eq:submanifold1": "2.2a", "eq:submanifold3": "2.2c",
    "eq:proprTT": "2.3", "eq:eq2prop1": "2.3a", "eq:eq3prop1": "2.3b",
    "eq:firstcomp": "3.1a", "eq:thirdcomp": "3.1c",
    "eq:theequations": "3.2", "eq:ttmacddtheta": "3.2a", "eq:ttmacdomega": "3.2c",
    "eq:deriverouth": "3.4",
    "eq:constmotionrTT": "4.1", "eq:routh": "4.1a", "eq:jellett": "4.1b", "eq:energy": "4.1c",
    "eq:sepeq": "4.2", "eq:constmotionHST": "4.3",
}


def test_hand_checked_numbers():
    n = paper.equation_numbers(within_section=True)
    assert {k: n[k] for k in HAND_CHECKED} == HAND_CHECKED


def test_every_equation_label_is_numbered():
    # ttlib.errata finds the labels with a different (regex) reading of the same source
    assert set(paper.equation_numbers()) == errata.paper_equation_labels()


def test_the_numbered_displays_in_order():
    nums = [d.number for d in paper.displays(within_section=True) if d.kind == "line"]
    assert nums == ["2.1a", "2.1b", "2.1c", "2.2a", "2.2b", "2.2c", "2.3a", "2.3b",
                    "3.1a", "3.1b", "3.1c", "3.2a", "3.2b", "3.2c", "3.3a", "3.3b", "3.3c", "3.4",
                    "4.1a", "4.1b", "4.1c", "4.2", "4.3a", "4.3b", "4.3c"]
    blocks = [d.number for d in paper.displays(within_section=True) if d.kind == "block"]
    assert blocks == ["2.1", "2.2", "2.3", "3.1", "3.2", "3.3", "4.1", "4.3"]


def test_continuation_lines_belong_to_the_numbered_line():
    d = {x.number: x for x in paper.displays(within_section=True)}
    # (4.2) is one number for the unnumbered g line and the three lines of V
    assert d["4.2"].tex.startswith("g(\\cos\\theta) =") and "V(z,D,\\lambda) = mgR" in d["4.2"].tex
    assert "\\nonumber" not in d["3.1a"].tex and "\\label{eq:firstcomp}" in d["3.1a"].tex


def test_numbering_through_the_paper_is_the_default():
    assert paper.equation_numbers() == paper.equation_numbers(within_section=False)
    n = paper.equation_numbers()
    assert (n["eq:TTnewtondyn"], n["eq:TTnewton"], n["eq:deriverouth"], n["eq:sepeq"]) == ("1", "1a", "7", "9")


def test_propositions_and_sections():
    assert [(p.number, p.section) for p in paper.propositions()] == [(1, 2), (2, 3)]
    assert paper.propositions()[1].text.startswith("The rTT equations of motion")
    s = paper.sections()
    assert len(s) == 5 and s[2] == "Vector equations of the rolling and sliding TT" and s[5] == "Final remarks"


SYNTHETIC = r"""
\documentclass{sigma}
\begin{document}
\section*{Unnumbered}
\begin{equation}a=b\label{e0}\end{equation}
\section{One}
\begin{align}
x &= \begin{aligned} p \\ q \end{aligned} \label{e1}\\
y &= 1 \nonumber\\
  &= 2 \label{e2}\\
z &= 3 \tag{$\star$}\label{e3}
\end{align}
\begin{equation*} w = 0 \end{equation*}
% \begin{equation} commented \end{equation}
\section{Two}
\begin{multline} m \\ n \label{e4} \end{multline}
\begin{subequations}\label{blk}
\begin{gather} u \label{e5} \\ v \end{gather}
\end{subequations}
\begin{proposition} First. \end{proposition}
\end{document}
"""


def test_synthetic_source(tmp_path):
    tex = tmp_path / "s.tex"
    tex.write_text(SYNTHETIC)
    n = paper.equation_numbers(tex, within_section=True)
    assert n == {"e0": "0.1", "e1": "1.1", "e2": "1.2", "e3": "$\\star$", "e4": "2.1",
                 "blk": "2.2", "e5": "2.2a"}
    assert [d.number for d in paper.displays(tex, within_section=True)][-3:] == ["2.2a", "2.2b", "2.2"]
    assert paper.equation_numbers(tex, within_section=False)["e5"] == "5a"
    assert [(p.number, p.section) for p in paper.propositions(tex)] == [(1, 2)]
    assert paper.sections(tex) == {1: "One", 2: "Two"}


def test_missing_source(tmp_path):
    with pytest.raises(ValueError, match="path: the paper's source .* does not exist"):
        paper.displays(tmp_path / "none.tex")


def test_unclosed_environment(tmp_path):
    tex = tmp_path / "bad.tex"
    tex.write_text("\\begin{document}\\section{A}\\begin{equation} x\n\\end{document}")
    with pytest.raises(ValueError, match="path: .*never closed"):
        paper.displays(tex)


def test_label_on_unnumbered_line(tmp_path):
    tex = tmp_path / "bad.tex"
    tex.write_text("\\begin{document}\\section{A}\\begin{gather} x \\nonumber \\label{l} \\end{gather}")
    with pytest.raises(ValueError, match="path: label .* on an unnumbered line"):
        paper.displays(tex)
