"""Pixel regions of a plan image as mm geometry: contour polygons, the px -> mm transform.

A region's contour becomes a polygon in continuous pixel coordinates (offset to the
region's boundary, pixel staircase simplified); :class:`_Transform` maps pixels (row down)
to mm (y up) from the sheet's lower-left corner; the parts and the left-out marks of a
:class:`~nesting.read.raster_segment.Segmentation` in mm.
"""

from __future__ import annotations

from dataclasses import dataclass

from shapely import affinity, make_valid
from shapely.geometry import MultiPolygon, Polygon, box

from nesting.plan import Ignored, Part, reading_order
from nesting.read.raster_segment import Region, Segmentation

_SIMPLIFY_PX = 0.6  # polygon simplification: removes the pixel staircase (cut length ~1 %)


def _region_polygon(region: Region) -> Polygon:
    """The region's contour as a polygon in continuous pixel coordinates, offset."""
    pts = region.contour[:, 0, :].astype(float) + 0.5
    if len(pts) >= 3:
        poly = make_valid(Polygon(pts))
        if isinstance(poly, Polygon):
            pass
        elif hasattr(poly, "geoms"):
            polys = [g for g in poly.geoms if isinstance(g, Polygon)]
            polys += [q for g in poly.geoms if isinstance(g, MultiPolygon) for q in g.geoms]
            poly = max(polys, key=lambda g: g.area) if polys else Polygon()
    else:
        poly = Polygon()
    if poly.is_empty or poly.area <= 0:
        x0, y0 = pts.min(axis=0)
        x1, y1 = pts.max(axis=0)
        poly = box(x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5)
    if region.offset_px:
        buf = poly.buffer(region.offset_px, join_style="mitre", mitre_limit=3.0)
        if isinstance(buf, MultiPolygon):
            buf = max(buf.geoms, key=lambda g: g.area)
        if isinstance(buf, Polygon) and not buf.is_empty and buf.area > 0:
            poly = buf
    poly = Polygon(poly.exterior.coords)
    simple = poly.simplify(_SIMPLIFY_PX)
    return simple if isinstance(simple, Polygon) and simple.area > 0 else poly


@dataclass(frozen=True, kw_only=True)
class _Transform:
    sx: float
    sy: float
    x0: float  # px (continuous) of x = 0
    y0: float  # px (continuous) of y = 0

    def poly(self, p: Polygon) -> Polygon:
        return affinity.affine_transform(
            p, [1.0 / self.sx, 0.0, 0.0, -1.0 / self.sy, -self.x0 / self.sx, self.y0 / self.sy])

    def point(self, x_px: float, y_px: float) -> tuple[float, float]:
        return (x_px - self.x0) / self.sx, (self.y0 - y_px) / self.sy

    def area(self, a_px: float) -> float:
        return max(a_px, 0.0) / (self.sx * self.sy)


def _parts(seg: Segmentation, tf: _Transform) -> tuple[Part, ...]:
    outers = [tf.poly(_region_polygon(r)) for r in seg.parts]
    order = reading_order(outers)
    parts = []
    for new_id, k in enumerate(order, start=1):
        r = seg.parts[k]
        parts.append(Part(
            id=new_id, outer=outers[k], depth=r.depth,
            holes=tuple(tf.poly(_region_polygon(h)) for h in r.holes),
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


