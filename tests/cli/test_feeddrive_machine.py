"""``feeddrive machine list`` and ``feeddrive machine show`` through click's CliRunner."""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli


def run(*args):
    return CliRunner().invoke(cli, list(args))


def show_json(*args):
    result = run("machine", "show", *args, "--json")
    assert result.exit_code == 0, result.output + result.stderr
    return json.loads(result.stdout)


def test_show_json_contract_keys():
    doc = show_json("--preset", "mazak-stx48", "--axis", "x", "--kp", "2730.7")
    assert doc["schema"] == "feeddrive.machine-show/1" and "version" in doc and "units" in doc
    assert {"ub_v", "ka", "tau_m_s", "alpha", "tau_s", "k1_rad_per_v_s", "kc_v_per_bit",
            "blu_um", "kp_for_feed", "kv_per_s", "damping_ratio"} <= set(doc["derived"])
    for duty in ("rapid", "cutting"):
        assert {"static_nm", "dynamic_nm", "total_nm", "accel_rad_s2"} <= set(
            doc["moments"][duty])
    assert {"screw_kgm2", "total_kgm2"} <= set(doc["inertia"])
    assert {"ts_s", "fmax_mm_min", "umax_v"} <= set(doc["cnc"])


def test_show_json_values_match_thesis():
    doc = show_json("--preset", "mazak-stx48", "--axis", "x", "--kp", "2730.7")
    d, mo = doc["derived"], doc["moments"]
    # docs/thesis.md table, to the printed digits (see tests/feeddrive/machine/test_derived.py)
    assert round(d["kv_per_s"], 2) == 43.67
    # tau with the total inertia (the default): the thesis's 3.0009 ms x Jt / J (4.15, 4.1)
    assert d["inertia"] == "total"
    assert round(d["alpha"], 4) == 0.7695
    assert d["tau_s"] * 1e3 == pytest.approx(3.0009 * 53.0884 / 26.0, abs=5e-4)
    thesis = show_json("--kp", "2730.7", "--inertia", "motor")["derived"]
    assert round(thesis["tau_s"] * 1e3, 4) == 3.0009 and thesis["inertia"] == "motor"
    assert round(d["k1_rad_per_v_s"], 3) == 32.923 and d["blu_um"] == pytest.approx(4.0)
    assert d["kp_for_feed"] == pytest.approx(20480.0)  # default feed: 15000 mm/min
    assert round(mo["rapid"]["static_nm"], 4) == 1.6304
    assert round(mo["cutting"]["total_nm"], 4) == 1.5801
    assert round(doc["inertia"]["total_kgm2"] * 1e4, 4) == 53.0884
    assert doc["cnc"] == {"ts_s": 0.001, "fmax_mm_min": 24000.0, "umax_v": 10.0,
                          "dac_bits": 16}


def test_show_kp_and_feed_options():
    doc = show_json("--kp", "20480", "--feed", "2000")
    assert round(doc["derived"]["kv_per_s"], 1) == 327.5
    # 1 / (2 sqrt(Kv tau)) with tau = 6.1273 ms (total inertia, the default)
    assert doc["derived"]["damping_ratio"] == pytest.approx(
        1 / (2 * math.sqrt(327.49309 * 6.12734e-3)), rel=1e-5)
    assert round(doc["derived"]["kp_for_feed"], 1) == 2730.7
    # docs/thesis.md's 0.50: the thesis's assumption (tau = 3.0 ms, rotor inertia only)
    doc = show_json("--kp", "20480", "--feed", "2000", "--inertia", "motor")
    assert round(doc["derived"]["damping_ratio"], 2) == 0.50


def test_show_set_override_and_y_axis():
    doc = show_json("--axis", "y", "--set", "y.load.mass_kg=800")
    assert doc["axis"] == "y" and doc["parameters"]["load"]["mass_kg"] == 800.0


def test_show_text_output():
    result = run("machine", "show", "--kp", "2730.7")
    assert result.exit_code == 0
    for text in ("[derived]", "kv_per_s", "[moments]", "rapid", "1.6304", "[accel_check]"):
        assert text in result.stdout


def test_list_json_and_text():
    result = run("machine", "list", "--json")
    assert result.exit_code == 0
    names = {r["preset"] for r in json.loads(result.stdout)["presets"]}
    assert {"mazak-stx48", "fibre-gantry-ac"} <= names
    text = run("machine", "list")
    assert "mazak-stx48" in text.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--preset", "nope"], "feeddrive: error: unknown machine preset 'nope' (valid: "),
        (["--axis", "z"], "feeddrive: error: mazak-stx48.toml: no axis 'z' (valid: x, y)"),
        (["--set", "x.controller.kp"], "feeddrive: error: --set 'x.controller.kp': expected "
         "KEY=VALUE"),
        (["--kp", "-5"], "feeddrive: error: kp: expected a positive finite number, got -5.0"),
        (["--feed", "0"], "feeddrive: error: feed_mm_min: expected a positive feed, got 0.0"),
    ],
)
def test_show_errors_exit_3(args, message):
    result = run("machine", "show", *args)
    assert result.exit_code == 3
    assert result.stderr.startswith(message), result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_show_bad_file_exit_3(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_bytes(b"[cnc]\nts_s = -1\nfmax_mm_min = 1\n[dac]\numax_v = 10\nbits = 16\n"
                     b"[axes.x]\n")
    result = run("machine", "show", "--preset", str(path))
    assert result.exit_code == 3
    assert result.stderr.strip() == (
        "feeddrive: error: broken.toml: [cnc] ts_s: expected a positive number (s), got -1")


def test_command_modules_import_light():
    # --help must stay fast: the command modules import click and metro.clikit only.
    import subprocess
    import sys

    code = ("import sys, feeddrive.commands.machine, feeddrive.commands.analyze; "
            "heavy = {'numpy', 'control', 'matplotlib', 'scipy'} & set(sys.modules); "
            "sys.exit(', '.join(sorted(heavy)) or None)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False)
    assert proc.returncode == 0, proc.stderr


def test_show_conventional_options():
    doc = show_json("--kv", "43.67", "--td", "0.001", "--ff-percent", "50")
    d = doc["derived"]
    assert d["kv_per_s"] == pytest.approx(43.67, rel=1e-12)
    assert d["td_s"] == pytest.approx(0.001, rel=1e-12)
    assert d["ff_percent"] == pytest.approx(50.0, rel=1e-12)
    # panel values as units.py defines them: Kd = Kp Td / 10 ms
    assert d["kd"] == pytest.approx(d["kp"] * 0.1, rel=1e-12)
    assert doc["gains"]["kd_v_per_m_s"] == pytest.approx(0.001 * doc["gains"]["kp_v_per_m"],
                                                         rel=1e-12)


@pytest.mark.parametrize(("a", "b"), [("--kp", "--kv"), ("--kd", "--td"),
                                      ("--kff", "--ff-percent")])
def test_show_both_forms_is_usage_error(a, b):
    result = run("machine", "show", a, "1", b, "1")
    assert result.exit_code == 2
    assert f"give {a} or {b}, not both" in result.stderr


# ------------------------------------------------ machine init (#16 item 8)

@pytest.mark.parametrize("preset", ["mazak-stx48", "fibre-gantry-ac"])
def test_init_writes_a_commented_preset_that_loads_back(tmp_path, preset):
    from feeddrive.machine.params import load_machine

    f = tmp_path / "my-machine.toml"
    res = run("machine", "init", str(f), "--from", preset)
    assert res.exit_code == 0, res.stderr
    text = f.read_text(encoding="utf-8")
    assert text.startswith("# Machine file for feeddrive") and f"--preset {f}" in text
    mine, bundled = load_machine(f), load_machine(preset)
    assert mine.name == bundled.name
    assert mine.axis("x").load.mass_kg == bundled.axis("x").load.mass_kg
    doc = show_json("--preset", str(f), "--axis", "x")
    assert doc["machine"]["source"] == "my-machine.toml"


def test_init_default_preset_overwrite_and_unknown(tmp_path):
    f = tmp_path / "m.toml"
    assert run("machine", "init", str(f)).exit_code == 0
    assert "MAZAK" in f.read_text(encoding="utf-8")
    again = run("machine", "init", str(f))
    assert again.exit_code == 2 and "pass --overwrite" in again.stderr
    assert run("machine", "init", str(f), "--overwrite").exit_code == 0
    bad = run("machine", "init", str(tmp_path / "n.toml"), "--from", "nope")
    assert bad.exit_code == 3 and "mazak-stx48" in bad.stderr
    assert not (tmp_path / "n.toml").exists()
