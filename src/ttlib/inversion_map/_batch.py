"""The vectorised Dormand-Prince 5(4) integration of many sliding runs (private to the package)."""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import RK45

from ..kinematics import euler_to_vector
from ..sliding import PATCH_RADIUS, SINGULAR_MARGIN, check_friction_law, check_patch_radius, sliding_kernel
from ..top import TippeTop
from ..validation import check_angle, check_real
from .outcomes import INVERTED_THETA, SlidingOutcomes

_A, _B, _E = RK45.A, RK45.B, RK45.E
_NSTAGE = RK45.n_stages
#: the rows of the kernel's 13-component state that the outcomes need: omega, e3 and v_xy
_ROWS = [0, 1, 2, 3, 4, 5, 11, 12]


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
    if eps == 0.0:
        raise ValueError("eps must be positive for the batch integrator: Coulomb's law without smoothing "
                         "(eps = 0) switches between stick and slip, which simulate_sliding does run by run")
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
