"""``feeddrive study corner`` through click's CliRunner."""

import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.commands._study_corner import plot_names
from metro.clikit import CliState
from metro.io.predicted import read_predicted_csv as read_predicted

TINY_J = ["--set", "axes.x.motor.j_kgm2=1e-9", "--set", "axes.y.motor.j_kgm2=1e-9"]


def run(*args):
    return CliRunner().invoke(cli, ["study", "corner", *args], obj=CliState("feeddrive"))


RUN_KEYS = {
    "mode", "label", "kd", "kff", "corner_deviation_um", "corner_cut_um", "overshoot_um",
    "oscillation_count", "oscillation_amplitude_um", "oscillation_peaks_um",
    "oscillation_threshold_um", "axis_deviation_um", "following_error_um", "peak_current_a",
    "current_limit_reached", "end_overshoot_um", "corner_time_s", "corner_speed_mm_s",
    "in_position_wait_s"}


def test_json_document_both_modes():
    res = run("--kp", "20480", "--feed", "15000", "--mode", "both", "--ideal", "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["schema"] == "feeddrive.study.corner/1"
    assert doc["units"]["corner_deviation_um"] == "um"
    assert doc["mode"] == "both" and doc["corner"] == "outer"
    assert set(doc["runs"]) == {"exact_stop", "continuous"}
    for r in doc["runs"].values():
        assert set(r) == RUN_KEYS
        assert set(r["following_error_um"]) == {"x_max", "y_max"}
        assert set(r["peak_current_a"]) == {"x", "y"}
    assert doc["kv_per_s"]["x"] == pytest.approx(327.49, abs=0.01)  # docs/thesis.md: 327.5
    assert doc["ts_s"] == 0.001
    assert [r["label"] for r in doc["sweep"]["exact_stop"]] == [
        "kd0_kff0", "kd10_kff0", "kd10_kff0.1", "kd10_kff0.08"]
    # Kd = 10 on the panel is Td = 10 ms * 10 / 20480 = 4.88 us (feeddrive.machine.units)
    assert doc["controller"]["td_s"]["x"] == 0.0
    # 8 statements + the two Kff ones on the Y following error and on the continuous corner
    assert len(doc["thesis"]) == 12 and all(e["agree"] in (True, False, None)
                                            for e in doc["thesis"])
    q = [e["quantity"] for e in doc["thesis"]]
    assert "corner contour error (continuous), Kd 10 + Kff 0.1 [µm]" in q


def test_closed_form_through_the_cli():
    # first-order axes (tau ~ 1e-9 s), feed steps, corner on sample 40: the sampled
    # closed form is exact to the tau effect (1e-5 relative)
    res = run("--kp", "20480", "--mode", "continuous", "--accel", "inf", "--leg-mm", "10",
              "--ideal", *TINY_J, "--inertia", "motor", "--json")  # the rotor's J only
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["settings"]["accel_mm_s2"] == "inf"
    assert doc["runs"]["continuous"]["corner_deviation_um"] == pytest.approx(
        doc["closed_form"]["sampled_first_order_corner_um"], rel=1e-5)


def test_text_summary_with_feed_forward_percent():
    res = run("--kp", "20480", "--kd", "10", "--ff-percent", "100", "--ideal", "--inner")
    assert res.exit_code == 0, res.output
    assert "90 deg inner corner, legs 20 mm, F = 15000 mm/min" in res.stdout
    assert "(100 % of ideal feed-forward)" in res.stdout
    assert "Kd = 10 (Td = 4.88 µs)" in res.stdout  # 10 ms * 10 / 20480 (#16: µs, not us)
    assert "thesis (sec. 4.7):" in res.stdout
    assert "exact_stop sweep (Kd, Kff): (0, 0) dev" in res.stdout


def test_out_report(tmp_path):
    out = tmp_path / "rep"
    res = run("--kp", "20480", "--out", str(out))
    assert res.exit_code == 0, res.output
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([*plot_names(("exact-stop",)), "predicted.csv", "report.json",
                            "report.md"])
    doc = json.loads((out / "report.json").read_text())
    pred = read_predicted(out / "predicted.csv")
    assert len(pred) == doc["n_samples"]
    # the deviation is the largest |contour error| (outside the turn with the total inertia:
    # X stops short of the corner in its friction dead band)
    assert abs(pred.contour_error_um).max() == pytest.approx(
        doc["runs"]["exact_stop"]["corner_deviation_um"], abs=1e-6)  # %.6f in the CSV
    md = (out / "report.md").read_text()
    assert "## Beside the thesis" in md and "![corner_exact_stop.png](corner_exact_stop.png)" in md
    again = run("--kp", "20480", "--out", str(out))
    assert again.exit_code == 2 and "exists; pass --overwrite" in again.output


@pytest.mark.parametrize(("args", "message"), [
    (["--leg-mm", "-1"], "leg_mm: must be a finite number > 0, got -1.0"),
    (["--accel", "0"], "accel_mm_s2: must be > 0 (or inf for feed steps), got 0.0"),
    (["--kpy", "0"], "kpy: must be a finite number > 0, got 0.0"),
    (["--feed", "0"], "feed_mm_min: must be a finite number > 0, got 0.0"),
])
def test_input_errors_exit_3(args, message):
    res = run(*args)
    assert res.exit_code == 3, res.output
    assert res.stderr == f"feeddrive: error: {message}\n"


def test_usage_errors_exit_2():
    res = run("--mode", "g64")
    assert res.exit_code == 2 and "'g64' is not one of 'exact-stop', 'continuous', 'both'" \
        in res.output
    res = run("--kp", "20480", "--kv", "300")
    assert res.exit_code == 2 and "give --kp or --kv, not both" in res.output


def test_the_thesis_kd_is_shown_under_the_reading_used():
    # Kd = 10 under the x1000 reading is Td = 4.88 ms (10 s * 10 / 20480), not 4.88 µs
    res = CliRunner().invoke(cli, ["study", "corner", "--feed", "15000", "--kp", "20480",
                                   "--kd-reading", "x1000", "--kd", "10"])
    assert res.exit_code == 0, res.output
    assert "Kd = 10000 (Td = 4.88 ms)" in res.stdout  # the eq.-3.23 value applied
    assert "Td = 10 s * Kd / Kp (Kd x1000) = 4.88 ms" in res.stdout
