"""``metro info POINTS``: what was read from a point file."""

from __future__ import annotations

import click

from metro.clikit import EXIT_CODES_HELP, json_option
from metro.commands._points_options import check_points_file, points_options
from metro.output import echo_json


@click.command(name="info", epilog=EXIT_CODES_HELP)
@points_options
@json_option
def command(points: str, units: str | None, plane: str | None, curve_points: int,
            as_json: bool) -> None:
    """Show what POINTS (CSV/TXT or IGES) holds: format, units, number of points,
    bounding box, projection plane, IGES entities read, and the lines or entities
    skipped and why.

    Example: metro info data/samples/hole-d44.igs --json
    """
    from metro.io import read_points

    check_points_file(points)
    cloud = read_points(points, units=units, plane=plane, curve_points=curve_points)
    info = cloud.to_dict()
    if as_json:
        echo_json({"input": info}, schema="metro.info/1", units={"length": "mm",
                                                                 "flatness": "um"})
        return
    bb = info["bounding_box_mm"]
    click.echo(f"{cloud.source}: {cloud.format.upper()}, {cloud.n_points} points, units "
               f"{cloud.units} ({cloud.units_source}), coordinates below in mm")
    if cloud.n_points:
        for k, axis in enumerate("xyz"):
            click.echo(f"  {axis}: {bb['min'][k]:.6g} .. {bb['max'][k]:.6g}")
    if cloud.plane is not None:
        pl = cloud.plane
        click.echo(f"  plane: {pl.name} ({pl.method}), normal "
                   f"({', '.join(f'{v:.6f}' for v in pl.normal)}), flatness "
                   f"{pl.flatness_um:.3f} µm")
    if cloud.entities:
        counts: dict[str, int] = {}
        for e in cloud.entities:
            key = f"{e.entity_type} form {e.form} ({e.name})"
            counts[key] = counts.get(key, 0) + e.n_points
        for key, n in counts.items():
            click.echo(f"  read: {key}: {n} points")
    click.echo(f"  skipped: {len(cloud.skipped)}")
    for p in cloud.skipped:
        click.echo(f"    {p.where}: [{p.code}] {p.message}")
