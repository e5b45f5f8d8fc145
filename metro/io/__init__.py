"""Reading and writing point files: CSV/TXT and IGES.

Modules: ``cloud`` · ``csv`` · ``iges`` (the IGES reader) · ``iges_format`` ·
``iges_directory`` · ``iges_write`` · ``nurbs`` · ``predicted``.

API (stable; other modules and helpers call these)
--------------------------------------------------
``read_points(path, *, units=None, plane=None, curve_points=200, curve_step_mm=None) -> PointCloud``
    Dispatch on the file's content/suffix: ``.igs``/``.iges`` (or a file whose line 1 has
    ``S      1`` in columns 73-80) -> :func:`metro.io.iges.read_iges`; anything else ->
    :func:`metro.io.csv.read_csv`. ``units`` in {"mm", "inch", "um"} overrides the file's
    units; ``plane`` in {"best", "xy", "yz", "zx", "xz"} forces a projection plane for 3-D
    points (default: 2-D input kept, 3-D input on its best-fit plane, which is the coordinate
    plane itself when the points lie exactly on one). ``curve_points``/``curve_step_mm``:
    sampling density of IGES B-spline curves (entity 126).

:class:`~metro.io.cloud.PointCloud` (frozen dataclass)
    ``points`` (N, 2) mm in-plane · ``points_3d`` (N, 3) mm · ``curve_ids`` (N,) ·
    ``source`` · ``format`` ("csv" | "iges") · ``units`` (of the file) · ``units_source``
    ("file" | "option" | "default") · ``skipped`` (tuple of :class:`Problem` with ``code``,
    ``where``, ``message``) · ``plane`` (:class:`metro.points.plane.PlaneFit` or None) ·
    ``entities`` (IGES entities read) · ``n_points`` · ``bounding_box()`` · ``to_dict()``
    (keys ``source, format, units, units_source, n_points, bounding_box_mm, plane,
    entities, skipped``: the report's input block).

``write_csv(path, points, *, units="mm")`` and ``write_iges(path, points, *, kind="points")``
    (:mod:`metro.io.iges_write`): export points or a contour.

Errors: :class:`metro.errors.InputError` (one line, naming file and line or IGES section and
sequence number), :class:`metro.errors.UnitsError` for unknown units; also for a missing
file, a folder, a FIFO or a device (only regular files are read, never blocking) and a file
over the byte limit (:data:`MAX_CSV_BYTES` for CSV/TXT; see ``docs/guide/limits.md``).

``read_file_bytes(path, *, max_bytes, name=None, error=InputError) -> bytes``
    The bytes of a regular file, at most ``max_bytes`` (the readers of all three packages
    open their text inputs through it).

Example
-------
>>> import pathlib, tempfile
>>> from metro.io import read_points
>>> f = pathlib.Path(tempfile.mkdtemp()) / "p.txt"
>>> _ = f.write_text("# units: mm\\n0 0\\n1 0\\n1 1\\n")
>>> cloud = read_points(f)
>>> cloud.n_points, cloud.format
(3, 'csv')
"""

from __future__ import annotations

import os
import stat
from os import PathLike
from pathlib import Path

from metro.errors import InputError
from metro.io.cloud import UNITS_TO_MM, EntityRecord, PointCloud, Problem

__all__ = ["UNITS_TO_MM", "EntityRecord", "PointCloud", "Problem", "read_points",
           "csv_text", "write_csv", "write_iges", "is_iges", "read_file_bytes", "MAX_CSV_BYTES"]

#: Largest CSV/TXT point file read, in bytes (64 MiB: about two million points).
MAX_CSV_BYTES = 64 * 2**20


def _size_text(n: int) -> str:
    return f"{n // 2**20} MiB" if n >= 2**20 and n % 2**20 == 0 else f"{n} bytes"


def _kind(mode: int) -> str:
    for test, what in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return what
    return "not a file"


def read_file_bytes(path: str | PathLike, *, max_bytes: int, name: str | None = None,
                    error: type[Exception] = InputError) -> bytes:
    """The bytes of the regular file ``path``, refusing anything else without blocking.

    The file is opened without blocking (a FIFO does not wait for a writer), then refused
    unless it is a regular file (a folder, a FIFO, ``/dev/zero``); a file larger than
    ``max_bytes`` is refused before it is read (and one that grows past it while read).

    Parameters
    ----------
    path : path-like
    max_bytes : int
        The limit.
    name : str, optional
        How messages name the file (default: ``path`` as given).
    error : exception class
        Raised with a one-line message naming the file (the caller's package's
        ``InputError``; exit 3).
    """
    text = os.fspath(path)
    name = text if name is None else name
    if text == "":
        raise error("no file name given (an empty path)")
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) \
        | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(text, flags)
    except FileNotFoundError:
        raise error(f"{name}: cannot read (no such file)") from None
    except OSError as exc:
        if os.path.isdir(text):
            raise error(f"{name}: not a regular file (a folder)") from None
        raise error(f"{name}: cannot read ({exc.strerror or exc})") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise error(f"{name}: not a regular file ({_kind(st.st_mode)}); expected a file")
    except BaseException:
        os.close(fd)
        raise
    with os.fdopen(fd, "rb") as fh:
        if st.st_size > max_bytes:
            raise error(f"{name}: {st.st_size} bytes, more than the limit of "
                        f"{_size_text(max_bytes)}; not read")
        try:
            # read what the file holds (a read of n bytes allocates n at once), and then, if
            # it grew meanwhile, on up to the limit
            want = min(max_bytes, st.st_size) + 1
            data = fh.read(want)
            if len(data) == want and want <= max_bytes:
                data += fh.read(max_bytes + 1 - want)
        except OSError as exc:
            raise error(f"{name}: cannot read ({exc.strerror or exc})") from None
    if len(data) > max_bytes:
        raise error(f"{name}: more than the limit of {_size_text(max_bytes)} (it grew while "
                    "read); not read")
    return data


def is_iges(path: str | PathLike) -> bool:
    """True if ``path`` looks like an IGES file (suffix, or the S-section mark on line 1)."""
    path = Path(path)
    if path.suffix.lower() in (".igs", ".iges"):
        return True
    try:
        if not path.is_file():
            return False  # the reader refuses it (never open a FIFO here: it would block)
        with open(path, "rb") as fh:
            first = fh.readline(200).rstrip(b"\r\n")
    except OSError:
        return False
    return len(first) >= 73 and first[72:73] == b"S" and first[73:].strip() == b"1"


def read_points(path: str | PathLike, *, units: str | None = None, plane: str | None = None,
                curve_points: int = 200, curve_step_mm: float | None = None) -> PointCloud:
    """Read a point file (CSV/TXT or IGES) into a :class:`PointCloud` in mm.

    See the module docstring for the parameters. Raises InputError for unreadable files,
    and for what is not a regular file (also an IGES name: checked here, before its reader).
    """
    if os.fspath(path) == "":
        raise InputError("no file name given (an empty path)")
    if is_iges(path):
        p = Path(path)
        try:
            mode = p.stat().st_mode
        except FileNotFoundError:
            raise InputError(f"{p.name}: no such file") from None
        except OSError as exc:
            raise InputError(f"{p.name}: cannot read ({exc.strerror or exc})") from None
        if not stat.S_ISREG(mode):
            raise InputError(f"{p.name}: not a regular file ({_kind(mode)}); expected a file")
        from metro.io.iges import read_iges

        return read_iges(path, units=units, plane=plane, curve_points=curve_points,
                         curve_step_mm=curve_step_mm)
    from metro.io.csv import read_csv

    return read_csv(path, units=units, plane=plane)


def csv_text(points, *, units: str = "mm", header: bool = True) -> str:
    """The CSV text :func:`write_csv` writes: points (N, 2) or (N, 3) in mm, comma separated,
    ``x,y[,z]`` header, ``# units`` line."""
    import numpy as np

    from metro.io.cloud import check_units

    units = check_units(units)
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] not in (2, 3):
        from metro.errors import InputError

        raise InputError(f"write_csv: expected points of shape (N, 2) or (N, 3), got {p.shape}")
    p = p / UNITS_TO_MM[units]
    lines = [f"# units: {units}"]
    if header:
        lines.append(",".join("xyz"[: p.shape[1]]))
    lines.extend(",".join(f"{v:.9g}" for v in row) for row in p)
    return "\n".join(lines) + "\n"


def write_csv(path: str | PathLike, points, *, units: str = "mm", header: bool = True) -> Path:
    """Write points (N, 2) or (N, 3) in mm as CSV (:func:`csv_text`), atomically."""
    from metro.atomic import atomic_write

    return atomic_write(path, csv_text(points, units=units, header=header))


def write_iges(path: str | PathLike, points, *, kind: str = "points", units: str = "mm",
               **kwargs) -> Path:
    """Write points as IGES; see :func:`metro.io.iges_write.write_iges`."""
    from metro.io.iges_write import write_iges as _write

    return _write(path, points, kind=kind, units=units, **kwargs)
