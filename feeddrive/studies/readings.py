"""The panel Kd and Kff of a machine under a reading of their units (issue 15 item 4).

:func:`panel_for_readings` turns panel values as the thesis prints them (Kd = 10,
Kff = 0.08) into the eq.-3.23 values the simulator takes, under a reading of
:data:`feeddrive.machine.units.KD_READINGS` / :data:`~feeddrive.machine.units.KFF_READINGS`
(the conversions themselves are in :mod:`feeddrive.machine.units`; this module only fetches
the machine's Kc, Umax, Fmax, K1 and Kg that the Kff reading needs). :func:`reading_label`
names a pair of readings for reports.

Example
-------
>>> from feeddrive.machine.params import load_machine
>>> kd, kff = panel_for_readings(load_machine("mazak-stx48"), kd=10.0, kff=0.08,
...                              kd_reading="x1000", kff_reading="fraction")
>>> kd, round(kff, 1)
(10000.0, 20011.4)
"""

from __future__ import annotations

from typing import Any

__all__ = ["panel_for_readings", "reading_label", "DEFAULT_READINGS", "SECOND_READINGS"]

#: (kd_reading, kff_reading): as eq. 3.23 defines them, and the second reading of issue 15
DEFAULT_READINGS = ("eq-3.23", "eq-3.23")
SECOND_READINGS = ("x1000", "fraction")


def panel_for_readings(machine: Any, *, kd: float, kff: float, kd_reading: str = "eq-3.23",
                       kff_reading: str = "eq-3.23", axis: str = "x") -> tuple[float, float]:
    """The eq.-3.23 (Kd, Kff) that panel ``kd``, ``kff`` mean under the readings, with the
    constants of ``axis``."""
    from feeddrive.machine import derived, units

    kd_eq = units.kd_for_reading(kd, reading=kd_reading)
    ax = machine.axis(axis)
    return kd_eq, units.kff_for_reading(
        kff, reading=kff_reading, kc_v_per_bit=derived.kc_v_per_bit(machine.dac),
        umax_v=machine.dac.umax_v, fmax_mm_min=machine.cnc.fmax_mm_min,
        k1_rad_per_v_s=derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac),
        kg_m_per_rad=derived.kg_m_per_rad(ax.transmission))


def reading_label(kd_reading: str, kff_reading: str) -> str:
    """``"Kd eq-3.23, Kff eq-3.23"``."""
    return f"Kd {kd_reading}, Kff {kff_reading}"
