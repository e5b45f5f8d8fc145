"""Plots of the corner study (thesis figs. 4.35-4.39; matplotlib, imported when plotting).

Every function draws into ``ax`` (a fresh figure when None) and returns the Axes;
the CLI saves and closes the figures. ``study`` is a
:class:`feeddrive.studies.corner_result.CornerStudy`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["plot_corner_velocity", "plot_corner_detail", "plot_corner_following_error",
           "plot_corner_deviation_sets", "plot_corner_y_deviation", "plot_corner_currents"]

_THESIS_LABELS = {"requested": "requested", "kd0_kff0": "Kd 0, Kff 0",
                  "kd10_kff0": "Kd 10, Kff 0", "kd10_kff0.1": "Kd 10, Kff 0.1",
                  "kd10_kff0.08": "Kd 10, Kff 0.08"}


def _axes(ax: Any) -> Any:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 4.5))
    return ax


def _ms(run: Any) -> np.ndarray:
    return (run.t_s - run.corner_time_s) * 1000.0


def _span_ms(study: Any) -> float:
    fn = min(study.summary["closed_form"]["natural_frequency_hz"].values())
    return min(100.0, 5000.0 / fn)


def _label(run: Any) -> str:
    return f"{_THESIS_LABELS.get(run.label, run.label)} (Kd {run.kd:g}, Kff {run.kff:g})" \
        if run.label == "requested" else _THESIS_LABELS.get(run.label, run.label)


def plot_corner_velocity(study: Any, *, mode: str | None = None, ax: Any = None) -> Any:
    """Reference and actual velocity of X and Y against time (fig. 4.35).

    x: time from the corner [ms]; y: velocity [mm/s].
    """
    ax = _axes(ax)
    run = study.run(mode)
    t = _ms(run)
    for i, (axis, colour) in enumerate((("X", "C0"), ("Y", "C1"))):
        ax.plot(t, run.reference_velocity_mm_s[:, i], color=colour, ls="--", lw=1,
                label=f"{axis} reference")
        ax.plot(t, run.velocity_mm_s[:, i], color=colour, lw=1.2, label=f"{axis} actual")
    ax.set_xlabel("time from the corner [ms]")
    ax.set_ylabel("velocity [mm/s]")
    ax.set_title(f"Velocity of X and Y ({run.mode})")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def plot_corner_detail(study: Any, *, mode: str | None = None, window_um: float | None = None,
                       labels: tuple[str, ...] | None = None, ax: Any = None) -> Any:
    """The tool path around the corner, zoomed in (figs. 4.36-4.39).

    Coordinates relative to the corner in µm (equal aspect: a true zoom, no distortion
    of the path), the programmed legs as black lines, one line per simulated set.

    Parameters
    ----------
    window_um : float, optional
        Half-width of the view; default 4 x the largest corner deviation shown.
    labels : tuple of str, optional
        Sets to draw (default: the requested one and the thesis's four).
    """
    ax = _axes(ax)
    mode = mode or study.settings.modes[0]
    runs = [r for r in study.runs if r.mode == mode
            and (labels is None or r.label in labels)]
    leg = study.leg_mm
    dev = max(r.summary["corner_deviation_um"] for r in runs)
    w = float(window_um) if window_um is not None else max(4.0 * dev, 1.0)
    ax.plot([-w, 0.0, 0.0], [0.0, 0.0, w], color="k", lw=1.5, label="programmed")
    for r in runs:
        x = (r.position_mm[:, 0] - leg) * 1000.0
        y = r.position_mm[:, 1] * 1000.0
        ls = "-" if r.label == "requested" else ":"
        ax.plot(x, y, ls=ls, lw=1.2, label=_label(r))
    ax.set_xlim(-w, w)
    ax.set_ylim(-w, w)
    ax.set_aspect("equal")
    ax.set_xlabel("x - x_corner [µm]")
    ax.set_ylabel("y - y_corner [µm]")
    ax.set_title(f"Corner detail ({mode}, {study.settings.corner} corner: material "
                 f"{'inside' if study.settings.corner == 'outer' else 'outside'} the turn)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_corner_following_error(study: Any, *, mode: str | None = None, ax: Any = None) -> Any:
    """Following error (reference - actual) of X and Y against time [µm]."""
    ax = _axes(ax)
    run = study.run(mode)
    t = _ms(run)
    ax.plot(t, run.following_error_um[:, 0], label="X")
    ax.plot(t, run.following_error_um[:, 1], label="Y")
    ax.set_xlabel("time from the corner [ms]")
    ax.set_ylabel("following error [µm]")
    ax.set_title(f"Following error per axis ({run.mode})")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def plot_corner_deviation_sets(study: Any, *, mode: str | None = None, ax: Any = None,
                               span_ms: float | None = None) -> Any:
    """Contour error against time around the corner, one line per set (Kd, Kff).

    ``+`` inside the turn, ``-`` outside; ``span_ms`` the window after the corner
    (default 5 periods of the natural frequency, at most 100 ms).
    """
    ax = _axes(ax)
    mode = mode or study.settings.modes[0]
    span = span_ms if span_ms is not None else _span_ms(study)
    for r in (r for r in study.runs if r.mode == mode):
        t = _ms(r)
        sel = (t >= -0.2 * span) & (t <= span)
        ax.plot(t[sel], r.contour_error_um[sel], ls="-" if r.label == "requested" else ":",
                label=_label(r))
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("time from the corner [ms]")
    ax.set_ylabel("contour error [µm] (+ inside the turn)")
    ax.set_title(f"Deviation at the corner per controller setting ({mode})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_corner_y_deviation(study: Any, *, mode: str | None = None, ax: Any = None) -> Any:
    """Y deviation for Kff = 0, 0.1, 0.08 (with Kd = 10, figs. 4.37-4.39).

    The Y axis's geometric deviation: the contour error of the corner-zone samples
    nearest to the first segment (their distance is set by Y alone), + inside the
    turn, against time [µm]; gaps where the second segment is nearer.
    """
    ax = _axes(ax)
    mode = mode or study.settings.modes[0]
    for lab in ("kd10_kff0", "kd10_kff0.1", "kd10_kff0.08"):
        r = study.run(mode, lab)
        t = _ms(r)
        near = r.zone & (r.element == 0)
        y = np.where(near, r.contour_error_um, np.nan)
        keep = np.flatnonzero(near)
        sl = slice(max(keep[0] - 5, 0), keep[-1] + 5) if keep.size else slice(0, 0)
        ax.plot(t[sl], y[sl], label=_THESIS_LABELS[lab])
    ax.set_xlim(-0.2 * _span_ms(study), _span_ms(study))
    ax.set_xlabel("time from the corner [ms]")
    ax.set_ylabel("Y deviation from the first leg [µm]")
    ax.set_title(f"Y deviation for Kff 0 / 0.1 / 0.08 ({mode})")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def plot_corner_currents(study: Any, *, mode: str | None = None, ax: Any = None) -> Any:
    """Motor currents of X and Y against time with the +-Imax lines [A]."""
    ax = _axes(ax)
    run = study.run(mode)
    t = _ms(run)
    ax.plot(t, run.current_a[:, 0], label="X")
    ax.plot(t, run.current_a[:, 1], label="Y")
    for s in (1.0, -1.0):
        ax.axhline(s * study.imax_a, color="r", ls="--", lw=1,
                   label="Imax" if s > 0 else None)
    ax.set_xlabel("time from the corner [ms]")
    ax.set_ylabel("motor current [A]")
    ax.set_title(f"Motor currents ({run.mode})")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax
