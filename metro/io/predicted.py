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
A thinned file (``feeddrive simulate program --sample-every K``, :func:`thinned_rows`)
holds every K-th sample plus the first and last of each element and of each stretch of
the cut; the reader takes it as it is (the rows need not be evenly spaced in time).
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

import functools
import io
import os
from dataclasses import dataclass
from typing import IO, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

__all__ = ["COLUMNS", "PredictedContour", "predicted_csv_text", "read_predicted_csv",
           "thinned_rows", "write_predicted_csv"]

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


def thinned_rows(segment: ArrayLike, cut: ArrayLike | None, every: int) -> NDArray[np.intp]:
    """Rows kept when a ``predicted.csv`` keeps every ``every``-th sample.

    Every ``every``-th row from the first, plus the first and the last row of each run of
    equal ``(segment, cut)`` and the last row: every element and every start and end of
    the cut stays in the file (``metro compare`` finds the features by their segment).

    Raises
    ------
    InputError
        ``every`` not an integer >= 1.
    """
    if isinstance(every, bool) or int(every) != every or every < 1:
        raise InputError(f"every: expected an integer >= 1, got {every!r}")
    seg = np.asarray(segment)
    n = seg.shape[0]
    keep = np.zeros(n, dtype=bool)
    keep[::int(every)] = True
    if n:
        change = seg[1:] != seg[:-1]
        if cut is not None:
            c = np.asarray(cut)
            change |= c[1:] != c[:-1]
        keep[1:] |= change     # the first row of a run
        keep[:-1] |= change    # the last row of the run before
        keep[-1] = True
    return np.flatnonzero(keep)


#: rows formatted at a time by the writer (bounded memory: a few MB of text per chunk)
CHUNK_ROWS = 1 << 16


_DECIMALS = (6, 9, 9, 9, 9, 0, 6, 0)   # = _FORMATS: %.6f, %.9f, ..., %d


@functools.cache
def _digits4() -> NDArray[np.uint32]:
    """"0000" .. "9999": the four ASCII codes of each as one 32-bit word (memory order)."""
    text = "".join(f"{i:04d}" for i in range(10000)).encode("ascii")
    return np.frombuffer(text, dtype=np.uint32)


def _fixed_columns(x: NDArray[np.float64], decimals: int) -> tuple[NDArray[np.uint8],
                                                                      NDArray[np.bool_]]:
    """``"%.{decimals}f" % v`` for each value as a (N, W) block of ASCII codes, 0 where
    padding; and the rows to format with Python instead (the exact decimal value of
    ``v`` within rounding of a tie, or too large for 64-bit integers)."""
    scaled = np.abs(x) * 10.0 ** decimals
    q = np.rint(scaled)
    frac = scaled - np.floor(scaled)
    # |x * 10^d - exact| <= half an ulp < 2^-52 scaled: a tie is possible within 4e-16 x
    slow = (np.abs(frac - 0.5) <= 4e-16 * scaled) | (scaled >= 2.0 ** 52)
    q = np.where(slow, 0.0, q)  # whole numbers below 2^52: exact in floats
    groups = max(1, -(-max(len(str(int(q.max()))) if q.size else 1, decimals + 1) // 4))
    words = np.empty((x.shape[0], groups), dtype=np.uint32)
    table = _digits4()
    n_int = 4 * groups - decimals
    # the integer part's digit count, for the leading zeros: from q / 10^d, whose floor is
    # exact here (the quotient's fraction stays more than an ulp away from the next integer)
    whole_part = np.floor(q / 10.0 ** decimals)
    n_digits = np.ones(q.shape, dtype=np.intp)
    for k in range(1, n_int):
        n_digits += whole_part >= 10.0 ** k
    for g in range(groups - 1, -1, -1):
        # divmod by 10^4 in floats, exact for q < 2^52 (floor(q / 10^4) is never rounded up)
        hi = np.floor(q / 10000.0)
        words[:, g] = table[(q - hi * 10000.0).astype(np.intp)]
        q = hi
    out = words.view(np.uint8)
    whole = out[:, :n_int]
    whole *= np.arange(n_int)[None, :] >= (n_int - n_digits)[:, None]
    sign = np.where(np.signbit(x), 45, 0).astype(np.uint8)[:, None]   # "-", also -0.000
    parts = [sign, whole] + ([np.full((x.shape[0], 1), 46, np.uint8), out[:, n_int:]]
                             if decimals else [])
    return np.concatenate(parts, axis=1), slow


def _format_block(cols: list[NDArray[Any]], line: str) -> str:
    """The rows of one chunk as text, byte for byte ``np.savetxt``'s (fmt ``_FORMATS``)."""
    n = cols[0].shape[0]
    blocks, slow = [], np.zeros(n, dtype=bool)
    sep = np.full((n, 1), 44, dtype=np.uint8)
    for j, (c, d) in enumerate(zip(cols, _DECIMALS, strict=True)):
        b, s = _fixed_columns(np.asarray(c, dtype=float), d)
        blocks += [b, sep if j < len(cols) - 1 else np.full((n, 1), 10, np.uint8)]
        slow |= s
    mat = np.concatenate(blocks, axis=1)
    pieces, start = [], 0
    for k in [*np.flatnonzero(slow).tolist(), n]:
        part = mat[start:k]
        pieces.append(part.tobytes().translate(None, b"\0").decode("ascii"))
        if k < n:
            pieces.append(line % tuple(float(c[k]) for c in cols))
        start = k + 1
    return "".join(pieces)


def _write_rows(fh: IO[str], path: PredictedContour, rows: NDArray[np.intp] | None) -> None:
    if path.cut is None:
        path.to_array()  # raises the "cut unknown" error
    fh.write(",".join(COLUMNS) + "\n")
    cols = (path.t_s, path.x_ref_mm, path.y_ref_mm, path.x_mm, path.y_mm, path.segment,
            path.contour_error_um, path.cut)
    n = len(path) if rows is None else rows.size
    line = ",".join(_FORMATS) + "\n"
    for lo in range(0, n, CHUNK_ROWS):
        sel = slice(lo, min(lo + CHUNK_ROWS, n)) if rows is None else rows[lo:lo + CHUNK_ROWS]
        # vectorised fixed-point formatting: the text of np.savetxt, several times faster
        fh.write(_format_block([c[sel] for c in cols], line))


def write_predicted_csv(target: str | os.PathLike | IO[str], path: PredictedContour, *,
                        every: int = 1) -> None:
    """Write ``path`` as ``predicted.csv`` to a file name or an open text stream.

    Written in chunks of :data:`CHUNK_ROWS` rows (never one string of the whole file). A
    file name is written atomically: to a temporary file in the same folder, renamed at
    the end (nothing is left on an error); commands call it inside ``report_folder``,
    which guards against overwriting. ``every``: keep every ``every``-th sample only
    (:func:`thinned_rows`; 1, the default: every sample).
    """
    if not isinstance(path, PredictedContour):
        raise InputError(f"write_predicted_csv: expected a PredictedContour, got "
                         f"{type(path).__name__}")
    rows = None if every == 1 else thinned_rows(path.segment, path.cut, every)
    if hasattr(target, "write"):
        _write_rows(target, path, rows)
        return
    from metro.atomic import atomic_stream

    with atomic_stream(target) as fh:
        _write_rows(fh, path, rows)


#: Largest ``predicted.csv`` read, in bytes (512 MiB, as a G-code program).
MAX_PREDICTED_BYTES = 512 * 2**20
#: Most elements the segment index may advance by from one sample to the next (elements
#: shorter than a sample step are skipped; 10 000 of them in one step is a damaged file).
MAX_SEGMENT_STEP = 10_000


def _check_order(name: str, lineno: int, prev: list[float], values: list[float]) -> None:
    """Refuse time going backwards and a segment index that goes back or leaps."""
    if values[0] < prev[0]:
        raise InputError(f"{name} line {lineno}: t goes back from {prev[0]:g} s to "
                         f"{values[0]:g} s; expected time in order (a damaged file?)")
    step = values[5] - prev[5]
    if step < 0:
        raise InputError(f"{name} line {lineno}: segment goes back from {prev[5]:.0f} to "
                         f"{values[5]:.0f}; expected the elements in order (a damaged file?)")
    if step > MAX_SEGMENT_STEP:
        raise InputError(f"{name} line {lineno}: segment leaps from {prev[5]:.0f} to "
                         f"{values[5]:.0f}; expected at most {MAX_SEGMENT_STEP} elements per "
                         "sample (a damaged file?)")


def read_predicted_csv(source: str | os.PathLike | IO[str], *,
                       ordered: bool = False) -> PredictedContour:
    """Read a ``predicted.csv`` (see the module docstring for the format).

    Parameters
    ----------
    source : path or text stream
    ordered : bool
        Also refuse, with the line, time going backwards and a segment index that goes
        back or leaps by more than :data:`MAX_SEGMENT_STEP` (what a simulated run never
        has; ``metro compare`` reads with ``ordered=True``). Off by default: the format
        itself allows rows in any order.

    Returns
    -------
    PredictedContour

    Raises
    ------
    InputError
        Unreadable file, wrong header (line 1), a row that is not eight numbers (seven
        in a first-version file), a non-integer segment, a cut that is not 0/1 or a
        non-finite value, with ``ordered`` time going backwards or a segment index that
        goes back or leaps by more than :data:`MAX_SEGMENT_STEP`, a last row without its
        line break (a truncated file) (each naming the file and line), or no rows at all.
        Only a regular file of at most :data:`MAX_PREDICTED_BYTES` is read.
    """
    if hasattr(source, "read"):
        name = "predicted.csv"
        text = source.read()
    else:
        from metro.io import read_file_bytes

        name = str(source)
        raw = read_file_bytes(source, max_bytes=MAX_PREDICTED_BYTES, name=name)
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InputError(f"{name}: cannot read (not UTF-8 text: {exc.reason} at byte "
                             f"{exc.start})") from None
    # lines end with \n (\r\n) only: a U+2028 or a form feed inside a row does not split it
    lines = [line[:-1] if line.endswith("\r") else line for line in text.split("\n")]
    if len(lines) > 1 and lines[-1] == "":
        lines.pop()
    elif len(lines) > 1 and lines[-1].strip():
        raise InputError(f"{name} line {len(lines)}: the last row does not end with a line "
                         f"break: the file is truncated (got {lines[-1][:80]!r})")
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
        if ordered and rows:
            _check_order(name, i, rows[-1], values)
        elif ordered and values[5] > MAX_SEGMENT_STEP:
            raise InputError(f"{name} line {i}: segment {values[5]:.0f} at the first sample: "
                             f"expected at most {MAX_SEGMENT_STEP} (a damaged file?)")
        rows.append(values)
    if not rows:
        raise InputError(f"{name}: no samples after the header")
    data = np.asarray(rows, dtype=float)
    return PredictedContour(t_s=data[:, 0], x_ref_mm=data[:, 1], y_ref_mm=data[:, 2],
                            x_mm=data[:, 3], y_mm=data[:, 4],
                            segment=data[:, 5].astype(np.int64), contour_error_um=data[:, 6],
                            cut=data[:, 7] > 0.5 if ncol == len(COLUMNS) else None,
                            source=name)
