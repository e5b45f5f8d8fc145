"""Parts a hair over the sheet edge: clipped to the sheet, with the overlap reported.

CAM nesters (DeepNest, SVGnest) place parts on the sheet edge with round-off of a few hundredths
of a millimetre, so an outline may reach 0.015-0.12 mm beyond the drawn sheet. Such a contour
is a part on the sheet: it is clipped to the sheet outline (its exact area loses the polygonal
area over the edge) and a problem ``over_sheet_edge`` says by how much and where, so that the
utilisation never exceeds 100 %. A contour further over the edge than ``tolerance_mm`` is left
as it is (it lies off the sheet).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import shapely
from shapely.geometry import Polygon

from nesting.loop import Loop
from nesting.plan import Problem

DEFAULT_EDGE_TOLERANCE_MM = 0.5


def is_rectangle(poly: Polygon) -> bool:
    """Whether ``poly`` fills its minimum rotated rectangle (to 0.1 %)."""
    return poly.area >= 0.999 * shapely.oriented_envelope(poly).area


def overhang(loop: Loop, outline: Polygon) -> float:
    """Largest distance (mm) of a vertex of ``loop`` outside ``outline``; 0 when covered."""
    pts = shapely.points(shapely.get_coordinates(loop.polygon.exterior))
    outside = ~shapely.covers(outline, pts)
    if not outside.any():
        return 0.0
    return float(shapely.distance(outline.exterior, pts[outside]).max())


def clip_to_sheet(loops: list[Loop], outline: Polygon, *, tolerance_mm: float,
                  skip: Loop | None = None) -> tuple[list[Loop], list[Problem], list[bool]]:
    """Clip the contours reaching at most ``tolerance_mm`` over ``outline``.

    Returns the loops (clipped ones replaced), one problem per clipped loop, and for each
    loop whether it now lies on the sheet (covered, or clipped).
    """
    out: list[Loop] = []
    problems: list[Problem] = []
    on_sheet: list[bool] = []
    shapely.prepare(outline)
    minx, miny, maxx, maxy = outline.bounds
    t = tolerance_mm
    polys = np.empty(len(loops), dtype=object)
    polys[:] = [lp.polygon for lp in loops]
    covered = shapely.covers(outline, polys) if len(loops) else np.zeros(0, dtype=bool)
    for loop, cov in zip(loops, covered.tolist(), strict=True):
        if loop is skip or cov:
            out.append(loop)
            on_sheet.append(True)
            continue
        b = loop.polygon.bounds
        near = b[0] >= minx - t and b[1] >= miny - t and b[2] <= maxx + t and b[3] <= maxy + t
        d = overhang(loop, outline) if near else np.inf
        inside = near and outline.contains(loop.polygon.point_on_surface())
        if not (inside and d <= t):
            out.append(loop)
            on_sheet.append(False)
            continue
        clipped = loop.polygon.intersection(outline)
        pieces = [g for g in shapely.get_parts(clipped) if isinstance(g, Polygon) and g.area > 0]
        if not pieces:
            out.append(loop)
            on_sheet.append(False)
            continue
        piece = max(pieces, key=lambda g: g.area)
        piece = Polygon(piece.exterior)
        over = float(loop.polygon.area - piece.area)
        length = loop.length - (loop.polygon.exterior.length - piece.exterior.length)
        out.append(dataclasses.replace(loop, polygon=piece, area_mm2=loop.area - over,
                                       length_mm=max(length, piece.exterior.length)))
        on_sheet.append(True)
        p = loop.polygon.difference(outline).representative_point()
        problems.append(Problem(
            code="over_sheet_edge",
            message=f"contour reaches {d:.3f} mm over the sheet edge (tolerance "
                    f"{t:g} mm); clipped to the sheet, {over:.4f} mm² over the edge left out",
            where=f"x={p.x:.3f} y={p.y:.3f}" + (f" ({loop.where})" if loop.where else "")))
    return out, problems, on_sheet
