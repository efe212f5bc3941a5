r"""Folds of the minimal surface: the tops for which V has two wells for some (D, λ).

Write :math:`V(z, D, \lambda) = U(z) + \lambda^2 Q(z, \rho)` with :math:`\rho = D/\lambda`,
:math:`U = mgR(1-\alpha z)` and :math:`Q = a + b\rho + c\rho^2`
(:func:`ttlib.potential.V_coefficients`).  Critical points in z satisfy
:math:`Q_z(z, \rho) = \alpha mgR/\lambda^2`, and there :math:`V_{zz} = \lambda^2 Q_{zz}`.
Off the vertical-rotation lines V → +∞ at both poles, so

* V has two wells for some λ on the ray ρ  ⇔  V has an interior local maximum for some λ
  ⇔  some z has :math:`Q_z(z, \rho) > 0` and :math:`Q_{zz}(z, \rho) < 0`
  (take :math:`\lambda^2 = \alpha mgR/Q_z` there);

and the minimal surface *folds* (one (D, λ) has two precessions, the lower on the surface)
exactly for those tops.  Two mechanisms are proved here:

1. **at the inverted pole** (:func:`pole_series`, :func:`fold_gamma`): on the line
   :math:`D = r_-\lambda` V is analytic in :math:`t = 1 + z`,
   :math:`V = mgR(1+\alpha) - \alpha mgR\,t + \lambda^2(w_0 + w_1 t + w_2 t^2 + \dots)`;
   the inverted spin becomes a local minimum at :math:`\lambda_c^2 = \alpha mgR/w_1`, and the
   bifurcation there is subcritical (a fold next to the θ = π line) iff :math:`w_2 < 0`;
2. **by the cusp latitudes** (:func:`h_turning_point`): if :math:`\alpha > 1 + k`,
   :math:`k = I_3/(mR^2)`, then :math:`h(z) = (\alpha - z)/\sqrt{d}` is not monotone, some ray has
   two latitudes with φ̇ = 0, and since :math:`Q_z = 0` wherever φ̇ = 0 (the cusp
   proposition of the atlas chapter; :func:`kinetic_forms`), :math:`Q_z` has three zeros on that ray: Q itself has two
   wells, and so has V for large λ.

The sign test :func:`is_folded` combines both.  That there is no third mechanism is proved in
part in :mod:`ttlib.atlas.fold_criterion` (the criterion latitude by latitude in closed form: no
double zero of :math:`c_1N + c_2D`, no fold at θ = 0, monotone in γ), which reduces the rest (no
interior degenerate cusp) to one inequality in (α, k), :func:`ttlib.atlas.fold_gamma_margin` ≥ 0,
checked, not proved.  Independently, :func:`fold_scan` tests the criterion itself (exactly in the direction of (D, λ), by the
factorisation :math:`\partial_z(V - U) = N(c_1N + c_2D)` of :func:`kinetic_forms`, on a z grid),
and it agrees with :func:`is_folded` on every top tried: 600 random tops log-uniform in
:math:`0.02 \le \alpha \le 5`, :math:`0.01 \le k \le 10`, :math:`1/2 \le \gamma \le 50` (the folds
chapter) and 60 more in ``tests/test_folds.py``, where a brute-force count of the wells of V on
dense grids also agrees with it on six tops with :math:`\alpha \le 3`, :math:`\gamma \le 5` away from
the boundaries.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import potential as P
from ..validation import check_finite

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["pole_series", "pole_series_closed_form", "kinetic_factors", "fold_gamma", "h_turning_point", "is_folded",
           "maxwell_threshold", "kinetic_forms", "fold_witness", "FOLD_SCAN_Z", "fold_scan"]

#: points on the circle of Cauchy's integral in :func:`pole_series`
CAUCHY_POINTS = 64
#: its largest radius in t = 1 + cos θ (at most half the distance to the nearest zero of d)
CAUCHY_RADIUS = 0.05


def _check_ratios(alpha, k, gamma=None):
    alpha = np.asarray(check_finite("alpha", alpha), dtype=float)
    k = np.asarray(check_finite("k", k), dtype=float)
    if np.any(alpha <= 0):
        raise ValueError("alpha must be positive")
    if np.any(k <= 0):
        raise ValueError("k = I3/(m R^2) must be positive")
    if gamma is None:
        return alpha, k
    gamma = np.asarray(check_finite("gamma", gamma), dtype=float)
    if np.any(gamma < 0.5):
        raise ValueError("gamma = I1/I3 must be at least 1/2 (I3 <= 2 I1)")
    return alpha, k, gamma


def _Q_line(alpha, k, gamma, t):
    """Q = (V - U)/λ² on the line D = r₋λ, as a function of t = 1 + z (units mR² = 1)."""
    z = t - 1.0
    A = alpha - z
    s2 = t * (2.0 - t)
    d = gamma + (A**2 + gamma * s2) / k
    sd = np.sqrt(d)
    r = -np.sqrt(gamma + (alpha + 1.0) ** 2 / k) / (alpha + 1.0)
    I1, I3 = gamma * k, k
    N = 1.0 + r * A / sd
    return 0.5 * ((A**2 + I1) * N**2 / (I1**2 * s2) + 2.0 * A * r * N / (I1 * I3 * sd)
                  + (s2 + I3) * r**2 / (I3**2 * d))


def pole_series(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, order: int = 3) -> NDArray:
    r"""Taylor coefficients :math:`w_j` of :math:`Q = (V - U)/\lambda^2` at θ = π on the line :math:`D = r_-\lambda`.

    :math:`Q = w_0 + w_1 t + w_2 t^2 + \dots`, :math:`t = 1 + \cos\theta`, in units of
    :math:`1/(mR^2)`; Q is analytic in t there (N ∝ t), and the coefficients are computed by
    Cauchy's integral on the circle :math:`|t| = \rho`, ρ = 0.05 or half the distance to the nearest
    complex zero of d if that is smaller (a discrete Fourier transform of
    ``CAUCHY_POINTS`` (64) values; relative error ~1e-13, checked against 40-digit mpmath in
    the tests).  In closed form :math:`w_0 = 1/(2k(1+\alpha)^2)` (the spin energy
    :math:`D^2/(2I_3 d(-1))` with :math:`D = r_-\lambda`) and
    :math:`w_1 = (k + 1 + \alpha)^2/\bigl(4k^2(1+\alpha)^2(\gamma k + (1+\alpha)^2)\bigr) > 0` (the
    linearised threshold of :func:`ttlib.stability.vertical_spin_threshold` with
    :math:`\lambda = -(1+\alpha)I_3\omega_3`), and the
    inverted spin is a local minimum for :math:`\lambda^2 > \alpha mgR\,mR^2/w_1`.

    Parameters
    ----------
    alpha, k, gamma : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`, broadcast.
    order : int
        Number of coefficients returned, 1 to 8.

    Returns
    -------
    ndarray, shape ``(order,) + broadcast shape``
        :math:`w_0, \dots, w_{order-1}` [1/(mR²)].

    Raises
    ------
    ValueError
        If a parameter breaks its condition.

    Examples
    --------
    >>> w0, w1, w2 = pole_series(0.3, 0.4, 0.94)
    >>> round(float(w0 * 2 * 0.4 * 1.3**2), 12)                  # w0 = 1/(2 k (1 + alpha)^2)
    1.0
    >>> bool(w1 > 0), bool(w2 > 0)                                 # the default top: no fold at the pole
    (True, True)
    """
    alpha, k, gamma = _check_ratios(alpha, k, gamma)
    if not 1 <= int(order) <= 8:
        raise ValueError(f"order must be between 1 and 8, got {order!r}")
    alpha, k, gamma = np.broadcast_arrays(alpha, k, gamma)
    # d(z) k = (1 - gamma) z^2 - 2 alpha z + alpha^2 + gamma (1 + k): its zeros bound the radius
    roots = np.stack([np.polynomial.polynomial.polyroots([a * a + g * (1 + kk), -2 * a, 1 - g])
                      if g != 1 else np.array([(a * a + g * (1 + kk)) / (2 * a), np.inf])
                      for a, kk, g in zip(alpha.ravel(), k.ravel(), gamma.ravel())]).reshape(alpha.shape + (2,))
    rho = np.minimum(CAUCHY_RADIUS, 0.5 * np.abs(roots + 1).min(axis=-1))[..., None]
    u = np.exp(2j * np.pi * np.arange(CAUCHY_POINTS) / CAUCHY_POINTS)
    vals = _Q_line(alpha[..., None], k[..., None], gamma[..., None], rho * u)
    c = np.fft.fft(vals, axis=-1) / CAUCHY_POINTS
    return np.stack([(c[..., j] / rho[..., 0]**j).real for j in range(int(order))])


def kinetic_factors(z, al, k, ga) -> tuple:
    r"""sympy: :math:`c_1, c_2` and h of :math:`\partial_z(V - U) = c_1N^2 + c_2ND` (:func:`kinetic_forms`).

    Units :math:`mR^2 = 1`; :math:`N = \lambda + h(z)D`.

    Parameters
    ----------
    z, al, k, ga : sympy.Expr
        :math:`z = \cos\theta`, α, :math:`k = I_3/(mR^2)`, :math:`\gamma = I_1/I_3` (symbols or numbers).

    Returns
    -------
    c1, c2, h : sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> z = sp.Symbol("z")
    >>> c1, c2, h = kinetic_factors(z, 4, 1, 1)          # c2 vanishes at z* = (1 + k)/alpha
    >>> c2.subs(z, sp.Rational(1, 2)), c1.subs(z, 0)
    (0, -4)
    """
    import sympy as sp

    s2 = (1 - z) * (1 + z)
    sd = sp.sqrt(ga + ((al - z) ** 2 + ga * s2) / k)
    c1 = -(al * z**2 - (al**2 + ga * k + 1) * z + al) / (ga**2 * k**2 * s2**2)
    c2 = -(1 + k - al * z) / (ga * k**2 * s2 * sd)
    return c1, c2, (al - z) / sd


@lru_cache(maxsize=None)
def _pole_series_closed_form():
    import sympy as sp

    t, al, k, ga = sp.symbols("t alpha k gamma", positive=True)
    c1, c2, h = kinetic_factors(-1 + t, al, k, ga)
    r = -sp.sqrt(ga + (al + 1) ** 2 / k) / (al + 1)
    n = 1 + r * h                                        # N / lambda on the line, n(t = 0) = 0
    n1 = sp.factor(sp.diff(n, t).subs(t, 0))
    n2 = sp.factor(sp.diff(n, t, 2).subs(t, 0) / 2)
    # c1 ~ 1/t^2 and c2 ~ 1/t cancel against n^2 and n = t (n1 + n2 t + ...)
    Qt = sp.cancel(c1 * t**2) * (n1 + n2 * t) ** 2 + sp.cancel(c2 * t) * r * (n1 + n2 * t)
    w0 = sp.factor(r**2 / (2 * k * (ga + (al + 1) ** 2 / k)))     # D^2/(2 I3 d(-1)), D = r lambda
    return w0, sp.factor(Qt.subs(t, 0)), sp.factor(sp.diff(Qt, t).subs(t, 0) / 2)


def pole_series_closed_form() -> tuple:
    r"""The coefficients :math:`w_0, w_1, w_2` of :func:`pole_series` in closed form, derived with sympy.

    On the line :math:`D = r_-\lambda` (units :math:`mR^2 = 1`, :math:`\lambda = 1`) the
    factorisation :math:`Q_z = c_1N^2 + c_2ND` of :func:`kinetic_forms` gives
    :math:`Q_z = c_1 n^2 + c_2 r n`, :math:`n = 1 + r h(z)`, :math:`n(-1) = 0`.  With
    :math:`z = -1 + t`, :math:`c_1 \propto t^{-2}` and :math:`c_2 \propto t^{-1}` cancel against
    :math:`n^2` and :math:`n`, and the Taylor coefficients :math:`n_1, n_2` of n give
    :math:`w_1 = Q_t(0)`, :math:`w_2 = Q_{tt}(0)/2`:

    .. math::

       w_1 &= \frac{(1 + \alpha + k)^2}{4k^2(1+\alpha)^2\,((1+\alpha)^2 + \gamma k)},\\
       w_2 &= \frac{(1 + \alpha + k)\,F}{8k^2(1+\alpha)^2\,((1+\alpha)^2 + \gamma k)^2},\\
       F &= (1+\alpha)\bigl[(3-\alpha)(1+\alpha) + (3+\alpha)k\bigr]\\
         &\quad - \gamma\bigl[(1+\alpha)(2 + k) - k^2\bigr].

    F is linear in γ, so :math:`w_2` changes sign at most once in γ (:func:`fold_gamma`).

    Returns
    -------
    w0, w1, w2 : sympy.Expr
        In positive symbols ``alpha, k, gamma`` [1/(mR²)]; the derivation takes about 2 s
        (cached).

    Examples
    --------
    >>> import sympy as sp
    >>> w0, w1, w2 = pole_series_closed_form()
    >>> a, k, g = sp.symbols("alpha k gamma", positive=True)
    >>> w0
    1/(2*k*(alpha + 1)**2)
    >>> F = (1 + a) * ((3 - a) * (1 + a) + (3 + a) * k) - g * ((1 + a) * (2 + k) - k**2)
    >>> sp.simplify(w2 - (1 + a + k) * F / (8 * k**2 * (1 + a)**2 * ((1 + a)**2 + g * k)**2))
    0
    """
    return _pole_series_closed_form()


def _fold_gamma_parts(alpha, k):
    """n and e of fold_gamma, gamma_fold = n/e; numpy or sympy arguments."""
    return (1 + alpha) * ((3 - alpha) * (1 + alpha) + (3 + alpha) * k), (1 + alpha) * (2 + k) - k**2


def fold_gamma_parts_symbolic() -> tuple:
    r"""The numerator n and denominator e of :math:`\gamma_{\rm fold} = n/e` (:func:`fold_gamma`) in sympy.

    Returns
    -------
    alpha, k : sympy.Symbol
        Real symbols, the same as those of :func:`ttlib.atlas.sector_forms_symbolic`.
    n, e : sympy.Expr
        :math:`n = (1+\alpha)[(3-\alpha)(1+\alpha) + (3+\alpha)k]`, :math:`e = (1+\alpha)(2+k) - k^2` [1].

    Examples
    --------
    >>> a, k, n, e = fold_gamma_parts_symbolic()
    >>> float((n / e).subs({a: 0.3, k: 0.4})) == float(fold_gamma(0.3, 0.4))
    True
    """
    import sympy as sp

    a, k = sp.symbols("alpha k", real=True)
    return (a, k, *_fold_gamma_parts(a, k))


def fold_gamma(alpha: ArrayLike, k: ArrayLike) -> NDArray:
    r"""The smallest γ = I1/I3 at which tops with this α and k have a folded surface next to the θ = π line.

    The root in γ of :math:`w_2(\alpha, k, \gamma) = 0` (:func:`pole_series_closed_form`): w₂ has the
    sign of :math:`F = n(\alpha, k) - \gamma\,e(\alpha, k)`, linear in γ, with
    :math:`n = (1+\alpha)[(3-\alpha)(1+\alpha) + (3+\alpha)k]` and :math:`e = (1+\alpha)(2+k) - k^2`, so

    .. math::

       \gamma_{\rm fold} = \begin{cases} \max(1/2,\ n/e) & e > 0,\\ \infty & e \le 0\end{cases}

    (for :math:`e \le 0`, :math:`k > 1 + \alpha` and :math:`n > 6(1+\alpha)^2 > 0`: w₂ > 0 for every γ;
    :math:`n \le 0`, possible only for α > 3, gives 1/2).  For γ > γ_fold, :math:`w_2 < 0` and the
    inverted spin becomes a local minimum at :math:`\lambda_c` by a subcritical bifurcation, while the
    global minimum of V stays in another well (up to the Maxwell point, :func:`maxwell_threshold`).
    Moreover :math:`\gamma_{\rm fold} - (1+\alpha) = (1+\alpha)[(1+k)^2 - \alpha^2]/e` where e > 0 and n/e > 1/2, so
    :math:`\gamma_{\rm fold} < 1 + \alpha` iff :math:`\alpha > 1 + k`.  Vectorised.

    Parameters
    ----------
    alpha, k : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, broadcast together.

    Returns
    -------
    ndarray
        γ of the fold [-], the broadcast shape.

    Raises
    ------
    ValueError
        If ``alpha`` or ``k`` is not finite and positive.

    Examples
    --------
    >>> g = fold_gamma(0.3, 0.4)                      # the default top's alpha and k
    >>> round(float(g), 4), bool(abs(pole_series(0.3, 0.4, g)[2]) < 1e-12)
    (2.1213, True)
    """
    alpha, k = _check_ratios(alpha, k)
    n, e = _fold_gamma_parts(alpha, k)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(e > 0, np.maximum(0.5, n / e), np.inf)
    return out[()] if out.ndim == 0 else out


def h_turning_point(alpha: ArrayLike, k: ArrayLike) -> NDArray:
    r"""The latitude :math:`z^* = (1 + k)/\alpha` where :math:`h(z) = (\alpha - z)/\sqrt{d}` turns; NaN if h is monotone.

    :math:`h'(z) = -\gamma(1 + \beta - \alpha\beta z)/d^{3/2}` (:math:`\beta = 1/k`) vanishes only at
    :math:`z^* = (1+k)/\alpha`, which lies in (−1, 1) iff :math:`\alpha > 1 + k`; then h decreases
    on :math:`[-1, z^*]` and increases on :math:`[z^*, 1]` (a minimum), some ray
    :math:`-\lambda/D \in (h(z^*), \min(h(-1), h(1)))` has two cusp latitudes, and the surface folds
    (the module docstring).  Independent of γ.

    Parameters
    ----------
    alpha, k : array_like
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, broadcast together.

    Returns
    -------
    ndarray
        :math:`z^* = \cos\theta^*` in (−1, 1), or NaN where :math:`\alpha \le 1 + k`.

    Raises
    ------
    ValueError
        If ``alpha`` or ``k`` is not finite and positive.

    Examples
    --------
    >>> float(h_turning_point(2.0, 0.5)), bool(np.isnan(h_turning_point(0.3, 0.4)))
    (0.75, True)
    """
    alpha, k = _check_ratios(alpha, k)
    out = np.where(alpha > 1.0 + k, (1.0 + k) / alpha, np.nan)
    return out[()] if out.ndim == 0 else out


@lru_cache(maxsize=None)
def _kinetic_forms_numeric():
    import sympy as sp

    z, al, k, ga = sp.symbols("z alpha k gamma", real=True)
    c1, c2, h = kinetic_factors(z, al, k, ga)
    hz = sp.diff(h, z)
    rows = [[c1, c2, sp.Integer(0)]]                            # Q_z = c1 N^2 + c2 N D
    for _ in range(2):                                          # d/dz at fixed (lambda, D): N_z = h' D
        A, B, C = rows[-1]
        rows.append([sp.diff(A, z), 2 * A * hz + sp.diff(B, z), B * hz + sp.diff(C, z)])
    return sp.lambdify((z, al, k, ga), rows, "numpy")


def kinetic_forms(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, z: ArrayLike) -> NDArray:
    r""":math:`Q_z, Q_{zz}, Q_{zzz}` at each z as quadratic forms in :math:`(N, D)`, :math:`N = \lambda + h(z)D`.

    Q is the kinetic part of V (:math:`V = U + \lambda^2 Q`, here written for the pair (λ, D)
    itself: :math:`V - U` is a quadratic form in (λ, D) with z-dependent coefficients,
    :func:`ttlib.potential.V_coefficients`).  Its z-derivative factorises,

    .. math::

       \partial_z(V - U) &= c_1 N^2 + c_2 N D = N\,(c_1 N + c_2 D),\\
       c_1 &= -\frac{\alpha z^2 - (1 + \alpha^2 + \gamma k)z + \alpha}{\gamma^2k^2(1-z^2)^2},\\
       c_2 &= -\frac{1 + k - \alpha z}{\gamma k^2 (1-z^2)\sqrt{d}}

    (units :math:`mR^2 = 1`; the :math:`D^2` term vanishes identically because
    :math:`k_3' + k_2 q' = 0` for the :func:`ttlib.potential.n_form` coefficients, which is statement
    (ii) of the cusp proposition: :math:`\partial_z(V - U) = 0` wherever N = 0).  The second and third
    derivatives are sympy derivatives of this, re-expressed in (N, D) at the same z (a change of basis
    of the pair (λ, D) that is regular at every z and keeps the coefficients accurate next to the poles).

    Parameters
    ----------
    alpha, k, gamma : float
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`.
    z : array_like
        :math:`\cos\theta` in (−1, 1).

    Returns
    -------
    ndarray, shape ``(3, 3) + z.shape``
        ``[j, :]`` the coefficients :math:`(N^2, ND, D^2)` of :math:`\partial_z^{j+1}(V - U)`
        [1/(mR²)]; ``[0, 2]`` is 0.

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| \ge 1`.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> from ttlib.potential import dV_dz, h_ratio
    >>> F = kinetic_forms(0.3, 0.4, 0.94, 0.2)
    >>> D, lam = 1e-4, 3e-4
    >>> N = lam + float(h_ratio(top, 0.2)) * D
    >>> Qz = (F[0, 0] * N**2 + F[0, 1] * N * D) / (top.m * top.R**2)
    >>> bool(abs(Qz - (dV_dz(top, 0.2, D, lam) + top.alpha * top.mgR)) < 1e-12 * abs(Qz))
    True
    """
    alpha, k, gamma = (float(x) for x in _check_ratios(alpha, k, gamma))
    z = np.asarray(check_finite("z", z), dtype=float)
    if np.any(np.abs(z) >= 1):
        raise ValueError("z must lie in (-1, 1)")
    rows = _kinetic_forms_numeric()(z, alpha, k, gamma)
    return np.array([[np.broadcast_to(np.asarray(c, float), z.shape) for c in row] for row in rows])


def _form_roots(a, b, c):
    """Angles ψ in (0, π] of the roots of a cos²ψ + b cosψ sinψ + c sin²ψ (NaN where none)."""
    disc = b * b - 4 * a * c
    sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
    with np.errstate(divide="ignore", invalid="ignore"):
        q = -0.5 * (b + np.copysign(sq, b))
        u = np.stack([q / a, c / q], axis=-1)                   # cot ψ = N/D of the roots
    psi = np.arctan2(1.0, u)
    psi[..., 0] = np.where(a == 0, np.pi, psi[..., 0])          # a = 0: D = 0 is a root
    return np.where(np.isfinite(u) | (a == 0)[..., None], psi, np.nan)


def fold_witness(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, z: ArrayLike) -> NDArray:
    r"""Whether some ray (D : λ) has :math:`Q_z > 0` and :math:`Q_{zz} < 0` at the latitude z.

    The criterion of the two-well proposition of the folds chapter, decided exactly in the
    direction: at fixed z, :math:`Q_z` and :math:`Q_{zz}` are binary quadratic forms in (N, D)
    (:func:`kinetic_forms`), whose signs can change only at their (at most four) roots on the
    circle of directions :math:`(N, D) = (\cos\psi, \sin\psi)`; both are evaluated between
    consecutive roots.  A top is folded iff the witness holds at some z (the folds chapter).

    Parameters
    ----------
    alpha, k, gamma : float
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`.
    z : array_like
        :math:`\cos\theta` in (−1, 1).

    Returns
    -------
    ndarray of bool, the shape of ``z``

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| \ge 1`.

    Examples
    --------
    >>> z = FOLD_SCAN_Z
    >>> bool(fold_witness(0.3, 0.4, 0.94, z).any()), bool(fold_witness(0.3, 0.4, 5.0, z).any())
    (False, True)
    """
    F = kinetic_forms(alpha, k, gamma, z)
    ang = np.sort(np.concatenate([_form_roots(*F[0]), _form_roots(*F[1]),
                                  np.full(F.shape[2:] + (1,), np.pi)], axis=-1), axis=-1)
    # midpoints of consecutive angles (NaNs sort last), and of the last one and the first + π
    mids = 0.5 * (ang + np.concatenate([ang[..., 1:], np.full(ang.shape[:-1] + (1,), np.nan)], axis=-1))
    n_ang = np.sum(np.isfinite(ang), axis=-1)
    last = np.take_along_axis(ang, (n_ang - 1)[..., None], axis=-1)[..., 0]
    mids[..., -1] = 0.5 * (last + ang[..., 0] + np.pi)
    Nn, Dd = np.cos(mids), np.sin(mids)

    def form(j):
        return F[j, 0][..., None] * Nn**2 + F[j, 1][..., None] * Nn * Dd + F[j, 2][..., None] * Dd**2
    return np.any((form(0) > 0) & (form(1) < 0), axis=-1)


#: the z grid of :func:`fold_scan`: 4001 uniform points on [−0.99, 0.99] and 80 geometric ones
#: towards each pole, from 1 − |z| = 0.01 down to 1e-8
FOLD_SCAN_Z: NDArray = np.unique(np.concatenate([
    -1 + np.geomspace(1e-8, 0.01, 80), np.linspace(-0.99, 0.99, 4001), 1 - np.geomspace(1e-8, 0.01, 80)]))


def fold_scan(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, z: ArrayLike | None = None) -> bool:
    r"""Whether :func:`fold_witness` holds somewhere on a z grid: the two-well criterion, scanned.

    Independent of the mechanisms of :func:`is_folded` (it tests the criterion itself, exactly in
    the direction of (D, λ), on the grid in z).  It can miss only folds whose witness set lies
    between grid points: next to a pole closer than 1e-8 in z, or in a gap of the grid.

    Parameters
    ----------
    alpha, k, gamma : float
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`.
    z : array_like, optional
        The grid, in (−1, 1); default :data:`FOLD_SCAN_Z`.

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| \ge 1`.

    Examples
    --------
    >>> fold_scan(0.3, 0.4, 0.94), fold_scan(2.0, 0.3, 1.0)
    (False, True)
    """
    return bool(fold_witness(alpha, k, gamma, FOLD_SCAN_Z if z is None else z).any())


def is_folded(top: "TippeTop") -> bool:
    r"""Whether the minimal surface of the top folds by one of the two proved mechanisms.

    True iff :math:`\gamma > ` :func:`fold_gamma` (α, k) (at the inverted pole) or
    :math:`\alpha > 1 + k` (two cusp latitudes, :func:`h_turning_point`).  Both are sufficient
    (proved in the module docstring).  That they are also necessary is proved up to one inequality
    in (α, k), :func:`ttlib.atlas.fold_gamma_margin` ≥ 0, which is checked, not proved
    (:mod:`ttlib.atlas.fold_criterion`); :func:`fold_scan`, which tests the two-well criterion
    directly, agrees with it on every top sampled (the module docstring gives the ranges).

    Parameters
    ----------
    top : TippeTop

    Returns
    -------
    bool

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP, TippeTop
    >>> is_folded(DEFAULT_TOP)
    False
    >>> is_folded(TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=5.0))
    True
    """
    k = 1.0 / top.beta
    return bool(top.gamma > fold_gamma(top.alpha, k) or top.alpha > 1.0 + k)


def maxwell_threshold(top: "TippeTop", pole: int, lam_c: float, n: int = 241) -> float:
    r"""The |λ| from which on the vertical rotation at the pole is the *global* minimum of V [kg m²/s].

    Above the local threshold ``lam_c`` (:func:`ttlib.atlas.pole_threshold` without folds) the
    pole is a local minimum.  If another well is lower there (a folded surface), the vertical
    rotation joins the minimal surface only where both wells have equal energy (a Maxwell
    point): the last root of :math:`V(\text{pole}) - \min_{\text{other wells}} V` on the line
    :math:`D = r_\pm\lambda`, bracketed by comparing V(pole) with :func:`ttlib.atlas.minimal_surface`
    on ``n`` geometric values of λ from
    :math:`\lambda_c(1 + 10^{-6})` to :math:`10^4\lambda_c` and refined by ``brentq``.
    ``lam_c`` itself if the pole is the global minimum on all of them; ``inf`` if it is not at
    the largest (the other well stays lower as λ → ∞).

    Parameters
    ----------
    top : TippeTop
    pole : {+1, -1}
    lam_c : float
        The local threshold [kg m²/s], positive and finite.
    n : int
        Number of λ samples, at least 10.

    Returns
    -------
    float
        [kg m²/s].
    """
    from scipy.optimize import brentq

    from .surface import local_minima, minimal_surface

    if not (np.isfinite(lam_c) and lam_c > 0):
        raise ValueError(f"lam_c must be positive and finite, got {lam_c!r}")
    r = P.vertical_ratio(top, pole)
    th_pole = 0.0 if pole == 1 else np.pi

    def gap(lam):
        E_pole = float(P.V_theta(top, th_pole, r * lam, lam))
        others = [E for E, th in local_minima(top, r * lam, lam) if abs(th - th_pole) > 1e-6]
        scale = top.mgR + abs(E_pole)
        return (E_pole - min(others)) / scale if others else -1.0

    lams = lam_c * (1.0 + np.geomspace(1e-6, 1e4, int(n)))
    E_min, _ = minimal_surface(top, r * lams, lams)
    E_pole = P.V_theta(top, np.full(lams.shape, th_pole), r * lams, lams)
    off = np.flatnonzero(E_pole > E_min + 1e-12 * (top.mgR + np.abs(E_min)))
    if off.size == 0:
        return float(lam_c)
    j = off[-1]
    if j == lams.size - 1:
        return float("inf")
    return float(brentq(gap, lams[j], lams[j + 1], xtol=1e-15 * lams[j], rtol=1e-14))
