r"""Frames and conversions between the Euler-angle and the vector state.

Euler angles are z–y–z: the body orientation is
:math:`Q = R_z(\varphi)\,R_y(\theta)\,R_z(\psi)`, so that

.. math::

   \hat 3 &= (\sin\theta\cos\varphi,\ \sin\theta\sin\varphi,\ \cos\theta),\\
   \hat 1 &= \partial_\theta \hat 3 = (\cos\theta\cos\varphi,\ \cos\theta\sin\varphi,\ -\sin\theta),\\
   \hat 2 &= \hat 3\times\hat 1 = (-\sin\varphi,\ \cos\varphi,\ 0),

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

#: sin(theta) below which the Euler angles are treated as singular [-].
POLE_TOLERANCE = 1e-12


def as_state(y: ArrayLike, n: int, name: str = "y") -> NDArray:
    """Validate a state array: finite floats with ``n`` components along the first axis.

    Parameters
    ----------
    y : array_like, shape (n, ...)
        A state or a batch of states, components along the first axis
        (units those of the state: rad, rad/s for an Euler state; rad/s and
        dimensionless for a vector state).
    n : int
        Required length of the first axis (6 for both state layouts).
    name : str, optional
        Name of the argument, used in the error messages.

    Returns
    -------
    ndarray, shape (n, ...)
        ``y`` as a float array (not copied when it already is one).

    Raises
    ------
    ValueError
        If ``y`` is a scalar or its first axis does not have length ``n``, or
        if any entry is not finite.

    See Also
    --------
    as_initial_state : The same for a single Euler state.

    Examples
    --------
    >>> as_state([0.1, 0.0, 0.0, 0.0, 2.0, 50.0], 6).shape
    (6,)
    >>> as_state([[1.0], [2.0]], 6)
    Traceback (most recent call last):
    ...
    ValueError: y must have 6 components along its first axis, got shape (2, 1)
    """
    arr = np.asarray(y, dtype=float)
    if arr.ndim == 0 or arr.shape[0] != n:
        raise ValueError(f"{name} must have {n} components along its first axis, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr!r}")
    return arr


def as_initial_state(y0: ArrayLike) -> NDArray:
    """Validate a single initial Euler state: a finite float array of shape (6,).

    Parameters
    ----------
    y0 : array_like, shape (6,)
        ``(theta, phi, psi, theta_dot, phi_dot, omega3)`` [rad, rad, rad,
        rad/s, rad/s, rad/s].

    Returns
    -------
    ndarray, shape (6,)
        ``y0`` as a float array.

    Raises
    ------
    ValueError
        If ``y0`` does not have 6 components along its first axis, has
        non-finite entries, or is a batch (not one-dimensional).

    See Also
    --------
    as_state : The check for batches of states.

    Examples
    --------
    >>> as_initial_state((0.1, 0, 0, 0, 2, 50)).dtype
    dtype('float64')
    >>> as_initial_state([[0.1] * 2] * 6)
    Traceback (most recent call last):
    ...
    ValueError: y0 must be a single state of shape (6,), got shape (6, 2)
    """
    y0 = as_state(y0, 6, "y0")
    if y0.ndim != 1:
        raise ValueError(f"y0 must be a single state of shape (6,), got shape {y0.shape}")
    return y0


def orientation_state(y0: ArrayLike) -> NDArray:
    r"""The vector state and the body axis :math:`b_1` of an Euler state, stacked.

    The initial values of the integrators of :mod:`ttlib.simulation` and
    :mod:`ttlib.sliding`: :math:`(\omega, \hat 3)` from :func:`euler_to_vector`
    and :math:`b_1` from :func:`body_axis_1`, which completes the orientation.

    Parameters
    ----------
    y0 : array_like, shape (6,)
        Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].

    Returns
    -------
    ndarray, shape (9,)
        ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z, b1_x, b1_y, b1_z)``:
        angular velocity [rad/s] and two orthonormal body-fixed unit vectors
        [-], inertial components.

    Raises
    ------
    ValueError
        If ``y0`` does not have 6 components or is not finite (from
        :func:`euler_to_vector`).

    Examples
    --------
    >>> import numpy as np
    >>> x = orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0])
    >>> e3, b1 = x[3:6], x[6:9]
    >>> bool(np.isclose(e3 @ e3, 1.0) and np.isclose(b1 @ b1, 1.0) and abs(e3 @ b1) < 1e-15)
    True
    """
    y0 = np.asarray(y0, float)
    return np.concatenate([euler_to_vector(y0), body_axis_1(y0[0], y0[1], y0[2])])


def require_off_pole(theta: NDArray) -> None:
    r"""Refuse inclinations at a pole, where the Euler-angle equations are singular.

    Parameters
    ----------
    theta : ndarray
        Inclination(s) of the symmetry axis [rad], any shape.

    Raises
    ------
    ValueError
        If :math:`|\sin\theta| <` :data:`POLE_TOLERANCE` (``1e-12``) for some
        entry, i.e. θ = 0 or π to rounding; the vector form
        (:func:`ttlib.equations.vector_rhs`) is regular there.

    Examples
    --------
    >>> import numpy as np
    >>> require_off_pole(np.array([0.5, 2.0]))      # nothing happens
    >>> require_off_pole(np.array([0.5, np.pi]))
    Traceback (most recent call last):
    ...
    ValueError: the coordinate equations are singular at theta = 0 and theta = pi; integrate the vector form (vector_rhs) there
    """
    if np.any(np.abs(np.sin(theta)) < POLE_TOLERANCE):
        raise ValueError("the coordinate equations are singular at theta = 0 and theta = pi; "
                         "integrate the vector form (vector_rhs) there")


def moving_frame(theta: ArrayLike, phi: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
    r"""The paper's moving frame :math:`(\hat 1, \hat 2, \hat 3)` in inertial components.

    .. math::

       \hat 1 &= (\cos\theta\cos\varphi, \cos\theta\sin\varphi, -\sin\theta),\\
       \hat 2 &= (-\sin\varphi, \cos\varphi, 0),\\
       \hat 3 &= (\sin\theta\cos\varphi, \sin\theta\sin\varphi, \cos\theta).

    Regular everywhere (at the poles :math:`\hat 1, \hat 2` depend on φ).

    Parameters
    ----------
    theta, phi : array_like
        Inclination and azimuth of the symmetry axis [rad], broadcast together
        to a shape ``S``.

    Returns
    -------
    e1 : ndarray, shape (3, \*S)
        :math:`\hat 1` [-], components along the first axis.
    e2 : ndarray, shape (3, \*S)
        :math:`\hat 2` [-], horizontal.
    e3 : ndarray, shape (3, \*S)
        :math:`\hat 3` [-], the symmetry axis.

    See Also
    --------
    body_axis_1 : The body-fixed axis :math:`b_1` in this frame.

    Examples
    --------
    >>> import numpy as np
    >>> e1, e2, e3 = moving_frame(0.4, 1.3)
    >>> Q = np.stack([e1, e2, e3])
    >>> bool(np.allclose(Q @ Q.T, np.eye(3)) and np.allclose(np.cross(e3, e1), e2))
    True
    >>> moving_frame([0.1, 0.2, 0.3], 0.0)[2].shape
    (3, 3)
    """
    th, ph = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    st, ct, sp_, cp = np.sin(th), np.cos(th), np.sin(ph), np.cos(ph)
    e1 = np.stack([ct * cp, ct * sp_, -st])
    e2 = np.stack([-sp_, cp, np.zeros_like(th)])
    e3 = np.stack([st * cp, st * sp_, ct])
    return e1, e2, e3


def body_axis_1(theta: ArrayLike, phi: ArrayLike, psi: ArrayLike) -> NDArray:
    r"""The body-fixed unit vector :math:`b_1 = Q\hat x` in inertial components.

    .. math:: b_1 = \cos\psi\,\hat 1 + \sin\psi\,\hat 2,

    with :math:`Q = R_z(\varphi)R_y(\theta)R_z(\psi)` and the moving frame of
    :func:`moving_frame`.

    Parameters
    ----------
    theta, phi, psi : array_like
        The z–y–z Euler angles [rad], broadcast together to a shape ``S``.

    Returns
    -------
    ndarray, shape (3, \*S)
        :math:`b_1` [-], a unit vector orthogonal to :math:`\hat 3`.

    See Also
    --------
    angles_from_axes : The inverse map :math:`(\hat 3, b_1) \mapsto (\theta, \varphi, \psi)`.

    Examples
    --------
    >>> import numpy as np
    >>> b1 = body_axis_1(0.8, -0.4, 2.1)
    >>> [round(float(x), 12) for x in angles_from_axes(moving_frame(0.8, -0.4)[2], b1)]
    [0.8, -0.4, 2.1]
    """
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
        Euler state(s) ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad, rad, rad/s, rad/s, rad/s]; ψ does not enter.

    Returns
    -------
    ndarray, shape (6, ...)
        ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``: angular velocity
        [rad/s] and symmetry axis [-], inertial components.

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries.

    See Also
    --------
    vector_to_euler : The inverse (off the poles).

    Examples
    --------
    A vertical spin at θ = 0 is a rotation about :math:`\hat z`:

    >>> euler_to_vector([0.0, 0.0, 0.0, 0.0, 0.0, 50.0]).tolist()
    [0.0, 0.0, 50.0, 0.0, 0.0, 1.0]

    and the round trip is the identity away from the poles:

    >>> import numpy as np
    >>> y = np.array([0.7, 0.3, 1.1, 0.5, 2.0, 40.0])
    >>> bool(np.allclose(vector_to_euler(euler_to_vector(y), psi=1.1), y))
    True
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
        Vector state(s) ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``
        [rad/s, -]; ``e3`` need not be exactly normalised (it is normalised).
    psi : array_like, optional
        Spin angle to put into the result [rad], broadcast to the batch
        shape; default 0.

    Returns
    -------
    ndarray, shape (6, ...)
        Euler state(s) ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad, rad, rad/s, rad/s, rad/s], θ in [0, π], φ in (−π, π].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries; if ``e3`` is the zero vector; at the poles
        (:math:`\sin\theta <` ``1e-12``), where φ and φ̇ are undefined.

    See Also
    --------
    euler_to_vector : The inverse.
    euler_along_path : Angles along a path, also through the poles.

    Examples
    --------
    >>> y = vector_to_euler([0.0, 1.0, 10.0, 0.6, 0.0, 0.8])
    >>> [round(float(x), 6) for x in y]
    [0.643501, 0.0, 0.0, 1.0, 10.0, 8.0]
    >>> vector_to_euler([0.0, 0.0, 5.0, 0.0, 0.0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: the Euler angles are singular at theta = 0 and theta = pi (sin(theta) < 1e-12): phi and phi_dot are undefined there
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
    r"""The z–y–z Euler angles from the symmetry axis and the body axis :math:`b_1`.

    With :math:`Q = [b_1, \hat 3\times b_1, \hat 3]`: :math:`\theta =
    \operatorname{atan2}(\sqrt{Q_{13}^2+Q_{23}^2}, Q_{33})`, :math:`\varphi =
    \operatorname{atan2}(Q_{23}, Q_{13})`, :math:`\psi = \operatorname{atan2}(Q_{32}, -Q_{31})`.
    φ and ψ are returned in (−π, π]; at the poles only φ ± ψ is defined.

    Parameters
    ----------
    e3, b1 : array_like, shape (3, ...)
        The symmetry axis :math:`\hat 3` and the body axis :math:`b_1`
        (orthonormal unit vectors [-]), inertial components along the first
        axis.

    Returns
    -------
    theta : ndarray, shape (...)
        Inclination θ in [0, π] [rad].
    phi : ndarray, shape (...)
        Azimuth φ in (−π, π] [rad].
    psi : ndarray, shape (...)
        Spin angle ψ in (−π, π] [rad].

    See Also
    --------
    body_axis_1 : The inverse map.
    euler_along_path : The same along a path, unwrapped and through the poles.

    Examples
    --------
    >>> import numpy as np
    >>> th, ph, ps = angles_from_axes(np.array([0.0, 0.6, 0.8]), np.array([0.0, 0.8, -0.6]))
    >>> round(float(th), 6), round(float(ph), 6), round(float(ps), 6)
    (0.643501, 1.570796, 0.0)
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

    θ, φ, ψ from :func:`angles_from_axes`;
    :math:`\dot\theta = (\omega\times\hat 3)\cdot\hat 1`,
    :math:`\dot\varphi = (\omega\times\hat 3)\cdot\hat 2/\sin\theta`,
    :math:`\omega_3 = \omega\cdot\hat 3`.  At a pole, where only φ ± ψ is
    defined, φ keeps its last defined value and ψ carries the rest.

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
        the whole vertical spin is carried by ψ̇ = ω3.  Units rad and rad/s.

    See Also
    --------
    vector_to_euler : The conversion of single states (off the poles).

    Examples
    --------
    A vertical spin at θ = 0, sampled at four times: the axis stays on the
    pole and the spin angle advances at ω3 = 2 rad/s.

    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.5, 4)
    >>> omega = np.tile([[0.0], [0.0], [2.0]], 4)
    >>> e3 = np.tile([[0.0], [0.0], [1.0]], 4)
    >>> b1 = np.stack([np.cos(2 * t), np.sin(2 * t), 0 * t])
    >>> path = euler_along_path(omega, e3, b1)
    >>> [round(float(x), 6) for x in path["psi"]]
    [0.0, 1.0, 2.0, 3.0]
    >>> path["phi_dot"].tolist(), path["omega3"].tolist()
    ([0.0, 0.0, 0.0, 0.0], [2.0, 2.0, 2.0, 2.0])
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
