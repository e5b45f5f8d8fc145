"""Programmed-path geometry: straight lines, and paths of lines and arcs in the XY plane.

The elements a part program is made of, shared by the G-code reader
(:mod:`feeddrive.cnc.gcode`), the interpolators (:mod:`feeddrive.cnc.interpolate`) and the
contour-error computation (:mod:`feeddrive.contour.error`). Lines (:class:`Line`) and paths
(:class:`Path`) are here, arcs in :mod:`feeddrive.cnc.arc`, the point helpers in
:mod:`feeddrive.cnc.points`.

Conventions
-----------
* Coordinates in **mm**, x right, y up (the machine's XY plane, G17). Points are
  stored as tuples ``(x, y)`` of floats so elements are hashable and immutable.
* Angles in **radians**, measured counter-clockwise from +x about the arc's centre.
* ``direction`` is ``"ccw"`` (G3, counter-clockwise, positive sweep) or ``"cw"``
  (G2, clockwise, negative sweep).
* An arc whose end angle equals its start angle (modulo 2 pi, to 1e-12 rad) is a
  **full circle** in its direction (as G2/G3 with I/J and end point = start point).
* Arc length parameter ``s`` runs from 0 at the start to ``length_mm`` at the end.
* ``source_line`` (optional) is the 1-based line of the program the element came
  from, for messages and per-feature tables; geometry ignores it.

A path is a plain sequence of elements (``list[Line | Arc]``) or a :class:`Path`
(a tuple of them with whole-path helpers). Consecutive elements need not join
(a program's rapid moves may be left out); :meth:`Path.gaps_mm` reports the jumps.

Examples
--------
>>> from feeddrive.cnc.arc import Arc
>>> from feeddrive.cnc.path import Line, Path
>>> line = Line(start_mm=(0.0, 0.0), end_mm=(10.0, 0.0))
>>> arc = Arc.from_centre(start_mm=(10.0, 0.0), end_mm=(20.0, 0.0),
...                       centre_mm=(15.0, 0.0), direction="cw")
>>> round(arc.length_mm, 6), arc.sweep_rad < 0
(15.707963, True)
>>> p = Path(elements=(line, arc))
>>> p.point_at([5.0, 10.0 + arc.length_mm / 2]).round(9).tolist()
[[5.0, 0.0], [15.0, 5.0]]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.cnc.arc import Arc  # re-exported for feeddrive.cnc.gcode
from feeddrive.cnc.points import _point, _rotate, slot_setters
from feeddrive.errors import InputError


@dataclass(frozen=True, kw_only=True, slots=True)
class Line:
    """A straight segment from ``start_mm`` to ``end_mm`` (G0/G1).

    Parameters
    ----------
    start_mm, end_mm : (x, y) in mm
        End points; they must differ (a zero-length move is a no-op the reader drops).
    source_line : int, optional
        Program line the element came from.

    Raises
    ------
    InputError
        Non-finite coordinates or a zero-length segment.
    """

    start_mm: tuple[float, float]
    end_mm: tuple[float, float]
    source_line: int | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "start_mm", _point(self.start_mm, "start_mm"))
        object.__setattr__(self, "end_mm", _point(self.end_mm, "end_mm"))
        if self.start_mm == self.end_mm:
            raise InputError(f"Line: zero-length segment at {self.start_mm}")

    kind = "line"

    @classmethod
    def trusted(cls, start_mm: tuple[float, float], end_mm: tuple[float, float],
                source_line: int | None) -> Line:
        """The line between two distinct points that are tuples of finite floats already
        (the reader's hot path: no checks, see :func:`~feeddrive.cnc.points.slot_setters`)."""
        line = object.__new__(cls)
        set_start, set_end, set_line = _LINE_SLOTS
        set_start(line, start_mm)
        set_end(line, end_mm)
        set_line(line, source_line)
        return line

    @property
    def length_mm(self) -> float:
        """Segment length [mm]."""
        return math.hypot(self.end_mm[0] - self.start_mm[0], self.end_mm[1] - self.start_mm[1])

    @property
    def direction_vector(self) -> NDArray[np.float64]:
        """Unit vector from start to end, shape (2,)."""
        d = np.subtract(self.end_mm, self.start_mm)
        return d / np.hypot(d[0], d[1])

    def point_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Points at arc-length ``s`` [mm] from the start, shape ``s.shape + (2,)``.

        ``s`` outside ``[0, length_mm]`` extrapolates along the line.
        """
        s = np.asarray(s, dtype=float)
        return np.asarray(self.start_mm) + s[..., None] * self.direction_vector

    def tangent_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Unit tangent (direction of travel) at ``s``, shape ``s.shape + (2,)``."""
        s = np.asarray(s, dtype=float)
        return np.broadcast_to(self.direction_vector, s.shape + (2,)).copy()

    def reversed(self) -> Line:
        """The same segment travelled from end to start."""
        return replace(self, start_mm=self.end_mm, end_mm=self.start_mm)

    def translated(self, dx_mm: float, dy_mm: float) -> Line:
        """The segment moved by (dx, dy) mm."""
        return replace(
            self,
            start_mm=(self.start_mm[0] + dx_mm, self.start_mm[1] + dy_mm),
            end_mm=(self.end_mm[0] + dx_mm, self.end_mm[1] + dy_mm),
        )

    def rotated(self, angle_rad: float, origin_mm: ArrayLike = (0.0, 0.0)) -> Line:
        """The segment rotated by ``angle_rad`` (counter-clockwise) about ``origin_mm``."""
        return replace(
            self,
            start_mm=_rotate(self.start_mm, angle_rad, origin_mm),
            end_mm=_rotate(self.end_mm, angle_rad, origin_mm),
        )

    def to_dict(self) -> dict:
        """JSON-safe description."""
        return {
            "kind": "line",
            "start_mm": list(self.start_mm),
            "end_mm": list(self.end_mm),
            "length_mm": self.length_mm,
            "source_line": self.source_line,
        }


Element = Union[Line, Arc]  # noqa: UP007 - a runtime alias usable in isinstance()


_LINE_SLOTS = slot_setters(Line, ("start_mm", "end_mm", "source_line"))


@dataclass(frozen=True, kw_only=True)
class Path:
    """An ordered sequence of :class:`Line` and :class:`Arc` elements.

    Parameters
    ----------
    elements : sequence of Line or Arc
        At least one element.

    Raises
    ------
    InputError
        No elements or an element of another type.
    """

    elements: tuple[Element, ...]

    def __post_init__(self) -> None:
        els = tuple(self.elements)
        if not els:
            raise InputError("Path: needs at least one element")
        for i, e in enumerate(els):
            if not isinstance(e, (Line, Arc)):
                raise InputError(
                    f"Path: element {i} is {type(e).__name__}, expected Line or Arc"
                )
        object.__setattr__(self, "elements", els)

    def __len__(self) -> int:
        return len(self.elements)

    def __iter__(self):
        return iter(self.elements)

    def __getitem__(self, i: int) -> Element:
        return self.elements[i]

    @property
    def lengths_mm(self) -> NDArray[np.float64]:
        """Length of each element [mm], shape (n,)."""
        return np.array([e.length_mm for e in self.elements])

    @property
    def length_mm(self) -> float:
        """Total length [mm]."""
        return float(self.lengths_mm.sum())

    @property
    def breaks_mm(self) -> NDArray[np.float64]:
        """Cumulative arc length at each element start and at the end, shape (n + 1,)."""
        return np.concatenate([[0.0], np.cumsum(self.lengths_mm)])

    def gaps_mm(self) -> NDArray[np.float64]:
        """Distance from each element's end to the next one's start [mm], shape (n - 1,)."""
        return np.array(
            [
                math.hypot(a.end_mm[0] - b.start_mm[0], a.end_mm[1] - b.start_mm[1])
                for a, b in zip(self.elements[:-1], self.elements[1:], strict=True)
            ]
        )

    def locate(self, s: ArrayLike) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
        """Element index and local arc length for path arc length ``s`` [mm].

        ``s`` is clipped to ``[0, length_mm]``.
        """
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length_mm)
        breaks = self.breaks_mm
        idx = np.clip(np.searchsorted(breaks, s, side="right") - 1, 0, len(self.elements) - 1)
        return idx, s - breaks[idx]

    def _per_element(self, s: ArrayLike, what: str) -> NDArray[np.float64]:
        """Each element's ``what`` (``point_at`` or ``tangent_at``) at its share of ``s``."""
        s = np.asarray(s, dtype=float)
        idx, local = self.locate(s)
        out = np.empty(s.shape + (2,))
        for i, e in enumerate(self.elements):
            m = idx == i
            if np.any(m):
                out[m] = getattr(e, what)(local[m])
        return out

    def point_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Points at path arc length ``s`` [mm], shape ``s.shape + (2,)``."""
        return self._per_element(s, "point_at")

    def tangent_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Unit tangents at path arc length ``s``, shape ``s.shape + (2,)``."""
        return self._per_element(s, "tangent_at")

    def to_dict(self) -> dict:
        """JSON-safe description."""
        return {
            "n_elements": len(self.elements),
            "length_mm": self.length_mm,
            "elements": [e.to_dict() for e in self.elements],
        }


def as_elements(path: Path | Sequence[Element] | Element) -> tuple[Element, ...]:
    """Normalise a :class:`Path`, a sequence of elements or one element to a tuple.

    Raises
    ------
    InputError
        Empty, or an item that is not a Line or Arc.
    """
    if isinstance(path, (Line, Arc)):
        return (path,)
    if isinstance(path, Path):
        return path.elements
    return Path(elements=tuple(path)).elements


def circle(
    *, centre_mm: ArrayLike = (0.0, 0.0), radius_mm: float, start_angle_rad: float = 0.0,
    direction: str = "ccw",
) -> Arc:
    """A full circle starting at ``start_angle_rad`` (the circle study's path)."""
    return Arc(
        centre_mm=_point(centre_mm, "centre_mm"),
        radius_mm=radius_mm,
        start_angle_rad=start_angle_rad,
        end_angle_rad=start_angle_rad,
        direction=direction,
    )
