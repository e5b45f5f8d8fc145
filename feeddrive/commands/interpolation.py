"""``feeddrive interpolation``: errors of reference-word circular interpolation per method."""

from __future__ import annotations

from typing import Any

import click

from metro.clikit import json_option, out_options
from metro.output import emit

SCHEMA = "feeddrive.interpolation/1"
UNITS = {
    "radius_mm": "mm", "feed_mm_min": "mm/min", "ts_s": "s", "blu_um": "um",
    "step_angle_rad": "rad", "n_samples": "1", "chord_error_um": "um",
    "radius_drift_um": "um", "feed_error_pct": "%", "gain": "1", "ts_max_s": "s",
    "radius_min_mm": "mm",
}
# feeddrive.cnc.reference_word.METHODS, and "all"
METHOD_CHOICES = ("exact", "euler", "taylor2", "taylor3", "tustin", "all")


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text table of an interpolation document."""
    lines = [
        f"circle R = {doc['radius_mm']:g} mm at F = {doc['feed_mm_min']:g} mm/min, "
        f"Ts = {doc['ts_s'] * 1e3:g} ms: a = F Ts / R = {doc['step_angle_rad']:.6g} rad, "
        f"n = 2 pi R / (F Ts) = {doc['n_samples']:.2f} samples per revolution",
        f"{'method':8s} {'chord err [µm]':>15s} {'drift/rev [µm]':>15s} "
        f"{'feed err [%]':>13s} {'< 1 BLU':>8s}",
    ]
    for name, m in doc["methods"].items():
        lines.append(
            f"{name:8s} {m['chord_error_um']:15.6g} {m['radius_drift_um']:15.6g} "
            f"{m['feed_error_pct']:13.4g} {'yes' if m['chord_within_blu'] else 'NO':>8s}"
        )
    lines.append(
        f"chord error <= 1 BLU ({doc['blu_um']:g} µm): Ts <= {doc['ts_max_s'] * 1e3:.4g} ms "
        f"at this radius, R >= {doc['radius_min_mm']:.4g} mm at this feed and Ts"
    )
    return lines


@click.command(name="interpolation", help=(
    "Reference-word circular interpolation (thesis 4.43-4.58): x(i+1) = A x(i) - B y(i), "
    "y(i+1) = A y(i) + B x(i) with A, B by method (exact cos/sin, Euler, 2nd/3rd-order "
    "Taylor, Tustin). Per method: chord (sagitta) error R(1 - cos(a/2)), radius drift after "
    "one revolution (round(n) steps), feed-rate error; n = 2 pi R/(F Ts); the largest Ts and "
    "the smallest radius keeping the chord error under 1 BLU. --out writes report.md, "
    "report.json and drift.png."))
@click.option("--radius", "radius_mm", type=float, default=30.0, show_default=True,
              help="Circle radius R [mm].")
@click.option("--feed", "feed_mm_min", type=float, default=2000.0, show_default=True,
              help="Feed F [mm/min].")
@click.option("--ts", "ts_s", type=float, default=0.001, show_default=True,
              help="CNC sampling period Ts [s].")
@click.option("--method", type=click.Choice(METHOD_CHOICES), default="all", show_default=True,
              help="Approximation of A and B.")
@click.option("--blu-um", type=float, default=None,
              help="Basic length unit [µm]; default: the --preset's coarsest axis, else 4 "
                   "(the thesis machine: 10 mm pitch / 2500 pulses).")
@click.option("--preset", default=None, metavar="NAME|FILE",
              help="Machine preset to take the BLU from (optional).")
@json_option
@out_options
def command(radius_mm: float, feed_mm_min: float, ts_s: float, method: str,
            blu_um: float | None, preset: str | None, as_json: bool, out_dir: Any,
            overwrite: bool) -> None:
    from feeddrive.cnc import chord_error as ce
    from feeddrive.cnc.reference_word import METHODS

    blu_source = "option"
    if blu_um is None and preset is not None:
        from feeddrive.machine import derived, params

        machine = params.load_machine(preset)
        blu_um = max(derived.blu_m(a.transmission, a.encoder) for a in machine.axes.values()) * 1e6
        blu_source = f"preset {machine.name}"
    elif blu_um is None:
        blu_um = ce.DEFAULT_BLU_MM * 1000.0
        blu_source = "default (thesis machine)"
    methods = METHODS if method == "all" else (method,)
    errors = [ce.circle_errors(radius_mm=radius_mm, feed_mm_min=feed_mm_min, ts_s=ts_s,
                               method=m, blu_mm=blu_um / 1000.0) for m in methods]
    e0 = errors[0]
    doc = {
        "radius_mm": e0.radius_mm, "feed_mm_min": e0.feed_mm_min, "ts_s": e0.ts_s,
        "blu_um": blu_um, "blu_source": blu_source,
        "step_angle_rad": e0.step_angle_rad, "n_samples": e0.n_samples,
        "n_steps": e0.n_steps,
        "methods": {e.method: e.to_dict() for e in errors},
        "ts_max_s": ce.max_ts_for_chord(radius_mm=radius_mm, feed_mm_min=feed_mm_min,
                                        blu_mm=blu_um / 1000.0),
        "radius_min_mm": ce.min_radius_for_chord(feed_mm_min=feed_mm_min, ts_s=ts_s,
                                                 blu_mm=blu_um / 1000.0),
    }
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, doc, methods))


def _write_report(rep: Any, doc: dict[str, Any], methods: tuple[str, ...]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.cnc.interpolate import circular_interpolation
    from feeddrive.plot.path import plot_interpolation_drift

    circles = [circular_interpolation(radius_mm=doc["radius_mm"],
                                      feed_mm_min=doc["feed_mm_min"], ts_s=doc["ts_s"],
                                      method=m) for m in methods]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    plot_interpolation_drift(circles, ax=ax)
    rep.figure(fig, "drift.png")
    rep.markdown([
        "# Reference-word circular interpolation", "",
        "Thesis sec. 4.6.1 (eq. 4.43-4.58). Chord error = sagitta of one step "
        "R (1 - cos(a'/2)) with a' = atan2(B, A) the angle the method turns; drift = "
        "radius after round(n) steps minus R; feed error = a'/a - 1.", "",
        "```", *summary_lines(doc), "```", "",
        "![Radius drift per method](drift.png)", "",
    ])
