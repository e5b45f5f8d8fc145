"""Plots of a plan's utilisation (matplotlib; never shown or saved here).

Example
-------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from nesting.samples import thesis_like_plan
>>> from nesting.utilisation import utilisation
>>> ax = plot_utilisation(utilisation(thesis_like_plan().to_plan(chord_tolerance_mm=0.1)))
>>> ax.get_xlabel()
'x [mm]'
"""

from __future__ import annotations

from typing import Any

import numpy as np

from nesting.utilisation import Utilisation

PART_COLOUR = "#4c72b0"
SHEET_COLOUR = "#f2f2f2"
FREE_COLOUR = "#55a868"
IGNORED_COLOUR = "#c44e52"


def _ring_path(coords_list: list[np.ndarray]) -> Any:
    from matplotlib.path import Path as MPath

    verts, codes = [], []
    for c in coords_list:
        c = np.asarray(c)[:, :2]
        verts.append(c)
        codes += [MPath.MOVETO] + [MPath.LINETO] * (len(c) - 2) + [MPath.CLOSEPOLY]
    return MPath(np.vstack(verts), codes)


def plot_utilisation(result: Utilisation, *, ax: Any = None, numbers: bool = True) -> Any:
    """Draw the sheet, the parts (holes open, numbered), the free rectangle, ignored items.

    Parameters
    ----------
    result : Utilisation
    ax : matplotlib Axes or None
        Draw into this; a new figure when None.
    numbers : bool
        Write part ids at the part centroids (skipped above 300 parts).

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import PathPatch, Rectangle

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 6))
    plan = result.plan
    sheet = plan.sheet.outline
    ax.add_patch(PathPatch(_ring_path([np.asarray(sheet.exterior.coords)]), facecolor=SHEET_COLOUR,
                           edgecolor="black", lw=1.0, label="sheet"))
    from shapely.geometry.polygon import orient

    for k, p in enumerate(plan.parts):
        # outer counter-clockwise, holes clockwise: matplotlib's nonzero rule leaves holes open
        poly = orient(p.polygon if p.holes else p.outer, sign=1.0)
        rings = [np.asarray(poly.exterior.coords)] + [np.asarray(r.coords)
                                                      for r in poly.interiors]
        ax.add_patch(PathPatch(_ring_path(rings), facecolor=PART_COLOUR, edgecolor="black",
                               lw=0.5, alpha=0.85, label="parts" if k == 0 else None))
    if numbers and len(result.parts) <= 300:
        from shapely.geometry import Point

        for m, p in zip(result.parts, plan.parts, strict=True):
            at = m.centroid_mm
            if p.holes and not p.polygon.contains(Point(at)):  # e.g. a flange: label on material
                q = p.polygon.representative_point()
                at = (q.x, q.y)
            ax.annotate(str(m.id), at, ha="center", va="center", fontsize=7, color="black",
                        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "alpha": 0.7,
                              "lw": 0})
    fr = result.free_rectangle
    if fr is not None and fr.area_mm2 > 0:
        ax.add_patch(Rectangle((fr.x_mm, fr.y_mm), fr.width_mm, fr.height_mm, fill=False,
                               edgecolor=FREE_COLOUR, lw=1.5, ls="--",
                               label=f"largest free rectangle {fr.width_mm:.0f} x "
                                     f"{fr.height_mm:.0f} mm"))
    if plan.ignored:
        xy = np.array([(i.x_mm, i.y_mm) for i in plan.ignored])
        ax.plot(xy[:, 0], xy[:, 1], "x", color=IGNORED_COLOUR, ms=5, ls="none",
                label=f"ignored ({len(plan.ignored)})")
    minx, miny, maxx, maxy = sheet.bounds
    pad = 0.02 * max(maxx - minx, maxy - miny)
    ax.set_xlim(minx - pad, maxx + pad)
    ax.set_ylim(miny - pad, maxy + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"g = {result.utilisation * 100:.2f} %  ({result.part_count} parts)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=4, fontsize=7,
              frameon=False)
    return ax
