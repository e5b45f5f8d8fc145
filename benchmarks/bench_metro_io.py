"""Benchmark: reading 10^6 points from IGES (entity 106 form 2) vs numpy.loadtxt of a CSV.

Run: python benchmarks/bench_metro_io.py [N]. The target of issue 5: IGES with 10^6
points read in under 5 s; the baseline is ``numpy.loadtxt`` of the same points as CSV,
measured in the same process, and the ratio is printed. Also the CSV reader of metro.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from metro.io import read_points, write_csv
from metro.io.iges_write import write_iges


def _time(func, repeat: int = 1) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def main(n: int = 1_000_000) -> int:
    rng = np.random.default_rng(1234)
    t = rng.uniform(0, 2 * np.pi, n)
    pts = np.column_stack([22 * np.cos(t), 22 * np.sin(t), rng.normal(0, 1e-3, n)])
    pts = np.round(pts, 6)
    with tempfile.TemporaryDirectory() as tmp:
        igs = Path(tmp) / "big.igs"
        csv = Path(tmp) / "big.csv"
        t0 = time.perf_counter()
        write_iges(igs, pts, kind="copious")
        write_csv(csv, pts)
        print(f"wrote {n} points in {time.perf_counter() - t0:.1f} s "
              f"(IGES {igs.stat().st_size / 1e6:.0f} MB, CSV {csv.stat().st_size / 1e6:.0f} MB)")
        base = _time(lambda: np.loadtxt(csv, delimiter=",", skiprows=2))
        cloud = None

        def read():
            nonlocal cloud
            cloud = read_points(igs, plane="xy")

        t_iges = _time(read)
        assert cloud is not None and cloud.n_points == n
        assert np.allclose(cloud.points_3d, pts, atol=1e-9)
        t_csv = _time(lambda: read_points(csv, plane="xy"))
    print(f"numpy.loadtxt CSV (baseline): {base:.2f} s")
    print(f"metro IGES reader:            {t_iges:.2f} s  ratio {t_iges / base:.2f}  "
          f"(target: < 5 s -> {'ok' if t_iges < 5 else 'TOO SLOW'})")
    print(f"metro CSV reader:             {t_csv:.2f} s  ratio {t_csv / base:.2f}")
    return 0 if t_iges < 5 else 1


if __name__ == "__main__":
    raise SystemExit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000))
