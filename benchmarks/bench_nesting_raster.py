"""Benchmark: analyse a 10000 x 7000 px plan image; compare with just reading + thresholding it.

Baseline (measured in the same process, same file): ``cv2.imdecode`` of the PNG bytes plus one
``cv2.threshold`` (Otsu) -- the least any raster reader has to do. The target is an analysis
under 3 s; the ratio to the baseline shows what the segmentation and the coverage areas cost.

The plan: the thesis-like 600 x 400 mm plan tiled 3 x 3 on a 1990 x 1390 mm sheet (63 parts,
153 holes), rendered with exact coverage at 5 px/mm (10000 x 7000 px) as a line drawing (3 px
strokes) and as a filled plan.

Run: ``python benchmarks/bench_nesting_raster.py [--repeat 3]``
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
from shapely import affinity

from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import read_plan_image
from nesting.report.render import exact_utilisation, render_plan
from nesting.samples import thesis_like_plan

PX_PER_MM = 5.0


def tiled_plan() -> Plan:
    base = thesis_like_plan().to_plan(chord_tolerance_mm=0.02)
    parts = []
    for i in range(3):
        for j in range(3):
            dx, dy = 25.0 + 650.0 * i, 25.0 + 450.0 * j
            for p in base.parts:
                parts.append(Part(id=len(parts) + 1, outer=affinity.translate(p.outer, dx, dy),
                                  holes=tuple(affinity.translate(h, dx, dy) for h in p.holes),
                                  depth=p.depth))
    return Plan(sheet=Sheet.rectangle(1990.0, 1390.0), parts=tuple(parts))


def best_of(fn, repeat: int) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    plan = tiled_plan()
    exact = exact_utilisation(plan) * 100
    with tempfile.TemporaryDirectory() as tmp:
        for style, stroke in (("line", 3.0), ("filled", 0.0)):
            t0 = time.perf_counter()
            r = render_plan(plan, px_per_mm=PX_PER_MM, style=style, stroke_px=stroke,
                            margin_mm=5.0, subrows=4)
            t_render = time.perf_counter() - t0
            path = Path(tmp) / f"plan-{style}.png"
            cv2.imwrite(str(path), r.image)
            rows, cols = r.image.shape

            def baseline(path=path):
                img = cv2.imdecode(np.fromfile(str(path), np.uint8), cv2.IMREAD_UNCHANGED)
                return cv2.threshold(img, 0, 255, cv2.THRESH_BINARY_INV + cv2.THRESH_OTSU)[1]

            t_base, _ = best_of(baseline, args.repeat)
            t_read, got = best_of(lambda path=path: read_plan_image(path, px_per_mm=PX_PER_MM),
                                  args.repeat)
            g = sum(p.net_area_mm2 for p in got.parts) / got.sheet.area_mm2 * 100
            print(f"{style:6s} {cols}x{rows} px, {len(got.parts)} parts "
                  f"(rendered in {t_render:.1f} s)")
            print(f"  read + threshold (baseline): {t_base:6.3f} s")
            print(f"  read_plan_image:             {t_read:6.3f} s   ratio {t_read / t_base:5.2f}"
                  f"   target < 3 s: {'ok' if t_read < 3.0 else 'MISSED'}")
            print(f"  utilisation {g:.4f} % vs exact {exact:.4f} % "
                  f"(error {g - exact:+.4f} pp)")


if __name__ == "__main__":
    main()
