"""``metro fit`` through click's CliRunner: exit codes, parsed JSON, stderr."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli


def write_hole(path, n=200, *, noise=5e-4, seed=1234):
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, 2 * np.pi, n)
    r = 22.005 + noise * rng.standard_normal(n)
    np.savetxt(path, np.c_[10 + r * np.cos(t), 5 + r * np.sin(t)], delimiter=",",
               header="x,y", comments="")
    return path


def run(args):
    return CliRunner().invoke(cli, args, obj=None)


def test_fit_circle_json(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["fit", str(f), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["schema"] == "metro.fit/1" and doc["input"]["n_points"] == 200
    feat = doc["features"][0]
    assert feat["kind"] == "circle" and set(feat) == {"kind", "lsci", "mzci", "mici", "mcci"}
    from metro.fit.circle import fit_circle

    pts = np.loadtxt(f, delimiter=",", skiprows=1)
    ref = fit_circle(pts, method="mzci")
    assert feat["mzci"]["ront_um"] == pytest.approx(ref.ront_um, abs=1e-9)
    assert feat["lsci"]["center_mm"] == pytest.approx([10, 5], abs=5e-4)


def test_fit_single_method_and_text(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["fit", str(f), "--method", "mcci", "--json"])
    assert set(json.loads(res.stdout)["features"][0]) == {"kind", "mcci"}
    res = run(["fit", str(f)])
    assert res.exit_code == 0
    assert "MZCI: centre (" in res.stdout and "RONq" in res.stdout


def test_fit_line(tmp_path):
    f = tmp_path / "edge.csv"
    x = np.linspace(0, 50, 60)
    np.savetxt(f, np.c_[x, 2 + 0.5 * x], delimiter=",")
    res = run(["fit", str(f), "--line", "--json"])
    assert res.exit_code == 0, res.output
    line = json.loads(res.stdout)["features"][0]
    assert line["kind"] == "line"
    assert line["angle_deg"] == pytest.approx(np.degrees(np.arctan(0.5)), abs=1e-9)
    assert line["straightness_um"] == pytest.approx(0.0, abs=1e-6)


def test_fit_collinear_circle_is_input_error(tmp_path):
    f = tmp_path / "line.csv"
    f.write_bytes(b"0,0\n1,1\n2,2\n3,3\n")
    res = run(["fit", str(f)])
    assert res.exit_code == 3
    assert "metro: error: points are collinear: no circle fits them" in res.stderr


def test_fit_bad_method_is_usage_error(tmp_path):
    f = write_hole(tmp_path / "hole.csv")
    res = run(["fit", str(f), "--method", "gauss"])
    assert res.exit_code == 2
    assert "lsci" in res.stderr and "mzci" in res.stderr


@pytest.mark.parametrize("name", ["cir2d1", "cir2d12", "cir2d22", "cir2d20"])
def test_fit_nist_file_end_to_end(name):
    # reader (count line, x y z) + projection on the coordinate plane + LSCI, against
    # NIST's reference fit (centre, diameter); 1e-8 mm as in test_circle_nist.py
    from pathlib import Path

    data = Path(__file__).resolve().parents[1] / "data" / "nist-circle2d"
    res = run(["fit", str(data / f"{name}.ds"), "--method", "lsci", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    plane = doc["input"]["plane"]
    ref = np.array((data / f"{name}.fit").read_text().split(), dtype=float)
    rel = ref[:3] - np.array(plane["origin_mm"])
    expected = [rel @ np.array(plane["u_axis"]), rel @ np.array(plane["v_axis"])]
    fit = doc["features"][0]["lsci"]
    assert fit["center_mm"] == pytest.approx(expected, abs=1e-8)
    assert 2 * fit["radius_mm"] == pytest.approx(ref[6], abs=1e-8)


def test_fit_mici_on_short_arc_is_input_error(tmp_path):
    f = tmp_path / "arc.csv"
    t = np.linspace(0, np.pi / 2, 40)
    np.savetxt(f, np.c_[22 * np.cos(t), 22 * np.sin(t)], delimiter=",")
    res = run(["fit", str(f), "--method", "mici"])
    assert res.exit_code == 3
    assert "metro: error: mici: the maximum inscribed circle is undefined on an open arc: the " \
        "points cover less than 180 degrees around the centre" in res.stderr
    # all four: the MICI is null with the reason, the others are fitted
    doc = json.loads(run(["fit", str(f), "--json"]).stdout)["features"][0]
    assert doc["mici"] is None and "less than 180 degrees" in doc["undefined"]["mici"]
    assert doc["mzci"]["radius_mm"] == pytest.approx(22.0, abs=1e-9)
    text = run(["fit", str(f)]).stdout
    assert "MICI: not defined: the maximum inscribed circle is undefined on an open arc: " \
        "the points cover less than 180 degrees" in text
    rep = run(["report", str(f), "--circle", "D44", "--json"])
    assert rep.exit_code == 0, rep.output
    assert json.loads(rep.stdout)["features"][0]["mici"] is None


NIST = __import__("pathlib").Path(__file__).resolve().parents[1] / "data" / "nist-circle2d"


@pytest.mark.parametrize("name", ["cir2d5", "cir2d28"])
def test_fit_near_half_circle_keeps_the_others(name):
    # NIST cir2d5/cir2d28 cover barely 180 degrees: before, `metro fit --method mici` exited
    # 4 ("did not converge"); now the MICI is undefined on an open arc (exit 3, one line)
    # and plain `metro fit` reports the other three
    res = run(["fit", str(NIST / f"{name}.ds"), "--method", "mici"])
    assert res.exit_code == 3, res.output
    err = res.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("metro: error: mici: the maximum inscribed "
                                               "circle is undefined on an open arc")
    res = run(["fit", str(NIST / f"{name}.ds"), "--json"])
    assert res.exit_code == 0, res.output
    feat = json.loads(res.stdout)["features"][0]
    assert feat["mici"] is None and "undefined on an open arc" in feat["undefined"]["mici"]
    assert all(feat[m] is not None for m in ("lsci", "mzci", "mcci"))
    ref = np.array((NIST / f"{name}.fit").read_text().split(), dtype=float)
    assert 2 * feat["lsci"]["radius_mm"] == pytest.approx(ref[6], abs=1e-8)


def test_fit_three_points_nist_cir2d9():
    # NIST cir2d9 has 3 points: refused before (exit 3 "at least 4 needed"); the LSCI is
    # NIST's circle, MCCI and MICI are the same circumcircle (an acute triangle), the MZCI
    # is not defined (needs 4 points)
    res = run(["fit", str(NIST / "cir2d9.ds"), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    feat = doc["features"][0]
    ref = np.array((NIST / "cir2d9.fit").read_text().split(), dtype=float)
    for m in ("lsci", "mcci", "mici"):
        assert 2 * feat[m]["radius_mm"] == pytest.approx(ref[6], abs=1e-8)
    assert feat["mzci"] is None and "at least 4 points" in feat["undefined"]["mzci"]
    res = run(["fit", str(NIST / "cir2d9.ds"), "--method", "lsci"])
    assert res.exit_code == 0 and "LSCI: centre (" in res.stdout
    res = run(["fit", str(NIST / "cir2d9.ds"), "--method", "mzci"])
    assert res.exit_code == 3 and "mzci: needs at least 4 points, got 3" in res.stderr
