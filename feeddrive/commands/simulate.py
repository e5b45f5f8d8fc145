"""``feeddrive simulate``: simulate the feed drives over an input (``simulate program``).

Subcommands live in ``feeddrive/commands/_simulate_<name>.py`` (not discovered on their
own); each adds one ``command.add_command`` line here.
"""

from __future__ import annotations

import click

from feeddrive.commands._simulate_program import command as program


@click.group(name="simulate", help=(
    "Simulate the X and Y feed drives over a whole input and predict the part's contour "
    "error."))
def command() -> None:
    """The ``simulate`` group."""


command.add_command(program)
