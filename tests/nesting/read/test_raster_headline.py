"""Issue 14: the headline g of an image plan -- the scaled one, or the pixel ratio when the two
disagree beyond the scale's own uncertainty (:mod:`nesting.headline`).

A remnant sheet (a rectangle with a 25 x 18 mm corner cut off, 0.75 % of its area) drawn as a
line drawing: with ``--sheet 300x200`` the scale is measured between the stroke centres of the
sides and S is 300 x 200 mm, so the scaled g counts the missing corner as sheet and is low by
0.75 % of g; the pixel ratio measures the sheet region itself. The renders have exact pixel
coverage; the target is the line-drawing accuracy of test_raster (0.1 pp, 0.05 pp at 5 px/mm).
"""

from __future__ import annotations

import json

import cv2
import pytest
from click.testing import CliRunner
from shapely.geometry import Point, Polygon, box

from nesting.cli import cli
from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import plan_from_grey
from nesting.report.render import exact_utilisation, render_plan
from nesting.utilisation import utilisation

W, H = 300.0, 200.0
NOTCHED = Polygon([(0, 0), (W, 0), (W, H - 18), (W - 25, H - 18), (W - 25, H), (0, H)])


def notched_plan() -> Plan:
    parts = [Part(id=1, outer=box(20, 20, 120, 90), holes=(Point(70, 55).buffer(15, 64),)),
             Part(id=2, outer=box(140, 20, 260, 100)),
             Part(id=3, outer=Point(80, 145).buffer(35, 64))]
    return Plan(sheet=Sheet(outline=NOTCHED, source="outline"), parts=tuple(parts))


@pytest.mark.parametrize("px", [3.0, 5.0])
def test_notched_sheet_headline_is_the_pixel_ratio(px):
    plan = notched_plan()
    exact = exact_utilisation(plan)  # over the notched sheet's area
    img = render_plan(plan, px_per_mm=px, style="line").image
    got = plan_from_grey(img, sheet_mm=(W, H))
    d = utilisation(got, remnant=False).to_dict()
    target = 0.05 if px >= 5 else 0.1
    # the scaled g takes the 300 x 200 rectangle as the sheet: low by 0.75 % of g, beyond target
    assert abs(d["utilisation_scaled_percent"] - exact * 100) > 2 * target
    assert d["headline"] == "pixel_ratio"
    assert d["utilisation_percent"] == d["utilisation_pixel_ratio_percent"]
    assert abs(d["utilisation_percent"] - exact * 100) < target
    assert "more than the scale's uncertainty" in d["headline_reason"]


@pytest.mark.parametrize("style,px", [("line", 1.5), ("line", 5.0), ("filled", 3.0)])
def test_rectangular_sheet_headline_stays_scaled(style, px):
    plan = Plan(sheet=Sheet.rectangle(W, H), parts=notched_plan().parts)
    img = render_plan(plan, px_per_mm=px, style=style).image
    d = utilisation(plan_from_grey(img, sheet_mm=(W, H)), remnant=False).to_dict()
    assert d["headline"] == "scaled"
    assert d["utilisation_percent"] == d["utilisation_scaled_percent"]
    # the scale's uncertainty: half a pixel at each stroke centre, 1/w_px + 1/h_px
    u = 1 / (W * px) + 1 / (H * px)
    assert f"({u * 100:.2f} %" in d["headline_reason"]
    assert abs(d["utilisation_percent"] / d["utilisation_pixel_ratio_percent"] - 1) <= u


def test_other_scale_sources_and_dxf_keep_the_scaled_headline():
    plan = notched_plan()
    img = render_plan(plan, px_per_mm=3.0, style="line").image
    d = utilisation(plan_from_grey(img, px_per_mm=3.0), remnant=False).to_dict()
    assert d["headline"] == "scaled" and "divides both areas" in d["headline_reason"]
    assert d["utilisation_percent"] == pytest.approx(d["utilisation_pixel_ratio_percent"],
                                                     rel=1e-12)  # the same number
    from metro.resources import data_path
    from nesting.read.dxf import read_dxf

    dxf = utilisation(read_dxf(data_path("samples/thesis-like.dxf")), remnant=False).to_dict()
    assert dxf["headline"] == "scaled" and dxf["utilisation_pixel_ratio_percent"] is None
    assert dxf["utilisation_percent"] == dxf["utilisation_scaled_percent"]


def test_cli_text_and_json_name_the_headline(tmp_path):
    img = render_plan(notched_plan(), px_per_mm=3.0, style="line").image
    path = tmp_path / "remnant.png"
    cv2.imwrite(str(path), img)
    res = CliRunner().invoke(cli, ["analyze", str(path), "--sheet", "300x200", "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["headline"] == "pixel_ratio"
    res = CliRunner().invoke(cli, ["analyze", str(path), "--sheet", "300x200"])
    assert res.exit_code == 0, res.stderr
    first = res.stdout.splitlines()[0]
    assert first == f"{path}: g = {doc['utilisation_pixel_ratio_percent']:.3f} %"
    assert "(headline: pixel ratio: the scaled g (" in res.stdout
