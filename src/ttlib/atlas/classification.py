r"""The kinds of rolling motion (precession, waves, cusps, loops, ...) of each triple (D, λ, E),
their integer maps, the number of wells of V, and the net precession per nutation period."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import potential as P
from .. import separation as S
from ..potential import dV_dtheta
from ..validation import check_finite
from .surface import local_minima, minimal_surface

if TYPE_CHECKING:  # pragma: no cover
    from ..top import TippeTop

__all__ = [
    "KINDS", "PRECESSION_NODES", "net_precession", "Classification", "classify", "MAP_CODES",
    "kind_map", "well_count",
]


#: the kinds of motion that :func:`classify` tells apart (its ``kind`` attribute)
KINDS = ("vertical rotation", "precession", "waves", "cusps", "loops", "planar", "through a pole")

#: Gauss–Legendre order of :func:`net_precession` (converged to ~1e-12 relative; more nodes only
#: add rounding from E − V near the turning points)
PRECESSION_NODES = 48


def _net_precession(top, D, lam, E, th1, th2):
    x, w = np.polynomial.legendre.leggauss(PRECESSION_NODES)
    u = 0.5 * np.pi * x.astype(np.longdouble)
    D, lam, E, th1, th2 = (np.asarray(a, dtype=np.longdouble)[..., None] for a in (D, lam, E, th1, th2))
    c, h = 0.5 * (th1 + th2), 0.5 * (th2 - th1)
    th = c + h * np.sin(u)
    z, s2 = np.cos(th), np.sin(th) ** 2
    gap = E - P.V_core(top, z, s2, D, lam)
    g = np.asarray(P.g_coeff(top, np.asarray(z, dtype=float)), dtype=np.longdouble)
    phid = _phi_dot_numerator(top, th, D, lam) / (top.I1 * s2)
    f = phid * np.sqrt(g / np.maximum(gap, np.finfo(float).tiny)) * h * np.cos(u)
    return np.asarray(np.pi * (f * w).sum(axis=-1), dtype=float)


def net_precession(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> NDArray:
    r"""The advance of φ over one nutation period [rad], vectorised over triples.

    :math:`\Delta\varphi = 2\int_{\theta_1}^{\theta_2}\dot\varphi\sqrt{g/(E-V)}\,d\theta` with
    :math:`\theta = \bar\theta + \tfrac12(\theta_2-\theta_1)\sin u`, which makes the integrand
    smooth; fixed-order Gauss–Legendre in u (:data:`PRECESSION_NODES`) with E − V in
    ``numpy.longdouble``.  The scalar, adaptive version is
    :func:`ttlib.separation.precession_per_period` (``scipy.integrate.quad`` at 40 digits).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : array_like
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], broadcast together.

    Returns
    -------
    ndarray
        :math:`\Delta\varphi` [rad], the broadcast shape.

    Raises
    ------
    ValueError
        Below the minimal surface, on it (a precession has no nutation period), or
        for a motion through a pole (φ is undefined there).
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    E_min, th_min = minimal_surface(top, D, lam)
    scale = np.maximum(np.abs(E_min), top.mgR)
    if np.any(E <= E_min + 1e-9 * scale):
        raise ValueError("net_precession needs E above the minimal surface (a nutation), "
                         "got a triple on or below it")
    t1, t2 = S.turning_points(top, D, lam, E, theta0=th_min)
    if np.any((t1 == 0.0) | (t2 == np.pi)):
        raise ValueError("the motion passes through a pole, where phi is undefined")
    out = _net_precession(top, D, lam, E, t1, t2)
    return out[()] if out.ndim == 0 else out


def _phi_dot_numerator(top, theta, D, lam):
    r""":math:`N = I_1\dot\varphi\sin^2\theta = \lambda + (\alpha - \cos\theta)D/\sqrt{d}` (regular at the poles)."""
    z = np.cos(theta)
    return lam + (top.alpha - z) * D / np.sqrt(top.gamma + top.beta * (top.alpha - z) ** 2
                                              + top.beta * top.gamma * np.sin(theta) ** 2)


@dataclass(frozen=True)
class Classification:
    """The kind of motion of each triple (arrays of the broadcast shape).

    Attributes
    ----------
    kind : ndarray of str
        One of :data:`KINDS`.
    family : ndarray of str
        ``"D = lambda = 0"`` (planar-pendulum type), ``"D = 0"`` (spherical-pendulum
        type), ``"lambda = 0"``, or ``"generic"``.
    at : ndarray of str
        For cusps and loops, the turning latitude where φ̇ vanishes or where the
        loops sit (``"theta1"`` or ``"theta2"``); else ``""``.
    theta1, theta2 : ndarray
        Turning latitudes [rad] (equal to θ_min for precessions and vertical rotations).
    """

    kind: NDArray
    family: NDArray
    at: NDArray
    theta1: NDArray
    theta2: NDArray


def classify(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike, theta0: ArrayLike | None = None, *,
             rtol: float = 1e-9) -> Classification:
    r"""Classify rolling motions by their integrals (vectorised).

    * E on the minimal surface (to ``rtol`` relative): a precession, or a
      vertical rotation when the minimum sits at a pole;
    * a band that reaches a pole (only on a vertical-rotation line, to rounding):
      ``"through a pole"``, with ``at`` naming the pole's turning latitude.  Above
      V(pole) the axis passes through the vertical; at E = V(pole), the energy of
      a vertical spin that is *not* the minimum, it is the spin itself or its
      homoclinic nutation, which approaches the pole asymptotically.  With the
      cusp surface, these half-planes separate waves from loops;
    * above it: a nutation between θ1 and θ2 whose kind is read off the sign of
      :math:`N(\theta) = \lambda + (\alpha - \cos\theta)D/\sqrt{d}` (∝ φ̇) at the turning points:
      waves if it keeps its sign, cusps if it vanishes (to ``rtol`` of its scale)
      at one of them, loops if it changes sign.  Loops sit at the turning
      latitude where φ̇ runs against the net precession per period
      (:func:`net_precession`).  With D = λ = 0,
      φ̇ ≡ 0 and the axis swings in a vertical plane: ``"planar"``.

    Where V has two wells (a folded minimal surface, :mod:`ttlib.atlas.folds`), one triple
    can belong to two motions, one in each well whose minimum lies below E.  ``theta0``
    picks the well, as in :func:`ttlib.separation.turning_points`: the motion whose band
    contains θ0; "on the surface" then means on that well's minimum (a precession, maybe
    not the one of lowest energy).  The default is the global well.  Every well is listed by
    :func:`ttlib.atlas.local_minima`.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : array_like
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], broadcast together.
    theta0 : array_like, optional
        A latitude [rad] inside the allowed band of the motion meant, broadcast with the
        triples (default: the band of the global minimum of V).
    rtol : float
        Relative tolerance for "on the minimal surface" and "φ̇ vanishes at a turning point".

    Returns
    -------
    Classification
        Arrays of the broadcast shape.

    Raises
    ------
    ValueError
        If a triple lies below the minimal surface (no motion has it), or ``theta0`` is
        not in an allowed band (V > E there, or at a pole).

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> E_min, _ = minimal_surface(top, 1e-3, 2e-3)
    >>> c = classify(top, 1e-3, 2e-3, [E_min, E_min + 1e-4])
    >>> c.kind.tolist(), c.family.tolist()
    (['precession', 'waves'], ['generic', 'generic'])
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    shape = D.shape
    D, lam, E = D.ravel(), lam.ravel(), E.ravel()
    E_min, th_min = (np.atleast_1d(x) for x in minimal_surface(top, D, lam))
    scale = np.maximum(np.abs(E_min), top.mgR)
    below = E < E_min - rtol * scale
    if theta0 is not None and not np.any(below):
        t0 = np.broadcast_to(check_finite("theta0", theta0), shape).ravel()
        E_min, th_min = _well_of(top, D, lam, E, t0, rtol)
    if np.any(below):
        i = np.flatnonzero(np.atleast_1d(below))[0]
        raise ValueError(f"no motion has these integrals: E = {np.atleast_1d(E)[i]:.12g} J is below the "
                         f"minimal surface, E_min = {np.atleast_1d(E_min)[i]:.12g} J")
    return _classify(top, D, lam, E, E_min, th_min, rtol, shape)


def _well_of(top, D, lam, E, theta0, rtol):
    """The minimum (E, θ) of the well of V whose band at energy E contains θ0, for each triple."""
    E_w = np.empty(D.size)
    th_w = np.empty(D.size)
    for i in range(D.size):
        t0 = float(theta0[i])
        if not 0.0 < t0 < np.pi:
            raise ValueError(f"theta0 must lie strictly between 0 and pi, got {t0!r}")
        scale = max(abs(float(E[i])), top.mgR)
        if float(P.V_theta(top, t0, D[i], lam[i])) > E[i] + rtol * scale:
            raise ValueError(f"theta0 = {t0!r} is not in an allowed band: V(theta0) > E")
        best = None
        for Em, thm in local_minima(top, float(D[i]), float(lam[i])):
            path = np.linspace(t0, thm, 401)
            if Em <= E[i] + rtol * scale and np.all(P.V_theta(top, path, D[i], lam[i]) <= E[i] + rtol * scale):
                if best is None or Em < best[0]:
                    best = (Em, thm)
        if best is None:                 # θ0 within rounding of a minimum
            raise ValueError(f"no well of V below E contains theta0 = {t0!r}")
        E_w[i], th_w[i] = best
    return E_w, th_w


def _classify(top, D, lam, E, E_min, th_min, rtol, shape):
    """:func:`classify` on flat arrays of triples on or above their minimal surface (E_min, th_min)."""
    scale = np.maximum(np.abs(E_min), top.mgR)
    on_surface = E <= E_min + rtol * scale
    kind = np.empty(D.shape, dtype=object)
    at = np.full(D.shape, "", dtype=object)
    th1 = np.array(th_min, dtype=float, copy=True)
    th2 = np.array(th_min, dtype=float, copy=True)
    at_pole = (th_min == 0.0) | (th_min == np.pi)
    kind[on_surface & at_pole] = "vertical rotation"
    kind[on_surface & ~at_pole] = "precession"
    nut = ~on_surface
    if np.any(nut):
        t1, t2 = S.turning_points(top, D[nut], lam[nut], E[nut], theta0=th_min[nut])
        # within rounding of a vertical-rotation line (|N(pole)| ~ eps) V rises to +inf only
        # ~1e-8 rad from the pole, and the band "ends" there: it reaches the pole
        nscale = np.maximum(np.abs(lam[nut]) + np.abs(D[nut]) / np.sqrt(top.gamma), 1e-300)
        for t, pole in ((t1, 0.0), (t2, np.pi)):
            line = np.abs(_phi_dot_numerator(top, pole, D[nut], lam[nut])) <= 1e-10 * nscale
            t[line & (np.abs(t - pole) < 1e-6)] = pole
        th1[nut], th2[nut] = t1, t2
        N1 = _phi_dot_numerator(top, t1, D[nut], lam[nut])
        N2 = _phi_dot_numerator(top, t2, D[nut], lam[nut])
        z1 = np.abs(N1) <= rtol * nscale
        z2 = np.abs(N2) <= rtol * nscale
        k = np.where(z1 | z2, "cusps", np.where(N1 * N2 > 0, "waves", "loops")).astype(object)
        where = np.where(z1, "theta1", np.where(z2, "theta2", "")).astype(object)
        # loops sit on the turning circle where phi_dot runs against the net precession
        loop_at = np.full(k.shape, "", dtype=object)
        lp = np.flatnonzero((k == "loops") & (t1 > 0.0) & (t2 < np.pi))
        if lp.size:
            idx = np.flatnonzero(nut)[lp]
            dphi = _net_precession(top, D[idx], lam[idx], E[idx], t1[lp], t2[lp])
            # (dphi = 0 exactly, a figure-eight, is not met in practice: the smaller |N| decides then)
            against1 = np.where(dphi != 0, N1[lp] * dphi < 0, np.abs(N1[lp]) < np.abs(N2[lp]))
            loop_at[lp] = np.where(against1, "theta1", "theta2")
        where = np.where(k == "loops", loop_at, where)
        # a band that reaches a pole with E above V(pole) (only on a vertical-rotation line):
        # the axis passes through the vertical with theta_dot != 0 - no turning circle there
        through1, through2 = t1 == 0.0, t2 == np.pi
        through = through1 | through2
        k = np.where(through, "through a pole", k).astype(object)
        where = np.where(through, np.where(through1, "theta1", "theta2"), where).astype(object)
        planar = (D[nut] == 0) & (lam[nut] == 0)       # phi_dot = 0 throughout: a swing in a plane
        k = np.where(planar, "planar", k).astype(object)
        where = np.where(planar, "", where).astype(object)
        kind[nut] = k
        at[nut] = where
    family = np.where((D == 0) & (lam == 0), "D = lambda = 0",
                      np.where(D == 0, "D = 0", np.where(lam == 0, "lambda = 0", "generic"))).astype(object)

    def shaped(x):                       # 0-d arrays for scalar input, as numpy does
        return x.reshape(shape)
    return Classification(kind=shaped(kind), family=shaped(family), at=shaped(at),
                          theta1=shaped(th1), theta2=shaped(th2))


# ----------------------------------------------------------------------------- maps
#: integer codes of :func:`kind_map`
MAP_CODES: dict[int, str] = {0: "no motion (below the minimal surface)", 1: "precession",
                             2: "waves", 3: "cusps", 4: "loops at theta1", 5: "loops at theta2",
                             6: "vertical rotation", 7: "planar", 8: "through a pole"}


def kind_map(top: "TippeTop", D: ArrayLike, lam: ArrayLike, E: ArrayLike) -> NDArray:
    r"""The kind of motion as an integer code (:data:`MAP_CODES`), vectorised; 0 below the surface.

    Unlike :func:`classify`, triples below the minimal surface are not an error
    here but code 0, so that a whole (D, λ) plane at fixed E can be mapped.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam, E : array_like
        Routh's and Jellett's integrals [kg m²/s] and the energy [J], broadcast together.

    Returns
    -------
    ndarray of int
        Codes of :data:`MAP_CODES`, the broadcast shape.

    Raises
    ------
    ValueError
        If an argument is not finite.

    Examples
    --------
    >>> from ttlib import DEFAULT_TOP as top
    >>> [MAP_CODES[int(k)] for k in kind_map(top, 1e-3, 2e-3, [0.8, 0.84])]
    ['no motion (below the minimal surface)', 'waves']
    """
    D, lam, E = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam), check_finite("E", E))
    E_min, th_min = (np.asarray(x) for x in minimal_surface(top, D, lam))
    scale = np.maximum(np.abs(E_min), top.mgR)
    ok = E >= E_min - 1e-9 * scale
    codes = np.zeros(D.shape, dtype=int)
    if np.any(ok):
        # the surface is already known here: classify the admissible triples without recomputing it
        c = _classify(top, D[ok], lam[ok], np.maximum(E[ok], E_min[ok]), E_min[ok], th_min[ok], 1e-9,
                      (int(ok.sum()),))
        k = np.asarray(c.kind, dtype=object)
        at = np.asarray(c.at, dtype=object)
        out = np.select([k == "precession", k == "waves", k == "cusps", (k == "loops") & (at == "theta1"),
                         (k == "loops") & (at == "theta2"), k == "vertical rotation", k == "planar",
                         k == "through a pole"],
                        [1, 2, 3, 4, 5, 6, 7, 8], default=0)
        codes[ok] = out
    return codes


def well_count(top: "TippeTop", D: ArrayLike, lam: ArrayLike, n: int = 2000) -> NDArray:
    r"""Number of interior local minima of V(cos θ, D, λ) over θ, vectorised over (D, λ).

    Counted as sign changes − → + of the exact (complex-step) dV/dθ on a grid of
    about ``n`` points in (0, π), geometric towards the poles down to 1e-7 rad.
    A minimum *at* a pole (on a vertical-rotation line) is not counted.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    D, lam : array_like
        Routh's and Jellett's integrals [kg m²/s], broadcast together.
    n : int
        About the number of grid points, at least 100.

    Returns
    -------
    ndarray of int
        The number of wells, the broadcast shape.

    Raises
    ------
    ValueError
        If ``D`` or ``lam`` is not finite or ``n < 100``.
    """
    D, lam = np.broadcast_arrays(check_finite("D", D), check_finite("lam", lam))
    if int(n) < 100:
        raise ValueError(f"n must be at least 100, got {n!r}")
    near = np.geomspace(1e-7, 1e-2, int(n) // 10)
    th = np.unique(np.concatenate([near, np.linspace(1e-2, np.pi - 1e-2, int(n) - 2 * (int(n) // 10)),
                                   np.pi - near]))
    Df, lf = D.ravel(), lam.ravel()
    out = np.empty(Df.size, dtype=int)
    for start in range(0, Df.size, 2048):
        sl = slice(start, start + 2048)
        dV = dV_dtheta(top, th[None, :], Df[sl, None], lf[sl, None])
        out[sl] = ((dV[:, :-1] < 0) & (dV[:, 1:] > 0)).sum(axis=1)
    return out.reshape(D.shape)
