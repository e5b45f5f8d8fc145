"""QA regressions for the ``metro`` CLI: one test per bug found while using it as a user would.

Each test names the bug it guards against. Inputs are small files written inline.
"""

import json
import os
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli
from metro.io import write_iges

SAMPLES = Path(__file__).resolve().parents[2] / "data" / "samples"


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def _circle(n=60, r=22.0):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def test_iges_source_is_the_file_name(tmp_path):
    # bug: a loop variable in the IGES reader shadowed the file name, so `metro info x.igs`
    # printed "form: IGES ..." and the JSON input block said "source": "form"
    f = tmp_path / "hole.igs"
    write_iges(f, _circle())
    res = run("info", f, "--json")
    assert res.exit_code == 0, res.stderr
    assert json.loads(res.stdout)["input"]["source"] == "hole.igs"
    res = run("info", f)
    assert res.stdout.startswith("hole.igs: IGES, 60 points")


@pytest.mark.parametrize("command", [["info"], ["fit"], ["resample", "--out", "o.csv"],
                                     ["report"],
                                     ["diagnose", "--feed", "2000", "--direction", "ccw"]])
def test_missing_input_is_an_input_error(tmp_path, command):
    # bug: a missing POINTS file exited 2 with click's three-line usage message; it is an
    # input error: exit 3, one line naming the file
    args = [tmp_path / a if a.endswith(".csv") else a for a in command[1:]]
    res = run(command[0], tmp_path / "nope.csv", *args)
    assert res.exit_code == 3, res.output
    assert res.stderr == f"metro: error: {tmp_path / 'nope.csv'}: no such file\n"


def test_folder_as_input_is_an_input_error(tmp_path):
    res = run("info", tmp_path)
    assert res.exit_code == 3
    assert res.stderr == f"metro: error: {tmp_path}: is a folder; expected a file\n"


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="needs file permissions")
def test_unreadable_input_is_an_input_error(tmp_path):
    f = tmp_path / "locked.csv"
    f.write_text("1 2\n3 4\n5 6\n")
    f.chmod(0)
    try:
        res = run("info", f)
    finally:
        f.chmod(0o600)
    assert res.exit_code == 3
    assert "locked.csv: permission denied" in res.stderr and "\n" not in res.stderr[:-1]


def _sparse_circle_with_gaps(noise_mm=0.0, seed=1234):
    """100 points on D44 with three missing (a CMM that skipped them), radii perturbed."""
    t = np.delete(np.linspace(0, 2 * np.pi, 100, endpoint=False), [5, 17, 40])
    r = 22 + np.random.default_rng(seed).normal(0, noise_mm, t.size) if noise_mm else \
        np.full(t.size, 22.0)
    return t, r


def test_resample_noise_free_points_with_gaps_has_no_outliers(tmp_path):
    # bug: the local outlier screen fitted a quadratic to +-8 neighbours; on sparse points
    # (100 on D44) that leaves a curvature bias of ~27 µm that changes next to a gap, so
    # 43 of 97 exact points (5 decimals) were "outliers" and the spline lost 0.75 mm of
    # length. Exact points on a circle have no outliers; the length is 2 pi R to within
    # the spline's chord error on 1.4 mm spacing (1e-4 mm).
    t, r = _sparse_circle_with_gaps()
    f = tmp_path / "cad.csv"
    np.savetxt(f, np.column_stack([r * np.cos(t), r * np.sin(t)]), fmt="%.5f", delimiter=",")
    res = run("resample", f, "--step", "0.1", "--out", tmp_path / "dense.csv", "--json")
    assert res.exit_code == 0, res.stderr
    contour = json.loads(res.stdout)["contour"]
    assert contour["outliers"]["n_outliers"] == 0 and "outlier" not in res.stderr
    assert abs(contour["length_mm"] - 2 * np.pi * 22) < 1e-3


def test_local_screen_still_finds_an_adjacent_pair_on_sparse_points():
    # the circle model of the local screen must not hide outliers: an adjacent pair of
    # +50 µm (50 sigma) and a lone -200 µm on 1 µm noise are found, nothing else
    from metro.points.spline import fit_contour

    t, r = _sparse_circle_with_gaps(noise_mm=1e-3)
    r[[60, 61]] += 0.05
    r[80] -= 0.2
    c = fit_contour(np.column_stack([r * np.cos(t), r * np.sin(t)]))
    assert c.outliers.index.tolist() == [60, 61, 80]
    np.testing.assert_allclose(c.outliers.residual_um, [50, 50, -200], atol=5)  # 5 sigma


@pytest.mark.parametrize("command", [["fit"], ["report"],
                                     ["diagnose", "--feed", "2000", "--direction", "ccw"]])
def test_json_keeps_warnings_on_stderr(tmp_path, command):
    # bug: with --json the skipped-line warnings were dropped (quiet = as_json); --json
    # keeps stdout to one JSON document, the warnings still go to stderr (-q hides them)
    t = np.linspace(0, 2 * np.pi, 90, endpoint=False)
    lines = [f"{22 * np.cos(a):.5f},{22 * np.sin(a):.5f}" for a in t]
    lines[10] = "oops,1"
    f = tmp_path / "part.csv"
    f.write_text("x,y\n" + "\n".join(lines) + "\n")
    res = run(command[0], f, *command[1:], "--json")
    assert res.exit_code == 0, res.stderr
    json.loads(res.stdout)  # exactly one document
    assert "part.csv line 12: field 1 ('oops') is not a number" in res.stderr
    quiet = CliRunner().invoke(cli, ["-q", command[0], str(f), *command[1:], "--json"])
    assert quiet.exit_code == 0 and "oops" not in quiet.stderr


def test_too_few_points_names_the_file(tmp_path):
    # bug: an IGES file holding only arcs (entity 100) or two points failed with the fit's
    # anonymous "points: fewer than 4 points (got 0)"; resample with "fewer than 12 points"
    f = tmp_path / "two.csv"
    f.write_text("0 0\n1 1\n")
    for args, message in [(["fit"], "two.csv: 2 point(s) read, at least 3 needed"),
                          (["report"], "two.csv: 2 point(s) read, at least 4 needed"),
                          (["diagnose", "--feed", "2000", "--direction", "ccw"],
                           "two.csv: 2 point(s) read"),
                          (["resample", "--step", "1", "--out", tmp_path / "o.csv"],
                           "two.csv: fewer than 12 points (2): too few for a smoothing "
                           "spline")]:
        res = run(args[0], f, *args[1:])
        assert res.exit_code == 3, (args, res.stderr)
        assert res.stderr.startswith(f"metro: error: {message}")
        assert res.stderr.count("\n") == 1
    res = run("fit", f, "--line")
    assert res.exit_code == 0 and "straightness 0.000 µm" in res.stdout


def test_outputs_checked_before_the_work(tmp_path):
    # bug: `metro resample --out missing/x.csv` fitted first, then failed with the temporary
    # file's name ("No such file or directory: .../.x.csv.abc123.tmp"), exit 3
    src = SAMPLES / "hole-d44.csv"
    res = run("resample", src, "--step", "0.1", "--out", tmp_path / "no" / "x.csv")
    assert res.exit_code == 2
    assert f"cannot write --out {tmp_path / 'no' / 'x.csv'}: folder {tmp_path / 'no'} " \
           "does not exist" in res.stderr and ".tmp" not in res.stderr
    res = run("report", src, "--out", tmp_path / "no" / "rep")
    assert res.exit_code == 2 and "folder" in res.stderr and not (tmp_path / "no").exists()
    res = run("resample", src, "--step", "0.1", "--noise-um", "-1", "--out", tmp_path / "x.csv")
    assert res.exit_code == 2 and "--noise-um must be > 0, got -1.0" in res.stderr


@pytest.mark.parametrize("name", ["info", "fit", "resample", "report", "diagnose"])
def test_help_lists_exit_codes(name):
    # bug: `metro info --help` and `metro resample --help` did not list the exit codes
    res = run(name, "--help")
    assert res.exit_code == 0
    assert "Exit codes: 0 ok; 1 ran, verdict failed" in " ".join(res.stdout.split())


def test_report_on_a_270_degree_arc_reads_the_true_ellipse(tmp_path):
    # bug: harmonics on a partial arc went up to the numerical condition limit (1e4), so
    # 1 µm of noise on 270 degrees gave a "2 UPR amplitude" of 175 µm for a 5 µm ellipse,
    # and the report diagnosed a 175 µm servo mismatch. Known answer: 5 µm on the 135
    # degree diagonal; noise 1 µm on 300 points gives a standard error ~0.2 µm on 270
    # degrees, so 1 µm is a 5-sigma tolerance.
    rng = np.random.default_rng(1234)
    t = np.linspace(0, 1.5 * np.pi, 300)
    r = 22 - 0.005 * np.cos(2 * (t - np.pi / 4)) + rng.normal(0, 1e-3, t.size)
    f = tmp_path / "arc.csv"
    np.savetxt(f, np.c_[r * np.cos(t), r * np.sin(t)], fmt="%.6f", delimiter=",")
    res = run("report", f, "--json")
    assert res.exit_code == 0, res.stderr
    feature = json.loads(res.stdout)["features"][0]
    two = next(h for h in feature["harmonics"] if h["upr"] == 2)
    assert two["amplitude_um"] == pytest.approx(5.0, abs=1.0)
    assert max(h["amplitude_um"] for h in feature["harmonics"]) < 10  # RONt is ~12 µm
    (d,) = [d for d in feature["diagnosis"] if d["kind"] == "servo_mismatch_or_squareness"]
    assert d["size"] == pytest.approx(5.0, abs=1.0)


def test_report_on_a_short_arc_has_no_harmonics(tmp_path):
    # 90 degrees determine no harmonic at a measurement's condition: none are reported
    t = np.linspace(0, np.pi / 2, 60)
    f = tmp_path / "arc.csv"
    np.savetxt(f, np.c_[22 * np.cos(t), 22 * np.sin(t)], delimiter=",")
    res = run("report", f, "--json")
    assert res.exit_code == 0, res.stderr
    assert json.loads(res.stdout)["features"][0]["harmonics"] == []


def test_not_a_circle_gets_no_machine_diagnosis(tmp_path):
    # bug: `metro report` on a U-shaped B-spline (IGES benchmark 126-000: RONt 6 mm on
    # R 15 mm) diagnosed a "scale mismatch, the X axis travels 4138362 µm/m further"
    s = np.linspace(0, 1, 120)
    u = np.r_[np.c_[np.zeros(40), 30 * s[:40] / s[39]],
              np.c_[30 * s[:40] / s[39], np.full(40, 30.0)],
              np.c_[np.full(40, 30.0), 30 - 30 * s[:40] / s[39]]]
    f = tmp_path / "u.csv"
    np.savetxt(f, u, delimiter=",")
    res = run("report", f, "--json")
    assert res.exit_code == 0, res.stderr
    (d,) = json.loads(res.stdout)["features"][0]["diagnosis"]
    assert d["kind"] == "not_a_circle" and d["unit"] == "%" and d["size"] > 5


def test_bad_corner_kind_names_the_option():
    # bug: `--corner 30,20:side` said "corner kind 'side' unknown" without the option
    res = run("report", SAMPLES / "corner-inner.csv", "--corner", "30,20:side")
    assert res.exit_code == 3
    assert res.stderr == ("metro: error: --corner '30,20:side': corner kind 'side' unknown; "
                          "expected one of inner, outer\n")


def test_half_circle_scan_reports_the_other_circles():
    # bug: on a half circle (0..180 degrees, 1 µm noise) the MICI linear programme failed
    # (HiGHS status 15) and took `metro fit` and `metro report` down with exit 4; the MICI
    # is on the edge of definition there, the other three circles are well defined.
    from metro.fit.circle import reference_circles

    t = np.linspace(0, np.pi, 300)
    for seed in range(4):  # the LP fails for most noise draws
        r = 22 + np.random.default_rng(seed).normal(0, 1e-3, t.size)
        rc = reference_circles(np.c_[r * np.cos(t), r * np.sin(t)])
        assert rc.mici is None and "undefined on an open arc" in rc.undefined["mici"]
        assert rc.lsci.radius_mm == pytest.approx(22, abs=1e-3)  # 3 sigma / sqrt(N) margin
        assert rc.mzci.ront_um < 8  # 1 µm noise on 300 points: about 6 µm


def test_out_inside_a_file_is_refused_before_the_work(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    res = run("resample", SAMPLES / "hole-d44.csv", "--step", "1", "--out", blocker / "x.csv")
    assert res.exit_code == 2 and f"{blocker} is not a folder" in res.stderr


def test_resample_repeated_points_names_the_file(tmp_path):
    # bug: 20 copies of one point failed with "fewer than 5 points (1) for local residuals"
    f = tmp_path / "same.csv"
    f.write_text("1 1\n" * 20)
    res = run("resample", f, "--step", "0.1", "--out", tmp_path / "o.csv")
    assert res.exit_code == 3
    assert res.stderr == ("metro: error: same.csv: fewer than 12 distinct points (1 of 20): too "
                          "few for a smoothing spline\n")


def test_report_folder_for_a_short_arc(tmp_path):
    # bug: on a 90 degree arc the polar plot took sqrt of negative numbers (the MCCI's
    # centre is far off, so rays miss it: RuntimeWarning, an error under pytest) and the
    # harmonics plot and table called max() of no harmonics: internal error, exit 70
    t = np.linspace(0, np.pi / 2, 300)
    r = 22 + np.random.default_rng(1234).normal(0, 1e-3, t.size)
    f = tmp_path / "arc.csv"
    np.savetxt(f, np.c_[r * np.cos(t), r * np.sin(t)], fmt="%.6f", delimiter=",")
    res = run("report", f, "--circle", "D44", "--out", tmp_path / "rep")
    assert res.exit_code == 0, res.stderr
    assert sorted(p.name for p in (tmp_path / "rep").iterdir()) == [
        "circle1-harmonics.png", "circle1-polar.png", "circle1-quadrants.png", "report.json",
        "report.md"]
    assert "Harmonics: none determinable on 90° of arc" in (tmp_path / "rep" / "report.md"
                                                            ).read_text()


def test_polar_plot_leaves_gaps_where_a_reference_circle_is_not_crossed():
    from metro.report.plots import reference_circle_deviation_mm

    # a circle of radius 1 centred 5 mm off the origin: the ray at 90 degrees misses it
    dev = reference_circle_deviation_mm([5.0, 0.0], 1.0, [0.0, np.pi / 2], origin_mm=[0, 0],
                                        base_radius_mm=0.0)
    assert dev[0] == pytest.approx(6.0, abs=1e-12) and np.isnan(dev[1])


def test_polar_plot_of_a_partial_arc_is_not_closed_across_the_gap():
    # bug: the measured line of a 270 degree arc was closed with a chord across the gap,
    # and the reference circles were drawn all round (on a short arc the MCCI then set
    # the magnification)
    from metro.report.plots import plot_polar_deviation
    from metro.report.report import evaluate_circle

    t = np.linspace(0, 1.5 * np.pi, 200)
    r = 22 + 0.002 * np.cos(3 * t)
    ev = evaluate_circle(np.c_[r * np.cos(t), r * np.sin(t)])
    ax = plot_polar_deviation(ev)
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    x, y = lines["measured"].get_data()
    assert len(x) == 200 and np.hypot(x[0] - x[-1], y[0] - y[-1]) > 20  # ends 270° apart
    ang = np.mod(np.degrees(np.arctan2(*lines["MCCI"].get_data()[::-1])), 360)
    assert ang.max() < 270.5  # nothing drawn in the 270..360 degree gap
