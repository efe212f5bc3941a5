"""The batch integrator of the outcome maps against one solve_ivp (DOP853) run per grid point."""
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from scipy.interpolate import CubicHermiteSpline

from ttlib import DEFAULT_TOP, sliding
from ttlib.inversion_map import INVERTED_THETA, OUTCOMES, band_map, inversion_map, sliding_outcomes, tops_outcomes
from ttlib.top import TippeTop

from conftest import SLOW_PHASES, tops

DT = 1e-3          # sampling of the reference runs [s]
T_TOL = 1e-3       # the crossing times agree to this [s]


def _reference(top, omega3, mu, friction, t_end, theta0=0.1):
    """Outcome, crossing times and minimum normal force of one simulate_sliding run (DOP853, rtol 1e-10);
    crossings on scipy's cubic Hermite spline of cos(theta) through the samples and their exact derivatives."""
    t = np.arange(0.0, t_end + DT / 2, DT)
    traj = sliding.simulate_sliding(top, [theta0, 0, 0, 0, 0, omega3], t, mu, friction, rtol=1e-10, atol=1e-12)
    z = traj.e3[:, 2]
    spline = CubicHermiteSpline(traj.t, z, np.cross(traj.omega, traj.e3)[:, 2])
    times = []
    for level in (0.0, np.cos(INVERTED_THETA)):
        roots = spline.solve(level, extrapolate=False)
        times.append(roots[0] if roots.size else np.nan)
    if traj.contact_lost_at is not None:
        outcome = "lift-off"
    elif np.isfinite(times[1]):
        outcome = "inverted"
    else:
        outcome = "not inverted"
    end = times[1] if outcome == "inverted" else t_end
    gmin = traj.normal_force[traj.t <= end].min()
    return outcome, times, gmin, traj


@pytest.mark.parametrize("omega3, mu, friction, t_end, expected", [
    (100.0, 0.3, "viscous", 8.0, "inverted"),        # the book's inversion
    (100.0, 1.0, "viscous", 4.0, "inverted"),
    (30.0, 0.3, "viscous", 4.0, "not inverted"),
    (200.0, 0.3, "viscous", 6.0, "lift-off"),
    (100.0, 0.1, "coulomb", 6.0, "not inverted"),   # rises past pi/2, then rolls on without inverting
    (150.0, 0.1, "coulomb", 4.0, "lift-off"),
])
def test_batch_matches_solve_ivp(omega3, mu, friction, t_end, expected):
    """Same outcome, times to theta = pi/2 and pi - 0.1 within 1e-3 s, lift-off time within 1e-3 s, and the
    minimum normal force within 1 % of m g (the batch takes it over its step ends, the reference over 1 ms samples)."""
    top = DEFAULT_TOP
    out = sliding_outcomes(top, omega3, mu, friction, t_end=t_end)
    ref_outcome, ref_times, ref_gmin, traj = _reference(top, omega3, mu, friction, t_end)
    assert ref_outcome == expected
    assert OUTCOMES[int(out.outcome)] == expected
    for got, want in zip((out.t_half, out.t_inverted), ref_times):
        assert np.isnan(got) == np.isnan(want)
        if np.isfinite(want):
            assert abs(got - want) < T_TOL
    if expected == "lift-off":
        assert abs(out.t_stop - traj.contact_lost_at) < T_TOL
        assert out.min_normal_force == 0.0
    else:
        assert abs(out.min_normal_force - ref_gmin) < 0.01 * top.m * top.g
    assert abs(out.theta_max - traj.theta[traj.t <= out.t_stop].max()) < 0.02


@settings(max_examples=5, phases=SLOW_PHASES)
@given(st.data())
def test_batch_matches_solve_ivp_for_any_top(data):
    """Over random tops, two runs of one batch (fast spins, viscous friction) over 10 periods sqrt(R/g):
    the largest theta and the smallest normal force agree with simulate_sliding (to 1e-3 rad and 1 % of m g)."""
    top = data.draw(tops())
    w0 = np.sqrt(top.g / top.R)
    spins = np.array([data.draw(st.floats(3.0, 10.0)) * w0, data.draw(st.floats(3.0, 10.0)) * w0])
    mu = data.draw(st.floats(0.1, 2.0))
    t_end = 10.0 / w0
    out = sliding_outcomes(top, spins, mu, t_end=t_end)
    for i, w3 in enumerate(spins):
        t = np.linspace(0.0, t_end, 2001)
        traj = sliding.simulate_sliding(top, [0.1, 0, 0, 0, 0, w3], t, mu, rtol=1e-10, atol=1e-12)
        assume(traj.contact_lost_at is None and traj.singular_at is None)
        end = out.t_stop[i]
        assert abs(out.theta_max[i] - traj.theta[traj.t <= end].max()) < 1e-3
        assert abs(out.min_normal_force[i] - traj.normal_force[traj.t <= end].min()) < 0.01 * top.m * top.g


def test_batch_of_the_unsmoothed_coulomb_law_matches_simulate_sliding():
    """Coulomb's law without smoothing (eps = 0): runs that stick for ever (mu above the need of their
    rolling motion), that switch many times (just below it) and that slide (well below): the batch's largest
    theta agrees with simulate_sliding's (phase by phase with solve_ivp events) to 1e-3 rad, and its
    smallest normal force to 1 % of m g."""
    top = DEFAULT_TOP
    spins = np.array([100.0, 100.0, 60.0, 150.0])
    mus = np.array([0.1, 0.028, 0.01, 0.02])
    t_end = 0.6
    out = sliding_outcomes(top, spins, mus, "coulomb", eps=0.0, t_end=t_end)
    t = np.linspace(0.0, t_end, 1201)
    for i, (w3, mu) in enumerate(zip(spins, mus)):
        traj = sliding.simulate_sliding(top, [0.1, 0, 0, 0, 0, w3], t, mu, "coulomb", eps=0.0)
        assert OUTCOMES[int(out.outcome[i])] == "not inverted"
        assert abs(out.theta_max[i] - traj.theta.max()) < 1e-3
        assert abs(out.min_normal_force[i] - traj.normal_force.min()) < 0.01 * top.m * top.g
        if i == 0:
            assert traj.switch_times == () and out.theta_max[i] == pytest.approx(0.1, abs=1e-12)
        if i == 1:
            assert len(traj.switch_times) > 10


def test_inversion_map_shape_and_order():
    top = DEFAULT_TOP
    grid = inversion_map(top, [30.0, 100.0, 150.0], [0.3, 1.0], t_end=1.0)
    assert grid.outcome.shape == (3, 2)
    assert np.array_equal(grid.omega3[:, 0], [30.0, 100.0, 150.0]) and np.array_equal(grid.mu[0], [0.3, 1.0])
    single = sliding_outcomes(top, 150.0, 1.0, t_end=1.0)
    assert grid.theta_max[2, 1] == pytest.approx(float(single.theta_max), abs=1e-6)


@pytest.mark.parametrize("kwargs, message", [
    ({"friction": "dry"}, r"^friction must be one of"),
    ({"eps": 0.0}, r"^eps must be a positive smoothing speed"),
    ({"theta0": 0.0}, r"^theta0 must"),
    ({"t_end": 0.0}, r"^t_end must be positive"),
    ({"t_end": np.inf}, r"^t_end must be finite"),
    ({"rtol": -1e-8}, r"^rtol must be positive"),
    ({"atol": 0.0}, r"^atol must be positive"),
    ({"first_step": 0.0}, r"^first_step must be positive"),
    ({"max_steps": 0}, r"^max_steps must be an integer >= 1"),
    ({"max_steps": 2.5}, r"^max_steps must be an integer >= 1"),
    ({"omega3": [100.0, np.nan]}, r"^omega3 must be finite"),
    ({"mu": -0.1}, r"^mu must be finite and non-negative"),
    ({"omega3": [1.0, 2.0, 3.0], "mu": [0.1, 0.2]}, r"^omega3 and mu must broadcast together"),
])
def test_bad_arguments_rejected(kwargs, message):
    args = {"omega3": 100.0, "mu": 0.3, **kwargs}
    with pytest.raises(ValueError, match=message):
        sliding_outcomes(DEFAULT_TOP, **args)


def test_inversion_map_needs_1d_axes():
    with pytest.raises(ValueError, match=r"^omega3 must be a 1-D array with at least one value"):
        inversion_map(DEFAULT_TOP, [[100.0]], [0.3])
    with pytest.raises(ValueError, match=r"^mu must be a 1-D array with at least one value"):
        inversion_map(DEFAULT_TOP, [100.0], [])


def test_too_many_steps_and_step_underflow_raise():
    with pytest.raises(RuntimeError, match=r"^the batch needed more than max_steps = 5 steps"):
        sliding_outcomes(DEFAULT_TOP, 100.0, 0.3, t_end=1.0, max_steps=5)
    with pytest.raises(RuntimeError, match=r"^step size underflow in run 0"):
        sliding_outcomes(DEFAULT_TOP, 100.0, 0.3, t_end=1.0, rtol=1e-300, atol=1e-300)


def _variant(top, alpha, gamma):
    return TippeTop(m=top.m, R=top.R, alpha=alpha, I1=gamma * top.I3, I3=top.I3, g=top.g)


def test_tops_outcomes_equals_one_top_at_a_time():
    """Runs of different tops in one batch: each run advances with its own step sizes, so it equals the
    run of its top alone (to rounding), for both friction laws."""
    top = DEFAULT_TOP
    others = [_variant(top, 0.2, 1.1), _variant(top, 0.45, 0.8)]
    for friction, mu in (("viscous", 0.5), ("coulomb", 0.05)):
        mixed = tops_outcomes([top, *others], [120.0, 90.0, 150.0], mu, friction, t_end=0.8, eps=1e-2)
        assert mixed.gamma.tolist() == pytest.approx([0.94, 1.1, 0.8])
        for k, (t, w3) in enumerate(zip([top, *others], [120.0, 90.0, 150.0])):
            alone = sliding_outcomes(t, w3, mu, friction, t_end=0.8, eps=1e-2)
            assert mixed.outcome[k] == alone.outcome and mixed.n_steps[k] == alone.n_steps
            assert mixed.theta_max[k] == pytest.approx(float(alone.theta_max), rel=1e-12)
            assert mixed.min_normal_force[k] == pytest.approx(float(alone.min_normal_force), rel=1e-12)


def test_band_map_rows_alpha_columns_gamma_against_solve_ivp():
    """band_map's (alpha, gamma) grid: entry (i, j) is the top with alpha[i], I1 = gamma[j] I3, and its
    largest theta over a short window agrees with simulate_sliding of that top (to 1e-3 rad)."""
    top = DEFAULT_TOP
    alpha, gamma = [0.2, 0.4], [0.8, 1.0, 1.25]
    grid = band_map(top, alpha, gamma, 120.0, 0.5, t_end=0.6)
    assert grid.outcome.shape == (2, 3)
    assert np.allclose(grid.alpha[:, 0], alpha) and np.allclose(grid.gamma[0], gamma)
    t = np.linspace(0.0, 0.6, 1201)
    for i, j in ((0, 0), (1, 2)):
        traj = sliding.simulate_sliding(_variant(top, alpha[i], gamma[j]), [0.1, 0, 0, 0, 0, 120.0], t, 0.5,
                                        rtol=1e-10, atol=1e-12)
        assert abs(grid.theta_max[i, j] - traj.theta.max()) < 1e-3


def test_tops_outcomes_and_band_map_reject_bad_input():
    top = DEFAULT_TOP
    with pytest.raises(ValueError, match=r"^tops must be TippeTop records"):
        tops_outcomes([top, "not a top"], 100.0, 0.3)
    with pytest.raises(ValueError, match=r"^tops must be TippeTop records"):
        tops_outcomes([], 100.0, 0.3)
    with pytest.raises(ValueError, match=r"^omega3, mu and tops must broadcast together"):
        tops_outcomes([top, top, top], [100.0, 120.0], 0.3)
    with pytest.raises(ValueError, match=r"^unknown keyword arguments \['tend'\]"):
        tops_outcomes(top, 100.0, 0.3, tend=1.0)
    with pytest.raises(ValueError, match=r"^alpha must be a 1-D array with at least one value"):
        band_map(top, [], [0.9], 100.0, 0.3)
    with pytest.raises(ValueError, match=r"^gamma must be a 1-D array with at least one value"):
        band_map(top, [0.3], [[0.9]], 100.0, 0.3)
    with pytest.raises(ValueError, match=r"^I3 must not exceed 2\*I1"):
        band_map(top, [0.3], [0.4], 100.0, 0.3)
    with pytest.raises(ValueError, match=r"^alpha must be positive"):
        band_map(top, [-0.3], [0.9], 100.0, 0.3)
