r"""Special motions of the Lagrange top: the kinds of nutation, vertical (sleeping) rotations,
the pendulum limits and the steady precessions."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..kinematics import POLE_TOLERANCE
from ..validation import check_angle, check_real
from .integrals import check_integrals, turning_u

if TYPE_CHECKING:  # pragma: no cover
    from .top import LagrangeTop

__all__ = ["CUSP_RTOL", "nutation_kind", "vertical_rotation", "critical_spin", "sleeping_top_stable", "planar_pendulum", "spherical_pendulum", "precession_rates", "steady_precession"]


#: Default relative tolerance of :meth:`LagrangeTop.nutation_kind` for "φ̇ vanishes
#: exactly at a turning point": :math:`|L_z - L_3\cos\theta_i| \le` rtol :math:`(|L_z|+|L_3|)`.
CUSP_RTOL = 1e-9


def nutation_kind(top: "LagrangeTop", L3: float, Lz: float, E: float, *,
                  rtol: float = CUSP_RTOL) -> tuple[str, float | None]:
    r"""Shape of the path of the axis: ``"waves"``, ``"cusps"`` or ``"loops"``.

    :math:`\dot\varphi = (L_z - L_3\cos\theta)/(I_1\sin^2\theta)` vanishes only at
    :math:`\cos\theta = L_z/L_3`.  With the turning points :math:`\theta_1\le\theta_2`:

    * ``"waves"``: :math:`L_z/L_3` outside :math:`[\cos\theta_2, \cos\theta_1]`
      (or :math:`L_3 = 0`): φ̇ keeps its sign;
    * ``"cusps"``: :math:`|L_z - L_3\cos\theta_i| \le` ``rtol`` :math:`(|L_z|+|L_3|)`
      at a turning point :math:`\theta_i`: φ̇ vanishes there (the axis stops);
    * ``"loops"``: :math:`L_z/L_3` strictly inside: φ̇ changes sign.

    A steady precession (θ1 = θ2) is classified by the same rule.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
    L3, Lz : float
        [kg m²/s].
    E : float
        [J].
    rtol : float, optional
        Relative tolerance of "exactly at a turning point", default
        :data:`CUSP_RTOL` = 1e-9.

    Returns
    -------
    kind : str
    theta : float or None
        Where φ̇ = 0 [rad]: the turning latitude (θ1 or θ2 exactly) for
        ``"cusps"``, :math:`\arccos(L_z/L_3)` for ``"loops"``, ``None`` for
        ``"waves"``.

    Raises
    ------
    ValueError
        For :math:`L_3 = L_z = 0` (planar pendulum, φ̇ ≡ 0), if the axis
        reaches a pole (φ undefined there), for :math:`E < \min V_{\rm eff}`,
        or a non-positive ``rtol``.
    """
    L3, Lz, E = check_integrals(top, L3, Lz, E)
    rtol = check_real("rtol", rtol)
    if rtol <= 0.0:
        raise ValueError(f"rtol must be positive, got {rtol!r}")
    if L3 == 0.0 and Lz == 0.0:
        raise ValueError("L3 = Lz = 0: a planar pendulum, phi_dot = 0 throughout; "
                         "no waves, cusps or loops")
    u1, u2 = turning_u(top, L3, Lz, E)
    if u2 >= 1.0:
        raise ValueError("the axis reaches the pole theta = 0 (Lz = L3): phi is not defined there")
    if u1 <= -1.0:
        raise ValueError("the axis reaches the pole theta = pi (Lz = -L3): phi is not defined there")
    if L3 == 0.0:
        return "waves", None
    tol = rtol * (abs(Lz) + abs(L3))
    if abs(Lz - L3 * u2) <= tol:
        return "cusps", math.acos(u2)
    if abs(Lz - L3 * u1) <= tol:
        return "cusps", math.acos(u1)
    uc = Lz / L3
    if u1 < uc < u2:
        return "loops", math.acos(uc)
    return "waves", None


def vertical_rotation(top: "LagrangeTop", omega3: float, theta: float = 0.0) -> NDArray:
    r"""Euler state of a rotation about the vertical: θ ≡ 0 or π, :math:`L_z = \pm L_3`.

    Returns ``(theta, 0, 0, 0, 0, omega3)``; an equilibrium of the vector
    equations for every ``omega3`` (stable or not, see :meth:`sleeping_top_stable`).

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    omega3 : float
        The spin [rad/s].
    theta : {0, pi}
        The pole [rad].

    Returns
    -------
    ndarray, shape (6,)
        The Euler state.

    Raises
    ------
    ValueError
        If ``theta`` is not 0 or π, or ``omega3`` is not finite.
    """
    omega3 = check_real("omega3", omega3)
    theta = check_real("theta", theta)
    if theta not in (0.0, math.pi):
        raise ValueError(f"theta must be 0 or pi for a vertical rotation, got {theta!r}")
    return np.array([theta, 0.0, 0.0, 0.0, 0.0, omega3])


def critical_spin(top: "LagrangeTop", theta: float = 0.0) -> float:
    r"""Smallest :math:`|\omega_3|` [rad/s] for a stable vertical rotation at θ = 0 or π.

    At θ = 0 the condition is :math:`L_3^2 > 4I_1Mgl`, at θ = π
    :math:`L_3^2 > -4I_1Mgl`: :math:`\omega_c = 2\sqrt{\pm I_1Mgl}/I_3`, or 0
    when the vertical is below the pivot (always stable).

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    theta : {0, pi}
        The pole [rad].

    Returns
    -------
    float
        :math:`\omega_c` [rad/s].

    Raises
    ------
    ValueError
        If ``theta`` is not 0 or π.

    Examples
    --------
    >>> from ttlib.lagrange import LagrangeTop
    >>> top = LagrangeTop(I1=1.0, I3=0.5, Mgl=1.0)
    >>> critical_spin(top), critical_spin(top, 3.141592653589793)   # 2 sqrt(I1 Mgl)/I3; hanging: 0
    (4.0, 0.0)
    >>> sleeping_top_stable(top, 4.1), sleeping_top_stable(top, 3.9)
    (True, False)
    """
    theta = check_real("theta", theta)
    if theta not in (0.0, math.pi):
        raise ValueError(f"theta must be 0 or pi for a vertical rotation, got {theta!r}")
    k = top.I1 * top.Mgl * (1.0 if theta == 0.0 else -1.0)
    return 2.0 * math.sqrt(k) / top.I3 if k > 0.0 else 0.0


def sleeping_top_stable(top: "LagrangeTop", omega3: float, theta: float = 0.0) -> bool:
    r"""Whether the vertical rotation at θ = 0 (or π) is (linearly) stable.

    θ = 0: :math:`L_3^2 > 4I_1Mgl` (the sleeping-top condition for the
    standing top, :math:`Mgl > 0`; always true for :math:`Mgl < 0`);
    θ = π: :math:`L_3^2 > -4I_1Mgl`.  At equality the vertical is marginal
    (returns ``False``); a free top (:math:`Mgl = 0`) needs :math:`L_3 \ne 0`.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    omega3 : float
        The spin [rad/s].
    theta : {0, pi}
        The pole [rad].

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        If ``theta`` is not 0 or π, or ``omega3`` is not finite.
    """
    omega3 = check_real("omega3", omega3)
    critical_spin(top, theta)       # validates theta
    sign = 1.0 if theta == 0.0 else -1.0
    return (top.I3 * omega3) ** 2 > 4.0 * top.I1 * top.Mgl * sign


def planar_pendulum(top: "LagrangeTop", theta0: float, theta_dot0: float, phi0: float = 0.0) -> NDArray:
    r"""Euler state of a planar pendulum, :math:`L_3 = L_z = 0`: ``(theta0, phi0, 0, theta_dot0, 0, 0)``.

    The axis swings in the vertical plane of azimuth ``phi0`` (it passes
    through a pole — φ jumps by π there — so :meth:`exact_motion` does not
    cover it).

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    theta0 : float
        Initial inclination [rad] in [0, π].
    theta_dot0 : float
        Initial θ̇ [rad/s].
    phi0 : float
        Azimuth of the plane [rad].

    Returns
    -------
    ndarray, shape (6,)
        The Euler state.

    Raises
    ------
    ValueError
        If an argument is not finite or θ0 is outside [0, π].
    """
    theta0 = check_angle("theta0", theta0, False)
    return np.array([theta0, check_real("phi0", phi0), 0.0,
                     check_real("theta_dot0", theta_dot0), 0.0, 0.0])


def spherical_pendulum(top: "LagrangeTop", theta0: float, theta_dot0: float, phi_dot0: float,
                       phi0: float = 0.0) -> NDArray:
    r"""Euler state of a spherical pendulum, :math:`L_3 = 0` (:math:`\omega_3 = 0`).

    Returns ``(theta0, phi0, 0, theta_dot0, phi_dot0, 0)``; then
    :math:`L_z = I_1\dot\varphi\sin^2\theta`.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    theta0 : float
        Initial inclination [rad] in [0, π].
    theta_dot0, phi_dot0 : float
        Initial rates [rad/s].
    phi0 : float
        Initial azimuth [rad].

    Returns
    -------
    ndarray, shape (6,)
        The Euler state ``(theta0, phi0, 0, theta_dot0, phi_dot0, 0)`` [rad, rad/s].

    Raises
    ------
    ValueError
        If ``theta0`` is not a finite real number in [0, π], or a rate or
        ``phi0`` is not a finite real number.

    Examples
    --------
    >>> from ttlib.lagrange import LagrangeTop
    >>> top = LagrangeTop(I1=0.01, I3=0.005, Mgl=0.98)
    >>> top.spherical_pendulum(1.0, 0.0, 2.0).tolist()
    [1.0, 0.0, 0.0, 0.0, 2.0, 0.0]
    """
    theta0 = check_angle("theta0", theta0, False)
    return np.array([theta0, check_real("phi0", phi0), 0.0,
                     check_real("theta_dot0", theta_dot0), check_real("phi_dot0", phi_dot0), 0.0])


def precession_rates(top: "LagrangeTop", theta0: float, omega3: float) -> tuple[float, ...]:
    r"""The rates φ̇ [rad/s] of steady precession at θ ≡ ``theta0`` with spin ``omega3``.

    θ̈ = 0 with θ̇ = 0 gives (for :math:`\sin\theta_0 \ne 0`)

    .. math::

       I_1\cos\theta_0\,\dot\varphi^2 - I_3\omega_3\,\dot\varphi + Mgl = 0,

    real iff :math:`I_3^2\omega_3^2 \ge 4I_1Mgl\cos\theta_0`.  Solved without
    cancellation (:math:`q = -\tfrac12(b + \mathrm{sgn}(b)\sqrt{\text{disc}})`,
    roots :math:`q/a`, :math:`c/q`).

    Returns
    -------
    tuple of float
        ``(slow, fast)``, ordered by :math:`|\dot\varphi|`; at
        :math:`\cos\theta_0 = 0` (taken as :math:`|\cos\theta_0| < 10^{-12}`, so
        that ``numpy.pi/2`` counts) the equation is linear and only the slow
        rate :math:`Mgl/(I_3\omega_3)` exists (a 1-tuple).

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], in (0, π).
    omega3 : float
        Spin [rad/s].

    Raises
    ------
    ValueError
        If θ0 is not strictly between 0 and π, if the rates are not real
        (the message gives the discriminant), or if no rate or every rate
        solves the equation (:math:`\cos\theta_0 = 0`, :math:`\omega_3 = 0`).
    """
    theta0 = check_angle("theta0", theta0, True)
    omega3 = check_real("omega3", omega3)
    cos0 = math.cos(theta0)
    a = top.I1 * cos0 if abs(cos0) >= POLE_TOLERANCE else 0.0     # numpy.pi/2 is the equator
    b = -top.I3 * omega3
    c = top.Mgl
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        raise ValueError(f"no real steady precession at theta0 = {theta0!r} with omega3 = {omega3!r}: "
                         f"the discriminant (I3 omega3)^2 - 4 I1 Mgl cos(theta0) = {disc!r} is negative")
    qq = -0.5 * (b + math.copysign(math.sqrt(disc), b if b != 0.0 else 1.0))
    if a == 0.0:
        if b == 0.0:
            raise ValueError(
                f"at theta0 = pi/2 with omega3 = 0 the precession equation reads Mgl = 0: "
                f"{'every' if c == 0.0 else 'no'} rate is a steady precession")
        return (c / -b,)
    if qq == 0.0:
        return (0.0, 0.0)
    roots = sorted((qq / a, c / qq), key=lambda r: (abs(r), r))
    return tuple(roots)


def steady_precession(top: "LagrangeTop", theta0: float, omega3: float, which: str = "slow",
                      phi0: float = 0.0, psi0: float = 0.0) -> NDArray:
    r"""Euler state ``(theta0, phi0, psi0, 0, phi_dot, omega3)`` of a steady precession.

    ``phi_dot`` is the ``"slow"`` or ``"fast"`` rate of :meth:`precession_rates`.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], in (0, π).
    omega3 : float
        Spin [rad/s].
    which : {"slow", "fast"}
        Which rate of :meth:`precession_rates`.
    phi0, psi0 : float
        Initial azimuth and spin angle [rad].

    Returns
    -------
    ndarray, shape (6,)
        The Euler state.

    Raises
    ------
    ValueError
        As :meth:`precession_rates`, for an unknown ``which``, or ``"fast"``
        at θ0 = π/2 (where it does not exist).
    """
    if which not in ("slow", "fast"):
        raise ValueError(f"which must be 'slow' or 'fast', got {which!r}")
    rates = precession_rates(top, theta0, omega3)
    if which == "fast" and len(rates) < 2:
        raise ValueError("at theta0 = pi/2 only the slow precession exists")
    rate = rates[0] if which == "slow" else rates[1]
    return np.array([float(theta0), check_real("phi0", phi0), check_real("psi0", psi0),
                     0.0, rate, float(omega3)])
