"""Helpers of :mod:`feeddrive.cnc.kerf`: LinuxCNC's queued moves and their geometry.

LinuxCNC's interpreter keeps the last compensated move of a G41/G42 span in a queue
(``qc()`` in ``src/emc/rs274ngc/interp_queue.cc``) so that the next block can still move
its end point into a concave corner. :class:`Queued` is one such move (a straight or an
arc, with the fields of ``queued_canon`` that the corner rules read), mutable while it is
queued; :func:`to_element` turns it into the :class:`~feeddrive.cnc.path.Line` or
:class:`~feeddrive.cnc.path.Arc` that :func:`feeddrive.cnc.kerf.compensate` returns.
:func:`find_turn` is ``Interp::find_turn`` (``interp_find.cc``) line for line.

All values in mm and radians, XY plane (G17).
"""

from __future__ import annotations

import dataclasses
import math

from feeddrive.cnc.path import Arc, Line

#: Start and end of a compensated arc closer than this [mm] (rounding only) make a full
#: circle when the programmed arc was one; otherwise the element has no length and is left
#: out (LinuxCNC would send a zero-length canonical move).
COINCIDENT_MM = 1e-9
_TWO_PI = 2.0 * math.pi

Point = tuple[float, float]


def find_turn(start: Point, centre: Point, turn: int, end: Point) -> float:
    """Signed sweep [rad] from ``start`` to ``end`` about ``centre`` (``Interp::find_turn``).

    ``turn`` > 0 counter-clockwise, < 0 clockwise (``abs(turn) - 1`` extra full turns),
    0 gives 0. Equal start and end angles sweep a whole turn.
    """
    if turn == 0:
        return 0.0
    alpha = math.atan2(start[1] - centre[1], start[0] - centre[0])
    beta = math.atan2(end[1] - centre[1], end[0] - centre[0])
    if turn > 0:
        if beta <= alpha:
            beta += _TWO_PI
        return (beta - alpha) + (turn - 1) * _TWO_PI
    if alpha <= beta:
        alpha += _TWO_PI
    return (beta - alpha) + (turn + 1) * _TWO_PI


def polar(origin: Point, radius: float, angle: float) -> Point:
    """``origin + radius * (cos angle, sin angle)``."""
    return (origin[0] + radius * math.cos(angle), origin[1] + radius * math.sin(angle))


def tool_inside_arc(side: str, turn: int) -> bool:
    """LinuxCNC's ``TOOL_INSIDE_ARC(side, turn)``: G41 on a G3 arc or G42 on a G2 arc."""
    return (side == "left" and turn > 0) or (side == "right" and turn < 0)


@dataclasses.dataclass
class Queued:
    """One compensated move as LinuxCNC queues it (``queued_canon``), end point mutable.

    ``direction`` is the (dx, dy) a straight was enqueued with, which the gouge test of
    ``move_endpoint_and_flush`` compares with the clipped move; ``centre``, ``turn`` and
    ``original_turns`` (the sweep that test compares with, 0 = never tested) are an arc's.
    ``full`` marks an arc programmed as a full circle, ``rapid`` a straight traverse.
    """

    kind: str
    start: Point
    end: Point
    line: int
    direction: Point = (0.0, 0.0)
    centre: Point = (0.0, 0.0)
    turn: int = 0
    original_turns: float = 0.0
    full: bool = False
    rapid: bool = False

    @classmethod
    def straight(
        cls, start: Point, end: Point, line: int, direction: Point, *, rapid: bool
    ) -> Queued:
        """A STRAIGHT_FEED (or, ``rapid``, STRAIGHT_TRAVERSE) from ``start`` to ``end``."""
        return cls(kind="line", start=start, end=end, line=line, direction=direction,
                   rapid=rapid)

    @classmethod
    def arc(
        cls,
        start: Point,
        end: Point,
        line: int,
        *,
        centre: Point,
        turn: int,
        original_turns: float = 0.0,
        full: bool = False,
    ) -> Queued:
        """An ARC_FEED from ``start`` to ``end`` about ``centre`` (turn +1 ccw, -1 cw)."""
        return cls(
            kind="arc",
            start=start,
            end=end,
            line=line,
            centre=centre,
            turn=turn,
            original_turns=original_turns,
            full=full,
        )

    @property
    def radius(self) -> float:
        """Distance from the centre to the end point (LinuxCNC's ``oldrad``)."""
        return math.hypot(self.end[0] - self.centre[0], self.end[1] - self.centre[1])


#: the largest gap between where an element ended and where the next one was queued that is
#: taken as an arc's radius difference (its end off its circle, at most the reader's arc
#: tolerance of 0.01 mm): the next element starts where the arc ended instead
JOG_MM = 0.02


def to_elements(q: Queued, start: Point | None = None) -> list[Line | Arc]:
    """The path elements of a finished queued move (none when it has no length), from
    ``start`` (where the element before ended) when it is within :data:`JOG_MM` of the
    queued start.

    An arc whose end is off the circle through its start (a programmed end point off its
    circle: the controller cuts a spiral) keeps the start radius and ends on the ray to its
    end, as :mod:`feeddrive.cnc.arc_words` does for uncompensated arcs: no closing chord
    (it would make two false corners), the next element starts where the arc ends.
    """
    s = q.start if start is None or math.dist(start, q.start) > JOG_MM else start
    if math.hypot(q.end[0] - q.start[0], q.end[1] - q.start[1]) <= COINCIDENT_MM:
        if q.kind == "line" or not q.full:
            return []
    if q.kind == "line":
        if math.hypot(q.end[0] - s[0], q.end[1] - s[1]) <= 1e-9:
            return []
        return [Line(start_mm=s, end_mm=q.end, source_line=q.line)]
    a0 = math.atan2(s[1] - q.centre[1], s[0] - q.centre[0])
    coincident = math.hypot(q.end[0] - q.start[0], q.end[1] - q.start[1]) <= COINCIDENT_MM
    sweep = math.copysign(_TWO_PI, q.turn) if coincident else find_turn(
        s, q.centre, q.turn, q.end
    )
    return [Arc(
        centre_mm=q.centre,
        radius_mm=math.hypot(s[0] - q.centre[0], s[1] - q.centre[1]),
        start_angle_rad=a0,
        end_angle_rad=a0 + sweep,
        direction="ccw" if q.turn > 0 else "cw",
        source_line=q.line,
    )]
