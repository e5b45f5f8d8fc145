"""Tests of the whole-program simulation (feeddrive.studies.program) and its plots."""

import math

import numpy as np
import pytest

from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import plan_program
from feeddrive.cnc.reference import sample_plan
from feeddrive.drive.simulate import drives_from_machine
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.plot.program import deviation_map_points, plot_deviation_map, plot_program_path
from feeddrive.studies.program import feature_table, simulate_program, split_points

KP = 2730.7  # thesis 4.70: the Kp for F = 2000 mm/min
THREE_CIRCLES = ("G21 G90 G0 X30 Y0\nM3 S1\nG1 F2000\n" + "G3 X30 Y0 I-30 J0\n" * 3 + "M5\n")
HOLES = ("G21 G90\nG0 X5 Y0\nM3 S1\nG4 P0.3\nG1 X6 F2000\nG3 X6 Y0 I-6 J0\nM5\n"
         "G0 X25 Y0\nM3\nG4 P0.3\nG1 X26\nG3 X26 Y0 I-6 J0\nG1 X27\nM5\n")


def run(text, machine, **kw):
    prog = parse_gcode(text)
    plan = plan_program(prog, machine)
    ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
    return simulate_program(plan, ref, machine, kp=KP, **kw)


def test_steady_circle_radius_loss_matches_the_closed_form():
    # equal axes (Y given X's mass) so the steady circle is round; linear model
    machine = load_machine("mazak-stx48", overrides=["y.load.mass_kg=400"])
    sim = run(THREE_CIRCLES, machine, ideal=True)
    arcs = [f for f in feature_table(sim) if f["feature"] == "arc"]
    middle = arcs[1]  # at constant speed, one revolution after the start transient
    d = drives_from_machine(machine, axes=("x", "y"), kp=KP, duty="cutting")
    kv, tau, ts = float(d.kv_per_s[0, 0]), float(d.tau_s[0, 0]), machine.cnc.ts_s
    w = (2000.0 / 60.0) / 30.0
    s = 1j * w
    loop = kv * np.exp(-s * ts / 2) / (s * (1 + tau * s))  # ZOH + sampling ~ Ts/2 dead time
    loss_um = 30.0 * (1 - abs(loop / (1 + loop))) * 1000.0
    # the Ts/2 dead-time reading of the sampled loop is exact to O((w Ts)^2) ~ 1e-6
    assert middle["radius_error_um"] == pytest.approx(-loss_um, rel=1e-4)
    assert middle["roundness_um"] < 1e-6
    assert sim.summary()["kv_per_s"]["x"] == pytest.approx(kv, rel=1e-12)


def test_split_run_agrees_with_the_whole_run():
    machine = load_machine("mazak-stx48")
    prog = parse_gcode(HOLES)
    plan = plan_program(prog, machine)
    ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
    assert split_points(ref, settle_s=0.2, pieces=8) == [0, int(np.flatnonzero(
        (ref.segment == 4) & ref.moving)[0]) - 1]  # end of the second dwell
    blu_um = 4.0  # 10 mm pitch / 2500 pulses (thesis 4.1)
    for ideal, tol_um in ((True, 1e-6), (False, blu_um)):
        a = simulate_program(plan, ref, machine, kp=KP, ideal=ideal, substeps=1,
                             max_pieces=8, settle_s=0.2)
        b = simulate_program(plan, ref, machine, kp=KP, ideal=ideal, substeps=1,
                             split="none")
        assert a.n_pieces == 2 and b.n_pieces == 1
        diff_um = np.hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm) * 1000
        # linear: the error left after the dwell is exp(-Kv 0.3 s) ~ 2e-6 of its size;
        # with friction the axes stop somewhere inside the stiction band (tens of µm wide
        # at this Kv); the run-in before each piece brings them within one BLU of the
        # whole run's stop (measured: 1.0-1.6 µm here, 0.2 µm on testpart1.nc)
        assert diff_um[a.cutting].max() < tol_um, (ideal, diff_um.max())


def test_feature_table_kinds_and_corner_sign():
    machine = load_machine("mazak-stx48")
    text = "G21 G90\nM3 S1\nG1 X20 F6000\nG1 Y20\nG1 X0\nM5\n"  # two left turns
    sim = run(text, machine, ideal=True)
    feats = feature_table(sim)
    assert [f["feature"] for f in feats] == ["straight", "corner", "straight", "corner",
                                             "straight"]
    corners = [f for f in feats if f["feature"] == "corner"]
    assert [c["turn_deg"] for c in corners] == pytest.approx([90.0, 90.0])
    assert corners[0]["vertex_mm"] == [20.0, 0.0]
    # a lagging axis cuts the corner short: the path passes inside, i.e. left of travel
    assert all(c["deviation_um"] > 0 for c in corners)
    s = sim.summary()
    assert s["contour_error_um"]["max_abs"] == pytest.approx(
        max(abs(c["deviation_um"]) for c in corners), rel=1e-12)


def test_corner_kinds_material_side_and_the_closing_corner():
    machine = load_machine("mazak-stx48")
    # a 10 mm square hole entered by a lead-in from its centre, then the 40 mm outline cut
    # clockwise from its corner (no lead-in: its fourth corner is where it closes); each
    # pierced with a 0.5 s dwell, in which the axes settle after the rapid move
    text = ("G21 G90 G0 X20 Y20\nM3 S1\nG4 P0.5\nG1 X20 Y25 F3000\nX15\nY15\nX25\nY25\nX20\n"
            "M5\nG0 X0 Y0\nM3\nG4 P0.5\nG1 Y40\nX40\nY0\nX0\nM5\n")
    sim = run(text, machine, ideal=True)
    corners = [f for f in feature_table(sim) if f["feature"] == "corner"]
    kinds = [(c["vertex_mm"], c["corner_kind"], c["material_side"], c["closing"])
             for c in corners]
    assert kinds == [
        ([20.0, 25.0], "lead-in", None, False),
        ([15.0, 25.0], "inner", "right", False), ([15.0, 15.0], "inner", "right", False),
        ([25.0, 15.0], "inner", "right", False), ([25.0, 25.0], "inner", "right", False),
        ([0.0, 40.0], "outer", "right", False), ([40.0, 40.0], "outer", "right", False),
        ([40.0, 0.0], "outer", "right", False), ([0.0, 0.0], "outer", "right", True)]
    for c in corners[1:]:
        # material on the right: a deviation to the left of travel (+ in the left
        # convention) is away from it (+ in the material convention)
        assert c["deviation_material_um"] == c["deviation_um"]
        # the lagging axes cut every corner short (inside the turn): into the part at
        # its convex corners (overcut, -), leaving material in its concave ones (+)
        assert (c["deviation_material_um"] < 0) == (c["corner_kind"] == "outer")
    # the three corners the outline passes at full feed agree within 2 % (280 µm); at
    # the closing one the cut starts from rest and ends at rest: no rounding (< 1 µm)
    outer = [abs(c["deviation_um"]) for c in corners[5:]]
    assert max(outer[:3]) / min(outer[:3]) < 1.02 and outer[3] < 1.0
    assert corners[0]["deviation_material_um"] is None


def test_bad_options():
    machine = load_machine("mazak-stx48")
    plan = plan_program(parse_gcode("G21 G1 X1 F100"), machine)
    ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
    with pytest.raises(InputError, match="split: expected one of auto, none, got 'x'"):
        simulate_program(plan, ref, machine, split="x")
    with pytest.raises(InputError, match="CNC period is 0.001 s"):
        simulate_program(plan, sample_plan(plan, ts_s=0.002), machine)


def test_plots_carry_the_data():
    machine = load_machine("mazak-stx48")
    sim = run("G21 G90\nM3 S1\nG1 X20 F6000\nG1 Y20\nM5\nG0 X0 Y0\n", machine, ideal=True)
    ax = plot_deviation_map(sim, magnification=100)
    pts = ax.collections[0].get_offsets()
    assert np.allclose(pts, deviation_map_points(sim, 100))
    # points on the first straight (y = 0 line) are displaced by 100 x their error along +y
    first = np.flatnonzero(sim.cutting)
    on_x = (sim.contour_element[first] == 0)
    assert np.allclose(pts[on_x, 1], 100 * sim.contour_error_um[first][on_x] / 1000, atol=1e-9)
    assert "x100" in ax.get_title() and ax.get_aspect() == 1.0
    ax2 = plot_program_path(sim.plan.program)
    assert [t.get_text() for t in ax2.get_legend().get_texts()] == ["cut", "rapid"]
    assert math.isclose(ax2.lines[0].get_xdata()[-1], 20.0)


def test_cut_error_ignores_rapid_moves_nearby():
    # a rapid crosses the cut line x = 0..20 at x = 10 just before it is cut
    machine = load_machine("mazak-stx48")
    sim = run("G21 G90\nG0 X10 Y-5\nG0 Y5\nG0 X0 Y0\nM3 S1\nG1 X20 F6000\nM5\n", machine,
              ideal=True)
    cut = sim.cutting
    assert cut.any()
    # exact reference: the distance to the line y = 0, + left of travel (+x) = +y
    assert np.allclose(sim.contour_error_um[cut], sim.y_mm[cut] * 1000.0, atol=1e-9)
    assert np.all(sim.contour_element[cut] == 3)


def test_deviation_map_decimates_to_max_points_keeping_the_peaks():
    from feeddrive.plot.program import decimate_peaks

    v = np.sin(np.arange(10_001) / 50.0)
    v[1234] = 7.0
    idx = decimate_peaks(v, 100)
    assert idx.size <= 100 and 1234 in idx and np.all(np.diff(idx) > 0)
    assert decimate_peaks(v[:50], 100).tolist() == list(range(50))
    machine = load_machine("mazak-stx48")
    sim = run("G21 G90\nM3 S1\nG1 X20 F6000\nG1 Y20\nM5\nG0 X0 Y0\n", machine, ideal=True)
    ax = plot_deviation_map(sim, magnification=100, max_points=50)
    pts = ax.collections[0].get_offsets()
    assert len(pts) <= 50
    assert np.allclose(pts, deviation_map_points(sim, 100, max_points=50))
    peak = np.max(np.abs(sim.contour_error_um[sim.cutting]))
    assert np.max(np.abs(ax.collections[0].get_array())) == peak
    # the programmed cut drawn from the elements: (0, 0) -> (20, 0) -> (20, 20)
    line = ax.lines[0]
    assert line.get_xdata().tolist() == [0.0, 20.0, 20.0]
