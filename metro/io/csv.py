"""Tolerant reader of CSV/TXT point files (x y [z] per line).

What it accepts
---------------
* Delimiters comma, semicolon, tab or runs of spaces, sniffed from the data lines.
* Decimal comma (``1,5;2,5`` or ``1,5<TAB>2,5``) when the delimiter is not a comma.
* Numbers as a CMM or Fortran writes them: ``1.5``, ``-.5``, ``1.``, ``+3``, ``1.5E-3``,
  ``1.5D-3``. ``nan``, ``inf`` and ``1_000`` are not numbers here.
* Fields may be quoted (``"1.5","2"``); UTF-8 (with or without BOM), UTF-16 with BOM and
  Latin-1 text are read.
* ``#`` starts a comment (whole line or trailing). A comment ``# units: inch`` states the
  units; so does a header such as ``x [mm]``, ``X(inch)`` or ``x_um``.
* An optional header line; columns named x, y, z (also ``pos_x``, ``X [mm]``, ...) are
  taken by name, otherwise by position: 2 columns are x y, 3 are x y z; with more, a
  leading point-number column (integers counting up) is skipped, else the first three
  are used (reported as ``extra-columns``).

* Lines end with ``\n``, ``\r\n`` or ``\r``; other Unicode separators (U+2028, U+0085,
  form feed, ...) do not end a line (a line holding one is a bad line).
* Only regular files of at most :data:`metro.io.MAX_CSV_BYTES` are read; coordinates beyond
  ±:data:`MAX_COORDINATE_MM` (after the unit conversion) are refused with the line; a header
  naming an axis twice is refused.

A few bad lines are skipped and reported (:class:`~metro.io.cloud.Problem` with the line
number and what was wrong); a file where more than ``max_bad_fraction`` of the data lines
are bad is refused with :class:`~metro.errors.InputError` listing the first problems.
"""

from __future__ import annotations

import re
from collections import Counter
from os import PathLike
from pathlib import Path

import numpy as np

from metro.errors import InputError, UnitsError
from metro.io.cloud import UNIT_ALIASES, PointCloud, Problem, build_cloud, check_units

NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+)?\Z")
_UNITS_COMMENT = re.compile(r"\bunits?\s*[:=]\s*([^\s,;]+)", re.IGNORECASE)
_HEADER = re.compile(
    r"^(?:pos(?:ition)?[ _-]?|coord[ _-]?)?([xyz])(?:[ _-]?(?:coord|pos|value))?"
    r"(?:\s*[\[(]\s*([^\])]+?)\s*[\])]|[ _-]?(mm|inch|in|um|µm))?$",
    re.IGNORECASE,
)
_DELIMS = ("\t", ";", ",", " ")
_DELIM_NAMES = {"\t": "tab", ";": "semicolon", ",": "comma", " ": "spaces"}
MAX_PROBLEMS_LISTED = 3
#: Largest coordinate accepted, in mm (1 km; as G-code's ``MAX_COORDINATE_MM``): beyond it a
#: value is a damaged file, and the fits would lose every digit (1e308 overflows them).
MAX_COORDINATE_MM = 1e6
_LINE_BREAK = re.compile(r"\r\n?|\n")


def parse_number(text: str, *, decimal_comma: bool = False) -> float:
    """Parse one number field (``1.5D-3``, ``-.5``, ``1.``; ``1,5`` with ``decimal_comma``).

    Raises
    ------
    ValueError
        If ``text`` is not a number in these formats.
    """
    s = text.strip()
    if decimal_comma:
        s = s.replace(",", ".")
    if not NUMBER.match(s):
        raise ValueError(f"not a number: {text!r}")
    return float(s.replace("D", "E").replace("d", "e"))


def _split(line: str, delim: str) -> list[str]:
    fields = line.split() if delim == " " else line.split(delim)
    return [f.strip().strip('"').strip("'").strip() for f in fields]


def _is_number(field: str, decimal_comma: bool) -> bool:
    s = field.replace(",", ".") if decimal_comma else field
    return bool(NUMBER.match(s))


def _sniff(lines: list[str]) -> tuple[str, int]:
    """Best delimiter and its field count for these (data) lines."""
    best = None
    for order, delim in enumerate(_DELIMS):
        dc = delim != ","
        counts: Counter[int] = Counter()
        for line in lines:
            fields = _split(line, delim)
            if len(fields) >= 2 and all(_is_number(f, dc) for f in fields):
                counts[len(fields)] += 1
        if not counts:
            continue
        nfields, score = max(counts.items(), key=lambda kv: (kv[1], -kv[0]))
        key = (score, -order)
        if best is None or key > best[0]:
            best = (key, delim, nfields)
    if best is None:
        return "", 0
    return best[1], best[2]


def _header_columns(fields: list[str], where: str) -> tuple[dict[str, int], str | None]:
    cols: dict[str, int] = {}
    units: set[str] = set()
    for i, name in enumerate(fields):
        m = _HEADER.match(name.strip().strip('"').strip("'"))
        if not m:
            continue
        axis = m.group(1).lower()
        if axis in cols:
            raise InputError(f"{where}: header names {axis} twice (columns {cols[axis] + 1} and "
                             f"{i + 1}); expected one column per axis")
        cols[axis] = i
        unit = m.group(2) or m.group(3)
        if unit:
            key = unit.strip().lower()
            if key not in UNIT_ALIASES:
                raise UnitsError(f"{where}: unknown unit {unit!r} in column {name!r}; "
                                 "expected one of mm, inch, um")
            units.add(UNIT_ALIASES[key])
    if len(units) > 1:
        raise UnitsError(f"{where}: header columns disagree on units ({', '.join(sorted(units))})")
    return cols, (units.pop() if units else None)


def read_csv(path: str | PathLike, *, units: str | None = None, plane: str | None = None,
             max_bad_fraction: float = 0.25) -> PointCloud:
    """Read a CSV/TXT point file into a :class:`~metro.io.cloud.PointCloud` (mm).

    Parameters
    ----------
    path : path-like
        The file.
    units : {"mm", "inch", "um"}, optional
        Units of the file's numbers; overrides what the file says (noted in ``skipped``
        as ``units-override`` when they differ). Default: the file's header or
        ``# units:`` comment, else mm (``units_source == "default"``).
    plane : {"best", "xy", "yz", "zx", "xz"}, optional
        Plane for 3-D points (see :func:`metro.points.plane.project_to_plane`); default: 2-D
        input as it is, 3-D input on its best-fit plane.
    max_bad_fraction : float
        Refuse the file when more than this fraction of its data lines are bad.

    Returns
    -------
    PointCloud

    Raises
    ------
    InputError
        Empty or mostly-garbage file, no x/y columns; UnitsError for unknown units.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("x;y\\n1,5;2\\n-.5;1.5D-3\\n3;4\\n")
    >>> read_csv(f).points.tolist()
    [[1.5, 2.0], [-0.5, 0.0015], [3.0, 4.0]]
    """
    if str(path) == "":
        raise InputError("no file name given (an empty path)")
    path = Path(path)
    name = path.name or str(path)
    units = check_units(units, what=f"{name}: units")
    from metro.io import MAX_CSV_BYTES, read_file_bytes

    raw = read_file_bytes(path, max_bytes=MAX_CSV_BYTES, name=name)
    try:
        if raw[:2] in (b"\xff\xfe", b"\xfe\xff"):
            text = raw.decode("utf-16")
        else:
            text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")
    if "\x00" in text:
        raise InputError(f"{name}: binary file (NUL bytes); expected a text file of x y [z] lines")

    entries: list[tuple[int, str]] = []
    comment_units: str | None = None
    lines = _LINE_BREAK.split(text)
    if lines and lines[-1] == "":
        lines.pop()
    for lineno, line in enumerate(lines, 1):
        if "#" in line:
            cut = line.index("#")
            m = _UNITS_COMMENT.search(line[cut + 1:])
            if m and comment_units is None:
                comment_units = check_units(m.group(1), what=f"{name} line {lineno}: units")
            line = line[:cut]
        line = line.strip()
        if line:
            entries.append((lineno, line))
    if not entries:
        raise InputError(f"{name}: no data lines (empty or only comments)")

    sample = [s for _, s in entries[:500]]
    delim, nfields = _sniff(sample)
    if not delim:
        shown = "; ".join(f"line {n}: {s[:40]!r}" for n, s in entries[:MAX_PROBLEMS_LISTED])
        raise InputError(f"{name}: no line of 2 or more numbers (x, y[, z]) found; "
                         f"first lines: {shown}")
    dc = delim != ","
    problems: list[Problem] = []

    # a first line holding only the number of points (NIST .ds files) is a header
    if len(entries) > 1 and re.fullmatch(r"\d+", entries[0][1]) and \
            int(entries[0][1]) == len(entries) - 1:
        entries = entries[1:]
        header_count: tuple[str, ...] = ("n_points",)
    else:
        header_count = ()
    # header: the first entry, if none of its fields is a number
    header: tuple[str, ...] = header_count
    cols: dict[str, int] = {}
    header_units = None
    first_fields = _split(entries[0][1], delim)
    if not any(_is_number(f, dc) for f in first_fields):
        header = tuple(first_fields)
        header_line = entries[0][0]
        cols, header_units = _header_columns(first_fields, f"{name} line {header_line}")
        entries = entries[1:]
        nfields = max(nfields, len(first_fields)) if cols else nfields
        if cols and ("x" not in cols or "y" not in cols):
            raise InputError(f"{name} line {header_line}: header "
                             f"{' '.join(header)!r} has no x and y columns")

    fast = _fast_values(entries, delim, nfields, dc, cols)
    if fast is not None:
        return _finish(fast, name=name, units=units, header_units=header_units,
                       comment_units=comment_units, problems=problems, plane=plane,
                       header=header, linenos=[n for n, _ in entries])

    rows: list[list[str]] = []
    linenos: list[int] = []
    bad = 0
    for lineno, line in entries:
        fields = _split(line, delim)
        if len(fields) != nfields and not (cols and len(fields) > max(cols.values())):
            bad += 1
            problems.append(Problem(code="bad-line", where=f"line {lineno}",
                                    message=f"expected {nfields} fields separated by "
                                            f"{_DELIM_NAMES[delim]}, got {len(fields)}"))
            continue
        rows.append(fields)
        linenos.append(lineno)

    if cols:
        idx = [cols["x"], cols["y"]] + ([cols["z"]] if "z" in cols else [])
    elif nfields == 2:
        idx = [0, 1]
    elif nfields == 3:
        idx = [0, 1, 2]
    else:
        idx = [0, 1, 2]
        first = [r[0] for r in rows[:1000]]
        try:
            ids = [parse_number(f, decimal_comma=dc) for f in first]
            counting = all(float(v).is_integer() for v in ids) and all(
                b > a for a, b in zip(ids, ids[1:], strict=False))
        except ValueError:
            counting = False
        if counting:
            idx = [1, 2, 3]
            problems.append(Problem(code="extra-columns", where="line "
                                    f"{linenos[0] if linenos else 1}",
                                    message=f"{nfields} columns: first read as point numbers, "
                                            "x y z from columns 2-4"))
        else:
            problems.append(Problem(code="extra-columns", where="line "
                                    f"{linenos[0] if linenos else 1}",
                                    message=f"{nfields} columns: x y z from columns 1-3, "
                                            "the others ignored"))

    values: list[list[float]] = []
    good_lines: list[int] = []
    for lineno, fields in zip(linenos, rows, strict=True):
        try:
            values.append([parse_number(fields[i], decimal_comma=dc) for i in idx])
            good_lines.append(lineno)
        except ValueError:
            bad += 1
            wrong = next(i for i in idx if not _is_number(fields[i], dc))
            problems.append(Problem(code="bad-line", where=f"line {lineno}",
                                    message=f"field {wrong + 1} ({fields[wrong][:20]!r}) "
                                            "is not a number"))
        except IndexError:
            bad += 1
            problems.append(Problem(code="bad-line", where=f"line {lineno}",
                                    message=f"expected {max(idx) + 1} fields, got {len(fields)}"))

    n_data = len(values) + bad
    problems.sort(key=lambda p: int(p.where.split()[-1]) if p.where.startswith("line") else 0)
    if not values or bad > max_bad_fraction * n_data:
        bad_list = [p for p in problems if p.code == "bad-line"][:MAX_PROBLEMS_LISTED]
        raise InputError(f"{name}: {bad} of {n_data} data lines are not points (x, y[, z]); "
                         "first problems: " + "; ".join(str(p) for p in bad_list))

    return _finish(np.asarray(values, dtype=float), name=name, units=units,
                   header_units=header_units, comment_units=comment_units, problems=problems,
                   plane=plane, header=header, linenos=good_lines)


def _fast_values(entries: list[tuple[int, str]], delim: str, nfields: int, dc: bool,
                 cols: dict[str, int]) -> np.ndarray | None:
    """All lines clean and alike: parse them with numpy in one go (else None)."""
    import io
    import warnings

    if not cols and nfields not in (2, 3):
        return None
    idx = [cols["x"], cols["y"]] + ([cols["z"]] if "z" in cols else []) if cols else \
        list(range(nfields))
    text = "\n".join(line for _, line in entries)
    if dc:
        text = text.replace(",", ".")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            arr = np.loadtxt(io.StringIO(text), delimiter=None if delim == " " else delim,
                             dtype=float, ndmin=2, comments=None)
        except (ValueError, Warning):
            return None
    if arr.shape[0] != len(entries) or arr.shape[1] <= max(idx) or not np.all(np.isfinite(arr)):
        return None
    if not cols and arr.shape[1] != nfields:
        return None
    return arr[:, idx]


def _finish(arr: np.ndarray, *, name: str, units: str | None, header_units: str | None,
            comment_units: str | None, problems: list[Problem], plane: str | None,
            header: tuple[str, ...], linenos: list[int]) -> PointCloud:
    from metro.io.cloud import UNITS_TO_MM

    file_units = header_units or comment_units
    if header_units and comment_units and header_units != comment_units:
        raise UnitsError(f"{name}: header says {header_units}, comment says {comment_units}")
    if units is not None:
        if file_units is not None and file_units != units:
            problems.append(Problem(code="units-override", where="header",
                                    message=f"file says {file_units}, read as {units} (--units)"))
        used, source = units, "option"
    elif file_units is not None:
        used, source = file_units, "file"
    else:
        used, source = "mm", "default"
    arr = arr * UNITS_TO_MM[used]
    with np.errstate(invalid="ignore"):
        beyond = ~(np.abs(arr) <= MAX_COORDINATE_MM)
    if beyond.any():
        row, col = np.argwhere(beyond)[0]
        value = arr[row, col] / UNITS_TO_MM[used]
        raise InputError(f"{name} line {linenos[row]}: {'xyz'[col]} = {value:g} {used} is beyond "
                         f"±{MAX_COORDINATE_MM:g} mm (a damaged file?); not read")
    has_z = arr.shape[1] == 3
    p3 = arr if has_z else np.column_stack([arr, np.zeros(len(arr))])
    return build_cloud(p3, curve_ids=None, source=name, format="csv", units=used,
                       units_source=source, problems=problems, plane=plane, has_z=has_z,
                       header=header)
