r"""Cohen's tippe top: the parameters, initial state and friction of R. J. Cohen, "The tippe top revisited",
Am. J. Phys. 45 (1977) 12–17, and his way of integrating it.

Cohen integrates Euler's equations (his (26)–(28)) with the normal force of
his (18)–(19) and the unregularised Coulomb law of his (16),
:math:`F_f = -\mu|F_N|\,v_{TP}/|v_{TP}|`, "using a fourth order Runge–Kutta
method" (p. 15) whose step he does not give.  The values below are read
from the caption of his Fig. 5 (p. 16); the readings of his Fig. 5(a) were
taken from a 400 dpi scan of the paper by locating the axis ticks and the
centre of the drawn curve column by column (uncertainty: the half-width of
the drawn line, 0.011 rad, plus the offset of his π line, drawn at 3.10,
i.e. 0.04 rad).  His Fig. 5(b) (φ̇) and 5(c) (ψ̇) oscillate with a period of
0.06–0.1 s, so they were read as bands: the lowest and highest value of the
centre of the drawn line within 0.05 s of each time, from the same scan
(uncertainty: the half-width of the drawn line, 1.8 rad/s, plus the
calibration of the axis ticks, 1 rad/s).

His symbols map onto :class:`~ttlib.top.TippeTop` as: his sphere radius
:math:`R` is ``R``, his distance :math:`a` from the sphere's centre to the
centre of mass is :math:`\alpha R`, his :math:`I = I_1 = I_2` and
:math:`I_3` are moments about the centre of mass, and his :math:`\psi`,
:math:`\theta`, :math:`\phi` are the book's Euler angles (so his
:math:`\omega_3 = \dot\psi + \dot\phi\cos\theta`, p. 15).  He does not give
g; 9.81 m/s² is used.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .kinematics import as_initial_state, orientation_state
from .sliding import sliding_kernel
from .top import TippeTop
from .validation import check_mu, check_real

__all__ = ["cohen_top", "COHEN_INITIAL_STATE", "COHEN_MU", "COHEN_FIG5A", "COHEN_FIG5A_UNCERTAINTY",
           "COHEN_FIG5B", "COHEN_FIG5C", "COHEN_FIG5BC_UNCERTAINTY", "COHEN_FIG5BC_WINDOW", "rk4_sign_law"]

#: Fig. 5 caption (p. 16): theta = 0.1 rad, phi = psi = 0, theta_dot = phi_dot = 0, psi_dot = 100 rad/s
#: (the book's Euler state (theta, phi, psi, theta_dot, phi_dot, omega3)); the centre of mass at rest
COHEN_INITIAL_STATE = (0.1, 0.0, 0.0, 0.0, 0.0, 100.0)
#: Fig. 5 caption (p. 16): the coefficient of sliding friction of his law (16) [-]
COHEN_MU = 0.3
#: theta in rad read off Fig. 5(a) (p. 16): for each time t in s the lowest and highest theta of the drawn
#: curve within 0.02 s of t, and under the key "t_half" the time in s at which the curve first reaches pi/2
COHEN_FIG5A = {0.5: (0.37, 0.40), 1.0: (1.66, 1.69), 1.5: (2.72, 2.76), 2.0: (2.99, 3.00), "t_half": 0.96}
#: the reading uncertainty of the values read off Fig. 5(a): theta in rad, t in s
COHEN_FIG5A_UNCERTAINTY = {"theta": 0.05, "t": 0.02}
#: φ̇ in rad/s read off Fig. 5(b) (p. 16): for each time t in s the lowest and highest value of the drawn curve
#: within COHEN_FIG5BC_WINDOW of t (his curves end at t = 2 s)
COHEN_FIG5B = {0.5: (92.0, 118.0), 1.0: (75.0, 81.0), 1.5: (56.0, 63.0), 2.0: (48.0, 74.0)}
#: ψ̇ in rad/s read off Fig. 5(c) (p. 16), as COHEN_FIG5B
COHEN_FIG5C = {0.5: (-20.0, 7.0), 1.0: (-9.0, 1.0), 1.5: (-14.0, -2.0), 2.0: (-19.0, 6.0)}
#: the reading uncertainty of COHEN_FIG5B and COHEN_FIG5C [rad/s]
COHEN_FIG5BC_UNCERTAINTY = 3.0
#: the half-width [s] of the time windows of COHEN_FIG5B and COHEN_FIG5C
COHEN_FIG5BC_WINDOW = 0.05


def cohen_top(g: float = 9.81) -> TippeTop:
    r"""Cohen's top (Fig. 5 caption, p. 16): R = 2.5 cm, a = 0.5 cm, I = I₁ = I₂ = I₃ = 0.4 mR², m = 15 g.

    A sphere with an eccentric centre of mass and no stem (p. 15): α = a/R = 0.2,
    γ = I₁/I₃ = 1, inside the band 1 − α < γ < 1 + α of the tops that invert.

    Parameters
    ----------
    g : float, optional
        Gravity [m/s²] (not given in the paper); default 9.81.

    Returns
    -------
    TippeTop

    Raises
    ------
    ValueError
        If ``g`` is not finite and non-negative (from :class:`~ttlib.top.TippeTop`).

    Examples
    --------
    >>> top = cohen_top()
    >>> round(top.alpha, 12), top.gamma, round(top.I3 / (top.m * top.R**2), 12)
    (0.2, 1.0, 0.4)
    """
    m, R = 0.015, 0.025
    inertia = 0.4 * m * R**2
    return TippeTop(m=m, R=R, alpha=0.005 / R, I1=inertia, I3=inertia, g=g)


def rk4_sign_law(top: TippeTop, y0: ArrayLike, mu: float, step: float, t_end: float,
                 v0: ArrayLike = (0.0, 0.0)) -> tuple[NDArray, NDArray]:
    r"""Cohen's integration: classical fixed-step Runge–Kutta 4 of the sliding top with the sign law.

    The right-hand side is :func:`ttlib.sliding.sliding_kernel` with the
    Coulomb law and a smoothing speed of 1e-15 m/s, far below any sliding
    speed a step produces: the unregularised law
    :math:`F_f = -\mu g_n v_A/|v_A|` of Cohen's (16).  With a fixed step h
    the discontinuous law chatters wherever the exact motion would stick,
    so the result depends on h.  The axis 3̂ is renormalised after each step.

    Parameters
    ----------
    top : TippeTop
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``.
    mu : float
        Friction coefficient [-], >= 0.
    step : float
        Step h [s], > 0.
    t_end : float
        End time [s], >= step.
    v0 : array_like, shape (2,), optional
        Initial horizontal velocity of the centre of mass [m/s]; default at rest (Cohen's).

    Returns
    -------
    t : ndarray, shape (N,)
        Times [s], the multiples of h up to ``t_end``.
    theta : ndarray, shape (N,)
        θ(t) [rad].

    Raises
    ------
    ValueError
        If ``mu``, ``step``, ``t_end``, ``y0`` or ``v0`` breaks its condition.

    Examples
    --------
    >>> t, theta = rk4_sign_law(cohen_top(), COHEN_INITIAL_STATE, COHEN_MU, 1e-3, 0.01)
    >>> t.shape, round(float(theta[0]), 6)
    ((11,), 0.1)
    """
    mu = check_mu(mu)
    step, t_end = check_real("step", step), check_real("t_end", t_end)
    if not step > 0.0:
        raise ValueError(f"step must be positive, got {step!r}")
    if not t_end >= step:
        raise ValueError(f"t_end must be at least one step, got {t_end!r}")
    v0 = np.asarray(v0, dtype=float)
    if v0.shape != (2,) or not np.all(np.isfinite(v0)):
        raise ValueError(f"v0 must be a finite horizontal velocity of shape (2,), got {v0!r}")
    f = sliding_kernel(top, mu, "coulomb", 1e-15)
    x = np.concatenate([orientation_state(as_initial_state(y0)), [0.0, 0.0], v0])
    n = int(np.floor(t_end / step + 1e-9))
    theta = np.empty(n + 1)
    theta[0] = np.arccos(np.clip(x[5], -1.0, 1.0))
    h = step
    for i in range(1, n + 1):
        k1 = np.array(f(x)[0])
        k2 = np.array(f(x + 0.5 * h * k1)[0])
        k3 = np.array(f(x + 0.5 * h * k2)[0])
        k4 = np.array(f(x + h * k3)[0])
        x = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        x[3:6] /= np.linalg.norm(x[3:6])
        theta[i] = np.arccos(np.clip(x[5], -1.0, 1.0))
    return h * np.arange(n + 1), theta
