"""DXF entities to flat pieces: blocks expanded, curves flattened (the first stage of
:func:`nesting.read.dxf.read_dxf`).

INSERTs (and MINSERT arrays) are expanded recursively into virtual entities with their
effective layer; each supported entity becomes a :class:`nesting.read.curves.Flat` (lines,
arcs, ellipses, splines) or a :class:`_Raw` polyline with bulges (polylines and circles,
flattened later in one batch), with whether it is closed.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from nesting.errors import InputError
from nesting.read import curves


def _entities(layout: Iterable[Any], depth: int = 0, parent_layer: str | None = None,
              problems: list[Any] | None = None) -> Iterator[tuple[Any, str]]:
    """Yield (entity, effective layer) with INSERTs expanded recursively (virtual entities).

    A block that cannot be expanded is reported in ``problems`` (code ``bad_entity``).
    """
    from nesting.plan import Problem

    for e in layout:
        layer = e.dxf.get("layer", "0")
        if parent_layer is not None and layer == "0":
            layer = parent_layer
        if e.dxftype() == "INSERT":
            if depth > 32:
                raise InputError(f"block {e.dxf.name}: nested more than 32 levels deep")
            try:
                if e.mcount > 1:  # MINSERT: a rows x columns array of the block
                    subs = [v for single in e.multi_insert() for v in single.virtual_entities()]
                else:
                    subs = list(e.virtual_entities())
            except Exception as exc:  # a broken block definition or transformation
                if problems is not None:
                    problems.append(Problem(code="bad_entity", where=_where(e),
                                            message=f"cannot expand the block: "
                                                    f"{type(exc).__name__}: {exc}"))
                continue
            yield from _entities(subs, depth + 1, layer, problems)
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
