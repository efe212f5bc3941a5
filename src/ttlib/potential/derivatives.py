r"""Derivatives of V by the complex step (dV/dθ, dV/dz, d²V/dz²), and the ratio h of the N form."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..integrals import routh_d
from ..validation import check_z
from .formulas import V_from_n_form, n_form

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["V_theta_complex", "dV_dtheta", "h_ratio", "dV_dz", "d2V_dz2"]


def V_theta_complex(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r"""V(cos θ, D, λ) for complex θ (the N form of :func:`n_form`, analytically continued), for complex-step derivatives.

    Parameters
    ----------
    top : TippeTop
    theta : array_like (complex)
        Inclination [rad], real part in (0, π); not checked.
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray (complex)
        V [J], the broadcast shape.
    """
    theta = np.asarray(theta, dtype=complex)
    return V_from_n_form(n_form(top, np.cos(theta), np.sin(theta) ** 2), D, lam)


def dV_dtheta(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r""":math:`\partial V(\cos\theta, D, \lambda)/\partial\theta` [J/rad] by the complex step.

    :math:`\mathrm{Im}\,V(\theta + ih)/h` with :math:`h = 10^{-30}`: exact to rounding, for 0 < θ < π.

    Parameters
    ----------
    top : TippeTop
    theta : array_like
        Inclination [rad] in (0, π); not checked.
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray
        dV/dθ [J/rad], the broadcast shape.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib.potential import V_theta
    >>> D, lam, h = 1e-4, 2e-4, 1e-5
    >>> fd = (V_theta(top, 1.0 + h, D, lam) - V_theta(top, 1.0 - h, D, lam)) / (2 * h)
    >>> bool(abs(dV_dtheta(top, 1.0, D, lam) - fd) < 1e-9 * abs(fd))
    True
    """
    h = 1e-30
    theta = np.asarray(theta, dtype=float)
    return np.imag(V_theta_complex(top, theta + 1j * h, D, lam)) / h


def h_ratio(top: "TippeTop", z: ArrayLike) -> NDArray:
    r""":math:`h(z) = (\alpha - z)/\sqrt{d(z)}` (dimensionless), so that :math:`I_1\dot\varphi\sin^2\theta = \lambda + h D`.

    :math:`h'(z) = -\gamma(1 + \beta - \alpha\beta z)/d^{3/2}` (the paper prints it
    without the minus sign), which vanishes only at :math:`z^* = (1 + 1/\beta)/\alpha`.  So h is
    strictly decreasing on [−1, 1] iff :math:`\alpha \le 1 + I_3/(mR^2)` (every tippe top,
    α < 1); for larger α it has a minimum at :math:`z^*` and a ray can have two latitudes with
    φ̇ = 0 (:func:`ttlib.atlas.folds.h_turning_point`).

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta` in [-1, 1].

    Returns
    -------
    ndarray
        h, the shape of ``z``.

    Raises
    ------
    ValueError
        If ``z`` is not finite or :math:`|z| > 1`.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib.potential import vertical_ratio
    >>> round(float(h_ratio(top, 1.0)), 6), round(float(h_ratio(top, -1.0)), 6)
    (-0.475739, 0.572016)
    >>> round(float(h_ratio(top, 1.0) * vertical_ratio(top, 1)), 12)   # N(1) = 0 on the line D = r lambda
    -1.0
    """
    z = check_z(z)
    return (top.alpha - z) / np.sqrt(routh_d(top, z))


def dV_dz(top: "TippeTop", z: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r""":math:`\partial V(z, D, \lambda)/\partial z` [J] by the complex step, for −1 < z < 1 (vectorised).

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta` in (-1, 1).
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray
        dV/dz [J], the broadcast shape.

    Raises
    ------
    ValueError
        If ``z`` is not finite or :math:`|z| \ge 1`.
    """
    z = check_z(z)
    if np.any(np.abs(z) == 1.0):
        raise ValueError("dV_dz is defined for |z| < 1 only")
    h = 1e-30
    zc = z + 1j * h
    return np.imag(V_from_n_form(n_form(top, zc, (1.0 - zc) * (1.0 + zc)), D, lam)) / h


def d2V_dz2(top: "TippeTop", z: ArrayLike, D: ArrayLike, lam: ArrayLike) -> NDArray:
    r""":math:`\partial^2 V/\partial z^2` [J], vectorised, for −1 < z < 1: the paper's convexity quantity.

    Central differences of the exact (complex-step) :func:`dV_dz` with one
    Richardson step (relative error ~1e-9 away from the poles).

    Parameters
    ----------
    top : TippeTop
    z : array_like
        :math:`\cos\theta` in (-1, 1).
    D, lam : array_like
        Routh's integral D and Jellett's integral λ [kg m²/s], broadcast with the other arguments.

    Returns
    -------
    ndarray
        d²V/dz² [J], the broadcast shape.

    Raises
    ------
    ValueError
        If ``z`` is not finite or :math:`|z| \ge 1`.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib.potential import V_coefficients
    >>> U, a, b, c = V_coefficients(top, 0.3)
    >>> # at D = 0, V = U + a lam^2 with U linear in z: d2V/dz2 = lam^2 a''(z)
    >>> h = 1e-4
    >>> a2 = (V_coefficients(top, 0.3 + h)[1] - 2 * a + V_coefficients(top, 0.3 - h)[1]) / h**2
    >>> bool(abs(d2V_dz2(top, 0.3, 0.0, 1e-4) - 1e-8 * a2) < 1e-6 * abs(1e-8 * a2))
    True
    """
    z = check_z(z)
    if np.any(np.abs(z) == 1.0):
        raise ValueError("d2V_dz2 is defined for |z| < 1 only")
    h = 1e-3 * (1.0 - np.abs(z))

    def c(hh):
        return (dV_dz(top, z + hh, D, lam) - dV_dz(top, z - hh, D, lam)) / (2 * hh)
    return (4 * c(h / 2) - c(h)) / 3
