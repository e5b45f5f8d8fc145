"""Cutter (kerf) radius compensation G41/G42, by LinuxCNC's rules.

:func:`compensate` turns the programmed moves of one compensated span (from the first
move after G41/G42 up to, not including, the G40 exit move) into the tool-centre path,
the way LinuxCNC's interpreter does it. It is a port of ``src/emc/rs274ngc/
interp_convert.cc`` (``convert_straight_comp1``, ``convert_straight_comp2``,
``convert_arc_comp1``, ``convert_arc_comp2``, ``convert_cutter_compensation_off``) and
``interp_queue.cc`` (``move_endpoint_and_flush``) of LinuxCNC 2.9 (commit f1270d6ed7, the
one Debian 12's ``linuxcnc-uspace`` is built from), checked against that ``rs274``'s
canonical output (``tests/data/gcode/kerf/``). Documentation: LinuxCNC User Manual,
"G-Code" (G40, G41/G42, G41.1/G42.1) and "Cutter Compensation" (tool-compensation.adoc).

Rules
-----
* **Side.** G41 keeps the tool left of the programmed path, G42 right, looking along the
  direction of travel (manual, G41/G42).
* **Entry move** (first move after G41/G42, ``*_comp1``). A straight (G0 or G1) goes from
  the uncompensated current point to the programmed end point offset by the tool radius
  perpendicular to *the entry move's* direction; it must be longer than the tool radius
  ("Length of cutter compensation entry move is not greater than the tool radius"). An
  entry arc ends at its programmed end point moved by the tool radius along the arc's
  radius (toward the centre when the tool is inside the arc); LinuxCNC then puts the
  centre on that radius line where the circle passes through the start point and the new
  end point. The chord must be longer than the tool radius ("Radius of cutter
  compensation entry arc is not greater than the tool radius"). The entry is always the
  first move, also when it is one of several G0s (rs274 offsets the first; the manual's
  "only the last one will move the tool to the compensated position" describes where the
  tool ends up).
* **Following moves** (``*_comp2``) are offset by the tool radius; what happens at the
  corner between the previous move and this one depends on the turning angle ``beta``
  measured between the tangents, with the tolerance ``TOLERANCE_CONCAVE_CORNER`` = 0.05
  rad (``interp_internal.hh``):

  - convex (outside) corner, ``beta > 0.05``: an arc of the tool radius about the
    programmed corner point is inserted before the move (G2 under G41, G3 under G42) and
    belongs to that move. A G0 gets no arc: two straight traverses, the first to the
    offset start of the move.
  - tangent, ``|beta| <= 0.05``: nothing is inserted; the move starts where the previous
    one ended.
  - concave (inside) corner, ``beta < -0.05`` or ``beta > pi + 0.05``: the previous move's
    end point (still queued) is moved to the intersection of the two offset elements --
    line-line (retreat ``r / tan(half corner)``), arc-line, line-arc, arc-arc -- and this
    move starts there. Near-reversal joins where the tool is outside an arc (the "h" and
    "m" shapes of the source comments) count as concave.
  - a clipped straight that would reverse ("Straight feed/traverse in concave corner
    cannot be reached by the tool without gouging"), a clipped arc that would sweep more
    than 0.0254 rad beyond its programmed sweep ("Arc move in concave corner ..."), and
    offset elements that do not meet (arc-line, line-arc, arc-arc messages) are errors.
* **Arcs.** An arc with the tool inside it (G41 + G3, G42 + G2) must have a radius larger
  than the tool radius ("Tool radius not less than arc radius with comp"); its offset is
  ``R - r``, otherwise ``R + r``, about the programmed centre.
* **Exit.** G40 flushes the last move unchanged (its end is the offset end point), and
  the exit move is a plain straight from there; the caller makes it.
* **G41.1/G42.1 D<diameter>** only change where the radius comes from (D / 2 in program
  units); G41/G42 D<tool> use that tool's table diameter, no D the loaded tool's; a
  negative radius swaps the side (``convert_cutter_compensation_on``). The interpreter
  resolves these and passes ``side`` and ``radius_mm`` here.

Not implemented (the interpreter's business, or outside this 2-D model): moves with no XY
motion (a :class:`~feeddrive.cnc.path.Line` cannot have zero length), the XZ plane and lathe
tool orientations, arcs of several turns (P word), and the tolerances of
inch programs (``radius_mm`` and the segments are mm; LinuxCNC's arc sweep test uses
0.0254 rad in mm programs and 0.001 rad in inch programs, this module the former).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from feeddrive.cnc.kerf_geometry import (
    Point,
    Queued,
    find_turn,
    polar,
    to_elements,
    tool_inside_arc,
)
from feeddrive.cnc.path import Arc, Line
from feeddrive.errors import InputError

#: Corner angle tolerance [rad] (``TOLERANCE_CONCAVE_CORNER``, interp_internal.hh).
TOLERANCE_CONCAVE_CORNER = 0.05
#: ``TOLERANCE_EQUAL`` (interp_internal.hh), used by the entry-arc centre test.
TOLERANCE_EQUAL = 1e-6
#: How far [rad] a clipped arc may sweep past its programmed sweep in an mm program
#: (``move_endpoint_and_flush``: ``.0254`` for mm, ``.001`` for inch).
ARC_SWEEP_SLACK_RAD = 0.0254
#: Largest radius mismatch [mm] of a clipped arc before LinuxCNC reports a bug (``.01``).
ARC_RADIUS_BUG_MM = 0.01
#: Largest gap [mm] allowed between a move's start and the previous programmed end.
CONTINUITY_MM = 1e-6
SIDES = ("left", "right")
_PI = math.pi
_HALF_PI = math.pi / 2.0


@dataclasses.dataclass(frozen=True, kw_only=True)
class Programmed:
    """One programmed move while compensation is on.

    segment: as programmed (uncompensated), mm; rapid: G0 inside compensation;
    line: source line (for messages).
    """

    segment: Line | Arc
    rapid: bool
    line: int
    #: the programmed end point when it is off the arc's circle (``segment`` then ends on
    #: the circle and a chord closes it); LinuxCNC compensates the programmed end
    end_mm: tuple[float, float] | None = None

    @property
    def end(self) -> tuple[float, float]:
        """The programmed end point."""
        return self.end_mm if self.end_mm is not None else self.segment.end_mm


def compensate(
    moves: Sequence[Programmed],
    *,
    side: str,
    radius_mm: float,
    start_mm: tuple[float, float],
    source: str = "<string>",
) -> list[list[Line | Arc]]:
    """Tool-centre path of a compensated span, by LinuxCNC's rules.

    moves[0] is the entry move (the first move after G41/G42; it starts at start_mm, the
    uncompensated current point). Returns out[i]: the tool-centre elements for moves[i], in
    order -- a corner arc that LinuxCNC inserts before a move belongs to that move's list.
    The last element's end is where the exit move (programmed with G40, handled by the caller
    as a straight line from there to its programmed end) starts.

    ``side`` is "left" (G41) or "right" (G42); ``radius_mm`` >= 0 (0 returns the moves
    unchanged, one element each). A list is empty only when a concave corner shortened its
    move to nothing.

    Raises
    ------
    InputError
        ``"{source} line {n}: ..."`` for each error LinuxCNC reports (see the module
        docstring), a bad side or radius, or a move that does not start where the
        previous one ended.
    """
    if side not in SIDES:
        raise InputError(f"{source}: cutter compensation side must be 'left' (G41) or "
                         f"'right' (G42), got {side!r}")
    r = float(radius_mm)
    if not math.isfinite(r) or r < 0.0:
        raise InputError(f"{source}: cutter compensation radius must be a finite number >= 0 "
                         f"mm, got {radius_mm!r}; give the tool's radius, not a negative value")
    if not moves:
        return []
    if r == 0.0:
        return [[m.segment] for m in moves]
    comp = _Compensator(side, r, (float(start_mm[0]), float(start_mm[1])), source)
    for i, move in enumerate(moves):
        comp.check_continuity(move, first=i == 0)
        if i == 0:
            comp.entry_arc(move) if move.segment.kind == "arc" else comp.entry_line(move)
        elif move.segment.kind == "arc":
            comp.arc(move)
        else:
            comp.straight(move)
    comp.finish(moves[-1].line)
    out: list[list[Line | Arc]] = []
    tool: tuple[float, float] | None = None  # where the last element ended
    for group in comp.out:
        elements = []
        for q in group:
            for e in to_elements(q, start=tool):
                elements.append(e)
                tool = e.end_mm
        out.append(elements)
    return out


class _Compensator:
    """LinuxCNC's compensation state: programmed point, current point, queued move."""

    def __init__(self, side: str, radius: float, start: Point, source: str) -> None:
        self.side, self.r, self.source = side, radius, source
        self.left = side == "left"
        self.programmed: Point = start  # comp_get_programmed (before the entry: current)
        self.current: Point = start  # comp_get_current: offset end of the last move
        self.queued: Queued | None = None  # qc(): the last main move, end still movable
        self.endpoint_valid = False  # interp_queue.cc's endpoint_valid (start of queued)
        self.out: list[list[Queued]] = []

    # ------------------------------------------------------------------ helpers
    def fail(self, line: int, message: str, advice: str) -> InputError:
        return InputError(f"{self.source} line {line}: {message}; {advice}")

    def check_continuity(self, move: Programmed, *, first: bool) -> None:
        s = move.segment.start_mm
        gap = math.hypot(s[0] - self.programmed[0], s[1] - self.programmed[1])
        if gap > CONTINUITY_MM:
            where = "start_mm" if first else "the previous move's end"
            raise self.fail(move.line, f"compensated move starts {gap:.6g} mm away from {where}",
                            "pass the moves of one span in order, each starting where the "
                            "last one ended")

    def enqueue(self, group: list[Queued], main: Queued, *, endpoint_valid: bool) -> None:
        group.append(main)
        self.out.append(group)
        self.queued = main
        self.endpoint_valid = endpoint_valid

    def flush(self, to: Point, line: int) -> None:
        """``move_endpoint_and_flush``: move the queued move's end to ``to``, then emit it."""
        q = self.queued
        if q is None:
            return
        if q.kind == "arc":
            r1 = q.radius
            r2 = math.hypot(to[0] - q.centre[0], to[1] - q.centre[1])
            l2 = find_turn(q.start, q.centre, q.turn, to)
            if abs(r1 - r2) > ARC_RADIUS_BUG_MM:
                raise self.fail(line, f"BUG: cutter compensation has generated an invalid arc "
                                f"with mismatched radii r1 {r1:f} r2 {r2:f}",
                                "report this program")
            if (q.original_turns != 0.0 and self.endpoint_valid
                    and abs(l2) > abs(q.original_turns) + ARC_SWEEP_SLACK_RAD):
                raise self.fail(line, "Arc move in concave corner cannot be reached by the "
                                "tool without gouging", "use a smaller tool or open the corner")
        else:
            dot = (q.direction[0] * (to[0] - q.start[0])
                   + q.direction[1] * (to[1] - q.start[1]))
            if self.endpoint_valid and dot < 0.0:
                kind = "traverse" if q.rapid else "feed"
                raise self.fail(line, f"Straight {kind} in concave corner cannot be reached by "
                                f"the tool without gouging",
                                f"the move of line {q.line} is shorter than the tool needs to "
                                f"get into the corner: use a smaller tool or a longer move")
        q.end = to
        self.queued = None
        self.endpoint_valid = False

    def dequeue(self) -> None:
        """``dequeue_canons``: emit the queued move as it is."""
        self.queued = None
        self.endpoint_valid = False

    def finish(self, line: int) -> None:
        """G40 (``convert_cutter_compensation_off``): flush the last move unchanged."""
        self.flush(self.current, line)

    def _straight(self, start: Point, end: Point, move: Programmed, d: Point) -> Queued:
        return Queued.straight(start, end, move.line, d, rapid=move.rapid)

    # ------------------------------------------------------------------ entry moves
    def entry_line(self, move: Programmed) -> None:
        """``convert_straight_comp1``."""
        c, p = self.current, move.end
        distance = math.hypot(p[0] - c[0], p[1] - c[1])
        if distance <= self.r:
            raise self.fail(move.line, "Length of cutter compensation entry move is not "
                            f"greater than the tool radius ({distance:.6g} mm <= {self.r:.6g} "
                            "mm)", "start compensation farther from the contour")
        alpha = math.atan2(p[1] - c[1], p[0] - c[0]) + (_HALF_PI if self.left else -_HALF_PI)
        end = polar(p, self.r, alpha)
        q = self._straight(c, end, move, (math.cos(alpha), math.sin(alpha)))
        self.enqueue([], q, endpoint_valid=True)
        self.current, self.programmed = end, p

    def entry_arc(self, move: Programmed) -> None:
        """``convert_arc_comp1`` (with ``arc_data_comp_ijk``'s checks)."""
        seg = move.segment
        c, e, centre = self.current, move.end, seg.centre_mm
        turn = 1 if seg.direction == "ccw" else -1
        chord = math.hypot(e[0] - c[0], e[1] - c[1])
        if chord <= self.r:
            raise self.fail(move.line, "Radius of cutter compensation entry arc is not greater "
                            f"than the tool radius (chord {chord:.6g} mm <= {self.r:.6g} mm)",
                            "start compensation farther from the contour")
        inside = tool_inside_arc(self.side, turn)
        arc_radius = math.hypot(centre[0] - c[0], centre[1] - c[1])
        if inside and arc_radius <= self.r:
            raise self._radius_error(move.line, arc_radius)
        if inside:
            gamma = math.atan2(centre[1] - e[1], centre[0] - e[0])
        else:
            gamma = math.atan2(e[1] - centre[1], e[0] - centre[0])
        end = polar(e, self.r, gamma)
        b_len = math.hypot(c[1] - end[1], c[0] - end[0]) / 2.0
        ab_ang = math.atan2(centre[1] - end[1], centre[0] - end[0])
        a_ang = math.atan2(c[1] - end[1], c[0] - end[0]) - ab_ang
        if abs(math.cos(a_ang)) < TOLERANCE_EQUAL:
            raise self._radius_error(move.line, arc_radius)
        new_centre = polar(end, b_len / math.cos(a_ang), ab_ang)
        q = Queued.arc(c, end, move.line, centre=new_centre, turn=turn,
                       original_turns=find_turn(c, new_centre, turn, end))
        self.enqueue([], q, endpoint_valid=False)  # no set_endpoint() in arc_comp1
        self.current, self.programmed = end, e

    def _radius_error(self, line: int, arc_radius: float) -> InputError:
        return self.fail(line, "Tool radius not less than arc radius with comp (arc radius "
                         f"{arc_radius:.6g} mm, tool radius {self.r:.6g} mm)",
                         "use a smaller tool or program a larger arc")

    # ------------------------------------------------------------------ following moves
    def straight(self, move: Programmed) -> None:
        """``convert_straight_comp2``."""
        small, r = TOLERANCE_CONCAVE_CORNER, self.r
        (opx, opy), (cx, cy) = self.programmed, self.current
        p = move.end
        theta = math.atan2(cy - opy, cx - opx)
        alpha = math.atan2(p[1] - opy, p[0] - opx)
        if self.left:
            if theta < alpha:
                theta += 2.0 * _PI
            beta, gamma = theta - alpha - _HALF_PI, _HALF_PI
        else:
            if alpha < theta:
                alpha += 2.0 * _PI
            beta, gamma = alpha - theta - _HALF_PI, -_HALF_PI
        end = polar(p, r, alpha + gamma)
        mid = polar(self.programmed, r, alpha + gamma)
        q = self.queued
        prev_arc = q is not None and q.kind == "arc"
        if beta < -small or beta > _PI + small:
            concave = True
        else:  # the "h" shape: tool outside the previous arc, nearly reversing
            concave = (beta > _PI - small and q is not None and prev_arc
                       and not tool_inside_arc(self.side, q.turn))
        group: list[Queued] = []
        if not concave and beta > small:  # convex: arc around the corner
            self.flush(self.current, move.line)
            if move.rapid:
                group.append(self._straight(self.current, mid, move, (0.0, 0.0)))
            else:
                group.append(Queued.arc(self.current, mid, move.line, centre=self.programmed,
                                        turn=-1 if self.left else 1))
            start = mid
        elif concave:
            if q is None or not prev_arc:  # line -> line
                half = (beta + _PI) / 2.0
                if half == 0.0:
                    raise self.fail(move.line, "Zero degree inside corner is invalid for cutter "
                                    "compensation", "do not reverse along the same line")
                start = polar(self.current, r / math.tan(half), theta + gamma)
            else:
                start = self._arc_to_line(q, p, move.line)
            self.flush(start, move.line)
        else:  # tangent (or colinear): nothing to add
            self.dequeue()
            start = self.current
        d = (p[0] - opx, p[1] - opy)
        self.enqueue(group, self._straight(start, end, move, d), endpoint_valid=True)
        self.current, self.programmed = end, p

    def _arc_to_line(self, prev: Queued, p: Point, line: int) -> Point:
        """Concave arc -> line corner: where the offset line meets the offset arc."""
        (opx, opy), r = self.programmed, self.r
        oldrad = prev.radius
        base_dir = math.atan2(p[1] - opy, p[0] - opx)
        theta = base_dir + _HALF_PI if prev.turn > 0 else base_dir - _HALF_PI
        phi = math.atan2(prev.centre[1] - opy, prev.centre[0] - opx)
        inside = tool_inside_arc(self.side, prev.turn)
        oldrad_uncomp = oldrad + r if inside else oldrad - r
        d = oldrad_uncomp * math.cos(theta - phi)
        ell = (d - r if inside else d + r) / oldrad
        if ell > 1.0 or ell < -1.0:
            raise self.fail(line, "Arc to straight motion makes a corner the compensated tool "
                            "can't fit in without gouging", "use a smaller tool or open the "
                            "corner")
        sign = -1.0 if (prev.turn > 0) == inside else 1.0
        return polar(prev.centre, oldrad, sign * math.acos(ell) + theta + _PI)

    def arc(self, move: Programmed) -> None:
        """``convert_arc_comp2``."""
        seg, small, r = move.segment, TOLERANCE_CONCAVE_CORNER, self.r
        op, c, e, centre = self.programmed, self.current, move.end, seg.centre_mm
        turn = 1 if seg.direction == "ccw" else -1
        arc_radius = math.hypot(centre[0] - e[0], centre[1] - e[1])
        theta = math.atan2(c[1] - op[1], c[0] - op[0])
        theta = theta - _HALF_PI if self.left else theta + _HALF_PI
        delta = math.atan2(centre[1] - op[1], centre[0] - op[0])
        alpha = delta - _HALF_PI if turn > 0 else delta + _HALF_PI
        beta = theta - alpha if self.left else alpha - theta
        if beta > 1.5 * _PI:
            beta -= 2.0 * _PI
        elif beta < -_HALF_PI:
            beta += 2.0 * _PI
        inside = tool_inside_arc(self.side, turn)
        if inside:
            gamma = math.atan2(centre[1] - e[1], centre[0] - e[0])
            if arc_radius <= r:
                raise self._radius_error(move.line, arc_radius)
        else:
            gamma = math.atan2(e[1] - centre[1], e[0] - centre[0])
            delta += _PI
        new_end = polar(e, r, gamma)
        group: list[Queued] = []
        if (beta < -small or beta > _PI + small
                or (abs(beta - _PI) < small and not inside)):  # concave
            q = self.queued
            if q is None or q.kind != "arc":
                start = self._line_to_arc(beta, theta, arc_radius, centre, turn, move.line)
            else:
                start = self._arc_to_arc(q, arc_radius, centre, turn, move.line)
            self.flush(start, move.line)
        elif beta > small:  # convex: arc around the corner
            mid = polar(op, r, delta)
            self.dequeue()
            group.append(Queued.arc(c, mid, move.line, centre=op, turn=-1 if self.left else 1))
            start = mid
        else:  # tangent
            self.dequeue()
            start = c
        main = Queued.arc(start, new_end, move.line, centre=centre, turn=turn,
                          original_turns=find_turn(op, centre, turn, e),
                          full=seg.is_full_circle)
        self.enqueue(group, main, endpoint_valid=True)
        self.current, self.programmed = new_end, e

    def _line_to_arc(self, beta: float, theta: float, arc_radius: float, centre: Point,
                     turn: int, line: int) -> Point:
        """Concave line -> arc corner: where the offset arc meets the offset line."""
        r = self.r
        cy = arc_radius * math.sin(beta - _HALF_PI)
        if tool_inside_arc(self.side, turn):
            dist = arc_radius - r
            ell = (cy + r) / dist
            self._gouge_arc(ell, line)
            angle = theta + math.asin(ell) if turn > 0 else theta - math.asin(ell)
        else:
            dist = arc_radius + r
            ell = (cy - r) / dist
            self._gouge_arc(ell, line)
            angle = theta + _PI - math.asin(ell) if turn > 0 else theta + _PI + math.asin(ell)
        return polar(centre, dist, angle)

    def _gouge_arc(self, ell: float, line: int) -> None:
        if ell > 1.0 or ell < -1.0:
            raise self.fail(line, "Arc move in concave corner cannot be reached by the tool "
                            "without gouging", "use a smaller tool or open the corner")

    def _arc_to_arc(self, prev: Queued, arc_radius: float, centre: Point, turn: int,
                    line: int) -> Point:
        """Concave arc -> arc corner: where the two offset arcs meet."""
        oldrad = prev.radius
        newrad = arc_radius - self.r if tool_inside_arc(self.side, turn) else arc_radius + self.r
        arc_cc = math.hypot(prev.centre[1] - centre[1], prev.centre[0] - centre[0])
        if oldrad == 0.0 or arc_cc == 0.0:
            raise self.fail(line, "Arc to arc motion is invalid because the arcs have the same "
                            "center", "join the two arcs with a line or make them one arc")
        a = (oldrad * oldrad + arc_cc * arc_cc - newrad * newrad) / (2.0 * oldrad * arc_cc)
        if a > 1.0 or a < -1.0:
            raise self.fail(line, "Arc to arc motion makes a corner the compensated tool can't "
                            "fit in without gouging", "use a smaller tool or open the corner")
        pullback = math.acos(a)
        cc_dir = math.atan2(centre[1] - prev.centre[1], centre[0] - prev.centre[0])
        plus = (turn > 0) == tool_inside_arc(self.side, prev.turn)
        return polar(prev.centre, oldrad, cc_dir + pullback if plus else cc_dir - pullback)
