"""Benchmark: simulate a 10-minute part program on both axes.

The program: the bundled test part (data/samples/testpart1.nc, 27.5 s) nested 22 times on
a sheet (absolute X/Y shifted per copy), about 10 minutes of machine time, 88 pierces.

Baseline (named, measured in the same process): reading, planning and sampling the
program at Ts (the reference the simulator takes) - the work any simulation must do
before it starts. Printed: seconds, the ratio to the baseline, the real-time factor, and
whether the issue's goal (a 10-minute program in under 10 s on one core) is met, for

* the default run (friction, quantisation, current limit; 4 analog sub-steps; split at
  pierce dwells into up to 64 pieces simulated side by side),
* the same with 1 sub-step,
* the linear model (--ideal),
* the linear model in one piece (no split) - what the split buys.

Run: python benchmarks/bench_program.py [--quick]   (--quick: 3 copies instead of 22)
"""

import re
import sys
import time

from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import plan_program
from feeddrive.cnc.reference import sample_plan
from feeddrive.machine.params import load_machine
from feeddrive.studies.program import simulate_program
from metro.resources import data_path

GOAL_S = 10.0


def nested_program(copies: int) -> str:
    part = data_path("samples/testpart1.nc").read_text().splitlines()
    body = [ln for ln in part if ln.strip() not in ("%",) and "M30" not in ln
            and not ln.startswith("O")]
    out = []
    for c in range(copies):
        dx, dy = 150.0 * (c % 11), 110.0 * (c // 11)

        def shift(m, dx=dx, dy=dy):
            axis, val = m.group(1), float(m.group(2))
            return f"{axis}{val + (dx if axis == 'X' else dy):.4f}"

        out += [ln if re.search(r"G0?4\b", ln) else  # G04 X = dwell seconds
                re.sub(r"([XY])(-?\d+\.?\d*)", shift, ln) for ln in body]
    # a Fanuc program number first: the dialect (G04 X is a Fanuc dwell) is detected
    return "\n".join(["O1001 (NESTED TESTPART1)"] + out + ["M30"]) + "\n"


def timed(fn):
    t0 = time.perf_counter()
    value = fn()
    return time.perf_counter() - t0, value


def main() -> None:
    copies = 3 if "--quick" in sys.argv else 22
    machine = load_machine("mazak-stx48")
    text = nested_program(copies)

    def baseline():
        plan = plan_program(parse_gcode(text, source="nested.nc"), machine)
        return plan, sample_plan(plan, ts_s=machine.cnc.ts_s)

    t_base, (plan, ref) = timed(baseline)
    t_base = min(t_base, timed(baseline)[0])
    print(f"program: {copies} copies of testpart1.nc, {len(plan.moves)} moves, "
          f"{plan.total_time_s / 60:.2f} min machine time, {ref.n_samples} samples at "
          f"Ts = {machine.cnc.ts_s * 1e3:g} ms")
    print(f"baseline (read + plan + sample the reference): {t_base:.3f} s")
    cases = [
        ("default (nonlinear, 4 sub-steps, split)", dict()),
        ("nonlinear, 1 sub-step, split", dict(substeps=1)),
        ("ideal (linear), split", dict(ideal=True)),
        ("ideal (linear), one piece", dict(ideal=True, split="none")),
    ]
    for name, kw in cases:
        t, sim = timed(lambda kw=kw: simulate_program(plan, ref, machine, kp=2730.7, **kw))
        ok = "meets" if t < GOAL_S * plan.total_time_s / 600.0 else "MISSES"
        print(f"{name:42s}: {t:7.2f} s = {t / t_base:7.1f} x baseline, "
              f"{plan.total_time_s / t:6.1f} x real time, {sim.n_pieces:2d} piece(s); "
              f"{ok} the goal ({GOAL_S:g} s per 10 min)")


if __name__ == "__main__":
    main()
