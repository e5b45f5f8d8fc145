"""Result object of :func:`feeddrive.drive.simulate.simulate`: named signals and metrics."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError

__all__ = ["Nonlinearities", "SimulationMetrics", "SimulationResult", "SIGNALS", "compute_metrics"]

#: signal name -> (attribute, unit, label)
SIGNALS: dict[str, tuple[str, str, str]] = {
    "reference": ("reference_mm", "mm", "reference position"),
    "position": ("position_mm", "mm", "table position"),
    "following_error": ("following_error_um", "µm", "following error"),
    "velocity": ("velocity_mm_s", "mm/s", "table velocity"),
    "reference_velocity": ("reference_velocity_mm_s", "mm/s", "reference velocity"),
    "acceleration": ("acceleration_m_s2", "m/s²", "table acceleration"),
    "current": ("current_a", "A", "motor current"),
    "command": ("command_v", "V", "command voltage (DAC)"),
}


@dataclass(frozen=True, kw_only=True)
class Nonlinearities:
    """Which nonlinear effects the simulator models (all on by default).

    Attributes
    ----------
    encoder_quantisation : position measured in whole encoder increments (BLU).
    dac_quantisation : command rounded to the DAC step Kc.
    dac_saturation : command clipped to +-Umax (the DAC's code range).
    current_limit : the amplifier clamps the motor current at +-Imax.
    friction : Coulomb friction of the guideways, nut preload and technological
        force, opposing the motion, with stiction at standstill.
    """

    encoder_quantisation: bool = True
    dac_quantisation: bool = True
    dac_saturation: bool = True
    current_limit: bool = True
    friction: bool = True

    @classmethod
    def none(cls) -> Nonlinearities:
        """All off: the ideal linear sampled-data loop (``--ideal``)."""
        return cls(**{f.name: False for f in fields(cls)})

    @property
    def any(self) -> bool:
        """True when at least one nonlinearity is on."""
        return any(getattr(self, f.name) for f in fields(self))

    def to_dict(self) -> dict[str, bool]:
        """JSON-safe."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


_METRIC_KEYS = {
    "max_following_error_um": "µm",
    "overshoot_um": "µm",
    "settling_time_s": "s",
    "final_positioning_error_um": "µm",
    "peak_current_a": "A",
    "current_limit_reached": "",
    "acceleration_min_m_s2": "m/s²",
    "acceleration_max_m_s2": "m/s²",
}


@dataclass(frozen=True, kw_only=True, eq=False)
class SimulationMetrics:
    """Per-set, per-axis figures of merit, each an array of shape (B, A).

    Attributes
    ----------
    max_following_error_um : max |reference - position| over the run.
    overshoot_um : largest travel beyond the final reference, in the direction of
        the move (0 when there is none or the reference does not move).
    settling_time_s : time from the end of the reference motion until the position
        stays within ``settle_band_um`` of the final reference (NaN: never settled,
        or the reference still moves at the end).
    final_positioning_error_um : reference - position at the last sample.
    peak_current_a : max |i| over all sub-steps.
    current_limit_reached : whether the current clamp was active at any time.
    acceleration_min_m_s2, acceleration_max_m_s2 : range of the table acceleration.
    settle_band_um : the settling band used.

    Entries of diverged runs are NaN (and ``None`` in :meth:`to_dict`).
    """

    max_following_error_um: NDArray[np.float64]
    overshoot_um: NDArray[np.float64]
    settling_time_s: NDArray[np.float64]
    final_positioning_error_um: NDArray[np.float64]
    peak_current_a: NDArray[np.float64]
    current_limit_reached: NDArray[np.bool_]
    acceleration_min_m_s2: NDArray[np.float64]
    acceleration_max_m_s2: NDArray[np.float64]
    settle_band_um: float

    def for_axis(self, set_index: int, axis_index: int) -> dict[str, Any]:
        """JSON-safe metrics of one set and axis (NaN -> None)."""
        out: dict[str, Any] = {}
        for key in _METRIC_KEYS:
            value = getattr(self, key)[set_index, axis_index]
            if key == "current_limit_reached":
                out[key] = bool(value)
            else:
                out[key] = float(value) if np.isfinite(value) else None
        return out


def compute_metrics(*, ts_s: float, reference_mm: NDArray, position_mm: NDArray,
                    peak_current_a: NDArray, current_limited: NDArray, accel_min: NDArray,
                    accel_max: NDArray, settle_band_um: float, diverged: NDArray,
                    following_error_um: NDArray | None = None) -> SimulationMetrics:
    """Metrics from signals of shape (B, A, K); see :class:`SimulationMetrics`.

    ``following_error_um`` (``(reference - position) * 1000``), when the caller has it,
    saves recomputing it; the metrics are the same (scaling by 1000 is monotone).
    Works with at most two temporaries of the size of ``position_mm``.
    """
    k = reference_mm.shape[-1]
    # reference_mm may have B = 1 (shared by all sets): reference-only quantities are
    # computed once, the rest broadcasts
    if following_error_um is None:
        following_error_um = np.subtract(reference_mm, position_mm)
        following_error_um *= 1000.0
    fe = following_error_um
    max_err = np.maximum(fe.max(axis=-1), -fe.min(axis=-1))       # max |fe|, no temporary
    r_final = reference_mm[..., -1]
    r_start = reference_mm[..., 0]
    direction = np.sign(r_final - r_start)
    dev = np.subtract(position_mm, r_final[..., None])
    band = np.abs(dev)
    band *= 1000.0
    outside = band > settle_band_um
    del band
    dev *= direction[..., None]
    over = dev.max(axis=-1)
    del dev
    overshoot = np.where(direction != 0, np.maximum(over, 0.0), 0.0) * 1000.0
    moving = np.abs(np.diff(reference_mm, axis=-1)) > 0
    any_moving = moving.any(axis=-1)
    last_move = np.argmax(moving[..., ::-1], axis=-1) if k > 1 else np.zeros(
        moving.shape[:-1], dtype=np.int64)     # (one sample: no motion)
    k_end = np.broadcast_to(np.where(any_moving, k - last_move, 0), position_mm.shape[:-1])
    any_out = outside.any(axis=-1)
    last_out = np.where(any_out, k - 1 - np.argmax(outside[..., ::-1], axis=-1), -1)
    settled_at = np.maximum(last_out + 1, k_end)
    settle = np.where((last_out < k - 1) & (k_end < k - 1), (settled_at - k_end) * ts_s, np.nan)
    nan_if = np.where(diverged, np.nan, 1.0)
    return SimulationMetrics(
        max_following_error_um=max_err * nan_if,
        overshoot_um=overshoot * nan_if,
        settling_time_s=settle * nan_if,
        final_positioning_error_um=fe[..., -1] * nan_if,
        peak_current_a=peak_current_a * nan_if,
        current_limit_reached=np.asarray(current_limited, dtype=bool) & ~diverged,
        acceleration_min_m_s2=accel_min * nan_if,
        acceleration_max_m_s2=accel_max * nan_if,
        settle_band_um=float(settle_band_um),
    )


@dataclass(frozen=True, kw_only=True, eq=False)
class SimulationResult:
    """Signals of a simulation, sampled at the CNC period, each of shape (B, A, K).

    Attributes
    ----------
    t_s : ndarray (K,)
        Sample instants ``k * ts_s``.
    axes : tuple of str
        Axis names (length A).
    reference_mm, position_mm : reference and actual table position [mm].
    following_error_um : reference - actual position [µm].
    velocity_mm_s, reference_velocity_mm_s : table and reference velocity [mm/s].
    acceleration_m_s2 : table acceleration [m/s²] (just after each sample instant).
    current_a : motor current [A] (just after each sample instant, after the clamp).
    command_v : DAC output voltage held over the period [V].
    metrics : SimulationMetrics
    diverged : ndarray (B, A) bool
        Runs that diverged (only with ``on_diverge="mark"``); their signals are zero
        from ``diverged_at_s`` on.
    diverged_at_s : ndarray (B, A)
        Time the divergence was detected (NaN where none).
    nonlinear : Nonlinearities
    ts_s, substeps, delay_samples : the discretisation used.
    labels : tuple of str
        Names of the parameter sets (may be empty).
    """

    t_s: NDArray[np.float64]
    axes: tuple[str, ...]
    reference_mm: NDArray[np.float64]
    position_mm: NDArray[np.float64]
    following_error_um: NDArray[np.float64]
    velocity_mm_s: NDArray[np.float64]
    reference_velocity_mm_s: NDArray[np.float64]
    acceleration_m_s2: NDArray[np.float64]
    current_a: NDArray[np.float64]
    command_v: NDArray[np.float64]
    metrics: SimulationMetrics
    diverged: NDArray[np.bool_]
    diverged_at_s: NDArray[np.float64]
    nonlinear: Nonlinearities
    ts_s: float
    substeps: int
    delay_samples: int
    labels: tuple[str, ...] = field(default=())

    @property
    def n_sets(self) -> int:
        """Number of parameter sets B."""
        return int(self.position_mm.shape[0])

    def axis_index(self, axis: str | int | None) -> int:
        """Index of an axis given by name or index (None: the first)."""
        if axis is None:
            return 0
        if isinstance(axis, int | np.integer):
            if not 0 <= int(axis) < len(self.axes):
                raise InputError(f"axis: expected 0..{len(self.axes) - 1}, got {axis}")
            return int(axis)
        if axis not in self.axes:
            raise InputError(f"axis: expected one of {', '.join(self.axes)}, got {axis!r}")
        return self.axes.index(axis)

    def signal(self, name: str, *, axis: str | int | None = None,
               set_index: int = 0) -> NDArray[np.float64]:
        """One signal of one set and axis, shape (K,); ``name`` as in :data:`SIGNALS`."""
        if name not in SIGNALS:
            raise InputError(f"signal: expected one of {', '.join(SIGNALS)}, got {name!r}")
        if not -self.n_sets <= set_index < self.n_sets:
            raise InputError(f"set_index: expected 0..{self.n_sets - 1}, got {set_index}")
        return getattr(self, SIGNALS[name][0])[set_index, self.axis_index(axis)]

    def to_dict(self, *, set_index: int | None = None) -> dict[str, Any]:
        """JSON-safe summary: provenance and metrics per set and axis (no signals)."""
        sets = range(self.n_sets) if set_index is None else [set_index]
        runs = []
        for b in sets:
            run = {"axes": {ax: self.metrics.for_axis(b, a) for a, ax in enumerate(self.axes)},
                   "diverged": bool(self.diverged[b].any())}
            if self.labels:
                run["label"] = self.labels[b]
            runs.append(run)
        return {
            "ts_s": self.ts_s, "n_samples": int(self.t_s.size),
            "duration_s": float(self.t_s[-1]) if self.t_s.size else 0.0,
            "substeps": self.substeps, "delay_samples": self.delay_samples,
            "nonlinear": self.nonlinear.to_dict(),
            "settle_band_um": self.metrics.settle_band_um,
            "runs": runs,
        }

    def plot(self, name: str = "following_error", *, axis: str | int | None = None,
             set_index: int = 0, ax: Any = None) -> Any:
        """Plot one signal against time (see :func:`feeddrive.plot.sim.plot_signal`)."""
        from feeddrive.plot.sim import plot_signal

        return plot_signal(self, name, axis=axis, set_index=set_index, ax=ax)
