r"""Sympy results of chapter 7 rewritten in the abbreviations K and J, so that they fit the page."""
from __future__ import annotations

from ..stability import pole_abbreviations

__all__ = ["feasibility_in_K_J"]


def feasibility_in_K_J(expr, sigma: int):
    r"""Rewrite a vertical-spin expression of chapter 7 in the abbreviations K and J.

    At the pole :math:`\hat 3 = \sigma\hat z` the linearised rolling equations
    contain :math:`K = I_1 + mR^2(\alpha - \sigma)^2` and
    :math:`J = I_3 + mR^2(1 - \sigma\alpha)`; the book prints its sympy results
    with these two symbols so that they fit the page.

    Parameters
    ----------
    expr : sympy expression or Matrix
        In the symbols ``I_1, I_3, m, R, alpha`` (and any others).
    sigma : {1, -1}
        The pole: +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    sympy expression or Matrix
        The same expression, factored, with ``I_1`` and ``I_3`` replaced by
        ``K`` and ``J``; substituting back gives ``expr``.

    Raises
    ------
    ValueError
        If ``sigma`` is not ±1.

    Examples
    --------
    >>> import sympy as sp
    >>> I1, m, R, a = sp.symbols("I_1 m R alpha", positive=True)
    >>> feasibility_in_K_J(1 / (I1 + m * R**2 * (a + 1)**2), -1)
    1/K
    """
    import sympy as sp

    if sigma not in (1, -1):
        raise ValueError(f"sigma must be 1 or -1, got {sigma!r}")
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: feasibility_in_K_J(e, sigma))
    names = {s.name: s for s in sp.sympify(expr).free_symbols}
    I1 = names.get("I_1", sp.Symbol("I_1", positive=True))
    I3 = names.get("I_3", sp.Symbol("I_3", positive=True))
    m = names.get("m", sp.Symbol("m", positive=True))
    R = names.get("R", sp.Symbol("R", positive=True))
    al = names.get("alpha", sp.Symbol("alpha", positive=True))
    K, J = sp.symbols("K J", positive=True)
    K_of, J_of = pole_abbreviations(m, R, al, I1, I3, sigma)   # linear in I1 and I3, coefficient 1
    back = {I1: K - (K_of - I1), I3: J - (J_of - I3)}
    num, den = sp.fraction(sp.together(sp.factor(expr)))
    return sp.factor(sp.expand(num.subs(back))) / sp.factor(sp.expand(den.subs(back)))
