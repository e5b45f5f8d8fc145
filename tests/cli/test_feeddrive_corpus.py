"""``feeddrive program info`` and ``simulate program`` on real programs from other software.

The corpus is tests/data/gcode (MANIFEST.toml: source, writer, licence). The cut lengths
are checked against values worked out by hand from each program's own text (its
parameters, loops and coordinates), not against our reader.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli

CORPUS = Path(__file__).resolve().parents[1] / "data" / "gcode" / "programs"
HAL = "_hal[plasmac.cut-feed-rate]=1000"


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def info(name, *extra):
    result = run("program", "info", CORPUS / name, "--json", *extra)
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)["program"]


def test_qtplasmac_circles_with_parameters_loops_and_a_hal_feed():
    # #1 = 50, #2 = 3 iterations, radius #4 * #1 for #4 = 0.5, 1.0, 1.5: 25, 50, 75 mm
    p = info("qtplasmac_metric_circles.ngc", "--param", HAL)
    assert p["dialect"] == "linuxcnc"
    assert p["dialect_reason"] == "auto: G64 P (RS274/NGC) at line 10"
    assert p["beam"]["kind"] == "spindle"
    assert p["beam_on_length_mm"] == pytest.approx(2 * math.pi * (25 + 50 + 75), abs=1e-9)
    assert p["n_arc"] == 3
    ignored = {i["word"]: i["count"] for i in p["ignored"]}
    assert ignored["M52"] == 1 and ignored["$"] == 6  # M52 P1 once; M3 $0 and M5 $0 x3
    missing = run("program", "info", CORPUS / "qtplasmac_metric_circles.ngc")
    assert missing.exit_code == 3
    assert "--param '_hal[plasmac.cut-feed-rate]=VALUE'" in missing.stderr


def test_qtplasmac_squares_side_by_side_with_the_simulation():
    # squares of side 2 * #4 * #1 = 50, 100, 150 mm: perimeters 200 + 400 + 600
    p = info("qtplasmac_metric_squares.ngc", "--param", HAL)
    assert p["beam_on_length_mm"] == pytest.approx(1200.0, abs=1e-9)
    assert p["pierce_count"] == 3
    sim = run("simulate", "program", CORPUS / "qtplasmac_metric_squares.ngc", "--param", HAL,
              "--ideal", "--kp", "2730.7", "--json")
    assert sim.exit_code == 0, sim.stderr
    doc = json.loads(sim.stdout)
    assert doc["feature_summary"]["n_corners"] >= 12


def test_fabtotum_marlin_laser_with_its_own_m_codes():
    # M61 S250 laser on, M62 off (FABtotum firmware); four 50 mm squares
    p = info("fabtotum_four_squares.gcode")
    assert p["dialect"] == "marlin"
    assert (p["beam"]["kind"], p["beam"]["on"], p["beam"]["off"]) == ("mcode", "M61", "M62")
    assert p["beam_on_length_mm"] == pytest.approx(4 * 200.0, abs=1e-9)
    assert p["dwell_s"] == pytest.approx(2.0, abs=1e-12)  # G4 S1 twice: Marlin reads S in s


def test_grbl_program_with_controller_lines_and_g28():
    p = info("escriba_example4_grbl.gcode")
    assert p["dialect"] == "grbl" and p["dialect_reason"].startswith("auto: controller line")
    ignored = {i["word"]: i["count"] for i in p["ignored"]}
    # G28 moves (to home): it is not among the words that do not move XY
    assert ignored["grbl $ line"] == 3 and "G28" not in ignored


def test_cutter_compensation_needs_a_kerf_and_then_simulates():
    name = CORPUS / "dxf2gcode_rippen_g42.ngc"
    refused = run("program", "info", name)
    assert refused.exit_code == 3 and "--kerf-mm" in refused.stderr
    sim = run("simulate", "program", name, "--kerf-mm", "0.5", "--ideal", "--kp", "2730.7",
              "--json")
    assert sim.exit_code == 0, sim.stderr


def test_a_marking_only_program_is_never_a_pass():
    # the QtPlasmaC air-scribe sample marks with spindle $1 only: nothing is cut
    result = run("simulate", "program", CORPUS / "qtplasmac_metric_air_scribe.ngc", "--param",
                 HAL, "--ideal", "--kp", "2730.7", "--tolerance-um", "1000")
    assert result.exit_code == 1
    assert "verdict: NOTHING CUT" in result.stdout


def test_rotary_programs_are_refused_with_the_word():
    result = run("program", "info", CORPUS / "sheetcam_plasmac_pipe_rotary.ngc", "--param",
                 "_hal[plasmac.float-switch-travel]=1.5", "--param", HAL)
    assert result.exit_code == 3
    assert "A270: motion of the A axis" in result.stderr and result.stderr.count("\n") == 1
