"""Benchmark: the G-code reader stays linear in program length (10^6 lines in < 10 s).

The programs: real CAM output from the corpus (tests/data/gcode/programs: CamBam, an
Inkscape gcodetools engraving), repeated to 10^4, 10^5 and 10^6 lines (every copy is run: a
program that ended early would fail the benchmark). Baseline (named, measured in the same
process): reading the text and splitting it into lines - what any reader must do. Printed:
seconds, microseconds per line, the ratio to the baseline, and whether the per-line cost
stays flat (linear) and the 10^6-line program reads in under 10 s.

Run: python benchmarks/bench_gcode_reader.py [--quick]   (--quick: up to 10^5 lines)
"""

import sys
import time
from pathlib import Path

from feeddrive.cnc.gcode import parse_gcode

GOAL_S = 10.0
CORPUS = Path(__file__).resolve().parents[1] / "tests" / "data" / "gcode" / "programs"


def program(lines: int, name: str) -> str:
    """The program ``name`` repeated to ``lines`` lines: its end (M2, M30) and its '%' tape
    marks dropped, so that every copy runs (checked in main)."""
    body = [ln for ln in (CORPUS / name).read_text(errors="replace").splitlines()
            if "M2" not in ln.upper().split(";")[0] and "M30" not in ln.upper()
            and ln.strip() != "%"]
    out = []
    while len(out) < lines:
        out.extend(body)
    return "\n".join(out[:lines]) + "\nM2\n"


def best(fn, repeat: int) -> tuple[float, object]:
    """The shortest of ``repeat`` runs of ``fn`` [s], and its result."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return min(times), result


def main() -> None:
    sizes = (10_000, 100_000) if "--quick" in sys.argv else (10_000, 100_000, 1_000_000)
    for name in ("cambam_gates_combined.nc", "gcodetools_mathematics.gcode"):
        per_line = []
        for n in sizes:
            text = program(n, name)
            repeat = 3 if n <= 100_000 else 1
            base, _ = best(text.splitlines, repeat)
            t, prog = best(lambda text=text: parse_gcode(text, dialect="linuxcnc"), repeat)
            if prog.end != "M2" or any(p.code == "after-end" for p in prog.problems):
                raise SystemExit(f"{name}: the repeated program ended early ({prog.end}): "
                                 "the benchmark would time the tokenizer only")
            per_line.append(t / n)
            print(f"{name:32s} {n:>9d} lines: {t:7.2f} s  {t / n * 1e6:6.2f} us/line  "
                  f"{t / base:8.0f}x splitlines (baseline {base * 1e3:.1f} ms), "
                  f"{len(prog.items)} moves and dwells")
        flat = max(per_line) / min(per_line)
        print(f"  per-line cost ratio largest/smallest: {flat:.2f} (linear: close to 1)")
        if sizes[-1] == 1_000_000:
            print(f"  10^6 lines in {per_line[-1] * 1e6:.2f} s: "
                  f"{'meets' if per_line[-1] * 1e6 < GOAL_S else 'misses'} the {GOAL_S:g} s goal")


if __name__ == "__main__":
    main()
