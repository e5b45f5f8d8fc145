"""Benchmark: peak memory and time of a long program simulation, in chunks or in one piece.

The program: the bundled test part (data/samples/testpart1.nc, 27.5 s) nested N times
(:func:`bench_program.nested_program`), by default 118 copies: 54 minutes of machine time,
the length of issue #13's grbl etch test (about 3.2x10^6 samples at Ts = 1 ms).

Each case runs in a fresh process; printed: wall time and peak RSS (``ru_maxrss``).

* baseline (named, the same run): read + plan + sample the reference, no simulation -
  the memory any simulation of this program needs before it starts;
* one chunk: ``simulate_program(..., chunk_samples=10**9)``, the whole run held at once
  (what every run did before the chunked simulator);
* chunked: the default (about 10^6 channel-periods per chunk), the same result bit for
  bit (tests/feeddrive/drive/test_simulate_chunks.py).

The goal of #13: peak RSS < 1 GB for the 54-minute program.

Run: python benchmarks/bench_program_memory.py [--copies N] [--quick]  (--quick: 12 copies)
"""

import json
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from bench_program import nested_program  # noqa: E402

GOAL_MB = 1024.0

CHILD = r"""
import json, resource, sys, time
from feeddrive.cnc.gcode import parse_gcode
from feeddrive.cnc.plan import plan_program
from feeddrive.cnc.reference import sample_plan
from feeddrive.machine.params import load_machine
from feeddrive.studies.program import simulate_program
case, path = sys.argv[1], sys.argv[2]
machine = load_machine("mazak-stx48")
simulate_program_warm = None
t0 = time.perf_counter()
plan = plan_program(parse_gcode(open(path).read(), source="nested.nc"), machine)
ref = sample_plan(plan, ts_s=machine.cnc.ts_s)
n = ref.n_samples
if case != "baseline":
    chunk = 10**9 if case == "one chunk" else None
    sim = simulate_program(plan, ref, machine, kp=2730.7, chunk_samples=chunk)
    sim.summary()
t = time.perf_counter() - t0
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print(json.dumps({"seconds": t, "rss_mb": rss, "samples": n,
                  "minutes": plan.total_time_s / 60}))
"""


def run(case: str, path: str) -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, case, path], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    copies = 12 if "--quick" in sys.argv else 118
    if "--copies" in sys.argv:
        copies = int(sys.argv[sys.argv.index("--copies") + 1])
    with tempfile.TemporaryDirectory() as tmp:
        path = str(pathlib.Path(tmp) / "nested.nc")
        pathlib.Path(path).write_text(nested_program(copies))
        results = {case: run(case, path) for case in ("baseline", "one chunk", "chunked")}
    b = results["baseline"]
    print(f"program: {copies} copies of testpart1.nc, {b['minutes']:.1f} min machine time, "
          f"{b['samples']} samples")
    for case, r in results.items():
        extra = "" if case == "baseline" else (
            f"  ({r['rss_mb'] - b['rss_mb']:+.0f} MB over the baseline, "
            f"{'meets' if r['rss_mb'] < GOAL_MB else 'MISSES'} < {GOAL_MB:.0f} MB)")
        print(f"  {case:10s}: {r['seconds']:7.2f} s, peak RSS {r['rss_mb']:7.0f} MB{extra}")


if __name__ == "__main__":
    main()
