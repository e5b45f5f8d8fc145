"""Sample nesting plans with exact geometry: the thesis-like plan and a larger one.

The geometry is given exactly -- closed contours of lines and circular arcs (vertices with
bulges, as a DXF LWPOLYLINE stores them) and ellipses -- so that the exact utilisation is a
closed form (:attr:`SamplePlan.exact_utilisation`), the DXF writer emits true arcs, and an
image renderer can rasterise the same geometry (:meth:`SamplePlan.to_plan` gives polygons
flattened to any chordal tolerance). The bundled files ``data/samples/thesis-like.dxf`` and
``data/samples/large-plan.dxf`` are written by :func:`write_dxf` from these functions.

Example
-------
>>> plan = thesis_like_plan()
>>> (plan.sheet_width_mm, plan.sheet_height_mm, len(plan.parts))
(600.0, 400.0, 7)
>>> round(plan.exact_utilisation * 100, 2)
60.24
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from nesting.plan import Part, Plan, Sheet, reading_order
from nesting.read import curves

_TAN_22_5 = math.tan(math.pi / 8)  # bulge of a quarter circle


@dataclass(frozen=True, kw_only=True)
class BulgeLoop:
    """A closed contour of lines and circular arcs: ``vertices`` = ((x, y, bulge), ...).

    The bulge of vertex k belongs to the segment from vertex k to vertex k+1 (wrapping),
    ``bulge = tan(sweep / 4)``, positive counter-clockwise.
    """

    vertices: tuple[tuple[float, float, float], ...]

    def pieces(self, tol: float) -> list[curves.Flat]:
        """Flattened pieces in order."""
        v = self.vertices
        return [curves.bulge_arc(v[k][:2], v[(k + 1) % len(v)][:2], v[k][2], tol=tol)
                for k in range(len(v))]

    def exact_area(self) -> float:
        """Area by the shoelace formula of the vertices plus the circular segments."""
        v = self.vertices
        s = 0.0
        for k in range(len(v)):
            (x0, y0, b), (x1, y1, _) = v[k], v[(k + 1) % len(v)]
            s += 0.5 * (x0 * y1 - x1 * y0)
            if b:
                c = math.hypot(x1 - x0, y1 - y0)
                theta = 4 * math.atan(abs(b))
                r = c * (1 + b * b) / (4 * abs(b))
                s += math.copysign(0.5 * r * r * (theta - math.sin(theta)), b)
        return abs(s)

    def exact_length(self) -> float:
        """Length: chords for lines, r * sweep for arcs."""
        v = self.vertices
        total = 0.0
        for k in range(len(v)):
            (x0, y0, b), (x1, y1, _) = v[k], v[(k + 1) % len(v)]
            c = math.hypot(x1 - x0, y1 - y0)
            if b:
                theta = 4 * math.atan(abs(b))
                total += theta * c * (1 + b * b) / (4 * abs(b))
            else:
                total += c
        return total

    def polygon(self, tol: float) -> Polygon:
        """The contour flattened to chordal tolerance ``tol`` (mm)."""
        pts = np.vstack([p.points[:-1] for p in self.pieces(tol)])
        return Polygon(pts)


@dataclass(frozen=True, kw_only=True)
class EllipseLoop:
    """A full ellipse: centre, semi-axes ``a`` (along ``angle_deg``) and ``b`` <= ``a``."""

    cx: float
    cy: float
    a: float
    b: float
    angle_deg: float = 0.0

    def _flat(self, tol: float) -> curves.Flat:
        ang = math.radians(self.angle_deg)
        return curves.ellipse((self.cx, self.cy), (self.a * math.cos(ang), self.a * math.sin(ang)),
                              self.b / self.a, 0.0, 2 * math.pi, tol=tol)

    def exact_area(self) -> float:
        """pi a b."""
        return math.pi * self.a * self.b

    def exact_length(self) -> float:
        """4 a E(e^2) (complete elliptic integral of the second kind)."""
        from scipy.special import ellipe

        return 4 * self.a * float(ellipe(1 - (self.b / self.a) ** 2))

    def polygon(self, tol: float) -> Polygon:
        """The ellipse flattened to chordal tolerance ``tol`` (mm)."""
        return Polygon(self._flat(tol).points[:-1])


Loop = BulgeLoop | EllipseLoop


@dataclass(frozen=True, kw_only=True)
class SamplePart:
    """A part of a sample plan: outer contour and holes; ``block`` marks DXF block output.

    ``block`` is None (write in model space) or ``(dx, dy, rotation_deg, scale, mirror)``:
    the part is written as a block whose content is the inverse image of the part, inserted
    with that transform, so that the drawing shows exactly the same geometry.
    ``loose`` writes the outer contour as separate LINE and ARC entities.
    """

    outer: Loop
    holes: tuple[Loop, ...] = ()
    block: tuple[float, float, float, float, bool] | None = None
    nested_block: bool = False
    loose: bool = False

    def exact_net_area(self) -> float:
        """Outer area minus holes' areas."""
        return self.outer.exact_area() - math.fsum(h.exact_area() for h in self.holes)


@dataclass(frozen=True, kw_only=True)
class SamplePlan:
    """A sample plan: a rectangular sheet with its lower-left corner at the origin, and parts."""

    name: str
    sheet_width_mm: float
    sheet_height_mm: float
    parts: tuple[SamplePart, ...]
    text: tuple[tuple[float, float, str], ...] = ()

    @property
    def exact_utilisation(self) -> float:
        """g = (sum of outer areas - sum of hole areas) / sheet area, from the closed forms."""
        ap = math.fsum(p.exact_net_area() for p in self.parts)
        return ap / (self.sheet_width_mm * self.sheet_height_mm)

    def to_plan(self, *, chord_tolerance_mm: float = curves.DEFAULT_CHORD_TOLERANCE_MM) -> Plan:
        """The plan as a :class:`~nesting.plan.Plan` with polygons and exact areas.

        Polygons are flattened to ``chord_tolerance_mm``; the parts carry the closed-form
        areas and lengths as ``*_measured`` values. Parts are numbered in reading order.
        """
        outers = [p.outer.polygon(chord_tolerance_mm) for p in self.parts]
        order = reading_order(outers)
        parts = []
        for new_id, k in enumerate(order, start=1):
            sp = self.parts[k]
            parts.append(Part(
                id=new_id, outer=outers[k],
                holes=tuple(h.polygon(chord_tolerance_mm) for h in sp.holes),
                depth=3 if self._inside_hole(k) else 1,
                outer_area_mm2_measured=sp.outer.exact_area(),
                hole_areas_mm2_measured=tuple(h.exact_area() for h in sp.holes),
                perimeter_mm_measured=sp.outer.exact_length()
                + math.fsum(h.exact_length() for h in sp.holes),
            ))
        return Plan(sheet=Sheet.rectangle(self.sheet_width_mm, self.sheet_height_mm,
                                          source="outline"),
                    parts=tuple(parts), source=f"<sample {self.name}>", kind="geometry",
                    chord_tolerance_mm=chord_tolerance_mm)

    def _inside_hole(self, k: int) -> bool:
        c = self.parts[k].outer.polygon(1.0).representative_point()
        return any(h.polygon(1.0).contains(c) for j, p in enumerate(self.parts) if j != k
                   for h in p.holes)


# ----------------------------------------------------------------------------- shapes

def rect(x: float, y: float, w: float, h: float) -> BulgeLoop:
    """Axis-parallel rectangle, lower-left corner (x, y)."""
    return BulgeLoop(vertices=((x, y, 0.0), (x + w, y, 0.0), (x + w, y + h, 0.0), (x, y + h, 0.0)))


def rounded_rect(x: float, y: float, w: float, h: float, r: float) -> BulgeLoop:
    """Rectangle with corner radius ``r`` (CCW)."""
    b = _TAN_22_5
    return BulgeLoop(vertices=(
        (x + r, y, 0.0), (x + w - r, y, b), (x + w, y + r, 0.0), (x + w, y + h - r, b),
        (x + w - r, y + h, 0.0), (x + r, y + h, b), (x, y + h - r, 0.0), (x, y + r, b)))


def circle(cx: float, cy: float, r: float) -> BulgeLoop:
    """Circle as two half arcs (written to DXF as a CIRCLE)."""
    return BulgeLoop(vertices=((cx + r, cy, 1.0), (cx - r, cy, 1.0)))


def slot(cx: float, cy: float, length: float, width: float) -> BulgeLoop:
    """Horizontal obround: overall ``length`` x ``width``, centred on (cx, cy)."""
    r = width / 2
    half = length / 2 - r
    return BulgeLoop(vertices=((cx - half, cy - r, 0.0), (cx + half, cy - r, 1.0),
                               (cx + half, cy + r, 0.0), (cx - half, cy + r, 1.0)))


def polygon_loop(points: Sequence[tuple[float, float]]) -> BulgeLoop:
    """Straight-edged contour."""
    return BulgeLoop(vertices=tuple((float(x), float(y), 0.0) for x, y in points))


def _is_circle(loop: Loop) -> bool:
    return (isinstance(loop, BulgeLoop) and len(loop.vertices) == 2
            and loop.vertices[0][2] == 1.0 and loop.vertices[1][2] == 1.0)


# ----------------------------------------------------------------------------- plans

def thesis_like_plan() -> SamplePlan:
    """A 600 x 400 mm sheet with 7 parts, like the carving plan of thesis figure 5.25.

    The thesis gives only the sheet size, the part count and g = 60.24 %; the shapes here are
    invented (plates, a flange, a bracket, a D-shaped cover, a gusset, a disc; arcs and holes)
    and the D-shaped cover's straight length was tuned so that the exact utilisation rounds
    to the thesis's 60.24 %.
    """
    parts = (
        SamplePart(outer=rounded_rect(10, 230, 260, 160, 20),
                   holes=(circle(35, 255, 8), circle(245, 255, 8), circle(35, 365, 8),
                          circle(245, 365, 8), slot(140, 310, 80, 30))),
        SamplePart(outer=circle(375, 305, 85),
                   holes=(circle(375, 305, 35),
                          *(circle(375 + 60 * math.cos(k * math.pi / 3),
                                   305 + 60 * math.sin(k * math.pi / 3), 7) for k in range(6)))),
        SamplePart(outer=polygon_loop([(480, 210), (590, 210), (590, 390), (540, 390),
                                       (540, 260), (480, 260)]),
                   holes=(circle(565, 365, 10), circle(505, 235, 10))),
        SamplePart(outer=rounded_rect(10, 15, 190, 200, 10),
                   holes=(rounded_rect(55, 85, 100, 60, 10),)),
        SamplePart(outer=BulgeLoop(vertices=((220, 15, 0.0), (_D_RIGHT, 15, 0.0),
                                             (_D_RIGHT, 105, 1.0), (220, 105, 0.0))),
                   holes=(circle(0.5 * (220 + _D_RIGHT), 105, 30),)),
        SamplePart(outer=polygon_loop([(420, 15), (590, 15), (420, 185)]),
                   holes=(circle(470, 60, 15),)),
        SamplePart(outer=circle(555, 170, 20)),
    )
    return SamplePlan(name="thesis-like", sheet_width_mm=600.0, sheet_height_mm=400.0,
                      parts=parts)


_D_RIGHT = 400.0  # tuned below (module import) to hit g = 60.24 %


def large_plan() -> SamplePlan:
    """A 1000 x 600 mm sheet with 16 parts: holes, arcs, an ellipse, blocks, a part in a hole.

    Part kinds: flanges inserted as rotated, scaled and mirrored blocks (one through a nested
    block); a frame whose rounded window holds a disc with a hole (a part inside a hole,
    depth 3) and an elliptic hole; brackets written as loose LINE/ARC entities; slotted
    plates; text labels (ignored by the reader).
    """
    parts: list[SamplePart] = []
    # frame with a window holding a disc (part in a hole) and an elliptic hole
    parts.append(SamplePart(outer=rounded_rect(20, 300, 380, 280, 15),
                            holes=(rounded_rect(50, 330, 220, 220, 20),
                                   EllipseLoop(cx=335, cy=440, a=40, b=20, angle_deg=90))))
    parts.append(SamplePart(outer=circle(160, 440, 90), holes=(circle(160, 440, 30),)))
    # flanges as blocks
    flange_blocks = [(490, 500, 0.0, 1.0, False), (650, 500, 30.0, 1.0, True),
                     (810, 500, 45.0, 1.25, False), (490, 340, 0.0, 0.8, True)]
    for k, (dx, dy, rot, sc, mir) in enumerate(flange_blocks):
        r = 70 * sc
        holes = (circle(dx, dy, 25 * sc),
                 *(circle(dx + 48 * sc * math.cos(math.radians(rot + 90 * j + 45)),
                          dy + 48 * sc * math.sin(math.radians(rot + 90 * j + 45)), 6 * sc)
                   for j in range(4)))
        parts.append(SamplePart(outer=circle(dx, dy, r), holes=holes,
                                block=(dx, dy, rot, sc, mir), nested_block=(k == 2)))
    # brackets as loose LINE/ARC entities (bulged corners)
    for k in range(4):
        x0 = 600 + 95 * k
        parts.append(SamplePart(outer=BulgeLoop(vertices=(
            (x0, 260, 0.0), (x0 + 80, 260, 0.0), (x0 + 80, 300, 0.0), (x0 + 40, 340, 0.0),
            (x0 + 40, 360, 1.0), (x0, 360, 0.0))), holes=(circle(x0 + 20, 290, 8),), loose=True))
    # slotted plates
    for k in range(5):
        x0 = 20 + 195 * k
        parts.append(SamplePart(outer=rounded_rect(x0, 20, 180, 110, 12),
                                holes=(slot(x0 + 90, 55, 120, 20), circle(x0 + 30, 100, 9),
                                       circle(x0 + 150, 100, 9))))
    parts.append(SamplePart(outer=polygon_loop([(20, 150), (580, 150), (580, 270), (20, 230)]),
                            holes=(rect(60, 180, 60, 30),)))
    text = ((30, 590, "PLAN 2 - 3 mm S235"), (600, 160, "part 12"))
    return SamplePlan(name="large", sheet_width_mm=1000.0, sheet_height_mm=600.0,
                      parts=tuple(parts), text=text)


def _tune_d_shape() -> float:
    """Right edge of the D-shaped cover so that the thesis-like plan gives g = 60.24 %."""
    global _D_RIGHT
    base = thesis_like_plan()
    d_area = base.parts[4].exact_net_area()
    other = base.exact_utilisation * 240000.0 - d_area
    # D area = w * 90 + pi/2 * (w/2)^2 - pi * 30^2, w = right - 220; solve for g = 0.6024
    need = 0.6024 * 240000.0 - other + math.pi * 900
    a, b, c = math.pi / 8, 90.0, -need
    w = (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)
    return round(220.0 + w, 3)


_D_RIGHT = _tune_d_shape()


# ----------------------------------------------------------------------------- DXF

def _inverse(loop: Loop, dx: float, dy: float, rot: float, sc: float, mirror: bool) -> Loop:
    """Loop mapped by the inverse of (mirror x, scale, rotate, translate)."""
    ang = math.radians(rot)
    ca, sa = math.cos(-ang), math.sin(-ang)

    def inv(x: float, y: float) -> tuple[float, float]:
        x, y = x - dx, y - dy
        x, y = ca * x - sa * y, sa * x + ca * y
        x, y = x / sc, y / sc
        return (-x, y) if mirror else (x, y)

    if isinstance(loop, EllipseLoop):
        cx, cy = inv(loop.cx, loop.cy)
        a_ang = loop.angle_deg - rot
        return EllipseLoop(cx=cx, cy=cy, a=loop.a / sc, b=loop.b / sc,
                           angle_deg=(180 - a_ang) if mirror else a_ang)
    return BulgeLoop(vertices=tuple((*inv(x, y), -b if mirror else b) for x, y, b in loop.vertices))


def _write_loop(layout: Any, loop: Loop, layer: str, *, loose: bool = False) -> None:
    attribs = {"layer": layer}
    if isinstance(loop, EllipseLoop):
        ang = math.radians(loop.angle_deg)
        layout.add_ellipse((loop.cx, loop.cy), major_axis=(loop.a * math.cos(ang),
                                                          loop.a * math.sin(ang)),
                           ratio=loop.b / loop.a, dxfattribs=attribs)
    elif _is_circle(loop):
        (x0, y0, _), (x1, y1, _) = loop.vertices
        layout.add_circle(((x0 + x1) / 2, (y0 + y1) / 2), math.hypot(x1 - x0, y1 - y0) / 2,
                          dxfattribs=attribs)
    elif loose:
        v = loop.vertices
        for k in range(len(v)):
            (x0, y0, b), (x1, y1, _) = v[k], v[(k + 1) % len(v)]
            if b == 0:
                layout.add_line((x0, y0), (x1, y1), dxfattribs=attribs)
                continue
            theta = 4 * math.atan(b)
            c = math.hypot(x1 - x0, y1 - y0)
            r = c * (1 + b * b) / (4 * abs(b))
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2
            d = r * math.cos(theta / 2) * math.copysign(1.0, b)
            cx, cy = mx - (y1 - y0) / c * d, my + (x1 - x0) / c * d
            a0 = math.degrees(math.atan2(y0 - cy, x0 - cx))
            a1 = math.degrees(math.atan2(y1 - cy, x1 - cx))
            if b < 0:
                a0, a1 = a1, a0
            layout.add_arc((cx, cy), r, a0, a1, dxfattribs=attribs)
    else:
        layout.add_lwpolyline([(x, y, 0, 0, b) for x, y, b in loop.vertices], format="xyseb",
                              close=True, dxfattribs=attribs)


def write_dxf(plan: SamplePlan, path: str | os.PathLike, *, sheet_layer: str = "SHEET") -> None:
    """Write ``plan`` as a DXF (R2010, $INSUNITS = 4 mm) with true arcs, circles and blocks.

    The sheet is a closed LWPOLYLINE on ``sheet_layer``; outer contours on layer PARTS,
    holes on HOLES, text on TEXT.
    """
    import ezdxf

    doc = ezdxf.new("R2010", setup=False)
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    for name in (sheet_layer, "PARTS", "HOLES", "TEXT"):
        doc.layers.add(name)
    _write_loop(msp, rect(0, 0, plan.sheet_width_mm, plan.sheet_height_mm), sheet_layer)
    for k, part in enumerate(plan.parts):
        if part.block is None:
            _write_loop(msp, part.outer, "PARTS", loose=part.loose)
            for h in part.holes:
                _write_loop(msp, h, "HOLES")
            continue
        dx, dy, rot, sc, mirror = part.block
        blk = doc.blocks.new(f"PART{k + 1}")
        _write_loop(blk, _inverse(part.outer, dx, dy, rot, sc, mirror), "PARTS")
        for h in part.holes:
            _write_loop(blk, _inverse(h, dx, dy, rot, sc, mirror), "HOLES")
        attribs = {"xscale": -sc if mirror else sc, "yscale": sc, "rotation": rot}
        if part.nested_block:
            # an outer block that places the inner one at (10, 5), inserted at (dx-10, dy-5)
            outer = doc.blocks.new(f"PART{k + 1}_ASSEMBLY")
            outer.add_blockref(blk.name, (10, 5), dxfattribs=attribs)
            msp.add_blockref(outer.name, (dx - 10, dy - 5))
        else:
            msp.add_blockref(blk.name, (dx, dy), dxfattribs=attribs)
    for x, y, s in plan.text:
        msp.add_text(s, dxfattribs={"layer": "TEXT", "height": 8, "insert": (x, y)})
    doc.saveas(os.fspath(path))
