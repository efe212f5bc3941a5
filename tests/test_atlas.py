"""The atlas: the minimal surface against high-precision minimisation, and the classification against simulations."""
import mpmath
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP
from ttlib import atlas as A
from ttlib import separation as S
from ttlib import simulation
from ttlib import special as SP
from ttlib.integrals import integrals

from conftest import any_tops, euler_states


def _V_mp(top, th, D, lam):
    m, R, al, I1, I3, g = (mpmath.mpf(x) for x in (top.m, top.R, top.alpha, top.I1, top.I3, top.g))
    z, s2 = mpmath.cos(th), mpmath.sin(th) ** 2
    A_ = al - z
    beta, gamma, mR2 = m * R**2 / I3, I1 / I3, m * R**2
    d = gamma + beta * A_**2 + beta * gamma * s2
    w3 = D / (I3 * mpmath.sqrt(d))
    N = lam + A_ * I3 * w3
    return m * g * R * (1 - al * z) + ((mR2 * A_**2 + I1) * N**2 / (I1**2 * s2)
                                      + 2 * mR2 * A_ * w3 * N / I1 + (mR2 * s2 + I3) * w3**2) / 2


def _reference_minimum(top, D, lam):
    """Global minimum of V at 30 digits: a dense scan, then mpmath's root finder on dV/dtheta."""
    with mpmath.workdps(30):
        Dm, lm = mpmath.mpf(D), mpmath.mpf(lam)
        grid = np.concatenate([np.geomspace(1e-7, 0.05, 60), np.linspace(0.05, np.pi - 0.05, 600),
                               np.pi - np.geomspace(1e-7, 0.05, 60)])
        vals = [_V_mp(top, mpmath.mpf(t), Dm, lm) for t in grid]
        best = None
        for i in range(1, len(grid) - 1):
            if vals[i] <= vals[i - 1] and vals[i] <= vals[i + 1]:
                t = mpmath.findroot(lambda x: mpmath.diff(lambda y: _V_mp(top, y, Dm, lm), x),
                                    (mpmath.mpf(grid[i - 1]), mpmath.mpf(grid[i + 1])), solver="anderson")
                v = _V_mp(top, t, Dm, lm)
                if best is None or v < best:
                    best = v
        return float(best)


@pytest.mark.parametrize("D, lam", [
    (5e-4, 1.4e-4), (-3e-4, 2e-4), (1e-3, -5e-4), (0.0, 3e-4), (4e-4, 0.0),
    # close to the vertical-rotation ratios of theta = 0 and theta = pi
    (2.0 * 1.001 * 2e-4, 2e-4), (-1.7482 * 0.999 * 3e-4, 3e-4),
])
def test_minimal_surface_against_high_precision(D, lam):
    top = DEFAULT_TOP
    if abs(D / lam if lam else 0) > 1.5:      # put the ratio cases exactly next to the computed ratios
        pole = 1 if D / lam > 0 else -1
        D = S.vertical_ratio(top, pole) * lam * (1.001 if pole == 1 else 0.999)
    E, th = A.minimal_surface(top, D, lam)
    ref = _reference_minimum(top, D, lam)
    assert abs(E - ref) <= 1e-12 * abs(ref)


@settings(max_examples=10)
@given(st.data())
def test_minimal_surface_matches_the_other_minimiser(data):
    """Two independent minimisers (atlas: grid + Newton; separation: grid + Chandrupatla) agree."""
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    D, lam, _ = integrals(top, y[0], y[3], y[4], y[5])
    E1, _ = A.minimal_surface(top, D, lam)
    E2, _ = S.minimum_of_V(top, D, lam)
    assert abs(E1 - E2) <= 1e-12 * max(abs(E2), top.mgR)


def test_minimal_surface_is_vectorised():
    top = DEFAULT_TOP
    D = np.linspace(-1e-3, 1e-3, 7)[:, None]
    lam = np.linspace(-5e-4, 5e-4, 5)[None, :]
    E, th = A.minimal_surface(top, D, lam)
    assert E.shape == th.shape == (7, 5)
    assert np.isclose(E[2, 3], A.minimal_surface(top, D[2, 0], lam[0, 3])[0], rtol=1e-14)


def test_local_minima_are_critical_points_and_the_lowest_is_the_surface():
    top = DEFAULT_TOP
    for D, lam in ((5e-4, 1.4e-4), (S.vertical_ratio(top, 1) * 2e-4 * 1.01, 2e-4)):
        mins = A.local_minima(top, D, lam)
        assert mins
        for E, th in mins:
            assert abs(A.dV_dtheta(top, th, D, lam)) < 1e-9 * E
        assert np.isclose(min(E for E, _ in mins), A.minimal_surface(top, D, lam)[0], rtol=1e-13)


def test_complex_step_derivative():
    top = DEFAULT_TOP
    th, D, lam = 0.9, 5e-4, 1.4e-4
    h = 1e-6
    fd = (S.V_theta(top, th + h, D, lam) - S.V_theta(top, th - h, D, lam)) / (2 * h)
    assert np.isclose(A.dV_dtheta(top, th, D, lam), fd, rtol=1e-7)


# ------------------------------------------------------------------ classification
def test_precessions_and_vertical_rotations():
    top = DEFAULT_TOP
    y = SP.precession_state(top, 1.0, SP.precession_phi_dot(top, 1.0, 100.0)[0])
    c = A.classify(top, *integrals(top, y[0], y[3], y[4], y[5]))
    assert c.kind[()] == "precession"
    for pole in (1, -1):
        y = SP.vertical_rotation(top, 150.0, pole)
        D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
        c = A.classify(top, D, lam, E)
        # both spins are fast (the inverted one needs |omega3| > 20.5 rad/s, see test_atlas_curves)
        assert c.kind[()] == "vertical rotation"
        assert c.theta1[()] == c.theta2[()] == (0.0 if pole == 1 else np.pi)
    # a slow inverted spin is not the minimum of V: its triple is also that of the homoclinic
    # nutation that approaches theta = pi asymptotically
    y = SP.vertical_rotation(top, 10.0, -1)
    c = A.classify(top, *integrals(top, y[0], y[3], y[4], y[5]))
    assert c.kind[()] == "through a pole" and c.at[()] == "theta2"
    assert c.theta2[()] == np.pi and c.theta1[()] < 3.0


@pytest.mark.parametrize("phi_dot, expected", [(0.0, "cusps"), (-3.0, "waves"), (6.0, "loops")])
def test_kinds_of_nutation_against_simulation(phi_dot, expected):
    top = DEFAULT_TOP
    y0 = np.array([0.8, 0.0, 0.0, 0.0, phi_dot, 30.0])
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    c = A.classify(top, D, lam, E)
    assert c.kind[()] == expected
    T = S.nutation_period(top, D, lam, E, theta0=y0[0])
    traj = simulation.simulate(top, y0, np.linspace(0, 2 * T, 4001))
    pd = traj.phi_dot
    if expected == "waves":
        assert np.all(pd < 0) or np.all(pd > 0)
    elif expected == "loops":
        assert pd.min() < 0 < pd.max()
    else:   # cusps: phi_dot vanishes at the turning latitude and keeps its sign otherwise
        assert c.at[()] in ("theta1", "theta2")
        assert np.all(pd >= -1e-9 * np.abs(pd).max()) or np.all(pd <= 1e-9 * np.abs(pd).max())


def test_families():
    top = DEFAULT_TOP
    for y, fam in ((SP.planar_pendulum_state(top, 1.0, 0.5), "D = lambda = 0"),
                   (SP.spherical_pendulum_state(top, 1.0, 0.5, 3.0), "D = 0"),
                   (SP.lambda_zero_state(top, 1.0, 0.5, 50.0), "lambda = 0")):
        D, lam, E = integrals(top, y[0], y[3], y[4], y[5])
        if fam == "lambda = 0":
            lam = 0.0
        c = A.classify(top, D, lam, E)
        assert c.family[()] == fam
        if fam == "D = lambda = 0":
            assert c.kind[()] == "planar"
        if fam == "D = 0":      # phi_dot = lambda / (I1 sin^2): one sign, waves
            assert c.kind[()] == "waves"


def test_below_the_minimal_surface_is_an_error():
    top = DEFAULT_TOP
    E_min, _ = A.minimal_surface(top, 5e-4, 1.4e-4)
    with pytest.raises(ValueError, match=r"no motion has these integrals: E = .* is below the minimal surface"):
        A.classify(top, 5e-4, 1.4e-4, 0.99 * E_min)
