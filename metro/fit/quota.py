"""Linear dimensions ("quotas") between fitted features, as the thesis's CMM measured them.

Quota 15, 16 and 19 of the thesis's test part 1 (table 5.4) are distances between a line
and a line, or a line and the centre of an arc. Functions here take fitted features
(:class:`metro.fit.line.LineFit`, circle centres as (x, y) in mm) and return a :class:`Quota`;
with ``nominal_mm`` the deviation is reported in µm.

* ``line_to_line``: two (nearly) parallel lines — the mean of the distances of each
  line's centroid from the other line; ``angle_deg`` says how parallel they are.
* ``point_to_line``: the orthogonal distance of a point from a line.
* ``center_to_center``: the distance between two circle centres.
* ``center_to_line``: the orthogonal distance of a circle centre from a line.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from metro.errors import InputError
from metro.fit.line import LineFit

KINDS = ("line-to-line", "point-to-line", "center-to-center", "center-to-line")


@dataclass(frozen=True, kw_only=True)
class Quota:
    """A measured linear dimension (mm), with its nominal and deviation when given."""

    kind: str
    value_mm: float
    nominal_mm: float | None = None
    angle_deg: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"quota kind {self.kind!r} unknown; expected one of "
                             f"{', '.join(KINDS)}")

    @property
    def deviation_um(self) -> float | None:
        """Measured minus nominal, µm (None without a nominal)."""
        return None if self.nominal_mm is None else (self.value_mm - self.nominal_mm) * 1e3

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"kind": self.kind, "value_mm": self.value_mm, "nominal_mm": self.nominal_mm,
                "deviation_um": self.deviation_um, "angle_deg": self.angle_deg}


def _point(p: ArrayLike, what: str) -> np.ndarray:
    a = np.asarray(p, dtype=float).reshape(-1)
    if a.shape != (2,) or not np.all(np.isfinite(a)):
        raise InputError(f"{what}: expected a finite point (x, y) in mm, got {p!r}")
    return a


def line_to_line(a: LineFit, b: LineFit, *, nominal_mm: float | None = None,
                 max_angle_deg: float = 5.0) -> Quota:
    """Distance between two nearly parallel lines (mean of the two centroid distances).

    Raises InputError when the lines are more than ``max_angle_deg`` from parallel.
    """
    angle = float(np.degrees(np.arccos(np.clip(abs(a.direction @ b.direction), 0, 1))))
    if angle > max_angle_deg:
        raise InputError(f"lines are {angle:.3f} degrees from parallel (limit {max_angle_deg}): "
                         "no line-to-line distance")
    d1 = abs(float((b.point_mm - a.point_mm) @ a.normal))
    d2 = abs(float((a.point_mm - b.point_mm) @ b.normal))
    return Quota(kind="line-to-line", value_mm=(d1 + d2) / 2, nominal_mm=nominal_mm,
                 angle_deg=angle)


def point_to_line(point: ArrayLike, line: LineFit, *, nominal_mm: float | None = None) -> Quota:
    """Orthogonal distance (mm, >= 0) of a point from a line."""
    p = _point(point, "point")
    return Quota(kind="point-to-line", value_mm=abs(float((p - line.point_mm) @ line.normal)),
                 nominal_mm=nominal_mm)


def center_to_center(c1: ArrayLike, c2: ArrayLike, *, nominal_mm: float | None = None) -> Quota:
    """Distance (mm) between two circle centres."""
    a, b = _point(c1, "first centre"), _point(c2, "second centre")
    return Quota(kind="center-to-center", value_mm=float(np.linalg.norm(a - b)),
                 nominal_mm=nominal_mm)


def center_to_line(center: ArrayLike, line: LineFit, *, nominal_mm: float | None = None
                   ) -> Quota:
    """Orthogonal distance (mm) of a circle centre from a line."""
    q = point_to_line(center, line, nominal_mm=nominal_mm)
    return Quota(kind="center-to-line", value_mm=q.value_mm, nominal_mm=nominal_mm)
