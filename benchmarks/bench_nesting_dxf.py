"""Benchmark: a DXF nesting plan with 5000 parts analysed (target: under 5 s).

Baseline, measured in the same process: ``ezdxf.readfile`` of the same file (parsing only,
the lower bound of any DXF analysis). Prints the best of ``--repeat`` runs of each and their
ratio.

Run: python benchmarks/bench_nesting_dxf.py [--parts 5000]
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import ezdxf

from nesting.read.dxf import read_dxf
from nesting.utilisation import utilisation


def make_plan(path: Path, n_parts: int) -> None:
    """Rounded-rectangle parts (bulged LWPOLYLINE, r = 5 mm) with one circular hole each."""
    cols = math.ceil(math.sqrt(n_parts * 2))
    rows = math.ceil(n_parts / cols)
    pitch = 100.0
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    w, h = cols * pitch + 20, rows * pitch + 20
    msp.add_lwpolyline([(0, 0), (w, 0), (w, h), (0, h)], close=True)
    b = math.tan(math.pi / 8)
    r = 5.0
    for k in range(n_parts):
        x, y = 20 + (k % cols) * pitch, 20 + (k // cols) * pitch
        s = 80.0
        msp.add_lwpolyline([(x + r, y, 0, 0, 0), (x + s - r, y, 0, 0, b), (x + s, y + r, 0, 0, 0),
                            (x + s, y + s - r, 0, 0, b), (x + s - r, y + s, 0, 0, 0),
                            (x + r, y + s, 0, 0, b), (x, y + s - r, 0, 0, 0),
                            (x, y + r, 0, 0, b)], format="xyseb", close=True)
        msp.add_circle((x + 40, y + 40), 10 + (k % 7))
    doc.saveas(path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=3, help="best of N runs")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "plan.dxf"
        make_plan(path, args.parts)
        t_base = t_read = t_metrics = float("inf")
        for _ in range(args.repeat):  # best of N: the machine may be shared
            t0 = time.perf_counter()
            ezdxf.readfile(path)
            t_base = min(t_base, time.perf_counter() - t0)
            t0 = time.perf_counter()
            plan = read_dxf(path)
            t_read = min(t_read, time.perf_counter() - t0)
            t0 = time.perf_counter()
            u = utilisation(plan)
            t_metrics = min(t_metrics, time.perf_counter() - t0)
    total = t_read + t_metrics
    print(f"DXF with {u.part_count} parts, {u.hole_count} holes: g = {u.utilisation * 100:.3f} %")
    print(f"baseline ezdxf.readfile (parse only): {t_base:.2f} s")
    print(f"read_dxf (parse, flatten, chain, classify): {t_read:.2f} s")
    print(f"utilisation (metrics + largest free rectangle): {t_metrics:.2f} s")
    print(f"total {total:.2f} s = {total / t_base:.2f} x baseline; target < 5 s: "
          f"{'met' if total < 5 else 'NOT met'}")


if __name__ == "__main__":
    main()
