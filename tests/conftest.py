"""Shared hypothesis strategies: random physical tops and rolling states."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import Phase, settings, strategies as st

from ttlib import TippeTop

# derandomize and no example database: every run, local or CI, tests the same examples
settings.register_profile("default", deadline=None, max_examples=25, derandomize=True, database=None)
settings.load_profile("default")

#: no shrinking for long integrations (shrinking would rerun them for minutes);
#: a failing example is reported as drawn
SLOW_PHASES = (Phase.explicit, Phase.reuse, Phase.generate)


@st.composite
def tops(draw, alpha_max: float = 0.95) -> TippeTop:
    """A random tippe top: a few grams to half a kilogram, millimetres to decimetres.

    The box 0.05 <= alpha <= alpha_max, 0.2 <= I3/(m R^2) <= 0.7, 0.55 <= gamma <= 1.6: every
    top in it has an unfolded minimal surface (gamma < fold_gamma(alpha, k) and alpha < 1 + k,
    ttlib.atlas.folds; checked in tests/test_folds.py).  Properties that hold only for unfolded
    surfaces, or that integrate motions (a cost that grows with gamma and the spin), draw from
    it and say so; :func:`any_tops` draws from every admissible top.
    """
    m = draw(st.floats(0.005, 0.5))
    R = draw(st.floats(0.005, 0.1))
    alpha = draw(st.floats(0.05, alpha_max))
    k3 = draw(st.floats(0.2, 0.7))          # I3 = k3 m R^2
    gamma = draw(st.floats(0.55, 1.6))      # I1 = gamma I3 (>= I3/2)
    I3 = k3 * m * R**2
    return TippeTop(m=m, R=R, alpha=alpha, I1=gamma * I3, I3=I3)


@st.composite
def any_tops(draw) -> TippeTop:
    """A top from the whole space TippeTop accepts: alpha > 0, gamma = I1/I3 >= 1/2, any k = I3/(m R^2).

    Log-uniform over 0.02 <= alpha <= 5, 0.02 <= k <= 5, 1/2 <= gamma <= 50 (folded surfaces
    included, see ttlib.atlas.folds); m, R as in :func:`tops`.
    """
    m = draw(st.floats(0.005, 0.5))
    R = draw(st.floats(0.005, 0.1))
    alpha = float(np.exp(draw(st.floats(np.log(0.02), np.log(5.0)))))
    k = float(np.exp(draw(st.floats(np.log(0.02), np.log(5.0)))))
    gamma = float(np.exp(draw(st.floats(np.log(0.5), np.log(50.0)))))
    I3 = k * m * R**2
    return TippeTop(m=m, R=R, alpha=alpha, I1=gamma * I3, I3=I3)


@st.composite
def euler_states(draw, top: TippeTop, theta_margin: float = 0.05) -> np.ndarray:
    """A random Euler state away from the poles, rates in units of sqrt(g/R)."""
    w0 = np.sqrt(top.g / top.R)
    theta = draw(st.floats(theta_margin, np.pi - theta_margin))
    phi = draw(st.floats(-np.pi, np.pi))
    psi = draw(st.floats(-np.pi, np.pi))
    theta_dot = draw(st.floats(-2, 2)) * w0
    phi_dot = draw(st.floats(-4, 4)) * w0
    omega3 = draw(st.floats(-10, 10)) * w0
    return np.array([theta, phi, psi, theta_dot, phi_dot, omega3])


@pytest.hookimpl(tryfirst=True)      # before xdist turns the marks into node-id suffixes
def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist ``--dist loadgroup`` (scripts/run-tests.sh): the tests of a file that use a
    module-, package- or session-scoped fixture stay on one worker, so the fixture is computed once;
    every other test is free to go to whichever worker is idle."""
    for item in items:
        info = getattr(item, "_fixtureinfo", None)
        if info is None:
            continue
        scopes = {d.scope for defs in info.name2fixturedefs.values() for d in defs}
        if scopes & {"module", "package", "session"}:
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::", 1)[0]))


def pytest_configure(config):
    # registered by pytest-xdist too; here so that a run with -p no:xdist (one process) also knows it
    config.addinivalue_line("markers", "xdist_group(name): run on the worker of the group (pytest-xdist)")
