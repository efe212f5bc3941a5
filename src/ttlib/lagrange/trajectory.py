r"""The record of a sampled motion of the Lagrange top (simulated or exact)."""
from __future__ import annotations

from dataclasses import dataclass, field

from numpy.typing import NDArray


__all__ = ["LagrangeTrajectory"]


@dataclass(frozen=True)
class LagrangeTrajectory:
    r"""A sampled motion of the Lagrange top (simulated or exact).

    All arrays have N rows, one per time of ``t``.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times [s].
    theta, phi, psi : ndarray, shape (N,)
        Euler angles [rad]; φ and ψ continuous (unwrapped).
    theta_dot, phi_dot, omega3 : ndarray, shape (N,)
        [rad/s], :math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.
    e3 : ndarray, shape (N, 3)
        Symmetry axis (unit vector), inertial components.
    L3, Lz, E : ndarray, shape (N,)
        The integrals [kg m²/s, kg m²/s, J] along the path.
    omega : ndarray, shape (N, 3)
        Angular velocity, inertial components [rad/s].
    solver_message : str
        The integrator's final message ("closed form" for :meth:`LagrangeTop.exact_motion`).
    nfev : int
        Right-hand-side evaluations of the integrator (0 for the closed form).
    """

    t: NDArray
    theta: NDArray
    phi: NDArray
    psi: NDArray
    theta_dot: NDArray
    phi_dot: NDArray
    omega3: NDArray
    e3: NDArray
    L3: NDArray
    Lz: NDArray
    E: NDArray
    omega: NDArray
    solver_message: str = field(default="", compare=False)
    nfev: int = field(default=0, compare=False)
