"""Splines from a block's words: G5 (cubic) and G5.1 (quadratic), flattened to lines.

LinuxCNC rules (manual, "G5 Cubic spline", "G5.1 Quadratic spline"; ``convert_spline`` in
interp_convert.cc), in the XY plane (G17) only:

* ``G5 X Y I J P Q``: a cubic Bezier from the current point to the end point; its control
  points are the current point plus ``(I, J)`` and the end point plus ``(P, Q)``. P and Q
  are required; I and J both or neither: without them the first control point continues
  the previous G5's end direction (the current point minus that G5's ``(P, Q)``; zero
  before any G5).
* ``G5.1 X Y I J``: a quadratic Bezier whose control point is the current point plus
  ``(I, J)``; both required.
* I, J, P, Q are incremental, in program units; no Z motion, no cutter compensation (LinuxCNC
  refuses both: "Splines may not have motion in Z", "Cannot convert spline with cutter
  radius compensation").

LinuxCNC hands the curve to its motion planner as a NURBS; here it becomes the lines of an
adaptive de Casteljau subdivision whose every vertex is on the curve and which stays within
:data:`SPLINE_TOLERANCE_MM` of it (the control polygon's distance from the chord bounds the
curve's: the convex hull property).
"""

from __future__ import annotations

import math

from feeddrive.cnc.limits import MM_PER_INCH
from feeddrive.cnc.path import Line
from feeddrive.cnc.tokens import Block

__all__ = ["SPLINE_TOLERANCE_MM", "spline_from_words"]

#: largest distance of the flattened lines from the spline [mm] (a tenth of a BLU of 1 um)
SPLINE_TOLERANCE_MM = 1e-4
#: subdivision depth limit: 2^24 pieces is far beyond any tolerance on machine coordinates
_MAX_DEPTH = 24


def spline_from_words(modal, b: Block, code: str, p0: tuple[float, float],  # noqa: ANN001
                      p1: tuple[float, float], programmed, values: dict,  # noqa: ANN001
                      motion) -> list[Line]:  # noqa: ANN001
    """The lines of one G5/G5.1 block from ``p0`` (the tool) to ``p1`` (mm); ``values`` are
    the block's remaining words (I, J, P, Q are taken from it)."""
    unit = MM_PER_INCH if modal.inch else 1.0
    i, j = values.pop("I", None), values.pop("J", None)
    if code == "G5.1":
        if i is None or j is None:
            raise modal.err(b, (i or j or (None, b.words[0]))[1].pos,
                            "G5.1 needs both I and J (the control point)")
        c1 = (programmed[0] + i[0] * unit, programmed[1] + j[0] * unit)
        points = (p0, c1, p1)
    else:
        p, q = values.pop("P", None), values.pop("Q", None)
        if p is None or q is None:
            raise modal.err(b, (p or q or (None, b.words[0]))[1].pos,
                            "G5 needs both P and Q (the second control point, from the end)")
        if (i is None) != (j is None):
            raise modal.err(b, (i or j)[1].pos, "G5 needs both I and J, or neither (then "
                            "it continues the previous G5's end direction)")
        if i is None:
            di, dj = motion.spline_ij
        else:
            di, dj = i[0] * unit, j[0] * unit
        c1 = (programmed[0] + di, programmed[1] + dj)
        c2 = (p1[0] + p[0] * unit, p1[1] + q[0] * unit)
        motion.spline_ij = (-p[0] * unit, -q[0] * unit)
        points = (p0, c1, c2, p1)
    vertices = [p0]
    _flatten(points, vertices, 0)
    return [Line.trusted(a, e, b.line) for a, e in zip(vertices, vertices[1:], strict=False)
            if a != e]


def _flatten(points: tuple, out: list, depth: int) -> None:
    """Append the end points of the lines of the Bezier ``points`` (not its start)."""
    if depth >= _MAX_DEPTH or _flat(points):
        out.append(points[-1])
        return
    left, right = _split(points)
    _flatten(left, out, depth + 1)
    _flatten(right, out, depth + 1)


def _flat(points: tuple) -> bool:
    """The control points within the tolerance of the chord: so is the curve."""
    (x0, y0), (x1, y1) = points[0], points[-1]
    dx, dy = x1 - x0, y1 - y0
    chord = math.hypot(dx, dy)
    for x, y in points[1:-1]:
        if chord > 0:
            dist = abs((x - x0) * dy - (y - y0) * dx) / chord
            # beyond the ends of the chord the distance to the nearer end counts
            t = ((x - x0) * dx + (y - y0) * dy) / (chord * chord)
            if t < 0:
                dist = math.hypot(x - x0, y - y0)
            elif t > 1:
                dist = math.hypot(x - x1, y - y1)
        else:
            dist = math.hypot(x - x0, y - y0)
        if dist > SPLINE_TOLERANCE_MM:
            return False
    return True


def _split(points: tuple) -> tuple[tuple, tuple]:
    """De Casteljau at t = 1/2: the control points of the two halves."""
    left, right = [points[0]], [points[-1]]
    level = list(points)
    while len(level) > 1:
        level = [((a[0] + c[0]) / 2, (a[1] + c[1]) / 2) for a, c in zip(level, level[1:],
                                                                      strict=False)]
        left.append(level[0])
        right.append(level[-1])
    return tuple(left), tuple(reversed(right))
