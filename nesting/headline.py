"""Which utilisation an image plan's headline shows: the scaled g or the pixel ratio.

An image plan has two utilisations (issue 14, problem 7):

* the **scaled** g = AP / S, the areas in mm; with ``--sheet WxH`` the scale is measured
  between the stroke centres of the sheet outline's sides and S is W x H, so this g is
  ``AP_px / (w_px * h_px)``, the sheet taken as the w x h px rectangle between those centres;
* the **pixel ratio** (P - G) / S counted in pixels (the thesis's own method), whose S is the
  sheet region's measured pixels: it needs no scale.

With any other scale source the two are the same number (one scale divides both areas). With
``--sheet`` they differ only when the sheet region is not the rectangle between the stroke
centres: a notched or non-rectangular sheet, parts drawn on its edge, a disturbed stroke. The
scale's own uncertainty is half a pixel at each of the four stroke centres, so ``1 / w_px + 1 /
h_px`` relative on the sheet's area (0.56 % for 600 x 400 mm at 1.5 px/mm). When the two g
differ by more than that, the rectangle is not the sheet and the headline is the pixel ratio;
otherwise the scaled g. The choice and its reason are in the JSON (``headline``,
``headline_reason``) and the text summary.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

HEADLINES = ("scaled", "pixel_ratio")


@dataclass(frozen=True, kw_only=True)
class Headline:
    """The utilisation a report leads with, and why.

    Parameters
    ----------
    kind : {"scaled", "pixel_ratio"}
    utilisation : float
        The headline g as a fraction.
    reason : str
        One sentence for the report.
    """

    kind: str
    utilisation: float
    reason: str


def scale_uncertainty(plan: Any) -> float | None:
    """Relative uncertainty of the sheet area ``w_px * h_px`` measured for ``--sheet``
    (half a pixel at each stroke centre), or None when the scale is not from the sheet."""
    if plan.scale is None or plan.scale.method != "sheet":
        return None
    size = plan.info.get("sheet_px")
    if not size or min(size) <= 0:
        return None
    return 1.0 / size[0] + 1.0 / size[1]


def choose_headline(plan: Any, scaled: float) -> Headline:
    """The headline of ``plan`` whose scaled utilisation (fraction) is ``scaled``."""
    ratio = plan.info.get("utilisation_pixel_ratio")
    if ratio is None:
        return Headline(kind="scaled", utilisation=scaled,
                        reason="areas in mm (no pixel ratio for this input)")
    u = scale_uncertainty(plan)
    if u is None:
        return Headline(kind="scaled", utilisation=scaled,
                        reason=f"the scale ({plan.scale.method}) divides both areas: the pixel "
                               "ratio is the same g")
    differ = abs(scaled - ratio) / ratio if ratio > 0 else (0.0 if scaled == 0 else float("inf"))
    if differ > u:
        return Headline(kind="pixel_ratio", utilisation=ratio, reason=(
            f"the scaled g ({scaled * 100:.3f} %) and the pixel ratio ({ratio * 100:.3f} %) "
            f"differ by {differ * 100:.2f} %, more than the scale's uncertainty "
            f"({u * 100:.2f} %): the sheet region is not the rectangle between the stroke "
            "centres of its outline (a notched sheet, parts on its edge); the pixel ratio "
            "needs no scale"))
    return Headline(kind="scaled", utilisation=scaled, reason=(
        f"the scaled g and the pixel ratio agree within the scale's uncertainty "
        f"({u * 100:.2f} %, half a pixel at each stroke centre of the sheet outline)"))
