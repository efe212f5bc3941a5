r"""Book-only presentation: what only the Jupyter Book pages display.

This is the top floor of ttlib: it imports the library and is imported by no
module of it.  Nothing here computes; it only formats what other modules
computed: the errata appendix in the MyST dialect of the book (roles such as
``{ref}``), the chapters' tables (pandas Stylers with stable ids), and
interactive plotly figures that load the book's one copy of plotly.js.

The package, one subject per module:

* :mod:`ttlib.presentation.errata_appendix` — the errata appendix: the tables of the records,
  each erratum's displays and the evidence of its check;
* :mod:`ttlib.presentation.tex_displays` — the width of a TeX display and its breaking over aligned lines;
* :mod:`ttlib.presentation.tables` — the chapters' tables as pandas Stylers;
* :mod:`ttlib.presentation.abbreviations` — chapter 7's sympy results in the abbreviations K and J;
* :mod:`ttlib.presentation.plotly_figures` — plotly figures that load the book's one copy of plotly.js.
"""
from .abbreviations import feasibility_in_K_J  # noqa: F401 - the public API of ttlib.presentation
from .errata_appendix import (  # noqa: F401
    errata_by_section, errata_cite, errata_counts, errata_evidence, errata_formulas, errata_overview, errata_place,
    errata_plain, errata_reproduced, errata_table,
)
from .plotly_figures import BOOK_PLOTLY_SRC, PLOTLY_JS_VERSION, plotly_html  # noqa: F401
from .tables import COMPACT_STYLES, dataframe_table, foundations_table  # noqa: F401
from .tex_displays import ERRATA_DISPLAY_EM, errata_tex_width, errata_wrap  # noqa: F401

__all__ = ["errata_table", "errata_tex_width", "errata_wrap", "errata_plain", "errata_cite",
           "errata_place", "errata_overview", "errata_by_section", "errata_formulas",
           "errata_reproduced", "errata_evidence", "errata_counts", "ERRATA_DISPLAY_EM",
           "foundations_table", "dataframe_table", "COMPACT_STYLES",
           "feasibility_in_K_J", "PLOTLY_JS_VERSION", "BOOK_PLOTLY_SRC", "plotly_html"]
