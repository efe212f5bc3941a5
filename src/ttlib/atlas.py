r"""The phase-space atlas: every rolling motion as a point in (D, λ, E).

The admissible set is bounded below by the **minimal surface**
:math:`E_{\min}(D, \lambda) = \min_\theta V(\cos\theta, D, \lambda)`, the energy of
the precession (θ ≡ θ_min) with those integrals.  Above it, every triple is a
nutation between the turning latitudes θ1 ≤ θ2, of one of three kinds, decided
by the sign of :math:`\dot\varphi \propto N(\theta) = \lambda + (\alpha-\cos\theta)D/\sqrt{d}`
at the turning points: *waves* (same sign), *cusps* (zero at one of them),
*loops* (opposite signs).

The minimal surface is computed without a general-purpose minimiser: V is a
quadratic form in (λ, D) whose coefficients depend on θ only
(:func:`ttlib.separation.V_coefficients`), so V on a fixed θ grid costs three
multiply-adds per point; each grid minimum is then polished by safeguarded
Newton steps on :math:`dV/d\theta = 0`, with the derivative taken by the
complex step (exact to rounding).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import separation as S

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["ATLAS_GRID", "V_theta_complex", "dV_dtheta", "minimal_surface", "local_minima",
           "Classification", "classify", "KINDS"]


def _atlas_grid() -> NDArray:
    near = np.geomspace(1e-6, 0.05, 24)
    mid = np.linspace(0.05, np.pi - 0.05, 73)
    return np.unique(np.concatenate([near, mid, np.pi - near]))


#: θ grid (rad) on which the minima of V are bracketed before polishing.
ATLAS_GRID: NDArray = _atlas_grid()


@lru_cache(maxsize=32)
def _grid_coefficients(top: "TippeTop"):
    return S._coefficients(top, np.cos(ATLAS_GRID), np.sin(ATLAS_GRID) ** 2)


def V_theta_complex(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    """V(cos θ, D, λ) for complex θ (the same formula, analytically continued), for complex-step derivatives."""
    theta = np.asarray(theta, dtype=complex)
    U, a, b, c = S._coefficients(top, np.cos(theta), np.sin(theta) ** 2)
    return U + a * lam**2 + b * lam * D + c * D**2


def dV_dtheta(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r""":math:`\partial V(\cos\theta, D, \lambda)/\partial\theta` [J/rad] by the complex step, :math:`\mathrm{Im}\,V(\theta + ih)/h`."""
    h = 1e-30
    theta = np.asarray(theta, dtype=float)
    return np.imag(V_theta_complex(top, theta + 1j * h, D, lam)) / h


def _polish(top, theta, lo, hi, D, lam, max_iterations=30):
    """Safeguarded Newton on dV/dθ = 0 inside [lo, hi]; V'' from differences of exact V'.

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
        delta = 1e-6 * np.maximum(t, 1e-3)
        g2 = (dV_dtheta(top, t + delta, Da, la) - dV_dtheta(top, t - delta, Da, la)) / (2 * delta)
        new = t - g1 / np.where(g2 > 0, g2, 1.0)
        converged = (g1 == 0) | ((g2 > 0) & (np.abs(new - t) <= 8 * eps * np.maximum(t, 1.0)))
        bad = ~converged & ((g2 <= 0) | (new <= lo[active]) | (new >= hi[active]))
        th[active] = np.where(g1 == 0, t, np.where(bad, 0.5 * (lo[active] + hi[active]), new))
        active = active[~converged]
    return th


def _candidates(top, D, lam, n_best):
    """Grid local minima (at most n_best per point, lowest first): indices and values."""
    U, a, b, c = _grid_coefficients(top)
    # V on the grid as one matrix product: [lam^2, lam D, D^2] @ [a; b; c] + U
    Vg = np.stack([lam**2, lam * D, D**2], axis=1) @ np.stack([a, b, c]) + U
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
    """
    D = S._finite("D", D)
    lam = S._finite("lam", lam)
    D, lam = np.broadcast_arrays(D, lam)
    shape = D.shape
    Df, lf = D.ravel().astype(float), lam.ravel().astype(float)
    E_out = np.empty(Df.size)
    th_out = np.empty(Df.size)
    g = ATLAS_GRID
    for start in range(0, Df.size, 65536):
        sl = slice(start, start + 65536)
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
            Ev = S.V_theta(top, th, Dl[rows], ll[rows])
            take = Ev < best_E[rows]
            best_E[rows] = np.where(take, Ev, best_E[rows])
            best_th[rows] = np.where(take, th, best_th[rows])
        for pole_theta in (0.0, np.pi):
            Vp = S.V_theta(top, np.full(Dl.size, pole_theta), Dl, ll)
            take = Vp < best_E
            best_E = np.where(take, Vp, best_E)
            best_th = np.where(take, pole_theta, best_th)
        E_out[sl] = best_E
        th_out[sl] = best_th
    E_out = E_out.reshape(shape)
    th_out = th_out.reshape(shape)
    return (E_out[()], th_out[()]) if E_out.ndim == 0 else (E_out, th_out)


def local_minima(top: "TippeTop", D: float, lam: float) -> list[tuple[float, float]]:
    r"""Every local minimum of V(cos θ, D, λ) over θ, as (E, θ) pairs sorted by θ.

    Where V has two wells, the lower one is on the minimal surface and the
    other is a second branch of precessions with the same (D, λ).
    """
    D = float(S._finite("D", D))
    lam = float(S._finite("lam", lam))
    order, vals = _candidates(top, np.array([D]), np.array([lam]), ATLAS_GRID.size)
    g = ATLAS_GRID
    out = []
    for k, v in zip(order[0], vals[0]):
        if not np.isfinite(v):
            break
        lo = g[k - 1] if k > 0 else 0.5 * g[0]
        hi = g[k + 1] if k < g.size - 1 else np.pi - 0.5 * g[0]
        th = float(_polish(top, np.array([g[k]]), np.array([lo]), np.array([hi]),
                           np.array([D]), np.array([lam]))[0])
        out.append((float(S.V_theta(top, th, D, lam)), th))
    # merge duplicates (neighbouring grid minima of one flat well)
    out.sort(key=lambda p: p[1])
    merged: list[tuple[float, float]] = []
    for E, th in out:
        if merged and abs(th - merged[-1][1]) < 1e-6:
            continue
        merged.append((E, th))
    return merged


KINDS = ("vertical rotation", "precession", "waves", "cusps", "loops", "planar")


def _phi_dot_numerator(top, theta, D, lam):
    r""":math:`N = I_1\dot\varphi\sin^2\theta = \lambda + (\alpha - \cos\theta)D/\sqrt{d}` (regular at the poles)."""
    z = np.cos(theta)
    return lam + (top.alpha - z) * D / np.sqrt(top.gamma + top.beta * (top.alpha - z) ** 2
                                              + top.beta * top.gamma * np.sin(theta) ** 2)


@dataclass(frozen=True)
class Classification:
    """The kind of motion of each triple (arrays of the broadcast shape).

    Attributes
    ----------
    kind : ndarray of str
        One of :data:`KINDS`.
    family : ndarray of str
        ``"D = lambda = 0"`` (planar-pendulum type), ``"D = 0"`` (spherical-pendulum
        type), ``"lambda = 0"``, or ``"generic"``.
    at : ndarray of str
        For cusps and loops, the turning latitude where φ̇ vanishes or where the
        loops sit (``"theta1"`` or ``"theta2"``); else ``""``.
    theta1, theta2 : ndarray
        Turning latitudes [rad] (equal to θ_min for precessions and vertical rotations).
    """

    kind: NDArray
    family: NDArray
    at: NDArray
    theta1: NDArray
    theta2: NDArray


def classify(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike, *,
             rtol: float = 1e-9) -> Classification:
    r"""Classify rolling motions by their integrals (vectorised).

    * E on the minimal surface (to ``rtol`` relative): a precession, or a
      vertical rotation when the minimum sits at a pole;
    * above it: a nutation between θ1 and θ2 whose kind is read off the sign of
      :math:`N(\theta) = \lambda + (\alpha - \cos\theta)D/\sqrt{d}` (∝ φ̇) at the turning points:
      waves if it keeps its sign, cusps if it vanishes (to ``rtol`` of its scale)
      at one of them, loops if it changes sign.  Loops sit at the turning
      latitude where φ̇ has the sign opposite to its mean.  With D = λ = 0,
      φ̇ ≡ 0 and the axis swings in a vertical plane: ``"planar"``.

    Raises
    ------
    ValueError
        If a triple lies below the minimal surface (no motion has it).
    """
    D, lam, E = np.broadcast_arrays(S._finite("D", D), S._finite("lam", lam), S._finite("E", E))
    E_min, th_min = minimal_surface(top, D, lam)
    scale = np.maximum(np.abs(E_min), top.mgR)
    below = E < E_min - rtol * scale
    if np.any(below):
        i = np.flatnonzero(np.atleast_1d(below))[0]
        raise ValueError(f"no motion has these integrals: E = {np.atleast_1d(E)[i]:.12g} J is below the "
                         f"minimal surface, E_min = {np.atleast_1d(E_min)[i]:.12g} J")
    on_surface = E <= E_min + rtol * scale
    kind = np.empty(D.shape, dtype=object)
    at = np.full(D.shape, "", dtype=object)
    th1 = np.array(th_min, dtype=float, copy=True)
    th2 = np.array(th_min, dtype=float, copy=True)
    at_pole = (th_min == 0.0) | (th_min == np.pi)
    kind[on_surface & at_pole] = "vertical rotation"
    kind[on_surface & ~at_pole] = "precession"
    nut = ~on_surface
    if np.any(nut):
        t1, t2 = S.turning_points(top, D[nut], lam[nut], E[nut], theta0=th_min[nut])
        th1[nut], th2[nut] = t1, t2
        N1 = _phi_dot_numerator(top, t1, D[nut], lam[nut])
        N2 = _phi_dot_numerator(top, t2, D[nut], lam[nut])
        nscale = np.maximum(np.abs(lam[nut]) + np.abs(D[nut]) / np.sqrt(top.gamma), 1e-300)
        z1 = np.abs(N1) <= rtol * nscale
        z2 = np.abs(N2) <= rtol * nscale
        k = np.where(z1 | z2, "cusps", np.where(N1 * N2 > 0, "waves", "loops")).astype(object)
        where = np.where(z1, "theta1", np.where(z2, "theta2", "")).astype(object)
        # loops sit where phi_dot is opposite to its dominant sign: the smaller |N|
        loop_at = np.where(np.abs(N1) < np.abs(N2), "theta1", "theta2").astype(object)
        where = np.where(k == "loops", loop_at, where)
        planar = (D[nut] == 0) & (lam[nut] == 0)       # phi_dot = 0 throughout: a swing in a plane
        k = np.where(planar, "planar", k).astype(object)
        where = np.where(planar, "", where).astype(object)
        kind[nut] = k
        at[nut] = where
    family = np.where((D == 0) & (lam == 0), "D = lambda = 0",
                      np.where(D == 0, "D = 0", np.where(lam == 0, "lambda = 0", "generic"))).astype(object)
    return Classification(kind=kind, family=family, at=at, theta1=th1, theta2=th2)
