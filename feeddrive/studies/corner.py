"""90° corner study (thesis sec. 4.7, figs. 4.34-4.39): two sequential moves.

Geometry
--------
Start ``S = (0, 0)``, corner ``C = (L, 0)``, end ``E = (L, L)``, ``L = leg_mm``: the
first block moves X along +x, the second moves Y along +y (a left turn). The tool
path is the same for an outer and an inner corner; only the side of the material
differs: ``outer`` — the part's material lies inside the turn (left of travel, a convex
corner of the part); ``inner`` — outside the turn (right of travel, a concave corner).

Reference (what the CNC commands, sampled at ``t_k = k Ts``)
------------------------------------------------------------
``exact-stop`` (G61, the thesis's fig. 4.35)
    Each block is its own trapezoidal feed profile (:func:`feeddrive.cnc.trajectory.
    trapezoidal`: feed F, acceleration ``a`` = the moving axis's cutting acceleration of
    the preset, 0.25 m/s² on the ST-X48), decelerating to zero at the corner. The
    second block starts on the first CNC period at or after the first block's reference
    has stopped ("the movement for the Y axis starts immediately after the X axis
    finishes"); no in-position wait. With ``in_position_um`` (a Fanuc G61 in-position
    check) it starts at the first sample with both axes within that band, per
    controller set (``in_position_wait_s`` in each run).
``continuous`` (G64 without look-ahead)
    One trapezoidal feed profile along the whole polyline (length 2L, acceleration the
    smaller of the two axes'); at the corner the feed keeps its value and only the
    direction of the velocity changes, within one period: X's reference velocity steps
    from v_c to 0 and Y's from 0 to v_c (no corner slow-down).
``accel_mm_s2 = inf``
    Feed steps instead of ramps (the feed jumps to F at the start and to 0 at the end):
    the closed-form case below.
The reference velocity (for Kff) is the profile's exact velocity.

Measures (JSON keys; µm unless named otherwise)
------------------------------------------------
``contour error``
    :func:`feeddrive.contour.error.contour_error` to the polyline S-C-E, ``left`` convention:
    ``+`` inside the turn (the tool cuts the corner), ``-`` outside (it bulges beyond
    the corner).
corner zone
    The samples where the tool is within ``L/2`` of C (statistics below use only these).
``corner_deviation_um``
    Largest |contour error| in the zone; ``corner_cut_um`` the largest value inside the
    turn (>= 0), ``overshoot_um`` the largest travel of X beyond the line of the second
    segment (``x - L``, >= 0: to the outside of the turn).
``oscillation_count``
    Sign reversals of the contour error in the zone, counted with hysteresis: the error
    must go from above ``+h`` to below ``-h`` (or back), ``h =
    oscillation_threshold_um = max(5 % of corner_deviation_um, 0.001 µm)``.
    ``oscillation_peaks_um`` the alternating peaks (signed, first 8);
    ``oscillation_amplitude_um`` the largest |peak| after the first reversal (0 when
    there is none).
``axis_deviation_um``
    The contour error split by the element it is measured to: samples nearest to the
    first segment measure Y's deviation (the distance to the line y = 0), samples
    nearest to the second segment X's (distance to x = L). Per axis ``max_abs`` and
    ``extreme`` (the signed value of largest magnitude) in the **material** convention
    (``+`` away from the material: the part keeps material, the thesis's "undercut";
    ``-`` into the material: "overcut"), and ``sense`` ("undercut"/"overcut"/"none").
``following_error_um`` (``x_max``, ``y_max``), ``peak_current_a`` (``x``, ``y``),
``end_overshoot_um`` (Y beyond the end point E), ``imax_a``, ``current_limit_reached``.

Closed form (``closed_form``)
-----------------------------
First-order axes ``x' = Kv (r - x)`` in continuous mode at constant speed v, corner at
t = 0 (steady lag ``c = v/Kv`` before it): ``x - L = -c e^{-Kv t}``,
``y = v t - c (1 - e^{-Kv t})``. A point inside the turn is at distance ``y`` from the
first segment and ``|x - L|`` from the second, so the contour error is
``min(c e^{-u}, c (u - 1 + e^{-u}))``, ``u = Kv t``: the first grows, the second
decays, they meet at ``u = 1``: **max contour error = v / (e Kv)**, reached on the
bisector. Unequal gains: the crossing is found by bisection. The sampled loop with a
pure-integrator plant (tau -> 0) and the corner on a sample is the same with
``e^{-Kv t}`` replaced by ``p^k``, ``p = 1 - Kv Ts``: max over k of
``min(c p^k, v Ts k - c + c p^k)`` (exact for the simulator's samples). Also given:
the damping ratio ``1 / (2 sqrt(Kv tau))`` of the P loop with the first-order speed loop.

Every run also simulates the thesis's four controller settings (Kd, Kff) = (0, 0),
(10, 0), (10, 0.1), (10, 0.08) with the requested Kp in the same batch (``sweep``).

References
----------
Thesis sec. 4.7 (figs. 4.34-4.39), sec. 5.5; THESIS.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.checks import nonnegative, positive
from feeddrive.errors import InputError
from feeddrive.studies.corner_reference import (
    MODES,
    corner_reference,
    first_order_corner_mm,
    sampled_first_order_corner_mm,
)

__all__ = ["MODES", "CORNERS", "THESIS_SETS", "CornerSettings", "CornerRun", "CornerStudy",
           "corner_study", "corner_reference", "oscillation", "first_order_corner_mm",
           "sampled_first_order_corner_mm"]

CORNERS = ("outer", "inner")
INERTIAS = ("motor", "total")
#: the thesis's corner settings (sec. 4.7 / 5.5): label -> (kd, kff)
THESIS_SETS = {"kd0_kff0": (0.0, 0.0), "kd10_kff0": (10.0, 0.0),
               "kd10_kff0.1": (10.0, 0.1), "kd10_kff0.08": (10.0, 0.08)}
THESIS_KP = 20480.0
THESIS_FEED = 15000.0
_THRESH_FRACTION = 0.05
_THRESH_MIN_UM = 1e-3
#: the standstill at the corner of the first pass that finds the in-position waits [s]
IN_POSITION_PROBE_S = 2.0


@dataclass(frozen=True, kw_only=True)
class CornerSettings:
    """Inputs of the corner study.

    Parameters
    ----------
    feed_mm_min : float
        Programmed feed F [mm/min] (thesis: 15000).
    kp, kpy : float, optional
        Panel Kp [bit/mm] of X and Y (``kpy`` default ``kp``; ``kp`` default: preset).
    kd, kff : float, optional
        Panel Kd and Kff of both axes (default: preset).
    corner : {"outer", "inner"}
        Side of the material (module docstring).
    mode : {"exact-stop", "continuous", "both"}
    leg_mm : float
        Length L of each leg [mm].
    accel_mm_s2 : float, optional
        Path acceleration [mm/s²]; None: the preset's cutting acceleration; ``inf``:
        feed steps.
    ideal : bool
        Linear loop (no quantisation, saturation, current limit, friction).
    inertia : {"motor", "total"}
        Inertia of the speed loop (as in the circle study; "motor": tau = 3.0 ms).
    dwell_s : float, optional
        Standstill simulated after the end (default ``max(0.02, 10 / min Kv)``).
    in_position_um : float, optional
        Exact stop with an in-position check (Fanuc G61): the second block starts when
        both axes are within this band [µm], found per controller set by a first
        simulation with a probe standstill (:data:`IN_POSITION_PROBE_S`) at the corner.
        None (default): the thesis's reading, the second block starts when the first
        block's reference has stopped.
    """

    feed_mm_min: float = THESIS_FEED
    kp: float | None = None
    kpy: float | None = None
    kd: float | None = None
    kff: float | None = None
    corner: str = "outer"
    mode: str = "exact-stop"
    leg_mm: float = 20.0
    accel_mm_s2: float | None = None
    ideal: bool = False
    inertia: str = "motor"
    dwell_s: float | None = None
    in_position_um: float | None = None

    def __post_init__(self) -> None:
        for name, valid in (("corner", CORNERS), ("mode", MODES), ("inertia", INERTIAS)):
            if getattr(self, name) not in valid:
                raise InputError(f"{name}: expected one of {', '.join(valid)}, got "
                                 f"{getattr(self, name)!r}")
        for name in ("feed_mm_min", "leg_mm"):
            positive(name, getattr(self, name))
        for name in ("kp", "kpy"):
            positive(name, getattr(self, name), optional=True)
        for name in ("kd", "kff"):
            nonnegative(name, getattr(self, name), optional=True)
        a = self.accel_mm_s2
        if a is not None and not (a > 0 and not math.isnan(a)):
            raise InputError(f"accel_mm_s2: must be > 0 (or inf for feed steps), got {a!r}")
        nonnegative("dwell_s", self.dwell_s, optional=True)
        positive("in_position_um", self.in_position_um, optional=True)

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes simulated."""
        return ("exact-stop", "continuous") if self.mode == "both" else (self.mode,)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe (an infinite acceleration as the string "inf")."""
        out = {k: getattr(self, k) for k in (
            "feed_mm_min", "kp", "kpy", "kd", "kff", "corner", "mode", "leg_mm",
            "accel_mm_s2", "ideal", "inertia", "dwell_s", "in_position_um")}
        if out["accel_mm_s2"] is not None and math.isinf(out["accel_mm_s2"]):
            out["accel_mm_s2"] = "inf"
        return out


# ------------------------------------------------------------------ measures
def oscillation(error_um: NDArray[np.float64], *, threshold_um: float) -> dict[str, Any]:
    """Sign reversals (with hysteresis ``threshold_um``) and alternating peaks of a signal.

    Returns ``count``, ``peaks_um`` (signed, the extreme of each excursion beyond the
    threshold, first 8) and ``amplitude_um`` (largest |peak| after the first reversal).
    """
    e = np.asarray(error_um, dtype=float)
    h = float(threshold_um)
    state = np.where(e > h, 1, np.where(e < -h, -1, 0))
    idx = np.flatnonzero(state)
    peaks: list[float] = []
    if idx.size:
        states = state[idx]
        # runs of equal state among the samples outside the band = excursions
        cut = np.flatnonzero(np.diff(states)) + 1
        for run in np.split(np.arange(idx.size), cut):
            vals = e[idx[run]]
            peaks.append(float(vals[np.argmax(np.abs(vals))]))
    count = max(len(peaks) - 1, 0)
    amp = max((abs(p) for p in peaks[1:]), default=0.0)
    return {"count": count, "peaks_um": peaks[:8], "amplitude_um": float(amp)}


def _sense(value: float) -> str:
    return "none" if value == 0 else ("undercut" if value > 0 else "overcut")


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerRun:
    """One simulated set of one mode (signals of shape (K,) or (K, 2))."""

    mode: str
    label: str
    kd: float
    kff: float
    t_s: NDArray[np.float64]
    corner_time_s: float
    reference_mm: NDArray[np.float64]
    position_mm: NDArray[np.float64]
    velocity_mm_s: NDArray[np.float64]
    reference_velocity_mm_s: NDArray[np.float64]
    following_error_um: NDArray[np.float64]
    current_a: NDArray[np.float64]
    contour_error_um: NDArray[np.float64]
    element: NDArray[np.int64]
    segment: NDArray[np.int64]
    zone: NDArray[np.bool_]
    summary: dict[str, Any] = field(default_factory=dict)


def _measure(run_kw: dict[str, Any], *, leg: float, corner: str, metrics: dict[str, Any],
             corner_speed: float) -> dict[str, Any]:
    pos, ce, el, zone = (run_kw["position_mm"], run_kw["contour_error_um"],
                         run_kw["element"], run_kw["zone"])
    ez = ce[zone]
    dev = float(np.max(np.abs(ez))) if ez.size else 0.0
    h = max(_THRESH_FRACTION * dev, _THRESH_MIN_UM)
    osc = oscillation(ez, threshold_um=h)
    from feeddrive.contour.loops import material_sign

    # the path turns left: an outer corner has the material on the left (inside the turn)
    mat = material_sign("left" if corner == "outer" else "right")
    axis_dev = {}
    for axis, element in (("x", 1), ("y", 0)):
        sel = zone & (el == element)
        vals = ce[sel] * mat
        if vals.size:
            ext = float(vals[np.argmax(np.abs(vals))]) + 0.0
        else:
            ext = 0.0
        axis_dev[axis] = {"max_abs": abs(ext), "extreme": ext, "sense": _sense(ext)}
    fe = run_kw["following_error_um"]
    return {
        "mode": run_kw["mode"], "label": run_kw["label"], "kd": run_kw["kd"],
        "kff": run_kw["kff"],
        "corner_deviation_um": dev,
        "corner_cut_um": float(max(ez.max(), 0.0)) if ez.size else 0.0,
        "overshoot_um": float(max(np.max(pos[zone, 0] - leg) * 1000.0, 0.0))
        if ez.size else 0.0,
        "oscillation_count": osc["count"], "oscillation_amplitude_um": osc["amplitude_um"],
        "oscillation_peaks_um": osc["peaks_um"], "oscillation_threshold_um": h,
        "axis_deviation_um": axis_dev,
        "following_error_um": {"x_max": float(np.max(np.abs(fe[:, 0]))),
                               "y_max": float(np.max(np.abs(fe[:, 1])))},
        "peak_current_a": {"x": float(metrics["peak"][0]), "y": float(metrics["peak"][1])},
        "current_limit_reached": bool(np.any(metrics["limited"])),
        "end_overshoot_um": float(metrics["overshoot"][1]),
        "corner_time_s": run_kw["corner_time_s"],
        "corner_speed_mm_s": corner_speed,
    }


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerStudy:
    """Result of :func:`corner_study`: the runs and the summary document."""

    settings: CornerSettings
    machine: str
    leg_mm: float
    imax_a: float
    runs: tuple[CornerRun, ...]
    summary: dict[str, Any] = field(default_factory=dict)

    def run(self, mode: str | None = None, label: str = "requested") -> CornerRun:
        """The run of ``mode`` (default: the first simulated) and set ``label``."""
        mode = mode or self.settings.modes[0]
        for r in self.runs:
            if r.mode == mode and r.label == label:
                return r
        raise InputError(f"run: no run {mode!r}/{label!r}; have "
                         f"{', '.join(sorted({r.mode + '/' + r.label for r in self.runs}))}")

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (without the envelope)."""
        return dict(self.summary)

    def predicted(self, mode: str | None = None):  # noqa: ANN201 - PredictedContour
        """The requested run of ``mode`` as a :class:`metro.io.predicted.PredictedContour`
        (every sample cut: the two moves from rest to rest are the corner test)."""
        from metro.io.predicted import PredictedContour

        r = self.run(mode)
        return PredictedContour(t_s=r.t_s, x_ref_mm=r.reference_mm[:, 0],
                                y_ref_mm=r.reference_mm[:, 1], x_mm=r.position_mm[:, 0],
                                y_mm=r.position_mm[:, 1], segment=r.segment,
                                contour_error_um=r.contour_error_um,
                                cut=np.ones(r.t_s.size, dtype=bool))


def _key(mode: str) -> str:
    return mode.replace("-", "_")


# ------------------------------------------------------------------ the study
def corner_study(machine: Any, settings: CornerSettings | None = None, *,
                 progress: bool = False) -> CornerStudy:
    """Simulate the corner study on ``machine`` (a :mod:`feeddrive.machine.params` preset).

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
    settings : CornerSettings, optional
    progress : bool
        tqdm progress bar on stderr for the simulation.

    Returns
    -------
    CornerStudy

    Raises
    ------
    InputError
        Bad settings.
    ComputationError
        The loop diverged.

    Example
    -------
    >>> from feeddrive.machine.params import load_machine
    >>> s = corner_study(load_machine("mazak-stx48"), CornerSettings(kp=20480, ideal=True))
    >>> r = s.to_dict()["runs"]["exact_stop"]
    >>> round(r["corner_deviation_um"], 2), r["oscillation_count"]
    (1.56, 2)
    """
    from feeddrive.cnc.path import Line
    from feeddrive.drive.plant import DriveArrays
    from feeddrive.drive.simulate import drives_from_machine, simulate
    from feeddrive.machine import derived, units
    from feeddrive.studies.corner_thesis import thesis_comparison

    st = settings or CornerSettings()
    ts = float(machine.cnc.ts_s)
    leg = float(st.leg_mm)
    kpy = st.kpy if st.kpy is not None else st.kp
    kp_map = None if st.kp is None and kpy is None else {
        "x": st.kp if st.kp is not None else machine.axis("x").controller.kp,
        "y": kpy if kpy is not None else machine.axis("y").controller.kp}
    kd_req = st.kd if st.kd is not None else machine.axis("x").controller.kd
    kff_req = st.kff if st.kff is not None else machine.axis("x").controller.kff
    sets = [("requested", st.kd, st.kff, kd_req, kff_req)]
    sets += [(lab, kd, kff, kd, kff) for lab, (kd, kff) in THESIS_SETS.items()]
    drives = DriveArrays.stack([
        drives_from_machine(machine, axes=("x", "y"), kp=kp_map, kd=kd, kff=kff,
                            duty="cutting", inertia=st.inertia) for _, kd, kff, _, _ in sets])
    kv = drives.kv_per_s[0]
    tau = drives.tau_s[0]
    if st.accel_mm_s2 is None:
        ax_mm = machine.axis("x").load.cutting_accel_m_s2 * 1000.0
        ay_mm = machine.axis("y").load.cutting_accel_m_s2 * 1000.0
    else:
        ax_mm = ay_mm = float(st.accel_mm_s2)
    nset = len(sets)

    def reference(mode: str, wait: int = 0) -> dict[str, Any]:
        return corner_reference(mode, leg_mm=leg, feed_mm_min=st.feed_mm_min,
                                accel_x_mm_s2=ax_mm, accel_y_mm_s2=ay_mm, ts_s=ts,
                                wait_samples=wait)

    # refs[mode][set]: one reference per controller set (they differ only by the
    # in-position wait of the exact stop)
    waits = [0] * nset
    if st.in_position_um is not None and "exact-stop" in st.modes:
        waits = _in_position_waits(drives, reference, st, ts)
    refs = {m: [reference(m, waits[i] if m == "exact-stop" else 0) for i in range(nset)]
            for m in st.modes}
    dwell = st.dwell_s if st.dwell_s is not None else max(0.02, 10.0 / float(np.min(kv)))
    k_n = max(r["position_mm"].shape[1] for rs in refs.values() for r in rs) \
        + int(math.ceil(dwell / ts))

    def padded(arr: NDArray, hold: bool) -> NDArray:
        extra = k_n - arr.shape[-1]
        tail = np.repeat(arr[..., -1:], extra, axis=-1) if hold else np.zeros(
            arr.shape[:-1] + (extra,))
        return np.concatenate([arr, tail], axis=-1)

    ref_all = np.concatenate([np.stack([padded(r["position_mm"], True) for r in refs[m]])
                              for m in st.modes])
    vel_all = np.concatenate([np.stack([padded(r["velocity_mm_s"], False) for r in refs[m]])
                              for m in st.modes])
    big = DriveArrays.stack([drives] * len(st.modes))
    res = simulate(big, ref_all, ts_s=ts, velocity_mm_s=vel_all, ideal=st.ideal,
                   progress=progress)
    path = [Line(start_mm=(0.0, 0.0), end_mm=(leg, 0.0)),
            Line(start_mm=(leg, 0.0), end_mm=(leg, leg))]
    t = res.t_s
    runs = []
    docs: dict[str, dict[str, Any]] = {}
    for mi, mode in enumerate(st.modes):
        for si, (label, _, _, kd_v, kff_v) in enumerate(sets):
            ref = refs[mode][si]
            seg = padded(ref["segment"].astype(float), True).astype(np.int64)
            kc = ref["corner_index"]
            b = mi * nset + si
            pos = res.position_mm[b].T.copy()
            ce_um, element = _corner_contour_error(pos, path, leg)
            zone = np.hypot(pos[:, 0] - leg, pos[:, 1]) <= leg / 2.0
            kw = {"mode": mode, "label": label, "kd": float(kd_v), "kff": float(kff_v),
                  "t_s": t, "corner_time_s": float(kc * ts),
                  "reference_mm": res.reference_mm[b].T.copy(), "position_mm": pos,
                  "velocity_mm_s": res.velocity_mm_s[b].T.copy(),
                  "reference_velocity_mm_s": res.reference_velocity_mm_s[b].T.copy(),
                  "following_error_um": res.following_error_um[b].T.copy(),
                  "current_a": res.current_a[b].T.copy(), "contour_error_um": ce_um,
                  "element": element, "segment": seg, "zone": zone}
            summ = _measure(kw, leg=leg, corner=st.corner, corner_speed=ref[
                "corner_speed_mm_s"], metrics={
                    "peak": res.metrics.peak_current_a[b],
                    "limited": res.metrics.current_limit_reached[b],
                    "overshoot": res.metrics.overshoot_um[b]})
            summ["in_position_wait_s"] = (waits[si] * ts if mode == "exact-stop"
                                          and st.in_position_um is not None else None)
            runs.append(CornerRun(summary=summ, **kw))
            docs.setdefault(_key(mode), {"requested": None, "sweep": []})
            if label == "requested":
                docs[_key(mode)]["requested"] = summ
            else:
                docs[_key(mode)]["sweep"].append(summ)

    v = st.feed_mm_min / 60.0
    kc_bit = derived.kc_v_per_bit(machine.dac)
    k1 = [float(x) for x in drives.k1_rad_per_v_s[0]]
    kg = [float(x) for x in drives.kg_m_per_rad[0]]
    kp_panel = [kp_map["x"] if kp_map else machine.axis("x").controller.kp,
                kp_map["y"] if kp_map else machine.axis("y").controller.kp]
    per_kff = [units.kff_to_ff_percent(1.0, kc_v_per_bit=kc_bit, umax_v=machine.dac.umax_v,
                                       fmax_mm_min=machine.cnc.fmax_mm_min,
                                       k1_rad_per_v_s=k1[i], kg_m_per_rad=kg[i])
               for i in range(2)]
    controller = {
        "kp": {"x": kp_panel[0], "y": kp_panel[1]}, "kd": float(kd_req), "kff": float(kff_req),
        "td_s": {a: units.kd_to_td_s(kd_req, kp=kp_panel[i]) for i, a in enumerate("xy")},
        "ff_percent": {a: kff_req * per_kff[i] for i, a in enumerate("xy")},
        "ff_percent_per_kff": {a: per_kff[i] for i, a in enumerate("xy")},
    }
    v_cont = refs["continuous"][0]["corner_speed_mm_s"] if "continuous" in refs else v
    closed = {
        "steady_lag_um": {"x": v / float(kv[0]) * 1000.0, "y": v / float(kv[1]) * 1000.0},
        "corner_speed_mm_s": v_cont,
        "first_order_corner_um": first_order_corner_mm(v_cont, kv[0], kv[1]) * 1000.0,
        "sampled_first_order_corner_um": sampled_first_order_corner_mm(
            v_cont, kv[0], kv[1], ts) * 1000.0,
        "damping_ratio": {a: float(1.0 / (2.0 * math.sqrt(kv[i] * tau[i])))
                          for i, a in enumerate("xy")},
        "natural_frequency_hz": {a: float(math.sqrt(kv[i] / tau[i]) / (2 * math.pi))
                                 for i, a in enumerate("xy")},
    }
    summary: dict[str, Any] = {
        "machine": machine.name, "settings": st.to_dict(), "mode": st.mode,
        "corner": st.corner, "leg_mm": leg,
        "accel_mm_s2": {"x": _finite_or_str(ax_mm), "y": _finite_or_str(ay_mm)},
        "runs": {k: d["requested"] for k, d in docs.items()},
        "sweep": {k: d["sweep"] for k, d in docs.items()},
        "controller": controller,
        "kv_per_s": {"x": float(kv[0]), "y": float(kv[1])},
        "tau_s": {"x": float(tau[0]), "y": float(tau[1])},
        "ts_s": ts, "imax_a": float(drives.imax_a[0, 0]), "n_samples": int(t.size),
        "nonlinear": res.nonlinear.to_dict(), "closed_form": closed,
    }
    summary["thesis"] = thesis_comparison(summary, st)
    return CornerStudy(settings=st, machine=machine.name, leg_mm=leg,
                       imax_a=float(drives.imax_a[0, 0]), runs=tuple(runs), summary=summary)


def _in_position_waits(drives: Any, reference: Any, st: CornerSettings,
                       ts: float) -> list[int]:
    """Periods each controller set waits at the exact-stop corner until both axes are
    within ``st.in_position_um`` (first pass, probe standstill at the corner)."""
    from feeddrive.cnc.in_position import first_in_band
    from feeddrive.drive.simulate import simulate
    from feeddrive.errors import ComputationError

    n_probe = int(math.ceil(IN_POSITION_PROBE_S / ts))
    probe = reference("exact-stop", n_probe)
    k1 = probe["corner_index"] - n_probe       # the first block's reference has stopped
    res = simulate(drives, probe["position_mm"], ts_s=ts, velocity_mm_s=probe["velocity_mm_s"],
                   ideal=st.ideal)
    out = []
    for b in range(res.following_error_um.shape[0]):
        first = first_in_band(res.following_error_um[b, :, k1:k1 + n_probe + 1],
                              st.in_position_um)
        if first is None:
            fe = res.following_error_um[b, :, k1 + n_probe]
            raise ComputationError(
                f"in_position_um: the band {st.in_position_um:g} µm is not reached within "
                f"{IN_POSITION_PROBE_S:g} s at the corner: X stops {abs(fe[0]):.1f} µm, Y "
                f"{abs(fe[1]):.1f} µm off (the dead band of the P loop with friction)")
        out.append(first)
    return out


def _corner_contour_error(pos: NDArray[np.float64], path: list, leg: float
                          ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Contour error [µm] and element, with the corner's exterior wedge resolved.

    A point beyond the corner (``x >= L``, ``y <= 0``) is nearest to the vertex and lies
    outside the turn; :func:`feeddrive.contour.error.contour_error` takes its side from the
    first leg's extension, which is undecided (+0) exactly on it (an ideal run where Y
    has not moved yet). Such points get ``-|P - C|`` and are attributed to X (the axis
    that travelled past the corner).
    """
    from feeddrive.contour.error import contour_error

    ce = contour_error(pos, path)
    err = ce.error_um.copy()
    element = ce.element.copy()
    wedge = (pos[:, 0] >= leg) & (pos[:, 1] <= 0.0)
    err[wedge] = -np.hypot(pos[wedge, 0] - leg, pos[wedge, 1]) * 1000.0
    element[wedge] = 1
    return err + 0.0, element


def _finite_or_str(x: float) -> float | str:
    return "inf" if math.isinf(x) else float(x)
