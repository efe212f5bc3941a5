"""ttlib.stability: vertical spins, tumbling motions and precessions of the rolling top.

The sympy linearisation is checked against a numerical Jacobian of the vector
equations and against the energy (Routh) criterion from the separated V; the
threshold against eigenvalue crossings and against simulations on both sides.
"""
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from conftest import any_tops
from ttlib import DEFAULT_TOP, TippeTop
from ttlib import asymptotics, atlas, special, stability as St, symbolic as Sy
from ttlib import simulation
from ttlib.integrals import integrals, routh_d
from ttlib.separation import g_coeff

TOP = DEFAULT_TOP


def _params(top):
    return {Sy.m: top.m, Sy.R: top.R, Sy.alpha: top.alpha, Sy.I1: top.I1, Sy.I3: top.I3, Sy.g: top.g}


@pytest.mark.parametrize("pole", [1, -1])
def test_symbolic_coefficients_match_numeric_jacobian(pole):
    """The sympy characteristic polynomial equals that of a finite-difference Jacobian of vector_rhs."""
    c = St.vertical_spin_characteristic(pole)
    s, w = c["symbols"]
    for omega3 in (3.0, 25.0, -60.0):
        sub = {**_params(TOP), w: omega3}
        p, q = float(c["p"].subs(sub)), float(c["q"].subs(sub))
        coeffs = np.poly(St.vertical_spin_jacobian(TOP, omega3, pole))
        assert np.allclose(coeffs, [1, 0, p, 0, q], rtol=1e-6, atol=1e-6 * max(abs(p), np.sqrt(q)) ** 2)
        assert np.allclose((p, q), St.vertical_spin_coefficients(TOP, omega3, pole), rtol=1e-12)


def test_threshold_equals_energy_criterion():
    """Spectral threshold (p^2 = 4q) and the energy criterion d2V/dtheta2 = 0 on the vertical-ratio line agree."""
    for pole in (1, -1):
        spec = St.vertical_spin_threshold_symbolic(pole)
        en = St.vertical_spin_energy_criterion(pole)["threshold"]
        assert sp.simplify(spec - en) == 0
    thr = St.vertical_spin_threshold_symbolic(-1)
    assert float(sp.sqrt(thr).subs(_params(TOP))) == pytest.approx(St.vertical_spin_threshold(TOP, -1), rel=1e-14)
    assert St.vertical_spin_threshold_symbolic(1) == 0 and St.vertical_spin_threshold(TOP, 1) == 0.0


def test_energy_criterion_numeric():
    """d2V/dtheta2 at the pole from sympy equals a finite difference of the library's V on the line."""
    from ttlib.separation import V_theta, routh_d
    en = St.vertical_spin_energy_criterion(-1)
    (w,) = en["symbols"]
    for omega3 in (10.0, 30.0):
        D = TOP.I3 * omega3 * np.sqrt(routh_d(TOP, -1.0))
        lam = -(TOP.alpha + 1) * TOP.I3 * omega3
        h = 1e-3
        fd = 2 * (V_theta(TOP, np.pi - h, D, lam) - V_theta(TOP, np.pi, D, lam)) / h**2
        assert float(en["d2V"].subs({**_params(TOP), w: omega3})) == pytest.approx(fd, rel=1e-5)


@given(any_tops(), st.floats(0.5, 3.0))
def test_eigenvalues_cross_at_threshold(top, scale):
    """Numerical Jacobian: unstable (Re s > 0) just below the threshold, purely imaginary just above."""
    wc = St.vertical_spin_threshold(top, -1)
    rate = np.sqrt(top.g / top.R)
    below = np.linalg.eigvals(St.vertical_spin_jacobian(top, 0.98 * wc, -1))
    above = np.linalg.eigvals(St.vertical_spin_jacobian(top, 1.02 * wc, -1))
    assert below.real.max() > 1e-3 * rate
    assert np.abs(above.real).max() < 1e-6 * rate
    assert not St.vertical_spin_stable(top, 0.98 * wc, -1) and St.vertical_spin_stable(top, 1.02 * wc, -1)
    # theta = 0: stable for every spin
    north = np.linalg.eigvals(St.vertical_spin_jacobian(top, scale * wc, 1))
    assert np.abs(north.real).max() < 1e-6 * rate
    assert St.vertical_spin_stable(top, scale * wc, 1)
    ev = St.vertical_spin_eigenvalues(top, 0.98 * wc, -1)
    assert np.allclose(np.sort(np.abs(ev.real)), np.sort(np.abs(below.real)), rtol=1e-5, atol=1e-9 * rate)


def test_lagrange_limit_of_threshold():
    """Small sphere on a long offset (R -> 0 with R alpha = l fixed): the sleeping Lagrange top, I3^2 w^2 > 4 m g l I1'."""
    m, l, I3 = 0.1, 0.05, 2e-4
    I1p = 4e-4                         # about the contact point: I1 + m l^2
    R = 1e-5
    top = TippeTop(m=m, R=R, alpha=l / R, I1=I1p - m * l**2, I3=I3)
    lagr = 2 * np.sqrt(m * top.g * l * I1p) / I3
    assert St.vertical_spin_threshold(top, -1) == pytest.approx(lagr, rel=1e-3)


@pytest.mark.parametrize("factor, stays", [(0.9, False), (1.1, True)])
def test_inverted_spin_by_simulation(factor, stays):
    """Tilted by 1e-3 rad: above the threshold the axis stays within a few 1e-3 of pi for 4 s, below it leaves."""
    wc = St.vertical_spin_threshold(TOP, -1)
    tr = St.perturbed_vertical_spin(TOP, factor * wc, np.linspace(0, 4, 2001), -1, tilt=1e-3)
    dev = np.pi - tr.theta
    if stays:
        assert dev.max() < 1e-2
    else:
        assert dev.max() > 0.3


def test_tumbling_motion():
    """Tumbling: a precession (special.precession_omega3) with the centre of mass at rest, force m g z."""
    for th in (0.4, 1.3, 2.6):
        y = St.tumbling_state(TOP, th)
        assert special.precession_omega3(TOP, th, y[4]) == pytest.approx(y[5], rel=1e-12)
        tr = simulation.simulate(TOP, y, np.linspace(0, 0.5, 51))
        assert np.abs(tr.com_velocity).max() < 1e-12
        assert np.abs(tr.theta - th).max() < 1e-10
        assert np.allclose(tr.force, [0, 0, TOP.m * TOP.g], atol=1e-12)


@settings(max_examples=20)
@given(any_tops(), st.floats(0.2, np.pi - 0.2), st.floats(0.5, 6.0), st.sampled_from([1, -1]))
def test_precession_eigenvalues(top, theta0, k, sign):
    """Linearised precession: eigenvalues 0, 0, s with s^2 = -V''(theta0) / (2 g), V at the precession's D, lambda."""
    phid = sign * k * np.sqrt(top.g / top.R)
    w3 = special.precession_omega3(top, theta0, phid)
    ev = St.precession_eigenvalues(top, theta0, phid, w3)
    D, lam, _ = integrals(top, theta0, 0.0, phid, w3)
    h = 1e-5
    d2 = (atlas.dV_dtheta(top, theta0 + h, D, lam) - atlas.dV_dtheta(top, theta0 - h, D, lam)) / (2 * h)
    s2 = -d2 / (2 * g_coeff(top, np.cos(theta0)))
    rate = np.sqrt(top.g / top.R) + abs(phid) + abs(w3)
    assert np.abs(ev[:2]).max() < 1e-6 * rate
    assert np.allclose(np.sort_complex(ev[2:] ** 2).real, s2, rtol=1e-5, atol=1e-8 * rate**2)
    assert St.precession_is_stable(top, theta0, phid, w3) == (s2 < 0)


def test_minimal_surface_precessions_are_stable():
    D, lam = np.meshgrid(np.linspace(-1e-3, 1e-3, 5), np.linspace(-5e-4, 5e-4, 5))
    _, th = atlas.minimal_surface(TOP, D, lam)
    for Dk, lk, tk in zip(D.ravel(), lam.ravel(), th.ravel()):
        if 0 < tk < np.pi:
            w3 = Dk / (TOP.I3 * np.sqrt(routh_d(TOP, np.cos(tk))))
            phid = (lk + (TOP.alpha - np.cos(tk)) * TOP.I3 * w3) / (TOP.I1 * np.sin(tk) ** 2)
            if phid != 0:
                assert St.precession_is_stable(TOP, tk, phid, w3)


def test_errors():
    with pytest.raises(ValueError, match="pole must be"):
        St.vertical_spin_threshold(TOP, 0)
    with pytest.raises(ValueError, match="pole must be"):
        St.vertical_spin_characteristic(2)
    with pytest.raises(ValueError, match="omega3 must be finite"):
        St.vertical_spin_jacobian(TOP, np.inf, -1)
    with pytest.raises(ValueError, match="theta0 must lie strictly between 0 and pi"):
        St.tumbling_phi_dot(TOP, 0.0)
    top = TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.1, beta=2.5, gamma=1.5)
    with pytest.raises(ValueError, match="no tumbling motion"):
        St.tumbling_phi_dot(top, 2.5)
    with pytest.raises(ValueError, match="theta0 must lie strictly between 0 and pi"):
        St.precession_jacobian(TOP, np.pi, 1.0, 1.0)
    with pytest.raises(ValueError, match=r"tilt must lie in \(0, pi/2\)"):
        St.perturbed_vertical_spin(TOP, 30.0, [0, 1], -1, tilt=0.0)


def test_tumbling_integrals_vectorised():
    """tumbling_integrals equals the integrals of tumbling_state, for both signs; NaN where no tumbling exists."""
    th = np.array([0.3, 1.1, 2.7])
    for sign in (1, -1):
        D, lam, E = St.tumbling_integrals(TOP, th, sign)
        for k, t in enumerate(th):
            y = St.tumbling_state(TOP, t) * np.array([1, 1, 1, 1, sign, sign])
            assert np.allclose([D[k], lam[k], E[k]], integrals(TOP, t, 0.0, y[4], y[5]), rtol=1e-13)
    top = TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.1, beta=2.5, gamma=1.5)
    assert np.isnan(St.tumbling_integrals(top, 2.5)[0])
    with pytest.raises(ValueError, match="sign must be"):
        St.tumbling_integrals(TOP, 1.0, 0)
    with pytest.raises(ValueError, match=r"theta must lie in \[0, pi\]"):
        St.tumbling_integrals(TOP, [1.0, 3.5])
    # the family's domain includes the poles, where it ends on the vertical spins at lambda_+- (asymptotics)
    _, lam_ends, _ = St.tumbling_integrals(TOP, [0.0, np.pi])
    assert np.allclose(lam_ends, [asymptotics.vertical_spin_lambda_threshold(TOP, 1),
                                  asymptotics.vertical_spin_lambda_threshold(TOP, -1)], rtol=1e-12)


@given(any_tops())
def test_resting_top_is_stable(top):
    """No spin at theta = 0: a double pair s^2 = -m g R alpha / (I1 + m R^2 (1 - alpha)^2), stable (no rounding flip)."""
    assert St.vertical_spin_stable(top, 0.0, 1)
    ev = St.vertical_spin_eigenvalues(top, 0.0, 1)
    K = top.I1 + top.m * top.R**2 * (1 - top.alpha) ** 2
    assert np.all(ev.real == 0)
    assert np.allclose(np.abs(ev.imag), np.sqrt(top.mgR * top.alpha / K), rtol=1e-12)
    assert not St.vertical_spin_stable(top, 0.0, -1)
