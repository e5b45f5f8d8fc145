"""DXF reader on what other CAD/CAM software writes (issue 14, problems 1-6).

Each test builds the situation seen in a real file (named in the test) in a few entities, so
that the expected answer is a closed form: rectangles and circles whose areas are computed
here. Tolerances are stated per assert.
"""

from __future__ import annotations

import math

import ezdxf
import pytest

from nesting.errors import InputError, UnitsError
from nesting.read.dxf import read_dxf
from nesting.utilisation import utilisation

W, H = 300.0, 200.0


def new_doc(units: int | None = 4, version: str = "R2010", sheet: bool = True):
    doc = ezdxf.new(version)
    if units is not None and version != "R12":  # R12 has no $INSUNITS
        doc.header["$INSUNITS"] = units
    msp = doc.modelspace()
    if sheet:
        msp.add_polyline2d([(0, 0), (W, 0), (W, H), (0, H)], close=True)
    return doc, msp


def save(doc, tmp_path, name="t.dxf"):
    path = tmp_path / name
    doc.saveas(path)
    return path


def rect_lines(msp, x0, y0, x1, y1, *, last_end=None):
    pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    for k in range(4):
        end = pts[(k + 1) % 4] if k < 3 or last_end is None else last_end
        msp.add_line(pts[k], end)


# --- 1. a chain whose last point is not exactly its first --------------------------------

@pytest.mark.parametrize("eps", [1e-13, 1e-9, 0.004])
def test_chain_closed_within_join_tolerance_is_kept(tmp_path, eps):
    # LibreCAD writes the last LINE of a rectangle ending 1e-13 mm from its start
    doc, msp = new_doc()
    rect_lines(msp, 10, 10, 110, 60, last_end=(10 + eps, 10))
    rect_lines(msp, 150, 10, 250, 110)
    plan = read_dxf(save(doc, tmp_path))
    u = utilisation(plan, remnant=False)
    assert u.part_count == 2
    # the snapped closure moves one vertex by eps: area within 100 * eps of 5000 + 10000
    assert u.parts_area_mm2 == pytest.approx(15000.0, abs=100 * eps + 1e-9)


def test_polyline_closed_by_a_vertex_near_its_first(tmp_path):
    # an open LWPOLYLINE whose last vertex repeats the first up to 1e-12 mm
    doc, msp = new_doc()
    msp.add_lwpolyline([(10, 10), (60, 10), (60, 60), (10, 60), (10 + 1e-12, 10)])
    u = utilisation(read_dxf(save(doc, tmp_path)), remnant=False)
    assert u.part_count == 1
    assert u.parts_area_mm2 == pytest.approx(2500.0, rel=1e-9)


# --- 2. crashes: recover for every read error, geometry errors located ----------------------

def test_r12_with_r2000_tables_read_with_recover(tmp_path):
    # DeepNest's R12 exports (TopsNest.dxf): $ACADVER AC1009 but R2000-style table entries
    # (subclass markers before the name), so ezdxf.readfile raises DXFTypeError
    doc = ezdxf.new("R2000")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    rect_lines(msp, 0, 0, W, H)
    msp.add_circle((50, 50), 10)
    path = save(doc, tmp_path)
    path.write_text(path.read_text().replace("AC1015", "AC1009", 1))
    with pytest.raises(ezdxf.DXFError):  # the precondition: plain ezdxf fails
        ezdxf.readfile(path)
    plan = read_dxf(path)
    assert len(plan.parts) == 1
    assert plan.parts[0].net_area_mm2 == pytest.approx(math.pi * 100, rel=1e-12)
    assert any(p.code == "recovered" and "DXFTypeError" in p.message for p in plan.problems)


def test_unreadable_even_for_recover_is_one_input_error(tmp_path):
    path = tmp_path / "junk.dxf"
    path.write_bytes(b"  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n 10\nnot-a-number\n")
    with pytest.raises(InputError, match="junk.dxf"):
        read_dxf(path, units="mm")


def test_degenerate_closed_polylines_among_good_ones(tmp_path):
    # ezdxf's POLI-ALL210_12.DXF: closed R12 POLYLINEs with 2 vertices among valid ones
    # made the batched ring building fail ("Index 6 is missing")
    doc, msp = new_doc(version="R12")
    for k in range(3):
        msp.add_polyline2d([(20 + 40 * k, 20), (50 + 40 * k, 20), (50 + 40 * k, 50),
                            (20 + 40 * k, 50)], close=True)
    msp.add_polyline2d([(10, 150), (30, 150)], close=True)  # a closed 2-vertex polyline
    msp.add_polyline2d([(200, 150), (230, 150), (230, 180), (200, 180)], close=True)
    u = utilisation(read_dxf(save(doc, tmp_path), units="mm"), remnant=False)
    assert u.part_count == 4
    assert u.parts_area_mm2 == pytest.approx(4 * 900.0, rel=1e-12)


# --- 3. a DXF without a HEADER ---------------------------------------------------------------

def _without_header(path):
    text = path.read_text()
    start = text.index("SECTION\n  2\nHEADER")
    start = text.rindex("  0\n", 0, start)
    end = text.index("ENDSEC\n", start) + len("ENDSEC\n")
    path.write_text(text[:start] + text[end:])


def test_no_header_means_no_units(tmp_path):
    # DeepNestSharp's Donut.dxf: only BLOCKS and ENTITIES sections; ezdxf then defaults
    # $INSUNITS to 6 (m), which made every length x1000 and refused --units mm
    doc, msp = new_doc(units=4)
    msp.add_circle((50, 50), 10)
    path = save(doc, tmp_path)
    _without_header(path)
    with pytest.raises(UnitsError, match="no units"):
        read_dxf(path)
    plan = read_dxf(path, units="mm")
    assert plan.sheet.area_mm2 == pytest.approx(W * H, rel=1e-12)
    assert plan.parts[0].net_area_mm2 == pytest.approx(math.pi * 100, rel=1e-12)


# --- 6. one outline is a part, not the sheet -------------------------------------------------

def test_single_outline_is_a_part_and_asks_for_the_sheet(tmp_path):
    # DeepNestSharp's OneSquare.dxf / ezdxf's cc_dxflib.dxf: one closed outline was taken as
    # the sheet, g = 0 with exit 0
    doc, msp = new_doc(sheet=False)
    msp.add_lwpolyline([(10, 10), (60, 10), (60, 40), (10, 40)], close=True)
    path = save(doc, tmp_path)
    with pytest.raises(InputError, match=r"one closed outline .* give the sheet size with --sheet"):
        read_dxf(path)
    u = utilisation(read_dxf(path, sheet_size=(100.0, 100.0)), remnant=False)
    assert u.part_count == 1
    assert u.utilisation == pytest.approx(1500.0 / 10000.0, rel=1e-12)


def test_lone_part_with_holes_is_not_a_sheet(tmp_path):
    # a flange (round outline, bolt holes) alone: its holes became parts
    doc, msp = new_doc(sheet=False)
    msp.add_circle((0, 0), 50)
    for k in range(4):
        a = k * math.pi / 2
        msp.add_circle((30 * math.cos(a), 30 * math.sin(a)), 5)
    path = save(doc, tmp_path)
    with pytest.raises(InputError, match="not a rectangle, so it is a part with 4 contour"):
        read_dxf(path)
    # (a 100 x 100 sheet would match the flange's bounding box and take it as the sheet)
    u = utilisation(read_dxf(path, sheet_size=(120.0, 120.0)), remnant=False)
    assert (u.part_count, u.hole_count) == (1, 4)
    assert u.used_area_mm2 == pytest.approx(math.pi * (2500 - 4 * 25), rel=1e-12)


# --- 4. parts a hair over the sheet edge -----------------------------------------------------

def _over_edge_doc(over):
    # DeepNest output: a part 0.015-0.12 mm over the drawn sheet's right edge, another part with
    # a hole well inside
    doc, msp = new_doc()
    msp.add_lwpolyline([(250, 50), (W + over, 50), (W + over, 100), (250, 100)], close=True)
    msp.add_lwpolyline([(20, 20), (120, 20), (120, 120), (20, 120)], close=True)
    msp.add_circle((70, 70), 10)
    return doc


@pytest.mark.parametrize("over", [0.015, 0.05, 0.12])
def test_part_over_the_drawn_sheet_edge_is_clipped_and_reported(tmp_path, over):
    path = save(_over_edge_doc(over), tmp_path)
    plan = read_dxf(path)
    u = utilisation(plan, remnant=False)
    assert (u.part_count, u.hole_count) == (2, 1)
    # clipped to the sheet: the edge part keeps 50 x 50 mm (exact rectangles: 1e-9 relative)
    used = 2500.0 + 10000.0 - math.pi * 100
    assert u.used_area_mm2 == pytest.approx(used, rel=1e-9)
    edge = [p for p in plan.problems if p.code == "over_sheet_edge"]
    assert len(edge) == 1
    assert f"{over * 50:.4f} mm²" in edge[0].message and f"{over:.3f} mm" in edge[0].message


@pytest.mark.parametrize("over", [0.05, 0.12])
def test_part_over_the_edge_with_sheet_option_never_exceeds_100_percent(tmp_path, over):
    # with --sheet, the part over the edge made the sheet outline a part: g = 100.6 %
    doc, msp = new_doc(sheet=False)
    msp.add_lwpolyline([(0, 0), (W + over, 0), (W + over, H), (0, H)], close=True)  # one part
    msp.add_lwpolyline([(0, H + 10), (10, H + 10), (10, H + 20), (0, H + 20)], close=True)
    path = save(doc, tmp_path)
    u = utilisation(read_dxf(path, sheet_size=(W, H + 20)), remnant=False)
    assert u.utilisation <= 1.0
    assert u.used_area_mm2 == pytest.approx(W * H + 100.0, rel=1e-9)
    u = utilisation(read_dxf(save(_over_edge_doc(over), tmp_path, "b.dxf"), sheet_size=(W, H)),
                    remnant=False)
    assert (u.part_count, u.hole_count) == (2, 1)
    assert u.used_area_mm2 == pytest.approx(12500.0 - math.pi * 100, rel=1e-9)
    assert u.utilisation <= 1.0


# --- 5. shared-edge (common-line) layouts drawn as loose LINEs -------------------------------

COMMON_LINE_PARTS = [  # counter-clockwise, T-junction points on the outlines
    [(10, 10), (110, 10), (110, 60), (60, 60), (10, 60)],
    [(110, 10), (210, 10), (210, 60), (110, 60)],
    [(10, 60), (60, 60), (60, 110), (10, 110)],
    [(110, 60), (210, 60), (210, 110), (110, 110)],
    [(10, 110), (60, 110), (110, 110), (210, 110), (210, 140), (10, 140)],
]


def test_common_line_layout_is_read_by_its_faces(tmp_path):
    # DeepNest's TopsNest.dxf / Tops_2.dxf: each part a run of LINEs, material on the left, an
    # edge shared with a part written before it left out; the square pocket 60..110 x 60..110
    # between four parts is waste; one part has a round hole (a CIRCLE)
    doc, msp = new_doc()
    drawn = set()
    for outline in COMMON_LINE_PARTS:
        for a, b in zip(outline, outline[1:] + outline[:1], strict=True):
            if frozenset((a, b)) not in drawn:
                drawn.add(frozenset((a, b)))
                msp.add_line(a, b)
    msp.add_circle((160, 125), 5)
    plan = read_dxf(save(doc, tmp_path))
    u = utilisation(plan, remnant=False)
    assert (u.part_count, u.hole_count) == (5, 1)
    # rectangles exact; the circle's area is exact too (arc corrections): 1e-9 relative
    assert u.used_area_mm2 == pytest.approx(23500.0 - math.pi * 25, rel=1e-9)
    assert u.utilisation == pytest.approx((23500.0 - math.pi * 25) / (W * H), rel=1e-9)
    waste = [p for p in plan.problems if p.code == "waste_face"]
    assert len(waste) == 1 and "2500.00 mm²" in waste[0].message
    assert not any(p.code in {"open_loop", "branch_point"} for p in plan.problems)


# --- 6. open chains: each gap's size, position and the option that closes it -----------------

def test_open_chain_names_its_gap_and_the_options_that_close_it(tmp_path):
    doc, msp = new_doc()
    rect_lines(msp, 10, 10, 110, 60, last_end=(10.3, 10))  # a 0.3 mm gap at (10, 10)
    msp.add_circle((200, 100), 10)
    plan = read_dxf(save(doc, tmp_path))
    (gap,) = [p for p in plan.problems if p.code == "open_loop"]
    assert "gap of 0.3000 mm between x=10.3000 y=10.0000 and x=10.0000 y=10.0000" in gap.message
    assert "--join-tol 0.31" in gap.message and "--open-loops close" in gap.message
    u = utilisation(read_dxf(save(doc, tmp_path), join_tolerance_mm=0.31), remnant=False)
    assert u.part_count == 2
