r"""The vertical spins of the sliding top: their λ, the thresholds λ± and the linearisation about them.

The sliding equations linearised about the spin at a pole in sympy
(:func:`symbolic_linearisation`), the complex 3×3 system, its eigenvalues and growth
rate, where a root crosses the imaginary axis (:func:`vertical_spin_crossings`), and the
thresholds λ± of the spins (the formulas: :mod:`ttlib.asymptotics`).
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from ..validation import check_mu, check_pole

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["symbolic_linearisation", "linearised_sliding_matrix", "linearised_sliding_eigenvalues",
           "pole_wobble_period", "growth_rate", "vertical_spin_lambda", "vertical_spin_lambda_threshold",
           "inverted_spin_threshold", "vertical_spin_state", "vertical_spin_crossings"]


# ----------------------------------------------------------------------------- linearisation
@lru_cache(maxsize=2)
def symbolic_linearisation(pole: int) -> tuple[sp.Matrix, sp.Matrix, dict[str, sp.Symbol]]:
    r"""The sliding equations linearised about the vertical spin at a pole, with sympy.

    State :math:`X = (e_x, e_y, \omega_x, \omega_y, v_x, v_y)` (horizontal
    components of :math:`\hat 3`, ω and :math:`v_{CM}`); :math:`\hat 3_z` and
    :math:`\omega_z` follow from :math:`|\hat 3| = 1` and
    :math:`\omega\cdot\hat 3 = \omega_3` (constant at first order, since
    :math:`\dot\omega_3 = (a\times F)\cdot\hat 3/I_3` is quadratic).  The
    equations are :math:`\dot{\hat 3} = \omega\times\hat 3`,
    :math:`I_1\dot\omega = a\times F - (I_3-I_1)(\dot\omega_3\hat 3 + \omega_3\dot{\hat 3})`,
    :math:`m\dot v = F_{xy}`, with :math:`F = g_n(\hat z - \mu v_A)`,
    :math:`v_A = v + \omega\times a`, :math:`v_z = -R\alpha(\omega\times\hat 3)_z`,
    and :math:`g_n = mg` (:math:`g_n - mg = m\ddot s_z` is quadratic at the pole).
    The result is cached per pole.

    Parameters
    ----------
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    J : sympy.Matrix, shape (6, 6)
        The real Jacobian :math:`\partial\dot X/\partial X` at X = 0.
    M : sympy.Matrix, shape (3, 3)
        The same system in the complex variables :math:`e_x+ie_y`,
        :math:`\omega_x+i\omega_y`, :math:`v_x+iv_y` (J is built of 2×2 blocks
        :math:`[[a, -b], [b, a]]`, i.e. :math:`a+ib`; checked).
    symbols : dict
        ``m, R, alpha, I1, I3, g, mu, omega3``.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.
    """
    pole = check_pole(pole)
    m, R, al, I1, I3, g, mu = sp.symbols("m R alpha I_1 I_3 g mu", positive=True)
    w3 = sp.Symbol("omega_3", real=True)
    ex, ey, wx, wy, vx, vy = X = sp.symbols("e_x e_y omega_x omega_y v_x v_y", real=True)
    ez = pole * sp.sqrt(1 - ex**2 - ey**2)
    e3 = sp.Matrix([ex, ey, ez])
    Z = sp.Matrix([0, 0, 1])
    om = sp.Matrix([wx, wy, (w3 - wx * ex - wy * ey) / ez])
    a = R * (al * e3 - Z)
    e3d = om.cross(e3)
    v = sp.Matrix([vx, vy, -R * al * e3d[2]])
    vA = v + om.cross(a)
    F = m * g * (Z - mu * vA)
    T = a.cross(F)
    w3d = T.dot(e3) / I3
    omd = (T - (I3 - I1) * (w3d * e3 + w3 * e3d)) / I1
    rhs = sp.Matrix([e3d[0], e3d[1], omd[0], omd[1], F[0] / m, F[1] / m])
    J = sp.simplify(rhs.jacobian(X).subs({x: 0 for x in X}))
    for j in range(3):
        for k in range(3):
            if sp.simplify(J[2 * j, 2 * k] - J[2 * j + 1, 2 * k + 1]) != 0 or \
                    sp.simplify(J[2 * j, 2 * k + 1] + J[2 * j + 1, 2 * k]) != 0:  # pragma: no cover
                raise RuntimeError("the linearisation is not rotation invariant")
    M = sp.Matrix(3, 3, lambda j, k: sp.simplify(J[2 * j, 2 * k] + sp.I * J[2 * j + 1, 2 * k]))
    names = dict(m=m, R=R, alpha=al, I1=I1, I3=I3, g=g, mu=mu, omega3=w3)
    return J, M, names


@lru_cache(maxsize=2)
def _matrix_coefficients(pole: int):
    r"""Functions of the parameters giving :math:`M_0, M_1, M_2` with :math:`M = M_0 + M_1\omega_3 + M_2\omega_3^2`."""
    _, M, s = symbolic_linearisation(pole)
    w = s["omega3"]
    polys = [sp.Poly(sp.expand(e), w) for e in M]
    if max(p.degree() for p in polys) > 2:  # pragma: no cover - a property of the derivation
        raise RuntimeError("the linearisation is not quadratic in omega3")
    coeff = [sp.Matrix(3, 3, [p.coeff_monomial(w**k) for p in polys]) for k in range(3)]
    args = [s[k] for k in ("m", "R", "alpha", "I1", "I3", "g", "mu")]
    return [sp.lambdify(args, c, "numpy") for c in coeff]


def linearised_sliding_matrix(top: "TippeTop", omega3: ArrayLike, pole: int, mu: float) -> NDArray:
    r"""The complex 3×3 matrix M of the linearisation about a vertical spin, vectorised over ω3.

    :math:`\dot\xi = M\xi` for :math:`\xi = (e_x+ie_y, \omega_x+i\omega_y, v_x+iv_y)`
    (:func:`symbolic_linearisation`); M is quadratic in ω3 and is evaluated as
    :math:`M_0 + M_1\omega_3 + M_2\omega_3^2`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape S
        Spin :math:`\omega\cdot\hat 3` [rad/s].
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    ndarray, shape S + (3, 3), complex
        M [1/s, with the units of ξ's components].

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1, ``mu`` is not a finite non-negative number,
        or ``omega3`` is not finite.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> linearised_sliding_matrix(top, [10.0, 20.0], +1, 0.3).shape
    (2, 3, 3)
    """
    pole = check_pole(pole)
    mu = check_mu(mu)
    w = np.asarray(omega3, dtype=float)[..., None, None]
    if not np.all(np.isfinite(w)):
        raise ValueError("omega3 must be finite")
    M0, M1, M2 = (np.array(f(top.m, top.R, top.alpha, top.I1, top.I3, top.g, mu), dtype=complex)
                  for f in _matrix_coefficients(pole))
    return M0 + M1 * w + M2 * w**2


def linearised_sliding_eigenvalues(top: "TippeTop", omega3: ArrayLike, pole: int, mu: float) -> NDArray:
    r"""Eigenvalues [1/s] of the linearised sliding top at a vertical spin, sorted by real part (largest first).

    The real 6-dimensional system has these three and their complex
    conjugates.  The spin is asymptotically stable (linearly) if all real
    parts are negative.  Vectorised over ``omega3``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape S
        Spin :math:`\omega\cdot\hat 3` [rad/s].
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    ndarray, shape S + (3,), complex
        The eigenvalues of :func:`linearised_sliding_matrix` [1/s].

    Raises
    ------
    ValueError
        As :func:`linearised_sliding_matrix`.

    Examples
    --------
    A fast inverted spin, :math:`|\lambda| > \lambda_-`, is asymptotically stable:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> ev = linearised_sliding_eigenvalues(top, 50.0, -1, 0.3)
    >>> abs(float(vertical_spin_lambda(top, 50.0, -1))) > inverted_spin_threshold(top)
    True
    >>> bool(np.all(ev.real < 0)), bool(np.all(np.diff(ev.real) <= 0))
    (True, True)
    """
    ev = np.linalg.eigvals(linearised_sliding_matrix(top, omega3, pole, mu))
    return np.take_along_axis(ev, np.argsort(-ev.real, axis=-1), axis=-1)


def growth_rate(top: "TippeTop", omega3: ArrayLike, pole: int, mu: float) -> NDArray:
    r"""The largest real part of the eigenvalues [1/s] (negative: asymptotically stable), vectorised over ω3.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape S
        Spin :math:`\omega\cdot\hat 3` [rad/s].
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    ndarray, shape S
        :math:`\max\operatorname{Re}s` over :func:`linearised_sliding_eigenvalues` [1/s].

    Raises
    ------
    ValueError
        As :func:`linearised_sliding_matrix`.

    Examples
    --------
    It changes sign where :math:`|\lambda|` crosses :math:`\lambda_+`
    (:func:`vertical_spin_lambda_threshold`), i.e. at
    :math:`\omega_3 = \lambda_+/((1-\alpha)I_3)`: the spin at θ = 0 is stable below and
    unstable above, for any μ > 0.

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> w = vertical_spin_lambda_threshold(top, +1) / ((1 - top.alpha) * top.I3)
    >>> [bool(x < 0) for x in growth_rate(top, [0.9 * w, 1.1 * w], +1, 0.3)]
    [True, False]
    >>> [bool(x < 0) for x in growth_rate(top, [0.9 * w, 1.1 * w], +1, 0.05)]
    [True, False]
    """
    return linearised_sliding_eigenvalues(top, omega3, pole, mu)[..., 0].real


def pole_wobble_period(top: "TippeTop", omega3: float, pole: int, mu: float) -> float:
    r"""Period [s] of the wobble of θ(t) near a stable vertical spin: the beat of its two slowest-decaying modes.

    Near the pole, :math:`\theta \approx |e_x + ie_y|` and
    :math:`e_x + ie_y \approx \sum_k c_k e^{s_k t}` over the eigenvalues of
    :func:`linearised_sliding_eigenvalues`; once the fastest-decaying mode has
    died out, :math:`|e_x+ie_y|` oscillates with the beat period
    :math:`2\pi/|\operatorname{Im}s_1 - \operatorname{Im}s_2|` of the two modes with
    the largest real parts.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : float
        Spin :math:`\omega\cdot\hat 3` [rad/s].
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    float
        The beat period [s] (``inf`` if the two imaginary parts coincide).

    Raises
    ------
    ValueError
        As :func:`linearised_sliding_matrix`.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> f"{pole_wobble_period(top, 13.7, +1, 0.3):.4g}"
    '0.2179'
    """
    ev = linearised_sliding_eigenvalues(top, float(omega3), pole, mu)
    return float(2.0 * np.pi / abs(ev[0].imag - ev[1].imag))


# ----------------------------------------------------------------------------- vertical spins
def vertical_spin_lambda(top: "TippeTop", omega3: ArrayLike, pole: int) -> NDArray:
    r"""Jellett's λ [kg m²/s] of the vertical spin with spin ω3 at a pole: :math:`\lambda = -(\alpha - \sigma)I_3\omega_3`.

    θ = 0 (``pole=+1``, σ = 1): :math:`(1-\alpha)I_3\omega_3`; θ = π
    (``pole=-1``, σ = −1): :math:`-(1+\alpha)I_3\omega_3`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like
        Spin :math:`\omega\cdot\hat 3` [rad/s], any shape.
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).

    Returns
    -------
    ndarray, shape of ``omega3``
        λ [kg m²/s].

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    Examples
    --------
    It agrees with :func:`ttlib.integrals.integrals` at θ = 0:

    >>> import numpy as np
    >>> from ttlib.integrals import integrals
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> bool(np.isclose(vertical_spin_lambda(top, 100.0, +1), integrals(top, 0.0, 0.0, 0.0, 100.0)[1]))
    True
    """
    pole = check_pole(pole)
    return -(top.alpha - pole) * top.I3 * np.asarray(omega3, dtype=float)


def vertical_spin_lambda_threshold(top: "TippeTop", pole: int) -> float:
    r"""The |λ| [kg m²/s] at which the vertical spin at a pole changes stability.

    .. math::

       \lambda_+ &= \sqrt{\frac{mgR\alpha I_3(1-\alpha)^4}{\gamma-1+\alpha}}\quad(\theta = 0,\ \text{stable below}),\\
       \lambda_- &= \sqrt{\frac{mgR\alpha I_3(1+\alpha)^4}{1+\alpha-\gamma}}\quad(\theta = \pi,\ \text{stable above}).

    ``inf`` where the denominator is not positive (no change of stability:
    θ = 0 stable for every spin if γ ≤ 1 − α, θ = π unstable for every spin if
    γ ≥ 1 + α).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).

    Returns
    -------
    float
        :math:`\lambda_+` or :math:`\lambda_-` [kg m²/s], or ``inf``.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    See Also
    --------
    ttlib.stability.vertical_spin_threshold : The rolling top's threshold, a spin in rad/s.

    Examples
    --------
    They are the ends of the tumbling branch (:func:`tumbling_states` at θ = 0 and π):

    >>> import numpy as np
    >>> from ttlib.asymptotics import tumbling_states
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam_p, lam_m = vertical_spin_lambda_threshold(top, +1), vertical_spin_lambda_threshold(top, -1)
    >>> f"{lam_p:.6g} {lam_m:.6g}"
    '6.1389e-05 0.000172876'
    >>> bool(np.allclose(tumbling_states(top, [0.0, np.pi])[2], [lam_p, lam_m]))
    True
    """
    pole = check_pole(pole)
    den = top.gamma - 1.0 + top.alpha if pole == 1 else 1.0 + top.alpha - top.gamma
    if den <= 0.0:
        return float(np.inf)
    return float(np.sqrt(top.mgR * top.alpha * top.I3 * (1.0 - pole * top.alpha) ** 4 / den))


def inverted_spin_threshold(top: "TippeTop") -> float:
    r"""Rutstam's threshold :math:`\lambda_-` [kg m²/s] above which the inverted spin (θ = π) is stable.

    :math:`\lambda_- = \sqrt{mgR\alpha I_3(1+\alpha)^4/(1+\alpha-\gamma)}`, i.e.
    :func:`vertical_spin_lambda_threshold` at ``pole=-1``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.

    Returns
    -------
    float
        :math:`\lambda_-` [kg m²/s]; ``inf`` if γ ≥ 1 + α.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> inverted_spin_threshold(top) == vertical_spin_lambda_threshold(top, -1)
    True
    """
    return vertical_spin_lambda_threshold(top, -1)


def vertical_spin_state(top: "TippeTop", pole: int, lam: float, tilt: float) -> NDArray:
    r"""An Euler state near the vertical spin with Jellett's integral λ, tilted by ``tilt`` [rad].

    θ = tilt (``pole=+1``) or π − tilt (``pole=-1``), :math:`\dot\theta = \dot\varphi = 0`,
    and ω3 chosen so that :math:`\lambda = -(\alpha-\cos\theta)I_3\omega_3` is the given value.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    lam : float
        Jellett's integral λ [kg m²/s].
    tilt : float
        Distance of the axis from the pole [rad], ``0 < tilt < pi/2``.

    Returns
    -------
    ndarray, shape (6,)
        :math:`(\theta, 0, 0, 0, 0, \omega_3)` [rad, rad/s].

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1, ``tilt`` is not in (0, π/2), or
        :math:`\alpha = \cos\theta` at that tilt (λ does not fix ω3).

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.integrals import integrals
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> y = vertical_spin_state(top, -1, 3e-4, 0.01)
    >>> bool(np.isclose(y[0], np.pi - 0.01)), bool(np.isclose(integrals(top, y[0], 0, 0, y[5])[1], 3e-4))
    (True, True)
    """
    pole = check_pole(pole)
    tilt = float(tilt)
    if not 0.0 < tilt < np.pi / 2:
        raise ValueError(f"tilt must lie in (0, pi/2), got {tilt!r}")
    theta = tilt if pole == 1 else np.pi - tilt
    A = top.alpha - np.cos(theta)
    if A == 0.0:
        raise ValueError("at this tilt alpha = cos(theta): lambda does not fix omega3")
    return np.array([theta, 0.0, 0.0, 0.0, 0.0, -float(lam) / (A * top.I3)])


@lru_cache(maxsize=None)
def vertical_spin_crossings(pole: int) -> dict:
    r"""Where a root of the linearised sliding top at ``pole`` crosses the imaginary axis, in sympy.

    Solves :math:`\det(i\varpi - M) = 0` (real and imaginary parts, M of
    :func:`symbolic_linearisation`) for :math:`\varpi \ne 0` and ω3, and returns
    :math:`\lambda^2 = ((\alpha - \sigma) I_3\omega_3)^2` there, σ = ``pole``, with the closed form

    .. math::

       \lambda^2 = \frac{\sigma\,mgR\alpha I_3(1-\sigma\alpha)^4}{\gamma - 1 + \sigma\alpha}

    (:func:`vertical_spin_lambda_threshold` squared).  The result is cached per pole.

    Parameters
    ----------
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).

    Returns
    -------
    dict
        ``"varpi"``: the crossing frequency of the first solution [1/s]; ``"lam2"``: λ² at the
        crossing (one value for all solutions) [kg² m⁴/s²]; ``"closed"``: the closed form;
        ``"symbols"``: those of :func:`symbolic_linearisation`.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.
    """
    pole = check_pole(pole)
    _, M, sym = symbolic_linearisation(pole)
    s_ = sp.Symbol("s")
    varpi = sp.Symbol("varpi", real=True)
    p = M.charpoly(s_).as_expr()
    re, im = sp.expand(p.subs(s_, sp.I * varpi)).as_real_imag()
    sols = [so for so in sp.solve([re, im], [varpi, sym["omega3"]], dict=True) if so[varpi] != 0]
    lam2 = {sp.factor(sp.simplify((-(sym["alpha"] - pole) * sym["I3"] * so[sym["omega3"]]) ** 2)) for so in sols}
    if len(lam2) != 1:
        raise RuntimeError(f"expected one crossing lambda^2 at pole {pole}, got {lam2}")
    closed = (sym["m"] * sym["g"] * sym["R"] * sym["alpha"] * sym["I3"] * (1 - pole * sym["alpha"]) ** 4
              / (sym["I1"] / sym["I3"] - 1 + pole * sym["alpha"]) * pole)
    return {"varpi": sp.simplify(sols[0][varpi]), "lam2": lam2.pop(), "closed": closed, "symbols": sym}
