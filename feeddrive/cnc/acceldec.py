"""Acceleration/deceleration control of a CNC: before and after interpolation.

**Before interpolation** the feed along the path is shaped (trapezoidal: acceleration
limited; jerk-limited: S-curve), so the path itself is kept and only the speed along it
changes — :func:`feeddrive.cnc.interpolate.interpolate` with ``profile="trapezoidal"`` or
``"jerk"`` (the profiles come from :mod:`feeddrive.cnc.trajectory`).

**After interpolation** each axis's reference samples are low-pass filtered, as on
Fanuc-type CNCs (parameters "time constant of exponential / linear acc/dec in cutting
feed", T1). Simple and robust, but on a curve the filtered path cuts inside: the axes
are delayed and their amplitudes reduced.

Filters (causal, per axis, at the CNC period Ts, starting at rest on the first sample)
--------------------------------------------------------------------------------------
``"exponential"``: first-order lag ``1 / (1 + T1 s)``, discretised exactly for a
    sampled step (pole ``p = exp(-Ts/T1)``): ``y(k) = p y(k-1) + (1 - p) x(k)``.
``"linear"``: moving average over ``m = T1 / Ts`` samples (velocity convolved with a
    rectangle of width T1: linear acceleration ramps of duration T1),
    ``|G(jw)| = |sin(w T1/2) / (w T1/2)|`` in the continuous limit.

Radius reduction on a circle (derivation)
-----------------------------------------
A circle of radius r at speed v is the pair of axis sinusoids of frequency
``w = v / r``; a linear, axis-symmetric chain with frequency response ``G`` maps it to a
circle of radius ``r |G(jw)|``, so the radius loss is ``dr = r (1 - |G(jw)|)``. For small
``w T``:

* first-order lag: ``|G| = (1 + w²T²)^(-1/2) = 1 - w²T²/2 + O(w⁴T⁴)``;
* moving average: ``|G| = sin(x)/x = 1 - x²/6 + O(x⁴)`` with ``x = w T1/2``, i.e.
  ``1 - w²T1²/24``;
* in series the small terms add (``|G1 G2| = 1 - (e1 + e2) + O(e1 e2)``).

With the servo's position loop a first-order lag of ``T2 = 1/Kv`` after the filter::

    exponential:  dr = 1/2 (T1² + T2²) v² / r
    linear:       dr = (T1²/24 + T2²/2) v² / r

(:func:`radius_reduction_mm`); :func:`radius_reduction_exact_mm` evaluates
``r (1 - |G(jw)|)`` without the small-angle step. The relative error of the closed
forms is about ``(3/4)(w T)²``, under 1 % for ``w T < 0.1``.

The formulas are derived above and verified in ``tests/feeddrive/cnc/test_acceldec.py`` by
filtering sampled circles (filter, then an exactly discretised servo lag T2).

Example
-------
>>> from feeddrive.cnc.acceldec import radius_reduction_mm
>>> round(radius_reduction_mm(kind="exponential", feed_mm_min=3000, radius_mm=50,
...                           t1_s=0.032, t2_s=1/30) * 1000, 2)   # µm
53.38
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.checks import choice
from feeddrive.checks import nonnegative as _nonneg
from feeddrive.checks import positive as _positive
from feeddrive.errors import InputError

FILTERS = ("none", "exponential", "linear")


def _check_kind(kind: str) -> str:
    return choice("kind", kind, FILTERS)


def _samples(signal: ArrayLike) -> NDArray[np.float64]:
    x = np.asarray(signal, dtype=float)
    if x.ndim not in (1, 2) or x.shape[0] == 0:
        raise InputError(f"signal: expected (N,) or (N, n_axes) samples, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise InputError("signal: samples must be finite")
    return x


def exponential_filter(
    signal: ArrayLike, *, time_constant_s: float, ts_s: float
) -> NDArray[np.float64]:
    """First-order (exponential) acc/dec filter, per column, starting at rest.

    Parameters
    ----------
    signal : (N,) or (N, n_axes)
        Reference samples at period ``ts_s`` (time along axis 0) [mm].
    time_constant_s : float
        T1 [s], > 0.
    ts_s : float
        Sampling period [s].

    Returns
    -------
    ndarray, same shape
        ``y(k) = p y(k-1) + (1 - p) x(k)``, ``p = exp(-Ts/T1)``, ``y(-1) = x(0)``.
    """
    x = _samples(signal)
    p = math.exp(-_positive("ts_s", ts_s) / _positive("time_constant_s", time_constant_s))
    b0 = 1.0 - p
    y = np.empty_like(x)
    cols = x.reshape(x.shape[0], -1)
    out = y.reshape(x.shape[0], -1)
    for j in range(cols.shape[1]):
        # the recurrence in Python floats (scipy.signal.lfilter's operations, in its order;
        # no scipy import): s = p y(k-1), starting from y(-1) = x(0)
        xs = cols[:, j].tolist()
        ys = [0.0] * len(xs)
        s = p * xs[0] if xs else 0.0
        for k, v in enumerate(xs):
            yk = b0 * v + s
            ys[k] = yk
            s = p * yk
        out[:, j] = ys
    return y


def linear_filter(
    signal: ArrayLike, *, time_constant_s: float, ts_s: float
) -> NDArray[np.float64]:
    """Linear acc/dec filter: causal moving average over ``m = T1/Ts`` samples.

    Samples before the first are taken equal to it (at rest).

    Raises
    ------
    InputError
        ``time_constant_s`` not a whole multiple of ``ts_s`` (to 1e-6 relative).
    """
    x = _samples(signal)
    t1 = _positive("time_constant_s", time_constant_s)
    ts = _positive("ts_s", ts_s)
    m = round(t1 / ts)
    if m < 1 or abs(m * ts - t1) > 1e-6 * t1:
        raise InputError(
            f"time_constant_s: the linear filter needs a whole multiple of ts_s "
            f"({ts:g} s), got {t1:g} s"
        )
    pad = np.repeat(x[:1], m, axis=0)
    c = np.cumsum(np.concatenate([pad, x], axis=0), axis=0)
    return (c[m:] - c[:-m]) / m


def filter_after_interpolation(
    signal: ArrayLike, *, kind: str, time_constant_s: float, ts_s: float
) -> NDArray[np.float64]:
    """Apply the acc/dec filter ``kind`` ({"none", "exponential", "linear"}) per axis."""
    _check_kind(kind)
    if kind == "none":
        return _samples(signal).copy()
    f = exponential_filter if kind == "exponential" else linear_filter
    return f(signal, time_constant_s=time_constant_s, ts_s=ts_s)


def filter_response(*, kind: str, time_constant_s: float, ts_s: float,
                    omega_rad_s: float) -> complex:
    """Frequency response of the discrete acc/dec filter at ``w`` (``z = exp(jwTs)``).

    ``exponential``: ``(1 - p) / (1 - p/z)``, ``p = exp(-Ts/T1)``; ``linear``:
    ``(1/m) sum_{k<m} z^-k``, ``m = T1/Ts``; ``none``: 1.
    """
    _check_kind(kind)
    if kind == "none":
        return 1.0 + 0.0j
    ts = _positive("ts_s", ts_s)
    t1 = _positive("time_constant_s", time_constant_s)
    z = complex(math.cos(omega_rad_s * ts), math.sin(omega_rad_s * ts))
    if kind == "exponential":
        p = math.exp(-ts / t1)
        return (1.0 - p) / (1.0 - p / z)
    m = round(t1 / ts)
    if m < 1 or abs(m * ts - t1) > 1e-6 * t1:
        raise InputError(
            f"time_constant_s: the linear filter needs a whole multiple of ts_s "
            f"({ts:g} s), got {t1:g} s"
        )
    return complex(np.mean(z ** -np.arange(m)))


def radius_reduction_mm(
    *, kind: str, feed_mm_min: float, radius_mm: float, t1_s: float, t2_s: float = 0.0
) -> float:
    """Closed-form radius loss of a circle through the filter and a servo lag T2 [mm].

    ``exponential``: ``1/2 (T1² + T2²) v²/r``; ``linear``: ``(T1²/24 + T2²/2) v²/r``;
    ``none``: ``T2²/2 v²/r``. ``T2 = 1/Kv`` is the position loop's time constant.
    See the module docstring for the derivation.
    """
    _check_kind(kind)
    v = _positive("feed_mm_min", feed_mm_min) / 60.0
    r = _positive("radius_mm", radius_mm)
    t1 = _nonneg("t1_s", t1_s)
    t2 = _nonneg("t2_s", t2_s)
    filt = {"none": 0.0, "exponential": t1 * t1 / 2.0, "linear": t1 * t1 / 24.0}[kind]
    return (filt + t2 * t2 / 2.0) * v * v / r


def radius_reduction_exact_mm(
    *, kind: str, feed_mm_min: float, radius_mm: float, t1_s: float, t2_s: float = 0.0
) -> float:
    """``r (1 - |G_filter(jw)| |G_servo(jw)|)`` with ``w = v/r`` (continuous filters) [mm]."""
    _check_kind(kind)
    v = _positive("feed_mm_min", feed_mm_min) / 60.0
    r = _positive("radius_mm", radius_mm)
    t1 = _nonneg("t1_s", t1_s)
    t2 = _nonneg("t2_s", t2_s)
    w = v / r
    if kind == "exponential":
        g = 1.0 / math.hypot(1.0, w * t1)
    elif kind == "linear" and t1 > 0:
        x = w * t1 / 2.0
        g = abs(math.sin(x) / x)
    else:
        g = 1.0
    g /= math.hypot(1.0, w * t2)
    return r * (1.0 - g)


@dataclass(frozen=True, kw_only=True)
class AccDec:
    """Acc/dec settings of a CNC, before and after interpolation (both selectable).

    Parameters
    ----------
    before : {"constant", "trapezoidal", "jerk"}
        Feed profile along the path (``"constant"``: none).
    accel_mm_s2, jerk_mm_s3 : float, optional
        Limits for ``before`` (required by ``"trapezoidal"`` / ``"jerk"``).
    after : {"none", "exponential", "linear"}
        Per-axis filter after interpolation.
    t1_s : float
        Its time constant [s] (required unless ``after == "none"``).
    """

    before: str = "constant"
    accel_mm_s2: float | None = None
    jerk_mm_s3: float | None = None
    after: str = "none"
    t1_s: float = 0.0

    def __post_init__(self) -> None:
        from feeddrive.cnc.interpolate import PROFILES

        if self.before not in PROFILES:
            raise InputError(
                f"before: expected one of {', '.join(PROFILES)}, got {self.before!r}"
            )
        if self.after not in FILTERS:
            raise InputError(f"after: expected one of {', '.join(FILTERS)}, got {self.after!r}")
        if self.before != "constant":
            _positive("accel_mm_s2", self.accel_mm_s2)  # type: ignore[arg-type]
        if self.before == "jerk":
            _positive("jerk_mm_s3", self.jerk_mm_s3)  # type: ignore[arg-type]
        if self.after != "none":
            _positive("t1_s", self.t1_s)

    def apply(self, path: Any, *, feed_mm_min: float, ts_s: float, method: str = "exact"):
        """Interpolate ``path`` with these settings.

        Returns the :class:`feeddrive.cnc.interpolate.Interpolation` whose ``points_mm`` are
        the filtered references (``s_mm`` and ``segment`` stay those of the
        interpolator, before the filter). With a filter, the end point is held for
        the filter to settle (``T1`` for the linear filter, ``28 T1`` for the
        exponential one: a residue of ``exp(-28) < 1e-12`` of the last step).
        """
        from dataclasses import replace

        from feeddrive.cnc.interpolate import interpolate

        ip = interpolate(path, feed_mm_min=feed_mm_min, ts_s=ts_s, method=method,
                         profile=self.before, accel_mm_s2=self.accel_mm_s2,
                         jerk_mm_s3=self.jerk_mm_s3)
        if self.after == "none":
            return ip
        hold = math.ceil(self.t1_s / ts_s * (1.0 if self.after == "linear" else 28.0))
        n = ip.n_samples + hold
        pts = np.concatenate([ip.points_mm, np.repeat(ip.points_mm[-1:], hold, axis=0)])
        pts = filter_after_interpolation(pts, kind=self.after, time_constant_s=self.t1_s,
                                         ts_s=ts_s)
        return replace(
            ip, points_mm=pts, t_s=np.arange(n) * float(ts_s),
            segment=np.concatenate([ip.segment, np.repeat(ip.segment[-1:], hold)]),
            s_mm=np.concatenate([ip.s_mm, np.repeat(ip.s_mm[-1:], hold)]),
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description."""
        return {
            "before": self.before,
            "accel_mm_s2": self.accel_mm_s2,
            "jerk_mm_s3": self.jerk_mm_s3,
            "after": self.after,
            "t1_s": self.t1_s,
        }
