"""The Fanuc, grbl and Marlin dialects, LinuxCNC control flow, beam rules and the CLI.

Every expected path is worked out by hand in the test from the controller documentation
cited in its comment (independent of the interpreter): exact numbers, in mm.
"""

from __future__ import annotations

import json
import operator
from functools import reduce

import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

import feeddrive.cnc.interpreter as interpreter
from feeddrive.cli import cli
from feeddrive.cnc.dialect import BeamRule, parse_beam_rule
from feeddrive.cnc.gcode import Dwell, parse_gcode
from feeddrive.errors import InputError


def ends(program):
    """(x, y) end of every XY move, rounded to 1 nm."""
    return [tuple(round(c, 6) for c in m.segment.end_mm) for m in program.moves]


def cuts(program):
    """(x_end, cutting) of every move."""
    return [(round(m.segment.end_mm[0], 6), m.cutting) for m in program.moves]


def dwells(program):
    return [round(i.seconds, 9) for i in program.items if isinstance(i, Dwell)]


def codes(program):
    return {p.code for p in program.problems}


def ignored(program):
    return {word: count for word, count, _ in program.ignored}


# ============================================================================== Fanuc

def test_fanuc_m98_p_l_and_p_repeat_digits_and_m99_return():
    # Fanuc 0i-MF B-64604EN, "Subprogram (M98, M99)": M98 P<O number> L<repeats>; with the
    # repeat count in the P digits, M98 P31234 calls O1234 three times (4 digits program
    # number, the digits before it the repeat count); M99 returns to the block after M98.
    text = ("%\nO1000 (MAIN)\nG21 G90\nG0 X0 Y0\nM3 S100\nM98 P1234 L2\nM98 P31234\nG1 Y10\n"
            "M5\nM30\nO1234 (STEP +10 IN X)\nG91 G1 X10 F1000\nG90\nM99\n%\n")
    p = parse_gcode(text)
    assert p.dialect == "fanuc" and p.program_number == 1000
    # 2 + 3 calls of "+10 in X" from X0, then Y10 back in the main program
    assert ends(p) == [(10, 0), (20, 0), (30, 0), (40, 0), (50, 0), (50, 10)]
    assert [m.line for m in p.moves] == [12] * 5 + [8]
    assert all(m.cutting for m in p.moves)
    assert p.end == "M30"


def test_fanuc_m98_shares_locals_and_m99_in_main_ends():
    # B-64604EN, "Custom macro", "Local variables": a subprogram called with M98 runs at the
    # caller's macro level (same #1..#33); only G65/G66 open a new level.
    text = "O1\nG21 G90 M3 S1\n#1=5\nM98 P2000\nG1 Y#1\nM99\nO2000\nG1 X#1 F100\n#1=8\nM99\n"
    p = parse_gcode(text)
    assert ends(p) == [(5, 0), (5, 8)]
    assert p.end == "M99"  # M99 in the main program: its end here (the control would rewind)


def test_fanuc_g65_arguments_and_local_scope():
    # B-64604EN, "Custom macro", "Macro call", "Simple call (G65)", argument specification I:
    # A->#1, B->#2, I->#4, J->#5; each G65 call opens a new level of local variables #1-#33,
    # the caller's come back at M99. Common variables #100-#199 are shared by all levels.
    text = ("O1\nG21 G90 M3 S1\n#1=7\n#100=0\nG65 P9000 A10 B20 I3 J4\nG65 P9000 A1 B2 I3 J4\n"
            "G1 X#1 Y#100 F100\nM30\nO9000\nG1 X#1 Y#2 F100\nG1 X#4 Y#5\n#1=99\n#100=#100+1\n"
            "M99\n")
    p = parse_gcode(text)
    assert ends(p) == [(10, 20), (3, 4), (1, 2), (3, 4), (7, 2)]


def test_fanuc_if_goto_loop_on_a_common_variable():
    # B-64604EN, "Custom macro", "Branch and repetition": IF [<condition>] GOTO n jumps to
    # sequence number n when the condition holds; GT GE LT LE EQ NE.
    text = "O1\nG21 G90 M3 S1\n#100=5\nN10 G1 X#100 F100\n#100=#100+5\nIF [#100 LE 20] GOTO 10\n" \
           "GOTO 99\nG1 Y50\nN99 G1 Y1\nM30\n"
    p = parse_gcode(text)
    assert ends(p) == [(5, 0), (10, 0), (15, 0), (20, 0), (20, 1)]
    assert [m.n_number for m in p.moves] == [10, 10, 10, 10, 99]


def test_fanuc_while_do_end_nested():
    # B-64604EN, "Custom macro", "Repetition (WHILE statement)": WHILE [c] DOm ... ENDm
    # repeats while c holds; DO1..DO3 may nest.
    text = ("O1\nG21 G90 M3 S1 F100\n#1=0\nWHILE [#1 LT 3] DO1\n#2=0\nWHILE [#2 LT 2] DO2\n"
            "G1 X[#1*10+#2+1] Y[#1+1]\n#2=#2+1\nEND2\n#1=#1+1\nEND1\nM30\n")
    p = parse_gcode(text)
    assert ends(p) == [(1, 1), (2, 1), (11, 2), (12, 2), (21, 3), (22, 3)]


def test_fanuc_unbalanced_while_is_refused():
    # B-64604EN: every DOm needs its ENDm
    with pytest.raises(InputError, match=r"line 3: WHILE .. DO1 has no END1"):
        parse_gcode("O1\n#1=0\nWHILE [#1 LT 3] DO1\n#1=#1+1\n")


def test_fanuc_g04_p_milliseconds_and_x_u_seconds():
    # B-64604EN, "Dwell (G04)": G04 P in ms (no decimal point), X or U in s.
    p = parse_gcode("O1\nG21\nG04 P500\nG04 X1.5\nG04 U0.25\n")
    assert dwells(p) == [0.5, 1.5, 0.25]
    assert "dwell-p-units" in codes(p)  # the guessed unit of P is said
    # explicitly Fanuc: no note; LinuxCNC reads P in s and refuses X
    assert "dwell-p-units" not in codes(parse_gcode("G04 P500", dialect="fanuc"))
    assert dwells(parse_gcode("G4 P2", dialect="linuxcnc")) == [2.0]
    with pytest.raises(InputError, match="a dwell in X is Fanuc's"):
        parse_gcode("G4 X2", dialect="linuxcnc")


def test_fanuc_g52_local_shift_and_cancel():
    # B-64604EN, "Local coordinate system (G52)": G52 X.. Y.. shifts the workpiece
    # coordinate system by the vector; G52 X0 Y0 cancels it.
    text = "O1\nG21 G90 M3 S1\nG52 X100 Y50\nG1 X1 Y1 F100\nG52 X0 Y0\nG1 X1 Y1\nM30\n"
    p = parse_gcode(text)
    assert ends(p) == [(101, 51), (1, 1)]
    assert [m.offset_mm for m in p.moves] == [(100.0, 50.0), (0.0, 0.0)]
    with pytest.raises(InputError, match="G52 .* is Fanuc's"):
        parse_gcode("G21\nG52 X1\n", dialect="linuxcnc")


def test_fanuc_n_numbers_percent_framing_and_block_delete():
    # B-64604EN, "Program configuration": % starts and ends the tape (nothing after the
    # closing % is read), N sequence numbers, '/' optional block skip (switch off here:
    # the block runs, with a warning).
    text = "%\nO1\nG21 G90 M3 S1\nN10 G1 X1 F100\nN20 G1 X2\n/G1 X3\nM5\n%\nG1 X50\n"
    p = parse_gcode(text)
    assert ends(p) == [(1, 0), (2, 0), (3, 0)]
    assert [m.n_number for m in p.moves] == [10, 20, None]
    assert "block-delete" in codes(p) and p.end == "%"


def test_fanuc_macros_are_refused_in_other_dialects():
    with pytest.raises(InputError, match="use --dialect fanuc"):
        parse_gcode("#1=0\nWHILE [#1 LT 3] DO1\n#1=#1+1\nEND1\n", dialect="linuxcnc")


# ============================================================================== grbl

def test_grbl_controller_lines_are_ignored_and_listed():
    # grbl 1.1 wiki, "Commands": $-commands ($H, $X, $$, $n=v, $J=..) and the real-time
    # characters ?, !, ~ are for the controller, not G-code.
    p = parse_gcode("$H\n$X\n$32=1\n?\nG21 G90 M3 S100\nG1 X10 F1000\n~\n")
    assert p.dialect == "grbl" and p.dialect_reason.startswith("auto: controller line '$H'")
    assert ignored(p) == {"grbl $ line": 3, "grbl '?'": 1, "grbl '~'": 1}
    assert ends(p) == [(10, 0)]


def test_grbl_laser_mode_g0_never_cuts_s0_off_m4_dynamic():
    # grbl 1.1 wiki, "Laser mode" ($32=1): G0 moves never fire the laser; with M3/M4 on,
    # S0 switches it off and S>0 on again; M4 is dynamic power (on in feed moves).
    text = "$32=1\nG21 G90\nM4 S500\nG0 X10\nG1 X20 F1000\nS0\nG1 X30\nS300\nG1 X40\nM5\nG1 X50\n"
    p = parse_gcode(text)
    assert cuts(p) == [(10, False), (20, True), (30, False), (40, True), (50, False)]
    assert p.moves[0].rapid and not p.moves[0].beam_on
    assert "rapid-beam-on" not in codes(p)
    # the same G0 under LinuxCNC cuts (and is warned about)
    q = parse_gcode("G21 G90\nM3 S500\nG0 X10\n", dialect="linuxcnc")
    assert q.moves[0].beam_on and "rapid-beam-on" in codes(q)


def test_grbl_g28_g92_and_g4_seconds():
    # grbl 1.1 wiki, "Commands" / G-code list: G28 goes to the position stored by G28.1
    # (here the preset's home); G92 X0 Y0 makes the current position the origin;
    # "G4 P<sec>": P in seconds.
    text = "$H\nG21 G90 M3 S100\nG1 X10 Y5 F1000\nG28\nG92 X0 Y0\nG1 X5\nG4 P0.5\nG28.1\n" \
           "G1 X20\nG28\nM5\n"
    p = parse_gcode(text, home_mm=(1.0, 2.0))
    # G28 to (1,2); the origin is then at (1,2): X5 -> machine (6,2); G28.1 stores (6,2);
    # X20 -> (21,2); G28 back to (6,2)
    assert ends(p) == [(10, 5), (1, 2), (6, 2), (21, 2), (6, 2)]
    assert [m.rapid for m in p.moves] == [False, True, False, False, True]
    assert dwells(p) == [0.5]
    assert "dwell-p-units" not in codes(p)


def test_grbl_refuses_parameters_and_expressions():
    # grbl 1.1 wiki, "Commands": no parameters or expressions (#, [..]) in grbl's G-code.
    with pytest.raises(InputError, match=r"line 3: parameters and expressions is not part "
                                         r"of the grbl dialect"):
        parse_gcode("$H\nG21\n#1=5\nG1 X#1 F100\n")
    with pytest.raises(InputError, match="line 2: parameters and expressions"):
        parse_gcode("G21\nG1 X[1+2] F100\n", dialect="grbl")


# ============================================================================== Marlin

def marlin_line(n, code):
    """A Marlin host line with line number and checksum (Marlin docs, "G-code" intro:
    the checksum is the XOR of all bytes before '*')."""
    body = f"N{n} {code}"
    return f"{body}*{reduce(operator.xor, body.encode(), 0)}"


def test_marlin_g4_p_ms_and_s_seconds():
    # Marlin docs, "G4 - Dwell": P<time in ms>, S<time in s>.
    p = parse_gcode("G21\nM3 S100\nG1 X1 F100\nG4 P250\nG4 S2\n", dialect="marlin")
    assert dwells(p) == [0.25, 2.0]
    assert parse_gcode("G4 S2\n").dialect == "marlin"  # G4 S is Marlin's


def test_marlin_m3_m4_m5_laser_and_g0_never_cuts():
    # Marlin docs, "M3 - Spindle CW / Laser On", "M4", "M5": S is the power; in laser
    # mode G0 moves do not fire the laser.
    text = "M117 cut\nG21 G90\nM3 S200\nG0 X10\nG1 X20 F1000\nM5\nG1 X30\nM4 S0\nG1 X40\n"
    p = parse_gcode(text)
    assert p.dialect == "marlin"
    assert cuts(p) == [(10, False), (20, True), (30, False), (40, False)]


def test_marlin_m106_m107_beam_rule():
    # Marlin docs, "M106 - Set Fan Speed" S0-255, "M107 - Fan Off": a laser on the fan
    # output is switched by M106 S.. / M107.
    text = "G21 G90\nM106 S255\nG1 X10 F1000\nM107\nG1 X20\nM106 S128\nG1 X30\nM106 S0\nG1 X40\n"
    p = parse_gcode(text)
    assert p.dialect == "marlin" and p.beam["kind"] == "mcode"
    assert (p.beam["on"], p.beam["off"]) == ("M106", "M107")
    assert cuts(p) == [(10, True), (20, False), (30, True), (40, False)]
    assert ignored(p) == {"M106": 3, "M107": 1}


def test_marlin_line_numbers_checksums_and_m117_text():
    # Marlin docs, "M117 - Set LCD Message": the rest of the line is text (not G-code);
    # host lines "N<n> <code>*<checksum>".
    lines = [marlin_line(1, "G21 G90"), marlin_line(2, "M3 S100"),
             marlin_line(3, "M117 G1 X99 (not a move)"), marlin_line(4, "G1 X10 F600"),
             marlin_line(5, "G1 Y10")]
    p = parse_gcode("\n".join(lines) + "\n")
    assert p.dialect == "marlin"
    assert ends(p) == [(10, 0), (10, 10)]
    assert [m.n_number for m in p.moves] == [4, 5]
    assert ignored(p)["M117"] == 1


def test_marlin_checksums_are_checked():
    # RepRap wiki, "G-code", checking: cs = XOR of the bytes before '*'; its example
    # "N3 T0*57"; Marlin refuses a mismatch and a checksum without a line number
    assert reduce(operator.xor, b"N3 T0", 0) == 57
    p = parse_gcode("N1 G21 G90*" + str(reduce(operator.xor, b"N1 G21 G90", 0))
                    + "\nN2 M3 S1*" + str(reduce(operator.xor, b"N2 M3 S1", 0))
                    + "\nN3 G1 X5 F600*" + str(reduce(operator.xor, b"N3 G1 X5 F600", 0))
                    + "\n")
    assert ends(p) == [(5, 0)]
    good = reduce(operator.xor, b"N3 G1 X5 F600", 0)
    bad = (good + 1) % 256
    with pytest.raises(InputError, match=rf"line 1 column 14: checksum \*{bad} does not match"):
        parse_gcode(f"N3 G1 X5 F600*{(good + 1) % 256}\n")
    with pytest.raises(InputError, match="without a line number N first"):
        parse_gcode("G1 X5 F600*12\n")
    # a checksum on an M117 line is not part of the message
    text = "N4 M117 hello"
    p = parse_gcode(f"{text}*{reduce(operator.xor, text.encode(), 0)}\nG21 G1 X1 F10\n")
    assert p.dialect == "marlin"
    # Fanuc: a '*' after a parameter is multiplication, not a checksum
    p = parse_gcode("O1\n#1=2*3\nG21 G1 X#1 F100\nM30\n", dialect="fanuc")
    assert ends(p) == [(6, 0)]


def test_marlin_refuses_parameters():
    with pytest.raises(InputError, match="not part of the marlin dialect"):
        parse_gcode("G21\n#1=3\nG1 X#1 F100\n", dialect="marlin")


# ============================================================================== LinuxCNC

LC = "G21 G90 M3 S1 F100\n"


def test_linuxcnc_sub_call_with_arguments_and_return_value():
    # LinuxCNC manual, "O Codes", "Subroutines": call [a] [b] sets #1, #2 in the sub;
    # "o.. return [expr]" sets #<_value> (and #<_value_returned> = 1) for the caller.
    text = LC + ("o100 sub\nG1 X#1 Y#2\no100 return [#1*#2]\no100 endsub\n"
                 "o100 call [3] [4]\nG1 X#<_value> Y#<_value_returned>\nM2\n")
    p = parse_gcode(text)
    assert ends(p) == [(3, 4), (12, 1)]


def test_linuxcnc_while_break_continue():
    # "O Codes", "Looping": continue goes back to the while's condition, break leaves the
    # loop.
    text = LC + ("#<i>=0\no1 while [#<i> LT 10]\n#<i>=[#<i>+1]\no2 if [#<i> EQ 2]\n"
                 "o1 continue\no2 endif\no3 if [#<i> EQ 4]\no1 break\no3 endif\nG1 X#<i>\n"
                 "o1 endwhile\nG1 Y1\nM2\n")
    assert ends(parse_gcode(text)) == [(1, 0), (3, 0), (3, 1)]


def test_linuxcnc_continue_in_while_rechecks_the_condition():
    # continue at i=3 must not run the body again: the condition 3 < 3 is false
    text = LC + ("#<i>=0\no1 while [#<i> LT 3]\n#<i>=[#<i>+1]\no2 if [#<i> EQ 3]\n"
                 "o1 continue\no2 endif\nG1 X#<i>\no1 endwhile\nM2\n")
    assert ends(parse_gcode(text)) == [(1, 0), (2, 0)]


@pytest.mark.parametrize(("v", "x"), [(1, 10), (2, 20), (3, 30)])
def test_linuxcnc_if_elseif_else_chain(v, x):
    # "O Codes", "Conditional": the first true branch runs, else the else branch; then
    # the line after endif.
    text = LC + (f"#<v>={v}\no1 if [#<v> EQ 1]\nG1 X10\no1 elseif [#<v> EQ 2]\nG1 X20\n"
                 "o1 elseif [#<v> GT 1]\nG1 X25\no1 else\nG1 X30\no1 endif\nG1 Y5\nM2\n")
    # v=2: the second elseif (2 > 1) is also true but only the first true branch runs
    x_last = 25 if v == 3 else x
    assert ends(parse_gcode(text)) == [(x_last, 0), (x_last, 5)]


def test_linuxcnc_if_else_without_elseif_and_if_without_else():
    text = LC + ("#<v>=0\no1 if [#<v>]\nG1 X10\no1 else\nG1 X30\no1 endif\n"
                 "o2 if [#<v>]\nG1 Y9\no2 endif\nG1 Y5\nM2\n")
    assert ends(parse_gcode(text)) == [(30, 0), (30, 5)]


def test_linuxcnc_repeat_with_continue():
    # "O Codes", "Repeat": repeat [n] runs the body n times; continue starts the next one.
    text = LC + ("#<i>=0\no1 repeat [4]\n#<i>=[#<i>+1]\no2 if [#<i> EQ 2]\no1 continue\n"
                 "o2 endif\nG1 X#<i>\no1 endrepeat\nM2\n")
    assert ends(parse_gcode(text)) == [(1, 0), (3, 0), (4, 0)]


def test_linuxcnc_do_while_and_continue_goes_to_the_test():
    # "O Codes", "Looping": do ... while [c] runs the body once before testing; continue
    # in a do loop goes to the closing while's test (i=4: 4 < 4 false, the loop ends
    # without another body)
    text = LC + ("#<i>=0\no1 do\n#<i>=[#<i>+1]\no2 if [#<i> EQ 4]\no1 continue\no2 endif\n"
                 "G1 X#<i>\no1 while [#<i> LT 4]\nG1 Y1\nM2\n")
    assert ends(parse_gcode(text)) == [(1, 0), (2, 0), (3, 0), (3, 1)]
    # the body runs once even when the condition is false from the start
    assert ends(parse_gcode(LC + "o1 do\nG1 X1\no1 while [0]\nM2\n")) == [(1, 0)]


def test_linuxcnc_nested_subs_named_local_and_global_scope():
    # "Parameters", "Named parameters": #<name> is local to the subroutine call it is set
    # in, #<_name> global; a sub may call another.
    text = LC + ("o<inner> sub\n#<a>=[#1*2]\nG1 X#<a>\no<inner> endsub\n"
                 "o<outer> sub\n#<a>=100\no<inner> call [#1+1]\nG1 Y#<a>\n#<_g>=[#<_g>+1]\n"
                 "o<outer> endsub\n#<_g>=0\n#<a>=7\no<outer> call [2]\no<outer> call [4]\n"
                 "G1 X#<a> Y#<_g>\nM2\n")
    # call [2]: inner [3] -> X6, outer's own #<a> -> Y100; call [4]: inner [5] -> X10, Y100;
    # main's #<a> is still 7, #<_g> counted 2 calls
    assert ends(parse_gcode(text)) == [(6, 0), (6, 100), (10, 100), (7, 2)]
    with pytest.raises(InputError, match=r"line 6 column 4: named parameter #<loc> is not "
                                         r"defined"):
        parse_gcode(LC + "o<s> sub\n#<loc>=5\no<s> endsub\no<s> call\nG1 X#<loc>\n")


def test_linuxcnc_numbered_locals_1_30_per_call():
    # "Parameters", "Subroutine parameters": #1-#30 are local to a call; #31 and above
    # global.
    text = LC + ("o1 sub\n#2=50\n#31=9\no1 endsub\n#2=3\n#31=1\no1 call [1]\nG1 X#2 Y#31\nM2\n")
    assert ends(parse_gcode(text)) == [(3, 9)]


def test_linuxcnc_exists():
    # "O Codes" / expressions: EXISTS[#<name>] is 1 for a set named parameter, else 0.
    text = LC + ("#<a>=3\no1 if [EXISTS[#<a>]]\nG1 X1\no1 endif\no2 if [EXISTS[#<b>]]\n"
                 "G1 X2\no2 else\nG1 X3\no2 endif\no3 if [EXISTS[#<_hal[x]>]]\nG1 Y7\n"
                 "o3 endif\nM2\n")
    assert ends(parse_gcode(text)) == [(1, 0), (3, 0)]
    assert ends(parse_gcode(text, params={"_hal[x]": 1})) == [(1, 0), (3, 0), (3, 7)]


def test_linuxcnc_endless_loop_guard(monkeypatch):
    # a while [1] loop without break never ends on the control either: refused with its line
    monkeypatch.setattr(interpreter, "MAX_EXECUTED_BLOCKS", 1000)
    with pytest.raises(InputError, match=r"line 5: more than 1000 blocks executed - an "
                                         r"endless loop\?"):
        parse_gcode(LC + "#<a>=0\no1 while [1]\n#<a>=[#<a>+1]\no1 endwhile\nM2\n")


def test_linuxcnc_unbalanced_and_misplaced_o_words():
    with pytest.raises(InputError, match="line 2: o1 while is never closed"):
        parse_gcode(LC + "o1 while [1]\nG1 X1\n")
    with pytest.raises(InputError, match="o2 continue outside an o2 while/do/repeat loop"):
        parse_gcode(LC + "o2 continue\n")
    with pytest.raises(InputError, match="o7 call: no 'o7 sub' in this file"):
        parse_gcode(LC + "o7 call\n")
    with pytest.raises(InputError, match="use --dialect linuxcnc"):
        parse_gcode("o1 sub\no1 endsub\n", dialect="fanuc")


_ops = st.sampled_from(["+", "-", "*", "/"])


@st.composite
def flat_expressions(draw):
    n = draw(st.integers(1, 6))
    nums = draw(st.lists(st.integers(1, 9), min_size=n + 1, max_size=n + 1))
    ops = draw(st.lists(_ops, min_size=n, max_size=n))
    return "".join(f"{a}{op}" for a, op in zip(nums, ops, strict=False)) + str(nums[-1])


@settings(max_examples=60, deadline=None)
@given(expr=flat_expressions(), count=st.integers(0, 6))
def test_parameter_loop_sums_an_expression_like_python(expr, count):
    # "O Codes" while loop and "Expressions" (precedence * / over + -, left to right): a loop
    # adding [expr] count times reaches count * the Python value of the same text.
    value = eval(expr)  # noqa: S307 - digits and + - * / only
    text = LC + (f"#<s>=0\n#<k>=0\no1 while [#<k> LT {count}]\n#<s>=[#<s>+[{expr}]]\n"
                 "#<k>=[#<k>+1]\no1 endwhile\nG1 X[#<s>+1000]\nM2\n")
    (move,) = parse_gcode(text).moves
    x = move.segment.end_mm[0]
    assert x == pytest.approx(1000 + count * value, abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(count=st.integers(0, 25), step=st.integers(1, 20))
def test_repeat_count_gives_that_many_moves(count, step):
    # "O Codes", "Repeat"; G91 incremental moves of `step` mm
    p = parse_gcode(LC + f"G91\no1 repeat [{count}]\nG1 X{step}\no1 endrepeat\nG1 Y1\nM2\n")
    assert ends(p) == [(k * step, 0) for k in range(1, count + 1)] + [(count * step, 1)]


@settings(max_examples=30, deadline=None)
@given(repeats=st.integers(1, 9), number=st.integers(1000, 9999))
def test_fanuc_p_repeat_digits(repeats, number):
    # B-64604EN "Subprogram": M98 P<repeats><4-digit number>
    text = f"O1\nG21 G90 M3 S1\nM98 P{repeats}{number}\nM30\nO{number}\nG91 G1 X2 F100\nM99\n"
    assert len(parse_gcode(text).moves) == repeats


# ============================================================================== beam rules

def test_beam_rule_parsing():
    assert parse_beam_rule("auto") is None
    assert parse_beam_rule("output:2") == BeamRule(kind="output", number=2)
    assert parse_beam_rule("analog:0") == BeamRule(kind="analog", number=0)
    assert parse_beam_rule("mcode:M61,M62") == BeamRule(kind="mcode", on="M61", off="M62")
    assert parse_beam_rule("z:0") == BeamRule(kind="z", z_mm=0.0)
    assert parse_beam_rule("feed") == BeamRule(kind="feed")
    assert parse_beam_rule("tool:1") == BeamRule(kind="tool", number=1)
    with pytest.raises(ValueError, match="expected one of auto, spindle, output:N"):
        parse_beam_rule("output:x")


def test_beam_output_m62_m63():
    # LinuxCNC M-code manual, "M62 to M65 Digital Output Control": M62 P n on, M63 P n off
    text = "G21 F100\nM62 P2\nG1 X10\nM63 P2\nG1 X20\nM62 P1\nG1 X30\n"
    p = parse_gcode(text)
    assert p.beam["kind"] == "output" and p.beam["number"] == 2
    assert p.beam["reason"] == "auto: M62/M64 P2 at line 2"
    assert cuts(p) == [(10, True), (20, False), (30, False)]
    # given output:1, only P1 counts
    assert cuts(parse_gcode(text, beam=parse_beam_rule("output:1"))) == \
        [(10, False), (20, False), (30, True)]


def test_beam_analog_m67():
    # LinuxCNC M-code manual, "M67 Synchronized Analog Output": M67 E n Q value
    p = parse_gcode("G21 F100\nM67 E3 Q50\nG1 X10\nM67 E3 Q0\nG1 X20\n")
    assert p.beam["kind"] == "analog" and p.beam["number"] == 3
    assert cuts(p) == [(10, True), (20, False)]


def test_beam_mcode_z_and_feed():
    p = parse_gcode("G21 F100\nM61\nG1 X10\nM62\nG1 X20\n")  # FABtotum laser: M61/M62
    assert p.beam["kind"] == "mcode" and cuts(p) == [(10, True), (20, False)]
    p = parse_gcode("G21 F100\nG0 Z5\nG1 X10\nG1 Z-1\nG1 X20\nG0 Z5\nG1 X30\n")
    assert p.beam["kind"] == "z" and cuts(p) == [(10, False), (20, True), (30, False)]
    p = parse_gcode("G21 F100\nG0 X5\nG1 X10\n")
    assert p.beam["kind"] == "feed" and cuts(p) == [(5, False), (10, True)]
    # an explicit rule is reported as the option
    p = parse_gcode("G21 F100\nM3 S10\nG1 X10\n", beam=parse_beam_rule("feed"))
    assert p.beam["reason"] == "option"


def test_beam_tool_a_t_word_switches_the_jet():
    # a T word selects the tool at once (LinuxCNC: T prepares, Fanuc-type plasma/waterjet
    # controls select the head with T): under tool:1 the jet is on while T1 is selected
    text = "G21 F100\nT1\nG1 X10\nT0\nG1 X20\nT1 M6\nG1 X30\nT2\nG1 X40\nM2\n"
    p = parse_gcode(text, beam=parse_beam_rule("tool:1"))
    assert p.beam["kind"] == "tool" and p.beam["text"] == "tool: T1 on, another T off"
    assert cuts(p) == [(10, True), (20, False), (30, True), (40, False)]
    # the T words are still listed as words that do not move XY
    assert dict((k, n) for k, n, _ in p.ignored)["T"] == 4


def test_nothing_cut_is_warned():
    p = parse_gcode("G21 F100\nM62 P0\nG1 X10\n", beam=parse_beam_rule("output:5"))
    assert "nothing-cut" in codes(p)


# ============================================================================== CLI

FANUC = "%\nO2001 (PLATE)\nG21 G90\nT1\nM3 S100\nM98 P21234\nM5\nM30\nO1234\nG91 G1 X10 F1000\n" \
        "G90\nM99\n%\n"


def run(*args):
    return CliRunner().invoke(cli, list(args))


def test_cli_program_info_fanuc_dialect_and_ignored_lines(tmp_path):
    f = tmp_path / "plate.nc"
    f.write_text(FANUC)
    result = run("program", "info", str(f))
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "plate.nc: 2 moves (0 rapid, 2 line, 0 arc), 0 dwells, O2001, written in mm" in out
    assert "  dialect fanuc (auto: program number O2001 at line 2); beam spindle: M3/M4 " \
           "with S > 0 on, M5 or S0 off (auto: M3 at line 5)" in out
    assert "  ignored: T x1 (line 4)" in out
    doc = json.loads(run("program", "info", str(f), "--json").stdout)
    assert doc["program"]["feed_length_mm"] == pytest.approx(20.0, abs=1e-12)
    assert doc["program"]["dialect"] == "fanuc"


def test_cli_dialect_option_changes_the_dwell(tmp_path):
    f = tmp_path / "d.nc"
    f.write_text("G21 G90 M3 S100\nG1 X10 F1000\nG4 P500\nM5\n")
    doc = json.loads(run("program", "info", str(f), "--json").stdout)
    assert doc["time"]["dwell_s"] == 500.0  # LinuxCNC: P in s
    doc = json.loads(run("program", "info", str(f), "--json", "--dialect", "fanuc").stdout)
    assert doc["time"]["dwell_s"] == 0.5 and doc["program"]["dialect_reason"] == "option"
    doc = json.loads(run("program", "info", str(f), "--json", "--dwell-p-units", "ms").stdout)
    assert doc["time"]["dwell_s"] == 0.5


def test_cli_param_and_beam_options(tmp_path):
    f = tmp_path / "p.ngc"
    f.write_text("G21 G90\nF#<_hal[plasmac.cut-feed-rate]>\nM62 P3\nG1 X10\nM63 P3\n"
                 "G1 X20\n")
    result = run("program", "info", str(f))
    assert result.exit_code == 3
    assert "--param '_hal[plasmac.cut-feed-rate]=VALUE'" in result.stderr
    result = run("program", "info", str(f), "--json",
                 "--param", "_hal[plasmac.cut-feed-rate]=1000")
    assert result.exit_code == 0, result.output
    p = json.loads(result.stdout)["program"]
    assert p["beam_on_length_mm"] == pytest.approx(10.0, abs=1e-12)
    result = run("program", "info", str(f), "--json", "--beam", "feed",
                 "--param", "_hal[plasmac.cut-feed-rate]=1000")
    assert json.loads(result.stdout)["program"]["beam_on_length_mm"] == \
        pytest.approx(20.0, abs=1e-12)
    result = run("program", "info", str(f), "--beam", "bogus")
    assert result.exit_code == 2 and "expected one of auto" in result.stderr


def test_cli_simulate_program_that_cuts_nothing_exits_1(tmp_path):
    f = tmp_path / "dry.nc"
    f.write_text("G21 G90\nM62 P0\nG1 X10 F1000\nG1 Y10\nM63 P0\n")
    result = run("simulate", "program", str(f), "--ideal", "--beam", "output:4")
    assert result.exit_code == 1, result.output
    assert "NOTHING CUT" in result.stdout
    assert "output: M62/M64 P4 on" in result.stdout
