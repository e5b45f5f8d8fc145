"""Derived constants of a feed drive (thesis 3.9-3.22, 4.1-4.3, 4.36).

Small functions of the parameter dataclasses (:mod:`feeddrive.machine.params`), all SI, plus
:func:`axis_constants` that gathers them for one axis (what ``feeddrive machine show``
prints under ``derived``).

=================  =====================================================  ========
name               formula                                                eq.
=================  =====================================================  ========
``ub_v``           Kemf * pi nmax / 30 + R I                              4.1-4.2
``ka``             Ub / Umax (unless the preset gives Ka)                 4.3
``tau_m_s``        R J / (R B + Kt Kemf)                                  3.10
``alpha``          1 / (1 + Ka Kt Kth / (R B + Kt Kemf))                  3.13
``tau_s``          alpha tau_m                                            3.12
``k1``             alpha Ka Kt / (R B + Kt Kemf) [rad/(V s)]              3.15
``kc``             Umax / 2^(n-1) [V/bit]                                 3.19
``ke``             N q / 2 pi [pulses/rad]                                3.17
``kg``             p / (2 pi i) [m/rad]                                   3.18, 3.29
``blu``            p / (i N q) [m]
``kp_for_feed``    F Umax / (Fmax Kc) [bit/mm]                            3.22
``kv_per_s``       Kp 1000 Kc K1 Kg [1/s]                                 docs/thesis.md
``damping``        (1 + Kv Td) / (2 sqrt(Kv tau)),  wn = sqrt(Kv / tau)
=================  =====================================================  ========

Note on Kg: 3.18 writes Kg = i p / 2 pi while 3.28-3.29 define i = w_motor / w_screw,
so that the travel per motor radian is p / (2 pi i); we use the latter (the two agree for
the thesis's i = 1).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from feeddrive.errors import InputError
from feeddrive.machine import units
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, check_inertia
from feeddrive.machine.params import Machine
from feeddrive.machine.sections import Dac, Motor, SpeedLoop, Transmission

__all__ = [
    "ub_v", "ka", "tau_m_s", "alpha", "tau_s", "k1_rad_per_v_s", "kc_v_per_bit",
    "ke_pulses_per_rad", "kg_m_per_rad", "blu_m", "kp_for_feed", "kv_per_s",
    "damping_ratio", "natural_frequency_rad_s", "loop_gains", "AxisConstants",
    "axis_constants",
]


def ub_v(motor: Motor) -> float:
    """Terminal voltage at maximum speed and rated current, Ub = Kemf w + R I (4.1) [V]."""
    return motor.kemf_v_s_per_rad * units.rpm_to_rad_s(motor.max_speed_rpm) + (
        motor.r_ohm * motor.rated_current_a)


def ka(motor: Motor, speed_loop: SpeedLoop, dac: Dac) -> float:
    """Power-amplifier gain: the preset's ``ka``, else Ub / Umax (4.3)."""
    if speed_loop.ka is not None:
        return speed_loop.ka
    return ub_v(motor) / dac.umax_v


def _den(motor: Motor) -> float:
    return motor.r_ohm * motor.b_nms_per_rad + motor.kt_nm_per_a * motor.kemf_v_s_per_rad


def tau_m_s(motor: Motor) -> float:
    """Mechanical time constant of the bare motor, R J / (R B + Kt Kemf) (3.10) [s]."""
    return motor.r_ohm * motor.j_kgm2 / _den(motor)


def alpha(motor: Motor, speed_loop: SpeedLoop, dac: Dac) -> float:
    """Speed-loop factor alpha = 1 / (1 + Ka Kt Kth / (R B + Kt Kemf)) (3.13)."""
    return 1.0 / (1.0 + ka(motor, speed_loop, dac) * motor.kt_nm_per_a
                  * speed_loop.kth_v_s_per_rad / _den(motor))


def tau_s(motor: Motor, speed_loop: SpeedLoop, dac: Dac, *, j_kgm2: float | None = None) -> float:
    """Speed-loop time constant tau = alpha tau_m (3.12) [s].

    ``j_kgm2`` replaces the rotor inertia (e.g. by the total inertia Jt of the axis);
    the thesis's tau uses the motor's J.
    """
    tm = tau_m_s(motor) if j_kgm2 is None else motor.r_ohm * float(j_kgm2) / _den(motor)
    return alpha(motor, speed_loop, dac) * tm


def k1_rad_per_v_s(motor: Motor, speed_loop: SpeedLoop, dac: Dac) -> float:
    """Speed-loop gain K1 = alpha Ka Kt / (R B + Kt Kemf) (3.15) [rad/(V s)]."""
    return alpha(motor, speed_loop, dac) * ka(motor, speed_loop, dac) * motor.kt_nm_per_a / (
        _den(motor))


def kc_v_per_bit(dac: Dac) -> float:
    """DAC step Kc = Umax / 2^(n-1) (3.19) [V/bit]."""
    return dac.umax_v / 2.0 ** (dac.bits - 1)


def ke_pulses_per_rad(encoder) -> float:  # noqa: ANN001 - params.Encoder
    """Encoder constant Ke = N q / 2 pi (3.17) [pulses/rad of the motor]."""
    return encoder.pulses_per_rev * encoder.quadrature / (2.0 * math.pi)


def kg_m_per_rad(transmission: Transmission) -> float:
    """Table travel per motor radian, Kg = p / (2 pi i) (3.18 with 3.29) [m/rad]."""
    return transmission.pitch_mm / units.MM_PER_M / (2.0 * math.pi * transmission.ratio)


def blu_m(transmission: Transmission, encoder) -> float:  # noqa: ANN001
    """Basic length unit: travel per encoder count, p / (i N q) [m]."""
    return transmission.pitch_mm / units.MM_PER_M / (
        transmission.ratio * encoder.pulses_per_rev * encoder.quadrature)


def kp_for_feed(feed_mm_min: float, *, fmax_mm_min: float, umax_v: float,
                kc_v_per_bit: float) -> float:
    """Kp [bit/mm] that commands feed F at a following error of 1 mm (3.21-3.22, 4.36).

    Examples
    --------
    >>> kp_for_feed(15000, fmax_mm_min=24000, umax_v=10, kc_v_per_bit=10 / 2**15)
    20480.0
    """
    if not (feed_mm_min > 0):
        raise InputError(f"feed_mm_min: expected a positive feed, got {feed_mm_min!r}")
    return feed_mm_min * umax_v / (fmax_mm_min * kc_v_per_bit)


def kv_per_s(kp: float, *, kc_v_per_bit: float, k1_rad_per_v_s: float,
             kg_m_per_rad: float) -> float:
    """Position-loop gain Kv = Kp * 1000 * Kc * K1 * Kg [1/s] (Kp in bit/mm)."""
    return units.kp_to_kv_per_s(kp, kc_v_per_bit=kc_v_per_bit, k1_rad_per_v_s=k1_rad_per_v_s,
                                kg_m_per_rad=kg_m_per_rad)


def damping_ratio(kv: float, tau: float, *, td_s: float = 0.0) -> float:
    """Damping ratio of Kv (1 + Td s) / (s (1 + tau s)) in unity feedback.

    Characteristic polynomial tau s^2 + (1 + Kv Td) s + Kv, hence
    zeta = (1 + Kv Td) / (2 sqrt(Kv tau)).
    """
    return (1.0 + kv * td_s) / (2.0 * math.sqrt(kv * tau))


def natural_frequency_rad_s(kv: float, tau: float) -> float:
    """Natural frequency sqrt(Kv / tau) of the same loop [rad/s]."""
    return math.sqrt(kv / tau)


def loop_gains(machine: Machine, axis: str, *, kp: float | None = None,
               kd: float | None = None, kff: float | None = None) -> units.LoopGains:
    """SI controller gains (V/m, V/(m/s), V/(m/s)) of an axis, from its panel settings.

    ``kp``, ``kd``, ``kff`` override the preset's values (panel units).
    """
    ax = machine.axis(axis)
    c = ax.controller
    return units.panel_to_gains(
        kp=c.kp if kp is None else kp, kd=c.kd if kd is None else kd,
        kff=c.kff if kff is None else kff, kc_v_per_bit=kc_v_per_bit(machine.dac),
        umax_v=machine.dac.umax_v, fmax_mm_min=machine.cnc.fmax_mm_min)


@dataclass(frozen=True, kw_only=True)
class AxisConstants:
    """The derived constants of one axis for one controller setting (``derived`` in JSON)."""

    axis: str
    inertia: str
    ub_v: float
    ka: float
    tau_m_s: float
    alpha: float
    tau_s: float
    k1_rad_per_v_s: float
    kc_v_per_bit: float
    ke_pulses_per_rad: float
    kg_m_per_rad: float
    blu_um: float
    feed_mm_min: float
    kp_for_feed: float
    kp: float
    kd: float
    kff: float
    kv_per_s: float
    td_s: float
    ff_percent: float
    damping_ratio: float
    natural_frequency_rad_s: float
    steady_following_error_um: float

    def to_dict(self) -> dict[str, float | str]:
        """JSON-safe dict (the keys of ``feeddrive machine show --json`` ``derived``)."""
        return asdict(self)


def axis_constants(machine: Machine, axis: str, *, kp: float | None = None,
                   kd: float | None = None, kff: float | None = None,
                   feed_mm_min: float | None = None,
                   inertia: str = DEFAULT_INERTIA) -> AxisConstants:
    """All derived constants of ``axis`` (Kp, Kd, Kff default to the preset's controller).

    Parameters
    ----------
    machine : Machine
    axis : str
    kp, kd, kff : float, optional
        Panel settings that replace the preset's.
    feed_mm_min : float, optional
        Feed for ``kp_for_feed`` and the steady following error v/Kv (default: the axis's
        maximum cutting feed).
    inertia : {"total", "motor"}
        Inertia in the speed loop's tau (``tau_s``, ``damping_ratio``,
        ``natural_frequency_rad_s``; :mod:`feeddrive.machine.inertia_rule`): ``"total"``
        (default) Jt of 3.35, ``"motor"`` the rotor's J, the thesis's tau = 3.0 ms.
        ``tau_m_s`` is always the bare motor's (3.10).

    Examples
    --------
    >>> from feeddrive.machine.params import load_machine
    >>> m = load_machine("mazak-stx48")
    >>> c = axis_constants(m, "x", kp=20480)
    >>> round(c.kv_per_s, 1), round(c.tau_s * 1e3, 2), round(c.damping_ratio, 3)
    (327.5, 6.13, 0.353)
    >>> round(axis_constants(m, "x", kp=20480, inertia="motor").damping_ratio, 2)
    0.5
    """
    from feeddrive.machine import moments

    check_inertia(inertia)
    ax = machine.axis(axis)
    m, sl, dac = ax.motor, ax.speed_loop, machine.dac
    gains = loop_gains(machine, axis, kp=kp, kd=kd, kff=kff)
    panel = units.gains_to_panel(gains, kc_v_per_bit=kc_v_per_bit(dac), umax_v=dac.umax_v,
                                 fmax_mm_min=machine.cnc.fmax_mm_min)
    k1 = k1_rad_per_v_s(m, sl, dac)
    kg = kg_m_per_rad(ax.transmission)
    conv = units.gains_to_conventional(gains, k1_rad_per_v_s=k1, kg_m_per_rad=kg)
    tau = tau_s(m, sl, dac, j_kgm2=moments.inertia(ax).total_kgm2 if inertia == "total"
                else None)
    feed = ax.load.cutting_feed_mm_min if feed_mm_min is None else float(feed_mm_min)
    kp_used = ax.controller.kp if kp is None else float(kp)
    return AxisConstants(
        axis=ax.name, inertia=inertia, ub_v=ub_v(m), ka=ka(m, sl, dac), tau_m_s=tau_m_s(m),
        alpha=alpha(m, sl, dac), tau_s=tau, k1_rad_per_v_s=k1,
        kc_v_per_bit=kc_v_per_bit(dac), ke_pulses_per_rad=ke_pulses_per_rad(ax.encoder),
        kg_m_per_rad=kg, blu_um=units.m_to_um(blu_m(ax.transmission, ax.encoder)),
        feed_mm_min=feed,
        kp_for_feed=kp_for_feed(feed, fmax_mm_min=machine.cnc.fmax_mm_min, umax_v=dac.umax_v,
                                kc_v_per_bit=kc_v_per_bit(dac)),
        kp=kp_used, kd=panel.kd, kff=panel.kff,
        kv_per_s=conv.kv_per_s, td_s=conv.td_s, ff_percent=conv.ff_percent,
        damping_ratio=damping_ratio(conv.kv_per_s, tau, td_s=conv.td_s),
        natural_frequency_rad_s=natural_frequency_rad_s(conv.kv_per_s, tau),
        steady_following_error_um=units.m_to_um(
            units.mm_min_to_m_s(feed) * (1.0 - conv.ff_percent / 100.0) / conv.kv_per_s),
    )
