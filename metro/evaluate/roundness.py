"""Roundness of a measured circle: radial profile, RON values, quadrants, nominal circle.

The radial profile is the deviation ``|p - c| - R`` of each point from a reference
circle (centre ``c``, radius ``R``) as a function of the polar angle about ``c``,
sorted by angle. Compared with a nominal circle (``D44`` with the centre fitted, or
``D44@X,Y`` in part coordinates) it gives the diameter error, the centre offset and the
thesis's per-quadrant details (quadrant I from 0 to 90 degrees, counter-clockwise).

References
----------
ISO 12181-1:2011, 3.2 (RONt, RONp, RONv, RONq). Thesis, section 5.4 (figures 5.12-5.16:
the diameter-44 circle compared with the nominal circle, per quadrant).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError
from metro.fit.circle import CircleFit, as_points_2d

__all__ = ["NominalCircle", "NominalComparison", "Quadrant", "RadialProfile", "RoundnessValues",
           "compare_nominal", "parse_nominal", "quadrant_stats", "radial_profile",
           "roundness_values"]


@dataclass(frozen=True, kw_only=True)
class RoundnessValues:
    """ISO 12181-1 roundness parameters of a deviation profile, µm."""

    ront_um: float
    ronp_um: float
    ronv_um: float
    ronq_um: float

    def to_dict(self) -> dict[str, float]:
        """JSON-safe dict."""
        return {"ront_um": self.ront_um, "ronp_um": self.ronp_um, "ronv_um": self.ronv_um,
                "ronq_um": self.ronq_um}


def roundness_values(deviation_mm: ArrayLike) -> RoundnessValues:
    """RONt (peak to valley), RONp (peak), RONv (valley depth, positive), RONq (RMS).

    Parameters
    ----------
    deviation_mm : array_like, shape (N,)
        Radial deviations from the reference circle, mm.

    Examples
    --------
    >>> roundness_values([0.001, -0.002, 0.0]).ront_um
    3.0
    """
    e = np.asarray(deviation_mm, dtype=float).ravel()
    if e.size == 0 or not np.all(np.isfinite(e)):
        raise InputError("deviation_mm: expected a non-empty array of finite values")
    return RoundnessValues(ront_um=float((e.max() - e.min()) * 1e3),
                           ronp_um=float(e.max() * 1e3), ronv_um=float(-e.min() * 1e3),
                           ronq_um=float(np.sqrt(np.mean(e * e)) * 1e3))


@dataclass(frozen=True, kw_only=True, eq=False)
class RadialProfile:
    """Radial deviation from a circle over the polar angle, sorted by angle.

    Attributes
    ----------
    angle_rad : ndarray, shape (N,)
        Polar angle about ``center_mm`` in [0, 2 pi), ascending.
    deviation_mm : ndarray, shape (N,)
        ``|p - center| - radius`` at each angle, mm.
    center_mm : ndarray, shape (2,)
    radius_mm : float
        Radius of the reference circle.
    reference : str
        What the circle is (``"lsci"``, ``"nominal"``, ``"nominal, centre fitted"``).
    order : ndarray of int
        Index of each profile sample in the input points.
    """

    angle_rad: NDArray[np.float64]
    deviation_mm: NDArray[np.float64]
    center_mm: NDArray[np.float64]
    radius_mm: float
    reference: str
    order: NDArray[np.int64]

    @property
    def coverage_deg(self) -> float:
        """Angular span covered: 360 minus the largest gap between neighbours, degrees."""
        a = self.angle_rad
        gap = np.max(np.diff(np.r_[a, a[0] + 2 * np.pi])) if len(a) > 1 else 2 * np.pi
        return float(np.degrees(2 * np.pi - gap))

    def points_mm(self) -> NDArray[np.float64]:
        """The profile as points again (centre + (radius + deviation) * direction)."""
        r = self.radius_mm + self.deviation_mm
        return np.c_[self.center_mm[0] + r * np.cos(self.angle_rad),
                     self.center_mm[1] + r * np.sin(self.angle_rad)]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict with angles in degrees and deviations in µm."""
        return {"reference": self.reference, "center_mm": self.center_mm.tolist(),
                "radius_mm": float(self.radius_mm),
                "angle_deg": np.degrees(self.angle_rad).tolist(),
                "deviation_um": (self.deviation_mm * 1e3).tolist()}


def radial_profile(points: ArrayLike, *, center_mm: ArrayLike, radius_mm: float,
                   reference: str = "lsci") -> RadialProfile:
    """Radial deviation of ``points`` from the circle (``center_mm``, ``radius_mm``).

    Examples
    --------
    >>> prof = radial_profile([[0, 1.001], [-1, 0], [0, -1], [1, 0]], center_mm=[0, 0],
    ...                       radius_mm=1.0)
    >>> np.round(prof.deviation_mm * 1e3, 6).tolist()
    [0.0, 1.0, 0.0, 0.0]
    """
    pts = as_points_2d(points, min_points=1)
    c = np.asarray(center_mm, dtype=float).reshape(2)
    dx, dy = pts[:, 0] - c[0], pts[:, 1] - c[1]
    ang = np.mod(np.arctan2(dy, dx), 2 * np.pi)
    ang[ang >= 2 * np.pi] = 0.0  # mod of a tiny negative angle rounds to 2 pi
    order = np.argsort(ang, kind="stable")
    return RadialProfile(angle_rad=ang[order], deviation_mm=(np.hypot(dx, dy) - radius_mm)[order],
                         center_mm=c, radius_mm=float(radius_mm), reference=reference,
                         order=order.astype(np.int64))


@dataclass(frozen=True, kw_only=True)
class Quadrant:
    """Deviation statistics of one quadrant (I: 0-90 degrees, ..., IV: 270-360), µm."""

    index: int
    start_deg: float
    end_deg: float
    n_points: int
    max_um: float | None
    min_um: float | None
    mean_um: float | None
    rms_um: float | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``max_um``, ``min_um``, ... are null for an empty quadrant)."""
        return {"quadrant": ["I", "II", "III", "IV"][self.index - 1],
                "start_deg": self.start_deg, "end_deg": self.end_deg, "n_points": self.n_points,
                "max_um": self.max_um, "min_um": self.min_um, "mean_um": self.mean_um,
                "rms_um": self.rms_um}


def quadrant_stats(profile: RadialProfile) -> list[Quadrant]:
    """Per-quadrant max, min, mean and RMS of the deviation (four entries, I to IV)."""
    out = []
    q = np.minimum((profile.angle_rad // (np.pi / 2)).astype(int), 3)
    for k in range(4):
        e = profile.deviation_mm[q == k] * 1e3
        stats = (float(e.max()), float(e.min()), float(e.mean()), float(np.sqrt(np.mean(e * e)))) \
            if e.size else (None, None, None, None)
        out.append(Quadrant(index=k + 1, start_deg=90.0 * k, end_deg=90.0 * (k + 1),
                            n_points=int(e.size), max_um=stats[0], min_um=stats[1],
                            mean_um=stats[2], rms_um=stats[3]))
    return out


# ----------------------------------------------------------------------------- nominal

_NOMINAL = re.compile(
    r"^\s*[DdØø]?\s*(?P<d>[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*"
    r"(?:@\s*(?P<x>[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*,\s*"
    r"(?P<y>[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?))?\s*$")


@dataclass(frozen=True, kw_only=True, eq=False)
class NominalCircle:
    """A nominal circle: diameter in mm and, optionally, its centre in part coordinates."""

    diameter_mm: float
    center_mm: NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        if not (np.isfinite(self.diameter_mm) and self.diameter_mm > 0):
            raise InputError(f"nominal diameter: expected a positive number of mm, "
                             f"got {self.diameter_mm}")
        if self.center_mm is not None:
            object.__setattr__(self, "center_mm",
                               np.asarray(self.center_mm, dtype=float).reshape(2))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``center_mm`` null when the centre is fitted)."""
        return {"diameter_mm": float(self.diameter_mm),
                "center_mm": None if self.center_mm is None else self.center_mm.tolist()}


def parse_nominal(text: str) -> NominalCircle:
    """Parse ``D44`` (centre fitted) or ``D44@X,Y`` (centre given, mm).

    Examples
    --------
    >>> parse_nominal("D44@10,-2.5").center_mm.tolist()
    [10.0, -2.5]
    """
    m = _NOMINAL.match(text or "")
    if not m:
        raise InputError(f"--circle: expected D<diameter> or D<diameter>@X,Y in mm "
                         f"(e.g. D44 or D44@0,0), got {text!r}")
    center = None if m.group("x") is None else [float(m.group("x")), float(m.group("y"))]
    return NominalCircle(diameter_mm=float(m.group("d")), center_mm=center)


@dataclass(frozen=True, kw_only=True, eq=False)
class NominalComparison:
    """A measured circle against its nominal: sizes in µm, profile about the nominal."""

    nominal: NominalCircle
    diameter_error_um: float
    center_offset_um: float
    center_offset_xy_um: NDArray[np.float64]
    profile: RadialProfile
    quadrants: list[Quadrant]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"nominal": self.nominal.to_dict(), "diameter_error_um": self.diameter_error_um,
                "center_offset_um": self.center_offset_um,
                "center_offset_xy_um": self.center_offset_xy_um.tolist(),
                "quadrants": [q.to_dict() for q in self.quadrants]}


def compare_nominal(points: ArrayLike, nominal: NominalCircle, *, lsci: CircleFit
                    ) -> NominalComparison:
    """Compare measured points (and their LSCI) with a nominal circle.

    The diameter error is ``2 R_lsci - D``. With a nominal centre, the centre offset is
    ``|c_lsci - c_nominal|`` and the profile is about the nominal centre (it then shows
    the offset as a 1-UPR term); with the centre fitted, the offset is 0 and the profile
    is about the LSCI centre. Deviations are from the nominal radius ``D / 2``.
    """
    pts = as_points_2d(points)
    if nominal.center_mm is None:
        center, offset = lsci.center_mm, np.zeros(2)
        ref = "nominal, centre fitted (LSCI)"
    else:
        center, offset = nominal.center_mm, lsci.center_mm - nominal.center_mm
        ref = "nominal"
    prof = radial_profile(pts, center_mm=center, radius_mm=nominal.diameter_mm / 2, reference=ref)
    return NominalComparison(
        nominal=nominal, diameter_error_um=float((2 * lsci.radius_mm - nominal.diameter_mm) * 1e3),
        center_offset_um=float(np.hypot(*offset) * 1e3), center_offset_xy_um=offset * 1e3,
        profile=prof, quadrants=quadrant_stats(prof))
