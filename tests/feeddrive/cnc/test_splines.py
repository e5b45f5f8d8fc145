"""G5 / G5.1 splines against the closed form of the Bezier curves they are.

The reference is the Bernstein form, written here from its definition (not the reader's de
Casteljau subdivision): B(t) = sum_k C(n, k) (1 - t)^(n - k) t^k P_k, with the control points
of the LinuxCNC manual ("G5 Cubic spline": the start, start + (I, J), end + (P, Q), the end;
"G5.1 Quadratic spline": the start, start + (I, J), the end). The refusals are those of
LinuxCNC's rs274 (its messages quoted in each case).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.spline_words import SPLINE_TOLERANCE_MM
from feeddrive.errors import InputError

HEAD = "G21 G90 G17 F1000 M3 S1\nG0 X{x0} Y{y0}\n"


def bernstein(points, t):
    n = len(points) - 1
    t = np.asarray(t, dtype=float)[:, None]
    return sum(math.comb(n, k) * (1 - t) ** (n - k) * t ** k * np.asarray(points[k])
               for k in range(n + 1))


def point_at(points, t, v):
    """Squared distance of B(t) from v (the Bernstein form, in floats)."""
    n = len(points) - 1
    x = sum(math.comb(n, k) * (1 - t) ** (n - k) * t ** k * points[k][0] for k in range(n + 1))
    y = sum(math.comb(n, k) * (1 - t) ** (n - k) * t ** k * points[k][1] for k in range(n + 1))
    return (x - v[0]) ** 2 + (y - v[1]) ** 2


def polyline(program):
    moves = [m for m in program.moves if not m.rapid]
    pts = [moves[0].segment.start_mm] + [m.segment.end_mm for m in moves]
    return np.asarray(pts)


def distance_to_polyline(q, pts):
    a, b = pts[:-1], pts[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", q[None, :] - a, ab) / np.einsum("ij,ij->i", ab, ab),
                0, 1)
    return float(np.min(np.hypot(*(a + t[:, None] * ab - q).T)))


def check_curve(program, points):
    pts = polyline(program)
    assert pts[0] == pytest.approx(points[0], abs=1e-12)
    assert pts[-1] == pytest.approx(points[-1], abs=1e-12)
    # every vertex is on the curve (60 of them, evenly picked): at its parameter, found by
    # a dense search and refined by a ternary search of the squared distance; the vertices
    # follow the curve's parameter, so each is searched after the one before (a looping
    # curve passes near a vertex at another parameter too)
    ts = np.linspace(0, 1, 20001)
    dense = bernstein(points, ts)
    k_prev = 0
    for v in pts[1:-1][::max(1, len(pts) // 60)]:
        d = np.hypot(*(dense[k_prev:] - v).T)
        # every local minimum of the distance near v: a curve that folds back passes near
        # a vertex twice, and the grid may favour the wrong pass
        inner = (d[1:-1] <= d[:-2]) & (d[1:-1] <= d[2:])
        cand = [0] + list(np.nonzero(inner)[0] + 1) + [len(d) - 1]
        cand = [c for c in cand if d[c] <= d.min() + 1e-2]
        best = (math.inf, 0)
        for c in cand:  # in the curve's order: the first on which v lies is its place
            if best[0] < 1e-9:
                break
            k = k_prev + c
            lo, hi = ts[max(k - 1, 0)], ts[min(k + 1, len(ts) - 1)]
            for _ in range(120):
                a, b = lo + (hi - lo) / 3, hi - (hi - lo) / 3
                if point_at(points, a, v) < point_at(points, b, v):
                    hi = b
                else:
                    lo = a
            best = min(best, (math.sqrt(point_at(points, lo, v)), k))
        assert best[0] < 1e-9, v
        k_prev = max(best[1] - 1, 0)
    # and the curve is within the tolerance of the lines
    worst = max(distance_to_polyline(q, pts) for q in dense[::50])
    assert worst <= SPLINE_TOLERANCE_MM * (1 + 1e-9)
    return pts


def test_g5_is_the_cubic_bezier_of_its_control_points():
    p = parse_gcode(HEAD.format(x0=1, y0=2) + "G5 X11 Y12 I5 J0 P0 Q-5\nM2\n")
    points = [(1, 2), (6, 2), (11, 7), (11, 12)]
    pts = check_curve(p, points)
    # its length: the integral of |B'(t)|, by quadrature of the closed-form derivative
    d = [np.subtract(points[k + 1], points[k]) * 3 for k in range(3)]
    speed = lambda t: math.hypot(*((1 - t) ** 2 * d[0] + 2 * (1 - t) * t * d[1] + t ** 2 * d[2]))  # noqa: E731
    length = quad(speed, 0, 1, epsabs=1e-12)[0]
    # the lines are chords of the curve: shorter, by at most the tolerance's second order
    lines = float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))
    assert length - 1e-4 < lines <= length


def test_g5_without_i_j_continues_the_previous_end_direction():
    # manual: "If I and J are unspecified, the starting direction of this cubic will
    # automatically match the ending direction of the previous cubic (as if I and J are the
    # negation of the previous P and Q)"
    text = HEAD.format(x0=0, y0=0) + "G5 X10 Y10 I5 J0 P0 Q-5\nX20 Y0 P5 Q0\nM2\n"
    both = parse_gcode(text)
    second = parse_gcode(HEAD.format(x0=10, y0=10) + "G5 X20 Y0 I0 J5 P5 Q0\nM2\n")
    pts = polyline(both)
    tail = polyline(second)
    assert len(pts) > len(tail)
    np.testing.assert_allclose(pts[-len(tail):], tail, atol=1e-12)
    # modal: the second block is a G5 without its G word
    check_curve(second, [(10, 10), (10, 15), (25, 0), (20, 0)])


def test_g5_1_is_the_quadratic_bezier():
    p = parse_gcode(HEAD.format(x0=0, y0=0) + "G5.1 X10 Y0 I5 J8\nM2\n")
    check_curve(p, [(0, 0), (5, 8), (10, 0)])


def test_inch_units_and_offsets():
    # I J P Q are incremental in program units; the end point goes through G92
    text = ("G20 G90 G17 F40 M3 S1\nG0 X0 Y0\nG92 X1 Y1\n"
            "G5 X2 Y2 I0.5 J0 P0 Q-0.5\nM2\n")
    p = parse_gcode(text)
    s = 25.4
    check_curve(p, [(0, 0), (0.5 * s, 0), (s, 0.5 * s), (s, s)])


@given(st.lists(st.floats(-50, 50, allow_nan=False), min_size=6, max_size=6),
       st.sampled_from(["G5", "G5.1"]))
@settings(max_examples=25, deadline=None)
def test_random_splines_match_the_closed_form(v, code):
    v = [float(f"{c:.4f}") for c in v]  # the numbers as the program writes them
    if code == "G5":
        words = f"G5 X{v[0]:.4f} Y{v[1]:.4f} I{v[2]:.4f} J{v[3]:.4f} P{v[4]:.4f} Q{v[5]:.4f}"
        points = [(0, 0), (v[2], v[3]), (v[0] + v[4], v[1] + v[5]), (v[0], v[1])]
    else:
        words = f"G5.1 X{v[0]:.4f} Y{v[1]:.4f} I{v[2]:.4f} J{v[3]:.4f}"
        points = [(0, 0), (v[2], v[3]), (v[0], v[1])]
    if math.dist(points[0], points[-1]) < 1e-3:
        return
    check_curve(parse_gcode(HEAD.format(x0=0, y0=0) + words + "\nM2\n"), points)


@pytest.mark.parametrize(("body", "fragment"), [
    # rs274: "Must specify both P and Q with G5"
    ("G5 X1 Y1 I1 J0", "G5 needs both P and Q"),
    # rs274: "Must specify both I and J, or neither"
    ("G5 X1 Y1 I1 J0 P0 Q-1\nG5 X2 Y0 I1 P0 Q1", "G5 needs both I and J, or neither"),
    # rs274: "Splines must be in the XY plane"
    ("G18\nG5 X1 Y1 I1 J0 P0 Q-1", "splines must be in the XY plane"),
    # rs274: "Must specify both I and J with G5.1"
    ("G5.1 X1 Y1", "G5.1 needs both I and J"),
    # rs274: "Cannot convert spline with cutter radius compensation"
    ("G41.1 D1\nG1 X1\nG5 X3 Y1 I1 J0 P0 Q-1", "cannot convert a spline with cutter"),
    # rs274: "Splines may not have motion in Z, A, B, or C"
    ("G5 X1 Y1 Z1 I1 J0 P0 Q-1", "splines may not have motion in Z"),
    # rs274: "All axes missing with motion code"
    ("G5 I1 J0 P0 Q-1", "without an end point"),
])
def test_refused_as_rs274_refuses(body, fragment):
    with pytest.raises(InputError, match=fragment):
        parse_gcode(HEAD.format(x0=0, y0=0) + body + "\nM2\n")


def test_accepted_as_rs274_accepts():
    # rs274 runs these: a first G5 without I/J (its first control point is the start), and
    # a G5.1 with I0 J0 (a straight quadratic)
    p = parse_gcode(HEAD.format(x0=0, y0=0) + "G5 X1 Y1 P0 Q-1\nM2\n")
    check_curve(p, [(0, 0), (0, 0), (1, 0), (1, 1)])
    p = parse_gcode(HEAD.format(x0=0, y0=0) + "G5.1 X1 Y1 I0 J0\nM2\n")
    check_curve(p, [(0, 0), (0, 0), (1, 1)])
