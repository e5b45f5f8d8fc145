"""Hypothesis strategies that damage valid samples the way a disk, a transfer or a careless
edit does: byte flips, truncations, huge numbers, NaN/inf text, Unicode line separators, BOMs.
"""

from __future__ import annotations

import re
from pathlib import Path

from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "data" / "samples"
GCODE_PROGRAMS = ROOT / "tests" / "data" / "gcode" / "programs"

HUGE = ["1e308", "-1e308", "1e309", "9" * 400, "1e-308", "1e-321", "1e999999", "-0"]
NON_FINITE = ["nan", "NaN", "inf", "-inf", "Infinity"]
SEPARATORS = ["\u2028", "\u2029", "\x85", "\x0c", "\x0b", "\x1c", "\r", "\x00"]
BOMS = [b"\xef\xbb\xbf", b"\xff\xfe", b"\xfe\xff"]
_NUMBER = re.compile(rb"[+-]?\d+(?:\.\d*)?(?:[eE][+-]?\d+)?")


def _flip(data: bytes, pos: int, bit: int) -> bytes:
    if not data:
        return data
    i = pos % len(data)
    return data[:i] + bytes([data[i] ^ (1 << bit)]) + data[i + 1:]


def _insert(data: bytes, pos: int, text: str) -> bytes:
    i = pos % (len(data) + 1)
    return data[:i] + text.encode("utf-8") + data[i:]


def _replace_number(data: bytes, pos: int, text: str) -> bytes:
    numbers = list(_NUMBER.finditer(data))
    if not numbers:
        return _insert(data, pos, text)
    m = numbers[pos % len(numbers)]
    return data[:m.start()] + text.encode("utf-8") + data[m.end():]


@st.composite
def mutation(draw: st.DrawFn, data: bytes) -> bytes:
    """One to three damages of ``data``."""
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["flip", "truncate", "huge", "non-finite", "separator",
                                     "bom", "duplicate-line"]))
        pos = draw(st.integers(0, 2**31))
        if kind == "flip":
            data = _flip(data, pos, draw(st.integers(0, 7)))
        elif kind == "truncate":
            data = data[:pos % (len(data) + 1)]
        elif kind == "huge":
            data = _replace_number(data, pos, draw(st.sampled_from(HUGE)))
        elif kind == "non-finite":
            data = _replace_number(data, pos, draw(st.sampled_from(NON_FINITE)))
        elif kind == "separator":
            data = _insert(data, pos, draw(st.sampled_from(SEPARATORS)))
        elif kind == "bom":
            data = draw(st.sampled_from(BOMS)) + data
        else:
            lines = data.split(b"\n")
            i = pos % len(lines)
            data = b"\n".join(lines[:i + 1] + lines[i:])
    return data


def damaged(sample: bytes) -> st.SearchStrategy[bytes]:
    """Damaged copies of ``sample``."""
    return mutation(sample)
