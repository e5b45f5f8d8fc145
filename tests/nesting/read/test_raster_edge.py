"""Issue 14, problem 7: parts 0.5-3 mm from the sheet edge in plan images.

Renders made here with :func:`nesting.report.render.render_plan` (exact pixel coverage) at 1.5,
3 and 5 px/mm, line drawings and filled plans, one part near each sheet edge. Targets as in
test_raster: line drawings within 0.1 pp (0.05 pp at 5 px/mm), filled plans within 0.01 pp.
"""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import plan_from_grey
from nesting.report.render import exact_utilisation, render_plan

W, H = 300.0, 200.0


def edge_plan(d: float) -> Plan:
    parts = [box(d, 20, d + 40, 60), box(W - d - 40, 80, W - d, 120), box(100, d, 160, d + 30),
             box(180, H - d - 30, 240, H - d)]
    holed = Part(id=5, outer=box(120, 70, 200, 130), holes=(Point(160, 100).buffer(15, 64),))
    return Plan(sheet=Sheet.rectangle(W, H),
                parts=tuple(Part(id=i + 1, outer=p) for i, p in enumerate(parts)) + (holed,))


def g_of(plan):
    return sum(p.net_area_mm2 for p in plan.parts) / plan.sheet.area_mm2


LINE_CASES = [(px, d) for px in (1.5, 3.0, 5.0) for d in (0.5, 1.0, 2.0, 3.0)
              if (px, d) != (1.5, 0.5)]  # 2 px strokes 0.75 px apart: one stroke (a limit)


@pytest.mark.parametrize("px,d", LINE_CASES)
def test_line_drawing_parts_near_the_sheet_edge_stay_parts(px, d):
    plan = edge_plan(d)
    img = render_plan(plan, px_per_mm=px, style="line").image
    target = 0.05 if px >= 5 else 0.1
    for got in (plan_from_grey(img, px_per_mm=px), plan_from_grey(img, sheet_mm=(W, H))):
        assert len(got.parts) == 5
        assert "touches_sheet_outline" not in [p.code for p in got.problems] or d < 1.5
        assert abs(g_of(got) - exact_utilisation(plan)) * 100 < target
        assert got.sheet.area_mm2 == pytest.approx(W * H, rel=1e-3)
    by_sheet = plan_from_grey(img, sheet_mm=(W, H))
    assert by_sheet.scale.px_per_mm == pytest.approx(px, rel=1e-3)


@pytest.mark.parametrize("d", [1.0, 2.0, 3.0])
@pytest.mark.parametrize("px", [3.0, 5.0])
def test_filled_plan_parts_near_the_sheet_edge_stay_parts(px, d):
    plan = edge_plan(d)
    img = render_plan(plan, px_per_mm=px, style="filled").image
    got = plan_from_grey(img, px_per_mm=px)
    assert len(got.parts) == 5
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.01


@pytest.mark.parametrize("style,px", [("line", 1.5), ("line", 5.0), ("filled", 3.0)])
def test_pixel_ratio_utilisation_beside_the_scaled_one(style, px):
    # the thesis's g = (P - G) / S counted in pixels: no scale needed
    plan = edge_plan(2.0)
    img = render_plan(plan, px_per_mm=px, style=style).image
    got = plan_from_grey(img, sheet_mm=(W, H))
    ratio = got.info["utilisation_pixel_ratio"]
    assert abs(ratio - exact_utilisation(plan)) * 100 < (0.01 if style == "filled" else 0.1)
    from nesting.utilisation import utilisation

    d = utilisation(got, remnant=False).to_dict()
    assert d["utilisation_pixel_ratio_percent"] == pytest.approx(ratio * 100, rel=1e-12)
    assert d["headline"] == "scaled"
