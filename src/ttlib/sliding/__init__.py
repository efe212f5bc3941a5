r"""The rolling and sliding tippe top (the paper's equations (TTnewtondyn)).

The contact point may slide.  The contact force is
:math:`F = g_n\hat z + F_f`, where :math:`v_A = v_{CM} + \omega\times a` is
the (horizontal) sliding velocity, with one of three friction laws
(``friction=``), all with a force of the form :math:`F_f = -\kappa\, g_n\, v_A`:

``"viscous"`` (the paper's law)
    :math:`F_f = -\mu\, g_n\, v_A`, :math:`\kappa = \mu`, μ in s/m.
``"coulomb"`` (regularised Coulomb friction)
    :math:`F_f = -\mu\, g_n\, v_A/\sqrt{|v_A|^2 + \varepsilon^2}`,
    :math:`\kappa = \mu/\sqrt{|v_A|^2+\varepsilon^2}`, μ dimensionless and ε
    a smoothing speed in m/s (default :data:`COULOMB_SMOOTHING`).  For
    :math:`|v_A| \gg \varepsilon` this is Coulomb's law
    :math:`|F_f| = \mu g_n`, directed against the sliding; for
    :math:`|v_A| \ll \varepsilon` a viscous law with the large coefficient
    μ/ε, so that a top that rolls keeps rolling up to a sliding speed
    :math:`|v_A| \approx \varepsilon\,|F_f|/(\mu g_n)` (the stick phase of
    Coulomb's law, smoothed).  The right-hand side stays Lipschitz, and as
    ε → 0 the motion converges to that of the discontinuous law
    (tested against halved ε).  :math:`|F_f| \le \mu g_n` always.
    With ``eps=0`` the law is not smoothed: the top then switches between
    sliding and rolling without sliding (stick), each switch an event of
    the integration (:mod:`ttlib.sliding.stick_slip`).

``"coulomb-contensou"`` (Coulomb friction on a small contact patch)
    Coulomb's law on every element of a circular patch of radius
    :math:`a_c` (``patch_radius``, in m) with uniform pressure
    :math:`g_n/\pi a_c^2`, which turns with the spin :math:`\omega_z` about the
    normal while it slides (Contensou's coupling, in the form of Leine &
    Glocker 2003).  The patch integrals give a force antiparallel to
    :math:`v_A` and a drilling torque :math:`T\hat z` about the normal; they
    depend on the ratio :math:`x = |v_A|/|w|`, :math:`w = a_c\omega_z`, and have
    closed forms in complete elliptic integrals (Contensou 1963; Zhuravlev
    1998), :math:`|F_f| = \mu g_n f(x)` and :math:`|T| = \mu g_n a_c\tau(x)`
    (:func:`contensou_closed_form`, checked against the quadrature
    :func:`contensou_patch_integrals`).  This module uses them exactly,
    regularised at the set-valued point :math:`v_A = \omega_z = 0` by the
    smoothing speed ε, with the factors k and t of :func:`contensou_factors`,

    .. math::

       F_f = -\mu g_n\, k\, v_A,\qquad T = \mu g_n a_c\, t,

    which give Coulomb's force :math:`\mu g_n` when the patch does not turn, the pure-spin
    torque :math:`\tfrac23\mu g_n a_c`, and in between the exact law for
    :math:`|v_A|, |w| \gg \varepsilon`; :math:`a_c = 0` is the ``"coulomb"``
    law exactly.

The equations are

.. math::

   m\dot v_{CM} = F - m g\hat z,\qquad \dot L = a\times F + T\hat z,\qquad \dot{\hat 3} = \omega\times\hat 3,

with the drilling torque :math:`T = g_n\tau` of the Contensou law (:math:`T = 0` otherwise).

The normal force :math:`g_n` is fixed by keeping the sphere on the plane,
:math:`s_z = R(1-\alpha\cos\theta)`, i.e. :math:`v_z = -R\alpha\,(\omega\times\hat 3)_z`
for all time.  Differentiating once more and writing
:math:`\dot\omega = g_n\,p - q` with :math:`p = \mathbb I^{-1}(a\times(\hat z - \kappa v_A) + \tau\hat z)`,
:math:`q = (I_3-I_1)(\omega\cdot\hat 3)\,\mathbb I^{-1}(\omega\times\hat 3)`:

.. math::

   g_n = \frac{g + R\alpha\,[(q\times\hat 3)_z - (\omega\times\dot{\hat 3})_z]}
              {1/m + R\alpha\,(p\times\hat 3)_z}.

Jellett's :math:`\lambda = -L\cdot a/R` is conserved for any contact force
at the contact point, so for the viscous and the Coulomb law; a torque about
the normal changes it: with :math:`\dot a = R\alpha\,\omega\times\hat 3`,
:math:`L\cdot(\omega\times\hat 3) = 0` and :math:`(a\times F)\cdot a = 0`,

.. math::

   \dot\lambda = -\frac{(T\hat z)\cdot a}{R} = T\,(1 - \alpha\cos\theta).

The energy changes at the rate
:math:`\dot E = F\cdot v_A + T\omega_z = -\kappa g_n|v_A|^2 + g_n\tau\omega_z \le 0`
while :math:`g_n \ge 0` (τ has the sign opposite to :math:`\omega_z`).

The package, one subject per module:

* :mod:`ttlib.sliding.friction_laws` — the names of the friction laws and their default constants,
  the checks of their arguments, the Coulomb–Contensou factors and the patch integrals they are made
  of (in closed form and by quadrature);
* :mod:`ttlib.sliding.dynamics` — the equations of motion: :func:`sliding_rhs` and its fast scalar
  (and vectorised) version :func:`sliding_kernel`, with the vector form at one state that they and
  :func:`simulate_sliding` share (in the package's private ``_vector_form``);
* :mod:`ttlib.sliding.stick_slip` — Coulomb's law without smoothing: the rolling equations of the
  stick phase with the force rolling needs, the friction cone, and the run integrated phase by phase;
* :mod:`ttlib.sliding.runs` — :class:`SlidingTrajectory` and :func:`simulate_sliding`.
"""
from .dynamics import sliding_kernel, sliding_rhs  # noqa: F401 - the public API of ttlib.sliding
from .friction_laws import (  # noqa: F401
    COULOMB_SMOOTHING, FRICTION_LAWS, PATCH_RADIUS, check_friction_law, check_patch_radius, contensou_closed_form,
    contensou_factors, contensou_patch_integrals,
)
from .runs import SINGULAR_MARGIN, SlidingTrajectory, simulate_sliding  # noqa: F401
from .stick_slip import (  # noqa: F401
    MAX_SWITCHES, SLIP_FLOOR, StickSlipPath, cone_excess, rolling_velocity, rolling_velocity_rate, run_stick_slip,
    slip_direction, slip_speed, slip_start, stick_kernel,
)

__all__ = ["SlidingTrajectory", "sliding_rhs", "sliding_kernel", "simulate_sliding", "FRICTION_LAWS",
           "COULOMB_SMOOTHING", "PATCH_RADIUS", "check_friction_law", "check_patch_radius",
           "contensou_closed_form", "contensou_factors", "contensou_patch_integrals",
           "SLIP_FLOOR", "MAX_SWITCHES", "StickSlipPath", "run_stick_slip", "stick_kernel", "rolling_velocity",
           "rolling_velocity_rate", "slip_speed", "slip_direction", "cone_excess", "slip_start"]
