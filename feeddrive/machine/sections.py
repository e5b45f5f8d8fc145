"""The tables of a machine preset as validated dataclasses (:mod:`feeddrive.machine.params`).

:class:`Motor`, :class:`SpeedLoop`, :class:`Transmission`, :class:`Encoder`, :class:`Dac`,
:class:`AxisLoad`, :class:`Cnc` and :class:`Controller` hold one TOML table each; every field
carries its check, unit and meaning as metadata and is validated on construction.
:class:`Axis` groups the tables of one axis. The whole preset
(:class:`~feeddrive.machine.params.Machine`) and its loading are in
:mod:`feeddrive.machine.params`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

from feeddrive.errors import InputError

__all__ = [
    "Motor", "SpeedLoop", "Transmission", "Encoder", "Dac", "AxisLoad", "Cnc", "Controller",
    "Axis",
]

# checks: "positive" (> 0), "nonnegative" (>= 0), "fraction" (0 < x <= 1), "any" (finite),
# "bits" (integer 2..32), "quadrature" (1, 2 or 4), "count" (integer >= 1)
_CHECK_TEXT = {
    "positive": "a positive number",
    "nonnegative": "a number >= 0",
    "fraction": "a number in (0, 1]",
    "any": "a finite number",
    "bits": "an integer from 2 to 32",
    "quadrature": "1, 2 or 4",
    "count": "an integer >= 1",
}


def _f(check: str, unit: str, doc: str, **kw: Any) -> Any:
    """A dataclass field with its validation rule, unit and meaning as metadata."""
    return field(metadata={"check": check, "unit": unit, "doc": doc}, **kw)


def _validate_value(value: Any, check: str) -> bool:
    if check in {"bits", "quadrature", "count"}:
        if isinstance(value, bool) or not isinstance(value, int):
            return False
        if check == "bits":
            return 2 <= value <= 32
        if check == "quadrature":
            return value in (1, 2, 4)
        return value >= 1
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    if not math.isfinite(value):
        return False
    return {
        "positive": value > 0,
        "nonnegative": value >= 0,
        "fraction": 0 < value <= 1,
        "any": True,
    }[check]


class _Checked:
    """Mixin: validate every field against its metadata rule in ``__post_init__``."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            check = f.metadata.get("check")
            if check is None:
                continue
            value = getattr(self, f.name)
            if value is None and f.default is None:
                continue
            if not _validate_value(value, check):
                raise InputError(
                    f"{type(self).__name__}.{f.name}: expected {_CHECK_TEXT[check]} "
                    f"({f.metadata['unit']}), got {value!r}"
                )
            if check in {"positive", "nonnegative", "fraction", "any"}:
                object.__setattr__(self, f.name, float(value))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict of the fields (the same keys as the TOML table)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}  # type: ignore


@dataclass(frozen=True, kw_only=True)
class Motor(_Checked):
    """DC (or DC-equivalent AC) servo motor data (thesis 3.1-3.8, 4.1)."""

    rated_torque_nm: float = _f("positive", "N m", "rated (continuous) torque M")
    max_torque_nm: float = _f("positive", "N m", "peak torque Mmax")
    rated_current_a: float = _f("positive", "A", "rated current I (rms)")
    max_current_a: float = _f("positive", "A", "maximum admissible current Imax")
    max_speed_rpm: float = _f("positive", "rpm", "maximum speed nmax")
    b_nms_per_rad: float = _f("nonnegative", "N m s/rad", "viscous friction B")
    j_kgm2: float = _f("positive", "kg m^2", "rotor inertia J")
    r_ohm: float = _f("positive", "ohm", "armature resistance R")
    l_h: float = _f("nonnegative", "H", "armature inductance L (0: neglected, 3.8)", default=0.0)
    kt_nm_per_a: float = _f("positive", "N m/A", "torque constant Kt")
    kemf_v_s_per_rad: float = _f("positive", "V s/rad", "back-emf constant (the thesis's Kv)")


@dataclass(frozen=True, kw_only=True)
class SpeedLoop(_Checked):
    """Analog speed loop: power amplifier Ka and tachogenerator Kth (3.11-3.16)."""

    kth_v_s_per_rad: float = _f("positive", "V s/rad", "tachogenerator constant Kth")
    ka: float | None = _f("positive", "1", "amplifier gain Ka (None: Ub/Umax as 4.1-4.3)",
                          default=None)


@dataclass(frozen=True, kw_only=True)
class Transmission(_Checked):
    """Reducer (optional) and ball screw (3.18, 3.27-3.36)."""

    ratio: float = _f("positive", "1", "reducer ratio i = w_motor/w_screw (3.28), 1: direct")
    pitch_mm: float = _f("positive", "mm", "ball-screw pitch p")
    screw_diameter_mm: float = _f("positive", "mm", "ball-screw outer diameter d")
    screw_length_mm: float = _f("positive", "mm", "ball-screw length incl. bearings L")
    density_kg_m3: float = _f("positive", "kg/m^3", "screw density rho", default=7800.0)
    screw_efficiency: float = _f("fraction", "1", "ball-screw efficiency eta_sb")
    gear_efficiency: float = _f("fraction", "1", "gear efficiency eta_ang (1: no gears)",
                                default=1.0)
    coupling_j_kgm2: float = _f("nonnegative", "kg m^2", "coupling inertia (motor side)",
                                default=0.0)
    pinion_j_kgm2: float = _f("nonnegative", "kg m^2", "pinion inertia Jz1", default=0.0)
    wheel_j_kgm2: float = _f("nonnegative", "kg m^2", "wheel inertia Jz2", default=0.0)


@dataclass(frozen=True, kw_only=True)
class Encoder(_Checked):
    """Incremental rotary encoder on the motor shaft (3.17)."""

    pulses_per_rev: int = _f("count", "1/rev", "pulses per motor revolution N_imp")
    quadrature: int = _f("quadrature", "1", "edge multiplication (1, 2, 4)", default=1)


@dataclass(frozen=True, kw_only=True)
class Dac(_Checked):
    """Digital-to-analog converter of the speed command (3.19)."""

    umax_v: float = _f("positive", "V", "full-scale output Umax")
    bits: int = _f("bits", "1", "resolution n (signed: Kc = Umax / 2^(n-1))")


@dataclass(frozen=True, kw_only=True)
class AxisLoad(_Checked):
    """Moving mass, guides and the two duty points of an axis (3.24-3.33, 4.3)."""

    mass_kg: float = _f("positive", "kg", "moving mass m_s")
    friction_coefficient: float = _f("nonnegative", "1", "guide friction mu")
    preload_nm: float = _f("nonnegative", "N m", "nut preload moment Mpr")
    rapid_feed_mm_min: float = _f("positive", "mm/min", "rapid traverse speed v_R")
    rapid_accel_m_s2: float = _f("positive", "m/s^2", "rapid acceleration a_AR")
    rapid_force_n: float = _f("nonnegative", "N", "technological force in rapid F_rt",
                              default=0.0)
    cutting_feed_mm_min: float = _f("positive", "mm/min", "maximum cutting feed v_T")
    cutting_accel_m_s2: float = _f("positive", "m/s^2", "cutting acceleration a_AT")
    cutting_force_n: float = _f("nonnegative", "N", "technological force in cutting F_rt",
                                default=0.0)
    travel_mm: float = _f("positive", "mm", "stroke of the axis, from 0 (table 5.1)")


@dataclass(frozen=True, kw_only=True)
class Cnc(_Checked):
    """The CNC's position loop: sampling period and the feed that maps to Umax (3.21)."""

    ts_s: float = _f("positive", "s", "position-loop period Ts")
    fmax_mm_min: float = _f("positive", "mm/min", "rapid feed Fmax (Umax <-> Fmax, 3.21)")


@dataclass(frozen=True, kw_only=True)
class Controller(_Checked):
    """Position-controller settings in the thesis's panel units (eq. 3.23).

    ``kp`` is in bit per **mm** of following error (see :mod:`feeddrive.machine.units`);
    ``kd`` and ``kff`` as defined by 3.23. Convert with :mod:`feeddrive.machine.units`.
    """

    kp: float = _f("positive", "bit/mm", "proportional constant Kp")
    kd: float = _f("nonnegative", "Kd*Kc V per 1 mm/10 ms", "derivative constant Kd (3.23)",
                  default=0.0)
    kff: float = _f("nonnegative", "bit/V", "feed-forward constant Kff (3.23)", default=0.0)



@dataclass(frozen=True, kw_only=True)
class Axis:
    """One feed axis: motor, speed loop, transmission, encoder, load and controller."""

    name: str
    motor: Motor
    speed_loop: SpeedLoop
    transmission: Transmission
    encoder: Encoder
    load: AxisLoad
    controller: Controller

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict, one sub-dict per section."""
        return {"name": self.name, **{s: getattr(self, s).to_dict() for s in _AXIS_SECTIONS}}


_AXIS_SECTIONS: dict[str, type] = {
    "motor": Motor, "speed_loop": SpeedLoop, "transmission": Transmission,
    "encoder": Encoder, "load": AxisLoad, "controller": Controller,
}
_MACHINE_SECTIONS: dict[str, type] = {"cnc": Cnc, "dac": Dac}
