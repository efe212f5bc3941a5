r"""The nutation period and the advance of φ and ψ per period of the rolling top, by quadrature, and the
rates ω3, φ̇, ψ̇ along a motion with given integrals."""
from __future__ import annotations

from typing import TYPE_CHECKING

import mpmath
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import quad

from ..integrals import routh_d
from ..potential import V_core, g_core, top_constants
from .turning import turning_points

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["rates", "scalar_integrals", "nutation_period", "precession_per_period", "MP_DPS"]


def _omega3(top: "TippeTop", z: NDArray, D: NDArray) -> NDArray:
    return D / (top.I3 * np.sqrt(routh_d(top, z)))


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
    theta, D, lam = np.asarray(theta, float), np.asarray(D, float), np.asarray(lam, float)
    z = np.cos(theta)
    w3 = _omega3(top, z, D)
    N = lam + (top.alpha - z) * top.I3 * w3
    phid = N / (top.I1 * np.sin(theta) ** 2)
    return w3, phid, w3 - phid * z


def scalar_integrals(D: object, lam: object, E: object) -> list[float]:
    """The integrals D, λ [kg m²/s] and E [J] as floats, each a finite scalar.

    Parameters
    ----------
    D, lam, E : float
        Scalars (or 0-d arrays).

    Returns
    -------
    list of float
        ``[D, lam, E]``.

    Raises
    ------
    ValueError
        ``"{name} must be a finite scalar"`` otherwise.
    """
    vals = []
    for name, x in (("D", D), ("lam", lam), ("E", E)):
        x = np.asarray(x, dtype=float)
        if x.ndim != 0 or not np.isfinite(x):
            raise ValueError(f"{name} must be a finite scalar")
        vals.append(float(x))
    return vals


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
        const = top_constants(top, mpmath.mpf)
        Dm, lm, Em = mpmath.mpf(D), mpmath.mpf(lam), mpmath.mpf(E)

        def gap(th):
            return Em - V_core(const, mpmath.cos(th), mpmath.sin(th) ** 2, Dm, lm, sqrt=mpmath.sqrt)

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
            val = mpmath.sqrt(g_core(const, mpmath.cos(th))) * h * mpmath.cos(uu) / mpmath.sqrt(abs(gap(th)))
            out = float(val)
        return out * rate(float(th)) if rate is not None else out
    return f, float(c), float(h)


def _pole_breaks(c: float, h: float) -> list[float]:
    """Break points of u for ``quad`` where the motion passes close to a pole.

    At a turning point a distance δ ≪ h from a pole, the integrand changes on
    the scale θ − θ_turn ~ δ, i.e. on |u ∓ π/2| ~ √(2δ/h), which Gauss–Kronrod
    misses without break points (error ~1e-10 relative, not seen in quad's own
    error estimate).  The points are geometric, from that scale up to 0.3."""
    pts = []
    for dist, end in ((c - h, -1.0), (np.pi - c - h, 1.0)):
        if 0.0 < dist < 1e-2 * h:
            du = np.sqrt(2.0 * dist / h)
            while du < 0.3:
                pts.append(end * (np.pi / 2 - du))
                du *= 4.0
    return sorted(pts)


def _quad(f, what: str, breaks: list[float] | None = None) -> float:
    val, _ = quad(f, -np.pi / 2, np.pi / 2, epsabs=0.0, epsrel=1e-12, limit=200, points=breaks or None)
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
    D, lam, E = scalar_integrals(D, lam, E)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad: "
                         "no nutation period is defined by this quadrature")
    f, c, h = _quad_integrand(top, D, lam, E, th1, th2)
    return 2.0 * _quad(f, "nutation period", _pole_breaks(c, h))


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
    D, lam, E = scalar_integrals(D, lam, E)
    th1, th2 = turning_points(top, D, lam, E, theta0)
    if th1 == 0.0 or th2 == np.pi:
        raise ValueError("the motion passes through a pole, where phi is undefined: "
                         "the advance of phi per period is not defined")
    if th2 - th1 < 1e-7:
        raise ValueError("the motion is (numerically) a precession, theta2 - theta1 < 1e-7 rad")
    f, c, h = _quad_integrand(top, D, lam, E, th1, th2)
    breaks = _pole_breaks(c, h)
    a = _quad(lambda u: f(u, lambda th: float(rates(top, th, D, lam)[1])), "advance of phi", breaks)
    b = _quad(lambda u: f(u, lambda th: float(rates(top, th, D, lam)[2])), "advance of psi", breaks)
    return 2.0 * a, 2.0 * b


