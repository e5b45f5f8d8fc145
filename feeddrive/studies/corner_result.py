"""The corner study's result (:mod:`feeddrive.studies.corner`): one :class:`CornerRun` per
mode and controller set (the signals and their measures) and :class:`CornerStudy`, the runs
with the summary document."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError
from feeddrive.studies.corner_settings import CornerSettings

__all__ = ["CornerRun", "CornerStudy"]


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerRun:
    """One simulated set of one mode (signals of shape (K,) or (K, 2))."""

    mode: str
    label: str
    kd: float
    kff: float
    t_s: NDArray[np.float64]
    corner_time_s: float
    reference_mm: NDArray[np.float64]
    position_mm: NDArray[np.float64]
    velocity_mm_s: NDArray[np.float64]
    reference_velocity_mm_s: NDArray[np.float64]
    following_error_um: NDArray[np.float64]
    current_a: NDArray[np.float64]
    contour_error_um: NDArray[np.float64]
    element: NDArray[np.int64]
    segment: NDArray[np.int64]
    zone: NDArray[np.bool_]
    summary: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerStudy:
    """Result of :func:`~feeddrive.studies.corner.corner_study`: the runs and the summary
    document."""

    settings: CornerSettings
    machine: str
    leg_mm: float
    imax_a: float
    runs: tuple[CornerRun, ...]
    summary: dict[str, Any] = field(default_factory=dict)

    def run(self, mode: str | None = None, label: str = "requested") -> CornerRun:
        """The run of ``mode`` (default: the first simulated) and set ``label``."""
        mode = mode or self.settings.modes[0]
        for r in self.runs:
            if r.mode == mode and r.label == label:
                return r
        raise InputError(f"run: no run {mode!r}/{label!r}; have "
                         f"{', '.join(sorted({r.mode + '/' + r.label for r in self.runs}))}")

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (without the envelope)."""
        return dict(self.summary)

    def predicted(self, mode: str | None = None):  # noqa: ANN201 - PredictedContour
        """The requested run of ``mode`` as a :class:`metro.io.predicted.PredictedContour`
        (every sample cut: the two moves from rest to rest are the corner test)."""
        from metro.io.predicted import PredictedContour

        r = self.run(mode)
        return PredictedContour(t_s=r.t_s, x_ref_mm=r.reference_mm[:, 0],
                                y_ref_mm=r.reference_mm[:, 1], x_mm=r.position_mm[:, 0],
                                y_mm=r.position_mm[:, 1], segment=r.segment,
                                contour_error_um=r.contour_error_um,
                                cut=np.ones(r.t_s.size, dtype=bool))
