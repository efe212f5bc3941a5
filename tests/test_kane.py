"""Kane's method (ttlib.kane) against the vector derivation (ttlib.symbolic) and the numerics (ttlib.equations)."""
import random

import numpy as np
import pytest
import sympy as sp

from ttlib import TippeTop
from ttlib import kane as K
from ttlib import symbolic as S
from ttlib.equations import euler_rhs
from ttlib.errata.evaluation import random_parameters, random_rational  # the same random exact tops as the errata checks
from ttlib.integrals import integrals

NAMES = ("theta_ddot", "phi_ddot", "omega3_dot")
N_STATES = 24


def _circle_angle(rng, min_sin=sp.Rational(1, 10), sign=1):
    """An angle whose cosine and sine are rational: acos((1-t^2)/(1+t^2)), |sin| >= min_sin."""
    while True:
        t = sp.Rational(rng.randint(1, 60), rng.randint(1, 60))
        c, s = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
        if s >= min_sin:
            return sign * sp.acos(c)


def _rates(rng, params):
    w0 = int(sp.sqrt(params["g"] / params["R"])) + 1     # rates of order sqrt(g/R), kept rational
    return (w0 * random_rational(rng, -2, 2), w0 * random_rational(rng, -4, 4), w0 * random_rational(rng, -10, 10))


def _exact_cases():
    """(params, state) with rational cos/sin of every angle: everything evaluates to rationals."""
    rng = random.Random(20240607)
    cases = []
    for _ in range(N_STATES):
        p = random_parameters(rng)
        th = _circle_angle(rng)
        ph = _circle_angle(rng, min_sin=0, sign=rng.choice((-1, 1)))
        ps = _circle_angle(rng, min_sin=0, sign=rng.choice((-1, 1)))
        cases.append((p, (th, ph, ps) + _rates(rng, p)))
    return cases


def _generic_cases(n=8):
    """(params, state) with plain rational angles (transcendental sines), for high-precision checks."""
    rng = random.Random(7)
    cases = []
    for _ in range(n):
        p = random_parameters(rng)
        th = random_rational(rng, 0.1, 3.04)
        cases.append((p, (th, random_rational(rng, -3.1, 3.1), random_rational(rng, -3.1, 3.1)) + _rates(rng, p)))
    return cases


EXACT = _exact_cases()
GENERIC = _generic_cases(20)


def _symbolic_subs(params, state):
    th, thd, phd, w3 = S.euler_accelerations()["symbols"]
    subs = {K.PARAMETERS[k]: v for k, v in params.items()}
    subs.update({th: state[0], thd: state[3], phd: state[4], w3: state[5]})
    return subs


def _ttlib(params, state):
    acc = S.euler_accelerations()
    subs = _symbolic_subs(params, state)
    return {k: acc[k].subs(subs) for k in NAMES}


def _close(a, b, rel, digits=60):
    a, b = sp.N(a, digits), sp.N(b, digits)
    return abs(a - b) <= rel * max(abs(a), abs(b), sp.Float(1e-30, digits))


# ------------------------------------------------------------------ structure
def test_structure_and_shared_symbols():
    acc = K.kane_accelerations()
    assert acc["symbols"] == S.euler_accelerations()["symbols"]
    for k in NAMES:
        assert acc[k].free_symbols <= set(acc["symbols"]) | {S.m, S.R, S.alpha, S.I1, S.I3, S.g}
    sysd = K.kane_system()
    km = sysd["kane"]
    assert km.mass_matrix.shape == (5, 5) and km.forcing.shape == (5, 1)
    # u3 is omega . e3 and the vertical contact velocity vanishes identically
    u1, u2, u3 = sysd["u"][:3]
    assert sp.simplify(sysd["B"].ang_vel_in(sysd["N"]).dot(sysd["B"].z) - u3) == 0
    assert sp.simplify(sysd["A"].vel(sysd["N"]).dot(sysd["N"].z)) == 0


# ------------------------------------------------------------- accelerations
def test_symbolic_difference_simplifies_to_zero():
    acc, ref = K.kane_accelerations(), S.euler_accelerations()
    for k in NAMES:
        assert sp.simplify(acc[k] - ref[k]) == 0, k


@pytest.mark.parametrize("case", range(N_STATES))
def test_kane_equals_vector_derivation_exactly(case):
    params, state = EXACT[case]
    kane = K.kane_accelerations_numeric(params, state)       # keeps phi, psi
    kane_sym = K.kane_accelerations()                          # solved at phi = psi = 0
    ref = _ttlib(params, state)
    subs = _symbolic_subs(params, state)
    for k in NAMES:
        assert kane[k].is_Rational and ref[k].is_Rational, (k, kane[k], ref[k])
        assert kane[k] == ref[k], k
        assert kane_sym[k].subs(subs) == ref[k], k


def test_kane_equals_vector_derivation_at_high_precision():
    for params, state in GENERIC:
        kane = K.kane_accelerations_numeric(params, state)
        ref = _ttlib(params, state)
        for k in NAMES:
            assert _close(kane[k], ref[k], sp.Float("1e-40", 60)), (k, params, state)


def test_kane_equals_euler_rhs_in_floats():
    for params, state in EXACT + GENERIC:
        top = TippeTop(**{k: float(v) for k, v in params.items()})
        y = np.array([float(sp.N(v, 30)) for v in state])
        rhs = euler_rhs(top, 0.0, y)
        kane = K.kane_accelerations_numeric(params, state)
        got = np.array([float(sp.N(kane[k], 30)) for k in NAMES])
        scale = np.max(np.abs(rhs[3:]))
        np.testing.assert_allclose(got, rhs[3:], rtol=1e-12, atol=1e-12 * scale)


# ----------------------------------------------------------------- integrals
def _E_ttlib():
    th, thd, phd, w3 = S.euler_accelerations()["symbols"]
    E = S.integral_expressions()["E"]
    E = E.subs({sp.Derivative(S.theta, S.t): thd, sp.Derivative(S.phi, S.t): phd}).subs(S.omega3, w3)
    return E.subs(S.theta, th)


def test_energy_matches():
    E_k, E_ref = K.kane_energy(), _E_ttlib()
    assert E_k.free_symbols <= set(S.euler_accelerations()["symbols"]) | {S.m, S.R, S.alpha, S.I1, S.I3, S.g}
    assert sp.simplify(E_k - E_ref) == 0
    for params, state in EXACT[:10]:
        subs = _symbolic_subs(params, state)
        assert E_k.subs(subs) == E_ref.subs(subs)
    for params, state in GENERIC:
        subs = _symbolic_subs(params, state)
        assert _close(E_k.subs(subs), E_ref.subs(subs), sp.Float("1e-40", 60))
        # and the float formula of ttlib.integrals
        top = TippeTop(**{k: float(v) for k, v in params.items()})
        _, _, E_f = integrals(top, *(float(state[i]) for i in (0, 3, 4, 5)))
        assert abs(float(E_k.subs(subs)) - float(E_f)) <= 1e-12 * abs(float(E_f))


def _jellett_coordinate():
    th, thd, phd, w3 = S.euler_accelerations()["symbols"]
    return S.I1 * phd * sp.sin(th) ** 2 - (S.alpha - sp.cos(th)) * S.I3 * w3


def test_jellett_from_kane_angular_momentum():
    L, a = K.kane_angular_momentum_about_cm(), K.kane_contact_vector()
    lam = -L.dot(a) / S.R
    P = K.plain_symbols()
    assert sp.simplify(sp.trigsimp(sp.expand(lam)) - _jellett_coordinate()) == 0
    for params, state in EXACT:
        subs = _symbolic_subs(params, state)
        subs.update({P["varphi"]: state[1], P["psi"]: state[2]})
        assert lam.subs(subs) == _jellett_coordinate().subs(subs)
    # ttlib's own lambda (built from its frame vectors) agrees too
    assert sp.simplify(S.integral_expressions()["lambda"].subs(S.omega3, P["omega_3"])
                       .subs(sp.Derivative(S.phi, S.t), P["phi_dot"]).subs(S.theta, P["theta"])
                       - _jellett_coordinate()) == 0


# -------------------------------------------------------------- not vacuous
def test_comparison_is_not_vacuous():
    params, state = EXACT[0]
    ref = _ttlib(params, state)
    # a perturbed parameter on the Kane side
    bad = dict(params, I3=params["I3"] * sp.Rational(1001, 1000))
    kane = K.kane_accelerations_numeric(bad, state)
    assert any(kane[k] != ref[k] for k in NAMES)
    assert not all(_close(kane[k], ref[k], sp.Float("1e-6", 60)) for k in NAMES)
    # a perturbed parameter on the ttlib side
    kane = K.kane_accelerations_numeric(params, state)
    ref_bad = _ttlib(dict(params, alpha=params["alpha"] * sp.Rational(1001, 1000)), state)
    assert any(kane[k] != ref_bad[k] for k in NAMES)
    # the wrong omega3 convention (psi_dot instead of psi_dot + phi_dot cos theta) disagrees
    th = state[0]
    wrong = list(state)
    wrong[5] = state[5] - state[4] * sp.cos(th)
    kane_wrong = K.kane_accelerations_numeric(params, wrong)
    assert any(kane_wrong[k] != ref[k] for k in NAMES)
    # the energy and Jellett checks are sensitive too
    subs = _symbolic_subs(params, state)
    E_bad = K.kane_energy().subs({S.m: S.m * sp.Rational(1001, 1000)}).subs(subs)
    assert E_bad != _E_ttlib().subs(subs)
    lam = (-K.kane_angular_momentum_about_cm().dot(K.kane_contact_vector()) / S.R)
    P = K.plain_symbols()
    subs.update({P["varphi"]: state[1], P["psi"]: state[2]})
    assert (lam.subs(S.I1, 2 * S.I1).subs(subs)) != _jellett_coordinate().subs(subs)
