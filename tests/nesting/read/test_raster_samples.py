"""The bundled image sample agrees with the DXF of the same geometry; sparrow layouts as images.

References: ``data/samples/thesis-like.dxf`` read by nesting.read.dxf (exact geometry, closed-form
arcs) and the published sparrow record layout ``shapes1`` (density 76.719 %, from its polygons).
"""

import re
from pathlib import Path

import pytest
from shapely import affinity
from shapely.geometry import Polygon, box

from metro.resources import data_path
from nesting.plan import Part, Plan, Sheet
from nesting.read.raster import plan_from_grey, read_plan_image
from nesting.report.render import exact_utilisation, render_plan
from nesting.samples import thesis_like_plan

SPARROW = (Path(__file__).resolve().parents[2] / "data" / "nesting" / "sparrow"
           / "final_best_shapes1.svg")


def g_of(plan):
    return sum(p.net_area_mm2 for p in plan.parts) / plan.sheet.area_mm2


@pytest.mark.parametrize("scale", [{"sheet_mm": "600x400"}, {"dpi_scale": "1:1"},
                                   {"reference": "14.5,617.7,72.5,617.7=40mm"}])
def test_thesis_image_agrees_with_dxf(scale):
    """data/samples/thesis-plan.png vs thesis-like.dxf: within 0.1 pp (target at 1.5 px/mm)."""
    from nesting.read.dxf import read_dxf
    from nesting.utilisation import utilisation

    # compared through the JSON contract keys
    dxf = utilisation(read_dxf(data_path("samples/thesis-like.dxf")), remnant=False).to_dict()
    img_plan = read_plan_image(data_path("samples/thesis-plan.png"), **scale)
    img = utilisation(img_plan, remnant=False).to_dict()
    assert dxf["part_count"] == img["part_count"] == 7
    assert dxf["hole_count"] == img["hole_count"] == 17
    assert abs(img["utilisation_percent"] - dxf["utilisation_percent"]) < 0.1
    # and the DXF against the closed form of the sample (the thesis's 60.24 %)
    assert dxf["utilisation_percent"] == pytest.approx(
        thesis_like_plan().exact_utilisation * 100, abs=1e-4)
    assert img["scale_px_per_mm"] == pytest.approx(1.45, rel=0.002)


def load_sparrow(path, unit_mm=10.0):
    """Bin and placed item polygons of a sparrow record SVG, scaled to mm (y kept as in SVG:
    a mirror image, which changes no area)."""
    txt = path.read_text()
    num = r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?"

    def poly(d):
        return Polygon([(float(a), float(b)) for a, b in re.findall(rf"({num}),({num})", d)])

    bin_poly = poly(re.search(r'<g id="bin_0">\s*<path d="([^"]+)"', txt).group(1))
    items = {m.group(1): poly(m.group(2))
             for m in re.finditer(r'<g id="item_(\d+)">\s*<path d="([^"]+)"', txt)}
    placed = []
    for m in re.finditer(rf'<use transform="translate\(({num}) ({num})\), rotate\(({num})\)" '
                         r'xlink:href="#item_(\d+)"', txt):
        tx, ty, rot = (float(m.group(k)) for k in (1, 2, 3))
        p = affinity.rotate(items[m.group(4)], rot, origin=(0, 0))
        placed.append(affinity.translate(p, tx, ty))
    scale = {"xfact": unit_mm, "yfact": unit_mm, "origin": (0, 0)}
    return affinity.scale(bin_poly, **scale), [affinity.scale(p, **scale) for p in placed]


@pytest.fixture(scope="module")
def sparrow():
    if not SPARROW.exists():
        pytest.skip(f"{SPARROW} missing")
    bin_poly, items = load_sparrow(SPARROW)
    density = sum(p.area for p in items) / bin_poly.area
    assert density == pytest.approx(0.76719, abs=5e-6)  # the published density: parsing is right
    return bin_poly, items


def _with_margin(bin_poly, items, margin_mm):
    minx, miny, maxx, maxy = bin_poly.bounds
    sheet = Sheet(outline=box(minx - margin_mm, miny - margin_mm, maxx + margin_mm,
                              maxy + margin_mm), source="outline")
    return Plan(sheet=sheet, parts=tuple(Part(id=i + 1, outer=p) for i, p in enumerate(items)))


def test_sparrow_layout_as_filled_plan(sparrow):
    """Touching parts merge into one dark region: one part, utilisation exact to 0.01 pp."""
    plan = _with_margin(*sparrow, margin_mm=10.0)
    r = render_plan(plan, px_per_mm=3.0, style="filled")
    got = plan_from_grey(r.image, px_per_mm=3.0)
    assert len(got.parts) < len(plan.parts)  # merged (all 43 items of shapes1 touch: 1 part)
    assert abs(g_of(got) - exact_utilisation(plan)) * 100 < 0.01


def test_sparrow_layout_as_line_drawing_is_flagged(sparrow):
    """In a line drawing pockets between touching parts look like parts: flagged, not silent."""
    plan = _with_margin(*sparrow, margin_mm=10.0)
    r = render_plan(plan, px_per_mm=1.5, style="line")
    got = plan_from_grey(r.image, px_per_mm=1.5)
    assert "touching_outlines" in [p.code for p in got.problems]
    assert len(got.parts) > len(plan.parts)  # pockets counted as parts
    assert got.sheet.area_mm2 == pytest.approx(plan.sheet.outline.area, rel=1e-4)
