r"""The integrals of the Lagrange top, its effective potential and the cubic f(u) = u̇² with its roots (the turning points)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ..kinematics import as_state, POLE_TOLERANCE
from ..validation import check_finite, check_scalar

if TYPE_CHECKING:  # pragma: no cover
    from .top import LagrangeTop

__all__ = ["STEADY_RTOL", "root_in_bracket", "integrals", "vector_integrals", "effective_potential", "check_integrals", "cubic", "cubic_coefficients", "cubic_roots", "turning_u", "turning_points"]


#: An energy within this relative distance of :math:`\min V_{\rm eff}` (relative to
#: :math:`\max(|E|, |\min V_{\rm eff}|, |Mgl|, L_3^2/2I_3)`) is treated as the
#: minimum itself: a steady precession, :math:`\theta_1 = \theta_2`.
STEADY_RTOL = 1e-12


def root_in_bracket(f, a: float, b: float, fa: float, fb: float) -> float:
    r"""A root of ``f`` in [a, b] given the (sign-correct) end values ``fa``, ``fb``.

    ``scipy.optimize.brentq`` to full double precision.

    Parameters
    ----------
    f : callable
        ``f(x) -> float``.
    a, b : float
        The bracket, ``a < b``.
    fa, fb : float
        ``f(a)``, ``f(b)``, of opposite signs (or one of them zero).

    Returns
    -------
    float
        x in [a, b] with f(x) = 0 to rounding.

    Examples
    --------
    >>> round(root_in_bracket(lambda x: x * x - 2.0, 0.0, 2.0, -2.0, 2.0), 12)
    1.414213562373
    """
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


def integrals(top: "LagrangeTop", theta: ArrayLike, theta_dot: ArrayLike, phi_dot: ArrayLike,
              omega3: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""The integrals :math:`L_3`, :math:`L_z`, :math:`E` from Euler-angle variables.

    :math:`L_3 = I_3\omega_3`,
    :math:`L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta`,
    :math:`E = \tfrac12 I_1(\dot\theta^2+\dot\varphi^2\sin^2\theta) + \tfrac12 I_3\omega_3^2 + Mgl\cos\theta`.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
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
    L3 = top.I3 * w3
    Lz = top.I1 * phd * s2 + L3 * c
    E = 0.5 * top.I1 * (thd**2 + phd**2 * s2) + 0.5 * top.I3 * w3**2 + top.Mgl * c
    return L3, Lz, E


def vector_integrals(top: "LagrangeTop", y: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r""":math:`L_3 = \mathbf L\cdot\hat 3`, :math:`L_z = \mathbf L\cdot\hat z`,
    :math:`E = \tfrac12\omega\cdot\mathbf L + Mgl\,\hat z\cdot\hat 3` from a vector state.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
    y : array_like, shape (6,) or (6, k)
        ``(omega, e3)`` in the inertial frame; regular at the poles.

    Returns
    -------
    L3, Lz, E : ndarray, shape () or (k,)
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    w3 = np.sum(omega * e3, axis=0)
    L = top.I1 * omega + (top.I3 - top.I1) * w3 * e3
    return top.I3 * w3, L[2], 0.5 * np.sum(omega * L, axis=0) + top.Mgl * e3[2]


def effective_potential(top: "LagrangeTop", theta: ArrayLike, L3: ArrayLike, Lz: ArrayLike) -> NDArray:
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
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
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
    return (ta + 2.0 * a * b + tb) / (2.0 * top.I1) + L3**2 / (2.0 * top.I3) + top.Mgl * np.cos(th)


def check_integrals(top: "LagrangeTop", L3, Lz, E) -> tuple[float, float, float]:
    r"""The integrals as floats (0-d arrays accepted), checked.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (unused; for a uniform call).
    L3, Lz, E : float
        [kg m²/s, kg m²/s, J].

    Returns
    -------
    L3, Lz, E : float

    Raises
    ------
    ValueError
        If one is not a finite real number (the message names it).
    """
    return check_scalar("L3", L3), check_scalar("Lz", Lz), check_scalar("E", E)


def cubic(top: "LagrangeTop", L3: float, Lz: float, E: float) -> tuple[NDArray, NDArray]:
    r"""The polynomial :math:`f(u) = \dot u^2`, :math:`u = \cos\theta`, and its real roots.

    .. math::

       f(u) &= \frac{2}{I_1}\Bigl(E - \frac{L_3^2}{2I_3} - Mgl\,u\Bigr)(1-u^2) - \Bigl(\frac{L_z-L_3u}{I_1}\Bigr)^2\\
            &= c_3u^3 + c_2u^2 + c_1u + c_0,

    :math:`c_3 = 2Mgl/I_1`, :math:`c_2 = -2E'/I_1 - L_3^2/I_1^2`,
    :math:`c_1 = -2Mgl/I_1 + 2L_zL_3/I_1^2`, :math:`c_0 = 2E'/I_1 - L_z^2/I_1^2`,
    :math:`E' = E - L_3^2/(2I_3)` [s⁻²].

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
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
    L3, Lz, E = check_integrals(top, L3, Lz, E)
    c = cubic_coefficients(top, L3, Lz, E)
    try:
        u1, u2 = turning_u(top, L3, Lz, E)
    except ValueError:
        roots = cubic_roots(c)
    else:
        roots = np.array([u1, u2] + ([-c[1] / c[0] - u1 - u2] if c[0] != 0.0 else []))
    return c, np.sort(roots)


def cubic_coefficients(top: "LagrangeTop", L3: float, Lz: float, E: float) -> NDArray:
    r"""The coefficients of :math:`f(u) = \dot u^2`, highest power first (numpy.polyval order).

    :math:`f(u) = \frac{2}{I_1}(E - \frac{L_3^2}{2I_3} - Mgl\,u)(1-u^2) - (\frac{L_z - L_3u}{I_1})^2`.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    L3, Lz : float
        [kg m²/s].
    E : float
        [J].

    Returns
    -------
    ndarray, shape (4,)
        [1/s²]; the leading one is :math:`2Mgl/I_1`.
    """
    I1 = top.I1
    Ep = E - L3**2 / (2.0 * top.I3)
    return np.array([2.0 * top.Mgl / I1,
                     -2.0 * Ep / I1 - L3**2 / I1**2,
                     -2.0 * top.Mgl / I1 + 2.0 * Lz * L3 / I1**2,
                     2.0 * Ep / I1 - Lz**2 / I1**2])


def cubic_roots(c: NDArray) -> NDArray:
    r"""The real roots of a polynomial (coefficients highest first), polished by three Newton steps.

    ``numpy.roots`` (eigenvalues of the companion matrix); roots whose imaginary part is
    below 1e-9 of their modulus count as real.  Leading zero coefficients are dropped.

    Parameters
    ----------
    c : ndarray, shape (n + 1,)
        Coefficients, highest power first.

    Returns
    -------
    ndarray, shape (k,)
        The real roots, k ≤ n (empty for a constant).

    Examples
    --------
    >>> sorted(round(float(r), 12) for r in cubic_roots(np.array([1.0, -6.0, 11.0, -6.0])))
    [1.0, 2.0, 3.0]
    """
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


def _veff_min(top: "LagrangeTop", L3: float, Lz: float) -> tuple[float, float]:
    r"""Location :math:`u_*` and value of :math:`\min_\theta V_{\rm eff}`.

    Interior critical points solve :math:`(L_z-L_3u)(uL_z-L_3) + I_1Mgl(1-u^2)^2 = 0`;
    the poles are candidates where :math:`V_{\rm eff}` is finite there.
    """
    k = top.I1 * top.Mgl
    quartic = np.array([k, 0.0, -2.0 * k - L3 * Lz, Lz**2 + L3**2, k - L3 * Lz])
    cand = [0.0]
    if np.any(quartic != 0.0):
        r = cubic_roots(quartic)
        cand += [float(x) for x in r if -1.0 <= x <= 1.0]
    if Lz == L3:
        cand.append(1.0)
    if Lz == -L3:
        cand.append(-1.0)
    cand = np.clip(np.array(cand), -1.0, 1.0)
    V = effective_potential(top, np.arccos(cand), L3, Lz)
    i = int(np.argmin(V))
    return float(cand[i]), float(V[i])


def turning_u(top: "LagrangeTop", L3: float, Lz: float, E: float) -> tuple[float, float]:
    r"""(u1, u2) = (cos theta2, cos theta1): the roots of f bounding the motion in [-1, 1].

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    L3, Lz : float
        The integrals :math:`L_3 = I_3\omega_3` and :math:`L_z` [kg m²/s].
    E : float
        The energy [J].

    Returns
    -------
    u1, u2 : float
        :math:`u_1 \le u_2` in [-1, 1].

    Raises
    ------
    ValueError
        If :math:`E < \min V_{\rm eff}`.
    """
    c = cubic_coefficients(top, L3, Lz, E)
    if not np.any(c):
        raise ValueError("f(u) vanishes identically (a free top at rest): every theta is an "
                         "equilibrium, there are no turning points")
    ustar, Emin = _veff_min(top, L3, Lz)
    scale = max(abs(E), abs(Emin), abs(top.Mgl), L3**2 / (2.0 * top.I3), np.finfo(float).tiny)
    if E < Emin - STEADY_RTOL * scale:
        raise ValueError(f"E = {E!r} is below the minimum of the effective potential, "
                         f"min V_eff = {Emin!r} (at theta = {math.acos(ustar)!r}) for L3 = {L3!r}, "
                         f"Lz = {Lz!r}: no real motion")
    if E <= Emin + STEADY_RTOL * scale:
        return ustar, ustar
    f = lambda u: ((c[0] * u + c[1]) * u + c[2]) * u + c[3]  # noqa: E731
    # f(+-1) = -((Lz -+ L3)/I1)^2 <= 0.  Where it vanishes, f = (1 -+ u) g(u) and the pole is
    # on the orbit iff E >= V_eff(pole) = L3^2/(2 I3) +- Mgl (then it is the turning point).
    V_N = L3**2 / (2.0 * top.I3) + top.Mgl
    V_S = L3**2 / (2.0 * top.I3) - top.Mgl
    tol = STEADY_RTOL * scale
    north = Lz - L3 == 0.0 and E >= V_N - tol
    south = Lz + L3 == 0.0 and E >= V_S - tol
    fN = -((Lz - L3) / top.I1) ** 2 if Lz != L3 else -1.0
    fS = -((Lz + L3) / top.I1) ** 2 if Lz != -L3 else -1.0
    if abs(ustar) == 1.0:       # minimum at a pole (finite there): f > 0 just inside
        f_star = 1.0
    else:
        f_star = 2.0 / top.I1 * (E - Emin) * (1.0 - ustar**2)
    u1 = -1.0 if south else root_in_bracket(f, -1.0, ustar, fS, f_star)
    u2 = 1.0 if north else root_in_bracket(f, ustar, 1.0, f_star, fN)
    return u1, u2


def turning_points(top: "LagrangeTop", L3: float, Lz: float, E: float) -> tuple[float, float]:
    r"""The turning latitudes :math:`\theta_1 \le \theta_2` of the nutation [rad].

    :math:`\cos\theta_1 = u_2`, :math:`\cos\theta_2 = u_1`, the roots of
    :meth:`cubic` that bound the motion in [−1, 1] (found by bracketing
    between the poles and the minimum of :math:`V_{\rm eff}`).  A pole is a
    turning point (θ1 = 0 or θ2 = π) when the axis passes through it
    (:math:`L_z = \pm L_3`).  For :math:`E` at the minimum of
    :math:`V_{\rm eff}` (within :data:`STEADY_RTOL`), θ1 = θ2.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters.
    L3, Lz : float
        The integrals :math:`L_3 = I_3\omega_3` and :math:`L_z` [kg m²/s].
    E : float
        The energy [J].

    Returns
    -------
    theta1, theta2 : float
        [rad], :math:`0 \le \theta_1 \le \theta_2 \le \pi`.

    Raises
    ------
    ValueError
        If :math:`E < \min V_{\rm eff}` for these :math:`L_3, L_z` (the
        message gives the minimum), or for non-finite input.

    Examples
    --------
    >>> from ttlib.lagrange import LagrangeTop
    >>> top = LagrangeTop(I1=1.0, I3=0.5, Mgl=1.0)
    >>> L3, Lz, E = top.integrals(0.5, 0.0, 1.0, 5.0)      # theta_dot = 0 at theta = 0.5
    >>> t1, t2 = turning_points(top, L3, Lz, E)
    >>> bool(abs(t1 - 0.5) < 1e-12 or abs(t2 - 0.5) < 1e-12)
    True
    """
    L3, Lz, E = check_integrals(top, L3, Lz, E)
    u1, u2 = turning_u(top, L3, Lz, E)
    return math.acos(min(u2, 1.0)), math.acos(max(u1, -1.0))
