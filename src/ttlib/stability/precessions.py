r"""The precessions of the rolling top: the tumbling motions and the stability of a precession.

The tumbling motions (centre of mass at rest), computed once in :func:`tumbling_rates`,
their states and integrals; the linearisation of the coordinate equations at a
precession, and the energy criterion :math:`V''(\theta_0) > 0` (the formulas:
:mod:`ttlib.stability`).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..equations import euler_rhs
from ..validation import check_sign

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["tumbling_rates", "tumbling_phi_dot", "tumbling_state", "tumbling_integrals",
           "precession_jacobian", "precession_eigenvalues", "precession_is_stable"]


# ----------------------------------------------------------------------------- tumbling
def tumbling_rates(top: "TippeTop", theta: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""φ̇ > 0 and ω3 [rad/s] of the tumbling motions (centre of mass at rest) at inclinations θ, vectorised.

    .. math::

       \dot\varphi = \sqrt{\frac{mgR\alpha}{I_1\cos\theta + I_3(\alpha-\cos\theta)}},\qquad
       \omega_3 = -\dot\varphi(\alpha-\cos\theta),

    :math:`\dot\theta = 0`, :math:`\dot\psi = -\alpha\dot\varphi`; the motion with
    −φ̇, −ω3 is its mirror image.  This is the one computation of the tumbling
    motions; :func:`tumbling_phi_dot`, :func:`tumbling_state`,
    :func:`tumbling_integrals` and :func:`ttlib.asymptotics.tumbling_states`
    use it.

    Domain and errors (the same for every tumbling function): the family is
    parametrised by θ ∈ [0, π] (at the poles it ends on the vertical spins);
    θ outside [0, π] or not finite raises ``ValueError``.  Where
    :math:`I_1\cos\theta + I_3(\alpha-\cos\theta) \le 0` there is no tumbling
    motion: the vectorised functions (this one, :func:`tumbling_integrals`,
    :func:`ttlib.asymptotics.tumbling_states`) return NaN there, the functions
    that return one motion (:func:`tumbling_phi_dot`, :func:`tumbling_state`,
    :func:`ttlib.asymptotics.tumbling_eigenvalues`) raise ``ValueError``, and
    also require 0 < θ < π, where the Euler-angle state is regular.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations θ [rad], any shape, in [0, π].

    Returns
    -------
    phi_dot, omega3 : ndarray
        [rad/s], with the shape of ``theta``; NaN where there is no tumbling motion.

    Raises
    ------
    ValueError
        If any θ is not finite or lies outside [0, π].

    Examples
    --------
    At θ = π/2 the formula reduces to :math:`\dot\varphi = \sqrt{mgR/I_3}`,
    :math:`\omega_3 = -\alpha\dot\varphi`:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top, TippeTop
    >>> phi_dot, omega3 = tumbling_rates(top, np.pi / 2)
    >>> bool(np.isclose(phi_dot, np.sqrt(top.mgR / top.I3))), bool(np.isclose(omega3, -top.alpha * phi_dot))
    (True, True)

    A top with :math:`\gamma < 1 - \alpha` has no tumbling motion near θ = 0:

    >>> low = TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=0.6)
    >>> tumbling_rates(low, [0.0, np.pi / 2])[0].round(4)
    array([    nan, 35.0179])
    """
    th = np.asarray(theta, dtype=float)
    if np.any(~np.isfinite(th)) or np.any((th < 0) | (th > np.pi)):
        raise ValueError("theta must lie in [0, pi]")
    c = np.cos(th)
    den = top.I1 * c + top.I3 * (top.alpha - c)
    with np.errstate(invalid="ignore", divide="ignore"):
        phd = np.where(den > 0, np.sqrt(top.mgR * top.alpha / np.where(den > 0, den, 1.0)), np.nan)
    return phd, -phd * (top.alpha - c)


def tumbling_phi_dot(top: "TippeTop", theta0: float) -> float:
    r"""The azimuthal rate φ̇ > 0 [rad/s] of the tumbling motion at θ0 (:func:`tumbling_rates`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], ``0 < theta0 < pi``.

    Returns
    -------
    float
        :math:`\dot\varphi = \sqrt{mgR\alpha/(I_1\cos\theta_0 + I_3(\alpha-\cos\theta_0))}` [rad/s].

    Raises
    ------
    ValueError
        If θ0 is not in (0, π) or :math:`I_1\cos\theta_0 + I_3(\alpha-\cos\theta_0) \le 0`
        (no tumbling motion at that inclination).

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> f"{tumbling_phi_dot(top, 2.0):.6g}"
    '33.6457'
    >>> tumbling_phi_dot(top, 0.0)
    Traceback (most recent call last):
        ...
    ValueError: theta0 must lie strictly between 0 and pi, got 0.0
    """
    theta0 = float(theta0)
    if not (np.isfinite(theta0) and 0.0 < theta0 < np.pi):
        raise ValueError(f"theta0 must lie strictly between 0 and pi, got {theta0!r}")
    phd, _ = tumbling_rates(top, theta0)
    if np.isnan(phd):
        c = np.cos(theta0)
        den = top.I1 * c + top.I3 * (top.alpha - c)
        raise ValueError(f"no tumbling motion at theta0 = {theta0:.6g}: I1 cos(theta0) + I3 (alpha - cos(theta0)) "
                         f"= {den:.6g} is not positive")
    return float(phd)


def tumbling_state(top: "TippeTop", theta0: float) -> NDArray:
    r"""Euler state ``(theta0, 0, 0, 0, phi_dot, omega3)`` of the tumbling motion at θ0 (:func:`tumbling_rates`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination [rad], ``0 < theta0 < pi``.

    Returns
    -------
    ndarray, shape (6,)
        :math:`(\theta, \varphi, \psi, \dot\theta, \dot\varphi, \omega_3)` [rad, rad/s].

    Raises
    ------
    ValueError
        As :func:`tumbling_phi_dot`.

    Examples
    --------
    The centre of mass is at rest (:func:`ttlib.kinematics.euler_to_vector` gives ω and
    :math:`\hat 3`; :math:`v_{CM} = -\omega\times a`):

    >>> import numpy as np
    >>> from ttlib.kinematics import euler_to_vector
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> y = euler_to_vector(tumbling_state(top, 2.0))
    >>> omega, e3 = y[:3], y[3:]
    >>> a = top.R * (top.alpha * e3 - np.array([0.0, 0.0, 1.0]))
    >>> bool(np.allclose(np.cross(omega, a), 0.0, atol=1e-12))
    True
    """
    tumbling_phi_dot(top, theta0)
    phd, w3 = tumbling_rates(top, float(theta0))
    return np.array([float(theta0), 0.0, 0.0, 0.0, float(phd), float(w3)])


# ----------------------------------------------------------------------------- precessions
def precession_jacobian(top: "TippeTop", theta0: float, phi_dot: float, omega3: float,
                        h: float = 1e-6) -> NDArray:
    r"""Jacobian of the coordinate equations in :math:`(\theta, \dot\theta, \dot\varphi, \omega_3)` at a precession.

    φ and ψ are cyclic, so a precession is an equilibrium of the reduced system
    :math:`(\dot\theta, \ddot\theta, \ddot\varphi, \dot\omega_3)` of
    :func:`ttlib.equations.euler_rhs`; central differences with relative steps ``h``
    (of 1 rad for θ and of :math:`\sqrt{g/R} + |\dot\varphi| + |\omega_3|` for the rates).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination of the precession [rad], ``0 < theta0 < pi``.
    phi_dot : float
        Precession rate φ̇ [rad/s] (with ``omega3`` a precession, e.g. from
        :func:`ttlib.special.precession_omega3`; not checked).
    omega3 : float
        Spin ω3 [rad/s].
    h : float, optional
        Relative step [-]; default 1e-6.

    Returns
    -------
    ndarray, shape (4, 4)
        :math:`\partial(\dot\theta, \ddot\theta, \ddot\varphi, \dot\omega_3)/
        \partial(\theta, \dot\theta, \dot\varphi, \omega_3)` in SI units.

    Raises
    ------
    ValueError
        If θ0 is not finite or not in (0, π).

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> theta0, _, _, _, phi_dot, omega3 = tumbling_state(top, 2.0)
    >>> precession_jacobian(top, theta0, phi_dot, omega3).shape
    (4, 4)
    """
    theta0 = float(theta0)
    if not (np.isfinite(theta0) and 0.0 < theta0 < np.pi):
        raise ValueError(f"theta0 must lie strictly between 0 and pi, got {theta0!r}")
    y0 = np.array([theta0, 0.0, 0.0, 0.0, float(phi_dot), float(omega3)])
    idx = [0, 3, 4, 5]
    rate = np.sqrt(top.g / top.R) + abs(phi_dot) + abs(omega3)
    scale = [1.0, rate, rate, rate]
    J = np.empty((4, 4))
    for j, (k, sc) in enumerate(zip(idx, scale)):
        dy = np.zeros(6)
        dy[k] = h * sc
        fp, fm = euler_rhs(top, 0.0, y0 + dy), euler_rhs(top, 0.0, y0 - dy)
        col = (fp - fm) / (2 * h * sc)
        J[:, j] = [col[0], col[3], col[4], col[5]]
    return J


def precession_eigenvalues(top: "TippeTop", theta0: float, phi_dot: float, omega3: float) -> NDArray:
    r"""Eigenvalues [1/s] of :func:`precession_jacobian`, sorted by modulus (two are ~0).

    The two vanishing eigenvalues belong to the neighbouring precessions; a stable
    precession has the other two at :math:`\pm i\nu`, ν the nutation frequency.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination of the precession [rad], ``0 < theta0 < pi``.
    phi_dot : float
        Precession rate φ̇ [rad/s].
    omega3 : float
        Spin ω3 [rad/s].

    Returns
    -------
    ndarray, shape (4,), complex
        The eigenvalues [1/s], by increasing modulus.

    Raises
    ------
    ValueError
        If θ0 is not finite or not in (0, π).

    Examples
    --------
    The tumbling motion at θ0 = 2 rad of the default top nutates with
    ν ≈ 32.1 rad/s:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> theta0, _, _, _, phi_dot, omega3 = tumbling_state(top, 2.0)
    >>> ev = precession_eigenvalues(top, theta0, phi_dot, omega3)
    >>> bool(np.all(np.abs(ev[:2]) < 1e-6)), bool(np.allclose(ev[2:].real, 0.0, atol=1e-6))
    (True, True)
    >>> f"{abs(ev[3].imag):.4g}"
    '32.13'
    """
    ev = np.linalg.eigvals(precession_jacobian(top, theta0, phi_dot, omega3))
    return ev[np.argsort(np.abs(ev))]


def precession_is_stable(top: "TippeTop", theta0: float, phi_dot: float, omega3: float) -> bool:
    r"""Whether the precession is a strict local minimum of V: :math:`V''(\theta_0) > 0` at its own (D, λ).

    :math:`V''` by central differences (step :math:`10^{-6}\max(\theta_0, 10^{-3})`) of
    the exact complex-step derivative :func:`ttlib.potential.dV_dtheta`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : float
        Inclination of the precession [rad], ``0 < theta0 < pi`` (not checked).
    phi_dot : float
        Precession rate φ̇ [rad/s].
    omega3 : float
        Spin ω3 [rad/s].

    Returns
    -------
    bool
        True if :math:`V''(\theta_0) > 0` (stable within its (D, λ)).

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> theta0, _, _, _, phi_dot, omega3 = tumbling_state(top, 2.0)
    >>> precession_is_stable(top, theta0, phi_dot, omega3)
    True
    """
    from ..atlas import dV_dtheta
    from ..integrals import integrals
    D, lam, _ = integrals(top, theta0, 0.0, phi_dot, omega3)
    dth = 1e-6 * max(theta0, 1e-3)
    d2 = (dV_dtheta(top, theta0 + dth, D, lam) - dV_dtheta(top, theta0 - dth, D, lam)) / (2 * dth)
    return bool(d2 > 0)


def tumbling_integrals(top: "TippeTop", theta: ArrayLike, sign: int = 1):
    r"""(D, λ, E) of the tumbling motions at the inclinations ``theta`` [rad] (vectorised).

    ``sign=+1`` for φ̇ > 0 (:func:`tumbling_rates`), ``-1`` for the mirror image;
    the integrals by :func:`ttlib.integrals.integrals` with θ̇ = 0.
    θ ∈ [0, π]; inclinations without a tumbling motion give NaN (the policy of
    :func:`tumbling_rates`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations θ [rad], any shape, in [0, π].
    sign : {+1, -1}, optional
        The sign of φ̇; default +1.

    Returns
    -------
    D, lam : ndarray
        Routh's and Jellett's integrals [kg m²/s], the shape of ``theta``.
    E : ndarray
        Energy [J].

    Raises
    ------
    ValueError
        If ``sign`` is not +1 or -1, or a θ is not finite or outside [0, π].

    Examples
    --------
    The mirror image has the opposite D and λ and the same energy; the centre of
    mass is at rest, so E is the rotational energy plus :math:`mgR(1-\alpha\cos\theta)`:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> D, lam, E = tumbling_integrals(top, [0.5, 2.0])
    >>> Dm, lamm, Em = tumbling_integrals(top, [0.5, 2.0], sign=-1)
    >>> bool(np.allclose(Dm, -D)), bool(np.allclose(lamm, -lam)), bool(np.allclose(Em, E))
    (True, True, True)
    """
    from ..integrals import integrals
    sign = check_sign(sign)
    th = np.asarray(theta, dtype=float)
    phd, w3 = tumbling_rates(top, th)
    return integrals(top, th, 0.0, sign * phd, sign * w3)
