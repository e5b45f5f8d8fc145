"""``metro fit POINTS --circle|--line``: a quick fit of all the points of a file."""

from __future__ import annotations

from pathlib import Path

import click

from metro.clikit import EXIT_CODES_HELP, json_option
from metro.commands._report_common import input_options, read_cloud
from metro.output import echo_json

METHOD_CHOICES = ("all", "lsci", "mzci", "mici", "mcci")


@click.command(
    "fit",
    help="Fit one circle (ISO 12181-2 reference circles LSCI, MZCI, MICI, MCCI) or one "
         "least-squares line to all the points of POINTS (CSV/TXT or IGES).\n\n"
         "Example: metro fit hole.csv --circle --json\n\n"
         "3 points give LSCI, MCCI and MICI (MZCI needs 4). The MICI is undefined on an open "
         "arc (points that do not enclose their largest empty circle): it is then listed as "
         "not defined and the others are fitted; --method mici exits 3 (the input's "
         "nature, not a failed computation).\n\n" + EXIT_CODES_HELP)
@input_options
@click.option("--circle", "shape", flag_value="circle", default=True,
              help="Fit a circle (default).")
@click.option("--line", "shape", flag_value="line", help="Fit a straight line instead.")
@click.option("--method", type=click.Choice(METHOD_CHOICES), default="all", show_default=True,
              help="Which reference circle(s).")
@json_option
@click.pass_context
def command(ctx: click.Context, points_file: Path, units: str | None, plane: str | None,
            shape: str, method: str, as_json: bool) -> None:
    """Fit a circle or a line."""
    verbosity = getattr(ctx.obj, "verbosity", 0)
    cloud = read_cloud(points_file, units=units, plane=plane, quiet=verbosity < 0,
                       min_points=2 if shape == "line" else 3)
    undefined: dict[str, str] = {}
    if shape == "line":
        from metro.fit.line import fit_line

        feature = {"kind": "line", **fit_line(cloud.points, robust=False).to_dict()}
    else:
        from metro.fit.circle import METHODS, fit_circle, reference_circles

        if method == "all":
            feature = {"kind": "circle", **reference_circles(cloud.points).to_dict()}
            undefined = feature.get("undefined", {})
        else:
            feature = {"kind": "circle", method: fit_circle(cloud.points, method=method).to_dict()}
        feature = {k: v for k, v in feature.items() if k in ("kind", "undefined") or k in METHODS}
    payload = {"input": cloud.to_dict(), "features": [feature]}
    if as_json:
        echo_json(payload, schema="metro.fit/1",
                  units={"length": "mm", "deviation": "um", "angle": "deg"})
        return
    click.echo(f"{points_file.name}: {cloud.n_points} points ({cloud.format})")
    if shape == "line":
        click.echo(f"line LSLI: point ({feature['point_mm'][0]:.6f}, {feature['point_mm'][1]:.6f})"
                   f" mm, angle {feature['angle_deg']:.6f} deg, straightness "
                   f"{feature['straightness_um']:.3f} µm")
        return
    for m in ("lsci", "mzci", "mici", "mcci"):
        if m in undefined:
            click.echo(f"{m.upper()}: not defined: {undefined[m]}")
        elif m in feature:
            f = feature[m]
            extra = (f", RONp {f['ronp_um']:.3f}, RONv {f['ronv_um']:.3f}, "
                     f"RONq {f['ronq_um']:.3f} µm") if m == "lsci" else ""
            click.echo(f"{m.upper()}: centre ({f['center_mm'][0]:.6f}, {f['center_mm'][1]:.6f})"
                       f" mm, D {2 * f['radius_mm']:.6f} mm, RONt {f['ront_um']:.3f} µm{extra}")
