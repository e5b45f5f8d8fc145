"""Side by side: a measured part against a simulated (predicted) contour.

Steps (:func:`compare`):

1. **Align** the measured points to the predicted file's *reference* path (the
   programmed contour as the CNC commands it) by a rigid transform
   (:func:`metro.compare.align.align_rigid`, ``align="best-fit"``), or take both as given in
   machine coordinates (``align="nominal"``). Aligning to the reference, not to the
   simulated contour, is what a CMM does (the part is evaluated in the coordinate system
   of its nominal features); it keeps the errors to be compared out of the transform.
   With the best fit, the simulated contour is aligned to the reference the same way
   (``predicted_alignment``), so both are evaluated in the datum frame of their own fit.
   ``align_to="predicted"`` aligns the measured points to the simulated contour instead
   (and leaves the simulated contour as it is).
2. **Identify the features** from the reference path's segments (``segment`` column),
   on the cut samples only (the ``cut`` column: no rapid moves, no run-in; see
   :func:`cut_mask` for first-version files; the alignment leaves them out too):
   each segment's reference points are fitted by a straight line and by a circle
   (:func:`metro.fit.circle.fit_circle`); consecutive arcs with one centre and radius are one
   circle (kept when they cover at least 180 degrees), two consecutive lines meeting at
   30 to 150 degrees make a corner (not at a T-junction, where a lead-in joins an edge;
   see :func:`metro.compare.features.identify_features`), lines at least
   ``min_straight_mm`` long are straights.
   Or name them: ``circle:D44@X,Y`` (or ``circle:D44``: the identified circle of the
   nearest diameter) and ``corner:X,Y[:inner|outer]`` (:func:`parse_feature`).
3. **Evaluate** each feature twice with the same metro functions, exactly as a measured
   part is evaluated: the measured points near the feature's reference path (within
   ``band_mm``) and the simulated positions (x, y) of the feature's samples. Circles:
   LSCI radius error against the nominal radius, RONt about the LSCI and the MZCI
   (:mod:`metro.fit.circle`), the 2-lobe ellipse from the harmonics of the radial profile
   about the LSCI (:mod:`metro.evaluate.harmonics`, direction as :func:`metro.evaluate.diagnose.
   ellipse_axis_deg`). Corners: :func:`metro.fit.corner.measure_corner` about the nominal
   vertex (``corner_deviation_um`` is its bisector deviation). Straights: orthogonal
   least-squares line, straightness (peak to valley).

References
----------
ISO 12181-1/-2:2011 (roundness), ISO 12780 (straightness), thesis sections 4.6, 4.7,
5.4, 5.5.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.compare.align import Alignment, align_rigid, closest_on_polyline, gap_length_mm
from metro.compare.features import (
    MIN_FEATURE_POINTS,
    Feature,
    cut_mask,
    identify_features,
    named_features,
    parse_feature,
    rapid_segments,
)
from metro.errors import InputError
from metro.fit.circle import as_points_2d, fit_circle
from metro.io.predicted import PredictedContour

__all__ = ["ALIGN_TARGETS", "CircleEval", "Comparison", "CornerEval", "Feature",
           "FeatureComparison", "StraightEval", "compare", "cut_mask", "evaluate_circle",
           "evaluate_corner", "evaluate_straight", "identify_features", "parse_feature",
           "rapid_segments"]

ALIGN_TARGETS = ("reference", "predicted")


# ----------------------------------------------------------------------------- evaluation

@dataclass(frozen=True, kw_only=True, eq=False)
class CircleEval:
    """A circle evaluated as metro evaluates a measured one.

    ``radius_error_um`` = LSCI radius - nominal radius; ``ront_um`` (about the LSCI, the
    ISO 12181 default) and ``ront_mzci_um``; ``ellipse``: 2-UPR amplitude (µm) and the
    major axis direction (degrees, [0, 180)) of the radial profile about the LSCI.
    """

    radius_mm: float
    center_mm: NDArray[np.float64]
    radius_error_um: float
    ront_um: float
    ront_mzci_um: float
    ellipse_amplitude_um: float
    ellipse_major_axis_deg: float
    coverage_deg: float
    n_points: int
    angle_rad: NDArray[np.float64] = field(repr=False)
    deviation_mm: NDArray[np.float64] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (the issue's keys: ``radius_error_um``, ``ront_um``, ``ellipse``)."""
        return {"radius_error_um": self.radius_error_um, "ront_um": self.ront_um,
                "ront_lsci_um": self.ront_um, "ront_mzci_um": self.ront_mzci_um,
                "ellipse": {"major_axis_deg": self.ellipse_major_axis_deg,
                            "amplitude_um": self.ellipse_amplitude_um},
                "radius_mm": self.radius_mm, "center_mm": [float(v) for v in self.center_mm],
                "coverage_deg": self.coverage_deg, "n_points": self.n_points}


def evaluate_circle(points: ArrayLike, *, nominal_radius_mm: float) -> CircleEval:
    """Evaluate circle points: LSCI and MZCI RONt, radius error, 2-lobe ellipse.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    >>> r = 22.01 + 0.005 * np.cos(2 * (t - np.pi / 4))
    >>> e = evaluate_circle(np.c_[r * np.cos(t), r * np.sin(t)], nominal_radius_mm=22)
    >>> round(e.radius_error_um, 6), round(e.ellipse_amplitude_um, 6), \
round(e.ellipse_major_axis_deg, 6)
    (10.0, 5.0, 45.0)
    """
    from metro.evaluate.diagnose import ellipse_axis_deg
    from metro.evaluate.harmonics import measured_harmonics
    from metro.evaluate.roundness import radial_profile

    p = as_points_2d(points, min_points=MIN_FEATURE_POINTS)
    lsci = fit_circle(p, method="lsci")
    mzci = fit_circle(p, method="mzci")
    prof = radial_profile(p, center_mm=lsci.center_mm, radius_mm=lsci.radius_mm)
    h = measured_harmonics(prof.angle_rad, prof.deviation_mm, max_upr=50)
    return CircleEval(radius_mm=float(lsci.radius_mm), center_mm=lsci.center_mm,
                      radius_error_um=float((lsci.radius_mm - nominal_radius_mm) * 1e3),
                      ront_um=float(lsci.ront_um), ront_mzci_um=float(mzci.ront_um),
                      ellipse_amplitude_um=h.amplitude(2),
                      ellipse_major_axis_deg=ellipse_axis_deg(h),
                      coverage_deg=prof.coverage_deg, n_points=len(p),
                      angle_rad=prof.angle_rad, deviation_mm=prof.deviation_mm)


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerEval:
    """A corner evaluated with :func:`metro.fit.corner.measure_corner` about the nominal vertex."""

    corner_deviation_um: float
    inscribed_d4_deviation_um: float
    rounding_radius_mm: float
    angle_deg: float
    overshoot_um: float
    undercut_um: float
    n_points: int
    points_mm: NDArray[np.float64] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``corner_deviation_um``: the bisector deviation, + into the wedge)."""
        return {"corner_deviation_um": self.corner_deviation_um,
                "inscribed_d4_deviation_um": self.inscribed_d4_deviation_um,
                "rounding_radius_mm": self.rounding_radius_mm, "angle_deg": self.angle_deg,
                "overshoot_um": self.overshoot_um, "undercut_um": self.undercut_um,
                "n_points": self.n_points}


def evaluate_corner(points: ArrayLike, *, vertex_mm: ArrayLike, leg_length_mm: float = 10.0,
                    exclude_mm: float = 3.0, kind: str | None = None) -> CornerEval:
    """Evaluate corner points with :func:`metro.fit.corner.measure_corner`."""
    from metro.fit.corner import measure_corner

    p = as_points_2d(points, min_points=MIN_FEATURE_POINTS)
    c = measure_corner(p, corner=np.asarray(vertex_mm, dtype=float), kind=kind,
                       exclude_mm=exclude_mm, leg_length_mm=leg_length_mm)
    return CornerEval(corner_deviation_um=float(c.bisector_deviation_um),
                      inscribed_d4_deviation_um=float(c.inscribed_d4_deviation_um),
                      rounding_radius_mm=float(c.rounding_radius_mm), angle_deg=c.angle_deg,
                      overshoot_um=max(leg.overshoot_um for leg in c.legs),
                      undercut_um=max(leg.undercut_um for leg in c.legs), n_points=len(p),
                      points_mm=p)


@dataclass(frozen=True, kw_only=True, eq=False)
class StraightEval:
    """A straight: orthogonal least-squares line, straightness (peak to valley) and RMS."""

    straightness_um: float
    rms_um: float
    angle_deg: float
    n_points: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"straightness_um": self.straightness_um, "rms_um": self.rms_um,
                "angle_deg": self.angle_deg, "n_points": self.n_points}


def evaluate_straight(points: ArrayLike) -> StraightEval:
    """Evaluate straight points (plain orthogonal least squares,
    :func:`metro.fit.line.fit_line`)."""
    from metro.fit.line import fit_line

    p = as_points_2d(points, min_points=MIN_FEATURE_POINTS)
    line = fit_line(p, robust=False)
    res = line.residuals_mm(p)
    return StraightEval(straightness_um=float((res.max() - res.min()) * 1e3),
                        rms_um=float(np.sqrt(np.mean(res * res)) * 1e3),
                        angle_deg=float(np.mod(line.angle_deg, 180.0)), n_points=len(p))


# ----------------------------------------------------------------------------- comparison

_HEADLINE = {"circle": ("radius_error_um", "ront_um", "ront_mzci_um"),
             "corner": ("corner_deviation_um", "inscribed_d4_deviation_um", "overshoot_um"),
             "straight": ("straightness_um",)}


@dataclass(frozen=True, kw_only=True, eq=False)
class FeatureComparison:
    """One feature, measured and predicted side by side (``measured`` is None when the
    measured cloud has too few points on it; ``note`` says why)."""

    feature: Feature
    measured: CircleEval | CornerEval | StraightEval | None
    predicted: CircleEval | CornerEval | StraightEval | None
    note: str = ""

    def difference(self) -> dict[str, float]:
        """Measured minus predicted for the headline numbers (µm; the ellipse too)."""
        if self.measured is None or self.predicted is None:
            return {}
        m, p = self.measured.to_dict(), self.predicted.to_dict()
        out = {k: m[k] - p[k] for k in _HEADLINE[self.feature.kind]}
        if self.feature.kind == "circle":
            out["ellipse_amplitude_um"] = (m["ellipse"]["amplitude_um"]
                                           - p["ellipse"]["amplitude_um"])
            d = m["ellipse"]["major_axis_deg"] - p["ellipse"]["major_axis_deg"]
            out["ellipse_major_axis_deg"] = float((d + 90.0) % 180.0 - 90.0)
        return out

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict: ``kind``, ``name``, ``nominal``, ``measured``, ``predicted``, ..."""
        return {"kind": self.feature.kind, "name": self.feature.name,
                "named": self.feature.named, "segments": list(self.feature.segments),
                "nominal": self.feature.nominal_dict(),
                "measured": None if self.measured is None else self.measured.to_dict(),
                "predicted": None if self.predicted is None else self.predicted.to_dict(),
                "difference": self.difference(), "note": self.note}


@dataclass(frozen=True, kw_only=True, eq=False)
class Comparison:
    """The result of :func:`compare`: alignment and per-feature comparisons."""

    alignment: Alignment
    features: list[FeatureComparison]
    measured_mm: NDArray[np.float64] = field(repr=False)
    predicted: PredictedContour = field(repr=False)
    band_mm: float = 0.5
    gap_mm: float | None = None
    predicted_alignment: Alignment | None = None
    predicted_mm: NDArray[np.float64] | None = field(default=None, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict: ``alignment`` (of the measured points), ``predicted_alignment``
        (of the simulated contour to the same reference; null unless best-fit to the
        reference), ``predicted`` summary, ``features``."""
        pa = self.predicted_alignment
        return {"alignment": self.alignment.to_dict(),
                "predicted_alignment": None if pa is None else pa.to_dict(),
                "predicted": self.predicted.to_dict(),
                "rapid_segments": rapid_segments(self.predicted),
                "band_mm": self.band_mm, "features": [f.to_dict() for f in self.features]}

    def plot(self, ax: Any = None) -> Any:
        """Overlay plot (:func:`metro.report.compare_plots.plot_compare_overlay`)."""
        from metro.report.compare_plots import plot_compare_overlay

        return plot_compare_overlay(self, ax=ax)


def feature_points(feature: Feature, pred: PredictedContour, measured_mm: NDArray,
                   *, band_mm: float, positions_mm: NDArray | None = None
                   ) -> tuple[NDArray, NDArray]:
    """(measured points, predicted positions) of a feature: the measured points within
    ``band_mm`` of the feature's reference path (and, for a corner, of its vertex's leg
    window), and the simulated (x, y) of the feature's samples (from ``positions_mm``,
    the aligned positions, when given)."""
    ref = pred.reference_mm()[feature.rows]
    pos = (pred.position_mm() if positions_mm is None else positions_mm)[feature.rows]
    if len(np.unique(ref, axis=0)) < 2:
        return measured_mm[:0], pos
    if feature.kind == "circle":
        d = np.abs(np.linalg.norm(measured_mm - feature.center_mm, axis=1) - feature.radius_mm)
        return measured_mm[d <= band_mm], pos
    d = np.abs(closest_on_polyline(measured_mm, ref, max_segment_mm=gap_length_mm(ref)
                                   ).distance_mm)
    sel = d <= band_mm
    if feature.kind == "corner":
        sel &= np.linalg.norm(measured_mm - feature.vertex_mm, axis=1) <= feature.leg_length_mm
    else:
        u = feature.end_mm - feature.start_mm
        s = (measured_mm - feature.start_mm) @ u / (u @ u)
        sel &= (s >= 0) & (s <= 1)
    return measured_mm[sel], pos


def _evaluate(feature: Feature, pts: NDArray) -> Any:
    if feature.kind == "circle":
        return evaluate_circle(pts, nominal_radius_mm=feature.radius_mm)
    if feature.kind == "corner":
        return evaluate_corner(pts, vertex_mm=feature.vertex_mm,
                               leg_length_mm=feature.leg_length_mm,
                               exclude_mm=feature.exclude_mm, kind=feature.corner_kind)
    return evaluate_straight(pts)


def _try_evaluate(feature: Feature, pts: NDArray, which: str, notes: list[str]) -> Any:
    from metro.errors import ComputationError

    try:
        return _evaluate(feature, pts)
    except (InputError, ComputationError) as exc:
        notes.append(f"{which}: {exc}")
        return None


def _check_in_order(predicted: PredictedContour) -> None:
    """Refuse a path whose time goes back or whose segment index goes back or leaps (a
    damaged file: a simulated run has neither); the sample is counted from 1."""
    from metro.io.predicted import MAX_SEGMENT_STEP

    dt = np.diff(predicted.t_s)
    dseg = np.diff(predicted.segment)
    checks = ((dt < 0, "t goes back"), (dseg < 0, "segment goes back"),
              (dseg > MAX_SEGMENT_STEP, f"segment leaps by more than {MAX_SEGMENT_STEP}"))
    for bad, what in checks:
        if bad.any():
            k = int(np.argmax(bad)) + 1
            raise InputError(f"{predicted.source}: sample {k + 1}: {what} (t "
                             f"{predicted.t_s[k - 1]:g} -> {predicted.t_s[k]:g} s, segment "
                             f"{predicted.segment[k - 1]} -> {predicted.segment[k]}); expected "
                             "a simulated run in order")
    if len(predicted) and predicted.segment[0] > MAX_SEGMENT_STEP:
        raise InputError(f"{predicted.source}: sample 1: segment {predicted.segment[0]} at the "
                         f"start; expected at most {MAX_SEGMENT_STEP}")


def compare(measured: ArrayLike, predicted: PredictedContour, *, align: str = "best-fit",
            align_to: str = "reference", features: list[str] | None = None,
            band_mm: float = 0.5, leg_length_mm: float = 10.0, exclude_mm: float = 3.0
            ) -> Comparison:
    """Compare a measured point cloud with a predicted contour, feature by feature.

    Parameters
    ----------
    measured : array_like, shape (N, 2)
        Measured points, mm.
    predicted : PredictedContour
        From :func:`metro.io.predicted.read_predicted_csv`.
    align : {"best-fit", "nominal"}
        Rigid best fit, or none (both in machine coordinates).
    align_to : {"reference", "predicted"}
        Align to the programmed reference path (default) or to the simulated contour.
    features : list of str, optional
        ``circle:D44[@X,Y]`` / ``corner:X,Y[:inner|outer]`` specs; default: identified from
        the predicted path's segments.
    band_mm : float
        Measured points farther than this from a feature's reference path are not its.
    leg_length_mm, exclude_mm : float
        Corner leg window of named corners (see :func:`metro.fit.corner.measure_corner`).

    Returns
    -------
    Comparison

    Raises
    ------
    InputError
        Bad options, a named feature the path does not have, no feature at all, or no
        feature with measured points on it.
    """
    if align_to not in ALIGN_TARGETS:
        raise InputError(f"--align-to: expected one of {', '.join(ALIGN_TARGETS)}, "
                         f"got {align_to!r}")
    if not band_mm > 0:
        raise InputError(f"--band: expected a positive number of mm, got {band_mm}")
    meas = as_points_2d(measured, name="measured points")
    if not isinstance(predicted, PredictedContour):
        raise InputError(f"predicted: expected a PredictedContour, got "
                         f"{type(predicted).__name__}")
    _check_in_order(predicted)
    cut = cut_mask(predicted)
    if not np.any(cut):
        raise InputError(f"{predicted.source}: no sample is cut (every segment is a rapid "
                         "move or has the beam off)")
    target = (predicted.reference_mm() if align_to == "reference"
              else predicted.position_mm())[cut]
    gap = gap_length_mm(predicted.reference_mm()[cut])
    alignment = align_rigid(meas, target, method=align, target=align_to, max_segment_mm=gap)
    aligned = alignment.apply(meas)
    positions = predicted.position_mm()
    pred_alignment = None
    if align == "best-fit" and align_to == "reference":
        # the simulated part is evaluated as a measured one would be: in the datum frame
        # of its own best fit to the nominal path
        pred_alignment = align_rigid(positions[cut], target, method=align,
                                     target="reference", max_segment_mm=gap)
        positions = pred_alignment.apply(positions)
    auto = identify_features(predicted, leg_length_mm=leg_length_mm, exclude_mm=exclude_mm)
    if features:
        feats = named_features(predicted, [parse_feature(f) for f in features],
                                band_mm=band_mm, auto=auto, leg_length_mm=leg_length_mm,
                                exclude_mm=exclude_mm)
    else:
        feats = auto
    if not feats:
        raise InputError(f"{predicted.source}: no circle, corner or straight found on the "
                         "predicted path; name one with --feature")
    out = []
    for f in feats:
        m_pts, p_pts = feature_points(f, predicted, aligned, band_mm=band_mm,
                                      positions_mm=positions)
        notes = []
        pe = _try_evaluate(f, p_pts, "predicted", notes)
        if len(m_pts) < MIN_FEATURE_POINTS:
            notes.append(f"{len(m_pts)} measured points within {band_mm:g} mm (need "
                         f"{MIN_FEATURE_POINTS}): not measured")
            me = None
        else:
            me = _try_evaluate(f, m_pts, "measured", notes)
        out.append(FeatureComparison(feature=f, measured=me, predicted=pe,
                                     note="; ".join(notes)))
    if all(fc.measured is None for fc in out):
        raise InputError(f"no feature of {predicted.source} has {MIN_FEATURE_POINTS} or more "
                         f"measured points within {band_mm:g} mm after the {align} alignment "
                         f"(RMS {alignment.rms_um:.4g} µm): is it the same part?")
    return Comparison(alignment=alignment, features=out, measured_mm=aligned,
                      predicted=predicted, band_mm=float(band_mm), gap_mm=gap,
                      predicted_alignment=pred_alignment, predicted_mm=positions)
