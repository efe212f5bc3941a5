r"""The check functions of :mod:`ttlib.errata`, one per record.

Each ``_chk_*`` function returns an :class:`ttlib.errata_checks.Evidence`:
it evaluates the paper's formula as printed (and the corrected form) and the
reference from the Kane derivation (:mod:`ttlib.kane`, through
:mod:`ttlib.errata_checks`) at exact states, or decides a polynomial claim
with exact arithmetic.  The records that use them are in :mod:`ttlib.errata`.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from . import errata_checks as X
from .errata_checks import Ctx, Evidence, claim, compare, contexts, cross, dot, energy_at

# =========================================================================== helpers
def _oxa_dot(c: Ctx) -> sp.Matrix:
    r""":math:`\frac{d}{dt}(\omega\times a)`."""
    return cross(c.omega_dot, c.a) + cross(c.omega, c.a_dot)


def _lam(c: Ctx) -> sp.Expr:
    """Jellett's integral, coordinate form (conserved: see record sec3-jellett)."""
    return c.I1 * c.phd * c.s**2 - (c.alpha - c.c) * c.I3 * c.w3


def _D(c: Ctx) -> sp.Expr:
    return c.I3 * c.w3 * sp.sqrt(c.d)


def _dfun(c: Ctx, z):
    return c.gamma + c.beta * (c.alpha - z) ** 2 + c.beta * c.gamma * (1 - z**2)


def _V_sepeq(c: Ctx, z, D, lam):
    """The paper's V(z, D, lambda), equation (sepeq), as printed."""
    d = _dfun(c, z)
    M = lam * sp.sqrt(d) + (c.alpha - z) * D
    b, gm = c.beta, c.gamma
    return c.m * c.g * c.R * (1 - c.alpha * z) + 1 / (2 * c.I3 * d) * (
        M**2 * (b * (c.alpha - z) ** 2 + gm) / (gm**2 * (1 - z**2))
        + D**2 * (b * (1 - z**2) + 1) + 2 * D * b * (c.alpha - z) * M / gm)


def _g_sepeq(c: Ctx, z):
    return sp.Rational(1, 2) * c.I3 * (c.beta * ((c.alpha - z) ** 2 + 1 - z**2) + c.gamma)


def _V_ref(c: Ctx) -> sp.Expr:
    """V at the state: Kane's energy with theta_dot = 0."""
    return energy_at(c.params, c.theta, 0, c.phd, c.w3)


def _g_ref(c: Ctx) -> sp.Expr:
    """g at the state: coefficient of theta_dot^2 in Kane's energy."""
    return energy_at(c.params, c.theta, 1, c.phd, c.w3) - _V_ref(c)


def _with_rates(c: Ctx, phd, w3) -> Ctx:
    """A shallow copy of ``c`` with other rates (no new accelerations: only for energy-type checks)."""
    new = object.__new__(Ctx)
    new.__dict__.update(c.__dict__)
    new.phd, new.w3 = phd, w3
    return new


def _states_lambda0() -> tuple[Ctx, ...]:
    """States with lambda = 0 (phi_dot from Jellett's integral)."""
    return tuple(_with_rates(c, (c.alpha - c.c) * c.I3 * c.w3 / (c.I1 * c.s**2), c.w3) for c in contexts())


def _states_D0() -> tuple[Ctx, ...]:
    """States with D = 0 (omega_3 = 0)."""
    return tuple(_with_rates(c, c.phd, 0) for c in contexts())


def _states_both0() -> tuple[Ctx, ...]:
    return tuple(_with_rates(c, 0, 0) for c in contexts())


# --------------------------------------------------------------------------- sliding data
@lru_cache(maxsize=None)
def _sliding_data() -> tuple[dict, ...]:
    """Random sliding data at the exact states: v_A (horizontal), F_f (horizontal), g_n, and the rates they imply."""
    rng = random.Random(41)
    out = []
    for c in contexts():
        r = lambda: sp.Rational(rng.randint(-999, 999), 1000)  # noqa: E731
        vA = sp.Matrix([r(), r(), 0])
        Ff = sp.Matrix([r(), r(), 0]) * c.m * c.g
        gn = c.m * c.g * sp.Rational(rng.randint(100, 2000), 1000)
        F = gn * c.zhat + Ff
        vCM = vA - cross(c.omega, c.a)
        vCM_dot = (F - c.m * c.g * c.zhat) / c.m             # (TTnewton)
        L_dot = cross(c.a, F)                                 # (TTdynamic)
        Edot = c.m * dot(vCM, vCM_dot) + dot(c.omega, L_dot) + c.m * c.g * dot(vCM, c.zhat)
        out.append({"c": c, "vA": vA, "Ff": Ff, "gn": gn, "F": F, "vCM": vCM, "L_dot": L_dot, "Edot": Edot})
    return tuple(out)


def _compare_sliding(printed, corrected=None, detail=""):
    data = _sliding_data()
    rp = max(X.residual(printed(s), s["Edot"]) for s in data)
    rc = None if corrected is None else max(X.residual(corrected(s), s["Edot"]) for s in data)
    return Evidence(rp <= X.TOL, None if rc is None else rc <= X.TOL, rp, rc, len(data), detail)


# --------------------------------------------------------------------------- Lagrange top
@lru_cache(maxsize=None)
def _lt_symbols():
    th, thd, phd, psd = sp.symbols("theta theta_dot phi_dot psi_dot", real=True)
    I1, I3, mgl = sp.symbols("I_1 I_3 mgl", positive=True)
    Lag = (sp.Rational(1, 2) * I1 * (thd**2 + phd**2 * sp.sin(th) ** 2)
           + sp.Rational(1, 2) * I3 * (psd + phd * sp.cos(th)) ** 2 - mgl * sp.cos(th))
    return {"th": th, "thd": thd, "phd": phd, "psd": psd, "I1": I1, "I3": I3, "mgl": mgl, "Lag": Lag}


@lru_cache(maxsize=None)
def _lt_states(n: int = 6, poles: bool = False) -> tuple[dict, ...]:
    rng = random.Random(1976 + poles)
    S = _lt_symbols()
    out = []
    for i in range(n):
        q = lambda lo, hi: sp.Rational(rng.randint(lo, hi), 100)  # noqa: E731
        I3 = q(10, 200)
        vals = {S["I1"]: I3 * q(50, 300) / 100, S["I3"]: I3, S["mgl"]: q(-200, 200),
                S["thd"]: q(-300, 300), S["phd"]: q(-300, 300), S["psd"]: q(-900, 900)}
        if poles:
            vals[S["th"]] = sp.S.Zero if i % 2 == 0 else sp.pi
        else:
            t = sp.Rational(rng.randint(1, 40), rng.randint(1, 40))
            vals[S["th"]] = sp.acos((1 - t**2) / (1 + t**2))
        out.append(vals)
    return tuple(out)


def _lt_compare(reference, printed, corrected=None, poles=False, detail=""):
    states = _lt_states(poles=poles)
    S = _lt_symbols()

    def ev(f, v):
        return [sp.sympify(e).xreplace(v) for e in f(S)]
    rp = max(X.residual(ev(printed, v), ev(reference, v)) for v in states)
    rc = None if corrected is None else max(X.residual(ev(corrected, v), ev(reference, v)) for v in states)
    return Evidence(rp <= X.TOL, None if rc is None else rc <= X.TOL, rp, rc, len(states), detail)


def _lt_integrals(S):
    """L3 = dL/dpsi_dot, Lz = dL/dphi_dot, E = sum qdot dL/dqdot - L (Noether / Legendre)."""
    Lag = S["Lag"]
    L3 = sp.diff(Lag, S["psd"])
    Lz = sp.diff(Lag, S["phd"])
    E = sum(v * sp.diff(Lag, v) for v in (S["thd"], S["phd"], S["psd"])) - Lag
    return L3, Lz, E


# =========================================================================== the checks
# --- section 1 / 2: vectors ----------------------------------------------------------

def _chk_intro_jellett():
    return compare(_lam, lambda c: -dot(c.L, c.a), lambda c: -dot(c.L, c.a) / c.R,
                   detail="-L.a and -L.a/R against I1 phi_dot sin^2(theta) - (alpha - cos theta) I3 omega3")


def _chk_intro_energy_rate():
    return _compare_sliding(lambda s: dot(s["vA"], s["Ff"]),
                            detail="dE/dt = m v_CM.dv_CM/dt + omega.dL/dt + m g v_CM.zhat with "
                                   "F = g_n zhat + F_f (vertical reaction, horizontal friction) against v_A.F_f")


def _chk_omega_ref():
    ref = lambda c: (cross(c.e1, c.e1_dot) + cross(c.e2, c.e2_dot) + cross(c.e3, c.e3_dot)) / 2  # noqa: E731
    return compare(ref, lambda c: -c.phd * c.s * c.e1 + c.thd * c.e2 + c.phd * c.c * c.e3,
                   detail="frame angular velocity (1/2) sum e_i x de_i/dt of the frame (phi, theta) in the Kane model")


def _omega_ref(c):
    return -c.phd * c.s * c.e1 + c.thd * c.e2 + c.phd * c.c * c.e3


def _chk_omega():
    return compare(lambda c: (c.omega, c.omega),
                   lambda c: (_omega_ref(c) + c.psd * c.e3,
                              -c.phd * c.s * c.e1 + c.thd * c.e2 + (c.psd + c.phd * c.c) * c.e3),
                   detail="both forms against Kane's angular velocity B.ang_vel_in(N)")


def _chk_frame_derivatives():
    def printed(c):
        w = _omega_ref(c)
        return (cross(w, c.e1), c.phd * c.c * c.e2 - c.thd * c.e3,
                cross(w, c.e2), -c.phd * c.c * c.e1 - c.phd * c.s * c.e3,
                cross(w, c.e3), cross(c.omega, c.e3), c.thd * c.e1 + c.phd * c.s * c.e2)
    return compare(lambda c: (c.e1_dot, c.e1_dot, c.e2_dot, c.e2_dot, c.e3_dot, c.e3_dot, c.e3_dot), printed,
                   detail="every member against the time derivatives of the frame vectors")


def _P3(c):
    return c.e3 * c.e3.T


def _chk_inertia_inverse():
    return compare(lambda c: c.Imat.inv(),
                   lambda c: (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) / c.I1,
                   detail="against the matrix inverse of I1 1 + (I3 - I1) e3 e3^T")


def _chk_newton_euler():
    return compare(lambda c: c.L_dot, lambda c: cross(c.a, c.m * c.vC_dot + c.m * c.g * c.zhat),
                   detail="with F defined by (TTnewton), F = m dv_CM/dt + m g zhat, "
                          "(TTdynamic) dL/dt = a x F holds on Kane's motions")


def _chk_axis_equation():
    def printed(c):
        Iinv = (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) / c.I1
        return (cross(c.omega, c.e3), cross(Iinv * c.L, c.e3),
                cross((c.L - (c.I3 - c.I1) / c.I3 * dot(c.L, c.e3) * c.e3) / c.I1, c.e3),
                cross(c.L, c.e3) / c.I1)
    return compare(lambda c: (c.e3_dot,) * 4, printed, detail="every member of the chain against d(e3)/dt")


def _chk_vertical_constraint():
    def printed(c):
        oxad = _oxa_dot(c)
        sdd = c.vC_dot
        return (dot(c.zhat, sdd + oxad),
                dot(c.zhat, c.F - c.m * c.g * c.zhat + c.m * oxad),
                dot(c.zhat, c.F - c.m * c.g * c.zhat + c.m * oxad))
    return compare(lambda c: (0, 0, 0), printed,
                   detail="each member (with F = F_R, F_f = 0 when rolling) vanishes on Kane's motions")


def _chk_contact_velocity():
    def printed(c):
        vA = c.vC + cross(c.omega, c.a)
        return (dot(c.zhat, c.vC + c.a_dot), dot(c.zhat, c.vC + cross(c.omega, c.a)), dot(c.zhat, vA),
                dot(c.zhat, cross(c.omega, c.a)))
    return compare(lambda c: (0, 0, 0, dot(c.zhat, c.a_dot)), printed,
                   detail="each member vanishes on Kane's motions, and zhat.da/dt = zhat.(omega x a) holds "
                          "(da/dt itself is R alpha omega x e3, not omega x a)")


def _chk_normal_force():
    return compare(lambda c: dot(c.zhat, c.F), lambda c: c.m * c.g - c.m * dot(c.zhat, _oxa_dot(c)),
                   detail="against the vertical component of F = m dv_CM/dt + m g zhat")


def _chk_submanifold():
    def printed(c):
        oxad = _oxa_dot(c)
        vA_dot = c.vC_dot + oxad
        return (c.m * (vA_dot - oxad) - (c.F - c.m * c.g * c.zhat),
                c.L_dot - cross(c.a, c.m * c.g * c.zhat + c.m * vA_dot - c.m * oxad),
                cross(_omega_ref(c), c.e3) - c.e3_dot, cross(c.omega, c.e3) - c.e3_dot,
                cross(c.L, c.e3) / c.I1 - c.e3_dot,
                c.vC + cross(c.omega, c.a), vA_dot)
    return compare(lambda c: (sp.zeros(3, 1),) * 7, printed,
                   detail="residuals of (submanifold1)-(submanifold3), v_A and dv_A/dt on Kane's motions")


def _chk_prop1():
    def printed(c):
        oxad = _oxa_dot(c)
        return (cross(c.a, c.m * c.g * c.zhat - c.m * oxad), cross(c.omega, c.e3),
                -c.m * oxad + c.m * c.g * c.zhat)
    return compare(lambda c: (c.L_dot, c.e3_dot, c.F), printed,
                   detail="d(I omega)/dt, d(e3)/dt and the contact force of Kane's motions")


# --- section 3 ------------------------------------------------------------------------

def _chk_frame_components():
    return compare(lambda c: (c.zhat, c.a, c.omega),
                   lambda c: (-c.s * c.e1 + c.c * c.e3, c.R * (c.s * c.e1 + (c.alpha - c.c) * c.e3),
                              -c.phd * c.s * c.e1 + c.thd * c.e2 + c.w3 * c.e3),
                   detail="zhat, a = R(alpha e3 - zhat) and omega of the Kane model")


def _comp1(c):
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return (c.I3 * c.w3 * c.thd - 2 * c.I1 * c.phd * c.thd * cc - c.I1 * c.phdd * s
            + mR2 * A * (-c.phdd * s * A - 2 * c.phd * c.thd * cc * A - c.w3d * s - c.w3 * c.thd * cc))


def _comp2(c):
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return (c.I1 * c.thdd - c.I1 * c.phd**2 * s * cc + c.I3 * c.w3 * c.phd * s
            + mR2 * s * (c.thd**2 * c.alpha + c.w3 * c.phd * s**2 + c.thdd * s + c.phd**2 * s**2 * A)
            + mR2 * A * (c.thdd * A - c.phd * c.w3 * s * cc - c.phd**2 * s * cc * A)
            + c.alpha * c.m * c.g * c.R * s)


def _comp3(c):
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return c.I3 * c.w3d + mR2 * s * (2 * c.phd * c.thd * cc * A + c.phdd * s * A + c.w3d * s + c.w3 * c.thd * cc)


def _chk_comp(f):
    return lambda: compare(lambda c: 0, f, detail="lhs - rhs at Kane's accelerations (exactly zero if correct)")


def _den(c):
    mR2 = c.m * c.R**2
    return c.I1 * c.I3 + mR2 * c.I1 * c.s**2 + mR2 * c.I3 * (c.alpha - c.c) ** 2


def _thdd_paper(c):
    s, cc, A, mR2 = c.s, c.c, c.alpha - c.c, c.m * c.R**2
    return s / (c.I1 + mR2 * (A**2 + s**2)) * (
        c.phd**2 * (-mR2 * A * (1 - c.alpha * cc) + c.I1 * cc)
        + c.w3 * c.phd * (mR2 * (c.alpha * cc - 1) - c.I3) - mR2 * c.thd**2 * c.alpha - c.m * c.R * c.alpha * c.g)


def _phdd_paper(c):
    mR2 = c.m * c.R**2
    return (c.w3 * c.thd / c.s * (c.I3**2 + mR2 * c.I3 * (1 - c.alpha * c.c)) / _den(c)
            - 2 * c.phd * c.thd * c.c / c.s)


def _w3d_paper(c):
    mR2 = c.m * c.R**2
    return -c.w3 * c.thd * c.s * (mR2 * c.I3 * (c.alpha - c.c) + mR2 * c.I1 * c.c) / _den(c)


def _chk_acc(f, name):
    return lambda: compare(lambda c: getattr(c, name), f, detail=f"against Kane's {name}")


def _d_dot(c):
    """d/dt d(cos theta) = d'(z) dz/dt, z = cos theta."""
    dprime = -2 * c.beta * (c.alpha - c.z) - 2 * c.beta * c.gamma * c.z
    return dprime * (-c.s * c.thd)


def _chk_routh():
    # D = I3 w3 sqrt(d): dD/dt * 2 sqrt(d) / I3 = 2 dw3/dt d + w3 dd/dt (rational)
    return compare(lambda c: 0, lambda c: 2 * c.w3d * c.d + c.w3 * _d_dot(c),
                   detail="d/dt of I3 omega3 sqrt(d) along Kane's motions, times 2 sqrt(d)/I3")


def _chk_jellett():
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


def _chk_energy():
    return compare(lambda c: c.E, _E_paper, detail="against Kane's T + m g z_C (RigidBody.kinetic_energy)")


def _D2_bracket(c, cz):
    mR2 = c.m * c.R**2
    return c.I1 * c.I3 + mR2 * c.I3 * (c.alpha - cz) ** 2 + mR2 * c.I1 * (1 - cz**2)


def _chk_prop2_D():
    return compare(lambda c: ((c.I3 * c.w3) ** 2 * c.d,) * 2,
                   lambda c: (dot(c.omega, c.e3) ** 2 * _D2_bracket(c, dot(c.zhat, c.e3)),
                              c.w3**2 * (c.I1 * c.I3 + c.m * c.R**2 * c.I3 * (c.alpha - c.c) ** 2
                                         + c.m * c.R**2 * c.I1 * c.s**2)),
                   detail="squares of both forms against (I3 omega3)^2 d, the conserved Routh integral")


def _chk_prop2_E():
    return compare(lambda c: (c.E, c.E),
                   lambda c: (c.m * dot(c.vC, c.vC) / 2 + dot(c.omega, c.L) / 2 + c.m * c.g * c.s_z[0],
                              _E_paper(c)),
                   detail="vector and coordinate forms against Kane's energy (s.zhat = height of CM)")


def _chk_proof_adot():
    return compare(lambda c: c.a_dot, lambda c: c.alpha * c.e3_dot - c.R * sp.zeros(3, 1),
                   lambda c: c.R * (c.alpha * c.e3_dot - sp.zeros(3, 1)),
                   detail="da/dt against alpha d(e3)/dt - R d(zhat)/dt and R(alpha d(e3)/dt - d(zhat)/dt)")


def _chk_proof_omega_inverse():
    return compare(lambda c: c.omega,
                   lambda c: (sp.eye(3) + (c.I3 - c.I1) / c.I3 * _P3(c)) * c.L / c.I1,
                   lambda c: (sp.eye(3) - (c.I3 - c.I1) / c.I3 * _P3(c)) * c.L / c.I1,
                   detail="I^{-1} L with '+' (printed) and '-' against Kane's omega")


def _chk_omega_dot_L():
    return compare(lambda c: dot(c.omega, c.L_dot), lambda c: dot(c.omega_dot, c.L),
                   detail="both sides along Kane's motions")


def _chk_proof_energy_rate():
    def chain(sign):
        def f(s):
            c, F, vA, vCM = s["c"], s["F"], s["vA"], s["vCM"]
            oxa = cross(c.omega, c.a)
            return (dot(F, vA) - dot(oxa, F) + sign * dot(F, oxa)
                    + c.m * c.g * dot(vCM + oxa, c.zhat) - c.m * c.g * dot(vA, c.zhat))
        return f
    return _compare_sliding(chain(-1), chain(+1),
                            detail="the middle member with -F.(omega x a) (printed) and +F.(omega x a) against "
                                   "m v.dv/dt + omega.dL/dt + m g ds/dt.zhat; the end member F.v_A agrees")


def _chk_routh_Ddot():
    def printed(c):
        z = dot(c.zhat, c.e3)
        dprime = -2 * c.beta * (c.alpha - z) - 2 * c.beta * c.gamma * z
        return 2 * dot(c.omega_dot, c.e3) * _dfun(c, z) + dot(c.omega, c.e3) * dprime

    def corrected(c):
        z = dot(c.zhat, c.e3)
        dprime = -2 * c.beta * (c.alpha - z) - 2 * c.beta * c.gamma * z
        return (2 * dot(c.omega_dot, c.e3) * _dfun(c, z)
                + dot(c.omega, c.e3) * dprime * dot(cross(c.e3, c.zhat), c.omega))
    return compare(lambda c: 2 * c.w3d * c.d + c.w3 * _d_dot(c), printed, corrected,
                   detail="numerators (times 2 sqrt(d)/I3) against d/dt(omega3 d^{1/2}) 2 d^{1/2} along Kane's "
                          "motions (which is 0); d' = dd/dz")


def _chk_deriverouth():
    def printed(c):
        z = dot(c.zhat, c.e3)
        w3d = dot(c.omega_dot, c.e3)
        return (dot(c.e3, c.L_dot) / c.I3,
                c.beta * (w3d * (z * c.alpha - 1) - dot(c.omega_dot, c.zhat) * (c.alpha - z)
                          + c.alpha * dot(c.omega, c.e3) * dot(cross(c.e3, c.zhat), c.omega)))
    return compare(lambda c: (dot(c.omega_dot, c.e3),) * 2, printed,
                   detail="both members against omega_dot.e3 of Kane's motions")


def _chk_e1():
    return compare(lambda c: c.e1, lambda c: (c.e3 * dot(c.zhat, c.e3) - c.zhat) / sp.sqrt(1 - dot(c.zhat, c.e3) ** 2),
                   detail="against the frame vector e1")


# --- section 4 ----------------------------------------------------------------------------

def _chk_phidot():
    return compare(lambda c: c.phd, lambda c: (_lam(c) + (c.alpha - c.c) * c.I3 * c.w3) / (c.I1 * c.s**2),
                   detail="phi_dot from Jellett's integral against the state's phi_dot")


def _chk_separation():
    return compare(lambda c: c.E, lambda c: _g_sepeq(c, c.z) * c.thd**2 + _V_sepeq(c, c.z, _D(c), _lam(c)),
                   detail="g theta_dot^2 + V(z, D, lambda) (printed g, V) against Kane's energy")


def _chk_sepeq_g():
    return compare(_g_ref, lambda c: _g_sepeq(c, c.z), detail="against the theta_dot^2 coefficient of Kane's energy")


def _chk_sepeq_V():
    return compare(_V_ref, lambda c: _V_sepeq(c, c.z, _D(c), _lam(c)),
                   detail="against Kane's energy at theta_dot = 0, with D and lambda of the state")


def _chk_d_g_positive():
    rng = random.Random(7)
    zz = sp.Symbol("z")
    worst = []
    n = 40
    for _ in range(n):
        al = sp.Rational(rng.randint(1, 999), 1000)
        be = sp.Rational(rng.randint(1, 5000), 1000)
        ga = sp.Rational(rng.randint(1, 5000), 1000)
        d = ga + be * (al - zz) ** 2 + be * ga * (1 - zz**2)
        gz = be * ((al - zz) ** 2 + 1 - zz**2) + ga          # 2 g / I3
        cands = [sp.S(-1), sp.S(1)] + [r for r in sp.solve(sp.diff(d, zz), zz) if -1 < r < 1]
        worst.append(min(min(d.subs(zz, r) for r in cands), min(gz.subs(zz, r) for r in (-1, 1))))
    return claim(all(w > 0 for w in worst), None, n,
                 "exact minima of d(z) (endpoints and stationary point) and of the linear 2g/I3 over [-1, 1] "
                 f"at {n} random (alpha, beta, gamma): all positive")


def _kpm(c, sgn):
    """(gamma + beta (1 ± alpha)^2)^(1/2)."""
    return sp.sqrt(c.gamma + c.beta * (1 + sgn * c.alpha) ** 2)


def _chk_pole_ratio():
    ok, n = True, 0
    for c in contexts():
        lam = sp.Rational(3, 7)
        for sgn, z in ((+1, -1), (-1, 1)):
            D = -lam / (c.alpha + sgn) * _kpm(c, sgn)
            M = lam * sp.sqrt(_dfun(c, z)) + (c.alpha - z) * D
            M2 = lam * sp.sqrt(_dfun(c, z)) + (c.alpha - z) * D * sp.Rational(11, 10)
            ok &= sp.simplify(M) == 0 and sp.simplify(M2) != 0
            n += 1
    return claim(ok, None, n, "the numerator lambda sqrt(d) + (alpha - z) D of the only singular term vanishes at "
                              "z = -/+1 exactly on the printed ratios (alpha ± 1) and not 10% off them")


def _V_line_printed(c, sgn, z, lam):
    d = _dfun(c, z)
    kg = sp.sqrt(c.gamma + c.beta * (c.gamma + sgn) ** 2)
    k = _kpm(c, sgn)
    ap = c.alpha + sgn
    return c.m * c.g * c.R * (1 - c.alpha * z) + lam**2 / (2 * c.I3 * d * ap**2) * (
        kg**2 * (c.beta * (1 - z**2) + 1)
        + (sp.sqrt(d) - (c.alpha - z) * kg) ** 2 / (c.gamma**2 * (1 - z**2))
        - (sp.sqrt(d) * ap - (c.alpha - z) * k) / c.gamma * 2 * c.beta * (c.alpha - z) * k)


def _V_line_corrected(c, sgn, z, lam):
    d = _dfun(c, z)
    k = _kpm(c, sgn)
    ap = c.alpha + sgn
    N = sp.sqrt(d) * ap - (c.alpha - z) * k
    return c.m * c.g * c.R * (1 - c.alpha * z) + lam**2 / (2 * c.I3 * d * ap**2) * (
        k**2 * (c.beta * (1 - z**2) + 1)
        + N**2 * (c.beta * (c.alpha - z) ** 2 + c.gamma) / (c.gamma**2 * (1 - z**2))
        - 2 * c.beta * k * (c.alpha - z) * N / c.gamma)


def _V_line_gamma_only(c, sgn, z, lam):
    """Printed form with only (gamma ± 1) -> (alpha ± 1): still wrong."""
    d = _dfun(c, z)
    k = _kpm(c, sgn)
    ap = c.alpha + sgn
    return c.m * c.g * c.R * (1 - c.alpha * z) + lam**2 / (2 * c.I3 * d * ap**2) * (
        k**2 * (c.beta * (1 - z**2) + 1)
        + (sp.sqrt(d) - (c.alpha - z) * k) ** 2 / (c.gamma**2 * (1 - z**2))
        - (sp.sqrt(d) * ap - (c.alpha - z) * k) / c.gamma * 2 * c.beta * (c.alpha - z) * k)


def _line_cases():
    out = []
    for i, c in enumerate(contexts()):
        lam = sp.Rational(c.I3 * 100) * (1 if i % 2 else -1) * sp.Rational(7, 5)
        for sgn in (+1, -1):
            D = -lam / (c.alpha + sgn) * _kpm(c, sgn)
            w3 = D / (c.I3 * sp.sqrt(c.d))
            phd = (lam + (c.alpha - c.z) * c.I3 * w3) / (c.I1 * c.s**2)
            ref = energy_at(c.params, c.theta, 0, phd, w3)
            out.append((c, sgn, lam, ref))
    return out


def _chk_V_lines():
    cases = _line_cases()

    def worst(f):
        return max(X.residual(f(c, sgn, c.z, lam), ref) for c, sgn, lam, ref in cases)
    rp, rc, rg = worst(_V_line_printed), worst(_V_line_corrected), worst(_V_line_gamma_only)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(cases),
                    "against Kane's energy at theta_dot = 0 on both lines (50 digits); replacing only "
                    f"(gamma ± 1) by (alpha ± 1) still leaves a residual {rg:.3g}")


# --- Lagrange top -----------------------------------------------------------------------

def _chk_lt_integrals():
    def printed(S):
        th, thd, phd, psd, I1, I3, mgl = (S[k] for k in ("th", "thd", "phd", "psd", "I1", "I3", "mgl"))
        w3 = psd + phd * sp.cos(th)
        return (I3 * w3, I1 * phd * sp.sin(th) ** 2 + I3 * sp.cos(th) * w3,
                I1 * phd * sp.sin(th) ** 2 + I3 * w3 * sp.cos(th),
                sp.Rational(1, 2) * I1 * (thd**2 + phd**2 * sp.sin(th) ** 2) + sp.Rational(1, 2) * I3 * w3**2
                + mgl * sp.cos(th))

    def ref(S):
        L3, Lz, E = _lt_integrals(S)
        return (L3, Lz, Lz, E)
    return _lt_compare(ref, printed, detail="L3 = dL/dpsi_dot, Lz = dL/dphi_dot (cyclic angles), "
                                            "E = sum qdot dL/dqdot - L")


def _chk_lt_VLT():
    def ref(S):
        L3, Lz, E = _lt_integrals(S)
        return (2 / S["I1"] * (E - L3**2 / (2 * S["I3"])) - S["thd"] ** 2,)

    def printed(S):
        L3, Lz, _ = _lt_integrals(S)
        th = S["th"]
        return ((Lz - L3 * sp.cos(th)) ** 2 / (S["I1"] ** 2 * sp.sin(th) ** 2) + 2 * S["mgl"] / S["I1"] * sp.cos(th),)
    return _lt_compare(ref, printed, detail="V_LT against (2/I1)(E - L3^2/(2 I3)) - theta_dot^2, "
                                            "i.e. theta_dot^2 + V_LT is constant")


def _chk_lt_a():
    def ref(S):
        L3, Lz, _ = _lt_integrals(S)
        return (Lz, Lz)

    def pm(S):
        return sp.cos(S["th"])        # +1 at theta = 0, -1 at theta = pi

    def printed(S):
        L3, _, _ = _lt_integrals(S)
        return (pm(S) * L3, S["I3"] * (S["psd"] + pm(S) * S["phd"]))

    def corrected(S):
        L3, _, _ = _lt_integrals(S)
        return (pm(S) * L3, pm(S) * S["I3"] * (S["psd"] + pm(S) * S["phd"]))
    return _lt_compare(ref, printed, corrected, poles=True,
                       detail="Lz at theta = 0 (upper sign) and theta = pi (lower sign) against ±L3 and "
                              "I3(psi_dot ± phi_dot)")


def _chk_lt_b():
    def ref(S):
        return (0,)

    def printed(S):
        th = S["th"]
        L3, Lz = 0, 0
        return ((Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2),)
    ev = _lt_compare(ref, printed, detail="phi_dot = (Lz - L3 cos theta)/(I1 sin^2 theta) = 0 when L3 = Lz = 0, "
                                          "so the axis moves in a fixed vertical plane")
    return ev


def _chk_lt_c():
    def ref(S):
        _, Lz, E = _lt_integrals(S)
        return (E.subs({S["thd"]: 0, S["psd"]: -S["phd"] * sp.cos(S["th"])}),)

    def printed(S):
        Lz = S["I1"] * S["phd"] * sp.sin(S["th"]) ** 2
        return (Lz**2 / (2 * S["I1"] * sp.sin(S["th"]) ** 2) + S["mgl"] * sp.cos(S["th"]),)
    return _lt_compare(ref, printed, detail="E at a turning point (theta_dot = 0) with omega3 = 0")


def _chk_lt_e():
    def ref(S):
        L3, Lz, E = _lt_integrals(S)
        return (E.subs(S["thd"], 0), S["phd"])

    def printed(S):
        L3, Lz, _ = _lt_integrals(S)
        th = S["th"]
        return ((Lz - L3 * sp.cos(th)) ** 2 / (2 * S["I1"] * sp.sin(th) ** 2) + L3**2 / (2 * S["I3"])
                + S["mgl"] * sp.cos(th), (Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2))
    return _lt_compare(ref, printed, detail="E at theta_dot = 0 and phi_dot against the integrals")


def _chk_lt_kinds():
    S = _lt_symbols()
    L3, Lz, _ = _lt_integrals(S)
    th = S["th"]
    phidot = (Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2)
    ident = sp.simplify(phidot * S["I1"] * sp.sin(th) ** 2 / L3 - (Lz / L3 - sp.cos(th))) == 0
    return claim(ident, None, 1, "phi_dot = L3 (Lz/L3 - cos theta)/(I1 sin^2 theta): it vanishes exactly where "
                                 "cos theta = Lz/L3, so the sign pattern at theta_1, theta_2 is that of (i)-(iii)")


# --- special motions of the rolling top ----------------------------------------------------

def _pole_contexts(theta):
    out = []
    for c in contexts():
        new = object.__new__(Ctx)
        new.__dict__.update(c.__dict__)
        new.c, new.s, new.z = sp.cos(theta), sp.sin(theta), sp.cos(theta)
        new.d = _dfun(c, new.z)
        out.append(new)
    return tuple(out)


def _chk_list_a():
    res = []
    for th, sgn in ((sp.S.Zero, -1), (sp.pi, +1)):
        states = _pole_contexts(th)
        res.append(compare(lambda c: _D(c) / _lam(c),
                           lambda c, sgn=sgn: -1 / (c.alpha + sgn) * _kpm(c, sgn), states=states))
    rp = max(e.printed_residual for e in res)
    return Evidence(rp <= X.TOL, None, rp, None, sum(e.n for e in res),
                    "D/lambda = I3 omega3 sqrt(d(±1)) / (-(alpha ∓ 1) I3 omega3) at theta = 0 (upper sign) "
                    "and theta = pi (lower sign)")


def _chk_list_b_g():
    return compare(_g_ref, lambda c: (c.I1 + (c.alpha - c.c) ** 2 + 1 - c.c**2) / 2,
                   lambda c: (c.I1 + c.m * c.R**2 * ((c.alpha - c.c) ** 2 + 1 - c.c**2)) / 2,
                   states=_states_both0(), detail="against the theta_dot^2 coefficient of Kane's energy")


def _chk_list_b_V():
    return compare(_V_ref, lambda c: c.m * c.g * c.R * (1 - c.alpha * c.z), states=_states_both0(),
                   detail="against Kane's energy at theta_dot = phi_dot = omega3 = 0")


def _chk_list_b_motions():
    return compare(lambda c: _lam(c), lambda c: c.I1 * c.phd * c.s**2, states=_states_D0(),
                   detail="with D = 0 (omega3 = 0, as d > 0) Jellett's integral is I1 phi_dot sin^2(theta): "
                          "lambda = 0 forces phi_dot = 0 or sin(theta) = 0")


def _chk_list_d_phidot():
    return compare(lambda c: c.phd, lambda c: _lam(c) / (c.I1 * c.s**2), states=_states_D0(),
                   detail="phi_dot of states with omega3 = 0 against lambda/(I1 sin^2 theta)")


def _V_c(c, z, D, power):
    d = _dfun(c, z)
    return D**2 / (2 * c.I3 * d) * (
        c.beta * (1 - z**2) + 1
        + (c.alpha - z) ** 2 / (c.gamma**2 * (1 - z**2) ** power) * (c.beta * (c.alpha - z) ** 2 + c.gamma)
        + 2 * c.beta * (c.alpha - z) ** 2 / c.gamma) + c.m * c.g * c.R * (1 - c.alpha * z)


def _chk_list_c_V():
    return compare(_V_ref, lambda c: _V_c(c, c.z, _D(c), 2), lambda c: _V_c(c, c.z, _D(c), 1),
                   states=_states_lambda0(), detail="against Kane's energy at theta_dot = 0, lambda = 0")


def _chk_list_c_pole():
    zz = sp.Symbol("z")
    ok, n = True, 0
    for c in contexts():
        D = sp.Rational(1, 3)
        for z0 in (1, -1):
            lim = sp.limit(sp.factor((1 - zz**2) * _V_c(c, zz, D, 1)), zz, z0)
            ok &= bool(lim > 0)
            n += 1
    return claim(ok, None, n, "(1 - z^2) V(z, D, 0) tends to a positive limit at z = ±1 (D != 0), so V -> +infinity")


_z = sp.Symbol("z")
_Dsym, _lsym = sp.symbols("D lambda")


def _p(al, z=_z):
    return z**3 - sp.Rational(3, 2) * (1 + al**2) / al * z**2 + 3 * z - (1 + al**2) / (2 * al)


def _q(al, r, z=_z):
    """q(z) with r = gamma/beta."""
    return z**3 - 3 * (1 + al**2 + r) / (2 * al) * z**2 + 3 * z - (1 + al**2 + r) / (2 * al)


def _zs():
    return [sp.Rational(k, 7) for k in range(-6, 7)]


def _chk_list_c_d2V():
    states = contexts()
    cases = []
    for c in states:
        d2 = sp.diff(_V_c(c, _z, _Dsym, 1), _z, 2)
        for z0 in _zs()[::3]:
            cases.append((c, z0, d2.subs(_z, z0)))

    def pr(power):
        return max(X.residual((-2 * _Dsym**2 * c.alpha / (c.I3 * c.gamma**2 * (1 - z0**2) ** power)
                               * _p(c.alpha, z0)).subs(_Dsym, 1), ref.subs(_Dsym, 1))
                   for c, z0, ref in cases)
    rp, rc = pr(1), pr(3)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(cases),
                    "against d^2/dz^2 of the (checked) V(z, D, 0), exact at rational z")


def _chk_list_c_p_alpha():
    rng = random.Random(3)
    als = [sp.Rational(rng.randint(1, 999), 1000) for _ in range(20)]
    rp = max(X.residual(-(a**2 - 1) / (2 * a), _p(a, a)) for a in als)
    rc = max(X.residual(-(a**2 - 1) ** 2 / (2 * a), _p(a, a)) for a in als)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(als),
                    "p(alpha) evaluated exactly; note -(alpha^2-1)/(2 alpha) > 0 for 0 < alpha < 1, "
                    "contradicting the printed '< 0'")


def _chk_list_c_p_claims():
    rng = random.Random(5)
    al = sp.Symbol("alpha", positive=True)
    ok = sp.simplify(sp.diff(_p(al), _z) - 3 * (_z**2 - (1 + al**2) / al * _z + 1)) == 0
    ok &= set(sp.solve(sp.diff(_p(al), _z), _z)) == {al, 1 / al}
    n = 0
    for _ in range(20):
        a = sp.Rational(rng.randint(1, 999), 1000)
        P = sp.Poly(_p(a), _z)
        ok &= P.eval(0) < 0
        ok &= P.count_roots(-1, 1) == 0 and sp.diff(_p(a), _z, 2).subs(_z, a) < 0
        n += 1
    # convexity: the (corrected) second derivative is positive on (-1, 1)
    for c in contexts():
        d2 = sp.diff(_V_c(c, _z, 1, 1), _z, 2)
        ok &= all(d2.subs(_z, z0) > 0 for z0 in _zs())
    return claim(ok, None, n + len(contexts()),
                 "p'(z) identity, zeros alpha and 1/alpha, p(0) < 0, p''(alpha) < 0 (local maximum), no root of p "
                 "in [-1, 1] (Sturm count), and d^2V/dz^2 > 0 at 13 points in (-1, 1)")


def _chk_list_d_D():
    return compare(lambda c: _D(c) ** 2, lambda c: c.w3**2 * c.d, lambda c: (c.I3 * c.w3) ** 2 * c.d,
                   detail="squares against Routh's D = I3 omega3 sqrt(d) (harmless: both vanish iff omega3 = 0)")


def _V_d(c, z, lam, printed):
    den = 2 * c.I1 * (1 - z**2) * sp.acos(z) if printed else 2 * c.I1**2 * (1 - z**2)
    return lam**2 / den * (c.m * c.R**2 * (c.alpha - z) ** 2 + c.I1) + c.m * c.g * c.R * (1 - c.alpha * z)


def _chk_list_d_V():
    return compare(_V_ref, lambda c: _V_d(c, c.z, _lam(c), True), lambda c: _V_d(c, c.z, _lam(c), False),
                   states=_states_D0(), detail="against Kane's energy at theta_dot = 0, omega3 = 0 "
                                               "(50 digits: the printed form contains theta = arccos z)")


def _chk_list_d_d2V():
    cases = []
    for c in contexts():
        d2 = sp.diff(_V_d(c, _z, 1, False), _z, 2)
        for z0 in _zs()[::3]:
            cases.append((c, z0, d2.subs(_z, z0)))
    rp = max(X.residual(-2 * c.m * c.R**2 * c.alpha / (c.I1**2 * (1 - z0**2) ** 3)
                        * _q(c.alpha, c.gamma / c.beta, z0), ref) for c, z0, ref in cases)
    return Evidence(rp <= X.TOL, None, rp, None, len(cases),
                    "against d^2/dz^2 of the (corrected, checked) V(z, 0, lambda) with lambda = 1, exact")


def _chk_list_d_q_claims():
    rng = random.Random(11)
    ok, n = True, 0
    for _ in range(25):
        a = sp.Rational(rng.randint(1, 999), 1000)
        r = sp.Rational(rng.randint(1, 20000), 1000)
        P = sp.Poly(_q(a, r), _z)
        roots = sp.real_roots(P)
        ok &= len(roots) == 1 and roots[0] > 1 and P.count_roots(-1, 1) == 0 and P.eval(0) < 0
        n += 1
    for c in contexts():
        d2 = sp.diff(_V_d(c, _z, 1, False), _z, 2)
        ok &= all(d2.subs(_z, z0) > 0 for z0 in _zs())
    return claim(ok, None, n + len(contexts()),
                 "q has exactly one real root and it exceeds 1 (exact real-root isolation) at 25 random "
                 "(alpha, gamma/beta); d^2V/dz^2 > 0 at 13 points of (-1, 1)")


def _chk_list_f_phidot():
    return compare(lambda c: c.phd,
                   lambda c: _D(c) / (c.I1 * c.s**2) * (_lam(c) / _D(c) + (c.alpha - c.c) / sp.sqrt(c.d)),
                   detail="against the state's phi_dot, with D and lambda of the state")


def _h_cases():
    out = []
    for c in contexts():
        h = (c.alpha - _z) / sp.sqrt(_dfun(c, _z))
        dh = sp.diff(h, _z)
        for z0 in _zs()[::2]:
            out.append((c, z0, dh.subs(_z, z0)))
    return out


def _chk_list_f_hprime():
    cases = _h_cases()

    def f(sign):
        return max(X.residual(sign * c.gamma * (1 + c.beta - c.beta * c.alpha * z0) / _dfun(c, z0) ** sp.Rational(3, 2),
                              ref) for c, z0, ref in cases)
    rp, rc = f(1), f(-1)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(cases), "against sympy's derivative of (alpha - z)/sqrt(d(z))")


def _chk_list_f_hzero():
    ok = True
    for c in contexts():
        root = sp.solve(1 + c.beta - c.beta * c.alpha * _z, _z)[0]
        ok &= root == 1 / c.alpha + 1 / (c.alpha * c.beta) and root > 1
    return claim(ok, None, len(contexts()), "the zero of 1 + beta - beta alpha z is 1/alpha + 1/(alpha beta) > 1")


def _chk_list_f_cusps():
    """At a latitude with phi_dot = 0 = theta_dot (lambda = -h(z_c) D), is V increasing in theta?"""
    signs = []
    for c in contexts():
        for zc in (c.z, -c.z / 2 + sp.Rational(1, 5)):
            D = _D(c)
            lam = -(c.alpha - zc) / sp.sqrt(_dfun(c, zc)) * D
            dVdz = sp.diff(_V_sepeq(c, _z, D, lam), _z).subs(_z, zc)
            signs.append(sp.sign(sp.N(dVdz, 50)))
    # dV/dtheta = -sin(theta) dV/dz > 0: the motion lies at theta <= theta_c, so theta_c = theta_2
    at_theta1 = sum(bool(s > 0) for s in signs)
    at_theta2 = sum(bool(s < 0) for s in signs)
    return claim(at_theta1 == len(signs), at_theta2 == len(signs), len(signs),
                 f"dV/dtheta at the latitude theta_c where phi_dot = 0 (50 digits): positive in {at_theta2} of "
                 f"{len(signs)} cases, so E = V(theta_c) is reached from below at the larger turning angle: "
                 "the cusps lie on theta_2")


def _chk_list_f_iii():
    ok_sym = True
    for c in contexts():
        D, lam = _D(c), _lam(c)
        ok_sym &= X.residual(_V_sepeq(c, c.z, -D, -lam), _V_sepeq(c, c.z, D, lam)) <= X.TOL
    # corrected claim: h decreasing on (-1, 1), so lambda/D + h(cos theta) increases with theta
    ok_mono = all(ref < 0 for _, _, ref in _h_cases())
    return claim(False if ok_sym else True, ok_mono and ok_sym, len(contexts()),
                 "V(z, -D, -lambda) = V(z, D, lambda) exactly while phi_dot changes sign: (D, lambda) and "
                 "(-D, -lambda) have the same theta_1, theta_2 and opposite phi_dot, so the printed sign pattern "
                 "holds for one sign of D only; h' < 0 on (-1, 1) gives the corrected statement")


# --------------------------------------------------------------------------- the atlas (Fig. 3)
# These statements are about the whole admissible set; they are decided numerically with
# ttlib.atlas (double precision) and rolling simulations, for the default top and a fixed set
# of other tops.

def _atlas_tops():
    from .top import DEFAULT_TOP, TippeTop
    m, R = 0.05, 0.03
    others = [TippeTop.from_ratios(m=m, R=R, alpha=a, beta=b, gamma=g)
              for a, b, g in ((0.1, 1.5, 0.95), (0.5, 3.0, 1.2), (0.8, 2.0, 0.6))]
    return [DEFAULT_TOP] + others


def _atlas_plane(top, n=7):
    import numpy as np
    s = np.sqrt(top.I3 * top.mgR)
    D, lam = np.meshgrid(np.linspace(-3, 3, n) * s, np.linspace(-2, 2, n) * s)
    return D.ravel(), lam.ravel()


def _chk_atlas_surface_precessions():
    """Simulations started on the minimal surface (theta_dot = 0 at theta_min) keep theta constant."""
    import numpy as np
    from . import atlas, separation
    from .simulation import simulate
    worst, n = 0.0, 0
    for top in _atlas_tops():
        D, lam = (x[::3] for x in _atlas_plane(top, 3))     # three points of the plane per top
        E, th = atlas.minimal_surface(top, D, lam)
        for Dk, lk, Ek, tk in zip(D, lam, E, th):
            if tk in (0.0, np.pi):
                continue
            y0 = separation.state_from_integrals(top, Dk, lk, Ek, tk)
            y0[3] = 0.0
            tr = simulate(top, y0, np.linspace(0.0, 20 * np.sqrt(top.R / top.g), 200))
            worst, n = max(worst, float(np.ptp(tr.theta))), n + 1
    return claim(worst < 1e-8, None, n, f"largest variation of theta over 20 sqrt(R/g) from a point of the "
                 f"minimal surface: {worst:.1e} rad (rolling simulations, DOP853 at 1e-13)")


def _chk_atlas_lines_e_h():
    """Is every vertical rotation a point of the minimal surface?"""
    import numpy as np
    from . import atlas
    printed, corrected, n, parts = True, True, 0, []
    for top in _atlas_tops():
        lc = atlas.pole_threshold(top, -1)
        lam = np.array([0.25, 0.5, 0.9, 1.1, 2.0, 4.0]) * lc
        for pole in (1, -1):
            vr = atlas.vertical_rotations(top, pole, np.concatenate([lam, -lam]))
            E_min, _ = atlas.minimal_surface(top, vr.D, vr.lam)
            on = np.isclose(E_min, vr.E, rtol=1e-12, atol=0)
            printed &= bool(np.all(on))
            expect = np.ones_like(on) if pole == 1 else np.abs(vr.lam) >= lc
            corrected &= bool(np.array_equal(on, expect))
            n += on.size
        parts.append(f"{abs(atlas.vertical_rotations(top, -1, lc).omega3):.4g}")
    return claim(printed, corrected, n,
                 "theta = 0: on the surface for every spin; theta = pi: only for |lambda| >= lambda_c "
                 f"(|omega3_c| = {', '.join(parts)} rad/s for the four tops); below it V(pi) > E_min")


def _chk_atlas_above():
    """Generic triples above the surface are nutations with waves, cusps or loops."""
    import numpy as np
    from . import atlas
    kinds, n = set(), 0
    for top in _atlas_tops():
        D, lam = _atlas_plane(top)
        E_min, _ = atlas.minimal_surface(top, D, lam)
        for f in (0.05, 0.3, 1.0):
            c = atlas.classify(top, D, lam, E_min + f * top.mgR)
            generic = c.family == "generic"
            kinds |= set(c.kind[generic])
            n += int(generic.sum())
    return claim(kinds <= {"waves", "cusps", "loops"}, None, n,
                 f"kinds found at generic triples above the surface: {sorted(kinds)}; on the half-planes "
                 "D = r lambda above V(pole) (not generic) the axis passes through the vertical instead")


def _chk_atlas_f_g():
    """Above D = 0: spherical-pendulum type (phi_dot of one sign); above D = lambda = 0: planar."""
    import numpy as np
    from . import atlas
    ok, n = True, 0
    for top in _atlas_tops():
        s = np.sqrt(top.I3 * top.mgR)
        lam = np.array([-2, -0.5, 0.5, 2]) * s
        E_min, _ = atlas.minimal_surface(top, 0.0, lam)
        c = atlas.classify(top, 0.0, lam, E_min + 0.2 * top.mgR)
        ok &= bool(np.all(c.kind == "waves") and np.all(c.family == "D = 0"))
        g = atlas.classify(top, 0.0, 0.0, top.mgR * np.array([1.0, 1.2, 2.0]))
        ok &= bool(np.all(g.kind == "planar") and np.all(g.family == "D = lambda = 0"))
        n += lam.size + 3
    return claim(ok, None, n, "classify: D = 0 above the surface gives waves of the family D = 0; "
                 "D = lambda = 0 gives the planar kind at every energy above mgR(1 - alpha)")


def _chk_list_f_iii_loops():
    """Which turning circle do the loops touch?"""
    import numpy as np
    from . import atlas
    at, n = set(), 0
    for top in _atlas_tops():
        D, lam = _atlas_plane(top, 9)
        cs = atlas.cusp_surface(top, D, lam)
        E_min, _ = atlas.minimal_surface(top, D, lam)
        ok = cs.exists & (cs.E > E_min)
        c = atlas.classify(top, D[ok], lam[ok], cs.E[ok] + 0.5 * (cs.E[ok] - E_min[ok]))
        loops = c.kind == "loops"
        at |= set(c.at[loops])
        n += int(loops.sum())
    return claim(at == {"theta1"}, at == {"theta2"}, n,
                 f"classify above the cusp surface: loops at {sorted(at)} (the circle where phi_dot runs "
                 "against the net precession per period, atlas.net_precession)")


def _chk_final_stationary():
    """Among the rolling precessions and vertical spins, the contact force is vertical only for the
    vertical spins and the tumbling motions (centre of mass at rest)."""
    import numpy as np
    from . import friction, special, stability
    ok, n = True, 0
    for top in _atlas_tops():
        for th0 in (0.6, 1.2, 2.0):
            tumble = abs(stability.tumbling_phi_dot(top, th0))
            rates = tumble * np.array([0.5, 0.9, 1.0, 1.1, 2.0])
            for sgn in (1, -1):
                for pd in sgn * rates:
                    try:
                        w3 = special.precession_omega3(top, th0, pd)
                    except ValueError:
                        continue
                    mu = float(friction.precession_friction_need(top, th0, pd, w3))
                    is_tumbling = np.isclose(abs(pd), tumble, rtol=1e-12) and np.isclose(
                        w3, -pd * (top.alpha - np.cos(th0)), rtol=1e-9)
                    ok &= (mu < 1e-12) == bool(is_tumbling)
                    n += 1
        for pole in (1, -1):
            ok &= float(friction.friction_need(top, *_vertical_triple(top, pole)).mu_need) < 1e-12
            n += 1
    return claim(ok, None, n, "mu_need = |F_t|/F_n of the steady precessions vanishes exactly at the tumbling "
                 "rate, and at the vertical spins; every other precession needs friction")


def _vertical_triple(top, pole):
    from . import special
    from .integrals import integrals
    y = special.vertical_rotation(top, 60.0, pole)
    return integrals(top, y[0], y[3], y[4], y[5])
