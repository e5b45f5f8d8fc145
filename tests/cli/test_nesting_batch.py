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
