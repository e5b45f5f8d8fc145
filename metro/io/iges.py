"""Reader of IGES files (the 80-column fixed ASCII format) for point clouds.

What is read
------------
Sections S (start), G (global), D (directory entries, two 80-column lines each),
P (parameter data) and T (terminate) are checked: section letters in order, sequence
numbers counting 1, 2, 3 ... in each section, D-entry pointers into P and P lines
pointing back at their D entry, the T-section counts. The parameter and record
delimiters come from the first two global fields; Hollerith strings (``5HHELLO``) may
contain either delimiter. Numbers may use ``E`` or ``D`` exponents (``1.5D-3``).

Entities giving points (model space, in mm after the global section's units):

=====  =========================================================================
116    point
106    copious data, forms 1, 2, 3 (point sets), 11, 12, 13 (piecewise linear
       curves), 63 (closed planar curve); annotation forms 20, 21, 31-38, 40 are
       skipped as annotation
110    line: its two end points (a start point equal to the previous end is dropped)
126    rational B-spline curve, evaluated at ``curve_points`` parameter values or at
       ``curve_step_mm`` arc-length steps (de Boor / Cox recursion, own implementation)
=====  =========================================================================

A transformation matrix (entity 124, chained through its own pointer) is applied when
an entity points to one. Every other entity, annotation entities (use flag 01) and
parameter-space curves (use flag 05) are listed in ``skipped`` with the reason. Blank
fields take the IGES defaults. Truncated or inconsistent files raise
:class:`~metro.errors.InputError` naming the section and sequence number, e.g.
``part.igs: P section sequence 12: entity 106 (D 5) needs 300 coordinates, got 60``.

References
----------
US PRO/IPO-100, Initial Graphics Exchange Specification 5.3 (1996), sections 2.2
(file structure), 4.7 (entity 106), 4.13 (110), 4.21 (116), 4.23 (124), 4.24 (126).
"""

from __future__ import annotations

import re
from os import PathLike
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError, UnitsError
from metro.io.cloud import EntityRecord, PointCloud, Problem, build_cloud, check_units

#: IGES unit flags (global field 14) -> (name, size in mm).
IGES_UNITS: dict[int, tuple[str, float]] = {
    1: ("inch", 25.4), 2: ("mm", 1.0), 4: ("ft", 304.8), 5: ("mile", 1609344.0),
    6: ("m", 1000.0), 7: ("km", 1e6), 8: ("mil", 0.0254), 9: ("um", 1e-3), 10: ("cm", 10.0),
    11: ("uin", 2.54e-5),
}
_UNIT_NAMES = {"INCH": 1, "IN": 1, "MM": 2, "FT": 4, "MI": 5, "M": 6, "KM": 7, "MIL": 8,
               "UM": 9, "MICRON": 9, "CM": 10, "UIN": 11}

ENTITY_NAMES: dict[int, str] = {
    0: "null", 100: "circular arc", 102: "composite curve", 104: "conic arc",
    106: "copious data", 108: "plane", 110: "line", 112: "parametric spline curve",
    114: "parametric spline surface", 116: "point", 118: "ruled surface",
    120: "surface of revolution", 122: "tabulated cylinder", 123: "direction",
    124: "transformation matrix", 125: "flash", 126: "rational B-spline curve",
    128: "rational B-spline surface", 130: "offset curve", 140: "offset surface",
    141: "boundary", 142: "curve on a parametric surface", 143: "bounded surface",
    144: "trimmed surface", 186: "manifold solid B-rep", 190: "plane surface",
    192: "right circular cylindrical surface", 196: "spherical surface",
    202: "angular dimension", 204: "curve dimension", 206: "diameter dimension",
    208: "flag note", 210: "general label", 212: "general note", 214: "leader (arrow)",
    216: "linear dimension", 218: "ordinate dimension", 220: "point dimension",
    222: "radius dimension", 228: "general symbol", 230: "sectioned area",
    302: "associativity definition", 304: "line font definition", 308: "subfigure definition",
    310: "text font definition", 312: "text display template", 314: "color definition",
    402: "associativity instance", 404: "drawing", 406: "property",
    408: "singular subfigure instance", 410: "view", 502: "vertex", 504: "edge", 508: "loop",
    510: "face", 514: "shell",
}
_COPIOUS_POINT_FORMS = {1: 1, 2: 2, 3: 3, 11: 1, 12: 2, 13: 3, 63: 1}
_COPIOUS_ANNOTATION = {20: "centerline", 21: "centerline", 31: "section", 32: "section",
                       33: "section", 34: "section", 35: "section", 36: "section",
                       37: "section", 38: "section", 40: "witness line"}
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
    if not _NUMBER.match(field):
        raise ValueError(f"not a number: {field!r}")
    return float(field.replace("D", "E").replace("d", "e"))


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


_LETTER_INDEX = np.full(256, -1, dtype=np.int64)
for _k, _c in enumerate(_SECTIONS):
    _LETTER_INDEX[ord(_c)] = _k


def _parse_ints(cols: NDArray[np.uint8]) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Right-justified integers in fixed columns (rows of bytes); and which rows are valid.

    Blanks count as zeros (a number not right-justified reads wrong, which the sequence
    checks then report); a row of blanks or with another character is invalid.
    """
    digit = (cols >= 48) & (cols <= 57)
    valid = np.all(digit | (cols == 32), axis=1) & np.any(digit, axis=1)
    weights = 10 ** np.arange(cols.shape[1] - 1, -1, -1, dtype=np.int64)
    values = np.where(digit, cols, 48).astype(np.int64) - 48
    return values @ weights, valid


class _PSection:
    """The P section as an (n, 80) byte array: parameter text and back pointers by slices."""

    def __init__(self, rows: NDArray[np.uint8]) -> None:
        self.rows = rows

    def __len__(self) -> int:
        return int(self.rows.shape[0])

    def text(self, a: int, b: int) -> str:
        return self.rows[a:b, :64].tobytes().decode("latin-1")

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
    if lines and lines[-1].strip(b"\r\x1a ") == b"":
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


def _read_lines(data: bytes, err: _Err) -> tuple[dict[str, list[tuple[int, str]]], _PSection]:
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
    seq, valid = _parse_ints(arr[:, 73:80])
    back = np.flatnonzero(np.diff(idx) < 0)
    if len(back):
        k = int(back[0]) + 1
        letter, prev = _SECTIONS[idx[k]], _SECTIONS[idx[k - 1]]
        raise err(letter, int(seq[k]), f"{letter} line after the {prev} section (sections "
                                        "must come in the order S G D P T)")
    sections: dict[str, list[tuple[int, str]]] = {}
    p_rows = None
    for i, letter in enumerate(_SECTIONS):
        rows = np.flatnonzero(idx == i)
        if len(rows) and not np.all(valid[rows]):
            k = int(rows[np.flatnonzero(~valid[rows])[0]])
            text = arr[k, 73:80].tobytes().decode("latin-1").strip()
            raise err(letter, text or "?", f"line {k + 1}: sequence number {text!r} is not "
                                           "an integer")
        wrong = np.flatnonzero(seq[rows] != np.arange(1, len(rows) + 1))
        if len(wrong):
            j = int(wrong[0])
            raise err(letter, int(seq[rows[j]]), f"expected sequence number {j + 1} "
                                                 "(lines missing or out of order)")
        if letter == "P":
            p_rows = arr[rows]
            sections[letter] = []
        else:
            sections[letter] = [(j + 1, arr[r, :72].tobytes().decode("latin-1"))
                                for j, r in enumerate(rows)]
    return sections, _PSection(p_rows if p_rows is not None else np.zeros((0, 80), np.uint8))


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


def bspline_points(knots: ArrayLike, weights: ArrayLike, control: ArrayLike, degree: int,
                   t: ArrayLike) -> NDArray[np.float64]:
    """Evaluate a rational B-spline curve at parameters ``t`` (Cox-de Boor basis).

    Parameters
    ----------
    knots : array_like, shape (K + M + 2,)
        Non-decreasing knot sequence T(-M) ... T(N + M), as IGES entity 126 stores it.
    weights : array_like, shape (K + 1,)
        Positive weights.
    control : array_like, shape (K + 1, 3)
        Control points.
    degree : int
        M >= 0.
    t : array_like, shape (m,)
        Parameters in [knots[M], knots[K + 1]].

    Returns
    -------
    ndarray, shape (m, 3)
    """
    knots = np.asarray(knots, dtype=float)
    w = np.asarray(weights, dtype=float)
    cp = np.asarray(control, dtype=float)
    t = np.atleast_1d(np.asarray(t, dtype=float))
    p = int(degree)
    n_ctrl = len(w)
    lo, hi = knots[p], knots[n_ctrl]
    t = np.clip(t, lo, hi)
    span = np.searchsorted(knots, t, side="right") - 1
    span = np.clip(span, p, n_ctrl - 1)
    # basis functions N[span-p .. span] (The NURBS Book, algorithm A2.2), vectorised over t
    basis = np.zeros((len(t), p + 1))
    basis[:, 0] = 1.0
    left = np.zeros((len(t), p + 1))
    right = np.zeros((len(t), p + 1))
    for j in range(1, p + 1):
        left[:, j] = t - knots[span + 1 - j]
        right[:, j] = knots[span + j] - t
        saved = np.zeros(len(t))
        for r in range(j):
            denom = right[:, r + 1] + left[:, j - r]
            with np.errstate(divide="ignore", invalid="ignore"):
                temp = np.where(denom != 0, basis[:, r] / denom, 0.0)
            basis[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        basis[:, j] = saved
    idx = span[:, None] - p + np.arange(p + 1)[None, :]
    wb = basis * w[idx]
    den = wb.sum(axis=1)
    num = np.einsum("mk,mkd->md", wb, cp[idx])
    return num / den[:, None]


def _arc_length_samples(curve, t0: float, t1: float, n: int | None,
                        step: float | None) -> NDArray[np.float64]:
    if step is None:
        return curve(np.linspace(t0, t1, n))
    dense_t = np.linspace(t0, t1, 2001)
    dense = curve(dense_t)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    m = max(2, int(np.ceil(s[-1] / step)) + 1)
    return curve(np.interp(np.linspace(0.0, s[-1], m), s, dense_t))


def read_iges(path: str | PathLike, *, units: str | None = None, plane: str | None = None,
              curve_points: int = 200, curve_step_mm: float | None = None) -> PointCloud:
    """Read the points of an IGES file into a :class:`~metro.io.cloud.PointCloud` (mm).

    Parameters
    ----------
    path : path-like
    units : {"mm", "inch", "um"}, optional
        Override the global section's units (noted as ``units-override`` when different).
    plane : {"best", "xy", "yz", "zx", "xz"}, optional
        Projection plane for the 3-D points (default: z = const kept as x, y; otherwise the
        best-fit plane).
    curve_points : int
        Points per B-spline curve (entity 126), uniform in the curve parameter; >= 2.
    curve_step_mm : float, optional
        Instead of ``curve_points``: sample B-spline curves at this arc-length step (mm).

    Returns
    -------
    PointCloud
        ``entities`` lists what was read, ``skipped`` what was not and why.

    Raises
    ------
    InputError
        Truncated or inconsistent file (message names section and sequence number).
    """
    path = Path(path)
    name = path.name
    err = _Err(name)
    units = check_units(units, what=f"{name}: units")
    if int(curve_points) < 2:
        raise InputError(f"curve_points must be >= 2, got {curve_points}")
    if curve_step_mm is not None and not curve_step_mm > 0:
        raise InputError(f"curve_step_mm must be > 0, got {curve_step_mm}")
    sections, plines = _read_lines(path.read_bytes(), err)
    problems: list[Problem] = []
    sizes = {k: len(v) for k, v in sections.items()}
    sizes["P"] = len(plines)
    if not sizes["T"]:
        last = next(s for s in reversed(_SECTIONS) if sizes[s])
        raise err(last, sizes[last], "file ends here without a T section (truncated)")
    dlines = sections["D"]
    if len(dlines) % 2:
        raise err("D", len(dlines), "directory entry has only its first line (truncated)")
    pd, rd, gfields = _parse_global(sections["G"], err)
    tline = sections["T"][0][1]
    counts = {}
    for k, letter in enumerate("SGDP"):
        chunk = tline[8 * k:8 * k + 8]
        if chunk[:1] != letter:
            raise err("T", 1, f"expected {letter} count in columns {8 * k + 1}-{8 * k + 8}, "
                              f"got {chunk!r}")
        try:
            counts[letter] = int(chunk[1:])
        except ValueError:
            raise err("T", 1, f"{letter} count {chunk[1:].strip()!r} is not an integer") from None
    for letter, count in counts.items():
        if count != sizes[letter]:
            raise err("T", 1, f"says {count} {letter} lines, the file has "
                              f"{sizes[letter]} (truncated or edited)")
    unit_name, unit_mm, stated = _units_from_global(gfields, problems)
    try:
        scale = to_float(gfields[12]) if len(gfields) > 12 else 1.0
    except ValueError:
        scale = 1.0
    if scale not in (0.0, 1.0):
        problems.append(Problem(code="model-scale", where="G field 13",
                                message=f"model space scale {scale:g} ignored "
                                        "(coordinates read as model units)"))

    dir_entries: dict[int, dict] = {}
    for k in range(0, len(dlines), 2):
        seq = dlines[k][0]
        f1 = [dlines[k][1][8 * j:8 * j + 8] for j in range(9)]
        f2 = [dlines[k + 1][1][8 * j:8 * j + 8] for j in range(9)]
        try:
            etype, pptr, xform = _int(f1[0].strip()), _int(f1[1].strip()), _int(f1[6].strip())
            etype2, pcount, form = _int(f2[0].strip()), _int(f2[3].strip()), _int(f2[4].strip())
        except ValueError as exc:
            raise err("D", seq, f"directory entry field: {exc}") from None
        if etype != etype2:
            raise err("D", seq + 1, f"entity type {etype2} differs from {etype} on line {seq}")
        status = f1[8].strip().zfill(8)
        if pptr < 1 or pptr + max(pcount, 1) - 1 > len(plines):
            raise err("D", seq, f"parameter data pointer {pptr} with {pcount} lines lies outside "
                                f"the P section ({len(plines)} lines)")
        dir_entries[seq] = {"type": etype, "pptr": pptr, "pcount": pcount, "form": form,
                            "xform": xform, "use": status[4:6], "status": status}

    def raw_text(seq: int) -> str:
        e = dir_entries[seq]
        a, b = e["pptr"] - 1, e["pptr"] - 1 + e["pcount"]
        back, ok = plines.back_pointers(a, b)
        wrong = np.flatnonzero((back != seq) | ~ok)
        if len(wrong):
            j = int(wrong[0])
            shown = str(int(back[j])) if ok[j] else "?"
            raise err("P", a + j + 1, f"belongs to D {shown}, expected D {seq} "
                                      "(inconsistent D-entry pointer)")
        return plines.text(a, b)

    def params(seq: int, text: str | None = None) -> list[str]:
        e = dir_entries[seq]
        fields = tokenize(raw_text(seq) if text is None else text, pd, rd)
        try:
            first = _int(fields[0])
        except (ValueError, IndexError):
            first = None
        if first != e["type"]:
            raise err("P", e["pptr"], f"parameter data starts with {fields[:1]}, expected "
                                      f"entity type {e['type']} of D {seq}")
        return fields

    def fast_numbers(seq: int) -> NDArray[np.float64] | None:
        """All parameters as floats when the text is plain numbers (big copious data)."""
        import warnings

        text = raw_text(seq)
        if "H" in text or "h" in text or "D" in text or "d" in text:
            return None
        end = text.find(rd)
        body = text if end < 0 else text[:end]
        if pd != ",":
            body = body.replace(",", " ").replace(pd, ",")
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                values = np.fromstring(body, dtype=float, sep=",")
            except (ValueError, DeprecationWarning):
                return None
        if len(values) != body.count(",") + 1:
            return None
        return values

    def numbers(seq: int, fields: list[str], start: int, count: int) -> NDArray[np.float64]:
        e = dir_entries[seq]
        vals = fields[start:start + count]
        if len(vals) < count:
            raise err("P", e["pptr"], f"entity {e['type']} (D {seq}) needs {count} values "
                                      f"from parameter {start + 1}, got {len(vals)}")
        try:
            return np.array(vals, dtype=float)
        except ValueError:
            try:
                return np.array([to_float(v) for v in vals])
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity {e['type']} (D {seq}): {exc}") from None

    xform_cache: dict[int, tuple[NDArray, NDArray]] = {}

    def matrix(seq: int, chain: tuple[int, ...] = ()) -> tuple[NDArray, NDArray]:
        if seq in xform_cache:
            return xform_cache[seq]
        if seq not in dir_entries:
            raise err("D", chain[-1] if chain else seq, f"transformation pointer {seq} is not "
                                                        "a directory entry")
        e = dir_entries[seq]
        if e["type"] != 124:
            raise err("D", chain[-1] if chain else seq, f"transformation pointer {seq} is "
                                                        f"entity {e['type']}, not 124")
        if seq in chain:
            raise err("D", seq, "transformation matrices point at each other in a loop")
        v = numbers(seq, params(seq), 1, 12).reshape(3, 4)
        r, tr = v[:, :3], v[:, 3]
        if e["xform"]:
            r2, t2 = matrix(e["xform"], chain + (seq,))
            r, tr = r2 @ r, r2 @ tr + t2
        xform_cache[seq] = (r, tr)
        return r, tr

    chunks: list[NDArray[np.float64]] = []
    ids: list[NDArray[np.int64]] = []
    entities: list[EntityRecord] = []
    has_z = False
    step_model = None if curve_step_mm is None else curve_step_mm / unit_mm
    referenced_xforms = {e["xform"] for e in dir_entries.values() if e["xform"]}
    for seq, e in dir_entries.items():
        etype, form = e["type"], e["form"]
        label = f"{etype} ({ENTITY_NAMES.get(etype, 'unknown entity')})"
        where = f"D {seq}"
        if etype == 124:
            if seq not in referenced_xforms:
                problems.append(Problem(code="skipped-entity", where=where,
                                        message=f"entity {label} not used by any entity"))
            continue
        if etype not in (106, 110, 116, 126):
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity {label} form {form}: not a point entity "
                                            "metro reads (116, 106, 110, 126)"))
            continue
        if e["use"] == "01":
            problems.append(Problem(code="annotation-entity", where=where,
                                    message=f"entity {label} form {form} is annotation "
                                            "(use flag 01)"))
            continue
        if e["use"] == "05":
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity {label} is a curve in a surface's "
                                            "parameter space (use flag 05)"))
            continue
        if etype == 106 and form in _COPIOUS_ANNOTATION:
            problems.append(Problem(code="annotation-entity", where=where,
                                    message=f"entity 106 form {form} is a "
                                            f"{_COPIOUS_ANNOTATION[form]} (annotation)"))
            continue
        if etype == 106 and form not in _COPIOUS_POINT_FORMS:
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity 106 form {form} not read (forms read: "
                                            "1, 2, 3, 11, 12, 13, 63)"))
            continue
        fast = fast_numbers(seq) if etype == 106 and e["pcount"] > 8 else None
        if fast is not None and (len(fast) < 1 or fast[0] != 106):
            fast = None
        f = params(seq) if fast is None else []

        def get(start: int, count: int, seq=seq, f=f, fast=fast, e=e) -> NDArray[np.float64]:
            if fast is None:
                return numbers(seq, f, start, count)
            if len(fast) < start + count:
                raise err("P", e["pptr"], f"entity {e['type']} (D {seq}) needs {count} values "
                                          f"from parameter {start + 1}, "
                                          f"got {max(0, len(fast) - start)}")
            return fast[start:start + count]

        if etype == 116:
            pts = numbers(seq, f, 1, 3).reshape(1, 3)
            ename = "point"
        elif etype == 110:
            pts = numbers(seq, f, 1, 6).reshape(2, 3)
            ename = "line"
        elif etype == 106:
            head = ([str(v) for v in fast[:3]] if fast is not None else f[:3]) + ["", "", ""]
            try:
                ip, n = _int(head[1]), _int(head[2])
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity 106 (D {seq}): {exc}") from None
            if ip not in (1, 2, 3):
                raise err("P", e["pptr"], f"entity 106 (D {seq}): interpretation flag IP = "
                                          f"{ip}, expected 1, 2 or 3")
            if n < 0:
                raise err("P", e["pptr"], f"entity 106 (D {seq}): negative point count {n}")
            if ip == 1:
                zt = get(3, 1)[0]
                xy = get(4, 2 * n).reshape(n, 2)
                pts = np.column_stack([xy, np.full(n, zt)])
            else:
                width = 3 if ip == 2 else 6
                pts = get(3, width * n).reshape(n, width)[:, :3]
            ename = "copious data"
        else:  # 126
            try:
                k, m = _int(f[1]), _int(f[2])
                prop = [_int(x) for x in f[3:7]]
            except (ValueError, IndexError):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): bad K, M or PROP fields"
                          ) from None
            if m < 0 or k < m:
                raise err("P", e["pptr"], f"entity 126 (D {seq}): needs K >= M >= 0, "
                                          f"got K = {k}, M = {m}")
            nk = k + m + 2
            vals = numbers(seq, f, 7, nk + 4 * (k + 1) + 2)
            knots = vals[:nk]
            w = vals[nk:nk + k + 1]
            cp = vals[nk + k + 1:nk + 4 * (k + 1)].reshape(k + 1, 3)
            t0, t1 = vals[-2], vals[-1]
            if np.any(np.diff(knots) < 0):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): knots decrease")
            if np.any(w <= 0):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): weights must be positive")
            if not (knots[m] <= t0 < t1 <= knots[k + 1]):
                problems.append(Problem(code="parameter-range", where=where,
                                        message=f"entity 126 range [{t0:g}, {t1:g}] outside the "
                                                "knots; the knot range is used"))
                t0, t1 = knots[m], knots[k + 1]

            def curve(t, knots=knots, w=w, cp=cp, m=m):
                return bspline_points(knots, w, cp, m, t)

            pts = _arc_length_samples(curve, t0, t1, int(curve_points), step_model)
            if prop[1] == 1 and len(pts) > 2 and np.allclose(pts[0], pts[-1], atol=1e-12,
                                                              rtol=0):
                pts = pts[:-1]
            ename = "rational B-spline curve"
        if etype == 106 and form == 63 and len(pts) > 2 and np.array_equal(pts[0], pts[-1]):
            pts = pts[:-1]
        if e["xform"]:
            r, tr = matrix(e["xform"], (seq,))
            pts = pts @ r.T + tr
        if etype == 110 and chunks and np.array_equal(chunks[-1][-1], pts[0]):
            pts = pts[1:]
        if len(pts) == 0:
            problems.append(Problem(code="empty-entity", where=where,
                                    message=f"entity {label} has no points"))
            continue
        has_z = has_z or bool(np.any(pts[:, 2] != 0))
        chunks.append(pts)
        ids.append(np.full(len(pts), len(entities), dtype=np.int64))
        entities.append(EntityRecord(entity_type=etype, form=form, d_sequence=seq,
                                     n_points=len(pts), name=ename))
    p3 = np.concatenate(chunks) if chunks else np.zeros((0, 3))
    cid = np.concatenate(ids) if ids else np.zeros(0, dtype=np.int64)
    if units is not None:
        from metro.io.cloud import UNITS_TO_MM

        if units != unit_name:
            problems.append(Problem(code="units-override", where="G field 14",
                                    message=f"file says {unit_name}, read as {units} (--units)"))
        unit_name, unit_mm, source = units, UNITS_TO_MM[units], "option"
    else:
        source = "file" if stated else "default"
    return build_cloud(p3 * unit_mm, curve_ids=cid, source=name, format="iges", units=unit_name,
                       units_source=source, problems=problems, plane=plane, has_z=has_z,
                       entities=tuple(entities))
