"""Overlay of an image plan's segmentation on the original image, to check it at a glance.

Sheet outline (blue), parts (green, numbered), holes (orange) and ignored blobs (red rings)
are drawn over a lightened copy of the original. :func:`overlay_image` returns an RGB array,
:func:`overlay_png` the PNG bytes (the CLI writes them), :func:`plot_overlay` an Axes.
The plan's polygons are mapped back to pixels with the transform the raster reader recorded
(``plan.info["px_origin"]`` and ``plan.info["px_per_mm_xy"]``).

Example
-------
>>> import numpy as np
>>> from shapely.geometry import box
>>> from nesting.plan import Part, Plan, Sheet
>>> from nesting.report.render import render_plan
>>> from nesting.read.raster import plan_from_grey
>>> src = Plan(sheet=Sheet.rectangle(100, 60), parts=(Part(id=1, outer=box(10, 10, 50, 40)),))
>>> img = render_plan(src, px_per_mm=2.0).image
>>> rgb = overlay_image(img, plan_from_grey(img, px_per_mm=2.0))
>>> rgb.shape == img.shape + (3,)
True
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Polygon

from nesting.errors import InputError
from nesting.plan import Plan

COLOURS = {  # RGB
    "sheet": (31, 119, 180),
    "part": (44, 160, 44),
    "hole": (255, 127, 14),
    "blob": (214, 39, 40),
}


def _to_px(plan: Plan) -> Any:
    try:
        x0, y0 = plan.info["px_origin"]
        sx, sy = plan.info["px_per_mm_xy"]
    except (KeyError, TypeError, ValueError):
        raise InputError(f"{plan.source}: overlay needs an image plan (px_origin and "
                         "px_per_mm_xy in plan.info)") from None

    def f(xy: NDArray[np.float64]) -> NDArray[np.float64]:
        xy = np.asarray(xy, dtype=float)
        return np.column_stack([x0 + xy[:, 0] * sx, y0 - xy[:, 1] * sy])

    return f


def _grey_of(image: Any) -> NDArray[np.uint8]:
    if isinstance(image, str | os.PathLike):
        from nesting.read.imageio import read_grey

        image, _ = read_grey(image)
    img = np.asarray(image)
    if img.ndim == 3:
        from nesting.read.imageio import to_grey

        img = to_grey(img)
    if img.dtype == np.uint16:
        img = (img // 257).astype(np.uint8)
    if img.dtype != np.uint8 or img.ndim != 2:
        raise InputError(f"overlay: expected a grey uint8/uint16 image, got {img.dtype} "
                         f"{img.shape}")
    return img


def overlay_image(image: Any, plan: Plan, *, numbers: bool = True) -> NDArray[np.uint8]:
    """RGB overlay of ``plan`` (read from this image) over the image.

    Parameters
    ----------
    image : ndarray or path-like
        The original image (grey or BGR array, or the file).
    plan : Plan
        The result of :func:`nesting.read.raster.read_plan_image` for this image.
    numbers : bool
        Write each part's id at its representative point.

    Returns
    -------
    ndarray of uint8, shape (rows, cols, 3), RGB
    """
    import cv2

    grey = _grey_of(image)
    to_px = _to_px(plan)
    base = (155 + grey.astype(np.uint16) * 100 // 255).astype(np.uint8)
    rgb = np.dstack([base, base, base])
    shift = 4
    mult = float(1 << shift)

    def pts(poly: Polygon) -> NDArray[np.int32]:
        xy = to_px(np.asarray(poly.exterior.coords)) - 0.5
        return np.round(xy * mult).astype(np.int32).reshape(-1, 1, 2)

    thick = max(1, int(round(min(grey.shape) / 600)))
    fill = rgb.copy()
    for part in plan.parts:
        cv2.fillPoly(fill, [pts(part.outer)], COLOURS["part"], cv2.LINE_AA, shift)
        for hole in part.holes:
            cv2.fillPoly(fill, [pts(hole)], COLOURS["hole"], cv2.LINE_AA, shift)
    rgb = cv2.addWeighted(fill, 0.45, rgb, 0.55, 0.0)
    for part in plan.parts:
        cv2.polylines(rgb, [pts(part.outer)], True, COLOURS["part"], thick, cv2.LINE_AA, shift)
        for hole in part.holes:
            cv2.polylines(rgb, [pts(hole)], True, COLOURS["hole"], thick, cv2.LINE_AA, shift)
    cv2.polylines(rgb, [pts(plan.sheet.outline)], True, COLOURS["sheet"], thick + 1,
                  cv2.LINE_AA, shift)
    radius = max(4, int(round(min(grey.shape) / 150)))
    for item in plan.ignored:
        if item.kind == "frame":
            continue
        (x, y), = to_px(np.array([[item.x_mm, item.y_mm]]))
        cv2.circle(rgb, (int(round(x)), int(round(y))), radius, COLOURS["blob"], thick,
                   cv2.LINE_AA)
    if numbers:
        font_scale = max(0.4, min(grey.shape) / 900)
        for part in plan.parts:
            p = part.polygon.representative_point()
            (x, y), = to_px(np.array([[p.x, p.y]]))
            text = str(part.id)
            (tw, th), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, font_scale, thick)
            org = (int(round(x - tw / 2)), int(round(y + th / 2)))
            cv2.putText(rgb, text, org, cv2.FONT_HERSHEY_SIMPLEX, font_scale, (0, 0, 0),
                        thick + 1, cv2.LINE_AA)
    return rgb


def overlay_png(image: Any, plan: Plan) -> bytes:
    """The overlay as PNG bytes (write them with :func:`metro.atomic.atomic_write`)."""
    import cv2

    rgb = overlay_image(image, plan)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - OpenCV always encodes uint8 RGB
        raise InputError("overlay: PNG encoding failed")
    return buf.tobytes()


def plot_overlay(image: Any, plan: Plan, *, ax: Any = None) -> Any:
    """Show the overlay on a matplotlib Axes (a new figure when ``ax`` is None).

    The image is shown in pixel coordinates; the legend names the colours.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 6))
    ax.imshow(overlay_image(image, plan), interpolation="nearest")
    n_blobs = sum(1 for i in plan.ignored if i.kind != "frame")
    handles = [Patch(color=np.array(COLOURS["sheet"]) / 255, label="sheet"),
               Patch(color=np.array(COLOURS["part"]) / 255, label=f"parts ({len(plan.parts)})"),
               Patch(color=np.array(COLOURS["hole"]) / 255,
                     label=f"holes ({sum(len(p.holes) for p in plan.parts)})"),
               Patch(color=np.array(COLOURS["blob"]) / 255, label=f"ignored ({n_blobs})")]
    # outside the image, so that it hides no part (bbox_inches="tight" keeps it in the PNG)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small",
              borderaxespad=0.0)
    ax.set_xlabel("column [px]")
    ax.set_ylabel("row [px]")
    ax.set_title(f"{os.path.basename(plan.source)}: segmentation")
    return ax
