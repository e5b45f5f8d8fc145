"""``metro info``: exit codes, JSON input block, text output, every error message once."""

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli
from metro.io import write_iges

DATA = Path(__file__).resolve().parents[1] / "data" / "iges"


def _run(*args):
    return CliRunner().invoke(cli, ["info", *map(str, args)])


def test_json_input_block_for_iges(tmp_path):
    f = tmp_path / "p.igs"
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    write_iges(f, np.column_stack([22 * np.cos(t), 22 * np.sin(t)]), units="inch")
    result = _run(f, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["schema"] == "metro.info/1" and doc["units"]["length"] == "mm"
    block = doc["input"]
    assert (block["n_points"], block["format"], block["skipped"]) == (40, "iges", [])
    assert block["units"] == "inch"
    # the writer converted mm to inch, the reader back: bounding box in mm
    np.testing.assert_allclose(block["bounding_box_mm"]["max"][:2], [22, 22 * np.sin(t[10])],
                               atol=1e-9)
    assert block["entities"] == [{"entity_type": 116, "form": 0, "name": "point", "count": 40,
                                  "n_points": 40, "first_d_sequence": 1}]


def test_skipped_entities_listed_with_reasons():
    result = _run(DATA / "106-040.igs", "--json")
    doc = json.loads(result.stdout)["input"]
    assert doc["n_points"] == 2
    assert [s["where"] for s in doc["skipped"]] == ["D 5", "D 7", "D 9", "D 11", "D 13", "D 15",
                                                    "D 17"]
    assert "216 (linear dimension)" in doc["skipped"][-1]["message"]
    text = _run(DATA / "106-040.igs")
    assert text.exit_code == 0
    assert "IGES, 2 points, units inch (file)" in text.output
    assert "D 13: [annotation-entity] entity 106 (copious data) form 40" in text.output


def test_csv_with_bad_lines_and_units_option(tmp_path):
    f = tmp_path / "p.csv"
    f.write_text("x;y\n" + "\n".join(f"{i},5;{i}" for i in range(10)) + "\noops;1\n")
    doc = json.loads(_run(f, "--json", "--units", "um").stdout)["input"]
    assert doc["format"] == "csv" and doc["n_points"] == 10 and doc["units"] == "um"
    assert doc["skipped"] == [{"code": "bad-line", "where": "line 12",
                               "message": "field 1 ('oops') is not a number"}]
    assert doc["bounding_box_mm"]["max"][:2] == pytest.approx([9.5e-3, 9e-3], rel=1e-15)


def test_3d_input_reports_its_plane(tmp_path):
    f = tmp_path / "p.txt"
    t = np.linspace(0, 2 * np.pi, 20, endpoint=False)
    f.write_text("\n".join(f"4.5 {np.cos(a):.9f} {np.sin(a):.9f}" for a in t) + "\n")
    doc = json.loads(_run(f, "--json").stdout)["input"]
    assert doc["plane"]["name"] == "yz" and doc["plane"]["flatness_um"] == 0.0
    assert "plane: yz (coordinate)" in _run(f).output


def test_errors(tmp_path):
    bad = tmp_path / "bad.igs"
    bad.write_text(" " * 72 + "S      1\n")
    result = _run(bad)
    assert result.exit_code == 3
    assert result.stderr == ("metro: error: bad.igs: S section sequence 1: file ends here "
                             "without a T section (truncated)\n")
    garbage = tmp_path / "g.csv"
    garbage.write_text("hello\nworld\n")
    result = _run(garbage)
    assert result.exit_code == 3 and "g.csv: no line of 2 or more numbers" in result.stderr
    result = _run(garbage, "--units", "yard")
    assert result.exit_code == 2 and "'mm', 'inch', 'um'" in result.stderr
    result = _run(tmp_path / "missing.csv")  # an input error (exit 3), not a usage error
    assert result.exit_code == 3 and "missing.csv: no such file" in result.stderr
