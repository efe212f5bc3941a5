r"""Limits in which the rolling top becomes a Lagrange top.

The rolling top depends on its parameters only through :math:`\alpha`,
:math:`\beta = mR^2/I_3`, :math:`\gamma = I_1/I_3` and :math:`mgR/I_3`.

**The small-sphere limit** (``shrunk_top``): :math:`R\to\varepsilon R`,
:math:`g\to g/\varepsilon` with m, I1, I3, α fixed, so that
:math:`\beta\propto\varepsilon^2\to 0` while :math:`\alpha mgR` stays fixed.
The rolling top tends to the *hanging* Lagrange top with the same
:math:`I_1, I_3` and :math:`Mgl = -\alpha mgR` (:func:`lagrange_counterpart`), and

.. math:: D/\sqrt\gamma \to L_3,\qquad \lambda + \alpha D/\sqrt\gamma \to L_z,\qquad E - mgR \to E_{LT},

with corrections of first order in β.

**The peg limit** (``peg_top``): :math:`R\to\varepsilon R` and
:math:`\alpha\to\alpha/\varepsilon` with :math:`l = \alpha R` and g fixed: a top
whose contact is a point at distance l from the centre of mass.  The rolling
constraint then pins the contact point, and the top tends to the Lagrange top
with :math:`I_1 + ml^2` (the moment about the pivot), :math:`I_3` and
:math:`Mgl = -mgl` (:func:`peg_counterpart`); corrections are of first order
in :math:`R/l`.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .lagrange import LagrangeTop
from .simulation import simulate
from .top import TippeTop

if TYPE_CHECKING:  # pragma: no cover
    pass

__all__ = ["shrunk_top", "lagrange_counterpart", "lagrange_integrals",
           "peg_top", "peg_counterpart", "peg_integrals", "convergence_order", "limit_errors"]


def _eps(eps: float) -> float:
    eps = float(eps)
    if not np.isfinite(eps) or eps <= 0:
        raise ValueError(f"eps must be a positive finite number, got {eps!r}")
    return eps


def shrunk_top(top: TippeTop, eps: float) -> TippeTop:
    r"""The top with :math:`R\to\varepsilon R`, :math:`g\to g/\varepsilon` (β scales as ε², αmgR is kept)."""
    eps = _eps(eps)
    return TippeTop(m=top.m, R=eps * top.R, alpha=top.alpha, I1=top.I1, I3=top.I3, g=top.g / eps)


def lagrange_counterpart(top: TippeTop) -> LagrangeTop:
    r"""The Lagrange top of the small-sphere limit: :math:`I_1, I_3`, :math:`Mgl = -\alpha mgR`."""
    return LagrangeTop(I1=top.I1, I3=top.I3, Mgl=-top.alpha * top.mgR)


def lagrange_integrals(top: TippeTop, D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Map (D, λ, E) to the Lagrange top's (L3, Lz, E_LT) of the small-sphere limit.

    :math:`L_3 = D/\sqrt\gamma`, :math:`L_z = \lambda + \alpha D/\sqrt\gamma`, :math:`E_{LT} = E - mgR`;
    exact in the limit β → 0.
    """
    D, lam, E = (np.asarray(x, dtype=float) for x in (D, lam, E))
    L3 = D / np.sqrt(top.gamma)
    return L3, lam + top.alpha * L3, E - top.mgR


def peg_top(top: TippeTop, eps: float) -> TippeTop:
    r"""The top with :math:`R\to\varepsilon R`, :math:`\alpha\to\alpha/\varepsilon` (l = αR and g kept)."""
    eps = _eps(eps)
    return TippeTop(m=top.m, R=eps * top.R, alpha=top.alpha / eps, I1=top.I1, I3=top.I3, g=top.g)


def peg_counterpart(top: TippeTop) -> LagrangeTop:
    r"""The Lagrange top of the peg limit: :math:`I_1 + ml^2`, :math:`I_3`, :math:`Mgl = -mgl`, :math:`l = \alpha R`."""
    l = top.alpha * top.R
    return LagrangeTop(I1=top.I1 + top.m * l**2, I3=top.I3, Mgl=-top.m * top.g * l)


def peg_integrals(top: TippeTop, D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""Map (D, λ, E) to the Lagrange top's (L3, Lz, E_LT) of the peg limit.

    With :math:`l = \alpha R`, :math:`\gamma_{LT} = (I_1 + ml^2)/I_3`:
    :math:`L_3 = D/\sqrt{\gamma_{LT}}`,
    :math:`L_z = \frac{I_1+ml^2}{I_1}\,\frac{R\lambda + l L_3}{R}`, :math:`E_{LT} = E - mgR`.
    (:math:`R\lambda = -L\cdot a \to -lL_3`: Jellett's integral degenerates
    into the spin, and :math:`L_z` is its first-order correction; derived in
    the book's chapter 5.)
    """
    D, lam, E = (np.asarray(x, dtype=float) for x in (D, lam, E))
    l = top.alpha * top.R
    I1_lt = top.I1 + top.m * l**2
    L3 = D / np.sqrt(I1_lt / top.I3)
    Lz = I1_lt / top.I1 * (top.R * lam + l * L3) / top.R
    return L3, Lz, E - top.mgR


def convergence_order(h: ArrayLike, err: ArrayLike) -> float:
    r"""Observed order p of err ≈ C h^p: the least-squares slope of log err against log h."""
    h = np.asarray(h, dtype=float)
    err = np.asarray(err, dtype=float)
    if h.shape != err.shape or h.ndim != 1 or h.size < 2:
        raise ValueError("h and err must be 1-D arrays of the same length >= 2")
    if np.any(h <= 0) or np.any(err <= 0):
        raise ValueError("h and err must be positive")
    return float(np.polyfit(np.log(h), np.log(err), 1)[0])


def limit_errors(top: TippeTop, y0: ArrayLike, t: ArrayLike, eps: ArrayLike,
                 kind: str = "small-sphere") -> tuple[NDArray, NDArray]:
    r"""Largest deviation of the rolling top from its Lagrange limit, for a sequence of ε.

    For each ε the scaled rolling top (:func:`shrunk_top` or :func:`peg_top`) is
    simulated from the Euler state ``y0`` over the times ``t`` and compared with
    the exact solution of the limiting Lagrange top: the error is the largest
    of :math:`|\Delta\theta|`, :math:`|\Delta\varphi|`, :math:`|\Delta\psi|` [rad].

    Returns
    -------
    h : ndarray
        β of each scaled top (small-sphere limit) or its R [m] (peg limit).
    err : ndarray
        The errors [rad].
    """
    if kind == "small-sphere":
        scale, counterpart, h_of = shrunk_top, lagrange_counterpart(top), (lambda tt: tt.beta)
    elif kind == "peg":
        scale, counterpart, h_of = peg_top, peg_counterpart(top), (lambda tt: tt.R)
    else:
        raise ValueError(f"kind must be 'small-sphere' or 'peg', got {kind!r}")
    exact = counterpart.exact_motion(np.asarray(y0, float), np.asarray(t, float))
    h, err = [], []
    for e in np.atleast_1d(eps):
        scaled = scale(top, e)
        traj = simulate(scaled, y0, t)
        h.append(h_of(scaled))
        err.append(max(np.abs(traj.theta - exact.theta).max(), np.abs(traj.phi - exact.phi).max(),
                       np.abs(traj.psi - exact.psi).max()))
    return np.array(h), np.array(err)
