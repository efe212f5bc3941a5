"""The frames of the animations: the body as the model treats it, decimation, rounding, controls."""
import json

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP, animation, gallery, inversion, simulation
from ttlib.presentation import plotly_html

from conftest import tops

unit = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: np.linalg.norm(v) > 0.1).map(lambda v: np.array(v) / np.linalg.norm(v))


@settings(max_examples=30, deadline=None)
@given(tops(), unit, st.floats(-0.5, 0.5), st.floats(-0.5, 0.5))
def test_sphere_on_the_table_at_the_contact_point(top, e3, sx, sy):
    """For a state of the model (s_z = R(1 - alpha cos theta)) the sphere's centre is at height R, the
    centre of mass at distance alpha R from it against e3, the wireframe never below the table, and the
    contact point is the sphere's lowest point (distance R from the centre, on the table)."""
    com = np.array([[sx, sy, top.R * (1 - top.alpha * e3[2])]])
    g = animation.body_geometry(top, com, e3[None, :])
    centre, contact = g["centre"][0], g["contact"][0]
    assert centre[2] == pytest.approx(top.R, rel=1e-12)
    assert np.allclose(centre - g["cm"][0], top.alpha * top.R * e3, rtol=0, atol=1e-15)
    assert contact[2] == 0.0 and np.linalg.norm(centre - contact) == pytest.approx(top.R, rel=1e-12)
    assert np.allclose(g["axis_top"][0] - centre, top.R * e3) and np.allclose(g["axis_bottom"][0] - centre,
                                                                             -top.R * e3)
    wire = animation.sphere_wireframe(top, centre, e3)
    pts = wire[~np.isnan(wire[:, 0])]
    assert np.allclose(np.linalg.norm(pts - centre, axis=1), top.R, rtol=1e-12)
    assert pts[:, 2].min() >= -1e-12 * top.R


def test_body_on_a_simulated_rolling_motion():
    """Along a simulated rolling motion the centre stays at height R and the contact point moves with the
    rolling constraint's path: the sphere touches the table where the simulation's contact point is."""
    top = DEFAULT_TOP
    traj = simulation.simulate(top, [0.6, 0.0, 0.0, 0.0, 3.0, 60.0], np.linspace(0.0, 0.3, 61))
    g = animation.body_geometry(top, traj.com, traj.e3)
    assert np.allclose(g["centre"][:, 2], top.R, rtol=0, atol=1e-12)
    a = top.R * (top.alpha * traj.e3 - [0.0, 0.0, 1.0])
    assert np.allclose(g["contact"], traj.com + a, rtol=0, atol=1e-12)


def test_frame_indices_and_rounding():
    idx = animation.frame_indices(1001, 80)
    assert idx.size == 80 and idx[0] == 0 and idx[-1] == 1000 and np.all(np.diff(idx) > 0)
    assert np.ptp(np.diff(idx)) <= 1
    assert animation.frame_indices(5, 5).tolist() == [0, 1, 2, 3, 4]
    for n_frames, match in ((1, "between 2 and"), (6, "between 2 and"), (2.0, "between 2 and")):
        with pytest.raises(ValueError, match=match):
            animation.frame_indices(5, n_frames)
    with pytest.raises(ValueError, match=r"^n_samples must be an integer >= 2"):
        animation.frame_indices(1, 2)
    r = animation.rounded([-1e-17, 0.12345, np.nan])
    assert str(r[0]) == "0.0" and r[1] == 0.123 and np.isnan(r[2])
    with pytest.raises(ValueError, match=r"^decimals must be a non-negative integer"):
        animation.rounded([1.0], -1)


def test_geometry_errors():
    top = DEFAULT_TOP
    with pytest.raises(ValueError, match=r"^com must have shape \(N, 3\)"):
        animation.body_geometry(top, [0.0, 0.0, 0.01], [[0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match=r"^com and e3 must have the same shape"):
        animation.body_geometry(top, [[0.0, 0.0, 0.01]] * 2, [[0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match=r"^e3 must be unit vectors"):
        animation.body_geometry(top, [[0.0, 0.0, 0.01]], [[0.0, 0.0, 2.0]])
    with pytest.raises(ValueError, match=r"^e3 must be finite"):
        animation.body_geometry(top, [[0.0, 0.0, 0.01]], [[0.0, np.nan, 1.0]])
    with pytest.raises(ValueError, match=r"^e3 must be a finite non-zero vector"):
        animation.sphere_wireframe(top, [0, 0, top.R], [0, 0, 0])
    with pytest.raises(ValueError, match=r"^points must be an integer >= 3"):
        animation.sphere_wireframe(top, [0, 0, top.R], [0, 0, 1], points=2)
    with pytest.raises(ValueError, match=r"^frame_names must name at least 2 frames"):
        animation.play_controls(["only"])
    with pytest.raises(ValueError, match=r"^duration_ms must be an integer >= 1"):
        animation.play_controls(["a", "b"], 0)


@pytest.fixture(scope="module")
def inversion_fig():
    top = DEFAULT_TOP
    tr = inversion.simulate_inversion(top, np.linspace(0.0, 2.0, 401))
    D, _, E = inversion.rolling_integrals(top, tr)
    return tr, animation.inversion_figure(top, tr, D, E, (D, E), n_frames=20)


def test_inversion_figure_frames(inversion_fig):
    """20 frames at the decimated samples; each frame moves the body and the two markers only; the
    body's lowest drawn point is on or above the table; every slider step names a frame."""
    tr, fig = inversion_fig
    assert len(fig.frames) == 20
    names = [f.name for f in fig.frames]
    assert names[0] == "0.00 s" and names[-1] == "2.00 s"
    steps = fig.layout.sliders[0].steps
    assert [s.args[0][0] for s in steps] == names
    assert [b.label for b in fig.layout.updatemenus[0].buttons] == ["Play", "Pause"]
    for frame in fig.frames:
        assert list(frame.traces) == [1, 2, 3, 4, 5, 6, 10, 11]
        wire_z = np.array(frame.data[0].z, dtype=float)
        assert np.nanmin(wire_z) >= 0.0
        assert frame.data[5].z == (0.0,)              # the contact point is on the table
    theta_marker = [f.data[6].y[0] for f in fig.frames]
    idx = animation.frame_indices(tr.t.size, 20)
    assert np.allclose(theta_marker, tr.theta[idx], atol=6e-4)


def test_figure_json_is_rounded_and_light(inversion_fig):
    """No number in the written figure has more than 3 decimals (the HTML is the same on every machine,
    and light)."""
    _, fig = inversion_fig
    html = plotly_html(fig, "test-inversion")
    numbers = json.loads(fig.to_json())
    def walk(x):
        if isinstance(x, dict):
            for v in x.values():
                yield from walk(v)
        elif isinstance(x, list):
            for v in x:
                yield from walk(v)
        elif isinstance(x, float):
            yield x
    data_numbers = [v for part in (numbers["data"], numbers["frames"]) for v in walk(part)]
    assert data_numbers and all(round(v, 3) == v for v in data_numbers)
    assert len(html) < 200_000


def test_gallery_figure_one_letter_at_a_time():
    top = DEFAULT_TOP
    pts = gallery.letter_points(top)
    rs = {k: gallery.realise(top, *pts[k], periods=1.0, samples=40) for k in ("a", "d")}
    fig = animation.gallery_figure(rs, n_frames=8)
    assert len(fig.frames) == 8 and all(list(f.traces) == [3, 5] for f in fig.frames)
    letters = fig.layout.updatemenus[1].buttons
    assert [b.label for b in letters] == ["a", "d", "all"]
    assert letters[1].args[0]["visible"] == [True, True, False, False, True, True]
    last = fig.frames[-1].data[1]
    assert np.allclose([last.x[1], last.y[1], last.z[1]], rs["d"].trajectory.e3[-1], atol=6e-4)
    with pytest.raises(ValueError, match=r"^realisations must hold at least one letter"):
        animation.gallery_figure({})


def test_inversion_figure_body_panel_over_the_width(inversion_fig):
    """The 3-D body takes the whole width and most of the height, above the two plots; its scene has one
    scale on all three axes (a length of R is as long across as up), and the table reaches past the sphere."""
    _, fig = inversion_fig
    scene = fig.layout.scene
    assert scene.domain.x[0] <= 0.01 and scene.domain.x[1] >= 0.99
    assert scene.domain.y[1] - scene.domain.y[0] > 0.5
    assert max(fig.layout.yaxis.domain[1], fig.layout.yaxis2.domain[1]) < scene.domain.y[0]
    spans = [np.diff(axis.range)[0] for axis in (scene.xaxis, scene.yaxis, scene.zaxis)]
    ratios = [scene.aspectratio.x, scene.aspectratio.y, scene.aspectratio.z]
    np.testing.assert_allclose(np.divide(ratios, spans), ratios[0] / spans[0], rtol=1e-12)
    assert scene.xaxis.range[1] > 1.0 and scene.zaxis.range[1] >= 2.0
