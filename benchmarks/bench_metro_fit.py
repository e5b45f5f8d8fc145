"""Benchmark: Chebyshev reference circles (MZCI, MICI, MCCI) on 1e5 points.

Baseline: the least-squares circle (LSCI) on the same points, timed in the same process.
Each Chebyshev fit should take well under a second; the ratio to LSCI is printed.

Run: python benchmarks/bench_metro_fit.py [n_points]
"""

from __future__ import annotations

import sys
import time

import numpy as np

from metro.fit.circle import fit_circle


def points(n: int, *, arc_deg: float = 360.0, seed: int = 1234) -> np.ndarray:
    """A measured-looking hole: D44, 2-lobe 3 µm, 5-lobe 1 µm, noise 1 µm, unordered."""
    rng = np.random.default_rng(seed)
    t = rng.uniform(0.0, np.radians(arc_deg), n)
    r = (22.004 + 0.003 * np.cos(2 * t - 1.2) + 0.001 * np.cos(5 * t)
         + 0.001 * rng.standard_normal(n))
    return np.c_[10 + r * np.cos(t), 5 + r * np.sin(t)]


def best_of(func, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    for arc in (360.0, 270.0):
        pts = points(n, arc_deg=arc)
        fit_circle(pts[:1000], method="mzci")  # warm up imports (scipy.optimize, HiGHS)
        base = best_of(lambda p=pts: fit_circle(p, method="lsci"))
        print(f"{n} points, {arc:.0f} degree arc; baseline LSCI {base * 1e3:8.1f} ms")
        for m in ("mzci", "mici", "mcci"):
            t = best_of(lambda p=pts, m=m: fit_circle(p, method=m))
            fit = fit_circle(pts, method=m)
            print(f"  {m.upper()} {t * 1e3:8.1f} ms  = {t / base:5.2f} x LSCI  "
                  f"(RONt {fit.ront_um:.4f} µm, {fit.iterations} iterations, "
                  f"gap {fit.certificate_gap_um:.1e} µm){'' if t < 1.0 else '  SLOW'}")


if __name__ == "__main__":
    main()
