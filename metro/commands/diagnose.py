"""``metro diagnose MEASURED --feed F``: servo mismatch from a measured circle, verified.

The measured-data analysis is :mod:`metro.evaluate.servo` (no feeddrive import: feeddrive imports
metro, never the reverse in the library). Only this command imports feeddrive, inside
its functions, for two things: the preset's nominal Kv, tau and Ts at the given panel
Kp (:func:`feeddrive.machine.derived.axis_constants`), and the verification, a simulation of the
same circle with :func:`feeddrive.studies.circle.circle_study`.

Verification: the simulated machine is the preset with the diagnosed mismatch put in:
each axis's plant gain is scaled by ``Kv_effective / Kv_nominal`` (done by simulating
``Kp * factor``, which gives the same loop gain in the linear loop). "before" runs the
current panel Kp, "after" the recommended ones, both on that machine, ideal (linear)
loop, so that the prediction contains the diagnosed mismatch and nothing the measurement
did not show.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import EXIT_CODES_HELP, json_option, out_options
from metro.cliparams import InputFile
from metro.commands._report_common import direction_option

SCHEMA = "metro.diagnose/1"
UNITS = {"length": "mm", "deviation": "um", "angle": "deg", "feed": "mm/min", "time": "ms",
         "kv": "1/s", "kp": "panel (bit/mm)"}
UNIT_CHOICES = ("mm", "inch", "um")
PLANE_CHOICES = ("best", "xy", "yz", "zx", "xz")
_REVOLUTIONS = 1.25


def _positive_option(name: str, value: float | None, what: str) -> None:
    import math

    from metro.errors import InputError

    if value is not None and not (math.isfinite(value) and value > 0):
        raise InputError(f"{name}: expected {what}, got {value:g}")


def _simulate(machine: Any, *, radius_mm: float, feed_mm_min: float, direction: str,
              panel_kp: tuple[float, float], factor: tuple[float, float],
              progress: bool) -> dict[str, Any]:
    """One circle study on the machine with the diagnosed plant factors."""
    import numpy as np

    from feeddrive.studies.circle import CircleSettings, circle_study

    model_kp = (panel_kp[0] * factor[0], panel_kp[1] * factor[1])
    st = CircleSettings(radius_mm=radius_mm, feed_mm_min=feed_mm_min, kp=model_kp[0],
                        kpy=model_kp[1], direction=direction, ideal=True,
                        revolutions=_REVOLUTIONS)
    study = circle_study(machine, st, progress=progress)
    doc = study.to_dict()
    # the plot's curve: the last full revolution (whole revolutions keep its mean unbiased)
    n_rev = int(round(2 * np.pi * radius_mm / (feed_mm_min / 60.0 * machine.cnc.ts_s)))
    pos = study.position_mm[-n_rev:]
    return {
        "settings": {"kp_x": panel_kp[0], "kp_y": panel_kp[1],
                     "kp_ratio_y_over_x": panel_kp[1] / panel_kp[0]},
        "model_kp": {"x": model_kp[0], "y": model_kp[1]},
        "kv_per_s": doc["kv_per_s"],
        "amplitude_um": doc["ellipse"]["amplitude_um"],
        "major_axis_deg": doc["ellipse"]["major_axis_deg"],
        "closed_form_amplitude_um": doc["closed_form"]["ellipse_amplitude_um"],
        "radial_error_mean_um": doc["radial_error_um"]["mean"],
        "_curve": (np.degrees(np.arctan2(pos[:, 1], pos[:, 0])),
                   study.radial_error_um[-n_rev:]),
    }


def verify(machine: Any, sm: Any, *, progress: bool = False) -> dict[str, Any]:
    """Predicted ellipse before (current Kp) and after (recommended Kp) on ``machine``.

    ``sm`` is a :class:`metro.evaluate.servo.ServoMismatch`; the machine gets the plant factors
    ``Kv_effective / Kv_nominal`` per axis (see the module doc). Returns the
    ``verification`` block (plus private ``_curve`` entries for the plot).
    """
    fx = sm.kv_per_s[0] / sm.kv_nominal_per_s[0]
    fy = sm.kv_per_s[1] / sm.kv_nominal_per_s[1]
    common = {"radius_mm": sm.path_radius_mm, "feed_mm_min": sm.feed_mm_min,
              "direction": sm.direction, "factor": (fx, fy), "progress": progress}
    from feeddrive.errors import ComputationError as SimulationError
    from metro.errors import ComputationError

    runs = {}
    for key, kp in (("before", sm.kp), ("after", sm.recommended_kp)):
        try:
            runs[key] = _simulate(machine, panel_kp=kp, **common)
        except SimulationError as exc:
            raise ComputationError(
                f"verification ({key}: Kp X {kp[0]:g}, Y {kp[1]:g} on {machine.name}): {exc}; "
                f"check --kp/--kpy and --preset") from exc
    before, after = runs["before"], runs["after"]
    a0, a1 = before["amplitude_um"], after["amplitude_um"]
    return {
        "model": (f"feeddrive.studies.circle, ideal (linear) sampled-data loop of preset "
                  f"{machine.name!r}, {_REVOLUTIONS} revolutions of R = "
                  f"{sm.path_radius_mm:g} mm at {sm.feed_mm_min:g} mm/min "
                  f"{sm.direction.upper()}, plant gain per axis scaled by Kv_effective / "
                  f"Kv_nominal"),
        "plant_kv_factor": {"x": fx, "y": fy},
        "measured_amplitude_um": sm.amplitude_um,
        "before": before,
        "after": after,
        "reduction_factor": a0 / a1 if a1 > 0 else None,
    }


def _scale_mismatch(sm: Any, diagnosis: list[Any], threshold_um: float = 0.5) -> list[Any]:
    """A scale-mismatch finding from the axial 2-lobe left after the servo model's share."""
    from metro.evaluate.diagnose import Diagnosis

    res = sm.axial_residual_um
    if any(d.kind == "scale_mismatch" for d in diagnosis) or \
            abs(res) < max(threshold_um, 4.0 * sm.standard_error_um):
        return []
    longer = "X" if res > 0 else "Y"
    return [Diagnosis(
        kind="scale_mismatch", size=sm.scale_mismatch_um_per_m, unit="µm/m",
        evidence=(f"axial 2 UPR term c2 = {sm.c2_um:+.2f} µm, of which the servo model "
                  f"(gain difference of the two loops) explains {sm.model_c2_um:+.2f} µm; "
                  f"the rest, {res:+.2f} µm (standard error {sm.standard_error_um:.2f} µm), "
                  f"means the {longer} axis travels {sm.scale_mismatch_um_per_m:.1f} µm/m "
                  f"further than the other"),
        details={"axial_residual_um": res, "longer_axis": longer})]


def _markdown(doc: dict[str, Any], name: str) -> str:
    sm, ver = doc["servo_mismatch"], doc["verification"]
    lines = [f"# Servo diagnosis: {name}", "",
             f"Machine preset: {doc['machine']}; feed {sm['feed_mm_min']:g} mm/min, "
             f"{sm['direction'].upper()}; {sm['n_points']} points.", "",
             "## Servo mismatch", "", sm["evidence"], "",
             "| quantity | value |", "|---|---|",
             f"| lag difference | {sm['lag_difference_ms']:.4f} ms |",
             f"| lagging axis | {sm['lagging_axis']} |",
             f"| ellipse major axis | {sm['ellipse_axis_deg']:.1f} deg |",
             f"| 2 UPR amplitude | {sm['amplitude_um']:.2f} µm |",
             f"| effective Kv X / Y | {sm['kv_per_s']['x']:.2f} / {sm['kv_per_s']['y']:.2f} 1/s "
             f"({sm['kv_basis']}) |",
             f"| current Kp X / Y | {sm['kp']['x']:g} / {sm['kp']['y']:g} |",
             f"| recommended Kpy / Kpx | {sm['recommended_kp_ratio_y_over_x']:.4f} |",
             f"| recommended Kp X / Y | {sm['recommended_kp']['x']:.1f} / "
             f"{sm['recommended_kp']['y']:.1f} |", "",
             "## Verification (simulation)", "", ver["model"] + ".", "",
             "| | Kp X / Y | ellipse amplitude [µm] | major axis [deg] |", "|---|---|---|---|"]
    for key in ("before", "after"):
        b = ver[key]
        axis = f"{b['major_axis_deg']:.1f}" if b["amplitude_um"] >= 1e-3 else "- (no ellipse)"
        lines.append(f"| {key} | {b['settings']['kp_x']:.1f} / {b['settings']['kp_y']:.1f} | "
                     f"{b['amplitude_um']:.3f} | {axis} |")
    red = ver["reduction_factor"]
    lines += ["", f"Measured amplitude {ver['measured_amplitude_um']:.2f} µm; predicted "
              f"reduction factor {'n/a' if red is None else f'{red:.3g}'} (the ideal model's "
              f"axes then differ only in what a Kp cannot change).", "",
              "![servo](servo.png)", "", "## Other findings", ""]
    lines += [f"- **{d['kind']}** ({d['size']:.3g} {d['unit']}): {d['evidence']}"
              for d in doc["diagnosis"]] or ["- none above the threshold"]
    lines += ["", "![polar deviation](polar.png)", ""]
    return "\n".join(lines)


@click.command(
    "diagnose",
    help="Diagnose the X/Y position loops from a measured circle (CMM or ballbar-style "
         "points): the 2 UPR ellipse gives the lag difference dt = e / v (e the diagonal "
         "peak-to-valley, v the feed), the lagging axis, the effective Kv of each axis (X "
         "anchored at its nominal Kv; with --kerf-compensated and --circle, both from the "
         "radius loss as well) and the Kpy/Kpx ratio that removes the mismatch, verified "
         "by a feeddrive simulation of the same circle before and after. Also lists the "
         "other findings of 'metro report' (squareness, scale mismatch, reversal spikes, "
         "backlash, centre offset). One direction cannot tell servo mismatch from "
         "squareness: the diagonal ellipse is read as servo mismatch. --direction is "
         "required: the direction of travel is never assumed.\n\n"
         "Example: metro diagnose hole-d44.csv --feed 2000 --direction ccw --circle D44@0,0"
         "\n\n"
         + EXIT_CODES_HELP)
@click.argument("measured_file", metavar="MEASURED", type=InputFile())
@click.option("--feed", "feed_mm_min", type=float, required=True, metavar="MM_PER_MIN",
              help="Path feed the circle was cut at, mm/min.")
@direction_option(required=True)
@click.option("--preset", default="mazak-stx48", show_default=True, metavar="NAME|TOML",
              help="feeddrive machine preset (nominal Kv, tau, Ts; the verification model).")
@click.option("--kp", "kpx", type=float, default=None, metavar="KPX",
              help="Panel Kp of X when the part was cut (default: the preset's).")
@click.option("--kpy", type=float, default=None, metavar="KPY",
              help="Panel Kp of Y (default: --kp, else the preset's).")
@click.option("--circle", "circle_spec", default=None, metavar="D44[@X,Y]",
              help="Nominal circle: diameter in mm, optional centre (gives the centre "
                   "offset and the radius change).")
@click.option("--kerf-compensated", is_flag=True,
              help="The cut was kerf compensated, so the radius change from nominal is the "
                   "servo's: estimate both Kv from it (needs --circle).")
@click.option("--units", type=click.Choice(UNIT_CHOICES), default=None,
              help="Units of the file's numbers (default: from the file, else mm).")
@click.option("--plane", type=click.Choice(PLANE_CHOICES), default=None,
              help="Project 3-D points on this plane (default: best-fit plane).")
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, measured_file: Path, feed_mm_min: float,
            direction: str | None,
            preset: str, kpx: float | None, kpy: float | None, circle_spec: str | None,
            kerf_compensated: bool, units: str | None, plane: str | None, as_json: bool,
            out_dir: Path | None, overwrite: bool) -> None:
    """Diagnose, recommend, verify."""
    import sys

    from metro.cliparams import check_output_target
    from metro.commands._report_common import require_direction
    from metro.output import json_document

    direction = require_direction(direction, "metro diagnose")
    check_output_target(out_dir, overwrite)
    from metro.errors import InputError

    _positive_option("--feed", feed_mm_min, "a positive feed in mm/min")
    _positive_option("--kp", kpx, "a positive panel Kp")
    _positive_option("--kpy", kpy, "a positive panel Kp")
    if kerf_compensated and circle_spec is None:
        raise InputError("--kerf-compensated needs the nominal diameter: give --circle D44")
    from metro.commands._report_common import read_cloud
    from metro.evaluate.roundness import parse_nominal
    from metro.evaluate.servo import servo_mismatch
    from metro.report.report import evaluate_circle

    nominal = parse_nominal(circle_spec) if circle_spec is not None else None
    verbosity = getattr(ctx.obj, "verbosity", 0)
    cloud = read_cloud(measured_file, units=units, plane=plane, quiet=verbosity < 0,
                       min_points=4)

    # feeddrive only here (the library metro.evaluate.servo never imports it)
    from feeddrive.machine.derived import axis_constants
    from feeddrive.machine.params import load_machine

    machine = load_machine(preset)
    kp_x = kpx if kpx is not None else machine.axis("x").controller.kp
    kp_y = kpy if kpy is not None else (kpx if kpx is not None
                                        else machine.axis("y").controller.kp)
    cx = axis_constants(machine, "x", kp=kp_x, feed_mm_min=feed_mm_min)
    cy = axis_constants(machine, "y", kp=kp_y, feed_mm_min=feed_mm_min)

    ev = evaluate_circle(cloud.points, nominal=nominal, direction=direction,
                         feed_mm_min=feed_mm_min)
    sm = servo_mismatch(ev.lsci_profile, feed_mm_min=feed_mm_min, direction=direction,
                        kp=(kp_x, kp_y), kv_nominal_per_s=(cx.kv_per_s, cy.kv_per_s),
                        tau_s=(cx.tau_s, cy.tau_s), delay_s=machine.cnc.ts_s / 2.0,
                        nominal_radius_mm=None if nominal is None else nominal.diameter_mm / 2,
                        kerf_compensated=kerf_compensated)
    diagnosis = list(ev.diagnosis) + _scale_mismatch(sm, list(ev.diagnosis))
    progress = sys.stderr.isatty() and verbosity >= 0 and not as_json
    ver = verify(machine, sm, progress=progress)
    curves = {f"predicted before (Kpy/Kpx {ver['before']['settings']['kp_ratio_y_over_x']:.3f})":
              ver["before"].pop("_curve"),
              f"predicted after (Kpy/Kpx {ver['after']['settings']['kp_ratio_y_over_x']:.3f})":
              ver["after"].pop("_curve")}
    lsci = ev.circles.lsci
    doc = {
        "input": cloud.to_dict(),
        "machine": machine.name,
        "circle": {"lsci_center_mm": lsci.center_mm.tolist(),
                   "lsci_diameter_mm": 2 * float(lsci.radius_mm),
                   "diameter_error_um": None if ev.comparison is None
                   else ev.comparison.diameter_error_um,
                   "center_offset_um": None if ev.comparison is None
                   else ev.comparison.center_offset_um,
                   "nominal": None if nominal is None else nominal.to_dict()},
        "servo_mismatch": sm.to_dict(),
        "diagnosis": [d.to_dict() for d in diagnosis],
        "verification": ver,
    }
    text = json_document(doc, schema=SCHEMA, units=UNITS)
    if out_dir is not None:
        import json

        from metro.atomic import atomic_write, report_folder, save_figure, use_agg

        use_agg()
        from metro.report.plots import plot_polar_deviation
        from metro.report.servo_plots import plot_servo

        with report_folder(out_dir, overwrite=overwrite) as tmp:
            save_figure(plot_servo(sm, predicted=curves).figure, tmp / "servo.png", dpi=110)
            save_figure(plot_polar_deviation(ev).figure, tmp / "polar.png", dpi=110)
            atomic_write(tmp / "report.md", _markdown(json.loads(text), measured_file.name))
            atomic_write(tmp / "report.json", text)
    if as_json:
        click.echo(text, nl=False)
        return
    b, a = ver["before"], ver["after"]
    click.echo(f"{measured_file.name}: {sm.evidence()}")
    click.echo(f"recommended Kp: X {sm.recommended_kp[0]:.1f}, Y {sm.recommended_kp[1]:.1f} "
               f"(Kpy/Kpx {sm.recommended_kp_ratio_y_over_x:.4f})")
    click.echo(f"simulated ellipse: before {b['amplitude_um']:.3f} µm at "
               f"{b['major_axis_deg']:.1f} deg, after {a['amplitude_um']:.3f} µm")
    for d in diagnosis:
        click.echo(f"  {d.kind}: {d.size:.3g} {d.unit}")
    if out_dir is not None:
        click.echo(f"wrote {out_dir}")
