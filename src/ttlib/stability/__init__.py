r"""Stationary motions of the rolling top and their stability.

The stationary motions are the *precessions* (θ ≡ θ0, constant φ̇ and ω3),
among them the *tumbling* motions with the centre of mass at rest, and the
*vertical spins* at θ = 0 (centre of mass low) and θ = π (inverted).

**Vertical spins.**  Linearising the vector equations (Proposition 1,
:func:`ttlib.equations.vector_rhs`) about :math:`\omega = \sigma\omega_3\hat z`,
:math:`\hat 3 = \sigma\hat z` (:math:`\sigma = \pm1`) in the four transverse
components :math:`(\omega_x, \omega_y, \hat 3_x, \hat 3_y)` gives (derived in
:func:`vertical_spin_characteristic`) the characteristic polynomial
:math:`s^4 + p\,s^2 + q` with

.. math::

   K &= I_1 + mR^2(\alpha - \sigma)^2,\qquad J = I_3 + mR^2(1 - \sigma\alpha),\\
   p &= \frac{J^2\omega_3^2 + 2\sigma mgR\alpha K}{K^2},\qquad q = \Bigl(\frac{mgR\alpha}{K}\Bigr)^2 .

All four roots are imaginary (spectral stability) iff :math:`p > 0` and
:math:`p^2 \ge 4q`.  At θ = 0 this always holds; at θ = π it holds iff

.. math:: \omega_3^2 > \omega_c^2 = \frac{4\,mgR\alpha\,(I_1 + mR^2(1+\alpha)^2)}{(I_3 + mR^2(1+\alpha))^2},

the same threshold as the energy (Routh) criterion :math:`\partial_\theta^2 V > 0`
at the pole on the vertical-ratio line (:func:`vertical_spin_energy_criterion`).

**Precessions.**  With D and λ fixed, :math:`E = g\dot\theta^2 + V` is a
one-degree-of-freedom system, so the precession at θ0 is stable (within its
(D, λ)) iff θ0 is a strict local minimum of V, and small nutations have
:math:`\nu^2 = V''(\theta_0)/(2g(\cos\theta_0))`.  :func:`precession_eigenvalues`
linearises the coordinate equations numerically instead; two eigenvalues vanish
(the neighbouring precessions) and the others are :math:`\pm i\nu`.

**Tumbling.**  A precession with :math:`v_{CM} = -\omega\times a = 0`, i.e.
:math:`\omega_3 = -\dot\varphi(\alpha - \cos\theta_0)`; inserted into the
precession condition :math:`P\dot\varphi^2 - Q\omega_3\dot\varphi = mgR\alpha`
(:func:`ttlib.special.precession_omega3`) it gives
:math:`\dot\varphi^2 = mgR\alpha/(I_1\cos\theta_0 + I_3(\alpha - \cos\theta_0))`
(:func:`tumbling_rates`, the one computation of the tumbling motions; its
docstring states their domain and error policy).
The contact force of a tumbling motion is mg ẑ: it needs no friction at all.

The package, one subject per module:

* :mod:`ttlib.stability.vertical_spins` — the vertical spins: the linearisation in sympy, its
  closed form, the threshold, a numerical Jacobian and a simulation of the perturbed spin;
* :mod:`ttlib.stability.precessions` — the tumbling motions and the stability of a precession.
"""
from .precessions import (  # noqa: F401 - the public API of ttlib.stability
    precession_eigenvalues, precession_is_stable, precession_jacobian, tumbling_integrals, tumbling_phi_dot,
    tumbling_rates, tumbling_state,
)
from .vertical_spins import (  # noqa: F401
    perturbed_vertical_spin, pole_abbreviations, vertical_spin_characteristic, vertical_spin_coefficients, vertical_spin_eigenvalues,
    vertical_spin_energy_criterion, vertical_spin_jacobian, vertical_spin_stable, vertical_spin_threshold,
    vertical_spin_threshold_symbolic,
)

__all__ = ["vertical_spin_characteristic", "vertical_spin_threshold_symbolic", "vertical_spin_energy_criterion",
           "vertical_spin_threshold", "vertical_spin_coefficients", "vertical_spin_eigenvalues",
           "vertical_spin_jacobian", "vertical_spin_stable", "tumbling_rates", "tumbling_phi_dot", "tumbling_state",
           "precession_jacobian", "precession_eigenvalues", "precession_is_stable", "perturbed_vertical_spin", "tumbling_integrals",
           "pole_abbreviations"]
