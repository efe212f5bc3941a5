r"""The θ grids on which minima and turning points are bracketed, and V on them."""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .formulas import V, V_from_n_form, n_form

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["theta_grid", "THETA_GRID", "ATLAS_GRID", "GRIDS", "grid_coefficients", "V_on_grid"]


def theta_grid(near_start: float, near_stop: float, n_near: int, n_mid: int) -> NDArray:
    r"""A θ grid [rad] for bracketing: uniform in the interior, geometric towards both poles.

    ``n_near`` geometric points on :math:`[\theta_a, \theta_b]` =
    [``near_start``, ``near_stop``] and their mirror images :math:`\pi - \theta`, and
    ``n_mid`` uniform points on :math:`[\theta_b, \pi - \theta_b]`; sorted, without
    duplicates and without the poles themselves.

    Parameters
    ----------
    near_start, near_stop : float
        [rad], :math:`0 < \theta_a < \theta_b < \pi/2`.
    n_near, n_mid : int
        Numbers of points.

    Returns
    -------
    ndarray, shape (2 n_near + n_mid - 2,)
        Increasing, in (0, π).

    Raises
    ------
    ValueError
        If the bounds are not ordered as above.

    Examples
    --------
    >>> g = theta_grid(1e-6, 0.05, 24, 73)
    >>> g.size, bool(g[0] == 1e-6), bool(np.all(np.diff(g) > 0))
    (119, True, True)
    """
    if not 0.0 < near_start < near_stop < np.pi / 2:
        raise ValueError("theta_grid needs 0 < near_start < near_stop < pi/2")
    near = np.geomspace(near_start, near_stop, n_near)
    mid = np.linspace(near_stop, np.pi - near_stop, n_mid)
    return np.unique(np.concatenate([near, mid, np.pi - near]))


#: The θ grid used to bracket minima and turning points (rad), :mod:`ttlib.separation`.
THETA_GRID: NDArray = theta_grid(1e-9, 0.02, 40, 241)

#: The coarser θ grid (rad) on which :mod:`ttlib.atlas` brackets the minima of V before polishing.
ATLAS_GRID: NDArray = theta_grid(1e-6, 0.05, 24, 73)

#: the grids of :func:`grid_coefficients`, by name
GRIDS: dict[str, NDArray] = {"separation": THETA_GRID, "atlas": ATLAS_GRID}


@lru_cache(maxsize=32)
def grid_coefficients(top: "TippeTop", grid: str = "separation") -> tuple[NDArray, ...]:
    r"""The N-form coefficients (:func:`n_form`) of V on one of the θ grids :data:`GRIDS`, cached.

    Parameters
    ----------
    top : TippeTop
    grid : {"separation", "atlas"}
        :data:`THETA_GRID` or :data:`ATLAS_GRID`.

    Returns
    -------
    U, k1, k2, k3, q : ndarray, shape (grid size,)

    Raises
    ------
    ValueError
        For another grid name.
    """
    if grid not in GRIDS:
        raise ValueError(f"grid must be one of {sorted(GRIDS)}, got {grid!r}")
    theta = GRIDS[grid]
    return n_form(top, np.cos(theta), np.sin(theta) ** 2)


def V_on_grid(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> NDArray:
    r"""V on the θ grid ``[0] + THETA_GRID + [pi]`` for each (D, λ).

    In the N form (:func:`V_from_n_form`), accurate to rounding next to the poles also on
    the vertical-rotation lines (the expanded quadratic form is not).

    Parameters
    ----------
    top : TippeTop
    D, lam : array_like, shape (...)
        Routh's and Jellett's integrals [kg m²/s], finite, of one shape.

    Returns
    -------
    ndarray, shape (..., THETA_GRID.size + 2)
        V [J].
    """
    D = np.asarray(D, float)[..., None]
    lam = np.asarray(lam, float)[..., None]
    inner = V_from_n_form(grid_coefficients(top, "separation"), D, lam)
    north = V(top, 1.0, D, lam)
    south = V(top, -1.0, D, lam)
    return np.concatenate([north, inner, south], axis=-1)
