"""Issue 16 item 7: the three CLIs agree on option names, defaults, errors and units."""

from __future__ import annotations

import inspect
import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli as feeddrive_cli
from metro.cli import cli as metro_cli
from metro.clikit import CliState
from metro.sniff import sniff
from nesting.cli import cli as nesting_cli

CLIS = {"metro": metro_cli, "nesting": nesting_cli, "feeddrive": feeddrive_cli}

DXF = (b"0\nSECTION\n2\nENTITIES\n0\nLINE\n8\n0\n10\n0.0\n20\n0.0\n11\n5.0\n21\n0.0\n"
       b"0\nENDSEC\n0\nEOF\n")
IGES = (b"laserkit test".ljust(72) + b"S      1\n"
        + b"1H,,1H;,,,,,,;".ljust(72) + b"G      1\n")
GCODE = b"%\nO1000 (test)\nG21 G90\nG0 X0 Y0\nG1 X10 Y0 F2000\nM30\n%\n"
CSV = b"x,y\n22.0,0.0\n0.0,22.0\n-22.0,0.0\n0.0,-22.0\n15.556,15.556\n"
PNG = b"\x89PNG\r\n\x1a\n" + b"\x00" * 32


def run(prog, *args):
    return CliRunner().invoke(CLIS[prog], [str(a) for a in args], obj=CliState(prog))


def write(tmp_path, name, data):
    p = tmp_path / name
    p.write_bytes(data)
    return p


@pytest.mark.parametrize(("data", "kind"), [(DXF, "dxf"), (IGES, "iges"), (GCODE, "gcode"),
                                            (CSV, "csv"), (PNG, "png"),
                                            (b"II*\x00rest", "tiff"), (b"\xff\xd8\xff\xe0", "jpeg"),
                                            (b"hello world\n", None)])
def test_sniff_kinds(tmp_path, data, kind):
    assert sniff(write(tmp_path, "f.bin", data)) == kind


@pytest.mark.parametrize(("prog", "args", "data", "name", "what", "use"), [
    ("feeddrive", ["simulate", "program"], CSV, "part.csv", "a CSV of numbers (points)",
     "metro report"),
    ("feeddrive", ["program", "info"], CSV, "part.nc", "a CSV of numbers (points)",
     "metro report"),
    ("feeddrive", ["program", "info"], IGES, "part.igs", "an IGES file", "metro report"),
    ("metro", ["report"], DXF, "part.csv", "a DXF drawing", "nesting analyze"),
    ("metro", ["info"], GCODE, "part.txt", "a G-code program", "feeddrive simulate program"),
    ("nesting", ["analyze"], GCODE, "plan.dxf", "a G-code program",
     "feeddrive simulate program"),
    ("nesting", ["analyze"], GCODE, "plan.nc", "a G-code program",
     "feeddrive simulate program"),
])
def test_wrong_kind_of_file_says_what_it_is(tmp_path, prog, args, data, name, what, use):
    res = run(prog, *args, write(tmp_path, name, data))
    assert res.exit_code == 3, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1
    assert f"this is {what}, not what '{prog} {' '.join(args)}' reads" in lines[0]
    assert f"use '{use}' for it" in lines[0]


def test_right_kind_still_read(tmp_path):
    res = run("metro", "info", write(tmp_path, "hole.csv", CSV), "--json")
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["input"]["n_points"] == 5


@pytest.mark.parametrize(("prog", "args", "suggestion"), [
    ("metro", ["reprot"], "report"),
    ("nesting", ["analse"], "analyze"),
    ("feeddrive", ["simulat"], "simulate"),
    ("feeddrive", ["study", "cirle"], "circle"),
])
def test_misspelled_subcommand_did_you_mean(prog, args, suggestion):
    res = run(prog, *args)
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and f"Did you mean '{suggestion}'?" in lines[0]


def test_nesting_analyse_is_analyze(tmp_path):
    res = run("nesting", "analyse", "--help")
    assert res.exit_code == 0 and "Material utilisation of PLAN" in res.stdout
    res = run("nesting", "analyse", write(tmp_path, "plan.dxf", GCODE))
    assert res.exit_code == 3 and "'nesting analyze' reads" in res.stderr


def _option(cmd, name):
    return next(p for p in cmd.params if p.name == name)


def _command(*path):
    ctx = feeddrive_cli.make_context("feeddrive", ["--help"], resilient_parsing=True)
    cmd = feeddrive_cli
    for word in path:
        cmd = cmd.get_command(ctx, word)
    return cmd


def test_corner_options_share_names():
    tune, corner = _command("tune"), _command("study", "corner")
    for name in ("--leg-mm", "--mode"):
        assert any(name in p.opts for p in tune.params), name
        assert any(name in p.opts for p in corner.params), name
    assert not any({"--leg", "--corner-mode"} & set(p.opts) for p in tune.params)
    res = run("feeddrive", "tune", "--leg", "5")
    assert res.exit_code == 2 and "No such option '--leg'" in res.stderr


@pytest.mark.parametrize("path", [("study", "positioning"), ("study", "circle"),
                                  ("study", "corner"), ("tune",), ("analyze",),
                                  ("machine", "show")])
def test_one_inertia_default_named_in_the_help(path):
    from feeddrive.drive.drives import drives_from_machine
    from feeddrive.machine.inertia_rule import DEFAULT_INERTIA

    opt = _option(_command(*path), "inertia")
    # one rule (issue 15 item 2): the physics, the same default as the API's
    assert opt.default == DEFAULT_INERTIA == "total"
    assert inspect.signature(drives_from_machine).parameters["inertia"].default == "total"
    assert "the default of every feeddrive command" in opt.help


@pytest.mark.parametrize("path", [("study", "positioning"), ("study", "circle"),
                                  ("study", "corner")])
def test_studies_take_conventional_gains(path):
    names = {p.name for p in _command(*path).params}
    assert {"kv_per_s", "td_s", "ff_percent", "kp", "kd", "kff"} <= names


def test_circle_kv_sets_the_loop_gain():
    res = run("feeddrive", "study", "circle", "--kv", "43.67", "--ideal", "--revolutions",
              "0.25", "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["kv_per_s"]["x"] == pytest.approx(43.67, rel=1e-3)  # panel Kp rounds
    clash = run("feeddrive", "study", "circle", "--kv", "40", "--kp", "2000")
    assert clash.exit_code == 2 and "give --kp or --kv, not both" in clash.stderr


def test_positioning_text_units_and_tiny_values():
    res = run("feeddrive", "study", "positioning", "--kp", "20480", "--distance", "20",
              "--ideal")
    assert res.exit_code == 0, res.output
    summary = res.stdout.split("thesis vs ours:")[0]  # the command's own lines
    assert " um" not in summary and "µm" in summary
    assert "n/a s" not in summary and "e-1" not in summary
    assert "final error 0 µm" in summary  # a round-off 1e-12 prints as 0
    assert "(total inertia)" in summary


@pytest.mark.parametrize(("n", "text"), [(0, "0 holes"), (1, "1 hole"), (2, "2 holes")])
def test_nesting_singular_counts(n, text):
    from nesting.commands.analyze import _count

    assert _count(n, "hole") == text
