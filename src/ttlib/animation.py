r"""Animations of the top: the body as the model treats it, frame by frame, as plotly figures.

The model's top is a sphere of radius R whose centre O is at height R above
the table (the sphere touches the plane z = 0 at the contact point
A = O − R ẑ), with the centre of mass at :math:`\mathrm{CM} = O - \alpha R\,\hat 3`
on the symmetry axis :math:`\hat 3` (so that :math:`a = R(\alpha\hat 3 - \hat z)`
points from the centre of mass to A, as in :func:`ttlib.drawing.draw_cross_section`).
:func:`body_geometry` gives these points from a trajectory's centre of mass
and axis; :func:`sphere_wireframe` the sphere as circles of latitude and
meridians about the axis, which tilt with the axis (the spin about the axis,
a symmetry of the sphere, is not drawn).

The figures are plotly figures with frames, a Play and a Pause button and a
slider (:func:`play_controls`), for pages that must stay light:
:func:`frame_indices` decimates the samples, :func:`rounded` rounds the
coordinates to a fixed number of decimals (so the HTML written is short and the
same on every machine), and each frame updates only the traces that move.

- :func:`inversion_figure`: the sliding top in 3-D (followed by the camera:
  coordinates relative to the centre's horizontal position, in units of R,
  with the contact track on the table), θ(t) with a moving marker, and the
  rolling state's (D, E) moving over the section λ = λ0 of the atlas (λ is
  conserved by the sliding top, :mod:`ttlib.inversion`).
- :func:`gallery_figure`: the paths of the axis :math:`\hat 3(t)` on the unit
  sphere of the letters of :mod:`ttlib.gallery`, one at a time (buttons), the
  axis moving along them.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Mapping

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:  # pragma: no cover
    import plotly.graph_objects as go

    from .gallery import Realisation
    from .sliding import SlidingTrajectory
    from .top import TippeTop

__all__ = ["frame_indices", "rounded", "body_geometry", "sphere_wireframe", "play_controls",
           "inversion_figure", "gallery_figure"]

_Z = np.array([0.0, 0.0, 1.0])
#: decimals of the coordinates written into a figure (lengths in units of R, angles in rad)
DECIMALS = 3


def frame_indices(n_samples: int, n_frames: int) -> NDArray:
    """Indices of ``n_frames`` samples out of ``n_samples``, evenly spaced, first and last included.

    Parameters
    ----------
    n_samples : int
        Number of samples of the trajectory, ≥ 2.
    n_frames : int
        Number of frames wanted, 2 ≤ ``n_frames`` ≤ ``n_samples``.

    Returns
    -------
    ndarray of int
        ``n_frames`` indices, strictly increasing, from 0 to ``n_samples - 1``.

    Raises
    ------
    ValueError
        If ``n_frames`` is not an integer between 2 and ``n_samples``.

    Examples
    --------
    >>> frame_indices(11, 6).tolist()
    [0, 2, 4, 6, 8, 10]
    >>> frame_indices(5, 7)
    Traceback (most recent call last):
    ...
    ValueError: n_frames must be an integer between 2 and n_samples = 5, got 7
    """
    if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)) or n_samples < 2:
        raise ValueError(f"n_samples must be an integer >= 2, got {n_samples!r}")
    if (isinstance(n_frames, bool) or not isinstance(n_frames, (int, np.integer))
            or not 2 <= n_frames <= n_samples):
        raise ValueError(f"n_frames must be an integer between 2 and n_samples = {n_samples}, got {n_frames!r}")
    return np.round(np.linspace(0, n_samples - 1, int(n_frames))).astype(int)


def rounded(x: ArrayLike, decimals: int = DECIMALS) -> NDArray:
    """``x`` rounded to ``decimals`` decimals, with −0.0 written as 0.0.

    The shortest decimal form of such numbers has at most ``decimals``
    decimals, so a figure's JSON stays short, and values that differ in their
    last bits between machines are written the same (up to a tie at a
    rounding boundary).

    Parameters
    ----------
    x : array_like
        Finite numbers (``nan`` is kept: a gap in a plotly line).
    decimals : int, optional
        Decimals kept, ≥ 0; default ``DECIMALS`` (3).

    Returns
    -------
    ndarray of float

    Raises
    ------
    ValueError
        If ``decimals`` is not a non-negative integer.

    Examples
    --------
    >>> rounded([1.23456, -1e-17, 2.0000000000000004]).tolist()
    [1.235, 0.0, 2.0]
    """
    if isinstance(decimals, bool) or not isinstance(decimals, (int, np.integer)) or decimals < 0:
        raise ValueError(f"decimals must be a non-negative integer, got {decimals!r}")
    return np.round(np.asarray(x, dtype=float), int(decimals)) + 0.0


def _check_path(name: str, x: ArrayLike) -> NDArray:
    arr = np.asarray(x, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.shape[0] < 1:
        raise ValueError(f"{name} must have shape (N, 3) with N >= 1, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def body_geometry(top: "TippeTop", com: ArrayLike, e3: ArrayLike) -> dict[str, NDArray]:
    r"""The points of the model's body from its centre of mass and axis.

    :math:`O = s + \alpha R\hat 3` (the sphere's centre), the contact point
    A, the point of the table z = 0 under O (:math:`A = O - R\hat z` for a
    state of the model), and the ends :math:`O \pm R\hat 3` of the
    symmetry axis through the sphere; for a state of the model (:math:`s_z =
    R(1 - \alpha\cos\theta)`) the centre is at height R and A on the table.

    Parameters
    ----------
    top : TippeTop
        Only ``R`` and ``alpha`` are used.
    com : array_like, shape (N, 3)
        Positions of the centre of mass [m].
    e3 : array_like, shape (N, 3)
        Unit vectors of the symmetry axis [-].

    Returns
    -------
    dict
        ``"centre"``, ``"cm"``, ``"contact"``, ``"axis_top"``,
        ``"axis_bottom"``: arrays of shape (N, 3) [m].

    Raises
    ------
    ValueError
        If ``com`` or ``e3`` is not finite of shape (N, 3), if their shapes
        differ, or if an ``e3`` is not a unit vector (to 1e-9).

    Examples
    --------
    The upright top: the centre of mass αR below the centre, the contact
    under both.

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> g = body_geometry(top, [[0.0, 0.0, top.R * (1 - top.alpha)]], [[0.0, 0.0, 1.0]])
    >>> [round(float(v), 6) for v in g["centre"][0]], g["contact"][0].tolist()
    ([0.0, 0.0, 0.02], [0.0, 0.0, 0.0])
    """
    s = _check_path("com", com)
    n3 = _check_path("e3", e3)
    if s.shape != n3.shape:
        raise ValueError(f"com and e3 must have the same shape, got {s.shape} and {n3.shape}")
    if np.any(np.abs(np.linalg.norm(n3, axis=1) - 1.0) > 1e-9):
        raise ValueError("e3 must be unit vectors (to 1e-9)")
    centre = s + top.alpha * top.R * n3
    contact = centre.copy()
    contact[:, 2] = 0.0
    return {"centre": centre, "cm": s.copy(), "contact": contact,
            "axis_top": centre + top.R * n3, "axis_bottom": centre - top.R * n3}


def _frame_of(e3: NDArray) -> tuple[NDArray, NDArray]:
    """Two unit vectors completing e3 to a right-handed orthonormal frame (continuous away from e3 = ±x)."""
    ref = np.array([1.0, 0.0, 0.0]) if abs(e3[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(e3, ref)
    u /= np.linalg.norm(u)
    return u, np.cross(e3, u)


def sphere_wireframe(top: "TippeTop", centre: ArrayLike, e3: ArrayLike, *, latitudes: int = 3,
                     meridians: int = 4, points: int = 25) -> NDArray:
    r"""The sphere of radius R about ``centre`` as circles of latitude and meridians about ``e3``.

    Latitudes at the polar angles :math:`\pi k/(\mathrm{latitudes}+1)` from
    ``e3``, k = 1 … ``latitudes``; ``meridians`` great half-circles from pole
    to pole.  The lines are separated by a row of ``nan`` (a gap in a plotly
    line).

    Parameters
    ----------
    top : TippeTop
        Only ``R`` is used.
    centre : array_like, shape (3,)
        The sphere's centre [m].
    e3 : array_like, shape (3,)
        The symmetry axis (normalised here).
    latitudes, meridians : int, optional
        Numbers of circles, ≥ 1; defaults 3 and 4.
    points : int, optional
        Points per line, ≥ 3; default 25.

    Returns
    -------
    ndarray, shape (M, 3)
        The points [m], ``nan`` rows between lines;
        M = (latitudes + meridians)·(points + 1).

    Raises
    ------
    ValueError
        If a count is too small, or ``e3`` is zero or not finite.

    Examples
    --------
    Every point lies on the sphere:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> w = sphere_wireframe(top, [0, 0, top.R], [0.6, 0, 0.8])
    >>> ok = ~np.isnan(w[:, 0])
    >>> bool(np.allclose(np.linalg.norm(w[ok] - [0, 0, top.R], axis=1), top.R))
    True
    """
    for name, val, low in (("latitudes", latitudes, 1), ("meridians", meridians, 1), ("points", points, 3)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < low:
            raise ValueError(f"{name} must be an integer >= {low}, got {val!r}")
    c = np.asarray(centre, dtype=float).reshape(3)
    n3 = np.asarray(e3, dtype=float).reshape(3)
    norm = np.linalg.norm(n3)
    if not (np.isfinite(norm) and norm > 0.0):
        raise ValueError(f"e3 must be a finite non-zero vector, got {n3!r}")
    n3 = n3 / norm
    u, v = _frame_of(n3)
    R = top.R
    gap = np.full((1, 3), np.nan)
    lines = []
    phi = np.linspace(0.0, 2 * np.pi, points)
    for k in range(1, latitudes + 1):
        th = np.pi * k / (latitudes + 1)
        ring = (np.cos(th) * n3[None, :] + np.sin(th) * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v))
        lines += [c + R * ring, gap]
    th = np.linspace(0.0, np.pi, points)
    for k in range(meridians):
        ph = 2 * np.pi * k / meridians
        d = np.cos(ph) * u + np.sin(ph) * v
        arc = np.cos(th)[:, None] * n3 + np.sin(th)[:, None] * d
        lines += [c + R * arc, gap]
    return np.vstack(lines)


def play_controls(frame_names: list[str], duration_ms: int = 80, *, prefix: str = "t = ",
                  redraw: bool = True) -> dict[str, list]:
    """Layout entries of a Play and a Pause button and a slider over the frames.

    Parameters
    ----------
    frame_names : list of str
        The frames' names, in order (the slider's labels).
    duration_ms : int, optional
        Time per frame while playing [ms], ≥ 1; default 80.
    prefix : str, optional
        Text before the slider's current label.
    redraw : bool, optional
        Redraw the figure at each frame (needed by 3-D scenes); default true.

    Returns
    -------
    dict
        ``{"updatemenus": [...], "sliders": [...]}`` for ``fig.update_layout``.

    Raises
    ------
    ValueError
        If there are fewer than 2 frames or ``duration_ms`` < 1.

    Examples
    --------
    >>> c = play_controls(["0", "1", "2"])
    >>> [b["label"] for b in c["updatemenus"][0]["buttons"]], len(c["sliders"][0]["steps"])
    (['Play', 'Pause'], 3)
    """
    if len(frame_names) < 2:
        raise ValueError(f"frame_names must name at least 2 frames, got {len(frame_names)}")
    if isinstance(duration_ms, bool) or not isinstance(duration_ms, (int, np.integer)) or duration_ms < 1:
        raise ValueError(f"duration_ms must be an integer >= 1, got {duration_ms!r}")
    play = {"frame": {"duration": int(duration_ms), "redraw": redraw}, "fromcurrent": True,
            "transition": {"duration": 0}, "mode": "immediate"}
    pause = {"frame": {"duration": 0, "redraw": False}, "transition": {"duration": 0}, "mode": "immediate"}
    buttons = [{"label": "Play", "method": "animate", "args": [None, play]},
               {"label": "Pause", "method": "animate", "args": [[None], pause]}]
    steps = [{"label": name, "method": "animate",
              "args": [[name], {"frame": {"duration": 0, "redraw": redraw}, "mode": "immediate",
                                "transition": {"duration": 0}}]} for name in frame_names]
    return {"updatemenus": [{"type": "buttons", "direction": "left", "showactive": False, "x": 0.0, "y": 0.0,
                             "xanchor": "left", "yanchor": "top", "pad": {"t": 40, "r": 10},
                             "buttons": buttons}],
            "sliders": [{"active": 0, "x": 0.16, "len": 0.84, "y": 0.0, "yanchor": "top", "pad": {"t": 30},
                         "currentvalue": {"prefix": prefix}, "steps": steps}]}


def _line(points: NDArray, scale: float) -> dict[str, list]:
    p = rounded(points / scale)
    return {"x": p[:, 0].tolist(), "y": p[:, 1].tolist(), "z": p[:, 2].tolist()}


def inversion_figure(top: "TippeTop", traj: "SlidingTrajectory", D: ArrayLike, E: ArrayLike,
                     E_min: tuple[ArrayLike, ArrayLike], *, n_frames: int = 80, track_s: float = 1.0,
                     duration_ms: int = 80) -> "go.Figure":
    r"""The sliding top in 3-D, θ(t) and its rolling state on the atlas, animated.

    Top, over the whole width (the larger part of the figure, so that the
    body reads at page width): the sphere (:func:`sphere_wireframe`), its
    centre of mass (red), the symmetry axis with the end :math:`+\hat 3`
    marked, the contact point and its track over the last ``track_s`` seconds
    on the table, all in units of R, relative to the horizontal position of
    the sphere's centre (the camera follows the top), in a box of ±1.5 R.
    Bottom left: θ(t) with a marker at the frame's time.  Bottom right: the
    rolling state's (D, E) of
    :func:`ttlib.inversion.rolling_integrals` over the minimal surface
    :math:`E_{\min}(D, \lambda_0)` (λ is conserved), with a marker.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    traj : SlidingTrajectory
        The motion (``t``, ``theta``, ``com``, ``e3``, ``lam``), N samples.
    D, E : array_like, shape (N,)
        Routh's integral [kg m²/s] and energy [J] of the rolling state at each sample.
    E_min : tuple of array_like
        ``(D_grid, E_min(D_grid, λ0))`` [kg m²/s, J]: the section of the
        minimal surface drawn under the path.
    n_frames : int, optional
        Frames of the animation (:func:`frame_indices`); default 80.
    track_s : float, optional
        Length of the drawn contact track [s], > 0; default 1.
    duration_ms : int, optional
        Time per frame while playing [ms]; default 80.

    Returns
    -------
    plotly.graph_objects.Figure
        With ``n_frames`` frames named by their time, and :func:`play_controls`.

    Raises
    ------
    ValueError
        If ``D`` or ``E`` does not have one entry per sample, ``track_s`` is
        not positive, and the errors of :func:`frame_indices` and
        :func:`body_geometry`.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib import inversion
    >>> tr = inversion.simulate_inversion(top, np.linspace(0.0, 1.0, 51))
    >>> D, lam, E = inversion.rolling_integrals(top, tr)
    >>> fig = inversion_figure(top, tr, D, E, (D, E), n_frames=5)
    >>> len(fig.frames), [b.label for b in fig.layout.updatemenus[0].buttons]
    (5, ['Play', 'Pause'])
    """
    import plotly.graph_objects as go
    from plotly.subplots import make_subplots

    t = np.asarray(traj.t, dtype=float)
    n = t.size
    D = np.asarray(D, dtype=float)
    E = np.asarray(E, dtype=float)
    if D.shape != (n,) or E.shape != (n,):
        raise ValueError(f"D and E must have one entry per sample ({n}), got shapes {D.shape} and {E.shape}")
    if not track_s > 0:
        raise ValueError(f"track_s must be positive, got {track_s!r}")
    idx = frame_indices(n, n_frames)
    sub = np.zeros(n, dtype=bool)          # the track's samples: 10 per frame
    sub[frame_indices(n, min(n, 10 * (int(n_frames) - 1) + 1))] = True
    geo = body_geometry(top, traj.com, traj.e3)
    R = top.R
    lam0 = float(traj.lam[0])
    mgR = top.mgR
    box = 1.5                              # half-width of the drawn table [R]; the body reaches R from O
    zoom = 1.7                             # the scene's scale (plotly's aspectratio of the x axis)

    fig = make_subplots(rows=2, cols=2, row_heights=[0.66, 0.34], horizontal_spacing=0.12,
                        vertical_spacing=0.08,
                        specs=[[{"type": "scene", "colspan": 2}, None], [{"type": "xy"}, {"type": "xy"}]],
                        subplot_titles=("", "inclination", "the rolling state on the atlas"))

    def body_traces(k: int) -> list[dict]:
        shift = np.array([geo["centre"][k, 0], geo["centre"][k, 1], 0.0])
        wire = sphere_wireframe(top, geo["centre"][k] - shift, traj.e3[k], points=17)
        axis = np.vstack([geo["axis_bottom"][k], geo["axis_top"][k]]) - shift
        recent = sub & (t <= t[k]) & (t >= t[k] - track_s)
        track = geo["contact"][recent] - shift
        track[np.hypot(track[:, 0], track[:, 1]) > box * R] = np.nan
        return [_line(wire, R), _line(axis, R), _line((geo["cm"][k] - shift)[None, :], R),
                _line((geo["axis_top"][k] - shift)[None, :], R), _line(track, R),
                _line((geo["contact"][k] - shift)[None, :], R)]

    styles = [dict(mode="lines", line=dict(color="#4c72b0", width=3), name="sphere of radius R"),
              dict(mode="lines", line=dict(color="black", width=5), name="symmetry axis"),
              dict(mode="markers", marker=dict(color="#c44e52", size=6), name="centre of mass"),
              dict(mode="markers", marker=dict(color="black", size=4, symbol="diamond"), name="end +3̂ (stem)"),
              dict(mode="lines", line=dict(color="#dd8452", width=4), name=f"contact track, last {track_s:g} s"),
              dict(mode="markers", marker=dict(color="#dd8452", size=5), name="contact point")]
    first = body_traces(int(idx[0]))
    table = np.linspace(-box, box, 2)
    fig.add_trace(go.Surface(x=table, y=table, z=np.zeros((2, 2)), showscale=False, opacity=0.35,
                             colorscale=[[0, "#bbbbbb"], [1, "#bbbbbb"]], hoverinfo="skip", name="table",
                             showlegend=False), row=1, col=1)
    for data, style in zip(first, styles):
        fig.add_trace(go.Scatter3d(**data, **style, showlegend=False), row=1, col=1)
    body_ids = list(range(1, 1 + len(styles)))

    fine = frame_indices(n, min(n, 600))
    fig.add_trace(go.Scatter(x=rounded(t[fine]).tolist(), y=rounded(traj.theta[fine]).tolist(), mode="lines",
                             line=dict(color="#4c72b0", width=1.5), showlegend=False,
                             name="θ(t)"), row=2, col=1)
    fig.add_trace(go.Scatter(x=rounded(np.asarray(E_min[0]) / lam0).tolist(),
                             y=rounded(np.asarray(E_min[1]) / mgR).tolist(), mode="lines",
                             line=dict(color="black", width=1.5), showlegend=False,
                             name="minimal surface"), row=2, col=2)
    fig.add_trace(go.Scatter(x=rounded(D[fine] / lam0).tolist(), y=rounded(E[fine] / mgR).tolist(), mode="lines",
                             line=dict(color="#55a868", width=1.5), showlegend=False,
                             name="rolling state"), row=2, col=2)
    marker = dict(mode="markers", marker=dict(color="#c44e52", size=9), showlegend=False)
    k0 = int(idx[0])
    fig.add_trace(go.Scatter(x=[rounded(t[k0])], y=[rounded(traj.theta[k0])], **marker, name="now"),
                  row=2, col=1)
    fig.add_trace(go.Scatter(x=[rounded(D[k0] / lam0)], y=[rounded(E[k0] / mgR)], **marker, name="now"),
                  row=2, col=2)
    n_body = 1 + len(styles)
    marker_ids = [n_body + 3, n_body + 4]

    names = [f"{t[k]:.2f} s" for k in idx]
    frames = []
    for name, k in zip(names, idx):
        k = int(k)
        data = [go.Scatter3d(**d) for d in body_traces(k)]
        data += [go.Scatter(x=[float(rounded(t[k]))], y=[float(rounded(traj.theta[k]))]),
                 go.Scatter(x=[float(rounded(D[k] / lam0))], y=[float(rounded(E[k] / mgR))])]
        frames.append(go.Frame(name=name, data=data, traces=body_ids + marker_ids))
    fig.frames = frames
    ax3 = dict(range=[-box, box], dtick=1.0, showbackground=False, title="")
    controls = play_controls(names, duration_ms)
    controls["updatemenus"][0]["pad"] = {"t": 75, "r": 10}     # below the x-axis titles of the plots
    controls["sliders"][0].update(pad={"t": 65}, x=0.2, len=0.8)   # its label clear of the buttons
    fig.update_layout(
        width=730, height=860, margin=dict(l=10, r=10, t=30, b=130),
        scene=dict(xaxis={**ax3, "title": "x/R"}, yaxis={**ax3, "title": "y/R"},
                   zaxis=dict(range=[-0.05, 2.2], showbackground=False, title=""),
                   aspectmode="manual",      # scaled up: in an orthographic scene the aspect ratio is the zoom
                   aspectratio=dict(x=zoom, y=zoom, z=zoom * 2.25 / (2 * box)),
                   camera=dict(eye=dict(x=1.3, y=-1.3, z=0.6), projection=dict(type="orthographic"))),
        **controls)
    fig.update_xaxes(title_text="t [s]", row=2, col=1)
    fig.update_yaxes(title_text="θ [rad]", row=2, col=1)
    fig.update_xaxes(title_text="D / λ₀", row=2, col=2)
    fig.update_yaxes(title_text="E / mgR", row=2, col=2)
    return fig


def gallery_figure(realisations: Mapping[str, "Realisation"], *, n_frames: int = 60,
                   duration_ms: int = 80) -> "go.Figure":
    r"""The axis paths of the gallery's letters on the unit sphere, animated, one letter at a time.

    Each letter's path :math:`\hat 3(t)` over its whole simulated motion, with
    a marker for the axis that moves along it; all letters move together,
    frame k showing each at the fraction k/(n_frames − 1) of its own
    duration.  Buttons show one letter (or all).

    Parameters
    ----------
    realisations : mapping
        Letter -> :class:`ttlib.gallery.Realisation` (its ``trajectory.e3``).
    n_frames : int, optional
        Frames (each letter's trajectory needs at least that many samples); default 60.
    duration_ms : int, optional
        Time per frame while playing [ms]; default 80.

    Returns
    -------
    plotly.graph_objects.Figure
        With ``n_frames`` frames and :func:`play_controls`.

    Raises
    ------
    ValueError
        If ``realisations`` is empty, and the errors of :func:`frame_indices`.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib import gallery
    >>> r = gallery.realise(top, *gallery.letter_points(top)["a"], periods=1.0, samples=40)
    >>> fig = gallery_figure({"a": r}, n_frames=10)
    >>> len(fig.frames), len(fig.data)
    (10, 4)
    """
    import plotly.graph_objects as go

    if not realisations:
        raise ValueError("realisations must hold at least one letter")
    letters = list(realisations)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    fig = go.Figure()
    fig.add_trace(go.Surface(x=rounded(np.cos(u) * np.sin(v), 2), y=rounded(np.sin(u) * np.sin(v), 2),
                             z=rounded(np.cos(v), 2), showscale=False, opacity=0.15, hoverinfo="skip",
                             colorscale=[[0, "#999999"], [1, "#999999"]], name="unit sphere"))
    fig.add_trace(go.Scatter3d(x=[0, 0], y=[0, 0], z=[-1.15, 1.15], mode="lines+text", text=["", "z"],
                               line=dict(color="black", width=2), showlegend=False, hoverinfo="skip"))
    colours = ["#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860", "#da8bc3", "#8c8c8c"]
    per_letter, idxs = [], []
    for k, letter in enumerate(letters):
        e3 = np.asarray(realisations[letter].trajectory.e3, dtype=float)
        idx = frame_indices(e3.shape[0], n_frames)
        idxs.append(idx)
        path = rounded(e3)
        col = colours[k % len(colours)]
        fig.add_trace(go.Scatter3d(x=path[:, 0].tolist(), y=path[:, 1].tolist(), z=path[:, 2].tolist(),
                                   mode="lines", line=dict(color=col, width=4), name=f"{letter}: axis path"))
        p0 = path[idx[0]]
        fig.add_trace(go.Scatter3d(x=[0, p0[0]], y=[0, p0[1]], z=[0, p0[2]], mode="lines+markers",
                                   line=dict(color=col, width=6), marker=dict(size=[0, 6], color=col),
                                   name=f"{letter}: axis now", showlegend=False))
        per_letter.append((len(fig.data) - 2, len(fig.data) - 1))
    moving = [m for _, m in per_letter]
    frames = []
    for f in range(n_frames):
        data = []
        for letter, idx in zip(letters, idxs):
            p = rounded(realisations[letter].trajectory.e3[idx[f]])
            data.append(go.Scatter3d(x=[0, float(p[0])], y=[0, float(p[1])], z=[0, float(p[2])]))
        frames.append(go.Frame(name=f"{f / (n_frames - 1):.2f}", data=data, traces=moving))
    fig.frames = frames
    n = len(fig.data)

    def visible(show: list[str]) -> list[bool]:
        vis = [True, True] + [False] * (n - 2)
        for letter, (a, b) in zip(letters, per_letter):
            if letter in show:
                vis[a] = vis[b] = True
        return vis

    buttons = [{"label": letter, "method": "restyle", "args": [{"visible": visible([letter])}]}
               for letter in letters]
    buttons.append({"label": "all", "method": "restyle", "args": [{"visible": visible(letters)}]})
    for trace, vis in zip(fig.data, visible([letters[0]])):
        trace.visible = vis
    controls = play_controls([fr.name for fr in frames], duration_ms, prefix="fraction of the motion: ")
    controls["updatemenus"].append({"type": "buttons", "direction": "left", "active": 0, "x": 0.0, "y": 1.08,
                                    "xanchor": "left", "yanchor": "bottom", "buttons": buttons,
                                    "showactive": True})
    ax = dict(range=[-1.15, 1.15], showbackground=False, showticklabels=False, title="")
    fig.update_layout(width=730, height=560, margin=dict(l=10, r=10, t=50, b=90),
                      scene=dict(xaxis=ax, yaxis=ax, zaxis=ax, aspectmode="cube",
                                 camera=dict(eye=dict(x=1.4, y=-1.4, z=0.6))),
                      legend=dict(x=0.8, y=0.95), **controls)
    return fig
