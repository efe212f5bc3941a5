"""Routh's D, Jellett's lambda and the energy E: formulas, symbolic conservation, numerical conservation."""
import numpy as np
import sympy as sp
from hypothesis import given, strategies as st

from ttlib import DEFAULT_TOP, euler_to_vector
from ttlib import symbolic as S
from ttlib.integrals import integrals, vector_integrals

from conftest import any_tops, euler_states


@given(st.data())
def test_coordinate_and_vector_formulas_agree(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    Dv, lamv, Ev = vector_integrals(top, euler_to_vector(y))
    scale = top.I3 * (np.abs(y[3:]).max() + 1.0)
    assert abs(D - Dv) <= 1e-12 * scale
    assert abs(lam - lamv) <= 1e-12 * scale
    assert np.isclose(E, Ev, rtol=1e-12)


def test_jellett_is_minus_L_dot_a_over_R():
    """lambda (coordinate formula) = -L.a / R, so the paper's '-L.a' has an extra factor R."""
    top = DEFAULT_TOP
    y = np.array([0.9, 0.2, 0.0, 3.0, 7.0, 120.0])
    omega, e3 = euler_to_vector(y)[:3], euler_to_vector(y)[3:]
    L = top.I1 * omega + (top.I3 - top.I1) * np.dot(omega, e3) * e3
    a = top.R * (top.alpha * e3 - np.array([0, 0, 1.0]))
    _, lam, _ = integrals(top, y[0], y[3], y[4], y[5])
    assert np.isclose(lam, -np.dot(L, a) / top.R, rtol=1e-13)
    assert not np.isclose(lam, -np.dot(L, a), rtol=1e-3)


def test_broadcasting():
    top = DEFAULT_TOP
    th = np.linspace(0.1, 3.0, 7)[:, None]
    w3 = np.array([10.0, 20.0, 30.0])
    D, lam, E = integrals(top, th, 0.5, 2.0, w3)
    assert D.shape == lam.shape == E.shape == (7, 3)
    D1, lam1, E1 = integrals(top, th[3, 0], 0.5, 2.0, w3[1])
    assert np.isclose(D[3, 1], D1) and np.isclose(lam[3, 1], lam1) and np.isclose(E[3, 1], E1)


def test_energy_has_the_potential_mgR_1_minus_alpha_cos():
    top = DEFAULT_TOP
    for th in (0.0, 1.0, np.pi):
        _, _, E = integrals(top, th, 0.0, 0.0, 0.0)
        assert np.isclose(E, top.m * top.g * top.R * (1 - top.alpha * np.cos(th)), rtol=1e-15)


def test_symbolic_time_derivatives_vanish():
    """Proposition 2, symbolically: sympy simplifies dD/dt, dlambda/dt, dE/dt on rolling motions to 0."""
    d = S.integral_time_derivatives()
    assert d == {"D": 0, "lambda": 0, "E": 0}


def test_symbolic_integrals_match_the_papers_coordinate_formulas():
    expr = S.integral_expressions()
    s, c = sp.sin(S.theta), sp.cos(S.theta)
    thd, phd, w3 = sp.diff(S.theta, S.t), sp.diff(S.phi, S.t), S.omega3
    A = S.alpha - c
    mR2 = S.m * S.R**2
    lam_paper = S.I1 * phd * s**2 - A * S.I3 * w3
    E_paper = (sp.Rational(1, 2) * mR2 * (thd**2 * A**2 + s**2 * phd**2 * A**2 + 2 * s**2 * phd * w3 * A
                                           + s**2 * w3**2 + thd**2 * s**2)
               + sp.Rational(1, 2) * (S.I1 * phd**2 * s**2 + S.I1 * thd**2 + S.I3 * w3**2)
               + S.m * S.g * S.R * (1 - S.alpha * c))
    D_paper = w3 * sp.sqrt(S.I1 * S.I3 + mR2 * S.I3 * A**2 + mR2 * S.I1 * s**2)
    assert sp.simplify(expr["lambda"] - lam_paper) == 0
    assert sp.simplify(expr["E"] - E_paper) == 0
    assert sp.simplify(expr["D"] - D_paper) == 0


def _at_state(expr, top, y):
    """A sympy expression in the functions of t of ttlib.symbolic, at the Euler state y of top."""
    sub = {sp.diff(S.theta, S.t): y[3], sp.diff(S.phi, S.t): y[4]}
    val = expr.subs(sub).subs({S.theta: y[0], S.omega3: y[5]})
    return float(val.subs({S.m: top.m, S.R: top.R, S.alpha: top.alpha, S.I1: top.I1, S.I3: top.I3, S.g: top.g}))


@given(st.data())
def test_paper_integrals_and_jellett_coordinate_form_against_the_numerical_integrals(data):
    """symbolic.paper_integrals (E, D as printed) and symbolic.jellett_coordinate_form, evaluated at a state,
    equal integrals.integrals; and they simplify to the vector-built expressions (D, E) and -L.a/R (lambda)."""
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    printed = S.paper_integrals()
    scale = top.I3 * (np.abs(y[3:]).max() + 1.0)
    assert abs(_at_state(printed["D"], top, y) - D) <= 1e-12 * scale
    assert abs(_at_state(S.jellett_coordinate_form(), top, y) - lam) <= 1e-12 * scale
    assert np.isclose(_at_state(printed["E"], top, y), E, rtol=1e-12)


def test_paper_integrals_and_jellett_simplify_to_the_vector_forms():
    expr, printed, v = S.integral_expressions(), S.paper_integrals(), S.frame_vectors()
    assert sp.simplify(expr["E"] - printed["E"]) == 0
    assert sp.simplify(expr["D"] - printed["D"]) == 0
    assert sp.simplify(sp.expand(-v["L"].dot(v["a"])) - S.R * S.jellett_coordinate_form()) == 0
