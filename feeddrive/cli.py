"""The ``feeddrive`` command: feed-drive simulation (subcommands in feeddrive.commands)."""

from metro.clikit import make_group, run

cli = make_group(
    "feeddrive",
    "Simulate the X/Y feed drives of a CNC laser cutter (DC servo, speed loop, digital "
    "P/D/feed-forward position loop, ball screw, interpolator, G-code) and predict "
    "following and contour errors.",
)


def main() -> None:
    """Console-script entry point."""
    run(cli, "feeddrive")
