"""Corner study (thesis sec. 4.7): closed forms, reference, measures, thesis comparison."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.path import Line
from feeddrive.contour.error import contour_error
from feeddrive.errors import ComputationError, InputError
from feeddrive.machine.params import load_machine
from feeddrive.studies.corner import corner_study, oscillation
from feeddrive.studies.corner_reference import (
    corner_reference,
    first_order_corner_mm,
    sampled_first_order_corner_mm,
)
from feeddrive.studies.corner_settings import CornerSettings

V = 250.0  # 15000 mm/min in mm/s
KV = 327.49309265  # Kp = 20480 on the ST-X48 (docs/thesis.md)
TINY_J = ["axes.x.motor.j_kgm2=1e-9", "axes.y.motor.j_kgm2=1e-9"]  # tau ~ 1e-9 s with
# inertia="motor" (the rotor's J only; the total inertia keeps the screw's and the table's)


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def ideal_both(machine):
    # the thesis's assumption (tau = 3.0 ms, rotor inertia only), explicitly: zeta 0.50 of
    # docs/thesis.md, and X and Y the same loop (under the total inertia Y's table is heavier)
    return corner_study(machine, CornerSettings(kp=20480, mode="both", ideal=True,
                                                inertia="motor"))


@pytest.fixture(scope="module")
def ideal_total(machine):
    return corner_study(machine, CornerSettings(kp=20480, mode="both", ideal=True))


# ------------------------------------------------------------------ closed forms
def test_first_order_equal_gains_is_v_over_e_kv():
    # the derivation: min(c e^-u, c (u - 1 + e^-u)) peaks at u = 1 -> c / e
    assert first_order_corner_mm(V, KV, KV) == pytest.approx(V / (math.e * KV), rel=1e-12)


@pytest.mark.parametrize("kvy", [150.0, 500.0])
def test_first_order_unequal_gains_against_brute_force(kvy):
    # the max of the min of two crossing curves is a kink: a grid of step dt misses it
    # by at most dt * (largest slope) <= dt * 2 v
    t, dt = np.linspace(0.0, 0.05, 2_000_001, retstep=True)
    cx, cy = V / KV, V / kvy
    brute = np.max(np.minimum(cx * np.exp(-KV * t), V * t - cy * (1 - np.exp(-kvy * t))))
    assert 0.0 <= first_order_corner_mm(V, KV, kvy) - brute <= 2 * V * dt


def test_exact_first_order_response_through_contour_error():
    # the geometry part: the exact continuous first-order response of both axes, sampled
    # every 0.1 us, measured with feeddrive.contour.error against the two legs; tolerance
    # 0.1 % (the issue's); the grid misses the kink of the max by at most 2 v dt
    c = V / KV
    t, dt = np.linspace(-0.01, 0.02, 300_001, retstep=True)
    after = t >= 0
    x = np.where(after, -c * np.exp(-KV * np.clip(t, 0, None)), V * t - c)
    y = np.where(after, V * t - c * (1 - np.exp(-KV * np.clip(t, 0, None))), 0.0)
    path = [Line(start_mm=(-10.0, 0.0), end_mm=(0.0, 0.0)),
            Line(start_mm=(0.0, 0.0), end_mm=(0.0, 10.0))]
    err = contour_error(np.column_stack([x, y]), path).error_mm
    assert err.max() == pytest.approx(c / math.e, rel=1e-3)
    assert 0.0 <= c / math.e - err.max() <= 2 * V * dt
    # reached on the bisector, at t = 1 / Kv
    k = int(np.argmax(err))
    assert t[k] == pytest.approx(1.0 / KV, abs=2e-7)
    assert -x[k] == pytest.approx(y[k], rel=1e-4)


def test_sampled_closed_form_tends_to_continuous():
    # p^k -> e^{-Kv t} as Ts -> 0 (g = Kv Ts): (1 - g)^(1/g) = e^-1 (1 - g/2 + ...), and
    # the kink of the max falls between samples (up to about g/2 more)
    for ts in (1e-4, 3e-5, 1e-5, 3e-6, 1e-6):
        g = KV * ts
        rel = sampled_first_order_corner_mm(V, KV, KV, ts) / first_order_corner_mm(V, KV, KV)
        assert -1.2 * g <= rel - 1 <= -0.5 * g
    assert math.isnan(sampled_first_order_corner_mm(V, KV, KV, 0.01))  # Kv Ts > 1


def test_simulator_matches_sampled_closed_form():
    # ideal loop, tau ~ 1e-9 s << Ts: a pure-integrator plant; feed steps, corner on a
    # sample (10 mm / (250 mm/s * 1 ms) = 40). Exact but for tau: 1e-5 relative.
    m = load_machine("mazak-stx48", overrides=TINY_J)
    s = corner_study(m, CornerSettings(kp=20480, mode="continuous", accel_mm_s2=math.inf,
                                       leg_mm=10.0, ideal=True, dwell_s=0.0, inertia="motor"))
    d = s.to_dict()
    dev = d["runs"]["continuous"]["corner_deviation_um"]
    assert dev == pytest.approx(d["closed_form"]["sampled_first_order_corner_um"], rel=1e-5)
    assert d["runs"]["continuous"]["oscillation_count"] == 0  # first order: no reversal


def test_simulator_first_order_v_over_e_kv():
    # the closed form on the simulator: Ts = 2 us (g = Kv Ts = 6.5e-4, the sampled
    # loop lies 0.5 g .. 1.2 g, at most 0.08 %, below v/(e Kv)), corner on sample 16000;
    # within 0.1 %
    m = load_machine("mazak-stx48", overrides=[*TINY_J, "cnc.ts_s=2e-6"])
    s = corner_study(m, CornerSettings(kp=20480, mode="continuous", accel_mm_s2=math.inf,
                                       leg_mm=8.0, ideal=True, dwell_s=0.0, inertia="motor"))
    d = s.to_dict()
    dev = d["runs"]["continuous"]["corner_deviation_um"]
    assert dev == pytest.approx(V / (math.e * d["kv_per_s"]["x"]) * 1000.0, rel=1e-3)
    assert d["closed_form"]["first_order_corner_um"] == pytest.approx(
        V / (math.e * d["kv_per_s"]["x"]) * 1000.0, rel=1e-12)


# ------------------------------------------------------------------ reference
def test_exact_stop_reference(machine):
    ts = 1e-3
    ref = corner_reference("exact-stop", leg_mm=20.0, feed_mm_min=15000.0,
                           accel_x_mm_s2=250.0, accel_y_mm_s2=250.0, ts_s=ts)
    pos, vel, k1 = ref["position_mm"], ref["velocity_mm_s"], ref["corner_index"]
    # triangular profile: 20 mm at 250 mm/s2 takes 2 sqrt(20/250) s
    t1 = 2 * math.sqrt(20.0 / 250.0)
    assert k1 == math.ceil(t1 / ts - 1e-9)
    assert pos[0, k1] == 20.0 and np.all(pos[1, :k1 + 1] == 0.0)   # Y waits for X
    assert np.all(pos[0, k1:] == 20.0) and pos[1, -1] == 20.0
    assert np.all(ref["segment"][:k1] == 0) and np.all(ref["segment"][k1:] == 1)
    assert np.max(vel[0]) == pytest.approx(math.sqrt(20.0 * 250.0), rel=1e-3)
    assert np.all(vel[0] * vel[1] == 0)  # never both axes at once


def test_continuous_reference_corner_speed():
    ref = corner_reference("continuous", leg_mm=20.0, feed_mm_min=15000.0,
                           accel_x_mm_s2=250.0, accel_y_mm_s2=400.0, ts_s=1e-3)
    # one triangular profile over 40 mm at the smaller acceleration: peak at the corner
    assert ref["corner_speed_mm_s"] == pytest.approx(math.sqrt(40.0 * 250.0), rel=1e-9)
    pos = ref["position_mm"]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pos, axis=1)))])
    assert s[-1] == pytest.approx(40.0, abs=1e-9) and np.all(np.diff(s) >= 0)
    # long legs: the feed is reached and kept through the corner
    ref = corner_reference("continuous", leg_mm=300.0, feed_mm_min=15000.0,
                           accel_x_mm_s2=250.0, accel_y_mm_s2=250.0, ts_s=1e-3)
    assert ref["corner_speed_mm_s"] == pytest.approx(250.0, rel=1e-12)
    with pytest.raises(InputError, match="mode: expected one of exact-stop, continuous"):
        corner_reference("both", leg_mm=1.0, feed_mm_min=1.0, accel_x_mm_s2=1.0,
                         accel_y_mm_s2=1.0, ts_s=1e-3)


# ------------------------------------------------------------------ oscillation
def test_oscillation_known_sequence():
    e = np.array([0.0, 1.0, 0.5, -0.8, -0.05, 0.3, 0.01, -0.02, 0.0])
    osc = oscillation(e, threshold_um=0.1)
    assert osc == {"count": 2, "peaks_um": [1.0, -0.8, 0.3], "amplitude_um": 0.8}
    assert oscillation(np.zeros(5), threshold_um=0.1)["count"] == 0


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-10, 10, allow_nan=False), min_size=1, max_size=40),
       st.sampled_from([0.25, 0.5, 2.0, 1024.0]))  # powers of 2: scaling is exact
def test_oscillation_invariants(values, scale):
    e = np.array(values)
    a = oscillation(e, threshold_um=0.5)
    b = oscillation(scale * e, threshold_um=0.5 * scale)
    c = oscillation(-e, threshold_um=0.5)
    assert a["count"] == b["count"] == c["count"]
    # the peaks list keeps the first 8
    assert len(a["peaks_um"]) == (min(a["count"] + 1, 8) if a["peaks_um"] else 0)
    assert np.allclose(b["peaks_um"], scale * np.array(a["peaks_um"]))
    assert np.allclose(c["peaks_um"], -np.array(a["peaks_um"]))
    assert all(np.sign(p) != np.sign(q) for p, q in zip(a["peaks_um"], a["peaks_um"][1:],
                                                         strict=False))


# ------------------------------------------------------------------ the study
@pytest.mark.parametrize("inertia", ["total", "motor"])
def test_linear_loop_against_scipy(ideal_both, ideal_total, inertia):
    # the ideal run of the real loop (Kv = 327.5 1/s; tau per axis: 6.13 / 6.71 ms with the
    # total inertia, 3.0 ms with the rotor's) against an independent discrete closed loop:
    # ZOH plant Kg K1 / (s (1 + tau s)), u_k = kp (r_k - x_k)
    from scipy.signal import cont2discrete, dlsim

    m = load_machine("mazak-stx48")
    from feeddrive.drive.simulate import drives_from_machine

    d = drives_from_machine(m, axes=("x", "y"), kp=20480, duty="cutting", inertia=inertia)
    study = ideal_total if inertia == "total" else ideal_both
    for mode in ("exact-stop", "continuous"):
        run = study.run(mode)
        for i in range(2):
            kp, k1, kg, tau = (float(getattr(d, n)[0, i]) for n in (
                "kp_v_per_m", "k1_rad_per_v_s", "kg_m_per_rad", "tau_s"))
            num, den, _ = cont2discrete(([kg * k1], [tau, 1.0, 0.0]), 1e-3, method="zoh")
            num = np.ravel(num)
            num = num[np.argmax(num != 0):] if np.any(num) else num
            cl_num = kp * np.ravel(num)
            cl_den = np.polyadd(np.ravel(den), cl_num)
            _, x = dlsim((cl_num, cl_den, 1e-3), run.reference_mm[:, i])
            assert np.max(np.abs(x[:, 0] - run.position_mm[:, i])) < 1e-9  # mm


def test_ideal_exact_stop_physics(ideal_both):
    d = ideal_both.to_dict()
    r = d["runs"]["exact_stop"]
    # Kp = 20480: zeta = 0.50 (docs/thesis.md), an underdamped stop at the corner
    assert d["closed_form"]["damping_ratio"]["x"] == pytest.approx(0.504, abs=1e-3)
    assert r["oscillation_count"] >= 2
    assert r["oscillation_peaks_um"][0] < 0 < r["oscillation_peaks_um"][1]  # out, then in
    # X travels past the corner: the overshoot is the deviation, beyond the second leg
    assert r["overshoot_um"] == pytest.approx(r["corner_deviation_um"], rel=1e-12)
    assert r["axis_deviation_um"]["x"]["sense"] == "undercut"  # outer: away from material
    # the stop of X and the stop of Y are the same motion on identical axes
    assert r["end_overshoot_um"] == pytest.approx(r["overshoot_um"], rel=1e-9)
    c = d["runs"]["continuous"]
    assert c["corner_speed_mm_s"] == pytest.approx(100.0, rel=1e-9)
    # the real loop overshoots a little more than the first-order closed form
    assert 1.0 < c["corner_deviation_um"] / d["closed_form"]["first_order_corner_um"] < 1.2


def test_kd_kff_as_the_units_read_them(ideal_both):
    # Kd = 10 is Td = 4.9 us and Kff = 0.08 is ~3e-5 % of ideal feed-forward: the
    # thesis's settings change the corner by well under 1 %
    sw = {r["label"]: r for r in ideal_both.to_dict()["sweep"]["exact_stop"]}
    base = sw["kd0_kff0"]["corner_deviation_um"]
    for lab in ("kd10_kff0", "kd10_kff0.1", "kd10_kff0.08"):
        assert sw[lab]["corner_deviation_um"] == pytest.approx(base, rel=0.01)
    assert sw["kd10_kff0"]["oscillation_count"] == sw["kd0_kff0"]["oscillation_count"]
    # independent arithmetic: Kff Kc Umax / (100 vmax) against 1 / (K1 Kg), docs/thesis.md's
    # K1 = 32.923 rad/(V s), Kg = 0.01 / 2 pi m/rad, Kc = 10 / 2^15 V/bit, vmax = 0.4 m/s
    pct = 100 * 0.08 * (10 / 2**15) * 10 / (100 * 0.4) * 32.923 * 0.01 / (2 * math.pi)
    ctl = ideal_both.to_dict()["controller"]
    assert 0.08 * ctl["ff_percent_per_kff"]["x"] == pytest.approx(pct, rel=1e-4)
    assert pct == pytest.approx(3.2e-5, rel=0.02)
    thesis = {e["quantity"]: e for e in ideal_both.to_dict()["thesis"]}
    assert thesis["oscillation (reversals), Kd = 10"]["agree"] is False
    assert thesis["X deviation sense (outer corner)"]["agree"] is True


def test_inner_corner_flips_material_sense(machine, ideal_total):
    inner = corner_study(machine, CornerSettings(kp=20480, ideal=True, corner="inner"))
    a = ideal_total.to_dict()["runs"]["exact_stop"]
    b = inner.to_dict()["runs"]["exact_stop"]
    assert b["corner_deviation_um"] == a["corner_deviation_um"]  # same path
    assert b["axis_deviation_um"]["x"]["extreme"] == -a["axis_deviation_um"]["x"]["extreme"]
    assert b["axis_deviation_um"]["x"]["sense"] == "overcut"


def test_nonlinear_run_and_predicted(machine):
    s = corner_study(machine, CornerSettings(kp=20480))
    d = s.to_dict()
    r = d["runs"]["exact_stop"]
    assert d["imax_a"] == 132.0 and r["peak_current_a"]["x"] < 132.0
    assert r["following_error_um"]["x_max"] > 100.0  # lag v/Kv at ~70 mm/s: ~216 um
    p = s.predicted()
    assert len(p) == d["n_samples"] and set(p.segment.tolist()) == {0, 1}
    with pytest.raises(InputError, match="run: no run 'continuous'/'requested'"):
        s.run("continuous")


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"mode": "g64"}, "mode: expected one of exact-stop, continuous, both, got 'g64'"),
    ({"corner": "left"}, "corner: expected one of outer, inner, got 'left'"),
    ({"leg_mm": -1.0}, "leg_mm: must be a finite number > 0, got -1.0"),
    ({"accel_mm_s2": 0.0}, "accel_mm_s2: must be > 0 (or inf for feed steps), got 0.0"),
    ({"kd": -1.0}, "kd: must be a finite number >= 0, got -1.0"),
])
def test_settings_errors(kwargs, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        CornerSettings(**kwargs)


# ------------------------------------------------------------------ plots
def test_plots(ideal_both):
    from feeddrive.plot import corner as pc

    ax = pc.plot_corner_detail(ideal_both, mode="exact-stop")
    lines = ax.get_lines()
    assert lines[0].get_xdata().tolist() == [ax.get_xlim()[0], 0.0, 0.0]
    run = ideal_both.run("exact-stop")
    assert np.allclose(lines[1].get_xdata(), (run.position_mm[:, 0] - 20.0) * 1000.0)
    assert ax.get_aspect() == 1.0 and "µm" in ax.get_xlabel()
    ax = pc.plot_corner_currents(ideal_both, mode="continuous")
    assert sorted(ln.get_ydata()[0] for ln in ax.get_lines()[2:]) == [-132.0, 132.0]
    ax = pc.plot_corner_y_deviation(ideal_both)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "Kd 10, Kff 0", "Kd 10, Kff 0.1", "Kd 10, Kff 0.08"]
    ax = pc.plot_corner_deviation_sets(ideal_both)
    assert len(ax.get_lines()) == 6  # five sets and the zero line
    ax = pc.plot_corner_following_error(ideal_both)
    assert np.allclose(ax.get_lines()[0].get_ydata(), run.following_error_um[:, 0])
    ax = pc.plot_corner_velocity(ideal_both)
    assert len(ax.get_lines()) == 4


def test_exact_stop_with_an_in_position_check(machine):
    base = dict(kp=2730.7, feed_mm_min=3000.0, ideal=True, mode="both")
    plain = corner_study(machine, CornerSettings(**base))
    checked = corner_study(machine, CornerSettings(**base, in_position_um=5.0))
    run = checked.run("exact-stop")
    wait = run.summary["in_position_wait_s"]
    assert wait > 0 and plain.run("exact-stop").summary["in_position_wait_s"] is None
    # the second block starts at the first sample with both axes within the band
    kc = int(round(run.summary["corner_time_s"] / machine.cnc.ts_s))
    worst = np.max(np.abs(run.following_error_um), axis=1)
    assert worst[kc] <= 5.0 < worst[kc - 1]
    assert run.summary["corner_time_s"] == pytest.approx(
        plain.run("exact-stop").summary["corner_time_s"] + wait, abs=1e-12)
    # the corner is turned with X in position: within the band (without: 13.9 µm with the
    # total inertia, 23.8 µm with the rotor's only)
    assert run.summary["corner_deviation_um"] <= 5.0
    assert plain.run("exact-stop").summary["corner_deviation_um"] > 2 * 5.0
    # every controller set of the sweep gets its own wait; continuous mode has none
    assert all(s["in_position_wait_s"] > 0 for s in checked.to_dict()["sweep"]["exact_stop"])
    assert checked.run("continuous").summary["in_position_wait_s"] is None
    assert checked.run("continuous").summary["corner_deviation_um"] == pytest.approx(
        plain.run("continuous").summary["corner_deviation_um"], rel=1e-12)


def test_in_position_band_inside_the_friction_dead_band(machine):
    with pytest.raises(ComputationError, match="^in_position_um: the band 5 µm is not "
                       r"reached within 2 s at the corner: X stops \d+\.\d µm"):
        corner_study(machine, CornerSettings(kp=2730.7, feed_mm_min=3000.0,
                                             in_position_um=5.0))
