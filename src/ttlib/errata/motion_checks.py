r"""The exact checks of sections 1 to 3 of the paper (vectors, equations of motion, integrals),
one per record of :mod:`ttlib.errata`, against the Kane derivation at exact states."""
from __future__ import annotations

import sympy as sp

from .evaluation import compare, cross, dot
from .states import (  # noqa: F401
    compare_sliding, d_of_z, jellett_lam, oxa_dot,
)


# =========================================================================== the checks
# --- section 1 / 2: vectors ----------------------------------------------------------

def check_intro_jellett():
    r"""The evidence for the records ``intro-jellett``, ``prop2-lambda``: Jellett's integral in vector form.

    Returns
    -------
    Evidence
    """
    return compare(jellett_lam, lambda c: -dot(c.L, c.a), lambda c: -dot(c.L, c.a) / c.R,
                   detail="-L.a and -L.a/R against I1 phi_dot sin^2(theta) - (alpha - cos theta) I3 omega3")


def check_intro_energy_rate():
    r"""The evidence for the record ``intro-energy-rate``: energy decay of the sliding top.

    Returns
    -------
    Evidence
    """
    return compare_sliding(lambda s: dot(s["vA"], s["Ff"]),
                            detail="dE/dt = m v_CM.dv_CM/dt + omega.dL/dt + m g v_CM.zhat with "
                                   "F = g_n zhat + F_f (vertical reaction, horizontal friction) against v_A.F_f")


def check_omega_ref():
    r"""The evidence for the record ``sec2-omega-ref``: frame angular velocity.

    Returns
    -------
    Evidence
    """
    ref = lambda c: (cross(c.e1, c.e1_dot) + cross(c.e2, c.e2_dot) + cross(c.e3, c.e3_dot)) / 2  # noqa: E731
    return compare(ref, lambda c: -c.phd * c.s * c.e1 + c.thd * c.e2 + c.phd * c.c * c.e3,
                   detail="frame angular velocity (1/2) sum e_i x de_i/dt of the frame (phi, theta) in the Kane model")


def _omega_ref(c):
    return -c.phd * c.s * c.e1 + c.thd * c.e2 + c.phd * c.c * c.e3


def check_omega():
    r"""The evidence for the record ``sec2-omega``: angular velocity of the body.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: (c.omega, c.omega),
                   lambda c: (_omega_ref(c) + c.psd * c.e3,
                              -c.phd * c.s * c.e1 + c.thd * c.e2 + (c.psd + c.phd * c.c) * c.e3),
                   detail="both forms against Kane's angular velocity B.ang_vel_in(N)")


def check_frame_derivatives():
    r"""The evidence for the record ``sec2-frame-derivatives``: derivatives of the frame vectors.

    Returns
    -------
    Evidence
    """
    def printed(c):
        w = _omega_ref(c)
        return (cross(w, c.e1), c.phd * c.c * c.e2 - c.thd * c.e3,
                cross(w, c.e2), -c.phd * c.c * c.e1 - c.phd * c.s * c.e3,
                cross(w, c.e3), cross(c.omega, c.e3), c.thd * c.e1 + c.phd * c.s * c.e2)
    return compare(lambda c: (c.e1_dot, c.e1_dot, c.e2_dot, c.e2_dot, c.e3_dot, c.e3_dot, c.e3_dot), printed,
                   detail="every member against the time derivatives of the frame vectors")


def _P3(c):
    return c.e3 * c.e3.T


def check_inertia_inverse():
    r"""The evidence for the record ``sec2-inertia-inverse``: inverse inertia tensor.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.Imat.inv(),
                   lambda c: (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) / c.I1,
                   detail="against the matrix inverse of I1 1 + (I3 - I1) e3 e3^T")


def check_newton_euler():
    r"""The evidence for the record ``eq-ttnewton-ttdynamic``: motion of CM and rotation about CM under the contact force.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.L_dot, lambda c: cross(c.a, c.m * c.vC_dot + c.m * c.g * c.zhat),
                   detail="with F defined by (TTnewton), F = m dv_CM/dt + m g zhat, "
                          "(TTdynamic) dL/dt = a x F holds on Kane's motions")


def check_axis_equation():
    r"""The evidence for the record ``eq-ttnewtondyn-axis``: the axis moves with the body.

    Returns
    -------
    Evidence
    """
    def printed(c):
        Iinv = (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) / c.I1
        return (cross(c.omega, c.e3), cross(Iinv * c.L, c.e3),
                cross((c.L - (c.I3 - c.I1) / c.I3 * dot(c.L, c.e3) * c.e3) / c.I1, c.e3),
                cross(c.L, c.e3) / c.I1)
    return compare(lambda c: (c.e3_dot,) * 4, printed, detail="every member of the chain against d(e3)/dt")


def check_vertical_constraint():
    r"""The evidence for the record ``sec2-vertical-constraint``: the sphere stays on the plane.

    Returns
    -------
    Evidence
    """
    def printed(c):
        oxad = oxa_dot(c)
        sdd = c.vC_dot
        return (dot(c.zhat, sdd + oxad),
                dot(c.zhat, c.F - c.m * c.g * c.zhat + c.m * oxad),
                dot(c.zhat, c.F - c.m * c.g * c.zhat + c.m * oxad))
    return compare(lambda c: (0, 0, 0), printed,
                   detail="each member (with F = F_R, F_f = 0 when rolling) vanishes on Kane's motions")


def check_contact_velocity():
    r"""The evidence for the record ``sec2-contact-velocity``: the contact velocity is horizontal.

    Returns
    -------
    Evidence
    """
    def printed(c):
        vA = c.vC + cross(c.omega, c.a)
        return (dot(c.zhat, c.vC + c.a_dot), dot(c.zhat, c.vC + cross(c.omega, c.a)), dot(c.zhat, vA),
                dot(c.zhat, cross(c.omega, c.a)))
    return compare(lambda c: (0, 0, 0, dot(c.zhat, c.a_dot)), printed,
                   detail="each member vanishes on Kane's motions, and zhat.da/dt = zhat.(omega x a) holds "
                          "(da/dt itself is R alpha omega x e3, not omega x a)")


def check_normal_force():
    r"""The evidence for the record ``sec2-normal-force``: vertical reaction.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: dot(c.zhat, c.F), lambda c: c.m * c.g - c.m * dot(c.zhat, oxa_dot(c)),
                   detail="against the vertical component of F = m dv_CM/dt + m g zhat")


def check_submanifold():
    r"""The evidence for the record ``eq-submanifold``: the equations rewritten for the contact velocity.

    Returns
    -------
    Evidence
    """
    def printed(c):
        oxad = oxa_dot(c)
        vA_dot = c.vC_dot + oxad
        return (c.m * (vA_dot - oxad) - (c.F - c.m * c.g * c.zhat),
                c.L_dot - cross(c.a, c.m * c.g * c.zhat + c.m * vA_dot - c.m * oxad),
                cross(_omega_ref(c), c.e3) - c.e3_dot, cross(c.omega, c.e3) - c.e3_dot,
                cross(c.L, c.e3) / c.I1 - c.e3_dot,
                c.vC + cross(c.omega, c.a), vA_dot)
    return compare(lambda c: (sp.zeros(3, 1),) * 7, printed,
                   detail="residuals of (submanifold1)-(submanifold3), v_A and dv_A/dt on Kane's motions")


def check_prop1():
    r"""The evidence for the record ``eq-proprtt``: the closed rolling system and its contact force.

    Returns
    -------
    Evidence
    """
    def printed(c):
        oxad = oxa_dot(c)
        return (cross(c.a, c.m * c.g * c.zhat - c.m * oxad), cross(c.omega, c.e3),
                -c.m * oxad + c.m * c.g * c.zhat)
    return compare(lambda c: (c.L_dot, c.e3_dot, c.F), printed,
                   detail="d(I omega)/dt, d(e3)/dt and the contact force of Kane's motions")


# --- section 3 ------------------------------------------------------------------------

def check_frame_components():
    r"""The evidence for the record ``sec3-frame-components``: zhat, a and omega in the moving frame.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: (c.zhat, c.a, c.omega),
                   lambda c: (-c.s * c.e1 + c.c * c.e3, c.R * (c.s * c.e1 + (c.alpha - c.c) * c.e3),
                              -c.phd * c.s * c.e1 + c.thd * c.e2 + c.w3 * c.e3),
                   detail="zhat, a = R(alpha e3 - zhat) and omega of the Kane model")


def comp1(c):
    r"""The paper's expression ``comp1`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return (c.I3 * c.w3 * c.thd - 2 * c.I1 * c.phd * c.thd * cc - c.I1 * c.phdd * s
            + mR2 * A * (-c.phdd * s * A - 2 * c.phd * c.thd * cc * A - c.w3d * s - c.w3 * c.thd * cc))


def comp2(c):
    r"""The paper's expression ``comp2`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return (c.I1 * c.thdd - c.I1 * c.phd**2 * s * cc + c.I3 * c.w3 * c.phd * s
            + mR2 * s * (c.thd**2 * c.alpha + c.w3 * c.phd * s**2 + c.thdd * s + c.phd**2 * s**2 * A)
            + mR2 * A * (c.thdd * A - c.phd * c.w3 * s * cc - c.phd**2 * s * cc * A)
            + c.alpha * c.m * c.g * c.R * s)


def comp3(c):
    r"""The paper's expression ``comp3`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return c.I3 * c.w3d + mR2 * s * (2 * c.phd * c.thd * cc * A + c.phdd * s * A + c.w3d * s + c.w3 * c.thd * cc)


def check_comp(f):
    r"""The check of a component of the equations of motion as the paper prints it, ``f(c) = lhs - rhs``.

    Parameters
    ----------
    f : callable
        ``f(c)`` for a :class:`ttlib.errata.evaluation.Ctx`: the printed equation's
        left minus right side, evaluated at Kane's accelerations.

    Returns
    -------
    callable
        A check function, ``() -> Evidence``: exactly zero residual if the equation is correct.
    """
    return lambda: compare(lambda c: 0, f, detail="lhs - rhs at Kane's accelerations (exactly zero if correct)")


def _den(c):
    mR2 = c.m * c.R**2
    return c.I1 * c.I3 + mR2 * c.I1 * c.s**2 + mR2 * c.I3 * (c.alpha - c.c) ** 2


def thdd_paper(c):
    r"""The paper's expression ``thdd_paper`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return s / (c.I1 + mR2 * (A**2 + s**2)) * (
        c.phd**2 * (-mR2 * A * (1 - c.alpha * cc) + c.I1 * cc)
        + c.w3 * c.phd * (mR2 * (c.alpha * cc - 1) - c.I3) - mR2 * c.thd**2 * c.alpha - c.m * c.R * c.alpha * c.g)


def phdd_paper(c):
    r"""The paper's expression ``phdd_paper`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    mR2 = c.m * c.R**2
    return (c.w3 * c.thd / c.s * (c.I3**2 + mR2 * c.I3 * (1 - c.alpha * c.c)) / _den(c)
            - 2 * c.phd * c.thd * c.c / c.s)


def w3d_paper(c):
    r"""The paper's expression ``w3d_paper`` at the state ``c``.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        The expression at the state (exact).
    """
    mR2 = c.m * c.R**2
    return -c.w3 * c.thd * c.s * (mR2 * c.I3 * (c.alpha - c.c) + mR2 * c.I1 * c.c) / _den(c)


def check_acc(f, name):
    r"""The check of a printed formula for one acceleration against Kane's.

    Parameters
    ----------
    f : callable
        ``f(c)`` for a :class:`ttlib.errata.evaluation.Ctx`: the printed expression.
    name : str
        The attribute of the Ctx that holds Kane's value (``"thdd"``, ``"phdd"``, ``"w3d"``).

    Returns
    -------
    callable
        A check function, ``() -> Evidence``.
    """
    return lambda: compare(lambda c: getattr(c, name), f, detail=f"against Kane's {name}")


def _d_dot(c):
    """d/dt d(cos theta) = d'(z) dz/dt, z = cos theta."""
    dprime = -2 * c.beta * (c.alpha - c.z) - 2 * c.beta * c.gamma * c.z
    return dprime * (-c.s * c.thd)


def check_routh():
    # D = I3 w3 sqrt(d): dD/dt * 2 sqrt(d) / I3 = 2 dw3/dt d + w3 dd/dt (rational)
    r"""The evidence for the record ``sec3-routh``: Routh's integral is conserved.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: 0, lambda c: 2 * c.w3d * c.d + c.w3 * _d_dot(c),
                   detail="d/dt of I3 omega3 sqrt(d) along Kane's motions, times 2 sqrt(d)/I3")


def check_jellett():
    r"""The evidence for the records ``sec3-jellett``, ``eq-jellett``: Jellett's integral is conserved.

    Returns
    -------
    Evidence
    """
    def dlam(c):
        return (c.I1 * (c.phdd * c.s**2 + 2 * c.phd * c.s * c.c * c.thd)
                - c.s * c.thd * c.I3 * c.w3 - (c.alpha - c.c) * c.I3 * c.w3d)
    return compare(lambda c: 0, dlam, detail="d/dt of I1 phi_dot sin^2 - (alpha - cos) I3 omega3 along Kane's motions")


def _E_paper(c, phd=None, w3=None, thd=None):
    phd = c.phd if phd is None else phd
    w3 = c.w3 if w3 is None else w3
    thd = c.thd if thd is None else thd
    s, A = c.s, c.alpha - c.c
    return (sp.Rational(1, 2) * c.m * c.R**2 * (thd**2 * A**2 + s**2 * phd**2 * A**2 + 2 * s**2 * phd * w3 * A
                                                 + s**2 * w3**2 + thd**2 * s**2)
            + sp.Rational(1, 2) * (c.I1 * phd**2 * s**2 + c.I1 * thd**2 + c.I3 * w3**2)
            + c.m * c.g * c.R * (1 - c.alpha * c.c))


def check_energy():
    r"""The evidence for the records ``sec3-energy``, ``eq-energy``: the energy in Euler angles.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.E, _E_paper, detail="against Kane's T + m g z_C (RigidBody.kinetic_energy)")


def _D2_bracket(c, cz):
    mR2 = c.m * c.R**2
    return c.I1 * c.I3 + mR2 * c.I3 * (c.alpha - cz) ** 2 + mR2 * c.I1 * (1 - cz**2)


def check_prop2_D():
    r"""The evidence for the records ``prop2-d``, ``eq-routh``: Routh's integral in vector form.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: ((c.I3 * c.w3) ** 2 * c.d,) * 2,
                   lambda c: (dot(c.omega, c.e3) ** 2 * _D2_bracket(c, dot(c.zhat, c.e3)),
                              c.w3**2 * (c.I1 * c.I3 + c.m * c.R**2 * c.I3 * (c.alpha - c.c) ** 2
                                         + c.m * c.R**2 * c.I1 * c.s**2)),
                   detail="squares of both forms against (I3 omega3)^2 d, the conserved Routh integral")


def check_prop2_E():
    r"""The evidence for the record ``prop2-e``: the energy in vector form.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: (c.E, c.E),
                   lambda c: (c.m * dot(c.vC, c.vC) / 2 + dot(c.omega, c.L) / 2 + c.m * c.g * c.s_z[0],
                              _E_paper(c)),
                   detail="vector and coordinate forms against Kane's energy (s.zhat = height of CM)")


def check_proof_adot():
    r"""The evidence for the record ``proof-jellett``: the contact vector's rate in Jellett's proof.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.a_dot, lambda c: c.alpha * c.e3_dot - c.R * sp.zeros(3, 1),
                   lambda c: c.R * (c.alpha * c.e3_dot - sp.zeros(3, 1)),
                   detail="da/dt against alpha d(e3)/dt - R d(zhat)/dt and R(alpha d(e3)/dt - d(zhat)/dt)")


def check_proof_omega_inverse():
    r"""The evidence for the record ``proof-omega-inverse``: omega from L.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.omega,
                   lambda c: (sp.eye(3) + (c.I3 - c.I1) / c.I3 * _P3(c)) * c.L / c.I1,
                   lambda c: (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) * c.L / c.I1,
                   detail="I^{-1} L with '+' (printed) and '-' against Kane's omega")


def check_omega_dot_L():
    r"""The evidence for the record ``proof-omega-dot-l``: the identity used for dE/dt.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: dot(c.omega, c.L_dot), lambda c: dot(c.omega_dot, c.L),
                   detail="both sides along Kane's motions")


def check_proof_energy_rate():
    r"""The evidence for the record ``proof-energy-rate``: energy balance of the sliding top.

    Returns
    -------
    Evidence
    """
    def chain(sign):
        def f(s):
            c, F, vA, vCM = s["c"], s["F"], s["vA"], s["vCM"]
            oxa = cross(c.omega, c.a)
            return (dot(F, vA) - dot(oxa, F) + sign * dot(F, oxa)
                    + c.m * c.g * dot(vCM + oxa, c.zhat) - c.m * c.g * dot(vA, c.zhat))
        return f
    return compare_sliding(chain(-1), chain(+1),
                            detail="the middle member with -F.(omega x a) (printed) and +F.(omega x a) against "
                                   "m v.dv/dt + omega.dL/dt + m g ds/dt.zhat; the end member F.v_A agrees")


def check_routh_Ddot():
    r"""The evidence for the record ``proof-routh-ddot``: time derivative of D.

    Returns
    -------
    Evidence
    """
    def printed(c):
        z = dot(c.zhat, c.e3)
        dprime = -2 * c.beta * (c.alpha - z) - 2 * c.beta * c.gamma * z
        return 2 * dot(c.omega_dot, c.e3) * d_of_z(c, z) + dot(c.omega, c.e3) * dprime

    def corrected(c):
        z = dot(c.zhat, c.e3)
        dprime = -2 * c.beta * (c.alpha - z) - 2 * c.beta * c.gamma * z
        return (2 * dot(c.omega_dot, c.e3) * d_of_z(c, z)
                + dot(c.omega, c.e3) * dprime * dot(cross(c.e3, c.zhat), c.omega))
    return compare(lambda c: 2 * c.w3d * c.d + c.w3 * _d_dot(c), printed, corrected,
                   detail="numerators (times 2 sqrt(d)/I3) against d/dt(omega3 d^{1/2}) 2 d^{1/2} along Kane's "
                          "motions (which is 0); d' = dd/dz")


def check_deriverouth():
    r"""The evidence for the record ``eq-deriverouth``: the 3-component used for dD/dt.

    Returns
    -------
    Evidence
    """
    def printed(c):
        z = dot(c.zhat, c.e3)
        w3d = dot(c.omega_dot, c.e3)
        return (dot(c.e3, c.L_dot) / c.I3,
                c.beta * (w3d * (z * c.alpha - 1) - dot(c.omega_dot, c.zhat) * (c.alpha - z)
                          + c.alpha * dot(c.omega, c.e3) * dot(cross(c.e3, c.zhat), c.omega)))
    return compare(lambda c: (dot(c.omega_dot, c.e3),) * 2, printed,
                   detail="both members against omega_dot.e3 of Kane's motions")


def check_e1():
    r"""The evidence for the record ``proof-routh-e1``: 1 in terms of 3 and zhat.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.e1, lambda c: (c.e3 * dot(c.zhat, c.e3) - c.zhat) / sp.sqrt(1 - dot(c.zhat, c.e3) ** 2),
                   detail="against the frame vector e1")
