"""Book-only presentation helpers (ttlib.presentation)."""
from __future__ import annotations

import pytest
import sympy as sp

from ttlib import presentation, stability


@pytest.mark.parametrize("sigma", [1, -1])
def test_feasibility_in_K_J_substitutes_back(sigma):
    """Chapter 7's K, J form of the vertical-spin Jacobian and threshold equals the sympy original."""
    char = stability.vertical_spin_characteristic(sigma)
    exprs = [char["p"], char["q"], *char["jacobian"]]
    if sigma == -1:
        exprs.append(stability.vertical_spin_threshold_symbolic(sigma))
    K, J = sp.symbols("K J", positive=True)
    for e in exprs:
        short = presentation.feasibility_in_K_J(e, sigma)
        names = {s.name: s for s in e.free_symbols}
        if not short.free_symbols & {K, J} and e.free_symbols & {names.get("I_1"), names.get("I_3")}:
            raise AssertionError(f"no K or J in {short}")
        m, R, al = names.get("m", 0), names.get("R", 0), names.get("alpha", 0)
        I1 = names.get("I_1", sp.Symbol("I_1", positive=True))
        I3 = names.get("I_3", sp.Symbol("I_3", positive=True))
        back = short.subs({K: I1 + m * R**2 * (al - sigma) ** 2, J: I3 + m * R**2 * (1 - sigma * al)})
        assert sp.simplify(back - e) == 0


def test_feasibility_in_K_J_p_is_the_printed_formula():
    """p = (J^2 w^2 + 2 sigma m g R alpha K) / K^2 and q = (m g R alpha / K)^2, as in eq-fr-charpoly."""
    K, J = sp.symbols("K J", positive=True)
    for sigma in (1, -1):
        char = stability.vertical_spin_characteristic(sigma)
        names = {s.name: s for s in char["p"].free_symbols}
        m, g, R, al, w = (names[k] for k in ("m", "g", "R", "alpha", "omega_3"))
        p = presentation.feasibility_in_K_J(char["p"], sigma)
        q = presentation.feasibility_in_K_J(char["q"], sigma)
        assert sp.simplify(p - (J**2 * w**2 + 2 * sigma * m * g * R * al * K) / K**2) == 0
        assert sp.simplify(q - (m * g * R * al / K) ** 2) == 0


def test_feasibility_in_K_J_rejects_a_bad_pole():
    with pytest.raises(ValueError, match="sigma must be 1 or -1"):
        presentation.feasibility_in_K_J(sp.Symbol("x"), 0)
