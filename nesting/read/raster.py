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
  segmentation (contour hierarchy; levels and style in :mod:`nesting.read.raster_mask`) and
  :mod:`nesting.read.raster_coverage` for the area formulas (grey-level coverage), which do
  not depend on the line width.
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

  The sources are parsed and measured in :mod:`nesting.read.raster_scale`.

  With none of them: InputError (CLI exit 3). With ``sheet_mm`` *and* another source the
  other source sets the scale and ``sheet_mm`` is the sheet when the image has no outline
  (otherwise a mismatch above 2 % is reported as a problem).
* **Coordinates.** Image pixels (row, col) are converted to mm (x right, y up) here (with
  :mod:`nesting.read.raster_geometry`) and nowhere later; the origin is the sheet's
  lower-left corner (the image's when the image shows no sheet outline).
* **Blobs.** Regions below ``min_blob_mm2`` and dark marks enclosing no region (text,
  labels, dimension arrows, specks) are left out and listed in ``plan.ignored``.
* **Touching parts.** In a filled plan parts that touch merge into one dark region and are
  reported as one part: the utilisation is unaffected, the part count is lower. In a line
  drawing each closed outline stays its own region (a shared edge's stroke is split at its
  centre), so touching parts are counted separately -- but a pocket of free sheet closed
  off by touching parts cannot be told from a part and is counted as one (problem
  ``touching_outlines``: check the overlay). The sheet of a line drawing is the outermost
  closed stroke: a part whose outline touches or merges with the *sheet* outline (drawn 1-2
  mm from the edge at 1.5 px/mm) is a part, measured with its own stroke only (problem
  ``touches_sheet_outline`` names it), and the sheet's area is then taken from the outer
  boundary of that stroke less half its width. Layouts with zero spacing (sparrow) are exact
  as filled plans with a margin between the parts and the sheet's frame, and exact as DXF.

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

import dataclasses
import math
import os
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import box

from nesting.errors import InputError
from nesting.plan import Plan, Problem, Sheet
from nesting.read.imageio import DEFAULT_MAX_PIXELS, ImageHeader, check_size, decode_grey
from nesting.read.raster_geometry import _ignored, _parts, _region_polygon, _Transform
from nesting.read.raster_mask import STYLES, prepare
from nesting.read.raster_scale import _choose_scale, _scale_from_sheet, _sheet_size_px, parse_sheet
from nesting.read.raster_segment import Segmentation, find_sheet, segment

DEFAULT_MIN_BLOB_MM2 = 10.0
"""Regions smaller than this (mm^2) are left out as blobs (a 3.5 mm hole is ~10 mm^2)."""

SHEET_MISMATCH_PERCENT = 2.0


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
    sheet_size_px = None
    if seg.sheet is not None:
        sheet_px = _region_polygon(seg.sheet)
        minx, _miny, _maxx, maxy = sheet_px.bounds
        tf = _Transform(sx=sx, sy=sy, x0=minx, y0=maxy)
        outline = tf.poly(sheet_px)
        area = tf.area(seg.sheet.area_px)
        if scale.method == "sheet":  # the user's W x H is the sheet: S = W x H exactly
            area = sheet_wh[0] * sheet_wh[1]
        w_px, h_px = _sheet_size_px(seg, sheet_px, grey)
        sheet_size_px = [float(w_px), float(h_px)]
        w_mm, h_mm = w_px / sx, h_px / sy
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
    info = {"utilisation_pixel_ratio": _pixel_ratio(seg, rows * cols), "style": style_,
            "image_width_px": cols, "image_height_px": rows,
            "stroke_px": round(seg.stroke_px, 3), "paper_level": seg.levels.paper,
            "ink_level": seg.levels.ink, "px_origin": [tf.x0, tf.y0],
            "px_per_mm_xy": [sx, sy], "frame": seg.frame, "sheet_is_page": seg.sheet_is_page,
            "min_blob_mm2": min_blob_mm2, "blob_count": len(seg.blobs),
            "sheet_px": sheet_size_px}
    if header is not None:
        info["image"] = header.to_dict()
    return Plan(sheet=sheet, parts=parts, source=name, kind="image", ignored=ignored,
                problems=tuple(problems), scale=scale, source_units="px", info=info)


def _pixel_ratio(seg: Segmentation, page_px: int) -> float | None:
    """The thesis's g = (P - G) / S counted in pixels (no scale): parts' net pixel area over
    the sheet's (the page's when there is no sheet outline)."""
    s_px = seg.sheet.area_px if seg.sheet is not None else float(page_px)
    if s_px <= 0:
        return None
    net = sum(p.area_px - sum(h.area_px for h in p.holes) for p in seg.parts)
    return float(net / s_px)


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
                                       "mm2 shares the sheet outline's stroke (a part on or "
                                       "near the sheet edge); taken as a part inside the "
                                       "outermost closed stroke: check the overlay",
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
                    min_blob_mm2: float = DEFAULT_MIN_BLOB_MM2, screenshot: bool = False,
                    sheet_colour: Any = None, part_colours: Any = None) -> Plan:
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
    screenshot : bool
        A colour screenshot of CAM software: pixels classified by colour (parts, sheet,
        labels and grid lines on top; :mod:`nesting.read.raster_colour`) into a filled plan.
        Implied by ``sheet_colour`` or ``part_colours``.
    sheet_colour : str or (R, G, B), optional
        The sheet's colour (``"#d2d2d2"`` or ``"210,210,210"``); default: by clustering.
    part_colours : sequence of colours, optional
        The parts' fill colours; default: by clustering.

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
    screenshot = screenshot or sheet_colour is not None or part_colours is not None
    decoded = decode_grey(path, max_pixels=max_pixels, colour=screenshot)
    grey, colours = decoded.grey, None
    if screenshot:
        from nesting.read.raster_colour import screenshot_grey

        if decoded.colour is None:
            raise InputError(f"{name}: a colour screenshot was asked for (--screenshot, "
                             "--sheet-colour, --part-colour) but the image is grey")
        if style == "line":
            raise InputError(f"{name}: a colour screenshot is read as a filled plan; "
                             "--style line does not apply")
        grey, colours = screenshot_grey(decoded.colour, sheet_colour=sheet_colour,
                                        part_colours=part_colours, name=name)
        style = "filled"
    plan = plan_from_grey(grey, px_per_mm=px_per_mm, reference=reference,
                          sheet_mm=sheet_mm, dpi_scale=dpi_scale, style=style,
                          min_blob_mm2=min_blob_mm2, name=name, header=decoded.header)
    if colours is not None:
        plan = dataclasses.replace(plan, info={**plan.info, "colours": colours})
    said = tuple(Problem(code="decoder_warning", message=f"the image decoder reported: {m}; "
                         "the file may be damaged and the result wrong (check the overlay)",
                         where="") for m in decoded.decoder_messages)
    if decoded.header.format != "png":  # issue #18: damage no decoder can see
        said += (Problem(code="no_checksum", where="", message=(
            f"{decoded.header.format.upper()} files carry no checksum: a damaged byte can "
            "change the image, and the result, without any error; check the overlay, or "
            "use PNG")),)
    return dataclasses.replace(plan, problems=said + plan.problems) if said else plan


def plot_overlay(plan: Plan, *, ax: Any = None, image: Any = None) -> Any:
    """Segmentation overlay of an image plan on its image (see :mod:`nesting.report.overlay`).

    ``image`` defaults to the file the plan was read from (``plan.source``).
    """
    from nesting.report.overlay import plot_overlay as _plot

    return _plot(plan.source if image is None else image, plan, ax=ax)


__all__ = ["DEFAULT_MAX_PIXELS", "DEFAULT_MIN_BLOB_MM2", "check_size", "plan_from_grey",
           "plot_overlay", "read_plan_image"]
