"""Read a nesting plan from a DXF file (ezdxf), exactly.

Entities: LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE (with bulges), POLYLINE (2D and 3D, R12
too), SPLINE, and INSERT of blocks (also MINSERT arrays; nested, scaled, rotated, mirrored;
non-uniformly scaled arcs become ellipses). TEXT, MTEXT, ATTRIB, DIMENSION, LEADER, POINT
and HATCH are left out and counted; other entities are reported as ``unsupported_entity``.

Curves are flattened to the chordal tolerance ``chord_tolerance_mm`` (default 0.001 mm) and
the exact area between each chord and its arc is added back (:mod:`nesting.read.curves`), so areas
are exact for circular and elliptic arcs (spline areas to fourth order in the chord length,
far below 1e-6 relative at the default tolerance) whatever the tolerance.

Loose pieces (lines, arcs, open polylines) are chained into closed contours when their ends
are within ``join_tolerance_mm`` (default 0.01 mm). Chains that do not close are reported
with the coordinates of their gap and excluded (``open_loops="exclude"``, the default) or
closed by a straight segment (``open_loops="close"``). Pieces drawn twice (same ends and
length within the join tolerance) are removed and counted.

Units: from ``$INSUNITS`` -- 4 mm, 5 cm, 6 m, 1 inch (converted, and noted). A drawing
without units (``$INSUNITS`` 0 or missing) needs ``units=``; a ``units=`` that contradicts
``$INSUNITS`` is refused. Nothing is guessed.

A damaged file is read again with ``ezdxf.recover``; what it fixed is listed in the plan's
problems (code ``recovered``).
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from nesting.errors import InputError, UnitsError
from nesting.plan import Ignored, Plan, Problem
from nesting.read import curves
from nesting.regions import Loop, classify

log = logging.getLogger(__name__)

UNITS_MM = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}
OPEN_LOOP_CHOICES = ("exclude", "close")
INSUNITS_NAMES = {0: "unitless", 1: "inch", 2: "feet", 3: "miles", 4: "mm", 5: "cm", 6: "m",
                  7: "km", 8: "microinches", 9: "mils", 10: "yards", 13: "microns"}
_INSUNITS_SUPPORTED = {1: "inch", 4: "mm", 5: "cm", 6: "m"}
_TEXT_TYPES = {"TEXT", "MTEXT", "ATTRIB", "ATTDEF", "DIMENSION", "LEADER", "MLEADER", "POINT",
               "HATCH"}
_OPEN_TYPES = {"LINE", "ARC"}


@dataclass(frozen=True, kw_only=True, eq=False)
class _Piece:
    flat: curves.Flat
    layer: str
    where: str


def _units_factor(doc: Any, units: str | None, source: str) -> tuple[float, str, list[Problem]]:
    problems: list[Problem] = []
    if units is not None and units not in UNITS_MM:
        raise UnitsError(f"--units: expected one of {', '.join(UNITS_MM)}, got {units!r}")
    code = int(doc.header.get("$INSUNITS", 0) or 0)
    if code == 0:
        if units is None:
            raise UnitsError(f"{source}: the drawing has no units ($INSUNITS = 0); give them "
                             f"with --units ({', '.join(UNITS_MM)})")
        return UNITS_MM[units], units, problems
    name = _INSUNITS_SUPPORTED.get(code)
    if name is None:
        raise UnitsError(f"{source}: $INSUNITS = {code} ({INSUNITS_NAMES.get(code, 'unknown')}) "
                         f"is not supported; expected {', '.join(UNITS_MM)}")
    if units is not None and units != name:
        raise UnitsError(f"{source}: --units {units} contradicts $INSUNITS = {code} ({name})")
    if name != "mm":
        problems.append(Problem(code="units_converted",
                                message=f"coordinates converted from {name} to mm "
                                        f"($INSUNITS = {code})"))
    return UNITS_MM[name], name, problems


def _load(path: str) -> tuple[Any, list[Problem]]:
    import ezdxf
    from ezdxf import recover

    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    try:
        doc = ezdxf.readfile(path)
        return doc, []
    except OSError as exc:
        raise InputError(f"{path}: not a readable DXF file ({exc})") from exc
    except ezdxf.DXFStructureError as exc:
        log.info("%s: %s; reading again with ezdxf.recover", path, exc)
    except UnicodeDecodeError as exc:
        log.info("%s: %s; reading again with ezdxf.recover", path, exc)
    try:
        doc, auditor = recover.readfile(path)
    except ezdxf.DXFStructureError as exc:
        raise InputError(f"{path}: not a readable DXF file ({exc})") from exc
    problems = [Problem(code="recovered", message="the file was damaged; read with ezdxf.recover")]
    for fix in auditor.fixes:
        problems.append(Problem(code="recovered", message=str(fix.message)))
    for err in auditor.errors:
        problems.append(Problem(code="recover_error", message=str(err.message)))
    return doc, problems


def _entities(layout: Iterable[Any], depth: int = 0,
              parent_layer: str | None = None) -> Iterator[tuple[Any, str]]:
    """Yield (entity, effective layer) with INSERTs expanded recursively (virtual entities)."""
    for e in layout:
        layer = e.dxf.get("layer", "0")
        if parent_layer is not None and layer == "0":
            layer = parent_layer
        if e.dxftype() == "INSERT":
            if depth > 32:
                raise InputError(f"block {e.dxf.name}: nested more than 32 levels deep")
            if e.mcount > 1:  # MINSERT: a rows x columns array of the block
                for single in e.multi_insert():
                    yield from _entities(single.virtual_entities(), depth + 1, layer)
            else:
                yield from _entities(e.virtual_entities(), depth + 1, layer)
        else:
            yield e, layer


def _where(e: Any) -> str:
    handle = e.dxf.get("handle", None)
    return f"{e.dxftype()} {handle}" if handle else f"{e.dxftype()} (in block)"


def _xy(v: Any) -> tuple[float, float]:
    return (float(v[0]), float(v[1]))


def _planar(e: Any) -> bool:
    ext = e.dxf.get("extrusion", (0.0, 0.0, 1.0))
    return abs(ext[0]) < 1e-9 and abs(ext[1]) < 1e-9


def _join(pieces: list[curves.Flat]) -> curves.Flat:
    pts = np.vstack([pieces[0].points] + [p.points[1:] for p in pieces[1:]])
    corr = math.fsum(p.area_correction_mm2 for p in pieces)
    return curves.Flat(points=pts, area_correction_mm2=corr,
                       length_mm=math.fsum(p.length_mm for p in pieces))


def _flatten(e: Any, tol: float) -> tuple[curves.Flat | _Raw, bool] | None:
    """(flat piece, closed) for a supported entity; None for a degenerate one.

    Polylines and circles come back as :class:`_Raw`, flattened later in one batch.
    """
    t = e.dxftype()
    if t == "LINE":
        p0, p1 = _xy(e.dxf.start), _xy(e.dxf.end)
        return (curves.line(p0, p1), False) if p0 != p1 else None
    if t in ("ARC", "CIRCLE"):
        r = float(e.dxf.radius)
        if r <= 0:
            return None
        sign = 1.0 if e.dxf.extrusion[2] >= 0 else -1.0
        center = _xy(e.ocs().to_wcs(e.dxf.center))
        if t == "CIRCLE":
            cx, cy = center
            return _Raw(points=np.array([(cx + r, cy), (cx - r, cy)]),
                        bulges=np.array([1.0, 1.0]), closed=True), True
        sweep = math.radians((e.dxf.end_angle - e.dxf.start_angle) % 360.0) or 2 * math.pi
        sp, ep = _xy(e.start_point), _xy(e.end_point)
        start = math.atan2(sp[1] - center[1], sp[0] - center[0])
        return curves.arc(center, r, start, sign * sweep, tol=tol, endpoints=(sp, ep)), False
    if t == "LWPOLYLINE":
        if e.dxf.extrusion[2] > 0 and tuple(e.dxf.extrusion) == (0.0, 0.0, 1.0):
            xyb = e.get_points("xyb")  # OCS = WCS in XY
            pts = [(float(x), float(y)) for x, y, _ in xyb]
            bulges = [float(b) for _, _, b in xyb]
        else:
            pts = [_xy(v) for v in e.vertices_in_wcs()]
            bulges = [-float(b) for (b,) in e.get_points("b")]  # mirrored OCS (0, 0, -1)
        return _poly(pts, bulges, bool(e.closed), tol)
    if t == "POLYLINE":
        if e.is_poly_face_mesh or e.is_polygon_mesh:
            return None
        pts = [_xy(v) for v in e.points_in_wcs()]
        bulges = [float(v.dxf.get("bulge", 0.0)) if e.is_2d_polyline else 0.0 for v in e.vertices]
        if e.is_2d_polyline and e.dxf.extrusion[2] < 0:
            bulges = [-b for b in bulges]
        return _poly(pts, bulges, bool(e.is_closed), tol)
    if t == "ELLIPSE":
        ext = e.dxf.extrusion
        t0, t1 = float(e.dxf.start_param), float(e.dxf.end_param)
        full = math.isclose((t1 - t0) % (2 * math.pi), 0.0, abs_tol=1e-9)
        if full:
            t1 = t0 + 2 * math.pi
        elif t1 <= t0:
            t1 += 2 * math.pi
        center = _xy(e.dxf.center)
        flat = curves.ellipse(center, _xy(e.dxf.major_axis), float(e.dxf.ratio), t0, t1, tol=tol,
                              ccw=ext[2] >= 0)
        return flat, full
    if t == "SPLINE":
        bs = e.construction_tool()
        knots = np.asarray(bs.knots(), dtype=float)
        tmax = float(bs.max_t)
        breaks = knots[(knots >= 0) & (knots <= tmax)]
        if len(breaks) < 2:
            breaks = np.array([0.0, tmax])

        def point_at(ts: np.ndarray) -> np.ndarray:
            return np.array([_xy(p) for p in bs.points(np.clip(ts, 0.0, tmax))], dtype=float)

        flat = curves.parametric(point_at, breaks, tol=tol)
        p = flat.points
        closed = bool(np.hypot(*(p[-1] - p[0])) <= 1e-9 * max(1.0, np.ptp(p)))
        return flat, closed
    raise AssertionError(t)  # pragma: no cover


@dataclass(frozen=True, kw_only=True, eq=False)
class _Raw:
    """A polyline (or circle) with bulges, flattened later in one batch for all entities."""

    points: np.ndarray
    bulges: np.ndarray
    closed: bool


def _poly(pts: list[tuple[float, float]], bulges: list[float], closed: bool,
          tol: float) -> tuple[_Raw, bool] | None:
    # drop consecutive repeated vertices (keep the bulge of the last)
    clean_p, clean_b = [], []
    for p, b in zip(pts, bulges, strict=True):
        if clean_p and p == clean_p[-1]:
            clean_b[-1] = b
            continue
        clean_p.append(p)
        clean_b.append(b)
    if len(clean_p) > 2 and clean_p[0] == clean_p[-1]:
        clean_p.pop()
        clean_b.pop()
        closed = True
    if len(clean_p) < 2:
        return None
    return _Raw(points=np.array(clean_p), bulges=np.array(clean_b), closed=closed), closed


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
    branch = [n for n, ks in incident.items() if len(ks) > 2]
    for n in branch[:20]:
        x, y = grid.points[n]
        problems.append(Problem(code="branch_point",
                                message=f"{len(incident[n])} pieces meet at one point; "
                                        "chained in drawing order", where=f"x={x:.4f} y={y:.4f}"))
    used = [False] * len(kept)
    loops: list[Loop] = []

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
        a0, b0 = ends[k0]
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
        if not closes:
            gap = math.hypot(p_end[0] - p_start[0], p_end[1] - p_start[1])
            msg = (f"open contour: gap of {gap:.4f} mm between x={p_end[0]:.4f} y={p_end[1]:.4f} "
                   f"and x={p_start[0]:.4f} y={p_start[1]:.4f}")
            if open_loops == "close" and len(seq) >= 1:
                flats.append(curves.line(p_end, p_start))
                problems.append(Problem(code="gap_closed", message=msg + "; closed by a line",
                                        where=where))
            else:
                problems.append(Problem(code="open_loop", message=msg + "; excluded", where=where))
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
    counts = np.array([len(r) for r in rings])
    coords = np.vstack(rings)
    ring_of = np.repeat(np.arange(len(rings)), counts)
    first = np.cumsum(counts) - counts
    rel = coords - coords[first][ring_of]
    cross = rel[:-1, 0] * rel[1:, 1] - rel[1:, 0] * rel[:-1, 1]
    cross[ring_of[:-1] != ring_of[1:]] = 0.0  # the closing term vanishes about the first point
    signed = np.bincount(ring_of[:-1], weights=cross, minlength=len(rings)) * 0.5
    signed += np.array([f.area_correction_mm2 for f, *_ in pending])
    ok = (counts >= 3) & (signed != 0)
    loops: list[Loop] = []
    polys = np.full(len(rings), None, dtype=object)
    if ok.any():
        sel = np.flatnonzero(ok)
        keep = ok[ring_of]
        lr = shapely.linearrings(coords[keep], indices=ring_of[keep])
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


def read_dxf(path: str | os.PathLike, *, units: str | None = None,
             sheet_size: tuple[float, float] | None = None, sheet_layer: str | None = None,
             part_layers: Iterable[str] | None = None, ignore_layers: Iterable[str] | None = None,
             chord_tolerance_mm: float = curves.DEFAULT_CHORD_TOLERANCE_MM,
             join_tolerance_mm: float = 0.01, open_loops: str = "exclude") -> Plan:
    """Read a nesting plan from a DXF file.

    Parameters
    ----------
    path : path-like
    units : {"mm", "cm", "m", "inch"} or None
        Drawing units when ``$INSUNITS`` is 0 (must agree with it otherwise).
    sheet_size : (width_mm, height_mm) or None
        Sheet size when the drawing has no sheet outline (see :mod:`nesting.regions`).
    sheet_layer, part_layers, ignore_layers
        Classification by layers (see :func:`nesting.regions.classify`).
    chord_tolerance_mm : float
        Chordal tolerance for flattening arcs, ellipses and splines (mm).
    join_tolerance_mm : float
        Largest distance between piece ends that are chained (mm).
    open_loops : {"exclude", "close"}
        What to do with chains that do not close.

    Returns
    -------
    Plan
        ``kind="dxf"``, in mm, with exact areas (``*_measured``) on parts and sheet.

    Raises
    ------
    InputError
        Unreadable file, no sheet, parts off the sheet. ``UnitsError`` for missing or
        contradicting units.

    Example
    -------
    >>> from metro.resources import data_path
    >>> plan = read_dxf(data_path("samples/thesis-like.dxf"))
    >>> len(plan.parts), plan.sheet.width_mm, plan.sheet.height_mm
    (7, 600.0, 400.0)
    """
    if open_loops not in OPEN_LOOP_CHOICES:
        raise InputError(f"open_loops: expected one of {', '.join(OPEN_LOOP_CHOICES)}, "
                         f"got {open_loops!r}")
    if not (join_tolerance_mm > 0):
        raise InputError(f"join tolerance: expected a number > 0 mm, got {join_tolerance_mm!r}")
    source = os.fspath(path)
    doc, problems = _load(source)
    factor, unit_name, unit_problems = _units_factor(doc, units, source)
    problems += unit_problems
    tol = chord_tolerance_mm / factor  # flatten in drawing units, then scale
    ignore = {s.upper() for s in ignore_layers} if ignore_layers else set()
    ignored: list[Ignored] = []
    pending: list[tuple[curves.Flat, str, str, bool]] = []
    raws: list[tuple[_Raw, str, str, bool]] = []
    open_pieces: list[_Piece] = []
    unsupported: dict[str, int] = {}
    ignored_layer: dict[str, int] = {}
    text_count = 0
    for e, layer in _entities(doc.modelspace()):
        t = e.dxftype()
        if layer.upper() in ignore:
            ignored_layer[layer] = ignored_layer.get(layer, 0) + 1
            continue
        if t in _TEXT_TYPES:
            text_count += 1
            try:
                ins = _xy(e.dxf.insert) if e.dxf.hasattr("insert") else (0.0, 0.0)
            except (AttributeError, TypeError):
                ins = (0.0, 0.0)
            ignored.append(Ignored(kind="text", x_mm=ins[0] * factor, y_mm=ins[1] * factor,
                                   detail=f"{t} on layer {layer}"))
            continue
        if t not in {"LINE", "ARC", "CIRCLE", "ELLIPSE", "LWPOLYLINE", "POLYLINE", "SPLINE"}:
            unsupported[t] = unsupported.get(t, 0) + 1
            continue
        if not _planar(e) and t not in ("LINE", "POLYLINE", "SPLINE", "ELLIPSE"):
            problems.append(Problem(code="not_planar", message="entity not in the XY plane; "
                                    "left out", where=_where(e)))
            continue
        try:
            res = _flatten(e, tol)
        except (ValueError, ZeroDivisionError, IndexError) as exc:
            problems.append(Problem(code="bad_entity", message=f"cannot use entity: {exc}",
                                    where=_where(e)))
            continue
        if res is None:
            problems.append(Problem(code="degenerate", message="entity without length; left out",
                                    where=_where(e)))
            continue
        flat, closed = res
        if isinstance(flat, _Raw):
            raws.append((flat, layer, _where(e), t == "CIRCLE"))
            continue
        if factor != 1.0:
            flat = curves.Flat(points=flat.points * factor,
                               area_correction_mm2=flat.area_correction_mm2 * factor * factor,
                               length_mm=flat.length_mm * factor)
        if closed:
            pending.append((flat, layer, _where(e), t == "ELLIPSE"))
        else:
            open_pieces.append(_Piece(flat=flat, layer=layer, where=_where(e)))
    flats = curves.bulge_polylines([(r.points * factor, r.bulges, r.closed) for r, *_ in raws],
                                   tol=chord_tolerance_mm)
    for flat, (raw, layer, where, is_circle) in zip(flats, raws, strict=True):
        if raw.closed:
            pending.append((flat, layer, where, is_circle))
        else:
            open_pieces.append(_Piece(flat=flat, layer=layer, where=where))
    for t, n in sorted(unsupported.items()):
        problems.append(Problem(code="unsupported_entity", message=f"{n} {t} entit"
                                f"{'y' if n == 1 else 'ies'} not supported; left out"))
    for lay, n in sorted(ignored_layer.items()):
        problems.append(Problem(code="layer_ignored",
                                message=f"{n} entit{'y' if n == 1 else 'ies'} on ignored layer "
                                        f"{lay}"))
    if text_count:
        log.info("%s: %d text/dimension entities left out", source, text_count)
    closed_loops = _loops_from(pending, problems)
    closed_loops += _chain(open_pieces, join_tolerance_mm, open_loops, problems, ignored)
    cls = classify(closed_loops, sheet_size=sheet_size, sheet_layer=sheet_layer,
                   part_layers=part_layers, ignore_layers=None, source=source)
    layers = sorted({lp.layer or "0" for lp in closed_loops})
    return Plan(sheet=cls.sheet, parts=cls.parts, source=source, kind="dxf",
                ignored=tuple(ignored) + cls.ignored, problems=tuple(problems) + cls.problems,
                source_units=unit_name, chord_tolerance_mm=chord_tolerance_mm,
                info={"dxf_version": doc.dxfversion, "layers": layers,
                      "join_tolerance_mm": join_tolerance_mm, "open_loops": open_loops})
