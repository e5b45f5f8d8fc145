"""Issue 14: colour screenshots of CAM nesting software (:mod:`nesting.read.raster_colour`).

The screenshots are made here as such programs draw them: the program's dark window around a
light grey sheet, parts filled in three colours with exact anti-aliased edges
(:func:`nesting.report.render.coverage`), holes showing the sheet, and on top of everything
1 px grid lines every 10 mm, the part numbers as anti-aliased white text on the parts, and a
title in the window. The exact g is that of the plan's polygons.

Tolerances, from the errors measured on these renders (seeds 0-3): at 2 px/mm <= 0.011 pp,
at 4 px/mm <= 0.002 pp; the pixels under labels and grid lines take the coverage of their
neighbours, good to a pixel's share where a grid line crosses an edge. Targets: 0.02 pp at
2 px/mm, 0.005 pp at 4 px/mm.
"""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from click.testing import CliRunner
from shapely.ops import unary_union

from nesting.cli import cli
from nesting.errors import InputError
from nesting.read.raster import read_plan_image
from nesting.read.raster_colour import parse_colour
from nesting.report.render import coverage, exact_utilisation, random_plan

WINDOW, SHEET, GRID, LABEL = (45, 45, 48), (210, 210, 205), (165, 165, 165), (255, 255, 255)
PALETTE = [(230, 120, 30), (60, 170, 75), (70, 110, 200)]
TARGET = {2.0: 0.02, 4.0: 0.005}


def screenshot(plan, px, *, grid_mm=10.0, margin_mm=15.0):
    """BGR screenshot of ``plan`` at ``px`` px/mm (see the module docstring)."""
    minx, miny, maxx, maxy = plan.sheet.outline.bounds
    x0, y1 = minx - margin_mm, maxy + margin_mm
    shape = (int(np.ceil((maxy - miny + 2 * margin_mm) * px)),
             int(np.ceil((maxx - minx + 2 * margin_mm) * px)))
    img = np.empty((*shape, 3))
    img[:] = WINDOW

    def fill(geoms, colour):
        c = coverage(geoms, shape, px_per_mm=px, x0_mm=x0, y1_mm=y1)[..., None]
        img[:] = img * (1 - c) + np.array(colour, float) * c

    fill([plan.sheet.outline], SHEET)
    for k, colour in enumerate(PALETTE):
        geoms = [p.polygon for i, p in enumerate(plan.parts) if i % len(PALETTE) == k]
        if geoms:
            fill([unary_union(geoms)], colour)
    bgr = np.ascontiguousarray(np.clip(np.round(img), 0, 255).astype(np.uint8)[:, :, ::-1])
    r0, c0 = int(round((y1 - maxy) * px)), int(round((minx - x0) * px))
    r1, c1 = int(round((y1 - miny) * px)), int(round((maxx - x0) * px))
    for x in np.arange(minx + grid_mm, maxx, grid_mm):
        c = int((x - x0) * px)
        cv2.line(bgr, (c, r0), (c, r1 - 1), GRID[::-1], 1)
    for y in np.arange(miny + grid_mm, maxy, grid_mm):
        r = int((y1 - y) * px)
        cv2.line(bgr, (c0, r), (c1 - 1, r), GRID[::-1], 1)
    for i, p in enumerate(plan.parts):
        q = p.polygon.representative_point()
        cv2.putText(bgr, str(i + 1), (int((q.x - x0) * px) - 6, int((y1 - q.y) * px) + 5),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.45, LABEL[::-1], 1, cv2.LINE_AA)
    cv2.putText(bgr, "NestPro 3.1 - sheet 1/1", (8, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5,
                (230, 230, 230), 1, cv2.LINE_AA)
    return bgr


def g_of(plan):
    return sum(p.net_area_mm2 for p in plan.parts) / plan.sheet.area_mm2


@pytest.mark.parametrize("seed", [0, 1, 3])
@pytest.mark.parametrize("px", [2.0, 4.0])
def test_screenshot_colours_found_and_areas_measured(tmp_path, seed, px):
    plan = random_plan(seed, n_parts=6)
    path = tmp_path / "shot.png"
    cv2.imwrite(str(path), screenshot(plan, px))
    got = read_plan_image(path, screenshot=True, px_per_mm=px)
    assert len(got.parts) == len(plan.parts)
    assert sum(len(p.holes) for p in got.parts) == sum(len(p.holes) for p in plan.parts)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < TARGET[px]
    colours = got.info["colours"]  # cluster means: within 2 levels of the drawn colours
    assert np.abs(np.array(colours["sheet"]) - SHEET).max() <= 2
    assert np.abs(np.array(colours["window"]) - WINDOW).max() <= 2
    assert np.abs(np.array(sorted(colours["parts"])) - sorted(PALETTE)).max() <= 2


def test_darkest_channel_reading_gets_a_screenshot_wrong(tmp_path):
    # the reading before colour screenshots: labels become holes, the grid joins regions
    plan = random_plan(1, n_parts=6)
    path = tmp_path / "shot.png"
    cv2.imwrite(str(path), screenshot(plan, 2.0))
    try:
        got = read_plan_image(path, px_per_mm=2.0)
        wrong = (len(got.parts) != len(plan.parts)
                 or abs(g_of(got) - exact_utilisation(plan)) * 100 > 1.0)
    except InputError:
        wrong = True
    assert wrong
    shot = read_plan_image(path, screenshot=True, px_per_mm=2.0)
    assert abs(g_of(shot) - exact_utilisation(plan)) * 100 < TARGET[2.0]


def test_given_colours_and_sheet_scale(tmp_path):
    plan = random_plan(0, n_parts=6)
    path = tmp_path / "shot.png"
    cv2.imwrite(str(path), screenshot(plan, 4.0))
    given = read_plan_image(path, sheet_colour="#d2d2cd",
                            part_colours=["230,120,30", "60,170,75", "#466ec8"],
                            sheet_mm=(300, 200))
    assert given.info["colours"]["sheet"] == list(SHEET)
    assert given.scale.method == "sheet"
    assert given.scale.px_per_mm == pytest.approx(4.0, rel=2e-3)
    assert abs(g_of(given) - exact_utilisation(plan)) * 100 < TARGET[4.0]
    # a part colour missing from the list: its parts are read as labels on the sheet
    fewer = read_plan_image(path, sheet_colour="210,210,205", part_colours=["230,120,30"],
                            px_per_mm=4.0)
    assert len(fewer.parts) == len([i for i in range(len(plan.parts)) if i % 3 == 0])


@pytest.mark.parametrize("text,rgb", [("#FF8000", (255, 128, 0)), ("ff8000", (255, 128, 0)),
                                      ("255, 128, 0", (255, 128, 0)), ((1, 2, 3), (1, 2, 3))])
def test_parse_colour(text, rgb):
    assert parse_colour(text) == rgb


@pytest.mark.parametrize("text", ["#ff80", "red", "256,0,0", "1,2", "-1,0,0", "a,b,c"])
def test_parse_colour_refuses(text):
    with pytest.raises(InputError, match=r"colour: expected #RRGGBB or R,G,B with values "
                                         r"0-255, got "):
        parse_colour(text)


def run(args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_cli_screenshot(tmp_path):
    plan = random_plan(3, n_parts=6)
    path = tmp_path / "shot.png"
    cv2.imwrite(str(path), screenshot(plan, 4.0))
    res = run(["analyze", path, "--screenshot", "--px-per-mm", "4", "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["part_count"] == len(plan.parts)
    assert abs(doc["utilisation_percent"] - exact_utilisation(plan) * 100) < TARGET[4.0]


def test_cli_screenshot_errors(tmp_path):
    grey = tmp_path / "grey.png"
    cv2.imwrite(str(grey), np.full((60, 80), 255, np.uint8))
    res = run(["analyze", grey, "--screenshot", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert res.stderr.strip().endswith(
        f"{grey}: a colour screenshot was asked for (--screenshot, --sheet-colour, "
        "--part-colour) but the image is grey")
    flat = tmp_path / "flat.png"
    cv2.imwrite(str(flat), np.full((60, 80, 3), 200, np.uint8))
    res = run(["analyze", flat, "--screenshot", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert res.stderr.strip().endswith(
        "no sheet colour found apart from the window colour (200, 200, 200); give "
        "--sheet-colour")
    empty = tmp_path / "empty.png"
    img = np.full((60, 80, 3), 45, np.uint8)
    img[10:50, 10:70] = 200  # a sheet in a window, no parts
    cv2.imwrite(str(empty), img)
    res = run(["analyze", empty, "--screenshot", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert res.stderr.strip().endswith(
        "no part colour found apart from the sheet colour (200, 200, 200); give --part-colour")
    res = run(["analyze", empty, "--sheet-colour", "200,200,200", "--part-colour",
               "205,200,200", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert res.stderr.strip().endswith(
        "part colour (205, 200, 200) is within 24 of the sheet colour (200, 200, 200); they "
        "cannot be told apart")
    res = run(["analyze", flat, "--sheet-colour", "nope", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert "colour: expected #RRGGBB or R,G,B with values 0-255, got 'nope'" in res.stderr
    res = run(["analyze", empty, "--screenshot", "--style", "line", "--px-per-mm", "2"])
    assert res.exit_code == 3
    assert res.stderr.strip().endswith(
        "a colour screenshot is read as a filled plan; --style line does not apply")
    from metro.resources import data_path

    res = run(["analyze", data_path("samples/thesis-like.dxf"), "--part-colour", "#ff0000"])
    assert res.exit_code == 2
    assert "--part-colour: for image input only" in res.stderr


def test_screenshot_pixel_limit(monkeypatch):
    from nesting.read import raster_colour

    monkeypatch.setattr(raster_colour, "MAX_SCREENSHOT_PIXELS", 100)
    with pytest.raises(InputError) as info:
        raster_colour.screenshot_grey(np.zeros((10, 11, 3), np.uint8), name="big.png")
    assert str(info.value) == (
        "big.png: a colour screenshot of 11x10 = 110 pixels, more than the limit of 100 "
        "(nesting.read.raster_colour.MAX_SCREENSHOT_PIXELS, about 50 bytes of working memory "
        "each); downscale it")
