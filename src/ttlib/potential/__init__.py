r"""The effective potential of the rolling top: :math:`E = g(z)\dot\theta^2 + V(z, D, \lambda)`.

With :math:`z = \cos\theta`, eliminate :math:`\dot\varphi` with Jellett's integral
and :math:`\omega_3` with Routh's:

.. math::

   \omega_3 = \frac{D}{I_3\sqrt{d(z)}},\qquad
   \dot\varphi = \frac{N}{I_1(1-z^2)},\quad N = \lambda + (\alpha - z)I_3\omega_3 ,

and the energy becomes

.. math::

   g(z) &= \tfrac12\bigl[I_1 + mR^2\bigl((\alpha - z)^2 + 1 - z^2\bigr)\bigr]\\
        &= \tfrac12 I_3\bigl[\beta\bigl((\alpha-z)^2 + 1 - z^2\bigr) + \gamma\bigr],\\
   V(z, D, \lambda) &= mgR(1-\alpha z) + \tfrac12\Bigl[\frac{(mR^2(\alpha-z)^2 + I_1)\,N^2}{I_1^2(1-z^2)}\\
      &\qquad + \frac{2mR^2(\alpha - z)\,\omega_3 N}{I_1} + \bigl(mR^2(1-z^2) + I_3\bigr)\omega_3^2\Bigr].

These are derived in :func:`ttlib.symbolic.separation` and checked against it
in the tests.  At the poles :math:`z = \pm 1` the first bracket term is
infinite unless :math:`N(\pm1) = 0`, i.e. unless
:math:`D/\lambda = -\sqrt{d(\pm 1)}/(\alpha\mp 1)` (a vertical rotation is
possible); there :math:`V(\pm1) = mgR(1\mp\alpha) + D^2/(2I_3 d(\pm1))`.

This module holds the formulas of g and V (and of its coefficients and
derivatives); the quadratures over V are in :mod:`ttlib.separation`, the
phase-space atlas built on it in :mod:`ttlib.atlas`.

The package, one subject per module:

* :mod:`ttlib.potential.formulas` — g, V (in z and in θ), the vertical ratios, V's quadratic
  form in (λ, D) and its N form;
* :mod:`ttlib.potential.grids` — the θ grids of the bracketing searches, and V on them;
* :mod:`ttlib.potential.derivatives` — dV/dθ, dV/dz and d²V/dz² by the complex step, and h(z).
"""
from .derivatives import V_theta_complex, d2V_dz2, dV_dtheta, dV_dz, h_ratio  # noqa: F401 - the public API
from .formulas import (  # noqa: F401
    RATIO_TOL, TopConstants, V, V_coefficients, V_core, V_from_n_form, V_theta, g_coeff, g_core, n_form,
    quadratic_coefficients, top_constants, vertical_ratio,
)
from .grids import ATLAS_GRID, GRIDS, THETA_GRID, V_on_grid, grid_coefficients, theta_grid  # noqa: F401

__all__ = [
    "g_coeff", "V", "V_theta", "V_coefficients", "vertical_ratio", "THETA_GRID", "RATIO_TOL",
    "V_theta_complex", "dV_dtheta", "h_ratio", "dV_dz", "d2V_dz2", "ATLAS_GRID", "GRIDS", "theta_grid",
    "g_core", "V_core", "n_form", "V_from_n_form", "quadratic_coefficients", "grid_coefficients",
    "V_on_grid", "TopConstants", "top_constants",
]
