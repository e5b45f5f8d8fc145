"""DXF reader: exact areas for every entity type, blocks, units, chaining, recovery.

References are closed forms (circle, circular segment, ellipse, rectangle) computed here;
tolerances are stated per assert. Areas are exact up to floating point because the reader
adds the exact arc segments back to the flattened polygon (nesting.read.curves), so 1e-9
relative is the tolerance wherever only arcs, ellipses and lines are involved.
"""

from __future__ import annotations

import math

import ezdxf
import numpy as np
import pytest
from ezdxf.math import BSpline, ConstructionArc

from nesting.errors import InputError, UnitsError
from nesting.read.dxf import read_dxf
from nesting.samples import large_plan, thesis_like_plan, write_dxf
from nesting.utilisation import utilisation

W, H = 300.0, 200.0


def new_doc(units: int | None = 4, version: str = "R2010"):
    doc = ezdxf.new(version)
    if units is not None:
        doc.header["$INSUNITS"] = units
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (W, 0), (W, H), (0, H)], close=True, dxfattribs={"layer": "SHEET"})
    return doc, msp


def save(doc, tmp_path, name="t.dxf"):
    path = tmp_path / name
    doc.saveas(path)
    return path


def g_of(path, **kw):
    plan = read_dxf(path, **kw)
    return plan, utilisation(plan, remnant=False)


def test_circle_area_exact_and_polygon_within_chord_tolerance(tmp_path):
    doc, msp = new_doc()
    r = 7.3
    msp.add_circle((50, 60), r)
    plan, u = g_of(save(doc, tmp_path))
    assert u.part_count == 1
    # exact area pi r^2: only float rounding (1e-12 relative)
    assert u.parts_area_mm2 == pytest.approx(math.pi * r * r, rel=1e-12)
    assert u.cut_length_mm == pytest.approx(2 * math.pi * r, rel=1e-12)
    # the polygon stays within the chordal tolerance 0.001 mm: vertices on the circle,
    # chord midpoints at most tol inside it
    pts = np.asarray(plan.parts[0].outer.exterior.coords)
    d = np.hypot(pts[:, 0] - 50, pts[:, 1] - 60)
    assert np.allclose(d, r, atol=1e-12)
    mid = 0.5 * (pts[1:] + pts[:-1])
    sag = r - np.hypot(mid[:, 0] - 50, mid[:, 1] - 60)
    assert sag.max() <= 0.001 + 1e-12
    # and the polygon's own area is within the inscribed-polygon bound 4 tol / (3 r) + slack
    assert 1 - plan.parts[0].outer.area / (math.pi * r * r) < 4 * 0.001 / (3 * r) * 1.01


@pytest.mark.parametrize("tol", [0.001, 0.05, 1.0])
def test_area_does_not_depend_on_chord_tolerance(tmp_path, tol):
    doc, msp = new_doc()
    msp.add_circle((100, 100), 40)
    msp.add_circle((100, 100), 15)
    _, u = g_of(save(doc, tmp_path), chord_tolerance_mm=tol)
    expected = math.pi * (40**2 - 15**2) / (W * H)
    assert u.utilisation == pytest.approx(expected, rel=1e-12)


def test_loose_lines_and_arcs_chained_exact(tmp_path):
    doc, msp = new_doc()
    # D-shape: base 100 wide, 50 high sides, semicircle r=50 on top (arc CCW 0..180 deg)
    msp.add_line((20, 20), (120, 20))
    msp.add_line((120, 20), (120, 70))
    msp.add_arc((70, 70), 50, 0, 180)
    msp.add_line((20, 70), (20, 20))
    # a hole drawn as two arcs (a circle split in two)
    msp.add_arc((70, 60), 10, 90, 270)
    msp.add_arc((70, 60), 10, 270, 90)
    plan, u = g_of(save(doc, tmp_path))
    d_area = 100 * 50 + math.pi * 50**2 / 2
    assert u.part_count == 1 and u.hole_count == 1
    assert u.used_area_mm2 == pytest.approx(d_area - math.pi * 100, rel=1e-12)
    assert u.cut_length_mm == pytest.approx(100 + 2 * 50 + math.pi * 50 + 2 * math.pi * 10,
                                            rel=1e-12)


def test_lwpolyline_bulges_rounded_rectangle(tmp_path):
    doc, msp = new_doc()
    w, h, r = 80.0, 50.0, 6.0
    b = math.tan(math.pi / 8)
    x, y = 10.0, 10.0
    pts = [(x + r, y, 0, 0, 0), (x + w - r, y, 0, 0, b), (x + w, y + r, 0, 0, 0),
           (x + w, y + h - r, 0, 0, b), (x + w - r, y + h, 0, 0, 0), (x + r, y + h, 0, 0, b),
           (x, y + h - r, 0, 0, 0), (x, y + r, 0, 0, b)]
    msp.add_lwpolyline(pts, format="xyseb", close=True)
    # the same shape clockwise (negative bulges) elsewhere
    cw = [(px + 120, py, 0, 0, 0) for px, py, *_ in reversed(pts)]
    rev_b = [-p[4] for p in pts]
    # reversed traversal: the bulge of segment k->k-1 is minus the bulge of k-1->k
    cw = [(c[0], c[1], 0, 0, rev_b[(len(pts) - 2 - k) % len(pts)]) for k, c in enumerate(cw)]
    msp.add_lwpolyline(cw, format="xyseb", close=True)
    _, u = g_of(save(doc, tmp_path))
    exact = w * h - (4 - math.pi) * r * r
    assert [m.outer_area_mm2 for m in u.parts] == pytest.approx([exact, exact], rel=1e-12)


def test_r12_polyline_with_bulges(tmp_path):
    doc = ezdxf.new("R12")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    msp.add_polyline2d([(0, 0), (W, 0), (W, H), (0, H)], close=True)
    # a stadium: two half circles r=10 and a 40 mm straight part
    pl = msp.add_polyline2d([(50, 50), (90, 50), (90, 70), (50, 70)], close=True)
    for v, bulge in zip(pl.vertices, (0.0, 1.0, 0.0, 1.0), strict=True):
        v.dxf.bulge = bulge
    path = save(doc, tmp_path, "r12.dxf")
    assert ezdxf.readfile(path).dxfversion == "AC1009"
    # R12 has no $INSUNITS: the reader refuses to guess
    with pytest.raises(UnitsError, match="no units"):
        read_dxf(path)
    _, u = g_of(path, units="mm")
    assert u.parts_area_mm2 == pytest.approx(40 * 20 + math.pi * 100, rel=1e-12)


def test_ellipse_full_and_rotated(tmp_path):
    doc, msp = new_doc()
    msp.add_ellipse((100, 100), major_axis=(30 * math.cos(0.4), 30 * math.sin(0.4)), ratio=0.5)
    _, u = g_of(save(doc, tmp_path))
    assert u.parts_area_mm2 == pytest.approx(math.pi * 30 * 15, rel=1e-12)


def test_rational_spline_circle(tmp_path):
    doc, msp = new_doc()
    r = 25.0
    bs = BSpline.from_arc(ConstructionArc((100, 100), r, 0, 360))
    sp = msp.add_spline()
    sp.apply_construction_tool(bs)
    _, u = g_of(save(doc, tmp_path))
    # Simpson's remainder is 4th order in the chord: far below 1e-9 relative here
    assert u.parts_area_mm2 == pytest.approx(math.pi * r * r, rel=1e-9)
    assert u.cut_length_mm == pytest.approx(2 * math.pi * r, rel=1e-7)


def _flange(layout, cx=0.0, cy=0.0):
    layout.add_circle((cx, cy), 20)
    layout.add_circle((cx + 10, cy), 4)
    layout.add_arc((cx - 8, cy), 3, 0, 180)  # an open D-shaped hole: arc + line
    layout.add_line((cx - 11, cy), (cx - 5, cy))


def test_blocks_nested_scaled_rotated_mirrored(tmp_path):
    doc, msp = new_doc()
    blk = doc.blocks.new("FLANGE")
    _flange(blk)
    msp.add_blockref("FLANGE", (50, 50), dxfattribs={"rotation": 30})
    msp.add_blockref("FLANGE", (120, 50), dxfattribs={"xscale": -1.5, "yscale": 1.5})
    asm = doc.blocks.new("ASSEMBLY")
    asm.add_blockref("FLANGE", (10, 0), dxfattribs={"rotation": 90, "xscale": 0.5,
                                                     "yscale": 0.5})
    msp.add_blockref("ASSEMBLY", (200, 100), dxfattribs={"rotation": 45, "xscale": 2,
                                                          "yscale": 2})
    _, u = g_of(save(doc, tmp_path))
    net = math.pi * 400 - math.pi * 16 - math.pi * 9 / 2
    scales = [1.0, 1.5, 1.0]  # 0.5 * 2 for the nested one
    assert u.part_count == 3 and u.hole_count == 6
    assert sorted(m.net_area_mm2 for m in u.parts) == pytest.approx(
        sorted(net * s * s for s in scales), rel=1e-12)


def test_non_uniform_block_scale_turns_circles_into_ellipses(tmp_path):
    doc, msp = new_doc()
    blk = doc.blocks.new("DISC")
    blk.add_circle((0, 0), 10)
    msp.add_blockref("DISC", (100, 100), dxfattribs={"xscale": 3, "yscale": 1})
    _, u = g_of(save(doc, tmp_path))
    assert u.parts_area_mm2 == pytest.approx(math.pi * 30 * 10, rel=1e-12)


def test_part_inside_a_hole_is_a_part(tmp_path):
    doc, msp = new_doc()
    msp.add_lwpolyline([(10, 10), (190, 10), (190, 190), (10, 190)], close=True)
    msp.add_lwpolyline([(30, 30), (170, 30), (170, 170), (30, 170)], close=True)  # hole
    msp.add_circle((100, 100), 50)  # part in the hole
    msp.add_circle((100, 100), 20)  # its hole
    _, u = g_of(save(doc, tmp_path))
    assert u.part_count == 2 and u.hole_count == 2
    expected = (180**2 - 140**2) + math.pi * (50**2 - 20**2)
    assert u.used_area_mm2 == pytest.approx(expected, rel=1e-12)
    assert sorted(m.depth for m in u.parts) == [1, 3]


def test_inch_drawing_converted_and_noted(tmp_path):
    doc, msp = new_doc(units=1)  # sheet 300 x 200 inch
    msp.add_circle((10, 10), 2)
    plan, u = g_of(save(doc, tmp_path))
    assert plan.source_units == "inch"
    assert plan.sheet.width_mm == pytest.approx(300 * 25.4, rel=1e-12)
    assert u.parts_area_mm2 == pytest.approx(math.pi * (2 * 25.4) ** 2, rel=1e-12)
    assert any(p.code == "units_converted" for p in plan.problems)
    assert u.utilisation == pytest.approx(math.pi * 4 / (W * H), rel=1e-12)


def test_unitless_needs_units(tmp_path):
    doc, msp = new_doc(units=0)
    msp.add_circle((10, 10), 2)
    path = save(doc, tmp_path)
    with pytest.raises(UnitsError, match=r"no units \(\$INSUNITS = 0\); give them with --units"):
        read_dxf(path)
    plan = read_dxf(path, units="cm")
    assert plan.sheet.area_mm2 == pytest.approx(W * H * 100, rel=1e-12)
    with pytest.raises(UnitsError, match="expected one of mm, cm, m, inch"):
        read_dxf(path, units="yard")


def test_units_contradicting_insunits_refused(tmp_path):
    doc, msp = new_doc(units=4)
    msp.add_circle((10, 10), 2)
    with pytest.raises(UnitsError, match=r"--units inch contradicts \$INSUNITS = 4 \(mm\)"):
        read_dxf(save(doc, tmp_path), units="inch")


def test_unsupported_insunits_refused(tmp_path):
    doc, msp = new_doc(units=2)
    with pytest.raises(UnitsError, match=r"\$INSUNITS = 2 \(feet\) is not supported"):
        read_dxf(save(doc, tmp_path))


def test_open_loop_reported_with_gap_then_excluded_or_closed(tmp_path):
    doc, msp = new_doc()
    msp.add_line((10, 10), (60, 10))
    msp.add_line((60, 10), (60, 40))
    msp.add_line((60, 40), (10, 40))
    msp.add_line((10, 40), (10, 10.5))  # 0.5 mm gap to (10, 10)
    msp.add_circle((150, 100), 10)
    path = save(doc, tmp_path)
    plan = read_dxf(path)
    open_ = [p for p in plan.problems if p.code == "open_loop"]
    assert len(open_) == 1
    assert "gap of 0.5000 mm" in open_[0].message and "x=10.0000 y=10.5000" in open_[0].message
    assert len(plan.parts) == 1 and [i.kind for i in plan.ignored] == ["open_loop"]
    closed = read_dxf(path, open_loops="close")
    assert any(p.code == "gap_closed" for p in closed.problems)
    areas = sorted(p.outer_area_mm2 for p in closed.parts)
    # closed by a straight line from (10, 10.5) to (10, 10): the rectangle exactly
    assert areas[1] == pytest.approx(50 * 30, rel=1e-12)
    with pytest.raises(InputError, match="open_loops: expected one of exclude, close"):
        read_dxf(path, open_loops="ignore")


def test_gap_within_join_tolerance_is_chained(tmp_path):
    doc, msp = new_doc()
    msp.add_line((10, 10), (60, 10))
    msp.add_line((60, 10.004), (60, 40))  # 4 um gap < 0.01 mm
    msp.add_line((60, 40), (10, 40))
    msp.add_line((10, 40), (10, 10))
    plan = read_dxf(save(doc, tmp_path))
    assert len(plan.parts) == 1 and not any(p.code == "open_loop" for p in plan.problems)
    # the area differs from 1500 by at most gap x length (4e-3 x 50)
    assert plan.parts[0].outer_area_mm2 == pytest.approx(1500, abs=0.2)


def test_duplicate_lines_removed_and_counted(tmp_path):
    doc, msp = new_doc()
    for (a, b) in [((10, 10), (60, 10)), ((60, 10), (60, 40)), ((60, 40), (10, 40)),
                   ((10, 40), (10, 10))]:
        msp.add_line(a, b)
    msp.add_line((60, 10), (10, 10))  # reversed duplicate
    msp.add_line((60, 40), (60, 10))
    plan, u = g_of(save(doc, tmp_path))
    dup = [p for p in plan.problems if p.code == "duplicate_removed"]
    assert len(dup) == 1 and dup[0].message.startswith("2 duplicate piece(s)")
    assert u.parts_area_mm2 == pytest.approx(1500, rel=1e-12)


def test_text_and_dimensions_ignored_unsupported_reported(tmp_path):
    doc, msp = new_doc()
    msp.add_circle((50, 50), 10)
    msp.add_text("PART 1", dxfattribs={"insert": (40, 70), "height": 5})
    msp.add_mtext("note", dxfattribs={"insert": (100, 100)})
    msp.add_solid([(200, 20), (220, 20), (200, 40)])
    plan = read_dxf(save(doc, tmp_path))
    assert [i.kind for i in plan.ignored] == ["text", "text"]
    unsup = [p for p in plan.problems if p.code == "unsupported_entity"]
    assert unsup and "1 SOLID entity not supported" in unsup[0].message
    assert len(plan.parts) == 1


def test_ignore_layers_and_part_layers(tmp_path):
    doc, msp = new_doc()
    msp.add_circle((50, 50), 10, dxfattribs={"layer": "CUT"})
    msp.add_circle((150, 50), 10, dxfattribs={"layer": "ENGRAVE"})
    path = save(doc, tmp_path)
    assert len(read_dxf(path).parts) == 2
    plan = read_dxf(path, ignore_layers=["engrave"])
    assert len(plan.parts) == 1 and any(p.code == "layer_ignored" for p in plan.problems)
    plan = read_dxf(path, sheet_layer="SHEET", part_layers=["CUT"])
    assert len(plan.parts) == 1 and plan.sheet.source == "layer"


def test_damaged_file_recovered_and_reported(tmp_path):
    doc, msp = new_doc()
    msp.add_circle((50, 50), 10)
    path = save(doc, tmp_path)
    text = path.read_text()
    path.write_text(text.replace("ENDSEC", "ENDSEX", 1))
    with pytest.raises(ezdxf.DXFStructureError):
        ezdxf.readfile(path)
    plan = read_dxf(path)
    assert plan.problems[0].code == "recovered"
    assert any("ENDSEC" in p.message for p in plan.problems)
    assert plan.parts[0].outer_area_mm2 == pytest.approx(math.pi * 100, rel=1e-12)


def test_not_a_dxf_and_missing_file(tmp_path):
    bad = tmp_path / "bad.dxf"
    bad.write_bytes(b"\x00\x01garbage\n")
    with pytest.raises(InputError, match="bad.dxf: not a readable DXF file"):
        read_dxf(bad)
    with pytest.raises(InputError, match="nope.dxf: no such file"):
        read_dxf(tmp_path / "nope.dxf")


@pytest.mark.parametrize("factory", [thesis_like_plan, large_plan])
def test_samples_round_trip_exact(tmp_path, factory):
    sample = factory()
    path = tmp_path / "s.dxf"
    write_dxf(sample, path)
    u = utilisation(read_dxf(path), remnant=False)
    assert u.utilisation == pytest.approx(sample.exact_utilisation, rel=1e-12)
    exact = utilisation(sample.to_plan(), remnant=False)
    assert u.cut_length_mm == pytest.approx(exact.cut_length_mm, rel=1e-12)
    assert u.pierce_count == exact.pierce_count


def test_bundled_samples_match_the_generator():
    from metro.resources import data_path

    for name, factory in (("thesis-like", thesis_like_plan), ("large-plan", large_plan)):
        u = utilisation(read_dxf(data_path(f"samples/{name}.dxf")), remnant=False)
        assert u.utilisation == pytest.approx(factory().exact_utilisation, rel=1e-12)
    assert round(thesis_like_plan().exact_utilisation * 100, 2) == 60.24


def test_branch_point_reported(tmp_path):
    doc, msp = new_doc()
    for a, b in [((10, 10), (60, 10)), ((60, 10), (60, 40)), ((60, 40), (10, 40)),
                 ((10, 40), (10, 10)), ((60, 10), (90, 10))]:  # a spur at (60, 10)
        msp.add_line(a, b)
    plan = read_dxf(save(doc, tmp_path))
    # three pieces meet at (60, 10): the group is read by its faces and the spur reported
    dangle = [p for p in plan.problems if p.code == "dangling_piece"]
    assert len(dangle) == 1 and dangle[0].where.startswith("x=60.0000 y=10.0000")
    assert "1 piece(s)" in dangle[0].message and "30.000 mm" in dangle[0].message
    assert len(plan.parts) == 1 and plan.parts[0].net_area_mm2 == pytest.approx(1500.0, rel=1e-12)


@pytest.mark.parametrize("xscale, rotation", [(-1.0, 0.0), (-2.0, 30.0), (1.5, 200.0)])
def test_bulged_polyline_in_mirrored_rotated_block(tmp_path, xscale, rotation):
    doc, msp = new_doc()
    blk = doc.blocks.new("STADIUM")
    # 40 mm straight, half circles r = 10 (bulge 1), and a clockwise hole of radius 3
    blk.add_lwpolyline([(0, 0, 0, 0, 0), (40, 0, 0, 0, 1), (40, 20, 0, 0, 0),
                        (0, 20, 0, 0, 1)], format="xyseb", close=True)
    blk.add_lwpolyline([(20, 13, 0, 0, -1), (20, 7, 0, 0, -1)], format="xyseb", close=True)
    msp.add_blockref("STADIUM", (150, 100), dxfattribs={"xscale": xscale,
                                                         "yscale": abs(xscale),
                                                         "rotation": rotation})
    _, u = g_of(save(doc, tmp_path))
    s2 = xscale * xscale
    assert u.part_count == 1 and u.hole_count == 1
    assert u.used_area_mm2 == pytest.approx((40 * 20 + math.pi * 100 - math.pi * 9) * s2,
                                            rel=1e-12)


def test_minsert_array_of_blocks(tmp_path):
    doc, msp = new_doc()
    blk = doc.blocks.new("WASHER")
    blk.add_circle((0, 0), 8)
    blk.add_circle((0, 0), 3)
    ref = msp.add_blockref("WASHER", (20, 20))
    ref.grid(size=(3, 4), spacing=(25, 30))  # 3 rows x 4 columns
    _, u = g_of(save(doc, tmp_path))
    assert u.part_count == 12 and u.hole_count == 12
    assert u.used_area_mm2 == pytest.approx(12 * math.pi * (64 - 9), rel=1e-12)
