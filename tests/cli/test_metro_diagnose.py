"""``metro diagnose`` through click's CliRunner: the JSON contract on the bundled sample
(its stated parameters are the reference), a CW circle with X lagging, the report
folder, and every error message the command adds."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli
from metro.evaluate.loop import steady_circle
from metro.resources import data_path
from metro.samples import HoleSample

KVX = 43.66627871630602  # mazak-stx48 at Kp 2730.7 (feeddrive machine show)
SAMPLE = str(data_path("samples/hole-d44.csv"))
CONTRACT = {"lag_difference_ms", "lagging_axis", "ellipse_axis_deg", "amplitude_um",
            "recommended_kp_ratio_y_over_x"}


def run(args):
    return CliRunner().invoke(cli, ["diagnose", *args])


def write_circle(path, pts):
    path.write_text("x,y\n" + "\n".join(f"{x:.6f},{y:.6f}" for x, y in pts) + "\n")
    return path


@pytest.fixture(scope="module")
def sample_doc():
    res = run([SAMPLE, "--feed", "2000", "--direction", "ccw", "--circle", "D44@0,0", "--json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def test_sample_json_contract(sample_doc):
    doc, truth = sample_doc, HoleSample()
    assert doc["schema"] == "metro.diagnose/1" and doc["units"]["time"] == "ms"
    sm = doc["servo_mismatch"]
    assert CONTRACT <= set(sm)
    assert sm["lagging_axis"] == "Y"
    # 1 µm noise on 360 points: se of the lag 3.9 µs; 0.02 ms is 5 se
    assert sm["lag_difference_ms"] == pytest.approx(truth.lag_difference_ms, abs=0.02)
    assert abs(sm["ellipse_axis_deg"] - 135.0) < 2.0
    assert sm["amplitude_um"] == pytest.approx(truth.lobe_amplitude_um, abs=0.35)
    # Y lags, so Y needs the higher gain: Kvx / Kvy = 1 + Kvx dt
    assert sm["recommended_kp_ratio_y_over_x"] == pytest.approx(
        1 + KVX * truth.lag_difference_ms * 1e-3, abs=1e-3)
    assert sm["kp"] == {"x": 2730.7, "y": 2730.7} and sm["kv_basis"] == "x_nominal"
    for d in doc["diagnosis"]:
        assert {"kind", "size", "unit", "evidence"} <= set(d)
    kinds = {d["kind"]: d for d in doc["diagnosis"]}
    assert {"servo_mismatch_or_squareness", "reversal_spike", "centre_offset"} <= set(kinds)
    assert kinds["centre_offset"]["size"] == pytest.approx(
        float(np.hypot(*truth.center_mm)) * 1e3, abs=0.5)  # (4, -3) µm -> 5 µm
    assert kinds["reversal_spike"]["size"] == pytest.approx(truth.spike_um, abs=1.0)
    assert doc["circle"]["diameter_error_um"] == pytest.approx(2 * truth.radius_error_um, abs=1)


def test_sample_verification(sample_doc):
    ver = sample_doc["verification"]
    sm = sample_doc["servo_mismatch"]
    assert ver["before"]["settings"]["kp_x"] == 2730.7
    assert ver["before"]["settings"]["kp_y"] == 2730.7
    assert ver["after"]["settings"]["kp_ratio_y_over_x"] == pytest.approx(
        sm["recommended_kp_ratio_y_over_x"])
    # the feeddrive simulation of the diagnosed machine reproduces the measured ellipse ...
    assert ver["before"]["amplitude_um"] == pytest.approx(ver["measured_amplitude_um"],
                                                          rel=0.02)
    assert abs(ver["before"]["major_axis_deg"] - 135.0) < 3.0
    # ... and the recommended Kp removes its diagonal (servo-mismatch) part: what stays is the
    # axial 2-lobe of the axes' unequal inertia (the preset's heavier Y table: tau 6.71 ms
    # against X's 6.13 ms with the total inertia), the linear loop's closed form, on Y
    assert ver["after"]["amplitude_um"] == pytest.approx(
        ver["after"]["closed_form_amplitude_um"], rel=1e-3)
    assert abs(ver["after"]["major_axis_deg"] - 90.0) < 3.0
    assert ver["after"]["amplitude_um"] < ver["before"]["amplitude_um"] / 10
    assert ver["plant_kv_factor"]["x"] == pytest.approx(1.0)
    assert ver["plant_kv_factor"]["y"] < 1.0


def test_cw_circle_with_x_lagging(tmp_path):
    kvy = 1.0 / (1.0 / KVX - 0.4e-3)   # X lags Y by 0.4 ms
    pts = steady_circle(radius_mm=20.0, feed_mm_min=3000, kv_per_s=(KVX, kvy),
                        direction="cw", n_points=400) + [50.0, 30.0]
    f = write_circle(tmp_path / "cw.csv", pts)
    res = run([str(f), "--feed", "3000", "--direction", "cw", "--kp", "2730.7", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    sm = doc["servo_mismatch"]
    assert sm["lagging_axis"] == "X"
    assert sm["lag_difference_ms"] == pytest.approx(0.4, abs=1e-3)  # noise free
    assert abs(sm["ellipse_axis_deg"] - 135.0) < 3.0  # CW, X lags: 135 degrees
    assert sm["recommended_kp_ratio_y_over_x"] == pytest.approx(KVX / kvy, rel=1e-4)
    assert sm["recommended_kp_ratio_y_over_x"] < 1
    ver = doc["verification"]
    # the diagonal part goes; the axial 2-lobe of the preset's unequal inertias stays (its
    # closed form, on Y: see test_sample_verification)
    assert ver["after"]["amplitude_um"] == pytest.approx(
        ver["after"]["closed_form_amplitude_um"], rel=1e-3)
    assert abs(ver["after"]["major_axis_deg"] - 90.0) < 3.0
    assert ver["after"]["amplitude_um"] < ver["before"]["amplitude_um"] / 10


def test_kerf_compensated_circle(tmp_path):
    """Points from feeddrive's sampled loop with Kv 50 / 40 (Kp 3126.8 / 2501.5): with the
    kerf compensated both Kv come back, and the verification's plant factors are the
    effective over the nominal Kv at the panel Kp given."""
    from feeddrive.machine.params import load_machine
    from feeddrive.studies.circle import CircleSettings, circle_study

    machine = load_machine("mazak-stx48")
    kp = (50 * 2730.7 / KVX, 40 * 2730.7 / KVX)
    study = circle_study(machine, CircleSettings(radius_mm=22, feed_mm_min=2000, kp=kp[0],
                                                 kpy=kp[1], ideal=True, revolutions=1.25))
    n = int(round(2 * np.pi * 22 / (2000 / 60 * machine.cnc.ts_s)))  # the last revolution
    f = write_circle(tmp_path / "k.csv", study.position_mm[-n:][::10] + [5.0, 5.0])
    res = run([str(f), "--feed", "2000", "--direction", "ccw", "--circle", "D44@5,5",
               "--kerf-compensated",
               "--kp", "2730.7", "--kpy", "2730.7", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    sm, ver = doc["servo_mismatch"], doc["verification"]
    assert sm["kv_basis"] == "radius_loss"
    assert (sm["kv_per_s"]["x"], sm["kv_per_s"]["y"]) == pytest.approx((50, 40), rel=2e-3)
    assert ver["plant_kv_factor"]["x"] == pytest.approx(50 / KVX, rel=2e-3)
    assert ver["before"]["kv_per_s"]["y"] == pytest.approx(40, rel=2e-3)
    assert sm["recommended_kp_ratio_y_over_x"] == pytest.approx(1.25, rel=2e-3)
    assert ver["after"]["amplitude_um"] < ver["before"]["amplitude_um"] / 100


def test_text_output_and_report_folder(tmp_path, sample_doc):
    out = tmp_path / "rep"
    res = run([SAMPLE, "--feed", "2000", "--direction", "ccw", "--circle", "D44@0,0",
               "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert "Y axis lags" in res.stdout and "recommended Kp: X 2730.7" in res.stdout
    assert {p.name for p in out.iterdir()} == {"report.md", "report.json", "servo.png",
                                               "polar.png"}
    # report.json is the --json document
    assert json.loads((out / "report.json").read_text()) == sample_doc
    md = (out / "report.md").read_text()
    assert "## Verification (simulation)" in md and "reversal_spike" in md
    again = run([SAMPLE, "--feed", "2000", "--direction", "ccw", "--out", str(out)])
    assert again.exit_code == 2 and "exists; pass --overwrite" in again.output


@pytest.mark.parametrize(("args", "code", "message"), [
    (["--feed", "0"], 3, "--feed: expected a positive feed in mm/min, got 0"),
    (["--feed", "2000", "--kp", "-5"], 3, "--kp: expected a positive panel Kp, got -5"),
    (["--feed", "2000", "--kpy", "0"], 3, "--kpy: expected a positive panel Kp, got 0"),
    (["--feed", "2000", "--kerf-compensated"], 3,
     "--kerf-compensated needs the nominal diameter: give --circle D44"),
    (["--feed", "2000", "--kerf-compensated", "--circle", "D44"], 3,
     "is not compensated; drop --kerf-compensated"),
    (["--feed", "2000", "--preset", "nope"], 3, "unknown machine preset 'nope'"),
    (["--feed", "2000", "--circle", "X44"], 3, "--circle: expected D<diameter>"),
    (["--feed", "2000", "--direction", "up"], 2, "'up' is not one of 'ccw', 'cw'"),
    ([], 2, "Missing option '--feed'"),
])
def test_errors_on_the_sample(args, code, message):
    if args and "--direction" not in args:
        args = [*args, "--direction", "ccw"]
    res = run([SAMPLE, *args])
    assert res.exit_code == code, res.output
    assert message in res.output
    if code == 3:
        assert res.output.startswith("metro: error: ") and res.output.count("\n") == 1


def test_error_partial_arc(tmp_path):
    pts = steady_circle(radius_mm=22, feed_mm_min=2000, kv_per_s=(KVX, KVX))[:400]
    res = run([str(write_circle(tmp_path / "arc.csv", pts)), "--feed", "2000",
               "--direction", "ccw"])
    assert res.exit_code == 3 and "cover only" in res.output


def test_error_x_lag_beyond_its_nominal_lag(tmp_path):
    # X lags by 3 ms at a claimed Kp of 10 x 2730.7, whose whole nominal lag 1/Kvx is 2.3 ms
    pts = steady_circle(radius_mm=22, feed_mm_min=2000, kv_per_s=(1 / (1 / KVX + 3e-3), KVX))
    res = run([str(write_circle(tmp_path / "x.csv", pts)), "--feed", "2000",
               "--direction", "ccw", "--kp", "27307"])
    assert res.exit_code == 4 and "no positive Kvy explains it" in res.output


def test_error_verification_diverges(tmp_path):
    # Kp 10 x 2730.7 on the mazak preset (tau = 3 ms) is an unstable loop: the diagnosis
    # stands, the verification cannot run
    pts = steady_circle(radius_mm=22, feed_mm_min=2000, kv_per_s=(1 / (1 / KVX + 2e-3), KVX))
    res = run([str(write_circle(tmp_path / "x.csv", pts)), "--feed", "2000",
               "--direction", "ccw", "--kp", "27307"])
    assert res.exit_code == 4, res.output
    assert "metro: error: verification (before: Kp X 27307, Y 27307" in res.output
    assert "check --kp/--kpy and --preset" in res.output


def test_help_is_fast_to_import():
    res = CliRunner().invoke(cli, ["diagnose", "--help"])
    assert res.exit_code == 0 and "--kerf-compensated" in res.output
    assert "Exit codes" in res.output


def test_direction_is_never_assumed():
    # bug (#16 item 1): diagnose silently assumed CCW (report assumed nothing); the same
    # ellipse is a Y lag CCW and an X lag CW, so the command refuses to guess: exit 2
    res = run([SAMPLE, "--feed", "2000", "--json"])
    assert res.exit_code == 2, res.output
    assert res.stdout == ""
    assert res.stderr.startswith("metro diagnose: error: --direction ccw|cw is needed: ")
    assert "it is not assumed" in res.stderr and res.stderr.count("\n") == 1
    # and both directions give opposite axes on the same points
    axes = {}
    for d in ("ccw", "cw"):
        r = run([SAMPLE, "--feed", "2000", "--direction", d, "--json"])
        assert r.exit_code == 0, r.output
        axes[d] = json.loads(r.stdout)["servo_mismatch"]["lagging_axis"]
    assert axes == {"ccw": "Y", "cw": "X"}
