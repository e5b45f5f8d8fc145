"""Derived constants and resistance moments against every number the thesis prints.

Reference: docs/thesis.md "Numbers the text gives" and the text of chapter 4 (eqs. 4.1-4.36,
4.70). Tolerance: the printed digits. The thesis rounds some of its hand calculations and
truncates others (Ub = 85.5758 V is printed 85.57, Md = 5.00347 N m is printed 5.0034),
so a value matches when rounding *or* truncating it to the printed number of decimals
gives the printed digits; nothing looser.
"""

from __future__ import annotations

import math
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal

import pytest

from feeddrive.machine import derived, moments
from feeddrive.machine.params import load_machine


def printed(value: float, text: str, *, scale: float = 1.0) -> None:
    """Assert that ``value * scale`` shows as ``text`` when rounded or truncated."""
    target = Decimal(text)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    v = Decimal(repr(value * scale))
    shown = {v.quantize(quantum, ROUND_HALF_UP), v.quantize(quantum, ROUND_DOWN)}
    assert target in shown, f"{value * scale!r} does not print as {text} (got {shown})"


@pytest.fixture(scope="module")
def mazak():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def x(mazak):
    return mazak.axis("x")


@pytest.fixture(scope="module")
def mx(x):
    return moments.axis_moments(x)


def test_printed_helper_rejects_wrong_digits():
    printed(85.5758, "85.57")  # truncated
    printed(85.5758, "85.58")  # rounded
    with pytest.raises(AssertionError):
        printed(85.5758, "85.56")
    with pytest.raises(AssertionError):
        printed(5.00347, "5.0036")


# ---------------------------------------------------------------- 4.1-4.3: Ub and Ka
def test_ub_4_1(x):
    printed(derived.ub_v(x.motor), "85.57")


def test_ka_4_3(mazak, x):
    printed(derived.ka(x.motor, x.speed_loop, mazak.dac), "8.557")


# ---------------------------------------------------------------- 4.9-4.10 bare motor
def test_eps_motor_only_4_9(mx):
    printed(mx.accel_check.motor_only_accel_rad_s2, "2307.6923")


def test_accel_motor_only_4_10(mx):
    printed(mx.accel_check.motor_only_accel_m_s2, "3.6728")


# ---------------------------------------------------------------- 4.11-4.12 static moments
def test_mst_rapid_4_11(mx):
    printed(mx.rapid.static_nm, "1.6304")


def test_mst_cutting_4_12(mx):
    printed(mx.cutting.static_nm, "0.7462")


# ---------------------------------------------------------------- 4.14-4.15 inertia
def test_jsb_4_14(mx):
    printed(mx.inertia.screw_kgm2, "14.9563", scale=1e4)


def test_jt_4_15(mx):
    printed(mx.inertia.total_kgm2, "53.0884", scale=1e4)


# ---------------------------------------------------------------- 4.16-4.19 accelerations
def test_eps_max_4_16(mx):
    printed(mx.accel_check.max_accel_rad_s2, "1130.19")


def test_eps_max_4_16_text_digits_come_from_rounded_jt(x):
    # The text prints 1130.1903 = 6 / 53.0884e-4, i.e. with Jt rounded first; the exact
    # Jt gives 1130.1897. Same formula, printed input:
    printed(x.motor.rated_torque_nm / 53.0884e-4, "1130.1903")


def test_accel_max_4_17(mx):
    printed(mx.accel_check.max_accel_m_s2, "1.7987")
    assert mx.accel_check.ok  # 1.7987 > 1.5 m/s^2: the rapid acceleration is feasible


def test_eps_rapid_4_18(mx):
    printed(mx.rapid.accel_rad_s2, "942.4777")


def test_eps_cutting_4_19(mx):
    printed(mx.cutting.accel_rad_s2, "157.0796")


# ---------------------------------------------------------------- 4.20-4.23 moments
def test_md_rapid_4_20(mx):
    printed(mx.rapid.dynamic_nm, "5.0034")


def test_md_cutting_4_21(mx):
    printed(mx.cutting.dynamic_nm, "0.8339")


def test_mtot_rapid_4_22(mx):
    printed(mx.rapid.total_nm, "6.6338")


def test_mtot_rapid_as_in_4_5(mx):
    # 4.5 and table 4.1 quote the same moment as 6.6339 N m (the rounded exact sum;
    # 6.6338 in 4.22 is the sum of the truncated parts 1.6304 + 5.0034).
    assert round(mx.rapid.total_nm, 4) == 6.6339


def test_mtot_cutting_4_23(mx):
    printed(mx.cutting.total_nm, "1.5801")


def test_moments_below_motor_limits(mx):
    # "the calculated static and dynamic moments are lower than ... 56 Nm"
    assert mx.rapid.within_peak and mx.cutting.within_peak
    assert mx.rapid.within_rated and mx.cutting.within_rated


# ---------------------------------------------------------------- 3.19, 4.36, 4.70: Kc and Kp
def test_kc_3_19(mazak):
    printed(derived.kc_v_per_bit(mazak.dac), "0.00030518")


@pytest.mark.parametrize(("feed", "kp"), [(15000, "20480"), (2000, "2730.7")])
def test_kp_for_feed_4_36_4_70(mazak, feed, kp):
    value = derived.kp_for_feed(feed, fmax_mm_min=mazak.cnc.fmax_mm_min,
                                umax_v=mazak.dac.umax_v,
                                kc_v_per_bit=derived.kc_v_per_bit(mazak.dac))
    printed(value, kp)


# ---------------------------------------------------------------- speed loop (docs/thesis.md)
def test_alpha(mazak, x):
    printed(derived.alpha(x.motor, x.speed_loop, mazak.dac), "0.7695")


def test_tau(mazak, x):
    printed(derived.tau_s(x.motor, x.speed_loop, mazak.dac), "3.0009", scale=1e3)


def test_k1(mazak, x):
    printed(derived.k1_rad_per_v_s(x.motor, x.speed_loop, mazak.dac), "32.923")


def test_k1_needs_unrounded_ka(mazak, x):
    # With the printed Ka = 8.557 K1 would be 32.921: the digest's 32.923 uses Ub/Umax.
    import dataclasses

    sl = dataclasses.replace(x.speed_loop, ka=8.557)
    printed(derived.k1_rad_per_v_s(x.motor, sl, mazak.dac), "32.921")


def test_tau_m_catalogue(x):
    # The motor data list tau_m = 0.004 s; 3.10 gives 0.0039 s.
    printed(derived.tau_m_s(x.motor), "0.004")


def test_encoder_transmission_blu(x):
    assert derived.ke_pulses_per_rad(x.encoder) == pytest.approx(2500 / (2 * math.pi), rel=1e-15)
    assert derived.kg_m_per_rad(x.transmission) == pytest.approx(0.01 / (2 * math.pi), rel=1e-15)
    assert derived.blu_m(x.transmission, x.encoder) == pytest.approx(4e-6, rel=1e-12)


# ---------------------------------------------------------------- Kv and damping
@pytest.mark.parametrize(("kp", "kv", "zeta"), [(2730.7, "43.67", None), (20480, "327.5", "0.50")])
def test_kv_and_damping(mazak, kp, kv, zeta):
    # docs/thesis.md's zeta 0.50 is the thesis's assumption (tau = 3.0 ms, rotor inertia only)
    c = derived.axis_constants(mazak, "x", kp=kp, inertia="motor")
    printed(c.kv_per_s, kv)
    if zeta is not None:
        printed(c.damping_ratio, zeta)


def test_kv_per_m_reading_is_unusable(mazak):
    # Read per metre, Kp = 2730.7 bit/m gives 0.044 1/s (docs/thesis.md, units reading).
    c = derived.axis_constants(mazak, "x", kp=2730.7)
    printed(c.kv_per_s / 1000.0, "0.044")


def test_damping_closed_form_with_derivative():
    # tau s^2 + (1 + Kv Td) s + Kv: roots of this quadratic give the same zeta, wn.
    import numpy as np

    kv, tau, td = 300.0, 3e-3, 1e-3
    roots = np.roots([tau, 1 + kv * td, kv])
    wn = abs(roots[0])
    assert derived.natural_frequency_rad_s(kv, tau) == pytest.approx(wn, rel=1e-12)
    assert derived.damping_ratio(kv, tau, td_s=td) == pytest.approx(
        -roots[0].real / wn, rel=1e-12)


def test_axis_constants_steady_error(mazak):
    c = derived.axis_constants(mazak, "x", kp=2730.7, feed_mm_min=2000)
    # v / Kv = (2000 / 60000 m/s) / 43.666 1/s
    assert c.steady_following_error_um == pytest.approx(2000 / 60000 / c.kv_per_s * 1e6,
                                                        rel=1e-12)


def test_y_axis_moments_larger_than_x(mazak):
    mx_, my = (moments.axis_moments(mazak.axis(a)) for a in "xy")
    for duty in ("rapid", "cutting"):
        a, b = getattr(mx_, duty), getattr(my, duty)
        assert b.static_nm > a.static_nm and b.dynamic_nm > a.dynamic_nm
    assert my.inertia.total_kgm2 > mx_.inertia.total_kgm2
