"""The vectorised Dormand-Prince 5(4) integration of many sliding runs (private to the package)."""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import RK45

from ..kinematics import euler_to_vector
from ..sliding import PATCH_RADIUS, SINGULAR_MARGIN, check_friction_law, check_patch_radius, sliding_kernel
from ..sliding.stick_slip import (MAX_SWITCHES, SLIP_FLOOR, cone_excess, rolling_velocity, rolling_velocity_rate,
                                  slip_direction, stick_kernel)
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


class _StickSlipKernel:
    """The batch kernel of Coulomb's law without smoothing, on the states Z = (omega, e3, v_A,xy): the
    sliding velocity itself is integrated, so that its error is absolute near v_A = 0 (v_xy, of order
    R omega, would carry an error rtol R omega there).  Per run (column) either the sliding equations
    (kappa = mu/|v_A|, with d v_A/dt = dv/dt + (omega_dot x a + omega x a_dot)_xy) or, where ``stick`` is
    True, the rolling ones (ttlib.sliding.stick_slip; d v_A/dt = 0).  Called like _batch_kernel's
    function: ``f(Z) -> (dZ, g_n, c)`` (c = 1 while it sticks: no Painleve singularity without sliding)."""

    def __init__(self, top: "_TopArrays", mu: NDArray, stick: NDArray) -> None:
        self.top, self.mu, self.stick = top, mu, stick
        self.slip = _batch_kernel(top, mu, "coulomb", 0.0, 0.0)
        self.roll = stick_kernel(top)

    def rolling_force(self, Z: NDArray) -> tuple:
        zero = np.zeros(Z.shape[1])
        return self.roll([Z[0], Z[1], Z[2], Z[3], Z[4], Z[5], zero, zero, zero])[1]

    def __call__(self, Z: NDArray):
        top, st = self.top, self.stick
        zero = np.zeros(Z.shape[1])
        if st.any():
            dr, F = self.roll([Z[0], Z[1], Z[2], Z[3], Z[4], Z[5], zero, zero, zero])
            if st.all():
                return [dr[i] for i in range(6)] + [zero, zero], F[2], np.ones(Z.shape[1])
        else:                                   # every run slides: the rolling equations are not needed
            dr, F = [zero] * 6, (zero, zero, zero)
        Y = np.array(Z, dtype=float)
        Y[6:8] = Z[6:8] + rolling_velocity(top, Z)
        with np.errstate(divide="ignore", invalid="ignore"):   # the sliding law is not used where v_A = 0
            ds, gs, cs = self.slip(Y)
        r1, r2, _ = rolling_velocity_rate(top, Z[:6], ds[:6])
        dv1, dv2 = ds[6] - r1, ds[7] - r2
        dx = [np.where(st, dr[i], ds[i]) for i in range(6)] + [np.where(st, 0.0, dv1), np.where(st, 0.0, dv2)]
        return dx, np.where(st, F[2], gs), np.where(st, 1.0, cs)

    def take(self, keep: NDArray, top: "_TopArrays", mu: NDArray) -> "_StickSlipKernel":
        return _StickSlipKernel(top, mu, self.stick[keep])


def _settle(mu: NDArray, Z: NDArray, f: "_StickSlipKernel") -> tuple[NDArray, NDArray]:
    """The runs (columns of the states Z of _StickSlipKernel) whose slip has ended: each sticks (v_A set
    to 0) where the rolling force lies in the friction cone, and else starts to slip against it at
    twice SLIP_FLOOR; returns the new states and which stick."""
    F = f.rolling_force(Z)
    inside = cone_excess(F, mu) <= 0.0
    Z = Z.copy()
    Z[6:8] = np.where(inside, 0.0, slip_direction(F) * 2.0 * SLIP_FLOOR)
    return Z, inside


#: a switch from stick to slip is accepted at the end of a step if the rolling force left the friction
#: cone in the step's last 0.1 %; else the step is retried, shortened to just past the crossing (secant)
_ONSET_FRACTION = 0.999


def _switches(f: "_StickSlipKernel", X: NDArray, Xn: NDArray, ok: NDArray, h: NDArray, h_next: NDArray,
              r_old: NDArray) -> tuple:
    """The step control of Coulomb's law without smoothing at a trial step X -> Xn (one column per run).

    A run that sticks, whose rolling force leaves the cone (cone excess r from r_old <= 0 to r1 > 0)
    before the step's last 0.1 %, retries a step that ends just past the crossing; a run that slips,
    whose sliding velocity passed through zero within the step, retries a step that ends just before;
    one that slips toward zero aims its next step there.  Returns (ok, h_next, arrive, onset, r1): the
    accepted steps, the next steps, the runs whose slip ended (|v_A| <= SLIP_FLOOR) and those whose
    stick ended, with the cone excess at Xn."""
    st = f.stick
    r1 = cone_excess(f.rolling_force(Xn), f.mu) if st.any() else np.full(st.size, -1.0)
    cross = st & (r1 > 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        q = np.where(cross, r_old / (r_old - r1), 1.0)
    onset = cross & ((q >= _ONSET_FRACTION) | (r_old >= 0.0))
    late = cross & ~onset
    h_next = np.where(late, np.minimum(h_next, h * q * (1.0 + 5e-4)), h_next)
    v0, v1 = X[6:8], Xn[6:8]
    s0, s1 = np.hypot(v0[0], v0[1]), np.hypot(v1[0], v1[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        along = np.where(st, 1.0, (v0[0] * v1[0] + v0[1] * v1[1]) / s0)
        passed = ~st & (along <= 0.0)
        h_next = np.where(passed, np.minimum(h_next, h * (s0 / (s0 - along)) * 0.999), h_next)
        ok = ok & ~late & ~passed
        arrive = ~st & ok & (s1 <= SLIP_FLOOR)
        closing = ~st & ok & ~arrive & (s1 < s0)
        t_zero = np.where(closing, h * s1 / (s0 - s1), np.inf)
    h_next = np.where(closing, np.minimum(h_next, 0.999 * t_zero), h_next)
    return ok, h_next, arrive, onset & ok, r1


def _switch(f: "_StickSlipKernel", X: NDArray, K0: NDArray, r_old: NDArray, r1: NDArray, ok: NDArray,
            arrive: NDArray, onset: NDArray, g_old: NDArray, n_switch: NDArray, max_switches: int) -> tuple:
    """The switches at the accepted step ends (X: the new states): a stick that ended starts to slip
    against the rolling force, a slip that ended settles (_settle); the first stage K0 and the normal
    force of the switched runs are re-evaluated.  Returns (X, K0, r_old, g_old, n_switch)."""
    r_old = np.where(ok & f.stick, r1, r_old)
    cols = arrive | onset
    if not cols.any():
        return X, K0, r_old, g_old, n_switch
    n_switch = n_switch + cols
    if n_switch.max() > max_switches:
        raise RuntimeError(f"a run switched between stick and slip more than max_switches = {max_switches} times")
    settled, inside = _settle(f.mu, X, f)
    X = X.copy()
    X[6:8] = np.where(arrive, settled[6:8],
                      np.where(onset, 2.0 * SLIP_FLOOR * slip_direction(f.rolling_force(X)), X[6:8]))
    f.stick = np.where(arrive, inside, np.where(onset, False, f.stick))
    dx, gn, _ = f(X)
    K0 = np.where(cols, np.array(dx), K0)
    r_old = np.where(cols & f.stick, cone_excess(f.rolling_force(X), f.mu), r_old)
    return X, K0, r_old, np.where(cols, gn, g_old), n_switch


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
    exact = eps == 0.0           # Coulomb's law without smoothing: stick and slip (module docstring)
    if exact:                    # rows 6:8 hold v_A (0: every run starts rolling)
        f = _StickSlipKernel(top, mus, np.ones(n, dtype=bool))
        X[6:8] = 0.0
        X, f.stick = _settle(mus, X, f)
    else:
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
    if exact:
        r_old = cone_excess(f.rolling_force(X), mus)
        n_switch = np.zeros(n, dtype=np.int64)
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
        if exact:
            ok, h_next, arrive, onset, r1 = _switches(f, X, Xn, ok, h, h_next, r_old)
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
            if exact:
                X, K[0], r_old, g_old, n_switch = _switch(f, X, K[0], r_old, r1, ok, arrive, onset, g_old,
                                                          n_switch, MAX_SWITCHES)
        else:
            done = np.zeros(idx.size, dtype=bool)
        h = h_next
        if done.any():
            keep = ~done
            idx, t, h, X = idx[keep], t[keep], h[keep], X[:, keep]
            g_old, c_old = g_old[keep], c_old[keep]
            K = np.ascontiguousarray(K[:, :, keep])
            if exact:
                f = f.take(keep, top.take(idx), mus[idx])
                r_old, n_switch = r_old[keep], n_switch[keep]
            else:
                f = _batch_kernel(top.take(idx), mus[idx], friction, eps, patch_radius)

    theta_max = np.arccos(np.clip(zmin, -1.0, 1.0))
    return SlidingOutcomes(
        omega3=w3.reshape(shape), mu=mus.reshape(shape), alpha=params.alpha.reshape(shape),
        gamma=(params.I1 / params.I3).reshape(shape), outcome=outcome.reshape(shape),
        t_half=t_half.reshape(shape), t_inverted=t_inv.reshape(shape), t_stop=t_stop.reshape(shape),
        min_normal_force=gmin.reshape(shape), theta_max=theta_max.reshape(shape), n_steps=steps.reshape(shape),
        friction=friction, eps=eps, theta0=theta0, t_end=t_end)
