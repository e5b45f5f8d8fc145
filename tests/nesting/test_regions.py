"""Classification of closed contours: even-odd containment depth, sheet from option or layer."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from nesting.errors import InputError
from nesting.regions import Loop, classify


def L(poly, layer=None, area=None):  # noqa: N802 - short helper
    return Loop(polygon=poly, layer=layer, area_mm2=area)


def nested_loops():
    return [
        L(box(0, 0, 500, 300)),              # sheet          depth 0
        L(box(10, 10, 210, 210)),            # part A         depth 1
        L(box(30, 30, 190, 190)),            # hole of A      depth 2
        L(Point(110, 110).buffer(60, 64)),   # part B in hole depth 3
        L(Point(110, 110).buffer(20, 64)),   # hole of B      depth 4
        L(Point(110, 110).buffer(10, 64)),   # part C in B's hole depth 5
        L(box(250, 10, 300, 60)),            # part D         depth 1
    ]


def test_even_odd_depths():
    c = classify(nested_loops())
    assert c.sheet.source == "outline" and c.sheet.area_mm2 == 150000
    by_depth = sorted((p.depth, len(p.holes)) for p in c.parts)
    assert by_depth == [(1, 0), (1, 1), (3, 1), (5, 0)]
    # every part's holes lie inside its outer contour
    for p in c.parts:
        assert all(p.outer.contains(h) for h in p.holes)
    assert sorted(p.id for p in c.parts) == [1, 2, 3, 4]


def test_reading_order_numbering():
    c = classify(nested_loops())
    tops = [p.outer.bounds[3] for p in c.parts]
    assert tops == sorted(tops, reverse=True)


def test_several_outer_contours_need_a_sheet():
    loops = nested_loops()[1:]
    with pytest.raises(InputError, match="no sheet outline: 2 outermost contours; give the sheet "
                                         "size with --sheet WxH or its layer with --sheet-layer"):
        classify(loops, source="p.dxf")


def test_sheet_size_given_without_outline_places_the_sheet_at_the_parts_corner():
    c = classify(nested_loops()[1:], sheet_size=(400.0, 250.0))
    assert c.sheet.source == "option"
    assert c.sheet.outline.bounds == (10.0, 10.0, 410.0, 260.0)
    assert len(c.parts) == 4


def test_sheet_size_matching_the_outline_uses_the_outline():
    c = classify(nested_loops(), sheet_size=(500.0, 300.0))
    assert c.sheet.source == "outline" and len(c.parts) == 4


def test_sheet_size_too_small_refused():
    with pytest.raises(InputError, match=r"the parts span 290.000 x 200.000 mm, more than the "
                                         r"sheet --sheet 100x100"):
        classify(nested_loops()[1:], sheet_size=(100.0, 100.0), source="p.dxf")


def test_single_outer_contour_with_sheet_size_of_another_size_is_a_part():
    c = classify([L(box(0, 0, 100, 50))], sheet_size=(600.0, 400.0))
    assert len(c.parts) == 1 and c.sheet.area_mm2 == 240000


def test_layers():
    loops = [L(box(0, 0, 500, 300), "Sheet"), L(box(10, 10, 60, 60), "CUT"),
             L(box(20, 20, 30, 30), "CUT"), L(box(100, 10, 150, 60), "ENGRAVE"),
             L(box(600, 0, 650, 50), "CUT"), L(box(1, 1, 2, 2), "sheet")]
    c = classify(loops, sheet_layer="SHEET", ignore_layers=["engrave"])
    assert c.sheet.source == "layer" and c.sheet.area_mm2 == 150000
    assert len(c.parts) == 1 and len(c.parts[0].holes) == 1
    kinds = sorted(i.kind for i in c.ignored)
    assert kinds == ["layer", "layer", "outside_sheet"]
    c2 = classify(loops, sheet_layer="SHEET", part_layers=["ENGRAVE"])
    assert len(c2.parts) == 1 and c2.parts[0].outer.bounds == (100, 10, 150, 60)
    with pytest.raises(InputError, match="no closed contour on sheet layer 'BORDER'"):
        classify(loops, sheet_layer="BORDER")


def test_duplicates_and_overlaps_reported():
    loops = [L(box(0, 0, 500, 300)), L(box(10, 10, 60, 60)), L(box(10, 10, 60, 60)),
             L(box(50, 50, 100, 100))]
    c = classify(loops)
    codes = [p.code for p in c.problems]
    assert codes == ["duplicate_contour_removed", "overlap"]
    assert "x=" in c.problems[1].where
    assert len(c.parts) == 2


def test_exact_areas_passed_through():
    loops = [L(box(0, 0, 100, 100), area=10000.0), L(Point(50, 50).buffer(10, 8), area=314.159),
             L(Point(50, 50).buffer(5, 8), area=78.54)]
    c = classify(loops)
    (p,) = c.parts
    assert p.outer_area_mm2 == 314.159 and p.hole_areas_mm2 == (78.54,)


def test_empty_refused():
    with pytest.raises(InputError, match="no closed contours found"):
        classify([], source="e.dxf")


def test_rectangle_outline_of_another_size_than_sheet_option_is_flagged():
    c = classify(nested_loops(), sheet_size=(800.0, 600.0))
    assert [p.code for p in c.problems] == ["sheet_size_mismatch"]
    assert "500 x 300 mm rectangle, not --sheet 800x600" in c.problems[0].message
    assert c.sheet.source == "option"


def test_plan_model_validation():
    from nesting.plan import Ignored, Part, Plan, Scale, Sheet

    ring = box(0, 0, 10, 10).difference(box(2, 2, 4, 4))
    with pytest.raises(InputError, match="part 1 outer: polygon must have no interiors"):
        Part(id=1, outer=ring)
    with pytest.raises(InputError, match="part 2 depth: expected an odd number >= 1, got 2"):
        Part(id=2, outer=box(0, 0, 1, 1), depth=2)
    with pytest.raises(InputError, match=r"expected 1 values \(one per hole\), got 2"):
        Part(id=3, outer=box(0, 0, 9, 9), holes=(box(1, 1, 2, 2),),
             hole_areas_mm2_measured=(1.0, 1.0))
    p = Part(id=1, outer=box(0, 0, 10, 10))
    with pytest.raises(InputError, match="part ids must be unique"):
        Plan(sheet=Sheet.rectangle(20, 20), parts=(p, p))
    with pytest.raises(InputError, match="Ignored.kind: expected one of blob, text"):
        Ignored(kind="smudge", x_mm=0, y_mm=0)
    with pytest.raises(InputError, match="Scale.method: expected one of sheet, reference"):
        Scale(px_per_mm=1.0, method="guess")
    s = Scale(px_per_mm=2.0, method="sheet", px_per_mm_x=2.02, px_per_mm_y=1.98)
    assert s.anisotropy_percent == pytest.approx(2.0, rel=1e-12)
    # measured areas replace polygon areas in every metric
    m = Part(id=1, outer=box(0, 0, 10, 10), holes=(box(2, 2, 4, 4),),
             outer_area_mm2_measured=99.0, hole_areas_mm2_measured=(3.5,))
    assert (m.outer_area_mm2, m.holes_area_mm2, m.net_area_mm2) == (99.0, 3.5, 95.5)
