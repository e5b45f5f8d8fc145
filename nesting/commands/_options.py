"""Options shared by ``nesting analyze``, ``quote`` and ``batch``: how to read a plan.

One decorator, :func:`plan_options`, adds every input option and hands the command a single
``plan_opts`` (:class:`PlanOptions`); :func:`load_plan` reads a DXF or an image with them.
Only ``click`` is imported at module level (``--help`` stays fast).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import click

IMAGE_SUFFIXES = (".png", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp")
DXF_SUFFIXES = (".dxf",)
UNITS = ("mm", "cm", "m", "inch")
STYLES = ("auto", "line", "filled")
OPEN_LOOPS = ("exclude", "close")

_NUM = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"


class SheetSize(click.ParamType):
    """``WxH`` in mm, e.g. ``600x400``."""

    name = "WxH"

    def convert(self, value: Any, param: Any, ctx: Any) -> tuple[float, float]:
        if isinstance(value, tuple):
            return value
        m = re.fullmatch(rf"\s*({_NUM})\s*[xX*]\s*({_NUM})\s*(?:mm)?\s*", str(value))
        if not m or float(m.group(1)) <= 0 or float(m.group(2)) <= 0:
            self.fail(f"expected WxH in mm with W, H > 0 (e.g. 600x400), got {value!r}", param, ctx)
        return float(m.group(1)), float(m.group(2))


class Reference(click.ParamType):
    """``X1,Y1,X2,Y2=40mm``: two pixel points (column, row) a known distance apart."""

    name = "X1,Y1,X2,Y2=Dmm"

    def convert(self, value: Any, param: Any, ctx: Any) -> tuple[float, float, float, float, float]:
        if isinstance(value, tuple):
            return value
        m = re.fullmatch(rf"\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*=\s*"
                         rf"({_NUM})\s*(?:mm)?\s*", str(value))
        if not m:
            self.fail(f"expected X1,Y1,X2,Y2=Dmm (pixels, then the distance in mm, e.g. "
                      f"10,20,68,20=40mm), got {value!r}", param, ctx)
        x1, y1, x2, y2, d = (float(g) for g in m.groups())
        if d <= 0 or (x1, y1) == (x2, y2):
            self.fail(f"the two points must differ and the distance be > 0, got {value!r}",
                      param, ctx)
        return x1, y1, x2, y2, d


def _layers(value: str | None) -> tuple[str, ...] | None:
    if value is None:
        return None
    names = tuple(s.strip() for s in value.split(",") if s.strip())
    return names or None


@dataclass(frozen=True, kw_only=True)
class PlanOptions:
    """The input options of a plan-reading command (see ``nesting analyze --help``)."""

    sheet: tuple[float, float] | None = None
    units: str | None = None
    sheet_layer: str | None = None
    part_layers: tuple[str, ...] | None = None
    ignore_layers: tuple[str, ...] | None = None
    open_loops: str = "exclude"
    chord_tolerance_mm: float = 0.001
    join_tolerance_mm: float = 0.01
    edge_tolerance_mm: float = 0.5
    px_per_mm: float | None = None
    reference: tuple[float, float, float, float, float] | None = None
    style: str = "auto"
    max_pixels: int | None = None
    dpi_scale: str | None = None
    max_entities: int | None = None
    screenshot: bool = False
    sheet_colour: str | None = None
    part_colours: tuple[str, ...] | None = None


_KEYS = ("sheet", "units", "sheet_layer", "part_layers", "ignore_layers", "open_loops",
         "chord_tol", "join_tol", "edge_tol_mm", "px_per_mm", "reference", "style", "max_pixels",
         "dpi_scale", "max_entities", "screenshot", "sheet_colour", "part_colour")


def plan_options(func: Callable) -> Callable:
    """Add the plan input options; the command receives them as ``plan_opts``."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        v = {k: kwargs.pop(k) for k in _KEYS}
        kwargs["plan_opts"] = PlanOptions(
            sheet=v["sheet"], units=v["units"], sheet_layer=v["sheet_layer"],
            part_layers=_layers(v["part_layers"]), ignore_layers=_layers(v["ignore_layers"]),
            open_loops=v["open_loops"], chord_tolerance_mm=v["chord_tol"],
            join_tolerance_mm=v["join_tol"], edge_tolerance_mm=v["edge_tol_mm"],
            px_per_mm=v["px_per_mm"],
            reference=v["reference"], style=v["style"], max_pixels=v["max_pixels"],
            dpi_scale=v["dpi_scale"], max_entities=v["max_entities"],
            screenshot=v["screenshot"], sheet_colour=v["sheet_colour"],
            part_colours=tuple(v["part_colour"]) or None)
        return func(*args, **kwargs)

    opts = [
        click.option("--sheet", type=SheetSize(), default=None,
                     help="Sheet size WxH in mm (e.g. 600x400) when the plan has no sheet "
                          "outline; for images the detected sheet is this size (sets the scale)."),
        click.option("--units", type=click.Choice(UNITS), default=None,
                     help="DXF drawing units when $INSUNITS is 0 (unitless)."),
        click.option("--sheet-layer", default=None, help="DXF layer holding the sheet outline."),
        click.option("--part-layers", default=None,
                     help="Comma-separated DXF layers holding parts and holes (others ignored)."),
        click.option("--ignore-layers", default=None,
                     help="Comma-separated DXF layers to leave out (engraving, text)."),
        click.option("--open-loops", type=click.Choice(OPEN_LOOPS), default="exclude",
                     show_default=True, help="DXF contours that do not close: leave out or close "
                                             "with a straight line (gaps are reported)."),
        click.option("--chord-tol", type=click.FloatRange(min=1e-6), default=0.001,
                     show_default=True, help="Chordal tolerance for flattening arcs [mm]."),
        click.option("--join-tol", type=click.FloatRange(min=1e-9), default=0.01,
                     show_default=True, help="Largest gap between DXF piece ends that are "
                                             "chained [mm]."),
        click.option("--edge-tol-mm", type=click.FloatRange(min=0), default=0.5,
                     show_default=True, help="DXF parts reaching at most this far over the "
                                             "sheet edge are clipped to it and reported [mm]."),
        click.option("--px-per-mm", type=click.FloatRange(min=1e-3, max=1e4), default=None,
                     help="Image scale in pixels per mm (1e-3 to 1e4)."),
        click.option("--reference", type=Reference(), default=None,
                     help="Image scale from two pixel points (column,row) a known distance "
                          "apart: X1,Y1,X2,Y2=40mm (the thesis's E = e / c)."),
        click.option("--style", type=click.Choice(STYLES), default="auto", show_default=True,
                     help="Image drawing style: line drawing or filled plan."),
        click.option("--max-pixels", type=click.IntRange(min=1), default=None,
                     help="Refuse images with more pixels than this (default: the reader's)."),
        click.option("--max-entities", type=click.IntRange(min=1), default=None,
                     help="Refuse DXF drawings that expand (blocks, MINSERT arrays) to more "
                          "entities than this (default: the reader's, 1000000)."),
        click.option("--dpi-scale", default=None, metavar="1:N",
                     help="Image scale from the file's DPI metadata and the drawing's print "
                          "scale (e.g. 1:10)."),
        click.option("--screenshot", is_flag=True, default=False,
                     help="A colour screenshot of CAM software: parts and sheet told apart by "
                          "colour (found by clustering), labels and grid lines on top ignored."),
        click.option("--sheet-colour", default=None, metavar="#RRGGBB",
                     help="Screenshot: the sheet's colour (#RRGGBB or R,G,B); implies "
                          "--screenshot."),
        click.option("--part-colour", multiple=True, metavar="#RRGGBB",
                     help="Screenshot: a part fill colour (#RRGGBB or R,G,B); repeat for "
                          "several; implies --screenshot."),
    ]
    for opt in reversed(opts):
        wrapper = opt(wrapper)
    return wrapper


def plan_kind(path: str | Path) -> str:
    """``"dxf"`` or ``"image"`` from the file suffix; usage error (exit 2) otherwise."""
    suffix = Path(path).suffix.lower()
    if suffix in DXF_SUFFIXES:
        return "dxf"
    if suffix in IMAGE_SUFFIXES:
        return "image"
    raise click.UsageError(f"{path}: expected a DXF ({', '.join(DXF_SUFFIXES)}) or an image "
                           f"({', '.join(IMAGE_SUFFIXES)}), got suffix {suffix or '(none)'!r}")


def load_plan(path: str | Path, opts: PlanOptions) -> Any:
    """Read the plan at ``path`` (DXF or image) with ``opts`` into a :class:`nesting.plan.Plan`."""
    from metro.sniff import check_kind

    ctx = click.get_current_context(silent=True)
    check_kind(path, {"dxf", "png", "tiff", "jpeg", "bmp"},
               command=ctx.command_path if ctx is not None else "nesting",
               reads="nesting plans (DXF, PNG/TIFF/JPEG/BMP images)")
    kind = plan_kind(path)
    if kind == "dxf":
        image_only = [n for n, v in (("--px-per-mm", opts.px_per_mm),
                                     ("--reference", opts.reference),
                                     ("--max-pixels", opts.max_pixels),
                                     ("--dpi-scale", opts.dpi_scale),
                                     ("--sheet-colour", opts.sheet_colour),
                                     ("--part-colour", opts.part_colours)) if v is not None]
        if opts.screenshot:
            image_only.append("--screenshot")
        if opts.style != "auto":
            image_only.append("--style")
        if image_only:
            raise click.UsageError(f"{', '.join(image_only)}: for image input only, "
                                   f"{path} is a DXF")
        from nesting.read.dxf import read_dxf

        return read_dxf(path, units=opts.units, sheet_size=opts.sheet,
                        sheet_layer=opts.sheet_layer, part_layers=opts.part_layers,
                        ignore_layers=opts.ignore_layers,
                        chord_tolerance_mm=opts.chord_tolerance_mm,
                        join_tolerance_mm=opts.join_tolerance_mm, open_loops=opts.open_loops,
                        edge_tolerance_mm=opts.edge_tolerance_mm,
                        **({} if opts.max_entities is None
                           else {"max_entities": opts.max_entities}))
    dxf_only = [n for n, v in (("--units", opts.units), ("--sheet-layer", opts.sheet_layer),
                               ("--max-entities", opts.max_entities),
                               ("--part-layers", opts.part_layers),
                               ("--ignore-layers", opts.ignore_layers)) if v is not None]
    if dxf_only:
        raise click.UsageError(f"{', '.join(dxf_only)}: for DXF input only, {path} is an image")
    from nesting.read import raster

    kwargs: dict[str, Any] = {"style": opts.style, "sheet_mm": opts.sheet,
                              "px_per_mm": opts.px_per_mm, "reference": opts.reference,
                              "dpi_scale": opts.dpi_scale, "screenshot": opts.screenshot,
                              "sheet_colour": opts.sheet_colour,
                              "part_colours": opts.part_colours}
    if opts.max_pixels is not None:
        kwargs["max_pixels"] = opts.max_pixels
    return raster.read_plan_image(path, **kwargs)
