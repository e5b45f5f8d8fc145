"""Corner models of the feed planner (feeddrive.cnc.corners) against their closed forms.

References: grbl 1.1 planner.c (junction deviation: v^2 = a delta sin(phi/2)/(1 - sin(phi/2)));
the geometry of a circle tangent to both legs of a corner (LinuxCNC's circular blends within
G64 P); Fanuc's speed-difference corner deceleration (parameter 1783: no axis changes its
speed by more than the allowed step); a look-ahead window that must stop the axes in time.
"""

from __future__ import annotations

import math
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.corners import blend_radius_mm, corner_speed_mm_s
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import Limits, plan_program
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.machine.program_setup import CornerModel
from metro.resources import data_path

A = 250.0  # mm/s^2


def limits(model: CornerModel) -> Limits:
    return Limits(rapid_mm_min=(24000, 24000), cutting_mm_min=(15000, 15000),
                  rapid_accel_mm_s2=(1500, 1500), cutting_accel_mm_s2=(A, A), corners=model)


def junctions(text: str, model: CornerModel) -> list[float]:
    plan = plan_program(parse_gcode(text), limits(model))
    return [m.v_entry_mm_s for m in plan.moves]


SQUARE = "G21 G90 M3 S1\nG1 X50 F6000\nG1 Y50\nG1 X0\nG1 Y0\n"


def test_grbl_junction_deviation_at_a_right_angle():
    s = math.sin(math.pi / 4)  # sin(phi/2), phi = 90 degrees
    expected = math.sqrt(A * 0.02 * s / (1 - s))
    v = junctions(SQUARE, CornerModel(model="junction-deviation", junction_deviation_mm=0.02))
    assert v[1:] == pytest.approx([expected] * 3, rel=1e-12)


def test_fanuc_speed_step_rule():
    # 90 degrees: each axis changes by the full speed -> v = dv; 45 degrees: the larger
    # axis change is sin(45) = 0.7071 of the speed
    model = CornerModel(model="angle", max_speed_step_mm_min=900.0)
    v = junctions(SQUARE, model)
    assert v[1:] == pytest.approx([15.0] * 3, rel=1e-12)
    v45 = junctions("G21 G1 X50 F6000\nG1 X100 Y50\n", model)
    assert v45[1] == pytest.approx(15.0 / math.sin(math.pi / 4), rel=1e-12)


def test_linuxcnc_blend_within_tolerance_and_half_the_moves():
    # G64 P0.05 at 90 degrees: r = tol sin45/(1 - sin45); short moves (2 mm): r <= 1 mm
    model = CornerModel(model="linuxcnc")
    r_tol = 0.05 * math.sin(math.pi / 4) / (1 - math.sin(math.pi / 4))
    v = junctions("G21 G64 P0.05\n" + SQUARE, model)
    assert v[1] == pytest.approx(math.sqrt(A * r_tol), rel=1e-12)
    short = junctions("G21 G1 X2 F6000\nG1 Y2\n", model)  # no P: only the lengths limit it
    assert short[1] == pytest.approx(math.sqrt(A * 1.0), rel=1e-12)
    assert blend_radius_mm(math.pi / 2, lengths_mm=(2.0, 8.0)) == pytest.approx(1.0)


def test_keep_model_is_the_thesis_continuous_mode():
    v = junctions(SQUARE, CornerModel())
    # the feed is reachable over 50 mm (100^2 / (2 * 250) = 20 mm): kept through the corner
    assert v[1:] == pytest.approx([100.0] * 3, rel=1e-12)
    tol = junctions("G21 G64 P0.01\n" + SQUARE, CornerModel())
    assert tol[1] == pytest.approx(corner_speed_mm_s(math.pi / 2, tolerance_mm=0.01,
                                                     accel_mm_s2=A), rel=1e-12)


@settings(max_examples=50, deadline=None)
@given(turn=st.floats(0.01, math.pi - 0.01), tol=st.floats(1e-3, 1.0))
def test_blend_circle_lies_at_the_tolerance_from_the_vertex(turn, tol):
    # geometry: the circle tangent to both legs with radius r has its nearest point at
    # r / sin(phi/2) - r from the vertex
    r = blend_radius_mm(turn, tolerance_mm=tol)
    s = math.cos(turn / 2)
    assert r / s - r == pytest.approx(tol, rel=1e-9)


def test_look_ahead_window_stops_the_axes_in_time():
    # 1000 collinear 0.1 mm blocks at F6000 (100 mm/s; 20 mm to reach it from rest): with a
    # 10-block window the entry speed may not exceed sqrt(2 a 1 mm) = 22.36 mm/s
    text = "G21 G91\n" + "G1 X0.1 F6000\n" * 1000
    v_free = max(junctions(text, CornerModel()))
    v_window = junctions(text, CornerModel(window_blocks=10))
    assert v_free == pytest.approx(100.0, rel=1e-12)
    assert max(v_window) == pytest.approx(math.sqrt(2 * A * 1.0), rel=1e-9)


def test_preset_table_and_errors(tmp_path):
    # the preset without its own [cnc.lookahead] table (up to the next table)
    text = re.sub(r"\[cnc\.lookahead\]\n.*?(?=\n\[)", "",
                  data_path("machines/mazak-stx48.toml").read_text(), count=1, flags=re.S)
    assert "lookahead]" not in text
    f = tmp_path / "m.toml"
    f.write_text(text.replace("[cnc]\n", "[cnc.lookahead]\nmodel = \"angle\"\n"
                              "max_speed_step_mm_min = 450.0\nwindow_blocks = 20\n\n[cnc]\n", 1))
    m = load_machine(f)
    assert m.lookahead == CornerModel(model="angle", max_speed_step_mm_min=450.0,
                                      window_blocks=20)
    assert Limits.from_machine(m).corners is m.lookahead
    f.write_text(text.replace("[cnc]\n", "[cnc.lookahead]\nmodel = \"fast\"\n\n[cnc]\n", 1))
    with pytest.raises(InputError, match=r"\[cnc.lookahead\] lookahead model: expected one of"):
        load_machine(f)
