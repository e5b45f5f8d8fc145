"""click parameter types shared by the metro and nesting CLIs (import-light: only click).

:class:`InputFile` checks that an input path names a readable file. A missing file, a
folder or an unreadable file is an *input* error (exit 3, one line ``prog: error: ...``,
STYLE.md), not a usage error: click's own ``click.Path(exists=True)`` would exit 2 with a
three-line usage message.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import click


class InputFile(click.ParamType):
    """A path to an existing, readable file, converted to :class:`pathlib.Path`.

    Parameters
    ----------
    error : type[Exception], optional
        Exception raised for a bad path; it should carry ``exit_code = 3`` (the package's
        ``InputError``). Default :class:`metro.errors.InputError`.

    Examples
    --------
    >>> t = InputFile()
    >>> t.convert("/nonexistent/part.csv", None, None)
    Traceback (most recent call last):
    ...
    metro.errors.InputError: /nonexistent/part.csv: no such file
    """

    name = "file"

    def __init__(self, error: type[Exception] | None = None) -> None:
        if error is None:
            from metro.errors import InputError

            error = InputError
        self.error = error

    def convert(self, value: Any, param: Any, ctx: Any) -> Path:
        path = Path(value)
        if path.is_dir():
            raise self.error(f"{value}: is a folder; expected a file")
        if not path.exists():
            raise self.error(f"{value}: no such file")
        if not os.access(path, os.R_OK):
            raise self.error(f"{value}: permission denied (cannot read the file)")
        return path


def check_output_target(path: Path | None, overwrite: bool, *, option: str = "--out") -> None:
    """Refuse, before any work is done, an output that exists (without ``--overwrite``) or
    whose folder does not exist (usage errors, exit 2, as :func:`metro.atomic.report_folder`
    and :func:`metro.atomic.check_new_output` would raise after the work)."""
    from metro.atomic import check_new_output

    if path is None:
        return
    check_new_output(path, overwrite)
    parent = Path(path).resolve().parent
    if not parent.is_dir():
        why = f"{parent} is not a folder" if parent.exists() else \
            f"folder {parent} does not exist"
        raise click.UsageError(f"cannot write {option} {path}: {why}")
