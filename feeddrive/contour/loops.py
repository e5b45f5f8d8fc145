"""Closed cut contours of a program: which side of the tool path the part's material is on.

A laser cuts a part as closed contours (its outline and its holes), each entered by a
lead-in from a pierce point and often left by a lead-out. Which side of the tool path
the material lies on decides what a corner and a deviation mean for the part:

- an **outer** corner is a convex corner of the part (the path turns towards the
  material: the material lies inside the turn), an **inner** corner a concave one (the
  path turns away from it) — the thesis's ``--outer`` / ``--inner`` corners (sec. 4.7);
- a deviation towards the material cuts into the part (**overcut**), away from it leaves
  material (**undercut**).

Topology (:func:`cut_contours`). A *chain* is a run of consecutive cutting moves, each
starting where the previous one ends. Its *loop* is the part of it that closes: the
first move whose end point meets the start point of an earlier move of the chain (or its
own, for a full circle), back to the earliest such move (within ``tol_mm``; a grid of
start points keeps this linear in the chain's length); what comes before is the
lead-in, what comes after the lead-out. A
loop's orientation is the sign of its enclosed area (shoelace formula over the path,
arcs densified); it is a **hole** when it lies inside an odd number of the other loops
(even-odd nesting: an island inside a hole is material again). The material is inside an
outline and outside a hole, so it is on the left of travel for a counter-clockwise
outline or a clockwise hole, on the right otherwise. A chain that does not close has no
material side (``None``).

This assumes, as the programs of a laser do, that the path is the tool-centre path after
kerf compensation (G40) and that contours do not cross each other.

Examples
--------
>>> from feeddrive.cnc.path import Line
>>> sq = [Line((0, 0), (10, 0)), Line((10, 0), (10, 10)), Line((10, 10), (0, 10)),
...       Line((0, 10), (0, 0))]
>>> [c.material_side for c in cut_contours(sq, [True] * 4)]
['left']
>>> corner_kind(+1.0, "left"), corner_kind(-1.0, "left")
('outer', 'inner')
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["CutContour", "corner_kind", "cut_contours", "material_sign"]


@dataclass(frozen=True)
class CutContour:
    """One chain of consecutive cutting moves (indices into the move list).

    Attributes
    ----------
    moves : tuple of int
        Every move of the chain, in order.
    loop : tuple of int
        The moves that close (empty for an open chain).
    area_mm2 : float
        Signed area of the loop (+ counter-clockwise); 0 for an open chain.
    hole : bool or None
        Inside an odd number of the other loops; None for an open chain.
    material_side : {"left", "right"} or None
        Side of the direction of travel on which the material lies, along the loop.
    """

    moves: tuple[int, ...]
    loop: tuple[int, ...]
    area_mm2: float
    hole: bool | None
    material_side: str | None

    @property
    def closed(self) -> bool:
        """Whether the chain has a loop."""
        return bool(self.loop)

    @property
    def lead_in(self) -> tuple[int, ...]:
        """Moves before the loop."""
        return self.moves[:self.moves.index(self.loop[0])] if self.loop else ()

    @property
    def lead_out(self) -> tuple[int, ...]:
        """Moves after the loop."""
        return self.moves[self.moves.index(self.loop[-1]) + 1:] if self.loop else ()

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe form."""
        return {"moves": list(self.moves), "loop": list(self.loop), "area_mm2": self.area_mm2,
                "hole": self.hole, "material_side": self.material_side}


def _polyline(segments: Sequence[Any], idx: Sequence[int]) -> NDArray[np.float64]:
    """Points along the moves ``idx`` (arcs densified to at most 2 degrees a chord)."""
    pts = []
    for i in idx:
        seg = segments[i]
        if getattr(seg, "kind", "") == "arc":
            n = max(2, int(math.ceil(abs(seg.sweep_rad) / math.radians(2.0))) + 1)
        else:
            n = 2
        s = np.linspace(0.0, seg.length_mm, n)
        pts.append(np.asarray(seg.point_at(s), dtype=float).reshape(-1, 2)[:-1])
    return np.concatenate(pts)


def _area(poly: NDArray[np.float64]) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _inside(pt: NDArray[np.float64], poly: NDArray[np.float64]) -> bool:
    """Even-odd ray casting: is ``pt`` inside the closed polygon ``poly``?"""
    x, y = poly[:, 0], poly[:, 1]
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    crosses = (y > pt[1]) != (y2 > pt[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = x + (pt[1] - y) * (x2 - x) / (y2 - y)
    return bool(np.count_nonzero(crosses & (pt[0] < xc)) % 2)


def _close(a: tuple[float, float], b: tuple[float, float], tol_mm: float) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tol_mm


def _loop(segments: Sequence[Any], chain: list[int], tol_mm: float) -> tuple[int, ...]:
    """The loop of a chain (module docstring), found with a grid of start points."""
    cell = max(tol_mm, 1e-9)
    starts: dict[tuple[int, int], list[int]] = {}

    def key(p: tuple[float, float]) -> tuple[int, int]:
        return int(math.floor(p[0] / cell)), int(math.floor(p[1] / cell))

    for m, i in enumerate(chain):
        seg = segments[i]
        kx, ky = key(seg.start_mm)
        starts.setdefault((kx, ky), []).append(m)
        end = seg.end_mm
        ex, ey = key(end)
        found = [k for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                 for k in starts.get((ex + dx, ey + dy), ())
                 if (k < m or getattr(seg, "is_full_circle", False))
                 and _close(segments[chain[k]].start_mm, end, tol_mm)]
        if found:
            return tuple(chain[min(found):m + 1])
    return ()


def cut_contours(segments: Sequence[Any], cutting: Sequence[bool], *,
                 tol_mm: float = 1e-3) -> list[CutContour]:
    """The chains of consecutive cutting moves, their loops, holes and material sides.

    Parameters
    ----------
    segments : sequence of feeddrive.cnc.path.Line or Arc
        The XY element of every move, in program order.
    cutting : sequence of bool
        Whether each move cuts (a feed move with the beam on).
    tol_mm : float
        Distance within which two points are the same.

    Returns
    -------
    list of CutContour
        In program order.
    """
    chains: list[list[int]] = []
    for i, (seg, cut) in enumerate(zip(segments, cutting, strict=True)):
        if not cut:
            continue
        if chains and chains[-1][-1] == i - 1 and _close(segments[i - 1].end_mm, seg.start_mm,
                                                          tol_mm):
            chains[-1].append(i)
        else:
            chains.append([i])
    loops = [_loop(segments, ch, tol_mm) for ch in chains]
    polys = [_polyline(segments, lp) if lp else None for lp in loops]
    ok = [p is not None and len(p) >= 3 for p in polys]
    # a loop can only be inside another whose bounding box holds its own
    box = np.array([[*p.min(axis=0), *p.max(axis=0)] if good else [np.nan] * 4
                    for p, good in zip(polys, ok, strict=True)]).reshape(-1, 4)
    out = []
    for j, (ch, lp, poly) in enumerate(zip(chains, loops, polys, strict=True)):
        if not ok[j]:
            out.append(CutContour(moves=tuple(ch), loop=(), area_mm2=0.0, hole=None,
                                  material_side=None))
            continue
        area = _area(poly)
        holds = ((box[:, 0] <= box[j, 0]) & (box[:, 1] <= box[j, 1])
                 & (box[:, 2] >= box[j, 2]) & (box[:, 3] >= box[j, 3]))
        holds[j] = False
        depth = sum(_inside(poly[0], polys[o]) for o in np.flatnonzero(holds))
        hole = depth % 2 == 1
        ccw = area > 0
        side = "left" if ccw != hole else "right"
        out.append(CutContour(moves=tuple(ch), loop=lp, area_mm2=area, hole=hole,
                              material_side=side))
    return out


def corner_kind(turn_rad: float, material_side: str | None) -> str | None:
    """``"outer"`` (convex corner of the part) when the path turns towards the material,
    ``"inner"`` (concave) when it turns away; None when the side is not known."""
    if material_side is None or turn_rad == 0:
        return None
    towards_left = turn_rad > 0
    return "outer" if towards_left == (material_side == "left") else "inner"


def material_sign(material_side: str | None) -> float | None:
    """Factor from a ``left``-convention deviation (+ left of travel) to the material
    convention (+ away from the material: undercut, the part keeps material; - into it:
    overcut); None when the side is not known. The one place of this rule
    (:func:`feeddrive.contour.error.contour_error` uses it too)."""
    if material_side is None:
        return None
    return -1.0 if material_side == "left" else 1.0
