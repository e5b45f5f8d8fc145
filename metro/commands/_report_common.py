"""Options and input reading shared by ``metro fit`` and ``metro report`` (not a command)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from metro.cliparams import InputFile

UNIT_CHOICES = ("mm", "inch", "um")
PLANE_CHOICES = ("best", "xy", "yz", "zx", "xz")


def input_options(func: Callable) -> Callable:
    """``POINTS`` argument plus ``--units`` and ``--plane``."""
    func = click.option("--plane", type=click.Choice(PLANE_CHOICES), default=None,
                        help="Project 3-D points on this plane (default: best-fit plane).")(func)
    func = click.option("--units", type=click.Choice(UNIT_CHOICES), default=None,
                        help="Units of the file's numbers (default: from the file, else mm).")(func)
    return click.argument("points_file", metavar="POINTS", type=InputFile())(func)


def read_cloud(path: Path, *, units: str | None, plane: str | None, quiet: bool,
               min_points: int = 1) -> Any:
    """Read the points; print what was skipped as warnings on stderr.

    Fewer than ``min_points`` points (e.g. an IGES file of arcs and notes only) is an
    input error that names the file, not a fit's anonymous "fewer than 4 points".
    """
    from metro.errors import InputError
    from metro.io import read_points

    cloud = read_points(path, units=units, plane=plane)
    if not quiet:
        for problem in cloud.skipped:
            click.echo(f"metro: warning: {path.name} {problem.where}: {problem.message}",
                       err=True)
    if cloud.n_points < min_points:
        skipped = len(cloud.skipped)
        why = f"; {skipped} line(s) or entities skipped (see metro info)" if skipped else ""
        raise InputError(f"{path.name}: {cloud.n_points} point(s) read, at least {min_points} "
                         f"needed{why}")
    return cloud
