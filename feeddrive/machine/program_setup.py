"""What the CNC brings to a part program, from the preset's [cnc] table (:mod:`.params`).

``[cnc.params]``: values programs read from the machine (``#<_hal[...]>``, ``#<_ini[...]>``);
``[cnc.kerf]``: kerf width [mm] by tool/D number for G41/G42; ``[cnc] home_mm``: the stored
G28/G30 position; ``[cnc.lookahead]``: the corner rule and look-ahead window of the feed
planning (:class:`CornerModel`; the rules: :mod:`feeddrive.cnc.corners`). Taken out of the
[cnc] table before the rest of it is validated.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from feeddrive.errors import InputError

__all__ = ["CORNER_MODELS", "CornerModel", "program_setup_from"]

CORNER_MODELS = ("keep", "linuxcnc", "junction-deviation", "angle")


@dataclasses.dataclass(frozen=True, kw_only=True)
class CornerModel:
    """A controller family's corner rule (:mod:`feeddrive.cnc.corners` has the rules).

    Attributes
    ----------
    model : {"keep", "linuxcnc", "junction-deviation", "angle"}
    junction_deviation_mm : float
        grbl's ``$11`` [mm].
    max_speed_step_mm_min : float
        Fanuc-type allowed speed change of an axis at a corner [mm/min].
    window_blocks : int
        Look-ahead window in blocks; 0: the whole program.
    """

    model: str = "keep"
    junction_deviation_mm: float = 0.01
    max_speed_step_mm_min: float = 600.0
    window_blocks: int = 0

    def __post_init__(self) -> None:
        if self.model not in CORNER_MODELS:
            raise InputError(f"lookahead model: expected one of {', '.join(CORNER_MODELS)}, "
                             f"got {self.model!r}")
        for name in ("junction_deviation_mm", "max_speed_step_mm_min"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not (
                    math.isfinite(v) and v > 0):
                raise InputError(f"lookahead {name}: expected a positive number, got {v!r}")
        w = self.window_blocks
        if isinstance(w, bool) or not isinstance(w, int) or w < 0:
            raise InputError(f"lookahead window_blocks: expected an integer >= 0, got {w!r}")

    def to_dict(self) -> dict:
        """JSON-safe form."""
        return dataclasses.asdict(self)


def program_setup_from(cnc_doc: dict[str, Any], source: str) -> dict[str, Any]:
    """``[cnc.params]``, ``[cnc.kerf]`` and ``home_mm``, taken out of the [cnc] table."""
    out: dict[str, Any] = {}

    def number(value: Any, where: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or value != value:
            raise InputError(f"{source}: [{where}] expected a number, got {value!r}")
        return float(value)

    params = cnc_doc.pop("params", {})
    if not isinstance(params, dict):
        raise InputError(f"{source}: [cnc.params] must be a table of NAME = value")
    out["gcode_params"] = {str(k).lower(): number(v, f"cnc.params] {k}")
                           for k, v in params.items()}
    kerf = cnc_doc.pop("kerf", {})
    if not isinstance(kerf, dict):
        raise InputError(f"{source}: [cnc.kerf] must be a table of tool number = kerf [mm]")
    table = {}
    for k, v in kerf.items():
        key = str(k).upper().lstrip("TD")
        if not key.isdigit():
            raise InputError(f"{source}: [cnc.kerf] key {k!r}: expected a tool number "
                             "(1, \"T1\" or \"D1\")")
        width = number(v, f"cnc.kerf] {k}")
        if width < 0:
            raise InputError(f"{source}: [cnc.kerf] {k}: kerf width must be >= 0 mm")
        table[int(key)] = width
    out["kerf_table_mm"] = table
    lookahead = cnc_doc.pop("lookahead", None)
    if lookahead is not None:
        if not isinstance(lookahead, dict):
            raise InputError(f"{source}: [cnc.lookahead] must be a table (model = ...)")
        fields = {f.name for f in dataclasses.fields(CornerModel)}
        unknown = sorted(set(lookahead) - fields)
        if unknown:
            raise InputError(f"{source}: [cnc.lookahead] unknown key {unknown[0]!r} (valid: "
                             f"{', '.join(sorted(fields))})")
        try:
            out["lookahead"] = CornerModel(**lookahead)
        except InputError as exc:
            raise InputError(f"{source}: [cnc.lookahead] {exc}") from None
    if "home_mm" in cnc_doc:
        home = cnc_doc.pop("home_mm")
        if not (isinstance(home, list) and len(home) == 2):
            raise InputError(f"{source}: [cnc] home_mm: expected [x, y] in mm, got {home!r}")
        out["home_mm"] = (number(home[0], "cnc] home_mm"), number(home[1], "cnc] home_mm"))
    return out


