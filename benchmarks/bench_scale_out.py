"""Benchmark: the tuning sweep on a Dask cluster of 2 local workers against 1 worker.

Sweep: that of ``bench_tune.py`` -- 10^4 parameter sets (random Kv, Td, feed-forward
per axis, seeded) x 2 axes on the circle R = 22 mm, F = 2000 mm/min of the mazak-stx48
preset (nonlinear loop), in chunks of ``--chunk`` sets, through
:class:`metro.executor.DaskExecutor` (what ``feeddrive tune --scheduler`` uses).

Baseline, measured in this process: the same sweep on a ``distributed.LocalCluster`` of
**one** worker process (one thread); then the same on **two** worker processes. Each
cluster first runs one chunk per worker (imports, the simulator's compiled loop loaded
from numba's cache), not timed. The results must be identical (checked). The ratio
(1 worker / 2 workers) is at most 2; on a 2-core machine the client (pickling the
chunks, ~155 kB of problem each) and the scheduler share the two cores with the
workers. A real cluster adds the network: each chunk sends the problem and its
parameter sets and gets back a few numbers per set.

Run: ``python benchmarks/bench_scale_out.py [--sets 10000] [--chunk 256]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from bench_tune import sweep  # the same sweep as the serial benchmark (run from benchmarks/)

from feeddrive.tune.search import evaluate_sets
from metro.executor import DaskExecutor


def _sweep(problem, sets, chunk: int, n_workers: int) -> tuple[float, dict]:
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(n_workers, timeout=120)
        ex = DaskExecutor(client=client)
        evaluate_sets(problem, sets[:n_workers], chunk_size=1, executor=ex)  # warm-up
        t0 = time.perf_counter()
        ev = evaluate_sets(problem, sets, chunk_size=chunk, executor=ex)
        return time.perf_counter() - t0, ev


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=10_000)
    ap.add_argument("--chunk", type=int, default=256)
    args = ap.parse_args()

    _machine, problem, sets = sweep(args.sets)
    n = args.sets
    n_chunks = -(-n // args.chunk)

    t1, ev1 = _sweep(problem, sets, args.chunk, 1)
    t2, ev2 = _sweep(problem, sets, args.chunk, 2)
    same = all(np.array_equal(ev1[k], ev2[k], equal_nan=True) for k in ev1)
    print(f"sweep: {n} sets x 2 axes in {n_chunks} chunks of {args.chunk} on a Dask "
          "LocalCluster (worker processes, 1 thread each)")
    print(f"1 worker (baseline): {t1:.2f} s, {n / t1:.1f} sets/s")
    print(f"2 workers:           {t2:.2f} s, {n / t2:.1f} sets/s")
    print(f"ratio (1 worker / 2 workers): {t1 / t2:.2f}x")
    print(f"results identical on 1 and 2 workers: {same}")


if __name__ == "__main__":
    main()
