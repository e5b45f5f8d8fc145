"""Options and input reading shared by ``metro fit`` and ``metro report`` (not a command)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from metro.cliparams import InputFile

UNIT_CHOICES = ("mm", "inch", "um")
PLANE_CHOICES = ("best", "xy", "yz", "zx", "xz")
DIRECTION_CHOICES = ("ccw", "cw")

# One rule for `metro report` and `metro diagnose`: the direction of travel is never assumed.
DIRECTION_RULE = (
    "The direction of travel is never assumed: the same ellipse means a lagging Y axis "
    "when cut CCW and a lagging X axis when cut CW."
)


def direction_option(*, required: bool) -> Callable[[Callable], Callable]:
    """``--direction ccw|cw``, the same option (and rule) in ``metro report`` and
    ``metro diagnose``. ``required``: the command cannot run without it (checked by
    :func:`require_direction`, for a message that says why)."""
    why = ("required: it decides which axis lags" if required
           else "without it the ellipse is reported but no lagging axis is named")
    return click.option("--direction", type=click.Choice(DIRECTION_CHOICES), default=None,
                        help=f"Direction the circle was cut in ({why}). {DIRECTION_RULE}")


def require_direction(direction: str | None, command: str) -> str:
    """The direction, or a usage error (exit 2) saying why ``command`` needs it."""
    if direction is None:
        raise click.UsageError(
            f"--direction ccw|cw is needed: {command} names the lagging axis and the Kp "
            "that removes the lag, and which axis lags depends on the direction the circle "
            "was cut in (the same ellipse is a Y lag CCW and an X lag CW); it is not assumed")
    return direction


def warn_no_direction(feed_mm_min: float | None, direction: str | None, *,
                      quiet: bool) -> None:
    """``--feed`` without ``--direction``: say on stderr that no axis is named."""
    if feed_mm_min is not None and direction is None and not quiet:
        click.echo("metro: warning: --feed without --direction: the lag is not given to an "
                   "axis (the direction of travel is not assumed); add --direction ccw|cw",
                   err=True)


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
