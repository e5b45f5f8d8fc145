"""Scale-out on a real Dask cluster: a scheduler and worker processes on 127.0.0.1.

The fixture starts ``dask scheduler`` and two ``dask worker`` processes (``--nthreads 1``,
no dashboard, no nanny, so that each process id is the worker itself) with ports the OS
chooses (``--port 0``; the address comes back through ``--scheduler-file``), waits a
bounded time for them, and kills them by process id in its teardown, whether the tests
pass or not. The CLIs run against it and their numbers are compared with a serial run.

``feeddrive tune``, ``nesting batch`` and ``metro batch`` each run on the cluster and are
compared with their serial run.
"""

import csv
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from metro.clikit import CliState
from metro.resources import data_path

if not os.environ.get("CI"):  # in CI the test extra installs it: never skipped there
    pytest.importorskip("distributed")
import distributed  # noqa: E402

START_TIMEOUT_S = 60.0  # bounded start-up: a loaded 2-core machine imports slowly
SAMPLES = Path(data_path("samples"))
# a small sweep of the nonlinear loop (quantisation, friction): 130 sets in chunks of 4,
# so each batch of the search is spread over both workers; ~2 s serial
TUNE = ["tune", "--radius", "5", "--feed", "3000", "--kv-range", "20", "120", "--grid", "3",
        "--maxiter", "2", "--popsize", "5", "--chunk-size", "4", "--json"]
BROKEN_DXF = b"0\nSECTION\n2\nENTITIES\n0\nLINE\n8\n0\n10\nnot-a-number\n"


class Cluster:
    """Processes of a local Dask cluster, started and stopped by process id."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.procs: list[subprocess.Popen] = []
        self.address = ""
        self.client: distributed.Client | None = None

    def _spawn(self, name: str, args: list[str]) -> subprocess.Popen:
        log = open(self.folder / f"{name}.log", "wb")  # closed in kill() / stop()
        proc = subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=log,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=True)
        proc.log = log  # type: ignore[attr-defined]
        proc.name = name  # type: ignore[attr-defined]
        self.procs.append(proc)
        return proc

    def _failed(self, what: str) -> None:
        logs = "\n".join(f"--- {p.name} (exit {p.poll()}):\n"
                         + (self.folder / f"{p.name}.log").read_text(errors="replace")[-2000:]
                         for p in self.procs)
        pytest.fail(f"{what}\n{logs}")

    def start_scheduler(self) -> None:
        file = self.folder / "scheduler.json"
        proc = self._spawn("scheduler", [
            "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
            "--scheduler-file", str(file),
            # a safety net should the teardown never run (the test process killed)
            "--idle-timeout", "600s"])
        deadline = time.monotonic() + START_TIMEOUT_S
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                self.address = json.loads(file.read_text())["address"]
                return
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        self._failed(f"dask scheduler did not start within {START_TIMEOUT_S} s")

    def start_worker(self, name: str) -> subprocess.Popen:
        return self._spawn(name, [
            "worker", self.address, "--name", name, "--nthreads", "1", "--no-nanny",
            "--no-dashboard", "--host", "127.0.0.1",
            # a worker that loses its scheduler exits instead of waiting forever
            "--death-timeout", "60"])

    def wait_for_workers(self, client: distributed.Client, n: int) -> None:
        try:
            client.wait_for_workers(n, timeout=START_TIMEOUT_S)
        except TimeoutError:
            self._failed(f"{n} dask workers did not start within {START_TIMEOUT_S} s")

    def kill(self, proc: subprocess.Popen) -> None:
        """SIGKILL one process by its id and reap it."""
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        proc.log.close()  # type: ignore[attr-defined]

    def stop(self) -> None:
        """Workers first, then the scheduler: SIGTERM, SIGKILL after 5 s."""
        for proc in reversed(self.procs):
            if proc.poll() is None:
                os.kill(proc.pid, signal.SIGTERM)
        for proc in reversed(self.procs):
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.kill(proc)
            proc.log.close()  # type: ignore[attr-defined]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    c = Cluster(tmp_path_factory.mktemp("dask"))
    try:
        c.start_scheduler()
        c.start_worker("worker-1")
        c.start_worker("worker-2")
        with distributed.Client(c.address, timeout=START_TIMEOUT_S) as client:
            c.wait_for_workers(client, 2)
            c.client = client
            yield c
    finally:
        c.stop()


def invoke(cli_module: str, args: list[str]):
    if cli_module == "feeddrive":
        from feeddrive.cli import cli
    elif cli_module == "metro":
        from metro.cli import cli
    else:
        from nesting.cli import cli
    return CliRunner().invoke(cli, args, obj=CliState(cli_module))


def _rows(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


def _executed(client: distributed.Client) -> dict[str, int]:
    return client.run(lambda dask_worker: dask_worker.state.executed_count)


def test_executor_beside_another_client_does_not_stall(cluster):
    # distributed.as_completed waits on the default client's loop unless given one: with
    # another client open in the process (here the fixture's), each result of the
    # executor's own client took ~2 s
    from metro.executor import DaskExecutor

    with DaskExecutor(scheduler=cluster.address) as ex:
        ex.map(abs, [-1])  # the workers have seen the function
        t0 = time.perf_counter()
        assert ex.map(abs, [-1, -2, -3]) == [1, 2, 3]
        # 1 s: ~0.05 s when right, >= 2 s with the stall; slack for a loaded machine
        assert time.perf_counter() - t0 < 1.0


def test_tune_on_the_cluster_equals_serial(cluster):
    serial = invoke("feeddrive", TUNE)
    assert serial.exit_code == 0, serial.output
    before = _executed(cluster.client)
    dask = invoke("feeddrive", [*TUNE, "--scheduler", cluster.address])
    assert dask.exit_code == 0, dask.output
    # identical numbers: every chunk is the same deterministic batch wherever it runs
    assert json.loads(dask.stdout) == json.loads(serial.stdout)
    after = _executed(cluster.client)
    ran = {addr: after[addr] - before.get(addr, 0) for addr in after}
    assert len(ran) == 2 and all(n > 0 for n in ran.values()), ran  # both workers worked


def test_batch_on_the_cluster_equals_serial(cluster, tmp_path):
    for f in sorted(SAMPLES.glob("*.dxf")):
        shutil.copy(f, tmp_path / f.name)
    (tmp_path / "broken.dxf").write_bytes(BROKEN_DXF)
    pattern = str(tmp_path / "*.dxf")
    serial = invoke("nesting", ["batch", pattern, "--backend", "serial"])
    dask = invoke("nesting", ["batch", pattern, "--scheduler", cluster.address])
    assert serial.exit_code == dask.exit_code == 3, dask.output  # the broken file: input error
    assert dask.stdout == serial.stdout  # the CSV, number for number
    rows = _rows(dask.stdout)
    assert [Path(r["file"]).name for r in rows] == ["broken.dxf", "large-plan.dxf",
                                                     "thesis-like.dxf"]
    assert [r["status"] for r in rows] == ["failed", "ok", "ok"]
    assert rows[2]["utilisation_percent"].startswith("60.23")  # the README's 60.24 %
    # the failed plan is named with its input, in one line, not a remote traceback
    errors = [ln for ln in dask.stderr.splitlines() if ln.startswith("nesting: error:")]
    assert len(errors) == 1 and str(tmp_path / "broken.dxf") in errors[0], dask.stderr
    assert "Traceback" not in dask.stderr
    assert "nesting: 2 of 3 plan(s) analysed, 1 failed" in dask.stderr


def test_worker_killed_mid_run(cluster, tmp_path):
    n_files = 24
    for i in range(n_files):
        src = SAMPLES / ("large-plan.dxf" if i % 2 else "thesis-like.dxf")
        shutil.copy(src, tmp_path / f"plan-{i:02d}.dxf")
    serial = invoke("nesting", ["batch", str(tmp_path)])
    assert serial.exit_code == 0, serial.output

    victim = cluster.start_worker("victim")
    cluster.wait_for_workers(cluster.client, 3)
    victim_addr = next(a for a, w in cluster.client.scheduler_info()["workers"].items()
                       if w["name"] == "victim")
    out = tmp_path / "out"
    out.mkdir()
    batch = subprocess.Popen(
        [sys.executable, "-c", "from nesting.cli import main; main()", "batch",
         str(tmp_path), "--scheduler", cluster.address, "--csv", str(out / "summary.csv")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + START_TIMEOUT_S
        while not cluster.client.processing(workers=[victim_addr]).get(victim_addr):
            assert batch.poll() is None, "the batch ended before the victim got a plan"
            assert time.monotonic() < deadline, "the victim worker never got a plan"
            time.sleep(0.02)
        cluster.kill(victim)  # while it holds a plan: the scheduler runs it again elsewhere
        assert batch.poll() is None  # mid-run
        stdout, stderr = batch.communicate(timeout=START_TIMEOUT_S)
    finally:
        if batch.poll() is None:
            batch.kill()
            batch.wait()
    assert batch.returncode == 0, stderr.decode()
    assert stdout == b""
    rows = _rows((out / "summary.csv").read_text())
    # every plan once, in file order, with the serial numbers
    assert [Path(r["file"]).name for r in rows] == [f"plan-{i:02d}.dxf" for i in range(n_files)]
    assert rows == _rows(serial.stdout)
    assert f"nesting: {n_files} of {n_files} plan(s) analysed" in stderr.decode()
    assert victim_addr not in cluster.client.scheduler_info()["workers"]


def test_metro_batch_on_the_cluster_equals_serial(cluster, tmp_path):
    # metro batch (issue 16) on the same cluster: five measured holes of known diameters
    import numpy as np

    from metro.samples import HoleSample

    for i, d in enumerate((44.00, 44.01, 44.02, 44.03, 44.04), start=1):
        s = HoleSample(diameter_mm=d, center_mm=(0.0, 0.0), radius_error_um=0.0, noise_um=0.5,
                       lag_difference_ms=0.0, spike_um=0.0, angle_jitter_deg=0.0)
        np.savetxt(tmp_path / f"part{i}.csv", s.points(), delimiter=",", fmt="%.6f")
    (tmp_path / "broken.csv").write_text("hello\n", encoding="utf-8")
    args = ["batch", str(tmp_path / "*.csv"), "--circle", "D44", "--diameter-tol-um", "50",
            "--json"]
    serial = invoke("metro", [*args, "--backend", "serial"])
    dask = invoke("metro", [*args, "--scheduler", cluster.address])
    assert serial.exit_code == dask.exit_code == 3, dask.output  # the broken file (exit 3)
    a, b = json.loads(serial.stdout), json.loads(dask.stdout)
    assert a["statistics"] == b["statistics"] and a["parts"] == b["parts"]
    assert "Traceback" not in dask.stderr and "broken.csv" in dask.stderr
