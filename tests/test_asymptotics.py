"""Asymptotic states of the sliding top: linearisation, thresholds, tumbling states, conservation laws."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings, strategies as st

from conftest import SLOW_PHASES, euler_states, tops
from ttlib import DEFAULT_TOP
from ttlib import asymptotics as A
from ttlib.sliding import simulate_sliding, sliding_kernel


def inverting(top) -> bool:
    return 1.0 - top.alpha + 0.02 < top.gamma < 1.0 + top.alpha - 0.02


# ----------------------------------------------------------------------------- linearisation
def _kernel_jacobian(top, omega3, pole, mu):
    """Central differences of the full sliding kernel (exact normal force) in (e_x, e_y, w_x, w_y, v_x, v_y)."""
    f = sliding_kernel(top, mu)
    scales = np.array([1.0, 1.0, abs(omega3), abs(omega3), top.R * abs(omega3), top.R * abs(omega3)]) * 1e-6

    def rhs(X):
        ex, ey, wx, wy, vx, vy = X
        ez = pole * np.sqrt(1 - ex**2 - ey**2)
        wz = (omega3 - wx * ex - wy * ey) / ez
        state = [wx, wy, wz, ex, ey, ez, 1.0, 0.0, 0.0, 0.0, 0.0, vx, vy]
        d = np.array(f(state)[0])
        return np.array([d[3], d[4], d[0], d[1], d[11], d[12]])

    J = np.empty((6, 6))
    for k in range(6):
        h = np.zeros(6)
        h[k] = scales[k]
        J[:, k] = (rhs(h) - rhs(-h)) / (2 * scales[k])
    return J


@settings(phases=SLOW_PHASES, max_examples=10)
@given(top=tops(), w=st.floats(0.5, 20.0), mu=st.floats(0.0, 2.0), pole=st.sampled_from([1, -1]))
def test_symbolic_linearisation_equals_kernel_jacobian(top, w, mu, pole):
    """The sympy Jacobian (g_n = mg) equals finite differences of the sliding kernel (exact g_n)."""
    omega3 = w * np.sqrt(top.g / top.R)
    J_sym, _, s = A.symbolic_linearisation(pole)
    f = sp.lambdify([s[k] for k in ("m", "R", "alpha", "I1", "I3", "g", "mu", "omega3")], J_sym, "numpy")
    J = np.array(f(top.m, top.R, top.alpha, top.I1, top.I3, top.g, mu, omega3), dtype=float)
    Jfd = _kernel_jacobian(top, omega3, pole, mu)
    assert np.allclose(J, Jfd, rtol=1e-5, atol=1e-6 * np.abs(J).max())


@settings(max_examples=15)
@given(top=tops(), w=st.floats(0.5, 20.0), mu=st.floats(0.01, 2.0), pole=st.sampled_from([1, -1]))
def test_complex_matrix_reproduces_real_spectrum(top, w, mu, pole):
    """The eigenvalues of the 6x6 real Jacobian are those of the complex 3x3 matrix and their conjugates."""
    omega3 = w * np.sqrt(top.g / top.R)
    M = A.linearised_sliding_matrix(top, omega3, pole, mu)
    Jr = np.block([[M.real, -M.imag], [M.imag, M.real]])      # (Re xi, Im xi) ordering
    ev6 = np.sort_complex(np.linalg.eigvals(Jr))
    ev3 = np.linalg.eigvals(M)
    both = np.sort_complex(np.concatenate([ev3, ev3.conj()]))
    assert np.allclose(ev6, both, rtol=1e-8, atol=1e-8 * np.abs(ev3).max())


@pytest.mark.parametrize("params", [
    dict(m=sp.Rational(1, 50), R=sp.Rational(1, 50), alpha=sp.Rational(3, 10), I3=sp.Rational(8, 1000000),
         I1=sp.Rational(94, 100) * sp.Rational(8, 1000000), g=sp.Rational(981, 100), mu=sp.Rational(3, 10)),
    dict(m=sp.Rational(1, 3), R=sp.Rational(1, 7), alpha=sp.Rational(1, 2), I3=sp.Rational(1, 90),
         I1=sp.Rational(1, 80), g=sp.Rational(10), mu=sp.Rational(2))])
def test_threshold_is_root_on_imaginary_axis(params):
    """p(i w) = 0 exactly at the threshold spin with w = omega_z/(1 -+ alpha) (exact rational parameters)."""
    for pole in (1, -1):
        _, M, s = A.symbolic_linearisation(pole)
        subs = {s[k]: v for k, v in params.items()}
        lam_thr2 = (params["m"] * params["g"] * params["R"] * params["alpha"] * params["I3"]
                    * (1 - pole * params["alpha"]) ** 4
                    / (pole * (params["I1"] / params["I3"] - 1) + params["alpha"]))
        w3 = pole * sp.sqrt(lam_thr2) / ((1 - pole * params["alpha"]) * params["I3"])  # omega_z = |...|
        varpi = pole * w3 / (1 - pole * params["alpha"])                              # omega_z/(1 -+ alpha)
        x = sp.Symbol("x")
        p = M.subs(subs).subs(s["omega3"], w3).charpoly(x).as_expr()
        assert sp.expand(p.subs(x, sp.I * varpi)) == 0
        # and not at a neighbouring spin (the test can fail)
        p2 = M.subs(subs).subs(s["omega3"], w3 * sp.Rational(11, 10)).charpoly(x).as_expr()
        assert sp.expand(p2.subs(x, sp.I * varpi * sp.Rational(11, 10))) != 0


@settings(max_examples=20)
@given(top=tops(), mu=st.floats(0.05, 2.0), pole=st.sampled_from([1, -1]))
def test_stability_changes_at_threshold(top, mu, pole):
    """Largest real part < 0 just on the stable side of lambda_+- and > 0 just on the other side."""
    assume(inverting(top))
    lt = A.vertical_spin_lambda_threshold(top, pole)
    rates = []
    for f in (0.97, 1.03):
        omega3 = f * lt / ((1 - pole * top.alpha) * top.I3) * pole
        assert np.isclose(abs(A.vertical_spin_lambda(top, omega3, pole)), f * lt)
        rates.append(A.linearised_sliding_eigenvalues(top, omega3, pole, mu)[0].real)
    below, above = rates
    if pole == 1:
        assert below < 0 < above
    else:
        assert above < 0 < below


def test_vectorised_eigenvalues_equal_scalar_ones():
    top = DEFAULT_TOP
    w = np.array([[-80.0, -20.0, 5.0], [30.0, 60.0, 150.0]])
    for pole in (1, -1):
        ev = A.linearised_sliding_eigenvalues(top, w, pole, 0.4)
        assert ev.shape == (2, 3, 3)
        for idx in np.ndindex(w.shape):
            M = A.linearised_sliding_matrix(top, float(w[idx]), pole, 0.4)
            direct = np.linalg.eigvals(M)
            assert np.allclose(np.sort_complex(ev[idx]), np.sort_complex(direct), rtol=1e-12, atol=1e-10)
            assert A.growth_rate(top, w[idx], pole, 0.4) == direct.real.max()
    with pytest.raises(ValueError, match="omega3 must be finite"):
        A.growth_rate(top, [np.nan], 1, 0.3)


def test_thresholds_infinite_outside_the_inverting_range():
    t1 = DEFAULT_TOP.__class__(m=0.02, R=0.02, alpha=0.3, I1=0.6 * 8e-6, I3=8e-6)   # gamma < 1 - alpha
    assert A.vertical_spin_lambda_threshold(t1, 1) == np.inf
    t2 = DEFAULT_TOP.__class__(m=0.02, R=0.02, alpha=0.3, I1=1.4 * 8e-6, I3=8e-6)   # gamma > 1 + alpha
    assert A.inverted_spin_threshold(t2) == np.inf
    # no change of stability: theta = 0 stays stable, theta = pi unstable, at all spins
    for w in (5.0, 50.0, 500.0):
        assert A.linearised_sliding_eigenvalues(t1, w, 1, 0.3)[0].real < 0
        assert A.linearised_sliding_eigenvalues(t2, w, -1, 0.3)[0].real > 0


@pytest.mark.parametrize("pole, f, mu, t_end, stable", [
    (-1, 0.85, 0.3, 2.0, False), (-1, 1.15, 0.3, 6.0, True),
    (1, 0.7, 1.0, 4.0, True), (1, 1.3, 1.0, 4.0, False)])
def test_threshold_against_sliding_simulation(pole, f, mu, t_end, stable):
    """Tilted 0.02 rad off the vertical spin: the tilt dies out on the stable side and grows on the other."""
    top = DEFAULT_TOP
    lam = f * A.vertical_spin_lambda_threshold(top, pole)
    (tr,) = A.perturbed_vertical_spins(top, pole, [lam], 0.02, np.linspace(0, t_end, 401), mu,
                                       rtol=1e-10, atol=1e-12)
    assert np.isclose(tr.lam[0], lam, rtol=1e-12)
    assert tr.contact_lost_at is None and tr.singular_at is None
    tilt = np.abs(np.arcsin(np.hypot(tr.e3[:, 0], tr.e3[:, 1])))
    late = tilt[-40:].max()
    if stable:
        assert late < 0.25 * 0.02
    else:
        assert late > 3 * 0.02


def test_pole_wobble_period_against_simulation():
    """Near the stable inverted spin the wobble period of theta is the beat of the two slowest modes."""
    top = DEFAULT_TOP
    lam = 1.3 * A.inverted_spin_threshold(top)
    y0 = A.vertical_spin_state(top, -1, lam, 0.01)
    tr = simulate_sliding(top, y0, np.arange(0, 6.0, 5e-4), 0.3, rtol=1e-10, atol=1e-12)
    from ttlib.inversion import wobble_cycles
    cyc = wobble_cycles(tr.t, tr.theta)
    late = cyc.period[cyc.t_start > 3.0]
    pred = A.pole_wobble_period(top, tr.omega3[-1], -1, 0.3)
    assert np.allclose(late, pred, rtol=0.02)


# ----------------------------------------------------------------------------- tumbling states
@settings(phases=SLOW_PHASES, max_examples=8)
@given(top=tops(), theta=st.floats(0.2, np.pi - 0.2), mu=st.floats(0.05, 1.0))
def test_tumbling_states_are_gliding_free_solutions(top, theta, mu):
    """From a tumbling state the sliding top keeps theta, E, g_n = mg and v_A = 0 (friction does no work)."""
    phid, w3, lam = A.tumbling_states(top, theta)
    assume(np.isfinite(phid))
    y0 = np.array([theta, 0.0, 0.0, 0.0, float(phid), float(w3)])
    T = 10 * 2 * np.pi / phid
    tr = simulate_sliding(top, y0, np.linspace(0, T, 50), mu, v0=[0.0, 0.0])
    vscale = top.R * np.abs(tr.omega).max()
    assert np.abs(tr.sliding_velocity).max() < 1e-7 * vscale
    assert np.abs(tr.theta - theta).max() < 1e-7
    assert np.allclose(tr.normal_force, top.m * top.g, rtol=1e-7)
    assert np.allclose(tr.lam, lam, rtol=1e-9)
    assert np.abs(tr.E - tr.E[0]).max() < 1e-9 * tr.E[0]


@settings(max_examples=25)
@given(top=tops(), u=st.floats(0.03, 0.97), mu=st.floats(0.05, 2.0))
def test_tumbling_stable_where_lambda_increases(top, u, mu):
    """A tumbling state is asymptotically stable where lambda(theta) increases along the branch, unstable
    where it decreases (a fold exchanges stability); at mu = 0 the eigenvalues are purely imaginary."""
    assume(inverting(top))
    theta = u * np.pi
    ev = A.tumbling_eigenvalues(top, theta, mu)
    scale = float(A.tumbling_states(top, theta)[0])
    assert ev.shape == (5,)
    assert np.all(np.abs(ev) > 1e-6 * scale)          # the neutral ones were removed, not these
    h = 1e-5
    _, _, lam = A.tumbling_states(top, np.array([theta - h, theta + h]))
    slope = (lam[1] - lam[0]) / (2 * h) / float(A.tumbling_states(top, theta)[2])
    assume(abs(slope) > 1e-3 and abs(ev[0].real) > 1e-7 * scale)   # away from a fold
    assert (ev[0].real < 0) == (slope > 0)
    ev0 = A.tumbling_eigenvalues(top, theta, 0.0)
    assert np.all(np.abs(ev0.real) < 1e-6 * scale)


def test_tumbling_fold_unstable_example():
    """A top whose branch first falls from lambda_+: unstable there, stable past the minimum of lambda."""
    top = DEFAULT_TOP.__class__(m=0.5, R=0.0625, alpha=0.375, I1=0.000732421875, I3=0.0009765625)
    th = np.linspace(0.05, 1.2, 47)
    lam = A.tumbling_states(top, th)[2]
    k = np.argmin(lam)
    assert 0 < k < th.size - 1                       # lambda(theta) has an interior minimum
    rate = A.tumbling_growth_rate(top, th, 0.25)
    assert np.all(rate[: k - 1] > 0) and np.all(rate[k + 2:] < 0)
    with pytest.raises(ValueError, match="not increasing"):
        A.tumbling_inclination(top, 0.5 * (lam[k] + lam[-1]))


def test_tumbling_states_of_the_default_top_all_stable():
    th = np.linspace(0.02, np.pi - 0.02, 40)
    assert np.all(A.tumbling_growth_rate(DEFAULT_TOP, th, 0.3) < 0)
    assert np.all(np.diff(A.tumbling_states(DEFAULT_TOP, th)[2]) > 0)


def test_tumbling_decay_rate_against_simulation():
    """Tilted 0.02 rad off the tumbling state at theta = 1.9: the wobble amplitude decays at the slowest rate."""
    top = DEFAULT_TOP
    theta = 1.9
    phid, w3, _ = A.tumbling_states(top, theta)
    y0 = np.array([theta + 0.02, 0.0, 0.0, 0.0, float(phid), float(w3)])
    tr = simulate_sliding(top, y0, np.arange(0.0, 8.0, 1e-3), 0.3, v0=[0.0, 0.0], rtol=1e-10, atol=1e-12)
    from ttlib.inversion import wobble_cycles
    cyc = wobble_cycles(tr.t, tr.theta)
    amp = 0.5 * (0.5 * (cyc.theta_max + cyc.theta_max_next) - cyc.theta_min)
    late = cyc.t_start > 2.0
    slope = np.polyfit(cyc.t_start[late], np.log(amp[late]), 1)[0]
    rate = A.tumbling_eigenvalues(top, theta, 0.3)[0]
    assert np.isclose(slope, rate.real, rtol=0.05)
    assert np.isclose(2 * np.pi / np.median(cyc.period), abs(rate.imag), rtol=0.05)
    # and theta returns to the tumbling state of the (slightly changed) lambda
    assert abs(tr.theta[-1] - A.asymptotic_inclination(top, tr.lam[0])) < 1e-3


@settings(max_examples=40)
@given(tops(), st.floats(0.0, np.pi))
def test_tumbling_states_closed_form(top, theta):
    """tumbling_states (from stability.tumbling_rates and the integrals) against the closed forms
    phi_dot^2 = mgR alpha / (I3 (alpha + (gamma - 1) cos theta)), lambda = phi_dot (I1 sin^2 + I3 (alpha - cos)^2)."""
    phid, w3, lam = A.tumbling_states(top, theta)
    c, s = np.cos(theta), np.sin(theta)
    den = top.I3 * (top.alpha + (top.gamma - 1.0) * c)
    if den <= 0:
        assert np.isnan(phid) and np.isnan(w3) and np.isnan(lam)
        return
    ref = np.sqrt(top.mgR * top.alpha / den)
    assert phid == pytest.approx(ref, rel=1e-12)
    assert w3 == pytest.approx(ref * (c - top.alpha), rel=1e-12, abs=1e-12 * ref)
    assert lam == pytest.approx(ref * (top.I1 * s**2 + top.I3 * (top.alpha - c) ** 2), rel=1e-11)


def test_tumbling_branch_joins_the_thresholds():
    top = DEFAULT_TOP
    _, _, lam = A.tumbling_states(top, np.array([0.0, np.pi]))
    assert np.isclose(lam[0], A.vertical_spin_lambda_threshold(top, 1), rtol=1e-12)
    assert np.isclose(lam[1], A.inverted_spin_threshold(top), rtol=1e-12)
    th = A.tumbling_inclination(top, 0.5 * (lam[0] + lam[1]))
    assert np.isclose(A.tumbling_states(top, th)[2], 0.5 * (lam[0] + lam[1]), rtol=1e-12)


def test_asymptotic_inclination_against_long_simulation():
    """Below the inversion threshold the sliding top ends on the predicted tumbling state."""
    top = DEFAULT_TOP
    lam, th_end = A.final_inclinations(top, [60.0], 0.3, 30.0)
    assert np.isclose(lam[0], (np.cos(0.1) - top.alpha) * top.I3 * 60.0, rtol=1e-12)
    pred = A.asymptotic_inclination(top, lam[0])
    assert 0 < pred < np.pi
    assert abs(th_end[0] - pred) < 1e-3
    assert A.asymptotic_inclination(top, 0.5 * A.vertical_spin_lambda_threshold(top, 1)) == 0.0
    assert A.asymptotic_inclination(top, 2 * A.inverted_spin_threshold(top)) == np.pi
    lams = np.array([[0.5, 1.0], [2.0, 10.0]]) * A.vertical_spin_lambda_threshold(top, 1)
    vec = A.asymptotic_inclination(top, lams)
    assert vec.shape == (2, 2)
    assert all(vec[i] == A.asymptotic_inclination(top, lams[i]) for i in np.ndindex(2, 2))
    with pytest.raises(ValueError, match="lam must be finite"):
        A.asymptotic_inclination(top, np.inf)


# ----------------------------------------------------------------------------- conservation laws
@settings(phases=SLOW_PHASES, max_examples=10)
@given(top=tops(), data=st.data(), mu=st.floats(0.0, 1.0))
def test_lambda_conserved_energy_decreasing(top, data, mu):
    """lam constant to integration accuracy; E(t) - E(0) = -int mu g_n |v_A|^2 dt, hence non-increasing."""
    y0 = data.draw(euler_states(top))
    T = 0.5 * np.sqrt(top.R / top.g)
    try:
        tr = simulate_sliding(top, y0, np.linspace(0, T, 801), mu)
    except ValueError:          # an initial state that leaves the plane or is singular: not this test's subject
        assume(False)
    assume(tr.t.size > 20)
    scale = max(abs(tr.lam[0]), top.I3 * np.abs(tr.omega[0]).max(), top.I3 * np.sqrt(top.g / top.R))
    assert np.abs(tr.lam - tr.lam[0]).max() <= 1e-10 * scale
    dissipation = mu * tr.normal_force * np.sum(tr.sliding_velocity**2, axis=1)
    assert np.all(dissipation >= 0)
    from scipy.integrate import cumulative_simpson
    lost = cumulative_simpson(dissipation, x=tr.t, initial=0.0)
    E_scale = abs(tr.E[0]) + top.I3 * np.abs(tr.omega[0]).max() ** 2
    assert np.allclose(tr.E - tr.E[0], -lost, atol=1e-6 * E_scale)
    assert np.all(np.diff(tr.E) <= 1e-11 * E_scale)


def test_jellett_conserved_for_any_contact_force_symbolically():
    """d/dt(L.a) = (a x F).a + L.(R alpha omega x e3) = 0 for an arbitrary force F and any omega, e3."""
    R, al, I1, I3 = sp.symbols("R alpha I_1 I_3", positive=True)
    w = sp.Matrix(sp.symbols("w1:4", real=True))
    e3 = sp.Matrix(sp.symbols("n1:4", real=True))
    F = sp.Matrix(sp.symbols("F1:4", real=True))
    Z = sp.Matrix([0, 0, 1])
    a = R * (al * e3 - Z)
    L = I1 * w + (I3 - I1) * w.dot(e3) * e3      # valid for a unit e3; the identity below does not need |e3| = 1
    rate = a.cross(F).dot(a) + L.dot(R * al * w.cross(e3))
    assert sp.expand(rate) == 0
    # and the energy balance: d/dt E = F . v_A for m v' = F - m g z, L' = a x F, s_z' = v_z
    m, g = sp.symbols("m g", positive=True)
    v = sp.Matrix(sp.symbols("v1:4", real=True))
    # E = m v^2/2 + omega.L/2 + m g s_z; d(omega.L/2)/dt = omega.L' for the rigid body
    dE = v.dot(F - m * g * Z) + w.dot(a.cross(F)) + m * g * v[2]
    assert sp.expand(dE - F.dot(v + w.cross(a))) == 0


# ----------------------------------------------------------------------------- errors
def test_errors():
    top = DEFAULT_TOP
    with pytest.raises(ValueError, match="pole must be"):
        A.linearised_sliding_eigenvalues(top, 10.0, 0, 0.3)
    with pytest.raises(ValueError, match="pole must be"):
        A.vertical_spin_lambda_threshold(top, True)
    with pytest.raises(ValueError, match="mu must be"):
        A.linearised_sliding_matrix(top, 10.0, 1, -1.0)
    with pytest.raises(ValueError, match="theta must lie strictly"):
        A.tumbling_eigenvalues(top, 0.0, 0.3)
    with pytest.raises(ValueError, match="no tumbling state"):
        A.tumbling_eigenvalues(DEFAULT_TOP.__class__(m=0.02, R=0.02, alpha=0.1, I1=1.5 * 8e-6, I3=8e-6), 2.5, 0.3)
    with pytest.raises(ValueError, match="tilt must lie"):
        A.vertical_spin_state(top, 1, 1e-4, 2.0)
    with pytest.raises(ValueError, match="theta must lie"):
        A.tumbling_states(top, 4.0)
    with pytest.raises(ValueError, match="outside"):
        A.tumbling_inclination(top, 10 * A.inverted_spin_threshold(top))
    bad = DEFAULT_TOP.__class__(m=0.02, R=0.02, alpha=0.3, I1=0.6 * 8e-6, I3=8e-6)
    with pytest.raises(ValueError, match="1 - alpha < gamma"):
        A.asymptotic_inclination(bad, 1e-4)
    with pytest.raises(ValueError, match="alpha = cos"):
        A.vertical_spin_state(DEFAULT_TOP.__class__(m=0.02, R=0.02, alpha=np.cos(0.3), I1=8e-6, I3=8e-6),
                              1, 1e-4, 0.3)


# ----------------------------------------------------------------------------- the derivations of chapter 8 in sympy
def test_sliding_conservation_identities_vanish():
    """d(L.a)/dt = 0 and dE/dt = F.v_A for any contact force (the simulations above check both numerically)."""
    ids = A.sliding_conservation_identities()
    assert set(ids) == {"d(L.a)/dt", "dE/dt - F.v_A"}
    assert all(expr == 0 for expr in ids.values())


@settings(max_examples=10, deadline=None)
@given(tops(), st.floats(0.05, np.pi - 0.05))
def test_tumbling_symbolic_against_the_numerical_states(top, theta):
    """The sympy torque balance gives the phi_dot, omega3 and lambda of tumbling_states (stability.tumbling_rates)."""
    sym = A.tumbling_symbolic()
    m, g, R, al, I1, I3, th, phid = sym["symbols"]
    phid_num, w3_num, lam_num = A.tumbling_states(top, theta)
    assume(np.isfinite(phid_num))
    vals = {m: top.m, g: top.g, R: top.R, al: top.alpha, I1: top.I1, I3: top.I3, th: theta}
    assert float(sym["phi_dot2"].subs(vals)) == pytest.approx(phid_num**2, rel=1e-12)
    vals[phid] = phid_num
    assert float(sym["omega3"].subs(vals)) == pytest.approx(w3_num, rel=1e-12, abs=1e-12 * phid_num)
    assert float(sym["lam"].subs(vals)) == pytest.approx(lam_num, rel=1e-12)


def test_tumbling_branch_ends_and_crossings_are_the_thresholds():
    """lambda^2 at the ends of the tumbling branch = lambda^2 where a root of the linearisation crosses the
    imaginary axis = vertical_spin_lambda_threshold^2; numerically the growth rate changes sign there."""
    top = DEFAULT_TOP
    sym = A.tumbling_symbolic()
    m, g, R, al, I1, I3, _, _ = sym["symbols"]
    vals = {m: top.m, g: top.g, R: top.R, al: top.alpha, I3: top.I3, sp.Symbol("gamma", positive=True): top.gamma}
    for pole, end in ((1, sym["lam2_theta0"]), (-1, sym["lam2_thetapi"])):
        thr = A.vertical_spin_lambda_threshold(top, pole)
        assert float(end.subs(vals)) == pytest.approx(thr**2, rel=1e-12)
        cross = A.vertical_spin_crossings(pole)
        assert sp.simplify(cross["lam2"] - cross["closed"]) == 0
        s = cross["symbols"]
        num = {s["m"]: top.m, s["g"]: top.g, s["R"]: top.R, s["alpha"]: top.alpha, s["I1"]: top.I1, s["I3"]: top.I3}
        assert float(cross["lam2"].subs(num)) == pytest.approx(thr**2, rel=1e-12)
        w_thr = thr / abs(float(A.vertical_spin_lambda(top, 1.0, pole)))
        rates = A.growth_rate(top, np.array([0.97, 1.03]) * w_thr, pole, 0.3)
        assert rates[0] * rates[1] < 0
    with pytest.raises(ValueError, match="pole must be"):
        A.vertical_spin_crossings(0)
