r"""The phase-space atlas: every rolling motion as a point in (D, λ, E).

The admissible set is bounded below by the **minimal surface**
:math:`E_{\min}(D, \lambda) = \min_\theta V(\cos\theta, D, \lambda)`, the energy of
the precession (θ ≡ θ_min) with those integrals.  Above it, every triple is a
nutation between the turning latitudes θ1 ≤ θ2, of one of three kinds, decided
by the sign of :math:`\dot\varphi \propto N(\theta) = \lambda + (\alpha-\cos\theta)D/\sqrt{d}`
at the turning points: *waves* (same sign), *cusps* (zero at one of them),
*loops* (opposite signs).

On the surface lie the special curves (:func:`special_curves`): the vertical
rotations at θ = 0 and θ = π on the lines :math:`D = r_\pm\lambda`
(:func:`vertical_rotations`; the inverted one only above the spin
:func:`pole_threshold`), the spherical-pendulum type D = 0, the line λ = 0 and
the planar-pendulum point D = λ = 0.  Above it, the **cusp surface**
:math:`E_c(D, \lambda)` (:func:`cusp_surface`) separates waves (below) from
loops (above).

For some tops V has two wells for some (D, λ) and the minimal surface **folds**
(:mod:`ttlib.atlas.folds`: :func:`fold_gamma`, :func:`h_turning_point`, :func:`is_folded`): every
well is listed by :func:`local_minima`, :func:`classify` takes ``theta0`` to pick one, and
:func:`pole_threshold`, ``vertical_rotations(...).on_surface`` and :func:`special_curves` follow
the global minimum.

The minimal surface is computed without a general-purpose minimiser: V is a
quadratic form in (λ, D) whose coefficients depend on θ only
(:func:`ttlib.separation.V_coefficients`), so V on a fixed θ grid costs three
multiply-adds per point; each grid minimum is then polished by safeguarded
Newton steps on :math:`dV/d\theta = 0`, with the derivative taken by the
complex step (exact to rounding).
"""
from ..potential import (  # noqa: F401 - part of the atlas's API
    ATLAS_GRID, V_theta_complex, d2V_dz2, dV_dtheta, dV_dz, h_ratio,
)
from .surface import (  # noqa: F401
    CHUNK, minimal_surface, local_minima,
)
from .classification import (  # noqa: F401
    KINDS, PRECESSION_NODES, net_precession, Classification, classify, MAP_CODES, kind_map, well_count,
)
from .curves import (  # noqa: F401
    pole_coefficient, pole_curvature, pole_local_threshold, pole_threshold, VerticalRotations, vertical_rotations, CuspSurface, cusp_surface, Curve, special_curves,
)

__all__ = [
    "ATLAS_GRID", "V_theta_complex", "dV_dtheta", "minimal_surface", "local_minima",
    "Classification", "classify", "KINDS", "pole_curvature", "pole_coefficient", "pole_local_threshold", "pole_threshold", "VerticalRotations",
    "vertical_rotations", "h_ratio", "CuspSurface", "cusp_surface", "Curve", "special_curves",
    "MAP_CODES", "kind_map", "well_count", "PRECESSION_NODES", "net_precession", "dV_dz", "d2V_dz2",
]

from .folds import (  # noqa: E402,F401
    pole_series, pole_series_closed_form, fold_gamma, fold_gamma_parts_symbolic, h_turning_point, is_folded,
    maxwell_threshold, kinetic_factors, kinetic_forms, fold_witness, FOLD_SCAN_Z, fold_scan,
)

__all__ += ["pole_series", "pole_series_closed_form", "fold_gamma", "fold_gamma_parts_symbolic", "h_turning_point",
            "is_folded", "maxwell_threshold", "kinetic_forms", "fold_witness", "FOLD_SCAN_Z", "fold_scan"]

from .fold_criterion import (  # noqa: E402,F401
    sector_forms_symbolic, SectorForms, sector_forms, closed_form_witness, double_zero_polynomial, latitude_margin,
    fold_gamma_margin,
)

__all__ += ["kinetic_factors", "sector_forms_symbolic", "SectorForms", "sector_forms", "closed_form_witness",
            "double_zero_polynomial", "latitude_margin", "fold_gamma_margin"]

from .fold_certificate import (  # noqa: E402,F401
    margin_polynomials, margin_cut, CertificateCase, CERTIFICATE_CASES, positivity_certificate,
)

__all__ += ["margin_polynomials", "margin_cut", "CertificateCase", "CERTIFICATE_CASES", "positivity_certificate"]
