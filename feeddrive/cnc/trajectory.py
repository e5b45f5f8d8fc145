"""Point-to-point reference profiles for one axis, sampled at the CNC period.

Three generators, each returning a :class:`Profile` (position, velocity and
acceleration sampled at ``t_k = k * ts_s``):

- :func:`trapezoidal` — the classic (vmax, amax) profile: constant acceleration,
  cruise, constant deceleration; triangular when the distance is too short to reach
  vmax;
- :func:`s_curve` — the jerk-limited seven-segment profile (vmax, amax, jmax), with
  the cases where amax or vmax are not reached;
- :func:`speed_step` — a velocity step (a position ramp), the input of the thesis's
  step test (figs. 4.11-4.12).

Units at this interface: mm, mm/s, mm/s², mm/s³, s (feeds in mm/min where named so).
The samples are the exact values of the piecewise polynomial (no numerical
integration), so the distance of a profile is exact to rounding.

Example
-------
>>> from feeddrive.cnc.trajectory import trapezoidal
>>> p = trapezoidal(200.0, feed_mm_min=24000.0, accel_mm_s2=1500.0, ts_s=0.001)
>>> round(p.motion_time_s, 4), round(float(p.position_mm[-1]), 9)
(0.7667, 200.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError

__all__ = ["Profile", "trapezoidal", "s_curve", "speed_step", "MAX_SAMPLES",
           "check_sample_count"]

MAX_SAMPLES = 10_000_000
"""Most samples one reference may have (2.8 h at Ts = 1 ms; 80 MB per signal and axis).

Longer references are refused as bad input (a typo such as ``--distance 1e9``) instead of
exhausting the memory."""


def check_sample_count(n_samples: float, *, ts_s: float, what: str) -> int:
    """Return ``n_samples`` as an int, or raise InputError when it exceeds MAX_SAMPLES."""
    if not math.isfinite(n_samples) or n_samples > MAX_SAMPLES:
        raise InputError(
            f"{what}: would need {n_samples:.3g} samples at Ts = {ts_s:g} s "
            f"({n_samples * ts_s / 3600:.3g} h), more than the {MAX_SAMPLES:.3g} allowed; "
            "check the distance, radius, feed or revolutions")
    return int(n_samples)


@dataclass(frozen=True, kw_only=True, eq=False)
class Profile:
    """A sampled one-axis reference profile.

    Attributes
    ----------
    kind : str
        ``"trapezoidal"``, ``"s-curve"`` or ``"speed-step"``.
    ts_s : float
        Sampling period [s].
    t_s, position_mm, velocity_mm_s, acceleration_mm_s2 : ndarray, shape (K,)
        Samples at ``t_k = k * ts_s``.
    distance_mm : float
        Signed programmed distance (for a speed step: the distance covered by the end).
    motion_time_s : float
        Time at which the reference stops (for a speed step: the step instant).
    peak_velocity_mm_s, peak_accel_mm_s2 : float
        Largest magnitudes the profile reaches (closed form, not from the samples).
    segments : tuple of (duration_s, accel_start_mm_s2, jerk_mm_s3)
        The piecewise polynomial the samples come from.
    """

    kind: str
    ts_s: float
    t_s: NDArray[np.float64]
    position_mm: NDArray[np.float64]
    velocity_mm_s: NDArray[np.float64]
    acceleration_mm_s2: NDArray[np.float64]
    distance_mm: float
    motion_time_s: float
    peak_velocity_mm_s: float
    peak_accel_mm_s2: float
    segments: tuple[tuple[float, float, float], ...] = field(default=())

    @property
    def n_samples(self) -> int:
        """Number of samples K."""
        return int(self.t_s.size)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (without the sample arrays)."""
        return {
            "kind": self.kind,
            "ts_s": self.ts_s,
            "n_samples": self.n_samples,
            "distance_mm": self.distance_mm,
            "motion_time_s": self.motion_time_s,
            "peak_velocity_mm_s": self.peak_velocity_mm_s,
            "peak_accel_mm_s2": self.peak_accel_mm_s2,
        }


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise InputError(f"{name}: expected a positive finite number, got {value!r}")
    return value


def _finite(name: str, value: float) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(value):
        raise InputError(f"{name}: expected a finite number, got {value!r}")
    return value


def _nonneg(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0.0:
        raise InputError(f"{name}: expected a finite number >= 0, got {value!r}")
    return value


def _evaluate(segments: list[tuple[float, float, float]], t: NDArray[np.float64],
              ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Evaluate a chain of constant-jerk segments (position, velocity continuous).

    Each segment is ``(duration, a_start, jerk)``; after the last segment the motion
    stops (velocity and acceleration zero, position held).
    """
    starts = [0.0]
    p0s, v0s = [0.0], [0.0]
    for dur, a0, j in segments:
        p, v = p0s[-1], v0s[-1]
        p0s.append(p + v * dur + a0 * dur**2 / 2 + j * dur**3 / 6)
        v0s.append(v + a0 * dur + j * dur**2 / 2)
        starts.append(starts[-1] + dur)
    pos = np.full(t.shape, p0s[-1])
    vel = np.zeros(t.shape)
    acc = np.zeros(t.shape)
    for n, (_dur, a0, j) in enumerate(segments):
        sel = (t >= starts[n]) & (t < starts[n + 1])
        tau = t[sel] - starts[n]
        pos[sel] = p0s[n] + v0s[n] * tau + a0 * tau**2 / 2 + j * tau**3 / 6
        vel[sel] = v0s[n] + a0 * tau + j * tau**2 / 2
        acc[sel] = a0 + j * tau
    return pos, vel, acc


def _sample_times(motion_time_s: float, ts_s: float, dwell_s: float) -> NDArray[np.float64]:
    n = check_sample_count(math.ceil((motion_time_s + dwell_s) / ts_s - 1e-9) + 1, ts_s=ts_s,
                           what="reference")
    return np.arange(n) * ts_s


def _build(kind: str, segments: list[tuple[float, float, float]], sign: float, *,
           ts_s: float, dwell_s: float, start_mm: float, vpeak: float, apeak: float,
           ) -> Profile:
    motion = float(sum(s[0] for s in segments))
    t = _sample_times(motion, ts_s, dwell_s)
    pos, vel, acc = _evaluate(segments, t)
    total = _evaluate(segments, np.array([motion + 1.0]))[0][0]
    return Profile(
        kind=kind, ts_s=ts_s, t_s=t,
        position_mm=start_mm + sign * pos, velocity_mm_s=sign * vel,
        acceleration_mm_s2=sign * acc, distance_mm=float(sign * total),
        motion_time_s=motion, peak_velocity_mm_s=vpeak, peak_accel_mm_s2=apeak,
        segments=tuple((d, sign * a0, sign * j) for d, a0, j in segments),
    )


def trapezoidal(distance_mm: float, *, feed_mm_min: float, accel_mm_s2: float,
                ts_s: float, dwell_s: float = 0.1, start_mm: float = 0.0) -> Profile:
    """Trapezoidal (vmax, amax) point-to-point profile.

    Parameters
    ----------
    distance_mm : float
        Signed distance to travel [mm]; 0 gives a standstill of ``dwell_s``.
    feed_mm_min : float
        Maximum feed vmax [mm/min] (24000 for the thesis's rapid traverse).
    accel_mm_s2 : float
        Acceleration and deceleration amax [mm/s²] (1500 = 1.5 m/s², thesis 4.5).
    ts_s : float
        Sampling period [s].
    dwell_s : float
        Standstill appended after the motion [s], so that settling can be observed.
    start_mm : float
        Start position [mm].

    Returns
    -------
    Profile
        Motion time ``D/v + v/a`` when ``|D| >= v²/a``, else ``2 sqrt(|D|/a)``.

    Raises
    ------
    InputError
        A non-positive feed, acceleration or period, or a negative dwell.
    """
    v = _positive("feed_mm_min", feed_mm_min) / 60.0
    a = _positive("accel_mm_s2", accel_mm_s2)
    ts_s = _positive("ts_s", ts_s)
    dwell_s = _nonneg("dwell_s", dwell_s)
    distance_mm = _finite("distance_mm", distance_mm)
    start_mm = _finite("start_mm", start_mm)
    d = abs(distance_mm)
    sign = 1.0 if distance_mm >= 0 else -1.0
    if d >= v * v / a:
        ta, tc, vp = v / a, (d - v * v / a) / v, v
    else:
        vp = math.sqrt(d * a)
        ta, tc = vp / a, 0.0
    segs = [(ta, a, 0.0), (tc, 0.0, 0.0), (ta, -a, 0.0)]
    segs = [s for s in segs if s[0] > 0]
    return _build("trapezoidal", segs, sign, ts_s=ts_s, dwell_s=dwell_s, start_mm=start_mm,
                  vpeak=vp, apeak=a if d > 0 else 0.0)


def _ramp_segments(vp: float, a: float, j: float, sign: float) -> tuple[list, float]:
    """Jerk-limited change of velocity by vp: segments and the peak acceleration."""
    if vp * j >= a * a:
        tj, tca, ap = a / j, vp / a - a / j, a
    else:
        tj, tca = math.sqrt(vp / j), 0.0
        ap = j * tj
    segs = [(tj, 0.0, sign * j), (tca, sign * ap, 0.0), (tj, sign * ap, -sign * j)]
    return [s for s in segs if s[0] > 0], ap


def s_curve(distance_mm: float, *, feed_mm_min: float, accel_mm_s2: float, jerk_mm_s3: float,
            ts_s: float, dwell_s: float = 0.1, start_mm: float = 0.0) -> Profile:
    """Jerk-limited (seven-segment) point-to-point profile.

    Acceleration ramps at ``jerk_mm_s3`` up to at most ``accel_mm_s2``; velocity
    reaches at most ``feed_mm_min``. When the distance is too short to reach vmax the
    peak velocity is the largest one whose accelerate-decelerate distance fits
    (closed form: ``v = a/2 (sqrt((a/j)² + 4D/a) - a/j)`` when amax is reached,
    ``v = (D sqrt(j) / 2)^(2/3)`` when it is not).

    Parameters
    ----------
    distance_mm, feed_mm_min, accel_mm_s2, ts_s, dwell_s, start_mm
        As for :func:`trapezoidal`.
    jerk_mm_s3 : float
        Jerk limit [mm/s³].

    Returns
    -------
    Profile
        Motion time ``D/v + v/a + a/j`` when vmax and amax are both reached.
    """
    v = _positive("feed_mm_min", feed_mm_min) / 60.0
    a = _positive("accel_mm_s2", accel_mm_s2)
    j = _positive("jerk_mm_s3", jerk_mm_s3)
    ts_s = _positive("ts_s", ts_s)
    dwell_s = _nonneg("dwell_s", dwell_s)
    distance_mm = _finite("distance_mm", distance_mm)
    start_mm = _finite("start_mm", start_mm)
    d = abs(distance_mm)
    sign = 1.0 if distance_mm >= 0 else -1.0

    def ramp_distance(vp: float) -> float:
        ta = vp / a + a / j if vp * j >= a * a else 2.0 * math.sqrt(vp / j)
        return vp * ta  # both ramps together: 2 * vp * ta / 2

    if ramp_distance(v) <= d:
        vp = v
    else:
        vp = a / 2.0 * (math.sqrt((a / j) ** 2 + 4.0 * d / a) - a / j)
        if vp * j < a * a:
            vp = (d * math.sqrt(j) / 2.0) ** (2.0 / 3.0)
    up, ap = _ramp_segments(vp, a, j, 1.0)
    down, _ = _ramp_segments(vp, a, j, -1.0)
    cruise = (d - ramp_distance(vp)) / vp if vp > 0 else 0.0
    segs = up + ([(cruise, 0.0, 0.0)] if cruise > 1e-12 else []) + down
    return _build("s-curve", segs, sign, ts_s=ts_s, dwell_s=dwell_s, start_mm=start_mm,
                  vpeak=vp, apeak=ap if d > 0 else 0.0)


def speed_step(velocity_mm_s: float, *, duration_s: float, ts_s: float, step_time_s: float = 0.0,
               start_mm: float = 0.0) -> Profile:
    """A velocity step at ``step_time_s``: position ramps at ``velocity_mm_s`` afterwards.

    Parameters
    ----------
    velocity_mm_s : float
        Step height [mm/s] (thesis 4.38: 1 rad/s at the motor = 1.5915 mm/s with a
        10 mm pitch; the thesis rounds it to 0.0157 m/s).
    duration_s : float
        Length of the sampled record [s].
    ts_s : float
        Sampling period [s].
    step_time_s : float
        Instant of the step [s].
    start_mm : float
        Start position [mm].

    Returns
    -------
    Profile
        The reference acceleration is zero everywhere (the step's impulse is not
        sampled).
    """
    ts_s = _positive("ts_s", ts_s)
    duration_s = _positive("duration_s", duration_s)
    step_time_s = _nonneg("step_time_s", step_time_s)
    vel = _finite("velocity_mm_s", velocity_mm_s)
    start_mm = _finite("start_mm", start_mm)
    t = _sample_times(duration_s, ts_s, 0.0)
    on = t >= step_time_s
    return Profile(
        kind="speed-step", ts_s=ts_s, t_s=t,
        position_mm=start_mm + np.where(on, vel * (t - step_time_s), 0.0),
        velocity_mm_s=np.where(on, vel, 0.0), acceleration_mm_s2=np.zeros(t.shape),
        distance_mm=float(vel * (t[-1] - step_time_s)), motion_time_s=step_time_s,
        peak_velocity_mm_s=abs(vel), peak_accel_mm_s2=0.0,
        segments=(),
    )
