r"""The heavy symmetric (Lagrange) top with a fixed point.

A body with :math:`I_1 = I_2` (moment of inertia about a transverse axis
through the **fixed point**) and :math:`I_3` (about the symmetry axis) turns
about a fixed pivot on its symmetry axis; gravity acts at the centre of mass
on the axis.  With the z–y–z Euler angles of :mod:`ttlib.kinematics`,

.. math::

   \mathcal L = \tfrac{I_1}{2}(\dot\theta^2 + \dot\varphi^2\sin^2\theta)
              + \tfrac{I_3}{2}(\dot\psi + \dot\varphi\cos\theta)^2 - Mgl\cos\theta,

where :math:`Mgl` [J] is *signed*: :math:`Mgl > 0` is a standing top (the
centre of mass :math:`l\hat 3` above the pivot at :math:`\theta = 0`),
:math:`Mgl < 0` a hanging top, :math:`Mgl = 0` the free (Euler–Poinsot)
symmetric top.  The state is the library's Euler state
``(theta, phi, psi, theta_dot, phi_dot, omega3)`` with
:math:`\omega_3 = \dot\psi + \dot\varphi\cos\theta`.

Integrals (:meth:`LagrangeTop.integrals`): :math:`L_3 = I_3\omega_3`,
:math:`L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta` [kg m²/s] and
:math:`E = \tfrac12 I_1(\dot\theta^2 + \dot\varphi^2\sin^2\theta) + \tfrac12 I_3\omega_3^2 + Mgl\cos\theta` [J].
Eliminating :math:`\dot\varphi` gives :math:`E = \tfrac12 I_1\dot\theta^2 + V_{\rm eff}(\theta)`
with

.. math::

   V_{\rm eff}(\theta) = \frac{(L_z - L_3\cos\theta)^2}{2I_1\sin^2\theta}
                        + \frac{L_3^2}{2I_3} + Mgl\cos\theta \quad [\mathrm J].

(This is an energy, normalised so that the last identity holds exactly.  Glad,
Petersson and Rauch-Wojciechowski print the potential of the Lagrange top in
another normalisation — without the factor 1/2 and with the gravity term as
:math:`2mgl/I_1` — so their :math:`V_{LT}` is not this function.)  With
:math:`u = \cos\theta`,

.. math::

   \dot u^2 = f(u) = \frac{2}{I_1}\Bigl(E - \frac{L_3^2}{2I_3} - Mgl\,u\Bigr)(1-u^2)
                   - \Bigl(\frac{L_z - L_3u}{I_1}\Bigr)^2 \quad [\mathrm s^{-2}],

a cubic for :math:`Mgl \ne 0`.  Since :math:`f(\pm1)\le 0`, the motion fills
:math:`u_1\le u\le u_2` in :math:`[-1,1]`; the third root is :math:`u_3\ge 1`
for :math:`Mgl>0` and :math:`u_3\le -1` for :math:`Mgl<0`.

**Closed form** (:meth:`LagrangeTop.exact_motion`).  With :math:`\Delta = u_2-u_1`,

* :math:`Mgl > 0`: :math:`u = u_1 + \Delta\,\mathrm{sn}^2(x, k)`,
  :math:`k^2 = \Delta/(u_3-u_1)`, :math:`\omega^2 = Mgl(u_3-u_1)/(2I_1)`;
* :math:`Mgl < 0` (mirror image): :math:`u = u_2 - \Delta\,\mathrm{sn}^2(x, k)`,
  :math:`k^2 = \Delta/(u_2-u_3)`, :math:`\omega^2 = -Mgl(u_2-u_3)/(2I_1) = |Mgl|(u_2-u_3)/(2I_1)`;
* :math:`Mgl = 0`: the limit :math:`u_3\to\pm\infty`, :math:`k = 0`,
  :math:`u = u_1 + \Delta\sin^2 x`, :math:`\omega^2 = -a_2/4` with :math:`a_2 < 0`
  the leading coefficient of the quadratic :math:`f`;

with :math:`x = \omega t + x_0`.  (Check: with :math:`s,c,d = \mathrm{sn},\mathrm{cn},\mathrm{dn}`,
:math:`u-u_1 = \Delta s^2`, :math:`u_2-u = \Delta c^2`, :math:`u_3-u = (u_3-u_1)d^2`
and :math:`\dot u = 2\Delta\omega\,s c d`, so :math:`\dot u^2 = f(u)`; for
:math:`Mgl<0` the same with :math:`u_2-u = \Delta s^2`, :math:`u-u_1 = \Delta c^2`,
:math:`u-u_3 = (u_2-u_3)d^2`.)  In both signs, writing :math:`G = |2Mgl/I_1|\,D`
with :math:`D = u_3-u_1` resp. :math:`u_2-u_3`: :math:`\omega = \sqrt G/2`,
:math:`k^2 = |2Mgl/I_1|\Delta/G`.  The nutation period is :math:`T = 2K(k)/\omega`.

The azimuth and spin follow from partial fractions in :math:`1\mp u`:

.. math::

   \dot\varphi &= \frac{L_z - L_3u}{I_1(1-u^2)} = \frac{a}{1-u} + \frac{b}{1+u},\\
   \dot\psi &= \frac{L_3}{I_3} - \dot\varphi\,u
            = L_3\Bigl(\frac1{I_3}-\frac1{I_1}\Bigr) - \frac{a}{1-u} + \frac{b}{1+u},

:math:`a = (L_z-L_3)/(2I_1)`, :math:`b = (L_z+L_3)/(2I_1)`.  With
:math:`p_{\min} = 1-u_2` and :math:`q_{\min} = 1+u_1` (the closest approaches to the
poles), on the orbit each of :math:`1\mp u` is of one of two forms:

* :math:`d + \Delta\,\mathrm{cn}^2x = P(1-n\,\mathrm{sn}^2x)`, :math:`P = d+\Delta`,
  :math:`n = \Delta/P\in[0,1)` (for :math:`Mgl\ge0` this is :math:`1-u`, :math:`d = p_{\min}`;
  for :math:`Mgl<0` it is :math:`1+u`, :math:`d = q_{\min}`):
  :math:`\int dx/(d+\Delta\mathrm{cn}^2x) = \Pi(n;\mathrm{am}\,x,k)/P`;
* :math:`d + \Delta\,\mathrm{sn}^2x` (the other one), i.e. :math:`n = -\Delta/d`, which is
  large and negative near a pole, where the Carlson form of :math:`\Pi` below cancels.
  With :math:`y = x-K`, :math:`\mathrm{sn}\,x = \mathrm{cd}\,y`:
  :math:`d + \Delta\,\mathrm{cd}^2y = S(1-N\mathrm{sn}^2y)/\mathrm{dn}^2y`,
  :math:`S = d+\Delta`, :math:`N = (k^2d+\Delta)/S\in[k^2,1)`, so
  :math:`\int dx/(d+\Delta\mathrm{sn}^2x) = \frac1S\bigl[\frac{k^2}N\,y + (1-\frac{k^2}N)\,\Pi(N;\mathrm{am}\,y,k)\bigr]`,
  every term positive;

and :math:`\int_0^t dt'/(1\mp u) = [I(x) - I(x_0)]/\omega`.  Here
:math:`\Pi(n;\phi,m) = \sin\phi\,R_F(\cos^2\phi, 1-m\sin^2\phi, 1)
+ \tfrac n3\sin^3\phi\,R_J(\cos^2\phi, 1-m\sin^2\phi, 1, 1-n\sin^2\phi)`
(:math:`|\phi|\le\pi/2`, ``scipy.special.elliprf``/``elliprj``, with
:math:`1-n\sin^2\phi` formed as :math:`(1-n)+n\cos^2\phi`) and
:math:`\Pi(n;\phi+j\pi,m) = \Pi(n;\phi,m) + 2j\,\Pi(n,m)`,
:math:`\Pi(n,m) = R_F(0,1-m,1) + \tfrac n3R_J(0,1-m,1,1-n)`.  The argument is
reduced as :math:`x = x_r + 2jK`, :math:`|x_r|\le K`, so that
:math:`\mathrm{am}\,x = \mathrm{am}\,x_r + j\pi` with :math:`\sin\mathrm{am}\,x_r = \mathrm{sn}\,x_r`,
:math:`\cos\mathrm{am}\,x_r = \mathrm{cn}\,x_r \ge 0` (this is ``ellipj``'s ``ph``,
taken apart exactly).  Where :math:`p_{\min}` or :math:`q_{\min}` would be a small
difference of O(1) numbers, it is re-solved as the root of :math:`f` written in
:math:`v = 1\mp u` (whose constant term :math:`-(L_z\mp L_3)^2/I_1^2` is exact), so that
orbits passing close to a pole keep their accuracy.

Vector form (:meth:`LagrangeTop.vector_rhs`), regular at the poles: with the
angular momentum about the pivot :math:`\mathbf L = \mathbb I\omega`,
:math:`\mathbb I = I_1\mathbb 1 + (I_3-I_1)\hat 3\hat 3^{\mathsf T}`,

.. math::

   \dot{\mathbf L} = l\hat 3\times(-Mg\hat z) = Mgl\,\hat z\times\hat 3,\qquad
   \dot{\hat 3} = \omega\times\hat 3,

i.e. :math:`\dot\omega_3 = 0` and
:math:`I_1\dot\omega = Mgl\,\hat z\times\hat 3 - (I_3-I_1)\omega_3\,\omega\times\hat 3`.
The sign is that of the potential :math:`Mgl\,\hat z\cdot\hat 3`
(torque :math:`-\hat 3\times\partial V/\partial\hat 3`), and is checked against the
Euler–Lagrange equations in the tests.

The package, one subject per module:

* :mod:`ttlib.lagrange.integrals` — the integrals, the effective potential, the cubic and its roots;
* :mod:`ttlib.lagrange.elliptic` — the exact solution in elliptic functions, period and precession;
* :mod:`ttlib.lagrange.equations` — the equations of motion and their integration;
* :mod:`ttlib.lagrange.special` — kinds of nutation, sleeping tops, pendulums, steady precessions;
* :mod:`ttlib.lagrange.trajectory` — the record of a sampled motion;
* :mod:`ttlib.lagrange.top` — :class:`LagrangeTop`, the parameters with these functions as methods.
"""
from .integrals import STEADY_RTOL
from .special import CUSP_RTOL
from .top import LagrangeTop
from .trajectory import LagrangeTrajectory

__all__ = ["LagrangeTop", "LagrangeTrajectory", "CUSP_RTOL", "STEADY_RTOL"]
