r"""Rolling motions integrated in the regular vector form, and the times of the axis's turning points."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from ..equations import contact_force, rolling_kernel
from ..integrals import vector_integrals
from ..kinematics import as_initial_state, orientation_state
from .solver import ATOL, MAX_STEPS, RTOL, check_steps, check_times, sample_path, solve
from .trajectory import Trajectory

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["simulate", "axis_turning_times"]


def simulate(top: "TippeTop", y0: ArrayLike, t_eval: ArrayLike, *, rtol: float = RTOL,
             atol: float = ATOL, max_step: float = np.inf, max_steps: float = MAX_STEPS) -> Trajectory:
    r"""Integrate a rolling motion from an Euler state.

    The state :math:`(\omega, \hat 3, b_1, s_x, s_y)` is integrated with
    :func:`ttlib.equations.rolling_kernel`, :math:`\dot b_1 = \omega\times b_1`
    and :math:`\dot s = -\omega\times a`; the Euler angles are read from
    :math:`(\hat 3, b_1)` (:func:`ttlib.kinematics.euler_along_path`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s] at time ``t_eval[0]``.  It may lie at a pole
        (θ = 0 or π): the integration uses the vector form.
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    rtol, atol : float, optional
        Tolerances of DOP853 (default 1e-13 each, near the solver's floor 100 eps).
    max_step : float, optional
        Largest step of the solver [s].
    max_steps : float, optional
        Largest accepted :func:`expected_steps` (default :data:`MAX_STEPS`).

    Returns
    -------
    Trajectory
        The motion sampled at ``t_eval``; the centre of mass starts above the
        origin, :math:`s(t_0) = (0, 0, R(1-\alpha\cos\theta_0))`.

    Raises
    ------
    ValueError
        If ``y0`` is not a finite state of shape (6,), ``t_eval`` is not a
        finite strictly increasing 1-D array of at least 2 times, or
        ``rtol``/``atol`` is not positive,
        or the run is expected to take more than ``max_steps`` solver steps
        (e.g. a spin of 1e8 rad/s).
    RuntimeError
        If the solver fails.

    See Also
    --------
    simulate_euler : The coordinate form, for comparison.
    ttlib.sliding.simulate_sliding : The top that may slide.

    Examples
    --------
    A vertical spin at θ = 0 stays one (it passes the pole where the
    Euler-angle equations are singular):

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate(top, [0.0, 0.0, 0.0, 0.0, 0.0, 50.0], np.linspace(0.0, 0.1, 11))
    >>> float(traj.theta.max()), round(float(traj.psi[-1]), 9)
    (0.0, 5.0)

    A nutation conserves E to the tolerance and rolls without slipping:

    >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.2, 21))
    >>> bool(np.ptp(traj.E) < 1e-14 * traj.E[0]), bool(np.abs(traj.contact_velocity).max() < 1e-12)
    (True, True)
    """
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    check_steps(top, y0, t, rtol, max_step, max_steps)
    state0 = np.concatenate([orientation_state(y0), [0.0, 0.0]])

    kernel = rolling_kernel(top)

    def rhs(_t, x):
        return kernel(x)

    sol, t_out, fine = solve(rhs, state0, t, rtol, atol, max_step)
    return _rolling_trajectory(top, sol, t_out, fine)


def _rolling_trajectory(top: "TippeTop", sol, t_out: NDArray, fine: NDArray) -> Trajectory:
    x, angles = sample_path(sol, t_out, fine)
    omega, e3 = x[:3], x[3:6]
    a = top.R * (top.alpha * e3 - np.array([[0.0], [0.0], [1.0]]))
    com = np.vstack([x[9], x[10], top.R * (1.0 - top.alpha * e3[2])])
    D, lam, E = vector_integrals(top, x[:6])
    return Trajectory(
        t=t_out, **angles,
        omega=omega.T.copy(), e3=e3.T.copy(), com=com.T.copy(),
        com_velocity=(-np.cross(omega, a, axis=0)).T.copy(),
        D=D, lam=lam, E=E, force=contact_force(top, x[:6]).T.copy(),
        solver_message=sol.message, nfev=int(sol.nfev), _R=top.R, _alpha=top.alpha, _I3=top.I3)


def axis_turning_times(top: "TippeTop", y0: ArrayLike, t_end: float, *, which: str = "min",
                       rtol: float = RTOL, atol: float = ATOL) -> NDArray:
    r"""Find the times at which θ(t) has a local minimum (``which="min"``) or maximum.

    The event is :math:`\frac{d}{dt}\cos\theta = (\omega\times\hat 3)_z = 0`, crossed from
    above for a minimum of θ (``cos θ`` at a maximum) and from below for a
    maximum, found with ``solve_ivp``'s root finder on the DOP853 dense output:
    accurate to the integration tolerance, not to a sampling.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s] at t = 0.
    t_end : float
        End of the integration [s].
    which : {"min", "max"}, optional
        Minima (default) or maxima of θ.
    rtol, atol : float, optional
        Tolerances of DOP853 (default 1e-13 each).

    Returns
    -------
    ndarray, shape (K,)
        Event times in [0, t_end] [s] (t = 0 included when the motion starts
        at such a turning point).

    Raises
    ------
    ValueError
        If ``which`` is not ``"min"`` or ``"max"``, or ``y0`` is not a finite
        state of shape (6,).
    RuntimeError
        If the solver fails.

    Examples
    --------
    Started at its largest inclination, the nutation has its maxima of θ at
    multiples of the period and its minima half-way between:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> y0 = [0.5, 0.0, 0.0, 0.0, 5.0, 30.0]
    >>> t_max = axis_turning_times(top, y0, 0.5, which="max")
    >>> t_min = axis_turning_times(top, y0, 0.5)
    >>> T = np.diff(t_max)
    >>> round(float(T[0]), 6), bool(np.allclose(T, T[0], rtol=1e-9))
    (0.140525, True)
    >>> bool(np.allclose(t_min[:3], t_max[:3] + T[0] / 2, rtol=1e-9))
    True
    """
    if which not in ("min", "max"):
        raise ValueError(f"which must be 'min' or 'max', got {which!r}")
    y0 = as_initial_state(y0)
    kernel = rolling_kernel(top)

    def event(_t, x):
        return x[0] * x[4] - x[1] * x[3]
    event.direction = -1 if which == "min" else 1
    state0 = np.concatenate([orientation_state(y0), [0.0, 0.0]])
    sol = solve_ivp(lambda _t, x: kernel(x), (0.0, float(t_end)), state0, method="DOP853",
                    rtol=rtol, atol=atol, events=[event])
    if sol.status == -1:
        raise RuntimeError(f"integration failed: {sol.message}")
    return sol.t_events[0]
