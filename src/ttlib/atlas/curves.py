r"""The special curves of the atlas: the vertical rotations at the poles (with the spin above
which they lie on the minimal surface), the cusp surface that separates waves from loops, and
the curves D = 0, λ = 0 of the minimal surface."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import potential as P
from ..integrals import routh_d
from ..potential import dV_dtheta, h_ratio
from ..validation import check_finite
from .surface import minimal_surface

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = [
    "pole_coefficient", "pole_curvature", "pole_threshold", "VerticalRotations", "vertical_rotations", "CuspSurface",
    "cusp_surface", "Curve", "special_curves",
]


# ----------------------------------------------------------------------------- the vertical rotations
def pole_curvature(top: "TippeTop", pole: int, lam: ArrayLike) -> NDArray:
    r""":math:`\partial^2 V/\partial\theta^2` at the pole on its vertical-rotation line [J/rad²], vectorised over λ.

    On the line :math:`D = r_\pm\lambda` (:func:`ttlib.separation.vertical_ratio`)
    V is finite and even in the distance from the pole, and it is a sum of
    gravity and a part quadratic in λ:
    :math:`V''(\text{pole}) = \pm\alpha mgR + \lambda^2 K_\pm`, with
    :math:`K_\pm = \partial^2_\theta[V(\cdot, r_\pm, 1) - U]` at the pole, computed here by
    Richardson extrapolation of :math:`V'(\theta)/(\theta - \theta_{\rm pole})`
    (the complex-step V' of the stable N form; relative error ~1e-10).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.
    lam : array_like
        Jellett's λ [kg m²/s].

    Returns
    -------
    ndarray
        :math:`V''` at the pole [J/rad²], the shape of ``lam``.

    Raises
    ------
    ValueError
        If ``lam`` is not finite, ``pole`` is not ±1, or α = 1 at θ = 0 (no ratio line).
    """
    lam = check_finite("lam", lam)
    r = P.vertical_ratio(top, pole)
    if not np.isfinite(r):
        raise ValueError("alpha = 1: the vertical rotation at theta = 0 has lam = 0; no ratio line")
    return pole * top.alpha * top.mgR + lam**2 * pole_coefficient(top, pole)


@lru_cache(maxsize=64)
def pole_coefficient(top: "TippeTop", pole: int) -> float:
    r"""The coefficient :math:`K_\pm` of :math:`\lambda^2` in :math:`V''(\text{pole})` on the vertical-rotation line (cached).

    :math:`K_\pm = \partial^2_\theta[V(\cdot, r_\pm, 1) - U]` at the pole, by two Richardson
    steps on :math:`V'(\theta)/(\theta - \theta_{\rm pole})` (see :func:`pole_curvature`).

    Parameters
    ----------
    top : TippeTop
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.

    Returns
    -------
    float
        :math:`K_\pm` [1/(kg m² rad²)].

    Raises
    ------
    ValueError
        If ``pole`` is not ±1.
    """
    r = P.vertical_ratio(top, pole)
    th0 = 0.0 if pole == 1 else np.pi

    def slope(h):
        th = th0 + pole * h
        kinetic = dV_dtheta(top, th, r, 1.0) - top.mgR * top.alpha * np.sin(th)
        return float(kinetic / (pole * h))
    # slope(h) = K + c1 h^2 + c2 h^4 + ...: two Richardson steps remove the h^2 and h^4 terms
    h = 2e-3
    return (64 * slope(h / 4) - 20 * slope(h / 2) + slope(h)) / 45


def pole_threshold(top: "TippeTop", pole: int) -> float:
    r"""The |λ| above which the vertical rotation at the pole is a minimum of V [kg m²/s].

    :math:`\lambda_c^2 = -(\pm\alpha mgR)/K_\pm` (:func:`pole_curvature`): 0 if the
    pole is a minimum for every spin (θ = 0 for a tippe top), ``inf`` if for none.
    Above it the vertical rotation lies on the minimal surface (the pole is then
    the global minimum: V has a single well, see the atlas chapter); below it, its
    energy V(pole) lies *above* the surface, on the boundary of the nutations that
    reach the pole — an energetically unstable vertical spin.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.

    Returns
    -------
    float
        :math:`\lambda_c` [kg m²/s], 0 or ``inf`` in the limiting cases.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> pole_threshold(top, 1)                          # the upright spin: a minimum for every lambda
    0.0
    >>> lc = pole_threshold(top, -1)
    >>> bool(abs(pole_curvature(top, -1, lc)) < 1e-9 * top.mgR)   # V'' changes sign there
    True
    """
    K = pole_coefficient(top, pole)
    grav = pole * top.alpha * top.mgR
    if grav >= 0 and K >= 0:
        return 0.0
    if grav < 0 and K > 0:
        return float(np.sqrt(-grav / K))
    return float("inf")          # K < 0: the spin destabilises; no admissible top found with it


@dataclass(frozen=True)
class VerticalRotations:
    """Vertical rotations at one pole along its line D = r λ (arrays over λ).

    Attributes
    ----------
    pole : int
        +1 (θ = 0) or −1 (θ = π).
    D, lam : ndarray
        The integrals [kg m²/s].
    omega3 : ndarray
        The spin [rad/s], :math:`\\omega_3 = D/(I_3\\sqrt{d(\\pm1)})`.
    E : ndarray
        The energy V(pole) [J].
    on_surface : ndarray of bool
        Whether the pole is the minimum of V (|λ| ≥ :func:`pole_threshold`), i.e. the
        vertical rotation is a point of the minimal surface.
    """

    pole: int
    D: NDArray
    lam: NDArray
    omega3: NDArray
    E: NDArray
    on_surface: NDArray


def vertical_rotations(top: "TippeTop", pole: int, lam: ArrayLike) -> VerticalRotations:
    r"""The vertical rotations at θ = 0 (``pole=+1``) or θ = π (``pole=-1``) with Jellett's λ = ``lam``.

    :math:`D = r_\pm\lambda` (:func:`ttlib.potential.vertical_ratio`),
    :math:`\omega_3 = D/(I_3\sqrt{d(\pm1)})`, energy V(pole).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.
    lam : array_like
        Jellett's λ [kg m²/s], any shape.

    Returns
    -------
    VerticalRotations
        Arrays of the shape of ``lam``.

    Raises
    ------
    ValueError
        If ``lam`` is not finite, ``pole`` is not ±1, or α = 1 at θ = 0 (no ratio line).

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> vr = vertical_rotations(top, -1, 1e-3)
    >>> round(float(vr.omega3), 6), bool(abs(vr.E - 0.5 * top.I3 * vr.omega3**2 - top.mgR * (1 + top.alpha)) < 1e-15)
    (-240.384615, True)
    """
    lam = np.asarray(check_finite("lam", lam), dtype=float)
    r = P.vertical_ratio(top, pole)
    if not np.isfinite(r):
        raise ValueError("alpha = 1: the vertical rotation at theta = 0 has lam = 0; no ratio line")
    D = r * lam
    E = P.V_theta(top, np.full(lam.shape, 0.0 if pole == 1 else np.pi), D, lam)
    w3 = D / (top.I3 * np.sqrt(routh_d(top, float(pole))))
    return VerticalRotations(pole=pole, D=D, lam=lam, omega3=w3, E=np.asarray(E),
                             on_surface=np.abs(lam) >= pole_threshold(top, pole))


# ----------------------------------------------------------------------------- the cusp surface


@dataclass(frozen=True)
class CuspSurface:
    """Where φ̇ vanishes at a turning latitude: the surface that separates waves from loops.

    Attributes
    ----------
    exists : ndarray of bool
        Whether some latitude has φ̇ = 0 for this (D, λ): :math:`-\\lambda/D \\in [h(1), h(-1)]`.
    theta : ndarray
        The cusp latitude θc [rad], root of :math:`\\lambda + h(\\cos\\theta_c)D = 0`; NaN where
        ``exists`` is False (no such latitude).
    E : ndarray
        The cusp energy :math:`V(\\cos\\theta_c, D, \\lambda)` [J]; ``inf`` where ``exists`` is False
        (no energy gives cusps).
    at : ndarray of str
        ``"theta1"`` if θc lies above the precession latitude (θc < θ_min: the cusps
        sit on the upper turning circle), ``"theta2"`` if below; ``""`` where none.
    """

    exists: NDArray
    theta: NDArray
    E: NDArray
    at: NDArray


def cusp_surface(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> CuspSurface:
    r"""The cusp energy :math:`E_c(D, \lambda)`, vectorised: waves for :math:`E_{\min} < E < E_c`, loops above.

    At :math:`E = E_c` the turning latitude θc has :math:`\dot\theta = \dot\varphi = 0`
    (cusps).  Below :math:`E_c` the band :math:`[\theta_1, \theta_2]` does not reach θc and
    φ̇ keeps its sign; above, it contains θc and φ̇ changes sign (loops).  Since h
    is monotone, θc is unique; it is found by ``brentq``-type bracketing
    (``scipy.optimize.elementwise.find_root``) in z.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.

    Returns
    -------
    CuspSurface
        Arrays of the broadcast shape.

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.
    """
    from scipy.optimize import elementwise

    D, lam = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam))
    h_top, h_bottom = float(h_ratio(top, 1.0)), float(h_ratio(top, -1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        target = np.where(D != 0, -lam / np.where(D != 0, D, 1.0), np.inf)
    exists = (D != 0) & (target >= h_top) & (target <= h_bottom)
    theta = np.full(D.shape, np.nan)
    E = np.full(D.shape, np.inf)
    at = np.full(D.shape, "", dtype=object)
    if np.any(exists):
        tg = target[exists]
        res = elementwise.find_root(lambda z, t: h_ratio(top, z) - t,
                                    (np.full(tg.shape, -1.0), np.full(tg.shape, 1.0)), args=(tg,),
                                    tolerances=dict(xatol=4 * np.finfo(float).eps, xrtol=0.0))
        zc = np.clip(res.x, -1.0, 1.0)
        thc = np.arccos(zc)
        theta[exists] = thc
        E[exists] = P.V_theta(top, thc, D[exists], lam[exists])
        _, th_min = minimal_surface(top, D[exists], lam[exists])
        at[exists] = np.where(thc < th_min, "theta1", "theta2")
    return CuspSurface(exists=exists[()], theta=theta[()], E=E[()], at=at[()] if at.ndim else at)


# ----------------------------------------------------------------------------- the special curves
@dataclass(frozen=True)
class Curve:
    """A curve of the atlas: points (D, λ, E) with the precession latitude θ (arrays of one length).

    Attributes
    ----------
    name : str
        The key of :func:`special_curves`, e.g. ``"theta = 0"``.
    D, lam : ndarray, shape (n,)
        Routh's and Jellett's integrals [kg m²/s].
    E : ndarray, shape (n,)
        Energy [J].
    theta : ndarray, shape (n,)
        Latitude θ of the precession (or vertical rotation) [rad].
    """

    name: str
    D: NDArray
    lam: NDArray
    E: NDArray
    theta: NDArray


def special_curves(top: "TippeTop", D_max: float, lam_max: float, n: int = 201) -> dict[str, Curve]:
    r"""The special curves of the minimal surface inside :math:`|D| \le D_{\max}`, :math:`|\lambda| \le \lambda_{\max}`.

    Returns a dict with

    * ``"theta = 0"``, ``"theta = pi"``: the vertical rotations lying on the
      surface (on the lines :math:`D = r_\pm\lambda`, for θ = π only where
      :math:`|\lambda| \ge \lambda_c`, :func:`pole_threshold`);
    * ``"theta = pi, above"``: the slower inverted vertical rotations, whose energy
      V(π) lies above the surface (each is the unstable end point of nutations
      that reach θ = π);
    * ``"D = 0"`` (spherical-pendulum type) and ``"lambda = 0"``: the minimal
      surface along the two axes;
    * ``"D = lambda = 0"``: the single point :math:`E = mgR(1-\alpha)`, θ = 0.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D_max, lam_max : float
        Half-widths of the (D, λ) window [kg m²/s], positive.
    n : int
        Number of samples along each line (≥ 3).

    Returns
    -------
    dict of str to Curve
        The curves above, by name.

    Raises
    ------
    ValueError
        If ``D_max`` or ``lam_max`` is not positive and finite, or ``n < 3``.
    """
    if not (np.isfinite(D_max) and D_max > 0):
        raise ValueError(f"D_max must be positive and finite, got {D_max!r}")
    if not (np.isfinite(lam_max) and lam_max > 0):
        raise ValueError(f"lam_max must be positive and finite, got {lam_max!r}")
    if int(n) < 3:
        raise ValueError(f"n must be at least 3, got {n!r}")
    out: dict[str, Curve] = {}
    for pole, name in ((1, "theta = 0"), (-1, "theta = pi")):
        r = P.vertical_ratio(top, pole)
        lim = min(lam_max, D_max / abs(r)) if np.isfinite(r) else 0.0
        vr = vertical_rotations(top, pole, lim * (np.arange(int(n)) - (int(n) - 1) / 2) / ((int(n) - 1) / 2))
        th = np.full(vr.lam.shape, 0.0 if pole == 1 else np.pi)
        on = vr.on_surface
        out[name] = Curve(name, vr.D[on], vr.lam[on], vr.E[on], th[on])
        if pole == -1:
            out[name + ", above"] = Curve(name + ", above", vr.D[~on], vr.lam[~on], vr.E[~on], th[~on])
    # symmetric samples with an exact 0 in the middle for odd n
    unit = (np.arange(int(n)) - (int(n) - 1) / 2) / ((int(n) - 1) / 2)
    lam = lam_max * unit
    E, th = minimal_surface(top, np.zeros_like(lam), lam)
    out["D = 0"] = Curve("D = 0", np.zeros_like(lam), lam, E, th)
    D = D_max * unit
    E, th = minimal_surface(top, D, np.zeros_like(D))
    out["lambda = 0"] = Curve("lambda = 0", D, np.zeros_like(D), E, th)
    E0, th0 = minimal_surface(top, 0.0, 0.0)
    out["D = lambda = 0"] = Curve("D = lambda = 0", np.zeros(1), np.zeros(1), np.atleast_1d(E0), np.atleast_1d(th0))
    return out
