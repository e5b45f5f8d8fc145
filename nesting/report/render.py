"""Render plans from exact geometry into grey images with exact (anti-aliased) coverage.

Test images for the raster reader must not be drawn with ``cv2.fillPoly``, which fattens
shapes by about half a pixel. :func:`coverage` computes, for every pixel, the fraction of its
area inside a set of polygons (even-odd rule): exactly in x (interval overlap) and by the
midpoint rule over ``subrows`` sub-rows in y, with an exact correction for horizontal
edges (which the midpoint rule would misplace by up to half a sub-row). :func:`render_plan`
composes a line drawing (strokes of a known width centred on the exact boundaries) or a
filled plan (parts dark on a light sheet, a dark frame outside the sheet) from a
:class:`~nesting.plan.Plan`.

Pixel convention: pixel (row r, col c) covers ``[c, c+1] x [r, r+1]`` in continuous image
coordinates; ``x_mm = x0_mm + col / px_per_mm``, ``y_mm = y1_mm - row / px_per_mm``.

Example
-------
>>> from shapely.geometry import box
>>> cov = coverage([box(0.25, 0.5, 2.0, 1.0)], (2, 3), px_per_mm=1.0, x0_mm=0.0, y1_mm=2.0)
>>> round(float(cov.sum()), 6)
0.875
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import LineString, MultiPolygon, Polygon, box
from shapely.ops import unary_union

from nesting.errors import InputError
from nesting.plan import Plan

RENDER_STYLES = ("line", "filled")
_EPS_ROW = 1.234567e-7  # px


def _rings(polygons: Iterable[Polygon | MultiPolygon]) -> list[NDArray[np.float64]]:
    rings = []
    for geom in polygons:
        parts = geom.geoms if isinstance(geom, MultiPolygon) else [geom]
        for poly in parts:
            if poly.is_empty:
                continue
            rings.append(np.asarray(poly.exterior.coords, dtype=float))
            rings.extend(np.asarray(r.coords, dtype=float) for r in poly.interiors)
    return rings


def coverage(polygons: Iterable[Polygon | MultiPolygon], shape: tuple[int, int], *,
             px_per_mm: float, x0_mm: float, y1_mm: float,
             subrows: int = 16) -> NDArray[np.float64]:
    """Fraction of each pixel's area inside ``polygons`` (even-odd over all their rings).

    Parameters
    ----------
    polygons : iterable of shapely Polygon or MultiPolygon
        Geometry in mm (x right, y up). Overlapping polygons are XOR-ed: union them first.
    shape : (rows, cols)
    px_per_mm : float
    x0_mm, y1_mm : float
        mm coordinates of the image's left and top edges.
    subrows : int
        Sub-rows per pixel row (x is exact; y by the midpoint rule).

    Returns
    -------
    ndarray of float64, shape ``shape``, values in [0, 1]
    """
    rows, cols = shape
    k = int(subrows)
    polygons = list(polygons)
    rings = _rings(polygons)
    if not rings:
        return np.zeros(shape)
    # all rings' edges at once (an edge joins consecutive points of one ring)
    pts = np.vstack(rings)
    last = np.cumsum([len(r) for r in rings]) - 1
    inner = np.ones(len(pts) - 1, dtype=bool)
    inner[last[:-1]] = False
    c = (pts[:, 0] - x0_mm) * px_per_mm
    r = (y1_mm - pts[:, 1]) * px_per_mm
    ca, ra, cb, rb = c[:-1][inner], r[:-1][inner], c[1:][inner], r[1:][inner]
    horiz = (ra == rb) & (ca != cb)
    flat = [np.column_stack([ra[horiz], ca[horiz], cb[horiz]])] if horiz.any() else []
    keep = ra != rb
    ca, ra, cb, rb = ca[keep], ra[keep], cb[keep], rb[keep]
    lo, hi = np.minimum(ra, rb), np.maximum(ra, rb)
    # sub-row s has its centre at (s + 0.5) / k + eps; an edge covers lo <= centre < hi
    # (eps keeps edges at "round" rows, e.g. horizontal ones, off the sample centres)
    s0 = np.ceil((lo - _EPS_ROW) * k - 0.5).astype(np.int64)
    s1 = np.ceil((hi - _EPS_ROW) * k - 0.5).astype(np.int64)
    s0 = np.clip(s0, 0, rows * k)
    s1 = np.clip(s1, 0, rows * k)
    n = np.maximum(s1 - s0, 0)
    if not n.any():
        return np.zeros(shape)
    edge = np.repeat(np.arange(len(n)), n)
    first = np.repeat(np.cumsum(n) - n, n)
    s = s0[edge] + (np.arange(edge.size) - first)
    yc = (s + 0.5) / k + _EPS_ROW
    t = (yc - ra[edge]) / (rb[edge] - ra[edge])
    sub_all, x_all = [s], [ca[edge] + t * (cb[edge] - ca[edge])]
    s = np.concatenate(sub_all)
    x = np.concatenate(x_all)
    order = np.lexsort((x, s))
    s, x = s[order], x[order]
    if s.size % 2 or np.any(s[0::2] != s[1::2]):
        raise InputError("coverage: polygon rings are not closed (odd number of crossings)")
    sub, a, b = s[0::2], x[0::2], x[1::2]
    weight = np.ones(sub.size)
    if flat:
        # a horizontal edge inside a sub-row: the midpoint rule gave the whole sub-row the
        # state at its centre; add the exact correction (the part on the other side)
        fr, fca, fcb = np.concatenate(flat).T
        ok = (fr >= 0) & (fr < rows)
        fr, fca, fcb = fr[ok], fca[ok], fcb[ok]
        if fr.size:
            from shapely import contains_xy
            from shapely.ops import unary_union

            region = unary_union(polygons)
            xm = x0_mm + 0.5 * (fca + fcb) / px_per_mm
            ym = y1_mm - fr / px_per_mm
            d = 1e-6 / px_per_mm
            diff = (contains_xy(region, xm, ym + d).astype(float)  # above in the image
                    - contains_xy(region, xm, ym - d))
            sf = np.floor(fr * k)
            centre = (sf + 0.5) / k + _EPS_ROW
            corr = np.where(centre > fr, (fr - sf / k) * diff, -((sf + 1) / k - fr) * diff)
            sub = np.concatenate([sub, sf.astype(np.int64)])
            a = np.concatenate([a, np.minimum(fca, fcb)])
            b = np.concatenate([b, np.maximum(fca, fcb)])
            weight = np.concatenate([weight, corr * k])
    a, b = np.clip(a, 0, cols), np.clip(b, 0, cols)
    fa, fb = np.floor(a).astype(np.int64), np.floor(b).astype(np.int64)
    # accumulate per pixel row (sub-rows summed): steps (+w from floor(a), -w from floor(b))
    # and the fractional ends; cumulative sums along the row give the covered lengths
    n = rows * (cols + 1)
    base = (sub // k) * (cols + 1)
    idx = np.concatenate([base + fa, base + fb])
    step = np.bincount(idx, weights=np.concatenate([weight, -weight]), minlength=n)
    frac = np.bincount(idx, weights=np.concatenate([-(a - fa) * weight, (b - fb) * weight]),
                       minlength=n)
    per_row = np.cumsum(step.reshape(rows, cols + 1), axis=1) + frac.reshape(rows, cols + 1)
    cov = per_row[:, :cols] / k
    return np.clip(cov, 0.0, 1.0)


@dataclass(frozen=True, kw_only=True, eq=False)
class Rendering:
    """A rendered plan: the grey image and where it sits in mm.

    Parameters
    ----------
    image : ndarray of uint8, shape (rows, cols)
    px_per_mm : float
    x0_mm, y1_mm : float
        mm coordinates of the image's left and top edges.
    style : str
    stroke_px : float
        Stroke width (line drawings).
    reference_px : tuple of float or None
        ``(x1, y1, x2, y2)`` pixel coordinates (x = column, y = row, continuous) of the scale
        bar's end ticks, when one was drawn.
    reference_mm : float or None
        Length of the scale bar in mm.
    """

    image: NDArray[np.uint8]
    px_per_mm: float
    x0_mm: float
    y1_mm: float
    style: str
    stroke_px: float = 0.0
    reference_px: tuple[float, float, float, float] | None = None
    reference_mm: float | None = None

    def to_px(self, x_mm: float, y_mm: float) -> tuple[float, float]:
        """(x = column, y = row) continuous pixel coordinates of a point in mm."""
        return ((x_mm - self.x0_mm) * self.px_per_mm, (self.y1_mm - y_mm) * self.px_per_mm)

    @property
    def reference(self) -> str | None:
        """The scale bar as a ``--reference`` string ``X1,Y1,X2,Y2=Lmm``."""
        if self.reference_px is None:
            return None
        x1, y1, x2, y2 = self.reference_px
        return f"{x1:.3f},{y1:.3f},{x2:.3f},{y2:.3f}={self.reference_mm:g}mm"


def _strokes(rings: Sequence[LineString], half_mm: float) -> Polygon | MultiPolygon:
    return unary_union([r.buffer(half_mm, join_style="mitre", mitre_limit=5.0) for r in rings])


def render_plan(plan: Plan, *, px_per_mm: float, style: str = "line", stroke_px: float = 2.0,
                margin_mm: float = 10.0, antialias: bool = True, subrows: int = 16,
                paper: int = 255, ink: int = 0, sheet_level: int = 230,
                frame_px: float = 3.0, scale_bar_mm: float | None = None,
                extra_ink: Sequence[Polygon] = (), seed: int | None = None,
                noise: float = 0.0) -> Rendering:
    """Render ``plan`` (its sheet outline and part polygons) to a grey image.

    Parameters
    ----------
    plan : Plan
        Geometry in mm; the exact utilisation of the drawing is that of these polygons.
    px_per_mm : float
    style : {"line", "filled"}
        ``"line"``: ``ink`` strokes ``stroke_px`` wide centred on every contour (sheet, parts,
        holes) on ``paper``. ``"filled"``: ``paper`` page, a ``frame_px`` wide ``ink`` frame
        just outside the sheet, the sheet at ``sheet_level``, parts at ``ink``, holes showing
        the sheet.
    margin_mm : float
        Page margin around the sheet (room for the scale bar and frame).
    antialias : bool
        Exact coverage when True; else each pixel is ink when at least half covered (aliased).
    subrows : int
        Vertical supersampling of :func:`coverage`.
    scale_bar_mm : float or None
        Draw a reference scale bar of this length below the sheet (a horizontal bar with end
        ticks); its tick centres are returned in :attr:`Rendering.reference_px`.
    extra_ink : sequence of Polygon
        More ink shapes in mm (labels, specks, arrows) drawn on top.
    seed, noise : int, float
        Optional Gaussian noise (in grey levels) from ``np.random.default_rng(seed)``.

    Returns
    -------
    Rendering
    """
    if style not in RENDER_STYLES:
        raise InputError(f"style: expected one of {', '.join(RENDER_STYLES)}, got {style!r}")
    minx, miny, maxx, maxy = plan.sheet.outline.bounds
    x0, y1 = minx - margin_mm, maxy + margin_mm
    bar_room = 0.0 if scale_bar_mm is None else 12.0
    cols = int(np.ceil((maxx - minx + 2 * margin_mm) * px_per_mm))
    rows = int(np.ceil((maxy - miny + 2 * margin_mm + bar_room) * px_per_mm))
    shape = (rows, cols)

    def cov(geoms: Iterable[Polygon | MultiPolygon]) -> NDArray[np.float32]:
        geoms = list(geoms)
        out = np.empty(shape, np.float32)
        band = max(1, 4_000_000 // max(cols, 1))  # bounded memory for large images
        for r0 in range(0, rows, band):
            r1 = min(rows, r0 + band)
            out[r0:r1] = coverage(geoms, (r1 - r0, cols), px_per_mm=px_per_mm, x0_mm=x0,
                                  y1_mm=y1 - r0 / px_per_mm, subrows=subrows)
        return out if antialias else (out >= 0.5).astype(np.float32)

    half = 0.5 * stroke_px / px_per_mm
    ink_geoms: list[Polygon | MultiPolygon] = list(extra_ink)
    reference_px = None
    if scale_bar_mm is not None:
        yb = miny - margin_mm - 6.0
        bx0 = minx
        bar = LineString([(bx0, yb), (bx0 + scale_bar_mm, yb)])
        ticks = [LineString([(bx0 + d, yb - 2.0), (bx0 + d, yb + 2.0)]) for d in (0, scale_bar_mm)]
        ink_geoms.append(unary_union([g.buffer(half, cap_style="flat") for g in (bar, *ticks)]))
        reference_px = ((bx0 - x0) * px_per_mm, (y1 - yb) * px_per_mm,
                        (bx0 + scale_bar_mm - x0) * px_per_mm, (y1 - yb) * px_per_mm)
    if style == "line":
        rings = [plan.sheet.outline.exterior]
        for part in plan.parts:
            rings.append(part.outer.exterior)
            rings.extend(h.exterior for h in part.holes)
        ink_cov = cov([unary_union([_strokes(rings, half), *ink_geoms])])
        value = paper - (paper - ink) * ink_cov
    else:
        sheet = plan.sheet.outline
        frame = sheet.buffer(frame_px / px_per_mm, join_style="mitre").difference(sheet)
        value = np.full(shape, float(paper), np.float32)
        for geom, level in ((sheet, sheet_level), (frame, ink)):
            c = cov([geom])
            value = value * (1 - c) + level * c
        solids = unary_union([p.polygon for p in plan.parts] + ink_geoms)
        c = cov([solids])
        value = value * (1 - c) + ink * c
    if noise:
        value = value + np.random.default_rng(seed).normal(0.0, noise, shape)
    image = np.clip(np.round(value), 0, 255).astype(np.uint8)
    return Rendering(image=image, px_per_mm=float(px_per_mm), x0_mm=x0, y1_mm=y1, style=style,
                     stroke_px=float(stroke_px) if style == "line" else 0.0,
                     reference_px=reference_px, reference_mm=scale_bar_mm)


def exact_utilisation(plan: Plan) -> float:
    """g of the plan's polygons: (sum of outer areas - holes) / sheet outline area."""
    ap = sum(p.outer.area - sum(h.area for h in p.holes) for p in plan.parts)
    return float(ap / plan.sheet.outline.area)


def sheet_box(width_mm: float, height_mm: float) -> Polygon:
    """The sheet rectangle ``[0, W] x [0, H]``."""
    return box(0.0, 0.0, width_mm, height_mm)


def png_bytes(image: NDArray[np.uint8], *, px_per_mm: float | None = None) -> bytes:
    """Encode ``image`` as PNG; with ``px_per_mm`` add a ``pHYs`` chunk (pixels per metre).

    OpenCV does not write PNG resolution metadata, so the chunk is inserted after IHDR.
    """
    import struct
    import zlib

    import cv2

    ok, buf = cv2.imencode(".png", image)
    if not ok:  # pragma: no cover
        raise InputError("png: encoding failed")
    data = buf.tobytes()
    if px_per_mm is None:
        return data
    ppm = int(round(px_per_mm * 1000.0))
    body = b"pHYs" + struct.pack(">IIB", ppm, ppm, 1)
    chunk = struct.pack(">I", 9) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
    ihdr_end = 8 + 8 + 13 + 4
    return data[:ihdr_end] + chunk + data[ihdr_end:]


THESIS_IMAGE_PX_PER_MM = 1.45
"""Scale of ``data/samples/thesis-plan.png`` (the thesis's E = 1.45 px/mm)."""


def thesis_plan_rendering() -> Rendering:
    """The image version of :func:`nesting.samples.thesis_like_plan`.

    A line drawing at 1.45 px/mm (as the thesis's plan), 2 px anti-aliased strokes, with a
    40 mm reference scale bar below the sheet; ``data/samples/thesis-plan.png`` is
    ``png_bytes(r.image, px_per_mm=1.45)`` of it (pHYs: 1450 px/m, i.e. 36.83 dpi at 1:1).
    """
    from nesting.samples import thesis_like_plan

    plan = thesis_like_plan().to_plan(chord_tolerance_mm=0.01)
    return render_plan(plan, px_per_mm=THESIS_IMAGE_PX_PER_MM, style="line", stroke_px=2.0,
                       margin_mm=10.0, scale_bar_mm=40.0)


def random_plan(seed: int, *, sheet_mm: tuple[float, float] = (300.0, 200.0),
                n_parts: int = 6, gap_mm: float = 5.0) -> Plan:
    """A random plan of rectangles, rotated polygons and discs with holes (for tests).

    Parts keep ``gap_mm`` from each other and from the sheet edge; some have holes, and a
    ring part may hold a small part in its hole. Seeded: ``np.random.default_rng(seed)``.
    """
    from shapely import affinity
    from shapely.geometry import Point

    from nesting.plan import Part, Sheet

    rng = np.random.default_rng(seed)
    w, h = sheet_mm
    sheet = Sheet.rectangle(w, h, source="outline")
    inner = box(gap_mm, gap_mm, w - gap_mm, h - gap_mm)
    placed: list[Polygon] = []
    shapes: list[tuple[Polygon, tuple[Polygon, ...]]] = []
    nested: list[Polygon] = []
    for _ in range(40 * n_parts):
        if len(shapes) >= n_parts:
            break
        size = rng.uniform(0.12, 0.3) * min(w, h)
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        kind = rng.integers(0, 3)
        if kind == 0:
            outer = box(cx - size / 2, cy - size / 3, cx + size / 2, cy + size / 3)
        elif kind == 1:
            n = int(rng.integers(3, 8))
            ang = np.sort(rng.uniform(0, 2 * np.pi, n))
            rad = size / 2 * rng.uniform(0.6, 1.0, n)
            outer = Polygon(np.column_stack([cx + rad * np.cos(ang), cy + rad * np.sin(ang)]))
            if not outer.is_valid or outer.area < 0.1 * size * size:
                continue
        else:
            outer = Point(cx, cy).buffer(size / 2, quad_segs=32)
        outer = affinity.rotate(outer, float(rng.uniform(0, 180)), origin="centroid")
        if not inner.contains(outer) or any(outer.distance(p) < gap_mm for p in placed):
            continue
        holes: list[Polygon] = []
        c = outer.centroid
        r_in = outer.exterior.distance(c) if outer.contains(c) else 0.0
        if r_in > 3 * gap_mm and rng.random() < 0.7:
            hole = Point(c.x, c.y).buffer(r_in - gap_mm * 1.2, quad_segs=24)
            holes.append(hole)
            if hole.area > 600 and rng.random() < 0.6:
                nested.append(Point(c.x, c.y).buffer(0.45 * (r_in - gap_mm * 1.2), quad_segs=24))
        placed.append(outer)
        shapes.append((outer, tuple(holes)))
    parts = [Part(id=i + 1, outer=o, holes=hs) for i, (o, hs) in enumerate(shapes)]
    parts += [Part(id=len(parts) + i + 1, outer=p, depth=3) for i, p in enumerate(nested)]
    return Plan(sheet=sheet, parts=tuple(parts), source=f"<random plan {seed}>",
                kind="geometry")
