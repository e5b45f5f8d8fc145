"""Reading ``predicted.csv``: a simulated tool path, for comparison with a measured part.

The file is written by ``feeddrive`` (``feeddrive simulate program --out``, ``feeddrive
study circle --out``, ``feeddrive study corner --out``; the writer is
``feeddrive.predicted``). metro reads it here on its own, because the dependency runs
one way only (feeddrive imports metro, never the reverse).

Format: comma-separated, one header row exactly ``t,x_ref,y_ref,x,y,segment,contour_error``
and one row of seven numbers per CNC sample:

=============  =======  ============================================================
column         unit     meaning
=============  =======  ============================================================
t              s        time since the start of the motion
x_ref, y_ref   mm       interpolator reference (what the CNC commands)
x, y           mm       simulated tool position (what the part gets)
segment        \\-       0-based index of the programmed element being interpolated
contour_error  µm       signed distance of (x, y) from the programmed path
=============  =======  ============================================================

Examples
--------
>>> import io
>>> text = "t,x_ref,y_ref,x,y,segment,contour_error\\n0,0,0,0,0,0,0\\n0.001,1,0,0.9,0,0,0\\n"
>>> p = read_predicted_csv(io.StringIO(text))
>>> len(p), p.position_mm()[1].tolist()
(2, [0.9, 0.0])
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError

__all__ = ["COLUMNS", "PredictedContour", "read_predicted_csv"]

COLUMNS = ("t", "x_ref", "y_ref", "x", "y", "segment", "contour_error")


@dataclass(frozen=True, kw_only=True, eq=False)
class PredictedContour:
    """The rows of a ``predicted.csv`` (arrays of equal length N).

    Attributes
    ----------
    t_s : (N,) float, s
    x_ref_mm, y_ref_mm : (N,) float, mm
        Interpolator reference (the programmed contour as commanded).
    x_mm, y_mm : (N,) float, mm
        Simulated tool position.
    segment : (N,) int
        0-based index of the programmed element.
    contour_error_um : (N,) float, µm
    source : str
        File name (or ``"predicted.csv"`` for a stream).
    """

    t_s: NDArray[np.float64]
    x_ref_mm: NDArray[np.float64]
    y_ref_mm: NDArray[np.float64]
    x_mm: NDArray[np.float64]
    y_mm: NDArray[np.float64]
    segment: NDArray[np.int64]
    contour_error_um: NDArray[np.float64]
    source: str = "predicted.csv"

    def __post_init__(self) -> None:
        n = None
        for name in ("t_s", "x_ref_mm", "y_ref_mm", "x_mm", "y_mm", "segment",
                     "contour_error_um"):
            arr = np.asarray(getattr(self, name), dtype=np.int64 if name == "segment" else float)
            if arr.ndim != 1:
                raise InputError(f"{self.source}: {name}: expected a 1-D array, got shape "
                                 f"{arr.shape}")
            if n is None:
                n = arr.shape[0]
            elif arr.shape[0] != n:
                raise InputError(f"{self.source}: {name}: expected {n} values, got "
                                 f"{arr.shape[0]}")
            arr = arr.copy()
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def __len__(self) -> int:
        return int(self.t_s.shape[0])

    def reference_mm(self) -> NDArray[np.float64]:
        """The reference path as (N, 2) points in mm."""
        return np.column_stack([self.x_ref_mm, self.y_ref_mm])

    def position_mm(self) -> NDArray[np.float64]:
        """The simulated tool positions as (N, 2) points in mm."""
        return np.column_stack([self.x_mm, self.y_mm])

    def segments(self) -> NDArray[np.int64]:
        """The distinct segment indices, in the order they are first cut."""
        _, first = np.unique(self.segment, return_index=True)
        return self.segment[np.sort(first)]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (source, number of samples, segments, duration)."""
        return {"source": self.source, "n_samples": len(self),
                "segments": [int(s) for s in self.segments()],
                "duration_s": float(self.t_s[-1] - self.t_s[0]) if len(self) else 0.0}


def read_predicted_csv(source: str | os.PathLike | IO[str]) -> PredictedContour:
    """Read a ``predicted.csv`` (see the module docstring for the format).

    Parameters
    ----------
    source : path or text stream

    Returns
    -------
    PredictedContour

    Raises
    ------
    InputError
        Unreadable file, wrong header (line 1), a row that is not seven numbers, a
        non-integer segment or a non-finite value (each naming the file and line), or no
        rows at all.
    """
    if hasattr(source, "read"):
        name = "predicted.csv"
        text = source.read()
    else:
        name = str(source)
        try:
            text = Path(source).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            reason = getattr(exc, "strerror", None) or str(exc)
            raise InputError(f"{name}: cannot read ({reason})") from exc
    lines = text.splitlines()
    header = tuple(h.strip() for h in lines[0].split(",")) if lines else ()
    if header != COLUMNS:
        got = repr(lines[0][:80]) if lines else "an empty file"
        raise InputError(f"{name} line 1: expected the predicted.csv header "
                         f"{','.join(COLUMNS)}, got {got}")
    rows = []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        parts = line.split(",")
        try:
            values = [float(v) for v in parts]
        except ValueError:
            values = []
        if len(values) != len(COLUMNS):
            raise InputError(f"{name} line {i}: expected {len(COLUMNS)} numbers "
                             f"({','.join(COLUMNS)}), got {line[:80]!r}")
        if not all(np.isfinite(values)):
            raise InputError(f"{name} line {i}: values must be finite, got {line[:80]!r}")
        if values[5] != round(values[5]) or values[5] < 0:
            raise InputError(f"{name} line {i}: segment must be a non-negative integer, "
                             f"got {parts[5].strip()!r}")
        rows.append(values)
    if not rows:
        raise InputError(f"{name}: no samples after the header")
    data = np.asarray(rows, dtype=float)
    return PredictedContour(t_s=data[:, 0], x_ref_mm=data[:, 1], y_ref_mm=data[:, 2],
                            x_mm=data[:, 3], y_mm=data[:, 4],
                            segment=data[:, 5].astype(np.int64), contour_error_um=data[:, 6],
                            source=name)
