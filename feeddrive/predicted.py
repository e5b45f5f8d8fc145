"""The ``predicted.csv`` file: a simulated tool path for comparison with a measured part.

One writer and one reader for every command that predicts a path (``feeddrive study
circle``, ``feeddrive simulate program``), so metro and other consumers read one format.

Columns (header row exactly as below, comma-separated, one row per CNC sample)
------------------------------------------------------------------------------
=============  =======  ============================================================
column         unit     meaning
=============  =======  ============================================================
t              s        time since the start of the motion
x_ref, y_ref   mm       interpolator reference (what the CNC commands)
x, y           mm       simulated tool position (what the part gets)
segment        \\-       0-based index of the programmed element being interpolated
contour_error  µm       signed distance of (x, y) from the programmed path, + left of
                        the direction of travel (see :mod:`feeddrive.contour`)
=============  =======  ============================================================

The columns carry no unit suffix (the issue's contract); the units are fixed as above.
Precision: time ``%.6f`` s (1 µs), positions ``%.9f`` mm (1 pm), contour error ``%.6f`` µm.

Examples
--------
>>> import numpy as np, io
>>> from feeddrive.predicted import PredictedPath, write_predicted, read_predicted
>>> t = np.arange(3) * 1e-3
>>> p = PredictedPath(t_s=t, x_ref_mm=t, y_ref_mm=0 * t, x_mm=t, y_mm=0 * t,
...                   segment=[0, 0, 1], contour_error_um=[0.0, 0.5, -0.25])
>>> buf = io.StringIO(); write_predicted(buf, p)
>>> buf.getvalue().splitlines()[0]
't,x_ref,y_ref,x,y,segment,contour_error'
>>> q = read_predicted(io.StringIO(buf.getvalue()))
>>> q.segment.tolist(), q.contour_error_um.tolist()
([0, 0, 1], [0.0, 0.5, -0.25])
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from typing import IO

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError
from metro.predicted_io import COLUMNS

UNITS = {
    "t": "s",
    "x_ref": "mm",
    "y_ref": "mm",
    "x": "mm",
    "y": "mm",
    "segment": "1",
    "contour_error": "um",
}
_FORMATS = ("%.6f", "%.9f", "%.9f", "%.9f", "%.9f", "%d", "%.6f")


@dataclass(frozen=True, kw_only=True, eq=False)
class PredictedPath:
    """A simulated path sampled at the CNC period (the rows of ``predicted.csv``).

    Parameters
    ----------
    t_s : (N,) float, s
    x_ref_mm, y_ref_mm : (N,) float, mm
        Interpolator reference.
    x_mm, y_mm : (N,) float, mm
        Simulated position.
    segment : (N,) int
        Index of the programmed element (0-based).
    contour_error_um : (N,) float, µm
        Signed contour error (+ left of the direction of travel).

    Raises
    ------
    InputError
        Arrays of different lengths, non-1-D, or non-finite values.
    """

    t_s: NDArray[np.float64]
    x_ref_mm: NDArray[np.float64]
    y_ref_mm: NDArray[np.float64]
    x_mm: NDArray[np.float64]
    y_mm: NDArray[np.float64]
    segment: NDArray[np.int64]
    contour_error_um: NDArray[np.float64]

    def __post_init__(self) -> None:
        n = None
        for name in ("t_s", "x_ref_mm", "y_ref_mm", "x_mm", "y_mm", "contour_error_um",
                     "segment"):
            raw = getattr(self, name)
            arr = np.asarray(raw, dtype=np.int64 if name == "segment" else float)
            if name == "segment" and not np.array_equal(arr, np.asarray(raw, dtype=float)):
                raise InputError("segment: expected integer element indices")
            if arr.ndim != 1:
                raise InputError(f"{name}: expected a 1-D array, got shape {arr.shape}")
            if n is None:
                n = arr.shape[0]
            elif arr.shape[0] != n:
                raise InputError(f"{name}: expected {n} values like t_s, got {arr.shape[0]}")
            if arr.dtype.kind == "f" and not np.all(np.isfinite(arr)):
                raise InputError(f"{name}: values must be finite")
            arr = arr.copy()
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def __len__(self) -> int:
        return int(self.t_s.shape[0])

    def to_array(self) -> NDArray[np.float64]:
        """The rows as an (N, 7) float array in :data:`COLUMNS` order."""
        return np.column_stack(
            [self.t_s, self.x_ref_mm, self.y_ref_mm, self.x_mm, self.y_mm,
             self.segment.astype(float), self.contour_error_um]
        )


def predicted_csv_text(path: PredictedPath) -> str:
    """The CSV document for ``path`` as a string (header + rows)."""
    buf = io.StringIO()
    write_predicted(buf, path)
    return buf.getvalue()


def write_predicted(target: str | os.PathLike | IO[str], path: PredictedPath) -> None:
    """Write ``path`` as ``predicted.csv`` to a file name or an open text stream.

    A file name is written atomically (:func:`metro.clikit.atomic_write`); commands
    call it inside ``report_folder``, which guards against overwriting.
    """
    if not isinstance(path, PredictedPath):
        raise InputError(f"write_predicted: expected a PredictedPath, got {type(path).__name__}")
    if hasattr(target, "write"):
        np.savetxt(target, path.to_array(), fmt=_FORMATS, delimiter=",",
                   header=",".join(COLUMNS), comments="")
        return
    from metro.clikit import atomic_write

    atomic_write(target, predicted_csv_text(path))


def read_predicted(source: str | os.PathLike | IO[str]) -> PredictedPath:
    """Read a ``predicted.csv`` written by :func:`write_predicted`.

    The format has one reader, :func:`metro.predicted_io.read_predicted_csv` (metro reads
    predictions without importing feeddrive); this returns its rows as a
    :class:`PredictedPath`.

    Raises
    ------
    InputError
        Missing file, wrong header, or a row that is not 7 numbers (with its line).
    """
    from metro.errors import InputError as MetroInputError
    from metro.predicted_io import read_predicted_csv

    try:
        c = read_predicted_csv(source)
    except MetroInputError as exc:
        raise InputError(str(exc)) from exc
    return PredictedPath(t_s=c.t_s, x_ref_mm=c.x_ref_mm, y_ref_mm=c.y_ref_mm, x_mm=c.x_mm,
                         y_mm=c.y_mm, segment=c.segment, contour_error_um=c.contour_error_um)
