"""A small IGES writer (fixed ASCII format) for points and polylines.

Used to export resampled contours and to make test files. Writes S, G, D, P and T
sections with ``,`` and ``;`` delimiters and the units flag of ``units``.

Kinds
-----
``points``   one entity 116 (point) per point (what CMM software usually exports)
``copious``  one entity 106 form 1 (x, y with a common z) for 2-D input or form 2 (x, y, z)
``polyline`` one entity 106 form 11 (2-D) or 12 (3-D): a piecewise linear curve
"""

from __future__ import annotations

import datetime as _dt
from os import PathLike
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from metro.errors import InputError
from metro.io.cloud import UNITS_TO_MM, check_units

KINDS = ("points", "copious", "polyline")
_FLAGS = {"mm": (2, "MM"), "inch": (1, "INCH"), "um": (9, "UM")}


def _real(v: float) -> str:
    text = repr(float(v)).upper()  # shortest text that reads back exactly
    if "." not in text and "E" not in text:
        text += "."
    return text


def _hollerith(text: str) -> str:
    return f"{len(text)}H{text}"


def _pack(tokens: list[str], width: int) -> list[str]:
    """Join tokens with ',' (';' after the last) into lines of at most ``width`` characters."""
    lines: list[str] = []
    cur = ""
    last = len(tokens) - 1
    for k, tok in enumerate(tokens):
        piece = tok + (";" if k == last else ",")
        if len(cur) + len(piece) > width and cur:
            lines.append(cur)
            cur = ""
        cur += piece
    if cur:
        lines.append(cur)
    return lines


def iges_text(points: ArrayLike, *, kind: str = "points", units: str = "mm",
              name: str = "points.igs", author: str = "metro",
              timestamp: _dt.datetime | None = None) -> str:
    """The IGES file (as a str) for points (N, 2) or (N, 3) given in mm.

    Parameters
    ----------
    points : array_like, shape (N, 2) or (N, 3)
        Coordinates in mm (converted to ``units`` in the file).
    kind : {"points", "copious", "polyline"}
    units : {"mm", "inch", "um"}
    name : str
        File name written in the global section.
    timestamp : datetime, optional
        Date written in the global section (default: a fixed date, so that files are
        reproducible).
    """
    if kind not in KINDS:
        raise InputError(f"kind: unknown IGES kind {kind!r}; expected one of {', '.join(KINDS)}")
    units = check_units(units)
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] not in (2, 3) or len(p) == 0:
        raise InputError(f"write_iges: expected points of shape (N, 2) or (N, 3), got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise InputError("write_iges: points contain NaN or infinite coordinates")
    p = p / UNITS_TO_MM[units]
    two_d = p.shape[1] == 2
    stamp = (timestamp or _dt.datetime(2000, 1, 1)).strftime("%Y%m%d.%H%M%S")
    flag, uname = _FLAGS[units]
    max_coord = float(np.max(np.abs(p))) if len(p) else 0.0
    g_tokens = ["1H,", "1H;", _hollerith(name), _hollerith(name), _hollerith("laserkit metro"),
                _hollerith("1.0"), "32", "38", "6", "308", "15", _hollerith(name), "1.",
                str(flag), _hollerith(uname), "1", "0.", _hollerith(stamp), "1.E-08",
                _real(max_coord), _hollerith(author), _hollerith("laserkit"), "11", "0",
                _hollerith(stamp)]
    g_lines = _pack(g_tokens, 72)

    entities: list[tuple[int, int, list[str]]] = []  # (type, form, parameter tokens)
    if kind == "points":
        z = np.zeros(len(p)) if two_d else p[:, 2]
        for (x, y), zz in zip(p[:, :2], z, strict=True):
            entities.append((116, 0, ["116", _real(x), _real(y), _real(zz), "0"]))
    else:
        form = (1 if two_d else 2) if kind == "copious" else (11 if two_d else 12)
        if two_d:
            toks = ["106", "1", str(len(p)), "0."] + [_real(v) for v in p.ravel()]
        else:
            toks = ["106", "2", str(len(p))] + [_real(v) for v in p.ravel()]
        entities.append((106, form, toks))

    d_lines: list[str] = []
    p_lines: list[str] = []
    for k, (etype, form, toks) in enumerate(entities):
        dseq = 2 * k + 1
        body = _pack(toks, 64)
        pstart = len(p_lines) + 1
        for line in body:
            p_lines.append(f"{line:<64} {dseq:>7}")
        fields1 = [etype, pstart, 0, 0, 0, 0, 0, 0]
        d_lines.append("".join(f"{v:>8}" for v in fields1) + "00000000")
        fields2 = [etype, 0, 0, len(body), form]
        d_lines.append("".join(f"{v:>8}" for v in fields2) + " " * 16 + f"{'':>8}{0:>8}")
    s_lines = [f"laserkit metro: {len(p)} points ({kind}), units {units}"]
    out = []
    for letter, lines in (("S", s_lines), ("G", g_lines), ("D", d_lines), ("P", p_lines)):
        for k, line in enumerate(lines, 1):
            out.append(f"{line:<72}{letter}{k:>7}")
    t = f"S{len(s_lines):>7}G{len(g_lines):>7}D{len(d_lines):>7}P{len(p_lines):>7}"
    out.append(f"{t:<72}T{1:>7}")
    return "\n".join(out) + "\n"


def write_iges(path: str | PathLike, points: ArrayLike, *, kind: str = "points",
               units: str = "mm", author: str = "metro") -> Path:
    """Write points (N, 2) or (N, 3) in mm as an IGES file (see :func:`iges_text`).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from metro.io import read_points
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "c.igs"
    >>> _ = write_iges(f, [[0.0, 0.0], [1.5, 2.0]], kind="copious")
    >>> read_points(f).points.tolist()
    [[0.0, 0.0], [1.5, 2.0]]
    """
    from metro.atomic import atomic_write

    path = Path(path)
    return atomic_write(path, iges_text(points, kind=kind, units=units, name=path.name,
                                        author=author))
