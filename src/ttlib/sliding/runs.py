r"""Runs of the sliding top: :func:`simulate_sliding` and its :class:`SlidingTrajectory`.

:func:`simulate_sliding` checks the arguments, integrates :func:`ttlib.sliding.sliding_kernel` with the
DOP853 driver of :mod:`ttlib.simulation` until the normal force vanishes or the contact condition
becomes singular, and records the motion with its contact data.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..integrals import vector_integrals
from ..kinematics import as_initial_state, euler_to_vector, orientation_state
from ..simulation import ATOL, MAX_STEPS, RTOL, Trajectory, check_steps, check_times, sample_path, solve
from ..validation import check_mu
from ._vector_form import _Z, _dynamics
from .dynamics import SINGULAR_MARGIN, sliding_kernel
from .friction_laws import COULOMB_SMOOTHING, PATCH_RADIUS, check_friction_law, check_patch_radius
from .stick_slip import SLIP_FLOOR, run_stick_slip, slip_speed, stick_kernel

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop



@dataclass(frozen=True)
class SlidingTrajectory(Trajectory):
    r"""A rolling-and-sliding motion: a :class:`~ttlib.simulation.Trajectory` plus the contact data.

    ``D`` is evaluated with Routh's formula but is not conserved here; ``lam``
    is (Jellett), and ``E`` decreases.

    Attributes
    ----------
    sliding_velocity : ndarray, shape (N, 3)
        :math:`v_A` [m/s] (horizontal).
    mu : float
        Friction coefficient: [s/m] for the viscous law, [-] for the Coulomb laws.
    friction : str
        The friction law, one of :data:`FRICTION_LAWS`.
    eps : float
        The smoothing speed of the Coulomb laws [m/s].
    patch_radius : float
        The contact-patch radius of the Coulomb–Contensou law [m].
    drilling_torque : ndarray, shape (N,)
        The friction torque :math:`T` about the normal :math:`\hat z` [N m]
        (zero except for ``"coulomb-contensou"``).
    contact_lost_at : float or None
        Time at which the normal force reached zero (the integration stops
        there: the model does not describe a jumping top), else ``None``.
    contact_factor : ndarray, shape (N,)
        The factor :math:`c = 1 + mR\alpha(p\times\hat 3)_z` [-] of the contact
        condition (without friction
        :math:`c = 1 + m\,(a\times\hat z)\cdot\mathbb I^{-1}(a\times\hat z) \ge 1`;
        see :func:`sliding_kernel`).
    singular_at : float or None
        Time at which the contact condition became singular (its factor fell
        to ``SINGULAR_MARGIN``; the friction law then leaves the normal force
        undetermined, Painlevé's paradox); the integration stops there.
    sticking : ndarray of bool, shape (N,)
        True where the top rolls without sliding: the stick phases of the
        unregularised Coulomb law (``friction="coulomb"``, ``eps=0``,
        :mod:`ttlib.sliding.stick_slip`); all False for the other laws, whose
        sliding never stops exactly.  While it sticks, ``force`` is the force
        rolling needs and ``contact_factor`` the frictionless factor.
    switch_times : tuple of float
        The times [s] of the switches between stick and slip (unregularised
        Coulomb law only; empty otherwise).

    See Also
    --------
    simulate_sliding : Makes a sliding trajectory.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3)
    >>> traj.contact_lost_at, traj.singular_at, traj.sliding_velocity.shape
    (None, None, (11, 3))
    >>> bool(np.all(traj.contact_factor > 1.0))
    True
    """

    sliding_velocity: NDArray = None  # type: ignore[assignment]
    contact_factor: NDArray = None  # type: ignore[assignment]
    mu: float = np.nan
    friction: str = "viscous"
    eps: float = COULOMB_SMOOTHING
    patch_radius: float = PATCH_RADIUS
    drilling_torque: NDArray = None  # type: ignore[assignment]
    contact_lost_at: float | None = None
    singular_at: float | None = None
    sticking: NDArray = None  # type: ignore[assignment]
    switch_times: tuple = ()

    @property
    def contact_velocity(self) -> NDArray:  # noqa: D401 - same meaning as the base class
        """The sliding velocity :math:`v_A`, the velocity of the material point at the contact.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`v_A` [m/s], horizontal.
        """
        return self.sliding_velocity


def simulate_sliding(top: "TippeTop", y0: ArrayLike, t_eval: ArrayLike, mu: float,
                     friction: str = "viscous", *, eps: float = COULOMB_SMOOTHING,
                     patch_radius: float = PATCH_RADIUS, v0: ArrayLike | None = None, rtol: float = RTOL, atol: float = ATOL,
                     max_step: float = np.inf, max_steps: float = MAX_STEPS) -> SlidingTrajectory:
    r"""Integrate a rolling-and-sliding motion with viscous, (regularised) Coulomb or Coulomb–Contensou friction.

    The friction force is :math:`F_f = -\mu g_n v_A` (``"viscous"``),
    :math:`F_f = -\mu g_n v_A/\sqrt{|v_A|^2+\varepsilon^2}` (``"coulomb"``),
    or that of :func:`contensou_factors` with a drilling torque about the
    normal (``"coulomb-contensou"``), see the module docstring.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    mu : float
        Friction coefficient, ``mu >= 0`` (``mu = 0`` is a frictionless
        plane): [s/m] for the viscous law, dimensionless for Coulomb's.
    friction : str, optional
        The friction law, one of :data:`FRICTION_LAWS`; default ``"viscous"``, the paper's.
    eps : float, optional
        Smoothing speed ε [m/s] of the Coulomb laws, ``eps > 0``; default
        :data:`COULOMB_SMOOTHING` (1e-3 m/s).  Unused by the viscous law.
        ``eps=0`` with ``"coulomb"``: Coulomb's law without smoothing, the
        run integrated phase by phase between stick and slip
        (:mod:`ttlib.sliding.stick_slip`; ``sticking`` and ``switch_times``
        of the result record the phases).
    patch_radius : float, optional
        Radius :math:`a_c` [m] of the contact patch of the Coulomb–Contensou
        law, ``>= 0``; default :data:`PATCH_RADIUS` (0.5 mm).  Used by
        ``"coulomb-contensou"`` only.
    v0 : array_like, shape (2,), optional
        Initial horizontal velocity of the centre of mass [m/s].  Default:
        the rolling value :math:`-(\omega\times a)_{xy}`, so that the top
        starts without sliding.
    rtol, atol, max_step, max_steps : float, optional
        Solver settings, as in :func:`ttlib.simulation.simulate`.

    Returns
    -------
    SlidingTrajectory
        Stops early if the normal force vanishes (``contact_lost_at``) or the
        contact condition becomes singular (``singular_at``).

    Raises
    ------
    ValueError
        If ``mu`` is not a finite non-negative real number; if ``friction``
        is not one of :data:`FRICTION_LAWS` or ``eps`` not a finite positive
        number (or 0 for ``"coulomb"``), or ``patch_radius`` not a finite number >= 0; if ``y0`` is not
        a finite state of shape (6,); if ``t_eval`` is not a finite strictly
        increasing 1-D array of at least 2 times; if ``v0`` is not finite of
        shape (2,); if the initial contact factor is not above
        ``SINGULAR_MARGIN`` (friction too strong, Painlevé's paradox); if the
        initial normal force is not positive; if ``rtol``/``atol`` is not
        positive; if the run is expected to take more than ``max_steps``
        solver steps.
    RuntimeError
        If the solver fails.

    See Also
    --------
    ttlib.simulation.simulate : The rolling top.

    Examples
    --------
    The inversion starts: Jellett's λ is conserved, the energy decreases.

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3)
    >>> bool(np.ptp(traj.lam) < 1e-12 * abs(traj.lam[0])), bool(np.all(np.diff(traj.E) < 0))
    (True, True)
    >>> simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], [0.0, 1.0], -0.1)
    Traceback (most recent call last):
    ...
    ValueError: mu must be a finite non-negative number, got -0.1

    Coulomb friction with μ = 0.3: the friction force never exceeds μ g_n.

    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3, "coulomb")
    >>> bool(np.all(np.hypot(*traj.tangential_force.T) <= 0.3 * traj.normal_force))
    True

    Without smoothing the same top, started with its centre of mass at rest, slides for 0.025 s and
    then rolls:

    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3, "coulomb",
    ...                         eps=0.0, v0=[0.0, 0.0])
    >>> [round(t, 4) for t in traj.switch_times], bool(traj.sticking[1:].all())
    ([0.0254], True)
    """
    mu = check_mu(mu)
    friction, eps = check_friction_law(friction, eps)
    patch_radius = check_patch_radius(patch_radius)
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    check_steps(top, y0, t, rtol, max_step, max_steps)
    vec0 = euler_to_vector(y0)
    omega0, e30 = vec0[:3], vec0[3:]
    if v0 is None:
        v0 = -np.cross(omega0, top.R * (top.alpha * e30 - _Z))[:2]
    else:
        v0 = np.asarray(v0, dtype=float)
        if v0.shape != (2,) or not np.all(np.isfinite(v0)):
            raise ValueError(f"v0 must be a finite horizontal velocity of shape (2,), got {v0!r}")
    state0 = np.concatenate([orientation_state(y0), [0.0, 0.0], v0])
    kernel = sliding_kernel(top, mu, friction, eps, patch_radius)
    if friction == "coulomb" and eps == 0.0 and slip_speed(top, state0) <= SLIP_FLOOR:
        # it starts rolling: the rolling force's normal part, and the frictionless factor
        gn0, c0 = stick_kernel(top)(state0)[1][2], sliding_kernel(top, 0.0)(state0)[2]
    else:
        _, gn0, c0 = kernel(state0)
    if not c0 > SINGULAR_MARGIN:
        raise ValueError(f"the friction is too strong for this state: the contact condition's factor "
                         f"1 + m R alpha (p x e3)_z = {c0:.6g} is not positive, so the normal force is "
                         "undetermined (Painleve's frictional paradox)")
    if not gn0 > 0.0:
        raise ValueError(f"the initial state needs a normal force g_n = {gn0:.6g} N <= 0: "
                         "the top would leave the plane at once, which this model does not describe")

    def lift_off(_t, x):
        return kernel(x)[1]
    lift_off.terminal = True
    lift_off.direction = -1

    def singular(_t, x):
        return kernel(x)[2] - SINGULAR_MARGIN
    singular.terminal = True
    singular.direction = -1

    if friction == "coulomb" and eps == 0.0:
        path = run_stick_slip(top, state0, t, mu, rtol, atol, max_step)
        t_out, x, angles, sticking = path.t, path.x, path.angles, path.sticking
        lost, sing, message, nfev = path.contact_lost_at, path.singular_at, path.message, path.nfev
        switches = path.switch_times
    else:
        sol, t_out, fine = solve(lambda _t, x: kernel(x)[0], state0, t, rtol, atol,
                                 max_step, events=[lift_off, singular])
        lost = float(sol.t_events[0][0]) if sol.t_events[0].size else None
        sing = float(sol.t_events[1][0]) if sol.t_events[1].size else None
        x, angles = sample_path(sol, t_out, fine)
        sticking = np.zeros(t_out.size, dtype=bool)
        message, nfev, switches = sol.message, int(sol.nfev), ()
    # while it sticks (v_A = 0 to the integration's accuracy) the velocities are those of the frictionless
    # formulas, the force is the one rolling needs, and the contact factor the frictionless one
    n = x.shape[1]
    v, vA, F = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    torque, factor = np.zeros(n), np.empty(n)
    slip = ~sticking
    if slip.any():
        xs = x[:, slip]
        _, _, _, vs, vAs, Fs, _, ts = _dynamics(top, xs, mu, friction, eps, patch_radius)
        v[slip], vA[slip], F[slip], torque[slip] = vs.T, vAs.T, Fs.T, ts
        factor[slip] = kernel(xs)[2]
    if sticking.any():
        xs = x[:, sticking]
        _, _, _, vs, vAs, _, _, _ = _dynamics(top, xs, 0.0, "viscous")
        v[sticking], vA[sticking] = vs.T, vAs.T
        F[sticking] = np.array(stick_kernel(top)(xs)[1]).T
        factor[sticking] = sliding_kernel(top, 0.0)(xs)[2]
    e3 = x[3:6]
    D, lam, E = vector_integrals(top, x[:6], com_velocity=v.T)
    com = np.vstack([x[9], x[10], top.R * (1.0 - top.alpha * e3[2])])
    return SlidingTrajectory(
        t=t_out, **angles,
        omega=x[:3].T.copy(), e3=e3.T.copy(), com=com.T.copy(), com_velocity=v,
        D=D, lam=lam, E=E, force=F, solver_message=message, nfev=nfev,
        _R=top.R, _alpha=top.alpha, _I3=top.I3, sliding_velocity=vA, contact_factor=factor,
        mu=mu, friction=friction, eps=eps, patch_radius=patch_radius, drilling_torque=torque,
        contact_lost_at=lost, singular_at=sing, sticking=sticking, switch_times=switches)
