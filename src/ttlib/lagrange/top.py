r"""The Lagrange top as one object: its parameters, and the functions of :mod:`ttlib.lagrange` as methods.

The top floor of :mod:`ttlib.lagrange`: it imports the modules below it, none of
which imports it (they take any object with the attributes ``I1``, ``I3``, ``Mgl``).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..validation import check_real
from . import elliptic as _elliptic
from . import equations as _equations
from . import integrals as _integrals
from . import special as _special

__all__ = ["LagrangeTop"]


@dataclass(frozen=True)
class LagrangeTop:
    r"""A heavy symmetric top with a fixed point on its axis (the Lagrange top).

    The parameter record, with the functions of the modules of :mod:`ttlib.lagrange`
    as its methods: ``top.integrals(...)`` is
    ``ttlib.lagrange.integrals.integrals(top, ...)``, and so on.

    Parameters
    ----------
    I1 : float
        Moment of inertia about a transverse axis through the fixed point
        [kg m²], ``I1 > 0``.
    I3 : float
        Moment of inertia about the symmetry axis [kg m²], ``0 < I3 <= 2 I1``.
    Mgl : float
        Mass times g times the signed distance of the centre of mass from the
        pivot along :math:`\hat 3` [J]; any finite real: ``Mgl > 0`` standing,
        ``Mgl < 0`` hanging, ``0`` free symmetric top.

    Raises
    ------
    ValueError
        If a parameter is not a finite real number or breaks its condition;
        the message names the parameter.
    """

    I1: float
    I3: float
    Mgl: float

    def __post_init__(self) -> None:
        for name in ("I1", "I3", "Mgl"):
            object.__setattr__(self, name, check_real(name, getattr(self, name)))
        for name in ("I1", "I3"):
            if getattr(self, name) <= 0.0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        if self.I3 > 2.0 * self.I1:
            raise ValueError(
                f"I3 must not exceed 2*I1 (no axisymmetric body has I3 > 2 I1), "
                f"got I3={self.I3!r}, I1={self.I1!r}")

    # elliptic
    nutation_period = _elliptic.nutation_period
    precession_per_period = _elliptic.precession_per_period
    exact_motion = _elliptic.exact_motion

    # equations
    euler_rhs = _equations.euler_rhs
    vector_rhs = _equations.vector_rhs
    simulate = _equations.simulate

    # integrals
    integrals = _integrals.integrals
    vector_integrals = _integrals.vector_integrals
    effective_potential = _integrals.effective_potential
    cubic = _integrals.cubic
    turning_points = _integrals.turning_points

    # special
    nutation_kind = _special.nutation_kind
    vertical_rotation = _special.vertical_rotation
    critical_spin = _special.critical_spin
    sleeping_top_stable = _special.sleeping_top_stable
    planar_pendulum = _special.planar_pendulum
    spherical_pendulum = _special.spherical_pendulum
    precession_rates = _special.precession_rates
    steady_precession = _special.steady_precession
