"""The inverting tippe top: the inversion itself, the instantaneous integrals and the nutation comparison."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP
from ttlib import asymptotics as A
from ttlib import inversion as I
from ttlib.integrals import integrals


@pytest.fixture(scope="module")
def inversion():
    return I.simulate_inversion(DEFAULT_TOP, np.linspace(0.0, 12.0, 2401))


def test_default_top_inverts_without_losing_contact(inversion):
    """The book's parameters: theta reaches pi, the normal force stays positive, the end spin follows from lambda."""
    tr = inversion
    top = DEFAULT_TOP
    assert tr.contact_lost_at is None and tr.singular_at is None
    assert tr.t[-1] == 12.0
    assert tr.theta[-1] > np.pi - 0.01
    assert tr.normal_force.min() > 0.5 * top.m * top.g
    # Jellett: on the inverted spin lambda = -(1 + alpha) I3 omega3, with lambda from the initial state
    lam0 = (np.cos(I.INVERSION_THETA0) - top.alpha) * top.I3 * I.INVERSION_OMEGA3
    assert np.isclose(tr.omega3[-1], -lam0 / ((1 + top.alpha) * top.I3), rtol=1e-3)
    # the initial lambda is above the inversion threshold, as it must be
    assert lam0 > A.inverted_spin_threshold(top)
    # the centre of mass rises by 2 alpha R
    assert np.isclose(tr.com[-1, 2] - tr.com[0, 2], top.R * top.alpha * (np.cos(0.1) + 1), rtol=1e-4)


def test_fast_spin_loses_contact_through_nutation():
    """omega3 = 180 rad/s, mu = 0.3 s/m: lift-off; g_n = m (g + z_CM'') along the run (the cause: z'' -> -g)."""
    top = DEFAULT_TOP
    tr = I.simulate_inversion(top, np.arange(0.0, 5.4, 4e-4), omega3=180.0)
    assert tr.contact_lost_at is not None and tr.contact_lost_at < 5.4
    zdd = np.gradient(np.gradient(tr.com[:, 2], tr.t), tr.t)
    inner = slice(5, -5)
    assert np.allclose(tr.normal_force[inner], top.m * (top.g + zdd[inner]), atol=5e-3 * top.m * top.g)
    # the normal force swings with the wobble of theta: its minima sit at the maxima of theta
    cyc = I.wobble_cycles(tr.t, tr.theta)
    last = cyc.index[-3:]
    assert np.all(tr.normal_force[last] < 0.3 * top.m * top.g)


def test_rolling_integrals(inversion):
    tr = inversion
    D, lam, E = I.rolling_integrals(DEFAULT_TOP, tr)
    assert np.allclose(D, tr.D, rtol=1e-12) and np.allclose(lam, tr.lam, rtol=1e-12)
    # E differs by the kinetic energy of the sliding: 1/2 m (|v_roll|^2 - |v|^2)
    a = tr._a
    v_roll = -np.cross(tr.omega, a)
    dK = 0.5 * DEFAULT_TOP.m * (np.sum(v_roll**2, axis=1) - np.sum(tr.com_velocity**2, axis=1))
    assert np.allclose(E - tr.E, dK, atol=1e-12 * tr.E[0])
    # away from the poles: the coordinate formulas
    off = (tr.theta > 0.05) & (tr.theta < np.pi - 0.05)
    D2, lam2, E2 = integrals(DEFAULT_TOP, tr.theta[off], tr.theta_dot[off], tr.phi_dot[off], tr.omega3[off])
    assert np.allclose(D2, D[off], rtol=1e-9) and np.allclose(lam2, lam[off], rtol=1e-9, atol=1e-9 * abs(lam[0]))
    assert np.allclose(E2, E[off], rtol=1e-9)
    # lambda constant, E decreasing
    assert np.ptp(lam) < 1e-9 * abs(lam[0])
    assert np.all(np.diff(tr.E) <= 1e-12 * tr.E[0])


@settings(max_examples=15)
@given(P=st.floats(0.05, 2.0), amp=st.floats(1e-3, 0.5), c=st.floats(0.6, 2.5), phase=st.floats(0, 6.28))
def test_wobble_cycles_of_a_sinusoid(P, amp, c, phase):
    """theta = c + a cos(2 pi t/P + phase): periods P, maxima c + a, minima c - a (parabolic accuracy)."""
    t = np.linspace(0.0, 10 * P, 4001)
    th = c + amp * np.cos(2 * np.pi * t / P + phase)
    cyc = I.wobble_cycles(t, th)
    assert cyc.period.size >= 8
    k = cyc.index
    assert np.all(th[k] >= th[k - 1]) and np.all(th[k] >= th[k + 1])
    assert np.allclose(cyc.period, P, rtol=1e-5)
    assert np.allclose(cyc.theta_max, c + amp, atol=1e-5 * amp)
    assert np.allclose(cyc.theta_min, c - amp, atol=1e-5 * amp)
    assert np.all(cyc.t_end > cyc.t_start)


def test_free_nutation_is_the_frictionless_motion():
    """mu = 0: the observed wobble is exactly the frictionless nutation (quadrature vs integration)."""
    top = DEFAULT_TOP
    tr = I.simulate_inversion(top, np.arange(0.0, 0.5, 1e-4), mu=0.0, theta0=0.6, omega3=60.0)
    c = I.compare_nutation(top, tr)
    assert c.cycles.period.size >= 3
    assert np.allclose(c.free_period, c.cycles.period, rtol=1e-6)
    assert np.allclose(c.free_theta1, c.cycles.theta_min, atol=1e-7)
    assert np.allclose(c.free_theta2, c.cycles.theta_max_next, atol=1e-7)
    assert np.all(c.inside_free(1e-7)) and not np.any(c.inside_free(-1e-4))
    # the rolling nutation is a different motion: its period differs clearly
    assert np.all(np.abs(c.period_error) > 0.02)


def test_rolling_limit_of_the_comparison():
    """Large mu: the sliding top rolls, its wobble approaches the rolling nutation like 1/mu."""
    top = DEFAULT_TOP
    errs = []
    for mu in (100.0, 1000.0):
        tr = I.simulate_inversion(top, np.arange(0.0, 0.25, 1e-4), mu=mu)
        c = I.compare_nutation(top, tr)
        errs.append(np.abs(c.period_error).max())
        assert np.all(np.abs(c.min_error) < 0.1 * (c.cycles.theta_max - c.cycles.theta_min))
        assert np.all(c.inside_rolling(0.1 * (c.cycles.theta_max - c.cycles.theta_min)))
    assert errs[1] < 2e-4
    assert errs[1] < 0.2 * errs[0]


def test_wobble_of_the_inversion_is_the_free_nutation(inversion):
    """With the book's mu, the wobble while rising follows the frictionless nutation to a few per cent, not the rolling one."""
    tr = I.simulate_inversion(DEFAULT_TOP, np.arange(0.0, 5.0, 5e-4))
    c = I.compare_nutation(DEFAULT_TOP, tr, n_cycles=12, t_range=(0.0, 4.5))
    assert np.all(np.abs(c.free_period_error) < 0.03)
    assert np.all(c.period_error > 0.1)


def test_errors(inversion):
    with pytest.raises(ValueError, match="theta0 must lie"):
        I.simulate_inversion(DEFAULT_TOP, [0.0, 1.0], theta0=0.0)
    with pytest.raises(ValueError, match="uniformly spaced"):
        I.wobble_cycles([0, 1, 3, 4, 5, 6], np.zeros(6))
    with pytest.raises(ValueError, match="same length"):
        I.wobble_cycles([0, 1, 2, 3, 4], np.zeros(6))
    with pytest.raises(ValueError, match="fewer than two local maxima"):
        I.wobble_cycles(np.arange(10.0), np.arange(10.0))
    with pytest.raises(ValueError, match="n_cycles must be"):
        I.compare_nutation(DEFAULT_TOP, inversion, n_cycles=0)
    with pytest.raises(ValueError, match="no wobble cycle"):
        I.compare_nutation(DEFAULT_TOP, inversion, t_range=(100.0, 200.0))
    with pytest.raises(ValueError, match="same shape"):
        I.free_nutation(DEFAULT_TOP, np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="away from the poles"):
        I.free_nutation(DEFAULT_TOP, [[0.0, 0.0, 10.0]], [[0.0, 0.0, 1.0]])
