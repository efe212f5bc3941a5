r"""The proof that no third fold mechanism exists: a positivity certificate of the fold-margin inequality.

:mod:`ttlib.atlas.fold_criterion` reduces "no interior degenerate cusp" for :math:`\alpha < 1 + k` to
one inequality in (α, k): the margin :math:`\chi = 2\sqrt{Y} - X` (:func:`ttlib.atlas.latitude_margin`)
is ≥ 0 on (−1, 1) at the w of :math:`\gamma_f = n/e` (:func:`ttlib.atlas.fold_gamma`) where e > 0,
and at the limit :math:`w_\infty = (1 + k)/(L(1 + k - z^2))` of γ → ∞ where e ≤ 0
(:func:`ttlib.atlas.fold_gamma_margin`).  This module proves it.

**Reduction to polynomials.**  Y > 0 at every top (P < 0, :func:`ttlib.atlas.double_zero_polynomial`),
so χ ≥ 0 wherever X ≤ 0, or wherever :math:`4Y - X^2 \ge 0` (then :math:`2\sqrt Y \ge |X|`).  With
:math:`s_2 = 1 - z^2`,

.. math::

   4Y - X^2 = s_2\,Q,\qquad Q = 4 - 4w(1 - 2\alpha z + z^2) - s_2(\alpha - z)^2w^2 .

Where e > 0, :math:`eK = (1 + \alpha + k)^3 > 0` at :math:`\gamma_f`, so :math:`w = (1+\alpha+k)^3/(L\tilde E)`
with :math:`\tilde E = eE = e(\alpha - z)^2 + n(1 + k - z^2) > 0`, and
:math:`R = Q\,(L\tilde E)^2 = (1 + z)\,S(z, \alpha, k)` with S a quintic in z with integer coefficients
(:func:`margin_polynomials`; the factor 1 + z is the pole fold, F = 0 at :math:`\gamma_f`).  Where e ≤ 0,
:math:`R_\infty = Q\,(L(1 + k - z^2))^2` at :math:`w_\infty`.  So χ ≥ 0 at z wherever S ≥ 0 (e > 0),
resp. :math:`R_\infty \ge 0` (e ≤ 0), or X ≤ 0.

**Where X ≤ 0.**  w increases with γ (∂w/∂γ = L/E² > 0), so :math:`w < w_\infty`, and
:math:`w_\infty` decreases in k.  For α < 1 (any k > 0), :math:`w_\infty < 1/((1 - \alpha z)(1 - z^2))` and
:math:`X < (2\alpha z^2 - 3z + \alpha)/(1 - \alpha z)`, whose numerator is negative at z = α/2 and at
z = α (values :math:`\alpha(\alpha^2 - 1)/2` and :math:`2\alpha(\alpha^2 - 1)`) and convex, so X < 0 on
[α/2, α); on [α, 1), X ≤ −2z < 0.  For α ≥ 1 (k > α − 1), :math:`w_\infty \le 1/((1 - z)(\alpha - z^2))` and
:math:`X \le -(1 - z)(2z^2 + z - \alpha)/(\alpha - z^2) \le 0` for z ≥ :math:`z_1 = (\sqrt{1 + 8\alpha} - 1)/4`;
:math:`z_1` is concave in α with tangent :math:`(2\alpha + 1)/6` at α = 1, so X ≤ 0 on
[(2α + 1)/6, 1).  Together: X ≤ 0 on [ζ(α), 1) with ζ = :func:`margin_cut`.

**The certificate** (``CERTIFICATE_CASES``, :func:`positivity_certificate`).  Four cases cover every
α < 1 + k.  In each, a rational substitution maps the positive orthant of new variables onto the case's
domain of (z, α, k), and the polynomial times a positive denominator has only non-negative integer
coefficients, so it is ≥ 0 there (and by continuity on the closure):

* A: e > 0 or not, 0 < α < 1, z ∈ [−1, α/2): S with α = u/(1+u), z = −1 + (1 + α/2) t/(1+t);
* B1: 1 ≤ α ≤ 2, k > α − 1, z ∈ [−1, (2α+1)/6): S with α = 1 + 1/(1+u), k = α − 1 + c,
  z = −1 + (2α+7)/6 · t/(1+t);
* B2: α ≥ 2, k > α − 1, z ∈ [−1, 1): S with α = 2 + b, k = α − 1 + c, z = −1 + 2t/(1+t);
* C: e ≤ 0 (then k > 2 and :math:`\alpha \le c(3+c)/(4+c)` with k = 2 + c), z ∈ [−1, 1): :math:`R_\infty`
  with α = c(3+c)/((4+c)(1+v)), z = −1 + 2t/(1+t).

S ≥ 0 in A, B1, B2 is proved regardless of the sign of e.  With X ≤ 0 on [ζ, 1) this gives χ ≥ 0 on
(−1, 1) for every α < 1 + k: **there is no third fold mechanism.**  (S itself is negative at some z > ζ,
e.g. α = 1, k = 0.005, z = 0.8, where X < 0.)
"""
from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..validation import check_finite
from .fold_criterion import sector_forms_symbolic
from .folds import fold_gamma_parts_symbolic

__all__ = ["margin_polynomials", "margin_cut", "CertificateCase", "CERTIFICATE_CASES",
           "positivity_certificate"]


@lru_cache(maxsize=None)
def _margin_polynomials():
    import sympy as sp

    (z, al, k, ga), _, c = sector_forms_symbolic()
    _al, _k, n, e = fold_gamma_parts_symbolic()
    n, e = (x.subs({_al: al, _k: k}) for x in (n, e))
    L = c["L"]
    Et = sp.expand(sp.cancel(e * c["E"].subs(ga, n / e)))                 # e E at gamma_f, a polynomial
    Kt = sp.factor(sp.cancel(e * c["K"].subs(ga, n / e)))      # e K at gamma_f = (1 + alpha + k)^3
    quad = 1 - 2 * al * z + z**2

    def R_of(LE, Kn):          # Q (LE)^2 with w = Kn/LE
        return sp.expand(4 * LE**2 - 4 * Kn * LE * quad - (1 - z**2) * (al - z) ** 2 * Kn**2)

    R = R_of(L * Et, Kt)
    S, rem = sp.div(sp.Poly(R, z), sp.Poly(1 + z, z))
    if not rem.is_zero:                                        # pragma: no cover - an identity
        raise ArithmeticError("R is not divisible by 1 + z")
    R_inf = R_of(L * (1 + k - z**2), 1 + k)
    return {"symbols": (z, al, k), "n": n, "e": e, "eE": Et, "eK": Kt, "R": R, "S": S.as_expr(),
            "R_inf": R_inf, "TX": sp.expand(-2 * z * L * Et + (1 - z**2) * (al - z) * Kt)}


def margin_polynomials() -> dict:
    r"""The polynomials of the certificate, in sympy (units mR² = 1).

    Returns
    -------
    dict
        ``"symbols"`` (z, α, k); ``"n"``, ``"e"`` of :math:`\gamma_f = n/e`; ``"eE"`` =
        :math:`\tilde E = eE` and ``"eK"`` = :math:`eK = (1 + \alpha + k)^3` at :math:`\gamma_f`;
        ``"R"`` = :math:`Q(L\tilde E)^2` at :math:`\gamma_f`; ``"S"`` = R/(1 + z), a quintic in z;
        ``"R_inf"`` = :math:`Q(L(1 + k - z^2))^2` at :math:`w_\infty`; ``"TX"`` = :math:`X L\tilde E`
        (the sign of X where e > 0).

    Examples
    --------
    >>> import sympy as sp
    >>> p = margin_polynomials()
    >>> z, a, k = p["symbols"]
    >>> p["eK"], sp.degree(p["S"], z)
    ((alpha + k + 1)**3, 5)
    >>> sp.factor(p["S"].subs(z, -1))
    6*(alpha + 1)**2*(-3*alpha + 5*k + 5)*(alpha + k + 1)**5
    """
    return _margin_polynomials()


def margin_cut(alpha: ArrayLike) -> NDArray:
    r"""The latitude ζ(α) from which on X ≤ 0 at every top with this α and α < 1 + k (so χ ≥ 0 there).

    ζ = α/2 for α < 1, (2α + 1)/6 for 1 ≤ α ≤ 2, and 1 (no latitude) for α > 2; the bound is
    proved in the module docstring from :math:`w < w_\infty`, for every γ ≥ 1/2.

    Parameters
    ----------
    alpha : array_like
        :math:`\alpha > 0`.

    Returns
    -------
    ndarray
        ζ [1], the shape of alpha.

    Raises
    ------
    ValueError
        If α ≤ 0.

    Examples
    --------
    >>> margin_cut([0.5, 1.0, 1.5, 3.0]).tolist()
    [0.25, 0.5, 0.6666666666666666, 1.0]
    """
    alpha = np.asarray(check_finite("alpha", alpha), dtype=float)
    if np.any(alpha <= 0):
        raise ValueError("alpha must be positive")
    out = np.where(alpha < 1, alpha / 2, np.where(alpha <= 2, (2 * alpha + 1) / 6, 1.0))
    return out[()] if out.ndim == 0 else out


class CertificateCase(NamedTuple):
    """One case of the certificate: which polynomial, on which domain, by which substitution.

    Parameters
    ----------
    name : str
        "A", "B1", "B2" or "C".
    polynomial : str
        ``"S"`` or ``"R_inf"`` of :func:`margin_polynomials`.
    domain : str
        The domain of (z, α, k) covered, in words.
    variables : tuple of str
        The new variables, each ranging over [0, ∞).
    substitution : tuple of (str, str)
        ``(old, expression)`` pairs applied in order (sympy syntax in the new variables and α).
    """

    name: str
    polynomial: str
    domain: str
    variables: tuple
    substitution: tuple


CERTIFICATE_CASES = (
    CertificateCase("A", "S", "0 < alpha < 1, k > 0, -1 <= z < alpha/2", ("u", "k", "t"),
                    (("z", "-1 + (1 + alpha/2)*t/(1 + t)"), ("alpha", "u/(1 + u)"))),
    CertificateCase("B1", "S", "1 < alpha <= 2, k > alpha - 1, -1 <= z < (2 alpha + 1)/6", ("u", "c", "t"),
                    (("z", "-1 + (2*alpha + 7)/6*t/(1 + t)"), ("k", "alpha - 1 + c"),
                     ("alpha", "1 + 1/(1 + u)"))),
    CertificateCase("B2", "S", "alpha >= 2, k > alpha - 1, -1 <= z < 1", ("b", "c", "t"),
                    (("z", "-1 + 2*t/(1 + t)"), ("k", "alpha - 1 + c"), ("alpha", "2 + b"))),
    CertificateCase("C", "R_inf", "e <= 0 (k = 2 + c, alpha <= c(3 + c)/(4 + c)), -1 <= z < 1",
                    ("c", "v", "t"),
                    (("z", "-1 + 2*t/(1 + t)"), ("k", "2 + c"), ("alpha", "c*(3 + c)/((4 + c)*(1 + v))"))),
)


@lru_cache(maxsize=None)
def _certificate(name: str):
    import sympy as sp
    from sympy.polys.rings import ring

    case = {c.name: c for c in CERTIFICATE_CASES}[name]
    p = margin_polynomials()
    z, al, k = p["symbols"]
    names = {"z": z, "alpha": al, "k": k}
    new = {v: sp.Symbol(v, positive=True) for v in case.variables}
    loc = {**names, **new}
    # z, alpha, k as rational functions of the new variables (the substitutions applied in order)
    final = {s: s for s in (z, al, k)}
    for old, rhs in case.substitution:
        r = sp.sympify(rhs, locals=loc)
        final = {s: f.subs(names[old], r) for s, f in final.items()}
    final = {s: f.subs({names[v]: new[v] for v in case.variables if v in names}) for s, f in final.items()}
    gens = [new[v] for v in case.variables]
    ring_, *_ = ring(gens, sp.ZZ)
    parts = [tuple(map(ring_.from_expr, sp.fraction(sp.together(final[s])))) for s in (z, al, k)]
    # the polynomial times the product of the denominators to its degrees, in exact integer arithmetic
    poly = sp.Poly(p[case.polynomial], z, al, k)
    degrees = poly.degree_list()
    num = ring_.zero
    for powers, coeff in poly.terms():
        term = ring_(coeff)
        for (n, d), e, top in zip(parts, powers, degrees):
            term *= n**e * d ** (top - e)
        num += term
    den = ring_.one
    for (_, d), top in zip(parts, degrees):
        den *= d**top
    num, den = num.cancel(den)                                 # in lowest terms
    return sp.Poly(num.as_expr(), *gens), sp.factor(den.as_expr())


def positivity_certificate(name: str) -> tuple:
    r"""The certificate of one case: the polynomial after substitution, with non-negative coefficients.

    The case's polynomial (S or :math:`R_\infty`) after the substitution of ``CERTIFICATE_CASES``
    equals ``numerator / denominator`` in lowest terms, the denominator a positive constant times
    powers of positive linear forms in the new variables.  Every coefficient of the numerator is a non-negative integer, so the case's
    polynomial is ≥ 0 on its domain.

    Parameters
    ----------
    name : str
        "A", "B1", "B2" or "C".

    Returns
    -------
    numerator : sympy.Poly
        In the case's new variables, each ≥ 0.
    denominator : sympy.Expr
        Positive on the orthant.

    Raises
    ------
    ValueError
        If ``name`` is not a case.

    Examples
    --------
    >>> num, den = positivity_certificate("B2")
    >>> min(num.coeffs()) >= 0, den
    (True, (t + 1)**5)
    """
    if name not in {c.name for c in CERTIFICATE_CASES}:
        raise ValueError(f"name must be one of {[c.name for c in CERTIFICATE_CASES]}, got {name!r}")
    return _certificate(name)
