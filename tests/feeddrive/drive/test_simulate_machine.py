"""Wiring of the presets to the simulator, and the result's plots."""

import math

import numpy as np
import pytest

from feeddrive.drive.drives import drives_from_machine
from feeddrive.drive.simulate import simulate
from feeddrive.errors import InputError
from feeddrive.machine import derived, moments
from feeddrive.machine.params import load_machine
from feeddrive.plot.sim import plot_overview, plot_signal


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


def test_drive_constants_from_the_preset(machine):
    d = drives_from_machine(machine, axes=("x", "y"), kp=20480)
    assert d.axes == ("x", "y") and d.ka.shape == (1, 2)
    assert d.j_kgm2[0, 0] == pytest.approx(53.0884e-4, abs=1e-8)  # Jt, eq. 4.15
    assert d.ka[0, 0] == pytest.approx(8.557, abs=1e-3)  # eq. 4.3 (printed truncated: 8.5576)
    # friction: mu m g p / (2 pi eta) + Mpr, the velocity-independent part of 4.11
    mu_mg = 0.01 * 400 * moments.G_M_S2 * 0.01 / (2 * math.pi * 0.9)
    assert d.coulomb_nm[0, 0] == pytest.approx(mu_mg, rel=1e-12)
    assert d.friction_nm[0, 0] == pytest.approx(mu_mg + 0.5, rel=1e-12)
    # the simulator's Kv equals the derived-constants module's (same Kp, K1, Kg, Kc)
    c = derived.axis_constants(machine, "x", kp=20480)
    assert d.kv_per_s[0, 0] == pytest.approx(c.kv_per_s, rel=1e-12)
    assert d.blu_m[0, 0] == pytest.approx(4e-6, rel=1e-12)
    assert d.tau_s[0, 0] == pytest.approx(c.tau_s, rel=1e-12)  # one default inertia: total
    # the thesis's tau uses the motor's J (3.0 ms); with Jt it doubles
    dm = drives_from_machine(machine, axes="x", inertia="motor")
    cm = derived.axis_constants(machine, "x", kp=20480, inertia="motor")
    assert dm.tau_s[0, 0] == pytest.approx(cm.tau_s, rel=1e-12)
    assert d.tau_s[0, 0] / dm.tau_s[0, 0] == pytest.approx(53.0884e-4 / 0.26e-2, rel=1e-4)


def test_per_axis_gains_and_bad_options(machine):
    d = drives_from_machine(machine, axes=("x", "y"), kp={"x": 2730.7, "y": 4096.05})
    assert d.kp_v_per_m[0, 1] / d.kp_v_per_m[0, 0] == pytest.approx(4096.05 / 2730.7)
    with pytest.raises(InputError, match="^duty: expected one of rapid, cutting"):
        drives_from_machine(machine, duty="idle")
    with pytest.raises(InputError, match="^inertia: expected one of total, motor"):
        drives_from_machine(machine, inertia="rotor")


def test_plots_draw_the_signals(machine):
    d = drives_from_machine(machine, axes=("x", "y"))
    t = np.arange(300) * machine.cnc.ts_s
    res = simulate(d, np.stack([20 * t, -10 * t]), ts_s=machine.cnc.ts_s)
    ax = plot_signal(res, "position", axis="y")
    ref_line, out_line = ax.get_lines()
    np.testing.assert_array_equal(ref_line.get_ydata(), res.reference_mm[0, 1])
    np.testing.assert_array_equal(out_line.get_ydata(), res.position_mm[0, 1])
    assert ax.get_ylabel() == "table position [mm]"
    ax2 = res.plot("current", axis="x")
    np.testing.assert_array_equal(ax2.get_lines()[0].get_ydata(), res.current_a[0, 0])
    axes = plot_overview(res, axis="x")
    assert len(axes) == 6 and axes[-1].get_xlabel() == "time [s]"
    with pytest.raises(InputError, match="^signal: expected one of reference, position"):
        plot_signal(res, "torque")
    with pytest.raises(InputError, match="^axis: expected one of x, y, got 'z'"):
        res.signal("position", axis="z")
