"""The separation equation E = g(z) theta_dot^2 + V(z, D, lambda): derivation, turning points, quadratures."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings, strategies as st

from ttlib import DEFAULT_TOP, TippeTop
from ttlib import simulation
from ttlib import separation as S
from ttlib import symbolic as SY
from ttlib.integrals import integrals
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
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    z = np.cos(y[0])
    assert np.isclose(S.g_coeff(top, z), g_sym(z), rtol=1e-12)
    assert np.isclose(S.V(top, z, D, lam), V_sym(z, D, lam), rtol=1e-10)


@given(st.data())
def test_energy_separates(data):
    """E = g(cos theta) theta_dot^2 + V(cos theta, D, lambda) at every state."""
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    assert np.isclose(S.g_coeff(top, np.cos(y[0])) * y[3] ** 2 + S.V_theta(top, y[0], D, lam), E, rtol=1e-11)


@given(st.data())
def test_quadratic_form(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, _ = integrals(top, y[0], y[3], y[4], y[5])
    z = np.cos(y[0])
    U, a, b, c = S.V_coefficients(top, z)
    assert np.isclose(U + a * lam**2 + b * lam * D + c * D**2, S.V(top, z, D, lam), rtol=1e-11)


@pytest.mark.parametrize("pole", [1, -1])
def test_V_at_the_poles(pole):
    top = DEFAULT_TOP
    from ttlib.special import vertical_rotation
    y = vertical_rotation(top, 120.0, pole)
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    assert np.isclose(D / lam, S.vertical_ratio(top, pole), rtol=1e-14)
    # on the ratio line V is finite at the pole and equals the energy of the vertical spin
    assert np.isclose(S.V(top, float(pole), D, lam), E, rtol=1e-13)
    # and it is continuous there
    z_near = pole * (1 - 1e-8)
    assert np.isclose(S.V(top, z_near, D, lam), E, rtol=1e-6)
    # off the line it is infinite
    assert S.V(top, float(pole), D, 1.01 * lam) == np.inf
    assert S.V(top, -float(pole), D, lam) == np.inf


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
        S.V(top, 1.5, 1e-4, 1e-4)
    with pytest.raises(ValueError, match="D must be finite"):
        S.V(top, 0.5, np.nan, 1e-4)
    with pytest.raises(ValueError, match="theta must lie in"):
        S.V_theta(top, -0.1, 1e-4, 1e-4)
    with pytest.raises(ValueError, match="only"):
        S.V_coefficients(top, 1.0)


@settings(max_examples=15)
@given(st.data())
def test_turning_points_bracket_the_motion_and_solve_V_equals_E(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.1))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y[0])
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
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-4)
    T = S.nutation_period(top, D, lam, E, theta0=y[0])
    # theta at the extremes located by the integrator's event finder (a sampling would miss fast passes)
    t_min = axis_turning_times(top, y, 2.2 * T, which="min")[:2]
    t_max = axis_turning_times(top, y, 2.2 * T, which="max")[:2]
    traj = simulation.simulate(top, y, np.unique(np.concatenate([[0.0], t_min, t_max])))
    lo = traj.theta[np.isin(traj.t, t_min)]
    hi = traj.theta[np.isin(traj.t, t_max)]
    assert lo.size and hi.size
    assert np.allclose(lo, th1, atol=1e-9 * (th2 - th1) + 1e-12)
    assert np.allclose(hi, th2, atol=1e-9 * (th2 - th1) + 1e-12)


def test_below_the_minimum_is_an_error():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 3.0, 10.0, 100.0])
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    E_min, _ = S.minimum_of_V(top, D, lam)
    with pytest.raises(ValueError, match=r"no motion has these integrals: E = .* J is below the minimum of V, "
                                         rf"{E_min:.12g} J"):
        S.turning_points(top, D, lam, E_min * (1 - 1e-6))


def test_vectorised_turning_points_match_scalar_calls():
    top = DEFAULT_TOP
    rng = np.random.default_rng(3)
    th = rng.uniform(0.2, 2.9, 20)
    D, lam, E = integrals(top, th, rng.normal(0, 10, 20), rng.normal(0, 20, 20), rng.normal(0, 100, 20))
    t1, t2 = S.turning_points(top, D, lam, E, theta0=th)
    for i in range(20):
        a, b = S.turning_points(top, D[i], lam[i], E[i], theta0=th[i])
        assert a == t1[i] and b == t2[i]


@settings(max_examples=8, phases=SLOW_PHASES)
@given(st.data())
def test_nutation_period_matches_the_simulation_to_1e_10(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.2))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-3)
    T = S.nutation_period(top, D, lam, E, theta0=y[0])
    events = axis_turning_times(top, y, 21 * T)
    assume(len(events) >= 20)
    measured = (events[-1] - events[0]) / (len(events) - 1)
    assert abs(measured - T) <= 1e-10 * T


def test_precession_per_period_matches_the_simulation():
    top = DEFAULT_TOP
    for y in ([0.8, 0, 0, 3.0, 10.0, 100.0], [2.5, 0, 0, 1.0, -20.0, 60.0], [1.5, 0, 0, 8.0, 3.0, -30.0]):
        y = np.array(y)
        D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
        dphi, dpsi = S.precession_per_period(top, D, lam, E, theta0=y[0])
        ev = axis_turning_times(top, y, 3 * S.nutation_period(top, D, lam, E, theta0=y[0]))
        traj = simulation.simulate(top, y, np.array([0.0, ev[0], ev[1]]))
        assert np.isclose(traj.phi[2] - traj.phi[1], dphi, rtol=1e-9, atol=1e-10)
        assert np.isclose(traj.psi[2] - traj.psi[1], dpsi, rtol=1e-9, atol=1e-10)


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_motion_from_integrals_matches_the_simulation(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.3))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y[0])
    assume(0 < th1 and th2 < np.pi and th2 - th1 > 1e-3)
    T = S.nutation_period(top, D, lam, E, theta0=y[0])
    t = np.linspace(0, 3 * T, 601)
    traj = simulation.simulate(top, y, t)
    mo = S.motion_from_integrals(top, D, lam, E, t, theta0=y[0], sign=1 if y[3] >= 0 else -1,
                                   phi0=y[1], psi0=y[2])
    assert np.allclose(mo.theta, traj.theta, atol=1e-9)
    assert np.allclose(mo.phi, traj.phi, atol=1e-8)
    assert np.allclose(mo.psi, traj.psi, atol=1e-8)
    assert np.allclose(mo.omega3, traj.omega3, rtol=1e-9, atol=1e-9 * np.sqrt(top.g / top.R))


@given(st.data())
def test_state_from_integrals_round_trip(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top, theta_margin=0.1))
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    sign = 1 if y[3] >= 0 else -1
    x = S.state_from_integrals(top, D, lam, E, y[0], sign)
    w0 = np.sqrt(top.g / top.R)
    assert np.allclose(x[[0, 4, 5]], y[[0, 4, 5]], rtol=1e-8, atol=1e-8 * w0)
    # theta_dot = sqrt((E - V)/g): the square root amplifies the rounding of E - V
    assert abs(x[3] - y[3]) <= 1e-8 * abs(y[3]) + np.sqrt(1e-14 * E / S.g_coeff(top, np.cos(y[0])))


def test_state_from_integrals_errors():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 0.0, 10.0, 100.0])
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=0.8)
    with pytest.raises(ValueError, match="no motion with these integrals reaches theta"):
        S.state_from_integrals(top, D, lam, E, th2 + 0.2)
    with pytest.raises(ValueError, match="strictly between 0 and pi"):
        S.state_from_integrals(top, D, lam, E, 0.0)
    with pytest.raises(ValueError, match="sign must be"):
        S.state_from_integrals(top, D, lam, E, 0.8, sign=0)
    with pytest.raises(ValueError, match="lam must be a finite scalar"):
        S.nutation_period(top, D, [lam, lam], E)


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
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # no IntegrationWarning, no division by zero
        T = S.nutation_period(top, D, lam, E, theta0=y0[0])
    events = axis_turning_times(top, y0, 21 * T)
    measured = (events[-1] - events[0]) / (len(events) - 1)
    assert abs(measured - T) <= 1e-10 * T


def test_theta0_outside_the_allowed_region_is_an_error():
    top = DEFAULT_TOP
    y = np.array([0.8, 0, 0, 0.0, 10.0, 100.0])
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    with pytest.raises(ValueError, match=r"theta0 is not in the allowed region"):
        S.turning_points(top, D, lam, E, theta0=2.5)


def test_turning_points_from_a_turning_point_of_a_narrow_band():
    """Regression (found by hypothesis): theta0 exactly at a turning point of a band narrower than
    the grid spacing once returned theta1 = theta2 = theta0.  The band must not depend on which
    allowed theta0 is given, and the period must be that of the simulation."""
    top = TippeTop(m=0.026031111785127677, R=0.08314220830342457, alpha=0.13105735081016537,
                   I1=5.64956327529598e-05, I3=0.00010271933227810869)
    th = 1.6476403323338007
    y0 = np.array([th, 0.0, 0.0, 0.0, 0.0, -5.842088640058506 * np.sqrt(top.g / top.R)])
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    t1, t2 = S.turning_points(top, D, lam, E, theta0=th)
    r1, r2 = S.turning_points(top, D, lam, E)
    assert t1 < th - 1e-3 and abs(t2 - th) < 1e-12
    assert abs(t1 - r1) < 1e-12 and abs(t2 - r2) < 1e-12
    T = S.nutation_period(top, D, lam, E, theta0=th)
    ev = axis_turning_times(top, y0, 2.5 * T, which="max")
    assert abs(np.diff(ev).mean() - T) <= 1e-9 * T


@settings(max_examples=30)
@given(any_tops(), st.floats(-0.99, 0.99), st.floats(-1e-3, 1e-3))
def test_corrected_special_cases_against_the_numerical_potential(top, z, x):
    """symbolic.corrected_special_cases (V at lambda = 0, V at D = 0, g) against separation.V and g_coeff."""
    cases = SY.corrected_special_cases()
    zs, Ds, ls, _ = SY.separation()["symbols"]
    num = {SY.m: top.m, SY.R: top.R, SY.alpha: top.alpha, SY.I1: top.I1, SY.I3: top.I3, SY.g: top.g, zs: z}
    assert float(cases["V_lambda0"].subs({**num, Ds: x})) == pytest.approx(float(S.V(top, z, x, 0.0)), rel=1e-11)
    assert float(cases["V_D0"].subs({**num, ls: x})) == pytest.approx(float(S.V(top, z, 0.0, x)), rel=1e-11)
    assert float(cases["g"].subs(num)) == pytest.approx(float(S.g_coeff(top, z)), rel=1e-12)


@pytest.mark.parametrize("top", [DEFAULT_TOP, TippeTop.from_ratios(m=0.1, R=0.03, alpha=0.6, beta=1.7, gamma=1.3)])
def test_appendix_expressions_against_the_numerical_potential(top):
    """symbolic.V_lambda0_curvature and h_prime_numerator against finite differences of separation.V and of
    h = (alpha - z)/sqrt(d) (integrals.routh_d); convexity_cubic_at_alpha against the cubic evaluated at alpha."""
    from ttlib.integrals import routh_d
    zs, Ds, _, _ = SY.separation()["symbols"]
    curv = sp.lambdify((SY.m, SY.R, SY.alpha, SY.I1, SY.I3, SY.g, zs, Ds), SY.V_lambda0_curvature())
    a, b, c, zz = sp.symbols("alpha beta gamma z", positive=True)
    hnum = sp.lambdify((a, b, c, zz), SY.h_prime_numerator())
    h = 1e-4
    for k in (0.5, 3.0):
        D = k * np.sqrt(top.mgR * top.I3)            # the D^2 part of V comparable to gravity's
        for z in (-0.9, -0.3, 0.0, 0.5, 0.9):
            fd = (S.V(top, z + h, D, 0.0) - 2 * S.V(top, z, D, 0.0) + S.V(top, z - h, D, 0.0)) / h**2
            got = curv(top.m, top.R, top.alpha, top.I1, top.I3, top.g, z, D)
            assert got == pytest.approx(float(fd), rel=1e-5)
    for z in (-0.9, -0.3, 0.0, 0.5, 0.9):
        hz = lambda x: (top.alpha - x) / np.sqrt(routh_d(top, x))  # noqa: E731
        fd_h = (hz(z + h) - hz(z - h)) / (2 * h) * routh_d(top, z) ** 1.5
        assert hnum(top.alpha, top.beta, top.gamma, z) == pytest.approx(float(fd_h), rel=1e-6)
    al = top.alpha
    cubic = al**3 - 1.5 * (1 + al**2) / al * al**2 + 3 * al - (1 + al**2) / (2 * al)
    assert float(SY.convexity_cubic_at_alpha().subs(a, al)) == pytest.approx(cubic, rel=1e-12)


def test_motion_from_integrals_at_a_turning_point_ignores_the_sign():
    # A state at a turning point (theta_dot = -2e-237, found by hypothesis): its energy, rounded
    # to double, puts theta0 inside the band by ~1e-16 rad, where (theta0, sign) would fix
    # theta_dot only to sqrt(rounding) ~ 1e-7 rad/s; the quadrature must start at the turning
    # point and agree with two independent simulations (vector form and Euler angles).
    top = TippeTop(m=0.48073173507936423, R=0.01, alpha=0.7091669807791827,
                   I1=7.169380658390041e-06, I3=1.1169434077492732e-05)
    y = np.array([1.5, 0.0, 0.0, -2.18480545e-237, 79.66060655, -113.03601933])
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    T = S.nutation_period(top, D, lam, E, theta0=y[0])
    t = np.linspace(0, 3 * T, 601)
    traj = simulation.simulate(top, y, t, rtol=1e-12, atol=1e-14)
    euler = simulation.simulate_euler(top, y, t, rtol=1e-12, atol=1e-14)
    assert np.allclose(euler.y[0], traj.theta, rtol=0, atol=1e-11)
    for E_ulp in (E, np.nextafter(E, np.inf), np.nextafter(E, -np.inf)):
        for sign in (1, -1):
            mo = S.motion_from_integrals(top, D, lam, E_ulp, t, theta0=y[0], sign=sign)
            assert np.allclose(mo.theta, traj.theta, rtol=0, atol=1e-11)
            assert np.allclose(mo.omega3, traj.omega3, rtol=1e-11, atol=0)


@pytest.mark.parametrize("omega3", [2.78765437e-307, 1e-250, 1e-200, 1e-120])
def test_turning_points_of_a_nearly_resting_top_are_numbers(omega3):
    # A top released at rest at theta = 1 with a spin of denormal size (found by hypothesis, alpha = 1):
    # D and lam are ~1e-300, V just off the pole must not be 0/0, and the motion swings through the
    # upright pole (theta1 = 0, snapped) up to theta2 = 1, where E = U.
    top = TippeTop(m=0.5, R=0.0625, alpha=1.0, I1=0.001953125, I3=0.001953125)
    D, lam, E = integrals(top, 1.0, 0.0, 0.0, omega3)
    th1, th2 = S.turning_points(top, D, lam, E, theta0=1.0)
    assert th1 == 0.0
    assert th2 == pytest.approx(1.0, abs=1e-12)


def test_nutation_period_of_a_motion_that_grazes_both_poles():
    """A folded top (alpha = 1.94 > 1 + k) whose axis passes within 3e-9 rad of the upper pole
    and 4e-8 rad of the lower one: without break points near the poles, quad missed the
    integrand's narrow features there by 2.7e-10 of T while reporting an error of 1e-14.
    The quadrature must agree with the simulated period (20 nutations) to 1e-10."""
    top = TippeTop(m=0.3670820278907069, R=0.05047853758897142, alpha=1.938495211861618,
                   I1=0.00021563917445095783, I3=0.00021563917445095783)
    y = np.array([1.10675099, 1.57408187, -1.23144038, 21.7362484, 0.0, 9.51308989e-07])
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y[0])
    assert th1 < 1e-8 and np.pi - th2 < 1e-7
    T = S.nutation_period(top, D, lam, E, theta0=y[0])
    events = axis_turning_times(top, y, 21 * T)
    assert len(events) == 21
    measured = (events[-1] - events[0]) / (len(events) - 1)
    assert abs(measured - T) <= 1e-10 * T
