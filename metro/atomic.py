"""Atomic output files: a file or a figure written through a temporary file and a rename,
a report folder that appears only when the block writing it succeeds.

A failed or interrupted run leaves nothing half-written. Library code (the point writers,
the samples) uses :func:`atomic_write`; the commands use :func:`report_folder`,
:func:`check_new_output` and :func:`save_figure` (through :mod:`metro.output`).
"""

from __future__ import annotations

import contextlib
import functools
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import click


@functools.cache
def _umask() -> int:
    """The process's umask (read once: ``os.umask`` can only be read by setting it)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _chmod_default(path: str | os.PathLike, *, folder: bool = False) -> None:
    """Give a ``mkstemp``/``mkdtemp`` file (0600) or folder (0700) the usual umask mode."""
    os.chmod(path, (0o777 if folder else 0o666) & ~_umask())


def atomic_write(path: str | os.PathLike, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    path = Path(path)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        text_args = {} if mode == "wb" else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, mode, **text_args) as fh:
            fh.write(data)
        _chmod_default(tmp)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return path


def check_new_output(path: Path | None, overwrite: bool) -> None:
    """Raise a usage error (exit 2) if ``path`` exists and ``--overwrite`` was not given."""
    if path is not None and path.exists() and not overwrite:
        raise click.UsageError(f"{path} exists; pass --overwrite to replace it")


@contextlib.contextmanager
def report_folder(out_dir: str | os.PathLike, *, overwrite: bool = False) -> Iterator[Path]:
    """Yield a temporary folder that becomes ``out_dir`` only if the block succeeds.

    The temporary folder sits beside ``out_dir`` (same file system), so the final
    step is a rename. On any exception it is removed and ``out_dir`` is left as it
    was: a failed run leaves no half-written report. An existing ``out_dir`` is
    refused (exit 2) unless ``overwrite``.
    """
    out_dir = Path(out_dir)
    check_new_output(out_dir, overwrite)
    parent = out_dir.resolve().parent
    if not parent.is_dir():
        why = "is not a folder" if parent.exists() else "does not exist"
        raise click.UsageError(f"cannot write {out_dir}: {parent} {why}")
    tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{out_dir.name}.", suffix=".tmp"))
    try:
        _chmod_default(tmp, folder=True)
        yield tmp
        if out_dir.exists():
            old = Path(tempfile.mkdtemp(dir=parent, prefix=f".{out_dir.name}.", suffix=".old"))
            os.replace(out_dir, old / "previous")
            os.replace(tmp, out_dir)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def save_figure(fig: Any, path: str | os.PathLike, *, dpi: int = 150) -> Path:
    """Save a matplotlib figure atomically and close it (only the CLI saves figures)."""
    import matplotlib.pyplot as plt

    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight")
        _chmod_default(tmp)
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
