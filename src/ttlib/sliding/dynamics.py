r"""The equations of motion of the sliding top: the right-hand side and its fast version for the integrators.

:func:`sliding_rhs` is the right-hand side of the equations of the docstring of :mod:`ttlib.sliding`
(numpy vectors); :func:`sliding_kernel` is the same, written out component by component in plain
arithmetic, fast on one state and vectorised over many.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._vector_form import _dynamics
from .friction_laws import COULOMB_SMOOTHING, PATCH_RADIUS, contensou_factors

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

#: the integration stops when the contact condition's factor falls below this [-]
#: (without friction the factor is 1 + m (a x z).I^-1(a x z) >= 1)
SINGULAR_MARGIN = 1e-3


def sliding_rhs(top: "TippeTop", t: float, x: ArrayLike, mu: float, friction: str = "viscous",
                eps: float = COULOMB_SMOOTHING, patch_radius: float = PATCH_RADIUS) -> NDArray:
    r"""Right-hand side of the rolling-and-sliding equations.

    :math:`\dot\omega = g_n p - q`, :math:`\dot{\hat 3} = \omega\times\hat 3`,
    :math:`\dot b_1 = \omega\times b_1`, :math:`\dot s_{xy} = v_{xy}`,
    :math:`\dot v_{xy} = F_{xy}/m` with :math:`F = g_n(\hat z - \kappa v_A)` and
    the normal force :math:`g_n` of the module docstring (κ = μ for the
    viscous law, :math:`\mu/\sqrt{|v_A|^2+\varepsilon^2}` for Coulomb's,
    :math:`\mu k` of :func:`contensou_factors` for Coulomb–Contensou, which
    adds the drilling torque to :math:`\dot\omega`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    t : float
        Time [s] (unused: the system is autonomous).
    x : array_like, shape (13,)
        ``(omega[3], e3[3], b1[3], s_x, s_y, v_x, v_y)``: angular velocity
        [rad/s], symmetry axis and body axis [-], horizontal position [m] and
        velocity [m/s] of the centre of mass.  Not validated.
    mu : float
        Friction coefficient ([s/m] viscous, [-] Coulomb).
    friction : str, optional
        One of :data:`FRICTION_LAWS`; default ``"viscous"`` (not validated).
    eps : float, optional
        Smoothing speed of the Coulomb laws [m/s] (not validated).
    patch_radius : float, optional
        Contact-patch radius :math:`a_c` [m] of the Coulomb–Contensou law
        (not validated).

    Returns
    -------
    ndarray, shape (13,)
        The time derivative of ``x`` [rad/s², 1/s, 1/s, m/s, m/s²].

    See Also
    --------
    sliding_kernel : The fast scalar version used by the integrator.

    Examples
    --------
    On a frictionless plane no horizontal force acts, so the centre of mass
    keeps its horizontal velocity:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> x = np.concatenate([orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0]), [0, 0, 0.01, -0.02]])
    >>> sliding_rhs(top, 0.0, x, 0.0)[11:].tolist()
    [0.0, 0.0]
    """
    x = np.asarray(x, dtype=float)
    omega_dot, e3dot, b1dot, v, _, F, _, _ = _dynamics(top, x, mu, friction, eps, patch_radius)
    return np.concatenate([omega_dot, e3dot, b1dot, v[:2], F[:2] / top.m])


def sliding_kernel(top: "TippeTop", mu: float, friction: str = "viscous", eps: float = COULOMB_SMOOTHING,
                   patch_radius: float = PATCH_RADIUS
                   ) -> Callable[[Sequence[float]], tuple[list[float], float, float]]:
    r"""A fast scalar version of :func:`sliding_rhs` for the integrator.

    Returns ``f(x) -> (dx, g_n, c)`` with plain floats: the derivative of the
    13-component state, the normal force, and :math:`c = 1 + mR\alpha(p\times\hat 3)_z`,
    the factor that multiplies :math:`g_n/m` in the contact condition (without
    friction :math:`c = 1 + m\,(a\times\hat z)\cdot\mathbb I^{-1}(a\times\hat z) \ge 1`;
    where it reaches 0 the normal force is undetermined, the
    frictional singularity known as Painlevé's paradox).  Same formulas as
    the module docstring, written out component by
    component; tested against :func:`sliding_rhs`.

    The formulas use only arithmetic, so the kernel is also a vectorised
    one: given 13 arrays of one shape (``x`` of shape (13, n)) and ``mu`` a
    float or an array of that shape, it returns arrays (the batch integrator
    :mod:`ttlib.inversion_map` uses it so).

    Parameters
    ----------
    top : TippeTop
        The top's parameters (read once, when the kernel is made).
    mu : float or ndarray
        Friction coefficient ([s/m] viscous, [-] Coulomb; not validated).
    friction : str, optional
        One of :data:`FRICTION_LAWS`; default ``"viscous"`` (not validated).
    eps : float, optional
        Smoothing speed of the Coulomb laws [m/s] (not validated).
    patch_radius : float, optional
        Contact-patch radius [m] of the Coulomb–Contensou law (not validated).

    Returns
    -------
    callable
        ``f(x)`` for a sequence ``x`` of 13 floats (the state of
        :func:`sliding_rhs`), returning ``(dx, g_n, c)``: ``dx`` a list of
        13 floats, ``g_n`` the normal force [N], ``c`` the contact factor [-].

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> x = np.concatenate([orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0]), [0, 0, 0.01, -0.02]])
    >>> dx, g_n, c = sliding_kernel(top, 0.3)(x)
    >>> bool(np.allclose(dx, sliding_rhs(top, 0.0, x, 0.3), rtol=1e-12))
    True
    >>> dx, g_n, c = sliding_kernel(top, 0.3, "coulomb", 1e-3)(x)
    >>> bool(np.allclose(dx, sliding_rhs(top, 0.0, x, 0.3, "coulomb", 1e-3), rtol=1e-12))
    True
    >>> dxc, _, _ = sliding_kernel(top, 0.3, "coulomb-contensou", 1e-3, 5e-4)(x)
    >>> bool(np.allclose(dxc, sliding_rhs(top, 0.0, x, 0.3, "coulomb-contensou", 1e-3, 5e-4), rtol=1e-12))
    True

    Vectorised over two states (columns), with one μ each:

    >>> X = np.column_stack([x, x])
    >>> dX, g_n2, c2 = sliding_kernel(top, np.array([0.3, 0.3]), "coulomb", 1e-3)(X)
    >>> bool(np.allclose(np.array(dX)[:, 1], dx, rtol=1e-14)), g_n2.shape
    (True, (2,))

    Without friction the factor is the closed form above:

    >>> e3 = x[3:6]
    >>> axz = np.cross(top.R * (top.alpha * e3 - [0, 0, 1]), [0, 0, 1])
    >>> I_inv_axz = (axz - (top.I3 - top.I1) / top.I3 * (axz @ e3) * e3) / top.I1
    >>> bool(np.isclose(sliding_kernel(top, 0.0)(x)[2], 1 + top.m * axz @ I_inv_axz))
    True
    """
    m, R, al, I1, I3, grav = top.m, top.R, top.alpha, top.I1, top.I3, top.g
    dI = I3 - I1
    Ra = R * al
    k = dI / I3
    coulomb = friction == "coulomb"
    contensou = friction == "coulomb-contensou"
    eps2 = eps * eps

    def f(x):
        w1, w2, w3, n1, n2, n3, b1, b2, b3, _, _, vx, vy = x
        a1, a2, a3 = Ra * n1, Ra * n2, Ra * n3 - R
        d1, d2, d3 = w2 * n3 - w3 * n2, w3 * n1 - w1 * n3, w1 * n2 - w2 * n1   # e3_dot
        vz = -Ra * d3
        # v_A = v + omega x a (horizontal)
        vA1, vA2 = vx + w2 * a3 - w3 * a2, vy + w3 * a1 - w1 * a3
        tau = 0.0
        if coulomb:
            kap = mu / (vA1 * vA1 + vA2 * vA2 + eps2) ** 0.5
        elif contensou:
            kc, tc = contensou_factors(vA1 * vA1 + vA2 * vA2, patch_radius * w3, eps)
            kap, tau = mu * kc, mu * patch_radius * tc
        else:
            kap = mu
        u1 = -kap * vA1
        u2 = -kap * vA2
        u3 = 1.0 - kap * (vz + w1 * a2 - w2 * a1)
        # p = I^-1 (a x u + tau z)
        c1, c2, c3 = a2 * u3 - a3 * u2, a3 * u1 - a1 * u3, a1 * u2 - a2 * u1 + tau
        cn = k * (c1 * n1 + c2 * n2 + c3 * n3)
        p1, p2, p3 = (c1 - cn * n1) / I1, (c2 - cn * n2) / I1, (c3 - cn * n3) / I1
        # q = dI (omega.e3) I^-1 e3_dot ; e3_dot is orthogonal to e3, so I^-1 e3_dot = e3_dot / I1
        wn = dI * (w1 * n1 + w2 * n2 + w3 * n3) / I1
        q1, q2, q3 = wn * d1, wn * d2, wn * d3
        qxe = q1 * n2 - q2 * n1
        wxd = w1 * d2 - w2 * d1
        pxe = p1 * n2 - p2 * n1
        den = 1.0 / m + Ra * pxe
        gn = (grav + Ra * (qxe - wxd)) / den
        return ([gn * p1 - q1, gn * p2 - q2, gn * p3 - q3, d1, d2, d3,
                 w2 * b3 - w3 * b2, w3 * b1 - w1 * b3, w1 * b2 - w2 * b1,
                 vx, vy, gn * u1 / m, gn * u2 / m], gn, m * den)

    return f
