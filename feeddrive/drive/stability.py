"""Is the sampled-data position loop stable? A step probe on the linear simulator.

With the nonlinearities on (DAC saturation, current clamp) an unstable position loop
does not diverge: it settles into a limit cycle of a few millimetres, and a study
would report that as a (huge) contour error. The commands check the loop first with
:func:`check_loop_stable` and refuse such gains as a failed computation (exit 4).

The probe is the simulator itself (:func:`feeddrive.drive.simulate.simulate` with
``ideal=True``, the same discretisation as every study), run on a 1 mm step: an
unstable loop either trips the simulator's divergence bound, or its error grows (the
largest error in the last tenth of the run is above 1 µm and above the largest error
of the second tenth; a stable loop's error decays, however slowly).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from feeddrive.errors import ComputationError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA

__all__ = ["check_loop_stable", "PROBE_SAMPLES"]

PROBE_SAMPLES = 3000
"""Length of the step probe [CNC periods]."""


def _fmt(value: float | None, preset: float) -> str:
    return f"{float(preset if value is None else value):g}"


def _gain(value: float | Mapping[str, float] | None, axis: str) -> float | None:
    if isinstance(value, Mapping):
        return value.get(axis)
    return value


def check_loop_stable(machine: Any, *, axes: tuple[str, ...] = ("x",),
                      kp: float | Mapping[str, float] | None = None,
                      kd: float | Mapping[str, float] | None = None,
                      kff: float | Mapping[str, float] | None = None,
                      inertia: str = DEFAULT_INERTIA) -> None:
    """Raise :class:`ComputationError` when an axis's linear position loop is unstable.

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
        A loaded preset.
    axes : tuple of str
        Axes to check.
    kp, kd, kff : float or mapping axis -> float, optional
        Panel settings replacing the preset's (as
        :func:`feeddrive.drive.simulate.drives_from_machine`).
    inertia : {"total", "motor"}
        Inertia of the mechanics (default :data:`feeddrive.machine.inertia_rule.DEFAULT_INERTIA`).

    Raises
    ------
    ComputationError
        ``axis x: the position loop is unstable with Kp = ..., Kd = ...`` (exit 4).
    """
    from feeddrive.drive.simulate import drives_from_machine, simulate

    ts = machine.cnc.ts_s
    n = PROBE_SAMPLES
    for axis in axes:
        drives = drives_from_machine(machine, axes=(axis,), kp=_gain(kp, axis),
                                     kd=_gain(kd, axis), kff=_gain(kff, axis),
                                     inertia=inertia)
        step = np.ones(n)
        step[0] = 0.0
        c = machine.axis(axis).controller
        gains = (f"Kp = {_fmt(_gain(kp, axis), c.kp)} bit/mm, Kd = {_fmt(_gain(kd, axis), c.kd)}, "
                 f"Kff = {_fmt(_gain(kff, axis), c.kff)} "
                 f"(Kv = {float(drives.kv_per_s[0, 0]):.4g} 1/s)")
        message = (f"axis {axis}: the position loop is unstable with {gains}: its linear "
                   "sampled-data loop does not settle after a step; lower --kp/--kv or --kd")
        try:
            sim = simulate(drives, step, velocity_mm_s=np.zeros(n), ts_s=ts, ideal=True)
        except ComputationError as exc:
            raise ComputationError(message) from exc
        err = np.abs(sim.following_error_um[0, 0])
        tenth = n // 10
        tail, early = err[-tenth:].max(), err[tenth:2 * tenth].max()
        if not np.all(np.isfinite(err)) or (tail > 1.0 and tail >= early):
            raise ComputationError(message)
