"""CNC interpolators: linear and circular interpolation at the sampling period Ts.

The CNC turns a programmed path (:mod:`feeddrive.cnc.path`) into one reference point
per sampling period ``ts_s``. Straight lines are interpolated exactly; arcs use the
thesis's **reference-word recursion** (eq. 4.43-4.46)::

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

The chord of each step deviates from the arc by the sagitta ``R (1 - cos(a/2))``,
which the thesis requires to stay under 1 BLU (4 µm for its machine: 2500 pulses per
revolution on a 10 mm pitch).

References
----------
Thesis, sec. 4.6.1, eq. 4.39-4.58. Note: the text's eq. 4.46 prints ``A y(i) + B y(i)``
for y(i+1) (a misprint for ``B x(i)``, as 4.43 shows), and 4.58 ``l = F Ts / pi`` (the
step length is ``R a = F Ts``). The thesis's Simulink model generates the circle from
sine blocks with ``round(n)`` samples per period, ``n = 2 pi R / (F Ts)`` (4.55).

Example
-------
>>> from feeddrive.cnc.interpolate import circle_errors
>>> e = circle_errors(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="euler")
>>> round(e.n_samples, 1), e.n_steps
(5654.9, 5655)
>>> round(e.radius_drift_um, 3)   # R (g^n - 1) with g = sqrt(1 + a^2)
104.905
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.checks import choice
from feeddrive.checks import positive as _positive
from feeddrive.cnc.path import Element, Line, Path, as_elements, circle
from feeddrive.errors import InputError

METHODS = ("exact", "euler", "taylor2", "taylor3", "tustin")
PROFILES = ("constant", "trapezoidal", "jerk")
DEFAULT_BLU_MM = 0.004  # thesis machine: 10 mm pitch / 2500 pulses per revolution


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


def _step_angle(radius_mm: float, feed_mm_min: float, ts_s: float) -> float:
    a = feed_mm_min / 60.0 * ts_s / radius_mm
    if a >= math.pi:
        raise InputError(
            f"feed: a step of F Ts = {feed_mm_min / 60.0 * ts_s:g} mm turns {a:.3g} rad "
            f">= pi on a {radius_mm:g} mm radius; lower the feed or Ts"
        )
    return a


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


def _samples(n: float, ts_s: float, what: str) -> int:
    from feeddrive.cnc.trajectory import check_sample_count

    return check_sample_count(n, ts_s=ts_s, what=what)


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


# --------------------------------------------------------------------------- paths
@dataclass(frozen=True, kw_only=True, eq=False)
class Interpolation:
    """Reference points produced by the interpolator, one per sampling period.

    Attributes
    ----------
    t_s : (N,) s
        Sample times ``k Ts``.
    points_mm : (N, 2) mm
        Reference positions (x, y).
    segment : (N,) int
        Index of the path element each sample lies on.
    s_mm : (N,) mm
        Programmed path arc length at each sample.
    elements : tuple of Line or Arc
        The programmed path.
    method, profile : str
        Circular-interpolation method and feed profile (acc/dec before interpolation).
    feed_mm_min, ts_s : float
    """

    t_s: NDArray[np.float64]
    points_mm: NDArray[np.float64]
    segment: NDArray[np.int64]
    s_mm: NDArray[np.float64]
    elements: tuple[Element, ...]
    method: str
    profile: str
    feed_mm_min: float
    ts_s: float

    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return int(self.t_s.size)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (without the sample arrays)."""
        return {
            "method": self.method,
            "profile": self.profile,
            "feed_mm_min": self.feed_mm_min,
            "ts_s": self.ts_s,
            "n_samples": self.n_samples,
            "n_elements": len(self.elements),
            "length_mm": float(sum(e.length_mm for e in self.elements)),
            "duration_s": float(self.t_s[-1]) if self.t_s.size else 0.0,
        }


def arc_length_profile(
    length_mm: float, *, feed_mm_min: float, ts_s: float, profile: str = "constant",
    accel_mm_s2: float | None = None, jerk_mm_s3: float | None = None,
) -> NDArray[np.float64]:
    """Path arc length at ``t_k = k Ts`` for a move of ``length_mm`` (acc/dec before interp.).

    ``"constant"``: the feed from the first sample on, ``s = min(k F Ts, L)``;
    ``"trapezoidal"``: acceleration-limited (:func:`feeddrive.cnc.trajectory.trapezoidal`);
    ``"jerk"``: jerk-limited (:func:`feeddrive.cnc.trajectory.s_curve`). The last sample is
    at ``L`` exactly.
    """
    length = _positive("length_mm", length_mm)
    f = _positive("feed_mm_min", feed_mm_min)
    ts = _positive("ts_s", ts_s)
    if profile not in PROFILES:
        raise InputError(f"profile: expected one of {', '.join(PROFILES)}, got {profile!r}")
    if profile == "constant":
        step = f / 60.0 * ts
        k = _samples(math.ceil(length / step - 1e-9), ts, "path")
        s = np.minimum(np.arange(k + 1) * step, length)
        s[-1] = length
        return s
    from feeddrive.cnc import trajectory

    if accel_mm_s2 is None:
        raise InputError(f"accel_mm_s2: required for the {profile} profile")
    if profile == "trapezoidal":
        p = trajectory.trapezoidal(length, feed_mm_min=f, accel_mm_s2=accel_mm_s2, ts_s=ts,
                                   dwell_s=0.0)
    else:
        if jerk_mm_s3 is None:
            raise InputError("jerk_mm_s3: required for the jerk profile")
        p = trajectory.s_curve(length, feed_mm_min=f, accel_mm_s2=accel_mm_s2,
                               jerk_mm_s3=jerk_mm_s3, ts_s=ts, dwell_s=0.0)
    s = np.asarray(p.position_mm, dtype=float) - p.position_mm[0]
    if s[-1] < length * (1 - 1e-12):
        s = np.append(s, length)
    s[-1] = length
    return np.clip(s, 0.0, length)


def interpolate(
    path: Path | Sequence[Element] | Element, *, feed_mm_min: float, ts_s: float,
    method: str = "exact", profile: str = "constant", accel_mm_s2: float | None = None,
    jerk_mm_s3: float | None = None,
) -> Interpolation:
    """Interpolate a programmed path at the CNC period (one continuous move).

    The arc length ``s(t_k)`` follows the feed profile (acc/dec before interpolation,
    see :func:`arc_length_profile`) over the whole path; lines are interpolated exactly
    (linear interpolation), arcs with the reference-word recursion of ``method``
    started from the exact point of the first sample on the arc, each step turning
    by ``(s(k+1) - s(k)) / R``. Corner slow-downs are the planner's job; here the path
    is one move. Gaps between elements are jumped.

    Parameters
    ----------
    path : Path, sequence of Line/Arc, or one element
    feed_mm_min : float
        Programmed feed [mm/min].
    ts_s : float
        Sampling period [s].
    method : {"exact", "euler", "taylor2", "taylor3", "tustin"}
    profile : {"constant", "trapezoidal", "jerk"}
    accel_mm_s2, jerk_mm_s3 : float, optional
        Limits of the trapezoidal / jerk-limited profiles.

    Returns
    -------
    Interpolation

    Examples
    --------
    >>> from feeddrive.cnc.path import Line
    >>> ip = interpolate(Line(start_mm=(0, 0), end_mm=(1, 0)), feed_mm_min=6000, ts_s=0.004)
    >>> ip.points_mm[:, 0].round(6).tolist()
    [0.0, 0.4, 0.8, 1.0]
    """
    _check_method(method)
    elements = as_elements(path)
    p = Path(elements=elements)
    s = arc_length_profile(p.length_mm, feed_mm_min=feed_mm_min, ts_s=ts_s, profile=profile,
                           accel_mm_s2=accel_mm_s2, jerk_mm_s3=jerk_mm_s3)
    seg, local = p.locate(s)
    # the very last sample belongs to the last element (locate maps s = L there already)
    pts = np.empty((s.size, 2))
    for i, e in enumerate(elements):
        idx = np.flatnonzero(seg == i)
        if idx.size == 0:
            continue
        if isinstance(e, Line) or method == "exact" or idx.size == 1:
            pts[idx] = e.point_at(local[idx])
            continue
        start = e.point_at(local[idx[0]])
        steps = e.sign * np.diff(local[idx]) / e.radius_mm
        pts[idx] = recursion_closed_form(start, e.centre_mm, steps, method=method)
    return Interpolation(
        t_s=np.arange(s.size) * float(ts_s), points_mm=pts, segment=seg.astype(np.int64),
        s_mm=s, elements=elements, method=method, profile=profile,
        feed_mm_min=float(feed_mm_min), ts_s=float(ts_s),
    )


def circular_interpolation(
    *, radius_mm: float, feed_mm_min: float, ts_s: float, method: str = "exact",
    centre_mm: ArrayLike = (0.0, 0.0), start_angle_rad: float = 0.0, direction: str = "ccw",
    n_steps: int | None = None,
) -> Interpolation:
    """Reference points of a full circle by the reference-word recursion.

    ``n_steps`` steps of ``a = F Ts / R`` (default ``round(2 pi R / (F Ts))``, one
    revolution as in the thesis's model) from the point at ``start_angle_rad``. Unlike
    :func:`interpolate`, the recursion is not stopped at the programmed end point, so
    the drift of inexact methods accumulates as in the thesis.
    """
    r = _positive("radius_mm", radius_mm)
    a = _step_angle(r, _positive("feed_mm_min", feed_mm_min), _positive("ts_s", ts_s))
    arc = circle(centre_mm=centre_mm, radius_mm=r, start_angle_rad=start_angle_rad,
                 direction=direction)
    k = round(2 * math.pi / a) if n_steps is None else int(n_steps)
    k = _samples(k, float(ts_s), "circle")
    if k < 1:
        raise InputError(f"n_steps: must be >= 1, got {n_steps}")
    pts = recursion(arc.start_mm, arc.centre_mm, np.full(k, arc.sign * a), method=method)
    s = np.arange(k + 1) * a * r
    return Interpolation(
        t_s=np.arange(k + 1) * float(ts_s), points_mm=pts, segment=np.zeros(k + 1, np.int64),
        s_mm=s, elements=(arc,), method=method, profile="constant",
        feed_mm_min=float(feed_mm_min), ts_s=float(ts_s),
    )


def linear_interpolation(
    *, start_mm: ArrayLike, end_mm: ArrayLike, feed_mm_min: float, ts_s: float
) -> Interpolation:
    """Reference points of a straight move at constant feed (last step shortened)."""
    return interpolate(Line(start_mm=start_mm, end_mm=end_mm), feed_mm_min=feed_mm_min,
                       ts_s=ts_s)


__all__ = [
    "METHODS", "PROFILES", "DEFAULT_BLU_MM", "coefficients", "increments", "ReferenceWord",
    "recursion", "recursion_closed_form",
    "CircleErrors", "circle_errors", "sagitta_mm", "max_ts_for_chord", "min_radius_for_chord",
    "Interpolation", "arc_length_profile", "interpolate", "circular_interpolation",
    "linear_interpolation",
]
