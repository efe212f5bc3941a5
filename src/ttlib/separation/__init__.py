r"""The quadratures of the separation equation :math:`E = g(z)\dot\theta^2 + V(z, D, \lambda)`.

The potential V and the coefficient g (with :math:`z = \cos\theta`, D Routh's and λ
Jellett's integral) are in :mod:`ttlib.potential`.  The package finds the minimum of V,
the turning points :math:`V = E`, the nutation period and the advance of the angles
per period, and the whole motion from the integrals, by quadrature:

* :mod:`ttlib.separation.turning` — the minimum of V and the turning points;
* :mod:`ttlib.separation.periods` — the rates, the nutation period and the advance per period;
* :mod:`ttlib.separation.motion` — a state, and the whole motion, from the integrals.

The potential's names (``V``, ``g_coeff``, ``vertical_ratio``, ...) are importable from here too.
"""
from ..integrals import routh_d  # noqa: F401 - importable from here, as before
from ..potential import (  # noqa: F401 - the potential is ttlib.potential's; importable from here
    RATIO_TOL, THETA_GRID, V, V_coefficients, V_core, V_on_grid, V_theta, V_theta_complex, dV_dtheta, g_coeff,
    g_core, vertical_ratio,
)
from .motion import Motion, motion_from_integrals, state_from_integrals  # noqa: F401
from .periods import MP_DPS, nutation_period, precession_per_period, rates, scalar_integrals  # noqa: F401
from .turning import POLE_SNAP, minimum_of_V, turning_points  # noqa: F401

__all__ = [
    "g_coeff", "V", "V_theta", "V_coefficients", "vertical_ratio", "minimum_of_V", "turning_points",
    "nutation_period", "precession_per_period", "state_from_integrals", "motion_from_integrals",
    "Motion", "THETA_GRID", "rates", "V_theta_complex", "dV_dtheta",
]
