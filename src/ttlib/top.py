r"""The model's parameters: :class:`TippeTop`, an immutable, validated record.

The tippe top is a sphere of mass :math:`m` and radius :math:`R` whose centre
of mass lies on the symmetry axis at distance :math:`\alpha R` from the
geometric centre; :math:`I_1 = I_2` and :math:`I_3` are its principal moments
of inertia about the centre of mass.  All quantities are in SI units.

This module is the ground floor of ``ttlib`` and imports nothing of it.
The physics lives in the modules named after what they hold, as functions
that take the top as their first argument, e.g.
``separation.V(top, z, D, lam)`` or ``simulation.simulate(top, y0, t)``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real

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
        r"""Build a top from :math:`\alpha`, :math:`\beta = mR^2/I_3` and :math:`\gamma = I_1/I_3`.

        The moments of inertia are :math:`I_3 = mR^2/\beta` and
        :math:`I_1 = \gamma I_3`; the other parameters are checked by
        :class:`TippeTop` itself.

        Parameters
        ----------
        m : float
            Mass [kg], ``m > 0``.
        R : float
            Radius of the sphere [m], ``R > 0``.
        alpha : float
            Offset of the centre of mass in units of ``R`` [-], ``alpha > 0``.
        beta : float
            :math:`\beta = mR^2/I_3` [-], ``beta > 0``.
        gamma : float
            :math:`\gamma = I_1/I_3` [-], ``gamma >= 1/2`` (from ``I3 <= 2 I1``).
        g : float, optional
            Gravitational acceleration [m/s²], ``g >= 0``; default 9.81.

        Returns
        -------
        TippeTop
            The top with :math:`I_3 = mR^2/\beta`, :math:`I_1 = \gamma I_3`.

        Raises
        ------
        ValueError
            If ``beta`` or ``gamma`` is not a finite real number or not
            positive, or if :class:`TippeTop` rejects the resulting parameters
            (``m``, ``R``, ``alpha`` not finite and positive, ``g < 0``, or
            ``gamma < 1/2``, i.e. ``I3 > 2 I1``).

        Examples
        --------
        The book's default top (:data:`DEFAULT_TOP`) has β = 2.5 and γ = 0.94:

        >>> import math
        >>> top = TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=0.94)
        >>> math.isclose(top.I3, DEFAULT_TOP.I3), math.isclose(top.I1, DEFAULT_TOP.I1)
        (True, True)
        >>> TippeTop.from_ratios(m=0.02, R=0.02, alpha=0.3, beta=2.5, gamma=0.0)
        Traceback (most recent call last):
            ...
        ValueError: gamma must be positive, got 0.0
        """
        beta = _check_real("beta", beta)
        gamma = _check_real("gamma", gamma)
        if beta <= 0.0:
            raise ValueError(f"beta must be positive, got {beta!r}")
        if gamma <= 0.0:
            raise ValueError(f"gamma must be positive, got {gamma!r}")
        I3 = m * R**2 / beta
        return cls(m=m, R=R, alpha=alpha, I1=gamma * I3, I3=I3, g=g)


def _default_top() -> TippeTop:
    m, R = 0.02, 0.02
    I3 = 0.4 * m * R**2
    return TippeTop(m=m, R=R, alpha=0.3, I1=0.94 * I3, I3=I3, g=9.81)


#: The book's default top: m = 0.02 kg, R = 0.02 m, α = 0.3, I3 = 0.4 mR²,
#: I1 = 0.94 I3 (β = 2.5, γ = 0.94), the values for which N. Rutstam, SIGMA 8
#: (2012) 019, draws his Figs. 3–4 (whose λ axis is the book's λ = −L·a/R).
#: It satisfies 1 − α < γ < 1 + α, the
#: condition under which a tippe top inverts.
DEFAULT_TOP: TippeTop = _default_top()
