r"""Figures of the top itself: its cross-section with the frames, and paths of its axis on the unit sphere."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from mpl_toolkits.mplot3d.axes3d import Axes3D

    from .top import TippeTop

__all__ = ["draw_cross_section", "draw_axis_path"]


def draw_cross_section(ax: "Axes", top: "TippeTop", theta: float = 0.5) -> None:
    r"""Draw the paper's Fig. 1: the top in the vertical plane through its axis.

    Shows the sphere (radius :math:`R`) with its geometric centre O, the
    centre of mass CM at distance :math:`\alpha R` from O, on the side
    opposite to :math:`\hat 3` (so that :math:`a = R(\alpha\hat 3 - \hat z)`
    points from CM to the contact point), the stem along :math:`+\hat 3`, the contact
    point A, the vectors :math:`\hat 1, \hat 3, \hat z`, :math:`a = R(\alpha\hat 3 - \hat z)`
    and the inclination :math:`\theta`.  Lengths are in units of :math:`R`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2-D axes to draw into (its limits are set and its axis turned off).
    top : TippeTop
        Only ``alpha`` is used.
    theta : float, optional
        Inclination of the symmetry axis [rad]; default 0.5.

    See Also
    --------
    draw_axis_path : The path of the axis on the unit sphere.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from ttlib.top import DEFAULT_TOP
    >>> fig, ax = plt.subplots()
    >>> draw_cross_section(ax, DEFAULT_TOP, theta=0.6)
    >>> [float(x) for x in ax.get_xlim()], ax.axison
    ([-1.6, 1.6], False)
    >>> plt.close(fig)
    """
    from matplotlib.patches import Arc, Circle

    al = top.alpha
    O = np.array([0.0, 1.0])
    e3 = np.array([np.sin(theta), np.cos(theta)])
    e1 = np.array([np.cos(theta), -np.sin(theta)])
    cm = O - al * e3
    A = np.array([0.0, 0.0])
    ax.axhline(0.0, color="0.3", lw=1.5)
    ax.fill_between([-1.6, 1.6], -0.15, 0.0, color="0.9", zorder=0)
    ax.add_patch(Circle(O, 1.0, fill=False, lw=1.5, color="C0"))
    # the stem of a real tippe top sits on +e3, at the end away from the centre of mass
    ax.plot(*np.c_[O + 0.9 * e3, O + 1.3 * e3], color="C0", lw=6, solid_capstyle="round")
    ax.plot(*np.c_[O - 1.3 * e3, O + 1.25 * e3], color="0.4", lw=0.8, ls="--")
    ax.plot([0, 0], [0, 2.1], color="0.6", lw=0.8, ls=":")

    def arrow(p, v, label, color, off=(0.05, 0.05)):
        ax.annotate("", xy=p + v, xytext=p,
                    arrowprops=dict(arrowstyle="->", color=color, lw=1.6))
        ax.text(*(p + v + np.array(off)), label, color=color, fontsize=12)

    arrow(cm, 0.6 * e3, r"$\hat{3}$", "C3")
    arrow(cm, 0.6 * e1, r"$\hat{1}$", "C3", off=(0.03, -0.12))
    arrow(cm, np.array([0.0, 0.6]), r"$\hat{z}$", "k", off=(-0.12, 0.05))
    arrow(cm, A - cm, r"$a$", "C2", off=(0.05, 0.35))
    for p, name, off in ((O, "O", (-0.15, -0.05)), (cm, "CM", (0.06, -0.14)), (A, "A", (0.05, 0.05))):
        ax.plot(*p, "ko", ms=4)
        ax.text(*(p + np.array(off)), name, fontsize=11)
    ax.add_patch(Arc(O, 1.5, 1.5, theta1=90 - np.degrees(theta), theta2=90, color="k"))
    ax.text(*(O + 0.82 * np.array([np.sin(theta / 2), np.cos(theta / 2)])), r"$\theta$", fontsize=12)
    ax.text(*(O - 0.5 * al * e3 + np.array([-0.3, 0.0])), r"$\alpha R$", fontsize=10)
    ax.set_aspect("equal")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-0.15, 2.45)
    ax.axis("off")


def draw_axis_path(ax: "Axes3D", e3: ArrayLike, *, color: str = "C0", sphere: bool = True,
                   **kwargs: Any) -> None:
    r"""Draw the path of the symmetry axis :math:`\hat 3(t)` on the unit sphere.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        A 3-D axes (``projection="3d"``).
    e3 : array_like, shape (N, 3)
        Unit vectors along the path [-].
    color : str, optional
        Matplotlib colour of the path; default ``"C0"``.
    sphere : bool, optional
        Also draw a wire-frame unit sphere with its poles; default true.
    **kwargs
        Passed to ``ax.plot``.

    Raises
    ------
    ValueError
        If ``e3`` does not have shape (N, 3).

    See Also
    --------
    draw_cross_section : The top itself.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> ax = fig.add_subplot(projection="3d")
    >>> u = np.linspace(0.0, 2 * np.pi, 50)
    >>> circle = np.stack([0.6 * np.cos(u), 0.6 * np.sin(u), 0.8 + 0 * u], axis=1)
    >>> draw_axis_path(ax, circle, color="C1", lw=2)
    >>> len(ax.lines)
    1
    >>> draw_axis_path(ax, circle.T)
    Traceback (most recent call last):
    ...
    ValueError: e3 must have shape (N, 3), got (3, 50)
    >>> plt.close(fig)
    """
    e3 = np.asarray(e3, float)
    if e3.ndim != 2 or e3.shape[1] != 3:
        raise ValueError(f"e3 must have shape (N, 3), got {e3.shape}")
    if sphere:
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 37), np.linspace(0, np.pi, 19))
        ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v),
                          color="0.85", lw=0.4)
        ax.scatter([0, 0], [0, 0], [1, -1], color="k", s=8)
    ax.plot(e3[:, 0], e3[:, 1], e3[:, 2], color=color, **kwargs)
    if np.ptp(e3, axis=0).max() < 1e-6:      # a stationary axis (vertical rotation): mark the point
        ax.scatter(*e3[-1], color=color, s=30)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(-1, 1)
    ax.set_axis_off()
