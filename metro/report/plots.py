"""Plots of a measured circle: magnified polar deviation, quadrant details, harmonics.

Every function draws on ``ax`` (a fresh figure when None) and returns the Axes; none
shows or saves (the CLI saves and closes). Deviations are magnified on the polar plot
and the title says by how much.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from metro.errors import InputError

__all__ = ["auto_magnification", "plot_corner", "plot_harmonics", "plot_polar_deviation",
           "plot_quadrant", "reference_circle_deviation_mm"]

_COLOURS = {"lsci": "tab:blue", "mzci": "tab:green", "mici": "tab:orange", "mcci": "tab:red"}


def _axes(ax: Any) -> Any:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 6.4))
    return ax


def auto_magnification(max_deviation_mm: float, radius_mm: float) -> float:
    """A 1-2-5 magnification that draws the largest deviation at about 20 % of the radius."""
    if not max_deviation_mm > 0:
        return 1.0
    raw = 0.2 * radius_mm / max_deviation_mm
    exp = np.floor(np.log10(raw))
    for m in (5.0, 2.0, 1.0):
        if m * 10**exp <= raw:
            return float(m * 10**exp)
    return float(10**exp)  # pragma: no cover - raw >= 10**exp always


def reference_circle_deviation_mm(center_mm: Any, radius_mm: float, angle_rad: Any,
                                  *, origin_mm: Any, base_radius_mm: float) -> np.ndarray:
    """Radial position of a circle, seen from ``origin_mm``, minus ``base_radius_mm``.

    Exact: the ray from the origin at each angle meets the circle at
    ``u.d + sqrt(R^2 - |d|^2 + (u.d)^2)`` with ``d = centre - origin``. NaN (a gap in
    the plotted line) where the ray misses the circle, as it can for the MCCI of a short
    arc whose centre lies far from the origin.
    """
    d = np.asarray(center_mm, dtype=float) - np.asarray(origin_mm, dtype=float)
    a = np.asarray(angle_rad, dtype=float)
    ud = np.cos(a) * d[0] + np.sin(a) * d[1]
    disc = radius_mm**2 - d @ d + ud**2
    root = np.sqrt(np.where(disc >= 0, disc, np.nan))
    return ud + root - base_radius_mm


def plot_polar_deviation(evaluation: Any, *, ax: Any = None, magnification: float | None = None,
                         tolerance_um: float | None = None) -> Any:
    """Magnified radial deviation around the nominal (or LSCI) circle.

    Draws the base circle, the tolerance zone (width ``t`` centred on the base circle,
    from ``tolerance_um`` or the evaluation's), the measured profile and the four
    reference circles, all with their deviations magnified ``magnification`` times. On a
    partial arc (a gap over 10 degrees) the reference circles are drawn over the measured
    span only and the measured line is not closed across the gap.

    Parameters
    ----------
    evaluation : metro.report.report.CircleEvaluation
    ax : matplotlib Axes, optional
    magnification : float, optional
        Default: :func:`auto_magnification`.
    tolerance_um : float, optional
        Zone width; default the evaluation's ``tolerance_um``.

    Returns
    -------
    matplotlib Axes
    """
    ax = _axes(ax)
    prof = evaluation.profile
    base = prof.radius_mm
    tol = evaluation.tolerance_um if tolerance_um is None else tolerance_um
    grid = np.linspace(0, 2 * np.pi, 721)
    # a partial arc: the reference circles over the measured span only (off it, e.g. the
    # MCCI of a short arc runs far from the base circle and would set the magnification),
    # and the measured line not closed across the gap
    a_meas, e_meas = np.asarray(prof.angle_rad), np.asarray(prof.deviation_mm)
    gaps = np.diff(np.r_[a_meas, a_meas[0] + 2 * np.pi]) if len(a_meas) > 1 else \
        np.array([2 * np.pi])
    k = int(np.argmax(gaps))
    partial = bool(gaps[k] > np.radians(10.0))
    if partial:
        start = (k + 1) % len(a_meas)
        span = np.linspace(0.0, 2 * np.pi - gaps[k], 721) + a_meas[start]
        a_meas, e_meas = np.roll(a_meas, -start), np.roll(e_meas, -start)
    else:
        span = grid
        a_meas, e_meas = np.r_[a_meas, a_meas[:1]], np.r_[e_meas, e_meas[:1]]
    refs = {m: reference_circle_deviation_mm(fit.center_mm, fit.radius_mm, span,
                                             origin_mm=prof.center_mm, base_radius_mm=base)
            for m, fit in evaluation.circles.available().items()}
    biggest = max(float(np.max(np.abs(prof.deviation_mm))),
                  max(float(np.nanmax(np.abs(v), initial=0.0)) for v in refs.values()),
                  (tol or 0.0) * 1e-3 / 2)
    mag = auto_magnification(biggest, base) if magnification is None else float(magnification)
    if not mag > 0:
        raise InputError(f"magnification: expected a positive number, got {magnification}")

    def xy(angle: np.ndarray, dev_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        r = base + mag * dev_mm
        return r * np.cos(angle), r * np.sin(angle)

    ax.plot(*xy(grid, np.zeros_like(grid)), color="0.4", lw=0.8, ls="--",
            label=f"{prof.reference} circle R {base:.4f} mm")
    if tol:
        outer = xy(grid, np.full_like(grid, tol * 1e-3 / 2))
        inner = xy(grid, np.full_like(grid, -tol * 1e-3 / 2))
        ax.fill(np.r_[outer[0], inner[0][::-1]], np.r_[outer[1], inner[1][::-1]],
                color="tab:green", alpha=0.12, lw=0, label=f"tolerance zone {tol:g} µm")
    for m, dev in refs.items():
        ax.plot(*xy(span, dev), color=_COLOURS[m], lw=0.9, label=m.upper())
    ax.plot(*xy(a_meas, e_meas), color="k", lw=1.0, marker=".", ms=2, label="measured")
    ax.set_aspect("equal")
    ax.set_xlabel("x about the centre [mm]")
    ax.set_ylabel("y about the centre [mm]")
    ax.set_title(f"{evaluation.label}: radial deviation magnified ×{mag:g}")
    ax.legend(loc="center", fontsize=7)  # the centre of a magnified plot is empty
    return ax


def plot_quadrant(evaluation: Any, quadrant: int, *, ax: Any = None) -> Any:
    """Deviation over the angle in one quadrant (1..4), µm, with the tolerance limits.

    The thesis's quadrant details (figures 5.13-5.16), unmagnified, on linear axes.
    """
    if quadrant not in (1, 2, 3, 4):
        raise InputError(f"quadrant: expected one of 1, 2, 3, 4, got {quadrant!r}")
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 3.2))
    prof = evaluation.profile
    deg = np.degrees(prof.angle_rad)
    lo, hi = 90.0 * (quadrant - 1), 90.0 * quadrant
    sel = (deg >= lo) & (deg < hi)
    ax.plot(deg[sel], prof.deviation_mm[sel] * 1e3, color="k", lw=1.0, marker=".", ms=2,
            label="measured")
    ax.axhline(0.0, color="0.4", lw=0.8, ls="--", label=f"{prof.reference} circle")
    if evaluation.tolerance_um:
        for s in (-1, 1):
            ax.axhline(s * evaluation.tolerance_um / 2, color="tab:green", lw=0.8,
                       label="tolerance zone" if s > 0 else None)
    ax.set_xlim(lo, hi)
    ax.set_xlabel("angle [°]")
    ax.set_ylabel("deviation [µm]")
    ax.set_title(f"{evaluation.label}: quadrant {['I', 'II', 'III', 'IV'][quadrant - 1]}")
    ax.legend(loc="best", fontsize=7)
    return ax


def plot_harmonics(evaluation: Any, *, ax: Any = None) -> Any:
    """Bar chart of the harmonic amplitudes (µm) over UPR."""
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 3.2))
    h = evaluation.harmonics
    ax.bar(h.upr, h.amplitude_um, width=0.8, color="tab:blue")
    ax.set_xlabel("harmonic [UPR]")
    ax.set_ylabel("amplitude [µm]")
    ax.set_title(f"{evaluation.label}: harmonics of the deviation from the LSCI")
    if h.upr.size == 0:  # an arc too short to determine any harmonic
        ax.set_xlim(0.3, 1.7)
        ax.text(0.5, 0.5, f"no harmonic determinable on {h.coverage_deg:.0f} degrees of arc",
                transform=ax.transAxes, ha="center", va="center")
        return ax
    ax.set_xlim(0.3, h.upr.max() + 0.7)
    return ax


def plot_corner(result: Any, points_mm: Any, *, ax: Any = None, label: str = "corner") -> Any:
    """A measured corner: contour points, fitted legs, vertex, bisector and the inscribed
    circle (diameter ``result.inscribed_diameter_mm``) where it stops.

    ``result`` is a :class:`metro.fit.corner.CornerResult`; drawn true to scale (equal aspect)
    over the leg length around the vertex.
    """
    ax = _axes(ax)
    v = np.asarray(result.vertex_mm, dtype=float)
    pts = np.asarray(points_mm, dtype=float)
    reach = float(result.leg_length_mm)
    near = np.linalg.norm(pts - v, axis=1) <= reach
    ax.plot(pts[near, 0], pts[near, 1], ".", color="k", ms=2, label="measured")
    for k, leg in enumerate(result.legs, start=1):
        d = np.array([np.cos(np.radians(leg.direction_deg)), np.sin(np.radians(leg.direction_deg))])
        seg = v + np.outer([0.0, reach], d)
        ax.plot(seg[:, 0], seg[:, 1], color="tab:blue", lw=0.9, label="fitted legs" if k == 1
                else None)
    ideal = v if result.nominal_vertex_mm is None else np.asarray(result.nominal_vertex_mm)
    b = np.asarray(result.bisector, dtype=float)
    bis = ideal + np.outer([0.0, 0.6 * reach], b)
    ax.plot(bis[:, 0], bis[:, 1], color="0.5", lw=0.8, ls="--", label="bisector")
    ax.plot(*v, "o", color="tab:blue", ms=4, label="fitted vertex")
    if result.nominal_vertex_mm is not None:
        ax.plot(*ideal, "x", color="tab:red", ms=6, label="nominal vertex")
    cross = np.asarray(result.bisector_crossing_mm, dtype=float)
    ax.plot(*cross, "s", color="tab:orange", ms=4,
            label=f"contour on bisector ({result.bisector_deviation_um:+.1f} µm)")
    r = result.inscribed_diameter_mm / 2
    half = np.radians(result.angle_deg) / 2
    centre = ideal + b * (r / np.sin(half) + result.inscribed_d4_deviation_um * 1e-3)
    t = np.linspace(0, 2 * np.pi, 181)
    ax.plot(centre[0] + r * np.cos(t), centre[1] + r * np.sin(t), color="tab:green", lw=0.9,
            label=f"D{result.inscribed_diameter_mm:g} circle "
                  f"({result.inscribed_d4_deviation_um:+.1f} µm)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"{label}: angle {result.angle_deg:.2f}°, rounding "
                 f"{result.rounding_radius_mm:.3f} mm")
    ax.legend(loc="best", fontsize=7)
    return ax
