"""``feeddrive machine``: list the machine presets and show one axis's constants."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from feeddrive.commands._machine_options import (
    axis_option,
    controller_options,
    inertia_option,
    load,
    panel_settings,
    preset_options,
    reading_options,
)
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA
from metro.clikit import EXIT_CODES_HELP, json_option
from metro.output import echo_json

SCHEMA_SHOW = "feeddrive.machine-show/1"
SCHEMA_LIST = "feeddrive.machine-list/1"

# units of the JSON keys whose names do not carry them
SHOW_UNITS = {
    "ka": "1", "alpha": "1", "kp": "bit/mm", "kp_for_feed": "bit/mm",
    "kd": "Kd*Kc V per (1 mm / 10 ms)", "kff": "bit/V", "damping_ratio": "1",
    "ff_percent": "% of 1/(K1 Kg)",
}


@click.group(name="machine", help="Machine presets: list them, show one axis, start your own "
             "machine file from one (init).")
def command() -> None:
    """The ``machine`` group."""


@command.command(name="list", help="List the bundled machine presets.")
@json_option
def list_cmd(as_json: bool) -> None:
    from feeddrive.machine.params import list_presets, load_machine

    rows = []
    for name in list_presets():
        m = load_machine(name)
        rows.append({"preset": name, "name": m.name, "axes": list(m.axis_names),
                     "description": m.description})
    if as_json:
        echo_json({"presets": rows}, schema=SCHEMA_LIST, units={})
        return
    for r in rows:
        click.echo(f"{r['preset']:<20} {r['name']}  (axes {', '.join(r['axes'])})")


def show_payload(machine: Any, axis: str, *, kp: float | None, kd: float | None,
                 kff: float | None, feed_mm_min: float | None,
                 inertia: str = DEFAULT_INERTIA) -> dict[str, Any]:
    """The document ``machine show --json`` prints (keys are a contract).

    ``inertia`` (:mod:`feeddrive.machine.inertia_rule`) is the one in ``derived``'s tau_s,
    damping and natural frequency.
    """
    from feeddrive.machine import derived, moments

    ax = machine.axis(axis)
    consts = derived.axis_constants(machine, axis, kp=kp, kd=kd, kff=kff,
                                    feed_mm_min=feed_mm_min,
                                    inertia=inertia).to_dict()
    consts.pop("axis")
    mo = moments.axis_moments(ax).to_dict()
    gains = derived.loop_gains(machine, axis, kp=kp, kd=kd, kff=kff)
    return {
        "machine": {"name": machine.name, "description": machine.description,
                    "source": machine.source},
        "axis": ax.name,
        "derived": consts,
        "moments": {"rapid": mo["rapid"], "cutting": mo["cutting"],
                    "accel_check": mo["accel_check"]},
        "inertia": mo["inertia"],
        "cnc": {"ts_s": machine.cnc.ts_s, "fmax_mm_min": machine.cnc.fmax_mm_min,
                "umax_v": machine.dac.umax_v, "dac_bits": machine.dac.bits},
        "gains": gains.to_dict(),
        "parameters": ax.to_dict(),
    }


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "NO"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


@command.command(name="show", help=(
    "Show an axis's parameters, derived constants (Ub, Ka, tau, K1, Kc, Kg, BLU, Kp for a "
    "feed, Kv, damping), resistance moments and inertia (thesis 3.9-3.44, 4.1-4.36)."))
@preset_options
@axis_option
@controller_options
@reading_options
@inertia_option()
@click.option("--feed", "feed_mm_min", type=float, default=None,
              help="Feed [mm/min] for 'Kp for feed' (3.22) and v/Kv; default: the axis's "
                   "maximum cutting feed.")
@json_option
def show_cmd(preset: str, overrides: tuple[str, ...], axis: str, kp: float | None,
             kd: float | None, kff: float | None, kv_per_s: float | None, td_s: float | None,
             ff_percent: float | None, kd_reading: str, kff_reading: str, inertia: str,
             feed_mm_min: float | None, as_json: bool) -> None:
    machine = load(preset, overrides)
    ctl = panel_settings(machine, axis, kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s, td_s=td_s,
                         ff_percent=ff_percent, kd_reading=kd_reading,
                         kff_reading=kff_reading)
    doc = show_payload(machine, axis, feed_mm_min=feed_mm_min, inertia=inertia, **ctl)
    doc["readings"] = {"kd": kd_reading, "kff": kff_reading}  # of --kd / --kff
    if as_json:
        echo_json(doc, schema=SCHEMA_SHOW, units=SHOW_UNITS)
        return
    click.echo(f"{doc['machine']['name']} ({doc['machine']['source']}), axis {doc['axis']}")
    for section in ("cnc", "derived", "gains", "inertia"):
        click.echo(f"\n[{section}]")
        for k, v in doc[section].items():
            unit = SHOW_UNITS.get(k, "")
            click.echo(f"  {k:<28} {_fmt(v)}{'  [' + unit + ']' if unit else ''}")
    click.echo("\n[moments]")
    click.echo(f"  {'':<14}{'static_nm':>12}{'dynamic_nm':>12}{'total_nm':>12}"
               f"{'accel_rad_s2':>14}")
    for duty in ("rapid", "cutting"):
        d = doc["moments"][duty]
        click.echo(f"  {duty:<14}{d['static_nm']:>12.4f}{d['dynamic_nm']:>12.4f}"
                   f"{d['total_nm']:>12.4f}{d['accel_rad_s2']:>14.4f}")
    chk = doc["moments"]["accel_check"]
    click.echo(f"\n[accel_check] eps_max = M/Jt = {chk['max_accel_rad_s2']:.4f} rad/s^2 -> "
               f"{chk['max_accel_m_s2']:.4f} m/s^2 (required {chk['required_accel_m_s2']:g}): "
               f"{'ok' if chk['ok'] else 'NOT REACHABLE'}")


_INIT_HEADER = """\
# Machine file for feeddrive, written by `feeddrive machine init` from the bundled preset
# {preset!r} ({name}). Edit the values to describe YOUR machine, then pass this file
# wherever a preset name goes:
#     feeddrive machine show --preset {file} --axis x
#     feeddrive simulate program part.nc --preset {file}
# Units are in the key names: SI (m, kg, s, N, N m, kg m2, V, A, ohm, rad) except mm and
# mm/min where the shop floor uses them (pitch_mm, rapid_feed_mm_min, ...); `kp` is in bit/mm
# (thesis eq. 3.22). Every key below is read; a missing or unknown key, or a value of the
# wrong sign, is refused with the table and key named. Lines marked ASSUMPTION are the
# preset's guesses where its source is silent: check them first. One value can also be
# changed for a single run with --set x.controller.kp=3000.
#
# ---------------------------------------------------------------- the preset as bundled
"""


@command.command(name="init", epilog=EXIT_CODES_HELP, help=(
    "Write a machine file to FILE from a bundled preset (--from, default mazak-stx48), "
    "commented, to edit for your own machine; then use --preset FILE.\n\n"
    "Example: feeddrive machine init my-laser.toml --from fibre-gantry-ac"))
@click.argument("file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--from", "preset", default="mazak-stx48", show_default=True, metavar="PRESET",
              help="Bundled preset to start from (see 'feeddrive machine list').")
@click.option("--overwrite", is_flag=True, help="Replace an existing FILE.")
def init_cmd(file: Path, preset: str, overwrite: bool) -> None:
    from feeddrive.errors import InputError
    from feeddrive.machine.params import list_presets, load_machine
    from metro.atomic import atomic_write
    from metro.cliparams import check_output_target
    from metro.resources import data_path

    presets = list_presets()
    if preset not in presets:
        raise InputError(f"--from {preset!r}: expected one of {', '.join(presets)}")
    check_output_target(file, overwrite, option="FILE")
    machine = load_machine(preset)
    text = data_path(f"machines/{preset}.toml").read_text(encoding="utf-8")
    header = _INIT_HEADER.format(preset=preset, name=machine.name, file=file)
    atomic_write(file, header + text, exclusive=not overwrite)
    click.echo(f"machine file written to {file} (from preset {preset}): edit it, then use "
               f"--preset {file}")
