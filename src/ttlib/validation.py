r"""Checks of the arguments of ttlib's public functions, each written once.

Every check returns the checked value (converted to ``float`` or a float
array) or raises ``ValueError`` whose message names the parameter and the
broken condition.  Nothing is clipped, and NaN is never returned.

This module is a ground floor beside :mod:`ttlib.top`: it imports nothing of
ttlib.
"""
from __future__ import annotations

import math
from numbers import Real

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["check_real", "check_scalar", "check_finite", "check_z", "check_pole", "check_sign",
           "check_mu", "check_angle"]


def check_real(name: str, value: object) -> float:
    """A finite real number (``bool`` is refused), as ``float``.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : object
        A ``numbers.Real`` (Python or numpy scalar).

    Returns
    -------
    float
        ``float(value)``.

    Raises
    ------
    ValueError
        If ``value`` is not a real number (``"{name} must be a real number"``) or
        is not finite (``"{name} must be finite"``).

    Examples
    --------
    >>> check_real("m", 2)
    2.0
    >>> check_real("m", float("nan"))
    Traceback (most recent call last):
        ...
    ValueError: m must be finite, got nan
    """
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def check_scalar(name: str, value: object) -> float:
    """:func:`check_real` that also accepts a 0-d numpy array (as vectorised functions return).

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    value : object
        A real number or a 0-d array holding one.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        As :func:`check_real`.

    Examples
    --------
    >>> check_scalar("E", np.array(1.5))
    1.5
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    return check_real(name, value)


def check_finite(name: str, x: ArrayLike) -> NDArray:
    """``x`` as a float array, all of whose elements are finite.

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    x : array_like
        Any shape.

    Returns
    -------
    ndarray
        ``numpy.asarray(x, dtype=float)``, same shape.

    Raises
    ------
    ValueError
        ``"{name} must be finite"`` if an element is NaN or infinite.

    Examples
    --------
    >>> check_finite("D", [1, 2]).tolist()
    [1.0, 2.0]
    >>> check_finite("D", [1, np.inf])
    Traceback (most recent call last):
        ...
    ValueError: D must be finite
    """
    arr = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def check_z(z: ArrayLike) -> NDArray:
    r""":math:`z = \cos\theta` as a float array, finite and in [-1, 1].

    Parameters
    ----------
    z : array_like
        Any shape, dimensionless.

    Returns
    -------
    ndarray
        Same shape.

    Raises
    ------
    ValueError
        If an element is not finite or :math:`|z| > 1`.

    Examples
    --------
    >>> check_z(0.5)
    array(0.5)
    >>> check_z(1.5)
    Traceback (most recent call last):
        ...
    ValueError: z = cos(theta) must lie in [-1, 1]
    """
    z = check_finite("z", z)
    if np.any(np.abs(z) > 1.0):
        raise ValueError("z = cos(theta) must lie in [-1, 1]")
    return z


def check_pole(pole: object) -> int:
    """The pole: +1 for θ = 0, −1 for θ = π (``bool`` is refused).

    Parameters
    ----------
    pole : {+1, -1}

    Returns
    -------
    int

    Raises
    ------
    ValueError
        For any other value.

    Examples
    --------
    >>> check_pole(-1)
    -1
    >>> check_pole(0)
    Traceback (most recent call last):
        ...
    ValueError: pole must be +1 (theta = 0) or -1 (theta = pi), got 0
    """
    if isinstance(pole, bool) or pole not in (1, -1):
        raise ValueError(f"pole must be +1 (theta = 0) or -1 (theta = pi), got {pole!r}")
    return int(pole)


def check_sign(sign: object) -> int:
    """A sign, +1 or −1 (e.g. of the initial θ̇).

    Parameters
    ----------
    sign : {+1, -1}

    Returns
    -------
    int

    Raises
    ------
    ValueError
        For any other value.
    """
    if sign not in (1, -1):
        raise ValueError(f"sign must be +1 or -1, got {sign!r}")
    return int(sign)


def check_mu(mu: object) -> float:
    """A friction coefficient μ: a finite real number ≥ 0 (dimensionless).

    Parameters
    ----------
    mu : float
        A real number or a 0-d array holding one (``bool`` is refused).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        ``"mu must be a finite non-negative number"`` otherwise.

    Examples
    --------
    >>> check_mu(0.3)
    0.3
    >>> check_mu(-1)
    Traceback (most recent call last):
        ...
    ValueError: mu must be a finite non-negative number, got -1
    """
    value = mu.item() if isinstance(mu, np.ndarray) and mu.ndim == 0 else mu
    if isinstance(value, bool) or not isinstance(value, Real) or not np.isfinite(value) or value < 0:
        raise ValueError(f"mu must be a finite non-negative number, got {mu!r}")
    return float(value)


def check_angle(name: str, theta: object, open_interval: bool = True) -> float:
    """An inclination θ [rad] in (0, π) (``open_interval``) or in [0, π].

    Parameters
    ----------
    name : str
        The parameter's name, for the error message.
    theta : float
        [rad], a real number.
    open_interval : bool
        Whether the poles θ = 0, π are excluded.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If θ is not a finite real number or lies outside the interval.

    Examples
    --------
    >>> round(check_angle("theta", np.pi / 2), 6)
    1.570796
    >>> check_angle("theta", 0.0)
    Traceback (most recent call last):
        ...
    ValueError: theta must lie strictly between 0 and pi, got 0.0
    """
    theta = check_real(name, theta)
    if open_interval and not 0.0 < theta < math.pi:
        raise ValueError(f"{name} must lie strictly between 0 and pi, got {theta!r}")
    if not open_interval and not 0.0 <= theta <= math.pi:
        raise ValueError(f"{name} must lie in [0, pi], got {theta!r}")
    return theta
