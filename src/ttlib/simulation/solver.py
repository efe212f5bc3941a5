r"""The common driver of the integrations: DOP853 with dense output, checks of the times and of the cost, sampling."""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from ..kinematics import euler_along_path, euler_to_vector

if TYPE_CHECKING:  # pragma: no cover
    from scipy.optimize import OptimizeResult

    from ..top import TippeTop

__all__ = ["RTOL", "ATOL", "MAX_STEPS", "check_times", "solve", "expected_steps", "check_steps", "sample_path"]


#: Default tolerances of the integrations (relative and absolute).
RTOL = 1e-13
ATOL = 1e-13

#: Default largest expected number of solver steps of one integration: about
#: 8 minutes at the 0.5 ms a DOP853 step of these equations takes on a 2026 x86 core.
MAX_STEPS = 1_000_000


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
