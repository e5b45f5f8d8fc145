"""The plan data model: what every reader (DXF, image) produces and every metric reads.

A :class:`Plan` is one nesting (carving) plan in millimetres, x right, y up:

* ``sheet`` -- a :class:`Sheet`: the full sheet (never a used strip). Its ``outline`` is a
  shapely ``Polygon`` in plan coordinates (a rectangle from ``--sheet WxH`` or the drawn
  outline); ``area_mm2`` is S.
* ``parts`` -- a tuple of :class:`Part`, ids ``1..n`` (unique). A part is one outer contour
  (``outer``: a shapely ``Polygon`` *without* interiors) plus its holes (``holes``: polygons
  without interiors, each inside ``outer``). A part lying inside another part's hole is its
  own :class:`Part` (``depth`` 3, 5, ...; a top-level part has ``depth`` 1) -- it is *not*
  subtracted from anything.
* ``ignored`` -- :class:`Ignored` items the reader left out on purpose (small blobs such as
  text, labels, arrows and specks; open loops; ignored layers; geometry outside the sheet),
  with a location, so that the report can count and show them.
* ``problems`` -- :class:`Problem` items, the tolerant reader's coded notes (a DXF fixed by
  ``ezdxf.recover``, unsupported entities, duplicate lines removed, gaps closed).
* ``scale`` -- a :class:`Scale` for image input (px/mm and where it came from), ``None`` for
  a DXF.

Areas. By default areas and lengths are the polygons'. A reader that knows them better than
the polygon it hands over passes them as ``*_measured`` fields: the DXF reader adds the exact
circular/elliptic segments between each flattened arc and its chords (so areas do not depend on
the chordal tolerance); a raster reader measures grey-level coverage or counts half of the
stroke of a line drawing. They are ``outer_area_mm2_measured``, ``hole_areas_mm2_measured``
(one value per hole, in the order of ``holes``) and ``perimeter_mm_measured`` (outer + holes)
on the :class:`Part`, and ``area_mm2_measured`` on the :class:`Sheet`. The properties
:attr:`Part.outer_area_mm2`, :attr:`Part.hole_areas_mm2`, :attr:`Part.net_area_mm2`,
:attr:`Part.perimeter_mm` and :attr:`Sheet.area_mm2` return the measured value when given,
the polygon's otherwise; metrics use only these properties. Bounding boxes, centroids,
rapid-move estimates and the free-rectangle search use the polygons.

Utilisation (thesis section 5.6)::

    g = (sum of part outer areas - sum of their holes' areas) / sheet area

Numbering: readers number parts in reading order -- by the top edge of the bounding box,
from the top of the sheet down, ties by the left edge (:func:`reading_order`), so that the
numbers on an overlay run like text.

Example
-------
>>> from shapely.geometry import box
>>> sheet = Sheet.rectangle(600.0, 400.0)
>>> ring = Part(id=1, outer=box(10, 10, 110, 110), holes=(box(40, 40, 80, 80),))
>>> inner = Part(id=2, outer=box(50, 50, 70, 70), depth=3)
>>> plan = Plan(sheet=sheet, parts=(ring, inner), source="<example>", kind="geometry")
>>> round(sum(p.net_area_mm2 for p in plan.parts) / plan.sheet.area_mm2, 6)
0.036667
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from shapely.geometry import Polygon, box

from nesting.errors import InputError

PLAN_KINDS = ("dxf", "image", "geometry")
SHEET_SOURCES = ("outline", "layer", "option", "image")
SCALE_METHODS = ("sheet", "reference", "px_per_mm", "dpi")
IGNORED_KINDS = (
    "blob",  # small raster blob: text, label, dimension arrow, speck
    "text",  # TEXT/MTEXT/DIMENSION entities
    "open_loop",  # a chain that does not close (excluded)
    "layer",  # geometry on an ignored layer
    "outside_sheet",  # closed contour not inside the sheet
    "degenerate",  # zero-area or self-intersecting contour that could not be used
    "frame",  # a frame drawn around the sheet (raster)
    "overlap",  # a contour overlapping another part (not nested, not disjoint)
)


def _check_choice(name: str, value: str, valid: tuple[str, ...]) -> None:
    if value not in valid:
        raise InputError(f"{name}: expected one of {', '.join(valid)}, got {value!r}")


def _check_polygon(name: str, poly: Any) -> None:
    if not isinstance(poly, Polygon):
        raise InputError(f"{name}: expected a shapely Polygon, got {type(poly).__name__}")
    if poly.is_empty or not poly.area > 0:
        raise InputError(f"{name}: polygon has no area")
    if len(poly.interiors):
        raise InputError(f"{name}: polygon must have no interiors (give holes separately)")


def _finite_positive(name: str, value: float | None) -> None:
    if value is not None and not (math.isfinite(value) and value >= 0):
        raise InputError(f"{name}: expected a finite number >= 0, got {value!r}")


@dataclass(frozen=True, kw_only=True)
class Problem:
    """A coded note from a tolerant reader (see ezdxf's ``recover``).

    Parameters
    ----------
    code : str
        Short machine-readable code, e.g. ``"recovered"``, ``"unsupported_entity"``,
        ``"duplicate_removed"``, ``"gap_closed"``, ``"open_loop"``.
    message : str
        One line for a human.
    where : str
        Location: ``"entity 2F (LINE) layer PARTS"``, ``"x=12.5 y=40.0"``, a file line.
    """

    code: str
    message: str
    where: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"code": self.code, "message": self.message, "where": self.where}


@dataclass(frozen=True, kw_only=True)
class Ignored:
    """Something the reader left out on purpose, with where it was.

    Parameters
    ----------
    kind : str
        One of :data:`IGNORED_KINDS`.
    x_mm, y_mm : float
        A representative point (centroid, or the first gap of an open loop) in mm.
    area_mm2 : float or None
        Area when it has one (blobs, closed contours).
    detail : str
        Free text for the report (layer name, gap coordinates, entity type).
    """

    kind: str
    x_mm: float
    y_mm: float
    area_mm2: float | None = None
    detail: str = ""

    def __post_init__(self) -> None:
        _check_choice("Ignored.kind", self.kind, IGNORED_KINDS)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"kind": self.kind, "x_mm": self.x_mm, "y_mm": self.y_mm,
                "area_mm2": self.area_mm2, "detail": self.detail}


@dataclass(frozen=True, kw_only=True)
class Scale:
    """Image scale in px/mm and its explicit source (never guessed).

    Parameters
    ----------
    px_per_mm : float
        The scale used (mean of the two axes when they were measured separately).
    method : str
        One of :data:`SCALE_METHODS`: ``"sheet"`` (detected sheet outline is W x H mm),
        ``"reference"`` (a reference distance, the thesis's E = e / c), ``"px_per_mm"``
        (given), ``"dpi"`` (metadata with the print scale).
    px_per_mm_x, px_per_mm_y : float or None
        Per-axis scales when both were measured (``--sheet``); else None.
    detail : str
        E.g. ``"sheet 600x400 mm = 870x580 px"`` or ``"reference 58 px = 40 mm"``.
    """

    px_per_mm: float
    method: str
    px_per_mm_x: float | None = None
    px_per_mm_y: float | None = None
    detail: str = ""

    def __post_init__(self) -> None:
        _check_choice("Scale.method", self.method, SCALE_METHODS)
        if not (math.isfinite(self.px_per_mm) and self.px_per_mm > 0):
            raise InputError(f"Scale.px_per_mm: expected a number > 0, got {self.px_per_mm!r}")

    @property
    def anisotropy_percent(self) -> float | None:
        """``(sx - sy) / mean * 100`` when both axes were measured, else None."""
        if self.px_per_mm_x is None or self.px_per_mm_y is None:
            return None
        mean = 0.5 * (self.px_per_mm_x + self.px_per_mm_y)
        return (self.px_per_mm_x - self.px_per_mm_y) / mean * 100.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"px_per_mm": self.px_per_mm, "method": self.method,
                "px_per_mm_x": self.px_per_mm_x, "px_per_mm_y": self.px_per_mm_y,
                "anisotropy_percent": self.anisotropy_percent, "detail": self.detail}


@dataclass(frozen=True, kw_only=True, eq=False)
class Sheet:
    """The full sheet.

    Parameters
    ----------
    outline : shapely.geometry.Polygon
        Sheet outline in plan coordinates (mm), no interiors.
    source : str
        One of :data:`SHEET_SOURCES`: ``"outline"`` (outermost closed contour of a DXF),
        ``"layer"`` (``--sheet-layer``), ``"option"`` (``--sheet WxH``), ``"image"`` (the light
        sheet region or outline found in an image).
    width_mm, height_mm : float or None
        Nominal size; default: the outline's bounding-box size.
    area_mm2_measured : float or None
        S measured by a raster reader (coverage); default: the outline's area.
    """

    outline: Polygon
    source: str
    width_mm: float | None = None
    height_mm: float | None = None
    area_mm2_measured: float | None = None

    def __post_init__(self) -> None:
        _check_polygon("Sheet.outline", self.outline)
        _check_choice("Sheet.source", self.source, SHEET_SOURCES)
        minx, miny, maxx, maxy = self.outline.bounds
        if self.width_mm is None:
            object.__setattr__(self, "width_mm", float(maxx - minx))
        if self.height_mm is None:
            object.__setattr__(self, "height_mm", float(maxy - miny))
        _finite_positive("Sheet.area_mm2_measured", self.area_mm2_measured)

    @classmethod
    def rectangle(cls, width_mm: float, height_mm: float, *,
                  origin: tuple[float, float] = (0.0, 0.0), source: str = "option") -> Sheet:
        """A ``width_mm`` x ``height_mm`` rectangle with its lower-left corner at ``origin``."""
        if not (width_mm > 0 and height_mm > 0):
            raise InputError(f"sheet: expected width and height > 0 mm, got {width_mm}x{height_mm}")
        x0, y0 = origin
        return cls(outline=box(x0, y0, x0 + width_mm, y0 + height_mm), source=source,
                   width_mm=float(width_mm), height_mm=float(height_mm))

    @property
    def area_mm2(self) -> float:
        """S: measured area when given, else the outline's area."""
        if self.area_mm2_measured is not None:
            return float(self.area_mm2_measured)
        return float(self.outline.area)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (the ``sheet`` object of the JSON contract plus provenance)."""
        return {"width_mm": self.width_mm, "height_mm": self.height_mm,
                "area_mm2": self.area_mm2, "source": self.source}


@dataclass(frozen=True, kw_only=True, eq=False)
class Part:
    """One part: an outer contour and its holes (mm).

    Parameters
    ----------
    id : int
        1-based, unique in the plan (reading order, see :func:`reading_order`).
    outer : shapely.geometry.Polygon
        Outer contour, no interiors.
    holes : tuple of shapely.geometry.Polygon
        Hole contours (no interiors), each inside ``outer``. Parts lying in a hole are
        separate parts.
    depth : int
        Containment depth below the sheet: 1 for a top-level part, 3 for a part in a hole of
        a depth-1 part, and so on (always odd).
    layer : str or None
        Layer of the outer contour (DXF), else None.
    outer_area_mm2_measured : float or None
        Outer area measured by a raster reader; default: ``outer.area``.
    hole_areas_mm2_measured : tuple of float or None
        One measured area per hole, same order as ``holes``; default: polygon areas.
    perimeter_mm_measured : float or None
        Outer plus hole contour lengths when known better than the polygons'.
    """

    id: int
    outer: Polygon
    holes: tuple[Polygon, ...] = ()
    depth: int = 1
    layer: str | None = None
    outer_area_mm2_measured: float | None = None
    hole_areas_mm2_measured: tuple[float, ...] | None = None
    perimeter_mm_measured: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.id, int) or self.id < 1:
            raise InputError(f"Part.id: expected an integer >= 1, got {self.id!r}")
        _check_polygon(f"part {self.id} outer", self.outer)
        object.__setattr__(self, "holes", tuple(self.holes))
        for k, hole in enumerate(self.holes):
            _check_polygon(f"part {self.id} hole {k + 1}", hole)
        if self.depth < 1 or self.depth % 2 != 1:
            raise InputError(f"part {self.id} depth: expected an odd number >= 1, got {self.depth}")
        _finite_positive(f"part {self.id} outer_area_mm2_measured", self.outer_area_mm2_measured)
        _finite_positive(f"part {self.id} perimeter_mm_measured", self.perimeter_mm_measured)
        if self.hole_areas_mm2_measured is not None:
            areas = tuple(float(a) for a in self.hole_areas_mm2_measured)
            if len(areas) != len(self.holes):
                raise InputError(f"part {self.id} hole_areas_mm2_measured: expected "
                                 f"{len(self.holes)} values (one per hole), got {len(areas)}")
            for a in areas:
                _finite_positive(f"part {self.id} hole_areas_mm2_measured", a)
            object.__setattr__(self, "hole_areas_mm2_measured", areas)

    @property
    def outer_area_mm2(self) -> float:
        """Area inside the outer contour (holes not subtracted)."""
        if self.outer_area_mm2_measured is not None:
            return float(self.outer_area_mm2_measured)
        return float(self.outer.area)

    @property
    def hole_areas_mm2(self) -> tuple[float, ...]:
        """Area of each hole."""
        if self.hole_areas_mm2_measured is not None:
            return self.hole_areas_mm2_measured
        return tuple(float(h.area) for h in self.holes)

    @property
    def holes_area_mm2(self) -> float:
        """Sum of the holes' areas."""
        return float(math.fsum(self.hole_areas_mm2))

    @property
    def net_area_mm2(self) -> float:
        """Outer area minus holes' areas: the material the part takes."""
        return self.outer_area_mm2 - self.holes_area_mm2

    @property
    def perimeter_mm(self) -> float:
        """Outer contour length plus the holes' lengths (the part's cut length)."""
        if self.perimeter_mm_measured is not None:
            return float(self.perimeter_mm_measured)
        return float(self.outer.exterior.length + math.fsum(h.exterior.length for h in self.holes))

    @property
    def polygon(self) -> Polygon:
        """The part as one shapely polygon with interiors (outer minus holes)."""
        return Polygon(self.outer.exterior, [h.exterior for h in self.holes])


@dataclass(frozen=True, kw_only=True, eq=False)
class Plan:
    """One nesting plan in mm (see the module docstring).

    Parameters
    ----------
    sheet : Sheet
    parts : tuple of Part
        Ids unique.
    source : str
        File the plan was read from (or ``"<memory>"``).
    kind : str
        One of :data:`PLAN_KINDS`.
    ignored : tuple of Ignored
    problems : tuple of Problem
    scale : Scale or None
        Image scale (images only).
    source_units : str
        Units of the input before conversion to mm: ``"mm"``, ``"cm"``, ``"m"``, ``"inch"``,
        ``"px"``.
    chord_tolerance_mm : float or None
        Chordal tolerance used to flatten curves (vector input).
    info : mapping
        Reader-specific facts for the report (DXF version, layers, image size, style).
    """

    sheet: Sheet
    parts: tuple[Part, ...]
    source: str = "<memory>"
    kind: str = "geometry"
    ignored: tuple[Ignored, ...] = ()
    problems: tuple[Problem, ...] = ()
    scale: Scale | None = None
    source_units: str = "mm"
    chord_tolerance_mm: float | None = None
    info: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.sheet, Sheet):
            raise InputError(f"Plan.sheet: expected a Sheet, got {type(self.sheet).__name__}")
        _check_choice("Plan.kind", self.kind, PLAN_KINDS)
        for name in ("parts", "ignored", "problems"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        ids = [p.id for p in self.parts]
        if len(set(ids)) != len(ids):
            raise InputError(f"{self.source}: part ids must be unique, got {ids}")
        object.__setattr__(self, "info", MappingProxyType(dict(self.info)))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary of the input (the metrics are in :mod:`nesting.utilisation`)."""
        return {
            "source": self.source, "kind": self.kind, "source_units": self.source_units,
            "sheet": self.sheet.to_dict(), "part_count": len(self.parts),
            "scale": None if self.scale is None else self.scale.to_dict(),
            "chord_tolerance_mm": self.chord_tolerance_mm,
            "ignored": [i.to_dict() for i in self.ignored],
            "problems": [p.to_dict() for p in self.problems],
            "info": {k: v for k, v in self.info.items()},
        }


def reading_order(polygons: Iterable[Polygon]) -> list[int]:
    """Indices of ``polygons`` in reading order: top edge from the top down, ties by left edge.

    Top edges equal within 1e-6 of the larger extent count as ties.
    """
    import numpy as np
    import shapely

    polys = list(polygons)
    if not polys:
        return []
    b = shapely.bounds(np.array(polys, dtype=object))
    span = float(max(np.max(b[:, 2] - b[:, 0]), np.max(b[:, 3] - b[:, 1]))) or 1.0
    q = 1e-6 * span
    top = -np.round(b[:, 3] / q)
    return np.lexsort((b[:, 0], top)).tolist()
