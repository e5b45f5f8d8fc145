"""Run a sweep in chunks: in-process, in local processes, or on a Dask cluster.

Shared by all three packages (``feeddrive tune`` sweeps, ``nesting batch`` plans); it
lives in metro, the package the other two already build on (see :mod:`metro.clikit`).

A sweep (many parameter sets, tests or programs) is cut into chunks; each chunk is one
call of a module-level function (picklable) and the results come back **in the order
of the chunks**, whichever backend ran them, so a sweep gives the same numbers either
way (the chunk function must be deterministic, as the batch simulator is).

Results stream back as they finish (``concurrent.futures.as_completed``,
``distributed.as_completed``): ``progress`` is called once per finished item, in the
order they finish, so a progress bar moves while slow items still run; the list is
put back in item order at the end. A worker that dies is replaced by the Dask scheduler
(its lost items run again on another worker; each item's result is taken once).

A failed item of the process and Dask backends raises :class:`ItemError`, which names
the item (``describe(item)``: a file name, a parameter set) and the error in one line,
not the remote traceback (that stays in ``__cause__`` for ``--debug``); the serial
backend raises the item's own exception in this process.

Backends (:func:`make_executor`)
--------------------------------
``"serial"``
    In this process, one chunk after the other (the default for small jobs: no start-up
    cost, no pickling).
``"process"``
    :class:`concurrent.futures.ProcessPoolExecutor` with ``max_workers`` processes
    (default: the CPU count).
``"dask"``
    A ``distributed.Client``: ``scheduler="tcp://host:8786"`` connects to a running
    scheduler, an existing ``Client`` or ``LocalCluster`` may be passed as ``client``.
    Needs the optional extra ``pip install .[distributed]`` (``dask[distributed]``).
``"auto"``
    ``"dask"`` when a scheduler or client is given, else ``"serial"`` for at most
    ``serial_max_chunks`` chunks, else ``"process"``.

Example
-------
>>> ex = make_executor("serial")
>>> ex.map(abs, [-1, 2, -3])
[1, 2, 3]
>>> [c.tolist() for c in chunk_slices(5, 2)]
[[0, 1], [2, 3], [4]]
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from metro.errors import ComputationError, InputError

__all__ = ["BACKENDS", "Executor", "SerialExecutor", "ProcessExecutor", "DaskExecutor",
           "ItemError", "make_executor", "chunk_slices", "describe_item"]

log = logging.getLogger(__name__)

BACKENDS = ("auto", "serial", "process", "dask")


class ItemError(ComputationError):
    """One item of a sweep or batch failed on a worker (exit 4, or the item's own code).

    The message names the item and the error: ``large-plan.dxf: ValueError: ...``.
    ``index`` is the item's position, ``description`` what ``describe`` said of it.
    """

    def __init__(self, message: str, *, index: int, description: str,
                 exit_code: int = 4) -> None:
        super().__init__(message)
        self.index = index
        self.description = description
        self.exit_code = exit_code


def describe_item(item: Any) -> str:
    """A short description of an item for an error message (the default ``describe``).

    Strings and paths as they are, arrays with :func:`numpy.array2string` (summarised
    beyond 24 numbers), other objects by their type; tuples element by element.
    """
    if isinstance(item, tuple):
        return ", ".join(describe_item(x) for x in item)
    if isinstance(item, str | os.PathLike | int | float | bool):
        return str(item)
    if isinstance(item, np.ndarray):
        return np.array2string(item, threshold=24, separator=", ", max_line_width=10**6,
                               formatter={"float_kind": lambda v: f"{v:.6g}"})
    return type(item).__name__


def _item_error(index: int, n: int, item: Any, exc: BaseException,
                describe: Callable[[Any], str] | None) -> ItemError:
    try:
        desc = (describe or describe_item)(item)
    except Exception:  # noqa: BLE001 - a failed description must not hide the error
        desc = f"item {index + 1} of {n}"
    text = " ".join(str(exc).split())
    code = getattr(exc, "exit_code", None)
    if not isinstance(code, int):
        code = 4
        text = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    return ItemError(f"{desc}: {text}", index=index, description=desc, exit_code=code)


def chunk_slices(n_items: int, chunk_size: int) -> list[NDArray[np.intp]]:
    """Index arrays cutting ``range(n_items)`` into consecutive chunks of ``chunk_size``."""
    if int(chunk_size) != chunk_size or chunk_size < 1:
        raise InputError(f"chunk_size: expected an integer >= 1, got {chunk_size!r}")
    idx = np.arange(int(n_items))
    return [idx[i:i + int(chunk_size)] for i in range(0, int(n_items), int(chunk_size))]


class Executor:
    """Interface: ``map(fn, items, progress=None) -> list`` in the order of ``items``.

    ``progress`` is called with the number of finished items (1) as each one finishes,
    in the order they finish (for a progress bar). ``describe(item) -> str`` names an
    item in an :class:`ItemError` (default :func:`describe_item`). ``close()`` releases
    workers; executors are context managers.
    """

    name = "base"
    describe: Callable[[Any], str] | None = None

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any], *,
            progress: Callable[[int], None] | None = None) -> list[Any]:
        raise NotImplementedError

    def close(self) -> None:
        """Release the workers (nothing for the serial executor)."""

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SerialExecutor(Executor):
    """Chunks one after the other in this process."""

    name = "serial"

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any], *,
            progress: Callable[[int], None] | None = None) -> list[Any]:
        out = []
        for item in items:
            out.append(fn(item))
            if progress is not None:
                progress(1)
        return out


class ProcessExecutor(Executor):
    """Chunks in a :class:`concurrent.futures.ProcessPoolExecutor`."""

    name = "process"

    def __init__(self, max_workers: int | None = None, *,
                 describe: Callable[[Any], str] | None = None) -> None:
        if max_workers is not None and (int(max_workers) != max_workers or max_workers < 1):
            raise InputError(f"max_workers: expected an integer >= 1, got {max_workers!r}")
        self.max_workers = int(max_workers or os.cpu_count() or 1)
        self.describe = describe
        self._pool = None

    def _get_pool(self):  # noqa: ANN202
        if self._pool is None:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            # spawn: no fork of a process that may hold threads (BLAS, tqdm)
            ctx = multiprocessing.get_context("spawn")
            self._pool = ProcessPoolExecutor(max_workers=self.max_workers, mp_context=ctx)
        return self._pool

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any], *,
            progress: Callable[[int], None] | None = None) -> list[Any]:
        from concurrent.futures import as_completed

        items = list(items)
        pool = self._get_pool()
        futures = {pool.submit(fn, item): i for i, item in enumerate(items)}
        out: list[Any] = [None] * len(items)
        try:
            for fut in as_completed(futures):  # as they finish
                i = futures[fut]
                exc = fut.exception()
                if exc is not None:
                    raise _item_error(i, len(items), items[i], exc, self.describe) from exc
                out[i] = fut.result()
                if progress is not None:
                    progress(1)
        finally:
            for fut in futures:
                fut.cancel()
        return out

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


class DaskExecutor(Executor):
    """Chunks on a Dask ``distributed`` cluster (scheduler address or a client)."""

    name = "dask"

    def __init__(self, *, scheduler: str | None = None, client: Any = None,
                 timeout_s: float = 10.0, describe: Callable[[Any], str] | None = None
                 ) -> None:
        self.describe = describe
        try:
            from distributed import Client
        except ImportError:
            raise InputError("scheduler: the Dask backend needs the optional extra: "
                             "pip install 'laserkit[distributed]' (dask[distributed])"
                             ) from None
        self._own = client is None
        if client is None:
            if not scheduler:
                raise InputError("scheduler: expected an address such as tcp://host:8786")
            try:
                client = Client(scheduler, timeout=timeout_s)
            except OSError as exc:
                raise InputError(f"scheduler: cannot connect to {scheduler}: {exc}") from None
        elif not isinstance(client, Client):
            client = Client(client)  # a LocalCluster or another cluster object
            self._own = True
        self.client = client

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any], *,
            progress: Callable[[int], None] | None = None) -> list[Any]:
        from distributed import as_completed

        items = list(items)
        # pure=False: every item is its own task, even when two items are equal
        futures = [self.client.submit(fn, item, pure=False) for item in items]
        index = {fut.key: i for i, fut in enumerate(futures)}
        out: list[Any] = [None] * len(items)
        done = [False] * len(items)
        try:
            # this client's loop: as_completed defaults to the default client's, and with
            # another client in the process (a caller's, a test's) each wait then stalls
            for fut in as_completed(futures, loop=self.client.loop):  # as they finish, once
                i = index[fut.key]
                if fut.status == "error":
                    exc = fut.exception()
                    raise _item_error(i, len(items), items[i], exc, self.describe) from exc
                if fut.status != "finished":  # cancelled: the cluster gave the task up
                    raise _item_error(i, len(items), items[i],
                                      ComputationError(f"task {fut.status} on the Dask cluster"),
                                      self.describe)
                out[i] = fut.result()
                done[i] = True
                if progress is not None:
                    progress(1)
        finally:
            self.client.cancel([f for f, d in zip(futures, done, strict=True) if not d])
        return out

    def close(self) -> None:
        if self._own:
            self.client.close()


def make_executor(backend: str = "auto", *, n_chunks: int | None = None,
                  max_workers: int | None = None, scheduler: str | None = None,
                  client: Any = None, serial_max_chunks: int = 2,
                  describe: Callable[[Any], str] | None = None) -> Executor:
    """Choose an executor (see the module docstring).

    Parameters
    ----------
    backend : {"auto", "serial", "process", "dask"}
    n_chunks : int, optional
        Number of chunks of the job (for ``"auto"``).
    max_workers : int, optional
        Processes of the ``"process"`` backend.
    scheduler : str, optional
        Dask scheduler address (``tcp://host:8786``).
    client : distributed.Client or cluster, optional
        An existing Dask client or cluster (tests: ``LocalCluster(processes=False)``).
    serial_max_chunks : int
        ``"auto"`` runs up to this many chunks in-process.
    describe : callable, optional
        ``describe(item) -> str``: how an :class:`ItemError` names a failed item (a file
        name, a parameter set); default :func:`describe_item`.

    Raises
    ------
    InputError
        Unknown backend (the message lists the valid ones); Dask missing or unreachable.
    """
    if backend not in BACKENDS:
        raise InputError(f"backend: expected one of {', '.join(BACKENDS)}, got {backend!r}")
    if backend == "auto":
        if scheduler or client is not None:
            backend = "dask"
        elif n_chunks is not None and n_chunks <= serial_max_chunks:
            backend = "serial"
        elif (os.cpu_count() or 1) < 2:
            backend = "serial"
        else:
            backend = "process"
    log.debug("executor: %s", backend)
    if backend == "serial":
        return SerialExecutor()
    if backend == "process":
        return ProcessExecutor(max_workers, describe=describe)
    return DaskExecutor(scheduler=scheduler, client=client, describe=describe)


def run_chunked(fn: Callable[[Any], Any], chunks: Sequence[Any], *,
                executor: Executor | None = None,
                progress: Callable[[int], None] | None = None) -> list[Any]:
    """``executor.map(fn, chunks)`` with the serial executor as the default."""
    ex = executor or SerialExecutor()
    return ex.map(fn, chunks, progress=progress)
