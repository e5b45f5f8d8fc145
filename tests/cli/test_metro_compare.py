"""``metro compare`` end to end: a feeddrive circle study against the bundled measured hole.

The measured sample ``data/samples/hole-d44.csv`` is made by ``metro.samples.HoleSample``
(defaults): radius error 15 µm, a 2-lobe ellipse of a = v dt / 2 = 5 µm (Y lagging by
0.3 ms at 2000 mm/min: major axis at 135 degrees), 1 µm probing noise, 4 µm reversal spikes.
The simulation (Kp 2730.7, Kpy 4096.05 = 1.5 Kp: Kv 43.7 / 65.5 1/s) predicts an ellipse
of (v / 2)|1/Kvx - 1/Kvy| = 127 µm with X lagging (major axis at 45 degrees). So the two do
not agree, and the test states by how much: the sample is not a cut of that setting.
"""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from feeddrive.cli import cli as feeddrive_main
from metro.cli import cli as metro_main
from metro.resources import data_path
from metro.samples import HoleSample


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "circle"
    r = CliRunner().invoke(feeddrive_main, ["study", "circle", "--radius", "22", "--feed", "2000",
                                            "--kp", "2730.7", "--kpy", "4096.05", "--out",
                                            str(out), "--json"])
    assert r.exit_code == 0, r.output
    return out, json.loads(r.stdout)


def _run(*args):
    return CliRunner().invoke(metro_main, [str(a) for a in args])


def test_compare_bundled_hole_with_circle_study(study):
    out, sdoc = study
    hole = data_path("samples/hole-d44.csv")
    r = _run("compare", hole, out / "predicted.csv", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["schema"] == "metro.compare/1" and doc["units"]["ront_um"] == "um"
    a = doc["alignment"]
    assert a["method"] == "best-fit" and not a["rotation_determined"]
    # the sample's centre is (0.004, -0.003) mm: the alignment takes it out (1 µm noise
    # and the spikes: within 1 µm)
    assert a["translation_mm"] == pytest.approx([-0.004, 0.003], abs=1e-3)
    [f] = doc["features"]
    assert f["kind"] == "circle" and f["nominal"]["diameter_mm"] == pytest.approx(44, abs=1e-6)
    m, p = f["measured"], f["predicted"]
    truth = HoleSample()
    # measured: radius error 15 µm + mean of the spikes (4 µm x 2/90 = 0.09 µm); 1 µm noise
    # over 360 points -> within 0.5 µm
    assert m["radius_error_um"] == pytest.approx(truth.radius_error_um, abs=0.5)
    assert m["ellipse"]["amplitude_um"] == pytest.approx(truth.lobe_amplitude_um, abs=0.3)
    assert m["ellipse"]["major_axis_deg"] == pytest.approx(135.0, abs=2.0)
    # predicted: metro's evaluation of the simulated contour against the study's own
    # ellipse (feeddrive's analysis, same run): within 1.5 µm and 1 degree
    assert p["ellipse"]["amplitude_um"] == pytest.approx(sdoc["ellipse"]["amplitude_um"],
                                                         abs=1.5)
    assert p["ellipse"]["major_axis_deg"] == pytest.approx(sdoc["ellipse"]["major_axis_deg"],
                                                           abs=1.0)
    # the stated result: they differ; the predicted ellipse is ~25x the measured one and
    # turned by ~90 degrees (the other axis lags)
    assert p["ellipse"]["amplitude_um"] > 20 * m["ellipse"]["amplitude_um"]
    assert abs(f["difference"]["ellipse_major_axis_deg"]) == pytest.approx(90, abs=3)
    assert m["ront_um"] < p["ront_um"]


def test_text_and_report_folder(study, tmp_path):
    out, _ = study
    hole = data_path("samples/hole-d44.csv")
    rep = tmp_path / "cmp"
    r = _run("compare", hole, out / "predicted.csv", "--out", rep)
    assert r.exit_code == 0, r.output
    assert "2-lobe amplitude [µm]" in r.stdout and "report written to" in r.stdout
    names = sorted(p.name for p in rep.iterdir())
    assert names == ["feature1-overlay.png", "feature1-polar.png", "overlay.png", "report.json",
                     "report.md"]
    doc = json.loads((rep / "report.json").read_text())
    assert doc["features"][0]["kind"] == "circle"
    assert "| circle 1 (D44) | RONt LSCI [µm] |" in (rep / "report.md").read_text()
    r = _run("compare", hole, out / "predicted.csv", "--out", rep)
    assert r.exit_code == 2 and "--overwrite" in r.output


def test_nominal_alignment_and_named_feature(study):
    out, _ = study
    r = _run("compare", data_path("samples/hole-d44.csv"), out / "predicted.csv", "--align",
             "nominal", "--feature", "circle:D44@0,0", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["alignment"]["translation_mm"] == [0.0, 0.0]
    assert doc["features"][0]["named"]
    assert doc["features"][0]["measured"]["center_mm"] == pytest.approx([0.004, -0.003],
                                                                        abs=1e-3)


def test_iges_measured_gives_the_csv_numbers(study):
    """metro.samples writes the same points (rounded to 1e-6 mm) to both formats."""
    out, _ = study
    docs = []
    for name in ("hole-d44.csv", "hole-d44.igs"):
        r = _run("compare", data_path(f"samples/{name}"), out / "predicted.csv", "--json")
        assert r.exit_code == 0, r.output
        docs.append(json.loads(r.stdout)["features"][0]["measured"])
    assert docs[1]["radius_error_um"] == pytest.approx(docs[0]["radius_error_um"], abs=1e-6)
    assert docs[1]["ront_um"] == pytest.approx(docs[0]["ront_um"], abs=1e-6)


def test_errors(study, tmp_path):
    out, _ = study
    hole = data_path("samples/hole-d44.csv")
    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"t,x,y\n0,0,0\n")
    r = _run("compare", hole, bad)
    assert r.exit_code == 3
    assert "bad.csv line 1: expected the predicted.csv header" in r.stderr
    r = _run("compare", hole, out / "predicted.csv", "--align", "icp")
    assert r.exit_code == 2 and "best-fit" in r.stderr and "nominal" in r.stderr
    r = _run("compare", hole, out / "predicted.csv", "--feature", "slot:4")
    assert r.exit_code == 3 and "expected circle:D<diameter>[@X,Y] or corner:X,Y" in r.stderr
    r = _run("compare", data_path("samples/corner-inner.csv"), out / "predicted.csv",
             "--align", "nominal")
    assert r.exit_code == 3 and "is it the same part?" in r.stderr
    r = _run("compare", hole, out / "predicted.csv", "--feature", "circle:D30")
    assert r.exit_code == 3 and "no circle of about that diameter" in r.stderr


def test_corner_study_measured_sampled_from_its_prediction(tmp_path):
    """A real simulated corner (feeddrive study corner, 15000 mm/min): a "measured" cloud
    made from its own predicted contour (every 2nd sample, turned by 3 degrees, shifted,
    0.5 µm noise) must be aligned back and give the predicted numbers."""
    import numpy as np

    from metro.io import write_csv
    from metro.io.predicted import read_predicted_csv

    out = tmp_path / "corner"
    r = CliRunner().invoke(feeddrive_main, ["study", "corner", "--out", str(out)])
    assert r.exit_code == 0, r.output
    pos = read_predicted_csv(out / "predicted.csv").position_mm()[::2]
    th = np.radians(3.0)
    rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    meas = (pos - [1.0, 2.0]) @ rot + np.random.default_rng(5).normal(0, 5e-4, pos.shape)
    write_csv(tmp_path / "meas.csv", meas)
    r = _run("compare", tmp_path / "meas.csv", out / "predicted.csv", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    a, pa = doc["alignment"], doc["predicted_alignment"]
    # both are fitted to the programmed path: the measured transform is the known one
    # followed by the simulated contour's own best fit (0.5 µm noise on ~680 points:
    # standard errors ~0.03 µm, ~1e-4 deg; written with 9 digits)
    t = np.radians(pa["rotation_deg"])
    rp = np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    assert a["rotation_deg"] == pytest.approx(3.0 + pa["rotation_deg"], abs=1e-3)
    np.testing.assert_allclose(a["translation_mm"], rp @ [1.0, 2.0] + pa["translation_mm"],
                               atol=5e-4)
    corner = next(f for f in doc["features"] if f["kind"] == "corner")
    assert corner["nominal"]["vertex_mm"] == pytest.approx([20.0, 0.0], abs=1e-6)
    # every 2nd sample (0.5 mm apart at 15000 mm/min) and 0.5 µm noise: within 1.5 µm
    assert corner["measured"]["corner_deviation_um"] == pytest.approx(
        corner["predicted"]["corner_deviation_um"], abs=1.5)


def test_missing_input_is_an_input_error(tmp_path):
    missing = tmp_path / "nope.csv"
    r = _run("compare", missing, data_path("samples/hole-d44.csv"))
    assert r.exit_code == 3
    assert r.stderr.count("\n") == 1 and "metro: error:" in r.stderr and "nope.csv" in r.stderr


def test_testpart1_every_corner_of_the_part_is_compared(tmp_path):
    """The bundled G-code part simulated (Kp 2730.7, 2000 mm/min, the outer contour in G64:
    the reference passes each vertex between two samples 33 µm apart), measured = every
    5th simulated cut sample: the 4 corners of the square hole (G61) and the 6 of the
    outer contour are found at their programmed vertices; the lead-ins onto the middle of
    an edge (hole, slot, outer top edge) and the lead-out are T-junctions, no corners."""
    from metro.compare.compare import cut_mask
    from metro.io import write_csv
    from metro.io.predicted import read_predicted_csv

    out = tmp_path / "tp1"
    r = CliRunner().invoke(feeddrive_main, ["simulate", "program",
                                            str(data_path("samples/testpart1.nc")),
                                            "--kp", "2730.7", "--out", str(out)])
    assert r.exit_code == 0, r.output
    pred = read_predicted_csv(out / "predicted.csv")
    write_csv(tmp_path / "meas.csv", pred.position_mm()[cut_mask(pred)][::5])
    r = _run("compare", tmp_path / "meas.csv", out / "predicted.csv", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    corners = [f for f in doc["features"] if f["kind"] == "corner"]
    # N240-N270 (square hole) then N350-N400 (outer contour, the notch's inner corner 2nd)
    expected = [[80, 65], [80, 50], [95, 50], [95, 65],
                [115, 85], [115, 70], [130, 70], [130, 0], [0, 0], [0, 85]]
    assert len(corners) == len(expected)
    for f, v in zip(corners, expected, strict=True):
        assert f["nominal"]["vertex_mm"] == pytest.approx(v, abs=1e-6)
        # the cloud samples the ~0.6 mm corner rounding every 167 µm (5 x 33 µm): its
        # corner deviation within 4 µm of the full prediction's (seen: up to 2.4 µm)
        assert f["measured"]["corner_deviation_um"] == pytest.approx(
            f["predicted"]["corner_deviation_um"], abs=4.0)
    assert [f["kind"] for f in doc["features"]].count("circle") == 1


def test_text_prints_round_off_as_zero(tmp_path):
    """bug (#16 item 7): a simulated corner compared with its own positions printed the
    straightness of an exact straight as 4.89e-16 (float round-off); the text rounds to
    0.0001 µm and never prints an exponent. The JSON keeps the full numbers."""
    from metro.io import write_csv
    from metro.io.predicted import read_predicted_csv

    out = tmp_path / "corner"
    r = CliRunner().invoke(feeddrive_main, ["study", "corner", "--out", str(out)])
    assert r.exit_code == 0, r.output
    write_csv(tmp_path / "self.csv", read_predicted_csv(out / "predicted.csv").position_mm())
    args = ("compare", tmp_path / "self.csv", out / "predicted.csv")
    text = _run(*args)
    doc = json.loads(_run(*args, "--json").stdout)
    assert text.exit_code == 0, text.output
    assert "e-" not in text.stdout and "e+" not in text.stdout
    rows = [ln.split() for ln in text.stdout.splitlines() if "straightness [µm]" in ln]
    straights = [f for f in doc["features"] if f["kind"] == "straight"]
    assert len(rows) == len(straights) >= 2
    for row, f in zip(rows, straights, strict=True):
        for printed, value in zip(row[-3:], (f["measured"]["straightness_um"],
                                             f["predicted"]["straightness_um"],
                                             f["difference"]["straightness_um"]), strict=True):
            # 4 significant digits or 0.0001 µm, whichever is coarser
            step = max(1e-4, 10.0 ** (np.floor(np.log10(abs(value))) - 3) if value else 0)
            assert abs(float(printed) - value) <= step / 2 + 1e-12, (printed, value)
    # the first leg runs along x exactly: its straightness is round-off, printed as 0
    assert rows[0][-3:] == ["0", "0", "0"] and 0 < abs(straights[0]["measured"][
        "straightness_um"]) < 1e-9
