r"""Rolling motions by integration of the regular vector form.

:func:`simulate` integrates Proposition 1 (:func:`ttlib.equations.vector_rhs`)
with ``scipy.integrate.solve_ivp`` (DOP853), together with

* a body-fixed unit vector :math:`b_1`, :math:`\dot b_1 = \omega\times b_1`,
  which completes the orientation so that ψ can be read off, and
* the horizontal position of the centre of mass,
  :math:`\dot s = v_{CM} = -\omega\times a` (rolling condition); its height is
  :math:`s_z = R(1-\alpha\cos\theta)` (contact with the plane :math:`z = 0`).

The Euler angles are computed from :math:`(\hat 3, b_1)` afterwards, so the
integration is regular at :math:`\theta = 0, \pi`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from .equations import contact_force, rolling_kernel
from .integrals import vector_integrals
from .kinematics import as_initial_state, euler_along_path, euler_to_vector, orientation_state

if TYPE_CHECKING:  # pragma: no cover
    from scipy.optimize import OptimizeResult

    from .top import TippeTop

__all__ = ["Trajectory", "EulerSolution", "simulate", "simulate_euler", "axis_turning_times", "check_times", "solve",
           "sample_path", "expected_steps", "check_steps", "MAX_STEPS"]

#: Default tolerances of the integrations (relative and absolute).
RTOL = 1e-13
ATOL = 1e-13

#: Default largest expected number of solver steps of one integration: about
#: 8 minutes at the 0.5 ms a DOP853 step of these equations takes on a 2026 x86 core.
MAX_STEPS = 1_000_000


@dataclass(frozen=True)
class Trajectory:
    r"""A sampled motion of the top.

    All arrays have N rows, one per time of ``t``.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times [s].
    theta, phi, psi : ndarray, shape (N,)
        Euler angles [rad]; φ and ψ unwrapped (continuous).
    theta_dot, phi_dot, omega3 : ndarray, shape (N,)
        [rad/s]; :math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.
    omega : ndarray, shape (N, 3)
        Angular velocity in the inertial frame [rad/s].
    e3 : ndarray, shape (N, 3)
        Symmetry axis (unit vector).
    com : ndarray, shape (N, 3)
        Position of the centre of mass [m]; the plane is z = 0.
    com_velocity : ndarray, shape (N, 3)
        Velocity of the centre of mass [m/s].
    D, lam, E : ndarray, shape (N,)
        Integrals of motion along the path (vector formulas).
    force : ndarray, shape (N, 3)
        Total contact force at the contact point [N].
    solver_message : str
        The integrator's final message.
    nfev : int
        Number of right-hand-side evaluations the integrator needed.

    See Also
    --------
    simulate : Makes a trajectory of the rolling top.
    ttlib.sliding.SlidingTrajectory : The sliding top's trajectory.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.2, 21))
    >>> traj.theta.shape, traj.omega.shape, traj.force.shape
    ((21,), (21, 3), (21, 3))
    >>> bool(np.allclose(traj.com[:, 2], top.R * (1 - top.alpha * traj.e3[:, 2])))
    True
    """

    t: NDArray
    theta: NDArray
    phi: NDArray
    psi: NDArray
    theta_dot: NDArray
    phi_dot: NDArray
    omega3: NDArray
    omega: NDArray
    e3: NDArray
    com: NDArray
    com_velocity: NDArray
    D: NDArray
    lam: NDArray
    E: NDArray
    force: NDArray
    solver_message: str = field(default="", compare=False)
    nfev: int = field(default=0, compare=False)

    @property
    def contact_point(self) -> NDArray:
        r"""Position of the contact point :math:`s + a` [m], shape (N, 3); its z is 0.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`s + a` [m], :math:`a = R(\alpha\hat 3 - \hat z)`.

        Examples
        --------
        >>> import numpy as np
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> bool(np.abs(traj.contact_point[:, 2]).max() < 1e-15)
        True
        """
        return self.com + self._a

    @property
    def _a(self) -> NDArray:
        R_alpha_e3 = self._R * self._alpha * self.e3
        return R_alpha_e3 - self._R * np.array([0.0, 0.0, 1.0])

    @property
    def contact_velocity(self) -> NDArray:
        r"""Velocity of the material point at the contact, :math:`v_{CM} + \omega\times a`.

        Returns
        -------
        ndarray, shape (N, 3)
            [m/s]; zero to rounding for a rolling motion.
        """
        return self.com_velocity + np.cross(self.omega, self._a)

    @property
    def normal_force(self) -> NDArray:
        """Vertical component of the contact force, the normal force.

        Returns
        -------
        ndarray, shape (N,)
            :math:`F_z` [N].
        """
        return self.force[:, 2]

    @property
    def tangential_force(self) -> NDArray:
        """Horizontal part of the contact force, the friction.

        Returns
        -------
        ndarray, shape (N, 2)
            :math:`(F_x, F_y)` [N].
        """
        return self.force[:, :2]

    def relative_drift(self) -> dict[str, NDArray]:
        r"""Drift of the integrals from their initial values, relative to their natural scales.

        :math:`|D(t)-D(0)|/L_0`, :math:`|\lambda(t)-\lambda(0)|/L_0` with
        :math:`L_0 = \max(|D(0)|, |\lambda(0)|, I_3|\omega(0)|_\infty)` (in kg m²/s,
        computed as :math:`I_3` times the largest initial angular velocity
        component), and :math:`|E(t)-E(0)|/E(0)`.

        Returns
        -------
        dict
            ``{"D": ..., "lam": ..., "E": ...}``, arrays of shape (N,) [-].

        Examples
        --------
        The integrals are conserved to the integration tolerance:

        >>> import numpy as np
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.2, 21))
        >>> all(bool(v.max() < 1e-12) for v in traj.relative_drift().values())
        True
        """
        scale = max(abs(self.D[0]), abs(self.lam[0]), self._I3 * np.abs(self.omega[0]).max())
        if scale == 0.0:
            scale = 1.0
        return {"D": np.abs(self.D - self.D[0]) / scale,
                "lam": np.abs(self.lam - self.lam[0]) / scale,
                "E": np.abs(self.E - self.E[0]) / abs(self.E[0])}

    def nutation_count(self) -> int:
        r"""Count the complete nutation periods seen in the samples.

        Returns
        -------
        int
            The number of interior local maxima of the sampled θ(t) minus
            one, at least 0.

        Examples
        --------
        Half a second of a nutation of period 0.1405 s (started at a
        maximum, which is not interior):

        >>> import numpy as np
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> traj.nutation_count()
        2
        """
        d = np.diff(self.theta)
        return max(int(np.sum((d[:-1] > 0) & (d[1:] <= 0))) - 1, 0)

    def path_contact_velocity(self) -> NDArray:
        r"""Contact-point velocity from the *sampled* centre-of-mass path.

        :math:`v_A = \dot s + \omega\times a` with :math:`\dot s` from second-order
        finite differences of :attr:`com` (``numpy.gradient``): an independent
        check of the rolling condition, accurate to :math:`O(\Delta t^2)`.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`v_A` [m/s]; small (of the order of the sampling error)
            for a rolling motion.

        Examples
        --------
        The sampled path rolls: :math:`|v_A|` is a tiny fraction of the speed
        of the centre of mass.

        >>> import numpy as np
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> v_A = traj.path_contact_velocity()[2:-2]
        >>> bool(np.abs(v_A).max() < 1e-3 * np.abs(traj.com_velocity).max())
        True
        """
        v = np.gradient(self.com, self.t, axis=0, edge_order=2)
        return v + np.cross(self.omega, self._a)

    # set by the simulation functions (geometry needed by the derived properties)
    _R: float = field(default=np.nan, repr=False, compare=False)
    _alpha: float = field(default=np.nan, repr=False, compare=False)
    _I3: float = field(default=np.nan, repr=False, compare=False)


def check_times(t_eval: ArrayLike) -> NDArray:
    """Validate the output times: a finite, strictly increasing 1-D array of at least 2 values.

    Parameters
    ----------
    t_eval : array_like, shape (N,)
        Output times [s].

    Returns
    -------
    ndarray, shape (N,)
        ``t_eval`` as a float array.

    Raises
    ------
    ValueError
        If ``t_eval`` is not 1-D with at least 2 entries, has non-finite
        entries, or is not strictly increasing.

    Examples
    --------
    >>> check_times([0.0, 0.5, 1.0]).tolist()
    [0.0, 0.5, 1.0]
    >>> check_times([0.0, 1.0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: t_eval must be strictly increasing
    """
    t = np.asarray(t_eval, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"t_eval must be a 1-D array of at least 2 times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t_eval must be finite")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t_eval must be strictly increasing")
    return t


def _check_tolerance(name: str, tol: float) -> None:
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"{name} must be a positive number, got {tol!r}")


def solve(rhs: Callable[[float, NDArray], ArrayLike], y0: NDArray, t: NDArray, rtol: float,
          atol: float, max_step: float,
          events: Sequence[Callable[[float, NDArray], float]] | None = None
          ) -> tuple["OptimizeResult", NDArray, NDArray]:
    r"""Run DOP853 from ``t[0]`` to ``t[-1]`` with dense output.

    The common driver of :func:`simulate` and
    :func:`ttlib.sliding.simulate_sliding`.

    Parameters
    ----------
    rhs : callable
        ``rhs(t, x)``, the right-hand side of the ODE.
    y0 : ndarray, shape (n,)
        Initial state.
    t : ndarray, shape (N,)
        Strictly increasing output times [s] (see :func:`check_times`).
    rtol, atol : float
        Relative and absolute tolerances, positive.
    max_step : float
        Largest step [s] (``numpy.inf`` for none).
    events : sequence of callables, optional
        Event functions of ``scipy.integrate.solve_ivp`` (terminal events
        stop the integration early).

    Returns
    -------
    sol : OdeResult
        The result of ``solve_ivp`` with its dense output ``sol.sol``.
    t_out : ndarray, shape (M,)
        The times of ``t`` up to where the integration ended, M ≤ N [s].
    fine : ndarray
        The union of ``t_out`` and the solver's own steps [s], fine enough
        to unwrap the angles.

    Raises
    ------
    ValueError
        If ``rtol`` or ``atol`` is not a positive finite number.
    RuntimeError
        If the solver fails.

    Examples
    --------
    The exponential :math:`\dot x = -x`:

    >>> import numpy as np
    >>> sol, t_out, fine = solve(lambda t, x: -x, np.array([1.0]), np.array([0.0, 1.0]),
    ...                          1e-12, 1e-12, np.inf)
    >>> bool(np.isclose(sol.sol(1.0)[0], np.exp(-1.0), rtol=1e-10)), t_out.tolist()
    (True, [0.0, 1.0])
    """
    for name, tol in (("rtol", rtol), ("atol", atol)):
        _check_tolerance(name, tol)
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="DOP853", rtol=rtol, atol=atol,
                    dense_output=True, max_step=max_step, events=events)
    if sol.status == -1:
        raise RuntimeError(f"integration failed: {sol.message}")
    t_end = sol.t[-1]
    t_out = t[t <= t_end]
    fine = np.union1d(t_out, sol.t)
    return sol, t_out, fine


def expected_steps(top: "TippeTop", y0: NDArray, t: NDArray, rtol: float = RTOL,
                   max_step: float = np.inf) -> float:
    r"""About how many DOP853 steps an integration from ``y0`` over the times ``t`` takes.

    The step follows the fastest rate of the motion, the spin :math:`|\omega|`
    or the pendulum rate :math:`\sqrt{g/R}`: about 8 steps per radian at
    ``rtol = 1e-13`` (measured on the default top from 12 to 1e5 rad/s), and
    :math:`\propto \mathrm{rtol}^{-1/8}` for the 8th-order method; at least
    ``(t[-1] - t[0]) / max_step``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (its pendulum rate :math:`\sqrt{g/R}` [rad/s]).
    y0 : ndarray, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    t : ndarray, shape (N,)
        Output times [s]; only ``t[0]`` and ``t[-1]`` matter.
    rtol : float, optional
        The solver's relative tolerance (default ``RTOL`` = 1e-13).
    max_step : float, optional
        The solver's largest step [s] (default no limit).

    Returns
    -------
    float
        The expected number of accepted steps (an estimate, within about 2x).

    Raises
    ------
    ValueError
        If ``rtol`` is not a positive number.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib import DEFAULT_TOP
    >>> f"{expected_steps(DEFAULT_TOP, np.array([1.0, 0, 0, 0, 0, 1e8]), np.array([0.0, 2.0])):.1e}"
    '1.6e+09'
    """
    _check_tolerance("rtol", rtol)
    span = float(t[-1] - t[0])
    rate = float(np.linalg.norm(euler_to_vector(y0)[:3])) + np.sqrt(top.g / top.R)
    steps = 8.0 * (rtol / 1e-13) ** (-1.0 / 8.0) * rate * span
    return max(steps, span / max_step if max_step > 0 else np.inf)


def check_steps(top: "TippeTop", y0: NDArray, t: NDArray, rtol: float, max_step: float,
                max_steps: float) -> None:
    """Refuse, with a ``ValueError``, an integration expected to take more than ``max_steps`` steps.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : ndarray, shape (6,)
        Initial Euler state [rad, rad/s].
    t : ndarray, shape (N,)
        Output times [s].
    rtol : float
        The solver's relative tolerance.
    max_step : float
        The solver's largest step [s].
    max_steps : float
        The largest accepted :func:`expected_steps`, positive.

    Returns
    -------
    None

    Raises
    ------
    ValueError
        If ``max_steps`` is not a positive number, or the run is expected to
        take more than ``max_steps`` steps (the message names ``y0``,
        ``t_eval``, the spin, the time span and the expected count).

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib import DEFAULT_TOP
    >>> check_steps(DEFAULT_TOP, np.array([1.0, 0, 0, 0, 0, 100.0]), np.array([0.0, 2.0]),
    ...             RTOL, np.inf, MAX_STEPS) is None
    True
    """
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, float)) or not max_steps > 0:
        raise ValueError(f"max_steps must be a positive number, got {max_steps!r}")
    n = expected_steps(top, y0, t, rtol, max_step)
    if n > max_steps:
        w = float(np.linalg.norm(euler_to_vector(y0)[:3]))
        raise ValueError(
            f"y0 and t_eval ask for about {n:.2g} solver steps (spin |omega| = {w:.3g} rad/s over "
            f"t_eval[-1] - t_eval[0] = {t[-1] - t[0]:.3g} s{'' if np.isinf(max_step) else f', max_step = {max_step:.3g} s'}), "
            f"more than max_steps = {max_steps:.3g} (~0.5 ms a step): check the spin and the time span, "
            "or pass a larger max_steps")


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


def sample_path(sol: "OptimizeResult", t_out: NDArray, fine: NDArray) -> tuple[NDArray, dict[str, NDArray]]:
    """The integrated state at ``t_out`` and the Euler angles and rates there.

    The angles are unwrapped on the finer times ``fine`` (``t_out`` and the
    solver's steps, see :func:`solve`), which requires the state to start
    with ``(omega, e3, b1)``.

    Parameters
    ----------
    sol : OdeResult
        A result of :func:`solve` (with dense output); its state starts with
        ``(omega [rad/s], e3, b1)``.
    t_out : ndarray, shape (M,)
        The output times [s], a subset of ``fine``.
    fine : ndarray, shape (K,)
        Increasing times [s] on which the angles are unwrapped.

    Returns
    -------
    x : ndarray, shape (n, M)
        The integrated state at ``t_out``.
    angles : dict
        ``theta, phi, psi`` [rad], ``theta_dot, phi_dot, omega3`` [rad/s],
        each of shape (M,) (see :func:`ttlib.kinematics.euler_along_path`).
    """
    x_fine = sol.sol(fine)
    angles = euler_along_path(x_fine[:3], x_fine[3:6], x_fine[6:9])
    keep = np.searchsorted(fine, t_out)
    return x_fine[:, keep], {k: v[keep] for k, v in angles.items()}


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


@dataclass(frozen=True)
class EulerSolution:
    """Result of integrating the coordinate form directly (:func:`simulate_euler`).

    Attributes
    ----------
    t : ndarray, shape (N,)
        Output times reached [s] (fewer than requested if the solver gave up).
    y : ndarray, shape (6, N)
        Euler states ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    nfev : int
        Number of right-hand-side evaluations the solver needed.
    success : bool
        False if the solver gave up (typically near a pole).
    message : str
        The solver's final message.
    """

    t: NDArray
    y: NDArray
    nfev: int
    success: bool
    message: str


def simulate_euler(top: "TippeTop", y0: ArrayLike, t_eval: ArrayLike, *, rtol: float = RTOL,
                   atol: float = ATOL) -> EulerSolution:
    r"""Integrate the coordinate equations (:func:`ttlib.equations.euler_rhs`) directly.

    Meant for comparison with :func:`simulate`: the coordinate form is
    singular at :math:`\theta = 0, \pi`, so near a pole the solver needs many
    more steps or fails.  A failure is reported in the result, not raised.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s], away from the poles.
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    rtol, atol : float, optional
        Tolerances of DOP853 (default 1e-13 each).

    Returns
    -------
    EulerSolution
        The states at the times reached.

    Raises
    ------
    ValueError
        If ``y0`` is not a finite state of shape (6,) or ``t_eval`` is not a
        finite strictly increasing 1-D array of at least 2 times.

    See Also
    --------
    simulate : The regular vector form.

    Examples
    --------
    Off the poles both forms give the same motion:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> t = np.linspace(0.0, 0.2, 21)
    >>> y0 = [0.5, 0.0, 0.0, 0.0, 5.0, 30.0]
    >>> sol = simulate_euler(top, y0, t)
    >>> sol.success, bool(np.allclose(sol.y[0], simulate(top, y0, t).theta, atol=1e-10))
    (True, True)
    """
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    from .equations import euler_rhs

    def rhs(tt, y):
        try:
            return euler_rhs(top, tt, y)
        except ValueError:          # stepped onto a pole: let the solver see a blow-up
            return np.full(6, np.inf)

    with np.errstate(all="ignore"):
        sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=t)
    return EulerSolution(t=sol.t, y=sol.y, nfev=int(sol.nfev), success=bool(sol.status == 0),
                         message=str(sol.message))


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
