"""Benchmark: reading an IGES file with one entity 116 (point) per point, as CMMs export.

Run: python benchmarks/bench_iges_points.py [N]. The target of issue 15 item 10: 10^6
points in under 5 s and 500 MB. The baseline, measured in the same process on the same
file, is reading its text and splitting it into lines (``Path.read_text().splitlines()``);
the ratio read_points / baseline is printed, with the peak memory of each (tracemalloc).
"""

from __future__ import annotations

import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

from metro.io import read_points
from metro.io.iges_write import write_iges


def _measure(func) -> tuple[float, float]:
    """Time (s, a run without tracing) and peak memory (MB, a second run under tracemalloc)."""
    t0 = time.perf_counter()
    func()
    elapsed = time.perf_counter() - t0
    tracemalloc.start()
    func()
    peak = tracemalloc.get_traced_memory()[1] / 1e6
    tracemalloc.stop()
    return elapsed, peak


def main(n: int = 1_000_000) -> int:
    rng = np.random.default_rng(1234)
    t = rng.uniform(0, 2 * np.pi, n)
    pts = np.round(np.column_stack([22 * np.cos(t), 22 * np.sin(t), rng.normal(0, 1e-3, n)]), 6)
    with tempfile.TemporaryDirectory() as tmp:
        igs = Path(tmp) / "points116.igs"
        write_iges(igs, pts, kind="points")
        print(f"{n} entity-116 points, {igs.stat().st_size / 1e6:.0f} MB")
        t_base, m_base = _measure(lambda: igs.read_text(encoding="latin-1").splitlines())
        out = {}
        t_read, m_read = _measure(lambda: out.update(cloud=read_points(igs, plane="xy")))
    cloud = out["cloud"]
    assert cloud.n_points == n and np.allclose(cloud.points, pts[:, :2], atol=1e-9)
    print(f"baseline read_text + splitlines: {t_base:.2f} s, peak {m_base:.0f} MB")
    print(f"metro read_points:               {t_read:.2f} s, peak {m_read:.0f} MB "
          f"(ratio {t_read / t_base:.1f}x time, {m_read / m_base:.1f}x memory)")
    ok = t_read < 5.0 and m_read < 500.0
    print("target < 5 s and < 500 MB:", "met" if ok else "NOT met")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000))
