"""The contour error at a look-ahead corner: the lag of a decelerating type-1 loop.

A planner that slows to the junction speed v_c decelerates at a up to the corner and
accelerates from it. A first-order lag x' = Kv (r - x) under a reference whose speed falls
at a lags by ``e = (v + a / Kv) / Kv``, not v / Kv: it follows the speed it had 1/Kv
earlier. So at a 90 degree corner (X stops at v_c, Y starts at v_c and accelerates), with
s = Kv t, V = v_c / Kv, A = a / Kv^2:

    e_x(s) = (V + A) e^-s                                   (X: distance to leg 2)
    y(s)   = V s + A s^2 / 2 - (V - A)(1 - e^-s) - A s       (Y: distance to leg 1)

and the contour error min(e_x, y) peaks where they meet: ``E = (V + A) e^-s*`` with
``2 A e^-s = V (s - 1) + A (s^2/2 - s + 1)``. With A = 0 it is the constant-speed corner
v / (e Kv) (s* = 1). This is why the corner error "at the corner speed" exceeded v_c / Kv
(~2.4x in session 3's try): the a / Kv^2 term, 131 µm at a = 0.25 m/s^2, Kv = 43.67 1/s,
dominates the v_c / Kv = 57 µm of a grbl junction at 2.5 mm/s.
"""

import dataclasses
import math

import numpy as np
import pytest

from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import plan_program
from feeddrive.cnc.reference import sample_plan
from feeddrive.drive.simulate import drives_from_machine, simulate
from feeddrive.machine.params import load_machine
from feeddrive.machine.program_setup import CornerModel
from feeddrive.studies.program import simulate_program

CORNER = "G21 G90 G64\nM3 S100\nG1 X60 Y0 F10000\nG1 X60 Y60\nM5\nM30\n"


def corner_error_mm(vc: float, a: float, kv: float) -> float:
    """The closed form above (bisection on s in (0, 50); the root is unique)."""
    v, acc = vc / kv, a / kv**2

    def gap(s: float) -> float:   # e_x - y, decreasing in s
        return (v + acc) * math.exp(-s) - (v * s + acc * s * s / 2
                                           - (v - acc) * (1 - math.exp(-s)) - acc * s)

    lo, hi = 1e-12, 50.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) > 0 else (lo, mid)
    return (v + acc) * math.exp(-lo)


def test_closed_form_limits():
    # a = 0: the constant-speed corner v / (e Kv); v = 0: A (1 + s) e^-s ... bounded by A
    assert corner_error_mm(10.0, 0.0, 40.0) == pytest.approx(10.0 / (math.e * 40.0), rel=1e-12)
    assert corner_error_mm(1e-9, 250.0, 40.0) < 250.0 / 40.0**2


@pytest.mark.parametrize("model", ["junction-deviation", "angle"])
def test_corner_error_of_a_first_order_loop_equals_the_closed_form(model):
    # the first-order limit of the loop: rotor inertia ~0 (tau -> 0), Ts = 10 us, the
    # linear model; the reference from the planner (decelerate to v_c, accelerate after)
    m = load_machine("mazak-stx48", overrides=[
        "cnc.ts_s=1e-5", "axes.x.motor.j_kgm2=1e-9", "axes.y.motor.j_kgm2=1e-9"])
    m = dataclasses.replace(m, lookahead=CornerModel(model=model))
    plan = plan_program(parse_gcode(CORNER, source="corner.nc"), m)
    ref = sample_plan(plan, ts_s=m.cnc.ts_s)
    d = drives_from_machine(m, axes=("x", "y"), inertia="motor")
    kv = float(d.kv_per_s[0, 0])
    res = simulate(d, np.stack([ref.x_mm, ref.y_mm]), ts_s=m.cnc.ts_s, ideal=True,
                   velocity_mm_s=np.stack([ref.vx_mm_s, ref.vy_mm_s]))
    x, y = res.position_mm[0]
    inside = (x < 60.0) & (y > 0.0)
    err = float(np.max(np.where(inside, np.minimum(60.0 - x, y), 0.0)))
    k = int(np.argmin(np.hypot(ref.x_mm - 60.0, ref.y_mm)))
    vc = float(np.hypot(ref.vx_mm_s[k - 1], ref.vy_mm_s[k - 1]))     # speed into the corner
    a = m.axis("x").load.cutting_accel_m_s2 * 1000.0
    closed = corner_error_mm(vc, a, kv)
    # 0.5 %: tau = 1e-9 kg m^2 gives a speed-loop lag of microseconds, Ts = 10 us
    assert err == pytest.approx(closed, rel=5e-3)
    assert err > 1.4 * vc / (math.e * kv)   # v / (e Kv) falls short by 43 % (angle), 2.7x (grbl)
    # the X lag at the corner: (v_c + a / Kv) / Kv, the bound of the corner error
    assert ref.x_mm[k] - x[k] == pytest.approx((vc + a / kv) / kv, rel=5e-3)
    assert err < (vc + a / kv) / kv


def laserweb_like() -> str:
    """2600 segments of 0.2-0.8 mm turning 10-120 degrees at F10000 (an engraving)."""
    rng = np.random.default_rng(1234)
    n = 2600
    length = rng.uniform(0.2, 0.8, n)
    heading = np.cumsum(rng.choice([-1, 1], n) * np.radians(rng.uniform(10, 120, n)))
    x, y = np.cumsum(length * np.cos(heading)), np.cumsum(length * np.sin(heading))
    return "\n".join(["G21 G90 G64", "M3 S100", "G1 F10000"]
                     + [f"G1 X{a:.4f} Y{b:.4f}" for a, b in zip(x, y, strict=True)]
                     + ["M5", "M30"]) + "\n"


def test_laserweb_type_program_is_bounded_by_the_lag_at_the_corner_speed():
    # the preset's nonlinear loop (friction, quantisation, clamp), grbl junction deviation:
    # each sample's contour error is at most the lag (v + a / Kv) / Kv of the fastest cut
    # sample within the last 5 / Kv (the lag forgets the older speeds as e^-Kv t) plus the
    # friction dead band of the P loop (friction moment / (Kp Kc K1 ...) as a position,
    # here < 40 µm: the band stated in the simulate guide); the peak current stays in the
    # drive's rating. With the feed kept through every vertex (`keep`) it is far beyond.
    text = laserweb_like()
    out = {}
    for model in ("junction-deviation", "keep"):
        m = load_machine("mazak-stx48")
        m = dataclasses.replace(m, lookahead=CornerModel(model=model))
        plan = plan_program(parse_gcode(text, source="lw.nc"), m)
        ref = sample_plan(plan, ts_s=m.cnc.ts_s)
        sim = simulate_program(plan, ref, m)
        kv = min(sim.kv_per_s)
        a = m.axis("x").load.cutting_accel_m_s2 * 1000.0
        speed = np.hypot(ref.vx_mm_s, ref.vy_mm_s)
        n = int(5.0 / kv / m.cnc.ts_s)
        recent = np.array([speed[max(0, k - n):k + 1].max() for k in range(speed.size)])
        bound_um = (recent + a / kv) / kv * 1000.0 + 40.0
        cut = sim.cutting
        out[model] = (np.abs(sim.contour_error_um[cut]), bound_um[cut], sim)
    err, bound, sim = out["junction-deviation"]
    assert np.all(err <= bound)
    imax = load_machine("mazak-stx48").axis("x").motor.max_current_a
    peak = sim.summary()["peak_current_a"]
    assert max(peak.values()) < 0.5 * imax          # well inside the clamp (132 A)
    err_keep = out["keep"][0]
    assert err_keep.max() > 5 * err.max()
