"""TippeTop: validation, derived quantities, the default top."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from ttlib import DEFAULT_TOP, TippeTop

GOOD = dict(m=0.02, R=0.02, alpha=0.3, I1=0.94 * 0.4 * 0.02 * 0.02**2, I3=0.4 * 0.02 * 0.02**2)


def test_default_top_is_rutstam():
    top = DEFAULT_TOP
    assert (top.m, top.R, top.alpha, top.g) == (0.02, 0.02, 0.3, 9.81)
    assert math.isclose(top.I3, 0.4 * top.m * top.R**2, rel_tol=1e-15)
    assert math.isclose(top.gamma, 0.94, rel_tol=1e-14)
    assert math.isclose(top.beta, 2.5, rel_tol=1e-14)
    # the condition for inversion, 1 - alpha < gamma < 1 + alpha
    assert 1 - top.alpha < top.gamma < 1 + top.alpha


@given(st.floats(1e-3, 10), st.floats(1e-3, 1), st.floats(0.01, 3), st.floats(0.1, 1), st.floats(0.5, 3))
def test_ratios(m, R, alpha, k3, gamma):
    top = TippeTop.from_ratios(m=m, R=R, alpha=alpha, beta=1 / k3, gamma=gamma)
    assert math.isclose(top.gamma, top.I1 / top.I3)
    assert math.isclose(top.beta, m * R**2 / top.I3)
    assert math.isclose(top.beta, 1 / k3, rel_tol=1e-12)
    assert math.isclose(top.gamma, gamma, rel_tol=1e-12)


def test_immutable():
    with pytest.raises(AttributeError):
        DEFAULT_TOP.m = 1.0  # type: ignore[misc]


def test_alpha_above_one_is_a_peg_and_allowed():
    assert TippeTop(**{**GOOD, "alpha": 1.5}).alpha == 1.5


def test_zero_gravity_allowed():
    assert TippeTop(**GOOD, g=0.0).g == 0.0


@pytest.mark.parametrize("name", ["m", "R", "alpha", "I1", "I3"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_nonpositive_rejected(name, value):
    with pytest.raises(ValueError, match=rf"^{name} must be positive"):
        TippeTop(**{**GOOD, name: value})


@pytest.mark.parametrize("name", ["m", "R", "alpha", "I1", "I3", "g"])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_nonfinite_rejected(name, value):
    kwargs = {**GOOD, "g": 9.81, name: value}
    with pytest.raises(ValueError, match=rf"^{name} must be finite"):
        TippeTop(**kwargs)


@pytest.mark.parametrize("value", ["1", None, True, 1j])
def test_non_number_rejected(value):
    with pytest.raises(ValueError, match=r"^m must be a real number"):
        TippeTop(**{**GOOD, "m": value})


def test_negative_gravity_rejected():
    with pytest.raises(ValueError, match=r"^g must be non-negative"):
        TippeTop(**GOOD, g=-9.81)


def test_triangle_inequality():
    with pytest.raises(ValueError, match=r"I3 must not exceed 2\*I1"):
        TippeTop(**{**GOOD, "I1": 0.49 * GOOD["I3"]})
    TippeTop(**{**GOOD, "I1": 0.5 * GOOD["I3"]})  # the flat disc limit is allowed


@pytest.mark.parametrize("name", ["beta", "gamma"])
def test_ratio_validation(name):
    kwargs = dict(m=1.0, R=1.0, alpha=0.3, beta=2.0, gamma=1.0)
    with pytest.raises(ValueError, match=rf"^{name} must be positive"):
        TippeTop.from_ratios(**{**kwargs, name: -1.0})
