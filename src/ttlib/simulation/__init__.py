r"""Rolling motions by integration of the regular vector form.

:func:`simulate` integrates Proposition 1 (:func:`ttlib.equations.vector_rhs`)
with ``scipy.integrate.solve_ivp`` (DOP853), together with

* a body-fixed unit vector :math:`b_1`, :math:`\dot b_1 = \omega\times b_1`,
  which completes the orientation so that ψ can be read off, and
* the horizontal position of the centre of mass,
  :math:`\dot s = v_{CM} = -\omega\times a` (rolling condition); its height is
  :math:`s_z = R(1-\alpha\cos\theta)` (contact with the plane :math:`z = 0`).

The Euler angles are computed from :math:`(\hat 3, b_1)` afterwards, so the
integration is regular at :math:`\theta = 0, \pi`.

The package, one subject per module:

* :mod:`ttlib.simulation.trajectory` — :class:`Trajectory`, the record of a sampled motion;
* :mod:`ttlib.simulation.solver` — the common driver (DOP853 with dense output), the checks of
  the times and of the expected cost, the sampling of the angles;
* :mod:`ttlib.simulation.rolling` — :func:`simulate` and the times of the axis's turning points;
* :mod:`ttlib.simulation.euler` — the coordinate form integrated directly, for comparison.
"""
from .euler import EulerSolution, simulate_euler  # noqa: F401 - the public API of ttlib.simulation
from .rolling import axis_turning_times, simulate  # noqa: F401
from .solver import (  # noqa: F401
    ATOL, MAX_STEPS, RTOL, check_steps, check_times, expected_steps, sample_path, solve,
)
from .trajectory import Trajectory, first_crossing  # noqa: F401

__all__ = ["Trajectory", "first_crossing", "EulerSolution", "simulate", "simulate_euler", "axis_turning_times", "check_times", "solve",
           "sample_path", "expected_steps", "check_steps", "MAX_STEPS"]
