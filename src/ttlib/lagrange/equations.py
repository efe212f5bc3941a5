r"""The equations of motion of the Lagrange top (Euler angles and the regular vector form) and
their numerical integration."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics import as_initial_state, as_state, orientation_state, require_off_pole
from ..simulation import ATOL, check_times, RTOL, sample_path, solve
from .trajectory import LagrangeTrajectory
from .integrals import vector_integrals

if TYPE_CHECKING:  # pragma: no cover
    from .top import LagrangeTop

__all__ = ["euler_rhs", "vector_rhs", "simulate"]


def euler_rhs(top: "LagrangeTop", t: float, y: ArrayLike) -> NDArray:
    r"""Right-hand side of the Euler–Lagrange equations in Euler angles.

    With :math:`s = \sin\theta`, :math:`c = \cos\theta`:

    .. math::

       \ddot\theta &= \dot\varphi^2 sc - \frac{I_3}{I_1}\omega_3\dot\varphi s + \frac{Mgl}{I_1}s,\qquad
       \ddot\varphi = \frac{\dot\theta\,(I_3\omega_3 - 2I_1\dot\varphi c)}{I_1 s},\\
       \dot\omega_3 &= 0,\qquad \dot\psi = \omega_3 - \dot\varphi c.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
    t : float
        Time [s] (unused: the system is autonomous).
    y : array_like, shape (6,) or (6, k)
        ``(theta, phi, psi, theta_dot, phi_dot, omega3)``.

    Returns
    -------
    ndarray, shape like ``y``
        ``(theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot, omega3_dot)``.

    Raises
    ------
    ValueError
        At :math:`\theta = 0` or :math:`\pi` (``|sin theta| < 1e-12``), where
        the coordinate equations are singular; use :meth:`vector_rhs` there.
    """
    th, _, _, thd, phd, w3 = as_state(y, 6)
    require_off_pole(th)
    s, c = np.sin(th), np.cos(th)
    I1, I3 = top.I1, top.I3
    thdd = s * (phd**2 * c - I3 / I1 * w3 * phd + top.Mgl / I1)
    phdd = thd * (I3 * w3 - 2.0 * I1 * phd * c) / (I1 * s)
    return np.stack([thd, phd, w3 - phd * c, thdd, phdd, np.zeros_like(w3)])


def vector_rhs(top: "LagrangeTop", t: float, y: ArrayLike) -> NDArray:
    r"""Right-hand side of the vector equations, regular at the poles.

    .. math::

       \dot\omega = \frac{Mgl\,\hat z\times\hat 3 - (I_3-I_1)(\omega\cdot\hat 3)\,\omega\times\hat 3}{I_1},
       \qquad \dot{\hat 3} = \omega\times\hat 3,

    which is :math:`\frac{d}{dt}(\mathbb I\omega) = Mgl\,\hat z\times\hat 3`
    (gravity's torque about the pivot) with :math:`\omega\cdot\hat 3` constant.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
    t : float
        Time [s] (unused).
    y : array_like, shape (6,) or (6, k)
        ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)`` [rad/s, -].

    Returns
    -------
    ndarray, shape like ``y``
        ``(d omega/dt, d e3/dt)`` [rad/s², 1/s].
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    e3dot = np.cross(omega, e3, axis=0)
    w3 = np.sum(omega * e3, axis=0)
    z_x_e3 = np.stack([-e3[1], e3[0], np.zeros_like(e3[2])])
    omega_dot = (top.Mgl * z_x_e3 - (top.I3 - top.I1) * w3 * e3dot) / top.I1
    return np.concatenate([omega_dot, e3dot])


def _kernel(top: "LagrangeTop"):
    """Scalar right-hand side of (omega, e3, b1) for the integrator (plain floats, fast)."""
    I1, dI, Mgl = top.I1, top.I3 - top.I1, top.Mgl

    def f(_t, x):
        w1, w2, w3, n1, n2, n3, b1, b2, b3 = x
        d1, d2, d3 = w2 * n3 - w3 * n2, w3 * n1 - w1 * n3, w1 * n2 - w2 * n1
        k = dI * (w1 * n1 + w2 * n2 + w3 * n3)
        return [(-Mgl * n2 - k * d1) / I1, (Mgl * n1 - k * d2) / I1, -k * d3 / I1,
                d1, d2, d3,
                w2 * b3 - w3 * b2, w3 * b1 - w1 * b3, w1 * b2 - w2 * b1]

    return f


def simulate(top: "LagrangeTop", y0: ArrayLike, t_eval: ArrayLike, *, rtol: float = RTOL, atol: float = ATOL,
             max_step: float = np.inf) -> LagrangeTrajectory:
    r"""Integrate the vector equations (DOP853) from an Euler state.

    Integrates :meth:`vector_rhs` together with a body axis :math:`b_1`,
    :math:`\dot b_1 = \omega\times b_1`, and reads the Euler angles off
    :math:`(\hat 3, b_1)` with :func:`ttlib.kinematics.euler_along_path`;
    the integration is regular at the poles.  φ and ψ are unwrapped and
    shifted by multiples of 2π so that they start at ``y0``'s values.

    Parameters
    ----------
    top : LagrangeTop
        The top's parameters (``self`` when called as a method of :class:`~ttlib.lagrange.LagrangeTop`).
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        at ``t_eval[0]`` [rad, rad/s]; may lie at a pole.
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    rtol, atol : float, optional
        Tolerances of DOP853 (default 1e-13 each).
    max_step : float, optional
        Largest step of the solver [s].

    Returns
    -------
    LagrangeTrajectory
        The integrals are computed with :meth:`vector_integrals`.

    Raises
    ------
    ValueError
        For a malformed state or time array, or bad tolerances.
    RuntimeError
        If the solver fails.
    """
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    sol, t_out, fine = solve(_kernel(top), orientation_state(y0), t, rtol, atol, max_step)
    x, ang = sample_path(sol, t_out, fine)
    for name, i in (("phi", 1), ("psi", 2)):
        ang[name] = ang[name] + 2.0 * np.pi * np.round((y0[i] - ang[name][0]) / (2.0 * np.pi))
    x = x[:6]
    e3 = x[3:] / np.linalg.norm(x[3:], axis=0)
    L3, Lz, E = vector_integrals(top, x)
    return LagrangeTrajectory(t=t_out, **ang, e3=e3.T.copy(), L3=L3, Lz=Lz, E=E,
                              omega=x[:3].T.copy(), solver_message=str(sol.message),
                              nfev=int(sol.nfev))
