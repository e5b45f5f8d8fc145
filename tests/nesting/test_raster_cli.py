"""The raster reader's messages through ``nesting analyze`` (CliRunner): exit codes, JSON."""

import json

import pytest
from click.testing import CliRunner

from metro.resources import data_path
from nesting.cli import cli

PNG = data_path("samples/thesis-plan.png")


def run(args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_reference_scale_recorded_in_json():
    res = run(["analyze", PNG, "--reference", "14.5,617.7,72.5,617.7=40mm", "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["scale"]["method"] == "reference"
    assert doc["scale_px_per_mm"] == pytest.approx(1.45, rel=1e-12)  # 58 px / 40 mm
    assert doc["part_count"] == 7 and doc["hole_count"] == 17
    assert doc["utilisation_percent"] == pytest.approx(60.24, abs=0.01)


@pytest.mark.parametrize("args,message", [
    ([], "thesis-plan.png: no scale: give --sheet WxH (the sheet outline's size in mm), "
         "--reference X1,Y1,X2,Y2=Lmm, --px-per-mm, or --dpi-scale with DPI metadata"),
    (["--sheet", "400x400"], "sheet 400x400 mm does not match the detected outline "
                             "870.0x580.0 px (x 2.175, y 1.45 px/mm, anisotropy +40.0 %)"),
    (["--px-per-mm", "1.45", "--max-pixels", "1000"],
     "image is 899x627 = 563673 pixels, more than the limit of 1000"),
    (["--px-per-mm", "1.45", "--reference", "0,0,58,0=40mm"],
     "give one scale source, got px_per_mm and reference"),
    (["--dpi-scale", "one to ten"], "dpi_scale: expected a print scale like 1:10 or 10"),
])
def test_input_errors_exit_3(args, message):
    res = run(["analyze", PNG, *args])
    assert res.exit_code == 3
    assert message in res.stderr
    assert res.stderr.count("\n") <= 2  # one line (a warning line may precede it)
