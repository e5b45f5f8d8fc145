"""Fuzz the reader commands of the three CLIs in a subprocess under resource limits (#18).

Damaged copies of the bundled samples (CSV, IGES, predicted.csv, DXF, PNG/JPEG/TIFF/BMP,
G-code; strategies in :mod:`tests.fuzz.strategies` and :mod:`tests.fuzz.image_strategies`)
go through ``metro report``, ``metro compare``, ``nesting analyze``, ``feeddrive program
info`` and ``feeddrive simulate program``, with ``--json``. One subprocess runs a batch of
invocations (:mod:`tests.fuzz.cli_runner`: one start-up of numpy, OpenCV and numba per
batch), with its CPU time and address space limited by ``resource.setrlimit`` and its wall
time by a timeout. The contract, for every invocation:

- exit 0, 1 or 4 (the mutation left a valid input) or 2/3 (refused), never 70 (internal
  error), never a signal (a crash or the memory limit hit in C code), never a hang;
- stderr holds only lines of ours (``prog: ...``): no traceback, no Python warning with its
  file path, no line a C library printed; a refusal (2 or 3) ends with one ``error:`` line,
  and exit 3 names the file;
- ``--json``: stdout is one JSON document when the command ran (0, 1), empty otherwise.

A few extreme but valid inputs (:data:`EXTREME`) run once. Derandomized in CI (CI=true,
``tests/conftest.py``); about 40 s on two cores, most of it the simulations.
"""

from __future__ import annotations

import json
import os
import re
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from tests.fuzz.image_strategies import damaged_image, sample_image
from tests.fuzz.strategies import SAMPLES, damaged

# inputs are whole files: hypothesis warns that their repr (for its report) is large
pytestmark = pytest.mark.filterwarnings(
    "ignore:Generating overly large repr:hypothesis.errors.HypothesisWarning")

RUNNER = Path(__file__).with_name("cli_runner.py")
ADDRESS_SPACE_BYTES = 2 << 30
"""The memory cap: 2 GiB of address space (numba's LLVM and the libraries take ~0.9 GiB;
the readers' documented working memory is ~1 GB)."""
CPU_SECONDS = 240
"""CPU time of one batch; the wall-time cap is :data:`JOB_SECONDS` per job."""
JOB_SECONDS = 45
ALLOWED = {0, 1, 2, 3, 4}

# no shrinking: one failing batch is reported with the file kept on disk and its job named
FUZZ = settings(max_examples=2, deadline=None, database=None,
                phases=[Phase.explicit, Phase.generate],
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])


def _limits() -> None:  # preexec_fn: runs in the child before exec
    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_BYTES, ADDRESS_SPACE_BYTES))
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_SECONDS, CPU_SECONDS))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run_batch(folder: Path, jobs: list[dict]) -> list[dict]:
    """Run ``jobs`` (``prog``, ``args``, ``files``: the inputs' names) in one limited
    subprocess; return each job with ``code``, ``stdout``, ``stderr`` and ``seconds``."""
    for i, job in enumerate(jobs):
        job["stdout"], job["stderr"] = str(folder / f"{i}.out"), str(folder / f"{i}.err")
    (folder / "jobs.json").write_text(json.dumps(jobs), encoding="utf-8")
    results = folder / "results.jsonl"
    env = {**os.environ, "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "COLUMNS": "100"}
    env.pop("PYTHONWARNINGS", None)  # the users' default filters
    try:
        proc = subprocess.run([sys.executable, str(RUNNER), str(folder / "jobs.json"),
                               str(results)], cwd=folder, env=env, preexec_fn=_limits,
                              capture_output=True, text=True,
                              timeout=JOB_SECONDS * len(jobs) + 30)
    except subprocess.TimeoutExpired:
        proc = None
    lines = [json.loads(ln) for ln in results.read_text().splitlines()] if results.exists() \
        else []
    done = {ln["done"]: ln for ln in lines if "done" in ln}
    started = [ln["start"] for ln in lines if "start" in ln]
    if proc is None or proc.returncode != 0 or len(done) != len(jobs):
        i = started[-1] if started else 0
        job = jobs[i]
        err = Path(job["stderr"]).read_text(errors="replace")[-2000:] \
            if Path(job["stderr"]).exists() else ""
        why = "timed out" if proc is None else f"runner exit {proc.returncode}"
        pytest.fail(f"{why} in job {i}: {job['prog']} {' '.join(job['args'])} (files kept in "
                    f"{folder}); stderr: {err}"
                    f"{'' if proc is None else proc.stderr[-2000:]}")
    for i, job in enumerate(jobs):
        job.update(code=done[i]["code"], seconds=done[i]["seconds"],
                   stdout=Path(job["stdout"]).read_text(errors="replace"),
                   stderr=Path(job["stderr"]).read_text(errors="replace"))
    return jobs


_PY_WARNING = re.compile(r"\w+(Warning|Error): |\.py:\d+|site-packages|Traceback")


def check_contract(job: dict) -> None:
    """The contract of the module docstring, for one finished job."""
    what = f"{job['prog']} {' '.join(job['args'])}"
    code, out, err = job["code"], job["stdout"], job["stderr"]
    assert code in ALLOWED, f"exit {code}: {what}\n{err}"
    assert job["seconds"] < JOB_SECONDS, f"{job['seconds']:.0f} s: {what}"
    lines = err.splitlines()
    strange = [ln for ln in lines if not ln.startswith(f"{job['prog']}")]
    assert not strange, f"lines not of ours on stderr: {what}\n{err}"
    leaked = [ln for ln in lines if _PY_WARNING.search(ln) and "error:" not in ln]
    assert not leaked, f"a Python warning or traceback leaked: {what}\n{err}"
    if code in (2, 3):
        assert lines and "error: " in lines[-1], f"no error line: {what}\n{err}"
        assert sum("error: " in ln for ln in lines) == 1, f"more than one error: {what}\n{err}"
    if code == 3:
        assert any(Path(f).name in lines[-1] for f in job["files"]), \
            f"exit 3 without the file's name: {what}\n{err}"
    if code in (0, 1):
        assert isinstance(json.loads(out), dict), f"not one JSON document: {what}"
    else:
        assert out.strip() == "", f"stdout after a failure: {what}\n{out[:500]}"


def run_and_check(folder: Path, jobs: list[dict]) -> list[dict]:
    folder.mkdir(parents=True, exist_ok=True)
    done = run_batch(folder, jobs)
    for job in done:
        check_contract(job)
    return done


def _write(folder: Path, name: str, data: bytes) -> str:
    path = folder / name
    path.write_bytes(data)
    return str(path)


def _predicted_circle() -> bytes:
    """A predicted.csv of one simulated D44 circle (as ``feeddrive study circle`` writes)."""
    from metro.io.predicted import PredictedContour, predicted_csv_text

    t = np.arange(400) * 1e-3
    a = t * (2 * np.pi / 0.39)
    p = PredictedContour(t_s=t, x_ref_mm=22 * np.cos(a), y_ref_mm=22 * np.sin(a),
                         x_mm=21.995 * np.cos(a), y_mm=21.99 * np.sin(a),
                         segment=np.zeros(400, int), contour_error_um=np.full(400, 7.5),
                         cut=np.ones(400, bool))
    return predicted_csv_text(p).encode("utf-8")


METRO = [("hole-d44.csv", ["--circle", "D44@0,0"]), ("hole-d44.igs", ["--circle", "D44@0,0"]),
         ("corner-inner.csv", ["--corner", "30,20:inner"]),
         ("corner-inner.igs", ["--corner", "30,20:inner"])]


@pytest.fixture(scope="module")
def batch_dir(tmp_path_factory):
    counter = iter(range(10**6))
    return lambda: tmp_path_factory.mktemp(f"batch{next(counter)}")


def test_metro_report_and_compare(batch_dir):
    raws = [(SAMPLES / n).read_bytes() for n, _ in METRO]
    predicted = _predicted_circle()
    measured = (SAMPLES / "hole-d44.csv").read_bytes()

    @FUZZ
    @given(st.tuples(*[st.lists(damaged(r), min_size=2, max_size=2) for r in raws]),
           st.lists(st.tuples(damaged(measured), damaged(predicted)), min_size=3, max_size=3))
    def run(reports, compares):
        folder, jobs = batch_dir(), []
        for (name, options), copies in zip(METRO, reports, strict=True):
            for k, data in enumerate(copies):
                path = _write(folder, f"{k}-{name}", data)
                jobs.append({"prog": "metro", "args": ["report", path, *options, "--json"],
                             "files": [path]})
        for k, (m, p) in enumerate(compares):
            mp, pp = _write(folder, f"m{k}.csv", m), _write(folder, f"p{k}-predicted.csv", p)
            jobs.append({"prog": "metro", "args": ["compare", mp, pp, "--json"],
                         "files": [mp, pp]})
        run_and_check(folder, jobs)

    run()


IMAGES = [("png", "lzw"), ("jpeg", "lzw"), ("tiff", "lzw"), ("tiff", "none"), ("bmp", "lzw")]


def test_nesting_analyze(batch_dir):
    dxf = (SAMPLES / "thesis-like.dxf").read_bytes()
    images = [sample_image(f, c) for f, c in IMAGES]
    suffix = {"png": "png", "jpeg": "jpg", "tiff": "tif", "bmp": "bmp"}

    @FUZZ
    @given(st.lists(damaged(dxf), min_size=3, max_size=3),
           st.tuples(*[damaged_image(raw) for raw in images]))
    def run(dxfs, damaged_images):
        folder, jobs = batch_dir(), []
        for k, data in enumerate(dxfs):
            path = _write(folder, f"plan{k}.dxf", data)
            jobs.append({"prog": "nesting", "args": ["analyze", path, "--json"],
                         "files": [path]})
        for k, ((fmt, _), data) in enumerate(zip(IMAGES, damaged_images, strict=True)):
            path = _write(folder, f"plan{k}.{suffix[fmt]}", data)
            jobs.append({"prog": "nesting", "args": ["analyze", path, "--sheet", "600x400",
                                                     "--json"], "files": [path]})
        run_and_check(folder, jobs)

    run()


PROGRAMS = ["testpart1.nc", "grbl_nameplate.nc", "plasma_flange.nc"]


def test_feeddrive_program_info_and_simulate(batch_dir):
    raws = [(SAMPLES / n).read_bytes() for n in PROGRAMS]

    @FUZZ
    @given(st.tuples(*[damaged(r) for r in raws]), st.tuples(*[damaged(r) for r in raws]))
    def run(for_info, for_simulate):
        folder, jobs = batch_dir(), []
        for name, data in zip(PROGRAMS, for_info, strict=True):
            path = _write(folder, f"info-{name}", data)
            jobs.append({"prog": "feeddrive", "args": ["program", "info", path, "--json"],
                         "files": [path]})
        for name, data in zip(PROGRAMS, for_simulate, strict=True):
            path = _write(folder, f"sim-{name}", data)
            jobs.append({"prog": "feeddrive", "args": ["simulate", "program", path, "--json"],
                         "files": [path]})
        run_and_check(folder, jobs)

    run()
