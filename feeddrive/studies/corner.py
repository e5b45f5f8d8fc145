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

Modules
-------
The inputs are :class:`~feeddrive.studies.corner_settings.CornerSettings`, the result
:class:`~feeddrive.studies.corner_result.CornerStudy`; the reference and the closed forms are
in :mod:`feeddrive.studies.corner_reference`, the comparison with the text in
:mod:`feeddrive.studies.corner_thesis`. This module simulates and measures.

References
----------
Thesis sec. 4.7 (figs. 4.34-4.39), sec. 5.5; docs/thesis.md.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.studies.corner_reference import (
    corner_reference,
    first_order_corner_mm,
    sampled_first_order_corner_mm,
)
from feeddrive.studies.corner_result import CornerRun, CornerStudy
from feeddrive.studies.corner_settings import IN_POSITION_PROBE_S, THESIS_SETS, CornerSettings
from feeddrive.studies.readings import panel_for_readings

__all__ = ["corner_study", "oscillation"]


_THRESH_FRACTION = 0.05
_THRESH_MIN_UM = 1e-3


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
    for lab, (kd, kff) in THESIS_SETS.items():      # as printed, under the readings
        kd_eq, kff_eq = panel_for_readings(machine, kd=kd, kff=kff, kd_reading=st.kd_reading,
                                           kff_reading=st.kff_reading)
        sets.append((lab, kd_eq, kff_eq, kd_eq, kff_eq))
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
