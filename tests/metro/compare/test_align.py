"""Rigid point-to-curve alignment (metro.compare.align) against known transforms and exact
geometry."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.compare.align import align_rigid, closest_on_polyline
from metro.errors import InputError


def _rot(deg):
    t = np.radians(deg)
    return np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])


def _l_path(step=0.05):
    """An L: (0,0) -> (20,0) -> (20,15), densely sampled (a corner: fixes all 3 dof)."""
    s1 = np.arange(0, 20, step)
    s2 = np.arange(0, 15 + step / 2, step)
    return np.r_[np.c_[s1, 0 * s1], np.c_[20 + 0 * s2, s2]]


def _circle(r=22.0, n=720, c=(0.0, 0.0)):
    t = 2 * np.pi * np.arange(n) / n
    return np.c_[c[0] + r * np.cos(t), c[1] + r * np.sin(t)]


def test_closest_on_polyline_exact_distances():
    square = np.array([[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]], float)
    pts = np.array([[5, -2], [12, 5], [5, 9], [-1, -1]], float)
    cp = closest_on_polyline(pts, square)
    # exact: foot points on the edges (and the corner for (-1, -1))
    np.testing.assert_allclose(cp.point_mm, [[5, 0], [10, 5], [5, 10], [0, 0]], atol=1e-12)
    np.testing.assert_allclose(np.abs(cp.distance_mm), [2, 2, 1, np.sqrt(2)], atol=1e-12)
    # the square runs counter-clockwise: left normal points inside, outside points negative
    assert cp.distance_mm[0] < 0 and cp.distance_mm[1] < 0 and cp.distance_mm[2] > 0


def test_recovers_known_transform_with_noise():
    rng = np.random.default_rng(1234)
    path = _l_path()
    truth_rot, truth_t = 1.5, np.array([0.3, -0.2])
    sample = path[::4]
    # measured = inverse transform of the path points, plus 1 µm normal-ish noise
    measured = (sample - truth_t) @ _rot(truth_rot) + rng.normal(0, 1e-3, sample.shape)
    a = align_rigid(measured, path)
    # standard errors with 1 µm noise on ~190 points per leg: translation ~0.1 µm, rotation
    # ~1e-4 deg; tolerances 10x that
    assert a.rotation_determined
    assert a.rotation_deg == pytest.approx(truth_rot, abs=2e-3)
    np.testing.assert_allclose(a.translation_mm, truth_t, atol=1e-3)
    assert a.rms_um == pytest.approx(1.0, rel=0.3)   # noise RMS (1 µm per axis)
    np.testing.assert_allclose(a.apply(measured), sample, atol=6e-3)


def test_trims_stray_points():
    rng = np.random.default_rng(7)
    path = _l_path()
    measured = path[::5] + [0.1, 0.05]
    stray = rng.uniform([5, 5], [15, 12], size=(8, 2))      # inside the L, mm away
    a = align_rigid(np.r_[measured, stray], path)
    assert a.n_used == len(measured)
    np.testing.assert_allclose(a.translation_mm, [-0.1, -0.05], atol=1e-9)
    assert abs(a.rotation_deg) < 1e-7


def test_circle_rotation_is_held_and_translation_recovered():
    path = _circle()
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    # an ellipse of 5 µm on the 45 degree diagonal, measured off-centre by (0.02, -0.01)
    r = 22 + 0.005 * np.cos(2 * (t - np.pi / 4))
    measured = np.c_[r * np.cos(t), r * np.sin(t)] + [0.02, -0.01]
    a = align_rigid(measured, path)
    assert not a.rotation_determined and a.rotation_deg == 0.0
    # the ellipse is centro-symmetric: the LSQ translation is the offset (the polygon's
    # chord sag, R (1 - cos(pi/720)) ~ 0.2 µm, shifts nothing by symmetry)
    np.testing.assert_allclose(a.translation_mm, [-0.02, 0.01], atol=1e-7)


def test_nominal_keeps_coordinates():
    path = _l_path()
    measured = path[10:300:3] + [0.0, 0.004]     # leg 1 only, 4 µm above it
    a = align_rigid(measured, path, method="nominal")
    assert a.rotation_deg == 0.0 and a.translation_mm.tolist() == [0.0, 0.0]
    assert a.rms_um == pytest.approx(4.0, abs=1e-9)
    assert a.to_dict()["method"] == "nominal"


def test_unknown_method_lists_valid_ones():
    with pytest.raises(InputError, match="best-fit, nominal"):
        align_rigid(_l_path()[::10], _l_path(), method="icp")


def test_path_of_one_point_is_refused():
    with pytest.raises(InputError, match="coincide"):
        closest_on_polyline([[0, 0]], [[1, 1], [1, 1]])


@settings(max_examples=15, deadline=None)
@given(rot=st.floats(-3, 3), tx=st.floats(-0.5, 0.5), ty=st.floats(-0.5, 0.5))
def test_exact_recovery_invariant(rot, tx, ty):
    """Noise-free: any small rigid motion of points on the path is undone exactly."""
    path = _l_path(step=0.1)
    sample = path[::3]
    measured = (sample - [tx, ty]) @ _rot(rot)
    a = align_rigid(measured, path)
    assert a.rotation_deg == pytest.approx(rot, abs=1e-6)
    np.testing.assert_allclose(a.translation_mm, [tx, ty], atol=1e-6)
