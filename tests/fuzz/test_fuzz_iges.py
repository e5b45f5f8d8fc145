"""Fuzz the IGES reader (issue #18 and #15 item 10): generated files and damaged copies.

Strategies build IGES files entity by entity -- points (116) whose numbers are written in
every way the format allows and in ways it does not (``D`` exponents, blanks, Hollerith
text, NaN, a space inside a number, a trailing comment), lines (110), copious data (106),
transformation matrices (124, also pointing at the wrong entity), B-spline curves (126)
and unknown entities, with the usual or unusual delimiters -- then damage them: flipped
bytes, truncations, a wrong section letter, a sequence number or directory field off by
one, lines swapped or lost.

Every input must be read or refused with metro's ``InputError`` (exit 3) on one line
naming the file: never another exception, never a hang (an interval timer stops a read
that takes longer than :data:`TIMEOUT_S`). And the points read at once
(:mod:`metro.io.iges_points`) must give exactly what the entity-by-entity path gives:
the same points, entities and problems, or the same error.
"""

from __future__ import annotations

import signal
from contextlib import contextmanager

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.io import iges as iges_module
from metro.io.iges import read_iges
from tests.fuzz.strategies import damaged
from tests.metro.io.test_iges import _global, _iges

FUZZ = settings(max_examples=40, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])
#: A read of these small files that takes longer than this is a hang.
TIMEOUT_S = 20.0
DELIMITERS = [(",", ";"), ("/", "#"), ("|", "$"), (",", ",")]
ODD_NUMBERS = ["", " ", "1.5D-3", "1.5d3", "nan", "inf", "1e400", "1. 5", "0x10", "1_0",
               "3HABC", "1H,", "+", ".", "1e", "--1", "1.2.3", "9" * 40, "1E+05", " 7.",
               "-0.", "1e-400", "12345678901234567890"]


@st.composite
def number(draw: st.DrawFn) -> str:
    """A coordinate as some writer might print it, now and then one no reader should take."""
    if draw(st.integers(0, 24)) == 0:
        return draw(st.sampled_from(ODD_NUMBERS))
    value = draw(st.floats(-1e4, 1e4, allow_nan=False))
    style = draw(st.sampled_from(["repr", "fixed", "exp", "int", "pad"]))
    if style == "repr":
        return repr(value)
    if style == "fixed":
        return f"{value:.{draw(st.integers(0, 8))}f}"
    if style == "exp":
        return f"{value:.{draw(st.integers(0, 12))}{draw(st.sampled_from('eE'))}}"
    if style == "int":
        return str(int(value))
    return " " * draw(st.integers(1, 3)) + f"{value:.3f}"


@st.composite
def point_params(draw: st.DrawFn, pd: str, rd: str) -> str:
    """The parameters of an entity 116 after its type (the reader adds the delimiters)."""
    fields = [draw(number()) for _ in range(draw(st.sampled_from([3, 3, 3, 4, 2])))]
    text = pd.join(fields)
    tail = draw(st.sampled_from(["", "", "", f"{rd}  comment 5", f"{pd}0", f"{pd}3HA{pd}B"]))
    return text + tail


@st.composite
def entity(draw: st.DrawFn, pd: str, rd: str, n: int) -> tuple[int, int, str, int]:
    """(type, form, parameters after the type, transformation pointer) of an entry among
    ``n``: mostly points, sometimes another entity."""
    kind = draw(st.sampled_from(["116"] * 6 + ["110", "106", "124", "126", "999", "116x"]))
    xform = 0
    if kind in ("116x", "110") and draw(st.booleans()):
        xform = 2 * draw(st.integers(0, max(n - 1, 0))) + 1     # often not a 124: refused
    nums = [draw(number()) for _ in range(6)]
    if kind in ("116", "116x"):
        return 116, 0, draw(point_params(pd, rd)), xform
    if kind == "110":
        return 110, 0, pd.join(nums), xform
    if kind == "106":
        form = draw(st.sampled_from([1, 2, 11, 12, 20, 63]))
        count = draw(st.integers(0, 3))
        ip = 1 if form in (1, 11, 20, 63) else 2
        values = [draw(number()) for _ in range(2 * count + 1 if ip == 1 else 3 * count)]
        return 106, form, pd.join([str(ip), str(count), *values]), 0
    if kind == "124":
        rot = ["1.", "0.", "0.", nums[0], "0.", "1.", "0.", nums[1], "0.", "0.", "1.", "0."]
        return 124, 0, pd.join(rot), 0
    if kind == "126":
        knots = ["0.", "0.", "1.", "1."]
        return 126, 0, pd.join(["1", "1", "0", "0", "1", "0", *knots, "1.", "1.", *nums,
                                "0.", "1."]), 0
    return 999, 0, pd.join(nums[:2]), 0


@st.composite
def iges_file(draw: st.DrawFn) -> bytes:
    """A generated IGES file: up to a few hundred entities, mostly plain points (so that
    the reader's points-at-once path runs on many of them)."""
    pd, rd = draw(st.sampled_from(DELIMITERS))
    n_plain = draw(st.sampled_from([0, 5, 70, 150]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    plain = [(116, 0, pd.join(repr(float(v)) for v in rng.normal(size=3) * 30), 0)
             for _ in range(n_plain)]
    odd = draw(st.lists(entity(pd, rd, n_plain + 6), max_size=6))
    for e in odd:
        plain.insert(draw(st.integers(0, len(plain))), e)
    return _iges(plain, gtext=_global(pd, rd), pd=pd, rd=rd).encode("latin-1")


@st.composite
def iges_damage(draw: st.DrawFn, data: bytes) -> bytes:
    """One IGES-specific damage: a section letter, a sequence number, a directory field,
    two lines swapped or one lost."""
    lines = data.split(b"\n")[:-1]
    i = draw(st.integers(0, len(lines) - 1))
    kind = draw(st.sampled_from(["letter", "sequence", "field", "swap", "drop"]))
    line = bytearray(lines[i].ljust(80))
    if kind == "letter":
        line[72] = ord(draw(st.sampled_from("SGDPTCX ")))
    elif kind == "sequence":
        line[73:80] = f"{draw(st.integers(0, 9999999)):>7}".encode()
    elif kind == "field":
        col = 8 * draw(st.integers(0, 8))
        line[col:col + 8] = draw(st.sampled_from([b"       0", b"      -1", b"     116",
                                                  b"  999999", b"      1x", b"- -     "]))
    elif kind == "swap" and i + 1 < len(lines):
        lines[i], lines[i + 1] = lines[i + 1], lines[i]
        return b"\n".join(lines) + b"\n"
    elif kind == "drop":
        del lines[i]
        return b"\n".join(lines) + b"\n"
    lines[i] = bytes(line)
    return b"\n".join(lines) + b"\n"


@st.composite
def any_iges(draw: st.DrawFn) -> bytes:
    """A generated file, as written (half of them) or damaged once or twice."""
    data = draw(iges_file())
    for _ in range(draw(st.sampled_from([0, 0, 1, 2]))):
        data = draw(st.one_of(iges_damage(data), damaged(data)))
    return data


class _Hang(Exception):
    pass


@contextmanager
def _time_limit(seconds: float):
    def stop(signum, frame):
        raise _Hang(f"read took longer than {seconds} s")

    previous = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _outcome(path):
    """What reading ``path`` gives: the error's text, or the cloud's content."""
    try:
        with _time_limit(TIMEOUT_S):
            cloud = read_iges(path)
    except InputError as exc:
        return ("error", str(exc))
    return ("read", cloud.points_3d.tobytes(), cloud.points.tobytes(),
            cloud.curve_ids.tolist(), cloud.entities, cloud.skipped, cloud.units,
            cloud.units_source)


def _check(path):
    """Read or refused on one line naming the file; the outcome."""
    out = _outcome(path)
    if out[0] == "error":
        message = out[1]
        assert path.name in message, message
        assert "\n" not in message.strip(), message
    return out


def _no_batch(*args):
    return np.zeros(0, dtype=np.int64), np.zeros((0, 3))


@FUZZ
@given(data=any_iges())
def test_generated_and_damaged_files_read_or_refused_on_one_line(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("iges") / "fuzz.igs"
    path.write_bytes(data)
    _check(path)


@settings(FUZZ, max_examples=60)
@given(data=any_iges())
def test_points_read_at_once_equal_the_entity_by_entity_path(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("iges") / "fuzz.igs"
    path.write_bytes(data)
    fast = _check(path)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(iges_module, "_batch_points", _no_batch)
        careful = _outcome(path)
    assert fast == careful


@settings(FUZZ, max_examples=30)
@given(tokens=st.lists(st.tuples(number(), number(), number()), min_size=64, max_size=90))
def test_odd_numbers_among_many_points_give_the_same_points_or_error(tmp_path_factory,
                                                                      tokens):
    # every row a candidate of the fast path: each token is taken by it or left to the
    # careful path, and the two must agree on every one of them
    path = tmp_path_factory.mktemp("iges") / "numbers.igs"
    path.write_text(_iges([(116, 0, ",".join(t), 0) for t in tokens]))
    fast = _check(path)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(iges_module, "_batch_points", _no_batch)
        careful = _outcome(path)
    assert fast == careful
