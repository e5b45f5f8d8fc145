"""Benchmark: a DXF nesting plan with 5000 parts analysed (targets: under 5 s, and at most
2.5 x the baseline).

Baseline, measured in the same process: ``ezdxf.readfile`` of the same file (parsing only,
the lower bound of any DXF analysis). Prints the best of ``--repeat`` runs of each and their
ratio, in wall-clock time and in CPU time of this process (``time.process_time``: on a shared
machine the wall-clock ratio swings with the other jobs, the CPU ratio much less). Each timed
run starts with ``gc.collect()``, so that no run pays for collecting the previous one's garbage
(an ezdxf document is full of reference cycles).

Run: python benchmarks/bench_nesting_dxf.py [--parts 5000]
"""

from __future__ import annotations

import argparse
import gc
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
    ap.add_argument("--repeat", type=int, default=5, help="best of N runs")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "plan.dxf"
        make_plan(path, args.parts)
        inf = float("inf")
        best = {"base": [inf, inf], "read": [inf, inf], "metrics": [inf, inf]}

        def timed(name, fn):
            gc.collect()
            t0, c0 = time.perf_counter(), time.process_time()
            out = fn()
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            best[name] = [min(best[name][0], wall), min(best[name][1], cpu)]
            return out

        for _ in range(args.repeat):  # best of N: the machine may be shared
            timed("base", lambda: ezdxf.readfile(path))
            plan = timed("read", lambda: read_dxf(path))
            u = timed("metrics", lambda plan=plan: utilisation(plan))
    print(f"DXF with {u.part_count} parts, {u.hole_count} holes: g = {u.utilisation * 100:.3f} %")
    print("                                      wall [s]   CPU [s]")
    for label, name in (("baseline ezdxf.readfile (parse only)", "base"),
                        ("read_dxf (parse, flatten, chain, classify)", "read"),
                        ("utilisation (metrics + largest free rectangle)", "metrics")):
        print(f"{label:46s} {best[name][0]:6.2f}    {best[name][1]:6.2f}")
    total = [best["read"][k] + best["metrics"][k] for k in (0, 1)]
    ratio = [total[k] / best["base"][k] for k in (0, 1)]
    print(f"total {total[0]:.2f} s = {ratio[0]:.2f} x baseline (CPU: {total[1]:.2f} s = "
          f"{ratio[1]:.2f} x); target < 5 s: {'met' if total[0] < 5 else 'NOT met'}; "
          f"target <= 2.5 x: {'met' if ratio[1] <= 2.5 else 'NOT met'} (CPU)")


if __name__ == "__main__":
    main()
