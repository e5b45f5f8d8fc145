"""Options shared by the commands that read a point file (info, resample)."""

from __future__ import annotations

from collections.abc import Callable

import click

UNITS = ("mm", "inch", "um")
PLANES = ("best", "xy", "yz", "zx", "xz")


def points_options(func: Callable) -> Callable:
    """``POINTS`` argument with ``--units``, ``--plane`` and ``--curve-points``."""
    func = click.option("--curve-points", type=click.IntRange(min=2), default=200,
                        show_default=True,
                        help="Points per IGES B-spline curve (entity 126).")(func)
    func = click.option("--plane", type=click.Choice(PLANES), default=None,
                        help="Projection plane for 3-D points (default: best fit; a "
                             "coordinate plane when the points lie on one).")(func)
    func = click.option("--units", type=click.Choice(UNITS), default=None,
                        help="Units of the file's numbers (default: what the file says, "
                             "else mm).")(func)
    from metro.cliparams import InputFile

    return click.argument("points", type=InputFile())(func)


def check_points_file(path) -> None:
    """Refuse a file that is surely not CMM points (a DXF, G-code, an image): exit 3 with
    what it is and which command reads it (:func:`metro.sniff.check_kind`)."""
    from metro.sniff import check_kind

    ctx = click.get_current_context(silent=True)
    check_kind(path, {"csv", "iges"}, command=ctx.command_path if ctx is not None else "metro",
               reads="CMM points (CSV, IGES)")


def warn_skipped(cloud, limit: int = 5) -> None:
    """Print what the reader skipped as warnings on stderr (at most ``limit`` lines)."""
    import logging

    log = logging.getLogger("metro")
    for problem in cloud.skipped[:limit]:
        log.warning("%s: %s: %s", cloud.source, problem.where, problem.message)
    if len(cloud.skipped) > limit:
        log.warning("%s: ... and %d more (see metro info)", cloud.source,
                    len(cloud.skipped) - limit)
