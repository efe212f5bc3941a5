r"""The exact checks of section 4 of the paper (separation equation, special motions), one per record of :mod:`ttlib.errata`, by exact (sympy) arithmetic."""
from __future__ import annotations

import random

import sympy as sp

from . import evaluation as X
from .evaluation import Ctx, Evidence, claim, compare, contexts, energy_at
from .states import (
    d_of_z, g_ref, g_sepeq, jellett_lam, routh_D, states_both0, states_D0, states_lambda0, V_ref, V_sepeq,
)


# --- section 4 ----------------------------------------------------------------------------

def check_phidot():
    r"""The evidence for the record ``sec4-phidot``: phi_dot from Jellett's integral.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.phd, lambda c: (jellett_lam(c) + (c.alpha - c.c) * c.I3 * c.w3) / (c.I1 * c.s**2),
                   detail="phi_dot from Jellett's integral against the state's phi_dot")


def check_separation():
    r"""The evidence for the record ``sec4-separation``: the energy separates.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.E, lambda c: g_sepeq(c, c.z) * c.thd**2 + V_sepeq(c, c.z, routh_D(c), jellett_lam(c)),
                   detail="g theta_dot^2 + V(z, D, lambda) (printed g, V) against Kane's energy")


def check_sepeq_g():
    r"""The evidence for the record ``eq-sepeq-g``: kinetic coefficient g.

    Returns
    -------
    Evidence
    """
    return compare(g_ref, lambda c: g_sepeq(c, c.z), detail="against the theta_dot^2 coefficient of Kane's energy")


def check_sepeq_V():
    r"""The evidence for the record ``eq-sepeq-v``: effective potential V.

    Returns
    -------
    Evidence
    """
    return compare(V_ref, lambda c: V_sepeq(c, c.z, routh_D(c), jellett_lam(c)),
                   detail="against Kane's energy at theta_dot = 0, with D and lambda of the state")


def check_d_g_positive():
    r"""The evidence for the record ``sec4-positivity``: g > 0 and d > 0 on [-1, 1].

    Returns
    -------
    Evidence
    """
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


def check_pole_ratio():
    r"""The evidence for the record ``sec4-pole-ratio``: V is finite at a pole only on the vertical-rotation ratio.

    Returns
    -------
    Evidence
    """
    ok, n = True, 0
    for c in contexts():
        lam = sp.Rational(3, 7)
        for sgn, z in ((+1, -1), (-1, 1)):
            D = -lam / (c.alpha + sgn) * _kpm(c, sgn)
            M = lam * sp.sqrt(d_of_z(c, z)) + (c.alpha - z) * D
            M2 = lam * sp.sqrt(d_of_z(c, z)) + (c.alpha - z) * D * sp.Rational(11, 10)
            ok &= sp.simplify(M) == 0 and sp.simplify(M2) != 0
            n += 1
    return claim(ok, None, n, "the numerator lambda sqrt(d) + (alpha - z) D of the only singular term vanishes at "
                              "z = -/+1 exactly on the printed ratios (alpha ± 1) and not 10% off them")


def _V_line_printed(c, sgn, z, lam):
    d = d_of_z(c, z)
    kg = sp.sqrt(c.gamma + c.beta * (c.gamma + sgn) ** 2)
    k = _kpm(c, sgn)
    ap = c.alpha + sgn
    return c.m * c.g * c.R * (1 - c.alpha * z) + lam**2 / (2 * c.I3 * d * ap**2) * (
        kg**2 * (c.beta * (1 - z**2) + 1)
        + (sp.sqrt(d) - (c.alpha - z) * kg) ** 2 / (c.gamma**2 * (1 - z**2))
        - (sp.sqrt(d) * ap - (c.alpha - z) * k) / c.gamma * 2 * c.beta * (c.alpha - z) * k)


def _V_line_corrected(c, sgn, z, lam):
    d = d_of_z(c, z)
    k = _kpm(c, sgn)
    ap = c.alpha + sgn
    N = sp.sqrt(d) * ap - (c.alpha - z) * k
    return c.m * c.g * c.R * (1 - c.alpha * z) + lam**2 / (2 * c.I3 * d * ap**2) * (
        k**2 * (c.beta * (1 - z**2) + 1)
        + N**2 * (c.beta * (c.alpha - z) ** 2 + c.gamma) / (c.gamma**2 * (1 - z**2))
        - 2 * c.beta * k * (c.alpha - z) * N / c.gamma)


def _V_line_gamma_only(c, sgn, z, lam):
    """Printed form with only (gamma ± 1) -> (alpha ± 1): still wrong."""
    d = d_of_z(c, z)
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


def check_V_lines():
    r"""The evidence for the record ``sec4-v-vertical-lines``: V for D/lambda on the vertical-rotation lines.

    Returns
    -------
    Evidence
    """
    cases = _line_cases()

    def worst(f):
        return max(X.residual(f(c, sgn, c.z, lam), ref) for c, sgn, lam, ref in cases)
    rp, rc, rg = worst(_V_line_printed), worst(_V_line_corrected), worst(_V_line_gamma_only)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(cases),
                    "against Kane's energy at theta_dot = 0 on both lines (50 digits); replacing only "
                    f"(gamma ± 1) by (alpha ± 1) still leaves a residual {rg:.3g}")


# --- special motions of the rolling top ----------------------------------------------------

def _pole_contexts(theta):
    out = []
    for c in contexts():
        new = object.__new__(Ctx)
        new.__dict__.update(c.__dict__)
        new.c, new.s, new.z = sp.cos(theta), sp.sin(theta), sp.cos(theta)
        new.d = d_of_z(c, new.z)
        out.append(new)
    return tuple(out)


def check_list_a():
    r"""The evidence for the record ``list-a-ratio``: D/lambda of the vertical rotations.

    Returns
    -------
    Evidence
    """
    res = []
    for th, sgn in ((sp.S.Zero, -1), (sp.pi, +1)):
        states = _pole_contexts(th)
        res.append(compare(lambda c: routh_D(c) / jellett_lam(c),
                           lambda c, sgn=sgn: -1 / (c.alpha + sgn) * _kpm(c, sgn), states=states))
    rp = max(e.printed_residual for e in res)
    return Evidence(rp <= X.TOL, None, rp, None, sum(e.n for e in res),
                    "D/lambda = I3 omega3 sqrt(d(±1)) / (-(alpha ∓ 1) I3 omega3) at theta = 0 (upper sign) "
                    "and theta = pi (lower sign)")


def check_list_b_g():
    r"""The evidence for the record ``list-b-g``: kinetic coefficient g.

    Returns
    -------
    Evidence
    """
    return compare(g_ref, lambda c: (c.I1 + (c.alpha - c.c) ** 2 + 1 - c.c**2) / 2,
                   lambda c: (c.I1 + c.m * c.R**2 * ((c.alpha - c.c) ** 2 + 1 - c.c**2)) / 2,
                   states=states_both0(), detail="against the theta_dot^2 coefficient of Kane's energy")


def check_list_b_V():
    r"""The evidence for the record ``list-b-v``: potential at D = lambda = 0.

    Returns
    -------
    Evidence
    """
    return compare(V_ref, lambda c: c.m * c.g * c.R * (1 - c.alpha * c.z), states=states_both0(),
                   detail="against Kane's energy at theta_dot = phi_dot = omega3 = 0")


def check_list_b_motions():
    r"""The evidence for the record ``list-b-motions``: D = lambda = 0 motions.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: jellett_lam(c), lambda c: c.I1 * c.phd * c.s**2, states=states_D0(),
                   detail="with D = 0 (omega3 = 0, as d > 0) Jellett's integral is I1 phi_dot sin^2(theta): "
                          "lambda = 0 forces phi_dot = 0 or sin(theta) = 0")


def check_list_d_phidot():
    r"""The evidence for the record ``list-d-phidot``: phi_dot at D = 0.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.phd, lambda c: jellett_lam(c) / (c.I1 * c.s**2), states=states_D0(),
                   detail="phi_dot of states with omega3 = 0 against lambda/(I1 sin^2 theta)")


def _V_c(c, z, D, power):
    d = d_of_z(c, z)
    return D**2 / (2 * c.I3 * d) * (
        c.beta * (1 - z**2) + 1
        + (c.alpha - z) ** 2 / (c.gamma**2 * (1 - z**2) ** power) * (c.beta * (c.alpha - z) ** 2 + c.gamma)
        + 2 * c.beta * (c.alpha - z) ** 2 / c.gamma) + c.m * c.g * c.R * (1 - c.alpha * z)


def check_list_c_V():
    r"""The evidence for the record ``list-c-v``: potential at lambda = 0.

    Returns
    -------
    Evidence
    """
    return compare(V_ref, lambda c: _V_c(c, c.z, routh_D(c), 2), lambda c: _V_c(c, c.z, routh_D(c), 1),
                   states=states_lambda0(), detail="against Kane's energy at theta_dot = 0, lambda = 0")


def check_list_c_pole():
    r"""The evidence for the record ``list-c-pole``: V(z, D, 0) is infinite at the poles.

    Returns
    -------
    Evidence
    """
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


def check_list_c_d2V():
    r"""The evidence for the record ``list-c-d2v``: second derivative of V(z, D, 0).

    Returns
    -------
    Evidence
    """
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


def check_list_c_p_alpha():
    r"""The evidence for the record ``list-c-p-alpha``: value of p at its local maximum.

    Returns
    -------
    Evidence
    """
    rng = random.Random(3)
    als = [sp.Rational(rng.randint(1, 999), 1000) for _ in range(20)]
    rp = max(X.residual(-(a**2 - 1) / (2 * a), _p(a, a)) for a in als)
    rc = max(X.residual(-(a**2 - 1) ** 2 / (2 * a), _p(a, a)) for a in als)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(als),
                    "p(alpha) evaluated exactly; note -(alpha^2-1)/(2 alpha) > 0 for 0 < alpha < 1, "
                    "contradicting the printed '< 0'")


def check_list_c_p_claims():
    r"""The evidence for the record ``list-c-p-claims``: p < 0 on (-1, 1), V(z, D, 0) convex.

    Returns
    -------
    Evidence
    """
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


def check_list_d_D():
    r"""The evidence for the record ``list-d-d``: Routh's integral in case d).

    Returns
    -------
    Evidence
    """
    return compare(lambda c: routh_D(c) ** 2, lambda c: c.w3**2 * c.d, lambda c: (c.I3 * c.w3) ** 2 * c.d,
                   detail="squares against Routh's D = I3 omega3 sqrt(d) (harmless: both vanish iff omega3 = 0)")


def _V_d(c, z, lam, printed):
    den = 2 * c.I1 * (1 - z**2) * sp.acos(z) if printed else 2 * c.I1**2 * (1 - z**2)
    return lam**2 / den * (c.m * c.R**2 * (c.alpha - z) ** 2 + c.I1) + c.m * c.g * c.R * (1 - c.alpha * z)


def check_list_d_V():
    r"""The evidence for the record ``list-d-v``: potential at D = 0.

    Returns
    -------
    Evidence
    """
    return compare(V_ref, lambda c: _V_d(c, c.z, jellett_lam(c), True), lambda c: _V_d(c, c.z, jellett_lam(c), False),
                   states=states_D0(), detail="against Kane's energy at theta_dot = 0, omega3 = 0 "
                                               "(50 digits: the printed form contains theta = arccos z)")


def check_list_d_d2V():
    r"""The evidence for the record ``list-d-d2v``: second derivative of V(z, 0, lambda).

    Returns
    -------
    Evidence
    """
    cases = []
    for c in contexts():
        d2 = sp.diff(_V_d(c, _z, 1, False), _z, 2)
        for z0 in _zs()[::3]:
            cases.append((c, z0, d2.subs(_z, z0)))
    rp = max(X.residual(-2 * c.m * c.R**2 * c.alpha / (c.I1**2 * (1 - z0**2) ** 3)
                        * _q(c.alpha, c.gamma / c.beta, z0), ref) for c, z0, ref in cases)
    return Evidence(rp <= X.TOL, None, rp, None, len(cases),
                    "against d^2/dz^2 of the (corrected, checked) V(z, 0, lambda) with lambda = 1, exact")


def check_list_d_q_claims():
    r"""The evidence for the record ``list-d-q-claims``: roots of q, convexity of V(z, 0, lambda).

    Returns
    -------
    Evidence
    """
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


def check_list_f_phidot():
    r"""The evidence for the record ``list-f-phidot``: phi_dot in terms of D and lambda.

    Returns
    -------
    Evidence
    """
    return compare(lambda c: c.phd,
                   lambda c: routh_D(c) / (c.I1 * c.s**2) * (jellett_lam(c) / routh_D(c) + (c.alpha - c.c) / sp.sqrt(c.d)),
                   detail="against the state's phi_dot, with D and lambda of the state")


def _h_cases():
    out = []
    for c in contexts():
        h = (c.alpha - _z) / sp.sqrt(d_of_z(c, _z))
        dh = sp.diff(h, _z)
        for z0 in _zs()[::2]:
            out.append((c, z0, dh.subs(_z, z0)))
    return out


def check_list_f_hprime():
    r"""The evidence for the record ``list-f-hprime``: derivative of h(z) = (alpha - z)/sqrt(d).

    Returns
    -------
    Evidence
    """
    cases = _h_cases()

    def f(sign):
        return max(X.residual(sign * c.gamma * (1 + c.beta - c.beta * c.alpha * z0) / d_of_z(c, z0) ** sp.Rational(3, 2),
                              ref) for c, z0, ref in cases)
    rp, rc = f(1), f(-1)
    return Evidence(rp <= X.TOL, rc <= X.TOL, rp, rc, len(cases), "against sympy's derivative of (alpha - z)/sqrt(d(z))")


def check_list_f_hzero():
    r"""The evidence for the record ``list-f-hzero``: h' has no zero in (-1, 1).

    Returns
    -------
    Evidence
    """
    ok = True
    for c in contexts():
        root = sp.solve(1 + c.beta - c.beta * c.alpha * _z, _z)[0]
        ok &= root == 1 / c.alpha + 1 / (c.alpha * c.beta) and root > 1
    return claim(ok, None, len(contexts()), "the zero of 1 + beta - beta alpha z is 1/alpha + 1/(alpha beta) > 1 "
                 "at the sampled parameters (alpha < 1); in general > 1 iff alpha < 1 + 1/beta")


def check_list_f_cusps():
    r"""At a latitude with phi_dot = 0 = theta_dot (lambda = -h(z_c) D), is V increasing in theta?

    Used by the record ``list-f-ii-cusps``.

    Returns
    -------
    Evidence
    """
    signs = []
    for c in contexts():
        for zc in (c.z, -c.z / 2 + sp.Rational(1, 5)):
            D = routh_D(c)
            lam = -(c.alpha - zc) / sp.sqrt(d_of_z(c, zc)) * D
            dVdz = sp.diff(V_sepeq(c, _z, D, lam), _z).subs(_z, zc)
            signs.append(sp.sign(sp.N(dVdz, 50)))
    # dV/dtheta = -sin(theta) dV/dz > 0: the motion lies at theta <= theta_c, so theta_c = theta_2
    at_theta1 = sum(bool(s > 0) for s in signs)
    at_theta2 = sum(bool(s < 0) for s in signs)
    return claim(at_theta1 == len(signs), at_theta2 == len(signs), len(signs),
                 f"dV/dtheta at the latitude theta_c where phi_dot = 0 (50 digits): positive in {at_theta2} of "
                 f"{len(signs)} cases, so E = V(theta_c) is reached from below at the larger turning angle: "
                 "the cusps lie on theta_2")


def check_list_f_iii():
    r"""The evidence for the record ``list-f-iii-sign``: sign of phi_dot at the turning latitudes.

    Returns
    -------
    Evidence
    """
    ok_sym = True
    for c in contexts():
        D, lam = routh_D(c), jellett_lam(c)
        ok_sym &= X.residual(V_sepeq(c, c.z, -D, -lam), V_sepeq(c, c.z, D, lam)) <= X.TOL
    # corrected claim: h decreasing on (-1, 1), so lambda/D + h(cos theta) increases with theta
    ok_mono = all(ref < 0 for _, _, ref in _h_cases())
    return claim(False if ok_sym else True, ok_mono and ok_sym, len(contexts()),
                 "V(z, -D, -lambda) = V(z, D, lambda) exactly while phi_dot changes sign: (D, lambda) and "
                 "(-D, -lambda) have the same theta_1, theta_2 and opposite phi_dot, so the printed sign pattern "
                 "holds for one sign of D only; h' < 0 on (-1, 1) gives the corrected statement")
