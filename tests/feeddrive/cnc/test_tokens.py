"""Tests of the G-code tokenizer (feeddrive.cnc.tokens): words, numbers, comments, errors."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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
    assert w.value == float(number)
    assert w.column == 1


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
    assert [(w.letter, w.value) for w in a] == [(w.letter, w.value) for w in b]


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
    assert [(w.letter, w.value) for w in b.words] == [(c, float(n)) for c, n in words]
    assert b.comments == (comment.strip(), f"tail {comment}".strip())


def test_columns_point_at_letters():
    b = tokenize_line("N10  G01 X-.5 (c) Y1.")
    assert [(w.code, w.column) for w in b.words] == [
        ("N10", 1), ("G1", 6), ("X-0.5", 10), ("Y1", 19)]


def test_code_names_keep_decimal_codes_apart():
    codes = [w.code for w in tokenize_line("G90.1 G91.1 G00 G01 M03 G61.1 G1.0").words]
    assert codes == ["G90.1", "G91.1", "G0", "G1", "M3", "G61.1", "G1"]


def test_percent_and_block_delete_and_empty():
    assert tokenize_line("%").percent
    assert tokenize_line(" % (tape) ").percent
    assert tokenize_line("/G1 X1").block_delete
    assert tokenize_line("   ").words == ()
    assert tokenize_line("(only a comment)").comments == ("only a comment",)


@pytest.mark.parametrize(("text", "column", "fragment"), [
    ("G1 X#1", 5, "parameters (#...) are not supported"),
    ("#1=5", 1, "parameters (#...) are not supported"),
    ("G1 X[1+2]", 5, "expressions ([...]) are not supported"),
    ("o100 sub", 1, "o-word subroutines and loops (O100 sub)"),
    ("O200 while [#1 lt 3]", 1, "o-word subroutines and loops (O200 while)"),
    ("o<part> call", 1, "o-word subroutines and loops"),
    ("G1 X", 4, "letter X without a number"),
    ("G1 X1 (open", 7, "comment '(' is not closed"),
    ("G1 (a (b) c)", 7, "nested '('"),
    ("G1 X1 )", 7, "')' without an opening '('"),
    ("G1 X1 $", 7, "unexpected character '$'"),
    ("1.5", 1, "number without a letter"),
    ("% G1", 3, "text after '%'"),
])
def test_refused_constructs_name_line_and_column(text, column, fragment):
    with pytest.raises(InputError) as exc:
        tokenize_line(text, line=12, source="part.nc")
    msg = str(exc.value)
    assert msg.startswith(f"part.nc line 12 column {column}: ")
    assert fragment in msg


def test_fanuc_program_number_is_a_word():
    assert [w.code for w in tokenize_line("O1234 (PART)").words] == ["O1234"]
