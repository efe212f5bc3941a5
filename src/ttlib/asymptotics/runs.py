r"""Sliding runs that show the asymptotic states: perturbed vertical spins and the inclination reached."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .vertical_spins import vertical_spin_state

if TYPE_CHECKING:  # pragma: no cover
    from ..sliding import SlidingTrajectory
    from ..top import TippeTop

__all__ = ["perturbed_vertical_spins", "final_inclinations"]


# ----------------------------------------------------------------------------- simulations
def perturbed_vertical_spins(top: "TippeTop", pole: int, lam: ArrayLike, tilt: float, t: ArrayLike,
                             mu: float, **kwargs) -> list["SlidingTrajectory"]:
    r"""Sliding runs from the tilted vertical spins :func:`vertical_spin_state` with the given λ values.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    lam : array_like, shape (k,)
        Jellett's λ of each run [kg m²/s].
    tilt : float
        Initial distance of the axis from the pole [rad], ``0 < tilt < pi/2``.
    t : array_like, shape (n,)
        Output times [s], strictly increasing.
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    **kwargs
        Passed to :func:`ttlib.sliding.simulate_sliding`.

    Returns
    -------
    list of SlidingTrajectory
        One run per λ, in order.

    Raises
    ------
    ValueError
        As :func:`vertical_spin_state` and :func:`ttlib.sliding.simulate_sliding`.

    Examples
    --------
    Below :math:`\lambda_+` the spin at θ = 0 is asymptotically stable, the tilt decays:

    >>> from ttlib.asymptotics import vertical_spin_lambda_threshold
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam = 0.5 * vertical_spin_lambda_threshold(top, +1)
    >>> (run,) = perturbed_vertical_spins(top, +1, [lam], 0.05, [0.0, 3.0], 0.3)
    >>> bool(run.theta[-1] < 0.1 * run.theta[0])
    True
    """
    from ..sliding import simulate_sliding
    return [simulate_sliding(top, vertical_spin_state(top, pole, la, tilt), t, mu, **kwargs)
            for la in np.atleast_1d(np.asarray(lam, dtype=float))]


def final_inclinations(top: "TippeTop", omega3: ArrayLike, mu: float, t_end: float, *,
                       theta0: float = 0.1, rtol: float = 1e-9, atol: float = 1e-12) -> tuple[NDArray, NDArray]:
    r"""λ and the inclination reached at ``t_end`` by sliding runs from :math:`(\theta_0, 0, 0, 0, 0, \omega_3)`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape (k,)
        Initial spins [rad/s].
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    t_end : float
        Duration of each run [s]; a run that stops early (lift-off) reports ``nan``.
    theta0 : float, optional
        Initial inclination [rad]; default 0.1.
    rtol, atol : float, optional
        Solver tolerances of :func:`ttlib.sliding.simulate_sliding`; defaults 1e-9, 1e-12.

    Returns
    -------
    lam, theta_end : ndarray, shape (k,)
        [kg m²/s, rad].

    Raises
    ------
    ValueError
        As :func:`ttlib.sliding.simulate_sliding` (``mu``, the initial state,
        ``t_end > 0``, the tolerances).

    Examples
    --------
    λ is that of the initial state, :math:`-(\alpha-\cos\theta_0)I_3\omega_3`:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam, theta_end = final_inclinations(top, [20.0], 0.3, 0.5)
    >>> bool(np.isclose(lam[0], -(top.alpha - np.cos(0.1)) * top.I3 * 20.0)), theta_end.shape
    (True, (1,))
    """
    from ..sliding import simulate_sliding
    w = np.atleast_1d(np.asarray(omega3, dtype=float))
    lam = np.empty(w.size)
    th = np.empty(w.size)
    for i, wi in enumerate(w):
        tr = simulate_sliding(top, [theta0, 0.0, 0.0, 0.0, 0.0, wi], [0.0, t_end], mu, rtol=rtol, atol=atol)
        lam[i] = tr.lam[0]
        th[i] = tr.theta[-1] if tr.t[-1] == t_end else np.nan
    return lam, th
