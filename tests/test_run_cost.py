"""No run that silently takes forever: simulate and simulate_sliding refuse, up front, a run
expected to take more than max_steps solver steps (issue 14)."""
from __future__ import annotations


import numpy as np
import pytest

from ttlib import DEFAULT_TOP
from ttlib.simulation import MAX_STEPS, expected_steps, simulate
from ttlib.sliding import simulate_sliding

TOP = DEFAULT_TOP
FAST = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 1e8])       # a typo: 1e8 rad/s instead of 100
T = np.linspace(0.0, 2.0, 201)


def test_a_spin_of_1e8_is_refused_at_once_naming_the_parameters_and_the_steps(monkeypatch):
    import ttlib.simulation.rolling
    import ttlib.sliding.runs

    def no_integration(*args, **kwargs):
        raise AssertionError("the run was integrated instead of refused up front")
    monkeypatch.setattr(ttlib.simulation.rolling, "solve", no_integration)
    monkeypatch.setattr(ttlib.sliding.runs, "solve", no_integration)
    with pytest.raises(ValueError, match=r"y0 and t_eval ask for about 1\.6e\+09 solver steps "
                                         r"\(spin \|omega\| = 1e\+08 rad/s over t_eval\[-1\] - t_eval\[0\] = 2 s\), "
                                         r"more than max_steps = 1e\+06"):
        simulate(TOP, FAST, T)
    with pytest.raises(ValueError, match=r"y0 and t_eval ask for about 1\.6e\+09 solver steps.*max_steps = 1e\+06"):
        simulate_sliding(TOP, FAST, T, 0.3)


def test_a_time_span_typo_is_refused():
    y0 = np.array([1.0, 0.0, 0.0, 2.0, 10.0, 60.0])
    with pytest.raises(ValueError, match=r"about 1\.[0-9]e\+07 solver steps .*over t_eval\[-1\] - t_eval\[0\] = 2e\+04 s"):
        simulate(TOP, y0, np.linspace(0.0, 2e4, 11))


def test_max_step_counts_in_the_estimate():
    y0 = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 10.0])
    with pytest.raises(ValueError, match=r"about 2e\+06 solver steps .*max_step = 1e-06 s"):
        simulate(TOP, y0, [0.0, 2.0], max_step=1e-6)


@pytest.mark.parametrize("bad", [0, -1.0, np.nan, True, "1e6"])
def test_bad_max_steps(bad):
    with pytest.raises(ValueError, match="max_steps must be a positive number"):
        simulate(TOP, [1.0, 0, 0, 0, 0, 10.0], [0.0, 0.1], max_steps=bad)


def test_a_larger_max_steps_lets_a_run_through():
    y0 = np.array([1.0, 0.0, 0.0, 2.0, 10.0, 60.0])
    t = np.linspace(0.0, 0.2, 5)
    n = expected_steps(TOP, y0, t)
    with pytest.raises(ValueError, match="more than max_steps = 10 "):
        simulate(TOP, y0, t, max_steps=10)
    assert simulate(TOP, y0, t, max_steps=2 * n).t[-1] == t[-1]
    assert n < MAX_STEPS


@pytest.mark.parametrize("y0, span", [
    ([1.0, 0.0, 0.0, 2.0, 10.0, 60.0], 1.0),     # a nutating spin
    ([1.0, 0.0, 0.0, 0.0, 0.0, 600.0], 0.2),     # fast spin
    ([0.3, 0.0, 0.0, 0.0, 0.0, 0.0], 1.0),       # a slow swing: the rate is sqrt(g/R)
    ([0.5, 0.0, 0.0, -12.0, 0.1, 0.0], 0.4),     # through the pole
])
def test_the_estimate_is_within_a_factor_2_of_the_solver_steps(y0, span):
    # independent: the number of steps DOP853 really took (12 evaluations a step)
    t = np.array([0.0, span])
    n = expected_steps(TOP, np.array(y0), t)
    actual = simulate(TOP, y0, t).nfev / 12
    assert n / 2 < actual < 2 * n
    actual_sliding = simulate_sliding(TOP, y0, t, 0.3).nfev / 12
    assert n / 4 < actual_sliding < 2 * n
