r"""Asymptotic states of the sliding tippe top and their stability.

The rolling-and-sliding top of :mod:`ttlib.sliding` (friction
:math:`F_f = -\mu g_n v_A`) loses energy, :math:`\dot E = -\mu g_n|v_A|^2`,
while Jellett's :math:`\lambda = -L\cdot a/R` is conserved.  Its asymptotic
states are the *gliding-free* motions, :math:`v_A \equiv 0`, on which the
friction does no work: the vertical spins at θ = 0 and θ = π, and the
tumbling precessions in between, with the centre of mass at rest
(:math:`v_{CM} = -\omega\times a = 0`, so :math:`\omega\parallel a`, the normal
force is :math:`mg` and the reaction vertical).

Tumbling states
    :math:`\omega = k(\alpha\hat 3 - \hat z)` gives :math:`\dot\psi = -\alpha\dot\varphi`,
    :math:`\omega_3 = \dot\varphi(\cos\theta - \alpha)`; the torque balance
    :math:`\dot\varphi\,\hat z\times L = a\times mg\hat z` gives

    .. math::

       \dot\varphi^2 = \frac{mgR\alpha}{I_3(\alpha + (\gamma-1)\cos\theta)},\qquad
       \lambda = \dot\varphi\,[I_1\sin^2\theta + I_3(\alpha-\cos\theta)^2].

Vertical spins
    Linearising the sliding equations about :math:`\hat 3 = \pm\hat z`,
    :math:`\omega = \omega_3\hat 3` (:func:`symbolic_linearisation`; the normal
    force is :math:`mg` to first order) gives, in the complex variables
    :math:`e_x + ie_y`, :math:`\omega_x + i\omega_y`, :math:`v_x + iv_y`, a
    3×3 complex system.  A root crosses the imaginary axis only at
    :math:`\lambda^2 = \lambda_\pm^2`,

    .. math::

       \lambda_{+}^2 = \frac{mgR\alpha I_3(1-\alpha)^4}{\gamma - (1-\alpha)}\ (\theta = 0),\qquad
       \lambda_{-}^2 = \frac{mgR\alpha I_3(1+\alpha)^4}{(1+\alpha) - \gamma}\ (\theta = \pi),

    for every μ > 0: the ends of the tumbling branch.  For
    :math:`1-\alpha<\gamma<1+\alpha` the spin at θ = 0 is asymptotically stable
    for :math:`|\lambda| < \lambda_+` and unstable above; the inverted spin is
    asymptotically stable for :math:`|\lambda| > \lambda_-` and unstable below
    (Ebenfeld and Scheck 1995; Bou-Rabee, Marsden and Romero 2004; Rutstam).
    In this library's normalisation :math:`\lambda = -L\cdot a/R`; with the
    paper's :math:`-L\cdot a` the thresholds carry :math:`R^3` instead of R.

Stability of the tumbling states
    :func:`tumbling_eigenvalues` linearises the sliding equations about a
    tumbling state in the frame rotating with it.  Numerically (tested over
    random tops, not proved) a tumbling state is asymptotically stable where
    λ(θ) increases along the branch and unstable where it decreases.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from .integrals import integrals
from .stability import tumbling_rates
from .validation import check_mu, check_pole

if TYPE_CHECKING:  # pragma: no cover
    from .sliding import SlidingTrajectory
    from .top import TippeTop

__all__ = ["symbolic_linearisation", "linearised_sliding_matrix", "linearised_sliding_eigenvalues",
           "pole_wobble_period", "growth_rate", "perturbed_vertical_spins", "final_inclinations",
           "vertical_spin_lambda", "vertical_spin_lambda_threshold", "inverted_spin_threshold",
           "tumbling_states", "tumbling_inclination", "tumbling_eigenvalues", "tumbling_growth_rate", "asymptotic_inclination", "vertical_spin_state",
           "sliding_conservation_identities", "tumbling_symbolic", "vertical_spin_crossings"]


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


# ----------------------------------------------------------------------------- tumbling states
def tumbling_states(top: "TippeTop", theta: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""The gliding-free precessions (centre of mass at rest, ω ∥ a) at inclination θ.

    .. math::

       \dot\varphi &= \sqrt{\frac{mgR\alpha}{I_3(\alpha+(\gamma-1)\cos\theta)}},\qquad
       \omega_3 = \dot\varphi(\cos\theta-\alpha),\\
       \lambda &= \dot\varphi\,[I_1\sin^2\theta + I_3(\alpha-\cos\theta)^2],

    with :math:`\dot\psi = -\alpha\dot\varphi`, :math:`\dot\theta = 0` (the branch
    φ̇ > 0, λ > 0; the mirror branch has all signs reversed).  These are the
    rolling tumbling motions: φ̇ and ω3 from :func:`ttlib.stability.tumbling_rates`
    (its domain θ ∈ [0, π] and error policy), λ from
    :func:`ttlib.integrals.integrals`.  Vectorised.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations θ [rad], any shape, in [0, π].

    Returns
    -------
    phi_dot, omega3 : ndarray
        [rad/s], the shape of ``theta``; ``nan`` where
        :math:`\alpha + (\gamma-1)\cos\theta \le 0` (no such state).
    lam : ndarray
        [kg m²/s].

    Raises
    ------
    ValueError
        If a θ is not finite or lies outside [0, π].

    Examples
    --------
    λ agrees with the closed form above:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> th = np.array([0.5, 2.0])
    >>> phi_dot, omega3, lam = tumbling_states(top, th)
    >>> closed = phi_dot * (top.I1 * np.sin(th) ** 2 + top.I3 * (top.alpha - np.cos(th)) ** 2)
    >>> bool(np.allclose(lam, closed))
    True
    """
    th = np.asarray(theta, dtype=float)
    phid, w3 = tumbling_rates(top, th)
    _, lam, _ = integrals(top, th, 0.0, phid, w3)
    return phid, w3, lam


#: number of neutral directions of a tumbling state in the rotating frame (see :func:`tumbling_eigenvalues`)
TUMBLING_NEUTRAL = 3


def tumbling_eigenvalues(top: "TippeTop", theta: float, mu: float, rel_step: float = 1e-7) -> NDArray:
    r"""Eigenvalues [1/s] of the sliding top linearised about the tumbling state at θ, neutral ones removed.

    In the frame rotating with :math:`\dot\varphi` about :math:`\hat z` the tumbling state
    (:func:`tumbling_states`) is an equilibrium of the sliding equations for
    :math:`X = (\omega, \hat 3, v_{xy})` (8 components, :math:`\hat 3` in
    :math:`\mathbb R^3`): :math:`\dot X = f(X) - \dot\varphi\,\hat z\times X` componentwise,
    f the sliding kernel (:func:`ttlib.sliding.sliding_kernel`, exact normal force).
    Its Jacobian, by central differences with steps ``rel_step`` times the
    natural scales, has ``TUMBLING_NEUTRAL`` = 3 eigenvalues zero to
    difference accuracy: :math:`|\hat 3|` (conserved by the flow), the angle
    about :math:`\hat z` and the position along the family of tumbling states
    (λ is conserved; a Jordan pair with the angle).  The other five decide
    the stability.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : float
        Inclination of the tumbling state [rad], ``0 < theta < pi``.
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    rel_step : float, optional
        Relative step of the central differences [-]; default 1e-7.

    Returns
    -------
    ndarray, shape (5,), complex
        Sorted by real part, largest first.

    Raises
    ------
    ValueError
        If ``mu`` is not a finite non-negative number, θ is outside (0, π), or no
        tumbling state exists at θ.

    Examples
    --------
    On the default top λ(θ) increases along the branch, and the tumbling states
    are asymptotically stable:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> ev = tumbling_eigenvalues(top, 2.0, 0.3)
    >>> ev.shape, bool(np.all(ev.real < 0))
    ((5,), True)
    """
    from .kinematics import euler_to_vector
    from .sliding import sliding_kernel
    mu = check_mu(mu)
    theta = float(theta)
    if not 0.0 < theta < np.pi:
        raise ValueError(f"theta must lie strictly between 0 and pi, got {theta!r}")
    phid, w3, _ = tumbling_states(top, theta)
    if not np.isfinite(phid):
        raise ValueError("there is no tumbling state at this theta (alpha + (gamma - 1) cos theta <= 0)")
    phid = float(phid)
    x0 = euler_to_vector(np.array([theta, 0.0, 0.0, 0.0, phid, float(w3)]))
    X0 = np.concatenate([x0, [0.0, 0.0]])
    f = sliding_kernel(top, mu)

    def zcross(u):
        return np.array([-u[1], u[0], 0.0])

    def rhs(X):
        d = f(np.concatenate([X[:3], X[3:6], [1.0, 0.0, 0.0, 0.0, 0.0], X[6:8]]))[0]
        dw = np.asarray(d[:3]) - phid * zcross(X[:3])
        de = np.asarray(d[3:6]) - phid * zcross(X[3:6])
        dv = np.asarray(d[11:13]) - phid * zcross(np.r_[X[6:8], 0.0])[:2]
        return np.concatenate([dw, de, dv])

    w_scale = np.abs(x0[:3]).max()
    steps = rel_step * np.r_[np.full(3, w_scale), np.ones(3), np.full(2, top.R * w_scale)]
    J = np.empty((8, 8))
    for k in range(8):
        e = np.zeros(8)
        e[k] = steps[k]
        J[:, k] = (rhs(X0 + e) - rhs(X0 - e)) / (2 * steps[k])
    ev = np.linalg.eigvals(J)
    ev = ev[np.argsort(np.abs(ev))][TUMBLING_NEUTRAL:]
    return ev[np.argsort(-ev.real)]


def tumbling_growth_rate(top: "TippeTop", theta: ArrayLike, mu: float) -> NDArray:
    """The largest real part [1/s] of :func:`tumbling_eigenvalues` (negative: asymptotically stable), vectorised over θ.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    theta : array_like
        Inclinations [rad], any shape, each in (0, π).
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.

    Returns
    -------
    float or ndarray
        [1/s], the shape of ``theta`` (a float for a scalar θ).

    Raises
    ------
    ValueError
        As :func:`tumbling_eigenvalues`, for any θ.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> [bool(x < 0) for x in tumbling_growth_rate(top, [1.0, 2.0], 0.3)]
    [True, True]
    """
    th = np.asarray(theta, dtype=float)
    out = np.array([tumbling_eigenvalues(top, x, mu)[0].real for x in th.reshape(-1)]).reshape(th.shape)
    return out[()] if out.ndim == 0 else out


def _check_inverting(top: "TippeTop") -> None:
    if not 1.0 - top.alpha < top.gamma < 1.0 + top.alpha:
        raise ValueError(f"the top must satisfy 1 - alpha < gamma < 1 + alpha (gamma = {top.gamma:.6g}, "
                         f"alpha = {top.alpha:.6g}) for the tumbling branch to join both poles")


def tumbling_inclination(top: "TippeTop", lam: float) -> float:
    r"""The θ [rad] of the tumbling state with Jellett's integral |λ| (:func:`tumbling_states`).

    Requires :math:`1-\alpha<\gamma<1+\alpha` and :math:`\lambda_+ < |\lambda| < \lambda_-`,
    and λ(θ) increasing on (0, π) (checked on a grid of 2001 points); solved with
    ``brentq`` to full precision.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    lam : float
        Jellett's integral λ [kg m²/s] (its sign is irrelevant).

    Returns
    -------
    float
        θ [rad] in (0, π).

    Raises
    ------
    ValueError
        If γ is outside (1 − α, 1 + α), |λ| outside (λ+, λ−), or λ(θ) not monotonic.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> th = tumbling_inclination(top, 1e-4)
    >>> f"{th:.6g}", bool(np.isclose(tumbling_states(top, th)[2], 1e-4, rtol=1e-12))
    ('1.28777', True)
    >>> tumbling_inclination(top, 1e-3)
    Traceback (most recent call last):
        ...
    ValueError: |lam| = 0.001 is outside (6.1389e-05, 0.000172876): no tumbling state
    """
    _check_inverting(top)
    lam = abs(float(lam))
    lo, hi = vertical_spin_lambda_threshold(top, 1), vertical_spin_lambda_threshold(top, -1)
    if not lo < lam < hi:
        raise ValueError(f"|lam| = {lam:.6g} is outside ({lo:.6g}, {hi:.6g}): no tumbling state")
    grid = np.linspace(0.0, np.pi, 2001)
    if np.any(np.diff(tumbling_states(top, grid)[2]) <= 0):
        raise ValueError("lambda(theta) of the tumbling branch is not increasing for this top")
    return float(brentq(lambda th: float(tumbling_states(top, th)[2]) - lam, 0.0, np.pi, xtol=1e-15, rtol=1e-15))


def asymptotic_inclination(top: "TippeTop", lam: ArrayLike) -> NDArray:
    r"""The θ [rad] of the stable asymptotic state for Jellett's integral λ (1 − α < γ < 1 + α), vectorised.

    0 if :math:`|\lambda| \le \lambda_+`, π if :math:`|\lambda| \ge \lambda_-`, else the
    tumbling inclination (:func:`tumbling_inclination`, one root search per value).

    Parameters
    ----------
    top : TippeTop
        The top's parameters, with :math:`1-\alpha<\gamma<1+\alpha`.
    lam : array_like
        Jellett's integral λ [kg m²/s], any shape.

    Returns
    -------
    float or ndarray
        θ [rad] in [0, π], the shape of ``lam`` (a float for a scalar λ).

    Raises
    ------
    ValueError
        If γ is outside (1 − α, 1 + α), a λ is not finite, or λ(θ) of the
        tumbling branch is not increasing (:func:`tumbling_inclination`).

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam_p = vertical_spin_lambda_threshold(top, +1)
    >>> [f"{x:.6g}" for x in asymptotic_inclination(top, [0.5 * lam_p, 1e-4, -1e-3])]
    ['0', '1.28777', '3.14159']
    """
    _check_inverting(top)
    lam = np.abs(np.asarray(lam, dtype=float))
    if not np.all(np.isfinite(lam)):
        raise ValueError("lam must be finite")
    lo, hi = vertical_spin_lambda_threshold(top, 1), vertical_spin_lambda_threshold(top, -1)
    out = np.where(lam <= lo, 0.0, np.pi)
    flat = out.reshape(-1)
    for i, x in enumerate(lam.reshape(-1)):
        if lo < x < hi:
            flat[i] = tumbling_inclination(top, x)
    return out[()] if out.ndim == 0 else out


# ----------------------------------------------------------------------------- simulations
def perturbed_vertical_spins(top: "TippeTop", pole: int, lam: ArrayLike, tilt: float, t: ArrayLike,
                             mu: float, **kwargs) -> list["SlidingTrajectory"]:
    r"""Sliding runs from the tilted vertical spins :func:`vertical_spin_state` with the given λ values.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 (θ = 0) or -1 (θ = π).
    lam : array_like, shape (k,)
        Jellett's λ of each run [kg m²/s].
    tilt : float
        Initial distance of the axis from the pole [rad], ``0 < tilt < pi/2``.
    t : array_like, shape (n,)
        Output times [s], strictly increasing.
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    **kwargs
        Passed to :func:`ttlib.sliding.simulate_sliding`.

    Returns
    -------
    list of SlidingTrajectory
        One run per λ, in order.

    Raises
    ------
    ValueError
        As :func:`vertical_spin_state` and :func:`ttlib.sliding.simulate_sliding`.

    Examples
    --------
    Below :math:`\lambda_+` the spin at θ = 0 is asymptotically stable, the tilt decays:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam = 0.5 * vertical_spin_lambda_threshold(top, +1)
    >>> (run,) = perturbed_vertical_spins(top, +1, [lam], 0.05, [0.0, 3.0], 0.3)
    >>> bool(run.theta[-1] < 0.1 * run.theta[0])
    True
    """
    from .sliding import simulate_sliding
    return [simulate_sliding(top, vertical_spin_state(top, pole, la, tilt), t, mu, **kwargs)
            for la in np.atleast_1d(np.asarray(lam, dtype=float))]


def final_inclinations(top: "TippeTop", omega3: ArrayLike, mu: float, t_end: float, *,
                       theta0: float = 0.1, rtol: float = 1e-9, atol: float = 1e-12) -> tuple[NDArray, NDArray]:
    r"""λ and the inclination reached at ``t_end`` by sliding runs from :math:`(\theta_0, 0, 0, 0, 0, \omega_3)`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape (k,)
        Initial spins [rad/s].
    mu : float
        Friction coefficient [s/m], ``mu >= 0``.
    t_end : float
        Duration of each run [s]; a run that stops early (lift-off) reports ``nan``.
    theta0 : float, optional
        Initial inclination [rad]; default 0.1.
    rtol, atol : float, optional
        Solver tolerances of :func:`ttlib.sliding.simulate_sliding`; defaults 1e-9, 1e-12.

    Returns
    -------
    lam, theta_end : ndarray, shape (k,)
        [kg m²/s, rad].

    Raises
    ------
    ValueError
        As :func:`ttlib.sliding.simulate_sliding` (``mu``, the initial state,
        ``t_end > 0``, the tolerances).

    Examples
    --------
    λ is that of the initial state, :math:`-(\alpha-\cos\theta_0)I_3\omega_3`:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lam, theta_end = final_inclinations(top, [20.0], 0.3, 0.5)
    >>> bool(np.isclose(lam[0], -(top.alpha - np.cos(0.1)) * top.I3 * 20.0)), theta_end.shape
    (True, (1,))
    """
    from .sliding import simulate_sliding
    w = np.atleast_1d(np.asarray(omega3, dtype=float))
    lam = np.empty(w.size)
    th = np.empty(w.size)
    for i, wi in enumerate(w):
        tr = simulate_sliding(top, [theta0, 0.0, 0.0, 0.0, 0.0, wi], [0.0, t_end], mu, rtol=rtol, atol=atol)
        lam[i] = tr.lam[0]
        th[i] = tr.theta[-1] if tr.t[-1] == t_end else np.nan
    return lam, th


# ----------------------------------------------------------------------------- the derivations in sympy
def sliding_conservation_identities() -> dict[str, sp.Expr]:
    r"""Jellett's integral and the energy balance of the sliding top, as sympy identities.

    With :math:`a = R(\alpha\hat 3 - \hat z)`, :math:`L = I_1\omega + (I_3-I_1)(\omega\cdot\hat 3)\hat 3`,
    a contact force F and the velocity v of the centre of mass (all components
    free symbols): :math:`\frac{d}{dt}(L\cdot a) = (a\times F)\cdot a + L\cdot(R\alpha\,\omega\times\hat 3)`
    and :math:`\dot E - F\cdot v_A` with :math:`v_A = v + \omega\times a`, expanded.  Both
    vanish: λ is conserved and :math:`\dot E = F\cdot v_A` for any force at the contact point.

    Returns
    -------
    dict
        ``"d(L.a)/dt"``, ``"dE/dt - F.v_A"`` -> sympy expression (0).

    Examples
    --------
    >>> sliding_conservation_identities()
    {'d(L.a)/dt': 0, 'dE/dt - F.v_A': 0}
    """
    w_ = sp.Matrix(sp.symbols("omega_1:4", real=True))
    n_ = sp.Matrix(sp.symbols("n_1:4", real=True))
    F_ = sp.Matrix(sp.symbols("F_1:4", real=True))
    v_ = sp.Matrix(sp.symbols("v_1:4", real=True))
    R_, al_, I1_, I3_, m_, g_ = sp.symbols("R alpha I_1 I_3 m g", positive=True)
    a_ = R_ * (al_ * n_ - sp.Matrix([0, 0, 1]))
    L_ = I1_ * w_ + (I3_ - I1_) * w_.dot(n_) * n_
    dE = v_.dot(F_ - m_ * g_ * sp.Matrix([0, 0, 1])) + w_.dot(a_.cross(F_)) + m_ * g_ * v_[2]
    return {"d(L.a)/dt": sp.expand(a_.cross(F_).dot(a_) + L_.dot(R_ * al_ * w_.cross(n_))),
            "dE/dt - F.v_A": sp.expand(dE - F_.dot(v_ + w_.cross(a_)))}


@lru_cache(maxsize=None)
def tumbling_symbolic() -> dict:
    r"""The tumbling states derived in sympy from :math:`\omega = \dot\varphi(\hat z - \alpha\hat 3)` and the torque balance.

    In the plane of :math:`\hat 3 = (\sin\theta, 0, \cos\theta)`: ω ∥ a (centre of mass at rest);
    the balance :math:`\dot\varphi\,\hat z\times L = a\times mg\hat z` (its one non-zero
    component) fixes :math:`\dot\varphi^2`; :math:`\lambda = -L\cdot a/R`.  The ends of
    the branch, :math:`\lambda^2` at θ → 0 and θ → π with :math:`I_1 = \gamma I_3`, are
    :math:`\lambda_\pm^2` (:func:`vertical_spin_lambda_threshold`).  The result is cached.

    Returns
    -------
    dict
        ``"symbols"``: (m, g, R, alpha, I1, I3, theta, phi_dot); ``"omega3"``,
        ``"phi_dot2"``, ``"lam"`` (in φ̇), ``"lam2_theta0"``, ``"lam2_thetapi"``
        (in γ): sympy expressions.
    """
    m, g, R, al, I1, I3, th, phid = sp.symbols("m g R alpha I_1 I_3 theta phidot", positive=True)
    e3 = sp.Matrix([sp.sin(th), 0, sp.cos(th)])
    zh = sp.Matrix([0, 0, 1])
    omega = phid * (zh - al * e3)                     # psi_dot = -alpha phi_dot: omega parallel to a
    w3 = omega.dot(e3)
    L = I1 * omega + (I3 - I1) * w3 * e3
    a = R * (al * e3 - zh)
    balance = (phid * zh.cross(L) - a.cross(m * g * zh))[1]     # the only non-zero component
    phid2 = sp.simplify(sp.solve(balance, phid)[0] ** 2)
    lam_tumble = sp.simplify(-(L.dot(a)) / R)
    sub = {I1: sp.Symbol("gamma", positive=True) * I3}
    ends = [sp.factor(sp.simplify((lam_tumble**2).subs(phid**2, phid2).subs(th, x).subs(sub))) for x in (0, sp.pi)]
    return {"symbols": (m, g, R, al, I1, I3, th, phid), "omega3": sp.simplify(w3), "phi_dot2": phid2,
            "lam": lam_tumble, "lam2_theta0": ends[0], "lam2_thetapi": ends[1]}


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
