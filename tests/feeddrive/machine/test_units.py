"""Controller unit conversions (feeddrive.machine.units): definitions of 3.23 and round trips."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.errors import InputError
from feeddrive.machine import units

KC = 10 / 2**15
UMAX = 10.0
FMAX = 24000.0
K1 = 32.92319660745048
KG = 0.01 / (2 * math.pi)
DAC = {"kc_v_per_bit": KC, "umax_v": UMAX, "fmax_mm_min": FMAX}
PLANT = {"k1_rad_per_v_s": K1, "kg_m_per_rad": KG}

pos = st.floats(min_value=1e-3, max_value=1e6, allow_nan=False, allow_infinity=False)
nonneg = st.one_of(st.just(0.0), pos)


def test_kp_definition_3_22():
    # Kp*Kc volts at 1 mm of following error: 2730.7 * Kc = 0.8333 V per mm.
    g = units.panel_to_gains(kp=2730.7, **DAC)
    assert g.kp_v_per_m * 1e-3 == pytest.approx(2730.7 * KC, rel=1e-15)


def test_kd_definition_3_23():
    # Kd*Kc volts for a following-error change of 1 mm in 10 ms (rate 0.1 m/s).
    g = units.panel_to_gains(kp=1.0, kd=10.0, **DAC)
    assert g.kd_v_per_m_s * (1e-3 / 10e-3) == pytest.approx(10.0 * KC, rel=1e-15)
    assert units.kd_to_td_s(10.0, kp=20480) == pytest.approx(0.01 * 10 / 20480, rel=1e-15)


def test_kff_definition_3_23():
    # At F = Fmax (v_ref = vmax) the third term of 3.23 is Kff * Kc * Umax / 100 volts.
    g = units.panel_to_gains(kp=1.0, kff=0.08, **DAC)
    vmax = FMAX / 60000
    assert g.kff_v_per_m_s * vmax == pytest.approx(0.08 * KC * UMAX / 100, rel=1e-15)


def test_conventional_definitions():
    g = units.conventional_to_gains(kv_per_s=43.67, td_s=0.001, ff_percent=100.0, **PLANT)
    # Kv = kp * K1 * Kg; 100 % feed-forward is 1 / (K1 Kg) V per m/s (no velocity error)
    assert g.kp_v_per_m * K1 * KG == pytest.approx(43.67, rel=1e-15)
    assert g.kd_v_per_m_s == pytest.approx(0.001 * g.kp_v_per_m, rel=1e-15)
    assert g.kff_v_per_m_s * K1 * KG == pytest.approx(1.0, rel=1e-15)


def test_kv_thesis_values():
    assert units.kp_to_kv_per_s(2730.7, kc_v_per_bit=KC, **PLANT) == pytest.approx(43.666,
                                                                                   abs=5e-4)
    assert units.kp_to_kv_per_s(20480, kc_v_per_bit=KC, **PLANT) == pytest.approx(327.49,
                                                                                  abs=5e-3)


@settings(max_examples=60, deadline=None)
@given(kp=pos, kd=nonneg, kff=nonneg)
def test_panel_round_trip(kp, kd, kff):
    p = units.gains_to_panel(units.panel_to_gains(kp=kp, kd=kd, kff=kff, **DAC), **DAC)
    assert p.kp == pytest.approx(kp, rel=1e-12)
    assert p.kd == pytest.approx(kd, rel=1e-12, abs=1e-300)
    assert p.kff == pytest.approx(kff, rel=1e-12, abs=1e-300)


@settings(max_examples=60, deadline=None)
@given(kv=pos, td=st.floats(0.0, 1.0), ff=st.floats(0.0, 200.0))
def test_conventional_round_trip(kv, td, ff):
    c = units.gains_to_conventional(
        units.conventional_to_gains(kv_per_s=kv, td_s=td, ff_percent=ff, **PLANT), **PLANT)
    assert c.kv_per_s == pytest.approx(kv, rel=1e-12)
    assert c.td_s == pytest.approx(td, rel=1e-12, abs=1e-300)
    assert c.ff_percent == pytest.approx(ff, rel=1e-12, abs=1e-300)


@settings(max_examples=60, deadline=None)
@given(kp=pos, kd=nonneg, kff=nonneg)
def test_panel_to_conventional_and_back(kp, kd, kff):
    kv = units.kp_to_kv_per_s(kp, kc_v_per_bit=KC, **PLANT)
    assert units.kv_per_s_to_kp(kv, kc_v_per_bit=KC, **PLANT) == pytest.approx(kp, rel=1e-12)
    td = units.kd_to_td_s(kd, kp=kp)
    assert units.td_s_to_kd(td, kp=kp) == pytest.approx(kd, rel=1e-12, abs=1e-300)
    ff = units.kff_to_ff_percent(kff, **DAC, **PLANT)
    assert units.ff_percent_to_kff(ff, **DAC, **PLANT) == pytest.approx(kff, rel=1e-12,
                                                                         abs=1e-300)
    # the two paths to SI gains agree
    g1 = units.panel_to_gains(kp=kp, kd=kd, kff=kff, **DAC)
    g2 = units.conventional_to_gains(kv_per_s=kv, td_s=td, ff_percent=ff, **PLANT)
    assert g2.kp_v_per_m == pytest.approx(g1.kp_v_per_m, rel=1e-12)
    assert g2.kd_v_per_m_s == pytest.approx(g1.kd_v_per_m_s, rel=1e-12, abs=1e-300)
    assert g2.kff_v_per_m_s == pytest.approx(g1.kff_v_per_m_s, rel=1e-12, abs=1e-300)


@settings(max_examples=60, deadline=None)
@given(st.floats(min_value=-1e7, max_value=1e7, allow_nan=False))
def test_scalings_round_trip(x):
    assert units.m_s_to_mm_min(units.mm_min_to_m_s(x)) == pytest.approx(x, rel=1e-14, abs=1e-12)
    assert units.um_to_m(units.m_to_um(x)) == pytest.approx(x, rel=1e-14, abs=1e-12)
    assert units.rad_s_to_rpm(units.rpm_to_rad_s(x)) == pytest.approx(x, rel=1e-14, abs=1e-12)


def test_scaling_values():
    assert units.mm_min_to_m_s(24000) == 0.4           # 24 m/min = 0.4 m/s (4.3)
    assert units.rpm_to_rad_s(4000) == pytest.approx(4000 * math.pi / 30, rel=1e-15)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"kp": 0.0}, r"kp: expected a positive finite number, got 0\.0"),
        ({"kp": 1.0, "kd": -1.0}, r"kd: expected a non-negative finite number, got -1\.0"),
        ({"kp": 1.0, "kff": float("nan")}, r"kff: expected a non-negative finite number"),
        ({"kp": "a"}, r"kp: expected a number, got 'a'"),
        ({"kp": True}, r"kp: expected a number, got True"),
    ],
)
def test_bad_values(kwargs, message):
    with pytest.raises(InputError, match=message):
        units.panel_to_gains(**kwargs, **DAC)


# ---------------------------------------------------------------- readings (issue 15, item 4)
def test_kd_readings_closed_form():
    from feeddrive.machine.units import kd_for_reading, kd_to_td_s

    # eq. 3.23: Td = 10 ms Kd / Kp = 4.88 µs; x1000: Td = 10 s Kd / Kp = 4.88 ms
    assert kd_to_td_s(kd_for_reading(10.0), kp=20480.0) == pytest.approx(0.01 * 10 / 20480)
    assert kd_to_td_s(kd_for_reading(10.0, reading="x1000"), kp=20480.0) == pytest.approx(
        10.0 * 10 / 20480, rel=1e-12)
    with pytest.raises(InputError, match=r"^kd_reading: expected one of eq-3.23, x1000, got"):
        kd_for_reading(1.0, reading="x100")


def test_kff_readings_closed_form():
    from feeddrive.machine.units import kff_for_reading, kff_to_ff_percent

    kw = {"kc_v_per_bit": 10 / 2**15, "umax_v": 10.0, "fmax_mm_min": 24000.0,
          "k1_rad_per_v_s": 32.923, "kg_m_per_rad": 0.01 / (2 * math.pi)}
    assert kff_for_reading(0.08, **kw) == 0.08
    kff = kff_for_reading(0.08, reading="fraction", **kw)
    assert kff_to_ff_percent(kff, **kw) == pytest.approx(8.0, rel=1e-12)
    # closed form: 8 % of 1/(K1 Kg) V per m/s = Kff Kc Umax / (100 vmax)
    vmax = 24000.0 / 60000.0
    assert kff * (10 / 2**15) * 10.0 / (100 * vmax) == pytest.approx(
        0.08 / (32.923 * 0.01 / (2 * math.pi)), rel=1e-12)
    with pytest.raises(InputError, match=r"^kff_reading: expected one of eq-3.23, fraction"):
        kff_for_reading(0.1, reading="percent", **kw)
