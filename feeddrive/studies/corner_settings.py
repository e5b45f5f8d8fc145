"""The corner study's inputs (:mod:`feeddrive.studies.corner`): :class:`CornerSettings`
(feed, gains, corner side, reference mode, leg, acceleration, in-position band) and the
thesis's cases (:data:`THESIS_SETS`, :data:`THESIS_KP`, :data:`THESIS_FEED`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from feeddrive.checks import nonnegative, positive
from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, INERTIAS
from feeddrive.studies.corner_reference import MODES

__all__ = ["CORNERS", "THESIS_SETS", "THESIS_KP", "THESIS_FEED", "IN_POSITION_PROBE_S",
           "CornerSettings"]

CORNERS = ("outer", "inner")
#: the thesis's corner settings (sec. 4.7 / 5.5): label -> (kd, kff)
THESIS_SETS = {"kd0_kff0": (0.0, 0.0), "kd10_kff0": (10.0, 0.0),
               "kd10_kff0.1": (10.0, 0.1), "kd10_kff0.08": (10.0, 0.08)}
THESIS_KP = 20480.0
THESIS_FEED = 15000.0
#: the standstill at the corner of the first pass that finds the in-position waits [s]
IN_POSITION_PROBE_S = 2.0


@dataclass(frozen=True, kw_only=True)
class CornerSettings:
    """Inputs of the corner study.

    Parameters
    ----------
    feed_mm_min : float
        Programmed feed F [mm/min] (thesis: 15000).
    kp, kpy : float, optional
        Panel Kp [bit/mm] of X and Y (``kpy`` default ``kp``; ``kp`` default: preset).
    kd, kff : float, optional
        Panel Kd and Kff of both axes (default: preset).
    corner : {"outer", "inner"}
        Side of the material (:mod:`feeddrive.studies.corner`).
    mode : {"exact-stop", "continuous", "both"}
    leg_mm : float
        Length L of each leg [mm].
    accel_mm_s2 : float, optional
        Path acceleration [mm/s²]; None: the preset's cutting acceleration; ``inf``:
        feed steps.
    ideal : bool
        Linear loop (no quantisation, saturation, current limit, friction).
    inertia : {"total", "motor"}
        Inertia of the mechanics (as in the circle study; default "total": Jt of 3.35;
        "motor": the rotor's J, the thesis's tau = 3.0 ms).
    dwell_s : float, optional
        Standstill simulated after the end (default ``max(0.02, 10 / min Kv)``).
    in_position_um : float, optional
        Exact stop with an in-position check (Fanuc G61): the second block starts when
        both axes are within this band [µm], found per controller set by a first
        simulation with a probe standstill (:data:`IN_POSITION_PROBE_S`) at the corner.
        None (default): the thesis's reading, the second block starts when the first
        block's reference has stopped.
    kd_reading, kff_reading : str
        How the Kd and Kff of the thesis's sets (:data:`THESIS_SETS`, the ``sweep``) are
        read (:mod:`feeddrive.machine.units`: ``eq-3.23``, ``x1000``; ``eq-3.23``,
        ``fraction``); the labels stay the printed values. ``kd``/``kff`` above are
        always eq.-3.23 values (the CLI converts its own options).
    """

    feed_mm_min: float = THESIS_FEED
    kp: float | None = None
    kpy: float | None = None
    kd: float | None = None
    kff: float | None = None
    corner: str = "outer"
    mode: str = "exact-stop"
    leg_mm: float = 20.0
    accel_mm_s2: float | None = None
    ideal: bool = False
    inertia: str = DEFAULT_INERTIA
    dwell_s: float | None = None
    in_position_um: float | None = None
    kd_reading: str = "eq-3.23"
    kff_reading: str = "eq-3.23"

    def __post_init__(self) -> None:
        from feeddrive.machine.units import KD_READINGS, KFF_READINGS

        for name, valid in (("corner", CORNERS), ("mode", MODES), ("inertia", INERTIAS),
                            ("kd_reading", KD_READINGS), ("kff_reading", KFF_READINGS)):
            if getattr(self, name) not in valid:
                raise InputError(f"{name}: expected one of {', '.join(valid)}, got "
                                 f"{getattr(self, name)!r}")
        for name in ("feed_mm_min", "leg_mm"):
            positive(name, getattr(self, name))
        for name in ("kp", "kpy"):
            positive(name, getattr(self, name), optional=True)
        for name in ("kd", "kff"):
            nonnegative(name, getattr(self, name), optional=True)
        a = self.accel_mm_s2
        if a is not None and not (a > 0 and not math.isnan(a)):
            raise InputError(f"accel_mm_s2: must be > 0 (or inf for feed steps), got {a!r}")
        nonnegative("dwell_s", self.dwell_s, optional=True)
        positive("in_position_um", self.in_position_um, optional=True)

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes simulated."""
        return ("exact-stop", "continuous") if self.mode == "both" else (self.mode,)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe (an infinite acceleration as the string "inf")."""
        out = {k: getattr(self, k) for k in (
            "feed_mm_min", "kp", "kpy", "kd", "kff", "corner", "mode", "leg_mm",
            "accel_mm_s2", "ideal", "inertia", "dwell_s", "in_position_um", "kd_reading",
            "kff_reading")}
        if out["accel_mm_s2"] is not None and math.isinf(out["accel_mm_s2"]):
            out["accel_mm_s2"] = "inf"
        return out
