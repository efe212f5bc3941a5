"""Folds of the minimal surface (ttlib.atlas.folds) and the atlas on folded surfaces.

Independent references: the Taylor series of Q at theta = pi by 40-digit mpmath, V on dense
theta grids (numpy, 20001 points) for the number of wells and the global minimum, the
closed-form derivative of h, and the Euler-angle equations for theta_ddot at a cusp.
"""
import mpmath
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib import DEFAULT_TOP, TippeTop
from ttlib import atlas as A
from ttlib import separation as S
from ttlib.equations import euler_rhs
from ttlib.potential import V_theta, d2V_dz2, dV_dz, g_coeff, h_ratio, vertical_ratio

from conftest import any_tops, tops

#: a top folded at the inverted pole (gamma = 5 > fold_gamma(0.3, 0.4) = 2.12)
POLE_FOLDED = TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=5.0)
#: a top folded by two cusp latitudes (alpha = 2 > 1 + k = 1.3), gamma below fold_gamma
CUSP_FOLDED = TippeTop.from_ratios(m=0.02, R=0.02, alpha=2.0, beta=1 / 0.3, gamma=1.0)
DENSE = np.linspace(1e-4, np.pi - 1e-4, 20001)


def _dense_minima(top, D, lam):
    """Interior local minima (theta, V) of V on the dense grid, and V at theta = pi."""
    v = V_theta(top, DENSE, D, lam)
    i = np.flatnonzero((v[1:-1] < v[:-2]) & (v[1:-1] < v[2:])) + 1
    return DENSE[i], v[i]


def _Q_line_mp(al, k, ga, t):
    al, k, ga = (mpmath.mpf(x) for x in (al, k, ga))
    z = t - 1
    Am, s2 = al - z, t * (2 - t)
    d = ga + (Am**2 + ga * s2) / k
    r = -mpmath.sqrt(ga + (al + 1) ** 2 / k) / (al + 1)
    N = 1 + r * Am / mpmath.sqrt(d)
    I1, I3 = ga * k, k
    return ((Am**2 + I1) * N**2 / (I1**2 * s2) + 2 * Am * r * N / (I1 * I3 * mpmath.sqrt(d))
            + (s2 + I3) * r**2 / (I3**2 * d)) / 2


@pytest.mark.parametrize("p", [(0.3, 0.4, 0.94), (0.3, 0.4, 5.0), (2.0, 0.3, 1.0), (0.05, 2.0, 60.0), (4.0, 0.05, 0.6)])
def test_pole_series_against_40_digit_taylor(p):
    with mpmath.workdps(40):
        ref = mpmath.taylor(lambda t: _Q_line_mp(*p, t), mpmath.mpf("1e-30"), 3)
    w = A.pole_series(*p, order=4)
    for j in range(3):
        assert float(w[j]) == pytest.approx(float(ref[j]), rel=1e-9, abs=1e-12 * float(ref[0]))
    al, k, ga = p
    assert float(w[0]) == pytest.approx(1 / (2 * k * (1 + al) ** 2), rel=1e-13)
    assert float(w[1]) == pytest.approx((k + 1 + al) ** 2 / (4 * k**2 * (1 + al) ** 2 * (ga * k + (1 + al) ** 2)),
                                        rel=1e-11)


@settings(max_examples=15)
@given(any_tops())
def test_pole_series_against_the_atlas_curvature_and_d2V_dz2(top):
    """w1 / (m R^2) is the lambda^2 coefficient K of V'' at the pole (t = theta'^2/2 + ...), and
    d2V/dz2 on the line next to the pole is lambda^2 (2 w2 + 6 w3 t) / (m R^2) + O(t^2)."""
    k = 1 / top.beta
    w = A.pole_series(top.alpha, k, top.gamma, order=4)
    mR2 = top.m * top.R**2
    assert A.pole_coefficient(top, -1) == pytest.approx(w[1] / mR2, rel=1e-7)
    t, lam = 1e-3, 1.0
    D = vertical_ratio(top, -1) * lam
    ref = (2 * w[2] + 6 * w[3] * t) / mR2
    assert d2V_dz2(top, -1 + t, D, lam) == pytest.approx(ref, rel=1e-4, abs=1e-4 * w[1] / mR2)
    assert w[1] > 0


def test_fold_gamma_is_the_sign_change_of_w2():
    al, k = np.meshgrid(np.geomspace(0.02, 5, 9), np.geomspace(0.02, 5, 9))
    fg = A.fold_gamma(al, k)
    assert fg.shape == al.shape
    fin = np.isfinite(fg) & (fg > 0.5)
    w_at = A.pole_series(al[fin], k[fin], fg[fin])[2]
    assert np.all(np.abs(w_at) <= 1e-10 * A.pole_series(al[fin], k[fin], fg[fin])[1])
    assert np.all(A.pole_series(al[fin], k[fin], 0.98 * fg[fin])[2] > 0)
    assert np.all(A.pole_series(al[fin], k[fin], 1.02 * fg[fin])[2] < 0)
    # monotone: one sign change in gamma on [1/2, 200] (the scanned claim of fold_gamma)
    g = np.geomspace(0.5, 200, 300)
    for a, kk in [(0.05, 0.1), (0.3, 0.4), (0.95, 0.7), (3.0, 1.0), (0.1, 3.0)]:
        s = np.sign(A.pole_series(a, kk, g)[2])
        assert np.count_nonzero(np.diff(s)) <= 1


def test_fold_gamma_errors():
    with pytest.raises(ValueError, match="alpha must be positive"):
        A.fold_gamma(-0.1, 0.4)
    with pytest.raises(ValueError, match="k = I3/\\(m R\\^2\\) must be positive"):
        A.fold_gamma(0.3, 0.0)
    with pytest.raises(ValueError, match="alpha must be finite"):
        A.fold_gamma(np.nan, 0.4)
    with pytest.raises(ValueError, match="gamma = I1/I3 must be at least 1/2"):
        A.pole_series(0.3, 0.4, 0.4)
    with pytest.raises(ValueError, match="order must be between 1 and 8"):
        A.pole_series(0.3, 0.4, 1.0, order=9)
    with pytest.raises(ValueError, match="lam_c must be positive and finite"):
        A.maxwell_threshold(DEFAULT_TOP, -1, np.inf)


def test_tippe_tops_that_invert_do_not_fold():
    """For alpha < 1 the pole fold needs gamma > 1 + alpha (grid 0.02 <= alpha <= 0.99, 0.01 <= k <= 5)
    and the cusp fold alpha > 1 + k is impossible; the default top's margin."""
    al, k = np.meshgrid(np.linspace(0.02, 0.99, 30), np.geomspace(0.01, 5, 30))
    assert np.all(A.fold_gamma(al, k) > 1 + al)
    assert not A.is_folded(DEFAULT_TOP)
    assert A.fold_gamma(0.3, 0.4) - DEFAULT_TOP.gamma > 1.1
    # beyond alpha = 1 a top in the inverting band 1 - alpha < gamma < 1 + alpha can fold
    assert A.is_folded(CUSP_FOLDED) and 1 - CUSP_FOLDED.alpha < CUSP_FOLDED.gamma < 1 + CUSP_FOLDED.alpha


def test_h_turning_point_against_the_derivative_of_h():
    top = CUSP_FOLDED
    zs = float(A.h_turning_point(top.alpha, 1 / top.beta))
    assert zs == pytest.approx((1 + 1 / top.beta) / top.alpha, rel=1e-15)
    z = np.linspace(-0.999, 0.999, 2001)
    dh = np.gradient(h_ratio(top, z), z)
    assert np.all(dh[z < zs - 0.01] < 0) and np.all(dh[z > zs + 0.01] > 0)
    assert np.all(np.gradient(h_ratio(DEFAULT_TOP, z), z) < 0)
    assert np.isnan(A.h_turning_point(0.3, 0.4))
    with pytest.raises(ValueError, match="alpha must be positive"):
        A.h_turning_point(0.0, 0.4)


def test_pole_fold_two_wells_on_a_dense_grid():
    top = POLE_FOLDED
    lc, lM = A.pole_local_threshold(top, -1), A.pole_threshold(top, -1)
    assert lM > 1.05 * lc
    r = vertical_ratio(top, -1)
    lam = 1.05 * lc
    D = r * lam * (1 + 1e-3)              # a hair off the line: V -> inf at the pole, two interior wells
    th, v = _dense_minima(top, D, lam)
    assert th.size == 2
    mins = A.local_minima(top, D, lam)
    assert len(mins) == 2
    for (E, t), t_ref, v_ref in zip(mins, th, v):
        assert t == pytest.approx(t_ref, abs=2e-4) and E == pytest.approx(v_ref, rel=1e-9)
    assert int(A.well_count(top, D, lam)) == 2


def test_pole_threshold_is_the_maxwell_point():
    top = POLE_FOLDED
    lM = A.pole_threshold(top, -1)
    r = vertical_ratio(top, -1)
    for f, on in ((1 - 1e-4, False), (1 + 1e-4, True)):
        lam = f * lM
        V_pi = float(V_theta(top, np.pi, r * lam, lam))
        _, v = _dense_minima(top, r * lam, lam)
        assert (V_pi <= v.min()) == on
        assert bool(A.vertical_rotations(top, -1, lam).on_surface) == on
    cur = A.special_curves(top, 2 * abs(r) * lM, 2 * lM, n=41)
    assert np.all(np.abs(cur["theta = pi"].lam) >= lM * (1 - 1e-9))
    # unfolded tops: the local threshold
    assert A.pole_threshold(DEFAULT_TOP, -1) == A.pole_local_threshold(DEFAULT_TOP, -1)


def test_cusp_fold_two_wells_and_two_cusp_latitudes():
    top = CUSP_FOLDED
    zs = float(A.h_turning_point(top.alpha, 1 / top.beta))
    target = 0.5 * (float(h_ratio(top, zs)) + min(float(h_ratio(top, 1.0)), float(h_ratio(top, -1.0))))
    D = 1e-3
    lam = -target * D
    cs = A.cusp_surface(top, D, lam)
    assert np.isfinite(cs.thetas).sum() == 2
    for th in cs.thetas:
        assert lam + h_ratio(top, np.cos(th)) * D == pytest.approx(0, abs=1e-13 * D)
    # fast spin on that ray: V ~ lam^2 Q, and Q has two wells
    s = 1e3
    th, _ = _dense_minima(top, s * D, s * lam)
    assert th.size == 2
    assert len(A.local_minima(top, s * D, s * lam)) == 2


@settings(max_examples=20)
@given(top=any_tops(), target=st.floats(0, 1), size=st.floats(0.02, 30))
def test_cusp_proposition_on_every_top(top, target, size):
    """At phi_dot = theta_dot = 0: theta_ddot = -mgR alpha sin(theta) / (2 g(cos theta)) < 0 (the Euler
    equations), equivalently dV/dtheta = mgR alpha sin(theta) at every cusp latitude: cusps at theta2."""
    h1, h2 = float(h_ratio(top, 1.0)), float(h_ratio(top, -1.0))
    zs = A.h_turning_point(top.alpha, 1 / top.beta)
    hmin = float(h_ratio(top, zs)) if np.isfinite(zs) else min(h1, h2)
    s = np.sqrt(top.I3 * top.mgR) * size
    D = s
    lam = -(hmin + target * (max(h1, h2) - hmin)) * D
    cs = A.cusp_surface(top, D, lam)
    assert cs.exists
    for th in cs.thetas[np.isfinite(cs.thetas)]:
        if not 1e-3 < th < np.pi - 1e-3:
            continue
        assert A.dV_dtheta(top, th, D, lam) == pytest.approx(top.mgR * top.alpha * np.sin(th), rel=1e-7)
        w3 = D / (top.I3 * np.sqrt(top.gamma + top.beta * (top.alpha - np.cos(th)) ** 2
                                   + top.beta * top.gamma * np.sin(th) ** 2))
        thdd = euler_rhs(top, 0.0, [th, 0.0, 0.0, 0.0, 0.0, w3])[3]
        assert thdd == pytest.approx(-A.dV_dtheta(top, th, D, lam) / (2 * float(g_coeff(top, np.cos(th)))), rel=1e-7)
        assert thdd < 0


def test_classify_picks_the_well():
    top = POLE_FOLDED
    lc = A.pole_local_threshold(top, -1)
    lam = 1.05 * lc
    D = vertical_ratio(top, -1) * lam * (1 + 1e-3)
    (E1, t1), (E2, t2) = A.local_minima(top, D, lam)
    between = np.linspace(t1, t2, 20001)
    vb = V_theta(top, between, D, lam)
    barrier, at_barrier = vb.max(), between[np.argmax(vb)]
    E = max(E1, E2) + 0.5 * (barrier - max(E1, E2))
    lower, upper = sorted([(E1, t1), (E2, t2)])
    c_glob = A.classify(top, D, lam, E)
    c_other = A.classify(top, D, lam, E, theta0=upper[1])
    assert c_glob.theta1 < lower[1] < c_glob.theta2
    assert c_other.theta1 < upper[1] < c_other.theta2
    assert c_other.theta1 > c_glob.theta2 or c_other.theta2 < c_glob.theta1
    # the same bands as turning_points with the same theta0
    t1, t2 = S.turning_points(top, D, lam, E, theta0=upper[1])
    assert (c_other.theta1, c_other.theta2) == pytest.approx((t1, t2), rel=1e-12)
    assert A.classify(top, D, lam, upper[0], theta0=upper[1]).kind == "precession"
    with pytest.raises(ValueError, match="not in an allowed band"):
        A.classify(top, D, lam, E, theta0=at_barrier)


@settings(max_examples=8)
@given(tops())
def test_the_tippe_top_box_is_unfolded(top):
    """The box of tops() lies inside the unfolded region (so the properties restricted to it may assume one well)."""
    assert not A.is_folded(top)


def test_kinetic_forms_against_the_complex_step_derivatives_of_V():
    """Q_z = c1 N^2 + c2 N D (no D^2 term) and its z-derivatives, against potential.dV_dz (complex step)
    and d2V_dz2 (differences of it), on several tops, rays and latitudes."""
    z = np.array([-0.97, -0.4, 0.05, 0.6, 0.95])
    for top in (DEFAULT_TOP, POLE_FOLDED, CUSP_FOLDED, TippeTop.from_ratios(m=0.1, R=0.05, alpha=4.0, beta=0.2, gamma=30.0)):
        k, mR2 = 1 / top.beta, top.m * top.R**2
        F = A.kinetic_forms(top.alpha, k, top.gamma, z) / mR2
        assert np.all(F[0, 2] == 0)
        for D, lam in ((1e-4, 3e-4), (-2e-4, 1e-4), (1e-4, 0.0)):
            N = lam + h_ratio(top, z) * D
            forms = [F[j, 0] * N**2 + F[j, 1] * N * D + F[j, 2] * D**2 for j in range(3)]
            assert forms[0] == pytest.approx(dV_dz(top, z, D, lam) + top.alpha * top.mgR, rel=1e-10)
            assert forms[1] == pytest.approx(d2V_dz2(top, z, D, lam), rel=1e-6)
            h = 1e-4 * (1 - np.abs(z))
            d3 = (d2V_dz2(top, z + h, D, lam) - d2V_dz2(top, z - h, D, lam)) / (2 * h)
            assert forms[2] == pytest.approx(d3, rel=1e-3, abs=1e-6 * np.abs(forms[1]).max())
    with pytest.raises(ValueError, match=r"z must lie in \(-1, 1\)"):
        A.kinetic_forms(0.3, 0.4, 0.94, 1.0)


def test_pole_series_closed_form_against_the_cauchy_integral():
    """The sympy w0, w1, w2 against pole_series (Cauchy's integral, itself checked against 40-digit mpmath)
    on a log grid of tops; fold_gamma is the root of the closed form and of the Cauchy w2."""
    import sympy as sp
    w = A.pole_series_closed_form()
    a, k, g = sp.symbols("alpha k gamma", positive=True)
    f = sp.lambdify((a, k, g), list(w), "numpy")
    al, kk, ga = (x.ravel() for x in np.meshgrid(np.geomspace(0.02, 5, 7), np.geomspace(0.01, 10, 7),
                                                   np.geomspace(0.5, 50, 7)))
    ref = A.pole_series(al, kk, ga)
    for j in range(3):
        got = np.asarray(f(al, kk, ga)[j]) * np.ones_like(al)
        assert np.all(np.abs(got - ref[j]) <= 1e-8 * np.abs(ref[j]) + 1e-11 * ref[0])
    fg = A.fold_gamma(al, kk)
    fin = np.isfinite(fg) & (fg > 0.5)
    assert np.all(np.abs(f(al[fin], kk[fin], fg[fin])[2]) <= 1e-12 * ref[1][fin])
    assert np.all(A.pole_series(al[fin], kk[fin], fg[fin])[2] <= 1e-10 * ref[1][fin])


@settings(max_examples=60)
@given(alpha=st.floats(np.log(0.02), np.log(5.0)), k=st.floats(np.log(0.01), np.log(10.0)),
       gamma=st.floats(np.log(0.5), np.log(50.0)))
def test_fold_scan_agrees_with_is_folded(alpha, k, gamma):
    """The two-well criterion scanned in z (exact in the direction of (D, lambda)) against the two
    proved mechanisms, log-uniform over 0.02 <= alpha <= 5, 0.01 <= k <= 10, 1/2 <= gamma <= 50."""
    alpha, k, gamma = np.exp([alpha, k, gamma])
    top = TippeTop.from_ratios(m=0.02, R=0.02, alpha=alpha, beta=1 / k, gamma=gamma)
    assert A.fold_scan(alpha, k, gamma) == A.is_folded(top)


def test_fold_scan_at_the_boundaries():
    """Both boundaries are sharp for the scan: 1e-4 on either side of fold_gamma and of alpha = 1 + k."""
    for al, k in ((0.3, 0.4), (0.05, 0.1), (0.9, 2.0), (2.5, 1.0)):
        fg = float(A.fold_gamma(al, k))
        if np.isfinite(fg) and fg > 0.5 and not al > 1 + k:
            assert not A.fold_scan(al, k, fg * (1 - 1e-4)) and A.fold_scan(al, k, fg * (1 + 1e-4))
    for k in (0.05, 0.3, 1.0):
        g = 0.6 if float(A.fold_gamma(1 + k, k)) > 0.6 else None
        assert g is not None
        assert not A.fold_scan((1 + k) * (1 - 1e-4), k, g) and A.fold_scan((1 + k) * (1 + 1e-4), k, g)


def test_fold_gamma_against_the_band():
    """fold_gamma - (1 + alpha) = (1 + alpha)((1 + k)^2 - alpha^2) / e: below the band's top iff alpha > 1 + k."""
    al, k = (x.ravel() for x in np.meshgrid(np.geomspace(0.02, 8, 60), np.geomspace(0.005, 20, 60)))
    fg = A.fold_gamma(al, k)
    e = (1 + al) * (2 + k) - k**2
    ok = (e > 0) & (fg > 0.5)
    gap = (1 + al[ok]) * ((1 + k[ok]) ** 2 - al[ok] ** 2) / e[ok]
    assert np.all(np.abs(fg[ok] - (1 + al[ok]) - gap) <= 1e-10 * (1 + np.abs(gap)))
    assert np.all((fg < 1 + al) == (al > 1 + k))


#: the dense grids of the brute-force count of wells (theta, geometric towards both poles)
BF_THETA = np.unique(np.concatenate([np.geomspace(1e-5, 0.05, 40), np.linspace(0.05, np.pi - 0.05, 1200),
                                     np.pi - np.geomspace(1e-5, 0.05, 40)]))


def _brute_force_wells(top):
    """The most local minima of V over theta on BF_THETA, over 280 rays (D, lambda) (180 uniform, 100
    clustered around both vertical-rotation lines) and 70 spins per ray (geometric over 7 decades)."""
    psi = [np.linspace(0, np.pi, 180, endpoint=False)]
    for pole in (1, -1):
        p0 = np.arctan2(vertical_ratio(top, pole), 1.0)
        dp = np.geomspace(1e-6, 0.05, 25)
        psi += [p0 + dp, p0 - dp]
    psi = np.concatenate(psi) % np.pi
    lam, D = np.cos(psi)[:, None], np.sin(psi)[:, None]
    U = top.mgR * (1 - top.alpha * np.cos(BF_THETA))
    T = V_theta(top, BF_THETA[None, :], D, lam) - U
    mid = (BF_THETA > 0.3) & (BF_THETA < np.pi - 0.3)
    scale = top.mgR / np.abs(T[:, mid]).max(axis=1, keepdims=True)
    most = 0
    for f in np.geomspace(1e-2, 1e5, 70):
        v = U + f * scale * T
        most = max(most, int(((v[:, 1:-1] < v[:, :-2]) & (v[:, 1:-1] < v[:, 2:])).sum(axis=1).max()))
    return most


@pytest.mark.parametrize("p", [(0.07, 0.07, 3.2), (0.54, 0.03, 1.36), (2.5, 0.1, 2.2),
                               (1.9, 0.5, 1.5), (1.25, 1.6, 0.57), (3.0, 5.0, 5.0)])
def test_is_folded_against_a_brute_force_count_of_wells(p):
    """An independent count of the wells of V (potential.V_theta on dense grids of theta, rays and spins)
    against is_folded, on tops of 0.05 <= alpha <= 3, 0.03 <= k <= 5, 1/2 <= gamma <= 5 that are not
    next to a boundary (gamma / fold_gamma outside (0.9, 1.4), alpha / (1 + k) outside (0.9, 1.1): a
    grid cannot see the thin folds there)."""
    al, k, ga = p
    top = TippeTop.from_ratios(m=1.0, R=1.0, alpha=al, beta=1 / k, gamma=ga, g=1.0)
    r = ga / float(A.fold_gamma(al, k))
    assert not 0.9 < r < 1.4 and not 0.9 < al / (1 + k) < 1.1
    assert (_brute_force_wells(top) >= 2) == A.is_folded(top)
