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
from .validation import check_angle, check_pole

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["vertical_rotation", "precession_omega3", "precession_phi_dot", "precession_state",
           "spherical_pendulum_state", "lambda_zero_state", "planar_pendulum_state", "vertical_ratio"]


def vertical_rotation(top: "TippeTop", omega3: float, pole: int) -> NDArray:
    r"""The vertical rotation with spin ω3 at θ = 0 (``pole=+1``) or θ = π (``pole=-1``).

    Its integrals are :math:`D = I_3\omega_3\sqrt{d(\pm1)}`, :math:`\lambda = -(\alpha\mp1)I_3\omega_3`,
    :math:`E = \tfrac12 I_3\omega_3^2 + mgR(1\mp\alpha)`, so that
    :math:`D/\lambda` is :func:`ttlib.separation.vertical_ratio`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (not used: the state is the same for every top).
    omega3 : float
        Spin about the symmetry axis [rad/s].
    pole : {1, -1}
        +1 for the axis up (θ = 0), -1 for the axis down (θ = π).

    Returns
    -------
    ndarray, shape (6,)
        Euler state ``(theta, 0, 0, 0, 0, omega3)`` [rad, rad/s], θ = 0 or π.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1, or ``omega3`` is not finite.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals, routh_d
    >>> y = vertical_rotation(top, 100.0, pole=-1)
    >>> D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    >>> bool(np.isclose(D / lam, -np.sqrt(routh_d(top, -1.0)) / (top.alpha + 1.0)))
    True
    """
    pole = check_pole(pole)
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
    r"""The spin ω3 of the precession at θ0 with azimuthal rate φ̇.

    From :math:`\ddot\theta = 0` at :math:`\dot\theta = 0` in the θ̈ equation
    of :func:`ttlib.equations.euler_rhs` (the paper's equation
    ``eq:ttmacddtheta``):
    :math:`\dot\varphi^2 P - \omega_3\dot\varphi Q - mgR\alpha = 0` with
    :math:`P = I_1\cos\theta_0 - mR^2(\alpha-\cos\theta_0)(1-\alpha\cos\theta_0)`,
    :math:`Q = I_3 + mR^2(1-\alpha\cos\theta_0)`, so

    .. math:: \omega_3 = \frac{P\dot\varphi^2 - mgR\alpha}{Q\dot\varphi}.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination of the precession [rad], in (0, π).
    phi_dot : float
        Azimuthal rate φ̇ [rad/s], nonzero.

    Returns
    -------
    float
        The spin ω3 [rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not finite or not strictly between 0 and π, or
        ``phi_dot`` is not finite or zero.

    See Also
    --------
    precession_phi_dot : The inverse: φ̇ from ω3.
    precession_state : The Euler state of the precession.

    Examples
    --------
    The state is stationary: θ̈ = 0 in the equations of motion.

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.equations import euler_rhs
    >>> w3 = precession_omega3(top, 1.2, 5.0)
    >>> round(w3, 6)
    -22.04835
    >>> abs(float(euler_rhs(top, 0.0, [1.2, 0, 0, 0, 5.0, w3])[3])) < 1e-10
    True
    """
    theta0 = check_angle("theta0", theta0)
    phi_dot = float(phi_dot)
    if not np.isfinite(phi_dot) or phi_dot == 0.0:
        raise ValueError("phi_dot must be finite and nonzero (with phi_dot = 0 gravity cannot be balanced)")
    P, Q, G = _precession_terms(top, theta0)
    return float((P * phi_dot**2 - G) / (Q * phi_dot))


def precession_phi_dot(top: "TippeTop", theta0: float, omega3: float) -> tuple[float, float]:
    r"""The two azimuthal rates φ̇ of the precessions at θ0 with spin ω3.

    Roots of :math:`P\dot\varphi^2 - Q\omega_3\dot\varphi - mgR\alpha = 0` (see
    :func:`precession_omega3`),

    .. math:: \dot\varphi_\pm = \frac{Q\omega_3 \pm \sqrt{Q^2\omega_3^2 + 4PmgR\alpha}}{2P},

    returned as (slow, fast) by absolute value (both equal to
    :math:`-mgR\alpha/(Q\omega_3)` where P = 0).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination of the precession [rad], in (0, π).
    omega3 : float
        Spin [rad/s].

    Returns
    -------
    slow : float
        The root of smaller absolute value [rad/s].
    fast : float
        The root of larger absolute value [rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not finite or not strictly between 0 and π, if
        ``omega3`` is not finite, or if the discriminant
        :math:`Q^2\omega_3^2 + 4PmgR\alpha` is negative: no precession at θ0
        with this spin (the spin is too slow).

    See Also
    --------
    precession_omega3 : The inverse.

    Examples
    --------
    Both roots give back the spin:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> slow, fast = precession_phi_dot(top, 0.5, 150.0)
    >>> round(slow, 6), round(fast, 6)
    (-0.85973, 226.552498)
    >>> [round(precession_omega3(top, 0.5, r), 9) for r in (slow, fast)]
    [150.0, 150.0]
    """
    theta0 = check_angle("theta0", theta0)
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
    r"""The Euler state of the precession at θ0 with azimuthal rate φ̇.

    :math:`(\theta_0, 0, 0, 0, \dot\varphi, \omega_3)` with ω3 from
    :func:`precession_omega3`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], in (0, π).
    phi_dot : float
        Azimuthal rate [rad/s], nonzero.

    Returns
    -------
    ndarray, shape (6,)
        Euler state [rad, rad/s].

    Raises
    ------
    ValueError
        As :func:`precession_omega3`: ``theta0`` not strictly between 0 and
        π, or ``phi_dot`` not finite or zero.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> y = precession_state(top, 2.5, -4.0)
    >>> [round(float(x), 6) for x in y]
    [2.5, 0.0, 0.0, 0.0, -4.0, 26.491777]
    """
    w3 = precession_omega3(top, theta0, phi_dot)
    return np.array([float(theta0), 0.0, 0.0, 0.0, float(phi_dot), w3])


def spherical_pendulum_state(top: "TippeTop", theta0: float, theta_dot: float, phi_dot: float) -> NDArray:
    r"""A state with D = 0, the analogue of the spherical pendulum.

    No spin, :math:`\omega_3 = 0`, hence :math:`\omega_3 \equiv 0` (Routh's
    integral) and :math:`\dot\varphi = \lambda/(I_1\sin^2\theta)` along the motion.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (not used: the state is the same for every top).
    theta0 : float
        Inclination [rad], in (0, π).
    theta_dot, phi_dot : float
        Nutation and precession rates [rad/s].

    Returns
    -------
    ndarray, shape (6,)
        Euler state ``(theta0, 0, 0, theta_dot, phi_dot, 0)`` [rad, rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not finite or not strictly between 0 and π.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> y = spherical_pendulum_state(top, 1.0, 0.5, 3.0)
    >>> D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    >>> float(D), bool(lam > 0)
    (0.0, True)
    """
    theta0 = check_angle("theta0", theta0)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), float(phi_dot), 0.0])


def lambda_zero_state(top: "TippeTop", theta0: float, theta_dot: float, omega3: float) -> NDArray:
    r"""A state with λ = 0: the angular momentum orthogonal to :math:`a`.

    .. math:: \dot\varphi = \frac{(\alpha - \cos\theta_0)I_3\omega_3}{I_1\sin^2\theta_0}.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], in (0, π).
    theta_dot : float
        Nutation rate [rad/s].
    omega3 : float
        Spin [rad/s].

    Returns
    -------
    ndarray, shape (6,)
        Euler state ``(theta0, 0, 0, theta_dot, phi_dot, omega3)`` [rad, rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not finite or not strictly between 0 and π.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> y = lambda_zero_state(top, 1.0, 0.5, 80.0)
    >>> lam = integrals(top, y[0], y[3], y[4], y[5])[1]
    >>> abs(float(lam)) < 1e-18
    True
    """
    theta0 = check_angle("theta0", theta0)
    phid = (top.alpha - np.cos(theta0)) * top.I3 * float(omega3) / (top.I1 * np.sin(theta0) ** 2)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), phid, float(omega3)])


def planar_pendulum_state(top: "TippeTop", theta0: float, theta_dot: float) -> NDArray:
    """A state with D = λ = 0, the analogue of the planar pendulum.

    ω3 = φ̇ = 0; the axis swings in a fixed vertical plane.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (not used: the state is the same for every top).
    theta0 : float
        Inclination [rad], in [0, π] (the poles allowed).
    theta_dot : float
        Nutation rate [rad/s].

    Returns
    -------
    ndarray, shape (6,)
        Euler state ``(theta0, 0, 0, theta_dot, 0, 0)`` [rad, rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not a finite real number in [0, π].

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> y = planar_pendulum_state(top, 0.0, 2.0)
    >>> [float(x) for x in integrals(top, y[0], y[3], y[4], y[5])[:2]]
    [0.0, 0.0]
    """
    theta0 = check_angle("theta0", theta0, open_interval=False)
    return np.array([theta0, 0.0, 0.0, float(theta_dot), 0.0, 0.0])

