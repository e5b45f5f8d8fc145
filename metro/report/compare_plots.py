"""Plots of a measured-against-predicted comparison (:mod:`metro.compare.compare`).

* :func:`plot_compare_overlay` — the programmed (reference) path with the measured and the
  predicted contours drawn with their deviations from it magnified.
* :func:`plot_compare_polar` — one circle: both radial profiles (about each one's LSCI)
  on one polar plot, deviations in µm.
* :func:`plot_compare_feature` — the overlay zoomed on one feature.

Each returns the Axes; nothing is saved or shown here (the CLI saves and closes).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["magnified", "plot_compare_feature", "plot_compare_overlay", "plot_compare_polar"]


def magnified(points: Any, path: Any, magnification: float) -> np.ndarray:
    """``q + M (p - q)``: points moved away from their nearest path point ``q`` M times
    (steps of the path longer than :func:`metro.compare.align.gap_length_mm` are gaps)."""
    from metro.compare.align import closest_on_polyline, gap_length_mm

    p = np.asarray(points, dtype=float)
    q = closest_on_polyline(p, path, max_segment_mm=gap_length_mm(path)).point_mm
    return q + magnification * (p - q)


def auto_magnification(comparison: Any) -> float:
    """A round magnification that draws the largest deviation at ~3 % of the path's size."""
    from metro.compare.align import closest_on_polyline
    from metro.compare.compare import cut_mask

    cut = cut_mask(comparison.predicted)
    ref = comparison.predicted.reference_mm()[cut]
    size = float(np.max(np.ptp(ref, axis=0)))
    gap = comparison.gap_mm
    devs = [np.abs(closest_on_polyline(p, ref, max_segment_mm=gap).distance_mm)
            for p in (comparison.measured_mm, comparison.predicted.position_mm()[cut])
            if len(p)]
    top = max(float(np.percentile(d, 99)) for d in devs)
    return _round_magnification(0.03 * size, top)


def _round_magnification(size_mm: float, deviation_mm: float) -> float:
    """The largest of 1, 2, 5 x 10^k (at least 1) that draws ``deviation_mm`` no larger
    than ``size_mm``."""
    if not deviation_mm > 0:
        return 1.0
    raw = size_mm / deviation_mm
    base = 10 ** np.floor(np.log10(raw))
    return float(max(1.0, max(m for m in (1, 2, 5, 10) if m * base <= raw) * base))


def _broken(points: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``points`` (the samples ``rows``) with a NaN row wherever ``rows`` skips samples,
    so that one plotted line does not join the pieces across the samples left out."""
    if len(rows) < 2:
        return points
    cuts = np.flatnonzero(np.diff(rows) > 1) + 1
    return np.insert(np.asarray(points, dtype=float), cuts, np.nan, axis=0)


def _axes(ax: Any, **kw: Any) -> Any:
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=(7, 6))
        ax = fig.add_subplot(**kw)
    return ax


def plot_compare_overlay(comparison: Any, *, magnification: float | None = None,
                         ax: Any = None) -> Any:
    """Reference path, measured and predicted contours with magnified deviations.

    Parameters
    ----------
    comparison : metro.compare.compare.Comparison
    magnification : float, optional
        Default: :func:`auto_magnification`.
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib.axes.Axes
        Lines labelled ``reference``, ``predicted``, ``measured`` (in that order), of the
        cut samples only (see :func:`metro.compare.compare.cut_mask`); then, if the path has rapid
        moves, ``rapid moves``: their reference path, thin, dotted and not magnified.
    """
    ax = _axes(ax)
    m = auto_magnification(comparison) if magnification is None else float(magnification)
    from metro.compare.compare import cut_mask

    ref_all = comparison.predicted.reference_mm()
    pos = comparison.predicted.position_mm() if comparison.predicted_mm is None \
        else comparison.predicted_mm
    # rapid moves are no cut: leave them out of the magnified drawing (their servo lag at
    # the rapid rate, magnified, would draw strokes across the plot) and out of the path
    # the measured points are magnified from
    cut = cut_mask(comparison.predicted)
    rows = np.flatnonzero(cut)
    ref = ref_all[cut]
    rr = _broken(ref, rows)
    ax.plot(rr[:, 0], rr[:, 1], color="0.6", lw=0.8, label="reference")
    pm = _broken(magnified(pos[cut], ref, m), rows)
    ax.plot(pm[:, 0], pm[:, 1], color="tab:blue", lw=1.0, label="predicted")
    mm = magnified(comparison.measured_mm, ref, m)
    ax.plot(mm[:, 0], mm[:, 1], ".", color="tab:red", ms=2.5, label="measured")
    if not np.all(cut):
        fast = np.flatnonzero(~cut)
        rp = _broken(ref_all[fast], fast)
        ax.plot(rp[:, 0], rp[:, 1], ":", color="0.6", lw=0.5, label="rapid moves")
    for fc in comparison.features:
        f = fc.feature
        at = f.center_mm if f.kind == "circle" else (
            f.vertex_mm if f.kind == "corner" else (f.start_mm + f.end_mm) / 2)
        ax.annotate(f.name, xy=at, fontsize=7, ha="center", color="0.3")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"measured and predicted, deviations from the reference x {m:g}")
    ax.legend(loc="best", fontsize=8)
    return ax


def plot_compare_feature(comparison: Any, index: int, *, magnification: float | None = None,
                         ax: Any = None) -> Any:
    """:func:`plot_compare_overlay` zoomed on feature ``index`` (its window plus 20 %).

    The default magnification draws the feature's largest deviation (99th percentile of
    the measured and predicted points in the window) at 8 % of the window.
    """
    from metro.compare.align import closest_on_polyline

    f = comparison.features[index].feature
    pts = comparison.predicted.reference_mm()[f.rows]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.2 * max(float(np.max(hi - lo)), 1.0)
    if magnification is None:
        pos = comparison.predicted.position_mm() if comparison.predicted_mm is None \
            else comparison.predicted_mm
        inside = [q[np.all((q >= lo - pad) & (q <= hi + pad), axis=1)]
                  for q in (comparison.measured_mm, pos[f.rows])]
        from metro.compare.compare import cut_mask

        path = comparison.predicted.reference_mm()[cut_mask(comparison.predicted)]
        devs = [np.abs(closest_on_polyline(q, path, max_segment_mm=comparison.gap_mm
                                           ).distance_mm) for q in inside if len(q)]
        top = max((float(np.percentile(d, 99)) for d in devs), default=0.0)
        magnification = _round_magnification(0.08 * float(np.max(hi - lo + 2 * pad)), top)
    ax = plot_compare_overlay(comparison, magnification=magnification, ax=ax)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_title(f"{f.name}: {ax.get_title()}", fontsize=9)
    return ax


def plot_compare_polar(feature_comparison: Any, *, ax: Any = None) -> Any:
    """Measured and predicted radial profiles of one circle on one polar plot.

    The radial coordinate is the deviation from each contour's own LSCI in µm (the
    inner limit is the smallest deviation); lines ``measured`` and ``predicted``.

    Returns
    -------
    matplotlib.axes.PolarAxes
    """
    from metro.errors import InputError

    fc = feature_comparison
    if fc.feature.kind != "circle":
        raise InputError(f"plot_compare_polar: {fc.feature.name} is not a circle")
    ax = _axes(ax, projection="polar")
    lo, hi = np.inf, -np.inf
    for name, ev, color in (("predicted", fc.predicted, "tab:blue"),
                            ("measured", fc.measured, "tab:red")):
        if ev is None:
            continue
        order = np.argsort(ev.angle_rad)
        a = np.r_[ev.angle_rad[order], ev.angle_rad[order][:1]]
        d = np.r_[ev.deviation_mm[order], ev.deviation_mm[order][:1]] * 1e3
        ax.plot(a, d, color=color, lw=1.0,
                label=f"{name}: RONt {ev.ront_um:.3g} µm, 2 UPR {ev.ellipse_amplitude_um:.3g} "
                      f"µm at {ev.ellipse_major_axis_deg:.0f}°")
        lo, hi = min(lo, float(d.min())), max(hi, float(d.max()))
    if np.isfinite(lo):
        span = max(hi - lo, 1e-3)
        ax.set_rorigin(lo - span)
        ax.set_ylim(lo, hi)
    ax.set_title(f"{fc.feature.name}: deviation from LSCI [µm]", fontsize=9)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, -0.25), fontsize=7)
    return ax
