"""``metro report`` through click's CliRunner: JSON contract, report folder, PDF, verdict
exit code, every error message the command adds."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli


def write_hole(path, n=360, *, a2=0.003, radius=22.004, seed=1234, bad_line=False):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = radius + a2 * np.cos(2 * (t - np.pi / 4)) + 2e-4 * rng.standard_normal(n)
    rows = [f"{10 + ri * np.cos(ti):.6f},{5 + ri * np.sin(ti):.6f}"
            for ti, ri in zip(t, r, strict=True)]
    if bad_line:
        rows.insert(10, "1.0,abc")
    path.write_text("x,y\n" + "\n".join(rows) + "\n")
    return path


def run(args):
    return CliRunner().invoke(cli, args)


def test_report_json_contract(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["report", str(f), "--circle", "D44@10,5", "--tolerance-um", "20",
               "--direction", "ccw", "--feed", "2000", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["schema"] == "metro.report/1" and doc["ok"] is True
    assert {"n_points", "format", "skipped"} <= set(doc["input"])
    assert doc["input"]["n_points"] == 360 and doc["input"]["format"] == "csv"
    f0 = doc["features"][0]
    assert f0["kind"] == "circle"
    for m in ("lsci", "mzci", "mici", "mcci"):
        assert {"center_mm", "radius_mm", "ront_um"} <= set(f0[m])
    assert {"ronp_um", "ronv_um", "ronq_um"} <= set(f0["lsci"])
    assert f0["diameter_error_um"] == pytest.approx(8.0, abs=0.2)  # 22.004 mm radius
    assert f0["center_offset_um"] < 0.5
    assert len(f0["quadrants"]) == 4 and len(f0["harmonics"]) == 50
    servo = [d for d in f0["diagnosis"] if d["kind"] == "servo_mismatch_or_squareness"]
    # 45 degree major axis, CCW: the X axis lags, dt = 2 * 3 µm / (2000 mm/min) = 0.18 ms
    assert servo and servo[0]["unit"] == "ms" and servo[0]["size"] == pytest.approx(0.18, abs=0.01)
    assert "X axis lags" in servo[0]["evidence"]


def test_report_out_folder_with_pdf(tmp_path):
    f = write_hole(tmp_path / "hole.csv", n=120)
    out = tmp_path / "rep"
    res = run(["report", str(f), "--circle", "D44", "--out", str(out), "--pdf", "--json"])
    assert res.exit_code == 0, res.output
    names = sorted(p.name for p in out.iterdir())
    assert names == ["circle1-harmonics.png", "circle1-polar.png", "circle1-quadrants.png",
                     "report.json", "report.md", "report.pdf"]
    assert json.loads((out / "report.json").read_text()) == json.loads(res.stdout)
    md = (out / "report.md").read_text()
    assert "![circle1-polar](circle1-polar.png)" in md and "MZCI" in md
    assert (out / "report.pdf").read_bytes()[:5] == b"%PDF-"
    again = run(["report", str(f), "--out", str(out)])
    assert again.exit_code == 2 and "exists; pass --overwrite" in again.stderr


def test_report_tolerance_exceeded_exit_1(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["report", str(f), "--circle", "D44", "--tolerance-um", "4"])
    assert res.exit_code == 1
    assert "check roundness" in res.stdout and "FAIL" in res.stdout


def test_report_filter_and_skipped_line_warning(tmp_path):
    f = write_hole(tmp_path / "hole.csv", bad_line=True)
    res = run(["report", str(f), "--filter", "50upr", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["features"][0]["evaluation"]["filter_upr"] == 50
    assert len(doc["input"]["skipped"]) == 1
    text = run(["report", str(f)])
    assert "metro: warning: hole.csv line 12" in text.stderr


@pytest.mark.parametrize(("args", "message"), [
    (["--circle", "R22"], "--circle: expected D<diameter> or D<diameter>@X,Y in mm"),
    (["--filter", "40upr"], "filter: expected a cut-off of 15, 50, 150, 500, 1500 UPR, got 40"),
    (["--tolerance-um", "-1"], "--tolerance-um: expected a positive number of µm, got -1.0"),
    (["--feed", "0"], "--feed: expected a positive feed in mm/min, got 0.0"),
    (["--spline-step", "0"], "--spline-step: expected a positive step in mm, got 0.0"),
])
def test_report_input_errors(tmp_path, args, message):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["report", str(f), *args])
    assert res.exit_code == 3
    assert f"metro: error: {message}" in res.stderr


def test_report_on_spline(tmp_path):
    f = write_hole(tmp_path / "hole.csv", n=120)
    res = run(["report", str(f), "--circle", "D44", "--on", "spline", "--spline-step", "0.1",
               "--json"])
    assert res.exit_code == 0, res.output
    ev = json.loads(res.stdout)["features"][0]["evaluation"]
    # circumference 138.3 mm at 0.1 mm: 1383 resampled points from 120 measured
    assert ev["on"] == "spline" and ev["n_points_measured"] == 120
    assert ev["n_points"] == round(2 * np.pi * 22.004 / 0.1)
    assert ev["spline"]["closed"] is True and "smoothing spline" in ev["text"]


def _lagged_circle(path, direction, tau_x, tau_y, n=720):
    """Steady state of two first-order lags on a circle (exact phasor form)."""
    w = (2000 / 60) / 22.0 * (1 if direction == "ccw" else -1)
    t = np.linspace(0, 2 * np.pi / abs(w), n, endpoint=False)
    x = 22 / np.hypot(1, w * tau_x) * np.cos(w * t - np.arctan(w * tau_x))
    y = 22 / np.hypot(1, w * tau_y) * np.sin(w * t - np.arctan(w * tau_y))
    np.savetxt(path, np.c_[x, y], delimiter=",")
    return path


def test_report_reverse_run_tells_servo_mismatch(tmp_path):
    ccw = _lagged_circle(tmp_path / "ccw.csv", "ccw", 1 / 43.67, 1 / 65.5)
    cw = _lagged_circle(tmp_path / "cw.csv", "cw", 1 / 43.67, 1 / 65.5)
    res = run(["report", str(ccw), "--direction", "ccw", "--reverse", str(cw), "--json"])
    assert res.exit_code == 0, res.output
    kinds = [d["kind"] for d in json.loads(res.stdout)["features"][0]["diagnosis"]]
    assert "servo_mismatch" in kinds and "squareness" not in kinds
    bad = run(["report", str(ccw), "--reverse", str(cw)])
    assert bad.exit_code == 2 and "--reverse needs --direction" in bad.stderr


def test_report_pdf_needs_out(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["report", str(f), "--pdf"])
    assert res.exit_code == 2 and "--pdf needs --out DIR" in res.stderr


def test_bundled_hole_sample_known_answers():
    # data/samples/hole-d44.csv is generated by metro.samples from stated parameters;
    # skip cleanly if a checkout does not have it yet
    from metro.resources import data_path

    try:
        path = data_path("samples/hole-d44.csv")
    except FileNotFoundError:
        pytest.skip("bundled sample hole-d44.csv not present")
    from metro.samples import HoleSample

    truth = HoleSample().truth()
    res = run(["report", str(path), "--circle", "D44@0,0", "--direction", "ccw",
               "--feed", "2000", "--json"])
    assert res.exit_code == 0, res.output
    f = json.loads(res.stdout)["features"][0]
    # 360 points with 1 µm noise: LSCI radius to ~0.05 µm, centre to ~0.1 µm (1 sigma);
    # tolerances of 5 sigma or more
    assert f["diameter_error_um"] == pytest.approx(2 * truth["radius_error_um"], abs=1.0)
    assert f["lsci"]["center_mm"] == pytest.approx(truth["center_mm"], abs=5e-4)
    kinds = {d["kind"]: d for d in f["diagnosis"]}
    servo = kinds["servo_mismatch_or_squareness"]
    assert servo["details"]["lagging_axis"] == truth["lagging_axis"].upper()
    # dt from a = v dt / 2: amplitude SE 0.075 µm of 5 µm -> 1.5 %; allow 5 %
    assert servo["details"]["lag_difference_s"] == pytest.approx(truth["lag_difference_s"],
                                                                 rel=0.05)
    spikes = kinds["reversal_spike"]
    # combined over four crossings, standard error ~0.5 µm: within 1.5 µm of 4 µm
    assert spikes["size"] == pytest.approx(truth["spike_um"], abs=1.5)
    assert kinds["centre_offset"]["size"] == pytest.approx(5.0, abs=0.5)


def _corner_points(tmp_path):
    # an inner corner at (30, 20): legs along +x and +y, rounded with r = 0.25 mm (exact)
    r = 0.25
    s = np.arange(r, 8.0, 0.05)
    leg1 = np.c_[30 + s[::-1], np.full(s.size, 20.0)]
    a = np.linspace(-np.pi / 2, -np.pi, 12)[1:-1]
    arc = np.c_[30 + r + r * np.cos(a), 20 + r + r * np.sin(a)]
    leg2 = np.c_[np.full(s.size, 30.0), 20 + s]
    path = tmp_path / "corner.csv"
    np.savetxt(path, np.vstack([leg1, arc, leg2]), delimiter=",")
    return path


def test_report_corner_json_and_plot(tmp_path):
    f = _corner_points(tmp_path)
    out = tmp_path / "rep"
    res = run(["report", str(f), "--corner", "30,20:inner", "--json", "--out", str(out)])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    c = doc["features"][0]
    assert [x["kind"] for x in doc["features"]] == ["corner"]
    assert {"vertex_mm", "bisector_deviation_um", "rounding_radius_mm",
            "inscribed_d4_deviation_um", "angle_deg"} <= set(c)
    # exact geometry: vertex (30, 20), 90 degrees; the arc of radius r crosses the
    # bisector r (sqrt 2 - 1) from the vertex, into the wedge (polyline chord: 1 µm)
    assert c["vertex_mm"] == pytest.approx([30, 20], abs=1e-9)
    assert c["angle_deg"] == pytest.approx(90.0, abs=1e-9)
    assert c["bisector_deviation_um"] == pytest.approx(250 * (np.sqrt(2) - 1), abs=1.0)
    assert sorted(p.name for p in out.iterdir()) == ["corner1.png", "report.json", "report.md"]
    md = (out / "report.md").read_text()
    assert "| bisector deviation [µm] |" in md and "![corner1](corner1.png)" in md


def test_report_corner_error_message(tmp_path):
    f = _corner_points(tmp_path)
    res = run(["report", str(f), "--corner", "30;20"])
    assert res.exit_code == 3
    assert "metro: error: --corner '30;20': expected X,Y or X,Y:inner or X,Y:outer (mm)" \
        in res.stderr


def test_report_filter_on_partial_arc_refused(tmp_path):
    f = tmp_path / "arc.csv"
    t = np.linspace(0, 1.5 * np.pi, 200)
    np.savetxt(f, np.c_[22 * np.cos(t), 22 * np.sin(t)], delimiter=",")
    res = run(["report", str(f), "--filter", "50upr"])
    assert res.exit_code == 3
    assert ("metro: error: filter: the Gaussian UPR filter needs a closed profile, but the "
            "points cover only 270 degrees") in res.stderr


# ----------------------------------------------------------------- direction of travel (#16)

def _readme_headline():
    """The README's headline ``metro report`` command line (after "evaluated by")."""
    import re
    import shlex
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    m = re.search(r"evaluated by `(metro report [^`]+)`", " ".join(text.split()))
    assert m, "README.md: the headline 'evaluated by `metro report ...`' sentence is missing"
    return shlex.split(m.group(1))[1:], " ".join(text.split())


def test_readme_headline_prints_what_the_readme_claims():
    # bug (#16 item 1): the README's command had no --direction, so it printed "direction of
    # travel unknown" and one spike of +5.50 µm, while the README claimed "the Y axis lags by
    # 0.296 ms; reversal spikes of +4.8 µm". The command as written must give those numbers.
    from metro.resources import data_path

    args, readme = _readme_headline()
    args = [str(data_path(a[len("data/"):])) if a.startswith("data/") else a for a in args]
    res = run([*args, "--json"])
    assert res.exit_code == 0, res.output
    f = json.loads(res.stdout)["features"][0]
    kinds = {d["kind"]: d for d in f["diagnosis"]}
    servo = kinds["servo_mismatch_or_squareness"]
    assert servo["details"]["lagging_axis"] == "Y"
    lag_ms = servo["details"]["lag_difference_s"] * 1e3
    assert f"the Y axis lags by {lag_ms:.3f} ms" in readme
    assert f"reversal spikes of {kinds['reversal_spike']['size']:+.1f} µm" in readme
    # the table: RONt of the four reference circles, 3 decimals as printed
    for m in ("lsci", "mzci", "mici", "mcci"):
        assert f"| {f[m]['radius_mm']:.5f} | {f[m]['ront_um']:.3f} |" in readme, m


def test_report_feed_without_direction_names_no_axis_and_says_so(tmp_path):
    # one rule for report and diagnose: the direction is never assumed. report still runs,
    # names no lagging axis, and says on stderr why (not only inside the diagnosis text)
    f = write_hole(tmp_path / "hole.csv")
    res = run(["report", str(f), "--circle", "D44@10,5", "--feed", "2000", "--json"])
    assert res.exit_code == 0, res.output
    servo = [d for d in json.loads(res.stdout)["features"][0]["diagnosis"]
             if d["kind"] == "servo_mismatch_or_squareness"][0]
    assert "lagging_axis" not in servo["details"]
    assert "direction of travel unknown" in servo["evidence"]
    assert res.stderr == ("metro: warning: --feed without --direction: the lag is not given to "
                          "an axis (the direction of travel is not assumed); add --direction "
                          "ccw|cw\n")
    quiet = CliRunner().invoke(cli, ["-q", "report", str(f), "--feed", "2000", "--json"])
    assert quiet.exit_code == 0 and quiet.stderr == ""


def test_report_and_diagnose_share_the_direction_rule():
    for name in ("report", "diagnose"):
        res = run([name, "--help"])
        assert res.exit_code == 0
        assert "The direction of travel is never assumed" in " ".join(res.stdout.split())


# ----------------------------------------------------------------- the complete PDF (#16 item 6)

def test_report_pdf_is_the_complete_report(tmp_path, pdf_text):
    # bug (#16 item 6): report.pdf held only the plots; a CMM user files a report with a
    # header, the feature table with PASS/FAIL and the diagnosis, then the plots
    from metro.clikit import toolkit_version
    from metro.resources import data_path

    out = tmp_path / "hole-report"
    res = run(["report", str(data_path("samples/hole-d44.csv")), "--circle", "D44@0,0",
               "--tolerance-um", "30", "--direction", "ccw", "--feed", "2000", "--out",
               str(out), "--pdf", "--part", "PN-4711", "--operator", "A. Smith", "--json"])
    assert res.exit_code == 1, res.output  # the profile is out of tolerance
    doc = json.loads(res.stdout)
    pages = pdf_text(out / "report.pdf")
    first = pages[0]
    for needle in ("Measured part report", "PN-4711", "hole-d44.csv (csv, 360 points",
                   "A. Smith", f"laserkit {toolkit_version()}", "Result: FAIL",
                   "nominal", "measured", "deviation", "tolerance", "Diagnosis",
                   "Signature:"):
        assert needle in first, needle
    lines = first.splitlines()
    # header fields: the machine was not given, so it is a line to fill in by hand
    assert lines[lines.index("machine:") + 1].startswith("____")
    f = doc["features"][0]
    # the table: roundness passes (13.11 <= 30), profile fails (26.80 > 15)
    assert f"{f['mzci']['ront_um']:.2f}" in lines and "<= 30.00 µm" in lines
    assert "<= 15.00 µm" in lines and lines.count("PASS") >= 1 and lines.count("FAIL") >= 1
    assert "44.0000" in lines and f"{2 * f['lsci']['radius_mm']:.4f}" in lines
    assert any("reversal_spike" in x for x in lines)
    # then the plots: one page each after the first
    assert len(pages) >= 1 + 3
