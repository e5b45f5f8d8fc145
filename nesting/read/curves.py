"""Flattening of arcs, ellipses and splines to a chordal tolerance, with exact area remainders.

Every function returns a :class:`Flat`: the polyline points (first and last included), the
signed area between the chords and the true curve (``area_correction_mm2``, positive when
the curve lies to the right of the chords, i.e. outward for a counter-clockwise contour), and
the true curve length. Adding the corrections of all pieces of a closed contour to the
shoelace area of its polyline gives the area of the true contour: exact for circular and
elliptic arcs (circular segments ``r**2 / 2 * (phi - sin phi)``, elliptic segments
``a * b / 2 * (dt - sin dt)`` in the parametric angle), and to fourth order in the chord length
for splines (Simpson's parabola, ``4/3`` of the triangle on each chord). So areas do not depend
on the chordal tolerance; the polygon itself stays within the tolerance of the curve.

Chordal tolerance: the largest distance between a chord and the curve (the sagitta),
``r * (1 - cos(phi / 2)) <= tol`` for an arc.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from nesting.errors import InputError

DEFAULT_CHORD_TOLERANCE_MM = 0.001
MIN_CHORD_TOLERANCE_MM = 1e-6  # the CLI's --chord-tol bound, checked by read_dxf too
MAX_SEGMENTS = 5_000_000  # flattening segments of one plan (about 80 MB of points)
_MIN_SEGMENTS_FULL_CIRCLE = 8
_MIN_BULGE = 1e-9  # smaller bulges (sagitta < 5e-10 x chord) are straight segments


@dataclass(frozen=True, kw_only=True, eq=False)
class Flat:
    """A flattened curve piece (see module docstring)."""

    points: NDArray[np.float64]
    area_correction_mm2: float
    length_mm: float

    def reversed(self) -> Flat:
        """The same piece traversed the other way."""
        return Flat(points=self.points[::-1].copy(), area_correction_mm2=-self.area_correction_mm2,
                    length_mm=self.length_mm)


class SegmentLimitError(InputError):
    """Flattening would need more than the segment limit: ``needed`` segments (in total, or
    of the polyline at ``index`` for :func:`bulge_polylines`)."""

    def __init__(self, needed: float, index: int | None = None) -> None:
        self.needed, self.index = needed, index
        shown = f"{needed:,.0f}" if math.isfinite(needed) else "infinitely many"
        super().__init__(f"flattening needs {shown} segments, more than the limit of "
                         f"{MAX_SEGMENTS:,} (nesting.read.curves.MAX_SEGMENTS)")


def _check_tol(tol: float) -> None:
    if not (math.isfinite(tol) and tol > 0):
        raise InputError(f"chord tolerance: expected a number > 0 mm, got {tol!r}")


def arc_segments(radius: float, sweep: float, tol: float) -> int:
    """Number of chords so that the sagitta of each is at most ``tol``."""
    _check_tol(tol)
    sweep = abs(sweep)
    if radius <= 0 or sweep == 0:
        return 1
    if tol >= radius:
        step = math.pi / 2
    else:
        step = max(2.0 * math.acos(1.0 - tol / radius), 1e-9)
    n = sweep / step
    if not n <= MAX_SEGMENTS:  # NaN too
        raise SegmentLimitError(n)
    n_min = math.ceil(sweep / (2 * math.pi) * _MIN_SEGMENTS_FULL_CIRCLE - 1e-9)
    return max(1, n_min, math.ceil(n - 1e-12))


def line(p0: tuple[float, float], p1: tuple[float, float]) -> Flat:
    """A straight segment (no correction)."""
    pts = np.array([p0, p1], dtype=float)
    return Flat(points=pts, area_correction_mm2=0.0, length_mm=float(np.hypot(*(pts[1] - pts[0]))))


def arc(center: tuple[float, float], radius: float, start: float, sweep: float, *,
        tol: float = DEFAULT_CHORD_TOLERANCE_MM,
        endpoints: tuple[tuple[float, float], tuple[float, float]] | None = None) -> Flat:
    """A circular arc from angle ``start`` through ``sweep`` radians (positive = CCW).

    ``endpoints`` replaces the computed first and last points by exact given ones (so that
    chained pieces meet exactly); the change is far below the tolerance.
    """
    n = arc_segments(radius, sweep, tol)
    t = start + (sweep / n) * np.arange(n + 1)
    pts = np.empty((n + 1, 2))
    pts[:, 0] = center[0] + radius * np.cos(t)
    pts[:, 1] = center[1] + radius * np.sin(t)
    if endpoints is not None:
        pts[0], pts[-1] = endpoints
    phi = abs(sweep) / n
    seg = 0.5 * radius * radius * (phi - math.sin(phi))
    # CCW arc: the curve is right of its chords -> positive for CCW contours.
    corr = math.copysign(n * seg, sweep)
    return Flat(points=pts, area_correction_mm2=corr, length_mm=abs(sweep) * radius)


def bulge_arc(p0: tuple[float, float], p1: tuple[float, float], bulge: float, *,
              tol: float = DEFAULT_CHORD_TOLERANCE_MM) -> Flat:
    """The LWPOLYLINE segment from ``p0`` to ``p1`` with ``bulge`` = tan(sweep / 4)."""
    if abs(bulge) < _MIN_BULGE:
        return line(p0, p1)
    x0, y0 = p0
    x1, y1 = p1
    dx, dy = x1 - x0, y1 - y0
    c = math.hypot(dx, dy)
    if c == 0:
        return line(p0, p1)
    sweep = 4.0 * math.atan(bulge)
    radius = c * (1 + bulge * bulge) / (4 * abs(bulge))
    # centre: from the chord midpoint along the left normal by d (signed with the sweep)
    d = radius * math.cos(sweep / 2) * math.copysign(1.0, bulge)
    mx, my = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    nx, ny = -dy / c, dx / c
    cx, cy = mx + nx * d, my + ny * d
    start = math.atan2(y0 - cy, x0 - cx)
    return arc((cx, cy), radius, start, sweep, tol=tol, endpoints=(p0, p1))


def bulge_polyline(points: NDArray[np.float64], bulges: NDArray[np.float64], *, closed: bool,
                   tol: float = DEFAULT_CHORD_TOLERANCE_MM) -> Flat:
    """A whole LWPOLYLINE (vertices ``(n, 2)``, bulge per vertex), flattened in one go.

    Equivalent of joining :func:`bulge_arc` over the segments; vertices are kept exactly.
    """
    return bulge_polylines([(points, bulges, closed)], tol=tol)[0]


def bulge_polylines(polylines: list[tuple[Any, Any, bool]], *,
                    tol: float = DEFAULT_CHORD_TOLERANCE_MM,
                    max_segments: int = MAX_SEGMENTS) -> list[Flat]:
    """Many polylines ``(points (n, 2), bulges (n,), closed)`` flattened in one vectorised pass.

    A circle is the closed 2-vertex polyline with bulges (1, 1). More than ``max_segments``
    segments in all raise :class:`SegmentLimitError` (naming the largest polyline) before any
    point is made.
    """
    _check_tol(tol)
    if not polylines:
        return []
    pts = [np.asarray(p, dtype=float).reshape(-1, 2) for p, _, _ in polylines]
    nv = np.array([len(p) for p in pts])
    closed = np.array([c for _, _, c in polylines], dtype=bool)
    nseg = np.where(closed, nv, nv - 1)
    allp = np.vstack(pts)
    allb = np.concatenate([np.asarray(b, dtype=float).reshape(-1) for _, b, _ in polylines])
    vstart = np.cumsum(nv) - nv
    poly = np.repeat(np.arange(len(pts)), nseg)  # polyline of each segment
    local = np.arange(int(nseg.sum())) - np.repeat(np.cumsum(nseg) - nseg, nseg)
    i0 = vstart[poly] + local
    i1 = vstart[poly] + (local + 1) % nv[poly]
    p0, p1, b = allp[i0], allp[i1], allb[i0].copy()
    d = p1 - p0
    c = np.hypot(d[:, 0], d[:, 1])
    b[(c == 0) | (np.abs(b) < _MIN_BULGE)] = 0.0
    arcs = b != 0
    segs = len(p0)
    m = np.ones(segs, dtype=np.int64)  # points per segment, its end excluded
    seg_corr = np.zeros(segs)
    seg_len = np.where(arcs, 0.0, c)
    if arcs.any():
        ba, ca, da = b[arcs], c[arcs], d[arcs]
        sweep = 4.0 * np.arctan(ba)
        radius = ca * (1 + ba * ba) / (4 * np.abs(ba))
        off = radius * np.cos(sweep / 2) * np.sign(ba)
        mid = 0.5 * (p0[arcs] + p1[arcs])
        centre = mid + np.column_stack([-da[:, 1], da[:, 0]]) / ca[:, None] * off[:, None]
        start = np.arctan2(p0[arcs, 1] - centre[:, 1], p0[arcs, 0] - centre[:, 0])
        with np.errstate(invalid="ignore"):
            step = np.where(tol < radius, 2.0 * np.arccos(np.clip(1.0 - tol / radius, -1, 1)),
                            np.pi / 2)
        step = np.maximum(step, 1e-9)
        sw = np.abs(sweep)
        k_min = np.ceil(sw / (2 * np.pi) * _MIN_SEGMENTS_FULL_CIRCLE - 1e-9)
        kf = np.maximum(np.maximum(k_min, np.ceil(sw / step - 1e-12)), 1)
        kf = np.where(np.isnan(kf), np.inf, kf)
        need = np.ones(segs)
        need[arcs] = kf
        if not need.sum() <= max_segments:
            per = np.bincount(poly, weights=need, minlength=len(pts))
            raise SegmentLimitError(float(need.sum()), int(np.argmax(per)))
        k = kf.astype(np.int64)
        m[arcs] = k
        phi = sw / k
        seg_corr[arcs] = np.sign(ba) * k * 0.5 * radius * radius * (phi - np.sin(phi))
        seg_len[arcs] = sw * radius
    corr = np.bincount(poly, weights=seg_corr, minlength=len(pts))
    length = np.bincount(poly, weights=seg_len, minlength=len(pts))
    # one array: each polyline's points (m per segment, its end excluded), then its final end
    # point (the last segment's end); a segment's first point sits at seg_first
    size = np.bincount(poly, weights=m, minlength=len(pts)).astype(np.int64) + 1
    ends = np.cumsum(size)
    seg_first = np.cumsum(m) - m + poly
    full = np.empty((int(ends[-1]), 2))
    full[seg_first] = p0
    full[ends - 1] = p1[np.cumsum(nseg) - 1]
    if arcs.any():
        inner = k - 1  # points inside each arc
        n_inner = int(inner.sum())
        if n_inner:
            arc_of = np.repeat(np.arange(len(k)), inner)
            j = np.arange(n_inner) - np.repeat(np.cumsum(inner) - inner, inner) + 1
            t = start[arc_of] + sweep[arc_of] * (j / k[arc_of])
            at = seg_first[arcs][arc_of] + j
            full[at, 0] = centre[arc_of, 0] + radius[arc_of] * np.cos(t)
            full[at, 1] = centre[arc_of, 1] + radius[arc_of] * np.sin(t)
    starts = (ends - size).tolist()
    stops = ends.tolist()
    cl, ll = corr.tolist(), length.tolist()
    return [Flat(points=full[a:b], area_correction_mm2=c_, length_mm=l_)
            for a, b, c_, l_ in zip(starts, stops, cl, ll, strict=True)]


def ellipse(center: tuple[float, float], major: tuple[float, float], ratio: float,
            t0: float, t1: float, *, tol: float = DEFAULT_CHORD_TOLERANCE_MM,
            ccw: bool = True) -> Flat:
    """An elliptic arc ``c + cos t * M + sin t * m`` for t from ``t0`` to ``t1`` (t1 > t0).

    ``m`` is ``ratio * |M|`` along the left normal of ``M`` when ``ccw``, the right normal
    otherwise (a mirrored ellipse).
    """
    mx, my = major
    a = math.hypot(mx, my)
    if a == 0 or ratio <= 0:
        raise InputError(f"ellipse: degenerate axes (major {a}, ratio {ratio})")
    sgn = 1.0 if ccw else -1.0
    nx, ny = -my * ratio * sgn, mx * ratio * sgn
    sweep = t1 - t0
    b = a * ratio
    # The ellipse is the affine image of a circle; a chord's sagitta is the image of the unit
    # circle's sagitta 1 - cos(dt / 2), at most max(a, b) times it.
    n = arc_segments(max(a, b), sweep, tol)
    t = t0 + sweep * np.linspace(0.0, 1.0, n + 1)
    ct, st = np.cos(t), np.sin(t)
    pts = np.column_stack([center[0] + ct * mx + st * nx, center[1] + ct * my + st * ny])
    dt = sweep / n
    corr = sgn * n * 0.5 * a * b * (dt - math.sin(dt))
    # length: Gauss-Legendre on each chord's parameter interval
    gx, gw = np.polynomial.legendre.leggauss(6)
    tm = (t[:-1, None] + t[1:, None]) / 2 + (dt / 2) * gx[None, :]
    speed = np.hypot(-np.sin(tm) * mx + np.cos(tm) * nx, -np.sin(tm) * my + np.cos(tm) * ny)
    length = float((speed * gw[None, :]).sum() * dt / 2)
    return Flat(points=pts, area_correction_mm2=float(corr), length_mm=length)


def parametric(point_at: Callable[[NDArray[np.float64]], NDArray[np.float64]],
               breaks: NDArray[np.float64], *, tol: float = DEFAULT_CHORD_TOLERANCE_MM,
               max_depth: int = 16) -> Flat:
    """A smooth curve given by a vectorised ``point_at(t) -> (n, 2)``, adaptively flattened.

    Each interval between consecutive ``breaks`` (e.g. spline knots) is split into 4 and
    halved until the curve's midpoint is within ``tol`` of the chord. The area remainder of
    each chord is Simpson's ``4/3`` of the triangle (chord, curve midpoint); the length is
    Richardson's extrapolation of the polyline and its once-refined version.
    """
    _check_tol(tol)
    breaks = np.unique(np.asarray(breaks, dtype=float))
    pieces = [np.linspace(breaks[i], breaks[i + 1], 5)[:-1] for i in range(len(breaks) - 1)]
    t = np.concatenate([*pieces, breaks[-1:]])
    for _ in range(max_depth):
        tm = 0.5 * (t[:-1] + t[1:])
        p, pm = point_at(t), point_at(tm)
        chord = p[1:] - p[:-1]
        clen = np.hypot(chord[:, 0], chord[:, 1])
        rel = pm - p[:-1]
        cross = chord[:, 0] * rel[:, 1] - chord[:, 1] * rel[:, 0]
        dist = np.abs(cross) / np.where(clen > 0, clen, 1.0)
        bad = dist > tol
        if not bad.any():
            break
        if len(t) + int(bad.sum()) > MAX_SEGMENTS:
            raise SegmentLimitError(len(t) + int(bad.sum()))
        t = np.sort(np.concatenate([t, tm[bad]]))
    tm = 0.5 * (t[:-1] + t[1:])
    p, pm = point_at(t), point_at(tm)
    chord = p[1:] - p[:-1]
    rel = pm - p[:-1]
    cross = chord[:, 0] * rel[:, 1] - chord[:, 1] * rel[:, 0]
    # cross > 0: midpoint left of the chord -> curve bulges left -> negative for CCW contours
    corr = float(-(2.0 / 3.0) * cross.sum())
    fine = np.empty((len(t) + len(tm), 2))
    fine[0::2], fine[1::2] = p, pm
    d = np.diff(fine, axis=0)
    fine_len = float(np.hypot(d[:, 0], d[:, 1]).sum())
    coarse_len = float(np.hypot(chord[:, 0], chord[:, 1]).sum())
    # polyline length errors go as h**2: Richardson extrapolation of the two
    length = (4.0 * fine_len - coarse_len) / 3.0
    return Flat(points=p, area_correction_mm2=corr, length_mm=length)


def shoelace(points: NDArray[np.float64]) -> float:
    """Signed area of a closed polyline (CCW positive); the last point may repeat the first.

    Computed about the first point, so that a contour far from the origin loses no digits.
    """
    x, y = points[:, 0] - points[0, 0], points[:, 1] - points[0, 1]
    # about the first point the closing term x[-1] * y[0] - x[0] * y[-1] vanishes
    return 0.5 * float(np.dot(x[:-1], y[1:]) - np.dot(y[:-1], x[1:]))
