"""``nesting batch``: CSV summary, goes on past failures, exit code at the end."""

import csv
import io

import pytest
from click.testing import CliRunner

from nesting.cli import cli
from nesting.samples import thesis_like_plan, write_dxf


def run(args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture
def folder(tmp_path):
    d = tmp_path / "plans"
    d.mkdir()
    write_dxf(thesis_like_plan(), d / "a.dxf")
    (d / "b.dxf").write_text("not a dxf\n")
    (d / "notes.txt").write_text("ignored: not a plan suffix\n")
    return d


def test_batch_goes_on_and_fails_at_the_end(folder, tmp_path):
    out = tmp_path / "summary.csv"
    res = run(["batch", folder, "--csv", out, "--no-remnant"])
    assert res.exit_code == 3
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["status"] for r in rows] == ["ok", "failed"]
    assert float(rows[0]["utilisation_percent"]) == pytest.approx(
        thesis_like_plan().exact_utilisation * 100, rel=1e-12)
    assert "not a readable DXF file" in rows[1]["error"]
    assert "b.dxf: not a readable DXF file" in res.stderr
    assert "1 of 2 plan(s) analysed, 1 failed" in res.stderr
    res = run(["batch", folder, "--csv", out])
    assert res.exit_code == 2 and "exists; pass --overwrite" in res.stderr


def test_batch_glob_to_stdout(folder):
    res = run(["batch", str(folder / "a*.dxf")])
    assert res.exit_code == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert len(rows) == 1 and rows[0]["part_count"] == "7"
    assert float(rows[0]["free_rectangle_area_mm2"]) == pytest.approx(80 * 140, rel=1e-9)


def test_batch_nothing_found(tmp_path):
    res = run(["batch", str(tmp_path / "*.dxf")])
    assert res.exit_code == 2 and "no DXF or image plans found" in res.stderr


def test_batch_in_processes_gives_the_serial_rows(folder):
    """The process backend (metro.executor) returns the same rows, in file order."""
    serial = run(["batch", folder, "--no-remnant", "--backend", "serial"])
    pooled = run(["batch", folder, "--no-remnant", "--backend", "process", "--workers", "2"])
    assert serial.exit_code == pooled.exit_code == 3
    assert pooled.stdout == serial.stdout
    assert "b.dxf: not a readable DXF file" in pooled.stderr


def _unitless_disc(path, *, cx, cy, r):
    """A DXF without units ($INSUNITS = 0) and without a sheet outline: one disc."""
    import ezdxf

    doc = ezdxf.new("R2010", setup=False)
    doc.header["$INSUNITS"] = 0
    doc.modelspace().add_circle((cx, cy), r)
    doc.saveas(path)


def test_manifest_gives_each_plan_its_sheet_and_units(tmp_path):
    # #16 item 9: plans of different sheets and units in one batch
    import math

    plans = tmp_path / "plans"
    plans.mkdir()
    write_dxf(thesis_like_plan(), plans / "thesis.dxf")
    _unitless_disc(plans / "disc.dxf", cx=10, cy=5, r=4)
    manifest = tmp_path / "plans.csv"
    manifest.write_text("# plan, its sheet, its units\n"
                        "file,sheet,units\n"
                        "plans/thesis.dxf,600x400,\n"
                        "plans/disc.dxf,200x100,cm\n"
                        "plans/disc.dxf,,mm\n", encoding="utf-8")
    out = tmp_path / "summary.csv"
    res = run(["batch", "--manifest", manifest, "--sheet", "20x10", "--csv", out,
               "--no-remnant"])
    assert res.exit_code == 0, res.output
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["status"] for r in rows] == ["ok", "ok", "ok"]
    g = [float(r["utilisation_percent"]) for r in rows]
    assert g[0] == pytest.approx(thesis_like_plan().exact_utilisation * 100, rel=1e-12)
    # the disc R 4 in cm on 200 x 100 mm: pi 40^2 / 20000; in mm on the option's 20 x 10 mm:
    # pi 4^2 / 200 (arcs flattened to 1 µm chords: within 1e-4 relative)
    assert g[1] == pytest.approx(100 * math.pi * 40**2 / 20000, rel=1e-4)
    assert g[2] == pytest.approx(100 * math.pi * 4**2 / 200, rel=1e-4)
    assert float(rows[1]["sheet_width_mm"]) == 200 and float(rows[2]["sheet_width_mm"]) == 20


@pytest.mark.parametrize(("text", "message"), [
    ("file,sheet,colour\na.dxf,,red\n", "plans.csv line 1: unknown column(s) 'colour'"),
    ("sheet\n600x400\n", "plans.csv line 1: no 'file' column"),
    ("file,sheet\na.dxf,600 by 400\n", "plans.csv line 2: sheet: expected WxH in mm"),
    ("file,units\na.dxf,furlong\n", "plans.csv line 2: units: expected one of mm, cm, m, inch"),
    ("file,units\na.png,mm\n", "plans.csv line 2: units: for DXF plans only, a.png is an image"),
    ("file,sheet\n", "plans.csv: no plans listed"),
])
def test_manifest_errors_name_the_line(tmp_path, text, message):
    manifest = tmp_path / "plans.csv"
    manifest.write_text(text, encoding="utf-8")
    res = run(["batch", "--manifest", manifest])
    assert res.exit_code == 3, res.output
    assert message in res.stderr and len(res.stderr.splitlines()) == 1


def test_pattern_or_manifest(tmp_path, folder):
    manifest = tmp_path / "plans.csv"
    manifest.write_text("file\nplans/a.dxf\n", encoding="utf-8")
    for args in ([], [folder, "--manifest", manifest]):
        res = run(["batch", *args])
        assert res.exit_code == 2 and "give either DIR_OR_GLOB or --manifest CSV" in res.stderr
