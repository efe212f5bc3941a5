"""The equations of motion: vector form, coordinate form, the symbolic derivation, the contact force."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, strategies as st

from ttlib import DEFAULT_TOP, euler_to_vector, vector_to_euler
from ttlib import equations
from ttlib import symbolic as S
from ttlib.equations import rolling_kernel
from ttlib.kinematics import moving_frame

from conftest import any_tops, euler_states


@given(st.data())
def test_conversions_round_trip(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    back = vector_to_euler(euler_to_vector(y), psi=y[2])
    wrap = lambda x: (x + np.pi) % (2 * np.pi) - np.pi  # noqa: E731
    assert np.allclose(back[[0, 3, 4, 5]], y[[0, 3, 4, 5]], rtol=1e-10, atol=1e-9)
    assert abs(wrap(back[1] - y[1])) < 1e-12


def test_frame_is_the_papers():
    th, ph = 0.8, -1.1
    e1, e2, e3 = moving_frame(th, ph)
    assert np.allclose(np.cross(e3, e1), e2)              # right-handed
    assert abs(e2[2]) < 1e-15                             # e2 horizontal
    assert np.allclose(-np.sin(th) * e1 + np.cos(th) * e3, [0, 0, 1])   # z = -sin e1 + cos e3


@given(st.data())
def test_vector_and_euler_forms_agree(data):
    """d/dt of the vector state computed by the chain rule from euler_rhs equals vector_rhs."""
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    dy = equations.euler_rhs(top, 0.0, y)
    th, ph, _, thd, phd, w3 = y
    e1, e2, e3 = moving_frame(th, ph)
    s, c = np.sin(th), np.cos(th)
    # d e_i/dt from omega_ref = phi_dot z + theta_dot e2
    zhat = np.array([0.0, 0.0, 1.0])
    wref = phd * zhat + thd * e2
    de1, de2, de3 = np.cross(wref, e1), np.cross(wref, e2), np.cross(wref, e3)
    thdd, phdd, w3d = dy[3], dy[4], dy[5]
    omega_dot = (-(phdd * s + phd * c * thd) * e1 - phd * s * de1 + thdd * e2 + thd * de2
                 + w3d * e3 + w3 * de3)
    vec = equations.vector_rhs(top, 0.0, euler_to_vector(y))
    scale = np.linalg.norm(omega_dot) + np.linalg.norm(vec[:3]) + 1.0
    assert np.allclose(vec[:3], omega_dot, atol=1e-11 * scale, rtol=0)
    assert np.allclose(vec[3:], de3, atol=1e-12 * (1 + np.linalg.norm(de3)))


@given(st.data())
def test_vectorised_rhs_matches_scalar_calls(data):
    top = data.draw(any_tops())
    ys = np.array([data.draw(euler_states(top)) for _ in range(4)]).T
    batch = equations.euler_rhs(top, 0.0, ys)
    single = np.array([equations.euler_rhs(top, 0.0, ys[:, i]) for i in range(4)]).T
    assert np.allclose(batch, single, rtol=1e-14, atol=0)
    vb = equations.vector_rhs(top, 0.0, euler_to_vector(ys))
    vs = np.array([equations.vector_rhs(top, 0.0, euler_to_vector(ys[:, i])) for i in range(4)]).T
    assert np.allclose(vb, vs, rtol=1e-13, atol=1e-13 * np.abs(vs).max())


@given(st.data())
def test_fast_kernel_matches_linear_algebra(data):
    top = data.draw(any_tops())
    y = data.draw(euler_states(top))
    x = np.concatenate([euler_to_vector(y), [0.3, -0.2, 0.1]])
    k = np.array(rolling_kernel(top)(x))
    ref = equations.vector_rhs(top, 0.0, x[:6])
    assert np.allclose(k[:6], ref, rtol=1e-11, atol=1e-11 * np.abs(ref).max())
    assert np.allclose(k[6:9], np.cross(x[:3], x[6:9]))


def test_vector_rhs_regular_at_the_poles():
    top = DEFAULT_TOP
    for th in (0.0, np.pi):
        y = euler_to_vector([th, 0.0, 0.0, 0.0, 0.0, 150.0])
        dy = equations.vector_rhs(top, 0.0, y)
        assert np.all(np.isfinite(dy))
        # an exactly vertical spin is an equilibrium of the axis and the spin
        assert np.allclose(dy, 0.0, atol=1e-12)


def test_euler_rhs_refuses_the_poles():
    with pytest.raises(ValueError, match="singular at theta = 0 and theta = pi"):
        equations.euler_rhs(DEFAULT_TOP, 0.0, [0.0, 0, 0, 0.1, 0, 100])
    with pytest.raises(ValueError, match="singular"):
        equations.euler_rhs(DEFAULT_TOP, 0.0, [np.pi, 0, 0, 0.1, 0, 100])


def test_vector_to_euler_refuses_the_poles():
    with pytest.raises(ValueError, match="singular at theta = 0 and theta = pi"):
        vector_to_euler([0, 0, 10.0, 0, 0, 1.0])


@pytest.mark.parametrize("bad", [np.zeros(5), np.zeros((7, 2)), [np.nan] * 6, 3.0])
def test_malformed_states_rejected(bad):
    with pytest.raises(ValueError, match=r"^y must"):
        equations.vector_rhs(DEFAULT_TOP, 0.0, bad)
    with pytest.raises(ValueError, match=r"^y must"):
        equations.euler_rhs(DEFAULT_TOP, 0.0, bad)


def test_euler_equations_match_the_symbolic_derivation_numerically():
    """The hand-coded coordinate equations equal the sympy solution of the vector equations."""
    acc = S.euler_accelerations()
    th, thd, phd, w3 = acc["symbols"]
    top = DEFAULT_TOP
    params = {S.m: top.m, S.R: top.R, S.alpha: top.alpha, S.I1: top.I1, S.I3: top.I3, S.g: top.g}
    fns = {k: sp.lambdify((th, thd, phd, w3), acc[k].subs(params), "numpy")
           for k in ("theta_ddot", "phi_ddot", "omega3_dot")}
    rng = np.random.default_rng(1)
    for _ in range(50):
        y = np.array([rng.uniform(0.05, 3.1), 0, 0, *rng.normal(0, 20, 3)])
        dy = equations.euler_rhs(top, 0.0, y)
        args = (y[0], y[3], y[4], y[5])
        assert np.isclose(dy[3], fns["theta_ddot"](*args), rtol=1e-12, atol=1e-9)
        assert np.isclose(dy[4], fns["phi_ddot"](*args), rtol=1e-12, atol=1e-9)
        assert np.isclose(dy[5], fns["omega3_dot"](*args), rtol=1e-12, atol=1e-9)


def test_papers_coordinate_equations_are_correct_as_printed():
    """Both the component equations and the solved ones of the paper equal the derivation."""
    derived = S.vector_equation_components()
    printed = S.paper_component_equations()
    for d, p in zip(derived, printed):
        assert sp.simplify(d - p) == 0
    acc, pap = S.euler_accelerations(), S.paper_euler_accelerations()
    for k in ("theta_ddot", "phi_ddot", "omega3_dot"):
        assert sp.simplify(acc[k] - pap[k]) == 0


def test_a_wrong_transcription_would_be_caught():
    """Guard against a vacuous comparison: perturbing one printed term breaks the identity."""
    acc, pap = S.euler_accelerations(), S.paper_euler_accelerations()
    assert sp.simplify(acc["theta_ddot"] - 1.0001 * pap["theta_ddot"]) != 0
