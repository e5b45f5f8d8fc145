"""Robust straight-line fit (orthogonal residuals, Tukey biweight) for legs and quotas.

The fit starts from the total-least-squares line and re-weights with Tukey's biweight
(c = 4.685 robust standard deviations, scale from the MAD of the orthogonal residuals)
until the line stops moving, so a few outliers or a corner's rounding at one end do not
tilt it. ``robust=False`` gives the plain total-least-squares (orthogonal) line.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError
from metro.points.outliers import robust_scale

TUKEY_C = 4.685


@dataclass(frozen=True, kw_only=True, eq=False)
class LineFit:
    """A fitted 2-D line ``point + t direction`` (mm).

    Attributes
    ----------
    point_mm : ndarray, shape (2,)
        Weighted centroid of the points (on the line).
    direction : ndarray, shape (2,)
        Unit direction; ``normal`` is it turned +90 degrees.
    normal : ndarray, shape (2,)
    n_points : int
    n_inliers : int
        Points with non-zero final weight.
    rms_um : float
        RMS of the inliers' orthogonal residuals, µm.
    straightness_um : float
        Peak-to-valley of the inliers' residuals, µm (about the fitted line, not the
        minimum-zone straightness).
    method : {"tls", "tukey"}
    """

    point_mm: NDArray[np.float64]
    direction: NDArray[np.float64]
    normal: NDArray[np.float64]
    n_points: int
    n_inliers: int
    rms_um: float
    straightness_um: float
    method: str

    def residuals_mm(self, points: ArrayLike) -> NDArray[np.float64]:
        """Signed orthogonal distances (N,) of points from the line, positive along ``normal``."""
        return (np.asarray(points, dtype=float).reshape(-1, 2) - self.point_mm) @ self.normal

    def project(self, points: ArrayLike) -> NDArray[np.float64]:
        """Line coordinate t (N,) of the points' feet (mm from ``point_mm``)."""
        return (np.asarray(points, dtype=float).reshape(-1, 2) - self.point_mm) @ self.direction

    @property
    def angle_deg(self) -> float:
        """Direction angle in degrees, in (-180, 180]."""
        return float(np.degrees(np.arctan2(self.direction[1], self.direction[0])))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"point_mm": self.point_mm.tolist(), "direction": self.direction.tolist(),
                "angle_deg": self.angle_deg, "n_points": self.n_points,
                "n_inliers": self.n_inliers, "rms_um": self.rms_um,
                "straightness_um": self.straightness_um, "method": self.method}


def _tls(p: NDArray, w: NDArray) -> tuple[NDArray, NDArray]:
    c = (w[:, None] * p).sum(axis=0) / w.sum()
    d = (p - c) * np.sqrt(w)[:, None]
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    return c, vt[0]


def fit_line(points: ArrayLike, *, robust: bool = True, max_iter: int = 50) -> LineFit:
    """Fit a straight line to 2-D points by orthogonal (total) least squares, robustly.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm, N >= 2, not all coincident.
    robust : bool
        Tukey-biweight re-weighting (default) or the plain orthogonal fit.

    Returns
    -------
    LineFit
        ``direction`` points from the first towards the last point.

    Raises
    ------
    InputError
        Fewer than 2 points, non-finite values, coincident points.

    Examples
    --------
    >>> fit = fit_line([[0, 0], [1, 1], [2, 2], [3, 3.0]])
    >>> round(fit.angle_deg, 9)
    45.0
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2:
        raise InputError(f"expected points of shape (N, 2), got {p.shape}")
    if len(p) < 2:
        raise InputError(f"fewer than 2 points ({len(p)}): no line")
    if not np.all(np.isfinite(p)):
        raise InputError("points contain NaN or infinite coordinates")
    if np.all(np.ptp(p, axis=0) == 0):
        raise InputError("points are coincident: no line")
    w = np.ones(len(p))
    c, d = _tls(p, w)
    method = "tls"
    if robust and len(p) >= 5:
        method = "tukey"
        for _ in range(max_iter):
            n = np.array([-d[1], d[0]])
            r = (p - c) @ n
            scale = robust_scale(r)
            if scale <= 1e-15 * max(1.0, float(np.abs(p).max())):
                break
            u = r / (TUKEY_C * scale)
            w_new = np.where(np.abs(u) < 1, (1 - u**2) ** 2, 0.0)
            if w_new.sum() <= 0 or np.count_nonzero(w_new) < 2:
                break
            c_new, d_new = _tls(p, w_new)
            moved = np.linalg.norm(c_new - c) + abs(1 - abs(d_new @ d))
            c, d, w = c_new, d_new, w_new
            if moved < 1e-13:
                break
    if (p[-1] - p[0]) @ d < 0:
        d = -d
    n = np.array([-d[1], d[0]])
    r = (p - c) @ n
    inl = w > 0
    return LineFit(point_mm=c, direction=d, normal=n, n_points=len(p),
                   n_inliers=int(inl.sum()), rms_um=float(np.sqrt(np.mean(r[inl] ** 2)) * 1e3),
                   straightness_um=float(np.ptp(r[inl]) * 1e3), method=method)


def intersect(a: LineFit, b: LineFit) -> NDArray[np.float64]:
    """Intersection point (2,) of two lines; InputError if they are parallel."""
    m = np.column_stack([a.direction, -b.direction])
    if abs(np.linalg.det(m)) < 1e-12:
        raise InputError("lines are parallel: no intersection")
    t = np.linalg.solve(m, b.point_mm - a.point_mm)
    return a.point_mm + t[0] * a.direction
