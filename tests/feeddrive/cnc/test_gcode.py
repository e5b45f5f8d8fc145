"""Tests of the G-code interpreter (feeddrive.cnc.gcode) against exact geometry."""

import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.gcode import Dwell, parse_gcode, read_gcode
from feeddrive.cnc.path import Line
from feeddrive.errors import InputError
from metro.resources import data_path

SETTINGS = settings(max_examples=60, deadline=None)
TOL = 1e-9  # mm: exact arithmetic up to float rounding of a few operations


def codes(program):
    """Problem codes; the short snippets here end without M2 (tested on its own below)."""
    return [p.code for p in program.problems if p.code != "no-program-end"]


def test_a_program_without_its_end_is_said_to_be_truncated():
    # rs274 refuses such a file ("File ended with no percent sign or program end"); a
    # truncated download looks just like it: read, with a warning
    cut = parse_gcode("G21 G1 X1 F100\nG1 X2\n")
    assert [p.code for p in cut.problems] == ["no-program-end"]
    for ending in ("M2\n", "M30\n"):
        assert parse_gcode("G21 G1 X1 F100\n" + ending).problems == ()
    assert parse_gcode("%\nG21 G1 X1 F100\n%\n").problems == ()


def test_lines_arcs_and_full_circle_lengths():
    p = parse_gcode("G21 G90\nG0 X10 Y0\nM3 S100\nG1 X20 F2000\n"
                    "G3 X20 Y0 I-5 J0\nG2 X30 Y0 R5\nM5\n")
    kinds = [(m.rapid, m.segment.kind) for m in p.moves]
    assert kinds == [(True, "line"), (False, "line"), (False, "arc"), (False, "arc")]
    assert p.moves[1].length_mm == pytest.approx(10.0, abs=TOL)
    assert p.moves[2].segment.is_full_circle
    assert p.moves[2].length_mm == pytest.approx(2 * math.pi * 5, abs=TOL)
    half = p.moves[3].segment
    assert half.length_mm == pytest.approx(math.pi * 5, abs=TOL)
    assert half.centre_mm == pytest.approx((25.0, 0.0), abs=TOL)
    assert p.moves[1].feed_mm_min == 2000.0
    assert all(m.line == s for m, s in zip(p.moves, (2, 4, 5, 6), strict=True))
    assert p.moves[1].segment.source_line == 4
    assert codes(p) == []


def test_r_form_positive_and_negative_quarter():
    # quarter circle from (10,0) to (0,10): R>0 is the 90 deg arc, R<0 the 270 deg arc
    short = parse_gcode("G21 G0 X10 Y0\nG3 X0 Y10 R10 F100").moves[1].segment
    long = parse_gcode("G21 G0 X10 Y0\nG3 X0 Y10 R-10 F100").moves[1].segment
    assert short.sweep_rad == pytest.approx(math.pi / 2, abs=1e-12)
    assert short.centre_mm == pytest.approx((0.0, 0.0), abs=TOL)
    assert long.sweep_rad == pytest.approx(3 * math.pi / 2, abs=1e-12)
    assert long.centre_mm == pytest.approx((10.0, 10.0), abs=TOL)


def test_absolute_and_incremental_arc_centres_agree():
    a = parse_gcode("G21 G90 G91.1\nG0 X5 Y5\nG2 X15 Y5 I5 J0 F500").moves[1].segment
    b = parse_gcode("G21 G90 G90.1\nG0 X5 Y5\nG2 X15 Y5 I10 J5 F500").moves[1].segment
    assert a.centre_mm == b.centre_mm == (10.0, 5.0)
    assert a.sweep_rad == b.sweep_rad == pytest.approx(-math.pi, abs=1e-12)


def test_inch_program_converts_everything_to_mm():
    p = parse_gcode("G20 G90\nG64 P0.002\nG0 X1 Y1\nG1 X2 F10\nG2 X3 Y1 I0.5\n")
    line = p.moves[1]
    assert line.segment.end_mm == pytest.approx((50.8, 25.4), abs=TOL)
    assert line.feed_mm_min == pytest.approx(254.0, abs=TOL)
    assert line.tolerance_mm == pytest.approx(0.0508, abs=TOL)
    assert p.moves[2].segment.radius_mm == pytest.approx(12.7, abs=TOL)
    assert p.units == "inch"


def test_incremental_distance_and_spelling_variants():
    text = "%\r\nO0042\r\nn5 g21 g91\r\ng 0 0 x1 0 y 5\r\ng01 X-.5 f1.e3\r\n%\r\n"
    with pytest.raises(InputError, match="E word has no use"):  # 1.e3 is F1. E3
        parse_gcode(text)
    p = parse_gcode(text.replace("f1.e3", "F1000."))
    assert p.program_number == 42
    assert p.moves[0].segment.end_mm == (10.0, 5.0)
    assert p.moves[1].segment.end_mm == (9.5, 5.0)
    assert p.moves[0].n_number is None and p.moves[1].feed_mm_min == 1000.0


def test_beam_states_m_codes_and_grbl_s_switching():
    p = parse_gcode("G21 G90 F1000\nG1 X1\nM3 S500\nG1 X2\nS0\nG1 X3\nS200 G1 X4\nM5\n"
                    "G1 X5\nM4 G1 X6\nG0 X0\n")
    assert [m.beam_on for m in p.moves] == [False, True, False, True, False, True, True]
    assert [m.power for m in p.moves][:4] == [None, 500.0, 0.0, 200.0]
    assert codes(p) == ["rapid-beam-on"]
    s = p.summary()
    assert s["pierce_count"] == 3  # X1-2, X3-4, X5-6
    assert s["beam_on_length_mm"] == pytest.approx(3.0, abs=TOL)


def test_m3_without_s_is_on_with_a_warning():
    p = parse_gcode("G21 M3\nG1 X5 F100\nM5")
    assert p.moves[0].beam_on
    assert codes(p) == ["no-power"]


def test_exact_stop_modes_and_tolerance():
    p = parse_gcode("G21 F100\nG1 X1\nG61\nG1 X2\nG64 P0.05\nG1 X3\nG9 G1 X4\nG64\nG1 X5")
    flags = [(m.exact_stop, m.tolerance_mm) for m in p.moves]
    assert flags == [(False, None), (True, None), (False, 0.05), (True, 0.05), (False, None)]


def test_dwell_units_and_z_moves():
    p = parse_gcode("G21\nG0 Z5\nG4 P500\nG1 X1 Z-1 F100\nG4 X1.5\nG1 Z2\n", dialect="fanuc")
    dw = p.dwells
    assert [d.seconds for d in dw] == [0.5, 1.5]
    assert isinstance(p.items[0], Dwell) and dw[1].position_mm == (1.0, 0.0)
    assert len(p.moves) == 1 and p.moves[0].z_mm == -1.0
    fanuc = parse_gcode("G21\nG4 P500\nG1 X1 F10", dwell_p_units="ms")
    assert fanuc.dwells[0].seconds == 0.5
    # LinuxCNC and grbl: P in seconds; Marlin: P in ms, S in s (module feeddrive.cnc.dialect)
    assert parse_gcode("G4 P0.5", dialect="linuxcnc").dwells[0].seconds == 0.5
    assert parse_gcode("G4 P0.5", dialect="grbl").dwells[0].seconds == 0.5
    assert parse_gcode("G4 P250\nG4 S2", dialect="marlin").dwells[1].seconds == 2.0
    assert parse_gcode("G4 P250", dialect="marlin").dwells[0].seconds == 0.25
    with pytest.raises(InputError, match="G4 X: a dwell in X is Fanuc's"):
        parse_gcode("G4 X1", dialect="linuxcnc")
    with pytest.raises(InputError, match="dwell_p_units: expected one of s, ms, got 'min'"):
        parse_gcode("G4 P1", dwell_p_units="min")


def test_warnings_are_coded_with_lines():
    text = ("G1 X1 F100\n/G1 X2\nT3\nG1 X2\nG0 X-5 Y5000\nG1 X2\nG1 X2\nM0\nM30\n"
            "G1 X9\n")
    p = parse_gcode(text, travel_mm=(2685.0, 1270.0), source="w.nc")
    got = [(q.code, q.line, q.count) for q in p.problems]
    assert got == [("units-assumed", 1, 1), ("block-delete", 2, 1), ("zero-length", 4, 2),
                   ("beyond-travel", 5, 2), ("program-stop", 8, 1), ("after-end", 10, 1)]
    assert str(p.problems[3]).startswith("w.nc: 2 x move reaches X -5.000..2.000")
    assert str(p.problems[2]) == ("w.nc: 2 x zero-length XY moves dropped (first at line 4) "
                                  "[zero-length]")
    assert p.ignored == (("T", 1, 3),) and p.ignored_text() == "T x1 (line 3)"
    assert len(p.moves) == 4  # the block after M30 is not read


def test_arc_end_slightly_off_its_circle_keeps_the_centre_and_its_start_radius():
    # end radius 5.004 vs 5: within the 0.01 mm tolerance -> warning; the centre is the
    # programmed one, the radius the start's, the end on the ray to the programmed end
    # (LinuxCNC cuts a spiral to it); the next move starts where the arc ends, and goes to
    # its programmed point; no chord (it would make two false 90-degree corners)
    p = parse_gcode("G21\nG2 X10.004 Y0 I5 F100\nG1 X10.004 Y5\nG1 X10.004 Y5.0")
    arc, line = (m.segment for m in p.moves)
    assert codes(p) == ["arc-radius", "zero-length"]
    assert arc.start_mm == pytest.approx((0.0, 0.0), abs=1e-9)
    assert arc.centre_mm == (5.0, 0.0) and arc.radius_mm == 5.0
    assert arc.end_mm == pytest.approx((10.0, 0.0), abs=1e-9)
    assert line.start_mm == arc.end_mm and line.end_mm == (10.004, 5.0)
    assert "largest by 4 µm" in p.problems[0].message


def test_arc_off_its_circle_then_a_move_to_its_programmed_end_is_zero_length():
    # CAM output often repeats the arc's end point: zero length as programmed, not a
    # 0.004 mm line from where the arc ends
    p = parse_gcode("G21\nG2 X10.004 Y0 I5 F100\nG1 X10.004 Y0\nG2 X0 Y0 I-5.002\nM2")
    assert [m.segment.kind for m in p.moves] == ["arc", "arc"]
    assert codes(p) == ["arc-radius", "zero-length"]


@pytest.mark.parametrize(("text", "where", "fragment"), [
    ("G21 G18 G2 X1 I1 F10\n", "line 1 column 9", "G2 in the G18 plane: only XY arcs"),
    ("G21 G19 G41 D1\n", "line 1 column 9", "G41: cutter compensation only in the XY plane"),
    ("G41 D1\n", "line 1 column 1", "G41: no kerf width for D1/T1; give --kerf-mm"),
    ("G21\nG81 X1 Y1 Z-1 R1\n", "line 2 column 1", "G81: canned drilling cycles are not"),
    ("G38.2 X1\n", "line 1 column 1", "G38.2: probing is not 2-D cutting"),
    ("G95\n", "line 1 column 1", "G95: feed per revolution has no meaning for a beam"),
    ("G12 X1\n", "line 1 column 1", "G12 is not a G code of the linuxcnc dialect"),
    ("G1 A5 F10\n", "line 1 column 4", "A5: motion of the A axis - a rotary or extra axis"),
    ("G0 G1 X1\n", "line 1 column 4", "G0 and G1 are both in the motion group"),
    ("M3 M5\n", "line 1 column 4", "M3 and M5 are both in the spindle group"),
    ("G21\nG1 X1\n", "line 2 column 1", "G1 with no feed rate: give F"),
    ("G80\nX1\n", "line 2 column 1", "axis words but no motion mode"),
    ("G1 X1 X2 F1\n", "line 1 column 7", "X word given twice in one block"),
    ("G1 X1 N10 F1\n", "line 1 column 7", "N line number must be the first word"),
    ("G21 G0 X0\nG2 X10 Y0 I4 F1\n", "line 2 column 11", "arc end point is 6 mm from"),
    ("G21 G0 X0\nG2 X0 Y0 R5 F1\n", "line 2 column 10", "R-form arc with end point = start"),
    ("G21 G0 X0\nG2 X20 Y0 R5 F1\n", "line 2 column 11", "|R| = 5 mm is smaller than half"),
    ("G21 G0 X0\nG2 X10 R5 I5 F1\n", "line 2 column 8", "R together with I/J"),
    ("G21 F10\nG1 X1 R5\n", "line 2 column 7", "R word with G1; arc words need G2/G3"),
    ("G21 G0 X0\nG2 X10 F1\n", "line 2", "G2 without I/J or R"),
    ("G21\nG4\n", "line 2 column 1", "G4 without its dwell time (P)"),
    ("G21\nG1 X1 F-5\n", "line 2 column 7", "F-5: feed must be >= 0"),
    ("G21\nG1 X1 E2 F5\n", "line 2 column 7", "E2: the E word has no use in this block"),
    ("G21 G2 X1 I.5 P1.5 F1\n", "line 1 column 15", "P1.5: the number of turns must be"),
    ("G21 G93 G1 X1\n", "line 1 column 9", "G93 inverse-time mode needs F in every"),
    ("G21 G41.1 D1\nG42 D1\n", "line 2 column 1", "G42: cutter compensation is already on"),
    ("#1=[1/0]\n", "line 1 column 1", "division by zero"),
    ("G1 X#<nope> F1\n", "line 1", "named parameter #<nope> is not defined"),
    ("F#<_hal[plasmac.cut-feed-rate]>\n", "line 1", "give its value with --param "
     "'_hal[plasmac.cut-feed-rate]=VALUE'"),
    ("o1 while [1]\no1 endwhile\n", "line 1", "blocks executed - an endless loop?"),
    ("o1 if [1]\n", "line 1", "o1 if is never closed (no o1 endif)"),
    ("o<x> call\n", "line 1", "o<x> call: no 'o<x> sub' in this file"),
    ("G52 X1\n", "line 1", "G52 (local coordinate system) is Fanuc's; use --dialect fanuc"),
    ("#1=2\n", "line 1", "parameters and expressions is not part of the grbl dialect"),
    # hardening: numbers no machine can run (issue: dwell 1e308, feed 1e-321, moves of 1e308)
    ("G21 G4 P90000\n", "line 1 column 8", "a dwell of 90000 s is longer than a day"),
    ("G21 G1 X1 F0.0000001\n", "line 1 column 11", "F1e-07: a feed below 0.001 per minute"),
    ("G21 G0 X" + "9" * 400 + "\n", "line 1 column 8", "X has more digits than a float"),
    ("G21 G0 X[" + "9" * 400 + "]\n", "line 1 column 10", "more digits than a float can"),
    ("G21 G0 X2000000\n", "line 1 column 8", "X2e+06: a position beyond 1000 m is not"),
])
def test_refused_programs_name_file_line_column(text, where, fragment):
    dialect = "grbl" if "grbl" in fragment else "linuxcnc" if "Fanuc's" in fragment else "auto"
    with pytest.raises(InputError) as exc:
        if "endless" in fragment:
            from feeddrive.cnc import interpreter

            old, interpreter.MAX_EXECUTED_BLOCKS = interpreter.MAX_EXECUTED_BLOCKS, 1000
            try:
                parse_gcode(text, source="bad.nc", dialect=dialect)
            finally:
                interpreter.MAX_EXECUTED_BLOCKS = old
        else:
            parse_gcode(text, source="bad.nc", dialect=dialect)
    msg = str(exc.value)
    assert msg.startswith(f"bad.nc {where}")
    assert fragment in msg
    assert "\n" not in msg


# --------------------------------------------------------------------------- properties

coords = st.floats(-500, 500, allow_nan=False).map(lambda v: round(v, 3))


@SETTINGS
@given(points=st.lists(st.tuples(coords, coords), min_size=2, max_size=8))
def test_absolute_and_incremental_programs_give_the_same_path(points):
    absolute = "G21 G90 F1000\n" + "".join(f"G1 X{x:.3f} Y{y:.3f}\n" for x, y in points)
    inc, prev = ["G21 G91 F1000"], (0.0, 0.0)
    for x, y in points:
        inc.append(f"G1 X{x - prev[0]:.6f} Y{y - prev[1]:.6f}")
        prev = (x, y)
    a = parse_gcode(absolute).moves
    b = parse_gcode("\n".join(inc)).moves
    assert len(a) == len(b)
    for ma, mb in zip(a, b, strict=True):
        assert ma.segment.end_mm == pytest.approx(mb.segment.end_mm, abs=1e-5)


@SETTINGS
@given(cx=coords, cy=coords, r=st.floats(0.5, 200), a0=st.floats(-math.pi, math.pi),
       a1=st.floats(-math.pi, math.pi), ccw=st.booleans())
def test_ij_arc_geometry_matches_the_programmed_circle(cx, cy, r, a0, a1, ccw):
    x0, y0 = cx + r * math.cos(a0), cy + r * math.sin(a0)
    x1, y1 = cx + r * math.cos(a1), cy + r * math.sin(a1)
    chord = math.hypot(x1 - x0, y1 - y0)
    same = f"{x0:.9f} {y0:.9f}" == f"{x1:.9f} {y1:.9f}"  # as LinuxCNC: a full circle
    assume(same or chord > 1e-6)

    def program(g):
        return (f"G21 G90 G0 X{x0:.9f} Y{y0:.9f}\n"
                f"{g} X{x1:.9f} Y{y1:.9f} I{cx - x0:.9f} J{cy - y0:.9f} F100\n")

    def the_arc(g):
        return [m.segment for m in parse_gcode(program(g)).moves
                if isinstance(m.segment, Arc)][-1]

    arc = the_arc("G3" if ccw else "G2")
    assert arc.radius_mm == pytest.approx(r, abs=1e-6)
    if same:  # end point = start point: a full circle
        assert arc.is_full_circle
        assert arc.end_mm == pytest.approx((x0, y0), abs=1e-6)
        return
    assert arc.end_mm == pytest.approx((x1, y1), abs=1e-6)
    sweep = (a1 - a0) % (2 * math.pi) if ccw else -((a0 - a1) % (2 * math.pi))
    assert arc.sweep_rad == pytest.approx(sweep, abs=1e-6 / r + 1e-9)
    # the opposite direction covers the rest of the same circle
    other = the_arc("G2" if ccw else "G3")
    assert other.radius_mm == arc.radius_mm
    assert arc.length_mm + other.length_mm == pytest.approx(2 * math.pi * arc.radius_mm,
                                                            rel=1e-12)


def test_sample_programs_read_cleanly():
    names = ["testpart1.nc", "testpart2_inch.nc", "grbl_nameplate.nc", "plasma_flange.nc"]
    for name in names:
        p = read_gcode(data_path(f"samples/{name}"), travel_mm=(2685.0, 1270.0))
        assert p.moves, name
        assert set(codes(p)) <= {"beyond-travel"}, (name, codes(p))
    part = read_gcode(data_path("samples/testpart1.nc"))
    # D44 hole: the full circle of radius 22 mm
    hole = [m for m in part.moves if isinstance(m.segment, Arc) and m.segment.is_full_circle]
    assert len(hole) == 1 and hole[0].segment.radius_mm == 22.0
    # square hole cut in G61: its four sides stop exactly
    square = [m for m in part.moves if 230 <= (m.n_number or 0) <= 280]
    assert all(m.exact_stop for m in square) and len(square) == 6
    # beam-on length: circle lead-in 10 + 2 pi 22, slot, square, outer contour
    expected = (10 + 2 * math.pi * 22) + (5 + 15 + math.pi * 5 + 30 + math.pi * 5 + 15) \
        + (7.5 + 7.5 + 15 + 15 + 15 + 7.5) + (5 + 65 + 15 + 15 + 70 + 130 + 85 + 50
                                              + math.hypot(3, 3))
    assert part.summary()["beam_on_length_mm"] == pytest.approx(expected, abs=1e-9)
    assert part.summary()["pierce_count"] == 4
    inch = read_gcode(data_path("samples/testpart2_inch.nc"))
    assert inch.summary()["extent_mm"]["x_max"] == pytest.approx(4 * 25.4, abs=TOL)
    assert all(isinstance(m.segment, Line | Arc) for m in inch.moves)


def test_read_gcode_refuses_what_is_not_a_regular_file(tmp_path):
    # a FIFO would block forever, /dev/zero would fill the memory (metro.io.read_file_bytes)
    import os

    fifo = tmp_path / "p.nc"
    os.mkfifo(fifo)
    for path, why in ((fifo, "not a regular file"), (tmp_path, "not a regular file"),
                      ("/dev/zero", "not a regular file")):
        with pytest.raises(InputError, match=why):
            read_gcode(path)


def test_read_gcode_refuses_binary(tmp_path):
    f = tmp_path / "x.nc"
    f.write_bytes(b"G1\x00X1")
    with pytest.raises(InputError, match="not a text file"):
        read_gcode(f)
