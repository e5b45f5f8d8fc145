"""The IGES reader on every IGES 5.x benchmark file (tests/data/iges, see SOURCE.md).

What each file gives (read, skipped) is stated here from the files' own D sections, and
the B-spline curves (entity 126) are checked against scipy's independent evaluation.
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import BSpline

from metro.io import read_points

DATA = Path(__file__).resolve().parents[2] / "data" / "iges"
FILES = sorted(DATA.glob("*.igs"))

# file -> (entity types read in order, skipped (code, D sequence) pairs)
ANN = "annotation-entity"
SKIP = "skipped-entity"
EXPECTED = {
    "100-000.igs": ([], [(SKIP, 1)]),
    "106-020.igs": ([116, 116], [(ANN, 5)]),
    "106-021.igs": ([], [(SKIP, 1), (ANN, 3)]),
    **{f"106-0{f}.igs": ([], [(ANN, 1)]) for f in range(31, 39)},
    "106-040.igs": ([116, 116], [(SKIP, 5), (SKIP, 7), (SKIP, 9), (SKIP, 11), (ANN, 13),
                                 (ANN, 15), (SKIP, 17)]),
    **{f"126-00{f}.igs": ([126], []) for f in range(6)},
    "f10620x.igs": ([], [(SKIP, 1), (SKIP, 3), (ANN, 5), (ANN, 7), (SKIP, 9), (SKIP, 11),
                         (SKIP, 13), (SKIP, 15), (SKIP, 17), (SKIP, 19)]),
    "f10640x.igs": ([], [(SKIP, d) for d in range(1, 41, 2)] + [(ANN, 41), (ANN, 43)]
                    + [(SKIP, 45), (SKIP, 47), (SKIP, 49)]),
    "f126x.igs": ([126, 116, 116, 116, 116, 116, 116, 106], [(SKIP, 1), (SKIP, 3), (SKIP, 5)]),
}


def test_every_file_is_covered():
    assert FILES, "benchmark files missing from tests/data/iges"
    assert {f.name for f in FILES} == set(EXPECTED)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_reads_what_it_should_and_lists_the_rest(path):
    cloud = read_points(path)          # nothing raises
    types, skipped = EXPECTED[path.name]
    assert [e.entity_type for e in cloud.entities] == types
    got = [(p.code, int(p.where.split()[1])) for p in cloud.skipped if p.where.startswith("D ")]
    assert got == skipped
    assert cloud.units == "inch" and cloud.units_source == "file"
    assert cloud.to_dict()["n_points"] == cloud.n_points


def _p_section_numbers(path):
    """Independent minimal parse: the P section's numbers (no Hollerith in these files)."""
    lines = [x for x in path.read_text().splitlines() if x[72] == "P"]
    text = "".join(x[:64] for x in lines).split(";")[0]
    return [float(v) for v in text.split(",")]


@pytest.mark.parametrize("path", [p for p in FILES if p.name.startswith("126-")],
                         ids=lambda p: p.name)
def test_bspline_files_match_scipy(path):
    v = _p_section_numbers(path)
    k, m = int(v[1]), int(v[2])
    nk = k + m + 2
    knots = np.array(v[7:7 + nk])
    w = np.array(v[7 + nk:8 + nk + k])
    cp = np.array(v[8 + nk + k:8 + nk + 4 * k + 3]).reshape(k + 1, 3)
    t0, t1 = v[8 + nk + 4 * k + 3:8 + nk + 4 * k + 5]
    t = np.linspace(t0, t1, 200)
    ref = BSpline(knots, cp * w[:, None], m)(t) / BSpline(knots, w, m)(t)[:, None]
    cloud = read_points(path, curve_points=200)
    # 1e-9 inch: rounding only (both evaluate the same spline)
    np.testing.assert_allclose(cloud.points_3d / 25.4, ref, rtol=0, atol=1e-9)


def test_f126x_control_points_are_the_116_points():
    cloud = read_points(DATA / "f126x.igs")
    pts = cloud.points_3d / 25.4
    spline = pts[cloud.curve_ids == 0]
    ctrl = pts[np.isin(cloud.curve_ids, range(1, 7))]
    # inch -> mm -> inch costs at most a few ulps
    np.testing.assert_allclose(ctrl, [[-178, 109, 0], [-166, 128, 0], [-144, 109, 0],
                                      [-109, 112, 0], [-106, 134, 0], [-119, 138, 0]],
                               rtol=1e-15, atol=0)
    # a clamped spline starts and ends at its first and last control points
    np.testing.assert_allclose(spline[[0, -1]], ctrl[[0, -1]], atol=1e-9)
