"""Tests of the feed planner (feeddrive.cnc.plan) against closed forms of trapezoidal motion."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.corners import corner_speed_mm_s
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import Limits, plan_program
from feeddrive.cnc.reference import sample_plan
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine

LIM = Limits(rapid_mm_min=(24000.0, 24000.0), cutting_mm_min=(15000.0, 15000.0),
             rapid_accel_mm_s2=(1500.0, 1500.0), cutting_accel_mm_s2=(250.0, 250.0))
A = 250.0  # mm/s^2, cutting acceleration of LIM
REL = 1e-12  # closed forms evaluated in float: agreement to rounding


def t_rest_to_rest(length, v, a):
    """Time of a rest-to-rest trapezoid (triangle when too short)."""
    if length >= v * v / a:
        return length / v + v / a
    return 2 * math.sqrt(length / a)


def t_move(length, v0, v1, vmax, a):
    """Time of one move from v0 to v1 with peak speed at most vmax."""
    vp = min(vmax, math.sqrt((2 * a * length + v0 ** 2 + v1 ** 2) / 2))
    return (vp - v0) / a + (vp - v1) / a + (length - (2 * vp ** 2 - v0 ** 2 - v1 ** 2)
                                            / (2 * a)) / vp


def plan(text, limits=LIM):
    return plan_program(parse_gcode("G21 G90\n" + text), limits)


def test_limits_from_the_mazak_preset_convert_m_s2_to_mm_s2():
    lim = Limits.from_machine(load_machine("mazak-stx48"))
    assert lim.rapid_accel_mm_s2 == (1500.0, 1500.0)   # thesis: 1.5 m/s^2
    assert lim.cutting_accel_mm_s2 == (250.0, 250.0)   # thesis: 0.25 m/s^2
    assert lim.rapid_mm_min == (24000.0, 24000.0)
    assert lim.cutting_mm_min == (15000.0, 15000.0)


def test_thesis_positioning_move_time():
    # thesis 4.5: 200 mm at 24 m/min with 1.5 m/s^2 -> 200/400 + 400/1500 s
    p = plan("G0 X200")
    assert p.total_time_s == pytest.approx(0.5 + 400 / 1500, rel=REL)
    assert p.moves[0].limited_by == "rapid"


@pytest.mark.parametrize("length", [100.0, 1.0])  # trapezoid and triangle
def test_single_feed_move(length):
    p = plan(f"G1 X{length} F6000")
    assert p.total_time_s == pytest.approx(t_rest_to_rest(length, 100.0, A), rel=REL)


def test_feed_above_the_axis_limit_is_capped():
    p = plan("G1 X1000 F20000")
    assert p.moves[0].v_max_mm_s == pytest.approx(250.0, rel=REL)
    assert p.moves[0].limited_by == "axis"


def test_full_circle_and_arc_acceleration_limit():
    p = plan("G0 X22\nG3 X22 Y0 I-22 F2000")
    v = 2000 / 60
    arc = p.moves[1]
    assert arc.limited_by == "feed"
    assert arc.duration_s == pytest.approx(t_rest_to_rest(2 * math.pi * 22, v, A), rel=REL)
    small = plan("G0 X1\nG3 X1 Y0 I-1 F2000").moves[1]
    # v^2 / R = a  ->  v = sqrt(250 * 1) mm/s
    assert small.limited_by == "arc"
    assert small.v_peak_mm_s == pytest.approx(math.sqrt(A * 1.0), rel=REL)


def test_exact_stop_continuous_and_tolerance_corners():
    v = 6000 / 60
    square = "G1 X50 F6000\nG1 Y50\n"
    stop = plan("G61\n" + square)
    assert stop.total_time_s == pytest.approx(2 * t_rest_to_rest(50, v, A), rel=REL)
    cont = plan("G64\n" + square)  # no P: the feed is kept through the corner
    assert cont.total_time_s == pytest.approx(t_rest_to_rest(100, v, A), rel=REL)
    assert cont.moves[0].v_exit_mm_s == pytest.approx(v, rel=REL)
    tol = plan("G64 P0.01\n" + square)
    vj = corner_speed_mm_s(math.pi / 2, tolerance_mm=0.01, accel_mm_s2=A)
    # inscribed blend: r = tol sin45 / (1 - sin45), v = sqrt(a r)
    r = 0.01 * math.sin(math.pi / 4) / (1 - math.sin(math.pi / 4))
    assert vj == pytest.approx(math.sqrt(A * r), rel=REL)
    assert tol.moves[0].v_exit_mm_s == pytest.approx(vj, rel=REL)
    expected = t_move(50, 0, vj, v, A) + t_move(50, vj, 0, v, A)
    assert tol.total_time_s == pytest.approx(expected, rel=REL)
    g9 = plan("G64\nG9 G1 X50 F6000\nG1 Y50\n")
    assert g9.total_time_s == pytest.approx(stop.total_time_s, rel=REL)


def test_collinear_moves_with_different_feeds_slow_down_before_the_junction():
    p = plan("G1 X100 F6000\nG1 X200 F3000")
    v1, v2 = 100.0, 50.0
    expected = t_move(100, 0, v2, v1, A) + t_move(100, v2, 0, v2, A)
    assert p.total_time_s == pytest.approx(expected, rel=REL)


def test_known_program_time_with_dwell_rapids_and_beam_switch():
    text = ("G0 X10 Y10\nM3 S100\nG4 P0.5\nG1 X60 F3000\nG1 Y40\nM5\nG1 Y60\n"
            "G0 X0 Y0\n")
    p = plan(text)
    v = 50.0
    rapid1 = t_rest_to_rest(math.hypot(10, 10), 400 * math.sqrt(2), 1500 * math.sqrt(2))
    cut = t_rest_to_rest(50 + 30, v, A)  # X60 and Y40 blend (G64 no P)
    off = t_rest_to_rest(20, v, A)       # beam switch: a stop
    rapid2 = t_rest_to_rest(math.hypot(60, 60), 400 / math.cos(math.atan2(60, 60)),
                            1500 / math.cos(math.atan2(60, 60)))
    assert p.total_time_s == pytest.approx(rapid1 + 0.5 + cut + off + rapid2, rel=1e-9)
    br = p.time_breakdown()
    assert br["dwell_s"] == 0.5
    assert br["feed_beam_off_s"] == pytest.approx(off, rel=1e-12)
    assert br["cutting_s"] == pytest.approx(cut, rel=1e-12)


def test_sampled_reference_follows_the_closed_form():
    p = plan("G1 X100 F6000\nG3 X100 Y0 I-20 J0\n")
    ts = 0.001
    ref = sample_plan(p, ts_s=ts, settle_s=0.1)
    assert ref.n_samples == math.ceil((p.total_time_s + 0.1) / ts - 1e-9) + 1
    # accelerating phase: x = a t^2 / 2
    k = np.arange(1, 300)
    assert ref.x_mm[k] == pytest.approx(A * (k * ts) ** 2 / 2, abs=1e-9)
    assert ref.vx_mm_s[k] == pytest.approx(A * k * ts, abs=1e-9)
    on_arc = ref.segment == 1
    r = np.hypot(ref.x_mm[on_arc] - 80, ref.y_mm[on_arc])
    assert np.max(np.abs(r - 20)) < 1e-9  # samples lie on the programmed circle
    # velocity is tangent: perpendicular to the radius vector on the arc
    dot = (ref.x_mm[on_arc] - 80) * ref.vx_mm_s[on_arc] + ref.y_mm[on_arc] * ref.vy_mm_s[on_arc]
    assert np.max(np.abs(dot)) < 1e-9
    assert ref.speed_mm_s.max() <= 100.0 + 1e-9
    assert (ref.x_mm[-1], ref.y_mm[-1]) == pytest.approx((100.0, 0.0), abs=1e-9)
    assert not ref.moving[-1]


def test_dwell_samples_stand_still_at_the_dwell_point():
    p = plan("G1 X10 F600\nG4 P0.2\nG1 X20\n")
    ref = sample_plan(p, ts_s=0.001)
    t_dwell = p.dwells[0][0]
    sel = (ref.t_s > t_dwell + 1e-6) & (ref.t_s < t_dwell + 0.2 - 1e-6)
    assert sel.sum() == pytest.approx(199, abs=1)
    assert np.all(ref.x_mm[sel] == 10.0) and np.all(ref.speed_mm_s[sel] == 0.0)
    assert np.all(ref.segment[sel] == 0)


def test_bad_arguments():
    p = plan("G1 X10 F600")
    with pytest.raises(InputError, match="ts_s: expected a positive period"):
        sample_plan(p, ts_s=0)
    with pytest.raises(InputError, match="limits: expected Limits or a Machine"):
        plan_program(parse_gcode("G21 G1 X1 F1"), {"a": 1})
    with pytest.raises(InputError, match="no XY moves to plan"):
        plan_program(parse_gcode("G21\n"), LIM)
    with pytest.raises(InputError, match=r"Limits.rapid_mm_min: expected 2 positive"):
        Limits(rapid_mm_min=(0, 1), cutting_mm_min=(1, 1), rapid_accel_mm_s2=(1, 1),
               cutting_accel_mm_s2=(1, 1))


coord = st.integers(-200, 200)


@settings(max_examples=40, deadline=None)
@given(pts=st.lists(st.tuples(coord, coord), min_size=2, max_size=8),
       feed=st.integers(100, 20000), tol=st.sampled_from(["", " P0.01", " P0.5"]))
def test_profile_invariants(pts, feed, tol):
    text = f"G64{tol}\nF{feed}\n" + "".join(f"G1 X{x} Y{y}\n" for x, y in pts)
    prog = parse_gcode("G21 G90\n" + text)
    if not prog.moves:
        return
    p = plan_program(prog, LIM)
    total_len = sum(m.length_mm for m in prog.moves)
    vmax = min(feed / 60, 250.0 * math.sqrt(2))
    # no faster than the top speed, no slower than stopping at every vertex
    assert p.total_time_s >= total_len / vmax * (1 - 1e-12)
    stops = sum(t_rest_to_rest(m.length_mm, pm.v_max_mm_s, pm.accel_mm_s2)
                for m, pm in zip(prog.moves, p.moves, strict=True))
    assert p.total_time_s <= stops * (1 + 1e-9)
    for pm in p.moves:
        assert pm.v_peak_mm_s <= pm.v_max_mm_s * (1 + 1e-12)
        assert abs(pm.v_exit_mm_s ** 2 - pm.v_entry_mm_s ** 2) <= \
            2 * pm.accel_mm_s2 * pm.move.length_mm * (1 + 1e-9) + 1e-9
    ref = sample_plan(p, ts_s=0.002)
    step = np.hypot(np.diff(ref.x_mm), np.diff(ref.y_mm))
    v_top = max(pm.v_peak_mm_s for pm in p.moves)  # the sampled speed may miss the peak
    assert step.max() <= v_top * 0.002 * (1 + 1e-9) + 1e-9
    assert (ref.x_mm[-1], ref.y_mm[-1]) == pytest.approx(prog.moves[-1].segment.end_mm,
                                                         abs=1e-9)


def test_in_position_wait_after_rapids():
    text = "G0 X10\nG1 X20 F600\nG0 X30\nG0 X40\nG1 X50\n"
    base = plan(text)
    p = plan_program(parse_gcode("G21 G90\n" + text), LIM, in_position_s=0.25)
    # two rapid -> feed transitions (X10 -> X20 and X40 -> X50); rapid -> rapid: none
    assert p.total_time_s == pytest.approx(base.total_time_s + 0.5, rel=1e-12)
    assert p.settle_s == 0.5 and p.time_breakdown()["dwell_s"] == 0.0
    assert [d.position_mm for _, d in p.dwells] == [(10.0, 0.0), (40.0, 0.0)]
    ref = sample_plan(p, ts_s=0.001)
    t0 = p.dwells[0][0]
    sel = (ref.t_s > t0 + 1e-6) & (ref.t_s < t0 + 0.25 - 1e-6)
    assert np.all(ref.x_mm[sel] == 10.0) and not ref.moving[sel].any()
    with pytest.raises(InputError, match="in_position_s: expected a time >= 0"):
        plan_program(parse_gcode("G21 G1 X1 F1"), LIM, in_position_s=-1.0)
