r"""The model's parameters: :class:`TippeTop`, an immutable, validated record.

The tippe top is a sphere of mass :math:`m` and radius :math:`R` whose centre
of mass lies on the symmetry axis at distance :math:`\alpha R` from the
geometric centre; :math:`I_1 = I_2` and :math:`I_3` are its principal moments
of inertia about the centre of mass.  All quantities are in SI units.

The methods of :class:`TippeTop` are thin wrappers: the physics lives in the
modules named after what they hold (:mod:`ttlib.equations`,
:mod:`ttlib.integrals`, :mod:`ttlib.simulation`, :mod:`ttlib.sliding`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from numpy.typing import ArrayLike, NDArray

    from .atlas import Classification, CuspSurface
    from .friction import FrictionNeed
    from .simulation import Trajectory
    from .sliding import SlidingTrajectory

__all__ = ["TippeTop", "DEFAULT_TOP"]


def _check_real(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


@dataclass(frozen=True)
class TippeTop:
    r"""An axially symmetric sphere with shifted centre of mass, rolling on a plane.

    Parameters
    ----------
    m : float
        Mass [kg], ``m > 0``.
    R : float
        Radius of the sphere [m], ``R > 0``.
    alpha : float
        Offset of the centre of mass from the geometric centre, in units of
        ``R`` [-], ``alpha > 0``.  The paper's tippe top has
        ``0 < alpha < 1``; ``alpha >= 1`` describes a top on a rounded peg
        and is allowed.
    I1 : float
        Moment of inertia about a transverse principal axis through the
        centre of mass [kg m²], ``I1 > 0``.
    I3 : float
        Moment of inertia about the symmetry axis [kg m²], ``0 < I3 <= 2 I1``
        (the triangle inequality for the principal moments of an
        axisymmetric body).
    g : float, optional
        Gravitational acceleration [m/s²], ``g >= 0``; default 9.81.

    Raises
    ------
    ValueError
        If a parameter is not a finite real number or breaks its condition;
        the message names the parameter.

    Examples
    --------
    >>> top = TippeTop(m=0.02, R=0.02, alpha=0.3, I1=0.94 * 0.4 * 0.02 * 0.02**2,
    ...                I3=0.4 * 0.02 * 0.02**2)
    >>> round(top.beta, 12), round(top.gamma, 12)
    (2.5, 0.94)
    """

    m: float
    R: float
    alpha: float
    I1: float
    I3: float
    g: float = 9.81

    def __post_init__(self) -> None:
        for name in ("m", "R", "alpha", "I1", "I3", "g"):
            object.__setattr__(self, name, _check_real(name, getattr(self, name)))
        for name in ("m", "R", "alpha", "I1", "I3"):
            if getattr(self, name) <= 0.0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        if self.g < 0.0:
            raise ValueError(f"g must be non-negative, got {self.g!r}")
        if self.I3 > 2.0 * self.I1:
            raise ValueError(
                f"I3 must not exceed 2*I1 (no axisymmetric body has I3 > 2 I1), "
                f"got I3={self.I3!r}, I1={self.I1!r}")

    # ------------------------------------------------------------------ derived
    @property
    def gamma(self) -> float:
        r""":math:`\gamma = I_1/I_3` [-]."""
        return self.I1 / self.I3

    @property
    def beta(self) -> float:
        r""":math:`\beta = mR^2/I_3` [-]."""
        return self.m * self.R**2 / self.I3

    @property
    def mgR(self) -> float:
        r""":math:`m g R` [J], the energy scale of gravity."""
        return self.m * self.g * self.R

    @classmethod
    def from_ratios(cls, *, m: float, R: float, alpha: float, beta: float, gamma: float,
                    g: float = 9.81) -> "TippeTop":
        r"""Build a top from :math:`\alpha`, :math:`\beta = mR^2/I_3` and :math:`\gamma = I_1/I_3`."""
        beta = _check_real("beta", beta)
        gamma = _check_real("gamma", gamma)
        if beta <= 0.0:
            raise ValueError(f"beta must be positive, got {beta!r}")
        if gamma <= 0.0:
            raise ValueError(f"gamma must be positive, got {gamma!r}")
        I3 = m * R**2 / beta
        return cls(m=m, R=R, alpha=alpha, I1=gamma * I3, I3=I3, g=g)

    # --------------------------------------------------------------- equations
    def vector_rhs(self, t: float, y: "ArrayLike") -> "NDArray":
        """Right-hand side of the vector equations; see :func:`ttlib.equations.vector_rhs`."""
        from .equations import vector_rhs
        return vector_rhs(self, t, y)

    def euler_rhs(self, t: float, y: "ArrayLike") -> "NDArray":
        """Right-hand side of the Euler-angle equations; see :func:`ttlib.equations.euler_rhs`."""
        from .equations import euler_rhs
        return euler_rhs(self, t, y)

    def contact_force(self, y: "ArrayLike") -> "NDArray":
        """Contact force that keeps the top rolling; see :func:`ttlib.equations.contact_force`."""
        from .equations import contact_force
        return contact_force(self, y)

    # --------------------------------------------------------------- integrals
    def integrals(self, theta: "ArrayLike", theta_dot: "ArrayLike", phi_dot: "ArrayLike",
                  omega3: "ArrayLike") -> tuple["NDArray", "NDArray", "NDArray"]:
        """Routh's D, Jellett's λ and the energy E; see :func:`ttlib.integrals.integrals`."""
        from .integrals import integrals
        return integrals(self, theta, theta_dot, phi_dot, omega3)

    def vector_integrals(self, y: "ArrayLike") -> tuple["NDArray", "NDArray", "NDArray"]:
        """D, λ, E from a vector state; see :func:`ttlib.integrals.vector_integrals`."""
        from .integrals import vector_integrals
        return vector_integrals(self, y)

    # -------------------------------------------------------------- separation
    def d(self, z: "ArrayLike") -> "NDArray":
        """Routh's d(z); see :func:`ttlib.integrals.routh_d`."""
        from .integrals import routh_d
        return routh_d(self, z)

    def g_coeff(self, z: "ArrayLike") -> "NDArray":
        """The coefficient g(z) of θ̇² in E (``top.g`` is gravity); see :func:`ttlib.separation.g_coeff`."""
        from .separation import g_coeff
        return g_coeff(self, z)

    def V(self, z: "ArrayLike", D: "ArrayLike", lam: "ArrayLike") -> "NDArray":
        """The effective potential V(z, D, λ); see :func:`ttlib.separation.V`."""
        from .separation import V
        return V(self, z, D, lam)

    def turning_points(self, D, lam, E, theta0=None):
        """θ1 ≤ θ2 of the motion with integrals (D, λ, E); see :func:`ttlib.separation.turning_points`."""
        from .separation import turning_points
        return turning_points(self, D, lam, E, theta0)

    def nutation_period(self, D: float, lam: float, E: float, theta0: float | None = None) -> float:
        """Period of θ(t) by quadrature; see :func:`ttlib.separation.nutation_period`."""
        from .separation import nutation_period
        return nutation_period(self, D, lam, E, theta0)

    def precession_per_period(self, D: float, lam: float, E: float, theta0: float | None = None):
        """Advance of φ and ψ per nutation period; see :func:`ttlib.separation.precession_per_period`."""
        from .separation import precession_per_period
        return precession_per_period(self, D, lam, E, theta0)

    def state_from_integrals(self, D: float, lam: float, E: float, theta: float, sign: int = 1):
        """An Euler state with integrals (D, λ, E) at θ; see :func:`ttlib.separation.state_from_integrals`."""
        from .separation import state_from_integrals
        return state_from_integrals(self, D, lam, E, theta, sign)

    def motion_from_integrals(self, D: float, lam: float, E: float, t, **kwargs):
        """θ(t), φ(t), ψ(t) by quadrature; see :func:`ttlib.separation.motion_from_integrals`."""
        from .separation import motion_from_integrals
        return motion_from_integrals(self, D, lam, E, t, **kwargs)

    # -------------------------------------------------------------- the atlas
    def minimal_surface(self, D: "ArrayLike", lam: "ArrayLike") -> tuple["NDArray", "NDArray"]:
        """(E_min, θ_min): the minimum of V over θ, broadcasting; see :func:`ttlib.atlas.minimal_surface`."""
        from .atlas import minimal_surface
        return minimal_surface(self, D, lam)

    def classify(self, D: "ArrayLike", lam: "ArrayLike", E: "ArrayLike") -> "Classification":
        """The kind of motion of each triple (D, λ, E); see :func:`ttlib.atlas.classify`."""
        from .atlas import classify
        return classify(self, D, lam, E)

    def cusp_surface(self, D: "ArrayLike", lam: "ArrayLike") -> "CuspSurface":
        """The energy E_c(D, λ) that separates waves from loops; see :func:`ttlib.atlas.cusp_surface`."""
        from .atlas import cusp_surface
        return cusp_surface(self, D, lam)

    def rolling_friction_need(self, D: "ArrayLike", lam: "ArrayLike", E: "ArrayLike",
                              **kwargs) -> "FrictionNeed":
        """Minimum normal force and smallest Coulomb coefficient of the rolling motions (D, λ, E); see :func:`ttlib.friction.friction_need`."""
        from .friction import friction_need
        return friction_need(self, D, lam, E, **kwargs)

    def vertical_spin_threshold(self, pole: int = -1) -> float:
        """Critical spin [rad/s] of the vertical rotation at θ = 0 (pole=+1) or π (pole=-1); see :func:`ttlib.stability.vertical_spin_threshold`."""
        from .stability import vertical_spin_threshold
        return vertical_spin_threshold(self, pole)

    def tumbling_state(self, theta0: float) -> "NDArray":
        """Euler state of the tumbling motion (centre of mass at rest) at θ0; see :func:`ttlib.stability.tumbling_state`."""
        from .stability import tumbling_state
        return tumbling_state(self, theta0)

    def sliding_spin_threshold(self, pole: int = -1) -> float:
        """|λ| at which the sliding top's vertical spin changes stability; see :func:`ttlib.asymptotics.vertical_spin_threshold`."""
        from .asymptotics import vertical_spin_threshold
        return vertical_spin_threshold(self, pole)

    def gliding_free_states(self, theta: "ArrayLike"):
        """φ̇, ω3, λ of the tumbling states at θ; see :func:`ttlib.asymptotics.tumbling_states`."""
        from .asymptotics import tumbling_states
        return tumbling_states(self, theta)

    def asymptotic_inclination(self, lam: "ArrayLike") -> "NDArray":
        """θ of the sliding top's stable asymptotic state; see :func:`ttlib.asymptotics.asymptotic_inclination`."""
        from .asymptotics import asymptotic_inclination
        return asymptotic_inclination(self, lam)

    # -------------------------------------------------------------- simulation
    def simulate(self, y0: "ArrayLike", t_eval: "ArrayLike", **kwargs) -> "Trajectory":
        """Integrate a rolling motion; see :func:`ttlib.simulation.simulate`."""
        from .simulation import simulate
        return simulate(self, y0, t_eval, **kwargs)

    def simulate_sliding(self, y0: "ArrayLike", t_eval: "ArrayLike", mu: float,
                         **kwargs) -> "SlidingTrajectory":
        """Integrate a rolling-and-sliding motion; see :func:`ttlib.sliding.simulate_sliding`."""
        from .sliding import simulate_sliding
        return simulate_sliding(self, y0, t_eval, mu, **kwargs)

    def simulate_inversion(self, t: "ArrayLike", **kwargs) -> "SlidingTrajectory":
        """The inversion from a fast spin near θ = 0; see :func:`ttlib.inversion.simulate_inversion`."""
        from .inversion import simulate_inversion
        return simulate_inversion(self, t, **kwargs)


def _default_top() -> TippeTop:
    m, R = 0.02, 0.02
    I3 = 0.4 * m * R**2
    return TippeTop(m=m, R=R, alpha=0.3, I1=0.94 * I3, I3=I3, g=9.81)


#: The book's default top: m = 0.02 kg, R = 0.02 m, α = 0.3, I3 = 0.4 mR²,
#: I1 = 0.94 I3 (β = 2.5, γ = 0.94), the values used for the simulations in
#: N. Rutstam, SIGMA 8 (2012) 019.  It satisfies 1 − α < γ < 1 + α, the
#: condition under which a tippe top inverts.
DEFAULT_TOP: TippeTop = _default_top()
