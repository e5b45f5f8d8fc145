"""An independent reference reader for the DXF corpus test (not part of the library).

It shares no code with :mod:`nesting.read`: ``ezdxf.recover`` reads the file,
``ezdxf.disassemble`` expands blocks, ``ezdxf.path`` flattens every curve to a chordal
tolerance, shapely nodes all the segments into one arrangement and ``polygonize`` returns its
faces.

Which faces are material:

* **Other faces**: even-odd. A face's depth is the number of face outlines (exteriors, as
  filled regions) that contain an interior point of it, its own included, plus one for the
  drawn sheet when no face has the sheet as its exterior. With a drawn sheet, depth 1 is the
  sheet's waste, even depths are parts and odd depths above 1 are holes; without one
  (``sheet_size`` given), odd depths are parts.
* **Shared edges** (faces at a node where the ends of three or more drawn pieces meet --
  common-line layouts leave out the edge a part shares with one drawn before it -- and the
  faces touching those, transitively):
  depth cannot tell a part from the waste beside it -- parts on the sheet outline split the
  sheet's waste into faces none of which has the sheet as its exterior, and a part between
  parts looks like a pocket of waste.
  So, as CAM exporters keep each outline's orientation (material on the left), a face is
  material when some of its own outline (at least 1 % of its length) is drawn running
  counter-clockwise around it. The direction of each drawn segment along a face's outline is
  found by linear referencing (``line_locate_point`` of its two ends on the counter-clockwise
  ring); the drawn sheet outline (the arrangement's outer boundary) does not vote. A face that
  is not material is a hole when it lies inside a material face's exterior, else waste.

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
    # no specks, and no slivers between two lines drawn within ``snap`` of each other
    faces = [f for f in faces if f.area > snap * snap and 2 * f.area >= snap * f.length]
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
    boundary = shapely.union_all(outer).exterior if sheet_size is None else None
    if boundary is not None:
        # the drawn sheet encloses every face; when no face has it as its exterior (parts on
        # the sheet outline split its waste into several faces) it still counts as one ring
        whole = shapely.Polygon(boundary).area
        if not any(abs(o.area - whole) <= 1e-9 * whole for o in outer):
            depth = depth + 1
        sheet_area = float(shapely.Polygon(boundary).area)
        is_part = (depth % 2 == 0)
    else:
        sheet_area = float(sheet_size[0] * sheet_size[1])
        is_part = (depth % 2 == 1)
    shared = _branch_faces(geoms, outer, snap)
    if shared.any():  # shared edges: material by the drawn orientation
        material = _drawn_ccw(faces, geoms, boundary, snap)
        if not material[shared].all():  # orientation kept (else even-odd stays)
            is_part = np.where(shared, material, is_part)
    part_faces = [f for f, ok in zip(faces, is_part, strict=True) if ok]
    area = math.fsum(f.area for f in part_faces)
    holes = sum(len(f.interiors) for f in part_faces)
    length = math.fsum(f.exterior.length + sum(r.length for r in f.interiors)
                       for f in part_faces)
    b = shapely.total_bounds(np.array(faces, dtype=object))
    return Reference(utilisation=area / sheet_area if sheet_area else 0.0, parts=len(part_faces),
                     holes=holes, cut_length_mm=length, sheet_area_mm2=sheet_area,
                     parts_area_mm2=area, span_mm=(float(b[2] - b[0]), float(b[3] - b[1])))


def _branch_faces(drawn, outer, snap: float) -> np.ndarray:
    """For each face (its exterior ``outer``), whether a node where the ends of three or more
    drawn pieces meet (``drawn``, snapped) lies on its exterior: a common-line layout. Pieces
    that cross (parts against the sheet outline or each other) do not make such nodes."""
    import shapely

    ends = []
    for line in drawn:
        c = shapely.get_coordinates(line)
        if len(c) >= 2 and not (c[0] == c[-1]).all():  # closed pieces have no free ends
            ends += [tuple(c[0]), tuple(c[-1])]
    out = np.zeros(len(outer), dtype=bool)
    if not ends:
        return out
    nodes, counts = np.unique(np.round(np.array(ends) / snap), axis=0, return_counts=True)
    branch = shapely.points(nodes[counts > 2] * snap)
    if not len(branch):
        return out
    rings = shapely.get_exterior_ring(outer)
    i_ring, _ = shapely.STRtree(branch).query(rings, predicate="dwithin", distance=snap)
    out[i_ring] = True
    # and every face touching those, transitively: the waste beside the parts, on the sheet
    a, b = shapely.STRtree(rings).query(rings, predicate="dwithin", distance=snap / 10)
    while True:
        grown = out.copy()
        grown[a[out[b]]] = True
        if (grown == out).all():
            return out
        out = grown


def _drawn_ccw(faces, drawn, boundary, snap: float) -> np.ndarray:
    """For each face, whether more than 2 % of the drawn length on its outline runs
    counter-clockwise around it (``drawn``: the snapped polylines as drawn; segments on
    ``boundary``, the drawn sheet outline, do not vote)."""
    import shapely
    from shapely.geometry.polygon import orient

    segs = []
    for line in drawn:
        c = shapely.get_coordinates(line)
        segs += [(c[k], c[k + 1]) for k in range(len(c) - 1) if not (c[k] == c[k + 1]).all()]
    a = np.array([s[0] for s in segs])
    b = np.array([s[1] for s in segs])
    mid = shapely.points(0.5 * (a + b))
    if boundary is not None:
        on_sheet = shapely.dwithin(boundary, mid, snap / 2)
        a, b, mid = a[~on_sheet], b[~on_sheet], mid[~on_sheet]
    seg_len = np.hypot(*(b - a).T)
    rings = [orient(shapely.Polygon(f.exterior), sign=1.0).exterior for f in faces]
    ccw = np.zeros(len(faces))
    drawn_len = np.zeros(len(faces))
    tree = shapely.STRtree(mid)
    for k, ring in enumerate(rings):
        cand = tree.query(ring, predicate="dwithin", distance=snap / 2)
        if not len(cand):
            continue
        pa, pb = shapely.points(a[cand]), shapely.points(b[cand])
        near = shapely.dwithin(ring, pa, snap / 2) & shapely.dwithin(ring, pb, snap / 2)
        cand = cand[near]
        if not len(cand):
            continue
        sa = shapely.line_locate_point(ring, shapely.points(a[cand]))
        sb = shapely.line_locate_point(ring, shapely.points(b[cand]))
        forward = np.mod(sb - sa, ring.length) < 0.5 * ring.length
        ccw[k] = seg_len[cand][forward].sum()
        drawn_len[k] = seg_len[cand].sum()
    return ccw > 0.02 * drawn_len
