"""ttlib.friction: the contact force along rolling motions and the friction cone.

Checked against the contact force of simulated trajectories (pointwise and its
extremes over long runs), against the normal force from the separation equation
alone, the static limit, and the closed form for steady precessions.
"""
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from conftest import SLOW_PHASES, any_tops, euler_states
from ttlib import DEFAULT_TOP
from ttlib import atlas, friction as F, separation as S, special, stability
from ttlib import simulation
from ttlib.integrals import integrals, routh_d, vector_integrals

TOP = DEFAULT_TOP


def _triple(top, y):
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    return float(D), float(lam), float(E)


@settings(max_examples=10, phases=SLOW_PHASES)
@given(st.data())
def test_force_on_motion_equals_simulated_force(data):
    """F_n and |F_t| as functions of (theta, sign theta_dot) equal the force along a simulation."""
    top = data.draw(any_tops())
    y0 = data.draw(euler_states(top))
    D, lam, E = _triple(top, y0)
    T = 20 * np.sqrt(top.R / top.g)
    tr = simulation.simulate(top, y0, np.linspace(0, T, 400))
    Fn, Ft = F.contact_force_on_motion(top, tr.theta, D, lam, E, np.sign(tr.theta_dot))
    scale = np.abs(tr.force).max()
    assert np.abs(Fn - tr.normal_force).max() < 1e-8 * scale
    assert np.abs(Ft - np.hypot(*tr.tangential_force.T)).max() < 1e-8 * scale


@settings(max_examples=15)
@given(st.data())
def test_normal_force_from_separation(data):
    """The vector-equation normal force equals m g + m z_cm'' from the separation equation."""
    top = data.draw(any_tops())
    y0 = data.draw(euler_states(top))
    D, lam, E = _triple(top, y0)
    th1, th2 = S.turning_points(top, D, lam, E, theta0=y0[0])
    th = np.linspace(th1, th2, 9)[1:-1]
    th = th[(th > 1e-3) & (th < np.pi - 1e-3)]
    for sign in (1, -1):
        Fn, _ = F.contact_force_on_motion(top, th, D, lam, E, sign)
        Fs = F.normal_force_from_separation(top, th, D, lam, E)
        assert np.allclose(Fn, Fs, rtol=0, atol=1e-7 * (top.m * top.g + np.abs(Fn).max()))


@pytest.mark.parametrize("y0", [np.array([0.5, 0, 0, 0.3, 5.0, 60.0]),      # waves
                                np.array([1.2, 0, 0, 2.0, -3.0, 40.0]),     # loops
                                np.array([2.5, 0, 0, 4.0, 1.0, -30.0])])
def test_extremes_match_long_simulation(y0):
    """min F_n and max |F_t|/F_n equal the extremes over a densely sampled simulation of several periods."""
    D, lam, E = _triple(TOP, y0)
    fn = F.friction_need(TOP, D, lam, E)
    T = S.nutation_period(TOP, D, lam, E)
    tr = simulation.simulate(TOP, y0, np.linspace(0, 6 * T, 30001))
    sim = F.trajectory_friction_need(tr)
    # the sampled extremes cannot beat the true ones, and get within the sampling error
    assert fn.min_normal_force <= sim["min_normal_force"] + 1e-12
    assert abs(fn.min_normal_force - sim["min_normal_force"]) < 1e-6 * TOP.m * TOP.g
    if np.isfinite(fn.mu_need):
        assert fn.mu_need >= sim["mu_need"] - 1e-12
        assert abs(fn.mu_need - sim["mu_need"]) < 1e-6 * max(fn.mu_need, 1e-3)
    else:
        assert sim["min_normal_force"] < 1e-6 * TOP.m * TOP.g
    assert fn.theta1 <= fn.theta_min_normal <= fn.theta2


def test_static_top():
    """A top at rest on its bottom: F_n = m g, no friction needed."""
    fn = F.friction_need(TOP, 0.0, 0.0, TOP.mgR * (1 - TOP.alpha))
    assert fn.min_normal_force == pytest.approx(TOP.m * TOP.g, rel=1e-14)
    assert fn.mu_need == 0.0


@pytest.mark.parametrize("pole", [1, -1])
def test_vertical_rotation_needs_no_friction(pole):
    y = special.vertical_rotation(TOP, 50.0, pole)
    from ttlib.kinematics import euler_to_vector
    D, lam, E = vector_integrals(TOP, euler_to_vector(y))
    fn = F.friction_need(TOP, D, lam, E)
    assert fn.theta1 == fn.theta2 == (0.0 if pole == 1 else np.pi)
    assert fn.min_normal_force == pytest.approx(TOP.m * TOP.g, rel=1e-12)
    assert fn.mu_need < 1e-12


def test_precessions_closed_form():
    """On the minimal surface: F_n = m g and mu = R sin(theta)|phi_dot (omega3 + phi_dot (alpha - cos theta))| / g."""
    th = np.array([0.3, 0.8, 1.5, 2.2, 2.9])
    for phid in (-30.0, 8.0, 25.0):
        w3 = np.array([special.precession_omega3(TOP, t, phid) for t in th])
        D, lam, E = integrals(TOP, th, 0.0, phid, w3)
        fn = F.friction_need(TOP, D, lam, E)
        ok = np.abs(fn.theta1 - th) < 1e-6          # the precession is the minimum of its V
        assert ok.sum() >= 3
        assert np.allclose(fn.min_normal_force[ok], TOP.m * TOP.g, rtol=1e-10)
        assert np.allclose(fn.mu_need[ok], F.precession_friction_need(TOP, th, phid, w3)[ok], rtol=1e-8)


def test_tumbling_needs_no_friction():
    y = stability.tumbling_state(TOP, 1.0)
    D, lam, E = _triple(TOP, y)
    assert F.friction_need(TOP, D, lam, E).mu_need < 1e-10
    assert F.precession_friction_need(TOP, y[0], y[4], y[5]) < 1e-14


def test_motion_through_the_pole():
    """A nutation through theta = pi (on the vertical-ratio line) against a simulation started at the pole."""
    lam = 2e-4
    D = S.vertical_ratio(TOP, -1) * lam
    E = float(atlas.minimal_surface(TOP, D, lam)[0]) + 0.01 * TOP.mgR
    th1, th2 = F.turning_latitudes(TOP, D, lam, E)
    assert th2 == np.pi and th1 < np.pi - 0.05
    w3 = D / (TOP.I3 * np.sqrt(routh_d(TOP, -1.0)))
    thd = np.sqrt((E - S.V_theta(TOP, np.pi, D, lam)) / S.g_coeff(TOP, -1.0))
    tr = simulation.simulate(TOP, np.array([np.pi, 0, 0, thd, 0, w3]), np.linspace(0, 3, 30001))
    assert tr.theta.min() == pytest.approx(th1, abs=1e-8)
    fn = F.friction_need(TOP, D, lam, E)
    sim = F.trajectory_friction_need(tr)
    assert fn.min_normal_force == pytest.approx(sim["min_normal_force"], rel=1e-7)
    assert fn.mu_need == pytest.approx(sim["mu_need"], rel=1e-5)


def test_losing_contact():
    """A fast flip: the normal force becomes negative, mu_need is infinite, as in the simulation."""
    y0 = np.array([0.2, 0.0, 0.0, 150.0, 0.0, 0.0])         # planar swing over the top
    D, lam, E = _triple(TOP, y0)
    fn = F.friction_need(TOP, D, lam, E)
    tr = simulation.simulate(TOP, y0, np.linspace(0, 0.3, 3001))
    assert fn.min_normal_force < 0 and np.isinf(fn.mu_need) and np.isnan(fn.theta_mu)
    assert tr.normal_force.min() == pytest.approx(fn.min_normal_force, rel=1e-6)
    assert np.isinf(F.trajectory_friction_need(tr)["mu_need"])


def test_vectorised_shape_and_elements():
    D = np.linspace(-1e-3, 1e-3, 3)[:, None]
    lam = np.linspace(-4e-4, 4e-4, 4)[None, :]
    E = atlas.minimal_surface(TOP, D, lam)[0] + 0.05 * TOP.mgR
    fn = F.friction_need(TOP, D, lam, E)
    assert fn.mu_need.shape == (3, 4)
    one = F.friction_need(TOP, float(D[2, 0]), float(lam[0, 3]), float(E[2, 3]))
    assert one.min_normal_force == pytest.approx(fn.min_normal_force[2, 3], rel=1e-12)


def test_errors():
    D, lam = 1e-4, 2e-4
    E_min = float(atlas.minimal_surface(TOP, D, lam)[0])
    with pytest.raises(ValueError, match="below the minimal surface"):
        F.friction_need(TOP, D, lam, E_min - 0.01 * TOP.mgR)
    with pytest.raises(ValueError, match="n_nodes must be an integer >= 8"):
        F.friction_need(TOP, D, lam, E_min, n_nodes=4)
    with pytest.raises(ValueError, match=r"theta must be finite and lie in \[0, pi\]"):
        F.contact_force_on_motion(TOP, 4.0, D, lam, E_min)
    with pytest.raises(ValueError, match="theta must lie strictly between 0 and pi"):
        F.normal_force_from_separation(TOP, 0.0, D, lam, E_min)


@settings(max_examples=15)
@given(any_tops(), st.floats(0.2, np.pi - 0.2), st.floats(0.3, 5.0), st.sampled_from([1, -1]))
def test_precession_closed_form_random_tops(top, theta0, k, sign):
    """A precession that is the minimum of its V: F_n = m g and mu_need from the closed form."""
    phid = sign * k * np.sqrt(top.g / top.R)
    w3 = special.precession_omega3(top, theta0, phid)
    D, lam, E = integrals(top, theta0, 0.0, phid, w3)
    E_min, th_min = atlas.minimal_surface(top, D, lam)
    assume(abs(th_min - theta0) < 1e-6)     # not a precession on a second branch of V (off the surface)
    fn = F.friction_need(top, D, lam, E)
    assert fn.min_normal_force == pytest.approx(top.m * top.g, rel=1e-10)
    assert fn.mu_need == pytest.approx(F.precession_friction_need(top, theta0, phid, w3), rel=1e-8, abs=1e-12)
