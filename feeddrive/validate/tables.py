"""Tables 5.4 and 5.5 of the thesis, and the model stand-ins for their quotas.

Part of :func:`feeddrive.validate.report.validate_thesis`:

- :func:`table_5_4_rows`: the measured quotas (not reproducible: CMM data of a part whose
  drawing is missing); :func:`kpy_quotas`, :func:`quota_deviations_um` read the table for
  the claims about it.
- :func:`quota_rectangle`: what our model does to straight-edge quotas, on a synthetic
  15 x 85 mm rectangle; :func:`dead_band_um` the friction dead band behind it.
- :func:`table_5_5_rows`: the excerpt's circle fits (:func:`metro.fit.circle.fit_circle`,
  LSCI) with the radius's standard error (:func:`lsci_radius_std_error_mm`), and the
  claim ``exp-circle`` set beside our circle study.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from feeddrive.errors import InputError
from feeddrive.validate.report import Row, StudyRows, read_thesis_csv, verdict

__all__ = ["QUOTA_RECTANGLE_GCODE", "QUOTA_KPY", "T55_SKIP", "kpy_quotas",
           "quota_deviations_um", "dead_band_um", "quota_rectangle", "table_5_4_rows",
           "lsci_radius_std_error_mm", "table_5_5_rows"]


#: a synthetic stand-in for the quotas of table 5.4 (test part 1's drawing is missing): a
#: 15 x 85 mm rectangle cut in G64 at F = 2000 mm/min; width along X, height along Y
QUOTA_RECTANGLE_GCODE = """G21 G90 G17 G94
G64
G00 X0 Y0
M03
G01 X15. F2000.
Y85.
X0.
Y0.
M05
"""
QUOTA_KPY = (2730.7, 3726.84, 4096.05)


def dead_band_um(machine: Any, axis: str, *, kp: float) -> float:
    """Half-width of the friction dead band of a P loop at standstill [µm].

    The axis stops where the command ``Kp Kc e`` (V, with ``e`` in mm) drives the
    current ``Mc / Kt`` that just balances the Coulomb moment ``Mc``
    (:func:`feeddrive.machine.moments.coulomb_moment_nm`): ``i = Ka u / R`` at rest, so
    ``e = Mc R / (Kt Ka Kp Kc)``.
    """
    from feeddrive.machine import derived, moments

    ax = machine.axis(axis)
    mc = moments.coulomb_moment_nm(ax)
    u = mc / ax.motor.kt_nm_per_a * ax.motor.r_ohm / derived.ka(ax.motor, ax.speed_loop,
                                                                 machine.dac)
    return u / (kp * derived.kc_v_per_bit(machine.dac)) * 1000.0


def quota_rectangle(machine: Any, *, kpy: float, kpx: float = 2730.7,
                    ideal: bool = False) -> dict[str, float]:
    """Simulated width and height error [µm] of :data:`QUOTA_RECTANGLE_GCODE`.

    Width: mean x on the middle of the right edge minus that of the left edge, minus
    15 mm; height: the same in y on the top and bottom edges, minus 85 mm (Kd = Kff = 0).
    """
    from feeddrive.cnc.gcode import parse_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.studies.program import simulate_program

    prog = parse_gcode(QUOTA_RECTANGLE_GCODE, source="quota-rectangle")
    plan = plan_program(prog, machine)
    ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
    sim = simulate_program(plan, ref, machine, kp={"x": kpx, "y": kpy}, kd=0.0, kff=0.0,
                           ideal=ideal)
    x, y = sim.x_mm, sim.y_mm
    tol = 0.05  # mm: selects the samples on an edge (the deviations are µm)
    mid_y = (y > 20.0) & (y < 65.0)
    mid_x = (x > 4.0) & (x < 11.0)
    right, left = mid_y & (np.abs(x - 15.0) < tol), mid_y & (np.abs(x) < tol)
    top, bottom = mid_x & (np.abs(y - 85.0) < tol), mid_x & (np.abs(y) < tol)
    if not all(np.any(sel) for sel in (right, left, top, bottom)):
        raise InputError("quota rectangle: the simulated path left the edges by > 50 µm")
    return {"kpy": float(kpy),
            "width_error_um": float((x[right].mean() - x[left].mean() - 15.0) * 1000.0),
            "height_error_um": float((y[top].mean() - y[bottom].mean() - 85.0) * 1000.0)}


def kpy_quotas() -> tuple[list[dict], dict[str, float]]:
    """Table 5.4's rows and the nominal value of each quota [mm]."""
    rows = read_thesis_csv("table-5-4-quotas.csv")
    nominal = {r["quota"]: float(r["nominal_mm"]) for r in read_thesis_csv(
        "table-5-4-nominal.csv")}
    return rows, nominal


def quota_deviations_um() -> list[dict[str, float]]:
    """|measured - nominal| [µm] of each quota, per setting of table 5.4."""
    rows, nominal = kpy_quotas()
    return [{q: abs(float(r[f"quota{q}_mm"]) - nominal[q]) * 1000.0 for q in nominal}
            for r in rows]


# ------------------------------------------------------------------ table 5.4
def table_5_4_rows() -> list[Row]:
    """The measured quotas of table 5.4: measurements, not reproducible by simulation."""
    rows, nominal = kpy_quotas()
    out = []
    for r in rows:
        for q, nom in nominal.items():
            out.append(Row(
                id=f"t54-s{r['setting']}-q{q}", kind="measurement",
                quantity=f"quota {q} (nominal {nom:g} mm), Kpx = {r['kp_x']}, Kpy = {r['kp_y']}",
                source="table 5.4", thesis=float(r[f"quota{q}_mm"]), ours=None, unit="mm",
                verdict="differs",
                reason="not reproducible: CMM measurement of test part 1 (its drawing, "
                       "fig. 5.3, and cut program are missing); see exp-kpy for the trend"))
    return out


# ------------------------------------------------------------------ table 5.5
def _outlines() -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for r in read_thesis_csv("table-5-5-excerpt.csv"):
        d = out.setdefault(r["outline"], {"kp_x": r["kp_x"], "kp_y": r["kp_y"], "points": []})
        d["points"].append((float(r["x_mm"]), float(r["y_mm"])))
    for d in out.values():
        d["points"] = np.asarray(d["points"], dtype=float)
    return out


def lsci_radius_std_error_mm(points: Any, center_mm: Any, radius_mm: float) -> float:
    """Standard error of the LSCI radius from the Jacobian of the geometric fit.

    ``cov = s² (JᵀJ)⁻¹`` with rows ``J = [-(x-a)/r, -(y-b)/r, -1]`` and
    ``s² = RSS / (n - 3)`` (NaN for fewer than 4 points).
    """
    p = np.asarray(points, dtype=float)
    d = p - np.asarray(center_mm, dtype=float)
    rho = np.hypot(d[:, 0], d[:, 1])
    if p.shape[0] < 4:
        return float("nan")
    jac = np.column_stack([-d[:, 0] / rho, -d[:, 1] / rho, -np.ones_like(rho)])
    res = rho - radius_mm
    s2 = float(res @ res) / (p.shape[0] - 3)
    cov = s2 * np.linalg.pinv(jac.T @ jac)
    return float(math.sqrt(max(cov[2, 2], 0.0)))


#: points of each measured outline used for the radial deviation about (0, 0): the first
#: three rise 30-350 µm outward (the lead-in of the cut, or the spline's end)
T55_SKIP = 3


def table_5_5_rows(machine: Any, *, quick: bool = False) -> StudyRows:
    """Circle fits to the table 5.5 excerpt and what 9 points allow.

    Rows: the LSCI radius of the standard circle and of each measured outline (against
    R = 22 mm), and the claim ``exp-circle``. The outlines' radial deviation about the
    nominal centre (0, 0), from point 4 on, is set beside our circle study at R = 22 mm,
    F = 2000 mm/min with the outline's Kpx, Kpy, sampled over the same polar angles.
    """
    from feeddrive.studies.circle import CircleSettings, circle_study
    from metro.fit.circle import fit_circle

    nominal_r = 22.0
    out_rows: list[Row] = []
    fits: dict[str, Any] = {}
    studies: dict[str, Any] = {}
    for name, d in _outlines().items():
        p = d["points"]
        fit = fit_circle(p, method="lsci")
        se = lsci_radius_std_error_mm(p, fit.center_mm, fit.radius_mm)
        ang = np.degrees(np.arctan2(p[:, 1] - fit.center_mm[1], p[:, 0] - fit.center_mm[0]))
        span = float(np.ptp(np.unwrap(np.radians(ang))) * 180.0 / math.pi)
        polar = np.degrees(np.arctan2(p[:, 1], p[:, 0]))
        dev0 = (np.hypot(p[:, 0], p[:, 1]) - nominal_r) * 1000.0
        entry = {"n_points": int(p.shape[0]), "lsci": fit.to_dict(),
                 "radius_std_error_mm": se, "arc_span_deg": span,
                 "polar_angle_deg": [float(polar.min()), float(polar.max())],
                 "radial_deviation_about_origin_um": [float(v) for v in dev0],
                 "kp_x": d["kp_x"], "kp_y": d["kp_y"], "points_mm": p.tolist()}
        if name == "standard":
            ok = abs(fit.radius_mm - nominal_r) <= 2.0 * se
            reason = (f"within 2 standard errors (± {se * 1000:.2g} µm from {p.shape[0]} points "
                      f"over {span:.0f}°); the printed points lie {dev0.mean():.3g} ± "
                      f"{dev0.std():.2g} µm outside R = 22 about (0, 0)")
        else:
            ok = abs(fit.radius_mm - nominal_r) <= 2.0 * se
            reason = (f"{p.shape[0]} points over {span:.0f}° of arc: the free LSCI radius is "
                      f"ill-conditioned (± {se:.2g} mm); the excerpt cannot give the "
                      "outline's size, roundness or ellipse")
            kpy = float(d["kp_y"])
            kpx = float(d["kp_x"])
            st = circle_study(machine, CircleSettings(radius_mm=nominal_r, kp=kpx, kpy=kpy,
                                                      kd=0.0, kff=0.0, revolutions=1.0))
            studies[f"circle_t55_{name}"] = st
            th = np.degrees(np.arctan2(st.position_mm[:, 1], st.position_mm[:, 0]))
            lo, hi = float(polar[T55_SKIP:].min()), float(polar[T55_SKIP:].max())
            sel = st.settled & (th >= lo) & (th <= hi)
            entry["measured_mean_um"] = float(dev0[T55_SKIP:].mean())
            entry["simulated_mean_um"] = float(st.radial_error_um[sel].mean())
            entry["simulated_ellipse"] = dict(st.summary["ellipse"])
        fits[name] = entry
        out_rows.append(Row(
            id=f"t55-{name}-radius", kind="measurement",
            quantity=f"LSCI radius of the {'standard circle' if name == 'standard' else 'outline ' + name} "  # noqa: E501
                     f"({p.shape[0]} points)", source="table 5.5", thesis=nominal_r,
            ours=float(fit.radius_mm), unit="mm", verdict=verdict(ok), reason=reason))
    meas = [fits[k]["measured_mean_um"] for k in ("1", "2", "3")]
    sim = [fits[k]["simulated_mean_um"] for k in ("1", "2", "3")]
    closer = all(abs(meas[k]) < abs(meas[0]) for k in (1, 2))
    same_dir = all(np.sign(meas[k] - meas[0]) == np.sign(sim[k] - sim[0]) for k in (1, 2))
    rec = {r["id"]: r for r in read_thesis_csv("simulation-claims.csv")}.get("exp-circle")
    if rec is not None:
        out_rows.append(Row(
            id="exp-circle", kind="claim", quantity=f"{rec['claim']} ({rec['setting']})",
            source=rec["source"], thesis=rec["claim"],
            ours=" / ".join(f"{v:+.0f}" for v in meas), unit="um", verdict=verdict(closer),
            reason=(f"mean radial deviation about (0, 0) of points {T55_SKIP + 1}+ of outlines "
                    f"1/2/3 ({fits['1']['polar_angle_deg'][0]:.0f}..."
                    f"{fits['1']['polar_angle_deg'][1]:.0f}°): agrees if outlines 2 and 3 are "
                    "closer to R = 22 than outline 1; our simulation there: "
                    + " / ".join(f"{v:+.0f}" for v in sim) + " µm ("
                    + ("same" if same_dir else "opposite")
                    + " direction of change with Kpy: the 45° ellipse)")))
    notes = ["table 5.5: the outlines are taken as centred on (0, 0) (their points lie "
             "21.9-22.3 mm from it); only 8-9 points of one arc are printed"]
    return StudyRows(rows=out_rows, studies=studies, notes=notes, fits=fits)
