r"""The minimum of V over θ and the turning points :math:`V(\cos\theta, D, \lambda) = E` of the rolling top."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import elementwise

from ..potential import THETA_GRID, V_on_grid, V_theta, dV_dtheta
from ..validation import check_finite

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["minimum_of_V", "turning_points", "POLE_SNAP"]

_EPS = np.finfo(float).eps
#: turning points closer than this to a pole [rad] are reported as the pole
POLE_SNAP = 1e-9


# ----------------------------------------------------------------------------- minimum
def minimum_of_V(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""The global minimum of :math:`V(\cos\theta, D, \lambda)` over θ ∈ [0, π], vectorised.

    The minimum is bracketed on :data:`THETA_GRID` and refined with
    ``scipy.optimize.elementwise.find_minimum``.  On a vertical-rotation line
    the minimum may sit at the pole itself.  (:func:`ttlib.atlas.minimal_surface`
    computes the same surface faster, by Newton steps on dV/dθ.)

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.

    Returns
    -------
    E_min : ndarray
        :math:`\min_\theta V` [J], the broadcast shape.
    theta_min : ndarray
        Where it is attained [rad].

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib import atlas
    >>> E, th = minimum_of_V(top, 1e-3, 2e-3)
    >>> E2, th2 = atlas.minimal_surface(top, 1e-3, 2e-3)
    >>> round(float(th), 6), bool(abs(E - E2) <= 1e-14 * abs(E))
    (1.108629, True)
    """
    D = check_finite("D", D)
    lam = check_finite("lam", lam)
    D, lam = np.broadcast_arrays(D, lam)
    shape = D.shape
    Df, lf = D.ravel(), lam.ravel()
    E_out = np.empty(Df.size)
    th_out = np.empty(Df.size)
    grid = np.concatenate([[0.0], THETA_GRID, [np.pi]])
    for start in range(0, Df.size, 4096):
        sl = slice(start, start + 4096)
        Vg = V_on_grid(top, Df[sl], lf[sl])
        k = np.argmin(Vg, axis=-1)
        interior = (k > 0) & (k < grid.size - 1)
        kk = np.clip(k, 1, grid.size - 2)
        x1, x2, x3 = grid[kk - 1], grid[kk], grid[kk + 1]
        # keep the bracket off the poles (V may be infinite there)
        x1 = np.where(kk - 1 == 0, 0.5 * grid[1], x1)
        x3 = np.where(kk + 1 == grid.size - 1, np.pi - 0.5 * (np.pi - grid[-2]), x3)
        rows = np.arange(k.size)
        th = grid[k].copy()
        Ev = Vg[rows, k].copy()
        idx = np.flatnonzero(interior)
        if idx.size:
            res = elementwise.find_minimum(lambda x, Dk, lk: V_theta(top, x, Dk, lk),
                                           (x1[idx], x2[idx], x3[idx]), args=(Df[sl][idx], lf[sl][idx]),
                                           tolerances=dict(xatol=0.0, xrtol=4 * _EPS))
            # the refined minimum can only improve on the grid
            better = res.f_x <= Ev[idx]
            th[idx] = np.where(better, res.x, th[idx])
            Ev[idx] = np.where(better, res.f_x, Ev[idx])
        E_out[sl] = Ev
        th_out[sl] = th
    E_out = E_out.reshape(shape)
    th_out = th_out.reshape(shape)
    return (E_out[()], th_out[()]) if E_out.ndim == 0 else (E_out, th_out)


# ----------------------------------------------------------------------------- turning points
def _check_energy(top, D, lam, E, theta0):
    """theta0 (default: where V is smallest), after checking that E is attainable there."""
    if theta0 is not None:
        theta0 = check_finite("theta0", theta0)
        V0 = V_theta(top, theta0, D, lam)
        if np.all(V0 <= E + 1e-13 * np.maximum(np.abs(E), top.mgR)):
            return theta0              # an allowed point: E is above the minimum of V
    E_min, th_min = minimum_of_V(top, D, lam)
    below = E < E_min - 1e-13 * np.maximum(np.abs(E_min), top.mgR)
    if np.any(below):
        i = np.flatnonzero(np.atleast_1d(below))[0]
        e = np.atleast_1d(E)[i]
        em = np.atleast_1d(E_min)[i]
        raise ValueError(f"no motion has these integrals: E = {e:.12g} J is below the minimum of V, "
                         f"{em:.12g} J (the energy of the precession with these D, lambda)")
    if theta0 is not None:
        raise ValueError("theta0 is not in the allowed region V(cos theta0) <= E")
    theta0 = th_min
    return theta0


def _inside_the_band(top, D, lam, E, theta0):
    """theta0, moved a little into the band where it is (to rounding) a turning point itself.

    A turning point as the reference would leave one of its brackets with E − V ≈ 0
    at the end, of either sign, and the other turning point could be missed.
    """
    t0 = theta0.copy()
    gap = E - V_theta(top, t0, D, lam)
    edge = (gap <= 1e-12 * np.maximum(np.abs(E), top.mgR)) & (t0 > 0.0) & (t0 < np.pi)
    if np.any(edge):
        slope = dV_dtheta(top, t0[edge], D[edge], lam[edge])
        idx = np.flatnonzero(edge)
        for h in (1e-8, 1e-6, 1e-4, 1e-2):
            cand = np.clip(t0[idx] - np.sign(slope) * h, 0.0, np.pi)
            ok = (slope != 0) & (E[idx] - V_theta(top, cand, D[idx], lam[idx]) > 0)
            t0[idx[ok]] = cand[ok]
            idx, slope = idx[~ok], slope[~ok]
            if idx.size == 0:
                break
    return t0


def turning_points(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike,
                   theta0: ArrayLike | None = None) -> tuple[NDArray, NDArray]:
    r"""The latitudes :math:`\theta_1 \le \theta_2` between which the axis moves, vectorised.

    They are the roots of :math:`V(\cos\theta, D, \lambda) = E` on either side
    of the well that contains ``theta0`` (default: the global minimum of V),
    bracketed on :data:`THETA_GRID` and refined with
    ``scipy.optimize.elementwise.find_root`` to full precision.  If the motion
    passes through a pole (possible only on a vertical-rotation line, where V
    is finite there), or turns closer than ``POLE_SNAP`` = 1e-9 rad to it, the
    turning point is reported as 0 or π.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : array_like
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], broadcast together.
    theta0 : array_like, optional
        A latitude [rad] inside the allowed band that selects the well (default: the global minimum of V).

    Returns
    -------
    theta1, theta2 : ndarray
        [rad], the broadcast shape; :math:`V(\cos\theta_i) = E` (or a pole).

    Raises
    ------
    ValueError
        If an argument is not finite, or E is below the minimum of V (no motion has
        these integrals; the message gives the minimum), or ``theta0`` is outside the band.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> E_min, th = minimum_of_V(top, 1e-3, 2e-3)
    >>> t1, t2 = turning_points(top, 1e-3, 2e-3, E_min + 1e-4)
    >>> bool(t1 < th < t2), bool(abs(V_theta(top, t2, 1e-3, 2e-3) - (E_min + 1e-4)) < 1e-15)
    (True, True)
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    theta0 = np.broadcast_to(_check_energy(top, D, lam, E, theta0), D.shape)
    shape = D.shape
    Df, lf, Ef = D.ravel(), lam.ravel(), E.ravel()
    t0f = _inside_the_band(top, Df, lf, Ef, np.array(theta0, dtype=float).ravel())
    th1 = np.empty(Df.size)
    th2 = np.empty(Df.size)
    grid = np.concatenate([[0.0], THETA_GRID, [np.pi]])
    for start in range(0, Df.size, 4096):
        sl = slice(start, start + 4096)
        Dl, ll, El, tl = Df[sl], lf[sl], Ef[sl], t0f[sl]
        f = El[:, None] - V_on_grid(top, Dl, ll)          # >= 0 where allowed
        left = (f < 0) & (grid[None, :] < tl[:, None])
        right = (f < 0) & (grid[None, :] > tl[:, None])
        n = grid.size
        jl = np.where(left.any(axis=1), n - 1 - np.argmax(left[:, ::-1], axis=1), -1)
        jr = np.where(right.any(axis=1), np.argmax(right, axis=1), n)

        def h(th, Dk, lk, Ek):
            return Ek - V_theta(top, th, Dk, lk)

        for side, j, out, pole_value in (("left", jl, th1, 0.0), ("right", jr, th2, np.pi)):
            reaches_pole = (j < 0) | (j >= n)
            jj = np.clip(j, 0, n - 1)
            # the bracket ends at theta0, which is allowed (E - V >= 0 there)
            if side == "left":
                a, b = grid[jj], np.minimum(grid[np.minimum(jj + 1, n - 1)], tl)
            else:
                a, b = np.maximum(grid[np.maximum(jj - 1, 0)], tl), grid[jj]
            # on the pole side the bracket end may be the pole itself, where V = +inf: step off it
            # (to 1e-150, where sin^2 does not underflow: V stays a number for tiny D and lam)
            a = np.where(a == 0.0, 1e-150, a)
            b = np.where(b == np.pi, np.nextafter(np.pi, 0), b)
            fa, fb = h(a, Dl, ll, El), h(b, Dl, ll, El)
            ok = ~reaches_pole & (np.sign(fa) != np.sign(fb))
            # no sign change: theta0 is itself (to rounding) the turning point
            root = np.where(np.abs(fa) <= np.abs(fb), a, b)
            idx = np.flatnonzero(ok)
            if idx.size:
                res = elementwise.find_root(h, (a[idx], b[idx]), args=(Dl[idx], ll[idx], El[idx]),
                                            tolerances=dict(xatol=0.0, xrtol=2 * _EPS, fatol=0.0, frtol=0.0))
                root[idx] = res.x
            # closer than POLE_SNAP to a pole the axis passes (to this precision) through it
            near = np.abs(root - pole_value) < POLE_SNAP
            out[sl] = np.where(reaches_pole | near, pole_value, root)
    th1 = th1.reshape(shape)
    th2 = th2.reshape(shape)
    return (th1[()], th2[()]) if th1.ndim == 0 else (th1, th2)


