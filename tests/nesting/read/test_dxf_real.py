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
