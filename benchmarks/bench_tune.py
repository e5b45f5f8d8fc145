"""Benchmark: a tuning sweep through the batch simulator against one run at a time.

Sweep: 10^4 parameter sets (random Kv, Td, feed-forward per axis, seeded) x 2 axes on
the circle R = 22 mm, F = 2000 mm/min of the mazak-stx48 preset (nonlinear loop, one
revolution plus the start transient, ~4650 samples), scored by
:func:`feeddrive.tune.objective.evaluate`, in chunks of ``--chunk`` sets (each one
vectorised call; the chunk bounds the memory: about 5 x 8 x K x 2 x chunk bytes of
records).

Baseline, measured in this process: the same sets one at a time through the
simulator's single-run path (``simulate`` with B = 1, engine "auto" -> the compiled
loop) plus the same measure: its cost is the per-call overhead (set-up, metrics,
contour measure), which the sweep shares among the sets of a chunk. Only ``--sample``
single runs are timed and the time is **extrapolated** linearly to all sets (the
single-run cost does not depend on the set).

Run: ``python benchmarks/bench_tune.py [--sets 10000] [--chunk 256] [--sample 20]
[--backend serial|process] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from feeddrive.drive.simulate import simulate
from feeddrive.machine.params import load_machine
from feeddrive.tune.objective import TuneTest, build_problem
from feeddrive.tune.search import evaluate_sets
from metro.executor import make_executor

#: the benchmark's test
CIRCLE = TuneTest(kind="circle", radius_mm=22.0, feed_mm_min=2000.0)


def sweep(n: int):  # noqa: ANN201 - (Machine, problem, (n, 6) sets)
    """The benchmark's sweep: n random (Kv, Td, ff %) sets per axis on the circle test."""
    machine = load_machine("mazak-stx48")
    problem = build_problem(machine, (CIRCLE,), kv_min_per_s=20.0)
    rng = np.random.default_rng(1234)
    sets = np.column_stack([rng.uniform(20, 200, n), rng.uniform(20, 200, n),
                            rng.uniform(0, 0.003, n), rng.uniform(0, 0.003, n),
                            rng.uniform(0, 100, n), rng.uniform(0, 100, n)])
    return machine, problem, sets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=10_000)
    ap.add_argument("--chunk", type=int, default=256)
    ap.add_argument("--sample", type=int, default=20)
    ap.add_argument("--backend", default="serial", choices=["serial", "process"])
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args()

    machine, problem, sets = sweep(args.sets)
    n = args.sets
    ref = problem.references[0]
    k = ref.position_mm.shape[1]

    # baseline: single runs (a sample), extrapolated
    m = min(args.sample, n)
    t0 = time.perf_counter()
    single = []
    for i in range(m):
        res = simulate(problem.drives(sets[i:i + 1]), ref.position_mm,
                       velocity_mm_s=ref.velocity_mm_s, ts_s=problem.ts_s, on_diverge="mark")
        pos = res.position_mm[0][:, ref.measured]
        single.append(np.max(np.abs(np.hypot(pos[0], pos[1]) - CIRCLE.radius_mm)) * 1000.0)
    t_single = (time.perf_counter() - t0) / m

    # the sweep, chunked
    n_chunks = -(-n // args.chunk)
    t0 = time.perf_counter()
    with make_executor(args.backend, max_workers=args.workers, n_chunks=n_chunks) as ex:
        ev = evaluate_sets(problem, sets, chunk_size=args.chunk, executor=ex)
    t_sweep = time.perf_counter() - t0

    agree = np.max(np.abs(ev["objective_um"][:m] - np.array(single)))
    steps = n * 2 * k
    print(f"sweep: {n} sets x 2 axes x {k} samples in {n_chunks} chunks of {args.chunk} "
          f"({args.backend}): {t_sweep:.2f} s, {n / t_sweep:.1f} sets/s, "
          f"{steps / t_sweep / 1e6:.2f} M axis-steps/s")
    print(f"single-run path: {t_single * 1e3:.1f} ms per set (measured on {m} sets, "
          f"extrapolated to {n}: {t_single * n:.1f} s)")
    print(f"ratio (single runs / sweep): {t_single * n / t_sweep:.1f}x")
    print(f"objective of the sampled sets, sweep vs single runs: max difference "
          f"{agree:.2e} um")


if __name__ == "__main__":
    main()
