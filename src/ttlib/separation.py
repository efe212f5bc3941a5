r"""The quadratures of the separation equation :math:`E = g(z)\dot\theta^2 + V(z, D, \lambda)`.

The potential V and the coefficient g (with :math:`z = \cos\theta`, D Routh's and λ
Jellett's integral) are in :mod:`ttlib.potential`.  This module finds the minimum of V,
the turning points :math:`V = E`, the nutation period and the advance of the angles
per period, and the whole motion from the integrals, by quadrature.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
import mpmath
from scipy.integrate import quad
from scipy.optimize import elementwise

from .integrals import routh_d
from .validation import check_finite, check_sign
from .potential import (  # noqa: F401 - the potential is ttlib.potential's; importable from here
    RATIO_TOL, THETA_GRID, V, V_coefficients, V_core, V_on_grid, V_theta, V_theta_complex, dV_dtheta, g_coeff,
    g_core, vertical_ratio,
)

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = [
    "g_coeff", "V", "V_theta", "V_coefficients", "vertical_ratio", "minimum_of_V", "turning_points",
    "nutation_period", "precession_per_period", "state_from_integrals", "motion_from_integrals",
    "Motion", "THETA_GRID", "rates", "V_theta_complex", "dV_dtheta",
]

_EPS = np.finfo(float).eps
#: turning points closer than this to a pole [rad] are reported as the pole
POLE_SNAP = 1e-9


def _omega3(top: "TippeTop", z: NDArray, D: NDArray) -> NDArray:
    return D / (top.I3 * np.sqrt(routh_d(top, z)))


# ----------------------------------------------------------------------------- minimum
def minimum_of_V(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""The global minimum of :math:`V(\cos\theta, D, \lambda)` over θ ∈ [0, π], vectorised.

    The minimum is bracketed on :data:`THETA_GRID` and refined with
    ``scipy.optimize.elementwise.find_minimum``.  On a vertical-rotation line
    the minimum may sit at the pole itself.  (:func:`ttlib.atlas.minimal_surface`
    computes the same surface faster, by Newton steps on dV/dθ.)

    Parameters
    ----------
        top : TippeTop
            The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.

    Returns
    -------
    E_min : ndarray
        :math:`\min_\theta V` [J], the broadcast shape.
    theta_min : ndarray
        Where it is attained [rad].

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib import atlas
    >>> E, th = minimum_of_V(top, 1e-3, 2e-3)
    >>> E2, th2 = atlas.minimal_surface(top, 1e-3, 2e-3)
    >>> round(float(th), 6), bool(abs(E - E2) <= 1e-14 * abs(E))
    (1.108629, True)
    """
    D = check_finite("D", D)
    lam = check_finite("lam", lam)
    D, lam = np.broadcast_arrays(D, lam)
    shape = D.shape
    Df, lf = D.ravel(), lam.ravel()
    E_out = np.empty(Df.size)
    th_out = np.empty(Df.size)
    grid = np.concatenate([[0.0], THETA_GRID, [np.pi]])
    for start in range(0, Df.size, 4096):
        sl = slice(start, start + 4096)
        Vg = V_on_grid(top, Df[sl], lf[sl])
        k = np.argmin(Vg, axis=-1)
        interior = (k > 0) & (k < grid.size - 1)
        kk = np.clip(k, 1, grid.size - 2)
        x1, x2, x3 = grid[kk - 1], grid[kk], grid[kk + 1]
        # keep the bracket off the poles (V may be infinite there)
        x1 = np.where(kk - 1 == 0, 0.5 * grid[1], x1)
        x3 = np.where(kk + 1 == grid.size - 1, np.pi - 0.5 * (np.pi - grid[-2]), x3)
        rows = np.arange(k.size)
        th = grid[k].copy()
        Ev = Vg[rows, k].copy()
        idx = np.flatnonzero(interior)
        if idx.size:
            res = elementwise.find_minimum(lambda x, Dk, lk: V_theta(top, x, Dk, lk),
                                           (x1[idx], x2[idx], x3[idx]), args=(Df[sl][idx], lf[sl][idx]),
                                           tolerances=dict(xatol=0.0, xrtol=4 * _EPS))
            # the refined minimum can only improve on the grid
            better = res.f_x <= Ev[idx]
            th[idx] = np.where(better, res.x, th[idx])
            Ev[idx] = np.where(better, res.f_x, Ev[idx])
        E_out[sl] = Ev
        th_out[sl] = th
    E_out = E_out.reshape(shape)
    th_out = th_out.reshape(shape)
    return (E_out[()], th_out[()]) if E_out.ndim == 0 else (E_out, th_out)


# ----------------------------------------------------------------------------- turning points
def _check_energy(top, D, lam, E, theta0):
    """theta0 (default: where V is smallest), after checking that E is attainable there."""
    if theta0 is not None:
        theta0 = check_finite("theta0", theta0)
        V0 = V_theta(top, theta0, D, lam)
        if np.all(V0 <= E + 1e-13 * np.maximum(np.abs(E), top.mgR)):
            return theta0              # an allowed point: E is above the minimum of V
    E_min, th_min = minimum_of_V(top, D, lam)
    below = E < E_min - 1e-13 * np.maximum(np.abs(E_min), top.mgR)
    if np.any(below):
        i = np.flatnonzero(np.atleast_1d(below))[0]
        e = np.atleast_1d(E)[i]
        em = np.atleast_1d(E_min)[i]
        raise ValueError(f"no motion has these integrals: E = {e:.12g} J is below the minimum of V, "
                         f"{em:.12g} J (the energy of the precession with these D, lambda)")
    if theta0 is not None:
        raise ValueError("theta0 is not in the allowed region V(cos theta0) <= E")
    theta0 = th_min
    return theta0


def _inside_the_band(top, D, lam, E, theta0):
    """theta0, moved a little into the band where it is (to rounding) a turning point itself.

    A turning point as the reference would leave one of its brackets with E − V ≈ 0
    at the end, of either sign, and the other turning point could be missed.
    """
    t0 = theta0.copy()
    gap = E - V_theta(top, t0, D, lam)
    edge = (gap <= 1e-12 * np.maximum(np.abs(E), top.mgR)) & (t0 > 0.0) & (t0 < np.pi)
    if np.any(edge):
        slope = dV_dtheta(top, t0[edge], D[edge], lam[edge])
        idx = np.flatnonzero(edge)
        for h in (1e-8, 1e-6, 1e-4, 1e-2):
            cand = np.clip(t0[idx] - np.sign(slope) * h, 0.0, np.pi)
            ok = (slope != 0) & (E[idx] - V_theta(top, cand, D[idx], lam[idx]) > 0)
            t0[idx[ok]] = cand[ok]
            idx, slope = idx[~ok], slope[~ok]
            if idx.size == 0:
                break
    return t0


def turning_points(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike,
                   theta0: ArrayLike | None = None) -> tuple[NDArray, NDArray]:
    r"""The latitudes :math:`\theta_1 \le \theta_2` between which the axis moves, vectorised.

    They are the roots of :math:`V(\cos\theta, D, \lambda) = E` on either side
    of the well that contains ``theta0`` (default: the global minimum of V),
    bracketed on :data:`THETA_GRID` and refined with
    ``scipy.optimize.elementwise.find_root`` to full precision.  If the motion
    passes through a pole (possible only on a vertical-rotation line, where V
    is finite there), or turns closer than ``POLE_SNAP`` = 1e-9 rad to it, the
    turning point is reported as 0 or π.

    Parameters
    ----------
        top : TippeTop
            The top's parameters.
    D, lam, E : array_like
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], broadcast together.
    theta0 : array_like, optional
        A latitude [rad] inside the allowed band that selects the well (default: the global minimum of V).

    Returns
    -------
    theta1, theta2 : ndarray
        [rad], the broadcast shape; :math:`V(\cos\theta_i) = E` (or a pole).

    Raises
    ------
    ValueError
        If an argument is not finite, or E is below the minimum of V (no motion has
        these integrals; the message gives the minimum), or ``theta0`` is outside the band.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> E_min, th = minimum_of_V(top, 1e-3, 2e-3)
    >>> t1, t2 = turning_points(top, 1e-3, 2e-3, E_min + 1e-4)
    >>> bool(t1 < th < t2), bool(abs(V_theta(top, t2, 1e-3, 2e-3) - (E_min + 1e-4)) < 1e-15)
    (True, True)
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    theta0 = np.broadcast_to(_check_energy(top, D, lam, E, theta0), D.shape)
    shape = D.shape
    Df, lf, Ef = D.ravel(), lam.ravel(), E.ravel()
    t0f = _inside_the_band(top, Df, lf, Ef, np.array(theta0, dtype=float).ravel())
    th1 = np.empty(Df.size)
    th2 = np.empty(Df.size)
    grid = np.concatenate([[0.0], THETA_GRID, [np.pi]])
    for start in range(0, Df.size, 4096):
        sl = slice(start, start + 4096)
        Dl, ll, El, tl = Df[sl], lf[sl], Ef[sl], t0f[sl]
        f = El[:, None] - V_on_grid(top, Dl, ll)          # >= 0 where allowed
        left = (f < 0) & (grid[None, :] < tl[:, None])
        right = (f < 0) & (grid[None, :] > tl[:, None])
        n = grid.size
        jl = np.where(left.any(axis=1), n - 1 - np.argmax(left[:, ::-1], axis=1), -1)
        jr = np.where(right.any(axis=1), np.argmax(right, axis=1), n)

        def h(th, Dk, lk, Ek):
            return Ek - V_theta(top, th, Dk, lk)

        for side, j, out, pole_value in (("left", jl, th1, 0.0), ("right", jr, th2, np.pi)):
            reaches_pole = (j < 0) | (j >= n)
            jj = np.clip(j, 0, n - 1)
            # the bracket ends at theta0, which is allowed (E - V >= 0 there)
            if side == "left":
                a, b = grid[jj], np.minimum(grid[np.minimum(jj + 1, n - 1)], tl)
            else:
                a, b = np.maximum(grid[np.maximum(jj - 1, 0)], tl), grid[jj]
            # on the pole side the bracket end may be the pole itself, where V = +inf: step off it
            a = np.where(a == 0.0, 1e-300, a)
            b = np.where(b == np.pi, np.nextafter(np.pi, 0), b)
            fa, fb = h(a, Dl, ll, El), h(b, Dl, ll, El)
            ok = ~reaches_pole & (np.sign(fa) != np.sign(fb))
            # no sign change: theta0 is itself (to rounding) the turning point
            root = np.where(np.abs(fa) <= np.abs(fb), a, b)
            idx = np.flatnonzero(ok)
            if idx.size:
                res = elementwise.find_root(h, (a[idx], b[idx]), args=(Dl[idx], ll[idx], El[idx]),
                                            tolerances=dict(xatol=0.0, xrtol=2 * _EPS, fatol=0.0, frtol=0.0))
                root[idx] = res.x
            # closer than POLE_SNAP to a pole the axis passes (to this precision) through it
            near = np.abs(root - pole_value) < POLE_SNAP
            out[sl] = np.where(reaches_pole | near, pole_value, root)
    th1 = th1.reshape(shape)
    th2 = th2.reshape(shape)
    return (th1[()], th2[()]) if th1.ndim == 0 else (th1, th2)


# ----------------------------------------------------------------------------- quadratures
def rates(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""ω3, φ̇, ψ̇ [rad/s] at inclination θ on a motion with integrals D, λ (vectorised).

    :math:`\omega_3 = D/(I_3\sqrt d)`, :math:`\dot\varphi = (\lambda + (\alpha-\cos\theta)I_3\omega_3)/(I_1\sin^2\theta)`,
    :math:`\dot\psi = \omega_3 - \dot\varphi\cos\theta`.

    Parameters
    ----------
        top : TippeTop
            The top's parameters.
    theta : array_like
        Inclination [rad], in (0, π) (not checked; φ̇ is infinite at the poles).
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast with ``theta``.

    Returns
    -------
    omega3, phi_dot, psi_dot : ndarray
        [rad/s], the broadcast shape.
    """
    return _rates(top, np.asarray(theta, float), np.asarray(D, float), np.asarray(lam, float))


def _rates(top, theta, D, lam):
    """ω3, φ̇, ψ̇ as functions of θ on a motion with integrals D, λ."""
    z = np.cos(theta)
    w3 = _omega3(top, z, D)
    N = lam + (top.alpha - z) * top.I3 * w3
    phid = N / (top.I1 * np.sin(theta) ** 2)
    return w3, phid, w3 - phid * z


def _scalar_triple(D, lam, E):
    vals = []
    for name, x in (("D", D), ("lam", lam), ("E", E)):
        x = np.asarray(x, dtype=float)
        if x.ndim != 0 or not np.isfinite(x):
            raise ValueError(f"{name} must be a finite scalar")
        vals.append(float(x))
    return vals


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


#: decimal digits of the arithmetic in which E - V is evaluated for the period quadratures
MP_DPS = 40


def _quad_integrand(top, D, lam, E, th1, th2):
    r"""dt/du for ``scipy.integrate.quad`` on θ = θc + Δ sin u, with E − V in ``MP_DPS``-digit arithmetic.

    Near the turning points E − V is a small difference of nearly equal
    energies; for small nutation amplitudes even extended precision leaves it
    at rounding level where ``quad`` probes, so it is evaluated with mpmath,
    and the turning points are polished in the same arithmetic first.
    Returns ``(f, c, h)`` with ``f(u, rate=None)``; ``rate(theta)`` multiplies
    the integrand (for the advances of φ and ψ).
    """
    with mpmath.workdps(MP_DPS):
        m, R, al, I1, I3, grav = (mpmath.mpf(x) for x in (top.m, top.R, top.alpha, top.I1, top.I3, top.g))
        Dm, lm, Em = mpmath.mpf(D), mpmath.mpf(lam), mpmath.mpf(E)
        beta, gamma, mR2 = m * R**2 / I3, I1 / I3, m * R**2

        def V_mp(th):
            z, s2 = mpmath.cos(th), mpmath.sin(th) ** 2
            A = al - z
            d = gamma + beta * A**2 + beta * gamma * s2
            w3 = Dm / (I3 * mpmath.sqrt(d))
            N = lm + A * I3 * w3
            return m * grav * R * (1 - al * z) + (
                (mR2 * A**2 + I1) * N**2 / (I1**2 * s2) + 2 * mR2 * A * w3 * N / I1 + (mR2 * s2 + I3) * w3**2) / 2

        def gap(th):
            return Em - V_mp(th)

        def polish(th):
            if th <= 0.0 or th >= np.pi:
                return mpmath.mpf(th)
            try:
                return mpmath.findroot(gap, mpmath.mpf(th), tol=mpmath.mpf(10) ** (-2 * MP_DPS // 3))
            except (ValueError, ZeroDivisionError):   # already exact to the working precision
                return mpmath.mpf(th)

        t1, t2 = polish(th1), polish(th2)
        c, h = (t1 + t2) / 2, (t2 - t1) / 2

    def f(u, rate=None):
        with mpmath.workdps(MP_DPS):
            uu = mpmath.mpf(u)
            th = c + h * mpmath.sin(uu)
            z = mpmath.cos(th)
            gz = I3 * (beta * ((al - z) ** 2 + 1 - z**2) + gamma) / 2
            val = mpmath.sqrt(gz) * h * mpmath.cos(uu) / mpmath.sqrt(abs(gap(th)))
            out = float(val)
        return out * rate(float(th)) if rate is not None else out
    return f, float(c), float(h)


def _quad(f, what: str) -> float:
    val, _ = quad(f, -np.pi / 2, np.pi / 2, epsabs=0.0, epsrel=1e-12, limit=200)
    if not np.isfinite(val):
        raise RuntimeError(f"the quadrature for the {what} did not give a finite value")
    return val


def nutation_period(top: "TippeTop", D: float, lam: float, E: float,
                    theta0: float | None = None) -> float:
    r"""Period of θ(t) [s] by quadrature.

    :math:`T = 2\int_{\theta_1}^{\theta_2}\sqrt{g(\cos\theta)/(E - V)}\,d\theta`, with
    :math:`\theta = \tfrac12(\theta_1+\theta_2) + \tfrac12(\theta_2-\theta_1)\sin u`,
    which removes the inverse-square-root singularities at both turning points:

    .. math:: T = 2\int_{-\pi/2}^{\pi/2}\frac{\sqrt{g}\,\tfrac12(\theta_2-\theta_1)\cos u}{\sqrt{E - V}}\,du ,

    a smooth integrand, computed with ``scipy.integrate.quad``.  E − V, a small
    difference of nearly equal energies near the turning points, is evaluated
    with mpmath at ``MP_DPS`` digits, and the turning points are polished in
    that arithmetic.

    Parameters
    ----------
        top : TippeTop
            The top's parameters.
        D, lam, E : float
            Routh's and Jellett's integrals [kg m²/s] and the energy [J], finite scalars.
        theta0 : float, optional
            A latitude [rad] inside the allowed band that selects the well (default: the global minimum of V).

    Returns
    -------
    float
        T [s].

    Raises
    ------
    ValueError
        Below the minimal energy, or for a (numerically) precessional motion.
    RuntimeError
        If the quadrature does not return a finite value.
    """
    D, lam, E = _scalar_triple(D, lam, E)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad: "
                         "no nutation period is defined by this quadrature")
    f, _, _ = _quad_integrand(top, D, lam, E, th1, th2)
    return 2.0 * _quad(f, "nutation period")


def precession_per_period(top: "TippeTop", D: float, lam: float, E: float,
                          theta0: float | None = None) -> tuple[float, float]:
    r"""The advance of φ and of ψ over one nutation period [rad], by quadrature.

    :math:`\Delta\varphi = 2\int_{\theta_1}^{\theta_2}\dot\varphi(\theta)\sqrt{g/(E-V)}\,d\theta`,
    :math:`\Delta\psi = 2\int_{\theta_1}^{\theta_2}(\omega_3 - \dot\varphi\cos\theta)\sqrt{g/(E-V)}\,d\theta`,
    with the substitution of :func:`nutation_period`.

    Parameters
    ----------
        top : TippeTop
            The top's parameters.
        D, lam, E : float
            Routh's and Jellett's integrals [kg m²/s] and the energy [J], finite scalars.
        theta0 : float, optional
            A latitude [rad] inside the allowed band that selects the well (default: the global minimum of V).

    Returns
    -------
    delta_phi, delta_psi : float
        [rad].

    Raises
    ------
    ValueError
        Below the minimal energy, for a (numerically) precessional motion, or for a
        motion through a pole (φ is undefined there).
    RuntimeError
        If a quadrature does not return a finite value.
    """
    D, lam, E = _scalar_triple(D, lam, E)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th1 == 0.0 or th2 == np.pi:
        raise ValueError("the motion passes through a pole, where phi is undefined: "
                         "the advance of phi per period is not defined")
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad")
    f, _, _ = _quad_integrand(top, D, lam, E, th1, th2)
    a = _quad(lambda u: f(u, lambda th: float(_rates(top, th, D, lam)[1])), "advance of phi")
    b = _quad(lambda u: f(u, lambda th: float(_rates(top, th, D, lam)[2])), "advance of psi")
    return 2.0 * a, 2.0 * b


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
    D, lam, E = _scalar_triple(D, lam, E)
    sign = check_sign(sign)
    theta = float(theta)
    if not 0.0 < theta < np.pi:
        raise ValueError("theta must lie strictly between 0 and pi (the Euler angles are singular at the poles)")
    gap = E - V_theta(top, theta, D, lam)
    if gap < -1e-13 * max(abs(E), top.mgR):
        raise ValueError(f"no motion with these integrals reaches theta = {theta:.12g}: "
                         f"V = {E - gap:.12g} J > E = {E:.12g} J")
    w3, phid, _ = _rates(top, theta, D, lam)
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
        Initial inclination, in the allowed region (default: θ1).
    sign : {+1, -1}
        Sign of the initial θ̇.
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
    D, lam, E = _scalar_triple(D, lam, E)
    t = check_finite("t", t)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th1 == 0.0 or th2 == np.pi:
        raise ValueError("the motion passes through a pole; reconstruct it with simulate() instead")
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad")
    dt_du, c, h = _half_period_integrand(top, D, lam, E, th1, th2)

    def rates_u(u):
        th = c + h * np.sin(u)
        w3, phid, psid = _rates(top, th, D, lam)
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
