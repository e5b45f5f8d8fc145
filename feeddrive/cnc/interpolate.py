"""CNC interpolators: linear and circular interpolation of a path at the sampling period Ts.

The CNC turns a programmed path (:mod:`feeddrive.cnc.path`) into one reference point
per sampling period ``ts_s``. Straight lines are interpolated exactly; arcs use the
thesis's reference-word recursion (:mod:`feeddrive.cnc.reference_word`, eq. 4.43-4.46)
with the angle increment ``a = F Ts / R`` per sample (4.57). The arc length along the path
follows a feed profile (:data:`PROFILES`: acc/dec before interpolation).

References
----------
Thesis, sec. 4.6.1, eq. 4.39-4.58.

Example
-------
>>> from feeddrive.cnc.interpolate import circular_interpolation
>>> ip = circular_interpolation(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="euler")
>>> ip.n_samples
5656
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.checks import positive as _positive
from feeddrive.cnc.path import Element, Line, Path, as_elements, circle
from feeddrive.cnc.reference_word import (
    _check_method,
    _samples,
    _step_angle,
    recursion,
    recursion_closed_form,
)
from feeddrive.errors import InputError

PROFILES = ("constant", "trapezoidal", "jerk")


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
    "PROFILES", "Interpolation", "arc_length_profile", "interpolate", "circular_interpolation",
    "linear_interpolation",
]
