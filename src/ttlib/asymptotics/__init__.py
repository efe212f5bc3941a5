r"""Asymptotic states of the sliding tippe top and their stability.

The rolling-and-sliding top of :mod:`ttlib.sliding` (friction
:math:`F_f = -\mu g_n v_A`) loses energy, :math:`\dot E = -\mu g_n|v_A|^2`,
while Jellett's :math:`\lambda = -L\cdot a/R` is conserved.  Its asymptotic
states are the *gliding-free* motions, :math:`v_A \equiv 0`, on which the
friction does no work: the vertical spins at θ = 0 and θ = π, and the
tumbling precessions in between, with the centre of mass at rest
(:math:`v_{CM} = -\omega\times a = 0`, so :math:`\omega\parallel a`, the normal
force is :math:`mg` and the reaction vertical).

Tumbling states
    :math:`\omega = k(\alpha\hat 3 - \hat z)` gives :math:`\dot\psi = -\alpha\dot\varphi`,
    :math:`\omega_3 = \dot\varphi(\cos\theta - \alpha)`; the torque balance
    :math:`\dot\varphi\,\hat z\times L = a\times mg\hat z` gives

    .. math::

       \dot\varphi^2 = \frac{mgR\alpha}{I_3(\alpha + (\gamma-1)\cos\theta)},\qquad
       \lambda = \dot\varphi\,[I_1\sin^2\theta + I_3(\alpha-\cos\theta)^2].

Vertical spins
    Linearising the sliding equations about :math:`\hat 3 = \pm\hat z`,
    :math:`\omega = \omega_3\hat 3` (:func:`symbolic_linearisation`; the normal
    force is :math:`mg` to first order) gives, in the complex variables
    :math:`e_x + ie_y`, :math:`\omega_x + i\omega_y`, :math:`v_x + iv_y`, a
    3×3 complex system.  A root crosses the imaginary axis only at
    :math:`\lambda^2 = \lambda_\pm^2`,

    .. math::

       \lambda_{+}^2 = \frac{mgR\alpha I_3(1-\alpha)^4}{\gamma - (1-\alpha)}\ (\theta = 0),\qquad
       \lambda_{-}^2 = \frac{mgR\alpha I_3(1+\alpha)^4}{(1+\alpha) - \gamma}\ (\theta = \pi),

    for every μ > 0: the ends of the tumbling branch.  For
    :math:`1-\alpha<\gamma<1+\alpha` the spin at θ = 0 is asymptotically stable
    for :math:`|\lambda| < \lambda_+` and unstable above; the inverted spin is
    asymptotically stable for :math:`|\lambda| > \lambda_-` and unstable below
    (Ebenfeld and Scheck 1995; Bou-Rabee, Marsden and Romero 2004; Rutstam).
    In this library's normalisation :math:`\lambda = -L\cdot a/R`; with the
    paper's :math:`-L\cdot a` the thresholds carry :math:`R^3` instead of R.

Stability of the tumbling states
    :func:`tumbling_eigenvalues` linearises the sliding equations about a
    tumbling state in the frame rotating with it.  Numerically (tested over
    random tops, not proved) a tumbling state is asymptotically stable where
    λ(θ) increases along the branch and unstable where it decreases.

The package, one subject per module:

* :mod:`ttlib.asymptotics.vertical_spins` — the vertical spins: their λ, the thresholds λ±,
  the linearisation about them in sympy and numerically, and its crossings of the imaginary axis;
* :mod:`ttlib.asymptotics.tumbling` — the tumbling states, their stability, the inclination of
  the state with a given λ, the asymptotic inclination, and the states derived in sympy;
* :mod:`ttlib.asymptotics.runs` — sliding runs: perturbed vertical spins, the inclination reached;
* :mod:`ttlib.asymptotics.conservation` — Jellett's integral and the energy balance as sympy identities.
"""
from .conservation import sliding_conservation_identities  # noqa: F401 - the public API of ttlib.asymptotics
from .runs import final_inclinations, perturbed_vertical_spins  # noqa: F401
from .tumbling import (  # noqa: F401
    TUMBLING_NEUTRAL, asymptotic_inclination, tumbling_eigenvalues, tumbling_growth_rate, tumbling_inclination,
    tumbling_states, tumbling_symbolic,
)
from .vertical_spins import (  # noqa: F401
    growth_rate, inverted_spin_threshold, linearised_sliding_eigenvalues, linearised_sliding_matrix,
    pole_wobble_period, symbolic_linearisation, vertical_spin_crossings, vertical_spin_lambda,
    vertical_spin_lambda_threshold, vertical_spin_state,
)

__all__ = ["symbolic_linearisation", "linearised_sliding_matrix", "linearised_sliding_eigenvalues",
           "pole_wobble_period", "growth_rate", "perturbed_vertical_spins", "final_inclinations",
           "vertical_spin_lambda", "vertical_spin_lambda_threshold", "inverted_spin_threshold",
           "tumbling_states", "tumbling_inclination", "tumbling_eigenvalues", "tumbling_growth_rate", "asymptotic_inclination", "vertical_spin_state",
           "sliding_conservation_identities", "tumbling_symbolic", "vertical_spin_crossings"]
