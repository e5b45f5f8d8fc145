"""The steady response of two P position loops to a programmed circle (the servo model).

:func:`loop_response` is the frequency response ``G(jw)`` of one loop,
:func:`steady_circle` the steady path of the X and Y loops following a circle,
:func:`model_two_lobe` its mean radius change and 2-lobe terms. :mod:`metro.evaluate.servo`
inverts this model to read the loops' mismatch from a measured circle (its module
docstring has the derivation and the sign convention).

References
----------
ISO 230-4:2005, annex A. Thesis sec. 4.6 (circle study: different Kp on X and Y).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

__all__ = ["DIRECTIONS", "loop_response", "model_two_lobe", "steady_circle"]

DIRECTIONS = ("ccw", "cw")
_N_MODEL = 720


def _check_direction(direction: str) -> float:
    if direction not in DIRECTIONS:
        raise InputError(f"direction: expected one of {', '.join(DIRECTIONS)}, got {direction!r}")
    return 1.0 if direction == "ccw" else -1.0


def _positive(name: str, value: Any) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a positive number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{name}: expected a positive number, got {value!r}")
    return v


def _pair(name: str, value: Any, *, positive: bool) -> tuple[float, float]:
    arr = np.asarray(value, dtype=float).ravel()
    if arr.size == 1:
        arr = np.r_[arr, arr]
    if arr.size != 2 or not np.all(np.isfinite(arr)) or (
            np.any(arr <= 0) if positive else np.any(arr < 0)):
        what = "positive" if positive else "non-negative"
        raise InputError(f"{name}: expected one or two (x, y) {what} numbers, got {value!r}")
    return float(arr[0]), float(arr[1])


def loop_response(kv_per_s: float, omega_rad_s: float, *, tau_s: float = 0.0,
                  delay_s: float = 0.0) -> complex:
    """Frequency response ``G(jw)`` of a P position loop.

    ``G = L / (1 + L)`` with ``L = Kv e^{-s d} / (s (1 + tau s))``: with ``tau = d = 0``
    the first-order lag ``Kv / (s + Kv)``.

    Parameters
    ----------
    kv_per_s : float
        Velocity gain Kv [1/s].
    omega_rad_s : float
        Angular frequency w [rad/s] (> 0).
    tau_s, delay_s : float
        Speed-loop time constant and dead time [s] (default 0).

    Examples
    --------
    >>> g = loop_response(40.0, 30.0)
    >>> round(abs(g), 6), round(-math.degrees(math.atan2(g.imag, g.real)), 4)
    (0.8, 36.8699)
    """
    s = 1j * float(omega_rad_s)
    loop = kv_per_s * np.exp(-s * delay_s) / (s * (1.0 + tau_s * s))
    return complex(loop / (1.0 + loop))


def steady_circle(*, radius_mm: float, feed_mm_min: float, kv_per_s: ArrayLike,
                  direction: str = "ccw", tau_s: ArrayLike = 0.0, delay_s: float = 0.0,
                  n_points: int = _N_MODEL) -> NDArray[np.float64]:
    """Steady path of two position loops following a circle about the origin.

    Each axis answers its sinusoid with :func:`loop_response`: ``x = R Re(Gx e^{jt})``,
    ``y = s R Im(Gy e^{jt})`` (``s = +1`` CCW, ``-1`` CW), ``t = w t`` uniform.

    Parameters
    ----------
    radius_mm, feed_mm_min : float
        Programmed radius [mm] and path feed [mm/min].
    kv_per_s : array_like, (Kvx, Kvy)
        Velocity gains [1/s].
    direction : {"ccw", "cw"}
    tau_s : float or (tau_x, tau_y)
        Speed-loop time constants [s].
    delay_s : float
        Dead time of both loops [s].
    n_points : int
        Samples over one revolution.

    Returns
    -------
    ndarray, shape (n_points, 2)
        Points in mm, in the order the tool passes them.

    Examples
    --------
    >>> p = steady_circle(radius_mm=22, feed_mm_min=2000, kv_per_s=(40, 40), n_points=8)
    >>> r = np.hypot(p[:, 0], p[:, 1])
    >>> bool(np.allclose(r, 22 / np.sqrt(1 + (2000 / 60 / 22 / 40) ** 2)))
    True
    """
    sense = _check_direction(direction)
    r = _positive("radius_mm", radius_mm)
    w = _positive("feed_mm_min", feed_mm_min) / 60.0 / r
    kvx, kvy = _pair("kv_per_s", kv_per_s, positive=True)
    tx, ty = _pair("tau_s", tau_s, positive=False)
    gx = loop_response(kvx, w, tau_s=tx, delay_s=delay_s)
    gy = loop_response(kvy, w, tau_s=ty, delay_s=delay_s)
    ph = np.exp(1j * np.linspace(0.0, 2.0 * np.pi, int(n_points), endpoint=False))
    return np.column_stack([r * (gx * ph).real, sense * r * (gy * ph).imag])


def _low_lobes(points: NDArray[np.float64], radius_mm: float) -> tuple[float, float, float]:
    """(mean, c2, s2) in µm of the radial deviation about the origin (k <= 2 fit)."""
    th = np.arctan2(points[:, 1], points[:, 0])
    dr = (np.hypot(points[:, 0], points[:, 1]) - radius_mm) * 1e3
    a = np.column_stack([np.ones_like(th), np.cos(th), np.sin(th), np.cos(2 * th),
                         np.sin(2 * th)])
    coef = np.linalg.lstsq(a, dr, rcond=None)[0]
    return float(coef[0]), float(coef[3]), float(coef[4])


def model_two_lobe(*, radius_mm: float, feed_mm_min: float, kv_per_s: ArrayLike,
                   direction: str = "ccw", tau_s: ArrayLike = 0.0,
                   delay_s: float = 0.0) -> dict[str, float]:
    """Mean radius change and 2-lobe terms (µm) of :func:`steady_circle`.

    Returns ``mean_um`` (negative: radius loss), ``c2_um`` (``cos 2t``: positive when
    the X diameter is the larger) and ``s2_um`` (``sin 2t``: positive when the 45 degree
    diameter is the larger).

    Examples
    --------
    >>> m = model_two_lobe(radius_mm=22, feed_mm_min=2000, kv_per_s=(43.67, 40.0))
    >>> dt = 1 / 40.0 - 1 / 43.67              # Y lags: CCW, major axis at 135 degrees
    >>> round(m["s2_um"] / (-2000 / 60 * dt / 2 * 1e3), 3)   # first order: -v dt / 2
    0.998
    """
    pts = steady_circle(radius_mm=radius_mm, feed_mm_min=feed_mm_min, kv_per_s=kv_per_s,
                        direction=direction, tau_s=tau_s, delay_s=delay_s)
    mean, c2, s2 = _low_lobes(pts, float(radius_mm))
    return {"mean_um": mean, "c2_um": c2, "s2_um": s2}
