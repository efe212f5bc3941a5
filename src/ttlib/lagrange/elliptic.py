r"""The exact solution of the Lagrange top in Jacobi elliptic functions: the nutation period, the
precession per period, and the whole motion (:func:`exact_motion`)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import ellipj, elliprf, elliprj

from ..kinematics import as_initial_state, euler_to_vector
from .trajectory import LagrangeTrajectory
from .integrals import check_integrals, cubic_coefficients, root_in_bracket, turning_u

if TYPE_CHECKING:  # pragma: no cover
    from .top import LagrangeTop

__all__ = ["nutation_period", "precession_per_period", "exact_motion"]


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


def _pole_polys(top: "LagrangeTop", L3: float, dm: float, dp: float, EpmM: float, EppM: float) -> tuple[NDArray, NDArray]:
    r"""f in pole-centred variables: :math:`f(1-v)` and :math:`f(v-1)`, highest power first.

    :math:`f(1-v) = -\frac{(L_z-L_3)^2}{I_1^2} + \bigl(\frac{4}{I_1}(E'-Mgl) - \frac{2L_3(L_z-L_3)}{I_1^2}\bigr)v
    + \bigl(\frac{4Mgl}{I_1} - \frac{2}{I_1}(E'-Mgl) - \frac{L_3^2}{I_1^2}\bigr)v^2 - \frac{2Mgl}{I_1}v^3`,
    and the mirror image at the south pole; ``dm``, ``dp`` = :math:`L_z\mp L_3`,
    ``EpmM``, ``EppM`` = :math:`E'\mp Mgl`, each formed without cancellation by the caller.
    """
    I1, Mgl = top.I1, top.Mgl
    north = np.array([-2.0 * Mgl / I1, 4.0 * Mgl / I1 - 2.0 * EpmM / I1 - (L3 / I1) ** 2,
                      4.0 * EpmM / I1 - 2.0 * L3 * dm / I1**2, -(dm / I1) ** 2])
    south = np.array([2.0 * Mgl / I1, -4.0 * Mgl / I1 - 2.0 * EppM / I1 - (L3 / I1) ** 2,
                      4.0 * EppM / I1 + 2.0 * L3 * dp / I1**2, -(dp / I1) ** 2])
    return north, south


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
    return root_in_bracket(h, 0.0, interior, lo, hi)


def _orbit(top: "LagrangeTop", c3: float, c2: float, w1: float, w2: float, p_ref: float, q_ref: float,
           L3: float, dm: float, dp: float, EpmM: float, EppM: float) -> _Orbit:
    """Orbit from the roots w1 <= w2 of f(u_ref + w) = c3 w^3 + c2 w^2 + ... (p_ref, q_ref = 1 -+ u_ref)."""
    sigma = 1.0 if c3 >= 0.0 else -1.0
    delta = w2 - w1
    G = -c2 - c3 * (2.0 * w1 + w2) if c3 >= 0.0 else -c2 - c3 * (w1 + 2.0 * w2)
    if not G > 0.0:
        raise ValueError("degenerate orbit: the nutation frequency is not real (G <= 0)")
    m = min(abs(c3) * delta / G, 1.0)
    K = float(elliprf(0.0, 1.0 - m, 1.0)) if m < 1.0 else math.inf
    north, south = _pole_polys(top, L3, dm, dp, EpmM, EppM)
    p_min = _pole_gap(north, p_ref - w2, p_ref, delta)
    q_min = _pole_gap(south, q_ref + w1, q_ref, delta)
    return _Orbit(sigma=sigma, delta=delta, m=m, omega=math.sqrt(G) / 2.0, K=K,
                  p_min=p_min, q_min=q_min, a=dm / (2.0 * top.I1), b=dp / (2.0 * top.I1))


def _orbit_LE(top: "LagrangeTop", L3: float, Lz: float, E: float) -> _Orbit:
    L3, Lz, E = check_integrals(top, L3, Lz, E)
    u1, u2 = turning_u(top, L3, Lz, E)
    c = cubic_coefficients(top, L3, Lz, E)
    Ep = E - L3**2 / (2.0 * top.I3)
    return _orbit(top, c[0], c[1], u1, u2, 1.0, 1.0, L3, Lz - L3, Lz + L3, Ep - top.Mgl, Ep + top.Mgl)


def nutation_period(top: "LagrangeTop", L3: float, Lz: float, E: float) -> float:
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
    float
        T [s] (``inf`` on a separatrix).

    Raises
    ------
    ValueError
        For :math:`E < \min V_{\rm eff}` or non-finite input.

    Examples
    --------
    >>> from ttlib.lagrange import LagrangeTop
    >>> top = LagrangeTop(I1=1.0, I3=0.5, Mgl=1.0)
    >>> L3, Lz, E = top.integrals(0.5, 0.0, 1.0, 5.0)
    >>> T = nutation_period(top, L3, Lz, E)
    >>> m = top.exact_motion([0.5, 0.0, 0.0, 0.0, 1.0, 5.0], [0.0, T])
    >>> bool(abs(m.theta[1] - m.theta[0]) < 1e-9)           # theta returns after one period
    True
    """
    orb = _orbit_LE(top, L3, Lz, E)
    return orb.period if orb.m < 1.0 else math.inf


def precession_per_period(top: "LagrangeTop", L3: float, Lz: float, E: float) -> tuple[float, float]:
    r"""Advance of φ and of ψ over one nutation period [rad].

    .. math::

       \Delta\varphi = \frac{a\,J_p + b\,J_q}{\omega},\qquad
       \Delta\psi = L_3\Bigl(\frac1{I_3}-\frac1{I_1}\Bigr)T + \frac{-a\,J_p + b\,J_q}{\omega},

    with :math:`J_{p,q}` the increase over :math:`x\to x+2K` of
    :math:`\int dx/(1\mp u)`: on the side of the orbit's reference root
    :math:`2\Pi(n,k)/P` (:math:`n = \Delta/P\in[0,1)`), on the other side
    :math:`\frac1S[\frac mN 2K + (1-\frac mN)2\Pi(N,k)]` (see the module docstring),
    :math:`\Pi(n,m) = R_F(0,1-m,1) + \tfrac n3R_J(0,1-m,1,1-n)`.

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
    delta_phi, delta_psi : float
        [rad].

    Raises
    ------
    ValueError
        If the axis reaches a pole (φ is undefined there; the closed form
        does not cover it), on a separatrix (:math:`k = 1`, infinite
        period), or for :math:`E < \min V_{\rm eff}`.
    """
    orb = _orbit_LE(top, L3, Lz, E)
    _check_closed_form(orb)
    Jp, Jq = orb.integrals(None)
    A, B = orb.a * Jp / orb.omega, orb.b * Jq / orb.omega
    return A + B, float(L3) * (1.0 / top.I3 - 1.0 / top.I1) * orb.period - A + B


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


def exact_motion(top: "LagrangeTop", y0: ArrayLike, t: ArrayLike) -> LagrangeTrajectory:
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
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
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
    I1, I3, Mgl = top.I1, top.I3, top.Mgl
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
        return _trajectory(top, tt, np.full(n, th0), ph0 + phd0 * tt, ps0 + (w3 - phd0 * u0) * tt,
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
        w1 = root_in_bracket(f, -q0, 0.0, fS, c0)
        w2 = root_in_bracket(f, 0.0, p0, c0, fN)
    else:                                   # theta_dot0 = 0: u0 is a turning point
        g = lambda w: (c3 * w + c2) * w + c1  # noqa: E731   f(w)/w
        if c1 > 0.0:
            w1, w2 = 0.0, root_in_bracket(g, 0.0, p0, c1, -1.0)
        else:
            w1, w2 = root_in_bracket(g, -q0, 0.0, 1.0, c1), 0.0
    if w2 == w1:
        return steady()
    orb = _orbit(top, c3, c2, w1, w2, p0, q0, L3, dm, dp, half_Kt - Mgl * p0, half_Kt + Mgl * q0)
    _check_closed_form(orb)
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
    return _trajectory(top, tt, theta, phi, psi, theta_dot, phi_dot, w3, L3, Lz, E)


def _trajectory(top: "LagrangeTop", t, theta, phi, psi, theta_dot, phi_dot, w3, L3, Lz, E) -> LagrangeTrajectory:
    n = t.size
    y = np.stack([theta, phi, psi, theta_dot, phi_dot, np.full(n, w3)])
    vec = euler_to_vector(y)
    return LagrangeTrajectory(t=t.copy(), theta=theta, phi=phi, psi=psi, theta_dot=theta_dot,
                              phi_dot=phi_dot, omega3=np.full(n, w3), e3=vec[3:].T.copy(),
                              L3=np.full(n, L3), Lz=np.full(n, Lz), E=np.full(n, E),
                              omega=vec[:3].T.copy(), solver_message="closed form", nfev=0)
