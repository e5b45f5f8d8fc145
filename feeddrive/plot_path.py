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
    interpolations : sequence of feeddrive.interpolate.Interpolation
        Full circles (:func:`feeddrive.interpolate.circular_interpolation`).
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
    ax.legend()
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
        Signed contour error (``feeddrive.contour``, ``"left"`` convention).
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
    from feeddrive.contour import contour_error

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
