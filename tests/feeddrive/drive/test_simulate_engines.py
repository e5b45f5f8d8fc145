"""The three engines of feeddrive.drive.simulate against each other.

They are separate implementations of the same algorithm: feeddrive.drive.scalar_loop works
channel by channel in Python floats with fast paths and rebuilds current, acceleration and
extremes with numpy afterwards; feeddrive.simulate/stepper step all channels as numpy
arrays; feeddrive.drive.compiled_loop (numba, the default) takes every period in full, time
outer and channels inner. They perform the same IEEE operations, so they agree to
rounding (rtol 1e-9 allows for a different order of a few additions); the compiled and
the scalar engine are checked equal bit for bit.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.trajectory import trapezoidal
from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simulate import Nonlinearities, simulate
from feeddrive.errors import InputError

TS = 1e-3
C = dict(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18, kt_nm_per_a=0.6, ke_v_s_per_rad=0.2,
         j_kgm2=53.0884e-4, b_nm_s_per_rad=0.75e-4, kg_m_per_rad=0.01 / (2 * math.pi),
         imax_a=132.0, blu_m=4e-6, dac_bits=16, umax_v=10.0, kp_v_per_m=20480 * 10 / 2**15 * 250,
         coulomb_nm=0.07, preload_nm=0.5)
SIGNALS = ("position_mm", "velocity_mm_s", "current_a", "command_v", "acceleration_m_s2",
           "following_error_um")
METRICS = ("max_following_error_um", "overshoot_um", "settling_time_s",
           "final_positioning_error_um", "peak_current_a", "acceleration_min_m_s2",
           "acceleration_max_m_s2")


def back_and_forth():
    """+-30 mm moves with dwells (stiction, reversals, clamp on the accelerations)."""
    p = trapezoidal(30.0, feed_mm_min=24000, accel_mm_s2=3000, ts_s=TS, dwell_s=0.05)
    pos = np.concatenate([p.position_mm, 30.0 - p.position_mm, p.position_mm])
    t = np.arange(pos.size) * TS
    return np.stack([pos, 2 * np.sin(2 * np.pi * 3 * t)])


def assert_engines_agree(d, ref, **kw):
    a = simulate(d, ref, ts_s=TS, engine="vector", **kw)
    b = simulate(d, ref, ts_s=TS, engine="scalar", **kw)
    assert_same(a, b)
    c = simulate(d, ref, ts_s=TS, engine="compiled", **kw)
    assert_same(a, c)
    for name in SIGNALS:
        np.testing.assert_array_equal(getattr(c, name), getattr(b, name), err_msg=name)
    assert c.to_dict() == b.to_dict()
    return a


def assert_same(a, b):
    for name in SIGNALS:
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), rtol=1e-9, atol=1e-12,
                                   err_msg=name)
    for name in METRICS:
        np.testing.assert_allclose(getattr(b.metrics, name), getattr(a.metrics, name),
                                   rtol=1e-9, atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(b.metrics.current_limit_reached,
                                  a.metrics.current_limit_reached)
    np.testing.assert_array_equal(b.diverged, a.diverged)
    np.testing.assert_array_equal(b.diverged_at_s, a.diverged_at_s)


@pytest.mark.parametrize("substeps", [1, 3])
@pytest.mark.parametrize("nonlinear", [
    Nonlinearities(),
    Nonlinearities(friction=False),
    Nonlinearities(current_limit=False),
    Nonlinearities(encoder_quantisation=False, dac_quantisation=False),
    Nonlinearities(dac_quantisation=False),
], ids=["all", "no-friction", "no-clamp", "no-quantisation", "saturation-only"])
def test_engines_agree_on_every_path(nonlinear, substeps):
    # a low current limit (the clamp engages on every acceleration) and a strong preload
    # (the shaft sticks at each dwell) exercise every branch of the scalar loop
    d = DriveArrays.from_constants(axes=("x", "y"), **{**C, "imax_a": [[6.0, 20.0]],
                                                       "preload_nm": [[1.5, 0.5]]})
    a = assert_engines_agree(d, back_and_forth(), nonlinear=nonlinear, substeps=substeps)
    assert a.metrics.current_limit_reached[0, 0] == nonlinear.current_limit


def test_engines_agree_with_kd_kff_and_delay():
    d = DriveArrays.from_constants(**{**C, "kd_v_s_per_m": 1.0, "kff_v_s_per_m": 5.0})
    assert_engines_agree(d, back_and_forth()[0], delay_samples=2)


def test_engines_agree_on_a_marked_divergence():
    # set 1 has a negative gain (positive feedback): it diverges, set 0 does not; the
    # scalar engine stops a diverged channel early but reports the same
    kp = C["kp_v_per_m"]
    d = DriveArrays.from_constants(**{**C, "kp_v_per_m": [[kp], [-kp]]})
    a = assert_engines_agree(d, back_and_forth()[0], on_diverge="mark", ideal=True)
    assert a.diverged.tolist() == [[False], [True]]
    assert np.all(a.position_mm[1, 0, a.t_s >= a.diverged_at_s[1, 0]] == 0.0)


def test_compiled_engine_on_a_batch_with_a_reference_per_set():
    # (B, A, K) references and per-set gains: channel c of the compiled loop must read
    # set c // A, axis c % A; each set equals its own single run (scalar engine)
    kp = C["kp_v_per_m"]
    kps = [[kp, kp / 2], [kp / 3, kp / 4], [kp / 5, kp]]
    imaxs = [[6.0, 20.0], [20.0, 6.0], [132.0, 10.0]]
    d = DriveArrays.from_constants(axes=("x", "y"), **{**C, "kp_v_per_m": kps,
                                                       "imax_a": imaxs})
    base = back_and_forth()
    ref = np.stack([base, base[::-1] * 0.5, 0.25 * base])
    res = simulate(d, ref, ts_s=TS, delay_samples=1)
    assert res.position_mm.shape == (3, 2, base.shape[1])
    for b in range(3):
        one = DriveArrays.from_constants(axes=("x", "y"), **{**C, "kp_v_per_m": [kps[b]],
                                                             "imax_a": [imaxs[b]]})
        single = simulate(one, ref[b], ts_s=TS, delay_samples=1, engine="scalar")
        for name in SIGNALS:
            np.testing.assert_array_equal(getattr(res, name)[b], getattr(single, name)[0],
                                          err_msg=f"set {b}: {name}")


def test_compiled_engine_refuses_inductance():
    d = DriveArrays.from_constants(**{**C, "l_h": 1e-4})
    with pytest.raises(InputError, match="^engine: 'compiled' needs l_h = 0"):
        simulate(d, back_and_forth()[0], ts_s=TS, engine="compiled")
    # "auto" takes the vector engine for L > 0
    assert simulate(d, back_and_forth()[0][:50], ts_s=TS).position_mm.shape == (1, 1, 50)


@settings(max_examples=40, deadline=None)
@given(kp_scale=st.floats(0.05, 3.0), kd=st.floats(0.0, 3.0), kff=st.floats(0.0, 50.0),
       imax=st.floats(2.0, 150.0), preload=st.floats(0.0, 3.0), j_scale=st.floats(0.2, 5.0),
       delay=st.integers(0, 3), substeps=st.integers(1, 5),
       flags=st.tuples(*[st.booleans()] * 5), amp=st.floats(0.5, 40.0))
def test_compiled_and_scalar_engines_equal_bit_for_bit(kp_scale, kd, kff, imax, preload,
                                                       j_scale, delay, substeps, flags, amp):
    # random drives, gains, nonlinearities and references: the compiled loop and the
    # pure-Python one perform the same IEEE operations (divergent runs included)
    d = DriveArrays.from_constants(axes=("x", "y"), **{
        **C, "kp_v_per_m": C["kp_v_per_m"] * kp_scale, "kd_v_s_per_m": kd,
        "kff_v_s_per_m": kff, "imax_a": [[imax, 2 * imax]], "preload_nm": [[preload, 0.5]],
        "j_kgm2": C["j_kgm2"] * j_scale})
    t = np.arange(400) * TS
    ref = np.stack([amp * np.sin(2 * np.pi * 2 * t), amp * (1 - np.cos(2 * np.pi * 3 * t))])
    nl = Nonlinearities(**dict(zip(("encoder_quantisation", "dac_quantisation",
                                    "dac_saturation", "current_limit", "friction"), flags,
                                   strict=True)))
    kw = dict(ts_s=TS, nonlinear=nl, substeps=substeps, delay_samples=delay,
              on_diverge="mark")
    a = simulate(d, ref, engine="scalar", **kw)
    b = simulate(d, ref, engine="compiled", **kw)
    for name in SIGNALS:
        np.testing.assert_array_equal(getattr(b, name), getattr(a, name), err_msg=name)
    np.testing.assert_array_equal(b.diverged, a.diverged)
    np.testing.assert_array_equal(b.metrics.current_limit_reached,
                                  a.metrics.current_limit_reached)
    for name in METRICS:
        np.testing.assert_array_equal(getattr(b.metrics, name), getattr(a.metrics, name),
                                      err_msg=name)


# ------------------------------------------------------------------ the engine of a short run

def _program_run(monkeypatch, *, short: bool):
    from feeddrive.cnc.gcode import read_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.drive import simulate as sim_module
    from feeddrive.machine.params import load_machine
    from feeddrive.studies.program import simulate_program
    from metro.resources import data_path

    chosen = []
    real = sim_module._Setup.__init__

    def spy(self, *args, **kwargs):
        real(self, *args, **kwargs)
        chosen.append(self.engine)

    monkeypatch.setattr(sim_module._Setup, "__init__", spy)
    if short:
        monkeypatch.setattr(sim_module, "_numba_loaded", lambda: False)
    else:
        monkeypatch.setattr(sim_module, "SCALAR_WORK", 0)
    machine = load_machine("mazak-stx48")
    plan = plan_program(read_gcode(data_path("samples/testpart1.nc")), machine)
    run = simulate_program(plan, sample_plan(plan, ts_s=machine.cnc.ts_s), machine, kp=2730.7)
    return chosen, run


def test_a_short_program_runs_in_the_python_engine_and_equals_the_compiled_one(monkeypatch):
    # the choice (SCALAR_WORK) saves numba's start-up on short runs; it changes no number
    with pytest.MonkeyPatch.context() as m:
        chosen_short, short = _program_run(m, short=True)
    with pytest.MonkeyPatch.context() as m:
        chosen_long, long = _program_run(m, short=False)
    assert set(chosen_short) == {"scalar"} and set(chosen_long) == {"compiled"}
    for name in ("x_mm", "y_mm", "following_error_um", "current_a", "contour_error_um"):
        np.testing.assert_array_equal(getattr(short, name), getattr(long, name), err_msg=name)


def test_the_cli_simulates_a_short_program_without_loading_numba(tmp_path):
    import subprocess
    import sys

    prog = tmp_path / "tiny.nc"
    prog.write_text("G21 G90 F1000 M3 S1\nG1 X10\nG1 Y5\nM2\n")
    code = ("import sys\nfrom feeddrive.cli import main\n"
            f"sys.argv = ['feeddrive', 'simulate', 'program', {str(prog)!r}]\n"
            "try:\n    main()\nexcept SystemExit as exc:\n    assert exc.code in (0, None), exc\n"
            "print('numba loaded:', 'numba' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, check=True).stdout
    assert out.strip().endswith("numba loaded: False"), out
