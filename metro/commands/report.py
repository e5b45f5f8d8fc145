"""``metro report POINTS``: the measured-part report (circle, corners, tolerance verdict)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import (
    EXIT_CODES_HELP,
    EXIT_VERDICT,
    check_pdf_target,
    json_option,
    out_options,
    pdf_options,
)
from metro.cliparams import InputFile
from metro.commands._points_options import check_points_file
from metro.commands._report_common import (
    direction_option,
    input_options,
    read_cloud,
    warn_no_direction,
)

ON_CHOICES = ("points", "spline")


def _figures(features: list[Any]) -> list[tuple[str, str, Any]]:
    """(feature label, file name, figure) for every plot of the report."""
    import matplotlib.pyplot as plt

    from metro.report.plots import plot_harmonics, plot_polar_deviation, plot_quadrant
    from metro.report.report import CircleEvaluation

    figs = []
    for n, f in enumerate(features, start=1):
        if isinstance(f, CircleEvaluation):
            ax = plot_polar_deviation(f)
            figs.append((f.label, f"circle{n}-polar.png", ax.figure))
            fig, axes = plt.subplots(2, 2, figsize=(10, 6), constrained_layout=True)
            for q, a in zip((1, 2, 3, 4), axes.ravel(), strict=True):
                plot_quadrant(f, q, ax=a)
            figs.append((f.label, f"circle{n}-quadrants.png", fig))
            figs.append((f.label, f"circle{n}-harmonics.png", plot_harmonics(f).figure))
        elif hasattr(f, "plot"):
            figs.append((f.label, f"{f.label.replace(' ', '')}.png", f.plot().figure))
    return figs


def _evaluation_line(doc: dict[str, Any], filter_text: str | None, on: str,
                     direction: str | None, feed_mm_min: float | None) -> str:
    """How the points were evaluated, for the PDF header."""
    parts = [f"on the {on}", f"filter {filter_text or 'none'}",
             f"direction {direction.upper() if direction else 'not given'}",
             f"feed {feed_mm_min:g} mm/min" if feed_mm_min else "feed not given"]
    tol = [f.get("tolerance_um") for f in doc["features"] if f.get("tolerance_um")]
    parts.append(f"tolerance zone {tol[0]:g} µm" if tol else "no tolerance given")
    return ", ".join(parts)


@click.command(
    "report",
    help="Report on a measured part: the ISO 12181-2 reference circles with RON values, the "
         "comparison with a nominal circle (--circle D44 or D44@X,Y), quadrants, harmonics "
         "and machine diagnostics, and 90 degree corners (--corner X,Y[:inner|outer]). By "
         "default the measured points are evaluated unfiltered; --filter 50upr applies a "
         "Gaussian filter, --on spline evaluates a resampled smoothing spline. "
         "--tolerance-um T is a zone width: MZCI RONt <= T and, with a nominal, "
         "|deviation| <= T/2; exit 1 when exceeded. The direction of travel is never "
         "assumed: with --direction (and --feed) the diagnosis names the lagging axis.\n\n"
         "Example: metro report hole.csv --circle D44 --direction ccw --feed 2000 "
         "--tolerance-um 20 --out hole-report\n\n"
         + EXIT_CODES_HELP)
@input_options
@click.option("--circle", "circle_spec", default=None, metavar="D44[@X,Y]",
              help="Nominal circle: diameter in mm, optional centre in part coordinates.")
@click.option("--corner", "corners", multiple=True, metavar="X,Y[:inner|outer]|auto",
              help="A 90 degree corner with nominal vertex X,Y, or 'auto' to find it "
                   "(repeatable).")
@click.option("--tolerance-um", type=float, default=None, help="Tolerance zone width, µm.")
@click.option("--filter", "filter_text", default=None, metavar="15upr|50upr|150upr|500upr",
              help="Gaussian filter before the evaluation (default: none).")
@click.option("--on", "on", type=click.Choice(ON_CHOICES), default="points", show_default=True,
              help="Evaluate the measured points or a resampled smoothing spline.")
@click.option("--spline-step", "spline_step_mm", type=float, default=0.02, show_default=True,
              metavar="MM", help="Arc-length step of the resampled spline (--on spline).")
@direction_option(required=False)
@click.option("--feed", "feed_mm_min", type=float, default=None, metavar="MM_PER_MIN",
              help="Cutting feed in mm/min (gives the servo lag difference dt = 2a/v).")
@click.option("--reverse", "reverse_file", default=None, metavar="POINTS2",
              type=InputFile(),
              help="The same circle cut in the opposite direction (needs --direction): "
                   "tells servo mismatch from squareness.")
@pdf_options()
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, points_file: Path, units: str | None, plane: str | None,
            circle_spec: str | None, corners: tuple[str, ...], tolerance_um: float | None,
            filter_text: str | None, on: str, spline_step_mm: float, direction: str | None,
            feed_mm_min: float | None, reverse_file: Path | None, pdf: bool,
            part_name: str | None, operator: str, machine: str, as_json: bool,
            out_dir: Path | None, overwrite: bool) -> None:
    """Evaluate and report."""
    from metro.cliparams import check_output_target
    from metro.output import json_document

    check_pdf_target(pdf, out_dir)
    check_output_target(out_dir, overwrite)
    from metro.errors import InputError
    from metro.evaluate.filter import parse_filter
    from metro.evaluate.roundness import parse_nominal
    from metro.report.document import SCHEMA, UNITS, markdown_report, report_document
    from metro.report.report import evaluate_circle

    if tolerance_um is not None and not tolerance_um > 0:
        raise InputError(f"--tolerance-um: expected a positive number of µm, got {tolerance_um}")
    if feed_mm_min is not None and not feed_mm_min > 0:
        raise InputError(f"--feed: expected a positive feed in mm/min, got {feed_mm_min}")
    if not spline_step_mm > 0:
        raise InputError(f"--spline-step: expected a positive step in mm, got {spline_step_mm}")
    filter_upr = parse_filter(filter_text)
    nominal = parse_nominal(circle_spec) if circle_spec is not None else None
    verbosity = getattr(ctx.obj, "verbosity", 0)
    warn_no_direction(feed_mm_min, direction, quiet=verbosity < 0)
    check_points_file(points_file)
    if reverse_file is not None:
        check_points_file(reverse_file)
    cloud = read_cloud(points_file, units=units, plane=plane, quiet=verbosity < 0,
                       min_points=4)
    reverse = None
    if reverse_file is not None:
        if direction is None:
            raise click.UsageError("--reverse needs --direction (of POINTS)")
        reverse = read_cloud(reverse_file, units=units, plane=plane,
                             quiet=verbosity < 0).points
    features: list[Any] = []
    if nominal is not None or not corners:
        features.append(evaluate_circle(cloud.points, nominal=nominal, filter_upr=filter_upr,
                                        on=on, tolerance_um=tolerance_um, direction=direction,
                                        feed_mm_min=feed_mm_min,
                                        spline_step_mm=spline_step_mm,
                                        reverse_points=reverse))
    if corners:
        from metro.report.report import measure_corners

        features += measure_corners(cloud.points, corners, source=Path(points_file).name)
    input_block = cloud.to_dict()
    doc = report_document(features, input_block=input_block)
    text = json_document(doc, schema=SCHEMA, units=UNITS)
    if out_dir is not None:
        from metro.atomic import atomic_write, report_folder, save_figure, use_agg

        use_agg()
        with report_folder(out_dir, overwrite=overwrite) as tmp:
            figs = _figures(features)
            plots: dict[str, dict[str, str]] = {}
            for label, name, _ in figs:
                plots.setdefault(label, {})[name.rsplit(".", 1)[0]] = name
            if pdf:
                import json

                from metro.report.pdf import pdf_header, write_pdf_report

                header = pdf_header(
                    part=part_name or points_file.stem,
                    file=f"{points_file.name} ({cloud.format}, {cloud.n_points} points, "
                         f"{len(cloud.skipped)} skipped)",
                    operator=operator, machine=machine, command="metro report",
                    evaluation=_evaluation_line(doc, filter_text, on, direction,
                                                feed_mm_min))
                write_pdf_report(tmp / "report.pdf", json.loads(text), header=header,
                                 figures=[fig for _, _, fig in figs])
            for _, name, fig in figs:
                save_figure(fig, tmp / name, dpi=110)
            md = markdown_report(features, input_block=input_block, plots=plots,
                                 title=f"Measured part: {points_file.name}")
            atomic_write(tmp / "report.md", md)
            atomic_write(tmp / "report.json", text)
    if as_json:
        click.echo(text, nl=False)
    else:
        for f in doc["features"]:
            if f["kind"] == "circle":
                z, ls = f["mzci"], f["lsci"]
                line = (f"{f['label']}: LSCI D {2 * ls['radius_mm']:.4f} mm, "
                        f"RONt LSCI {ls['ront_um']:.2f} / MZCI {z['ront_um']:.2f} µm")
                if f["diameter_error_um"] is not None:
                    line += (f", diameter error {f['diameter_error_um']:+.2f} µm, centre offset "
                             f"{f['center_offset_um']:.2f} µm")
                click.echo(line)
                for d in f["diagnosis"]:
                    click.echo(f"  {d['kind']}: {d['evidence']}")
            elif f["kind"] == "corner":
                v = f["vertex_mm"]
                click.echo(f"{f['label']}: vertex ({v[0]:.4f}, {v[1]:.4f}) mm, angle "
                           f"{f['angle_deg']:.3f} deg, bisector deviation "
                           f"{f['bisector_deviation_um']:+.2f} µm, rounding "
                           f"{f['rounding_radius_mm']:.3f} mm, D4 circle "
                           f"{f['inscribed_d4_deviation_um']:+.2f} µm")
            for c in f.get("checks", []):
                click.echo(f"  check {c['name']}: {c['value_um']:.2f} µm "
                           f"(limit {c['limit_um']:.2f}) {'pass' if c['ok'] else 'FAIL'}")
        if out_dir is not None:
            click.echo(f"report written to {out_dir}")
    if not doc["ok"]:
        ctx.exit(EXIT_VERDICT)
