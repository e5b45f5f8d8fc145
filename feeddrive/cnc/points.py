"""Points of the path geometry: checked (x, y) tuples in mm and their rotation.

Shared by :mod:`feeddrive.cnc.path` (lines) and :mod:`feeddrive.cnc.arc` (arcs): a point is a
tuple ``(x, y)`` of finite floats, so that the elements stay hashable and immutable.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from feeddrive.errors import InputError


def _point(value: object, name: str) -> tuple[float, float]:
    if type(value) is tuple and len(value) == 2:  # the common case, without numpy: fast
        x, y = value
        if type(x) is float and type(y) is float and math.isfinite(x) and math.isfinite(y):
            return value  # type: ignore[return-value]
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name}: expected 2 numbers (x, y) in mm, got {value!r}") from exc
    if arr.shape != (2,):
        raise InputError(f"{name}: expected 2 numbers (x, y) in mm, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: coordinates must be finite, got {arr.tolist()}")
    return (float(arr[0]), float(arr[1]))


def slot_setters(cls: type, names: tuple[str, ...]) -> tuple:
    """The setters of the slots ``names`` of the frozen slotted dataclass ``cls``: to build
    a record without its ``__init__`` and checks, for the G-code reader's hot path, whose
    values are checked before (millions of records: the checks and the frozen ``__init__``
    would double the reading time). Every field must be set."""
    return tuple(cls.__dict__[name].__set__ for name in names)


def _rotate(p: tuple[float, float], angle_rad: float, origin: ArrayLike) -> tuple[float, float]:
    ox, oy = _point(origin, "origin_mm")
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    dx, dy = p[0] - ox, p[1] - oy
    return (ox + c * dx - s * dy, oy + s * dx + c * dy)
