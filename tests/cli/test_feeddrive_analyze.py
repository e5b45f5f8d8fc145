"""``feeddrive analyze`` through click's CliRunner."""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli


def run(*args):
    return CliRunner().invoke(cli, ["analyze", *args])


def test_json_poles_damping_margins_of_the_continuous_approximation():
    result = run("--preset", "mazak-stx48", "--axis", "x", "--kp", "20480", "--json",
                 "--continuous")
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["schema"] == "feeddrive.analyze/1"
    a = doc["analysis"]
    kv, tau = a["model"]["kv_per_s"], a["model"]["tau_s"]
    # closed form of the second-order loop: zeta = 1 / (2 sqrt(Kv tau)), wn = sqrt(Kv/tau)
    assert a["damping_ratio"] == pytest.approx(1 / (2 * math.sqrt(kv * tau)), rel=1e-9)
    assert a["natural_frequency_rad_s"] == pytest.approx(math.sqrt(kv / tau), rel=1e-9)
    assert len(a["poles"]) == 2 and a["stable"] is True
    assert a["gain_margin"] is None  # infinite -> null in strict JSON
    assert 0 < a["phase_margin_deg"] < 90 and a["bandwidth_rad_s"] > 0
    assert doc["panel"] == {"kp": pytest.approx(20480.0), "kd": 0.0, "kff": 0.0}
    assert a["loop"] == "continuous approximation"


def test_default_is_the_sampled_loop_as_simulated():
    # figures of the sampled loop (tests/feeddrive/drive/test_model_sampled.py checks them
    # against a closed-form ZOH discretisation and the simulated step)
    result = run("--kp", "20480", "--json")
    a = json.loads(result.stdout)["analysis"]
    assert a["loop"] == "sampled (ZOH at Ts, as simulated)"
    assert a["model"]["inertia"] == "total"  # the default: the total inertia Jt
    assert a["phase_margin_deg"] == pytest.approx(32.8, abs=0.05)
    assert a["gain_margin"] == pytest.approx(6.28, abs=0.005)
    assert a["overshoot_percent"] == pytest.approx(38.0, abs=0.05)
    assert a["continuous_approximation"]["phase_margin_deg"] == pytest.approx(38.6, abs=0.05)
    text = run("--kp", "20480").stdout
    assert "tau = 6.1273 ms (total inertia)" in text
    assert "continuous approximation (no sampling): phase margin 38.61 deg" in text
    # issue 15's figures, under the thesis's assumption (tau = 3.0 ms, rotor inertia only)
    a = json.loads(run("--kp", "20480", "--inertia", "motor", "--json").stdout)["analysis"]
    assert a["phase_margin_deg"] == pytest.approx(44.8, abs=0.05)
    assert a["gain_margin"] == pytest.approx(6.47, abs=0.005)
    assert a["overshoot_percent"] == pytest.approx(23.3, abs=0.05)
    assert a["continuous_approximation"]["phase_margin_deg"] == pytest.approx(52.2, abs=0.05)


def test_delay_gives_finite_gain_margin():
    doc = json.loads(run("--kp", "20480", "--delay", "--continuous", "--json").stdout)
    a = doc["analysis"]
    assert a["model"]["delay_s"] == 0.001 and math.isfinite(a["gain_margin_db"])
    assert len(a["poles"]) == 5  # 2 + Pade order 3


def test_text_output():
    result = run("--kp", "2730.7", "--kd", "1")
    assert result.exit_code == 0
    for text in ("Kv = 43.67 1/s", "closed-loop poles", "phase margin", "bandwidth"):
        assert text in result.stdout


def test_out_writes_report(tmp_path):
    out = tmp_path / "rep"
    result = run("--kp", "20480", "--out", str(out))
    assert result.exit_code == 0, result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["bode.png", "report.json", "report.md",
                                                     "step.png"]
    doc = json.loads((out / "report.json").read_text())
    assert doc["schema"] == "feeddrive.analyze/1"
    assert "phase margin" in (out / "report.md").read_text()
    again = run("--kp", "20480", "--out", str(out))
    assert again.exit_code == 2 and "pass --overwrite" in again.stderr
    assert run("--kp", "20480", "--out", str(out), "--overwrite").exit_code == 0


def test_bad_inertia_lists_choices():
    result = run("--inertia", "rotor")
    assert result.exit_code == 2
    assert "'total', 'motor'" in result.stderr


def test_bad_preset_exit_3():
    result = run("--preset", "nope.toml")
    assert result.exit_code == 3
    assert result.stderr.strip() == "feeddrive: error: nope.toml: no such machine file"


def test_conventional_kv_option():
    doc = json.loads(run("--kv", "100", "--json").stdout)
    assert doc["analysis"]["model"]["kv_per_s"] == pytest.approx(100.0, rel=1e-12)


# scipy warns of badly conditioned coefficients on these loops: the CLI shows it as one line
# of ours (metro.cliwarnings) where the suite's filter would make it an exception
@pytest.mark.filterwarnings("default::scipy.signal.BadCoefficients")
@pytest.mark.parametrize("args", [("--set", "x.motor.j_kgm2=1e-300"),
                                  ("--set", "x.motor.j_kgm2=1e300")])
def test_values_no_drive_has_fail_as_a_computation_not_an_internal_error(args):
    # a speed-loop time constant of 1e-300 s or 1e300 s (the rotor's J alone in tau_m, as
    # --inertia motor has it): the ZOH discretisation is not finite; exit 4 naming the
    # loop's constants, never 70
    result = run(*args, "--inertia", "motor")
    assert result.exit_code == 4, result.output
    assert "cannot be analysed numerically" in result.stderr
    assert "tau = 1.154e" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.filterwarnings("default::scipy.signal.BadCoefficients")
def test_an_absurdly_slow_loop_is_analysed_with_what_can_be_said():
    # Kp 1e-9 bit/mm: Kv = 1.6e-11 1/s; stable, no -3 dB point or rise within range
    result = run("--kp", "1e-9", "--json")
    assert result.exit_code == 0, result.output
    a = json.loads(result.stdout)["analysis"]
    assert a["stable"] is True
    cont = a["continuous_approximation"]["bandwidth_rad_s"]
    assert cont is None or math.isnan(cont)  # python-control finds no -3 dB point
