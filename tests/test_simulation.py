"""Rolling trajectories: conservation, the rolling constraint, the contact force, the poles."""
from functools import partial

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP
from ttlib import equations, integrals, separation, simulation

from conftest import SLOW_PHASES, euler_states, tops


def _oscillations(theta):
    """Number of local maxima of theta (nutation periods seen)."""
    d = np.diff(theta)
    return int(np.sum((d[:-1] > 0) & (d[1:] <= 0)))


def _drift(traj, top):
    scale_L = max(abs(traj.D[0]), abs(traj.lam[0]), top.I3 * np.abs(traj.omega[0]).max(),
                  top.I3 * np.sqrt(top.g / top.R))
    return (np.abs(traj.D - traj.D[0]).max() / scale_L,
            np.abs(traj.lam - traj.lam[0]).max() / scale_L,
            np.abs(traj.E - traj.E[0]).max() / traj.E[0])


@settings(max_examples=8, phases=SLOW_PHASES)
@given(st.data())
def test_integrals_conserved_over_50_nutation_periods(data):
    top = data.draw(tops())
    y0 = data.draw(euler_states(top, theta_margin=0.2))
    y0[3] = max(abs(y0[3]), 0.3 * np.sqrt(top.g / top.R))   # make sure theta nutates visibly
    # run for 56 nutation periods (the quadrature of ttlib.separation, a few ms, instead of a probe
    # simulation), sampled finely, and count that at least 50 oscillations of theta are seen
    T = 56 * separation.nutation_period(top, *integrals.integrals(top, y0[0], y0[3], y0[4], y0[5]), theta0=y0[0])
    traj = simulation.simulate(top, y0, np.linspace(0, T, 400 * 56))
    assert _oscillations(traj.theta) >= 50
    for drift in _drift(traj, top):
        assert drift < 1e-10


def test_default_top_long_run():
    top = DEFAULT_TOP
    y0 = np.array([0.3, 0.0, 0.0, 2.0, 0.0, 150.0])
    traj = simulation.simulate(top, y0, np.linspace(0, 20, 200001))
    assert _oscillations(traj.theta) >= 50
    assert max(_drift(traj, top)) < 1e-10


def test_rolling_constraint_and_geometry():
    """The integrated centre-of-mass path rolls: d s/dt + omega x a = 0, and the contact point stays on z = 0."""
    top = DEFAULT_TOP
    t = np.linspace(0, 0.5, 50001)
    traj = simulation.simulate(top, [0.8, 0.1, 0.2, 4.0, 10.0, 100.0], t)
    assert np.abs(traj.contact_point[:, 2]).max() < 1e-15
    v_fd = np.gradient(traj.com, t, axis=0, edge_order=2)
    a = top.R * (top.alpha * traj.e3 - [0, 0, 1])
    vA = v_fd + np.cross(traj.omega, a)
    vscale = np.abs(np.cross(traj.omega, a)).max()
    assert np.abs(vA[2:-2]).max() < 1e-6 * vscale
    assert np.abs(traj.contact_velocity).max() < 1e-14 * vscale


def test_contact_force_is_newton_and_euler():
    """F from Proposition 1 equals m dv/dt + m g z (Newton) and dL/dt = a x F (Euler), by finite differences."""
    top = DEFAULT_TOP
    t = np.linspace(0, 0.2, 40001)
    traj = simulation.simulate(top, [1.2, 0.0, 0.0, -3.0, 15.0, 80.0], t)
    acc = np.gradient(traj.com_velocity, t, axis=0, edge_order=2)
    F_newton = top.m * acc + top.m * top.g * np.array([0, 0, 1.0])
    scale = top.m * top.g
    assert np.abs(F_newton - traj.force)[5:-5].max() < 1e-5 * scale
    w3 = np.sum(traj.omega * traj.e3, axis=1)
    L = top.I1 * traj.omega + (top.I3 - top.I1) * w3[:, None] * traj.e3
    dL = np.gradient(L, t, axis=0, edge_order=2)
    a = top.R * (top.alpha * traj.e3 - [0, 0, 1])
    torque = np.cross(a, traj.force)
    assert np.abs(dL - torque)[5:-5].max() < 1e-5 * top.R * scale


def test_vertical_spin_at_the_pole():
    """Started exactly at theta = 0 the top spins vertically; Euler angles stay finite."""
    top = DEFAULT_TOP
    traj = simulation.simulate(top, [0.0, 0.0, 0.0, 0.0, 0.0, 200.0], np.linspace(0, 1, 101))
    assert np.abs(traj.theta).max() < 1e-12
    assert np.all(np.isfinite(traj.phi)) and np.all(np.isfinite(traj.psi))
    assert np.allclose(traj.omega3, 200.0)
    assert np.allclose(traj.phi + traj.psi, 200.0 * traj.t, atol=1e-9)


def test_through_the_pole_angles_continuous():
    """A planar-pendulum-like motion swinging close to theta = 0: phi, psi unwrapped, phi_dot from finite differences."""
    top = DEFAULT_TOP
    t = np.linspace(0, 0.4, 40001)
    # tilted, swinging towards the pole with a tiny sideways velocity
    traj = simulation.simulate(top, [0.5, 0.0, 0.0, -12.0, 0.02, 0.0], t)
    assert traj.theta.min() < 0.01
    assert np.abs(np.diff(traj.phi)).max() < 1.0
    assert np.abs(np.diff(traj.psi)).max() < 1.0
    mask = np.sin(traj.theta) > 0.05
    dphi = np.gradient(traj.phi, t)
    assert np.allclose(dphi[mask][2:-2], traj.phi_dot[mask][2:-2], rtol=1e-4, atol=1e-4)
    # omega3 = psi_dot + phi_dot cos(theta)
    dpsi = np.gradient(traj.psi, t)
    assert np.allclose((dpsi + dphi * np.cos(traj.theta))[mask][2:-2], traj.omega3[mask][2:-2], atol=1e-3)


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_vector_and_euler_integrations_agree(data):
    """Integrating the coordinate form with solve_ivp gives the same motion as simulate (vector form)."""
    from scipy.integrate import solve_ivp
    top = data.draw(tops())
    y0 = data.draw(euler_states(top, theta_margin=0.4))
    y0[4] *= 0.3
    w0 = np.sqrt(top.g / top.R)
    t = np.linspace(0, 3 * 2 * np.pi / w0, 301)
    traj = simulation.simulate(top, y0, t)
    if np.sin(traj.theta).min() < 0.1:   # keep away from the poles, where the Euler form fails
        return
    sol = solve_ivp(partial(equations.euler_rhs, top), (t[0], t[-1]), y0, method="DOP853", t_eval=t, rtol=1e-12, atol=1e-12)
    assert np.allclose(sol.y[0], traj.theta, atol=1e-8)
    assert np.allclose(sol.y[1], traj.phi - traj.phi[0] + y0[1], atol=1e-7)
    assert np.allclose(sol.y[5], traj.omega3, rtol=1e-8, atol=1e-8 * w0)


@pytest.mark.parametrize("t_eval, msg", [([0.0], "at least 2"), ([0.0, 1.0, 0.5], "strictly increasing"),
                                          ([0.0, np.nan], "finite")])
def test_bad_times_rejected(t_eval, msg):
    with pytest.raises(ValueError, match=msg):
        simulation.simulate(DEFAULT_TOP, [0.5, 0, 0, 0, 0, 10.0], t_eval)


def test_bad_initial_state_rejected():
    with pytest.raises(ValueError, match=r"^y0 must have 6 components"):
        simulation.simulate(DEFAULT_TOP, [0.5, 0, 0, 0, 0], [0, 1])
    with pytest.raises(ValueError, match=r"^y0 must be finite"):
        simulation.simulate(DEFAULT_TOP, [0.5, 0, 0, 0, 0, np.inf], [0, 1])
    with pytest.raises(ValueError, match=r"^rtol must be a positive number"):
        simulation.simulate(DEFAULT_TOP, [0.5, 0, 0, 0, 0, 1.0], [0, 1], rtol=-1)


def test_first_crossing_against_a_closed_form_and_its_errors():
    """sin(t) reaches 1/2 at pi/6: the linear interpolation between samples 1e-3 apart errs by O(1e-7)."""
    from ttlib.simulation import first_crossing
    t = np.linspace(0.0, 1.0, 1001)
    assert abs(first_crossing(t, np.sin(t), 0.5) - np.pi / 6) < 1e-6
    assert first_crossing(t, np.sin(t), 2.0) is None
    assert first_crossing(t, np.sin(t) + 1.0, 0.5) == 0.0
    with pytest.raises(ValueError, match=r"^t and y must be 1-D arrays of one length >= 1"):
        first_crossing(t, t[:-1], 0.5)
    with pytest.raises(ValueError, match=r"^t and y must be finite"):
        first_crossing([0.0, np.nan], [0.0, 1.0], 0.5)
    with pytest.raises(ValueError, match=r"^t must be strictly increasing"):
        first_crossing([0.0, 0.0], [0.0, 1.0], 0.5)
