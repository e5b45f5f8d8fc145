"""IGES files with one entity 116 per point (issue #15 item 10): the points read at once
(metro.io.iges_points), the D-section integers read eight bytes at a time, the memory of a
large read, the byte cap of IGES files."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

import metro.io
from metro.errors import InputError
from metro.io import iges as iges_module
from metro.io import iges_points
from metro.io.iges import read_iges
from metro.io.iges_format import _field_ints, _parse_ints
from metro.io.iges_write import write_iges
from tests.metro.io.test_iges import _global, _iges


@pytest.fixture
def batched(monkeypatch):
    """How many entries each read took at once."""
    counts: list[int] = []
    real = iges_points._batch_points

    def spy(*args):
        out = real(*args)
        counts.append(len(out[0]))
        return out

    monkeypatch.setattr(iges_module, "_batch_points", spy)
    return counts


def _write(tmp_path, text):
    path = tmp_path / "t.igs"
    path.write_text(text)
    return path


def _expected(token: str) -> float:
    # independent of the reader: Python's float of the token, a D exponent read as E
    return float(token.strip().replace("D", "E").replace("d", "e"))


STYLES = ["{:.6f}", "{!r}", "{:.3E}", "{:.2e}", " {:.4f}", "{:.0f}.", "{:.5f}"]


def test_many_points_in_every_style_read_exactly(tmp_path, batched):
    rng = np.random.default_rng(1234)
    values = rng.uniform(-500, 500, size=(300, 3)).tolist()
    rows, expected = [], []
    for k, v in enumerate(values):
        tokens = [STYLES[(k + j) % len(STYLES)].format(x) for j, x in enumerate(v)]
        extra = ["", ",0", ";  a comment"][k % 3]       # display pointer, text after ";"
        rows.append((116, 0, ",".join(tokens) + extra, 0))
        expected.append([_expected(t) for t in tokens])
    rows[7] = (116, 0, "1.5D-3,2.d1, 3.", 0)               # D exponents: one by one
    expected[7] = [1.5e-3, 20.0, 3.0]
    cloud = read_iges(_write(tmp_path, _iges(rows)))
    np.testing.assert_array_equal(cloud.points_3d, np.array(expected))   # bit for bit
    assert cloud.curve_ids.tolist() == list(range(300))
    assert [e.d_sequence for e in cloud.entities] == list(range(1, 600, 2))
    # read at once: all but the 100 lines with text after ";" and the D exponents (row 7)
    assert batched == [199]


def test_point_entities_mixed_with_others_keep_the_directory_order(tmp_path, batched):
    pts = [(116, 0, f"{k}.,{-k}.,0.5", 0) for k in range(80)]
    shift = "1.,0.,0.,100.,0.,1.,0.,0.,0.,0.,1.,0."
    ents = pts[:30] + [(110, 0, "29.,-29.,0.5,0.,0.,0.", 0),
                       (106, 2, "2,2,1.,2.,3.,4.,5.,6.", 0)] + pts[30:60] \
        + [(124, 0, shift, 0), (116, 0, "1.,1.,1.", 2 * 62 + 1)] + pts[60:]
    cloud = read_iges(_write(tmp_path, _iges(ents)))
    assert batched == [80]
    # the line starts where the last point read at once is: its start point is dropped
    want = [[k, -k, 0.5] for k in range(30)] + [[0, 0, 0]] + [[1, 2, 3], [4, 5, 6]] \
        + [[k, -k, 0.5] for k in range(30, 60)] + [[101, 1, 1]] \
        + [[k, -k, 0.5] for k in range(60, 80)]
    assert cloud.points_3d.tolist() == want
    assert [e.entity_type for e in cloud.entities][28:34] == [116, 116, 110, 106, 116, 116]
    assert [e.n_points for e in cloud.entities][29:32] == [1, 1, 2]
    assert [e.d_sequence for e in cloud.entities][60:63] == [121, 123, 127]   # 124: D 125
    ids = cloud.curve_ids.tolist()
    assert ids[:34] == list(range(31)) + [31, 31, 32] and ids[-1] == len(cloud.entities) - 1


def test_custom_delimiters_and_bad_values_among_many_points(tmp_path, batched):
    pts = [(116, 0, f"{k}.5/2./-{k}.", 0) for k in range(100)]
    cloud = read_iges(_write(tmp_path, _iges(pts, gtext=_global("/", "#"), pd="/", rd="#")))
    assert batched == [100]
    assert cloud.points_3d[:, 0].tolist() == [k + 0.5 for k in range(100)]
    for bad, message in [("1e400/2./3.", "not a number: '1e400'"),
                         ("1. 5/2./3.", "not a number: '1. 5'"),
                         ("1./2.", "needs 3 values from parameter 2, got 2")]:
        pts[70] = (116, 0, bad, 0)
        with pytest.raises(InputError, match=f"P section sequence 71: entity 116 \\(D 141\\)"
                                             f".*{message}"):
            read_iges(_write(tmp_path, _iges(pts, gtext=_global("/", "#"), pd="/", rd="#")))


def _reference(row: bytes, *, signed: bool) -> tuple[int, bool]:
    """Value and validity of a fixed-column integer, byte by byte."""
    digits = [c - 48 if 48 <= c <= 57 else 0 for c in row]
    value = int("".join(map(str, digits)))
    allowed = set(b"0123456789 -") if signed else set(b"0123456789 ")
    valid = all(c in allowed for c in row)
    if signed:
        valid &= row.count(b"-") <= 1
        value = -value if b"-" in row else value
    else:
        valid &= any(48 <= c <= 57 for c in row)
    return value, valid


@pytest.mark.parametrize("stride", [8, 81, 162])
def test_fixed_column_integers_match_a_byte_by_byte_reading(stride):
    rng = np.random.default_rng(stride)
    alphabet = np.frombuffer(b"0123456789       --x+\xff.", dtype=np.uint8)
    flat = rng.choice(alphabet, size=(4000, stride)).astype(np.uint8)
    flat[::3, :8] = np.frombuffer(b"       1", np.uint8)       # and plenty of valid ones
    flat[1::3, :8] = np.frombuffer(b"12345678", np.uint8)
    flat[2::9, :8] = np.frombuffer(b"  -99999", np.uint8)
    block = flat[:, :8]                                        # rows `stride` bytes apart
    values, valid = _field_ints(block)
    plain, plain_ok = _parse_ints(block)
    after, after_ok = _parse_ints(block, skip=1)
    for k, row in enumerate(block.tobytes()[i:i + 8] for i in range(0, 8 * len(block), 8)):
        v, ok = _reference(row, signed=True)
        assert bool(valid[k]) == ok and (not ok or values[k] == v), row
        assert (int(plain[k]), bool(plain_ok[k])) == _reference(row, signed=False), row
        assert (int(after[k]), bool(after_ok[k])) == _reference(row[1:], signed=False), row


def test_large_point_file_memory_is_a_small_multiple_of_the_file(tmp_path):
    # 20 000 points, 4.9 MB: the peak was 13.8x the file before the points were read at
    # once (a dict per directory entry, a tuple per line, a string per field); now 2.7x
    rng = np.random.default_rng(7)
    pts = np.round(rng.uniform(-50, 50, size=(20_000, 3)), 6)
    path = tmp_path / "cmm.igs"
    write_iges(path, pts, kind="points")
    tracemalloc.start()
    try:
        cloud = read_iges(path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    np.testing.assert_array_equal(cloud.points_3d, pts)
    assert peak < 4 * path.stat().st_size, peak / path.stat().st_size


def test_iges_byte_cap_is_its_own(tmp_path, monkeypatch):
    # a two-million-point CMM file (three 81-byte lines per point, as written) is within it
    assert iges_module.MAX_IGES_BYTES >= 2_000_000 * 3 * 81
    path = _write(tmp_path, _iges([(116, 0, "0.,0.,0.", 0)] * 70))
    monkeypatch.setattr(metro.io, "MAX_CSV_BYTES", 100)     # the CSV cap: not for IGES
    assert read_iges(path).n_points == 70
    monkeypatch.setattr(iges_module, "MAX_IGES_BYTES", 1000)
    with pytest.raises(InputError, match="t.igs: [0-9]+ bytes, more than the limit of "
                                         "1000 bytes; not read"):
        read_iges(path)
