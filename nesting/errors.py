"""Exceptions of the nesting package.

Every exception here also subclasses the builtin that fits, so callers that do not know
the toolkit can still catch ``ValueError`` or ``RuntimeError``. ``exit_code`` is
the CLI's exit code for it (see :mod:`metro.clikit`).
"""


class NestingError(Exception):
    """Base class of the nesting package's errors."""

    exit_code = 70


class InputError(NestingError, ValueError):
    """Bad input: a file, line, field or option value that cannot be used (exit 3)."""

    exit_code = 3


class UnitsError(InputError):
    """Units missing, unknown or inconsistent (exit 3)."""


class ComputationError(NestingError, RuntimeError):
    """A computation failed: a fit did not converge, a simulation diverged (exit 4)."""

    exit_code = 4
