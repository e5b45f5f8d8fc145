"""G-code part programs for 2-D laser, plasma and waterjet cutting: the interpreter's entry.

:func:`read_gcode` (a file) and :func:`parse_gcode` (a string) run a part program as the
chosen controller would - RS274/NGC as LinuxCNC runs it, or the grbl, Fanuc or Marlin
dialect (:mod:`feeddrive.cnc.dialect`) - and return a :class:`Program`: the XY path as
:class:`Move` records (a :class:`~feeddrive.cnc.path.Line` or :class:`~feeddrive.cnc.path.Arc`
in mm, the feed, the beam state, exact stop, source line), :class:`Dwell` records, the words
that were accepted but do not move XY (counted), and coded warnings (counted, with their
first line). The stages:

1. :mod:`~feeddrive.cnc.tokens` splits every line into words, parameter settings and
   statements (expressions: :mod:`~feeddrive.cnc.expr`);
2. :mod:`~feeddrive.cnc.flow` indexes o-words, subprograms and macro loops;
3. :mod:`~feeddrive.cnc.interpreter` runs the blocks with their parameters
   (:mod:`~feeddrive.cnc.parameters`) through the modal machine
   (:mod:`~feeddrive.cnc.modal`, :mod:`~feeddrive.cnc.modal_words`), which builds the path
   (:mod:`~feeddrive.cnc.motion`, :mod:`~feeddrive.cnc.arc_words`) and applies cutter
   compensation (:mod:`~feeddrive.cnc.kerf`).

What is refused is what is not a 2-D XY cutting program or is invalid for the dialect
(rotary axes, probing, canned cycles, G95, a word twice in a block, G1 before any feed, an
arc off its circle ...), always with file, line, column, the word and what to do. The
supported words are listed in ``docs/guide/feeddrive-gcode.md``.
"""

from __future__ import annotations

import gc
import os
from collections.abc import Mapping
from pathlib import Path as FilePath

from feeddrive.cnc.dialect import DIALECTS, BeamRule, detect_beam, detect_dialect
from feeddrive.cnc.interpreter import run_blocks
from feeddrive.cnc.modal import Modal
from feeddrive.cnc.motion import Motion
from feeddrive.cnc.parameters import Parameters
from feeddrive.cnc.program import Dwell, Move, Problem, Program, element_extent
from feeddrive.cnc.tokens import tokenize_line
from feeddrive.errors import InputError

# the records live in feeddrive.cnc.program; importable from here as the reader's output
__all__ = ["DIALECT_CHOICES", "DWELL_P_UNITS", "Dwell", "Move", "Problem", "Program",
           "element_extent", "parse_gcode", "read_gcode"]

DWELL_P_UNITS = ("s", "ms")
DIALECT_CHOICES = ("auto", *DIALECTS)
#: largest program file read (bytes)
MAX_BYTES = 512 * 1024 * 1024


def parse_gcode(
    text: str,
    *,
    source: str = "<string>",
    start_mm: tuple[float, float] = (0.0, 0.0),
    travel_mm: tuple[float, float] | None = None,
    dialect: str = "auto",
    dwell_p_units: str | None = None,
    arc_tolerance_mm: float = 0.01,
    beam: BeamRule | None = None,
    params: Mapping[str, float] | None = None,
    kerf_mm: float | None = None,
    kerf_table: Mapping[int, float] | None = None,
    home_mm: tuple[float, float] = (0.0, 0.0),
) -> Program:
    """Run a G-code part program given as a string.

    Parameters
    ----------
    text : str
        The program (any line endings).
    source : str
        Name used in messages.
    start_mm : (x, y)
        Machine position before the first move [mm].
    travel_mm : (x, y) or None
        Axis travel [mm]; moves outside ``0..travel`` are reported (``beyond-travel``).
    dialect : {"auto", "linuxcnc", "grbl", "fanuc", "marlin"}
        The controller the program is written for; ``auto`` reads it from the words.
    dwell_p_units : {"s", "ms"} or None
        Unit of ``G4 P``; None: the dialect's (s for LinuxCNC and grbl, ms for Fanuc and
        Marlin).
    arc_tolerance_mm : float
        Largest accepted difference of an arc's start and end radius [mm].
    beam : BeamRule or None
        When the beam is on (:func:`feeddrive.cnc.dialect.parse_beam_rule`); None: detected.
    params : mapping or None
        Values the program reads from the machine, by the name written inside ``#<..>``
        (``{"_hal[plasmac.cut-feed-rate]": 1000}``).
    kerf_mm : float or None
        Kerf width [mm] for every G41/G42 (overrides ``kerf_table``).
    kerf_table : mapping or None
        Kerf width [mm] by tool/D number (the preset's ``[cnc.kerf]``).
    home_mm : (x, y)
        The stored G28/G30 position (machine coordinates, mm).

    Raises
    ------
    InputError
        Malformed or refused G-code; the message names the source, line and column.

    Examples
    --------
    >>> p = parse_gcode("G21 G90 M3 S1000\\nG1 X10 F2000\\nG3 X10 Y0 I-5 J0\\nM5")
    >>> [m.segment.kind for m in p.moves], round(p.moves[1].length_mm, 4)
    (['line', 'arc'], 31.4159)
    """
    if dialect not in DIALECT_CHOICES:
        raise InputError(f"dialect: expected one of {', '.join(DIALECT_CHOICES)}, got "
                         f"{dialect!r}")
    if dwell_p_units is not None and dwell_p_units not in DWELL_P_UNITS:
        raise InputError(f"dwell_p_units: expected one of {', '.join(DWELL_P_UNITS)}, got "
                         f"{dwell_p_units!r}")
    if not (arc_tolerance_mm > 0):
        raise InputError(f"arc_tolerance_mm: must be > 0, got {arc_tolerance_mm}")
    if kerf_mm is not None and not (kerf_mm >= 0):
        raise InputError(f"kerf_mm: must be >= 0, got {kerf_mm}")
    lines = text.splitlines()
    # millions of small acyclic objects: the cyclic collector would only slow this down
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _run(lines, source=source, start_mm=start_mm, travel_mm=travel_mm,
                    dialect=dialect, dwell_p_units=dwell_p_units,
                    arc_tolerance_mm=arc_tolerance_mm, beam=beam, params=params,
                    kerf_mm=kerf_mm, kerf_table=kerf_table, home_mm=home_mm)
    finally:
        if collecting:
            gc.enable()


def _run(lines: list[str], *, source: str, start_mm: tuple[float, float],
         travel_mm: tuple[float, float] | None, dialect: str, dwell_p_units: str | None,
         arc_tolerance_mm: float, beam: BeamRule | None, params: Mapping[str, float] | None,
         kerf_mm: float | None, kerf_table: Mapping[int, float] | None,
         home_mm: tuple[float, float]) -> Program:
    blocks = [tokenize_line(raw, line=k, source=source) for k, raw in enumerate(lines, 1)]
    if dialect == "auto":
        name, reason = detect_dialect(blocks)
        reason = "auto: " + reason
    else:
        name, reason = dialect, "option"
    d = DIALECTS[name]
    if beam is None:
        rule, beam_reason = detect_beam(blocks)
        beam_reason = "auto: " + beam_reason
    else:
        rule, beam_reason = beam, "option"
    motion = Motion(source=source, start_mm=start_mm, travel_mm=travel_mm,
                    arc_tolerance_mm=arc_tolerance_mm)
    parameters = Parameters(external=params or {}, local_numbered=33 if name == "fanuc" else 30,
                            source=source, computed=lambda _: None)
    modal = Modal(source=source, dialect=d, beam=rule, params=parameters, motion=motion,
                  dwell_p_units=dwell_p_units or d.dwell_p, home_mm=home_mm,
                  kerf_mm=kerf_mm, kerf_table=kerf_table or {})
    if dialect == "auto" and dwell_p_units is None and d.dwell_p == "ms":
        modal.dwell_p_note = reason
    run_blocks(blocks, modal, dialect=d, source=source)
    program_number = next((b.program_number for b in blocks if b.program_number is not None),
                          None)
    if not motion.items:
        motion.warn("no-moves", "the program has no XY moves", None)
    elif not any(isinstance(i, Move) and i.cutting for i in motion.items):
        motion.warn("nothing-cut", f"no move cuts under the beam rule '{rule.describe()}' "
                    f"({beam_reason}); give --beam if the program switches the beam another "
                    "way", None)
    items = tuple(motion.items)
    first = next((i for i in items if isinstance(i, Move)), None)
    return Program(items=items, problems=motion.problem_records(), source=source,
                   units="inch" if modal.inch else "mm", program_number=program_number,
                   n_lines=len(lines),
                   start_mm=first.segment.start_mm if first else tuple(start_mm),
                   dialect=name, dialect_reason=reason,
                   beam={**rule.to_dict(), "reason": beam_reason},
                   ignored=tuple((k, n, ln) for k, (n, ln) in motion.ignored_words.items()),
                   end=modal.end_reason or "end of file")


def read_gcode(path: str | os.PathLike, **options: object) -> Program:
    """Read a G-code part program file (see :func:`parse_gcode` for the options).

    Raises
    ------
    InputError
        Missing, unreadable, not a regular file, too large, binary, or refused G-code.
    """
    from metro.io import read_file_bytes

    path = FilePath(path)
    data = read_file_bytes(path, max_bytes=MAX_BYTES, name=str(path), error=InputError)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    if "\x00" in text:
        raise InputError(f"{path}: not a text file (NUL bytes)")
    return parse_gcode(text, source=str(path.name), **options)  # type: ignore[arg-type]
