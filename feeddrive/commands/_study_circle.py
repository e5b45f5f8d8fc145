"""``feeddrive study circle``: biaxial circular contouring (thesis sec. 4.6).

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
from feeddrive.commands._output import thesis_lines, thesis_rows
from metro.atomic import check_new_output
from metro.clikit import json_option, out_options, progress_wanted
from metro.output import emit

SCHEMA = "feeddrive.study.circle/1"
UNITS = {
    "radial_error_um": "um", "contour_error_um": "um", "following_error_um": "um",
    "axis_deviation_um": "um", "peak_current_a": "A", "imax_a": "A",
    "ellipse.major_axis_deg": "deg", "ellipse.amplitude_um": "um", "kv_per_s": "1/s",
    "tau_s": "s", "ts_s": "s", "settle_s": "s", "kp": "bit/mm",
    "radius_mm": "mm", "feed_mm_min": "mm/min",
}


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of a circle-study document."""
    s = doc["settings"]
    r, ce, fe = doc["radial_error_um"], doc["contour_error_um"], doc["following_error_um"]
    cf = doc["closed_form"]
    lines = [
        f"{doc['machine']}: circle R = {s['radius_mm']:g} mm, F = {s['feed_mm_min']:g} mm/min, "
        f"{s['direction']}, {'ideal (linear) loop' if s['ideal'] else 'nonlinear loop'}, "
        f"Ts = {doc['ts_s'] * 1e3:g} ms"
        + (f", {s['accdec']} acc/dec T1 = {s['t1_s'] * 1e3:g} ms" if s["accdec"] != "none"
           else ""),
        f"  Kv x/y = {doc['kv_per_s']['x']:.4g}/{doc['kv_per_s']['y']:.4g} 1/s, "
        f"tau x/y = {doc['tau_s']['x'] * 1e3:.4g}/{doc['tau_s']['y'] * 1e3:.4g} ms",
        f"  radial error [µm]: max {r['max']:.4g}, min {r['min']:.4g}, mean {r['mean']:.4g} "
        f"(closed form, sampled-data loop: {-cf['radius_loss_um']:.4g})",
        f"  contour error max |.| {ce['max_abs']:.4g} µm; following error max x "
        f"{fe['x_max']:.4g} µm, y {fe['y_max']:.4g} µm (v/Kv: "
        f"{cf['steady_following_error_um']['x']:.4g}/{cf['steady_following_error_um']['y']:.4g})",
        f"  axis deviation max x {doc['axis_deviation_um']['x_max']:.4g} µm, "
        f"y {doc['axis_deviation_um']['y_max']:.4g} µm",
        f"  ellipse: major axis {doc['ellipse']['major_axis_deg']:.2f} deg, amplitude "
        f"{doc['ellipse']['amplitude_um']:.4g} µm (closed form {cf['ellipse_amplitude_um']:.4g}, "
        f"first order (v/2)|1/Kvx - 1/Kvy| = {cf['ellipse_first_order_um']:.4g})",
        f"  peak current x {doc['peak_current_a']['x']:.4g} A, y "
        f"{doc['peak_current_a']['y']:.4g} A (Imax {doc['imax_a']:g} A)",
    ]
    return lines + thesis_lines(doc["thesis"], section="sec. 4.6.4")


@click.command(name="circle", help=(
    "Circle study (thesis section 4.6): the CNC interpolates a full circle (reference words), "
    "X and Y follow it; reports radial error (actual minus programmed radius), contour error, "
    "following error and motor current per axis, the ellipse (2-lobe) term, the loop as "
    "simulated, closed forms of the linear loop and the thesis's figures. --out writes "
    "report.md, report.json, predicted.csv and path, quadrants, polar, following_error and "
    "current plots."))
@preset_options
@click.option("--radius", "radius_mm", type=float, default=30.0, show_default=True,
              help="Circle radius R [mm].")
@click.option("--feed", "feed_mm_min", type=float, default=2000.0, show_default=True,
              help="Feed F [mm/min].")
@controller_options
@reading_options
@click.option("--kpy", type=float, default=None, help="Kp of Y [bit/mm]; default: --kp.")
@click.option("--direction", type=click.Choice(["ccw", "cw"]), default="ccw",
              show_default=True, help="Sense of travel (G3 = ccw, G2 = cw).")
@ideal_option
@inertia_option()
@click.option("--method", type=click.Choice(["exact", "euler", "taylor2", "taylor3", "tustin"]),
              default="exact", show_default=True, help="Reference-word method (A, B).")
@click.option("--revolutions", type=float, default=1.0, show_default=True,
              help="Length of the evaluated run in revolutions; the simulation runs the "
                   "start transient (10/Kv) longer.")
@click.option("--accdec", type=click.Choice(["none", "exponential", "linear"]), default="none",
              show_default=True, help="Acc/dec filter after interpolation, per axis.")
@click.option("--t1", "t1_s", type=float, default=0.0,
              help="Time constant T1 of the acc/dec filter [s] (e.g. 0.032).")
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, preset: str, overrides: tuple[str, ...], radius_mm: float,
            feed_mm_min: float, kp: float | None, kd: float | None, kff: float | None,
            kv_per_s: float | None, td_s: float | None, ff_percent: float | None,
            kd_reading: str, kff_reading: str, kpy: float | None, direction: str,
            ideal: bool, inertia: str, method: str,
            revolutions: float, accdec: str, t1_s: float, as_json: bool, out_dir: Any,
            overwrite: bool) -> None:
    from feeddrive.studies.circle import CircleSettings, circle_study

    check_new_output(out_dir, overwrite)  # fail before the study runs
    machine = load(preset, overrides)
    gains = panel_settings(machine, "x", kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s, td_s=td_s,
                           ff_percent=ff_percent, kd_reading=kd_reading,
                           kff_reading=kff_reading)  # --kv/--td/--ff-percent -> panel units
    kp, kd, kff = gains["kp"], gains["kd"], gains["kff"]
    settings = CircleSettings(radius_mm=radius_mm, feed_mm_min=feed_mm_min, kp=kp, kpy=kpy,
                              kd=kd, kff=kff, direction=direction, ideal=ideal,
                              inertia=inertia, method=method, revolutions=revolutions,
                              accdec=accdec, t1_s=t1_s)
    check_stable(machine, kp=kp, kpy=kpy, kd=kd, kff=kff, inertia=inertia,
                 ideal=ideal)
    study = circle_study(machine, settings, progress=progress_wanted(ctx))
    doc = study.to_dict()
    doc["readings"] = {"kd": kd_reading, "kff": kff_reading}  # of --kd / --kff
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, study, doc))


def _write_report(rep: Any, study: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot import path as plot_path
    from metro.io.predicted import write_predicted_csv

    fig, ax = plt.subplots(figsize=(6, 6))
    plot_path.plot_circle_paths(study, ax=ax)
    rep.figure(fig, "path.png")
    fig, axes = plt.subplots(2, 2, figsize=(9, 9))
    plot_path.plot_circle_quadrants(study, axes=axes)
    rep.figure(fig, "quadrants.png")
    fig = plt.figure(figsize=(6, 6))
    plot_path.plot_circle_polar(study, ax=fig.add_subplot(projection="polar"))
    rep.figure(fig, "polar.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    plot_path.plot_circle_following_error(study, ax=ax)
    rep.figure(fig, "following_error.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    plot_path.plot_circle_currents(study, ax=ax)
    rep.figure(fig, "current.png")
    write_predicted_csv(rep.folder / "predicted.csv", study.predicted())
    rows = thesis_rows(doc["thesis"])
    rep.markdown([
        "# Circle study", "",
        "Thesis sec. 4.6. Radial error = actual minus programmed radius (a loss is "
        "negative); contour error + left of travel; statistics after the start transient "
        f"(t >= {doc['settle_s']:.3g} s).", "",
        "```", *summary_lines(doc), "```", "",
        *(["## Thesis figures", "", *rows, ""] if doc["thesis"] else []),
        "![paths](path.png)", "", "![quadrants](quadrants.png)", "",
        "![polar deviation](polar.png)", "", "![following error](following_error.png)", "",
        "![motor currents](current.png)", "",
        "`predicted.csv`: t [s], x_ref, y_ref, x, y [mm], segment, contour_error [µm].", "",
    ])
