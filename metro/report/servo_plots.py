"""Plot of a servo-mismatch diagnosis: measured deviation, its 2-lobe, predicted paths.

Draws on ``ax`` (a fresh figure when None) and returns the Axes; never shows or saves.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from metro.errors import InputError

__all__ = ["plot_servo"]


def plot_servo(result: Any, *, ax: Any = None,
               predicted: Mapping[str, tuple[ArrayLike, ArrayLike]] | None = None) -> Any:
    """Radial deviation over the polar angle with the fitted 2-lobe and predictions.

    Parameters
    ----------
    result : metro.evaluate.servo.ServoMismatch
        Must carry its ``profile`` (the LSCI radial profile).
    ax : matplotlib Axes, optional
    predicted : mapping label -> (angle_deg, deviation_um), optional
        Further curves (e.g. the feeddrive circle study before and after the Kp change),
        drawn with their mean removed so that they compare with the LSCI profile.

    Returns
    -------
    matplotlib Axes
        Lines in this order: measured points, fitted 2-lobe, then ``predicted``.

    Raises
    ------
    InputError
        The result has no profile.
    """
    prof = getattr(result, "profile", None)
    if prof is None:
        raise InputError("plot_servo: the result carries no profile (use servo_mismatch's)")
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(8.0, 4.5))
    deg = np.degrees(prof.angle_rad)
    dev = prof.deviation_mm * 1e3
    ax.plot(deg, dev - dev.mean(), ".", ms=3, color="0.55", label="measured (about LSCI)")
    t = np.radians(np.linspace(0.0, 360.0, 721))
    two = result.c2_um * np.cos(2 * t) + result.s2_um * np.sin(2 * t)
    ax.plot(np.degrees(t), two, "-", color="tab:blue", lw=2,
            label=f"2 UPR fit: {result.amplitude_um:.2f} µm at {result.ellipse_axis_deg:.1f}°")
    for (label, (a_deg, d_um)), colour in zip((predicted or {}).items(),
                                              ("tab:red", "tab:green", "tab:purple",
                                               "tab:orange"), strict=False):
        a = np.asarray(a_deg, dtype=float)
        d = np.asarray(d_um, dtype=float)
        order = np.argsort(np.mod(a, 360.0))
        ax.plot(np.mod(a, 360.0)[order], (d - d.mean())[order], "-", color=colour, lw=1.2,
                label=label)
    for c in (0, 90, 180, 270, 360):
        ax.axvline(c, color="0.85", lw=0.8, zorder=0)
    ax.set_xlim(0, 360)
    ax.set_xticks(range(0, 361, 45))
    ax.set_xlabel("polar angle [deg]")
    ax.set_ylabel("radial deviation [µm]")
    ax.set_title(f"servo mismatch: {result.lagging_axis} lags by "
                 f"{result.lag_difference_ms:.3f} ms ({result.direction.upper()}, "
                 f"{result.feed_mm_min:g} mm/min)")
    ax.legend(loc="best", fontsize="small")
    return ax
