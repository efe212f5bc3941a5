r"""The tumbling states of the sliding top (gliding-free precessions), their stability and inclination.

The states from the rolling top's tumbling motions (:func:`ttlib.stability.tumbling_rates`),
their linear stability in the rotating frame, the inclination of the state with a given λ,
the asymptotic inclination, and the states derived in sympy (:func:`tumbling_symbolic`).
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ..integrals import integrals
from ..stability import tumbling_rates
from ..validation import check_mu

from .vertical_spins import vertical_spin_lambda_threshold

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["tumbling_states", "TUMBLING_NEUTRAL", "tumbling_eigenvalues", "tumbling_growth_rate",
           "tumbling_inclination", "asymptotic_inclination", "tumbling_symbolic"]


# ----------------------------------------------------------------------------- tumbling states
def tumbling_states(top: "TippeTop", theta: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""The gliding-free precessions (centre of mass at rest, ω ∥ a) at inclination θ.

    .. math::

       \dot\varphi &= \sqrt{\frac{mgR\alpha}{I_3(\alpha+(\gamma-1)\cos\theta)}},\qquad
       \omega_3 = \dot\varphi(\cos\theta-\alpha),\\
       \lambda &= \dot\varphi\,[I_1\sin^2\theta + I_3(\alpha-\cos\theta)^2],

    with :math:`\dot\psi = -\alpha\dot\varphi`, :math:`\dot\theta = 0` (the branch
    φ̇ > 0, λ > 0; the mirror branch has all signs reversed).  These are the
    rolling tumbling motions: φ̇ and ω3 from :func:`ttlib.stability.tumbling_rates`
    (its domain θ ∈ [0, π] and error policy), λ from
    :func:`ttlib.integrals.integrals`.  Vectorised.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations θ [rad], any shape, in [0, π].

    Returns
    -------
    phi_dot, omega3 : ndarray
        [rad/s], the shape of ``theta``; ``nan`` where
        :math:`\alpha + (\gamma-1)\cos\theta \le 0` (no such state).
    lam : ndarray
        [kg m²/s].

    Raises
    ------
    ValueError
        If a θ is not finite or lies outside [0, π].

    Examples
    --------
    λ agrees with the closed form above:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> th = np.array([0.5, 2.0])
    >>> phi_dot, omega3, lam = tumbling_states(top, th)
    >>> closed = phi_dot * (top.I1 * np.sin(th) ** 2 + top.I3 * (top.alpha - np.cos(th)) ** 2)
    >>> bool(np.allclose(lam, closed))
    True
    """
    th = np.asarray(theta, dtype=float)
    phid, w3 = tumbling_rates(top, th)
    _, lam, _ = integrals(top, th, 0.0, phid, w3)
    return phid, w3, lam


#: number of neutral directions of a tumbling state in the rotating frame (see :func:`tumbling_eigenvalues`)
TUMBLING_NEUTRAL = 3


def tumbling_eigenvalues(top: "TippeTop", theta: float, mu: float, rel_step: float = 1e-7) -> NDArray:
    r"""Eigenvalues [1/s] of the sliding top linearised about the tumbling state at θ, neutral ones removed.

    In the frame rotating with :math:`\dot\varphi` about :math:`\hat z` the tumbling state
    (:func:`tumbling_states`) is an equilibrium of the sliding equations for
    :math:`X = (\omega, \hat 3, v_{xy})` (8 components, :math:`\hat 3` in
    :math:`\mathbb R^3`): :math:`\dot X = f(X) - \dot\varphi\,\hat z\times X` componentwise,
    f the sliding kernel (:func:`ttlib.sliding.sliding_kernel`, exact normal force).
    Its Jacobian, by central differences with steps ``rel_step`` times the
    natural scales, has ``TUMBLING_NEUTRAL`` = 3 eigenvalues zero to
    difference accuracy: :math:`|\hat 3|` (conserved by the flow), the angle
    about :math:`\hat z` and the position along the family of tumbling states
    (λ is conserved; a Jordan pair with the angle).  The other five decide
    the stability.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : float
        Inclination of the tumbling state [rad], ``0 < theta < pi``.
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    rel_step : float, optional
        Relative step of the central differences [-]; default 1e-7.

    Returns
    -------
    ndarray, shape (5,), complex
        Sorted by real part, largest first.

    Raises
    ------
    ValueError
        If ``mu`` is not a finite non-negative number, θ is outside (0, π), or no
        tumbling state exists at θ.

    Examples
    --------
    On the default top λ(θ) increases along the branch, and the tumbling states
    are asymptotically stable:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> ev = tumbling_eigenvalues(top, 2.0, 0.3)
    >>> ev.shape, bool(np.all(ev.real < 0))
    ((5,), True)
    """
    from ..kinematics import euler_to_vector
    from ..sliding import sliding_kernel
    mu = check_mu(mu)
    theta = float(theta)
    if not 0.0 < theta < np.pi:
        raise ValueError(f"theta must lie strictly between 0 and pi, got {theta!r}")
    phid, w3, _ = tumbling_states(top, theta)
    if not np.isfinite(phid):
        raise ValueError("there is no tumbling state at this theta (alpha + (gamma - 1) cos theta <= 0)")
    phid = float(phid)
    x0 = euler_to_vector(np.array([theta, 0.0, 0.0, 0.0, phid, float(w3)]))
    X0 = np.concatenate([x0, [0.0, 0.0]])
    f = sliding_kernel(top, mu)

    def zcross(u):
        return np.array([-u[1], u[0], 0.0])

    def rhs(X):
        d = f(np.concatenate([X[:3], X[3:6], [1.0, 0.0, 0.0, 0.0, 0.0], X[6:8]]))[0]
        dw = np.asarray(d[:3]) - phid * zcross(X[:3])
        de = np.asarray(d[3:6]) - phid * zcross(X[3:6])
        dv = np.asarray(d[11:13]) - phid * zcross(np.r_[X[6:8], 0.0])[:2]
        return np.concatenate([dw, de, dv])

    w_scale = np.abs(x0[:3]).max()
    steps = rel_step * np.r_[np.full(3, w_scale), np.ones(3), np.full(2, top.R * w_scale)]
    J = np.empty((8, 8))
    for k in range(8):
        e = np.zeros(8)
        e[k] = steps[k]
        J[:, k] = (rhs(X0 + e) - rhs(X0 - e)) / (2 * steps[k])
    ev = np.linalg.eigvals(J)
    ev = ev[np.argsort(np.abs(ev))][TUMBLING_NEUTRAL:]
    return ev[np.argsort(-ev.real)]


def tumbling_growth_rate(top: "TippeTop", theta: ArrayLike, mu: float) -> NDArray:
    """The largest real part [1/s] of :func:`tumbling_eigenvalues` (negative: asymptotically stable), vectorised over θ.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations [rad], any shape, each in (0, π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    float or ndarray
        [1/s], the shape of ``theta`` (a float for a scalar θ).

    Raises
    ------
    ValueError
        As :func:`tumbling_eigenvalues`, for any θ.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> [bool(x < 0) for x in tumbling_growth_rate(top, [1.0, 2.0], 0.3)]
    [True, True]
    """
    th = np.asarray(theta, dtype=float)
    out = np.array([tumbling_eigenvalues(top, x, mu)[0].real for x in th.reshape(-1)]).reshape(th.shape)
    return out[()] if out.ndim == 0 else out


def _check_inverting(top: "TippeTop") -> None:
    if not 1.0 - top.alpha < top.gamma < 1.0 + top.alpha:
        raise ValueError(f"the top must satisfy 1 - alpha < gamma < 1 + alpha (gamma = {top.gamma:.6g}, "
                         f"alpha = {top.alpha:.6g}) for the tumbling branch to join both poles")


def tumbling_inclination(top: "TippeTop", lam: float) -> float:
    r"""The θ [rad] of the tumbling state with Jellett's integral |λ| (:func:`tumbling_states`).

    Requires :math:`1-\alpha<\gamma<1+\alpha` and :math:`\lambda_+ < |\lambda| < \lambda_-`,
    and λ(θ) increasing on (0, π) (checked on a grid of 2001 points); solved with
    ``brentq`` to full precision.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    lam : float
        Jellett's integral λ [kg m²/s] (its sign is irrelevant).

    Returns
    -------
    float
        θ [rad] in (0, π).

    Raises
    ------
    ValueError
        If γ is outside (1 − α, 1 + α), |λ| outside (λ+, λ−), or λ(θ) not monotonic.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> th = tumbling_inclination(top, 1e-4)
    >>> f"{th:.6g}", bool(np.isclose(tumbling_states(top, th)[2], 1e-4, rtol=1e-12))
    ('1.28777', True)
    >>> tumbling_inclination(top, 1e-3)
    Traceback (most recent call last):
        ...
    ValueError: |lam| = 0.001 is outside (6.1389e-05, 0.000172876): no tumbling state
    """
    _check_inverting(top)
    lam = abs(float(lam))
    lo, hi = vertical_spin_lambda_threshold(top, 1), vertical_spin_lambda_threshold(top, -1)
    if not lo < lam < hi:
        raise ValueError(f"|lam| = {lam:.6g} is outside ({lo:.6g}, {hi:.6g}): no tumbling state")
    grid = np.linspace(0.0, np.pi, 2001)
    if np.any(np.diff(tumbling_states(top, grid)[2]) <= 0):
        raise ValueError("lambda(theta) of the tumbling branch is not increasing for this top")
    return float(brentq(lambda th: float(tumbling_states(top, th)[2]) - lam, 0.0, np.pi, xtol=1e-15, rtol=1e-15))


def asymptotic_inclination(top: "TippeTop", lam: ArrayLike) -> NDArray:
    r"""The θ [rad] of the stable asymptotic state for Jellett's integral λ (1 − α < γ < 1 + α), vectorised.

    0 if :math:`|\lambda| \le \lambda_+`, π if :math:`|\lambda| \ge \lambda_-`, else the
    tumbling inclination (:func:`tumbling_inclination`, one root search per value).

    Parameters
    ----------
    top : TippeTop
        The top's parameters, with :math:`1-\alpha<\gamma<1+\alpha`.
    lam : array_like
        Jellett's integral λ [kg m²/s], any shape.

    Returns
    -------
    float or ndarray
        θ [rad] in [0, π], the shape of ``lam`` (a float for a scalar λ).

    Raises
    ------
    ValueError
        If γ is outside (1 − α, 1 + α), a λ is not finite, or λ(θ) of the
        tumbling branch is not increasing (:func:`tumbling_inclination`).

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam_p = vertical_spin_lambda_threshold(top, +1)
    >>> [f"{x:.6g}" for x in asymptotic_inclination(top, [0.5 * lam_p, 1e-4, -1e-3])]
    ['0', '1.28777', '3.14159']
    """
    _check_inverting(top)
    lam = np.abs(np.asarray(lam, dtype=float))
    if not np.all(np.isfinite(lam)):
        raise ValueError("lam must be finite")
    lo, hi = vertical_spin_lambda_threshold(top, 1), vertical_spin_lambda_threshold(top, -1)
    out = np.where(lam <= lo, 0.0, np.pi)
    flat = out.reshape(-1)
    for i, x in enumerate(lam.reshape(-1)):
        if lo < x < hi:
            flat[i] = tumbling_inclination(top, x)
    return out[()] if out.ndim == 0 else out


@lru_cache(maxsize=None)
def tumbling_symbolic() -> dict:
    r"""The tumbling states derived in sympy from :math:`\omega = \dot\varphi(\hat z - \alpha\hat 3)` and the torque balance.

    In the plane of :math:`\hat 3 = (\sin\theta, 0, \cos\theta)`: ω ∥ a (centre of mass at rest);
    the balance :math:`\dot\varphi\,\hat z\times L = a\times mg\hat z` (its one non-zero
    component) fixes :math:`\dot\varphi^2`; :math:`\lambda = -L\cdot a/R`.  The ends of
    the branch, :math:`\lambda^2` at θ → 0 and θ → π with :math:`I_1 = \gamma I_3`, are
    :math:`\lambda_\pm^2` (:func:`vertical_spin_lambda_threshold`).  The result is cached.

    Returns
    -------
    dict
        ``"symbols"``: (m, g, R, alpha, I1, I3, theta, phi_dot); ``"omega3"``,
        ``"phi_dot2"``, ``"lam"`` (in φ̇), ``"lam2_theta0"``, ``"lam2_thetapi"``
        (in γ): sympy expressions.
    """
    m, g, R, al, I1, I3, th, phid = sp.symbols("m g R alpha I_1 I_3 theta phidot", positive=True)
    e3 = sp.Matrix([sp.sin(th), 0, sp.cos(th)])
    zh = sp.Matrix([0, 0, 1])
    omega = phid * (zh - al * e3)                     # psi_dot = -alpha phi_dot: omega parallel to a
    w3 = omega.dot(e3)
    L = I1 * omega + (I3 - I1) * w3 * e3
    a = R * (al * e3 - zh)
    balance = (phid * zh.cross(L) - a.cross(m * g * zh))[1]     # the only non-zero component
    phid2 = sp.simplify(sp.solve(balance, phid)[0] ** 2)
    lam_tumble = sp.simplify(-(L.dot(a)) / R)
    sub = {I1: sp.Symbol("gamma", positive=True) * I3}
    ends = [sp.factor(sp.simplify((lam_tumble**2).subs(phid**2, phid2).subs(th, x).subs(sub))) for x in (0, sp.pi)]
    return {"symbols": (m, g, R, al, I1, I3, th, phid), "omega3": sp.simplify(w3), "phi_dot2": phid2,
            "lam": lam_tumble, "lam2_theta0": ends[0], "lam2_thetapi": ends[1]}
