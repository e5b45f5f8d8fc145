"""Rigid alignment of measured points to a path: point-to-curve ICP in the plane.

A measured cloud lives in the CMM's coordinates, a simulated path in the machine's. The
best-fit alignment is the rigid transform ``p' = R(theta) p + t`` that minimises the sum
of squared distances of the transformed points to the path (a polyline: the sampled
reference or simulated contour), found by iterated closest points with point-to-line
distances (the "point-to-plane" ICP of Chen & Medioni, in 2-D): each iteration finds the
nearest point ``q_i`` of the polyline and its normal ``n_i``, and solves the linearised
least-squares problem ``min sum (n_i . (p'_i + dtheta J (p'_i - c) + dt - q_i))^2`` for
the small rotation about the points' centroid ``c`` and the translation.

Degenerate geometry: points on one circle (or arc) do not fix the rotation about the
circle's centre; the rotation is then held at 0 (``rotation_determined`` is False; the
test: a turn moves the points normal to the path by less than 2 % of their lever arm,
beyond what a translation does), so a measured ellipse keeps its direction in the
CMM's frame instead of being turned to match the target. Points on one straight line
do not fix the translation along it; the least-squares step is then the minimum-norm one (no slide).

Robustness: from the third iteration on, points whose distance differs from the median
by more than ``max(5 x 1.4826 x MAD, trim_floor_mm)`` are left out of the fit (stray
points, other features of the part); ``n_used`` says how many remained.

References
----------
Y. Chen and G. Medioni, Object modelling by registration of multiple range images,
Image and Vision Computing 10(3), 1992. ISO 1101 / ISO 5459 (datum systems: a part is
evaluated in the coordinate system of its nominal features).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import ComputationError, InputError
from metro.fit.circle import as_points_2d

__all__ = ["METHODS", "Alignment", "ClosestPoints", "align_rigid", "closest_on_polyline",
           "gap_length_mm"]

METHODS = ("best-fit", "nominal")

_J = np.array([[0.0, -1.0], [1.0, 0.0]])
# the rotation counts as determined when a turn of 1 rad moves the points normal to the
# path (less what a translation does) by more than 2 % of their RMS lever arm: a sampled
# circle's facets (normals off radial by pi / M for M vertices) stay far below that
_MIN_LEVER = 0.02


@dataclass(frozen=True, kw_only=True, eq=False)
class ClosestPoints:
    """Nearest points of a polyline: ``point_mm`` (N, 2); unit ``normal`` (N, 2) there (left
    of the direction of travel, interpolated between the vertices' normals);
    ``distance_mm`` (N,): the distance to the nearest point, signed + on the normal's
    side; ``normal_offset_mm`` (N,): the component along
    the normal (the same except beyond the polyline's ends), and the index of the segment
    (``segment_index``, into the de-duplicated vertices)."""

    point_mm: NDArray[np.float64]
    normal: NDArray[np.float64]
    distance_mm: NDArray[np.float64]
    normal_offset_mm: NDArray[np.float64]
    segment_index: NDArray[np.int64]


def _dedup(vertices: NDArray) -> NDArray:
    keep = np.r_[True, np.any(np.abs(np.diff(vertices, axis=0)) > 1e-12, axis=1)]
    return vertices[keep]


def gap_length_mm(vertices: ArrayLike) -> float:
    """Steps longer than this are gaps, not path: 10 x the median step of the polyline
    (a jump between elements or a rapid move of a path sampled at the CNC period)."""
    v = _dedup(np.asarray(vertices, dtype=float))
    steps = np.linalg.norm(np.diff(v, axis=0), axis=1)
    return float(10 * np.median(steps)) if len(steps) else np.inf


def closest_on_polyline(points: ArrayLike, vertices: ArrayLike, *, k: int = 6,
                        max_segment_mm: float | None = None) -> ClosestPoints:
    """Nearest point of the polyline ``vertices`` to each of ``points``.

    Parameters
    ----------
    points : array_like, shape (N, 2), mm
    vertices : array_like, shape (M, 2), mm
        Polyline in order; repeated consecutive vertices are dropped.
    k : int
        Segments adjacent to the ``k`` nearest vertices are examined (enough for a
        polyline sampled evenly compared with its curvature).
    max_segment_mm : float, optional
        Segments longer than this are gaps (not part of the path); see
        :func:`gap_length_mm`. Default: none.

    Examples
    --------
    >>> cp = closest_on_polyline([[0.5, 0.2]], [[0, 0], [1, 0]])
    >>> cp.point_mm.tolist(), round(float(cp.distance_mm[0]), 12)
    ([[0.5, 0.0]], 0.2)
    """
    from scipy.spatial import cKDTree

    p = as_points_2d(points, min_points=1)
    v = _dedup(as_points_2d(vertices, name="path", min_points=2))
    if len(v) < 2:
        raise InputError("path: all vertices coincide; cannot align to a single point")
    a, b = v[:-1], v[1:]
    seg = b - a
    length2 = np.sum(seg * seg, axis=1)
    kk = min(k, len(v))
    _, idx = cKDTree(v).query(p, k=kk)
    idx = np.asarray(idx).reshape(len(p), kk)
    cand = np.clip(np.concatenate([idx - 1, idx], axis=1), 0, len(seg) - 1)
    ac = a[cand]                                          # (N, C, 2)
    sc = seg[cand]
    s = np.clip(np.einsum("ncd,ncd->nc", p[:, None, :] - ac, sc) / length2[cand], 0.0, 1.0)
    q = ac + s[..., None] * sc
    d2 = np.sum((p[:, None, :] - q) ** 2, axis=2)
    if max_segment_mm is not None:
        gap = length2 > max_segment_mm ** 2
        if np.all(gap):
            raise InputError("path: every step is longer than max_segment_mm")
        d2 = np.where(gap[cand], np.inf, d2)
        lost = np.all(np.isinf(d2), axis=1)
        if np.any(lost) and kk < len(v):              # only gaps nearby: look farther
            wide = closest_on_polyline(p[lost], v, k=min(len(v), 8 * kk),
                                       max_segment_mm=max_segment_mm)
            d2 = d2.copy()
            out = closest_on_polyline(p[~lost], v, k=kk, max_segment_mm=max_segment_mm) \
                if np.any(~lost) else None
            merged = {f: np.zeros((len(p),) + getattr(wide, f).shape[1:],
                                  dtype=getattr(wide, f).dtype)
                      for f in ("point_mm", "normal", "distance_mm", "normal_offset_mm",
                                "segment_index")}
            for f in merged:
                merged[f][lost] = getattr(wide, f)
                if out is not None:
                    merged[f][~lost] = getattr(out, f)
            return ClosestPoints(**merged)
        if np.any(lost):
            raise InputError("path: no point of the path near some points (only gaps)")
    best = np.argmin(d2, axis=1)
    rows = np.arange(len(p))
    j = cand[rows, best]
    qb = q[rows, best]
    # normals interpolated between vertex normals (the mean of the adjacent segments'
    # left normals), so that a sampled smooth curve has smooth normals: on a sampled
    # circle they are radial at the vertices, not tilted by half a facet
    seg_n = (seg / np.sqrt(length2)[:, None]) @ _J.T
    vn = np.vstack([seg_n[:1], seg_n[:-1] + seg_n[1:], seg_n[-1:]])
    vn_len = np.linalg.norm(vn, axis=1)
    flat = vn_len < 1e-9                                   # a reversal: use the segment's
    vn[flat] = np.vstack([seg_n[:1], seg_n])[flat]
    vn /= np.linalg.norm(vn, axis=1)[:, None]
    sb = s[rows, best][:, None]
    n = (1 - sb) * vn[j] + sb * vn[j + 1]
    n_len = np.linalg.norm(n, axis=1)
    n = np.where(n_len[:, None] > 1e-9, n / np.maximum(n_len, 1e-300)[:, None], seg_n[j])
    off = np.einsum("nd,nd->n", p - qb, n)
    dist = np.where(off < 0, -1.0, 1.0) * np.sqrt(d2[rows, best])
    return ClosestPoints(point_mm=qb, normal=n, distance_mm=dist, normal_offset_mm=off,
                         segment_index=j)


@dataclass(frozen=True, kw_only=True, eq=False)
class Alignment:
    """A rigid transform ``p' = R(rotation) p + translation`` of measured points.

    Attributes
    ----------
    method : {"best-fit", "nominal"}
    rotation_deg : float
        Counter-clockwise rotation about the origin, degrees.
    translation_mm : ndarray, shape (2,)
    rms_um : float
        RMS distance of the used, transformed points to the target path, µm.
    max_um : float
        Largest distance of a used point, µm.
    n_points, n_used : int
        Points given and points kept by the trimming.
    iterations : int
    rotation_determined : bool
        False when the geometry does not fix the rotation (points on one circle); it is
        then held at 0.
    target : str
        What the points were aligned to (e.g. ``"reference"``: the programmed path).
    """

    method: str
    rotation_deg: float
    translation_mm: NDArray[np.float64]
    rms_um: float
    max_um: float
    n_points: int
    n_used: int
    iterations: int
    rotation_determined: bool
    target: str = "reference"

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise InputError(f"align: expected one of {', '.join(METHODS)}, got {self.method!r}")
        object.__setattr__(self, "translation_mm",
                           np.asarray(self.translation_mm, dtype=float).reshape(2))

    @property
    def matrix(self) -> NDArray[np.float64]:
        """The 2 x 2 rotation matrix."""
        c, s = np.cos(np.radians(self.rotation_deg)), np.sin(np.radians(self.rotation_deg))
        return np.array([[c, -s], [s, c]])

    def apply(self, points: ArrayLike) -> NDArray[np.float64]:
        """Transform (N, 2) points (mm)."""
        p = as_points_2d(points, min_points=1)
        return p @ self.matrix.T + self.translation_mm

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict: ``method``, ``rotation_deg``, ``translation_mm``, ``rms_um``, ..."""
        return {"method": self.method, "rotation_deg": float(self.rotation_deg),
                "translation_mm": [float(v) for v in self.translation_mm],
                "rms_um": float(self.rms_um), "max_um": float(self.max_um),
                "n_points": int(self.n_points), "n_used": int(self.n_used),
                "iterations": int(self.iterations),
                "rotation_determined": bool(self.rotation_determined), "target": self.target}


def _trim(dist: NDArray, floor_mm: float) -> NDArray[np.bool_]:
    med = np.median(dist)
    mad = np.median(np.abs(dist - med))
    return np.abs(dist - med) <= max(5 * 1.4826 * mad, floor_mm)


def _icp(p: NDArray, v: NDArray, rot: float, t: NDArray, *, max_iter: int, trim_floor_mm: float,
         gap: float | None) -> tuple[float, NDArray, NDArray, int, bool]:
    determined = True
    used = np.ones(len(p), dtype=bool)
    it = 0
    for it in range(1, max_iter + 1):  # noqa: B007 - the count is reported
        c, s = np.cos(rot), np.sin(rot)
        cur = p @ np.array([[c, -s], [s, c]]).T + t
        cp = closest_on_polyline(cur, v, max_segment_mm=gap)
        if it >= 3:
            used = _trim(cp.distance_mm, trim_floor_mm)
        cu, n, r = cur[used], cp.normal[used], cp.normal_offset_mm[used]
        centre = cu.mean(axis=0)
        arm = np.einsum("nd,nd->n", (cu - centre) @ _J.T, n)
        trans = n
        # is the rotation fixed by the geometry? its column, less what translation explains
        coef = np.linalg.lstsq(trans, arm, rcond=None)[0]
        lever = np.sqrt(np.sum((cu - centre) ** 2))
        determined = bool(np.linalg.norm(arm - trans @ coef) > _MIN_LEVER * max(lever, 1e-12))
        design = np.column_stack([arm, trans]) if determined else trans
        step = np.linalg.lstsq(design, -r, rcond=None)[0]
        dth = float(step[0]) if determined else 0.0
        dt = step[1:] if determined else step
        cd, sd = np.cos(dth), np.sin(dth)
        rd = np.array([[cd, -sd], [sd, cd]])
        t = rd @ (t - centre) + centre + dt
        rot += dth
        if abs(dth) * max(lever / np.sqrt(len(cu)), 1.0) < 1e-10 and np.linalg.norm(dt) < 1e-10:
            break
    c, s = np.cos(rot), np.sin(rot)
    cur = p @ np.array([[c, -s], [s, c]]).T + t
    dist = closest_on_polyline(cur, v, max_segment_mm=gap).distance_mm
    return rot, t, dist, it, determined


def align_rigid(points: ArrayLike, path: ArrayLike, *, method: str = "best-fit",
                max_iter: int = 100, trim_floor_mm: float = 0.05,
                target: str = "reference", max_segment_mm: float | None = None) -> Alignment:
    """Align measured points to a path by a rigid transform.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Measured points, mm (N >= 3).
    path : array_like, shape (M, 2)
        Target polyline (e.g. the reference path of a ``predicted.csv``), mm.
    method : {"best-fit", "nominal"}
        ``best-fit``: point-to-curve ICP from the identity (and, when that ends more than
        0.1 mm RMS away, from the centroid shift too; the better is kept). ``nominal``:
        no transform (both in machine coordinates); only the distances are reported.
    max_iter : int
    trim_floor_mm : float
        Smallest trimming threshold (see the module docstring).
    target : str
        Label recorded on the result.
    max_segment_mm : float, optional
        Path steps longer than this are gaps (see :func:`closest_on_polyline`).

    Returns
    -------
    Alignment

    Raises
    ------
    InputError
        Unknown method, bad arrays. ComputationError when the result is not finite.

    Examples
    --------
    >>> s = np.linspace(0, 10, 101)
    >>> path = np.r_[np.c_[s, 0 * s], np.c_[10 + 0 * s, s][1:]]
    >>> a = align_rigid(path[::3] + [0.2, -0.1], path)
    >>> np.round(a.translation_mm, 9).tolist(), abs(round(a.rotation_deg, 9))
    ([-0.2, 0.1], 0.0)
    """
    if method not in METHODS:
        raise InputError(f"--align: expected one of {', '.join(METHODS)}, got {method!r}")
    p = as_points_2d(points, name="measured points")
    v = _dedup(as_points_2d(path, name="path", min_points=2))
    if method == "nominal":
        dist = closest_on_polyline(p, v, max_segment_mm=max_segment_mm).distance_mm
        return Alignment(method=method, rotation_deg=0.0, translation_mm=np.zeros(2),
                         rms_um=float(np.sqrt(np.mean(dist ** 2)) * 1e3),
                         max_um=float(np.max(np.abs(dist)) * 1e3), n_points=len(p),
                         n_used=len(p), iterations=0, rotation_determined=False, target=target)
    starts = [np.zeros(2)]
    best = None
    for k, t0 in enumerate(starts + [v.mean(axis=0) - p.mean(axis=0)]):
        rot, t, dist, it, det = _icp(p, v, 0.0, t0.copy(), max_iter=max_iter,
                                     trim_floor_mm=trim_floor_mm, gap=max_segment_mm)
        used = _trim(dist, trim_floor_mm)
        rms = float(np.sqrt(np.mean(dist[used] ** 2)))
        if best is None or rms < best[0]:
            best = (rms, rot, t, dist, used, it, det)
        if k == 0 and rms <= 0.1:
            break
    rms, rot, t, dist, used, it, det = best
    if not (np.isfinite(rot) and np.all(np.isfinite(t))):
        raise ComputationError("alignment did not converge (non-finite transform)")
    return Alignment(method=method, rotation_deg=float(np.degrees(rot)), translation_mm=t,
                     rms_um=rms * 1e3, max_um=float(np.max(np.abs(dist[used])) * 1e3),
                     n_points=len(p), n_used=int(used.sum()), iterations=it,
                     rotation_determined=det, target=target)
