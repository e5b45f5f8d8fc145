"""Linear model (feeddrive.drive.model) against closed forms and an independent construction.

Closed forms for the P loop L = Kv / (s (1 + tau s)) in unity feedback:
poles of tau s^2 + s + Kv, wn = sqrt(Kv / tau), zeta = 1 / (2 sqrt(Kv tau)); gain
crossover wc^2 = (sqrt(1 + 4 Kv^2 tau^2) - 1) / (2 tau^2); phase margin 90 - atan(tau wc)
degrees; -3 dB bandwidth wn sqrt(1 - 2 zeta^2 + sqrt((1 - 2 zeta^2)^2 - 1 + 10^0.3)); step
overshoot exp(-pi zeta / sqrt(1 - zeta^2)).
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from feeddrive.drive import model
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine


@pytest.fixture(scope="module")
def mazak():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def fast(mazak):
    return model.analyze_axis(mazak, "x", kp=20480)


def test_poles_closed_form(fast):
    kv, tau = fast.model.kv_per_s, fast.model.tau_s
    expected = np.sort_complex(np.roots([tau, 1.0, kv]))
    assert np.allclose(fast.poles, expected, rtol=1e-9)
    assert fast.natural_frequency_rad_s == pytest.approx(math.sqrt(kv / tau), rel=1e-9)
    assert fast.damping_ratio == pytest.approx(1 / (2 * math.sqrt(kv * tau)), rel=1e-9)
    assert fast.loop_damping_ratio == pytest.approx(fast.damping_ratio, rel=1e-9)
    assert fast.stable


def test_thesis_kv_and_damping(mazak, fast):
    # docs/thesis.md: Kv = 327.5 1/s, damping 0.50 at Kp = 20480 under the thesis's
    # assumption (tau = 3.0 ms, rotor inertia only)
    thesis = model.analyze_axis(mazak, "x", kp=20480, inertia="motor")
    assert round(thesis.model.kv_per_s, 1) == 327.5
    assert round(thesis.damping_ratio, 2) == 0.50
    # the default is the physics: Jt = 53.0884e-4 kg m2 (4.15) in tau_m = R J / (R B + Kt Kemf)
    # (3.10), tau = alpha tau_m with alpha = 0.76954 (3.13): zeta = 1 / (2 sqrt(Kv tau))
    tau_total = 0.7695376237 * 0.18 * 53.088431e-4 / (0.18 * 0.75e-4 + 0.6 * 0.2)
    assert fast.model.inertia == "total"
    assert fast.model.tau_s == pytest.approx(tau_total, rel=1e-8)
    assert fast.damping_ratio == pytest.approx(1 / (2 * math.sqrt(327.4930927 * tau_total)),
                                               rel=1e-8)
    assert round(fast.damping_ratio, 3) == 0.353


def test_margins_closed_form(fast):
    kv, tau = fast.model.kv_per_s, fast.model.tau_s
    wc = math.sqrt((math.sqrt(1 + 4 * kv**2 * tau**2) - 1) / (2 * tau**2))
    assert fast.gain_crossover_rad_s == pytest.approx(wc, rel=1e-6)
    assert fast.phase_margin_deg == pytest.approx(90 - math.degrees(math.atan(tau * wc)),
                                                  rel=1e-6)
    assert math.isinf(fast.gain_margin)  # phase never reaches -180 degrees


def test_bandwidth_and_overshoot_closed_form(fast):
    z, wn = fast.damping_ratio, fast.natural_frequency_rad_s
    # python-control's bandwidth is where |T| drops by exactly 3 dB (c = 10^(-3/20), not
    # 1/sqrt(2)): (1 - u^2)^2 + (2 zeta u)^2 = 1/c^2 with u = w / wn
    c2 = 10 ** (-3 / 10)
    x = 1 - 2 * z**2 + math.sqrt((1 - 2 * z**2) ** 2 - (1 - 1 / c2))
    assert fast.bandwidth_rad_s == pytest.approx(wn * math.sqrt(x), rel=1e-6)
    # step_info on a sampled response: 3000 points over 12 time constants; 0.1 % points
    assert fast.overshoot_percent == pytest.approx(
        100 * math.exp(-math.pi * z / math.sqrt(1 - z**2)), abs=0.1)
    assert fast.step_y[-1] == pytest.approx(1.0, abs=1e-3)


def test_overdamped_loop_at_kp_2730(mazak):
    # under the thesis's tau = 3.0 ms (rotor inertia only) the P loop is overdamped
    a = model.analyze_axis(mazak, "x", kp=2730.7, inertia="motor")
    kv, tau = a.model.kv_per_s, a.model.tau_s
    assert round(kv, 2) == 43.67
    assert a.loop_damping_ratio == pytest.approx(1 / (2 * math.sqrt(kv * tau)), rel=1e-12)
    assert a.loop_damping_ratio > 1 and a.damping_ratio == pytest.approx(1.0)
    slow = max(np.roots([tau, 1.0, kv]).real)
    assert a.natural_frequency_rad_s == pytest.approx(-slow, rel=1e-9)
    assert a.overshoot_percent == pytest.approx(0.0, abs=1e-6)


def test_derivative_enters_as_closed_form(mazak):
    # tau s^2 + (1 + Kv Td) s + Kv with Td from panel Kd (units.py: 0.01 s Kd / Kp)
    a = model.analyze_axis(mazak, "x", kp=20480, kd=2e5)
    kv, tau, td = a.model.kv_per_s, a.model.tau_s, a.model.gains.td_s
    assert td == pytest.approx(0.01 * 2e5 / 20480, rel=1e-12)
    # the zero (1 + Td s) cancels nowhere: poles are the quadratic's roots
    assert np.allclose(a.poles, np.sort_complex(np.roots([tau, 1 + kv * td, kv])), rtol=1e-9)


def test_feed_forward_changes_zeros_not_poles(mazak):
    a0 = model.analyze_axis(mazak, "x", kp=2730.7)
    g = model.drive_model(mazak, "x", kp=2730.7, kff=1e6)
    a1 = model.analyze(g)
    assert np.allclose(a0.poles, a1.poles, rtol=1e-9)
    # closed loop numerator (kff s + kp) K1 Kg: zero at -kp/kff
    cl = model.closed_loop(g)
    assert np.allclose(cl.zeros(), [-g.gains.kp_v_per_m / g.gains.kff_v_per_m_s], rtol=1e-9)


def test_independent_construction_with_delay(mazak):
    # Build the same loop by hand, with control.pade, and compare python-control's margins.
    m = model.drive_model(mazak, "x", kp=20480, delay=True, pade_order=3)
    num, den = control.pade(m.delay_s, 3)
    kv, tau = m.kv_per_s, m.tau_s
    hand = control.tf([kv], [tau, 1.0, 0.0]) * control.tf(num, den)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(hand)
    a = model.analyze(m)
    assert a.gain_margin == pytest.approx(gm, rel=1e-6)
    assert a.phase_margin_deg == pytest.approx(pm, rel=1e-6)
    assert a.phase_crossover_rad_s == pytest.approx(wpc, rel=1e-6)
    # and against the exact delay e^(-Ts s): phase margin 90 - atan(tau wc) - wc Ts;
    # Pade(3) phase error at wc Ts = 0.26 rad is far below 1e-3 degrees
    pm_exact = 90 - math.degrees(math.atan(tau * wgc)) - math.degrees(wgc * m.delay_s)
    assert a.phase_margin_deg == pytest.approx(pm_exact, abs=1e-3)


def test_speed_loop_is_3_16(mazak):
    m = model.drive_model(mazak, "x", kp=2730.7)
    sl = model.speed_loop(m)
    assert float(control.dcgain(sl)) == pytest.approx(m.k1_rad_per_v_s, rel=1e-12)
    assert sl.poles()[0].real == pytest.approx(-1 / m.tau_s, rel=1e-12)


def test_total_inertia_slows_the_loop(mazak):
    motor = model.drive_model(mazak, "x", kp=20480, inertia="motor")
    total = model.drive_model(mazak, "x", kp=20480)  # the default
    # tau scales with the inertia in tau_m (3.10): Jt / Jm = 53.0884e-4 / 26e-4
    assert total.tau_s / motor.tau_s == pytest.approx(53.088431046e-4 / 26e-4, rel=1e-8)


def test_unstable_loop_reported(mazak):
    a = model.analyze_axis(mazak, "x", kp=5e6, delay=True)
    assert not a.stable and math.isnan(a.overshoot_percent)
    assert a.gain_margin < 1


def test_bad_options(mazak):
    with pytest.raises(InputError, match=r"inertia: expected one of total, motor, got 'rotor'"):
        model.drive_model(mazak, "x", inertia="rotor")
    with pytest.raises(InputError, match=r"pade_order: expected an integer from 1 to 10"):
        model.drive_model(mazak, "x", delay=True, pade_order=0)


def test_to_dict_json_safe(fast):
    import json

    d = fast.to_dict()
    json.dumps(d)
    assert d["poles"][0][1] == pytest.approx(-d["poles"][1][1])


def test_plots_draw_the_data(fast):
    from feeddrive.plot.model import plot_bode, plot_step

    ax_mag, ax_ph = plot_bode(fast)
    line = ax_mag.get_lines()[0]
    assert np.allclose(line.get_ydata(), 20 * np.log10(fast.open_loop_mag))
    assert ax_ph.get_ylabel() == "phase [deg]"
    ax = plot_step(fast)
    assert np.allclose(ax.get_lines()[0].get_ydata(), fast.step_y)
    assert ax.get_xlabel() == "time [ms]"
