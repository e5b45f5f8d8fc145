"""The scale of a plan image: the explicit sources parsed, and px/mm measured on the sheet.

A reference distance (two image points a known distance apart, the thesis's E = e / c, eqs.
5.1-5.2), a sheet size ``"600x400"``, a print scale ``"1:10"`` with the file's DPI, or a
given px/mm (:func:`_choose_scale`); with only the sheet size, px/mm on both axes from the
detected sheet outline (line drawings: between the stroke centres of opposite sides), its
anisotropy refused above ``MAX_ANISOTROPY_PERCENT`` (:func:`_scale_from_sheet`).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Polygon

from nesting.errors import InputError
from nesting.plan import Scale
from nesting.read.imageio import ImageHeader
from nesting.read.raster_geometry import _region_polygon
from nesting.read.raster_segment import Segmentation

MAX_ANISOTROPY_PERCENT = 3.0

#: Image scale bounds (``--px-per-mm``): a pixel from 1 m down to 0.1 um.
MIN_PX_PER_MM = 1e-3
MAX_PX_PER_MM = 1e4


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
        if not (MIN_PX_PER_MM <= v <= MAX_PX_PER_MM):
            raise InputError(f"px_per_mm: expected a number from {MIN_PX_PER_MM:g} to "
                             f"{MAX_PX_PER_MM:g} px/mm, got {px_per_mm!r}")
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


__all__ = ["Reference", "parse_print_scale", "parse_reference", "parse_sheet"]
