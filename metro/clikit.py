"""Command-line plumbing shared by the ``metro``, ``nesting`` and ``feeddrive`` CLIs.

One place for what every subcommand needs: the click group with ``--version``,
``-v/-q`` and ``--debug``; the exit codes; one-line error messages; the shared options
(``--json``, ``--out``, the executor's); whether to show a progress bar. What a command
writes lives beside it: :mod:`metro.output` (the ``--json`` document, the report folder,
:func:`~metro.output.emit`) and :mod:`metro.atomic` (atomic files, report folders,
figures).

Exit codes (STYLE.md):

====  ==========================================================
0     ok
1     ran, but a verdict failed (a feature out of tolerance)
2     usage error (bad option, missing argument, would overwrite)
3     input or units error (unreadable file, bad field, no scale)
4     computation failed (fit did not converge, unstable simulation)
70    internal error (a bug: please report it with ``--debug`` output)
130   interrupted (Ctrl-C, SIGINT); no half-written output is left
143   terminated (SIGTERM: ``timeout``, CI, ``docker stop``); handled like Ctrl-C, so no
      half-written output or temporary folder is left (128 + 15, as a shell reports it)
====  ==========================================================

Subcommands are discovered, not listed: every module ``<package>.commands.<name>``
that defines ``command`` (a ``click.Command``) becomes the subcommand ``<name>``
(underscores become hyphens). Command modules import only ``click`` at module level,
so ``--help`` starts fast; heavy imports live inside the command functions.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import os
import pkgutil
import sys
from collections.abc import Callable, Iterable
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
EXIT_TERMINATED = 143

EXIT_CODES_HELP = (
    "Exit codes: 0 ok; 1 ran, verdict failed (out of tolerance); 2 usage error; "
    "3 input or units error; 4 computation failed; 70 internal error; "
    "130 interrupted (Ctrl-C); 143 terminated (SIGTERM)."
)

_DISTRIBUTION = "laserkit"


class Terminated(KeyboardInterrupt):
    """Raised in the main thread on SIGTERM (see :func:`run`): unwinds like Ctrl-C, so that
    ``with`` blocks (report folders, temporary files) clean up; exit 143."""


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


_DEBUG_HELP = "Show the traceback as well as the one-line error (the exit code stays)."


def _set_debug(ctx: click.Context, _param: click.Parameter, value: bool) -> None:
    """Callback of a subcommand's ``--debug``: set the flag on the root's state."""
    if value:
        root = ctx.find_root()
        state = root.obj if isinstance(root.obj, CliState) else root.ensure_object(CliState)
        state.debug = True


def _with_debug_option(cmd: click.Command) -> click.Command:
    """Give ``cmd`` (and, for a group, every command under it) a ``--debug`` flag, so that
    ``prog sub --debug`` works as ``prog --debug sub`` does."""
    if not any(p.name == "debug" for p in cmd.params):
        cmd.params.append(click.Option(["--debug"], is_flag=True, expose_value=False,
                                       is_eager=True, callback=_set_debug, help=_DEBUG_HELP))
    if isinstance(cmd, click.Group):
        for sub in cmd.commands.values():
            _with_debug_option(sub)
    return cmd


class ToolkitGroup(click.Group):
    """A click group that discovers its subcommands and turns exceptions into exit codes.

    Toolkit exceptions carry ``exit_code`` (3 for input errors, 4 for failed
    computations); they print as ``prog: error: message`` on one line. Any other
    exception is an internal error (exit 70). ``--debug`` (before or after the subcommand)
    prints the traceback first and keeps the exit code.
    """

    def __init__(self, *args: Any, commands_package: str,
                 aliases: dict[str, str] | None = None, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._commands_package = commands_package
        self._aliases = dict(aliases or {})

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
        cmd_name = self._aliases.get(cmd_name, cmd_name)
        cmd = super().get_command(ctx, cmd_name)
        if cmd is not None:
            return _with_debug_option(cmd)
        module_name = self._module_names().get(cmd_name)
        if module_name is None:
            return None
        module = importlib.import_module(f"{self._commands_package}.{module_name}")
        return _with_debug_option(module.command)

    def resolve_command(self, ctx: click.Context,
                        args: list[str]) -> tuple[str | None, click.Command | None, list[str]]:
        """As click's, with an alias resolved to its command's name, and "Did you mean"
        drawn from the discovered subcommands too (click looks only at the listed ones)."""
        try:
            name, cmd, rest = super().resolve_command(ctx, args)
        except click.exceptions.NoSuchCommand:
            raise click.exceptions.NoSuchCommand(
                str(args[0]), possibilities=self.list_commands(ctx), ctx=ctx) from None
        return self._aliases.get(name, name) if name else name, cmd, rest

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
        from metro.cliwarnings import routed

        try:
            with routed(debug=lambda: bool(getattr(ctx.obj, "debug", False))):
                return super().invoke(ctx)
        except click.UsageError as exc:
            raise _one_line_usage(exc, _deepest_path(ctx)) from None
        except (click.exceptions.ClickException, click.exceptions.Exit, click.Abort):
            raise
        except KeyboardInterrupt as exc:
            state = ctx.obj if isinstance(ctx.obj, CliState) else None
            if state is not None and state.debug:
                _echo_traceback()
            term = isinstance(exc, Terminated)
            click.echo(f"{state.prog if state else ctx.info_name}: "
                       f"{'terminated' if term else 'interrupted'}", err=True)
            ctx.exit(EXIT_TERMINATED if term else EXIT_INTERRUPTED)
        except BrokenPipeError:
            # the reader of stdout went away (``cmd | head``): not an error of ours
            with contextlib.suppress(OSError):
                os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            ctx.exit(EXIT_OK)
        except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence
            state = ctx.obj if isinstance(ctx.obj, CliState) else None
            prog = state.prog if state else ctx.info_name
            if state is not None and state.debug:
                # the traceback first, then the same one-line error and the same exit code
                _echo_traceback()
            code = _exit_code_of(exc)
            if code is None:
                if isinstance(exc, MemoryError):  # the input needs more than the machine has
                    code = EXIT_COMPUTATION
                    message = ("out of memory: the input needs more memory than this process "
                               "may use (the limits and the options that lower the need: "
                               "docs/guide/limits.md)")
                elif isinstance(exc, OSError):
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


def _echo_traceback() -> None:
    """Print the exception being handled, with its traceback, on stderr (``--debug``)."""
    import traceback

    click.echo(traceback.format_exc().rstrip("\n"), err=True)


def make_group(prog: str, help_text: str,
               aliases: dict[str, str] | None = None) -> click.Group:
    """Build the top-level click group of one of the toolkit's CLIs.

    Parameters
    ----------
    prog : str
        Program name (``metro``, ``nesting``, ``feeddrive``); its subcommands are the
        modules of ``<prog>.commands``.
    help_text : str
        First paragraph of ``--help``.
    aliases : dict, optional
        Other names of subcommands (``{"analyse": "analyze"}``), accepted but not listed.
    """

    @click.group(
        name=prog,
        cls=ToolkitGroup,
        commands_package=f"{prog}.commands",
        aliases=aliases,
        help=f"{help_text}\n\n{EXIT_CODES_HELP}",
        context_settings={"help_option_names": ["-h", "--help"]},
    )
    @click.version_option(toolkit_version(), "--version", prog_name=prog,
                          message="%(prog)s %(version)s")
    @click.option("-v", "--verbose", count=True, help="More logging on stderr (repeatable).")
    @click.option("-q", "--quiet", count=True, help="Less logging on stderr (repeatable).")
    @click.option("--debug", is_flag=True, help=_DEBUG_HELP + " Also after the subcommand.")
    @click.pass_context
    def group(ctx: click.Context, verbose: int, quiet: int, debug: bool) -> None:
        state = ctx.ensure_object(CliState)
        state.prog = prog
        state.debug = state.debug or debug
        state.verbosity = verbose - quiet
        level = {-1: logging.ERROR, 0: logging.WARNING, 1: logging.INFO}.get(
            max(-1, min(state.verbosity, 2)), logging.DEBUG
        )
        logging.basicConfig(level=level, format=f"{prog}: %(levelname)s: %(message)s",
                            stream=sys.stderr, force=True)

    return group


def _on_sigterm(signum: int, _frame: Any) -> None:
    """SIGTERM handler of :func:`run`: raise :class:`Terminated` in the process that set it
    (a forked worker gets the default action back), and ignore further SIGTERMs while the
    clean-up runs."""
    import signal

    if os.getpid() != _SIGTERM_PID[0]:
        signal.signal(signum, signal.SIG_DFL)
        os.kill(os.getpid(), signum)
        return
    signal.signal(signum, signal.SIG_IGN)
    raise Terminated()


_SIGTERM_PID = [0]


def install_sigterm_handler() -> None:
    """Handle SIGTERM like Ctrl-C (:class:`Terminated`, exit 143); main thread only."""
    import signal
    import threading

    if hasattr(signal, "SIGTERM") and threading.current_thread() is threading.main_thread():
        _SIGTERM_PID[0] = os.getpid()
        signal.signal(signal.SIGTERM, _on_sigterm)


def run(group: click.Group, prog: str) -> None:
    """Entry point for a console script: run ``group`` with its state object (SIGTERM
    handled like Ctrl-C, see :class:`Terminated`)."""
    install_sigterm_handler()
    group.main(prog_name=prog, obj=CliState(prog))


def batch_exit_code(failed: Iterable[int], *, verdict_failed: bool = False) -> int:
    """The exit code of a batch command at its end, one rule for ``metro batch`` and
    ``nesting batch``: the most severe code of the items that failed (3 input, 4
    computation, 70 internal), else 1 when an item ran but failed its verdict (out of
    tolerance), else 0. The batch goes on past every failed item first."""
    codes = list(failed)
    return max(codes) if codes else (EXIT_VERDICT if verdict_failed else 0)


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


def pdf_options(*, machine: bool = True) -> Callable[[Callable], Callable]:
    """``--pdf`` (needs ``--out``) and the PDF header's ``--part``, ``--operator`` and, with
    ``machine``, ``--machine``: the complete report to sign and file
    (:func:`metro.report.pdf.write_pdf_document`). Check the pairing with
    :func:`check_pdf_target`."""

    def decorate(func: Callable) -> Callable:
        if machine:
            func = click.option("--machine", default="", metavar="NAME",
                                help="Machine for the PDF header (default: a line to fill "
                                     "in).")(func)
        func = click.option("--operator", default="", metavar="NAME",
                            help="Operator for the PDF header (default: a line to fill "
                                 "in).")(func)
        func = click.option("--part", "part_name", default=None, metavar="NAME",
                            help="Part name or number for the PDF header (default: the "
                                 "file's name).")(func)
        return click.option("--pdf", is_flag=True,
                            help="Also write report.pdf (needs --out): the complete report to "
                                 "sign and file (header, tables, verdict, then the "
                                 "plots).")(func)

    return decorate


def check_pdf_target(pdf: bool, out_dir: Path | None) -> None:
    """``--pdf`` without ``--out``: a usage error (exit 2)."""
    if pdf and out_dir is None:
        raise click.UsageError("--pdf needs --out DIR")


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

# ----------------------------------------------------------------------------- output

def progress_wanted(ctx: click.Context | None = None) -> bool:
    """True when a command should show a progress bar: stderr is a TTY and no ``-q``."""
    ctx = ctx if ctx is not None else click.get_current_context(silent=True)
    state = ctx.find_root().obj if ctx is not None else None
    return sys.stderr.isatty() and getattr(state, "verbosity", 0) >= 0
