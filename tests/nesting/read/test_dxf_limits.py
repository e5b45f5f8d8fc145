"""DXF reader limits and damaged drawings (issue #18): refused at once with a located exit 3.

Expanded entities (MINSERT arrays, nested blocks) and flattening segments are counted before
any work is done; non-finite or huge numbers, an INSERT of an undefined block and broken
headers are refused naming the file and the entity.
"""

from __future__ import annotations

import time

import ezdxf
import pytest

from nesting.errors import InputError
from nesting.read import curves, dxf_entities
from nesting.read.dxf import read_dxf

W, H = 300.0, 200.0


def new_doc():
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (W, 0), (W, H), (0, H)], close=True, dxfattribs={"layer": "SHEET"})
    msp.add_circle((50, 50), 10)
    return doc, msp


def refused(path, *words, **kw):
    t0 = time.perf_counter()
    with pytest.raises(InputError) as info:
        read_dxf(path, **kw)
    assert time.perf_counter() - t0 < 10
    message = str(info.value)
    assert info.value.exit_code == 3
    assert path.name in message and "\n" not in message, message
    for w in words:
        assert w in message, message
    return message


def test_minsert_copies_counted_before_expanding(tmp_path):
    doc, msp = new_doc()
    blk = doc.blocks.new("B")
    blk.add_circle((0, 0), 1)
    msp.add_blockref("B", (100, 100)).grid(size=(32767, 32767), spacing=(3, 3))
    doc.saveas(tmp_path / "m.dxf")
    refused(tmp_path / "m.dxf", f"{32767**2 + 2:,}", f"{dxf_entities.MAX_EXPANDED_ENTITIES:,}",
            "--max-entities")


def test_nested_blocks_counted_before_expanding(tmp_path):
    doc, msp = new_doc()
    blk = doc.blocks.new("B0")
    for k in range(10):
        blk.add_circle((k * 3, 0), 1)
    for level in range(1, 7):
        blk = doc.blocks.new(f"B{level}")
        for k in range(10):
            blk.add_blockref(f"B{level - 1}", (0, k * 3))
    msp.add_blockref("B6", (100, 100))
    doc.saveas(tmp_path / "n.dxf")
    refused(tmp_path / "n.dxf", f"{10**7 + 2:,} entities", "--max-entities")
    refused(tmp_path / "n.dxf", "more than the limit of 1,000 ", max_entities=1000)


@pytest.mark.parametrize("radius", [1e12, 1e15])
def test_huge_circle_refused_by_the_coordinate_limit(tmp_path, radius):
    doc, msp = new_doc()
    msp.add_circle((150, 100), radius)
    doc.saveas(tmp_path / "c.dxf")
    refused(tmp_path / "c.dxf", "CIRCLE", "1e+06 mm")


def test_flattening_segments_counted_before_making_points(tmp_path):
    doc, msp = new_doc()
    for k in range(3):  # 2.1 million segments each at --chord-tol 1e-6
        msp.add_circle((150, 100 + k), 9e5)
    msp.add_arc((150, 100), 9e5, 0, 180)
    doc.saveas(tmp_path / "c.dxf")
    refused(tmp_path / "c.dxf", "CIRCLE", f"{curves.MAX_SEGMENTS:,}", "--chord-tol (now 1e-06",
            chord_tolerance_mm=1e-6)


def test_tiny_chord_tolerance_refused_in_the_api(tmp_path):
    doc, msp = new_doc()
    doc.saveas(tmp_path / "t.dxf")
    with pytest.raises(InputError, match="chord tolerance: expected a number >= 1e-06 mm"):
        read_dxf(tmp_path / "t.dxf", chord_tolerance_mm=1e-12)


def _edit(path, old, new):
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


def _damaged(tmp_path, kind):
    doc, msp = new_doc()
    if kind == "nan-vertex":
        msp.add_lwpolyline([(10, 10), (40, 10), (20, 30)], close=True)
    elif kind == "nan-bulge":
        msp.add_lwpolyline([(10, 10, 0, 0, 0.5), (40, 10), (20, 30)], close=True)
    elif kind == "huge-bulge":
        msp.add_lwpolyline([(10, 10, 0, 0, 0.5), (40, 10), (20, 30)], close=True)
    elif kind == "tiny-radius":
        msp.add_circle((120, 120), 2.75)
    elif kind == "nan-center":
        msp.add_arc((120, 120), 5, 0, 90)
    elif kind == "undefined-block":
        doc.blocks.new("GONE").add_circle((0, 0), 1)
        msp.add_blockref("GONE", (100, 100))
    elif kind == "ellipse-ratio":
        msp.add_ellipse((150, 100), (10, 0), ratio=0.5)
    elif kind == "spline-nan":
        msp.add_open_spline([(10, 10), (20, 40), (40, 40), (60, 10)])
    path = tmp_path / f"{kind}.dxf"
    doc.saveas(path)
    if kind == "nan-vertex":
        _edit(path, "\n 20\n30.0\n", "\n 20\nnan\n")
    elif kind == "nan-bulge":
        _edit(path, "\n 42\n0.5\n", "\n 42\nnan\n")
    elif kind == "huge-bulge":
        _edit(path, "\n 42\n0.5\n", "\n 42\n1e300\n")
    elif kind == "tiny-radius":
        _edit(path, "\n 40\n2.75\n", "\n 40\n1e-300\n")
    elif kind == "nan-center":
        _edit(path, "\n 10\n120.0\n", "\n 10\nnan\n")
    elif kind == "undefined-block":
        doc2 = ezdxf.readfile(path)
        for e in doc2.modelspace().query("INSERT"):
            e.dxf.name = "NOWHERE"
        doc2.saveas(path)
    elif kind == "ellipse-ratio":
        _edit(path, "\n 40\n0.5\n", "\n 40\n0.0\n")
    elif kind == "spline-nan":
        _edit(path, "\n 20\n40.0\n", "\n 20\nnan\n")
    return path


@pytest.mark.parametrize("kind", ["nan-vertex", "nan-bulge", "huge-bulge", "tiny-radius",
                                  "nan-center", "undefined-block", "ellipse-ratio",
                                  "spline-nan"])
def test_damaged_entity_refused_with_its_place(tmp_path, kind):
    path = _damaged(tmp_path, kind)
    message = refused(path)
    assert any(t in message for t in ("LWPOLYLINE", "CIRCLE", "ARC", "INSERT", "ELLIPSE",
                                      "SPLINE")), message


@pytest.mark.parametrize("value", ["abc", "1e999", "nan"])
def test_bad_insunits_refused(tmp_path, value):
    doc, _ = new_doc()
    path = tmp_path / "u.dxf"
    doc.saveas(path)
    _edit(path, "$INSUNITS\n 70\n4\n", f"$INSUNITS\n 70\n{value}\n")
    try:
        plan = read_dxf(path)
    except InputError as exc:
        assert "u.dxf" in str(exc) and exc.exit_code == 3
    else:
        assert any(p.code == "recovered" for p in plan.problems)


def test_readme_example_unchanged():
    from metro.resources import data_path
    from nesting.utilisation import utilisation

    u = utilisation(read_dxf(data_path("samples/thesis-like.dxf")), remnant=False)
    assert round(100 * u.utilisation, 2) == 60.24


def test_read_error_quoting_line_breaks_is_one_line(tmp_path):
    # ezdxf quotes the bad group code with its line break; recover fails too: one line of ours
    from metro.resources import data_path

    raw = data_path("samples/thesis-like.dxf").read_bytes()
    path = tmp_path / "broken.dxf"
    path.write_bytes(raw.replace(b"SECTION\n  2\nHEADER", b"SECTION\n  1e308\nHEADER", 1))
    with pytest.raises(InputError) as info:
        read_dxf(path)
    assert str(info.value) == (
        f"{path}: not a readable DXF file (DXFStructureError: Invalid group code \"  1e308 \" "
        "at line 3.; ezdxf.recover: DXFStructureError: missing 'AcDbPolyline' subclass in "
        "LWPOLYLINE(#33))")
