"""The IGES fixed (80-column ASCII) file format: lines, sections, fields, global section.

Used by :mod:`metro.io.iges`: the file as an (n, 80) byte array with its section letters
and sequence numbers checked, the parameter text of a directory entry, free-format
parameter fields (Hollerith strings kept whole), IGES reals (``1.5D-3``) and the units
of the global section. Errors name the file, section and sequence number.

References
----------
US PRO/IPO-100, Initial Graphics Exchange Specification 5.3 (1996), section 2.
"""

from __future__ import annotations

import math
import re

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError, UnitsError
from metro.io.cloud import Problem

#: IGES unit flags (global field 14) -> (name, size in mm).
IGES_UNITS: dict[int, tuple[str, float]] = {
    1: ("inch", 25.4), 2: ("mm", 1.0), 4: ("ft", 304.8), 5: ("mile", 1609344.0),
    6: ("m", 1000.0), 7: ("km", 1e6), 8: ("mil", 0.0254), 9: ("um", 1e-3), 10: ("cm", 10.0),
    11: ("uin", 2.54e-5),
}
_UNIT_NAMES = {"INCH": 1, "IN": 1, "MM": 2, "FT": 4, "MI": 5, "M": 6, "KM": 7, "MIL": 8,
               "UM": 9, "MICRON": 9, "CM": 10, "UIN": 11}

_NUMBER = re.compile(r"\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+)?\s*\Z")
_HOLLERITH = re.compile(r"\s*(\d+)[Hh]")
_SECTIONS = "SGDPT"


class _Err:
    """Builds one-line InputErrors naming the file, section and sequence number."""

    def __init__(self, name: str) -> None:
        self.name = name

    def __call__(self, section: str, seq: int | str, message: str) -> InputError:
        return InputError(f"{self.name}: {section} section sequence {seq}: {message}")


def tokenize(text: str, pd: str = ",", rd: str = ";") -> list[str]:
    """Split free-format IGES parameter text into fields (Hollerith strings kept whole).

    Reading stops at the record delimiter ``rd``. Hollerith fields are returned with
    their ``nH`` prefix removed and a leading ``\\x00`` mark so that they cannot be
    mistaken for numbers; empty fields are ``""``.

    Examples
    --------
    >>> tokenize("116,1.5D-3,-.5,1.,0;")
    ['116', '1.5D-3', '-.5', '1.', '0']
    >>> tokenize("3HA,B,,2.;")[0]
    '\\x00A,B'
    """
    if "H" not in text and "h" not in text:
        end = text.find(rd)
        body = text if end < 0 else text[:end]
        return [f.strip() for f in body.split(pd)]
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        m = _HOLLERITH.match(text, i)
        if m:
            count = int(m.group(1))
            start = m.end()
            out.append("\x00" + text[start:start + count])
            i = start + count
            while i < n and text[i] == " ":
                i += 1
            if i >= n:
                break
            ch = text[i]
            i += 1
            if ch == rd:
                return out
            continue
        j = i
        while j < n and text[j] != pd and text[j] != rd:
            j += 1
        out.append(text[i:j].strip())
        if j >= n or text[j] == rd:
            return out
        i = j + 1
    return out


def to_float(field: str) -> float:
    """IGES real: ``1.5D-3`` -> 0.0015; blank -> 0.0 (the IGES default). ValueError otherwise."""
    if field == "":
        return 0.0
    try:
        value = float(field)
    except ValueError:
        if not _NUMBER.match(field):
            raise ValueError(f"not a number: {field!r}") from None
        return float(field.replace("D", "E").replace("d", "e"))
    if "_" in field or value != value or value in (math.inf, -math.inf):
        raise ValueError(f"not a number: {field!r}")
    return value


def _int(field: str) -> int:
    if field == "":
        return 0
    value = to_float(field)
    if not float(value).is_integer():
        raise ValueError(f"not an integer: {field!r}")
    return int(value)


def _global_delimiters(g: str, err: _Err) -> tuple[str, str, int]:
    """Parameter and record delimiters from the start of the global section; next index."""
    pos = 0
    pd = ","
    if g.startswith("1H"):
        pd = g[2]
        pos = 3
        if pos < len(g) and g[pos] not in (pd, ";"):
            raise err("G", 1, f"expected a delimiter after 1H{pd}, got {g[pos]!r}")
    elif g[:1] not in (",", ""):
        raise err("G", 1, f"first global field must be 1Hc or empty, got {g[:10]!r}")
    if g[pos:pos + 1] == ";":
        return pd, ";", pos
    pos += 1  # skip the delimiter after field 1
    rd = ";"
    if g[pos:pos + 2] == "1H":
        rd = g[pos + 2]
        pos += 3
    if g[pos:pos + 1] not in (pd, rd):
        raise err("G", 1, f"expected a delimiter after the record delimiter field, "
                          f"got {g[pos:pos + 1]!r}")
    return pd, rd, pos


_LETTER_INDEX = np.full(256, -1, dtype=np.int8)
for _k, _c in enumerate(_SECTIONS):
    _LETTER_INDEX[ord(_c)] = _k


def _weights(**weight: int) -> bytes:
    """A bytes.translate table giving each character class its weight: ``digit``,
    ``blank``, ``minus``, ``other`` (a row's eight weights are then summed at once)."""
    def w(c: int) -> int:
        kind = "digit" if c in _DIGITS else "blank" if c == 32 else "minus" if c == 45 \
            else "other"
        return weight.get(kind, 0)
    return bytes(w(c) for c in range(256))


_DIGITS = b"0123456789"
_AS_DIGIT = bytes(c if c in _DIGITS else 48 for c in range(256))   # anything else: "0"
# sums of eight weights < 256: "other" weighs more than eight of the rest together
_FIELD_CLASSES = _weights(minus=1, other=16)   # D field: minus signs + 16 x others
_NUMBER_CLASSES = _weights(digit=1, minus=16, other=16)   # digits + 16 x non-blanks
_ZEROS = np.uint64(0x3030303030303030)
_ONES = np.uint64(0x0101010101010101)


def _words(block: NDArray[np.uint8]) -> bytes:
    """The rows of an (n, 8) byte block as n * 8 bytes (one 8-byte load per row)."""
    if block.shape[1] != 8:
        raise ValueError(f"expected 8 columns, got {block.shape[1]}")
    try:
        words = block.view(">u8")[:, 0]
    except ValueError:
        words = np.ascontiguousarray(block).view(">u8")[:, 0]
    return words.tobytes()


def _mask(skip: int) -> np.uint64:
    return np.uint64((1 << (64 - 8 * skip)) - 1)       # the columns after the first skip


def _digits(raw: bytes, skip: int) -> NDArray[np.int64]:
    """Eight columns per row read as one decimal number, eight bytes as one 64-bit word
    (every character but a digit, and the first ``skip`` columns, count as "0")."""
    w = np.frombuffer(raw.translate(_AS_DIGIT), dtype=">u8").astype(np.uint64)
    x = (w & _mask(skip)) | (_ZEROS & ~_mask(skip))
    x -= _ZEROS                                              # each byte 0-9
    x = ((x >> np.uint64(8)) & np.uint64(0x00FF00FF00FF00FF)) * np.uint64(10) \
        + (x & np.uint64(0x00FF00FF00FF00FF))                # pairs of digits: 0-99
    x = ((x >> np.uint64(16)) & np.uint64(0x0000FFFF0000FFFF)) * np.uint64(100) \
        + (x & np.uint64(0x0000FFFF0000FFFF))                # four digits: 0-9999
    x = (x >> np.uint64(32)) * np.uint64(10000) + (x & np.uint64(0xFFFFFFFF))
    return x.astype(np.int64)


def _sum(raw: bytes, table: bytes, skip: int) -> NDArray[np.int64]:
    """Per row of eight bytes: the sum of the table's weights of its columns after ``skip``."""
    w = np.frombuffer(raw.translate(table), dtype=">u8").astype(np.uint64) & _mask(skip)
    return ((w * _ONES) >> np.uint64(56)).astype(np.int64)    # the sum of the eight bytes


def _parse_ints(cols: NDArray[np.uint8], *, skip: int = 0
                ) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Right-justified integers in 8 fixed columns (rows of bytes); which rows are valid.

    Blanks count as zeros (a number not right-justified reads wrong, which the sequence
    checks then report); a row of blanks or with another character is invalid. The first
    ``skip`` columns are not part of the number.
    """
    raw = _words(cols)
    classes = _sum(raw, _NUMBER_CLASSES, skip)
    return _digits(raw, skip), (classes >= 1) & (classes < 16)


def _field_ints(block: NDArray[np.uint8]) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Signed integers in 8-column D-section fields (blank = 0); and which are valid.

    A minus sign anywhere makes the number negative; more than one makes it invalid.
    """
    raw = _words(block)
    values = _digits(raw, 0)
    classes = _sum(raw, _FIELD_CLASSES, 0)       # the minus signs when below 16
    return np.where(classes > 0, -values, values), classes <= 1


class _PSection:
    """The P section as an (n, 80) byte array: parameter text and back pointers by slices."""

    def __init__(self, rows: NDArray[np.uint8]) -> None:
        self.rows = rows

    def __len__(self) -> int:
        return int(self.rows.shape[0])

    def text(self, a: int, b: int) -> str:
        return self.rows[a:b, :64].tobytes().decode("latin-1")

    def release(self) -> None:
        """Drop the rows (and with them the file's bytes they view)."""
        self.rows = np.zeros((0, 80), dtype=np.uint8)

    def back_pointers(self, a: int, b: int) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
        return _parse_ints(self.rows[a:b, 64:72])


def _line_array(data: bytes, err: _Err) -> NDArray[np.uint8]:
    """The file's lines as an (n, 80) uint8 array (fast path for uniform 80-column lines)."""
    head = data[:400]
    width = 82 if b"\r\n" in head else 81
    if len(data) % width == 0 and len(data):
        arr = np.frombuffer(data, dtype=np.uint8).reshape(-1, width)
        if np.all(arr[:, -1] == 10) and (width == 81 or np.all(arr[:, -2] == 13)):
            return arr[:, :80]
    lines = data.split(b"\n")
    while lines and lines[-1].strip(b"\r\x1a ") == b"":
        lines.pop()
    padded = []
    for k, line in enumerate(lines, 1):
        line = line.rstrip(b"\r")
        if len(line) < 73:
            raise InputError(f"{err.name}: line {k}: shorter than 73 columns; not fixed-format "
                             "IGES or truncated")
        padded.append(line[:80].ljust(80))
    if not padded:
        raise InputError(f"{err.name}: empty file")
    return np.frombuffer(b"".join(padded), dtype=np.uint8).reshape(-1, 80)


def _read_lines(data: bytes, err: _Err
                ) -> tuple[dict[str, list[tuple[int, str]]], dict[str, int], _PSection,
                           NDArray[np.uint8]]:
    """The S, G, T lines (sequence number, text), the line count of each section, the P
    section and the D section's rows; letters and sequence numbers checked.

    The D and P rows are views of one (n, 80) array over ``data`` (no copy).
    """
    if data[:1] == b"\x00" or b"\x00" in data[:4096]:
        raise InputError(f"{err.name}: binary IGES is not supported; export fixed ASCII IGES")
    arr = _line_array(data, err)
    letters = arr[:, 72]
    if np.any(letters == ord("C")):
        raise InputError(f"{err.name}: compressed IGES (C section) is not supported")
    idx = _LETTER_INDEX[letters]
    bad = np.flatnonzero(idx < 0)
    if len(bad):
        k = int(bad[0])
        raise InputError(f"{err.name}: line {k + 1}: column 73 is {chr(letters[k])!r}, "
                         "expected one of S, G, D, P, T")
    seq, valid = _parse_ints(arr[:, 72:80], skip=1)    # column 73: the letter
    back = np.flatnonzero(np.diff(idx) < 0)
    if len(back):
        k = int(back[0]) + 1
        letter, prev = _SECTIONS[idx[k]], _SECTIONS[idx[k - 1]]
        raise err(letter, int(seq[k]), f"{letter} line after the {prev} section (sections "
                                        "must come in the order S G D P T)")
    # the sections come in order: each one is a slice of the lines
    bounds = np.searchsorted(idx, np.arange(len(_SECTIONS) + 1)).tolist()
    sections: dict[str, list[tuple[int, str]]] = {}
    sizes: dict[str, int] = {}
    p_rows = d_rows = arr[:0]
    for i, letter in enumerate(_SECTIONS):
        a, b = bounds[i], bounds[i + 1]
        sizes[letter] = b - a
        if not np.all(valid[a:b]):
            k = a + int(np.flatnonzero(~valid[a:b])[0])
            text = arr[k, 73:80].tobytes().decode("latin-1").strip()
            raise err(letter, text or "?", f"line {k + 1}: sequence number {text!r} is not "
                                           "an integer")
        wrong = np.flatnonzero(seq[a:b] != np.arange(1, b - a + 1))
        if len(wrong):
            j = int(wrong[0])
            raise err(letter, int(seq[a + j]), f"expected sequence number {j + 1} "
                                               "(lines missing or out of order)")
        if letter == "P":
            p_rows = arr[a:b]
        elif letter == "D":
            d_rows = arr[a:b]
        else:
            sections[letter] = [(j + 1, arr[r, :72].tobytes().decode("latin-1"))
                                for j, r in enumerate(range(a, b))]
    return sections, sizes, _PSection(p_rows), d_rows


def _parse_global(glines: list[tuple[int, str]], err: _Err) -> tuple[str, str, list[str]]:
    if not glines:
        raise err("G", 1, "global section missing")
    g = "".join(line for _, line in glines)
    pd, rd, pos = _global_delimiters(g, err)
    fields = [f"1H{pd}", f"1H{rd}"] + (tokenize(g[pos + 1:], pd, rd)
                                       if g[pos:pos + 1] == pd else [])
    return pd, rd, fields


def _units_from_global(fields: list[str], problems: list[Problem]) -> tuple[str, float, bool]:
    """Units name, mm per unit, and whether the file stated them (fields 14, 15)."""
    def field(i: int) -> str:
        return fields[i - 1] if len(fields) >= i else ""

    flag_text = field(14)
    name_text = field(15).lstrip("\x00").strip().upper()
    try:
        flag = _int(flag_text)
    except ValueError:
        raise UnitsError(f"G section: unit flag (field 14) {flag_text!r} is not an integer"
                         ) from None
    if flag == 0 and not name_text:
        problems.append(Problem(code="units-default", where="G field 14",
                                message="no unit flag; IGES default 1 (inch) used"))
        return "inch", 25.4, False
    if flag == 3 or flag == 0:
        if name_text not in _UNIT_NAMES:
            raise UnitsError(f"G section: unit name (field 15) {name_text!r} unknown; expected "
                             f"one of {', '.join(_UNIT_NAMES)}")
        flag = _UNIT_NAMES[name_text]
    if flag not in IGES_UNITS:
        raise UnitsError(f"G section: unit flag (field 14) {flag} unknown; expected 1-11")
    if name_text and _UNIT_NAMES.get(name_text, flag) != flag:
        problems.append(Problem(code="units-mismatch", where="G field 15",
                                message=f"unit name {name_text} disagrees with flag {flag}; "
                                        "the flag is used"))
    name, size = IGES_UNITS[flag]
    return name, size, True
