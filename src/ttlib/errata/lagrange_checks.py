r"""The exact checks of the paper's statements on the Lagrange top, one per record of
:mod:`ttlib.errata`, from its Lagrangian with sympy at exact states."""
from __future__ import annotations

import sympy as sp

from .evaluation import claim
from .states import lt_compare, lt_integrals, lt_symbols


# --- Lagrange top -----------------------------------------------------------------------

def check_lt_integrals():
    r"""The evidence for the record ``lt-integrals``: Lagrangian and integrals of the Lagrange top.

    Returns
    -------
    Evidence
    """
    def printed(S):
        th, thd, phd, psd, I1, I3, mgl = (S[k] for k in ("th", "thd", "phd", "psd", "I1", "I3", "mgl"))
        w3 = psd + phd * sp.cos(th)
        return (I3 * w3, I1 * phd * sp.sin(th) ** 2 + I3 * sp.cos(th) * w3,
                I1 * phd * sp.sin(th) ** 2 + I3 * w3 * sp.cos(th),
                sp.Rational(1, 2) * I1 * (thd**2 + phd**2 * sp.sin(th) ** 2) + sp.Rational(1, 2) * I3 * w3**2
                + mgl * sp.cos(th))

    def ref(S):
        L3, Lz, E = lt_integrals(S)
        return (L3, Lz, Lz, E)
    return lt_compare(ref, printed, detail="L3 = dL/dpsi_dot, Lz = dL/dphi_dot (cyclic angles), "
                                            "E = sum qdot dL/dqdot - L")


def check_lt_VLT():
    r"""The evidence for the record ``lt-vlt``: effective potential of the Lagrange top.

    Returns
    -------
    Evidence
    """
    def ref(S):
        L3, Lz, E = lt_integrals(S)
        return (2 / S["I1"] * (E - L3**2 / (2 * S["I3"])) - S["thd"] ** 2,)

    def printed(S):
        L3, Lz, _ = lt_integrals(S)
        th = S["th"]
        return ((Lz - L3 * sp.cos(th)) ** 2 / (S["I1"] ** 2 * sp.sin(th) ** 2) + 2 * S["mgl"] / S["I1"] * sp.cos(th),)
    return lt_compare(ref, printed, detail="V_LT against (2/I1)(E - L3^2/(2 I3)) - theta_dot^2, "
                                            "i.e. theta_dot^2 + V_LT is constant")


def check_lt_a():
    r"""The evidence for the record ``lt-a``: integrals of the vertical rotations.

    Returns
    -------
    Evidence
    """
    def ref(S):
        L3, Lz, _ = lt_integrals(S)
        return (Lz, Lz)

    def pm(S):
        return sp.cos(S["th"])        # +1 at theta = 0, -1 at theta = pi

    def printed(S):
        L3, _, _ = lt_integrals(S)
        return (pm(S) * L3, S["I3"] * (S["psd"] + pm(S) * S["phd"]))

    def corrected(S):
        L3, _, _ = lt_integrals(S)
        return (pm(S) * L3, pm(S) * S["I3"] * (S["psd"] + pm(S) * S["phd"]))
    return lt_compare(ref, printed, corrected, poles=True,
                       detail="Lz at theta = 0 (upper sign) and theta = pi (lower sign) against ±L3 and "
                              "I3(psi_dot ± phi_dot)")


def check_lt_b():
    r"""The evidence for the record ``lt-b``: L3 = Lz = 0 gives phi_dot = 0.

    Returns
    -------
    Evidence
    """
    def ref(S):
        return (0,)

    def printed(S):
        th = S["th"]
        L3, Lz = 0, 0
        return ((Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2),)
    ev = lt_compare(ref, printed, detail="phi_dot = (Lz - L3 cos theta)/(I1 sin^2 theta) = 0 when L3 = Lz = 0, "
                                          "so the axis moves in a fixed vertical plane")
    return ev


def check_lt_c():
    r"""The evidence for the record ``lt-c``: turning points of the spherical pendulum.

    Returns
    -------
    Evidence
    """
    def ref(S):
        _, Lz, E = lt_integrals(S)
        return (E.subs({S["thd"]: 0, S["psd"]: -S["phd"] * sp.cos(S["th"])}),)

    def printed(S):
        Lz = S["I1"] * S["phd"] * sp.sin(S["th"]) ** 2
        return (Lz**2 / (2 * S["I1"] * sp.sin(S["th"]) ** 2) + S["mgl"] * sp.cos(S["th"]),)
    return lt_compare(ref, printed, detail="E at a turning point (theta_dot = 0) with omega3 = 0")


def check_lt_e():
    r"""The evidence for the record ``lt-e``: turning points and precession rate of the Lagrange top.

    Returns
    -------
    Evidence
    """
    def ref(S):
        L3, Lz, E = lt_integrals(S)
        return (E.subs(S["thd"], 0), S["phd"])

    def printed(S):
        L3, Lz, _ = lt_integrals(S)
        th = S["th"]
        return ((Lz - L3 * sp.cos(th)) ** 2 / (2 * S["I1"] * sp.sin(th) ** 2) + L3**2 / (2 * S["I3"])
                + S["mgl"] * sp.cos(th), (Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2))
    return lt_compare(ref, printed, detail="E at theta_dot = 0 and phi_dot against the integrals")


def check_lt_kinds():
    r"""The evidence for the record ``lt-e-kinds``: waves, cusps, loops.

    Returns
    -------
    Evidence
    """
    S = lt_symbols()
    L3, Lz, _ = lt_integrals(S)
    th = S["th"]
    phidot = (Lz - L3 * sp.cos(th)) / (S["I1"] * sp.sin(th) ** 2)
    ident = sp.simplify(phidot * S["I1"] * sp.sin(th) ** 2 / L3 - (Lz / L3 - sp.cos(th))) == 0
    return claim(ident, None, 1, "phi_dot = L3 (Lz/L3 - cos theta)/(I1 sin^2 theta): it vanishes exactly where "
                                 "cos theta = Lz/L3, so the sign pattern at theta_1, theta_2 is that of (i)-(iii)")
