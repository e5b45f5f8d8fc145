"""The IGES directory: D-section entries read and checked against the P and T sections.

:func:`_check_counts` compares the T section's S, G, D, P counts with the lines the file
has; :func:`_directory` reads the two-line directory entries (entity type, parameter
pointer and line count, transformation pointer, form, use flag), checks them against the
P section and each P line's pointer back at its entry, and returns them as a
:class:`_Directory` of arrays (one row per entry: files with millions of entries hold no
Python object per entry). :data:`ENTITY_NAMES` names the entity types. Used by
:func:`metro.io.iges.read_iges`; errors name the section and sequence number.

References
----------
US PRO/IPO-100, Initial Graphics Exchange Specification 5.3 (1996), sections 2.2.4-2.2.6.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from metro.io.iges_format import _Err, _field_ints, _PSection

__all__ = ["ENTITY_NAMES"]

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


def _check_counts(sections: dict[str, list[tuple[int, str]]], sizes: dict[str, int],
                  err: _Err) -> None:
    """The T section's S, G, D, P counts must equal the lines of each section."""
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


class _Directory:
    """The directory entries as arrays; entry ``k`` has the D sequence number ``2 k + 1``.

    ``directory[seq]`` gives one entry as a dict (``type``, ``pptr``, ``pcount``, ``form``,
    ``xform``, ``use`` as two digits, e.g. ``"01"``); ``seq in directory`` is True for the
    sequence number of an entry's first line.
    """

    def __init__(self, fields: dict[str, NDArray[np.int64]]) -> None:
        self.type = fields["type"]
        self.pptr = fields["pptr"]
        self.pcount = fields["pcount"]
        self.form = fields["form"]
        self.xform = fields["xform"]
        self.use = (fields["status"] // 100) % 100

    def __len__(self) -> int:
        return len(self.type)

    def __contains__(self, seq: object) -> bool:
        return isinstance(seq, int) and seq % 2 == 1 and 1 <= seq < 2 * len(self)

    def __getitem__(self, seq: int) -> dict:
        if seq not in self:
            raise KeyError(seq)
        k = (seq - 1) // 2
        return {"type": int(self.type[k]), "pptr": int(self.pptr[k]),
                "pcount": int(self.pcount[k]), "form": int(self.form[k]),
                "xform": int(self.xform[k]), "use": f"{int(self.use[k]):02d}"}


def _directory(d_rows: NDArray[np.uint8], plines: _PSection, err: _Err) -> _Directory:
    """The directory entries (a :class:`_Directory`), checked."""
    line1, line2 = d_rows[0::2], d_rows[1::2]
    fields = {}
    for field_name, rows, j in (("type", line1, 0), ("pptr", line1, 1), ("xform", line1, 6),
                                ("status", line1, 8), ("type2", line2, 0), ("pcount", line2, 3),
                                ("form", line2, 4)):
        values, ok = _field_ints(rows[:, 8 * j:8 * j + 8])
        if not np.all(ok):
            k = int(np.flatnonzero(~ok)[0])
            text = rows[k, 8 * j:8 * j + 8].tobytes().decode("latin-1").strip()
            raise err("D", 2 * k + 1 + (rows is line2), f"directory entry field {j + 1} "
                                                         f"{text!r} is not an integer")
        fields[field_name] = values
    differ = np.flatnonzero(fields["type"] != fields["type2"])
    if len(differ):
        k = int(differ[0])
        raise err("D", 2 * k + 2, f"entity type {fields['type2'][k]} differs from "
                                  f"{fields['type'][k]} on line {2 * k + 1}")
    outside = np.flatnonzero((fields["pptr"] < 1) | (fields["pptr"] + np.maximum(
        fields["pcount"], 1) - 1 > len(plines)))
    if len(outside):
        k = int(outside[0])
        raise err("D", 2 * k + 1, f"parameter data pointer {fields['pptr'][k]} with "
                                  f"{fields['pcount'][k]} lines lies outside the P section "
                                  f"({len(plines)} lines)")
    # every P line must point back at the directory entry that owns it
    owner = np.zeros(len(plines), dtype=np.int64)
    count = np.maximum(fields["pcount"], 0)
    starts = np.repeat(fields["pptr"] - 1, count)
    first = np.repeat(np.cumsum(count) - count, count)
    lines = starts + np.arange(len(starts)) - first     # each entry's P lines, vectorised
    owner[lines] = np.repeat(2 * np.arange(len(count)) + 1, count)  # later entries win
    back, back_ok = plines.back_pointers(0, len(plines))
    wrong = np.flatnonzero((owner > 0) & ((back != owner) | ~back_ok))
    if len(wrong):
        j = int(wrong[0])
        shown = str(int(back[j])) if back_ok[j] else "?"
        raise err("P", j + 1, f"belongs to D {shown}, expected D {owner[j]} "
                              "(inconsistent D-entry pointer)")
    return _Directory(fields)
