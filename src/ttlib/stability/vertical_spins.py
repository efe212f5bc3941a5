r"""The vertical spins of the rolling top (θ = 0 and θ = π) and their spectral stability.

The linearisation of Proposition 1 about the spin, derived in sympy
(:func:`vertical_spin_characteristic`, :func:`vertical_spin_threshold_symbolic`,
:func:`vertical_spin_energy_criterion`), its closed form and a numerical Jacobian, and a
simulation of the perturbed spin (the formulas: :mod:`ttlib.stability`).
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from .. import symbolic as Sy
from ..equations import vector_rhs
from ..validation import check_pole

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = ["vertical_spin_characteristic", "vertical_spin_threshold_symbolic", "vertical_spin_energy_criterion",
           "vertical_spin_threshold", "vertical_spin_coefficients", "vertical_spin_eigenvalues",
           "vertical_spin_jacobian", "vertical_spin_stable", "perturbed_vertical_spin", "pole_abbreviations"]


# ----------------------------------------------------------------------------- symbolic
def _positive(expr: sp.Expr) -> bool:
    """Whether a root ω3² is positive: its sign at a sample top (m = R = g = I3 = 1, I1 = 3/4, α = 1/3).

    The roots found here are products and quotients of factors of fixed sign for
    every physical top (they are checked for random tops numerically in the tests),
    so the sample decides.
    """
    sample = {Sy.m: 1, Sy.R: 1, Sy.g: 1, Sy.I3: 1, Sy.I1: sp.Rational(3, 4), Sy.alpha: sp.Rational(1, 3)}
    return bool(expr.subs(sample) > 0)


@lru_cache(maxsize=None)
def vertical_spin_characteristic(pole: int) -> dict:
    r"""Linearisation of Proposition 1 about the vertical spin at ``pole`` (+1: θ = 0, -1: θ = π), in sympy.

    The vector equations :math:`M\dot\omega = b`, :math:`\dot{\hat 3} = \omega\times\hat 3`
    (with :math:`M`, :math:`b` as in :mod:`ttlib.equations`) are linearised about
    :math:`\omega = \sigma\omega_3\hat z`, :math:`\hat 3 = \sigma\hat z`, where
    :math:`b = 0` and so :math:`\delta\dot\omega = M_0^{-1}\delta b`.  The
    perturbations of :math:`\omega_z` and :math:`\hat 3_z` decouple (to first order
    :math:`\delta\hat 3_z = 0` by :math:`|\hat 3| = 1`, and :math:`\delta\dot\omega_z = 0`).
    The result is cached per pole.

    Parameters
    ----------
    pole : {+1, -1}
        +1 for the spin at θ = 0 (centre of mass low), -1 for θ = π (inverted).

    Returns
    -------
    dict
        ``jacobian`` (sympy 4×4 matrix in :math:`(\omega_x, \omega_y, \hat 3_x, \hat 3_y)`
        [1/s]), ``charpoly`` (in ``s``, factored), ``p`` [1/s²], ``q`` [1/s⁴]
        (:math:`s^4 + ps^2 + q`), ``symbols`` ``(s, omega_3)``; the parameters are
        the symbols of :mod:`ttlib.symbolic` (``m, R, alpha, I1, I3, g``).

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    Examples
    --------
    The symbolic p and q agree with the closed form of
    :func:`vertical_spin_coefficients` (module docstring):

    >>> from ttlib import symbolic as Sy
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> c = vertical_spin_characteristic(-1)
    >>> s, w = c["symbols"]
    >>> at = {Sy.m: top.m, Sy.R: top.R, Sy.alpha: top.alpha, Sy.I1: top.I1, Sy.I3: top.I3,
    ...       Sy.g: top.g, w: 30.0}
    >>> p, q = vertical_spin_coefficients(top, 30.0, -1)
    >>> round(float(c["p"].subs(at)) / p, 12), round(float(c["q"].subs(at)) / q, 12)
    (1.0, 1.0)
    >>> c["jacobian"].shape
    (4, 4)
    """
    sg = check_pole(pole)
    m, R, al, I1, I3, g = Sy.m, Sy.R, Sy.alpha, Sy.I1, Sy.I3, Sy.g
    w = sp.Symbol("omega_3", real=True)
    s = sp.Symbol("s")
    o = sp.Matrix(sp.symbols("omega_x omega_y omega_z", real=True))
    e = sp.Matrix(sp.symbols("n_x n_y n_z", real=True))
    zhat = sp.Matrix([0, 0, 1])
    a = R * (al * e - zhat)
    edot = o.cross(e)
    adot = R * al * edot
    b = m * g * a.cross(zhat) - m * a.cross(o.cross(adot)) - (I3 - I1) * o.dot(e) * edot
    M = (I1 + m * a.dot(a)) * sp.eye(3) + (I3 - I1) * e * e.T - m * a * a.T
    X = [o[0], o[1], e[0], e[1]]
    at = {o[0]: 0, o[1]: 0, o[2]: sg * w, e[0]: 0, e[1]: 0, e[2]: sg}
    M0 = M.subs(at)
    Jw = M0.LUsolve(b.jacobian(X).subs(at))[:2, :]
    Je = edot[:2, :].jacobian(X).subs(at)
    J = sp.Matrix.vstack(Jw, Je).applyfunc(sp.cancel)
    cp = J.charpoly(s)
    coeffs = cp.all_coeffs()
    assert len(coeffs) == 5 and coeffs[1] == 0 and coeffs[3] == 0, "expected an even quartic"
    return {"jacobian": J, "charpoly": sp.factor(cp.as_expr()), "p": sp.factor(coeffs[2]),
            "q": sp.factor(coeffs[4]), "symbols": (s, w)}


@lru_cache(maxsize=None)
def vertical_spin_threshold_symbolic(pole: int) -> sp.Expr:
    r"""The critical :math:`\omega_3^2` of the vertical spin from :func:`vertical_spin_characteristic`.

    The discriminant condition :math:`p^2 - 4q = 0` with :math:`p > 0`, solved
    for :math:`\omega_3^2`.  At θ = π it is
    :math:`4mgR\alpha(I_1 + mR^2(1+\alpha)^2)/(I_3 + mR^2(1+\alpha))^2`; at θ = 0 the
    only root is :math:`\omega_3^2 = 0` (stable for every spin), returned as 0.

    Parameters
    ----------
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    sympy.Expr
        :math:`\omega_c^2` [rad²/s²] in the symbols ``m, R, alpha, I1, I3, g`` of
        :mod:`ttlib.symbolic`, factored; ``0`` at θ = 0.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    Examples
    --------
    At the default top it is the square of :func:`vertical_spin_threshold`:

    >>> from ttlib import symbolic as Sy
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> w2 = vertical_spin_threshold_symbolic(-1)
    >>> at = {Sy.m: top.m, Sy.R: top.R, Sy.alpha: top.alpha, Sy.I1: top.I1, Sy.I3: top.I3, Sy.g: top.g}
    >>> round(float(w2.subs(at)) / vertical_spin_threshold(top, -1) ** 2, 12)
    1.0
    >>> vertical_spin_threshold_symbolic(+1)
    0
    """
    c = vertical_spin_characteristic(pole)
    _, w = c["symbols"]
    W = sp.Symbol("W", positive=True)       # omega_3^2
    disc = sp.factor(sp.together(c["p"] ** 2 - 4 * c["q"]).subs(w**2, W))
    num = sp.numer(sp.together(disc))
    roots = [r for r in sp.solve(num, W) if r != 0 and _positive(r)]
    if not roots:
        return sp.Integer(0)
    (root,) = roots
    return sp.factor(root)


@lru_cache(maxsize=None)
def vertical_spin_energy_criterion(pole: int) -> dict:
    r""":math:`\partial^2_\theta V` at the pole on its vertical-ratio line, from :func:`ttlib.symbolic.separation`.

    On the line :math:`D = I_3\omega_3\sqrt{d(\sigma)}`, :math:`\lambda = -(\alpha - \sigma)I_3\omega_3`
    (the integrals of the vertical spin with spin ω3) V is finite at the pole.
    With :math:`z = \sigma(1-\epsilon)`, :math:`\epsilon = 1 - \cos(\theta - \theta_{\rm pole})
    \approx (\theta-\theta_{\rm pole})^2/2`, :math:`V = V_0 + V_1\epsilon + O(\epsilon^2)`, so
    :math:`\partial^2_\theta V = V_1`; the square root :math:`\sqrt{I_3^2 d(z)}` in V is replaced
    by its Taylor polynomial of second order in ε, exact to the order needed; V is then a
    rational function of ε and :math:`V_1` follows from the two lowest coefficients of its
    numerator and denominator.  The result is cached per pole.

    Parameters
    ----------
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    dict
        ``d2V`` (sympy expression in ``omega_3`` and the parameters of
        :mod:`ttlib.symbolic`, [J/rad²]), ``threshold`` (the ω3² [rad²/s²] where it
        vanishes, or 0 if it is positive for every spin), ``symbols`` ``(omega_3,)``.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.
    """
    sg = check_pole(pole)
    sep = Sy.separation()
    z, D, lam, _ = sep["symbols"]
    V, d = sep["V"], sep["d"]
    I3, al = Sy.I3, Sy.alpha
    w = sp.Symbol("omega_3", real=True)
    eps = sp.Symbol("epsilon", positive=True)
    d0 = d.subs(z, sg)
    Vl = V.subs({D: I3 * w * sp.sqrt(d0), lam: -(al - sg) * I3 * w}).subs(z, sg * (1 - eps))
    roots = [x for x in Vl.atoms(sp.Pow) if x.exp == sp.Rational(1, 2) and x.has(eps)]
    for r in roots:
        base = sp.expand(r.base)
        b0 = base.subs(eps, 0)
        db = base - b0
        Vl = Vl.subs(r, sp.sqrt(b0) * (1 + db / (2 * b0) - db**2 / (8 * b0**2)))
    # V is now rational in eps, num/den with both starting at the same power k0 (V is finite at the pole)
    num, den = (sp.Poly(sp.expand(x), eps) for x in sp.fraction(sp.together(Vl)))
    k0 = min(mono[0] for mono in den.monoms())
    n0, n1 = num.coeff_monomial(eps**k0), num.coeff_monomial(eps ** (k0 + 1))
    d0_, d1 = den.coeff_monomial(eps**k0), den.coeff_monomial(eps ** (k0 + 1))
    assert all(mono[0] >= k0 for mono in num.monoms()), "V is not finite at the pole"
    V1 = sp.factor(sp.cancel((n1 * d0_ - n0 * d1) / d0_**2))
    W = sp.Symbol("W", positive=True)
    sol = [r for r in sp.solve(sp.numer(sp.together(V1)).subs(w**2, W), W) if _positive(r)]
    thr = sp.factor(sol[0]) if sol else sp.Integer(0)
    return {"d2V": V1, "threshold": thr, "symbols": (w,)}


# ----------------------------------------------------------------------------- numeric, vertical spins
def pole_abbreviations(m: float | NDArray | sp.Expr, R: float | NDArray | sp.Expr, alpha: float | NDArray | sp.Expr,
                       I1: float | NDArray | sp.Expr, I3: float | NDArray | sp.Expr, pole: int) -> tuple:
    r"""The abbreviations K and J of the linearised vertical spin at the pole :math:`\hat 3 = \sigma\hat z`.

    :math:`K = I_1 + mR^2(\alpha - \sigma)^2` [kg m²], the moment of inertia
    about a horizontal axis through the contact point, and
    :math:`J = I_3 + mR^2(1 - \sigma\alpha)` [kg m²].  Plain arithmetic, so
    the arguments may be floats, arrays or sympy expressions.

    Parameters
    ----------
    m, R, alpha, I1, I3 : float, array_like or sympy expression
        Mass [kg], radius [m], the offset ratio α [-] and the moments [kg m²].
    pole : {+1, -1}
        σ: +1 for θ = 0, −1 for θ = π.

    Returns
    -------
    K, J
        Of the type of the arguments.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or −1.

    Examples
    --------
    >>> import sympy as sp
    >>> m, R, a, I1, I3 = sp.symbols("m R alpha I_1 I_3", positive=True)
    >>> pole_abbreviations(m, R, a, I1, I3, -1)
    (I_1 + R**2*m*(alpha + 1)**2, I_3 + R**2*m*(alpha + 1))
    """
    pole = check_pole(pole)
    mR2 = m * R**2
    return I1 + mR2 * (alpha - pole) ** 2, I3 + mR2 * (1 - pole * alpha)


def _KJ(top: "TippeTop", pole: int) -> tuple[float, float]:
    return pole_abbreviations(top.m, top.R, top.alpha, top.I1, top.I3, pole)


def vertical_spin_coefficients(top: "TippeTop", omega3, pole: int):
    r"""p and q of the characteristic polynomial :math:`s^4 + ps^2 + q` of the linearised vertical spin.

    The closed form of the module docstring,
    :math:`p = (J^2\omega_3^2 + 2\sigma mgR\alpha K)/K^2`,
    :math:`q = (mgR\alpha/K)^2` with :math:`K = I_1 + mR^2(\alpha - \sigma)^2`,
    :math:`J = I_3 + mR^2(1 - \sigma\alpha)`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : float or ndarray
        Spin :math:`\omega_3` [rad/s], any shape (not checked for finiteness).
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    p : float or ndarray
        [1/s²], the shape of ``omega3``.
    q : float
        [1/s⁴], independent of the spin.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    Examples
    --------
    At θ = 0 without spin :math:`p^2 = 4q` (a double root :math:`s^2 = -mgR\alpha/K`):

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> p, q = vertical_spin_coefficients(top, 0.0, +1)
    >>> round(p**2 / (4 * q), 12)
    1.0
    """
    pole = check_pole(pole)
    K, J = _KJ(top, pole)
    G = top.mgR * top.alpha
    return (J**2 * omega3**2 + 2 * pole * G * K) / K**2, (G / K) ** 2


def vertical_spin_threshold(top: "TippeTop", pole: int) -> float:
    r"""The critical spin :math:`\omega_c` [rad/s] above which the vertical spin at ``pole`` is spectrally stable.

    .. math::

       \omega_c = \frac{2\sqrt{mgR\alpha\,(I_1 + mR^2(1+\alpha)^2)}}{I_3 + mR^2(1+\alpha)}

    at θ = π (``pole=-1``); 0 at θ = 0 (``pole=+1``), stable for every spin.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    float
        :math:`\omega_c` [rad/s], ``>= 0``.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    See Also
    --------
    vertical_spin_threshold_symbolic : :math:`\omega_c^2` derived in sympy.
    ttlib.asymptotics.vertical_spin_lambda_threshold : The sliding top's threshold, in λ.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> f"{vertical_spin_threshold(top, -1):.6g}", vertical_spin_threshold(top, +1)
    ('20.5129', 0.0)

    At :math:`\omega_c` the discriminant :math:`p^2 - 4q` of
    :func:`vertical_spin_coefficients` vanishes:

    >>> p, q = vertical_spin_coefficients(top, vertical_spin_threshold(top, -1), -1)
    >>> abs(p**2 - 4 * q) < 1e-12 * p**2
    True
    """
    pole = check_pole(pole)
    if pole == 1:
        return 0.0
    K, J = _KJ(top, pole)
    return float(2.0 * np.sqrt(top.mgR * top.alpha * K) / J)


def vertical_spin_jacobian(top: "TippeTop", omega3: float, pole: int, h: float = 1e-6) -> NDArray:
    r"""Jacobian of :func:`ttlib.equations.vector_rhs` at the vertical spin, numerically, 4×4.

    Central differences in :math:`(\omega_x, \omega_y, \hat 3_x, \hat 3_y)` (with
    :math:`\hat 3_z = \sigma`: normalised to first order), steps ``h`` times the
    natural scales :math:`\sqrt{g/R} + |\omega_3|` and 1.  Independent of the sympy
    derivation (which the tests compare it with).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : float
        Spin :math:`\omega_3` [rad/s].
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.
    h : float, optional
        Relative step of the central differences [-]; default 1e-6.

    Returns
    -------
    ndarray, shape (4, 4)
        :math:`\partial(\dot\omega_x, \dot\omega_y, \dot{\hat 3}_x, \dot{\hat 3}_y)/
        \partial(\omega_x, \omega_y, \hat 3_x, \hat 3_y)` [1/s in the ω-ω and 3-3 blocks,
        1/s² and 1 in the others].

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1, or ``omega3`` is not finite.

    Examples
    --------
    Its eigenvalues are those of the closed form (:func:`vertical_spin_eigenvalues`):

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> ev = np.linalg.eigvals(vertical_spin_jacobian(top, 100.0, -1))
    >>> exact = vertical_spin_eigenvalues(top, 100.0, -1)
    >>> bool(np.allclose(np.sort(ev.imag), np.sort(exact.imag), rtol=1e-6))
    True
    """
    pole = check_pole(pole)
    omega3 = float(omega3)
    if not np.isfinite(omega3):
        raise ValueError("omega3 must be finite")
    y0 = np.array([0.0, 0.0, pole * omega3, 0.0, 0.0, float(pole)])
    idx = [0, 1, 3, 4]
    scale = [np.sqrt(top.g / top.R) + abs(omega3)] * 2 + [1.0, 1.0]
    J = np.empty((4, 4))
    for j, (k, sc) in enumerate(zip(idx, scale)):
        dy = np.zeros(6)
        dy[k] = h * sc
        J[:, j] = (vector_rhs(top, 0.0, y0 + dy)[idx] - vector_rhs(top, 0.0, y0 - dy)[idx]) / (2 * h * sc)
    return J


def vertical_spin_eigenvalues(top: "TippeTop", omega3, pole: int) -> NDArray:
    r"""The four eigenvalues [1/s] of the linearised vertical spin, from the closed-form :math:`s^4 + ps^2 + q`.

    Vectorised over ``omega3``:
    :math:`s = \pm\sqrt{(-p \pm\sqrt{p^2 - 4q})/2}` (complex square roots, with
    :math:`p^2 - 4q` in a factored form free of cancellation), each row sorted by
    real part, then imaginary part.  Stable spins have all real parts 0.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : array_like, shape S
        Spin :math:`\omega_3` [rad/s].
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    ndarray, shape S + (4,), complex
        The eigenvalues [1/s].

    Raises
    ------
    ValueError
        If ``omega3`` is not finite or ``pole`` is not +1 or -1.

    Examples
    --------
    The spin at θ = 0 is stable (purely imaginary roots); the inverted spin below
    :math:`\omega_c` (:func:`vertical_spin_threshold`) has a root with positive
    real part:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> vertical_spin_eigenvalues(top, [50.0, 100.0], +1).shape
    (2, 4)
    >>> bool(np.all(vertical_spin_eigenvalues(top, [50.0, 100.0], +1).real == 0))
    True
    >>> s = vertical_spin_eigenvalues(top, 0.9 * vertical_spin_threshold(top, -1), -1)
    >>> bool(s[-1].real > 0)
    True
    """
    w = np.asarray(omega3, dtype=float)
    if not np.all(np.isfinite(w)):
        raise ValueError("omega3 must be finite")
    p, _ = vertical_spin_coefficients(top, w, pole)
    root = np.sqrt(np.asarray(_discriminant(top, w, pole), dtype=complex))
    s2 = np.stack([(-p + root) / 2, (-p - root) / 2], axis=-1)
    s = np.concatenate([np.sqrt(s2), -np.sqrt(s2)], axis=-1).reshape(-1, 4)
    idx = np.lexsort((s.imag.T, s.real.T), axis=0).T          # per row: by real part, then imaginary part
    return np.take_along_axis(s, idx, axis=1).reshape(w.shape + (4,))


def _discriminant(top: "TippeTop", omega3, pole: int):
    r""":math:`p^2 - 4q = J^2\omega_3^2(J^2\omega_3^2 + 4\sigma mgR\alpha K)/K^4`, in this factored form
    (free of cancellation: at θ = 0 and ω3 = 0 it is exactly 0, a double root)."""
    K, J = _KJ(top, pole)
    jw2 = J**2 * np.asarray(omega3, dtype=float) ** 2
    return jw2 * (jw2 + 4 * pole * top.mgR * top.alpha * K) / K**4


def vertical_spin_stable(top: "TippeTop", omega3: float, pole: int) -> bool:
    r"""Whether the vertical spin is spectrally stable: :math:`p > 0` and :math:`p^2 \ge 4q`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : float
        Spin :math:`\omega_3` [rad/s].
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.

    Returns
    -------
    bool
        True if all four eigenvalues (:func:`vertical_spin_eigenvalues`) are imaginary.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1.

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> w_c = vertical_spin_threshold(top, -1)
    >>> vertical_spin_stable(top, 1.01 * w_c, -1), vertical_spin_stable(top, 0.99 * w_c, -1)
    (True, False)
    >>> vertical_spin_stable(top, 0.0, +1)
    True
    """
    pole = check_pole(pole)
    p, _ = vertical_spin_coefficients(top, float(omega3), pole)
    return bool(p > 0 and _discriminant(top, float(omega3), pole) >= 0)


# ----------------------------------------------------------------------------- check by simulation
def perturbed_vertical_spin(top: "TippeTop", omega3: float, t_eval, pole: int, tilt: float = 1e-3):
    r"""Simulate the vertical spin at ``pole`` with spin ω3 [rad/s] started with the axis tilted by ``tilt`` [rad].

    Initial Euler state :math:`(\theta_{\rm pole} \pm {\rm tilt}, 0, 0, 0, 0, \omega_3)`
    (θ = tilt at θ = 0, π − tilt at θ = π), integrated by
    :func:`ttlib.simulation.simulate` (the vector form, regular at the pole).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    omega3 : float
        Spin ω3 [rad/s].
    t_eval : array_like, shape (n,)
        Output times [s], increasing, starting at the initial time.
    pole : {+1, -1}
        +1 for θ = 0, -1 for θ = π.
    tilt : float, optional
        Initial tilt of the axis from the vertical [rad], ``0 < tilt < pi/2``;
        default 1e-3.

    Returns
    -------
    ttlib.simulation.Trajectory
        The rolling trajectory at the times ``t_eval``.

    Raises
    ------
    ValueError
        If ``pole`` is not +1 or -1, ``tilt`` is not in (0, π/2), or
        :func:`ttlib.simulation.simulate` rejects ``omega3`` or ``t_eval``.

    Examples
    --------
    Above :math:`\omega_c` the inverted spin stays near θ = π, below it the axis falls away:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> w_c, t = vertical_spin_threshold(top, -1), np.linspace(0.0, 0.5, 6)
    >>> bool(np.all(np.pi - perturbed_vertical_spin(top, 1.5 * w_c, t, -1).theta < 2e-3))
    True
    >>> bool(np.pi - perturbed_vertical_spin(top, 0.5 * w_c, t, -1).theta[-1] > 2e-2)
    True
    """
    from ..simulation import simulate
    pole = check_pole(pole)
    tilt = float(tilt)
    if not (np.isfinite(tilt) and 0.0 < tilt < np.pi / 2):
        raise ValueError(f"tilt must lie in (0, pi/2), got {tilt!r}")
    theta0 = tilt if pole == 1 else np.pi - tilt
    return simulate(top, np.array([theta0, 0.0, 0.0, 0.0, 0.0, float(omega3)]), t_eval)
