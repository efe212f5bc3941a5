r"""Jellett's integral and the energy balance of the sliding top, as sympy identities."""
from __future__ import annotations

import sympy as sp

__all__ = ["sliding_conservation_identities"]


# ----------------------------------------------------------------------------- the derivations in sympy
def sliding_conservation_identities() -> dict[str, sp.Expr]:
    r"""Jellett's integral and the energy balance of the sliding top, as sympy identities.

    With :math:`a = R(\alpha\hat 3 - \hat z)`, :math:`L = I_1\omega + (I_3-I_1)(\omega\cdot\hat 3)\hat 3`,
    a contact force F and the velocity v of the centre of mass (all components
    free symbols): :math:`\frac{d}{dt}(L\cdot a) = (a\times F)\cdot a + L\cdot(R\alpha\,\omega\times\hat 3)`
    and :math:`\dot E - F\cdot v_A` with :math:`v_A = v + \omega\times a`, expanded.  Both
    vanish: λ is conserved and :math:`\dot E = F\cdot v_A` for any force at the contact point.

    Returns
    -------
    dict
        ``"d(L.a)/dt"``, ``"dE/dt - F.v_A"`` -> sympy expression (0).

    Examples
    --------
    >>> sliding_conservation_identities()
    {'d(L.a)/dt': 0, 'dE/dt - F.v_A': 0}
    """
    w_ = sp.Matrix(sp.symbols("omega_1:4", real=True))
    n_ = sp.Matrix(sp.symbols("n_1:4", real=True))
    F_ = sp.Matrix(sp.symbols("F_1:4", real=True))
    v_ = sp.Matrix(sp.symbols("v_1:4", real=True))
    R_, al_, I1_, I3_, m_, g_ = sp.symbols("R alpha I_1 I_3 m g", positive=True)
    a_ = R_ * (al_ * n_ - sp.Matrix([0, 0, 1]))
    L_ = I1_ * w_ + (I3_ - I1_) * w_.dot(n_) * n_
    dE = v_.dot(F_ - m_ * g_ * sp.Matrix([0, 0, 1])) + w_.dot(a_.cross(F_)) + m_ * g_ * v_[2]
    return {"d(L.a)/dt": sp.expand(a_.cross(F_).dot(a_) + L_.dot(R_ * al_ * w_.cross(n_))),
            "dE/dt - F.v_A": sp.expand(dE - F_.dot(v_ + w_.cross(a_)))}
