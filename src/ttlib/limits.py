r"""Limits in which the rolling top becomes a Lagrange top.

The rolling top depends on its parameters only through :math:`\alpha`,
:math:`\beta = mR^2/I_3`, :math:`\gamma = I_1/I_3` and :math:`mgR/I_3`.

**The small-sphere limit** (``shrunk_top``): :math:`R\to\varepsilon R`,
:math:`g\to g/\varepsilon` with m, I1, I3, α fixed, so that
:math:`\beta\propto\varepsilon^2\to 0` while :math:`\alpha mgR` stays fixed.
The rolling top tends to the *hanging* Lagrange top with the same
:math:`I_1, I_3` and :math:`Mgl = -\alpha mgR` (:func:`lagrange_counterpart`), and

.. math:: D/\sqrt\gamma \to L_3,\qquad \lambda + \alpha D/\sqrt\gamma \to L_z,\qquad E - mgR \to E_{LT},

with corrections of first order in β.

**The peg limit** (``peg_top``): :math:`R\to\varepsilon R` and
:math:`\alpha\to\alpha/\varepsilon` with :math:`l = \alpha R` and g fixed: a top
whose contact is a point at distance l from the centre of mass.  The rolling
constraint then pins the contact point, and the top tends to the Lagrange top
with :math:`I_1 + ml^2` (the moment about the pivot), :math:`I_3` and
:math:`Mgl = -mgl` (:func:`peg_counterpart`); corrections are of first order
in :math:`R/l`.

**The series in ε** (sympy, the book's chapter 5): :func:`small_sphere_acceleration_orders`
(the accelerations differ from the Lagrange top's at :math:`O(\varepsilon^2)`),
:func:`small_sphere_integral_residuals` (the map of :func:`lagrange_integrals`
holds at orders ε⁰ and ε¹) and :func:`peg_energy_residual` (E of the peg limit is
the Lagrange top's energy).
"""
from __future__ import annotations

import math
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from . import symbolic as Sy
from .lagrange import LagrangeTop
from .simulation import simulate
from .top import TippeTop

if TYPE_CHECKING:  # pragma: no cover
    pass

__all__ = ["shrunk_top", "lagrange_counterpart", "lagrange_integrals",
           "peg_top", "peg_counterpart", "peg_integrals", "convergence_order", "limit_errors",
           "EPSILON", "PEG_LENGTH", "small_sphere_scaling", "peg_scaling", "lagrange_accelerations",
           "small_sphere_acceleration_orders", "small_sphere_integral_residuals", "peg_energy_residual"]


def _eps(eps: float) -> float:
    eps = float(eps)
    if not np.isfinite(eps) or eps <= 0:
        raise ValueError(f"eps must be a positive finite number, got {eps!r}")
    return eps


def shrunk_top(top: TippeTop, eps: float) -> TippeTop:
    r"""The top of the small-sphere limit: :math:`R\to\varepsilon R`, :math:`g\to g/\varepsilon`.

    m, I1, I3 and α are kept, so :math:`\beta = mR^2/I_3` scales as
    :math:`\varepsilon^2` while :math:`\alpha mgR` is unchanged.

    Parameters
    ----------
    top : TippeTop
        The top to scale.
    eps : float
        Scale factor ε [-], positive.

    Returns
    -------
    TippeTop
        The scaled top.

    Raises
    ------
    ValueError
        If ``eps`` is not a positive finite number.

    See Also
    --------
    lagrange_counterpart : The Lagrange top it tends to as ε → 0.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> small = shrunk_top(top, 0.1)
    >>> round(small.beta / top.beta, 12), round(small.alpha * small.mgR / (top.alpha * top.mgR), 12)
    (0.01, 1.0)
    """
    eps = _eps(eps)
    return TippeTop(m=top.m, R=eps * top.R, alpha=top.alpha, I1=top.I1, I3=top.I3, g=top.g / eps)


def lagrange_counterpart(top: TippeTop) -> LagrangeTop:
    r"""The Lagrange top of the small-sphere limit.

    It has the rolling top's :math:`I_1, I_3` and :math:`Mgl = -\alpha mgR`
    (a hanging top: the centre of mass lies below the fixed point).

    Parameters
    ----------
    top : TippeTop
        The rolling top.

    Returns
    -------
    LagrangeTop
        ``LagrangeTop(I1=top.I1, I3=top.I3, Mgl=-top.alpha * top.mgR)``;
        Mgl in J.

    See Also
    --------
    shrunk_top : The scaling that tends to it.
    lagrange_integrals : The map of the integrals.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lt = lagrange_counterpart(top)
    >>> lt.I1 == top.I1, round(lt.Mgl, 12)
    (True, -0.0011772)
    """
    return LagrangeTop(I1=top.I1, I3=top.I3, Mgl=-top.alpha * top.mgR)


def lagrange_integrals(top: TippeTop, D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Map (D, λ, E) to the Lagrange top's (L3, Lz, E_LT) of the small-sphere limit.

    .. math:: L_3 = D/\sqrt\gamma,\qquad L_z = \lambda + \alpha D/\sqrt\gamma,\qquad E_{LT} = E - mgR;

    exact in the limit β → 0.

    Parameters
    ----------
    top : TippeTop
        The rolling top.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J]; all three broadcast together.

    Returns
    -------
    L3 : ndarray
        Angular momentum about the symmetry axis [kg m²/s].
    Lz : ndarray
        Angular momentum about the vertical [kg m²/s].
    E_LT : ndarray
        Energy of the Lagrange top [J].

    See Also
    --------
    lagrange_counterpart : The Lagrange top itself.

    Examples
    --------
    For a vertical spin at θ = 0 both momenta tend to :math:`I_3\omega_3`
    (:math:`d(1) = \gamma + O(\beta)`):

    >>> from ttlib.top import DEFAULT_TOP
    >>> from ttlib.integrals import integrals
    >>> top = shrunk_top(DEFAULT_TOP, 1e-4)
    >>> L3, Lz, _ = lagrange_integrals(top, *integrals(top, 0.0, 0.0, 0.0, 100.0))
    >>> round(float(L3 / (top.I3 * 100.0)), 6), round(float(Lz / (top.I3 * 100.0)), 6)
    (1.0, 1.0)
    """
    D, lam, E = (np.asarray(x, dtype=float) for x in (D, lam, E))
    L3 = D / np.sqrt(top.gamma)
    return L3, lam + top.alpha * L3, E - top.mgR


def peg_top(top: TippeTop, eps: float) -> TippeTop:
    r"""The top of the peg limit: :math:`R\to\varepsilon R`, :math:`\alpha\to\alpha/\varepsilon`.

    :math:`l = \alpha R`, m, I1, I3 and g are kept: the ball shrinks to a
    point at distance l from the centre of mass.

    Parameters
    ----------
    top : TippeTop
        The top to scale.
    eps : float
        Scale factor ε [-], positive.

    Returns
    -------
    TippeTop
        The scaled top (α > 1 for small ε, which :class:`TippeTop` allows).

    Raises
    ------
    ValueError
        If ``eps`` is not a positive finite number.

    See Also
    --------
    peg_counterpart : The Lagrange top it tends to as ε → 0.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> peg = peg_top(top, 0.01)
    >>> round(peg.alpha * peg.R, 12) == round(top.alpha * top.R, 12), round(peg.alpha, 9)
    (True, 30.0)
    """
    eps = _eps(eps)
    return TippeTop(m=top.m, R=eps * top.R, alpha=top.alpha / eps, I1=top.I1, I3=top.I3, g=top.g)


def peg_counterpart(top: TippeTop) -> LagrangeTop:
    r"""The Lagrange top of the peg limit.

    With :math:`l = \alpha R`: moments :math:`I_1 + ml^2` (about the pivot,
    Steiner) and :math:`I_3`, and :math:`Mgl = -mgl`.

    Parameters
    ----------
    top : TippeTop
        The rolling top.

    Returns
    -------
    LagrangeTop
        The limiting (hanging) Lagrange top; I1, I3 in kg m², Mgl in J.

    See Also
    --------
    peg_top : The scaling that tends to it.
    peg_integrals : The map of the integrals.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> lt = peg_counterpart(top)
    >>> round(lt.I1 - top.I1, 15) == round(top.m * (top.alpha * top.R) ** 2, 15), round(lt.Mgl, 9)
    (True, -0.0011772)
    """
    l = top.alpha * top.R
    return LagrangeTop(I1=top.I1 + top.m * l**2, I3=top.I3, Mgl=-top.m * top.g * l)


def peg_integrals(top: TippeTop, D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Map (D, λ, E) to the Lagrange top's (L3, Lz, E_LT) of the peg limit.

    With :math:`l = \alpha R`, :math:`\gamma_{LT} = (I_1 + ml^2)/I_3`:
    :math:`L_3 = D/\sqrt{\gamma_{LT}}`,
    :math:`L_z = \frac{I_1+ml^2}{I_1}\,\frac{R\lambda + l L_3}{R}`, :math:`E_{LT} = E - mgR`.
    (:math:`R\lambda = -L\cdot a \to -lL_3`: Jellett's integral degenerates
    into the spin, and :math:`L_z` is its first-order correction; derived in
    the book's chapter 5.)

    Parameters
    ----------
    top : TippeTop
        The rolling top.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s].
    E : array_like
        Energy [J]; all three broadcast together.

    Returns
    -------
    L3 : ndarray
        Angular momentum about the symmetry axis [kg m²/s].
    Lz : ndarray
        Angular momentum about the vertical [kg m²/s].
    E_LT : ndarray
        Energy of the Lagrange top [J].

    See Also
    --------
    peg_counterpart : The Lagrange top itself.

    Examples
    --------
    A vertical spin at θ = 0 of a thin peg: both momenta tend to
    :math:`I_3\omega_3`.

    >>> from ttlib.top import DEFAULT_TOP
    >>> from ttlib.integrals import integrals
    >>> top = peg_top(DEFAULT_TOP, 1e-6)
    >>> L3, Lz, _ = peg_integrals(top, *integrals(top, 0.0, 0.0, 0.0, 100.0))
    >>> round(float(L3 / (top.I3 * 100.0)), 5), round(float(Lz / (top.I3 * 100.0)), 5)
    (1.0, 1.0)
    """
    D, lam, E = (np.asarray(x, dtype=float) for x in (D, lam, E))
    l = top.alpha * top.R
    I1_lt = top.I1 + top.m * l**2
    L3 = D / np.sqrt(I1_lt / top.I3)
    Lz = I1_lt / top.I1 * (top.R * lam + l * L3) / top.R
    return L3, Lz, E - top.mgR


def convergence_order(h: ArrayLike, err: ArrayLike) -> float:
    r"""Observed order p of :math:`\mathrm{err} \approx C h^p`.

    The least-squares slope of :math:`\log\mathrm{err}` against :math:`\log h`.

    Parameters
    ----------
    h : array_like, shape (K,)
        Positive step sizes or small parameters (any unit).
    err : array_like, shape (K,)
        Positive errors (any unit).

    Returns
    -------
    float
        The slope p [-].

    Raises
    ------
    ValueError
        If ``h`` and ``err`` are not 1-D arrays of the same length at least
        2, or have non-positive entries.

    Examples
    --------
    >>> round(convergence_order([0.1, 0.05, 0.025], [3e-2, 7.5e-3, 1.875e-3]), 12)
    2.0
    """
    h = np.asarray(h, dtype=float)
    err = np.asarray(err, dtype=float)
    if h.shape != err.shape or h.ndim != 1 or h.size < 2:
        raise ValueError("h and err must be 1-D arrays of the same length >= 2")
    if np.any(h <= 0) or np.any(err <= 0):
        raise ValueError("h and err must be positive")
    return float(np.polyfit(np.log(h), np.log(err), 1)[0])


def limit_errors(top: TippeTop, y0: ArrayLike, t: ArrayLike, eps: ArrayLike,
                 kind: str = "small-sphere") -> tuple[NDArray, NDArray]:
    r"""Compute the largest deviation of the rolling top from its Lagrange limit, for a sequence of ε.

    For each ε the scaled rolling top (:func:`shrunk_top` or :func:`peg_top`) is
    simulated from the Euler state ``y0`` over the times ``t`` and compared with
    the exact solution of the limiting Lagrange top: the error is the largest
    of :math:`|\Delta\theta|`, :math:`|\Delta\varphi|`, :math:`|\Delta\psi|` [rad].

    Parameters
    ----------
    top : TippeTop
        The unscaled rolling top.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    t : array_like, shape (N,)
        Strictly increasing times [s], starting at 0.
    eps : array_like, shape (K,)
        Scale factors ε [-], positive (a scalar is taken as one).
    kind : {"small-sphere", "peg"}, optional
        Which limit; default ``"small-sphere"``.

    Returns
    -------
    h : ndarray, shape (K,)
        The β of each scaled top (small-sphere limit) [-] or its R [m] (peg limit).
    err : ndarray, shape (K,)
        The errors [rad].

    Raises
    ------
    ValueError
        If ``kind`` is not one of the two limits, an ``eps`` is not positive
        and finite, or ``y0``/``t`` are malformed (from the simulation).

    See Also
    --------
    convergence_order : The order of the errors in h.
    """
    if kind == "small-sphere":
        scale, counterpart, h_of = shrunk_top, lagrange_counterpart(top), (lambda tt: tt.beta)
    elif kind == "peg":
        scale, counterpart, h_of = peg_top, peg_counterpart(top), (lambda tt: tt.R)
    else:
        raise ValueError(f"kind must be 'small-sphere' or 'peg', got {kind!r}")
    exact = counterpart.exact_motion(np.asarray(y0, float), np.asarray(t, float))
    h, err = [], []
    for e in np.atleast_1d(eps):
        scaled = scale(top, e)
        traj = simulate(scaled, y0, t)
        h.append(h_of(scaled))
        err.append(max(np.abs(traj.theta - exact.theta).max(), np.abs(traj.phi - exact.phi).max(),
                       np.abs(traj.psi - exact.psi).max()))
    return np.array(h), np.array(err)


# ----------------------------------------------------------------------------- the limits in sympy
#: The small parameter ε of both limits (sympy symbol).
EPSILON = sp.Symbol("epsilon", positive=True)
#: The length l = αR of the peg limit (sympy symbol).
PEG_LENGTH = sp.Symbol("l", positive=True)


def small_sphere_scaling() -> dict:
    r"""The substitution :math:`R\to\varepsilon R`, :math:`g\to g/\varepsilon` of the small-sphere limit.

    In the symbols of :mod:`ttlib.symbolic`, with ε = :data:`EPSILON`; the
    gravitational torque :math:`mgR\alpha` is kept as ε → 0.

    Returns
    -------
    dict
        ``{R: epsilon*R, g: g/epsilon}`` (sympy symbols to expressions), for
        ``expr.subs(..., simultaneous=True)``.

    Examples
    --------
    >>> from ttlib import symbolic as Sy
    >>> s = small_sphere_scaling()
    >>> s[Sy.R], s[Sy.g]
    (R*epsilon, g/epsilon)
    >>> (Sy.m * Sy.g * Sy.R).subs(s, simultaneous=True)
    R*g*m
    """
    return {Sy.R: EPSILON * Sy.R, Sy.g: Sy.g / EPSILON}


def peg_scaling() -> dict:
    r"""The substitution :math:`R\to\varepsilon R`, :math:`\alpha\to l/(\varepsilon R)` of the peg limit (l = αR kept).

    In the symbols of :mod:`ttlib.symbolic`, with ε = :data:`EPSILON` and
    l = :data:`PEG_LENGTH`: the sphere shrinks to a point at distance l below
    the centre of mass.

    Returns
    -------
    dict
        ``{R: epsilon*R, alpha: l/(epsilon*R)}`` (sympy symbols to expressions), for
        ``expr.subs(..., simultaneous=True)``.

    Examples
    --------
    >>> from ttlib import symbolic as Sy
    >>> (Sy.alpha * Sy.R).subs(peg_scaling(), simultaneous=True)
    l
    """
    return {Sy.R: EPSILON * Sy.R, Sy.alpha: PEG_LENGTH / (EPSILON * Sy.R)}


def lagrange_accelerations() -> dict:
    r"""The Lagrange top's Euler–Lagrange equations solved for the accelerations, in sympy.

    With :math:`Mgl = -\alpha mgR` (the counterpart of :func:`lagrange_counterpart`),
    :math:`s = \sin\theta`, :math:`c = \cos\theta`:

    .. math::

       \ddot\theta &= (I_1\dot\varphi^2 sc - I_3\omega_3\dot\varphi s + Mgl\,s)/I_1,\\
       \ddot\varphi &= (I_3\omega_3\dot\theta - 2I_1\dot\varphi\dot\theta c)/(I_1 s),\qquad
       \dot\omega_3 = 0,

    in the symbols ``(theta, theta_dot, phi_dot, omega3)`` of
    :func:`ttlib.symbolic.euler_accelerations`.

    Returns
    -------
    dict
        ``"theta_ddot"`` [rad/s²], ``"phi_ddot"`` [rad/s²], ``"omega3_dot"`` [rad/s²]
        -> sympy expression in those symbols and the parameters of
        :mod:`ttlib.symbolic`; ``"symbols"`` -> ``(theta, theta_dot, phi_dot, omega3)``.

    Examples
    --------
    >>> lagrange_accelerations()["omega3_dot"]
    0
    """
    th, thd, phd, w3 = Sy.euler_accelerations()["symbols"]
    s, c = sp.sin(th), sp.cos(th)
    Mgl = -Sy.alpha * Sy.m * Sy.g * Sy.R
    return {
        "theta_ddot": (Sy.I1 * phd**2 * s * c - Sy.I3 * w3 * phd * s + Mgl * s) / Sy.I1,
        "phi_ddot": (Sy.I3 * w3 * thd - 2 * Sy.I1 * phd * thd * c) / (Sy.I1 * s),
        "omega3_dot": sp.Integer(0),
        "symbols": (th, thd, phd, w3),
    }


@lru_cache(maxsize=None)
def small_sphere_acceleration_orders() -> dict:
    r"""The order in ε at which the rolling top's accelerations differ from the Lagrange top's.

    The difference of :func:`ttlib.symbolic.euler_accelerations` and
    :func:`lagrange_accelerations` under :func:`small_sphere_scaling`, expanded
    to :math:`O(\varepsilon^3)`: the lowest power of ε in it.

    Returns
    -------
    dict
        ``"theta_ddot"``, ``"phi_ddot"``, ``"omega3_dot"`` -> int (``inf`` if the
        expansion vanishes).
    """
    acc, lt = Sy.euler_accelerations(), lagrange_accelerations()
    scaling = small_sphere_scaling()
    out = {}
    for k in ("theta_ddot", "phi_ddot", "omega3_dot"):
        diff = (acc[k] - lt[k]).subs(scaling, simultaneous=True)
        lead = sp.simplify(sp.series(diff, EPSILON, 0, 3).removeO())
        out[k] = sp.Poly(sp.numer(sp.together(lead)), EPSILON).monoms()[-1][0] if lead != 0 else math.inf
    return out


@lru_cache(maxsize=None)
def small_sphere_integral_residuals() -> dict:
    r"""The ε⁰ and ε¹ terms of the differences between the integrals and the Lagrange top's, in the small-sphere limit.

    :math:`D/\sqrt\gamma - L_3` and :math:`\lambda + \alpha D/\sqrt\gamma - L_z`, with
    :math:`L_3 = I_3\omega_3`, :math:`L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta`
    (the map of :func:`lagrange_integrals`), under :func:`small_sphere_scaling`,
    expanded to :math:`O(\varepsilon^2)`; both vanish.

    Returns
    -------
    dict
        ``"D/sqrt(gamma) - L3"``, ``"lambda + alpha D/sqrt(gamma) - Lz"`` -> sympy expression.
    """
    ex = Sy.integral_expressions()
    D_, lam_ = ex["D"], ex["lambda"]
    gamma = Sy.I1 / Sy.I3
    L3_lt = Sy.I3 * Sy.omega3
    Lz_lt = Sy.I1 * sp.diff(Sy.phi, Sy.t) * sp.sin(Sy.theta) ** 2 + Sy.I3 * Sy.omega3 * sp.cos(Sy.theta)
    checks = {
        "D/sqrt(gamma) - L3": D_ / sp.sqrt(gamma) - L3_lt,
        "lambda + alpha D/sqrt(gamma) - Lz": lam_ + Sy.alpha * D_ / sp.sqrt(gamma) - Lz_lt,
    }
    scaling = small_sphere_scaling()
    return {name: sp.simplify(sp.series(sp.simplify(expr.subs(scaling, simultaneous=True)), EPSILON, 0, 2).removeO())
            for name, expr in checks.items()}


@lru_cache(maxsize=None)
def peg_energy_residual() -> sp.Expr:
    r"""E in the peg limit (ε → 0, :func:`peg_scaling`) minus the Lagrange top's energy, simplified (it is 0).

    The Lagrange top has :math:`I_1 + ml^2`, :math:`I_3`, :math:`Mgl = -mgl`
    (:func:`peg_counterpart`):

    .. math::

       E_{LT} = \tfrac12(I_1+ml^2)(\dot\theta^2 + \dot\varphi^2\sin^2\theta)
                + \tfrac12 I_3\omega_3^2 - mgl\cos\theta.

    The result is cached.

    Returns
    -------
    sympy.Expr
        The residual [J]; 0.
    """
    E_ = Sy.integral_expressions()["E"]
    l = PEG_LENGTH
    E_peg = sp.series(sp.expand(E_.subs(peg_scaling(), simultaneous=True)), EPSILON, 0, 1).removeO()
    E_lagrange = (sp.Rational(1, 2) * (Sy.I1 + Sy.m * l**2) * (sp.diff(Sy.theta, Sy.t) ** 2
                  + sp.diff(Sy.phi, Sy.t) ** 2 * sp.sin(Sy.theta) ** 2)
                  + sp.Rational(1, 2) * Sy.I3 * Sy.omega3**2 - Sy.m * Sy.g * l * sp.cos(Sy.theta))
    return sp.simplify(E_peg - E_lagrange)
