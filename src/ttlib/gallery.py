r"""The letters of the paper's phase-space figure as real motions of a real top.

Glad, Petersson and Rauch-Wojciechowski's Fig. 3 marks the special motions on the
minimal surface and above it with letters:

==  ====================================================================
a   nutation with waves (φ̇ keeps its sign)
b   nutation with cusps (φ̇ = 0 at a turning latitude)
c   nutation with loops (φ̇ changes sign)
d   precession, θ ≡ θ0 (every point of the minimal surface)
e   vertical rotation at θ = 0 (a line on the minimal surface)
h   vertical rotation at θ = π (a line on the minimal surface)
f   spherical-pendulum type, D = 0 (above the line D = 0)
g   planar-pendulum type, D = λ = 0 (above the point D = λ = 0)
==  ====================================================================

:func:`letter_points` chooses one triple (D, λ, E) per letter for a given top,
computed from the atlas (the minimal surface, the cusp surface, the vertical
rotations); :func:`realise` integrates the motion that has it and measures
what the letter claims.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from . import atlas as A
from . import separation as S
from .simulation import Trajectory, axis_turning_times, simulate

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["LETTERS", "letter_points", "Realisation", "realise"]

#: letter -> (kind expected from :func:`ttlib.atlas.classify`, description), both str
LETTERS: dict[str, tuple[str, str]] = {
    "a": ("waves", "nutation with waves"),
    "b": ("cusps", "nutation with cusps"),
    "c": ("loops", "nutation with loops"),
    "d": ("precession", "precession"),
    "e": ("vertical rotation", "vertical rotation at theta = 0"),
    "h": ("vertical rotation", "vertical rotation at theta = pi"),
    "f": ("waves", "spherical-pendulum type, D = 0"),
    "g": ("planar", "planar-pendulum type, D = lambda = 0"),
}


def letter_points(top: "TippeTop", D0: float | None = None, lam0: float | None = None
                  ) -> dict[str, tuple[float, float, float]]:
    r"""One triple (D [kg m²/s], λ [kg m²/s], E [J]) per letter of :data:`LETTERS`.

    a, b, c, d share (D0, λ0) (by default a slow motion,
    :math:`\lambda_0 = 0.2\sqrt{I_3 mgR}`, :math:`D_0 = -2r_0\lambda_0` with :math:`r_0` the
    ratio of the θ = 0 rotations, where the cusp latitude lies far from the
    precession latitude, so that the three nutations differ visibly): d at :math:`E_{\min}`, b at the cusp energy
    :math:`E_c`, a at :math:`E_{\min} + \tfrac12(E_c - E_{\min})`, c at
    :math:`E_{\min} + 2(E_c - E_{\min})`.  e has λ0 on the θ = 0 line; h has
    :math:`2\lambda_c` (:func:`ttlib.atlas.pole_threshold`) on the θ = π line, so both
    lie on the minimal surface; f has D = 0, λ = λ0 and
    :math:`E = E_{\min} + 0.1\,mgR`; g has D = λ = 0 and :math:`E = mgR` (a swing
    between θ = 0 and the latitude where the centre of mass is at height R).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D0 : float, optional
        Routh's integral of the letters a–d [kg m²/s]; default
        :math:`-2r_0\lambda_0`.
    lam0 : float, optional
        Jellett's integral of the letters a–f [kg m²/s]; default
        :math:`0.2\sqrt{I_3 mgR}`.

    Returns
    -------
    dict
        Letter -> ``(D [kg m²/s], lam [kg m²/s], E [J])``, the keys of
        :data:`LETTERS`.

    Raises
    ------
    ValueError
        If (D0, λ0) has no cusp latitude (the letters b and c need one).

    See Also
    --------
    realise : The motion of a triple.

    Examples
    --------
    The precession d lies below the nutations a < b < c of the same (D, λ):

    >>> from ttlib.top import DEFAULT_TOP as top
    >>> pts = letter_points(top)
    >>> sorted(pts) == sorted(LETTERS)
    True
    >>> pts["d"][2] < pts["a"][2] < pts["b"][2] < pts["c"][2]
    True
    >>> round(pts["g"][2] / top.mgR, 12)
    1.0
    """
    scale = np.sqrt(top.I3 * top.mgR)
    r0 = S.vertical_ratio(top, 1)
    lam0 = 0.2 * scale if lam0 is None else float(lam0)
    D0 = -2.0 * r0 * lam0 if D0 is None else float(D0)
    E_min, _ = A.minimal_surface(top, D0, lam0)
    cusp = A.cusp_surface(top, D0, lam0)
    if not cusp.exists:
        raise ValueError(f"(D0, lam0) = ({D0:.6g}, {lam0:.6g}) has no latitude with phi_dot = 0: "
                         "choose -lam0/D0 between h(1) and h(-1)")
    E_min, E_c = float(E_min), float(cusp.E)
    gap = E_c - E_min
    vr0 = A.vertical_rotations(top, 1, lam0)
    lam_h = -2.0 * A.pole_threshold(top, -1) * np.sign(lam0)
    vrpi = A.vertical_rotations(top, -1, lam_h)
    E_f, _ = A.minimal_surface(top, 0.0, lam0)
    return {
        "a": (D0, lam0, E_min + 0.5 * gap),
        "b": (D0, lam0, E_c),
        "c": (D0, lam0, E_min + 2.0 * gap),
        "d": (D0, lam0, E_min),
        "e": (float(vr0.D), lam0, float(vr0.E)),
        "h": (float(vrpi.D), float(lam_h), float(vrpi.E)),
        "f": (0.0, lam0, float(E_f) + 0.1 * top.mgR),
        "g": (0.0, 0.0, top.mgR),
    }


@dataclass(frozen=True)
class Realisation:
    """A triple of the atlas, classified, integrated and measured.

    Attributes
    ----------
    D, lam, E : float
        The integrals [kg m²/s, kg m²/s, J].
    kind, family, at : str
        :func:`ttlib.atlas.classify`'s verdict.
    theta1, theta2 : float
        Turning latitudes [rad] from the separation equation.
    trajectory : Trajectory
        The rolling motion, started at a turning latitude with θ̇ = 0 (at θ_min
        for a precession, at the pole for a vertical rotation).
    period_quadrature, period_simulated : float or None
        Nutation period [s] by quadrature (:func:`ttlib.separation.nutation_period`)
        and from successive minima of θ(t) in the simulation (event finder);
        None for precessions and vertical rotations.
    theta_range : tuple of float
        (min θ, max θ) of the simulated trajectory [rad].
    phi_dot_at_turning : tuple of float
        φ̇ at θ1 and θ2 [rad/s] from the separation formula (0 at a pole).

    See Also
    --------
    realise : Makes a realisation.
    """

    D: float
    lam: float
    E: float
    kind: str
    family: str
    at: str
    theta1: float
    theta2: float
    trajectory: Trajectory
    period_quadrature: float | None
    period_simulated: float | None
    theta_range: tuple[float, float]
    phi_dot_at_turning: tuple[float, float]


def _phi_dot(top, theta, D, lam):
    if theta in (0.0, np.pi):
        return 0.0
    return float(S.rates(top, theta, D, lam)[1])


def realise(top: "TippeTop", D: float, lam: float, E: float, *, periods: float = 2.0,
            samples: int = 600, duration: float | None = None) -> Realisation:
    r"""Classify (D, λ, E), integrate its rolling motion and measure it.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : float
        Routh's and Jellett's integrals [kg m²/s].
    E : float
        Energy [J], on or above the minimal surface.
    periods : float, optional
        Length of the integration in nutation periods (in periods of φ for a
        precession, in 2π/ω3 for a vertical rotation), unless ``duration`` [s]
        is given; default 2.
    samples : int, optional
        Number of output times, at least 2; default 600.
    duration : float, optional
        Length of the integration [s], instead of ``periods``.

    Returns
    -------
    Realisation
        The classification, the trajectory and its measurements.

    Raises
    ------
    ValueError
        Below the minimal surface (from :func:`ttlib.atlas.classify`), if
        ``periods`` is not positive or ``samples`` is less than 2.

    See Also
    --------
    letter_points : The triples of the paper's letters.

    Examples
    --------
    The nutation a: the nutation period by quadrature agrees with the
    spacing of the simulated turning points, and the simulation stays between
    the turning latitudes of the separation equation:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> r = realise(top, *letter_points(top)["a"], periods=1.0, samples=50)
    >>> r.kind, round(r.period_quadrature, 6)
    ('waves', 0.322031)
    >>> bool(np.isclose(r.period_simulated, r.period_quadrature, rtol=1e-9))
    True
    >>> bool(np.allclose(r.theta_range, (r.theta1, r.theta2), atol=1e-3))
    True
    """
    if not periods > 0:
        raise ValueError(f"periods must be positive, got {periods!r}")
    if int(samples) < 2:
        raise ValueError(f"samples must be at least 2, got {samples!r}")
    c = A.classify(top, D, lam, E)
    kind, family, at = str(c.kind), str(c.family), str(c.at)
    th1, th2 = float(c.theta1), float(c.theta2)
    T_quad = None
    if kind == "vertical rotation":
        w3 = D / (top.I3 * np.sqrt(S.routh_d(top, 1.0 if th1 == 0.0 else -1.0)))
        y0 = np.array([th1, 0.0, 0.0, 0.0, 0.0, w3])
        base = 2 * np.pi / max(abs(w3), 1e-300)
    elif kind == "precession":
        y0 = S.state_from_integrals(top, D, lam, E, th1)
        y0[3] = 0.0
        base = 2 * np.pi / max(abs(y0[4]), 1e-300)
    else:
        start = th1 if th1 > 0.0 else th2
        if start in (0.0, np.pi):            # a rotation through both poles (planar, high energy)
            start = 0.5 * (th1 + th2)
        y0 = S.state_from_integrals(top, D, lam, E, start)
        if start in (th1, th2):
            y0[3] = 0.0
        T_quad = S.nutation_period(top, D, lam, E)
        base = T_quad
    t_end = float(duration) if duration is not None else periods * base
    traj = simulate(top, y0, np.linspace(0.0, t_end, int(samples)))
    T_sim = None
    if T_quad is not None:
        ev = axis_turning_times(top, y0, max(t_end, 2.2 * T_quad), which="max" if y0[0] == th2 else "min")
        if ev.size >= 2:
            T_sim = float(np.mean(np.diff(ev)))
    return Realisation(D=float(D), lam=float(lam), E=float(E), kind=kind, family=family, at=at,
                       theta1=th1, theta2=th2, trajectory=traj, period_quadrature=T_quad,
                       period_simulated=T_sim,
                       theta_range=(float(traj.theta.min()), float(traj.theta.max())),
                       phi_dot_at_turning=(_phi_dot(top, th1, D, lam), _phi_dot(top, th2, D, lam)))
