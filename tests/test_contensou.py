"""The Coulomb-Contensou law of ttlib.sliding: the closed form of the patch integrals (complete elliptic
integrals) against their quadrature, against the hypergeometric series and the limits, the regularised factors,
Jellett's lambda changed by the drilling torque exactly as d(lambda)/dt = T (1 - alpha cos theta), the energy
balance with the power of force and torque, the limits a_c -> 0 (Coulomb) and rolling, and every refused
argument."""
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from scipy.integrate import cumulative_simpson
from scipy.special import hyp2f1

from ttlib import DEFAULT_TOP, inversion_map, simulation, sliding
from ttlib.kinematics import body_axis_1, euler_to_vector

from conftest import SLOW_PHASES, euler_states, tops

LAW = "coulomb-contensou"
Y0 = [0.4, 0, 0, 1.0, 2.0, 120.0]


def test_patch_integrals_limits_by_expansion():
    """The exact integrals have the limits derived by expanding the integrand: f ~ x, tau -> 2/3 - x^2/2 for
    x = v/|w| -> 0; f -> 1 - 1/(8 x^2), tau ~ 1/(4 x) for x -> infinity (Leine & Glocker 2003, eq. (3))."""
    for x in (1e-3, 1e-2):
        f, tau = sliding.contensou_patch_integrals(x, 1.0)
        assert f == pytest.approx(x, rel=1e-3) and tau == pytest.approx(2 / 3 - x**2 / 2, rel=1e-6)
    for x in (1e2, 1e3):
        f, tau = sliding.contensou_patch_integrals(x, 1.0)
        assert f == pytest.approx(1 - 1 / (8 * x**2), rel=1e-7) and tau == pytest.approx(1 / (4 * x), rel=1e-3)
    # homogeneous of degree 0 and odd in w (the torque), even in w (the force)
    f1, t1 = sliding.contensou_patch_integrals(0.3, 0.7)
    f2, t2 = sliding.contensou_patch_integrals(3.0, -7.0)
    assert f2 == pytest.approx(f1, rel=1e-8) and t2 == pytest.approx(-t1, rel=1e-8)


#: ratios x = v/|w| where the closed form changes branch or formula: x = 1 (inside/outside the patch, where
#: the kernel has a kink) and m = x^2 or 1/x^2 = 0.05 (Taylor series / elliptic integrals)
EDGES = [1.0, 1 - 1e-9, 1 + 1e-9, 1 - 1e-3, 1 + 1e-3, np.sqrt(0.05) * (1 - 1e-9), np.sqrt(0.05) * (1 + 1e-9),
         np.sqrt(20.0) * (1 - 1e-9), np.sqrt(20.0) * (1 + 1e-9), 1e-4, 1e4]


def _assert_matches_quadrature(x, w):
    f, tau = sliding.contensou_closed_form(x * abs(w), w)
    qf, qtau = sliding.contensou_patch_integrals(x * abs(w), w)
    # 2e-10 relative: the quadrature's own error (it is 1e-15 against 20-digit quadrature in mpmath)
    # (the quadrature gives the torque signed, odd in w; the closed form its magnitude)
    assert f == pytest.approx(qf, rel=2e-10, abs=1e-15) and tau == pytest.approx(np.sign(w) * qtau, rel=2e-10)


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@settings(max_examples=20, phases=SLOW_PHASES)
@given(log_x=st.floats(-4.0, 4.0), w=st.sampled_from([1.0, -3.0, 2e-3]))
def test_closed_form_matches_quadrature(log_x, w):
    """The closed form in elliptic integrals equals the 2-D quadrature of Coulomb's law over the patch to 2e-10,
    on 1e-4 <= x = v/|w| <= 1e4 (hypothesis-drawn, log-uniform) ..."""
    _assert_matches_quadrature(10.0**log_x, w)


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("x", EDGES)
def test_closed_form_matches_quadrature_at_the_edges(x):
    """... and at both sides of every change of branch (x = 1, the Taylor series' threshold) and at the ends."""
    _assert_matches_quadrature(x, 1.0)


@pytest.mark.parametrize("x", np.geomspace(1.0, np.sqrt(20.0) * (1 - 1e-9), 9).tolist()
                         + [x for x in EDGES if 0.05 <= min(x, 1 / x) ** 2])
def test_closed_form_is_hypergeometric(x):
    """For x >= 1 the integrals are f = 2F1(-1/2, 1/2; 2; 1/x^2) and tau = 2F1(1/2, 1/2; 3; 1/x^2) / (4 x), and
    for x <= 1 f = x 2F1(-1/2, 1/2; 2; x^2) (scipy's hyp2f1, an independent evaluation; 1e-13).  Checked where
    the law uses the elliptic closed forms, min(x, 1/x)^2 >= 0.05; below, the law is hyp2f1 itself and the
    quadrature tests are its check."""
    f, tau = sliding.contensou_closed_form(x, 1.0)
    if x >= 1.0:
        assert f == pytest.approx(hyp2f1(-0.5, 0.5, 2.0, 1 / x**2), rel=1e-13)
        assert tau == pytest.approx(hyp2f1(0.5, 0.5, 3.0, 1 / x**2) / (4 * x), rel=1e-13)
    else:
        assert f == pytest.approx(x * hyp2f1(-0.5, 0.5, 2.0, x**2), rel=1e-13)


def test_closed_form_limits_and_continuity():
    """f = x - x^3/8, tau = 2/3 - x^2/2 as x -> 0; f = 1 - 1/(8 x^2), tau = 1/(4 x) + 1/(48 x^3) as x -> infinity
    (each to within the next order); at x = 1, f = 8/(3 pi) and tau = 8/(9 pi), with the slopes f' = 4/(3 pi) =
    -tau' from both sides (with Phi = pi times the integral of |rho - P| over the patch, f = Phi'/pi, so
    f'(1) = (Laplacian of Phi - Phi')/pi = (4 - 8/3)/pi, 4 being the 1/r potential of the unit disc at its rim),
    and tau' = -x f' everywhere (tau = (Phi - x Phi')/pi)."""
    for x in (1e-4, 1e-3):
        f, tau = sliding.contensou_closed_form(x, 1.0)
        assert abs(f - (x - x**3 / 8)) < x**5 + 1e-15 * f and abs(tau - (2 / 3 - x**2 / 2)) < x**4 + 1e-15
    for x in (1e3, 1e4):
        f, tau = sliding.contensou_closed_form(x, 1.0)
        assert abs(f - (1 - 1 / (8 * x**2))) < 1 / x**4 + 1e-15
        assert abs(tau - (1 / (4 * x) + 1 / (48 * x**3))) < 1 / x**5 + 1e-15 * tau
    f1, t1 = sliding.contensou_closed_form(1.0, 1.0)
    assert f1 == pytest.approx(8 / (3 * np.pi), rel=1e-15) and t1 == pytest.approx(8 / (9 * np.pi), rel=1e-15)
    d = 1e-6
    (fm, tm), (fp, tp) = sliding.contensou_closed_form(1 - d, 1.0), sliding.contensou_closed_form(1 + d, 1.0)
    for slope_f, slope_t in (((f1 - fm) / d, (t1 - tm) / d), ((fp - f1) / d, (tp - t1) / d)):
        assert slope_f == pytest.approx(4 / (3 * np.pi), rel=1e-4) and slope_t == pytest.approx(-slope_f, rel=1e-4)
    for x in (1e-2, 0.3, 0.9, 1.1, 3.0, 1e2):   # central differences, step 1e-5 x
        h = 1e-5 * x
        (fa, ta), (fb, tb) = sliding.contensou_closed_form(x - h, 1.0), sliding.contensou_closed_form(x + h, 1.0)
        assert (tb - ta) == pytest.approx(-x * (fb - fa), rel=1e-6)
    # an array gives what the floats give, element by element
    x = np.array(EDGES)
    fa, ta = sliding.contensou_closed_form(x, 1.0)
    assert np.array_equal(fa, [sliding.contensou_closed_form(v, 1.0)[0] for v in x])
    assert np.array_equal(ta, [sliding.contensou_closed_form(v, 1.0)[1] for v in x])


@given(speed=st.floats(0.0, 10.0), w=st.floats(-10.0, 10.0), eps=st.floats(1e-8, 1e-1))
def test_factors_are_the_regularised_exact_law(speed, w, eps):
    """k = f(s/W)/s and t = -(w/W_e) tau(s/W_e) with the closed form, s = sqrt(v^2 + eps^2), W_e = sqrt(w^2 +
    eps^2), W = W_e - eps; the force is below mu g_n, the torque below 2/3 mu g_n a_c against the spin, and
    at w = 0 the factor is Coulomb's 1/s exactly."""
    k, t = sliding.contensou_factors(speed**2, w, eps)
    s, we = (speed**2 + eps**2) ** 0.5, (w**2 + eps**2) ** 0.5
    assert isinstance(k, float) and isinstance(t, float) and k > 0 and k * speed <= 1.0 + 1e-15
    assert abs(t) <= 2 / 3 * (1 + 1e-15) and (t == 0.0 or np.sign(t) == -np.sign(w))
    if we - eps > 0.0:
        f, _ = sliding.contensou_closed_form(s, we - eps)
        assert k == pytest.approx(f / s, rel=1e-13)
    else:
        assert k == pytest.approx(1 / s, rel=1e-15)
    _, tau = sliding.contensou_closed_form(s, we)
    assert t == pytest.approx(-w / we * tau, rel=1e-13, abs=1e-300)
    k0, t0 = sliding.contensou_factors(speed**2, 0.0, eps)
    assert k0 == pytest.approx(1 / s, rel=1e-15) and t0 == 0.0


def test_factors_near_the_sticking_point():
    """At v = w = 0 (the set-valued point) the regularised factors are finite: k = 1/eps (the viscous law
    mu g_n v_A / eps), t = 0; for |w| << eps at v = 0 the torque is linear in w, t = -(w/eps) tau(1) with
    tau(1) = 8/(9 pi) (s = W_eps = eps); a spin |w| >> eps feels the exact pure-spin torque 2/3."""
    eps = 1e-3
    k, t = sliding.contensou_factors(0.0, 0.0, eps)
    assert k == 1 / eps and t == 0.0
    for w in (1e-9, -1e-9):
        assert sliding.contensou_factors(0.0, w, eps)[1] == pytest.approx(-w / eps * 8 / (9 * np.pi), rel=1e-6)
    assert sliding.contensou_factors(0.0, 1.0, 1e-9)[1] == pytest.approx(-2 / 3, rel=1e-12)


def test_first_order_slopes_symbolically():
    """Expanding Coulomb's law on the patch (radius 1, uniform pressure 1/pi): for v << w the element at
    (r, phi) slides along e_phi, and v changes its direction by (v . e_r) e_r / (w r), so f ~ x with slope
    (1/pi) int int cos^2(phi) dr dphi = 1; for w << v the element's velocity turns by w x_1 / v, so
    tau ~ (1/pi) int int x_1^2 r dr dphi / x = 1/(4 x).  (These two slopes fix the first-order Pade approximant
    of Zhuravlev 1998 and Kireenkov 2008, f = x/(1 + x), tau = (2/3)/(1 + 8x/3).)  The quadrature and the closed
    form have them."""
    import sympy as sp
    r, phi = sp.symbols("r phi", positive=True)
    slope_f = sp.integrate(sp.integrate(sp.cos(phi) ** 2 / r * r, (phi, 0, 2 * sp.pi)), (r, 0, 1)) / sp.pi
    slope_t = sp.integrate(sp.integrate((r * sp.cos(phi)) ** 2 * r, (phi, 0, 2 * sp.pi)), (r, 0, 1)) / sp.pi
    assert slope_f == 1 and slope_t == sp.Rational(1, 4)
    for x in (1e-3, 1e3):
        for f, tau in (sliding.contensou_patch_integrals(x, 1.0), sliding.contensou_closed_form(x, 1.0)):
            assert (f / x if x < 1 else tau * 4 * x) == pytest.approx(1.0, rel=1e-3)


def test_zero_patch_radius_is_the_coulomb_law():
    top, t = DEFAULT_TOP, np.linspace(0, 0.3, 31)
    a = sliding.simulate_sliding(top, Y0, t, 0.1, "coulomb", v0=[0.0, 0.0])
    b = sliding.simulate_sliding(top, Y0, t, 0.1, LAW, patch_radius=0.0, v0=[0.0, 0.0])
    # the same law (k = 2s / 2s^2 = 1/s), up to rounding
    assert np.allclose(b.theta, a.theta, rtol=1e-9, atol=0) and np.allclose(b.E, a.E, rtol=1e-9, atol=0)
    assert np.all(b.drilling_torque == 0.0) and b.patch_radius == 0.0


def test_small_patch_converges_to_coulomb():
    """theta(t) approaches the Coulomb motion as a_c -> 0 (at least 3x closer per 10x smaller patch)."""
    top, t = DEFAULT_TOP, np.linspace(0, 0.3, 301)
    ref = sliding.simulate_sliding(top, Y0, t, 0.1, "coulomb", v0=[0.0, 0.0], rtol=1e-11, atol=1e-12).theta
    errs = [np.abs(sliding.simulate_sliding(top, Y0, t, 0.1, LAW, patch_radius=a, v0=[0.0, 0.0], rtol=1e-11,
                                            atol=1e-12).theta - ref).max() for a in (1e-3, 1e-4)]
    assert errs[1] < errs[0] / 3 and errs[0] > 0


@settings(max_examples=6, phases=SLOW_PHASES)
@given(data=st.data())
def test_lambda_follows_the_drilling_torque_and_energy_never_increases(data):
    """d(lambda)/dt = T (1 - alpha cos theta): lambda(t) - lambda(0) equals the Simpson integral of the right
    side (to 1e-4 of the change, Simpson's error); E never increases; the friction power of force and torque is
    <= 0; |F_f| <= mu g_n and |T| <= 2/3 mu g_n a_c.  Random tops, states, mu in [0.05, 0.5], a_c in
    [0.005, 0.1] R."""
    top = data.draw(tops())
    y0 = data.draw(euler_states(top))
    mu = data.draw(st.floats(0.05, 0.5))
    a_c = data.draw(st.floats(0.005, 0.1)) * top.R
    w0 = np.sqrt(top.g / top.R)
    t = np.linspace(0, 2 * 2 * np.pi / w0, 2001)
    try:
        traj = sliding.simulate_sliding(top, y0, t, mu, LAW, patch_radius=a_c, v0=[0.0, 0.0],
                                        eps=1e-2 * np.sqrt(top.g * top.R), rtol=1e-11, atol=1e-13)
    except ValueError as err:
        assert "would leave the plane" in str(err) or "friction is too strong" in str(err)
        assume(False)
    assume(traj.t.size >= 101)
    rate = traj.drilling_torque * (1 - top.alpha * np.cos(traj.theta))
    change = cumulative_simpson(rate, x=traj.t, initial=0.0)
    # to 1e-4 of the change (the error of Simpson's rule on 2001 samples; a wrong law would miss by O(1))
    # plus the integration's error floor on the scale of the angular momentum (lambda itself may be ~0)
    scale_L = max(abs(traj.lam[0]), top.I3 * np.abs(traj.omega).max(), top.I3 * w0)
    tol = 1e-4 * np.abs(change).max() + 1e-12 * scale_L
    assert np.abs(traj.lam - traj.lam[0] - change).max() <= tol
    assert np.diff(traj.E).max() <= 1e-11 * traj.E[0]
    power = np.sum(traj.force * traj.sliding_velocity, axis=1) + traj.drilling_torque * traj.omega[:, 2]
    assert np.all(power <= 1e-15 * traj.E[0] * w0)
    assert np.all(np.hypot(*traj.tangential_force.T) <= mu * traj.normal_force * (1 + 1e-12))
    assert np.all(np.abs(traj.drilling_torque) <= 2 / 3 * mu * a_c * traj.normal_force * (1 + 1e-12))


def test_energy_balance_with_force_and_torque():
    """E(t) - E(0) is the integral of F . v_A + T omega_z (Simpson, 20001 samples over 0.5 s), to 1e-6 of the
    energy lost; the torque's share of the loss is not negligible (> 1 %)."""
    top = DEFAULT_TOP
    t = np.linspace(0, 0.5, 20001)
    traj = sliding.simulate_sliding(top, Y0, t, 0.1, LAW, patch_radius=2e-3, v0=[0.0, 0.0])
    assert traj.t.size == t.size
    p_force = np.sum(traj.force * traj.sliding_velocity, axis=1)
    p_torque = traj.drilling_torque * traj.omega[:, 2]
    work = cumulative_simpson(p_force + p_torque, x=t, initial=0.0)
    lost = traj.E[0] - traj.E[-1]
    assert lost > 1e-3 * traj.E[0]
    assert np.abs(traj.E - traj.E[0] - work).max() < 1e-6 * lost
    assert -cumulative_simpson(p_torque, x=t)[-1] > 0.01 * lost


def test_started_rolling_with_strong_friction_keeps_rolling():
    """With mu = 1 and a patch of 0.01 mm the Contensou top started rolling stays close to the rolling top for
    0.1 s (theta within 1e-3 rad; the drilling torque of a 0.1 mm patch already moves it by 4e-3 rad), and its
    sliding stays below 1e-3 m/s."""
    top = DEFAULT_TOP
    y0 = [0.8, 0.0, 0.0, 2.0, 10.0, 100.0]
    t = np.linspace(0, 0.1, 101)
    roll = simulation.simulate(top, y0, t)
    traj = sliding.simulate_sliding(top, y0, t, 1.0, LAW, patch_radius=1e-5, eps=1e-4, rtol=1e-11, atol=1e-12)
    assert np.abs(traj.theta - roll.theta).max() < 1e-3
    assert np.hypot(*traj.sliding_velocity[:, :2].T).max() < 1e-3


def test_batch_integrator_uses_the_law():
    """sliding_outcomes with the new law: the time to pi/2 agrees with simulate_sliding to 1e-3 s."""
    top = DEFAULT_TOP
    out = inversion_map.sliding_outcomes(top, [100.0], 0.1, LAW, patch_radius=5e-4, t_end=3.0)
    traj = sliding.simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 3.0, 3001), 0.1, LAW,
                                    patch_radius=5e-4)
    t_half = traj.t[np.argmax(traj.theta > np.pi / 2)]
    assert abs(out.t_half[0] - t_half) < 1.5e-3


@pytest.mark.parametrize("radius, message", [(-1e-3, r"patch_radius must be a non-negative radius \[m\], got -0.001"),
                                             (np.nan, "patch_radius must be finite"),
                                             (np.inf, "patch_radius must be finite"),
                                             ("a", "patch_radius must be a real number"),
                                             (True, "patch_radius must be a real number")])
def test_bad_patch_radius_rejected(radius, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], 0.1, LAW, patch_radius=radius)
    with pytest.raises(ValueError, match=f"^{message}"):
        inversion_map.sliding_outcomes(DEFAULT_TOP, [10.0], 0.1, LAW, patch_radius=radius)


@pytest.mark.parametrize("speed, w, message", [(-1.0, 1.0, r"speed must be >= 0, got -1.0"),
                                               (0.0, 0.0, "the patch integrals are set-valued at speed = w = 0"),
                                               (np.nan, 1.0, "speed must be finite"),
                                               (1.0, np.inf, "w must be finite")])
def test_bad_patch_integral_arguments_rejected(speed, w, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        sliding.contensou_patch_integrals(speed, w)


@pytest.mark.parametrize("speed, w, message", [(-1.0, 1.0, r"speed must be >= 0, got -1.0"),
                                               ([1.0, -2.0], 1.0, r"speed must be >= 0, got -2.0"),
                                               (0.0, 0.0, "the patch integrals are set-valued at speed = w = 0"),
                                               ([1.0, 0.0], [1.0, 0.0], "the patch integrals are set-valued"),
                                               (np.nan, 1.0, "speed must be finite"),
                                               (1.0, [1.0, np.inf], "w must be finite")])
def test_bad_closed_form_arguments_rejected(speed, w, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        sliding.contensou_closed_form(speed, w)


def test_unknown_law_names_the_new_one():
    with pytest.raises(ValueError, match=r"^friction must be one of .*'coulomb-contensou'\), got 'contensou'"):
        sliding.simulate_sliding(DEFAULT_TOP, [0.3, 0, 0, 0, 0, 10.0], [0, 1], 0.1, "contensou")
