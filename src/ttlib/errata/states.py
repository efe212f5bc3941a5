r"""Helpers shared by the exact checks of :mod:`ttlib.errata`: integrals and potential as the paper
prints them, states with special integrals, random sliding data, the Lagrange top's Lagrangian."""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from . import evaluation as X
from .evaluation import Ctx, Evidence, contexts, cross, dot, energy_at


# =========================================================================== helpers
def oxa_dot(c: Ctx) -> sp.Matrix:
    r"""Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Matrix, shape (3, 1)
    """
    return cross(c.omega_dot, c.a) + cross(c.omega, c.a_dot)


def jellett_lam(c: Ctx) -> sp.Expr:
    r""":math:`\lambda = I_1\dot\varphi\sin^2\theta - (\alpha - \cos\theta)I_3\omega_3`.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        λ [kg m²/s], exact.
    """
    return c.I1 * c.phd * c.s**2 - (c.alpha - c.c) * c.I3 * c.w3


def routh_D(c: Ctx) -> sp.Expr:
    r"""Routh's integral :math:`D = I_3\omega_3\sqrt{d(\cos\theta)}` at the state.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        D [kg m²/s], exact.
    """
    return c.I3 * c.w3 * sp.sqrt(c.d)


def d_of_z(c: Ctx, z):
    r""":math:`d(z) = \gamma + \beta(\alpha - z)^2 + \beta\gamma(1 - z^2)`, exact.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`); only its parameters are used.
    z : sympy.Expr
        :math:`\cos\theta` (a number or a symbol).

    Returns
    -------
    sympy.Expr
    """
    return c.gamma + c.beta * (c.alpha - z) ** 2 + c.beta * c.gamma * (1 - z**2)


def V_sepeq(c: Ctx, z, D, lam):
    r"""The paper's V(z, D, lambda), equation (sepeq), as printed.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`); only its parameters are used.
    z : sympy.Expr
        :math:`\cos\theta` (a number or a symbol).
    D, lam : sympy.Expr
        Routh's and Jellett's integrals.

    Returns
    -------
    sympy.Expr
        V [J].
    """
    d = d_of_z(c, z)
    M = lam * sp.sqrt(d) + (c.alpha - z) * D
    b, gm = c.beta, c.gamma
    return c.m * c.g * c.R * (1 - c.alpha * z) + 1 / (2 * c.I3 * d) * (
        M**2 * (b * (c.alpha - z) ** 2 + gm) / (gm**2 * (1 - z**2))
        + D**2 * (b * (1 - z**2) + 1) + 2 * D * b * (c.alpha - z) * M / gm)


def g_sepeq(c: Ctx, z):
    r"""The paper's :math:`g(z) = \tfrac12 I_3[\beta((\alpha-z)^2 + 1 - z^2) + \gamma]`, equation (sepeq).

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`); only its parameters are used.
    z : sympy.Expr
        :math:`\cos\theta` (a number or a symbol).

    Returns
    -------
    sympy.Expr
        g [kg m²].
    """
    return sp.Rational(1, 2) * c.I3 * (c.beta * ((c.alpha - z) ** 2 + 1 - z**2) + c.gamma)


def V_ref(c: Ctx) -> sp.Expr:
    r"""V at the state: Kane's energy with theta_dot = 0.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        [J], exact.
    """
    return energy_at(c.params, c.theta, 0, c.phd, c.w3)


def g_ref(c: Ctx) -> sp.Expr:
    r"""g at the state: coefficient of theta_dot^2 in Kane's energy.

    Parameters
    ----------
    c : Ctx
        An exact state (:func:`ttlib.errata.evaluation.contexts`).

    Returns
    -------
    sympy.Expr
        [kg m²], exact.
    """
    return energy_at(c.params, c.theta, 1, c.phd, c.w3) - V_ref(c)


def _with_rates(c: Ctx, phd, w3) -> Ctx:
    """A shallow copy of ``c`` with other rates (no new accelerations: only for energy-type checks)."""
    new = object.__new__(Ctx)
    new.__dict__.update(c.__dict__)
    new.phd, new.w3 = phd, w3
    return new


def states_lambda0() -> tuple[Ctx, ...]:
    r"""States with lambda = 0 (phi_dot from Jellett's integral).

    Returns
    -------
    tuple of Ctx
        Copies of :func:`ttlib.errata.evaluation.contexts` with other rates (no new
        accelerations: for energy-type checks only).
    """
    return tuple(_with_rates(c, (c.alpha - c.c) * c.I3 * c.w3 / (c.I1 * c.s**2), c.w3) for c in contexts())


def states_D0() -> tuple[Ctx, ...]:
    r"""States with D = 0 (omega_3 = 0).

    Returns
    -------
    tuple of Ctx
        Copies of :func:`ttlib.errata.evaluation.contexts` with other rates (no new
        accelerations: for energy-type checks only).
    """
    return tuple(_with_rates(c, c.phd, 0) for c in contexts())


def states_both0() -> tuple[Ctx, ...]:
    r"""States with D = lambda = 0 (phi_dot = omega_3 = 0).

    Returns
    -------
    tuple of Ctx
        Copies of :func:`ttlib.errata.evaluation.contexts` with other rates (no new
        accelerations: for energy-type checks only).
    """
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


def compare_sliding(printed, corrected=None, detail=""):
    r"""The energy rate of the sliding top as printed (and corrected) against the rate from the random sliding data.

    Parameters
    ----------
    printed, corrected : callable
        ``f(s)`` of one sliding data set (a dict with the state ``"c"``, ``"F"``, ``"vA"``, ...).
    detail : str
        What was computed.

    Returns
    -------
    Evidence
    """
    data = _sliding_data()
    rp = max(X.residual(printed(s), s["Edot"]) for s in data)
    rc = None if corrected is None else max(X.residual(corrected(s), s["Edot"]) for s in data)
    return Evidence(rp <= X.TOL, None if rc is None else rc <= X.TOL, rp, rc, len(data), detail)


# --------------------------------------------------------------------------- Lagrange top
@lru_cache(maxsize=None)
def lt_symbols():
    r"""The symbols and the Lagrangian of the Lagrange top (cached).

    Returns
    -------
    dict
        ``th, thd, phd, psd, I1, I3, mgl`` (sympy symbols) and ``Lag``.
    """
    th, thd, phd, psd = sp.symbols("theta theta_dot phi_dot psi_dot", real=True)
    I1, I3, mgl = sp.symbols("I_1 I_3 mgl", positive=True)
    Lag = (sp.Rational(1, 2) * I1 * (thd**2 + phd**2 * sp.sin(th) ** 2)
           + sp.Rational(1, 2) * I3 * (psd + phd * sp.cos(th)) ** 2 - mgl * sp.cos(th))
    return {"th": th, "thd": thd, "phd": phd, "psd": psd, "I1": I1, "I3": I3, "mgl": mgl, "Lag": Lag}


@lru_cache(maxsize=None)
def _lt_states(n: int = 6, poles: bool = False) -> tuple[dict, ...]:
    rng = random.Random(1976 + poles)
    S = lt_symbols()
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


def lt_compare(reference, printed, corrected=None, poles=False, detail=""):
    r"""A formula of the Lagrange top as printed (and corrected) against a reference from its Lagrangian, at exact states.

    Parameters
    ----------
    reference, printed, corrected : sympy.Expr
        In the symbols of :func:`lt_symbols`.
    poles : bool
        Use states near the poles.
    detail : str
        What was computed.

    Returns
    -------
    Evidence
    """
    states = _lt_states(poles=poles)
    S = lt_symbols()

    def ev(f, v):
        return [sp.sympify(e).xreplace(v) for e in f(S)]
    rp = max(X.residual(ev(printed, v), ev(reference, v)) for v in states)
    rc = None if corrected is None else max(X.residual(ev(corrected, v), ev(reference, v)) for v in states)
    return Evidence(rp <= X.TOL, None if rc is None else rc <= X.TOL, rp, rc, len(states), detail)


def lt_integrals(S):
    r""":math:`L_3 = \partial L/\partial\dot\psi`, :math:`L_z = \partial L/\partial\dot\varphi`, :math:`E = \sum\dot q\,\partial L/\partial\dot q - L` (Noether / Legendre).

    Parameters
    ----------
    S : dict
        :func:`lt_symbols`.

    Returns
    -------
    L3, Lz, E : sympy.Expr
    """
    Lag = S["Lag"]
    L3 = sp.diff(Lag, S["psd"])
    Lz = sp.diff(Lag, S["phd"])
    E = sum(v * sp.diff(Lag, v) for v in (S["thd"], S["phd"], S["psd"])) - Lag
    return L3, Lz, E
