r"""The phase-space atlas: every rolling motion as a point in (D, λ, E).

The admissible set is bounded below by the **minimal surface**
:math:`E_{\min}(D, \lambda) = \min_\theta V(\cos\theta, D, \lambda)`, the energy of
the precession (θ ≡ θ_min) with those integrals.  Above it, every triple is a
nutation between the turning latitudes θ1 ≤ θ2, of one of three kinds, decided
by the sign of :math:`\dot\varphi \propto N(\theta) = \lambda + (\alpha-\cos\theta)D/\sqrt{d}`
at the turning points: *waves* (same sign), *cusps* (zero at one of them),
*loops* (opposite signs).

On the surface lie the special curves (:func:`special_curves`): the vertical
rotations at θ = 0 and θ = π on the lines :math:`D = r_\pm\lambda`
(:func:`vertical_rotations`; the inverted one only above the spin
:func:`pole_threshold`), the spherical-pendulum type D = 0, the line λ = 0 and
the planar-pendulum point D = λ = 0.  Above it, the **cusp surface**
:math:`E_c(D, \lambda)` (:func:`cusp_surface`) separates waves (below) from
loops (above).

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

from . import potential as P
from . import separation as S
from .integrals import routh_d
from .potential import (  # noqa: F401 - part of the atlas's API
    ATLAS_GRID, V_theta_complex, d2V_dz2, dV_dtheta, dV_dz, h_ratio,
)
from .validation import check_finite

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["ATLAS_GRID", "V_theta_complex", "dV_dtheta", "minimal_surface", "local_minima",
           "Classification", "classify", "KINDS", "pole_curvature", "pole_threshold",
           "VerticalRotations", "vertical_rotations", "h_ratio", "CuspSurface", "cusp_surface",
           "Curve", "special_curves", "MAP_CODES", "kind_map", "well_count",
           "PRECESSION_NODES", "net_precession", "dV_dz", "d2V_dz2"]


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

    Where V has two wells, the lower one is on the minimal surface and the
    other is a second branch of precessions with the same (D, λ).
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
        if merged and (abs(th - merged[-1][1]) < 1e-6 or abs(E - merged[-1][0]) <= 1e-13 * scale):
            if E < merged[-1][0]:
                merged[-1] = (E, th)
            continue
        merged.append((E, th))
    return merged


KINDS = ("vertical rotation", "precession", "waves", "cusps", "loops", "planar", "through a pole")

#: Gauss–Legendre order of :func:`net_precession` (converged to ~1e-12 relative; more nodes only
#: add rounding from E − V near the turning points)
PRECESSION_NODES = 48


def _net_precession(top, D, lam, E, th1, th2):
    x, w = np.polynomial.legendre.leggauss(PRECESSION_NODES)
    u = 0.5 * np.pi * x.astype(np.longdouble)
    D, lam, E, th1, th2 = (np.asarray(a, dtype=np.longdouble)[..., None] for a in (D, lam, E, th1, th2))
    c, h = 0.5 * (th1 + th2), 0.5 * (th2 - th1)
    th = c + h * np.sin(u)
    z, s2 = np.cos(th), np.sin(th) ** 2
    gap = E - P.V_core(top, z, s2, D, lam)
    g = np.asarray(P.g_coeff(top, np.asarray(z, dtype=float)), dtype=np.longdouble)
    phid = _phi_dot_numerator(top, th, D, lam) / (top.I1 * s2)
    f = phid * np.sqrt(g / np.maximum(gap, np.finfo(float).tiny)) * h * np.cos(u)
    return np.asarray(np.pi * (f * w).sum(axis=-1), dtype=float)


def net_precession(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> NDArray:
    r"""The advance of φ over one nutation period [rad], vectorised over triples.

    :math:`\Delta\varphi = 2\int_{\theta_1}^{\theta_2}\dot\varphi\sqrt{g/(E-V)}\,d\theta` with
    :math:`\theta = \bar\theta + \tfrac12(\theta_2-\theta_1)\sin u`, which makes the integrand
    smooth; fixed-order Gauss–Legendre in u (:data:`PRECESSION_NODES`) with E − V in
    ``numpy.longdouble``.  The scalar, adaptive version is
    :func:`ttlib.separation.precession_per_period` (``scipy.integrate.quad`` at 40 digits).

    Raises
    ------
    ValueError
        Below the minimal surface, on it (a precession has no nutation period), or
        for a motion through a pole (φ is undefined there).
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    E_min, th_min = minimal_surface(top, D, lam)
    scale = np.maximum(np.abs(E_min), top.mgR)
    if np.any(E <= E_min + 1e-9 * scale):
        raise ValueError("net_precession needs E above the minimal surface (a nutation), "
                         "got a triple on or below it")
    t1, t2 = S.turning_points(top, D, lam, E, theta0=th_min)
    if np.any((t1 == 0.0) | (t2 == np.pi)):
        raise ValueError("the motion passes through a pole, where phi is undefined")
    out = _net_precession(top, D, lam, E, t1, t2)
    return out[()] if out.ndim == 0 else out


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
    * a band that reaches a pole (only on a vertical-rotation line, to rounding):
      ``"through a pole"``, with ``at`` naming the pole's turning latitude.  Above
      V(pole) the axis passes through the vertical; at E = V(pole), the energy of
      a vertical spin that is *not* the minimum, it is the spin itself or its
      homoclinic nutation, which approaches the pole asymptotically.  With the
      cusp surface, these half-planes separate waves from loops;
    * above it: a nutation between θ1 and θ2 whose kind is read off the sign of
      :math:`N(\theta) = \lambda + (\alpha - \cos\theta)D/\sqrt{d}` (∝ φ̇) at the turning points:
      waves if it keeps its sign, cusps if it vanishes (to ``rtol`` of its scale)
      at one of them, loops if it changes sign.  Loops sit at the turning
      latitude where φ̇ runs against the net precession per period
      (:func:`net_precession`).  With D = λ = 0,
      φ̇ ≡ 0 and the axis swings in a vertical plane: ``"planar"``.

    Raises
    ------
    ValueError
        If a triple lies below the minimal surface (no motion has it).
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    shape = D.shape
    D, lam, E = D.ravel(), lam.ravel(), E.ravel()
    E_min, th_min = (np.atleast_1d(x) for x in minimal_surface(top, D, lam))
    scale = np.maximum(np.abs(E_min), top.mgR)
    below = E < E_min - rtol * scale
    if np.any(below):
        i = np.flatnonzero(np.atleast_1d(below))[0]
        raise ValueError(f"no motion has these integrals: E = {np.atleast_1d(E)[i]:.12g} J is below the "
                         f"minimal surface, E_min = {np.atleast_1d(E_min)[i]:.12g} J")
    return _classify(top, D, lam, E, E_min, th_min, rtol, shape)


def _classify(top, D, lam, E, E_min, th_min, rtol, shape):
    """:func:`classify` on flat arrays of triples on or above their minimal surface (E_min, th_min)."""
    scale = np.maximum(np.abs(E_min), top.mgR)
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
        # within rounding of a vertical-rotation line (|N(pole)| ~ eps) V rises to +inf only
        # ~1e-8 rad from the pole, and the band "ends" there: it reaches the pole
        nscale = np.maximum(np.abs(lam[nut]) + np.abs(D[nut]) / np.sqrt(top.gamma), 1e-300)
        for t, pole in ((t1, 0.0), (t2, np.pi)):
            line = np.abs(_phi_dot_numerator(top, pole, D[nut], lam[nut])) <= 1e-10 * nscale
            t[line & (np.abs(t - pole) < 1e-6)] = pole
        th1[nut], th2[nut] = t1, t2
        N1 = _phi_dot_numerator(top, t1, D[nut], lam[nut])
        N2 = _phi_dot_numerator(top, t2, D[nut], lam[nut])
        z1 = np.abs(N1) <= rtol * nscale
        z2 = np.abs(N2) <= rtol * nscale
        k = np.where(z1 | z2, "cusps", np.where(N1 * N2 > 0, "waves", "loops")).astype(object)
        where = np.where(z1, "theta1", np.where(z2, "theta2", "")).astype(object)
        # loops sit on the turning circle where phi_dot runs against the net precession
        loop_at = np.full(k.shape, "", dtype=object)
        lp = np.flatnonzero((k == "loops") & (t1 > 0.0) & (t2 < np.pi))
        if lp.size:
            idx = np.flatnonzero(nut)[lp]
            dphi = _net_precession(top, D[idx], lam[idx], E[idx], t1[lp], t2[lp])
            # (dphi = 0 exactly, a figure-eight, is not met in practice: the smaller |N| decides then)
            against1 = np.where(dphi != 0, N1[lp] * dphi < 0, np.abs(N1[lp]) < np.abs(N2[lp]))
            loop_at[lp] = np.where(against1, "theta1", "theta2")
        where = np.where(k == "loops", loop_at, where)
        # a band that reaches a pole with E above V(pole) (only on a vertical-rotation line):
        # the axis passes through the vertical with theta_dot != 0 - no turning circle there
        through1, through2 = t1 == 0.0, t2 == np.pi
        through = through1 | through2
        k = np.where(through, "through a pole", k).astype(object)
        where = np.where(through, np.where(through1, "theta1", "theta2"), where).astype(object)
        planar = (D[nut] == 0) & (lam[nut] == 0)       # phi_dot = 0 throughout: a swing in a plane
        k = np.where(planar, "planar", k).astype(object)
        where = np.where(planar, "", where).astype(object)
        kind[nut] = k
        at[nut] = where
    family = np.where((D == 0) & (lam == 0), "D = lambda = 0",
                      np.where(D == 0, "D = 0", np.where(lam == 0, "lambda = 0", "generic"))).astype(object)

    def shaped(x):                       # 0-d arrays for scalar input, as numpy does
        return x.reshape(shape)
    return Classification(kind=shaped(kind), family=shaped(family), at=shaped(at),
                          theta1=shaped(th1), theta2=shaped(th2))


# ----------------------------------------------------------------------------- the vertical rotations
def pole_curvature(top: "TippeTop", pole: int, lam: ArrayLike) -> NDArray:
    r""":math:`\partial^2 V/\partial\theta^2` at the pole on its vertical-rotation line [J/rad²], vectorised over λ.

    On the line :math:`D = r_\pm\lambda` (:func:`ttlib.separation.vertical_ratio`)
    V is finite and even in the distance from the pole, and it is a sum of
    gravity and a part quadratic in λ:
    :math:`V''(\text{pole}) = \pm\alpha mgR + \lambda^2 K_\pm`, with
    :math:`K_\pm = \partial^2_\theta[V(\cdot, r_\pm, 1) - U]` at the pole, computed here by
    Richardson extrapolation of :math:`V'(\theta)/(\theta - \theta_{\rm pole})`
    (the complex-step V' of the stable N form; relative error ~1e-10).

    Parameters
    ----------
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.
    lam : array_like
        Jellett's λ [kg m²/s].
    """
    lam = check_finite("lam", lam)
    r = P.vertical_ratio(top, pole)
    if not np.isfinite(r):
        raise ValueError("alpha = 1: the vertical rotation at theta = 0 has lam = 0; no ratio line")
    return pole * top.alpha * top.mgR + lam**2 * _pole_K(top, pole)


@lru_cache(maxsize=64)
def _pole_K(top: "TippeTop", pole: int) -> float:
    r = P.vertical_ratio(top, pole)
    th0 = 0.0 if pole == 1 else np.pi

    def slope(h):
        th = th0 + pole * h
        kinetic = dV_dtheta(top, th, r, 1.0) - top.mgR * top.alpha * np.sin(th)
        return float(kinetic / (pole * h))
    # slope(h) = K + c1 h^2 + c2 h^4 + ...: two Richardson steps remove the h^2 and h^4 terms
    h = 2e-3
    return (64 * slope(h / 4) - 20 * slope(h / 2) + slope(h)) / 45


def pole_threshold(top: "TippeTop", pole: int) -> float:
    r"""The |λ| above which the vertical rotation at the pole is a minimum of V [kg m²/s].

    :math:`\lambda_c^2 = -(\pm\alpha mgR)/K_\pm` (:func:`pole_curvature`): 0 if the
    pole is a minimum for every spin (θ = 0 for a tippe top), ``inf`` if for none.
    Above it the vertical rotation lies on the minimal surface (the pole is then
    the global minimum: V has a single well, see the atlas chapter); below it, its
    energy V(pole) lies *above* the surface, on the boundary of the nutations that
    reach the pole — an energetically unstable vertical spin.
    """
    K = _pole_K(top, pole)
    grav = pole * top.alpha * top.mgR
    if grav >= 0 and K >= 0:
        return 0.0
    if grav < 0 and K > 0:
        return float(np.sqrt(-grav / K))
    return float("inf")          # K < 0: the spin destabilises; no admissible top found with it


@dataclass(frozen=True)
class VerticalRotations:
    """Vertical rotations at one pole along its line D = r λ (arrays over λ).

    Attributes
    ----------
    pole : int
        +1 (θ = 0) or −1 (θ = π).
    D, lam : ndarray
        The integrals [kg m²/s].
    omega3 : ndarray
        The spin [rad/s], :math:`\\omega_3 = D/(I_3\\sqrt{d(\\pm1)})`.
    E : ndarray
        The energy V(pole) [J].
    on_surface : ndarray of bool
        Whether the pole is the minimum of V (|λ| ≥ :func:`pole_threshold`), i.e. the
        vertical rotation is a point of the minimal surface.
    """

    pole: int
    D: NDArray
    lam: NDArray
    omega3: NDArray
    E: NDArray
    on_surface: NDArray


def vertical_rotations(top: "TippeTop", pole: int, lam: ArrayLike) -> VerticalRotations:
    r"""The vertical rotations at θ = 0 (``pole=+1``) or θ = π (``pole=-1``) with Jellett's λ = ``lam``."""
    lam = np.asarray(check_finite("lam", lam), dtype=float)
    r = P.vertical_ratio(top, pole)
    if not np.isfinite(r):
        raise ValueError("alpha = 1: the vertical rotation at theta = 0 has lam = 0; no ratio line")
    D = r * lam
    E = P.V_theta(top, np.full(lam.shape, 0.0 if pole == 1 else np.pi), D, lam)
    w3 = D / (top.I3 * np.sqrt(routh_d(top, float(pole))))
    return VerticalRotations(pole=pole, D=D, lam=lam, omega3=w3, E=np.asarray(E),
                             on_surface=np.abs(lam) >= pole_threshold(top, pole))


# ----------------------------------------------------------------------------- the cusp surface


@dataclass(frozen=True)
class CuspSurface:
    """Where φ̇ vanishes at a turning latitude: the surface that separates waves from loops.

    Attributes
    ----------
    exists : ndarray of bool
        Whether some latitude has φ̇ = 0 for this (D, λ): :math:`-\\lambda/D \\in [h(1), h(-1)]`.
    theta : ndarray
        The cusp latitude θc [rad], root of :math:`\\lambda + h(\\cos\\theta_c)D = 0`; NaN where
        ``exists`` is False (no such latitude).
    E : ndarray
        The cusp energy :math:`V(\\cos\\theta_c, D, \\lambda)` [J]; ``inf`` where ``exists`` is False
        (no energy gives cusps).
    at : ndarray of str
        ``"theta1"`` if θc lies above the precession latitude (θc < θ_min: the cusps
        sit on the upper turning circle), ``"theta2"`` if below; ``""`` where none.
    """

    exists: NDArray
    theta: NDArray
    E: NDArray
    at: NDArray


def cusp_surface(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> CuspSurface:
    r"""The cusp energy :math:`E_c(D, \lambda)`, vectorised: waves for :math:`E_{\min} < E < E_c`, loops above.

    At :math:`E = E_c` the turning latitude θc has :math:`\dot\theta = \dot\varphi = 0`
    (cusps).  Below :math:`E_c` the band :math:`[\theta_1, \theta_2]` does not reach θc and
    φ̇ keeps its sign; above, it contains θc and φ̇ changes sign (loops).  Since h
    is monotone, θc is unique; it is found by ``brentq``-type bracketing
    (``scipy.optimize.elementwise.find_root``) in z.
    """
    from scipy.optimize import elementwise

    D, lam = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam))
    h_top, h_bottom = float(h_ratio(top, 1.0)), float(h_ratio(top, -1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        target = np.where(D != 0, -lam / np.where(D != 0, D, 1.0), np.inf)
    exists = (D != 0) & (target >= h_top) & (target <= h_bottom)
    theta = np.full(D.shape, np.nan)
    E = np.full(D.shape, np.inf)
    at = np.full(D.shape, "", dtype=object)
    if np.any(exists):
        tg = target[exists]
        res = elementwise.find_root(lambda z, t: h_ratio(top, z) - t,
                                    (np.full(tg.shape, -1.0), np.full(tg.shape, 1.0)), args=(tg,),
                                    tolerances=dict(xatol=4 * np.finfo(float).eps, xrtol=0.0))
        zc = np.clip(res.x, -1.0, 1.0)
        thc = np.arccos(zc)
        theta[exists] = thc
        E[exists] = P.V_theta(top, thc, D[exists], lam[exists])
        _, th_min = minimal_surface(top, D[exists], lam[exists])
        at[exists] = np.where(thc < th_min, "theta1", "theta2")
    return CuspSurface(exists=exists[()], theta=theta[()], E=E[()], at=at[()] if at.ndim else at)


# ----------------------------------------------------------------------------- the special curves
@dataclass(frozen=True)
class Curve:
    """A curve of the atlas: points (D, λ, E) with the precession latitude θ (arrays of one length)."""

    name: str
    D: NDArray
    lam: NDArray
    E: NDArray
    theta: NDArray


def special_curves(top: "TippeTop", D_max: float, lam_max: float, n: int = 201) -> dict[str, Curve]:
    r"""The special curves of the minimal surface inside :math:`|D| \le D_{\max}`, :math:`|\lambda| \le \lambda_{\max}`.

    Returns a dict with

    * ``"theta = 0"``, ``"theta = pi"``: the vertical rotations lying on the
      surface (on the lines :math:`D = r_\pm\lambda`, for θ = π only where
      :math:`|\lambda| \ge \lambda_c`, :func:`pole_threshold`);
    * ``"theta = pi, above"``: the slower inverted vertical rotations, whose energy
      V(π) lies above the surface (each is the unstable end point of nutations
      that reach θ = π);
    * ``"D = 0"`` (spherical-pendulum type) and ``"lambda = 0"``: the minimal
      surface along the two axes;
    * ``"D = lambda = 0"``: the single point :math:`E = mgR(1-\alpha)`, θ = 0.

    Parameters
    ----------
    D_max, lam_max : float
        Half-widths of the (D, λ) window [kg m²/s], positive.
    n : int
        Number of samples along each line (≥ 3).
    """
    if not (np.isfinite(D_max) and D_max > 0):
        raise ValueError(f"D_max must be positive and finite, got {D_max!r}")
    if not (np.isfinite(lam_max) and lam_max > 0):
        raise ValueError(f"lam_max must be positive and finite, got {lam_max!r}")
    if int(n) < 3:
        raise ValueError(f"n must be at least 3, got {n!r}")
    out: dict[str, Curve] = {}
    for pole, name in ((1, "theta = 0"), (-1, "theta = pi")):
        r = P.vertical_ratio(top, pole)
        lim = min(lam_max, D_max / abs(r)) if np.isfinite(r) else 0.0
        vr = vertical_rotations(top, pole, lim * (np.arange(int(n)) - (int(n) - 1) / 2) / ((int(n) - 1) / 2))
        th = np.full(vr.lam.shape, 0.0 if pole == 1 else np.pi)
        on = vr.on_surface
        out[name] = Curve(name, vr.D[on], vr.lam[on], vr.E[on], th[on])
        if pole == -1:
            out[name + ", above"] = Curve(name + ", above", vr.D[~on], vr.lam[~on], vr.E[~on], th[~on])
    # symmetric samples with an exact 0 in the middle for odd n
    unit = (np.arange(int(n)) - (int(n) - 1) / 2) / ((int(n) - 1) / 2)
    lam = lam_max * unit
    E, th = minimal_surface(top, np.zeros_like(lam), lam)
    out["D = 0"] = Curve("D = 0", np.zeros_like(lam), lam, E, th)
    D = D_max * unit
    E, th = minimal_surface(top, D, np.zeros_like(D))
    out["lambda = 0"] = Curve("lambda = 0", D, np.zeros_like(D), E, th)
    E0, th0 = minimal_surface(top, 0.0, 0.0)
    out["D = lambda = 0"] = Curve("D = lambda = 0", np.zeros(1), np.zeros(1), np.atleast_1d(E0), np.atleast_1d(th0))
    return out


# ----------------------------------------------------------------------------- maps
#: integer codes of :func:`kind_map`
MAP_CODES: dict[int, str] = {0: "no motion (below the minimal surface)", 1: "precession",
                             2: "waves", 3: "cusps", 4: "loops at theta1", 5: "loops at theta2",
                             6: "vertical rotation", 7: "planar", 8: "through a pole"}


def kind_map(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> NDArray:
    """The kind of motion as an integer code (:data:`MAP_CODES`), vectorised; 0 below the surface.

    Unlike :func:`classify`, triples below the minimal surface are not an error
    here but code 0, so that a whole (D, λ) plane at fixed E can be mapped.
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    E_min, th_min = (np.asarray(x) for x in minimal_surface(top, D, lam))
    scale = np.maximum(np.abs(E_min), top.mgR)
    ok = E >= E_min - 1e-9 * scale
    codes = np.zeros(D.shape, dtype=int)
    if np.any(ok):
        # the surface is already known here: classify the admissible triples without recomputing it
        c = _classify(top, D[ok], lam[ok], np.maximum(E[ok], E_min[ok]), E_min[ok], th_min[ok], 1e-9,
                      (int(ok.sum()),))
        k = np.asarray(c.kind, dtype=object)
        at = np.asarray(c.at, dtype=object)
        out = np.select([k == "precession", k == "waves", k == "cusps", (k == "loops") & (at == "theta1"),
                         (k == "loops") & (at == "theta2"), k == "vertical rotation", k == "planar",
                         k == "through a pole"],
                        [1, 2, 3, 4, 5, 6, 7, 8], default=0)
        codes[ok] = out
    return codes


def well_count(top: "TippeTop", D: ArrayLike, lam: ArrayLike, n: int = 2000) -> NDArray:
    r"""Number of interior local minima of V(cos θ, D, λ) over θ, vectorised over (D, λ).

    Counted as sign changes − → + of the exact (complex-step) dV/dθ on a grid of
    about ``n`` points in (0, π), geometric towards the poles down to 1e-7 rad.
    A minimum *at* a pole (on a vertical-rotation line) is not counted.
    """
    D, lam = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam))
    if int(n) < 100:
        raise ValueError(f"n must be at least 100, got {n!r}")
    near = np.geomspace(1e-7, 1e-2, int(n) // 10)
    th = np.unique(np.concatenate([near, np.linspace(1e-2, np.pi - 1e-2, int(n) - 2 * (int(n) // 10)),
                                   np.pi - near]))
    Df, lf = D.ravel(), lam.ravel()
    out = np.empty(Df.size, dtype=int)
    for start in range(0, Df.size, 2048):
        sl = slice(start, start + 2048)
        dV = dV_dtheta(top, th[None, :], Df[sl, None], lf[sl, None])
        out[sl] = ((dV[:, :-1] < 0) & (dV[:, 1:] > 0)).sum(axis=1)
    return out.reshape(D.shape)
