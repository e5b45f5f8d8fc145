"""A run cut into time chunks equals the run in one piece, bit for bit.

feeddrive.drive.stream.simulate_chunks carries the loop state (position, speed, stiction,
last error, delay line, divergence bookkeeping) from one chunk to the next, and the
divergence check runs on the global period index; so however the run is cut, every
signal of the concatenated chunks is the one-piece signal exactly (assert_array_equal,
no tolerance), for each of the three engines, and the whole-run extremes are the max/min
over the chunks. ``simulate(progress=True)`` runs in chunks internally: the same result.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.trajectory import trapezoidal
from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simulate import Nonlinearities, simulate
from feeddrive.drive.stream import simulate_chunks
from feeddrive.errors import ComputationError, InputError

TS = 1e-3
C = dict(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18, kt_nm_per_a=0.6, ke_v_s_per_rad=0.2,
         j_kgm2=53.0884e-4, b_nm_s_per_rad=0.75e-4, kg_m_per_rad=0.01 / (2 * math.pi),
         imax_a=132.0, blu_m=4e-6, dac_bits=16, umax_v=10.0, kp_v_per_m=20480 * 10 / 2**15 * 250,
         coulomb_nm=0.07, preload_nm=0.5)
SIGNALS = ("reference_mm", "position_mm", "following_error_um", "velocity_mm_s",
           "reference_velocity_mm_s", "acceleration_m_s2", "current_a", "command_v")


def reference():
    """+-30 mm moves with dwells (stiction, reversals, the clamp on X) and a sine on Y."""
    p = trapezoidal(30.0, feed_mm_min=24000, accel_mm_s2=3000, ts_s=TS, dwell_s=0.5)
    pos = np.concatenate([p.position_mm, 30.0 - p.position_mm] * 3 + [p.position_mm])
    vel = np.concatenate([p.velocity_mm_s, -p.velocity_mm_s] * 3 + [p.velocity_mm_s])
    t = np.arange(pos.size) * TS
    w = 2 * np.pi * 3
    return np.stack([pos, 2 * np.sin(w * t)]), np.stack([vel, 2 * w * np.cos(w * t)])


def drives():
    """Two sets x two axes: a low current limit on one, kd, kff (every branch)."""
    return DriveArrays.from_constants(axes=("x", "y"), **{
        **C, "imax_a": [[6.0, 20.0], [132.0, 8.0]], "kd_v_s_per_m": [[0.0, 0.0], [1.0, 0.5]],
        "kff_v_s_per_m": [[0.0, 5.0], [3.0, 0.0]]})


def chunked(d, ref, vel, cuts, **kw):
    cuts = [0, *sorted(set(cuts)), ref.shape[-1]]
    parts = [(ref[..., a:b], vel[..., a:b]) for a, b in zip(cuts, cuts[1:], strict=False)
             if b > a]
    span = ref.max(axis=-1) - ref.min(axis=-1)
    return list(simulate_chunks(d, parts, ts_s=TS, span_mm=span, **kw))


def assert_equal_runs(whole, parts):
    for name in SIGNALS:
        joined = np.concatenate([np.broadcast_to(getattr(p, name), p.position_mm.shape)
                                 for p in parts], axis=-1)
        np.testing.assert_array_equal(
            joined, np.broadcast_to(getattr(whole, name), whole.position_mm.shape),
            err_msg=name)
    np.testing.assert_array_equal(np.concatenate([p.t_s for p in parts]), whole.t_s)
    m = whole.metrics
    np.testing.assert_array_equal(
        np.max([p.metrics.peak_current_a for p in parts], axis=0), m.peak_current_a)
    np.testing.assert_array_equal(
        np.min([p.metrics.acceleration_min_m_s2 for p in parts], axis=0),
        m.acceleration_min_m_s2)
    np.testing.assert_array_equal(
        np.max([p.metrics.acceleration_max_m_s2 for p in parts], axis=0),
        m.acceleration_max_m_s2)
    np.testing.assert_array_equal(
        np.any([p.metrics.current_limit_reached for p in parts], axis=0),
        m.current_limit_reached)


@pytest.mark.parametrize("engine", ["compiled", "scalar", "vector"])
@pytest.mark.parametrize("delay", [0, 2])
def test_chunked_run_equals_the_whole_run(engine, delay):
    ref, vel = reference()
    d = drives()
    whole = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, engine=engine, delay_samples=delay)
    assert whole.metrics.current_limit_reached.any()      # the clamp acted somewhere
    # cuts off the 16-period check grid, a 1-sample chunk, a cut inside a clamp
    parts = chunked(d, ref, vel, [1, 2, 17, 100, 101, 1234, 2047, ref.shape[-1] - 1],
                    engine=engine, delay_samples=delay)
    assert len(parts) == 9
    assert_equal_runs(whole, parts)


@settings(max_examples=25, deadline=None)
@given(cuts=st.lists(st.integers(1, 3000), max_size=6),
       nonlinear=st.sampled_from([Nonlinearities(), Nonlinearities.none(),
                                  Nonlinearities(friction=False)]),
       substeps=st.integers(1, 4), delay=st.integers(0, 3))
def test_any_cut_points_give_the_same_run(cuts, nonlinear, substeps, delay):
    ref, vel = reference()
    ref, vel = ref[:, :3001], vel[:, :3001]
    d = drives()
    kw = dict(nonlinear=nonlinear, substeps=substeps, delay_samples=delay)
    whole = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, **kw)
    assert_equal_runs(whole, chunked(d, ref, vel, cuts, **kw))


@settings(max_examples=10, deadline=None)
@given(cuts=st.lists(st.integers(1, 800), max_size=4))
def test_any_cut_points_scalar_engine(cuts):
    ref, vel = reference()
    ref, vel = ref[:, :801], vel[:, :801]
    d = drives()
    whole = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, engine="scalar", delay_samples=1)
    assert_equal_runs(whole, chunked(d, ref, vel, cuts, engine="scalar", delay_samples=1))


def test_progress_bar_run_is_the_same_run(capsys):
    ref, vel = reference()
    d = drives()
    a = simulate(d, ref, velocity_mm_s=vel, ts_s=TS)
    b = simulate(d, ref, velocity_mm_s=vel, ts_s=TS, progress=True)
    assert ref.shape[-1] > 4096                      # so the bar ran in chunks
    assert "step" in capsys.readouterr().err         # tqdm's bar, on stderr
    assert_equal_runs(a, [b])


def test_default_span_is_the_running_span():
    # without span_mm the bound grows with the reference seen so far: the same run
    ref, vel = reference()
    d = drives()
    whole = simulate(d, ref, velocity_mm_s=vel, ts_s=TS)
    parts = list(simulate_chunks(d, [(ref[:, :500], vel[:, :500]),
                                     (ref[:, 500:], vel[:, 500:])], ts_s=TS))
    assert_equal_runs(whole, parts)


def test_chunked_run_checks_its_input():
    ref, vel = reference()
    d = drives()
    with pytest.raises(InputError, match="^chunks: expected at least one chunk"):
        list(simulate_chunks(d, [], ts_s=TS))
    with pytest.raises(InputError, match=r"^chunks: expected \(reference_mm, velocity_mm_s\)"):
        list(simulate_chunks(d, [5.0], ts_s=TS))
    with pytest.raises(InputError, match="^velocity_mm_s: expected the shape"):
        list(simulate_chunks(d, [(ref[:, :10], vel[:, :9])], ts_s=TS))
    with pytest.raises(InputError, match="^span_mm: expected finite values"):
        list(simulate_chunks(d, [(ref, vel)], ts_s=TS, span_mm=-1.0))
    bad = DriveArrays.from_constants(**{**C, "kp_v_per_m": -C["kp_v_per_m"]})
    with pytest.raises(ComputationError, match="^simulation diverged: parameter set 0, axis x"):
        list(simulate_chunks(bad, [(ref[0], vel[0])], ts_s=TS))


@pytest.fixture(scope="module")
def program_run():
    from feeddrive.cnc.gcode import parse_gcode
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.machine.params import load_machine
    from metro.resources import data_path

    machine = load_machine("mazak-stx48")
    plan = plan_program(parse_gcode(data_path("samples/testpart1.nc").read_text(),
                                    source="testpart1.nc"), machine)
    return plan, sample_plan(plan, ts_s=machine.cnc.ts_s), machine


@pytest.mark.parametrize("split", ["auto", "none"])
def test_program_in_chunks_equals_the_program_in_one_chunk(program_run, split, capsys):
    from feeddrive.studies.program import simulate_program

    plan, ref, machine = program_run
    runs = [simulate_program(plan, ref, machine, split=split, chunk_samples=c, progress=p)
            for c, p in ((10**8, False), (None, False), (997, True))]
    assert runs[0].n_pieces == runs[2].n_pieces and (split == "none") == (runs[0].n_pieces == 1)
    assert "step" in capsys.readouterr().err          # the 997-period run showed its bar
    for other in runs[1:]:
        for name in ("x_mm", "y_mm", "following_error_um", "current_a", "contour_error_um",
                     "contour_element"):
            np.testing.assert_array_equal(getattr(other, name), getattr(runs[0], name),
                                          err_msg=name)
    with pytest.raises(InputError, match="^chunk_samples: expected an integer >= 1, got 0"):
        simulate_program(plan, ref, machine, chunk_samples=0)
