r"""Where the outcomes of a map over (ω3(0), μ) change along the spin: the lift-off boundary and the lowest inverting spin.

A map of :func:`~ttlib.inversion_map.inversion_map` is a :class:`SlidingOutcomes` record of shape
(P, Q): row i is the initial spin :math:`\omega_i = \omega_3(0)`, strictly increasing in i,
column j the friction coefficient :math:`\mu_j`.  In each column j this module reads off

* the **lift-off bracket** :math:`[\omega^{c}_j, \omega^{\ell}_j]`: :math:`\omega^{\ell}_j`
  is the lowest spin of the column whose run lifts off,

  .. math:: \omega^{\ell}_j = \min\{\omega_i : \text{outcome}_{ij} = \text{lift-off}\},

  and :math:`\omega^{c}_j = \max\{\omega_i : \omega_i < \omega^{\ell}_j\}` the grid spin just
  below it, the highest spin below every lift-off of the column, whose run keeps contact.  The
  boundary between contact and lift-off lies in the bracket, which is one grid step wide: it
  is the resolution of the map;
* the **lowest spin** with a given outcome, :math:`\min\{\omega_i : \text{outcome}_{ij} = k\}`
  (for k = inverted: the lowest inverting spin);

and over the whole map the spins at which some run has an outcome and the number of runs with
an outcome in an open range of spins.  These are statements about the sampled grid only: a
spin between two grid rows is not looked at.

Every function checks that the record is such a map (2-D, ω constant along each row and
strictly increasing down the rows, μ constant down each column, outcome codes those of
:data:`~ttlib.inversion_map.OUTCOMES`) and raises ``ValueError`` otherwise.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .outcomes import OUTCOMES, SlidingOutcomes

__all__ = ["LiftOffBracket", "lift_off_boundary", "lowest_spin", "spins_with", "count_between",
           "runs_below_lift_off"]

_LIFT_OFF = OUTCOMES.index("lift-off")


@dataclass(frozen=True)
class LiftOffBracket:
    r"""The lift-off boundary of each μ column of a map: the bracket of spins it lies in.

    Attributes
    ----------
    mu : ndarray, shape (Q,)
        The friction coefficient of each column ([s/m] viscous, [-] Coulomb).
    contact : ndarray, shape (Q,)
        :math:`\omega^c_j`, the highest grid spin below the lowest lift-off of the column
        [rad/s]; its run keeps contact.  ``nan`` where the column has no lift-off, or where
        already its lowest spin lifts off (no contact run below it on the grid).
    lift_off : ndarray, shape (Q,)
        :math:`\omega^\ell_j`, the lowest grid spin of the column that lifts off [rad/s];
        ``nan`` where no run of the column lifts off.
    lifts_above : ndarray of bool, shape (Q,)
        Whether every run of the column at a spin ≥ ``lift_off`` lifts off too (the boundary
        is then the only change between contact and lift-off on the grid); false where the
        column has no lift-off.
    """

    mu: NDArray
    contact: NDArray
    lift_off: NDArray
    lifts_above: NDArray

    @property
    def bracketed(self) -> NDArray:
        """Whether the column has both ends of the bracket, shape (Q,) of bool."""
        return np.isfinite(self.contact) & np.isfinite(self.lift_off)

    def midpoint(self) -> NDArray:
        r"""The boundary drawn halfway, :math:`(\omega^c_j + \omega^\ell_j)/2`.

        Returns
        -------
        ndarray, shape (Q,)
            The midpoint of the bracket [rad/s]; ``nan`` where the column is not
            :attr:`bracketed`.

        Examples
        --------
        >>> import numpy as np
        >>> b = LiftOffBracket(np.array([0.3, 1.0]), np.array([150.0, np.nan]),
        ...                    np.array([160.0, np.nan]), np.array([True, False]))
        >>> b.midpoint().tolist(), b.bracketed.tolist()
        ([155.0, nan], [True, False])
        """
        mid = np.full(self.mu.shape, np.nan)
        ok = self.bracketed
        mid[ok] = 0.5 * (self.contact[ok] + self.lift_off[ok])
        return mid


def _check_map(outcomes: SlidingOutcomes) -> tuple[NDArray, NDArray]:
    """The outcome codes (P, Q) and the spins (P,) of a map over (omega3, mu), checked."""
    if not isinstance(outcomes, SlidingOutcomes):
        raise ValueError(f"outcomes must be a SlidingOutcomes record, got {type(outcomes).__name__}")
    code = np.asarray(outcomes.outcome)
    w = np.asarray(outcomes.omega3, dtype=float)
    mu = np.asarray(outcomes.mu, dtype=float)
    if code.ndim != 2 or code.size == 0:
        raise ValueError(f"outcomes must be a map of shape (P, Q) with P, Q >= 1, got shape {code.shape}")
    if w.shape != code.shape or mu.shape != code.shape:
        raise ValueError(f"outcomes.omega3 and outcomes.mu must have the shape {code.shape} of outcomes.outcome, "
                         f"got {w.shape} and {mu.shape}")
    if not np.all(w == w[:, :1]):
        raise ValueError("outcomes.omega3 must be constant along each row (row i is one spin)")
    if not np.all(np.diff(w[:, 0]) > 0):
        raise ValueError(f"outcomes.omega3 must be strictly increasing down the rows, got {w[:, 0].tolist()}")
    if not np.all(mu == mu[:1, :]):
        raise ValueError("outcomes.mu must be constant down each column (column j is one friction coefficient)")
    known = np.arange(len(OUTCOMES))
    if not np.all(np.isin(code, known)):
        bad = sorted(set(code[~np.isin(code, known)].tolist()))
        raise ValueError(f"outcomes.outcome must hold codes of OUTCOMES (0 to {len(OUTCOMES) - 1}), got {bad}")
    return code, w[:, 0]


def _code(outcome: str) -> int:
    if outcome not in OUTCOMES:
        raise ValueError(f"outcome must be one of {OUTCOMES}, got {outcome!r}")
    return OUTCOMES.index(outcome)


def lift_off_boundary(outcomes: SlidingOutcomes) -> LiftOffBracket:
    r"""The lift-off bracket :math:`[\omega^c_j, \omega^\ell_j]` of each μ column of a map.

    :math:`\omega^\ell_j` is the lowest spin of column j whose run lifts off and
    :math:`\omega^c_j` the grid spin just below it (the module docstring); the boundary between
    the runs that keep contact and those that lift off lies between them, to within this one
    grid step.

    Parameters
    ----------
    outcomes : SlidingOutcomes
        A map of shape (P, Q) as :func:`~ttlib.inversion_map.inversion_map` returns it: row i
        one spin [rad/s], strictly increasing, column j one friction coefficient.

    Returns
    -------
    LiftOffBracket
        Arrays of shape (Q,); ``nan`` ends where the grid has no such spin (see
        :class:`LiftOffBracket`).

    Raises
    ------
    ValueError
        If ``outcomes`` is not such a map (not a :class:`SlidingOutcomes`, not 2-D, ω not
        constant along a row or not strictly increasing, μ not constant down a column, an
        outcome code not in :data:`~ttlib.inversion_map.OUTCOMES`).

    See Also
    --------
    runs_below_lift_off : The runs at :math:`\omega^c_j`.

    Examples
    --------
    Four spins, two columns (codes: 0 inverted, 1 lift-off, 2 not inverted); the second column
    never lifts off:

    >>> import numpy as np
    >>> from ttlib.inversion_map import SlidingOutcomes
    >>> w, mu = np.meshgrid([50.0, 100.0, 150.0, 200.0], [0.3, 1.0], indexing="ij")
    >>> code = np.array([[2, 2], [0, 0], [1, 0], [1, 0]], dtype=np.int8)
    >>> nan = np.full(w.shape, np.nan)
    >>> grid = SlidingOutcomes(w, mu, nan, nan, code, nan, nan, nan, nan, nan, nan,
    ...                        "viscous", 0.0, 0.1, 8.0)
    >>> b = lift_off_boundary(grid)
    >>> b.contact.tolist(), b.lift_off.tolist(), b.lifts_above.tolist()
    ([100.0, nan], [150.0, nan], [True, False])
    """
    code, w = _check_map(outcomes)
    lifts = code == _LIFT_OFF
    any_lift = lifts.any(axis=0)
    first = np.argmax(lifts, axis=0)                 # row of the lowest lift-off (0 where none)
    lift_off = np.where(any_lift, w[first], np.nan)
    contact = np.where(any_lift & (first > 0), w[np.maximum(first - 1, 0)], np.nan)
    rows = np.arange(w.size)[:, None]
    lifts_above = any_lift & np.all(lifts | (rows < first[None, :]), axis=0)
    return LiftOffBracket(mu=np.asarray(outcomes.mu, dtype=float)[0].copy(), contact=contact,
                          lift_off=lift_off, lifts_above=lifts_above)


def lowest_spin(outcomes: SlidingOutcomes, outcome: str = "inverted") -> NDArray:
    r"""The lowest spin of each μ column whose run has the outcome, :math:`\min\{\omega_i : \text{outcome}_{ij} = k\}`.

    Parameters
    ----------
    outcomes : SlidingOutcomes
        A map of shape (P, Q) (as in :func:`lift_off_boundary`).
    outcome : str, optional
        One of :data:`~ttlib.inversion_map.OUTCOMES`; default ``"inverted"``.

    Returns
    -------
    ndarray, shape (Q,)
        The spin [rad/s]; ``nan`` where no run of the column has the outcome.

    Raises
    ------
    ValueError
        If ``outcome`` is not in :data:`~ttlib.inversion_map.OUTCOMES`, and the errors of
        :func:`lift_off_boundary`.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.inversion_map import SlidingOutcomes
    >>> w, mu = np.meshgrid([50.0, 100.0, 150.0], [0.3, 1.0], indexing="ij")
    >>> code = np.array([[2, 2], [2, 0], [0, 1]], dtype=np.int8)
    >>> nan = np.full(w.shape, np.nan)
    >>> grid = SlidingOutcomes(w, mu, nan, nan, code, nan, nan, nan, nan, nan, nan,
    ...                        "viscous", 0.0, 0.1, 8.0)
    >>> lowest_spin(grid).tolist(), lowest_spin(grid, "lift-off").tolist()
    ([150.0, 100.0], [nan, 150.0])
    """
    k = _code(outcome)
    code, w = _check_map(outcomes)
    has = code == k
    return np.where(has.any(axis=0), w[np.argmax(has, axis=0)], np.nan)


def spins_with(outcomes: SlidingOutcomes, outcome: str = "inverted") -> NDArray:
    """The spins of the map at which at least one run (of any μ column) has the outcome.

    Parameters
    ----------
    outcomes : SlidingOutcomes
        A map of shape (P, Q) (as in :func:`lift_off_boundary`).
    outcome : str, optional
        One of :data:`~ttlib.inversion_map.OUTCOMES`; default ``"inverted"``.

    Returns
    -------
    ndarray, shape (K,)
        Those spins [rad/s], increasing; empty if no run has the outcome.

    Raises
    ------
    ValueError
        As :func:`lowest_spin`.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.inversion_map import SlidingOutcomes
    >>> w, mu = np.meshgrid([50.0, 100.0, 150.0], [0.3, 1.0], indexing="ij")
    >>> code = np.array([[2, 2], [2, 0], [0, 1]], dtype=np.int8)
    >>> nan = np.full(w.shape, np.nan)
    >>> grid = SlidingOutcomes(w, mu, nan, nan, code, nan, nan, nan, nan, nan, nan,
    ...                        "viscous", 0.0, 0.1, 8.0)
    >>> spins_with(grid).tolist(), spins_with(grid, "singular").tolist()
    ([100.0, 150.0], [])
    """
    k = _code(outcome)
    code, w = _check_map(outcomes)
    return w[np.any(code == k, axis=1)]


def count_between(outcomes: SlidingOutcomes, low: float, high: float, outcome: str = "inverted") -> int:
    r"""The number of runs of the map with the outcome and a spin in the open range (low, high).

    Parameters
    ----------
    outcomes : SlidingOutcomes
        A map of shape (P, Q) (as in :func:`lift_off_boundary`).
    low, high : float
        The range of spins [rad/s], low < high (``-inf``/``inf`` allowed).
    outcome : str, optional
        One of :data:`~ttlib.inversion_map.OUTCOMES`; default ``"inverted"``.

    Returns
    -------
    int
        :math:`\#\{(i, j) : \text{low} < \omega_i < \text{high},\ \text{outcome}_{ij} = k\}`.

    Raises
    ------
    ValueError
        If ``low < high`` fails (or either is nan), and the errors of :func:`lowest_spin`.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.inversion_map import SlidingOutcomes
    >>> w, mu = np.meshgrid([50.0, 100.0, 150.0], [0.3, 1.0], indexing="ij")
    >>> code = np.array([[2, 2], [2, 0], [0, 1]], dtype=np.int8)
    >>> nan = np.full(w.shape, np.nan)
    >>> grid = SlidingOutcomes(w, mu, nan, nan, code, nan, nan, nan, nan, nan, nan,
    ...                        "viscous", 0.0, 0.1, 8.0)
    >>> count_between(grid, 60.0, 200.0), count_between(grid, 60.0, 120.0, "not inverted")
    (2, 1)
    """
    k = _code(outcome)
    lo, hi = float(low), float(high)
    if not lo < hi:
        raise ValueError(f"low must be less than high, got low={low!r}, high={high!r}")
    code, w = _check_map(outcomes)
    rows = (w > lo) & (w < hi)
    return int(np.sum(code[rows] == k))


def runs_below_lift_off(outcomes: SlidingOutcomes) -> SlidingOutcomes:
    r"""The runs at the lower end :math:`\omega^c_j` of the lift-off bracket, one per bracketed column.

    These are the runs that keep contact at the highest spin below the lowest lift-off of
    their column; their ``min_normal_force`` says how close the contact came to being lost.

    Parameters
    ----------
    outcomes : SlidingOutcomes
        A map of shape (P, Q) (as in :func:`lift_off_boundary`).

    Returns
    -------
    SlidingOutcomes
        Shape (K,), K the number of :attr:`LiftOffBracket.bracketed` columns, in column order.

    Raises
    ------
    ValueError
        As :func:`lift_off_boundary`.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.inversion_map import SlidingOutcomes
    >>> w, mu = np.meshgrid([50.0, 100.0, 150.0], [0.3, 1.0, 2.0], indexing="ij")
    >>> code = np.array([[2, 2, 1], [0, 0, 1], [1, 0, 1]], dtype=np.int8)
    >>> gmin = np.array([[0.5, 0.6, 0.0], [0.2, 0.3, 0.0], [0.0, 0.4, 0.0]])
    >>> nan = np.full(w.shape, np.nan)
    >>> grid = SlidingOutcomes(w, mu, nan, nan, code, nan, nan, nan, gmin, nan, nan,
    ...                        "viscous", 0.0, 0.1, 8.0)
    >>> below = runs_below_lift_off(grid)
    >>> below.omega3.tolist(), below.mu.tolist(), below.min_normal_force.tolist()
    ([100.0], [0.3], [0.2])
    """
    bracket = lift_off_boundary(outcomes)
    _, w = _check_map(outcomes)
    cols = np.flatnonzero(bracket.bracketed)
    rows = np.searchsorted(w, bracket.contact[cols])
    return outcomes[rows, cols]
