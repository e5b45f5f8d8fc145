"""DXF entities to flat pieces: blocks expanded, curves flattened (the first stage of
:func:`nesting.read.dxf.read_dxf`).

INSERTs (and MINSERT arrays) are expanded recursively into virtual entities with their
effective layer; each supported entity becomes a :class:`nesting.read.curves.Flat` (lines,
arcs, ellipses, splines) or a :class:`_Raw` polyline with bulges (polylines and circles,
flattened later in one batch), with whether it is closed.

Limits: the drawing's expanded entity count (MINSERT copies times block contents, nested) is
counted from the block definitions before anything is expanded (:func:`expanded_count`);
coordinates and radii must be finite, within ``MAX_COORDINATE_MM`` and radii at least
``MIN_RADIUS_MM`` (after the unit conversion); a bulge at most ``MAX_BULGE``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from nesting.errors import InputError
from nesting.read import curves

MAX_EXPANDED_ENTITIES = 1_000_000  # entities after INSERT/MINSERT expansion (--max-entities)
MAX_DEPTH = 32  # block nesting levels
MAX_COORDINATE_MM = 1e6  # |coordinate| and radius, after the unit conversion
MIN_RADIUS_MM = 1e-6  # smaller (non-zero) radii are refused
MAX_BULGE = 1e6  # tan(sweep / 4); 1e6 is a full circle but for 4e-6 rad


def expanded_count(doc: Any, layout: Iterable[Any]) -> int:
    """How many entities ``layout`` expands to (INSERTs and MINSERT arrays, nested), from the
    block definitions, each counted once; nothing is expanded.

    Raises InputError (without the file name) for an INSERT of an undefined block and for
    blocks nested more than ``MAX_DEPTH`` levels (a block that contains itself too).
    """
    memo: dict[str, int] = {}

    def block(e: Any, depth: int) -> int:
        name = e.dxf.get("name", "")
        if name in memo:
            return memo[name]
        if depth > MAX_DEPTH:
            raise InputError(f"{_where(e)}: block {name} nested more than {MAX_DEPTH} levels "
                             f"deep")
        definition = doc.blocks.get(name)
        if definition is None:
            raise InputError(f"{_where(e)}: block {name!r} is not defined in the BLOCKS section")
        memo[name] = n = count(definition, depth + 1)
        return n

    def count(entities: Iterable[Any], depth: int) -> int:
        n = 0
        for e in entities:
            if e.dxftype() == "INSERT":
                copies = max(1, int(e.dxf.get("row_count", 1))) * max(
                    1, int(e.dxf.get("column_count", 1)))
                n += copies * block(e, depth) + len(getattr(e, "attribs", ()))
            else:
                n += 1
        return n

    return count(layout, 0)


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
            if depth > MAX_DEPTH:
                raise InputError(f"{_where(e)}: block {e.dxf.name} nested more than "
                                 f"{MAX_DEPTH} levels deep")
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


def _xyz(v: Any) -> tuple[float, ...]:
    return tuple(float(c) for c in v)


def _planar(e: Any) -> bool:
    ext = e.dxf.get("extrusion", (0.0, 0.0, 1.0))
    return abs(ext[0]) < 1e-9 and abs(ext[1]) < 1e-9


def _numbers(values: Any, factor: float, what: str = "coordinate") -> None:
    """Refuse non-finite values and magnitudes over ``MAX_COORDINATE_MM`` (drawing units x
    ``factor`` = mm); InputError without the place (the caller adds it)."""
    a = np.asarray(values, dtype=float).ravel()
    if not np.isfinite(a).all():
        raise InputError(f"{what} {a[~np.isfinite(a)][0]} is not a finite number")
    if a.size and float(np.abs(a).max()) * factor > MAX_COORDINATE_MM:
        raise InputError(f"{what} {float(np.abs(a).max()):g} beyond +/-{MAX_COORDINATE_MM:g} mm "
                         f"(nesting.read.dxf_entities.MAX_COORDINATE_MM)")


def _floats(values: list[float], factor: float, what: str) -> None:
    """:func:`_numbers` for a flat list of Python floats (the same checks and messages,
    without numpy's per-call cost on a few values)."""
    for x in values:
        if not math.isfinite(x):
            raise InputError(f"{what} {x} is not a finite number")
    if values:
        m = max(map(abs, values))
        if m * factor > MAX_COORDINATE_MM:
            raise InputError(f"{what} {m:g} beyond +/-{MAX_COORDINATE_MM:g} mm "
                             f"(nesting.read.dxf_entities.MAX_COORDINATE_MM)")


def _flatten(e: Any, tol: float, factor: float = 1.0) -> tuple[curves.Flat | _Raw, bool] | None:
    """(flat piece, closed) for a supported entity; None for a degenerate one.

    Polylines and circles come back as :class:`_Raw`, flattened later in one batch. Numbers
    out of range (see the module docstring) raise InputError.
    """
    t = e.dxftype()
    if t == "LINE":
        p0, p1 = _xy(e.dxf.start), _xy(e.dxf.end)
        _floats([*p0, *p1], factor, "coordinate")
        return (curves.line(p0, p1), False) if p0 != p1 else None
    if t in ("ARC", "CIRCLE"):
        r = float(e.dxf.radius)
        _floats([r, *_xyz(e.dxf.center)], factor, "radius or centre")
        if t == "ARC":
            _floats([float(e.dxf.start_angle), float(e.dxf.end_angle)], 0.0, "angle")
        if r <= 0:
            return None
        if r * factor < MIN_RADIUS_MM:
            raise InputError(f"radius {r:g} below {MIN_RADIUS_MM:g} mm "
                             f"(nesting.read.dxf_entities.MIN_RADIUS_MM)")
        ext = e.dxf.extrusion
        sign = 1.0 if ext[2] >= 0 else -1.0
        # OCS = WCS for the default extrusion: ezdxf's to_wcs returns the point itself
        center = _xy(e.dxf.center if tuple(ext) == (0.0, 0.0, 1.0) else
                     e.ocs().to_wcs(e.dxf.center))
        if t == "CIRCLE":
            cx, cy = center
            return _Raw(points=np.array([(cx + r, cy), (cx - r, cy)]),
                        bulges=np.array([1.0, 1.0]), closed=True), True
        sweep = math.radians((e.dxf.end_angle - e.dxf.start_angle) % 360.0) or 2 * math.pi
        sp, ep = _xy(e.start_point), _xy(e.end_point)
        start = math.atan2(sp[1] - center[1], sp[0] - center[0])
        return curves.arc(center, r, start, sign * sweep, tol=tol, endpoints=(sp, ep)), False
    if t == "LWPOLYLINE":
        rows = e.lwpoints.values.tolist()  # x, y, start width, end width, bulge (OCS)
        if e.dxf.extrusion[2] > 0 and tuple(e.dxf.extrusion) == (0.0, 0.0, 1.0):
            pts = [(r[0], r[1]) for r in rows]  # OCS = WCS in XY
            bulges = [r[4] for r in rows]
        else:
            pts = [_xy(v) for v in e.vertices_in_wcs()]
            bulges = [-r[4] for r in rows]  # mirrored OCS (0, 0, -1)
        return _poly(pts, bulges, bool(e.closed), tol, factor)
    if t == "POLYLINE":
        if e.is_poly_face_mesh or e.is_polygon_mesh:
            return None
        pts = [_xy(v) for v in e.points_in_wcs()]
        bulges = [float(v.dxf.get("bulge", 0.0)) if e.is_2d_polyline else 0.0 for v in e.vertices]
        if e.is_2d_polyline and e.dxf.extrusion[2] < 0:
            bulges = [-b for b in bulges]
        return _poly(pts, bulges, bool(e.is_closed), tol, factor)
    if t == "ELLIPSE":
        ext = e.dxf.extrusion
        t0, t1 = float(e.dxf.start_param), float(e.dxf.end_param)
        _numbers([*e.dxf.center, *e.dxf.major_axis], factor, "centre or axis")
        _numbers([t0, t1, e.dxf.ratio], 0.0, "parameter or ratio")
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
        _numbers([tuple(p) for p in bs.control_points], factor, "control point")
        knots = np.asarray(bs.knots(), dtype=float)
        _numbers([*knots, *bs.weights()], 0.0, "knot or weight")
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
          tol: float, factor: float = 1.0) -> tuple[_Raw, bool] | None:
    _floats([c for p in pts for c in p], factor, "vertex coordinate")
    _floats(bulges, 0.0, "bulge")
    big = [b for b in bulges if abs(b) > MAX_BULGE]
    if big:
        raise InputError(f"bulge {big[0]:g} beyond +/-{MAX_BULGE:g} "
                         f"(nesting.read.dxf_entities.MAX_BULGE)")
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
