"""Material utilisation of a plan: per-part geometry and the totals of thesis section 5.6.

Definition (thesis eqs. 5.4 and 5.5)::

    g = AP / S * 100 %,   AP = P - G

S the full sheet area, P the sum of the parts' outer areas, G the sum of their holes' areas.
A part lying inside another part's hole is a part (its area counts in P). The sheet is the
full sheet, not a used strip. For comparison with other tools the result also gives
``P / S`` (outer areas only, holes not subtracted), ``AP / bounding box of the parts`` and
``AP / used strip`` (the sheet's height times the length from the sheet's left edge to the
parts' rightmost point, as strip-packing nesters such as sparrow report density).

Overlapping parts are counted once: ``AP = P - G - overlap``, the overlap being the material
two or more parts share (:mod:`nesting.overlap`; reported as ``overlap_area_mm2``).

An image plan also has the pixel ratio (P - G) / S counted in pixels; ``utilisation_percent``
in :meth:`Utilisation.to_dict` is the headline g -- the scaled one unless the two disagree
beyond the scale's uncertainty (:mod:`nesting.headline`) -- and ``utilisation_scaled_percent``
is always AP / S.

Cut length is the length of all part outlines and holes; the pierce count is one per closed
contour (each outline and each hole). Scrap is ``S - AP``. The usable remnant is the largest
free axis-parallel rectangle (:mod:`nesting.remnant`).

Example
-------
>>> from nesting.samples import thesis_like_plan
>>> u = utilisation(thesis_like_plan().to_plan())
>>> round(u.utilisation * 100, 2), u.part_count, u.pierce_count
(60.24, 7, 24)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from nesting.headline import Headline, choose_headline
from nesting.overlap import overlap_groups
from nesting.plan import Plan
from nesting.remnant import FreeRectangle, largest_free_rectangle

DEFINITION = ("g = (sum of part outer areas - sum of their holes' areas) / sheet area x 100 %; "
              "a part inside another part's hole is a part; the sheet is the full sheet")


@dataclass(frozen=True, kw_only=True)
class PartMetrics:
    """Geometry of one part (mm, mm^2)."""

    id: int
    outer_area_mm2: float
    hole_count: int
    holes_area_mm2: float
    net_area_mm2: float
    perimeter_mm: float
    bbox_mm: tuple[float, float, float, float]
    centroid_mm: tuple[float, float]
    depth: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``area_mm2`` is the outer area)."""
        return {"id": self.id, "area_mm2": self.outer_area_mm2,
                "net_area_mm2": self.net_area_mm2, "hole_count": self.hole_count,
                "holes_area_mm2": self.holes_area_mm2, "perimeter_mm": self.perimeter_mm,
                "bbox_mm": {"min_x": self.bbox_mm[0], "min_y": self.bbox_mm[1],
                            "max_x": self.bbox_mm[2], "max_y": self.bbox_mm[3]},
                "centroid_mm": {"x": self.centroid_mm[0], "y": self.centroid_mm[1]},
                "depth": self.depth}


@dataclass(frozen=True, kw_only=True, eq=False)
class Utilisation:
    """Utilisation of one plan (see the module docstring for the definitions)."""

    plan: Plan
    parts: tuple[PartMetrics, ...]
    sheet_area_mm2: float
    parts_area_mm2: float
    holes_area_mm2: float
    used_area_mm2: float
    cut_length_mm: float
    pierce_count: int
    hole_count: int
    bbox_area_mm2: float
    strip_area_mm2: float
    free_rectangle: FreeRectangle | None
    overlap_area_mm2: float = 0.0

    @property
    def part_count(self) -> int:
        """Number of parts."""
        return len(self.parts)

    @property
    def utilisation(self) -> float:
        """g as a fraction: AP / S."""
        return self.used_area_mm2 / self.sheet_area_mm2

    @property
    def headline(self) -> Headline:
        """The g a report leads with: the scaled one or, for an image whose two disagree
        beyond the scale's uncertainty, the pixel ratio (:mod:`nesting.headline`)."""
        return choose_headline(self.plan, self.utilisation)

    @property
    def utilisation_outer_only(self) -> float:
        """P / S (holes not subtracted)."""
        return self.parts_area_mm2 / self.sheet_area_mm2

    @property
    def utilisation_bbox(self) -> float | None:
        """AP / area of the parts' bounding box."""
        return self.used_area_mm2 / self.bbox_area_mm2 if self.bbox_area_mm2 > 0 else None

    @property
    def utilisation_strip(self) -> float | None:
        """AP / used strip (sheet height x length used along x)."""
        return self.used_area_mm2 / self.strip_area_mm2 if self.strip_area_mm2 > 0 else None

    @property
    def scrap_area_mm2(self) -> float:
        """S - AP."""
        return self.sheet_area_mm2 - self.used_area_mm2

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict with the keys of the JSON contract (issue 6) and the extras."""
        plan = self.plan
        sheet = plan.sheet
        pct = _pct
        head = self.headline
        return {
            "source": plan.source,
            "kind": plan.kind,
            "definition": DEFINITION,
            "utilisation_percent": pct(head.utilisation),
            "utilisation_scaled_percent": pct(self.utilisation),
            "sheet": {"width_mm": sheet.width_mm, "height_mm": sheet.height_mm,
                      "area_mm2": self.sheet_area_mm2, "source": sheet.source},
            "parts_area_mm2": self.parts_area_mm2,
            "holes_area_mm2": self.holes_area_mm2,
            "used_area_mm2": self.used_area_mm2,
            "overlap_area_mm2": self.overlap_area_mm2,
            "scrap_area_mm2": self.scrap_area_mm2,
            "part_count": self.part_count,
            "hole_count": self.hole_count,
            "cut_length_mm": self.cut_length_mm,
            "pierce_count": self.pierce_count,
            "utilisation_outer_only_percent": pct(self.utilisation_outer_only),
            "utilisation_bbox_percent": pct(self.utilisation_bbox),
            "utilisation_strip_percent": pct(self.utilisation_strip),
            "largest_free_rectangle": (None if self.free_rectangle is None
                                       else self.free_rectangle.to_dict()),
            "headline": head.kind,
            "headline_reason": head.reason,
            "utilisation_pixel_ratio_percent": _pct(plan.info.get("utilisation_pixel_ratio")),
            "scale_px_per_mm": None if plan.scale is None else plan.scale.px_per_mm,
            "scale": None if plan.scale is None else plan.scale.to_dict(),
            "source_units": plan.source_units,
            "chord_tolerance_mm": plan.chord_tolerance_mm,
            "ignored_count": len(plan.ignored),
            "ignored": [i.to_dict() for i in plan.ignored],
            "problems": [p.to_dict() for p in plan.problems],
            "parts": [p.to_dict() for p in self.parts],
        }


def _pct(x: float | None) -> float | None:
    return None if x is None else x * 100.0


def _centroids(plan: Plan) -> np.ndarray:
    """Centroid of each part's material (outer minus holes), from the contours' centroids."""
    if not plan.parts:
        return np.empty((0, 2))
    outers = np.array([p.outer for p in plan.parts], dtype=object)
    a = shapely.area(outers)
    c = shapely.get_coordinates(shapely.centroid(outers)) * a[:, None]
    holes = [(k, h) for k, p in enumerate(plan.parts) for h in p.holes]
    if holes:
        idx = np.array([k for k, _ in holes])
        harr = np.array([h for _, h in holes], dtype=object)
        ha = shapely.area(harr)
        np.subtract.at(c, idx, shapely.get_coordinates(shapely.centroid(harr)) * ha[:, None])
        np.subtract.at(a, idx, ha)
    return c / a[:, None]


def _materials(plan: Plan) -> np.ndarray:
    """Each part's material as one polygon (:attr:`nesting.plan.Part.polygon`), made in one
    vectorised call: outer ring, then its holes' rings."""
    rings = [r for p in plan.parts for r in (p.outer, *p.holes)]
    if not rings:
        return np.empty(0, dtype=object)
    owner = np.repeat(np.arange(len(plan.parts)), [1 + len(p.holes) for p in plan.parts])
    exteriors = shapely.get_exterior_ring(np.array(rings, dtype=object))
    return shapely.polygons(exteriors, indices=owner)


def utilisation(plan: Plan, *, remnant: bool = True, max_grid_lines: int = 256) -> Utilisation:
    """Compute the utilisation metrics of ``plan``.

    Parameters
    ----------
    plan : Plan
    remnant : bool
        Also search the largest free rectangle (the slowest step on big plans).
    max_grid_lines : int
        Grid size limit of the free-rectangle search (:func:`largest_free_rectangle`).

    Returns
    -------
    Utilisation

    References
    ----------
    Thesis section 5.6, eqs. (5.4) g = AP / S x 100 % and (5.5) AP = P - G.
    """
    metrics = []
    centroids = _centroids(plan).tolist()
    outers = np.array([p.outer for p in plan.parts], dtype=object)
    bboxes = shapely.bounds(outers).tolist() if len(outers) else []
    for p, c, bb in zip(plan.parts, centroids, bboxes, strict=True):
        holes_area = p.holes_area_mm2
        metrics.append(PartMetrics(
            id=p.id, outer_area_mm2=p.outer_area_mm2, hole_count=len(p.holes),
            holes_area_mm2=holes_area, net_area_mm2=p.outer_area_mm2 - holes_area,
            perimeter_mm=p.perimeter_mm, bbox_mm=tuple(bb), centroid_mm=(c[0], c[1]),
            depth=p.depth))
    P = math.fsum(m.outer_area_mm2 for m in metrics)
    G = math.fsum(m.holes_area_mm2 for m in metrics)
    holes = sum(m.hole_count for m in metrics)
    overlap = math.fsum(g.area_mm2 for g in overlap_groups(_materials(plan)))
    sheet = plan.sheet
    sminx, sminy, smaxx, smaxy = sheet.outline.bounds
    if metrics:
        minx, miny, maxx, maxy = (float(v) for v in shapely.total_bounds(outers))
        bbox_area = (maxx - minx) * (maxy - miny)
        strip_area = (maxx - sminx) * sheet.height_mm
    else:
        bbox_area = strip_area = 0.0
    free = None
    if remnant:
        free = largest_free_rectangle(sheet.outline, [p.outer for p in plan.parts],
                                      max_lines=max_grid_lines)
    return Utilisation(
        plan=plan, parts=tuple(metrics), sheet_area_mm2=sheet.area_mm2, parts_area_mm2=P,
        holes_area_mm2=G, used_area_mm2=P - G - overlap, overlap_area_mm2=overlap,
        cut_length_mm=math.fsum(m.perimeter_mm for m in metrics),
        pierce_count=len(metrics) + holes, hole_count=holes, bbox_area_mm2=bbox_area,
        strip_area_mm2=strip_area, free_rectangle=free)
