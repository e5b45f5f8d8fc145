"""The largest free axis-parallel rectangle on the sheet (the usable remnant).

The free region is the sheet minus the parts' outer contours (hole slugs fall out and are not
counted as remnant). The search runs on a grid:

* **vertex grid** (``method="vertex-grid"``) when the free region has at most ``max_lines``
  distinct x and y vertex coordinates: the grid lines are exactly those coordinates. A
  maximal free rectangle in a region bounded by axis-parallel edges has each side on such an
  edge, so for rectilinear layouts the result is *exact*. For slanted edges and flattened
  arcs it is the largest free rectangle whose sides lie on vertex coordinates, a lower
  bound.
* **uniform grid** (``method="uniform-grid"``) otherwise, ``max_lines`` lines per axis, on
  obstacles simplified and grown by ``cell_mm / 8`` (so they still cover the exact ones); the
  best grid rectangle is then grown side by side until each side meets an exact obstacle or
  the sheet edge. A lower bound, within about one cell per side of the optimum.

A grid cell is free when its centre lies in the sheet and in no obstacle and no boundary edge
passes through its interior (edges are clipped to each grid column exactly, so this is not a
sampling test). The largest rectangle of free cells is then found row by row with the
classic maximal-rectangle dynamic programme (O(nx * ny), vectorised), heights and widths in
mm.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import Polygon

from nesting.errors import InputError

METHODS = ("vertex-grid", "uniform-grid")
_CELLS_PER_BATCH = 1 << 20  # grid cells tested against obstacles per vectorised call


@dataclass(frozen=True, kw_only=True)
class FreeRectangle:
    """An axis-parallel rectangle: lower-left corner (x_mm, y_mm), size, and how it was found."""

    x_mm: float
    y_mm: float
    width_mm: float
    height_mm: float
    method: str
    cell_mm: float | None = None

    @property
    def area_mm2(self) -> float:
        """width x height."""
        return self.width_mm * self.height_mm

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"x_mm": self.x_mm, "y_mm": self.y_mm, "width_mm": self.width_mm,
                "height_mm": self.height_mm, "area_mm2": self.area_mm2, "method": self.method,
                "exact": self.method == "vertex-grid", "cell_mm": self.cell_mm}


def _rings(geom: Any) -> list[NDArray[np.float64]]:
    out = []
    for poly in getattr(geom, "geoms", [geom]):
        if poly.is_empty:
            continue
        out.append(np.asarray(poly.exterior.coords))
        out.extend(np.asarray(r.coords) for r in poly.interiors)
    return out


def _all_rings(geoms: NDArray[Any]) -> list[NDArray[np.float64]]:
    """:func:`_rings` of each geometry, in order, from one coordinate array."""
    if not len(geoms):
        return []
    parts = shapely.get_parts(geoms)
    parts = parts[~shapely.is_empty(parts)]
    rings = shapely.get_rings(parts)
    coords, ring = shapely.get_coordinates(rings, return_index=True)
    cut = np.flatnonzero(np.diff(ring)) + 1
    return np.split(coords, cut) if len(coords) else []


def _blocked_by_edges(rings: list[NDArray[np.float64]], xs: NDArray[np.float64],
                      ys: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Cells (nx-1, ny-1) whose open interior some boundary edge passes through."""
    nx, ny = len(xs) - 1, len(ys) - 1
    seg = np.vstack([np.column_stack([r[:-1], r[1:]]) for r in rings])
    x0, y0, x1, y1 = seg.T
    xmin, xmax = np.minimum(x0, x1), np.maximum(x0, x1)
    diff = np.zeros((nx, ny + 1), dtype=np.int64)
    # vertical edges strictly inside a column
    vert = xmin == xmax
    if vert.any():
        c = np.searchsorted(xs, xmin[vert], "right") - 1
        inside = (c >= 0) & (c < nx) & (xs[np.clip(c, 0, nx)] < xmin[vert])
        ylo, yhi = np.minimum(y0, y1)[vert][inside], np.maximum(y0, y1)[vert][inside]
        _mark(diff, c[inside], ylo, yhi, ys)
    sl = ~vert
    if sl.any():
        ex0, ey0, ex1, ey1 = x0[sl], y0[sl], x1[sl], y1[sl]
        lo, hi = np.minimum(ex0, ex1), np.maximum(ex0, ex1)
        c0 = np.clip(np.searchsorted(xs, lo, "right") - 1, 0, nx - 1)
        c1 = np.clip(np.searchsorted(xs, hi, "left") - 1, 0, nx - 1)
        counts = c1 - c0 + 1
        idx = np.repeat(np.arange(len(lo)), counts)
        offsets = np.repeat(np.cumsum(counts) - counts, counts)
        cols = np.repeat(c0, counts) + (np.arange(len(idx)) - offsets)
        pa = np.maximum(xs[cols], lo[idx])
        pb = np.minimum(xs[cols + 1], hi[idx])
        ok = pb > pa
        idx, cols, pa, pb = idx[ok], cols[ok], pa[ok], pb[ok]
        slope = (ey1 - ey0)[idx] / (ex1 - ex0)[idx]
        ya = ey0[idx] + slope * (pa - ex0[idx])
        yb = ey0[idx] + slope * (pb - ex0[idx])
        _mark(diff, cols, np.minimum(ya, yb), np.maximum(ya, yb), ys)
    return np.cumsum(diff, axis=1)[:, :ny] > 0


def _mark(diff: NDArray[np.int64], cols: NDArray[np.int64], ylo: NDArray[np.float64],
          yhi: NDArray[np.float64], ys: NDArray[np.float64]) -> None:
    """Mark rows whose open interval meets the (closed) y-range [ylo, yhi] in each column."""
    ny = len(ys) - 1
    r0 = np.searchsorted(ys, ylo, "right") - 1
    r1 = np.searchsorted(ys, yhi, "left") - 1
    flat = ylo == yhi
    # a horizontal piece blocks the row it lies strictly inside (not one on a grid line)
    on_line = flat & (ys[np.clip(r0, 0, ny)] == ylo)
    r1 = np.where(flat, r0, r1)
    ok = ~on_line & (r1 >= r0)
    r0 = np.clip(r0[ok], 0, ny - 1)
    r1 = np.clip(r1[ok], 0, ny - 1)
    c = cols[ok]
    np.add.at(diff, (c, r0), 1)
    np.add.at(diff, (c, r1 + 1), -1)


def _largest(free: NDArray[np.bool_], widths: NDArray[np.float64],
             heights: NDArray[np.float64]) -> tuple[float, int, int, int, float]:
    """(area, row_bottom, col_start, col_end_exclusive, height) of the largest free block.

    Row-by-row dynamic programme (the classic maximal-rectangle algorithm), vectorised over
    the columns: for the rectangles whose bottom row is ``j``, each column keeps the height of
    free cells below it and the widest span ``[left, right)`` over which all those rows are
    free. Exact on the grid, O(nx * ny).
    """
    nx, ny = free.shape
    cols = np.arange(nx)
    cumw = np.concatenate([[0.0], np.cumsum(widths)])
    h = np.zeros(nx)
    left = np.zeros(nx, dtype=np.int64)
    right = np.full(nx, nx, dtype=np.int64)
    best = (0.0, -1, 0, 0, 0.0)
    for j in range(ny - 1, -1, -1):  # from the top row down: rectangles grow downwards
        f = free[:, j]
        cur_left = np.maximum.accumulate(np.where(f, 0, cols + 1))
        cur_right = np.minimum.accumulate(np.where(f, nx, cols)[::-1])[::-1]
        h = np.where(f, h + heights[j], 0.0)
        left = np.where(f, np.maximum(left, cur_left), 0)
        right = np.where(f, np.minimum(right, cur_right), nx)
        area = h * (cumw[right] - cumw[left])
        k = int(np.argmax(area))
        if area[k] > best[0]:
            best = (float(area[k]), j, int(left[k]), int(right[k]), float(h[k]))
    return best


def largest_free_rectangle(sheet: Polygon, obstacles: Sequence[Polygon], *,
                           max_lines: int = 256) -> FreeRectangle:
    """Largest axis-parallel rectangle in ``sheet`` that overlaps none of ``obstacles``.

    Parameters
    ----------
    sheet : shapely.geometry.Polygon
    obstacles : sequence of shapely.geometry.Polygon
        Part outer contours (they may touch).
    max_lines : int
        Largest grid per axis; above it a uniform grid is used (see module docstring).

    Returns
    -------
    FreeRectangle

    Example
    -------
    >>> from shapely.geometry import box
    >>> r = largest_free_rectangle(box(0, 0, 100, 50), [box(0, 0, 30, 50), box(30, 0, 60, 20)])
    >>> (r.x_mm, r.y_mm, r.width_mm, r.height_mm, r.method)
    (30.0, 20.0, 70.0, 30.0, 'vertex-grid')
    """
    if max_lines < 2:
        raise InputError(f"max_lines: expected an integer >= 2, got {max_lines}")
    obs = np.array([o for o in obstacles if not o.is_empty], dtype=object)
    sheet_rings = _rings(sheet)
    coords = [np.vstack(sheet_rings)]
    if len(obs):
        coords.append(shapely.get_coordinates(obs))
    allpts = np.vstack(coords)
    xs, ys = np.unique(allpts[:, 0]), np.unique(allpts[:, 1])
    minx, miny, maxx, maxy = sheet.bounds
    xs = xs[(xs >= minx) & (xs <= maxx)]
    ys = ys[(ys >= miny) & (ys <= maxy)]
    method, cell = "vertex-grid", None
    grid_obs = obs
    if len(xs) > max_lines or len(ys) > max_lines:
        method = "uniform-grid"
        xs = np.linspace(minx, maxx, max_lines)
        ys = np.linspace(miny, maxy, max_lines)
        cell = float(max(xs[1] - xs[0], ys[1] - ys[0]))
        if len(obs):
            # coarser obstacles for the grid: simplified, then grown by the same tolerance so
            # that they still cover the exact ones (Hausdorff distance <= tol)
            tol = cell / 8
            simple = shapely.simplify(obs, tol, preserve_topology=False)
            bad = shapely.is_empty(simple) | ~shapely.is_valid(simple)
            simple[bad] = shapely.envelope(obs[bad])  # collapsed: use the bounding box
            grid_obs = shapely.buffer(simple, tol, quad_segs=1, join_style="mitre")
    blocked = _blocked_by_edges(list(sheet_rings) + _all_rings(grid_obs), xs, ys)
    cx = 0.5 * (xs[:-1] + xs[1:])
    cy = 0.5 * (ys[:-1] + ys[1:])
    gx, gy = np.meshgrid(cx, cy, indexing="ij")
    shapely.prepare(sheet)
    ok = shapely.contains_xy(sheet, gx, gy) & ~blocked
    if len(grid_obs):
        # centres inside an obstacle: test only the cells within each obstacle's box
        shapely.prepare(grid_obs)
        ob = shapely.bounds(grid_obs)
        i0 = np.searchsorted(cx, ob[:, 0], "left")
        i1 = np.searchsorted(cx, ob[:, 2], "right")
        j0 = np.searchsorted(cy, ob[:, 1], "left")
        j1 = np.searchsorted(cy, ob[:, 3], "right")
        k = np.flatnonzero((i1 > i0) & (j1 > j0))
        nj = j1[k] - j0[k]
        per = (i1[k] - i0[k]) * nj  # cells in each obstacle's box
        # obstacles in batches of about _CELLS_PER_BATCH cells: one contains_xy call each
        batch = np.cumsum(per) // _CELLS_PER_BATCH
        for sel in np.split(np.arange(len(k)), np.flatnonzero(np.diff(batch)) + 1):
            if not len(sel):
                continue
            n = per[sel]
            own = np.repeat(sel, n)
            local = np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)
            ci = i0[k][own] + local // nj[own]
            cj = j0[k][own] + local % nj[own]
            hit = shapely.contains_xy(grid_obs[k[own]], cx[ci], cy[cj])
            ok[ci[hit], cj[hit]] = False
    area, j, c0, c1, height = _largest(ok, np.diff(xs), np.diff(ys))
    if j < 0:
        return FreeRectangle(x_mm=minx, y_mm=miny, width_mm=0.0, height_mm=0.0, method=method,
                             cell_mm=cell)
    bottom = float(ys[j])
    x0, y0, x1, y1 = float(xs[c0]), bottom, float(xs[c1]), bottom + height
    if method == "uniform-grid":
        x0, y0, x1, y1 = _grow(sheet, obs, x0, y0, x1, y1)
    return FreeRectangle(x_mm=x0, y_mm=y0, width_mm=x1 - x0, height_mm=y1 - y0, method=method,
                         cell_mm=cell)


def _grow(sheet: Polygon, obs: NDArray[Any], x0: float, y0: float, x1: float, y1: float,
          rounds: int = 3) -> tuple[float, float, float, float]:
    """Push each side of a free rectangle out until it meets an obstacle or the sheet edge."""
    minx, miny, maxx, maxy = sheet.bounds
    tree = shapely.STRtree(obs) if len(obs) else None
    for _ in range(rounds):
        before = (x0, y0, x1, y1)
        for side in range(4):
            if side == 0:
                strip = shapely.box(x1, y0, maxx + 1.0, y1)
            elif side == 1:
                strip = shapely.box(minx - 1.0, y0, x0, y1)
            elif side == 2:
                strip = shapely.box(x0, y1, x1, maxy + 1.0)
            else:
                strip = shapely.box(x0, miny - 1.0, x1, y0)
            if strip.area <= 0:
                continue
            pieces = [strip.difference(sheet)]
            if tree is not None:
                cand = tree.query(strip, predicate="intersects")
                if len(cand):
                    pieces.extend(shapely.intersection(obs[cand], strip))
            parts = [g for p in pieces for g in getattr(p, "geoms", [p])
                     if g.area > 1e-9 * strip.area]
            if not parts:
                continue
            b = np.array([g.bounds for g in parts])
            if side == 0:
                x1 = max(x1, float(b[:, 0].min()))
            elif side == 1:
                x0 = min(x0, float(b[:, 2].max()))
            elif side == 2:
                y1 = max(y1, float(b[:, 1].min()))
            else:
                y0 = min(y0, float(b[:, 3].max()))
        if (x0, y0, x1, y1) == before:
            break
    return x0, y0, x1, y1
