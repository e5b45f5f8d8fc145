"""Utilisation metrics and the largest free rectangle, against closed forms and brute force."""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import ezdxf
import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from nesting.plan import Part, Plan, Sheet
from nesting.read.dxf import read_dxf
from nesting.remnant import largest_free_rectangle
from nesting.samples import thesis_like_plan
from nesting.utilisation import utilisation


def test_thesis_like_plan_closed_form():
    sample = thesis_like_plan()
    u = utilisation(sample.to_plan())
    # closed forms, independent of the polygons (samples.BulgeLoop.exact_area)
    assert u.utilisation == pytest.approx(sample.exact_utilisation, rel=1e-12)
    assert round(u.utilisation * 100, 2) == 60.24  # thesis section 5.6 value
    assert u.part_count == 7 and u.hole_count == 17 and u.pierce_count == 24
    assert u.scrap_area_mm2 == pytest.approx(240000 - u.used_area_mm2, rel=1e-12)
    assert u.utilisation_outer_only > u.utilisation
    # the remnant: between the flange (x <= 460) and the bracket arm (x >= 540, y >= 260)
    fr = u.free_rectangle
    assert (fr.x_mm, fr.y_mm, fr.width_mm, fr.height_mm) == pytest.approx((460, 260, 80, 140),
                                                                         abs=1e-6)


def test_metrics_of_a_simple_plan():
    sheet = Sheet.rectangle(200.0, 100.0)
    a = Part(id=1, outer=box(0, 0, 50, 40), holes=(box(10, 10, 20, 20), box(30, 10, 40, 20)))
    b = Part(id=2, outer=box(60, 0, 80, 100))
    u = utilisation(Plan(sheet=sheet, parts=(a, b)))
    assert u.parts_area_mm2 == 2000 + 2000 and u.holes_area_mm2 == 200
    assert u.utilisation == pytest.approx(3800 / 20000, rel=1e-15)
    assert u.cut_length_mm == pytest.approx(180 + 2 * 40 + 240, rel=1e-15)
    assert u.pierce_count == 4 and u.hole_count == 2
    assert u.utilisation_bbox == pytest.approx(3800 / (80 * 100), rel=1e-15)
    assert u.utilisation_strip == pytest.approx(3800 / (80 * 100), rel=1e-15)
    d = u.to_dict()
    assert d["parts"][0]["centroid_mm"]["x"] == pytest.approx(25.0, abs=1e-12)
    assert d["parts"][0]["bbox_mm"] == {"min_x": 0, "min_y": 0, "max_x": 50, "max_y": 40}
    fr = u.free_rectangle  # 120 x 100 to the right of part 2
    assert (fr.x_mm, fr.width_mm, fr.height_mm, fr.method) == (80, 120, 100, "vertex-grid")


def _brute_force(sheet, obstacles):
    """Largest free rectangle with corners on the vertex coordinates, by enumeration."""
    xs = sorted({c for o in [sheet, *obstacles] for c in (o.bounds[0], o.bounds[2])})
    ys = sorted({c for o in [sheet, *obstacles] for c in (o.bounds[1], o.bounds[3])})
    cand = [(x0, y0, x1, y1) for i, x0 in enumerate(xs) for x1 in xs[i + 1:]
            for j, y0 in enumerate(ys) for y1 in ys[j + 1:]]
    boxes = shapely.box(*np.array(cand).T)
    union = shapely.union_all(obstacles) if obstacles else shapely.Polygon()
    ok = ~shapely.intersects(boxes, union) | shapely.touches(boxes, union)
    ok &= shapely.covers(sheet, boxes)
    areas = np.where(ok, shapely.area(boxes), 0.0)
    return float(areas.max())


boxes_strategy = st.lists(st.tuples(st.integers(0, 9), st.integers(0, 5), st.integers(1, 4),
                                    st.integers(1, 3)), min_size=0, max_size=5)


@settings(max_examples=40, deadline=None)
@given(boxes_strategy)
def test_free_rectangle_exact_on_rectilinear_layouts(specs):
    sheet = box(0, 0, 12, 7)
    obstacles = []
    for x, y, w, h in specs:
        b = box(x, y, min(x + w, 12), min(y + h, 7))
        if all(not b.intersects(o) or b.touches(o) for o in obstacles):
            obstacles.append(b)
    r = largest_free_rectangle(sheet, obstacles)
    assert r.method == "vertex-grid"
    assert r.area_mm2 == pytest.approx(_brute_force(sheet, obstacles), abs=1e-9)
    rect = box(r.x_mm, r.y_mm, r.x_mm + r.width_mm, r.y_mm + r.height_mm)
    assert all(rect.intersection(o).area < 1e-9 for o in obstacles)


@settings(max_examples=15, deadline=None)
@given(boxes_strategy)
def test_uniform_grid_is_a_free_lower_bound(specs):
    sheet = box(0, 0, 12, 7)
    obstacles = []
    for x, y, w, h in specs:
        b = box(x + 0.137, y + 0.071, min(x + w, 12), min(y + h, 7))
        if all(not b.intersects(o) for o in obstacles):
            obstacles.append(b)
    exact = largest_free_rectangle(sheet, obstacles, max_lines=1000)
    coarse = largest_free_rectangle(sheet, obstacles, max_lines=3)
    # the vertex grid is used while the distinct vertex coordinates fit in max_lines per axis
    # (an obstacle flush with the sheet's edges adds only one line per axis)
    xs = {0.0, 12.0} | {c for o in obstacles for c in (o.bounds[0], o.bounds[2])}
    ys = {0.0, 7.0} | {c for o in obstacles for c in (o.bounds[1], o.bounds[3])}
    expected = "uniform-grid" if max(len(xs), len(ys)) > 3 else "vertex-grid"
    assert coarse.method == expected
    if expected == "vertex-grid":
        assert coarse.area_mm2 == pytest.approx(exact.area_mm2, rel=1e-12)
    assert coarse.area_mm2 <= exact.area_mm2 + 1e-9
    rect = box(coarse.x_mm, coarse.y_mm, coarse.x_mm + coarse.width_mm,
               coarse.y_mm + coarse.height_mm)
    assert sheet.covers(rect) and all(rect.intersection(o).area < 1e-9 for o in obstacles)


# ----------------------------------------------------------------------------- invariants

def _layout(draw_specs):
    """Non-overlapping discs and rings in a 5 x 3 grid of 40 mm cells on a 200 x 120 sheet."""
    parts = []
    for cell, (kind, r) in draw_specs.items():
        cx, cy = 20 + 40 * (cell % 5), 20 + 40 * (cell // 5)
        parts.append((kind, cx, cy, r))
    return parts


def _exact(parts, sheet_area):
    ap = 0.0
    for kind, _, _, r in parts:
        ap += math.pi * r * r - (math.pi * (r / 2) ** 2 if kind == "ring" else 0.0)
    return ap / sheet_area


def _write(path, parts, *, angle=0.0, shift=(0.0, 0.0)):
    ca, sa = math.cos(angle), math.sin(angle)

    def tr(x, y):
        return (ca * x - sa * y + shift[0], sa * x + ca * y + shift[1])

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    msp.add_lwpolyline([tr(0, 0), tr(200, 0), tr(200, 120), tr(0, 120)], close=True)
    for kind, cx, cy, r in parts:
        msp.add_circle(tr(cx, cy), r)
        if kind == "ring":
            msp.add_circle(tr(cx, cy), r / 2)
    doc.saveas(path)


layouts = st.dictionaries(st.integers(0, 14), st.tuples(st.sampled_from(["disc", "ring"]),
                                                       st.floats(2.0, 19.5)), min_size=1,
                          max_size=15)  # a sheet alone is refused (issue 14, problem 6)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(layouts, st.floats(0, 2 * math.pi), st.floats(-1e4, 1e4), st.floats(-1e4, 1e4))
def test_utilisation_bounded_exact_and_invariant(spec, angle, dx, dy):
    parts = _layout(spec)
    with tempfile.TemporaryDirectory() as d:
        p0, p1 = Path(d) / "a.dxf", Path(d) / "b.dxf"
        _write(p0, parts)
        _write(p1, parts, angle=angle, shift=(dx, dy))
        u0 = utilisation(read_dxf(p0), remnant=False)
        u1 = utilisation(read_dxf(p1), remnant=False)
    assert 0.0 <= u0.utilisation <= 1.0
    expected = _exact(parts, 200 * 120)
    # exact areas: only float rounding, scaled by the coordinates' magnitude (|shift| <= 1e4)
    assert u0.utilisation == pytest.approx(expected, rel=1e-12, abs=1e-15)
    assert u1.utilisation == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert u1.part_count == u0.part_count == len(parts)
    assert u1.cut_length_mm == pytest.approx(u0.cut_length_mm, rel=1e-9, abs=1e-9)


def test_plot_artists():
    import matplotlib.pyplot as plt

    from nesting.report.plot import plot_utilisation

    u = utilisation(thesis_like_plan().to_plan(chord_tolerance_mm=0.05))
    fig, ax = plt.subplots()
    assert plot_utilisation(u, ax=ax) is ax
    # sheet + 7 parts + the free rectangle
    assert len(ax.patches) == 1 + 7 + 1
    assert sorted(int(t.get_text()) for t in ax.texts) == list(range(1, 8))
    rect = ax.patches[-1]
    assert (rect.get_x(), rect.get_y(), rect.get_width(), rect.get_height()) == pytest.approx(
        (460, 260, 80, 140), abs=1e-6)
    assert ax.get_xlabel() == "x [mm]" and ax.get_ylabel() == "y [mm]"
    assert ax.get_aspect() == 1.0
    # holes are open: each part patch's path has one closed ring per contour, holes clockwise
    part = ax.patches[1]
    codes = part.get_path().codes
    assert (codes == 79).sum() == 1 + len(u.plan.parts[0].holes)  # 79 = CLOSEPOLY
