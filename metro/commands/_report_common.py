"""Options and input reading shared by ``metro fit`` and ``metro report`` (not a command)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

UNIT_CHOICES = ("mm", "inch", "um")
PLANE_CHOICES = ("best", "xy", "yz", "zx", "xz")


def input_options(func: Callable) -> Callable:
    """``POINTS`` argument plus ``--units`` and ``--plane``."""
    func = click.option("--plane", type=click.Choice(PLANE_CHOICES), default=None,
                        help="Project 3-D points on this plane (default: best-fit plane).")(func)
    func = click.option("--units", type=click.Choice(UNIT_CHOICES), default=None,
                        help="Units of the file's numbers (default: from the file, else mm).")(func)
    return click.argument("points_file", metavar="POINTS",
                          type=click.Path(exists=True, dir_okay=False, path_type=Path))(func)


def read_cloud(path: Path, *, units: str | None, plane: str | None, quiet: bool) -> Any:
    """Read the points; print what was skipped as warnings on stderr."""
    from metro.io import read_points

    cloud = read_points(path, units=units, plane=plane)
    if not quiet:
        for problem in cloud.skipped:
            click.echo(f"metro: warning: {path.name} {problem.where}: {problem.message}",
                       err=True)
    return cloud
