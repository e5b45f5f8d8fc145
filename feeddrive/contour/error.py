"""Contour error: the deviation of a tool path from the programmed path.

Not the per-axis following error (how far each axis lags its reference in time) but
the geometric error the part gets: the distance from each tool position to the
**nearest programmed element** (line segment or arc, :mod:`feeddrive.cnc.path`), signed.

Sign conventions (``convention=``)
----------------------------------
``"left"`` (default)
    ``+`` when the point lies **left** of the direction of travel of its nearest element,
    ``-`` right. On a counter-clockwise circle a radius loss is ``+`` (the centre is on
    the left); on a clockwise one it is ``-``. For a point beyond the end of a line the
    side is taken from the line's extension, beyond the end of an arc from its circle.
``"material"``
    ``+`` away from the material (the part would get *more* material: an overcut of a
    hole's wall, a part left larger), ``-`` into the material (the part gets cut into).
    Needs ``material_side="left"`` or ``"right"``: where the part's material lies
    relative to the direction of travel. E.g. an outer contour cut counter-clockwise has
    the part on its left (``material_side="left"``); a hole cut counter-clockwise has
    the part on its right. ``material`` errors are ``-left`` errors for
    ``material_side="left"`` and ``+left`` for ``"right"``.

Speed
-----
Fully vectorised with numpy: one pass over the points per candidate element.
Without hints every element is a candidate (cost ``N x M`` bounding-box tests, exact
distances only where the box is nearer than the best so far: right for a circle or a
contour of a few dozen elements). With ``segment=`` (the element each sample was
interpolated on, e.g. the ``segment`` column of ``predicted.csv``), only the elements
within ``window`` of it are candidates (cost ``N x (2 window + 1)``), wrapping around
on closed paths. A 10^6-sample circle takes a few tens of ms
(``benchmarks/bench_contour.py``); time-ordered hints use contiguous runs (no copies).

Example
-------
>>> from feeddrive.cnc.path import circle
>>> from feeddrive.contour.error import contour_error
>>> c = circle(radius_mm=30.0)                       # counter-clockwise
>>> res = contour_error([[29.99, 0.0], [0.0, 30.002]], c)
>>> (res.error_mm * 1000).round(6).tolist()           # µm, + left (inside a ccw circle)
[10.0, -2.0]
>>> (contour_error([[29.99, 0.0]], c, convention="material",
...                material_side="left").error_mm * 1000).round(6).tolist()
[-10.0]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.cnc.path import Element, Line, Path, as_elements
from feeddrive.errors import InputError

CONVENTIONS = ("left", "material")
MATERIAL_SIDES = ("left", "right")
_TWO_PI = 2.0 * math.pi
_SIDE_TOL_MM = 1e-9  # distances closer than this tie; sides closer than this are undecided


@dataclass(frozen=True, kw_only=True, eq=False)
class _Packed:
    """Element parameters as arrays (one row per element) for gathered evaluation."""

    is_arc: NDArray[np.bool_]
    # lines: start (ax, ay), unit direction (ux, uy), length
    ax: NDArray[np.float64]
    ay: NDArray[np.float64]
    ux: NDArray[np.float64]
    uy: NDArray[np.float64]
    length: NDArray[np.float64]
    # arcs: centre, radius, start angle, |sweep|, sense (+1 ccw, -1 cw), end points
    cx: NDArray[np.float64]
    cy: NDArray[np.float64]
    r: NDArray[np.float64]
    a0: NDArray[np.float64]
    sweep: NDArray[np.float64]
    sense: NDArray[np.float64]
    sx: NDArray[np.float64]
    sy: NDArray[np.float64]
    ex: NDArray[np.float64]
    ey: NDArray[np.float64]
    # bounding boxes of the elements (for pruning)
    xmin: NDArray[np.float64]
    xmax: NDArray[np.float64]
    ymin: NDArray[np.float64]
    ymax: NDArray[np.float64]
    closed: bool


def _extreme_points(e: Element) -> tuple[list[float], list[float]]:
    """x and y of the end points and of the arc's axis extremes within its sweep."""
    xs, ys = [e.start_mm[0], e.end_mm[0]], [e.start_mm[1], e.end_mm[1]]
    if isinstance(e, Line):
        return xs, ys
    sweep = abs(e.sweep_rad)
    for q in range(4):
        ang = q * math.pi / 2.0
        if sweep >= _TWO_PI or (e.sign * (ang - e.start_angle_rad)) % _TWO_PI <= sweep:
            xs.append(e.centre_mm[0] + e.radius_mm * math.cos(ang))
            ys.append(e.centre_mm[1] + e.radius_mm * math.sin(ang))
    return xs, ys


def _pack(elements: tuple[Element, ...]) -> _Packed:
    m = len(elements)
    z = {k: np.zeros(m) for k in ("ax", "ay", "ux", "uy", "length", "cx", "cy", "r", "a0",
                                   "sweep", "sense", "sx", "sy", "ex", "ey", "xmin", "xmax",
                                   "ymin", "ymax")}
    is_arc = np.zeros(m, dtype=bool)
    for i, e in enumerate(elements):
        if isinstance(e, Line):
            u = e.direction_vector
            z["ax"][i], z["ay"][i] = e.start_mm
            z["ux"][i], z["uy"][i] = u
            z["length"][i] = e.length_mm
        else:
            is_arc[i] = True
            z["cx"][i], z["cy"][i] = e.centre_mm
            z["r"][i] = e.radius_mm
            z["a0"][i] = e.start_angle_rad
            z["sweep"][i] = abs(e.sweep_rad)
            z["sense"][i] = e.sign
            z["sx"][i], z["sy"][i] = e.start_mm
            z["ex"][i], z["ey"][i] = e.end_mm
        xs, ys = _extreme_points(e)
        z["xmin"][i], z["xmax"][i] = min(xs), max(xs)
        z["ymin"][i], z["ymax"][i] = min(ys), max(ys)
    first, last = elements[0].start_mm, elements[-1].end_mm
    closed = m > 1 and math.hypot(first[0] - last[0], first[1] - last[1]) < 1e-9
    return _Packed(is_arc=is_arc, closed=closed, **z)


def _norm(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.float64]:
    # sqrt(x² + y²): 4x faster than np.hypot and exact enough for mm-sized values
    return np.sqrt(x * x + y * y)


def _line_distance(px, py, k: int, pk: _Packed) -> NDArray[np.float64]:
    """Signed (+ left) distance of points to line ``k``."""
    ax, ay, ux, uy = pk.ax[k], pk.ay[k], pk.ux[k], pk.uy[k]
    dx = px - ax
    dy = py - ay
    along = dx * ux + dy * uy
    t = np.clip(along, 0.0, pk.length[k])
    dist = _norm(dx - t * ux, dy - t * uy)
    cross = ux * dy - uy * dx
    # on the line's extension beyond an end the side is undecided: the neighbour decides
    undecided = (np.abs(cross) <= _SIDE_TOL_MM) & (t != along)
    return np.copysign(dist, cross + 0.0), undecided


def _arc_distance(px, py, k: int, pk: _Packed) -> NDArray[np.float64]:
    """Signed (+ left) distance of points to arc ``k``."""
    cx, cy, r, sense, sweep = pk.cx[k], pk.cy[k], pk.r[k], pk.sense[k], pk.sweep[k]
    dx = px - cx
    dy = py - cy
    left = sense * (r - _norm(dx, dy))
    if sweep >= _TWO_PI:
        # full circle: the radial distance everywhere
        return left, np.zeros(left.shape, dtype=bool)
    # inside the sweep: ahead of the start radius and behind the end radius (cross
    # products in the sense of travel); for sweeps over half a turn, either of the two
    sx, sy, ex, ey = pk.sx[k] - cx, pk.sy[k] - cy, pk.ex[k] - cx, pk.ey[k] - cy
    ahead = sense * (sx * dy - sy * dx) >= 0.0
    behind = sense * (dx * ey - dy * ex) >= 0.0
    inside = (ahead & behind) if sweep <= math.pi else (ahead | behind)
    out = np.flatnonzero(~inside)
    dist = np.abs(left)
    if out.size:
        ox, oy = dx[out], dy[out]
        dist[out] = np.minimum(_norm(ox - sx, oy - sy), _norm(ox - ex, oy - ey))
    return np.copysign(dist, left + 0.0), np.zeros(dist.shape, dtype=bool)


def _signed(px, py, k: int, pk: _Packed) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Signed distance to element ``k`` and where its sign is undecided."""
    f = _arc_distance if pk.is_arc[k] else _line_distance
    return f(px, py, k, pk)


def _better(d, und, cur, cur_und) -> NDArray[np.bool_]:
    """Where a candidate beats the current nearest element.

    Closer wins; at a tie (equal distances to a shared vertex) a decided sign beats an
    undecided one, so that a point straight ahead of a corner takes its side from the
    next element (the outside of the turn) instead of a default ``+``.
    """
    ad, ac = np.abs(d), np.abs(cur)
    tie = np.abs(ad - ac) <= _SIDE_TOL_MM
    return (ad < ac) & ~tie | tie & cur_und & ~und


@dataclass(frozen=True, kw_only=True, eq=False)
class ContourError:
    """Signed contour error of a sampled tool path.

    Attributes
    ----------
    error_mm : (N,) mm
        Signed distance to the nearest programmed element (see ``convention``).
    element : (N,) int
        Index of that element.
    convention : {"left", "material"}
    material_side : {"left", "right"} or None
        Where the material lies (``convention == "material"`` only).
    n_elements : int
        Elements in the programmed path.
    """

    error_mm: NDArray[np.float64]
    element: NDArray[np.int64]
    convention: str
    material_side: str | None
    n_elements: int

    @property
    def n_points(self) -> int:
        """Number of samples N."""
        return int(self.error_mm.size)

    @property
    def error_um(self) -> NDArray[np.float64]:
        """Signed error [µm]."""
        return self.error_mm * 1000.0

    @property
    def max_abs_um(self) -> float:
        """Largest absolute error [µm]."""
        return float(np.max(np.abs(self.error_mm))) * 1000.0 if self.n_points else 0.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary (``max_abs_um``, ``max_um``, ``min_um``, ``rms_um``)."""
        e = self.error_um
        return {
            "convention": self.convention,
            "material_side": self.material_side,
            "n_points": self.n_points,
            "n_elements": self.n_elements,
            "max_abs_um": self.max_abs_um,
            "max_um": float(e.max()) if e.size else 0.0,
            "min_um": float(e.min()) if e.size else 0.0,
            "rms_um": float(np.sqrt(np.mean(e * e))) if e.size else 0.0,
        }


def contour_error(
    points: ArrayLike,
    path: Path | Sequence[Element] | Element,
    *,
    convention: str = "left",
    material_side: str | None = None,
    segment: ArrayLike | None = None,
    window: int = 2,
) -> ContourError:
    """Signed distance of each point to the nearest element of the programmed path.

    Parameters
    ----------
    points : (N, 2) mm
        Tool positions (x, y).
    path : Path, sequence of Line/Arc, or one element
        Programmed path.
    convention : {"left", "material"}
        Sign convention (module docstring): ``+`` left of travel, or ``+`` away from
        the material.
    material_side : {"left", "right"}, optional
        Side of the material relative to travel; required with ``"material"``.
    segment : (N,) int, optional
        Element each point belongs to in time (hint); restricts the search to the
        elements within ``window`` of it (wrapping on closed paths).
    window : int
        Neighbours on each side considered with ``segment`` (>= 0).

    Returns
    -------
    ContourError

    Raises
    ------
    InputError
        Bad shapes, non-finite points, unknown options, hints out of range.
    """
    if convention not in CONVENTIONS:
        raise InputError(
            f"convention: expected one of {', '.join(CONVENTIONS)}, got {convention!r}"
        )
    if convention == "material":
        if material_side not in MATERIAL_SIDES:
            raise InputError(
                f"material_side: expected one of {', '.join(MATERIAL_SIDES)} with the "
                f"material convention, got {material_side!r}"
            )
    elif material_side is not None:
        raise InputError("material_side: only used with convention='material'")
    elements = as_elements(path)
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise InputError(f"points: expected an (N, 2) array of x, y in mm, got {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise InputError("points: coordinates must be finite")
    pk = _pack(elements)
    m = len(elements)
    px = np.ascontiguousarray(pts[:, 0])
    py = np.ascontiguousarray(pts[:, 1])
    n = px.size
    signed = np.full(n, np.inf)
    undecided = np.zeros(n, dtype=bool)
    which = np.zeros(n, dtype=np.int64)

    if segment is None or m == 1:
        signed, undecided = _signed(px, py, 0, pk)
        for i in range(1, m):
            # prune with the bounding box: its distance is a lower bound of the element's
            gx = np.maximum(np.maximum(pk.xmin[i] - px, px - pk.xmax[i]), 0.0)
            gy = np.maximum(np.maximum(pk.ymin[i] - py, py - pk.ymax[i]), 0.0)
            cand = np.flatnonzero(gx * gx + gy * gy <= signed * signed)  # ties: see _better
            if cand.size == 0:
                continue
            d, und = _signed(px[cand], py[cand], i, pk)
            better = _better(d, und, signed[cand], undecided[cand])
            signed[cand[better]] = d[better]
            undecided[cand[better]] = und[better]
            which[cand[better]] = i
    else:
        hint = np.asarray(segment)
        if hint.shape != (n,) or not np.issubdtype(hint.dtype, np.integer):
            raise InputError(f"segment: expected {n} integer element indices, got {hint.shape}")
        if n and (hint.min() < 0 or hint.max() >= m):
            raise InputError(f"segment: indices must be in 0..{m - 1}")
        if int(window) < 0:
            raise InputError(f"window: must be >= 0, got {window}")
        w = min(int(window), (m - 1) // 2 if pk.closed else m - 1)
        # group the points by hinted element (a stable sort: O(N) when time-ordered)
        ordered = bool(np.all(hint[1:] >= hint[:-1]))
        order = np.arange(n) if ordered else np.argsort(hint, kind="stable")
        starts = np.searchsorted(hint[order], np.arange(m + 1))
        for i in range(m):
            neigh = [(i + o) % m for o in range(-w, w + 1)] if pk.closed else \
                [j for j in range(i - w, i + w + 1) if 0 <= j < m]
            if ordered:
                # time-ordered hints: the candidates are contiguous runs (views, no copies)
                runs = _runs(sorted(set(neigh)))
                for lo, hi in runs:
                    a, b = int(starts[lo]), int(starts[hi + 1])
                    if a < b:
                        d, und = _signed(px[a:b], py[a:b], i, pk)
                        cur, cur_und = signed[a:b], undecided[a:b]
                        better = _better(d, und, cur, cur_und)
                        cur[better] = d[better]
                        cur_und[better] = und[better]
                        which[a:b][better] = i
                continue
            idx = np.concatenate([order[starts[j]:starts[j + 1]] for j in neigh])
            if idx.size == 0:
                continue
            d, und = _signed(px[idx], py[idx], i, pk)
            better = _better(d, und, signed[idx], undecided[idx])
            signed[idx[better]] = d[better]
            undecided[idx[better]] = und[better]
            which[idx[better]] = i
    if convention == "material":
        from feeddrive.contour.loops import material_sign

        signed = material_sign(material_side) * signed
    signed = signed + 0.0  # no negative zeros in reports
    return ContourError(error_mm=signed, element=which, convention=convention,
                        material_side=material_side, n_elements=m)


def _runs(values: list[int]) -> list[tuple[int, int]]:
    """Maximal runs of consecutive integers in a sorted list, as (first, last) pairs."""
    runs: list[tuple[int, int]] = []
    for v in values:
        if runs and v == runs[-1][1] + 1:
            runs[-1] = (runs[-1][0], v)
        else:
            runs.append((v, v))
    return runs


def distance_to_segment(points: ArrayLike, start_mm: ArrayLike,
                        end_mm: ArrayLike) -> NDArray[np.float64]:
    """Unsigned distance of points (N, 2) to one segment [mm] (plain numpy; a baseline)."""
    p = np.asarray(points, dtype=float)
    a = np.asarray(start_mm, dtype=float)
    b = np.asarray(end_mm, dtype=float)
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.hypot(*(p - a - t[:, None] * ab).T)


__all__ = ["CONVENTIONS", "MATERIAL_SIDES", "ContourError", "contour_error",
           "distance_to_segment"]
