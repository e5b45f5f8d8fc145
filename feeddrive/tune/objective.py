"""Tests and objective of ``feeddrive tune``: a batch of controller settings -> measures.

A :class:`TuneProblem` holds the machine's drive constants (X and Y), the sampled
references of the tests (circle, corner) and the limits; :func:`evaluate` simulates a
matrix of settings (one row per parameter set, conventional units, layout
:data:`PARAMS`) with **one** vectorised call of :func:`feeddrive.drive.simulate.simulate` per
test and returns the objective and the constraint measures of every row.

Settings layout (:data:`PARAMS`): ``kv_x, kv_y`` loop gain [1/s], ``td_x, td_y``
derivative time [s], ``ff_x, ff_y`` feed-forward [% of the ideal 1/(K1 Kg)] — the
conventional units of :mod:`feeddrive.machine.units`, converted there to the simulator's SI gains
(the conversions are linear, so one call per axis gives the factor).

Measures (µm)
-------------
circle, objective ``contour`` (or ``corner``)
    max |radial error| over the **last full revolution**: the actual radius about the
    programmed centre minus R (for a circle this is the contour error of
    :func:`feeddrive.contour.error.contour_error`, up to its sign convention). The run is one
    revolution plus the start transient of the slowest loop in the search box
    (``10 / kv_min`` as in :mod:`feeddrive.studies.circle`), so every set is measured
    on the same, settled samples.
circle, objective ``roundness``
    max - min of the radial error over the same samples (peak to valley about the
    programmed centre; the ellipse of unequal gains shows up here, a uniform radius
    loss does not).
program (any objective)
    max |contour error| of the cutting moves (:func:`feeddrive.contour.error.contour_error` to
    the cut elements, with the time hint, as :func:`feeddrive.studies.program.
    simulate_program` measures it) over the samples where a cutting move is executed;
    the program is planned with :func:`feeddrive.cnc.plan.plan_program` and sampled with
    :func:`feeddrive.cnc.reference.sample_plan` (one run, not split in pieces).
corner (any objective)
    ``corner_deviation_um`` of :mod:`feeddrive.studies.corner`: the largest distance of
    the tool to the path S-C-E while it is within L/2 of the corner C (distances to the
    two legs, vectorised). The reference is that study's
    :func:`~feeddrive.studies.corner_reference.corner_reference`.

The objective of a set is the largest measure over the tests (the worst test).

Constraint measures per set: peak motor current (whole run, every test, both axes),
DAC saturation (the command reached the end of the DAC's code range), the largest
|table acceleration| over the measured samples (circle: the last revolution, whose start
is a velocity step no CNC commands; corner: the whole run; program: the cut samples),
and the damping ratio of each axis, ``(1 + Kv Td) / (2 sqrt(Kv tau))``
(:func:`feeddrive.machine.derived.damping_ratio`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.checks import positive
from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA

__all__ = ["PARAMS", "TEST_KINDS", "OBJECTIVES", "TuneTest", "TuneProblem", "build_problem",
           "evaluate", "evaluate_chunk", "corner_deviation_um"]

PARAMS = ("kv_x", "kv_y", "td_x", "td_y", "ff_x", "ff_y")
TEST_KINDS = ("circle", "corner", "program")
OBJECTIVES = ("contour", "roundness", "corner")
AXES = ("x", "y")


@dataclass(frozen=True, kw_only=True)
class TuneTest:
    """One test of the tuning: a circle (radius, feed) or a 90° corner (leg, feed, mode).

    Parameters
    ----------
    kind : {"circle", "corner"}
    feed_mm_min : float
        Programmed feed [mm/min].
    radius_mm : float
        Circle radius [mm] (circle).
    leg_mm : float
        Leg length L [mm] (corner).
    mode : {"exact-stop", "continuous"}
        Corner mode (corner).
    direction : {"ccw", "cw"}
        Circle sense.
    """

    kind: str = "circle"
    feed_mm_min: float = 2000.0
    radius_mm: float = 30.0
    leg_mm: float = 20.0
    mode: str = "exact-stop"
    direction: str = "ccw"
    program_path: str = ""

    def __post_init__(self) -> None:
        if self.kind not in TEST_KINDS:
            raise InputError(f"test: expected one of {', '.join(TEST_KINDS)}, got {self.kind!r}")
        if self.mode not in ("exact-stop", "continuous"):
            raise InputError(f"mode: expected one of exact-stop, continuous, got {self.mode!r}")
        if self.direction not in ("ccw", "cw"):
            raise InputError(f"direction: expected one of ccw, cw, got {self.direction!r}")
        if self.kind == "program" and not self.program_path:
            raise InputError("program: expected the path of a G-code file")
        for name in ("feed_mm_min", "radius_mm", "leg_mm"):
            positive(name, getattr(self, name))

    @property
    def label(self) -> str:
        """Short name, e.g. ``circle R22 F2000``."""
        if self.kind == "circle":
            return f"circle R{self.radius_mm:g} F{self.feed_mm_min:g}"
        if self.kind == "program":
            from pathlib import Path

            return f"program {Path(self.program_path).name}"
        return f"corner L{self.leg_mm:g} F{self.feed_mm_min:g} {self.mode}"

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe."""
        d: dict[str, Any] = {"kind": self.kind, "label": self.label,
                             "feed_mm_min": self.feed_mm_min}
        if self.kind == "circle":
            d.update(radius_mm=self.radius_mm, direction=self.direction)
        elif self.kind == "program":
            d = {"kind": self.kind, "label": self.label, "program": str(self.program_path)}
        else:
            d.update(leg_mm=self.leg_mm, mode=self.mode)
        return d


@dataclass(frozen=True, kw_only=True, eq=False)
class _Reference:
    position_mm: NDArray[np.float64]  # (2, K)
    velocity_mm_s: NDArray[np.float64]  # (2, K)
    measured: NDArray[np.bool_]  # (K,)
    test: TuneTest
    cut_elements: tuple = ()  # program: the cutting moves' elements
    cut_hint: NDArray[np.int64] | None = None  # program: element index of measured samples


@dataclass(frozen=True, kw_only=True, eq=False)
class TuneProblem:
    """Everything :func:`evaluate` needs (picklable, for the process and Dask executors).

    Attributes
    ----------
    base : feeddrive.drive.plant.DriveArrays
        X and Y of the machine (B = 1); gains are replaced per set.
    kp_per_kv, kd_per_td_kp, kff_per_ff : ndarray (2,)
        Linear factors of :mod:`feeddrive.machine.units`: SI kp [V/m] per Kv [1/s], SI kd per
        (Td [s] x SI kp), SI kff [V s/m] per feed-forward %.
    tau_s : ndarray (2,)
        Speed-loop time constant per axis (with the simulated inertia).
    accel_limit_m_s2 : ndarray (2,)
        Acceleration limit per axis (the preset's rapid acceleration).
    objective : str
    ideal : bool
    ts_s : float
    """

    base: Any
    kp_per_kv: NDArray[np.float64]
    kd_per_td_kp: NDArray[np.float64]
    kff_per_ff: NDArray[np.float64]
    tau_s: NDArray[np.float64]
    accel_limit_m_s2: NDArray[np.float64]
    objective: str
    ideal: bool
    ts_s: float
    tests: tuple[TuneTest, ...]
    references: tuple[_Reference, ...] = field(default=())

    @property
    def imax_a(self) -> float:
        """Current limit (the smaller of the two axes) [A]."""
        return float(np.min(self.base.imax_a))

    @property
    def umax_v(self) -> float:
        """DAC full scale [V]."""
        return float(np.min(self.base.umax_v))

    def drives(self, settings: NDArray[np.float64]) -> Any:
        """DriveArrays of the sets (rows of ``settings``, layout :data:`PARAMS`)."""
        s = np.asarray(settings, dtype=float)
        kv, td, ff = s[:, 0:2], s[:, 2:4], s[:, 4:6]
        kp = kv * self.kp_per_kv
        base = self.base
        n = s.shape[0]
        rep = {name: np.broadcast_to(getattr(base, name), (n, 2)) for name in (
            "ka", "kth_v_s_per_rad", "r_ohm", "l_h", "kt_nm_per_a", "ke_v_s_per_rad",
            "j_kgm2", "b_nm_s_per_rad", "kg_m_per_rad", "imax_a", "coulomb_nm", "preload_nm",
            "tech_nm", "blu_m", "dac_bits", "umax_v")}
        from feeddrive.drive.plant import DriveArrays

        return DriveArrays(axes=base.axes, kp_v_per_m=kp, kd_v_s_per_m=td * kp * self.kd_per_td_kp,
                           kff_v_s_per_m=ff * self.kff_per_ff, **rep)

    def damping(self, settings: NDArray[np.float64]) -> NDArray[np.float64]:
        """Damping ratio (n, 2) of every set and axis
        (:func:`feeddrive.machine.derived.damping_ratio`)."""
        from feeddrive.machine import derived

        s = np.asarray(settings, dtype=float)
        f = np.vectorize(lambda kv, tau, td: derived.damping_ratio(kv, tau, td_s=td))
        return f(s[:, 0:2], self.tau_s[None, :], s[:, 2:4]).astype(float)


def build_problem(machine: Any, tests: list[TuneTest] | tuple[TuneTest, ...], *,
                  objective: str = "contour", ideal: bool = False,
                  inertia: str = DEFAULT_INERTIA,
                  kv_min_per_s: float = 10.0,
                  accel_max_m_s2: float | None = None) -> TuneProblem:
    """Drive constants, factors and sampled references of ``tests`` on ``machine``.

    ``kv_min_per_s`` (the lowest Kv of the search) sets the start transient that circle
    runs simulate before their measured revolution. ``accel_max_m_s2`` replaces the
    acceleration limit of both axes (default: each axis's rapid acceleration).
    """
    from feeddrive.drive.simulate import drives_from_machine
    from feeddrive.machine import derived, units

    if objective not in OBJECTIVES:
        raise InputError(f"objective: expected one of {', '.join(OBJECTIVES)}, "
                         f"got {objective!r}")
    if not tests:
        raise InputError("test: expected at least one test (--test circle or corner)")
    base = drives_from_machine(machine, axes=AXES, duty="cutting", inertia=inertia)
    kc = derived.kc_v_per_bit(machine.dac)
    k1 = base.k1_rad_per_v_s[0]
    kg = base.kg_m_per_rad[0]
    kp_per_kv, kff_per_ff = np.empty(2), np.empty(2)
    for i in range(2):
        g = units.conventional_to_gains(kv_per_s=1.0, td_s=0.0, ff_percent=1.0,
                                        k1_rad_per_v_s=float(k1[i]), kg_m_per_rad=float(kg[i]))
        kp_per_kv[i] = g.kp_v_per_m
        kff_per_ff[i] = g.kff_v_per_m_s
    g1 = units.conventional_to_gains(kv_per_s=1.0, td_s=1.0, k1_rad_per_v_s=1.0,
                                     kg_m_per_rad=1.0)
    kd_per = np.full(2, g1.kd_v_per_m_s / g1.kp_v_per_m)
    del kc
    ts = float(machine.cnc.ts_s)
    refs = tuple(_reference(machine, t, ts_s=ts, settle_s=10.0 / float(kv_min_per_s))
                 for t in tests)
    accel = np.array([machine.axis(a).load.rapid_accel_m_s2 if accel_max_m_s2 is None
                      else float(accel_max_m_s2) for a in AXES], dtype=float)
    return TuneProblem(base=base, kp_per_kv=kp_per_kv, kd_per_td_kp=kd_per,
                       kff_per_ff=kff_per_ff, tau_s=np.asarray(base.tau_s[0], dtype=float),
                       accel_limit_m_s2=accel, objective=objective, ideal=bool(ideal),
                       ts_s=ts, tests=tuple(tests), references=refs)


def _reference(machine: Any, test: TuneTest, *, ts_s: float, settle_s: float) -> _Reference:
    if test.kind == "circle":
        from feeddrive.cnc.interpolate import circular_interpolation

        r = test.radius_mm
        v = test.feed_mm_min / 60.0
        step = v * ts_s / r
        n_rev = int(round(2.0 * math.pi / step))
        n_steps = n_rev + int(math.ceil(settle_s / ts_s))
        # the circle study's reference: reference words, tangential velocity for Kff
        ip = circular_interpolation(radius_mm=r, feed_mm_min=test.feed_mm_min, ts_s=ts_s,
                                    method="exact", direction=test.direction, n_steps=n_steps)
        ref = ip.points_mm
        sense = 1.0 if test.direction == "ccw" else -1.0
        th = np.arctan2(ref[:, 1], ref[:, 0])
        vel = v * sense * np.column_stack([-np.sin(th), np.cos(th)])
        vel[0] = 0.0
        measured = np.zeros(ref.shape[0], dtype=bool)
        measured[-n_rev:] = True
        return _Reference(position_mm=ref.T.copy(), velocity_mm_s=vel.T.copy(),
                          measured=measured, test=test)
    if test.kind == "program":
        return _program_reference(machine, test, ts_s=ts_s)
    from feeddrive.studies.corner_reference import corner_reference

    ax = machine.axis("x").load.cutting_accel_m_s2 * 1000.0
    ay = machine.axis("y").load.cutting_accel_m_s2 * 1000.0
    rr = corner_reference(test.mode, leg_mm=test.leg_mm, feed_mm_min=test.feed_mm_min,
                          accel_x_mm_s2=ax, accel_y_mm_s2=ay, ts_s=ts_s)
    extra = int(math.ceil(max(0.02, settle_s) / ts_s))
    pos = np.concatenate([rr["position_mm"], np.repeat(rr["position_mm"][:, -1:], extra, 1)], 1)
    vel = np.concatenate([rr["velocity_mm_s"], np.zeros((2, extra))], 1)
    return _Reference(position_mm=pos, velocity_mm_s=vel,
                      measured=np.ones(pos.shape[1], dtype=bool), test=test)


def _program_reference(machine: Any, test: TuneTest, *, ts_s: float) -> _Reference:
    """A G-code program planned and sampled as ``feeddrive program`` does; the measured
    samples are those of the cutting moves while moving (as in
    :func:`feeddrive.studies.program.simulate_program`)."""
    from feeddrive.cnc.gcode import read_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan

    plan = plan_program(read_gcode(test.program_path), machine)
    r = sample_plan(plan, ts_s=ts_s)
    is_cut = np.array([pm.move.cutting for pm in plan.moves])
    if not is_cut.any():
        raise InputError(f"{test.program_path}: the program has no cutting (G1/G2/G3) moves")
    measured = is_cut[r.segment] & r.moving
    cut_idx = np.flatnonzero(is_cut)
    pos_in_cut = np.cumsum(is_cut) - 1
    return _Reference(position_mm=np.stack([r.x_mm, r.y_mm]),
                      velocity_mm_s=np.stack([r.vx_mm_s, r.vy_mm_s]), measured=measured,
                      test=test, cut_elements=tuple(plan.moves[i].move.segment for i in cut_idx),
                      cut_hint=pos_in_cut[r.segment[measured]])


def program_contour_um(position_mm: NDArray[np.float64], ref: _Reference) -> NDArray[np.float64]:
    """Max |contour error| [µm] of each set (rows of (n, 2, K)) on the cut samples."""
    from feeddrive.contour.error import contour_error

    out = np.empty(position_mm.shape[0])
    for b in range(position_mm.shape[0]):
        pts = position_mm[b][:, ref.measured].T
        ce = contour_error(pts, list(ref.cut_elements), segment=ref.cut_hint, window=2)
        out[b] = np.max(np.abs(ce.error_um))
    return out


def corner_deviation_um(position_mm: NDArray[np.float64], leg_mm: float) -> NDArray[np.float64]:
    """Largest distance [µm] to the path (0,0)-(L,0)-(L,L) within L/2 of the corner.

    ``position_mm``: (..., 2, K) -> (...). The definition of ``corner_deviation_um`` of
    :mod:`feeddrive.studies.corner`.
    """
    x = position_mm[..., 0, :]
    y = position_mm[..., 1, :]
    leg = float(leg_mm)
    d1 = np.hypot(x - np.clip(x, 0.0, leg), y)
    d2 = np.hypot(x - leg, y - np.clip(y, 0.0, leg))
    d = np.minimum(d1, d2)
    zone = np.hypot(x - leg, y) <= leg / 2.0
    return np.max(np.where(zone, d, 0.0), axis=-1) * 1000.0


def evaluate(problem: TuneProblem, settings: NDArray[np.float64]) -> dict[str, NDArray]:
    """Simulate the sets (rows of ``settings``) on every test; one batch call per test.

    Returns
    -------
    dict
        ``objective_um`` (n,), ``per_test_um`` (n, T), ``peak_current_a`` (n, 2),
        ``current_limited`` (n,) bool, ``dac_saturated`` (n,) bool, ``accel_m_s2``
        (n, 2), ``damping_ratio`` (n, 2), ``diverged`` (n,) bool.
    """
    from feeddrive.drive.simulate import simulate

    s = np.atleast_2d(np.asarray(settings, dtype=float))
    if s.shape[1] != len(PARAMS):
        raise InputError(f"settings: expected {len(PARAMS)} columns ({', '.join(PARAMS)}), "
                         f"got {s.shape[1]}")
    n = s.shape[0]
    drives = problem.drives(s)
    per_test = np.empty((n, len(problem.references)))
    peak = np.zeros((n, 2))
    accel = np.zeros((n, 2))
    limited = np.zeros(n, dtype=bool)
    saturated = np.zeros(n, dtype=bool)
    diverged = np.zeros(n, dtype=bool)
    umax = problem.base.umax_v[0]
    u_sat = umax * (1.0 - 2.0 ** -(problem.base.dac_bits[0] - 1)) - 1e-12
    for j, ref in enumerate(problem.references):
        # every engine does the same floating-point operations per channel whatever the
        # chunking (channels are independent); "auto" is the compiled one for L = 0
        res = simulate(drives, ref.position_mm, velocity_mm_s=ref.velocity_mm_s,
                       ts_s=problem.ts_s, ideal=problem.ideal, on_diverge="mark")
        pos = res.position_mm
        meas = ref.measured
        if ref.test.kind == "circle":
            rad = (np.hypot(pos[:, 0, meas], pos[:, 1, meas]) - ref.test.radius_mm) * 1000.0
            if problem.objective == "roundness":
                per_test[:, j] = rad.max(axis=-1) - rad.min(axis=-1)
            else:
                per_test[:, j] = np.abs(rad).max(axis=-1)
        elif ref.test.kind == "program":
            per_test[:, j] = program_contour_um(pos, ref)
        else:
            per_test[:, j] = corner_deviation_um(pos, ref.test.leg_mm)
        peak = np.maximum(peak, np.nan_to_num(res.metrics.peak_current_a, nan=np.inf))
        limited |= res.metrics.current_limit_reached.any(axis=1)
        cmd = np.abs(res.command_v).max(axis=-1)
        saturated |= (cmd >= u_sat).any(axis=1)
        accel = np.maximum(accel, np.abs(res.acceleration_m_s2[..., meas]).max(axis=-1))
        diverged |= res.diverged.any(axis=1)
    per_test[diverged] = np.inf
    return {"objective_um": per_test.max(axis=1), "per_test_um": per_test,
            "peak_current_a": peak, "current_limited": limited, "dac_saturated": saturated,
            "accel_m_s2": accel, "damping_ratio": problem.damping(s), "diverged": diverged}


def evaluate_chunk(job: tuple[TuneProblem, NDArray[np.float64]]) -> dict[str, NDArray]:
    """:func:`evaluate` of one ``(problem, settings)`` chunk (the executors' unit of work)."""
    problem, settings = job
    return evaluate(problem, settings)
