"""CLI tests of ``feeddrive tune`` (CliRunner: exit code, parsed JSON, stderr text)."""

import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from metro.clikit import CliState
from metro.resources import data_path

FAST = ["tune", "--ideal", "--radius", "5", "--feed", "3000", "--matched",
        "--td-range", "0", "0", "--ff-range", "0", "0", "--kv-range", "20", "120",
        "--grid", "3", "--maxiter", "2", "--popsize", "5"]


class _Runner:
    def invoke(self, _cli, args):
        return CliRunner().invoke(cli, args, obj=CliState("feeddrive"))


@pytest.fixture(scope="module")
def runner():
    return _Runner()


def test_json_document_keys(runner):
    r = runner.invoke(cli, [*FAST, "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["schema"] == "feeddrive.tune/1"
    for block in ("recommended", "current"):
        assert isinstance(doc[block]["objective_um"], float)
        for axis in ("x", "y"):
            assert {"kp", "kd", "kff", "kv_per_s"} <= set(doc[block][axis])
    c = doc["constraints"]
    assert {"peak_current_a", "imax_a", "damping_ratio", "binding"} <= set(c)
    assert c["imax_a"] == 132.0
    assert c["binding"] == "damping_ratio"
    # the current setting: Kp 2730.7 of the preset. With the total inertia (the default) its
    # loop is underdamped (zeta 1 / (2 sqrt(Kv tau)) = 0.97 on X, 0.92 on Y, below the floor
    # 1): infeasible, and the recommendation on the damping floor loses more radius than it
    assert doc["current"]["x"]["kp"] == pytest.approx(2730.7)
    assert doc["current_feasible"] is False
    assert min(c["damping_ratio"].values()) >= 1.0
    assert doc["recommended"]["objective_um"] > doc["current"]["objective_um"]


def test_text_and_report(runner, tmp_path):
    out = tmp_path / "rep"
    r = runner.invoke(cli, [*FAST, "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert "binding constraint: damping_ratio" in r.stdout
    assert "checks (thesis rules of thumb vs the search)" in r.stdout
    assert {p.name for p in out.iterdir()} == {"report.md", "report.json", "map_kp.png",
                                               "map_kd_kff.png"}
    doc = json.loads((out / "report.json").read_text())
    assert doc["schema"] == "feeddrive.tune/1"


def test_bad_range_exits_3(runner):
    r = runner.invoke(cli, ["tune", "--kv-range", "0", "10"])
    assert r.exit_code == 3
    assert "error: kv_per_s: expected a low bound > 0, got 0" in r.stderr


def test_bad_test_name_exits_2(runner):
    r = runner.invoke(cli, ["tune", "--test", "square"])
    assert r.exit_code == 2
    assert "'square' is not one of 'circle', 'corner'" in r.stderr


def test_program_option(runner, tmp_path):
    nc = tmp_path / "sq.nc"
    nc.write_bytes(b"G21 G90 G64\nG00 X0 Y0\nM03\nG01 X8. F3000.\nY8.\nX0.\nY0.\nM05\nM30\n")
    # the damping floor out of the way (with the total inertia, Kv 40-60 is zeta 0.8-1.0):
    # this test is about the acceleration constraint
    args = ["tune", "--program", str(nc), "--ideal", "--matched", "--td-range", "0", "0",
            "--ff-range", "0", "0", "--kv-range", "40", "60", "--grid", "2", "--maxiter", "1",
            "--popsize", "5", "--damping-min", "0.7", "--json"]
    # the preset with the feed kept through corners (its own rule is Fanuc-type "angle")
    keep = tmp_path / "keep.toml"
    keep.write_text(data_path("machines/mazak-stx48.toml").read_text().replace(
        'model = "angle"', 'model = "keep"'))
    # G64 corners without slow-down: the table accelerates beyond the 1.5 m/s2 of the
    # preset at every Kv in the box -> no feasible setting, exit 4
    r = runner.invoke(cli, [*args, "--preset", str(keep)])
    assert r.exit_code == 4
    assert "error: tune: no evaluated setting meets the constraints" in r.stderr
    # the preset's Fanuc-type corner deceleration (10 mm/s at 90 degrees) keeps it feasible
    r = runner.invoke(cli, args)
    assert r.exit_code == 0, r.output
    r = runner.invoke(cli, [*args, "--accel-max", "50"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert [t["kind"] for t in doc["settings"]["tests"]] == ["program"]
    assert doc["recommended"]["objective_um"] <= doc["current"]["objective_um"]
