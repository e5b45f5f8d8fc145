"""The ``nesting`` command: utilisation and quotes (subcommands in nesting.commands)."""

from metro.clikit import make_group, run

cli = make_group(
    "nesting",
    "Material utilisation of a carving (nesting) plan from an image or a DXF, "
    "and a price quote from it.",
    aliases={"analyse": "analyze"},  # the British spelling users type (issue 16)
)


def main() -> None:
    """Console-script entry point."""
    run(cli, "nesting")
