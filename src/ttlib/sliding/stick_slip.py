r"""Coulomb's law without smoothing: the switch between rolling (stick) and sliding (slip).

With the unregularised law :math:`F_f = -\mu g_n\,v_A/|v_A|` (``friction="coulomb"``, ``eps=0``) the
motion has two phases:

* **slip**, :math:`|v_A| > 0`: the equations of :mod:`ttlib.sliding` with
  :math:`\kappa = \mu/|v_A|`, so :math:`|F_f| = \mu g_n` against the sliding;
* **stick**, :math:`v_A = 0`: the top rolls, and its equations are the rolling ones,
  :math:`M\dot\omega = b` of :mod:`ttlib.equations`; the contact force is then whatever rolling needs,
  :math:`F = m g\hat z - m(\dot\omega\times a + \omega\times\dot a)`
  (:func:`ttlib.equations.contact_force`), and the top may stick only while that force lies in the
  friction cone, :math:`|F_{xy}| \le \mu F_z`.

The switches, each at the instant it happens (a terminal event of the DOP853 driver for one run, a
located step end in the batch integrator of :mod:`ttlib.inversion_map`):

* **slip → stick** when :math:`|v_A|` falls to :data:`SLIP_FLOOR` and the rolling force at that state
  (with the sliding removed) lies in the cone.  Coulomb's law stops a slip in finite time, so the
  floor only cuts the last :math:`10^{-6}` m/s of it.  If the cone does not hold the rolling force
  there, the slip turns: it restarts as below, in the direction the force leaves the cone.
* **stick → slip** when the rolling force reaches the edge of the cone, :math:`|F_{xy}| = \mu F_z`.
  The slip starts in the direction :math:`\hat u = -F_{xy}/|F_{xy}|` (friction at the edge of the cone
  keeps the direction of the force that rolling needed, and the friction opposes the slip), with the
  speed :math:`2\times` :data:`SLIP_FLOOR`: a jump of the centre of mass's velocity of
  :math:`2\times10^{-6}` m/s, which changes the energy by at most :math:`2\times10^{-6}\,m|v_{CM}|`
  per switch (in a run that switches every 25 ms, less than 1 % of the energy friction dissipates:
  ``tests/test_stick_slip.py::test_energy_balance_through_the_switches``).

:func:`stick_kernel` is the rolling right-hand side on the 13-component state of
:func:`ttlib.sliding.sliding_rhs`, with the contact force; :func:`cone_excess` is the switching
function of the stick phase and :func:`slip_start` the state at which a slip starts.  Plain
arithmetic: floats or arrays (one column per run) alike.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from ..equations import rolling_kernel
from ..kinematics import euler_along_path
from ..simulation import solve
from .dynamics import SINGULAR_MARGIN, sliding_kernel

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

#: slip speed [m/s] at which a slip of the unregularised Coulomb law ends (and twice it, the speed at
#: which one starts)
SLIP_FLOOR = 1e-6


def stick_kernel(top: "TippeTop") -> Callable[[Sequence], tuple[list, tuple]]:
    r"""The rolling equations on the sliding top's state, with the contact force that rolling needs.

    Returns ``f(x) -> (dx, F)``: for the 13-component state ``x = (omega, e3, b1, s_x, s_y, v_x, v_y)``
    of :func:`ttlib.sliding.sliding_rhs`, ``dx`` is its time derivative with :math:`\dot\omega` from the
    rolling equations (:func:`ttlib.equations.rolling_kernel`), :math:`\dot s_{xy} = -(\omega\times
    a)_{xy}` and :math:`\dot v_{xy} = F_{xy}/m`, and ``F`` the contact force
    :math:`F = m g\hat z - m(\dot\omega\times a + \omega\times\dot a)` [N].  So :math:`v_A = 0` is kept
    to the accuracy of the integration once it holds.

    Parameters
    ----------
    top : TippeTop
        The top's parameters (read once).

    Returns
    -------
    callable
        ``f(x)``, ``x`` 13 floats or 13 arrays of one shape (no validation); returns ``dx`` (a list of
        13) and ``F = (F_x, F_y, F_z)``.

    See Also
    --------
    ttlib.equations.contact_force : The same force, vectorised with numpy.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> from ttlib.equations import contact_force, vector_rhs
    >>> x6 = orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0])
    >>> x = np.concatenate([x6, [0.0, 0.0], rolling_velocity(top, x6)])
    >>> dx, F = stick_kernel(top)(x)
    >>> bool(np.allclose(dx[:6], vector_rhs(top, 0.0, x[:6]), rtol=1e-12))
    True
    >>> bool(np.allclose(F, contact_force(top, x[:6]), rtol=1e-12))
    True
    """
    m, grav = top.m, top.g
    roll = rolling_kernel(top)

    def f(x):
        dx = roll(x)
        # rolling: m dv/dt = F - m g z with dv/dt the rate of the rolling velocity
        r1, r2, r3 = rolling_velocity_rate(top, x[:6], dx[:6])
        F1, F2, F3 = m * r1, m * r2, m * grav + m * r3
        return [*dx, F1 / m, F2 / m], (F1, F2, F3)

    return f


def rolling_velocity_rate(top: "TippeTop", x: Sequence, dx: Sequence) -> tuple:
    r"""The time derivative of the rolling velocity :math:`-\omega\times a`: :math:`-(\dot\omega\times a + \omega\times\dot a)`.

    With :math:`a = R(\alpha\hat 3 - \hat z)` and :math:`\dot a = R\alpha\,\dot{\hat 3}`.  The
    acceleration of the centre of mass of a top that rolls, and the part of :math:`\dot v_{CM}` that
    :math:`\dot v_A = \dot v_{CM} + \frac{d}{dt}(\omega\times a)` subtracts.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    x : sequence
        ``(omega, e3)`` [rad/s, -]: six floats, or six arrays of one shape.
    dx : sequence
        Their time derivatives ``(omega_dot, e3_dot)`` [rad/s², 1/s], like ``x``.

    Returns
    -------
    tuple
        The three components [m/s²], floats or arrays like ``x``.

    Examples
    --------
    A vertical spin without angular acceleration:

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> [float(c) + 0.0 for c in rolling_velocity_rate(top, [0, 0, 100.0, 0, 0, 1.0], [0.0] * 6)]
    [0.0, 0.0, 0.0]
    """
    w1, w2, w3, n1, n2, n3 = x[:6]
    o1, o2, o3, d1, d2, d3 = dx[:6]
    Ra = top.R * top.alpha
    a1, a2, a3 = Ra * n1, Ra * n2, Ra * n3 - top.R
    return (-((o2 * a3 - o3 * a2) + Ra * (w2 * d3 - w3 * d2)),
            -((o3 * a1 - o1 * a3) + Ra * (w3 * d1 - w1 * d3)),
            -((o1 * a2 - o2 * a1) + Ra * (w1 * d2 - w2 * d1)))


def rolling_velocity(top: "TippeTop", x: Sequence) -> NDArray:
    r"""The horizontal velocity of the centre of mass of a top that rolls: :math:`-(\omega\times a)_{xy}`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    x : array_like, shape (6, ...) or longer along the first axis
        ``(omega, e3, ...)`` [rad/s, -].

    Returns
    -------
    ndarray, shape (2, ...)
        :math:`(v_x, v_y)` [m/s].

    Examples
    --------
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> (rolling_velocity(top, [0.0, 0.0, 100.0, 0.1, 0.0, 0.995]) + 0.0).round(12).tolist()
    [0.0, -0.06]
    """
    x = np.asarray(x, dtype=float)
    w1, w2, w3, n1, n2, n3 = x[:6]
    Ra = top.R * top.alpha
    a1, a2, a3 = Ra * n1, Ra * n2, Ra * n3 - top.R
    return np.array([-(w2 * a3 - w3 * a2), -(w3 * a1 - w1 * a3)])


def slip_speed(top: "TippeTop", x: Sequence) -> NDArray:
    r"""The sliding speed :math:`|v_A| = |v_{xy} + (\omega\times a)_{xy}|` [m/s] of a state.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    x : array_like, shape (6 + ..., ...)
        ``(omega, e3, ..., v_x, v_y)``: the 13-component state of :func:`ttlib.sliding.sliding_rhs`, or
        any state with ``omega, e3`` first and ``v_xy`` last.

    Returns
    -------
    float or ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> x = np.array([0.0, 0.0, 100.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.3, -0.4])
    >>> float(slip_speed(top, x))
    0.5
    """
    v = rolling_velocity(top, x)
    return np.hypot(x[-2] - v[0], x[-1] - v[1])


def cone_excess(F: Sequence, mu) -> NDArray:
    r"""How far a contact force lies outside the friction cone: :math:`|F_{xy}| - \mu F_z` [N].

    The switching function of the stick phase: the top may roll while it is :math:`\le 0`.

    Parameters
    ----------
    F : tuple
        The contact force :math:`(F_x, F_y, F_z)` [N]: three floats, or three arrays of one shape.
    mu : float or ndarray
        Coulomb's coefficient [-].

    Returns
    -------
    float or ndarray

    Examples
    --------
    >>> float(cone_excess((0.03, 0.04, 1.0), 0.1))
    -0.05
    """
    return np.hypot(F[0], F[1]) - mu * F[2]


def slip_direction(F: Sequence) -> NDArray:
    r"""The direction in which a slip starts: :math:`\hat u = -F_{xy}/|F_{xy}|` (0 where :math:`F_{xy} = 0`).

    Friction at the edge of the cone keeps the direction of the force that rolling needed and opposes
    the slip.

    Parameters
    ----------
    F : tuple
        The rolling force [N]: three floats, or three arrays of one shape.

    Returns
    -------
    ndarray, shape (2, ...)
        :math:`\hat u` [-].

    Examples
    --------
    >>> slip_direction((0.3, -0.4, 1.0)).tolist()
    [-0.6, 0.8]
    """
    norm = np.hypot(F[0], F[1])
    safe = np.where(norm > 0.0, norm, 1.0)
    return -np.array([F[0], F[1]]) / safe


def slip_start(top: "TippeTop", x: NDArray, F: Sequence) -> NDArray:
    r"""The state at which a slip starts: the rolling velocity plus :math:`2\,\delta\,\hat u`, :math:`\hat u = -F_{xy}/|F_{xy}|`.

    δ is :data:`SLIP_FLOOR`; ``F`` is the force rolling needs at ``x`` (:func:`stick_kernel`), with
    :math:`F_{xy} \ne 0` (it is at the edge of a cone with μ F_z > 0, or outside it).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    x : ndarray, shape (13,) or (13, n), or (8, ...) with ``v_xy`` in the last two rows
        The state (its ``v_xy`` rows are replaced).
    F : tuple
        The rolling force at ``x`` [N]: three floats, or three arrays of one shape.

    Returns
    -------
    ndarray
        A copy of ``x`` whose sliding velocity is :math:`v_A = 2\delta\hat u` [m/s].

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> x = np.array([0.0, 0.0, 100.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    >>> slip_start(top, x, (0.0, 0.3, 1.0))[11:].tolist()
    [0.0, -2e-06]
    """
    x = np.array(x, dtype=float)
    x[-2:] = rolling_velocity(top, x) + 2.0 * SLIP_FLOOR * slip_direction(F)
    return x


#: at most this many switches in one run of :func:`run_stick_slip`
MAX_SWITCHES = 10_000


@dataclass(frozen=True)
class StickSlipPath:
    r"""A motion under the unregularised Coulomb law, integrated phase by phase (:func:`run_stick_slip`).

    Attributes
    ----------
    t : ndarray, shape (M,)
        The output times reached [s].
    x : ndarray, shape (13, M)
        The state of :func:`ttlib.sliding.sliding_rhs` at ``t``.
    sticking : ndarray of bool, shape (M,)
        True where the top rolls without sliding (the stick phase).
    angles : dict
        The Euler angles and rates at ``t`` (:func:`ttlib.kinematics.euler_along_path`, unwrapped on
        the solver's steps of every phase).
    switch_times : tuple of float
        The times of the switches [s]; the phase after each alternates with ``sticking``.
    contact_lost_at, singular_at : float or None
        As in :class:`ttlib.sliding.SlidingTrajectory`.
    nfev : int
        Right-hand-side evaluations, all phases.
    message : str
        The last phase's solver message.
    """

    t: NDArray
    x: NDArray
    sticking: NDArray
    angles: dict
    switch_times: tuple
    contact_lost_at: float | None
    singular_at: float | None
    nfev: int
    message: str


def run_stick_slip(top: "TippeTop", state0: NDArray, t: NDArray, mu: float, rtol: float, atol: float,
                   max_step: float, max_switches: int = MAX_SWITCHES) -> StickSlipPath:
    r"""Integrate a run of the unregularised Coulomb law phase by phase (module docstring).

    Each phase is one DOP853 integration (:func:`ttlib.simulation.solve`) ended by a terminal event:
    the slip speed reaching :data:`SLIP_FLOOR`, the rolling force reaching the edge of the friction
    cone (:func:`cone_excess`), the normal force vanishing, or (while slipping) the contact factor
    falling to ``SINGULAR_MARGIN``.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    state0 : ndarray, shape (13,)
        Initial state (of :func:`ttlib.sliding.sliding_rhs`).  With :math:`|v_A| \le` :data:`SLIP_FLOOR`
        the run starts in the stick phase if the cone allows, else it starts to slip.
    t : ndarray, shape (N,)
        Strictly increasing output times [s] (checked by the caller).
    mu : float
        Coulomb's coefficient [-] (checked by the caller).
    rtol, atol, max_step : float
        Solver settings of every phase.
    max_switches : int, optional
        At most this many switches (default :data:`MAX_SWITCHES`).

    Returns
    -------
    StickSlipPath

    Raises
    ------
    RuntimeError
        If a phase's integration fails or the run switches more than ``max_switches`` times.

    Examples
    --------
    A top that starts rolling with a little spin and a strong friction keeps rolling: no switch.

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> x6 = orientation_state([0.1, 0.0, 0.0, 0.0, 0.0, 10.0])
    >>> x0 = np.concatenate([x6, [0.0, 0.0], rolling_velocity(top, x6)])
    >>> path = run_stick_slip(top, x0, np.linspace(0.0, 0.2, 5), 0.5, 1e-10, 1e-12, np.inf)
    >>> bool(path.sticking.all()), path.switch_times
    (True, ())
    """
    slip = sliding_kernel(top, mu, "coulomb", 0.0, 0.0)
    stick = stick_kernel(top)

    def arrest(_t, x):
        return slip_speed(top, x) - SLIP_FLOOR
    arrest.terminal, arrest.direction = True, -1

    def slip_lift(_t, x):
        return slip(x)[1]
    slip_lift.terminal, slip_lift.direction = True, -1

    def singular(_t, x):
        return slip(x)[2] - SINGULAR_MARGIN
    singular.terminal, singular.direction = True, -1

    def onset(_t, x):
        return cone_excess(stick(x)[1], mu)
    onset.terminal, onset.direction = True, 1

    def stick_lift(_t, x):
        return stick(x)[1][2]
    stick_lift.terminal, stick_lift.direction = True, -1

    def settle(x):
        """(state, sticking) at a state whose slip is at most the floor."""
        F = stick(x)[1]
        if cone_excess(F, mu) <= 0.0:
            x = np.array(x, dtype=float)
            x[11:13] = rolling_velocity(top, x)
            return x, True
        return slip_start(top, x, F), False

    x = np.array(state0, dtype=float)
    sticking = False
    if slip_speed(top, x) <= SLIP_FLOOR:
        x, sticking = settle(x)
    t0, t_end = float(t[0]), float(t[-1])
    ts, sts, fines, switches = [], [], [], []
    nfev, lost, sing, message = 0, None, None, ""
    while True:
        t_seg = np.unique(np.r_[t0, t[(t > t0) & (t <= t_end)], t_end])
        if sticking:
            sol, t_out, fine = solve(lambda _t, y: stick(y)[0], x, t_seg, rtol, atol, max_step,
                                     events=[onset, stick_lift])
        else:
            sol, t_out, fine = solve(lambda _t, y: slip(y)[0], x, t_seg, rtol, atol, max_step,
                                     events=[arrest, slip_lift, singular])
        nfev += int(sol.nfev)
        message = sol.message
        keep = t_out[np.isin(t_out, t) & ((t_out > t0) | (not ts and t_out == t[0]))]
        ts.append(keep)
        sts.append(np.full(keep.size, sticking))
        fines.append((fine, sol.sol(fine)))
        hit = [ev.size > 0 for ev in sol.t_events]
        if sol.status != 1 or not any(hit):
            break
        t_hit = float(sol.t_events[hit.index(True)][0])
        x_hit = sol.y_events[hit.index(True)][0]
        if hit[1]:
            lost = t_hit
            break
        if not sticking and hit[2]:
            sing = t_hit
            break
        if len(switches) >= max_switches:
            raise RuntimeError(f"the run switched between stick and slip more than max_switches = "
                               f"{max_switches} times (by t = {t_hit:.6g} s)")
        switches.append(t_hit)
        if sticking:
            x, sticking = slip_start(top, x_hit, stick(x_hit)[1]), False
        else:
            x, sticking = settle(x_hit)
        t0 = t_hit
        if t0 >= t_end:
            break
    # the angles are unwrapped on the solver's steps of all phases, then read at the output times
    x_fine = np.concatenate([xf for _, xf in fines], axis=1)
    angles = euler_along_path(x_fine[:3], x_fine[3:6], x_fine[6:9])
    pos, start = [], 0
    for keep, (tf, xf) in zip(ts, fines):
        pos.append(start + np.searchsorted(tf, keep))
        start += tf.size
    pos = np.concatenate(pos).astype(int)
    angles = {k: v[pos] for k, v in angles.items()}
    return StickSlipPath(t=np.concatenate(ts), x=x_fine[:, pos], sticking=np.concatenate(sts), angles=angles,
                         switch_times=tuple(switches), contact_lost_at=lost, singular_at=sing,
                         nfev=nfev, message=message)
