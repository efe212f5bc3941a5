r"""Equations of motion of the rolling tippe top.

Two formulations of the same dynamics:

* the **vector form** (the paper's Proposition 1), regular everywhere,

  .. math::

     \frac{d}{dt}(\mathbb I\omega) = a\times\bigl[m g\hat z - m\,\tfrac{d}{dt}(\omega\times a)\bigr],
     \qquad \dot{\hat 3} = \omega\times\hat 3,\qquad a = R(\alpha\hat 3 - \hat z);

  with :math:`\mathbb I = I_1\mathbb 1 + (I_3-I_1)\hat 3\hat 3^{\mathsf T}` and
  :math:`\dot a = R\alpha\,\omega\times\hat 3` this is the linear system
  :math:`M\dot\omega = b` with
  :math:`M = \mathbb I + m(|a|^2\mathbb 1 - a a^{\mathsf T})` (positive definite) and
  :math:`b = m g\,a\times\hat z - m\,a\times(\omega\times\dot a) - (I_3-I_1)(\omega\cdot\hat 3)\,\omega\times\hat 3`;

* the **coordinate form** (the paper's coordinate equations of Section 3, ``eq:theequations`` in its LaTeX source), singular at
  :math:`\theta = 0, \pi` because of the Euler angles.  The formulas below were
  derived from the vector form in :func:`ttlib.symbolic.euler_accelerations`;
  they agree with the paper's printed ones (checked symbolically in the tests).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .kinematics import as_state, require_off_pole

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["vector_rhs", "vector_accelerations", "contact_force", "euler_rhs", "rolling_kernel"]

_ZHAT = np.array([0.0, 0.0, 1.0])


def _contact_vector(top: "TippeTop", e3: NDArray) -> NDArray:
    z = _ZHAT.reshape((3,) + (1,) * (e3.ndim - 1))
    return top.R * (top.alpha * e3 - z)


def vector_accelerations(top: "TippeTop", y: ArrayLike) -> tuple[NDArray, NDArray]:
    r"""Angular acceleration and :math:`\dot{\hat 3}` from the vector equations.

    Solves :math:`M\dot\omega = b` (module docstring) with
    :math:`M = \mathbb I + m(|a|^2\mathbb 1 - a a^{\mathsf T})`,
    :math:`b = m g\,a\times\hat z - m\,a\times(\omega\times\dot a)
    - (I_3-I_1)(\omega\cdot\hat 3)\,\omega\times\hat 3`, and
    :math:`\dot{\hat 3} = \omega\times\hat 3`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y : array_like, shape (6,) or (6, k)
        Vector state(s) ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)``
        [rad/s, -]; ``e3`` a unit vector.

    Returns
    -------
    omega_dot : ndarray, shape (3,) or (3, k)
        :math:`\dot\omega` [rad/s²].
    e3_dot : ndarray, shape (3,) or (3, k)
        :math:`\dot{\hat 3}` [1/s].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries.

    See Also
    --------
    vector_rhs : The same, concatenated as an ODE right-hand side.

    Examples
    --------
    A vertical spin is an equilibrium, and a batch gives the column-wise
    results:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP
    >>> w_dot, e3_dot = vector_accelerations(DEFAULT_TOP, [0, 0, 100.0, 0, 0, 1])
    >>> bool(np.all(w_dot == 0) and np.all(e3_dot == 0))
    True
    >>> Y = np.array([[0.3, 0.0], [-1.0, 2.0], [20.0, 50.0], [0.6, 0.0], [0.0, 0.28], [0.8, -0.96]])
    >>> batch = vector_accelerations(DEFAULT_TOP, Y)[0]
    >>> bool(np.allclose(batch[:, 1], vector_accelerations(DEFAULT_TOP, Y[:, 1])[0]))
    True
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    a = _contact_vector(top, e3)
    e3dot = np.cross(omega, e3, axis=0)
    adot = top.R * top.alpha * e3dot
    w3 = np.sum(omega * e3, axis=0)
    z = _ZHAT.reshape((3,) + (1,) * (e3.ndim - 1))
    b = (top.m * top.g * np.cross(a, np.broadcast_to(z, a.shape), axis=0)
         - top.m * np.cross(a, np.cross(omega, adot, axis=0), axis=0)
         - (top.I3 - top.I1) * w3 * e3dot)
    # M = I1*1 + (I3 - I1) e3 e3^T + m (|a|^2 1 - a a^T), batched over trailing axes
    a_t = np.moveaxis(a, 0, -1)
    e3_t = np.moveaxis(e3, 0, -1)
    eye = np.eye(3)
    M = ((top.I1 + top.m * np.sum(a_t * a_t, axis=-1))[..., None, None] * eye
         + (top.I3 - top.I1) * e3_t[..., :, None] * e3_t[..., None, :]
         - top.m * a_t[..., :, None] * a_t[..., None, :])
    omega_dot = np.linalg.solve(M, np.moveaxis(b, 0, -1)[..., None])[..., 0]
    return np.moveaxis(omega_dot, -1, 0), e3dot


def vector_rhs(top: "TippeTop", t: float, y: ArrayLike) -> NDArray:
    r"""Right-hand side of the vector equations of the rolling top (Proposition 1).

    Regular for every orientation, :math:`\theta = 0, \pi` included.

    .. math::

       \dot\omega = M^{-1}b,\qquad \dot{\hat 3} = \omega\times\hat 3

    (see :func:`vector_accelerations` and the module docstring).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    t : float
        Time [s] (unused: the system is autonomous).
    y : array_like, shape (6,) or (6, k)
        ``(omega_x, omega_y, omega_z, e3_x, e3_y, e3_z)`` [rad/s, -].

    Returns
    -------
    ndarray, shape like ``y``
        ``(d omega/dt, d e3/dt)`` [rad/s², 1/s].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries.

    See Also
    --------
    euler_rhs : The coordinate form of the same equations.
    ttlib.simulation.simulate : Integrates these equations.

    Examples
    --------
    Away from the poles it agrees with the coordinate form: the rates of
    θ, φ, ω3 follow from :math:`\dot\omega, \dot{\hat 3}`.

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP
    >>> from ttlib.kinematics import euler_to_vector
    >>> y = np.array([0.7, 0.0, 0.0, 1.5, 3.0, 60.0])
    >>> dx = vector_rhs(DEFAULT_TOP, 0.0, euler_to_vector(y))
    >>> omega, e3 = euler_to_vector(y)[:3], euler_to_vector(y)[3:]
    >>> omega3_dot = dx[:3] @ e3 + omega @ dx[3:]
    >>> bool(np.isclose(omega3_dot, euler_rhs(DEFAULT_TOP, 0.0, y)[5]))
    True
    """
    omega_dot, e3dot = vector_accelerations(top, y)
    return np.concatenate([omega_dot, e3dot])


def contact_force(top: "TippeTop", y: ArrayLike) -> NDArray:
    r"""Total contact force that keeps the top rolling.

    :math:`F = m g\hat z - m\,\frac{d}{dt}(\omega\times a)
    = m g\hat z - m(\dot\omega\times a + \omega\times\dot a)` (Proposition 1),
    acting at the contact point.  Its vertical component is the normal force,
    its horizontal part the friction that rolling requires.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y : array_like, shape (6,) or (6, k)
        Vector state(s) ``(omega, e3)`` [rad/s, -].

    Returns
    -------
    ndarray, shape (3,) or (3, k)
        :math:`F` in inertial components [N].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries.

    See Also
    --------
    ttlib.friction.friction_need : The force along whole motions.

    Examples
    --------
    On a vertical spin the plane carries the weight and nothing else:

    >>> from ttlib.top import DEFAULT_TOP
    >>> F = contact_force(DEFAULT_TOP, [0.0, 0.0, 100.0, 0.0, 0.0, 1.0])
    >>> [round(float(f), 9) for f in F], round(DEFAULT_TOP.m * DEFAULT_TOP.g, 9)
    ([0.0, 0.0, 0.1962], 0.1962)
    """
    arr = as_state(y, 6)
    omega, e3 = arr[:3], arr[3:]
    omega_dot, e3dot = vector_accelerations(top, arr)
    a = _contact_vector(top, e3)
    adot = top.R * top.alpha * e3dot
    z = _ZHAT.reshape((3,) + (1,) * (e3.ndim - 1))
    return top.m * top.g * z - top.m * (np.cross(omega_dot, a, axis=0) + np.cross(omega, adot, axis=0))


def euler_rhs(top: "TippeTop", t: float, y: ArrayLike) -> NDArray:
    r"""Right-hand side of the coordinate (Euler-angle) equations of the rolling top.

    With :math:`s=\sin\theta`, :math:`c=\cos\theta`, :math:`A=\alpha-c`,
    :math:`\Delta = I_1I_3 + mR^2I_1s^2 + mR^2I_3A^2`:

    .. math::

       \ddot\theta &= \frac{s}{I_1 + mR^2(A^2 + s^2)}\,\bigl[\dot\varphi^2(I_1c - mR^2A(1-\alpha c))\\
           &\qquad + \omega_3\dot\varphi(mR^2(\alpha c-1) - I_3) - mR^2\alpha\dot\theta^2 - m g R\alpha\bigr],\\
       \ddot\varphi &= \frac{\omega_3\dot\theta}{s}\,\frac{I_3^2 + mR^2I_3(1-\alpha c)}{\Delta}
           - \frac{2\dot\varphi\dot\theta c}{s},\\
       \dot\omega_3 &= -\omega_3\dot\theta s\,\frac{mR^2(I_3A + I_1c)}{\Delta},

    and :math:`\dot\psi = \omega_3 - \dot\varphi c`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    t : float
        Time [s] (unused: the system is autonomous).
    y : array_like, shape (6,) or (6, k)
        Euler state(s) ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad, rad, rad/s, rad/s, rad/s].

    Returns
    -------
    ndarray, shape like ``y``
        ``(theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot, omega3_dot)``
        [rad/s, rad/s, rad/s, rad/s², rad/s², rad/s²].

    Raises
    ------
    ValueError
        If ``y`` does not have 6 components along its first axis or has
        non-finite entries; at :math:`\theta = 0` or :math:`\pi`
        (``|sin theta| < 1e-12``), where the coordinate equations are
        singular; use :func:`vector_rhs` there.

    See Also
    --------
    vector_rhs : The regular vector form.
    ttlib.symbolic.euler_accelerations : The symbolic derivation of these formulas.

    Examples
    --------
    Without spin or nutation the top falls like a pendulum:
    :math:`\ddot\theta = -mgR\alpha\sin\theta/(I_1 + mR^2(A^2+\sin^2\theta))`.

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> th = 0.5
    >>> thdd = euler_rhs(top, 0.0, [th, 0, 0, 0, 0, 0])[3]
    >>> A = top.alpha - np.cos(th)
    >>> closed = -top.mgR * top.alpha * np.sin(th) / (top.I1 + top.m * top.R**2 * (A**2 + np.sin(th)**2))
    >>> bool(np.isclose(thdd, closed, rtol=1e-14))
    True
    """
    th, _, _, thd, phd, w3 = as_state(y, 6)
    require_off_pole(th)
    s, c = np.sin(th), np.cos(th)
    m, R, al, I1, I3 = top.m, top.R, top.alpha, top.I1, top.I3
    mR2 = m * R**2
    A = al - c
    delta = I1 * I3 + mR2 * I1 * s**2 + mR2 * I3 * A**2
    thdd = s * (phd**2 * (I1 * c - mR2 * A * (1 - al * c))
                + w3 * phd * (mR2 * (al * c - 1) - I3)
                - mR2 * al * thd**2 - m * top.g * R * al) / (I1 + mR2 * (A**2 + s**2))
    phdd = w3 * thd / s * (I3**2 + mR2 * I3 * (1 - al * c)) / delta - 2 * phd * thd * c / s
    w3d = -w3 * thd * s * mR2 * (I3 * A + I1 * c) / delta
    psid = w3 - phd * c
    return np.stack([thd, phd, psid, thdd, phdd, w3d])


def rolling_kernel(top: "TippeTop") -> Callable[[Sequence[float]], list[float]]:
    r"""A fast scalar right-hand side for the integrators.

    Returns a function ``f(x) -> list`` of plain floats, for the state
    ``x = (omega[3], e3[3], b1[3], ...)``, giving
    ``(omega_dot[3], e3_dot[3], b1_dot[3], v_x, v_y)`` with
    :math:`\dot b_1 = \omega\times b_1` and :math:`v = -\omega\times a`.  It
    solves the same linear system :math:`M\dot\omega = b` as
    :func:`vector_accelerations` (Cramer's rule instead of LAPACK) and is
    tested against it; it exists only because the solver calls it
    :math:`10^4`–:math:`10^6` times and numpy's per-call overhead dominates
    for 3-vectors.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (read once, when the kernel is made).

    Returns
    -------
    callable
        ``f(x)``: ``x`` a sequence of at least 9 floats ``(omega [rad/s],
        e3 [-], b1 [-], ...)`` (further entries, e.g. the position, are
        ignored); returns a list of 11 floats ``(omega_dot [rad/s²],
        e3_dot [1/s], b1_dot [1/s], v_x, v_y [m/s])``.  No validation.

    See Also
    --------
    vector_accelerations : The vectorised reference.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP
    >>> from ttlib.kinematics import orientation_state
    >>> x = orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0])
    >>> fast = np.array(rolling_kernel(DEFAULT_TOP)(x))
    >>> bool(np.allclose(fast[:6], vector_rhs(DEFAULT_TOP, 0.0, x[:6]), rtol=1e-12))
    True
    """
    m, R, al, I1, I3, grav = top.m, top.R, top.alpha, top.I1, top.I3, top.g
    dI = I3 - I1
    Ra = R * al

    def f(x):
        w1, w2, w3, n1, n2, n3, b1, b2, b3 = x[:9]
        a1, a2, a3 = Ra * n1, Ra * n2, Ra * n3 - R
        # e3_dot = omega x e3
        d1, d2, d3 = w2 * n3 - w3 * n2, w3 * n1 - w1 * n3, w1 * n2 - w2 * n1
        # adot = R alpha e3_dot; c = omega x adot
        c1, c2, c3 = Ra * (w2 * d3 - w3 * d2), Ra * (w3 * d1 - w1 * d3), Ra * (w1 * d2 - w2 * d1)
        wn = w1 * n1 + w2 * n2 + w3 * n3
        mg = m * grav
        # b = m g (a x z) - m a x c - dI (omega.e3) e3_dot
        r1 = mg * a2 - m * (a2 * c3 - a3 * c2) - dI * wn * d1
        r2 = -mg * a1 - m * (a3 * c1 - a1 * c3) - dI * wn * d2
        r3 = -m * (a1 * c2 - a2 * c1) - dI * wn * d3
        aa = a1 * a1 + a2 * a2 + a3 * a3
        k = I1 + m * aa
        M11 = k + dI * n1 * n1 - m * a1 * a1
        M22 = k + dI * n2 * n2 - m * a2 * a2
        M33 = k + dI * n3 * n3 - m * a3 * a3
        M12 = dI * n1 * n2 - m * a1 * a2
        M13 = dI * n1 * n3 - m * a1 * a3
        M23 = dI * n2 * n3 - m * a2 * a3
        C11 = M22 * M33 - M23 * M23
        C12 = M13 * M23 - M12 * M33
        C13 = M12 * M23 - M13 * M22
        C22 = M11 * M33 - M13 * M13
        C23 = M12 * M13 - M11 * M23
        C33 = M11 * M22 - M12 * M12
        det = M11 * C11 + M12 * C12 + M13 * C13
        o1 = (C11 * r1 + C12 * r2 + C13 * r3) / det
        o2 = (C12 * r1 + C22 * r2 + C23 * r3) / det
        o3 = (C13 * r1 + C23 * r2 + C33 * r3) / det
        return [o1, o2, o3, d1, d2, d3,
                w2 * b3 - w3 * b2, w3 * b1 - w1 * b3, w1 * b2 - w2 * b1,
                -(w2 * a3 - w3 * a2), -(w3 * a1 - w1 * a3)]

    return f
