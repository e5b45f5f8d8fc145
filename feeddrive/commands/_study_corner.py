"""``feeddrive study corner``: two sequential moves forming a 90° corner (thesis sec. 4.7).

Part of the ``study`` group (``feeddrive/commands/study.py`` adds ``command`` here).
"""

from __future__ import annotations

from typing import Any

import click

from feeddrive.commands._machine_options import (
    check_stable,
    controller_options,
    ideal_option,
    inertia_option,
    load,
    panel_settings,
    preset_options,
    reading_options,
)
from feeddrive.commands._output import fmt_value, thesis_lines, thesis_rows
from metro.atomic import check_new_output
from metro.clikit import json_option, out_options, progress_wanted
from metro.output import emit

SCHEMA = "feeddrive.study.corner/1"
UNITS = {
    "corner_deviation_um": "um", "corner_cut_um": "um", "overshoot_um": "um",
    "oscillation_amplitude_um": "um", "oscillation_peaks_um": "um",
    "oscillation_threshold_um": "um", "axis_deviation_um": "um", "following_error_um": "um",
    "end_overshoot_um": "um", "peak_current_a": "A", "imax_a": "A", "kv_per_s": "1/s",
    "tau_s": "s", "ts_s": "s", "corner_time_s": "s", "corner_speed_mm_s": "mm/s",
    "leg_mm": "mm", "feed_mm_min": "mm/min", "accel_mm_s2": "mm/s2", "kp": "bit/mm",
    "td_s": "s", "ff_percent": "%", "natural_frequency_hz": "Hz", "steady_lag_um": "um",
    "first_order_corner_um": "um", "sampled_first_order_corner_um": "um",
    "in_position_um": "um", "in_position_wait_s": "s",
}


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of a corner-study document."""
    s, c, cf = doc["settings"], doc["controller"], doc["closed_form"]
    lines = [
        f"{doc['machine']}: 90 deg {doc['corner']} corner, legs {doc['leg_mm']:g} mm, "
        f"F = {s['feed_mm_min']:g} mm/min, a = {doc['accel_mm_s2']['x']}/"
        f"{doc['accel_mm_s2']['y']} mm/s2, "
        f"{'ideal (linear) loop' if s['ideal'] else 'nonlinear loop'}, "
        f"Ts = {doc['ts_s'] * 1e3:g} ms",
        f"  Kp x/y = {c['kp']['x']:g}/{c['kp']['y']:g} bit/mm, Kd = {c['kd']:g} "
        f"(Td = {_time_text(c['td_s']['x'])}), Kff = {c['kff']:g} "
        f"({c['ff_percent']['x']:.3g} % of ideal feed-forward); Kv x/y = "
        f"{doc['kv_per_s']['x']:.4g}/{doc['kv_per_s']['y']:.4g} 1/s, tau = "
        f"{doc['tau_s']['x'] * 1e3:.4g} ms, damping ratio {cf['damping_ratio']['x']:.3g}",
    ]
    for run in doc["runs"].values():
        ad = run["axis_deviation_um"]
        lines += [
            f"  {run['mode']}: corner deviation {run['corner_deviation_um']:.4g} µm (cut "
            f"{run['corner_cut_um']:.4g}, overshoot beyond leg 2 {run['overshoot_um']:.4g}); "
            f"oscillation {run['oscillation_count']} reversals, amplitude "
            f"{run['oscillation_amplitude_um']:.4g} µm"
            + (f"; in-position wait {run['in_position_wait_s'] * 1e3:.4g} ms"
               if run.get("in_position_wait_s") is not None else ""),
            f"    axis deviation x {ad['x']['extreme']:.4g} µm ({ad['x']['sense']}), y "
            f"{ad['y']['extreme']:.4g} µm ({ad['y']['sense']}); following error max x "
            f"{run['following_error_um']['x_max']:.4g}, y {run['following_error_um']['y_max']:.4g}"
            f" µm; peak current x {run['peak_current_a']['x']:.4g}, y "
            f"{run['peak_current_a']['y']:.4g} A (Imax {doc['imax_a']:g})",
        ]
    lines.append(f"  closed form (first-order axes, feed {cf['corner_speed_mm_s']:.4g} mm/s at "
                 f"the corner): v/(e Kv) = {cf['first_order_corner_um']:.4g} µm, sampled "
                 f"pure-integrator loop {fmt_value(cf['sampled_first_order_corner_um'])} µm")
    for key, sweep in doc["sweep"].items():
        lines.append(f"  {key} sweep (Kd, Kff): " + "; ".join(
            f"({r['kd']:g}, {r['kff']:g}) dev {r['corner_deviation_um']:.4g} µm, "
            f"{r['oscillation_count']} rev, Y {r['axis_deviation_um']['y']['max_abs']:.4g} µm, "
            f"Y following error {r['following_error_um']['y_max']:.4g} µm"
            for r in sweep))
    return lines + thesis_lines(doc["thesis"], section="sec. 4.7")


@click.command(name="corner", help=(
    "90 degree corner study (thesis section 4.7): X moves one leg, Y the next. "
    "exact-stop: each block its own trapezoidal feed profile, decelerating to zero at the "
    "corner (the thesis's case); continuous: one feed profile, the velocity changes "
    "direction at the corner without slowing (G64 without look-ahead). Reports the "
    "deviation at the corner (contour error, + inside the turn), the overshoot beyond the "
    "second leg, the oscillation, per-axis deviation (undercut/overcut for the material "
    "side), following error and currents, the thesis's four Kd/Kff settings and the "
    "first-order closed form v/(e Kv). --out writes report.md, report.json, predicted.csv "
    "and PNG plots."))
@preset_options
@click.option("--feed", "feed_mm_min", type=float, default=15000.0, show_default=True,
              help="Programmed feed F [mm/min].")
@controller_options
@reading_options
@click.option("--kpy", type=float, default=None, help="Kp of Y [bit/mm]; default: --kp.")
@click.option("--inner/--outer", "inner", default=False, show_default=True,
              help="Inner corner (material outside the turn) or outer (inside).")
@click.option("--mode", type=click.Choice(["exact-stop", "continuous", "both"]),
              default="exact-stop", show_default=True, help="Block transition at the corner.")
@click.option("--leg-mm", type=float, default=20.0, show_default=True,
              help="Length of each leg [mm].")
@click.option("--accel", "accel_mm_s2", type=float, default=None,
              help="Path acceleration [mm/s2]; default: the preset's cutting acceleration; "
                   "'inf': feed steps.")
@click.option("--in-position-um", type=click.FloatRange(min=0.0, min_open=True),
              default=None,
              help="Exact stop with an in-position check (G61): the second block starts "
                   "when both axes are within this band [µm]; default: when the first "
                   "block's reference has stopped (the thesis).")
@ideal_option
@inertia_option()
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, preset: str, overrides: tuple[str, ...], feed_mm_min: float,
            kp: float | None, kd: float | None, kff: float | None, kv_per_s: float | None,
            td_s: float | None, ff_percent: float | None, kd_reading: str,
            kff_reading: str, kpy: float | None, inner: bool,
            mode: str, leg_mm: float, accel_mm_s2: float | None,
            in_position_um: float | None, ideal: bool, inertia: str,
            as_json: bool, out_dir: Any, overwrite: bool) -> None:
    from feeddrive.studies.corner import corner_study
    from feeddrive.studies.corner_settings import CornerSettings

    check_new_output(out_dir, overwrite)  # fail before the study runs
    machine = load(preset, overrides)
    gains = panel_settings(machine, "x", kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s, td_s=td_s,
                           ff_percent=ff_percent, kd_reading=kd_reading,
                           kff_reading=kff_reading)
    settings = CornerSettings(feed_mm_min=feed_mm_min, kp=gains["kp"], kpy=kpy, kd=gains["kd"],
                              kff=gains["kff"], corner="inner" if inner else "outer",
                              mode=mode, leg_mm=leg_mm, accel_mm_s2=accel_mm_s2, ideal=ideal,
                              inertia=inertia, in_position_um=in_position_um,
                              kd_reading=kd_reading, kff_reading=kff_reading)
    check_stable(machine, kp=gains["kp"], kpy=kpy, kd=gains["kd"], kff=gains["kff"],
                 inertia=inertia, ideal=ideal)
    study = corner_study(machine, settings, progress=progress_wanted(ctx))
    doc = study.to_dict()
    doc["readings"] = {"kd": kd_reading, "kff": kff_reading}  # of --kd / --kff
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, study, doc))


def plot_names(modes: tuple[str, ...]) -> list[str]:
    """The PNG files ``--out`` writes for these modes."""
    names = []
    for m in modes:
        k = m.replace("-", "_")
        names += [f"velocity_{k}.png", f"corner_{k}.png", f"deviation_{k}.png",
                  f"y_deviation_{k}.png", f"following_error_{k}.png", f"current_{k}.png"]
    return names


def _write_report(rep: Any, study: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot import corner as pc
    from metro.io.predicted import write_predicted_csv

    modes = study.settings.modes
    plots = (pc.plot_corner_velocity, pc.plot_corner_detail, pc.plot_corner_deviation_sets,
             pc.plot_corner_y_deviation, pc.plot_corner_following_error,
             pc.plot_corner_currents)
    names = iter(plot_names(modes))
    images = []
    for m in modes:
        for fn in plots:
            fig, ax = plt.subplots(figsize=(7, 7) if fn is pc.plot_corner_detail else (7, 4))
            fn(study, mode=m, ax=ax)
            images.append(rep.figure(fig, next(names)))
    for i, m in enumerate(modes):
        name = "predicted.csv" if i == 0 else f"predicted_{m.replace('-', '_')}.csv"
        write_predicted_csv(rep.folder / name, study.predicted(m))
    rows = thesis_rows(doc["thesis"])
    accel = doc["settings"]["accel_mm_s2"]
    rep.markdown([
        "# 90° corner study", "",
        "Thesis sec. 4.7. X moves the first leg (+x), Y the second (+y): a left turn. "
        "Contour error = distance to the programmed legs, + inside the turn. Corner zone: "
        "tool within half a leg of the corner. Axis deviations in the material "
        "convention (+ away from the material = undercut, - into it = overcut).",
        "",
        f"Reference: {'feed steps' if accel == 'inf' else 'trapezoidal feed profiles'}; "
        "exact-stop: one profile per block, the second block starts on the first CNC "
        "period after the first has stopped; continuous: one profile along both legs, "
        "the velocity turns at the corner within one period.", "",
        "```", *summary_lines(doc), "```", "",
        *(["## Beside the thesis", "", *rows, ""] if doc["thesis"] else []),
        *[f"![{n}]({n})\n" for n in images],
        "`predicted.csv`"
        + (f" ({modes[0]}; `predicted_{modes[1].replace('-', '_')}.csv`: {modes[1]})"
           if len(modes) > 1 else "")
        + ": t [s], x_ref, y_ref, x, y [mm], segment, contour_error [µm] (+ left of "
          "travel = inside the turn).", "",
    ])


__all__ = ["command", "summary_lines", "plot_names", "SCHEMA", "UNITS"]


def _time_text(t_s: float) -> str:
    """A derivative time in µs below 1 ms, else in ms (Td under either reading of Kd)."""
    return f"{t_s * 1e6:.3g} µs" if t_s < 1e-3 else f"{t_s * 1e3:.3g} ms"
