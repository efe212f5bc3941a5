r"""Symbolic derivations of the rolling tippe top (sympy).

Everything the book states as a formula is derived here from the vector
equations of motion, not copied from the paper.  The chapters display these
objects and the tests check the numerical code in :mod:`ttlib.equations` and
:mod:`ttlib.integrals` against them.

Conventions (the paper's, Section 2):

* the moving frame :math:`(\hat 1, \hat 2, \hat 3)` has :math:`\hat 3` on the
  symmetry axis and :math:`\hat 2` horizontal; it rotates with
  :math:`\omega_{\rm ref} = -\dot\varphi\sin\theta\,\hat 1 + \dot\theta\,\hat 2
  + \dot\varphi\cos\theta\,\hat 3`;
* in that frame :math:`\hat z = (-\sin\theta, 0, \cos\theta)`,
  :math:`a = R(\sin\theta, 0, \alpha - \cos\theta)`,
  :math:`\omega = (-\dot\varphi\sin\theta, \dot\theta, \omega_3)`,
  :math:`L = (I_1\omega_1, I_1\omega_2, I_3\omega_3)`.

All functions are cached: the first call costs a few seconds, later calls
nothing.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .derivation_cache import cached

__all__ = [
    "t", "m", "R", "alpha", "I1", "I3", "g",
    "theta", "phi", "psi", "omega3",
    "frame_vectors", "vector_equation_components", "euler_accelerations",
    "paper_component_equations", "paper_euler_accelerations",
    "integral_expressions", "integral_time_derivatives", "separation", "paper_separation",
    "jellett_coordinate_form", "paper_integrals", "corrected_special_cases",
    "V_lambda0_curvature", "convexity_cubic_at_alpha", "h_prime_numerator",
]

#: the time t [s] (a real sympy symbol)
t = sp.Symbol("t", real=True)
#: the parameters m [kg], R [m], I1, I3 [kg m²] and g [m/s²] of :class:`~ttlib.top.TippeTop` (positive sympy symbols)
m, R, I1, I3, g = sp.symbols("m R I_1 I_3 g", positive=True)
#: the offset α of the centre of mass in units of R [-] (a positive sympy symbol)
alpha = sp.Symbol("alpha", positive=True)

#: the Euler angle θ(t) [rad], the inclination of the symmetry axis (a sympy function of :data:`t`)
theta = sp.Function("theta", real=True)(t)
#: the Euler angle φ(t) [rad], the azimuth of the symmetry axis (a sympy function of :data:`t`)
phi = sp.Function("varphi", real=True)(t)
#: the Euler angle ψ(t) [rad], the rotation about the symmetry axis (a sympy function of :data:`t`)
psi = sp.Function("psi", real=True)(t)
#: the spin ω3(t) = ψ̇ + φ̇ cos θ [rad/s] (a sympy function of :data:`t`)
omega3 = sp.Function("omega_3", real=True)(t)


def _d(expr: sp.Expr) -> sp.Expr:
    return sp.diff(expr, t)


@lru_cache(maxsize=None)
def frame_vectors() -> dict[str, sp.Matrix]:
    r"""Components in the moving frame of :math:`\hat z`, :math:`a`, :math:`\omega`, :math:`L`, :math:`\omega_{\rm ref}`.

    .. math::

       \hat z &= (-\sin\theta, 0, \cos\theta),\quad
       a = R(\sin\theta, 0, \alpha-\cos\theta),\\
       \omega &= (-\dot\varphi\sin\theta, \dot\theta, \omega_3),\quad
       L = (I_1\omega_1, I_1\omega_2, I_3\omega_3),\\
       \omega_{\rm ref} &= (-\dot\varphi\sin\theta, \dot\theta, \dot\varphi\cos\theta).

    Returns
    -------
    dict of str to sympy.Matrix
        ``"zhat"``, ``"a"`` [m], ``"omega"`` [rad/s], ``"L"`` [kg m²/s],
        ``"omega_ref"`` [rad/s]: 3×1 matrices of components along
        :math:`(\hat 1, \hat 2, \hat 3)`, in the functions
        :data:`theta`, :data:`phi`, :data:`omega3` of :data:`t` and the
        parameter symbols.

    Examples
    --------
    :math:`a = R(\alpha\hat 3 - \hat z)`:

    >>> import sympy as sp
    >>> v = frame_vectors()
    >>> sp.simplify(v["a"] - R * (alpha * sp.Matrix([0, 0, 1]) - v["zhat"])) == sp.zeros(3, 1)
    True
    """
    s, c = sp.sin(theta), sp.cos(theta)
    zhat = sp.Matrix([-s, 0, c])
    a = R * sp.Matrix([s, 0, alpha - c])
    omega = sp.Matrix([-_d(phi) * s, _d(theta), omega3])
    L = sp.Matrix([I1 * omega[0], I1 * omega[1], I3 * omega[2]])
    omega_ref = sp.Matrix([-_d(phi) * s, _d(theta), _d(phi) * c])
    return {"zhat": zhat, "a": a, "omega": omega, "L": L, "omega_ref": omega_ref}


def _frame_derivative(x: sp.Matrix) -> sp.Matrix:
    """Inertial time derivative of a vector given by its moving-frame components."""
    w = frame_vectors()["omega_ref"]
    return x.diff(t) + w.cross(x)


@lru_cache(maxsize=None)
def vector_equation_components() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""Components along :math:`\hat 1,\hat 2,\hat 3` of Proposition 1.

    Returns the three expressions
    :math:`\dot L - a\times[m g\hat z - m\,(\omega\times a)^{\cdot}]`, each of
    which vanishes on a rolling motion.  They are linear in
    :math:`\ddot\theta, \ddot\varphi, \dot\omega_3`.

    Returns
    -------
    tuple of 3 sympy.Expr
        The components along :math:`\hat 1, \hat 2, \hat 3` [kg m²/s²],
        expanded, in the functions :data:`theta`, :data:`phi`,
        :data:`omega3` of :data:`t` and their derivatives.

    See Also
    --------
    paper_component_equations : The paper's printed form of the same.

    Examples
    --------
    The top at rest upright, θ ≡ 0 without spin, is an equilibrium, and the
    paper's printed components agree with these:

    >>> import sympy as sp
    >>> eqs = vector_equation_components()
    >>> [sp.simplify(e.subs(omega3, 0).subs(theta, 0).doit()) for e in eqs]
    [0, 0, 0]
    >>> [sp.expand(a - b) for a, b in zip(eqs, paper_component_equations())]
    [0, 0, 0]
    """
    v = frame_vectors()
    a, zhat, omega, L = v["a"], v["zhat"], v["omega"], v["L"]
    lhs = _frame_derivative(L)
    rhs = a.cross(m * g * zhat - m * _frame_derivative(omega.cross(a)))
    return tuple(sp.expand(lhs[i] - rhs[i]) for i in range(3))


@lru_cache(maxsize=None)
def euler_accelerations() -> dict[str, sp.Expr]:
    r"""The coordinate equations, solved for the highest derivatives.

    Read from the on-disk cache (:mod:`ttlib.derivation_cache`) when it is
    current, otherwise derived by :func:`_derive_euler_accelerations` (~5 s).

    Returns
    -------
    dict
        ``{"theta_ddot": ..., "phi_ddot": ..., "omega3_dot": ...}`` [rad/s²]
        in terms of the plain real symbols ``theta, theta_dot, phi_dot,
        omega_3`` (θ, θ̇, φ̇, ω3; also returned under ``"symbols"``, in that
        order) and the parameters.

    See Also
    --------
    ttlib.equations.euler_rhs : The numerical form.
    ttlib.kane.kane_accelerations : An independent derivation.

    Examples
    --------
    The numerical right-hand side agrees with these formulas:

    >>> import numpy as np
    >>> import sympy as sp
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.equations import euler_rhs
    >>> acc = euler_accelerations()
    >>> th, thd, phd, w3 = acc["symbols"]
    >>> point = {m: top.m, R: top.R, alpha: top.alpha, I1: top.I1, I3: top.I3, g: top.g,
    ...          th: 0.7, thd: 1.5, phd: 3.0, w3: 60.0}
    >>> exact = [float(acc[k].subs(point)) for k in ("theta_ddot", "phi_ddot", "omega3_dot")]
    >>> bool(np.allclose(exact, euler_rhs(top, 0.0, [0.7, 0, 0, 1.5, 3.0, 60.0])[3:], rtol=1e-12))
    True
    """
    return cached("symbolic_euler_accelerations", _derive_euler_accelerations,
                  depends=_EULER_DEPENDS)


def _derive_euler_accelerations() -> dict[str, sp.Expr]:
    """Fresh derivation behind :func:`euler_accelerations` (no cache)."""
    th, thd, phd, w3 = sp.symbols("theta theta_dot phi_dot omega_3", real=True)
    thdd, phdd, w3d = sp.symbols("theta_ddot phi_ddot omega3_dot", real=True)
    subs = [
        (sp.Derivative(theta, (t, 2)), thdd),
        (sp.Derivative(phi, (t, 2)), phdd),
        (sp.Derivative(omega3, t), w3d),
        (sp.Derivative(theta, t), thd),
        (sp.Derivative(phi, t), phd),
    ]
    eqs = [e.subs(subs).subs({omega3: w3}).subs({theta: th}) for e in vector_equation_components()]
    sol = sp.solve(eqs, [thdd, phdd, w3d], dict=True)[0]
    return {
        "theta_ddot": sp.simplify(sol[thdd]),
        "phi_ddot": sp.simplify(sol[phdd]),
        "omega3_dot": sp.simplify(sol[w3d]),
        "symbols": (th, thd, phd, w3),
    }


#: functions whose source enters the cache fingerprint of the accelerations
_EULER_DEPENDS = (frame_vectors, _frame_derivative, vector_equation_components)


def paper_component_equations() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""The paper's component equations of Section 3, transcribed as printed.

    Equations ``eq:firstcomp``–``eq:thirdcomp`` of the paper's LaTeX source.
    Each is returned as ``lhs - rhs``; they are in the same Euler-angle
    functions of ``t`` as :func:`vector_equation_components`.

    Returns
    -------
    tuple of 3 sympy.Expr
        The three equations [kg m²/s²].

    See Also
    --------
    vector_equation_components : The derived components (an example there
        compares the two).
    """
    s, c = sp.sin(theta), sp.cos(theta)
    thd, phd = _d(theta), _d(phi)
    thdd, phdd, w3d = _d(thd), _d(phd), _d(omega3)
    w3 = omega3
    A = alpha - c
    first = (I3 * w3 * thd - 2 * I1 * phd * thd * c - I1 * phdd * s
             + m * R**2 * A * (-phdd * s * A - 2 * phd * thd * c * A - w3d * s - w3 * thd * c))
    second = (I1 * thdd - I1 * phd**2 * s * c + I3 * w3 * phd * s
              + m * R**2 * s * (thd**2 * alpha + w3 * phd * s**2 + thdd * s + phd**2 * s**2 * A)
              + m * R**2 * A * (thdd * A - phd * w3 * s * c - phd**2 * s * c * A)
              + alpha * m * g * R * s)
    third = I3 * w3d + m * R**2 * s * (2 * phd * thd * c * A + phdd * s * A + w3d * s + w3 * thd * c)
    return first, second, third


def paper_euler_accelerations() -> dict[str, sp.Expr]:
    r"""The paper's coordinate equations, as printed, in the plain symbols of :func:`euler_accelerations`.

    Equations ``eq:ttmacddtheta``–``eq:ttmacdomega`` (``eq:theequations``)
    of the paper's LaTeX source, Section 3.

    Returns
    -------
    dict
        ``{"theta_ddot", "phi_ddot", "omega3_dot"}`` [rad/s²], sympy
        expressions.

    See Also
    --------
    euler_accelerations : The derived form.

    Examples
    --------
    They agree with the derived accelerations (at an exact rational point,
    :math:`\cos\theta = 3/5`):

    >>> import sympy as sp
    >>> acc, paper = euler_accelerations(), paper_euler_accelerations()
    >>> th, thd, phd, w3 = acc["symbols"]
    >>> point = {m: sp.Rational(1, 50), R: sp.Rational(1, 50), alpha: sp.Rational(3, 10),
    ...          I1: sp.Rational(47, 10**7), I3: sp.Rational(5, 10**6), g: sp.Rational(981, 100),
    ...          th: sp.acos(sp.Rational(3, 5)), thd: 1, phd: 2, w3: 30}
    >>> [sp.nsimplify(sp.simplify((acc[k] - paper[k]).subs(point))) for k in paper]
    [0, 0, 0]
    """
    th, thd, phd, w3 = euler_accelerations()["symbols"]
    s, c = sp.sin(th), sp.cos(th)
    A = alpha - c
    mR2 = m * R**2
    theta_ddot = s / (I1 + mR2 * (A**2 + s**2)) * (
        phd**2 * (-mR2 * A * (1 - alpha * c) + I1 * c)
        + w3 * phd * (mR2 * (alpha * c - 1) - I3)
        - mR2 * thd**2 * alpha - m * R * alpha * g)
    den = I1 * I3 + mR2 * I1 * s**2 + mR2 * I3 * A**2
    phi_ddot = (w3 * thd / s * (I3**2 + mR2 * I3 * (1 - alpha * c)) / den
                - 2 * phd * thd * c / s)
    omega3_dot = -w3 * thd * s * (mR2 * I3 * A + mR2 * I1 * c) / den
    return {"theta_ddot": theta_ddot, "phi_ddot": phi_ddot, "omega3_dot": omega3_dot}


@lru_cache(maxsize=None)
def integral_expressions() -> dict[str, sp.Expr]:
    r"""D, λ and E built from the vector objects.

    * :math:`D = (\omega\cdot\hat 3)\,[I_1I_3 + mR^2I_3(\alpha-\hat z\cdot\hat 3)^2
      + mR^2I_1(1-(\hat z\cdot\hat 3)^2)]^{1/2}`,
    * :math:`\lambda = -L\cdot a / R` (the paper's coordinate formula; the paper's
      :math:`-L\cdot a` carries an extra factor :math:`R`),
    * :math:`E = \tfrac12 m v_{CM}^2 + \tfrac12\omega\cdot L + m g\,s\cdot\hat z`
      with :math:`v_{CM} = -\omega\times a` and :math:`s\cdot\hat z = R(1-\alpha\cos\theta)`.

    Returns
    -------
    dict
        ``{"D", "lambda"}`` [kg m²/s] and ``{"E"}`` [J], sympy expressions
        in the Euler-angle functions of ``t``.

    See Also
    --------
    ttlib.integrals.integrals : The numerical form.

    Examples
    --------
    Jellett's integral is the paper's coordinate formula:

    >>> import sympy as sp
    >>> lam = integral_expressions()["lambda"]
    >>> printed = I1 * sp.diff(phi, t) * sp.sin(theta)**2 - (alpha - sp.cos(theta)) * I3 * omega3
    >>> sp.expand(lam - printed)
    0
    """
    v = frame_vectors()
    a, zhat, omega, L = v["a"], v["zhat"], v["omega"], v["L"]
    e3 = sp.Matrix([0, 0, 1])
    cz = zhat.dot(e3)
    D = omega.dot(e3) * sp.sqrt(I1 * I3 + m * R**2 * I3 * (alpha - cz) ** 2 + m * R**2 * I1 * (1 - cz**2))
    lam = sp.expand(-L.dot(a) / R)
    vcm = -omega.cross(a)
    E = sp.Rational(1, 2) * m * vcm.dot(vcm) + sp.Rational(1, 2) * omega.dot(L) + m * g * R * (1 - alpha * sp.cos(theta))
    return {"D": D, "lambda": lam, "E": sp.expand(E)}


@lru_cache(maxsize=None)
def integral_time_derivatives() -> dict[str, sp.Expr]:
    r"""Compute dD/dt, dλ/dt, dE/dt on rolling motions, reduced exactly: each is identically zero.

    The second derivatives are eliminated with :func:`euler_accelerations`.
    Each derivative is then written over one denominator in
    :math:`s = \sin\theta`, :math:`c = \cos\theta`, and its numerator is
    reduced modulo :math:`s^2 + c^2 - 1` as a polynomial in :math:`s`; the
    remainder :math:`A(c) + B(c)\,s` vanishes for every θ only if
    :math:`A = B = 0`.  Read from the on-disk cache when current, otherwise
    derived afresh (~2 s).

    Returns
    -------
    dict
        ``{"D", "lambda", "E"}``: the simplified time derivatives
        [kg m²/s², kg m²/s², W], sympy expressions in the plain symbols of
        :func:`euler_accelerations`.

    Examples
    --------
    >>> integral_time_derivatives()
    {'D': 0, 'lambda': 0, 'E': 0}
    """
    return cached("symbolic_integral_time_derivatives", _derive_integral_time_derivatives,
                  depends=_EULER_DEPENDS + (_derive_euler_accelerations, integral_expressions))


def _derive_integral_time_derivatives() -> dict[str, sp.Expr]:
    """Fresh derivation behind :func:`integral_time_derivatives` (no cache)."""
    acc = euler_accelerations()
    th, thd, phd, w3 = acc["symbols"]
    subs = [
        (sp.Derivative(theta, (t, 2)), acc["theta_ddot"]),
        (sp.Derivative(phi, (t, 2)), acc["phi_ddot"]),
        (sp.Derivative(omega3, t), acc["omega3_dot"]),
        (sp.Derivative(theta, t), thd),
        (sp.Derivative(phi, t), phd),
    ]
    # Each derivative, written over one denominator in sin(th) -> s, cos(th) -> c, is reduced
    # exactly: its numerator modulo s^2 + c^2 - 1 (as a polynomial in s) is A(c) + B(c) s,
    # which vanishes for every th only if A = B = 0.  Far cheaper than sp.simplify.
    s, c = sp.symbols("s c", real=True)
    out = {}
    for name, expr in integral_expressions().items():
        dexpr = sp.diff(expr, t).subs(subs).subs({omega3: w3}).subs({theta: th})
        num, den = sp.fraction(sp.together(dexpr.subs({sp.sin(th): s, sp.cos(th): c})))
        rem = sp.rem(sp.expand(num), s**2 + c**2 - 1, s)
        out[name] = sp.factor(rem.subs({s: sp.sin(th), c: sp.cos(th)}) / den.subs({s: sp.sin(th), c: sp.cos(th)}))
    return out


@lru_cache(maxsize=None)
def separation() -> dict[str, sp.Expr]:
    r"""Derive :math:`g(z)` and :math:`V(z, D, \lambda)` from the energy.

    Starting from :func:`integral_expressions` (E built from the vectors),
    replace :math:`\cos\theta\to z`, :math:`\sin^2\theta \to 1 - z^2`, eliminate
    :math:`\dot\varphi` with Jellett's integral and :math:`\omega_3` with Routh's.
    Then :math:`E = g(z)\dot\theta^2 + V(z, D, \lambda)`.

    Returns
    -------
    dict
        ``{"g": g(z), "V": V(z, D, lam), "d": d(z), "symbols": (z, D, lam, theta_dot)}``:
        g in kg m², V in J, d dimensionless; z, D, λ, θ̇ real symbols.
        Not cached on disk: the first call takes about 2 s.

    See Also
    --------
    paper_separation : The paper's printed g and V.
    """
    z = sp.Symbol("z", real=True)
    D, lam = sp.symbols("D lambda", real=True)
    thd, phd, w3 = sp.symbols("theta_dot phi_dot omega_3", real=True)
    beta = m * R**2 / I3
    gamma = I1 / I3
    d = gamma + beta * (alpha - z) ** 2 + beta * gamma * (1 - z**2)
    E = integral_expressions()["E"]
    E = E.subs({sp.Derivative(theta, t): thd, sp.Derivative(phi, t): phd}).subs(omega3, w3)
    E = sp.expand(E).subs(sp.sin(theta) ** 2, 1 - sp.cos(theta) ** 2)
    E = sp.expand(E).subs(sp.cos(theta), z)
    assert not E.has(theta), "sin(theta) left over in E"
    w3_of = D / (I3 * sp.sqrt(d))
    phd_of = (lam + (alpha - z) * I3 * w3_of) / (I1 * (1 - z**2))
    E = E.subs({phd: phd_of, w3: w3_of})
    g_z = sp.simplify(E.coeff(thd, 2))
    V_z = sp.simplify(E.subs(thd, 0))
    return {"g": g_z, "V": V_z, "d": d, "symbols": (z, D, lam, thd)}


def paper_separation() -> dict[str, sp.Expr]:
    r"""The paper's g(cos θ) and V(z, D, λ), as printed, in the symbols of :func:`separation`.

    Equation ``eq:sepeq`` of the paper's LaTeX source (Section 4):

    .. math::

       g(z) &= \tfrac12 I_3\bigl(\beta((\alpha-z)^2 + 1 - z^2) + \gamma\bigr),\\
       V &= mgR(1-\alpha z) + \frac{1}{2I_3 d(z)}\Bigl[\frac{M^2(\beta(\alpha-z)^2+\gamma)}{\gamma^2(1-z^2)}\\
         &\qquad + D^2(\beta(1-z^2)+1) + \frac{2D\beta(\alpha-z)M}{\gamma}\Bigr],

    with :math:`M = \lambda\sqrt{d(z)} + (\alpha-z)D`.

    Returns
    -------
    dict
        ``{"g", "V"}``: sympy expressions [kg m², J].

    See Also
    --------
    separation : The derived g and V.
    """
    z, D, lam, _ = separation()["symbols"]
    beta = m * R**2 / I3
    gamma = I1 / I3
    d = gamma + beta * (alpha - z) ** 2 + gamma * beta * (1 - z**2)
    g_z = sp.Rational(1, 2) * I3 * (beta * ((alpha - z) ** 2 + 1 - z**2) + gamma)
    M = lam * sp.sqrt(d) + (alpha - z) * D
    V_z = m * g * R * (1 - alpha * z) + 1 / (2 * I3 * d) * (
        M**2 * (beta * (alpha - z) ** 2 + gamma) / (gamma**2 * (1 - z**2))
        + D**2 * (beta * (1 - z**2) + 1)
        + 2 * D * beta * (alpha - z) * M / gamma)
    return {"g": g_z, "V": V_z}


def jellett_coordinate_form() -> sp.Expr:
    r"""Jellett's integral as the coordinate formula, :math:`I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3`.

    It equals :math:`-L\cdot a/R` of :func:`frame_vectors` (the paper's
    :math:`\lambda = -L\cdot a` has an extra factor R).

    Returns
    -------
    sympy.Expr
        λ [kg m²/s] in the functions of ``t`` of :func:`integral_expressions`.

    Examples
    --------
    >>> import sympy as sp
    >>> sp.simplify(jellett_coordinate_form() - integral_expressions()["lambda"])
    0
    """
    s, c = sp.sin(theta), sp.cos(theta)
    return I1 * _d(phi) * s**2 - (alpha - c) * I3 * omega3


def paper_integrals() -> dict[str, sp.Expr]:
    """The paper's E and D in Euler angles, as printed, in the functions of ``t`` of :func:`integral_expressions`.

    Returns
    -------
    dict
        ``"E"`` [J] and ``"D"`` [kg m²/s] -> sympy expression, transcribed from the
        paper (the errata compare them with :func:`integral_expressions`).
    """
    s, c = sp.sin(theta), sp.cos(theta)
    thd, phd, w3 = _d(theta), _d(phi), omega3
    A = alpha - c
    mR2 = m * R**2
    E_printed = (sp.Rational(1, 2) * mR2 * (thd**2 * A**2 + s**2 * phd**2 * A**2 + 2 * s**2 * phd * w3 * A
                                             + s**2 * w3**2 + thd**2 * s**2)
                 + sp.Rational(1, 2) * (I1 * phd**2 * s**2 + I1 * thd**2 + I3 * w3**2)
                 + m * g * R * (1 - alpha * c))
    D_printed = w3 * sp.sqrt(I1 * I3 + mR2 * I3 * A**2 + mR2 * I1 * s**2)
    return {"E": E_printed, "D": D_printed}


def corrected_special_cases() -> dict[str, sp.Expr]:
    r"""The paper's special cases of the separation equation, corrected, in the symbols of :func:`separation`.

    ``"V_lambda0"``: V at λ = 0 (list item c), ``"V_D0"``: V at D = 0 (item d),
    ``"g"``: g(z) (item b):

    .. math::

       V|_{\lambda=0} &= \frac{D^2}{2I_3d}\Bigl[\beta(1-z^2) + 1
           + \frac{(\alpha-z)^2(\beta(\alpha-z)^2+\gamma)}{\gamma^2(1-z^2)}\\
           &\qquad + \frac{2\beta(\alpha-z)^2}{\gamma}\Bigr] + mgR(1-\alpha z),\\
       V|_{D=0} &= \frac{\lambda^2(mR^2(\alpha-z)^2 + I_1)}{2I_1^2(1-z^2)} + mgR(1-\alpha z),\\
       g &= \tfrac12\bigl(I_1 + mR^2((\alpha-z)^2 + 1 - z^2)\bigr).

    Returns
    -------
    dict
        ``"V_lambda0"``, ``"V_D0"`` [J] and ``"g"`` [kg m²] -> sympy expression.
    """
    sep = separation()
    z, Dz, lz, _ = sep["symbols"]
    mR2 = m * R**2
    beta_s, gamma_s = mR2 / I3, I1 / I3
    d_z = sep["d"]
    V_c = Dz**2 / (2 * I3 * d_z) * (beta_s * (1 - z**2) + 1
                                    + (alpha - z) ** 2 / (gamma_s**2 * (1 - z**2)) * (beta_s * (alpha - z) ** 2 + gamma_s)
                                    + 2 * beta_s * (alpha - z) ** 2 / gamma_s) + m * g * R * (1 - alpha * z)
    V_d = lz**2 / (2 * I1**2 * (1 - z**2)) * (mR2 * (alpha - z) ** 2 + I1) + m * g * R * (1 - alpha * z)
    g_b = sp.Rational(1, 2) * (I1 + mR2 * ((alpha - z) ** 2 + 1 - z**2))
    return {"V_lambda0": V_c, "V_D0": V_d, "g": g_b}


def V_lambda0_curvature() -> sp.Expr:
    r""":math:`\partial_z^2 V(z, D, 0)`, factored (V of :func:`separation`; the appendix's list c, convexity).

    Returns
    -------
    sympy.Expr
        In the symbols ``z, D`` of :func:`separation` and the parameters [J]; its
        sign decides the convexity of V at λ = 0.
    """
    z, _, lam, _ = separation()["symbols"]
    V0 = separation()["V"].subs(lam, 0)
    return sp.factor(sp.simplify(sp.diff(V0, z, 2)))


def convexity_cubic_at_alpha() -> sp.Expr:
    r"""The cubic of the paper's convexity argument at its local maximum z = α, factored.

    .. math::

       p(z) = z^3 - \tfrac32\frac{1+\alpha^2}{\alpha}z^2 + 3z - \frac{1+\alpha^2}{2\alpha},
       \qquad p(\alpha) = -\frac{(\alpha^2-1)^2}{2\alpha}.

    Returns
    -------
    sympy.Expr
        :math:`p(\alpha)` in a positive symbol ``alpha`` [-]; negative for α ≠ 1.

    Examples
    --------
    >>> convexity_cubic_at_alpha()
    -(alpha - 1)**2*(alpha + 1)**2/(2*alpha)
    """
    a, z = sp.symbols("alpha z", positive=True)
    p = z**3 - sp.Rational(3, 2) * (1 + a**2) / a * z**2 + 3 * z - (1 + a**2) / (2 * a)
    return sp.factor(p.subs(z, a))


def h_prime_numerator() -> sp.Expr:
    r""":math:`h'(z)\,d^{3/2}` for :math:`h = (\alpha - z)/\sqrt d`, :math:`d = \gamma + \beta(\alpha-z)^2 + \beta\gamma(1-z^2)`, factored.

    The result, :math:`\gamma(\alpha\beta z - \beta - 1)`, is negative on
    [−1, 1] for α < 1, so h is strictly decreasing (the paper prints h' without
    the minus sign).

    Returns
    -------
    sympy.Expr
        In plain positive symbols ``alpha, beta, gamma, z`` [-].

    Examples
    --------
    >>> h_prime_numerator()
    gamma*(alpha*beta*z - beta - 1)
    """
    a, b, c, z = sp.symbols("alpha beta gamma z", positive=True)
    d = c + b * (a - z)**2 + b * c * (1 - z**2)
    return sp.factor(sp.simplify(sp.diff((a - z) / sp.sqrt(d), z) * d**sp.Rational(3, 2)))
