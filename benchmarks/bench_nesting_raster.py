"""Benchmark: analyse a 10000 x 7000 px plan image with 5000 parts; compare with just decoding and
thresholding it (target: at most 3 x that baseline, issue 14).

Baseline (measured in the same process, same file): ``cv2.imdecode`` of the PNG bytes plus one
``cv2.threshold`` (Otsu) -- the least any raster reader has to do. Each is the best of
``--repeat`` runs, in wall-clock and in CPU time of this process (``time.process_time``: on a
shared machine the CPU ratio is the steadier one); every timed run starts with
``gc.collect()``.

The plans (``--plan``):

* ``sheet`` (default): a 5990 x 4190 mm sheet with 5000 parts in a 100 x 50 grid (rectangles
  with a hole, rounded rectangles with two, discs with a hole, L shapes with a hole; each
  turned by up to 12 degrees, 10 mm or more apart; 6250 holes), at 10000 / 6000 px/mm =
  10000 x 7000 px: the issue's 6000 x 4200 mm, 5000-part sheet;
* ``tiled``: the thesis-like 600 x 400 mm plan tiled 3 x 3 on a 1990 x 1390 mm sheet (63 parts,
  153 holes) at 5 px/mm, the same image size.

Each is rendered with exact coverage as a line drawing (2-3 px strokes) and as a filled plan.
Rendering the 5000-part line drawing takes minutes: ``--keep DIR`` keeps the PNGs there and
reuses them on the next run.

Run: ``python benchmarks/bench_nesting_raster.py [--plan sheet|tiled] [--repeat 3] [--keep DIR]``
"""

from __future__ import annotations

import argparse
import gc
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
from shapely import affinity
from shapely.geometry import Point, Polygon, box

from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import read_plan_image
from nesting.report.render import exact_utilisation, render_plan
from nesting.samples import thesis_like_plan

SHEET_PX_PER_MM = 10000 / 6000  # 5990 x 4190 mm + 5 mm margins = 10000 x 7000 px
TILED_PX_PER_MM = 5.0


def sheet_plan(n_cols: int = 100, n_rows: int = 50, seed: int = 1234) -> Plan:
    """The 5000-part sheet (see the module docstring); seeded."""
    rng = np.random.default_rng(seed)
    w, h = 5990.0, 4190.0
    cw, ch = w / n_cols, h / n_rows
    parts = []
    for i in range(n_cols):
        for j in range(n_rows):
            cx, cy = (i + 0.5) * cw, (j + 0.5) * ch
            a, b = rng.uniform(0.5, 0.62) * cw, rng.uniform(0.5, 0.62) * ch
            kind = (i + 3 * j) % 4
            if kind == 0:
                outer = box(cx - a / 2, cy - b / 2, cx + a / 2, cy + b / 2)
                holes = [Point(cx, cy).buffer(rng.uniform(6, 10), quad_segs=16)]
            elif kind == 1:
                outer = box(cx - a / 2 + 5, cy - b / 2 + 5, cx + a / 2 - 5,
                            cy + b / 2 - 5).buffer(5, quad_segs=4)
                holes = [Point(cx, cy - b / 4).buffer(7, quad_segs=16),
                         Point(cx, cy + b / 4).buffer(7, quad_segs=16)]
            elif kind == 2:
                r = min(a, b) / 2
                outer = Point(cx, cy).buffer(r, quad_segs=32)
                holes = [Point(cx, cy).buffer(r * rng.uniform(0.3, 0.5), quad_segs=24)]
            else:
                outer = Polygon([(cx - a / 2, cy - b / 2), (cx + a / 2, cy - b / 2),
                                 (cx + a / 2, cy), (cx, cy), (cx, cy + b / 2),
                                 (cx - a / 2, cy + b / 2)])
                holes = [Point(cx - a / 4, cy - b / 4).buffer(5, quad_segs=16)]
            turn = float(rng.uniform(-12, 12))
            parts.append(Part(id=len(parts) + 1,
                              outer=affinity.rotate(outer, turn, origin=(cx, cy)),
                              holes=tuple(affinity.rotate(q, turn, origin=(cx, cy))
                                          for q in holes)))
    return Plan(sheet=Sheet.rectangle(w, h), parts=tuple(parts))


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


def best_of(fn, repeat: int) -> tuple[float, float, object]:
    wall = cpu = float("inf")
    out = None
    for _ in range(repeat):
        gc.collect()
        t, c = time.perf_counter(), time.process_time()
        out = fn()
        wall, cpu = min(wall, time.perf_counter() - t), min(cpu, time.process_time() - c)
    return wall, cpu, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plan", choices=("sheet", "tiled"), default="sheet")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--keep", type=Path, default=None,
                    help="folder to keep the rendered PNGs in (reused when present)")
    args = ap.parse_args()
    if args.plan == "sheet":
        plan, px, strokes = sheet_plan(), SHEET_PX_PER_MM, (("line", 2.0), ("filled", 0.0))
    else:
        plan, px, strokes = tiled_plan(), TILED_PX_PER_MM, (("line", 3.0), ("filled", 0.0))
    exact = exact_utilisation(plan) * 100
    holes = sum(len(p.holes) for p in plan.parts)
    print(f"plan {args.plan}: {len(plan.parts)} parts, {holes} holes, exact g = {exact:.4f} %")
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        for style, stroke in strokes:
            path = folder / f"bench-{args.plan}-{style}.png"
            if not path.exists():
                t0 = time.perf_counter()
                r = render_plan(plan, px_per_mm=px, style=style, stroke_px=stroke,
                                margin_mm=5.0, subrows=4)
                cv2.imwrite(str(path), r.image)
                print(f"  rendered {path.name} in {time.perf_counter() - t0:.0f} s")

            def baseline(path=path):
                img = cv2.imdecode(np.fromfile(str(path), np.uint8), cv2.IMREAD_UNCHANGED)
                return cv2.threshold(img, 0, 255, cv2.THRESH_BINARY_INV + cv2.THRESH_OTSU)[1]

            bw, bc, mask = best_of(baseline, args.repeat)
            rows, cols = mask.shape
            rw, rc, got = best_of(lambda path=path: read_plan_image(path, px_per_mm=px),
                                  args.repeat)
            g = sum(p.net_area_mm2 for p in got.parts) / got.sheet.area_mm2 * 100
            print(f"{style:6s} {cols}x{rows} px: {len(got.parts)} parts, "
                  f"{sum(len(p.holes) for p in got.parts)} holes")
            print(f"  decode + Otsu (baseline): {bw:6.2f} s wall, {bc:6.2f} s CPU")
            print(f"  read_plan_image:          {rw:6.2f} s wall, {rc:6.2f} s CPU   ratio "
                  f"{rw / bw:5.2f} (CPU {rc / bc:5.2f}); target <= 3: "
                  f"{'met' if rc / bc <= 3 else 'NOT met'}")
            print(f"  utilisation {g:.4f} % vs exact {exact:.4f} % (error {g - exact:+.4f} pp)")


if __name__ == "__main__":
    main()
