"""Resistance moments and inertia: physical balances (3.24, 3.34) on a geared axis.

The thesis machine has i = 1, which hides where the ratio enters; the fibre-gantry preset
(i = 1.5, belt efficiency 0.95) checks the formulas against the energy and power balances
they are derived from, independently of the closed forms in moments.py.
"""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.machine import moments
from feeddrive.machine.params import load_machine


@pytest.fixture(scope="module")
def geared():
    return load_machine("fibre-gantry-ac").axis("x")


def test_kinetic_energy_balance(geared):
    # 3.34: Jt w_M^2 / 2 equals the sum of the kinetic energies at any motor speed.
    tr, ld = geared.transmission, geared.load
    w_m = 123.0
    w_sb = w_m / tr.ratio
    v = w_sb * tr.pitch_mm / 1000 / (2 * math.pi)
    jsb = 7800 * tr.screw_length_mm / 1000 * math.pi * (tr.screw_diameter_mm / 1000) ** 4 / 16
    energy = (0.5 * (geared.motor.j_kgm2 + tr.coupling_j_kgm2 + tr.pinion_j_kgm2) * w_m**2
              + 0.5 * (tr.wheel_j_kgm2 + jsb) * w_sb**2 + 0.5 * ld.mass_kg * v**2)
    jt = moments.inertia(geared).total_kgm2
    assert 0.5 * jt * w_m**2 == pytest.approx(energy, rel=1e-12)


def test_power_balance_static_moment(geared):
    # 3.24: Mst w_M = Ft v / eta (+ the preload moment), at any speed.
    tr, ld = geared.transmission, geared.load
    a = 0.7
    w_m = 50.0
    v = w_m / tr.ratio * tr.pitch_mm / 1000 / (2 * math.pi)
    ft = ld.mass_kg * (a + ld.friction_coefficient * moments.G_M_S2)
    eta = tr.gear_efficiency * tr.screw_efficiency
    mst = moments.static_moment_nm(geared, accel_m_s2=a)
    assert (mst - ld.preload_nm) * w_m == pytest.approx(ft * v / eta, rel=1e-12)


def test_accel_round_trip_and_ratio(geared):
    tr = geared.transmission
    eps = moments.motor_accel_rad_s2(tr, 2.0)
    assert moments.linear_accel_m_s2(tr, eps) == pytest.approx(2.0, rel=1e-14)
    # 3.42: eps = 2 pi a i / p
    assert eps == pytest.approx(2 * math.pi * 2.0 * tr.ratio / (tr.pitch_mm / 1000), rel=1e-14)


def test_coulomb_moment_is_static_moment_at_zero_accel(geared):
    assert moments.coulomb_moment_nm(geared) == pytest.approx(
        moments.static_moment_nm(geared, accel_m_s2=0.0), rel=1e-14)


def test_technological_force_adds_linearly(geared):
    base = moments.static_moment_nm(geared, accel_m_s2=1.0)
    with_force = moments.static_moment_nm(geared, accel_m_s2=1.0, force_n=100.0)
    assert with_force - base == pytest.approx(moments.force_to_moment_nm(geared, 100.0), rel=1e-12)


def test_accel_check_fails_when_motor_too_weak(geared):
    weak = dataclasses.replace(geared, load=dataclasses.replace(geared.load,
                                                                rapid_accel_m_s2=50.0))
    check = moments.axis_moments(weak).accel_check
    assert not check.ok and check.max_accel_m_s2 < 50.0


def test_peak_check_fails_for_huge_acceleration(geared):
    heavy = dataclasses.replace(geared, load=dataclasses.replace(geared.load,
                                                                 rapid_accel_m_s2=50.0))
    assert not moments.axis_moments(heavy).rapid.within_peak


@settings(max_examples=30, deadline=None)
@given(mass=st.floats(1.0, 5000.0), accel=st.floats(0.01, 20.0))
def test_total_is_static_plus_dynamic_and_grows_with_mass(geared, mass, accel):
    ax = dataclasses.replace(geared, load=dataclasses.replace(
        geared.load, mass_kg=mass, rapid_accel_m_s2=accel))
    heavier = dataclasses.replace(ax, load=dataclasses.replace(ax.load, mass_kg=mass * 1.5))
    r, rh = moments.axis_moments(ax).rapid, moments.axis_moments(heavier).rapid
    assert r.total_nm == pytest.approx(r.static_nm + r.dynamic_nm, rel=1e-14)
    assert rh.static_nm > r.static_nm and rh.dynamic_nm > r.dynamic_nm


def test_to_dict_keys(geared):
    d = moments.axis_moments(geared).to_dict()
    for duty in ("rapid", "cutting"):
        assert {"static_nm", "dynamic_nm", "total_nm", "accel_rad_s2"} <= set(d[duty])
    assert {"screw_kgm2", "total_kgm2"} <= set(d["inertia"])
