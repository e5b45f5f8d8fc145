"""Motion of the modal machine: lines, arcs, G28/G30/G53, dwells, cutter compensation.

:class:`Motion` holds the position (machine coordinates, mm), builds the path elements of
:mod:`feeddrive.cnc.path` from a block's axis and arc words, decides per move whether the
beam is on (:class:`~feeddrive.cnc.dialect.BeamRule`), buffers the moves of a compensated
span (G41/G42 .. G40) and hands them to :func:`feeddrive.cnc.kerf.compensate`, checks the
travel, and counts repeated warnings and ignored words (one line each in the report, with
the count and the first line).
"""

from __future__ import annotations

import math

from feeddrive.cnc.arc_words import arc_from_words
from feeddrive.cnc.limits import MAX_COORDINATE_MM
from feeddrive.cnc.path import Arc, Line
from feeddrive.cnc.program import Dwell, Move, Problem, element_extent
from feeddrive.cnc.spline_words import spline_from_words
from feeddrive.cnc.tokens import Block

__all__ = ["Motion"]

_ROTARY = frozenset("ABCUVW")
_MOTION_LETTERS = frozenset("XYZIJKRABCUVW")


class Motion:
    """Position, records, warnings and the compensated span (see the module docstring)."""

    def __init__(self, *, source: str, start_mm: tuple[float, float],
                 travel_mm: tuple[float, float] | None, arc_tolerance_mm: float) -> None:
        self.source = source
        self.position = [float(start_mm[0]), float(start_mm[1]), 0.0]
        self.tool = (float(start_mm[0]), float(start_mm[1]))
        self.z_given = False
        self.travel = travel_mm
        self.arc_tol = arc_tolerance_mm
        self.items: list[Move | Dwell] = []
        self.problems: dict[str, list] = {}
        self._arc_off_mm = 0.0
        #: the first control point of a G5 without I/J, from the current point (spline_words)
        self.spline_ij = (0.0, 0.0)
        self.ignored_words: dict[str, list[int]] = {}
        self.comp_side: str | None = None
        self.comp_radius = 0.0
        self.span: list[tuple] = []
        self.span_start = self.tool
        self.span_line = 0

    # ---------------------------------------------------------------- bookkeeping
    def warn(self, code: str, message: str, line: int | None, column: int | None = None) -> None:
        entry = self.problems.get(code)
        if entry is None:
            self.problems[code] = [message, line, column, 1]
        else:
            entry[3] += 1

    def arc_off_circle(self, off_mm: float, line: int) -> None:
        """An arc's programmed end ``off_mm`` off its circle (:mod:`feeddrive.cnc.arc_words`):
        one warning with the count and the largest difference."""
        entry = self.problems.get("arc-radius")
        if entry is not None and off_mm <= self._arc_off_mm:
            entry[3] += 1
            return
        self._arc_off_mm = off_mm
        message = (f"arc end point off its circle (the largest by {off_mm * 1e3:.3g} µm): "
                   "the arc keeps its centre and start radius and ends on the ray to the "
                   "programmed end; the next move starts there (the controller cuts a spiral)")
        if entry is None:
            self.problems["arc-radius"] = [message, line, None, 1]
        else:
            entry[0] = message
            entry[3] += 1

    def ignored(self, key: str, line: int) -> None:
        entry = self.ignored_words.get(key)
        if entry is None:
            self.ignored_words[key] = [1, line]
        else:
            entry[0] += 1

    def problem_records(self) -> tuple[Problem, ...]:
        return tuple(Problem(code=c, message=m, line=ln, column=col, source=self.source,
                             count=n) for c, (m, ln, col, n) in self.problems.items())

    # ---------------------------------------------------------------- beam
    def beam_on(self, modal, rapid: bool, line: int) -> bool:  # noqa: ANN001 - Modal
        rule = modal.beam
        if rapid and not modal.dialect.rapid_cuts and modal.laser_mode:
            return False
        kind = rule.kind
        if kind == "spindle":
            state = modal.spindle.get(0, "M5")
            if state not in ("M3", "M4"):
                return False
            if modal.power is None:
                self.warn("no-power", f"{state} without S: beam taken as on", line)
                return True
            return modal.power > 0
        if kind == "output":
            return modal.outputs.get(rule.number, False)
        if kind == "analog":
            return modal.analog.get(rule.number, 0.0) > 0
        if kind == "mcode":
            return modal.mcode_on and (modal.power is None or modal.power > 0)
        if kind == "z":
            return self.z_given and self.position[2] < rule.z_mm
        if kind == "tool":
            return modal.tool == rule.number
        return not rapid

    # ---------------------------------------------------------------- records
    def _emit(self, modal, seg, rapid: bool, line: int, n_number: int | None,  # noqa: ANN001
              feed: float, exact_once: bool, end_mm: tuple[float, float] | None = None) -> None:
        beam = self.beam_on(modal, rapid, line)
        if rapid and beam:
            self.warn("rapid-beam-on", "G0 with the beam on: the rapid move cuts (grbl and "
                      "Marlin laser modes switch the beam off for G0)", line)
        off = modal._offset or modal.offset()
        exact = modal.exact_stop
        if self.comp_side is not None and self.comp_radius > 0:
            fields = dict(feed_mm_min=feed, rapid=rapid, beam_on=beam,
                          exact_stop=exact or exact_once,
                          tolerance_mm=None if exact else modal.tolerance_mm,
                          power=modal.power, line=line, n_number=n_number,
                          z_mm=self.position[2] if self.z_given else None,
                          offset_mm=(off[0], off[1]), comp_radius_mm=self.comp_radius)
            self.span.append(("move", seg, fields, end_mm))
            return
        self.items.append(Move.trusted(  # the fields as the reader checked them
            seg, feed, rapid, beam, exact or exact_once, None if exact else modal.tolerance_mm,
            modal.power, line, n_number, self.position[2] if self.z_given else None,
            (off[0], off[1]), 0.0))
        if self.travel is not None:
            self._check_travel(seg, line)
        self.tool = seg.end_mm

    def dwell(self, modal, seconds: float, line: int) -> None:  # noqa: ANN001
        beam = self.beam_on(modal, False, line)
        if self.comp_side is not None and self.comp_radius > 0:
            self.span.append(("dwell", seconds, beam, line))
            return
        self.items.append(Dwell(seconds=seconds, position_mm=self.tool, beam_on=beam,
                                line=line))

    def _check_travel(self, seg, line: int) -> None:  # noqa: ANN001
        if self.travel is None:
            return
        x0, x1, y0, y1 = element_extent(seg)
        tx, ty = self.travel
        if x0 < -1e-9 or y0 < -1e-9 or x1 > tx + 1e-9 or y1 > ty + 1e-9:
            self.warn("beyond-travel", f"move reaches X {x0:.3f}..{x1:.3f} Y {y0:.3f}.."
                      f"{y1:.3f} mm, outside the travel X 0..{tx:g} Y 0..{ty:g} mm (the "
                      "start point taken as machine zero)", line)

    # ---------------------------------------------------------------- compensation
    def comp_on(self, side: str, radius_mm: float, line: int) -> None:
        self.comp_side, self.comp_radius = side, radius_mm
        self.span, self.span_start, self.span_line = [], self.tool, line

    def comp_off(self, line: int) -> None:
        self.flush_comp(line)
        self.comp_side, self.comp_radius = None, 0.0

    def flush_comp(self, line: int | None) -> None:
        if not self.span:
            return
        from feeddrive.cnc.kerf import Programmed, compensate

        moves = [e for e in self.span if e[0] == "move"]
        if moves:
            out = compensate([Programmed(segment=seg, rapid=f["rapid"], line=f["line"],
                                         end_mm=end) for _, seg, f, end in moves],
                             side=self.comp_side or "left",
                             radius_mm=self.comp_radius, start_mm=self.span_start,
                             source=self.source)
        k = 0
        for entry in self.span:
            if entry[0] == "dwell":
                _, seconds, beam, ln = entry
                self.items.append(Dwell(seconds=seconds, position_mm=self.tool,
                                        beam_on=beam, line=ln))
                continue
            fields = entry[2]
            for seg in out[k]:
                self.items.append(Move(segment=seg, **fields))
                self._check_travel(seg, fields["line"])
                self.tool = seg.end_mm
            k += 1
        self.span = []

    # ---------------------------------------------------------------- one block's motion
    def move(self, modal, b: Block, values: dict, gs: dict, nonmodal: str | None) -> None:  # noqa: ANN001
        if not (_MOTION_LETTERS.intersection(values) or nonmodal in ("G28", "G30")):
            return
        for k in _ROTARY.intersection(values):
            v, w = values.pop(k)
            if abs(v - modal.rotary[k]) > 1e-9:
                raise modal.err(b, w.pos, f"{k}{v:g}: motion of the {k} axis - a rotary "
                                "or extra axis is not a 2-D XY cutting program")
        axes = {k: values.pop(k) for k in ("X", "Y", "Z") if k in values}
        arcw = {k: values.pop(k) for k in ("I", "J", "K", "R") if k in values}
        n_number = int(b.words[0].constant) if b.words and b.words[0].letter == "N" else None
        exact_once = nonmodal == "G9"
        if nonmodal in ("G28", "G30"):
            self._home(modal, b, nonmodal, axes, n_number)
            return
        if not axes and not (arcw and modal.motion_code in ("G2", "G3")):
            if arcw:
                w = next(iter(arcw.values()))[1]
                raise modal.err(b, w.pos, f"{w.letter} word without an end point or an arc "
                                "motion")
            return
        code = modal.motion_code
        if code is None:
            w = next(iter(axes.values()))[1] if axes else next(iter(arcw.values()))[1]
            raise modal.err(b, w.pos, "axis words but no motion mode (G0/G1/G2/G3) is active")
        modal._need_units(b)
        target = list(self.position)
        off = modal.offset()
        idx = {"X": 0, "Y": 1, "Z": 2}
        for k, (v, _) in axes.items():
            i = idx[k]
            if nonmodal == "G53":
                target[i] = modal.mm(v)
            elif modal.incremental:
                target[i] = self.position[i] + modal.mm(v)
            else:
                target[i] = modal.mm(v) + off[i]
        if "Z" in axes:
            self.z_given = True
        if max(abs(target[0]), abs(target[1]), abs(target[2])) > MAX_COORDINATE_MM:
            k, (v, w) = next(iter(axes.items()))
            raise modal.err(b, w.pos, f"{k}{v:g}: a position beyond 1000 m is not a machine "
                            "coordinate; check the number and the units (G20/G21)")
        rapid = code == "G0"
        if code in ("G0", "G1") and arcw:
            w = next(iter(arcw.values()))[1]
            raise modal.err(b, w.pos, f"{w.letter} word with {code}; arc words need G2/G3")
        feed = modal.feed
        if not rapid and not feed:
            w = gs["motion"][1] if "motion" in gs else next(iter({**axes, **arcw}.values()))[1]
            raise modal.err(b, w.pos, f"{code} with no feed rate: give F (mm/min or inch/min)"
                            " before the first feed move")
        # in a compensated span the programmed path is kept; the tool path comes at G40
        start = self.tool if self.comp_side is None else (self.position[0], self.position[1])
        end = (target[0], target[1])
        if code in ("G2", "G3"):
            if modal.plane != "G17":
                raise modal.err(b, gs.get("motion", (None, b.words[0]))[1].pos,
                                f"{code} in the {modal.plane} plane: only XY arcs (G17) are "
                                "2-D cutting")
            turns = 1
            if "P" in values:
                p, pw = values.pop("P")
                turns = int(round(p))
                if turns < 1 or abs(p - turns) > 1e-9:
                    raise modal.err(b, pw.pos, f"P{p:g}: the number of turns must be a "
                                    "positive integer")
            segs = arc_from_words(modal, b, code, start, end, self.position, arcw, turns,
                                  self.arc_tol, self)
        elif code in ("G5", "G5.1"):
            segs = self._spline(modal, b, code, start, end, axes, arcw, values)
            if not segs:
                self.position = target
                self.warn("zero-length", "zero-length XY moves dropped", b.line)
                return
        else:
            # zero length in programmed positions (the tool may be off by an arc's radius
            # difference, arc_words)
            if math.hypot(end[0] - self.position[0], end[1] - self.position[1]) <= 1e-9:
                self.position = target
                if "X" in axes or "Y" in axes:
                    self.warn("zero-length", "zero-length XY moves dropped", b.line)
                return
            segs = [Line(start_mm=start, end_mm=end, source_line=b.line)]
        self.position = target
        f = feed or 0.0
        if modal.inverse_time and not rapid:
            f = (feed or 0.0) * sum(s.length_mm for s in segs)
        # an arc's programmed end, when it is off the circle: compensated as its end
        end_mm = end if (self.comp_side is not None and isinstance(segs[-1], Arc)
                         and math.dist(segs[-1].end_mm, end) > 1e-9) else None
        for k, seg in enumerate(segs):
            self._emit(modal, seg, rapid=rapid, line=b.line, n_number=n_number, feed=f,
                       exact_once=exact_once, end_mm=end_mm if k == len(segs) - 1 else None)

    def _spline(self, modal, b: Block, code: str, start: tuple, end: tuple,  # noqa: ANN001
                axes: dict, arcw: dict, values: dict) -> list:
        """The lines of a G5/G5.1 block (:mod:`feeddrive.cnc.spline_words`), after the
        checks LinuxCNC makes."""
        where = next(iter(axes.values()))[1].pos
        if modal.plane != "G17":
            raise modal.err(b, where, f"{code} in the {modal.plane} plane: splines must be in "
                            "the XY plane (G17)")
        if self.comp_side is not None:
            raise modal.err(b, where, f"{code} with cutter compensation on: LinuxCNC cannot "
                            "convert a spline with cutter radius compensation; give G40 first")
        if "Z" in axes:
            raise modal.err(b, axes["Z"][1].pos, f"{code} with Z: splines may not have motion "
                            "in Z")
        for k in ("K", "R"):
            if k in arcw:
                raise modal.err(b, arcw[k][1].pos, f"{k} word with {code}; a spline takes I J "
                                "(and P Q for G5)")
        words = dict(arcw)
        for k in ("P", "Q"):
            if k in values:
                words[k] = values.pop(k)
        return spline_from_words(modal, b, code, start, end, self.position, words, self)

    def _home(self, modal, b: Block, code: str, axes: dict, n_number: int | None) -> None:  # noqa: ANN001
        if self.comp_side is not None:
            raise modal.err(b, None, f"{code} with cutter compensation on; give G40 first")
        idx = {"X": 0, "Y": 1, "Z": 2}
        off = modal.offset()
        if axes:  # the intermediate point, in program coordinates
            mid = list(self.position)
            for k, (v, _) in axes.items():
                i = idx[k]
                mid[i] = self.position[i] + modal.mm(v) if modal.incremental \
                    else modal.mm(v) + off[i]
            self._rapid_to(modal, b, mid, n_number)
        home = modal.stored[code]
        final = list(self.position)
        for k in (axes or idx):
            final[idx[k]] = home[idx[k]]
        self._rapid_to(modal, b, final, n_number)

    def _rapid_to(self, modal, b: Block, target: list, n_number: int | None) -> None:  # noqa: ANN001
        start = self.tool
        self.position = list(target)
        if math.hypot(target[0] - start[0], target[1] - start[1]) > 1e-9:
            self._emit(modal, Line(start_mm=start, end_mm=(target[0], target[1]),
                                   source_line=b.line), rapid=True, line=b.line,
                       n_number=n_number, feed=modal.feed or 0.0, exact_once=False)

