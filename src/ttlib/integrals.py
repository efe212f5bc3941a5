r"""The integrals of motion of the rolling top: Routh's D, Jellett's λ, the energy E.

With :math:`z=\cos\theta`, :math:`\beta = mR^2/I_3`, :math:`\gamma = I_1/I_3`:

.. math::

   d(z) &= \gamma + \beta(\alpha - z)^2 + \beta\gamma(1 - z^2) \quad(>0),\\
   D &= I_3\,\omega_3\sqrt{d(\cos\theta)}\\
     &= (\omega\cdot\hat 3)\,[I_1I_3 + mR^2I_3(\alpha-\hat z\cdot\hat 3)^2 + mR^2I_1(1-(\hat z\cdot\hat 3)^2)]^{1/2},\\
   \lambda &= I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3 = -\frac{L\cdot a}{R},\\
   E &= \tfrac12 m v_{CM}^2 + \tfrac12\omega\cdot L + m g R(1-\alpha\cos\theta),
      \qquad v_{CM} = -\omega\times a.

Units: D and λ in kg m²/s (angular momentum), E in J.  Note that the paper
writes :math:`\lambda = -L\cdot a`, which has an extra factor :math:`R` with
respect to its own coordinate formula; this library uses the coordinate
formula, i.e. :math:`\lambda = -L\cdot a/R`.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .kinematics import as_state

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["routh_d", "integrals", "vector_integrals"]


def routh_d(top: "TippeTop", z: ArrayLike) -> NDArray:
    r"""The factor :math:`d(z)` under the square root of Routh's integral.

    .. math:: d(z) = \gamma + \beta(\alpha-z)^2 + \beta\gamma(1-z^2),

    positive on :math:`-1 \le z \le 1`; :math:`D = I_3\omega_3\sqrt{d(\cos\theta)}`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (α, β, γ are used).
    z : array_like
        :math:`z = \cos\theta` [-], any shape.

    Returns
    -------
    ndarray, shape of ``z``
        :math:`d(z)` [-].

    Examples
    --------
    At the poles :math:`d(\pm1) = \gamma + \beta(\alpha\mp1)^2`:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> d = routh_d(top, [1.0, -1.0])
    >>> [round(float(x), 12) for x in d]
    [2.165, 5.165]
    >>> [round(top.gamma + top.beta * (top.alpha - z) ** 2, 12) for z in (1.0, -1.0)]
    [2.165, 5.165]
    """
    z = np.asarray(z, dtype=float)
    return top.gamma + top.beta * (top.alpha - z) ** 2 + top.beta * top.gamma * (1.0 - z**2)


def integrals(top: "TippeTop", theta: ArrayLike, theta_dot: ArrayLike, phi_dot: ArrayLike,
              omega3: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Compute Routh's D, Jellett's λ and the energy E from Euler-angle variables.

    .. math::

       D = I_3\omega_3\sqrt{d(\cos\theta)},\qquad
       \lambda = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3,

    and E is the kinetic energy of the rolling sphere plus
    :math:`mgR(1-\alpha\cos\theta)` (module docstring).  Valid at the poles
    too, where φ̇ is multiplied by :math:`\sin^2\theta = 0`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclination θ [rad].
    theta_dot : array_like
        Nutation rate θ̇ [rad/s].
    phi_dot : array_like
        Precession rate φ̇ [rad/s].
    omega3 : array_like
        Spin :math:`\omega_3 = \omega\cdot\hat 3` [rad/s]; all four
        broadcast together.

    Returns
    -------
    D : ndarray
        Routh's integral [kg m²/s], the broadcast shape of the inputs.
    lam : ndarray
        Jellett's integral λ [kg m²/s].
    E : ndarray
        Energy [J]; its potential part is :math:`mg` times the height
        :math:`R(1-\alpha\cos\theta)` of the centre of mass above the plane.

    See Also
    --------
    vector_integrals : The same from a vector state.

    Examples
    --------
    A vertical spin at θ = 0 has :math:`D/\lambda = -\sqrt{d(1)}/(\alpha-1)`
    and :math:`E = \tfrac12 I_3\omega_3^2 + mgR(1-\alpha)`:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> D, lam, E = integrals(top, 0.0, 0.0, 0.0, 100.0)
    >>> bool(np.isclose(D / lam, -np.sqrt(routh_d(top, 1.0)) / (top.alpha - 1.0)))
    True
    >>> bool(np.isclose(E, 0.5 * top.I3 * 100.0**2 + top.mgR * (1 - top.alpha)))
    True
    """
    th, thd, phd, w3 = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                             for v in (theta, theta_dot, phi_dot, omega3)))
    s, c = np.sin(th), np.cos(th)
    A = top.alpha - c
    D = top.I3 * w3 * np.sqrt(routh_d(top, c))
    lam = top.I1 * phd * s**2 - A * top.I3 * w3
    mR2 = top.m * top.R**2
    E = (0.5 * mR2 * (thd**2 * A**2 + s**2 * phd**2 * A**2 + 2 * s**2 * phd * w3 * A
                      + s**2 * w3**2 + thd**2 * s**2)
         + 0.5 * (top.I1 * phd**2 * s**2 + top.I1 * thd**2 + top.I3 * w3**2)
         + top.mgR * (1.0 - top.alpha * c))
    return D, lam, E


def vector_integrals(top: "TippeTop", y: ArrayLike,
                     com_velocity: ArrayLike | None = None) -> tuple[NDArray, NDArray, NDArray]:
    r"""D, λ and E from a vector state, with the vector formulas of Proposition 2.

    .. math::

       D &= (\omega\cdot\hat 3)\,[I_1I_3 + mR^2I_3(\alpha-\hat z\cdot\hat 3)^2
           + mR^2I_1(1-(\hat z\cdot\hat 3)^2)]^{1/2},\\
       \lambda &= -\frac{L\cdot a}{R},\\
       E &= \tfrac12 m |v_{CM}|^2 + \tfrac12\omega\cdot L + mgR(1-\alpha\,\hat z\cdot\hat 3),

    with :math:`L = I_1\omega + (I_3-I_1)(\omega\cdot\hat 3)\hat 3` and
    :math:`a = R(\alpha\hat 3 - \hat z)`.  Regular at the poles.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y : array_like, shape (6,) or (6, k)
        Vector state(s) ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``
        [rad/s, -].
    com_velocity : array_like, shape (3,) or (3, k), optional
        Velocity of the centre of mass [m/s] for the kinetic energy.  Default:
        the rolling value :math:`-\omega\times a`.  Give it for a sliding top.

    Returns
    -------
    D : ndarray, shape () or (k,)
        Routh's integral [kg m²/s].
    lam : ndarray, shape () or (k,)
        Jellett's integral [kg m²/s].
    E : ndarray, shape () or (k,)
        Energy [J].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries.

    See Also
    --------
    integrals : The coordinate formulas.

    Examples
    --------
    The vector and the coordinate formulas agree:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import euler_to_vector
    >>> y = [0.9, 0.4, 0.0, 1.2, -3.0, 70.0]
    >>> vec = vector_integrals(top, euler_to_vector(y))
    >>> coord = integrals(top, y[0], y[3], y[4], y[5])
    >>> bool(np.allclose(vec, coord, rtol=1e-13, atol=0))
    True
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    cz = e3[2]
    w3 = np.sum(omega * e3, axis=0)
    L = top.I1 * omega + (top.I3 - top.I1) * w3 * e3
    zhat = np.zeros_like(e3)
    zhat[2] = 1.0
    a = top.R * (top.alpha * e3 - zhat)
    D = top.I3 * w3 * np.sqrt(routh_d(top, cz))
    lam = -np.sum(L * a, axis=0) / top.R
    v = -np.cross(omega, a, axis=0) if com_velocity is None else np.asarray(com_velocity, float)
    E = 0.5 * top.m * np.sum(v * v, axis=0) + 0.5 * np.sum(omega * L, axis=0) \
        + top.mgR * (1.0 - top.alpha * cz)
    return D, lam, E
