"""The global maximum inscribed circle: the largest empty circle centred among the points.

The MICI of ISO 12181-2 is the largest circle with no point inside it whose centre the
points enclose, i.e. whose centre lies inside their convex hull (a centre is enclosed —
every angular gap around it is under 180 degrees — exactly when it is inside the hull).
The distance to the nearest point, ``f(c) = min_i |p_i - c|``, is maximised over the hull:

* inside the hull a local maximum of ``f`` is a Voronoi vertex (the circumcentre of a
  Delaunay triangle, whose circumcircle is empty) that lies in the convex hull of its
  nearest points, i.e. inside its own triangle (an acute triangle);
* on the hull boundary the maximum of ``f`` along an edge is where a Voronoi ridge
  crosses it, and ``f`` on an edge of length ``L`` is at most ``L / 2``, so only the
  edges longer than twice the best interior radius need looking at.

If the maximum is on the boundary (or there is no interior maximum) the points do not
enclose the largest empty circle: they form an open arc, and the MICI is undefined. The
search is global and exact up to rounding; :func:`metro.fit.chebyshev.fit_chebyshev`
polishes the winning centre with its local linear programme and certificate.

References
----------
ISO 12181-2:2011, 3.3.3 (maximum inscribed reference circle). G. T. Toussaint, Computing
largest empty circles with location constraints, Int. J. Comput. Inf. Sci. 12 (1983) 347.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError
from metro.fit.circle import as_points_2d

__all__ = ["LargestEmptyCircle", "largest_empty_circle"]

#: Barycentric tolerance for "the circumcentre lies in its triangle" (right triangles of
#: cocircular points count as enclosing).
_IN_TRIANGLE_TOL = 1e-9


@dataclass(frozen=True, kw_only=True, eq=False)
class LargestEmptyCircle:
    """Result of :func:`largest_empty_circle`.

    Attributes
    ----------
    center_mm : ndarray, shape (2,) or None
        Centre of the largest enclosed empty circle (a Voronoi vertex), None if undefined.
    radius_mm : float
        Its radius (NaN if undefined).
    support : ndarray of int
        The three points on it (the Delaunay triangle).
    boundary_radius_mm : float
        Largest empty circle centred on the hull boundary (0 when no hull edge can hold
        one as large as the interior one).
    reason : str or None
        Why the maximum inscribed circle is undefined, None if it is defined.
    """

    center_mm: NDArray[np.float64] | None
    radius_mm: float
    support: NDArray[np.int64]
    boundary_radius_mm: float
    reason: str | None


def _circumcentres(p: np.ndarray, simplices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a, b, c = (p[simplices[:, k]] for k in range(3))
    ab, ac = b - a, c - a
    den = 2.0 * (ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0])
    ab2, ac2 = np.sum(ab * ab, axis=1), np.sum(ac * ac, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ux = (ac[:, 1] * ab2 - ab[:, 1] * ac2) / den
        uy = (ab[:, 0] * ac2 - ac[:, 0] * ab2) / den
    cc = a + np.c_[ux, uy]
    # barycentric coordinates of the circumcentre in its triangle
    with np.errstate(divide="ignore", invalid="ignore"):
        w1 = ((cc - a)[:, 0] * ac[:, 1] - (cc - a)[:, 1] * ac[:, 0]) / (0.5 * den)
        w2 = (ab[:, 0] * (cc - a)[:, 1] - ab[:, 1] * (cc - a)[:, 0]) / (0.5 * den)
    inside = (w1 >= -_IN_TRIANGLE_TOL) & (w2 >= -_IN_TRIANGLE_TOL) \
        & (1 - w1 - w2 >= -_IN_TRIANGLE_TOL) & np.isfinite(den) & (den != 0)
    return cc, inside


def _ridges(p: np.ndarray, tri, cc: np.ndarray) -> tuple[np.ndarray, ...]:
    """Voronoi ridges from the Delaunay triangulation: start, direction, is_ray, a point."""
    s = np.repeat(np.arange(len(tri.simplices)), 3)
    k = np.tile(np.arange(3), len(tri.simplices))
    nb = tri.neighbors[s, k]
    i = tri.simplices[s, (k + 1) % 3]
    j = tri.simplices[s, (k + 2) % 3]
    start = cc[s]
    ray = nb < 0
    end = np.where(ray[:, None], 0.0, cc[np.maximum(nb, 0)])
    e = p[j] - p[i]
    normal = np.c_[e[:, 1], -e[:, 0]]
    away = np.sum(normal * (p[i] - p[tri.simplices[s, k]]), axis=1) < 0
    normal[away] *= -1          # outward: away from the triangle's third point
    direction = np.where(ray[:, None], normal, end - start)
    return start, direction, ray, i


def _boundary_max(p: np.ndarray, a: np.ndarray, b: np.ndarray, ridges) -> float:
    """Largest distance to the nearest point along the segment a-b (at a ridge crossing)."""
    start, direction, ray, owner = ridges
    e = b - a
    den = direction[:, 0] * e[1] - direction[:, 1] * e[0]
    r = a - start
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (r[:, 0] * e[1] - r[:, 1] * e[0]) / den           # along the ridge
        s = (r[:, 0] * direction[:, 1] - r[:, 1] * direction[:, 0]) / den   # along a-b
    ok = np.isfinite(t) & np.isfinite(s) & (s >= 0) & (s <= 1) & (t >= 0) & (ray | (t <= 1))
    if not np.any(ok):
        return 0.0
    x = a + s[ok, None] * e
    return float(np.max(np.hypot(*(p[owner[ok]] - x).T)))


def _gap_deg(p: np.ndarray, c: np.ndarray) -> float:
    ang = np.sort(np.arctan2(p[:, 1] - c[1], p[:, 0] - c[0]))
    return float(np.degrees(np.max(np.diff(np.r_[ang, ang[0] + 2 * np.pi]))))


def largest_empty_circle(points: ArrayLike) -> LargestEmptyCircle:
    """The largest empty circle whose centre the points enclose (global MICI candidate).

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm, N >= 3, not all collinear.

    Returns
    -------
    LargestEmptyCircle
        With ``reason`` set (and no centre) when the points form an open arc.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    >>> lec = largest_empty_circle(np.c_[np.cos(t), np.sin(t)])
    >>> round(lec.radius_mm, 12), lec.reason
    (1.0, None)
    """
    from scipy.spatial import Delaunay, QhullError

    pts = as_points_2d(points)
    shift = pts.mean(axis=0)
    p = np.unique(pts - shift, axis=0)
    index = {tuple(row): i for i, row in enumerate(pts - shift)}
    try:
        tri = Delaunay(p)
    except QhullError as exc:
        raise InputError("points are collinear: no circle fits them") from exc
    cc, inside = _circumcentres(p, tri.simplices)
    radius = np.hypot(*(p[tri.simplices[:, 0]] - cc).T)
    best_r, best = -1.0, -1
    if np.any(inside):
        best = int(np.flatnonzero(inside)[np.argmax(radius[inside])])
        best_r = float(radius[best])
    hull = tri.convex_hull
    length = np.hypot(*(p[hull[:, 1]] - p[hull[:, 0]]).T)
    long_edges = hull[length > 2 * max(best_r, 0.0)]
    boundary = 0.0
    if len(long_edges):
        ridges = _ridges(p, tri, cc)
        boundary = max(_boundary_max(p, p[e0], p[e1], ridges) for e0, e1 in long_edges)
    support = np.zeros(0, dtype=np.int64)
    if best >= 0:
        support = np.array(sorted(index[tuple(p[v])] for v in tri.simplices[best]))
    if best < 0 or boundary >= best_r * (1 - 1e-9):
        from metro.fit.lsq import fit_lsci

        gap = _gap_deg(p, fit_lsci(p).center_mm)
        detail = (f"the points cover less than 180 degrees around the centre (largest gap "
                  f"{gap:.1f} degrees)" if gap >= 180.0 else
                  f"the largest empty circle centred inside the points' convex hull has its "
                  f"centre on the hull's boundary (radius {boundary:.6f} mm, largest gap "
                  f"{gap:.1f} degrees around the least-squares centre), so the points do not "
                  f"enclose it")
        return LargestEmptyCircle(
            center_mm=None, radius_mm=float("nan"), support=support,
            boundary_radius_mm=boundary,
            reason=f"the maximum inscribed circle is undefined on an open arc: {detail}")
    return LargestEmptyCircle(center_mm=cc[best] + shift, radius_mm=best_r, support=support,
                              boundary_radius_mm=boundary, reason=None)
