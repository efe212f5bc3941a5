"""ttlib.presentation.dataframe_table: the book's HTML tables from DataFrames."""
import pandas as pd

from ttlib.presentation import dataframe_table


def test_table_has_no_index_the_theme_class_and_a_reproducible_id():
    frame = pd.DataFrame({"quantity": ["T", "D"], "value": ["0.05", "5.1"]}, index=[7, 8])
    html = dataframe_table(frame).to_html()
    again = dataframe_table(frame.copy()).to_html()
    assert html == again                      # the same content gives the same HTML
    assert 'class="dataframe"' in html
    assert ">7<" not in html and ">8<" not in html   # the index is hidden
    assert ">quantity<" in html and ">0.05<" in html


def test_different_tables_get_different_ids_and_the_caption_is_shown():
    a = dataframe_table(pd.DataFrame({"x": [1]})).to_html()
    b = dataframe_table(pd.DataFrame({"x": [2]}), caption="fitted order 0.997").to_html()
    id_a = a.split('<table id="', 1)[1].split('"', 1)[0]
    id_b = b.split('<table id="', 1)[1].split('"', 1)[0]
    assert id_a != id_b
    assert "<caption>fitted order 0.997</caption>" in b
    assert "<caption>" not in a
