"""``feeddrive study positioning`` through click's CliRunner."""

import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from metro.clikit import CliState


def run(*args):
    return CliRunner().invoke(cli, ["study", "positioning", *args], obj=CliState("feeddrive"))


def test_json_document():
    res = run("--kp", "20480", "--distance", "50", "--ideal", "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["schema"] == "feeddrive.study.positioning/1"
    assert doc["mode"] == "move" and doc["axis"] == "x"
    assert doc["derived"]["kv_per_s"] == pytest.approx(327.5, abs=0.05)
    assert set(doc["metrics"]) == {
        "max_following_error_um", "overshoot_um", "settling_time_s",
        "final_positioning_error_um", "peak_current_a", "current_limit_reached",
        "acceleration_min_m_s2", "acceleration_max_m_s2"}
    assert [r["kd"] for r in doc["kd_comparison"]] == [0.0, 10.0]
    quantities = [c["quantity"] for c in doc["thesis"]]
    assert "final positioning error" in quantities and "peak motor current" in quantities
    assert all(isinstance(c["agree"], bool) for c in doc["thesis"])


def test_text_summary_and_speed_step():
    res = run("--kp", "20480", "--speed-step", "1", "--ideal")
    assert res.exit_code == 0, res.output
    assert "speed step 1 rad/s (1.592 mm/s)" in res.stdout
    assert "speed step, P only: thesis very strong oscillation" in res.stdout


def test_step_option_and_the_resolution_warning():
    # 1 rad/s * (10 mm / 2 pi) * 1 ms = 1.59 µm per period < one 4 µm count (docs/thesis.md)
    res = run("--kp", "20480", "--step-rad-s", "1")
    assert res.exit_code == 0, res.output
    assert "warning: the speed step of 1 rad/s moves 1.59 µm per CNC period, less than " \
           "one encoder count (4 µm)" in res.stdout
    assert "step 1.592 µm per period; encoder count 4 µm" in res.stdout
    doc = json.loads(run("--kp", "20480", "--step-rad-s", "4", "--json").stdout)
    assert doc["inputs"]["speed_step_rad_s"] == 4.0 and doc["warnings"] == []
    assert doc["derived"]["below_velocity_resolution"] is False
    clash = run("--step-rad-s", "2", "--speed-step", "1")
    assert clash.exit_code == 2 and "--step-rad-s and --speed-step" in clash.stderr


def test_out_report(tmp_path):
    out = tmp_path / "rep"
    res = run("--kp", "20480", "--distance", "20", "--set", "cnc.ts_s=0.002", "--out", str(out))
    assert res.exit_code == 0, res.output
    names = sorted(p.name for p in out.iterdir())
    assert names == ["acceleration.png", "current.png", "following_error.png", "position.png",
                     "report.json", "report.md", "velocity.png"]
    doc = json.loads((out / "report.json").read_text())
    assert doc["derived"]["ts_s"] == 0.002
    md = (out / "report.md").read_text()
    assert "## Beside the thesis" in md and "![current.png](current.png)" in md
    # never overwrite without --overwrite (usage error, exit 2)
    again = run("--kp", "20480", "--distance", "20", "--out", str(out))
    assert again.exit_code == 2 and "exists; pass --overwrite" in again.output


def test_unstable_loop_exits_4():
    # Kp = 2e6 bit/mm: Kv = 32000 1/s, far beyond what a 1 ms loop can hold
    res = run("--kp", "2e6", "--distance", "10", "--ideal")
    assert res.exit_code == 4
    assert res.stderr.startswith("feeddrive: error: simulation diverged: parameter set 0, axis x")


def test_bad_input_exits_3():
    res = run("--distance", "0")
    assert res.exit_code == 3
    assert "feeddrive: error: distance_mm: expected a non-zero distance, got 0" in res.stderr
    res = run("--axis", "q")
    assert res.exit_code == 3 and "no axis 'q'" in res.stderr
    res = run("--speed-step", "0")
    assert res.exit_code == 3 and "speed_step_rad_s: expected a non-zero speed" in res.stderr


def test_conventional_gain_option():
    # --kv 43.67 1/s is Kp = 2730.7 bit/mm on this machine (docs/thesis.md)
    res = run("--kv", "43.67", "--distance", "5", "--ideal", "--json")
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["derived"]["kp"] == pytest.approx(2730.7, rel=1e-3)
