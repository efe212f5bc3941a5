r"""The two-well criterion of the folds in closed form, latitude by latitude.

:mod:`ttlib.atlas.folds` reduces the folds to the criterion: some direction of (λ, D) has
:math:`Q_z > 0 > Q_{zz}` at some z (:func:`ttlib.atlas.fold_witness`), where
:math:`Q_z = \partial_z(V - U) = N G`, :math:`G = c_1N + c_2D` (:func:`ttlib.atlas.kinetic_forms`).
At a fixed z with :math:`c_2 \ne 0` (every z unless :math:`\alpha > 1 + k`), (N, G) is a basis of
the pair (λ, D), and

.. math::

   Q_{zz} = A N^2 + B NG + C G^2,\qquad
   A = c_1' - \frac{c_1(c_1h' + c_2')}{c_2},\quad B = \frac{c_2'}{c_2},\quad C = \frac{h'}{c_2},

which are rational in z (:func:`sector_forms_symbolic`).  In units :math:`mR^2 = 1`, with

.. math::

   L = 1 + k - \alpha z,\quad E = k\,d = (\alpha - z)^2 + \gamma(1 + k - z^2),\quad
   K = \alpha^2 + (\gamma - 1)(1 + k),

.. math::

   P &= (\alpha z - 1)^3 + k\bigl[\alpha(\gamma - 1)z^3 + 3\alpha z - \alpha^2 - \gamma(1 + k) - 1\bigr]
      = -LE - (1 - z^2)K(\alpha z - 1),\\
   A &= \frac{-P}{\gamma^2k^2(1 - z^2)^3 L},\qquad
   B = -\frac{X}{1 - z^2},\qquad C = \frac{\gamma^2k^2(1 - z^2)}{E},\\
   X &= -2z + (1 - z^2)\frac{K(\alpha - z)}{LE},\qquad
   Y = (1 - z^2)^2 AC = \frac{-P}{LE} = 1 + (1 - z^2)\frac{K(\alpha z - 1)}{LE}.

Since Q_zz is even and :math:`Q_z > 0` is the pair of open quadrants NG > 0, and C > 0, the
criterion holds at z iff :math:`A < 0`, or :math:`B < 0` and :math:`B^2 > 4AC`
(:func:`closed_form_witness`); for :math:`\alpha < 1 + k`, where A > 0 everywhere (below), that is
:math:`X > 2\sqrt{Y}`.  Proved from these forms (the folds chapter):

* **no double zero of** :math:`c_1N + c_2D`: for :math:`\alpha \le 1 + k`, P < 0 on [−1, 1]
  (:func:`double_zero_polynomial`), so A > 0, and on every ray :math:`\partial_z G = AN \ne 0`
  wherever G = 0 (N ≠ 0 there off the lines of the vertical rotations);
* **no fold at θ = 0**: for :math:`\alpha < 1 + k`, X is continuous on [−1, 1] with X(1) = −2, so
  B > 0 and the criterion fails next to z = 1, uniformly on compact sets of such tops;
* **the fold at θ = π recovered**: X(−1) = 2 = 2√Y(−1), and the sign of
  :math:`2\sqrt{Y} - X` next to z = −1 is that of F = n − γe of :func:`ttlib.atlas.fold_gamma`.

* **one zero of** :math:`Q_z` **per ray**: for :math:`\alpha < 1 + k` every zero of
  :math:`Q_z = NG` on a ray is a zero of N, where :math:`Q_{zz} = CG^2 > 0`, or of G, where
  :math:`Q_{zz} = AN^2 > 0` (N = G = 0 only at λ = D = 0), so it is crossed upwards, and there is
  exactly one;
* **monotone in γ**: X and Y depend on z, α and :math:`w = K/(LE)` only,
  :math:`X = -2z + (1 - z^2)(\alpha - z)w`, :math:`Y = 1 + (1 - z^2)(\alpha z - 1)w`, so the criterion at z
  is :math:`\chi(z, \alpha, w) = 2\sqrt{Y} - X < 0` (:func:`latitude_margin`), concave in w with
  :math:`\chi(z, \alpha, 0) = 2(1 + z) > 0`; and :math:`\partial w/\partial\gamma = L/E^2 > 0`;
* **no witness where K ≤ 0 or z ≥ α** (α < 1 + k): for w ≥ 0 and z ≥ α, X ≤ −2z < 0.  For
  w < 0 (K < 0, so γ < 1): where z < α, X < −2z, which is negative for z > 0 and at most
  2 ≤ 2√Y for z ≤ 0 (Y ≥ 1 there); where z > α (α < 1, Y ≥ 1),
  :math:`X < (1 - z^2)(1 - \alpha z)|w| \le \frac{1-\gamma}{\gamma}\,\frac{1 - \alpha z}{1 + k - \alpha z}\,
  \frac{(1 + k)(1 - z^2)}{1 + k - z^2} \le \frac{1}{1 + k} < 2 \le 2\sqrt{Y}` (using
  :math:`|K| \le (1-\gamma)(1+k)`, :math:`E \ge \gamma(1 + k - z^2)`, γ ≥ 1/2 and
  :math:`c/(c + k) \le 1/(1 + k)` for c ≤ 1).

The remaining statement, that :math:`\chi` has no interior double zero (an interior degenerate cusp)
when α < 1 + k and γ < fold_gamma, is by the last two points a statement in (α, k) alone:
χ ≥ 0 on (−1, 1) at the w of γ = fold_gamma (where e > 0), or of γ → ∞ (where e ≤ 0)
(:func:`fold_gamma_margin`); every smaller γ then has w in [0, that w] or w < 0.  It is proved by
the positivity certificate of :mod:`ttlib.atlas.fold_certificate`.
"""
from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..validation import check_finite
from .folds import fold_gamma, kinetic_factors

__all__ = ["sector_forms_symbolic", "SectorForms", "sector_forms", "closed_form_witness",
           "double_zero_polynomial", "latitude_margin", "fold_gamma_margin"]


def _P(z, al, k, ga):
    """P of the module docstring; numpy or sympy arguments."""
    return (al * z - 1) ** 3 + k * (al * (ga - 1) * z**3 + 3 * al * z - al**2 - ga * (1 + k) - 1)


def _closed_forms(z, al, k, ga) -> dict:
    """L, E, K, P, A, B, C, X, Y of the module docstring (units mR² = 1); numpy or sympy arguments."""
    s2 = (1 - z) * (1 + z)
    L = 1 + k - al * z
    E = (al - z) ** 2 + ga * (1 + k - z**2)
    K = al**2 + (ga - 1) * (1 + k)
    P = _P(z, al, k, ga)
    w = K / (L * E)
    X = -2 * z + s2 * (al - z) * w
    return {"L": L, "E": E, "K": K, "w": w, "P": P, "A": -P / (ga**2 * k**2 * s2**3 * L), "B": -X / s2,
            "C": ga**2 * k**2 * s2 / E, "X": X, "Y": -P / (L * E)}


@lru_cache(maxsize=None)
def _sector_forms_symbolic():
    import sympy as sp

    z, al, k, ga = sp.symbols("z alpha k gamma", real=True)
    c1, c2, h = kinetic_factors(z, al, k, ga)
    hz = sp.diff(h, z)
    derived = {"A": sp.diff(c1, z) - c1 * (c1 * hz + sp.diff(c2, z)) / c2,
               "B": sp.diff(c2, z) / c2, "C": hz / c2}
    return (z, al, k, ga), derived, _closed_forms(z, al, k, ga)


def sector_forms_symbolic() -> tuple:
    r"""The coefficients of :math:`Q_{zz} = AN^2 + BNG + CG^2` in sympy, derived and in closed form.

    Derived: :math:`A, B, C` from :math:`c_1, c_2, h` (:func:`ttlib.atlas.kinetic_factors`) by
    :math:`\partial_z(NG) = N_zG + NG_z` with :math:`N_z = h'D`, :math:`D = (G - c_1N)/c_2`.
    Closed form: the module docstring's L, E, K, w, P, A, B, C, X, Y.  The two agree
    (``tests/test_fold_criterion.py::test_closed_forms_are_the_derived_coefficients``).

    Returns
    -------
    symbols : tuple of sympy.Symbol
        ``(z, alpha, k, gamma)``, real.
    derived : dict
        ``"A", "B", "C"`` as derived.
    closed : dict
        ``"L", "E", "K", "w", "P", "A", "B", "C", "X", "Y"`` in closed form [units mR² = 1].

    Examples
    --------
    >>> import sympy as sp
    >>> (z, a, k, g), derived, closed = sector_forms_symbolic()
    >>> sp.factor(closed["X"].subs(z, 1)), sp.factor(closed["Y"].subs(z, -1))
    (-2, 1)
    """
    return _sector_forms_symbolic()


class SectorForms(NamedTuple):
    """Closed forms of :func:`sector_forms` at each z (units mR² = 1).

    Parameters
    ----------
    A, B, C : ndarray
        The coefficients of :math:`Q_{zz} = AN^2 + BNG + CG^2` [1/(mR²)].
    P : ndarray
        The cubic whose sign is that of −A where L > 0 (:func:`double_zero_polynomial`) [1].
    X, Y : ndarray
        :math:`X = -(1 - z^2)B`, :math:`Y = (1 - z^2)^2AC` [1].
    w : ndarray
        :math:`K/(LE)` [1].
    """

    A: NDArray
    B: NDArray
    C: NDArray
    P: NDArray
    X: NDArray
    Y: NDArray
    w: NDArray


def _checked(alpha, k, gamma, z, closed: bool = False):
    """The parameters as arrays, validated; z in (−1, 1), or in [−1, 1] if ``closed``."""
    alpha, k, gamma, z = (np.asarray(check_finite(n, v), dtype=float)
                          for n, v in (("alpha", alpha), ("k", k), ("gamma", gamma), ("z", z)))
    if np.any(alpha <= 0):
        raise ValueError("alpha must be positive")
    if np.any(k <= 0):
        raise ValueError("k = I3/(m R^2) must be positive")
    if np.any(gamma < 0.5):
        raise ValueError("gamma = I1/I3 must be at least 1/2 (I3 <= 2 I1)")
    if closed and np.any(np.abs(z) > 1):
        raise ValueError("z must lie in [-1, 1]")
    if not closed and np.any(np.abs(z) >= 1):
        raise ValueError("z must lie in (-1, 1)")
    return alpha, k, gamma, z


def sector_forms(alpha: float, k: float, gamma: float, z: ArrayLike) -> SectorForms:
    r"""A, B, C of :math:`Q_{zz} = AN^2 + BNG + CG^2` and the polynomials P, X, Y at each z.

    The closed forms of the module docstring, vectorised in z.  Where
    :math:`L = 1 + k - \alpha z = 0` (:math:`z = z^*`, only if :math:`\alpha > 1 + k`) (N, G) is no
    basis and A, B, X, Y are infinite there.

    Parameters
    ----------
    alpha, k, gamma : float
        :math:`\alpha > 0`, :math:`k = I_3/(mR^2) > 0`, :math:`\gamma = I_1/I_3 \ge 1/2`.
    z : array_like
        :math:`\cos\theta` in (−1, 1).

    Returns
    -------
    SectorForms
        Arrays of the shape of z [A, B, C in 1/(mR²) per the powers of N, G; P, X, Y, w: 1].

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| \ge 1`.

    Examples
    --------
    X tends to 2 at z = −1 and to −2 at z = 1:

    >>> f = sector_forms(0.3, 0.4, 0.94, [-0.999999, 0.999999])
    >>> [round(float(x), 4) for x in f.X], bool(np.all(f.A > 0) and np.all(f.P < 0))
    ([2.0, -2.0], True)
    """
    alpha, k, gamma, z = _checked(alpha, k, gamma, z)
    alpha, k, gamma = float(alpha), float(k), float(gamma)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = _closed_forms(z, alpha, k, gamma)
    return SectorForms(*(np.asarray(f[n], dtype=float) for n in SectorForms._fields))


def closed_form_witness(alpha: float, k: float, gamma: float, z: ArrayLike) -> NDArray:
    r"""Whether some direction has :math:`Q_z > 0 > Q_{zz}` at z, from the closed forms.

    True iff :math:`A < 0`, or :math:`B < 0` and :math:`B^2 > 4AC` (the module docstring); the same
    criterion as :func:`ttlib.atlas.fold_witness`, which searches the directions instead.  At
    :math:`z = z^*` (L = 0) it answers True: there :math:`\alpha > 1 + k` and the top is folded by the
    cusp mechanism.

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
    >>> z = np.linspace(-0.999, 0.999, 2001)
    >>> bool(closed_form_witness(0.3, 0.4, 0.94, z).any()), bool(closed_form_witness(0.3, 0.4, 5.0, z).any())
    (False, True)
    """
    f = sector_forms(alpha, k, gamma, z)
    with np.errstate(invalid="ignore"):
        out = (f.A < 0) | ((f.B < 0) & (f.B**2 > 4 * f.A * f.C))
    return out | ~np.isfinite(f.A)


def double_zero_polynomial(alpha: ArrayLike, k: ArrayLike, gamma: ArrayLike, z: ArrayLike) -> NDArray:
    r"""P(z), whose sign decides whether :math:`G = c_1N + c_2D` can have a double zero at z.

    On a ray, where G = 0 and N ≠ 0, :math:`\partial_z G = AN` with
    :math:`A = -P/(\gamma^2k^2(1 - z^2)^3 L)`, so a double zero needs P = 0 (or L = 0).  **For**
    :math:`\alpha < 1 + k` **, P < 0 on [−1, 1]**: write
    :math:`P = P_0 + \gamma k(\alpha z^3 - 1 - k)`, :math:`P_0 = (\alpha z - 1)^3 - k\,p(z)`,
    :math:`p = \alpha z^3 - 3\alpha z + \alpha^2 + 1`.  The γ term is negative, as
    :math:`\alpha z^3 \le \alpha < 1 + k`.  p decreases (:math:`p' = 3\alpha(z^2 - 1) \le 0`) to
    :math:`p(1) = (\alpha - 1)^2 \ge 0`.  Where :math:`\alpha z \le 1`, :math:`P_0 \le 0`.  Where
    :math:`\alpha z > 1` (so α > 1), :math:`0 < \alpha z - 1 \le \alpha - 1 < k`, so
    :math:`(\alpha z - 1)^3 < k(\alpha z - 1)^2 \le k(\alpha - 1)^2 \le k\,p(z)` and again
    :math:`P_0 < 0`.  (At :math:`\alpha = 1 + k`, :math:`P(1) = 0`.)

    Parameters
    ----------
    alpha, k, gamma : array_like
        :math:`\alpha > 0`, :math:`k > 0`, :math:`\gamma \ge 1/2`, broadcast with z.
    z : array_like
        :math:`\cos\theta` in [−1, 1].

    Returns
    -------
    ndarray
        P [1], the broadcast shape.

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| > 1`.

    Examples
    --------
    >>> z = np.linspace(-1, 1, 5)
    >>> bool(np.all(double_zero_polynomial(0.3, 0.4, 5.0, z) < 0))       # alpha < 1 + k
    True
    >>> bool(np.any(double_zero_polynomial(3.0, 0.4, 1.0, z) > 0))       # alpha > 1 + k
    True
    """
    alpha, k, gamma, z = _checked(alpha, k, gamma, z, closed=True)
    out = np.asarray(_P(z, alpha, k, gamma), dtype=float)
    return out[()] if out.ndim == 0 else out


def latitude_margin(alpha: float, z: ArrayLike, w: ArrayLike) -> NDArray:
    r"""The margin :math:`\chi = 2\sqrt{Y} - X` of the criterion at z, as a function of :math:`w = K/(LE)`.

    :math:`X = -2z + (1 - z^2)(\alpha - z)w`, :math:`Y = 1 + (1 - z^2)(\alpha z - 1)w` (the module
    docstring).  For :math:`\alpha < 1 + k` the criterion holds at z iff :math:`\chi < 0`; at the w
    of a top Y > 0 (:func:`double_zero_polynomial`).  Concave in w, :math:`\chi(w = 0) = 2(1 + z)`.

    Parameters
    ----------
    alpha : float
        :math:`\alpha > 0`.
    z : array_like
        :math:`\cos\theta` in [−1, 1].
    w : array_like
        :math:`K/(LE)`, broadcast with z, with :math:`Y \ge 0`.

    Returns
    -------
    ndarray
        χ [1], the broadcast shape.

    Raises
    ------
    ValueError
        If α ≤ 0, |z| > 1, or Y < 0.

    Examples
    --------
    >>> f = sector_forms(0.3, 0.4, 5.0, [-0.999, 0.0])                 # folded at the pole
    >>> [bool(m < 0) for m in latitude_margin(0.3, [-0.999, 0.0], f.w)]
    [True, False]
    """
    alpha = float(check_finite("alpha", alpha))
    if alpha <= 0:
        raise ValueError("alpha must be positive")
    z, w = np.broadcast_arrays(np.asarray(check_finite("z", z), dtype=float),
                               np.asarray(check_finite("w", w), dtype=float))
    if np.any(np.abs(z) > 1):
        raise ValueError("z must lie in [-1, 1]")
    s2 = (1 - z) * (1 + z)
    Y = 1 + s2 * (alpha * z - 1) * w
    if np.any(Y < 0):
        raise ValueError("w must keep Y = 1 + (1 - z^2)(alpha z - 1) w >= 0")
    out = 2 * np.sqrt(Y) - (-2 * z + s2 * (alpha - z) * w)
    return out[()] if out.ndim == 0 else out


def fold_gamma_margin(alpha: float, k: float, z: ArrayLike) -> NDArray:
    r"""The margin χ at each z of the top with this α, k and the largest unfolded γ (fold_gamma, or γ → ∞).

    With :math:`\gamma_f` = :func:`ttlib.atlas.fold_gamma` (α, k) = n/e where e > 0, w is
    :math:`K/(LE)` at :math:`\gamma = \gamma_f`; where e ≤ 0, its limit
    :math:`(1 + k)/(L(1 + k - z^2))` as γ → ∞.  Since w increases with γ and χ is concave in w
    (the module docstring), **the tops (α, k, γ) with γ below** :math:`\gamma_f` **are all unfolded iff
    this margin is ≥ 0 on (−1, 1)**.  It vanishes at z = −1 with zero slope (F = 0 there).

    Parameters
    ----------
    alpha, k : float
        :math:`0 < \alpha < 1 + k` (then n/e > 1 + α where e > 0, by the identity of
        :func:`ttlib.atlas.fold_gamma`).
    z : array_like
        :math:`\cos\theta` in (−1, 1).

    Returns
    -------
    ndarray
        χ [1], the shape of z.

    Raises
    ------
    ValueError
        If a parameter breaks its condition or :math:`|z| \ge 1`.

    Examples
    --------
    >>> z = np.linspace(-0.999, 0.999, 1999)
    >>> bool(fold_gamma_margin(0.3, 0.4, z).min() >= 0), bool(fold_gamma_margin(0.3, 3.0, z).min() >= 0)
    (True, True)
    """
    alpha, k, _, z = _checked(alpha, k, 0.5, z)
    alpha, k = float(alpha), float(k)
    if alpha >= 1 + k:
        raise ValueError("alpha must be below 1 + k (beyond it the top folds by the cusp mechanism)")
    g_f = float(fold_gamma(alpha, k))                 # n/e (> 1 + alpha) where e > 0, inf where e <= 0
    L = 1 + k - alpha * z
    if np.isfinite(g_f):
        w = _closed_forms(z, alpha, k, g_f)["w"]
    else:
        w = (1 + k) / (L * (1 + k - z**2))
    return latitude_margin(alpha, z, w)
