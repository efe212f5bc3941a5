"""The special curves and surfaces of the atlas, and the gallery of the paper's letters.

Independent references: 50-digit finite differences of V (mpmath), the closed-form
energy of a vertical spin, states built to have phi_dot = theta_dot = 0 (cusps by
definition), and rolling simulations.
"""
import mpmath
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP, TippeTop
from ttlib import atlas as A
from ttlib import gallery as G
from ttlib import separation as S
from ttlib import simulation
from ttlib.integrals import integrals

from conftest import SLOW_PHASES, any_tops, tops
from test_atlas import _V_mp


# ------------------------------------------------------------------ vertical rotations
def _pole_curvature_mp(top, pole, lam, h=mpmath.mpf("1e-12")):
    """2 (V(pole + h) - V(pole)) / h^2 at 50 digits, exactly on the ratio line, V(pole) in closed form."""
    with mpmath.workdps(50):
        al, I3 = mpmath.mpf(top.alpha), mpmath.mpf(top.I3)
        mgR = mpmath.mpf(top.m) * mpmath.mpf(top.g) * mpmath.mpf(top.R)   # as in _V_mp, to the last digit
        beta, gamma = mpmath.mpf(top.m) * mpmath.mpf(top.R) ** 2 / I3, mpmath.mpf(top.I1) / I3
        z0 = mpmath.mpf(pole)
        d0 = gamma + beta * (al - z0) ** 2
        lam = mpmath.mpf(lam)
        D = -mpmath.sqrt(d0) / (al - z0) * lam           # the ratio line, in 50 digits
        w3 = D / (I3 * mpmath.sqrt(d0))
        V0 = I3 * w3**2 / 2 + mgR * (1 - al * z0)         # spin energy + potential at the pole
        th = (0 if pole == 1 else mpmath.pi) + pole * h
        return float(2 * (_V_mp(top, th, D, lam) - V0) / h**2)


@pytest.mark.parametrize("pole", [1, -1])
@pytest.mark.parametrize("lam", [3e-5, 2e-4, 1e-3])
def test_pole_curvature_against_high_precision(pole, lam):
    top = DEFAULT_TOP
    ref = _pole_curvature_mp(top, pole, lam)
    assert abs(A.pole_curvature(top, pole, lam) - ref) <= 1e-8 * (abs(ref) + top.alpha * top.mgR)


@settings(max_examples=15)
@given(any_tops())
def test_pole_thresholds(top):
    """theta = 0 is a minimum of V for every spin; theta = pi only above a finite |lambda_c|
    (the local threshold; on every admissible top; at alpha = 1 the upright rotation has lam = 0 and
    no threshold in lam)."""
    if top.alpha == 1.0:
        with pytest.raises(ValueError, match="alpha = 1"):
            A.pole_threshold(top, 1)
    else:
        assert A.pole_threshold(top, 1) == 0.0
    lc = A.pole_local_threshold(top, -1)
    assert 0.0 < lc < np.inf
    assert abs(A.pole_curvature(top, -1, lc)) <= 1e-9 * top.alpha * top.mgR
    assert A.pole_curvature(top, -1, 0.99 * lc) < 0 < A.pole_curvature(top, -1, 1.01 * lc)


def test_vertical_rotations_energy_and_place_on_the_surface():
    top = DEFAULT_TOP
    lc = A.pole_threshold(top, -1)
    for pole in (1, -1):
        lam = np.array([-3, -1.5, -0.5, 0.5, 1.5, 3]) * lc
        vr = A.vertical_rotations(top, pole, lam)
        # closed form: E = I3 omega3^2 / 2 + mgR (1 -+ alpha); lambda = -(alpha -+ 1) I3 omega3
        assert np.allclose(vr.E, 0.5 * top.I3 * vr.omega3**2 + top.mgR * (1 - top.alpha * pole), rtol=1e-13)
        assert np.allclose(vr.lam, -(top.alpha - pole) * top.I3 * vr.omega3, rtol=1e-13)
        E_min, th_min = A.minimal_surface(top, vr.D, vr.lam)
        on = np.isclose(E_min, vr.E, rtol=1e-12)
        assert np.array_equal(on, vr.on_surface)
        assert np.all(th_min[on] == (0.0 if pole == 1 else np.pi))
    assert list(A.vertical_rotations(top, -1, lam).on_surface) == [True, True, False, False, True, True]


def test_vertical_rotation_errors():
    with pytest.raises(ValueError, match="pole must be"):
        A.vertical_rotations(DEFAULT_TOP, 0, 1e-4)
    with pytest.raises(ValueError, match="lam must be finite"):
        A.pole_curvature(DEFAULT_TOP, 1, np.nan)


# ------------------------------------------------------------------ the cusp surface
def test_h_ratio_is_decreasing_with_the_corrected_derivative():
    top = DEFAULT_TOP
    z = np.linspace(-0.99, 0.99, 41)
    dz = 1e-6
    fd = (A.h_ratio(top, z + dz) - A.h_ratio(top, z - dz)) / (2 * dz)
    d = S.routh_d(top, z)
    closed = -top.gamma * (1 + top.beta - top.alpha * top.beta * z) / d**1.5
    assert np.allclose(fd, closed, rtol=1e-7)
    assert np.all(fd < 0)
    with pytest.raises(ValueError, match="must lie in"):
        A.h_ratio(top, 1.5)


@settings(max_examples=15, phases=SLOW_PHASES)
@given(top=any_tops(), theta=st.floats(0.2, 2.9), omega3=st.floats(-60, 60).filter(lambda w: abs(w) > 5))
def test_a_state_at_rest_in_phi_is_a_cusp(top, theta, omega3):
    """theta_dot = phi_dot = 0 with a spin is a cusp point by definition: the cusp surface
    passes through its integrals, at its latitude, and classify (in the state's own well, theta0)
    says cusps there, at theta2.  Above the cusp energy loops: checked where V has one well and one
    cusp latitude (on a folded surface the band can grow into the other well)."""
    D, lam, E = integrals(top, theta, 0.0, 0.0, omega3)
    cs = A.cusp_surface(top, D, lam)
    assert cs.exists
    j = int(np.nanargmin(np.abs(cs.thetas - theta)))
    assert abs(cs.thetas[j] - theta) <= 1e-9
    assert abs(cs.energies[j] - E) <= 1e-12 * max(abs(E), top.mgR)
    c = A.classify(top, D, lam, E, theta0=theta)
    assert c.kind[()] == "cusps"
    assert c.at[()] == "theta2"
    # below the cusp energy waves, above it loops
    wells = A.local_minima(top, D, lam)
    E_well, th_well = min((Em, tm) for Em, tm in wells if c.theta1 <= tm <= c.theta2)
    assert E_well < E
    gap = E - E_well
    # waves below: unless a second cusp latitude (alpha > 1 + k) has a lower cusp energy, when the
    # band below E already holds it and the motion loops (a finding of the folds chapter)
    if np.all(cs.energies[np.isfinite(cs.energies)] >= E - 1e-12 * max(abs(E), top.mgR)):
        assert A.classify(top, D, lam, E - 0.2 * gap, theta0=th_well).kind[()] == "waves"
    if len(wells) == 1 and np.isfinite(cs.thetas).sum() == 1:
        assert A.classify(top, D, lam, E + 0.2 * gap).kind[()] == "loops"


@settings(max_examples=20)
@given(top=any_tops(), angle=st.floats(0, np.pi), size=st.floats(0.02, 30))
def test_cusps_sit_on_the_lower_turning_circle(top, angle, size):
    """Proved (book/09_folds.ipynb; against the paper's f)(ii)): dV/dtheta = mgR alpha sin(theta) > 0 at
    every cusp latitude, so cusps are always at theta2 of their well, and no precession has
    phi_dot = 0 (E_c > E_min).  "at" compares with the global well, so it is checked where V has one
    well (on a folded surface a cusp latitude of the other well lies above the global minimum)."""
    s = np.sqrt(top.I3 * top.mgR) * size
    D, lam = s * np.cos(angle), s * np.sin(angle)
    cs = A.cusp_surface(top, D, lam)
    if not cs.exists:
        h = A.h_ratio(top, np.linspace(-1, 1, 20001))
        assert D == 0 or not (h.min() <= -lam / D <= h.max())
        return
    for th in cs.thetas[np.isfinite(cs.thetas)]:
        if th in (0.0, np.pi):        # phi_dot = 0 at a pole: the line D = r lam (alpha = 1, lam = 0 at theta = 0)
            continue
        assert A.dV_dtheta(top, th, D, lam) > 0
    if cs.theta in (0.0, np.pi):      # a vertical rotation, on the surface
        return
    if len(A.local_minima(top, D, lam)) == 1:
        assert cs.at == "theta2"
    assert cs.E > A.minimal_surface(top, D, lam)[0]


def test_cusp_surface_outside_the_sector_and_on_the_axes():
    top = DEFAULT_TOP
    cs = A.cusp_surface(top, np.array([0.0, 5e-4, 5e-4]), np.array([1e-4, 5e-4, 0.0]))
    assert list(cs.exists) == [False, False, True]          # D = 0: phi_dot = lam/(I1 sin^2) never 0
    assert np.isinf(cs.E[0]) and np.isnan(cs.theta[0]) and cs.at[0] == ""
    assert np.isclose(cs.theta[2], np.arccos(top.alpha), rtol=1e-14)   # lam = 0: h(z) = 0 at z = alpha


# ------------------------------------------------------------------ one well everywhere
@settings(max_examples=10)
@given(tops())
def test_V_has_a_single_well(top):
    """Sampled claim, restricted to the box of tops() (unfolded: tests/test_folds.py proves the
    folds outside it): no second well of V, for random integrals, including directions a hair
    away from the vertical-rotation lines."""
    rng = np.random.default_rng(0)
    s = np.sqrt(top.I3 * top.mgR) * np.exp(rng.uniform(np.log(0.01), np.log(50), 300))
    a = rng.uniform(0, np.pi, 300)
    r = np.array([S.vertical_ratio(top, p) for p in (1, -1)])[rng.integers(0, 2, 300)]
    lam = s * np.sin(a)
    D = np.concatenate([s * np.cos(a), r * lam * (1 + rng.choice([-1, 1], 300) * 10 ** rng.uniform(-8, -1, 300))])
    lam = np.concatenate([lam, lam])
    n = A.well_count(top, D, lam)
    # a minimum at the pole itself (on a ratio line) would show no interior sign change: allow 0 or 1
    assert n.max() <= 1


# ------------------------------------------------------------------ special curves
def test_special_curves():
    top = DEFAULT_TOP
    cur = A.special_curves(top, 1e-3, 5e-4, n=21)
    assert set(cur) == {"theta = 0", "theta = pi", "theta = pi, above", "D = 0", "lambda = 0", "D = lambda = 0"}
    p = cur["D = lambda = 0"]
    assert np.isclose(p.E[0], top.mgR * (1 - top.alpha), rtol=1e-14) and p.theta[0] == 0.0
    for name in ("theta = 0", "theta = pi", "D = 0", "lambda = 0"):
        c = cur[name]
        E_min, _ = A.minimal_surface(top, c.D, c.lam)
        assert np.allclose(c.E, E_min, rtol=1e-13), name
    above = cur["theta = pi, above"]
    assert np.all(above.E > A.minimal_surface(top, above.D, above.lam)[0])
    assert np.all(np.abs(above.lam) < A.pole_threshold(top, -1))
    # lambda = 0: phi_dot = (alpha - cos theta) I3 omega3 / (I1 sin^2) changes sign at z = alpha;
    # the precession latitude stays on one side of arccos(alpha) - not on it (no phi_dot = 0 precession)
    lz = cur["lambda = 0"]
    assert np.all(np.abs(np.cos(lz.theta[lz.D != 0]) - top.alpha) > 1e-4)
    with pytest.raises(ValueError, match="D_max must be positive"):
        A.special_curves(top, 0.0, 1.0)
    with pytest.raises(ValueError, match="lam_max must be positive"):
        A.special_curves(top, 1.0, -1.0)
    with pytest.raises(ValueError, match="n must be at least 3"):
        A.special_curves(top, 1.0, 1.0, n=2)


def test_local_minima_reports_the_pole_on_the_ratio_line():
    top = DEFAULT_TOP
    lc = A.pole_threshold(top, -1)
    r = S.vertical_ratio(top, -1)
    assert A.local_minima(top, 2 * lc * r, 2 * lc)[0][1] == np.pi
    assert A.local_minima(top, 0.0, 0.0) == [(pytest.approx(top.mgR * (1 - top.alpha), rel=1e-14), 0.0)]
    below = A.local_minima(top, 0.5 * lc * r, 0.5 * lc)
    assert len(below) == 1 and 0.5 < below[0][1] < 3.0


# ------------------------------------------------------------------ the gallery of letters
@pytest.fixture(scope="module")
def gallery():
    top = DEFAULT_TOP
    return {k: G.realise(top, *p) for k, p in G.letter_points(top).items()}


def test_every_letter_is_classified_as_itself(gallery):
    for letter, r in gallery.items():
        assert r.kind == G.LETTERS[letter][0], letter
    assert gallery["f"].family == "D = 0" and gallery["g"].family == "D = lambda = 0"
    assert gallery["e"].theta1 == 0.0 and gallery["h"].theta1 == np.pi


def test_gallery_simulation_and_quadrature_agree(gallery):
    for letter, r in gallery.items():
        th = r.trajectory.theta
        assert th.min() >= r.theta1 - 1e-9 and th.max() <= r.theta2 + 1e-9, letter
        if r.period_quadrature is not None:
            assert abs(r.period_simulated - r.period_quadrature) <= 1e-9 * r.period_quadrature, letter
            assert th.max() - th.min() >= 0.98 * (r.theta2 - r.theta1), letter
        else:   # precession and vertical rotations: theta stays constant
            assert np.ptp(th) <= 1e-9, letter


def test_gallery_phi_dot_behaviour(gallery):
    pd = {k: r.trajectory.phi_dot for k, r in gallery.items()}
    assert np.all(pd["a"] > 0) or np.all(pd["a"] < 0)            # waves
    assert pd["c"].min() < 0 < pd["c"].max()                     # loops
    b = pd["b"]                                                  # cusps: one sign, zero at theta2
    assert np.all(b >= -1e-7 * np.abs(b).max()) or np.all(b <= 1e-7 * np.abs(b).max())
    assert gallery["b"].at == "theta2" and gallery["b"].phi_dot_at_turning[1] == pytest.approx(0, abs=1e-9)
    assert np.all(np.abs(gallery["f"].trajectory.omega3) < 1e-9)  # D = 0: no spin throughout
    assert np.all(np.abs(gallery["g"].trajectory.e3[:, 1]) < 1e-9)   # planar: the axis stays in the x-z plane


def test_letter_points_need_a_cusp_latitude():
    with pytest.raises(ValueError, match="has no latitude with phi_dot = 0"):
        G.letter_points(DEFAULT_TOP, D0=0.0, lam0=1e-5)
    with pytest.raises(ValueError, match="periods must be positive"):
        G.realise(DEFAULT_TOP, *G.letter_points(DEFAULT_TOP)["a"], periods=0)


def test_well_count_agrees_with_local_minima():
    top = DEFAULT_TOP
    D = np.array([5e-4, -3e-4, 1e-3, 0.0, 4e-4])
    lam = np.array([1.4e-4, 2e-4, -5e-4, 3e-4, 0.0])
    assert list(A.well_count(top, D, lam)) == [len(A.local_minima(top, d, l)) for d, l in zip(D, lam)]
    with pytest.raises(ValueError, match="n must be at least 100"):
        A.well_count(top, D, lam, n=10)


def test_kind_map_matches_classify():
    top = DEFAULT_TOP
    D, lam = np.meshgrid(np.linspace(-4e-4, 4e-4, 9), np.linspace(-2e-4, 2e-4, 7))
    E = 0.006
    codes = A.kind_map(top, D, lam, E)
    E_min, _ = A.minimal_surface(top, D, lam)
    assert np.array_equal(codes == 0, E < E_min)
    ok = E >= E_min
    c = A.classify(top, D[ok], lam[ok], E)
    names = np.array([A.MAP_CODES[k] for k in codes[ok]], dtype=object)
    expect = np.where(c.kind == "loops", "loops at " + c.at.astype(str), c.kind).astype(object)
    assert np.array_equal(names, expect)
    assert {2, 5} <= set(codes[ok].ravel())        # this plane has waves and loops


def test_net_precession_against_adaptive_quadrature():
    top = DEFAULT_TOP
    pts = [(-9.4e-5, 2.24e-5, 0.00563), (1.5e-4, 5e-5, 0.006), (1.2e-4, 5.5e-5, 0.006), (5e-4, 1e-4, 0.0406)]
    D, lam, E = (np.array(x) for x in zip(*pts))
    got = A.net_precession(top, D, lam, E)
    ref = np.array([S.precession_per_period(top, *p)[0] for p in pts])
    assert np.allclose(got, ref, rtol=1e-9, atol=0)
    E_min, _ = A.minimal_surface(top, 5e-4, 1e-4)
    with pytest.raises(ValueError, match="needs E above the minimal surface"):
        A.net_precession(top, 5e-4, 1e-4, E_min)


@pytest.mark.parametrize("phi_dot, theta0", [(4.0, 0.8), (-8.0, 1.5), (6.0, 2.0)])
def test_loops_sit_where_phi_dot_runs_against_the_drift(phi_dot, theta0):
    """Simulated: at the circle named by classify, phi_dot has the sign opposite to the net advance of phi."""
    top = DEFAULT_TOP
    y0 = np.array([theta0, 0.0, 0.0, 0.0, phi_dot, 30.0])
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    c = A.classify(top, D, lam, E)
    assert c.kind[()] == "loops"
    T = S.nutation_period(top, D, lam, E, theta0=theta0)
    traj = simulation.simulate(top, y0, np.linspace(0, T, 2001))
    drift = traj.phi[-1] - traj.phi[0]
    i = np.argmin(traj.theta) if c.at[()] == "theta1" else np.argmax(traj.theta)
    assert traj.phi_dot[i] * drift < 0
    j = np.argmax(traj.theta) if c.at[()] == "theta1" else np.argmin(traj.theta)
    assert traj.phi_dot[j] * drift > 0


def test_motions_through_a_pole():
    """On the theta = 0 line above V(0) the axis passes through the vertical: neither cusp nor loop."""
    top = DEFAULT_TOP
    y0 = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 40.0])        # at the pole, tipping with theta_dot = 3 rad/s
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    c = A.classify(top, D, lam, E)
    assert c.kind[()] == "through a pole" and c.at[()] == "theta1" and c.theta1[()] == 0.0
    traj = simulation.simulate(top, y0, np.linspace(0, 0.5, 2001))
    assert traj.theta.min() < 1e-3 and traj.theta.max() == pytest.approx(c.theta2[()], rel=1e-3)
    assert A.kind_map(top, D, lam, E)[()] == 8
    with pytest.raises(ValueError, match="passes through a pole"):
        A.net_precession(top, D, lam, E)


def test_d2V_dz2_against_high_precision():
    top = DEFAULT_TOP
    for z, D, lam in ((0.3, 3e-4, 0.0), (-0.7, 0.0, 1e-4), (0.9, 2e-4, -5e-5)):
        with mpmath.workdps(40):
            f = lambda zz: _V_mp(top, mpmath.acos(zz), mpmath.mpf(D), mpmath.mpf(lam))  # noqa: E731
            ref = float(mpmath.diff(f, mpmath.mpf(z), 2))
        assert abs(A.d2V_dz2(top, z, D, lam) - ref) <= 1e-8 * abs(ref)
    with pytest.raises(ValueError, match=r"\|z\| < 1 only"):
        A.d2V_dz2(top, 1.0, 1e-4, 0.0)


@settings(max_examples=20, phases=SLOW_PHASES)
@given(data=st.data())
def test_classification_against_simulated_phi_dot(data):
    """Random tops (every admissible top) and states: the simulated phi_dot over one nutation period
    behaves as classified (in the state's own well, theta0), and theta stays in the classified band."""
    top = data.draw(any_tops())
    w0 = np.sqrt(top.g / top.R)
    theta = data.draw(st.floats(0.3, 2.8))
    y0 = np.array([theta, 0.0, 0.0, data.draw(st.floats(-1, 1)) * w0,
                   data.draw(st.floats(-3, 3)) * w0, data.draw(st.floats(-8, 8)) * w0])
    D, lam, E = integrals(top, y0[0], y0[3], y0[4], y0[5])
    c = A.classify(top, D, lam, E, theta0=theta)
    kind = c.kind[()]
    if kind in ("precession", "vertical rotation", "through a pole", "planar"):
        return                     # measure-zero cases, tested separately
    assert c.theta1[()] - 1e-9 <= theta <= c.theta2[()] + 1e-9
    T = S.nutation_period(top, D, lam, E, theta0=theta)
    traj = simulation.simulate(top, y0, np.linspace(0, 1.05 * T, 3001))
    assert traj.theta.min() >= c.theta1[()] - 1e-8 and traj.theta.max() <= c.theta2[()] + 1e-8
    pd = traj.phi_dot
    scale = np.abs(pd).max()
    if kind == "waves":
        assert np.all(pd > 0) or np.all(pd < 0)
    elif kind == "loops":
        # a sign change larger than the simulation's error (~1e-12 relative); next to the cusp
        # surface the reversed part is tiny (1e-7 of the peak was found), and the last bits of
        # the state (numpy's SIMD sin/cos) decide on which side of it a drawn state falls
        assert pd.min() < -1e-9 * scale and pd.max() > 1e-9 * scale
    else:                          # cusps: phi_dot touches 0 but never changes sign
        assert kind == "cusps"
        assert np.all(pd >= -1e-7 * scale) or np.all(pd <= 1e-7 * scale)
        assert np.abs(pd).min() <= 1e-6 * scale


@settings(max_examples=15)
@given(any_tops())
def test_pole_threshold_equals_the_closed_form_of_the_stability_analysis(top):
    """Two independent routes to the inverted spin's threshold: the curvature of V at the pole
    (Richardson, numerically) and the sympy closed form of ttlib.stability (linearisation)."""
    from ttlib import stability
    w_c = abs(A.vertical_rotations(top, -1, A.pole_local_threshold(top, -1)).omega3)
    assert w_c == pytest.approx(stability.vertical_spin_threshold(top, -1), rel=1e-8)
