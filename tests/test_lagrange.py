"""The Lagrange top: equations, integrals, the closed-form solution against direct integration, special motions."""
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings, strategies as st
from scipy.special import ellipk

from ttlib import euler_to_vector
from ttlib.kinematics import moving_frame
from ttlib.lagrange import LagrangeTop

from conftest import SLOW_PHASES

TOP = LagrangeTop(I1=1.0, I3=0.8, Mgl=1.0)


@st.composite
def lagrange_tops(draw, sign: float | None = None) -> LagrangeTop:
    """A random top: I1 in [0.5, 2], I3/I1 in [0.1, 2], |Mgl| in [0.2, 3] (sign given or drawn)."""
    I1 = draw(st.floats(0.5, 2.0))
    I3 = draw(st.floats(0.1, 2.0)) * I1
    if sign is None:
        sign = draw(st.sampled_from([-1.0, 1.0]))
    return LagrangeTop(I1=I1, I3=I3, Mgl=sign * draw(st.floats(0.2, 3.0)))


@st.composite
def lagrange_states(draw, margin: float = 0.25) -> np.ndarray:
    """A random Euler state with theta in [margin, pi - margin] and |omega3| >= 0.1 (never a planar pendulum)."""
    theta = draw(st.floats(margin, np.pi - margin))
    phi = draw(st.floats(-np.pi, np.pi))
    psi = draw(st.floats(-np.pi, np.pi))
    theta_dot = draw(st.floats(-2.0, 2.0))
    phi_dot = draw(st.floats(-3.0, 3.0))
    omega3 = draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.1, 10.0))
    return np.array([theta, phi, psi, theta_dot, phi_dot, omega3])


def _LzE(top, y):
    return top.integrals(y[0], y[3], y[4], y[5])


def _wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


# ------------------------------------------------------------------ parameters
@pytest.mark.parametrize("kwargs, msg", [
    (dict(I1=0.0, I3=0.5, Mgl=1.0), r"^I1 must be positive, got 0.0"),
    (dict(I1=-1.0, I3=0.5, Mgl=1.0), r"^I1 must be positive"),
    (dict(I1=1.0, I3=0.0, Mgl=1.0), r"^I3 must be positive"),
    (dict(I1=1.0, I3=2.5, Mgl=1.0), r"^I3 must not exceed 2\*I1"),
    (dict(I1=1.0, I3=0.5, Mgl=np.inf), r"^Mgl must be finite"),
    (dict(I1=np.nan, I3=0.5, Mgl=1.0), r"^I1 must be finite"),
    (dict(I1="1", I3=0.5, Mgl=1.0), r"^I1 must be a real number"),
    (dict(I1=1.0, I3=0.5, Mgl=True), r"^Mgl must be a real number"),
])
def test_bad_parameters_rejected(kwargs, msg):
    with pytest.raises(ValueError, match=msg):
        LagrangeTop(**kwargs)


def test_parameters_are_frozen_floats():
    top = LagrangeTop(2, 1, -3)
    assert isinstance(top.I1, float) and top.Mgl == -3.0
    assert LagrangeTop(1.0, 2.0, 0.0).I3 == 2.0          # I3 = 2 I1 (a flat disc) is allowed
    with pytest.raises(AttributeError):
        top.I1 = 3.0


# ------------------------------------------------------------------ equations
def test_euler_lagrange_equations_match_sympy():
    """euler_rhs equals the Euler-Lagrange equations of the Lagrangian, derived here with sympy."""
    t = sp.symbols("t")
    I1, I3, Mgl = sp.symbols("I1 I3 Mgl", positive=True)
    th, ph, ps = (sp.Function(n)(t) for n in ("theta", "phi", "psi"))
    lag = (I1 / 2 * (th.diff(t) ** 2 + ph.diff(t) ** 2 * sp.sin(th) ** 2)
           + I3 / 2 * (ps.diff(t) + ph.diff(t) * sp.cos(th)) ** 2 - Mgl * sp.cos(th))
    eqs = [sp.diff(lag.diff(q.diff(t)), t) - lag.diff(q) for q in (th, ph, ps)]
    acc = sp.solve(eqs, [q.diff(t, 2) for q in (th, ph, ps)], dict=True)[0]
    a, b, c, ad, bd, cd = sp.symbols("a b c ad bd cd")
    sub = {th.diff(t): ad, ph.diff(t): bd, ps.diff(t): cd}
    rep = lambda e: e.subs(sub).subs({th: a, ph: b, ps: c})  # noqa: E731
    thdd, phdd, psdd = (rep(acc[q.diff(t, 2)].subs(sub)) for q in (th, ph, ps))
    w3dot = psdd + phdd * sp.cos(a) - bd * ad * sp.sin(a)          # d/dt (psi_dot + phi_dot cos theta)
    top = LagrangeTop(1.3, 0.9, -0.7)
    vals = {I1: top.I1, I3: top.I3, Mgl: top.Mgl}
    fns = [sp.lambdify((a, ad, bd, cd), e.subs(vals), "numpy") for e in (thdd, phdd, w3dot)]
    rng = np.random.default_rng(3)
    for _ in range(30):
        theta, thd, phd, w3 = rng.uniform(0.05, 3.1), *rng.normal(0, 3, 3)
        psd = w3 - phd * np.cos(theta)
        dy = top.euler_rhs(0.0, [theta, 0.2, 0.1, thd, phd, w3])
        assert np.isclose(dy[3], fns[0](theta, thd, phd, psd), rtol=1e-12, atol=1e-12)
        assert np.isclose(dy[4], fns[1](theta, thd, phd, psd), rtol=1e-12, atol=1e-12)
        assert np.isclose(dy[5], fns[2](theta, thd, phd, psd), rtol=0, atol=1e-11)
        assert np.isclose(dy[2], psd)


@given(st.data())
def test_vector_and_euler_forms_agree(data):
    """d/dt of the vector state computed by the chain rule from euler_rhs equals vector_rhs (fixes the torque's sign)."""
    top = data.draw(lagrange_tops())
    y = data.draw(lagrange_states(margin=0.05))
    dy = top.euler_rhs(0.0, y)
    th, ph, _, thd, phd, w3 = y
    e1, e2, e3 = moving_frame(th, ph)
    s, c = np.sin(th), np.cos(th)
    wref = phd * np.array([0.0, 0.0, 1.0]) + thd * e2
    de1, de2, de3 = np.cross(wref, e1), np.cross(wref, e2), np.cross(wref, e3)
    thdd, phdd, w3d = dy[3], dy[4], dy[5]
    omega_dot = (-(phdd * s + phd * c * thd) * e1 - phd * s * de1 + thdd * e2 + thd * de2
                 + w3d * e3 + w3 * de3)
    vec = top.vector_rhs(0.0, euler_to_vector(y))
    scale = np.linalg.norm(omega_dot) + np.linalg.norm(vec[:3]) + 1.0
    assert np.allclose(vec[:3], omega_dot, atol=1e-12 * scale, rtol=0)
    assert np.allclose(vec[3:], de3, atol=1e-12 * (1 + np.linalg.norm(de3)))


def test_torque_sign_is_physical():
    """A standing top released at rest falls away from the vertical, a hanging one swings back."""
    y = euler_to_vector([0.3, 0.0, 0.0, 0.0, 0.0, 0.0])
    for Mgl, sign in ((2.0, 1.0), (-2.0, -1.0)):
        top = LagrangeTop(1.0, 0.5, Mgl)
        assert sign * top.euler_rhs(0.0, [0.3, 0, 0, 0, 0, 0])[3] > 0
        # e3 = (sin, 0, cos): d omega/dt = Mgl (z x e3)/I1 = Mgl sin(0.3) y_hat, which tilts e3 further along +x
        assert np.allclose(top.vector_rhs(0.0, y)[:3], [0.0, Mgl * np.sin(0.3), 0.0])
        traj = top.simulate([0.3, 0, 0, 0, 0, 0], np.linspace(0, 0.2, 3))
        assert sign * (traj.theta[-1] - 0.3) > 0


def test_rhs_vectorised_and_regular_at_the_poles():
    ys = np.array([[0.4, 0.1, 0.2, 0.3, -0.5, 2.0], [2.5, -1.0, 0.0, -0.1, 0.4, -3.0]]).T
    batch = TOP.euler_rhs(0.0, ys)
    assert np.allclose(batch, np.array([TOP.euler_rhs(0.0, ys[:, i]) for i in range(2)]).T, rtol=1e-15)
    vb = TOP.vector_rhs(0.0, euler_to_vector(ys))
    assert np.allclose(vb, np.array([TOP.vector_rhs(0.0, euler_to_vector(ys[:, i])) for i in range(2)]).T)
    for th in (0.0, np.pi):                      # a vertical spin is an equilibrium of the vector form
        assert np.allclose(TOP.vector_rhs(0.0, euler_to_vector([th, 0, 0, 0, 0, 7.0])), 0.0, atol=1e-15)


def test_euler_rhs_refuses_the_poles():
    with pytest.raises(ValueError, match="singular at theta = 0 and theta = pi"):
        TOP.euler_rhs(0.0, [0.0, 0, 0, 0.1, 0, 3.0])
    with pytest.raises(ValueError, match="singular"):
        TOP.euler_rhs(0.0, [np.pi, 0, 0, 0.1, 0, 3.0])


@pytest.mark.parametrize("bad", [np.zeros(5), np.zeros((7, 2)), [np.nan] * 6, 3.0])
def test_malformed_states_rejected(bad):
    with pytest.raises(ValueError, match=r"^y must"):
        TOP.vector_rhs(0.0, bad)
    with pytest.raises(ValueError, match=r"^y must"):
        TOP.euler_rhs(0.0, bad)


# ------------------------------------------------------------------ integrals
@given(st.data())
def test_integrals_agree_with_vector_formulas(data):
    """L3 = L.e3, Lz = L.z, E = omega.L/2 + Mgl z.e3 from the vector state equal the Euler-angle formulas."""
    top = data.draw(lagrange_tops())
    y = data.draw(lagrange_states(margin=0.0))
    L3, Lz, E = _LzE(top, y)
    vL3, vLz, vE = top.vector_integrals(euler_to_vector(y))
    scale = top.I1 * np.abs(y[3:]).max() + top.I3 * abs(y[5])
    assert np.isclose(L3, vL3, atol=1e-13 * scale) and np.isclose(Lz, vLz, atol=1e-13 * scale)
    assert np.isclose(E, vE, rtol=1e-13, atol=1e-13 * (abs(top.Mgl) + scale * np.abs(y[3:]).max()))


@given(st.data())
def test_effective_potential_and_cubic_identities(data):
    """E = I1 theta_dot^2/2 + V_eff and f(cos theta) = (sin theta theta_dot)^2 along any state."""
    top = data.draw(lagrange_tops())
    y = data.draw(lagrange_states(margin=0.01))
    L3, Lz, E = _LzE(top, y)
    V = top.effective_potential(y[0], L3, Lz)
    assert np.isclose(E, 0.5 * top.I1 * y[3] ** 2 + V, rtol=1e-12, atol=1e-12 * (abs(top.Mgl) + abs(E)))
    coeffs, roots = top.cubic(L3, Lz, E)
    fu = np.polyval(coeffs, np.cos(y[0]))
    scale = np.abs(coeffs).sum()
    assert np.isclose(fu, (np.sin(y[0]) * y[3]) ** 2, rtol=1e-10, atol=1e-12 * scale)
    assert np.all(np.abs(np.polyval(coeffs, roots)) <= 1e-9 * scale * np.maximum(1, np.abs(roots)) ** 3)


def test_cubic_coefficients_match_sympy():
    u, E, L3, Lz, I1, I3, Mgl = sp.symbols("u E L3 Lz I1 I3 Mgl")
    f = 2 / I1 * (E - L3**2 / (2 * I3) - Mgl * u) * (1 - u**2) - ((Lz - L3 * u) / I1) ** 2
    poly = sp.Poly(sp.expand(f), u)
    for top, (l3, lz, e) in ((TOP, (1.0, 0.3, 2.0)), (LagrangeTop(1.4, 0.3, -0.8), (-2.0, 0.7, 9.0)),
                             (LagrangeTop(1.1, 0.9, 0.0), (0.5, -0.2, 3.0))):
        vals = {E: e, L3: l3, Lz: lz, I1: top.I1, I3: top.I3, Mgl: top.Mgl}
        ref = [float(poly.coeff_monomial(u**k).subs(vals)) for k in (3, 2, 1, 0)]
        coeffs, roots = top.cubic(l3, lz, e)
        assert np.allclose(coeffs, ref, rtol=1e-14, atol=1e-15)
        assert roots.size == (3 if top.Mgl != 0 else 2) and np.all(np.diff(roots) >= 0)
        th1, th2 = top.turning_points(l3, lz, e)
        inside = roots[(roots >= -1) & (roots <= 1)]
        assert np.allclose(inside, [np.cos(th2), np.cos(th1)], rtol=0, atol=1e-14)


def test_effective_potential_at_the_poles():
    top = LagrangeTop(1.2, 0.7, 0.9)
    L3 = 1.7
    assert top.effective_potential(0.0, L3, L3) == pytest.approx(L3**2 / (2 * top.I3) + top.Mgl, rel=1e-15)
    assert top.effective_potential(np.pi, L3, -L3) == pytest.approx(L3**2 / (2 * top.I3) - top.Mgl, rel=1e-15)
    assert np.isposinf(top.effective_potential(0.0, L3, 0.5))
    assert np.isposinf(top.effective_potential(np.pi, L3, 0.5))
    # the finite limit is the limit: close to the pole V_eff is close to it, computed from the plain formula
    th = 1e-5
    plain = (L3 - L3 * np.cos(th)) ** 2 / (2 * top.I1 * np.sin(th) ** 2) + L3**2 / (2 * top.I3) + top.Mgl * np.cos(th)
    assert top.effective_potential(th, L3, L3) == pytest.approx(plain, rel=1e-9)
    v = top.effective_potential(np.array([0.0, 1.0, np.pi]), L3, np.array([[L3], [-L3]]))
    assert v.shape == (2, 3) and np.isfinite(v[0, 0]) and np.isfinite(v[1, 2]) and np.isinf(v[0, 2])


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_integrals_conserved_along_simulate(data):
    top = data.draw(lagrange_tops())
    y0 = data.draw(lagrange_states())
    L3, Lz, E = _LzE(top, y0)
    T = top.nutation_period(L3, Lz, E)
    traj = top.simulate(y0, np.linspace(0, 20 * T, 4001))
    scale_L = top.I1 * np.abs(traj.omega).max() + top.I3 * abs(y0[5])
    assert np.abs(traj.L3 - L3).max() < 1e-12 * scale_L
    assert np.abs(traj.Lz - Lz).max() < 1e-12 * scale_L
    assert np.abs(traj.E - E).max() < 1e-12 * (abs(E) + abs(top.Mgl) + scale_L * np.abs(traj.omega).max())
    assert np.allclose(np.linalg.norm(traj.e3, axis=1), 1.0, atol=1e-15)


# ------------------------------------------------------------- the closed form
@pytest.mark.parametrize("sign", [1.0, -1.0, 0.0], ids=["standing", "hanging", "free"])
@settings(max_examples=12, phases=SLOW_PHASES)
@given(data=st.data())
def test_closed_form_matches_integration(sign, data):
    """exact_motion (Jacobi functions, elliptic integrals) equals simulate (DOP853 on the vector form) over 4 periods."""
    top = data.draw(lagrange_tops(sign))
    y0 = data.draw(lagrange_states())
    L3, Lz, E = _LzE(top, y0)
    T = top.nutation_period(L3, Lz, E)
    t = np.linspace(0, 4 * T, 801)
    sim = top.simulate(y0, t)
    ex = top.exact_motion(y0, t)
    assert np.abs(ex.e3 - sim.e3).max() < 1e-10
    assert np.abs(ex.theta - sim.theta).max() < 1e-10
    # near a pole phi and psi are ill-conditioned (d phi ~ |d e3|/sin theta): scale their tolerance
    amp = max(1.0, 0.2 / np.sin(sim.theta).min())
    assert np.abs(ex.phi - sim.phi).max() < 1e-10 * amp
    assert np.abs(ex.psi - sim.psi).max() < 1e-10 * amp * max(1.0, np.abs(sim.psi - y0[2]).max() / 10)
    rate = 1 + np.abs(sim.omega).max()
    assert np.abs(ex.theta_dot - sim.theta_dot).max() < 1e-10 * rate * amp
    assert np.abs(ex.phi_dot - sim.phi_dot).max() < 1e-10 * rate * amp**2
    assert np.allclose(ex.omega, sim.omega, rtol=0, atol=1e-10 * rate)
    assert np.allclose(ex.omega3, y0[5]) and np.allclose(ex.E, E) and np.allclose(ex.Lz, Lz)


@given(st.data())
def test_closed_form_is_a_flow(data):
    """Restarting the closed form from its own state at t1 gives the same motion (any times, negative included)."""
    top = data.draw(lagrange_tops(data.draw(st.sampled_from([-1.0, 0.0, 1.0]))))
    y0 = data.draw(lagrange_states())
    t1 = data.draw(st.floats(-5.0, 5.0))
    t = np.array([3.0, -2.0, 0.0, 7.5, t1])
    ex = top.exact_motion(y0, t)
    assert np.allclose([ex.theta[2], ex.phi[2], ex.psi[2], ex.theta_dot[2], ex.phi_dot[2]], y0[:5],
                       rtol=0, atol=1e-12 * (1 + np.abs(y0).max()))
    y1 = np.array([ex.theta[4], ex.phi[4], ex.psi[4], ex.theta_dot[4], ex.phi_dot[4], y0[5]])
    assume(0.01 < y1[0] < np.pi - 0.01)
    re = top.exact_motion(y1, t - t1)
    rate = 1 + np.abs(ex.omega).max()
    assert np.allclose(re.theta, ex.theta, rtol=0, atol=1e-10)
    assert np.allclose(re.phi, ex.phi, rtol=0, atol=1e-9 * rate)
    assert np.allclose(re.psi, ex.psi, rtol=0, atol=1e-9 * rate * 10)


@settings(max_examples=8, phases=SLOW_PHASES)
@given(st.data())
def test_period_and_turning_points_against_simulation(data):
    """Started at a turning point, the simulated top is at the other turning point after T/2 and back after T."""
    top = data.draw(lagrange_tops())
    y0 = data.draw(lagrange_states())
    y0[3] = 0.0
    L3, Lz, E = _LzE(top, y0)
    th1, th2 = top.turning_points(L3, Lz, E)
    assume(th2 - th1 > 1e-3)
    T = top.nutation_period(L3, Lz, E)
    other = th2 if abs(y0[0] - th1) < abs(y0[0] - th2) else th1
    traj = top.simulate(y0, [0.0, 0.5 * T, T])
    assert abs(traj.theta[1] - other) < 1e-10
    assert abs(traj.theta[2] - y0[0]) < 1e-10
    rate = 1 + np.abs(traj.omega).max()
    assert abs(traj.theta_dot[1]) < 1e-9 * rate and abs(traj.theta_dot[2]) < 1e-9 * rate
    # the same from dense sampling: extremes of theta and the spacing of its maxima
    t = np.linspace(0, 6 * T, 12001)
    dense = top.simulate(y0, t)
    assert dense.theta.min() >= th1 - 1e-10 and dense.theta.max() <= th2 + 1e-10
    coeffs, roots = top.cubic(L3, Lz, E)
    inside = roots[(roots >= -1) & (roots <= 1)]
    assert np.allclose(inside, np.cos([dense.theta.max(), dense.theta.min()]), rtol=0, atol=1e-5 * (th2 - th1))
    assert dense.theta.min() < th1 + 1e-5 * (th2 - th1) and dense.theta.max() > th2 - 1e-5 * (th2 - th1)
    d = dense.theta_dot
    i = np.nonzero((d[:-1] > 0) & (d[1:] <= 0))[0]
    crossings = t[i] - d[i] * (t[i + 1] - t[i]) / (d[i + 1] - d[i])
    assert crossings.size >= 5
    assert np.allclose(np.diff(crossings), T, rtol=1e-5)


@settings(max_examples=8, phases=SLOW_PHASES)
@given(st.data())
def test_precession_per_period_against_simulation(data):
    top = data.draw(lagrange_tops(data.draw(st.sampled_from([-1.0, 0.0, 1.0]))))
    y0 = data.draw(lagrange_states())
    L3, Lz, E = _LzE(top, y0)
    T = top.nutation_period(L3, Lz, E)
    dphi, dpsi = top.precession_per_period(L3, Lz, E)
    traj = top.simulate(y0, np.linspace(0.0, 3 * T, 601))
    assert abs(traj.theta[200] - y0[0]) < 1e-10 and abs(traj.theta[600] - y0[0]) < 1e-10
    rate = 1 + np.abs(traj.omega).max()
    amp = max(1.0, 0.2 / np.sin(traj.theta).min())     # phi is ill-conditioned near a pole
    assert abs(traj.phi[200] - traj.phi[0] - dphi) < 1e-10 * rate * amp
    assert abs(traj.psi[200] - traj.psi[0] - dpsi) < 1e-10 * rate * amp * (1 + T)
    assert abs(traj.phi[600] - traj.phi[0] - 3 * dphi) < 3e-10 * rate * amp


@pytest.mark.parametrize("Mgl, theta0", [(-0.2, 0.25), (0.2, np.pi - 0.25), (0.0, 0.3)])
def test_orbit_grazing_a_pole(Mgl, theta0):
    """Released at rest with a weak spin, the axis passes within ~1e-3 of a pole: e3 still agrees to 1e-11."""
    top = LagrangeTop(0.5, 0.05, Mgl)
    y0 = np.array([theta0, 0.0, 0.0, 0.0 if Mgl else 0.5, 0.0, -0.1])
    L3, Lz, E = _LzE(top, y0)
    T = top.nutation_period(L3, Lz, E)
    t = np.linspace(0, 4 * T, 801)
    sim, ex = top.simulate(y0, t), top.exact_motion(y0, t)
    s_min = np.sin(top.turning_points(L3, Lz, E)).min()
    assert s_min < 0.003
    assert np.abs(ex.e3 - sim.e3).max() < 1e-11
    assert np.abs(ex.phi - sim.phi).max() < 1e-12 / s_min
    dphi, _ = top.precession_per_period(L3, Lz, E)
    assert abs(ex.phi[200] - ex.phi[0] - dphi) < 1e-12 / s_min


def test_small_nutation_keeps_full_accuracy():
    """A steady precession plus a 1e-7 kick: the closed form still tracks the integration to 1e-12 in theta."""
    top = LagrangeTop(1.0, 0.6, 1.5)
    y0 = top.steady_precession(1.1, 6.0)
    y0[3] = 1e-7
    t = np.linspace(0, 30, 301)
    sim, ex = top.simulate(y0, t), top.exact_motion(y0, t)
    assert 1e-9 < np.ptp(sim.theta) < 1e-6
    assert np.abs(sim.theta - ex.theta).max() < 1e-12
    assert np.abs(sim.phi - ex.phi).max() < 1e-10


# ------------------------------------------------------------- special motions
@pytest.mark.parametrize("Mgl", [1.0, -1.0, 0.0])
@pytest.mark.parametrize("theta", [0.0, np.pi])
def test_vertical_rotation_stays_vertical(Mgl, theta):
    top = LagrangeTop(1.0, 0.8, Mgl)
    y0 = top.vertical_rotation(3.0, theta)
    assert np.array_equal(y0, [theta, 0, 0, 0, 0, 3.0])
    L3, Lz, E = _LzE(top, y0)
    assert Lz == (L3 if theta == 0 else -L3)
    t = np.linspace(0, 10, 101)
    traj = top.simulate(y0, t)
    assert np.abs(traj.theta - theta).max() < 1e-12
    spin = traj.phi + traj.psi if theta == 0 else traj.phi - traj.psi
    assert np.allclose(spin, spin[0] + (3.0 if theta == 0 else -3.0) * t, atol=1e-10)
    ex = top.exact_motion(y0, t)
    assert np.all(ex.theta == theta)


def test_sleeping_top_stability_condition():
    """Above the critical spin L3^2 = 4 I1 Mgl a slightly tilted standing top stays near the vertical; below it falls."""
    top = LagrangeTop(1.0, 0.8, 1.0)
    wc = top.critical_spin()
    assert wc == pytest.approx(2 * math.sqrt(top.I1 * top.Mgl) / top.I3)
    assert top.sleeping_top_stable(1.2 * wc) and not top.sleeping_top_stable(0.8 * wc)
    assert not top.sleeping_top_stable(wc)                      # marginal
    t = np.linspace(0, 40, 4001)
    up = top.simulate([1e-4, 0, 0, 0, 0, 1.2 * wc], t)
    down = top.simulate([1e-4, 0, 0, 0, 0, 0.8 * wc], t)
    assert up.theta.max() < 1e-2
    assert down.theta.max() > 0.5
    # the hanging top is stable at theta = 0 with any spin, and its "standing" vertical theta = pi needs the spin
    hang = LagrangeTop(1.0, 0.8, -1.0)
    assert hang.critical_spin(0.0) == 0.0 and hang.sleeping_top_stable(0.0)
    assert hang.critical_spin(np.pi) == pytest.approx(wc)
    assert not hang.sleeping_top_stable(0.8 * wc, np.pi)
    assert hang.simulate([1e-4, 0, 0, 0, 0, 0.0], t).theta.max() < 2e-4
    assert hang.simulate([np.pi - 1e-4, 0, 0, 0, 0, 1.2 * wc], t).theta.min() > np.pi - 1e-2
    # the sleeping top's nutation period is the limit 2 pi I1 / sqrt(L3^2 - 4 I1 Mgl)
    L3, Lz, E = _LzE(top, top.vertical_rotation(1.2 * wc))
    assert top.turning_points(L3, Lz, E) == (0.0, 0.0)
    assert top.nutation_period(L3, Lz, E) == pytest.approx(2 * np.pi / np.sqrt(L3**2 - 4 * top.Mgl), rel=1e-12)
    # below the critical spin the vertical is on a separatrix: infinite period
    L3, Lz, E = _LzE(top, top.vertical_rotation(0.8 * wc))
    assert top.turning_points(L3, Lz, E)[0] == 0.0
    assert top.nutation_period(L3, Lz, E) == np.inf


@pytest.mark.parametrize("Mgl, theta0, theta_dot0", [(2.0, 2.0, 0.7), (2.0, 0.5, 2.5), (-1.0, 0.8, -0.4)])
def test_planar_pendulum_stays_in_its_plane(Mgl, theta0, theta_dot0):
    """L3 = Lz = 0: the axis stays in the vertical plane; the swing period is the pendulum's, twice the nutation period."""
    top = LagrangeTop(1.3, 0.5, Mgl)
    phi0 = 0.4
    y0 = top.planar_pendulum(theta0, theta_dot0, phi0)
    L3, Lz, E = _LzE(top, y0)
    assert L3 == 0.0 and Lz == 0.0
    T = top.nutation_period(L3, Lz, E)
    t = np.linspace(0, 6 * T, 3001)
    traj = top.simulate(y0, t)
    normal = np.array([-np.sin(phi0), np.cos(phi0), 0.0])
    assert np.abs(traj.e3 @ normal).max() < 1e-13
    assert np.abs(np.cross(traj.omega, normal)).max() < 1e-12 * np.abs(traj.omega).max()
    # the classical pendulum, angle beta from the stable vertical: I1 beta'' = -|Mgl| sin beta
    cos_bmax = -E / abs(Mgl)                       # E = I1 beta'^2/2 - |Mgl| cos beta
    if cos_bmax > -1:                              # it swings: period 4 K(sin^2(beta_max/2)) sqrt(I1/|Mgl|)
        T_pend = 4 * ellipk((1 - cos_bmax) / 2) * np.sqrt(top.I1 / abs(Mgl))
        assert 2 * T == pytest.approx(T_pend, rel=1e-12)
        back = top.simulate(y0, [0.0, T_pend])
        assert np.allclose(back.e3[1], back.e3[0], atol=1e-10) and np.allclose(back.omega[1], back.omega[0], atol=1e-9)
    with pytest.raises(ValueError, match="reaches the pole"):
        top.exact_motion(y0, t)
    with pytest.raises(ValueError, match="planar pendulum"):
        top.nutation_kind(L3, Lz, E)


def test_spherical_pendulum():
    """L3 = 0: omega stays perpendicular to the axis, phi_dot keeps its sign ("waves"), the closed form holds."""
    top = LagrangeTop(1.0, 0.4, 1.5)
    y0 = top.spherical_pendulum(2.0, 0.5, 0.8, phi0=-1.0)
    L3, Lz, E = _LzE(top, y0)
    assert L3 == 0.0 and Lz > 0
    T = top.nutation_period(L3, Lz, E)
    t = np.linspace(0, 5 * T, 2001)
    traj = top.simulate(y0, t)
    assert np.abs(np.sum(traj.omega * traj.e3, axis=1)).max() < 1e-12
    assert traj.phi_dot.min() > 0
    assert top.nutation_kind(L3, Lz, E) == ("waves", None)
    ex = top.exact_motion(y0, t)
    assert np.abs(ex.theta - traj.theta).max() < 1e-10 and np.abs(ex.phi - traj.phi).max() < 1e-10


@settings(max_examples=10, phases=SLOW_PHASES)
@given(st.data())
def test_steady_precession_keeps_theta_constant(data):
    top = data.draw(lagrange_tops(data.draw(st.sampled_from([-1.0, 0.0, 1.0]))))
    theta0 = data.draw(st.floats(0.2, np.pi - 0.2))
    omega3 = data.draw(st.sampled_from([-1.0, 1.0])) * data.draw(st.floats(0.1, 10.0))
    disc = (top.I3 * omega3) ** 2 - 4 * top.I1 * top.Mgl * np.cos(theta0)
    if disc < 0:
        with pytest.raises(ValueError, match="no real steady precession.*discriminant"):
            top.precession_rates(theta0, omega3)
        return
    rates = top.precession_rates(theta0, omega3)
    assert len(rates) == 2 and abs(rates[0]) <= abs(rates[1])
    for which, rate in zip(("slow", "fast"), rates):
        # the rate solves theta_ddot = 0
        assert abs(top.euler_rhs(0.0, [theta0, 0, 0, 0, rate, omega3])[3]) < 1e-12 * (1 + rate**2 + abs(omega3 * rate))
        y0 = top.steady_precession(theta0, omega3, which, phi0=0.3, psi0=-0.2)
        assert y0[4] == rate and y0[3] == 0.0
        t = np.linspace(0, 20, 201)
        traj = top.simulate(y0, t)
        assert np.abs(traj.theta - theta0).max() < 1e-10
        assert np.abs(traj.phi_dot - rate).max() < 1e-9 * (1 + abs(rate))
        L3, Lz, E = _LzE(top, y0)
        th1, th2 = top.turning_points(L3, Lz, E)
        assert abs(th1 - theta0) < 1e-7 and abs(th2 - theta0) < 1e-7
        ex = top.exact_motion(y0, t)
        assert np.abs(ex.theta - traj.theta).max() < 1e-10 and np.abs(ex.phi - traj.phi).max() < 1e-9


def test_precession_at_the_equator_and_errors():
    top = LagrangeTop(1.0, 0.5, 2.0)
    (rate,) = top.precession_rates(np.pi / 2, 4.0)
    assert rate == pytest.approx(top.Mgl / (top.I3 * 4.0))
    traj = top.simulate(top.steady_precession(np.pi / 2, 4.0), np.linspace(0, 10, 101))
    assert np.abs(traj.theta - np.pi / 2).max() < 1e-10
    with pytest.raises(ValueError, match="only the slow precession exists"):
        top.steady_precession(np.pi / 2, 4.0, "fast")
    with pytest.raises(ValueError, match="no real steady precession"):
        top.precession_rates(0.5, 0.1)
    with pytest.raises(ValueError, match="theta0 must lie strictly between 0 and pi"):
        top.precession_rates(0.0, 4.0)
    with pytest.raises(ValueError, match="which must be 'slow' or 'fast'"):
        top.steady_precession(0.5, 10.0, "medium")
    with pytest.raises(ValueError, match="no rate is a steady precession"):
        top.precession_rates(np.pi / 2, 0.0)
    with pytest.raises(ValueError, match="every rate is a steady precession"):
        LagrangeTop(1.0, 0.5, 0.0).precession_rates(np.pi / 2, 0.0)


# --------------------------------------------------------------- nutation kinds
@pytest.mark.parametrize("Mgl", [1.5, -1.5])
@settings(max_examples=6, phases=SLOW_PHASES)
@given(theta0=st.floats(0.3, np.pi - 0.3), omega3=st.floats(2.0, 10.0))
def test_released_from_rest_gives_cusps(Mgl, theta0, omega3):
    """theta_dot = phi_dot = 0 at the start: cusps at the starting latitude, phi_dot = 0 there, never reversed."""
    top = LagrangeTop(1.0, 0.7, Mgl)
    y0 = np.array([theta0, 0.0, 0.0, 0.0, 0.0, omega3])
    L3, Lz, E = _LzE(top, y0)
    kind, th_c = top.nutation_kind(L3, Lz, E)
    assert kind == "cusps" and abs(th_c - theta0) < 1e-12
    assert th_c in top.turning_points(L3, Lz, E)
    T = top.nutation_period(L3, Lz, E)
    traj = top.simulate(y0, np.linspace(0, 3 * T, 1501))
    scale = np.abs(traj.phi_dot).max()
    assert np.abs(traj.phi_dot[[0, 500, 1000, 1500]]).max() < 1e-9 * scale      # at t = 0, T, 2T, 3T
    # phi_dot = L3 (cos theta0 - cos theta)/(I1 sin^2 theta) never changes sign
    assert min(traj.phi_dot.max(), -traj.phi_dot.min()) < 1e-9 * scale


@settings(max_examples=15, phases=SLOW_PHASES)
@given(st.data())
def test_nutation_kind_predicts_the_sign_of_phi_dot(data):
    top = data.draw(lagrange_tops())
    y0 = data.draw(lagrange_states())
    L3, Lz, E = _LzE(top, y0)
    th1, th2 = top.turning_points(L3, Lz, E)
    u1, u2, uc = np.cos(th2), np.cos(th1), Lz / L3
    assume(min(abs(uc - u1), abs(uc - u2)) > 1e-3 * (u2 - u1))      # clearly not a cusp
    kind, th_zero = top.nutation_kind(L3, Lz, E)
    T = top.nutation_period(L3, Lz, E)
    pd = top.simulate(y0, np.linspace(0, T, 2001)).phi_dot
    if kind == "loops":
        assert pd.min() < 0 < pd.max() and abs(np.cos(th_zero) - uc) < 1e-12
    else:
        assert kind == "waves" and th_zero is None and pd.min() * pd.max() > 0


@pytest.mark.parametrize("y0, kind", [([0.6, 0, 0, 0, -0.5, 5.0], "loops"), ([0.6, 0, 0, 0.3, 1.5, 5.0], "loops"),
                                      ([1.0, 0, 0, 0.2, 3.0, 1.0], "waves"), ([1.5, 0, 0, 0.0, 6.0, 2.0], "waves")])
def test_loops_and_waves_examples(y0, kind):
    L3, Lz, E = _LzE(TOP, np.array(y0))
    assert TOP.nutation_kind(L3, Lz, E)[0] == kind
    pd = TOP.simulate(y0, np.linspace(0, TOP.nutation_period(L3, Lz, E), 1001)).phi_dot
    assert (pd.min() < 0 < pd.max()) == (kind == "loops")


# --------------------------------------------------------------- error paths
def test_energy_below_the_minimum_rejected():
    L3, Lz = 1.0, 0.3
    th = np.linspace(1e-3, np.pi - 1e-3, 20001)
    vmin = TOP.effective_potential(th, L3, Lz).min()          # brute force, independent of the method
    with pytest.raises(ValueError, match=r"below the minimum of the effective potential, min V_eff = 0\.51"):
        TOP.turning_points(L3, Lz, vmin - 1e-3)
    for f in (TOP.nutation_period, TOP.precession_per_period, TOP.nutation_kind):
        with pytest.raises(ValueError, match="below the minimum"):
            f(L3, Lz, vmin - 1e-3)
    th1, th2 = TOP.turning_points(L3, Lz, vmin + 1e-6)       # just above: a narrow band around the minimum
    assert th2 - th1 < 0.01 and th1 < th[np.argmin(TOP.effective_potential(th, L3, Lz))] < th2


def test_closed_form_refuses_uncovered_cases():
    with pytest.raises(ValueError, match=r"reaches the pole theta = pi \(Lz = -L3\)"):
        TOP.exact_motion(TOP.planar_pendulum(1.0, 0.5), [0.0, 1.0])
    with pytest.raises(ValueError, match=r"reaches the pole theta = 0 \(Lz = L3\)"):
        LagrangeTop(1.0, 0.5, -1.0).exact_motion([0.8, 0, 0, 0.5, 0, 0], [0.0, 1.0])
    with pytest.raises(ValueError, match="reaches the pole"):
        TOP.exact_motion([0.0, 0, 0, 0.5, 0, 2.0], [0.0, 1.0])          # through the pole at t = 0
    hang = LagrangeTop(1.0, 0.5, -1.0)
    L3, Lz, E = _LzE(hang, np.array([0.8, 0, 0, 0.5, 0, 0]))
    with pytest.raises(ValueError, match="reaches the pole"):
        hang.precession_per_period(L3, Lz, E)
    with pytest.raises(ValueError, match="reaches the pole"):
        hang.nutation_kind(0.5, 0.5, 3.0)
    # separatrix: the standing top spinning too slowly about the vertical, E = V_eff(0)
    L3, Lz, E = _LzE(TOP, TOP.vertical_rotation(1.0))
    with pytest.raises(ValueError, match="reaches the pole|separatrix"):
        TOP.precession_per_period(L3, Lz, E)
    with pytest.raises(ValueError, match="free top at rest"):
        LagrangeTop(1.0, 0.5, 0.0).turning_points(0.0, 0.0, 0.0)


@pytest.mark.parametrize("call, msg", [
    (lambda: TOP.exact_motion([4.0, 0, 0, 0, 0, 1.0], [0.0]), r"theta of y0 must lie in \[0, pi\]"),
    (lambda: TOP.exact_motion([1.0, 0, 0, 0, 0, 1.0], [[0.0, 1.0]]), "t must be a 1-D array"),
    (lambda: TOP.exact_motion([1.0, 0, 0, 0, 0, 1.0], [0.0, np.nan]), "t must be finite"),
    (lambda: TOP.exact_motion([1.0, 0, 0, 0, 0], [0.0]), "y0 must have 6 components"),
    (lambda: TOP.exact_motion(np.zeros((6, 2)), [0.0]), "y0 must be a single state"),
    (lambda: TOP.simulate([1.0, 0, 0, 0, 0, np.inf], [0, 1]), "y0 must be finite"),
    (lambda: TOP.simulate(np.zeros((6, 2)), [0, 1]), "y0 must be a single state"),
    (lambda: TOP.critical_spin(1.0), "theta must be 0 or pi"),
    (lambda: TOP.nutation_kind(np.inf, 0.3, 3.0), "L3 must be finite"),
    (lambda: TOP.simulate([1.0, 0, 0, 0, 0, 1.0], [0.0, 1.0, 0.5]), "strictly increasing"),
    (lambda: TOP.simulate([1.0, 0, 0, 0, 0, 1.0], [0, 1], rtol=0), "rtol must be a positive number"),
    (lambda: TOP.integrals(np.nan, 0, 0, 1), "theta must be finite"),
    (lambda: TOP.effective_potential(1.0, np.inf, 0.0), "L3 must be finite"),
    (lambda: TOP.turning_points(1.0, np.nan, 3.0), "Lz must be finite"),
    (lambda: TOP.cubic(1.0, 0.0, "3"), "E must be a real number"),
    (lambda: TOP.nutation_kind(1.0, 0.3, 3.0, rtol=0.0), "rtol must be positive"),
    (lambda: TOP.vertical_rotation(3.0, 0.5), "theta must be 0 or pi"),
    (lambda: TOP.sleeping_top_stable(3.0, 1.0), "theta must be 0 or pi"),
    (lambda: TOP.vertical_rotation(np.nan), "omega3 must be finite"),
    (lambda: TOP.planar_pendulum(-0.1, 1.0), r"theta0 must lie in \[0, pi\]"),
    (lambda: TOP.spherical_pendulum(1.0, 1.0, np.inf), "phi_dot0 must be finite"),
])
def test_error_paths(call, msg):
    with pytest.raises(ValueError, match=msg):
        call()


def test_cubic_below_the_minimum_still_gives_the_real_roots():
    coeffs, roots = TOP.cubic(1.0, 0.3, -5.0)
    assert roots.size >= 1 and np.all(np.abs(roots) > 1)
    assert np.allclose(np.polyval(coeffs, roots), 0, atol=1e-10 * np.abs(coeffs).sum())
    ref = np.sort(np.real(np.roots(coeffs)[np.abs(np.roots(coeffs).imag) < 1e-12]))
    assert np.allclose(roots, ref, rtol=1e-12)
