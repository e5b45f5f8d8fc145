"""The fast path of plain motion blocks (feeddrive.cnc.plain) equals the general path.

The reference is the general path of the modal machine itself (every block through
``Modal.block``'s full dispatch, which the rs274 corpus tests check against LinuxCNC): a
program must read to the same moves, dwells, warnings (codes, counts, first lines), ignored
words and errors (the same message) with the fast path on and off.
"""

import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import feeddrive.cnc.interpreter as interpreter
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.tokens import PLAIN_LETTERS, tokenize_line
from feeddrive.errors import InputError

CORPUS = Path(__file__).resolve().parents[2] / "data" / "gcode" / "programs"
SETTINGS = settings(max_examples=150, deadline=None)


def outcome(text: str, **options):
    """What reading ``text`` gives: the records with every element's source line, or the
    error message."""
    try:
        p = parse_gcode(text, **options)
    except InputError as exc:
        return ("error", str(exc))
    lines = [getattr(getattr(i, "segment", None), "source_line", None) for i in p.items]
    return ("program", p.items, lines, p.problems, p.ignored, p.units, p.end, p.beam)


def both(text: str, **options):
    fast = outcome(text, **options)
    with pytest.MonkeyPatch.context() as m:
        m.setattr(interpreter, "run_plain", lambda modal, b: False)
        general = outcome(text, **options)
    return fast, general


# ---------------------------------------------------------------- which blocks are plain

@pytest.mark.parametrize("line", ["G1 X40.538 Y97.8251", "G3 X38.6741 Y100.845 I-0.4953 J0.0682",
                                  "N10 G0 X1 Y2 Z3", "F800.0", "x1 y2", "G02 X1 Y1 R5",
                                  "G1 F300.0 Z-1.0", "N5", "G01.0 X1", "N7 F100 X1 G1",
                                  "G3 I-1 X2 J0"])
def test_plain_blocks(line):
    b = tokenize_line(line)
    assert b.plain is not None
    given = {k: v for k, v in zip(PLAIN_LETTERS, b.plain, strict=True) if v is not None}
    assert {w.letter: w.value for w in b.words} == given
    # the words, made later from the code, are those of the general tokenizer
    general = tokenize_line(line + " (comment)")
    assert [(w.letter, w.value, w.pos) for w in b.words] == [
        (w.letter, w.value, w.pos) for w in general.words]


@given(st.lists(st.tuples(st.sampled_from("NGXYZIJRFM"),
                          st.text(alphabet="0123456789.+-", min_size=0, max_size=6)),
                min_size=1, max_size=6))
@settings(max_examples=400, deadline=None)
def test_a_plain_block_reads_as_the_general_tokenizer_reads_it(words):
    # the fast match takes numbers loosely and lets float() judge them: a line it takes
    # must give the words, values and positions the general tokenizer gives (a comment
    # sends a line there), and a line it leaves must not read differently
    line = " ".join(k + v for k, v in words)
    try:
        general = tokenize_line(line + " (c)")
    except InputError as exc:
        with pytest.raises(InputError) as fast_exc:
            tokenize_line(line)
        # the same message; the column may differ only where it points at the line's end
        assert str(fast_exc.value).split(": ", 1)[1] == str(exc).split(": ", 1)[1]
        return
    fast = tokenize_line(line)

    def seen(block):  # an expression (N+5 is one) by its value: nodes compare by identity
        return [(w.letter, w.value if type(w.value) is float else
                 w.value.evaluate(lambda key: 0.0), w.pos) for w in block.words]

    assert seen(fast) == seen(general)


@pytest.mark.parametrize("line", ["G1 X1 X2", "G1 G0 X1", "G4 P1", "G90 X1", "M3 S100",
                                  "G1 X1 (cut)", "G1 X[1+2]", "G1 K1 X1", "G1 N10 X1",
                                  "G1 X1 ; c", "/G1 X1", "G1 X1 P2", "G1.5 X1", "T1 M6",
                                  "G1 X1 A2", "#1=2", "G01.0 X1 H0"])
def test_blocks_that_are_not_plain(line):
    assert tokenize_line(line).plain is None


# ---------------------------------------------------------------- both paths agree

def _fmt(v: float) -> str:
    return f"{v:.4f}".rstrip("0").rstrip(".") or "0"


#: coordinates as CAM posts write them, and a few zeros
_NUM = st.one_of(st.floats(-500, 500, allow_nan=False).map(lambda v: round(v, 4)),
                 st.sampled_from([0.0, 1e-4, 5e-4, -0.0])).map(_fmt)

#: blocks around the plain ones that a controller runs: modes the fast path must follow
_MODES = st.sampled_from([
    "G21", "G20", "G90", "G91", "G17", "G94", "M3 S1000", "M4 S0", "M5", "S0", "S500",
    "F1500", "G54", "G55", "G92 X3 Y-2 Z1", "G92.1", "G10 L2 P2 X5 Y5 Z-2", "G61", "G64 P0.05",
    "G64", "G0", "G1", "T1 M6", "M62 P0", "M63 P0", "G4 P0.5", "N7 G1 X3 Y4 F100",
    "G1 Z-1", "G0 Z5", "G90.1\nG0 X0 Y0\nG2 X10 Y0 I5 J0\nG91.1", "G9 G1 X1",
])
#: blocks that end a program with an error, or make the next plain ones fail
_SPOILERS = st.sampled_from([
    "G18", "G93", "G41 D1", "G42.1 D0.5", "F0.0001", "F-1", "F0", "G80", "G0 X1 X2",
    "G2", "G3", "G1 R5 X1", "G1 X2000000", "I1", "G1 N10 X1", "G0 Y-1500000",
    "G5 X1 Y1 I1 J0 P0 Q-1", "G5.1 X3 Y3 I1 J0",
])
_START = "G21 G91 G17 G94\nM3 S1000\nG1 F1000\n"


@st.composite
def _move(draw):
    """Plain G0/G1 blocks, as CAM posts write them: the first with its G word."""
    g = draw(st.sampled_from(["G1 ", "G0 ", "G01 ", "g1", "N100 G1 "]))
    axes = draw(st.lists(st.sampled_from("XYZ"), min_size=1, max_size=3, unique=True))
    words = [f"{k}{draw(_NUM)}" for k in axes]
    if draw(st.integers(0, 5)) == 0:
        words.append(f"F{draw(st.sampled_from(['100', '2400.5']))}")
    more = draw(st.lists(st.lists(st.sampled_from("XYZ"), min_size=1, max_size=3, unique=True),
                         max_size=3))
    return "\n".join([g + " ".join(words)] + [" ".join(f"{k}{draw(_NUM)}" for k in axes)
                                              for axes in more])


@st.composite
def _any_plain(draw):
    """Any letters of a plain block, in any order, once or twice (the general path's
    errors among them)."""
    letters = draw(st.lists(st.sampled_from("GXYZIJRF"), min_size=1, max_size=6))
    words = []
    for k in letters:
        v = draw(st.sampled_from(["0", "1", "2", "3", "00", "01.0"])) if k == "G" \
            else draw(_NUM)
        words.append(f"{k}{v}")
    if draw(st.booleans()):
        words.insert(0, f"N{draw(st.integers(0, 99999))}")
    return " ".join(words)


@st.composite
def _arc_on_circle(draw):
    """Incremental arcs (G91, G91.1) whose ends are on their circles to the 4 decimals of
    CAM output: valid, so both paths build arcs (and, mostly, closing chords); the first
    with its G word, the others in its mode."""
    arcs = []
    for k in range(draw(st.integers(1, 3))):
        i = draw(st.floats(0.5, 50)) * draw(st.sampled_from([1, -1]))
        j = draw(st.floats(-50, 50, allow_nan=False))
        a = draw(st.floats(-math.pi, math.pi))
        r = math.hypot(i, j)
        x, y = i + r * math.cos(a), j + r * math.sin(a)
        g = draw(st.sampled_from(["G2 ", "G3 ", "G02 "])) if k == 0 else ""
        f = draw(st.sampled_from(["", "", " F1200"]))
        arcs.append(f"{g}X{x:.4f} Y{y:.4f} I{i:.4f} J{j:.4f}{f}")
    return "G91\n" + "\n".join(arcs)


_VALID = st.one_of(_move(), _move(), _move(), _arc_on_circle(), _arc_on_circle(), _MODES)


def _program(lines: list[str]) -> str:
    return _START + "\n".join(lines) + "\nM2\n"


@given(st.lists(_VALID, min_size=5, max_size=50),
       st.sampled_from(["linuxcnc", "grbl", "fanuc", "auto"]))
@SETTINGS
def test_programs_read_alike_on_both_paths(lines, dialect):
    fast, general = both(_program(lines), dialect=dialect)
    assert fast == general


@given(st.lists(_VALID, min_size=5, max_size=30))
@SETTINGS
def test_with_travel_limits_and_a_start_point(lines):
    fast, general = both(_program(lines), travel_mm=(300.0, 200.0), start_mm=(10.0, 5.0))
    assert fast == general


@given(st.lists(_VALID, max_size=5), st.one_of(_SPOILERS, _any_plain()),
       st.lists(st.one_of(_VALID, _any_plain()), max_size=5))
@SETTINGS
def test_errors_and_hand_overs_alike_on_both_paths(before, odd, after):
    fast, general = both(_program(before + [odd] + after))
    assert fast == general


@pytest.mark.parametrize("text", [
    # offsets on every axis in absolute mode, then inch units, then incremental
    "G21 G90 F1000 M3 S1\nG92 X3 Y-2 Z1\nG1 X1 Y1 Z5\nG20\nZ-0.5 X0.5\nG91\nY1 Z1\nM2",
    "G21 G90 F1000 M3 S1\nG10 L2 P2 X5 Y5 Z-2\nG55\nG1 Z1\nX1\nG0 Y3 Z0\nM2",
    # arcs with an offset in force and absolute centres (G90.1: the general path)
    "G21 G90 F1000 M3 S1\nG92 X-10 Y0\nG2 X10 Y0 I10 J0\nG90.1\nG3 X-10 Y0 I0 J0\nM2",
    # zero-length moves, F-only blocks, N numbers, a feed given in inch/min
    "G21 G90 F1000 M3 S1\nG1 X0 Y0\nN10 X1\nN11 F500\nX1 Y0\nG20 F10\nG1 X1\nM2",
])
def test_hand_written_programs_read_alike_on_both_paths(text):
    fast, general = both(text)
    assert fast[0] == "program" and fast == general


@pytest.mark.parametrize("name", sorted(p.name for p in CORPUS.iterdir()))
def test_the_corpus_reads_alike_on_both_paths(name):
    text = (CORPUS / name).read_text(errors="replace")
    fast, general = both(text, dialect="auto")
    assert fast == general


def test_the_fast_path_takes_the_common_blocks():
    """Not a speed test: that the fast path is taken at all (else the equality above would
    hold trivially). Counted on a CamBam program of the corpus."""
    calls = {"plain": 0, "taken": 0}
    real = interpreter.run_plain

    def counting(modal, b):
        calls["plain"] += 1
        taken = real(modal, b)
        calls["taken"] += taken
        return taken

    text = (CORPUS / "cambam_gates_combined.nc").read_text()
    with pytest.MonkeyPatch.context() as m:
        m.setattr(interpreter, "run_plain", counting)
        parse_gcode(text)
    n_lines = text.count("\n")
    assert calls["taken"] > 0.9 * n_lines
    assert calls["taken"] > 0.99 * calls["plain"]
