"""ttlib.limits, the sympy side: the epsilon series of the two limits (chapter 5) against numerics."""
import math

import numpy as np
import sympy as sp

from ttlib import DEFAULT_TOP, limits, symbolic
from ttlib.equations import euler_rhs
from ttlib.integrals import integrals

TOP = DEFAULT_TOP
Y = np.array([0.7, 0.1, 0.2, 1.0, 3.0, 40.0])      # (theta, phi, psi, theta_dot, phi_dot, omega3)


def _numbers(top):
    return {symbolic.m: top.m, symbolic.R: top.R, symbolic.alpha: top.alpha, symbolic.I1: top.I1,
            symbolic.I3: top.I3, symbolic.g: top.g}


def _observed_order(f, eps=(1e-2, 5e-3)):
    a, b = (np.abs(f(e)) for e in eps)
    return np.log(a / b) / np.log(eps[0] / eps[1])


def test_lagrange_accelerations_are_the_lagrange_tops_equations():
    """The sympy accelerations equal LagrangeTop.euler_rhs (its own numeric formulation) at a state."""
    acc = limits.lagrange_accelerations()
    th, thd, phd, w3 = acc["symbols"]
    values = {**_numbers(TOP), th: Y[0], thd: Y[3], phd: Y[4], w3: Y[5]}
    ref = limits.lagrange_counterpart(TOP).euler_rhs(0.0, Y)[3:]
    got = [float(acc[k].subs(values)) for k in ("theta_ddot", "phi_ddot", "omega3_dot")]
    assert np.allclose(got, ref, rtol=1e-13, atol=1e-12)


def test_acceleration_orders_match_the_numerical_equations():
    """O(eps^2) symbolically; the rolling equations of the shrunk top (equations.euler_rhs) approach the
    Lagrange top's at the same observed order."""
    orders = limits.small_sphere_acceleration_orders()
    assert orders == {"theta_ddot": 2, "phi_ddot": 2, "omega3_dot": 2}
    lt = limits.lagrange_counterpart(TOP).euler_rhs(0.0, Y)
    for j, k in zip((3, 4, 5), ("theta_ddot", "phi_ddot", "omega3_dot")):
        p = _observed_order(lambda e: euler_rhs(limits.shrunk_top(TOP, e), 0.0, Y)[j] - lt[j])
        assert abs(p - orders[k]) < 0.05


def test_integral_residuals_vanish_and_the_numerical_map_converges():
    """The eps^0 and eps^1 terms vanish; numerically lagrange_integrals of the shrunk top differs from the
    Lagrange top's integrals at O(eps^2)."""
    res = limits.small_sphere_integral_residuals()
    assert set(res) == {"D/sqrt(gamma) - L3", "lambda + alpha D/sqrt(gamma) - Lz"}
    assert all(sp.simplify(r) == 0 for r in res.values())
    L3, Lz, _ = limits.lagrange_counterpart(TOP).integrals(Y[0], Y[3], Y[4], Y[5])

    def mapped(e, k):
        top = limits.shrunk_top(TOP, e)
        return limits.lagrange_integrals(top, *integrals(top, Y[0], Y[3], Y[4], Y[5]))[k]
    assert _observed_order(lambda e: mapped(e, 0) - L3) > 1.95
    assert _observed_order(lambda e: mapped(e, 1) - Lz) > 1.95


def test_peg_energy_residual_vanishes_and_the_peg_energy_converges():
    """E of the peg limit equals the Lagrange top's energy (up to the constant mgR); numerically O(eps)."""
    assert limits.peg_energy_residual() == 0
    _, _, E_lt = limits.peg_counterpart(TOP).integrals(Y[0], Y[3], Y[4], Y[5])

    def gap(e):
        top = limits.peg_top(TOP, e)
        return integrals(top, Y[0], Y[3], Y[4], Y[5])[2] - top.mgR - E_lt
    assert abs(_observed_order(gap, eps=(1e-3, 5e-4)) - 1.0) < 0.05
    assert math.isfinite(gap(1e-3)) and abs(gap(1e-4)) < abs(gap(1e-3))
