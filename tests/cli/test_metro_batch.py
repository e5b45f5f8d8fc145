"""``metro batch`` through click's CliRunner, on holes generated with metro.samples (#16 item 9).

Five noise-free holes of known diameters 44.00 ... 44.04 mm: the LSCI diameter is the
generated one, so the statistics are known by hand: mean 44.02 mm, σ (n − 1) =
sqrt(0.001 / 4) = 0.0158114 mm; with ±50 µm on the diameter Cp = 0.1 / (6σ) = 1.054093 and
Cpk = min(44.05 − 44.02, 44.02 − 43.95) / (3σ) = 0.03 / 0.0474342 = 0.632456.
"""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from click.testing import CliRunner

from metro.cli import cli
from metro.commands.batch import capability
from metro.samples import HoleSample

DIAMETERS = (44.00, 44.01, 44.02, 44.03, 44.04)


def _hole(path, diameter_mm):
    s = HoleSample(diameter_mm=diameter_mm, center_mm=(0.0, 0.0), radius_error_um=0.0,
                   noise_um=0.0, lag_difference_ms=0.0, spike_um=0.0, angle_jitter_deg=0.0)
    np.savetxt(path, s.points(), delimiter=",", fmt="%.6f")


@pytest.fixture
def holes(tmp_path):
    folder = tmp_path / "holes"
    folder.mkdir()
    for i, d in enumerate(DIAMETERS, start=1):
        _hole(folder / f"part{i}.csv", d)
    return folder


def run(*args):
    return CliRunner().invoke(cli, ["batch", *map(str, args)])


def _stat(doc, characteristic):
    (row,) = [s for s in doc["statistics"] if s["characteristic"] == characteristic]
    return row


def test_capability_against_hand_computed_values():
    s = capability([1.0, 2.0, 3.0, 4.0, 5.0], lsl=0.0, usl=7.0)
    sigma = (10 / 4) ** 0.5                               # 1.5811388
    assert s["mean"] == 3.0 and s["std"] == pytest.approx(sigma)
    assert s["cp"] == pytest.approx(7 / (6 * sigma))      # 0.737865
    assert s["cpk"] == pytest.approx(3 / (3 * sigma))     # min(4, 3) / 3σ = 0.632456
    one_sided = capability([1.0, 2.0, 3.0, 4.0, 5.0], usl=7.0)
    assert one_sided["cp"] is None and one_sided["cpk"] == pytest.approx(4 / (3 * sigma))
    assert capability([2.0])["std"] is None and capability([2.0, 2.0])["cpk"] is None


def test_folder_statistics_match_hand_computed_values(holes):
    res = run(holes, "--circle", "D44@0,0", "--diameter-tol-um", 50, "--json",
              "--backend", "serial")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["schema"] == "metro.batch/1" and doc["ok"] is True and doc["n_files"] == 5
    d = _stat(doc, "diameter_mm")
    assert d["n"] == 5 and d["mean"] == pytest.approx(44.02, abs=1e-6)
    assert d["std"] == pytest.approx(0.0158114, rel=1e-4)
    assert d["min"] == pytest.approx(44.00, abs=1e-6) and d["max"] == pytest.approx(44.04, abs=1e-6)
    assert (d["lsl"], d["usl"]) == pytest.approx((43.95, 44.05))
    assert d["cp"] == pytest.approx(1.054093, rel=1e-4)
    assert d["cpk"] == pytest.approx(0.632456, rel=1e-4)
    assert [p["part"] for p in doc["parts"]] == [f"part{i}.csv" for i in range(1, 6)]


def test_failed_file_is_named_and_batch_goes_on_exit_3(holes):
    # one rule with nesting batch (#16): a file that cannot be read is an input error, and
    # the batch exits with its code at the end (it was 1, the out-of-tolerance code)
    (holes / "broken.csv").write_text("hello\n", encoding="utf-8")
    res = run(holes, "--circle", "D44", "--json")
    assert res.exit_code == 3
    doc = json.loads(res.stdout)
    assert doc["n_failed"] == 1 and doc["n_ok"] == 5 and doc["ok"] is False
    (bad,) = [p for p in doc["parts"] if p["status"] == "failed"]
    assert bad["part"] == "broken.csv" and "broken.csv" in res.stderr
    assert _stat(doc, "diameter_mm")["n"] == 5


def test_out_of_tolerance_exits_1(holes):
    # profile limit t/2 = 15 µm: part5 (radius +20 µm) fails it; the diameter limit ±10 µm
    # fails part3 (+20 µm) to part5; part1 and part2 pass both
    res = run(holes, "--circle", "D44@0,0", "--tolerance-um", 30, "--diameter-tol-um", 10,
              "--json")
    assert res.exit_code == 1, res.stderr
    doc = json.loads(res.stdout)
    status = {p["part"]: p["status"] for p in doc["parts"]}
    assert status["part1.csv"] == status["part2.csv"] == "ok"
    assert status["part5.csv"] == "out_of_tolerance"
    assert "diameter" in [p for p in doc["parts"] if p["part"] == "part5.csv"][0]["failed_checks"]
    assert _stat(doc, "ront_um")["usl"] == 30 and _stat(doc, "profile_um")["usl"] == 15


def test_manifest_with_per_file_features_and_out_folder(holes, tmp_path):
    manifest = tmp_path / "parts-manifest.csv"   # beside nothing: paths are relative to it
    # the circle spec holds a comma: quote it as a CSV cell
    manifest.write_text("file,part,circle,diameter_tol_um\n" + "".join(
        f'holes/part{i}.csv,P{i},"D44@0,0",50\n' for i in range(1, 6)), encoding="utf-8")
    out = tmp_path / "batch-out"
    res = run("--manifest", manifest, "--out", out, "--csv", tmp_path / "stats.csv", "--json",
              "--backend", "process", "--workers", 2)
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert [p["part"] for p in doc["parts"]] == ["P1", "P2", "P3", "P4", "P5"]
    assert _stat(doc, "diameter_mm")["cpk"] == pytest.approx(0.632456, rel=1e-4)
    assert {"report.md", "report.json", "summary.csv", "parts.csv", "trend.png"} <= {
        p.name for p in out.iterdir()}
    with open(tmp_path / "stats.csv", encoding="utf-8") as fh:
        stats = {r["characteristic"]: r for r in csv.DictReader(fh)}
    assert float(stats["diameter_mm"]["cp"]) == pytest.approx(1.054093, rel=1e-4)
    md = (out / "report.md").read_text(encoding="utf-8")
    assert "| circle 1 | diameter_mm |" in md and "trend.png" in md
    assert json.loads((out / "report.json").read_text(encoding="utf-8"))["n_files"] == 5


def test_manifest_errors_and_usage(holes, tmp_path):
    bad = tmp_path / "m.csv"
    bad.write_text("file,colour\npart1.csv,red\n", encoding="utf-8")
    res = run("--manifest", bad)
    assert res.exit_code == 3 and "unknown column(s) 'colour'" in res.stderr
    bad.write_text("file,tolerance_um\npart1.csv,-3\n", encoding="utf-8")
    res = run("--manifest", bad)
    assert res.exit_code == 3 and "m.csv line 2: tolerance_um" in res.stderr
    assert run().exit_code == 2
    assert run(holes, "--manifest", bad).exit_code == 2
    assert run(tmp_path / "empty*.csv").exit_code == 2
    out = tmp_path / "exists"
    out.mkdir()
    assert run(holes, "--out", out).exit_code == 2


def test_a_failed_file_outranks_out_of_tolerance(holes):
    # part5 is out of tolerance (exit 1 alone, test above); with a broken file as well the
    # batch exits 3: the worst code of metro.clikit.batch_exit_code
    (holes / "broken.csv").write_text("hello\n", encoding="utf-8")
    res = run(holes, "--circle", "D44@0,0", "--tolerance-um", 30, "--json")
    doc = json.loads(res.stdout)
    assert doc["n_failed"] == 1 and doc["n_out_of_tolerance"] >= 1
    assert res.exit_code == 3


@pytest.mark.parametrize(("failed", "verdict_failed", "code"), [
    ([], False, 0), ([], True, 1), ([3], False, 3), ([3], True, 3), ([4, 3], True, 4),
    ([3, 70], False, 70)])
def test_batch_exit_code_rule(failed, verdict_failed, code):
    from metro.clikit import batch_exit_code

    assert batch_exit_code(failed, verdict_failed=verdict_failed) == code


ROUNDING_MM = (0.25, 0.30, 0.50)  # the sampled arc has a point on the bisector (every 0.05 mm)


@pytest.fixture
def corners(tmp_path):
    """Three noise-free inner corners at the nominal vertex (30, 20), rounding 0.25, 0.30 and
    0.50 mm, straight legs."""
    from metro.samples import CornerSample

    folder = tmp_path / "corners"
    folder.mkdir()
    for i, r in enumerate(ROUNDING_MM, start=1):
        s = CornerSample(rounding_radius_mm=r, overshoot_um=0.0, leg1_offset_um=0.0,
                         noise_um=0.0, leg_length_mm=12)
        np.savetxt(folder / f"corner{i}.csv", s.points(), delimiter=",", fmt="%.7f")
    return folder


def test_corner_statistics_match_the_generated_corners(corners):
    # #16: metro batch evaluated circles only; corners as metro report --corner measures them
    res = run(corners, "--corner", "30,20:inner", "--json", "--backend", "serial")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert [s["feature"] for s in doc["statistics"]] == ["corner 1"] * 5  # no circle
    assert {p["feature"] for p in doc["parts"]} == {None}  # a part's circle: none here
    # the rounding arc crosses the bisector R (sqrt 2 - 1) from the vertex: 103.55 ... 207.11
    want = np.array(ROUNDING_MM) * (np.sqrt(2) - 1) * 1e3
    b = _stat(doc, "bisector_deviation_um")
    got = [p["corners"][0]["bisector_deviation_um"] for p in doc["parts"]]
    assert got == pytest.approx(want, abs=0.01)  # noise-free; 7-decimal file: 0.1 nm
    assert b["n"] == 3 and b["mean"] == pytest.approx(np.mean(want), abs=0.01)
    assert b["std"] == pytest.approx(np.std(want, ddof=1), abs=0.01)
    assert b["cp"] is None and b["usl"] is None  # no limits on corners, as in metro report
    r = _stat(doc, "rounding_radius_mm")
    assert r["mean"] == pytest.approx(np.mean(ROUNDING_MM), abs=0.005)
    assert _stat(doc, "angle_deg")["mean"] == pytest.approx(90.0, abs=1e-3)
    assert _stat(doc, "vertex_offset_um")["max"] == pytest.approx(0.0, abs=0.01)
    # a nominal 3 µm left and 4 µm below the generated vertex: 5 µm off for every part
    res = run(corners, "--corner", "29.997,19.996:inner", "--json", "--backend", "serial")
    v = _stat(json.loads(res.stdout), "vertex_offset_um")
    assert (v["min"], v["max"]) == pytest.approx((5.0, 5.0), abs=0.01)
    # each part's values are metro report's for the same file
    rep = CliRunner().invoke(cli, ["report", str(corners / "corner2.csv"), "--corner",
                                   "30,20:inner", "--json"])
    (feature,) = json.loads(rep.stdout)["features"]
    assert got[1] == pytest.approx(feature["bisector_deviation_um"], abs=1e-12)


def test_corners_from_a_manifest_beside_a_circle(corners, holes, tmp_path):
    manifest = tmp_path / "parts.csv"
    manifest.write_text("file,circle,corner\n"
                        f"{holes / 'part1.csv'},D44@0,\n"
                        f"{corners / 'corner1.csv'},,30,20:inner;auto\n".replace(
                            "D44@0,", '"D44@0,0"').replace("30,20:inner;auto",
                                                          '"30,20:inner;auto"'),
                        encoding="utf-8")
    res = run("--manifest", manifest, "--json", "--backend", "serial")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    features = {s["feature"] for s in doc["statistics"]}
    assert features == {"circle 1", "corner 1", "corner 2"}
    assert doc["parts"][0]["corners"] == [] and len(doc["parts"][1]["corners"]) == 2
    assert doc["parts"][1]["diameter_mm"] is None
    bad = tmp_path / "bad.csv"
    bad.write_text(f"file,corner\n{corners / 'corner1.csv'},30:inner\n", encoding="utf-8")
    res = run("--manifest", bad)
    assert res.exit_code == 3
    assert res.stderr.strip() == ("metro: error: bad.csv line 2: --corner '30:inner': expected "
                                  "X,Y or X,Y:inner or X,Y:outer (mm)")
