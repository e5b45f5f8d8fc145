"""Segmentation of a plan image in pixels: the contour hierarchy into sheet, parts, holes, blobs.

Everything here works in image pixels (row, col); :mod:`nesting.read.raster` converts to mm.
The grey levels, the style, the dark mask and its contour tree come from
:mod:`nesting.read.raster_mask` (steps 1-2 of the method); the region areas from
:mod:`nesting.read.raster_coverage` (step 4).

Method
------
3. **Hierarchy.** ``cv2.findContours(dark, RETR_TREE)``: outer contours are dark components
   (8-connected), hole contours are light regions (4-connected) -- so a 1 px aliased diagonal
   stroke still separates the regions on its two sides. In a **line drawing** the regions
   are the light ones: the sheet is the largest light region enclosed by ink (not the page
   around it), its light children are parts, theirs holes, then parts in holes. In a
   **filled** plan the sheet is the largest light region enclosed by a dark frame (or the
   whole page when there is none), its dark children are parts, their light children holes.
   Regions smaller than the blob limit, and dark components that enclose no region, are
   left out and counted (text, labels, arrows, specks). A light speck inside a part of a
   filled plan is not a hole, but its area is taken off the part's outer area, so that the
   net area stays the dark material's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from nesting.read.raster_coverage import _area_filled, _area_line, stroke_width
from nesting.read.raster_mask import Levels, Tree, prepare

_SHEET_MIN_FRACTION = 0.20


@dataclass(kw_only=True, eq=False)
class Region:
    """A region in pixels: one contour of the hierarchy and its measured area."""

    index: int  # contour index
    kind: str  # "sheet", "part", "hole"
    contour: NDArray[np.int32]  # (N, 1, 2) x=col, y=row
    area_px: float = 0.0
    offset_px: float = 0.0  # buffer to apply to the contour polygon (pixel-centre trace)
    depth: int = 1  # parts: 1, 3, ...; holes: 2, 4, ...
    holes: list[Region] = field(default_factory=list)
    merged_px: int = 0  # sheet of a line drawing: part outlines merged with its stroke


@dataclass(frozen=True, kw_only=True)
class Blob:
    """A left-out blob: centroid (col, row) in continuous pixel coordinates, area in px."""

    x_px: float
    y_px: float
    area_px: float
    where: str  # "sheet", "part", "hole", "outside"
    light: bool = False


@dataclass(kw_only=True, eq=False)
class Segmentation:
    """Result of :func:`segment` in pixels."""

    style: str
    levels: Levels
    shape: tuple[int, int]
    sheet: Region | None
    parts: list[Region]
    blobs: list[Blob]
    stroke_px: float
    frame: bool
    sheet_is_page: bool
    touching_regions: int = 0  # line drawings: regions whose outlines share strokes


def _touches_border(contour: NDArray[np.int32], shape: tuple[int, int]) -> bool:
    x, y = contour[:, 0, 0], contour[:, 0, 1]
    return bool(x.min() <= 0 or y.min() <= 0 or x.max() >= shape[1] - 1
                or y.max() >= shape[0] - 1)


def find_sheet(tree: Tree, shape: tuple[int, int], style: str) -> int | None:
    """Index of the sheet's contour (a light region enclosed by ink), or None (the page)."""
    holes = np.nonzero(tree.is_hole)[0]
    if holes.size == 0:
        return None
    best = holes[np.argmax(tree.area[holes])]
    if tree.area[best] < _SHEET_MIN_FRACTION * shape[0] * shape[1]:
        return None
    return int(best)


def edge_regions(tree: Tree, sheet_i: int, min_px: float) -> list[int]:
    """Line drawings: light regions enclosed by the sheet's own stroke component, other than
    the sheet region, lying inside the outermost closed stroke -- parts drawn so close to the
    sheet edge (or on it) that their outlines merged with the sheet outline."""
    import cv2

    outline = int(tree.parent[sheet_i])
    if outline < 0:
        return []
    x, y, w, h = cv2.boundingRect(tree.contours[outline])
    out = []
    for k in tree.children(outline):
        if k == sheet_i or tree.area[k] < min_px:
            continue
        bx, by, bw, bh = cv2.boundingRect(tree.contours[k])
        if bx > x and by > y and bx + bw < x + w and by + bh < y + h:
            out.append(int(k))
    return out


def enclosed_area(outer: NDArray[np.int32], stroke: float) -> float:
    """Area (px²) enclosed by the centreline of the outermost closed stroke whose outer
    boundary is the pixel-centre trace ``outer``: its polygon grown by half a pixel (to the
    pixel edges) and shrunk by half the stroke width."""
    from shapely.geometry import Polygon

    poly = Polygon(outer[:, 0, :].astype(float))
    return float(poly.buffer(0.5 - 0.5 * stroke, join_style="mitre").area)


def _centroid(contour: NDArray[np.int32]) -> tuple[float, float]:
    import cv2

    m = cv2.moments(contour)
    if m["m00"] > 0:
        return m["m10"] / m["m00"] + 0.5, m["m01"] / m["m00"] + 0.5
    p = contour[:, 0, :].mean(axis=0)
    return float(p[0]) + 0.5, float(p[1]) + 0.5


def segment(grey: NDArray, *, style: str = "auto", min_blob_px: float | None = None,
            name: str = "<image>", sheet_index: int | None = -1,
            prepared: tuple | None = None) -> Segmentation:
    """Segment a grey plan image (see the module docstring).

    Parameters
    ----------
    grey : ndarray of uint8 or uint16, shape (rows, cols)
    style : {"auto", "line", "filled"}
    min_blob_px : float or None
        Regions and dark components below this area (px^2) are left out as blobs;
        None: 0 (keep everything that encloses a region).
    name : str
        File name for messages.
    sheet_index : int or None
        -1: find the sheet; None: no sheet outline (the page is the sheet); else a contour.
    prepared : tuple or None
        ``(style, levels, dark, tree, hist)`` from :func:`prepare` to avoid repeating that
        work.
    """
    style_, levels, dark, tree, hist = prepared if prepared is not None else prepare(
        grey, style=style, name=name)
    shape = grey.shape[:2]
    lut = levels.lut()
    min_px = 0.0 if min_blob_px is None else float(min_blob_px)
    sheet_i = find_sheet(tree, shape, style_) if sheet_index == -1 else sheet_index
    blobs: list[Blob] = []
    parts: list[Region] = []
    line = style_ == "line"
    stroke = stroke_width(hist, lut, tree) if line else 0.0
    reach = int(np.clip(np.ceil(stroke) + 2, 3, 16))

    def area_of(i: int, light: bool) -> float:
        c = tree.contours[i]
        if line:  # a part merged with the sheet's stroke: only its own stroke's ink
            r = max(1, int(np.ceil(stroke))) if i in merged else reach
            return _area_line(grey, lut, dark, c, r, stroke)
        return _area_filled(grey, lut, c, bool(tree.is_hole[i]), light)

    def offset(light: bool) -> float:
        # light regions are traced on the dark pixels bordering them
        if line:
            return 0.5 * stroke - 0.5
        return -0.5 if light else 0.5

    def blob(i: int, where: str, light: bool) -> None:
        x, y = _centroid(tree.contours[i])
        blobs.append(Blob(x_px=x, y_px=y, area_px=float(tree.area[i]), where=where,
                          light=light))

    def regions_inside(i: int) -> list[int]:
        """Region contours directly inside contour i (a light region or the page = -1)."""
        if line:  # light regions: holes of the dark components inside i
            out = []
            for d in tree.children(i):
                kids = [h for h in tree.children(d) if tree.area[h] >= max(min_px, 1.0)]
                if not kids:
                    blob(d, where_of[i], False)
                elif len(kids) > 1:  # outlines sharing strokes: touching parts (or pockets)
                    touching.append(len(kids))
                for h in tree.children(d):
                    if tree.area[h] >= max(min_px, 1.0):
                        out.append(int(h))
            return out
        out = []
        for d in tree.children(i):
            if tree.area[d] >= max(min_px, 1.0):
                out.append(int(d))
            else:
                blob(d, where_of[i], False)
        return out

    where_of: dict[int, str] = {}
    merged: set[int] = set()
    touching: list[int] = []

    def walk(i: int, depth: int) -> None:
        # i: a part contour (light region in a line drawing, dark outer in a filled plan)
        region = Region(index=i, kind="part", contour=tree.contours[i], depth=depth,
                        area_px=area_of(i, line), offset_px=offset(line))
        parts.append(region)
        where_of[i] = "part"
        hole_ids: list[int] = []
        if line:
            hole_ids = regions_inside(i)
        else:
            for h in tree.children(i):
                if tree.area[h] >= max(min_px, 1.0):
                    hole_ids.append(int(h))
                else:  # a light speck: not a hole, but not material either
                    blob(int(h), "part", True)
                    region.area_px -= area_of(int(h), True)
        for h in hole_ids:
            hole = Region(index=h, kind="hole", contour=tree.contours[h], depth=depth + 1,
                          area_px=area_of(h, True), offset_px=offset(True))
            region.holes.append(hole)
            where_of[h] = "hole"
            for p in regions_inside(h):
                walk(p, depth + 2)

    frame = False
    sheet = None
    if sheet_i is not None:
        where_of[sheet_i] = "sheet"
        sheet = Region(index=sheet_i, kind="sheet", contour=tree.contours[sheet_i], depth=0,
                       area_px=area_of(sheet_i, True), offset_px=offset(True))
        frame = not line
        top = regions_inside(sheet_i)
        if line:  # parts whose outlines merged with the sheet's stroke (1-2 mm from the edge)
            edge = edge_regions(tree, sheet_i, max(min_px, 1.0))
            merged.update(edge)
            top += edge
            for h in edge:
                where_of[h] = "sheet"
            if edge:
                sheet.area_px = enclosed_area(tree.contours[tree.parent[sheet_i]], stroke)
                sheet.merged_px = len(edge)
        # everything outside the sheet: blobs
        outside = [i for i in range(len(tree.contours)) if tree.parent[i] < 0]
        for i in outside:
            if i != tree.parent[sheet_i]:
                blob(i, "outside", False)
    else:
        where_of[-1] = "sheet"
        if line:
            top = regions_inside(-1)
        else:
            top = []
            for d in tree.children(-1):
                if _touches_border(tree.contours[d], shape):
                    blob(int(d), "outside", False)
                elif tree.area[d] >= max(min_px, 1.0):
                    top.append(int(d))
                else:
                    blob(int(d), "sheet", False)
    for p in top:
        walk(p, 1)
    return Segmentation(style=style_, levels=levels, shape=shape, sheet=sheet, parts=parts,
                        blobs=blobs, stroke_px=stroke, frame=frame, sheet_is_page=sheet is None,
                        touching_regions=sum(touching))


