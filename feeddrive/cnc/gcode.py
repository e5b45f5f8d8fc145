"""G-code part programs for 2D laser, plasma and waterjet cutting: a modal interpreter.

:func:`read_gcode` (a file) and :func:`parse_gcode` (a string) turn a part program into a
:class:`Program`: the XY path as :mod:`feeddrive.cnc.path` elements
(:class:`~feeddrive.cnc.path.Line`,
:class:`~feeddrive.cnc.path.Arc`) wrapped in :class:`Move` records that carry the feed, the beam
state, the rapid flag, the exact-stop flag and the source line; :class:`Dwell` records for
``G4``; and a list of coded :class:`Problem` records (warnings), in the manner of ezdxf's
``recover``: what could be read is returned, what was doubtful is reported, what would be
misread is refused. The records are defined in :mod:`feeddrive.cnc.program`, the
tokenizer in :mod:`feeddrive.cnc.tokens`; feed planning is :mod:`feeddrive.cnc.plan`.

Supported (RS274/NGC and Fanuc spelling)
----------------------------------------
* motion ``G0 G1 G2 G3`` (modal, also ``G00``/``G01``/...); arcs in I/J form (centre
  incremental from the start, ``G91.1``, the default; or absolute, ``G90.1``) and R form
  (``R > 0``: arc of at most 180 degrees; ``R < 0``: more than 180 degrees); full circles
  (I/J form with end point = start point); ``G80`` cancels the motion mode;
* ``G17`` (``G18``/``G19``: error), ``G20``/``G21`` (inch/mm; everything is converted to
  mm), ``G90``/``G91``, ``G94`` (feed per minute), ``G40`` (cutter compensation off),
  ``G54``-``G59`` (accepted, the program's own coordinates are used; warning for G55-G59);
* ``G4`` dwell: ``P`` in seconds (RS274/NGC, GRBL; ``dwell_p_units="ms"`` for Fanuc's
  milliseconds) or ``X`` in seconds (Fanuc);
* ``G61`` exact stop (modal), ``G9`` exact stop (this block), ``G64`` continuous path with
  optional tolerance ``P`` (mm or inch, as the program's units) - without ``P`` the feed is
  kept through corners as on a Fanuc control in cutting mode (the servo lag rounds them),
  with ``P`` the planner limits the corner speed (:mod:`feeddrive.cnc.plan`); ``G61.1`` is read
  as ``G61``;
* ``F`` (modal, units per minute), ``S`` (beam power), ``M3``/``M4`` (beam on when S > 0),
  ``M5`` (beam off), ``S0`` (beam off, GRBL laser style), ``M7``/``M8``/``M9`` (assist gas),
  ``M0``/``M1`` (warning), ``M2``/``M30`` (end; later lines ignored), ``T`` (warning);
* ``N`` line numbers, ``O`` program numbers, ``%``, comments, ``/`` block delete (warning:
  the block is executed), spaces inside words, CRLF, lower case (:mod:`feeddrive.cnc.tokens`);
* ``Z`` words: tracked and ignored for XY contouring (Z-only moves make no path element).

Refused with :class:`~feeddrive.errors.InputError` naming file, line and column
-------------------------------------------------------------------------------
parameters and expressions, o-word control flow, canned cycles (``G73 G76 G81``-``G89``),
cutter compensation ``G41``/``G42``, other planes, ``G93``/``G95``, ``G28``/``G30``/``G53``/
``G92``/``G10``, any other G or M code, letters other than
``F G I J K M N O P Q R S T X Y Z``, two codes of one modal group in a block, a word given
twice, ``G1``-``G3`` without a feed, axis words without a motion mode, arcs whose end point
is not on the circle (beyond ``arc_tolerance_mm``) and R-form full circles.

Beam state
----------
The beam is on for a move when ``M3`` or ``M4`` is active and the power ``S`` is > 0 (or
was never given: warning ``no-power``). ``M5`` or ``S0`` switches it off. Rapid moves carry
the beam state too; a rapid move with the beam on is reported (``rapid-beam-on``).
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path as FilePath

from feeddrive.cnc.path import Arc, Line
from feeddrive.cnc.program import Dwell, Move, Problem, Program, element_extent
from feeddrive.cnc.tokens import Block, Word, tokenize_line
from feeddrive.errors import InputError

# the records live in feeddrive.cnc.program; importable from here as the reader's output
__all__ = ["Dwell", "Move", "Problem", "Program", "element_extent", "parse_gcode",
           "read_gcode"]

MM_PER_INCH = 25.4
DWELL_P_UNITS = ("s", "ms")
_LETTERS = set("FGIJKMNOPQRSTXYZ")

# G codes by modal group (RS274/NGC table 4); value: the group name used in messages.
_G_GROUPS = {
    "G0": "motion", "G1": "motion", "G2": "motion", "G3": "motion", "G80": "motion",
    "G17": "plane",
    "G90": "distance", "G91": "distance",
    "G90.1": "arc distance", "G91.1": "arc distance",
    "G20": "units", "G21": "units",
    "G94": "feed mode",
    "G40": "cutter compensation",
    "G61": "path control", "G61.1": "path control", "G64": "path control",
    "G54": "coordinate system", "G55": "coordinate system", "G56": "coordinate system",
    "G57": "coordinate system", "G58": "coordinate system", "G59": "coordinate system",
    "G4": "non-modal", "G9": "non-modal exact stop",
}
_CAM = "; output plain G0/G1/G2/G3 moves from the CAM post-processor"
_G_REFUSED = {
    **{f"G{n}": "canned cycles are not supported" + _CAM
       for n in (73, 74, 76, 81, 82, 83, 84, 85, 86, 87, 88, 89)},
    **{c: "cutter compensation is not supported; let the CAM system offset the path by "
          "the kerf and use G40" for c in ("G41", "G42", "G41.1", "G42.1")},
    "G18": "only the XY plane (G17) is supported",
    "G19": "only the XY plane (G17) is supported",
    "G93": "inverse-time feed is not supported; use G94 with F in mm/min",
    "G95": "feed per revolution is not supported; use G94 with F in mm/min",
    "G28": "return to home is not supported" + _CAM,
    "G30": "return to home is not supported" + _CAM,
    "G53": "machine coordinates are not supported" + _CAM,
    "G92": "coordinate offsets are not supported" + _CAM,
    "G10": "setting offsets is not supported" + _CAM,
}
_M_GROUPS = {
    "M3": "spindle", "M4": "spindle", "M5": "spindle",
    "M7": "coolant", "M8": "coolant", "M9": "coolant",
    "M0": "stop", "M1": "stop", "M2": "stop", "M30": "stop",
}


# ----------------------------------------------------------------------------- reader

@dataclasses.dataclass
class _State:
    motion: str | None = None
    inch: bool | None = None
    incremental: bool = False
    arc_incremental: bool = True
    feed: float | None = None  # mm/min
    power: float | None = None
    spindle: str = "M5"
    exact_stop: bool = False
    tolerance_mm: float | None = None
    x: float = 0.0
    y: float = 0.0
    z: float | None = None
    ended: bool = False


class _Reader:
    def __init__(self, *, source: str, start_mm: tuple[float, float],
                 travel_mm: tuple[float, float] | None, dwell_p_units: str,
                 arc_tolerance_mm: float) -> None:
        self.source = source
        self.travel = travel_mm
        self.dwell_p_units = dwell_p_units
        self.arc_tol = arc_tolerance_mm
        self.st = _State(x=float(start_mm[0]), y=float(start_mm[1]))
        self.items: list[Move | Dwell] = []
        self.problems: list[Problem] = []
        self.program_number: int | None = None
        self._once: set[str] = set()
        self.n_lines = 0

    # -- messages
    def err(self, line: int, col: int | None, msg: str) -> InputError:
        where = f"{self.source} line {line}" + (f" column {col}" if col else "")
        return InputError(f"{where}: {msg}")

    def warn(self, code: str, msg: str, line: int | None = None, col: int | None = None,
             *, once: bool = False) -> None:
        if once:
            if code in self._once:
                return
            self._once.add(code)
        self.problems.append(Problem(code=code, message=msg, line=line, column=col,
                                     source=self.source))

    # -- units
    def mm(self, value: float) -> float:
        return value * MM_PER_INCH if self.st.inch else value

    # -- one block
    def block(self, b: Block) -> None:
        st = self.st
        if st.ended:
            if b.words:
                self.warn("after-end", "blocks after M2/M30 are ignored", b.line, once=True)
            return
        if b.percent or not b.words:
            return
        if b.block_delete:
            self.warn("block-delete", "'/' block delete: the block is executed (optional "
                      "block skip off)", b.line, 1)
        words: dict[str, Word] = {}
        gcodes: dict[str, Word] = {}
        mcodes: dict[str, Word] = {}
        for i, w in enumerate(b.words):
            if w.letter not in _LETTERS:
                raise self.err(b.line, w.column, f"unknown word {w.letter}{w.text} (letter "
                               f"{w.letter} is not supported; supported letters: "
                               f"{' '.join(sorted(_LETTERS))})")
            if w.letter == "G":
                code = w.code
                if code in _G_REFUSED:
                    raise self.err(b.line, w.column, f"{code}: {_G_REFUSED[code]}")
                group = _G_GROUPS.get(code)
                if group is None:
                    raise self.err(b.line, w.column, f"{code} is not supported (supported G "
                                   f"codes: {' '.join(sorted(_G_GROUPS, key=_gkey))})")
                if group in gcodes:
                    raise self.err(b.line, w.column, f"{gcodes[group].code} and {code} are "
                                   f"both in the {group} group; one per block")
                gcodes[group] = w
            elif w.letter == "M":
                code = w.code
                group = _M_GROUPS.get(code)
                if group is None:
                    raise self.err(b.line, w.column, f"{code} is not supported (supported M "
                                   f"codes: {' '.join(sorted(_M_GROUPS, key=_gkey))})")
                if group in mcodes and not {mcodes[group].code, code} <= {"M7", "M8"}:
                    raise self.err(b.line, w.column, f"{mcodes[group].code} and {code} are "
                                   f"both in the {group} group; one per block")
                mcodes[group + code if code in ("M7", "M8") else group] = w
            elif w.letter == "N":
                if i != 0 and not (i == 1 and b.words[0].letter == "O"):
                    raise self.err(b.line, w.column, "N line number must be the first word "
                                   "of the block")
                words["N"] = w
            else:
                if w.letter in words:
                    raise self.err(b.line, w.column, f"{w.letter} given twice in one block")
                words[w.letter] = w

        # program number
        if "O" in words:
            o = words.pop("O")
            if self.program_number is None:
                self.program_number = int(o.value)
        n_number = int(words.pop("N").value) if "N" in words else None

        # F, S, T (RS274/NGC order of execution: feed, spindle speed, tool, M codes ...)
        units_word = gcodes.get("units")
        if units_word is not None:  # units apply to this block's numbers too
            st.inch = units_word.code == "G20"
        if "F" in words:
            f = words.pop("F")
            if f.value < 0:
                raise self.err(b.line, f.column, f"F{f.text}: feed must be >= 0")
            if st.inch is None:
                self._assume_mm(b.line)
            st.feed = self.mm(f.value)
        if "S" in words:
            s = words.pop("S")
            if s.value < 0:
                raise self.err(b.line, s.column, f"S{s.text}: power must be >= 0")
            st.power = s.value
        if "T" in words:
            t = words.pop("T")
            self.warn("tool-ignored", f"T{t.text}: tool/technology selection is ignored",
                      b.line, t.column)
        if "spindle" in mcodes:
            st.spindle = mcodes["spindle"].code
        # coolant / assist gas: accepted, no effect on the path
        if "stop" in mcodes and mcodes["stop"].code in ("M0", "M1"):
            m = mcodes["stop"]
            self.warn("program-stop", f"{m.code}: program stop is ignored (no waiting time "
                      "in the estimate)", b.line, m.column)

        # dwell
        if "non-modal" in gcodes:
            if "motion" in gcodes and gcodes["motion"].code != "G80":
                raise self.err(b.line, gcodes["motion"].column,
                               "G4 and a motion code in one block; put the dwell on its "
                               "own line")
            self._dwell(b, words)
            words.clear()

        # plane, units, cutter comp, path control, distance modes
        if "path control" in gcodes:
            w = gcodes["path control"]
            if w.code == "G64":
                st.exact_stop = False
                if "P" in words:
                    p = words.pop("P")
                    if p.value < 0:
                        raise self.err(b.line, p.column, f"G64 P{p.text}: tolerance must "
                                       "be >= 0")
                    if st.inch is None:
                        self._assume_mm(b.line)
                    st.tolerance_mm = self.mm(p.value) if p.value > 0 else None
                else:
                    st.tolerance_mm = None
                if "Q" in words:
                    q = words.pop("Q")
                    self.warn("g64-q-ignored", f"G64 Q{q.text}: naive CAM tolerance is "
                              "ignored", b.line, q.column)
            else:
                st.exact_stop = True
                st.tolerance_mm = None
        if "coordinate system" in gcodes and gcodes["coordinate system"].code != "G54":
            w = gcodes["coordinate system"]
            self.warn("work-offset", f"{w.code}: work offset is not applied; the "
                      "program's coordinates are used as they are", b.line, w.column)
        if "distance" in gcodes:
            st.incremental = gcodes["distance"].code == "G91"
        if "arc distance" in gcodes:
            st.arc_incremental = gcodes["arc distance"].code == "G91.1"
        if "motion" in gcodes:
            st.motion = None if gcodes["motion"].code == "G80" else gcodes["motion"].code

        exact_once = "non-modal exact stop" in gcodes
        self._motion(b, words, n_number, exact_once, gcodes.get("motion"))

        if "stop" in mcodes and mcodes["stop"].code in ("M2", "M30"):
            st.ended = True

    def _assume_mm(self, line: int) -> None:
        self.st.inch = False
        self.warn("units-assumed", "no G20/G21 before the first dimension: mm (G21) "
                  "assumed", line, once=True)

    def _dwell(self, b: Block, words: dict[str, Word]) -> None:
        st = self.st
        if "P" in words and "X" in words:
            raise self.err(b.line, words["X"].column, "G4 with both P and X; give one")
        w = words.get("P") or words.get("X")
        if w is None:
            raise self.err(b.line, None, "G4 without P (dwell time)")
        extra = sorted(set(words) - {w.letter})
        if extra:
            raise self.err(b.line, words[extra[0]].column,
                           f"{extra[0]} word not allowed with G4")
        if w.value < 0:
            raise self.err(b.line, w.column, f"G4 {w.letter}{w.text}: dwell must be >= 0")
        seconds = w.value / 1000.0 if (w.letter == "P" and self.dwell_p_units == "ms") \
            else w.value
        self.items.append(Dwell(seconds=seconds, position_mm=(st.x, st.y),
                                beam_on=self._beam_on(b.line), line=b.line))

    def _beam_on(self, line: int) -> bool:
        st = self.st
        if st.spindle not in ("M3", "M4"):
            return False
        if st.power is None:
            self.warn("no-power", f"{st.spindle} without S: beam taken as on", line,
                      once=True)
            return True
        return st.power > 0

    def _motion(self, b: Block, words: dict[str, Word], n_number: int | None,
                exact_once: bool, motion_word: Word | None) -> None:
        st = self.st
        axes = {k: words.pop(k) for k in ("X", "Y", "Z") if k in words}
        arcw = {k: words.pop(k) for k in ("I", "J", "K", "R") if k in words}
        for k in ("P", "Q"):
            if k in words:
                w = words[k]
                raise self.err(b.line, w.column, f"{k}{w.text}: {k} word is only used with "
                               "G4 or G64 here" + ("; multi-turn arcs (G2/G3 P) are not "
                                                   "supported" if k == "P" else ""))
        if not axes:
            if arcw:
                w = next(iter(arcw.values()))
                if st.motion in ("G2", "G3") and "R" not in arcw:
                    pass  # full circle at the current point (I/J only)
                else:
                    raise self.err(b.line, w.column, f"{w.letter}{w.text} without an end "
                                   "point or an arc motion")
            else:
                return
        if st.motion is None:
            w = next(iter(axes.values())) if axes else next(iter(arcw.values()))
            raise self.err(b.line, w.column, "axis words but no motion mode (G0/G1/G2/G3) "
                           "is active")
        if st.inch is None:
            self._assume_mm(b.line)
        if st.motion in ("G0", "G1") and arcw:
            w = next(iter(arcw.values()))
            raise self.err(b.line, w.column, f"{w.letter} word with {st.motion}; arc words "
                           "need G2/G3")

        x0, y0 = st.x, st.y
        x1, y1 = x0, y0
        if "X" in axes:
            x1 = x0 + self.mm(axes["X"].value) if st.incremental else self.mm(axes["X"].value)
        if "Y" in axes:
            y1 = y0 + self.mm(axes["Y"].value) if st.incremental else self.mm(axes["Y"].value)
        if "Z" in axes:
            z = self.mm(axes["Z"].value)
            st.z = (st.z or 0.0) + z if st.incremental else z

        rapid = st.motion == "G0"
        if not rapid and not st.feed:
            raise self.err(b.line, (motion_word or next(iter(axes.values()))).column,
                           f"{st.motion} with no feed rate: give F (mm/min or inch/min) "
                           "before the first feed move")
        beam = self._beam_on(b.line)
        if rapid and beam:
            self.warn("rapid-beam-on", "G0 with the beam on (GRBL laser mode switches it off "
                      "for G0; other controls cut)", b.line, once=True)
        line_no = b.line
        if st.motion in ("G2", "G3"):
            seg = self._arc(b, (x0, y0), (x1, y1), arcw)
        else:
            if math.hypot(x1 - x0, y1 - y0) <= 1e-9:
                if "X" in axes or "Y" in axes:
                    self.warn("zero-length", f"{st.motion} to the current point: no XY "
                              "move", line_no)
                st.x, st.y = x1, y1
                return
            seg = Line(start_mm=(x0, y0), end_mm=(x1, y1), source_line=line_no)
        move = Move(segment=seg, feed_mm_min=float(st.feed or 0.0), rapid=rapid,
                    beam_on=beam, exact_stop=st.exact_stop or exact_once,
                    tolerance_mm=None if st.exact_stop else st.tolerance_mm,
                    power=st.power, line=line_no, n_number=n_number, z_mm=st.z)
        self.items.append(move)
        self._check_travel(seg, line_no)
        st.x, st.y = x1, y1

    def _arc(self, b: Block, p0: tuple[float, float], p1: tuple[float, float],
             arcw: dict[str, Word]) -> Arc:
        st = self.st
        direction = "cw" if st.motion == "G2" else "ccw"
        if "K" in arcw:
            k = arcw.pop("K")
            self.warn("k-ignored", f"K{k.text} with a G17 arc is ignored", b.line, k.column)
        if "R" in arcw and ("I" in arcw or "J" in arcw):
            w = arcw["R"]
            raise self.err(b.line, w.column, "R together with I/J; give one arc form")
        full = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) <= 5e-4  # half the 1 um increment
        if "R" in arcw:
            w = arcw["R"]
            r = self.mm(w.value)
            if full:
                raise self.err(b.line, w.column, "R-form arc with end point = start point "
                               "(a full circle) is undefined; use I/J")
            if r == 0:
                raise self.err(b.line, w.column, "R0 is not a radius")
            half = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) / 2
            if abs(r) < half:
                if half - abs(r) > self.arc_tol:
                    raise self.err(b.line, w.column, f"R{w.text}: |R| = {abs(r):.6g} mm is "
                                   f"smaller than half the chord ({half:.6g} mm)")
                self.warn("arc-radius", f"R{w.text} is {half - abs(r):.3g} mm short of half "
                          "the chord: taken as a half circle", b.line, w.column)
                r = math.copysign(half, r)
            return Arc.from_radius(start_mm=p0, end_mm=p1, radius_mm=r, direction=direction,
                                   source_line=b.line)
        if "I" not in arcw and "J" not in arcw:
            raise self.err(b.line, None, f"{st.motion} without I/J or R")
        i = self.mm(arcw["I"].value) if "I" in arcw else None
        j = self.mm(arcw["J"].value) if "J" in arcw else None
        if st.arc_incremental:
            c = (p0[0] + (i or 0.0), p0[1] + (j or 0.0))
        else:  # G90.1: a missing I or J means the start's coordinate (RS274/NGC)
            c = (p0[0] if i is None else i, p0[1] if j is None else j)
        r0 = math.hypot(p0[0] - c[0], p0[1] - c[1])
        col = (arcw.get("I") or arcw.get("J")).column
        if r0 <= 1e-9:
            raise self.err(b.line, col, "arc centre at the start point (radius 0)")
        if full:
            return Arc(centre_mm=c, radius_mm=r0, start_angle_rad=math.atan2(
                p0[1] - c[1], p0[0] - c[0]), end_angle_rad=math.atan2(p0[1] - c[1],
                                                                      p0[0] - c[0]),
                direction=direction, source_line=b.line)
        r1 = math.hypot(p1[0] - c[0], p1[1] - c[1])
        if abs(r1 - r0) > self.arc_tol:
            raise self.err(b.line, col, f"arc end point is {r1:.6g} mm from the centre, the "
                           f"start point {r0:.6g} mm (difference {abs(r1 - r0):.3g} mm > "
                           f"{self.arc_tol:g} mm); check I/J and G90.1/G91.1")
        if abs(r1 - r0) > 1e-6:
            # move the centre to the nearest point of the chord's bisector: both ends on
            # the circle, centre within the tolerance of the programmed one
            c = _centre_on_bisector(p0, p1, c)
            self.warn("arc-radius", f"arc end radius differs by {abs(r1 - r0):.3g} mm: "
                      "centre moved onto the bisector", b.line, col)
        return Arc.from_centre(start_mm=p0, end_mm=p1, centre_mm=c, direction=direction,
                               radius_tol_mm=max(1e-6, 1e-9 * r0), source_line=b.line)

    def _check_travel(self, seg: Line | Arc, line: int) -> None:
        if self.travel is None:
            return
        x0, x1, y0, y1 = element_extent(seg)
        tx, ty = self.travel
        tol = 1e-9
        if x0 < -tol or y0 < -tol or x1 > tx + tol or y1 > ty + tol:
            self.warn("beyond-travel", f"move reaches X {x0:.3f}..{x1:.3f} Y {y0:.3f}.."
                      f"{y1:.3f} mm, outside the travel X 0..{tx:g} Y 0..{ty:g} mm (program "
                      "zero taken as machine zero)", line, once=True)

    def finish(self) -> Program:
        return Program(items=tuple(self.items), problems=tuple(self.problems),
                       source=self.source, units="inch" if self.st.inch else "mm",
                       program_number=self.program_number, n_lines=self.n_lines,
                       start_mm=(self.items[0].segment.start_mm if self.items and isinstance(
                           self.items[0], Move) else (self.st.x, self.st.y)))


def _gkey(code: str) -> tuple[str, float]:
    return code[0], float(code[1:])


def _centre_on_bisector(p0: tuple[float, float], p1: tuple[float, float],
                        c: tuple[float, float]) -> tuple[float, float]:
    mx, my = (p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    n = math.hypot(dx, dy)
    nx, ny = -dy / n, dx / n
    t = (c[0] - mx) * nx + (c[1] - my) * ny
    return mx + t * nx, my + t * ny


def parse_gcode(
    text: str,
    *,
    source: str = "<string>",
    start_mm: tuple[float, float] = (0.0, 0.0),
    travel_mm: tuple[float, float] | None = None,
    dwell_p_units: str = "s",
    arc_tolerance_mm: float = 0.01,
) -> Program:
    """Read a G-code part program from a string.

    Parameters
    ----------
    text : str
        The program (any line endings).
    source : str
        Name used in messages.
    start_mm : (x, y)
        Position before the first move [mm] (the machine's position is not in the file).
    travel_mm : (x, y) or None
        Axis travel [mm]; moves outside ``0..travel`` (program zero taken as machine
        zero) are reported as ``beyond-travel`` problems, not refused.
    dwell_p_units : {"s", "ms"}
        Unit of ``G4 P``: seconds (RS274/NGC, GRBL, LinuxCNC) or milliseconds (Fanuc).
    arc_tolerance_mm : float
        Largest accepted difference of an I/J arc's start and end radius, and of a too
        small R, [mm]; beyond it the arc is refused.

    Returns
    -------
    Program
        Moves, dwells and coded problems.

    Raises
    ------
    InputError
        Unsupported or malformed G-code; the message names the source, line and column.

    Examples
    --------
    >>> p = parse_gcode("G21 G90 M3 S1000\\nG1 X10 F2000\\nG3 X10 Y0 I-5 J0\\nM5")
    >>> [m.segment.kind for m in p.moves], round(p.moves[1].length_mm, 4)
    (['line', 'arc'], 31.4159)
    """
    if dwell_p_units not in DWELL_P_UNITS:
        raise InputError(f"dwell_p_units: expected one of {', '.join(DWELL_P_UNITS)}, got "
                         f"{dwell_p_units!r}")
    if not (arc_tolerance_mm > 0):
        raise InputError(f"arc_tolerance_mm: must be > 0, got {arc_tolerance_mm}")
    reader = _Reader(source=source, start_mm=start_mm, travel_mm=travel_mm,
                     dwell_p_units=dwell_p_units, arc_tolerance_mm=arc_tolerance_mm)
    lines = text.splitlines()
    reader.n_lines = len(lines)
    for number, raw in enumerate(lines, start=1):
        reader.block(tokenize_line(raw, line=number, source=source))
    if not reader.items:
        reader.warn("no-moves", "the program has no XY moves")
    return reader.finish()


def read_gcode(path: str | os.PathLike, **options: object) -> Program:
    """Read a G-code part program file (see :func:`parse_gcode` for the options).

    Raises
    ------
    InputError
        Missing or unreadable file, binary data, or unsupported G-code.
    """
    path = FilePath(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    if "\x00" in text:
        raise InputError(f"{path}: not a text file (NUL bytes)")
    return parse_gcode(text, source=str(path.name), **options)  # type: ignore[arg-type]
