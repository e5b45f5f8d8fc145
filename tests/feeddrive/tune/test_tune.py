"""Tests of feeddrive.tune.search / tune_objective against closed forms and independent paths.

Small, fast circles (R = 5 mm at 3000 mm/min: 0.63 s per revolution) on the thesis's
machine preset; the ideal (linear) loop where a closed form exists.
"""

import math

import numpy as np
import pytest

from feeddrive.errors import InputError
from feeddrive.machine import derived
from feeddrive.machine.params import load_machine
from feeddrive.studies.circle import axis_gain
from feeddrive.tune.objective import TuneTest, build_problem, evaluate
from feeddrive.tune.search import Floors, SearchBounds, TuneSettings, to_panel, tune

R_MM, F_MM_MIN = 5.0, 3000.0
SMALL = (TuneTest(kind="circle", radius_mm=R_MM, feed_mm_min=F_MM_MIN),)


EQUAL = ("y.load.mass_kg=400",)  # Y's table as heavy as X's: equal Jt, equal axes


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def equal():
    # matched axes: with the total inertia (the default) Y's heavier table (600 kg, an
    # ASSUMPTION of the preset) gives it a larger tau; with X's mass both are one loop
    return load_machine("mazak-stx48", overrides=EQUAL)


def _tau(machine, axis="x"):
    """tau = alpha R Jt / (R B + Kt Kemf) (3.10-3.12 with Jt of 3.35: the default inertia)."""
    from feeddrive.machine import moments

    ax = machine.axis(axis)
    return derived.tau_s(ax.motor, ax.speed_loop, machine.dac,
                         j_kgm2=moments.inertia(ax).total_kgm2)


def _gain(machine, kv, td=0.0, ff=0.0, axis="x"):
    """Closed-form gain of the sampled-data loop at the circle's frequency."""
    from feeddrive.machine import units

    ax = machine.axis(axis)
    k1 = derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac)
    kg = derived.kg_m_per_rad(ax.transmission)
    g = units.conventional_to_gains(kv_per_s=kv, td_s=td, ff_percent=ff, k1_rad_per_v_s=k1,
                                    kg_m_per_rad=kg)
    return axis_gain(kp_v_per_m=g.kp_v_per_m, kd_v_s_per_m=g.kd_v_per_m_s,
                     kff_v_s_per_m=g.kff_v_per_m_s, k1_rad_per_v_s=k1, tau_s=_tau(machine, axis),
                     kg_m_per_rad=kg, ts_s=machine.cnc.ts_s,
                     omega_rad_s=F_MM_MIN / 60.0 / R_MM)


def test_evaluate_matches_closed_form_radius_loss(equal):
    machine = equal
    # ideal loop, equal axes: the steady radius loss is R (1 - |T(jw)|) exactly (sampled
    # loop at the samples); tolerance 0.5 % of the loss (start transient decayed to
    # e^-10 of it over the measured revolution)
    p = build_problem(machine, SMALL, ideal=True, kv_min_per_s=20.0)
    s = np.array([[40.0, 40.0, 0, 0, 0, 0], [80.0, 80.0, 0.001, 0.001, 50.0, 50.0]])
    ev = evaluate(p, s)
    for row, obj in zip(s, ev["objective_um"], strict=True):
        loss = abs(R_MM * (1.0 - abs(_gain(machine, row[0], row[2], row[4])))) * 1000.0
        assert obj == pytest.approx(loss, rel=5e-3)
    # damping of each set: the closed form (1 + Kv Td) / (2 sqrt(Kv tau)), computed here
    tau = _tau(machine)
    assert ev["damping_ratio"][1, 0] == pytest.approx((1 + 80 * 0.001) / (2 * math.sqrt(80 * tau)))


def test_search_finds_the_damping_boundary(equal):
    machine = equal
    # P loop, matched axes, Kv free: the radius loss falls with Kv (Kv < 1/tau), so the
    # optimum sits on the damping floor: zeta = 1 / (2 sqrt(Kv tau)) = 1 -> Kv = 1/(4 tau)
    st = TuneSettings(tests=SMALL, ideal=True, grid_n=3, maxiter=3, popsize=5,
                      bounds=SearchBounds(kv_per_s=(20, 120), td_s=(0, 0), ff_percent=(0, 0),
                                          matched=True))
    res = tune(machine, st)
    doc = res.to_dict()
    kv_edge = 1.0 / (4.0 * _tau(machine))
    rec = doc["recommended"]
    # within 0.5 % below the boundary (the polish resolves 0.1 % of the 100 1/s range)
    assert kv_edge * 0.995 <= rec["x"]["kv_per_s"] <= kv_edge * (1 + 1e-9)
    assert rec["y"]["kv_per_s"] == rec["x"]["kv_per_s"]
    assert doc["constraints"]["binding"] == "damping_ratio"
    assert min(doc["constraints"]["damping_ratio"].values()) >= 1.0
    loss = R_MM * (1.0 - abs(_gain(machine, rec["x"]["kv_per_s"]))) * 1000.0
    assert rec["objective_um"] == pytest.approx(loss, rel=5e-3)
    # the preset's Kp 2730.7 (Kv 43.67 1/s) lies beyond the edge (Kv tau = 0.268 with the
    # total inertia, zeta 0.967 < 1): infeasible, and its smaller loss makes the
    # improvement negative, by the closed forms of both
    cur = doc["current"]
    assert cur["x"]["kv_per_s"] > kv_edge and not doc["current_feasible"]
    cur_loss = R_MM * (1.0 - abs(_gain(machine, cur["x"]["kv_per_s"]))) * 1000.0
    assert doc["improvement_percent"] == pytest.approx(
        100.0 * (1.0 - loss / cur_loss), abs=0.5)
    # panel units through feeddrive.machine.units: Kv -> Kp of derived.kv_per_s inverted
    c = derived.axis_constants(machine, "x", kp=rec["x"]["kp"])
    assert c.kv_per_s == pytest.approx(rec["x"]["kv_per_s"], rel=1e-9)
    assert rec["x"]["position_gain_0_01_per_s"] == pytest.approx(100 * rec["x"]["kv_per_s"])
    # the Kp map marks the recommendation at (Kp x, Kp y) in panel units
    from feeddrive.plot.tune import plot_tune_map

    ax = plot_tune_map(res, which="kp")
    star = next(ln for ln in ax.get_lines() if ln.get_label() == "recommended")
    assert star.get_xdata()[0] == pytest.approx(rec["x"]["kp"], rel=1e-9)
    assert star.get_ydata()[0] == pytest.approx(rec["y"]["kp"], rel=1e-9)
    assert ax.get_xlabel() == "Kp X [bit/mm]"
    with pytest.raises(InputError, match="which: expected one of kp, kd_kff"):
        plot_tune_map(res, which="kv")


def test_optimum_no_worse_than_grid_and_constraints_hold(machine):
    from feeddrive.drive.model import analyze, drive_model
    from feeddrive.drive.simulate import drives_from_machine, simulate

    st = TuneSettings(tests=SMALL, grid_n=4, maxiter=2, popsize=6, polish_iter=3,
                      bounds=SearchBounds(kv_per_s=(20, 200), td_s=(0, 0.002),
                                          ff_percent=(0, 0)),
                      floors=Floors(damping_ratio=0.8))
    res = tune(machine, st)
    doc = res.to_dict()
    rec = doc["recommended"]
    for m in res.maps:
        assert np.all(rec["objective_um"] <= m.objective_um[m.feasible] + 1e-9)
    # re-simulate the recommendation through the single-run path (scalar engine)
    p = build_problem(machine, SMALL, kv_min_per_s=20.0)
    ref = p.references[0]
    panel = to_panel(machine, res.recommended_settings)
    d = drives_from_machine(machine, axes=("x", "y"), duty="cutting",
                            kp={a: panel[a]["kp"] for a in "xy"},
                            kd={a: panel[a]["kd"] for a in "xy"},
                            kff={a: panel[a]["kff"] for a in "xy"})
    sim = simulate(d, ref.position_mm, velocity_mm_s=ref.velocity_mm_s, ts_s=p.ts_s)
    pos = sim.position_mm[0][:, ref.measured]
    obj = np.max(np.abs(np.hypot(pos[0], pos[1]) - R_MM)) * 1000.0
    assert obj == pytest.approx(rec["objective_um"], abs=1e-6)
    assert np.max(sim.metrics.peak_current_a) < 132.0
    assert not sim.metrics.current_limit_reached.any()
    assert np.max(np.abs(sim.command_v)) < 10.0 * (1 - 2.0 ** -15)
    for a in "xy":
        c = derived.axis_constants(machine, a, kp=panel[a]["kp"], kd=panel[a]["kd"])
        assert c.damping_ratio >= 0.8 - 1e-12
        an = analyze(drive_model(machine, a, kp=panel[a]["kp"], kd=panel[a]["kd"], delay=True))
        assert an.gain_margin_db >= 6.0 and an.phase_margin_deg >= 45.0


def test_roundness_search_matches_the_axes(machine):
    # unequal Kp give the ellipse; with roundness (max - min radius) the search must
    # match the gains. Current: Kpy = 1.5 Kpx; its roundness from the closed-form steady
    # path x = R Re(Tx e^jt), y = R Im(Ty e^jt) (0.5 % tolerance: start transient)
    m = load_machine("mazak-stx48", overrides=["y.controller.kp=4096.05", *EQUAL])
    st = TuneSettings(tests=SMALL, ideal=True, objective="roundness", grid_n=4, maxiter=4,
                      popsize=8, bounds=SearchBounds(kv_per_s=(30, 80), td_s=(0, 0),
                                                     ff_percent=(0, 0)))
    doc = tune(m, st).to_dict()
    cur = doc["current"]
    tx, ty = _gain(m, cur["x"]["kv_per_s"]), _gain(m, cur["y"]["kv_per_s"], axis="y")
    th = np.linspace(0, 2 * np.pi, 4000)
    e = np.exp(1j * th)
    rad = np.hypot(R_MM * (tx * e).real, R_MM * (ty * e).imag) * 1000.0
    assert cur["objective_um"] == pytest.approx(rad.max() - rad.min(), rel=5e-3)
    rec = doc["recommended"]
    assert rec["y"]["kv_per_s"] / rec["x"]["kv_per_s"] == pytest.approx(1.0, abs=0.02)
    assert rec["objective_um"] < 0.1 * cur["objective_um"]
    check = next(c for c in doc["checks"] if "contouring" in c["rule"])
    assert check["applies"] and check["agree"]


def test_corner_measure_matches_corner_study(machine):
    from feeddrive.studies.corner import corner_study
    from feeddrive.studies.corner_settings import CornerSettings

    study = corner_study(machine, CornerSettings(kp=20480.0, ideal=True, mode="exact-stop"))
    want = study.to_dict()["runs"]["exact_stop"]["corner_deviation_um"]
    p = build_problem(machine, (TuneTest(kind="corner", feed_mm_min=15000.0, leg_mm=20.0),),
                      ideal=True, kv_min_per_s=20.0)
    kv = derived.axis_constants(machine, "x", kp=20480.0).kv_per_s
    ev = evaluate(p, np.array([[kv, kv, 0, 0, 0, 0]]))
    assert ev["objective_um"][0] == pytest.approx(want, rel=1e-6)


def test_bad_options_are_refused(machine):
    with pytest.raises(InputError, match="kv_per_s: expected a low bound > 0"):
        SearchBounds(kv_per_s=(0, 10))
    with pytest.raises(InputError, match=r"td_s: expected 0 <= low <= high, got \(2, 1\)"):
        SearchBounds(td_s=(2, 1))
    with pytest.raises(InputError, match="objective: expected one of contour, roundness, corner"):
        TuneSettings(objective="round")
    with pytest.raises(InputError, match="test: expected one of circle, corner"):
        TuneTest(kind="square")
    with pytest.raises(InputError, match="test: expected at least one test"):
        build_problem(machine, ())


SQUARE_NC = b"""%
O0001 (10 MM SQUARE)
G21 G90 G17 G64
G00 X0 Y0
M03
G01 X10. F3000.
Y10.
X0.
Y0.
M05
M30
%
"""


def test_program_measure_matches_simulate_program(machine, tmp_path):
    # the program measure equals feeddrive.studies.program's contour error on the cut
    # samples (same plan, same reference, same drives: to round-off)
    from feeddrive.cnc.gcode import read_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.studies.program import simulate_program

    nc = tmp_path / "square.nc"
    nc.write_bytes(SQUARE_NC)
    p = build_problem(machine, (TuneTest(kind="program", program_path=str(nc)),),
                      inertia="total", kv_min_per_s=20.0)
    kv = derived.axis_constants(machine, "x").kv_per_s
    ev = evaluate(p, np.array([[kv, kv, 0, 0, 0, 0]]))
    plan = plan_program(read_gcode(nc), machine)
    ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
    sim = simulate_program(plan, ref, machine, split="none")
    cut = np.array([pm.move.cutting for pm in plan.moves])[ref.segment] & ref.moving
    assert ev["objective_um"][0] == pytest.approx(np.max(np.abs(sim.contour_error_um[cut])),
                                                  rel=1e-9)
    with pytest.raises(InputError, match="program: expected the path of a G-code file"):
        TuneTest(kind="program")
    rapid = tmp_path / "rapid.nc"
    rapid.write_bytes(b"G21 G90\nG00 X10. Y5.\nM30\n")
    with pytest.raises(InputError, match="rapid.nc: the program has no cutting"):
        build_problem(machine, (TuneTest(kind="program", program_path=str(rapid)),))
