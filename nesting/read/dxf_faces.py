"""Shared-edge layouts: the faces of the noded segment arrangement, classified by orientation.

CAM nesters with common-line cutting (DeepNest's merge of common lines) write every part as a
run of loose LINEs and leave out an edge the part shares with a part written before it, so
three or more pieces meet at the ends of a shared edge and no chain follows one part
(``branch_point``). Such connected groups of pieces are not chained: their segments are noded
(``shapely.node``) and the faces of the arrangement polygonized (``shapely.polygonize``).

A face is then material (a part) or not (a hole, or waste between the parts) by the side its
own edges are drawn on: these exporters keep each outline's orientation, material on the left
(outer contours counter-clockwise, holes clockwise), so a part face has edges with it on their
left, while a hole or a waste pocket is bounded only by other faces' edges, all with it on their
right. A non-material face inside a part's outline is a hole of it; any other is waste,
reported (``waste_face``) with its area. When no face is bounded by edges all drawn with it on
the same side (orientation not kept), every face is taken as a part and the plan says so
(``faces_unoriented``).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon

from nesting.loop import Loop
from nesting.plan import Problem


def split_branched(ends: list[tuple[int, int]]) -> np.ndarray:
    """For each piece (its two end nodes), whether its connected group has a branch point."""
    n_nodes = 1 + max((max(a, b) for a, b in ends), default=-1)
    parent = np.arange(n_nodes)

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    degree = np.zeros(n_nodes, dtype=int)
    for a, b in ends:
        degree[a] += 1
        degree[b] += 1
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    roots = np.array([find(i) for i in range(n_nodes)], dtype=int)
    branched_root = np.zeros(n_nodes, dtype=bool)
    branched_root[roots[degree > 2]] = True
    return np.array([branched_root[roots[a]] for a, _ in ends], dtype=bool)


def face_loops(paths: list[np.ndarray], layer: str, where: str, *, tol: float,
               problems: list[Problem]) -> list[Loop]:
    """Part and hole contours from the faces of the arrangement of ``paths`` ((N, 2) mm)."""
    lines = [shapely.linestrings(p) for p in paths if len(p) >= 2]
    grid = tol / 100.0
    net = shapely.node(shapely.union_all(np.array(lines, dtype=object), grid_size=grid))
    polys, cuts, dangles, _ = shapely.polygonize_full([net])
    loose = [g for g in (*shapely.get_parts(cuts), *shapely.get_parts(dangles)) if g.length > 0]
    if loose:
        total = sum(g.length for g in loose)
        q = loose[0].coords[0]
        problems.append(Problem(
            code="dangling_piece", where=f"x={q[0]:.4f} y={q[1]:.4f} ({where})",
            message=f"{len(loose)} piece(s) of a shared-edge group bound no face "
                    f"({total:.3f} mm in all; a spur or a gap wider than the join tolerance "
                    f"{tol:g} mm): left out"))
    faces = np.array(list(shapely.get_parts(polys)), dtype=object)
    faces = faces[shapely.area(faces) > tol * tol]
    if len(faces) == 0:
        return []
    seg_a = np.vstack([p[:-1] for p in paths])
    seg_b = np.vstack([p[1:] for p in paths])
    d = seg_b - seg_a
    length = np.hypot(d[:, 0], d[:, 1])
    ok = length > grid
    seg_a, d, length = seg_a[ok], d[ok], length[ok]
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / length[:, None]
    mid = seg_a + 0.5 * d
    eps = np.minimum(tol / 2.0, length / 4.0)[:, None]
    tree = shapely.STRtree(faces)

    def votes(pts: np.ndarray) -> np.ndarray:
        i_pt, i_face = tree.query(shapely.points(pts), predicate="within")
        return np.bincount(i_face, weights=length[i_pt], minlength=len(faces))

    left = votes(mid + eps * normal)
    right = votes(mid - eps * normal)
    total = left + right
    material = left > 0.02 * total
    oriented = bool((left <= 0.02 * total).any())
    if not oriented:
        material[:] = True
        problems.append(Problem(
            code="faces_unoriented", where=where,
            message=f"{len(faces)} faces of a shared-edge layout drawn without a kept "
                    "orientation: every face is taken as a part (waste between parts, if any, "
                    "is counted as parts)"))
    outers = shapely.polygons(shapely.get_exterior_ring(faces))
    mat_idx = np.flatnonzero(material)
    mat_tree = shapely.STRtree(outers[mat_idx])
    other = np.flatnonzero(~material)
    rep = shapely.point_on_surface(faces[other])
    i_pt, _ = mat_tree.query(rep, predicate="within")
    is_hole = np.zeros(len(other), dtype=bool)
    is_hole[i_pt] = True
    loops = [Loop(polygon=Polygon(outers[i].exterior), layer=layer, where=where)
             for i in np.concatenate([mat_idx, other[is_hole]])]
    waste = other[~is_hole]
    if len(waste):
        area = float(shapely.area(faces[waste]).sum())
        p = faces[waste[0]].representative_point()
        problems.append(Problem(
            code="waste_face", where=f"x={p.x:.3f} y={p.y:.3f} ({where})",
            message=f"{len(waste)} face(s) between parts, bounded only by the parts' edges, "
                    f"taken as waste ({area:.2f} mm²)"))
    problems.append(Problem(
        code="shared_edges", where=where,
        message=f"shared-edge layout: {len(paths)} pieces polygonized into {len(faces)} faces, "
                f"{len(mat_idx)} part(s), {int(is_hole.sum())} hole(s), {len(waste)} waste"))
    return loops
