"""feeddrive.cnc.in_position: the in-position wait after rapid moves, against the slow pole of
the position loop, and its refusal of a band inside the friction dead band."""

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.in_position import in_position_checks, plan_with_in_position
from feeddrive.cnc.reference import sample_plan
from feeddrive.drive.simulate import drives_from_machine
from feeddrive.errors import ComputationError
from feeddrive.machine.params import load_machine
from feeddrive.studies.program import feature_table, simulate_program

KP = 2730.7
# a rapid of 100 mm along X, then the cut starts at once (no pierce dwell)
PROGRAM = "G21 G90 G0 X100\nM3 S1\nG1 X110 F2000\nM5\nG0 X0 Y50\nG4 P0.3\nG1 Y60\nM5\nM2\n"


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def overdamped():
    # the rotor's inertia made negligible: tau = 3.35 ms (screw and table), Kv tau = 0.146,
    # two real poles (the preset's full inertia gives Kv tau = 0.27, a complex pair)
    return load_machine("mazak-stx48", overrides=["axes.x.motor.j_kgm2=1e-9",
                                                  "axes.y.motor.j_kgm2=1e-9"])


def runner(machine, **kw):
    return lambda plan: simulate_program(plan, sample_plan(plan, ts_s=machine.cnc.ts_s),
                                         machine, kp=KP, **kw)


def test_checked_moves():
    prog = parse_gcode(PROGRAM)
    # moves: G0 X100, G1 X110, G0 X0 Y50, G1 Y60 (the dwell is not a move)
    assert in_position_checks(prog) == {0: "rapid", 2: "rapid"}
    g61 = parse_gcode("G21 G90 G0 X5\nG0 X0\nG1 X10 F1000\nG61 Y10\nX0\nG64 Y0\nX5 G9\nY5")
    # a rapid before a rapid is not checked; G61 feed moves are; G9 for its block only
    assert in_position_checks(g61) == {1: "rapid", 3: "exact-stop", 4: "exact-stop",
                                       6: "exact-stop"}


def test_exact_stop_corners_are_turned_in_position(machine):
    # a square in G61: without the check the second axis starts when the first one's
    # reference stops, while the axis itself still lags; with it, within the band
    text = "G21 G90 G61\nG0 X0 Y0\nM3 S1\nG4 P0.5\nG1 X20 F3000\nY20\nX0\nY0\nM5\n"
    prog = parse_gcode(text)
    run = runner(machine, ideal=True)
    from feeddrive.cnc.plan import plan_program

    plain = feature_table(run(plan_program(prog, machine)))
    plan, info = plan_with_in_position(prog, machine, band_um=5.0, simulate=run)
    checked = feature_table(run(plan))
    assert [w["after"] for w in info["waits"]] == ["exact-stop"] * 3
    dev = [abs(f["deviation_um"]) for f in checked if f["feature"] == "corner"]
    dev0 = [abs(f["deviation_um"]) for f in plain if f["feature"] == "corner"]
    assert len(dev) == len(dev0) == 4   # three turned, one where the square closes
    # turned within the band (the first axis is in position when the second starts,
    # whose own lag runs along the new segment: measured 0.8-1.2 µm); without the check
    # the path leaves the corner by min(Y's travel, X's remaining lag): 12-14 µm
    assert max(dev[:3]) <= 5.0 and min(dev0[:3]) > 10.0


def test_waits_follow_the_slow_pole_of_the_loop(overdamped):
    machine = overdamped
    prog = parse_gcode(PROGRAM)
    run = runner(machine, ideal=True)
    waits = {}
    for band in (5.0, 100.0):
        plan, info = plan_with_in_position(prog, machine, band_um=band, simulate=run)
        waits[band] = info["waits"][0]["wait_s"]
        assert [w["line"] for w in info["waits"]] == [1, 5]
        # the second pass starts the cut when the axes are within the band, not earlier
        sim = run(plan)
        t = sim.reference.t_s
        k = int(np.flatnonzero(t >= plan.moves[1].t_start_s - 1e-12)[0])
        worst = np.max(np.abs(sim.following_error_um), axis=0)
        assert worst[k] <= band < worst[k - 1]
    # after the stop the lag decays with the slow pole of s^2 tau + s + Kv = 0 (the
    # fast one, ~-245 1/s, has died out): waits for two bands differ by ln(b2/b1)/|p1|
    d = drives_from_machine(machine, axes=("x",), kp=KP, duty="cutting")
    kv, tau = float(d.kv_per_s[0, 0]), float(d.tau_s[0, 0])
    p1 = (-1 + math.sqrt(1 - 4 * kv * tau)) / (2 * tau)
    expected = math.log(100.0 / 5.0) / -p1
    # each wait ends on a 1 ms sample: the difference within 1 ms (+ 2 %)
    assert waits[5.0] - waits[100.0] == pytest.approx(expected, abs=1e-3 + 0.02 * expected)


def test_a_band_inside_the_friction_dead_band_is_refused(machine):
    prog = parse_gcode(PROGRAM)
    with pytest.raises(ComputationError, match=r"^in-position band 5 µm not reached within "
                       r"2 s after the rapid move at line 1: X stops \d+\.\d µm"):
        plan_with_in_position(prog, machine, band_um=5.0, simulate=runner(machine))


def test_cli(tmp_path):
    f = tmp_path / "p.nc"
    f.write_text(PROGRAM)
    res = CliRunner().invoke(cli, ["simulate", "program", str(f), "--kp", str(KP),
                                   "--in-position-um", "60", "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    ip = doc["in_position"]
    assert ip["band_um"] == 60.0 and [w["line"] for w in ip["waits"]] == [1, 5]
    assert [w["after"] for w in ip["waits"]] == ["rapid", "rapid"]
    assert ip["total_wait_s"] == pytest.approx(sum(w["wait_s"] for w in ip["waits"]))
    assert doc["time"]["settle_s"] == pytest.approx(ip["total_wait_s"])
    bad = CliRunner().invoke(cli, ["simulate", "program", str(f), "--in-position-um", "5"])
    assert bad.exit_code == 4 and bad.stderr.startswith("feeddrive: error: in-position band")
    assert bad.stderr.count("\n") == 1
