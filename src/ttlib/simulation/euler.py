r"""The coordinate (Euler-angle) equations integrated directly, for comparison with the vector form."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from ..kinematics import as_initial_state
from .solver import ATOL, RTOL, check_times

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["EulerSolution", "simulate_euler"]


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
    >>> from ttlib.simulation import simulate
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> t = np.linspace(0.0, 0.2, 21)
    >>> y0 = [0.5, 0.0, 0.0, 0.0, 5.0, 30.0]
    >>> sol = simulate_euler(top, y0, t)
    >>> sol.success, bool(np.allclose(sol.y[0], simulate(top, y0, t).theta, atol=1e-10))
    (True, True)
    """
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    from ..equations import euler_rhs

    def rhs(tt, y):
        try:
            return euler_rhs(top, tt, y)
        except ValueError:          # stepped onto a pole: let the solver see a blow-up
            return np.full(6, np.inf)

    with np.errstate(all="ignore"):
        sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=t)
    return EulerSolution(t=sol.t, y=sol.y, nfev=int(sol.nfev), success=bool(sol.status == 0),
                         message=str(sol.message))
