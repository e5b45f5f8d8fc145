"""Read a nesting plan from an image (PNG, TIFF, JPEG, BMP) into a :class:`~nesting.plan.Plan`.

Public entry point::

    read_plan_image(path, *, px_per_mm=None, reference=None, sheet_mm=None, dpi_scale=None,
                    style="auto", max_pixels=DEFAULT_MAX_PIXELS,
                    min_blob_mm2=DEFAULT_MIN_BLOB_MM2) -> Plan

* **Files.** PNG, TIFF (first page; 8 or 16 bit), JPEG, BMP; grey or colour (alpha over
  white). The header is parsed first (:mod:`nesting.read.imageio`) and an image with more than
  ``max_pixels`` pixels is refused with an :class:`~nesting.errors.InputError` before it is
  decoded.
* **Styles** (``style``: ``"auto"``, ``"line"``, ``"filled"``). Line drawings: dark 1-3 px
  outlines on white (aliased or anti-aliased); the boundary is the stroke's centreline.
  Filled plans: parts dark on a light sheet, holes light; the sheet is the light region
  itself (a dark frame around it lies outside). See :mod:`nesting.read.raster_segment` for the
  segmentation (contour hierarchy) and the area formulas (grey-level coverage), which do not
  depend on the line width.
* **Scale** -- only from an explicit source, recorded in ``plan.scale``:

  - ``sheet_mm=(W, H)`` (or ``"600x400"``) alone: the detected sheet outline is W x H mm;
    px/mm is measured on both axes (line drawings: between the stroke centres of opposite
    sides), the anisotropy is reported, more than 3 % is refused, and S = W x H.
  - ``reference="X1,Y1,X2,Y2=40mm"`` (or ``(x1, y1, x2, y2, mm)``): two image points (x =
    column, y = row, as image viewers show them) a known distance apart -- the thesis's
    E = e / c (eq. 5.1-5.2).
  - ``px_per_mm``: given.
  - ``dpi_scale``: the print scale ``n`` of a 1:n drawing (``10`` or ``"1:10"``) together
    with the file's DPI metadata: px/mm = dpi / 25.4 / n.

  With none of them: InputError (CLI exit 3). With ``sheet_mm`` *and* another source the
  other source sets the scale and ``sheet_mm`` is the sheet when the image has no outline
  (otherwise a mismatch above 2 % is reported as a problem).
* **Coordinates.** Image pixels (row, col) are converted to mm (x right, y up) here and
  nowhere later; the origin is the sheet's lower-left corner (the image's when the image
  shows no sheet outline).
* **Blobs.** Regions below ``min_blob_mm2`` and dark marks enclosing no region (text,
  labels, dimension arrows, specks) are left out and listed in ``plan.ignored``.
* **Touching parts.** In a filled plan parts that touch merge into one dark region and are
  reported as one part: the utilisation is unaffected, the part count is lower. In a line
  drawing each closed outline stays its own region (a shared edge's stroke is split at its
  centre), so touching parts are counted separately -- but a pocket of free sheet closed
  off by touching parts cannot be told from a part and is counted as one (problem
  ``touching_outlines``: check the overlay). A part whose outline touches the *sheet*
  outline of a line drawing is not inside the sheet region and is left out (problem
  ``touches_sheet_outline``). Layouts with zero spacing (sparrow) are exact as filled plans
  with a margin between the parts and the sheet's frame, and exact as DXF.

Example
-------
>>> from nesting.report.render import render_plan
>>> from nesting.plan import Part, Plan, Sheet
>>> from shapely.geometry import box
>>> import cv2, os, tempfile
>>> plan = Plan(sheet=Sheet.rectangle(200.0, 100.0),
...             parts=(Part(id=1, outer=box(20, 20, 120, 70)),))
>>> img = render_plan(plan, px_per_mm=2.0).image
>>> path = os.path.join(tempfile.mkdtemp(), "p.png")
>>> _ = cv2.imwrite(path, img)
>>> got = read_plan_image(path, sheet_mm=(200, 100))
>>> round(got.parts[0].net_area_mm2 / got.sheet.area_mm2 * 100, 2)
25.0
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely import affinity, make_valid
from shapely.geometry import MultiPolygon, Polygon, box

from nesting.errors import InputError
from nesting.plan import Ignored, Part, Plan, Problem, Scale, Sheet, reading_order
from nesting.read.imageio import DEFAULT_MAX_PIXELS, ImageHeader, check_size, read_grey
from nesting.read.raster_segment import STYLES, Region, Segmentation, find_sheet, prepare, segment

DEFAULT_MIN_BLOB_MM2 = 10.0
"""Regions smaller than this (mm^2) are left out as blobs (a 3.5 mm hole is ~10 mm^2)."""

MAX_ANISOTROPY_PERCENT = 3.0
_SIMPLIFY_PX = 0.6  # polygon simplification: removes the pixel staircase (cut length ~1 %)
SHEET_MISMATCH_PERCENT = 2.0


@dataclass(frozen=True, kw_only=True)
class Reference:
    """A reference distance: two image points (x = column, y = row) ``length_mm`` apart."""

    x1: float
    y1: float
    x2: float
    y2: float
    length_mm: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.length_mm) and self.length_mm > 0):
            raise InputError(f"reference: length must be > 0 mm, got {self.length_mm!r}")
        if self.length_px == 0:
            raise InputError("reference: the two points coincide")

    @property
    def length_px(self) -> float:
        """e = sqrt((r_f - r_i)^2 + (c_f - c_i)^2) (thesis eq. 5.2)."""
        return math.hypot(self.x2 - self.x1, self.y2 - self.y1)

    @property
    def px_per_mm(self) -> float:
        """E = e / c (thesis eq. 5.1)."""
        return self.length_px / self.length_mm


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_REF_RE = re.compile(rf"^\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*=\s*"
                     rf"({_NUM})\s*(mm)?\s*$")
_SHEET_RE = re.compile(rf"^\s*({_NUM})\s*[xX*]\s*({_NUM})\s*(mm)?\s*$")


def parse_reference(text: str | Reference | tuple) -> Reference:
    """``"X1,Y1,X2,Y2=40mm"`` (pixels; x = column, y = row) -> :class:`Reference`."""
    if isinstance(text, Reference):
        return text
    if isinstance(text, tuple | list):
        if len(text) != 5:
            raise InputError(f"reference: expected (x1, y1, x2, y2, length_mm), got {text!r}")
        return Reference(x1=float(text[0]), y1=float(text[1]), x2=float(text[2]),
                         y2=float(text[3]), length_mm=float(text[4]))
    m = _REF_RE.match(str(text))
    if not m:
        raise InputError(f"reference: expected X1,Y1,X2,Y2=LENGTHmm (pixels, e.g. "
                         f"120,880,178,880=40mm), got {text!r}")
    x1, y1, x2, y2, length = (float(m.group(k)) for k in range(1, 6))
    return Reference(x1=x1, y1=y1, x2=x2, y2=y2, length_mm=length)


def parse_sheet(text: str | tuple) -> tuple[float, float]:
    """``"600x400"`` (mm) or ``(600, 400)`` -> ``(width_mm, height_mm)``, both > 0."""
    if isinstance(text, tuple | list):
        if len(text) != 2:
            raise InputError(f"sheet: expected (width_mm, height_mm), got {text!r}")
        w, h = float(text[0]), float(text[1])
    else:
        m = _SHEET_RE.match(str(text))
        if not m:
            raise InputError(f"sheet: expected WIDTHxHEIGHT in mm (e.g. 600x400), got {text!r}")
        w, h = float(m.group(1)), float(m.group(2))
    if not (w > 0 and h > 0 and math.isfinite(w) and math.isfinite(h)):
        raise InputError(f"sheet: expected width and height > 0 mm, got {w:g}x{h:g}")
    return w, h


def parse_print_scale(value: str | float) -> float:
    """Print scale denominator n of a 1:n drawing from ``10``, ``"10"`` or ``"1:10"``."""
    text = str(value).strip()
    m = re.match(rf"^(?:({_NUM})\s*:\s*)?({_NUM})$", text)
    if not m:
        raise InputError(f"dpi_scale: expected a print scale like 1:10 or 10, got {value!r}")
    num = float(m.group(1)) if m.group(1) else 1.0
    n = float(m.group(2)) / num
    if not (n > 0 and math.isfinite(n)):
        raise InputError(f"dpi_scale: expected a print scale > 0, got {value!r}")
    return n


def _region_polygon(region: Region) -> Polygon:
    """The region's contour as a polygon in continuous pixel coordinates, offset."""
    pts = region.contour[:, 0, :].astype(float) + 0.5
    if len(pts) >= 3:
        poly = make_valid(Polygon(pts))
        if isinstance(poly, Polygon):
            pass
        elif hasattr(poly, "geoms"):
            polys = [g for g in poly.geoms if isinstance(g, Polygon)]
            polys += [q for g in poly.geoms if isinstance(g, MultiPolygon) for q in g.geoms]
            poly = max(polys, key=lambda g: g.area) if polys else Polygon()
    else:
        poly = Polygon()
    if poly.is_empty or poly.area <= 0:
        x0, y0 = pts.min(axis=0)
        x1, y1 = pts.max(axis=0)
        poly = box(x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5)
    if region.offset_px:
        buf = poly.buffer(region.offset_px, join_style="mitre", mitre_limit=3.0)
        if isinstance(buf, MultiPolygon):
            buf = max(buf.geoms, key=lambda g: g.area)
        if isinstance(buf, Polygon) and not buf.is_empty and buf.area > 0:
            poly = buf
    poly = Polygon(poly.exterior.coords)
    simple = poly.simplify(_SIMPLIFY_PX)
    return simple if isinstance(simple, Polygon) and simple.area > 0 else poly


@dataclass(frozen=True, kw_only=True)
class _Transform:
    sx: float
    sy: float
    x0: float  # px (continuous) of x = 0
    y0: float  # px (continuous) of y = 0

    def poly(self, p: Polygon) -> Polygon:
        return affinity.affine_transform(
            p, [1.0 / self.sx, 0.0, 0.0, -1.0 / self.sy, -self.x0 / self.sx, self.y0 / self.sy])

    def point(self, x_px: float, y_px: float) -> tuple[float, float]:
        return (x_px - self.x0) / self.sx, (self.y0 - y_px) / self.sy

    def area(self, a_px: float) -> float:
        return max(a_px, 0.0) / (self.sx * self.sy)


def _choose_scale(*, header: ImageHeader | None, px_per_mm: float | None,
                  reference: Any, sheet_mm: tuple[float, float] | None,
                  dpi_scale: Any, name: str) -> Scale | None:
    """The scale from an explicit source, or None when only ``sheet_mm`` is given."""
    given = [k for k, v in (("px_per_mm", px_per_mm), ("reference", reference),
                            ("dpi_scale", dpi_scale)) if v is not None]
    if len(given) > 1:
        raise InputError(f"{name}: give one scale source, got {' and '.join(given)}")
    if px_per_mm is not None:
        v = float(px_per_mm)
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"px_per_mm: expected a number > 0, got {px_per_mm!r}")
        return Scale(px_per_mm=v, method="px_per_mm", detail=f"given: {v:g} px/mm")
    if reference is not None:
        ref = parse_reference(reference)
        return Scale(px_per_mm=ref.px_per_mm, method="reference",
                     detail=f"reference {ref.length_px:.2f} px = {ref.length_mm:g} mm "
                            f"({ref.x1:g},{ref.y1:g})-({ref.x2:g},{ref.y2:g})")
    if dpi_scale is not None:
        n = parse_print_scale(dpi_scale)
        if header is None or header.dpi_x is None or header.dpi_y is None:
            raise InputError(f"{name}: dpi_scale given but the image has no DPI metadata; "
                             "give --px-per-mm, --reference or --sheet instead")
        sx = header.dpi_x / 25.4 / n
        sy = header.dpi_y / 25.4 / n
        return Scale(px_per_mm=0.5 * (sx + sy), method="dpi", px_per_mm_x=sx, px_per_mm_y=sy,
                     detail=f"{header.dpi_x:g}x{header.dpi_y:g} dpi at 1:{n:g}")
    if sheet_mm is None:
        raise InputError(f"{name}: no scale: give --sheet WxH (the sheet outline's size in mm), "
                         "--reference X1,Y1,X2,Y2=Lmm, --px-per-mm, or --dpi-scale with DPI "
                         "metadata")
    return None


def plan_from_grey(grey: NDArray, *, px_per_mm: float | None = None, reference: Any = None,
                   sheet_mm: Any = None, dpi_scale: Any = None, style: str = "auto",
                   min_blob_mm2: float = DEFAULT_MIN_BLOB_MM2, name: str = "<image>",
                   header: ImageHeader | None = None) -> Plan:
    """Analyse a grey image already in memory (uint8 or uint16); see :func:`read_plan_image`."""
    grey = np.asarray(grey)
    if grey.ndim != 2 or grey.dtype not in (np.uint8, np.uint16):
        raise InputError(f"{name}: expected a 2-D uint8 or uint16 grey image, got "
                         f"{grey.dtype} {grey.shape}")
    if style not in STYLES:
        raise InputError(f"style: expected one of {', '.join(STYLES)}, got {style!r}")
    if not (math.isfinite(min_blob_mm2) and min_blob_mm2 >= 0):
        raise InputError(f"min_blob_mm2: expected a number >= 0, got {min_blob_mm2!r}")
    sheet_wh = None if sheet_mm is None else parse_sheet(sheet_mm)
    scale = _choose_scale(header=header, px_per_mm=px_per_mm, reference=reference,
                          sheet_mm=sheet_wh, dpi_scale=dpi_scale, name=name)
    prepared = prepare(grey, style=style, name=name)
    style_, _levels, _dark, tree, _hist = prepared
    rows, cols = grey.shape
    sheet_i = find_sheet(tree, (rows, cols), style_)
    if sheet_i is None and style_ == "line" and (scale is None or sheet_wh is None):
        raise InputError(f"{name}: no sheet outline found in the line drawing (no closed "
                         "outline enclosing 20 % of the image); give --sheet WxH and a scale")
    problems: list[Problem] = []
    # pass 1 (no blob filter) only to measure the sheet when it sets the scale
    if scale is None:
        seg0 = segment(grey, style=style_, min_blob_px=1e300, name=name, sheet_index=sheet_i,
                       prepared=prepared)
        scale = _scale_from_sheet(seg0, sheet_wh, name, grey)
    sx = scale.px_per_mm_x or scale.px_per_mm
    sy = scale.px_per_mm_y or scale.px_per_mm
    seg = segment(grey, style=style_, min_blob_px=min_blob_mm2 * sx * sy, name=name,
                  sheet_index=sheet_i, prepared=prepared)
    # origin: lower-left corner of the sheet
    if seg.sheet is not None:
        sheet_px = _region_polygon(seg.sheet)
        minx, _miny, _maxx, maxy = sheet_px.bounds
        tf = _Transform(sx=sx, sy=sy, x0=minx, y0=maxy)
        outline = tf.poly(sheet_px)
        area = tf.area(seg.sheet.area_px)
        if scale.method == "sheet":  # the user's W x H is the sheet: S = W x H exactly
            area = sheet_wh[0] * sheet_wh[1]
        w_mm, h_mm = _sheet_size_px(seg, sheet_px, grey)
        w_mm, h_mm = w_mm / sx, h_mm / sy
        if sheet_wh is not None and scale.method != "sheet":
            for label, got, want in (("width", w_mm, sheet_wh[0]), ("height", h_mm, sheet_wh[1])):
                dev = (got - want) / want * 100
                if abs(dev) > SHEET_MISMATCH_PERCENT:
                    problems.append(Problem(
                        code="sheet_size_mismatch",
                        message=f"detected sheet {label} {got:.1f} mm differs from the given "
                                f"{want:g} mm by {dev:+.1f} %", where=name))
        nominal = sheet_wh if scale.method == "sheet" else (w_mm, h_mm)
        sheet = Sheet(outline=outline, source="image", width_mm=float(nominal[0]),
                      height_mm=float(nominal[1]), area_mm2_measured=area)
    elif sheet_wh is not None and scale.method != "sheet":
        tf = _Transform(sx=sx, sy=sy, x0=0.0, y0=float(rows))
        sheet = Sheet.rectangle(*sheet_wh, source="option")
    else:  # filled plan without a frame: the page is the sheet
        tf = _Transform(sx=sx, sy=sy, x0=0.0, y0=float(rows))
        sheet = Sheet(outline=tf.poly(box(0, 0, cols, rows)), source="image",
                      area_mm2_measured=tf.area(float(rows * cols)))
    parts = _parts(seg, tf)
    ignored = _ignored(seg, tf)
    if seg.sheet is not None and style_ == "line":
        problems.extend(_touching_sheet(tree, seg, tf, min_blob_mm2 * sx * sy, name))
    if seg.sheet is not None and style_ == "filled":
        problems.extend(_notched_sheet(tree, seg, name))
    if seg.touching_regions:
        problems.append(Problem(
            code="touching_outlines",
            message=f"{seg.touching_regions} closed regions share outline strokes (touching "
                    "parts); in a line drawing a pocket of free sheet enclosed by touching "
                    "parts is counted as a part: check the overlay, or use a filled plan or "
                    "the DXF", where=name))
    info = {"style": style_, "image_width_px": cols, "image_height_px": rows,
            "stroke_px": round(seg.stroke_px, 3), "paper_level": seg.levels.paper,
            "ink_level": seg.levels.ink, "px_origin": [tf.x0, tf.y0],
            "px_per_mm_xy": [sx, sy], "frame": seg.frame, "sheet_is_page": seg.sheet_is_page,
            "min_blob_mm2": min_blob_mm2, "blob_count": len(seg.blobs)}
    if header is not None:
        info["image"] = header.to_dict()
    return Plan(sheet=sheet, parts=parts, source=name, kind="image", ignored=ignored,
                problems=tuple(problems), scale=scale, source_units="px", info=info)


def _stroke_centres(grey: NDArray, lut: NDArray[np.float64], lo: float, hi: float,
                    reach: int, lines: slice) -> float | None:
    """Distance between the ink-weighted centres of the vertical strokes near columns lo, hi.

    Median over the image rows ``lines``; None when a strip holds no ink.
    """
    out = []
    for edge in (lo, hi):
        a = max(int(np.floor(edge - reach)), 0)
        b = min(int(np.ceil(edge + reach)), grey.shape[1])
        strip = lut[grey[lines, a:b]]
        w = strip.sum(axis=1)
        ok = w > 0.5
        if ok.sum() < 3:
            return None
        pos = (strip[ok] * (np.arange(a, b) + 0.5)).sum(axis=1) / w[ok]
        out.append(float(np.median(pos)))
    return out[1] - out[0]


def _sheet_size_px(seg: Segmentation, sheet_px: Polygon,
                   grey: NDArray | None = None) -> tuple[float, float]:
    """Sheet width and height in px.

    Line drawing of an axis-parallel rectangle: distance between the stroke centres of
    opposite sides (median over the middle 80 % of the sides). Otherwise the bounding box,
    scaled to the measured area when it is a rectangle.
    """
    minx, miny, maxx, maxy = sheet_px.bounds
    wb, hb = maxx - minx, maxy - miny
    ratio = seg.sheet.area_px / (wb * hb) if wb * hb > 0 else 0.0
    rect = 0.97 < ratio < 1.03
    if rect and grey is not None and seg.style == "line":
        lut = seg.levels.lut()
        reach = int(np.ceil(seg.stroke_px)) + 3
        r0, r1 = int(miny + 0.1 * hb), int(maxy - 0.1 * hb)
        c0, c1 = int(minx + 0.1 * wb), int(maxx - 0.1 * wb)
        w = _stroke_centres(grey, lut, minx, maxx, reach, slice(r0, r1))
        h = _stroke_centres(grey.T, lut, miny, maxy, reach, slice(c0, c1))
        if w is not None and h is not None:
            return w, h
    if rect:
        k = math.sqrt(ratio)
        return wb * k, hb * k
    return wb, hb


def _scale_from_sheet(seg: Segmentation, sheet_wh: tuple[float, float], name: str,
                      grey: NDArray) -> Scale:
    if seg.sheet is None:
        if seg.style == "filled":  # the page is the sheet
            hb, wb = seg.shape
        else:
            raise InputError(f"{name}: --sheet sets the scale but no sheet outline was found")
    else:
        wb, hb = _sheet_size_px(seg, _region_polygon(seg.sheet), grey)
    sx, sy = wb / sheet_wh[0], hb / sheet_wh[1]
    mean = 0.5 * (sx + sy)
    aniso = (sx - sy) / mean * 100
    if abs(aniso) > MAX_ANISOTROPY_PERCENT:
        raise InputError(
            f"{name}: sheet {sheet_wh[0]:g}x{sheet_wh[1]:g} mm does not match the detected "
            f"outline {wb:.1f}x{hb:.1f} px (x {sx:.4g}, y {sy:.4g} px/mm, anisotropy "
            f"{aniso:+.1f} %); check --sheet (width along the image's x axis)")
    return Scale(px_per_mm=mean, method="sheet", px_per_mm_x=sx, px_per_mm_y=sy,
                 detail=f"sheet {sheet_wh[0]:g}x{sheet_wh[1]:g} mm = {wb:.1f}x{hb:.1f} px")


def _parts(seg: Segmentation, tf: _Transform) -> tuple[Part, ...]:
    outers = [tf.poly(_region_polygon(r)) for r in seg.parts]
    order = reading_order(outers)
    parts = []
    for new_id, k in enumerate(order, start=1):
        r = seg.parts[k]
        parts.append(Part(
            id=new_id, outer=outers[k], depth=r.depth,
            holes=tuple(tf.poly(_region_polygon(h)) for h in r.holes),
            outer_area_mm2_measured=tf.area(r.area_px),
            hole_areas_mm2_measured=tuple(tf.area(h.area_px) for h in r.holes)))
    return tuple(parts)


def _ignored(seg: Segmentation, tf: _Transform) -> tuple[Ignored, ...]:
    out = []
    for b in seg.blobs:
        x, y = tf.point(b.x_px, b.y_px)
        kind = "outside_sheet" if b.where == "outside" else "blob"
        tone = "light" if b.light else "dark"
        out.append(Ignored(kind=kind, x_mm=x, y_mm=y, area_mm2=tf.area(b.area_px),
                           detail=f"{tone} blob in the {b.where}" if b.where != "outside"
                           else f"{tone} mark outside the sheet"))
    if seg.frame and seg.sheet is not None:
        minx, miny, _, _ = tf.poly(_region_polygon(seg.sheet)).bounds
        out.append(Ignored(kind="frame", x_mm=minx, y_mm=miny,
                           detail="dark frame around the sheet (outside it)"))
    return tuple(out)


def _touching_sheet(tree: Any, seg: Segmentation, tf: _Transform, min_px: float,
                    name: str) -> list[Problem]:
    """Light regions sharing the sheet outline's stroke (parts touching the sheet edge)."""
    outline = tree.parent[seg.sheet.index]
    out = []
    if outline < 0:
        return out
    sx0, sy0, sx1, sy1 = _region_polygon(seg.sheet).bounds
    for h in tree.children(outline):
        if h == seg.sheet.index or tree.area[h] < max(min_px, 1.0):
            continue
        x, y, w, hh = (int(v) for v in __import__("cv2").boundingRect(tree.contours[h]))
        if x >= sx0 - 2 and y >= sy0 - 2 and x + w <= sx1 + 2 and y + hh <= sy1 + 2:
            cx, cy = tf.point(x + w / 2, y + hh / 2)
            out.append(Problem(code="touches_sheet_outline",
                               message=f"a closed region of {tf.area(float(tree.area[h])):.0f} "
                                       "mm2 shares the sheet outline's stroke and is left out; "
                                       "draw parts clear of the sheet edge",
                               where=f"{name} x={cx:.1f} y={cy:.1f}"))
    return out


def _rectangularity(contour: NDArray[np.int32]) -> float:
    import cv2

    (_, (w, h), _) = cv2.minAreaRect(contour)
    return float(abs(cv2.contourArea(contour)) / (w * h)) if w * h > 0 else 0.0


def _notched_sheet(tree: Any, seg: Segmentation, name: str) -> list[Problem]:
    """Filled plans: a rectangular frame around a notched light sheet -> parts touch the frame."""
    frame = tree.parent[seg.sheet.index]
    if frame < 0:
        return []
    outer, inner = _rectangularity(tree.contours[frame]), _rectangularity(seg.sheet.contour)
    if outer > 0.99 and inner < 0.98:
        return [Problem(code="parts_touch_frame",
                        message=f"the light sheet inside a rectangular frame is notched "
                                f"(fills {inner * 100:.1f} % of its rectangle): parts touching "
                                "the frame merge with it and are left out; leave a margin, or "
                                "use the DXF", where=name)]
    return []


def read_plan_image(path: str | os.PathLike, *, px_per_mm: float | None = None,
                    reference: Any = None, sheet_mm: Any = None, dpi_scale: Any = None,
                    style: str = "auto", max_pixels: int = DEFAULT_MAX_PIXELS,
                    min_blob_mm2: float = DEFAULT_MIN_BLOB_MM2) -> Plan:
    """Read a plan image and return its :class:`~nesting.plan.Plan` in mm.

    Parameters
    ----------
    path : path-like
        PNG, TIFF (first page, 8/16 bit), JPEG or BMP.
    px_per_mm : float, optional
        Scale given directly.
    reference : str or tuple, optional
        ``"X1,Y1,X2,Y2=40mm"``: two pixel points (x = column, y = row) a known distance apart.
    sheet_mm : str or (float, float), optional
        ``"600x400"`` or ``(600, 400)``: the sheet's size in mm. Alone, it sets the scale from
        the detected sheet outline; with another scale source it is the sheet when the image
        has none (and is checked against the outline when there is one).
    dpi_scale : str or float, optional
        Print scale n of a 1:n drawing (``"1:10"``); px/mm from the file's DPI metadata.
    style : {"auto", "line", "filled"}
    max_pixels : int
        Images with more pixels are refused before decoding.
    min_blob_mm2 : float
        Regions smaller than this (mm^2) are left out and listed as blobs.

    Returns
    -------
    Plan
        ``kind="image"``, ``scale`` set, measured areas on the sheet and parts, blobs in
        ``ignored``, facts (style, stroke width, levels, pixel origin) in ``info``.

    Raises
    ------
    InputError
        Unreadable or unknown file, too many pixels, no scale source, no sheet outline where
        one is needed, sheet size inconsistent with the outline, bad option values.
    """
    name = os.fspath(path)
    if not isinstance(max_pixels, int) or max_pixels <= 0:
        raise InputError(f"max_pixels: expected an integer > 0, got {max_pixels!r}")
    grey, header = read_grey(path, max_pixels=max_pixels)
    return plan_from_grey(grey, px_per_mm=px_per_mm, reference=reference, sheet_mm=sheet_mm,
                          dpi_scale=dpi_scale, style=style, min_blob_mm2=min_blob_mm2,
                          name=name, header=header)


def plot_overlay(plan: Plan, *, ax: Any = None, image: Any = None) -> Any:
    """Segmentation overlay of an image plan on its image (see :mod:`nesting.report.overlay`).

    ``image`` defaults to the file the plan was read from (``plan.source``).
    """
    from nesting.report.overlay import plot_overlay as _plot

    return _plot(plan.source if image is None else image, plan, ax=ax)


__all__ = ["DEFAULT_MAX_PIXELS", "DEFAULT_MIN_BLOB_MM2", "Reference", "check_size",
           "parse_print_scale", "parse_reference", "parse_sheet", "plan_from_grey", "plot_overlay",
           "read_plan_image"]
