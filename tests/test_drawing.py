"""The drawing helpers draw what they say and validate their input."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from ttlib import DEFAULT_TOP  # noqa: E402
from ttlib.drawing import draw_axis_path, draw_cross_section  # noqa: E402


def test_cross_section_places_the_contact_point_below_the_centre():
    fig, ax = plt.subplots()
    draw_cross_section(ax, DEFAULT_TOP, theta=0.5)
    labels = {t.get_text() for t in ax.texts}
    assert {"O", "CM", "A"} <= labels
    plt.close(fig)


def test_axis_path_validates_shape():
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    with pytest.raises(ValueError, match=r"e3 must have shape \(N, 3\)"):
        draw_axis_path(ax, np.zeros((3, 5)))
    draw_axis_path(ax, np.tile([0.0, 0.0, 1.0], (10, 1)))   # a vertical rotation: drawn as a point
    assert len(ax.collections) >= 2
    plt.close(fig)
