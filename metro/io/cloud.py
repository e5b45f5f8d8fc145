"""The result of reading a point file: :class:`PointCloud` and :class:`Problem`.

Units: every coordinate in a :class:`PointCloud` is in mm, whatever the file used;
``units`` records what the file's numbers were in and ``units_source`` where that came
from (``"file"``: a header, comment or IGES global section said so; ``"option"``: the
caller's ``units=``; ``"default"``: nothing said, mm assumed).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError, UnitsError

#: Length units a point file may use, with their size in mm (the one conversion table).
UNITS_TO_MM: dict[str, float] = {"mm": 1.0, "inch": 25.4, "um": 1e-3}

#: Spellings accepted for the units above (case-insensitive), e.g. in CSV headers.
UNIT_ALIASES: dict[str, str] = {
    "mm": "mm", "millimeter": "mm", "millimetre": "mm", "millimeters": "mm",
    "inch": "inch", "in": "inch", "inches": "inch", '"': "inch",
    "um": "um", "µm": "um", "μm": "um", "micron": "um", "microns": "um", "micrometer": "um",
}


def check_units(units: str | None, *, what: str = "units") -> str | None:
    """Return the canonical name of ``units`` (None passes), or raise listing the valid ones."""
    if units is None:
        return None
    key = str(units).strip().lower()
    if key in UNIT_ALIASES:
        return UNIT_ALIASES[key]
    raise UnitsError(f"{what}: unknown unit {units!r}; expected one of {', '.join(UNITS_TO_MM)}")


@dataclass(frozen=True, kw_only=True)
class Problem:
    """One thing a tolerant reader skipped or noticed.

    Attributes
    ----------
    code : str
        Short kebab-case code: ``bad-line``, ``extra-columns``, ``skipped-entity``,
        ``annotation-entity``, ``empty-entity``, ``units-override``, ...
    where : str
        Location in the file: ``"line 17"`` (CSV) or ``"D 5"`` (IGES directory entry
        with sequence number 5).
    message : str
        What was wrong, in one line.
    """

    code: str
    where: str
    message: str

    def to_dict(self) -> dict[str, str]:
        """JSON-safe dict with keys ``code``, ``where``, ``message``."""
        return {"code": self.code, "where": self.where, "message": self.message}

    def __str__(self) -> str:
        return f"{self.where}: {self.message}"


@dataclass(frozen=True, kw_only=True)
class EntityRecord:
    """One IGES entity that contributed points (``d_sequence`` is its D-section number)."""

    entity_type: int
    form: int
    d_sequence: int
    n_points: int
    name: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"entity_type": self.entity_type, "form": self.form,
                "d_sequence": self.d_sequence, "n_points": self.n_points, "name": self.name}


@dataclass(frozen=True, kw_only=True, eq=False)
class PointCloud:
    """Points read from a file, in mm, with what was skipped and how they were projected.

    Attributes
    ----------
    points : ndarray, shape (N, 2)
        In-plane coordinates in mm (x right, y up). For 3-D input: the coordinates in the
        plane described by ``plane``.
    points_3d : ndarray, shape (N, 3)
        The points as read (converted to mm, IGES transformation matrices applied); z = 0
        for 2-D input.
    curve_ids : ndarray of int, shape (N,)
        Which curve or entity each point came from (0 for all points of a CSV file).
    source : str
        File name the points came from.
    format : {"csv", "iges"}
    units : str
        Units of the file's numbers (``mm``, ``inch``, ``um``); ``points`` are in mm.
    units_source : {"file", "option", "default"}
    skipped : tuple of Problem
        Lines or entities skipped and why, and notes (units overridden, ...).
    plane : metro.points.plane.PlaneFit or None
        The plane the 3-D points were projected on (None for 2-D input).
    entities : tuple of EntityRecord
        IGES entities that contributed points (empty for CSV).
    """

    points: NDArray[np.float64]
    points_3d: NDArray[np.float64]
    curve_ids: NDArray[np.int64]
    source: str
    format: str
    units: str
    units_source: str
    skipped: tuple[Problem, ...] = ()
    plane: Any = None
    entities: tuple[EntityRecord, ...] = ()
    header: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=float)
        p3 = np.asarray(self.points_3d, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2:
            raise InputError(f"{self.source}: points must have shape (N, 2), got {pts.shape}")
        if p3.shape != (pts.shape[0], 3):
            raise InputError(f"{self.source}: points_3d must have shape (N, 3), got {p3.shape}")
        if self.format not in ("csv", "iges"):
            raise InputError(f"format must be one of csv, iges, got {self.format!r}")
        if self.units_source not in ("file", "option", "default"):
            raise InputError("units_source must be one of file, option, default, "
                             f"got {self.units_source!r}")
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "points_3d", p3)
        object.__setattr__(self, "curve_ids", np.asarray(self.curve_ids, dtype=np.int64))

    @property
    def n_points(self) -> int:
        """Number of points."""
        return int(self.points.shape[0])

    def bounding_box(self) -> dict[str, list[float]]:
        """Axis-aligned bounding box of ``points_3d`` in mm: ``{"min": [x,y,z], "max": [...]}``."""
        if self.n_points == 0:
            return {"min": [float("nan")] * 3, "max": [float("nan")] * 3}
        return {"min": self.points_3d.min(axis=0).tolist(),
                "max": self.points_3d.max(axis=0).tolist()}

    def entity_summary(self) -> list[dict[str, Any]]:
        """IGES entities read, grouped by type and form: ``entity_type``, ``form``, ``name``,
        ``count`` (entities), ``n_points``, ``first_d_sequence``."""
        groups: dict[tuple[int, int], dict[str, Any]] = {}
        for e in self.entities:
            g = groups.setdefault((e.entity_type, e.form), {
                "entity_type": e.entity_type, "form": e.form, "name": e.name, "count": 0,
                "n_points": 0, "first_d_sequence": e.d_sequence})
            g["count"] += 1
            g["n_points"] += e.n_points
        return list(groups.values())

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (no point arrays): the ``input`` block of metro's reports.

        Keys: ``source``, ``format``, ``units``, ``units_source``, ``n_points``,
        ``bounding_box_mm``, ``plane``, ``entities`` (grouped, see :meth:`entity_summary`),
        ``skipped``.
        """
        return {
            "source": self.source,
            "format": self.format,
            "units": self.units,
            "units_source": self.units_source,
            "n_points": self.n_points,
            "bounding_box_mm": self.bounding_box(),
            "plane": None if self.plane is None else self.plane.to_dict(),
            "entities": self.entity_summary(),
            "skipped": [p.to_dict() for p in self.skipped],
        }


def build_cloud(points_3d: ArrayLike, *, curve_ids: ArrayLike | None, source: str, format: str,
                units: str, units_source: str, problems: list[Problem] | tuple[Problem, ...],
                plane: str | None, has_z: bool, entities: tuple[EntityRecord, ...] = (),
                header: tuple[str, ...] = ()) -> PointCloud:
    """Assemble a :class:`PointCloud` from 3-D points in mm, projecting them on ``plane``.

    ``plane=None`` keeps 2-D input (``has_z`` False) as it is and gives 3-D input its best-fit plane
    (a coordinate plane when the points lie exactly on one); a name (``best``, ``xy``,
    ``yz``, ``zx``, ``xz``) forces that plane.
    """
    from metro.points.plane import PLANES, fit_plane, named_plane

    p3 = np.asarray(points_3d, dtype=float).reshape(-1, 3)
    n = p3.shape[0]
    ids = np.zeros(n, dtype=np.int64) if curve_ids is None else np.asarray(curve_ids)
    if plane is not None and plane not in PLANES:
        raise InputError(f"plane: unknown plane {plane!r}; expected one of {', '.join(PLANES)}")
    fit = None
    if plane is None and (not has_z or n < 3) or n == 0:
        uv = p3[:, :2].copy()
    else:
        if n < 3 and plane == "best":
            raise InputError(f"{source}: fewer than 3 points ({n}): cannot fit a plane")
        try:
            fit = fit_plane(p3) if plane in (None, "best") else named_plane(plane, p3)
        except InputError:
            if plane is not None:
                raise
            fit = named_plane("xy", p3)
            problems = [*problems, Problem(code="plane-degenerate", where="points",
                                           message="points collinear or coincident: "
                                                   "projected on the xy plane")]
        uv = fit.to_2d(p3)
    return PointCloud(points=uv, points_3d=p3, curve_ids=ids, source=source, format=format,
                      units=units, units_source=units_source, skipped=tuple(problems),
                      plane=fit, entities=tuple(entities), header=tuple(header))
