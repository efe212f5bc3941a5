r"""A state, and the whole motion, of the rolling top from its integrals (D, λ, E)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..potential import V_core, V_theta, g_coeff, g_core
from ..validation import check_finite, check_sign
from .periods import rates, scalar_integrals
from .turning import turning_points

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["state_from_integrals", "Motion", "motion_from_integrals"]

_EPS = np.finfo(float).eps
#: E - V(theta0) below this fraction of (|E| + mgR) is rounding: theta0 is a turning point
TURNING_POINT_RTOL = 64 * _EPS


def _half_period_integrand(top, D, lam, E, th1, th2):
    r"""dt/du on the substitution θ = θc + Δ sin u, u ∈ (−π/2, π/2): √g Δ cos u / √(E − V).

    E − V is evaluated in extended precision (``numpy.longdouble``): near the
    turning points it is a small difference of nearly equal energies, and in
    double precision its rounding error would limit the period to ~1e-10.
    """
    ld = np.longdouble
    Dl, ll, El = ld(D), ld(lam), ld(E)

    def gap_ld(th):
        z = np.cos(th)
        return El - V_core(top, z, np.sin(th) ** 2, Dl * np.ones_like(z), ll * np.ones_like(z))

    def refine(th):
        # Newton steps in extended precision on E - V = 0 (the double root is off by ~1e-17 rad,
        # which the trapezoidal nodes closest to the turning points would feel)
        th = ld(th)
        if th <= 0 or th >= ld(np.pi):
            return th
        step_fd = ld(1e-7) * max(th, ld(1e-3))
        for _ in range(3):
            f0 = gap_ld(np.asarray([th]))[0]
            df = (gap_ld(np.asarray([th + step_fd]))[0] - gap_ld(np.asarray([th - step_fd]))[0]) / (2 * step_fd)
            if df == 0:
                break
            th = th - f0 / df
        return th

    t1, t2 = refine(th1), refine(th2)
    c = (t1 + t2) / 2
    h = (t2 - t1) / 2

    def dt_du(u):
        u = np.asarray(u, dtype=ld)
        th = np.clip(c + h * np.sin(u), ld(0), ld(np.pi))
        z = np.cos(th)
        gap = np.abs(gap_ld(th))
        return np.asarray(np.sqrt(g_core(top, z)) * h * np.cos(u) / np.sqrt(gap), dtype=float)
    return dt_du, float(c), float(h)


def _at_turning_point(top, D, lam, E, theta0):
    """Whether E - V(theta0) is within the rounding of the energies (theta_dot = 0 to rounding)."""
    gap = E - float(V_theta(top, theta0, D, lam))
    return gap <= TURNING_POINT_RTOL * (abs(E) + top.mgR)


def state_from_integrals(top: "TippeTop", D: float, lam: float, E: float, theta: float,
                         sign: int = 1, phi: float = 0.0, psi: float = 0.0) -> NDArray:
    r"""An Euler state with the integrals (D, λ, E) at inclination θ.

    :math:`\omega_3 = D/(I_3\sqrt{d})`, :math:`\dot\varphi = (\lambda + (\alpha-\cos\theta)I_3\omega_3)/(I_1\sin^2\theta)`,
    :math:`\dot\theta = \pm\sqrt{(E - V)/g}` with the sign ``sign``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : float
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], finite scalars.
    theta : float
        Inclination [rad], strictly between 0 and π.
    sign : {+1, -1}
        Sign of θ̇.
    phi, psi : float
        Azimuth and spin angle [rad] of the state.

    Returns
    -------
    ndarray, shape (6,)
        ``(theta, phi, psi, theta_dot, phi_dot, omega3)`` [rad, rad, rad, rad/s, rad/s, rad/s].

    Raises
    ------
    ValueError
        If θ is at a pole (the Euler state is singular there) or outside the
        allowed region (V > E at θ), or ``sign`` is not ±1.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> y = state_from_integrals(top, 1e-3, 2e-3, 0.9, 1.0)
    >>> [round(float(x), 9) for x in integrals(top, y[0], y[3], y[4], y[5])]
    [0.001, 0.002, 0.9]
    """
    D, lam, E = scalar_integrals(D, lam, E)
    sign = check_sign(sign)
    theta = float(theta)
    if not 0.0 < theta < np.pi:
        raise ValueError("theta must lie strictly between 0 and pi (the Euler angles are singular at the poles)")
    gap = E - V_theta(top, theta, D, lam)
    if gap < -1e-13 * max(abs(E), top.mgR):
        raise ValueError(f"no motion with these integrals reaches theta = {theta:.12g}: "
                         f"V = {E - gap:.12g} J > E = {E:.12g} J")
    w3, phid, _ = rates(top, theta, D, lam)
    thd = sign * np.sqrt(max(gap, 0.0) / g_coeff(top, np.cos(theta)))
    return np.array([theta, phi, psi, thd, phid, w3])


# ----------------------------------------------------------------------------- the whole motion
@dataclass(frozen=True)
class Motion:
    r"""θ(t), φ(t), ψ(t) and the rates, from the integrals by quadrature (:func:`motion_from_integrals`).

    Parameters
    ----------
    t : ndarray, shape (N,)
        Times [s].
    theta, phi, psi : ndarray, shape (N,)
        Euler angles [rad] (φ, ψ continuous).
    theta_dot, phi_dot, omega3 : ndarray, shape (N,)
        Rates [rad/s].
    period : float
        Nutation period [s].
    theta1, theta2 : float
        Turning latitudes [rad].
    """

    t: NDArray
    theta: NDArray
    phi: NDArray
    psi: NDArray
    theta_dot: NDArray
    phi_dot: NDArray
    omega3: NDArray
    period: float
    theta1: float
    theta2: float


class _PeriodicSeries:
    r"""Trigonometric interpolant of a smooth 2π-periodic function from M equispaced samples.

    Samples at :math:`u_k = a + 2\pi k/M`; :math:`f(u) = c_0 + \sum_{n\ge1} 2\,\mathrm{Re}\,c_n e^{in(u-a)}`
    (the Nyquist term halved).  ``antiderivative(u)`` is :math:`c_0 u + \sum 2\,\mathrm{Re}\,c_n e^{in(u-a)}/(in)`.
    """

    def __init__(self, samples: NDArray, a: float):
        M = samples.size
        c = np.fft.rfft(samples) / M
        self.mean = float(c[0].real)
        ck = c[1:].copy()
        if M % 2 == 0:
            ck[-1] *= 0.5
        self.n = np.arange(1, c.size)
        self.c = 2.0 * ck
        self.a = a
        self.tail = float(np.abs(c[-8:]).max() / max(np.abs(c).max(), 1e-300))

    def _sum(self, u: NDArray, coef: NDArray) -> NDArray:
        u = np.asarray(u, float)
        flat = u.ravel()
        out = np.empty(flat.size)
        chunk = max(1, 2_000_000 // max(self.n.size, 1))
        for i in range(0, flat.size, chunk):
            e = np.exp(1j * np.multiply.outer(flat[i:i + chunk] - self.a, self.n))
            out[i:i + chunk] = (e @ coef).real
        return out.reshape(u.shape)

    def __call__(self, u):
        return self.mean + self._sum(u, self.c)

    def antiderivative(self, u):
        return self.mean * np.asarray(u, float) + self._sum(u, self.c / (1j * self.n))


def motion_from_integrals(top: "TippeTop", D: float, lam: float, E: float, t: ArrayLike,
                          theta0: float | None = None, sign: int = 1, phi0: float = 0.0,
                          psi0: float = 0.0) -> Motion:
    r"""The whole motion with integrals (D, λ, E) by quadrature.

    On the substitution :math:`\theta = \theta_c + \Delta\sin u` (
    :math:`\theta_c = (\theta_1+\theta_2)/2`, :math:`\Delta = (\theta_2-\theta_1)/2`) the
    motion is a monotone :math:`u(t)` with :math:`dt/du = \sqrt{g}\,\Delta|\cos u|/\sqrt{E-V}`,
    a smooth :math:`2\pi`-periodic function of u (one period of u is one nutation
    period).  Its antiderivative, and those of :math:`\dot\varphi\,dt/du` and
    :math:`\dot\psi\,dt/du`, are computed from their Fourier series (the
    trapezoidal rule, spectrally accurate for smooth periodic integrands);
    :math:`u(t)` is then found by Newton's method.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : float
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], finite scalars.
    t : array_like, shape (N,)
        Times [s] after the initial state.
    theta0 : float, optional
        Initial inclination, in the allowed region (default: θ1).  Where
        E − V(θ0) is rounding (below ``TURNING_POINT_RTOL`` (|E| + mgR)), θ0 is
        taken as the turning point itself: there (θ0, ``sign``) would fix θ̇
        only to the square root of the rounding error.
    sign : {+1, -1}
        Sign of the initial θ̇ (irrelevant at a turning point).
    phi0, psi0 : float
        Initial azimuth and spin angle [rad].

    Returns
    -------
    Motion
        The sampled motion.

    Raises
    ------
    ValueError
        For bad integrals (as :func:`turning_points`), a motion through a pole or a
        (numerically) precessional motion.
    """
    D, lam, E = scalar_integrals(D, lam, E)
    t = check_finite("t", t)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th1 == 0.0 or th2 == np.pi:
        raise ValueError("the motion passes through a pole; reconstruct it with simulate() instead")
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad")
    dt_du, c, h = _half_period_integrand(top, D, lam, E, th1, th2)

    def rates_u(u):
        th = c + h * np.sin(u)
        w3, phid, psid = rates(top, th, D, lam)
        return th, w3, phid, psid

    M = 128
    while True:
        a = -np.pi / 2 + np.pi / M          # half a step off the turning points
        u = a + 2 * np.pi * np.arange(M) / M
        w = np.abs(dt_du(u))
        _, _, phid, psid = rates_u(u)
        series = [_PeriodicSeries(x, a) for x in (w, w * phid, w * psid)]
        # stop at the rounding floor of E - V near the turning points (~1e-13)
        if max(sr.tail for sr in series) < 1e-12 or M >= 2**14:
            break
        M *= 2
    ft, fp, fs = series
    T = 2 * np.pi * ft.mean

    if theta0 is None:
        u0 = -np.pi / 2 if sign > 0 else np.pi / 2
    elif _at_turning_point(top, D, lam, E, float(theta0)):
        # (theta0, sign) fixes theta_dot only to ~sqrt(rounding of E - V) here: the state
        # is the turning point itself, whatever the sign
        u0 = -np.pi / 2 if abs(theta0 - th1) <= abs(theta0 - th2) else np.pi / 2
    else:
        s = np.clip((float(theta0) - c) / h, -1.0, 1.0)
        u0 = np.arcsin(s) if sign > 0 else np.pi - np.arcsin(s)
    target = t + ft.antiderivative(u0)
    uu = u0 + 2 * np.pi * t / T             # initial guess
    for _ in range(60):
        step = (ft.antiderivative(uu) - target) / ft(uu)
        uu = uu - step
        if np.abs(step).max(initial=0.0) < 4 * _EPS * (1 + np.abs(uu).max(initial=0.0)):
            break
    th, w3, phid, psid = rates_u(uu)
    phi = phi0 + fp.antiderivative(uu) - fp.antiderivative(u0)
    psi = psi0 + fs.antiderivative(uu) - fs.antiderivative(u0)
    thd = h * np.cos(uu) / ft(uu)
    return Motion(t=t, theta=th, phi=phi, psi=psi, theta_dot=thd, phi_dot=phid, omega3=w3,
                  period=float(T), theta1=float(th1), theta2=float(th2))
