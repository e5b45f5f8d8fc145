"""Python warnings in the CLIs: one line of ours on stderr, never a library's file path.

Outside the CLI, a warning that numpy, scipy or python-control emits prints as
``/…/site-packages/numpy/…py:123: RuntimeWarning: overflow encountered in multiply`` and
the source line below it: two lines, a path into the installation, and no hint of what it
means for the result. Inside a command (:func:`routed`, used by
:meth:`metro.clikit.ToolkitGroup.invoke`) every warning goes to the logger instead, as

``metro: WARNING: numerical problem (overflow encountered in multiply): a value left the
range of floating point numbers; the result may be wrong: check the input's magnitudes and
units``

and ``--debug`` adds where it came from. The same line is shown once per command. The
filters are those in force (a warning shown once stays shown once); only how it is shown
changes, and only for the command's duration.

Example
-------
>>> describe(RuntimeWarning("divide by zero encountered in log"), RuntimeWarning)[:49]
'numerical problem (divide by zero encountered in '
"""

from __future__ import annotations

import contextlib
import logging
import warnings
from collections.abc import Callable, Iterator
from typing import Any

_NUMERIC = {
    "overflow": "a value left the range of floating point numbers; the result may be wrong: "
                "check the input's magnitudes and units",
    "invalid value": "a result is not a number (0/0, inf - inf); the result may be wrong: "
                     "check the input for degenerate or extreme values",
    "divide by zero": "a division by zero; the result may be wrong: check the input for "
                      "degenerate or extreme values",
    "underflow": "a value fell below the smallest floating point number; the result may "
                 "be inaccurate",
}
_LOG = logging.getLogger("laserkit.warnings")


def describe(message: Warning | str, category: type[Warning]) -> str:
    """One line that says what a warning means for the result."""
    text = " ".join(str(message).split())
    for key, meaning in _NUMERIC.items():
        if key in text:
            return f"numerical problem ({text}): {meaning}"
    name = category.__name__
    return f"{text} ({name})" if name not in text else text


@contextlib.contextmanager
def routed(*, debug: Callable[[], bool] = lambda: False) -> Iterator[None]:
    """Within the block, show every Python warning as one logged line (see the module);
    ``debug()`` (asked when a warning comes) adds its category, file and line."""

    shown: set[str] = set()

    def show(message: Any, category: type[Warning], filename: str, lineno: int,
             file: Any = None, line: str | None = None) -> None:
        text = describe(message, category)
        if debug():
            _LOG.warning("%s [%s at %s:%s]", text, category.__name__, filename, lineno)
        elif text not in shown:  # the same words from several places: once
            shown.add(text)
            _LOG.warning("%s", text)

    with warnings.catch_warnings():
        warnings.showwarning = show
        yield
