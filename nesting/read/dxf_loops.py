"""Closed contours from flat DXF pieces: loose pieces chained, polygons built and validated.

Open pieces (lines, arcs, open polylines) are chained through ends shared within the join
tolerance (endpoint snapping on a grid), pieces drawn twice are removed, chains that do not
close are excluded or closed by a line; closed flats become :class:`nesting.regions.Loop`
with their exact areas (the second stage of :func:`nesting.read.dxf.read_dxf`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon

from nesting.loop import Loop
from nesting.plan import Ignored, Problem
from nesting.read import curves
from nesting.read.dxf_entities import _xy
from nesting.read.dxf_faces import face_loops, split_branched


@dataclass(frozen=True, kw_only=True, eq=False)
class _Piece:
    flat: curves.Flat
    layer: str
    where: str


def _join(pieces: list[curves.Flat]) -> curves.Flat:
    pts = np.vstack([pieces[0].points] + [p.points[1:] for p in pieces[1:]])
    corr = math.fsum(p.area_correction_mm2 for p in pieces)
    return curves.Flat(points=pts, area_correction_mm2=corr,
                       length_mm=math.fsum(p.length_mm for p in pieces))


class _Grid:
    """Endpoint snapping on a grid of cell ``tol``: points within ``tol`` share a node."""

    def __init__(self, tol: float) -> None:
        self.tol = tol
        self.cells: dict[tuple[int, int], list[int]] = {}
        self.points: list[tuple[float, float]] = []

    def node(self, p: tuple[float, float]) -> int:
        cx, cy = math.floor(p[0] / self.tol), math.floor(p[1] / self.tol)
        best, best_d = -1, self.tol
        for i in (cx - 1, cx, cx + 1):
            for j in (cy - 1, cy, cy + 1):
                for k in self.cells.get((i, j), ()):
                    q = self.points[k]
                    d = math.hypot(p[0] - q[0], p[1] - q[1])
                    if d <= best_d:
                        best, best_d = k, d
        if best >= 0:
            return best
        self.points.append(p)
        self.cells.setdefault((cx, cy), []).append(len(self.points) - 1)
        return len(self.points) - 1


def _chain(pieces: list[_Piece], tol: float, open_loops: str,
           problems: list[Problem], ignored: list[Ignored]) -> list[Loop]:
    """Chain open pieces into closed loops through shared endpoints."""
    grid = _Grid(tol)
    ends = []
    seen: dict[tuple, int] = {}
    kept: list[_Piece] = []
    dup = 0
    for pc in pieces:
        a = grid.node(_xy(pc.flat.points[0]))
        b = grid.node(_xy(pc.flat.points[-1]))
        mid = pc.flat.points.mean(axis=0)  # the same for a piece drawn backwards
        key = (min(a, b), max(a, b), round(pc.flat.length_mm / tol),
               round(float(mid[0]) / tol), round(float(mid[1]) / tol))
        if key in seen:
            dup += 1
            continue
        seen[key] = 1
        kept.append(pc)
        ends.append((a, b))
    if dup:
        problems.append(Problem(code="duplicate_removed",
                                message=f"{dup} duplicate piece(s) (lines or arcs drawn twice) "
                                        "removed"))
    incident: dict[int, list[int]] = {}
    for k, (a, b) in enumerate(ends):
        incident.setdefault(a, []).append(k)
        incident.setdefault(b, []).append(k)
    used = [False] * len(kept)
    loops: list[Loop] = []
    branched = split_branched(ends) if ends else np.zeros(0, dtype=bool)
    if branched.any():  # shared edges: faces of the arrangement, not chains
        sel = np.flatnonzero(branched)
        paths = []
        for k in sel.tolist():
            pts = kept[k].flat.points.copy()
            pts[0], pts[-1] = grid.points[ends[k][0]], grid.points[ends[k][1]]
            paths.append(pts)
            used[k] = True
        where = ", ".join(kept[k].where for k in sel[:3].tolist()) + (" ..." if len(sel) > 3
                                                                       else "")
        loops += face_loops(paths, kept[sel[0]].layer, where, tol=tol, problems=problems)

    def walk(start_piece: int, start_node: int) -> tuple[list[tuple[int, bool]], int]:
        """Follow pieces from start_node; list of (piece, reversed) and the end node."""
        seq = []
        node = start_node
        k = start_piece
        while True:
            used[k] = True
            a, b = ends[k]
            rev = a != node
            seq.append((k, rev))
            node = a if rev else b
            nxt = [j for j in incident[node] if not used[j]]
            if not nxt:
                return seq, node
            k = nxt[0]

    for k0 in range(len(kept)):
        if used[k0]:
            continue
        a0, _ = ends[k0]
        seq, end = walk(k0, a0)
        if end != a0:
            # open so far: extend backwards from a0
            back = [j for j in incident[a0] if not used[j]]
            if back:
                seq2, start = walk(back[0], a0)
                seq = [(j, not r) for j, r in reversed(seq2)] + seq
                a0 = start
        flats = [kept[j].flat.reversed() if r else kept[j].flat for j, r in seq]
        layer = kept[seq[0][0]].layer
        where = ", ".join(kept[j].where for j, _ in seq[:3]) + (" ..." if len(seq) > 3 else "")
        p_start = grid.points[a0]
        p_end = _xy(flats[-1].points[-1])
        closes = grid.node(p_end) == a0 if end != a0 else True
        if closes:  # snap: the last point becomes exactly the first (within the join tolerance)
            last = flats[-1]
            pts = last.points.copy()
            pts[-1] = flats[0].points[0]
            flats[-1] = curves.Flat(points=pts, area_correction_mm2=last.area_correction_mm2,
                                    length_mm=last.length_mm)
        if not closes:
            gap = math.hypot(p_end[0] - p_start[0], p_end[1] - p_start[1])
            msg = (f"open contour: gap of {gap:.4f} mm between x={p_end[0]:.4f} y={p_end[1]:.4f} "
                   f"and x={p_start[0]:.4f} y={p_start[1]:.4f}")
            if open_loops == "close" and len(seq) >= 1:
                flats.append(curves.line(p_end, p_start))
                problems.append(Problem(code="gap_closed", message=msg + "; closed by a line",
                                        where=where))
            else:
                problems.append(Problem(code="open_loop", where=where, message=(
                    msg + f"; excluded (--join-tol {_closing_tol(gap):g} would chain it, "
                          "--open-loops close closes it with a line)")))
                ignored.append(Ignored(kind="open_loop", x_mm=p_end[0], y_mm=p_end[1],
                                       detail=f"gap {gap:.4f} mm to x={p_start[0]:.4f} "
                                              f"y={p_start[1]:.4f}"))
                continue
        loop = _loop_from(_join(flats), layer, where)
        if loop is None:
            ignored.append(Ignored(kind="degenerate", x_mm=p_start[0], y_mm=p_start[1],
                                   detail=f"contour without area ({where})"))
        else:
            loops.append(loop)
    return loops


def _closing_tol(gap: float) -> float:
    """A join tolerance that closes ``gap``: 2 % more, rounded up to two significant digits."""
    x = gap * 1.02
    step = 10.0 ** (math.floor(math.log10(x)) - 1) if x > 0 else 1e-9
    return round(math.ceil(x / step) * step, 12)


def _loops_from(pending: list[tuple[curves.Flat, str, str, bool]],
                problems: list[Problem]) -> list[Loop]:
    """Closed flats -> Loops, with the polygons built and validated in one vectorised call."""
    import shapely

    if not pending:
        return []
    rings = []
    for flat, *_ in pending:
        pts = flat.points
        if len(pts) > 1 and pts[0, 0] == pts[-1, 0] and pts[0, 1] == pts[-1, 1]:
            pts = pts[:-1]
        rings.append(pts)
    counts = np.array([len(r) for r in rings])  # each >= 1
    coords = np.vstack(rings)
    ring_of = np.repeat(np.arange(len(rings)), counts)
    stop = np.cumsum(counts)
    first = stop - counts
    # about each ring's first point (x and y apart: contiguous, and no row gathers)
    x = coords[:, 0] - np.repeat(coords[first, 0], counts)
    y = coords[:, 1] - np.repeat(coords[first, 1], counts)
    cross = x[:-1] * y[1:] - x[1:] * y[:-1]
    cross[stop[:-1] - 1] = 0.0  # across two rings; the closing term vanishes about the first point
    signed = np.bincount(ring_of[:-1], weights=cross, minlength=len(rings)) * 0.5
    signed += np.array([f.area_correction_mm2 for f, *_ in pending])
    ok = (counts >= 3) & (signed != 0)
    loops: list[Loop] = []
    polys = np.full(len(rings), None, dtype=object)
    if ok.any():
        sel = np.flatnonzero(ok)
        if len(sel) == len(rings):
            lr = shapely.linearrings(coords, indices=ring_of)
        else:
            keep = ok[ring_of]
            dense = np.cumsum(ok) - 1  # shapely wants the ring indices 0..n-1 without gaps
            lr = shapely.linearrings(coords[keep], indices=dense[ring_of[keep]])
        polys[sel] = shapely.polygons(lr)
        convex = np.array([c for *_, c in pending], dtype=bool)
        check = sel[~convex[sel]]
        if len(check):
            ok[check] &= shapely.is_valid(polys[check])
    for k, (flat, layer, where, _) in enumerate(pending):
        if not ok[k]:
            problems.append(Problem(code="degenerate",
                                    message="closed contour without area or self-crossing; "
                                            "left out", where=where))
            continue
        loops.append(Loop(polygon=polys[k], area_mm2=abs(float(signed[k])),
                          length_mm=flat.length_mm, layer=layer, where=where))
    return loops


def _loop_from(flat: curves.Flat, layer: str, where: str, *, convex: bool = False) -> Loop | None:
    pts = flat.points
    if len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) < 3:
        # two half arcs (a circle as two arcs) still have area through the corrections
        if len(pts) < 2 or flat.area_correction_mm2 == 0:
            return None
    signed = curves.shoelace(pts) + flat.area_correction_mm2
    if signed == 0:
        return None
    if signed < 0:
        pts = pts[::-1]
    poly = Polygon(pts)
    if not convex and not poly.is_valid:  # circles and ellipses are valid by construction
        return None
    return Loop(polygon=poly, area_mm2=abs(signed), length_mm=flat.length_mm, layer=layer,
                where=where)
