"""The ``metro`` command: metrology of laser-cut parts (subcommands in metro.commands)."""

from metro.clikit import make_group, run

cli = make_group(
    "metro",
    "Metrology of laser-cut parts: read CMM point clouds (CSV, IGES), fit ISO 12181-2 "
    "reference circles and 90 degree corners, diagnose the machine, write reports.",
)


def main() -> None:
    """Console-script entry point."""
    run(cli, "metro")
