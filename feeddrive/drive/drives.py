"""Simulator constants (:class:`feeddrive.drive.plant.DriveArrays`) from a machine preset.

The one place where the parameter dataclasses of :mod:`feeddrive.machine.params` meet the
simulator: derived constants from :mod:`feeddrive.machine.derived`, inertia and friction from
:mod:`feeddrive.machine.moments`, controller gains from :mod:`feeddrive.machine.units` (eq. 3.23).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from typing import Any

from feeddrive.drive.plant import DriveArrays
from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, INERTIAS, check_inertia

__all__ = ["drives_from_machine", "INERTIAS", "DUTIES"]

# INERTIAS: which inertia the simulator's mechanics use (feeddrive.machine.inertia_rule)
#: which technological force of the preset acts (the duty point of the move)
DUTIES = ("rapid", "cutting")


def _per_axis(name: str, value: Any, axis: str) -> Any:
    if isinstance(value, Mapping):   # keys as the machine's axes, any case
        return {str(k).lower(): v for k, v in value.items()}.get(axis)
    return value


def _check_gain(machine: Any, name: str, value: Any) -> None:
    """A panel gain: None, a number, or a mapping of the machine's axes to numbers."""
    items = value.items() if isinstance(value, Mapping) else [(None, value)]
    for axis, v in items:
        where = name if axis is None else f"{name}[{axis!r}]"
        if axis is not None and str(axis).lower() not in machine.axes:
            raise InputError(f"{name}: no axis {axis!r} on {machine.name} (valid: "
                             f"{', '.join(machine.axes)})")
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
            raise InputError(f"{where}: expected a finite number, got {v!r}")


def drives_from_machine(machine: Any, *, axes: tuple[str, ...] | list[str] | str = ("x",),
                        kp: float | Mapping[str, float] | None = None,
                        kd: float | Mapping[str, float] | None = None,
                        kff: float | Mapping[str, float] | None = None,
                        duty: str = "rapid",
                        inertia: str = DEFAULT_INERTIA) -> DriveArrays:
    """One parameter set (B = 1) of the given axes of ``machine``.

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
        A loaded preset (:func:`feeddrive.machine.params.load_machine`).
    axes : sequence of str
        Axis names, in the order of the simulator's axes.
    kp, kd, kff : float or mapping axis -> float, optional
        Panel settings (eq. 3.23: Kp bit/mm, Kd, Kff) replacing the preset's.
    duty : {"rapid", "cutting"}
        Which technological force of the preset opposes the motion.
    inertia : {"total", "motor"}
        ``"total"`` (the default, :mod:`feeddrive.machine.inertia_rule`): Jt of eq. 3.35
        (motor, coupling, screw, table mass) — physical; ``"motor"``: the rotor's J only,
        the thesis's assumption behind its tau = 3.0 ms.

    Returns
    -------
    DriveArrays
        Constants in SI units; friction: ``coulomb_nm = mu m g p / (2 pi i eta)``,
        ``preload_nm = Mpr``, ``tech_nm = Frt p / (2 pi i eta)``.

    Raises
    ------
    InputError
        Unknown axis (also as a key of ``kp``, ``kd``, ``kff``), duty or inertia (the
        message lists the valid ones); a gain that is not a finite number.
    """
    from feeddrive.machine import derived, moments

    if duty not in DUTIES:
        raise InputError(f"duty: expected one of {', '.join(DUTIES)}, got {duty!r}")
    check_inertia(inertia)
    if isinstance(axes, str):
        axes = (axes,)
    axes = tuple(a.lower() for a in axes)
    for name, value in (("kp", kp), ("kd", kd), ("kff", kff)):
        _check_gain(machine, name, value)
    cols: dict[str, list[float]] = {}

    def put(name: str, value: float) -> None:
        cols.setdefault(name, []).append(float(value))

    dac = machine.dac
    for name in axes:
        ax = machine.axis(name)
        m, sl, tr, ld = ax.motor, ax.speed_loop, ax.transmission, ax.load
        gains = derived.loop_gains(machine, name, kp=_per_axis("kp", kp, name),
                                   kd=_per_axis("kd", kd, name), kff=_per_axis("kff", kff, name))
        force = ld.rapid_force_n if duty == "rapid" else ld.cutting_force_n
        put("ka", derived.ka(m, sl, dac))
        put("kth_v_s_per_rad", sl.kth_v_s_per_rad)
        put("r_ohm", m.r_ohm)
        put("l_h", m.l_h)
        put("kt_nm_per_a", m.kt_nm_per_a)
        put("ke_v_s_per_rad", m.kemf_v_s_per_rad)
        put("j_kgm2", moments.inertia(ax).total_kgm2 if inertia == "total" else m.j_kgm2)
        put("b_nm_s_per_rad", m.b_nms_per_rad)
        put("kg_m_per_rad", derived.kg_m_per_rad(tr))
        put("imax_a", m.max_current_a)
        put("coulomb_nm", moments.force_to_moment_nm(
            ax, ld.friction_coefficient * ld.mass_kg * moments.G_M_S2))
        put("preload_nm", ld.preload_nm)
        put("tech_nm", moments.force_to_moment_nm(ax, force))
        put("blu_m", derived.blu_m(tr, ax.encoder))
        put("dac_bits", dac.bits)
        put("umax_v", dac.umax_v)
        put("kp_v_per_m", gains.kp_v_per_m)
        put("kd_v_s_per_m", gains.kd_v_per_m_s)
        put("kff_v_s_per_m", gains.kff_v_per_m_s)
    return DriveArrays(axes=axes, **{k: [v] for k, v in cols.items()})
