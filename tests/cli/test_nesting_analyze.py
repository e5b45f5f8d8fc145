"""``nesting analyze`` through click's CliRunner: JSON contract, reports, every error message."""

import json
import math

import ezdxf
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from nesting.cli import cli
from nesting.commands._options import Reference, SheetSize
from nesting.samples import thesis_like_plan, write_dxf

CONTRACT = {"utilisation_percent", "sheet", "parts_area_mm2", "holes_area_mm2", "part_count",
            "hole_count", "cut_length_mm", "pierce_count", "parts", "scale_px_per_mm"}


def run(args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture(scope="module")
def thesis_dxf(tmp_path_factory):
    path = tmp_path_factory.mktemp("plans") / "thesis-like.dxf"
    write_dxf(thesis_like_plan(), path)
    return path


def dxf(tmp_path, *, units=4, sheet=True, name="p.dxf", extra=None):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = units
    msp = doc.modelspace()
    if sheet:
        msp.add_lwpolyline([(0, 0), (200, 0), (200, 100), (0, 100)], close=True)
    msp.add_circle((50, 50), 20)
    msp.add_circle((150, 50), 20)
    if extra:
        extra(msp)
    doc.saveas(tmp_path / name)
    return tmp_path / name


def test_json_contract(thesis_dxf):
    res = run(["analyze", thesis_dxf, "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert CONTRACT <= set(doc)
    assert doc["schema"] == "nesting.analyze/1" and doc["units"]["area"] == "mm2"
    assert doc["utilisation_percent"] == pytest.approx(
        thesis_like_plan().exact_utilisation * 100, rel=1e-12)
    assert doc["sheet"] == {"width_mm": 600.0, "height_mm": 400.0, "area_mm2": 240000.0,
                            "source": "outline"}
    assert doc["part_count"] == 7 and len(doc["parts"]) == 7 and doc["pierce_count"] == 24
    assert {"id", "area_mm2", "net_area_mm2", "hole_count", "perimeter_mm"} <= set(doc["parts"][0])
    assert doc["scale_px_per_mm"] is None
    assert sum(p["net_area_mm2"] for p in doc["parts"]) == pytest.approx(
        doc["parts_area_mm2"] - doc["holes_area_mm2"], rel=1e-12)
    assert res.stderr == ""


def test_text_output_and_sheet_option(tmp_path):
    res = run(["analyze", dxf(tmp_path, sheet=False), "--sheet", "400x250"])
    assert res.exit_code == 0, res.stderr
    g = 2 * math.pi * 400 / (400 * 250) * 100
    assert f"g = {g:.3f} %" in res.stdout and "(option)" in res.stdout


def test_report_folder(tmp_path, thesis_dxf):
    out = tmp_path / "rep"
    res = run(["analyze", thesis_dxf, "--out", out])
    assert res.exit_code == 0, res.stderr
    assert sorted(p.name for p in out.iterdir()) == ["plan.png", "report.json", "report.md"]
    md = (out / "report.md").read_text()
    assert "g = 60.240 %" in md and "a part inside another part's hole is a part" in md
    assert json.loads((out / "report.json").read_text())["part_count"] == 7
    res = run(["analyze", thesis_dxf, "--out", out])
    assert res.exit_code == 2 and "exists; pass --overwrite" in res.stderr
    assert run(["analyze", thesis_dxf, "--out", out, "--overwrite"]).exit_code == 0


def test_warnings_for_reader_notes(tmp_path):
    path = dxf(tmp_path, extra=lambda m: m.add_line((10, 90), (30, 90)))
    res = run(["analyze", path, "--json"])
    assert res.exit_code == 0
    assert "WARNING" in res.stderr and "open_loop: open contour: gap of" in res.stderr
    json.loads(res.stdout)  # stdout stays one JSON document
    quiet = CliRunner().invoke(cli, ["-q", "analyze", str(path)])
    assert quiet.exit_code == 0 and quiet.stderr == ""


@pytest.mark.parametrize("args, code, message", [
    (["--units", "cm"], 0, None),
    ([], 3, "the drawing has no units ($INSUNITS = 0); give them with --units"),
])
def test_units(tmp_path, args, code, message):
    res = run(["analyze", dxf(tmp_path, units=0), *args])
    assert res.exit_code == code, res.stderr
    if message:
        assert res.stderr.startswith("nesting: error: ") and message in res.stderr


def test_errors(tmp_path):
    p = dxf(tmp_path)
    (tmp_path / "plan.pdf").write_bytes(b"%PDF-1.4\n")  # exists: the suffix is what is wrong
    cases = [
        (["analyze", tmp_path / "missing.dxf"], 3, "missing.dxf: no such file"),
        (["analyze", p, "--sheet", "600"], 2, "expected WxH in mm with W, H > 0"),
        (["analyze", p, "--reference", "1,2,3=40mm"], 2, "expected X1,Y1,X2,Y2=Dmm"),
        (["analyze", p, "--reference", "1,2,1,2=40mm"], 2, "the two points must differ"),
        (["analyze", p, "--px-per-mm", "2"], 2, "--px-per-mm: for image input only"),
        (["analyze", tmp_path / "plan.pdf"], 2, "expected a DXF (.dxf) or an image"),
        (["analyze", dxf(tmp_path, sheet=False, name="ns.dxf")], 3,
         "no sheet outline: 2 outermost contours"),
        (["analyze", p, "--units", "inch"], 3, "--units inch contradicts $INSUNITS = 4 (mm)"),
        (["analyze", p, "--sheet", "100x50"], 3, "more than the sheet --sheet 100x50"),
    ]
    for args, code, message in cases:
        res = run(args)
        assert res.exit_code == code, (args, res.stderr)
        assert message in res.stderr, (args, res.stderr)
        assert res.stdout == ""


def test_dxf_options_refused_for_images(tmp_path):
    img = tmp_path / "plan.png"
    img.write_bytes(b"")
    res = run(["analyze", img, "--units", "mm"])
    assert res.exit_code == 2 and "--units: for DXF input only" in res.stderr


def test_help_is_fast_and_lists_options():
    res = run(["analyze", "--help"])
    assert res.exit_code == 0
    for opt in ("--sheet", "--units", "--sheet-layer", "--part-layers", "--ignore-layers",
                "--px-per-mm", "--reference", "--style", "--max-pixels", "--json", "--out"):
        assert opt in res.stdout


def test_bundled_image_and_dxf_of_the_same_plan_agree(tmp_path):
    """The thesis-like plan as DXF (exact) and as a 1.45 px/mm line drawing (nest-raster).

    Issue target for line drawings at 1.5 px/mm: within 0.1 percentage point.
    """
    from metro.resources import data_path

    png = data_path("samples/thesis-plan.png")
    d = json.loads(run(["analyze", data_path("samples/thesis-like.dxf"), "--json"]).stdout)
    res = run(["analyze", png, "--sheet", "600x400", "--json", "--out", tmp_path / "img"])
    assert res.exit_code == 0, res.stderr
    i = json.loads(res.stdout)
    assert i["kind"] == "image" and i["scale_px_per_mm"] == pytest.approx(1.45, rel=0.01)
    assert i["part_count"] == d["part_count"] == 7 and i["hole_count"] == d["hole_count"]
    assert abs(i["utilisation_percent"] - d["utilisation_percent"]) < 0.1
    assert (tmp_path / "img" / "overlay.png").exists()


def test_image_option_refused_for_dxf(tmp_path):
    res = run(["analyze", dxf(tmp_path), "--dpi-scale", "1:10"])
    assert res.exit_code == 2 and "--dpi-scale: for image input only" in res.stderr

pos = st.floats(0.001, 1e5, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(pos, pos, st.sampled_from(["x", "X", "*", " x "]), st.sampled_from(["", "mm", " mm"]))
def test_sheet_size_parser_round_trip(w, h, sep, unit):
    assert SheetSize().convert(f"{w!r}{sep}{h!r}{unit}", None, None) == (w, h)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1e4, 1e4), min_size=4, max_size=4), pos)
def test_reference_parser_round_trip(xy, d):
    x1, y1, x2, y2 = xy
    text = f"{x1!r},{y1!r}, {x2!r},{y2!r}={d!r}mm"
    if (x1, y1) == (x2, y2):
        return
    assert Reference().convert(text, None, None) == (x1, y1, x2, y2, d)


def test_edge_tolerance_option(tmp_path):
    # a part 0.7 mm over the right sheet edge: off the sheet at the default 0.5 mm, clipped
    # and reported with --edge-tol-mm 1 (its 50 x 50 mm on the sheet count, exactly)
    path = dxf(tmp_path, extra=lambda msp: msp.add_lwpolyline(
        [(180, 20), (200.7, 20), (200.7, 70), (180, 70)], close=True))
    res = run(["analyze", path, "--json", "--edge-tol-mm", "1"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["used_area_mm2"] == pytest.approx(2 * math.pi * 400 + 20 * 50, rel=1e-9)
    assert [p["code"] for p in doc["problems"]].count("over_sheet_edge") == 1
    res = run(["analyze", path])  # default 0.5 mm: the part crosses the sheet outline
    assert res.exit_code == 3 and str(path) in res.output
    res = run(["analyze", path, "--edge-tol-mm", "-1"])
    assert res.exit_code == 2
