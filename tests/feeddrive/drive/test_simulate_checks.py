"""What simulate() checks before it runs (issue #18's Python API items).

The stability check is the eigenvalues of the simulator's own linear loop
(feeddrive.drive.checks); its reference here is python-control: the poles of the sampled
closed loop built from the transfer functions (feeddrive.drive.model, ZOH by
``control.sample_system``), an independent construction of the same loop.
"""

import warnings

import numpy as np
import pytest

from feeddrive.drive.checks import loop_spectral_radius
from feeddrive.drive.model import discrete_open_loop, drive_model
from feeddrive.drive.simulate import DriveArrays, drives_from_machine, simulate
from feeddrive.errors import ComputationError, InputError
from feeddrive.machine.params import load_machine

TS = 1e-3


@pytest.mark.parametrize(("kp", "kd", "delay"), [(2730.7, 0.0, 0), (20480.0, 0.0, 0),
                                                 (20480.0, 30.0, 0), (2e5, 0.0, 0),
                                                 (2730.7, 0.0, 2), (1e9, 0.0, 0)])
@pytest.mark.parametrize("inertia", ["total", "motor"])
def test_spectral_radius_equals_python_control(kp, kd, delay, inertia):
    import control

    m = load_machine("mazak-stx48")
    model = drive_model(m, "x", kp=kp, kd=kd, sampled=True, delay_periods=delay,
                        inertia=inertia)
    poles = control.feedback(discrete_open_loop(model), 1).poles()
    expected = float(np.max(np.abs(poles)))
    d = drives_from_machine(m, axes=("x",), kp=kp, kd=kd, inertia=inertia)
    rho = float(loop_spectral_radius(d, ts_s=m.cnc.ts_s, delay=delay)[0, 0])
    assert rho == pytest.approx(expected, rel=1e-6)   # the same poles, two constructions


def test_absurd_gain_is_refused_not_simulated():
    # Kp 1e9: with saturation the loop only limit-cycles (it gave diverged=False and a
    # 3.6 mm "following error"); now a clear error, and no numpy warning on the way
    m = load_machine("mazak-stx48")
    d = drives_from_machine(m, axes=("x",), kp=1e9)
    t = np.arange(2000) * TS
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for ideal in (False, True):
            with pytest.raises(ComputationError, match=(
                    r"^simulation diverged: parameter set 0, axis x: its linear sampled-data "
                    r"loop is unstable \(largest closed-loop pole \|z\| = 1234 > 1")):
                simulate(d, 100 * t, ts_s=TS, ideal=ideal)
    ok = drives_from_machine(m, axes=("x",), kp=2730.7)
    res = simulate(DriveArrays.stack([ok, d]), 100 * t, ts_s=TS, on_diverge="mark")
    assert res.diverged.tolist() == [[False], [True]]
    assert res.diverged_at_s[1, 0] == 0.0 and not np.any(res.position_mm[1])
    assert np.isnan(res.metrics.max_following_error_um[1, 0])


def test_unknown_axis_or_bad_gain_in_a_mapping_is_refused():
    from feeddrive.cnc.gcode import parse_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.studies.program import simulate_program

    m = load_machine("mazak-stx48")
    plan = plan_program(parse_gcode("G21 G90\nM3 S1\nG1 X10 F1000\nM5\nM30\n", source="p"), m)
    ref = sample_plan(plan, ts_s=m.cnc.ts_s)
    with pytest.raises(InputError, match=r"^kp: no axis 'z' on MAZAK ST-X48 Mk II \(valid: x, y"):
        simulate_program(plan, ref, m, kp={"z": 1})
    with pytest.raises(InputError, match=r"^kd\['x'\]: expected a finite number, got nan"):
        drives_from_machine(m, axes=("x",), kd={"x": float("nan")})
    # keys in any case are the machine's axes
    upper = drives_from_machine(m, axes=("x", "y"), kp={"X": 3000.0, "Y": 4000.0})
    lower = drives_from_machine(m, axes=("x", "y"), kp={"x": 3000.0, "y": 4000.0})
    np.testing.assert_array_equal(upper.kp_v_per_m, lower.kp_v_per_m)


def test_absurd_preset_constants_give_no_numpy_warning():
    # R = 1e-300 put z = -1e297 into the series of the ZOH propagator (overflow warnings
    # from numpy's own lines); the series is now taken only where it is used
    from feeddrive.drive.plant import propagators

    m = load_machine("mazak-stx48", overrides=["axes.x.motor.r_ohm=1e-300"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        p = propagators(drives_from_machine(m, axes=("x",)), TS)
    assert np.all(np.isfinite(p.free))
