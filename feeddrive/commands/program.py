"""``feeddrive program``: read G-code part programs (``feeddrive program info part.nc``).

Also holds the helpers ``simulate program`` shares: reading the program with the preset's
travel, printing the reader's warnings.
"""

from __future__ import annotations

from typing import Any

import click

from feeddrive.commands._machine_options import load, preset_options
from metro.clikit import json_option
from metro.output import emit

SCHEMA = "feeddrive.program.info/1"
UNITS = {"length": "mm", "time": "s", "feed": "mm/min", "extent": "mm"}
DWELL_P_UNITS = ("s", "ms")  # = feeddrive.cnc.gcode.DWELL_P_UNITS (kept light)
DIALECTS = ("auto", "linuxcnc", "grbl", "fanuc", "marlin")  # = gcode.DIALECT_CHOICES


def _param(ctx: click.Context, param: click.Parameter, values: tuple[str, ...]) -> dict:
    out = {}
    for text in values:
        name, sep, value = text.rpartition("=")
        try:
            if not sep or not name.strip():
                raise ValueError
            out[name.strip().lower().strip("#<>")] = float(value)
        except ValueError:
            raise click.BadParameter(f"{text!r}: expected NAME=NUMBER, e.g. "
                                     "'_hal[plasmac.cut-feed-rate]=1000'") from None
    return out


def _beam(ctx: click.Context, param: click.Parameter, value: str) -> Any:
    from feeddrive.cnc.dialect import parse_beam_rule

    try:
        return parse_beam_rule(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc).removeprefix(f"--beam {value!r}: ")) from None


def gcode_options(func: Any) -> Any:
    """How to read the program: ``--dialect``, ``--beam``, ``--param``, ``--kerf-mm``,
    ``--dwell-p-units`` (passed on as one ``gcode`` dict)."""
    options = [
        click.option("--dialect", type=click.Choice(DIALECTS), default="auto", show_default=True,
                     help="The controller the program is written for; auto: read from its "
                          "words (reported)."),
        click.option("--beam", "beam", default="auto", show_default=True, callback=_beam,
                     help="When the beam is on: auto, spindle (M3/M4..M5), output:N "
                          "(M62-M65 P N), analog:N (M67/M68 E N), mcode:ON,OFF (e.g. "
                          "mcode:M61,M62), z:LEVEL (below Z), tool:N (while T N is "
                          "selected: a T word switches the jet), feed (every feed move)."),
        click.option("--param", "params", multiple=True, callback=_param,
                     metavar="NAME=VALUE",
                     help="A value the program reads from the machine, e.g. "
                          "'_hal[plasmac.cut-feed-rate]=1000' (repeatable; the preset's "
                          "[cnc.params] otherwise)."),
        click.option("--kerf-mm", type=click.FloatRange(min=0.0), default=None,
                     help="Kerf width [mm] for cutter compensation G41/G42 (the preset's "
                          "[cnc.kerf] table or the program's G10 L1 otherwise)."),
        click.option("--dwell-p-units", type=click.Choice(DWELL_P_UNITS), default=None,
                     help="Unit of G4 P [default: the dialect's: s for LinuxCNC and grbl, "
                          "ms for Fanuc and Marlin]."),
    ]
    for option in reversed(options):
        func = option(func)
    return func


LOOKAHEAD = ("preset", "keep", "linuxcnc", "junction-deviation", "angle")  # = corners.MODELS


def lookahead_option(func: Any) -> Any:
    """``--lookahead MODEL``: the corner rule of the feed planning (else the preset's)."""
    return click.option(
        "--lookahead", type=click.Choice(LOOKAHEAD), default="preset", show_default=True,
        help="Corner rule of the feed planning: keep (feed kept through corners, G64 P "
             "blends), linuxcnc (blend arcs within G64 P), junction-deviation (grbl $11), "
             "angle (Fanuc-type speed step per axis); preset: the preset's [cnc.lookahead]."
    )(func)


def with_lookahead(machine: Any, model: str) -> Any:
    """The machine with its corner model's ``model`` replaced (``preset``: unchanged)."""
    if model == "preset":
        return machine
    import dataclasses

    from feeddrive.machine.program_setup import CornerModel

    base = machine.lookahead or CornerModel()
    return dataclasses.replace(machine, lookahead=dataclasses.replace(base, model=model))


def in_position_option(func: Any) -> Any:
    """``--in-position-s S``: wait after each rapid move before a feed move."""
    return click.option(
        "--in-position-s", type=click.FloatRange(min=0.0), default=0.0, show_default=True,
        help="Standstill after each rapid move before the next feed move [s] (Fanuc-type "
             "in-position wait; 0: the program as written).")(func)


def travel_of(machine: Any) -> tuple[float, float] | None:
    """The machine's X/Y travel [mm] when the preset states it, else None."""
    try:
        tx = getattr(machine.axis("x").load, "travel_mm", None)
        ty = getattr(machine.axis("y").load, "travel_mm", None)
    except Exception:  # noqa: BLE001 - a preset without x/y axes has no travel to check
        return None
    return (float(tx), float(ty)) if tx and ty else None


def read_program(path: str, machine: Any, *, dialect: str = "auto", beam: Any = None,
                 params: dict | None = None, kerf_mm: float | None = None,
                 dwell_p_units: str | None = None) -> Any:
    """Read ``path`` with the preset's travel, parameters and kerf table; print the reader's
    warnings on stderr."""
    from feeddrive.cnc.gcode import read_gcode
    from metro.sniff import check_kind

    ctx = click.get_current_context()
    check_kind(path, {"gcode"}, command=ctx.command_path, reads="G-code programs")
    program = read_gcode(path, travel_mm=travel_of(machine), dialect=dialect, beam=beam,
                         params={**machine.gcode_params, **(params or {})},
                         kerf_mm=kerf_mm, kerf_table=machine.kerf_table_mm,
                         home_mm=machine.home_mm, dwell_p_units=dwell_p_units)
    prog = getattr(ctx.find_root().obj, "prog", "feeddrive")
    for problem in program.problems:
        click.echo(f"{prog}: warning: {problem}", err=True)
    return program


def _ignored(items: list[dict[str, Any]]) -> str:
    return ", ".join(f"{i['word']} x{i['count']} (line {i['first_line']})" for i in items)


def info_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of an info document."""
    p = doc["program"]
    t = doc["time"]
    ext = p["extent_mm"]
    number = f"O{p['program_number']}, " if p["program_number"] is not None else ""
    return [
        f"{p['source']}: {p['n_moves']} moves ({p['n_rapid']} rapid, {p['n_line']} line, "
        f"{p['n_arc']} arc), {p['n_dwell']} dwells, {number}written in {p['units']}",
        f"  feed length {p['feed_length_mm']:.3f} mm, beam on {p['beam_on_length_mm']:.3f} mm,"
        f" {p['pierce_count']} pierces, rapid {p['rapid_length_mm']:.3f} mm",
        f"  extent X {ext['x_min']:.3f} .. {ext['x_max']:.3f}  Y {ext['y_min']:.3f} .. "
        f"{ext['y_max']:.3f} mm",
        f"  time estimate {t['total_time_s']:.2f} s on {doc['machine']} (cutting "
        f"{t['cutting_s']:.2f} s, other feed {t['feed_beam_off_s']:.2f} s, rapid "
        f"{t['rapid_s']:.2f} s, dwell {t['dwell_s']:.2f} s"
        + (f", in-position waits {t['settle_s']:.2f} s" if t["settle_s"] else "") + ")",
        f"  dialect {p['dialect']} ({p['dialect_reason']}); beam {p['beam']['text']} "
        f"({p['beam']['reason']})",
        *([f"  ignored: {_ignored(p['ignored'])}"] if p["ignored"] else []),
        *(["  nothing is cut: no move has the beam on (see --beam)"]
          if not p["beam_on_length_mm"] else []),
        f"  {len(p['problems'])} warning(s)",
    ]


@click.group(name="program", help="Read G-code part programs (2D laser/plasma/waterjet).")
def command() -> None:
    pass


@command.command(name="info", help=(
    "Read a G-code part program and print what was read: moves by kind, lengths, "
    "beam-on length, pierce count, extent, the program time estimate on the preset "
    "(feed and acceleration limits, G61/G64 corners) and the reader's warnings (on "
    "stderr). Unsupported G-code is refused with its line and column (exit 3)."))
@click.argument("program_file", metavar="PART.nc")
@preset_options
@gcode_options
@lookahead_option
@in_position_option
@json_option
def info(program_file: str, preset: str, overrides: tuple[str, ...], dialect: str, beam: Any,
         params: dict, kerf_mm: float | None, dwell_p_units: str | None, lookahead: str,
         in_position_s: float, as_json: bool) -> None:
    from feeddrive.cnc.plan import plan_program

    machine = with_lookahead(load(preset, overrides), lookahead)
    program = read_program(program_file, machine, dialect=dialect, beam=beam, params=params,
                           kerf_mm=kerf_mm, dwell_p_units=dwell_p_units)
    plan = plan_program(program, machine, in_position_s=in_position_s)
    doc = {"machine": machine.name, "program": program.to_dict(), "time": plan.to_dict()}
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=info_lines)
