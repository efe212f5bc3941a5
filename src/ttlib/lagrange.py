r"""The heavy symmetric (Lagrange) top with a fixed point.

A body with :math:`I_1 = I_2` (moment of inertia about a transverse axis
through the **fixed point**) and :math:`I_3` (about the symmetry axis) turns
about a fixed pivot on its symmetry axis; gravity acts at the centre of mass
on the axis.  With the z–y–z Euler angles of :mod:`ttlib.kinematics`,

.. math::

   \mathcal L = \tfrac{I_1}{2}(\dot\theta^2 + \dot\varphi^2\sin^2\theta)
              + \tfrac{I_3}{2}(\dot\psi + \dot\varphi\cos\theta)^2 - Mgl\cos\theta,

where :math:`Mgl` [J] is *signed*: :math:`Mgl > 0` is a standing top (the
centre of mass :math:`l\hat 3` above the pivot at :math:`\theta = 0`),
:math:`Mgl < 0` a hanging top, :math:`Mgl = 0` the free (Euler–Poinsot)
symmetric top.  The state is the library's Euler state
``(theta, phi, psi, theta_dot, phi_dot, omega3)`` with
:math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.

Integrals (:meth:`LagrangeTop.integrals`): :math:`L_3 = I_3\omega_3`,
:math:`L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta` [kg m²/s] and
:math:`E = \tfrac12 I_1(\dot\theta^2 + \dot\varphi^2\sin^2\theta) + \tfrac12 I_3\omega_3^2 + Mgl\cos\theta` [J].
Eliminating :math:`\dot\varphi` gives :math:`E = \tfrac12 I_1\dot\theta^2 + V_{\rm eff}(\theta)`
with

.. math::

   V_{\rm eff}(\theta) = \frac{(L_z - L_3\cos\theta)^2}{2I_1\sin^2\theta}
                        + \frac{L_3^2}{2I_3} + Mgl\cos\theta \quad [\mathrm J].

(This is an energy, normalised so that the last identity holds exactly.  Glad,
Petersson and Rauch-Wojciechowski print the potential of the Lagrange top in
another normalisation — without the factor 1/2 and with the gravity term as
:math:`2mgl/I_1` — so their :math:`V_{LT}` is not this function.)  With
:math:`u = \cos\theta`,

.. math::

   \dot u^2 = f(u) = \frac{2}{I_1}\Bigl(E - \frac{L_3^2}{2I_3} - Mgl\,u\Bigr)(1-u^2)
                   - \Bigl(\frac{L_z - L_3u}{I_1}\Bigr)^2 \quad [\mathrm s^{-2}],

a cubic for :math:`Mgl \ne 0`.  Since :math:`f(\pm1)\le 0`, the motion fills
:math:`u_1\le u\le u_2` in :math:`[-1,1]`; the third root is :math:`u_3\ge 1`
for :math:`Mgl>0` and :math:`u_3\le -1` for :math:`Mgl<0`.

**Closed form** (:meth:`LagrangeTop.exact_motion`).  With :math:`\Delta = u_2-u_1`,

* :math:`Mgl > 0`: :math:`u = u_1 + \Delta\,\mathrm{sn}^2(x, k)`,
  :math:`k^2 = \Delta/(u_3-u_1)`, :math:`\omega^2 = Mgl(u_3-u_1)/(2I_1)`;
* :math:`Mgl < 0` (mirror image): :math:`u = u_2 - \Delta\,\mathrm{sn}^2(x, k)`,
  :math:`k^2 = \Delta/(u_2-u_3)`, :math:`\omega^2 = -Mgl(u_2-u_3)/(2I_1) = |Mgl|(u_2-u_3)/(2I_1)`;
* :math:`Mgl = 0`: the limit :math:`u_3\to\pm\infty`, :math:`k = 0`,
  :math:`u = u_1 + \Delta\sin^2 x`, :math:`\omega^2 = -a_2/4` with :math:`a_2 < 0`
  the leading coefficient of the quadratic :math:`f`;

with :math:`x = \omega t + x_0`.  (Check: with :math:`s,c,d = \mathrm{sn},\mathrm{cn},\mathrm{dn}`,
:math:`u-u_1 = \Delta s^2`, :math:`u_2-u = \Delta c^2`, :math:`u_3-u = (u_3-u_1)d^2`
and :math:`\dot u = 2\Delta\omega\,s c d`, so :math:`\dot u^2 = f(u)`; for
:math:`Mgl<0` the same with :math:`u_2-u = \Delta s^2`, :math:`u-u_1 = \Delta c^2`,
:math:`u-u_3 = (u_2-u_3)d^2`.)  In both signs, writing :math:`G = |2Mgl/I_1|\,D`
with :math:`D = u_3-u_1` resp. :math:`u_2-u_3`: :math:`\omega = \sqrt G/2`,
:math:`k^2 = |2Mgl/I_1|\Delta/G`.  The nutation period is :math:`T = 2K(k)/\omega`.

The azimuth and spin follow from partial fractions in :math:`1\mp u`:

.. math::

   \dot\varphi = \frac{L_z - L_3u}{I_1(1-u^2)} = \frac{a}{1-u} + \frac{b}{1+u},\qquad
   \dot\psi = \frac{L_3}{I_3} - \dot\varphi\,u
            = L_3\Bigl(\frac1{I_3}-\frac1{I_1}\Bigr) - \frac{a}{1-u} + \frac{b}{1+u},

:math:`a = (L_z-L_3)/(2I_1)`, :math:`b = (L_z+L_3)/(2I_1)`.  With
:math:`p_{\min} = 1-u_2` and :math:`q_{\min} = 1+u_1` (the closest approaches to the
poles), on the orbit each of :math:`1\mp u` is of one of two forms:

* :math:`d + \Delta\,\mathrm{cn}^2x = P(1-n\,\mathrm{sn}^2x)`, :math:`P = d+\Delta`,
  :math:`n = \Delta/P\in[0,1)` (for :math:`Mgl\ge0` this is :math:`1-u`, :math:`d = p_{\min}`;
  for :math:`Mgl<0` it is :math:`1+u`, :math:`d = q_{\min}`):
  :math:`\int dx/(d+\Delta\mathrm{cn}^2x) = \Pi(n;\mathrm{am}\,x,k)/P`;
* :math:`d + \Delta\,\mathrm{sn}^2x` (the other one), i.e. :math:`n = -\Delta/d`, which is
  large and negative near a pole, where the Carlson form of :math:`\Pi` below cancels.
  With :math:`y = x-K`, :math:`\mathrm{sn}\,x = \mathrm{cd}\,y`:
  :math:`d + \Delta\,\mathrm{cd}^2y = S(1-N\mathrm{sn}^2y)/\mathrm{dn}^2y`,
  :math:`S = d+\Delta`, :math:`N = (k^2d+\Delta)/S\in[k^2,1)`, so
  :math:`\int dx/(d+\Delta\mathrm{sn}^2x) = \frac1S\bigl[\frac{k^2}N\,y + (1-\frac{k^2}N)\,\Pi(N;\mathrm{am}\,y,k)\bigr]`,
  every term positive;

and :math:`\int_0^t dt'/(1\mp u) = [I(x) - I(x_0)]/\omega`.  Here
:math:`\Pi(n;\phi,m) = \sin\phi\,R_F(\cos^2\phi, 1-m\sin^2\phi, 1)
+ \tfrac n3\sin^3\phi\,R_J(\cos^2\phi, 1-m\sin^2\phi, 1, 1-n\sin^2\phi)`
(:math:`|\phi|\le\pi/2`, ``scipy.special.elliprf``/``elliprj``, with
:math:`1-n\sin^2\phi` formed as :math:`(1-n)+n\cos^2\phi`) and
:math:`\Pi(n;\phi+j\pi,m) = \Pi(n;\phi,m) + 2j\,\Pi(n,m)`,
:math:`\Pi(n,m) = R_F(0,1-m,1) + \tfrac n3R_J(0,1-m,1,1-n)`.  The argument is
reduced as :math:`x = x_r + 2jK`, :math:`|x_r|\le K`, so that
:math:`\mathrm{am}\,x = \mathrm{am}\,x_r + j\pi` with :math:`\sin\mathrm{am}\,x_r = \mathrm{sn}\,x_r`,
:math:`\cos\mathrm{am}\,x_r = \mathrm{cn}\,x_r \ge 0` (this is ``ellipj``'s ``ph``,
taken apart exactly).  Where :math:`p_{\min}` or :math:`q_{\min}` would be a small
difference of O(1) numbers, it is re-solved as the root of :math:`f` written in
:math:`v = 1\mp u` (whose constant term :math:`-(L_z\mp L_3)^2/I_1^2` is exact), so that
orbits passing close to a pole keep their accuracy.

Vector form (:meth:`LagrangeTop.vector_rhs`), regular at the poles: with the
angular momentum about the pivot :math:`\mathbf L = \mathbb I\omega`,
:math:`\mathbb I = I_1\mathbb 1 + (I_3-I_1)\hat 3\hat 3^{\mathsf T}`,

.. math::

   \dot{\mathbf L} = l\hat 3\times(-Mg\hat z) = Mgl\,\hat z\times\hat 3,\qquad
   \dot{\hat 3} = \omega\times\hat 3,

i.e. :math:`\dot\omega_3 = 0` and
:math:`I_1\dot\omega = Mgl\,\hat z\times\hat 3 - (I_3-I_1)\omega_3\,\omega\times\hat 3`.
The sign is that of the potential :math:`Mgl\,\hat z\cdot\hat 3`
(torque :math:`-\hat 3\times\partial V/\partial\hat 3`), and is checked against the
Euler–Lagrange equations in the tests.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq
from scipy.special import ellipj, elliprf, elliprj

from .kinematics import (POLE_TOLERANCE, as_initial_state, as_state, euler_to_vector, orientation_state,
                         require_off_pole)
from .simulation import ATOL, RTOL, check_times, sample_path, solve
from .validation import check_angle, check_finite, check_real, check_scalar

__all__ = ["LagrangeTop", "LagrangeTrajectory", "CUSP_RTOL", "STEADY_RTOL"]

#: Default relative tolerance of :meth:`LagrangeTop.nutation_kind` for "φ̇ vanishes
#: exactly at a turning point": :math:`|L_z - L_3\cos\theta_i| \le` rtol :math:`(|L_z|+|L_3|)`.
CUSP_RTOL = 1e-9

#: An energy within this relative distance of :math:`\min V_{\rm eff}` (relative to
#: :math:`\max(|E|, |\min V_{\rm eff}|, |Mgl|, L_3^2/2I_3)`) is treated as the
#: minimum itself: a steady precession, :math:`\theta_1 = \theta_2`.
STEADY_RTOL = 1e-12


@dataclass(frozen=True)
class LagrangeTrajectory:
    r"""A sampled motion of the Lagrange top (simulated or exact).

    All arrays have N rows, one per time of ``t``.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times [s].
    theta, phi, psi : ndarray, shape (N,)
        Euler angles [rad]; φ and ψ continuous (unwrapped).
    theta_dot, phi_dot, omega3 : ndarray, shape (N,)
        [rad/s], :math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.
    e3 : ndarray, shape (N, 3)
        Symmetry axis (unit vector), inertial components.
    L3, Lz, E : ndarray, shape (N,)
        The integrals [kg m²/s, kg m²/s, J] along the path.
    omega : ndarray, shape (N, 3)
        Angular velocity, inertial components [rad/s].
    solver_message : str
        The integrator's final message ("closed form" for :meth:`LagrangeTop.exact_motion`).
    nfev : int
        Right-hand-side evaluations of the integrator (0 for the closed form).
    """

    t: NDArray
    theta: NDArray
    phi: NDArray
    psi: NDArray
    theta_dot: NDArray
    phi_dot: NDArray
    omega3: NDArray
    e3: NDArray
    L3: NDArray
    Lz: NDArray
    E: NDArray
    omega: NDArray
    solver_message: str = field(default="", compare=False)
    nfev: int = field(default=0, compare=False)


def _pi_incomplete(n: float, one_minus_n: float, sn: NDArray, cn: NDArray, dn: NDArray) -> NDArray:
    r""":math:`\Pi(n;\phi,m)`, :math:`0\le n<1`, for :math:`\sin\phi = sn`, :math:`\cos\phi = cn\ge0`,
    :math:`\sqrt{1-m\sin^2\phi} = dn`; :math:`1-n\sin^2\phi` is formed as
    :math:`(1-n) + n\cos^2\phi` (no cancellation for n near 1)."""
    c2, d2 = cn * cn, dn * dn
    out = sn * elliprf(c2, d2, 1.0)
    if n != 0.0:
        out = out + n / 3.0 * sn**3 * elliprj(c2, d2, 1.0, one_minus_n + n * c2)
    return out


def _pi_complete(n: float, one_minus_n: float, m: float) -> float:
    r""":math:`\Pi(n, m) = R_F(0, 1-m, 1) + \tfrac n3 R_J(0, 1-m, 1, 1-n)`."""
    out = float(elliprf(0.0, 1.0 - m, 1.0))
    if n != 0.0:
        out += n / 3.0 * float(elliprj(0.0, 1.0 - m, 1.0, one_minus_n))
    return out


def _pi_along(n: float, one_minus_n: float, m: float, K: float, x: NDArray) -> NDArray:
    r""":math:`\Pi(n;\mathrm{am}\,x, m)` for any real x: :math:`x = x_r + 2jK`, :math:`|x_r|\le K`,
    :math:`\Pi(n;\mathrm{am}\,x_r + j\pi) = \Pi(n;\mathrm{am}\,x_r) + 2j\Pi(n)`."""
    j = np.round(x / (2.0 * K))
    sn, cn, dn, _ = ellipj(x - 2.0 * K * j, m)
    return _pi_incomplete(n, one_minus_n, sn, np.abs(cn), dn) + 2.0 * j * _pi_complete(n, one_minus_n, m)


def _far_integral(d_min: float, delta: float, m: float, K: float, x: NDArray | None) -> NDArray | float:
    r"""Antiderivative of :math:`1/(d + \Delta\,\mathrm{cn}^2x)` in x (or, for ``x=None``, its increase over 2K).

    :math:`d + \Delta\mathrm{cn}^2 = P(1 - n\,\mathrm{sn}^2)`, :math:`P = d+\Delta`, :math:`n = \Delta/P\in[0,1)`:
    the antiderivative is :math:`\Pi(n;\mathrm{am}\,x,m)/P`.
    """
    P = d_min + delta
    n, one_minus_n = delta / P, d_min / P
    if x is None:
        return 2.0 * _pi_complete(n, one_minus_n, m) / P
    return _pi_along(n, one_minus_n, m, K, x) / P


def _near_integral(d_min: float, delta: float, m: float, K: float, x: NDArray | None) -> NDArray | float:
    r"""Antiderivative of :math:`1/(d + \Delta\,\mathrm{sn}^2x)` in x (or its increase over 2K).

    Here :math:`n = -\Delta/d` may be large and negative, where the Carlson form of
    :math:`\Pi` cancels; with :math:`y = x - K`, :math:`\mathrm{sn}^2x = \mathrm{cd}^2y` and
    :math:`d + \Delta\,\mathrm{cd}^2y = S(1 - N\mathrm{sn}^2y)/\mathrm{dn}^2y`, :math:`S = d+\Delta`,
    :math:`N = (md+\Delta)/S\in[m,1)`, so the antiderivative is
    :math:`\frac1S\bigl[\frac mN y + (1-\frac mN)\,\Pi(N;\mathrm{am}\,y,m)\bigr]` with
    :math:`1-N = d(1-m)/S`, :math:`1-m/N = \Delta(1-m)/(md+\Delta)`: all terms positive.
    """
    S = d_min + delta
    if delta == 0.0:                            # no nutation: the integrand is constant
        return 2.0 * K / S if x is None else x / S
    N, one_minus_N = (m * d_min + delta) / S, d_min * (1.0 - m) / S
    mN = m * S / (m * d_min + delta)
    one_minus_mN = delta * (1.0 - m) / (m * d_min + delta)
    if x is None:
        return (mN * 2.0 * K + one_minus_mN * 2.0 * _pi_complete(N, one_minus_N, m)) / S
    y = x - K
    return (mN * y + one_minus_mN * _pi_along(N, one_minus_N, m, K, y)) / S


@dataclass(frozen=True)
class _Orbit:
    r"""u(t) = u_a + sigma Delta sn^2(omega t + x0, m) and the pieces of the φ, ψ integrals.

    ``p_min = 1 - u2``, ``q_min = 1 + u1`` (closest approach to the poles, computed with
    relative accuracy).  For sigma = +1: :math:`1-u = p_{min} + \Delta\mathrm{cn}^2`,
    :math:`1+u = q_{min} + \Delta\mathrm{sn}^2`; for sigma = -1 the other way round.
    """

    sigma: float        # +1 (Mgl >= 0, u_a = u1) or -1 (Mgl < 0, u_a = u2)
    delta: float        # u2 - u1
    m: float            # k^2
    omega: float        # [1/s]
    K: float            # K(m)
    p_min: float        # 1 - u2
    q_min: float        # 1 + u1
    a: float            # (Lz - L3)/(2 I1) [1/s]
    b: float            # (Lz + L3)/(2 I1) [1/s]

    @property
    def period(self) -> float:
        return 2.0 * self.K / self.omega

    def pq(self, sn2: NDArray, cn2: NDArray) -> tuple[NDArray, NDArray]:
        """1 - u and 1 + u from sn^2 and cn^2."""
        if self.sigma > 0:
            return self.p_min + self.delta * cn2, self.q_min + self.delta * sn2
        return self.p_min + self.delta * sn2, self.q_min + self.delta * cn2

    def integrals(self, x: NDArray | None) -> tuple[NDArray | float, NDArray | float]:
        r"""Antiderivatives in x of :math:`1/(1-u)` and :math:`1/(1+u)` (``x=None``: increase over 2K)."""
        fp, fq = (_far_integral, _near_integral) if self.sigma > 0 else (_near_integral, _far_integral)
        zero = 0.0 if x is None else np.zeros_like(x)
        # a term whose coefficient a (b) vanishes is never needed; its pole may even be on the orbit
        Ip = fp(self.p_min, self.delta, self.m, self.K, x) if self.a != 0.0 else zero
        Iq = fq(self.q_min, self.delta, self.m, self.K, x) if self.b != 0.0 else zero
        return Ip, Iq


def _root(f, a: float, b: float, fa: float, fb: float) -> float:
    """A root of ``f`` in [a, b] given the (sign-correct) end values ``fa``, ``fb``."""
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b

    def g(x):
        if x == a:
            return fa
        if x == b:
            return fb
        return f(x)

    return float(brentq(g, a, b, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=1100))


@dataclass(frozen=True)
class LagrangeTop:
    r"""A heavy symmetric top with a fixed point on its axis (the Lagrange top).

    Parameters
    ----------
    I1 : float
        Moment of inertia about a transverse axis through the fixed point
        [kg m²], ``I1 > 0``.
    I3 : float
        Moment of inertia about the symmetry axis [kg m²], ``0 < I3 <= 2 I1``.
    Mgl : float
        Mass times g times the signed distance of the centre of mass from the
        pivot along :math:`\hat 3` [J]; any finite real: ``Mgl > 0`` standing,
        ``Mgl < 0`` hanging, ``0`` free symmetric top.

    Raises
    ------
    ValueError
        If a parameter is not a finite real number or breaks its condition;
        the message names the parameter.
    """

    I1: float
    I3: float
    Mgl: float

    def __post_init__(self) -> None:
        for name in ("I1", "I3", "Mgl"):
            object.__setattr__(self, name, check_real(name, getattr(self, name)))
        for name in ("I1", "I3"):
            if getattr(self, name) <= 0.0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        if self.I3 > 2.0 * self.I1:
            raise ValueError(
                f"I3 must not exceed 2*I1 (no axisymmetric body has I3 > 2 I1), "
                f"got I3={self.I3!r}, I1={self.I1!r}")

    # ================================================================ integrals
    def integrals(self, theta: ArrayLike, theta_dot: ArrayLike, phi_dot: ArrayLike,
                  omega3: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        r"""The integrals :math:`L_3`, :math:`L_z`, :math:`E` from Euler-angle variables.

        :math:`L_3 = I_3\omega_3`,
        :math:`L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta`,
        :math:`E = \tfrac12 I_1(\dot\theta^2+\dot\varphi^2\sin^2\theta) + \tfrac12 I_3\omega_3^2 + Mgl\cos\theta`.

        Parameters
        ----------
        theta, theta_dot, phi_dot, omega3 : array_like
            [rad, rad/s, rad/s, rad/s], broadcast together.

        Returns
        -------
        L3, Lz, E : ndarray
            [kg m²/s, kg m²/s, J], with the broadcast shape of the inputs.

        Raises
        ------
        ValueError
            If an input is not finite.
        """
        th, thd, phd, w3 = np.broadcast_arrays(*map(check_finite, ("theta", "theta_dot", "phi_dot", "omega3"),
                                                        (theta, theta_dot, phi_dot, omega3)))
        s2, c = np.sin(th) ** 2, np.cos(th)
        L3 = self.I3 * w3
        Lz = self.I1 * phd * s2 + L3 * c
        E = 0.5 * self.I1 * (thd**2 + phd**2 * s2) + 0.5 * self.I3 * w3**2 + self.Mgl * c
        return L3, Lz, E

    def vector_integrals(self, y: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        r""":math:`L_3 = \mathbf L\cdot\hat 3`, :math:`L_z = \mathbf L\cdot\hat z`,
        :math:`E = \tfrac12\omega\cdot\mathbf L + Mgl\,\hat z\cdot\hat 3` from a vector state.

        Parameters
        ----------
        y : array_like, shape (6,) or (6, k)
            ``(omega, e3)`` in the inertial frame; regular at the poles.

        Returns
        -------
        L3, Lz, E : ndarray, shape () or (k,)
        """
        arr = as_state(y, 6)
        omega, e3 = arr[:3], arr[3:]
        w3 = np.sum(omega * e3, axis=0)
        L = self.I1 * omega + (self.I3 - self.I1) * w3 * e3
        return self.I3 * w3, L[2], 0.5 * np.sum(omega * L, axis=0) + self.Mgl * e3[2]

    def effective_potential(self, theta: ArrayLike, L3: ArrayLike, Lz: ArrayLike) -> NDArray:
        r"""The effective potential :math:`V_{\rm eff}` [J], so that :math:`E = \tfrac12 I_1\dot\theta^2 + V_{\rm eff}`.

        .. math::

           V_{\rm eff} = \frac{(L_z - L_3\cos\theta)^2}{2I_1\sin^2\theta} + \frac{L_3^2}{2I_3} + Mgl\cos\theta,

        evaluated without cancellation at the poles as
        :math:`\frac{1}{2I_1}\bigl(a^2\frac{1+\cos\theta}{1-\cos\theta} + 2ab
        + b^2\frac{1-\cos\theta}{1+\cos\theta}\bigr) + \frac{L_3^2}{2I_3} + Mgl\cos\theta`
        with :math:`a = (L_z-L_3)/2`, :math:`b = (L_z+L_3)/2`.  At the poles
        (``|sin theta| < POLE_TOLERANCE`` = 1e-12, so that ``numpy.pi`` counts as π): at θ = 0 it is
        ``+inf`` unless :math:`L_z = L_3`, where the finite limit
        :math:`L_3^2/(2I_3) + Mgl` is returned; at θ = π it is ``+inf`` unless
        :math:`L_z = -L_3`, limit :math:`L_3^2/(2I_3) - Mgl`.

        Parameters
        ----------
        theta : array_like
            [rad].
        L3, Lz : array_like
            [kg m²/s]; all three broadcast together.

        Returns
        -------
        ndarray
            [J], broadcast shape.

        Raises
        ------
        ValueError
            If an input is not finite.
        """
        th, L3, Lz = np.broadcast_arrays(*map(check_finite, ("theta", "L3", "Lz"), (theta, L3, Lz)))
        p = 2.0 * np.sin(0.5 * th) ** 2          # 1 - cos(theta), accurate near theta = 0
        q = 2.0 * np.cos(0.5 * th) ** 2          # 1 + cos(theta), accurate near theta = pi
        a, b = 0.5 * (Lz - L3), 0.5 * (Lz + L3)
        pole = np.abs(np.sin(th)) < POLE_TOLERANCE
        north, south = pole & (p < 1.0), pole & (p >= 1.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = np.where(a == 0.0, 0.0, np.where(north, np.inf, a * a * q / p))
            tb = np.where(b == 0.0, 0.0, np.where(south, np.inf, b * b * p / q))
        return (ta + 2.0 * a * b + tb) / (2.0 * self.I1) + L3**2 / (2.0 * self.I3) + self.Mgl * np.cos(th)

    # ============================================================ the cubic f(u)
    def _check_LE(self, L3, Lz, E) -> tuple[float, float, float]:
        return check_scalar("L3", L3), check_scalar("Lz", Lz), check_scalar("E", E)

    def cubic(self, L3: float, Lz: float, E: float) -> tuple[NDArray, NDArray]:
        r"""The polynomial :math:`f(u) = \dot u^2`, :math:`u = \cos\theta`, and its real roots.

        .. math::

           f(u) = \frac{2}{I_1}\Bigl(E - \frac{L_3^2}{2I_3} - Mgl\,u\Bigr)(1-u^2) - \Bigl(\frac{L_z-L_3u}{I_1}\Bigr)^2
                = c_3u^3 + c_2u^2 + c_1u + c_0,

        :math:`c_3 = 2Mgl/I_1`, :math:`c_2 = -2E'/I_1 - L_3^2/I_1^2`,
        :math:`c_1 = -2Mgl/I_1 + 2L_zL_3/I_1^2`, :math:`c_0 = 2E'/I_1 - L_z^2/I_1^2`,
        :math:`E' = E - L_3^2/(2I_3)` [s⁻²].

        Parameters
        ----------
        L3, Lz : float
            [kg m²/s].
        E : float
            [J].

        Returns
        -------
        coeffs : ndarray, shape (4,)
            :math:`(c_3, c_2, c_1, c_0)`, highest power first (``numpy.polyval`` order);
            :math:`c_3 = 0` for the free top.
        roots : ndarray, shape (r,)
            The real roots, sorted ascending, with multiplicity (r ≤ 3, or ≤ 2
            for ``Mgl == 0``).  If :math:`E \ge \min V_{\rm eff}` the two roots in
            [−1, 1] are the turning points of :meth:`turning_points` (found by
            bracketing, reliable also for a double root) and the third comes from
            :math:`u_1+u_2+u_3 = -c_2/c_3`; otherwise the real eigenvalues of
            ``numpy.roots`` (imaginary part below 1e-9 of the modulus), polished
            by Newton's method.
        """
        L3, Lz, E = self._check_LE(L3, Lz, E)
        c = self._coeffs(L3, Lz, E)
        try:
            u1, u2 = self._turning_u(L3, Lz, E)
        except ValueError:
            roots = self._eigen_roots(c)
        else:
            roots = np.array([u1, u2] + ([-c[1] / c[0] - u1 - u2] if c[0] != 0.0 else []))
        return c, np.sort(roots)

    def _coeffs(self, L3: float, Lz: float, E: float) -> NDArray:
        I1 = self.I1
        Ep = E - L3**2 / (2.0 * self.I3)
        return np.array([2.0 * self.Mgl / I1,
                         -2.0 * Ep / I1 - L3**2 / I1**2,
                         -2.0 * self.Mgl / I1 + 2.0 * Lz * L3 / I1**2,
                         2.0 * Ep / I1 - Lz**2 / I1**2])

    @staticmethod
    def _eigen_roots(c: NDArray) -> NDArray:
        cc = np.trim_zeros(c, "f")
        if cc.size < 2:
            return np.array([])
        r = np.roots(cc)
        r = np.real(r[np.abs(r.imag) <= 1e-9 * np.maximum(np.abs(r), 1.0)])
        dc = np.polyder(cc)
        for _ in range(3):
            d = np.polyval(dc, r)
            step = np.where(d != 0.0, np.polyval(cc, r) / np.where(d != 0.0, d, 1.0), 0.0)
            r = r - step
        return r

    def _veff_min(self, L3: float, Lz: float) -> tuple[float, float]:
        r"""Location :math:`u_*` and value of :math:`\min_\theta V_{\rm eff}`.

        Interior critical points solve :math:`(L_z-L_3u)(uL_z-L_3) + I_1Mgl(1-u^2)^2 = 0`;
        the poles are candidates where :math:`V_{\rm eff}` is finite there.
        """
        k = self.I1 * self.Mgl
        quartic = np.array([k, 0.0, -2.0 * k - L3 * Lz, Lz**2 + L3**2, k - L3 * Lz])
        cand = [0.0]
        if np.any(quartic != 0.0):
            r = self._eigen_roots(quartic)
            cand += [float(x) for x in r if -1.0 <= x <= 1.0]
        if Lz == L3:
            cand.append(1.0)
        if Lz == -L3:
            cand.append(-1.0)
        cand = np.clip(np.array(cand), -1.0, 1.0)
        V = self.effective_potential(np.arccos(cand), L3, Lz)
        i = int(np.argmin(V))
        return float(cand[i]), float(V[i])

    def _turning_u(self, L3: float, Lz: float, E: float) -> tuple[float, float]:
        """(u1, u2) = (cos theta2, cos theta1): the roots of f bounding the motion in [-1, 1]."""
        c = self._coeffs(L3, Lz, E)
        if not np.any(c):
            raise ValueError("f(u) vanishes identically (a free top at rest): every theta is an "
                             "equilibrium, there are no turning points")
        ustar, Emin = self._veff_min(L3, Lz)
        scale = max(abs(E), abs(Emin), abs(self.Mgl), L3**2 / (2.0 * self.I3), np.finfo(float).tiny)
        if E < Emin - STEADY_RTOL * scale:
            raise ValueError(f"E = {E!r} is below the minimum of the effective potential, "
                             f"min V_eff = {Emin!r} (at theta = {math.acos(ustar)!r}) for L3 = {L3!r}, "
                             f"Lz = {Lz!r}: no real motion")
        if E <= Emin + STEADY_RTOL * scale:
            return ustar, ustar
        f = lambda u: ((c[0] * u + c[1]) * u + c[2]) * u + c[3]  # noqa: E731
        # f(+-1) = -((Lz -+ L3)/I1)^2 <= 0.  Where it vanishes, f = (1 -+ u) g(u) and the pole is
        # on the orbit iff E >= V_eff(pole) = L3^2/(2 I3) +- Mgl (then it is the turning point).
        V_N = L3**2 / (2.0 * self.I3) + self.Mgl
        V_S = L3**2 / (2.0 * self.I3) - self.Mgl
        tol = STEADY_RTOL * scale
        north = Lz - L3 == 0.0 and E >= V_N - tol
        south = Lz + L3 == 0.0 and E >= V_S - tol
        fN = -((Lz - L3) / self.I1) ** 2 if Lz != L3 else -1.0
        fS = -((Lz + L3) / self.I1) ** 2 if Lz != -L3 else -1.0
        if abs(ustar) == 1.0:       # minimum at a pole (finite there): f > 0 just inside
            f_star = 1.0
        else:
            f_star = 2.0 / self.I1 * (E - Emin) * (1.0 - ustar**2)
        u1 = -1.0 if south else _root(f, -1.0, ustar, fS, f_star)
        u2 = 1.0 if north else _root(f, ustar, 1.0, f_star, fN)
        return u1, u2

    def turning_points(self, L3: float, Lz: float, E: float) -> tuple[float, float]:
        r"""The turning latitudes :math:`\theta_1 \le \theta_2` of the nutation [rad].

        :math:`\cos\theta_1 = u_2`, :math:`\cos\theta_2 = u_1`, the roots of
        :meth:`cubic` that bound the motion in [−1, 1] (found by bracketing
        between the poles and the minimum of :math:`V_{\rm eff}`).  A pole is a
        turning point (θ1 = 0 or θ2 = π) when the axis passes through it
        (:math:`L_z = \pm L_3`).  For :math:`E` at the minimum of
        :math:`V_{\rm eff}` (within :data:`STEADY_RTOL`), θ1 = θ2.

        Raises
        ------
        ValueError
            If :math:`E < \min V_{\rm eff}` for these :math:`L_3, L_z` (the
            message gives the minimum), or for non-finite input.
        """
        L3, Lz, E = self._check_LE(L3, Lz, E)
        u1, u2 = self._turning_u(L3, Lz, E)
        return math.acos(min(u2, 1.0)), math.acos(max(u1, -1.0))

    def _pole_polys(self, L3: float, dm: float, dp: float, EpmM: float, EppM: float) -> tuple[NDArray, NDArray]:
        r"""f in pole-centred variables: :math:`f(1-v)` and :math:`f(v-1)`, highest power first.

        :math:`f(1-v) = -\frac{(L_z-L_3)^2}{I_1^2} + \bigl(\frac{4}{I_1}(E'-Mgl) - \frac{2L_3(L_z-L_3)}{I_1^2}\bigr)v
        + \bigl(\frac{4Mgl}{I_1} - \frac{2}{I_1}(E'-Mgl) - \frac{L_3^2}{I_1^2}\bigr)v^2 - \frac{2Mgl}{I_1}v^3`,
        and the mirror image at the south pole; ``dm``, ``dp`` = :math:`L_z\mp L_3`,
        ``EpmM``, ``EppM`` = :math:`E'\mp Mgl`, each formed without cancellation by the caller.
        """
        I1, Mgl = self.I1, self.Mgl
        north = np.array([-2.0 * Mgl / I1, 4.0 * Mgl / I1 - 2.0 * EpmM / I1 - (L3 / I1) ** 2,
                          4.0 * EpmM / I1 - 2.0 * L3 * dm / I1**2, -(dm / I1) ** 2])
        south = np.array([2.0 * Mgl / I1, -4.0 * Mgl / I1 - 2.0 * EppM / I1 - (L3 / I1) ** 2,
                          4.0 * EppM / I1 + 2.0 * L3 * dp / I1**2, -(dp / I1) ** 2])
        return north, south

    @staticmethod
    def _pole_gap(poly: NDArray, est: float, ref: float, delta: float) -> float:
        """Distance of a turning point from the pole, ``est = ref - w`` refined as a root of ``poly``.

        ``est`` loses relative accuracy only when it is a small difference (``est < ref/4``);
        then the turning point is re-solved in the pole-centred variable, where it is
        well separated from the other roots (``delta > 2 est``).
        """
        if est <= 0.0:
            return 0.0
        if not (est < 0.25 * ref and delta > 2.0 * est):
            return est
        interior = est + 0.5 * delta            # the middle of the orbit, where f > 0
        e3, e2, e1, e0 = poly
        if e0 == 0.0:               # the pole is a root itself (not on the orbit): deflate
            h = lambda v: (e3 * v + e2) * v + e1  # noqa: E731
        else:
            h = lambda v: ((e3 * v + e2) * v + e1) * v + e0  # noqa: E731
        hi = h(interior)
        lo = h(0.0)
        if not (lo < 0.0 < hi):     # rounding (a vanishingly thin orbit): keep the estimate
            return est
        return _root(h, 0.0, interior, lo, hi)

    def _orbit(self, c3: float, c2: float, w1: float, w2: float, p_ref: float, q_ref: float,
               L3: float, dm: float, dp: float, EpmM: float, EppM: float) -> _Orbit:
        """Orbit from the roots w1 <= w2 of f(u_ref + w) = c3 w^3 + c2 w^2 + ... (p_ref, q_ref = 1 -+ u_ref)."""
        sigma = 1.0 if c3 >= 0.0 else -1.0
        delta = w2 - w1
        G = -c2 - c3 * (2.0 * w1 + w2) if c3 >= 0.0 else -c2 - c3 * (w1 + 2.0 * w2)
        if not G > 0.0:
            raise ValueError("degenerate orbit: the nutation frequency is not real (G <= 0)")
        m = min(abs(c3) * delta / G, 1.0)
        K = float(elliprf(0.0, 1.0 - m, 1.0)) if m < 1.0 else math.inf
        north, south = self._pole_polys(L3, dm, dp, EpmM, EppM)
        p_min = self._pole_gap(north, p_ref - w2, p_ref, delta)
        q_min = self._pole_gap(south, q_ref + w1, q_ref, delta)
        return _Orbit(sigma=sigma, delta=delta, m=m, omega=math.sqrt(G) / 2.0, K=K,
                      p_min=p_min, q_min=q_min, a=dm / (2.0 * self.I1), b=dp / (2.0 * self.I1))

    def _orbit_LE(self, L3: float, Lz: float, E: float) -> _Orbit:
        L3, Lz, E = self._check_LE(L3, Lz, E)
        u1, u2 = self._turning_u(L3, Lz, E)
        c = self._coeffs(L3, Lz, E)
        Ep = E - L3**2 / (2.0 * self.I3)
        return self._orbit(c[0], c[1], u1, u2, 1.0, 1.0, L3, Lz - L3, Lz + L3, Ep - self.Mgl, Ep + self.Mgl)

    def nutation_period(self, L3: float, Lz: float, E: float) -> float:
        r"""The period of θ(t), :math:`T = 2K(k)/\omega` [s].

        With the roots of :meth:`cubic`: :math:`\omega^2 = Mgl(u_3-u_1)/(2I_1)`,
        :math:`k^2 = (u_2-u_1)/(u_3-u_1)` for :math:`Mgl>0`;
        :math:`\omega^2 = |Mgl|(u_2-u_3)/(2I_1)`, :math:`k^2 = (u_2-u_1)/(u_2-u_3)`
        for :math:`Mgl<0`; :math:`\omega^2 = -a_2/4`, :math:`k = 0` for
        :math:`Mgl = 0` (:math:`a_2` the leading coefficient of :math:`f`).
        ``scipy``'s parameter is :math:`m = k^2`.  At the minimum of
        :math:`V_{\rm eff}` (steady precession) this is the limit, the period
        of infinitesimal nutation; on a separatrix (:math:`k = 1`, a double
        root at an unstable vertical) it is ``inf``.  A pole on the orbit is
        allowed here (θ stays periodic).

        Raises
        ------
        ValueError
            For :math:`E < \min V_{\rm eff}` or non-finite input.
        """
        orb = self._orbit_LE(L3, Lz, E)
        return orb.period if orb.m < 1.0 else math.inf

    def precession_per_period(self, L3: float, Lz: float, E: float) -> tuple[float, float]:
        r"""Advance of φ and of ψ over one nutation period [rad].

        .. math::

           \Delta\varphi = \frac{a\,J_p + b\,J_q}{\omega},\qquad
           \Delta\psi = L_3\Bigl(\frac1{I_3}-\frac1{I_1}\Bigr)T + \frac{-a\,J_p + b\,J_q}{\omega},

        with :math:`J_{p,q}` the increase over :math:`x\to x+2K` of
        :math:`\int dx/(1\mp u)`: on the side of the orbit's reference root
        :math:`2\Pi(n,k)/P` (:math:`n = \Delta/P\in[0,1)`), on the other side
        :math:`\frac1S[\frac mN 2K + (1-\frac mN)2\Pi(N,k)]` (see the module docstring),
        :math:`\Pi(n,m) = R_F(0,1-m,1) + \tfrac n3R_J(0,1-m,1,1-n)`.

        Raises
        ------
        ValueError
            If the axis reaches a pole (φ is undefined there; the closed form
            does not cover it), on a separatrix (:math:`k = 1`, infinite
            period), or for :math:`E < \min V_{\rm eff}`.
        """
        orb = self._orbit_LE(L3, Lz, E)
        self._check_closed_form(orb)
        Jp, Jq = orb.integrals(None)
        A, B = orb.a * Jp / orb.omega, orb.b * Jq / orb.omega
        return A + B, float(L3) * (1.0 / self.I3 - 1.0 / self.I1) * orb.period - A + B

    @staticmethod
    def _check_closed_form(orb: _Orbit) -> None:
        if orb.p_min <= 0.0:
            raise ValueError("the axis reaches the pole theta = 0 (Lz = L3): phi and psi are not "
                             "defined there and the closed form does not cover this motion")
        if orb.q_min <= 0.0:
            raise ValueError("the axis reaches the pole theta = pi (Lz = -L3): phi and psi are not "
                             "defined there and the closed form does not cover this motion")
        if orb.m >= 1.0:
            raise ValueError("k = 1: the motion lies on a separatrix (it approaches an unstable "
                             "steady motion asymptotically, infinite period); the closed form "
                             "does not cover it")

    # ================================================================ equations
    def euler_rhs(self, t: float, y: ArrayLike) -> NDArray:
        r"""Right-hand side of the Euler–Lagrange equations in Euler angles.

        With :math:`s = \sin\theta`, :math:`c = \cos\theta`:

        .. math::

           \ddot\theta = \dot\varphi^2 sc - \frac{I_3}{I_1}\omega_3\dot\varphi s + \frac{Mgl}{I_1}s,\qquad
           \ddot\varphi = \frac{\dot\theta\,(I_3\omega_3 - 2I_1\dot\varphi c)}{I_1 s},\qquad
           \dot\omega_3 = 0,\qquad \dot\psi = \omega_3 - \dot\varphi c.

        Parameters
        ----------
        t : float
            Time [s] (unused: the system is autonomous).
        y : array_like, shape (6,) or (6, k)
            ``(theta, phi, psi, theta_dot, phi_dot, omega3)``.

        Returns
        -------
        ndarray, shape like ``y``
            ``(theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot, omega3_dot)``.

        Raises
        ------
        ValueError
            At :math:`\theta = 0` or :math:`\pi` (``|sin theta| < 1e-12``), where
            the coordinate equations are singular; use :meth:`vector_rhs` there.
        """
        th, _, _, thd, phd, w3 = as_state(y, 6)
        require_off_pole(th)
        s, c = np.sin(th), np.cos(th)
        I1, I3 = self.I1, self.I3
        thdd = s * (phd**2 * c - I3 / I1 * w3 * phd + self.Mgl / I1)
        phdd = thd * (I3 * w3 - 2.0 * I1 * phd * c) / (I1 * s)
        return np.stack([thd, phd, w3 - phd * c, thdd, phdd, np.zeros_like(w3)])

    def vector_rhs(self, t: float, y: ArrayLike) -> NDArray:
        r"""Right-hand side of the vector equations, regular at the poles.

        .. math::

           \dot\omega = \frac{Mgl\,\hat z\times\hat 3 - (I_3-I_1)(\omega\cdot\hat 3)\,\omega\times\hat 3}{I_1},
           \qquad \dot{\hat 3} = \omega\times\hat 3,

        which is :math:`\frac{d}{dt}(\mathbb I\omega) = Mgl\,\hat z\times\hat 3`
        (gravity's torque about the pivot) with :math:`\omega\cdot\hat 3` constant.

        Parameters
        ----------
        t : float
            Time [s] (unused).
        y : array_like, shape (6,) or (6, k)
            ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)`` [rad/s, -].

        Returns
        -------
        ndarray, shape like ``y``
            ``(d omega/dt, d e3/dt)`` [rad/s², 1/s].
        """
        arr = as_state(y, 6)
        omega, e3 = arr[:3], arr[3:]
        e3dot = np.cross(omega, e3, axis=0)
        w3 = np.sum(omega * e3, axis=0)
        z_x_e3 = np.stack([-e3[1], e3[0], np.zeros_like(e3[2])])
        omega_dot = (self.Mgl * z_x_e3 - (self.I3 - self.I1) * w3 * e3dot) / self.I1
        return np.concatenate([omega_dot, e3dot])

    def _kernel(self):
        """Scalar right-hand side of (omega, e3, b1) for the integrator (plain floats, fast)."""
        I1, dI, Mgl = self.I1, self.I3 - self.I1, self.Mgl

        def f(_t, x):
            w1, w2, w3, n1, n2, n3, b1, b2, b3 = x
            d1, d2, d3 = w2 * n3 - w3 * n2, w3 * n1 - w1 * n3, w1 * n2 - w2 * n1
            k = dI * (w1 * n1 + w2 * n2 + w3 * n3)
            return [(-Mgl * n2 - k * d1) / I1, (Mgl * n1 - k * d2) / I1, -k * d3 / I1,
                    d1, d2, d3,
                    w2 * b3 - w3 * b2, w3 * b1 - w1 * b3, w1 * b2 - w2 * b1]

        return f

    # =============================================================== simulation
    def simulate(self, y0: ArrayLike, t_eval: ArrayLike, *, rtol: float = RTOL, atol: float = ATOL,
                 max_step: float = np.inf) -> LagrangeTrajectory:
        r"""Integrate the vector equations (DOP853) from an Euler state.

        Integrates :meth:`vector_rhs` together with a body axis :math:`b_1`,
        :math:`\dot b_1 = \omega\times b_1`, and reads the Euler angles off
        :math:`(\hat 3, b_1)` with :func:`ttlib.kinematics.euler_along_path`;
        the integration is regular at the poles.  φ and ψ are unwrapped and
        shifted by multiples of 2π so that they start at ``y0``'s values.

        Parameters
        ----------
        y0 : array_like, shape (6,)
            Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
            at ``t_eval[0]`` [rad, rad/s]; may lie at a pole.
        t_eval : array_like, shape (N,)
            Strictly increasing output times [s].
        rtol, atol : float, optional
            Tolerances of DOP853 (default 1e-13 each).
        max_step : float, optional
            Largest step of the solver [s].

        Returns
        -------
        LagrangeTrajectory
            The integrals are computed with :meth:`vector_integrals`.

        Raises
        ------
        ValueError
            For a malformed state or time array, or bad tolerances.
        RuntimeError
            If the solver fails.
        """
        y0 = as_initial_state(y0)
        t = check_times(t_eval)
        sol, t_out, fine = solve(self._kernel(), orientation_state(y0), t, rtol, atol, max_step)
        x, ang = sample_path(sol, t_out, fine)
        for name, i in (("phi", 1), ("psi", 2)):
            ang[name] = ang[name] + 2.0 * np.pi * np.round((y0[i] - ang[name][0]) / (2.0 * np.pi))
        x = x[:6]
        e3 = x[3:] / np.linalg.norm(x[3:], axis=0)
        L3, Lz, E = self.vector_integrals(x)
        return LagrangeTrajectory(t=t_out, **ang, e3=e3.T.copy(), L3=L3, Lz=Lz, E=E,
                                  omega=x[:3].T.copy(), solver_message=str(sol.message),
                                  nfev=int(sol.nfev))

    # ============================================================== closed form
    def exact_motion(self, y0: ArrayLike, t: ArrayLike) -> LagrangeTrajectory:
        r"""The closed-form motion from the Euler state ``y0`` at t = 0.

        :math:`u = \cos\theta = u_a + \sigma\Delta\,\mathrm{sn}^2(\omega t + x_0, k)`
        (module docstring; σ = +1, :math:`u_a = u_1` for :math:`Mgl \ge 0`,
        σ = −1, :math:`u_a = u_2` for :math:`Mgl < 0`), with
        :math:`x_0 = \pm F(\arcsin s_0, k)`,
        :math:`s_0^2 = \sigma(u_0-u_a)/\Delta`, the sign that of
        :math:`\sigma\dot u(0) = -\sigma\dot\theta(0)\sin\theta_0` (+ at a turning
        point).  φ and ψ from the elliptic integrals of the third kind.  The
        roots are those of :math:`f(u_0 + w)`, a cubic in :math:`w` whose
        coefficients come straight from the state (:math:`f(u_0) = \dot\theta_0^2\sin^2\theta_0`,
        :math:`f'(u_0) = 2\ddot u_0`, ...), bracketed in :math:`[-1-u_0, 0]` and
        :math:`[0, 1-u_0]`, so that small nutations keep full relative accuracy.
        A steady motion (:math:`u_1 = u_2` exactly) gives θ ≡ θ0,
        :math:`\varphi = \varphi_0 + \dot\varphi_0t`, :math:`\psi = \psi_0 + (\omega_3-\dot\varphi_0\cos\theta_0)t`.

        Parameters
        ----------
        y0 : array_like, shape (6,)
            Initial Euler state, :math:`0\le\theta_0\le\pi`.
        t : array_like, shape (N,)
            Finite times [s], in any order (negative allowed).

        Returns
        -------
        LagrangeTrajectory
            With the exact :math:`\dot\theta = -\dot u/\sin\theta`,
            :math:`\dot\varphi = a/(1-u) + b/(1+u)`, :math:`\omega_3`, :math:`\hat 3`,
            :math:`\omega` and the (constant) integrals.

        Raises
        ------
        ValueError
            For a malformed state or time array, θ0 outside [0, π], and for the
            motions the closed form does not cover: the axis reaching a pole
            (possible only for :math:`L_z = \pm L_3`, e.g. every planar
            pendulum, where φ jumps by π), and a separatrix (:math:`k = 1`).

        Notes
        -----
        Accuracy is near machine precision (tested against DOP853 to 1e-10
        over several periods), except close to a separatrix: ``ellipj`` takes
        :math:`m = k^2`, not :math:`1-m`, so the relative error grows like
        :math:`\epsilon/(1-k^2)` (e.g. a top released 1e-6 rad from an
        unstable vertical, :math:`1-k^2\sim10^{-12}`, is off by ~1e-4).
        """
        y0 = as_initial_state(y0)
        tt = np.asarray(t, dtype=float)
        if tt.ndim != 1 or tt.size < 1:
            raise ValueError(f"t must be a 1-D array of at least 1 time, got shape {tt.shape}")
        if not np.all(np.isfinite(tt)):
            raise ValueError("t must be finite")
        th0, ph0, ps0, thd0, phd0, w3 = (float(v) for v in y0)
        if not 0.0 <= th0 <= np.pi:
            raise ValueError(f"theta of y0 must lie in [0, pi], got {th0!r}")
        I1, I3, Mgl = self.I1, self.I3, self.Mgl
        u0 = math.cos(th0)
        p0, q0 = 2.0 * math.sin(0.5 * th0) ** 2, 2.0 * math.cos(0.5 * th0) ** 2
        s2 = math.sin(th0) ** 2
        L3 = I3 * w3
        dm = I1 * phd0 * s2 - I3 * w3 * p0           # Lz - L3, without cancellation
        dp = I1 * phd0 * s2 + I3 * w3 * q0           # Lz + L3
        Lz = I1 * phd0 * s2 + L3 * u0
        E = 0.5 * I1 * (thd0**2 + phd0**2 * s2) + 0.5 * I3 * w3**2 + Mgl * u0
        Kt = thd0**2 + phd0**2 * s2                  # 2 (E - L3^2/2I3 - Mgl u0)/I1
        c3 = 2.0 * Mgl / I1
        c2 = 4.0 * Mgl * u0 / I1 - Kt - (L3 / I1) ** 2
        c1 = -2.0 * Mgl * s2 / I1 - 2.0 * u0 * Kt + 2.0 * L3 * phd0 * s2 / I1
        c0 = s2 * thd0**2

        def steady() -> LagrangeTrajectory:
            n = tt.size
            return self._trajectory(tt, np.full(n, th0), ph0 + phd0 * tt, ps0 + (w3 - phd0 * u0) * tt,
                                    np.zeros(n), np.full(n, phd0), w3, L3, Lz, E)

        if c0 == 0.0 and c1 == 0.0:
            return steady()
        f = lambda w: ((c3 * w + c2) * w + c1) * w + c0  # noqa: E731
        # f at the poles (w = p0: u = 1, w = -q0: u = -1) is -((Lz -+ L3)/I1)^2.  Where it
        # vanishes the pole is on the orbit iff E >= V_eff(pole), i.e. iff
        # I1 Kt/2 -+ Mgl (1 -+ u0) >= 0; otherwise f < 0 just inside and the root is interior.
        pole_msg = ("the axis reaches the pole theta = {} (Lz = {}L3): phi and psi are not defined "
                    "there (phi jumps by pi) and the closed form does not cover this motion")
        half_Kt = 0.5 * I1 * Kt
        if dm == 0.0 and half_Kt - Mgl * p0 >= 0.0:
            raise ValueError(pole_msg.format("0", ""))
        if dp == 0.0 and half_Kt + Mgl * q0 >= 0.0:
            raise ValueError(pole_msg.format("pi", "-"))
        fN = -(dm / I1) ** 2 if dm != 0.0 else -1.0
        fS = -(dp / I1) ** 2 if dp != 0.0 else -1.0
        if c0 > 0.0:
            w1 = _root(f, -q0, 0.0, fS, c0)
            w2 = _root(f, 0.0, p0, c0, fN)
        else:                                   # theta_dot0 = 0: u0 is a turning point
            g = lambda w: (c3 * w + c2) * w + c1  # noqa: E731   f(w)/w
            if c1 > 0.0:
                w1, w2 = 0.0, _root(g, 0.0, p0, c1, -1.0)
            else:
                w1, w2 = _root(g, -q0, 0.0, 1.0, c1), 0.0
        if w2 == w1:
            return steady()
        orb = self._orbit(c3, c2, w1, w2, p0, q0, L3, dm, dp, half_Kt - Mgl * p0, half_Kt + Mgl * q0)
        self._check_closed_form(orb)
        delta, sigma, m, K = orb.delta, orb.sigma, orb.m, orb.K
        # initial phase: sn^2(x0) = sigma (u0 - u_a)/Delta, sign of x0 that of sigma u_dot(0)
        s0sq = min(max((-w1 if sigma > 0 else w2) / delta, 0.0), 1.0)
        c0sq = min(max((w2 if sigma > 0 else -w1) / delta, 0.0), 1.0)
        F0 = math.sqrt(s0sq) * float(elliprf(c0sq, 1.0 - m * s0sq, 1.0))
        x0 = F0 if -sigma * math.sin(th0) * thd0 >= 0.0 else -F0
        x = orb.omega * tt + x0
        j = np.round(x / (2.0 * K))
        sn, cn, dn, _ = ellipj(x - 2.0 * K * j, m)
        cn = np.abs(cn)
        p, q = orb.pq(sn * sn, cn * cn)          # 1 - u, 1 + u
        theta = 2.0 * np.arctan2(np.sqrt(p), np.sqrt(q))
        udot = 2.0 * sigma * delta * orb.omega * sn * cn * dn
        theta_dot = -udot / np.sqrt(p * q)
        Ip, Iq = orb.integrals(np.append(x, x0))
        A = orb.a * (Ip[:-1] - Ip[-1]) / orb.omega       # a * int_0^t dt'/(1 - u)
        B = orb.b * (Iq[:-1] - Iq[-1]) / orb.omega       # b * int_0^t dt'/(1 + u)
        phi = ph0 + A + B
        psi = ps0 + L3 * (1.0 / I3 - 1.0 / I1) * tt - A + B
        phi_dot = orb.a / p + orb.b / q
        return self._trajectory(tt, theta, phi, psi, theta_dot, phi_dot, w3, L3, Lz, E)

    def _trajectory(self, t, theta, phi, psi, theta_dot, phi_dot, w3, L3, Lz, E) -> LagrangeTrajectory:
        n = t.size
        y = np.stack([theta, phi, psi, theta_dot, phi_dot, np.full(n, w3)])
        vec = euler_to_vector(y)
        return LagrangeTrajectory(t=t.copy(), theta=theta, phi=phi, psi=psi, theta_dot=theta_dot,
                                  phi_dot=phi_dot, omega3=np.full(n, w3), e3=vec[3:].T.copy(),
                                  L3=np.full(n, L3), Lz=np.full(n, Lz), E=np.full(n, E),
                                  omega=vec[:3].T.copy(), solver_message="closed form", nfev=0)

    # =========================================================== special motions
    def nutation_kind(self, L3: float, Lz: float, E: float, *,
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
        L3, Lz, E = self._check_LE(L3, Lz, E)
        rtol = check_real("rtol", rtol)
        if rtol <= 0.0:
            raise ValueError(f"rtol must be positive, got {rtol!r}")
        if L3 == 0.0 and Lz == 0.0:
            raise ValueError("L3 = Lz = 0: a planar pendulum, phi_dot = 0 throughout; "
                             "no waves, cusps or loops")
        u1, u2 = self._turning_u(L3, Lz, E)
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

    def vertical_rotation(self, omega3: float, theta: float = 0.0) -> NDArray:
        r"""Euler state of a rotation about the vertical: θ ≡ 0 or π, :math:`L_z = \pm L_3`.

        Returns ``(theta, 0, 0, 0, 0, omega3)``; an equilibrium of the vector
        equations for every ``omega3`` (stable or not, see :meth:`sleeping_top_stable`).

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

    def critical_spin(self, theta: float = 0.0) -> float:
        r"""Smallest :math:`|\omega_3|` [rad/s] for a stable vertical rotation at θ = 0 or π.

        At θ = 0 the condition is :math:`L_3^2 > 4I_1Mgl`, at θ = π
        :math:`L_3^2 > -4I_1Mgl`: :math:`\omega_c = 2\sqrt{\pm I_1Mgl}/I_3`, or 0
        when the vertical is below the pivot (always stable).
        """
        theta = check_real("theta", theta)
        if theta not in (0.0, math.pi):
            raise ValueError(f"theta must be 0 or pi for a vertical rotation, got {theta!r}")
        k = self.I1 * self.Mgl * (1.0 if theta == 0.0 else -1.0)
        return 2.0 * math.sqrt(k) / self.I3 if k > 0.0 else 0.0

    def sleeping_top_stable(self, omega3: float, theta: float = 0.0) -> bool:
        r"""Whether the vertical rotation at θ = 0 (or π) is (linearly) stable.

        θ = 0: :math:`L_3^2 > 4I_1Mgl` (the sleeping-top condition for the
        standing top, :math:`Mgl > 0`; always true for :math:`Mgl < 0`);
        θ = π: :math:`L_3^2 > -4I_1Mgl`.  At equality the vertical is marginal
        (returns ``False``); a free top (:math:`Mgl = 0`) needs :math:`L_3 \ne 0`.
        """
        omega3 = check_real("omega3", omega3)
        self.critical_spin(theta)       # validates theta
        sign = 1.0 if theta == 0.0 else -1.0
        return (self.I3 * omega3) ** 2 > 4.0 * self.I1 * self.Mgl * sign

    def planar_pendulum(self, theta0: float, theta_dot0: float, phi0: float = 0.0) -> NDArray:
        r"""Euler state of a planar pendulum, :math:`L_3 = L_z = 0`: ``(theta0, phi0, 0, theta_dot0, 0, 0)``.

        The axis swings in the vertical plane of azimuth ``phi0`` (it passes
        through a pole — φ jumps by π there — so :meth:`exact_motion` does not
        cover it).
        """
        theta0 = check_angle("theta0", theta0, False)
        return np.array([theta0, check_real("phi0", phi0), 0.0,
                         check_real("theta_dot0", theta_dot0), 0.0, 0.0])

    def spherical_pendulum(self, theta0: float, theta_dot0: float, phi_dot0: float,
                           phi0: float = 0.0) -> NDArray:
        r"""Euler state of a spherical pendulum, :math:`L_3 = 0` (:math:`\omega_3 = 0`).

        Returns ``(theta0, phi0, 0, theta_dot0, phi_dot0, 0)``; then
        :math:`L_z = I_1\dot\varphi\sin^2\theta`.
        """
        theta0 = check_angle("theta0", theta0, False)
        return np.array([theta0, check_real("phi0", phi0), 0.0,
                         check_real("theta_dot0", theta_dot0), check_real("phi_dot0", phi_dot0), 0.0])

    def precession_rates(self, theta0: float, omega3: float) -> tuple[float, ...]:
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
        a = self.I1 * cos0 if abs(cos0) >= POLE_TOLERANCE else 0.0     # numpy.pi/2 is the equator
        b = -self.I3 * omega3
        c = self.Mgl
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

    def steady_precession(self, theta0: float, omega3: float, which: str = "slow",
                          phi0: float = 0.0, psi0: float = 0.0) -> NDArray:
        r"""Euler state ``(theta0, phi0, psi0, 0, phi_dot, omega3)`` of a steady precession.

        ``phi_dot`` is the ``"slow"`` or ``"fast"`` rate of :meth:`precession_rates`.

        Raises
        ------
        ValueError
            As :meth:`precession_rates`, for an unknown ``which``, or ``"fast"``
            at θ0 = π/2 (where it does not exist).
        """
        if which not in ("slow", "fast"):
            raise ValueError(f"which must be 'slow' or 'fast', got {which!r}")
        rates = self.precession_rates(theta0, omega3)
        if which == "fast" and len(rates) < 2:
            raise ValueError("at theta0 = pi/2 only the slow precession exists")
        rate = rates[0] if which == "slow" else rates[1]
        return np.array([float(theta0), check_real("phi0", phi0), check_real("psi0", psi0),
                         0.0, rate, float(omega3)])
