"""Published sparrow record layouts (ESICUP dagli, marques, shapes1) through the DXF reader.

Reference: the density printed in each SVG's caption (sum of item areas / strip area) and the
same density recomputed exactly from the SVG's polygons (shoelace) in this test. Each layout
is scaled to a plausible sheet in mm and written as a DXF with one block per item and one
INSERT per placement (translate + rotate, as the SVG's ``<use>``), so blocks are exercised
on real geometry. Touching parts stay separate contours in a DXF (zero spacing is fine).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import ezdxf
import numpy as np
import pytest

from nesting.read.dxf import read_dxf
from nesting.utilisation import utilisation

DATA = Path(__file__).resolve().parents[1] / "data" / "sparrow"
STATED = {"dagli": 90.172, "marques": 92.015, "shapes1": 76.719}
NS = {"svg": "http://www.w3.org/2000/svg"}
XLINK = "{http://www.w3.org/1999/xlink}href"


def _path_points(d: str) -> np.ndarray:
    nums = re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", d)
    assert d.strip().startswith("M") and d.strip().endswith("z")
    return np.array(nums, dtype=float).reshape(-1, 2)


def parse_layout(path: Path) -> dict:
    root = ET.parse(path).getroot()
    bin_d = root.find("svg:g[@id='bin_0']/svg:path", NS).get("d")
    bin_pts = _path_points(bin_d)
    items = {}
    for g in root.iter("{http://www.w3.org/2000/svg}g"):
        gid = g.get("id", "")
        if gid.startswith("item_"):
            items[gid] = _path_points(g.find("svg:path", NS).get("d"))
    uses = []
    for u in root.iter("{http://www.w3.org/2000/svg}use"):
        m = re.fullmatch(r"translate\(([^ ]+) ([^)]+)\), rotate\(([^)]+)\)", u.get("transform"))
        uses.append((u.get(XLINK)[1:], float(m.group(1)), float(m.group(2)), float(m.group(3))))
    caption = "".join(root.find("svg:text", NS).itertext())
    stated = float(re.search(r"usage: ([\d.]+)%", caption).group(1))
    return {"bin": bin_pts, "items": items, "uses": uses, "stated": stated}


def shoelace(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def write_layout_dxf(layout: dict, path: Path, scale: float) -> None:
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    msp.add_lwpolyline((layout["bin"] * scale).tolist(), close=True, dxfattribs={"layer": "SHEET"})
    for name, pts in layout["items"].items():
        blk = doc.blocks.new(name.upper())
        blk.add_lwpolyline(pts.tolist(), close=True)
    for name, tx, ty, deg in layout["uses"]:
        # SVG: rotate about the item origin first, then translate; the DXF INSERT does the
        # same with the block scaled to mm
        msp.add_blockref(name.upper(), (tx * scale, ty * scale),
                         dxfattribs={"rotation": deg, "xscale": scale, "yscale": scale})
    doc.saveas(path)


@pytest.mark.parametrize("name", sorted(STATED))
def test_sparrow_density(name, tmp_path):
    svg = DATA / f"final_best_{name}.svg"
    if not svg.exists():
        pytest.skip(f"{svg} not present")
    layout = parse_layout(svg)
    assert layout["stated"] == STATED[name]
    items_area = math.fsum(shoelace(layout["items"][n]) for n, *_ in layout["uses"])
    exact = items_area / shoelace(layout["bin"])
    # the caption rounds to 3 decimals of a percent
    assert exact * 100 == pytest.approx(layout["stated"], abs=0.0005 + 1e-9)
    # scale the strip height (60 or so units) to a 1500 mm x ~1400 mm sheet
    height = float(np.ptp(layout["bin"][:, 1]))
    scale = 1500.0 / height
    path = tmp_path / f"{name}.dxf"
    write_layout_dxf(layout, path, scale)
    u = utilisation(read_dxf(path), remnant=False)
    assert u.part_count == len(layout["uses"]) and u.hole_count == 0
    assert u.sheet_area_mm2 == pytest.approx(shoelace(layout["bin"]) * scale**2, rel=1e-12)
    # straight edges only: exact up to float rounding of the rotations (1e-12 relative)
    assert u.utilisation == pytest.approx(exact, rel=1e-12)
    assert round(u.utilisation * 100, 3) == layout["stated"]
    # sparrow's strip is the sheet here: the strip denominator agrees to the last gap
    assert u.utilisation_strip >= u.utilisation
