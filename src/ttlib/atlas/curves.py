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
    "pole_coefficient", "pole_curvature", "pole_local_threshold", "pole_threshold", "VerticalRotations", "vertical_rotations", "CuspSurface",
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


def pole_local_threshold(top: "TippeTop", pole: int) -> float:
    r"""The |λ| above which the vertical rotation at the pole is a (local) minimum of V [kg m²/s].

    :math:`\lambda_c^2 = -(\pm\alpha mgR)/K_\pm` (:func:`pole_curvature`): 0 if the
    pole is a minimum for every spin (θ = 0 for a tippe top), ``inf`` if for none.

    Parameters
    ----------
    top : TippeTop
    pole : {+1, -1}

    Returns
    -------
    float
        :math:`\lambda_c` [kg m²/s].

    Raises
    ------
    ValueError
        If ``pole`` is not ±1, or α = 1 at θ = 0 (the rotation there has λ = 0: no ratio line).

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> lc = pole_local_threshold(top, -1)
    >>> bool(abs(pole_curvature(top, -1, lc)) < 1e-9 * top.mgR)   # V'' changes sign there
    True
    """
    if not np.isfinite(P.vertical_ratio(top, pole)):
        raise ValueError("alpha = 1: the vertical rotation at theta = 0 has lam = 0; no ratio line")
    K = pole_coefficient(top, pole)
    grav = pole * top.alpha * top.mgR
    if grav >= 0 and K >= 0:
        return 0.0
    if grav < 0 and K > 0:
        return float(np.sqrt(-grav / K))
    return float("inf")


@lru_cache(maxsize=64)
def pole_threshold(top: "TippeTop", pole: int) -> float:
    r"""The |λ| from which on the vertical rotation at the pole lies on the minimal surface [kg m²/s].

    Above the local threshold :math:`\lambda_c` (:func:`pole_local_threshold`,
    :math:`\lambda_c^2 = -(\pm\alpha mgR)/K_\pm`) the pole is a local minimum of V.  Where the
    surface does not fold there (V has one well), it is then the global minimum and
    :math:`\lambda_c` is returned.  Where it folds (:mod:`ttlib.atlas.folds`), another well is
    lower just past :math:`\lambda_c`, and the vertical rotation joins the surface only at the
    Maxwell point where both wells have equal energy (:func:`ttlib.atlas.folds.maxwell_threshold`).
    Below the threshold, its energy V(pole) lies *above* the surface.  For the upright pole with
    :math:`\lambda_c = 0`, 0 is returned (whether the upright spin is the global minimum at a
    given λ is ``vertical_rotations(...).on_surface``).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    pole : {+1, -1}
        +1 for θ = 0, −1 for θ = π.

    Returns
    -------
    float
        [kg m²/s], 0 or ``inf`` in the limiting cases.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> pole_threshold(top, 1)                          # the upright spin: a minimum for every lambda
    0.0
    >>> pole_threshold(top, -1) == pole_local_threshold(top, -1)    # no fold: the local threshold
    True
    """
    from .folds import maxwell_threshold

    lc = pole_local_threshold(top, pole)
    if lc == 0.0 or not np.isfinite(lc):
        return lc
    return maxwell_threshold(top, pole, lc)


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
        Whether the pole is the global minimum of V, i.e. the vertical rotation is a point of
        the minimal surface: |λ| ≥ the local threshold (:func:`pole_local_threshold`) and
        V(pole) not above :func:`ttlib.atlas.minimal_surface` (relative 1e-12).  Without folds
        this is |λ| ≥ :func:`pole_threshold`.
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
    E_min, _ = minimal_surface(top, D, lam)
    on = (np.abs(lam) >= pole_local_threshold(top, pole)) & (E <= E_min + 1e-12 * (top.mgR + np.abs(E_min)))
    return VerticalRotations(pole=pole, D=D, lam=lam, omega3=w3, E=np.asarray(E), on_surface=np.asarray(on))


# ----------------------------------------------------------------------------- the cusp surface


@dataclass(frozen=True)
class CuspSurface:
    """Where φ̇ vanishes at a turning latitude: the surface(s) that separate waves from loops.

    Attributes
    ----------
    exists : ndarray of bool
        Whether some latitude has φ̇ = 0 for this (D, λ): :math:`-\\lambda/D` in the range of h on [−1, 1].
    theta : ndarray
        The cusp latitude θc [rad] of lowest cusp energy, a root of :math:`\\lambda + h(\\cos\\theta_c)D = 0`;
        NaN where ``exists`` is False.
    E : ndarray
        Its cusp energy :math:`V(\\cos\\theta_c, D, \\lambda)` [J]; ``inf`` where ``exists`` is False.
    at : ndarray of str
        ``"theta1"`` if θc lies above the precession latitude of the global well (θc < θ_min),
        ``"theta2"`` if below; ``""`` where none.
    thetas : ndarray, shape (..., 2)
        Every cusp latitude [rad], increasing, NaN-padded: two where h is not monotone
        (:math:`\\alpha > 1 + I_3/(mR^2)`, :func:`ttlib.atlas.folds.h_turning_point`) and
        :math:`-\\lambda/D` lies between its minimum and both end values, else at most one.
    energies : ndarray, shape (..., 2)
        Their cusp energies [J], ``inf``-padded.
    """

    exists: NDArray
    theta: NDArray
    E: NDArray
    at: NDArray
    thetas: NDArray
    energies: NDArray


def _h_roots(top, target, lo, hi):
    """Roots z in [lo, hi] of h(z) = target (h monotone there), NaN where target is outside h([lo, hi])."""
    from scipy.optimize import elementwise

    h_lo, h_hi = h_ratio(top, lo), h_ratio(top, hi)
    inside = (target - h_lo) * (target - h_hi) <= 0
    z = np.full(target.shape, np.nan)
    if np.any(inside):
        res = elementwise.find_root(lambda zz, tt: h_ratio(top, np.clip(zz, -1.0, 1.0)) - tt,
                                    (np.full(inside.sum(), lo), np.full(inside.sum(), hi)), args=(target[inside],),
                                    tolerances=dict(xatol=4 * np.finfo(float).eps, xrtol=0.0))
        z[inside] = np.clip(res.x, -1.0, 1.0)
    return z


def cusp_surface(top: "TippeTop", D: ArrayLike, lam: ArrayLike) -> CuspSurface:
    r"""The cusp energies :math:`E_c(D, \lambda)`, vectorised: where φ̇ = 0 at a turning latitude.

    At :math:`E = E_c` the turning latitude θc has :math:`\dot\theta = \dot\varphi = 0`
    (cusps); there :math:`\ddot\theta = -mgR\alpha\sin\theta_c/(2g(\cos\theta_c)) < 0`, so θc is
    always the lower turning latitude θ2 of its well's band.  Below :math:`E_c` the band does not
    reach θc and φ̇ keeps its sign; above, it contains θc and φ̇ changes sign (loops).  θc solves
    :math:`h(\cos\theta_c) = -\lambda/D`; h is monotone unless :math:`\alpha > 1 + I_3/(mR^2)`, when it has one
    minimum at :math:`z^* = (1 + I_3/(mR^2))/\alpha` and there can be two cusp latitudes: every one is
    returned (``thetas``), each found by bracketing (``scipy.optimize.elementwise.find_root``) on a
    monotone piece of h.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.

    Returns
    -------
    CuspSurface
        Arrays of the broadcast shape (``thetas``, ``energies`` with a trailing axis of 2).

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite.

    Examples
    --------
    >>> from ttlib import TippeTop
    >>> top = TippeTop.from_ratios(m=0.02, R=0.02, alpha=2.0, beta=2.0, gamma=1.0)   # alpha > 1 + 1/beta
    >>> c = cusp_surface(top, 1e-4, -1e-4 * 0.99 * float(h_ratio(top, 1.0)))
    >>> int(np.isfinite(c.thetas).sum())
    2
    """
    from .folds import h_turning_point

    D, lam = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam))
    with np.errstate(divide="ignore", invalid="ignore"):
        target = np.where(D != 0, -lam / np.where(D != 0, D, 1.0), np.inf)
    target = np.where(D != 0, target, np.inf)
    zs = h_turning_point(top.alpha, 1.0 / top.beta)
    pieces = [(-1.0, 1.0)] if np.isnan(zs) else [(-1.0, float(zs)), (float(zs), 1.0)]
    finite = np.isfinite(target)
    zroots = np.full(D.shape + (2,), np.nan)
    for j, (lo, hi) in enumerate(pieces):
        zr = np.full(D.shape, np.nan)
        if np.any(finite):
            zr[finite] = _h_roots(top, target[finite], lo, hi)
        zroots[..., j] = zr
    if len(pieces) == 2:       # a root exactly at z* is found on both pieces: keep one
        same = np.abs(zroots[..., 0] - zroots[..., 1]) <= 8 * np.finfo(float).eps
        zroots[..., 1] = np.where(same, np.nan, zroots[..., 1])
    thetas = np.sort(np.arccos(zroots), axis=-1)             # NaN last
    energies = np.full(thetas.shape, np.inf)
    ok = np.isfinite(thetas)
    if np.any(ok):
        Db = np.broadcast_to(D[..., None], thetas.shape)
        lb = np.broadcast_to(lam[..., None], thetas.shape)
        energies[ok] = P.V_theta(top, thetas[ok], Db[ok], lb[ok])
    exists = ok.any(axis=-1)
    best = np.argmin(energies, axis=-1)
    theta = np.where(exists, np.take_along_axis(thetas, best[..., None], axis=-1)[..., 0], np.nan)
    E = np.where(exists, np.take_along_axis(energies, best[..., None], axis=-1)[..., 0], np.inf)
    at = np.full(D.shape, "", dtype=object)
    if np.any(exists):
        _, th_min = minimal_surface(top, D[exists], lam[exists])
        at[exists] = np.where(theta[exists] < th_min, "theta1", "theta2")
    return CuspSurface(exists=exists[()], theta=theta[()], E=E[()], at=at[()] if at.ndim else at,
                       thetas=thetas, energies=energies)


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
