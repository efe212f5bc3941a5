"""The two-well criterion in closed form (ttlib.atlas.fold_criterion) and what it proves.

Independent references: sympy derivatives of c1, c2, h (the derived coefficients); V itself in
40-digit mpmath, differentiated by mpmath.diff; the direction search of fold_witness; the closed
form of w2 (pole_series_closed_form) for the pole z = -1.
"""
import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from ttlib import TippeTop
from ttlib import atlas as A
from ttlib.atlas import fold_criterion as FC
from ttlib.potential import V_core, h_ratio, top_constants


@st.composite
def far_ratios(draw):
    """(alpha, k, gamma) log-uniform far beyond tippe tops: 0.01 <= alpha <= 20, 0.005 <= k <= 50,
    1/2 <= gamma <= 200."""
    lo, hi = np.log([0.01, 0.005, 0.5]), np.log([20.0, 50.0, 200.0])
    return tuple(float(np.exp(draw(st.floats(a, b)))) for a, b in zip(lo, hi))


def test_closed_forms_are_the_derived_coefficients():
    """A, B, C in closed form equal the ones derived from c1, c2, h; the identities of the module
    docstring; X and Y at the poles; and the slope of 2 sqrt(Y) - X at z = -1 is 2F/((1+a+k)((1+a)^2+gk))
    with F the numerator of w2 (the pole fold)."""
    (z, a, k, g), derived, c = FC.sector_forms_symbolic()
    for n in "ABC":
        assert sp.simplify(sp.together(derived[n] - c[n])) == 0
    assert sp.expand(-c["P"] - c["L"] * c["E"] - (1 - z**2) * c["K"] * (a * z - 1)) == 0
    assert sp.simplify(c["Y"] - (1 - z**2) ** 2 * c["A"] * c["C"]) == 0
    assert sp.simplify(c["E"] - k * (g + ((a - z) ** 2 + g * (1 - z**2)) / k)) == 0      # E = k d
    assert [sp.factor(c[n].subs(z, s)) for n in "XY" for s in (-1, 1)] == [2, -2, 1, 1]
    ap, kp, gp = sp.symbols("alpha k gamma", positive=True)
    w2 = A.pole_series_closed_form()[2]
    F = sp.factor(w2 * 8 * kp**2 * (1 + ap) ** 2 * ((1 + ap) ** 2 + gp * kp) ** 2 / (1 + ap + kp))
    slope = sp.diff(c["Y"] - c["X"], z).subs(z, -1)          # d(2 sqrt Y)/dz = Y'/sqrt(Y), Y(-1) = 1
    slope = slope.subs({a: ap, k: kp, g: gp})
    assert sp.simplify(slope - 2 * F / ((1 + ap + kp) * ((1 + ap) ** 2 + gp * kp))) == 0


def test_the_criterion_depends_on_gamma_through_w_only_and_w_increases():
    """X and Y in terms of w = K/(LE) (no k, no gamma besides), and dw/dgamma = L/E^2."""
    (z, a, k, g), _, c = FC.sector_forms_symbolic()
    w = c["w"]
    assert sp.simplify(c["X"] - (-2 * z + (1 - z**2) * (a - z) * w)) == 0
    assert sp.simplify(c["Y"] - (1 + (1 - z**2) * (a * z - 1) * w)) == 0
    assert sp.simplify(sp.diff(w, g) - c["L"] / c["E"] ** 2) == 0


@settings(max_examples=30, deadline=None)
@given(far_ratios())
def test_latitude_margin_is_the_criterion(p):
    """For alpha < 1 + k: closed_form_witness holds exactly where latitude_margin(alpha, z, w) < 0, and
    increasing gamma (w up) keeps every witness at a latitude z < alpha with w > 0."""
    al, k, ga = p
    al = min(al, 0.99 * (1 + k))
    z = np.linspace(-0.999, 0.999, 2001)
    f = FC.sector_forms(al, k, ga, z)
    chi = FC.latitude_margin(al, z, f.w)
    sure = np.abs(chi) > 1e-9
    assert np.array_equal(FC.closed_form_witness(al, k, ga, z)[sure], (chi < 0)[sure])
    up = FC.closed_form_witness(al, k, 3 * ga, z)
    keep = (chi < -1e-9) & (f.w > 0) & (z < al)
    assert np.all(up[keep])


@settings(max_examples=25, deadline=None)
@given(p=far_ratios(), z0=st.floats(-0.98, 0.98), psi=st.floats(0.0, np.pi))
def test_Qzz_against_40_digit_derivatives_of_V(p, z0, psi):
    """At a direction (N, G) = (cos psi, sin psi), d2V/dz2 of V in 40-digit mpmath (m = R = 1) is
    A N^2 + B N G + C G^2, and dV/dz + alpha m g R is N G."""
    al, k, ga = p
    if abs(1 + k - al * z0) < 1e-3 * (1 + k):
        return                                                   # (N, G) is no basis at z*
    top = TippeTop(m=1.0, R=1.0, alpha=al, I1=ga * k, I3=k)
    c1, c2, _ = A.kinetic_forms(al, k, ga, z0)[0]
    N, G = np.cos(psi), np.sin(psi)
    D = (G - c1 * N) / c2
    lam = N - float(h_ratio(top, z0)) * D
    f = FC.sector_forms(al, k, ga, z0)
    with mpmath.workdps(40):
        cst = top_constants(top, mpmath.mpf)
        Dm, lm = mpmath.mpf(D), mpmath.mpf(lam)

        def V(z):
            return V_core(cst, z, (1 - z) * (1 + z), Dm, lm, sqrt=mpmath.sqrt)
        d1 = mpmath.diff(V, mpmath.mpf(z0), 1) + al * top.mgR
        d2 = mpmath.diff(V, mpmath.mpf(z0), 2)
    scale = abs(f.A) * N**2 + abs(f.B * N * G) + f.C * G**2
    assert float(d1) == pytest.approx(N * G, abs=1e-9 * (abs(c1) * N**2 + abs(c2 * N * D) + 1e-300))
    assert abs(float(d2) - (f.A * N**2 + f.B * N * G + f.C * G**2)) <= 1e-9 * scale


@settings(max_examples=40, deadline=None)
@given(far_ratios())
def test_closed_form_witness_is_fold_witness(p):
    """The closed-form criterion (A < 0, or B < 0 and B^2 > 4AC) against fold_witness, which searches
    the directions of kinetic_forms, on 2001 latitudes of tops far beyond tippe tops."""
    z = np.concatenate([-1 + np.geomspace(1e-7, 1e-2, 40), np.linspace(-0.99, 0.99, 2001),
                        1 - np.geomspace(1e-7, 1e-2, 40)])
    got, ref = FC.closed_form_witness(*p, z), A.fold_witness(*p, z)
    f = FC.sector_forms(*p, z)
    # where Q_zz is degenerate on the boundary of the sector the direction search may round either way
    tight = np.abs(f.B**2 - 4 * f.A * f.C) <= 1e-9 * f.B**2
    assert np.all((got == ref) | tight)


@settings(max_examples=40, deadline=None)
@given(far_ratios())
def test_no_double_zero_of_G_below_alpha_one_plus_k(p):
    """For alpha < 1 + k, P < 0 on [-1, 1] (so A > 0): its two parts, P0 <= 0 and the gamma term < 0,
    on a dense grid, and A > 0 from the direction search: Q_zz > 0 on the line G = 0 of kinetic_forms."""
    al, k, ga = p
    al = min(al, 0.999 * (1 + k))
    z = np.linspace(-1, 1, 4001)
    P = FC.double_zero_polynomial(al, k, ga, z)
    P0 = (al * z - 1) ** 3 - k * (al * z**3 - 3 * al * z + al**2 + 1)
    assert np.allclose(P, P0 + ga * k * (al * z**3 - 1 - k), rtol=1e-12, atol=1e-12 * np.abs(P).max())
    assert np.all(P < 0) and np.all(P0 <= 1e-12 * np.abs(P0).max())
    zi = z[1:-1]
    F = A.kinetic_forms(al, k, ga, zi)
    c1, c2 = F[0, 0], F[0, 1]
    N, D = c2, -c1                                               # G = c1 N + c2 D = 0
    assert np.all(F[1, 0] * N**2 + F[1, 1] * N * D + F[1, 2] * D**2 > 0)


def test_double_zero_polynomial_vanishes_only_past_the_cusp_boundary():
    """P(1) = -(1 + k - alpha)((1 - alpha)^2 + gamma k): zero at alpha = 1 + k, positive beyond, where G can
    have a double zero (and the top is folded by the cusp mechanism)."""
    for k, ga in ((0.3, 1.0), (2.0, 7.0)):
        assert float(FC.double_zero_polynomial(1 + k, k, ga, 1.0)) == pytest.approx(0.0, abs=1e-12)
        al = 1.5 * (1 + k)
        assert float(FC.double_zero_polynomial(al, k, ga, 1.0)) == pytest.approx(
            -(1 + k - al) * ((1 - al) ** 2 + ga * k), rel=1e-12)
        assert A.is_folded(TippeTop.from_ratios(m=0.02, R=0.02, alpha=al, beta=1 / k, gamma=ga))


@settings(max_examples=40, deadline=None)
@given(far_ratios())
def test_no_witness_next_to_the_upright_pole(p):
    """For alpha < 1 + k, X -> -2 at z = 1 and no direction has Q_z > 0 > Q_zz next to z = 1 (fold_witness,
    down to 1e-12 from the pole), whatever gamma; for alpha < 1 and K >= 0 none on all of [alpha, 1)."""
    al, k, ga = p
    al = min(al, 0.99 * (1 + k))
    z = 1 - np.geomspace(1e-12, 1e-6, 30)
    assert not A.fold_witness(al, k, ga, z).any()
    assert np.allclose(FC.sector_forms(al, k, ga, z).X, -2, atol=1e-3)
    K = al**2 + (ga - 1) * (1 + k)
    if al < 1 and K >= 0:
        zz = np.linspace(al, 1 - 1e-9, 2001)
        assert not A.fold_witness(al, k, ga, zz).any()
        assert np.all(FC.sector_forms(al, k, ga, zz).B > 0)


@settings(max_examples=30, deadline=None)
@given(far_ratios())
def test_the_pole_fold_from_the_closed_form(p):
    """Next to z = -1 the closed-form criterion holds iff gamma > fold_gamma (w2 < 0), for alpha < 1 + k
    and |F| not within 1e-3 of zero."""
    al, k, ga = p
    al = min(al, 0.99 * (1 + k))
    n = (1 + al) * ((3 - al) * (1 + al) + (3 + al) * k)
    e = (1 + al) * (2 + k) - k**2
    F = n - ga * e
    if abs(F) < 1e-3 * (abs(n) + ga * abs(e)):
        return
    z = -1 + np.geomspace(1e-10, 1e-8, 5)
    assert np.all(FC.closed_form_witness(al, k, ga, z) == (ga > A.fold_gamma(al, k)))


@settings(max_examples=30, deadline=None)
@given(far_ratios())
def test_no_witness_where_K_is_negative(p):
    """K = alpha^2 + (gamma - 1)(1 + k) < 0: fold_witness holds nowhere, and X < 1/(1 + k) where z > alpha."""
    al, k, ga = p
    al = min(al, 0.99 * (1 + k))
    ga = 0.5 + (ga - 0.5) / 400 * (1 - al**2 / (1 + k) - 0.5) if 1 - al**2 / (1 + k) > 0.5 else None
    if ga is None:
        return
    assert al**2 + (ga - 1) * (1 + k) < 0
    z = np.concatenate([-1 + np.geomspace(1e-8, 1e-2, 40), np.linspace(-0.99, 0.99, 2001),
                        1 - np.geomspace(1e-8, 1e-2, 40)])
    assert not A.fold_witness(al, k, ga, z).any()
    f = FC.sector_forms(al, k, ga, z)
    assert np.all(f.X[z > al] < 1 / (1 + k)) and np.all(f.w < 0)


@settings(max_examples=30, deadline=None)
@given(far_ratios())
def test_fold_gamma_margin(p):
    """At gamma = fold_gamma the margin vanishes at z = -1 to second order; where e <= 0 it is the limit of
    the margin as gamma -> infinity; and (checked, not proved) it is >= 0 on (-1, 1), over
    0.01 <= alpha < 1 + k, 0.005 <= k <= 50."""
    al, k, _ = p
    al = min(al, 0.99 * (1 + k))
    n = (1 + al) * ((3 - al) * (1 + al) + (3 + al) * k)
    e = (1 + al) * (2 + k) - k**2
    assert e <= 0 or n / e > 1 + al
    z = np.concatenate([-1 + np.geomspace(1e-8, 1e-2, 40), np.linspace(-0.99, 0.99, 2001),
                        1 - np.geomspace(1e-8, 1e-2, 40)])
    m = FC.fold_gamma_margin(al, k, z)
    if e <= 0:
        big = FC.latitude_margin(al, z, FC.sector_forms(al, k, 1e9, z).w)
        assert np.allclose(m, big, rtol=1e-6, atol=1e-6)
    else:
        t = np.array([1e-4, 2e-4])
        m0 = FC.fold_gamma_margin(al, k, -1 + t)
        assert abs(m0[1] / m0[0] - 4) < 0.05 or np.all(np.abs(m0) < 1e-12)
    assert np.all(m >= -1e-12)


def test_errors():
    with pytest.raises(ValueError, match="alpha must be positive"):
        FC.sector_forms(0.0, 0.4, 1.0, 0.0)
    with pytest.raises(ValueError, match="k = I3"):
        FC.closed_form_witness(0.3, -1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="gamma = I1/I3"):
        FC.sector_forms(0.3, 0.4, 0.3, 0.0)
    with pytest.raises(ValueError, match=r"z must lie in \(-1, 1\)"):
        FC.closed_form_witness(0.3, 0.4, 1.0, [0.0, 1.0])
    with pytest.raises(ValueError, match="alpha must be positive"):
        FC.double_zero_polynomial(-1.0, 0.4, 1.0, 0.0)
    with pytest.raises(ValueError, match="k = I3"):
        FC.double_zero_polynomial(0.3, 0.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="gamma = I1/I3"):
        FC.double_zero_polynomial(0.3, 0.4, 0.2, 0.0)
    with pytest.raises(ValueError, match=r"z must lie in \[-1, 1\]"):
        FC.double_zero_polynomial(0.3, 0.4, 1.0, 1.5)
    with pytest.raises(ValueError, match="alpha"):
        FC.sector_forms(np.nan, 0.4, 1.0, 0.0)
    with pytest.raises(ValueError, match="alpha must be positive"):
        FC.latitude_margin(0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match=r"z must lie in \[-1, 1\]"):
        FC.latitude_margin(0.3, 1.5, 1.0)
    with pytest.raises(ValueError, match="w must keep Y"):
        FC.latitude_margin(0.3, 0.0, 2.0)
    with pytest.raises(ValueError, match="alpha must be below 1 \\+ k"):
        FC.fold_gamma_margin(2.0, 0.3, 0.0)
    with pytest.raises(ValueError, match=r"z must lie in \(-1, 1\)"):
        FC.fold_gamma_margin(0.3, 0.4, -1.0)


# --- the certificate of the fold-margin inequality (ttlib.atlas.fold_certificate) -------------------

from ttlib.atlas import fold_certificate as FCert  # noqa: E402


def test_margin_polynomials_are_the_criterion_cleared_of_denominators():
    """Re-derived in sympy from the closed forms: 4Y - X^2 = (1 - z^2) Q; Q (L eE)^2 = R = (1 + z) S at
    gamma = n/e; e K = (1 + alpha + k)^3; R_inf is Q (L(1+k-z^2))^2 at the gamma -> oo limit of w;
    TX = X L eE; and w2 of the pole series vanishes at gamma = n/e."""
    (z, a, k, g), _, c = FC.sector_forms_symbolic()
    p = FCert.margin_polynomials()
    assert p["symbols"] == (z, a, k)
    n, e = p["n"], p["e"]
    w = c["w"]
    Q = 4 - 4 * w * (1 - 2 * a * z + z**2) - (1 - z**2) * (a - z) ** 2 * w**2
    assert sp.simplify(4 * c["Y"] - c["X"] ** 2 - (1 - z**2) * Q) == 0
    gf = {g: n / e}
    assert sp.simplify(e * c["K"].subs(gf) - (1 + a + k) ** 3) == 0
    assert sp.simplify(Q.subs(gf) * (c["L"] * e * c["E"].subs(gf)) ** 2 - p["R"]) == 0
    assert sp.expand(p["R"] - (1 + z) * p["S"]) == 0
    assert sp.simplify(c["X"].subs(gf) * c["L"] * e * c["E"].subs(gf) - p["TX"]) == 0
    w_inf = sp.limit(w, g, sp.oo)
    assert sp.simplify(w_inf - (1 + k) / (c["L"] * (1 + k - z**2))) == 0
    assert sp.simplify(Q.subs(w, w_inf) * (c["L"] * (1 + k - z**2)) ** 2 - p["R_inf"]) == 0
    ap, kp, gp = sp.symbols("alpha k gamma", positive=True)     # n/e is the root of w2 (the pole fold)
    w2 = A.pole_series_closed_form()[2]
    assert sp.simplify(w2.subs(gp, (n / e).subs({a: ap, k: kp}))) == 0


@pytest.mark.parametrize("case", FCert.CERTIFICATE_CASES, ids=lambda c: c.name)
def test_certificate_coefficients_are_non_negative_and_the_substitution_is_exact(case):
    """Every coefficient of the numerator is a non-negative integer, the denominator is a positive
    constant times powers of linear forms with positive coefficients, and numerator/denominator equals the case's polynomial
    at random points of the orthant (exact rationals), mapped to the case's domain."""
    num, den = FCert.positivity_certificate(case.name)
    assert all(cf.is_integer and cf >= 0 for cf in num.coeffs())
    gens = num.gens
    const, factors = sp.factor_list(den)
    assert const > 0 and all(sp.Poly(f, *gens).total_degree() == 1
                             and min(sp.Poly(f, *gens).coeffs()) > 0 and len(sp.Poly(f, *gens).coeffs()) == 2 for f, _ in factors)
    p = FCert.margin_polynomials()
    z, a, k = p["symbols"]
    rng = np.random.default_rng(7)
    for _ in range(5):
        vals = {v: sp.Rational(int(rng.integers(0, 400)), int(rng.integers(1, 60))) for v in gens}
        loc = {str(v): vals[v] for v in gens}
        subs = dict(case.substitution)            # applied z, k, alpha: evaluate alpha first
        al = sp.sympify(subs["alpha"], locals=loc)
        kk = sp.sympify(subs["k"], locals={**loc, "alpha": al}) if "k" in subs else loc["k"]
        zz = sp.sympify(subs["z"], locals={**loc, "alpha": al})
        point = {z: zz, a: al, k: kk}
        assert -1 <= zz < 1 and al > 0 and kk > 0 and al < 1 + kk
        lhs = p[case.polynomial].subs(point)
        assert lhs == num.as_expr().subs(vals) / den.subs(vals)
        e = p["e"].subs(point)
        if case.name == "C":
            assert e <= 0
        else:
            assert zz < FCert.margin_cut(float(al)) + 1e-15


def _chi_mp(al, kk, zz, dps=40):
    """The fold-gamma margin chi = 2 sqrt(Y) - X in mpmath, from the definitions (gamma = n/e or oo)."""
    with mpmath.workdps(dps):
        al, kk, zz = mpmath.mpf(al), mpmath.mpf(kk), mpmath.mpf(zz)
        n = (1 + al) * ((3 - al) * (1 + al) + (3 + al) * kk)
        e = (1 + al) * (2 + kk) - kk**2
        L = 1 + kk - al * zz
        if e > 0:
            g = n / e
            w = (al**2 + (g - 1) * (1 + kk)) / (L * ((al - zz) ** 2 + g * (1 + kk - zz**2)))
        else:
            w = (1 + kk) / (L * (1 + kk - zz**2))
        s2 = 1 - zz**2
        X = -2 * zz + s2 * (al - zz) * w
        Y = 1 + s2 * (al * zz - 1) * w
        return 2 * mpmath.sqrt(Y) - X, X


@settings(max_examples=40, deadline=None)
@given(la=st.floats(np.log(1e-4), np.log(1e4)), lk=st.floats(np.log(1e-4), np.log(1e4)),
       frac=st.floats(1e-6, 1.0), zz=st.floats(-0.999999, 0.999999))
def test_the_proved_inequality_in_40_digits_over_far_ranges(la, lk, frac, zz):
    """chi >= 0 at the fold gamma (mpmath, 40 digits) for 1e-4 <= k <= 1e4, alpha = frac (1 + k) with
    alpha >= 1e-4 resp. log-uniform; and X <= 0 for z >= margin_cut(alpha)."""
    kk = float(np.exp(lk))
    for al in (frac * (1 + kk) * (1 - 1e-9), min(float(np.exp(la)), (1 + kk) * (1 - 1e-9))):
        chi, X = _chi_mp(al, kk, zz)
        assert chi >= -mpmath.mpf(10) ** -30
        if zz >= FCert.margin_cut(al):
            assert X <= 0


def test_the_margin_on_a_dense_grid_and_where_S_alone_fails():
    """On a 30 x 30 log grid (1e-3 <= alpha, k <= 1e3, alpha < 1 + k; chapter 9 checks a 70 x 70 one) and
    4001 latitudes, S >= 0 below
    margin_cut (where e > 0), R_inf >= 0 (where e <= 0), and fold_gamma_margin >= 0; S < 0 somewhere
    above the cut (alpha = 1, k = 0.005, z = 0.8), so the cut is needed."""
    p = FCert.margin_polynomials()
    z, a, k = p["symbols"]
    fS, fR = (sp.lambdify((z, a, k), p[n], "numpy") for n in ("S", "R_inf"))
    zs = np.linspace(-1, 0.9999, 4001)
    for al in np.geomspace(1e-3, 1e3, 30):
        for kk in np.geomspace(1e-3, 1e3, 30):
            if al >= 1 + kk:
                continue
            e = (1 + al) * (2 + kk) - kk**2
            below = zs < FCert.margin_cut(al)
            scale = np.abs(fS(zs, al, kk)).max() if e > 0 else np.abs(fR(zs, al, kk)).max()
            if e > 0:
                assert fS(zs[below], al, kk).min() >= -1e-12 * scale
            else:
                assert fR(zs, al, kk).min() >= -1e-12 * scale
            assert FC.fold_gamma_margin(al, kk, zs[1:]).min() >= -1e-9
    assert fS(0.8, 1.0, 0.005) < 0 and _chi_mp(1.0, 0.005, 0.8)[1] < 0


def test_certificate_errors():
    with pytest.raises(ValueError, match="name must be one of"):
        FCert.positivity_certificate("D")
    with pytest.raises(ValueError, match="alpha must be positive"):
        FCert.margin_cut([0.5, 0.0])


@settings(max_examples=200)
@given(st.floats(0.01, 0.99), st.floats(np.log(1e-3), np.log(1e3)), st.floats(0.0, 1.0))
def test_the_bounds_on_X_that_the_proof_uses_below_alpha_one(a, lk, frac):
    """Proposition prop-folds-no-third, 'Where X <= 0', for alpha < 1: at gamma_f (or gamma -> infinity)
    X < (2 alpha z^2 - 3 z + alpha)/(1 - alpha z) for z < alpha, and that bound is negative on
    [alpha/2, alpha)."""
    k = float(np.exp(lk))
    z = a / 2 + frac * (a / 2) * (1 - 1e-9)
    g = float(A.fold_gamma(a, k))
    g = g if np.isfinite(g) else 1e9
    X = float(FC.sector_forms(a, k, g, np.array([z])).X[0])
    bound = (2 * a * z * z - 3 * z + a) / (1 - a * z)
    assert X < bound < 0


@settings(max_examples=200)
@given(st.floats(1.0, 50.0), st.floats(0.0, 1.0), st.floats(np.log(1e-6), np.log(1e3)))
def test_the_bound_on_X_that_the_proof_uses_from_alpha_one(a, frac, lk):
    """The same for alpha >= 1 and k > alpha - 1: X <= -(1 - z)(2 z^2 + z - alpha)/(alpha - z^2), which is
    <= 0 from z_1 = (sqrt(1 + 8 alpha) - 1)/4 on (when z_1 < 1)."""
    k = a - 1 + float(np.exp(lk))
    z1 = (np.sqrt(1 + 8 * a) - 1) / 4
    z = -1 + 1e-9 + 2 * frac * (1 - 1e-9)
    g = float(A.fold_gamma(a, k))
    g = g if np.isfinite(g) else 1e9
    X = float(FC.sector_forms(a, k, g, np.array([z])).X[0])
    bound = -(1 - z) * (2 * z * z + z - a) / (a - z * z)
    assert X <= bound + 1e-12 * (1 + abs(bound))
    if z1 <= z < 1:
        assert bound <= 1e-15
