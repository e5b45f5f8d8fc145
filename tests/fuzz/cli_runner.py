"""Run many CLI invocations in one process, as the console scripts run them (issue #18).

Used by ``test_fuzz_cli.py`` as ``python cli_runner.py JOBS.json RESULTS.jsonl`` in a
subprocess whose CPU time and address space are limited (``resource.setrlimit``): one
process start (numpy, OpenCV, numba) serves a whole batch of damaged inputs.

Each job of ``JOBS.json`` is ``{"prog": "metro", "args": [...], "stdout": PATH,
"stderr": PATH}``. The job runs through :func:`metro.clikit.run`'s path (the group's
``main`` with a fresh state and SIGTERM handling) with file descriptors 1 and 2 sent to
its files, so that what a C library writes is caught too. Python's warnings keep their
default filters, reset before each job (a warning shown by an earlier job is shown again).
Before a job starts, ``{"start": i}`` is appended to RESULTS.jsonl; after it ends,
``{"done": i, "code": exit code, "seconds": wall time}``: a hang or a crash of the process
(a memory limit hit in C code) names the job that was running.
"""

from __future__ import annotations

import importlib
import json
import os
import sys
import time
import warnings


def _run_one(prog: str, args: list[str]) -> int:
    from metro.clikit import CliState, install_sigterm_handler

    group = importlib.import_module(f"{prog}.cli").cli
    install_sigterm_handler()
    try:
        group.main(args=args, prog_name=prog, obj=CliState(prog), standalone_mode=True)
    except SystemExit as exc:
        code = exc.code
        return code if isinstance(code, int) else (0 if code is None else 1)
    return 0


def main(jobs_path: str, results_path: str) -> None:
    with open(jobs_path, encoding="utf-8") as fh:
        jobs = json.load(fh)
    saved_out, saved_err = os.dup(1), os.dup(2)
    with open(results_path, "a", encoding="utf-8") as results:
        for i, job in enumerate(jobs):
            results.write(json.dumps({"start": i}) + "\n")
            results.flush()
            sys.stdout.flush()
            sys.stderr.flush()
            out = os.open(job["stdout"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            err = os.open(job["stderr"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            os.dup2(out, 1)
            os.dup2(err, 2)
            os.close(out)
            os.close(err)
            t0 = time.perf_counter()
            try:
                with warnings.catch_warnings():  # fresh "once per location" registries
                    code = _run_one(job["prog"], job["args"])
            finally:
                sys.stdout.flush()
                sys.stderr.flush()
                os.dup2(saved_out, 1)
                os.dup2(saved_err, 2)
            results.write(json.dumps({"done": i, "code": code,
                                      "seconds": time.perf_counter() - t0}) + "\n")
            results.flush()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
