"""The rolling and sliding top: Jellett's integral, the energy, the contact."""
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from ttlib import DEFAULT_TOP
from ttlib import simulation, sliding

from conftest import SLOW_PHASES, euler_states, tops


@settings(max_examples=10, phases=SLOW_PHASES)
@given(st.data())
def test_jellett_conserved_and_energy_decreasing(data):
    top = data.draw(tops())
    y0 = data.draw(euler_states(top))
    mu = data.draw(st.floats(0.01, 2.0))
    w0 = np.sqrt(top.g / top.R)
    t = np.linspace(0, 10 * 2 * np.pi / w0, 2001)
    try:
        traj = sliding.simulate_sliding(top, y0, t, mu=mu, v0=[0.0, 0.0])
    except ValueError as err:          # a state that would jump off the plane at once, or Painleve
        assert "would leave the plane" in str(err) or "friction is too strong" in str(err)
        assume(False)
    assume(traj.t.size >= 3)       # not stopped at once by a lift-off or a frictional singularity
    scale_L = max(abs(traj.lam[0]), top.I3 * np.abs(traj.omega[0]).max(), top.I3 * w0)
    assert np.abs(traj.lam - traj.lam[0]).max() < 1e-10 * scale_L
    # the energy never increases (beyond round-off) while in contact
    assert np.diff(traj.E).max() < 1e-11 * traj.E[0]
    # the dissipated power F . v_A is never positive
    power = np.sum(traj.force * traj.sliding_velocity, axis=1)
    assert np.all(power <= 1e-15 * traj.E[0] * w0)


def test_energy_balance():
    """E(t) - E(0) equals the work of the contact force, the integral of F . v_A (Simpson on a fine grid)."""
    from scipy.integrate import cumulative_simpson
    top = DEFAULT_TOP
    t = np.linspace(0, 0.5, 20001)
    traj = sliding.simulate_sliding(top, [0.4, 0, 0, 1.0, 2.0, 120.0], t, mu=0.5, v0=[0.0, 0.0])
    power = np.sum(traj.force * traj.sliding_velocity, axis=1)
    work = cumulative_simpson(power, x=t, initial=0.0)
    lost = traj.E[0] - traj.E[-1]
    assert lost > 1e-3 * traj.E[0]
    assert np.abs(traj.E - traj.E[0] - work).max() < 1e-6 * lost


def test_sliding_velocity_is_horizontal_and_contact_kept():
    top = DEFAULT_TOP
    traj = sliding.simulate_sliding(top, [0.3, 0, 0, 0, 0, 150.0], np.linspace(0, 1, 1001), mu=0.3, v0=[0.0, 0.0])
    assert np.abs(traj.sliding_velocity[:, 2]).max() < 1e-15
    assert np.abs(traj.contact_point[:, 2]).max() < 1e-15
    assert traj.contact_lost_at is None and traj.normal_force.min() > 0
    # friction is opposite to the sliding velocity
    ft, vA = traj.force[:, :2], traj.sliding_velocity[:, :2]
    assert np.all(np.sum(ft * vA, axis=1) <= 0)


def test_no_friction_conserves_energy_and_horizontal_momentum():
    top = DEFAULT_TOP
    traj = sliding.simulate_sliding(top, [0.6, 0, 0, 2.0, 5.0, 100.0], np.linspace(0, 1, 1001), mu=0.0, v0=[0.01, 0.0])
    assert np.abs(traj.E - traj.E[0]).max() < 1e-11 * traj.E[0]
    assert np.allclose(traj.com_velocity[:, :2], [0.01, 0.0], atol=1e-14)


def test_started_rolling_stays_close_to_rolling_with_strong_friction():
    """With a large friction coefficient the sliding top follows the rolling one (rolling is the mu -> infinity limit)."""
    top = DEFAULT_TOP
    y0 = [0.8, 0.0, 0.0, 2.0, 10.0, 100.0]
    t = np.linspace(0, 0.1, 101)
    roll = simulation.simulate(top, y0, t)
    errs = []
    for mu in (1e2, 1e3):
        slide = sliding.simulate_sliding(top, y0, t, mu=mu)
        errs.append(np.abs(slide.theta - roll.theta).max())
    assert errs[1] < errs[0] / 5


@pytest.mark.parametrize("mu", [-0.1, np.nan, np.inf, "a", True])
def test_bad_mu_rejected(mu):
    with pytest.raises(ValueError, match=r"^mu must be a finite non-negative number"):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], mu=mu)


def test_bad_v0_rejected():
    with pytest.raises(ValueError, match=r"^v0 must be a finite horizontal velocity"):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], mu=0.1, v0=[0, 0, 0])


def test_state_that_would_jump_rejected():
    """Swinging fast with the centre of mass above the centre (theta near pi), the centre of mass would have to fall faster than g."""
    with pytest.raises(ValueError, match=r"normal force g_n = -[0-9.e+-]+ N <= 0: the top would leave the plane"):
        sliding.simulate_sliding(DEFAULT_TOP, [2.8, 0, 0, 60.0, 0, 0], [0, 1], mu=0.1, v0=[0.0, 0.0])


@given(st.data())
def test_fast_kernel_matches_vector_formulas(data):
    from ttlib.kinematics import body_axis_1, euler_to_vector
    from ttlib.sliding import sliding_kernel, sliding_rhs
    top = data.draw(tops())
    y = data.draw(euler_states(top))
    mu = data.draw(st.floats(0.0, 3.0))
    v = data.draw(st.lists(st.floats(-1, 1), min_size=2, max_size=2))
    x = np.concatenate([euler_to_vector(y), body_axis_1(*y[:3]), [0.1, -0.2], v])
    fast, gn, _ = sliding_kernel(top, mu)(x)
    ref = sliding_rhs(top, 0.0, x, mu)
    assert np.allclose(fast, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())


def test_frictional_singularity_is_refused_at_the_start():
    """Near the inverted position, fast and with strong friction, the normal force is undetermined (Painleve)."""
    from ttlib import TippeTop
    top = TippeTop(m=0.2542168309614821, R=0.06, alpha=0.8372796397872377,
                   I1=0.0002617973080285435, I3=0.00031926500979090675)
    y0 = [3.09159265, 0.3, 0.0, -24.64749, 40.7309168, 0.0]
    with pytest.raises(ValueError, match=r"friction is too strong for this state: .* = -[0-9.e+-]+ is not positive"):
        sliding.simulate_sliding(top, y0, [0.0, 1e-3], mu=1.4245870484775667, v0=[0.0, 0.0])


def test_integration_stops_where_the_contact_factor_reaches_the_margin(monkeypatch):
    """The stopping event works: with the margin raised to between the factor's initial and smallest values,
    the integration stops exactly where the factor crosses it."""
    import ttlib.sliding.runs as sl
    top = DEFAULT_TOP
    y0 = [0.5, 0, 0, 2.0, 10.0, 100.0]
    t = np.linspace(0, 0.2, 2001)
    free = sliding.simulate_sliding(top, y0, t, mu=2.0, v0=[0.0, 0.0])
    assert free.singular_at is None
    c0, cmin = free.contact_factor[0], free.contact_factor.min()
    assert cmin < c0 - 1e-6
    margin = 0.5 * (c0 + cmin)
    monkeypatch.setattr(sl, "SINGULAR_MARGIN", margin)
    stopped = sliding.simulate_sliding(top, y0, t, mu=2.0, v0=[0.0, 0.0])
    assert stopped.singular_at is not None
    first = t[np.argmax(free.contact_factor < margin)]
    assert first - (t[1] - t[0]) <= stopped.singular_at <= first
    assert np.all(stopped.contact_factor >= margin - 1e-9)
