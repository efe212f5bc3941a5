r"""The inverting tippe top, read through the integrals of the rolling top.

A sliding top (:mod:`ttlib.sliding`) started from a fast spin near θ = 0
rises to the inverted spin at θ = π.  At each instant its state
:math:`(\omega, \hat 3)` defines the triple (D, λ, E) that a *rolling* top
with that state would keep for ever (:func:`rolling_integrals`): λ is
Jellett's integral, conserved by the sliding top too; E decreases; D drifts.

The paper's picture, "the rising is a nutation of the rolling sphere plus a
drift", is tested by comparing the observed wobble of θ(t) (successive maxima
and minima, :func:`wobble_cycles`) with

* the nutation of the rolling top with the instantaneous integrals:
  turning points θ1, θ2 and period from :mod:`ttlib.separation`
  (:func:`rolling_nutation`), and
* the nutation of the same top on a *frictionless* plane from the same state
  (:func:`free_nutation`): with a vertical contact force,
  :math:`L_z`, :math:`L_3 = I_3\omega_3` and the energy without the horizontal
  motion of the centre of mass are conserved, and

  .. math::

     E_f &= \tfrac12(I_1 + mR^2\alpha^2\sin^2\theta)\dot\theta^2
         + \frac{(L_z - L_3\cos\theta)^2}{2I_1\sin^2\theta}\\
         &\quad + \frac{L_3^2}{2I_3} + mgR(1-\alpha\cos\theta).

The viscous friction relaxes the sliding velocity at the rate
:math:`\mu g` [1/s]; when that is slow compared with the nutation frequency,
the wobble is the free nutation, when fast, the rolling one.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

from . import separation as S
from .integrals import vector_integrals
from .sliding import SlidingTrajectory, simulate_sliding

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["INVERSION_OMEGA3", "INVERSION_MU", "INVERSION_THETA0", "simulate_inversion",
           "rolling_integrals", "WobbleCycles", "wobble_cycles", "rolling_nutation", "free_nutation",
           "NutationComparison", "compare_nutation"]

#: initial spin [rad/s] of the book's inversion (about 16 turns per second)
INVERSION_OMEGA3 = 100.0
#: friction coefficient [s/m] of the book's inversion (F_f = -mu g_n v_A)
INVERSION_MU = 0.3
#: initial inclination [rad] of the book's inversion
INVERSION_THETA0 = 0.1


def simulate_inversion(top: "TippeTop", t: ArrayLike, *, omega3: float = INVERSION_OMEGA3,
                       mu: float = INVERSION_MU, theta0: float = INVERSION_THETA0,
                       **kwargs: Any) -> SlidingTrajectory:
    r"""Simulate the sliding top from a fast spin near θ = 0 (axis at rest, rolling start).

    Initial state :math:`(\theta_0, 0, 0, 0, 0, \omega_3)`, contact point at rest
    (the default ``v0`` of :func:`ttlib.sliding.simulate_sliding`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    t : array_like, shape (N,)
        Output times [s], strictly increasing.
    omega3 : float, optional
        Initial spin [rad/s]; default :data:`INVERSION_OMEGA3` (100).
    mu : float, optional
        Friction coefficient [s/m]; default :data:`INVERSION_MU` (0.3).
    theta0 : float, optional
        Initial inclination [rad], in (0, π); default
        :data:`INVERSION_THETA0` (0.1).
    **kwargs
        Passed to :func:`ttlib.sliding.simulate_sliding`.

    Returns
    -------
    SlidingTrajectory
        The motion at the times ``t`` (shorter if the contact is lost).

    Raises
    ------
    ValueError
        If ``theta0`` is not in (0, π), and every error of
        :func:`ttlib.sliding.simulate_sliding` (bad ``mu``, ``t`` or
        ``omega3``, e.g. a non-finite spin).
    RuntimeError
        If the solver fails.

    Examples
    --------
    The first 0.2 s of the book's inversion: Jellett's λ is conserved, the
    energy decreases:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_inversion(top, np.linspace(0.0, 0.2, 5))
    >>> bool(np.ptp(traj.lam) < 1e-12 * abs(traj.lam[0])), bool(np.all(np.diff(traj.E) < 0))
    (True, True)
    """
    theta0 = float(theta0)
    if not 0.0 < theta0 < np.pi:
        raise ValueError(f"theta0 must lie in (0, pi), got {theta0!r}")
    return simulate_sliding(top, [theta0, 0.0, 0.0, 0.0, 0.0, float(omega3)], t, mu, **kwargs)


def rolling_integrals(top: "TippeTop", traj: SlidingTrajectory) -> tuple[NDArray, NDArray, NDArray]:
    r"""(D, λ, E) [kg m²/s, kg m²/s, J] of the rolling top with the instantaneous state of ``traj``.

    The vector formulas (:func:`ttlib.integrals.vector_integrals`) with the
    rolling velocity :math:`-\omega\times a` of the centre of mass, regular at
    the poles; away from them equal to :func:`ttlib.integrals.integrals` of
    (θ, θ̇, φ̇, ω3).  D and λ equal ``traj.D``, ``traj.lam``; E differs from
    ``traj.E`` by :math:`\tfrac12 m(|v_{CM}|^2 - |\omega\times a|^2)`, the
    kinetic energy of the actual minus that of the rolling motion of the
    centre of mass.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    traj : SlidingTrajectory
        A sampled sliding motion (N samples).

    Returns
    -------
    D : ndarray, shape (N,)
        Routh's integral [kg m²/s].
    lam : ndarray, shape (N,)
        Jellett's integral [kg m²/s].
    E : ndarray, shape (N,)
        Rolling energy [J].

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_inversion(top, np.linspace(0.0, 0.2, 5))
    >>> D, lam, E = rolling_integrals(top, traj)
    >>> v_roll = -np.cross(traj.omega, top.R * (top.alpha * traj.e3 - [0, 0, 1]))
    >>> kinetic = 0.5 * top.m * (np.sum(traj.com_velocity**2, axis=1) - np.sum(v_roll**2, axis=1))
    >>> bool(np.allclose(lam, traj.lam) and np.allclose(traj.E - E, kinetic, rtol=1e-9, atol=1e-15))
    True
    """
    return vector_integrals(top, np.hstack([traj.omega, traj.e3]).T)


# ----------------------------------------------------------------------------- observed wobble
@dataclass(frozen=True)
class WobbleCycles:
    r"""The wobble of θ(t), cycle by cycle (a cycle runs from one maximum of θ to the next).

    Extremes are located by a parabola through the three samples around each
    discrete extremum (error :math:`O(\Delta t^3)` in the time).

    Attributes
    ----------
    index : ndarray of int, shape (K,)
        Sample index of the maximum that starts each cycle.
    t_start, t_end : ndarray, shape (K,)
        Times of the two maxima [s].
    theta_max : ndarray, shape (K,)
        θ at the starting maximum [rad].
    theta_max_next : ndarray, shape (K,)
        θ at the ending maximum [rad].
    theta_min : ndarray, shape (K,)
        Smallest θ within the cycle [rad].
    period : ndarray, shape (K,)
        ``t_end - t_start`` [s].

    See Also
    --------
    wobble_cycles : Makes it.
    """

    index: NDArray
    t_start: NDArray
    t_end: NDArray
    theta_max: NDArray
    theta_max_next: NDArray
    theta_min: NDArray
    period: NDArray


def _parabolic(t: NDArray, y: NDArray, k: NDArray) -> tuple[NDArray, NDArray]:
    y0, y1, y2 = y[k - 1], y[k], y[k + 1]
    den = y0 - 2.0 * y1 + y2
    delta = np.where(den != 0.0, 0.5 * (y0 - y2) / np.where(den != 0.0, den, 1.0), 0.0)
    dt = t[k + 1] - t[k]
    return t[k] + delta * dt, y1 - 0.25 * (y0 - y2) * delta


def wobble_cycles(t: ArrayLike, theta: ArrayLike) -> WobbleCycles:
    r"""Split θ(t), uniformly sampled, into the cycles of its wobble.

    Parameters
    ----------
    t : array_like, shape (N,)
        Uniformly spaced, increasing times [s], N ≥ 5.
    theta : array_like, shape (N,)
        Inclination [rad].  The sampling must resolve the wobble (several
        samples per cycle).

    Returns
    -------
    WobbleCycles
        K cycles, K + 1 the number of interior local maxima of the samples.

    Raises
    ------
    ValueError
        If ``t`` and ``theta`` are not 1-D of the same length at least 5, if
        ``t`` is not increasing and uniform (to 1e-9 relative), or if θ(t) has
        fewer than two local maxima.

    Examples
    --------
    A cosine of period 0.25 s:

    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 401)
    >>> cyc = wobble_cycles(t, 1.0 + 0.1 * np.cos(2 * np.pi * t / 0.25))
    >>> [round(float(x), 9) for x in cyc.period], [round(float(x), 9) for x in cyc.theta_min]
    ([0.25, 0.25], [0.9, 0.9])
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(theta, dtype=float)
    if t.ndim != 1 or t.shape != y.shape or t.size < 5:
        raise ValueError("t and theta must be 1-d arrays of the same length (at least 5 samples)")
    dt = np.diff(t)
    if not np.all(dt > 0) or np.ptp(dt) > 1e-9 * dt.mean():
        raise ValueError("t must be uniformly spaced and increasing")
    d = np.diff(y)
    kmax = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0)) + 1
    if kmax.size < 2:
        raise ValueError("theta(t) has fewer than two local maxima: no wobble cycle to measure")
    tm, ym = _parabolic(t, y, kmax)
    # minimum between consecutive maxima: the first discrete minimum of each segment, then a parabola
    seg_min = np.minimum.reduceat(y, kmax)[:-1]
    span = np.arange(kmax[0], kmax[-1])
    seg = np.repeat(np.arange(kmax.size - 1), np.diff(kmax))
    first = np.unique(seg[y[span] == seg_min[seg]], return_index=True)[1]
    kmin = span[np.flatnonzero(y[span] == seg_min[seg])[first]]
    inner = (kmin > 0) & (kmin < y.size - 1)
    _, yn = _parabolic(t, y, np.clip(kmin, 1, y.size - 2))
    theta_min = np.where(inner, yn, y[kmin])
    return WobbleCycles(index=kmax[:-1], t_start=tm[:-1], t_end=tm[1:], theta_max=ym[:-1],
                        theta_max_next=ym[1:], theta_min=theta_min, period=np.diff(tm))


# ----------------------------------------------------------------------------- predictions
def rolling_nutation(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike,
                     theta0: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Turning points θ1 ≤ θ2 [rad] and period [s] of the rolling top's nutation through ``theta0``.

    :func:`ttlib.separation.turning_points` (vectorised, the well containing
    ``theta0``) and :func:`ttlib.separation.nutation_period` (one quadrature
    per triple; ``nan`` for a numerical precession).  Where a sampled state lies a
    rounding error below the potential (:math:`E < V(\cos\theta_0)`), E is raised to
    :math:`V(\cos\theta_0)`: θ0 is then itself a turning point.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J].
    theta0 : array_like
        An inclination of the motion [rad] (clipped into
        [1e-12, π − 1e-12]); all four broadcast together.

    Returns
    -------
    theta1 : ndarray
        Smaller turning point [rad], the broadcast shape.
    theta2 : ndarray
        Larger turning point [rad].
    period : ndarray
        Nutation period [s] (``nan`` where θ2 − θ1 < 1e-7).

    See Also
    --------
    free_nutation : The same on a frictionless plane.

    Examples
    --------
    The quadrature's period is the spacing of the maxima of θ in a
    simulation (:func:`ttlib.simulation.axis_turning_times`):

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> from ttlib.simulation import axis_turning_times
    >>> th1, th2, T = rolling_nutation(top, *integrals(top, 0.5, 0.0, 5.0, 30.0), 0.5)
    >>> round(float(th1), 6), round(float(th2), 9), round(float(T), 6)
    (0.307874, 0.5, 0.140525)
    >>> t_max = axis_turning_times(top, [0.5, 0, 0, 0, 5.0, 30.0], 0.3, which="max")
    >>> bool(np.isclose(np.diff(t_max)[0], T, rtol=1e-8))
    True
    """
    D, lam, E, th0 = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (D, lam, E, theta0)))
    th0 = np.clip(th0, 1e-12, np.pi - 1e-12)
    # the sampled state lies in the allowed region to rounding: lift E onto V where it falls a hair below
    V0 = S.V_theta(top, th0, D, lam)
    E = np.maximum(E, V0)
    th1, th2 = S.turning_points(top, D, lam, E, th0)
    period = np.full(D.shape, np.nan)
    flat = period.reshape(-1)
    for i, (d, la, e, t0, a, b) in enumerate(zip(D.ravel(), lam.ravel(), E.ravel(), th0.ravel(),
                                                np.ravel(th1), np.ravel(th2))):
        if b - a >= 1e-7:
            flat[i] = S.nutation_period(top, d, la, e, t0)
    return np.asarray(th1), np.asarray(th2), period


def _free_parts(top: "TippeTop", omega: NDArray, e3: NDArray):
    r"""θ, :math:`E_f - L_3^2/(2I_3)`, :math:`L_z`, :math:`L_3` of the frictionless-plane top, shapes (K,).

    The constant :math:`L_3^2/(2I_3)` is taken out of the energy analytically
    (:math:`\tfrac12\omega\cdot L - L_3^2/(2I_3) = \tfrac12 I_1|\omega - \omega_3\hat 3|^2`),
    which would otherwise swamp the θ-dependent part for a fast spin.
    """
    w3 = np.sum(omega * e3, axis=1)
    L = top.I1 * omega + (top.I3 - top.I1) * w3[:, None] * e3
    w_perp = omega - w3[:, None] * e3
    cz = np.clip(e3[:, 2], -1.0, 1.0)
    zdot = -top.R * top.alpha * np.cross(omega, e3)[:, 2]
    Ef = 0.5 * top.I1 * np.sum(w_perp**2, axis=1) + 0.5 * top.m * zdot**2 + top.mgR * (1.0 - top.alpha * cz)
    theta = np.arctan2(np.hypot(e3[:, 0], e3[:, 1]), e3[:, 2])
    return theta, Ef, L[:, 2], top.I3 * w3


def _free_V(top, th, Lz, L3):
    """V_f - L_3^2/(2 I_3)."""
    s2 = np.sin(th) ** 2
    return (Lz - L3 * np.cos(th)) ** 2 / (2 * top.I1 * s2) + top.mgR * (1.0 - top.alpha * np.cos(th))


def free_nutation(top: "TippeTop", omega: ArrayLike, e3: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Turning points and period of the top on a frictionless plane from the state (ω, 3̂).

    :math:`\dot\theta^2 = (E_f - V_f(\theta))/g_f(\theta)` with
    :math:`g_f = \tfrac12(I_1 + mR^2\alpha^2\sin^2\theta)` and
    :math:`V_f = (L_z - L_3\cos\theta)^2/(2I_1\sin^2\theta) + L_3^2/(2I_3) + mgR(1-\alpha\cos\theta)`
    (module docstring); the roots of :math:`E_f = V_f` around the present θ
    by ``brentq`` and :math:`T = 2\int_{\theta_1}^{\theta_2}\sqrt{g_f/(E_f-V_f)}\,d\theta`
    by ``quad`` on :math:`\theta = \theta_c + \Delta\sin u`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega : array_like, shape (K, 3) or (3,)
        Angular velocity [rad/s], inertial components.
    e3 : array_like, shape (K, 3) or (3,)
        Symmetry axis [-], away from the poles.

    Returns
    -------
    theta1 : ndarray, shape (K,)
        Smaller turning point [rad].
    theta2 : ndarray, shape (K,)
        Larger turning point [rad].
    period : ndarray, shape (K,)
        Period [s]; ``nan`` where θ2 − θ1 < 1e-7 or the quadrature
        is not accurate to 1e-6 (an amplitude at the rounding level of :math:`E_f - V_f`).

    Raises
    ------
    ValueError
        If ``omega`` and ``e3`` do not have the same shape (K, 3), or a state
        is within 1e-6 rad of a pole.

    See Also
    --------
    rolling_nutation : The same for the rolling top.

    Examples
    --------
    From a state with θ̇ = 0 the present θ is a turning point, and the
    frictionless top nutates faster and deeper than the rolling one
    (:func:`rolling_nutation` gives 0.3079 rad and 0.1405 s):

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import euler_to_vector
    >>> y = euler_to_vector([0.5, 0.0, 0.0, 0.0, 5.0, 30.0])
    >>> th1, th2, T = free_nutation(top, y[:3], y[3:])
    >>> round(float(th1[0]), 6), round(float(th2[0]), 9), round(float(T[0]), 6)
    (0.220284, 0.5, 0.127417)
    """
    omega = np.atleast_2d(np.asarray(omega, dtype=float))
    e3 = np.atleast_2d(np.asarray(e3, dtype=float))
    if omega.shape != e3.shape or omega.shape[-1] != 3:
        raise ValueError("omega and e3 must have the same shape (K, 3)")
    th, Ef, Lz, L3 = _free_parts(top, omega, e3)
    if np.any((th < 1e-6) | (th > np.pi - 1e-6)):
        raise ValueError("the states must be away from the poles (sin theta > 1e-6)")
    th1, th2, T = np.empty_like(th), np.empty_like(th), np.full_like(th, np.nan)
    offsets = np.concatenate([[0.0], np.geomspace(1e-10, np.pi, 400)])
    for i in range(th.size):
        def gap(x, i=i):
            return Ef[i] - _free_V(top, x, Lz[i], L3[i])
        t0 = th[i]
        ends = []
        for sign, limit in ((-1.0, 0.0), (1.0, np.pi)):
            x = t0 + sign * offsets
            x = x[(x > 0.0) & (x < np.pi)]
            f = gap(x[1:])
            j = np.flatnonzero(f < 0)
            if j.size == 0:                     # allowed up to the pole (cannot happen for L_z != L_3)
                ends.append(limit)
            elif j[0] == 0:                      # t0 is itself the turning point on this side
                ends.append(t0)
            else:
                lo, hi = sorted((x[j[0]], x[j[0] + 1]))
                ends.append(brentq(gap, lo, hi, xtol=1e-15))
        a, b = ends
        th1[i], th2[i] = a, b
        if b - a >= 1e-7:
            c, hw = 0.5 * (a + b), 0.5 * (b - a)

            def dt_du(u, i=i, c=c, hw=hw):
                x = c + hw * np.sin(u)
                gf = 0.5 * (top.I1 + top.m * (top.R * top.alpha * np.sin(x)) ** 2)
                return np.sqrt(gf) * hw * np.cos(u) / np.sqrt(max(gap(x), 1e-300))
            with warnings.catch_warnings():      # judged by the error estimate instead
                warnings.simplefilter("ignore", IntegrationWarning)
                val, err = quad(dt_du, -np.pi / 2, np.pi / 2, epsabs=0.0, epsrel=1e-10, limit=200)[:2]
            # an amplitude at the rounding level of E_f - V_f leaves the quadrature inaccurate
            T[i] = 2.0 * val if np.isfinite(val) and err <= 1e-6 * abs(val) else np.nan
    return th1, th2, T


# ----------------------------------------------------------------------------- comparison
@dataclass(frozen=True)
class NutationComparison:
    r"""The observed wobble against the rolling and the frictionless nutation, cycle by cycle.

    All arrays have shape (K,), one entry per compared cycle (see
    :class:`WobbleCycles`); the predictions use the state at the sample of
    the cycle's starting maximum.

    Attributes
    ----------
    cycles : WobbleCycles
        The compared cycles.
    D, lam, E : ndarray
        Rolling integrals at the starting maximum [kg m²/s, kg m²/s, J].
    theta1, theta2, period : ndarray
        The rolling top's turning points [rad] and period [s].
    free_theta1, free_theta2, free_period : ndarray
        The same for the frictionless plane [rad, rad, s].

    See Also
    --------
    compare_nutation : Makes it.
    """

    cycles: WobbleCycles
    D: NDArray
    lam: NDArray
    E: NDArray
    theta1: NDArray
    theta2: NDArray
    period: NDArray
    free_theta1: NDArray
    free_theta2: NDArray
    free_period: NDArray

    @property
    def period_error(self) -> NDArray:
        """Relative difference of the observed period from the rolling one, (T_obs − T)/T.

        Returns
        -------
        ndarray, shape (K,)
            [-]
        """
        return self.cycles.period / self.period - 1.0

    @property
    def free_period_error(self) -> NDArray:
        """Relative difference of the observed period from the frictionless one.

        Returns
        -------
        ndarray, shape (K,)
            :math:`T_{obs}/T_f - 1` [-].
        """
        return self.cycles.period / self.free_period - 1.0

    def inside_rolling(self, tol: float = 0.0) -> NDArray:
        r"""Whether each observed cycle stays within the rolling turning points.

        :math:`\theta_1 - tol \le \theta_{\min}` and :math:`\theta_{\max} \le \theta_2 + tol`,
        with the maximum that ends the cycle.

        Parameters
        ----------
        tol : float, optional
            Tolerance [rad]; default 0.

        Returns
        -------
        ndarray of bool, shape (K,)
            One verdict per cycle.
        """
        c = self.cycles
        return (c.theta_min >= self.theta1 - tol) & (c.theta_max_next <= self.theta2 + tol)

    def inside_free(self, tol: float = 0.0) -> NDArray:
        r"""Whether each observed cycle stays within the frictionless turning points.

        Parameters
        ----------
        tol : float, optional
            Tolerance [rad]; default 0.

        Returns
        -------
        ndarray of bool, shape (K,)
            One verdict per cycle.
        """
        c = self.cycles
        return (c.theta_min >= self.free_theta1 - tol) & (c.theta_max_next <= self.free_theta2 + tol)

    @property
    def min_error(self) -> NDArray:
        """Observed minimum of θ over the cycle minus the rolling θ1.

        Returns
        -------
        ndarray, shape (K,)
            [rad]
        """
        return self.cycles.theta_min - self.theta1

    @property
    def free_min_error(self) -> NDArray:
        """Observed minimum of θ over the cycle minus the frictionless θ1.

        Returns
        -------
        ndarray, shape (K,)
            [rad]
        """
        return self.cycles.theta_min - self.free_theta1


def compare_nutation(top: "TippeTop", traj: SlidingTrajectory, n_cycles: int | None = None,
                     t_range: tuple[float, float] | None = None) -> NutationComparison:
    r"""Compare the wobble of a sliding trajectory with the instantaneous nutations.

    Each cycle of :func:`wobble_cycles` (away from the poles) is compared
    with :func:`rolling_nutation` and :func:`free_nutation` of the state at
    its starting maximum.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    traj : SlidingTrajectory
        Uniformly sampled, several samples per wobble cycle.
    n_cycles : int, optional
        Compare about this many cycles, evenly spread over the selected ones
        (default: all).
    t_range : (float, float), optional
        Only cycles that start in this time interval [s].

    Returns
    -------
    NutationComparison
        The selected cycles and the two predictions.

    Raises
    ------
    ValueError
        For ``n_cycles < 1``, an empty selection, and the errors of
        :func:`wobble_cycles` (non-uniform times, fewer than two maxima).
    """
    cyc = wobble_cycles(traj.t, traj.theta)
    keep = np.ones(cyc.index.size, dtype=bool)
    if t_range is not None:
        keep &= (cyc.t_start >= t_range[0]) & (cyc.t_start <= t_range[1])
    # the poles: the Euler angles and the frictionless potential are singular there
    keep &= (traj.theta[cyc.index] > 1e-4) & (traj.theta[cyc.index] < np.pi - 1e-4)
    sel = np.flatnonzero(keep)
    if sel.size == 0:
        raise ValueError("no wobble cycle in the selection")
    if n_cycles is not None:
        if n_cycles < 1:
            raise ValueError(f"n_cycles must be at least 1, got {n_cycles!r}")
        sel = sel[np.unique(np.linspace(0, sel.size - 1, min(n_cycles, sel.size)).round().astype(int))]
    cyc = WobbleCycles(**{k: getattr(cyc, k)[sel] for k in cyc.__dataclass_fields__})
    k = cyc.index
    D, lam, E = rolling_integrals(top, traj)
    th1, th2, T = rolling_nutation(top, D[k], lam[k], E[k], traj.theta[k])
    f1, f2, fT = free_nutation(top, traj.omega[k], traj.e3[k])
    return NutationComparison(cycles=cyc, D=D[k], lam=lam[k], E=E[k], theta1=th1, theta2=th2, period=T,
                              free_theta1=f1, free_theta2=f2, free_period=fT)
