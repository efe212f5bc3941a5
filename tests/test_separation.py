"""The separation equation E = g(z) theta_dot^2 + V(z, D, lambda): derivation, turning points, quadratures."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings, strategies as st

from ttlib import DEFAULT_TOP, TippeTop
from ttlib import separation as S
from ttlib import symbolic as SY
from ttlib.simulation import axis_turning_times

from conftest import SLOW_PHASES, any_tops, euler_states


def _lambdified(top):
    sep = SY.separation()
    z, D, lam, _ = sep["symbols"]
    params = {SY.m: top.m, SY.R: top.R, SY.alpha: top.alpha, SY.I1: top.I1, SY.I3: top.I3, SY.g: top.g}
    return (sp.lambdify(z, sep["g"].subs(params), "numpy"),
            sp.lambdify((z, D, lam), sep["V"].subs(params), "numpy"))


def test_papers_separation_equation_is_correct_as_printed():
    sep, pap = SY.separation(), SY.paper_separation()
    assert sp.simplify(sep["g"] - pap["g"]) == 0
    assert sp.simplify(sep["V"] - pap["V"]) == 0


@settings(max_examples=10)
@given(st.data())
def test_numeric_g_and_V_match_the_symbolic_derivation(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    g_sym, V_sym = _lambdified(top)
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    z = np.cos(y[0])
    assert np.isclose(top.g_coeff(z), g_sym(z), rtol=1e-12)
    assert np.isclose(top.V(z, D, lam), V_sym(z, D, lam), rtol=1e-10)


@given(st.data())
def test_energy_separates(data):
    """E = g(cos theta) theta_dot^2 + V(cos theta, D, lambda) at every state."""
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    assert np.isclose(top.g_coeff(np.cos(y[0])) * y[3] ** 2 + S.V_theta(top, y[0], D, lam), E, rtol=1e-11)


@given(st.data())
def test_quadratic_form(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, _ = top.integrals(y[0], y[3], y[4], y[5])
    z = np.cos(y[0])
    U, a, b, c = S.V_coefficients(top, z)
    assert np.isclose(U + a * lam**2 + b * lam * D + c * D**2, top.V(z, D, lam), rtol=1e-11)


@pytest.mark.parametrize("pole", [1, -1])
def test_V_at_the_poles(pole):
    top = DEFAULT_TOP
    from ttlib.special import vertical_rotation
    y = vertical_rotation(top, 120.0, pole)
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    assert np.isclose(D / lam, S.vertical_ratio(top, pole), rtol=1e-14)
    # on the ratio line V is finite at the pole and equals the energy of the vertical spin
    assert np.isclose(top.V(float(pole), D, lam), E, rtol=1e-13)
    # and it is continuous there
    z_near = pole * (1 - 1e-8)
    assert np.isclose(top.V(z_near, D, lam), E, rtol=1e-6)
    # off the line it is infinite
    assert top.V(float(pole), D, 1.01 * lam) == np.inf
    assert top.V(-float(pole), D, lam) == np.inf


def test_vertical_ratio_formula():
    top = DEFAULT_TOP
    for pole in (1, -1):
        expected = -np.sqrt(top.gamma + top.beta * (top.alpha - pole) ** 2) / (top.alpha - pole)
        assert np.isclose(S.vertical_ratio(top, pole), expected, rtol=1e-15)
    with pytest.raises(ValueError, match="pole must be"):
        S.vertical_ratio(top, 0)


def test_V_input_errors():
    top = DEFAULT_TOP
    with pytest.raises(ValueError, match=r"z = cos\(theta\) must lie in \[-1, 1\]"):
        top.V(1.5, 1e-4, 1e-4)
    with pytest.raises(ValueError, match="D must be finite"):
        top.V(0.5, np.nan, 1e-4)
    with pytest.raises(ValueError, match="theta must lie in"):
        S.V_theta(top, -0.1, 1e-4, 1e-4)
    with pytest.raises(ValueError, match="only"):
        S.V_coefficients(top, 1.0)


@settings(max_examples=15)
@given(st.data())
def test_turning_points_bracket_the_motion_and_solve_V_equals_E(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.1))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    th1, th2 = top.turning_points(D, lam, E, theta0=y[0])
    assert th1 <= y[0] + 1e-12 and y[0] <= th2 + 1e-12
    for th in (th1, th2):
        if 0 < th < np.pi:
            # V(theta) = E to the rounding of V (its slope times the root's last bit)
            dV = abs(S.V_theta(top, min(th + 1e-7, np.pi), D, lam) - S.V_theta(top, max(th - 1e-7, 0), D, lam)) / 2e-7
            assert abs(S.V_theta(top, th, D, lam) - E) <= 1e-13 * E + 4e-16 * dV * max(th, 1.0)


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_turning_points_are_the_extremes_of_a_simulation(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.2))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    th1, th2 = top.turning_points(D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-4)
    T = top.nutation_period(D, lam, E, theta0=y[0])
    # theta at the extremes located by the integrator's event finder (a sampling would miss fast passes)
    t_min = axis_turning_times(top, y, 2.2 * T, which="min")[:2]
    t_max = axis_turning_times(top, y, 2.2 * T, which="max")[:2]
    traj = top.simulate(y, np.unique(np.concatenate([[0.0], t_min, t_max])))
    lo = traj.theta[np.isin(traj.t, t_min)]
    hi = traj.theta[np.isin(traj.t, t_max)]
    assert lo.size and hi.size
    assert np.allclose(lo, th1, atol=1e-9 * (th2 - th1) + 1e-12)
    assert np.allclose(hi, th2, atol=1e-9 * (th2 - th1) + 1e-12)


def test_below_the_minimum_is_an_error():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 3.0, 10.0, 100.0])
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    E_min, _ = S.minimum_of_V(top, D, lam)
    with pytest.raises(ValueError, match=r"no motion has these integrals: E = .* J is below the minimum of V, "
                                         rf"{E_min:.12g} J"):
        top.turning_points(D, lam, E_min * (1 - 1e-6))


def test_vectorised_turning_points_match_scalar_calls():
    top = DEFAULT_TOP
    rng = np.random.default_rng(3)
    th = rng.uniform(0.2, 2.9, 20)
    D, lam, E = top.integrals(th, rng.normal(0, 10, 20), rng.normal(0, 20, 20), rng.normal(0, 100, 20))
    t1, t2 = top.turning_points(D, lam, E, theta0=th)
    for i in range(20):
        a, b = top.turning_points(D[i], lam[i], E[i], theta0=th[i])
        assert a == t1[i] and b == t2[i]


@settings(max_examples=8, phases=SLOW_PHASES)
@given(st.data())
def test_nutation_period_matches_the_simulation_to_1e_10(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.2))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    th1, th2 = top.turning_points(D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-3)
    T = top.nutation_period(D, lam, E, theta0=y[0])
    events = axis_turning_times(top, y, 21 * T)
    assume(len(events) >= 20)
    measured = (events[-1] - events[0]) / (len(events) - 1)
    assert abs(measured - T) <= 1e-10 * T


def test_precession_per_period_matches_the_simulation():
    top = DEFAULT_TOP
    for y in ([0.8, 0, 0, 3.0, 10.0, 100.0], [2.5, 0, 0, 1.0, -20.0, 60.0], [1.5, 0, 0, 8.0, 3.0, -30.0]):
        y = np.array(y)
        D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
        dphi, dpsi = top.precession_per_period(D, lam, E, theta0=y[0])
        ev = axis_turning_times(top, y, 3 * top.nutation_period(D, lam, E, theta0=y[0]))
        traj = top.simulate(y, np.array([0.0, ev[0], ev[1]]))
        assert np.isclose(traj.phi[2] - traj.phi[1], dphi, rtol=1e-9, atol=1e-10)
        assert np.isclose(traj.psi[2] - traj.psi[1], dpsi, rtol=1e-9, atol=1e-10)


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_motion_from_integrals_matches_the_simulation(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.3))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    th1, th2 = top.turning_points(D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-3)
    T = top.nutation_period(D, lam, E, theta0=y[0])
    t = np.linspace(0, 3 * T, 601)
    traj = top.simulate(y, t)
    mo = top.motion_from_integrals(D, lam, E, t, theta0=y[0], sign=1 if y[3] >= 0 else -1,
                                   phi0=y[1], psi0=y[2])
    assert np.allclose(mo.theta, traj.theta, atol=1e-9)
    assert np.allclose(mo.phi, traj.phi, atol=1e-8)
    assert np.allclose(mo.psi, traj.psi, atol=1e-8)
    assert np.allclose(mo.omega3, traj.omega3, rtol=1e-9, atol=1e-9 * np.sqrt(top.g / top.R))


@given(st.data())
def test_state_from_integrals_round_trip(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.1))
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    sign = 1 if y[3] >= 0 else -1
    x = top.state_from_integrals(D, lam, E, y[0], sign)
    w0 = np.sqrt(top.g / top.R)
    assert np.allclose(x[[0, 4, 5]], y[[0, 4, 5]], rtol=1e-8, atol=1e-8 * w0)
    # theta_dot = sqrt((E - V)/g): the square root amplifies the rounding of E - V
    assert abs(x[3] - y[3]) <= 1e-8 * abs(y[3]) + np.sqrt(1e-14 * E / top.g_coeff(np.cos(y[0])))


def test_state_from_integrals_errors():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 0.0, 10.0, 100.0])
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    th1, th2 = top.turning_points(D, lam, E, theta0=0.8)
    with pytest.raises(ValueError, match="no motion with these integrals reaches theta"):
        top.state_from_integrals(D, lam, E, th2 + 0.2)
    with pytest.raises(ValueError, match="strictly between 0 and pi"):
        top.state_from_integrals(D, lam, E, 0.0)
    with pytest.raises(ValueError, match="sign must be"):
        top.state_from_integrals(D, lam, E, 0.8, sign=0)
    with pytest.raises(ValueError, match="lam must be a finite scalar"):
        top.nutation_period(D, [lam, lam], E)


@pytest.mark.parametrize("y0", [
    # small nutation amplitudes (1e-3 and 1e-4 rad) around precessions of the default top, where E - V
    # is a difference of nearly equal energies near the turning points (found by the benchmark)
    [1.1316175222673803, 0.0, 0.0, 0.08802293334658656, -1.4191648820004301, 81.18712691051606],
    [1.1316175222673803, 0.0, 0.0, 0.008802293334658656, -1.4191648820004301, 81.18712691051606],
    [1.7757741271114034, 0.0, 0.0, 0.0047760791675535985, 1.9614960289657, -52.16570242826058],
])
def test_small_amplitude_periods(y0):
    import warnings
    top = DEFAULT_TOP
    y0 = np.array(y0)
    D, lam, E = top.integrals(y0[0], y0[3], y0[4], y0[5])
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # no IntegrationWarning, no division by zero
        T = top.nutation_period(D, lam, E, theta0=y0[0])
    events = axis_turning_times(top, y0, 21 * T)
    measured = (events[-1] - events[0]) / (len(events) - 1)
    assert abs(measured - T) <= 1e-10 * T


def test_theta0_outside_the_allowed_region_is_an_error():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 0.0, 10.0, 100.0])
    D, lam, E = top.integrals(y[0], y[3], y[4], y[5])
    with pytest.raises(ValueError, match=r"theta0 is not in the allowed region"):
        top.turning_points(D, lam, E, theta0=2.5)


def test_turning_points_from_a_turning_point_of_a_narrow_band():
    """Regression (found by hypothesis): theta0 exactly at a turning point of a band narrower than
    the grid spacing once returned theta1 = theta2 = theta0.  The band must not depend on which
    allowed theta0 is given, and the period must be that of the simulation."""
    top = TippeTop(m=0.026031111785127677, R=0.08314220830342457, alpha=0.13105735081016537,
                   I1=5.64956327529598e-05, I3=0.00010271933227810869)
    th = 1.6476403323338007
    y0 = np.array([th, 0.0, 0.0, 0.0, 0.0, -5.842088640058506 * np.sqrt(top.g / top.R)])
    D, lam, E = top.integrals(y0[0], y0[3], y0[4], y0[5])
    t1, t2 = top.turning_points(D, lam, E, theta0=th)
    r1, r2 = top.turning_points(D, lam, E)
    assert t1 < th - 1e-3 and abs(t2 - th) < 1e-12
    assert abs(t1 - r1) < 1e-12 and abs(t2 - r2) < 1e-12
    T = top.nutation_period(D, lam, E, theta0=th)
    ev = axis_turning_times(top, y0, 2.5 * T, which="max")
    assert abs(np.diff(ev).mean() - T) <= 1e-9 * T
