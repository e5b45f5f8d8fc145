"""``feeddrive study``: the thesis's simulation studies, one subcommand each.

The subcommands live in ``feeddrive/commands/_study_<name>.py`` (not discovered on
their own); each adds one ``command.add_command`` line here.
"""

from __future__ import annotations

import click

from feeddrive.commands._study_circle import command as circle
from feeddrive.commands._study_corner import command as corner
from feeddrive.commands._study_positioning import positioning


@click.group(name="study", help=(
    "Simulation studies of the thesis's chapter 4: each simulates the case, plots it and "
    "sets our numbers beside the ones the thesis reports."))
def command() -> None:
    """The ``study`` group."""


command.add_command(positioning)
command.add_command(circle)
command.add_command(corner)
