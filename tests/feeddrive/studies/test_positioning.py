"""The fast-positioning study (thesis 4.5) on the bundled preset."""

import math

import numpy as np
import pytest

from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.studies.positioning import PLOTS, plot_positioning, run_positioning


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def ideal_move(machine):
    return run_positioning(machine, kp=20480, ideal=True)


def test_reference_is_the_thesis_move(ideal_move):
    p = ideal_move.profile
    # 200 mm at 24 m/min (400 mm/s) and 1.5 m/s2: t = D/v + v/a
    assert p.motion_time_s == pytest.approx(0.5 + 400 / 1500, rel=1e-12)
    assert p.position_mm[-1] == pytest.approx(200.0, abs=1e-9)
    assert ideal_move.derived["kv_per_s"] == pytest.approx(327.5, abs=0.05)  # docs/thesis.md


def test_drive_torque_is_the_dynamic_moment_when_ideal(ideal_move, machine):
    # no friction: the mean motor torque while accelerating is Jt eps = Md of 4.20
    # (5.0034 N m) plus B w (B w < 0.75e-4 * 200 rad/s = 0.015 N m)
    assert ideal_move.drive_torque_nm == pytest.approx(5.0034, abs=0.02)


def test_ideal_final_error_vanishes_and_kd_companion(ideal_move):
    m0 = ideal_move.metrics(0)
    assert abs(m0["final_positioning_error_um"]) < 1e-3
    assert ideal_move.kd_values == (0.0, 10.0)
    # Kd = 10 is a derivative time of 0.01 * 10 / 20480 s = 4.9 us: no visible effect
    m1 = ideal_move.metrics(1)
    assert m1["overshoot_um"] == pytest.approx(m0["overshoot_um"], rel=0.05)
    comps = {c.quantity: c for c in ideal_move.comparisons}
    assert comps["peak motor current"].agree
    assert not comps["final positioning error"].agree


def test_speed_step_p_only_oscillates_like_the_second_order_loop(machine):
    st = run_positioning(machine, kp=20480, speed_step_rad_s=1.0, ideal=True)
    assert st.inputs["speed_step_mm_s"] == pytest.approx(10 / (2 * math.pi), rel=1e-12)
    # a ramp input's speed follows the closed loop's step response: overshoot
    # exp(-pi z / sqrt(1 - z^2)) of the continuous loop (zeta from Kv and tau); the
    # sampled loop with Ts = 1 ms (wn Ts = 0.23) overshoots more -> only a lower bound
    z = st.derived["damping_ratio"]
    continuous = 100 * math.exp(-math.pi * z / math.sqrt(1 - z * z))
    ov = st.speed_metrics[0]["speed_overshoot_percent"]
    assert continuous <= ov <= 1.5 * continuous
    comps = {c.quantity: c for c in st.comparisons}
    assert comps["speed step, P only"].agree


def test_critical_kd_removes_the_oscillation(machine):
    st0 = run_positioning(machine, kp=20480, speed_step_rad_s=1.0, ideal=True)
    kd = st0.derived["kd_for_critical_damping"]
    st = run_positioning(machine, kp=20480, kd=kd, speed_step_rad_s=1.0, ideal=True)
    assert st.speed_metrics[0]["speed_overshoot_percent"] < 5.0
    assert {c.quantity: c for c in st.comparisons}[f"speed step, Kd = {kd:g}"].agree


def test_nonlinear_move_stops_in_the_friction_dead_band(machine):
    st = run_positioning(machine, kp=20480)
    d = st.derived
    # breakaway error: friction R / (Ka Kt kp) plus half an encoder count
    e_band = d["friction_nm"] * 0.18 / (8.557 * 0.6 * 20480 * 10 / 2**15 * 1000) * 1e6
    assert abs(st.metrics(0)["final_positioning_error_um"]) <= e_band + d["blu_um"] / 2
    assert not st.sim.metrics.current_limit_reached.any()


@pytest.mark.parametrize("name", PLOTS)
def test_plots_carry_the_signals(ideal_move, name):
    ax = plot_positioning(ideal_move, name)
    lines = ax.get_lines()
    has_ref = name in ("position", "velocity", "acceleration")
    assert len(lines) == 2 + has_ref
    np.testing.assert_array_equal(lines[-2].get_ydata(), ideal_move.sim.signal(name))
    assert "[" in ax.get_ylabel()


def test_bad_inputs(machine):
    with pytest.raises(InputError, match="^distance_mm: expected a non-zero distance"):
        run_positioning(machine, distance_mm=0.0)
    with pytest.raises(InputError, match="^speed_step_rad_s: expected a non-zero speed"):
        run_positioning(machine, speed_step_rad_s=0.0)
    with pytest.raises(InputError, match="no axis 'q'"):
        run_positioning(machine, axis="q")
    with pytest.raises(InputError, match="^plot: expected one of"):
        plot_positioning(run_positioning(machine, distance_mm=1.0, ideal=True), "torque")


@pytest.mark.parametrize(("step_rad_s", "below"), [(1.0, True), (2.5, True), (3.0, False)])
def test_speed_step_below_the_encoder_velocity_resolution_is_flagged(machine, step_rad_s,
                                                                      below):
    # reference, closed form from the preset's data (docs/thesis.md): Kg = 10 mm / 2 pi per
    # rad, Ts = 1 ms, 1 count = 10 mm / 2500 = 4 µm; the step moves W Kg Ts per period
    # (1 rad/s: 1.5915 µm), and one count per period is 4 µm / 1 ms = 2.5133 rad/s
    st = run_positioning(machine, kp=20480, speed_step_rad_s=step_rad_s, substeps=1)
    kg_mm = 10.0 / (2 * math.pi)
    per_period_um = step_rad_s * kg_mm * 1e-3 * 1e3
    assert st.derived["step_um_per_period"] == pytest.approx(per_period_um, rel=1e-12)
    assert st.derived["velocity_resolution_rad_s"] == pytest.approx(
        4e-3 / 1e-3 / kg_mm, rel=1e-12)
    assert st.derived["below_velocity_resolution"] is below
    assert bool(st.warnings) is below
    if below:
        assert f"{per_period_um:.3g} µm per CNC period" in st.warnings[0]
        assert "less than one encoder count (4 µm)" in st.warnings[0]
    assert st.to_dict()["warnings"] == list(st.warnings)


def test_moves_and_ideal_steps_carry_no_resolution_warning(machine, ideal_move):
    assert ideal_move.warnings == () and "step_um_per_period" not in ideal_move.derived
    st = run_positioning(machine, kp=20480, speed_step_rad_s=1.0, ideal=True)
    assert st.derived["below_velocity_resolution"] and st.warnings == ()  # no encoder
