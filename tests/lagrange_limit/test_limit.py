"""The rolling top against the Lagrange top in the limits where they must agree.

Small-sphere limit: R -> eps R, g -> g/eps (beta ~ eps^2 -> 0, alpha m g R fixed); the rolling top
tends to the hanging Lagrange top (I1, I3, Mgl = -alpha m g R) with errors of first order in beta.
Peg limit: R -> eps R, alpha -> alpha/eps (l = alpha R fixed); the top tends to the Lagrange top
(I1 + m l^2, I3, -m g l) with errors of first order in R.
"""
import numpy as np
import pytest

from ttlib import TippeTop
from ttlib import equations
from ttlib import limits as L
from ttlib import separation as S
from ttlib import simulation
from ttlib.integrals import integrals

EPS = (0.1, 0.05, 0.025, 0.0125)

TOPS = {
    "default": TippeTop(m=0.02, R=0.02, alpha=0.3, I1=0.94 * 0.4 * 0.02 * 0.02**2, I3=0.4 * 0.02 * 0.02**2),
    "heavy-flat": TippeTop(m=0.2, R=0.05, alpha=0.6, I1=0.6e-4, I3=1.0e-4),
    "light-long": TippeTop(m=0.01, R=0.03, alpha=0.15, I1=4.5e-6, I3=3.0e-6),
}
STATES = {
    "nutating": np.array([0.7, 0.1, 0.2, 1.0, 3.0, 40.0]),
    "fast-spin-low": np.array([2.2, 0.0, 0.0, -2.0, -5.0, -120.0]),
}


def _window(lt, y0):
    """A window of about three nutation periods of the Lagrange top (at most 1 s)."""
    L3, Lz, E = lt.integrals(y0[0], y0[3], y0[4], y0[5])
    return min(3 * lt.nutation_period(L3, Lz, E), 1.0)


@pytest.mark.parametrize("top_name", list(TOPS))
@pytest.mark.parametrize("state_name", list(STATES))
def test_trajectories_converge_at_first_order_in_beta(top_name, state_name):
    top, y0 = TOPS[top_name], STATES[state_name]
    lt = L.lagrange_counterpart(top)
    t = np.linspace(0, _window(lt, y0), 301)
    exact = lt.exact_motion(y0, t)
    betas, errors = [], []
    for eps in EPS:
        rolling = L.shrunk_top(top, eps)
        traj = simulation.simulate(rolling, y0, t)
        err = max(np.abs(traj.theta - exact.theta).max(), np.abs(traj.phi - exact.phi).max(),
                  np.abs(traj.psi - exact.psi).max())
        betas.append(rolling.beta)
        errors.append(err)
    order = L.convergence_order(betas, errors)
    assert 0.9 < order < 1.1, (betas, errors)
    # beta falls by 64 over the sequence: a first-order error falls by about as much
    assert errors[-1] < errors[0] / 40


@pytest.mark.parametrize("top_name", list(TOPS))
def test_integrals_converge_at_first_order_in_beta(top_name):
    top = TOPS[top_name]
    lt = L.lagrange_counterpart(top)
    rng = np.random.default_rng(7)
    for _ in range(5):
        y = np.array([rng.uniform(0.2, 2.9), 0, 0, *rng.normal(0, [3, 10, 60])])
        target = np.array(lt.integrals(y[0], y[3], y[4], y[5]))
        betas, errs = [], []
        for eps in EPS:
            rolling = L.shrunk_top(top, eps)
            mapped = np.array(L.lagrange_integrals(rolling, *integrals(rolling, y[0], y[3], y[4], y[5])))
            scale = np.array([abs(target[0]) + abs(target[1]), abs(target[0]) + abs(target[1]), abs(target[2])])
            betas.append(rolling.beta)
            errs.append(np.max(np.abs(mapped - target) / scale))
        assert 0.9 < L.convergence_order(betas, errs) < 1.1


@pytest.mark.parametrize("top_name", list(TOPS))
def test_equations_of_motion_converge_at_first_order_in_beta(top_name):
    top = TOPS[top_name]
    lt = L.lagrange_counterpart(top)
    rng = np.random.default_rng(11)
    for _ in range(5):
        y = np.array([rng.uniform(0.2, 2.9), 0, 0, *rng.normal(0, [3, 10, 60])])
        target = lt.euler_rhs(0.0, y)
        betas, errs = [], []
        for eps in EPS:
            rolling = L.shrunk_top(top, eps)
            betas.append(rolling.beta)
            errs.append(np.abs(equations.euler_rhs(rolling, 0.0, y) - target).max() / np.abs(target).max())
        assert 0.9 < L.convergence_order(betas, errs) < 1.1


@pytest.mark.parametrize("top_name", list(TOPS))
def test_closed_form_of_the_lagrange_top_matches_its_integration(top_name):
    lt = L.lagrange_counterpart(TOPS[top_name])
    for y0 in STATES.values():
        t = np.linspace(0, _window(lt, y0), 401)
        exact = lt.exact_motion(y0, t)
        num = lt.simulate(y0, t)
        assert np.abs(exact.theta - num.theta).max() < 1e-10
        assert np.abs(exact.phi - num.phi).max() < 1e-9
        assert np.abs(exact.psi - num.psi).max() < 1e-9


def test_periods_and_precession_converge():
    top, y0 = TOPS["default"], STATES["nutating"]
    lt = L.lagrange_counterpart(top)
    L3, Lz, E = lt.integrals(y0[0], y0[3], y0[4], y0[5])
    T_lt = lt.nutation_period(L3, Lz, E)
    dphi_lt, _ = lt.precession_per_period(L3, Lz, E)
    betas, eT, ephi = [], [], []
    for eps in EPS:
        rolling = L.shrunk_top(top, eps)
        D, lam, Er = integrals(rolling, y0[0], y0[3], y0[4], y0[5])
        betas.append(rolling.beta)
        eT.append(abs(S.nutation_period(rolling, D, lam, Er, theta0=y0[0]) - T_lt) / T_lt)
        ephi.append(abs(S.precession_per_period(rolling, D, lam, Er, theta0=y0[0])[0] - dphi_lt))
    assert 0.9 < L.convergence_order(betas, eT) < 1.1
    assert 0.9 < L.convergence_order(betas, ephi) < 1.1


# ------------------------------------------------------------------ special motions
def test_vertical_rotation_ratio_tends_to_the_lagrange_condition():
    """Rolling: D/lambda = -sqrt(d(1))/(alpha - 1).  LT: Lz = L3, i.e. (lambda + alpha D/sqrt(gamma)) = D/sqrt(gamma)."""
    top = TOPS["default"]
    betas, errs = [], []
    for eps in EPS:
        r = L.shrunk_top(top, eps)
        ratio = S.vertical_ratio(r, 1)
        limit = np.sqrt(r.gamma) / (1 - r.alpha)
        betas.append(r.beta)
        errs.append(abs(ratio - limit) / limit)
    assert 0.9 < L.convergence_order(betas, errs) < 1.1


def test_precession_rates_converge():
    from ttlib.special import precession_phi_dot
    top = TOPS["default"]
    lt = L.lagrange_counterpart(top)
    for theta0, w3 in ((0.6, 60.0), (2.0, -80.0)):
        target = sorted(lt.precession_rates(theta0, w3), key=abs)
        betas, errs = [], []
        for eps in EPS:
            r = L.shrunk_top(top, eps)
            got = precession_phi_dot(r, theta0, w3)
            betas.append(r.beta)
            errs.append(max(abs(g - t) / abs(t) for g, t in zip(got, target)))
        assert 0.9 < L.convergence_order(betas, errs) < 1.1


@pytest.mark.parametrize("kind", ["spherical", "planar"])
def test_pendulum_motions_converge(kind):
    top = TOPS["default"]
    lt = L.lagrange_counterpart(top)
    y0 = lt.spherical_pendulum(1.0, 0.5, 4.0) if kind == "spherical" else lt.planar_pendulum(1.0, 0.5)
    t = np.linspace(0, 0.5, 201)
    ref = lt.simulate(y0, t)
    betas, errs = [], []
    for eps in EPS:
        r = L.shrunk_top(top, eps)
        traj = simulation.simulate(r, y0, t)
        D, lam, _ = integrals(r, y0[0], y0[3], y0[4], y0[5])
        assert D == 0.0 and (kind == "spherical" or lam == 0.0)
        betas.append(r.beta)
        errs.append(np.abs(traj.e3 - ref.e3).max())
    assert 0.9 < L.convergence_order(betas, errs) < 1.1


@pytest.mark.parametrize("y0", [np.array([0.8, 0, 0, 0.0, 0.0, 50.0]),     # starts at rest in phi: cusps
                                np.array([0.8, 0, 0, 0.0, 8.0, 50.0]),     # waves
                                np.array([0.8, 0, 0, 0.0, -3.0, 50.0])])   # loops
def test_waves_cusps_loops_agree_in_the_limit(y0):
    """The Lagrange top's kind of nutation equals the rolling top's, read off the sign of phi_dot at the turning points."""
    top = TOPS["default"]
    lt = L.lagrange_counterpart(top)
    kind_lt = lt.nutation_kind(*lt.integrals(y0[0], y0[3], y0[4], y0[5]))[0]
    r = L.shrunk_top(top, 0.0125)
    D, lam, E = integrals(r, y0[0], y0[3], y0[4], y0[5])
    th1, th2 = S.turning_points(r, D, lam, E, theta0=y0[0])
    p1, p2 = S.rates(r, th1, D, lam)[1], S.rates(r, th2, D, lam)[1]
    scale = max(abs(p1), abs(p2))
    if min(abs(p1), abs(p2)) < 1e-9 * scale:
        kind_r = "cusps"
    elif p1 * p2 > 0:
        kind_r = "waves"
    else:
        kind_r = "loops"
    assert kind_r == kind_lt


# ------------------------------------------------------------------ the peg limit
def test_peg_limit_converges_at_first_order_in_R():
    top = TippeTop(m=0.02, R=0.02, alpha=0.3, I1=0.94 * 0.4 * 0.02 * 0.02**2, I3=0.4 * 0.02 * 0.02**2)
    y0 = STATES["nutating"]
    lt = L.peg_counterpart(top)
    t = np.linspace(0, 0.3, 201)
    exact = lt.exact_motion(y0, t)
    Rs, errs, ierrs = [], [], []
    target = np.array(lt.integrals(y0[0], y0[3], y0[4], y0[5]))
    for eps in (0.02, 0.01, 0.005, 0.0025):
        peg = L.peg_top(top, eps)
        traj = simulation.simulate(peg, y0, t)
        Rs.append(peg.R)
        errs.append(np.abs(traj.e3 - exact.e3).max())
        mapped = np.array(L.peg_integrals(peg, *integrals(peg, y0[0], y0[3], y0[4], y0[5])))
        ierrs.append(np.max(np.abs(mapped - target) / np.abs(target)))
    assert 0.9 < L.convergence_order(Rs, errs) < 1.1
    assert 0.9 < L.convergence_order(Rs, ierrs) < 1.1


def test_limit_helpers_validate():
    top = TOPS["default"]
    with pytest.raises(ValueError, match="eps must be a positive finite number"):
        L.shrunk_top(top, 0.0)
    with pytest.raises(ValueError, match="h and err must be positive"):
        L.convergence_order([1.0, 0.5], [1.0, 0.0])
