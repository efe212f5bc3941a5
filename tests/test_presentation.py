"""Book-only presentation helpers."""
import pandas as pd

from ttlib.presentation import foundations_table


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
