"""Chord error, radius drift and feed error of the reference word on a circle.

:func:`circle_errors` runs one method of :mod:`feeddrive.cnc.reference_word` over a full
circle (``feeddrive interpolation``); the closed forms :func:`sagitta_mm`,
:func:`max_ts_for_chord` and :func:`min_radius_for_chord` relate the chord error to R, F
and Ts.

The chord of each step deviates from the arc by the sagitta ``R (1 - cos(a/2))``,
which the thesis requires to stay under 1 BLU (4 µm for its machine: 2500 pulses per
revolution on a 10 mm pitch).

References
----------
Thesis, sec. 4.6.1, eq. 4.55-4.58.

Example
-------
>>> from feeddrive.cnc.chord_error import circle_errors
>>> e = circle_errors(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="euler")
>>> round(e.n_samples, 1), e.n_steps
(5654.9, 5655)
>>> round(e.radius_drift_um, 3)   # R (g^n - 1) with g = sqrt(1 + a^2)
104.905
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.checks import positive as _positive
from feeddrive.cnc.reference_word import ReferenceWord, _samples, _step_angle, recursion

DEFAULT_BLU_MM = 0.004  # thesis machine: 10 mm pitch / 2500 pulses per revolution


@dataclass(frozen=True, kw_only=True)
class CircleErrors:
    """Errors of one reference-word method on a full circle (``feeddrive interpolation``).

    Attributes
    ----------
    method : str
    radius_mm, feed_mm_min, ts_s, blu_mm : float
        The circle and the machine resolution.
    step_angle_rad : float
        ``a = F Ts / R``.
    n_samples : float
        ``n = 2 pi R / (F Ts)`` (4.55), samples per revolution.
    n_steps : int
        ``round(n)``: the steps simulated for one revolution (as the thesis's model).
    gain : float
        ``sqrt(A² + B²)``.
    chord_error_um : float
        Sagitta of one step ``R (1 - cos(a'/2))`` [µm] with ``a' = atan2(B, A)`` the
        angle the method actually turns (``a' = a`` for exact).
    radius_drift_um : float
        Radius after ``n_steps`` steps minus ``R`` [µm], from running the recursion.
    feed_error_pct : float
        ``(a'/a - 1) 100``: tangential speed error at the programmed radius [%].
    """

    method: str
    radius_mm: float
    feed_mm_min: float
    ts_s: float
    blu_mm: float
    step_angle_rad: float
    n_samples: float
    n_steps: int
    gain: float
    chord_error_um: float
    radius_drift_um: float
    feed_error_pct: float

    @property
    def chord_within_blu(self) -> bool:
        """Whether the chord error stays under 1 BLU."""
        return self.chord_error_um < self.blu_mm * 1000.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description."""
        return {
            "method": self.method,
            "step_angle_rad": self.step_angle_rad,
            "n_samples": self.n_samples,
            "n_steps": self.n_steps,
            "gain": self.gain,
            "chord_error_um": self.chord_error_um,
            "radius_drift_um": self.radius_drift_um,
            "feed_error_pct": self.feed_error_pct,
            "chord_within_blu": self.chord_within_blu,
        }


def circle_errors(
    *, radius_mm: float, feed_mm_min: float, ts_s: float, method: str,
    blu_mm: float = DEFAULT_BLU_MM,
) -> CircleErrors:
    """Chord error, radius drift and feed error of ``method`` on a full circle.

    Parameters
    ----------
    radius_mm : float
        Circle radius R [mm].
    feed_mm_min : float
        Feed F [mm/min].
    ts_s : float
        CNC sampling period [s].
    method : {"exact", "euler", "taylor2", "taylor3", "tustin"}
    blu_mm : float
        Basic length unit [mm] (default 0.004, the thesis machine).

    Returns
    -------
    CircleErrors

    Raises
    ------
    InputError
        Non-positive inputs, unknown method, or a step of half a turn or more.
    """
    r = _positive("radius_mm", radius_mm)
    f = _positive("feed_mm_min", feed_mm_min)
    ts = _positive("ts_s", ts_s)
    blu = _positive("blu_mm", blu_mm)
    a = _step_angle(r, f, ts)
    word = ReferenceWord.of(a, method=method)
    n = 2.0 * math.pi / a
    k = max(_samples(round(n), ts, "circle"), 1)
    pts = recursion((r, 0.0), (0.0, 0.0), np.full(k, a), method=method)
    drift = math.hypot(pts[-1, 0], pts[-1, 1]) - r
    turned = word.actual_step_rad
    return CircleErrors(
        method=method, radius_mm=r, feed_mm_min=f, ts_s=ts, blu_mm=blu, step_angle_rad=a,
        n_samples=n, n_steps=k, gain=word.gain,
        chord_error_um=float(sagitta_mm(r, turned)) * 1000.0,
        radius_drift_um=drift * 1000.0,
        feed_error_pct=(turned / a - 1.0) * 100.0,
    )


def sagitta_mm(radius_mm: ArrayLike, step_angle_rad: ArrayLike) -> NDArray[np.float64]:
    """Chord error of one step ``R (1 - cos(a/2))`` [mm], computed without cancellation."""
    r = np.asarray(radius_mm, dtype=float)
    a = np.asarray(step_angle_rad, dtype=float)
    return 2.0 * r * np.sin(a / 4.0) ** 2  # 1 - cos(x) = 2 sin²(x/2)


def max_ts_for_chord(*, radius_mm: float, feed_mm_min: float,
                     blu_mm: float = DEFAULT_BLU_MM) -> float:
    """Largest Ts [s] whose chord error ``R (1 - cos(F Ts / 2R))`` is at most 1 BLU.

    Closed form ``Ts = 2 R acos(1 - BLU/R) / F`` (capped at the half-turn step,
    ``Ts = pi R / F``, when ``BLU >= R``).
    """
    r = _positive("radius_mm", radius_mm)
    v = _positive("feed_mm_min", feed_mm_min) / 60.0
    blu = _positive("blu_mm", blu_mm)
    if blu >= r:
        return math.pi * r / v
    # acos(1 - x) = 2 asin(sqrt(x/2)), well conditioned for small x
    return 2.0 * r * 2.0 * math.asin(math.sqrt(blu / r / 2.0)) / v


def min_radius_for_chord(*, feed_mm_min: float, ts_s: float,
                         blu_mm: float = DEFAULT_BLU_MM) -> float:
    """Smallest radius [mm] whose chord error at this feed and Ts is at most 1 BLU.

    Solves ``R (1 - cos(L / 2R)) = BLU`` with ``L = F Ts`` (the sagitta decreases with R
    for steps below half a turn); close to ``L² / (8 BLU)`` for small steps. The answer
    is at least ``L / pi`` (a step of half a turn).
    """
    from scipy.optimize import brentq

    length = _positive("feed_mm_min", feed_mm_min) / 60.0 * _positive("ts_s", ts_s)
    blu = _positive("blu_mm", blu_mm)
    r_lo = length / math.pi

    def excess(r: float) -> float:
        return float(sagitta_mm(r, length / r)) - blu

    if excess(r_lo) <= 0.0:
        return r_lo
    r_hi = max(length * length / (8.0 * blu) * 2.0, r_lo * 2.0)
    while excess(r_hi) > 0.0:
        r_hi *= 2.0
    return float(brentq(excess, r_lo, r_hi, xtol=1e-15, rtol=1e-13))


__all__ = [
    "DEFAULT_BLU_MM", "CircleErrors", "circle_errors", "sagitta_mm", "max_ts_for_chord",
    "min_radius_for_chord",
]
