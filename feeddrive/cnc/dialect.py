"""Controller dialects of G-code and how a program's beam (laser, plasma, jet) is switched.

The dialect sets what differs between the controls a program may be written for:

============  =========  ===========  =========================================================
dialect       ``G4 P``   parameters   notes
============  =========  ===========  =========================================================
linuxcnc      s          yes          RS274/NGC as LinuxCNC 2.9 runs it: o-words, named
                                      parameters, M98/M99, ``$`` spindle selector
grbl          s          no           grbl 1.1: ``$``/``?``/``!``/``~`` lines; laser mode
                                      (``$32=1``): G0 never cuts, S0 is off
fanuc         ms         macro B      O/N numbers, M98/M99, G65, IF/GOTO, WHILE/DO/END, G52,
                                      ``G4 X``/``U`` in s
marlin        ms         no           ``G4 S`` in s, M3/M4/M5 laser, M106/M107, ``*`` checksums
============  =========  ===========  =========================================================

Sources: LinuxCNC G-code manual (G4: "P seconds"); grbl 1.1 wiki, "G4 P<sec>" and "Laser
mode"; Fanuc 0i-MF operator's manual B-64604EN, "Dwell (G04)": P in ms, X/U in s; Marlin
documentation, "G4 - Dwell": P ms, S s.

:func:`detect_dialect` reads the dialect from the program's words when ``--dialect auto``;
:func:`detect_beam` chooses the rule that says when the beam is on.
"""

from __future__ import annotations

import dataclasses
import re

__all__ = ["BEAM_RULES", "DIALECTS", "BeamRule", "Dialect", "detect_beam", "detect_dialect",
           "parse_beam_rule"]


@dataclasses.dataclass(frozen=True, kw_only=True)
class Dialect:
    """What differs between controls (see the module docstring)."""

    name: str
    dwell_p: str  # unit of G4 P: "s" or "ms"
    parameters: bool  # numbered/named parameters and expressions
    owords: bool  # LinuxCNC o-word control flow
    fanuc_macros: bool  # IF/GOTO, WHILE/DO/END, G65
    rapid_cuts: bool  # a G0 with the beam on cuts (False: grbl/Marlin laser mode)


DIALECTS = {
    "linuxcnc": Dialect(name="linuxcnc", dwell_p="s", parameters=True, owords=True,
                        fanuc_macros=False, rapid_cuts=True),
    "grbl": Dialect(name="grbl", dwell_p="s", parameters=False, owords=False,
                    fanuc_macros=False, rapid_cuts=False),
    "fanuc": Dialect(name="fanuc", dwell_p="ms", parameters=True, owords=False,
                     fanuc_macros=True, rapid_cuts=True),
    "marlin": Dialect(name="marlin", dwell_p="ms", parameters=False, owords=False,
                      fanuc_macros=False, rapid_cuts=False),
}

_MARLIN_M = {"M82", "M83", "M84", "M104", "M106", "M107", "M109", "M117", "M118", "M140",
             "M190", "M400", "M728", "M793"}


def _m_codes(code: str) -> set[str]:
    return {"M" + (m.lstrip("0") or "0") for m in re.findall(r"M(\d+)(?![\d.])", code)}


def detect_dialect(blocks) -> tuple[str, str]:  # noqa: ANN001 - sequence of tokens.Block
    """The dialect of a tokenized program and why: ``("linuxcnc", "o-word at line 14")``.

    The whole program is scanned and the first evidence of each dialect kept; then, in this
    order: LinuxCNC for o-words, named parameters, the ``$n`` spindle word, G90.1/G91.1,
    G61.1 or G64 P; Fanuc for
    macro statements, M98/G65/G52 or an O-number line; grbl for ``$``/``?`` controller lines;
    Marlin for firmware M codes (M82-M793 family), ``G4 S`` or ``*`` checksums; else
    LinuxCNC (RS274/NGC).
    """
    found: dict[str, str] = {}

    def note(name: str, why: str) -> None:
        found.setdefault(name, why)

    for b in blocks:
        if b.controller is not None:
            note("grbl", f"controller line {b.controller!r} at line {b.line}")
            continue
        if not b.code or b.plain is not None:  # a plain motion block: no dialect's own words
            continue
        if b.oword is not None:
            note("linuxcnc", f"o-word 'o{b.oword.label} {b.oword.keyword}' at line {b.line}")
        if "#<" in b.code:
            note("linuxcnc", f"named parameter at line {b.line}")
        if b.fanuc is not None:
            note("fanuc", f"macro statement at line {b.line}")
        if b.program_number is not None and not b.words:
            note("fanuc", f"program number O{b.program_number} at line {b.line}")
        for w in b.words:
            if w.letter == "$":
                note("linuxcnc", f"spindle word ${w.constant or 0:g} at line {b.line}")
            elif w.letter == "M" and w.constant == 98.0:
                note("fanuc", f"M98 at line {b.line}")
            elif w.letter == "G" and w.constant in (65.0, 52.0):
                note("fanuc", f"G{w.constant:g} at line {b.line}")
            elif w.letter == "G" and w.constant in (90.1, 91.1, 64.0, 61.1):
                if w.constant != 64.0 or any(v.letter == "P" for v in b.words):
                    note("linuxcnc", f"G{w.constant:g}{' P' if w.constant == 64 else ''} "
                         f"(RS274/NGC) at line {b.line}")
        if "M" in b.code:
            ms = _m_codes(b.code) & _MARLIN_M
            if ms:
                note("marlin", f"firmware code {sorted(ms)[0]} at line {b.line}")
        if b.code.startswith(("G4S", "G04S")):
            note("marlin", f"G4 S (dwell in s) at line {b.line}")
        if "*" in b.raw and not b.assignments and "[" not in b.code:
            note("marlin", f"checksum at line {b.line}")
    for name in ("linuxcnc", "fanuc", "grbl", "marlin"):
        if name in found:
            return name, found[name]
    return "linuxcnc", "no dialect-specific words (RS274/NGC)"


# ----------------------------------------------------------------------------- beam rules

@dataclasses.dataclass(frozen=True, kw_only=True)
class BeamRule:
    """When the beam is on: ``kind`` one of :data:`BEAM_RULES`.

    ``spindle``: M3/M4 on (with S > 0 or no S), M5 off (spindle 0 of ``$n``);
    ``output``: digital output ``number`` on with M62/M64 P n, off with M63/M65;
    ``analog``: analog output ``number`` (M67/M68 E n) above 0;
    ``mcode``: ``on`` and ``off`` M codes (e.g. FABtotum M61/M62, Marlin M106/M107);
    ``z``: below ``z_mm`` (a knife, pen or router program without beam words);
    ``tool``: while tool ``number`` is selected (a T word switches the jet or torch: ``T1``
    on, ``T0`` or another tool off; multi-head plasma and waterjet posts);
    ``feed``: every feed move cuts.
    """

    kind: str
    number: int | None = None
    on: str | None = None
    off: str | None = None
    z_mm: float | None = None

    def describe(self) -> str:
        if self.kind == "output":
            return f"output: M62/M64 P{self.number} on, M63/M65 P{self.number} off"
        if self.kind == "analog":
            return f"analog: M67/M68 E{self.number} Q > 0"
        if self.kind == "mcode":
            return f"mcode: {self.on} on, {self.off} off"
        if self.kind == "z":
            return f"z: cutting below Z {self.z_mm:g} mm"
        if self.kind == "tool":
            return f"tool: T{self.number} on, another T off"
        if self.kind == "feed":
            return "feed: every feed move cuts"
        return "spindle: M3/M4 with S > 0 on, M5 or S0 off"

    def to_dict(self) -> dict:
        return {"kind": self.kind, "number": self.number, "on": self.on, "off": self.off,
                "z_mm": self.z_mm, "text": self.describe()}


BEAM_RULES = ("auto", "spindle", "output", "analog", "mcode", "z", "tool", "feed")


def parse_beam_rule(text: str) -> BeamRule | None:
    """``--beam`` text: ``auto`` (None), ``spindle``, ``output:N``, ``analog:N``,
    ``mcode:ON,OFF``, ``z:LEVEL_MM``, ``tool:N``, ``feed``. Raises ValueError with the valid
    forms."""
    forms = "auto, spindle, output:N, analog:N, mcode:M61,M62, z:0, tool:N, feed"
    kind, _, arg = text.strip().lower().partition(":")
    try:
        if kind == "auto" and not arg:
            return None
        if kind in ("spindle", "feed") and not arg:
            return BeamRule(kind=kind)
        if kind in ("output", "analog", "tool"):
            return BeamRule(kind=kind, number=int(arg))
        if kind == "mcode":
            on, off = (s.strip().upper() for s in arg.split(","))
            if not (re.fullmatch(r"M\d+", on) and re.fullmatch(r"M\d+", off)):
                raise ValueError
            return BeamRule(kind=kind, on="M" + str(int(on[1:])), off="M" + str(int(off[1:])))
        if kind == "z":
            return BeamRule(kind=kind, z_mm=float(arg))
    except ValueError:
        pass
    raise ValueError(f"--beam {text!r}: expected one of {forms}")


def detect_beam(blocks) -> tuple[BeamRule, str]:  # noqa: ANN001 - sequence of tokens.Block
    """The beam rule of a program and why (``--beam auto``).

    M3/M4 -> spindle; else M62/M64 P n -> output n; else M67/M68 E n -> analog n; else
    M61 with M62 without P (FABtotum laser) or M106/M107 (Marlin fan-driven laser) -> mcode;
    else Z words going below 0 -> z; else feed (every feed move cuts, said in the report).
    """
    first: dict[str, tuple[int, str]] = {}
    z_below = None
    for b in blocks:
        if not b.code or b.controller is not None:
            continue
        if b.plain is not None:  # no M words: only its Z counts
            z = b.plain[4]
            if z_below is None and z is not None and z < 0:
                z_below = b.line
            continue
        letters = {w.letter: w for w in b.words}
        for w in b.words:
            if w.letter == "M" and w.constant is not None:
                code = f"M{w.constant:g}"
                if code in ("M3", "M4") and "spindle" not in first:
                    first["spindle"] = (b.line, code)
                elif code in ("M62", "M64") and "P" in letters and "output" not in first:
                    first["output"] = (b.line, str(int(letters["P"].constant or 0)))
                elif code in ("M67", "M68") and "E" in letters and "analog" not in first:
                    first["analog"] = (b.line, str(int(letters["E"].constant or 0)))
                elif code == "M61" and "fabtotum" not in first:
                    first["fabtotum"] = (b.line, code)
                elif code == "M106" and "fan" not in first:
                    first["fan"] = (b.line, code)
        z = letters.get("Z")
        if z is not None and z.constant is not None and z.constant < 0 and z_below is None:
            z_below = b.line
    if "spindle" in first:
        line, code = first["spindle"]
        return BeamRule(kind="spindle"), f"{code} at line {line}"
    if "output" in first:
        line, n = first["output"]
        return BeamRule(kind="output", number=int(n)), f"M62/M64 P{n} at line {line}"
    if "analog" in first:
        line, n = first["analog"]
        return BeamRule(kind="analog", number=int(n)), f"M67/M68 E{n} at line {line}"
    if "fabtotum" in first:
        return (BeamRule(kind="mcode", on="M61", off="M62"),
                f"M61 (FABtotum laser power) at line {first['fabtotum'][0]}")
    if "fan" in first:
        return (BeamRule(kind="mcode", on="M106", off="M107"),
                f"M106 (fan output driving the laser) at line {first['fan'][0]}")
    if z_below is not None:
        return BeamRule(kind="z", z_mm=0.0), f"no beam words; Z below 0 from line {z_below}"
    return BeamRule(kind="feed"), "no beam words: every feed move taken as cutting"
