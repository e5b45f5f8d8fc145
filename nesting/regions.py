"""Classification of closed contours into sheet, parts and holes.

By containment depth (even-odd): the outermost contour is the sheet (depth 0, unless the
sheet comes from ``--sheet WxH``), contours directly inside it are parts (depth 1), contours
inside a part are its holes (depth 2), contours inside a hole are parts again (depth 3), and
so on. A part lying inside another part's hole is a part of its own.

By layers when the user names them: ``sheet_layer`` (the largest closed contour on it is the
sheet), ``part_layers`` (only contours on these layers are parts or holes, with the even-odd
rule inside the sheet), ``ignore_layers`` (left out, counted as ignored).

Sheet from an option: when ``sheet_size`` is given and the drawing has one outermost contour
whose bounding box is that size (within ``size_tolerance_mm``), that contour is the sheet;
otherwise every outermost contour is a part and the sheet is the ``W x H`` rectangle placed at
the lower-left corner of the parts' bounding box (the plan must fit in it).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from nesting.edge import DEFAULT_EDGE_TOLERANCE_MM, clip_to_sheet, is_rectangle
from nesting.errors import InputError
from nesting.loop import Loop
from nesting.plan import Ignored, Part, Problem, Sheet, reading_order


@dataclass(frozen=True, kw_only=True, eq=False)
class Classification:
    """Result of :func:`classify`: the sheet, the parts and what was left out."""

    sheet: Sheet
    parts: tuple[Part, ...]
    ignored: tuple[Ignored, ...]
    problems: tuple[Problem, ...]


def _layer_set(layers: Iterable[str] | None) -> set[str] | None:
    if layers is None:
        return None
    return {s.upper() for s in layers}


def _ignored(kind: str, loop: Loop, detail: str) -> Ignored:
    c = loop.polygon.centroid
    return Ignored(kind=kind, x_mm=float(c.x), y_mm=float(c.y), area_mm2=loop.area, detail=detail)


def _dedupe(loops: list[Loop], tol: float) -> tuple[list[Loop], int]:
    """Drop contours that repeat another (same bounding box and area within ``tol``)."""
    seen: dict[tuple, int] = {}
    keep = []
    dup = 0
    q = max(tol, 1e-9)
    if not loops:
        return keep, 0
    bounds = np.round(shapely.bounds(np.array([lp.polygon for lp in loops], dtype=object)) / q)
    for loop, b in zip(loops, bounds.tolist(), strict=True):
        key = (*b, f"{loop.area:.9g}")
        if key in seen:
            dup += 1
            continue
        seen[key] = 1
        keep.append(loop)
    return keep, dup


def _depths(polys: Sequence[Polygon], areas: np.ndarray) -> tuple[np.ndarray, np.ndarray, set]:
    """Containment depth and parent index of each polygon, and pairs of crossing contours.

    Candidate pairs come from an STRtree (bounding boxes); a contour lies inside a larger one
    when an interior point of it (``point_on_surface``) does -- exact for contours that do
    not cross, and robust when they touch. Pairs whose boxes overlap without containment
    are tested for crossing (``overlaps``).
    """
    n = len(polys)
    parent = np.full(n, -1)
    depth = np.zeros(n, dtype=int)
    if n == 0:
        return depth, parent, set()
    arr = np.empty(n, dtype=object)
    arr[:] = list(polys)
    bounds = shapely.bounds(arr)
    tree = shapely.STRtree(arr)
    a, b = tree.query(arr)  # bounding boxes intersect
    keep = a != b
    a, b = a[keep], b[keep]
    # candidate "a inside b": b larger and b's box covers a's box
    box_in = ((bounds[b, 0] <= bounds[a, 0]) & (bounds[b, 1] <= bounds[a, 1])
              & (bounds[b, 2] >= bounds[a, 2]) & (bounds[b, 3] >= bounds[a, 3])
              & (areas[b] > areas[a]))
    ia, ib = a[box_in], b[box_in]
    shapely.prepare(arr)
    inside = np.zeros(len(ia), dtype=bool)
    if len(ia):
        rep = shapely.get_coordinates(shapely.point_on_surface(arr))
        inside = shapely.contains_xy(arr[ib], rep[ia, 0], rep[ia, 1])
    ia, ib = ia[inside], ib[inside]
    np.add.at(depth, ia, 1)
    # the parent is the smallest container
    order = np.lexsort((areas[ib], ia))
    ia_s, ib_s = ia[order], ib[order]
    first = np.ones(len(ia_s), dtype=bool)
    first[1:] = ia_s[1:] != ia_s[:-1]
    parent[ia_s[first]] = ib_s[first]
    # crossing: boxes overlap, neither contains the other
    contained = set(zip(ia.tolist(), ib.tolist(), strict=True))
    other = [(i, j) for i, j in zip(a.tolist(), b.tolist(), strict=True)
             if i < j and (i, j) not in contained and (j, i) not in contained]
    crossing = set()
    if other:
        oi = np.array([p[0] for p in other])
        oj = np.array([p[1] for p in other])
        hit = shapely.overlaps(arr[oi], arr[oj])
        crossing = {(int(i), int(j)) for i, j in zip(oi[hit], oj[hit], strict=True)}
    return depth, parent, crossing


def classify(loops: Sequence[Loop], *, sheet_size: tuple[float, float] | None = None,
             sheet_layer: str | None = None, part_layers: Iterable[str] | None = None,
             ignore_layers: Iterable[str] | None = None, size_tolerance_mm: float = 0.5,
             duplicate_tolerance_mm: float = 1e-6,
             edge_tolerance_mm: float = DEFAULT_EDGE_TOLERANCE_MM,
             source: str = "plan") -> Classification:
    """Sort closed contours into the sheet, parts (with their holes) and ignored ones.

    Parameters
    ----------
    loops : sequence of Loop
    sheet_size : (width_mm, height_mm) or None
        Sheet size given by the user (``--sheet WxH``).
    sheet_layer, part_layers, ignore_layers
        Layer names (case-insensitive), see the module docstring.
    size_tolerance_mm : float
        How close an outermost contour's bounding box must be to ``sheet_size`` to be taken
        as the drawn sheet outline.
    duplicate_tolerance_mm : float
        Contours with the same bounding box and area within this are drawn twice; one is kept.
    edge_tolerance_mm : float
        A part reaching at most this far over the sheet edge is clipped to the sheet and
        reported (``over_sheet_edge``, :mod:`nesting.edge`).
    source : str
        File name for messages.

    Returns
    -------
    Classification

    Raises
    ------
    InputError
        No sheet can be found (several outermost contours and no ``sheet_size``), the sheet
        layer has no closed contour, or the parts do not fit on the given sheet.
    """
    problems: list[Problem] = []
    ignored: list[Ignored] = []
    ign = _layer_set(ignore_layers)
    parts_l = _layer_set(part_layers)
    sheet_l = sheet_layer.upper() if sheet_layer else None
    pool: list[Loop] = []
    sheet_candidates: list[Loop] = []
    for loop in loops:
        lay = (loop.layer or "").upper()
        if sheet_l is not None and lay == sheet_l:
            sheet_candidates.append(loop)
        elif ign is not None and lay in ign:
            ignored.append(_ignored("layer", loop, f"layer {loop.layer}"))
        elif parts_l is not None and lay not in parts_l:
            ignored.append(_ignored("layer", loop, f"layer {loop.layer} not in --part-layers"))
        else:
            pool.append(loop)
    pool, dup = _dedupe(pool, duplicate_tolerance_mm)
    if dup:
        problems.append(Problem(code="duplicate_contour_removed",
                                message=f"{dup} closed contour(s) drawn twice; one copy kept"))

    sheet: Sheet | None = None
    if sheet_l is not None:
        if not sheet_candidates:
            raise InputError(f"{source}: no closed contour on sheet layer {sheet_layer!r}")
        sheet_candidates.sort(key=lambda lp: -lp.area)
        s_loop = sheet_candidates[0]
        for extra in sheet_candidates[1:]:
            ignored.append(_ignored("layer", extra, f"extra contour on sheet layer {sheet_layer}"))
        sheet = Sheet(outline=s_loop.polygon, source="layer", area_mm2_measured=s_loop.area_mm2)
        clipped, edge_problems, on_sheet = clip_to_sheet(pool, s_loop.polygon,
                                                         tolerance_mm=edge_tolerance_mm)
        problems += edge_problems
        for loop, ok in zip(clipped, on_sheet, strict=True):
            if not ok:
                ignored.append(_ignored("outside_sheet", loop, "not inside the sheet outline"))
        pool = [loop for loop, ok in zip(clipped, on_sheet, strict=True) if ok]
    elif pool:
        # the drawn sheet: the largest contour, a rectangle (of the --sheet size when given)
        big = max(pool, key=lambda lp: lp.area)
        bx = big.polygon.bounds
        if sheet_size is not None:
            fits = (abs(bx[2] - bx[0] - sheet_size[0]) <= size_tolerance_mm
                    and abs(bx[3] - bx[1] - sheet_size[1]) <= size_tolerance_mm)
        else:
            fits = is_rectangle(big.polygon)
        if fits:
            pool, edge_problems, _ = clip_to_sheet(pool, big.polygon, skip=big,
                                                   tolerance_mm=edge_tolerance_mm)
            problems += edge_problems

    polys = [lp.polygon for lp in pool]
    areas = np.array([lp.area for lp in pool], dtype=float)
    depth, parent, crossing = _depths(polys, areas)
    for i, j in sorted(crossing):
        shared = polys[i].intersection(polys[j])
        c = shared.representative_point()
        where = f"x={c.x:.3f} y={c.y:.3f} ({pool[i].where}; {pool[j].where})"
        problems.append(Problem(code="overlap", where=where, message=(
            f"two contours cross each other, sharing {shared.area:.4f} mm² (material of "
            "overlapping parts is counted once)")))

    offset = 0  # depth of the first part level
    if sheet is None:
        top = np.flatnonzero(depth == 0)
        if sheet_size is not None:
            w, h = sheet_size
            if len(top) == 1:
                b = polys[top[0]].bounds
                if (abs(b[2] - b[0] - w) <= size_tolerance_mm
                        and abs(b[3] - b[1] - h) <= size_tolerance_mm):
                    sheet = Sheet(outline=polys[top[0]], source="outline", width_mm=float(w),
                                  height_mm=float(h), area_mm2_measured=pool[top[0]].area_mm2)
                    offset = 1
                elif polys[top[0]].equals(shapely.envelope(polys[top[0]])) and (depth > 0).any():
                    problems.append(Problem(
                        code="sheet_size_mismatch",
                        message=f"the outermost contour is a {b[2] - b[0]:g} x {b[3] - b[1]:g} mm "
                                f"rectangle, not --sheet {w:g}x{h:g}; it is taken as a part "
                                "(if it is the sheet outline, check --sheet)",
                        where=pool[top[0]].where))
            if sheet is None:
                if not pool:
                    raise InputError(f"{source}: no closed contours found")
                minx, miny, maxx, maxy = shapely.total_bounds(np.array(polys, dtype=object))
                if maxx - minx > w + size_tolerance_mm or maxy - miny > h + size_tolerance_mm:
                    raise InputError(
                        f"{source}: the parts span {maxx - minx:.3f} x {maxy - miny:.3f} mm, "
                        f"more than the sheet --sheet {w:g}x{h:g}")
                sheet = Sheet.rectangle(float(w), float(h), origin=(float(minx), float(miny)))
                pool, edge_problems, _ = clip_to_sheet(pool, sheet.outline,
                                                       tolerance_mm=edge_tolerance_mm)
                problems += edge_problems
                polys = [lp.polygon for lp in pool]
        else:
            if len(top) == 0:
                raise InputError(f"{source}: no closed contours found")
            if len(top) > 1:
                raise InputError(
                    f"{source}: no sheet outline: {len(top)} outermost contours; give the sheet "
                    "size with --sheet WxH or its layer with --sheet-layer")
            s_loop = pool[top[0]]
            inner = int((depth > 0).sum())
            if inner == 0:
                raise InputError(
                    f"{source}: one closed outline ({s_loop.where or 'the drawing'}) and nothing "
                    "inside it: it is a part, not a sheet; give the sheet size with --sheet WxH")
            if not is_rectangle(s_loop.polygon):
                raise InputError(
                    f"{source}: the outermost contour ({s_loop.where or 'one outline'}) is not a "
                    f"rectangle, so it is a part with {inner} contour(s) inside, not the sheet; "
                    "give the sheet size with --sheet WxH or its layer with --sheet-layer")
            sheet = Sheet(outline=s_loop.polygon, source="outline",
                          area_mm2_measured=s_loop.area_mm2)
            offset = 1

    rel = depth - offset
    part_idx = [i for i in range(len(pool)) if rel[i] >= 0 and rel[i] % 2 == 0]
    holes_of: dict[int, list[int]] = {i: [] for i in part_idx}
    for i in range(len(pool)):
        if rel[i] >= 1 and rel[i] % 2 == 1 and parent[i] in holes_of:
            holes_of[int(parent[i])].append(i)
    order = reading_order([polys[i] for i in part_idx])
    parts = []
    for new_id, k in enumerate(order, start=1):
        i = part_idx[k]
        hs = holes_of[i]
        outer = pool[i]
        exact = outer.area_mm2 is not None or any(pool[j].area_mm2 is not None for j in hs)
        length = outer.length + math.fsum(pool[j].length for j in hs)
        parts.append(Part(
            id=new_id, outer=outer.polygon, holes=tuple(polys[j] for j in hs),
            depth=int(rel[i]) + 1, layer=outer.layer,
            outer_area_mm2_measured=outer.area if exact else None,
            hole_areas_mm2_measured=tuple(pool[j].area for j in hs) if exact else None,
            perimeter_mm_measured=length if (exact or outer.length_mm is not None) else None,
        ))
    return Classification(sheet=sheet, parts=tuple(parts), ignored=tuple(ignored),
                          problems=tuple(problems))
