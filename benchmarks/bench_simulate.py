"""Benchmark: feeddrive.drive.simulate against python-control on the same closed loop.

Baselines, measured in this process on the same reference (6 s at Ts = 1 ms, X axis of
the mazak-stx48 preset, Kp = 2730.7 bit/mm, back-and-forth 200 mm rapid moves):

Ours runs in its default engine (the loop compiled by numba, feeddrive.drive.compiled_loop);
its pure-Python and numpy engines are timed too, and the first call of the process
(loading numba's cached machine code) is printed apart.

1. nonlinear: ``control.input_output_response`` of a continuous NonlinearIOSystem (P +
   velocity feed-forward, DAC saturation, current clamp, Coulomb friction smoothed as
   tanh(w / 0.01 rad/s) so that the ODE solver can integrate it) against our
   sampled-data simulation with every nonlinearity on;
2. linear: ``control.forced_response`` of the ZOH-discretised closed loop against ours
   with ``ideal=True``;
3. batch: 1000 parameter sets (random Kp, Kd and inertia) x 2 axes x 6 s in one call;
   throughput in axis-steps per second.

Every time is the best (minimum) of several repeats (``--repeat``, ``--repeat-slow``) so
that the load of a shared machine does not dominate.

Run: ``python benchmarks/bench_simulate.py [--sets 1000] [--repeat 7] [--repeat-slow 3]
[--skip-iosys]``.
"""

from __future__ import annotations

import argparse
import time

import control
import numpy as np

from feeddrive.cnc.trajectory import trapezoidal
from feeddrive.drive.drives import drives_from_machine
from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simulate import simulate
from feeddrive.machine.params import load_machine

TS = 1e-3
DURATION = 6.0


def reference(ax) -> tuple[np.ndarray, np.ndarray]:
    """Back-and-forth 200 mm rapid moves filling 6 s (mm, mm/s)."""
    p = trapezoidal(200.0, feed_mm_min=ax.load.rapid_feed_mm_min,
                    accel_mm_s2=ax.load.rapid_accel_m_s2 * 1000, ts_s=TS, dwell_s=0.2)
    k = int(round(DURATION / TS))
    pos, vel, sign, base = [], [], 1.0, 0.0
    while sum(len(a) for a in pos) < k:
        pos.append(base + sign * p.position_mm)
        vel.append(sign * p.velocity_mm_s)
        base += sign * 200.0
        sign = -sign
    return np.concatenate(pos)[:k], np.concatenate(vel)[:k]


def iosys_closed_loop(d: DriveArrays):
    """Continuous nonlinear closed loop for control.input_output_response."""
    c = {n: float(getattr(d, n)[0, 0]) for n in (
        "ka", "kth_v_s_per_rad", "r_ohm", "kt_nm_per_a", "ke_v_s_per_rad", "j_kgm2",
        "b_nm_s_per_rad", "kg_m_per_rad", "imax_a", "umax_v", "kp_v_per_m", "kff_v_s_per_m")}
    tf = float(d.friction_nm[0, 0])

    def updfcn(t, x, u, params):
        pos, w = x
        r, v = u
        cmd = np.clip(c["kp_v_per_m"] * (r - pos) + c["kff_v_s_per_m"] * v, -c["umax_v"],
                      c["umax_v"])
        i = (c["ka"] * (cmd - c["kth_v_s_per_rad"] * w) - c["ke_v_s_per_rad"] * w) / c["r_ohm"]
        i = np.clip(i, -c["imax_a"], c["imax_a"])
        torque = c["kt_nm_per_a"] * i - c["b_nm_s_per_rad"] * w - tf * np.tanh(w / 0.01)
        return [c["kg_m_per_rad"] * w, torque / c["j_kgm2"]]

    return control.nlsys(updfcn, lambda t, x, u, params: x[0], states=2, inputs=2, outputs=1,
                         name="feeddrive")


CPU = {}


def timed(fn, repeat: int = 1):
    """Best (minimum) wall time of ``repeat`` runs, so that machine load does not dominate;
    the CPU time of that run goes to ``CPU["last"]``."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall = time.perf_counter() - t0
        if wall < best:
            best, CPU["last"] = wall, time.process_time() - c0
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=7, help="repeats of the fast runs (best of)")
    ap.add_argument("--repeat-slow", type=int, default=3,
                    help="repeats of input_output_response and of the batch (best of)")
    ap.add_argument("--skip-iosys", action="store_true")
    args = ap.parse_args()
    rep, rep_slow = max(1, args.repeat), max(1, args.repeat_slow)

    m = load_machine("mazak-stx48")
    ax = m.axis("x")
    r_mm, v_mm_s = reference(ax)
    t = np.arange(r_mm.size) * TS
    d = drives_from_machine(m, axes=("x",), kp=2730.7)
    steps = r_mm.size
    print(f"reference: {steps} steps of {TS * 1e3:g} ms ({DURATION:g} s), X axis, Kp = 2730.7; "
          f"times are the best of {rep} runs ({rep_slow} for the slow ones)")

    # 1. nonlinear
    t0 = time.perf_counter()
    simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS)
    t_first = time.perf_counter() - t0
    print(f"first call in this process:           {t_first * 1e3:9.1f} ms (numba loads the "
          "cached machine code; ~3 s once, when it compiles)")
    t_ours, res = timed(lambda: simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS), repeat=rep)
    print(f"ours, nonlinear (4 sub-steps):        {t_ours * 1e3:9.1f} ms "
          f"(default engine: compiled), {steps / t_ours:.3g} axis-steps/s")
    t_ours1, _ = timed(lambda: simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS, substeps=1),
                       repeat=rep)
    print(f"ours, nonlinear (1 sub-step):         {t_ours1 * 1e3:9.1f} ms")
    t_py, _ = timed(lambda: simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS, engine="scalar"),
                    repeat=rep)
    print(f"ours, nonlinear, engine='scalar':     {t_py * 1e3:9.1f} ms (pure Python)")
    t_vec, _ = timed(lambda: simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS, engine="vector"),
                     repeat=max(1, rep // 2))
    print(f"ours, nonlinear, engine='vector':     {t_vec * 1e3:9.1f} ms (numpy over channels)")
    if not args.skip_iosys:
        sys_ = iosys_closed_loop(d)
        u = np.vstack([r_mm / 1000, v_mm_s / 1000])
        t_io, resp = timed(lambda: control.input_output_response(
            sys_, t, u, X0=[r_mm[0] / 1000, 0.0], solve_ivp_method="RK45"), repeat=rep_slow)
        print(f"python-control input_output_response: {t_io * 1e3:9.1f} ms"
              f"   -> ours is {t_io / t_ours:7.1f}x faster (aim: 100x); "
              f"pure Python {t_io / t_py:.1f}x")
        dev = np.max(np.abs(resp.outputs * 1000 - res.position_mm[0, 0])) * 1000
        print(f"   same loop (P gain, feed-forward term, DAC saturation, current clamp, "
              f"friction), same {DURATION:g} s reference;\n   differences: the iosys model is "
              "continuous (no 1 ms sampling/ZOH, no encoder or DAC quantisation), its "
              "friction\n   is smoothed as tanh(w / 0.01 rad/s) (no stiction), RK45 with "
              f"default tolerances; max position difference {dev:.1f} um")

    # 2. linear
    t_lin, res_lin = timed(lambda: simulate(d, r_mm, velocity_mm_s=v_mm_s, ts_s=TS,
                                            ideal=True), repeat=rep)
    c = {n: float(getattr(d, n)[0, 0]) for n in ("ka", "kth_v_s_per_rad", "r_ohm",
         "kt_nm_per_a", "ke_v_s_per_rad", "j_kgm2", "b_nm_s_per_rad", "kg_m_per_rad",
         "kp_v_per_m")}
    kw = c["ka"] * c["kth_v_s_per_rad"] + c["ke_v_s_per_rad"]
    a = [[0, c["kg_m_per_rad"]], [0, -(c["b_nm_s_per_rad"] + c["kt_nm_per_a"] * kw
                                       / c["r_ohm"]) / c["j_kgm2"]]]
    b = [[0], [c["kt_nm_per_a"] * c["ka"] / (c["r_ohm"] * c["j_kgm2"])]]
    plant = control.c2d(control.ss(a, b, [[1, 0]], 0), TS)
    loop = control.feedback(plant * c["kp_v_per_m"], 1)
    t_fr, resp_fr = timed(lambda: control.forced_response(loop, t, r_mm / 1000), repeat=rep)
    dev_lin = np.max(np.abs(np.asarray(resp_fr.outputs).ravel() * 1000
                            - res_lin.position_mm[0, 0]))
    print(f"ours, ideal (linear):                 {t_lin * 1e3:9.1f} ms")
    print(f"python-control forced_response:       {t_fr * 1e3:9.1f} ms"
          f"   -> ours is {t_fr / t_lin:.1f}x faster (ratio ours/forced_response = "
          f"{t_lin / t_fr:.2f})")
    print(f"   same ZOH closed loop (P only, kff = {float(d.kff_v_s_per_m[0, 0]):g}); "
          f"max position difference {dev_lin:.2e} mm")

    # 3. batch
    rng = np.random.default_rng(1234)
    nb = args.sets
    dxy = drives_from_machine(m, axes=("x", "y"), kp=2730.7)
    scale_kp = rng.uniform(0.5, 2.0, (nb, 1))
    batch = DriveArrays.stack([dxy] * nb).replace(
        kp_v_per_m=dxy.kp_v_per_m * scale_kp,
        kd_v_s_per_m=dxy.kp_v_per_m * rng.uniform(0.0, 2e-3, (nb, 1)),
        j_kgm2=dxy.j_kgm2 * rng.uniform(0.8, 1.2, (nb, 2)))
    ry = np.concatenate([r_mm[steps // 2:], r_mm[:steps // 2]])
    ref = np.stack([r_mm, ry])
    n_axis_steps = nb * 2 * steps
    stats = {}

    def run_batch(**kw):
        res = simulate(batch, ref, ts_s=TS, **kw)
        stats["diverged"] = int(res.diverged.sum())
        stats["peak"] = float(np.nanmax(res.metrics.max_following_error_um))
        # release the signals before the next repeat (a 1000-set result holds ~0.7 GB)

    t_b, _ = timed(run_batch, repeat=rep_slow)
    print(f"batch: {nb} sets x 2 axes x {steps} steps (nonlinear, 4 sub-steps): {t_b:.2f} s "
          f"wall ({CPU['last']:.2f} s CPU), {n_axis_steps / t_b:.3g} axis-steps/s (aim: < 5 s)")
    print(f"   diverged runs: {stats['diverged']}, peak following error "
          f"{stats['peak']:.0f} um")
    t_b1, _ = timed(lambda: run_batch(substeps=1), repeat=rep_slow)
    print(f"batch, 1 sub-step: {t_b1:.2f} s wall ({CPU['last']:.2f} s CPU), "
          f"{n_axis_steps / t_b1:.3g} axis-steps/s")
    t_bv, _ = timed(lambda: run_batch(engine="vector"), repeat=1)
    print(f"batch, engine='vector': {t_bv:.2f} s wall -> the compiled engine is "
          f"{t_bv / t_b:.1f}x faster")


if __name__ == "__main__":
    main()
