"""Python warnings inside a command: one line of ours, no file path (issue #18)."""

from __future__ import annotations

import subprocess
import sys
import warnings

import click
import numpy as np
import pytest
from click.testing import CliRunner

from metro import clikit


def _group():
    group = clikit.make_group("metro", "Toy group for the warning tests.")

    @group.command("overflow")
    def _overflow():
        big = np.array([1e308])
        click.echo(f"{(big * 10)[0]}")
        click.echo(f"{(big * 100)[0]}")  # the same words again: shown once

    @group.command("library")
    def _library():
        warnings.warn("Badly conditioned filter coefficients", UserWarning, stacklevel=1)

    return group


@pytest.mark.filterwarnings("default")  # as a user's Python runs: warnings are shown
def test_numpy_overflow_is_one_line_of_ours():
    # bug: a RuntimeWarning printed "/.../site-packages/...py:12: RuntimeWarning: overflow
    # encountered in multiply" and the source line below it
    result = CliRunner().invoke(_group(), ["overflow"], obj=clikit.CliState("metro"))
    assert result.exit_code == 0
    assert result.stdout == "inf\ninf\n"
    assert result.stderr == (
        "metro: WARNING: numerical problem (overflow encountered in multiply): a value left "
        "the range of floating point numbers; the result may be wrong: check the input's "
        "magnitudes and units\n")


@pytest.mark.filterwarnings("default")
def test_debug_adds_where_the_warning_came_from():
    result = CliRunner().invoke(_group(), ["--debug", "library"], obj=clikit.CliState("metro"))
    assert result.exit_code == 0
    line, = result.stderr.splitlines()
    assert line.startswith("metro: WARNING: Badly conditioned filter coefficients "
                           "(UserWarning) [UserWarning at ")
    assert "test_cli_warnings.py:" in line


@pytest.mark.filterwarnings("default")
def test_quiet_hides_the_warning_and_the_handler_is_restored():
    before = warnings.showwarning
    result = CliRunner().invoke(_group(), ["-q", "overflow"], obj=clikit.CliState("metro"))
    assert result.exit_code == 0 and result.stderr == ""
    assert warnings.showwarning is before


def test_a_real_command_in_a_fresh_python():
    # the console script as a user runs it, with Python's default filters: scipy's
    # BadCoefficients warning (an extreme gain) must not show scipy's path
    code = ("import sys; from feeddrive.cli import cli; from metro.clikit import CliState;"
            "cli.main(args=sys.argv[1:], prog_name='feeddrive', obj=CliState('feeddrive'))")
    res = subprocess.run([sys.executable, "-c", code, "analyze", "--kp", "1e-9"],
                         capture_output=True, text=True, timeout=120,
                         env={"PATH": "", "MPLBACKEND": "Agg", "PYTHONWARNINGS": "default"})
    lines = res.stderr.splitlines()
    assert lines and all(line.startswith("feeddrive: ") for line in lines), res.stderr
    assert "site-packages" not in res.stderr and ".py:" not in res.stderr
