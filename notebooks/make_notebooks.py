"""Write the example notebooks of ``notebooks/`` (nbformat 4, outputs stripped).

The notebooks are generated from the cell lists below so that they stay reviewable as
plain Python, diff cleanly and carry no outputs. Edit this file, then run::

    python notebooks/make_notebooks.py            # rewrite notebooks/*.ipynb
    python notebooks/make_notebooks.py --check    # exit 1 if a notebook is out of date

``tests/test_notebooks.py`` executes every notebook and checks that the committed files
equal what this script writes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from textwrap import dedent

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = Path(__file__).resolve().parent


def md(text: str) -> tuple[str, str]:
    return ("markdown", dedent(text).strip("\n"))


def code(text: str) -> tuple[str, str]:
    return ("code", dedent(text).strip("\n"))


# ----------------------------------------------------------------------------- 1
CIRCLE = [
    md("""
    # Servo mismatch on the diameter-44 circle

    **Question.** Test part 2 of the thesis is a circle of diameter 44 mm cut at F = 2000 mm/min
    with Kpx = 2730.7 and Kpy = 1.0, 1.2 and 1.5 Kpx. What does the simulated machine predict for
    its shape, what does metro find when the predicted contour is evaluated exactly like a CMM scan
    (least-squares circle, roundness, harmonics, diagnosis), and how do the prediction and
    measured point clouds compare? In particular: what does a gain mismatch between the axes do,
    and what does a matched setting do?

    Everything below uses the public APIs of `feeddrive` (machine preset, circle study) and
    `metro` (readers, ISO 12181 fits, harmonics, ballbar-style diagnosis).
    """),
    code("""
    import math

    import matplotlib.pyplot as plt
    import numpy as np

    from feeddrive.machine.params import load_machine
    from feeddrive.studies.circle import CircleSettings, circle_study
    from feeddrive.validate.report import read_thesis_csv
    from metro.fit.circle import fit_circle
    from metro.evaluate.diagnose import diagnose, ellipse_axis_deg
    from metro.evaluate.harmonics import harmonics
    from metro.io import read_points
    from metro.resources import data_path
    from metro.evaluate.roundness import compare_nominal, parse_nominal, radial_profile
    from metro.samples import HoleSample

    machine = load_machine("mazak-stx48")
    KPX = 2730.7                    # panel Kp of X for 2000 mm/min (thesis eq. 4.70)
    FEED_MM_MIN = 2000.0
    NOMINAL = parse_nominal("D44")  # nominal circle, centre fitted
    RADIUS_MM = NOMINAL.diameter_mm / 2
    PERIOD_S = 2 * math.pi * RADIUS_MM / (FEED_MM_MIN / 60)
    print(f"preset {machine.name}: Ts = {machine.cnc.ts_s * 1e3:g} ms; one revolution takes "
          f"{PERIOD_S:.2f} s")
    """),
    md("""
    ## 1. Simulate the three settings

    `circle_study` interpolates the circle (counter-clockwise) with the CNC's reference-word
    recursion and simulates both drives with the preset's nonlinearities (quantisation, friction,
    current limit). The run starts from rest; we keep the **last full revolution** (well after the
    start transient) and take every 10th CNC sample, a few hundred points, as a CMM would.
    """),
    code("""
    RATIOS = (1.0, 1.2, 1.5)


    def simulate(ratio):
        settings = CircleSettings(radius_mm=RADIUS_MM, feed_mm_min=FEED_MM_MIN, kp=KPX,
                                  kpy=ratio * KPX, revolutions=1.1)
        return circle_study(machine, settings)


    def predicted_contour(study, step=10):
        \"\"\"The last full revolution of the simulated tool path, every step-th sample [mm].\"\"\"
        last = study.t_s >= study.t_s[-1] - PERIOD_S
        assert np.all(study.settled[last]), "the kept revolution must be after the transient"
        return study.position_mm[last][::step]


    studies = {r: simulate(r) for r in RATIOS}
    contours = {f"Kpy = {r:g} Kpx": predicted_contour(s) for r, s in studies.items()}
    for (name, pts), s in zip(contours.items(), studies.values()):
        kv = s.to_dict()["kv_per_s"]
        print(f"{name}: Kv x = {kv['x']:.2f} 1/s, y = {kv['y']:.2f} 1/s; {len(pts)} points")
    """),
    md("""
    ## 2. Evaluate the predicted contours like measured ones

    The same chain for every point set: least-squares circle (LSCI), diameter error against D44,
    roundness RONt about the LSCI and the minimum-zone circle (MZCI), the radial profile about the
    LSCI centre, its harmonics (2 UPR = the ellipse) and `metro.evaluate.diagnose` with the direction of
    travel and the feed.

    The "measured" cloud is the bundled `data/samples/hole-d44.csv`. It is **synthetic**: written
    by `python -m metro.samples` from stated parameters (printed below) — a CMM scan as it would
    look with a Y axis lagging X by 0.3 ms, a radius error from the kerf, probing noise and
    reversal spikes. The thesis's own measured outlines are only printed as a 9-point excerpt
    (section 4).
    """),
    code("""
    def evaluate(points, *, direction="ccw", feed_mm_min=FEED_MM_MIN):
        lsci = fit_circle(points, method="lsci")
        mzci = fit_circle(points, method="mzci")
        nominal = compare_nominal(points, NOMINAL, lsci=lsci)
        profile = radial_profile(points, center_mm=lsci.center_mm, radius_mm=lsci.radius_mm)
        h = harmonics(profile.angle_rad, profile.deviation_mm)
        return {"profile": profile, "harmonics": h,
                "findings": diagnose(profile, direction=direction, feed_mm_min=feed_mm_min),
                "diameter_error_um": nominal.diameter_error_um, "ront_lsci_um": lsci.ront_um,
                "ront_mzci_um": mzci.ront_um, "ellipse_um": h.amplitude(2),
                "ellipse_axis_deg": ellipse_axis_deg(h)}


    MEASURED = "measured sample (hole-d44.csv)"
    cloud = read_points(data_path("samples/hole-d44.csv"))
    print("hole-d44.csv was generated with", HoleSample())
    results = {name: evaluate(pts) for name, pts in contours.items()}
    results[MEASURED] = evaluate(cloud.points)

    print(f"\\n{'point set':32s} {'dD [µm]':>8s} {'RONt LSCI':>10s} {'RONt MZCI':>10s} "
          f"{'2 UPR [µm]':>11s} {'axis [°]':>9s}")
    for name, r in results.items():
        print(f"{name:32s} {r['diameter_error_um']:8.1f} {r['ront_lsci_um']:10.1f} "
              f"{r['ront_mzci_um']:10.1f} {r['ellipse_um']:11.1f} {r['ellipse_axis_deg']:9.1f}")
    print()
    for name, r in results.items():
        print(name)
        for f in r["findings"]:
            print(f"  - {f.kind}: {f.evidence}")
    """),
    md("""
    The simulated machine has no backlash: the `backlash_step` and `reversal_spike` findings on
    the predicted contours are the friction (stiction) at the axis reversals, which a
    ballbar-style reading cannot tell from backlash. They dominate RONt at Kpy = Kpx.

    The radial profiles side by side (left) and as a polar plot with the deviations magnified
    (right; the curve is the radial deviation plus a constant offset, so 0 is a circle).
    """),
    code("""
    fig = plt.figure(figsize=(13, 5))
    ax1 = fig.add_subplot(1, 2, 1)
    ax2 = fig.add_subplot(1, 2, 2, projection="polar")
    offset_um = 1.2 * max(np.max(np.abs(r["profile"].deviation_mm)) * 1e3 for r in results.values())
    for name, r in results.items():
        p = r["profile"]
        style = {"lw": 0.8} if name == MEASURED else {"lw": 1.5}
        ax1.plot(np.degrees(p.angle_rad), p.deviation_mm * 1e3, label=name, **style)
        ax2.plot(np.r_[p.angle_rad, p.angle_rad[0]],
                 offset_um + np.r_[p.deviation_mm, p.deviation_mm[0]] * 1e3, label=name, **style)
    for deg in (45, 135, 225, 315):
        ax1.axvline(deg, color="0.8", lw=0.8, ls="--")
    ax1.set_xlabel("polar angle about the LSCI centre [°]")
    ax1.set_ylabel("radial deviation from the LSCI [µm]")
    ax1.set_xticks(range(0, 361, 45))
    ax1.legend(fontsize="small")
    ax1.grid(alpha=0.3)
    ax2.set_rticks([])
    ax2.set_title(f"radial deviation (µm) + {offset_um:.0f} µm, CCW travel", fontsize="medium")
    fig.tight_layout()
    """),
    md("""
    ## 3. Does metro read the simulated mismatch correctly, and what is a matched setting?

    For a P position loop the lag is 1/Kv, so the expected lag difference is
    dt = 1/Kvx − 1/Kvy and the 2-UPR amplitude v·dt/2 (first order). `metro.evaluate.diagnose` turns the
    measured amplitude back into dt = 2a/v and names the lagging axis from the diagonal and the
    direction. The preset's axes differ only in their resistance moments (the Y axis carries more
    friction), so even Kpy = Kpx leaves a small ellipse; a short sweep of Kpy near Kpx finds the
    setting with the smallest 2-UPR term.
    """),
    code("""
    def servo_finding(r):
        hits = [f for f in r["findings"] if f.kind == "servo_mismatch_or_squareness"]
        return hits[0] if hits else None


    print(f"{'setting':16s} {'dt model [ms]':>14s} {'dt metro [ms]':>14s}  lagging (metro)")
    for ratio, s in studies.items():
        kv = s.to_dict()["kv_per_s"]
        f = servo_finding(results[f"Kpy = {ratio:g} Kpx"])
        dt_metro = f.details["lag_difference_s"] * 1e3 if f else 0.0
        lag = f.details["lagging_axis"] if f else "-"
        print(f"Kpy = {ratio:g} Kpx".ljust(16)
              + f" {(1 / kv['x'] - 1 / kv['y']) * 1e3:14.3f} {dt_metro:14.3f}  {lag}")

    sweep_ratios = np.round(np.arange(0.96, 1.081, 0.02), 2)
    sweep = {}
    for ratio in sweep_ratios:
        pts = predicted_contour(simulate(ratio))
        fit = fit_circle(pts)
        prof = radial_profile(pts, center_mm=fit.center_mm, radius_mm=fit.radius_mm)
        sweep[float(ratio)] = harmonics(prof.angle_rad, prof.deviation_mm).amplitude(2)
    best_ratio = min(sweep, key=sweep.get)
    print("\\n2-UPR amplitude of the simulated contour [µm] against Kpy/Kpx:")
    for ratio, a in sweep.items():
        print(f"  {ratio:.2f}: {a:6.2f}" + ("   <- smallest" if ratio == best_ratio else ""))

    # the measured sample: the Y gain that would remove its diagnosed lag difference, assuming
    # it was cut with the preset's Kv on both axes
    f_meas = servo_finding(results[MEASURED])
    dt_meas_s = f_meas.details["lag_difference_s"]
    kv_preset = studies[1.0].to_dict()["kv_per_s"]["y"]
    fix_ratio = 1 / (1 - kv_preset * dt_meas_s)
    print(f"\\nmeasured sample: the {f_meas.details['lagging_axis']} axis lags by "
          f"{dt_meas_s * 1e3:.3f} ms; raising its Kp by the factor {fix_ratio:.4f} "
          f"(Kv {kv_preset:.2f} -> {kv_preset * fix_ratio:.2f} 1/s) would remove that lag")
    """),
    md("""
    ## 4. The thesis's table 5.5: what 9 points allow

    Table 5.5 prints only 8-9 points of each outline (the nominal circle and the three cut
    parts), spanning a few degrees of arc, in the CMM's coordinates. A free least-squares circle
    through them is ill-conditioned (its standard error is computed below from the fit's Jacobian),
    so the excerpt cannot give size, roundness or an ellipse. What it does allow: taking the CMM
    origin as the nominal centre (the points lie 21.9-22.3 mm from it), the mean radial deviation
    on that short arc, beside the simulation sampled at the same polar angles. The first points
    of each measured outline lie far outside the rest and fall towards them (a lead-in or the
    spline's end; the radial deviations are printed below), so the first three are left out, as
    `feeddrive validate thesis` does. The outlines' Kpy are taken as printed
    (3726.84 = 1.365 Kpx, which the text calls 1.2 Kpx).
    """),
    code("""
    outlines = {}
    for row in read_thesis_csv("table-5-5-excerpt.csv"):
        o = outlines.setdefault(row["outline"], {"kp_y": row["kp_y"], "points": []})
        o["points"].append((float(row["x_mm"]), float(row["y_mm"])))


    def radius_std_error_mm(points, fit):
        \"\"\"Standard error of the LSCI radius: s^2 (J^T J)^-1 of the geometric fit.\"\"\"
        d = points - fit.center_mm
        rho = np.hypot(d[:, 0], d[:, 1])
        jac = np.column_stack([-d[:, 0] / rho, -d[:, 1] / rho, -np.ones_like(rho)])
        res = rho - fit.radius_mm
        cov = (res @ res) / (len(points) - 3) * np.linalg.pinv(jac.T @ jac)
        return float(np.sqrt(cov[2, 2]))


    SKIP = 3
    t55 = {}
    print(f"{'outline':9s} {'n':>2s} {'arc [°]':>7s} {'LSCI R [mm]':>11s} {'+- [mm]':>8s} "
          f"{'Kpy/Kpx':>7s} {'meas. dr [µm]':>13s} {'sim. dr [µm]':>12s}")
    for name, o in outlines.items():
        p = np.asarray(o["points"])
        fit = fit_circle(p)
        se = radius_std_error_mm(p, fit)
        polar = np.degrees(np.arctan2(p[:, 1], p[:, 0]))
        dr_um = (np.hypot(p[:, 0], p[:, 1]) - RADIUS_MM) * 1e3
        line = (f"{name:9s} {len(p):2d} {np.ptp(polar):7.1f} {fit.radius_mm:11.3f} {se:8.3f}")
        if name != "standard":
            ratio = float(o["kp_y"]) / KPX
            s = studies.get(round(ratio, 2)) or simulate(ratio)
            th = np.degrees(np.arctan2(s.position_mm[:, 1], s.position_mm[:, 0]))
            lo, hi = polar[SKIP:].min(), polar[SKIP:].max()
            sel = s.settled & (th >= lo) & (th <= hi)
            t55[name] = {"ratio": ratio, "measured_um": dr_um[SKIP:].mean(),
                         "simulated_um": s.radial_error_um[sel].mean(), "se_mm": se}
            line += (f" {ratio:7.3f} {t55[name]['measured_um']:13.1f} "
                     f"{t55[name]['simulated_um']:12.1f}")
        print(line)
    print("\\nradial deviation about (0, 0) of each printed point [µm]:")
    for name, o in outlines.items():
        p = np.asarray(o["points"])
        print(f"  {name:9s}", " ".join(f"{v:+5.0f}" for v in (np.hypot(p[:, 0], p[:, 1])
                                                               - RADIUS_MM) * 1e3))
    """),
    md("""
    ## Answer (numbers computed below)
    """),
    code("""
    pred = {r: results[f"Kpy = {r:g} Kpx"] for r in RATIOS}
    meas = results[MEASURED]
    print("2-UPR ellipse of the predicted contour: "
          + ", ".join(f"Kpy = {r:g} Kpx: {pred[r]['ellipse_um']:.1f} µm at "
                      f"{pred[r]['ellipse_axis_deg']:.0f}°" for r in RATIOS))
    print("RONt (MZCI) of the predicted contour: "
          + ", ".join(f"{r:g}: {pred[r]['ront_mzci_um']:.1f} µm" for r in RATIOS))
    print(f"measured sample: 2 UPR {meas['ellipse_um']:.1f} µm at {meas['ellipse_axis_deg']:.0f}°, "
          f"RONt (MZCI) {meas['ront_mzci_um']:.1f} µm, diameter error "
          f"{meas['diameter_error_um']:+.1f} µm")
    print(f"smallest simulated ellipse at Kpy = {best_ratio:.2f} Kpx "
          f"({sweep[best_ratio]:.1f} µm); the measured sample's lag would be removed by "
          f"Kpy x {fix_ratio:.3f}")
    print("table 5.5, mean radial deviation on the printed arc (measured / simulated): "
          + "; ".join(f"outline {k}: {v['measured_um']:+.0f} / {v['simulated_um']:+.0f} µm"
                      for k, v in t55.items()))
    print("free LSCI radius of the 9-point outlines: +- "
          + ", ".join(f"{v['se_mm']:.2f}" for v in t55.values()) + " mm (1 standard error)")

    # the qualitative statements of the closing cell, checked here so that they cannot go stale
    ellipses = [pred[r]["ellipse_um"] for r in RATIOS]
    assert ellipses[0] < ellipses[1] < ellipses[2], "mismatch must grow the ellipse"
    assert all(abs(pred[r]["ellipse_axis_deg"] - 45) < 10 for r in RATIOS[1:])
    assert any(f.kind == "reversal_spike" for f in pred[1.0]["findings"])
    assert abs(meas["ellipse_axis_deg"] - 135) < 10
    assert 0.9 < best_ratio < 1.1 and abs(fix_ratio - 1) < 0.05
    assert all(v["se_mm"] > 0.1 for v in t55.values())
    ref = t55["1"]
    assert all(np.sign(t55[k]["measured_um"] - ref["measured_um"])
               == np.sign(t55[k]["simulated_um"] - ref["simulated_um"]) for k in ("2", "3"))
    assert all(abs(t55[k]["measured_um"]) > abs(ref["measured_um"]) for k in ("2", "3"))
    """),
    md("""
    **Answer.** On this model a gain mismatch is what *makes* the circle oval: raising Kpy above
    Kpx makes X the lagging axis, and the predicted contour becomes an ellipse with its major axis
    on the 45° diagonal that grows with the mismatch; evaluated like a CMM scan, metro's diagnosis
    recovers the lag difference 1/Kvx − 1/Kvy from the 2-UPR term. A matched setting — Kpy within
    a few percent of Kpx, where the sweep finds the smallest ellipse (the small shift from 1.0
    comes from the Y axis's larger friction) — gives the roundest circle, and what remains are the
    friction spikes at the quadrant crossings. So the thesis's recommendation Kpy = 1.2-1.5 Kpx is
    not reproduced by the simulation. The measured sample (synthetic) shows a small 135° ellipse,
    the Y axis lagging, that a correction of Kpy by about one percent would remove, not 20-50 %.
    The 9-point excerpt of table 5.5 is far too short an arc to fit a circle (the free radius is
    uncertain by more than 0.1 mm); read about the CMM origin as the nominal centre, the mean
    radial deviation on its arc moves away from the nominal as Kpy rises, in the same direction as
    the simulated 45° ellipse predicts — consistent with the simulation rather than with the
    thesis's reading, but resting on that assumed centre.
    """),
]

# ----------------------------------------------------------------------------- 2
CORNER = [
    md("""
    # Tuning the 90° corner: the thesis's four settings

    **Question.** At a 90° corner cut at F = 15000 mm/min with Kp = 20480, the thesis tries four
    position-controller settings — (Kd, Kff) = (0, 0), (10, 0), (10, 0.1), (10, 0.08) — and reports
    that Kd = 10 removes the oscillation and that Kff = 0.08 gives the smallest Y deviation. What
    does the simulator predict for these settings, and what would derivative action and
    feed-forward of a size that matters do?

    Units: the project reads eq. 3.23 literally (see `feeddrive.machine.units`): Kd with Kp = 20480 is a
    derivative time Td = 10 ms · Kd/Kp, and Kff·Kc (Kc: the DAC's volts per bit) a percentage of
    the feed-rate voltage F·Umax/Fmax, so that the thesis's Kff is a tiny fraction of the ideal
    velocity feed-forward. The first cell prints these conversions; the simulation shows what the
    values do.
    """),
    code("""
    import dataclasses

    import matplotlib.pyplot as plt

    from feeddrive.machine.derived import blu_m
    from feeddrive.machine.params import load_machine
    from feeddrive.plot.corner import plot_corner_deviation_sets, plot_corner_detail
    from feeddrive.studies.corner import corner_study
    from feeddrive.studies.corner_settings import THESIS_SETS, CornerSettings
    from feeddrive.machine.units import kd_to_td_s, td_s_to_kd

    machine = load_machine("mazak-stx48")
    KP = 20480.0
    # the thesis's simulation (sec. 4.7): an outer corner, exact stop (Y starts when X stops)
    base = CornerSettings(kp=KP, feed_mm_min=15000.0, corner="outer", mode="exact-stop")
    ideal = corner_study(machine, dataclasses.replace(base, ideal=True))
    full = corner_study(machine, base)
    doc = ideal.to_dict()
    ff_per_kff = doc["controller"]["ff_percent_per_kff"]["x"]
    print(f"Kv = {doc['kv_per_s']['x']:.1f} 1/s, damping ratio "
          f"{doc['closed_form']['damping_ratio']['x']:.2f}, natural frequency "
          f"{doc['closed_form']['natural_frequency_hz']['x']:.1f} Hz")
    for label, (kd, kff) in THESIS_SETS.items():
        print(f"{label:13s} Kd = {kd:4g} -> Td = {kd_to_td_s(kd, kp=KP) * 1e6:6.2f} µs; "
              f"Kff = {kff:4g} -> {kff * ff_per_kff:.2e} % of the ideal feed-forward")
    # what Kd = 10 adds to the command when the encoder count changes by one BLU in one period
    x = machine.axis("x")
    blu_mm = blu_m(x.transmission, x.encoder) * 1e3
    kd10_bits = KP * kd_to_td_s(10.0, kp=KP) * blu_mm / machine.cnc.ts_s
    print(f"Kd = 10: one encoder step ({blu_mm * 1e3:g} µm) in one period "
          f"({machine.cnc.ts_s * 1e3:g} ms) adds {kd10_bits:.2f} DAC bits to the command")
    """),
    md("""
    ## 1. The four settings, simulated

    Each study also runs the thesis's four settings in one batch (`sweep`). The table lists the
    corner deviation (largest |contour error| near the corner), the sign reversals of the
    contour error (the oscillation) and the per-axis deviations, for the linear loop (`ideal`)
    and with the preset's nonlinearities (BLU quantisation, friction, current limit).
    """),
    code("""
    def sweep_table(study, title):
        print(title)
        print(f"  {'setting':13s} {'corner dev [µm]':>15s} {'reversals':>9s} {'X dev [µm]':>10s} "
              f"{'Y dev [µm]':>10s}")
        rows = {}
        for r in study.to_dict()["sweep"]["exact_stop"]:
            ax = r["axis_deviation_um"]
            rows[r["label"]] = r
            print(f"  {r['label']:13s} {r['corner_deviation_um']:15.4f} "
                  f"{r['oscillation_count']:9d} {ax['x']['max_abs']:10.4f} "
                  f"{ax['y']['max_abs']:10.4f}")
        return rows


    rows_ideal = sweep_table(ideal, "linear loop (ideal)")
    rows_full = sweep_table(full, "with quantisation, friction and current limit")
    """),
    md("""
    The thesis's statements beside the simulation (`thesis` of the study's document: the
    comparison the study itself makes, for the linear loop):
    """),
    code("""
    for e in doc["thesis"]:
        verdict = {True: "agrees", False: "differs", None: "n/a"}[e["agree"]]
        ours = e["ours"] if isinstance(e["ours"], str) else f"{e['ours']:.4g}"
        print(f"- {e['quantity']}: thesis {e['thesis']!r}, ours {ours} -> {verdict}")
    """),
    code("""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5))
    plot_corner_deviation_sets(ideal, ax=ax1)
    plot_corner_detail(ideal, ax=ax2)
    fig.tight_layout()
    """),
    md("""
    ## 2. Derivative time and feed-forward of a size that matters

    The same corner with conventional settings, converted to panel values by `feeddrive.machine.units`
    (Kd = Kp · Td / 10 ms; Kff from the study's `ff_percent_per_kff`): derivative times of 0.5 and
    1 ms, and velocity feed-forward of 50 and 90 % of the ideal 1/(K1·Kg). Shown for the
    exact-stop corner of the thesis and for a continuous-path corner (G64, the feed kept through
    the corner, no slow-down), where the servo lag rounds the corner.
    """),
    code("""
    conventional = {"P only": (0.0, 0.0), "Td = 0.5 ms": (0.5e-3, 0.0), "Td = 1 ms": (1e-3, 0.0),
                    "FF 50 %": (0.0, 50.0), "FF 90 %": (0.0, 90.0)}
    conv, conv_studies = {}, {}
    for name, (td_s, ff_pct) in conventional.items():
        st = dataclasses.replace(base, ideal=True, mode="both", kd=td_s_to_kd(td_s, kp=KP),
                                 kff=ff_pct / ff_per_kff)
        conv_studies[name] = corner_study(machine, st)
        conv[name] = {"panel": (st.kd, st.kff), **conv_studies[name].to_dict()["runs"]}
    print(f"{'setting':12s} {'panel Kd':>9s} {'panel Kff':>10s} {'exact stop [µm]':>16s} "
          f"{'reversals':>9s} {'continuous [µm]':>16s}")
    for name, c in conv.items():
        es, co = c["exact_stop"], c["continuous"]
        print(f"{name:12s} {c['panel'][0]:9.0f} {c['panel'][1]:10.0f} "
              f"{es['corner_deviation_um']:16.3f} {es['oscillation_count']:9d} "
              f"{co['corner_deviation_um']:16.1f}")

    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5))
    for ax, mode, span_ms in zip(axes, ("exact-stop", "continuous"), (60.0, 30.0)):
        for name, study in conv_studies.items():
            r = study.run(mode)
            t_ms = (r.t_s - r.corner_time_s) * 1e3
            sel = (t_ms >= -0.2 * span_ms) & (t_ms <= span_ms)
            ax.plot(t_ms[sel], r.contour_error_um[sel], label=name)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("time from the corner [ms]")
        ax.set_ylabel("contour error [µm] (+ inside the turn)")
        ax.set_title(f"{mode} corner, linear loop")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    fig.tight_layout()
    """),
    md("""
    ## Answer (numbers computed below)
    """),
    code("""
    dev = {k: r["corner_deviation_um"] for k, r in rows_ideal.items()}
    rel_kd = abs(dev["kd10_kff0"] - dev["kd0_kff0"]) / dev["kd0_kff0"]
    rel_ff = max(abs(dev[k] - dev["kd10_kff0"]) for k in ("kd10_kff0.1", "kd10_kff0.08")) \\
        / dev["kd10_kff0"]
    print(f"linear loop: corner deviation {dev['kd0_kff0']:.3f} µm with Kd = Kff = 0; "
          f"Kd = 10 changes it by {rel_kd:.1e} (relative), Kff = 0.1 / 0.08 by {rel_ff:.1e}; "
          f"reversals {rows_ideal['kd0_kff0']['oscillation_count']} -> "
          f"{rows_ideal['kd10_kff0']['oscillation_count']}")
    dev_full = {k: r["corner_deviation_um"] for k, r in rows_full.items()}
    print("with nonlinearities: " + ", ".join(f"{k} {v:.3f} µm" for k, v in dev_full.items()))
    p_only = conv["P only"]
    for name in ("Td = 1 ms", "FF 90 %"):
        c = conv[name]
        print(f"{name}: exact stop {p_only['exact_stop']['corner_deviation_um']:.3f} -> "
              f"{c['exact_stop']['corner_deviation_um']:.3f} µm "
              f"(reversals {p_only['exact_stop']['oscillation_count']} -> "
              f"{c['exact_stop']['oscillation_count']}); continuous "
              f"{p_only['continuous']['corner_deviation_um']:.0f} -> "
              f"{c['continuous']['corner_deviation_um']:.0f} µm")

    # the closing cell's qualitative statements, checked
    assert rel_kd < 0.01 and rel_ff < 1e-3 and kd10_bits < 1
    reversals = {k: r["oscillation_count"] for k, r in rows_ideal.items()}
    assert reversals["kd10_kff0"] == reversals["kd0_kff0"]
    assert max(dev_full.values()) - min(dev_full.values()) < 1.0  # well under one BLU (4 µm)
    td, ff = conv["Td = 1 ms"], conv["FF 90 %"]
    assert td["exact_stop"]["corner_deviation_um"] < p_only["exact_stop"]["corner_deviation_um"]
    assert td["exact_stop"]["oscillation_count"] < p_only["exact_stop"]["oscillation_count"]
    # Td = 1 ms takes 27 % off the continuous corner with the total inertia (244 -> 178 µm;
    # 50 % with the rotor's inertia only, the thesis's tau = 3.0 ms)
    assert td["continuous"]["corner_deviation_um"] \
        < 0.75 * p_only["continuous"]["corner_deviation_um"]
    assert ff["continuous"]["corner_deviation_um"] > p_only["continuous"]["corner_deviation_um"]
    assert ff["exact_stop"]["corner_deviation_um"] > p_only["exact_stop"]["corner_deviation_um"]
    """),
    md("""
    **Answer.** Read with the project's units, the thesis's settings Kd = 10 and Kff = 0.1 / 0.08
    are far too small to matter at Kp = 20480 (a derivative time of a few microseconds, a
    feed-forward of a vanishing fraction of the ideal): in the linear loop the four settings give
    the same corner deviation to within a few tenths of a percent and the same oscillation, so the
    simulation does not reproduce "Kd = 10 removes the oscillation" or "Kff = 0.08 is best". With
    the nonlinear model the four settings differ by a few tenths of a micrometre, well under one
    BLU: there the derivative term adds less than one DAC bit per encoder step, so it only
    nudges the quantised command — a quantisation effect, not a tuning one. A derivative time of
    the order of a millisecond does what the thesis expected of Kd: it damps the corner (fewer
    reversals) and reduces the deviation, at the exact-stop corner and at a continuous-path corner
    alike. Velocity feed-forward of tens of percent, which removes the servo lag
    on straights and arcs, makes the corner *worse* here: the axes then follow the reference's
    abrupt velocity change more sharply and overshoot more. The thesis's panel values may well
    mean something larger on the real control than eq. 3.23 as printed gives.
    """),
]

# ----------------------------------------------------------------------------- 3
NESTING = [
    md("""
    # Material utilisation of a carving plan, from its image and its DXF, and a quote

    **Question.** A shop without CAM nesting software has a carving (nesting) plan as an image.
    How well does the utilisation computed from the image agree with the exact one from the
    drawing (DXF), what does the segmentation see, and what would the job cost with an example
    shop configuration?

    The plan is the bundled thesis-like plan (`nesting.samples.thesis_like_plan`: a 600 x 400 mm
    sheet with 7 parts, built so that its exact utilisation is the thesis's g = 60.24 %), as
    `data/samples/thesis-like.dxf` and rendered as `data/samples/thesis-plan.png` at the thesis's
    scale E = 1.45 px/mm.
    """),
    code("""
    import matplotlib.pyplot as plt

    from metro.resources import data_path
    from nesting.read.dxf import read_dxf
    from nesting.report.plot import plot_utilisation
    from nesting.quote import load_shop_config, plot_quote, quote
    from nesting.read.raster import plot_overlay, read_plan_image
    from nesting.samples import thesis_like_plan
    from nesting.utilisation import utilisation

    PNG = data_path("samples/thesis-plan.png")
    DXF = data_path("samples/thesis-like.dxf")
    """),
    md("""
    ## 1. The image, two ways of giving its scale

    The scale is never guessed: either the sheet's size (the detected outline is 600 x 400 mm), or
    the thesis's reference distance (two pixel points 40 mm apart on the scale bar, E = e / c).
    """),
    code("""
    img_sheet = read_plan_image(PNG, sheet_mm="600x400")
    img_ref = read_plan_image(PNG, reference="14.5,617.7,72.5,617.7=40mm")
    for name, plan in (("sheet size", img_sheet), ("reference distance", img_ref)):
        print(f"{name}: E = {plan.scale.px_per_mm:.4f} px/mm ({plan.scale.to_dict()['method']}); "
              f"{len(plan.parts)} parts, {sum(len(p.holes) for p in plan.parts)} holes, "
              f"{len(plan.ignored)} ignored marks, {len(plan.problems)} problems")
    ax = plot_overlay(img_sheet)
    _ = ax.set_title("segmentation of thesis-plan.png (sheet, parts, holes, ignored marks)")
    """),
    md("""
    ## 2. Utilisation from the image and from the DXF
    """),
    code("""
    dxf_plan = read_dxf(DXF)
    u = {"image, sheet scale": utilisation(img_sheet),
         "image, reference scale": utilisation(img_ref),
         "DXF": utilisation(dxf_plan)}
    exact = thesis_like_plan().exact_utilisation
    print(f"{'source':24s} {'g [%]':>8s} {'parts':>5s} {'holes':>5s} {'cut length [mm]':>15s} "
          f"{'pierces':>7s}")
    for name, r in u.items():
        print(f"{name:24s} {r.utilisation * 100:8.3f} {r.part_count:5d} {r.hole_count:5d} "
              f"{r.cut_length_mm:15.1f} {r.pierce_count:7d}")
    print(f"{'exact (closed form)':24s} {exact * 100:8.3f}")
    print(f"{'thesis (fig. 5.5)':24s} {60.24:8.3f}")
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5))
    plot_utilisation(u["image, sheet scale"], ax=axes[0])
    axes[0].set_title("from the image")
    plot_utilisation(u["DXF"], ax=axes[1])
    axes[1].set_title("from the DXF")
    fig.tight_layout()
    """),
    md("""
    ## 3. A quote

    `data/samples/shop-example.toml` holds **example** prices, rates and a cutting table (2 mm mild
    steel by default): material for the whole sheet, machine time (cutting, pierces, rapid moves
    between parts), setup and margin.
    """),
    code("""
    config = load_shop_config(data_path("samples/shop-example.toml"))
    quotes = {name: quote(u[name], config) for name in ("image, sheet scale", "DXF")}
    for name, q in quotes.items():
        d = q.to_dict()
        print(f"{name}: {q.material} {q.thickness_mm:g} mm, material {d['material_cost']}, "
              f"machine {d['machine_cost']} ({q.machine_time_s / 60:.1f} min), setup "
              f"{d['setup_cost']}, margin {d['margin']} -> total {d['total']} {q.currency}")
    ax = plot_quote(quotes["DXF"])
    """),
    md("""
    ## Answer (numbers computed below)
    """),
    code("""
    g_img, g_dxf = u["image, sheet scale"].utilisation, u["DXF"].utilisation
    q_img, q_dxf = quotes["image, sheet scale"].total, quotes["DXF"].total
    print(f"utilisation: image {g_img * 100:.2f} %, DXF {g_dxf * 100:.2f} %, exact "
          f"{exact * 100:.2f} % (thesis 60.24 %); image - DXF = {(g_img - g_dxf) * 100:+.3f} "
          f"percentage points")
    qd = quotes["DXF"]
    print(f"quote: image {q_img} / DXF {q_dxf} {qd.currency} (difference {q_img - q_dxf}); "
          f"of the DXF's total: setup {qd.setup_cost}, material {qd.material_cost}, machine "
          f"{qd.machine_cost}, margin {qd.margin}")
    cut_img, cut_dxf = u["image, sheet scale"].cut_length_mm, u["DXF"].cut_length_mm
    print(f"cut length: image {cut_img:.1f} mm, DXF {cut_dxf:.1f} mm "
          f"({(cut_img / cut_dxf - 1) * 100:+.2f} %)")

    assert abs(g_img - g_dxf) < 0.001 and abs(g_dxf - exact) < 1e-4
    assert u["image, sheet scale"].part_count == u["DXF"].part_count
    assert abs(q_img - q_dxf) / q_dxf < 0.02 and abs(cut_img / cut_dxf - 1) < 0.02
    assert qd.setup_cost > qd.material_cost + qd.machine_cost
    """),
    md("""
    **Answer.** The image gives the same utilisation as the exact drawing to within a tenth of a
    percentage point at the thesis's modest scale of 1.45 px/mm, with the same parts and holes
    found (the overlay shows what was segmented), and both reproduce the thesis's 60.24 %. The
    quote from the image is practically the DXF's: the sheet is bought whole, so the material
    cost does not depend on the measurement at all, and the cut length measured on the image is
    within a fraction of a percent of the exact one. For a job this small the fixed setup cost
    outweighs material and machine time together, so the way to a cheaper part is batching, not
    a better nest.
    """),
]

# ----------------------------------------------------------------------------- 4
PROGRAM = [
    md("""
    # Predicting a part program's accuracy, and comparing it with a measurement

    **Question.** Given a part program and the machine's controller settings, where on the part
    will the cut deviate from the drawing, and by how much? And how does the prediction for the
    part's diameter-44 hole compare with a CMM scan of such a hole?

    The program is the bundled `data/samples/testpart1.nc` (10 mm mild steel at 2000 mm/min: a D44
    hole, a slot, a square hole in exact stop, an outer contour with a notch), simulated on the
    `mazak-stx48` preset with `feeddrive.studies.program`, then set beside a measured part with
    `metro.compare.compare` (the library behind `metro compare`).
    """),
    code("""
    import matplotlib.pyplot as plt
    import numpy as np

    from feeddrive.cnc.gcode import read_gcode
    from feeddrive.machine.params import load_machine
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.plot.program import plot_deviation_map
    from feeddrive.studies.program import feature_table, simulate_program
    from metro.fit.circle import fit_circle
    from metro.compare.compare import compare
    from metro.io.predicted import PredictedContour
    from metro.evaluate.diagnose import diagnose, ellipse_axis_deg
    from metro.evaluate.harmonics import harmonics
    from metro.io import read_points
    from metro.resources import data_path
    from metro.evaluate.roundness import compare_nominal, parse_nominal, radial_profile

    machine = load_machine("mazak-stx48")
    program = read_gcode(data_path("samples/testpart1.nc"))
    plan = plan_program(program, machine)
    reference = sample_plan(plan, ts_s=machine.cnc.ts_s)
    sim = simulate_program(plan, reference, machine)
    s = sim.summary()
    print(f"{len(program.moves)} moves, {len(program.problems)} reader warnings; program time "
          f"{s['duration_s']:.1f} s; Kv = {s['kv_per_s']['x']:.2f} 1/s; contour error on the "
          f"cut: max |e| {s['contour_error_um']['max_abs']:.0f} µm, RMS "
          f"{s['contour_error_um']['rms']:.0f} µm")
    """),
    md("""
    ## 1. Predicted deviation map and feature table

    Colour: the contour error (signed distance to the programmed path, + left of travel),
    drawn magnified. The feature table reports every arc (radius error, roundness about the
    programmed centre), every corner and every straight.
    """),
    code("""
    fig, ax = plt.subplots(figsize=(10, 7))
    plot_deviation_map(sim, ax=ax)

    features = feature_table(sim)
    for f in features:
        if f["feature"] == "arc":
            print(f"line {f['line']:3d} arc R {f['radius_mm']:g} mm: radius error "
                  f"{f['radius_error_um']:+.1f} µm, roundness {f['roundness_um']:.1f} µm")
        elif f["feature"] == "corner":
            print(f"line {f['line']:3d} corner {f['turn_deg']:+.0f}° at {f['vertex_mm']}: "
                  f"{f['deviation_um']:+.1f} µm")
    straights = [f for f in features if f["feature"] == "straight"]
    worst = max(straights, key=lambda f: abs(f["max_deviation_um"]))
    print(f"largest deviation on a straight: {worst['max_deviation_um']:+.1f} µm (line "
          f"{worst['line']})")
    """),
    md("""
    ## 2. `metro compare`: the predicted part beside a measured one

    The "measured" part here is **synthetic**, made in this notebook so that the answer is known:
    the same program cut on a machine whose Y gain is 5 % higher than the preset's (simulated
    the same way), every 20th sample of the cut taken as a CMM point, 1 µm of probing noise, and
    the part lying on the CMM table rotated by 0.3° and shifted by (0.8, -0.5) mm. `compare`
    aligns the measured points to the programmed path (rigid best fit), identifies the features
    from the program's segments and evaluates each one twice with the same metro functions.
    """),
    code("""
    KPX = machine.axis("x").controller.kp
    cut_on_other_machine = simulate_program(plan, reference, machine,
                                            kp={"x": KPX, "y": 1.05 * KPX})
    rng = np.random.default_rng(1234)
    rows = np.flatnonzero(cut_on_other_machine.cutting)[::20]
    pts = np.column_stack([cut_on_other_machine.x_mm[rows], cut_on_other_machine.y_mm[rows]])
    pts = pts + rng.normal(0.0, 0.001, pts.shape)
    a = np.radians(0.3)
    on_cmm = pts @ np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]).T + [0.8, -0.5]

    contour = PredictedContour(t_s=reference.t_s, x_ref_mm=reference.x_mm,
                               y_ref_mm=reference.y_mm, x_mm=sim.x_mm, y_mm=sim.y_mm,
                               segment=reference.segment, contour_error_um=sim.contour_error_um,
                               cut=sim.cutting, source="testpart1.nc (simulated)")
    comparison = compare(on_cmm, contour)
    doc = comparison.to_dict()
    al = doc["alignment"]
    print(f"{len(on_cmm)} measured points; alignment: rotation {al['rotation_deg']:+.3f}°, "
          f"translation ({al['translation_mm'][0]:+.4f}, {al['translation_mm'][1]:+.4f}) mm, "
          f"RMS {al['rms_um']:.1f} µm")
    print(f"{'feature':26s} {'quantity':26s} {'measured':>9s} {'predicted':>9s}")
    for f in doc["features"]:
        if f["measured"] is None or f["predicted"] is None:
            print(f"{f['name']:26s} (not compared: {f['note']})")
            continue
        m, p = f["measured"], f["predicted"]
        if f["kind"] == "circle":
            pairs = [("radius error [µm]", m["radius_error_um"], p["radius_error_um"]),
                     ("RONt MZCI [µm]", m["ront_mzci_um"], p["ront_mzci_um"]),
                     ("2-lobe amplitude [µm]", m["ellipse"]["amplitude_um"],
                      p["ellipse"]["amplitude_um"]),
                     ("2-lobe major axis [°]", m["ellipse"]["major_axis_deg"],
                      p["ellipse"]["major_axis_deg"])]
        elif f["kind"] == "corner":
            pairs = [("corner deviation [µm]", m["corner_deviation_um"],
                      p["corner_deviation_um"])]
        else:
            pairs = [("straightness [µm]", m["straightness_um"], p["straightness_um"])]
        for q, mv, pv in pairs:
            print(f"{f['name']:26s} {q:26s} {mv:9.1f} {pv:9.1f}")
    circle_cmp = next(fc for fc in comparison.features if fc.feature.kind == "circle")
    """),
    md("""
    ## 3. The D44 hole against a CMM-like sample

    The bundled measured hole lies in its own coordinates, not the part's, so it is compared
    directly with metro's circle evaluation rather than with `compare`: the predicted hole (the
    simulated tool path of the full-circle move, every 10th sample, without the lead-in mark: 5°
    either side of the start point) and the measured cloud go through the same chain —
    least-squares circle against the nominal D44, roundness, 2-UPR ellipse and diagnosis.

    The measured cloud is the bundled `data/samples/hole-d44.csv`, a **synthetic** CMM scan
    written by `python -m metro.samples` (a D44 hole with a Y axis lagging by 0.3 ms, a kerf
    radius error, probing noise, reversal spikes) in the hole's own coordinates, independent of
    this simulation; with the centre fitted, the two are compared without aligning coordinates.
    """),
    code("""
    hole = next(f for f in features if f["feature"] == "arc" and f["full_circle"])
    arc = plan.moves[hole["index"]].move.segment
    on_hole = np.flatnonzero(sim.cutting & (reference.segment == hole["index"]))
    predicted = np.column_stack([sim.x_mm[on_hole], sim.y_mm[on_hole]])[::10]
    # leave out the lead-in mark, as a CMM evaluation would: +-LEAD_IN_DEG about the start point
    LEAD_IN_DEG = 5.0
    centre = np.asarray(arc.centre_mm)
    start = np.degrees(arc.start_angle_rad)
    polar = np.degrees(np.arctan2(predicted[:, 1] - centre[1], predicted[:, 0] - centre[0]))
    predicted = predicted[np.abs((polar - start + 180.0) % 360.0 - 180.0) > LEAD_IN_DEG]
    measured = read_points(data_path("samples/hole-d44.csv")).points
    NOMINAL = parse_nominal("D44")


    def evaluate(points):
        lsci = fit_circle(points)
        nominal = compare_nominal(points, NOMINAL, lsci=lsci)
        prof = radial_profile(points, center_mm=lsci.center_mm, radius_mm=lsci.radius_mm)
        h = harmonics(prof.angle_rad, prof.deviation_mm)
        return {"profile": prof, "diameter_error_um": nominal.diameter_error_um,
                "ront_um": lsci.ront_um, "ellipse_um": h.amplitude(2),
                "ellipse_axis_deg": ellipse_axis_deg(h),
                "findings": diagnose(prof, direction="ccw", feed_mm_min=2000.0)}


    side = {"predicted (testpart1.nc, line %d)" % hole["line"]: evaluate(predicted),
            "measured (hole-d44.csv, synthetic)": evaluate(measured)}
    print(f"{'':38s} {'dD [µm]':>8s} {'RONt [µm]':>9s} {'2 UPR [µm]':>10s} {'axis [°]':>8s}")
    for name, r in side.items():
        print(f"{name:38s} {r['diameter_error_um']:+8.1f} {r['ront_um']:9.1f} "
              f"{r['ellipse_um']:10.1f} {r['ellipse_axis_deg']:8.1f}")
        for f in r["findings"]:
            print(f"    - {f.kind}: {f.evidence}")

    fig, ax = plt.subplots(figsize=(9, 4))
    for name, r in side.items():
        p = r["profile"]
        ax.plot(np.degrees(p.angle_rad), p.deviation_mm * 1e3, label=name)
    ax.set_xlabel("polar angle about the LSCI centre [°]")
    ax.set_ylabel("radial deviation from the LSCI [µm]")
    ax.set_xticks(range(0, 361, 45))
    ax.grid(alpha=0.3)
    _ = ax.legend(fontsize="small")
    """),
    md("""
    ## Answer (numbers computed below)
    """),
    code("""
    corners = [f for f in features if f["feature"] == "corner"]
    g64 = [abs(f["deviation_um"]) for f in corners if abs(f["turn_deg"]) == 90
           and abs(f["deviation_um"]) > 60]
    g61 = [abs(f["deviation_um"]) for f in corners if abs(f["turn_deg"]) == 90
           and abs(f["deviation_um"]) <= 60]
    pr, me = side.values()
    print(f"continuous-path (G64) 90° corners: {min(g64):.0f}-{max(g64):.0f} µm "
          f"({len(g64)} corners); exact-stop (G61) corners of the square hole: "
          f"{min(g61):.0f}-{max(g61):.0f} µm ({len(g61)} corners); straights up to "
          f"{abs(worst['max_deviation_um']):.0f} µm")
    print(f"D44 hole: predicted diameter error {pr['diameter_error_um']:+.1f} µm, RONt "
          f"{pr['ront_um']:.1f} µm, 2 UPR {pr['ellipse_um']:.1f} µm at "
          f"{pr['ellipse_axis_deg']:.0f}°; measured {me['diameter_error_um']:+.1f} µm, "
          f"{me['ront_um']:.1f} µm, {me['ellipse_um']:.1f} µm at {me['ellipse_axis_deg']:.0f}°")

    cm, cp = circle_cmp.measured.to_dict(), circle_cmp.predicted.to_dict()
    print(f"metro compare: placement recovered as {al['rotation_deg']:+.3f}° (undoing the +0.300° "
          f"placement); "
          f"D44 ellipse measured {cm['ellipse']['amplitude_um']:.1f} µm at "
          f"{cm['ellipse']['major_axis_deg']:.0f}°, predicted "
          f"{cp['ellipse']['amplitude_um']:.1f} µm at {cp['ellipse']['major_axis_deg']:.0f}°")
    assert abs(al["rotation_deg"] + 0.3) < 0.05
    assert abs(cm["ellipse"]["major_axis_deg"] - 45) < 20
    assert abs(cp["ellipse"]["major_axis_deg"] - 135) < 20
    assert min(g64) > 1.5 * max(g61)
    arcs = [f for f in features if f["feature"] == "arc"]
    assert min(g64) > max([abs(worst["max_deviation_um"])]
                          + [max(-f["radius_min_um"], f["radius_max_um"]) for f in arcs])
    assert me["diameter_error_um"] > 0 > pr["diameter_error_um"]
    assert all(abs(r["ellipse_axis_deg"] - 135) < 15 for r in (pr, me))
    assert 1 / 3 < pr["ellipse_um"] / me["ellipse_um"] < 3 and pr["ront_um"] > me["ront_um"]
    """),
    md("""
    **Answer.** The prediction puts the largest deviations of this program at the continuous-path
    (G64) corners, where the servo lag cuts the corner — about twice as much as at the
    exact-stop corners of the square hole and more than anywhere on the straights or arcs; a
    stronger corner slow-down (G64 P tolerance or exact stop) is where accuracy is to be won.
    The preset's Fanuc-type corner deceleration (`[cnc.lookahead] model = "angle"`, 600 mm/min
    per axis) already takes these corners at 10 mm/s instead of the programmed 33 mm/s; with
    the feed kept through them (`--lookahead keep`, the thesis's continuous mode) the same
    corners deviate 189–206 µm instead of 73–88 µm.
    `metro compare` recovers how the (synthetic) measured part lay on the CMM table and puts each
    feature's measured and predicted values side by side; on the D44 hole the measured ellipse
    lies on the other diagonal than the predicted one, the signature of the Y gain that was raised
    on the machine that cut it — a measurement shows when the machine is not set as the
    prediction assumes. Against the independent CMM-like hole sample, the simulated machine
    predicts a small radius loss, an ellipse of a few micrometres on the 135° diagonal (the Y
    axis, with its larger friction, lagging) and friction steps at the quadrant crossings that
    dominate its roundness. The measured (synthetic) cloud is larger — its kerf compensation is not
    part of the servo model — and rounder, and it shows a 135° ellipse of the same kind and order
    of size: prediction and measurement agree in kind, while the size of each effect on a
    particular machine still needs the measurement.
    """),
]

NOTEBOOKS = {
    "circle-servo-mismatch.ipynb": CIRCLE,
    "corner-tuning.ipynb": CORNER,
    "utilisation-quote.ipynb": NESTING,
    "program-prediction.ipynb": PROGRAM,
}


def build(cells: list[tuple[str, str]]) -> nbformat.NotebookNode:
    """A v4 notebook of ``cells`` with stable cell ids, no outputs, the python3 kernel."""
    nb = new_notebook()
    nb.metadata = {
        "kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python",
                       "name": "python3"},
        "language_info": {"name": "python"},
    }
    for i, (kind, text) in enumerate(cells):
        cell = new_markdown_cell(text) if kind == "markdown" else new_code_cell(text)
        cell.id = f"cell-{i:02d}"
        nb.cells.append(cell)
    nbformat.validate(nb)
    return nb


def render(cells: list[tuple[str, str]]) -> str:
    """The notebook's file text."""
    return nbformat.writes(build(cells)) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 when a notebook differs from what would be written")
    parser.add_argument("--out", type=Path, default=HERE, help="folder (default: notebooks/)")
    args = parser.parse_args(argv)
    stale = []
    for name, cells in NOTEBOOKS.items():
        target = args.out / name
        text = render(cells)
        if args.check:
            if not target.exists() or target.read_text(encoding="utf-8") != text:
                stale.append(name)
        else:
            target.write_text(text, encoding="utf-8")
    if stale:
        sys.stderr.write("out of date: " + ", ".join(stale) + "\n")
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
