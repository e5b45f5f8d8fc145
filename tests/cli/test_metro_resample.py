"""``metro resample``: spline + dense resampling to CSV or IGES."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli
from metro.io import read_points, write_csv


def _run(*args):
    return CliRunner().invoke(cli, ["resample", *map(str, args)])


@pytest.fixture
def hole(tmp_path):
    rng = np.random.default_rng(1234)
    t = np.sort(rng.uniform(0, 2 * np.pi, 240))
    r = 22.0 + 0.001 * rng.normal(size=t.size)
    r[17] += 0.08                                    # one probing outlier, 80 um
    f = tmp_path / "hole.csv"
    write_csv(f, np.column_stack([3 + r * np.cos(t), -2 + r * np.sin(t)]))
    return f


@pytest.mark.parametrize("suffix", [".csv", ".igs"])
def test_resample_writes_dense_contour(tmp_path, hole, suffix):
    out = tmp_path / f"dense{suffix}"
    result = _run(hole, "--step", "0.05", "--out", out, "--json", "--noise-um", "1")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["input"]["n_points"] == 240 and doc["contour"]["closed"] is True
    assert doc["contour"]["outliers"]["index"] == [17]
    assert "1 outlier(s) left out of the spline" in result.stderr
    dense = read_points(out).points
    # 2 pi 22 / 0.05 = 2764.6 -> 2765 segments of a closed loop (no repeated point)
    assert len(dense) == doc["output"]["n_points"] == 2765
    assert doc["output"]["step_mm"] == pytest.approx(2 * np.pi * 22 / 2765, rel=1e-4)
    r = np.hypot(dense[:, 0] - 3, dense[:, 1] + 2)
    # the spline stays within a few noise sigmas (1 um) of the true circle once the
    # outlier is out; 5 um allows for the smoothing's bias and chance
    assert np.abs(r - 22).max() < 5e-3
    gaps = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    assert np.ptp(gaps) < 1e-4


def test_n_points_and_text_output(tmp_path, hole):
    out = tmp_path / "d.csv"
    result = _run(hole, "--n-points", "500", "--out", out)
    assert result.exit_code == 0, result.output
    length = float(result.stdout.split("length ")[1].split()[0])
    assert length == pytest.approx(2 * np.pi * 22, abs=1e-3)   # 1 um noise: tiny bias only
    assert f"wrote {out}: 500 points" in result.output
    assert len(read_points(out).points) == 500


def test_errors(tmp_path, hole):
    out = tmp_path / "d.csv"
    out.write_text("old")
    result = _run(hole, "--step", "0.1", "--out", out)
    assert result.exit_code == 2 and "exists; pass --overwrite" in result.stderr
    assert out.read_text() == "old"
    assert _run(hole, "--step", "0.1", "--out", out, "--overwrite").exit_code == 0
    result = _run(hole, "--step", "0.1", "--out", tmp_path / "d.dxf")
    assert result.exit_code == 2
    assert "unknown suffix '.dxf'; expected one of .csv, .txt, .igs, .iges" in result.stderr
    result = _run(hole, "--out", tmp_path / "e.csv")
    assert result.exit_code == 2 and "give exactly one of --step or --n-points" in result.stderr
    result = _run(hole, "--step", "-1", "--out", tmp_path / "e.csv")
    assert result.exit_code == 2 and "--step must be > 0, got -1.0" in result.stderr
    few = tmp_path / "few.csv"
    few.write_text("0 0\n1 0\n1 1\n")
    result = _run(few, "--step", "0.1", "--out", tmp_path / "f.csv")
    assert result.exit_code == 3
    assert "fewer than 12 points (3): too few for a smoothing spline" in result.stderr


@pytest.mark.parametrize("suffix", [".csv", ".igs"])
def test_file_written_meanwhile_is_not_replaced(tmp_path, hole, monkeypatch, suffix):
    # bug (#18, report folders): the existence check ran before the fit, the final rename
    # replaced whatever another run had written since; now the rename is exclusive and
    # the run that finishes second fails with a usage error (exit 2)
    import metro.points.spline as spline

    out = tmp_path / f"d{suffix}"
    fit = spline.fit_contour

    def fit_while_another_run_writes(*args, **kwargs):
        out.write_text("the other run's file")
        return fit(*args, **kwargs)

    monkeypatch.setattr(spline, "fit_contour", fit_while_another_run_writes)
    result = _run(hole, "--step", "0.1", "--out", out)
    assert result.exit_code == 2, result.output
    assert f"{out} exists (written by another run meanwhile); pass --overwrite" in result.stderr
    assert out.read_text() == "the other run's file"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["hole.csv", out.name])
    # asked to overwrite, it replaces the file
    result = _run(hole, "--step", "0.1", "--out", out, "--overwrite", "--json")
    assert result.exit_code == 0, result.output
    assert len(read_points(out).points) == json.loads(result.stdout)["output"]["n_points"] > 1000


def test_text_output_says_micrometre(tmp_path, hole):
    result = _run(hole, "--step", "0.1", "--out", tmp_path / "d.csv", "--noise-um", "1")
    assert result.exit_code == 0, result.output
    assert "(sigma 1.00 µm)" in result.stdout and " um" not in result.output
    assert "(threshold" in result.stderr and "µm" in result.stderr
