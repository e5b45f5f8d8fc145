"""The raster reader (nesting.read.raster) against drawings rendered from exact geometry.

Reference: the exact utilisation of the polygons that were rendered (shapely areas), images
rendered with exact pixel coverage (nesting.report.render, not cv2.fillPoly). Targets from the
issue: line drawings within 0.1 percentage point at 1.5 px/mm and 0.05 pp at 5 px/mm,
filled plans within 0.01 pp at 3 px/mm.
"""

import re

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point, box

from nesting.errors import InputError
from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import plan_from_grey, read_plan_image
from nesting.read.raster_scale import parse_print_scale, parse_reference, parse_sheet
from nesting.report.render import exact_utilisation, png_bytes, random_plan, render_plan
from nesting.samples import thesis_like_plan


def g_of(plan):
    return sum(p.net_area_mm2 for p in plan.parts) / plan.sheet.area_mm2


@pytest.fixture(scope="module")
def thesis():
    return thesis_like_plan().to_plan(chord_tolerance_mm=0.01)


@pytest.mark.parametrize("style,s,w,aa,target_pp", [
    ("line", 1.5, 1.0, True, 0.1),
    ("line", 1.5, 2.0, True, 0.1),
    ("line", 1.5, 3.0, True, 0.1),
    ("line", 1.5, 2.0, False, 0.1),
    ("line", 5.0, 2.0, True, 0.05),
    ("line", 5.0, 3.0, False, 0.05),
    ("filled", 3.0, 0.0, True, 0.01),
])
def test_thesis_plan_accuracy(thesis, style, s, w, aa, target_pp):
    r = render_plan(thesis, px_per_mm=s, style=style, stroke_px=w, antialias=aa)
    got = plan_from_grey(r.image, px_per_mm=s)
    assert got.info["style"] == style  # detected automatically
    assert len(got.parts) == 7 and sum(len(p.holes) for p in got.parts) == 17
    err_pp = (g_of(got) - exact_utilisation(thesis)) * 100
    assert abs(err_pp) < target_pp
    # the sheet's area too (S = 240000 mm^2), to 0.01 %
    assert got.sheet.area_mm2 == pytest.approx(240000.0, rel=1e-4)


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 10_000), st.floats(1.0, 3.0), st.floats(3.0, 15.0))
def test_random_line_drawings_at_1_5_px_per_mm(seed, stroke, margin):
    plan = random_plan(seed)
    r = render_plan(plan, px_per_mm=1.5, style="line", stroke_px=stroke, margin_mm=margin)
    got = plan_from_grey(r.image, px_per_mm=1.5)
    assert len(got.parts) == len(plan.parts) and got.problems == ()
    assert sorted(p.depth for p in got.parts) == sorted(p.depth for p in plan.parts)
    assert sum(len(p.holes) for p in got.parts) == sum(len(p.holes) for p in plan.parts)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.1
    by_sheet = plan_from_grey(r.image, sheet_mm=(300, 200))
    assert abs(by_sheet.scale.anisotropy_percent) < 0.1
    assert by_sheet.scale.px_per_mm == pytest.approx(1.5, rel=1e-3)
    assert abs(g_of(by_sheet) - exact_utilisation(plan)) * 100 < 0.1


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 10_000), st.floats(3.0, 15.0))
def test_random_filled_plans_at_3_px_per_mm(seed, margin):
    plan = random_plan(seed)
    r = render_plan(plan, px_per_mm=3.0, style="filled", margin_mm=margin)
    got = plan_from_grey(r.image, px_per_mm=3.0)
    assert got.info["style"] == "filled" and got.info["frame"]
    assert len(got.parts) == len(plan.parts) and got.problems == ()
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.01


def test_random_line_drawing_at_5_px_per_mm():
    plan = random_plan(7)
    r = render_plan(plan, px_per_mm=5.0, style="line", stroke_px=2.5)
    got = plan_from_grey(r.image, px_per_mm=5.0)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.05


def _ring_plan():
    ring = Part(id=1, outer=box(20, 20, 120, 100), holes=(Point(70, 60).buffer(30),))
    inner = Part(id=2, outer=Point(70, 60).buffer(12), depth=3)
    other = Part(id=3, outer=box(140, 20, 180, 90))
    return Plan(sheet=Sheet.rectangle(200.0, 120.0), parts=(ring, inner, other))


def test_part_in_hole_and_coordinates():
    plan = _ring_plan()
    r = render_plan(plan, px_per_mm=2.0, style="line", stroke_px=2.0)
    got = plan_from_grey(r.image, px_per_mm=2.0)
    assert [p.depth for p in got.parts] == [1, 1, 3]  # reading order: top edge first
    by_depth = {p.depth: p for p in got.parts}
    inner = by_depth[3]
    # mm coordinates, origin at the sheet's lower-left corner, y up: within a pixel
    c = inner.outer.centroid
    assert (c.x, c.y) == pytest.approx((70.0, 60.0), abs=0.5)
    assert inner.outer_area_mm2 == pytest.approx(plan.parts[1].outer.area, rel=0.01)
    minx, miny, maxx, maxy = got.sheet.outline.bounds
    assert (minx, miny, maxx, maxy) == pytest.approx((0, 0, 200, 120), abs=0.5)
    right = got.parts[1]  # the 140..180 box: top edge y = 90 comes after y = 100
    assert right.outer.bounds == pytest.approx((140, 20, 180, 90), abs=0.5)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.1


def test_scale_from_sheet_reference_dpi(tmp_path, thesis):
    r = render_plan(thesis, px_per_mm=1.45, style="line", scale_bar_mm=40.0)
    path = tmp_path / "plan.png"
    path.write_bytes(png_bytes(r.image, px_per_mm=1.45))
    exact = exact_utilisation(thesis)
    by_sheet = read_plan_image(path, sheet_mm=(600, 400))
    assert by_sheet.scale.method == "sheet"
    # stroke centres of opposite sheet sides: px/mm per axis to 0.05 %
    assert by_sheet.scale.px_per_mm_x == pytest.approx(1.45, rel=5e-4)
    assert by_sheet.scale.px_per_mm_y == pytest.approx(1.45, rel=5e-4)
    assert abs(by_sheet.scale.anisotropy_percent) < 0.05
    assert by_sheet.sheet.area_mm2 == pytest.approx(240000.0, rel=1e-9)  # W x H by design
    by_ref = read_plan_image(path, reference=r.reference)
    assert by_ref.scale.method == "reference" and by_ref.scale.px_per_mm == pytest.approx(1.45)
    by_dpi = read_plan_image(path, dpi_scale="1:1")
    assert by_dpi.scale.method == "dpi" and by_dpi.scale.px_per_mm == pytest.approx(1.45)
    by_px = read_plan_image(path, px_per_mm=1.45)
    for got in (by_sheet, by_ref, by_dpi, by_px):
        assert abs(g_of(got) - exact) * 100 < 0.1
        assert got.kind == "image" and got.source_units == "px"
    # print scale: the same pixels read as a 1:2 drawing are twice as large
    half = read_plan_image(path, dpi_scale=2)
    assert half.sheet.area_mm2 == pytest.approx(4 * by_dpi.sheet.area_mm2, rel=1e-12)
    # the scale bar is a mark outside the sheet, not a part
    assert [i.kind for i in by_px.ignored] == ["outside_sheet"]


def test_scale_errors(tmp_path, thesis):
    r = render_plan(thesis, px_per_mm=1.5, style="line")
    path = tmp_path / "plan.png"
    cv2.imwrite(str(path), r.image)
    with pytest.raises(InputError, match=r"plan.png: no scale: give --sheet WxH"):
        read_plan_image(path)
    with pytest.raises(InputError, match="give one scale source, got px_per_mm and reference"):
        read_plan_image(path, px_per_mm=1.5, reference="0,0,10,0=5mm")
    with pytest.raises(InputError, match=r"x 1\.5, y 2 px/mm, anisotropy -28\.6 %"):
        read_plan_image(path, sheet_mm="600x300")
    with pytest.raises(InputError, match="no DPI metadata"):
        read_plan_image(path, dpi_scale="1:10")
    with pytest.raises(InputError, match="px_per_mm: expected a number from 0.001 to 10000 px/mm"):
        read_plan_image(path, px_per_mm=-1.0)
    with pytest.raises(InputError, match="style: expected one of auto, line, filled"):
        read_plan_image(path, px_per_mm=1.5, style="sketch")
    with pytest.raises(InputError, match="min_blob_mm2: expected a number >= 0"):
        read_plan_image(path, px_per_mm=1.5, min_blob_mm2=-1.0)
    with pytest.raises(InputError, match="max_pixels: expected an integer > 0"):
        read_plan_image(path, px_per_mm=1.5, max_pixels=0)
    # a wrong but plausible --sheet with another scale source: reported, not refused
    got = read_plan_image(path, px_per_mm=1.5, sheet_mm=(620, 400))  # -3.2 %
    assert [p.code for p in got.problems] == ["sheet_size_mismatch"]


def test_option_parsers():
    assert parse_sheet("600x400") == (600.0, 400.0)
    assert parse_sheet("2500 X 1250 mm") == (2500.0, 1250.0)
    ref = parse_reference("10,20,68,20=40mm")
    assert ref.px_per_mm == pytest.approx(58 / 40)
    assert parse_reference((0, 0, 3, 4, 2.5)).px_per_mm == pytest.approx(2.0)
    assert parse_print_scale("1:10") == 10.0 and parse_print_scale(5) == 5.0
    assert parse_print_scale("2:1") == 0.5
    with pytest.raises(InputError, match="sheet: expected WIDTHxHEIGHT in mm"):
        parse_sheet("600")
    with pytest.raises(InputError, match="sheet: expected width and height > 0 mm"):
        parse_sheet((0, 400))
    with pytest.raises(InputError, match="reference: expected X1,Y1,X2,Y2=LENGTHmm"):
        parse_reference("10,20=40mm")
    with pytest.raises(InputError, match="reference: the two points coincide"):
        parse_reference("5,5,5,5=40mm")
    with pytest.raises(InputError, match="reference: length must be > 0 mm"):
        parse_reference("0,0,5,5=0mm")
    with pytest.raises(InputError, match="dpi_scale: expected a print scale like 1:10"):
        parse_print_scale("ten")


def test_blobs_are_left_out_and_counted():
    plan = _ring_plan()
    specks = [Point(160, 105).buffer(0.8), Point(10, 110).buffer(0.6),  # on the sheet
              box(150, 40, 153, 41),  # a dash on the right-hand part
              Point(95, 30).buffer(0.7)]  # inside the ring part's material
    r = render_plan(plan, px_per_mm=2.0, style="line", extra_ink=specks)
    img = r.image.copy()
    x, y = r.to_px(130, 112)
    cv2.putText(img, "PLAN 7", (int(x), int(y)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, 0, 1,
                cv2.LINE_AA)
    got = plan_from_grey(img, px_per_mm=2.0)
    assert len(got.parts) == 3
    blobs = [i for i in got.ignored if i.kind == "blob"]
    where = {"sheet": [], "part": []}
    for b in blobs:
        where[b.detail.split()[-1]].append((b.x_mm, b.y_mm))
    for (x, y), place in (((160, 105), "sheet"), ((10, 110), "sheet"), ((151.5, 40.5), "part"),
                          ((95, 30), "part")):
        assert min(np.hypot(x - bx, y - by) for bx, by in where[place]) < 0.5
    text = [b for b in where["sheet"] if b[0] > 128 and b[1] > 108]
    assert len(text) >= 3  # the letters (some may touch each other)
    assert got.info["blob_count"] == len(got.ignored)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.1


def test_touching_parts_filled_merge_line_separate():
    a, b = box(20, 20, 60, 60), box(60, 20, 90, 50)  # share the edge x = 60, y 20..50
    plan = Plan(sheet=Sheet.rectangle(120.0, 80.0),
                parts=(Part(id=1, outer=a), Part(id=2, outer=b)))
    exact = exact_utilisation(plan)
    filled = plan_from_grey(render_plan(plan, px_per_mm=3.0, style="filled").image,
                            px_per_mm=3.0)
    assert len(filled.parts) == 1  # merged: one dark region
    assert abs(g_of(filled) - exact) * 100 < 0.01  # utilisation unaffected
    line = plan_from_grey(render_plan(plan, px_per_mm=3.0, style="line").image, px_per_mm=3.0)
    assert len(line.parts) == 2  # the shared stroke is split at its centre
    assert [p.code for p in line.problems] == ["touching_outlines"]
    assert abs(g_of(line) - exact) * 100 < 0.1


def test_filled_light_specks_are_not_holes_but_not_material():
    part = Part(id=1, outer=box(20, 20, 80, 60), holes=(box(30, 30, 50, 50),))
    plan = Plan(sheet=Sheet.rectangle(100.0, 80.0), parts=(part,))
    r = render_plan(plan, px_per_mm=3.0, style="filled")
    img = r.image.copy()
    x, y = (int(v) for v in r.to_px(65.0, 40.0))
    img[y:y + 3, x:x + 3] = 230  # a 1 mm^2 light speck in the part
    got = plan_from_grey(img, px_per_mm=3.0)
    assert len(got.parts[0].holes) == 1
    assert got.parts[0].net_area_mm2 == pytest.approx(part.polygon.area - 1.0, abs=0.05)
    assert any(i.detail == "light blob in the part" for i in got.ignored)


def test_filled_page_is_the_sheet_without_frame():
    plan = _ring_plan()
    r = render_plan(plan, px_per_mm=3.0, style="filled", margin_mm=0.0, frame_px=0.0)
    img = r.image
    got = plan_from_grey(img, px_per_mm=3.0)
    assert got.info["sheet_is_page"] and not got.info["frame"]
    assert got.sheet.area_mm2 == pytest.approx(img.size / 9.0)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.01
    by_sheet = plan_from_grey(img, sheet_mm=(200, 120))  # the page is 200 x 120 mm
    assert by_sheet.scale.px_per_mm == pytest.approx(3.0)


def test_line_drawing_without_sheet_outline():
    parts = (Part(id=1, outer=box(20, 20, 60, 60)),)
    r = render_plan(Plan(sheet=Sheet.rectangle(100.0, 80.0), parts=parts), px_per_mm=2.0,
                    style="line")
    img = r.image.copy()
    img[:, :] = np.where(r.image < 255, r.image, 255)
    # erase the sheet outline: keep only the part's stroke
    x0, y0 = (int(v) for v in r.to_px(15, 65))
    x1, y1 = (int(v) for v in r.to_px(65, 15))
    clean = np.full_like(img, 255)
    clean[y0:y1, x0:x1] = img[y0:y1, x0:x1]
    with pytest.raises(InputError, match="no sheet outline found in the line drawing"):
        plan_from_grey(clean, px_per_mm=2.0)
    got = plan_from_grey(clean, px_per_mm=2.0, sheet_mm=(100, 80))
    assert got.sheet.source == "option" and got.sheet.area_mm2 == 8000.0
    assert got.parts[0].net_area_mm2 == pytest.approx(1600.0, rel=0.01)


def test_no_contrast_and_bad_arrays():
    with pytest.raises(InputError, match="the image has no contrast"):
        plan_from_grey(np.full((50, 60), 200, np.uint8), px_per_mm=1.0)
    with pytest.raises(InputError, match="expected a 2-D uint8 or uint16 grey image"):
        plan_from_grey(np.zeros((5, 5, 3), np.uint8), px_per_mm=1.0)


@pytest.mark.parametrize("suffix", [".jpg", ".tif", ".bmp"])
def test_file_formats_colour_and_16_bit(tmp_path, suffix):
    plan = random_plan(11)
    r = render_plan(plan, px_per_mm=3.0, style="filled")
    img = r.image
    if suffix == ".tif":  # 16-bit grey
        data = img.astype(np.uint16) * 257
    elif suffix == ".bmp":  # colour: blue-ish parts on a light sheet
        data = np.dstack([img, img, np.clip(img.astype(int) + 20, 0, 255).astype(np.uint8)])
    else:
        data = img
    path = tmp_path / f"plan{suffix}"
    cv2.imwrite(str(path), data, [cv2.IMWRITE_JPEG_QUALITY, 90])
    got = read_plan_image(path, px_per_mm=3.0)
    assert len(got.parts) == len(plan.parts)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.01
    assert got.info["image"]["format"] == {".jpg": "jpeg", ".tif": "tiff", ".bmp": "bmp"}[suffix]


def test_pixel_limit_through_the_reader(tmp_path):
    path = tmp_path / "p.png"
    cv2.imwrite(str(path), np.full((100, 100), 255, np.uint8))
    with pytest.raises(InputError, match="more than the limit of 9999"):
        read_plan_image(path, px_per_mm=1.0, max_pixels=9999)


def test_overlay_colours_and_plot():
    from nesting.report.overlay import COLOURS, overlay_image, overlay_png, plot_overlay

    plan = _ring_plan()
    r = render_plan(plan, px_per_mm=2.0, style="line", extra_ink=[Point(160, 105).buffer(0.8)])
    got = plan_from_grey(r.image, px_per_mm=2.0)
    rgb = overlay_image(r.image, got)
    assert rgb.shape == r.image.shape + (3,) and rgb.dtype == np.uint8

    def pixel(x, y):
        c, w = (int(v) for v in r.to_px(x, y))
        return rgb[w, c].astype(int)

    part_px, hole_px = pixel(30, 30), pixel(70, 80)  # ring material; its hole
    assert part_px[1] > part_px[0] and part_px[1] > part_px[2]  # green tint
    assert hole_px[0] > hole_px[2]  # orange tint
    assert np.array_equal(pixel(190, 5), [255, 255, 255])  # free sheet untouched
    assert overlay_png(r.image, got)[:8] == b"\x89PNG\r\n\x1a\n"
    ax = plot_overlay(r.image, got)
    assert len(ax.images) == 1
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["sheet", "parts (3)", "holes (1)", "ignored (1)"]
    assert tuple(COLOURS) == ("sheet", "part", "hole", "blob")
    dxf_like = Plan(sheet=Sheet.rectangle(10.0, 10.0), parts=())
    with pytest.raises(InputError, match="overlay needs an image plan"):
        overlay_image(r.image, dxf_like)


def test_part_touching_the_sheet_outline_is_reported():
    flush = Part(id=1, outer=box(0, 10, 40, 50))  # its left edge is the sheet's edge x = 0
    inside = Part(id=2, outer=box(60, 10, 100, 50))
    plan = Plan(sheet=Sheet.rectangle(120.0, 80.0), parts=(flush, inside))
    got = plan_from_grey(render_plan(plan, px_per_mm=2.0, style="line").image, px_per_mm=2.0)
    assert len(got.parts) == 2  # a part inside the outermost closed stroke (issue 14, 7)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.1
    touch = [p for p in got.problems if p.code == "touches_sheet_outline"]
    assert len(touch) == 1
    x, y = (float(v) for v in re.findall(r"[xy]=([-\d.]+)", touch[0].where))
    assert (x, y) == pytest.approx((20.0, 30.0), abs=1.0)  # the flush part's centre


@settings(max_examples=8, deadline=None)
@given(st.integers(0, 3), st.booleans(), st.sampled_from(["line", "filled"]))
def test_utilisation_invariant_under_image_rotation_and_mirror(quarter_turns, mirror, style):
    """Turning or mirroring the image moves pixels exactly: g is unchanged to 1e-9."""
    plan = _ring_plan()
    img = render_plan(plan, px_per_mm=2.0, style=style).image
    base = g_of(plan_from_grey(img, px_per_mm=2.0))
    moved = np.rot90(img, quarter_turns)
    moved = np.ascontiguousarray(moved[:, ::-1] if mirror else moved)
    got = plan_from_grey(moved, px_per_mm=2.0)
    assert len(got.parts) == 3
    assert g_of(got) == pytest.approx(base, abs=1e-9)


def test_filled_parts_touching_the_frame_are_reported():
    flush = Part(id=1, outer=box(0, 10, 40, 50))  # touches the sheet edge, i.e. the frame
    plan = Plan(sheet=Sheet.rectangle(120.0, 80.0),
                parts=(flush, Part(id=2, outer=box(60, 10, 100, 50))))
    got = plan_from_grey(render_plan(plan, px_per_mm=2.0, style="filled").image, px_per_mm=2.0)
    assert [p.code for p in got.problems] == ["parts_touch_frame"]
    clear = Plan(sheet=plan.sheet, parts=(Part(id=1, outer=box(5, 10, 40, 50)),))
    ok = plan_from_grey(render_plan(clear, px_per_mm=2.0, style="filled").image, px_per_mm=2.0)
    assert ok.problems == ()


def test_colour_line_drawing_with_coloured_pens(tmp_path, thesis):
    """Sheet black, parts red, holes blue (CAD pens), anti-aliased: still within 0.1 pp."""
    s = 1.5
    sheet_only = Plan(sheet=thesis.sheet, parts=())
    outers = Plan(sheet=thesis.sheet, parts=tuple(Part(id=p.id, outer=p.outer) for p in
                                                   thesis.parts))
    layers = [render_plan(sheet_only, px_per_mm=s).image,
              render_plan(outers, px_per_mm=s).image,
              render_plan(thesis, px_per_mm=s).image]
    ink = [255 - layer.astype(int) for layer in layers]
    sheet_ink, part_ink, hole_ink = ink[0], np.clip(ink[1] - ink[0], 0, 255), \
        np.clip(ink[2] - ink[1], 0, 255)
    bgr = np.full(layers[0].shape + (3,), 255, int)
    for pen, layer in (((0, 0, 0), sheet_ink), ((0, 0, 255), part_ink), ((255, 0, 0), hole_ink)):
        for k in range(3):  # each pen darkens the channels it lacks
            bgr[..., k] -= (255 - pen[k]) * layer // 255
    path = tmp_path / "colour.png"
    cv2.imwrite(str(path), np.clip(bgr, 0, 255).astype(np.uint8))
    got = read_plan_image(path, px_per_mm=s)
    assert len(got.parts) == 7 and sum(len(p.holes) for p in got.parts) == 17
    assert abs(g_of(got) - exact_utilisation(thesis)) * 100 < 0.1
