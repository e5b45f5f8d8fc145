"""``feeddrive interpolation`` through click's CliRunner."""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli


def run(*args):
    return CliRunner().invoke(cli, ["interpolation", *args])


def test_json_all_methods_closed_forms():
    result = run("--radius", "30", "--feed", "2000", "--ts", "0.001", "--method", "all",
                 "--json")
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["schema"] == "feeddrive.interpolation/1" and doc["units"]["chord_error_um"] == "um"
    a = 2000 / 60 * 0.001 / 30
    assert doc["step_angle_rad"] == pytest.approx(a, rel=1e-14)
    assert doc["n_samples"] == pytest.approx(2 * math.pi * 30 / (2000 / 60 * 0.001), rel=1e-12)
    assert list(doc["methods"]) == ["exact", "euler", "taylor2", "taylor3", "tustin"]
    n = doc["n_steps"]
    assert n == 5655
    # Euler: radius grows by sqrt(1 + a^2) per step -> R ((1 + a^2)^(n/2) - 1)
    euler = doc["methods"]["euler"]
    assert euler["radius_drift_um"] == pytest.approx(30e3 * ((1 + a * a) ** (n / 2) - 1),
                                                     rel=1e-6)
    # Tustin: radius held (rounding only), feed error 2 atan(a/2)/a - 1
    tustin = doc["methods"]["tustin"]
    assert abs(tustin["radius_drift_um"]) < 1e-6
    assert tustin["feed_error_pct"] == pytest.approx((2 * math.atan(a / 2) / a - 1) * 100,
                                                     rel=1e-6)
    assert doc["methods"]["exact"]["chord_error_um"] == pytest.approx(
        30e3 * (1 - math.cos(a / 2)), rel=1e-6)
    # the 1 BLU limits: sagitta R (1 - cos(F Ts_max / 2R)) = 4 um
    ts_max = doc["ts_max_s"]
    assert 30 * (1 - math.cos(2000 / 60 * ts_max / 60)) == pytest.approx(0.004, rel=1e-6)
    assert doc["blu_um"] == 4.0 and doc["blu_source"].startswith("default")


def test_blu_from_preset_and_option():
    doc = json.loads(run("--preset", "mazak-stx48", "--method", "exact", "--json").stdout)
    assert doc["blu_um"] == pytest.approx(4.0, rel=1e-12)  # 10 mm pitch / 2500 pulses
    assert list(doc["methods"]) == ["exact"]
    doc = json.loads(run("--blu-um", "1", "--method", "exact", "--json").stdout)
    assert doc["blu_um"] == 1.0 and doc["radius_min_mm"] > 0.1  # ~ (F Ts)^2 / (8 BLU)


def test_text_and_report(tmp_path):
    result = run("--method", "euler")
    assert result.exit_code == 0
    assert "euler" in result.output and "chord error <= 1 BLU" in result.output
    out = tmp_path / "rep"
    result = run("--out", str(out))
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["drift.png", "report.json", "report.md"]
    assert json.loads((out / "report.json").read_text())["n_steps"] == 5655
    again = run("--out", str(out))
    assert again.exit_code == 2 and "--overwrite" in again.stderr


def test_errors():
    result = run("--method", "rk4")
    assert result.exit_code == 2 and "'rk4' is not one of" in result.stderr
    result = run("--radius", "-3")
    assert result.exit_code == 3
    assert "feeddrive: error: radius_mm: must be a finite number > 0" in result.stderr
    result = run("--radius", "0.01", "--feed", "60000", "--ts", "0.01")
    assert result.exit_code == 3 and "lower the feed or Ts" in result.stderr
