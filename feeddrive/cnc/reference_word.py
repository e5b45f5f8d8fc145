"""The thesis's reference word: the coefficients ``A``, ``B`` and the circular recursion.

The CNC interpolates an arc by the **reference-word recursion** (eq. 4.43-4.46)::

    x(i+1) = A x(i) - B y(i)
    y(i+1) = A y(i) + B x(i)          (coordinates relative to the arc centre)

with ``a = F Ts / R`` the angle increment per sample (4.57) and ``A``, ``B`` chosen by
a named method (:data:`METHODS`):

=========  ==============================  ==============================  =================
method     A                               B                               A² + B²
=========  ==============================  ==============================  =================
exact      cos a                           sin a                           1
euler      1                               a                               1 + a²
taylor2    1 - a²/2                        a                               1 + a⁴/4
taylor3    1 - a²/2                        a - a³/6                        1 - a⁴/12 + a⁶/36
tustin     (1 - a²/4) / (1 + a²/4)         a / (1 + a²/4)                  1
=========  ==============================  ==============================  =================

Each step is a rotation by ``atan2(B, A)`` and a scaling by ``g = sqrt(A² + B²)``, so
after ``k`` steps the radius is ``R g^k`` (the drift) and the tool advances at
``atan2(B, A) R / Ts`` instead of ``F`` (the feed error). Tustin (the bilinear map
of the rotation, ``A + jB = (1 + ja/2) / (1 - ja/2)``) keeps the radius exactly but
turns by ``2 atan(a/2)`` per step, a feed error of about ``-a²/12``.

The errors on a full circle and the chord-error closed forms are in
:mod:`feeddrive.cnc.chord_error`; sampling whole paths is :mod:`feeddrive.cnc.interpolate`.

References
----------
Thesis, sec. 4.6.1, eq. 4.39-4.58. Note: the text's eq. 4.46 prints ``A y(i) + B y(i)``
for y(i+1) (a misprint for ``B x(i)``, as 4.43 shows), and 4.58 ``l = F Ts / pi`` (the
step length is ``R a = F Ts``). The thesis's Simulink model generates the circle from
sine blocks with ``round(n)`` samples per period, ``n = 2 pi R / (F Ts)`` (4.55).

Example
-------
>>> from feeddrive.cnc.reference_word import ReferenceWord
>>> w = ReferenceWord.of(0.5, method="tustin")
>>> round(w.gain, 12), round(w.actual_step_rad, 6)   # radius kept, turns 2 atan(a/2)
(1.0, 0.489957)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.checks import choice
from feeddrive.errors import InputError

METHODS = ("exact", "euler", "taylor2", "taylor3", "tustin")


def _check_method(method: str) -> str:
    return choice("method", method, METHODS)


def increments(
    step_angle_rad: ArrayLike, *, method: str
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Coefficients in increment form ``(A - 1, B)`` for angle increments ``a`` [rad].

    The thesis's eq. 4.47 computes the axis increments ``dx = (A - 1) x - B y``,
    ``dy = (A - 1) y + B x``; ``A - 1`` is evaluated without cancellation (e.g.
    ``cos a - 1 = -2 sin²(a/2)``), so the pair is the method's exact value to rounding.
    Vectorised; negative angles (clockwise) give ``B < 0``.
    """
    _check_method(method)
    a = np.asarray(step_angle_rad, dtype=float)
    if method == "exact":
        return -2.0 * np.sin(a / 2.0) ** 2, np.sin(a)
    if method == "euler":
        return np.zeros_like(a), a.copy()
    if method == "taylor2":
        return -a * a / 2.0, a.copy()
    if method == "taylor3":
        return -a * a / 2.0, a - a**3 / 6.0
    q = a * a / 4.0  # tustin
    return -2.0 * q / (1.0 + q), a / (1.0 + q)


def coefficients(
    step_angle_rad: ArrayLike, *, method: str
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Reference-word coefficients ``(A, B)`` of eq. 4.46 for angle increments ``a`` [rad].

    See the module docstring for the table of methods; :func:`increments` gives the
    same pair as ``(A - 1, B)`` at full precision.
    """
    am1, b = increments(step_angle_rad, method=method)
    return 1.0 + am1, b


def _log_gain(am1: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """``log sqrt(A² + B²)`` from the increment form, without cancellation."""
    return 0.5 * np.log1p(am1 * (2.0 + am1) + b * b)


@dataclass(frozen=True, kw_only=True)
class ReferenceWord:
    """The coefficients of one reference-word step.

    Attributes
    ----------
    method : str
    step_angle_rad : float
        Programmed increment ``a = F Ts / R`` [rad].
    a_coef, b_coef : float
        ``A`` and ``B`` of eq. 4.46.
    a_minus_one : float
        ``A - 1`` at full precision (eq. 4.47).
    """

    method: str
    step_angle_rad: float
    a_coef: float
    b_coef: float
    a_minus_one: float

    @classmethod
    def of(cls, step_angle_rad: float, *, method: str) -> ReferenceWord:
        """Coefficients of ``method`` for the increment ``step_angle_rad``."""
        am1, b = increments(step_angle_rad, method=method)
        return cls(method=method, step_angle_rad=float(step_angle_rad),
                   a_coef=float(1.0 + am1), b_coef=float(b), a_minus_one=float(am1))

    @property
    def gain(self) -> float:
        """Radius scale per step ``sqrt(A² + B²)``."""
        return math.exp(float(_log_gain(np.float64(self.a_minus_one), np.float64(self.b_coef))))

    @property
    def actual_step_rad(self) -> float:
        """Angle actually turned per step ``atan2(B, A)`` [rad]."""
        return math.atan2(self.b_coef, 1.0 + self.a_minus_one)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description."""
        return {
            "method": self.method,
            "step_angle_rad": self.step_angle_rad,
            "a_coef": self.a_coef,
            "b_coef": self.b_coef,
            "gain": self.gain,
            "actual_step_rad": self.actual_step_rad,
        }


def recursion(
    start_mm: ArrayLike, centre_mm: ArrayLike, step_angles_rad: ArrayLike, *, method: str
) -> NDArray[np.float64]:
    """Run the reference-word recursion (eq. 4.46-4.47) from ``start_mm`` about ``centre_mm``.

    Parameters
    ----------
    start_mm, centre_mm : (2,) mm
    step_angles_rad : (K,) rad
        Increment of each step (signed: negative turns clockwise).
    method : {"exact", "euler", "taylor2", "taylor3", "tustin"}

    Returns
    -------
    (K + 1, 2) ndarray, mm
        The start point followed by the K recursively computed points.

    Notes
    -----
    A literal sequential loop in the thesis's increment form (4.47)::

        dx = (A - 1) x(i) - B y(i);  dy = (A - 1) y(i) + B x(i)
        x(i+1) = x(i) + dx;          y(i+1) = y(i) + dy

    which equals 4.46 in exact arithmetic and keeps ``A - 1`` at full precision (the
    product form with ``A`` rounded near 1 drifts by ~1e-16 per step). About 1 µs per
    step; :func:`recursion_closed_form` is the vectorised equivalent.
    """
    steps = np.atleast_1d(np.asarray(step_angles_rad, dtype=float))
    am1, b = increments(steps, method=method)
    s = np.asarray(start_mm, dtype=float)
    cx, cy = (float(v) for v in np.asarray(centre_mm, dtype=float))
    x, y = float(s[0]) - cx, float(s[1]) - cy
    out = np.empty((steps.size + 1, 2))
    out[0] = x, y
    for i, (p, q) in enumerate(zip(am1.tolist(), b.tolist(), strict=True), start=1):
        x, y = x + (p * x - q * y), y + (p * y + q * x)
        out[i] = x, y
    out[:, 0] += cx
    out[:, 1] += cy
    return out


def recursion_closed_form(
    start_mm: ArrayLike, centre_mm: ArrayLike, step_angles_rad: ArrayLike, *, method: str
) -> NDArray[np.float64]:
    """Vectorised result of :func:`recursion`: ``z(k) = z(0) prod (A_i + j B_i)``.

    The product is evaluated as ``exp(sum log(A_i + j B_i))`` (cumulative sums of the
    log-gains and of the turned angles ``atan2(B, A)``), so the rounding does not
    accumulate multiplicatively; it agrees with the loop to ~1e-12 mm over 10^4 steps.
    """
    steps = np.atleast_1d(np.asarray(step_angles_rad, dtype=float))
    am1, b = increments(steps, method=method)
    s = np.asarray(start_mm, dtype=float)
    c = np.asarray(centre_mm, dtype=float)
    r0 = math.hypot(s[0] - c[0], s[1] - c[1])
    th0 = math.atan2(s[1] - c[1], s[0] - c[0])
    log_r = np.concatenate([[0.0], np.cumsum(_log_gain(am1, b))])
    th = th0 + np.concatenate([[0.0], np.cumsum(np.arctan2(b, 1.0 + am1))])
    r = r0 * np.exp(log_r)
    return np.column_stack([c[0] + r * np.cos(th), c[1] + r * np.sin(th)])


def _step_angle(radius_mm: float, feed_mm_min: float, ts_s: float) -> float:
    a = feed_mm_min / 60.0 * ts_s / radius_mm
    if a >= math.pi:
        raise InputError(
            f"feed: a step of F Ts = {feed_mm_min / 60.0 * ts_s:g} mm turns {a:.3g} rad "
            f">= pi on a {radius_mm:g} mm radius; lower the feed or Ts"
        )
    return a


def _samples(n: float, ts_s: float, what: str) -> int:
    from feeddrive.cnc.trajectory import check_sample_count

    return check_sample_count(n, ts_s=ts_s, what=what)


__all__ = [
    "METHODS", "coefficients", "increments", "ReferenceWord", "recursion",
    "recursion_closed_form",
]
