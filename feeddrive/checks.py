"""Validation of numeric and choice arguments, with the package's one-line messages.

One place for the checks that settings dataclasses and functions make of their inputs, so
every "must be a finite number > 0" reads the same. Each check returns the value as a
float (or the choice unchanged) and raises :class:`feeddrive.errors.InputError` naming the
field.

Examples
--------
>>> positive("radius_mm", 30)
30.0
>>> positive("kpy", None, optional=True) is None
True
>>> nonnegative("t1_s", -1)
Traceback (most recent call last):
...
feeddrive.errors.InputError: t1_s: must be a finite number >= 0, got -1
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from numbers import Real
from typing import Any

from feeddrive.errors import InputError


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, Real):
        raise InputError(f"{name}: expected a number, got {value!r}")
    return float(value)


def positive(name: str, value: Any, *, optional: bool = False) -> float | None:
    """``value`` as a float, finite and > 0 (``None`` passes when ``optional``)."""
    if value is None and optional:
        return None
    v = _number(name, value)
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{name}: must be a finite number > 0, got {value!r}")
    return v


def nonnegative(name: str, value: Any, *, optional: bool = False) -> float | None:
    """``value`` as a float, finite and >= 0 (``None`` passes when ``optional``)."""
    if value is None and optional:
        return None
    v = _number(name, value)
    if not (math.isfinite(v) and v >= 0):
        raise InputError(f"{name}: must be a finite number >= 0, got {value!r}")
    return v


def choice(name: str, value: Any, valid: Iterable[str]) -> str:
    """``value`` if it is one of ``valid``; else the message lists the valid values."""
    valid = tuple(valid)
    if value not in valid:
        raise InputError(f"{name}: expected one of {', '.join(valid)}, got {value!r}")
    return value
