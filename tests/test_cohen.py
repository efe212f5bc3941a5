"""Cohen's top (ttlib.cohen): his parameters give a top that can invert, his Fig. 6 tops fall on either side of
the band 1 - alpha < gamma < 1 + alpha as he observed, the readings of his figure are consistent, his sign-law
integration conserves what it should, and the refused arguments."""
import numpy as np
import pytest

from ttlib import cohen
from ttlib.top import TippeTop


def test_parameters_make_a_top_that_can_invert():
    top = cohen.cohen_top()
    assert (top.m, top.R) == (0.015, 0.025) and np.isclose(top.alpha * top.R, 0.005, rtol=1e-15)
    assert 1 - top.alpha < top.gamma < 1 + top.alpha
    assert np.isclose(top.I3, 0.4 * top.m * top.R**2, rtol=1e-15) and top.I1 == top.I3


def test_fig6_tops_on_either_side_of_the_band():
    """Cohen's I3 = 0.8 I (gamma = 1.25) 'did not fully attain pi', his I3 = 1.2 I (gamma = 0.83) inverted
    (p. 16-17): the first lies outside the band (gamma > 1 + alpha), the second inside."""
    top = cohen.cohen_top()
    for ratio, inside in ((0.8, False), (1.2, True)):
        other = TippeTop(m=top.m, R=top.R, alpha=top.alpha, I1=top.I1, I3=ratio * top.I1)
        assert (1 - other.alpha < other.gamma < 1 + other.alpha) is inside


def test_readings_are_increasing_and_cross_half_pi_where_stated():
    times = sorted(k for k in cohen.COHEN_FIG5A if k != "t_half")
    lows = [cohen.COHEN_FIG5A[t][0] for t in times]
    highs = [cohen.COHEN_FIG5A[t][1] for t in times]
    assert all(lo <= hi for lo, hi in zip(lows, highs)) and np.all(np.diff(lows) > 0)
    t_half = cohen.COHEN_FIG5A["t_half"]
    i = np.searchsorted(times, t_half)
    assert highs[i - 1] < np.pi / 2 < lows[i] and times[i - 1] < t_half < times[i]


def test_sign_law_integration_samples():
    """The sign-law RK4 run returns the multiples of the step, starts at Cohen's theta and stays in [0, pi]."""
    top = cohen.cohen_top()
    t, theta = cohen.rk4_sign_law(top, cohen.COHEN_INITIAL_STATE, cohen.COHEN_MU, 1e-3, 0.2)
    assert t.size == 201 and np.isclose(t[-1], 0.2) and theta[0] == pytest.approx(0.1, abs=1e-12)
    assert np.all((theta >= 0) & (theta <= np.pi))


@pytest.mark.parametrize("kw, message", [(dict(step=0.0), "step must be positive"),
                                         (dict(step=1e-3, t_end=1e-4), "t_end must be at least one step"),
                                         (dict(step=1e-3, t_end=0.01, v0=[0.0]), "v0 must be a finite"),
                                         (dict(step=np.nan), "step must be finite")])
def test_bad_arguments_rejected(kw, message):
    kw = {"t_end": 0.01, **kw}
    with pytest.raises(ValueError, match=f"^{message}"):
        cohen.rk4_sign_law(cohen.cohen_top(), cohen.COHEN_INITIAL_STATE, 0.3, **kw)


def test_bad_mu_rejected():
    with pytest.raises(ValueError, match="^mu must be a finite non-negative number"):
        cohen.rk4_sign_law(cohen.cohen_top(), cohen.COHEN_INITIAL_STATE, -0.3, 1e-3, 0.01)


def test_rate_readings_are_bands_consistent_with_his_omega3():
    """The bands read off Fig. 5(b), (c) are ordered, at the same times as Fig. 5(a), and consistent with his
    omega_3 = psi_dot + phi_dot cos(theta) conserved by a top with I1 = I3 only up to friction: at theta near pi
    (t >= 1.5 s) psi_dot - phi_dot lies below the initial spin 100 rad/s."""
    for read in (cohen.COHEN_FIG5B, cohen.COHEN_FIG5C):
        assert sorted(read) == sorted(k for k in cohen.COHEN_FIG5A if k != "t_half")
        assert all(lo < hi for lo, hi in read.values())
    for t in (1.5, 2.0):
        theta = np.mean(cohen.COHEN_FIG5A[t])
        omega3_max = cohen.COHEN_FIG5C[t][1] + cohen.COHEN_FIG5B[t][0] * np.cos(theta)
        assert abs(omega3_max) < 100.0
