"""Regressions from an operator's QA pass over the ``feeddrive`` CLI, and the shared output
helpers (:func:`metro.output.emit`) every feeddrive command now finishes with."""

import json
import os
import stat

import click
import control
import numpy as np
import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.drive.simulate import drives_from_machine
from feeddrive.drive.stability import check_loop_stable
from feeddrive.errors import ComputationError
from feeddrive.machine.params import load_machine
from metro.clikit import CliState, progress_wanted
from metro.output import emit

SAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "data", "samples")


def run(*args):
    return CliRunner().invoke(cli, list(args), obj=CliState("feeddrive"))


def _umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# ----------------------------------------------------------------------------- emit

def _emit_command(**kw):
    @click.command()
    @click.option("--json", "as_json", is_flag=True)
    @click.option("--out", "out_dir", default=None)
    @click.option("--fail", is_flag=True)
    def cmd(as_json, out_dir, fail):
        def write(rep):
            rep.markdown(["# t", "body"])
            rep.text("extra.csv", "a,b\n")
            if fail:
                raise RuntimeError("boom")
        emit({"value": 1.5, "nan": float("nan")}, schema="t/1", units={"value": "mm"},
             as_json=as_json, summary_lines=lambda d: [f"value {d['value']}", "second"],
             out_dir=out_dir, write=write, **kw)
        click.echo(f"progress {progress_wanted()}", err=True)
    return cmd


def test_emit_json_is_one_document_and_report_json_is_the_same(tmp_path):
    out = tmp_path / "rep"
    res = CliRunner().invoke(_emit_command(), ["--json", "--out", str(out)])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)  # exactly one document, nothing else on stdout
    assert doc["schema"] == "t/1" and doc["units"] == {"value": "mm"}
    assert doc["value"] == 1.5 and doc["nan"] is None
    assert json.loads((out / "report.json").read_text()) == doc
    assert (out / "report.md").read_text() == "# t\nbody"
    assert sorted(p.name for p in out.iterdir()) == ["extra.csv", "report.json", "report.md"]
    assert "progress False" in res.stderr  # CliRunner's stderr is not a TTY


def test_emit_text_summary_then_where_the_report_went(tmp_path):
    out = tmp_path / "rep"
    res = CliRunner().invoke(_emit_command(), ["--out", str(out)])
    assert res.exit_code == 0, res.output
    assert res.stdout.splitlines() == ["value 1.5", "second", f"report written to {out}"]
    res = CliRunner().invoke(_emit_command(), [])
    assert res.stdout.splitlines() == ["value 1.5", "second"]


def test_emit_failed_report_leaves_nothing(tmp_path):
    out = tmp_path / "rep"
    res = CliRunner().invoke(_emit_command(), ["--out", str(out), "--fail"])
    assert res.exit_code != 0 and isinstance(res.exception, RuntimeError)
    assert list(tmp_path.iterdir()) == [] and res.stdout == ""


def test_emit_out_without_writer_is_a_bug():
    with pytest.raises(TypeError, match="write callback"):
        emit({}, schema="t/1", units={}, as_json=True, summary_lines=list, out_dir="x")


# ----------------------------------------------------------------------------- report files

def test_report_files_get_the_umask_mode_not_0600(tmp_path):
    # bug: mkstemp/mkdtemp made report folders 0700 and files 0600 (unreadable by colleagues)
    out = tmp_path / "rep"
    res = run("interpolation", "--method", "exact", "--out", str(out))
    assert res.exit_code == 0, res.output
    mask = _umask()
    assert stat.S_IMODE(out.stat().st_mode) == 0o777 & ~mask
    for name in ("report.md", "report.json", "drift.png"):
        assert stat.S_IMODE((out / name).stat().st_mode) == 0o666 & ~mask, name


def test_out_under_a_file_says_it_is_not_a_folder(tmp_path):
    # bug: "folder .../afile does not exist" when afile is a file
    (tmp_path / "afile").write_text("")
    res = run("interpolation", "--out", str(tmp_path / "afile" / "rep"))
    assert res.exit_code == 2
    assert f"{tmp_path / 'afile'} is not a folder" in res.stderr


@pytest.mark.parametrize("cmd", [["study", "circle"], ["study", "corner"],
                                 ["simulate", "program",
                                  os.path.join(SAMPLES, "testpart1.nc")]])
def test_existing_out_is_refused_before_the_simulation(tmp_path, cmd):
    # bug: circle/corner/program simulated first, then refused the existing --out (exit 2);
    # an absurd Kp on the linear loop shows that nothing ran: otherwise exit 4 (diverged)
    (tmp_path / "rep").mkdir()
    res = run(*cmd, "--kp", "1e9", "--ideal", "--out", str(tmp_path / "rep"))
    assert res.exit_code == 2, res.output
    assert "exists; pass --overwrite to replace it" in res.stderr


# ----------------------------------------------------------------------------- stability

@pytest.mark.parametrize("inertia", ["motor", "total"])
def test_stability_probe_matches_the_zoh_closed_form(inertia):
    # Reference: P-only loop = Kv / (s (tau s + 1)) behind a zero-order hold at Ts
    # (python-control c2d). Its stability limit Kv* found by bisection on the closed-loop
    # poles; the probe must accept 0.98 Kv* and refuse 1.02 Kv* (2 %: the probe is the
    # simulator itself, which matches the closed form to ~1e-6 at Ts = 1 ms).
    m = load_machine("mazak-stx48")
    d1 = drives_from_machine(m, axes=("x",), kp=1.0, kd=0.0, inertia=inertia)
    kv_per_kp, tau = float(d1.kv_per_s[0, 0]), float(d1.tau_s[0, 0])

    def zoh_stable(kv):
        gd = control.c2d(control.tf([kv], [tau, 1, 0]), m.cnc.ts_s, "zoh")
        return bool(np.all(np.abs(control.poles(control.feedback(gd, 1))) < 1))

    lo, hi = 10.0, 1e5
    for _ in range(50):
        mid = np.sqrt(lo * hi)
        lo, hi = (mid, hi) if zoh_stable(mid) else (lo, mid)
    kv_star = lo
    assert 1500 < kv_star < 2500  # ~ 2/Ts-ish for tau = 3-6 ms: the right ballpark
    check_loop_stable(m, axes=("x",), kp=0.98 * kv_star / kv_per_kp, kd=0.0, inertia=inertia)
    with pytest.raises(ComputationError, match="axis x: the position loop is unstable"):
        check_loop_stable(m, axes=("x",), kp=1.02 * kv_star / kv_per_kp, kd=0.0,
                          inertia=inertia)


def test_stability_probe_accepts_a_slow_loop_and_names_the_axis():
    m = load_machine("mazak-stx48")
    check_loop_stable(m, axes=("x", "y"), kp=1.0)  # Kv = 0.016 1/s: slow, but stable
    with pytest.raises(ComputationError, match=r"axis y: .*Kp = 1e\+07 bit/mm"):
        check_loop_stable(m, axes=("x", "y"), kp={"x": 2730.7, "y": 1e7})


@pytest.mark.parametrize("cmd", [
    ["study", "positioning", "--distance", "20"],
    ["study", "circle", "--revolutions", "0.1"],
    ["study", "corner", "--leg-mm", "2"],
    ["simulate", "program", os.path.join(SAMPLES, "testpart1.nc")],
])
def test_unstable_gains_are_exit_4_even_with_the_nonlinear_loop(cmd):
    # bug: with saturation on, Kp = 1e9 gave exit 0 and a "result" of mm-size limit cycles
    res = run(*cmd, "--kp", "1e9", "--json")
    assert res.exit_code == 4, res.output
    assert res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert lines[-1].startswith("feeddrive: error: axis x: the position loop is unstable "
                                "with Kp = 1e+09 bit/mm")
    assert "Traceback" not in res.stderr


def test_unstable_y_gain_is_named():
    res = run("study", "circle", "--kpy", "1e7", "--revolutions", "0.1")
    assert res.exit_code == 4
    assert "feeddrive: error: axis y: the position loop is unstable" in res.stderr


# ----------------------------------------------------------------------------- huge inputs

def test_sample_cap_boundary():
    from feeddrive.cnc.trajectory import MAX_SAMPLES, check_sample_count

    assert check_sample_count(MAX_SAMPLES, ts_s=0.001, what="x") == MAX_SAMPLES
    with pytest.raises(ValueError, match=r"x: would need 1e\+07 samples .* more than"):
        check_sample_count(MAX_SAMPLES + 1, ts_s=0.001, what="x")
    with pytest.raises(ValueError, match="would need inf samples"):
        check_sample_count(float("inf"), ts_s=0.001, what="x")


@pytest.mark.parametrize("args, message", [
    # bug: MemoryError (exit 70) allocating 2.7 PiB
    (["interpolation", "--radius", "1e9", "--feed", "1"], "circle: would need 3.77e+14 samples"),
    (["study", "circle", "--revolutions", "1e6"], "circle: would need 5.65e+09 samples"),
    # bug: killed by the kernel's OOM killer
    (["study", "positioning", "--distance", "1e9"],
     "distance_mm: 1e+09 mm is longer than the travel of axis x ([axes.x.load] travel_mm = "
     "2685 mm)"),
    (["study", "corner", "--leg-mm", "1e9", "--feed", "1", "--accel", "inf"],
     "reference: would need 6e+13 samples"),
])
def test_huge_inputs_are_input_errors_not_memory_errors(args, message):
    res = run(*args)
    assert res.exit_code == 3, res.output
    assert f"feeddrive: error: {message}" in res.stderr


def test_huge_program_is_an_input_error(tmp_path):
    part = tmp_path / "long.nc"
    part.write_text("G90 G21\nG1 X1000000 F1\n")
    res = run("simulate", "program", str(part))
    assert res.exit_code == 3, res.output
    assert "feeddrive: error: program: would need 6e+10 samples" in res.stderr


# ----------------------------------------------------------------------------- plots

def test_polar_plot_ticks_read_as_the_deviation():
    # bug: radial ticks showed deviation + an arbitrary offset (0 µm read as "82")
    from feeddrive.plot import path as plot_path
    from feeddrive.studies.circle import CircleSettings, circle_study

    study = circle_study(load_machine("mazak-stx48"),
                         CircleSettings(ideal=True, revolutions=0.5))
    ax = plot_path.plot_circle_polar(study)
    offset = float(ax.lines[1].get_ydata()[0])  # the grey 0 µm ring
    np.testing.assert_allclose(ax.lines[0].get_ydata(),
                               study.radial_error_um[study.settled] + offset)
    fmt = ax.yaxis.get_major_formatter()
    assert fmt(offset, 0) == "0" and fmt(offset - 5.0, 0) == "-5"
    assert ax.get_title().startswith("radial error [µm]")


def test_analyze_reports_the_sampled_loop_and_exits_4_when_unstable():
    # bug: `analyze --kp 1e9` said "stable: yes" (continuous P loop: stable at any gain)
    # although the digital loop diverges; the ZOH limit (test above) is Kv* = 2117 1/s.
    # The analysis is of the sampled loop now; it agrees with the simulator's step probe.
    for kv, sampled, code in (("2000", True, 0), ("2300", False, 4)):
        res = run("analyze", "--kv", kv, "--json")
        assert res.exit_code == code, res.output
        doc = json.loads(res.stdout)
        assert doc["analysis"]["stable"] is sampled
        assert doc["sampled_loop"] == {"ts_s": 0.001, "stable": sampled}
        assert doc["analysis"]["continuous_approximation"]["stable"] is True
    res = run("analyze", "--kp", "1e9")
    assert res.exit_code == 4
    assert "stable: NO (sampled-data loop at Ts = 1 ms, as simulated: NO)" in res.stdout
