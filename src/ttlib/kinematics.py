r"""Frames and conversions between the Euler-angle and the vector state.

Euler angles are z–y–z: the body orientation is
:math:`Q = R_z(\varphi)\,R_y(\theta)\,R_z(\psi)`, so that

.. math::

   \hat 3 = (\sin\theta\cos\varphi,\ \sin\theta\sin\varphi,\ \cos\theta),\quad
   \hat 1 = \partial_\theta \hat 3 = (\cos\theta\cos\varphi,\ \cos\theta\sin\varphi,\ -\sin\theta),\quad
   \hat 2 = \hat 3\times\hat 1 = (-\sin\varphi,\ \cos\varphi,\ 0),

which is the paper's moving frame: :math:`\hat 2` is horizontal,
:math:`\hat z = -\sin\theta\,\hat 1 + \cos\theta\,\hat 3` and
:math:`\dot{\hat 3} = \dot\theta\,\hat 1 + \dot\varphi\sin\theta\,\hat 2`.

States (components along the first axis, as in ``scipy.integrate``):

* Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)`` with
  :math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta` [rad, rad/s];
* vector state ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``: the angular
  velocity [rad/s] and the symmetry axis, in the inertial frame.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "moving_frame", "body_axis_1", "euler_to_vector", "vector_to_euler",
    "angles_from_axes", "euler_along_path", "as_state", "as_initial_state", "orientation_state",
    "require_off_pole", "POLE_TOLERANCE",
]

#: sin(theta) below which the Euler angles are treated as singular.
POLE_TOLERANCE = 1e-12


def as_state(y: ArrayLike, n: int, name: str = "y") -> NDArray:
    """Return ``y`` as a float array whose first axis has length ``n``, or raise ``ValueError``."""
    arr = np.asarray(y, dtype=float)
    if arr.ndim == 0 or arr.shape[0] != n:
        raise ValueError(f"{name} must have {n} components along its first axis, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr!r}")
    return arr


def as_initial_state(y0: ArrayLike) -> NDArray:
    """Validate a single initial Euler state: a finite array of shape (6,)."""
    y0 = as_state(y0, 6, "y0")
    if y0.ndim != 1:
        raise ValueError(f"y0 must be a single state of shape (6,), got shape {y0.shape}")
    return y0


def orientation_state(y0: ArrayLike) -> NDArray:
    r"""``(omega[3], e3[3], b1[3])`` of an Euler state: the vector state and the body axis :math:`b_1`."""
    y0 = np.asarray(y0, float)
    return np.concatenate([euler_to_vector(y0), body_axis_1(y0[0], y0[1], y0[2])])


def require_off_pole(theta: NDArray) -> None:
    """Raise ``ValueError`` where ``|sin theta| < POLE_TOLERANCE``: the coordinate equations are singular there."""
    if np.any(np.abs(np.sin(theta)) < POLE_TOLERANCE):
        raise ValueError("the coordinate equations are singular at theta = 0 and theta = pi; "
                         "integrate the vector form (vector_rhs) there")


def moving_frame(theta: ArrayLike, phi: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""The paper's moving frame :math:`(\hat 1, \hat 2, \hat 3)` in inertial components.

    Parameters
    ----------
    theta, phi : array_like
        Inclination and azimuth of the symmetry axis [rad], broadcast together.

    Returns
    -------
    e1, e2, e3 : ndarray, shape (3, ...)
    """
    th, ph = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    st, ct, sp_, cp = np.sin(th), np.cos(th), np.sin(ph), np.cos(ph)
    e1 = np.stack([ct * cp, ct * sp_, -st])
    e2 = np.stack([-sp_, cp, np.zeros_like(th)])
    e3 = np.stack([st * cp, st * sp_, ct])
    return e1, e2, e3


def body_axis_1(theta: ArrayLike, phi: ArrayLike, psi: ArrayLike) -> NDArray:
    r"""The body-fixed unit vector :math:`b_1 = Q\hat x = \cos\psi\,\hat 1 + \sin\psi\,\hat 2`, shape (3, ...)."""
    e1, e2, _ = moving_frame(theta, phi)
    psi = np.asarray(psi, float)
    return np.cos(psi) * e1 + np.sin(psi) * e2


def euler_to_vector(y: ArrayLike) -> NDArray:
    r"""Convert an Euler state to a vector state.

    :math:`\omega = -\dot\varphi\sin\theta\,\hat 1 + \dot\theta\,\hat 2 + \omega_3\hat 3`.
    Regular everywhere, the poles included.

    Parameters
    ----------
    y : array_like, shape (6, ...)
        ``(theta, phi, psi, theta_dot, phi_dot, omega3)``.

    Returns
    -------
    ndarray, shape (6, ...)
        ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``.
    """
    th, ph, _, thd, phd, w3 = as_state(y, 6)
    e1, e2, e3 = moving_frame(th, ph)
    omega = -phd * np.sin(th) * e1 + thd * e2 + w3 * e3
    return np.concatenate([omega, e3])


def vector_to_euler(y: ArrayLike, psi: ArrayLike = 0.0) -> NDArray:
    r"""Convert a vector state to an Euler state.

    :math:`\theta = \arccos e_{3z}`, :math:`\varphi = \operatorname{atan2}(e_{3y}, e_{3x})`,
    :math:`\dot\theta = (\omega\times\hat 3)\cdot\hat 1`,
    :math:`\dot\varphi = (\omega\times\hat 3)\cdot\hat 2/\sin\theta`,
    :math:`\omega_3 = \omega\cdot\hat 3`.  The vector state does not contain the
    spin angle, which is taken from ``psi``.

    Parameters
    ----------
    y : array_like, shape (6, ...)
        Vector state; ``e3`` need not be exactly normalised (it is normalised).
    psi : array_like, optional
        Spin angle to put into the result [rad].

    Raises
    ------
    ValueError
        At the poles (``sin theta < 1e-12``), where φ and φ̇ are undefined.
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    norm = np.linalg.norm(e3, axis=0)
    if np.any(norm == 0.0):
        raise ValueError("e3 must be a nonzero vector")
    e3 = e3 / norm
    rho = np.hypot(e3[0], e3[1])
    if np.any(rho < POLE_TOLERANCE):
        raise ValueError("the Euler angles are singular at theta = 0 and theta = pi "
                         "(sin(theta) < 1e-12): phi and phi_dot are undefined there")
    th = np.arctan2(rho, e3[2])
    ph = np.arctan2(e3[1], e3[0])
    e1, e2, _ = moving_frame(th, ph)
    e3dot = np.cross(omega, e3, axis=0)
    thd = np.sum(e3dot * e1, axis=0)
    phd = np.sum(e3dot * e2, axis=0) / np.sin(th)
    w3 = np.sum(omega * e3, axis=0)
    psi = np.broadcast_to(np.asarray(psi, float), th.shape)
    return np.stack([th, ph, psi, thd, phd, w3])


def angles_from_axes(e3: ArrayLike, b1: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""z–y–z Euler angles from the symmetry axis and the body axis :math:`b_1`.

    With :math:`Q = [b_1, \hat 3\times b_1, \hat 3]`: :math:`\theta =
    \operatorname{atan2}(\sqrt{Q_{13}^2+Q_{23}^2}, Q_{33})`, :math:`\varphi =
    \operatorname{atan2}(Q_{23}, Q_{13})`, :math:`\psi = \operatorname{atan2}(Q_{32}, -Q_{31})`.
    φ and ψ are returned in (−π, π]; at the poles only φ ± ψ is defined.

    Parameters
    ----------
    e3, b1 : array_like, shape (3, ...)
    """
    e3 = np.asarray(e3, float)
    b1 = np.asarray(b1, float)
    b2 = np.cross(e3, b1, axis=0)
    theta = np.arctan2(np.hypot(e3[0], e3[1]), e3[2])
    phi = np.arctan2(e3[1], e3[0])
    psi = np.arctan2(b2[2], -b1[2])
    return theta, phi, psi


def euler_along_path(omega: ArrayLike, e3: ArrayLike, b1: ArrayLike) -> dict[str, NDArray]:
    r"""Euler angles and rates along a sampled path, with φ and ψ unwrapped.

    Parameters
    ----------
    omega, e3, b1 : array_like, shape (3, N)
        Angular velocity, symmetry axis and body axis :math:`b_1` at N
        increasing times, sampled densely enough that φ and ψ change by less
        than π between samples (true for the solver's own steps).

    Returns
    -------
    dict
        ``theta, phi, psi, theta_dot, phi_dot, omega3``, each shape (N,).
        φ and ψ are continuous (``numpy.unwrap``).  Where ``sin theta < 1e-12``
        (the axis exactly at a pole) φ̇ is undefined; it is set to 0 there and
        the whole vertical spin is carried by ψ̇ = ω3.
    """
    omega = np.asarray(omega, float)
    e3 = np.asarray(e3, float)
    e3 = e3 / np.linalg.norm(e3, axis=0)
    b1 = np.asarray(b1, float)
    theta, phi, psi = angles_from_axes(e3, b1)
    s = np.sin(theta)
    at_pole = s < POLE_TOLERANCE
    if np.any(at_pole):
        # phi is undefined at a pole: hold the last defined value (0 if none);
        # psi then follows from phi + psi (north) or phi - psi (south), which are defined there
        idx = np.where(at_pole, 0, np.arange(theta.size))
        np.maximum.accumulate(idx, out=idx)
        phi = np.where(at_pole, np.where(at_pole[idx], 0.0, phi[idx]), phi)
        b2 = np.cross(e3, b1, axis=0)
        sigma = np.arctan2(b1[1] - b2[0], b1[0] + b2[1])      # phi + psi
        delta = np.arctan2(b1[1] + b2[0], b1[0] - b2[1])      # phi - psi
        psi = np.where(at_pole, np.where(e3[2] > 0, sigma - phi, phi - delta), psi)
    e1, e2, _ = moving_frame(theta, phi)
    e3dot = np.cross(omega, e3, axis=0)
    phi_dot = np.where(at_pole, 0.0, np.sum(e3dot * e2, axis=0) / np.where(at_pole, 1.0, s))
    return {
        "theta": theta,
        "phi": np.unwrap(phi),
        "psi": np.unwrap(psi),
        "theta_dot": np.sum(e3dot * e1, axis=0),
        "phi_dot": phi_dot,
        "omega3": np.sum(omega * e3, axis=0),
    }
