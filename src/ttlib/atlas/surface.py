r"""The minimal surface of the atlas: :math:`E_{\min}(D, \lambda) = \min_\theta V(\cos\theta, D, \lambda)`,
the energy of the precession with those integrals, and every local minimum of V.

V on the fixed θ grid :data:`ttlib.potential.ATLAS_GRID` (a quadratic form in (λ, D) with
θ-only coefficients: three multiply-adds per point), then safeguarded Newton steps on
:math:`dV/d\theta = 0` with the complex-step derivative (exact to rounding).
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import potential as P
from ..potential import ATLAS_GRID, dV_dtheta
from ..validation import check_finite

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["CHUNK", "minimal_surface", "local_minima"]


#: rows of (D, λ) evaluated together by :func:`minimal_surface`
CHUNK = 1024


#: the grid columns evaluated in the expanded quadratic form (a fast matrix product) form
#: one contiguous block; the others, within 0.05 rad of a pole, are evaluated in the
#: N form of :func:`ttlib.potential.n_form` (accurate there)
_MID_COLUMNS = np.flatnonzero((ATLAS_GRID >= 0.05) & (ATLAS_GRID <= np.pi - 0.05))
_MID = slice(int(_MID_COLUMNS[0]), int(_MID_COLUMNS[-1]) + 1)
_NEAR = np.r_[0:_MID.start, _MID.stop:ATLAS_GRID.size]


@lru_cache(maxsize=32)
def _split_coefficients(top: "TippeTop"):
    """:func:`ttlib.potential.grid_coefficients` on the atlas grid, split into the columns
    evaluated as a quadratic form (``[a; b; c]`` and U) and the N-form columns near the poles."""
    coefficients = P.grid_coefficients(top, "atlas")
    U, a, b, c = (x[_MID] for x in P.quadratic_coefficients(coefficients))
    return np.stack([a, b, c]), U, tuple(x[_NEAR] for x in coefficients)


def _V_grid(top: "TippeTop", D: NDArray, lam: NDArray) -> NDArray:
    """V on :data:`ATLAS_GRID` for each (D, λ): shape (n, grid size)."""
    abc, U, near = _split_coefficients(top)
    out = np.empty((D.size, ATLAS_GRID.size))
    # V = [lam^2, lam D, D^2] @ [a; b; c] + U away from the poles: one matrix product
    mid = np.stack([lam * lam, lam * D, D * D], axis=1) @ abc
    mid += U
    out[:, _MID] = mid
    # near the poles the N form
    out[:, _NEAR] = P.V_from_n_form(near, D[:, None], lam[:, None])
    return out


def _polish(top, theta, lo, hi, D, lam, max_iterations=30):
    """Safeguarded Newton on dV/dθ = 0 inside [lo, hi]; V'' from a difference of exact V'.

    Works on the still unconverged elements only.
    """
    th = np.array(theta, dtype=float, copy=True)
    lo, hi = np.array(lo, dtype=float, copy=True), np.array(hi, dtype=float, copy=True)
    D = np.broadcast_to(D, th.shape)
    lam = np.broadcast_to(lam, th.shape)
    active = np.arange(th.size)
    eps = np.finfo(float).eps
    for _ in range(max_iterations):
        if active.size == 0:
            break
        t, Da, la = th[active], D[active], lam[active]
        g1 = dV_dtheta(top, t, Da, la)
        # shrink the bracket: V rises to the right of t where g1 > 0
        hi[active] = np.where(g1 > 0, t, hi[active])
        lo[active] = np.where(g1 < 0, t, lo[active])
        # V'' by a forward difference of the exact V' (error ~1e-6 relative: Newton still
        # converges to rounding, one step later at most, at 2 instead of 3 evaluations per step)
        delta = 1e-6 * np.maximum(t, 1e-3)
        g2 = (dV_dtheta(top, t + delta, Da, la) - g1) / delta
        new = t - g1 / np.where(g2 > 0, g2, 1.0)
        converged = (g1 == 0) | ((g2 > 0) & (np.abs(new - t) <= 8 * eps * np.maximum(t, 1.0)))
        bad = ~converged & ((g2 <= 0) | (new <= lo[active]) | (new >= hi[active]))
        th[active] = np.where(g1 == 0, t, np.where(bad, 0.5 * (lo[active] + hi[active]), new))
        active = active[~converged]
    return th


def _candidates(top, D, lam, n_best):
    """Grid local minima (at most n_best per point, lowest first): indices and values."""
    Vg = _V_grid(top, D, lam)
    interior = np.zeros_like(Vg, dtype=bool)
    interior[:, 1:-1] = (Vg[:, 1:-1] <= Vg[:, :-2]) & (Vg[:, 1:-1] <= Vg[:, 2:])
    # the end points count as minima when V falls towards the pole (possible near a vertical ratio)
    interior[:, 0] = Vg[:, 0] <= Vg[:, 1]
    interior[:, -1] = Vg[:, -1] <= Vg[:, -2]
    masked = np.where(interior, Vg, np.inf)
    if n_best > 2:
        order = np.argsort(masked, axis=1)[:, :n_best]
        return order, np.take_along_axis(masked, order, axis=1)
    rows = np.arange(masked.shape[0])
    k1 = np.argmin(masked, axis=1)
    v1 = masked[rows, k1]
    masked[rows, k1] = np.inf
    k2 = np.argmin(masked, axis=1)
    return np.stack([k1, k2], axis=1)[:, :n_best], np.stack([v1, masked[rows, k2]], axis=1)[:, :n_best]


def minimal_surface(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""The minimal surface :math:`E_{\min}(D, \lambda)` [J] and the precession latitude θ_min [rad].

    Vectorised (broadcasting ``D`` and ``lam``).  The global minimum over θ ∈ [0, π]
    of V: the two lowest grid minima (:data:`ATLAS_GRID`) are polished and the
    lower kept; on a vertical-rotation line the pole itself is a candidate.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.

    Returns
    -------
    E_min : ndarray
        :math:`\min_\theta V(\cos\theta, D, \lambda)` [J], the broadcast shape.
    theta_min : ndarray
        The precession latitude θ_min [rad] where it is attained.

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> E, th = minimal_surface(top, 1e-3, 2e-3)
    >>> round(float(E), 9), round(float(th), 6)
    (0.832757903, 1.108629)
    >>> bool(abs(dV_dtheta(top, th, 1e-3, 2e-3)) < 1e-12 * top.mgR)      # a critical point of V
    True
    """
    D = check_finite("D", D)
    lam = check_finite("lam", lam)
    D, lam = np.broadcast_arrays(D, lam)
    shape = D.shape
    Df, lf = D.ravel().astype(float), lam.ravel().astype(float)
    E_out = np.empty(Df.size)
    th_out = np.empty(Df.size)
    g = ATLAS_GRID
    # chunks small enough for the grid (1024 x 121 doubles) to stay in cache and be reused by
    # the allocator: large fresh arrays cost page faults (2x slower at 65536 rows)
    for start in range(0, Df.size, CHUNK):
        sl = slice(start, start + CHUNK)
        Dl, ll = Df[sl], lf[sl]
        order, vals = _candidates(top, Dl, ll, 2)
        best_E = np.full(Dl.size, np.inf)
        best_th = np.zeros(Dl.size)
        # the second-lowest grid minimum is polished only where it might be the global one
        # (its grid value within 10 % of the lowest: a grid value overestimates its well's minimum
        # by ~V'' h^2 / 2, far less than that on this grid)
        second = np.isfinite(vals[:, 1]) & (vals[:, 1] - vals[:, 0] < 0.1 * np.abs(vals[:, 0]))
        for j, rows in ((0, np.arange(Dl.size)), (1, np.flatnonzero(second))):
            if rows.size == 0:
                continue
            k = order[rows, j]
            lo = np.where(k > 0, g[np.maximum(k - 1, 0)], 0.5 * g[0])
            hi = np.where(k < g.size - 1, g[np.minimum(k + 1, g.size - 1)], np.pi - 0.5 * g[0])
            th = _polish(top, g[k], lo, hi, Dl[rows], ll[rows])
            Ev = P.V_theta(top, th, Dl[rows], ll[rows])
            take = Ev < best_E[rows]
            best_E[rows] = np.where(take, Ev, best_E[rows])
            best_th[rows] = np.where(take, th, best_th[rows])
        for pole_theta in (0.0, np.pi):
            Vp = P.V_theta(top, np.full(Dl.size, pole_theta), Dl, ll)
            take = Vp <= best_E          # a tie (a well flat to rounding at the pole) goes to the pole
            best_E = np.where(take, Vp, best_E)
            best_th = np.where(take, pole_theta, best_th)
        E_out[sl] = best_E
        th_out[sl] = best_th
    E_out = E_out.reshape(shape)
    th_out = th_out.reshape(shape)
    return (E_out[()], th_out[()]) if E_out.ndim == 0 else (E_out, th_out)


def local_minima(top: "TippeTop", D: float, lam: float) -> list[tuple[float, float]]:
    r"""Every local minimum of V(cos θ, D, λ) over θ, as (E, θ) pairs sorted by θ.

    This is the way to see every well of V: where the minimal surface folds
    (:mod:`ttlib.atlas.folds`), V has two wells for some (D, λ); the lower one is on the
    minimal surface (:func:`minimal_surface` returns only it) and the other is a second branch
    of precessions with the same (D, λ), and every E above both minima belongs to two motions
    (pick one with ``theta0`` in :func:`ttlib.atlas.classify` or
    :func:`ttlib.separation.turning_points`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : float
        Routh's and Jellett's integrals [kg m²/s].

    Returns
    -------
    list of (float, float)
        ``(E, theta)`` [J, rad] of each local minimum, sorted by θ.

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> [(round(E, 9), round(th, 6)) for E, th in local_minima(top, 1e-3, 2e-3)]
    [(0.832757903, 1.108629)]
    """
    D = float(check_finite("D", D))
    lam = float(check_finite("lam", lam))
    order, vals = _candidates(top, np.array([D]), np.array([lam]), ATLAS_GRID.size)
    g = ATLAS_GRID
    out = []
    for k, v in zip(order[0], vals[0]):
        if not np.isfinite(v):
            break
        if k in (0, g.size - 1):
            # V falls towards the pole: on the pole's vertical-rotation line the pole itself
            # (finite V, dV/dθ = 0 by symmetry) is the minimum; off it V → ∞ and the well is interior
            pole = 0.0 if k == 0 else np.pi
            Vp = float(P.V_theta(top, pole, D, lam))
            if Vp <= v:
                out.append((Vp, pole))
                continue
        lo = g[k - 1] if k > 0 else 0.5 * g[0]
        hi = g[k + 1] if k < g.size - 1 else np.pi - 0.5 * g[0]
        th = float(_polish(top, np.array([g[k]]), np.array([lo]), np.array([hi]),
                           np.array([D]), np.array([lam]))[0])
        out.append((float(P.V_theta(top, th, D, lam)), th))
    # merge duplicates: neighbouring grid minima of one flat well polish to the same point, or
    # (where V is flat to rounding, as at the threshold of the inverted spin) to equal energies
    out.sort(key=lambda p: p[1])
    merged: list[tuple[float, float]] = []
    scale = top.mgR + max((abs(E) for E, _ in out), default=0.0)
    for E, th in out:
        # equal energies are one well only if no barrier separates them (two wells of equal depth,
        # at a Maxwell point of a folded surface, stay two)
        if merged and (abs(th - merged[-1][1]) < 1e-6 or (
                abs(E - merged[-1][0]) <= 1e-13 * scale
                and np.max(P.V_theta(top, np.linspace(merged[-1][1], th, 65), D, lam))
                <= max(E, merged[-1][0]) + 1e-13 * scale)):
            if E < merged[-1][0]:
                merged[-1] = (E, th)
            continue
        merged.append((E, th))
    return merged
