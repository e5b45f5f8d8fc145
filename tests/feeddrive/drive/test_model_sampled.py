"""The sampled position loop (feeddrive.drive.model, ``sampled=True``) against references
that do not use it: the closed-form zero-order-hold discretisation of K / (s (1 + tau s))
evaluated on the unit circle with numpy, and the step the simulator itself runs.

ZOH of G(s) = K / (s (1 + tau s)) with a = exp(-T/tau) (any control text, e.g. Franklin,
Powell, Workman, "Digital Control of Dynamic Systems", table of ZOH equivalents):
G(z) = K [(T - tau + tau a) z + (tau - (T + tau) a)] / ((z - 1)(z - a)).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from feeddrive.drive.drives import drives_from_machine
from feeddrive.drive.model import analyze, drive_model
from feeddrive.drive.simulate import simulate
from feeddrive.machine.params import load_machine


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


def zoh(z, k, tau, ts):
    a = math.exp(-ts / tau)
    return k * ((ts - tau + tau * a) * z + (tau - (ts + tau) * a)) / ((z - 1) * (z - a))


@pytest.mark.parametrize(("kp", "kd", "inertia"), [(20480, 0.0, "motor"),
                                                   (20480, 0.0, "total"),
                                                   (2730.7, 0.0, "total"),
                                                   (20480, 10.0, "motor")])
def test_margins_equal_the_closed_form_zoh_loop(machine, kp, kd, inertia):
    m = drive_model(machine, "x", kp=kp, kd=kd, sampled=True, inertia=inertia)
    a = analyze(m)
    ts = m.ts_s
    g = m.gains
    w = np.linspace(1e-3, math.pi / ts * (1 - 1e-9), 400_001)
    z = np.exp(1j * w * ts)
    loop = (g.kp_v_per_m + g.kd_v_per_m_s / ts * (1 - 1 / z)) * zoh(
        z, m.k1_rad_per_v_s * m.kg_m_per_rad, m.tau_s, ts)
    mag, ph = np.abs(loop), np.unwrap(np.angle(loop))
    kc = int(np.argmax(mag <= 1.0))  # the gain crossover
    pm = 180 + math.degrees(ph[kc])
    kpc = int(np.argmax(ph <= -math.pi))  # the first phase crossover
    gm = 1 / mag[kpc]
    assert a.phase_margin_deg == pytest.approx(pm, abs=0.01)
    assert a.gain_margin == pytest.approx(gm, rel=1e-3)
    assert a.gain_crossover_rad_s == pytest.approx(w[kc], rel=1e-3)


@pytest.mark.parametrize(("inertia", "pm", "gm"), [
    ("motor", 44.8, 6.47),   # the figures: the thesis's tau = 3.0 ms (overshoot 23.3 %)
    ("total", 32.8, 6.28)])  # the default, the total inertia Jt (overshoot 38.0 %)
def test_step_overshoot_equals_the_simulated_step(machine, inertia, pm, gm):
    a = analyze(drive_model(machine, "x", kp=20480, sampled=True, inertia=inertia))
    assert a.phase_margin_deg == pytest.approx(pm, abs=0.05)
    assert a.gain_margin == pytest.approx(gm, abs=0.005)
    drives = drives_from_machine(machine, axes=("x",), kp={"x": 20480}, inertia=inertia)
    step_mm = 0.01
    n = 400
    ref = np.full((1, 1, n), step_mm)
    ref[..., 0] = 0.0
    sim = simulate(drives, ref, ts_s=machine.cnc.ts_s, ideal=True)
    x = np.asarray(sim.position_mm).reshape(-1)[:n]
    overshoot = (x.max() - step_mm) / step_mm * 100
    assert a.overshoot_percent == pytest.approx(overshoot, abs=0.2)
    assert a.continuous["overshoot_percent"] < overshoot - 5  # the approximation misleads


def test_unstable_sampled_loop_is_reported_unstable(machine):
    # P only, motor inertia: the sampled loop goes unstable near Kv = 2117 1/s
    a = analyze(drive_model(machine, "x", kp=2_000_000, sampled=True, inertia="motor"))
    assert not a.stable
    assert a.continuous["stable"] is True  # the continuous second-order loop never is
