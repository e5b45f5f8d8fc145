"""The real DXF corpus (tests/data/dxf, MANIFEST.toml): nesting against an independent reader.

For every file the manifest records what ``read_dxf`` gives (or the one-line error) and what
the reference reader of :mod:`dxf_reference` gives. Files marked ``agree`` are checked against
the reference computed here: part and hole counts exactly, g within 0.2 % relative and cut
length within 0.1 % (the reference flattens curves at 0.002 mm without the exact arc areas, which
loses about (2/3) tol / r of a circle's area, < 0.1 % for r >= 1.4 mm). The others are
pinned to their recorded numbers (1e-6 relative) so that any change shows up.
"""

from __future__ import annotations

import hashlib
import sys
import tomllib
from pathlib import Path

import pytest

from nesting.errors import InputError
from nesting.read.dxf import read_dxf
from nesting.utilisation import utilisation

HERE = Path(__file__).parent
DATA = HERE.parents[1] / "data" / "dxf"
MANIFEST = tomllib.loads((DATA / "MANIFEST.toml").read_text())["file"]
FACTOR = {"inch": 25.4, "m": 1000.0, "cm": 10.0}


def _options(entry):
    sheet = tuple(float(v) for v in entry["sheet"]) if "sheet" in entry else None
    return {"units": entry.get("units"), "sheet_size": sheet}


@pytest.mark.parametrize("entry", MANIFEST, ids=[e["file"] for e in MANIFEST])
def test_corpus_file(entry):
    path = DATA / entry["file"]
    assert hashlib.sha256(path.read_bytes()).hexdigest() == entry["sha256"]
    opts = _options(entry)
    if "nesting_error" in entry:
        with pytest.raises(InputError) as info:
            read_dxf(path, **opts)
        assert str(info.value) == f"{path}: {entry['nesting_error']}"
        assert "\n" not in str(info.value)
        return
    plan = read_dxf(path, **opts)
    u = utilisation(plan, remnant=False)
    assert (u.part_count, u.hole_count) == (entry["nesting_parts"], entry["nesting_holes"])
    assert u.utilisation * 100 == pytest.approx(entry["nesting_g_percent"], rel=1e-6, abs=1e-4)
    assert u.cut_length_mm == pytest.approx(entry["nesting_cut_mm"], rel=1e-6, abs=0.01)
    if entry["verdict"] != "agree":
        return
    sys.path.insert(0, str(HERE))
    try:
        from dxf_reference import reference
    finally:
        sys.path.remove(str(HERE))
    factor = FACTOR.get(plan.source_units, 1.0)
    r = reference(str(path), factor=factor, sheet_size=opts["sheet_size"])
    assert (u.part_count, u.hole_count) == (r.parts, r.holes)
    assert u.utilisation == pytest.approx(r.utilisation, rel=2e-3)
    assert u.cut_length_mm == pytest.approx(r.cut_length_mm, rel=1e-3)


def test_corpus_is_large_enough_and_licensed():
    assert len(MANIFEST) >= 20
    for e in MANIFEST:
        assert e["checked_in"] and e["licence"] in {"MIT", "GPL-3.0-or-later"}
        assert (DATA / e["file"]).exists()
