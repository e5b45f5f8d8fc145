"""The exact-coverage renderer (nesting.report.render) against closed forms and brute-force
sampling."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely import contains_xy
from shapely.geometry import Point, Polygon, box

from nesting.errors import InputError
from nesting.plan import Part, Plan, Sheet
from nesting.report.render import (
    coverage,
    exact_utilisation,
    random_plan,
    render_plan,
    thesis_plan_rendering,
)


def test_axis_aligned_box_coverage_is_exact():
    # box [0.25, 2.0] x [0.5, 1.0] in a 2 x 3 px image (1 px/mm, top edge y = 2): it lies in
    # row 1 (y 0..1 is row 1), covering 0.75, 1.0 of columns 0, 1 at half height
    cov = coverage([box(0.25, 0.5, 2.0, 1.0)], (2, 3), px_per_mm=1.0, x0_mm=0.0, y1_mm=2.0)
    assert cov[0].tolist() == [0, 0, 0]
    assert cov[1] == pytest.approx([0.375, 0.5, 0.0], abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0.5, 19.5), st.floats(0.5, 14.5)), min_size=3, max_size=7),
       st.floats(0.7, 3.0))
def test_coverage_sums_to_polygon_area(points, scale):
    """Sum of coverage / s^2 is the polygon's area; the y midpoint rule errs only at vertices."""
    poly = Polygon(points).buffer(0)
    if poly.is_empty or poly.area < 1.0:
        return
    shape = (int(16 * scale) + 1, int(21 * scale) + 1)
    k = 16
    cov = coverage([poly], shape, px_per_mm=scale, x0_mm=0.0, y1_mm=16.0, subrows=k)
    # The midpoint rule in y is exact where the cross-section width is linear in y, i.e.
    # in every sub-row without a vertex. In a sub-row holding a vertex it errs by at most
    # (sub-row height) x (the polygon's width within that sub-row): a sliver vertex can
    # sweep many pixels of width inside one sub-row.
    h = 1.0 / (k * scale)  # sub-row height [mm]
    rows = set()
    for g in getattr(poly, "geoms", [poly]):
        for ring in [g.exterior, *g.interiors]:
            rows.update(int((16.0 - y) // h) for _, y in ring.coords)
    tol = 1e-9
    for r in rows:
        band = poly.intersection(box(-1.0, 16.0 - (r + 1) * h, 30.0, 16.0 - r * h))
        if not band.is_empty:
            tol += h * (band.bounds[2] - band.bounds[0])
    assert cov.sum() / scale**2 == pytest.approx(poly.area, abs=tol)


def test_coverage_matches_brute_force_sampling():
    disc = Point(6.3, 4.1).buffer(3.7, quad_segs=64)
    ring = disc.difference(Point(6.3, 4.1).buffer(1.2, quad_segs=64))
    shape = (10, 13)
    cov = coverage([ring], shape, px_per_mm=1.0, x0_mm=0.0, y1_mm=9.0, subrows=32)
    n = 64  # 64 x 64 samples per pixel: sampling error about 1/64 on edge pixels
    off = (np.arange(n) + 0.5) / n
    rr, cc = np.mgrid[0:shape[0], 0:shape[1]]
    xs = cc[..., None, None] + off[None, None, None, :]
    ys = 9.0 - (rr[..., None, None] + off[None, None, :, None])
    xs, ys = np.broadcast_arrays(xs, ys)
    brute = contains_xy(ring, xs, ys).mean(axis=(2, 3))
    assert np.abs(cov - brute).max() < 0.03


def test_line_drawing_ink_equals_stroke_area():
    """A w px stroke centred on a rectangle's outline: ink = perimeter x w + 4 mitre corners."""
    plan = Plan(sheet=Sheet.rectangle(100.0, 60.0), parts=())
    s, w = 2.0, 3.0
    r = render_plan(plan, px_per_mm=s, style="line", stroke_px=w, margin_mm=5.0)
    ink_px = (255 - r.image.astype(float)).sum() / 255
    expected = 2 * (100 + 60) * s * w  # mitre corners: outer adds w^2/4 x 4, inner removes it
    assert ink_px == pytest.approx(expected, abs=0.6 * 2 * (100 + 60) * s / 255 + 1.0)


def test_filled_rendering_levels_and_frame():
    plan = Plan(sheet=Sheet.rectangle(50.0, 40.0), parts=(Part(id=1, outer=box(10, 10, 30, 30)),))
    r = render_plan(plan, px_per_mm=2.0, style="filled", margin_mm=5.0, frame_px=3.0)
    img = r.image
    col, row = (int(v) for v in r.to_px(20.0, 20.0))
    assert img[row, col] == 0  # part: ink
    col, row = (int(v) for v in r.to_px(40.0, 35.0))
    assert img[row, col] == 230  # sheet level
    assert img[0, 0] == 255  # page outside the frame
    # the 3 px frame lies just outside the sheet edge x = 0 (column 10 at 2 px/mm)
    row = int(r.to_px(0.0, 20.0)[1])
    assert img[row, 7:10].tolist() == [0, 0, 0] and img[row, 10] == 230 and img[row, 6] == 255


def test_style_rejected():
    plan = Plan(sheet=Sheet.rectangle(10.0, 10.0), parts=())
    with pytest.raises(InputError, match="style: expected one of line, filled, got 'dots'"):
        render_plan(plan, px_per_mm=1.0, style="dots")


def test_random_plan_is_valid_and_seeded():
    a, b = random_plan(3), random_plan(3)
    assert exact_utilisation(a) == exact_utilisation(b)
    assert 0 < exact_utilisation(a) < 1
    outers = [p.outer for p in a.parts if p.depth == 1]
    for i, p in enumerate(outers):  # top-level parts are disjoint with the gap
        for q in outers[i + 1:]:
            assert p.distance(q) >= 5.0 - 1e-9


def test_thesis_rendering_reference_bar():
    r = thesis_plan_rendering()
    x1, y1, x2, y2 = r.reference_px
    assert math.hypot(x2 - x1, y2 - y1) / r.reference_mm == pytest.approx(1.45, rel=1e-12)
    assert r.reference.endswith("=40mm")
    # the file in data/samples is this rendering
    from metro.resources import data_path
    from nesting.read.imageio import read_grey

    grey, header = read_grey(data_path("samples/thesis-plan.png"))
    assert grey.shape == r.image.shape
    assert np.abs(grey.astype(int) - r.image).max() <= 1
    assert header.dpi_x == pytest.approx(1450 * 0.0254)


def test_coverage_of_a_sliver_vertex():
    """The case hypothesis found: a vertex sweeping 9 mm of width inside one sub-row."""
    poly = Polygon([(1.0, 2.0), (1.0, 0.984375), (10.0, 1.0)])
    scale, k = 2.0, 16
    cov = coverage([poly], (int(16 * scale) + 1, int(21 * scale) + 1), px_per_mm=scale,
                   x0_mm=0.0, y1_mm=16.0, subrows=k)
    h = 1.0 / (k * scale)
    # three vertices, the widest sub-row band is the sliver's 9 mm
    assert cov.sum() / scale**2 == pytest.approx(poly.area, abs=3 * h * 9.0)
