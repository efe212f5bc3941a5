r"""Outcome maps of the sliding top: many runs integrated at once.

A map over a grid of initial spins :math:`\omega_3(0)` and friction
coefficients μ needs thousands of runs of :mod:`ttlib.sliding`.  Instead of
one ``solve_ivp`` call per run, :func:`sliding_outcomes` advances all runs
together: the state of n runs is a (13, n) array, the right-hand side is
:func:`ttlib.sliding.sliding_kernel` evaluated on whole rows (the kernel is
plain arithmetic, so it is vectorised as it stands; the formulas are written
once), and each run has its own step size in an embedded Runge–Kutta pair,
Dormand–Prince 5(4) (the tableau of ``scipy.integrate.RK45``) with the
usual error control: the step is accepted where

.. math::

   \Bigl\|\frac{e}{\mathrm{atol} + \mathrm{rtol}\,\max(|y|, |y_{new}|)}\Bigr\|_{\mathrm{rms}} \le 1,

and the next step is :math:`h\,\min(5, \max(0.2, 0.9\,\|\cdot\|^{-1/5}))`.
Only ω, 3̂ and :math:`v_{xy}` are integrated; the body axis :math:`b_1` and the
position of the centre of mass, which the outcomes do not need, are held at zero.

Each run starts at :math:`(\theta_0, 0, 0, 0, 0, \omega_3)` rolling (the
contact point at rest, as :func:`ttlib.inversion.simulate_inversion`) and
ends with one of the outcomes of :data:`OUTCOMES`:

``"inverted"`` (0)
    θ exceeded :data:`INVERTED_THETA` = π − 0.1 (full inversion);
``"lift-off"`` (1)
    the normal force :math:`g_n` reached 0 before that (the top would jump;
    the model stops there);
``"not inverted"`` (2)
    neither within the time window ``t_end`` (no rise, or a rise that has not
    reached π − 0.1; see ``theta_max``);
``"singular"`` (3)
    the contact condition's factor fell to ``SINGULAR_MARGIN`` of
    :mod:`ttlib.sliding` (Painlevé's paradox) first.

:func:`tops_outcomes` does the same for many tops at once (the parameters
of the top are arrays in the kernel, one entry per run), and
:func:`band_map` on a grid of (α, γ = I₁/I₃), the plane of the inversion band
1 − α < γ < 1 + α.

The crossing times of θ = π/2 and θ = π − 0.1 are found on the cubic Hermite
interpolant of :math:`\cos\theta = \hat 3_z` over the step (values and
derivatives :math:`(\omega\times\hat 3)_z` at both ends, error
:math:`O(h^4)`); the minimum normal force is taken over the step ends.
"""
from __future__ import annotations

import inspect
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import RK45

from .kinematics import euler_to_vector
from .sliding import (COULOMB_SMOOTHING, PATCH_RADIUS, SINGULAR_MARGIN, check_friction_law, check_patch_radius,
                      sliding_kernel)
from .top import TippeTop
from .validation import check_angle, check_real

__all__ = ["OUTCOMES", "INVERTED_THETA", "SlidingOutcomes", "sliding_outcomes", "inversion_map",
           "tops_outcomes", "band_map", "outcomes_record"]

#: the outcomes of a run, by their code (``SlidingOutcomes.outcome``)
OUTCOMES = ("inverted", "lift-off", "not inverted", "singular")
#: a run counts as inverted once θ exceeds this [rad]
INVERTED_THETA = np.pi - 0.1

_A, _B, _E = RK45.A, RK45.B, RK45.E
_NSTAGE = RK45.n_stages
#: the rows of the kernel's 13-component state that the outcomes need: omega, e3 and v_xy
_ROWS = [0, 1, 2, 3, 4, 5, 11, 12]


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


class _TopArrays:
    """The parameters of n tops as arrays of shape (n,): what sliding_kernel reads, vectorised over tops."""

    _NAMES = ("m", "R", "alpha", "I1", "I3", "g")

    def __init__(self, **arrays: NDArray) -> None:
        for name in self._NAMES:
            setattr(self, name, np.asarray(arrays[name], dtype=float))

    @classmethod
    def of(cls, tops: Sequence["TippeTop"]) -> "_TopArrays":
        return cls(**{name: np.array([getattr(t, name) for t in tops], dtype=float) for name in cls._NAMES})

    def take(self, idx: NDArray) -> "_TopArrays":
        return _TopArrays(**{name: getattr(self, name)[idx] for name in self._NAMES})


def _initial_states(top: "TippeTop", theta0: float, omega3: NDArray) -> NDArray:
    """(8, n): (omega, e3, v = rolling) of the states (theta0, 0, 0, 0, 0, omega3).

    With the axis at rest omega = omega3 e3, so the unit spin's vector state is scaled."""
    unit = euler_to_vector([theta0, 0.0, 0.0, 0.0, 0.0, 1.0])
    X = np.empty((8, omega3.size))
    X[:3] = unit[:3, None] * omega3
    X[3:6] = unit[3:, None]
    a = top.R * (top.alpha * X[3:6] - np.array([[0.0], [0.0], [1.0]]))
    X[6:8] = -np.cross(X[:3], a, axis=0)[:2]
    return X


def _rk_sum(coef: NDArray, K: NDArray, out: NDArray, tmp: NDArray) -> NDArray:
    """out = sum_j coef[j] K[j] over the non-zero coefficients (in place; faster than tensordot here)."""
    out.fill(0.0)
    for c, k in zip(coef, K):
        if c != 0.0:
            np.multiply(k, c, out=tmp)
            out += tmp
    return out


def _batch_kernel(top: "TippeTop", mu: NDArray, friction: str, eps: float, patch_radius: float = PATCH_RADIUS):
    """sliding_kernel on the 8 rows of _ROWS (b1 and s, which the outcomes do not need, held at zero)."""
    f = sliding_kernel(top, mu, friction, eps, patch_radius)
    zero = np.zeros(mu.size)

    def g(Y):
        dx, gn, fac = f([Y[0], Y[1], Y[2], Y[3], Y[4], Y[5], zero, zero, zero, zero, zero, Y[6], Y[7]])
        return [dx[i] for i in _ROWS], gn, fac
    return g


def _hermite_root(y0: NDArray, d0: NDArray, y1: NDArray, d1: NDArray, h: NDArray, level: float) -> NDArray:
    """Where in [0, 1] the cubic Hermite interpolant (values y, time derivatives d, step h) first reaches
    ``level``, given y0 > level >= y1 (bisection to 2^-40, vectorised)."""
    def p(s):
        s2, s3 = s * s, s * s * s
        return ((2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * y1
                + (s3 - s2) * h * d1 - level)
    # the first crossing: scan 16 sub-intervals for the first sign change, then bisect in it
    grid = np.linspace(0.0, 1.0, 17)[:, None]
    vals = p(grid)
    first = np.argmax(vals <= 0.0, axis=0)
    lo, hi = grid[first - 1, 0], grid[first, 0]
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        below = p(mid) <= 0.0
        hi, lo = np.where(below, mid, hi), np.where(below, lo, mid)
    return hi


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
        Smoothing speed of the Coulomb laws [m/s], > 0.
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


def _check_batch(omega3: ArrayLike, mu: ArrayLike, *more: NDArray) -> tuple:
    """omega3, mu (and more arrays) checked, broadcast and flattened; and their common shape."""
    w3 = np.asarray(omega3, dtype=float)
    mus = np.asarray(mu, dtype=float)
    if not np.all(np.isfinite(w3)):
        raise ValueError("omega3 must be finite")
    if not (np.all(np.isfinite(mus)) and np.all(mus >= 0.0)):
        raise ValueError("mu must be finite and non-negative")
    try:
        arrays = np.broadcast_arrays(w3, mus, *more)
    except ValueError:
        shapes = " and ".join(str(np.shape(a)) for a in (w3, mus, *more))
        names = "omega3, mu and tops" if more else "omega3 and mu"
        raise ValueError(f"{names} must broadcast together, got shapes {shapes}") from None
    shape = arrays[0].shape
    return (*[a.ravel().copy() for a in arrays], shape)


def _outcomes(params: _TopArrays, w3: NDArray, mus: NDArray, shape: tuple, friction: str, eps: float,
              patch_radius: float, theta0: float, t_end: float, rtol: float, atol: float, first_step: float,
              max_steps: int) -> SlidingOutcomes:
    """The batch integration of the module docstring (arguments validated here, the arrays flat)."""
    friction, eps = check_friction_law(friction, eps)
    patch_radius = check_patch_radius(patch_radius)
    theta0 = check_angle("theta0", theta0)
    t_end = check_real("t_end", t_end)
    if not t_end > 0.0:
        raise ValueError(f"t_end must be positive, got {t_end!r}")
    for name, val in (("rtol", rtol), ("atol", atol), ("first_step", first_step)):
        if not check_real(name, val) > 0.0:
            raise ValueError(f"{name} must be positive, got {val!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise ValueError(f"max_steps must be an integer >= 1, got {max_steps!r}")
    n = w3.size
    top = params

    X = _initial_states(top, theta0, w3)
    f = _batch_kernel(top, mus, friction, eps, patch_radius)
    # with the axis at rest and the contact at rest, g_n(0) = m g / c(0) > 0 and c(0) >= 1: every run can start
    dx, gn, fac = f(X)
    dx = np.array(dx)

    z_half, z_inv = 0.0, np.cos(INVERTED_THETA)
    outcome = np.full(n, 2, dtype=np.int8)
    t_half = np.full(n, np.nan)
    t_inv = np.full(n, np.nan)
    t_stop = np.full(n, t_end)
    gmin = gn.copy()
    zmin = X[5].copy()
    steps = np.zeros(n, dtype=np.int64)

    idx = np.arange(n)                    # the active runs
    t = np.zeros(n)
    h = np.full(n, min(float(first_step), t_end))
    K = np.empty((_NSTAGE + 1, 8, n))
    K[0] = dx
    g_old, c_old = gn, fac
    attempts = 0
    while idx.size:
        attempts += 1
        if attempts > max_steps:
            raise RuntimeError(f"the batch needed more than max_steps = {max_steps} steps "
                               f"({idx.size} runs still active at t = {t.min():.6g} s)")
        h = np.minimum(h, t_end - t)
        acc, tmp = np.empty_like(X), np.empty_like(X)
        for s in range(1, _NSTAGE):
            Y = X + h * _rk_sum(_A[s, :s], K[:s], acc, tmp)
            K[s] = f(Y)[0]
        Xn = X + h * _rk_sum(_B, K[:_NSTAGE], acc, tmp)
        dxn, gn, fac = f(Xn)
        K[_NSTAGE] = dxn
        dxn = K[_NSTAGE]
        err = h * _rk_sum(_E, K, acc, tmp)
        scale = atol + rtol * np.maximum(np.abs(X), np.abs(Xn))
        with np.errstate(over="ignore"):         # an overflowing norm is a rejection
            norm = np.sqrt(np.mean((err / scale) ** 2, axis=0))
        ok = norm <= 1.0                  # nan (a blown-up trial step) is a rejection
        factor = np.where(norm > 0, 0.9 * norm ** -0.2, 5.0)
        factor = np.where(ok, np.minimum(5.0, np.maximum(0.2, factor)),
                          np.where(np.isfinite(norm), np.clip(factor, 0.2, 1.0), 0.2))
        h_next = h * factor
        if np.any(h_next[~ok] < 1e-14 * t_end):
            i = idx[~ok][np.argmin(h_next[~ok])]
            raise RuntimeError(f"step size underflow in run {i} (omega3 = {w3[i]!r}, mu = {mus[i]!r})")
        a = np.flatnonzero(ok)
        if a.size:
            ia, ha = idx[a], h[a]
            t1 = t[a] + ha
            z0, z1 = X[5, a], Xn[5, a]
            d0, d1 = K[0, 5, a], dxn[5, a]
            g1, c1 = gn[a], fac[a]
            steps[ia] += 1
            zmin[ia] = np.minimum(zmin[ia], z1)
            for level, out in ((z_half, t_half), (z_inv, t_inv)):
                cross = np.flatnonzero((z1 <= level) & np.isnan(out[ia]))
                if cross.size:
                    c = cross
                    sroot = _hermite_root(z0[c], d0[c], z1[c], d1[c], ha[c], level)
                    out[ia[c]] = t[a][c] + sroot * ha[c]
            lift = g1 <= 0.0
            sing = (c1 <= SINGULAR_MARGIN) & ~lift
            inv = (z1 <= z_inv) & ~lift & ~sing
            gmin[ia] = np.minimum(gmin[ia], np.where(lift, 0.0, g1))
            g0 = g_old[a]
            c0 = c_old[a]
            with np.errstate(divide="ignore", invalid="ignore"):
                t_lift = t[a] + ha * g0 / (g0 - g1)
                t_sing = t[a] + ha * (c0 - SINGULAR_MARGIN) / (c0 - c1)
            outcome[ia[lift]], t_stop[ia[lift]] = 1, t_lift[lift]
            outcome[ia[sing]], t_stop[ia[sing]] = 3, t_sing[sing]
            outcome[ia[inv]], t_stop[ia[inv]] = 0, t_inv[ia[inv]]
            # accept: advance (the first stage of the next step is f at the new point)
            X[:, a], K[0][:, a] = Xn[:, a], dxn[:, a]
            t[a] = t1
            g_old, c_old = g_old.copy(), c_old.copy()
            g_old[a], c_old[a] = g1, c1
            done = np.zeros(idx.size, dtype=bool)
            done[a] = lift | sing | inv | (t1 >= t_end)
        else:
            done = np.zeros(idx.size, dtype=bool)
        h = h_next
        if done.any():
            keep = ~done
            idx, t, h, X = idx[keep], t[keep], h[keep], X[:, keep]
            g_old, c_old = g_old[keep], c_old[keep]
            K = np.ascontiguousarray(K[:, :, keep])
            f = _batch_kernel(top.take(idx), mus[idx], friction, eps, patch_radius)

    theta_max = np.arccos(np.clip(zmin, -1.0, 1.0))
    return SlidingOutcomes(
        omega3=w3.reshape(shape), mu=mus.reshape(shape), alpha=params.alpha.reshape(shape),
        gamma=(params.I1 / params.I3).reshape(shape), outcome=outcome.reshape(shape),
        t_half=t_half.reshape(shape), t_inverted=t_inv.reshape(shape), t_stop=t_stop.reshape(shape),
        min_normal_force=gmin.reshape(shape), theta_max=theta_max.reshape(shape), n_steps=steps.reshape(shape),
        friction=friction, eps=eps, theta0=theta0, t_end=t_end)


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
    friction : {"viscous", "coulomb", "coulomb-contensou"}, optional
        The friction law; default ``"viscous"``.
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
    friction : {"viscous", "coulomb", "coulomb-contensou"}, optional
        The friction law; default ``"viscous"``.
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
    friction : {"viscous", "coulomb", "coulomb-contensou"}, optional
        The friction law; default ``"viscous"``.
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
RECORD_FIELDS = ("outcome", "t_half", "t_inverted", "t_stop", "min_normal_force", "theta_max", "n_steps")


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
    friction : {"viscous", "coulomb", "coulomb-contensou"}, optional
        The friction law; default ``"viscous"``.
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
