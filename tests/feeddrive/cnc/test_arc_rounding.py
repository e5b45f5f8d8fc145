"""CAM output rounded to a few decimals: arcs a little off their circles make no false corners.

A circle written as tangent arcs whose end points are rounded to 4 decimals (as CamBam and
most posts write them) puts each programmed end some 1e-5 mm off the arc's circle. LinuxCNC
cuts a spiral to it: the path stays tangent, so the feed never drops at the junctions. The
reference is the closed form of a trapezoidal profile over the whole closed path (no
junction slows down): t = L / v + v / a for a feed v reached within the path.
"""

import math

import pytest

from feeddrive.cnc.corners import CornerModel
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import Limits, plan_program

RADIUS_MM = 10.0
FEED_MM_MIN = 600.0
ACCEL_MM_S2 = 250.0


def rounded_circle(n_arcs: int, decimals: int) -> str:
    lines = ["G21 G90 G17 G94", "M3 S1000", f"G0 X{RADIUS_MM:.{decimals}f} Y0", f"F{FEED_MM_MIN:g}"]
    x0, y0 = RADIUS_MM, 0.0
    for k in range(1, n_arcs + 1):
        a = 2 * math.pi * k / n_arcs
        x, y = round(RADIUS_MM * math.cos(a), decimals), round(RADIUS_MM * math.sin(a), decimals)
        lines.append(f"G3 X{x:.{decimals}f} Y{y:.{decimals}f} I{-x0:.{decimals}f} "
                     f"J{-y0:.{decimals}f}")
        x0, y0 = x, y
    return "\n".join(lines + ["M5", "M2"]) + "\n"


@pytest.mark.parametrize("model", ["keep", "linuxcnc", "junction-deviation", "angle"])
def test_a_rounded_circle_is_cut_without_slowing_down(model):
    program = parse_gcode(rounded_circle(72, 4))
    assert any(p.code == "arc-radius" for p in program.problems)  # the case at hand
    cuts = [m for m in program.moves if not m.rapid]
    assert all(m.segment.kind == "arc" for m in cuts)  # no chords
    length = sum(m.length_mm for m in cuts)
    assert length == pytest.approx(2 * math.pi * RADIUS_MM, rel=1e-5)
    limits = Limits(rapid_mm_min=(24000.0, 24000.0), cutting_mm_min=(15000.0, 15000.0),
                    rapid_accel_mm_s2=(1500.0, 1500.0),
                    cutting_accel_mm_s2=(ACCEL_MM_S2, ACCEL_MM_S2),
                    corners=CornerModel(model=model, junction_deviation_mm=0.01,
                                        max_speed_step_mm_min=600.0))
    plan = plan_program(program, limits)
    v = FEED_MM_MIN / 60.0
    # the rounded points bend the path by under 1e-5 rad a junction: no corner rule slows
    # down for that; the closed form holds to the arc lengths' rounding
    expected = length / v + v / ACCEL_MM_S2
    assert plan.time_breakdown()["cutting_s"] == pytest.approx(expected, rel=1e-4)


def test_a_rounded_circle_under_cutter_compensation_has_no_chords():
    # the same 4-decimal circle cut with G41.1 (kerf compensation on the control): the
    # compensated arcs keep their start radius too (kerf_geometry.to_elements), so no chord
    # of a few 0.00001 mm makes false corners, and the path stays continuous
    body = rounded_circle(72, 4).splitlines()
    at = body.index(f"F{FEED_MM_MIN:g}") + 1
    text = "\n".join(body[:at] + ["G41.1 D1", f"G1 X{RADIUS_MM + 1:.4f} Y0",
                                  f"G1 X{RADIUS_MM:.4f} Y0"] + body[at:]) + "\n"
    program = parse_gcode(text)
    comp = [m for m in program.moves if m.comp_radius_mm > 0]
    assert len(comp) > 70
    tiny = [m for m in comp if m.segment.kind == "line" and m.length_mm < 0.02]
    assert tiny == []
    for a, b in zip(program.moves, program.moves[1:], strict=False):
        assert math.dist(a.segment.end_mm, b.segment.start_mm) < 1e-12
