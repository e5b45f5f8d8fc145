"""Benchmark: contour error of a 10^6-sample tool path.

Baseline (named, measured in the same process): the plain-numpy unsigned distance of
the same 10^6 points to ONE line segment, component-wise (projection, clamp, norm) —
a lower bound for any point-to-path distance. Printed: seconds and the ratio to it.

Cases: a full circle (the circle study), a 3/4 arc (sweep test), a closed rounded
rectangle of 8 elements without hints (N x M) and with the interpolator's segment
hints (window 1).

Run: python benchmarks/bench_contour.py
"""

import math
import time

import numpy as np

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.path import Line, circle
from feeddrive.contour.error import contour_error

N = 1_000_000


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def baseline(px, py):
    ax, ay, bx, by = 0.0, 0.0, 30.0, 10.0
    ux, uy = bx - ax, by - ay
    t = np.clip(((px - ax) * ux + (py - ay) * uy) / (ux * ux + uy * uy), 0.0, 1.0)
    dx, dy = px - ax - t * ux, py - ay - t * uy
    return np.sqrt(dx * dx + dy * dy)


def rounded_rectangle(w=40.0, h=20.0, r=5.0):
    return [
        Line(start_mm=(r, 0), end_mm=(w - r, 0)),
        Arc(centre_mm=(w - r, r), radius_mm=r, start_angle_rad=-math.pi / 2, end_angle_rad=0,
            direction="ccw"),
        Line(start_mm=(w, r), end_mm=(w, h - r)),
        Arc(centre_mm=(w - r, h - r), radius_mm=r, start_angle_rad=0, end_angle_rad=math.pi / 2,
            direction="ccw"),
        Line(start_mm=(w - r, h), end_mm=(r, h)),
        Arc(centre_mm=(r, h - r), radius_mm=r, start_angle_rad=math.pi / 2,
            end_angle_rad=math.pi, direction="ccw"),
        Line(start_mm=(0, h - r), end_mm=(0, r)),
        Arc(centre_mm=(r, r), radius_mm=r, start_angle_rad=math.pi,
            end_angle_rad=3 * math.pi / 2, direction="ccw"),
    ]


def main():
    rng = np.random.default_rng(1234)
    th = np.linspace(0, 2 * np.pi, N)
    circ_pts = np.column_stack([30.01 * np.cos(th), 30.01 * np.sin(th)])
    circ_pts += rng.normal(0, 0.002, circ_pts.shape)
    px, py = circ_pts[:, 0].copy(), circ_pts[:, 1].copy()
    base = best_of(lambda: baseline(px, py))
    print(f"baseline (plain numpy, distance to one segment, N={N}): {base * 1e3:.1f} ms")

    rect = rounded_rectangle()
    seg = np.sort(rng.integers(0, len(rect), N))  # time-ordered, as from the interpolator
    frac = rng.uniform(0, 1, N)
    rect_pts = np.empty((N, 2))
    for k, e in enumerate(rect):
        m = seg == k
        rect_pts[m] = e.point_at(frac[m] * e.length_mm)
    rect_pts += rng.normal(0, 0.01, rect_pts.shape)
    arc = Arc(centre_mm=(0, 0), radius_mm=30, start_angle_rad=0, end_angle_rad=-math.pi / 2,
              direction="ccw")
    cases = [
        ("full circle", lambda: contour_error(circ_pts, circle(radius_mm=30))),
        ("3/4 arc", lambda: contour_error(circ_pts, arc)),
        ("rounded rectangle, 8 elements, no hints",
         lambda: contour_error(rect_pts, rect)),
        ("rounded rectangle, 8 elements, time-ordered hints (window 1)",
         lambda: contour_error(rect_pts, rect, segment=seg, window=1)),
    ]
    for name, fn in cases:
        t = best_of(fn, repeat=3)
        print(f"{name:58s} {t * 1e3:7.1f} ms   ratio to baseline {t / base:5.1f}")


if __name__ == "__main__":
    main()
