"""Pixel regions of a plan image as mm geometry: contour polygons, the px -> mm transform.

A region's contour becomes a polygon in continuous pixel coordinates (offset to the
region's boundary, pixel staircase simplified); :class:`_Transform` maps pixels (row down)
to mm (y up) from the sheet's lower-left corner; the parts and the left-out marks of a
:class:`~nesting.read.raster_segment.Segmentation` in mm.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import MultiPolygon, Polygon, box

from nesting.plan import Ignored, Part, reading_order
from nesting.read.raster_segment import Region, Segmentation

_SIMPLIFY_PX = 0.6  # polygon simplification: removes the pixel staircase (cut length ~1 %)


def _region_polygon(region: Region) -> Polygon:
    """The region's contour as a polygon in continuous pixel coordinates, offset."""
    return _region_polygons([region])[0]


def _largest_polygon(geom: Any) -> Polygon:
    """``geom`` if a Polygon, else the largest polygon in it (empty when there is none)."""
    if isinstance(geom, Polygon):
        return geom
    polys = [g for g in getattr(geom, "geoms", ()) if isinstance(g, Polygon)]
    polys += [q for g in getattr(geom, "geoms", ()) if isinstance(g, MultiPolygon)
              for q in g.geoms]
    return max(polys, key=lambda g: g.area) if polys else Polygon()


def _region_polygons(regions: Sequence[Region]) -> list[Polygon]:
    """:func:`_region_polygon` of many regions, each step one vectorised shapely call: the
    contour (pixel centres + 0.5) made valid (its largest polygon), offset by the region's
    ``offset_px`` (mitre joins), without holes, and the pixel staircase simplified."""
    n = len(regions)
    if n == 0:
        return []
    pts = [r.contour[:, 0, :].astype(float) + 0.5 for r in regions]
    counts = np.array([len(p) for p in pts])
    polys = np.full(n, None, dtype=object)
    ok = counts >= 3
    if ok.any():
        sel = np.flatnonzero(ok)
        rings = shapely.linearrings(np.vstack([pts[k] for k in sel]),
                                    indices=np.repeat(np.arange(len(sel)), counts[sel]))
        polys[sel] = shapely.polygons(rings)
        bad = sel[~shapely.is_valid(polys[sel])]
        if len(bad):
            polys[bad] = [_largest_polygon(g) for g in shapely.make_valid(polys[bad])]
    for k in range(n):
        p = polys[k]
        if p is None or p.is_empty or p.area <= 0:
            x0, y0 = pts[k].min(axis=0)
            x1, y1 = pts[k].max(axis=0)
            polys[k] = box(x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5)
    offset = np.array([r.offset_px for r in regions], dtype=float)
    grow = np.flatnonzero(offset != 0)
    if len(grow):
        buf = shapely.buffer(polys[grow], offset[grow], join_style="mitre", mitre_limit=3.0)
        for k, b in zip(grow.tolist(), buf, strict=True):
            if isinstance(b, MultiPolygon):
                b = max(b.geoms, key=lambda g: g.area)
            if isinstance(b, Polygon) and not b.is_empty and b.area > 0:
                polys[k] = b
    polys = shapely.polygons(shapely.get_exterior_ring(polys))
    simple = shapely.simplify(polys, _SIMPLIFY_PX)
    keep = (shapely.get_type_id(simple) == shapely.GeometryType.POLYGON) & (
        shapely.area(simple) > 0)
    return [s_ if k_ else p_ for s_, p_, k_ in zip(simple, polys, keep.tolist(), strict=True)]


@dataclass(frozen=True, kw_only=True)
class _Transform:
    sx: float
    sy: float
    x0: float  # px (continuous) of x = 0
    y0: float  # px (continuous) of y = 0

    def poly(self, p: Polygon) -> Polygon:
        return affinity.affine_transform(
            p, [1.0 / self.sx, 0.0, 0.0, -1.0 / self.sy, -self.x0 / self.sx, self.y0 / self.sy])

    def polys(self, ps: Sequence[Polygon]) -> list[Polygon]:
        """:meth:`poly` of many polygons in one call."""
        if not len(ps):
            return []
        arr = np.empty(len(ps), dtype=object)
        arr[:] = list(ps)
        a, e = 1.0 / self.sx, -1.0 / self.sy
        xoff, yoff = -self.x0 / self.sx, self.y0 / self.sy

        def affine(c: np.ndarray) -> np.ndarray:  # as shapely.affinity.affine_transform
            x, y = c.T
            return np.stack([a * x + 0.0 * y + xoff, 0.0 * x + e * y + yoff]).T

        return list(shapely.transform(arr, affine))

    def point(self, x_px: float, y_px: float) -> tuple[float, float]:
        return (x_px - self.x0) / self.sx, (self.y0 - y_px) / self.sy

    def area(self, a_px: float) -> float:
        return max(a_px, 0.0) / (self.sx * self.sy)


def _parts(seg: Segmentation, tf: _Transform) -> tuple[Part, ...]:
    regions = [g for r in seg.parts for g in (r, *r.holes)]
    polys = iter(tf.polys(_region_polygons(regions)))
    outers, holes = [], []
    for r in seg.parts:
        outers.append(next(polys))
        holes.append(tuple(next(polys) for _ in r.holes))
    order = reading_order(outers)
    parts = []
    for new_id, k in enumerate(order, start=1):
        r = seg.parts[k]
        parts.append(Part(
            id=new_id, outer=outers[k], depth=r.depth, holes=holes[k],
            outer_area_mm2_measured=tf.area(r.area_px),
            hole_areas_mm2_measured=tuple(tf.area(h.area_px) for h in r.holes)))
    return tuple(parts)


def _ignored(seg: Segmentation, tf: _Transform) -> tuple[Ignored, ...]:
    out = []
    for b in seg.blobs:
        x, y = tf.point(b.x_px, b.y_px)
        kind = "outside_sheet" if b.where == "outside" else "blob"
        tone = "light" if b.light else "dark"
        out.append(Ignored(kind=kind, x_mm=x, y_mm=y, area_mm2=tf.area(b.area_px),
                           detail=f"{tone} blob in the {b.where}" if b.where != "outside"
                           else f"{tone} mark outside the sheet"))
    if seg.frame and seg.sheet is not None:
        minx, miny, _, _ = tf.poly(_region_polygon(seg.sheet)).bounds
        out.append(Ignored(kind="frame", x_mm=minx, y_mm=miny,
                           detail="dark frame around the sheet (outside it)"))
    return tuple(out)


