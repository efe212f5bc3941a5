"""Coulomb's law without smoothing (friction="coulomb", eps=0): the stick phase is the rolling top, the
switches happen where the friction cone says, the invariants hold through the switches, and the smoothed
law converges to it as eps -> 0."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import cumulative_simpson

from ttlib import DEFAULT_TOP, simulation, sliding
from ttlib.equations import contact_force, vector_rhs
from ttlib.friction import friction_need
from ttlib.integrals import vector_integrals
from ttlib.kinematics import euler_to_vector, orientation_state
from ttlib.sliding.stick_slip import (SLIP_FLOOR, cone_excess, rolling_velocity, slip_speed, slip_start,
                                      stick_kernel)

from conftest import SLOW_PHASES, any_tops, euler_states

Y0 = [0.1, 0.0, 0.0, 0.0, 0.0, 100.0]


def _need(top, y0):
    """The friction coefficient the rolling motion from y0 needs (ttlib.friction, from the separation)."""
    D, lam, E = vector_integrals(top, euler_to_vector(y0))
    return float(friction_need(top, D, lam, E).mu_need)


@settings(max_examples=40)
@given(data=st.data())
def test_stick_kernel_is_the_rolling_top_with_its_contact_force(data):
    """On any admissible top and state: the rolling equations and ttlib.equations.contact_force, on floats
    and on arrays (one column per state)."""
    top = data.draw(any_tops())
    x6 = orientation_state(data.draw(euler_states(top)))
    x = np.concatenate([x6, [0.0, 0.0], rolling_velocity(top, x6)])
    dx, F = stick_kernel(top)(x)
    scale = np.abs(vector_rhs(top, 0.0, x[:6])).max() + 1.0
    assert np.allclose(dx[:6], vector_rhs(top, 0.0, x[:6]), rtol=1e-10, atol=1e-12 * scale)
    F_ref = contact_force(top, x[:6])
    assert np.allclose(F, F_ref, rtol=1e-10, atol=1e-12 * np.abs(F_ref).max())
    assert np.allclose(dx[11:13], np.array(F[:2]) / top.m, rtol=1e-12, atol=0)
    assert slip_speed(top, x) <= 1e-15 * (1 + np.abs(x[11:13]).max())
    X = np.column_stack([x, x])
    dX, FX = stick_kernel(top)(X)
    assert np.array_equal(np.array(dX)[:, 1], np.array(dx)) and np.array_equal(np.array(FX)[:, 0], F)


def test_slip_starts_against_the_force_at_twice_the_floor():
    x = np.concatenate([orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0]), [0.0, 0.0, 0.0, 0.0]])
    F = (0.03, -0.04, 0.2)
    y = slip_start(DEFAULT_TOP, x, F)
    vA = y[11:13] - rolling_velocity(DEFAULT_TOP, y)
    assert np.allclose(vA, -2 * SLIP_FLOOR * np.array([0.6, -0.8]), rtol=1e-9, atol=0)
    assert np.array_equal(y[:11], x[:11])
    assert cone_excess(F, 0.1) == pytest.approx(0.05 - 0.02, rel=1e-12)


def test_a_run_that_never_slips_is_the_rolling_top():
    """Started rolling with mu above what the rolling motion needs: no switch, and the motion is that of
    ttlib.simulation.simulate (the rolling equations, integrated on their own)."""
    top = DEFAULT_TOP
    t = np.linspace(0.0, 0.4, 81)
    mu = 1.2 * _need(top, Y0)
    run = sliding.simulate_sliding(top, Y0, t, mu, "coulomb", eps=0.0)
    roll = simulation.simulate(top, Y0, t)
    assert run.switch_times == () and run.sticking.all()
    assert np.allclose(run.theta, roll.theta, rtol=0, atol=1e-9)
    assert np.allclose(run.omega, roll.omega, rtol=0, atol=1e-7)
    assert np.ptp(run.E) <= 1e-12 * abs(run.E[0])
    assert np.abs(run.sliding_velocity).max() < 1e-9
    assert np.all(cone_excess(run.force.T, mu) < 0)


@pytest.mark.parametrize("omega3", [60.0, 150.0])
def test_a_rolling_start_slips_iff_mu_is_below_the_need_of_the_rolling_motion(omega3):
    """friction_need (the separation's formulas, no integration) predicts the switch: at 1.02 times the
    need the top rolls on for 0.3 s (many nutation periods), at 0.98 times it starts to slip within one."""
    top = DEFAULT_TOP
    y0 = [0.1, 0.0, 0.0, 0.0, 0.0, omega3]
    need = _need(top, y0)
    t = np.linspace(0.0, 0.3, 31)
    above = sliding.simulate_sliding(top, y0, t, 1.02 * need, "coulomb", eps=0.0)
    assert above.switch_times == ()
    below = sliding.simulate_sliding(top, y0, t, 0.98 * need, "coulomb", eps=0.0)
    period = simulation.simulate(top, y0, np.linspace(0, 0.3, 3001))
    first_max = period.t[1:][np.argmax(np.diff(period.theta) > 0)]      # one nutation's swing
    assert below.switch_times and below.switch_times[0] < 2 * first_max + 0.05


@pytest.mark.parametrize("mu, v0, t_end", [(0.3, [0.0, 0.0], 0.2), (0.028, None, 0.5)])
def test_invariants_through_the_switches(mu, v0, t_end):
    """Started sliding (centre of mass at rest) it sticks; started rolling with mu below the need it
    switches many times.  Through all of it: lambda conserved, E never increasing by more than the
    restart bound 2 delta m |v| per switch, |F_t| <= mu F_z with equality while slipping."""
    top = DEFAULT_TOP
    t = np.linspace(0.0, t_end, 1501)
    run = sliding.simulate_sliding(top, Y0, t, mu, "coulomb", eps=0.0, v0=v0)
    assert run.switch_times
    assert np.ptp(run.lam) <= 1e-10 * abs(run.lam[0])
    bound = 2 * SLIP_FLOOR * top.m * np.abs(run.com_velocity).max() * 1.01
    assert np.diff(run.E).max() <= bound
    assert run.E[-1] < run.E[0]
    Ft, Fz = np.hypot(*run.force[:, :2].T), run.force[:, 2]
    assert np.all(Ft <= mu * Fz * (1 + 1e-9))
    slip = ~run.sticking
    assert np.allclose(Ft[slip], mu * Fz[slip], rtol=1e-9, atol=0)
    assert np.all(np.hypot(*run.sliding_velocity[run.sticking, :2].T) < 1e-9)


def test_smoothed_law_converges_to_the_exact_one():
    """Started sliding with mu = 0.3 the exact law sticks at about 0.025 s; the smoothed law's theta(t)
    over 0.1 s approaches it as eps falls, the error at least 5 times smaller per decade of eps."""
    top = DEFAULT_TOP
    t = np.linspace(0.0, 0.1, 201)
    exact = sliding.simulate_sliding(top, Y0, t, 0.3, "coulomb", eps=0.0, v0=[0.0, 0.0])
    assert len(exact.switch_times) >= 1 and exact.switch_times[0] < 0.05
    errors = [np.abs(sliding.simulate_sliding(top, Y0, t, 0.3, "coulomb", eps=eps, v0=[0.0, 0.0]).theta
                     - exact.theta).max() for eps in (1e-2, 1e-3, 1e-4)]
    assert errors[0] > 5 * errors[1] > 25 * errors[2]


def test_other_laws_never_stick():
    run = sliding.simulate_sliding(DEFAULT_TOP, Y0, [0.0, 0.05], 0.1, "coulomb", eps=1e-3)
    assert run.switch_times == () and not run.sticking.any()


def test_unsmoothed_contensou_refused():
    with pytest.raises(ValueError, match=r"^eps must be a positive smoothing speed \[m/s\] for "
                                         r"'coulomb-contensou' \(0 only for 'coulomb'\), got 0.0"):
        sliding.simulate_sliding(DEFAULT_TOP, Y0, [0.0, 1.0], 0.1, "coulomb-contensou", eps=0.0)


def test_too_many_switches_raise():
    from ttlib.sliding.stick_slip import run_stick_slip
    x0 = np.concatenate([orientation_state(Y0), [0.0, 0.0], rolling_velocity(DEFAULT_TOP, orientation_state(Y0))])
    with pytest.raises(RuntimeError, match=r"^the run switched between stick and slip more than "
                                           r"max_switches = 2 times"):
        run_stick_slip(DEFAULT_TOP, x0, np.linspace(0.0, 1.0, 3), 0.028, 1e-10, 1e-12, np.inf, max_switches=2)


def test_energy_balance_through_the_switches():
    """E(t) - E(0) is the work of the contact force, the integral of F . v_A (Simpson, 20001 samples over
    0.5 s, zero while it sticks), plus the restarts of the slips, each at most 2 delta m |v|: to 1e-6 of
    the energy lost plus that bound times the number of switches (and within 2 % of the energy lost)."""
    top = DEFAULT_TOP
    t = np.linspace(0.0, 0.5, 20001)
    run = sliding.simulate_sliding(top, Y0, t, 0.028, "coulomb", eps=0.0)
    assert run.t.size == t.size and len(run.switch_times) > 10
    power = np.sum(run.force * run.sliding_velocity, axis=1)
    assert np.all(power <= 1e-12 * np.abs(power).max())       # rounding while it sticks
    work = cumulative_simpson(power, x=t, initial=0.0)
    lost = run.E[0] - run.E[-1]
    assert lost > 1e-4 * run.E[0]
    jumps = len(run.switch_times) * 2 * SLIP_FLOOR * top.m * np.abs(run.com_velocity).max()
    residual = np.abs(run.E - run.E[0] - work).max()
    assert residual < 1e-6 * lost + jumps
    # in this marginal run (mu just below the need, a switch every 25 ms) the restarts stay within 2 % of the
    # energy that friction dissipates
    assert residual < 0.02 * lost
