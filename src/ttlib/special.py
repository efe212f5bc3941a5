r"""Special motions of the rolling top (the paper's list a)–f) in Section 4).

Each function returns an Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
(and, where useful, the integrals) of one kind of special motion:

* vertical rotations, θ ≡ 0 or π, on the lines :math:`D/\lambda = -\sqrt{d(\pm1)}/(\alpha\mp1)`;
* precessions, θ ≡ θ0 (points of the minimal surface of V);
* the analogue of the spherical pendulum, D = 0 (ω3 ≡ 0);
* λ = 0, the angular momentum orthogonal to :math:`a`;
* the analogue of the planar pendulum, D = λ = 0 (ω3 ≡ φ̇ ≡ 0).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .separation import vertical_ratio

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["vertical_rotation", "precession_omega3", "precession_phi_dot", "precession_state",
           "spherical_pendulum_state", "lambda_zero_state", "planar_pendulum_state", "vertical_ratio"]


def _angle(name: str, theta: float, open_interval: bool = True) -> float:
    theta = float(theta)
    if not np.isfinite(theta) or not (0.0 < theta < np.pi if open_interval else 0.0 <= theta <= np.pi):
        raise ValueError(f"{name} must lie strictly between 0 and pi, got {theta!r}")
    return theta


def vertical_rotation(top: "TippeTop", omega3: float, pole: int) -> NDArray:
    r"""The vertical rotation with spin ω3 [rad/s] at θ = 0 (``pole=+1``) or θ = π (``pole=-1``).

    Its integrals are :math:`D = I_3\omega_3\sqrt{d(\pm1)}`, :math:`\lambda = -(\alpha\mp1)I_3\omega_3`,
    :math:`E = \tfrac12 I_3\omega_3^2 + mgR(1\mp\alpha)`, so that
    :math:`D/\lambda` is :func:`ttlib.separation.vertical_ratio`.
    """
    if pole not in (1, -1):
        raise ValueError(f"pole must be +1 (theta = 0) or -1 (theta = pi), got {pole!r}")
    omega3 = float(omega3)
    if not np.isfinite(omega3):
        raise ValueError("omega3 must be finite")
    return np.array([0.0 if pole == 1 else np.pi, 0.0, 0.0, 0.0, 0.0, omega3])


def _precession_terms(top: "TippeTop", theta0: float):
    """Coefficients of θ̈ = 0 at θ̇ = 0: P φ̇² − Q ω3 φ̇ − mgRα = 0."""
    c = np.cos(theta0)
    mR2 = top.m * top.R**2
    P = top.I1 * c - mR2 * (top.alpha - c) * (1 - top.alpha * c)
    Q = top.I3 + mR2 * (1 - top.alpha * c)
    return P, Q, top.mgR * top.alpha


def precession_omega3(top: "TippeTop", theta0: float, phi_dot: float) -> float:
    r"""The spin ω3 [rad/s] of the precession at θ0 with azimuthal rate φ̇ [rad/s].

    From :math:`\ddot\theta = 0` at :math:`\dot\theta = 0` in {eq}`eq-thetaddot`:
    :math:`\dot\varphi^2 P - \omega_3\dot\varphi Q - mgR\alpha = 0` with
    :math:`P = I_1\cos\theta_0 - mR^2(\alpha-\cos\theta_0)(1-\alpha\cos\theta_0)`,
    :math:`Q = I_3 + mR^2(1-\alpha\cos\theta_0)`, so
    :math:`\omega_3 = (P\dot\varphi^2 - mgR\alpha)/(Q\dot\varphi)`.
    """
    theta0 = _angle("theta0", theta0)
    phi_dot = float(phi_dot)
    if not np.isfinite(phi_dot) or phi_dot == 0.0:
        raise ValueError("phi_dot must be finite and nonzero (with phi_dot = 0 gravity cannot be balanced)")
    P, Q, G = _precession_terms(top, theta0)
    return float((P * phi_dot**2 - G) / (Q * phi_dot))


def precession_phi_dot(top: "TippeTop", theta0: float, omega3: float) -> tuple[float, float]:
    r"""The two azimuthal rates φ̇ [rad/s] of the precessions at θ0 with spin ω3.

    Roots of :math:`P\dot\varphi^2 - Q\omega_3\dot\varphi - mgR\alpha = 0` (see
    :func:`precession_omega3`), returned as (slow, fast) by absolute value.

    Raises
    ------
    ValueError
        If the discriminant :math:`Q^2\omega_3^2 + 4PmgR\alpha` is negative: no
        precession at θ0 with this spin (the spin is too slow).
    """
    theta0 = _angle("theta0", theta0)
    omega3 = float(omega3)
    if not np.isfinite(omega3):
        raise ValueError("omega3 must be finite")
    P, Q, G = _precession_terms(top, theta0)
    disc = (Q * omega3) ** 2 + 4.0 * P * G
    if disc < 0.0:
        raise ValueError(f"no precession at theta0 = {theta0:.6g} with omega3 = {omega3:.6g} rad/s: "
                         f"the discriminant Q^2 omega3^2 + 4 P m g R alpha = {disc:.6g} is negative")
    roots = np.roots([P, -Q * omega3, -G]).real if P != 0.0 else np.array([-G / (Q * omega3)] * 2)
    roots = sorted(roots, key=abs)
    return float(roots[0]), float(roots[1])


def precession_state(top: "TippeTop", theta0: float, phi_dot: float) -> NDArray:
    """Euler state of the precession at θ0 with azimuthal rate φ̇ (ω3 from :func:`precession_omega3`)."""
    w3 = precession_omega3(top, theta0, phi_dot)
    return np.array([float(theta0), 0.0, 0.0, 0.0, float(phi_dot), w3])


def spherical_pendulum_state(top: "TippeTop", theta0: float, theta_dot: float, phi_dot: float) -> NDArray:
    r"""A state with D = 0: no spin, ω3 = 0, hence ω3 ≡ 0 (Routh) and :math:`\dot\varphi = \lambda/(I_1\sin^2\theta)`."""
    theta0 = _angle("theta0", theta0)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), float(phi_dot), 0.0])


def lambda_zero_state(top: "TippeTop", theta0: float, theta_dot: float, omega3: float) -> NDArray:
    r"""A state with λ = 0: :math:`\dot\varphi = (\alpha - \cos\theta_0)I_3\omega_3/(I_1\sin^2\theta_0)`."""
    theta0 = _angle("theta0", theta0)
    phid = (top.alpha - np.cos(theta0)) * top.I3 * float(omega3) / (top.I1 * np.sin(theta0) ** 2)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), phid, float(omega3)])


def planar_pendulum_state(top: "TippeTop", theta0: float, theta_dot: float) -> NDArray:
    """A state with D = λ = 0: ω3 = φ̇ = 0; the axis swings in a fixed vertical plane."""
    theta0 = _angle("theta0", theta0, open_interval=False)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), 0.0, 0.0])

