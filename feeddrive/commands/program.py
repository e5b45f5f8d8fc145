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


def dwell_option(func: Any) -> Any:
    """``--dwell-p-units s|ms``: the unit of ``G4 P``."""
    return click.option(
        "--dwell-p-units", type=click.Choice(DWELL_P_UNITS), default="s", show_default=True,
        help="Unit of G4 P: seconds (RS274/NGC, GRBL, LinuxCNC) or milliseconds "
             "(Fanuc).")(func)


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


def read_program(path: str, machine: Any, dwell_p_units: str) -> Any:
    """Read ``path`` with the preset's travel; print the reader's warnings on stderr."""
    from feeddrive.cnc.gcode import read_gcode

    program = read_gcode(path, travel_mm=travel_of(machine), dwell_p_units=dwell_p_units)
    ctx = click.get_current_context()
    prog = getattr(ctx.find_root().obj, "prog", "feeddrive")
    for problem in program.problems:
        click.echo(f"{prog}: warning: {problem}", err=True)
    return program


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
@dwell_option
@in_position_option
@json_option
def info(program_file: str, preset: str, overrides: tuple[str, ...], dwell_p_units: str,
         in_position_s: float, as_json: bool) -> None:
    from feeddrive.cnc.plan import plan_program

    machine = load(preset, overrides)
    program = read_program(program_file, machine, dwell_p_units)
    plan = plan_program(program, machine, in_position_s=in_position_s)
    doc = {"machine": machine.name, "program": program.to_dict(), "time": plan.to_dict()}
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=info_lines)
