"""Records of a read part program: moves, dwells, coded problems (:mod:`feeddrive.cnc.gcode`).

:class:`Program` is what :func:`feeddrive.cnc.gcode.read_gcode` returns: :class:`Move` and
:class:`Dwell` records in program order and the reader's :class:`Problem` warnings. All
lengths in mm, feeds in mm/min, times in s.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from feeddrive.cnc.path import Arc, Line
from feeddrive.cnc.points import slot_setters

__all__ = ["Dwell", "Move", "Problem", "Program", "element_extent"]

# ----------------------------------------------------------------------------- records

@dataclasses.dataclass(frozen=True, kw_only=True)
class Problem:
    """A coded problem found while reading (a warning: the program was still read).

    Attributes
    ----------
    code : str
        Short stable code, e.g. ``"beyond-travel"``, ``"units-assumed"``.
    message : str
        One-line explanation with what to do.
    line : int or None
        1-based source line (None for whole-program problems).
    column : int or None
        1-based column of the word concerned, when there is one.
    source : str
        File name.
    count : int
        How many times it happened (one record per code; ``line`` is the first).
    """

    code: str
    message: str
    line: int | None = None
    column: int | None = None
    source: str = "<string>"
    count: int = 1

    def __str__(self) -> str:
        where = self.source
        if self.line is not None:
            where += f" line {self.line}"
        if self.column is not None:
            where += f" column {self.column}"
        if self.count > 1:
            return (f"{self.source}: {self.count} x {self.message} (first at line "
                    f"{self.line}) [{self.code}]")
        return f"{where}: {self.message} [{self.code}]"

    def to_dict(self) -> dict:
        """JSON-safe form."""
        return {"code": self.code, "message": self.message, "line": self.line,
                "column": self.column, "source": self.source, "count": self.count}


@dataclasses.dataclass(frozen=True, kw_only=True, slots=True)
class Move:
    """One XY move of the program: a path element and how it is travelled.

    Attributes
    ----------
    segment : Line or Arc
        The geometry in mm (:mod:`feeddrive.cnc.path`); ``segment.source_line`` is ``line``.
    feed_mm_min : float
        Programmed feed [mm/min] (for a rapid move: the modal F, not used; the machine's
        rapid rate applies).
    rapid : bool
        G0 (positioning at the machine's rapid rate).
    beam_on : bool
        Beam (M3/M4 with S > 0) on during the move.
    exact_stop : bool
        Stop at the end of this move (G61 mode or G9 in the block).
    tolerance_mm : float or None
        G64 P path tolerance [mm] at the end of this move; None when G64 had no P (no
        corner slowdown) or in exact-stop mode.
    power : float or None
        S value (None when never given).
    line : int
        1-based source line.
    n_number : int or None
        The block's N number, if any.
    z_mm : float or None
        Z after the move (program units converted to mm; None when never given).
    offset_mm : (x, y)
        Work-coordinate offset in effect (G54-G59.3 origin + G92 + G52): the programmed
        (work) coordinates are ``segment`` minus this; ``segment`` is continuous.
    comp_radius_mm : float
        Cutter (kerf) compensation radius applied to this move (0: none); ``segment`` is
        then the tool-centre path, offset from the programmed contour.
    """

    segment: Line | Arc
    feed_mm_min: float
    rapid: bool
    beam_on: bool
    exact_stop: bool
    tolerance_mm: float | None
    power: float | None
    line: int
    n_number: int | None = None
    z_mm: float | None = None
    offset_mm: tuple[float, float] = (0.0, 0.0)
    comp_radius_mm: float = 0.0

    @classmethod
    def trusted(cls, segment: Line | Arc, feed_mm_min: float, rapid: bool, beam_on: bool,
                exact_stop: bool, tolerance_mm: float | None, power: float | None, line: int,
                n_number: int | None, z_mm: float | None, offset_mm: tuple[float, float],
                comp_radius_mm: float) -> Move:
        """A move from the reader's checked values, every field in order, without the
        frozen ``__init__`` (the hot path: see :func:`~feeddrive.cnc.points.slot_setters`)."""
        m = object.__new__(cls)
        s = _MOVE_SLOTS
        s[0](m, segment)
        s[1](m, feed_mm_min)
        s[2](m, rapid)
        s[3](m, beam_on)
        s[4](m, exact_stop)
        s[5](m, tolerance_mm)
        s[6](m, power)
        s[7](m, line)
        s[8](m, n_number)
        s[9](m, z_mm)
        s[10](m, offset_mm)
        s[11](m, comp_radius_mm)
        return m

    @property
    def length_mm(self) -> float:
        """Length of the XY path element [mm]."""
        return self.segment.length_mm

    @property
    def cutting(self) -> bool:
        """A feed move with the beam on (what the part is made of)."""
        return self.beam_on and not self.rapid

    def to_dict(self) -> dict:
        """JSON-safe form."""
        return {"segment": self.segment.to_dict(), "feed_mm_min": self.feed_mm_min,
                "rapid": self.rapid, "beam_on": self.beam_on, "exact_stop": self.exact_stop,
                "tolerance_mm": self.tolerance_mm, "power": self.power, "line": self.line,
                "n_number": self.n_number, "z_mm": self.z_mm,
                "offset_mm": list(self.offset_mm), "comp_radius_mm": self.comp_radius_mm}


_MOVE_SLOTS = slot_setters(Move, tuple(f.name for f in dataclasses.fields(Move)))


@dataclasses.dataclass(frozen=True, kw_only=True)
class Dwell:
    """A G4 dwell: the axes stand still at ``position_mm`` for ``seconds``.

    Attributes
    ----------
    seconds : float
        Dwell time [s], >= 0.
    position_mm : (x, y)
        Where the axes stand [mm].
    beam_on : bool
        Beam state during the dwell (a pierce dwell when on).
    line : int
        1-based source line.
    """

    seconds: float
    position_mm: tuple[float, float]
    beam_on: bool
    line: int

    def to_dict(self) -> dict:
        """JSON-safe form."""
        return {"seconds": self.seconds, "position_mm": list(self.position_mm),
                "beam_on": self.beam_on, "line": self.line}


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class Program:
    """A part program as read: moves and dwells in program order, plus problems.

    Attributes
    ----------
    items : tuple of Move or Dwell
        In program order.
    problems : tuple of Problem
        Warnings (coded; see :class:`Problem`).
    source : str
        File name (or ``"<string>"``).
    units : {"mm", "inch"}
        Units the program was written in at its end (values here are all mm).
    program_number : int or None
        The first O number, if any.
    n_lines : int
        Number of source lines read.
    start_mm : (x, y)
        Assumed position before the first move [mm].
    dialect : str
        The dialect the program was read in (:mod:`feeddrive.cnc.dialect`).
    dialect_reason : str
        ``"option"`` or why auto-detection chose it.
    beam : dict
        The beam rule (``kind``, ``text`` ...) and ``reason``: how cut moves were told.
    ignored : tuple of (str, int, int)
        Words accepted that do not move XY: (kind, count, first line), in first-seen order.
    end : str
        What ended the program (``M2``, ``M30``, ``%``, ``end of file``).
    """

    items: tuple[Move | Dwell, ...]
    problems: tuple[Problem, ...]
    source: str
    units: str
    program_number: int | None
    n_lines: int
    start_mm: tuple[float, float] = (0.0, 0.0)
    dialect: str = "linuxcnc"
    dialect_reason: str = "option"
    beam: dict = dataclasses.field(default_factory=dict)
    ignored: tuple[tuple[str, int, int], ...] = ()
    end: str = "end of file"

    @property
    def moves(self) -> tuple[Move, ...]:
        """The moves only."""
        return tuple(i for i in self.items if isinstance(i, Move))

    @property
    def dwells(self) -> tuple[Dwell, ...]:
        """The dwells only."""
        return tuple(i for i in self.items if isinstance(i, Dwell))

    @property
    def segments(self) -> list[Line | Arc]:
        """Path elements of all moves (rapids included), in order."""
        return [m.segment for m in self.moves]

    def summary(self) -> dict:
        """Counts and lengths: what ``feeddrive program info`` prints (mm, s)."""
        moves = self.moves
        lengths = {"rapid": 0.0, "line": 0.0, "arc": 0.0}
        counts = {"rapid": 0, "line": 0, "arc": 0}
        beam_on_mm = 0.0
        pierces = 0
        prev_cut = False
        for m in moves:
            k = "rapid" if m.rapid else m.segment.kind
            lengths[k] += m.length_mm
            counts[k] += 1
            if m.cutting:
                beam_on_mm += m.length_mm
                if not prev_cut:
                    pierces += 1
            prev_cut = m.cutting
        xs, ys = _extent(self.segments)
        return {
            "n_moves": len(moves),
            "n_rapid": counts["rapid"], "n_line": counts["line"], "n_arc": counts["arc"],
            "n_dwell": len(self.dwells),
            "rapid_length_mm": lengths["rapid"],
            "feed_length_mm": lengths["line"] + lengths["arc"],
            "beam_on_length_mm": beam_on_mm,
            "pierce_count": pierces,
            "dwell_s": sum(d.seconds for d in self.dwells),
            "extent_mm": {"x_min": xs[0], "x_max": xs[1], "y_min": ys[0], "y_max": ys[1]},
        }

    def to_dict(self) -> dict:
        """JSON-safe form (summary, problems; not every move)."""
        return {"source": self.source, "units": self.units,
                "program_number": self.program_number, "n_lines": self.n_lines,
                "dialect": self.dialect, "dialect_reason": self.dialect_reason,
                "beam": self.beam, "end": self.end, **self.summary(),
                "ignored": [{"word": k, "count": n, "first_line": ln}
                            for k, n, ln in self.ignored],
                "problems": [p.to_dict() for p in self.problems]}

    def ignored_text(self) -> str:
        """``"M52 x6 (line 12), M6 x1 (line 3)"``: each ignored kind once, with its count."""
        return ", ".join(f"{k} x{n} (line {ln})" for k, n, ln in self.ignored)


# ----------------------------------------------------------------------------- geometry

def element_extent(seg: Line | Arc) -> tuple[float, float, float, float]:
    """Bounding box ``(x_min, x_max, y_min, y_max)`` of a path element [mm]."""
    if isinstance(seg, Line):
        (x0, y0), (x1, y1) = seg.start_mm, seg.end_mm
        return min(x0, x1), max(x0, x1), min(y0, y1), max(y0, y1)
    xs = [seg.start_mm[0], seg.end_mm[0]]
    ys = [seg.start_mm[1], seg.end_mm[1]]
    sweep = seg.sweep_rad
    a0 = seg.start_angle_rad
    cx, cy = seg.centre_mm
    r = seg.radius_mm
    for k in range(4):  # axis crossings at multiples of 90 degrees
        a = k * math.pi / 2
        rel = ((a - a0) * seg.sign) % (2 * math.pi)
        if rel <= abs(sweep):
            xs.append(cx + r * math.cos(a))
            ys.append(cy + r * math.sin(a))
    return min(xs), max(xs), min(ys), max(ys)


def _extent(segs: Sequence[Line | Arc]) -> tuple[tuple[float, float], tuple[float, float]]:
    if not segs:
        return (math.nan, math.nan), (math.nan, math.nan)
    boxes = [element_extent(s) for s in segs]
    return ((min(b[0] for b in boxes), max(b[1] for b in boxes)),
            (min(b[2] for b in boxes), max(b[3] for b in boxes)))
