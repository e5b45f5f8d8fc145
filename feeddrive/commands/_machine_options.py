"""Options shared by the commands that read a machine preset (``--preset``, ``--axis``,
``--set``, ``--kp``/``--kd``/``--kff``) and the helper that loads the machine from them.

Module-level imports are click only, so ``--help`` stays fast.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import click

from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, INERTIAS

DEFAULT_PRESET = "mazak-stx48"


def preset_options(func: Callable) -> Callable:
    """``--preset NAME|FILE`` and ``--set KEY=VALUE`` (repeatable)."""
    func = click.option(
        "--set", "overrides", multiple=True, metavar="KEY=VALUE",
        help="Override a preset value, e.g. x.controller.kp=3000, cnc.ts_s=0.002 "
             "(repeatable).")(func)
    return click.option(
        "--preset", default=DEFAULT_PRESET, show_default=True, metavar="NAME|FILE",
        help="Bundled machine preset (see 'feeddrive machine list') or a TOML file.")(func)


def axis_option(func: Callable) -> Callable:
    """``--axis NAME`` (checked against the preset's axes)."""
    return click.option("--axis", default="x", show_default=True,
                        help="Axis of the preset.")(func)


def controller_options(func: Callable) -> Callable:
    """``--kp``, ``--kd``, ``--kff`` (panel units, eq. 3.23) or ``--kv``, ``--td``,
    ``--ff-percent`` (conventional units); resolve them with :func:`panel_settings`."""
    func = click.option("--ff-percent", "ff_percent", type=float, default=None,
                        help="Feed-forward in % of the ideal 1/(K1 Kg) (instead of --kff).")(func)
    func = click.option("--td", "td_s", type=float, default=None,
                        help="Derivative time [s] (instead of --kd).")(func)
    func = click.option("--kv", "kv_per_s", type=float, default=None,
                        help="Loop gain Kv [1/s] (instead of --kp).")(func)
    func = click.option("--kff", type=float, default=None,
                        help="Feed-forward constant Kff [bit/V] (3.23); default: preset.")(func)
    func = click.option("--kd", type=float, default=None,
                        help="Derivative constant Kd: Kd*Kc volts per 1 mm of error change "
                             "in 10 ms (3.23); default: preset.")(func)
    return click.option("--kp", type=float, default=None,
                        help="Proportional constant Kp [bit/mm] (3.22); default: preset.")(func)


KD_READINGS = ("eq-3.23", "x1000")       # = feeddrive.machine.units.KD_READINGS (kept light)
KFF_READINGS = ("eq-3.23", "fraction")   # = feeddrive.machine.units.KFF_READINGS


def reading_options(func: Callable) -> Callable:
    """``--kd-reading eq-3.23|x1000`` and ``--kff-reading eq-3.23|fraction``: how the
    ``--kd``/``--kff`` given are read (:mod:`feeddrive.machine.units`); pass them to
    :func:`panel_settings`."""
    func = click.option(
        "--kff-reading", type=click.Choice(KFF_READINGS), default="eq-3.23",
        show_default=True,
        help="How --kff is read: 'eq-3.23', Kff*Kc % of the feed-rate voltage F*Umax/Fmax "
             "(3.23 as written); 'fraction', a fraction of the ideal feed-forward 1/(K1 Kg) "
             "(0.08 = 8 %).")(func)
    return click.option(
        "--kd-reading", type=click.Choice(KD_READINGS), default="eq-3.23", show_default=True,
        help="How --kd is read: 'eq-3.23', Td = 10 ms Kd/Kp (3.23 as written: Kd = 10 at "
             "Kp = 20480 is 4.9 µs); 'x1000', Td = 10 s Kd/Kp (the mm/m slip of Kp's "
             "label: 4.9 ms).")(func)


def load(preset: str, overrides: tuple[str, ...]) -> Any:
    """Load the machine (raises feeddrive InputError, exit 3, on any problem)."""
    from feeddrive.machine.params import load_machine

    return load_machine(preset, overrides=overrides)


def panel_settings(machine: Any, axis: str, *, kp: float | None, kd: float | None,
                   kff: float | None, kv_per_s: float | None, td_s: float | None,
                   ff_percent: float | None, kd_reading: str = "eq-3.23",
                   kff_reading: str = "eq-3.23") -> dict[str, float | None]:
    """Panel kp, kd, kff (eq.-3.23 values) from the controller options (None: the preset's
    value).

    ``--kd``/``--kff`` are read with ``kd_reading``/``kff_reading``
    (:func:`feeddrive.studies.readings.panel_for_readings`; the preset's values are eq.-3.23
    values); conventional options are converted with :mod:`feeddrive.machine.units`; giving
    both forms of one parameter is a usage error (exit 2).
    """
    for a, b, x, y in (("--kp", "--kv", kp, kv_per_s), ("--kd", "--td", kd, td_s),
                       ("--kff", "--ff-percent", kff, ff_percent)):
        if x is not None and y is not None:
            raise click.UsageError(f"give {a} or {b}, not both")
    if (kd is not None and kd_reading != "eq-3.23") or (
            kff is not None and kff_reading != "eq-3.23"):
        from feeddrive.studies.readings import panel_for_readings

        kd_eq, kff_eq = panel_for_readings(machine, kd=0.0 if kd is None else kd,
                                           kff=0.0 if kff is None else kff,
                                           kd_reading=kd_reading, kff_reading=kff_reading,
                                           axis=axis)
        kd = None if kd is None else kd_eq
        kff = None if kff is None else kff_eq
    if kv_per_s is None and td_s is None and ff_percent is None:
        return {"kp": kp, "kd": kd, "kff": kff}
    from feeddrive.machine import derived, units

    ax = machine.axis(axis)
    k1 = derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac)
    kg = derived.kg_m_per_rad(ax.transmission)
    kc = derived.kc_v_per_bit(machine.dac)
    if kv_per_s is not None:
        kp = units.kv_per_s_to_kp(kv_per_s, kc_v_per_bit=kc, k1_rad_per_v_s=k1,
                                  kg_m_per_rad=kg)
    if td_s is not None:
        kd = units.td_s_to_kd(td_s, kp=ax.controller.kp if kp is None else kp)
    if ff_percent is not None:
        kff = units.ff_percent_to_kff(ff_percent, kc_v_per_bit=kc, umax_v=machine.dac.umax_v,
                                      fmax_mm_min=machine.cnc.fmax_mm_min, k1_rad_per_v_s=k1,
                                      kg_m_per_rad=kg)
    return {"kp": kp, "kd": kd, "kff": kff}


def check_stable(machine: Any, *, axes: tuple[str, ...] = ("x", "y"), kp: float | None = None,
                 kpy: float | None = None, kd: float | None = None, kff: float | None = None,
                 inertia: str = DEFAULT_INERTIA, ideal: bool = False) -> None:
    """Refuse gains whose linear position loop is unstable (exit 4) before a simulation.

    ``kp`` is X's Kp (and Y's unless ``kpy``); ``None`` keeps the preset's. With the
    nonlinearities on, such a loop would only show a limit cycle of millimetres. An
    ``ideal`` (linear) run needs no probe: the simulation itself diverges and says so.
    """
    if ideal:
        return
    from feeddrive.drive.stability import check_loop_stable

    kpy = kp if kpy is None else kpy
    kp_map = {a: (kp if a == "x" else kpy) for a in axes}
    kp_map = {a: v for a, v in kp_map.items() if v is not None}
    check_loop_stable(machine, axes=axes, kp=kp_map or None, kd=kd, kff=kff, inertia=inertia)


def ideal_option(func: Callable) -> Callable:
    """``--ideal``: the linear loop (no quantisation, saturation, current limit, friction)."""
    return click.option("--ideal", is_flag=True,
                        help="Linear loop: no quantisation, saturation, current limit or "
                             "friction.")(func)


def inertia_option() -> Callable[[Callable], Callable]:
    """``--inertia total|motor``: the inertia of the mechanics and of the speed loop's time
    constant tau_m; its default is the one of every command and API function,
    :data:`feeddrive.machine.inertia_rule.DEFAULT_INERTIA` (issue 15 item 2)."""
    def decorate(func: Callable) -> Callable:
        return click.option(
            "--inertia", type=click.Choice(INERTIAS), default=DEFAULT_INERTIA,
            show_default=True,
            help="Inertia of the mechanics and the speed loop's tau_m: 'total', the axis "
                 "total Jt (eq. 3.35, what the load sees; the default of every feeddrive "
                 "command), or 'motor', the motor's own J only (the thesis's assumption, "
                 "tau = 3.0 ms).")(func)
    return decorate
