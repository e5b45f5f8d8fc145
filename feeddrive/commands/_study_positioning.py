"""``feeddrive study positioning``: the fast-positioning study 4.5 and its speed step."""

from __future__ import annotations

from typing import Any

import click

from feeddrive.commands._machine_options import (
    axis_option,
    check_stable,
    controller_options,
    ideal_option,
    inertia_option,
    load,
    panel_settings,
    preset_options,
    reading_options,
)
from metro.atomic import check_new_output
from metro.clikit import EXIT_CODES_HELP, json_option, out_options
from metro.output import emit

SCHEMA = "feeddrive.study.positioning/1"
UNITS = {
    "distance_mm": "mm", "feed_mm_min": "mm/min", "accel_m_s2": "m/s^2",
    "speed_step_rad_s": "rad/s (motor)", "kp": "bit/mm", "kd": "Kd*Kc V per (1 mm / 10 ms)",
    "kff": "bit/V", "following_error": "um", "current": "A", "torque": "N m",
}


#: below this a printed value is 0: float round-off of an exact zero (4.89e-16 µm), or a
#: residual no instrument resolves (2.6e-8 µm of the ideal loop's decay; the units here are
#: µm, A, m/s², s, N m: 1e-6 of any of them is nothing the study can claim)
_TINY = 1e-6


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return "0" if abs(v) < _TINY else f"{v:.5g}"
    return "n/a" if v is None else str(v)


def _qty(v: Any, unit: str) -> str:
    """``v`` with its unit, or ``n/a`` alone (never "n/a s")."""
    return "n/a" if v is None else f"{_cell(v)} {unit}"


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of a study document."""
    d, m = doc["derived"], doc["metrics"]
    what = (f"{doc['inputs']['distance_mm']:g} mm move" if doc["mode"] == "move" else
            f"speed step {doc['inputs']['speed_step_rad_s']:g} rad/s "
            f"({doc['inputs']['speed_step_mm_s']:.4g} mm/s)")
    lines = [
        f"{doc['machine']} axis {doc['axis']}: {what}, Kp = {d['kp']:g} bit/mm, "
        f"Kd = {d['kd']:g}, Kff = {d['kff']:g}{' (ideal)' if doc['inputs']['ideal'] else ''}",
        f"  Kv = {d['kv_per_s']:.4g} 1/s, tau = {d['tau_s'] * 1e3:.4g} ms ({d['inertia']} "
        f"inertia), damping ratio {d['damping_ratio']:.3f}, Ts = {d['ts_s'] * 1e3:g} ms",
        f"  max following error {_qty(m['max_following_error_um'], 'µm')}, overshoot "
        f"{_qty(m['overshoot_um'], 'µm')}, final error "
        f"{_qty(m['final_positioning_error_um'], 'µm')}",
        f"  settling ({doc['simulation']['settle_band_um']:g} µm) "
        f"{_qty(m['settling_time_s'], 's')}, peak current {_qty(m['peak_current_a'], 'A')}"
        f"{' (LIMITED)' if m['current_limit_reached'] else ''}, acceleration "
        f"{_cell(m['acceleration_min_m_s2'])} .. {_cell(m['acceleration_max_m_s2'])} m/s^2",
        "  thesis vs ours:",
    ]
    if doc["mode"] == "speed-step":
        lines.insert(2, f"  step {d['step_um_per_period']:.4g} µm per period; encoder count "
                        f"{d['blu_um']:g} µm, velocity resolution "
                        f"{d['velocity_resolution_rad_s']:.4g} rad/s")
    lines[1:1] = [f"  warning: {w}" for w in doc.get("warnings", [])]
    for c in doc["thesis"]:
        lines.append(f"    {c['quantity']}: thesis {c['thesis']}; ours {c['ours']} -> "
                     f"{'agrees' if c['agree'] else 'DIFFERS'} ({c['criterion']})")
    return lines


def _md(text: Any) -> str:
    """A Markdown table cell (pipes escaped)."""
    return str(text).replace("|", "\\|")


def report_markdown(doc: dict[str, Any], plots: list[str]) -> str:
    """The report.md of ``--out``."""
    d, m = doc["derived"], doc["metrics"]
    out = [f"# Fast positioning study (thesis 4.5): {doc['machine']}, axis {doc['axis']}", ""]
    out += ["## Inputs", "", "| quantity | value |", "|---|---|"]
    for k, v in {**doc["inputs"], **{k: d[k] for k in ("kp", "kd", "kff")}}.items():
        out.append(f"| {k} | {_cell(v)} |")
    out += ["", "## Loop", "", "| quantity | value |", "|---|---|"]
    for k in ("kv_per_s", "td_s", "inertia", "j_kgm2", "tau_s", "damping_ratio", "friction_nm",
              "blu_um", "ts_s", "kd_for_critical_damping"):
        out.append(f"| {k} | {_cell(d[k])} |")
    out += ["", "## Metrics", "", "| metric | Kd = " + " | Kd = ".join(
        f"{r['kd']:g}" for r in doc["kd_comparison"]) + " |", "|---|---|---|"]
    for key in m:
        out.append(f"| {key} | " + " | ".join(_cell(r["metrics"][key])
                                              for r in doc["kd_comparison"]) + " |")
    for key in doc["speed"]:
        out.append(f"| {key} | " + " | ".join(_cell(r["speed"][key])
                                              for r in doc["kd_comparison"]) + " |")
    out += ["", "## Beside the thesis", "",
            "| quantity | thesis | ours | agree | criterion | note |", "|---|---|---|---|---|---|"]
    for c in doc["thesis"]:
        out.append(f"| {_md(c['quantity'])} | {_md(c['thesis'])} | {_md(c['ours'])} | "
                   f"{'yes' if c['agree'] else '**no**'} | {_md(c['criterion'])} | "
                   f"{_md(c['note'])} |")
    out += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots] + [""]
    return "\n".join(out)


@click.command(name="positioning", help=(
    "Fast positioning (thesis 4.5): a trapezoidal move of --distance mm at the axis's rapid "
    "feed and acceleration (preset: 24 m/min, 1.5 m/s^2), simulated with the sampled-data "
    "P+D+FF position loop, DAC, speed loop, current limit and friction; or, with "
    "--step-rad-s W, a speed step of W rad/s at the motor (figs. 4.11-4.12). Each run is "
    "repeated with the companion Kd (0, or the thesis's 10) for the Kd comparison. Prints "
    "the metrics beside the thesis's numbers.\n\n" + EXIT_CODES_HELP))
@preset_options
@axis_option
@controller_options
@reading_options
@click.option("--distance", "distance_mm", type=float, default=200.0, show_default=True,
              help="Move length [mm].")
@click.option("--step-rad-s", "step_rad_s", type=float, default=None, metavar="RAD_S",
              help="Run the speed-step test instead: a step of this motor speed [rad/s] "
                   "(thesis: 1 rad/s, below the encoder's velocity resolution of one count "
                   "per period; the output warns when a step is).")
@click.option("--speed-step", "speed_step", type=float, default=None, metavar="RAD_S",
              help="Older name of --step-rad-s.")
@ideal_option
@inertia_option()
@click.option("--substeps", type=click.IntRange(1, 64), default=4, show_default=True,
              help="Sub-steps per CNC period for friction and the current clamp.")
@json_option
@out_options
def positioning(preset: str, overrides: tuple[str, ...], axis: str, distance_mm: float,
                step_rad_s: float | None, speed_step: float | None, ideal: bool, inertia: str,
                substeps: int, as_json: bool, out_dir: Any, overwrite: bool,
                **controller: Any) -> None:
    """Run the study and print or write the report."""
    from feeddrive.machine.units import kd_for_reading
    from feeddrive.studies.positioning import THESIS, run_positioning

    if step_rad_s is not None and speed_step is not None and step_rad_s != speed_step:
        raise click.UsageError("--step-rad-s and --speed-step (its older name) differ; "
                               "give one")
    speed_step = step_rad_s if step_rad_s is not None else speed_step
    check_new_output(out_dir, overwrite)  # fail before the study runs
    machine = load(preset, overrides)
    kd_reading, kff_reading = controller["kd_reading"], controller["kff_reading"]
    controller = panel_settings(machine, axis, **controller)  # --kv/--td/--ff-percent -> panel
    companion = kd_for_reading(THESIS["kd_removing_oscillation"], reading=kd_reading)
    check_stable(machine, axes=(axis,), kp=controller.get("kp"), kd=controller.get("kd"),
                 kff=controller.get("kff"), inertia=inertia, ideal=ideal)
    study = run_positioning(machine, axis=axis, distance_mm=distance_mm,
                            kp=controller.get("kp"), kd=controller.get("kd"),
                            kff=controller.get("kff"), speed_step_rad_s=speed_step,
                            ideal=ideal, inertia=inertia, substeps=substeps,
                            kd_companion=companion)
    doc = study.to_dict()
    doc["readings"] = {"kd": kd_reading, "kff": kff_reading}  # of --kd / --kff
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, study, doc))


def _write_report(rep: Any, study: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.studies.positioning import PLOTS, plot_positioning

    plots = []
    for name in PLOTS:
        fig, ax = plt.subplots(figsize=(7, 3.2))
        plot_positioning(study, name, ax=ax)
        plots.append(rep.figure(fig, f"{name}.png"))
    rep.markdown(report_markdown(doc, plots))
