r"""The formulas of the potential: g, V (in z and in θ), the vertical ratios, V's quadratic form and its N form."""
from __future__ import annotations

from dataclasses import astuple, dataclass
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any, Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..integrals import routh_d
from ..validation import check_finite, check_pole, check_z

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["RATIO_TOL", "TopConstants", "top_constants", "g_core", "g_coeff", "V", "V_core", "V_theta",
           "vertical_ratio", "V_coefficients", "quadratic_coefficients", "n_form", "V_from_n_form"]


#: relative tolerance for "N(±1) = 0" (the ratio D/λ is on a vertical-rotation line)
RATIO_TOL = 1e-12


@dataclass(frozen=True)
class TopConstants:
    r"""The constants of a top that g and V use, in one arithmetic (floats, numpy arrays, mpmath numbers).

    :func:`g_core` and :func:`V_core` take them in place of the top, so that the one
    formula of g and of V is also evaluated in other arithmetic, e.g. in 40 digits for the
    period quadratures (:func:`ttlib.separation.nutation_period`).

    Attributes
    ----------
    alpha : scalar
        α [-].
    I1, I3 : scalar
        Moments of inertia [kg m²].
    beta, gamma : scalar
        :math:`\beta = mR^2/I_3`, :math:`\gamma = I_1/I_3` [-].
    mR2 : scalar
        :math:`mR^2` [kg m²].
    mgR : scalar
        :math:`mgR` [J].
    """

    alpha: Any
    I1: Any
    I3: Any
    beta: Any
    gamma: Any
    mR2: Any
    mgR: Any


def top_constants(top: "TippeTop", convert: Callable[[float], Any] = float) -> TopConstants:
    r"""The constants of :class:`TopConstants` in the arithmetic of ``convert``.

    m, R, α, I1, I3 and g are converted; β, γ and mgR are computed from them by the
    formulas of :class:`ttlib.top.TippeTop` (its properties), :math:`mR^2` as ``m * R**2``.
    With ``convert=float`` they equal the top's own values.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    convert : callable, optional
        A number type, e.g. ``mpmath.mpf`` (within the working precision wanted); default ``float``.

    Returns
    -------
    TopConstants

    Examples
    --------
    >>> import mpmath
    >>> from ttlib import DEFAULT_TOP as top
    >>> top_constants(top).beta == top.beta
    True
    >>> with mpmath.workdps(40):
    ...     c = top_constants(top, mpmath.mpf)
    >>> type(c.gamma).__name__, abs(float(c.gamma) - top.gamma) < 1e-16
    ('mpf', True)
    """
    p = SimpleNamespace(**{k: convert(getattr(top, k)) for k in ("m", "R", "alpha", "I1", "I3", "g")})
    cls = type(top)
    return TopConstants(alpha=p.alpha, I1=p.I1, I3=p.I3, beta=cls.beta.fget(p), gamma=cls.gamma.fget(p),
                        mR2=p.m * p.R**2, mgR=cls.mgR.fget(p))


def _routh_d(top, A, s2):
    r""":math:`d = \gamma + \beta A^2 + \beta\gamma s^2` (:func:`ttlib.integrals.routh_d`) from :math:`A = \alpha - z` and :math:`s^2`, in their arithmetic."""
    return top.gamma + top.beta * A**2 + top.beta * top.gamma * s2


def _gravity(top, z):
    r"""The potential energy :math:`U = mgR(1 - \alpha z)` [J], in the arithmetic of ``z``."""
    return top.mgR * (1.0 - top.alpha * z)


def g_core(top: "TippeTop | TopConstants", z):
    r""":math:`g(z)` of :func:`g_coeff` without validation, in the arithmetic of ``z`` (also ``numpy.longdouble``).

    Parameters
    ----------
    top : TippeTop or TopConstants
        The top, or its constants in another arithmetic (:func:`top_constants`, e.g. mpmath).
    z : array_like or scalar
        :math:`\cos\theta`, not checked.

    Returns
    -------
    ndarray
        :math:`g(z)` [kg m²], the shape of ``z``.
    """
    return 0.5 * top.I3 * (top.beta * ((top.alpha - z) ** 2 + 1.0 - z**2) + top.gamma)


def g_coeff(top: "TippeTop", z: ArrayLike) -> NDArray:
    r"""The coefficient :math:`g(z)` of :math:`\dot\theta^2` in the energy [kg m²], vectorised.

    :math:`g(z) = \tfrac12 I_3[\beta((\alpha-z)^2 + 1 - z^2) + \gamma] > 0`.
    (Named ``g_coeff`` because ``top.g`` is the gravitational acceleration.)

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta` in [-1, 1], any shape.

    Returns
    -------
    ndarray
        g [kg m²], the shape of ``z``.

    Raises
    ------
    ValueError
        If ``z`` is not finite or :math:`|z| > 1`.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> g1 = float(g_coeff(top, 1.0))          # at the pole: (I1 + mR^2 (alpha - 1)^2) / 2
    >>> bool(abs(g1 - 0.5 * (top.I1 + top.m * top.R**2 * (top.alpha - 1) ** 2)) < 1e-18)
    True
    """
    z = check_z(z)
    return g_core(top, z)

def V(top: "TippeTop", z: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r"""The effective potential :math:`V(z, D, \lambda)` [J], vectorised (broadcasting).

    :math:`V = mgR(1-\alpha z) + \tfrac12[k_1N^2 + k_2DN + k_3D^2]` with
    :math:`N = \lambda + (\alpha - z)D/\sqrt{d(z)}` and the :math:`k_i` of :func:`V_coefficients`.

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta`, in [-1, 1].
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray
        V [J], the broadcast shape.  ``+inf`` at ``z = ±1`` unless ``D/lam`` is the
        vertical-rotation ratio of that pole (to relative tolerance ``RATIO_TOL``),
        where the finite limit :math:`mgR(1\mp\alpha) + D^2/(2I_3 d(\pm1))` is returned.

    Raises
    ------
    ValueError
        If an argument is not finite or :math:`|z| > 1`.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> float(V(top, 1.0, 1e-4, 0.0))                  # off the vertical-rotation line
    inf
    >>> r = vertical_ratio(top, 1)
    >>> E = float(V(top, 1.0, r * 1e-4, 1e-4))           # on it: gravity + spin energy
    >>> bool(abs(E - (top.mgR * (1 - top.alpha) + (r * 1e-4) ** 2 / (2 * top.I3 * routh_d(top, 1.0)))) < 1e-15)
    True
    """
    z = check_z(z)
    D = check_finite("D", D)
    lam = check_finite("lam", lam)
    z, D, lam = np.broadcast_arrays(z, D, lam)
    out = V_core(top, z, (1.0 - z) * (1.0 + z), D, lam)
    return out[()] if out.ndim == 0 else out


def V_core(top: "TippeTop | TopConstants", z, s2, D, lam, sqrt: Callable = np.sqrt):
    r"""V without validation, from z and :math:`s^2 = 1 - z^2`, in the arithmetic of its arguments.

    ``s2`` is given separately because near the poles :math:`\sin^2\theta` is accurate
    where :math:`1 - \cos^2\theta` is not.  With a :class:`~ttlib.top.TippeTop`, the
    arguments are numpy arrays of one shape, evaluated in the floating type of ``z``
    (also ``numpy.longdouble``), and at ``s2 == 0`` V is the pole limit of :func:`V`.
    With :class:`TopConstants` (:func:`top_constants`) the same formula is evaluated in
    their arithmetic (e.g. mpmath numbers, with ``sqrt=mpmath.sqrt``), for ``s2 > 0``.

    Parameters
    ----------
    top : TippeTop or TopConstants
        The top, or its constants in another arithmetic.
    z, s2 : ndarray or scalar
        :math:`\cos\theta` and :math:`\sin^2\theta`, of one shape, not checked.
    D, lam : ndarray or scalar
        Routh's and Jellett's integrals [kg m²/s], the shape of ``z``.
    sqrt : callable, optional
        The square root of the arithmetic; default ``numpy.sqrt``.

    Returns
    -------
    ndarray or scalar
        V [J], the shape of ``z``.

    Examples
    --------
    In 40 digits with mpmath, V agrees with the double-precision value:

    >>> import mpmath
    >>> import numpy as np
    >>> from ttlib import DEFAULT_TOP as top
    >>> with mpmath.workdps(40):
    ...     th = mpmath.mpf(1)
    ...     v = V_core(top_constants(top, mpmath.mpf), mpmath.cos(th), mpmath.sin(th) ** 2,
    ...                mpmath.mpf(1e-4), mpmath.mpf(2e-4), sqrt=mpmath.sqrt)
    >>> bool(abs(float(v) - V(top, np.cos(1.0), 1e-4, 2e-4)) < 1e-15 * float(v))
    True
    """
    numeric = not isinstance(top, TopConstants)
    if numeric:
        one = np.ones_like(z)
        c = TopConstants(*(x * one for x in astuple(top_constants(top))))
    else:
        c = top
    A = c.alpha - z
    d = _routh_d(c, A, s2)
    w3 = D / (c.I3 * sqrt(d))
    N = lam + A * c.I3 * w3
    with np.errstate(divide="ignore", invalid="ignore"):   # numpy: not finite at s2 == 0, replaced below
        first = (c.mR2 * A**2 + c.I1) * N**2 / (c.I1**2 * s2)
    if numeric:
        on_ratio = np.abs(N) <= RATIO_TOL * (np.abs(lam) + np.abs(A * c.I3 * w3))
        first = np.where(s2 == 0.0, np.where(on_ratio, 0.0, np.inf), first)
    return _gravity(c, z) + 0.5 * (
        first + 2.0 * c.mR2 * A * w3 * N / c.I1 + (c.mR2 * s2 + c.I3) * w3**2)


def V_theta(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r""":math:`V(\cos\theta, D, \lambda)` as a function of θ, vectorised; θ = 0, π map exactly to z = ±1.

    Parameters
    ----------
    top : TippeTop
    theta : array_like
        Inclination [rad] in [0, π].
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray
        V [J], the broadcast shape (see :func:`V` at the poles).

    Raises
    ------
    ValueError
        If an argument is not finite or θ is outside [0, π].

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib import DEFAULT_TOP as top
    >>> bool(np.isclose(V_theta(top, 1.0, 1e-4, 2e-4), V(top, np.cos(1.0), 1e-4, 2e-4), rtol=1e-14))
    True
    """
    theta = check_finite("theta", theta)
    if np.any((theta < 0) | (theta > np.pi)):
        raise ValueError("theta must lie in [0, pi]")
    theta, D, lam = np.broadcast_arrays(theta, check_finite("D", D), check_finite("lam", lam))
    z = np.where(theta == 0.0, 1.0, np.where(theta == np.pi, -1.0, np.cos(theta)))
    s2 = np.where((theta == 0.0) | (theta == np.pi), 0.0, np.sin(theta) ** 2)
    out = V_core(top, z, s2, D, lam)
    return out[()] if out.ndim == 0 else out


def vertical_ratio(top: "TippeTop", pole: int) -> float:
    r"""The ratio :math:`D/\lambda` of the vertical rotations at θ = 0 (``pole=+1``) or θ = π (``pole=-1``).

    :math:`D/\lambda = -\sqrt{d(\pm1)}/(\alpha \mp 1)`.  For ``alpha = 1`` the
    rotation at θ = 0 has λ = 0 and the ratio is infinite.

    Parameters
    ----------
    top : TippeTop
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.

    Returns
    -------
    float
        D/λ (dimensionless), ``inf`` for θ = 0 when α = 1.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or −1.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top            # alpha = 0.3
    >>> round(vertical_ratio(top, 1), 6), round(float(-routh_d(top, 1.0) ** 0.5 / (top.alpha - 1)), 6)
    (2.101991, 2.101991)
    """
    pole = check_pole(pole)
    denom = top.alpha - pole
    if denom == 0.0:
        return float(np.inf)
    return float(-np.sqrt(routh_d(top, float(pole))) / denom)


def V_coefficients(top: "TippeTop", z: ArrayLike) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    r"""V as a quadratic form in (λ, D): :math:`V = U(z) + a(z)\lambda^2 + b(z)\lambda D + c(z)D^2`.

    With :math:`p = 1/(I_3\sqrt d)`, :math:`q = (\alpha - z)/\sqrt d`,
    :math:`k_1 = (mR^2(\alpha-z)^2 + I_1)/(I_1^2(1-z^2))`, :math:`k_2 = 2mR^2(\alpha-z)p/I_1`,
    :math:`k_3 = (mR^2(1-z^2) + I_3)p^2`:
    :math:`U = mgR(1-\alpha z)`, :math:`a = k_1/2`, :math:`b = k_1q + k_2/2`,
    :math:`c = (k_1q^2 + k_2q + k_3)/2`.  Only for :math:`|z| < 1`.

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta` in (-1, 1), any shape.

    Returns
    -------
    U, a, b, c : ndarray
        [J, 1/(kg m²), 1/(kg m²), 1/(kg m²)], the shape of ``z``.

    Raises
    ------
    ValueError
        If ``z`` is not finite or :math:`|z| \ge 1` (a is infinite at the poles).

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> U, a, b, c = V_coefficients(top, 0.2)
    >>> D, lam = 1e-4, 3e-4
    >>> bool(abs(U + a * lam**2 + b * lam * D + c * D**2 - V(top, 0.2, D, lam)) < 1e-15)
    True
    """
    z = check_z(z)
    if np.any(np.abs(z) == 1.0):
        raise ValueError("V_coefficients is defined for |z| < 1 only (a is infinite at the poles)")
    return quadratic_coefficients(n_form(top, z, (1.0 - z) * (1.0 + z)))


def quadratic_coefficients(coefficients: tuple) -> tuple:
    r"""The coefficients (U, a, b, c) of V as a quadratic form in (λ, D), from those of its N form.

    :math:`a = k_1/2`, :math:`b = k_1q + k_2/2`, :math:`c = (k_1q^2 + k_2q + k_3)/2`
    (:func:`V_coefficients`).

    Parameters
    ----------
    coefficients : tuple of ndarray
        ``(U, k1, k2, k3, q)`` of :func:`n_form`, of one shape.

    Returns
    -------
    U, a, b, c : ndarray
        [J, 1/(kg m²), 1/(kg m²), 1/(kg m²)], same shape.
    """
    U, k1, k2, k3, q = coefficients
    return U, 0.5 * k1, k1 * q + 0.5 * k2, 0.5 * (k1 * q**2 + k2 * q + k3)


def n_form(top: "TippeTop", z, s2):
    r"""θ-only factors of V written around :math:`N = \lambda + qD` (∝ φ̇ sin²θ).

    :math:`V = U + \tfrac12 k_1 N^2 + \tfrac12 k_2 D N + \tfrac12 k_3 D^2` with the
    :math:`k_i, q` of :func:`V_coefficients` (evaluate it with :func:`V_from_n_form`).  Only :math:`k_1` is
    singular at the poles, and it multiplies :math:`N^2`, which vanishes there on the
    vertical-rotation lines: unlike the expanded quadratic form, this stays accurate
    to rounding as θ → 0, π (the expanded form loses ~eps/θ⁴ relative in dV/dθ).
    Works for complex z, s2 (complex-step derivatives).

    Parameters
    ----------
    top : TippeTop
    z, s2 : array_like (real or complex)
        :math:`\cos\theta` and :math:`\sin^2\theta` (given separately: near the
        poles :math:`\sin^2\theta` is accurate where :math:`1 - \cos^2\theta` is
        not), broadcast together; not validated.

    Returns
    -------
    U, k1, k2, k3, q : ndarray
        [J, 1/(kg m²), 1/(kg m²), 1/(kg m²), 1], the broadcast shape.
    """
    A = top.alpha - z
    d = _routh_d(top, A, s2)
    mR2 = top.m * top.R**2
    p = 1.0 / (top.I3 * np.sqrt(d))
    return (_gravity(top, z), (mR2 * A**2 + top.I1) / (top.I1**2 * s2),
            2.0 * mR2 * A * p / top.I1, (mR2 * s2 + top.I3) * p**2, A / np.sqrt(d))


def V_from_n_form(coefficients: tuple, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r"""V from the coefficients of its N form: :math:`V = U + \tfrac12(k_1N^2 + k_2DN + k_3D^2)`, :math:`N = \lambda + qD`.

    Parameters
    ----------
    coefficients : tuple of ndarray
        ``(U, k1, k2, k3, q)`` of :func:`n_form` (real or complex).
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast with the coefficients;
        not validated.

    Returns
    -------
    ndarray
        V [J], the broadcast shape.
    """
    U, k1, k2, k3, q = coefficients
    N = lam + q * D
    return U + 0.5 * (k1 * N**2 + k2 * D * N + k3 * D**2)
