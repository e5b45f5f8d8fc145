"""Parts that overlap: the material they share, so that it is counted once (union).

Two parts overlap when their material (outer outline minus holes) shares area -- CAM nesters
place parts against each other with round-off of a few hundredths of a millimetre, and a
drawing may hold a real collision. The utilisation counts the union of the parts' material:
``AP = P - G - overlap``, with ``overlap = sum(net areas) - area(union)`` over each group of
mutually overlapping parts (exact for any number of parts covering one spot). Candidate pairs
come from a shapely STRtree; only the groups that overlap are unioned.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

#: shared area (mm²) below which two parts only touch (float round-off of a common edge)
TOUCH_AREA_MM2 = 1e-9


@dataclass(frozen=True, kw_only=True)
class OverlapGroup:
    """Parts (indices into the sequence given) whose material overlaps, and the area shared."""

    members: tuple[int, ...]
    area_mm2: float
    x_mm: float
    y_mm: float


def overlap_groups(polygons: Sequence[Polygon]) -> list[OverlapGroup]:
    """Groups of overlapping polygons and, per group, ``sum(areas) - area(union)``."""
    n = len(polygons)
    if n < 2:
        return []
    arr = np.empty(n, dtype=object)
    arr[:] = list(polygons)
    bad = ~shapely.is_valid(arr)  # a hole crossing its outline (itself an overlap problem)
    if bad.any():
        arr[bad] = shapely.make_valid(arr[bad])
    tree = shapely.STRtree(arr)
    a, b = tree.query(arr, predicate="intersects")
    keep = a < b
    a, b = a[keep], b[keep]
    if len(a) == 0:
        return []
    shared = shapely.area(shapely.intersection(arr[a], arr[b]))
    hit = shared > TOUCH_AREA_MM2
    a, b = a[hit], b[hit]
    if len(a) == 0:
        return []
    root = np.arange(n)

    def find(i: int) -> int:
        while root[i] != i:
            root[i] = root[root[i]]
            i = int(root[i])
        return i

    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        ri, rj = find(i), find(j)
        if ri != rj:
            root[max(ri, rj)] = min(ri, rj)
    members: dict[int, list[int]] = {}
    for i in sorted(set(a.tolist()) | set(b.tolist())):
        members.setdefault(find(i), []).append(i)
    groups = []
    for idx in members.values():
        geoms = arr[idx]
        union = shapely.union_all(geoms)
        area = float(shapely.area(geoms).sum() - union.area)
        # a point in the shared material, for the message
        pairs = [(i, j) for i, j in zip(a.tolist(), b.tolist(), strict=True) if i in idx]
        p = arr[pairs[0][0]].intersection(arr[pairs[0][1]]).representative_point()
        groups.append(OverlapGroup(members=tuple(idx), area_mm2=max(area, 0.0),
                                   x_mm=float(p.x), y_mm=float(p.y)))
    return groups
