"""Atomic output files: a file or a figure written through a temporary file and a rename,
a report folder that appears only when the block writing it succeeds.

A failed or interrupted run leaves nothing half-written. Library code (the point writers,
the samples) uses :func:`atomic_write`; the commands use :func:`report_folder`,
:func:`check_new_output` and :func:`save_figure` (through :mod:`metro.output`).

Concurrent runs: the final step of :func:`report_folder` (and of :func:`atomic_write` with
``exclusive=True``) is a rename onto a path that must not exist: ``renameat2`` with
``RENAME_NOREPLACE`` on Linux, a hard link for files; where neither is available, a check
just before ``os.rename`` (which never replaces a non-empty folder). Of two runs into the same
``--out`` the second to finish fails with a usage error (exit 2). Temporaries are named
``.<name>.<8 characters>.tmp`` (``.old`` while an ``--overwrite`` moves the previous report
aside) beside the target; ours older than :data:`STALE_AFTER_S` (left by a killed run) are
removed by the next run into the same target.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import os
import re
import shutil
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

import click

#: Temporaries of our own (see the module docstring) older than this are removed, in s.
STALE_AFTER_S = 3600.0
_RENAME_NOREPLACE = 1
_AT_FDCWD = -100


@functools.cache
def _umask() -> int:
    """The process's umask (read once: ``os.umask`` can only be read by setting it)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def chmod_default(path: str | os.PathLike, *, folder: bool = False) -> None:
    """Give a ``mkstemp``/``mkdtemp`` file (0600) or folder (0700) the usual umask mode."""
    os.chmod(path, (0o777 if folder else 0o666) & ~_umask())


def _exists_error(path: Path, *, meanwhile: bool = False) -> click.UsageError:
    when = " (written by another run meanwhile)" if meanwhile else ""
    return click.UsageError(f"{path} exists{when}; pass --overwrite to replace it")


def _named(exc: OSError, path: Path) -> OSError:
    """``exc`` naming ``path`` (the target) instead of our hidden temporary."""
    return type(exc)(exc.errno, exc.strerror or str(exc), str(path))


def _is_ours(name: str, target: str) -> bool:
    """True for a temporary of ours for ``target``: ``.<target>.<8 chars>.tmp`` or ``.old``
    (``mkstemp``/``mkdtemp`` use 8 characters of ``[a-z0-9_]``)."""
    return re.fullmatch(rf"\.{re.escape(target)}\.[a-z0-9_]{{8}}\.(?:tmp|old)", name) is not None


def clean_stale(path: str | os.PathLike, *, older_than_s: float = STALE_AFTER_S) -> list[Path]:
    """Remove the temporaries of ours for ``path`` older than ``older_than_s``; return them.

    Only names of our pattern for this very target are touched (see the module docstring);
    a run still writing keeps its fresh temporary. Errors are ignored (best effort).
    """
    path = Path(path)
    parent = path.parent
    removed = []
    cutoff = time.time() - older_than_s
    try:
        entries = list(os.scandir(parent))
    except OSError:
        return removed
    for entry in entries:
        if not _is_ours(entry.name, path.name):
            continue
        try:
            if entry.stat(follow_symlinks=False).st_mtime > cutoff:
                continue
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(entry.path)
            else:
                os.unlink(entry.path)
            removed.append(Path(entry.path))
        except OSError:
            continue
    return removed


@functools.cache
def _renameat2() -> Any:
    """libc's ``renameat2`` (Linux, glibc 2.28+) through ctypes, or None."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        func = libc.renameat2
    except (OSError, AttributeError):
        return None
    func.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                     ctypes.c_uint]
    func.restype = ctypes.c_int
    return func


def rename_exclusive(src: str | os.PathLike, dst: str | os.PathLike) -> None:
    """Rename ``src`` (a file or folder) to ``dst``, which must not exist.

    Raises ``FileExistsError`` when ``dst`` exists (also when it appeared a moment ago):
    ``renameat2(RENAME_NOREPLACE)`` where the system has it, a hard link for a file, and
    for a folder otherwise a check just before the rename.
    """
    src, dst = os.fspath(src), os.fspath(dst)
    func = _renameat2()
    if func is not None:
        import ctypes

        if func(_AT_FDCWD, os.fsencode(src), _AT_FDCWD, os.fsencode(dst),
                _RENAME_NOREPLACE) == 0:
            return
        err = ctypes.get_errno()
        if err not in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
            raise OSError(err, os.strerror(err), dst) if err != errno.EEXIST else \
                FileExistsError(err, os.strerror(err), dst)
    if not os.path.isdir(src):
        try:
            os.link(src, dst)  # fails with EEXIST: the exclusive step for a file
        except FileExistsError:
            raise
        except OSError:
            pass  # no hard links here (some file systems): fall back to the check
        else:
            os.unlink(src)
            return
    if os.path.lexists(dst):
        raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), dst)
    os.rename(src, dst)


def atomic_write(path: str | os.PathLike, data: str | bytes, *, exclusive: bool = False) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename
    (:func:`atomic_stream`)."""
    with atomic_stream(path, binary=isinstance(data, bytes), exclusive=exclusive) as fh:
        fh.write(data)
    return Path(path)


@contextlib.contextmanager
def atomic_stream(path: str | os.PathLike, *, binary: bool = False,
                  exclusive: bool = False) -> Iterator[IO[Any]]:
    """An open file (UTF-8 text, or ``binary``) whose content becomes ``path`` when the
    block ends: written to a temporary file in the same folder, then renamed; on an error
    nothing is left behind. For writers that stream (never one string of a whole file).

    With ``exclusive`` the final step refuses a ``path`` that exists (also one another run
    wrote meanwhile) with a usage error (exit 2) instead of replacing it. Stale temporaries
    of ours for ``path`` are removed first (see :func:`clean_stale`). An error creating the
    temporary names ``path``.
    """
    path = Path(path)
    clean_stale(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise _named(exc, path) from None
    try:
        text_args = {} if binary else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, "wb" if binary else "w", **text_args) as fh:
            yield fh
        chmod_default(tmp)
        if exclusive:
            try:
                rename_exclusive(tmp, path)
            except FileExistsError:
                raise _exists_error(path, meanwhile=True) from None
        else:
            os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def check_new_output(path: Path | None, overwrite: bool) -> None:
    """Raise a usage error (exit 2) if ``path`` exists and ``--overwrite`` was not given."""
    if path is not None and path.exists() and not overwrite:
        raise _exists_error(path)


@contextlib.contextmanager
def report_folder(out_dir: str | os.PathLike, *, overwrite: bool = False) -> Iterator[Path]:
    """Yield a temporary folder that becomes ``out_dir`` only if the block succeeds.

    The temporary folder sits beside ``out_dir`` (same file system), so the final
    step is a rename. On any exception (also Ctrl-C and SIGTERM, see
    :mod:`metro.clikit`) it is removed and ``out_dir`` is left as it was: a failed run
    leaves no half-written report. An existing ``out_dir`` is refused (exit 2) unless
    ``overwrite``, at the start and again at the final rename, which never replaces a
    folder another run wrote meanwhile (:func:`rename_exclusive`). Stale temporaries of
    ours are removed first (:func:`clean_stale`); an error creating the temporary folder
    names ``out_dir``.
    """
    out_dir = Path(out_dir)
    check_new_output(out_dir, overwrite)
    parent = out_dir.resolve().parent
    if not parent.is_dir():
        why = "is not a folder" if parent.exists() else "does not exist"
        raise click.UsageError(f"cannot write {out_dir}: {parent} {why}")
    target = parent / out_dir.name
    clean_stale(target)
    try:
        tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{out_dir.name}.", suffix=".tmp"))
    except OSError as exc:
        raise _named(exc, out_dir) from None
    try:
        chmod_default(tmp, folder=True)
        yield tmp
        _finish_folder(tmp, target, out_dir, overwrite=overwrite)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _finish_folder(tmp: Path, target: Path, shown: Path, *, overwrite: bool) -> None:
    """Rename ``tmp`` onto ``target`` exclusively; with ``overwrite`` move an existing
    ``target`` aside first (a few tries: another overwriting run may be racing)."""
    for _ in range(5):
        if overwrite and os.path.lexists(target):
            old = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.",
                                        suffix=".old"))
            try:
                os.replace(target, old / "previous")
            except FileNotFoundError:
                pass  # another run moved it meanwhile
            try:
                rename_exclusive(tmp, target)
                return
            except FileExistsError:
                continue
            finally:
                shutil.rmtree(old, ignore_errors=True)
        try:
            rename_exclusive(tmp, target)
            return
        except FileExistsError:
            if not overwrite:
                raise _exists_error(shown, meanwhile=True) from None
    raise _exists_error(shown, meanwhile=True)


def save_figure(fig: Any, path: str | os.PathLike, *, dpi: int = 150) -> Path:
    """Save a matplotlib figure atomically and close it (only the CLI saves figures)."""
    import matplotlib.pyplot as plt

    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight")
        chmod_default(tmp)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
    return path


def use_agg() -> None:
    """Select matplotlib's non-interactive Agg backend (call before pyplot is imported)."""
    import matplotlib

    matplotlib.use("Agg")
