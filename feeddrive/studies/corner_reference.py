"""The corner study's reference and closed forms (:mod:`feeddrive.studies.corner`).

:func:`corner_reference` samples the two blocks S -> C -> E of the study (exact stop:
two trapezoidal feed profiles, the second starting when the first has stopped;
continuous: one profile along the polyline, the velocity turning within one period);
:func:`first_order_corner_mm` and :func:`sampled_first_order_corner_mm` give the corner
deviation of first-order axes in continuous mode (max contour error ``v / (e Kv)`` for
equal gains). The derivations are in the docstring of :mod:`feeddrive.studies.corner`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError

__all__ = ["MODES", "corner_reference", "first_order_corner_mm",
           "sampled_first_order_corner_mm"]

#: the study's modes (``both`` runs the first two)
MODES = ("exact-stop", "continuous", "both")


# ------------------------------------------------------------------ reference
def _feed_profile(distance_mm: float, v: float, a: float, ts: float
                  ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Path position and speed at ``k Ts`` until (and including) the first stopped sample."""
    from feeddrive.cnc.trajectory import check_sample_count, trapezoidal

    if math.isinf(a):
        n = check_sample_count(math.ceil(distance_mm / (v * ts) - 1e-9) + 1, ts_s=ts,
                               what="reference")
        t = np.arange(n) * ts
        s = np.minimum(v * t, distance_mm)
        return s, np.where(s < distance_mm, v, 0.0)
    p = trapezoidal(distance_mm, feed_mm_min=v * 60.0, accel_mm_s2=a, ts_s=ts, dwell_s=0.0)
    return p.position_mm, p.velocity_mm_s


def corner_reference(mode: str, *, leg_mm: float, feed_mm_min: float, accel_x_mm_s2: float,
                     accel_y_mm_s2: float, ts_s: float, wait_samples: int = 0
                     ) -> dict[str, Any]:
    """Sampled reference of the two blocks (module docstring).

    ``wait_samples`` (exact stop only): periods the CNC waits at the corner after the
    first block's reference has stopped (an in-position check) before the second starts.

    Returns
    -------
    dict
        ``position_mm`` and ``velocity_mm_s`` (2, K); ``segment`` (K,) the block being
        interpolated (0, 1); ``corner_index`` the sample at which the second block takes
        over; ``corner_speed_mm_s`` the path speed there (continuous mode; 0 for
        exact stop).
    """
    if mode not in MODES[:2]:
        raise InputError(f"mode: expected one of {', '.join(MODES[:2])}, got {mode!r}")
    v = feed_mm_min / 60.0
    big = leg_mm
    if int(wait_samples) != wait_samples or wait_samples < 0:
        raise InputError(f"wait_samples: expected an integer >= 0, got {wait_samples!r}")
    wait = int(wait_samples)
    if mode == "exact-stop":
        s1, v1 = _feed_profile(big, v, accel_x_mm_s2, ts_s)
        s2, v2 = _feed_profile(big, v, accel_y_mm_s2, ts_s)
        # the first sample at or after the X reference stops, plus the wait
        k1 = s1.size - 1 + wait
        x = np.concatenate([s1, np.full(wait + s2.size - 1, big)])
        y = np.concatenate([np.zeros(k1), s2])
        vx = np.concatenate([v1, np.zeros(wait + s2.size - 1)])
        vy = np.concatenate([np.zeros(k1), v2])
        seg = (np.arange(x.size) >= k1).astype(np.int64)
        return {"position_mm": np.stack([x, y]), "velocity_mm_s": np.stack([vx, vy]),
                "segment": seg, "corner_index": int(k1), "corner_speed_mm_s": 0.0}
    s, sd = _feed_profile(2.0 * big, v, min(accel_x_mm_s2, accel_y_mm_s2), ts_s)
    second = s >= big
    x = np.minimum(s, big)
    y = np.maximum(s - big, 0.0)
    vx = np.where(second, 0.0, sd)
    vy = np.where(second, sd, 0.0)
    kc = int(np.argmax(second))
    # the path speed when the tool reference reaches the corner (between samples)
    if kc > 0 and s[kc] > s[kc - 1]:
        f = (big - s[kc - 1]) / (s[kc] - s[kc - 1])
        vc = float(sd[kc - 1] + f * (sd[kc] - sd[kc - 1]))
    else:
        vc = float(sd[kc])
    return {"position_mm": np.stack([x, y]), "velocity_mm_s": np.stack([vx, vy]),
            "segment": second.astype(np.int64), "corner_index": kc, "corner_speed_mm_s": vc}


# ------------------------------------------------------------------ closed forms
def first_order_corner_mm(speed_mm_s: float, kvx_per_s: float, kvy_per_s: float) -> float:
    """Max contour error [mm] of first-order axes at a 90° corner taken at constant speed.

    ``v / (e Kv)`` for equal gains; otherwise the crossing of ``cx e^{-Kvx t}`` and
    ``v t - cy (1 - e^{-Kvy t})`` (bisection to machine precision).

    >>> round(first_order_corner_mm(250.0, 327.5, 327.5) * 1000.0, 1)   # v/(e Kv), µm
    280.8
    """
    v, kx, ky = float(speed_mm_s), float(kvx_per_s), float(kvy_per_s)
    if v <= 0:
        return 0.0
    cx, cy = v / kx, v / ky

    def gap(t: float) -> float:
        return cx * math.exp(-kx * t) - (v * t - cy * (1.0 - math.exp(-ky * t)))

    lo, hi = 0.0, 1.0 / min(kx, ky)
    while gap(hi) > 0:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if gap(mid) > 0:
            lo = mid
        else:
            hi = mid
    return cx * math.exp(-kx * 0.5 * (lo + hi))


def sampled_first_order_corner_mm(speed_mm_s: float, kvx_per_s: float, kvy_per_s: float,
                                  ts_s: float) -> float:
    """The same for the sampled loop with a pure-integrator plant, corner on a sample.

    ``x_{k+1} = x_k + Kv Ts (r_k - x_k)``: max over k of ``min(cx px^k, v Ts k - cy +
    cy py^k)``, ``p = 1 - Kv Ts``. Valid for ``0 < Kv Ts < 1``; NaN otherwise.
    """
    v, ts = float(speed_mm_s), float(ts_s)
    gx, gy = kvx_per_s * ts, kvy_per_s * ts
    if not (0 < gx < 1 and 0 < gy < 1) or v <= 0:
        return float("nan")
    n = int(20.0 / min(gx, gy)) + 10
    k = np.arange(n)
    cx, cy = v / kvx_per_s, v / kvy_per_s
    return float(np.max(np.minimum(cx * (1 - gx) ** k, v * ts * k - cy + cy * (1 - gy) ** k)))
