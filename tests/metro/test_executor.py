"""Executors give the same sweep results in any backend and chunking."""

import numpy as np
import pytest

from feeddrive.machine.params import load_machine
from feeddrive.tune.objective import TuneTest, build_problem
from feeddrive.tune.search import evaluate_sets
from metro.errors import InputError
from metro.executor import ProcessExecutor, SerialExecutor, chunk_slices, make_executor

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


def test_dask_local_cluster_same_results(problem, reference):
    distributed = pytest.importorskip("distributed")
    from metro.executor import DaskExecutor

    with distributed.LocalCluster(n_workers=1, processes=False, threads_per_worker=1,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        ex = DaskExecutor(client=client)
        got = evaluate_sets(problem, SETS, chunk_size=2, executor=ex)
        ex.close()
    _same(got, reference)


def test_dask_errors(monkeypatch):
    pytest.importorskip("distributed")
    from metro.executor import DaskExecutor

    with pytest.raises(InputError, match="scheduler: cannot connect to tcp://127.0.0.1:1"):
        DaskExecutor(scheduler="tcp://127.0.0.1:1", timeout_s=0.5)
    with pytest.raises(InputError, match="scheduler: expected an address"):
        DaskExecutor()
    monkeypatch.setitem(__import__("sys").modules, "distributed", None)
    with pytest.raises(InputError, match=r"the Dask backend needs the optional extra"):
        DaskExecutor(scheduler="tcp://127.0.0.1:1")
