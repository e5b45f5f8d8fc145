"""Ordering contour points: angle about the centroid (closed), nearest-neighbour chain (open)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.points.order import order_points


def _is_cyclic_shift(seq, n):
    seq = np.asarray(seq)
    k = int(np.flatnonzero(seq == 0)[0])
    return np.array_equal(np.roll(seq, -k), np.arange(n))


def test_closed_circle_is_ordered_counter_clockwise():
    rng = np.random.default_rng(1234)
    t = np.sort(rng.uniform(0, 2 * np.pi, 200))
    pts = np.column_stack([5 + 22 * np.cos(t), -3 + 22 * np.sin(t)])
    perm = rng.permutation(200)
    o = order_points(pts[perm])
    assert o.closed and o.method == "angle"
    assert _is_cyclic_shift(perm[o.index], 200)


@pytest.mark.parametrize("span_deg", [90, 180, 270, 330])
def test_open_arc_is_chained_end_to_end(span_deg):
    rng = np.random.default_rng(span_deg)
    t = np.linspace(0, np.radians(span_deg), 150)
    pts = np.column_stack([22 * np.cos(t), 22 * np.sin(t)]) + rng.normal(0, 1e-3, (150, 2))
    perm = rng.permutation(150)
    o = order_points(pts[perm])
    assert not o.closed and o.method == "chain"
    seq = perm[o.index]
    assert np.array_equal(seq, np.arange(150)) or np.array_equal(seq, np.arange(150)[::-1])


def test_corner_polyline_is_chained():
    s = np.linspace(0, 8, 81)
    pts = np.vstack([np.column_stack([8 - s, 0 * s]), np.column_stack([0 * s, s])[1:]])
    perm = np.random.default_rng(3).permutation(len(pts))
    o = order_points(pts[perm])
    seq = perm[o.index]
    assert not o.closed
    ramp = np.arange(len(pts))
    assert np.array_equal(seq, ramp) or np.array_equal(seq, ramp[::-1])


@settings(max_examples=25, deadline=None)
@given(st.floats(-np.pi, np.pi), st.floats(-1e3, 1e3), st.floats(-1e3, 1e3))
def test_order_invariant_under_rotation_and_translation(angle, dx, dy):
    rng = np.random.default_rng(7)
    t = np.sort(rng.uniform(0, 2 * np.pi, 60))
    pts = np.column_stack([10 * np.cos(t), 6 * np.sin(t)])   # an ellipse
    c, s = np.cos(angle), np.sin(angle)
    moved = pts @ np.array([[c, s], [-s, c]]) + [dx, dy]
    a = order_points(pts).index
    b = order_points(moved).index
    k = int(np.flatnonzero(b == a[0])[0])
    assert np.array_equal(np.roll(b, -k), a)


def test_forced_closed_and_errors():
    t = np.linspace(0, np.pi, 20)
    pts = np.column_stack([np.cos(t), np.sin(t)])
    assert order_points(pts, closed=True).method == "angle"
    with pytest.raises(InputError, match="expected one of auto, angle, chain"):
        order_points(pts, method="tsp")
    with pytest.raises(InputError, match="fewer than 3 points"):
        order_points(pts[:2])
    with pytest.raises(InputError, match="shape"):
        order_points(np.zeros((5, 3)))


def test_closed_l_shape_is_chained_not_zigzagged():
    # an L-shaped outline: not star-shaped about its centroid
    corners = np.array([[0, 0], [20, 0], [20, 5], [5, 5], [5, 20], [0, 20], [0, 0]], float)
    pts = np.vstack([np.linspace(a, b, 60, endpoint=False)
                     for a, b in zip(corners[:-1], corners[1:], strict=True)])
    perm = np.random.default_rng(5).permutation(len(pts))
    o = order_points(pts[perm], closed=True)
    q = pts[perm][o.index]
    steps = np.linalg.norm(q - np.roll(q, 1, axis=0), axis=1)
    assert o.method == "chain" and steps.max() < 0.5    # every step to a neighbour
