r"""The computations behind :mod:`ttlib.errata`: independent values at exact states.

The reference ("truth") for every formula of the paper comes from the Kane
derivation :mod:`ttlib.kane` (sympy.physics.mechanics, no use of the paper's
equations): the orientation, angular velocity, angular momentum, centre-of-mass
velocity, contact vector and energy of its model, and its accelerations
(:func:`ttlib.kane.kane_accelerations_numeric`).  They are evaluated at
random *exact* states: rational parameters, rational rates and angles
:math:`\arccos c` with rational :math:`\cos` and :math:`\sin`, so that every
quantity is a rational number and an identity is checked by exact rational
arithmetic.  Quantities with square roots (:math:`\sqrt{d}`) are compared to
50 significant digits.

:class:`Evidence` is what a check returns; :func:`compare` builds it from a
reference and a printed (and corrected) formula, each a function of a
:class:`Ctx`.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Sequence

import sympy as sp

__all__ = ["Evidence", "Ctx", "contexts", "compare", "claim", "residual", "TOL", "kane_vectors",
           "energy_at", "cross", "dot"]

#: relative residual below which a formula counts as agreeing (exact cases give 0)
TOL = 1e-40
#: number of random exact states per check
N_STATES = 6
_DIGITS = 50


@dataclass(frozen=True)
class Evidence:
    """The outcome of one check.

    Attributes
    ----------
    printed_ok : bool
        The printed formula agrees with the derivation (or the printed claim holds).
    corrected_ok : bool or None
        The corrected formula agrees (None when there is no correction).
    printed_residual, corrected_residual : float or None
        Largest relative deviation from the reference over the states
        (exactly 0.0 for an identity checked in rational arithmetic).
    n : int
        Number of states / parameter sets / cases evaluated.
    detail : str
        One line on what was computed.
    """

    printed_ok: bool
    corrected_ok: bool | None
    printed_residual: float | None
    corrected_residual: float | None
    n: int
    detail: str

    def summary(self) -> str:
        """A one-line, deterministic report (residuals as threshold booleans).

        Returns
        -------
        str
            E.g. ``"printed agrees: True (residual 0 (exact)); 6 cases"``; a
            residual at most ``TOL`` = 1e-40 reads ``below 1e-40``.

        Examples
        --------
        >>> Evidence(False, True, 0.5, 0.0, 6, "").summary()
        'printed agrees: False (residual 0.5); corrected agrees: True (residual 0 (exact)); 6 cases'
        """
        def r(x):
            if x is None:
                return "n/a"
            if x == 0:
                return "0 (exact)"
            return f"below {TOL:.0e}" if x <= TOL else f"{x:.3g}"
        s = f"printed agrees: {self.printed_ok} (residual {r(self.printed_residual)})"
        if self.corrected_ok is not None:
            s += f"; corrected agrees: {self.corrected_ok} (residual {r(self.corrected_residual)})"
        return s + f"; {self.n} cases"


# --------------------------------------------------------------------------- states

def random_rational(rng: random.Random, lo: float, hi: float, den: int = 1000) -> sp.Rational:
    r"""A random rational number in [lo, hi] with denominator ``den``.

    Parameters
    ----------
    rng : random.Random
        The generator (seeded by the caller, so that the states are reproducible).
    lo, hi : float
        The interval.
    den : int
        The denominator.

    Returns
    -------
    sympy.Rational

    Examples
    --------
    >>> import random
    >>> x = random_rational(random.Random(1), 0.1, 0.2)
    >>> bool(sp.Rational(1, 10) <= x <= sp.Rational(1, 5)), x.q <= 1000
    (True, True)
    """
    return sp.Rational(rng.randint(int(lo * den), int(hi * den)), den)


def _circle_angle(rng: random.Random, min_sin=sp.Rational(1, 10)) -> sp.Expr:
    """``acos(c)`` with rational cosine and sine (sine >= min_sin)."""
    while True:
        t = sp.Rational(rng.randint(1, 40), rng.randint(1, 40))
        c, s = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
        if s >= min_sin:
            return sp.acos(c)


def random_parameters(rng: random.Random) -> dict[str, sp.Rational]:
    r"""Random exact parameters of an admissible tippe top.

    m ∈ [0.01, 0.5] kg, R ∈ [0.01, 0.1] m, :math:`I_3 = k_3 mR^2` with
    :math:`k_3 \in [0.2, 0.7]`, :math:`I_1 = \gamma I_3` with γ ∈ [0.55, 1.6],
    α ∈ [0.05, 0.95], g ∈ [1, 20] m/s², all rational.

    Parameters
    ----------
    rng : random.Random
        The generator.

    Returns
    -------
    dict of str to sympy.Rational
        Keys ``m, R, alpha, I1, I3, g`` [kg, m, 1, kg m², kg m², m/s²].
    """
    m = random_rational(rng, 0.01, 0.5)
    R = random_rational(rng, 0.01, 0.1)
    k3 = random_rational(rng, 0.2, 0.7)
    gamma = random_rational(rng, 0.55, 1.6)
    I3 = k3 * m * R**2
    return {"m": m, "R": R, "alpha": random_rational(rng, 0.05, 0.95), "I1": gamma * I3, "I3": I3,
            "g": random_rational(rng, 1, 20, den=100)}


@lru_cache(maxsize=None)
def kane_vectors() -> dict[str, sp.Matrix]:
    r"""The vectors of the Kane model, inertial components in plain symbols.

    Keys: ``e1, e2, e3`` (the paper's frame :math:`\hat 1, \hat 2, \hat 3`;
    :math:`\hat 1, \hat 3` span the vertical plane through the axis, built
    here as ``N.orientnew(..., (phi, theta, 0), "ZYZ")``), ``zhat``, ``a``
    (CM to contact), ``omega``, ``L`` (about CM), ``vC`` (CM velocity from the
    rolling constraints), ``s_z`` (height of CM, as a 1×1 matrix); with
    ``<key>_dot`` their total time derivatives, which contain the plain
    acceleration symbols of :func:`acc_symbols`.

    Returns
    -------
    dict of str to sympy.Matrix
        3×1 matrices (``s_z`` and the energy are scalars), in plain symbols.
    """
    from .. import kane as K
    S = K.kane_system()
    N, B = S["N"], S["B"]
    P = K.plain_symbols()
    th, ph = S["q"][0], S["q"][1]
    Fr = N.orientnew("Fpaper", "Body", (ph, th, 0), "ZYZ")

    def comps(v):
        return sp.Matrix([S["to_plain"](v.dot(e)) for e in (N.x, N.y, N.z)])

    out = {
        "e1": comps(Fr.x), "e2": comps(Fr.y), "e3": comps(B.z), "zhat": sp.Matrix([0, 0, 1]),
        "a": comps(S["A"].pos_from(S["C"])),
        "omega": comps(B.ang_vel_in(N)),
        "L": comps(S["body"].angular_momentum(S["C"], N)),
        "vC": comps(S["C"].vel(N)),
        "s_z": sp.Matrix([S["to_plain"](S["C"].pos_from(S["O"]).dot(N.z))]),
    }
    thdd, phdd, w3d = acc_symbols()
    rates = {P["theta"]: P["theta_dot"], P["varphi"]: P["phi_dot"],
             P["psi"]: P["omega_3"] - P["phi_dot"] * sp.cos(P["theta"]),
             P["theta_dot"]: thdd, P["phi_dot"]: phdd, P["omega_3"]: w3d}

    def ddt(X):
        return X.applyfunc(lambda e: sum((sp.diff(e, x) * xd for x, xd in rates.items()), sp.S.Zero))

    for k in list(out):
        out[k + "_dot"] = ddt(out[k])
    return out


@lru_cache(maxsize=None)
def acc_symbols() -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
    r"""Plain symbols for θ̈, φ̈, ω̇3 used in :func:`kane_vectors`.

    Returns
    -------
    tuple of sympy.Symbol
        ``(theta_ddot, phi_ddot, omega3_dot)``.
    """
    return sp.symbols("theta_ddot phi_ddot omega3_dot", real=True)


class Ctx:
    r"""All quantities at one exact state (attributes, sympy numbers / 3×1 matrices).

    Parameters ``m, R, alpha, I1, I3, g, beta, gamma``; angles ``c, s``
    (:math:`\cos\theta`, :math:`\sin\theta`, also ``z = c``), rates ``thd, phd,
    w3, psd`` (:math:`\dot\psi = \omega_3 - \dot\varphi\cos\theta`), Kane's
    accelerations ``thdd, phdd, w3d``; the vectors of :func:`kane_vectors`
    and their derivatives; ``Imat`` (inertia tensor about CM, inertial
    components), ``F`` (the contact force Newton's law requires,
    :math:`m\dot v_{CM} + mg\hat z`), ``E`` (Kane's energy), ``d`` (the
    paper's d(z), here only as reference data for formulas that need it).

    Parameters
    ----------
    params : dict
        Exact (rational) parameter values ``m, R, alpha, I1, I3, g`` [SI], keyed
        by name as the parameters of :mod:`ttlib.kane`.
    state : sequence of sympy.Expr, length 6
        The exact Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    """

    def __init__(self, params: dict, state: Sequence[sp.Expr]):
        from .. import kane as K
        P = K.plain_symbols()
        for k, v in params.items():
            setattr(self, k, v)
        th, ph, ps, thd, phd, w3 = state
        acc = K.kane_accelerations_numeric(params, state)
        self.thdd, self.phdd, self.w3d = acc["theta_ddot"], acc["phi_ddot"], acc["omega3_dot"]
        self.c, self.s = sp.cos(th), sp.sin(th)
        self.z = self.c
        self.thd, self.phd, self.w3 = thd, phd, w3
        self.psd = w3 - phd * self.c
        self.beta = self.m * self.R**2 / self.I3
        self.gamma = self.I1 / self.I3
        self.d = self.gamma + self.beta * (self.alpha - self.z) ** 2 + self.beta * self.gamma * (1 - self.z**2)
        sym = {K.PARAMETERS[k]: v for k, v in params.items()}
        sym.update({P["theta"]: th, P["varphi"]: ph, P["psi"]: ps, P["theta_dot"]: thd,
                    P["phi_dot"]: phd, P["omega_3"]: w3})
        sym.update(dict(zip(acc_symbols(), (self.thdd, self.phdd, self.w3d))))
        self._subs = sym
        for k, X in kane_vectors().items():
            setattr(self, k, X.xreplace(sym))
        self.Imat = self.I1 * sp.eye(3) + (self.I3 - self.I1) * self.e3 * self.e3.T
        self.F = self.m * self.vC_dot + self.m * self.g * self.zhat
        self.E = K.kane_energy().xreplace(sym)
        self.state = tuple(state)
        self.theta = th
        self.params = dict(params)


@lru_cache(maxsize=None)
def contexts(n: int = N_STATES, seed: int = 20070309) -> tuple[Ctx, ...]:
    r"""``n`` random exact states (deterministic for a given seed).

    Parameters
    ----------
    n : int
        Number of states.
    seed : int
        Seed of ``random.Random``.

    Returns
    -------
    tuple of Ctx
        Cached: the same tuple for the same arguments.
    """
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        p = random_parameters(rng)
        w0 = int(sp.sqrt(p["g"] / p["R"])) + 1
        state = (_circle_angle(rng), _circle_angle(rng, 0), _circle_angle(rng, 0),
                 w0 * random_rational(rng, -2, 2), w0 * random_rational(rng, -4, 4), w0 * random_rational(rng, -10, 10))
        out.append(Ctx(p, state))
    return tuple(out)


# --------------------------------------------------------------------------- comparison

def _flat(x) -> list:
    if isinstance(x, sp.MatrixBase):
        return list(x)
    if isinstance(x, (tuple, list)):
        return [e for y in x for e in _flat(y)]
    return [sp.sympify(x)]


def _abs(x: sp.Expr) -> float:
    x = sp.sympify(x)
    if x.is_Rational:
        return float(abs(x))
    return float(abs(sp.N(x, _DIGITS + 10)))


def residual(value, reference) -> float:
    r"""Largest ``|value - reference|`` over the components, relative to the largest ``|reference|``.

    Exact (0.0) when both are rational and equal; otherwise evaluated to 60 digits.
    A reference that is identically zero is compared in absolute terms.

    Parameters
    ----------
    value, reference : number, sympy expression, Matrix or tuple
        Of matching shapes.

    Returns
    -------
    float
        The relative residual (0.0 for exact equality).

    Raises
    ------
    ValueError
        If the shapes differ.

    Examples
    --------
    >>> residual(sp.Rational(1, 3), sp.Rational(1, 3)), residual(sp.sqrt(2) ** 2, 2)
    (0.0, 0.0)
    >>> round(residual((3, 4), (3, 5)), 12)
    0.2
    """
    v, r = _flat(value), _flat(reference)
    if len(v) != len(r):
        raise ValueError("value and reference must have the same number of components")
    diffs = [sp.sympify(a - b) for a, b in zip(v, r)]
    if all(dd.is_Rational and dd == 0 for dd in diffs):
        return 0.0
    scale = max([_abs(b) for b in r] + [0.0])
    scale = scale if scale > 0 else 1.0
    return max(_abs(dd) for dd in diffs) / scale


Formula = Callable[[Ctx], object]


def compare(reference: Formula, printed: Formula, corrected: Formula | None = None,
            states: Sequence[Ctx] | None = None, detail: str = "") -> Evidence:
    r"""Evaluate ``printed`` (and ``corrected``) against ``reference`` at exact states.

    Parameters
    ----------
    reference, printed, corrected : callables ``Ctx -> number | Matrix | tuple``
        The reference comes from the independent derivation.
    states : sequence of Ctx, optional
        Default :func:`contexts`.
    detail : str
        Description of the computation for the report.

    Returns
    -------
    Evidence
        The worst residuals over the states, and whether each is below :data:`TOL`.
    """
    states = contexts() if states is None else states
    rp = max(residual(printed(c), reference(c)) for c in states)
    rc = None if corrected is None else max(residual(corrected(c), reference(c)) for c in states)
    return Evidence(rp <= TOL, None if rc is None else rc <= TOL, rp, rc, len(states), detail)


def claim(printed_holds: bool, corrected_holds: bool | None, n: int, detail: str) -> Evidence:
    r"""Evidence for a computed qualitative claim (no residuals).

    Parameters
    ----------
    printed_holds : bool
        Whether the claim as printed holds.
    corrected_holds : bool or None
        Whether the corrected claim holds (None if none is given).
    n : int
        Number of cases checked.
    detail : str
        What was computed.

    Returns
    -------
    Evidence
    """
    return Evidence(bool(printed_holds), None if corrected_holds is None else bool(corrected_holds),
                    None, None, n, detail)


def cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    r"""Cross product of 3×1 matrices.

    Parameters
    ----------
    a, b : sympy.Matrix, shape (3, 1)

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        :math:`a \times b`.

    Examples
    --------
    >>> cross(sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])).T
    Matrix([[0, 0, 1]])
    """
    return a.cross(b)


def dot(a: sp.Matrix, b: sp.Matrix) -> sp.Expr:
    r"""Scalar product of 3×1 matrices.

    Parameters
    ----------
    a, b : sympy.Matrix, shape (3, 1)

    Returns
    -------
    sympy.Expr
        :math:`a\cdot b`.
    """
    return (a.T * b)[0]


def energy_at(params: dict, theta: sp.Expr, theta_dot: sp.Expr, phi_dot: sp.Expr, omega3: sp.Expr) -> sp.Expr:
    r"""Kane's energy (:func:`ttlib.kane.kane_energy`) at the given numbers.

    Parameters
    ----------
    params : dict
        The top's parameters (:func:`random_parameters`).
    theta, theta_dot, phi_dot, omega3 : sympy.Expr
        The state [rad, rad/s, rad/s, rad/s], exact.

    Returns
    -------
    sympy.Expr
        The energy [J], exact.
    """
    from .. import kane as K
    P = K.plain_symbols()
    subs = {K.PARAMETERS[k]: v for k, v in params.items()}
    subs.update({P["theta"]: theta, P["theta_dot"]: theta_dot, P["phi_dot"]: phi_dot, P["omega_3"]: omega3})
    return K.kane_energy().xreplace(subs)
