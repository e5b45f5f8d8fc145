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
sequence number), :class:`metro.errors.UnitsError` for unknown units.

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

from os import PathLike
from pathlib import Path

from metro.io.cloud import UNITS_TO_MM, EntityRecord, PointCloud, Problem

__all__ = ["UNITS_TO_MM", "EntityRecord", "PointCloud", "Problem", "read_points",
           "write_csv", "write_iges", "is_iges"]


def is_iges(path: str | PathLike) -> bool:
    """True if ``path`` looks like an IGES file (suffix, or the S-section mark on line 1)."""
    path = Path(path)
    if path.suffix.lower() in (".igs", ".iges"):
        return True
    try:
        with open(path, "rb") as fh:
            first = fh.readline(200).rstrip(b"\r\n")
    except OSError:
        return False
    return len(first) >= 73 and first[72:73] == b"S" and first[73:].strip() == b"1"


def read_points(path: str | PathLike, *, units: str | None = None, plane: str | None = None,
                curve_points: int = 200, curve_step_mm: float | None = None) -> PointCloud:
    """Read a point file (CSV/TXT or IGES) into a :class:`PointCloud` in mm.

    See the module docstring for the parameters. Raises InputError for unreadable files.
    """
    if is_iges(path):
        from metro.io.iges import read_iges

        return read_iges(path, units=units, plane=plane, curve_points=curve_points,
                         curve_step_mm=curve_step_mm)
    from metro.io.csv import read_csv

    return read_csv(path, units=units, plane=plane)


def write_csv(path: str | PathLike, points, *, units: str = "mm", header: bool = True) -> Path:
    """Write points (N, 2) or (N, 3) in mm as CSV (comma, ``x,y[,z]`` header, ``# units``)."""
    import numpy as np

    from metro.atomic import atomic_write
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
    return atomic_write(path, "\n".join(lines) + "\n")


def write_iges(path: str | PathLike, points, *, kind: str = "points", units: str = "mm",
               **kwargs) -> Path:
    """Write points as IGES; see :func:`metro.io.iges_write.write_iges`."""
    from metro.io.iges_write import write_iges as _write

    return _write(path, points, kind=kind, units=units, **kwargs)
