"""Tests of the G-code tokenizer (feeddrive.cnc.tokens) and expressions (feeddrive.cnc.expr):
words, numbers, comments, statements, errors."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.modal import code_of
from feeddrive.cnc.tokens import tokenize_line
from feeddrive.errors import InputError

SETTINGS = settings(max_examples=150, deadline=None)


def _number_texts():
    """Decimal numbers the way CAM post-processors write them: 1, 1., .5, -.5, +3, 007."""
    sign = st.sampled_from(["", "-", "+"])
    digits = st.text("0123456789", min_size=1, max_size=5)
    frac = st.text("0123456789", min_size=0, max_size=4)
    whole_form = st.tuples(sign, digits, st.sampled_from(["", "."]), frac).map(
        lambda t: t[0] + t[1] + (t[2] + t[3] if t[2] else ""))
    dot_form = st.tuples(sign, st.text("0123456789", min_size=1, max_size=4)).map(
        lambda t: t[0] + "." + t[1])
    return st.one_of(whole_form, dot_form)


@SETTINGS
@given(number=_number_texts(), letter=st.sampled_from("XYZIJRFSPxyzijrfsp"))
def test_number_value_equals_python_float(number, letter):
    # reference: Python's float() of the same digits (exact decimal -> binary rounding)
    b = tokenize_line(f"{letter}{number}")
    assert len(b.words) == 1
    w = b.words[0]
    assert w.letter == letter.upper()
    assert w.constant == float(number)
    assert b.column(w.pos) == 1


@SETTINGS
@given(number=_number_texts(), data=st.data())
def test_spaces_inside_a_word_do_not_change_it(number, data):
    # RS274/NGC 3.3.2: spaces and tabs are ignored anywhere outside comments
    text = "X" + number
    cuts = data.draw(st.lists(st.integers(1, len(text)), max_size=4))
    spaced = text
    for c in sorted(set(cuts), reverse=True):
        spaced = spaced[:c] + data.draw(st.sampled_from([" ", "\t", "  "])) + spaced[c:]
    a = tokenize_line(text).words
    b = tokenize_line(spaced).words
    assert [(w.letter, w.constant) for w in a] == [(w.letter, w.constant) for w in b]


@SETTINGS
@given(words=st.lists(st.tuples(st.sampled_from("GMXYIJFSN"), _number_texts()),
                      min_size=1, max_size=6),
       lower=st.booleans(), comment=st.text(alphabet="abc XYZ 123.-", max_size=10))
def test_block_round_trip_with_case_and_comments(words, lower, comment):
    text = " ".join(f"{c}{n}" for c, n in words)
    if lower:
        text = text.lower()
    text = f"{text} ({comment}) ; tail {comment}\r"
    b = tokenize_line(text, line=7)
    assert b.line == 7
    assert [(w.letter, w.constant) for w in b.words] == [(c, float(n)) for c, n in words]
    assert b.comments == (comment.strip(), f"tail {comment}".strip())


def test_columns_point_at_letters():
    b = tokenize_line("N10  G01 X-.5 (c) Y1.")
    assert [(w.letter, w.constant, b.column(w.pos)) for w in b.words] == [
        ("N", 10, 1), ("G", 1, 6), ("X", -0.5, 10), ("Y", 1, 19)]


def test_code_names_keep_decimal_codes_apart():
    codes = [code_of(w.letter, w.constant)
             for w in tokenize_line("G90.1 G91.1 G00 G01 M03 G61.1 G1.0").words]
    assert codes == ["G90.1", "G91.1", "G0", "G1", "M3", "G61.1", "G1"]


def test_percent_and_block_delete_and_empty():
    assert tokenize_line("%").percent
    assert tokenize_line(" % (tape) ").percent
    assert tokenize_line("/G1 X1").block_delete
    assert tokenize_line("   ").words == ()
    assert tokenize_line("(only a comment)").comments == ("only a comment",)


@pytest.mark.parametrize(("text", "column", "fragment"), [
    ("G1 X#", 5, "a value is missing"),
    ("#1", 2, "a parameter on its own needs '=' and a value"),
    ("G1 X[1+2", 8, "']' is missing"),
    ("G1 X[1#2]", 7, "a binary operator is expected"),
    ("G1 X sin[30", 11, "']' is missing"),
    ("G1 X ATAN[1]", 12, "ATAN needs two arguments: ATAN[y]/[x]"),
    ("G1 X#<abc", 5, "named parameter '#<' is not closed"),
    ("o100 sub X1", 10, "unexpected 'X1' after 'o100 sub'"),
    ("G1 X", 4, "letter X without a value"),
    ("G1 X1 (open", 7, "comment '(' is not closed"),
    ("G1 (a (b) c)", 7, "nested '('"),
    ("G1 X1 )", 7, "')' without an opening '('"),
    ("G1 X1 @", 7, "unexpected character '@'"),
    ("1.5", 1, "number without a letter"),
    ("% G1", 3, "text after '%'"),
    ("IF [#1 GT 2] X1", 14, "IF [..] needs GOTO n or THEN"),
])
def test_refused_constructs_name_line_and_column(text, column, fragment):
    with pytest.raises(InputError) as exc:
        tokenize_line(text, line=12, source="part.nc")
    msg = str(exc.value)
    assert msg.startswith(f"part.nc line 12 column {column}: ")
    assert fragment in msg


def test_fanuc_program_number_and_statements():
    assert tokenize_line("O1234 (PART)").program_number == 1234
    b = tokenize_line("N20 IF [#1 GT 2] GOTO 40")
    assert b.fanuc.kind == "if-goto" and b.fanuc.target.value == 40
    assert tokenize_line("WHILE [#2 LT 3] DO1").fanuc.kind == "while"
    assert tokenize_line("END1").fanuc.kind == "end"
    assert tokenize_line("#3=#1*2+1").assignments[0][0].key == 3


def test_owords_and_controller_lines():
    b = tokenize_line("o<Loop> while [#<n> LT 3]")
    assert (b.oword.label, b.oword.keyword, len(b.oword.args)) == ("<loop>", "while", 1)
    assert tokenize_line("O100 endsub").oword.keyword == "endsub"
    for text in ("$H", "$$", "$32=1", "?", "~", "!", "$I ; build info"):
        assert tokenize_line(text).controller is not None, text
    spindle = tokenize_line("M3 $1 S1")
    assert [w.letter for w in spindle.words] == ["M", "$", "S"]
    marlin = tokenize_line("N12 G1 X10 Y5*46")  # the XOR of its bytes before "*"
    assert [w.constant for w in marlin.words] == [12, 1, 10, 5]
    assert tokenize_line("M117 Cut 3 parts").comments == ("Cut 3 parts",)


def _value(text, params=None):
    params = params or {}
    b = tokenize_line(f"X{text}")
    w = b.words[0]
    return w.constant if w.constant is not None else w.value.evaluate(lambda k: params[k])


def test_functions_and_precedence_follow_the_linuxcnc_manual():
    # LinuxCNC manual, "Binary operators": ** before * / MOD before + - before the
    # comparisons before AND OR XOR; left to right; angles in degrees
    assert _value("[2+3*4]") == 14
    assert _value("[2**3**2]") == 64  # left to right: (2**3)**2
    assert _value("[10-4-3]") == 3
    assert _value("[7 MOD 3]") == 1 and _value("[-7 MOD 3]") == 2
    assert _value("[1 LT 2 AND 3 GT 2]") == 1 and _value("[1 EQ 2 OR 0]") == 0
    assert _value("[1 XOR 1]") == 0
    assert _value("SIN[30]") == pytest.approx(0.5, abs=1e-15)
    assert _value("ATAN[1]/[-1]") == pytest.approx(135.0, abs=1e-12)
    assert _value("[ROUND[2.5] + FIX[-1.5] + FUP[1.2]]") == 3 + -2 + 2
    assert _value("SQRT[16]") == 4 and _value("ABS[-2]") == 2
    assert _value("EXP[LN[3]]") == pytest.approx(3.0, rel=1e-15)
    assert _value("#[#1+1]", {1: 4, 5: 9.5}) == 9.5
    assert _value("##1", {1: 2, 2: 7}) == 7
    assert _value("-#<a>", {"a": 3}) == -3


ints = st.integers(-50, 50)


@SETTINGS
@given(a=ints, b=ints, c=st.integers(1, 9), op1=st.sampled_from(["+", "-", "*"]),
       op2=st.sampled_from(["+", "-", "*", "/"]))
def test_arithmetic_equals_python(a, b, c, op1, op2):
    # reference: Python's own precedence, which agrees with LinuxCNC's for + - * /
    got = _value(f"[#1 {op1} #2 {op2} #3]", {1: a, 2: b, 3: c})
    assert got == pytest.approx(eval(f"{a} {op1} {b} {op2} {c}"), rel=1e-12, abs=1e-12)


@SETTINGS
@given(x=st.floats(-1, 1))
def test_trig_functions_in_degrees(x):
    text = f"{x:.12f}"
    assert _value(f"ACOS[{text}]") == pytest.approx(math.degrees(math.acos(float(text))),
                                                    abs=1e-9)
