r"""Outcome maps of the sliding top: many runs integrated at once.

A map over a grid of initial spins :math:`\omega_3(0)` and friction
coefficients μ needs thousands of runs of :mod:`ttlib.sliding`.  Instead of
one ``solve_ivp`` call per run, :func:`sliding_outcomes` advances all runs
together: the state of n runs is a (13, n) array, the right-hand side is
:func:`ttlib.sliding.sliding_kernel` evaluated on whole rows (the kernel is
plain arithmetic, so it is vectorised as it stands; the formulas are written
once), and each run has its own step size in an embedded Runge–Kutta pair,
Dormand–Prince 5(4) (the tableau of ``scipy.integrate.RK45``) with the
usual error control: the step is accepted where

.. math::

   \Bigl\|\frac{e}{\mathrm{atol} + \mathrm{rtol}\,\max(|y|, |y_{new}|)}\Bigr\|_{\mathrm{rms}} \le 1,

and the next step is :math:`h\,\min(5, \max(0.2, 0.9\,\|\cdot\|^{-1/5}))`.
Only ω, 3̂ and :math:`v_{xy}` are integrated; the body axis :math:`b_1` and the
position of the centre of mass, which the outcomes do not need, are held at zero.

Each run starts at :math:`(\theta_0, 0, 0, 0, 0, \omega_3)` rolling (the
contact point at rest, as :func:`ttlib.inversion.simulate_inversion`) and
ends with one of the outcomes of :data:`OUTCOMES`:

``"inverted"`` (0)
    θ exceeded :data:`INVERTED_THETA` = π − 0.1 (full inversion);
``"lift-off"`` (1)
    the normal force :math:`g_n` reached 0 before that (the top would jump;
    the model stops there);
``"not inverted"`` (2)
    neither within the time window ``t_end`` (no rise, or a rise that has not
    reached π − 0.1; see ``theta_max``);
``"singular"`` (3)
    the contact condition's factor fell to ``SINGULAR_MARGIN`` of
    :mod:`ttlib.sliding` (Painlevé's paradox) first.

:func:`tops_outcomes` does the same for many tops at once (the parameters
of the top are arrays in the kernel, one entry per run), and
:func:`band_map` on a grid of (α, γ = I₁/I₃), the plane of the inversion band
1 − α < γ < 1 + α.

Coulomb's law without smoothing (``friction="coulomb", eps=0``) switches each run between slip
and stick (:mod:`ttlib.sliding.stick_slip`).  Its runs integrate the sliding velocity
:math:`v_A` in place of :math:`v_{xy}` (so that its error is absolute near :math:`v_A = 0`), with
the rolling equations and :math:`\dot v_A = 0` while they stick.  The switches happen at step ends:
a step in which the rolling force leaves the friction cone is retried, shortened by the secant
rule, until the crossing falls in its last 0.1 %; a slip that would pass through zero within a
step is retried shorter, and one that slows toward zero aims its next step there, until
:math:`|v_A|` falls below ``SLIP_FLOOR``.  ``tests/test_inversion_map.py`` checks such runs
against :func:`ttlib.sliding.simulate_sliding`, which locates every switch as a solver event.

The crossing times of θ = π/2 and θ = π − 0.1 are found on the cubic Hermite
interpolant of :math:`\cos\theta = \hat 3_z` over the step (values and
derivatives :math:`(\omega\times\hat 3)_z` at both ends, error
:math:`O(h^4)`); the minimum normal force is taken over the step ends.

The package, one subject per module:

* :mod:`ttlib.inversion_map.outcomes` — the outcome codes and :class:`SlidingOutcomes`, the
  record of each run;
* :mod:`ttlib.inversion_map.maps` — :func:`sliding_outcomes`, :func:`inversion_map`,
  :func:`tops_outcomes`, :func:`band_map` and :func:`outcomes_record`, over the vectorised
  integration of the package's private ``_batch``;
* :mod:`ttlib.inversion_map.spin_boundaries` — what a map over (ω3, μ) says along the spin:
  :func:`lift_off_boundary` (the bracket of spins the lift-off boundary lies in),
  :func:`lowest_spin`, :func:`spins_with`, :func:`count_between` and :func:`runs_below_lift_off`.
"""
from .maps import (  # noqa: F401 - the public API of ttlib.inversion_map
    band_map, inversion_map, outcomes_record, sliding_outcomes, tops_outcomes,
)
from .outcomes import INVERTED_THETA, OUTCOMES, RECORD_FIELDS, RUN_FIELDS, SlidingOutcomes  # noqa: F401
from .spin_boundaries import (  # noqa: F401
    LiftOffBracket, count_between, lift_off_boundary, lowest_spin, runs_below_lift_off, spins_with,
)

__all__ = ["OUTCOMES", "INVERTED_THETA", "SlidingOutcomes", "sliding_outcomes", "inversion_map",
           "tops_outcomes", "band_map", "outcomes_record", "RUN_FIELDS", "LiftOffBracket", "lift_off_boundary",
           "lowest_spin", "spins_with", "count_between", "runs_below_lift_off"]
