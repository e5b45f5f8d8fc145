"""The simulator against python-control (linear case) and closed forms.

The plant and the controller are rebuilt here from the raw equations (thesis 3.1-3.16,
3.23 in SI form), independently of feeddrive.drive.plant.
"""

import math

import control
import numpy as np
import pytest

from feeddrive.cnc.trajectory import trapezoidal
from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simulate import Nonlinearities, simulate
from feeddrive.errors import ComputationError, InputError

TS = 1e-3
# thesis chapter 4 (alpha6/3000 on the X axis), Jt of eq. 4.15
C = dict(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18, kt_nm_per_a=0.6, ke_v_s_per_rad=0.2,
         j_kgm2=53.0884e-4, b_nm_s_per_rad=0.75e-4, kg_m_per_rad=0.01 / (2 * math.pi),
         imax_a=132.0, blu_m=4e-6, dac_bits=16, umax_v=10.0)
KP_20480 = 20480 * 10 / 2**15 * 1000  # V/m (Kp bit/mm * Kc * 1000)


def drives(**kw):
    return DriveArrays.from_constants(**{**C, "kp_v_per_m": KP_20480, **kw})


def control_closed_loop(c, *, kp, kd=0.0, kff=0.0, l_h=0.0, delay=0):
    """python-control: ZOH-discretised plant, discrete P+D controller, FF on v_ref."""
    kw = c["ka"] * c["kth_v_s_per_rad"] + c["ke_v_s_per_rad"]
    j, b, kt, r, ka, kg = (c["j_kgm2"], c["b_nm_s_per_rad"], c["kt_nm_per_a"], c["r_ohm"],
                           c["ka"], c["kg_m_per_rad"])
    if l_h == 0:
        a = [[0, kg], [0, -(b + kt * kw / r) / j]]
        bm = [[0], [kt * ka / (r * j)]]
        cm = [[1, 0]]
    else:
        a = [[0, kg, 0], [0, -b / j, kt / j], [0, -kw / l_h, -r / l_h]]
        bm = [[0], [0], [ka / l_h]]
        cm = [[1, 0, 0]]
    plant = control.c2d(control.ss(a, bm, cm, 0), TS, method="zoh")
    z = control.tf([1, 0], [1], TS)
    ctrl = kp + kd * (1 - z**-1) / TS
    if delay:
        plant = plant * z**-delay
    loop_r = control.feedback(plant * ctrl, 1)
    loop_v = control.feedback(plant, ctrl) * kff
    return loop_r, loop_v


@pytest.mark.parametrize("l_h, kd, kff, delay", [
    (0.0, 0.0, 0.0, 0),
    (0.0, 1.5, 0.3, 0),        # derivative time 0.24 ms, 30 % of the ideal feed-forward
    (50e-6, 0.8, 0.0, 0),      # armature inductance: tau_e = 0.28 ms, stiff
    (0.0, 0.0, 0.0, 1),        # one period of computation delay
])
def test_ideal_run_equals_python_control(l_h, kd, kff, delay):
    p = trapezoidal(200.0, feed_mm_min=24000, accel_mm_s2=1500, ts_s=TS, dwell_s=0.2)
    kp = 833.3
    res = simulate(drives(l_h=l_h, kp_v_per_m=kp, kd_v_s_per_m=kd, kff_v_s_per_m=kff),
                   p.position_mm, velocity_mm_s=p.velocity_mm_s, ts_s=TS, ideal=True,
                   delay_samples=delay)
    loop_r, loop_v = control_closed_loop(C, kp=kp, kd=kd, kff=kff, l_h=l_h, delay=delay)
    t = p.t_s
    y = (control.forced_response(loop_r, t, p.position_mm / 1000).outputs
         + control.forced_response(loop_v, t, p.velocity_mm_s / 1000).outputs) * 1000
    # tolerance: 1e-6 of the response amplitude (200 mm), as the issue asks; both are exact
    # discretisations, so only rounding differs
    assert np.max(np.abs(res.position_mm[0, 0] - y)) < 1e-6 * 200.0


def test_ramp_following_error_is_v_over_kv():
    # type-1 loop: a constant command u = kp e holds speed v = K1 Kg u, so e = v / Kv
    v = 100.0  # mm/s
    t = np.arange(3000) * TS
    d = drives(kp_v_per_m=833.3)
    res = simulate(d, v * t, ts_s=TS, ideal=True)
    k1 = C["ka"] * C["kt_nm_per_a"] / (C["r_ohm"] * C["b_nm_s_per_rad"] + C["kt_nm_per_a"] * (
        C["ke_v_s_per_rad"] + C["ka"] * C["kth_v_s_per_rad"]))
    kv = 833.3 * k1 * C["kg_m_per_rad"]
    assert res.following_error_um[0, 0, -1] == pytest.approx(v * 1000 / kv, rel=1e-9)
    # with 100 % velocity feed-forward 1/(K1 Kg) the steady error vanishes
    res_ff = simulate(d.replace(kff_v_s_per_m=1 / (k1 * C["kg_m_per_rad"])), v * t, ts_s=TS,
                      velocity_mm_s=np.full(t.shape, v), ideal=True)
    assert abs(res_ff.following_error_um[0, 0, -1]) < 1e-9 * v * 1000 / kv


def test_step_overshoot_of_the_second_order_loop():
    # Kv / (s (1 + tau s)): zeta = 1 / (2 sqrt(Kv tau)), overshoot exp(-pi zeta / sqrt(1-z^2)).
    ts = 1e-5
    d = drives()
    kv, tau = float(d.kv_per_s[0, 0]), float(d.tau_s[0, 0])
    zeta = 1 / (2 * math.sqrt(kv * tau))
    expected = math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))
    ref = np.ones(8000)
    ref[0] = 0.0
    res = simulate(d, ref, ts_s=ts, ideal=True)
    # the sampled loop differs from the continuous one by the ZOH's Ts/2 delay:
    # a phase lag of wn Ts / 2 = 0.1 % of a radian -> tolerance 1 % relative
    assert res.metrics.overshoot_um[0, 0] / 1000.0 == pytest.approx(expected, rel=0.01)
    assert zeta == pytest.approx(0.353, abs=1e-3)  # Jt = 2 Jm: less damped than the thesis's 0.5


def test_batch_equals_single_runs():
    p = trapezoidal(20.0, feed_mm_min=12000, accel_mm_s2=1500, ts_s=TS, dwell_s=0.05)
    singles = [drives(kp_v_per_m=kp, coulomb_nm=0.07, preload_nm=0.5) for kp in (500, 2000, 6000)]
    batch = DriveArrays.stack(singles, labels=["a", "b", "c"])
    res = simulate(batch, p.position_mm, ts_s=TS)
    assert res.to_dict()["runs"][1]["label"] == "b"
    for b, d in enumerate(singles):
        one = simulate(d, p.position_mm, ts_s=TS)
        np.testing.assert_allclose(res.position_mm[b], one.position_mm[0], rtol=0, atol=1e-12)
        np.testing.assert_allclose(res.current_a[b], one.current_a[0], rtol=0, atol=1e-9)


def test_two_axes_at_once_are_independent():
    t = np.arange(400) * TS
    ref = np.stack([50 * t, -30 * t])
    d2 = DriveArrays.from_constants(axes=("x", "y"), **{**C, "kp_v_per_m": KP_20480,
                                                         "coulomb_nm": [[0.07, 0.2]]})
    res = simulate(d2, ref, ts_s=TS)
    y_only = simulate(drives(coulomb_nm=0.2), ref[1], ts_s=TS)
    np.testing.assert_allclose(res.signal("position", axis="y"), y_only.position_mm[0, 0],
                               atol=1e-12)


def test_current_clamp_gives_constant_torque_acceleration():
    # a 5 mm position step asks for thousands of amps; the amplifier holds 132 A, so the
    # acceleration is (Kt Imax - B w) Kg / J until the speed catches up
    ref = np.full(200, 5.0)
    ref[0] = 0.0
    nl = Nonlinearities(encoder_quantisation=False, dac_quantisation=False,
                        dac_saturation=False, current_limit=True, friction=False)
    res = simulate(drives(), ref, ts_s=TS, nonlinear=nl, substeps=8)
    assert res.metrics.current_limit_reached[0, 0]
    assert res.metrics.peak_current_a[0, 0] == pytest.approx(132.0, rel=1e-12)
    k = 3
    w = res.velocity_mm_s[0, 0, k] / 1000 / C["kg_m_per_rad"]
    a = (C["kt_nm_per_a"] * 132.0 - C["b_nm_s_per_rad"] * w) * C["kg_m_per_rad"] / C["j_kgm2"]
    assert res.current_a[0, 0, k] == pytest.approx(132.0, rel=1e-12)
    assert res.acceleration_m_s2[0, 0, k] == pytest.approx(a, rel=1e-9)
    # the step acts from sample 1 on: two clamped periods at (almost) constant torque by
    # sample 3 (B w changes the torque by < 1e-5)
    assert res.velocity_mm_s[0, 0, 3] == pytest.approx(a * 2 * TS * 1000, rel=1e-4)


def test_friction_dead_band_at_standstill():
    tf = 0.0694 + 0.5  # Coulomb + preload of the X axis [N m]
    kp = 833.3
    e_break = tf * C["r_ohm"] / (C["ka"] * C["kt_nm_per_a"] * kp)  # m, ~20 um
    nl = Nonlinearities(encoder_quantisation=False, dac_quantisation=False,
                        dac_saturation=False, current_limit=False, friction=True)
    d = drives(kp_v_per_m=kp, coulomb_nm=0.0694, preload_nm=0.5)
    for factor, moves in ((0.9, False), (3.0, True)):
        ref = np.full(600, factor * e_break * 1000)
        ref[0] = 0.0
        res = simulate(d, ref, ts_s=TS, nonlinear=nl)
        x = res.position_mm[0, 0]
        if moves:
            assert x[-1] > 0
            # it stops once the drive torque falls below the friction: |e| <= e_break
            assert abs(res.following_error_um[0, 0, -1]) <= e_break * 1e6 * (1 + 1e-9)
            assert res.velocity_mm_s[0, 0, -1] == 0.0
        else:
            assert np.all(x == 0.0)


def test_encoder_and_dac_quantisation():
    nl = Nonlinearities(encoder_quantisation=True, dac_quantisation=True, dac_saturation=True,
                        current_limit=False, friction=False)
    ref = np.full(800, 2.0)  # 2 mm = 500 BLU exactly; kp e = 12.5 V saturates
    ref[0] = 0.0
    res = simulate(drives(), ref, ts_s=TS, nonlinear=nl)
    kc = 10 / 2**15
    u = res.command_v[0, 0]
    np.testing.assert_allclose(u / kc, np.round(u / kc), atol=1e-9)
    assert u.max() == pytest.approx((2**15 - 1) * kc)  # saturated at the top code
    # at rest the measured position equals the target: |x - r| <= BLU / 2
    assert abs(res.following_error_um[0, 0, -1]) <= 2.0 + 1e-9


def test_inductance_small_converges_to_l_zero():
    # the current lags the voltage by L/R: the position differs from the L = 0 run by
    # less than v_max L / R, and the difference is first order in L
    p = trapezoidal(10.0, feed_mm_min=6000, accel_mm_s2=1500, ts_s=TS, dwell_s=0.05)
    a = simulate(drives(), p.position_mm, ts_s=TS, ideal=True)
    diffs = []
    for l_h in (1e-6, 1e-5):
        b = simulate(drives(l_h=l_h), p.position_mm, ts_s=TS, ideal=True)
        diffs.append(np.max(np.abs(a.position_mm - b.position_mm)))
        assert diffs[-1] < 100.0 * l_h / C["r_ohm"]  # mm: 100 mm/s * L/R
    assert diffs[1] / diffs[0] == pytest.approx(10.0, rel=0.05)


def test_unstable_loop_raises_and_can_be_marked():
    d = drives(kp_v_per_m=-200.0)  # positive feedback
    t = np.arange(3000) * TS
    with pytest.raises(ComputationError, match=r"^simulation diverged: parameter set 0, axis x"):
        simulate(d, 10 * t, ts_s=TS, ideal=True)
    batch = DriveArrays.stack([drives(kp_v_per_m=833.3), d])
    res = simulate(batch, 10 * t, ts_s=TS, ideal=True, on_diverge="mark")
    assert res.diverged.tolist() == [[False], [True]]
    for name in ("position_mm", "current_a", "velocity_mm_s", "acceleration_m_s2"):
        assert np.all(np.isfinite(getattr(res, name)))
    runs = res.to_dict()["runs"]
    assert runs[1]["diverged"] and runs[1]["axes"]["x"]["max_following_error_um"] is None
    assert runs[0]["axes"]["x"]["max_following_error_um"] > 0


def test_settling_time_and_final_error_metrics():
    p = trapezoidal(20.0, feed_mm_min=12000, accel_mm_s2=1500, ts_s=TS, dwell_s=0.3)
    res = simulate(drives(kp_v_per_m=833.3), p.position_mm, ts_s=TS, ideal=True,
                   settle_band_um=1.0)
    m = res.metrics
    k_end = int(round(p.motion_time_s / TS)) + 1
    err = np.abs(res.following_error_um[0, 0])
    k_settle = k_end + int(round(m.settling_time_s[0, 0] / TS))
    assert np.all(err[k_settle:] <= 1.0) and err[k_settle - 1] > 1.0
    assert m.final_positioning_error_um[0, 0] == pytest.approx(
        res.following_error_um[0, 0, -1])
    assert m.max_following_error_um[0, 0] == pytest.approx(err.max())


@pytest.mark.parametrize("kwargs, message", [
    ({"ts_s": 0.0}, "^ts_s: expected a positive period"),
    ({"ts_s": TS, "on_diverge": "ignore"}, "^on_diverge: expected one of raise, mark"),
    ({"ts_s": TS, "substeps": 0}, "^substeps: expected an integer >= 1"),
    ({"ts_s": TS, "velocity_mm_s": np.zeros(3)}, "^velocity_mm_s: expected the shape"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(InputError, match=message):
        simulate(drives(), np.zeros(5), **kwargs)


def test_bad_drive_constants():
    with pytest.raises(InputError, match="^r_ohm: expected a positive value"):
        drives(r_ohm=0.0)
    with pytest.raises(InputError, match="^unknown drive constant 'kq'; valid:"):
        drives(kq=1.0)
    with pytest.raises(InputError, match="^reference_mm: a 1-D reference needs one axis"):
        simulate(DriveArrays.from_constants(axes=("x", "y"), **{**C, "kp_v_per_m": 1.0}),
                 np.zeros(5), ts_s=TS)


@pytest.mark.parametrize("case", ["all-on", "kd-kff-delay", "clamp", "ideal", "stiction"])
def test_scalar_and_vector_engines_agree(case):
    # the two engines run the same operations in the same order: equal to rounding
    p = trapezoidal(30.0, feed_mm_min=24000, accel_mm_s2=1500, ts_s=TS, dwell_s=0.1)
    t = np.arange(p.n_samples) * TS
    ref = np.stack([p.position_mm, 3 * np.sin(2 * np.pi * 2 * t)])
    vel = np.stack([p.velocity_mm_s, 6 * np.pi * 2 * np.cos(2 * np.pi * 2 * t)])
    base = {**C, "kp_v_per_m": KP_20480 / 4, "coulomb_nm": 0.07, "preload_nm": 0.5}
    kw = {}
    if case == "kd-kff-delay":
        base.update(kd_v_s_per_m=2.0, kff_v_s_per_m=10.0)
        kw["delay_samples"] = 1
    elif case == "clamp":
        base.update(kp_v_per_m=KP_20480, imax_a=8.0)
    elif case == "ideal":
        kw["ideal"] = True
    elif case == "stiction":
        base.update(preload_nm=3.0)
    d = DriveArrays.from_constants(axes=("x", "y"), **base)
    a = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, engine="vector", **kw)
    b = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, engine="scalar", **kw)
    for name in ("position_mm", "velocity_mm_s", "current_a", "command_v", "acceleration_m_s2"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-9, atol=1e-9,
                                   err_msg=name)
    assert a.to_dict() == b.to_dict()
    if case == "clamp":
        assert a.metrics.current_limit_reached.all()


def test_scalar_engine_reports_divergence_like_the_vector_one():
    d = drives(kp_v_per_m=-200.0)
    t = np.arange(3000) * TS
    messages = []
    for engine in ("vector", "scalar"):
        with pytest.raises(ComputationError) as info:
            simulate(d, 10 * t, ts_s=TS, ideal=True, engine=engine)
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    with pytest.raises(InputError, match="^engine: 'scalar' needs l_h = 0"):
        simulate(drives(l_h=1e-4), 10 * t, ts_s=TS, engine="scalar")
