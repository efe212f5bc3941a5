"""book/ttbook.mplstyle: loads as the chapters load it, and fits the book's column."""
from __future__ import annotations

import os
import warnings
from pathlib import Path

import matplotlib
import matplotlib.colors as mcolors
import matplotlib.pyplot as plt
import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
COLUMN_PX = 730  # sphinx-book-theme's text column at a 1400 px window (see the browser check)
# Okabe & Ito (2008), "Color Universal Design": the eight colours
OKABE_ITO = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"}


@pytest.fixture
def styled():
    cwd = os.getcwd()
    os.chdir(BOOK)  # as a chapter runs
    try:
        with matplotlib.rc_context():
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # a misspelt key is a warning in matplotlib
                plt.style.use("ttbook.mplstyle")
            yield matplotlib.rcParams
    finally:
        os.chdir(cwd)


def test_every_line_is_a_known_setting():
    keys = [ln.split(":", 1)[0].strip() for ln in (BOOK / "ttbook.mplstyle").read_text().splitlines()
            if ln.strip() and not ln.lstrip().startswith("#")]
    assert keys and all(k in matplotlib.rcParams for k in keys), [k for k in keys if k not in matplotlib.rcParams]


def test_default_figure_fits_the_column(styled):
    w, h = styled["figure.figsize"]
    assert w * styled["figure.dpi"] <= COLUMN_PX and h < w


def test_sizes_in_the_comments_fit_the_column(styled):
    text = (BOOK / "ttbook.mplstyle").read_text()
    for w in (6.0, 7.3, 4.0):
        assert f"({w}," in text and w * styled["figure.dpi"] <= COLUMN_PX


def test_text_is_legible_at_page_size(styled):
    px = lambda pt: pt / 72 * styled["figure.dpi"]  # noqa: E731 - pixels on the page at 1:1
    sizes = [styled[k] for k in ("font.size", "axes.labelsize", "xtick.labelsize", "ytick.labelsize",
                                 "legend.fontsize")]
    assert all(isinstance(s, float) and px(s) >= 12 for s in sizes), sizes


def test_colour_cycle_is_okabe_ito_and_maps_viridis(styled):
    cycle = {mcolors.to_hex(c["color"]) for c in styled["axes.prop_cycle"]}
    assert cycle == OKABE_ITO and styled["image.cmap"] == "viridis"


def test_saved_figures_are_tight(styled):
    assert styled["savefig.bbox"] == "tight" and styled["savefig.dpi"] >= 2 * styled["figure.dpi"]
