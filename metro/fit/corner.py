"""90-degree corners of a measured contour: legs, vertex, bisector deviation, rounding,
overshoot/undercut per leg, and the thesis's inscribed-circle (diameter 4 mm) measurement.

Definitions (lengths mm, deviations µm)
---------------------------------------
* **Legs**: robust straight lines (:func:`metro.fit.line.fit_line`) through the contour points
  between ``exclude_mm`` and ``leg_length_mm`` from the (nominal or first-guess) vertex,
  on either side of it along the contour: away from the corner, where the machine's
  transient has died out. ``direction`` of a leg points away from the vertex.
* **Vertex**: the legs' intersection. ``angle_deg``: the angle between the legs.
* **Wedge, bisector**: the wedge is the angle spanned by the two leg directions; the
  bisector ``b`` is the unit vector along ``d1 + d2``, into the wedge.
* **bisector_deviation_um** (issue 5): the signed distance along ``b`` from the ideal
  vertex (the nominal one when given, else the fitted one) to where the measured contour
  (the polyline of the ordered points) crosses the bisector line, positive into the wedge.
* **rounding_radius_mm**: the radius of the arc tangent to both fitted legs that crosses
  the bisector where the contour does: ``t / (1 / sin(angle / 2) - 1)`` with ``t`` the
  crossing's distance from the *fitted* vertex (0 when the contour reaches the vertex).
* **Overshoot / undercut per leg**: the largest distance of the contour beyond the leg
  line away from the wedge (``overshoot_um``) and short of it into the wedge
  (``undercut_um``), both >= 0, over the corner zone of the leg: from where the rounding
  ends to ``exclude_mm``.
* **inscribed_d4_deviation_um** — the thesis's measurement (section 5.5: "the measurement
  was done at the center of an imaginary circle, inscribed in the corner with diameter
  4 mm"): a circle of ``inscribed_diameter_mm`` (4) tangent to both ideal legs has its
  centre on the bisector at ``r / sin(angle / 2)`` from the ideal vertex. Slide it along
  the bisector from deep inside the wedge towards the vertex until it touches the measured
  contour (a probe ball pushed into the corner); the deviation is the signed distance of
  where it stops from the ideal position, positive into the wedge (the contour stands
  into the wedge, e.g. material left in an inner corner). A rounding smaller than the
  circle does not touch it; deviations of the legs near the tangent points do.

The thesis's corner was an inner corner (cut-out side = the wedge). For an outer corner
the same geometry is computed (the circle then lies in the material: a virtual gauge).

References
----------
Thesis section 4.7 (simulated corners), section 5.5 (measured corner, inscribed circle
of diameter 4 mm).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import ComputationError, InputError
from metro.fit.line import LineFit, fit_line, intersect

KINDS = ("inner", "outer")
MAX_COORDINATE_MM = 1e6
"""Largest coordinate accepted (as :data:`metro.io.csv.MAX_COORDINATE_MM`): beyond it the
norms and fits overflow."""
_SPEC = re.compile(r"^\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*(?::\s*(\w+))?\s*$")


@dataclass(frozen=True, kw_only=True)
class CornerSpec:
    """A corner asked for on the command line: ``X,Y[:inner|outer]``."""

    vertex_mm: tuple[float, float]
    kind: str | None = None

    def __post_init__(self) -> None:
        if self.kind is not None and self.kind not in KINDS:
            raise InputError(f"corner kind {self.kind!r} unknown; expected one of "
                             f"{', '.join(KINDS)}")


def parse_corner_spec(text: str) -> CornerSpec:
    """Parse ``--corner X,Y[:inner|outer]`` (mm), e.g. ``"30,20:inner"``.

    Raises InputError with the expected form when ``text`` does not match.
    """
    m = _SPEC.match(text)
    if not m:
        raise InputError(f"--corner {text!r}: expected X,Y or X,Y:inner or X,Y:outer (mm)")
    try:
        x, y = float(m.group(1)), float(m.group(2))
    except ValueError:
        raise InputError(f"--corner {text!r}: X and Y must be numbers") from None
    if m.group(3) is not None and m.group(3) not in KINDS:
        raise InputError(f"--corner {text!r}: corner kind {m.group(3)!r} unknown; expected one "
                         f"of {', '.join(KINDS)}")
    return CornerSpec(vertex_mm=(x, y), kind=m.group(3))


@dataclass(frozen=True, kw_only=True, eq=False)
class Leg:
    """One leg of a corner: its line and the deviations in the corner zone."""

    line: LineFit
    direction_deg: float
    overshoot_um: float
    undercut_um: float
    zone_mm: tuple[float, float]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"direction_deg": self.direction_deg, "overshoot_um": self.overshoot_um,
                "undercut_um": self.undercut_um, "zone_mm": list(self.zone_mm),
                "rms_um": self.line.rms_um, "n_points": self.line.n_points,
                "n_inliers": self.line.n_inliers}


@dataclass(frozen=True, kw_only=True, eq=False)
class CornerResult:
    """A measured corner (see the module docstring for the definitions)."""

    vertex_mm: NDArray[np.float64]
    nominal_vertex_mm: NDArray[np.float64] | None
    angle_deg: float
    bisector: NDArray[np.float64]
    bisector_deviation_um: float
    bisector_crossing_mm: NDArray[np.float64]
    rounding_radius_mm: float
    inscribed_diameter_mm: float
    inscribed_d4_deviation_um: float
    inscribed_contact_mm: NDArray[np.float64]
    legs: tuple[Leg, Leg]
    kind: str | None
    exclude_mm: float
    leg_length_mm: float
    n_points: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict with the issue's keys (``kind: "corner"``, ``vertex_mm``, ...)."""
        return {
            "kind": "corner",
            "corner_kind": self.kind,
            "vertex_mm": self.vertex_mm.tolist(),
            "nominal_vertex_mm": None if self.nominal_vertex_mm is None
            else self.nominal_vertex_mm.tolist(),
            "angle_deg": self.angle_deg,
            "bisector": self.bisector.tolist(),
            "bisector_deviation_um": self.bisector_deviation_um,
            "rounding_radius_mm": self.rounding_radius_mm,
            "inscribed_diameter_mm": self.inscribed_diameter_mm,
            "inscribed_d4_deviation_um": self.inscribed_d4_deviation_um,
            "legs": [leg.to_dict() for leg in self.legs],
            "exclude_mm": self.exclude_mm,
            "leg_length_mm": self.leg_length_mm,
            "n_points": self.n_points,
        }


def _polyline_crossings(p: NDArray, origin: NDArray, b: NDArray) -> NDArray:
    """Parameters t of the crossings of the polyline p with the line origin + t b."""
    n = np.array([-b[1], b[0]])
    h = (p - origin) @ n
    s = (p - origin) @ b
    out = []
    for i in np.flatnonzero(np.sign(h[:-1]) * np.sign(h[1:]) <= 0):
        if h[i] == h[i + 1]:
            if h[i] == 0:
                out.append(s[i])
            continue
        f = h[i] / (h[i] - h[i + 1])
        out.append(s[i] + f * (s[i + 1] - s[i]))
    return np.array(out)


def inscribed_circle_stop(points: ArrayLike, vertex: ArrayLike, bisector: ArrayLike,
                          angle_deg: float, diameter_mm: float
                          ) -> tuple[float, NDArray[np.float64]]:
    """Where a circle sliding along the bisector towards the vertex first touches the points.

    Returns the signed stop position (mm, positive into the wedge, 0 = tangent to the
    ideal legs) and the contact point. Points farther than the radius from the bisector
    line cannot touch the circle and are ignored.
    """
    p = np.asarray(points, dtype=float)
    v = np.asarray(vertex, dtype=float)
    b = np.asarray(bisector, dtype=float)
    r = diameter_mm / 2
    c0 = v + r / np.sin(np.radians(angle_deg) / 2) * b
    n = np.array([-b[1], b[0]])
    a = (p - c0) @ b
    dperp = (p - c0) @ n
    near = np.abs(dperp) <= r
    if not np.any(near):
        raise ComputationError("no contour point within the inscribed circle's reach of "
                               "the bisector")
    stops = a[near] + np.sqrt(r**2 - dperp[near] ** 2)
    k = int(np.argmax(stops))
    return float(stops[k]), p[near][k]


def _check_coordinates(p: NDArray, what: str = "point") -> None:
    """Refuse a non-finite coordinate or one beyond ±MAX_COORDINATE_MM, naming the point."""
    bad = ~(np.abs(p) <= MAX_COORDINATE_MM)
    if bad.any():
        k, j = (int(i) for i in np.argwhere(bad)[0])
        where = f"point {k + 1}" if what == "point" else what
        raise InputError(f"{where}: coordinate {'xy'[j]} = {p[k, j]!r} outside "
                         f"±{MAX_COORDINATE_MM:g} mm (or not finite); check the units")


def _split_legs(p: NDArray, v0: NDArray) -> tuple[NDArray, NDArray]:
    """Ordered points on either side of the point nearest v0 (contour order)."""
    k = int(np.argmin(np.linalg.norm(p - v0, axis=1)))
    return p[:k + 1][::-1], p[k:]


def measure_corner(points: ArrayLike, *, corner: ArrayLike | CornerSpec | None = None,
                   kind: str | None = None, exclude_mm: float = 3.0,
                   leg_length_mm: float = 10.0, inscribed_diameter_mm: float = 4.0
                   ) -> CornerResult:
    """Measure a (90-degree) corner of a contour.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Contour points in mm (any order; ordered with :func:`metro.points.order.order_points`).
    corner : (x, y) or CornerSpec, optional
        Nominal vertex in part coordinates (mm). Default: found with :func:`find_corners`
        (the sharpest near-90-degree corner); the fitted vertex is then the ideal one.
    kind : {"inner", "outer"}, optional
        Recorded on the result (a ``CornerSpec``'s kind is used when given).
    exclude_mm : float
        Leg fits use points farther than this from the vertex ...
    leg_length_mm : float
        ... and nearer than this.
    inscribed_diameter_mm : float
        Diameter of the thesis's inscribed circle (4 mm).

    Returns
    -------
    CornerResult

    Raises
    ------
    InputError
        Bad options, too few points on a leg. ComputationError when the legs are parallel
        or the contour does not cross the bisector.

    Examples
    --------
    >>> import numpy as np
    >>> s = np.linspace(0, 8, 161)
    >>> pts = np.vstack([np.column_stack([s[::-1], 0 * s]), np.column_stack([0 * s, s])[1:]])
    >>> c = measure_corner(pts, corner=(0.0, 0.0))
    >>> round(c.angle_deg, 6), round(c.bisector_deviation_um, 6)
    (90.0, 0.0)
    """
    from metro.points.order import order_points

    if isinstance(corner, CornerSpec):
        kind = kind or corner.kind
        corner = corner.vertex_mm
    if kind is not None and kind not in KINDS:
        raise InputError(f"kind: unknown corner kind {kind!r}; expected one of "
                         f"{', '.join(KINDS)}")
    if not 0 < exclude_mm < leg_length_mm:
        raise InputError(f"need 0 < exclude_mm < leg_length_mm, got {exclude_mm} and "
                         f"{leg_length_mm}")
    if not inscribed_diameter_mm > 0:
        raise InputError(f"inscribed_diameter_mm must be > 0, got {inscribed_diameter_mm}")
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2:
        raise InputError(f"expected points of shape (N, 2), got {p.shape}")
    if len(p) < 10:
        raise InputError(f"fewer than 10 points ({len(p)}): cannot measure a corner")
    _check_coordinates(p)
    if corner is not None:
        _check_coordinates(np.asarray(corner, dtype=float).reshape(1, 2), "corner")
    ordering = order_points(p)
    p = p[ordering.index]
    if corner is None:
        found = find_corners(p, ordered=True)
        if not found:
            raise ComputationError("no 90-degree corner found on the contour; give --corner X,Y")
        v0 = found[0]
        nominal = None
    else:
        nominal = np.asarray(corner, dtype=float).reshape(2)
        v0 = nominal
    if ordering.closed:
        # a closed contour: start the sequence opposite the corner so that both legs are
        # contiguous around it
        k = int(np.argmin(np.linalg.norm(p - v0, axis=1)))
        p = np.roll(p, len(p) // 2 - k, axis=0)
    side_a, side_b = _split_legs(p, v0)

    def leg_points(side: NDArray, v: NDArray) -> NDArray:
        d = np.linalg.norm(side - v, axis=1)
        beyond = np.flatnonzero(d > leg_length_mm)
        end = beyond[0] if len(beyond) else len(side)
        chunk = side[:end]
        dd = d[:end]
        return chunk[dd > exclude_mm]

    lines = []
    for side in (side_a, side_b):
        pts = leg_points(side, v0)
        if len(pts) < 3:
            raise InputError(f"fewer than 3 points ({len(pts)}) on a leg between {exclude_mm} "
                             f"and {leg_length_mm} mm from the corner")
        lines.append(fit_line(pts))
    vertex = intersect(lines[0], lines[1])
    # re-fit once about the fitted vertex when the first guess was rough
    if np.linalg.norm(vertex - v0) > 0.25 * exclude_mm:
        side_a, side_b = _split_legs(p, vertex)
        lines = [fit_line(leg_points(s, vertex)) for s in (side_a, side_b)]
        vertex = intersect(lines[0], lines[1])
    dirs = []
    for line, side in zip(lines, (side_a, side_b), strict=True):
        d = line.direction if (side[-1] - vertex) @ line.direction > 0 else -line.direction
        dirs.append(d)
    cosang = float(np.clip(dirs[0] @ dirs[1], -1, 1))
    angle = float(np.degrees(np.arccos(cosang)))
    b = dirs[0] + dirs[1]
    if np.linalg.norm(b) < 1e-9:
        raise ComputationError("legs are collinear (180 degrees): not a corner")
    b /= np.linalg.norm(b)
    ideal = vertex if nominal is None else nominal

    cont = np.vstack([side_a[::-1], side_b[1:]])
    near = np.linalg.norm(cont - vertex, axis=1) <= leg_length_mm
    cont = cont[near]
    ts = _polyline_crossings(cont, ideal, b)
    if len(ts) == 0:
        raise ComputationError("the contour does not cross the corner's bisector")
    t_ideal = float(ts[np.argmin(np.abs(ts))])
    crossing = ideal + t_ideal * b
    t_fit = float((crossing - vertex) @ b)
    half = np.radians(angle) / 2
    rounding = max(0.0, t_fit / (1 / np.sin(half) - 1))
    stop, contact = inscribed_circle_stop(cont, ideal, b, angle, inscribed_diameter_mm)

    legs = []
    zone_start = rounding / np.tan(half) if rounding > 0 else 0.0
    for line, d, side in zip(lines, dirs, (side_a, side_b), strict=True):
        into = b - (b @ d) * d          # normal of the leg pointing into the wedge
        into /= np.linalg.norm(into)
        s = (side - vertex) @ d
        zone = (s >= zone_start) & (s <= exclude_mm)
        dev = (side[zone] - line.point_mm) @ into if np.any(zone) else np.zeros(1)
        legs.append(Leg(line=line, direction_deg=float(np.degrees(np.arctan2(d[1], d[0]))),
                        overshoot_um=float(max(0.0, -dev.min()) * 1e3),
                        undercut_um=float(max(0.0, dev.max()) * 1e3),
                        zone_mm=(float(zone_start), float(exclude_mm))))
    return CornerResult(vertex_mm=vertex, nominal_vertex_mm=nominal, angle_deg=angle,
                        bisector=b, bisector_deviation_um=t_ideal * 1e3,
                        bisector_crossing_mm=crossing, rounding_radius_mm=float(rounding),
                        inscribed_diameter_mm=float(inscribed_diameter_mm),
                        inscribed_d4_deviation_um=stop * 1e3, inscribed_contact_mm=contact,
                        legs=(legs[0], legs[1]), kind=kind, exclude_mm=float(exclude_mm),
                        leg_length_mm=float(leg_length_mm), n_points=len(p))


def _rdp(p: NDArray, eps: float) -> NDArray[np.int64]:
    """Ramer-Douglas-Peucker: indices of the kept vertices of an ordered polyline."""
    keep = np.zeros(len(p), dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(p) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        seg = p[j] - p[i]
        length = np.linalg.norm(seg)
        q = p[i + 1:j] - p[i]
        if length == 0:
            dist = np.linalg.norm(q, axis=1)
        else:
            dist = np.abs(q[:, 0] * seg[1] - q[:, 1] * seg[0]) / length
        k = int(np.argmax(dist))
        if dist[k] > eps:
            m = i + 1 + k
            keep[m] = True
            stack += [(i, m), (m, j)]
    return np.flatnonzero(keep)


def find_corners(points: ArrayLike, *, tolerance_mm: float = 0.05, angle_deg: float = 90.0,
                 angle_tolerance_deg: float = 20.0, min_leg_mm: float = 1.0,
                 ordered: bool = False) -> list[NDArray[np.float64]]:
    """Approximate vertices of the near-90-degree corners of a contour.

    The ordered contour is simplified (Ramer-Douglas-Peucker, ``tolerance_mm``); two
    consecutive segments at least ``min_leg_mm`` long (with only shorter ones, a rounding,
    between them) that meet at ``angle_deg`` +- ``angle_tolerance_deg`` make a corner, at
    the intersection of their lines; the closest to ``angle_deg`` first. The positions are
    first guesses for :func:`measure_corner`, not measurements.
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2:
        raise InputError(f"expected points of shape (N, 2), got {p.shape}")
    _check_coordinates(p)
    if not ordered:
        from metro.points.order import order_points

        p = p[order_points(p).index]
    idx = _rdp(p, tolerance_mm)
    seg_a, seg_b = p[idx[:-1]], p[idx[1:]]
    length = np.linalg.norm(seg_b - seg_a, axis=1)
    long = np.flatnonzero(length >= min_leg_mm)
    found = []
    # consecutive long segments, with only short ones (a rounding) between them
    for i, j in zip(long[:-1], long[1:], strict=True):
        u = (seg_b[i] - seg_a[i]) / length[i]
        w = (seg_b[j] - seg_a[j]) / length[j]
        turn = np.degrees(np.arccos(np.clip(u @ w, -1, 1)))
        interior = 180.0 - turn
        if abs(interior - angle_deg) > angle_tolerance_deg:
            continue
        m = np.column_stack([u, -w])
        if abs(np.linalg.det(m)) < 1e-9:
            continue
        t = np.linalg.solve(m, seg_a[j] - seg_a[i])
        found.append((abs(interior - angle_deg), seg_a[i] + t[0] * u))
    found.sort(key=lambda t: t[0])
    return [v for _, v in found]
