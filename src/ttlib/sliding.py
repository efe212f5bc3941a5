r"""The rolling and sliding tippe top (the paper's equations (TTnewtondyn)).

The contact point may slide.  The contact force is
:math:`F = g_n\hat z + F_f` with the friction law of the paper,
:math:`F_f = -\mu\, g_n\, v_A`, where :math:`v_A = v_{CM} + \omega\times a` is
the (horizontal) sliding velocity and μ a friction coefficient in s/m.  The
equations are

.. math::

   m\dot v_{CM} = F - m g\hat z,\qquad \dot L = a\times F,\qquad \dot{\hat 3} = \omega\times\hat 3.

The normal force :math:`g_n` is fixed by keeping the sphere on the plane,
:math:`s_z = R(1-\alpha\cos\theta)`, i.e. :math:`v_z = -R\alpha\,(\omega\times\hat 3)_z`
for all time.  Differentiating once more and writing
:math:`\dot\omega = g_n\,p - q` with :math:`p = \mathbb I^{-1}(a\times(\hat z - \mu v_A))`,
:math:`q = (I_3-I_1)(\omega\cdot\hat 3)\,\mathbb I^{-1}(\omega\times\hat 3)`:

.. math::

   g_n = \frac{g + R\alpha\,[(q\times\hat 3)_z - (\omega\times\dot{\hat 3})_z]}
              {1/m + R\alpha\,(p\times\hat 3)_z}.

Jellett's :math:`\lambda = -L\cdot a/R` is conserved for any friction law,
and :math:`\dot E = F\cdot v_A = -\mu g_n|v_A|^2 \le 0` while :math:`g_n \ge 0`.
"""
from __future__ import annotations

from dataclasses import dataclass
from numbers import Real
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .integrals import vector_integrals
from .kinematics import as_state, body_axis_1, euler_along_path, euler_to_vector
from .simulation import ATOL, RTOL, Trajectory, check_times, solve

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["SlidingTrajectory", "sliding_rhs", "simulate_sliding"]

_Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class SlidingTrajectory(Trajectory):
    r"""A rolling-and-sliding motion: a :class:`~ttlib.simulation.Trajectory` plus the contact data.

    ``D`` is evaluated with Routh's formula but is not conserved here; ``lam``
    is (Jellett), and ``E`` decreases.

    Attributes
    ----------
    sliding_velocity : ndarray, shape (N, 3)
        :math:`v_A` [m/s] (horizontal).
    mu : float
        Friction coefficient [s/m].
    contact_lost_at : float or None
        Time at which the normal force reached zero (the integration stops
        there: the model does not describe a jumping top), else ``None``.
    """

    sliding_velocity: NDArray = None  # type: ignore[assignment]
    mu: float = np.nan
    contact_lost_at: float | None = None

    @property
    def contact_velocity(self) -> NDArray:  # noqa: D401 - same meaning as the base class
        """The sliding velocity :math:`v_A` [m/s], shape (N, 3)."""
        return self.sliding_velocity


def _inertia_inverse_apply(top: "TippeTop", e3: NDArray, x: NDArray) -> NDArray:
    r""":math:`\mathbb I^{-1}x = \frac{1}{I_1}[x - \frac{I_3-I_1}{I_3}(x\cdot\hat 3)\hat 3]`."""
    return (x - (top.I3 - top.I1) / top.I3 * np.dot(x, e3) * e3) / top.I1


def _dynamics(top: "TippeTop", x: NDArray, mu: float):
    omega, e3, b1, vxy = x[:3], x[3:6], x[6:9], x[11:13]
    a = top.R * (top.alpha * e3 - _Z)
    e3dot = np.cross(omega, e3)
    v = np.array([vxy[0], vxy[1], -top.R * top.alpha * e3dot[2]])
    vA = v + np.cross(omega, a)
    u = _Z - mu * vA
    p = _inertia_inverse_apply(top, e3, np.cross(a, u))
    q = (top.I3 - top.I1) * np.dot(omega, e3) * _inertia_inverse_apply(top, e3, e3dot)
    Ra = top.R * top.alpha
    gn = (top.g + Ra * (np.cross(q, e3)[2] - np.cross(omega, e3dot)[2])) / (1.0 / top.m + Ra * np.cross(p, e3)[2])
    omega_dot = gn * p - q
    F = gn * u
    return omega_dot, e3dot, np.cross(omega, b1), v, vA, F, gn


def sliding_rhs(top: "TippeTop", t: float, x: ArrayLike, mu: float) -> NDArray:
    r"""Right-hand side of the rolling-and-sliding equations.

    Parameters
    ----------
    x : array_like, shape (13,)
        ``(omega[3], e3[3], b1[3], s_x, s_y, v_x, v_y)``: angular velocity,
        symmetry axis, body axis, horizontal position and velocity of the
        centre of mass.
    mu : float
        Friction coefficient [s/m].

    Returns
    -------
    ndarray, shape (13,)
    """
    x = np.asarray(x, dtype=float)
    omega_dot, e3dot, b1dot, v, _, F, _ = _dynamics(top, x, mu)
    return np.concatenate([omega_dot, e3dot, b1dot, v[:2], F[:2] / top.m])


def simulate_sliding(top: "TippeTop", y0: ArrayLike, t_eval: ArrayLike, mu: float, *,
                     v0: ArrayLike | None = None, rtol: float = RTOL, atol: float = ATOL,
                     max_step: float = np.inf) -> SlidingTrajectory:
    r"""Integrate a rolling-and-sliding motion with the friction law :math:`F_f = -\mu g_n v_A`.

    Parameters
    ----------
    top : TippeTop
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``.
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    mu : float
        Friction coefficient [s/m], ``mu >= 0`` (``mu = 0`` is a frictionless plane).
    v0 : array_like, shape (2,), optional
        Initial horizontal velocity of the centre of mass [m/s].  Default:
        the rolling value :math:`-(\omega\times a)_{xy}`, so that the top
        starts without sliding.
    rtol, atol, max_step : float, optional
        Solver settings, as in :func:`ttlib.simulation.simulate`.

    Returns
    -------
    SlidingTrajectory
        Stops early (``contact_lost_at`` set) if the normal force vanishes.

    Raises
    ------
    ValueError
        For a bad ``mu`` or ``v0``, or an initial state whose normal force is
        not positive.
    """
    if isinstance(mu, bool) or not isinstance(mu, Real) or not np.isfinite(mu) or mu < 0:
        raise ValueError(f"mu must be a finite non-negative number, got {mu!r}")
    mu = float(mu)
    y0 = as_state(y0, 6, "y0")
    if y0.ndim != 1:
        raise ValueError(f"y0 must be a single state of shape (6,), got shape {y0.shape}")
    t = check_times(t_eval)
    vec0 = euler_to_vector(y0)
    omega0, e30 = vec0[:3], vec0[3:]
    if v0 is None:
        v0 = -np.cross(omega0, top.R * (top.alpha * e30 - _Z))[:2]
    else:
        v0 = np.asarray(v0, dtype=float)
        if v0.shape != (2,) or not np.all(np.isfinite(v0)):
            raise ValueError(f"v0 must be a finite horizontal velocity of shape (2,), got {v0!r}")
    state0 = np.concatenate([vec0, body_axis_1(y0[0], y0[1], y0[2]), [0.0, 0.0], v0])
    gn0 = _dynamics(top, state0, mu)[6]
    if not gn0 > 0.0:
        raise ValueError(f"the initial state needs a normal force g_n = {gn0:.6g} N <= 0: "
                         "the top would leave the plane at once, which this model does not describe")

    def lift_off(_t, x):
        return _dynamics(top, x, mu)[6]
    lift_off.terminal = True
    lift_off.direction = -1

    sol, t_out, fine = solve(lambda tt, x: sliding_rhs(top, tt, x, mu), state0, t, rtol, atol,
                             max_step, events=[lift_off])
    lost = float(sol.t_events[0][0]) if sol.t_events[0].size else None
    x_fine = sol.sol(fine)
    angles = euler_along_path(x_fine[:3], x_fine[3:6], x_fine[6:9])
    keep = np.searchsorted(fine, t_out)
    x = x_fine[:, keep]
    rows = [_dynamics(top, x[:, i], mu) for i in range(x.shape[1])]
    v = np.array([r[3] for r in rows])
    vA = np.array([r[4] for r in rows])
    F = np.array([r[5] for r in rows])
    e3 = x[3:6]
    D, lam, E = vector_integrals(top, x[:6], com_velocity=v.T)
    com = np.vstack([x[9], x[10], top.R * (1.0 - top.alpha * e3[2])])
    return SlidingTrajectory(
        t=t_out, **{k: val[keep] for k, val in angles.items()},
        omega=x[:3].T.copy(), e3=e3.T.copy(), com=com.T.copy(), com_velocity=v,
        D=D, lam=lam, E=E, force=F, solver_message=sol.message,
        _R=top.R, _alpha=top.alpha, sliding_velocity=vA, mu=mu, contact_lost_at=lost)
