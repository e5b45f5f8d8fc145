"""Uniaxial fast positioning (thesis 4.5) and the speed-step test (figs. 4.11-4.12).

The thesis moves the X axis 200 mm at the rapid feed (24 m/min, 1.5 m/s²) with
Kp = 20480 and reports: final positioning error 0.14314 µm; output acceleration
oscillating between -3.9 and +6.2 m/s²; a speed step of 1 rad/s at the motor
(0.0157 m/s) oscillating strongly with P only; Kd = 10 removing the oscillation
(output within 2 ms of the input) without changing the final error; the motor current
below Imax = 132 A. :func:`run_positioning` simulates the same case and sets our numbers
beside those, with the criterion used to call them agreeing.

Every run simulates two parameter sets in one batch: the requested Kd and its
companion (Kd = 0 if a Kd was given, else the thesis's Kd = 10), so that the
statement "Kd = 10 removes the oscillation" is checked on the same reference.

The load: guideway Coulomb friction ``mu m g`` and the nut preload Mpr act as
``sign(v)`` torques (moments model, 3.31 without its ``m a`` term, which the
simulator's inertia Jt of 3.35 already contains), the technological force of the
rapid duty point opposes the motion. The thesis's "total moment 6.6339 N m" (Mst + Md
of table 4.1) is compared with the motor torque our run needs while accelerating.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from feeddrive.cnc.trajectory import Profile, speed_step, trapezoidal
from feeddrive.drive.simresult import SimulationResult
from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA

__all__ = ["Comparison", "PositioningStudy", "run_positioning", "THESIS", "plot_positioning",
           "PLOTS"]

#: what the thesis reports for 4.5 (docs/thesis.md; the thesis, sec. 4.5)
THESIS = {
    "final_positioning_error_um": 0.14314,
    "acceleration_min_m_s2": -3.9,
    "acceleration_max_m_s2": 6.2,
    "total_moment_nm": 6.6339,
    "kd_removing_oscillation": 10.0,
    "step_delay_ms": 2.0,
    "max_current_a": 132.0,
}
#: criteria (documented in the report)
_REL_TOL = 0.2           # acceleration extremes and moments: within 20 %
_STRONG_OSC_PCT = 10.0   # "oscillates strongly": speed overshoot of at least 10 %
_NO_OSC_PCT = 5.0        # "removes the oscillation": speed overshoot below 5 %
#: plot names of the report (figs. 4.5-4.17)
PLOTS = ("position", "velocity", "acceleration", "following_error", "current")


@dataclass(frozen=True, kw_only=True)
class Comparison:
    """One number of the thesis beside ours."""

    quantity: str
    thesis: str
    ours: str
    agree: bool
    criterion: str
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe."""
        return {"quantity": self.quantity, "thesis": self.thesis, "ours": self.ours,
                "agree": self.agree, "criterion": self.criterion, "note": self.note}


@dataclass(frozen=True, kw_only=True, eq=False)
class PositioningStudy:
    """Result of :func:`run_positioning`.

    ``sim`` holds two parameter sets: index 0 is the requested setting, index 1 the
    companion Kd (see the module docstring).
    """

    machine: str
    axis: str
    mode: str
    inputs: dict[str, Any]
    derived: dict[str, Any]
    profile: Profile
    sim: SimulationResult
    kd_values: tuple[float, float]
    speed_metrics: tuple[dict[str, Any], dict[str, Any]]
    drive_torque_nm: float
    comparisons: tuple[Comparison, ...] = field(default=())
    warnings: tuple[str, ...] = field(default=())

    def metrics(self, set_index: int = 0) -> dict[str, Any]:
        """Simulator metrics of one set (JSON-safe)."""
        return self.sim.metrics.for_axis(set_index, 0)

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document's payload."""
        runs = []
        for b in (0, 1):
            runs.append({"kd": self.kd_values[b], "metrics": self.metrics(b),
                         "speed": self.speed_metrics[b]})
        return {
            "study": "positioning", "machine": self.machine, "axis": self.axis,
            "mode": self.mode, "inputs": dict(self.inputs), "derived": dict(self.derived),
            "reference": self.profile.to_dict(),
            "simulation": {k: v for k, v in self.sim.to_dict().items() if k != "runs"},
            "metrics": self.metrics(0), "speed": self.speed_metrics[0],
            "drive_torque_nm": self.drive_torque_nm,
            "kd_comparison": runs,
            "thesis": [c.to_dict() for c in self.comparisons],
            "warnings": list(self.warnings),
        }


def _speed_metrics(sim: SimulationResult, b: int, profile: Profile) -> dict[str, Any]:
    """Speed overshoot, 90 % rise time and speed settling (5 %) after the last speed change."""
    v = sim.velocity_mm_s[b, 0]
    vr = sim.reference_velocity_mm_s[b, 0]
    t = sim.t_s
    if profile.kind == "speed-step":
        k0 = int(np.searchsorted(t, profile.motion_time_s - 1e-12))
        step = float(profile.peak_velocity_mm_s) * np.sign(vr[-1] or 1.0)
    else:  # cruise phase of the move: the speed plateau after acceleration
        k0 = 0
        step = float(np.sign(profile.distance_mm) * profile.peak_velocity_mm_s)
    out: dict[str, Any] = {"speed_overshoot_percent": None, "rise_time_90_ms": None,
                           "speed_settling_5pct_ms": None}
    if step == 0:
        return out
    rel = v[k0:] / step
    out["speed_overshoot_percent"] = float(max(0.0, rel.max() - 1.0) * 100.0)
    if profile.kind == "speed-step":
        above = np.flatnonzero(rel >= 0.9)
        if above.size:
            out["rise_time_90_ms"] = float(above[0] * sim.ts_s * 1e3)
        outside = np.flatnonzero(np.abs(rel - 1.0) > 0.05)
        if outside.size == 0 or outside[-1] < rel.size - 1:
            last = outside[-1] + 1 if outside.size else 0
            out["speed_settling_5pct_ms"] = float(last * sim.ts_s * 1e3)
    return out


def run_positioning(machine: Any, *, axis: str = "x", distance_mm: float = 200.0,
                    kp: float | None = None, kd: float | None = None, kff: float | None = None,
                    speed_step_rad_s: float | None = None, ideal: bool = False,
                    dwell_s: float = 0.3, step_duration_s: float = 0.06, substeps: int = 4,
                    inertia: str = DEFAULT_INERTIA, kd_companion: float | None = None
                    ) -> PositioningStudy:
    """Simulate the fast-positioning study 4.5 (or its speed-step test) on ``machine``.

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
        The preset (rapid feed and acceleration from the axis's ``load``).
    axis : str
        Axis name.
    distance_mm : float
        Move length [mm] (thesis: 200).
    kp, kd, kff : float, optional
        Panel settings (eq. 3.23); default: the preset's.
    speed_step_rad_s : float, optional
        Instead of the move, a speed step of this motor speed [rad/s] (thesis: 1).
    ideal : bool
        Switch every nonlinearity off.
    dwell_s : float
        Standstill simulated after the move [s].
    step_duration_s : float
        Length of the speed-step record [s] (the step comes at 5 ms).
    substeps : int
        Sub-steps per CNC period for friction and the current clamp.
    inertia : {"total", "motor"}
        Inertia of the mechanics (default "total", :mod:`feeddrive.machine.inertia_rule`;
        see :func:`feeddrive.drive.simulate.drives_from_machine`).
    kd_companion : float, optional
        The eq.-3.23 Kd of the companion run beside a Kd = 0 run (default: the thesis's
        Kd = 10 as eq. 3.23 defines it; 10000 is its x1000 reading).

    Returns
    -------
    PositioningStudy

    Raises
    ------
    InputError
        Unknown axis, bad distance or step.
    ComputationError
        The loop diverged.
    """
    from feeddrive.drive.plant import DriveArrays
    from feeddrive.drive.simulate import drives_from_machine, simulate
    from feeddrive.machine import derived, moments, units

    ax = machine.axis(axis)
    distance_mm = float(distance_mm)
    if not math.isfinite(distance_mm):
        raise InputError(f"distance_mm: expected a finite distance, got {distance_mm!r}")
    kd_main = ax.controller.kd if kd is None else float(kd)
    companion = THESIS["kd_removing_oscillation"] if kd_companion is None \
        else float(kd_companion)
    kd_other = 0.0 if kd_main > 0 else companion
    sets = [drives_from_machine(machine, axes=(ax.name,), kp=kp, kd=k, kff=kff,
                                inertia=inertia) for k in (kd_main, kd_other)]
    drives = DriveArrays.stack(sets, labels=[f"kd={kd_main:g}", f"kd={kd_other:g}"])
    ts = machine.cnc.ts_s
    kg = float(drives.kg_m_per_rad[0, 0])
    if speed_step_rad_s is not None:
        step = float(speed_step_rad_s)
        if not math.isfinite(step) or step == 0:
            raise InputError(f"speed_step_rad_s: expected a non-zero speed, got {step!r}")
        profile = speed_step(step * kg * 1000.0, duration_s=step_duration_s, ts_s=ts,
                             step_time_s=0.005)
        mode = "speed-step"
    else:
        if distance_mm == 0:
            raise InputError("distance_mm: expected a non-zero distance, got 0")
        if abs(distance_mm) > ax.load.travel_mm:
            raise InputError(f"distance_mm: {distance_mm:g} mm is longer than the travel of "
                             f"axis {ax.name} ([axes.{ax.name}.load] travel_mm = "
                             f"{ax.load.travel_mm:g} mm)")
        profile = trapezoidal(distance_mm, feed_mm_min=ax.load.rapid_feed_mm_min,
                              accel_mm_s2=ax.load.rapid_accel_m_s2 * 1000.0, ts_s=ts,
                              dwell_s=dwell_s)
        mode = "move"
    sim = simulate(drives, profile.position_mm, velocity_mm_s=profile.velocity_mm_s, ts_s=ts,
                   ideal=ideal, substeps=substeps)
    panel = derived.axis_constants(machine, ax.name, kp=kp, kd=kd_main, kff=kff)
    mo = moments.axis_moments(ax)
    tau = float(drives.tau_s[0, 0])
    kv = float(drives.kv_per_s[0, 0])
    td = float(drives.kd_v_s_per_m[0, 0] / drives.kp_v_per_m[0, 0])
    derived_doc = {
        "kp": panel.kp, "kd": kd_main, "kff": panel.kff, "kv_per_s": kv, "td_s": td,
        "inertia": inertia, "j_kgm2": float(drives.j_kgm2[0, 0]), "tau_s": tau,
        "damping_ratio": derived.damping_ratio(kv, tau, td_s=td),
        "friction_nm": float(drives.friction_nm[0, 0]),
        "blu_um": float(drives.blu_m[0, 0] * 1e6), "ts_s": ts,
        # the smallest speed the encoder sees within one period: one count per period
        "velocity_resolution_mm_s": float(drives.blu_m[0, 0] / ts * 1000.0),
        "velocity_resolution_rad_s": float(drives.blu_m[0, 0] / ts / kg),
        "thesis_total_moment_nm": mo.rapid.total_nm,
        # Kd that would make the linear loop critically damped, (1 + Kv Td) = 2 sqrt(Kv tau)
        "kd_for_critical_damping": units.td_s_to_kd(
            max(0.0, (2.0 * math.sqrt(kv * tau) - 1.0) / kv), kp=panel.kp),
    }
    # mean motor torque over the middle half of the ramp-up, from the momentum balance
    # Kt mean(i) = Jt dw/dt + B mean(w) + friction (exact; the sampled current is the
    # top of the ZOH sawtooth and would overstate it)
    torque = float("nan")
    if mode == "move":
        ta = profile.peak_velocity_mm_s / profile.peak_accel_mm_s2
        k1, k2 = int(0.25 * ta / ts), int(0.75 * ta / ts)
        if k2 > k1:
            w = sim.velocity_mm_s[0, 0] / 1000.0 / kg
            dwdt = abs(w[k2] - w[k1]) / ((k2 - k1) * ts)
            fric = 0.0 if ideal else float(drives.friction_nm[0, 0])
            torque = float(drives.j_kgm2[0, 0] * dwdt + drives.b_nm_s_per_rad[0, 0]
                           * abs(np.mean(w[k1:k2])) + fric)
    speed = (_speed_metrics(sim, 0, profile), _speed_metrics(sim, 1, profile))
    warnings = []
    if mode == "speed-step":
        per_period_um = abs(step) * kg * ts * 1e6
        derived_doc["step_um_per_period"] = per_period_um
        derived_doc["below_velocity_resolution"] = per_period_um < derived_doc["blu_um"]
        if derived_doc["below_velocity_resolution"] and not ideal:
            warnings.append(
                f"the speed step of {abs(step):g} rad/s moves {per_period_um:.3g} µm per CNC "
                f"period, less than one encoder count ({derived_doc['blu_um']:g} µm): the "
                "position loop sees it as a count every "
                f"{derived_doc['blu_um'] / per_period_um:.3g} periods, not as a speed (the "
                f"velocity resolution is {derived_doc['velocity_resolution_rad_s']:.3g} rad/s "
                "at the motor); use a larger step to see the loop's dynamics")
    inputs = {
        "distance_mm": distance_mm if mode == "move" else None,
        "feed_mm_min": ax.load.rapid_feed_mm_min, "accel_m_s2": ax.load.rapid_accel_m_s2,
        "speed_step_rad_s": speed_step_rad_s, "speed_step_mm_s": (
            None if speed_step_rad_s is None else float(speed_step_rad_s) * kg * 1000.0),
        "ideal": bool(ideal), "substeps": substeps,
    }
    study = PositioningStudy(
        machine=machine.name, axis=ax.name, mode=mode, inputs=inputs, derived=derived_doc,
        profile=profile, sim=sim, kd_values=(kd_main, kd_other), speed_metrics=speed,
        drive_torque_nm=torque, warnings=tuple(warnings))
    return _with_comparisons(study)


def _fmt(x: Any, unit: str, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return f"{x:.{digits}g} {unit}".strip()


def _with_comparisons(st: PositioningStudy) -> PositioningStudy:
    """Set our numbers beside the thesis's (criteria in each Comparison)."""
    import dataclasses

    m0 = st.metrics(0)
    comps: list[Comparison] = []
    imax = float(st.sim.metrics.peak_current_a[0, 0])
    blu = st.derived["blu_um"]
    if st.mode == "move":
        fe = m0["final_positioning_error_um"]
        comps.append(Comparison(
            quantity="final positioning error", thesis="0.14314 µm", ours=_fmt(fe, "µm"),
            agree=fe is not None and abs(abs(fe) - THESIS["final_positioning_error_um"]) <= 0.05,
            criterion="|ours| within 0.05 µm of 0.14314 µm",
            note=f"the encoder resolves {blu:g} µm; with friction the axis stops anywhere in "
                 "the dead band |e| <= friction R / (Ka Kt kp)" if not st.inputs["ideal"] else
                 "ideal loop: the error decays to zero; the thesis's value is where its "
                 "record ended"))
        other = st.sim.metrics.final_positioning_error_um[1, 0]
        comps.append(Comparison(
            quantity="final error unchanged by Kd", thesis="0.14314 µm with and without Kd",
            ours=f"{_fmt(fe, 'µm')} (Kd={st.kd_values[0]:g}) vs {_fmt(float(other), 'µm')} "
                 f"(Kd={st.kd_values[1]:g})",
            agree=fe is not None and bool(np.isfinite(other)) and abs(fe - other) <= blu,
            criterion="the two final errors within one BLU"))
        p_set = 0 if st.kd_values[0] == 0 else 1  # the thesis's range is for P only
        mp = st.metrics(p_set)
        lo, hi = mp["acceleration_min_m_s2"], mp["acceleration_max_m_s2"]
        ok = (lo is not None and hi is not None
              and abs(lo - THESIS["acceleration_min_m_s2"]) <= _REL_TOL * 3.9
              and abs(hi - THESIS["acceleration_max_m_s2"]) <= _REL_TOL * 6.2)
        comps.append(Comparison(
            quantity="output acceleration range, P only (Kd = 0)",
            thesis="-3.9 .. +6.2 m/s²", ours=f"{_fmt(lo, '')} .. {_fmt(hi, 'm/s²')}",
            agree=bool(ok), criterion="both extremes within 20 %",
            note="reference profile: +-1.5 m/s²; our acceleration is sampled just after each "
                 "CNC period (where the ZOH step makes it largest)"))
        comps.append(Comparison(
            quantity="motor torque while accelerating", thesis="6.6339 N m (Mst + Md, table 4.1)",
            ours=_fmt(st.drive_torque_nm, "N m"),
            agree=bool(abs(st.drive_torque_nm - THESIS["total_moment_nm"])
                       <= _REL_TOL * THESIS["total_moment_nm"]),
            criterion="within 20 %",
            note="table 4.1 counts the table's inertial force twice (m a in Mst and m (p/2 pi)^2 "
                 "in Jt); the simulator counts it once"))
    else:
        s0, s1 = st.speed_metrics
        kd0, kd1 = st.kd_values
        p_only, with_kd = (s0, s1) if kd0 == 0 else (s1, s0)
        kd_val = kd1 if kd0 == 0 else kd0
        ov_p = p_only["speed_overshoot_percent"]
        ov_d = with_kd["speed_overshoot_percent"]
        comps.append(Comparison(
            quantity="speed step, P only", thesis="very strong oscillation",
            ours=f"overshoot {_fmt(ov_p, '%', 3)}",
            agree=ov_p is not None and ov_p >= _STRONG_OSC_PCT,
            criterion=f"speed overshoot >= {_STRONG_OSC_PCT:g} %"))
        comps.append(Comparison(
            quantity=f"speed step, Kd = {kd_val:g}", thesis="oscillation removed",
            ours=f"overshoot {_fmt(ov_d, '%', 3)}",
            agree=ov_d is not None and ov_d < _NO_OSC_PCT,
            criterion=f"speed overshoot < {_NO_OSC_PCT:g} %",
            note="Kd is converted as 3.23 defines it (Kd*Kc volts per 1 mm of error change in "
                 f"10 ms): derivative time 0.01 s * Kd / Kp = {st.derived['td_s'] * 1e6:.3g} µs"
                 if kd0 else "Kd is converted as 3.23 defines it: derivative time "
                 "0.01 s * Kd / Kp; critical damping needs Kd = "
                 f"{st.derived['kd_for_critical_damping']:.4g}"))
        rise = with_kd["rise_time_90_ms"]
        comps.append(Comparison(
            quantity=f"output delay with Kd = {kd_val:g}", thesis="< 2 ms",
            ours=f"90 % rise {_fmt(rise, 'ms', 3)}",
            agree=rise is not None and rise < THESIS["step_delay_ms"],
            criterion="90 % rise time below 2 ms"))
    comps.append(Comparison(
        quantity="peak motor current", thesis="below Imax = 132 A", ours=_fmt(imax, "A"),
        agree=bool(imax < THESIS["max_current_a"]
                   and not st.sim.metrics.current_limit_reached[0, 0]),
        criterion="peak below 132 A and the clamp never active"))
    return dataclasses.replace(st, comparisons=tuple(comps))


def plot_positioning(study: PositioningStudy, name: str, *, ax: Any = None) -> Any:
    """One of the report's plots (figs. 4.5-4.17): ``name`` in :data:`PLOTS`.

    Both Kd settings are drawn; position, velocity and acceleration also show the
    reference.
    """
    import matplotlib.pyplot as plt

    from feeddrive.drive.simresult import SIGNALS

    if name not in PLOTS:
        raise InputError(f"plot: expected one of {', '.join(PLOTS)}, got {name!r}")
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3.2))
    t = study.sim.t_s
    ref = {"position": study.profile.position_mm, "velocity": study.profile.velocity_mm_s,
           "acceleration": study.profile.acceleration_mm_s2 / 1000.0}.get(name)
    if ref is not None:
        ax.plot(t, ref, color="black", lw=1.0, label="reference")
    for b, kd in enumerate(study.kd_values):
        ax.plot(t, study.sim.signal(name, set_index=b), lw=1.0 if b == 0 else 0.8,
                ls="-" if b == 0 else "--", label=f"output, Kd = {kd:g}")
    attr, unit, label = SIGNALS[name]
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{label} [{unit}]")
    ax.set_title(f"{study.machine}, axis {study.axis}: {label}")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    return ax
