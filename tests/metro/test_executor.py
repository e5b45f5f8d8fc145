"""Executors give the same sweep results in any backend and chunking."""

import math
import os
import time

import numpy as np
import pytest

from feeddrive.machine.params import load_machine
from feeddrive.tune.objective import TuneTest, build_problem
from feeddrive.tune.search import evaluate_sets
from metro.errors import InputError
from metro.executor import (
    ItemError,
    ProcessExecutor,
    SerialExecutor,
    chunk_slices,
    describe_item,
    make_executor,
)

SETS = np.array([[40.0, 45.0, 0.0, 0.0, 0.0, 0.0],
                 [60.0, 60.0, 0.001, 0.001, 20.0, 20.0],
                 [90.0, 80.0, 0.002, 0.0, 50.0, 40.0]])


@pytest.fixture(scope="module")
def problem():
    # nonlinear loop (quantisation, friction): the hardest case for identical results
    return build_problem(load_machine("mazak-stx48"),
                         (TuneTest(kind="circle", radius_mm=4.0, feed_mm_min=3000.0),),
                         kv_min_per_s=40.0)


@pytest.fixture(scope="module")
def reference(problem):
    return evaluate_sets(problem, SETS, chunk_size=len(SETS))


def _distributed():
    """``distributed``, or a skip -- but never in CI, where the test extra installs it."""
    if os.environ.get("CI"):
        import distributed

        return distributed
    return pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def dask_client():
    distributed = _distributed()
    # two threads: two items run at once, so the order they finish in can differ from theirs
    with distributed.LocalCluster(n_workers=1, processes=False, threads_per_worker=2,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        yield client


def _sleep_then_return(seconds):
    time.sleep(seconds)
    return seconds


def _same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_chunk_slices():
    assert [c.tolist() for c in chunk_slices(5, 2)] == [[0, 1], [2, 3], [4]]
    assert chunk_slices(0, 3) == []
    with pytest.raises(InputError, match="chunk_size: expected an integer >= 1, got 0"):
        chunk_slices(3, 0)


def test_make_executor_choices():
    assert isinstance(make_executor("auto", n_chunks=1), SerialExecutor)
    with pytest.raises(InputError, match="backend: expected one of auto, serial, process, dask"):
        make_executor("threads")


def test_serial_chunking_is_exact(problem, reference):
    # one set per chunk (one batch each) == all sets in one batch, bit for bit
    _same(evaluate_sets(problem, SETS, chunk_size=1), reference)


def test_process_pool_same_results(problem, reference):
    with ProcessExecutor(max_workers=2) as ex:
        got = evaluate_sets(problem, SETS, chunk_size=2, executor=ex)
    _same(got, reference)


def test_distributed_installed_in_ci():
    # the test extra pulls in dask[distributed]: in CI the Dask tests run, none skips
    if not os.environ.get("CI"):
        pytest.skip("CI is not set: outside CI the Dask tests may skip without distributed")
    import distributed

    assert distributed.Client is not None


def test_dask_local_cluster_same_results(problem, reference, dask_client):
    from metro.executor import DaskExecutor

    ex = DaskExecutor(client=dask_client)
    got = evaluate_sets(problem, SETS, chunk_size=2, executor=ex)
    ex.close()  # not its client: the fixture's stays open
    assert dask_client.status == "running"
    _same(got, reference)


def test_dask_streams_results_as_they_finish(dask_client):
    from metro.executor import DaskExecutor

    ex = DaskExecutor(client=dask_client)
    t0 = time.perf_counter()
    ticks = []
    got = ex.map(_sleep_then_return, [1.0, 0.0, 0.0],
                 progress=lambda n: ticks.append((n, time.perf_counter() - t0)))
    assert got == [1.0, 0.0, 0.0]  # back in item order
    assert [n for n, _ in ticks] == [1, 1, 1]  # each item counted once
    # the quick items are reported while the 1 s one still runs (0.8 s: slack for a
    # loaded 2-core machine, the slow item takes >= 1 s)
    assert ticks[0][1] < 0.8
    assert ticks[-1][1] >= 1.0


def test_dask_failed_item_names_its_input(dask_client):
    from metro.executor import DaskExecutor

    ex = DaskExecutor(client=dask_client, describe=lambda x: f"x = {x}")
    with pytest.raises(ItemError) as info:
        ex.map(math.sqrt, [4.0, -1.0, 9.0])
    err = info.value
    assert str(err) == "x = -1.0: ValueError: math domain error"  # one line, no traceback
    assert (err.index, err.description, err.exit_code) == (1, "x = -1.0", 4)
    assert isinstance(err.__cause__, ValueError)  # the remote error, for --debug


def test_process_failed_item_names_its_input():
    with ProcessExecutor(max_workers=1) as ex, pytest.raises(
            ItemError, match=r"^-1\.0: ValueError: math domain error$"):
        ex.map(math.sqrt, [4.0, -1.0])


def test_failed_item_keeps_a_toolkit_exit_code(dask_client):
    from metro.executor import DaskExecutor

    with pytest.raises(ItemError) as info:
        DaskExecutor(client=dask_client).map(chunk_slices, [0])  # TypeError: not the toolkit's
    assert info.value.exit_code == 4
    with pytest.raises(ItemError, match=r"^0: chunk_size: expected an integer >= 1, got 0$") \
            as info:
        DaskExecutor(client=dask_client).map(_chunks_of_zero, [0])
    assert info.value.exit_code == 3  # InputError's code, as in a serial run


def _chunks_of_zero(n):
    return chunk_slices(n, 0)


def test_describe_item():
    assert describe_item(("a.dxf", 3, True)) == "a.dxf, 3, True"
    assert describe_item((object(), np.array([[1.0, 2.5e-3]]))) == "object, [[1, 0.0025]]"


def test_dask_errors(monkeypatch):
    _distributed()
    from metro.executor import DaskExecutor

    with pytest.raises(InputError, match="scheduler: cannot connect to tcp://127.0.0.1:1"):
        DaskExecutor(scheduler="tcp://127.0.0.1:1", timeout_s=0.5)
    with pytest.raises(InputError, match="scheduler: expected an address"):
        DaskExecutor()
    monkeypatch.setitem(__import__("sys").modules, "distributed", None)
    with pytest.raises(InputError, match=r"the Dask backend needs the optional extra"):
        DaskExecutor(scheduler="tcp://127.0.0.1:1")

