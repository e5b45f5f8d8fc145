"""``predicted.csv``: a simulated tool path, for comparison with a measured part.

The one home of the format: the dataclass (:class:`PredictedContour`), the reader and
the writer. feeddrive writes it (``feeddrive simulate program --out``, ``feeddrive study
circle --out``, ``feeddrive study corner --out``); metro reads it (``metro compare``).
It lives in metro because the dependency runs one way only (feeddrive imports metro,
never the reverse).

Format: comma-separated, one header row exactly
``t,x_ref,y_ref,x,y,segment,contour_error,cut`` and one row of eight numbers per CNC
sample:

=============  =======  ============================================================
column         unit     meaning
=============  =======  ============================================================
t              s        time since the start of the motion
x_ref, y_ref   mm       interpolator reference (what the CNC commands)
x, y           mm       simulated tool position (what the part gets)
segment        \\-       0-based index of the programmed element being interpolated
contour_error  µm       signed distance of (x, y) from the programmed path, + left of
                        the direction of travel (see :mod:`feeddrive.contour.error`)
cut            0 / 1    1 where the sample is part of the cut contour: a feed move with
                        the beam on, past any run-in; 0 for rapid moves, moves with the
                        beam off and a study's start from rest
=============  =======  ============================================================

The columns carry no unit suffix (the issue's contract); the units are fixed as above.
Files of the first version have no ``cut`` column (seven columns); they are still read,
with ``cut`` unknown (``None``): ``metro compare`` then finds the rapid moves by their
step length (:func:`metro.compare.features.rapid_segments`).
Precision: time ``%.6f`` s (1 µs), positions ``%.9f`` mm (1 pm), contour error ``%.6f`` µm.

Examples
--------
>>> import io
>>> import numpy as np
>>> t = np.arange(3) * 1e-3
>>> p = PredictedContour(t_s=t, x_ref_mm=t, y_ref_mm=0 * t, x_mm=t, y_mm=0 * t,
...                      segment=[0, 0, 1], contour_error_um=[0.0, 0.5, -0.25],
...                      cut=[False, True, True])
>>> text = predicted_csv_text(p)
>>> text.splitlines()[0]
't,x_ref,y_ref,x,y,segment,contour_error,cut'
>>> q = read_predicted_csv(io.StringIO(text))
>>> q.segment.tolist(), q.contour_error_um.tolist(), q.cut.tolist()
([0, 0, 1], [0.0, 0.5, -0.25], [False, True, True])
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError

__all__ = ["COLUMNS", "PredictedContour", "predicted_csv_text", "read_predicted_csv",
           "write_predicted_csv"]

COLUMNS = ("t", "x_ref", "y_ref", "x", "y", "segment", "contour_error", "cut")
#: the header of the first version of the format (no ``cut`` column), still read
COLUMNS_V1 = COLUMNS[:-1]
_FORMATS = ("%.6f", "%.9f", "%.9f", "%.9f", "%.9f", "%d", "%.6f", "%d")
_FLOATS = ("t_s", "x_ref_mm", "y_ref_mm", "x_mm", "y_mm", "contour_error_um")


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
        Signed contour error (+ left of the direction of travel).
    cut : (N,) bool or None
        Samples that are part of the cut contour (see the module docstring); ``None``
        when not known (a file of the first version).
    source : str
        File name (or ``"predicted.csv"`` for a stream or a path made in memory).

    Raises
    ------
    InputError
        Arrays of different lengths or not 1-D, non-finite values, segment indices that
        are not non-negative integers, a ``cut`` that is not 0/1.
    """

    t_s: NDArray[np.float64]
    x_ref_mm: NDArray[np.float64]
    y_ref_mm: NDArray[np.float64]
    x_mm: NDArray[np.float64]
    y_mm: NDArray[np.float64]
    segment: NDArray[np.int64]
    contour_error_um: NDArray[np.float64]
    cut: NDArray[np.bool_] | None = None
    source: str = "predicted.csv"

    def __post_init__(self) -> None:
        n = None
        names = (*_FLOATS, "segment") + (("cut",) if self.cut is not None else ())
        for name in names:
            raw = np.asarray(getattr(self, name))
            if name == "segment":
                arr = raw.astype(np.int64)
                if raw.size and (not np.all(arr == raw) or arr.min() < 0):
                    raise InputError(f"{self.source}: segment: expected non-negative integer "
                                     "element indices")
            elif name == "cut":
                arr = raw.astype(bool)
                if raw.size and not np.all((raw == 0) | (raw == 1)):
                    raise InputError(f"{self.source}: cut: expected 0 or 1 per sample")
            else:
                arr = raw.astype(float)
                if not np.all(np.isfinite(arr)):
                    raise InputError(f"{self.source}: {name}: values must be finite")
            if arr.ndim != 1:
                raise InputError(f"{self.source}: {name}: expected a 1-D array, got shape "
                                 f"{arr.shape}")
            if n is None:
                n = arr.shape[0]
            elif arr.shape[0] != n:
                raise InputError(f"{self.source}: {name}: expected {n} values like t_s, got "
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
        """JSON-safe summary (source, number of samples, segments, duration, cut samples:
        ``None`` when the file does not say)."""
        return {"source": self.source, "n_samples": len(self),
                "segments": [int(s) for s in self.segments()],
                "duration_s": float(self.t_s[-1] - self.t_s[0]) if len(self) else 0.0,
                "cut_samples": None if self.cut is None else int(np.count_nonzero(self.cut))}

    def to_array(self) -> NDArray[np.float64]:
        """The rows as an (N, 8) float array in :data:`COLUMNS` order (needs ``cut``)."""
        if self.cut is None:
            raise InputError(f"{self.source}: cut: unknown (a first-version file); give "
                             "the cut samples to write predicted.csv")
        return np.column_stack([self.t_s, self.x_ref_mm, self.y_ref_mm, self.x_mm, self.y_mm,
                                self.segment.astype(float), self.contour_error_um,
                                self.cut.astype(float)])


def predicted_csv_text(path: PredictedContour) -> str:
    """The CSV document for ``path`` as a string (header + rows)."""
    buf = io.StringIO()
    write_predicted_csv(buf, path)
    return buf.getvalue()


def write_predicted_csv(target: str | os.PathLike | IO[str], path: PredictedContour) -> None:
    """Write ``path`` as ``predicted.csv`` to a file name or an open text stream.

    A file name is written atomically (:func:`metro.atomic.atomic_write`); commands
    call it inside ``report_folder``, which guards against overwriting.
    """
    if not isinstance(path, PredictedContour):
        raise InputError(f"write_predicted_csv: expected a PredictedContour, got "
                         f"{type(path).__name__}")
    if hasattr(target, "write"):
        np.savetxt(target, path.to_array(), fmt=_FORMATS, delimiter=",",
                   header=",".join(COLUMNS), comments="")
        return
    from metro.atomic import atomic_write

    atomic_write(target, predicted_csv_text(path))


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
        Unreadable file, wrong header (line 1), a row that is not eight numbers (seven
        in a first-version file), a non-integer segment, a cut that is not 0/1 or a
        non-finite value (each naming the file and line), or no rows at all.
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
    if header not in (COLUMNS, COLUMNS_V1):
        got = repr(lines[0][:80]) if lines else "an empty file"
        raise InputError(f"{name} line 1: expected the predicted.csv header "
                         f"{','.join(COLUMNS)}, got {got}")
    ncol = len(header)
    rows = []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        parts = line.split(",")
        try:
            values = [float(v) for v in parts]
        except ValueError:
            values = []
        if len(values) != ncol:
            raise InputError(f"{name} line {i}: expected {ncol} numbers "
                             f"({','.join(header)}), got {line[:80]!r}")
        if not all(np.isfinite(values)):
            raise InputError(f"{name} line {i}: values must be finite, got {line[:80]!r}")
        if values[5] != round(values[5]) or values[5] < 0:
            raise InputError(f"{name} line {i}: segment must be a non-negative integer, "
                             f"got {parts[5].strip()!r}")
        if ncol == len(COLUMNS) and values[7] not in (0.0, 1.0):
            raise InputError(f"{name} line {i}: cut must be 0 or 1, got {parts[7].strip()!r}")
        rows.append(values)
    if not rows:
        raise InputError(f"{name}: no samples after the header")
    data = np.asarray(rows, dtype=float)
    return PredictedContour(t_s=data[:, 0], x_ref_mm=data[:, 1], y_ref_mm=data[:, 2],
                            x_mm=data[:, 3], y_mm=data[:, 4],
                            segment=data[:, 5].astype(np.int64), contour_error_um=data[:, 6],
                            cut=data[:, 7] > 0.5 if ncol == len(COLUMNS) else None,
                            source=name)
