"""An independent reference reader for the DXF corpus test (not part of the library).

It shares no code with :mod:`nesting.read`: ``ezdxf.recover`` reads the file,
``ezdxf.disassemble`` expands blocks, ``ezdxf.path`` flattens every curve to a chordal
tolerance, shapely nodes all the segments into one arrangement and ``polygonize`` returns its
faces. A face's depth is the number of face outlines (exteriors, as filled regions) that contain
an interior point of it, its own included: even-odd over the faces, so two parts that share an
edge are both parts, and overlapping parts become pieces that together cover their union.
With a drawn sheet, depth 1 is the sheet's waste, even depths are parts and odd depths above 1
are holes; without one (``sheet_size`` given), odd depths are parts.

Areas are those of the flattened polygons: at chord tolerance ``tol`` a circle of radius r
loses about (2/3) * tol / r of its area, so the comparison with the exact reader allows a
relative difference of a few ``tol / r_min``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_CURVES = {"LINE", "ARC", "CIRCLE", "ELLIPSE", "LWPOLYLINE", "POLYLINE", "SPLINE"}


@dataclass(frozen=True, kw_only=True)
class Reference:
    """What the reference reader finds: utilisation and counts."""

    utilisation: float
    parts: int
    holes: int
    cut_length_mm: float
    sheet_area_mm2: float
    parts_area_mm2: float
    span_mm: tuple[float, float] = (0.0, 0.0)


def reference(path: str, *, factor: float = 1.0, tol: float = 0.002, snap: float = 0.01,
              sheet_size: tuple[float, float] | None = None) -> Reference:
    """Read ``path`` independently; ``factor`` converts drawing units to mm."""
    import ezdxf.disassemble
    import ezdxf.path
    import shapely
    from ezdxf import recover

    doc, _ = recover.readfile(path)
    lines = []
    for e in ezdxf.disassemble.recursive_decompose(doc.modelspace()):
        if e.dxftype() not in _CURVES:
            continue
        if e.dxftype() == "POLYLINE" and (e.is_poly_face_mesh or e.is_polygon_mesh):
            continue
        try:
            p = ezdxf.path.make_path(e)
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        pts = np.array([(v.x, v.y) for v in p.flattening(tol / factor)], dtype=float) * factor
        if len(pts) >= 2:
            lines.append(pts)
    # snap ends to a grid of ``snap`` so that ends within the join tolerance meet
    geoms = [shapely.linestrings(np.round(p / snap) * snap) for p in lines]
    geoms = [g for g in geoms if g.length > 0]
    net = shapely.node(shapely.union_all(geoms, grid_size=snap / 10)) if geoms else None
    faces = [] if net is None else list(shapely.get_parts(shapely.polygonize([net])))
    faces = [f for f in faces if f.area > snap * snap]
    if not faces:
        return Reference(utilisation=0.0, parts=0, holes=0, cut_length_mm=0.0,
                         sheet_area_mm2=0.0, parts_area_mm2=0.0)
    outer = [shapely.Polygon(f.exterior) for f in faces]
    outer = np.array(outer, dtype=object)
    shapely.prepare(outer)
    rep = shapely.get_coordinates(shapely.point_on_surface(np.array(faces, dtype=object)))
    tree = shapely.STRtree(outer)
    pts = shapely.points(rep)
    i_pt, i_outer = tree.query(pts, predicate="within")
    depth = np.bincount(i_pt, minlength=len(faces))
    if sheet_size is None:
        top = np.flatnonzero(depth == 1)
        sheet_area = float(sum(outer[i].area for i in top))
        is_part = (depth % 2 == 0)
    else:
        sheet_area = float(sheet_size[0] * sheet_size[1])
        is_part = (depth % 2 == 1)
    part_faces = [f for f, ok in zip(faces, is_part, strict=True) if ok]
    area = math.fsum(f.area for f in part_faces)
    holes = sum(len(f.interiors) for f in part_faces)
    length = math.fsum(f.exterior.length + sum(r.length for r in f.interiors)
                       for f in part_faces)
    b = shapely.total_bounds(np.array(faces, dtype=object))
    return Reference(utilisation=area / sheet_area if sheet_area else 0.0, parts=len(part_faces),
                     holes=holes, cut_length_mm=length, sheet_area_mm2=sheet_area,
                     parts_area_mm2=area, span_mm=(float(b[2] - b[0]), float(b[3] - b[1])))
