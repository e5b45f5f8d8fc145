"""Features of a predicted path for :mod:`metro.compare.compare`: circles, corners, straights.

Identified from the reference path's segments (:func:`identify_features`), leaving out rapid
moves (:func:`rapid_segments`), or named on the command line (:func:`parse_feature`:
``circle:D44[@X,Y]``, ``corner:X,Y[:inner|outer]``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError
from metro.fit.circle import fit_circle
from metro.io.predicted import PredictedContour

__all__ = ["FEATURE_KINDS", "MIN_FEATURE_POINTS", "RAPID_STEP_RATIO", "Feature", "cut_mask",
           "identify_features", "named_features", "parse_feature", "rapid_segments"]

FEATURE_KINDS = ("circle", "corner", "straight")
MIN_FEATURE_POINTS = 10

# ----------------------------------------------------------------------------- features

@dataclass(frozen=True, kw_only=True, eq=False)
class Feature:
    """A feature of the predicted path: its kind, nominal geometry and samples.

    Attributes
    ----------
    kind : {"circle", "corner", "straight"}
    name : str
    rows : ndarray of int
        Row indices of the predicted samples that belong to the feature.
    center_mm, radius_mm : circle centre and nominal radius (circles).
    vertex_mm : corner vertex (corners); ``corner_kind`` ``inner``/``outer`` or None.
    start_mm, end_mm : ends of a straight's evaluated middle (``exclude_mm`` short of the
        programmed ends, leaving out the corners' transients).
    leg_length_mm, exclude_mm : the corner's leg window (see :mod:`metro.fit.corner`).
    named : bool
        Given with ``--feature`` (True) or identified from the segments.
    segments : tuple of int
    """

    kind: str
    name: str
    rows: NDArray[np.int64]
    center_mm: NDArray[np.float64] | None = None
    radius_mm: float | None = None
    vertex_mm: NDArray[np.float64] | None = None
    corner_kind: str | None = None
    start_mm: NDArray[np.float64] | None = None
    end_mm: NDArray[np.float64] | None = None
    leg_length_mm: float = 10.0
    exclude_mm: float = 3.0
    named: bool = False
    segments: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in FEATURE_KINDS:
            raise InputError(f"feature kind: expected one of {', '.join(FEATURE_KINDS)}, "
                             f"got {self.kind!r}")

    def nominal_dict(self) -> dict[str, Any]:
        """The nominal geometry as a JSON-safe dict."""
        def lst(a: Any) -> Any:
            return None if a is None else [float(v) for v in a]

        if self.kind == "circle":
            return {"center_mm": lst(self.center_mm), "radius_mm": float(self.radius_mm),
                    "diameter_mm": 2 * float(self.radius_mm)}
        if self.kind == "corner":
            return {"vertex_mm": lst(self.vertex_mm), "corner_kind": self.corner_kind,
                    "leg_length_mm": self.leg_length_mm, "exclude_mm": self.exclude_mm}
        return {"start_mm": lst(self.start_mm), "end_mm": lst(self.end_mm),
                "length_mm": float(np.linalg.norm(self.end_mm - self.start_mm))}


_CIRCLE_SPEC = re.compile(r"^circle:(?P<rest>.+)$", re.IGNORECASE)
_CORNER_SPEC = re.compile(r"^corner:(?P<rest>.+)$", re.IGNORECASE)


def parse_feature(text: str) -> dict[str, Any]:
    """Parse ``--feature circle:D44[@X,Y]`` or ``--feature corner:X,Y[:inner|outer]``.

    Returns a dict with ``kind`` and the nominal values (``diameter_mm``, ``center_mm``
    or ``vertex_mm``, ``corner_kind``).

    Examples
    --------
    >>> parse_feature("circle:D44@0,0")["center_mm"]
    [0.0, 0.0]
    >>> parse_feature("corner:20,0")["vertex_mm"]
    [20.0, 0.0]
    """
    from metro.evaluate.roundness import parse_nominal
    from metro.fit.corner import parse_corner_spec

    s = (text or "").strip()
    m = _CIRCLE_SPEC.match(s)
    if m:
        try:
            nom = parse_nominal(m.group("rest"))
        except InputError:
            raise InputError(f"--feature {text!r}: expected circle:D<diameter>[@X,Y] in mm, "
                             "e.g. circle:D44@0,0") from None
        return {"kind": "circle", "diameter_mm": nom.diameter_mm,
                "center_mm": None if nom.center_mm is None else nom.center_mm.tolist()}
    m = _CORNER_SPEC.match(s)
    if m:
        try:
            spec = parse_corner_spec(m.group("rest"))
        except InputError:
            raise InputError(f"--feature {text!r}: expected corner:X,Y[:inner|outer] in mm, "
                             "e.g. corner:20,0") from None
        return {"kind": "corner", "vertex_mm": [float(v) for v in spec.vertex_mm],
                "corner_kind": spec.kind}
    raise InputError(f"--feature {text!r}: expected circle:D<diameter>[@X,Y] or "
                     "corner:X,Y[:inner|outer]")


@dataclass(frozen=True, kw_only=True, eq=False)
class _Element:
    segment: int
    rows: NDArray[np.int64]
    kind: str                      # "line" | "arc" | "other"
    start: NDArray[np.float64]
    end: NDArray[np.float64]
    length_mm: float
    step_mm: float = 0.0           # median reference step per sample
    after_rapid_of: int = 0        # number of rapid segments before this one
    center: NDArray[np.float64] | None = None
    radius: float | None = None


RAPID_STEP_RATIO = 4.0


def rapid_segments(pred: PredictedContour) -> list[int]:
    """Segments that are not cut: rapid moves, moves with the beam off.

    From the file's ``cut`` column when it has one: the segments without a cut sample.
    A first-version file does not say which moves cut; then a segment counts as a rapid
    when its 90th-percentile reference step per sample exceeds ``RAPID_STEP_RATIO`` (4)
    x the median step of all moving samples: a rapid (G00) runs at the machine's rapid
    rate, several times any cutting feed, so its steps per CNC period are long. A program
    cut at very different feeds (more than 4 : 1) can have its fastest cut taken for a
    rapid by that rule: name such features with ``--feature``.
    """
    if pred.cut is not None:
        return [int(s) for s in pred.segments()
                if not np.any(pred.cut[pred.segment == s])]
    ref = pred.reference_mm()
    step = np.linalg.norm(np.diff(ref, axis=0), axis=1)
    same = pred.segment[1:] == pred.segment[:-1]
    moving = same & (step > 1e-9)
    if not np.any(moving):
        return []
    limit = RAPID_STEP_RATIO * float(np.median(step[moving]))
    out = []
    for s in pred.segments():
        m = moving & (pred.segment[1:] == s)
        if np.any(m) and float(np.percentile(step[m], 90)) > limit:
            out.append(int(s))
    return out


def cut_mask(pred: PredictedContour) -> NDArray[np.bool_]:
    """The cut samples: the file's ``cut`` column, or (first-version files) the samples
    of the segments that are not rapids (see :func:`rapid_segments`)."""
    if pred.cut is not None:
        return pred.cut.copy()
    return ~np.isin(pred.segment, rapid_segments(pred))


def _elements(pred: PredictedContour, tol_mm: float) -> list[_Element]:
    from metro.fit.line import fit_line

    ref = pred.reference_mm()
    out = []
    rapids = set(rapid_segments(pred))
    cut = cut_mask(pred)
    for s in pred.segments():
        rows = np.flatnonzero((pred.segment == s) & cut)   # a run-in is left out
        if int(s) in rapids:
            continue
        p = ref[rows]
        keep = np.r_[True, np.any(np.abs(np.diff(p, axis=0)) > 1e-12, axis=1)]
        q = p[keep]
        if len(q) < 3:
            continue
        steps = np.linalg.norm(np.diff(q, axis=0), axis=1)
        length = float(np.sum(steps))
        common = {"segment": int(s), "rows": rows, "start": q[0], "end": q[-1],
                  "length_mm": length, "step_mm": float(np.median(steps)),
                  "after_rapid_of": sum(r < s for r in rapids)}
        line = fit_line(q, robust=False)
        if np.max(np.abs(line.residuals_mm(q))) <= tol_mm:
            out.append(_Element(kind="line", **common))
            continue
        circ = fit_circle(q, method="lsci")
        if np.max(np.abs(circ.deviations_mm(q))) <= tol_mm:
            out.append(_Element(kind="arc", center=circ.center_mm,
                                radius=float(circ.radius_mm), **common))
        else:
            out.append(_Element(kind="other", **common))
    return out


def _join_mm(a: _Element, b: _Element, tol_mm: float) -> float:
    """How far apart the ends of two joined elements may be: ``10 tol_mm``, or two
    reference steps (the path is sampled at the CNC period: at 2000 mm/min and 1 ms the
    samples are 33 µm apart, and the programmed vertex falls between two of them)."""
    return max(10 * tol_mm, 2 * max(a.step_mm, b.step_mm))


def _vertex(a: _Element, b: _Element) -> NDArray[np.float64] | None:
    """Intersection of the lines of ``a`` and ``b`` (None when they are parallel)."""
    u = (a.end - a.start) / np.linalg.norm(a.end - a.start)
    w = (b.end - b.start) / np.linalg.norm(b.end - b.start)
    m = np.column_stack([u, -w])
    if abs(np.linalg.det(m)) < 1e-9:
        return None
    return a.start + np.linalg.solve(m, b.start - a.start)[0] * u


def _corner_pairs(els: list[_Element], tol_mm: float
                  ) -> list[tuple[_Element, _Element, NDArray[np.float64]]]:
    """Pairs of cut lines that meet at a programmed vertex of the part, with the vertex.

    ``a`` then ``b`` meet when ``b`` follows ``a`` with no rapid move between them and
    both ends lie within :func:`_join_mm` of the intersection of their lines; a closed
    chain (its last element ends where its first starts) also pairs its last line with its
    first. Left out: T-junctions, where a third cut line collinear with ``a`` or ``b``
    ends at the vertex, so that the part's edge runs straight through it (a lead-in
    from the scrap or the slug onto the contour, a lead-out, or the contour closing
    on the middle of an edge).
    """
    chains: list[list[_Element]] = []
    for e in els:
        if chains and e.after_rapid_of == chains[-1][-1].after_rapid_of \
                and np.linalg.norm(e.start - chains[-1][-1].end) <= _join_mm(
                    chains[-1][-1], e, tol_mm):
            chains[-1].append(e)
        else:
            chains.append([e])
    pairs = []
    for chain in chains:
        cand = list(zip(chain[:-1], chain[1:], strict=True))
        if len(chain) > 2 and np.linalg.norm(chain[-1].end - chain[0].start) <= _join_mm(
                chain[-1], chain[0], tol_mm):
            cand.append((chain[-1], chain[0]))
        for a, b in cand:
            if a.kind != "line" or b.kind != "line":
                continue
            v = _vertex(a, b)
            if v is None:
                continue
            join = _join_mm(a, b, tol_mm)
            if np.linalg.norm(a.end - v) > join or np.linalg.norm(b.start - v) > join:
                continue
            if not _t_junction(els, a, b, v, join):
                pairs.append((a, b, v))
    return pairs


def _t_junction(els: list[_Element], a: _Element, b: _Element, v: NDArray[np.float64],
                join_mm: float) -> bool:
    dirs = [(e.end - e.start) / np.linalg.norm(e.end - e.start) for e in (a, b)]
    for c in els:
        if c is a or c is b or c.kind != "line":
            continue
        if min(np.linalg.norm(c.start - v), np.linalg.norm(c.end - v)) > join_mm:
            continue
        d = (c.end - c.start) / np.linalg.norm(c.end - c.start)
        if any(abs(d[0] * g[1] - d[1] * g[0]) < np.sin(np.radians(1.0)) for g in dirs):
            return True
    return False

def _coverage_deg(points: NDArray, center: NDArray) -> float:
    a = np.sort(np.mod(np.arctan2(points[:, 1] - center[1], points[:, 0] - center[0]),
                       2 * np.pi))
    gap = np.max(np.diff(np.r_[a, a[0] + 2 * np.pi]))
    return float(np.degrees(2 * np.pi - gap))


def identify_features(pred: PredictedContour, *, tol_mm: float = 0.002,
                      min_straight_mm: float = 10.0, leg_length_mm: float = 10.0,
                      exclude_mm: float = 3.0) -> list[Feature]:
    """Circles, corners and straights of the predicted file's reference path.

    Parameters
    ----------
    pred : PredictedContour
    tol_mm : float
        A segment is a line (an arc) when its reference points lie within this of the
        fitted line (circle).
    min_straight_mm : float
        Shortest line reported as a straight.
    leg_length_mm, exclude_mm : float
        Corner leg window (shortened on short legs).

    Returns
    -------
    list of Feature
        Circles first, then corners, then straights, each in cutting order.

    Notes
    -----
    Corners: two cut lines that meet at a programmed vertex (no rapid between them,
    both ends within two reference samples or ``10 tol_mm`` of the intersection of
    their lines; a closed contour's last and first lines too), at 30 to 150 degrees;
    T-junctions (a lead-in or lead-out onto the middle of an edge) are left out, see
    :func:`_corner_pairs`.
    """
    ref = pred.reference_mm()
    els = _elements(pred, tol_mm)
    circles: list[Feature] = []
    i = 0
    while i < len(els):
        e = els[i]
        if e.kind != "arc":
            i += 1
            continue
        group = [e]
        while (i + len(group) < len(els) and els[i + len(group)].kind == "arc"
               and np.linalg.norm(els[i + len(group)].center - e.center) <= tol_mm
               and abs(els[i + len(group)].radius - e.radius) <= tol_mm):
            group.append(els[i + len(group)])
        rows = np.concatenate([g.rows for g in group])
        if _coverage_deg(ref[rows], e.center) >= 180.0:
            n = len(circles) + 1
            circles.append(Feature(
                kind="circle", name=f"circle {n} (D{2 * e.radius:.6g})", rows=rows,
                center_mm=np.asarray(e.center), radius_mm=float(e.radius),
                segments=tuple(g.segment for g in group)))
        i += len(group)
    corners: list[Feature] = []
    for a, b, vertex in _corner_pairs(els, tol_mm):
        u = (a.end - a.start) / np.linalg.norm(a.end - a.start)
        w = (b.end - b.start) / np.linalg.norm(b.end - b.start)
        interior = 180.0 - np.degrees(np.arccos(np.clip(u @ w, -1.0, 1.0)))
        if not 30.0 <= interior <= 150.0:
            continue
        leg = min(leg_length_mm, 0.95 * min(a.length_mm, b.length_mm))
        exc = min(exclude_mm, leg / 3)
        if leg < 1.0:
            continue
        pos = ref[np.r_[a.rows, b.rows]]
        near = np.linalg.norm(pos - vertex, axis=1) <= leg
        rows = np.r_[a.rows, b.rows][near]
        corners.append(Feature(
            kind="corner", name=f"corner {len(corners) + 1} ({vertex[0]:.6g}, {vertex[1]:.6g})",
            rows=rows, vertex_mm=np.asarray(vertex, dtype=float), leg_length_mm=float(leg),
            exclude_mm=float(exc), segments=(a.segment, b.segment)))
    straights = []
    for e in els:
        if e.kind != "line" or e.length_mm < max(min_straight_mm, 3 * exclude_mm):
            continue
        # the middle of the line: exclude_mm off each end (the corners' transients)
        u = (e.end - e.start) / np.linalg.norm(e.end - e.start)
        start, end = e.start + exclude_mm * u, e.end - exclude_mm * u
        s = (ref[e.rows] - start) @ u
        rows = e.rows[(s >= 0) & (s <= np.linalg.norm(end - start))]
        straights.append(Feature(
            kind="straight", name=f"straight {len(straights) + 1} (segment {e.segment})",
            rows=rows, start_mm=start, end_mm=end, segments=(e.segment,),
            exclude_mm=exclude_mm))
    return circles + corners + straights


def named_features(pred: PredictedContour, specs: list[dict[str, Any]], *, band_mm: float,
                    auto: list[Feature], leg_length_mm: float, exclude_mm: float
                    ) -> list[Feature]:
    ref = pred.reference_mm()
    cut = cut_mask(pred)
    out = []
    for spec in specs:
        if spec["kind"] == "circle":
            r = spec["diameter_mm"] / 2
            center = spec["center_mm"]
            if center is None:
                cands = [f for f in auto if f.kind == "circle"
                         and abs(2 * f.radius_mm - spec["diameter_mm"]) <= 1.0]
                if not cands:
                    raise InputError(f"--feature circle:D{spec['diameter_mm']:g}: no circle of "
                                     "about that diameter on the predicted path; give the "
                                     "centre as circle:D<diameter>@X,Y")
                center = min(cands, key=lambda f: abs(2 * f.radius_mm - spec["diameter_mm"])
                             ).center_mm
            center = np.asarray(center, dtype=float)
            rows = np.flatnonzero((np.abs(np.linalg.norm(ref - center, axis=1) - r) <= band_mm)
                                  & cut)
            name = f"circle D{spec['diameter_mm']:g} @ {center[0]:g},{center[1]:g}"
            if len(rows) < MIN_FEATURE_POINTS:
                raise InputError(f"--feature {name}: the predicted path does not follow this "
                                 f"circle (fewer than {MIN_FEATURE_POINTS} samples within "
                                 f"{band_mm:g} mm)")
            out.append(Feature(kind="circle", name=name, rows=rows, center_mm=center,
                               radius_mm=float(r), named=True,
                               segments=tuple(int(s) for s in np.unique(pred.segment[rows]))))
        else:
            v = np.asarray(spec["vertex_mm"], dtype=float)
            rows = np.flatnonzero((np.linalg.norm(ref - v, axis=1) <= leg_length_mm) & cut)
            name = f"corner {v[0]:g},{v[1]:g}"
            if len(rows) < MIN_FEATURE_POINTS or np.min(np.linalg.norm(ref - v, axis=1)) \
                    > band_mm:
                raise InputError(f"--feature corner:{v[0]:g},{v[1]:g}: the predicted path does "
                                 f"not pass within {band_mm:g} mm of this vertex")
            out.append(Feature(kind="corner", name=name, rows=rows, vertex_mm=v,
                               corner_kind=spec.get("corner_kind"), named=True,
                               leg_length_mm=leg_length_mm, exclude_mm=exclude_mm,
                               segments=tuple(int(s) for s in np.unique(pred.segment[rows]))))
    return out
