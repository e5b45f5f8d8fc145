"""Plots of interpolated and simulated paths (matplotlib; imported only when plotting).

Every function draws into ``ax`` (a fresh figure when None) and returns the Axes; the
CLI saves and closes the figures.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike


def _axes(ax: Any) -> Any:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 4.5))
    return ax


def plot_interpolation_drift(interpolations: Sequence[Any], *, ax: Any = None) -> Any:
    """Radius deviation of reference-word circles over the revolution, one line per method.

    Parameters
    ----------
    interpolations : sequence of feeddrive.cnc.interpolate.Interpolation
        Full circles (:func:`feeddrive.cnc.interpolate.circular_interpolation`).
    ax : matplotlib Axes, optional

    Returns
    -------
    Axes
        x: turned angle [deg]; y: ``r - R`` [µm] on a symmetric-log scale (linear within
        1e-6 µm), so that Euler's 100 µm and Tustin's rounding noise show together.
    """
    ax = _axes(ax)
    for ip in interpolations:
        arc = ip.elements[0]
        d = ip.points_mm - np.asarray(arc.centre_mm)
        r = np.sqrt(d[:, 0] ** 2 + d[:, 1] ** 2)
        turned = np.degrees(np.arange(r.size) * abs(ip.s_mm[1] - ip.s_mm[0]) / arc.radius_mm)
        ax.plot(turned, (r - arc.radius_mm) * 1000.0, label=ip.method)
    ax.set_yscale("symlog", linthresh=1e-6)
    ax.set_xlabel("turned angle [deg]")
    ax.set_ylabel("radius drift r - R [µm]")
    ax.set_title("Reference-word circular interpolation: radius drift per method")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="center right")
    return ax


def plot_path_deviation(
    elements: Sequence[Any], points_mm: ArrayLike, error_um: ArrayLike, *,
    magnification: float | None = None, ax: Any = None,
) -> Any:
    """Programmed path and the tool path with its contour error magnified.

    Each tool point is drawn at its nearest programmed point moved along the normal by
    ``magnification`` times its signed error (+ left of travel), coloured by the error.

    Parameters
    ----------
    elements : sequence of Line/Arc
        Programmed path.
    points_mm : (N, 2) mm
        Tool positions.
    error_um : (N,) µm
        Signed contour error (``feeddrive.contour.error``, ``"left"`` convention).
    magnification : float, optional
        Default: the largest error shown as 5 % of the path's extent.
    """
    ax = _axes(ax)
    pts = np.asarray(points_mm, dtype=float)
    err = np.asarray(error_um, dtype=float)
    dense = np.concatenate(
        [e.point_at(np.linspace(0.0, e.length_mm, max(int(e.length_mm * 4), 50)))
         for e in elements])
    extent = float(np.ptp(dense, axis=0).max()) or 1.0
    peak = float(np.max(np.abs(err))) if err.size else 0.0
    if magnification is None:
        magnification = 0.05 * extent / (peak / 1000.0) if peak > 0 else 1.0
    ax.plot(dense[:, 0], dense[:, 1], color="0.6", lw=0.8, label="programmed")
    # foot points: the tool point minus its error along the left normal is on the path,
    # so shift by (magnification - 1) times the error along the same direction
    from feeddrive.contour.error import contour_error

    res = contour_error(pts, elements)
    tangent = np.gradient(pts, axis=0)
    norm = np.sqrt((tangent**2).sum(axis=1))
    norm[norm == 0] = 1.0
    left = np.column_stack([-tangent[:, 1], tangent[:, 0]]) / norm[:, None]
    shown = pts + (magnification - 1.0) * (res.error_mm[:, None]) * left
    sc = ax.scatter(shown[:, 0], shown[:, 1], c=err, s=2, cmap="coolwarm",
                    vmin=-peak or -1, vmax=peak or 1)
    ax.figure.colorbar(sc, ax=ax, label="contour error [µm]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"tool path, deviation magnified x{magnification:.0f}")
    ax.legend(loc="upper right")
    return ax


# ----------------------------------------------------------------- circle study
def plot_circle_paths(study: Any, *, ax: Any = None) -> Any:
    """Reference and actual paths of a circle study (indistinguishable at full scale)."""
    ax = _axes(ax)
    ref, pos = study.reference_mm, study.position_mm
    ax.plot(ref[:, 0], ref[:, 1], color="tab:blue", lw=1.0, label="reference")
    ax.plot(pos[:, 0], pos[:, 1], color="tab:red", lw=0.8, ls="--", label="actual")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("circle: reference and actual path")
    ax.legend(loc="upper right")
    return ax


def _magnified(points: Any, radius_mm: float, magnification: float) -> Any:
    rho = np.sqrt(points[:, 0] ** 2 + points[:, 1] ** 2)
    scale = (radius_mm + magnification * (rho - radius_mm)) / rho
    return points * scale[:, None]


def plot_circle_quadrants(study: Any, *, axes: Any = None,
                          magnification: float | None = None) -> Any:
    """Per-quadrant view of reference and actual path with the radial deviation magnified.

    As the thesis's fig. 4.26 a-d (quadrants I-IV): the programmed circle, and both
    paths drawn at ``R + magnification * (r - R)``. ``axes``: 4 Axes (default: a new
    2 x 2 figure); returns them as an array.
    """
    if axes is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(2, 2, figsize=(9, 9))
    axes = np.asarray(axes).ravel()
    r = study.settings.radius_mm
    dev = np.abs(study.radial_error_um[study.settled])
    peak_mm = float(dev.max()) / 1000.0 if dev.size else 0.0
    if magnification is None:
        magnification = max(1.0, round(0.1 * r / peak_mm, -1)) if peak_mm > 0 else 1.0
    ref = _magnified(study.reference_mm, r, magnification)
    pos = _magnified(study.position_mm, r, magnification)
    th = np.linspace(0, 2 * np.pi, 721)
    order = [1, 0, 2, 3]  # subplot for quadrants I (top right), II, III, IV
    for q, (lo, hi) in enumerate([(0, 90), (90, 180), (180, 270), (270, 360)]):
        ax = axes[order[q]]
        ang_ref = np.degrees(np.arctan2(study.reference_mm[:, 1], study.reference_mm[:, 0])) % 360
        ang_pos = np.degrees(np.arctan2(study.position_mm[:, 1], study.position_mm[:, 0])) % 360
        mr = (ang_ref >= lo) & (ang_ref < hi)
        mp = (ang_pos >= lo) & (ang_pos < hi) & study.settled
        ax.plot(r * np.cos(th), r * np.sin(th), color="0.7", lw=0.6, label="programmed")
        ax.plot(ref[mr, 0], ref[mr, 1], ".", ms=1, color="tab:blue", label="reference")
        ax.plot(pos[mp, 0], pos[mp, 1], ".", ms=1, color="tab:red", label="actual")
        c0, c1 = np.radians(lo), np.radians(hi)
        xs = r * np.cos(np.linspace(c0, c1, 50))
        ys = r * np.sin(np.linspace(c0, c1, 50))
        pad = 0.15 * r
        ax.set_xlim(min(xs.min(), 0) - pad, max(xs.max(), 0) + pad)
        ax.set_ylim(min(ys.min(), 0) - pad, max(ys.max(), 0) + pad)
        ax.set_aspect("equal")
        ax.set_title(f"quadrant {['I', 'II', 'III', 'IV'][q]}")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
    axes[0].legend(loc="lower left", fontsize="small", markerscale=6)
    axes[0].figure.suptitle(f"radial deviation magnified x{magnification:g}")
    return axes


def plot_circle_polar(study: Any, *, ax: Any = None) -> Any:
    """Polar plot of the radial deviation [µm] against the polar angle (after settling)."""
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6, 6))
        ax = fig.add_subplot(projection="polar")
    s = study.settled
    th = np.arctan2(study.position_mm[s, 1], study.position_mm[s, 0])
    dr = study.radial_error_um[s]
    span = float(np.max(np.abs(dr))) if dr.size else 1.0
    offset = 2.0 * span or 1.0
    ax.plot(th, dr + offset, color="tab:red", lw=0.8, label="radial error")
    ax.plot(np.linspace(0, 2 * np.pi, 361), np.full(361, offset), color="0.6", lw=0.6,
            label="0 µm")
    ax.set_rlim(0, offset + 1.2 * span)
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    # radial ticks at round deviations, labelled with the deviation itself (the plotted
    # radius minus the offset), not with the plotted radius
    top = offset + 1.2 * span
    ticks = offset + MaxNLocator(6).tick_values(-offset, 1.2 * span)
    ax.set_rticks([t for t in ticks if 0 <= t <= top])
    ax.yaxis.set_major_formatter(FuncFormatter(lambda r, _pos: f"{r - offset:.3g}"))
    ax.set_title("radial error [µm] (grey ring = 0 µm)")
    ax.legend(loc="lower right", fontsize="small")
    return ax


def plot_circle_following_error(study: Any, *, ax: Any = None) -> Any:
    """Following error of X and Y [µm] against time."""
    ax = _axes(ax)
    for i, name in enumerate("xy"):
        ax.plot(study.t_s, study.following_error_um[:, i], lw=0.8, label=f"{name} axis")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("following error [µm]")
    ax.set_title("following error per axis")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def plot_circle_currents(study: Any, *, ax: Any = None) -> Any:
    """Motor currents of X and Y [A] with the +-Imax lines."""
    ax = _axes(ax)
    for i, name in enumerate("xy"):
        ax.plot(study.t_s, study.current_a[:, i], lw=0.8, label=f"{name} motor")
    for sign in (1, -1):
        ax.axhline(sign * study.imax_a, color="k", ls="--", lw=0.8,
                   label="Imax" if sign > 0 else None)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("current [A]")
    ax.set_title("motor currents")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax
