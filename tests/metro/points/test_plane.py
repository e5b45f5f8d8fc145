"""Plane fit and projection: known planes, NIST planes parallel to coordinate planes."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.io import read_points
from metro.points.plane import fit_plane, named_plane, project_to_plane

NIST = Path("/work/shared/data/nist-circle2d")


def _frame(normal):
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    a = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    return n, u, np.cross(n, u)


@settings(max_examples=30, deadline=None)
@given(st.tuples(*[st.floats(-1, 1) for _ in range(3)]).filter(
    lambda v: np.linalg.norm(v) > 0.1), st.floats(-500, 500), st.floats(1e-4, 0.1))
def test_symmetric_noise_keeps_the_true_plane(normal, offset, d):
    # pairs of points at +d and -d along the normal over the same in-plane point: the
    # least-squares plane is exactly the true one, flatness 2d, rms d (closed form)
    n, u, v = _frame(normal)
    rng = np.random.default_rng(1234)
    uv = rng.uniform(-50, 50, size=(40, 2))
    base = offset * n + uv[:, :1] * u + uv[:, 1:] * v
    pts = np.vstack([base + d * n, base - d * n])
    fit = fit_plane(pts)
    assert min(np.linalg.norm(fit.normal - n), np.linalg.norm(fit.normal + n)) < 1e-9
    assert fit.flatness_um == pytest.approx(2e3 * d, rel=1e-6, abs=1e-6)
    assert fit.rms_um == pytest.approx(1e3 * d, rel=1e-6, abs=1e-6)
    # projection is an isometry in the plane: pairwise distances of base points kept
    uv2 = fit.to_2d(base)
    dist = np.linalg.norm(uv2[:, None] - uv2[None], axis=-1)
    true = np.linalg.norm(uv[:, None] - uv[None], axis=-1)
    np.testing.assert_allclose(dist, true, atol=1e-9)
    np.testing.assert_allclose(fit.to_3d(uv2), base, atol=1e-9)
    assert np.allclose(np.cross(fit.u_axis, fit.v_axis), fit.normal)


def test_near_xy_plane_keeps_xy_orientation():
    t = np.linspace(0, 2 * np.pi, 50, endpoint=False)
    pts = np.column_stack([22 * np.cos(t), 22 * np.sin(t), 3 + 1e-3 * np.cos(t)])
    uv, fit = project_to_plane(pts)
    assert fit.name == "best" and fit.normal[2] > 0.999
    # a counter-clockwise circle stays counter-clockwise (positive signed area)
    area = 0.5 * np.sum(uv[:, 0] * np.roll(uv[:, 1], -1) - np.roll(uv[:, 0], -1) * uv[:, 1])
    assert area > 0
    assert fit.tilt_deg == pytest.approx(np.degrees(np.arctan(1e-3 / 22)), rel=1e-6)


@pytest.mark.parametrize(("name", "cols"), [("xy", (0, 1)), ("yz", (1, 2)), ("zx", (2, 0)),
                                            ("xz", (0, 2))])
def test_named_planes_take_the_coordinates(name, cols):
    pts = np.random.default_rng(5).normal(size=(10, 3))
    uv, fit = project_to_plane(pts, plane=name)
    np.testing.assert_array_equal(uv[:, 0], pts[:, cols[0]])
    np.testing.assert_array_equal(uv[:, 1], pts[:, cols[1]])
    assert fit.method == "named"


def test_errors():
    with pytest.raises(InputError, match="expected one of best, xy, yz, zx, xz"):
        project_to_plane(np.zeros((3, 3)), plane="uv")
    with pytest.raises(InputError, match="expected one of"):
        named_plane("ab", np.zeros((3, 3)))
    with pytest.raises(InputError, match="fewer than 3 points"):
        fit_plane(np.zeros((2, 3)))
    with pytest.raises(InputError, match="collinear"):
        fit_plane([[0, 0, 0], [1, 1, 1], [2, 2, 2.0]])
    with pytest.raises(InputError, match="shape"):
        fit_plane(np.zeros((4, 2)))


@pytest.mark.skipif(not NIST.is_dir(), reason="NIST circle data not available")
@pytest.mark.parametrize("ds", sorted(NIST.glob("*.ds")) if NIST.is_dir() else [],
                         ids=lambda p: p.stem)
def test_nist_point_sets_lie_on_their_coordinate_plane(ds):
    cloud = read_points(ds)
    fit_normal = np.loadtxt(ds.with_suffix(".fit"))[3:6]
    axis = int(np.argmax(np.abs(fit_normal)))
    assert cloud.plane.name == {0: "yz", 1: "zx", 2: "xy"}[axis]
    assert cloud.plane.flatness_um == 0.0
    # the in-plane coordinates are the file's own coordinates, unchanged
    others = {0: (1, 2), 1: (2, 0), 2: (0, 1)}[axis]
    np.testing.assert_array_equal(cloud.points, cloud.points_3d[:, others])
    n_declared = int(ds.read_text().split()[0])
    assert cloud.n_points == n_declared and cloud.skipped == ()
