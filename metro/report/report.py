"""Evaluate a measured circle end to end: the features of a report (circles, corners).

:func:`evaluate_circle` runs the chain a metrologist expects on the points of one
circle: optional Gaussian filter (UPR) or evaluation on a resampled smoothing spline,
the four ISO 12181-2 reference circles with their RON values, the comparison with a
nominal circle (diameter error, centre offset, deviation profile, quadrants), harmonics
1..50 UPR and ballbar-style diagnostics, and the tolerance checks. By default the
evaluation is on the measured points themselves, unfiltered, as an ISO evaluation is.

Tolerance (``tolerance_um = t``, a zone width as in ISO 1101): the roundness check is
MZCI RONt <= t; with a nominal circle, the profile check also needs every point within
the zone of width t centred on the nominal circle (|deviation| <= t / 2).

:func:`measure_corners` measures corners as report features. The JSON document and the
Markdown text are written by :mod:`metro.report.document`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from metro.errors import InputError
from metro.evaluate.diagnose import DIRECTIONS, Diagnosis, diagnose
from metro.evaluate.harmonics import Harmonics, measured_harmonics
from metro.evaluate.roundness import (
    NominalCircle,
    NominalComparison,
    Quadrant,
    RadialProfile,
    compare_nominal,
    quadrant_stats,
    radial_profile,
)
from metro.fit.circle import ReferenceCircles, as_points_2d, reference_circles

__all__ = ["EVALUATE_ON", "Check", "CircleEvaluation", "CornerFeature", "evaluate_circle",
           "measure_corners"]

EVALUATE_ON = ("points", "spline")


@dataclass(frozen=True, kw_only=True)
class Check:
    """One tolerance check: ``value_um`` against ``limit_um``."""

    name: str
    value_um: float
    limit_um: float
    ok: bool
    rule: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"name": self.name, "value_um": self.value_um, "limit_um": self.limit_um,
                "ok": self.ok, "rule": self.rule}


@dataclass(frozen=True, kw_only=True, eq=False)
class CircleEvaluation:
    """Everything known about one measured circle (see :func:`evaluate_circle`)."""

    circles: ReferenceCircles
    profile: RadialProfile
    lsci_profile: RadialProfile
    quadrants: list[Quadrant]
    harmonics: Harmonics
    diagnosis: list[Diagnosis]
    nominal: NominalCircle | None = None
    comparison: NominalComparison | None = None
    evaluated_on: str = "points"
    filter_upr: int | None = None
    tolerance_um: float | None = None
    checks: list[Check] = field(default_factory=list)
    n_points: int = 0
    n_points_measured: int = 0
    direction: str | None = None
    feed_mm_min: float | None = None
    label: str = "circle 1"
    spline: dict[str, Any] | None = None

    @property
    def ok(self) -> bool:
        """True when every tolerance check passes (and when there are none)."""
        return all(c.ok for c in self.checks)

    @property
    def evaluation_text(self) -> str:
        """One line saying what was evaluated (points or spline, filter or none)."""
        what = ("the measured points" if self.evaluated_on == "points"
                else "a smoothing spline resampled from the measured points")
        filt = (f"Gaussian filter {self.filter_upr} UPR (ISO 16610-21 weighting)"
                if self.filter_upr else "no filter")
        return (f"evaluated on {what} ({self.n_points} points), {filt}; diagnostics on the "
                f"measured points")

    def to_dict(self) -> dict[str, Any]:
        """The feature entry of the JSON contract (``kind: "circle"``)."""
        c = self.circles.to_dict()
        out: dict[str, Any] = {"kind": "circle", "label": self.label}
        out.update(c)
        out.update(
            diameter_error_um=None if self.comparison is None
            else self.comparison.diameter_error_um,
            center_offset_um=None if self.comparison is None
            else self.comparison.center_offset_um,
            nominal=None if self.nominal is None else self.nominal.to_dict(),
            quadrants=[q.to_dict() for q in self.quadrants],
            quadrant_reference=self.profile.reference,
            profile={"reference": self.profile.reference,
                     "center_mm": self.profile.center_mm.tolist(),
                     "radius_mm": float(self.profile.radius_mm),
                     "angle_deg": np.degrees(self.profile.angle_rad).tolist(),
                     "deviation_um": (self.profile.deviation_mm * 1e3).tolist()},
            harmonics=self.harmonics.to_list(),
            harmonics_reference="lsci",
            diagnosis=[d.to_dict() for d in self.diagnosis],
            evaluation={"on": self.evaluated_on, "filter_upr": self.filter_upr,
                        "n_points": self.n_points, "n_points_measured": self.n_points_measured,
                        "text": self.evaluation_text, "direction": self.direction,
                        "feed_mm_min": self.feed_mm_min, "spline": self.spline},
            tolerance_um=self.tolerance_um,
            checks=[k.to_dict() for k in self.checks],
            ok=self.ok,
        )
        return out

    def plot(self, ax: Any = None) -> Any:
        """The magnified polar deviation plot (see
        :func:`metro.report.plots.plot_polar_deviation`)."""
        from metro.report.plots import plot_polar_deviation

        return plot_polar_deviation(self, ax=ax)


def _spline_points(pts: np.ndarray, step_mm: float) -> tuple[np.ndarray, dict[str, Any]]:
    from metro.points.spline import fit_contour

    contour = fit_contour(pts, closed=True)
    return np.asarray(contour.resample(step_mm=step_mm), dtype=float), contour.to_dict()


def evaluate_circle(points: ArrayLike, *, nominal: NominalCircle | None = None,
                    filter_upr: int | None = None, on: str = "points",
                    tolerance_um: float | None = None, direction: str | None = None,
                    feed_mm_min: float | None = None, label: str = "circle 1",
                    spline_points: ArrayLike | None = None,
                    spline_step_mm: float = 0.02,
                    reverse_points: ArrayLike | None = None) -> CircleEvaluation:
    """Evaluate the points of one measured circle.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Measured points in mm, any order.
    nominal : NominalCircle, optional
        The nominal circle (``parse_nominal("D44")`` or ``"D44@X,Y"``).
    filter_upr : {15, 50, 150, 500, 1500}, optional
        Gaussian low-pass filter applied to the profile (about the LSCI) before fitting.
    on : {"points", "spline"}
        Evaluate the measured points (default) or a smoothing spline resampled densely
        from them (:mod:`metro.points.spline`).
    tolerance_um : float, optional
        Zone width ``t`` in µm: roundness MZCI RONt <= t; with a nominal, also
        |deviation from nominal| <= t / 2.
    direction : {"ccw", "cw"}, optional
        Direction of cutting (for the lagging axis of a servo mismatch).
    feed_mm_min : float, optional
        Feed (for the lag difference ``dt = 2 a / v``).
    label : str
        Name of the feature in the report.
    spline_points : array_like, optional
        Already resampled spline points (used instead of calling :mod:`metro.points.spline`).
    spline_step_mm : float
        Arc-length step of the resampled spline (``on="spline"``), mm.
    reverse_points : array_like, optional
        The same circle cut in the opposite direction (needs ``direction``): separates
        servo mismatch from squareness (:func:`metro.evaluate.diagnose.diagnose_pair`).

    Returns
    -------
    CircleEvaluation

    Raises
    ------
    InputError
        Bad points or options.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    >>> r = 22.004 + 0.003 * np.cos(2 * t)
    >>> from metro.evaluate.roundness import parse_nominal
    >>> ev = evaluate_circle(np.c_[r * np.cos(t), r * np.sin(t)],
    ...                      nominal=parse_nominal("D44@0,0"), tolerance_um=20)
    >>> round(ev.comparison.diameter_error_um, 6), ev.ok
    (8.0, True)
    """
    if on not in EVALUATE_ON:
        raise InputError(f"on: expected one of {', '.join(EVALUATE_ON)}, got {on!r}")
    if direction is not None and direction not in DIRECTIONS:
        raise InputError(f"direction: expected one of {', '.join(DIRECTIONS)}, got {direction!r}")
    if tolerance_um is not None and not (np.isfinite(tolerance_um) and tolerance_um > 0):
        raise InputError(f"tolerance: expected a positive number of µm, got {tolerance_um}")
    measured = as_points_2d(points, min_points=4)
    pts = measured
    spline_info: dict[str, Any] | None = None
    if on == "spline":
        if spline_points is None:
            spline_points, spline_info = _spline_points(measured, spline_step_mm)
            spline_info["step_mm"] = spline_step_mm
        pts = as_points_2d(spline_points, name="spline points", min_points=4)
    if filter_upr is not None:
        from metro.evaluate.filter import gaussian_filter_profile
        from metro.fit.lsq import fit_lsci

        first = fit_lsci(pts)
        prof0 = radial_profile(pts, center_mm=first.center_mm, radius_mm=first.radius_mm)
        if prof0.coverage_deg < 350.0:
            raise InputError(
                f"filter: the Gaussian UPR filter needs a closed profile, but the points cover "
                f"only {prof0.coverage_deg:.0f} degrees (largest gap over 10 degrees); "
                f"evaluate without --filter")
        smooth = gaussian_filter_profile(prof0.angle_rad, prof0.deviation_mm, upr=filter_upr)
        pts = RadialProfile(angle_rad=prof0.angle_rad, deviation_mm=smooth,
                            center_mm=prof0.center_mm, radius_mm=prof0.radius_mm,
                            reference="lsci", order=prof0.order).points_mm()
    circles = reference_circles(pts)
    lsci = circles.lsci
    lsci_prof = radial_profile(pts, center_mm=lsci.center_mm, radius_mm=lsci.radius_mm,
                               reference="lsci")
    comparison = None
    offset = None
    if nominal is not None:
        comparison = compare_nominal(pts, nominal, lsci=lsci)
        profile = comparison.profile
        quads = comparison.quadrants
        if nominal.center_mm is not None:
            offset = comparison.center_offset_xy_um
    else:
        profile, quads = lsci_prof, quadrant_stats(lsci_prof)
    harm = measured_harmonics(lsci_prof.angle_rad, lsci_prof.deviation_mm, max_upr=50)
    # diagnostics always read the measured points: a filter or a spline would wash out
    # the steps and spikes they look for
    if pts is measured:
        diag_prof = lsci_prof
    else:
        from metro.fit.lsq import fit_lsci

        raw = fit_lsci(measured)
        diag_prof = radial_profile(measured, center_mm=raw.center_mm, radius_mm=raw.radius_mm)
    diag = diagnose(diag_prof, direction=direction, feed_mm_min=feed_mm_min,
                    center_offset_xy_um=offset)
    if reverse_points is not None:
        from metro.evaluate.diagnose import diagnose_pair
        from metro.fit.lsq import fit_lsci

        if direction is None:
            raise InputError("reverse points need the direction of the main points "
                             "(ccw or cw)")
        rev = as_points_2d(reverse_points, name="reverse points", min_points=4)
        rfit = fit_lsci(rev)
        rprof = radial_profile(rev, center_mm=rfit.center_mm, radius_mm=rfit.radius_mm)
        ccw, cw = (diag_prof, rprof) if direction == "ccw" else (rprof, diag_prof)
        diag = diag + diagnose_pair(ccw, cw)
    checks = []
    if tolerance_um is not None:
        checks.append(Check(name="roundness", value_um=circles.mzci.ront_um,
                            limit_um=float(tolerance_um),
                            ok=bool(circles.mzci.ront_um <= tolerance_um),
                            rule="MZCI RONt <= t (ISO 1101 roundness zone of width t)"))
        if comparison is not None:
            worst = float(np.max(np.abs(profile.deviation_mm)) * 1e3)
            checks.append(Check(name="profile", value_um=worst, limit_um=float(tolerance_um) / 2,
                                ok=bool(worst <= tolerance_um / 2),
                                rule="max abs(deviation from nominal) <= t / 2 "
                                     "(zone of width t centred on the nominal circle)"))
    return CircleEvaluation(
        circles=circles, profile=profile, lsci_profile=lsci_prof, quadrants=quads,
        harmonics=harm, diagnosis=diag, nominal=nominal, comparison=comparison,
        evaluated_on=on, filter_upr=filter_upr,
        tolerance_um=None if tolerance_um is None else float(tolerance_um), checks=checks,
        n_points=len(pts), n_points_measured=len(measured), direction=direction,
        feed_mm_min=feed_mm_min, label=label, spline=spline_info)


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerFeature:
    """A measured corner (:class:`metro.fit.corner.CornerResult`) as a report feature."""

    result: Any
    points_mm: np.ndarray
    label: str = "corner 1"

    @property
    def ok(self) -> bool:
        """Corners carry no tolerance check (always True)."""
        return True

    def to_dict(self) -> dict[str, Any]:
        """The corner's JSON entry (``kind: "corner"``, ``vertex_mm``, ...) with its label."""
        return {"label": self.label, **self.result.to_dict(), "ok": True}

    def plot(self, ax: Any = None) -> Any:
        """The corner plot (see :func:`metro.report.plots.plot_corner`)."""
        from metro.report.plots import plot_corner

        return plot_corner(self.result, self.points_mm, ax=ax, label=self.label)


def measure_corners(points: ArrayLike, specs: list[str] | tuple[str, ...], *,
                    source: str | None = None) -> list[CornerFeature]:
    """Measure the corners ``specs`` (``"X,Y[:inner|outer]"``, or ``"auto"``) of a contour.

    Uses :func:`metro.fit.corner.measure_corner`; ``"auto"`` finds the corner itself. The
    specs are all checked first; a corner its points cannot give is an
    :class:`~metro.errors.InputError` naming ``source`` (the points' file), when given.
    """
    from metro.fit.corner import measure_corner, parse_corner_spec

    pts = as_points_2d(points, min_points=3)
    nominal = [None if s.strip().lower() == "auto" else parse_corner_spec(s) for s in specs]
    out = []
    for i, corner in enumerate(nominal, start=1):
        try:
            result = measure_corner(pts, corner=corner)
        except InputError as exc:
            if source is None:
                raise
            raise InputError(f"{source}: corner {i}: {exc}") from None
        out.append(CornerFeature(result=result, points_mm=pts, label=f"corner {i}"))
    return out

