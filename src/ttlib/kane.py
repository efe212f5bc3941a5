r"""An independent derivation of the rolling top with Kane's method.

:mod:`ttlib.symbolic` derives the equations of motion from the vector
equations of the paper's Proposition 1.  This module derives them a second
time, from scratch, with :class:`sympy.physics.mechanics.KanesMethod`; the
tests compare the two.  Nothing here uses :mod:`ttlib.symbolic`'s equations:
only its parameter symbols are shared (plain :class:`sympy.Symbol` objects).

Model
-----
* inertial frame :math:`N`, the plane :math:`z = 0`, gravity :math:`-m g\hat z`;
* body frame :math:`B` = ``N.orientnew("B", "Body", (phi, theta, psi), "ZYZ")``,
  i.e. :math:`Q = R_z(\varphi)R_y(\theta)R_z(\psi)`, so
  :math:`\hat 3 = (\sin\theta\cos\varphi, \sin\theta\sin\varphi, \cos\theta)`;
* centre of mass :math:`C` at :math:`(x, y, R(1-\alpha\cos\theta))` (the
  holonomic constraint imposed directly); contact point
  :math:`A = C + a`, :math:`a = R(\alpha\hat 3 - \hat z)`;
* central inertia :math:`\operatorname{diag}(I_1, I_1, I_3)` in :math:`B`;
* coordinates :math:`q = (\theta, \varphi, \psi, x, y)`, speeds
  :math:`u_1 = \dot\theta`, :math:`u_2 = \dot\varphi`,
  :math:`u_3 = \omega_3 = \dot\psi + \dot\varphi\cos\theta = \omega\cdot\hat 3`,
  :math:`u_4 = \dot x`, :math:`u_5 = \dot y`;
* rolling: the horizontal components of :math:`v_A = v_C + \omega\times a`
  vanish (velocity constraints, :math:`u_4, u_5` dependent); the vertical
  component vanishes identically by the holonomic constraint.  The contact
  force acts at a point of zero velocity and does no virtual work, so the only
  load is gravity.

Costs: :func:`kane_system` about 0.6 s; :func:`kane_accelerations` (solved and
simplified) about 2 s on the first call, :func:`kane_energy` 0.2 s.  Everything
is cached (later calls are free); importing the module builds nothing.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import sympy as sp

from .derivation_cache import cached
from .symbolic import I1, I3, R, alpha, g, m

if TYPE_CHECKING:  # pragma: no cover
    from sympy.physics.vector import Vector

__all__ = ["kane_system", "kane_accelerations", "kane_accelerations_numeric",
           "kane_energy", "kane_angular_momentum_about_cm", "kane_contact_vector", "plain_symbols"]

#: keys of the parameter mapping accepted by :func:`kane_accelerations_numeric` (str to sympy.Symbol)
PARAMETERS = {"m": m, "R": R, "alpha": alpha, "I1": I1, "I3": I3, "g": g}


@lru_cache(maxsize=None)
def plain_symbols() -> dict[str, sp.Symbol]:
    """The plain state symbols.

    ``theta, theta_dot, phi_dot, omega_3`` are created exactly as in
    :func:`ttlib.symbolic.euler_accelerations` (same names, ``real=True``),
    so they compare equal to its ``"symbols"``; ``varphi`` and ``psi`` are
    for the orientation-dependent objects (vectors in :math:`N`).

    Returns
    -------
    dict of str to sympy.Symbol
        Keys ``"theta"``, ``"theta_dot"``, ``"phi_dot"``, ``"omega_3"``,
        ``"varphi"``, ``"psi"`` (angles in rad, rates in rad/s).

    Examples
    --------
    >>> from ttlib.symbolic import euler_accelerations
    >>> P = plain_symbols()
    >>> tuple(P[k] for k in ("theta", "theta_dot", "phi_dot", "omega_3")) == euler_accelerations()["symbols"]
    True
    """
    th, thd, phd, w3 = sp.symbols("theta theta_dot phi_dot omega_3", real=True)
    ph, ps = sp.symbols("varphi psi", real=True)
    return {"theta": th, "theta_dot": thd, "phi_dot": phd, "omega_3": w3, "varphi": ph, "psi": ps}


@lru_cache(maxsize=None)
def kane_system() -> dict[str, Any]:
    """Build the Kane model and form Kane's equations.

    About 0.6–1 s on the first call (cached in memory afterwards).

    Returns
    -------
    dict
        ``"kane"`` (the :class:`~sympy.physics.mechanics.KanesMethod`, after
        ``kanes_equations``), ``"fr"``, ``"frstar"``, ``"N"``, ``"B"``, the
        points ``"O"``, ``"C"`` (centre of mass), ``"A"`` (contact point),
        ``"body"``, ``"loads"``, ``"q"``, ``"u"`` (dynamicsymbols),
        ``"kd_eqs"``, ``"velocity_constraints"``, ``"qdot"`` (the solved
        kinematic equations), ``"u_dependent"`` (:math:`u_4, u_5` in terms of
        :math:`q, u_1, u_2, u_3`), ``"to_plain"`` (a function replacing
        dynamicsymbols by the plain symbols of :func:`plain_symbols`).

    See Also
    --------
    kane_accelerations : The accelerations solved from this system.
    """
    from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                         dynamicsymbols, inertia)

    th, ph, ps, x, y = dynamicsymbols("theta varphi psi x y")
    u1, u2, u3, u4, u5 = dynamicsymbols("u1:6")
    q = [th, ph, ps, x, y]
    u = [u1, u2, u3, u4, u5]

    N = ReferenceFrame("N")
    B = N.orientnew("B", "Body", (ph, th, ps), "ZYZ")

    kd_eqs = [th.diff() - u1,
              ph.diff() - u2,
              ps.diff() - (u3 - u2 * sp.cos(th)),     # u3 = omega3 = psi' + phi' cos(theta)
              x.diff() - u4,
              y.diff() - u5]
    qdot = sp.solve(kd_eqs, [qi.diff() for qi in q], dict=True)[0]

    # angular velocity in terms of the speeds (sympy's ZYZ ang_vel, q' eliminated)
    B.set_ang_vel(N, B.ang_vel_in(N).subs(qdot))

    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x + y * N.y + R * (1 - alpha * sp.cos(th)) * N.z)
    C.set_vel(N, C.pos_from(O).dt(N).subs(qdot))
    A = C.locatenew("A", R * (alpha * B.z - N.z))
    A.v2pt_theory(C, N, B)                             # v_A = v_C + omega x a
    vA = A.vel(N)
    velocity_constraints = [vA.dot(N.x), vA.dot(N.y)]
    u_dependent = sp.solve(velocity_constraints, [u4, u5], dict=True)[0]

    body = RigidBody("top", C, B, m, (inertia(B, I1, I1, I3), C))
    loads = [(C, -m * g * N.z)]

    kane = KanesMethod(N, q_ind=q, u_ind=[u1, u2, u3], u_dependent=[u4, u5],
                       kd_eqs=kd_eqs, velocity_constraints=velocity_constraints)
    fr, frstar = kane.kanes_equations([body], loads)

    P = plain_symbols()
    speeds = {u1: P["theta_dot"], u2: P["phi_dot"], u3: P["omega_3"]}
    angles = {th: P["theta"], ph: P["varphi"], ps: P["psi"]}

    def to_plain(expr):
        """Eliminate q' and u4, u5, then replace u1..u3 and the angles by plain symbols."""
        return sp.sympify(expr).subs(qdot).subs(u_dependent).subs(speeds).subs(angles)

    return {"kane": kane, "fr": fr, "frstar": frstar, "N": N, "B": B, "O": O, "C": C, "A": A,
            "body": body, "loads": loads, "q": q, "u": u, "kd_eqs": kd_eqs,
            "velocity_constraints": velocity_constraints, "qdot": qdot,
            "u_dependent": u_dependent, "to_plain": to_plain}


@lru_cache(maxsize=None)
def _plain_system() -> tuple[sp.Matrix, sp.Matrix]:
    r"""Kane's mass matrix and forcing (5×5, 5×1) in plain symbols.

    The rows are the three dynamical equations and the time derivatives of the
    two velocity constraints; the unknowns are
    :math:`(\dot u_1, \dot u_2, \dot u_3, \dot u_4, \dot u_5)`.  Read from
    the on-disk cache (:mod:`ttlib.derivation_cache`) when it is current.
    """
    M, F = cached("kane_plain_system", _derive_plain_system, depends=(kane_system, plain_symbols))
    return M, F


def _derive_plain_system() -> tuple[sp.Matrix, sp.Matrix]:
    """Fresh derivation behind :func:`_plain_system` (no cache)."""
    S = kane_system()
    kane, to_plain = S["kane"], S["to_plain"]
    M = kane.mass_matrix.applyfunc(to_plain)
    F = kane.forcing.applyfunc(to_plain)
    return M, F


@lru_cache(maxsize=None)
def kane_accelerations() -> dict[str, Any]:
    r""":math:`\ddot\theta, \ddot\varphi, \dot\omega_3` from Kane's equations, simplified.

    The linear system is solved at :math:`\varphi = \psi = 0`: the dynamics is
    invariant under rotations about :math:`\hat z` (:math:`\varphi`) and about
    the symmetry axis (:math:`\psi`), so the accelerations do not depend on
    them.  (Solving at general :math:`\varphi, \psi` and simplifying did not
    finish in 5 minutes; :func:`kane_accelerations_numeric` keeps :math:`\varphi, \psi`
    and the tests check the independence.)

    Returns
    -------
    dict
        ``{"theta_ddot", "phi_ddot", "omega3_dot"}`` [rad/s²] in the symbols
        ``theta, theta_dot, phi_dot, omega_3`` (also returned under
        ``"symbols"``, in that order) and ``m, R, alpha, I_1, I_3, g``.
        Read from the on-disk cache when it is current.

    See Also
    --------
    ttlib.symbolic.euler_accelerations : The derivation from the vector equations.

    Examples
    --------
    Kane's method and the vector equations give the same accelerations
    (compared at a point, which is fast; the tests compare the expressions):

    >>> import sympy as sp
    >>> from ttlib import symbolic as S
    >>> kane, vec = kane_accelerations(), S.euler_accelerations()
    >>> th, thd, phd, w3 = kane["symbols"]
    >>> point = {S.m: sp.Rational(1, 50), S.R: sp.Rational(1, 50), S.alpha: sp.Rational(3, 10),
    ...          S.I1: sp.Rational(47, 10**7), S.I3: sp.Rational(5, 10**6), S.g: sp.Rational(981, 100),
    ...          th: sp.acos(sp.Rational(3, 5)), thd: 1, phd: 2, w3: 30}
    >>> [sp.nsimplify(sp.simplify((kane[k] - vec[k]).subs(point))) for k in ("theta_ddot", "phi_ddot", "omega3_dot")]
    [0, 0, 0]
    """
    return cached("kane_accelerations", _derive_kane_accelerations,
                  depends=(kane_system, plain_symbols, _derive_plain_system))


def _derive_kane_accelerations() -> dict:
    """Fresh derivation behind :func:`kane_accelerations` (no cache)."""
    P = plain_symbols()
    M, F = _plain_system()
    at0 = {P["varphi"]: 0, P["psi"]: 0}
    M = M.subs(at0).applyfunc(sp.trigsimp)
    F = F.subs(at0).applyfunc(sp.trigsimp)
    sol = M.LUsolve(F)
    th = P["theta"]
    names = ("theta_ddot", "phi_ddot", "omega3_dot")
    # rational functions of sin, cos: cancel, use sin^2 = 1 - cos^2, factor
    # (sp.simplify gives the same in ~5 s instead of ~0.3 s)
    out = {name: sp.factor(sp.cancel(sp.cancel(sol[i]).subs(sp.sin(th) ** 2, 1 - sp.cos(th) ** 2)))
           for i, name in enumerate(names)}
    out["symbols"] = (P["theta"], P["theta_dot"], P["phi_dot"], P["omega_3"])
    return out


def _numbers(params: Mapping[str, object], state: Mapping[str, object] | Sequence[object]) -> dict:
    P = plain_symbols()
    if not isinstance(state, Mapping):
        keys = ("theta", "phi", "psi", "theta_dot", "phi_dot", "omega3")
        state = dict(zip(keys, state, strict=True))
    subs = {PARAMETERS[k]: sp.sympify(v) for k, v in params.items()}
    missing = set(PARAMETERS) - set(params)
    if missing:
        raise ValueError(f"missing parameters: {sorted(missing)}")
    subs.update({P["theta"]: sp.sympify(state["theta"]),
                 P["varphi"]: sp.sympify(state.get("phi", 0)),
                 P["psi"]: sp.sympify(state.get("psi", 0)),
                 P["theta_dot"]: sp.sympify(state["theta_dot"]),
                 P["phi_dot"]: sp.sympify(state["phi_dot"]),
                 P["omega_3"]: sp.sympify(state["omega3"])})
    return subs


def kane_accelerations_numeric(params: Mapping[str, object],
                               state: Mapping[str, object] | Sequence[object],
                               digits: int = 50) -> dict[str, sp.Expr]:
    r"""Evaluate Kane's accelerations at given numbers: numbers first, then the linear solve.

    Parameters
    ----------
    params : mapping
        ``m, R, alpha, I1, I3, g`` (sympy numbers, e.g. :class:`~sympy.Rational`).
    state : mapping or sequence
        ``(theta, phi, psi, theta_dot, phi_dot, omega3)`` in ttlib's Euler-state
        order, or a mapping with those keys (``phi``, ``psi`` default to 0).
        Angles may be exact expressions such as ``acos(Rational(3, 5))``, for
        which sine and cosine are rational and so is the result.
    digits : int, optional
        If, after substitution, some entry of the linear system is not a
        rational number (e.g. ``sin(1/3)``), the system is evaluated to this
        many significant digits before solving (an exact solve with
        unevaluated transcendental entries is correct but very slow).
        Ignored when every entry is rational: then the solve is exact.

    Returns
    -------
    dict
        ``{"theta_ddot", "phi_ddot", "omega3_dot"}``: :class:`~sympy.Rational`
        when the system is rational, otherwise :class:`~sympy.Float` with
        ``digits`` digits (working precision a few digits higher).  Unlike :func:`kane_accelerations`
        this keeps the :math:`\varphi, \psi` dependence of the raw equations.
        Units rad/s² for SI inputs.

    Raises
    ------
    ValueError
        If a key of ``PARAMETERS`` is missing from ``params``, or a sequence
        ``state`` does not have exactly 6 entries.
    KeyError
        If ``params`` has a key that is not one of ``m, R, alpha, I1, I3, g``,
        or a mapping ``state`` lacks ``theta``, ``theta_dot``, ``phi_dot`` or
        ``omega3``.

    See Also
    --------
    kane_accelerations : The symbolic accelerations.

    Examples
    --------
    The book's default top, exactly, at :math:`\cos\theta = 3/5`: the result is
    rational, and it agrees with the numerical equations of
    :mod:`ttlib.equations`:

    >>> import numpy as np
    >>> import sympy as sp
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.equations import euler_rhs
    >>> params = dict(m=sp.Rational(1, 50), R=sp.Rational(1, 50), alpha=sp.Rational(3, 10),
    ...               I1=sp.Rational(47, 15625000), I3=sp.Rational(1, 312500), g=sp.Rational(981, 100))
    >>> acc = kane_accelerations_numeric(params, (sp.acos(sp.Rational(3, 5)), 0, 0, 1, 2, 30))
    >>> all(v.is_Rational for v in acc.values())
    True
    >>> numeric = euler_rhs(top, 0.0, [np.arccos(0.6), 0, 0, 1, 2, 30])[3:]
    >>> bool(np.allclose([float(v) for v in acc.values()], numeric, rtol=1e-12))
    True
    """
    subs = _numbers(params, state)
    M, F = _plain_system()
    Mn = M.xreplace(subs)
    Fn = F.xreplace(subs)
    if not all(e.is_Rational for e in list(Mn) + list(Fn)):
        work = digits + 10
        Mn = Mn.evalf(work)
        Fn = Fn.evalf(work)
        sol = Mn.LUsolve(Fn).evalf(digits)
        return {"theta_ddot": sol[0], "phi_ddot": sol[1], "omega3_dot": sol[2]}
    sol = Mn.LUsolve(Fn)
    return {"theta_ddot": sol[0], "phi_ddot": sol[1], "omega3_dot": sol[2]}


def _reduce_angles(expr: sp.Expr, angles) -> sp.Expr:
    r"""Expand and rewrite :math:`\sin^2 x = 1 - \cos^2 x` for each angle ``x``.

    A polynomial in :math:`\sin x, \cos x` then takes its unique form
    :math:`p(\cos x) + \sin x\,q(\cos x)`, so terms that cancel on the
    unit circle do cancel (a much cheaper ``trigsimp`` for polynomials).
    """
    expr = sp.expand(expr)
    for x in angles:
        expr = sp.expand(expr.subs(sp.sin(x) ** 2, 1 - sp.cos(x) ** 2))
    return expr


@lru_cache(maxsize=None)
def kane_energy() -> sp.Expr:
    r"""Kinetic plus potential energy from the mechanics objects, in plain symbols.

    :math:`E = T + m g z_C` with ``T = RigidBody.kinetic_energy(N)`` (which
    includes :math:`\tfrac12 m v_C^2`, :math:`v_C` from the rolling
    constraints) and :math:`z_C = R(1-\alpha\cos\theta)`.  After reducing
    :math:`\sin^2 = 1-\cos^2` in :math:`\varphi` and :math:`\psi` it depends
    on ``theta, theta_dot, phi_dot, omega_3`` only (the tests check this).

    Returns
    -------
    sympy.Expr
        E [J] in the plain symbols of :func:`plain_symbols` and the
        parameters, collected in m.

    See Also
    --------
    ttlib.symbolic.integral_expressions : The energy from the vector objects.
    """
    S = kane_system()
    N, C, O = S["N"], S["C"], S["O"]
    T = S["body"].kinetic_energy(N)
    V = m * g * C.pos_from(O).dot(N.z)
    E = S["to_plain"](T + V)
    P = plain_symbols()
    return sp.collect(_reduce_angles(E, (P["varphi"], P["psi"])), m)


@lru_cache(maxsize=None)
def kane_angular_momentum_about_cm() -> "Vector":
    r"""Angular momentum about the centre of mass, ``RigidBody.angular_momentum(C, N)``.

    Returns
    -------
    sympy.physics.vector.Vector
        L [kg m²/s] expressed in :math:`N` (``kane_system()["N"]``), its
        components in the plain symbols
        ``theta, varphi, psi, theta_dot, phi_dot, omega_3``.

    See Also
    --------
    kane_contact_vector : The vector a, for Jellett's :math:`\lambda = -L\cdot a/R`.
    """
    S = kane_system()
    N = S["N"]
    L = S["body"].angular_momentum(S["C"], N).express(N)
    return sum((S["to_plain"](L.dot(e)) * e for e in (N.x, N.y, N.z)), sp.S.Zero * N.x)


@lru_cache(maxsize=None)
def kane_contact_vector() -> "Vector":
    r"""The vector :math:`a` from the centre of mass to the contact point, in :math:`N`, plain symbols.

    Returns
    -------
    sympy.physics.vector.Vector
        :math:`a = R(\alpha\hat 3 - \hat z)` [m] expressed in :math:`N`,
        components in the plain symbols ``theta, varphi`` and ``R, alpha``.
    """
    S = kane_system()
    N = S["N"]
    a = S["A"].pos_from(S["C"]).express(N)
    return sum((S["to_plain"](a.dot(e)) * e for e in (N.x, N.y, N.z)), sp.S.Zero * N.x)
