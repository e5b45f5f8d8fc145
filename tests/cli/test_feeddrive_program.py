"""``feeddrive program info`` and ``feeddrive simulate program`` through click's CliRunner."""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.cnc.gcode import read_gcode
from feeddrive.cnc.plan import plan_program
from feeddrive.machine.params import load_machine
from metro.io.predicted import COLUMNS
from metro.io.predicted import read_predicted_csv as read_predicted
from metro.resources import data_path

PART1 = str(data_path("samples/testpart1.nc"))
SMALL = ("%\nO7 (small test part)\nG21 G90 G17\nG0 X5 Y0\nM3 S1000\nG4 P0.2\nG1 X8 F2000\n"
         "G3 X8 Y0 I-3 J0\nM5\nG0 X20 Y-5\nM3\nG1 Y0\nG1 X30\nG1 Y10\nG1 X20\nG1 Y0\nM5\nM30\n%\n")


def run(*args):
    return CliRunner().invoke(cli, list(args))


@pytest.fixture
def small(tmp_path):
    f = tmp_path / "small.nc"
    f.write_bytes(SMALL.replace("\n", "\r\n").encode())
    return str(f)


def test_info_json_matches_the_library():
    result = run("program", "info", PART1, "--json")
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["schema"] == "feeddrive.program.info/1"
    assert doc["units"]["length"] == "mm"
    prog = read_gcode(PART1)
    plan = plan_program(prog, load_machine("mazak-stx48"))
    p = doc["program"]
    assert p["n_moves"] == 28 and p["n_arc"] == 3 and p["pierce_count"] == 4
    assert p["beam_on_length_mm"] == pytest.approx(prog.summary()["beam_on_length_mm"],
                                                   rel=1e-12)
    assert doc["time"]["total_time_s"] == pytest.approx(plan.total_time_s, rel=1e-12)
    assert doc["time"]["dwell_s"] == 2.0
    assert p["problems"] == []


def test_info_text_and_warnings_on_stderr(tmp_path):
    f = tmp_path / "w.nc"
    f.write_text("G1 X10 F1000\nT2\n")
    result = run("program", "info", str(f))
    assert result.exit_code == 0
    assert "w.nc: 1 moves (0 rapid, 1 line, 0 arc)" in result.stdout
    assert "time estimate" in result.stdout and "2 warning(s)" in result.stdout
    assert "dialect linuxcnc (auto: no dialect-specific words (RS274/NGC))" in result.stdout
    assert "feeddrive: warning: w.nc line 1: no G20/G21 before the first dimension" in \
        result.stderr
    assert "ignored: T x1 (line 2)" in result.stdout


def test_info_refuses_unsupported_gcode_with_line_and_column(tmp_path):
    f = tmp_path / "bad.nc"
    f.write_bytes(b"G21 G90\r\nG1 X1 F100\r\nG81 X2 R1 Z-1\r\n")
    result = run("program", "info", str(f))
    assert result.exit_code == 3
    assert result.stderr.startswith("feeddrive: error: bad.nc line 3 column 1: G81: canned "
                                    "drilling cycles are not 2-D cutting")
    assert result.stderr.count("\n") == 1


def test_missing_file_is_an_input_error(tmp_path):
    result = run("program", "info", str(tmp_path / "none.nc"))
    assert result.exit_code == 3
    assert "none.nc: cannot read (no such file)" in result.stderr


def test_dwell_units_option(small):
    s = json.loads(run("program", "info", small, "--json", "--dialect", "linuxcnc").stdout)
    ms = json.loads(run("program", "info", small, "--json", "--dwell-p-units", "ms").stdout)
    assert s["program"]["dwell_s"] == 0.2 and ms["program"]["dwell_s"] == pytest.approx(2e-4)
    # the O7 line makes auto read Fanuc (G4 P in ms): said loudly on stderr
    auto = run("program", "info", small)
    assert "G4 P read in ms: the fanuc dialect (auto: program number O7 at line 2)" in \
        auto.stderr
    bad = run("program", "info", small, "--dwell-p-units", "min")
    assert bad.exit_code == 2 and "'min' is not one of 's', 'ms'" in bad.stderr


def test_simulate_program_json(small):
    result = run("simulate", "program", small, "--ideal", "--kp", "2730.7", "--json")
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["schema"] == "feeddrive.simulate.program/1"
    assert doc["program"]["program_number"] == 7
    sim = doc["simulation"]
    assert sim["ideal"] is True and sim["kv_per_s"]["x"] == pytest.approx(43.67, abs=0.01)
    kinds = [f["feature"] for f in doc["features"]]
    # the hole: lead-in corner; the square: lead-in corner + its 4 corners (the 4th where
    # the outline closes, at its own start), all outer (convex corners of the part)
    assert kinds.count("arc") == 1 and kinds.count("corner") == 6
    fs = doc["feature_summary"]
    assert fs["n_arcs"] == 1 and fs["n_corners"] == 6 and fs["n_straights"] == 6
    corners = [f for f in doc["features"] if f["feature"] == "corner"]
    assert [c["corner_kind"] for c in corners] == ["lead-in", "lead-in", "outer", "outer",
                                                   "outer", "outer"]
    assert [c["closing"] for c in corners] == [False] * 5 + [True]
    # in the material convention: the three corners turned at feed are cut into (the
    # lag rounds them: overcut); at the closing one, where the lead-in joins, the tool
    # comes out of the lead-in's right turn below the first edge, in the scrap: that
    # edge keeps material there (undercut)
    assert fs["n_outer_corners"] == 4 and fs["n_inner_corners"] == 0
    turned = [c["deviation_material_um"] for c in corners[2:5]]
    assert all(m < 0 for m in turned) and corners[5]["deviation_material_um"] > 0
    assert fs["max_corner_overcut_um"] == pytest.approx(-min(turned))
    assert fs["max_corner_undercut_um"] == pytest.approx(corners[5]["deviation_material_um"])
    corner_max = max(abs(f["deviation_um"]) for f in doc["features"]
                     if f["feature"] == "corner")
    assert abs(fs["worst_corner_deviation_um"]) == corner_max
    assert sim["contour_error_um"]["max_abs"] >= corner_max
    assert doc["controller"]["x"]["kp"] == 2730.7 and doc["controller"]["y"]["kd"] == 0.0


def test_simulate_program_kpy_changes_only_y(small):
    a = json.loads(run("simulate", "program", small, "--ideal", "--json").stdout)
    b = json.loads(run("simulate", "program", small, "--ideal", "--kpy", "4096.05",
                       "--json").stdout)
    assert b["simulation"]["kv_per_s"]["x"] == a["simulation"]["kv_per_s"]["x"]
    # Kv is proportional to Kp (3.21-3.22)
    assert b["simulation"]["kv_per_s"]["y"] / a["simulation"]["kv_per_s"]["y"] == \
        pytest.approx(4096.05 / 2730.7, rel=1e-12)


def test_simulate_program_out_folder(small, tmp_path):
    out = tmp_path / "rep"
    result = run("simulate", "program", small, "--ideal", "--out", str(out))
    assert result.exit_code == 0, result.stderr
    assert "contour error on the cut" in result.stdout
    assert sorted(p.name for p in out.iterdir()) == [
        "deviation_map.png", "path.png", "predicted.csv", "report.json", "report.md"]
    doc = json.loads((out / "report.json").read_text())
    pred = read_predicted(out / "predicted.csv")
    assert (out / "predicted.csv").read_text().splitlines()[0] == ",".join(COLUMNS)
    assert len(pred) == doc["simulation"]["n_samples"]
    # the contour error column is the one the report summarises (cut samples only)
    assert max(abs(v) for v in pred.contour_error_um) >= \
        doc["simulation"]["contour_error_um"]["max_abs"] - 1e-6
    assert pred.segment.max() == doc["program"]["n_moves"] - 1
    assert pred.t_s[1] - pred.t_s[0] == pytest.approx(0.001, abs=1e-9)
    md = (out / "report.md").read_text()
    assert "| # | line | feature |" in md and "R 3.000 mm (full)" in md
    again = run("simulate", "program", small, "--ideal", "--out", str(out))
    assert again.exit_code == 2 and "pass --overwrite" in again.stderr


def test_simulate_program_rejects_a_bad_split(small):
    result = run("simulate", "program", small, "--split", "half")
    assert result.exit_code == 2 and "'half' is not one of 'auto', 'none'" in result.stderr


def test_info_on_every_bundled_sample():
    for name in ("testpart1.nc", "testpart2_inch.nc", "grbl_nameplate.nc",
                 "plasma_flange.nc"):
        result = run("program", "info", str(data_path(f"samples/{name}")), "--json")
        assert result.exit_code == 0, (name, result.stderr)
        doc = json.loads(result.stdout)
        assert doc["time"]["total_time_s"] > 0 and math.isfinite(doc["time"]["total_time_s"])


def test_in_position_option_adds_the_waits(small):
    a = json.loads(run("program", "info", small, "--json").stdout)["time"]
    b = json.loads(run("program", "info", small, "--json", "--in-position-s", "0.1").stdout)
    # the small part has one rapid -> feed transition (the rapid to the square is followed
    # by M3 and the lead-in); the first rapid is followed by a G4 dwell, not a feed move
    assert b["time"]["settle_s"] == pytest.approx(0.1, rel=1e-12)
    assert b["time"]["total_time_s"] == pytest.approx(a["total_time_s"] + 0.1, rel=1e-12)
    text = run("program", "info", small, "--in-position-s", "0.1").stdout
    assert "in-position waits 0.10 s" in text


def test_unstable_gains_exit_4(tmp_path):
    f = tmp_path / "s.nc"
    f.write_text("G21 G90\nM3 S1\nG1 X20 F2000\nM5\n")
    result = run("simulate", "program", str(f), "--kp", "400000", "--ideal")
    assert result.exit_code == 4
    assert "feeddrive: error: simulation diverged" in result.stderr


def test_tolerance_verdict_exit_codes(small):
    doc = json.loads(run("simulate", "program", small, "--ideal", "--json").stdout)
    worst = doc["simulation"]["contour_error_um"]["max_abs"]
    ok = run("simulate", "program", small, "--ideal", "--json", "--tolerance-um",
             str(worst * 1.01))
    assert ok.exit_code == 0 and json.loads(ok.stdout)["verdict"]["pass"] is True
    bad = run("simulate", "program", small, "--ideal", "--json", "--tolerance-um",
              str(worst * 0.99))
    assert bad.exit_code == 1  # ran, verdict failed
    v = json.loads(bad.stdout)["verdict"]
    assert v["pass"] is False and v["out_of_tolerance"]
    assert max(o["deviation_um"] for o in v["out_of_tolerance"]) == pytest.approx(worst,
                                                                                rel=1e-12)
    text = run("simulate", "program", small, "--ideal", "--tolerance-um", "1")
    assert text.exit_code == 1 and "verdict: FAIL" in text.stdout


def test_sample_every_thins_predicted_csv_and_metro_reads_it(small, tmp_path):
    full, thin = tmp_path / "full", tmp_path / "thin"
    assert run("simulate", "program", small, "--ideal", "--out", str(full)).exit_code == 0
    r = run("simulate", "program", small, "--ideal", "--sample-every", "10", "--out", str(thin))
    assert r.exit_code == 0, r.stderr
    a, b = read_predicted(full / "predicted.csv"), read_predicted(thin / "predicted.csv")
    # every 10th period, plus each element's first and last sample; the same numbers
    assert len(a) / 10 <= len(b) < len(a) / 10 + 4 * (a.segment.max() + 2)
    assert set(b.segment.tolist()) == set(a.segment.tolist())
    rows = [round(t * 1000) for t in b.t_s]
    assert set(range(0, len(a), 10)) <= set(rows) and rows[-1] == len(a) - 1
    assert b.contour_error_um.tolist() == [a.contour_error_um[k] for k in rows]
    # the JSON report is the same as without thinning
    ja, jb = (json.loads((d / "report.json").read_text()) for d in (full, thin))
    assert ja["simulation"] == jb["simulation"] and ja["features"] == jb["features"]
    assert run("simulate", "program", small, "--sample-every", "0").exit_code == 2
