"""The friction laws of the sliding top (viscous and regularised Coulomb): the integrals, the energy balance,
the rolling limit, the convergence of the regularisation, and the refused arguments; the fast kernel of all
three laws against the vector formulas."""
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from scipy.integrate import cumulative_simpson

from ttlib import DEFAULT_TOP, simulation, sliding
from ttlib.kinematics import body_axis_1, euler_to_vector

from conftest import SLOW_PHASES, euler_states, tops

LAWS = ("viscous", "coulomb")  # the laws with a contact force only (Coulomb-Contensou: tests/test_contensou.py)
#: a friction coefficient of each law that makes the default top slide visibly (viscous in s/m, Coulomb [-])
MU = {"viscous": 0.5, "coulomb": 0.1}


def _simulate_or_reject(top, y0, t, mu, law, **kw):
    """simulate_sliding, rejecting (hypothesis.assume) the states the model refuses at t = 0."""
    try:
        traj = sliding.simulate_sliding(top, y0, t, mu, law, **kw)
    except ValueError as err:          # a state that would jump off the plane at once, or Painleve
        assert "would leave the plane" in str(err) or "friction is too strong" in str(err)
        assume(False)
    assume(traj.t.size >= 3)           # not stopped at once by a lift-off or a frictional singularity
    return traj


@pytest.mark.parametrize("law", LAWS)
@settings(max_examples=8, phases=SLOW_PHASES)
@given(data=st.data())
def test_jellett_conserved_energy_never_increases_and_friction_opposes_sliding(law, data):
    """Any contact force at A keeps lambda; F . v_A = -kappa g_n |v_A|^2 <= 0; Coulomb's |F_f| <= mu g_n."""
    top = data.draw(tops())
    y0 = data.draw(euler_states(top))
    mu = data.draw(st.floats(0.01, 2.0) if law == "viscous" else st.floats(0.01, 0.5))
    w0 = np.sqrt(top.g / top.R)
    t = np.linspace(0, 4 * 2 * np.pi / w0, 801)
    traj = _simulate_or_reject(top, y0, t, mu, law, v0=[0.0, 0.0], eps=1e-2 * np.sqrt(top.g * top.R))
    scale_L = max(abs(traj.lam[0]), top.I3 * np.abs(traj.omega[0]).max(), top.I3 * w0)
    assert np.abs(traj.lam - traj.lam[0]).max() < 1e-10 * scale_L
    assert np.diff(traj.E).max() < 1e-11 * traj.E[0]
    power = np.sum(traj.force * traj.sliding_velocity, axis=1)
    assert np.all(power <= 1e-15 * traj.E[0] * w0)
    if law == "coulomb":
        assert np.all(np.hypot(*traj.tangential_force.T) <= mu * traj.normal_force * (1 + 1e-12))


@pytest.mark.parametrize("law", LAWS)
def test_energy_balance(law):
    """E(t) - E(0) is the work of the contact force, the integral of F . v_A (Simpson, 20001 samples over 0.5 s),
    to 1e-6 of the energy lost."""
    top = DEFAULT_TOP
    t = np.linspace(0, 0.5, 20001)
    traj = sliding.simulate_sliding(top, [0.4, 0, 0, 1.0, 2.0, 120.0], t, MU[law], law, v0=[0.0, 0.0])
    assert traj.t.size == t.size
    power = np.sum(traj.force * traj.sliding_velocity, axis=1)
    work = cumulative_simpson(power, x=t, initial=0.0)
    lost = traj.E[0] - traj.E[-1]
    assert lost > 1e-3 * traj.E[0]
    assert np.abs(traj.E - traj.E[0] - work).max() < 1e-6 * lost


def test_viscous_rolling_limit():
    """Started rolling, the viscous top approaches the rolling one as mu -> infinity (error falls 5x per 10x mu)."""
    top = DEFAULT_TOP
    y0 = [0.8, 0.0, 0.0, 2.0, 10.0, 100.0]
    t = np.linspace(0, 0.1, 101)
    roll = simulation.simulate(top, y0, t)
    errs = [np.abs(sliding.simulate_sliding(top, y0, t, mu, "viscous").theta - roll.theta).max()
            for mu in (1e2, 1e3)]
    assert errs[1] < errs[0] / 5


@settings(max_examples=6, phases=SLOW_PHASES)
@given(st.data())
def test_coulomb_top_started_rolling_keeps_rolling(data):
    """With mu twice the largest r = |F_xy|/F_z that the rolling motion needs, the Coulomb top started rolling
    sticks: its sliding speed stays below the closed form eps r/sqrt(mu^2 - r^2) (from mu g_n |v_A|/sqrt(|v_A|^2+eps^2)
    = r g_n, with a 10 % margin because r is that of the rolling, not of the near-rolling, motion), and theta(t)
    follows ttlib.simulation.simulate to 4 eps t / R (the contact creeps at most ~eps; in 50 random draws and
    the drawn examples, 0.01 to 2.0 eps t / R).  Restricted to rolling motions whose normal force stays above
    m g / 10 (a lift-off or a vanishing normal force leaves no friction to roll with) and that need r <= 1, as
    real contacts provide (beyond, the regularised law's large mu/eps reaches Painleve's singular contact
    factor: a drawn rolling motion needing r = 1.42 did)."""
    top = data.draw(tops())
    y0 = data.draw(euler_states(top))
    w0 = np.sqrt(top.g / top.R)
    t = np.linspace(0, 2 * 2 * np.pi / w0, 401)
    roll = simulation.simulate(top, y0, t)
    assume(roll.normal_force.min() > 0.1 * top.m * top.g)
    r = np.hypot(*roll.tangential_force.T) / roll.normal_force
    assume(r.max() <= 1.0)
    mu = 2.0 * max(r.max(), 1e-3)
    eps = 1e-3 * np.sqrt(top.g * top.R)
    traj = sliding.simulate_sliding(top, y0, t, mu, "coulomb", eps=eps, rtol=1e-11, atol=1e-12)
    assert traj.t.size == t.size
    v_bound = 1.1 * eps * r.max() / np.sqrt(mu**2 - r.max() ** 2)
    assert np.abs(traj.sliding_velocity).max() <= v_bound
    assert np.abs(traj.theta - roll.theta).max() < 4 * eps * t[-1] / top.R


def test_coulomb_rolling_limit_converges_as_eps_falls():
    """The near-rolling Coulomb top converges to the rolling top like eps (error quartered with eps / 4)."""
    top = DEFAULT_TOP
    y0 = [0.8, 0.0, 0.0, 2.0, 10.0, 100.0]
    t = np.linspace(0, 0.2, 201)
    roll = simulation.simulate(top, y0, t)
    errs = [np.abs(sliding.simulate_sliding(top, y0, t, 0.5, "coulomb", eps=eps, rtol=1e-11, atol=1e-12).theta
                   - roll.theta).max() for eps in (4e-4, 1e-4)]
    assert errs[0] < 1e-3
    assert errs[1] < errs[0] / 3


def test_coulomb_regularisation_converges_on_a_sliding_motion():
    """A top that slides (started with its centre of mass at rest): the motions with eps = 1e-3, 5e-4, 2.5e-4 m/s
    converge linearly in eps (the difference of theta at least nearly halves per halving: ratio < 0.6), so the
    last one is within about the last difference, < 3e-3 rad over 0.5 s, of the limit eps -> 0."""
    top = DEFAULT_TOP
    y0 = [0.4, 0, 0, 1.0, 2.0, 120.0]
    t = np.linspace(0, 0.5, 501)
    th = [sliding.simulate_sliding(top, y0, t, 0.1, "coulomb", eps=eps, v0=[0.0, 0.0], rtol=1e-11,
                                   atol=1e-12).theta for eps in (1e-3, 5e-4, 2.5e-4)]
    d1, d2 = np.abs(th[1] - th[0]).max(), np.abs(th[2] - th[1]).max()
    assert d2 < 0.6 * d1
    assert d2 < 3e-3


def test_coulomb_slides_at_mu_g_n():
    """While sliding fast compared with eps, Coulomb's friction force is mu g_n, opposite to v_A."""
    top = DEFAULT_TOP
    traj = sliding.simulate_sliding(top, [0.4, 0, 0, 1.0, 2.0, 120.0], np.linspace(0, 0.05, 51), 0.1, "coulomb",
                                    v0=[0.0, 0.0], eps=1e-4)
    speed = np.hypot(*traj.sliding_velocity[:, :2].T)
    fast = speed > 1e3 * 1e-4
    assert fast.sum() > 40
    ff = traj.tangential_force[fast]
    assert np.allclose(np.hypot(*ff.T), 0.1 * traj.normal_force[fast], rtol=1e-6)
    cosang = np.sum(ff * traj.sliding_velocity[fast, :2], axis=1) / (np.hypot(*ff.T) * speed[fast])
    assert np.allclose(cosang, -1.0, atol=1e-12)


def test_zero_friction_is_the_same_for_both_laws():
    top = DEFAULT_TOP
    y0, t = [0.6, 0, 0, 2.0, 5.0, 100.0], np.linspace(0, 0.3, 31)
    a = sliding.simulate_sliding(top, y0, t, 0.0, "viscous", v0=[0.01, 0.0])
    b = sliding.simulate_sliding(top, y0, t, 0.0, "coulomb", v0=[0.01, 0.0])
    assert np.array_equal(a.theta, b.theta) and np.array_equal(a.E, b.E)
    assert b.friction == "coulomb" and b.eps == sliding.COULOMB_SMOOTHING and a.friction == "viscous"


@pytest.mark.parametrize("law", sliding.FRICTION_LAWS)
@given(data=st.data())
def test_kernel_matches_vector_formulas(law, data):
    """sliding_kernel (plain arithmetic, one state) equals sliding_rhs (numpy vectors) for every law, and the
    same kernel on a (13, 3) array of states, one mu each, equals it column by column (the array path of the
    Coulomb-Contensou factors against their float path)."""
    top = data.draw(tops())
    y = data.draw(euler_states(top))
    mu = data.draw(st.floats(0.0, 1.0))
    eps = data.draw(st.floats(1e-6, 1.0))
    a_c = data.draw(st.floats(0.0, 0.2)) * top.R      # used by the Coulomb-Contensou law only
    v = data.draw(st.lists(st.floats(-1, 1), min_size=2, max_size=2))
    x = np.concatenate([euler_to_vector(y), body_axis_1(*y[:3]), [0.1, -0.2], v])
    fast, _, _ = sliding.sliding_kernel(top, mu, law, eps, a_c)(x)
    ref = sliding.sliding_rhs(top, 0.0, x, mu, law, eps, a_c)
    assert np.allclose(fast, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
    X = np.column_stack([x, x, x])
    fast3, _, _ = sliding.sliding_kernel(top, np.array([0.0, mu, mu]), law, eps, a_c)(X)
    for col in (1, 2):
        assert np.allclose(np.array(fast3)[:, col], fast, rtol=1e-14, atol=1e-14 * np.abs(ref).max())


@pytest.mark.parametrize("friction", ["dry", "Coulomb", "", None, 3])
def test_bad_friction_law_rejected(friction):
    with pytest.raises(ValueError, match=r"^friction must be one of \('viscous', 'coulomb', 'coulomb-contensou'\), got "):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], 0.1, friction)


@pytest.mark.parametrize("law, eps", [("coulomb", -1e-3), ("viscous", 0.0), ("coulomb-contensou", 0.0)])
def test_non_positive_eps_rejected(law, eps):
    """eps = 0 is the unregularised Coulomb law (tests/test_stick_slip.py); refused for the other laws."""
    with pytest.raises(ValueError, match=f"^eps must be a positive smoothing speed \\[m/s\\] for '{law}' "
                                         r"\(0 only for 'coulomb'\), got "):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], 0.1, law, eps=eps)


@pytest.mark.parametrize("eps, message", [(np.nan, "eps must be finite"), (np.inf, "eps must be finite"),
                                          ("a", "eps must be a real number"), (True, "eps must be a real number")])
def test_non_finite_or_non_real_eps_rejected(eps, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], 0.1, "coulomb", eps=eps)
