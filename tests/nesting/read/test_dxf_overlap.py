"""Issue 14, problem 6 (rest): overlapping parts counted once, gaps named when nothing closes.

Rectangles only, so every expected area is a closed form computed here (1e-9 relative).
"""

from __future__ import annotations

import ezdxf
import pytest

from nesting.errors import InputError
from nesting.read.dxf import read_dxf
from nesting.utilisation import utilisation

W, H = 300.0, 200.0


def _doc(sheet=True):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    if sheet:
        msp.add_lwpolyline([(0, 0), (W, 0), (W, H), (0, H)], close=True)
    return doc, msp


def _rect(msp, x0, y0, x1, y1):
    msp.add_lwpolyline([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], close=True)


def test_overlapping_parts_are_counted_once_and_the_overlap_reported(tmp_path):
    # DeepNest's ReadMeExampleSmall: parts placed against each other cross by 0.01-1.6 mm2;
    # here three parts overlap, one region covered three times (inclusion-exclusion)
    doc, msp = _doc()
    _rect(msp, 20, 20, 120, 70)     # A 5000
    _rect(msp, 110, 20, 210, 70)    # B 5000, A & B 10 x 50 = 500
    _rect(msp, 100, 60, 130, 150)   # C 2700, A & C 20 x 10, B & C 20 x 10, A & B & C 10 x 10
    _rect(msp, 250, 150, 280, 180)  # D 900, alone
    path = tmp_path / "overlap.dxf"
    doc.saveas(path)
    plan = read_dxf(path)
    u = utilisation(plan, remnant=False)
    union = 5000 + 5000 + 2700 + 900 - 500 - 200 - 200 + 100
    assert u.part_count == 4
    assert u.overlap_area_mm2 == pytest.approx(13600 - union, rel=1e-9)
    assert u.used_area_mm2 == pytest.approx(union, rel=1e-9)
    assert u.utilisation == pytest.approx(union / (W * H), rel=1e-9)
    assert u.to_dict()["overlap_area_mm2"] == pytest.approx(800.0, rel=1e-9)
    over = [p for p in plan.problems if p.code == "overlap"]
    assert len(over) == 3
    assert any("500.0000 mm²" in p.message for p in over)
    assert all("counted once" in p.message for p in over)


def test_only_open_chains_name_the_gaps_and_the_option(tmp_path):
    doc, msp = _doc(sheet=False)
    msp.add_line((10, 10), (110, 10))
    msp.add_line((110, 10), (110, 60))
    msp.add_line((110, 60), (10, 60))
    msp.add_line((10, 60), (10, 10.25))  # a 0.25 mm gap at (10, 10)
    path = tmp_path / "open.dxf"
    doc.saveas(path)
    with pytest.raises(InputError) as info:
        read_dxf(path, sheet_size=(W, H))
    msg = str(info.value)
    assert msg.startswith(f"{path}: no closed contours found")
    assert "\n" not in msg
    assert "1 open chain" in msg and "gap of 0.2500 mm" in msg and "x=10.0000 y=10.2500" in msg
    assert "--join-tol 0.26" in msg and "--open-loops close" in msg
    u = utilisation(read_dxf(path, sheet_size=(W, H), join_tolerance_mm=0.26), remnant=False)
    assert u.used_area_mm2 == pytest.approx(5000.0, rel=1e-9)
