r"""The friction laws of the sliding top: their names, the checks of their arguments, the Coulomb–Contensou factors.

The three laws are described in the docstring of :mod:`ttlib.sliding`.  This module holds their names and
default constants, the checks of a law's name, its smoothing speed and the patch radius, the rational
approximation of the Coulomb–Contensou force and torque, and the exact patch integrals it approximates
(by quadrature).
"""
from __future__ import annotations

import numpy as np

from ..validation import check_real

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
        Smoothing speed ε [m/s] of the Coulomb laws, finite and positive
        (checked for every law); ``0`` is allowed for ``"coulomb"``: the
        unregularised law, integrated with the switch between stick and slip
        of :mod:`ttlib.sliding.stick_slip`.

    Returns
    -------
    friction : str
    eps : float

    Raises
    ------
    ValueError
        If ``friction`` is not one of :data:`FRICTION_LAWS`, or ``eps`` is
        not a finite positive real number (or 0 for ``"coulomb"``).

    Examples
    --------
    >>> check_friction_law("coulomb", 1e-3)
    ('coulomb', 0.001)
    >>> check_friction_law("dry", 1e-3)
    Traceback (most recent call last):
    ...
    ValueError: friction must be one of ('viscous', 'coulomb', 'coulomb-contensou'), got 'dry'
    >>> check_friction_law("coulomb", 0.0)
    ('coulomb', 0.0)
    >>> check_friction_law("coulomb-contensou", 0.0)
    Traceback (most recent call last):
    ...
    ValueError: eps must be a positive smoothing speed [m/s] for 'coulomb-contensou' (0 only for 'coulomb'), got 0.0
    """
    if not isinstance(friction, str) or friction not in FRICTION_LAWS:
        raise ValueError(f"friction must be one of {FRICTION_LAWS}, got {friction!r}")
    eps = check_real("eps", eps)
    if not (eps > 0.0 or (eps == 0.0 and friction == "coulomb")):
        raise ValueError(f"eps must be a positive smoothing speed [m/s] for {friction!r} "
                         f"(0 only for 'coulomb'), got {eps!r}")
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
