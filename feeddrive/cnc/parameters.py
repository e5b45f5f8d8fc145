"""Parameters of a running program: numbered, named (local and global) and from outside.

LinuxCNC (manual, "Parameters"): numbered parameters ``#1``-``#5602`` read 0 until set,
``#1``-``#30`` are local to a subroutine call; named parameters ``#<name>`` are local to
the call unless the name starts with ``_`` (global); reading an unset named parameter is an
error. ``#<_hal[pin]>`` and ``#<_ini[section]name>`` read the machine's HAL pins and INI
values: here they come from ``--param NAME=VALUE`` or the preset's ``[cnc.params]``.
Fanuc Custom Macro B: ``#1``-``#33`` local per macro level, ``#100``-``#199`` and
``#500``-``#999`` common; ``#0`` is always vacant (reads 0 here).

System parameters kept up to date by the interpreter (LinuxCNC numbering, mm): ``#5161``-
``#5163`` G28 position, ``#5181``-``#5183`` G30 position, ``#5210`` G92 on, ``#5211``-``#5213``
G92 offset, ``#5220`` coordinate system 1-9, ``#5221+20(n-1)``+axis its origin, ``#5400``
tool, ``#5420``-``#5422`` current position (program units).
"""

from __future__ import annotations

from collections.abc import Mapping

from feeddrive.errors import InputError

__all__ = ["Parameters", "UndefinedParameter", "external_name"]

G28_X, G30_X, G92_ON, G92_X, CS_NUMBER, CS_BASE = 5161, 5181, 5210, 5211, 5220, 5221
TOOL, POS_X = 5400, 5420
MAX_NUMBERED = 5602


class UndefinedParameter(InputError, KeyError):
    """Reading a named parameter that is not set: an :class:`InputError` for the program, a
    :class:`KeyError` for ``EXISTS[#<name>]`` (which then reads 0)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


def external_name(name: str) -> str:
    """The key of an outside value: ``"_hal[plasmac.cut-feed-rate]"`` (lower case)."""
    return name.strip().lower().lstrip("#").strip("<>")


class Parameters:
    """The parameter store (see the module docstring).

    ``external`` maps names as written inside ``#<...>`` (e.g. ``_hal[plasmac.cut-feed-rate]``)
    to values; ``computed`` is called for read-only names the interpreter provides
    (``_x``, ``_metric`` ...), returning None for names it does not know.
    """

    def __init__(self, *, external: Mapping[str, float], local_numbered: int, source: str,
                 computed) -> None:  # noqa: ANN001 - callable(name) -> float | None
        self.numbered: dict[int, float] = {}
        self.globals: dict[str, float] = {}
        self.locals: list[dict[str, float]] = [{}]
        self.saved: list[dict[int, float]] = []
        self.external = {external_name(k): float(v) for k, v in external.items()}
        self.local_numbered = local_numbered
        self.source = source
        self.computed = computed
        self.line = 0

    def get(self, key: int | str) -> float:
        """The value of ``#key``; KeyError (for EXISTS) or InputError when undefined."""
        if isinstance(key, int):
            if not 0 <= key <= MAX_NUMBERED:
                raise InputError(f"{self.source} line {self.line}: parameter #{key} is out "
                                 f"of range (0..{MAX_NUMBERED})")
            return self.numbered.get(key, 0.0)
        if key.startswith("_"):
            if key in self.globals:
                return self.globals[key]
            if key in self.external:
                return self.external[key]
            value = self.computed(key)
            if value is not None:
                return value
        elif key in self.locals[-1]:
            return self.locals[-1][key]
        raise KeyError(key)

    def read(self, key: int | str) -> float:
        """:meth:`get` with a clear error for an undefined named parameter."""
        try:
            return self.get(key)
        except KeyError:
            if isinstance(key, str) and key.startswith(("_hal[", "_ini[")):
                raise UndefinedParameter(
                    f"{self.source} line {self.line}: #<{key}> is read from the machine; "
                    f"give its value with --param '{key}=VALUE' or in the preset's "
                    "[cnc.params] table") from None
            raise UndefinedParameter(f"{self.source} line {self.line}: named parameter #<{key}> is "
                             "not defined (set it with #<name>=value first)") from None

    def set(self, key: int | str, value: float) -> None:
        if isinstance(key, int):
            if not 1 <= key <= MAX_NUMBERED:
                raise InputError(f"{self.source} line {self.line}: parameter #{key} cannot "
                                 f"be set (1..{MAX_NUMBERED})")
            self.numbered[key] = value
        elif key.startswith("_"):
            if key.startswith(("_hal[", "_ini[")):
                raise InputError(f"{self.source} line {self.line}: #<{key}> is read-only")
            self.globals[key] = value
        else:
            self.locals[-1][key] = value

    def push(self, args: Mapping[int, float]) -> None:
        """Enter a subroutine or macro level: new locals, ``#1..`` from ``args``."""
        self.saved.append({k: self.numbered.pop(k) for k in range(1, self.local_numbered + 1)
                           if k in self.numbered})
        self.locals.append({})
        for k, v in args.items():
            self.numbered[k] = v

    def pop(self) -> None:
        """Leave a level: the caller's locals come back."""
        for k in range(1, self.local_numbered + 1):
            self.numbered.pop(k, None)
        self.numbered.update(self.saved.pop())
        self.locals.pop()
