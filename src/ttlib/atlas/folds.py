r"""Folds of the minimal surface: the tops for which V has two wells for some (D, λ).

Write :math:`V(z, D, \lambda) = U(z) + \lambda^2 Q(z, \rho)` with :math:`\rho = D/\lambda`,
:math:`U = mgR(1-\alpha z)` and :math:`Q = a + b\rho + c\rho^2`
(:func:`ttlib.potential.V_coefficients`).  Critical points in z satisfy
:math:`Q_z(z, \rho) = \alpha mgR/\lambda^2`, and there :math:`V_{zz} = \lambda^2 Q_{zz}`.
Off the vertical-rotation lines V → +∞ at both poles, so

* V has two wells for some λ on the ray ρ  ⇔  V has an interior local maximum for some λ
  ⇔  some z has :math:`Q_z(z, \rho) > 0` and :math:`Q_{zz}(z, \rho) < 0`
  (take :math:`\lambda^2 = \alpha mgR/Q_z` there);

and the minimal surface *folds* (one (D, λ) has two precessions, the lower on the surface)
exactly for those tops.  Two mechanisms are proved here:

1. **at the inverted pole** (:func:`pole_series`, :func:`fold_gamma`): on the line
   :math:`D = r_-\lambda` V is analytic in :math:`t = 1 + z`,
   :math:`V = mgR(1+\alpha) - \alpha mgR\,t + \lambda^2(w_0 + w_1 t + w_2 t^2 + \dots)`;
   the inverted spin becomes a local minimum at :math:`\lambda_c^2 = \alpha mgR/w_1`, and the
   bifurcation there is subcritical (a fold next to the θ = π line) iff :math:`w_2 < 0`;
2. **by the cusp latitudes** (:func:`h_turning_point`): if :math:`\alpha > 1 + k`,
   :math:`k = I_3/(mR^2)`, then :math:`h(z) = (\alpha - z)/\sqrt{d}` is not monotone, some ray has
   two latitudes with φ̇ = 0, and since :math:`Q_z = 0` wherever φ̇ = 0 (the cusp
   proposition of the folds chapter), :math:`Q_z` has three zeros on that ray: Q itself has two
   wells, and so has V for large λ.

The sign test :func:`is_folded` combines both; a grid scan of the criterion above over
:math:`0.02 \le \alpha \le 5`, :math:`0.02 \le k \le 5`, :math:`1/2 \le \gamma \le 50` found no
folded top outside them (the folds chapter, and ``tests/test_folds.py``).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import potential as P
from ..validation import check_finite

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["pole_series", "fold_gamma", "h_turning_point", "is_folded", "maxwell_threshold"]

#: points on the circle of Cauchy's integral in :func:`pole_series`
CAUCHY_POINTS = 64
#: its radius in t = 1 + cos θ
CAUCHY_RADIUS = 0.05


def _check_ratios(alpha, k, gamma=None):
    alpha = np.asarray(check_finite("alpha", alpha), dtype=float)
    k = np.asarray(check_finite("k", k), dtype=float)
    if np.any(alpha <= 0):
        raise ValueError("alpha must be positive")
    if np.any(k <= 0):
        raise ValueError("k = I3/(m R^2) must be positive")
    if gamma is None:
        return alpha, k
    gamma = np.asarray(check_finite("gamma", gamma), dtype=float)
    if np.any(gamma < 0.5):
        raise ValueError("gamma = I1/I3 must be at least 1/2 (I3 <= 2 I1)")
    return alpha, k, gamma


def _Q_line(alpha, k, gamma, t):
    """Q = (V - U)/λ² on the line D = r₋λ, as a function of t = 1 + z (units mR² = 1)."""
    z = t - 1.0
    A = alpha - z
    s2 = t * (2.0 - t)
    d = gamma + (A**2 + gamma * s2) / k
    sd = np.sqrt(d)
    r = -np.sqrt(gamma + (alpha + 1.0) ** 2 / k) / (alpha + 1.0)
    I1, I3 = gamma * k, k
    N = 1.0 + r * A / sd
    return 0.5 * ((A**2 + I1) * N**2 / (I1**2 * s2) + 2.0 * A * r * N / (I1 * I3 * sd)
                  + (s2 + I3) * r**2 / (I3**2 * d))


def pole_series(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, order: int = 3) -> NDArray:
    r"""Taylor coefficients :math:`w_j` of :math:`Q = (V - U)/\lambda^2` at θ = π on the line :math:`D = r_-\lambda`.

    :math:`Q = w_0 + w_1 t + w_2 t^2 + \dots`, :math:`t = 1 + \cos\theta`, in units of
    :math:`1/(mR^2)`; Q is analytic in t there (N ∝ t), and the coefficients are computed by
    Cauchy's integral on the circle :math:`|t| = 0.05` (a discrete Fourier transform of
    ``CAUCHY_POINTS`` (64) values; relative error ~1e-13, checked against 40-digit mpmath in
    the tests).  In closed form :math:`w_0 = 1/(2k(1+\alpha)^2)` (the spin energy
    :math:`D^2/(2I_3 d(-1))` with :math:`D = r_-\lambda`) and
    :math:`w_1 = (k + 1 + \alpha)^2/\bigl(4k^2(1+\alpha)^2(\gamma k + (1+\alpha)^2)\bigr) > 0` (the
    linearised threshold of :func:`ttlib.stability.vertical_spin_threshold` with
    :math:`\lambda = -(1+\alpha)I_3\omega_3`), and the
    inverted spin is a local minimum for :math:`\lambda^2 > \alpha mgR\,mR^2/w_1`.

    Parameters
    ----------
    alpha, k, gamma : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`, broadcast.
    order : int
        Number of coefficients returned, 1 to 8.

    Returns
    -------
    ndarray, shape ``(order,) + broadcast shape``
        :math:`w_0, \dots, w_{order-1}` [1/(mR²)].

    Raises
    ------
    ValueError
        If a parameter breaks its condition.

    Examples
    --------
    >>> w0, w1, w2 = pole_series(0.3, 0.4, 0.94)
    >>> round(float(w0 * 2 * 0.4 * 1.3**2), 12)                  # w0 = 1/(2 k (1 + alpha)^2)
    1.0
    >>> bool(w1 > 0), bool(w2 > 0)                                 # the default top: no fold at the pole
    (True, True)
    """
    alpha, k, gamma = _check_ratios(alpha, k, gamma)
    if not 1 <= int(order) <= 8:
        raise ValueError(f"order must be between 1 and 8, got {order!r}")
    alpha, k, gamma = np.broadcast_arrays(alpha, k, gamma)
    u = np.exp(2j * np.pi * np.arange(CAUCHY_POINTS) / CAUCHY_POINTS)
    vals = _Q_line(alpha[..., None], k[..., None], gamma[..., None], CAUCHY_RADIUS * u)
    c = np.fft.fft(vals, axis=-1) / CAUCHY_POINTS
    return np.stack([(c[..., j] / CAUCHY_RADIUS**j).real for j in range(int(order))])


def fold_gamma(alpha: ArrayLike, k: ArrayLike) -> NDArray:
    r"""The smallest γ = I1/I3 at which tops with this α and k have a folded surface next to the θ = π line.

    The root in γ of :math:`w_2(\alpha, k, \gamma) = 0` (:func:`pole_series`): for larger γ,
    :math:`w_2 < 0` and the inverted spin becomes a local minimum at :math:`\lambda_c` by a
    subcritical bifurcation, while the global minimum of V stays in another well (up to the
    Maxwell point, :func:`maxwell_threshold`).  On the scanned range
    (:math:`0.02 \le \alpha, k \le 5`, :math:`1/2 \le \gamma \le 200`) :math:`w_2` changes sign at
    most once in γ, from + to −; 0.5 is returned where :math:`w_2 < 0` already at γ = 1/2, ``inf``
    where :math:`w_2 > 0` up to γ = 1e6.  Vectorised.

    Parameters
    ----------
    alpha, k : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, broadcast together.

    Returns
    -------
    ndarray
        γ of the fold [-], the broadcast shape.

    Raises
    ------
    ValueError
        If ``alpha`` or ``k`` is not finite and positive.

    Examples
    --------
    >>> g = fold_gamma(0.3, 0.4)                      # the default top's alpha and k
    >>> round(float(g), 4), bool(abs(pole_series(0.3, 0.4, g)[2]) < 1e-12)
    (2.1213, True)
    """
    from scipy.optimize import elementwise

    alpha, k = _check_ratios(alpha, k)
    alpha, k = np.broadcast_arrays(alpha, k)
    shape = alpha.shape
    a, kk = alpha.ravel(), k.ravel()
    out = np.full(a.shape, np.inf)
    w2_low = pole_series(a, kk, 0.5)[2]
    out[w2_low <= 0] = 0.5
    hi = np.full(a.shape, 1.0)
    todo = w2_low > 0
    while np.any(todo & (hi < 1e6)):
        still = todo & (pole_series(a, kk, hi)[2] > 0)
        hi = np.where(still, 2 * hi, hi)
        todo = still
    go = (w2_low > 0) & ~todo
    if np.any(go):
        res = elementwise.find_root(lambda lg, aa, kv: pole_series(aa, kv, np.exp(lg))[2],
                                    (np.full(go.sum(), np.log(0.5)), np.log(hi[go])), args=(a[go], kk[go]),
                                    tolerances=dict(xatol=1e-14, xrtol=0.0))
        out[go] = np.exp(res.x)
    out = out.reshape(shape)
    return out[()] if out.ndim == 0 else out


def h_turning_point(alpha: ArrayLike, k: ArrayLike) -> NDArray:
    r"""The latitude :math:`z^* = (1 + k)/\alpha` where :math:`h(z) = (\alpha - z)/\sqrt{d}` turns; NaN if h is monotone.

    :math:`h'(z) = -\gamma(1 + \beta - \alpha\beta z)/d^{3/2}` (:math:`\beta = 1/k`) vanishes only at
    :math:`z^* = (1+k)/\alpha`, which lies in (−1, 1) iff :math:`\alpha > 1 + k`; then h decreases
    on :math:`[-1, z^*]` and increases on :math:`[z^*, 1]` (a minimum), some ray
    :math:`-\lambda/D \in (h(z^*), \min(h(-1), h(1)))` has two cusp latitudes, and the surface folds
    (the module docstring).  Independent of γ.

    Parameters
    ----------
    alpha, k : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, broadcast together.

    Returns
    -------
    ndarray
        :math:`z^* = \cos\theta^*` in (−1, 1), or NaN where :math:`\alpha \le 1 + k`.

    Raises
    ------
    ValueError
        If ``alpha`` or ``k`` is not finite and positive.

    Examples
    --------
    >>> float(h_turning_point(2.0, 0.5)), bool(np.isnan(h_turning_point(0.3, 0.4)))
    (0.75, True)
    """
    alpha, k = _check_ratios(alpha, k)
    out = np.where(alpha > 1.0 + k, (1.0 + k) / alpha, np.nan)
    return out[()] if out.ndim == 0 else out


def is_folded(top: "TippeTop") -> bool:
    r"""Whether the minimal surface of the top folds by one of the two proved mechanisms.

    True iff :math:`\gamma > ` :func:`fold_gamma` (α, k) (at the inverted pole) or
    :math:`\alpha > 1 + k` (two cusp latitudes, :func:`h_turning_point`).  Both are sufficient
    (proved in the module docstring); on the scanned range no other folded top was found.

    Parameters
    ----------
    top : TippeTop

    Returns
    -------
    bool

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP, TippeTop
    >>> is_folded(DEFAULT_TOP)
    False
    >>> is_folded(TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=5.0))
    True
    """
    k = 1.0 / top.beta
    return bool(top.gamma > fold_gamma(top.alpha, k) or top.alpha > 1.0 + k)


def maxwell_threshold(top: "TippeTop", pole: int, lam_c: float, n: int = 241) -> float:
    r"""The |λ| from which on the vertical rotation at the pole is the *global* minimum of V [kg m²/s].

    Above the local threshold ``lam_c`` (:func:`ttlib.atlas.pole_threshold` without folds) the
    pole is a local minimum.  If another well is lower there (a folded surface), the vertical
    rotation joins the minimal surface only where both wells have equal energy (a Maxwell
    point): the last root of :math:`V(\text{pole}) - \min_{\text{other wells}} V` on the line
    :math:`D = r_\pm\lambda`, bracketed by comparing V(pole) with :func:`ttlib.atlas.minimal_surface`
    on ``n`` geometric values of λ from
    :math:`\lambda_c(1 + 10^{-6})` to :math:`10^4\lambda_c` and refined by ``brentq``.
    ``lam_c`` itself if the pole is the global minimum on all of them; ``inf`` if it is not at
    the largest (the other well stays lower as λ → ∞).

    Parameters
    ----------
    top : TippeTop
    pole : {+1, -1}
    lam_c : float
        The local threshold [kg m²/s], positive and finite.
    n : int
        Number of λ samples, at least 10.

    Returns
    -------
    float
        [kg m²/s].
    """
    from scipy.optimize import brentq

    from .surface import local_minima, minimal_surface

    if not (np.isfinite(lam_c) and lam_c > 0):
        raise ValueError(f"lam_c must be positive and finite, got {lam_c!r}")
    r = P.vertical_ratio(top, pole)
    th_pole = 0.0 if pole == 1 else np.pi

    def gap(lam):
        E_pole = float(P.V_theta(top, th_pole, r * lam, lam))
        others = [E for E, th in local_minima(top, r * lam, lam) if abs(th - th_pole) > 1e-6]
        scale = top.mgR + abs(E_pole)
        return (E_pole - min(others)) / scale if others else -1.0

    lams = lam_c * (1.0 + np.geomspace(1e-6, 1e4, int(n)))
    E_min, _ = minimal_surface(top, r * lams, lams)
    E_pole = P.V_theta(top, np.full(lams.shape, th_pole), r * lams, lams)
    off = np.flatnonzero(E_pole > E_min + 1e-12 * (top.mgR + np.abs(E_min)))
    if off.size == 0:
        return float(lam_c)
    j = off[-1]
    if j == lams.size - 1:
        return float("inf")
    return float(brentq(gap, lams[j], lams[j + 1], xtol=1e-15 * lams[j], rtol=1e-14))
