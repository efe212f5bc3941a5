r"""The equations of motion of the sliding top at one state, in vector form (numpy); private to the package.

:func:`_dynamics` evaluates the formulas of the docstring of :mod:`ttlib.sliding` at one state (or at
many at once, along the first axis); the
right-hand side :func:`ttlib.sliding.sliding_rhs` and the forces that :func:`ttlib.sliding.simulate_sliding`
records are computed with it.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .friction_laws import COULOMB_SMOOTHING, PATCH_RADIUS, contensou_factors

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

_Z = np.array([0.0, 0.0, 1.0])


def _dot(x: NDArray, y: NDArray) -> NDArray:
    """x·y over the first axis (one state, shape (3,), or many, shape (3, n))."""
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]


def _cross(x: NDArray, y: NDArray) -> NDArray:
    """x × y over the first axis."""
    return np.cross(x, y, axis=0)


def _inertia_inverse_apply(top: "TippeTop", e3: NDArray, x: NDArray) -> NDArray:
    r""":math:`\mathbb I^{-1}x = \frac{1}{I_1}[x - \frac{I_3-I_1}{I_3}(x\cdot\hat 3)\hat 3]`."""
    return (x - (top.I3 - top.I1) / top.I3 * _dot(x, e3) * e3) / top.I1


def _dynamics(top: "TippeTop", x: NDArray, mu: float, friction: str = "viscous",
              eps: float = COULOMB_SMOOTHING, patch_radius: float = PATCH_RADIUS):
    """The formulas at one state ``x`` of shape (13,), or at n states at once, shape (13, n)."""
    omega, e3, b1, vxy = x[:3], x[3:6], x[6:9], x[11:13]
    z = _Z.reshape((3,) + (1,) * (x.ndim - 1))
    a = top.R * (top.alpha * e3 - z)
    e3dot = _cross(omega, e3)
    v = np.stack([vxy[0], vxy[1], -top.R * top.alpha * e3dot[2]])
    vA = v + _cross(omega, a)
    tau = 0.0
    if friction == "coulomb":
        kappa = mu / np.sqrt(vA[0] ** 2 + vA[1] ** 2 + eps ** 2)
    elif friction == "coulomb-contensou":
        k, t = contensou_factors(vA[0] ** 2 + vA[1] ** 2, patch_radius * omega[2], eps)
        kappa, tau = mu * k, mu * patch_radius * t
    else:
        kappa = mu
    u = z - kappa * vA
    p = _inertia_inverse_apply(top, e3, _cross(a, u) + tau * z)
    q = (top.I3 - top.I1) * _dot(omega, e3) * _inertia_inverse_apply(top, e3, e3dot)
    Ra = top.R * top.alpha
    gn = (top.g + Ra * (_cross(q, e3)[2] - _cross(omega, e3dot)[2])) / (1.0 / top.m + Ra * _cross(p, e3)[2])
    omega_dot = gn * p - q
    F = gn * u
    return omega_dot, e3dot, _cross(omega, b1), v, vA, F, gn, gn * tau
