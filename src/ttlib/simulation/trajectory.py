r"""The record of a sampled rolling motion, :class:`Trajectory`, and the quantities derived from it."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

__all__ = ["Trajectory", "first_crossing"]


def first_crossing(t: NDArray, y: NDArray, level: float) -> float | None:
    r"""The first time a sampled quantity reaches a level from below, interpolated linearly.

    With i the first sample where :math:`y_i \ge` ``level``, the time is
    :math:`t_{i-1} + (\mathrm{level} - y_{i-1})(t_i - t_{i-1})/(y_i - y_{i-1})` (``t[0]`` if ``y[0]``
    already reaches it).

    Parameters
    ----------
    t : array_like, shape (N,)
        Increasing times [s].
    y : array_like, shape (N,)
        The quantity at those times, finite.
    level : float
        The level, in the units of ``y``.

    Returns
    -------
    float or None
        The time [s], or ``None`` if ``y`` never reaches ``level``.

    Raises
    ------
    ValueError
        If ``t`` and ``y`` are not 1-D of one length of at least 1, or are not finite, or ``t`` is not
        increasing.

    Examples
    --------
    >>> first_crossing([0.0, 1.0, 2.0], [0.0, 1.0, 3.0], 2.0)
    1.5
    >>> first_crossing([0.0, 1.0], [0.0, 1.0], 2.0) is None
    True
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    if t.ndim != 1 or t.shape != y.shape or t.size < 1:
        raise ValueError(f"t and y must be 1-D arrays of one length >= 1, got shapes {t.shape} and {y.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))):
        raise ValueError("t and y must be finite")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    above = np.flatnonzero(y >= level)
    if above.size == 0:
        return None
    i = int(above[0])
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]))


@dataclass(frozen=True)
class Trajectory:
    r"""A sampled motion of the top.

    All arrays have N rows, one per time of ``t``.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times [s].
    theta, phi, psi : ndarray, shape (N,)
        Euler angles [rad]; φ and ψ unwrapped (continuous).
    theta_dot, phi_dot, omega3 : ndarray, shape (N,)
        [rad/s]; :math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.
    omega : ndarray, shape (N, 3)
        Angular velocity in the inertial frame [rad/s].
    e3 : ndarray, shape (N, 3)
        Symmetry axis (unit vector).
    com : ndarray, shape (N, 3)
        Position of the centre of mass [m]; the plane is z = 0.
    com_velocity : ndarray, shape (N, 3)
        Velocity of the centre of mass [m/s].
    D, lam, E : ndarray, shape (N,)
        Integrals of motion along the path (vector formulas).
    force : ndarray, shape (N, 3)
        Total contact force at the contact point [N].
    solver_message : str
        The integrator's final message.
    nfev : int
        Number of right-hand-side evaluations the integrator needed.

    See Also
    --------
    simulate : Makes a trajectory of the rolling top.
    ttlib.sliding.SlidingTrajectory : The sliding top's trajectory.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.simulation import simulate
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.2, 21))
    >>> traj.theta.shape, traj.omega.shape, traj.force.shape
    ((21,), (21, 3), (21, 3))
    >>> bool(np.allclose(traj.com[:, 2], top.R * (1 - top.alpha * traj.e3[:, 2])))
    True
    """

    t: NDArray
    theta: NDArray
    phi: NDArray
    psi: NDArray
    theta_dot: NDArray
    phi_dot: NDArray
    omega3: NDArray
    omega: NDArray
    e3: NDArray
    com: NDArray
    com_velocity: NDArray
    D: NDArray
    lam: NDArray
    E: NDArray
    force: NDArray
    solver_message: str = field(default="", compare=False)
    nfev: int = field(default=0, compare=False)

    @property
    def contact_point(self) -> NDArray:
        r"""Position of the contact point :math:`s + a` [m], shape (N, 3); its z is 0.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`s + a` [m], :math:`a = R(\alpha\hat 3 - \hat z)`.

        Examples
        --------
        >>> import numpy as np
        >>> from ttlib.simulation import simulate
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> bool(np.abs(traj.contact_point[:, 2]).max() < 1e-15)
        True
        """
        return self.com + self._a

    @property
    def _a(self) -> NDArray:
        R_alpha_e3 = self._R * self._alpha * self.e3
        return R_alpha_e3 - self._R * np.array([0.0, 0.0, 1.0])

    @property
    def contact_velocity(self) -> NDArray:
        r"""Velocity of the material point at the contact, :math:`v_{CM} + \omega\times a`.

        Returns
        -------
        ndarray, shape (N, 3)
            [m/s]; zero to rounding for a rolling motion.
        """
        return self.com_velocity + np.cross(self.omega, self._a)

    @property
    def normal_force(self) -> NDArray:
        """Vertical component of the contact force, the normal force.

        Returns
        -------
        ndarray, shape (N,)
            :math:`F_z` [N].
        """
        return self.force[:, 2]

    @property
    def tangential_force(self) -> NDArray:
        """Horizontal part of the contact force, the friction.

        Returns
        -------
        ndarray, shape (N, 2)
            :math:`(F_x, F_y)` [N].
        """
        return self.force[:, :2]

    def relative_drift(self) -> dict[str, NDArray]:
        r"""Drift of the integrals from their initial values, relative to their natural scales.

        :math:`|D(t)-D(0)|/L_0`, :math:`|\lambda(t)-\lambda(0)|/L_0` with
        :math:`L_0 = \max(|D(0)|, |\lambda(0)|, I_3|\omega(0)|_\infty)` (in kg m²/s,
        computed as :math:`I_3` times the largest initial angular velocity
        component), and :math:`|E(t)-E(0)|/E(0)`.

        Returns
        -------
        dict
            ``{"D": ..., "lam": ..., "E": ...}``, arrays of shape (N,) [-].

        Examples
        --------
        The integrals are conserved to the integration tolerance:

        >>> import numpy as np
        >>> from ttlib.simulation import simulate
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.2, 21))
        >>> all(bool(v.max() < 1e-12) for v in traj.relative_drift().values())
        True
        """
        scale = max(abs(self.D[0]), abs(self.lam[0]), self._I3 * np.abs(self.omega[0]).max())
        if scale == 0.0:
            scale = 1.0
        return {"D": np.abs(self.D - self.D[0]) / scale,
                "lam": np.abs(self.lam - self.lam[0]) / scale,
                "E": np.abs(self.E - self.E[0]) / abs(self.E[0])}

    def nutation_count(self) -> int:
        r"""Count the complete nutation periods seen in the samples.

        Returns
        -------
        int
            The number of interior local maxima of the sampled θ(t) minus
            one, at least 0.

        Examples
        --------
        Half a second of a nutation of period 0.1405 s (started at a
        maximum, which is not interior):

        >>> import numpy as np
        >>> from ttlib.simulation import simulate
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> traj.nutation_count()
        2
        """
        d = np.diff(self.theta)
        return max(int(np.sum((d[:-1] > 0) & (d[1:] <= 0))) - 1, 0)

    def path_contact_velocity(self) -> NDArray:
        r"""Contact-point velocity from the *sampled* centre-of-mass path.

        :math:`v_A = \dot s + \omega\times a` with :math:`\dot s` from second-order
        finite differences of :attr:`com` (``numpy.gradient``): an independent
        check of the rolling condition, accurate to :math:`O(\Delta t^2)`.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`v_A` [m/s]; small (of the order of the sampling error)
            for a rolling motion.

        Examples
        --------
        The sampled path rolls: :math:`|v_A|` is a tiny fraction of the speed
        of the centre of mass.

        >>> import numpy as np
        >>> from ttlib.simulation import simulate
        >>> from ttlib.top import DEFAULT_TOP as top
        >>> traj = simulate(top, [0.5, 0.0, 0.0, 0.0, 5.0, 30.0], np.linspace(0.0, 0.5, 201))
        >>> v_A = traj.path_contact_velocity()[2:-2]
        >>> bool(np.abs(v_A).max() < 1e-3 * np.abs(traj.com_velocity).max())
        True
        """
        v = np.gradient(self.com, self.t, axis=0, edge_order=2)
        return v + np.cross(self.omega, self._a)

    # set by the simulation functions (geometry needed by the derived properties)
    _R: float = field(default=np.nan, repr=False, compare=False)
    _alpha: float = field(default=np.nan, repr=False, compare=False)
    _I3: float = field(default=np.nan, repr=False, compare=False)
