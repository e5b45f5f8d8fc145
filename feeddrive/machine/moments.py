"""Resistance moments and inertia of a feed axis (thesis 3.24-3.44, 4.9-4.23).

All quantities are reduced to the motor shaft, in SI units.

- static moment (3.31): ``Mst = [Frt + m (a + mu g)] p / (2 pi i eta_ang eta_sb) + Mpr``
- inertia (3.35 plus the coupling of 4.13):
  ``Jt = Jm + Jc + Jz1 + Jz2 / i^2 + Jsb / i^2 + m (p / (2 pi i))^2``
- screw as a cylinder (3.36 as written): ``Jsb = rho L pi d^4 / 16``. (The exact solid
  cylinder is ``rho L pi d^4 / 32``; the thesis's 1/16 comes from ``m r^2`` with ``r = d/2``
  instead of ``m r^2 / 2``. We keep 1/16 so that 4.14-4.15 come out as printed.)
- motor acceleration (3.42): ``eps = 2 pi a i / p``; dynamic moment (3.33): ``Md = Jt eps``;
  total ``Mtot = Mst + Md`` (3.43).
- acceleration check (4.9-4.10, 4.16-4.18): ``eps_m = M / Jm`` for the bare motor,
  ``eps_max = M / Jt`` with the load; the drive can follow the rapid acceleration if the
  linear acceleration of ``eps_max`` is at least ``a_rapid``.

g = 9.81 m/s^2 as in the thesis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from feeddrive.machine import units
from feeddrive.machine.sections import Axis, Transmission

G_M_S2 = 9.81  # the thesis's g (4.11)

__all__ = [
    "G_M_S2", "Inertia", "DutyMoments", "AccelCheck", "AxisMoments", "screw_inertia_kgm2",
    "inertia", "force_to_moment_nm", "static_moment_nm", "coulomb_moment_nm",
    "motor_accel_rad_s2", "linear_accel_m_s2", "axis_moments",
]


def _eta(tr: Transmission) -> float:
    return tr.gear_efficiency * tr.screw_efficiency


def _lead_m_per_rad(tr: Transmission) -> float:
    """Table travel per motor radian p / (2 pi i) [m/rad] (3.29)."""
    return tr.pitch_mm / units.MM_PER_M / (2.0 * math.pi * tr.ratio)


@dataclass(frozen=True, kw_only=True)
class Inertia:
    """Moments of inertia reduced to the motor shaft [kg m^2] (``inertia`` in JSON)."""

    motor_kgm2: float
    coupling_kgm2: float
    gears_kgm2: float
    screw_kgm2: float
    screw_reflected_kgm2: float
    load_reflected_kgm2: float
    total_kgm2: float

    def to_dict(self) -> dict[str, float]:
        """JSON-safe dict."""
        return dict(self.__dict__)


@dataclass(frozen=True, kw_only=True)
class DutyMoments:
    """Moments of one duty point (rapid or cutting) [N m]; accelerations at the motor."""

    duty: str
    accel_m_s2: float
    accel_rad_s2: float
    static_nm: float
    dynamic_nm: float
    total_nm: float
    within_rated: bool
    within_peak: bool

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``moments.rapid`` / ``moments.cutting`` in JSON)."""
        return dict(self.__dict__)


@dataclass(frozen=True, kw_only=True)
class AccelCheck:
    """The acceleration check of 4.9-4.10 and 4.16-4.18."""

    motor_only_accel_rad_s2: float
    motor_only_accel_m_s2: float
    max_accel_rad_s2: float
    max_accel_m_s2: float
    required_accel_m_s2: float
    ok: bool

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return dict(self.__dict__)


@dataclass(frozen=True, kw_only=True)
class AxisMoments:
    """Inertia, rapid and cutting moments and the acceleration check of one axis."""

    axis: str
    inertia: Inertia
    rapid: DutyMoments
    cutting: DutyMoments
    accel_check: AccelCheck

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"axis": self.axis, "inertia": self.inertia.to_dict(),
                "rapid": self.rapid.to_dict(), "cutting": self.cutting.to_dict(),
                "accel_check": self.accel_check.to_dict()}


def screw_inertia_kgm2(tr: Transmission) -> float:
    """Ball-screw inertia rho L pi d^4 / 16 (3.36 as written, 4.14) [kg m^2]."""
    d = tr.screw_diameter_mm / units.MM_PER_M
    length = tr.screw_length_mm / units.MM_PER_M
    return tr.density_kg_m3 * length * math.pi * d**4 / 16.0


def inertia(axis: Axis) -> Inertia:
    """Total inertia at the motor shaft (3.35, 4.13-4.15)."""
    tr = axis.transmission
    jsb = screw_inertia_kgm2(tr)
    i2 = tr.ratio**2
    parts = {
        "motor_kgm2": axis.motor.j_kgm2,
        "coupling_kgm2": tr.coupling_j_kgm2,
        "gears_kgm2": tr.pinion_j_kgm2 + tr.wheel_j_kgm2 / i2,
        "screw_reflected_kgm2": jsb / i2,
        "load_reflected_kgm2": axis.load.mass_kg * _lead_m_per_rad(tr) ** 2,
    }
    return Inertia(screw_kgm2=jsb, total_kgm2=math.fsum(parts.values()), **parts)


def force_to_moment_nm(axis: Axis, force_n: float) -> float:
    """Motor moment that drives an axial force through the transmission, F p/(2 pi i eta)."""
    return float(force_n) * _lead_m_per_rad(axis.transmission) / _eta(axis.transmission)


def static_moment_nm(axis: Axis, *, accel_m_s2: float, force_n: float = 0.0) -> float:
    """Static moment Mst = [Frt + m (a + mu g)] p / (2 pi i eta) + Mpr (3.31, 4.11)."""
    ld = axis.load
    force = force_n + ld.mass_kg * (accel_m_s2 + ld.friction_coefficient * G_M_S2)
    return force_to_moment_nm(axis, force) + ld.preload_nm


def coulomb_moment_nm(axis: Axis) -> float:
    """Velocity-independent friction at the motor: mu m g p/(2 pi i eta) + Mpr [N m].

    The part of 3.31 that a simulator applies as ``sign(w)`` times this value.
    """
    ld = axis.load
    return force_to_moment_nm(axis, ld.friction_coefficient * ld.mass_kg * G_M_S2) + (
        ld.preload_nm)


def motor_accel_rad_s2(tr: Transmission, accel_m_s2: float) -> float:
    """Motor angular acceleration eps = 2 pi a i / p (3.42, 4.18-4.19) [rad/s^2]."""
    return float(accel_m_s2) / _lead_m_per_rad(tr)


def linear_accel_m_s2(tr: Transmission, accel_rad_s2: float) -> float:
    """Table acceleration of a motor acceleration, a = eps p / (2 pi i) (4.10, 4.17)."""
    return float(accel_rad_s2) * _lead_m_per_rad(tr)


def _duty(axis: Axis, duty: str, accel: float, force: float, jt: float) -> DutyMoments:
    eps = motor_accel_rad_s2(axis.transmission, accel)
    mst = static_moment_nm(axis, accel_m_s2=accel, force_n=force)
    md = jt * eps
    return DutyMoments(duty=duty, accel_m_s2=accel, accel_rad_s2=eps, static_nm=mst,
                       dynamic_nm=md, total_nm=mst + md,
                       within_rated=mst <= axis.motor.rated_torque_nm,
                       within_peak=mst + md <= axis.motor.max_torque_nm)


def axis_moments(axis: Axis) -> AxisMoments:
    """Inertia, rapid and cutting moments and the acceleration check of ``axis``.

    Examples
    --------
    >>> from feeddrive.machine.params import load_machine
    >>> mo = axis_moments(load_machine("mazak-stx48").axis("x"))
    >>> round(mo.rapid.static_nm, 4), round(mo.cutting.total_nm, 4)
    (1.6304, 1.5801)
    """
    tr = axis.transmission
    inert = inertia(axis)
    jt = inert.total_kgm2
    eps_m = axis.motor.rated_torque_nm / axis.motor.j_kgm2
    eps_max = axis.motor.rated_torque_nm / jt
    a_max = linear_accel_m_s2(tr, eps_max)
    check = AccelCheck(
        motor_only_accel_rad_s2=eps_m, motor_only_accel_m_s2=linear_accel_m_s2(tr, eps_m),
        max_accel_rad_s2=eps_max, max_accel_m_s2=a_max,
        required_accel_m_s2=axis.load.rapid_accel_m_s2,
        ok=a_max >= axis.load.rapid_accel_m_s2,
    )
    ld = axis.load
    return AxisMoments(
        axis=axis.name, inertia=inert,
        rapid=_duty(axis, "rapid", ld.rapid_accel_m_s2, ld.rapid_force_n, jt),
        cutting=_duty(axis, "cutting", ld.cutting_accel_m_s2, ld.cutting_force_n, jt),
        accel_check=check,
    )
