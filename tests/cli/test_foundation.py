"""The CLI plumbing every command shares: groups, exit codes, errors, JSON, report folders."""

import json
import subprocess
import sys

import click
import pytest
from click.testing import CliRunner

from metro import atomic, clikit, output
from metro.errors import ComputationError as MetroComputationError
from metro.errors import InputError as MetroInputError
from nesting.errors import InputError as NestingInputError

PROGS = ["metro", "nesting", "feeddrive"]


def _group(prog):
    module = __import__(f"{prog}.cli", fromlist=["cli"])
    return module.cli


@pytest.mark.parametrize("prog", PROGS)
def test_help_lists_exit_codes_and_options(prog):
    result = CliRunner().invoke(_group(prog), ["--help"])
    assert result.exit_code == 0, result.output
    for text in ("--version", "--verbose", "--quiet", "--debug", "Exit codes: 0 ok"):
        assert text in result.output


@pytest.mark.parametrize("prog", PROGS)
def test_version(prog):
    result = CliRunner().invoke(_group(prog), ["--version"])
    assert result.exit_code == 0
    assert result.output.strip() == f"{prog} {clikit.toolkit_version()}"


@pytest.mark.parametrize("prog", PROGS)
def test_unknown_option_is_usage_error(prog):
    result = CliRunner().invoke(_group(prog), ["--no-such-option"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"{prog}: error: No such option '--no-such-option'")
    assert result.stderr.endswith(f"(see '{prog} --help')\n")
    assert result.stderr.count("\n") == 1


@pytest.mark.parametrize("prog", PROGS)
def test_unknown_subcommand_is_usage_error(prog):
    result = CliRunner().invoke(_group(prog), ["no-such-command"])
    assert result.exit_code == 2
    assert result.stderr == (f"{prog}: error: No such command 'no-such-command'. "
                             f"(see '{prog} --help')\n")


@pytest.mark.parametrize(("prog", "args", "message"), [
    ("feeddrive", ["study", "circle", "--direction", "up"],
     "feeddrive study circle: error: Invalid value for '--direction': 'up' is not one of "
     "'ccw', 'cw'. (see 'feeddrive study circle --help')\n"),
    ("metro", ["compare"], "metro compare: error: Missing argument 'MEASURED'. "
     "(see 'metro compare --help')\n"),
    ("nesting", ["quote", "--no-such"], "nesting quote: error: No such option '--no-such'. "
     "(see 'nesting quote --help')\n"),
    # click gives an option without its value no context: the path comes from the line
    ("metro", ["report", "x.csv", "--corner"], "metro report: error: Option '--corner' "
     "requires an argument. (see 'metro report --help')\n"),
    ("feeddrive", ["machine", "show", "--preset"], "feeddrive machine show: error: Option "
     "'--preset' requires an argument. (see 'feeddrive machine show --help')\n"),
])
def test_usage_errors_of_subcommands_are_one_line(prog, args, message):
    result = CliRunner().invoke(_group(prog), args)
    assert result.exit_code == 2
    assert result.stderr == message


def test_a_group_without_its_subcommand_shows_its_help():
    result = CliRunner().invoke(_group("feeddrive"), ["study"])
    assert result.exit_code == 2
    assert result.output.startswith("Usage: feeddrive study [OPTIONS] COMMAND [ARGS]...")
    assert "positioning" in result.output


@pytest.mark.parametrize("prog", PROGS)
def test_module_entry_point(prog):
    proc = subprocess.run([sys.executable, "-m", prog, "--version"], capture_output=True,
                          text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().startswith(prog)


@pytest.mark.parametrize("prog", PROGS)
def test_help_does_not_import_heavy_modules(prog):
    """`--help` must start fast: no numpy-heavy stacks imported for the listing."""
    code = (
        f"import sys; from {prog}.cli import cli\n"
        "try:\n    cli.main(['--help'], standalone_mode=False)\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('matplotlib', 'cv2', 'ezdxf', 'control', 'scipy', 'shapely')"
        " if m in sys.modules]\n"
        "print('HEAVY=' + ','.join(heavy))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1] == "HEAVY=", proc.stdout


# A throw-away group built with the same factory, to exercise the error paths.
def _toy_group():
    group = clikit.make_group("metro", "Toy.")

    @group.command("input")
    def _input():
        raise MetroInputError("part.csv line 17: expected 2 or 3 numbers (x, y[, z]), got 1")

    @group.command("nest-input")
    def _nest_input():
        raise NestingInputError("plan.dxf: no closed contours")

    @group.command("compute")
    def _compute():
        raise MetroComputationError("least-squares fit did not converge")

    @group.command("oom")
    def oom() -> None:
        raise MemoryError()

    @group.command("bug")
    def _bug():
        raise KeyError("oops")

    @group.command("missing")
    def _missing():
        open("/nonexistent/file.csv")  # noqa: SIM115

    @group.command("verdict")
    @click.pass_context
    def _verdict(ctx):
        ctx.exit(clikit.EXIT_VERDICT)

    @group.command("doc")
    @clikit.json_option
    def _doc(as_json):
        import numpy as np

        output.echo_json({"value": np.float64(1.5), "arr": np.arange(3), "nan": float("nan")},
                         schema="toy/1", units={"value": "mm"})

    @group.command("report")
    @clikit.out_options
    @click.option("--fail", is_flag=True)
    def _report(out_dir, overwrite, fail):
        with atomic.report_folder(out_dir, overwrite=overwrite) as tmp:
            (tmp / "report.md").write_text("# half\n")
            if fail:
                raise MetroComputationError("simulation diverged")
            (tmp / "report.json").write_text("{}\n")

    return group


@pytest.mark.parametrize(
    ("cmd", "code", "message"),
    [
        ("input", 3, "metro: error: part.csv line 17: expected 2 or 3 numbers (x, y[, z]), got 1"),
        ("nest-input", 3, "metro: error: plan.dxf: no closed contours"),
        ("compute", 4, "metro: error: least-squares fit did not converge"),
        ("missing", 3, "metro: error: No such file or directory: /nonexistent/file.csv"),
    ],
)
def test_errors_are_one_line_with_exit_code(cmd, code, message):
    result = CliRunner().invoke(_toy_group(), [cmd])
    assert result.exit_code == code
    assert result.stderr.strip() == message
    assert "Traceback" not in result.output


def test_out_of_memory_is_a_computation_failure_with_a_message():
    # the fuzz suite's memory cap gave "internal error: MemoryError:" with nothing after it
    result = CliRunner().invoke(_toy_group(), ["oom"])
    assert result.exit_code == 4
    assert result.stderr.strip().startswith("metro: error: out of memory: the input needs")
    assert "limits.md" in result.stderr


def test_internal_error_is_70_and_asks_for_debug():
    result = CliRunner().invoke(_toy_group(), ["bug"])
    assert result.exit_code == 70
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1
    assert "internal error: KeyError" in lines[0] and "--debug" in lines[0]


@pytest.mark.parametrize("args", [["--debug", "input"], ["input", "--debug"]])
def test_debug_shows_the_traceback_and_keeps_the_exit_code(args):
    # bug (#16 item 2): --debug re-raised, so Python exited 1 instead of 3; and it was
    # "No such option" after the subcommand
    result = CliRunner().invoke(_toy_group(), args)
    assert result.exit_code == 3, result.output
    assert "Traceback (most recent call last)" in result.stderr
    assert "metro.errors.InputError: part.csv line 17" in result.stderr
    assert result.stderr.rstrip().endswith(
        "metro: error: part.csv line 17: expected 2 or 3 numbers (x, y[, z]), got 1")
    assert result.stdout == ""


@pytest.mark.parametrize(("args", "code"), [(["bug", "--debug"], 70),
                                            (["--debug", "compute"], 4),
                                            (["missing", "--debug"], 3),
                                            (["verdict", "--debug"], 1)])
def test_debug_keeps_every_exit_code(args, code):
    result = CliRunner().invoke(_toy_group(), args)
    assert result.exit_code == code, result.output
    assert ("Traceback" in result.stderr) == (code != 1)


@pytest.mark.parametrize(("prog", "args"), [
    ("metro", ["report", "{sample}", "--circle", "R22"]),
    ("nesting", ["analyze", "{bad_dxf}"]),
    ("feeddrive", ["machine", "show", "--preset", "nope"]),
    ("feeddrive", ["study", "circle", "--preset", "nope"]),
])
@pytest.mark.parametrize("where", ["before", "after"])
def test_debug_in_the_three_clis(tmp_path, prog, args, where):
    from metro.resources import data_path

    bad = tmp_path / "bad.dxf"
    bad.write_bytes(b"hello\n")
    args = [a.format(sample=data_path("samples/hole-d44.csv"), bad_dxf=bad) for a in args]
    plain = CliRunner().invoke(_group(prog), args)
    assert plain.exit_code == 3, plain.output
    line = ["--debug", *args] if where == "before" else [*args, "--debug"]
    result = CliRunner().invoke(_group(prog), line)
    assert result.exit_code == 3, result.output
    assert "Traceback (most recent call last)" in result.stderr
    assert result.stderr.rstrip().splitlines()[-1] == plain.stderr.strip()


def test_debug_is_listed_in_subcommand_help():
    result = CliRunner().invoke(_group("metro"), ["report", "--help"])
    assert result.exit_code == 0 and "--debug" in result.output


def test_verdict_exit_code():
    assert CliRunner().invoke(_toy_group(), ["verdict"]).exit_code == 1


def test_json_document_envelope():
    result = CliRunner().invoke(_toy_group(), ["doc", "--json"])
    assert result.exit_code == 0
    doc = json.loads(result.stdout)
    assert doc["schema"] == "toy/1"
    assert doc["version"] == clikit.toolkit_version()
    assert doc["units"] == {"value": "mm"}
    assert doc["value"] == 1.5 and doc["arr"] == [0, 1, 2] and doc["nan"] is None


def test_report_folder_is_atomic(tmp_path):
    out = tmp_path / "rep"
    group = _toy_group()
    runner = CliRunner()
    failed = runner.invoke(group, ["report", "--out", str(out), "--fail"])
    assert failed.exit_code == 4
    assert list(tmp_path.iterdir()) == []  # nothing half-written, no temp folder left
    ok = runner.invoke(group, ["report", "--out", str(out)])
    assert ok.exit_code == 0
    assert sorted(p.name for p in out.iterdir()) == ["report.json", "report.md"]
    again = runner.invoke(group, ["report", "--out", str(out)])
    assert again.exit_code == 2 and "--overwrite" in again.output
    replaced = runner.invoke(group, ["report", "--out", str(out), "--overwrite"])
    assert replaced.exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]
    failed_over = runner.invoke(group, ["report", "--out", str(out), "--overwrite", "--fail"])
    assert failed_over.exit_code == 4
    assert (out / "report.json").exists()  # the previous report survives a failed run


def test_atomic_write_leaves_no_temp_on_error(tmp_path):
    target = tmp_path / "a.txt"
    atomic.atomic_write(target, "one\n")
    with pytest.raises(TypeError):
        atomic.atomic_write(target, 12345)  # not str or bytes
    assert target.read_text() == "one\n"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_bundled_data_is_found():
    from metro.resources import data_path

    with pytest.raises(FileNotFoundError, match="no bundled data file"):
        data_path("machines/no-such-preset.toml")


def test_interrupt_and_broken_pipe():
    group = clikit.make_group("metro", "Toy.")

    @group.command("ctrl-c")
    def _ctrl_c():
        raise KeyboardInterrupt

    @group.command("pipe")
    def _pipe():
        raise BrokenPipeError(32, "Broken pipe")

    interrupted = CliRunner().invoke(group, ["ctrl-c"])
    assert interrupted.exit_code == 130
    assert interrupted.stderr.strip() == "metro: interrupted"
    piped = CliRunner().invoke(group, ["pipe"])
    assert piped.exit_code == 0 and piped.stderr == ""



# ----------------------------------------------------------------------------- hardening (#18)

def test_report_folder_final_step_is_exclusive(tmp_path):
    # bug (#18): the existence check was at the start and the final rename replaced whatever
    # another run had put there meanwhile; the loser must fail (exit 2), the winner's stays
    out = tmp_path / "rep"
    with pytest.raises(click.UsageError, match="rep exists"):
        with atomic.report_folder(out) as tmp:
            (tmp / "mine.txt").write_text("loser\n")
            out.mkdir()  # another run finished first (an empty folder: rename would take it)
            (out / "theirs.txt").write_text("winner\n")
    assert sorted(p.name for p in out.iterdir()) == ["theirs.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]  # no temp folder left
    empty = tmp_path / "empty"
    with pytest.raises(click.UsageError, match="empty exists"):
        with atomic.report_folder(empty) as tmp:
            empty.mkdir()  # even an empty folder is not replaced
    assert list(empty.iterdir()) == []


def test_atomic_write_exclusive_refuses_a_file_made_meanwhile(tmp_path):
    target = tmp_path / "dense.csv"
    atomic.atomic_write(target, "first\n", exclusive=True)
    with pytest.raises(click.UsageError, match="dense.csv exists"):
        atomic.atomic_write(target, "second\n", exclusive=True)
    assert target.read_text() == "first\n"
    assert [p.name for p in tmp_path.iterdir()] == ["dense.csv"]


def test_stale_temporaries_of_our_own_are_cleaned(tmp_path):
    import os
    import time

    old = time.time() - 2 * 3600
    stale_dir = tmp_path / ".rep.abcd_123.tmp"
    stale_dir.mkdir()
    (stale_dir / "report.md").write_text("half\n")
    stale_old = tmp_path / ".rep.zz9_zz9z.old"
    stale_old.mkdir()
    stale_file = tmp_path / ".rep.q1w2e3r4.tmp"
    stale_file.write_text("x")
    fresh = tmp_path / ".rep.fresh123.tmp"  # another run, still writing: keep
    fresh.mkdir()
    theirs = tmp_path / ".rep.notours.bak"  # not our pattern: keep
    theirs.write_text("x")
    other = tmp_path / ".other.abcd1234.tmp"  # another --out's: keep
    other.mkdir()
    for p in (stale_dir, stale_old, stale_file, theirs, other):
        os.utime(p, (old, old))
    with atomic.report_folder(tmp_path / "rep") as tmp:
        (tmp / "report.md").write_text("ok\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [".rep.fresh123.tmp", ".rep.notours.bak", ".other.abcd1234.tmp", "rep"])
    dense_stale = tmp_path / ".dense.csv.a1b2c3d4.tmp"
    dense_stale.write_text("half")
    os.utime(dense_stale, (old, old))
    atomic.atomic_write(tmp_path / "dense.csv", "x\n")
    assert not dense_stale.exists()


def test_read_only_target_names_the_out_path(tmp_path, monkeypatch):
    # bug (#18): the message named the hidden temporary folder, not --out
    import tempfile

    def denied(*args, dir=None, prefix="", suffix="", **kwargs):
        raise PermissionError(13, "Permission denied", f"{dir}/{prefix}xyz{suffix}")

    monkeypatch.setattr(tempfile, "mkdtemp", denied)
    monkeypatch.setattr(tempfile, "mkstemp", denied)
    with pytest.raises(PermissionError) as info:
        with atomic.report_folder(tmp_path / "rep"):
            pass
    assert info.value.filename == str(tmp_path / "rep")
    with pytest.raises(PermissionError) as info:
        atomic.atomic_write(tmp_path / "dense.csv", "x\n")
    assert info.value.filename == str(tmp_path / "dense.csv")
    res = CliRunner().invoke(_toy_group(), ["report", "--out", str(tmp_path / "rep")])
    assert res.exit_code == 3
    assert res.stderr.strip() == f"metro: error: Permission denied: {tmp_path / 'rep'}"


def test_sigterm_is_handled_like_ctrl_c():
    group = clikit.make_group("metro", "Toy.")

    @group.command("term")
    def _term():
        raise clikit.Terminated()

    res = CliRunner().invoke(group, ["term"])
    assert res.exit_code == 143
    assert res.stderr.strip() == "metro: terminated"
