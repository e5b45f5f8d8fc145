"""The result of a position-loop analysis (:func:`feeddrive.drive.model.analyze`).

:class:`LoopAnalysis` holds the poles, damping, margins, bandwidth, step figures and the
curves the plots need (:mod:`feeddrive.plot.model`); it is re-exported by
:mod:`feeddrive.drive.model`, where the analysis is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["LoopAnalysis"]


@dataclass(frozen=True, kw_only=True, eq=False)
class LoopAnalysis:
    """Poles, damping, margins, bandwidth and step figures of one position loop.

    ``damping_ratio`` and ``natural_frequency_rad_s`` belong to the dominant (slowest)
    closed-loop pole or pair (1.0 for a real pole); ``loop_damping_ratio`` is
    (1 + Kv Td) / (2 sqrt(Kv tau)) of the second-order loop without delay, which exceeds 1
    when the loop is overdamped. Margins as python-control's ``stability_margins``
    (``returnall=True``), taking the smallest margin over all crossovers (python-control's
    own choice can pick a later crossover on an unstable loop); infinite gain margin when
    the phase never crosses -180 degrees.
    """

    model: Any  # feeddrive.drive.model.DriveModel
    poles: NDArray[np.complex128]
    stable: bool
    damping_ratio: float
    natural_frequency_rad_s: float
    loop_damping_ratio: float
    gain_margin: float
    gain_margin_db: float
    phase_margin_deg: float
    gain_crossover_rad_s: float
    phase_crossover_rad_s: float
    bandwidth_rad_s: float
    overshoot_percent: float
    rise_time_s: float
    settling_time_s: float
    omega_rad_s: NDArray[np.float64]
    open_loop_mag: NDArray[np.float64]
    open_loop_phase_deg: NDArray[np.float64]
    closed_loop_mag: NDArray[np.float64]
    step_t_s: NDArray[np.float64]
    step_y: NDArray[np.float64]
    #: z-plane poles of the sampled loop (``poles`` are then their s equivalents ln(z)/Ts)
    poles_z: NDArray[np.complex128] | None = None
    #: the continuous approximation's figures, beside the sampled loop's (labelled)
    continuous: dict[str, Any] | None = None

    @property
    def sampled(self) -> bool:
        """Figures of the sampled loop (ZOH at Ts), as the simulator runs it."""
        return self.model.ts_s > 0

    @property
    def bandwidth_hz(self) -> float:
        """-3 dB bandwidth [Hz]."""
        return self.bandwidth_rad_s / (2 * math.pi)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (no curves). Infinite margins become null in JSON."""
        return {
            "model": self.model.to_dict(),
            "poles": [[float(p.real), float(p.imag)] for p in self.poles],
            "stable": self.stable,
            "damping_ratio": self.damping_ratio,
            "natural_frequency_rad_s": self.natural_frequency_rad_s,
            "loop_damping_ratio": self.loop_damping_ratio,
            "gain_margin": self.gain_margin, "gain_margin_db": self.gain_margin_db,
            "phase_margin_deg": self.phase_margin_deg,
            "gain_crossover_rad_s": self.gain_crossover_rad_s,
            "phase_crossover_rad_s": self.phase_crossover_rad_s,
            "bandwidth_rad_s": self.bandwidth_rad_s, "bandwidth_hz": self.bandwidth_hz,
            "overshoot_percent": self.overshoot_percent, "rise_time_s": self.rise_time_s,
            "settling_time_s": self.settling_time_s,
            "loop": ("sampled (ZOH at Ts, as simulated)" if self.sampled
                     else "continuous approximation"),
            "poles_z": (None if self.poles_z is None else
                        [[float(p.real), float(p.imag)] for p in self.poles_z]),
            "continuous_approximation": self.continuous,
        }

    def plot(self, *, ax=None):  # noqa: ANN001, ANN201
        """Bode plot of the loop (see :func:`feeddrive.plot.model.plot_bode`)."""
        from feeddrive.plot.model import plot_bode

        return plot_bode(self, ax=ax)
