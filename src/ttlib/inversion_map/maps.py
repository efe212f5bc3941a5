"""Outcome maps: many sliding runs over spins, friction coefficients and tops, and the record for sweeps."""
from __future__ import annotations

import inspect
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..sliding import COULOMB_SMOOTHING, PATCH_RADIUS
from ..top import TippeTop
from ._batch import _TopArrays, _check_batch, _outcomes
from .outcomes import RECORD_FIELDS, SlidingOutcomes

def sliding_outcomes(top: "TippeTop", omega3: ArrayLike, mu: ArrayLike, friction: str = "viscous", *,
                     eps: float = COULOMB_SMOOTHING, patch_radius: float = PATCH_RADIUS,
                     theta0: float = 0.1, t_end: float = 10.0,
                     rtol: float = 1e-8, atol: float = 1e-10, first_step: float = 1e-4,
                     max_steps: int = 1_000_000) -> SlidingOutcomes:
    r"""Integrate many sliding runs at once and classify how each ends.

    The runs start at :math:`(\theta_0, 0, 0, 0, 0, \omega_3)` with the
    contact point at rest and follow :func:`ttlib.sliding.simulate_sliding`'s
    equations with the given friction law, integrated by the vectorised
    Dormand–Prince 5(4) scheme of the module docstring, each run with its own
    step size, until it inverts, lifts off, becomes singular or reaches
    ``t_end``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like
        Initial spins [rad/s], finite.
    mu : array_like
        Friction coefficients, ≥ 0 and finite ([s/m] viscous, [-] Coulomb);
        broadcast with ``omega3`` to the shape S of the batch.
    friction : str, optional
        The friction law, one of ``ttlib.sliding.FRICTION_LAWS``; default ``"viscous"``.
    eps : float, optional
        Smoothing speed of the Coulomb laws [m/s], > 0; 0 for ``"coulomb"``
        is Coulomb's law without smoothing: each run switches between stick
        (the rolling equations) and slip as :mod:`ttlib.sliding.stick_slip`
        describes, located at the step ends (module docstring).
    patch_radius : float, optional
        Contact-patch radius [m] of ``"coulomb-contensou"``, >= 0.
    theta0 : float, optional
        Initial inclination [rad], in (0, π); default 0.1.
    t_end : float, optional
        The time window [s], > 0; default 10.
    rtol, atol : float, optional
        Tolerances of the error control, > 0; defaults 1e-8 and 1e-10.
    first_step : float, optional
        The first step of every run [s], > 0; default 1e-4.
    max_steps : int, optional
        Attempted steps (accepted or rejected) of the whole batch before
        giving up, ≥ 1.

    Returns
    -------
    SlidingOutcomes
        Outcome, crossing times, minimum normal force and largest θ of each
        run, shape S.

    Raises
    ------
    ValueError
        If ``friction``, ``eps``, ``patch_radius``, ``theta0``, ``t_end``, ``rtol``, ``atol``,
        ``first_step`` or ``max_steps`` breaks its condition; if ``omega3`` is
        not finite or ``mu`` not finite and ≥ 0; if the two do not broadcast.
        (Every run can start: with the axis and the contact point at rest
        the contact factor is the frictionless one, c ≥ 1, and
        :math:`g_n = mg/c > 0`.)
    RuntimeError
        If a step size underflows (below 1e-14 of ``t_end``) or the batch needs more than
        ``max_steps`` steps.

    See Also
    --------
    inversion_map : The same on a grid of (ω3, μ).
    ttlib.sliding.simulate_sliding : One run, with its whole trajectory.

    Examples
    --------
    The book's inversion (ω3 = 100 rad/s, μ = 0.3 s/m) and a slow spin:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> out = sliding_outcomes(top, [100.0, 30.0], 0.3, t_end=8.0)
    >>> out.label().tolist()
    ['inverted', 'not inverted']
    >>> [round(float(x), 2) for x in out.t_half], round(float(out.t_inverted[0]), 2)
    ([5.6, nan], 7.01)
    >>> bool(out.min_normal_force[0] > 0.1 * top.m * top.g)
    True
    """
    w3, mus, shape = _check_batch(omega3, mu)
    params = _TopArrays.of([top]).take(np.zeros(w3.size, dtype=int))
    return _outcomes(params, w3, mus, shape, friction, eps, patch_radius, theta0, t_end, rtol, atol, first_step,
                     max_steps)


def inversion_map(top: "TippeTop", omega3: ArrayLike, mu: ArrayLike, friction: str = "viscous",
                  **kwargs) -> SlidingOutcomes:
    r"""The outcomes on the grid of every pair (ω3[i], μ[j]).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape (P,)
        Initial spins [rad/s].
    mu : array_like, shape (Q,)
        Friction coefficients ([s/m] viscous, [-] Coulomb).
    friction : str, optional
        The friction law, one of ``ttlib.sliding.FRICTION_LAWS``; default ``"viscous"``.
    **kwargs
        Passed to :func:`sliding_outcomes` (``eps``, ``patch_radius``, ``theta0``,
        ``t_end``, ``rtol``, ``atol``, ``first_step``, ``max_steps``).

    Returns
    -------
    SlidingOutcomes
        Arrays of shape (P, Q): row i is the spin ``omega3[i]``, column j the
        friction ``mu[j]``.

    Raises
    ------
    ValueError
        If ``omega3`` or ``mu`` is not 1-D with at least one entry, and the
        errors of :func:`sliding_outcomes`.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> grid = inversion_map(top, [60.0, 100.0], [0.1, 1.0], t_end=4.0)
    >>> grid.outcome.shape, grid.label().tolist()
    ((2, 2), [['not inverted', 'not inverted'], ['not inverted', 'inverted']])
    """
    w3 = np.asarray(omega3, dtype=float)
    mus = np.asarray(mu, dtype=float)
    for name, arr in (("omega3", w3), ("mu", mus)):
        if arr.ndim != 1 or arr.size < 1:
            raise ValueError(f"{name} must be a 1-D array with at least one value, got shape {arr.shape}")
    return sliding_outcomes(top, w3[:, None], mus[None, :], friction, **kwargs)


def tops_outcomes(tops: Sequence[TippeTop] | TippeTop, omega3: ArrayLike, mu: ArrayLike,
                  friction: str = "viscous", **kwargs: Any) -> SlidingOutcomes:
    r"""Like :func:`sliding_outcomes`, with a top of its own for every run.

    The parameters of the tops enter the vectorised kernel as arrays, one
    entry per run, so that runs of different tops (and several maps at once)
    share one batch.

    Parameters
    ----------
    tops : TippeTop or array_like of TippeTop
        The tops; broadcast with ``omega3`` and ``mu`` to the shape S of the
        batch (an object array or a nested list of :class:`~ttlib.top.TippeTop`).
    omega3 : array_like
        Initial spins [rad/s], finite.
    mu : array_like
        Friction coefficients, ≥ 0 and finite ([s/m] viscous, [-] Coulomb).
    friction : str, optional
        The friction law, one of ``ttlib.sliding.FRICTION_LAWS``; default ``"viscous"``.
    **kwargs
        Passed on as in :func:`sliding_outcomes` (``eps``, ``theta0``,
        ``t_end``, ``rtol``, ``atol``, ``first_step``, ``max_steps``).

    Returns
    -------
    SlidingOutcomes
        Shape S; ``alpha`` and ``gamma`` give each run's top.

    Raises
    ------
    ValueError
        If an entry of ``tops`` is not a :class:`~ttlib.top.TippeTop`, if
        ``tops``, ``omega3`` and ``mu`` do not broadcast, and the errors of
        :func:`sliding_outcomes`.

    See Also
    --------
    band_map : On a grid of (α, γ).
    sliding_outcomes : One top.

    Examples
    --------
    The default top and a top outside the inversion band (γ = 1.4 > 1 + α),
    both at 100 rad/s and μ = 0.3 s/m:

    >>> from ttlib.top import DEFAULT_TOP as top, TippeTop
    >>> flat = TippeTop(m=top.m, R=top.R, alpha=top.alpha, I1=1.4 * top.I3, I3=top.I3)
    >>> out = tops_outcomes([top, flat], 100.0, 0.3, t_end=8.0)
    >>> out.label().tolist(), out.gamma.round(2).tolist()
    (['inverted', 'not inverted'], [0.94, 1.4])
    """
    if isinstance(tops, TippeTop):
        objs = np.empty((), dtype=object)
        objs[()] = tops
    else:
        objs = np.asarray(tops, dtype=object)
    bad = [t for t in objs.ravel() if not isinstance(t, TippeTop)]
    if bad or objs.size == 0:
        raise ValueError(f"tops must be TippeTop records (at least one), got {bad[0] if bad else 'none'!r}")
    index = np.arange(objs.size).reshape(objs.shape)
    w3, mus, which, shape = _check_batch(omega3, mu, index)
    params = _TopArrays.of(list(objs.ravel())).take(which)
    return _outcomes(params, w3, mus, shape, friction, **{**_DEFAULTS, **_check_kwargs(kwargs)})


#: the keyword arguments of sliding_outcomes and their defaults
_DEFAULTS = {name: par.default for name, par in inspect.signature(sliding_outcomes).parameters.items()
             if par.kind is par.KEYWORD_ONLY}


def _check_kwargs(kwargs: dict) -> dict:
    unknown = sorted(set(kwargs) - set(_DEFAULTS))
    if unknown:
        raise ValueError(f"unknown keyword arguments {unknown}: expected some of {sorted(_DEFAULTS)}")
    return kwargs


def band_map(top: TippeTop, alpha: ArrayLike, gamma: ArrayLike, omega3: float, mu: float,
             friction: str = "viscous", **kwargs: Any) -> SlidingOutcomes:
    r"""The outcomes on the grid of tops (α[i], γ[j]) at one spin and one friction.

    Each top keeps the mass m, the radius R, the moment :math:`I_3` and g of
    ``top`` and has :math:`\alpha = ` ``alpha[i]``,
    :math:`I_1 = \gamma I_3` with γ = ``gamma[j]``.  The inversion band of
    the sliding top is :math:`1 - \alpha < \gamma < 1 + \alpha`
    (:mod:`ttlib.asymptotics`).

    Parameters
    ----------
    top : TippeTop
        The top whose m, R, I3, g are kept.
    alpha : array_like, shape (P,)
        Offsets of the centre of mass in units of R [-], each > 0.
    gamma : array_like, shape (Q,)
        Ratios :math:`I_1/I_3` [-], each ≥ 1/2 (a rigid body has
        :math:`I_3 \le 2I_1`).
    omega3 : float
        Initial spin [rad/s].
    mu : float
        Friction coefficient ([s/m] viscous, [-] Coulomb).
    friction : str, optional
        The friction law, one of ``ttlib.sliding.FRICTION_LAWS``; default ``"viscous"``.
    **kwargs
        Passed on as in :func:`sliding_outcomes`.

    Returns
    -------
    SlidingOutcomes
        Arrays of shape (P, Q): row i is ``alpha[i]``, column j ``gamma[j]``.

    Raises
    ------
    ValueError
        If ``alpha`` or ``gamma`` is not 1-D with at least one entry, if
        :class:`~ttlib.top.TippeTop` rejects a top of the grid (α not
        positive, γ < 1/2), and the errors of :func:`sliding_outcomes`.

    See Also
    --------
    tops_outcomes : Any tops.

    Examples
    --------
    At 100 rad/s and μ = 0.3 s/m, the default top's α = 0.3 with γ inside and
    outside the band 0.7 < γ < 1.3:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> grid = band_map(top, [0.3], [0.94, 1.4], 100.0, 0.3, t_end=8.0)
    >>> grid.outcome.shape, grid.label().tolist()
    ((1, 2), [['inverted', 'not inverted']])
    >>> band_map(top, [0.3], [0.4], 100.0, 0.3)
    Traceback (most recent call last):
    ...
    ValueError: I3 must not exceed 2*I1 (no axisymmetric body has I3 > 2 I1), got I3=3.2000000000000003e-06, I1=1.2800000000000002e-06
    """
    al = np.asarray(alpha, dtype=float)
    ga = np.asarray(gamma, dtype=float)
    for name, arr in (("alpha", al), ("gamma", ga)):
        if arr.ndim != 1 or arr.size < 1:
            raise ValueError(f"{name} must be a 1-D array with at least one value, got shape {arr.shape}")
    tops = np.empty((al.size, ga.size), dtype=object)
    for i, a in enumerate(al):
        for j, g in enumerate(ga):
            tops[i, j] = TippeTop(m=top.m, R=top.R, alpha=float(a), I1=float(g) * top.I3, I3=top.I3, g=top.g)
    return tops_outcomes(tops, omega3, mu, friction, **kwargs)


#: the per-run arrays of SlidingOutcomes that outcomes_record returns


def outcomes_record(top: TippeTop, omega3: ArrayLike, mu: ArrayLike, friction: str = "viscous",
                    **kwargs: Any) -> dict[str, NDArray]:
    r""":func:`sliding_outcomes` as a dict of arrays: a function for :func:`ttlib.sweep.sweep`.

    Fix the top and the spins with :func:`functools.partial` and sweep over
    μ (or fix μ and sweep over the spins); the function is picklable, so it
    runs in a process pool or on a dask cluster.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3, mu : array_like
        As in :func:`sliding_outcomes`.
    friction : str, optional
        The friction law, one of ``ttlib.sliding.FRICTION_LAWS``; default ``"viscous"``.
    **kwargs
        Passed to :func:`sliding_outcomes`.

    Returns
    -------
    dict
        The arrays ``RECORD_FIELDS`` of the outcomes (outcome, t_half, t_inverted, t_stop,
        min_normal_force, theta_max, n_steps), each of the batch's shape.

    Raises
    ------
    ValueError
        The errors of :func:`sliding_outcomes`.

    Examples
    --------
    >>> import functools
    >>> from ttlib.sweep import SerialExecutor, sweep
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> column = functools.partial(outcomes_record, top, [30.0, 100.0], t_end=2.0)
    >>> ds = sweep(column, {"mu": [0.3, 1.0]}, SerialExecutor(),
    ...            output_dims={k: ["omega3"] for k in RECORD_FIELDS})
    >>> ds["outcome"].shape
    (2, 2)
    """
    out = sliding_outcomes(top, omega3, mu, friction, **kwargs)
    return {name: np.asarray(getattr(out, name)) for name in RECORD_FIELDS}
