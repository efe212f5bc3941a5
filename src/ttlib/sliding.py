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

``"coulomb-contensou"`` (Coulomb friction on a small contact patch)
    Coulomb's law on every element of a circular patch of radius
    :math:`a_c` (``patch_radius``, in m) with uniform pressure
    :math:`g_n/\pi a_c^2`, which turns with the spin :math:`\omega_z` about the
    normal while it slides (Contensou's coupling, in the form of Leine &
    Glocker 2003).  The patch integrals give a force antiparallel to
    :math:`v_A` and a drilling torque :math:`T\hat z` about the normal; they
    depend on the ratio of :math:`|v_A|` to :math:`w = a_c\omega_z`.  This
    module uses a rational approximation, with the factors k and t of
    :func:`contensou_factors`,

    .. math::

       F_f = -\mu g_n\, k\, v_A,\qquad T = \mu g_n a_c\, t,\qquad s = \sqrt{|v_A|^2+\varepsilon^2},

    which has the exact limits of the integrals: Coulomb's force
    :math:`\mu g_n` when the patch does not turn, the pure-spin torque
    :math:`\tfrac23\mu g_n a_c`, and the exact first-order slopes
    :math:`F_f \approx -\mu g_n v_A/|w|` for :math:`|v_A| \ll |w|` and
    :math:`T \approx -\mu g_n a_c w/(4|v_A|)` for :math:`|w| \ll |v_A|`; between
    them it is within 12 % (force) and 17 % (torque) of the exact integrals
    (:func:`contensou_patch_integrals`; ``tests/test_contensou.py``).  The
    same smoothing speed ε regularises both, and :math:`a_c = 0` is the
    ``"coulomb"`` law exactly.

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
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .integrals import vector_integrals
from .kinematics import as_initial_state, euler_to_vector, orientation_state
from .simulation import ATOL, MAX_STEPS, RTOL, Trajectory, check_steps, check_times, sample_path, solve
from .validation import check_mu, check_real

if TYPE_CHECKING:  # pragma: no cover
    from .top import TippeTop

__all__ = ["SlidingTrajectory", "sliding_rhs", "sliding_kernel", "simulate_sliding", "FRICTION_LAWS",
           "COULOMB_SMOOTHING", "PATCH_RADIUS", "check_friction_law", "check_patch_radius",
           "contensou_factors", "contensou_patch_integrals"]

_Z = np.array([0.0, 0.0, 1.0])
#: the integration stops when the contact condition's factor falls below this [-]
#: (without friction the factor is 1 + m (a x z).I^-1(a x z) >= 1)
SINGULAR_MARGIN = 1e-3
#: the friction laws of :func:`simulate_sliding` (see the module docstring)
FRICTION_LAWS = ("viscous", "coulomb", "coulomb-contensou")
#: default smoothing speed ε [m/s] of the regularised Coulomb law
COULOMB_SMOOTHING = 1e-3
#: default radius a_c [m] of the contact patch of the Coulomb–Contensou law (a Hertz contact of a
#: plastic sphere of a few cm under a few dozen grams has a radius of order 0.1 mm)
PATCH_RADIUS = 5e-4


def check_friction_law(friction: object, eps: object) -> tuple[str, float]:
    r"""Check a friction law's name and its smoothing speed.

    Parameters
    ----------
    friction : str
        One of :data:`FRICTION_LAWS`.
    eps : float
        Smoothing speed ε [m/s] of the Coulomb law, finite and positive
        (checked for every law, used by ``"coulomb"`` only).

    Returns
    -------
    friction : str
    eps : float

    Raises
    ------
    ValueError
        If ``friction`` is not one of :data:`FRICTION_LAWS`, or ``eps`` is
        not a finite positive real number.

    Examples
    --------
    >>> check_friction_law("coulomb", 1e-3)
    ('coulomb', 0.001)
    >>> check_friction_law("dry", 1e-3)
    Traceback (most recent call last):
    ...
    ValueError: friction must be one of ('viscous', 'coulomb', 'coulomb-contensou'), got 'dry'
    >>> check_friction_law("coulomb", 0.0)
    Traceback (most recent call last):
    ...
    ValueError: eps must be a positive smoothing speed [m/s], got 0.0
    """
    if not isinstance(friction, str) or friction not in FRICTION_LAWS:
        raise ValueError(f"friction must be one of {FRICTION_LAWS}, got {friction!r}")
    eps = check_real("eps", eps)
    if not eps > 0.0:
        raise ValueError(f"eps must be a positive smoothing speed [m/s], got {eps!r}")
    return friction, eps


def check_patch_radius(patch_radius: object) -> float:
    r"""Check the contact-patch radius :math:`a_c` of the Coulomb–Contensou law.

    Parameters
    ----------
    patch_radius : float
        Radius [m], finite and :math:`\ge 0` (0 is Coulomb's law).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``patch_radius`` is not a finite real number :math:`\ge 0`.

    Examples
    --------
    >>> check_patch_radius(5e-4)
    0.0005
    >>> check_patch_radius(-1e-3)
    Traceback (most recent call last):
    ...
    ValueError: patch_radius must be a non-negative radius [m], got -0.001
    """
    radius = check_real("patch_radius", patch_radius)
    if not radius >= 0.0:
        raise ValueError(f"patch_radius must be a non-negative radius [m], got {radius!r}")
    return radius


def contensou_factors(speed2, w, eps):
    r"""The regularised Coulomb–Contensou force and torque per unit μ g_n.

    With :math:`s = \sqrt{|v_A|^2+\varepsilon^2}`, :math:`w = a_c\omega_z`,
    :math:`W = \sqrt{w^2+\varepsilon^2}-\varepsilon` and
    :math:`W_\varepsilon = \sqrt{w^2+\varepsilon^2}`, returns :math:`k` and
    :math:`t` such that the friction force is :math:`F_f = -\mu g_n k\, v_A`
    and the drilling torque is :math:`T = \mu g_n a_c t`:

    .. math::

       k = \frac{W + 2s}{W^2 + sW + 2s^2},\qquad
       t = -\frac{w\,(\tfrac23 W_\varepsilon + \tfrac23 s)}
                 {W_\varepsilon^2 + sW_\varepsilon + \tfrac83 s^2}.

    A rational approximation of the integrals of Coulomb's law over a
    circular patch of uniform pressure (:func:`contensou_patch_integrals`,
    Leine & Glocker 2003).  In the ratio :math:`x = |v_A|/|w|` it reads
    :math:`k|v_A| = x(1+2x)/(1+x+2x^2)` and
    :math:`|t| = (\tfrac23 + \tfrac23 x)/(1 + x + \tfrac83 x^2)`, built to have
    the limits of the exact integrals, found by expanding their integrand:
    :math:`|F_f| \to \mu g_n` and :math:`|F_f| \approx \mu g_n x` (as x → ∞,
    resp. 0; no 1/x term at large x), :math:`|T| \to \tfrac23\mu g_n a_c` with no
    linear term in x, and :math:`|T| \approx \mu g_n a_c/(4x)` as x → ∞; the
    two free coefficients (2 and 2/3) minimise the largest relative error,
    which is below 12 % for the force and 17 % for the torque over
    :math:`10^{-3} \le x \le 10^3` (``tests/test_contensou.py``).  The
    first-order Padé approximant of the same integrals (Zhuravlev 1998;
    Kireenkov 2008), :math:`|F_f| = \mu g_n\, x/(x + 1)` and
    :math:`|T| = \tfrac23\mu g_n a_c/(1 + \tfrac83 x)`, has the same two
    slopes and no fitted coefficient, but errs by up to 41 % (force) and
    49 % (torque) over that range.  With
    :math:`a_c = 0` (w = 0), :math:`k = 1/s`: Coulomb's regularised law
    exactly.  Plain arithmetic: works on floats and on arrays alike.

    Parameters
    ----------
    speed2 : float or ndarray
        :math:`|v_A|^2` [m²/s²].
    w : float or ndarray
        :math:`a_c\omega_z` [m/s] (signed).
    eps : float
        Smoothing speed ε [m/s], > 0 (not validated).

    Returns
    -------
    k : float or ndarray
        [s/m], positive.
    t : float or ndarray
        [-], of the sign opposite to ``w``, :math:`|t| \le 2/3`.

    See Also
    --------
    contensou_patch_integrals : The exact integrals it approximates.

    Examples
    --------
    A patch that does not turn is Coulomb's law; a patch that only turns
    feels the torque 2/3 μ g_n a_c:

    >>> k, t = contensou_factors(0.1**2, 0.0, 1e-9)
    >>> round(k * 0.1, 9), t
    (1.0, -0.0)
    >>> k, t = contensou_factors(0.0, 0.1, 1e-9)
    >>> round(float(t), 6)
    -0.666667
    """
    s = (speed2 + eps * eps) ** 0.5
    we = (w * w + eps * eps) ** 0.5
    W = we - eps
    k = (W + 2.0 * s) / (W * W + s * W + 2.0 * s * s)
    t = -w * (2.0 / 3.0) * (we + s) / (we * we + s * we + (8.0 / 3.0) * s * s)
    return k, t


def contensou_patch_integrals(speed: float, w: float) -> tuple[float, float]:
    r"""Coulomb's law integrated over a turning circular patch of uniform pressure (exact, by quadrature).

    A patch of radius :math:`a_c` with uniform pressure slides with speed
    :math:`v` along :math:`e_1` and turns with :math:`\omega_z`; the element at
    :math:`(\rho, \phi)` slides with
    :math:`(v - \omega_z\rho\sin\phi,\ \omega_z\rho\cos\phi)` and feels
    Coulomb's force against it (Leine & Glocker 2003, eq. (2)).  In units of
    :math:`\mu g_n` (force) and :math:`\mu g_n a_c` (torque), with
    :math:`r = \rho/a_c` and :math:`w = a_c\omega_z`:

    .. math::

       f = \frac{1}{\pi}\int_0^1\!\!\int_0^{2\pi}
           \frac{v - w r\sin\phi}{|\cdot|}\, r\,d\phi\,dr,

       \tau = \frac{1}{\pi}\int_0^1\!\!\int_0^{2\pi}
           \frac{w r^2 - v r\sin\phi}{|\cdot|}\, r\,d\phi\,dr ,

    with :math:`|\cdot| = \sqrt{v^2 + w^2r^2 - 2vwr\sin\phi}`; the force is
    :math:`-\mu g_n f e_1` (the :math:`e_2` part vanishes by symmetry) and the
    torque :math:`-\mu g_n a_c \tau\,\hat z`.

    Parameters
    ----------
    speed : float
        Sliding speed :math:`v \ge 0` [m/s].
    w : float
        :math:`a_c\omega_z` [m/s].

    Returns
    -------
    f, tau : float
        The magnitudes above [-]: :math:`0 \le f \le 1`, :math:`|\tau| \le 2/3`.

    Raises
    ------
    ValueError
        If ``speed`` is negative or either is not finite, or both are 0
        (the set-valued sticking case).

    Examples
    --------
    >>> f, tau = contensou_patch_integrals(0.0, 1.0)
    >>> abs(round(f, 9)), round(tau, 6)
    (0.0, 0.666667)
    >>> contensou_patch_integrals(0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: the patch integrals are set-valued at speed = w = 0
    """
    from scipy.integrate import quad

    speed, w = check_real("speed", speed), check_real("w", w)
    if speed < 0.0:
        raise ValueError(f"speed must be >= 0, got {speed!r}")
    if speed == 0.0 and w == 0.0:
        raise ValueError("the patch integrals are set-valued at speed = w = 0")

    def inner(r, which):
        def g(phi):
            sn = np.sin(phi)
            n = np.sqrt(speed * speed + w * w * r * r - 2.0 * speed * w * r * sn)
            if n == 0.0:
                return 0.0
            num = (speed - w * r * sn) if which == 0 else (w * r * r - speed * r * sn)
            return num / n
        # the integrand has a kink where the element is at rest (w r = v, phi = pi/2)
        return quad(g, -np.pi / 2, 3 * np.pi / 2, points=[np.pi / 2], limit=200, epsabs=1e-12)[0] * r

    kink = [speed / abs(w)] if w != 0.0 and 0.0 < speed / abs(w) < 1.0 else None
    f = quad(inner, 0.0, 1.0, args=(0,), points=kink, limit=200, epsabs=1e-11)[0] / np.pi
    tau = quad(inner, 0.0, 1.0, args=(1,), points=kink, limit=200, epsabs=1e-11)[0] / np.pi
    return float(f), float(tau)


@dataclass(frozen=True)
class SlidingTrajectory(Trajectory):
    r"""A rolling-and-sliding motion: a :class:`~ttlib.simulation.Trajectory` plus the contact data.

    ``D`` is evaluated with Routh's formula but is not conserved here; ``lam``
    is (Jellett), and ``E`` decreases.

    Attributes
    ----------
    sliding_velocity : ndarray, shape (N, 3)
        :math:`v_A` [m/s] (horizontal).
    mu : float
        Friction coefficient: [s/m] for the viscous law, [-] for the Coulomb laws.
    friction : str
        The friction law, one of :data:`FRICTION_LAWS`.
    eps : float
        The smoothing speed of the Coulomb laws [m/s].
    patch_radius : float
        The contact-patch radius of the Coulomb–Contensou law [m].
    drilling_torque : ndarray, shape (N,)
        The friction torque :math:`T` about the normal :math:`\hat z` [N m]
        (zero except for ``"coulomb-contensou"``).
    contact_lost_at : float or None
        Time at which the normal force reached zero (the integration stops
        there: the model does not describe a jumping top), else ``None``.
    contact_factor : ndarray, shape (N,)
        The factor :math:`c = 1 + mR\alpha(p\times\hat 3)_z` [-] of the contact
        condition (without friction
        :math:`c = 1 + m\,(a\times\hat z)\cdot\mathbb I^{-1}(a\times\hat z) \ge 1`;
        see :func:`sliding_kernel`).
    singular_at : float or None
        Time at which the contact condition became singular (its factor fell
        to ``SINGULAR_MARGIN``; the friction law then leaves the normal force
        undetermined, Painlevé's paradox); the integration stops there.

    See Also
    --------
    simulate_sliding : Makes a sliding trajectory.

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3)
    >>> traj.contact_lost_at, traj.singular_at, traj.sliding_velocity.shape
    (None, None, (11, 3))
    >>> bool(np.all(traj.contact_factor > 1.0))
    True
    """

    sliding_velocity: NDArray = None  # type: ignore[assignment]
    contact_factor: NDArray = None  # type: ignore[assignment]
    mu: float = np.nan
    friction: str = "viscous"
    eps: float = COULOMB_SMOOTHING
    patch_radius: float = PATCH_RADIUS
    drilling_torque: NDArray = None  # type: ignore[assignment]
    contact_lost_at: float | None = None
    singular_at: float | None = None

    @property
    def contact_velocity(self) -> NDArray:  # noqa: D401 - same meaning as the base class
        """The sliding velocity :math:`v_A`, the velocity of the material point at the contact.

        Returns
        -------
        ndarray, shape (N, 3)
            :math:`v_A` [m/s], horizontal.
        """
        return self.sliding_velocity


def _inertia_inverse_apply(top: "TippeTop", e3: NDArray, x: NDArray) -> NDArray:
    r""":math:`\mathbb I^{-1}x = \frac{1}{I_1}[x - \frac{I_3-I_1}{I_3}(x\cdot\hat 3)\hat 3]`."""
    return (x - (top.I3 - top.I1) / top.I3 * np.dot(x, e3) * e3) / top.I1


def _dynamics(top: "TippeTop", x: NDArray, mu: float, friction: str = "viscous",
              eps: float = COULOMB_SMOOTHING, patch_radius: float = PATCH_RADIUS):
    omega, e3, b1, vxy = x[:3], x[3:6], x[6:9], x[11:13]
    a = top.R * (top.alpha * e3 - _Z)
    e3dot = np.cross(omega, e3)
    v = np.array([vxy[0], vxy[1], -top.R * top.alpha * e3dot[2]])
    vA = v + np.cross(omega, a)
    tau = 0.0
    if friction == "coulomb":
        kappa = mu / np.sqrt(vA[0] ** 2 + vA[1] ** 2 + eps ** 2)
    elif friction == "coulomb-contensou":
        k, t = contensou_factors(vA[0] ** 2 + vA[1] ** 2, patch_radius * omega[2], eps)
        kappa, tau = mu * k, mu * patch_radius * t
    else:
        kappa = mu
    u = _Z - kappa * vA
    p = _inertia_inverse_apply(top, e3, np.cross(a, u) + tau * _Z)
    q = (top.I3 - top.I1) * np.dot(omega, e3) * _inertia_inverse_apply(top, e3, e3dot)
    Ra = top.R * top.alpha
    gn = (top.g + Ra * (np.cross(q, e3)[2] - np.cross(omega, e3dot)[2])) / (1.0 / top.m + Ra * np.cross(p, e3)[2])
    omega_dot = gn * p - q
    F = gn * u
    return omega_dot, e3dot, np.cross(omega, b1), v, vA, F, gn, gn * tau


def sliding_rhs(top: "TippeTop", t: float, x: ArrayLike, mu: float, friction: str = "viscous",
                eps: float = COULOMB_SMOOTHING, patch_radius: float = PATCH_RADIUS) -> NDArray:
    r"""Right-hand side of the rolling-and-sliding equations.

    :math:`\dot\omega = g_n p - q`, :math:`\dot{\hat 3} = \omega\times\hat 3`,
    :math:`\dot b_1 = \omega\times b_1`, :math:`\dot s_{xy} = v_{xy}`,
    :math:`\dot v_{xy} = F_{xy}/m` with :math:`F = g_n(\hat z - \kappa v_A)` and
    the normal force :math:`g_n` of the module docstring (κ = μ for the
    viscous law, :math:`\mu/\sqrt{|v_A|^2+\varepsilon^2}` for Coulomb's,
    :math:`\mu k` of :func:`contensou_factors` for Coulomb–Contensou, which
    adds the drilling torque to :math:`\dot\omega`).

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    t : float
        Time [s] (unused: the system is autonomous).
    x : array_like, shape (13,)
        ``(omega[3], e3[3], b1[3], s_x, s_y, v_x, v_y)``: angular velocity
        [rad/s], symmetry axis and body axis [-], horizontal position [m] and
        velocity [m/s] of the centre of mass.  Not validated.
    mu : float
        Friction coefficient ([s/m] viscous, [-] Coulomb).
    friction : str, optional
        One of :data:`FRICTION_LAWS`; default ``"viscous"`` (not validated).
    eps : float, optional
        Smoothing speed of the Coulomb laws [m/s] (not validated).
    patch_radius : float, optional
        Contact-patch radius :math:`a_c` [m] of the Coulomb–Contensou law
        (not validated).

    Returns
    -------
    ndarray, shape (13,)
        The time derivative of ``x`` [rad/s², 1/s, 1/s, m/s, m/s²].

    See Also
    --------
    sliding_kernel : The fast scalar version used by the integrator.

    Examples
    --------
    On a frictionless plane no horizontal force acts, so the centre of mass
    keeps its horizontal velocity:

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> x = np.concatenate([orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0]), [0, 0, 0.01, -0.02]])
    >>> sliding_rhs(top, 0.0, x, 0.0)[11:].tolist()
    [0.0, 0.0]
    """
    x = np.asarray(x, dtype=float)
    omega_dot, e3dot, b1dot, v, _, F, _, _ = _dynamics(top, x, mu, friction, eps, patch_radius)
    return np.concatenate([omega_dot, e3dot, b1dot, v[:2], F[:2] / top.m])


def simulate_sliding(top: "TippeTop", y0: ArrayLike, t_eval: ArrayLike, mu: float,
                     friction: str = "viscous", *, eps: float = COULOMB_SMOOTHING,
                     patch_radius: float = PATCH_RADIUS, v0: ArrayLike | None = None, rtol: float = RTOL, atol: float = ATOL,
                     max_step: float = np.inf, max_steps: float = MAX_STEPS) -> SlidingTrajectory:
    r"""Integrate a rolling-and-sliding motion with viscous, (regularised) Coulomb or Coulomb–Contensou friction.

    The friction force is :math:`F_f = -\mu g_n v_A` (``"viscous"``),
    :math:`F_f = -\mu g_n v_A/\sqrt{|v_A|^2+\varepsilon^2}` (``"coulomb"``),
    or that of :func:`contensou_factors` with a drilling torque about the
    normal (``"coulomb-contensou"``), see the module docstring.

    Parameters
    ----------
    top : TippeTop
        The top's parameters.
    y0 : array_like, shape (6,)
        Initial Euler state ``(theta, phi, psi, theta_dot, phi_dot, omega3)``
        [rad, rad/s].
    t_eval : array_like, shape (N,)
        Strictly increasing output times [s].
    mu : float
        Friction coefficient, ``mu >= 0`` (``mu = 0`` is a frictionless
        plane): [s/m] for the viscous law, dimensionless for Coulomb's.
    friction : str, optional
        The friction law, one of :data:`FRICTION_LAWS`; default ``"viscous"``, the paper's.
    eps : float, optional
        Smoothing speed ε [m/s] of the Coulomb laws, ``eps > 0``; default
        :data:`COULOMB_SMOOTHING` (1e-3 m/s).  Unused by the viscous law.
    patch_radius : float, optional
        Radius :math:`a_c` [m] of the contact patch of the Coulomb–Contensou
        law, ``>= 0``; default :data:`PATCH_RADIUS` (0.5 mm).  Used by
        ``"coulomb-contensou"`` only.
    v0 : array_like, shape (2,), optional
        Initial horizontal velocity of the centre of mass [m/s].  Default:
        the rolling value :math:`-(\omega\times a)_{xy}`, so that the top
        starts without sliding.
    rtol, atol, max_step, max_steps : float, optional
        Solver settings, as in :func:`ttlib.simulation.simulate`.

    Returns
    -------
    SlidingTrajectory
        Stops early if the normal force vanishes (``contact_lost_at``) or the
        contact condition becomes singular (``singular_at``).

    Raises
    ------
    ValueError
        If ``mu`` is not a finite non-negative real number; if ``friction``
        is not one of :data:`FRICTION_LAWS` or ``eps`` not a finite positive
        number, or ``patch_radius`` not a finite number >= 0; if ``y0`` is not
        a finite state of shape (6,); if ``t_eval`` is not a finite strictly
        increasing 1-D array of at least 2 times; if ``v0`` is not finite of
        shape (2,); if the initial contact factor is not above
        ``SINGULAR_MARGIN`` (friction too strong, Painlevé's paradox); if the
        initial normal force is not positive; if ``rtol``/``atol`` is not
        positive; if the run is expected to take more than ``max_steps``
        solver steps.
    RuntimeError
        If the solver fails.

    See Also
    --------
    ttlib.simulation.simulate : The rolling top.

    Examples
    --------
    The inversion starts: Jellett's λ is conserved, the energy decreases.

    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3)
    >>> bool(np.ptp(traj.lam) < 1e-12 * abs(traj.lam[0])), bool(np.all(np.diff(traj.E) < 0))
    (True, True)
    >>> simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], [0.0, 1.0], -0.1)
    Traceback (most recent call last):
    ...
    ValueError: mu must be a finite non-negative number, got -0.1

    Coulomb friction with μ = 0.3: the friction force never exceeds μ g_n.

    >>> traj = simulate_sliding(top, [0.1, 0, 0, 0, 0, 100.0], np.linspace(0, 0.5, 11), 0.3, "coulomb")
    >>> bool(np.all(np.hypot(*traj.tangential_force.T) <= 0.3 * traj.normal_force))
    True
    """
    mu = check_mu(mu)
    friction, eps = check_friction_law(friction, eps)
    patch_radius = check_patch_radius(patch_radius)
    y0 = as_initial_state(y0)
    t = check_times(t_eval)
    check_steps(top, y0, t, rtol, max_step, max_steps)
    vec0 = euler_to_vector(y0)
    omega0, e30 = vec0[:3], vec0[3:]
    if v0 is None:
        v0 = -np.cross(omega0, top.R * (top.alpha * e30 - _Z))[:2]
    else:
        v0 = np.asarray(v0, dtype=float)
        if v0.shape != (2,) or not np.all(np.isfinite(v0)):
            raise ValueError(f"v0 must be a finite horizontal velocity of shape (2,), got {v0!r}")
    state0 = np.concatenate([orientation_state(y0), [0.0, 0.0], v0])
    kernel = sliding_kernel(top, mu, friction, eps, patch_radius)
    _, gn0, c0 = kernel(state0)
    if not c0 > SINGULAR_MARGIN:
        raise ValueError(f"the friction is too strong for this state: the contact condition's factor "
                         f"1 + m R alpha (p x e3)_z = {c0:.6g} is not positive, so the normal force is "
                         "undetermined (Painleve's frictional paradox)")
    if not gn0 > 0.0:
        raise ValueError(f"the initial state needs a normal force g_n = {gn0:.6g} N <= 0: "
                         "the top would leave the plane at once, which this model does not describe")

    def lift_off(_t, x):
        return kernel(x)[1]
    lift_off.terminal = True
    lift_off.direction = -1

    def singular(_t, x):
        return kernel(x)[2] - SINGULAR_MARGIN
    singular.terminal = True
    singular.direction = -1

    sol, t_out, fine = solve(lambda _t, x: kernel(x)[0], state0, t, rtol, atol,
                             max_step, events=[lift_off, singular])
    lost = float(sol.t_events[0][0]) if sol.t_events[0].size else None
    sing = float(sol.t_events[1][0]) if sol.t_events[1].size else None
    x, angles = sample_path(sol, t_out, fine)
    rows = [_dynamics(top, x[:, i], mu, friction, eps, patch_radius) for i in range(x.shape[1])]
    v = np.array([r[3] for r in rows])
    vA = np.array([r[4] for r in rows])
    F = np.array([r[5] for r in rows])
    torque = np.array([r[7] for r in rows], dtype=float)
    e3 = x[3:6]
    D, lam, E = vector_integrals(top, x[:6], com_velocity=v.T)
    com = np.vstack([x[9], x[10], top.R * (1.0 - top.alpha * e3[2])])
    return SlidingTrajectory(
        t=t_out, **angles,
        omega=x[:3].T.copy(), e3=e3.T.copy(), com=com.T.copy(), com_velocity=v,
        D=D, lam=lam, E=E, force=F, solver_message=sol.message, nfev=int(sol.nfev),
        _R=top.R, _alpha=top.alpha, _I3=top.I3, sliding_velocity=vA, contact_factor=np.array([kernel(x[:, i])[2] for i in range(x.shape[1])]),
        mu=mu, friction=friction, eps=eps, patch_radius=patch_radius, drilling_torque=torque,
        contact_lost_at=lost, singular_at=sing)


def sliding_kernel(top: "TippeTop", mu: float, friction: str = "viscous", eps: float = COULOMB_SMOOTHING,
                   patch_radius: float = PATCH_RADIUS
                   ) -> Callable[[Sequence[float]], tuple[list[float], float, float]]:
    r"""A fast scalar version of :func:`sliding_rhs` for the integrator.

    Returns ``f(x) -> (dx, g_n, c)`` with plain floats: the derivative of the
    13-component state, the normal force, and :math:`c = 1 + mR\alpha(p\times\hat 3)_z`,
    the factor that multiplies :math:`g_n/m` in the contact condition (without
    friction :math:`c = 1 + m\,(a\times\hat z)\cdot\mathbb I^{-1}(a\times\hat z) \ge 1`;
    where it reaches 0 the normal force is undetermined, the
    frictional singularity known as Painlevé's paradox).  Same formulas as
    the module docstring, written out component by
    component; tested against :func:`sliding_rhs`.

    The formulas use only arithmetic, so the kernel is also a vectorised
    one: given 13 arrays of one shape (``x`` of shape (13, n)) and ``mu`` a
    float or an array of that shape, it returns arrays (the batch integrator
    :mod:`ttlib.inversion_map` uses it so).

    Parameters
    ----------
    top : TippeTop
        The top's parameters (read once, when the kernel is made).
    mu : float or ndarray
        Friction coefficient ([s/m] viscous, [-] Coulomb; not validated).
    friction : str, optional
        One of :data:`FRICTION_LAWS`; default ``"viscous"`` (not validated).
    eps : float, optional
        Smoothing speed of the Coulomb laws [m/s] (not validated).
    patch_radius : float, optional
        Contact-patch radius [m] of the Coulomb–Contensou law (not validated).

    Returns
    -------
    callable
        ``f(x)`` for a sequence ``x`` of 13 floats (the state of
        :func:`sliding_rhs`), returning ``(dx, g_n, c)``: ``dx`` a list of
        13 floats, ``g_n`` the normal force [N], ``c`` the contact factor [-].

    Examples
    --------
    >>> import numpy as np
    >>> from ttlib.top import DEFAULT_TOP as top
    >>> from ttlib.kinematics import orientation_state
    >>> x = np.concatenate([orientation_state([0.7, 0.3, 1.1, 0.5, 2.0, 40.0]), [0, 0, 0.01, -0.02]])
    >>> dx, g_n, c = sliding_kernel(top, 0.3)(x)
    >>> bool(np.allclose(dx, sliding_rhs(top, 0.0, x, 0.3), rtol=1e-12))
    True
    >>> dx, g_n, c = sliding_kernel(top, 0.3, "coulomb", 1e-3)(x)
    >>> bool(np.allclose(dx, sliding_rhs(top, 0.0, x, 0.3, "coulomb", 1e-3), rtol=1e-12))
    True
    >>> dxc, _, _ = sliding_kernel(top, 0.3, "coulomb-contensou", 1e-3, 5e-4)(x)
    >>> bool(np.allclose(dxc, sliding_rhs(top, 0.0, x, 0.3, "coulomb-contensou", 1e-3, 5e-4), rtol=1e-12))
    True

    Vectorised over two states (columns), with one μ each:

    >>> X = np.column_stack([x, x])
    >>> dX, g_n2, c2 = sliding_kernel(top, np.array([0.3, 0.3]), "coulomb", 1e-3)(X)
    >>> bool(np.allclose(np.array(dX)[:, 1], dx, rtol=1e-14)), g_n2.shape
    (True, (2,))

    Without friction the factor is the closed form above:

    >>> e3 = x[3:6]
    >>> axz = np.cross(top.R * (top.alpha * e3 - [0, 0, 1]), [0, 0, 1])
    >>> I_inv_axz = (axz - (top.I3 - top.I1) / top.I3 * (axz @ e3) * e3) / top.I1
    >>> bool(np.isclose(sliding_kernel(top, 0.0)(x)[2], 1 + top.m * axz @ I_inv_axz))
    True
    """
    m, R, al, I1, I3, grav = top.m, top.R, top.alpha, top.I1, top.I3, top.g
    dI = I3 - I1
    Ra = R * al
    k = dI / I3
    coulomb = friction == "coulomb"
    contensou = friction == "coulomb-contensou"
    eps2 = eps * eps

    def f(x):
        w1, w2, w3, n1, n2, n3, b1, b2, b3, _, _, vx, vy = x
        a1, a2, a3 = Ra * n1, Ra * n2, Ra * n3 - R
        d1, d2, d3 = w2 * n3 - w3 * n2, w3 * n1 - w1 * n3, w1 * n2 - w2 * n1   # e3_dot
        vz = -Ra * d3
        # v_A = v + omega x a (horizontal)
        vA1, vA2 = vx + w2 * a3 - w3 * a2, vy + w3 * a1 - w1 * a3
        tau = 0.0
        if coulomb:
            kap = mu / (vA1 * vA1 + vA2 * vA2 + eps2) ** 0.5
        elif contensou:
            kc, tc = contensou_factors(vA1 * vA1 + vA2 * vA2, patch_radius * w3, eps)
            kap, tau = mu * kc, mu * patch_radius * tc
        else:
            kap = mu
        u1 = -kap * vA1
        u2 = -kap * vA2
        u3 = 1.0 - kap * (vz + w1 * a2 - w2 * a1)
        # p = I^-1 (a x u + tau z)
        c1, c2, c3 = a2 * u3 - a3 * u2, a3 * u1 - a1 * u3, a1 * u2 - a2 * u1 + tau
        cn = k * (c1 * n1 + c2 * n2 + c3 * n3)
        p1, p2, p3 = (c1 - cn * n1) / I1, (c2 - cn * n2) / I1, (c3 - cn * n3) / I1
        # q = dI (omega.e3) I^-1 e3_dot ; e3_dot is orthogonal to e3, so I^-1 e3_dot = e3_dot / I1
        wn = dI * (w1 * n1 + w2 * n2 + w3 * n3) / I1
        q1, q2, q3 = wn * d1, wn * d2, wn * d3
        qxe = q1 * n2 - q2 * n1
        wxd = w1 * d2 - w2 * d1
        pxe = p1 * n2 - p2 * n1
        den = 1.0 / m + Ra * pxe
        gn = (grav + Ra * (qxe - wxd)) / den
        return ([gn * p1 - q1, gn * p2 - q2, gn * p3 - q3, d1, d2, d3,
                 w2 * b3 - w3 * b2, w3 * b1 - w1 * b3, w1 * b2 - w2 * b1,
                 vx, vy, gn * u1 / m, gn * u2 / m], gn, m * den)

    return f
