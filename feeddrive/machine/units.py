"""Every unit conversion of feeddrive, above all the position-controller gains.

The controller law (thesis eq. 3.23)::

    c = (dp * Kp  +  dp * Kd / (10 t)  +  Kff * F * Umax / (100 * Fmax)) * Kc      [V]

is implemented by the simulator in SI form::

    u = kp_v_per_m * e  +  kd_v_per_m_s * de/dt  +  kff_v_per_m_s * v_ref           [V]

with ``e`` the following error [m], ``de/dt`` its rate [m/s] and ``v_ref`` the reference
(programmed) velocity of the axis [m/s]. The three SI gains come from the panel values
as follows (this module is the only place that knows it):

``kp_v_per_m = Kp * Kc * 1000``
    Kp is bit per **millimetre** of following error (3.21-3.22: Kp*Kc is the command that
    drives feed F at a 1 mm following error; the text's label "bit/m" would give a loop
    gain of 0.044 1/s, see docs/thesis.md). 1000 mm/m.
``kd_v_per_m_s = Kd * Kc / (1 mm / 10 ms) = 10 * Kd * Kc``
    3.23's own reading of Kd: Kd*Kc is the voltage for a change of the following error
    of 1 mm in 10 ms, i.e. at a rate of 0.1 m/s. Equivalently the derivative time is
    ``td_s = kd_v_per_m_s / kp_v_per_m = 0.01 * Kd / Kp`` (Kd/Kp in units of 10 ms).
    (Reading the formula's ``dp / (10 t)`` literally with dp in mm and t in s would give
    ``100 * Kd * Kc``; we follow the stated meaning, as docs/thesis.md decides.)
``kff_v_per_m_s = Kff * Kc * Umax / (100 * vmax)``,  ``vmax = Fmax / 60000`` [m/s]
    3.23's third term with the programmed feed F taken as the instantaneous reference
    velocity (F / Fmax = v_ref / vmax): Kff*Kc is the percentage of the "feed-rate
    voltage" F*Umax/Fmax.

Conventional settings:

``kv_per_s``  loop gain Kv = kp_v_per_m * K1 * Kg [1/s] (K1 of the speed loop
    [rad/(V s)], Kg of the transmission [m/rad]); ``kp_v_per_m = kv_per_s / (K1 Kg)``.
``td_s``  derivative time, ``kd_v_per_m_s = td_s * kp_v_per_m``.
``ff_percent``  feed-forward as a percentage of the ideal velocity feed-forward
    ``1 / (K1 Kg)`` V per m/s (100 % cancels the velocity following error of the linear
    loop): ``kff_v_per_m_s = ff_percent / 100 / (K1 Kg)``. Note that this is *not* the
    percentage that 3.23 calls Kff*Kc (that one refers to F*Umax/Fmax, not to the
    voltage that actually produces feed F); ``kff_to_ff_percent`` converts between them.

Readings of Kd and Kff (issue 15; a named, documented choice):

``kd_reading``  ``"eq-3.23"`` (default, as above: Td = 0.01 s * Kd / Kp, so Kd = 10 at
    Kp = 20480 is 4.9 µs) or ``"x1000"`` (the same mm/m slip the text makes in Kp's label:
    Td = 10 s * Kd / Kp, Kd = 10 is 4.9 ms). :func:`kd_for_reading` gives the eq.-3.23
    panel value that a reading means (x1000: 1000 Kd).
``kff_reading``  ``"eq-3.23"`` (default, Kff*Kc % of F*Umax/Fmax) or ``"fraction"``
    (Kff as a fraction of the ideal feed-forward ``1/(K1 Kg)``: 0.08 = 8 %).
    :func:`kff_for_reading` gives the eq.-3.23 panel value.

The readings are options of the commands that take ``--kd``/``--kff`` (``--kd-reading``,
``--kff-reading``; :func:`feeddrive.studies.readings.panel_for_readings` applies them to a
machine), and ``feeddrive validate thesis`` judges every claim under both (issue 15).

Simple scalings: ``mm_min_to_m_s``, ``m_s_to_mm_min``, ``m_to_um``, ``um_to_m``,
``rpm_to_rad_s``, ``rad_s_to_rpm``.

References
----------
Thesis eqs. 3.19-3.23 (controller), 3.16-3.18 (K1, Ke, Kg).

Examples
--------
>>> g = panel_to_gains(kp=2730.7, kd=0.0, kff=0.0, kc_v_per_bit=10 / 2**15,
...                    umax_v=10.0, fmax_mm_min=24000.0)
>>> round(g.kp_v_per_m, 1)
833.3
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from feeddrive.errors import InputError

MM_PER_M = 1000.0
#: the 10 ms of 3.23's definition of Kd (a following-error change of 1 mm in 10 ms)
KD_TIME_BASE_S = 0.010
#: 1 mm / 10 ms: the error rate at which Kd*Kc volts are commanded [m/s]
KD_RATE_BASE_M_S = 1.0 / MM_PER_M / KD_TIME_BASE_S
MM_MIN_PER_M_S = 60000.0
#: readings of the panel Kd and Kff (module docstring); the first is the default
KD_READINGS = ("eq-3.23", "x1000")
KFF_READINGS = ("eq-3.23", "fraction")
#: x1000: Td = 10 s * Kd / Kp instead of 0.01 s * Kd / Kp
KD_X1000 = 1000.0

__all__ = [
    "LoopGains", "PanelSettings", "ConventionalSettings",
    "panel_to_gains", "gains_to_panel", "conventional_to_gains", "gains_to_conventional",
    "kp_to_kv_per_s", "kv_per_s_to_kp", "kd_to_td_s", "td_s_to_kd",
    "kff_to_ff_percent", "ff_percent_to_kff",
    "KD_READINGS", "KFF_READINGS", "kd_for_reading", "kff_for_reading",
    "mm_min_to_m_s", "m_s_to_mm_min", "m_to_um", "um_to_m", "rpm_to_rad_s", "rad_s_to_rpm",
]


def _num(name: str, value: Any, *, positive: bool = False) -> float:
    if isinstance(value, bool):
        raise InputError(f"{name}: expected a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(x) or x < 0 or (positive and x == 0):
        kind = "a positive" if positive else "a non-negative"
        raise InputError(f"{name}: expected {kind} finite number, got {value!r}")
    return x


@dataclass(frozen=True, kw_only=True)
class LoopGains:
    """SI gains of the position controller: u = kp e + kd de/dt + kff v_ref [V]."""

    kp_v_per_m: float
    kd_v_per_m_s: float = 0.0
    kff_v_per_m_s: float = 0.0

    def __post_init__(self) -> None:
        _num("kp_v_per_m", self.kp_v_per_m, positive=True)
        _num("kd_v_per_m_s", self.kd_v_per_m_s)
        _num("kff_v_per_m_s", self.kff_v_per_m_s)

    @property
    def td_s(self) -> float:
        """Derivative time kd / kp [s]."""
        return self.kd_v_per_m_s / self.kp_v_per_m

    def to_dict(self) -> dict[str, float]:
        """JSON-safe dict."""
        return {"kp_v_per_m": self.kp_v_per_m, "kd_v_per_m_s": self.kd_v_per_m_s,
                "kff_v_per_m_s": self.kff_v_per_m_s}


@dataclass(frozen=True, kw_only=True)
class PanelSettings:
    """Controller settings as on the operator panel (3.23): kp [bit/mm], kd, kff."""

    kp: float
    kd: float = 0.0
    kff: float = 0.0

    def to_dict(self) -> dict[str, float]:
        """JSON-safe dict."""
        return {"kp": self.kp, "kd": self.kd, "kff": self.kff}


@dataclass(frozen=True, kw_only=True)
class ConventionalSettings:
    """Controller settings in conventional units: Kv [1/s], Td [s], feed-forward [%]."""

    kv_per_s: float
    td_s: float = 0.0
    ff_percent: float = 0.0

    def to_dict(self) -> dict[str, float]:
        """JSON-safe dict."""
        return {"kv_per_s": self.kv_per_s, "td_s": self.td_s, "ff_percent": self.ff_percent}


# ----------------------------------------------------------------------------- panel <-> SI

def panel_to_gains(*, kp: float, kd: float = 0.0, kff: float = 0.0, kc_v_per_bit: float,
                   umax_v: float, fmax_mm_min: float) -> LoopGains:
    """SI controller gains from the panel values of eq. 3.23 (see the module docstring).

    Parameters
    ----------
    kp : float
        Proportional constant [bit/mm].
    kd : float
        Derivative constant (Kd*Kc volts per 1 mm of error change in 10 ms).
    kff : float
        Feed-forward constant [bit/V] (Kff*Kc percent of F*Umax/Fmax).
    kc_v_per_bit, umax_v, fmax_mm_min : float
        DAC step Kc [V/bit], DAC full scale Umax [V], rapid feed Fmax [mm/min].

    Returns
    -------
    LoopGains
    """
    kp = _num("kp", kp, positive=True)
    kd = _num("kd", kd)
    kff = _num("kff", kff)
    kc = _num("kc_v_per_bit", kc_v_per_bit, positive=True)
    umax = _num("umax_v", umax_v, positive=True)
    vmax = mm_min_to_m_s(_num("fmax_mm_min", fmax_mm_min, positive=True))
    return LoopGains(
        kp_v_per_m=kp * kc * MM_PER_M,
        kd_v_per_m_s=kd * kc / KD_RATE_BASE_M_S,
        kff_v_per_m_s=kff * kc * umax / (100.0 * vmax),
    )


def gains_to_panel(gains: LoopGains, *, kc_v_per_bit: float, umax_v: float,
                   fmax_mm_min: float) -> PanelSettings:
    """Inverse of :func:`panel_to_gains`."""
    kc = _num("kc_v_per_bit", kc_v_per_bit, positive=True)
    umax = _num("umax_v", umax_v, positive=True)
    vmax = mm_min_to_m_s(_num("fmax_mm_min", fmax_mm_min, positive=True))
    return PanelSettings(
        kp=gains.kp_v_per_m / (kc * MM_PER_M),
        kd=gains.kd_v_per_m_s * KD_RATE_BASE_M_S / kc,
        kff=gains.kff_v_per_m_s * 100.0 * vmax / (kc * umax),
    )


# ----------------------------------------------------------------------------- conventional <-> SI

def conventional_to_gains(*, kv_per_s: float, td_s: float = 0.0, ff_percent: float = 0.0,
                          k1_rad_per_v_s: float, kg_m_per_rad: float) -> LoopGains:
    """SI gains from Kv [1/s], derivative time [s] and feed-forward [% of 1/(K1 Kg)]."""
    kv = _num("kv_per_s", kv_per_s, positive=True)
    td = _num("td_s", td_s)
    ff = _num("ff_percent", ff_percent)
    plant = _num("k1_rad_per_v_s", k1_rad_per_v_s, positive=True) * _num(
        "kg_m_per_rad", kg_m_per_rad, positive=True)  # m/s per V
    kp_v = kv / plant
    return LoopGains(kp_v_per_m=kp_v, kd_v_per_m_s=td * kp_v, kff_v_per_m_s=ff / 100.0 / plant)


def gains_to_conventional(gains: LoopGains, *, k1_rad_per_v_s: float,
                          kg_m_per_rad: float) -> ConventionalSettings:
    """Inverse of :func:`conventional_to_gains`."""
    plant = _num("k1_rad_per_v_s", k1_rad_per_v_s, positive=True) * _num(
        "kg_m_per_rad", kg_m_per_rad, positive=True)
    return ConventionalSettings(kv_per_s=gains.kp_v_per_m * plant, td_s=gains.td_s,
                                ff_percent=100.0 * gains.kff_v_per_m_s * plant)


# ----------------------------------------------------------------------------- single values

def kp_to_kv_per_s(kp: float, *, kc_v_per_bit: float, k1_rad_per_v_s: float,
                   kg_m_per_rad: float) -> float:
    """Loop gain Kv = Kp [bit/mm] * 1000 * Kc * K1 * Kg [1/s]."""
    return (_num("kp", kp, positive=True) * MM_PER_M * _num("kc_v_per_bit", kc_v_per_bit,
            positive=True) * _num("k1_rad_per_v_s", k1_rad_per_v_s, positive=True)
            * _num("kg_m_per_rad", kg_m_per_rad, positive=True))


def kv_per_s_to_kp(kv_per_s: float, *, kc_v_per_bit: float, k1_rad_per_v_s: float,
                   kg_m_per_rad: float) -> float:
    """Panel Kp [bit/mm] for a loop gain Kv [1/s] (inverse of :func:`kp_to_kv_per_s`)."""
    return _num("kv_per_s", kv_per_s, positive=True) / kp_to_kv_per_s(
        1.0, kc_v_per_bit=kc_v_per_bit, k1_rad_per_v_s=k1_rad_per_v_s, kg_m_per_rad=kg_m_per_rad)


def kd_to_td_s(kd: float, *, kp: float) -> float:
    """Derivative time [s] of panel Kd with panel Kp: 0.01 s * Kd / Kp."""
    return KD_TIME_BASE_S * _num("kd", kd) / _num("kp", kp, positive=True)


def td_s_to_kd(td_s: float, *, kp: float) -> float:
    """Panel Kd for a derivative time [s] with panel Kp: Kp * td / 0.01 s."""
    return _num("td_s", td_s) * _num("kp", kp, positive=True) / KD_TIME_BASE_S


def kff_to_ff_percent(kff: float, *, kc_v_per_bit: float, umax_v: float, fmax_mm_min: float,
                      k1_rad_per_v_s: float, kg_m_per_rad: float) -> float:
    """Feed-forward [% of the ideal 1/(K1 Kg)] of panel Kff (3.23)."""
    g = panel_to_gains(kp=1.0, kff=kff, kc_v_per_bit=kc_v_per_bit, umax_v=umax_v,
                       fmax_mm_min=fmax_mm_min)
    return 100.0 * g.kff_v_per_m_s * _num("k1_rad_per_v_s", k1_rad_per_v_s, positive=True) * _num(
        "kg_m_per_rad", kg_m_per_rad, positive=True)


def ff_percent_to_kff(ff_percent: float, *, kc_v_per_bit: float, umax_v: float,
                      fmax_mm_min: float, k1_rad_per_v_s: float, kg_m_per_rad: float) -> float:
    """Panel Kff for a feed-forward [% of 1/(K1 Kg)] (inverse of :func:`kff_to_ff_percent`)."""
    per_unit = kff_to_ff_percent(1.0, kc_v_per_bit=kc_v_per_bit, umax_v=umax_v,
                                 fmax_mm_min=fmax_mm_min, k1_rad_per_v_s=k1_rad_per_v_s,
                                 kg_m_per_rad=kg_m_per_rad)
    return _num("ff_percent", ff_percent) / per_unit


# ----------------------------------------------------------------------------- readings

def _reading(name: str, value: str, valid: tuple[str, ...]) -> str:
    if value not in valid:
        raise InputError(f"{name}: expected one of {', '.join(valid)}, got {value!r}")
    return value


def kd_for_reading(kd: float, *, reading: str = "eq-3.23") -> float:
    """The eq.-3.23 panel Kd that panel ``kd`` means under ``reading`` (:data:`KD_READINGS`).

    >>> kd_to_td_s(kd_for_reading(10.0, reading="x1000"), kp=20480.0) * 1e3  # ms
    4.8828125
    """
    r = _reading("kd_reading", reading, KD_READINGS)
    return _num("kd", kd) * (KD_X1000 if r == "x1000" else 1.0)


def kff_for_reading(kff: float, *, reading: str = "eq-3.23", kc_v_per_bit: float,
                    umax_v: float, fmax_mm_min: float, k1_rad_per_v_s: float,
                    kg_m_per_rad: float) -> float:
    """The eq.-3.23 panel Kff that panel ``kff`` means under ``reading``
    (:data:`KFF_READINGS`; ``"fraction"``: ``kff`` of the ideal feed-forward 1/(K1 Kg))."""
    r = _reading("kff_reading", reading, KFF_READINGS)
    kff = _num("kff", kff)
    if r == "eq-3.23":
        return kff
    return ff_percent_to_kff(100.0 * kff, kc_v_per_bit=kc_v_per_bit, umax_v=umax_v,
                             fmax_mm_min=fmax_mm_min, k1_rad_per_v_s=k1_rad_per_v_s,
                             kg_m_per_rad=kg_m_per_rad)


# ----------------------------------------------------------------------------- scalings

def mm_min_to_m_s(feed_mm_min: float) -> float:
    """Feed [mm/min] to speed [m/s]."""
    return float(feed_mm_min) / MM_MIN_PER_M_S


def m_s_to_mm_min(speed_m_s: float) -> float:
    """Speed [m/s] to feed [mm/min]."""
    return float(speed_m_s) * MM_MIN_PER_M_S


def m_to_um(length_m: float) -> float:
    """Metres to micrometres."""
    return float(length_m) * 1e6


def um_to_m(length_um: float) -> float:
    """Micrometres to metres."""
    return float(length_um) * 1e-6


def rpm_to_rad_s(speed_rpm: float) -> float:
    """Revolutions per minute to rad/s (pi n / 30, eq. 4.2)."""
    return float(speed_rpm) * math.pi / 30.0


def rad_s_to_rpm(speed_rad_s: float) -> float:
    """rad/s to revolutions per minute."""
    return float(speed_rad_s) * 30.0 / math.pi
