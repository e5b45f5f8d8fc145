"""Ordering scattered contour points along the contour.

Closed contours (a hole, an outline) are ordered by their angle about the centroid,
counter-clockwise — unless the contour is not star-shaped about its centroid (an L-shaped
outline, a slot), which the angle order betrays by zigzagging: when the nearest-neighbour
loop is more than 1.2 times shorter, it is used instead. Open contours (an arc, a corner)
are ordered by a nearest-neighbour chain that starts at one end.

``closed=None`` decides: a contour is closed when its points leave no angular gap wider
than ``max_gap_deg`` about their centroid and, ordered by angle, its longest step (the
closing one included) is at most 5 times the median step or 2.5 times the second longest
(an open arc has one long closing chord).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

METHODS = ("auto", "angle", "chain")


@dataclass(frozen=True, kw_only=True, eq=False)
class Ordering:
    """Order of points along a contour.

    Attributes
    ----------
    index : ndarray of int, shape (N,)
        ``points[index]`` runs along the contour.
    closed : bool
    method : {"angle", "chain"}
    max_gap_deg : float
        Largest angular gap between consecutive points about the centroid, degrees.
    """

    index: NDArray[np.int64]
    closed: bool
    method: str
    max_gap_deg: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (without the index array)."""
        return {"closed": self.closed, "method": self.method, "max_gap_deg": self.max_gap_deg,
                "n_points": int(len(self.index))}


def _as_points(points: ArrayLike, minimum: int = 3) -> NDArray[np.float64]:
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2:
        raise InputError(f"expected points of shape (N, 2), got {p.shape}")
    if len(p) < minimum:
        raise InputError(f"fewer than {minimum} points ({len(p)})")
    if not np.all(np.isfinite(p)):
        raise InputError("points contain NaN or infinite coordinates")
    return p


def angular_gap_deg(points: ArrayLike) -> float:
    """Largest gap (degrees) between the points' angles about their centroid."""
    p = _as_points(points)
    d = p - p.mean(axis=0)
    a = np.sort(np.mod(np.arctan2(d[:, 1], d[:, 0]), 2 * np.pi))
    gaps = np.diff(np.r_[a, a[0] + 2 * np.pi])
    return float(np.degrees(gaps.max()))


def _loop_length(q: NDArray[np.float64]) -> float:
    return float(np.sum(np.linalg.norm(q - np.roll(q, 1, axis=0), axis=1)))


def _chain(p: NDArray[np.float64], start: int) -> NDArray[np.int64]:
    """Greedy nearest-neighbour walk from ``start`` over all points."""
    from scipy.spatial import cKDTree

    n = len(p)
    tree = cKDTree(p)
    k0 = min(16, n)
    _, near = tree.query(p, k=k0)
    near = np.asarray(near).reshape(n, k0).tolist()
    visited = [False] * n
    order = np.empty(n, dtype=np.int64)
    cur = start
    for i in range(n):
        order[i] = cur
        visited[cur] = True
        if i == n - 1:
            break
        nxt = next((j for j in near[cur] if not visited[j]), None)
        k = 4 * k0
        while nxt is None:
            _, idx = tree.query(p[cur], k=min(k, n))
            nxt = next((int(j) for j in np.atleast_1d(idx) if not visited[j]), None)
            k *= 4
        cur = nxt
    return order


def order_points(points: ArrayLike, *, closed: bool | None = None, method: str = "auto",
                 max_gap_deg: float = 60.0) -> Ordering:
    """Order contour points (angle about the centroid if closed, else a nearest-neighbour chain).

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm, any order, N >= 3.
    closed : bool, optional
        Whether the contour is closed; default: decided from the angular gap.
    method : {"auto", "angle", "chain"}
        ``auto``: angle for closed contours, chain for open ones.
    max_gap_deg : float
        Largest angular gap of a contour still taken as closed (``closed=None``).

    Returns
    -------
    Ordering

    Examples
    --------
    >>> import numpy as np
    >>> t = np.radians([90, 0, 270, 180, 45, 315, 225, 135])
    >>> o = order_points(np.column_stack([np.cos(t), np.sin(t)]))
    >>> o.closed, o.index.tolist()
    (True, [1, 4, 0, 7, 3, 6, 2, 5])
    """
    if method not in METHODS:
        raise InputError(f"method: unknown ordering {method!r}; expected one of "
                         f"{', '.join(METHODS)}")
    p = _as_points(points)
    gap = angular_gap_deg(p)
    d = p - p.mean(axis=0)
    by_angle = np.argsort(np.mod(np.arctan2(d[:, 1], d[:, 0]), 2 * np.pi), kind="stable")
    if closed is None:
        q = p[by_angle]
        steps = np.linalg.norm(q - np.roll(q, 1, axis=0), axis=1)
        big = np.sort(steps)[-2:]
        closed = bool(gap < max_gap_deg and (big[1] <= 5.0 * np.median(steps)
                                             or big[1] <= 2.5 * big[0]))
    chosen = method
    if method == "auto":
        method = "angle" if closed else "chain"
    if method == "angle":
        idx = by_angle
        if chosen == "auto":
            # a closed contour that is not star-shaped about its centroid (an L, a slot)
            # zigzags when ordered by angle: the chain is then much shorter; take it
            chain = _chain(p, int(by_angle[0]))
            if _loop_length(p[idx]) > 1.2 * _loop_length(p[chain]):
                idx, method = chain, "chain"
    else:
        # start anywhere, walk to the far end, then chain again from that end
        centroid_far = int(np.argmax(np.linalg.norm(p - p.mean(axis=0), axis=1)))
        first = _chain(p, centroid_far)
        idx = _chain(p, int(first[-1])) if not closed else first
        # prefer a counter-clockwise or left-to-right direction for reproducibility
        if not closed and p[idx[0], 0] > p[idx[-1], 0]:
            idx = idx[::-1]
    return Ordering(index=np.asarray(idx, dtype=np.int64), closed=bool(closed), method=method,
                    max_gap_deg=gap)
