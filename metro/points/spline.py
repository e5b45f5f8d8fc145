"""Smoothing-spline contour through measured points, and dense resampling.

The thesis re-drew the CMM points of its diameter-44 hole as a spline in a CAD program
and re-sampled it densely before comparing it with the nominal circle (section 5.4).
:func:`fit_contour` does that reproducibly: order the points (:mod:`metro.points.order`),
screen outliers robustly (:mod:`metro.points.outliers`; they are reported, and left out of the
fit unless ``outliers="keep"``), fit a parametric cubic smoothing spline with
:func:`scipy.interpolate.splprep` (periodic for closed contours, chord-length parameter),
and resample it by arc-length step or point count.

Smoothing
---------
With a stated measurement noise ``noise_um`` (standard deviation of the points normal to
the contour) the smoothing condition is ``sum |p_i - s(u_i)|^2 <= m * sigma^2`` (scipy's
``s = m sigma^2``, m points): the spline stays within the noise. Without it, sigma is
chosen by 5-fold cross-validation over a grid of multiples of the robust noise estimate
from the local residuals (:func:`metro.points.outliers.local_residuals`): each fold leaves out
every 5th point, the held-out points' mean squared distance from the spline is
minimised. ``smoothing`` on the result says which (``stated`` or ``cross-validated``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import ComputationError, InputError
from metro.points.order import Ordering, order_points
from metro.points.outliers import OutlierReport, flag_outliers, local_residuals, robust_scale

OUTLIER_POLICIES = ("drop", "keep")
_CV_FACTORS = (0.3, 0.5, 0.7, 1.0, 1.4, 2.0, 3.0)
_FOLDS = 5
MIN_OUTLIER_UM = 1.0  # below any CMM's probing uncertainty


@dataclass(frozen=True, kw_only=True, eq=False)
class SplineContour:
    """A parametric smoothing spline through contour points (lengths in mm).

    Attributes
    ----------
    tck : tuple
        scipy's (knots, [cx, cy], degree).
    closed : bool
    length_mm : float
        Arc length (of the closed loop, or end to end).
    u_min, u_max : float
        Parameter range [u_min, u_max] (chord length along the ordered points; for a
        closed contour u_max - u_min is the period).
    noise_um : float
        Noise sigma behind the smoothing, µm.
    smoothing : {"stated", "cross-validated"}
    ordering : Ordering
    outliers : OutlierReport
        Outliers found (indices into the input points).
    used : ndarray of int
        Input indices of the points the spline was fitted to, in contour order.
    rms_residual_um : float
        RMS distance of the used points from the spline, µm.
    """

    tck: tuple
    closed: bool
    length_mm: float
    u_min: float
    u_max: float
    noise_um: float
    smoothing: str
    ordering: Ordering
    outliers: OutlierReport
    used: NDArray[np.int64]
    rms_residual_um: float

    def evaluate(self, u: ArrayLike) -> NDArray[np.float64]:
        """Points (M, 2) at parameters ``u`` (chord-length units, u_min..u_max)."""
        from scipy.interpolate import splev

        x, y = splev(np.asarray(u, dtype=float), self.tck)
        return np.column_stack([x, y])

    def resample(self, *, step_mm: float | None = None, n_points: int | None = None
                 ) -> NDArray[np.float64]:
        """Points (M, 2) equally spaced in arc length along the spline.

        Give exactly one of ``step_mm`` (the step is then ``length / round(length / step)``,
        as close as an integer count allows; an open contour includes both ends) or
        ``n_points``. A closed contour does not repeat its first point.
        """
        if (step_mm is None) == (n_points is None):
            raise InputError("resample: give exactly one of step_mm or n_points")
        if step_mm is not None:
            if not step_mm > 0:
                raise InputError(f"step_mm must be > 0, got {step_mm}")
            segments = max(1, int(round(self.length_mm / step_mm)))
            if segments > 10_000_000:
                raise InputError(f"step_mm {step_mm} gives {segments} points (limit 1e7)")
            n = segments if self.closed else segments + 1
        else:
            n = int(n_points)
            if n < 2:
                raise InputError(f"n_points must be >= 2, got {n_points}")
        u_dense, s_dense = self._arc_table(max(4000, 4 * n))
        total = s_dense[-1]
        s = np.linspace(0.0, total, n, endpoint=not self.closed)
        return self.evaluate(np.interp(s, s_dense, u_dense))

    def _arc_table(self, n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        u = np.linspace(self.u_min, self.u_max, n)
        p = self.evaluate(u)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])
        return u, s

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe summary."""
        return {"closed": self.closed, "length_mm": self.length_mm, "noise_um": self.noise_um,
                "smoothing": self.smoothing, "n_used": int(len(self.used)),
                "rms_residual_um": self.rms_residual_um, "outliers": self.outliers.to_dict(),
                "ordering": self.ordering.to_dict()}


def _splprep(p: NDArray, u: NDArray, closed: bool, s: float, period: float | None = None):
    import warnings

    from scipy.interpolate import splprep

    if closed:
        loop = float(u[0] + period) if period is not None else float(
            u[-1] + np.linalg.norm(p[0] - p[-1]))
        p = np.vstack([p, p[:1]])
        u = np.r_[u, loop]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            tck, _ = splprep([p[:, 0], p[:, 1]], u=u, s=s, per=int(closed), k=3, quiet=1)
        except (ValueError, TypeError, RuntimeWarning, UserWarning) as exc:
            raise ComputationError(f"smoothing spline fit failed: {exc}") from None
    return tck, float(u[-1])


def _chord_u(p: NDArray) -> NDArray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])


def _residuals(tck, p: NDArray, u: NDArray) -> NDArray:
    """Signed distance (mm) of points from the spline at their own parameter (along the normal)."""
    from scipy.interpolate import splev

    x, y = splev(u, tck)
    dx, dy = splev(u, tck, der=1)
    norm = np.hypot(dx, dy)
    norm[norm == 0] = 1.0
    return ((p[:, 0] - x) * dy - (p[:, 1] - y) * dx) / norm


def _cv_sigma(p: NDArray, u: NDArray, closed: bool, sigma0: float, period: float) -> float:
    from scipy.interpolate import splev

    best = None
    n = len(p)
    for factor in _CV_FACTORS:
        sigma = sigma0 * factor
        err = 0.0
        ok = True
        for fold in range(_FOLDS):
            test = np.arange(fold, n, _FOLDS)
            train = np.setdiff1d(np.arange(n), test)
            try:
                tck, _ = _splprep(p[train], u[train], closed, len(train) * sigma**2, period)
            except ComputationError:
                ok = False
                break
            uu = u[test]
            if closed:
                uu = np.where(uu < u[train[0]], uu + period, uu)
            x, y = splev(uu, tck)
            err += float(np.sum((p[test, 0] - x) ** 2 + (p[test, 1] - y) ** 2))
        if ok and (best is None or err < best[0]):
            best = (err, sigma)
    if best is None:
        raise ComputationError("cross-validation of the smoothing failed for every candidate")
    return best[1]


def _robust_fit(p: NDArray, u: NDArray, closed: bool, sigma: float, period: float | None,
                k: float, floor_um: float, mask: NDArray, rounds: int = 8):
    """Fit, flag residuals > k robust scales (and the floor), refit without them; repeat
    until the flagged set stops changing (flags are recomputed for all points each round,
    starting from ``mask``, the points the local screen kept)."""
    mask = mask.copy()
    for _ in range(rounds):
        pm, um = p[mask], u[mask]
        tck, u_max = _splprep(pm, um, closed, len(pm) * sigma**2, period)
        uu = u
        if closed:
            uu = np.where(u < um[0], u + period, u)
        r = _residuals(tck, p, uu)
        rep = flag_outliers(r, k=k, floor_um=floor_um, method="spline")
        new_mask = np.ones(len(p), dtype=bool)
        new_mask[rep.index] = False
        if np.array_equal(new_mask, mask):
            break
        mask = new_mask
    return tck, u_max, r, mask, rep


def fit_contour(points: ArrayLike, *, closed: bool | None = None, noise_um: float | None = None,
                outliers: str = "drop", k_outlier: float = 6.0) -> SplineContour:
    """Fit a smoothing spline to measured contour points.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Contour points in mm, any order, N >= 12.
    closed : bool, optional
        Closed contour (periodic spline); default: decided by
        :func:`metro.points.order.order_points`.
    noise_um : float, optional
        Measurement noise sigma normal to the contour, µm; default: cross-validated.
    outliers : {"drop", "keep"}
        Leave outliers out of the fit (they are always reported) or keep them.
    k_outlier : float
        Outlier threshold in robust standard deviations (never below 3 ``noise_um``,
        nor below ``MIN_OUTLIER_UM`` = 1 µm).

    Returns
    -------
    SplineContour

    Raises
    ------
    InputError
        Bad shapes, too few points, bad options. ComputationError if scipy's fit fails.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> c = fit_contour(np.column_stack([22 * np.cos(t), 22 * np.sin(t)]), noise_um=1.0)
    >>> round(c.length_mm, 3)
    138.23
    """
    if outliers not in OUTLIER_POLICIES:
        raise InputError(f"outliers: unknown policy {outliers!r}; expected one of "
                         f"{', '.join(OUTLIER_POLICIES)}")
    if noise_um is not None and not noise_um > 0:
        raise InputError(f"noise_um must be > 0, got {noise_um}")
    p_in = np.asarray(points, dtype=float)
    if p_in.ndim != 2 or p_in.shape[1] != 2:
        raise InputError(f"expected points of shape (N, 2), got {p_in.shape}")
    if len(p_in) < 12:
        raise InputError(f"fewer than 12 points ({len(p_in)}): too few for a smoothing spline")
    ordering = order_points(p_in, closed=closed)
    closed = ordering.closed
    idx = ordering.index
    p = p_in[idx]
    keep_dupes = np.r_[True, np.any(np.diff(p, axis=0) != 0, axis=1)]
    idx, p = idx[keep_dupes], p[keep_dupes]
    if len(p) < 12:
        raise InputError(f"fewer than 12 distinct points ({len(p)} of {len(p_in)}): too few "
                         "for a smoothing spline")

    u = _chord_u(p)
    period = float(u[-1] + np.linalg.norm(p[0] - p[-1])) if closed else None
    local_r = local_residuals(p, closed=closed)
    sigma_local = max(robust_scale(local_r) / 1.1, 1e-7)
    # never an outlier within MIN_OUTLIER_UM: on noise-free (CAD-resampled, rounded) points
    # the robust scale is the rounding's, and the spline's own model error on sparse
    # points (tenths of a µm) would be flagged
    floor = max(3.0 * noise_um if noise_um is not None else 0.0, MIN_OUTLIER_UM)
    screen = flag_outliers(local_r, k=k_outlier, floor_um=max(floor, 3e3 * sigma_local),
                           method="local")
    pre = np.ones(len(p), dtype=bool)
    pre[screen.index] = False
    if noise_um is not None:
        sigma, how = noise_um * 1e-3, "stated"
    else:
        # cross-validate on the points the local screen kept
        sigma = _cv_sigma(p[pre], u[pre], closed, sigma_local, period)
        how = "cross-validated"
    tck, u_max, r_all, mask, rep = _robust_fit(p, u, closed, sigma, period, k_outlier,
                                               max(floor, 3e3 * sigma), pre)
    bad = set(np.flatnonzero(~mask).tolist())
    r_robust = r_all
    u_min = float(u[mask][0])
    if outliers == "keep":
        u_min = 0.0
        mask = np.ones(len(p), dtype=bool)
        tck, u_max = _splprep(p, u, closed, len(p) * sigma**2, period)
        r_all = _residuals(tck, p, u)
    bad_sorted = np.array(sorted(bad), dtype=np.int64)
    r_bad = r_robust[bad_sorted] if len(bad_sorted) else np.zeros(0)
    report = OutlierReport(index=idx[bad_sorted], residual_um=r_bad * 1e3,
                           threshold_um=rep.threshold_um, scale_um=rep.scale_um, k=k_outlier,
                           method="local+spline")
    contour = SplineContour(tck=tck, closed=closed, length_mm=0.0, u_min=u_min, u_max=u_max,
                            noise_um=sigma * 1e3, smoothing=how, ordering=ordering,
                            outliers=report, used=idx[mask],
                            rms_residual_um=float(np.sqrt(np.mean(r_all[mask] ** 2)) * 1e3))
    _, s = contour._arc_table(20 * len(p) + 2000)
    object.__setattr__(contour, "length_mm", float(s[-1]))
    return contour
