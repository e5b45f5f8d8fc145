"""Benchmark: what ``feeddrive simulate program --out`` costs on top of the simulation.

The program: the bundled test part (data/samples/testpart1.nc, 27.5 s) nested N times
(:func:`bench_program.nested_program`), by default 75 copies: over 2x10^6 samples at
Ts = 1 ms, the size of issue #13's goal.

Baseline (named, the same run): ``feeddrive simulate program PART.nc --ideal --kp 2730.7
--json`` in a fresh process (read, plan, sample, simulate, contour error, features).
Measured: the same command with ``--out DIR`` in place of ``--json`` (adds predicted.csv,
the deviation map, the path plot, report.md/json). Printed: both wall times, the ratio
(goal: <= 2) and the size of predicted.csv; with ``--sample-every 10`` also the thinned run.

Run: python benchmarks/bench_program_report.py [--copies N] [--quick]  (--quick: 8 copies)
"""

import pathlib
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from bench_program import nested_program  # noqa: E402

GOAL_RATIO = 2.0


def run(args: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "feeddrive", "simulate", "program", *args],
                   check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    copies = 8 if "--quick" in sys.argv else 75
    if "--copies" in sys.argv:
        copies = int(sys.argv[sys.argv.index("--copies") + 1])
    with tempfile.TemporaryDirectory() as tmp:
        part = pathlib.Path(tmp) / "nested.nc"
        part.write_text(nested_program(copies))
        common = [str(part), "--ideal", "--kp", "2730.7", "--dialect", "fanuc"]
        run(common + ["--json"])        # warm the numba cache and the file cache
        t_base = run(common + ["--json"])
        t_out = run(common + ["--out", str(pathlib.Path(tmp) / "report")])
        csv = pathlib.Path(tmp) / "report" / "predicted.csv"
        size_mb = csv.stat().st_size / 1e6
        n_rows = sum(1 for _ in csv.open()) - 1
        t_thin = run(common + ["--out", str(pathlib.Path(tmp) / "thin"), "--sample-every",
                               "10"])
    ok = "meets" if t_out / t_base <= GOAL_RATIO else "MISSES"
    print(f"program: {copies} copies of testpart1.nc, {n_rows} samples")
    print(f"baseline (--json, no report)     : {t_base:7.2f} s")
    print(f"--out (report, full predicted.csv): {t_out:7.2f} s = {t_out / t_base:5.2f} x "
          f"baseline ({size_mb:.0f} MB); {ok} the goal (<= {GOAL_RATIO:g} x)")
    print(f"--out --sample-every 10           : {t_thin:7.2f} s = {t_thin / t_base:5.2f} x "
          "baseline")


if __name__ == "__main__":
    main()
