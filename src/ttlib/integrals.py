r"""The integrals of motion of the rolling top: Routh's D, Jellett's λ, the energy E.

With :math:`z=\cos\theta`, :math:`\beta = mR^2/I_3`, :math:`\gamma = I_1/I_3`:

.. math::

   d(z) &= \gamma + \beta(\alpha - z)^2 + \beta\gamma(1 - z^2) \quad(>0),\\
   D &= I_3\,\omega_3\sqrt{d(\cos\theta)}
      = (\omega\cdot\hat 3)\,[I_1I_3 + mR^2I_3(\alpha-\hat z\cdot\hat 3)^2 + mR^2I_1(1-(\hat z\cdot\hat 3)^2)]^{1/2},\\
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
    r""":math:`d(z) = \gamma + \beta(\alpha-z)^2 + \beta\gamma(1-z^2)`, dimensionless, vectorised over ``z``."""
    z = np.asarray(z, dtype=float)
    return top.gamma + top.beta * (top.alpha - z) ** 2 + top.beta * top.gamma * (1.0 - z**2)


def integrals(top: "TippeTop", theta: ArrayLike, theta_dot: ArrayLike, phi_dot: ArrayLike,
              omega3: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Routh's D, Jellett's λ and the energy E from Euler-angle variables.

    Parameters
    ----------
    top : TippeTop
    theta, theta_dot, phi_dot, omega3 : array_like
        [rad, rad/s, rad/s, rad/s], broadcast together.

    Returns
    -------
    D, lam, E : ndarray
        [kg m²/s, kg m²/s, J], with the broadcast shape of the inputs.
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

    Regular at the poles.

    Parameters
    ----------
    y : array_like, shape (6,) or (6, k)
        ``(omega, e3)``.
    com_velocity : array_like, shape (3,) or (3, k), optional
        Velocity of the centre of mass [m/s] for the kinetic energy.  Default:
        the rolling value :math:`-\omega\times a`.  Give it for a sliding top.

    Returns
    -------
    D, lam, E : ndarray, shape () or (k,)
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
