"""The modal machine: one block's words -> state changes, moves and dwells.

Executes a block's words in the order of the RS274/NGC manual (sec. 3.8, "Order of
execution"): parameter settings (after every value of the line is read), feed mode, F, S,
T, M6, spindle, coolant, overrides, dwell, plane, units, cutter compensation, tool length,
coordinate system, path control, distance mode, G10/G28/G30/G92/G52, motion, stop.
Positions are kept in machine coordinates (the work coordinates plus the G54-G59.3 origin,
the G92 offset and Fanuc's G52 shift), so that the path stays continuous when a program
changes its offsets; each move carries the offset in effect. Geometry and cutter
compensation are in :mod:`feeddrive.cnc.motion`.
"""

from __future__ import annotations

from collections.abc import Mapping

from feeddrive.cnc import parameters as P
from feeddrive.cnc.dialect import BeamRule, Dialect
from feeddrive.cnc.limits import MIN_FEED, MM_PER_INCH
from feeddrive.cnc.modal_words import Words
from feeddrive.cnc.motion import Motion
from feeddrive.cnc.parameters import Parameters
from feeddrive.cnc.tokens import Block, Word
from feeddrive.errors import InputError

__all__ = ["Modal", "MM_PER_INCH"]


# G codes by modal group (LinuxCNC manual, "Modal groups"); Fanuc's G9 and G52 added.
_G_GROUP = {
    **{c: "motion" for c in ("G0", "G1", "G2", "G3", "G5", "G5.1", "G80")},
    **{c: "plane" for c in ("G17", "G18", "G19")},
    "G90": "distance", "G91": "distance", "G90.1": "arc distance", "G91.1": "arc distance",
    "G93": "feed mode", "G94": "feed mode", "G20": "units", "G21": "units",
    **{c: "cutter compensation" for c in ("G40", "G41", "G42", "G41.1", "G42.1")},
    **{c: "tool length" for c in ("G43", "G43.1", "G43.2", "G49")},
    **{c: "coordinate system" for c in ("G54", "G55", "G56", "G57", "G58", "G59", "G59.1",
                                        "G59.2", "G59.3")},
    "G61": "path control", "G61.1": "path control", "G64": "path control",
    "G98": "canned return", "G99": "canned return", "G96": "spindle mode", "G97": "spindle mode",
    "G7": "lathe", "G8": "lathe", "G15": "polar", "G16": "polar",
    **{c: "non-modal" for c in ("G4", "G10", "G28", "G28.1", "G30", "G30.1", "G52", "G53",
                                "G92", "G92.1", "G92.2", "G92.3", "G9", "G65")},
}
_CS = ("G54", "G55", "G56", "G57", "G58", "G59", "G59.1", "G59.2", "G59.3")
_CAM = "; output plain G0/G1/G2/G3 cutting moves from the CAM post-processor"
_G_REFUSED = {
    **{f"G{n}": "canned drilling cycles are not 2-D cutting" + _CAM
       for n in (73, 74, 76, 81, 82, 83, 84, 85, 86, 87, 88, 89)},
    **{f"G38.{k}": "probing is not 2-D cutting; remove the probing cycle" for k in (2, 3, 4, 5)},
    "G33": "spindle-synchronised motion is not 2-D cutting",
    "G33.1": "rigid tapping is not 2-D cutting",
    "G95": "feed per revolution has no meaning for a beam; use G94 with F in mm/min",
    "G5.2": "NURBS (G5.2) are not supported yet; output lines, arcs or G5 splines",
    "G2.1": "helical interpolation in another plane is not 2-D cutting",
}
_M_GROUP = {"M0": "stop", "M1": "stop", "M2": "stop", "M30": "stop", "M60": "stop",
            "M3": "spindle", "M4": "spindle", "M5": "spindle", "M6": "tool change",
            "M7": "coolant", "M8": "coolant", "M9": "coolant", "M98": "subprogram",
            "M99": "subprogram"}
#: letters that never move XY; kept only for the listing of ignored words
_PASSIVE = frozenset("DHLQT$")


def code_of(letter: str, value: float) -> str:
    """``G`` and 90.1 -> ``"G90.1"``, 1.0 -> ``"G1"`` (tenths, as LinuxCNC reads codes)."""
    tenths = round(value * 10)
    return f"{letter}{tenths // 10}" if tenths % 10 == 0 else f"{letter}{tenths / 10:g}"


class Modal(Words):
    """The modal state and its records; :meth:`block` runs one block.

    Returns from :meth:`block`: None, or a subprogram jump for the driver (``("M98", n,
    repeats, {})``, ``("G65", n, repeats, args)``, ``("M99",)``).
    """

    def __init__(self, *, source: str, dialect: Dialect, beam: BeamRule, params: Parameters,
                 motion: Motion, dwell_p_units: str, home_mm: tuple[float, float],
                 kerf_mm: float | None, kerf_table: Mapping[int, float]) -> None:
        self.source = source
        self.dialect = dialect
        self.beam = beam
        self.params = params
        self.mo = motion
        self.dwell_p_units = dwell_p_units
        #: why the unit of G4 P was chosen, when it was guessed (auto dialect): said once
        self.dwell_p_note = ""
        self.kerf_mm = kerf_mm
        self.kerf_table = {int(k): float(v) for k, v in kerf_table.items()}
        self.inch: bool | None = None
        self.motion_code: str | None = None
        self.plane = "G17"
        self.incremental = False
        self.arc_incremental = True
        self.inverse_time = False
        self.feed: float | None = None
        self.power: float | None = None
        self.spindle: dict[int, str] = {}
        self.outputs: dict[int, bool] = {}
        self.analog: dict[int, float] = {}
        self.mcode_on = False
        self.exact_stop = False
        self.tolerance_mm: float | None = None
        self.tool = 0
        self.cs = 1
        self.origins = {n: (0.0, 0.0, 0.0) for n in range(1, 10)}
        self.g92 = (0.0, 0.0, 0.0)
        self.g92_on = False
        self.g52 = (0.0, 0.0, 0.0)
        self.stored = {"G28": tuple(home_mm) + (0.0,), "G30": tuple(home_mm) + (0.0,)}
        self.rotary = {c: 0.0 for c in "ABCUVW"}
        self.ended = False
        self.end_reason = ""
        self.laser_mode = True
        self._offset: tuple[float, float, float] | None = None
        params.computed = self._computed
        self._sync_params()

    # ---------------------------------------------------------------- helpers
    def err(self, b: Block, pos: int | None, msg: str) -> InputError:
        col = b.column(pos) if pos is not None else None
        where = f"{self.source} line {b.line}" + (f" column {col}" if col else "")
        return InputError(f"{where}: {msg}")

    def _bare(self, exc: InputError, b: Block) -> str:
        """The message of a parameter error without its "file line n: " (added again)."""
        return str(exc).removeprefix(f"{self.source} line {b.line}: ")

    def mm(self, value: float) -> float:
        return value * MM_PER_INCH if self.inch else value

    def offset(self) -> tuple[float, float, float]:
        """Work -> machine offset: the G54-G59.3 origin + G92 (when on) + G52 [mm]."""
        off = self._offset
        if off is None:  # recomputed after a change of offsets (_sync_params)
            o = self.origins[self.cs]
            g = self.g92 if self.g92_on else (0.0, 0.0, 0.0)
            off = self._offset = (o[0] + g[0] + self.g52[0], o[1] + g[1] + self.g52[1],
                                  o[2] + g[2] + self.g52[2])
        return off

    def _computed(self, name: str) -> float | None:
        off = self.offset()
        pos = self.mo.position
        unit = MM_PER_INCH if self.inch else 1.0
        values = {
            "_x": (pos[0] - off[0]) / unit, "_y": (pos[1] - off[1]) / unit,
            "_z": (pos[2] - off[2]) / unit, "_feed": (self.feed or 0.0) / unit,
            "_metric": float(not self.inch), "_imperial": float(bool(self.inch)),
            "_absolute": float(not self.incremental), "_incremental": float(self.incremental),
            "_line": float(self.params.line), "_current_tool": float(self.tool),
            "_coord_system": float(530 + 10 * self.cs if self.cs <= 6 else 590 + self.cs - 6),
            "_value": 0.0, "_value_returned": 0.0, "_task": 1.0,
        }
        return values.get(name)

    def _sync_params(self) -> None:
        self._offset = None
        p = self.params.numbered
        for k, v in enumerate(self.stored["G28"]):
            p[P.G28_X + k] = v
        for k, v in enumerate(self.stored["G30"]):
            p[P.G30_X + k] = v
        p[P.G92_ON] = float(self.g92_on)
        for k, v in enumerate(self.g92):
            p[P.G92_X + k] = v
        p[P.CS_NUMBER] = float(self.cs)
        for n, o in self.origins.items():
            for k, v in enumerate(o):
                p[P.CS_BASE + 20 * (n - 1) + k] = v
        p[P.TOOL] = float(self.tool)

    def ignore(self, key: str, b: Block) -> None:
        self.mo.ignored(key, b.line)

    def end(self, b: Block | None, why: str) -> None:
        self.mo.flush_comp(b.line if b else None)
        self.ended = True
        self.end_reason = why

    # ---------------------------------------------------------------- one block
    def block(self, b: Block) -> tuple | None:
        if b.controller is not None:
            key = "grbl $ line" if b.controller.startswith("$") else f"grbl {b.controller!r}"
            self.ignore(key, b)
            if b.controller.replace(" ", "").startswith("$32="):
                self.laser_mode = b.controller.strip().endswith("1")
            return None
        if b.empty:
            return None
        if b.block_delete:
            self.mo.warn("block-delete", "'/' block delete: the block is executed (optional "
                         "block skip off)", b.line)
        lookup = self.params.read
        values: dict[str, tuple[float, Word]] = {}
        gs: dict[str, tuple[str, Word]] = {}
        ms: dict[str, tuple[str, Word]] = {}
        mlist: list[tuple[str, Word]] = []
        for w in b.words:
            v = w.value
            if type(v) is not float:
                try:
                    v = v.evaluate(lookup)
                except InputError as exc:  # from the parameters: add the column
                    raise self.err(b, w.pos, self._bare(exc, b)) from None
                except ValueError as exc:
                    raise self.err(b, w.pos, f"{w.letter}: {exc}") from None
                if v != v or v in (float("inf"), float("-inf")):
                    raise self.err(b, w.pos, f"{w.letter} value is not a finite number")
            if w.letter == "G":
                code = code_of("G", v)
                if code in _G_REFUSED:
                    raise self.err(b, w.pos, f"{code}: {_G_REFUSED[code]}")
                group = _G_GROUP.get(code)
                if group is None:
                    raise self.err(b, w.pos, f"{code} is not a G code of the {self.dialect.name}"
                                   " dialect (see docs/guide/feeddrive-gcode.md for the list)")
                if group in gs:
                    raise self.err(b, w.pos, f"{gs[group][0]} and {code} are both in the "
                                   f"{group} group; one per block")
                gs[group] = (code, w)
            elif w.letter == "M":
                code = code_of("M", v)
                group = _M_GROUP.get(code, code)
                if group in ms and not {ms[group][0], code} <= {"M7", "M8"}:
                    raise self.err(b, w.pos, f"{ms[group][0]} and {code} are both in the "
                                   f"{group} group; one per block")
                ms[group if code not in ("M7", "M8") else code] = (code, w)
                mlist.append((code, w))
            else:
                if w.letter == "N" and w is not b.words[0]:
                    raise self.err(b, w.pos, "N line number must be the first word of the "
                                   "block")
                if w.letter in values:
                    raise self.err(b, w.pos, f"{w.letter} word given twice in one block; "
                                   "a controller refuses it - remove one")
                values[w.letter] = (v, w)
        for param, node, pos in b.assignments:
            try:
                key = param.resolve(lookup)
                self.params.set(key, node.evaluate(lookup))
            except InputError as exc:
                raise self.err(b, pos, self._bare(exc, b)) from None
            except ValueError as exc:
                raise self.err(b, pos, str(exc)) from None
        return self._execute(b, values, gs, ms, mlist)

    def _execute(self, b: Block, values: dict, gs: dict, ms: dict, mlist: list) -> tuple | None:
        values.pop("N", None)
        if "units" in gs:
            self.inch = gs["units"][0] == "G20"
        if "feed mode" in gs:
            self.inverse_time = gs["feed mode"][0] == "G93"
        if "F" in values:
            f, w = values.pop("F")
            if f < 0:
                raise self.err(b, w.pos, f"F{f:g}: feed must be >= 0")
            if 0 < f < MIN_FEED:
                raise self.err(b, w.pos, f"F{f:g}: a feed below {MIN_FEED:g} per minute never "
                               "ends a move; check the number")
            self._need_units(b)
            self.feed = f if self.inverse_time else self.mm(f)
        elif self.inverse_time and "motion" in gs and gs["motion"][0] in ("G1", "G2", "G3"):
            raise self.err(b, gs["motion"][1].pos, "G93 inverse-time mode needs F in every "
                           "feed block")
        g4 = gs.get("non-modal", ("",))[0] == "G4"
        if "S" in values and not g4:
            s, w = values.pop("S")
            if s < 0:
                raise self.err(b, w.pos, f"S{s:g}: power must be >= 0")
            self.power = s
        if "T" in values:
            t, _ = values.pop("T")
            self.tool = int(round(t))
            self.ignore("T", b)
        if "$" in values:
            sp, _ = values.pop("$")
            spindle = int(round(sp))
            self.ignore("$", b)
        else:
            spindle = 0
        jump = self._mcodes(b, ms, mlist, values, spindle)
        if "non-modal" in gs and gs["non-modal"][0] == "G4":
            self._dwell(b, values, gs)
        if "plane" in gs:
            self.plane = gs["plane"][0]
        if "cutter compensation" in gs:
            self._comp(b, gs["cutter compensation"], values)
        if "tool length" in gs:
            values.pop("H", None)
            self.ignore(gs["tool length"][0], b)
        if "coordinate system" in gs:
            self.cs = _CS.index(gs["coordinate system"][0]) + 1
            self._sync_params()
        if "path control" in gs:
            self._path_control(b, gs["path control"][0], values)
        if "distance" in gs:
            self.incremental = gs["distance"][0] == "G91"
        if "arc distance" in gs:
            self.arc_incremental = gs["arc distance"][0] == "G91.1"
        for group in ("canned return", "spindle mode", "lathe", "polar"):
            if group in gs:
                if gs[group][0] == "G16":
                    raise self.err(b, gs[group][1].pos, "G16 polar coordinates are not "
                                   "supported; output X/Y coordinates")
                self.ignore(gs[group][0], b)
        if "motion" in gs:
            code = gs["motion"][0]
            self.motion_code = None if code == "G80" else code
        nonmodal = gs.get("non-modal", (None, None))[0]
        if nonmodal == "G65":
            return self._g65(b, values)
        if nonmodal in ("G10", "G92", "G92.1", "G92.2", "G92.3", "G52", "G28.1", "G30.1"):
            self._coords(b, nonmodal, values)
            nonmodal = None
        self.mo.move(self, b, values, gs, nonmodal)
        for k in _PASSIVE & set(values):
            values.pop(k)
            self.ignore(k, b)
        if values:
            letter, (v, w) = next(iter(values.items()))
            raise self.err(b, w.pos, f"{letter}{v:g}: the {letter} word has no use in this "
                           "block")
        if "stop" in ms and ms["stop"][0] in ("M2", "M30"):
            self.end(b, ms["stop"][0])
        elif "stop" in ms:
            self.mo.warn("program-stop", f"{ms['stop'][0]}: program stop is ignored (no "
                         "waiting time in the estimate)", b.line)
        return jump

    def _need_units(self, b: Block) -> None:
        if self.inch is None:
            self.inch = False
            self.mo.warn("units-assumed", "no G20/G21 before the first dimension: mm (G21) "
                         "assumed", b.line)
