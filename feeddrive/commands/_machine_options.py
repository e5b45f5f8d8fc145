"""Options shared by the commands that read a machine preset (``--preset``, ``--axis``,
``--set``, ``--kp``/``--kd``/``--kff``) and the helper that loads the machine from them.

Module-level imports are click only, so ``--help`` stays fast.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import click

DEFAULT_PRESET = "mazak-stx48"


def preset_options(func: Callable) -> Callable:
    """``--preset NAME|FILE`` and ``--set KEY=VALUE`` (repeatable)."""
    func = click.option(
        "--set", "overrides", multiple=True, metavar="KEY=VALUE",
        help="Override a preset value, e.g. x.controller.kp=3000, cnc.ts_s=0.002 "
             "(repeatable).")(func)
    return click.option(
        "--preset", default=DEFAULT_PRESET, show_default=True, metavar="NAME|FILE",
        help="Bundled machine preset (see 'feeddrive machine list') or a TOML file.")(func)


def axis_option(func: Callable) -> Callable:
    """``--axis NAME`` (checked against the preset's axes)."""
    return click.option("--axis", default="x", show_default=True,
                        help="Axis of the preset.")(func)


def controller_options(func: Callable) -> Callable:
    """``--kp``, ``--kd``, ``--kff`` in the thesis's panel units (eq. 3.23)."""
    func = click.option("--kff", type=float, default=None,
                        help="Feed-forward constant Kff [bit/V] (3.23); default: preset.")(func)
    func = click.option("--kd", type=float, default=None,
                        help="Derivative constant Kd: Kd*Kc volts per 1 mm of error change "
                             "in 10 ms (3.23); default: preset.")(func)
    return click.option("--kp", type=float, default=None,
                        help="Proportional constant Kp [bit/mm] (3.22); default: preset.")(func)


def load(preset: str, overrides: tuple[str, ...]) -> Any:
    """Load the machine (raises feeddrive InputError, exit 3, on any problem)."""
    from feeddrive.params import load_machine

    return load_machine(preset, overrides=overrides)
