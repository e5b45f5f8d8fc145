"""LSCI against the NIST Algorithm Testing System 2-D circle reference fits.

The data sets are 3-D points in a plane parallel to a coordinate plane; the test
projects them with its own plane fit (SVD), checks that the normal is a coordinate
axis, and drops that coordinate. NIST states the reference fits are correct to all
digits given; the issue asks for 1e-6 mm, the fits agree to ~1e-9 mm, so the test
uses 1e-8 mm (centre and diameter) to catch any loss of precision well before 1e-6.
"""

from pathlib import Path

import numpy as np
import pytest

from metro.fit.circle import fit_circle

DATA = Path(__file__).resolve().parents[2] / "data" / "nist-circle2d"
SETS = sorted(p.stem for p in DATA.glob("*.ds"))


def _load(name):
    raw = (DATA / f"{name}.ds").read_text().split()
    n = int(raw[0])
    pts = np.array(raw[1:], dtype=float).reshape(n, 3)
    ref = np.array((DATA / f"{name}.fit").read_text().split(), dtype=float)
    return pts, ref[:3], ref[3:6], ref[6]


def _project(pts):
    """Plane fit by SVD; return the in-plane coordinates and the dropped axis."""
    centred = pts - pts.mean(axis=0)
    normal = np.linalg.svd(centred)[2][2]
    axis = int(np.argmax(np.abs(normal)))
    if len(pts) > 3:
        assert abs(abs(normal[axis]) - 1) < 1e-9, "plane is not parallel to a coordinate plane"
    keep = [i for i in range(3) if i != axis]
    return pts[:, keep], keep, axis


def test_all_28_sets_present():
    assert len(SETS) == 28


@pytest.mark.parametrize("name", SETS)
def test_lsci_matches_nist_reference(name):
    pts, centre, normal, diameter = _load(name)
    q, keep, axis = _project(pts)
    assert abs(abs(normal[axis]) - 1) < 1e-12  # the NIST normal is the dropped axis
    fit = fit_circle(q, method="lsci")
    np.testing.assert_allclose(fit.center_mm, centre[keep], rtol=0, atol=1e-8)
    assert abs(2 * fit.radius_mm - diameter) < 1e-8
