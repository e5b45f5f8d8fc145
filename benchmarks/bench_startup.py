"""Benchmark: the fixed start-up of a CLI simulation (issue #13: < 0.5 s after the first compile).

Each case is a fresh process (the start-up is what a user waits for each time), best of 5:

* baseline (named, the same run): ``python -c pass``, the interpreter alone;
* ``feeddrive --help``: the CLI's own imports;
* ``feeddrive simulate program`` of a two-line program: the fixed start-up of a simulation;
  a run this short takes the Python engine and never loads numba
  (``feeddrive.drive.simulate.SCALAR_WORK``);
* the same with the compiled engine forced (``SCALAR_WORK = 0``): what every simulation paid
  before, numba's import and cache load;
* the bundled test part (28 s of machine time, 5.6x10^4 channel-periods per piece).

Printed: seconds and the ratio to the baseline; the start-up's verdict against 0.5 s.

Run: python benchmarks/bench_startup.py
"""

import pathlib
import subprocess
import sys
import tempfile
import time

GOAL_S = 0.5
ROOT = pathlib.Path(__file__).resolve().parents[1]


def best(args: list[str], repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return min(times)


def cli(*args: str, compiled: bool = False) -> list[str]:
    pre = "import feeddrive.drive.simulate as s; s.SCALAR_WORK = 0\n" if compiled else ""
    code = (f"{pre}import sys\nfrom feeddrive.cli import main\nsys.argv = ['feeddrive', "
            f"*{list(args)!r}]\nmain()\n")
    return [sys.executable, "-c", code]


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        tiny = pathlib.Path(tmp) / "tiny.nc"
        tiny.write_text("G21 G90 F1000 M3 S1\nG1 X10\nG1 Y5\nM2\n")
        part = str(ROOT / "data" / "samples" / "testpart1.nc")
        best(cli("simulate", "program", str(tiny), compiled=True), repeat=1)  # compile once
        base = best([sys.executable, "-c", "pass"])
        print(f"baseline python -c pass: {base:.3f} s")
        cases = [("feeddrive --help", cli("--help")),
                 ("simulate program (2 lines)", cli("simulate", "program", str(tiny))),
                 ("  the same, compiled engine", cli("simulate", "program", str(tiny),
                                                     compiled=True)),
                 ("simulate program testpart1", cli("simulate", "program", part)),
                 ("  the same, compiled engine", cli("simulate", "program", part,
                                                     compiled=True))]
        results = {}
        for name, args in cases:
            t = best(args)
            results[name] = t
            print(f"{name:32s} {t:6.3f} s  {t / base:6.1f}x baseline")
        start = results["simulate program (2 lines)"]
        print(f"fixed start-up of a CLI simulation {start:.3f} s: "
              f"{'meets' if start < GOAL_S else 'misses'} the {GOAL_S:g} s goal")


if __name__ == "__main__":
    main()
