r"""The friction laws of the sliding top: their names, the checks of their arguments, the Coulomb–Contensou factors.

The three laws are described in the docstring of :mod:`ttlib.sliding`.  This module holds their names and
default constants, the checks of a law's name, its smoothing speed and the patch radius, the Coulomb–Contensou
force and torque (:func:`contensou_factors`, regularised at the sticking point), and the integrals of Coulomb's
law over the turning patch they are made of, in closed form (complete elliptic integrals,
:func:`contensou_closed_form`) and by quadrature (:func:`contensou_patch_integrals`, the independent check).
"""
from __future__ import annotations

import numpy as np
from scipy.special import ellipe, ellipkm1, hyp2f1

from ..validation import check_finite, check_real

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


#: below this parameter m the patch functions are scipy's hypergeometric 2F1 (their closed forms cancel there)
_SERIES_BELOW = 0.05
#: the smallest positive float: (1 - m) K(m) is evaluated as p K(max(p, _TINY)), 0 at p = 1 - m = 0
_TINY = float(np.finfo(float).tiny)
def _where(scalar: bool, cond, a, b):
    """``numpy.where`` for arrays, a plain conditional for scalars (the fast path of the scalar kernel)."""
    return (a if cond else b) if scalar else np.where(cond, a, b)


def _patch_functions(s, W, torque: bool):
    r"""The exact patch functions of the ratio :math:`x = s/W` (:math:`s, W \ge 0`, not both 0).

    With :math:`q = \min(s, W)/\max(s, W)`, :math:`m = q^2` and the complete
    elliptic integrals :math:`K(m)`, :math:`E(m)`, returns :math:`g(m)` (if not
    ``torque``), so that :math:`f = g` for :math:`x \ge 1` and :math:`f = x g`
    for :math:`x < 1`, or :math:`\tau` (if ``torque``); see
    :func:`contensou_closed_form` for the formulas.  Written with
    :math:`B = (E - (1-m)K)/m` and :math:`(1-m)D = (1-m)(K - E)/m`, which stay
    finite at :math:`m = 1`, and below :math:`m = 0.05`, where the closed forms
    lose digits by cancellation, with :math:`g = {}_2F_1(-\tfrac12,\tfrac12;2;m)` and
    :math:`h = {}_2F_1(\tfrac12,\tfrac12;3;m)/4` (``scipy.special.hyp2f1``).
    Python (or numpy) floats in, float out; arrays in, array out.
    """
    scalar = isinstance(s, float) and isinstance(W, float)
    hi, lo = (max(s, W), min(s, W)) if scalar else (np.maximum(s, W), np.minimum(s, W))
    q = lo / hi
    m = q * q
    p = (hi - lo) * (hi + lo) / (hi * hi)       # 1 - m, without the rounding of 1 - q^2 near x = 1
    E, pK = (float(ellipe(m)), p * float(ellipkm1(max(p, _TINY)))) if scalar else \
        (ellipe(m), p * ellipkm1(np.maximum(p, _TINY)))   # pK = (1 - m) K(m), 0 at m = 1 where K is infinite
    small = m < _SERIES_BELOW
    ms = _where(scalar, small, _SERIES_BELOW, m)   # the closed forms are used for m >= _SERIES_BELOW only
    B, pD = (E - pK) / ms, (pK - p * E) / ms
    if not torque:
        return _where(scalar, small, _plain(hyp2f1(-0.5, 0.5, 2.0, m))[0], (2.0 * B + pD) * (4.0 / (3.0 * np.pi)))
    h = _where(scalar, small, _plain(hyp2f1(0.5, 0.5, 3.0, m))[0] / 4.0,
               (pD + (3.0 * m - 1.0) * B) / ms * (4.0 / (9.0 * np.pi)))
    inside = ((4.0 - 2.0 * m) * E - pK) * (4.0 / (9.0 * np.pi))
    return _where(scalar, s >= W, q * h, inside)


def _plain(*values):
    """The values as Python floats if they are scalars (0-d), else unchanged: float in, float out."""
    return tuple(float(v) for v in values) if np.ndim(values[0]) == 0 else values


def contensou_factors(speed2, w, eps):
    r"""The regularised Coulomb–Contensou force and torque per unit μ g_n (the exact patch integrals).

    With :math:`s = \sqrt{|v_A|^2+\varepsilon^2}`, :math:`w = a_c\omega_z`,
    :math:`W_\varepsilon = \sqrt{w^2+\varepsilon^2}` and
    :math:`W = W_\varepsilon - \varepsilon`, returns :math:`k` and :math:`t` such
    that the friction force is :math:`F_f = -\mu g_n k\, v_A` and the drilling
    torque is :math:`T = \mu g_n a_c t`:

    .. math::

       k = \frac{f(s/W)}{s},\qquad
       t = -\frac{w}{W_\varepsilon}\,\tau(s/W_\varepsilon),

    where :math:`f(x)` and :math:`\tau(x)` are the exact integrals of Coulomb's
    law over a circular patch of uniform pressure that slides with speed
    :math:`x\,|a_c\omega_z|` (:func:`contensou_closed_form`, in complete
    elliptic integrals).  For :math:`|v_A|, |w| \gg \varepsilon` this is the
    exact Coulomb–Contensou law, :math:`|F_f| = \mu g_n f(|v_A|/|w|)` and
    :math:`|T| = \mu g_n a_c \tau(|v_A|/|w|)`.  The law is set-valued at
    :math:`v_A = \omega_z = 0` (a sticking patch); the smoothing speed ε
    replaces that point by a Lipschitz law, as in the ``"coulomb"`` law: near
    :math:`v_A = 0` the force is viscous with coefficient of order
    :math:`\mu g_n/\max(\varepsilon, |w|)` and near :math:`w = 0` the torque is
    :math:`\propto w`.  The force uses :math:`W` (0 at :math:`w = 0`) so that
    :math:`a_c = 0` gives :math:`k = f(\infty)/s = 1/s`, Coulomb's regularised
    law exactly; the torque uses :math:`W_\varepsilon`, so that a pure spin
    :math:`|w| \gg \varepsilon` feels :math:`|t| = \tau(\varepsilon/|w|) \to 2/3`.
    The force is :math:`\le \mu g_n`, the torque :math:`\le \tfrac23\mu g_n a_c`,
    and both dissipate energy.  Works on floats and on arrays alike (scipy's
    elliptic integrals are ufuncs).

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
    contensou_closed_form : The exact integrals f and τ.
    contensou_patch_integrals : The same integrals by quadrature.

    Examples
    --------
    A patch that does not turn is Coulomb's law; a patch that only turns
    feels the torque 2/3 μ g_n a_c:

    >>> k, t = contensou_factors(0.1**2, 0.0, 1e-9)
    >>> round(k * 0.1, 9), t
    (1.0, -0.0)
    >>> k, t = contensou_factors(0.0, 0.1, 1e-9)
    >>> round(t, 6)
    -0.666667

    Sliding as fast as the rim of the patch turns (x = 1), the force is
    :math:`8/(3\pi)` and the torque :math:`8/(9\pi)` of their maxima:

    >>> k, t = contensou_factors(0.1**2, 0.1, 1e-12)
    >>> round(k * 0.1 * 3 * np.pi / 8, 9), round(-t * 9 * np.pi / 8, 9)
    (1.0, 1.0)
    """
    s = (speed2 + eps * eps) ** 0.5
    we = (w * w + eps * eps) ** 0.5
    W = we - eps
    hi = max(s, W) if isinstance(s, float) and isinstance(W, float) else np.maximum(s, W)
    return _patch_functions(s, W, torque=False) / hi, -w / we * _patch_functions(s, we, torque=True)


def contensou_closed_form(speed, w):
    r"""Coulomb's law integrated over a turning circular patch of uniform pressure, in closed form.

    The integrals f and τ of :func:`contensou_patch_integrals` (force in units
    of :math:`\mu g_n`, torque in units of :math:`\mu g_n a_c`) depend on
    :math:`x = v/|w|` only.  With :math:`K(m)`, :math:`E(m)` the complete
    elliptic integrals of parameter m (scipy's convention):

    .. math::

       x \le 1 &:\quad f = \frac{4}{3\pi x}\big[(1+x^2)E(x^2) - (1-x^2)K(x^2)\big],

       &\quad\ \tau = \frac{4}{9\pi}\big[(4-2x^2)E(x^2) - (1-x^2)K(x^2)\big],

       x \ge 1 &:\quad f = \frac{4}{3\pi}\big[(x^2+1)E(x^{-2}) - (x^2-1)K(x^{-2})\big],

       &\quad\ \tau = \frac{4}{9\pi x}\big[x^2(4-2x^2)E(x^{-2}) + (x^2-1)(2x^2-3)K(x^{-2})\big].

    Derivation: the element at ρ slides with :math:`\omega_z\hat z\times(\rho - P)`,
    P the instantaneous centre at distance :math:`x a_c` from the centre, so
    with :math:`\Phi(P) = \int_{\rm patch}|\rho - P|\,dA` (patch radius 1) the
    force is :math:`f = \Phi'(x)/\pi` and the torque
    :math:`\tau = (\Phi - x\Phi')/\pi`.  The angular integral is
    :math:`\int_0^{2\pi}|\rho - P|\,d\phi = 4a[2E(b^2/a^2) - (1-b^2/a^2)K(b^2/a^2)]`
    (a, b the larger and smaller of ρ and x), and the radial one gives
    :math:`\Phi = \tfrac49[(7 + x^2)E(x^2) - 4(1-x^2)K(x^2)]` for x ≤ 1 and
    :math:`\Phi = \tfrac49 x^3[(1+7x^{-2})E(x^{-2}) - (1-x^{-2})(1+3x^{-2})K(x^{-2})]`
    for x ≥ 1 (found by fitting this form to 30-digit quadrature, checked
    against :func:`contensou_patch_integrals` to 1e-10 in ``tests/test_contensou.py``).
    Contensou (1963) and Zhuravlev (1998) give these integrals in elliptic
    integrals; the forms here are derived as above and checked independently.
    Both f and τ are continuous at x = 1 (:math:`f = 8/3\pi`,
    :math:`\tau = 8/9\pi`); their limits: :math:`f = x - x^3/8 + \dots`,
    :math:`\tau = \tfrac23 - x^2/2 + \dots` as x → 0 and
    :math:`f = 1 - 1/(8x^2) + \dots`, :math:`\tau = 1/(4x) + \dots` as x → ∞.
    For x ≥ 1, :math:`f = {}_2F_1(-\tfrac12,\tfrac12;2;x^{-2})` and
    :math:`\tau = {}_2F_1(\tfrac12,\tfrac12;3;x^{-2})/(4x)`, and for x ≤ 1,
    :math:`f = x\,{}_2F_1(-\tfrac12,\tfrac12;2;x^2)`; these (``scipy.special.hyp2f1``)
    are used where the closed forms cancel, :math:`\min(x, 1/x)^2 < 0.05`.

    Parameters
    ----------
    speed : float or array_like
        Sliding speed :math:`v \ge 0` [m/s].
    w : float or array_like
        :math:`a_c\omega_z` [m/s] (broadcast against ``speed``).

    Returns
    -------
    f, tau : float or ndarray
        :math:`0 \le f \le 1`, :math:`0 \le \tau \le 2/3` (magnitudes).

    Raises
    ------
    ValueError
        If any ``speed`` is negative, any value is not finite, or
        ``speed = w = 0`` anywhere (the set-valued sticking case).

    See Also
    --------
    contensou_patch_integrals : The same integrals by quadrature.

    Examples
    --------
    >>> f, tau = contensou_closed_form(1.0, 1.0)
    >>> round(f * 3 * np.pi / 8, 12), round(tau * 9 * np.pi / 8, 12)
    (1.0, 1.0)
    >>> f, tau = contensou_closed_form([0.0, 1e3], 1.0)
    >>> f.round(6).tolist(), tau.round(6).tolist()
    ([0.0, 1.0], [0.666667, 0.00025])
    >>> contensou_closed_form(0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: the patch integrals are set-valued at speed = w = 0
    """
    speed, w = check_finite("speed", speed), check_finite("w", w)
    if np.any(speed < 0.0):
        raise ValueError(f"speed must be >= 0, got {float(speed.min())!r}")
    speed, W = np.broadcast_arrays(speed, np.abs(w))
    if np.any((speed == 0.0) & (W == 0.0)):
        raise ValueError("the patch integrals are set-valued at speed = w = 0")
    f = _patch_functions(speed, W, torque=False) * np.minimum(1.0, np.divide(speed, W, out=np.ones_like(speed),
                                                                             where=W > 0.0))
    return _plain(f, _patch_functions(speed, W, torque=True))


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
            n = np.hypot(speed - w * r * sn, w * r * np.cos(phi))   # |velocity| by its components, no cancellation
            if n == 0.0:
                return 0.0
            num = (speed - w * r * sn) if which == 0 else (w * r * r - speed * r * sn)
            return num / n
        # the integrand has a kink where the element is at rest (w r = v, phi = pi/2)
        return quad(g, -np.pi / 2, 3 * np.pi / 2, points=[np.pi / 2], limit=200, epsabs=1e-12, epsrel=1e-12)[0] * r

    kink = [speed / abs(w)] if w != 0.0 and 0.0 < speed / abs(w) < 1.0 else None
    f = quad(inner, 0.0, 1.0, args=(0,), points=kink, limit=200, epsabs=1e-11, epsrel=1e-11)[0] / np.pi
    tau = quad(inner, 0.0, 1.0, args=(1,), points=kink, limit=200, epsabs=1e-11, epsrel=1e-11)[0] / np.pi
    return float(f), float(tau)
