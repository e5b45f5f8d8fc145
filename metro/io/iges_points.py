"""Many point entities (116) read at once: the IGES files CMMs write, one entity per point.

:func:`_batch_points` reads the parameter lines of the plain point entities in blocks of
rows, with bytes and numpy operations over the fixed 64-column parameter fields instead of
one Python tokenisation per entity. It takes only the lines whose meaning is certain:

* the entity has one parameter line, no transformation matrix, use flag neither 01 nor 05;
* the line starts with ``116`` and the parameter delimiter, holds only number characters
  (digits, ``. + - e E``), delimiters and blanks; every field is non-blank; blanks only
  after a delimiter (before a number) or after the one record delimiter, the line's last
  non-blank character;
* at least three fields follow the entity type.

Each field of such a line is one number token, converted as :func:`float` converts it, so
the points equal what the entity-by-entity path reads (tested in ``tests/fuzz``). Every
other line, a block that fails to convert, and non-finite values are left to the careful
path of :func:`metro.io.iges.read_iges`, which reports them with the section and sequence
number.

References
----------
US PRO/IPO-100, Initial Graphics Exchange Specification 5.3 (1996), sections 2.2.4.3
(parameter data) and 4.21 (entity 116).
"""

from __future__ import annotations

import dataclasses
import gc
import warnings

import numpy as np
from numpy.typing import NDArray

from metro.io.cloud import EntityRecord
from metro.io.iges_directory import _Directory
from metro.io.iges_format import _Err, _PSection

#: Parameter lines converted per block (a block's temporaries stay a few MB).
BLOCK_ROWS = 1 << 16
#: Fewer candidates than this: the entity-by-entity path is as fast.
MIN_BATCH = 64
_NUMBER_CHARS = b"0123456789.+-eE"
# character classes of the parameter text: number, delimiter, record delimiter, blank, other
_NUM, _PD, _RD, _BLANK, _OTHER = b"01234"
# pairs of neighbouring classes a plain line may have (see the module docstring)
_PAIRS = {(_NUM, _NUM), (_NUM, _PD), (_NUM, _RD), (_PD, _NUM), (_PD, _BLANK), (_BLANK, _BLANK),
          (_BLANK, _NUM), (_RD, _BLANK)}
# ... as a table over two class bytes read as one little-endian uint16
_ALLOWED_PAIRS = np.zeros(1 << 16, dtype=bool)
for _a, _b in _PAIRS:
    _ALLOWED_PAIRS[_a | _b << 8] = True


def _classes(pd: str, rd: str) -> bytes | None:
    """The translation table of bytes to character classes; None when a delimiter is a
    number character or a blank (then no line is plain)."""
    p, r = pd.encode("latin-1"), rd.encode("latin-1")
    if len(p) != 1 or len(r) != 1 or p == r or p in _NUMBER_CHARS + b" " \
            or r in _NUMBER_CHARS + b" ":
        return None
    table = bytearray([_OTHER]) * 256
    for c in _NUMBER_CHARS:
        table[c] = _NUM
    table[ord(" ")] = _BLANK
    table[p[0]], table[r[0]] = _PD, _RD
    return bytes(table)


def _plain_rows(rows: NDArray[np.uint8], classes: bytes, pd: int
                ) -> tuple[NDArray[np.bool_], NDArray[np.int64]]:
    """Which rows (n, 64) are plain point lines, and the number of delimiters of each."""
    text = rows.tobytes().translate(classes)
    cls = np.frombuffer(text, dtype=np.uint8).reshape(rows.shape)
    ok = (rows[:, 0] == 49) & (rows[:, 1] == 49) & (rows[:, 2] == 54) & (rows[:, 3] == pd)
    # every pair of neighbours allowed: the pairs (0, 1), (2, 3) ... then (1, 2), (3, 4) ...
    even = np.frombuffer(text, dtype="<u2").reshape(len(rows), -1)
    odd = np.frombuffer(text[1:] + text[:1], dtype="<u2").reshape(len(rows), -1)[:, :-1]
    ok &= _ALLOWED_PAIRS[even].all(axis=1) & _ALLOWED_PAIRS[odd].all(axis=1)
    # one record delimiter, the last non-blank character (blanks pad the line after it)
    last = rows.shape[1] - 1 - np.argmax(cls[:, ::-1] != _BLANK, axis=1)
    ok &= (cls[np.arange(len(cls)), last] == _RD) & (np.count_nonzero(cls == _RD, axis=1) == 1)
    return ok, np.count_nonzero(cls == _PD, axis=1)


def _convert(rows: NDArray[np.uint8], n_delims: NDArray[np.int64], pd: str, rd: str
             ) -> NDArray[np.float64] | None:
    """x, y, z (n, 3) of plain rows; None when the block does not convert cleanly."""
    rows = rows.copy()
    rows[:, :4] = 32                           # "116" and its delimiter: known, not converted
    body = rows.tobytes().replace(rd.encode("latin-1"), pd.encode("latin-1")).rstrip(b" ")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            values = np.fromstring(body, dtype=float, sep=pd)
        except (ValueError, DeprecationWarning):
            return None
    counts = n_delims                          # the record delimiter ends the last field
    if len(values) != int(counts.sum()):
        return None
    if np.all(counts == 3):
        return values.reshape(-1, 3)
    first = np.cumsum(counts) - counts
    return values[first[:, None] + np.arange(3)]


def _batch_points(directory: _Directory, plines: _PSection, pd: str, rd: str
                  ) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """The entries (indices k, D sequence 2 k + 1) of the plain point entities and their
    x, y, z (model units); the other entries are read one by one."""
    none = np.zeros(0, dtype=np.int64), np.zeros((0, 3))
    classes = _classes(pd, rd)
    if classes is None:
        return none
    cand = np.flatnonzero((directory.type == 116) & (directory.xform == 0)
                          & (directory.use != 1) & (directory.use != 5)
                          & (directory.pcount == 1))
    if len(cand) < MIN_BATCH:
        return none
    taken, points = [], []
    for a in range(0, len(cand), BLOCK_ROWS):
        block = cand[a:a + BLOCK_ROWS]
        rows = plines.rows[directory.pptr[block] - 1, :64]
        ok, n_delims = _plain_rows(rows, classes, ord(pd))
        ok &= n_delims >= 3
        if not ok.any():
            continue
        xyz = _convert(rows[ok], n_delims[ok], pd, rd)
        if xyz is None:
            continue
        finite = np.isfinite(xyz).all(axis=1)
        taken.append(block[ok][finite])
        points.append(xyz[finite])
    if not taken:
        return none
    return np.concatenate(taken), np.concatenate(points)


_RECORD_FIELDS = ("entity_type", "form", "d_sequence", "n_points", "name")


def _point_records(seqs: list[int], forms: list[int]) -> list[EntityRecord]:
    """One EntityRecord per point entity read at once.

    Built as the dataclass's own ``__init__`` builds it (``object.__setattr__`` of each
    field, which a frozen dataclass's ``__init__`` calls), without the keyword call per
    record; a check at the first call falls back to the constructor should EntityRecord
    gain a field or a ``__post_init__``. The garbage collector is paused meanwhile: a
    million new records (which hold no reference cycles) would trigger collections that
    cost more than the records.
    """
    if tuple(f.name for f in dataclasses.fields(EntityRecord)) != _RECORD_FIELDS \
            or hasattr(EntityRecord, "__post_init__"):
        return [EntityRecord(entity_type=116, form=form, d_sequence=seq, n_points=1,
                             name="point") for seq, form in zip(seqs, forms, strict=True)]
    new, put = object.__new__, object.__setattr__
    out: list[EntityRecord] = []
    add = out.append
    enabled = gc.isenabled()
    gc.disable()
    try:
        for seq, form in zip(seqs, forms, strict=True):
            rec = new(EntityRecord)
            put(rec, "entity_type", 116)
            put(rec, "form", form)
            put(rec, "d_sequence", seq)
            put(rec, "n_points", 1)
            put(rec, "name", "point")
            add(rec)
    finally:
        if enabled:
            gc.enable()
    return out


def _assemble(batch_k: NDArray[np.int64], batch_xyz: NDArray[np.float64],
              batch_form: NDArray[np.int64],
              others: list[tuple[int, NDArray[np.float64], EntityRecord]]
              ) -> tuple[NDArray[np.float64], NDArray[np.int64], list[EntityRecord]]:
    """The points (n, 3), the entity of each point and the entities, in directory order, of
    the point entities read at once and the entities read one by one (entry, points, record).
    """
    batch = _point_records((2 * batch_k + 1).tolist(), batch_form.tolist())
    if not others:
        return batch_xyz, np.arange(len(batch_k), dtype=np.int64), batch
    keys = np.concatenate([batch_k, np.array([k for k, _, _ in others], dtype=np.int64)])
    order = np.argsort(keys, kind="stable")
    records = batch + [rec for _, _, rec in others]
    counts = np.concatenate([np.ones(len(batch_k), dtype=np.int64),
                             np.array([len(pts) for _, pts, _ in others], dtype=np.int64)])
    place = np.empty(len(order), dtype=np.int64)
    place[order] = np.arange(len(order))                  # where each entity goes
    counts_sorted = counts[order]
    start = np.cumsum(counts_sorted) - counts_sorted      # its first point
    p3 = np.empty((int(counts.sum()), 3))
    p3[start[place[:len(batch_k)]]] = batch_xyz
    for i, (_, pts, _) in enumerate(others):
        a = start[place[len(batch_k) + i]]
        p3[a:a + len(pts)] = pts
    cid = np.repeat(np.arange(len(order), dtype=np.int64), counts_sorted)
    return p3, cid, [records[i] for i in order.tolist()]


def _check_coordinates(p3: NDArray[np.float64], cid: NDArray[np.int64],
                       entities: list[EntityRecord], unit_mm: float | None, units: str | None,
                       err: _Err) -> None:
    """Refuse non-finite coordinates and those beyond +/-MAX_COORDINATE_MM (in mm), naming the
    first entity that has one."""
    from metro.io.cloud import UNITS_TO_MM
    from metro.io.csv import MAX_COORDINATE_MM

    mm = UNITS_TO_MM[units] if unit_mm is None else unit_mm
    with np.errstate(all="ignore"):
        bad = ~(np.abs(p3 * mm) <= MAX_COORDINATE_MM).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        rec = entities[int(cid[i])]
        v = p3[i][~(np.abs(p3[i] * mm) <= MAX_COORDINATE_MM)][0]
        what = "beyond" if np.isfinite(v * mm) else "not finite, or beyond"
        raise err("D", rec.d_sequence, f"entity {rec.entity_type} (D {rec.d_sequence}): "
                                       f"coordinate {v:g} {what} +/-{MAX_COORDINATE_MM:g} mm "
                                       "(metro.io.csv.MAX_COORDINATE_MM); not read")
