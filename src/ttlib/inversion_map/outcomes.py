"""The outcomes of a batch of sliding runs: their codes and the record of each run."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["OUTCOMES", "INVERTED_THETA", "RECORD_FIELDS", "RUN_FIELDS", "SlidingOutcomes"]

#: the outcomes of a run, by their code (``SlidingOutcomes.outcome``)
OUTCOMES = ("inverted", "lift-off", "not inverted", "singular")
#: a run counts as inverted once θ exceeds this [rad]
INVERTED_THETA = np.pi - 0.1
#: the results of a run that :func:`~ttlib.inversion_map.outcomes_record` returns
RECORD_FIELDS = ("outcome", "t_half", "t_inverted", "t_stop", "min_normal_force", "theta_max", "n_steps")
#: the attributes of SlidingOutcomes that hold one entry per run: its parameters and its results
RUN_FIELDS = ("omega3", "mu", "alpha", "gamma") + RECORD_FIELDS


@dataclass(frozen=True)
class SlidingOutcomes:
    r"""The outcomes of a batch of sliding runs, one entry per run.

    All arrays have the broadcast shape S of the ``omega3`` and ``mu`` given
    to :func:`sliding_outcomes`.

    Attributes
    ----------
    omega3 : ndarray, shape S
        Initial spin [rad/s].
    mu : ndarray, shape S
        Friction coefficient ([s/m] viscous, [-] Coulomb).
    alpha : ndarray, shape S
        The top's α of each run [-].
    gamma : ndarray, shape S
        The top's γ = I₁/I₃ of each run [-].
    outcome : ndarray, shape S
        Index into :data:`OUTCOMES` (``int8``).
    t_half : ndarray, shape S
        First time at which θ = π/2 [s]; ``nan`` if not reached.
    t_inverted : ndarray, shape S
        First time at which θ = π − 0.1 [s]; ``nan`` if not reached.
    t_stop : ndarray, shape S
        Time at which the run ended [s]: ``t_inverted``, the lift-off or
        singularity (linear interpolation of :math:`g_n`, resp. of the factor,
        over the last step), or ``t_end``.
    min_normal_force : ndarray, shape S
        Smallest normal force over the step ends up to ``t_stop`` [N]; 0 for
        a lift-off.
    theta_max : ndarray, shape S
        Largest θ over the step ends [rad].
    n_steps : ndarray of int, shape S
        Accepted steps.
    friction : str
    eps : float
        Smoothing speed of the Coulomb law [m/s].
    theta0 : float
        Initial inclination [rad].
    t_end : float
        The time window [s].

    See Also
    --------
    sliding_outcomes : Makes it.
    """

    omega3: NDArray
    mu: NDArray
    alpha: NDArray
    gamma: NDArray
    outcome: NDArray
    t_half: NDArray
    t_inverted: NDArray
    t_stop: NDArray
    min_normal_force: NDArray
    theta_max: NDArray
    n_steps: NDArray
    friction: str
    eps: float
    theta0: float
    t_end: float

    def label(self) -> NDArray:
        """The outcome of each run by its name.

        Returns
        -------
        ndarray of str, shape S
            Entries of :data:`OUTCOMES`.
        """
        return np.asarray(OUTCOMES)[self.outcome]

    def __getitem__(self, index: Any) -> "SlidingOutcomes":
        """The runs ``index`` selects (numpy indexing of every per-run array).

        Parameters
        ----------
        index : int, slice, array or tuple of them
            Applied to each array of :data:`RUN_FIELDS`; the scalar settings
            (``friction``, ``eps``, ``theta0``, ``t_end``) are kept.

        Returns
        -------
        SlidingOutcomes
            The selected runs, of the shape numpy's indexing gives.

        Examples
        --------
        >>> from ttlib.inversion_map import inversion_map
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> grid = inversion_map(top, [30.0, 100.0], [0.3, 1.0], t_end=1.0)
        >>> grid[:, 1].mu.tolist(), grid[1].omega3.tolist()
        ([1.0, 1.0], [100.0, 100.0])
        """
        return replace(self, **{name: np.asarray(getattr(self, name))[index] for name in RUN_FIELDS})

    def reshape(self, *shape: int) -> "SlidingOutcomes":
        """The same runs with every per-run array reshaped (numpy's C order).

        Parameters
        ----------
        *shape : int
            The new shape, as in :meth:`numpy.ndarray.reshape`.

        Returns
        -------
        SlidingOutcomes

        Raises
        ------
        ValueError
            If the runs do not fill ``shape`` (numpy's message).

        Examples
        --------
        >>> from ttlib.inversion_map import sliding_outcomes
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> flat = sliding_outcomes(top, [30.0, 30.0, 100.0, 100.0], [0.3, 1.0, 0.3, 1.0], t_end=1.0)
        >>> flat.reshape(2, 2).omega3.tolist()
        [[30.0, 30.0], [100.0, 100.0]]
        """
        return replace(self, **{name: np.asarray(getattr(self, name)).reshape(*shape) for name in RUN_FIELDS})
