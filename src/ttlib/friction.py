r"""When is pure rolling physically possible?  The friction cone along rolling motions.

A rolling motion is consistent with a real contact only while

* the normal force is positive, :math:`F_n > 0` (otherwise the top jumps), and
* the tangential force lies in the Coulomb cone, :math:`|F_t| \le \mu F_n`,

with a *dimensionless* Coulomb coefficient :math:`\mu` (not the viscous-type
coefficient of :mod:`ttlib.sliding`, which has units s/m).  The smallest
coefficient that a whole motion needs is :math:`\mu_{\rm need} = \max_t |F_t|/F_n`.

Along a rolling motion with integrals :math:`(D, \lambda, E)` the contact force
:math:`F = mg\hat z - m\,\tfrac{d}{dt}(\omega\times a)` (:func:`ttlib.equations.contact_force`)
depends only on :math:`\theta` and the sign of :math:`\dot\theta`:
:math:`\dot\theta^2 = (E - V)/g(\cos\theta)` and :math:`\omega_3(\theta)`,
:math:`\dot\varphi(\theta)` are fixed by D and λ (:func:`ttlib.separation.rates`);
:math:`F_n` and :math:`|F_t|` do not depend on φ or ψ.  So the extrema over the
whole (quasi-periodic) motion are extrema of functions of one variable.  With
:math:`\theta = \theta_c - \Delta\cos u` (:math:`\theta_c = (\theta_1+\theta_2)/2`,
:math:`\Delta = (\theta_2-\theta_1)/2`) and :math:`\operatorname{sign}\dot\theta = \operatorname{sign}\sin u`,
one loop :math:`u \in [0, 2\pi)` runs through both branches and both turning
points as a smooth periodic function; it is sampled on a uniform u grid and the
extrema are refined with ``scipy.optimize.elementwise.find_minimum``.

The normal force has a closed form from the separation equation alone: the
centre of mass has height :math:`R(1 - \alpha\cos\theta)`, so

.. math::

   F_n = mg + mR\alpha\,(\sin\theta\,\ddot\theta + \cos\theta\,\dot\theta^2),\qquad
   \ddot\theta = -\frac{V_\theta + g_\theta\dot\theta^2}{2g},

(:func:`normal_force_from_separation`), used in the tests as an independent check.
For a steady precession :math:`F_n = mg` and the centre of mass runs on a
horizontal circle, :math:`|F_t| = m|\dot\varphi|\,|v_{CM}| =
mR\sin\theta\,|\dot\varphi\,(\omega_3 + \dot\varphi(\alpha - \cos\theta))|`
(:func:`precession_friction_need`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import elementwise

from . import atlas
from . import separation as S
from .equations import contact_force

if TYPE_CHECKING:  # pragma: no cover
    from .simulation import Trajectory
    from .top import TippeTop

__all__ = ["FrictionNeed", "contact_force_on_motion", "friction_need", "trajectory_friction_need",
           "normal_force_from_separation", "precession_friction_need", "turning_latitudes", "N_NODES"]

#: default number of uniform nodes in u ∈ [0, 2π) (both branches) on which the extrema are bracketed
N_NODES = 48

_EPS = np.finfo(float).eps


@dataclass(frozen=True)
class FrictionNeed:
    r"""What a rolling motion demands of the contact (arrays of the broadcast shape of the triples).

    Attributes
    ----------
    min_normal_force : ndarray
        :math:`\min F_n` over the motion [N].  Pure rolling needs it positive.
    theta_min_normal : ndarray
        θ where it is attained [rad].
    mu_need : ndarray
        :math:`\max |F_t|/F_n` over the motion [-], the smallest Coulomb coefficient
        with which the top can roll without slipping; ``inf`` where
        ``min_normal_force <= 0`` (the top would lose contact).
    theta_mu : ndarray
        θ where the maximum of :math:`|F_t|/F_n` is attained [rad] (NaN where
        ``mu_need`` is infinite).
    theta_dot_sign_mu : ndarray
        Sign of θ̇ there, +1 or -1 (immaterial at a turning point, where
        θ̇ = 0); 0 for precessions and vertical rotations (θ̇ ≡ 0) and where
        ``mu_need`` is infinite.
    max_tangential_force : ndarray
        :math:`\max |F_t|` over the motion [N] (on the grid, not refined).
    theta1, theta2 : ndarray
        Turning latitudes of the motion [rad] (:func:`ttlib.atlas.classify`).

    See Also
    --------
    friction_need : Computes it.

    Examples
    --------
    A steady precession needs the closed-form coefficient of
    :func:`precession_friction_need`, and its normal force is the weight:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> from ttlib.special import precession_state
    >>> y = precession_state(top, 1.2, 5.0)
    >>> need = friction_need(top, *integrals(top, y[0], y[3], y[4], y[5]))
    >>> bool(np.isclose(need.mu_need, precession_friction_need(top, 1.2, 5.0, y[5])))
    True
    >>> bool(np.isclose(need.min_normal_force, top.m * top.g)), float(need.theta_dot_sign_mu)
    (True, 0.0)
    """

    min_normal_force: NDArray
    theta_min_normal: NDArray
    mu_need: NDArray
    theta_mu: NDArray
    theta_dot_sign_mu: NDArray
    max_tangential_force: NDArray
    theta1: NDArray
    theta2: NDArray


def _vector_state(top: "TippeTop", theta: NDArray, sign: NDArray, D: NDArray, lam: NDArray,
                  E: NDArray) -> NDArray:
    r"""Vector state (ω, ê3) at φ = 0 of the motion (D, λ, E) at θ on the branch sign θ̇ = ``sign``.

    :math:`\omega = -\dot\varphi\sin\theta\,\hat 1 + \dot\theta\,\hat 2 + \omega_3\hat 3` with
    :math:`\dot\varphi\sin\theta = N/(I_1\sin\theta)`, which tends to 0 at a pole that the
    motion reaches (there :math:`N = O(\sin^2\theta)`); it is set to 0 exactly at the pole.
    """
    s, c = np.sin(theta), np.cos(theta)
    at_pole = (theta == 0.0) | (theta == np.pi)
    s = np.where(at_pole, 0.0, s)
    c = np.where(theta == 0.0, 1.0, np.where(theta == np.pi, -1.0, c))
    w3 = D / (top.I3 * np.sqrt(top.gamma + top.beta * (top.alpha - c) ** 2 + top.beta * top.gamma * s**2))
    N = lam + (top.alpha - c) * top.I3 * w3
    with np.errstate(divide="ignore", invalid="ignore"):
        phs = np.where(at_pole, 0.0, N / (top.I1 * np.where(at_pole, 1.0, s)))
    gap = np.maximum(E - S.V_theta(top, theta, D, lam), 0.0)
    gz = 0.5 * top.I3 * (top.beta * ((top.alpha - c) ** 2 + s**2) + top.gamma)
    thd = sign * np.sqrt(gap / gz)
    # e1 = (c, 0, -s), e2 = (0, 1, 0), e3 = (s, 0, c) at phi = 0
    omega = np.stack([-phs * c + w3 * s, thd, phs * s + w3 * c])
    e3 = np.stack([s, np.zeros_like(s), c])
    return np.concatenate([omega, e3])


def contact_force_on_motion(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike,
                            E: ArrayLike, sign: ArrayLike = 1) -> tuple[NDArray, NDArray]:
    r"""Normal force and magnitude of the tangential force at θ on the rolling motion (D, λ, E).

    The state :math:`(\omega, \hat 3)` at φ = 0 is rebuilt from (D, λ, E, θ)
    (:math:`\omega_3` from D, φ̇ from λ, :math:`\dot\theta^2 = (E - V)/g`) and
    passed to :func:`ttlib.equations.contact_force`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclination [rad] in [0, π] and in the allowed region
        :math:`V(\cos\theta) \le E` (θ̇² is clipped at 0 outside it, to
        absorb rounding at the turning points).
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J].
    sign : array_like of {+1, -1, 0}, optional
        Sign of θ̇ (the branch), default +1; all five broadcast together.

    Returns
    -------
    F_n : ndarray or float
        :math:`F_z` of :func:`ttlib.equations.contact_force` [N], the
        broadcast shape (a 0-d result as a scalar).
    F_t : ndarray or float
        :math:`|F_{xy}|` [N].

    Raises
    ------
    ValueError
        If some θ is not finite or lies outside [0, π].

    See Also
    --------
    normal_force_from_separation : An independent formula for :math:`F_n`.

    Examples
    --------
    At a turning point of a nutation it is the contact force of the state
    there:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> from ttlib.equations import contact_force
    >>> from ttlib.kinematics import euler_to_vector
    >>> y = [0.5, 0.0, 0.0, 0.0, 5.0, 30.0]
    >>> F_n, F_t = contact_force_on_motion(top, 0.5, *integrals(top, y[0], y[3], y[4], y[5]))
    >>> F = contact_force(top, euler_to_vector(y))
    >>> bool(np.isclose(F_n, F[2]) and np.isclose(F_t, np.hypot(F[0], F[1])))
    True
    """
    th, D, lam, E, sign = np.broadcast_arrays(*(np.asarray(x, float) for x in (theta, D, lam, E, sign)))
    if np.any(~np.isfinite(th)) or np.any((th < 0) | (th > np.pi)):
        raise ValueError("theta must be finite and lie in [0, pi]")
    shape = th.shape
    y = _vector_state(top, th.ravel(), sign.ravel(), D.ravel(), lam.ravel(), E.ravel())
    F = contact_force(top, y)
    Fn = F[2].reshape(shape)
    Ft = np.hypot(F[0], F[1]).reshape(shape)
    return (Fn[()], Ft[()]) if Fn.ndim == 0 else (Fn, Ft)


def normal_force_from_separation(top: "TippeTop", theta: ArrayLike, D: ArrayLike, lam: ArrayLike,
                                 E: ArrayLike) -> NDArray:
    r"""The normal force at θ from the separation equation alone (no vector equations).

    .. math::

       F_n = mg + mR\alpha(\sin\theta\,\ddot\theta + \cos\theta\,\dot\theta^2)

    with :math:`\dot\theta^2 = (E-V)/g`, :math:`\ddot\theta = -(V_\theta + g_\theta\dot\theta^2)/(2g)`,
    :math:`g_\theta = mR^2\alpha\sin\theta` and :math:`V_\theta` by the complex step
    (:func:`ttlib.atlas.dV_dtheta`).  For :math:`0 < \theta < \pi`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclination [rad], strictly between 0 and π, in the allowed region
        (θ̇² is clipped at 0 outside it).
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J]; all four broadcast together.

    Returns
    -------
    ndarray
        :math:`F_n` [N], the broadcast shape.

    Raises
    ------
    ValueError
        If some θ is not strictly between 0 and π.

    See Also
    --------
    contact_force_on_motion : The same from the vector equations.

    Examples
    --------
    It agrees with the vector equations:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> DlE = integrals(top, 0.5, 0.0, 5.0, 30.0)
    >>> theta = np.array([0.35, 0.4, 0.45])
    >>> bool(np.allclose(normal_force_from_separation(top, theta, *DlE),
    ...                  contact_force_on_motion(top, theta, *DlE)[0], rtol=1e-10))
    True
    """
    th, D, lam, E = np.broadcast_arrays(*(np.asarray(x, float) for x in (theta, D, lam, E)))
    if np.any((th <= 0) | (th >= np.pi)):
        raise ValueError("theta must lie strictly between 0 and pi")
    z = np.cos(th)
    gz = S.g_coeff(top, z)
    thd2 = np.maximum(E - S.V_theta(top, th, D, lam), 0.0) / gz
    g_th = top.m * top.R**2 * top.alpha * np.sin(th)
    thdd = -(atlas.dV_dtheta(top, th, D, lam) + g_th * thd2) / (2 * gz)
    return top.m * top.g + top.m * top.R * top.alpha * (np.sin(th) * thdd + z * thd2)


def precession_friction_need(top: "TippeTop", theta0: ArrayLike, phi_dot: ArrayLike,
                             omega3: ArrayLike) -> NDArray:
    r"""The Coulomb coefficient a steady precession needs, in closed form.

    .. math:: \mu = \frac{R\sin\theta_0\,|\dot\varphi\,(\omega_3 + \dot\varphi(\alpha-\cos\theta_0))|}{g}.

    The normal force is mg (the centre of mass keeps its height) and the centre of
    mass, with speed :math:`|v_{CM}| = R\sin\theta_0|\omega_3 + \dot\varphi(\alpha - \cos\theta_0)|`,
    runs on a horizontal circle at the rate φ̇.  It vanishes for the tumbling
    motions (:math:`v_{CM} = 0`).  (θ0, φ̇, ω3) must be a precession
    (:func:`ttlib.special.precession_omega3`); this is not checked.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta0 : array_like
        Inclination of the precession [rad].
    phi_dot : array_like
        Its azimuthal rate [rad/s].
    omega3 : array_like
        Its spin [rad/s]; all three broadcast together.

    Returns
    -------
    ndarray
        The coefficient μ [-] (dimensionless, Coulomb), the broadcast shape.

    See Also
    --------
    friction_need : The same for any rolling motion.

    Examples
    --------
    The ratio :math:`|F_t|/F_n` of the contact force on the precession:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.special import precession_state
    >>> from ttlib.equations import contact_force
    >>> from ttlib.kinematics import euler_to_vector
    >>> y = precession_state(top, 1.2, 5.0)
    >>> F = contact_force(top, euler_to_vector(y))
    >>> mu = precession_friction_need(top, 1.2, 5.0, y[5])
    >>> round(float(mu), 6), bool(np.isclose(mu, np.hypot(F[0], F[1]) / F[2]))
    (0.212442, True)
    """
    th, phd, w3 = np.broadcast_arrays(*(np.asarray(x, float) for x in (theta0, phi_dot, omega3)))
    return top.R * np.sin(th) * np.abs(phd * (w3 + phd * (top.alpha - np.cos(th)))) / top.g



def turning_latitudes(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""Turning latitudes θ1 ≤ θ2 of the motions (D, λ, E), also for motions through a pole.

    Those of :func:`ttlib.atlas.classify` (a pole is one end of the band of the
    nutations that pass through it, on a vertical-rotation line above V(pole)).
    Vectorised.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J]; all three broadcast together.

    Returns
    -------
    theta1 : ndarray or float
        Smaller turning latitude [rad], the broadcast shape (a scalar for
        scalar input).
    theta2 : ndarray or float
        Larger turning latitude [rad].

    Raises
    ------
    ValueError
        If a triple lies below the minimal surface.

    Examples
    --------
    A nutation started at rest in θ has its start as a turning latitude:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> th1, th2 = turning_latitudes(top, *integrals(top, 0.5, 0.0, 5.0, 30.0))
    >>> round(float(th1), 6), round(float(th2), 9)
    (0.307874, 0.5)
    """
    cls = atlas.classify(top, D, lam, E)
    t1, t2 = np.asarray(cls.theta1, dtype=float), np.asarray(cls.theta2, dtype=float)
    return (t1[()], t2[()]) if t1.ndim == 0 else (t1, t2)


def _theta_of_u(th1, th2, u):
    return np.clip(0.5 * (th1 + th2) - 0.5 * (th2 - th1) * np.cos(u), 0.0, np.pi)


def friction_need(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike, *,
                  n_nodes: int = N_NODES) -> FrictionNeed:
    r"""Minimum normal force and friction coefficient needed by the rolling motions (D, λ, E).

    For each triple the turning latitudes come from :func:`turning_latitudes`;
    :math:`F_n` and :math:`|F_t|/F_n` are sampled on ``n_nodes`` uniform nodes of
    :math:`u \in [0, 2\pi)`, :math:`\theta = \theta_c - \Delta\cos u`,
    :math:`\operatorname{sign}\dot\theta = \operatorname{sign}\sin u` (both branches),
    and the extrema refined on the best grid interval with
    ``scipy.optimize.elementwise.find_minimum``.  Precessions (θ1 = θ2) and
    vertical rotations are constant-force motions and need no refinement.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J]; broadcast with D and lam (e.g. a (100, 100) atlas grid takes a few seconds).
    n_nodes : int, optional
        Number of u nodes, an integer at least 8; default :data:`N_NODES` (48).

    Returns
    -------
    FrictionNeed
        Arrays of the broadcast shape of (D, λ, E) (0-d input gives 0-d
        arrays).

    Raises
    ------
    ValueError
        If a triple lies below the minimal surface (from :func:`ttlib.atlas.classify`),
        or ``n_nodes`` is not an integer at least 8.

    See Also
    --------
    trajectory_friction_need : The same from a sampled simulation.

    Examples
    --------
    A nutation between θ1 ≈ 0.31 and θ2 = 0.5 rad needs μ ≈ 0.105:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.integrals import integrals
    >>> need = friction_need(top, *integrals(top, 0.5, 0.0, 5.0, 30.0))
    >>> round(float(need.mu_need), 4), round(float(need.min_normal_force), 6)
    (0.1048, 0.187428)
    """
    if int(n_nodes) != n_nodes or n_nodes < 8:
        raise ValueError(f"n_nodes must be an integer >= 8, got {n_nodes!r}")
    n_nodes = int(n_nodes)
    D, lam, E = np.broadcast_arrays(*(np.asarray(x, float) for x in (D, lam, E)))
    shape = D.shape
    Df, lf, Ef = D.ravel(), lam.ravel(), E.ravel()
    t1, t2 = turning_latitudes(top, Df, lf, Ef)
    n = Df.size
    u = 2 * np.pi * np.arange(n_nodes) / n_nodes

    def forces(uu, rows):
        """theta, sign and (F_n, F_t) at the nodes uu (shape (k, n_nodes), or (k,) when refining) of rows."""
        pick = (lambda x: x[rows, None]) if uu.ndim == 2 else (lambda x: x[rows])
        th = _theta_of_u(pick(t1), pick(t2), uu)
        # at u = 0, pi theta_dot = 0 (unless a pole is passed: then the sign is immaterial);
        # precessions and vertical rotations get theta_dot = 0 exactly, not the rounding of E - V
        sgn = np.where(np.sin(uu) < -1e-15, -1.0, 1.0) * pick(moving)
        return th, sgn, contact_force_on_motion(top, th, pick(Df), pick(lf), pick(Ef), sgn)

    moving = t2 > t1
    rows = np.arange(n)
    th_g, sgn_g, (Fn_g, Ft_g) = forces(np.broadcast_to(u, (n, n_nodes)), rows)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio_g = np.where(Fn_g > 0, Ft_g / Fn_g, np.inf)
    k_n = np.argmin(Fn_g, axis=1)
    k_r = np.argmax(ratio_g, axis=1)
    Fn_min = Fn_g[rows, k_n].copy()
    th_n = th_g[rows, k_n].copy()
    mu = ratio_g[rows, k_r].copy()
    th_mu = th_g[rows, k_r].copy()
    sg_mu = sgn_g[rows, k_r].copy()
    Ft_max = Ft_g.max(axis=1)
    step = 2 * np.pi / n_nodes

    def refine(k, objective, rows_sel):
        """find_minimum of objective(u, rows) on (u_k - step, u_k, u_k + step) for rows_sel."""
        if rows_sel.size == 0:
            return None
        uk = u[k[rows_sel]]
        res = elementwise.find_minimum(lambda x, r: objective(x, r.astype(int)),
                                       (uk - step, uk, uk + step), args=(rows_sel.astype(float),),
                                       tolerances=dict(xatol=1e-12, xrtol=4 * _EPS))
        return res

    # minimum of the normal force
    sel = np.flatnonzero(moving)
    res = refine(k_n, lambda x, r: forces(x, r)[2][0], sel)
    if res is not None:
        better = res.f_x < Fn_min[sel]
        Fn_min[sel] = np.where(better, res.f_x, Fn_min[sel])
        th_n[sel] = np.where(better, _theta_of_u(t1[sel], t2[sel], res.x), th_n[sel])
    # maximum of |F_t|/F_n, where the top keeps contact
    sel = np.flatnonzero(moving & (Fn_min > 0))

    def neg_ratio(x, r):
        Fn, Ft = forces(x, r)[2]
        return -Ft / Fn

    res = refine(k_r, neg_ratio, sel)
    if res is not None:
        better = -res.f_x > mu[sel]
        mu[sel] = np.where(better, -res.f_x, mu[sel])
        th_mu[sel] = np.where(better, _theta_of_u(t1[sel], t2[sel], res.x), th_mu[sel])
        sg_mu[sel] = np.where(better, np.where(np.sin(res.x) < -1e-15, -1.0, 1.0), sg_mu[sel])
    lost = Fn_min <= 0
    mu = np.where(lost, np.inf, mu)
    th_mu = np.where(lost, np.nan, th_mu)
    sg_mu = np.where(lost, 0.0, sg_mu)

    def out(x):
        x = np.asarray(x).reshape(shape)
        return x[()] if x.ndim == 0 else x

    return FrictionNeed(min_normal_force=out(Fn_min), theta_min_normal=out(th_n), mu_need=out(mu),
                        theta_mu=out(th_mu), theta_dot_sign_mu=out(sg_mu), max_tangential_force=out(Ft_max),
                        theta1=out(t1), theta2=out(t2))


def trajectory_friction_need(traj: "Trajectory") -> dict[str, float]:
    r"""Minimum normal force and :math:`\max|F_t|/F_n` over a sampled trajectory.

    Taken over the samples of :attr:`ttlib.simulation.Trajectory.force` (so it is
    only as fine as the sampling).

    Parameters
    ----------
    traj : Trajectory
        A sampled rolling motion (:func:`ttlib.simulation.simulate`).

    Returns
    -------
    dict
        ``min_normal_force`` [N], ``theta_min_normal`` [rad], ``mu_need`` [-] (``inf`` if
        the normal force is not positive somewhere), ``theta_mu`` [rad]
        (``nan`` then).

    See Also
    --------
    friction_need : The same, refined, from the integrals.

    Examples
    --------
    The samples of one nutation period come close to the refined value of
    :func:`friction_need`, from below:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.simulation import simulate
    >>> from ttlib.integrals import integrals
    >>> traj = simulate(top, [0.5, 0, 0, 0, 5.0, 30.0], np.linspace(0.0, 0.15, 301))
    >>> sampled = trajectory_friction_need(traj)["mu_need"]
    >>> exact = float(friction_need(top, *integrals(top, 0.5, 0.0, 5.0, 30.0)).mu_need)
    >>> bool(sampled <= exact + 1e-12 and exact - sampled < 1e-5)
    True
    """
    Fn = np.asarray(traj.normal_force)
    Ft = np.hypot(*np.asarray(traj.tangential_force).T)
    k = int(np.argmin(Fn))
    if Fn[k] <= 0:
        return {"min_normal_force": float(Fn[k]), "theta_min_normal": float(traj.theta[k]),
                "mu_need": float("inf"), "theta_mu": float("nan")}
    ratio = Ft / Fn
    j = int(np.argmax(ratio))
    return {"min_normal_force": float(Fn[k]), "theta_min_normal": float(traj.theta[k]),
            "mu_need": float(ratio[j]), "theta_mu": float(traj.theta[j])}
