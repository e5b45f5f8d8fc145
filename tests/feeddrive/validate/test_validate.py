"""``feeddrive.validate.report``: the thesis reproduced, row by row.

The constants are checked against the printed digits (rounding or truncating ours to
the printed decimals must give them) and a few against closed forms computed here;
the claim rows must carry what a direct call of the study function gives (same
settings), so that ``ours`` is computed, not typed in. Their verdicts are whatever the
physics says; we test that they follow the stated criterion.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.validate.evaluators import KP_2000, KP_15000
from feeddrive.validate.report import (
    ROW_KEYS,
    Row,
    printed_agrees,
    printed_shown,
    read_thesis_csv,
    validate_thesis,
)
from feeddrive.validate.tables import lsci_radius_std_error_mm


@pytest.fixture(scope="module")
def mazak():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def report(mazak):
    return validate_thesis(mazak, quick=True)


def rows_of(report, kind):
    return [r for r in report.rows if r.kind == kind]


# ---------------------------------------------------------------- printed digits
def test_printed_digits_round_or_truncate():
    assert printed_agrees(85.5758, "85.57")  # truncated (the text's Ub)
    assert printed_agrees(85.5758, "85.58")  # rounded
    assert not printed_agrees(85.5758, "85.56")
    assert not printed_agrees(5.00347, "5.0036")
    assert printed_agrees(0.0014956312, "14.9563e-4")  # exponent: 8 decimals
    assert not printed_agrees(0.0014957, "14.9563e-4")
    assert not printed_agrees(float("nan"), "1.0")
    assert printed_shown(2730.6666, "2730.7") == ("2730.7", "2730.6")


@settings(max_examples=60, deadline=None)
@given(st.integers(min_value=-10**9, max_value=10**9), st.integers(min_value=0, max_value=6))
def test_a_value_agrees_with_its_own_print_and_not_two_digits_off(digits, decimals):
    text = f"{digits / 10**decimals:.{decimals}f}"
    value = float(text)
    assert printed_agrees(value, text)
    off = f"{value + 2 * 10.0**-decimals:.{decimals}f}"
    assert not printed_agrees(value, off)


def test_malformed_csv_line_is_named(tmp_path, monkeypatch):
    import metro.resources

    bad = tmp_path / "thesis" / "bad.csv"
    bad.parent.mkdir()
    bad.write_bytes(b"# comment\na,b,c\n1,2,3\n4,5\n")
    monkeypatch.setattr(metro.resources, "data_path", lambda rel: tmp_path / rel)
    with pytest.raises(InputError, match=r"thesis/bad.csv line 4: expected 3 fields"):
        read_thesis_csv("bad.csv")


def test_printed_rejects_non_number():
    with pytest.raises(InputError, match="expected a number"):
        printed_agrees(1.0, "abc")


# ---------------------------------------------------------------- constants
def test_every_constant_agrees_to_the_printed_digits(report):
    table = read_thesis_csv("chapter4-numbers.csv")
    consts = rows_of(report, "constant")
    assert [r.id for r in consts] == [t["symbol"] for t in table]
    for r, t in zip(consts, table, strict=True):
        assert r.verdict == "agrees", (r.id, r.ours, t["value"], r.reason)
        assert printed_agrees(r.ours, t["value"])
        assert r.difference == pytest.approx(r.ours - float(t["value"]), abs=1e-15)
    assert report.constants_agree


def test_preset_holds_the_printed_machine_data(report, mazak):
    table = read_thesis_csv("chapter4-inputs.csv")
    rows = rows_of(report, "input")
    assert [r.id for r in rows] == [f"in-{t['symbol']}" for t in table]
    assert all(r.verdict == "agrees" for r in rows), [r.id for r in rows if r.verdict != "agrees"]
    assert report.row("in-J").ours == mazak.axis("x").motor.j_kgm2 == 0.0026
    assert report.row("in-stroke_y").ours == 1270.0  # table 5.1, the Y axis's field


def test_preset_value_names_a_missing_field(mazak):
    from feeddrive.validate.report import preset_value

    assert preset_value(mazak, "dac.bits") == 16.0
    with pytest.raises(InputError, match="field 'x.motor.nope'"):
        preset_value(mazak, "x.motor.nope")


def test_constants_against_closed_forms(report):
    # chapter 4 data: Kemf 0.2 V s/rad, 4000 rpm, R 0.18 ohm, I 10 A; DAC 10 V, 16 bits
    ub = 0.2 * 4000 * math.pi / 30 + 0.18 * 10
    kc = 10 / 2**15
    assert report.row("Ub").ours == pytest.approx(ub, rel=1e-12)
    assert report.row("Kc").ours == pytest.approx(kc, rel=1e-12)
    assert report.row("Kp_2000").ours == pytest.approx(2000 * 10 / 24000 / kc, rel=1e-12)
    # 4.14 as written: rho L pi d^4 / 16, steel 7800 kg/m3, L 2.5 m, d 25 mm
    assert report.row("Jsb").ours == pytest.approx(7800 * 2.5 * math.pi * 0.025**4 / 16,
                                                   rel=1e-9)
    # 4.18: eps = 2 pi a / p, a = 1.5 m/s2, p = 10 mm
    assert report.row("eps_rapid").ours == pytest.approx(2 * math.pi * 1.5 / 0.01, rel=1e-12)


def test_truncated_constant_says_so(report):
    assert "truncat" in report.row("Ub").reason  # 85.5758 shows 85.58 rounded
    assert report.row("Kp_15000").reason == ""  # 20480 exactly


def test_changed_preset_makes_a_constant_differ(mazak):
    from feeddrive.validate.report import constant_rows

    m = load_machine("mazak-stx48", overrides=("axes.x.motor.r_ohm=0.2",))
    ub = {r.id: r for r in constant_rows(m)}["Ub"]
    assert ub.verdict == "differs" and "not 85.57" in ub.reason


# ---------------------------------------------------------------- rows and keys
def test_row_keys_and_verdicts(report):
    for r in report.rows:
        d = r.to_dict()
        assert set(ROW_KEYS) <= set(d)
        assert d["verdict"] in ("agrees", "differs")
        if d["verdict"] == "differs":
            assert d["reason"], r.id


def test_row_rejects_unknown_verdict_and_kind():
    with pytest.raises(InputError, match="agrees, differs"):
        Row(id="a", kind="claim", quantity="q", source="s", thesis=1.0, ours=1.0, unit="",
            verdict="ok")
    with pytest.raises(InputError, match="constant, claim, measurement"):
        Row(id="a", kind="x", quantity="q", source="s", thesis=1.0, ours=1.0, unit="",
            verdict="agrees")


def test_missing_data_file():
    with pytest.raises(InputError, match="thesis/nope.csv"):
        read_thesis_csv("nope.csv")


def test_every_claim_has_a_row(report):
    ids = [r["id"] for r in read_thesis_csv("simulation-claims.csv")]
    claim_ids = {r.id for r in rows_of(report, "claim")}
    assert set(ids) == claim_ids
    for cid in ("step-kd10", "circle-kpy15-reduces", "corner-kff", "corner-kd10"):
        assert cid in claim_ids


# ---------------------------------------------------------------- claims = the studies
def test_positioning_claims_come_from_the_study(report, mazak):
    from feeddrive.studies.positioning import run_positioning

    st = run_positioning(mazak, kp=KP_15000, kd=0.0, kff=0.0)
    assert report.row("pos-final-error").ours == st.metrics(0)["final_positioning_error_um"]
    assert report.row("pos-accel-max").ours == st.metrics(0)["acceleration_max_m_s2"]
    step = run_positioning(mazak, kp=KP_15000, kd=0.0, kff=0.0, speed_step_rad_s=1.0)
    ov = step.speed_metrics[1]["speed_overshoot_percent"]  # the Kd = 10 companion
    assert step.kd_values[1] == 10.0
    row = report.row("step-kd10")
    assert row.ours == pytest.approx(ov, rel=1e-12)
    assert row.verdict == ("agrees" if ov < 5.0 else "differs")
    assert "µs" in row.reason  # the derivative time the panel Kd means


def test_circle_claims_come_from_the_study(report, mazak):
    from feeddrive.studies.circle import CircleSettings, circle_study

    base = circle_study(mazak, CircleSettings(kp=KP_2000, kd=0.0, kff=0.0, revolutions=0.5))
    k15 = circle_study(mazak, CircleSettings(kp=KP_2000, kpy=1.5 * KP_2000, kd=0.0, kff=0.0,
                                             revolutions=0.5))
    a = base.summary["contour_error_um"]["max_abs"]
    b = k15.summary["contour_error_um"]["max_abs"]
    assert report.row("circle-deviation").ours == pytest.approx(a, rel=1e-12)
    assert report.row("circle-kpy15-dev").ours == pytest.approx(b, rel=1e-12)
    red = report.row("circle-kpy15-reduces")
    assert red.ours == pytest.approx(b - a, rel=1e-12)
    assert red.verdict == ("agrees" if b < a else "differs")
    fe_y = report.row("circle-kpy15-fe")
    assert fe_y.ours == pytest.approx(k15.summary["axis_deviation_um"]["y_max"], rel=1e-12)
    assert fe_y.verdict == ("agrees" if fe_y.ours < 22.0 else "differs")


def test_corner_claims_come_from_the_study(report, mazak):
    from feeddrive.studies.corner import corner_study
    from feeddrive.studies.corner_settings import CornerSettings

    st = corner_study(mazak, CornerSettings(kp=KP_15000, kd=0.0, kff=0.0, corner="outer",
                                            mode="both"))
    sw = {r["label"]: r for r in st.summary["sweep"]["exact_stop"]}
    assert report.row("corner-deviation").ours == pytest.approx(
        sw["kd0_kff0"]["corner_deviation_um"], rel=1e-12)
    # Kff is judged on what it changes: the Y following error (issue 15, item 3)
    y = {k: sw[lab]["following_error_um"]["y_max"] for k, lab in (
        (0.0, "kd10_kff0"), (0.1, "kd10_kff0.1"), (0.08, "kd10_kff0.08"))}
    row = report.row("corner-kff")
    best = min(y, key=y.get)
    unique = all(y[best] < 0.99 * v for k, v in y.items() if k != best)
    assert row.ours == (best if unique else "none (equal within 1 %)")
    assert row.verdict == ("agrees" if unique and best == 0.08 else "differs")


def test_not_reproducible_rows_have_no_ours(report):
    for rid in ("utilisation", "scale-factor", "t54-s1-q15"):
        r = report.row(rid)
        assert r.ours is None and r.verdict == "differs"
        assert r.reason.startswith("not reproducible")


# ---------------------------------------------------------------- tables 5.4 and 5.5
def test_table_5_4_rows_are_the_printed_quotas(report):
    t = read_thesis_csv("table-5-4-quotas.csv")
    rows = [r for r in report.rows if r.id.startswith("t54-")]
    assert len(rows) == 3 * len(t)
    assert report.row("t54-s2-q16").thesis == float(t[1]["quota16_mm"])
    # exp-kpy counts quotas closer to nominal at both larger Kpy, from the same table
    nom = {"15": 15.0, "16": 15.0, "19": 85.0}
    dev = [{q: abs(float(r[f"quota{q}_mm"]) - n) for q, n in nom.items()} for r in t]
    n = sum(dev[1][q] < dev[0][q] and dev[2][q] < dev[0][q] for q in nom)
    assert report.row("exp-kpy").ours == n


def test_table_5_5_fits_use_metro_lsci(report):
    from metro.fit.circle import fit_circle

    pts = np.array([[float(r["x_mm"]), float(r["y_mm"])]
                    for r in read_thesis_csv("table-5-5-excerpt.csv")
                    if r["outline"] == "standard"])
    fit = fit_circle(pts)
    assert report.row("t55-standard-radius").ours == pytest.approx(fit.radius_mm, rel=1e-12)
    for name in ("1", "2", "3"):
        f = report.circles[name]
        assert f["n_points"] in (8, 9)
        assert f["radius_std_error_mm"] > 0.1  # 8-9 points over ~20° cannot fix a radius
    assert report.row("exp-circle").kind == "claim"


def test_radius_standard_error_matches_noise_on_a_full_circle():
    # n points on a full circle with radial noise sigma: se(R) = sigma / sqrt(n)
    rng = np.random.default_rng(1234)
    n, sigma, r = 400, 0.002, 22.0
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    rr = r + rng.normal(0.0, sigma, n)
    pts = np.c_[rr * np.cos(t), rr * np.sin(t)]
    from metro.fit.circle import fit_circle

    fit = fit_circle(pts)
    se = lsci_radius_std_error_mm(pts, fit.center_mm, fit.radius_mm)
    # tolerance 15 %: the sample standard deviation of 400 values scatters by ~3.5 %
    assert se == pytest.approx(sigma / math.sqrt(n), rel=0.15)


# ---------------------------------------------------------------- plots
def test_plots_draw_the_rows(report):
    from feeddrive.plot import validate as plot_validate

    ax = plot_validate.plot_verdicts(report)
    assert sum(p.get_width() for p in ax.patches) == len(report.rows)
    ax = plot_validate.plot_constants(report)
    assert len(ax.patches) == len(rows_of(report, "constant"))
    ax = plot_validate.plot_table_5_5(report)
    pts = [ln for ln in ax.get_lines() if ln.get_marker() == "o"]
    assert len(pts) == 3
    assert "µm" in ax.get_ylabel()


def test_report_document(report):
    doc = report.to_dict()
    assert doc["constants_agree"] is True and doc["quick"] is True
    assert sum(c["agrees"] + c["differs"] for c in doc["counts"].values()) == len(doc["rows"])


def test_interpolation_rows_against_closed_forms(report, mazak):
    # a = F Ts / R; sagitta R (1 - cos(a/2)); step length R a = F Ts (4.57)
    ts = mazak.cnc.ts_s
    a = 2000.0 / 60.0 * ts / 30.0
    chord = report.row("interp-chord")
    assert chord.ours == pytest.approx(30.0 * (1 - math.cos(a / 2)) * 1000.0, rel=1e-9)
    assert chord.verdict == ("agrees" if chord.ours < 4.0 else "differs")
    step = report.row("interp-eq-4-58")
    assert step.ours == pytest.approx(2000.0 / 60.0 * ts * 1000.0, rel=1e-12)
    assert step.verdict == "differs"  # 4.58 prints F Ts / pi
    # 4.46 as printed keeps y = 0 from (30, 0): it never leaves the x axis
    miss = report.row("interp-eq-4-46")
    n = round(2 * math.pi * 30.0 / (2000.0 / 60.0 * ts) / 4)
    x = 30.0 * math.cos(a) ** n
    assert miss.ours == pytest.approx(math.hypot(x - 30 * math.cos(n * a), 30 * math.sin(n * a)),
                                      rel=1e-9)


def test_kpy15_current_row(report, mazak):
    from feeddrive.studies.circle import CircleSettings, circle_study

    k15 = circle_study(mazak, CircleSettings(kp=KP_2000, kpy=1.5 * KP_2000, kd=0.0, kff=0.0,
                                             revolutions=0.5))
    row = report.row("circle-kpy15-current")
    assert row.ours == pytest.approx(k15.summary["peak_current_a"]["y"], rel=1e-12)
    assert row.thesis == 132.0 and row.unit == "A"


def test_dead_band_formula_and_the_simulator(mazak):
    from feeddrive.machine import derived
    from feeddrive.studies.positioning import run_positioning
    from feeddrive.validate.tables import dead_band_um

    ax = mazak.axis("y")
    ld, tr = ax.load, ax.transmission
    mc = (ld.friction_coefficient * ld.mass_kg * 9.81 * tr.pitch_mm / 1000
          / (2 * math.pi * tr.ratio * tr.screw_efficiency * tr.gear_efficiency) + ld.preload_nm)
    ka = derived.ub_v(ax.motor) / mazak.dac.umax_v
    e_mm = mc * ax.motor.r_ohm / (ax.motor.kt_nm_per_a * ka * 2730.7 * 10 / 2**15)
    assert dead_band_um(mazak, "y", kp=2730.7) == pytest.approx(e_mm * 1000, rel=1e-12)
    # the simulated axis with friction comes to rest inside its dead band
    st = run_positioning(mazak, kp=KP_15000, kd=0.0, kff=0.0)
    assert abs(st.metrics(0)["final_positioning_error_um"]) <= dead_band_um(
        mazak, "x", kp=KP_15000)


def test_quota_rectangle_linear_loop_keeps_straight_edges(mazak, report):
    from feeddrive.validate.tables import QUOTA_KPY, quota_rectangle

    # a linear loop follows a straight edge at constant feed without a lateral error:
    # the quotas do not depend on Kp (0.01 µm: the corners' transients along the edges)
    lin = quota_rectangle(mazak, kpy=QUOTA_KPY[-1], ideal=True)
    assert abs(lin["width_error_um"]) < 0.01 and abs(lin["height_error_um"]) < 0.01
    h = [quota_rectangle(mazak, kpy=k)["height_error_um"] for k in QUOTA_KPY]
    row = report.row("exp-kpy-model")
    assert row.ours == " / ".join(f"{v:+.3g}" for v in h)
    closer = all(abs(b) < abs(a) for a, b in zip(h[:-1], h[1:], strict=True))
    assert row.verdict == ("agrees" if closer else "differs")


def test_corner_rows_left_out_when_the_corner_study_is_missing(mazak, monkeypatch):
    import sys

    from feeddrive.validate import claims as validate_claims

    monkeypatch.setitem(sys.modules, "feeddrive.studies.corner", None)  # import fails
    studies, notes = validate_claims.run_studies(mazak, quick=True)
    assert "corner_outer" not in studies
    assert any("corner rows left out" in n for n in notes)
    rows = validate_claims.claim_rows(mazak, studies=studies)
    ids = {r.id for r in rows.rows}
    assert "circle-deviation" in ids and not any(i.startswith("corner-") for i in ids)
    assert "exp-corner" not in ids
    assert any("claim corner-kff left out" in n for n in rows.notes)
