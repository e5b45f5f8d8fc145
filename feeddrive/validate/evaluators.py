"""The evaluators of the thesis's claims (:mod:`feeddrive.validate.claims`).

:data:`EVALUATORS` maps each claim id of ``data/thesis/simulation-claims.csv`` to a function
of (study results, machine) returning (ours, unit, agrees, reason): the positioning and speed
step (sec. 4.5), the interpolator, the circle (4.6), the corner (4.7) and the experiments
(5.4-5.6). :data:`KP_2000` and :data:`KP_15000` are the Kp of the thesis's cases.

Criteria: "about X" agrees within +-30 %; "under / over X" is the inequality;
"removes the oscillation" is judged by the study's own measure (speed overshoot below
5 % for the speed step, fewer than 2 sign reversals of the contour error for the corner).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, THESIS_ASSUMPTION, THESIS_INERTIA
from feeddrive.validate.kff_claims import corner_kff, corner_kff_contour
from feeddrive.validate.tables import dead_band_um, kpy_quotas, quota_deviations_um

__all__ = ["EVALUATORS", "KP_2000", "KP_15000", "Result"]

KP_2000 = 2730.7
KP_15000 = 20480.0
_ABOUT = 0.3


# ------------------------------------------------------------------ evaluators
# each returns (ours, unit, ok, reason); the CSV row gives quantity, thesis, source
Result = tuple[Any, str, bool, str]


def _about(ours: float, thesis: float) -> bool:
    return abs(ours - thesis) <= _ABOUT * abs(thesis)


def _cmp(study: Any, prefix: str) -> Any:
    for c in study.comparisons:
        if c.quantity.startswith(prefix):
            return c
    raise InputError(f"positioning study: no comparison {prefix!r}")


def _td_note(machine: Any, kd: float, kp: float, s: dict | None = None) -> str:
    """Kd as the text prints it, read as the studies ``s`` read it (``s["readings"]``)."""
    from feeddrive.machine import derived
    from feeddrive.machine.units import kd_for_reading

    reading = (s or {}).get("readings", {}).get("kd", "eq-3.23")
    kd_eq = kd_for_reading(kd, reading=reading)
    zeta = {j: [derived.axis_constants(machine, "x", kp=kp, kd=k, kff=0.0,
                                       inertia=j).damping_ratio for k in (0.0, kd_eq)]
            for j in (DEFAULT_INERTIA, THESIS_INERTIA)}
    td_s = derived.axis_constants(machine, "x", kp=kp, kd=kd_eq, kff=0.0).td_s
    how = "as 3.23 defines it is Td = 10 ms Kd/Kp" if reading == "eq-3.23" else \
        "x1000 is Td = 10 s Kd/Kp"
    td = f"{td_s * 1e6:.3g} µs" if td_s < 1e-3 else f"{td_s * 1e3:.3g} ms"
    z, zt = zeta[DEFAULT_INERTIA], zeta[THESIS_INERTIA]
    return (f"Kd = {kd:g} read {how} = {td}: linear-loop damping {z[0]:.3f} -> {z[1]:.3f} "
            f"({THESIS_ASSUMPTION}: {zt[0]:.3f} -> {zt[1]:.3f})")


def _pos_final_error(s: dict, m: Any) -> Result:
    st = s["positioning"]
    fe = float(st.metrics(0)["final_positioning_error_um"])
    c = _cmp(st, "final positioning error")
    band = dead_band_um(m, st.axis, kp=KP_15000)
    return fe, "um", bool(c.agree), (
        f"criterion |ours| within 0.05 µm; with friction the axis stops anywhere in its dead "
        f"band ±{band:.3g} µm, and the encoder resolves {st.derived['blu_um']:g} µm: 0.14 µm "
        "is below one count (a frictionless loop decays to 0; the text's value is probably "
        "where its record ended)")


def _pos_accel(which: str) -> Callable[[dict, Any], Result]:
    def ev(s: dict, m: Any) -> Result:
        st = s["positioning"]
        v = float(st.metrics(0)[f"acceleration_{which}_m_s2"])
        ref = {"min": -3.9, "max": 6.2}[which]
        return v, "m/s2", abs(v - ref) <= 0.2 * abs(ref), (
            f"within 20 %; reference ±{st.inputs['accel_m_s2']:g} m/s², damping "
            f"{st.derived['damping_ratio']:.3f}: our P loop overshoots the reference "
            "acceleration far less than the text's figure (its model and sampling are missing)")
    return ev


def _step_osc(s: dict, m: Any) -> Result:
    st = s["speed_step"]
    ov = st.speed_metrics[0]["speed_overshoot_percent"]
    return float(ov), "%", ov >= 10.0, "speed overshoot >= 10 % counts as a strong oscillation"


def _step_others(s: dict, key: str, unit: str) -> str:
    """The Kd = 10 run's ``key`` in the linear loop and at a 10 rad/s step, when run."""
    parts = []
    for name, what in (("speed_step_ideal", "the linear loop"),
                       ("speed_step_10", "a 10 rad/s step (above the encoder's velocity "
                                         "resolution)")):
        if name in s and s[name].speed_metrics[1][key] is not None:
            parts.append(f"{what}: {float(s[name].speed_metrics[1][key]):.3g} {unit}")
    return ("; with Kd = 10 " + ", ".join(parts)) if parts else ""


def _step_kd10(s: dict, m: Any) -> Result:
    st = s["speed_step"]
    ov = st.speed_metrics[1]["speed_overshoot_percent"]
    ok = ov < 5.0
    return float(ov), "%", ok, ("speed overshoot < 5 % counts as removed; "
                                + _td_note(m, 10.0, KP_15000, s)
                                + ("" if ok else "; critical damping needs Kd = "
                                   f"{st.derived['kd_for_critical_damping']:.4g}")
                                + _step_others(s, "speed_overshoot_percent", "%"))


def _step_delay(s: dict, m: Any) -> Result:
    st = s["speed_step"]
    rise = st.speed_metrics[1]["rise_time_90_ms"]
    rise = float("nan") if rise is None else float(rise)
    return rise, "ms", rise < 2.0, (
        "90 % rise time of the motor speed with Kd = 10 below 2 ms; the loop's time "
        f"scale is 1/Kv = {1e3 / st.derived['kv_per_s']:.3g} ms"
        + _step_others(s, "rise_time_90_ms", "ms"))


def _pos_kd10_error(s: dict, m: Any) -> Result:
    st = s["positioning"]
    fe = st.sim.metrics.final_positioning_error_um[:, 0]
    d = float(abs(fe[1] - fe[0]))
    blu = st.derived["blu_um"]
    return d, "um", d <= blu, (
        f"|final error (Kd = 10) - final error (Kd = 0)| <= 1 BLU ({blu:g} µm)")


def _pos_current(s: dict, m: Any) -> Result:
    st = s["positioning"]
    peak = float(st.sim.metrics.peak_current_a[1, 0])
    clamp = bool(st.sim.metrics.current_limit_reached[1, 0])
    return peak, "A", peak < 132.0 and not clamp, "peak motor current of the Kd = 10 move"


def _circle_dev(s: dict, m: Any) -> Result:
    d = s["circle"].summary
    ce = float(d["contour_error_um"]["max_abs"])
    return ce, "um", _about(ce, 10.0), (
        "max |contour error| within ±30 %; the linear sampled loop loses "
        f"{d['closed_form']['radius_loss_um']:.3g} µm of radius, friction adds the spikes "
        "at the quadrant changes")


def _circle_fe(axis: str) -> Callable[[dict, Any], Result]:
    def ev(s: dict, m: Any) -> Result:
        d = s["circle"].summary
        dev = float(d["axis_deviation_um"][f"{axis}_max"])
        lag = d["closed_form"]["steady_following_error_um"][axis]
        ok = _about(dev, 10.0) if axis == "x" else dev > 27.0
        return dev, "um", ok, (
            "the text's 'follow-up error' read as the per-axis path deviation: a P loop's "
            f"following error (lag v/Kv) is {lag:.0f} µm here, not tens of µm"
            + ("; within ±30 %" if axis == "x" else "; over 27 µm"))
    return ev


def _circle_kd1(s: dict, m: Any) -> Result:
    d = s["circle_kd1"].summary
    peak = float(max(d["peak_current_a"].values()))
    return peak, "A", peak >= d["imax_a"] * (1 - 1e-9), (
        "peak motor current of either axis >= Imax; " + _td_note(m, 1.0, KP_2000, s))


def _pos_torque(s: dict, m: Any) -> Result:
    st = s["positioning"]
    c = _cmp(st, "motor torque while accelerating")
    return float(st.drive_torque_nm), "N m", bool(c.agree), (
        "mean motor torque over the middle of the ramp-up, within 20 %; " + c.note)


def _interp(m: Any) -> Any:
    from feeddrive.cnc.chord_error import circle_errors

    return circle_errors(radius_mm=30.0, feed_mm_min=2000.0, ts_s=float(m.cnc.ts_s),
                         method="exact")


def _interp_chord(s: dict, m: Any) -> Result:
    e = _interp(m)
    return float(e.chord_error_um), "um", e.chord_error_um < e.blu_mm * 1000.0, (
        f"sagitta R (1 - cos(a/2)) with a = F Ts / R, Ts = {m.cnc.ts_s * 1e3:g} ms (the text "
        "gives no Ts; the preset's assumption)")


def _interp_4_46(s: dict, m: Any) -> Result:
    e = _interp(m)
    a, b = math.cos(e.step_angle_rad), math.sin(e.step_angle_rad)
    n = int(round(e.n_samples / 4.0))
    x, y = 30.0, 0.0
    for _ in range(n):  # the recursion exactly as printed in 4.46
        x, y = a * x - b * y, a * y + b * y
    ang = n * e.step_angle_rad
    miss = math.hypot(x - 30.0 * math.cos(ang), y - 30.0 * math.sin(ang))
    return miss, "mm", miss < e.blu_mm, (
        f"distance from the arc point after {n} steps (a quarter circle) of the printed "
        f"recursion from (30, 0), which ends at ({x:.4g}, {y:.4g}); agrees if < 1 BLU. A "
        "misprint for y(i+1) = A y(i) + B x(i) (4.43), which feeddrive.cnc.interpolate uses")


def _interp_4_58(s: dict, m: Any) -> Result:
    e = _interp(m)
    step_um = e.radius_mm * math.atan2(math.sin(e.step_angle_rad),
                                       math.cos(e.step_angle_rad)) * 1000.0
    printed_um = e.feed_mm_min / 60.0 * e.ts_s / math.pi * 1000.0
    return step_um, "um", abs(step_um - printed_um) <= 1e-6 * step_um, (
        f"step length R a of the interpolator; 4.58 gives F Ts / pi = {printed_um:.4g} µm "
        "(2R theta / 2 pi is R theta / pi: the step is R theta = F Ts)")


def _circle_quadrants(s: dict, m: Any) -> Result:
    st = s["circle"]
    th = np.degrees(np.arctan2(st.position_mm[:, 1], st.position_mm[:, 0])) % 360.0
    means = []
    for q in range(4):
        sel = st.settled & (th >= 90.0 * q) & (th < 90.0 * (q + 1))
        means.append(float(st.radial_error_um[sel].mean()) if np.any(sel) else float("nan"))
    fin = [v for v in means if math.isfinite(v)]
    alternates = len(fin) >= 2 and all(a * b < 0 for a, b in zip(fin[:-1], fin[1:],
                                                                   strict=True))
    return " / ".join(f"{v:+.3g}" for v in means), "um", alternates, (
        "mean radial error per quadrant I-IV (settled samples); agrees if the sign "
        "alternates. The linear loop loses a constant "
        f"{st.summary['closed_form']['radius_loss_um']:.3g} µm everywhere; friction adds "
        "outward spikes at the axis reversals")


def _circle_kpy15_current(s: dict, m: Any) -> Result:
    a = float(s["circle"].summary["peak_current_a"]["y"])
    d = s["circle_kpy15"].summary
    b = float(d["peak_current_a"]["y"])
    return b, "A", a < b < d["imax_a"], (
        f"peak Y current with Kpy = 1.5 Kpx (Kpy = Kpx: {a:.3g} A); agrees if higher and "
        "below Imax")


def _ellipse_note(d: dict) -> str:
    cf = d["closed_form"]
    return (f"unequal Kv make a 45° ellipse: amplitude {d['ellipse']['amplitude_um']:.3g} µm "
            f"(linear loop {cf['ellipse_amplitude_um']:.3g} µm; first order (v/2)|1/Kvx - "
            f"1/Kvy| = {cf['ellipse_first_order_um']:.3g} µm)")


def _circle_kpy15_fe(s: dict, m: Any) -> Result:
    d = s["circle_kpy15"].summary
    dev = float(d["axis_deviation_um"]["y_max"])
    return dev, "um", dev < 22.0, "Y path deviation below 22 µm; " + _ellipse_note(d)


def _circle_kpy15_dev(s: dict, m: Any) -> Result:
    d = s["circle_kpy15"].summary
    ce = float(d["contour_error_um"]["max_abs"])
    return ce, "um", _about(ce, 7.0), "max |contour error| within ±30 %; " + _ellipse_note(d)


def _circle_kpy15_reduces(s: dict, m: Any) -> Result:
    a = float(s["circle"].summary["contour_error_um"]["max_abs"])
    b = float(s["circle_kpy15"].summary["contour_error_um"]["max_abs"])
    return b - a, "um", b < a, (
        f"change of max |contour error| (Kpy = Kpx: {a:.3g} µm, 1.5 Kpx: {b:.3g} µm); "
        + _ellipse_note(s["circle_kpy15"].summary))


def _sweep(s: dict, name: str = "corner_outer") -> dict[str, dict]:
    return {r["label"]: r for r in s[name].summary["sweep"]["exact_stop"]}


def _corner_dev(s: dict, m: Any) -> Result:
    b = _sweep(s)["kd0_kff0"]
    v = float(b["corner_deviation_um"])
    final = float(s["corner_outer"].run("exact-stop", "kd0_kff0").contour_error_um[-1])
    still = abs(final) >= 0.9 * v
    return v, "um", v < 1.0, (
        "exact stop (Y starts when X's reference stops), outer corner; "
        + (f"the error stays at {final:.3g} µm at the end: X comes to rest short of the corner "
           "in the friction dead band (encoder 4 µm), a stand-still offset; " if still else "")
        + _ideal_corner_note(s))


def _corner_osc(s: dict, m: Any) -> Result:
    b = _sweep(s)["kd0_kff0"]
    n = int(b["oscillation_count"])
    return n, "reversals", n >= 2, (
        f"sign reversals of the contour error beyond ±{b['oscillation_threshold_um']:.3g} µm; "
        "agrees if >= 2; " + _ideal_corner_note(s))


def _ideal_corner_note(s: dict) -> str:
    if "corner_outer_ideal" not in s:
        return ""
    sw = _sweep(s, "corner_outer_ideal")
    a, b = sw["kd0_kff0"], sw["kd10_kff0"]
    return (f"the linear loop (no friction, no 4 µm encoder) shows {a['oscillation_count']} "
            f"reversals and {a['corner_deviation_um']:.3g} µm with Kd = 0, "
            f"{b['oscillation_count']} and {b['corner_deviation_um']:.3g} µm with Kd = 10")


def _corner_sense(axis: str) -> Callable[[dict, Any], Result]:
    want = {"x": "undercut", "y": "overcut"}[axis]

    def ev(s: dict, m: Any) -> Result:
        a = _sweep(s)["kd0_kff0"]["axis_deviation_um"][axis]
        return a["sense"], "", a["sense"] == want, (
            f"outer corner, extreme {a['extreme']:.3g} µm (+ away from the material = undercut)")
    return ev


def _corner_kd10(s: dict, m: Any) -> Result:
    sw = _sweep(s)
    n0, n1 = int(sw["kd0_kff0"]["oscillation_count"]), int(sw["kd10_kff0"]["oscillation_count"])
    ok = n0 >= 2 and n1 < 2
    return n1, "reversals", ok, (
        ("" if n0 >= 2 else f"no oscillation to remove (Kd = 0: {n0} reversals); ")
        + _td_note(m, 10.0, KP_15000, s) + "; " + _ideal_corner_note(s))


def _corner_kd10_dev(s: dict, m: Any) -> Result:
    sw = _sweep(s)
    a, b = float(sw["kd0_kff0"]["corner_deviation_um"]), float(
        sw["kd10_kff0"]["corner_deviation_um"])
    return b - a, "um", abs(b - a) <= 0.1 * a, (
        f"corner deviation Kd = 10 minus Kd = 0 ({b:.3g} - {a:.3g} µm); agrees within 10 %; "
        + _ideal_corner_note(s))


def _exp_kpy(s: dict, m: Any) -> Result:
    dev = quota_deviations_um()
    n = sum(all(dev[k][q] < dev[0][q] for k in (1, 2)) for q in dev[0])
    return n, "quotas of 3", n == len(dev[0]), (
        "checked on table 5.4 as printed (|measured - nominal| smaller at both larger Kpy); "
        "not predicted by our model: the drawing of test part 1 is missing, and a linear "
        "loop leaves straight edges without a steady path error")


def _exp_kpy_model(s: dict, m: Any) -> Result:
    q = s["quota_rectangle"]
    h = [r["height_error_um"] for r in q["nonlinear"]]
    w = [r["width_error_um"] for r in q["nonlinear"]]
    hi = [r["height_error_um"] for r in q["ideal"]]
    closer = all(abs(b) < abs(a) for a, b in zip(h[:-1], h[1:], strict=True))
    band = [dead_band_um(m, "y", kp=r["kpy"]) for r in q["nonlinear"]]
    return " / ".join(f"{v:+.3g}" for v in h), "um", closer, (
        "our model on a 15 x 85 mm rectangle (G64, F 2000, Kpy = " + " / ".join(
            f"{r['kpy']:g}" for r in q["nonlinear"]) + "): the Y quota error; agrees if it "
        "shrinks with each larger Kpy. Mechanism: while one axis cuts an edge the other "
        "stands in its friction dead band (Y: ±" + " / ".join(f"{b:.3g}" for b in band)
        + " µm), which narrows as Kp grows; X quota "
        + " / ".join(f"{v:+.3g}" for v in w) + " µm; the linear loop gives "
        + " / ".join(f"{v:+.2g}" for v in hi) + " µm (no effect). Which of the thesis's "
        "quotas runs along Y is unknown (drawing missing)")


def _exp_kpy_12_15(s: dict, m: Any) -> Result:
    dev = quota_deviations_um()
    step12 = {q: dev[0][q] - dev[1][q] for q in dev[0]}
    step23 = {q: dev[1][q] - dev[2][q] for q in dev[0]}
    worst = max(abs(v) for v in step23.values())
    ok = all(abs(step23[q]) < abs(step12[q]) for q in dev[0])
    return worst, "um", ok, (
        "largest |change| of |deviation| from 1.2 to 1.5 Kpx, table 5.4 as printed; agrees "
        "if smaller than the change from Kpx to 1.2 Kpx for every quota ("
        + ", ".join(f"q{q}: {step12[q]:+.1f} then {step23[q]:+.1f} µm" for q in dev[0]) + ")")


def _exp_kpy_values(s: dict, m: Any) -> Result:
    rows, _ = kpy_quotas()
    kpys = sorted({float(r["kp_y"]) for r in rows} - {KP_2000})
    ours = [1.2 * KP_2000, 1.5 * KP_2000]
    ok = all(abs(a - b) < 0.01 for a, b in zip(kpys, ours, strict=True))
    return " / ".join(f"{v:.2f}" for v in ours), "bit/mm", ok, (
        f"printed {' / '.join(f'{v:.2f}' for v in kpys)}: 3726.84 is a digit swap of "
        "1.2 x 2730.7 = 3276.84 (1.36 Kpx as printed)")


def _corner_exp(s: dict, m: Any) -> Result:
    st = s["corner_inner"].summary
    sw = {r["label"]: r for r in st["sweep"]["exact_stop"]}
    req = st["runs"]["exact_stop"]
    dev = [sw["kd0_kff0"], sw["kd10_kff0"], sw["kd10_kff0.1"], req]
    v = [float(r["corner_deviation_um"]) for r in dev]
    ok = all(b < 0.99 * a for a, b in zip(v[:-1], v[1:], strict=True))
    return " > ".join(f"{x:.3g}" for x in v), "um", ok, (
        "the profilometer results (figs. 5.19-5.22) are missing: compared with our inner-corner "
        "simulation of settings 1-4 (setting 4 as printed in sec. 5.5: Kd = 0, Kff = 0.08); "
        "agrees if each setting lowers the deviation by 1 %")


def _not_reproducible(why: str) -> Callable[[dict, Any], Result]:
    def ev(s: dict, m: Any) -> Result:
        return None, "", False, "not reproducible: " + why
    return ev


EVALUATORS: dict[str, Callable[[dict, Any], Result]] = {
    "pos-final-error": _pos_final_error, "pos-accel-min": _pos_accel("min"),
    "pos-accel-max": _pos_accel("max"), "step-oscillates": _step_osc,
    "step-kd10": _step_kd10, "step-kd10-delay": _step_delay,
    "pos-kd10-error": _pos_kd10_error, "pos-current": _pos_current,
    "pos-torque": _pos_torque, "interp-chord": _interp_chord, "interp-eq-4-46": _interp_4_46,
    "interp-eq-4-58": _interp_4_58, "circle-quadrants": _circle_quadrants,
    "circle-kpy15-current": _circle_kpy15_current,
    "circle-deviation": _circle_dev, "circle-fe-x": _circle_fe("x"),
    "circle-fe-y": _circle_fe("y"), "circle-kd1": _circle_kd1,
    "circle-kpy15-fe": _circle_kpy15_fe, "circle-kpy15-dev": _circle_kpy15_dev,
    "circle-kpy15-reduces": _circle_kpy15_reduces,
    "corner-deviation": _corner_dev, "corner-oscillation": _corner_osc,
    "corner-sense-x": _corner_sense("x"), "corner-sense-y": _corner_sense("y"),
    "corner-kd10": _corner_kd10, "corner-kd10-deviation": _corner_kd10_dev,
    "corner-kff": corner_kff, "corner-kff-contour": corner_kff_contour,
    "exp-kpy": _exp_kpy, "exp-kpy-model": _exp_kpy_model, "exp-kpy-12-15": _exp_kpy_12_15,
    "exp-kpy-values": _exp_kpy_values,
    "exp-corner": _corner_exp,
    "utilisation": _not_reproducible(
        "the carving plan image (fig. 5.25) is missing; 'nesting analyze' computes g for a "
        "given plan"),
    "scale-factor": _not_reproducible(
        "the pixel distance e of fig. 5.26 is not printed (E = e/c would need e = 58 px for "
        "c = 40 mm)"),
}
