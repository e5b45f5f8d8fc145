"""Robust outlier detection on contour residuals (reported, never dropped silently).

The scale of the residuals is the median absolute deviation, scaled to a standard
deviation for normal noise (1.4826 MAD); a point is an outlier when its residual is more
than ``k`` such scales from the median. :func:`local_residuals` gives residuals of ordered
points without a global fit: the distance of each point from a circle (or line) fitted
(algebraically, in the local tangent frame) to its 8 nearest neighbours on each side along
the contour, the point itself left out, so that a lone outlier cannot hide in its own fit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

MAD_TO_SIGMA = 1.482602218505602  # 1 / Phi^-1(3/4)


@dataclass(frozen=True, kw_only=True, eq=False)
class OutlierReport:
    """Points flagged as outliers.

    Attributes
    ----------
    index : ndarray of int
        Indices into the points given to the detector (the input's numbering).
    residual_um : ndarray
        Their residuals in µm.
    threshold_um : float
        Residuals farther than this from the median are outliers.
    scale_um : float
        Robust standard deviation of the residuals (1.4826 MAD) in µm.
    k : float
        Threshold in scales.
    method : str
        What the residuals were (``chord`` or ``spline``).
    """

    index: NDArray[np.int64]
    residual_um: NDArray[np.float64]
    threshold_um: float
    scale_um: float
    k: float
    method: str

    @property
    def n_outliers(self) -> int:
        """Number of outliers."""
        return int(len(self.index))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"n_outliers": self.n_outliers, "index": self.index.tolist(),
                "residual_um": self.residual_um.tolist(), "threshold_um": self.threshold_um,
                "scale_um": self.scale_um, "k": self.k, "method": self.method}


def robust_scale(values: ArrayLike) -> float:
    """1.4826 * median absolute deviation from the median (a standard deviation for normal data)."""
    v = np.asarray(values, dtype=float)
    return float(MAD_TO_SIGMA * np.median(np.abs(v - np.median(v))))


def local_residuals(points: ArrayLike, *, closed: bool, half_window: int = 8,
                    robust: bool = True) -> NDArray[np.float64]:
    """Signed distance (mm) of each ordered point from a circle through its neighbours.

    For point i the ``2 * half_window`` neighbours along the contour (wrapping for closed
    contours, a shifted window at the ends of open ones) are expressed in the frame of the
    chord across the window; ``n = a + b s + c (s^2 + n^2)`` (a circle, or a line when
    c = 0: exact for arcs at any point spacing) is fitted to them (Tukey-biweight
    re-weighted least squares when ``robust``, so that a few outliers among the neighbours,
    e.g. two adjacent ones, do not bend it) and the residual is the point's offset from the
    fit at its own position. Curvature is absorbed, so for noise sigma the residuals
    scatter by about 1.1 sigma about zero.
    """
    p = np.asarray(points, dtype=float)
    n = len(p)
    w = int(half_window)
    if n < 2 * w + 1:
        w = max(2, (n - 1) // 2)
    if n < 5:
        raise InputError(f"fewer than 5 points ({n}) for local residuals")
    offsets = np.r_[np.arange(-w, 0), np.arange(1, w + 1)]
    i = np.arange(n)
    if closed:
        nb = np.mod(i[:, None] + offsets[None, :], n)
    else:
        start = np.clip(i - w, 0, n - 2 * w - 1)
        full = start[:, None] + np.arange(2 * w + 1)[None, :]
        nb = full[full != i[:, None]].reshape(n, 2 * w)
    tangent = p[nb[:, -1]] - p[nb[:, 0]]
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-300)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    d = p[nb] - p[:, None, :]
    s = np.einsum("nkd,nd->nk", d, tangent)
    h = np.einsum("nkd,nd->nk", d, normal)
    # h = a + b s + c (s^2 + h^2) is a circle (c = 1 / (2 h0)) or, with c = 0, a line:
    # it absorbs the curvature exactly, where a quadratic in s leaves a bias of order
    # s^4 / R^3 that changes with the point spacing (tens of µm for 100 points on a
    # diameter of 44 mm, enough to flag noise-free points next to a gap).
    design = np.stack([np.ones_like(s), s, s * s + h * h], axis=-1)  # (n, k, 3)
    weights = np.ones_like(s)
    eye = 1e-30 * np.eye(3)
    for _ in range(6 if robust else 1):
        wd = design * weights[..., None]
        ata = np.einsum("nki,nkj->nij", wd, design) + eye
        atb = np.einsum("nki,nk->ni", wd, h)
        coef = np.linalg.solve(ata, atb[..., None])[..., 0]
        res = h - np.einsum("nki,ni->nk", design, coef)
        scale = MAD_TO_SIGMA * np.median(np.abs(res), axis=1, keepdims=True)
        scale = np.maximum(scale, 1e-12)
        z = res / (4.685 * scale)
        weights = np.where(np.abs(z) < 1, (1 - z**2) ** 2, 0.0)
        # keep the system solvable: at least the 3 best points per window
        few = np.count_nonzero(weights, axis=1) < 4
        if np.any(few):
            weights[few] = 1.0
    # the fitted curve crosses the point's normal (s = 0) at h = a + c h^2
    a, c = coef[:, 0], coef[:, 2]
    return -(a + c * a * a)


def flag_outliers(residuals_mm: ArrayLike, *, k: float = 5.0, floor_um: float = 0.0,
                  method: str = "spline", index: ArrayLike | None = None) -> OutlierReport:
    """Flag residuals more than ``k`` robust scales (and ``floor_um``) from their median.

    Parameters
    ----------
    residuals_mm : array_like, shape (N,)
    k : float
        Threshold in robust standard deviations (> 0).
    floor_um : float
        Never flag residuals closer than this to the median (µm), e.g. 3 * stated noise.
    index : array_like of int, optional
        Numbering of the residuals in the caller's points (default 0..N-1).
    """
    if not k > 0:
        raise InputError(f"k must be > 0, got {k}")
    r = np.asarray(residuals_mm, dtype=float)
    idx = np.arange(len(r)) if index is None else np.asarray(index, dtype=np.int64)
    scale = robust_scale(r)
    thr = max(k * scale, floor_um * 1e-3)
    med = float(np.median(r))
    bad = np.abs(r - med) > thr if thr > 0 else np.zeros(len(r), bool)
    return OutlierReport(index=idx[bad], residual_um=r[bad] * 1e3, threshold_um=thr * 1e3,
                         scale_um=scale * 1e3, k=float(k), method=method)
