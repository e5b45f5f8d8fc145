"""Plots of the linear position-loop analysis (Bode and step response).

Library code: never shows or saves; the CLI saves and closes the figures.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from feeddrive.drive.model import LoopAnalysis

__all__ = ["plot_bode", "plot_step"]


def plot_bode(result: LoopAnalysis, *, ax: Any = None) -> Any:
    """Bode plot of the open loop (magnitude, phase) and the closed-loop magnitude.

    Parameters
    ----------
    result : LoopAnalysis
    ax : pair of matplotlib Axes, optional
        (magnitude, phase) axes to draw into; a fresh figure with two when None.

    Returns
    -------
    numpy.ndarray of two Axes
        The magnitude and phase axes. Margins are marked when finite.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _fig, ax = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    ax_mag, ax_ph = np.asarray(ax, dtype=object).ravel()[:2]
    w = result.omega_rad_s
    ax_mag.semilogx(w, 20 * np.log10(result.open_loop_mag), label="open loop L")
    ax_mag.semilogx(w, 20 * np.log10(result.closed_loop_mag), label="closed loop T")
    ax_mag.axhline(0.0, color="0.6", lw=0.8)
    ax_mag.axhline(-3.0, color="0.6", lw=0.8, ls=":")
    if math.isfinite(result.bandwidth_rad_s):
        ax_mag.axvline(result.bandwidth_rad_s, color="C1", lw=0.8, ls="--",
                       label=f"bandwidth {result.bandwidth_rad_s:.0f} rad/s")
    ax_mag.set_ylabel("magnitude [dB]")
    ax_mag.legend(loc="lower left", fontsize="small")
    ax_mag.grid(True, which="both", alpha=0.3)
    ax_ph.semilogx(w, result.open_loop_phase_deg, label="open loop L")
    ax_ph.axhline(-180.0, color="0.6", lw=0.8)
    if math.isfinite(result.phase_margin_deg) and math.isfinite(result.gain_crossover_rad_s):
        ax_ph.plot([result.gain_crossover_rad_s] * 2,
                   [-180.0, -180.0 + result.phase_margin_deg], color="C2",
                   label=f"phase margin {result.phase_margin_deg:.1f} deg")
    if math.isfinite(result.gain_margin_db) and math.isfinite(result.phase_crossover_rad_s):
        ax_mag.plot([result.phase_crossover_rad_s] * 2, [0.0, -result.gain_margin_db],
                    color="C3", label=f"gain margin {result.gain_margin_db:.1f} dB")
        ax_mag.legend(loc="lower left", fontsize="small")
    ax_ph.set_xlabel("frequency [rad/s]")
    ax_ph.set_ylabel("phase [deg]")
    ax_ph.legend(loc="lower left", fontsize="small")
    ax_ph.grid(True, which="both", alpha=0.3)
    ax_mag.set_title(f"axis {result.model.axis}: Kv = {result.model.kv_per_s:.2f} 1/s")
    return np.array([ax_mag, ax_ph], dtype=object)


def plot_step(result: LoopAnalysis, *, ax: Any = None) -> Any:
    """Unit step response of the closed position loop (time in ms).

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(result.step_t_s * 1e3, result.step_y, label="position / step")
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("position / step height [1]")
    title = f"axis {result.model.axis}: step response"
    if math.isfinite(result.overshoot_percent):
        title += f", overshoot {result.overshoot_percent:.1f} %"
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return ax
