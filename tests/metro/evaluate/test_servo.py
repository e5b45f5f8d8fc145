"""metro.evaluate.servo: lag difference, lagging axis, Kv and the Kp ratio from a measured circle.

Independent references: circles made by time-domain simulation of two position loops
(``scipy.signal.lsim`` of ``Kv / (s + Kv)``, or ``Kv / (tau s^2 + s + Kv)``) with known
Kvx, Kvy; the closed-form steady response (gain ``1 / sqrt(1 + (w/Kv)^2)``, phase lag
``atan(w/Kv)``); feeddrive's own loop formula; the bundled sample's stated parameters
(:class:`metro.samples.HoleSample`); the feeddrive circle study for the verification. The
"model" tests check the loop model it inverts (:mod:`metro.evaluate.loop`).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import signal

from metro.errors import ComputationError, InputError
from metro.evaluate.loop import loop_response, model_two_lobe, steady_circle
from metro.evaluate.roundness import radial_profile
from metro.evaluate.servo import servo_mismatch
from metro.fit.lsq import fit_lsci

R_MM, FEED = 22.0, 2000.0
V = FEED / 60.0
W = V / R_MM
KVX = 43.666


def lsim_circle(kv, *, direction="ccw", tau=(0.0, 0.0), n=720, revs=3, center=(0.0, 0.0),
                noise_um=0.0, seed=1234):
    """The last of ``revs`` revolutions of two loops simulated in the time domain."""
    sense = 1.0 if direction == "ccw" else -1.0
    sub = 4
    t = np.arange(revs * n * sub) * (2 * np.pi / W) / (n * sub)
    out = []
    for k, ref in zip(kv, (R_MM * np.cos(W * t), sense * R_MM * np.sin(W * t)), strict=True):
        tk = tau[len(out)]
        sys = signal.lti([k], [tk, 1.0, k]) if tk > 0 else signal.lti([k], [1.0, k])
        out.append(signal.lsim(sys, ref, t)[1])
    pts = np.column_stack(out)[-n * sub::sub]
    rng = np.random.default_rng(seed)
    rad = np.hypot(pts[:, 0], pts[:, 1])
    pts = pts * (1 + 1e-3 * noise_um * rng.standard_normal(n) / rad)[:, None]
    return pts + np.asarray(center)


def lsci_profile(pts):
    fit = fit_lsci(pts)
    return radial_profile(pts, center_mm=fit.center_mm, radius_mm=fit.radius_mm)


def kvy_for(lag_ms, kvx=KVX):
    return 1.0 / (1.0 / kvx + lag_ms * 1e-3)


def test_library_does_not_import_feeddrive():
    """Dependency direction: feeddrive imports metro, never the reverse in the library."""
    import subprocess
    import sys

    code = ("import sys, metro.evaluate.servo, metro.report.servo_plots, metro.commands.diagnose; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'feeddrive'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60)
    assert out.stdout.strip() == "[]"


# ----------------------------------------------------------------------------- model
@pytest.mark.parametrize("direction", ["ccw", "cw"])
def test_steady_circle_matches_time_domain_simulation(direction):
    kv = (KVX, 30.0)
    sim = lsim_circle(kv, direction=direction)
    model = steady_circle(radius_mm=R_MM, feed_mm_min=FEED, kv_per_s=kv, direction=direction)
    # lsim holds the input linearly between samples of a 1.44 ms grid: that shrinks the
    # sinusoid by (w dt)^2 / 12 = 4e-7, 0.009 µm on R = 22 mm (checked: it falls 16-fold on a
    # 4 times finer grid); the start transient exp(-30 t) is gone after two revolutions (8 s)
    assert np.max(np.abs(sim - model)) < 2e-5


def test_closed_form_gain_and_phase():
    for kv in (20.0, 43.666, 300.0):
        g = loop_response(kv, W)
        assert abs(g) == pytest.approx(1 / math.sqrt(1 + (W / kv) ** 2), rel=1e-12)
        assert -math.atan2(g.imag, g.real) == pytest.approx(math.atan(W / kv), rel=1e-12)


def test_loop_response_agrees_with_feeddrive():
    from feeddrive.studies.circle import continuous_gain_with_delay

    for kv, tau, d in ((43.666, 0.003, 0.0005), (327.5, 0.003, 0.0), (60.0, 0.0, 0.001)):
        ours = loop_response(kv, W, tau_s=tau, delay_s=d)
        theirs = continuous_gain_with_delay(kv_per_s=kv, tau_s=tau, delay_s=d, omega_rad_s=W)
        assert abs(ours - theirs) < 1e-12


@pytest.mark.parametrize(("direction", "lag_ms", "major_deg"),
                         [("ccw", 0.5, 135.0), ("ccw", -0.5, 45.0),
                          ("cw", 0.5, 45.0), ("cw", -0.5, 135.0)])
def test_sign_table_first_order(direction, lag_ms, major_deg):
    """The derivation's table: Y lags CCW -> 135 deg, CW -> 45 deg; s2 = -s v dt / 2."""
    m = model_two_lobe(radius_mm=R_MM, feed_mm_min=FEED, kv_per_s=(KVX, kvy_for(lag_ms)),
                       direction=direction)
    sense = 1 if direction == "ccw" else -1
    # first order in w/Kv (~0.035): the exact s2 differs by less than 1 %
    assert m["s2_um"] == pytest.approx(-sense * V * lag_ms / 2, rel=0.01)
    axis = math.degrees(math.atan2(m["s2_um"], m["c2_um"])) / 2 % 180
    assert abs(axis - major_deg) < 3.0  # tilted ~1 deg by the gain difference


# ----------------------------------------------------------------------------- diagnosis
@pytest.mark.parametrize("direction", ["ccw", "cw"])
@pytest.mark.parametrize("lag_ms", [0.3, -0.3, 2.0])
def test_recovers_lag_and_lagging_axis(direction, lag_ms):
    kv = (KVX, kvy_for(lag_ms))
    pts = lsim_circle(kv, direction=direction, center=(10.0, 5.0), noise_um=0.5)
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, direction=direction,
                        kp=(2730.7, 2730.7), kv_nominal_per_s=(KVX, KVX))
    assert sm.lagging_axis == ("Y" if lag_ms > 0 else "X")
    # 0.5 µm noise on 720 points: standard error of s2 0.026 µm, of dt 1.6 µs; 0.01 ms is 6 se
    assert sm.lag_y_minus_x_ms == pytest.approx(lag_ms, abs=0.01)
    assert sm.lag_difference_ms == pytest.approx(abs(lag_ms), abs=0.01)
    assert sm.lag_difference_first_order_ms == pytest.approx(abs(lag_ms), rel=0.01, abs=0.01)
    assert sm.kv_per_s[1] == pytest.approx(kv[1], rel=1e-3)
    # the ratio that makes the effective Kv equal: Kvx / Kvy = 1 + Kvx dt
    assert sm.recommended_kp_ratio_y_over_x == pytest.approx(1 + KVX * lag_ms * 1e-3, abs=5e-4)
    assert sm.significant
    major = 135.0 if (lag_ms > 0) == (direction == "ccw") else 45.0
    assert abs(sm.ellipse_axis_deg - major) < 3.0
    d = sm.to_dict()
    assert {"lag_difference_ms", "lagging_axis", "ellipse_axis_deg", "amplitude_um",
            "recommended_kp_ratio_y_over_x"} <= set(d)


def test_ratio_scales_with_current_kp():
    """Kpy already 1.2 Kpx: the recommendation multiplies the current ratio."""
    pts = lsim_circle((KVX, kvy_for(0.3)))
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kp=(2730.7, 1.2 * 2730.7),
                        kv_nominal_per_s=(KVX, 1.2 * KVX))
    assert sm.recommended_kp_ratio_y_over_x == pytest.approx(1.2 * (1 + KVX * 3e-4), rel=1e-4)
    assert sm.recommended_kp == pytest.approx((2730.7, 2730.7 * 1.2 * (1 + KVX * 3e-4)),
                                              rel=1e-4)


@pytest.mark.parametrize("tau", [0.0, 0.003])
def test_kerf_compensated_recovers_both_kv(tau):
    kv = (50.0, 40.0)
    pts = lsim_circle(kv, tau=(tau, tau), noise_um=0.5)
    prof = lsci_profile(pts)
    sm = servo_mismatch(prof, feed_mm_min=FEED, kv_nominal_per_s=(30.0, 30.0), tau_s=tau,
                        nominal_radius_mm=R_MM, kerf_compensated=True)
    assert sm.kv_basis == "radius_loss"
    # mean radius known to 0.02 µm of a ~10 µm loss, s2 to 0.03 µm: Kv to a few 0.1 %
    assert sm.kv_per_s == pytest.approx(kv, rel=0.01)
    assert sm.radius_change_um < 0
    if tau:
        # the first-order model (tau = 0) misreads the loss by the factor (1 - 2 Kv tau)
        plain = servo_mismatch(prof, feed_mm_min=FEED, kv_nominal_per_s=(30.0, 30.0),
                               nominal_radius_mm=R_MM, kerf_compensated=True)
        assert plain.kv_per_s[0] > 1.1 * kv[0]


@pytest.mark.parametrize("direction", ["ccw", "cw"])
def test_kerf_compensated_on_feeddrive_sampled_loop(direction):
    """A circle from feeddrive's sampled-data loop (ZOH, Ts = 1 ms, tau = 3 ms) with Kv 50
    and 40: the continuous model with a dead time of Ts/2 recovers both Kv to 0.1 %; without
    the dead time the radius loss is misread by ~3 %, the lag difference is unaffected."""
    from feeddrive.machine.params import load_machine
    from feeddrive.studies.circle import CircleSettings, circle_study

    machine = load_machine("mazak-stx48")
    per_kv = 2730.7 / KVX
    study = circle_study(machine, CircleSettings(
        radius_mm=R_MM, feed_mm_min=FEED, kp=50 * per_kv, kpy=40 * per_kv, ideal=True,
        revolutions=1.25, direction=direction, inertia="motor"))  # tau = 3 ms on both axes
    n = int(round(2 * np.pi * R_MM / (V * machine.cnc.ts_s)))
    prof = lsci_profile(study.position_mm[-n:][::5])
    common = {"feed_mm_min": FEED, "direction": direction, "kv_nominal_per_s": KVX,
              "tau_s": 0.003, "nominal_radius_mm": R_MM, "kerf_compensated": True}
    sm = servo_mismatch(prof, delay_s=0.0005, **common)
    assert sm.kv_per_s == pytest.approx((50.0, 40.0), rel=1e-3)
    assert sm.lag_y_minus_x_ms == pytest.approx(5.0, abs=1e-3)
    plain = servo_mismatch(prof, delay_s=0.0, **common)
    assert plain.kv_per_s[0] == pytest.approx(50.0 * 1.03, rel=0.01)
    assert plain.lag_y_minus_x_ms == pytest.approx(5.0, abs=1e-3)


def test_kerf_compensated_needs_nominal_and_a_smaller_circle():
    pts = lsim_circle((KVX, kvy_for(0.3)))
    prof = lsci_profile(pts)
    with pytest.raises(InputError, match="needs the nominal diameter"):
        servo_mismatch(prof, feed_mm_min=FEED, kv_nominal_per_s=KVX, kerf_compensated=True)
    big = lsci_profile(pts * 1.001)
    with pytest.raises(InputError, match="larger than nominal"):
        servo_mismatch(big, feed_mm_min=FEED, kv_nominal_per_s=KVX, nominal_radius_mm=R_MM,
                       kerf_compensated=True)


def test_kerf_compensated_inconsistent_loss_is_a_computation_error():
    pts = lsim_circle((KVX, kvy_for(2.0)))
    prof = lsci_profile(pts)
    # a loss of 0.01 µm cannot go with a 2 ms lag difference (that alone loses ~ 3 µm)
    with pytest.raises(ComputationError, match="no pair of Kv values"):
        servo_mismatch(prof, feed_mm_min=FEED, kv_nominal_per_s=KVX,
                       nominal_radius_mm=prof.radius_mm + 1e-5, kerf_compensated=True)


def test_no_mismatch_keeps_the_ratio():
    pts = lsim_circle((KVX, KVX), noise_um=0.5)
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kp=(2730.7, 3000.0),
                        kv_nominal_per_s=(KVX, KVX))
    assert sm.lagging_axis == "none" and not sm.significant
    assert sm.recommended_kp_ratio_y_over_x == pytest.approx(3000.0 / 2730.7)
    assert "not significant" in sm.evidence()


def test_x_lagging_beyond_its_nominal_lag_is_a_computation_error():
    pts = lsim_circle((KVX, kvy_for(-2.0)))
    with pytest.raises(ComputationError, match="no positive Kvy"):
        servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kv_nominal_per_s=(1000.0, 1000.0))


def test_bad_options():
    prof = lsci_profile(lsim_circle((KVX, KVX)))
    with pytest.raises(InputError, match="expected one of ccw, cw, got 'up'"):
        servo_mismatch(prof, feed_mm_min=FEED, direction="up", kv_nominal_per_s=KVX)
    with pytest.raises(InputError, match="feed_mm_min: expected a positive number"):
        servo_mismatch(prof, feed_mm_min=-1, kv_nominal_per_s=KVX)
    with pytest.raises(InputError, match="kv_nominal_per_s"):
        servo_mismatch(prof, feed_mm_min=FEED, kv_nominal_per_s=(1, 2, 3))
    arc = lsim_circle((KVX, KVX))[:400]
    with pytest.raises(InputError, match="cover only"):
        servo_mismatch(lsci_profile(arc), feed_mm_min=FEED, kv_nominal_per_s=KVX)


@settings(max_examples=10, deadline=None)
@given(dx=st.floats(-500, 500), dy=st.floats(-500, 500))
def test_lag_is_translation_invariant(dx, dy):
    pts = lsim_circle((KVX, kvy_for(0.3)), revs=2, n=240)
    a = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kv_nominal_per_s=KVX)
    b = servo_mismatch(lsci_profile(pts + [dx, dy]), feed_mm_min=FEED, kv_nominal_per_s=KVX)
    # coordinates up to 500 mm in float64: the 2-lobe moves by < 1e-6 µm
    assert b.lag_y_minus_x_ms == pytest.approx(a.lag_y_minus_x_ms, abs=1e-6)


# ----------------------------------------------------------------------------- sample
def test_bundled_sample_recovers_its_mismatch():
    from metro.io import read_points
    from metro.resources import data_path
    from metro.samples import HoleSample

    path = data_path("samples/hole-d44.csv")
    truth = HoleSample()
    header = path.read_text().splitlines()[:16]
    assert f"# lag_difference_ms = {truth.lag_difference_ms}" in header  # file = stated params
    pts = read_points(path).points
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=truth.feed_mm_min,
                        kp=(2730.7, 2730.7), kv_nominal_per_s=(KVX, KVX),
                        nominal_radius_mm=truth.diameter_mm / 2)
    assert sm.lagging_axis == truth.lagging_axis.upper()
    # 1 µm noise on 360 points: se of the lag 3.9 µs, 0.02 ms is 5 se
    assert sm.lag_difference_ms == pytest.approx(truth.lag_difference_ms, abs=0.02)
    assert sm.amplitude_um == pytest.approx(truth.lobe_amplitude_um, abs=0.35)
    assert abs(sm.ellipse_axis_deg - 135.0) < 2.0
    assert sm.radius_change_um == pytest.approx(truth.radius_error_um, abs=0.5)
    assert sm.recommended_kp_ratio_y_over_x == pytest.approx(
        1 + KVX * truth.lag_difference_ms * 1e-3, abs=1e-3)


# ----------------------------------------------------------------------------- verification
def test_verification_removes_the_simulated_ellipse():
    """The recommended ratio, applied in feeddrive's circle study, removes the ellipse."""
    from feeddrive.machine.params import load_machine
    from metro.commands.diagnose import verify

    pts = lsim_circle((KVX, kvy_for(1.0)), noise_um=0.5)
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kp=(2730.7, 2730.7),
                        kv_nominal_per_s=(KVX, KVX), tau_s=0.003, delay_s=0.0005,
                        nominal_radius_mm=R_MM)
    # the preset with Y's table as heavy as X's: with the total inertia (the default) the
    # preset's heavier Y (an ASSUMPTION) has its own tau, an axial 2-lobe no Kp removes
    # (tests/cli/test_metro_diagnose.py); here the two axes differ only in their Kv
    ver = verify(load_machine("mazak-stx48", overrides=("y.load.mass_kg=400",)), sm)
    before, after = ver["before"], ver["after"]
    # the sampled-data simulation reproduces the measured ellipse (within 2 %) ...
    assert before["amplitude_um"] == pytest.approx(sm.amplitude_um, rel=0.02)
    assert abs(before["major_axis_deg"] - 135.0) < 3.0
    # ... and the recommended Kp removes at least 99 % of it (the model's two axes then
    # differ in nothing a Kp could not correct)
    assert after["amplitude_um"] < before["amplitude_um"] / 100
    assert after["settings"]["kp_ratio_y_over_x"] == pytest.approx(
        sm.recommended_kp_ratio_y_over_x)
    assert ver["reduction_factor"] > 100


def test_recommendation_on_a_nonlinear_simulated_part():
    """A part 'cut' by feeddrive's full (nonlinear) model of the mazak preset: Y carries more
    friction than X (the preset's stated assumption), which the diagnosis reads as a Y lag.
    Re-simulating with the recommended Kp ratio (same nonlinear model, not the linear one
    the diagnosis assumes) must shrink the diagonal 2-lobe."""
    from feeddrive.machine.params import load_machine
    from feeddrive.studies.circle import CircleSettings, circle_study, ellipse_fit

    machine = load_machine("mazak-stx48")

    def cut(kpy):
        study = circle_study(machine, CircleSettings(radius_mm=R_MM, feed_mm_min=FEED,
                                                     kp=2730.7, kpy=kpy, revolutions=1.25))
        n = int(round(2 * np.pi * R_MM / (V * machine.cnc.ts_s)))
        return study.position_mm[-n:]

    def s2(pts):
        e = ellipse_fit(np.arctan2(pts[:, 1], pts[:, 0]),
                        (np.hypot(pts[:, 0], pts[:, 1]) - R_MM) * 1e3)
        return e["amplitude_um"] * math.sin(math.radians(2 * e["major_axis_deg"]))

    before = cut(2730.7)
    sm = servo_mismatch(lsci_profile(before[::10]), feed_mm_min=FEED, kp=(2730.7, 2730.7),
                        kv_nominal_per_s=(KVX, KVX), tau_s=0.003, delay_s=0.0005)
    assert sm.lagging_axis == "Y" and sm.recommended_kp_ratio_y_over_x > 1
    after = cut(2730.7 * sm.recommended_kp_ratio_y_over_x)
    # friction is no Kv: what is left is mostly axis-aligned; the diagonal part (8.3 µm
    # before) must fall at least 5-fold (it falls about 12-fold)
    assert abs(s2(after)) < abs(s2(before)) / 5


# ----------------------------------------------------------------------------- plot
def test_plot_servo_artists():
    from metro.report.servo_plots import plot_servo

    pts = lsim_circle((KVX, kvy_for(0.3)))
    sm = servo_mismatch(lsci_profile(pts), feed_mm_min=FEED, kv_nominal_per_s=KVX)
    deg = np.linspace(0, 360, 50)
    ax = plot_servo(sm, predicted={"a": (deg, np.sin(np.radians(2 * deg)))})
    lines = ax.get_lines()
    assert len(lines) == 3 + 5  # measured, 2-lobe, one prediction, 5 quadrant lines
    assert np.max(np.abs(lines[1].get_ydata())) == pytest.approx(sm.amplitude_um, rel=1e-3)
    assert ax.get_ylabel() == "radial deviation [µm]"
    with pytest.raises(InputError, match="no profile"):
        from dataclasses import replace

        plot_servo(replace(sm, profile=None))
