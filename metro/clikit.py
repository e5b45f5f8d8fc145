"""Command-line plumbing shared by the ``metro``, ``nesting`` and ``feeddrive`` CLIs.

One place for what every subcommand needs: the click group with ``--version``,
``-v/-q`` and ``--debug``; the exit codes; one-line error messages; ``--json``
output; atomic files and report folders; saving figures.

Exit codes (STYLE.md):

====  ==========================================================
0     ok
1     ran, but a verdict failed (a feature out of tolerance)
2     usage error (bad option, missing argument, would overwrite)
3     input or units error (unreadable file, bad field, no scale)
4     computation failed (fit did not converge, unstable simulation)
70    internal error (a bug: please report it with ``--debug`` output)
130   interrupted (Ctrl-C); no half-written output is left
====  ==========================================================

Subcommands are discovered, not listed: every module ``<package>.commands.<name>``
that defines ``command`` (a ``click.Command``) becomes the subcommand ``<name>``
(underscores become hyphens). Command modules import only ``click`` at module level,
so ``--help`` starts fast; heavy imports live inside the command functions.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
import json
import logging
import math
import os
import pkgutil
import shutil
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import click

EXIT_OK = 0
EXIT_VERDICT = 1
EXIT_USAGE = 2
EXIT_INPUT = 3
EXIT_COMPUTATION = 4
EXIT_INTERNAL = 70
EXIT_INTERRUPTED = 130

EXIT_CODES_HELP = (
    "Exit codes: 0 ok; 1 ran, verdict failed (out of tolerance); 2 usage error; "
    "3 input or units error; 4 computation failed; 70 internal error."
)

_DISTRIBUTION = "laserkit"


def toolkit_version() -> str:
    """Return the installed distribution's version (``0+unknown`` when not installed)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(_DISTRIBUTION)
    except PackageNotFoundError:  # pragma: no cover - running from a bare checkout
        return "0+unknown"


class CliState:
    """What the group options set, available to subcommands as ``ctx.obj``."""

    def __init__(self, prog: str = "") -> None:
        self.prog = prog
        self.debug = False
        self.verbosity = 0


def _exit_code_of(exc: BaseException) -> int | None:
    """Exit code carried by a toolkit exception (``exit_code`` attribute), else None."""
    code = getattr(exc, "exit_code", None)
    return code if isinstance(code, int) else None


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


class OneLineUsageError(click.UsageError):
    """A usage error printed on one line (``prog cmd: error: message (see 'prog cmd --help')``)
    instead of click's usage synopsis, hint line and error line; exit 2."""

    command_path = ""

    def show(self, file: Any = None) -> None:
        path = self.ctx.command_path if self.ctx is not None else self.command_path
        click.echo(f"{path}: error: {_one_line(self.format_message())} (see '{path} --help')",
                   err=True, file=file)


def _one_line_usage(exc: click.UsageError, command_path: str) -> click.UsageError:
    """``exc`` as a :class:`OneLineUsageError`; ``command_path`` names the command when
    click gives the error no context (an option missing its value). A group called
    without its subcommand keeps click's help text."""
    no_args = getattr(click.exceptions, "NoArgsIsHelpError", ())
    if isinstance(exc, OneLineUsageError) or (no_args and isinstance(exc, no_args)):
        return exc
    new = OneLineUsageError(exc.format_message(), exc.ctx)
    new.exit_code = exc.exit_code
    new.command_path = command_path
    return new


_WORDS = "laserkit.words"


def _deepest_path(ctx: click.Context) -> str:
    """The command path of the subcommand being parsed (click keeps no context for an
    option without its value): the group's path plus the subcommand names on the line
    (as :meth:`ToolkitGroup.parse_args` left them)."""
    path = ctx.command_path
    cmd: Any = ctx.command
    for word in ctx.meta.get(_WORDS, ()):
        sub = cmd.get_command(ctx, word) if isinstance(cmd, click.Group) else None
        if sub is None:
            break
        path, cmd = f"{path} {word}", sub
    return path


class ToolkitGroup(click.Group):
    """A click group that discovers its subcommands and turns exceptions into exit codes.

    Toolkit exceptions carry ``exit_code`` (3 for input errors, 4 for failed
    computations); they print as ``prog: error: message`` on one line. Any other
    exception is an internal error (exit 70). ``--debug`` re-raises instead.
    """

    def __init__(self, *args: Any, commands_package: str, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._commands_package = commands_package

    def _module_names(self) -> dict[str, str]:
        pkg = importlib.import_module(self._commands_package)
        names = {}
        for info in pkgutil.iter_modules(pkg.__path__):
            if not info.name.startswith("_"):
                names[info.name.replace("_", "-")] = info.name
        return names

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(set(super().list_commands(ctx)) | set(self._module_names()))

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        cmd = super().get_command(ctx, cmd_name)
        if cmd is not None:
            return cmd
        module_name = self._module_names().get(cmd_name)
        if module_name is None:
            return None
        module = importlib.import_module(f"{self._commands_package}.{module_name}")
        return module.command

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        rest = super().parse_args(ctx, args)
        # the subcommand words (click keeps the first apart), for _deepest_path
        ctx.meta[_WORDS] = [*getattr(ctx, "_protected_args", []), *rest]
        return rest

    def make_context(self, info_name: str | None, args: list[str],
                     parent: click.Context | None = None, **extra: Any) -> click.Context:
        try:
            return super().make_context(info_name, args, parent=parent, **extra)
        except click.UsageError as exc:
            raise _one_line_usage(exc, info_name or self.name or "") from None

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except click.UsageError as exc:
            raise _one_line_usage(exc, _deepest_path(ctx)) from None
        except (click.exceptions.ClickException, click.exceptions.Exit, click.Abort):
            raise
        except KeyboardInterrupt:
            state = ctx.obj if isinstance(ctx.obj, CliState) else None
            if state is not None and state.debug:
                raise
            click.echo(f"{state.prog if state else ctx.info_name}: interrupted", err=True)
            ctx.exit(EXIT_INTERRUPTED)
        except BrokenPipeError:
            # the reader of stdout went away (``cmd | head``): not an error of ours
            with contextlib.suppress(OSError):
                os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            ctx.exit(EXIT_OK)
        except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence
            state = ctx.obj if isinstance(ctx.obj, CliState) else None
            prog = state.prog if state else ctx.info_name
            if state is not None and state.debug:
                raise
            code = _exit_code_of(exc)
            if code is None:
                if isinstance(exc, OSError):
                    code = EXIT_INPUT
                    message = f"{exc.strerror or exc}: {exc.filename}" if exc.filename else str(exc)
                else:
                    code = EXIT_INTERNAL
                    message = (
                        f"internal error: {type(exc).__name__}: {exc} "
                        "(run again with --debug for the traceback and please report it)"
                    )
            else:
                message = str(exc)
            click.echo(f"{prog}: error: {_one_line(message)}", err=True)
            ctx.exit(code)


def make_group(prog: str, help_text: str) -> click.Group:
    """Build the top-level click group of one of the toolkit's CLIs.

    Parameters
    ----------
    prog : str
        Program name (``metro``, ``nesting``, ``feeddrive``); its subcommands are the
        modules of ``<prog>.commands``.
    help_text : str
        First paragraph of ``--help``.
    """

    @click.group(
        name=prog,
        cls=ToolkitGroup,
        commands_package=f"{prog}.commands",
        help=f"{help_text}\n\n{EXIT_CODES_HELP}",
        context_settings={"help_option_names": ["-h", "--help"]},
    )
    @click.version_option(toolkit_version(), "--version", prog_name=prog,
                          message="%(prog)s %(version)s")
    @click.option("-v", "--verbose", count=True, help="More logging on stderr (repeatable).")
    @click.option("-q", "--quiet", count=True, help="Less logging on stderr (repeatable).")
    @click.option("--debug", is_flag=True, help="Show tracebacks instead of one-line errors.")
    @click.pass_context
    def group(ctx: click.Context, verbose: int, quiet: int, debug: bool) -> None:
        state = ctx.ensure_object(CliState)
        state.prog = prog
        state.debug = debug
        state.verbosity = verbose - quiet
        level = {-1: logging.ERROR, 0: logging.WARNING, 1: logging.INFO}.get(
            max(-1, min(state.verbosity, 2)), logging.DEBUG
        )
        logging.basicConfig(level=level, format=f"{prog}: %(levelname)s: %(message)s",
                            stream=sys.stderr, force=True)

    return group


def run(group: click.Group, prog: str) -> None:
    """Entry point for a console script: run ``group`` with its state object."""
    group.main(prog_name=prog, obj=CliState(prog))


# ----------------------------------------------------------------------------- options

def json_option(func: Callable) -> Callable:
    """``--json``: print exactly one JSON document on stdout and nothing else."""
    return click.option("--json", "as_json", is_flag=True,
                        help="Print one JSON document on stdout (and nothing else).")(func)


def out_options(func: Callable) -> Callable:
    """``--out DIR`` and ``--overwrite`` for commands that write a report folder."""
    func = click.option("--overwrite", is_flag=True,
                        help="Replace an existing --out folder.")(func)
    return click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
                        default=None,
                        help="Write the report (Markdown, JSON, plots) to this folder.")(func)


def executor_options(default: str = "auto") -> Callable[[Callable], Callable]:
    """``--backend``, ``--workers``, ``--scheduler``: where a sweep or batch runs.

    The values go to :func:`metro.executor.make_executor`; ``--scheduler`` implies the
    Dask backend.
    """

    def decorate(func: Callable) -> Callable:
        func = click.option("--scheduler", default=None, metavar="ADDRESS",
                            help="Dask scheduler, e.g. tcp://host:8786 (implies --backend "
                                 "dask; needs pip install 'laserkit[distributed]').")(func)
        func = click.option("--workers", type=click.IntRange(1, 1024), default=None,
                            help="Processes of the process backend (default: CPU count).")(func)
        return click.option("--backend", type=click.Choice(["auto", "serial", "process", "dask"]),
                            default=default, show_default=True,
                            help="Where the work runs: in this process, in local processes, "
                                 "or on a Dask cluster.")(func)

    return decorate


# ----------------------------------------------------------------------------- JSON

def _json_default(obj: Any) -> Any:
    try:
        import numpy as np
    except ImportError:  # pragma: no cover
        np = None
    if np is not None:
        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, np.ndarray):
            return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "to_dict"):
        return obj.to_dict()
    from decimal import Decimal

    if isinstance(obj, Decimal):
        return str(obj)
    raise TypeError(f"cannot write {type(obj).__name__} as JSON")


def _finite(obj: Any) -> Any:
    """Replace non-finite floats by None so that the document is strict JSON."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    return obj


def json_document(payload: dict[str, Any], *, schema: str, units: dict[str, str]) -> str:
    """Serialise ``payload`` with the toolkit's envelope: ``schema``, ``version``, ``units``.

    NumPy scalars and arrays, ``Path``, ``Decimal`` (as a string) and objects with
    ``to_dict()`` are converted; NaN and infinities become ``null``.
    """
    doc = {"schema": schema, "version": toolkit_version(), "units": dict(units)}
    doc.update(payload)
    text = json.dumps(doc, default=_json_default, allow_nan=True)
    return json.dumps(_finite(json.loads(text)), indent=2, allow_nan=False) + "\n"


def echo_json(payload: dict[str, Any], *, schema: str, units: dict[str, str]) -> None:
    """Print one JSON document on stdout (see :func:`json_document`)."""
    click.echo(json_document(payload, schema=schema, units=units), nl=False)


# ----------------------------------------------------------------------------- files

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


# ----------------------------------------------------------------------------- output

def progress_wanted(ctx: click.Context | None = None) -> bool:
    """True when a command should show a progress bar: stderr is a TTY and no ``-q``."""
    ctx = ctx if ctx is not None else click.get_current_context(silent=True)
    state = ctx.find_root().obj if ctx is not None else None
    return sys.stderr.isatty() and getattr(state, "verbosity", 0) >= 0


class ReportWriter:
    """The temporary report folder handed to the ``write`` callback of :func:`emit`.

    ``folder`` is the temporary folder (it becomes ``--out`` when the command succeeds);
    :meth:`figure` saves and closes a matplotlib figure there, :meth:`text` writes a file,
    :meth:`markdown` writes ``report.md``. ``report.json`` is written by :func:`emit`.
    """

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def figure(self, fig: Any, name: str) -> str:
        """Save ``fig`` as ``name`` in the report folder; return ``name``."""
        save_figure(fig, self.folder / name)
        return name

    def text(self, name: str, data: str | bytes) -> Path:
        """Write ``data`` to the file ``name`` of the report folder."""
        return atomic_write(self.folder / name, data)

    def markdown(self, lines: str | list[str]) -> Path:
        """Write ``report.md`` (a string, or lines joined with newlines)."""
        return self.text("report.md", lines if isinstance(lines, str) else "\n".join(lines))


def write_report(out_dir: str | os.PathLike, doc: dict[str, Any], *, schema: str,
                 units: dict[str, str], overwrite: bool,
                 write: Callable[[ReportWriter], None]) -> Path:
    """Write a report folder: ``write(writer)`` adds plots and Markdown, then ``report.json``.

    Everything is written inside :func:`report_folder`: an exception leaves no folder.
    """
    use_agg()
    with report_folder(out_dir, overwrite=overwrite) as tmp:
        write(ReportWriter(tmp))
        atomic_write(tmp / "report.json", json_document(doc, schema=schema, units=units))
    return Path(out_dir)


def emit(doc: dict[str, Any], *, schema: str, units: dict[str, str], as_json: bool,
         summary_lines: Callable[[dict[str, Any]], list[str]],
         out_dir: str | os.PathLike | None = None, overwrite: bool = False,
         write: Callable[[ReportWriter], None] | None = None) -> None:
    """Finish a command: write the ``--out`` report, then print JSON or the summary.

    With ``out_dir`` the report folder is written first (:func:`write_report`, ``write``
    adds the plots and ``report.md``; ``report.json`` is the same document as ``--json``).
    Then either one JSON document on stdout (``as_json``), or ``summary_lines(doc)`` one
    per line followed by ``report written to OUT`` when a report was written.
    """
    if out_dir is not None:
        if write is None:
            raise TypeError("emit: out_dir needs a write callback")
        write_report(out_dir, doc, schema=schema, units=units, overwrite=overwrite,
                     write=write)
    if as_json:
        echo_json(doc, schema=schema, units=units)
        return
    for line in summary_lines(doc):
        click.echo(line)
    if out_dir is not None:
        click.echo(f"report written to {out_dir}")
