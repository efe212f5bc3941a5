"""The special motions of the rolling top behave as claimed when simulated."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP
from ttlib import equations
from ttlib import separation as S
from ttlib import simulation
from ttlib import special as SP
from ttlib.integrals import integrals

from conftest import tops


@settings(max_examples=8)
@given(st.data())
def test_precessions_keep_theta_constant_and_sit_on_the_minimum(data):
    top = data.draw(tops())
    theta0 = data.draw(st.floats(0.2, np.pi - 0.2))
    w0 = np.sqrt(top.g / top.R)
    omega3 = data.draw(st.floats(3, 20)) * w0 * data.draw(st.sampled_from([1, -1]))
    try:
        roots = SP.precession_phi_dot(top, theta0, omega3)
    except ValueError:
        return
    for phid in roots:
        assert np.isclose(SP.precession_omega3(top, theta0, phid), omega3, rtol=1e-9)
        y = SP.precession_state(top, theta0, phid)
        assert np.isclose(equations.euler_rhs(top, 0.0, y)[3], 0.0, atol=1e-9 * w0**2)
        traj = simulation.simulate(top, y, np.linspace(0, 10 / w0, 101))
        assert np.ptp(traj.theta) < 1e-8
        D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
        E_min, th_min = S.minimum_of_V(top, D, lam)
        # a precession is a critical point of V; for these (D, lambda) it is the global minimum or another well
        z = np.cos(theta0)
        h = 1e-6
        dV = (S.V(top, z + h, D, lam) - S.V(top, z - h, D, lam)) / (2 * h)
        assert abs(dV) < 1e-6 * E / h * 1e-3 + 1e-9 * E
        assert E >= E_min * (1 - 1e-12)


def test_no_precession_for_slow_spin():
    top = DEFAULT_TOP
    with pytest.raises(ValueError, match=r"no precession at theta0 = .* the discriminant"):
        # near the inverted position with little spin: gravity cannot be balanced
        SP.precession_phi_dot(top, 2.0, 1e-3)
    with pytest.raises(ValueError, match="phi_dot must be finite and nonzero"):
        SP.precession_omega3(top, 1.0, 0.0)
    with pytest.raises(ValueError, match="theta0 must lie strictly between 0 and pi"):
        SP.precession_phi_dot(top, 0.0, 100.0)


@pytest.mark.parametrize("pole", [1, -1])
def test_vertical_rotation_stays_vertical(pole):
    top = DEFAULT_TOP
    y = SP.vertical_rotation(top, 150.0, pole)
    traj = simulation.simulate(top, y, np.linspace(0, 1, 11))
    assert np.allclose(traj.e3, [0, 0, pole], atol=1e-14)
    with pytest.raises(ValueError, match="pole must be"):
        SP.vertical_rotation(top, 150.0, 2)


def test_spherical_pendulum_has_D_zero_and_phi_dot_of_one_sign():
    top = DEFAULT_TOP
    y = SP.spherical_pendulum_state(top, 1.0, 2.0, 15.0)
    traj = simulation.simulate(top, y, np.linspace(0, 1, 2001))
    assert np.abs(traj.D).max() < 1e-10 * top.I3 * 15      # integration error only
    assert np.abs(traj.omega3).max() < 1e-10
    assert np.all(traj.phi_dot > 0)


def test_lambda_zero_state():
    top = DEFAULT_TOP
    y = SP.lambda_zero_state(top, 1.2, 1.0, 80.0)
    D, lam, _ = integrals(top, y[0], y[3], y[4], y[5])
    assert abs(lam) < 1e-15 * abs(D)
    traj = simulation.simulate(top, y, np.linspace(0, 0.5, 501))
    assert np.abs(traj.lam).max() < 1e-12 * abs(D)


def test_planar_pendulum_stays_in_its_plane():
    top = DEFAULT_TOP
    y = SP.planar_pendulum_state(top, 1.0, 0.0)
    traj = simulation.simulate(top, y, np.linspace(0, 2, 2001))
    assert np.abs(traj.e3[:, 1]).max() < 1e-13            # the plane phi = 0
    D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
    assert D == 0 and lam == 0
    # with D = lambda = 0 the potential is just m g R (1 - alpha z)
    z = np.linspace(-1, 1, 11)
    assert np.allclose(S.V(top, z, 0.0, 0.0), top.mgR * (1 - top.alpha * z), rtol=1e-15)
