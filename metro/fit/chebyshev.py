"""Chebyshev reference circles (MZCI, MICI, MCCI) by sequential linear programming.

About a centre ``c`` the radial distance of point ``p_i`` is, to first order in the
centre shift ``delta``, ``d_i - u_i . delta`` with ``d_i = |p_i - c|`` and ``u_i`` the
unit vector from ``c`` to ``p_i``. Each reference circle is then a linear programme
in ``(delta_x, delta_y, a, b)``:

* MZCI: minimise ``a - b`` subject to ``b <= d_i - u_i . delta <= a`` (the zone),
* MCCI: minimise ``a`` subject to ``d_i - u_i . delta <= a``,
* MICI: maximise ``b`` subject to ``d_i - u_i . delta >= b``.

The programme is solved with HiGHS (``scipy.optimize.linprog``) on a working set — the
points with the largest and smallest distances, plus the support found so far — inside
a trust region; the step is accepted when it lowers the true objective over all points,
otherwise the region shrinks. The linearisation error is second order in ``delta``, so
the iteration converges quadratically once the support is found.

Optimality certificate: at the returned centre a last programme is solved on the
working set in a trust region of 1e-6 times the size of the point set. Its optimum equals
the true objective up to ``certificate_gap_um`` (required below 1e-6 µm) and the working
set holds the extreme points of the whole set, so no centre shift in that region improves
the linearised objective over *all* points by more than the gap: the centre is a
first-order (Clarke) stationary point of the exact objective to that accuracy. A last
closed-form step (circumcentre, midpoint or bisector intersection of the support)
finishes the supports of two points, on which the linearisation is flat and the
iteration converges only linearly. For the MCCI the objective is convex and the
linearisation bounds it from below, so the certificate is global. The MICI is started
from the global candidate, the largest empty circle whose centre the points enclose (a
Voronoi vertex, :mod:`metro.fit.inscribed`), so it is global too; on an open arc (that
circle's centre on the points' convex hull) it is undefined and an :class:`InputError`.
The MZCI is the local optimum nearest the least-squares centre; on lobed profiles and
partial arcs it was checked against brute force over all 2+2 point configurations.

References
----------
ISO 12181-2:2011, 3.3.2-3.3.4 (minimum zone, maximum inscribed and minimum
circumscribed reference circles).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linprog

from metro.errors import ComputationError, InputError
from metro.fit.circle import CircleFit, as_points_2d

__all__ = ["KINDS", "fit_chebyshev", "surrounds"]

KINDS = ("mzci", "mici", "mcci")
_MAX_ITER = 100
_WORKING = 48


def _objective(d: np.ndarray, kind: str) -> float:
    if kind == "mzci":
        return float(d.max() - d.min())
    if kind == "mcci":
        return float(d.max())
    return float(-d.min())


def _extremes(d: np.ndarray, kind: str, m: int) -> np.ndarray:
    n = len(d)
    if n <= 2 * m:
        return np.arange(n)
    parts = []
    if kind in ("mzci", "mcci"):
        parts.append(np.argpartition(d, n - m)[n - m:])
    if kind in ("mzci", "mici"):
        parts.append(np.argpartition(d, m)[:m])
    return np.concatenate(parts)


def _lp(q: np.ndarray, c: np.ndarray, idx: np.ndarray, kind: str, box: float
        ) -> tuple[np.ndarray, float, np.ndarray, np.ndarray]:
    """Solve the linearised programme on points ``idx`` about centre ``c``.

    The programme is scaled by the spread ``h`` of the distances (variables in units of
    ``h``, distances relative to their median) so that HiGHS's absolute tolerances are
    relative to the roundness deviation, not to the radius. Returns the step (mm), the
    optimal value (mm; the MZCI zone, the MCCI radius or minus the MICI radius), the
    slacks and ``idx``.
    """
    p = q[idx] - c
    d = np.hypot(p[:, 0], p[:, 1])
    u = p / d[:, None]
    dref = float(np.median(d))
    h = max(float(d.max() - d.min()), 1e-9 * dref)
    e = (d - dref) / h
    k = len(idx)
    zeros = np.zeros((k, 1))
    ones = np.ones((k, 1))
    rows, rhs = [], []
    # variables: dx, dy, a, b (scaled by h; a, b relative to dref)
    if kind in ("mzci", "mcci"):           # e - u.delta <= a  ->  -u.delta - a <= -e
        rows.append(np.hstack([-u, -ones, zeros]))
        rhs.append(-e)
    if kind in ("mzci", "mici"):           # e - u.delta >= b  ->   u.delta + b <= e
        rows.append(np.hstack([u, zeros, ones]))
        rhs.append(e)
    cost = {"mzci": [0, 0, 1, -1], "mcci": [0, 0, 1, 0], "mici": [0, 0, 0, -1]}[kind]
    bounds = [(-box / h, box / h), (-box / h, box / h),
              (None, None) if kind != "mici" else (0, 0),
              (None, None) if kind != "mcci" else (0, 0)]
    res = linprog(cost, A_ub=np.vstack(rows), b_ub=np.concatenate(rhs), bounds=bounds,
                  method="highs", options={"primal_feasibility_tolerance": 1e-10,
                                           "dual_feasibility_tolerance": 1e-10})
    if res.status != 0:
        raise ComputationError(f"{kind} linear programme failed: {res.message}")
    value = {"mzci": h * res.fun, "mcci": dref + h * res.fun, "mici": -dref + h * res.fun}[kind]
    return h * np.asarray(res.x[:2]), float(value), h * np.asarray(res.slack), idx


def _circumcentre(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray | None:
    m = np.array([b - a, c - a])
    rhs = 0.5 * np.array([np.dot(b, b) - np.dot(a, a), np.dot(c, c) - np.dot(a, a)])
    if abs(np.linalg.det(m)) < 1e-14 * max(1.0, float(np.abs(m).max())) ** 2:
        return None
    return np.linalg.solve(m, rhs)


def _bisectors(a: np.ndarray, b: np.ndarray, c: np.ndarray, e: np.ndarray) -> np.ndarray | None:
    """Point equidistant from a and b and from c and e (intersection of two bisectors)."""
    m = np.array([b - a, e - c])
    rhs = 0.5 * np.array([np.dot(b, b) - np.dot(a, a), np.dot(e, e) - np.dot(c, c)])
    if abs(np.linalg.det(m)) < 1e-14 * max(1.0, float(np.abs(m).max())) ** 2:
        return None
    return np.linalg.solve(m, rhs)


def _polish(q: np.ndarray, c: np.ndarray, d: np.ndarray, kind: str) -> np.ndarray:
    """Best centre among ``c`` and the closed forms of the likely supports.

    Candidates: for MCCI the midpoint of the two farthest points and the circumcentre of
    the three farthest (MICI: nearest); for MZCI the intersection of the bisectors of the
    two farthest and the two nearest points. The SLP converges only linearly on supports
    of two points (where the linearisation is flat along the chord); the closed form
    finishes the job. The candidate with the smallest true objective wins.
    """
    order = np.argsort(d)
    far, near = order[::-1][:3], order[:3]
    cands = [c]
    if kind == "mzci":
        cands.append(_bisectors(q[far[0]], q[far[1]], q[near[0]], q[near[1]]))
    else:
        sup = far if kind == "mcci" else near
        cands.append(0.5 * (q[sup[0]] + q[sup[1]]))
        if len(sup) == 3:
            cands.append(_circumcentre(q[sup[0]], q[sup[1]], q[sup[2]]))
    best, best_obj = c, _objective(d, kind)
    for cand in cands[1:]:
        if cand is None or np.max(np.abs(cand - c)) > 1e-3 * max(1.0, float(d.max())):
            continue
        obj = _objective(np.hypot(q[:, 0] - cand[0], q[:, 1] - cand[1]), kind)
        if obj < best_obj:
            best, best_obj = cand, obj
    return best


def surrounds(points: ArrayLike, center_mm: ArrayLike) -> str | None:
    """None if the points surround ``center_mm`` (every gap in angle under 180 degrees),
    else the reason the maximum inscribed circle is not defined."""
    q = np.asarray(points, dtype=float)
    c = np.asarray(center_mm, dtype=float).reshape(2)
    ang = np.sort(np.arctan2(q[:, 1] - c[1], q[:, 0] - c[0]))
    gap = float(np.max(np.diff(np.r_[ang, ang[0] + 2 * np.pi])))
    if gap >= np.pi:
        return (f"the points cover less than 180 degrees around the centre (largest gap "
                f"{np.degrees(gap):.1f} degrees); the maximum inscribed circle is not defined")
    return None


def _check_surrounded(q: np.ndarray, c: np.ndarray, kind: str) -> None:
    reason = surrounds(q, c)
    if reason is not None:
        raise InputError(f"{kind}: {reason}")


def _tight(slack: np.ndarray, k: int, tol: float) -> np.ndarray:
    """Mask of the working-set points whose constraint (either, for MZCI) is active."""
    if len(slack) == 2 * k:
        return (slack[:k] <= tol) | (slack[k:] <= tol)
    return slack <= tol


def fit_chebyshev(points: ArrayLike, *, kind: str, start_mm: ArrayLike | None = None
                  ) -> CircleFit:
    """Minimum-zone, maximum-inscribed or minimum-circumscribed circle.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm (N >= 4 for ``mzci``, 3 otherwise), any order.
    kind : {"mzci", "mici", "mcci"}
        Which reference circle.
    start_mm : array_like, shape (2,), optional
        Start centre for ``mzci`` and ``mcci`` (default: the least-squares centre). The
        ``mici`` always starts from its global candidate (:mod:`metro.fit.inscribed`) and
        rejects ``start_mm``.

    Returns
    -------
    CircleFit
        With ``support`` (indices of the defining points) and ``certificate_gap_um``.

    Raises
    ------
    InputError
        Unknown kind, bad points; ``mici`` on an open arc (undefined there).
    ComputationError
        No convergence or a failed linear programme.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    >>> r = 20 + 0.002 * np.cos(3 * t)
    >>> fit = fit_chebyshev(np.c_[r * np.cos(t), r * np.sin(t)], kind="mzci")
    >>> round(fit.ront_um, 6)
    4.0
    """
    if kind not in KINDS:
        raise InputError(f"kind: expected one of {', '.join(KINDS)}, got {kind!r}")
    pts = as_points_2d(points, min_points=4 if kind == "mzci" else 3)
    if kind == "mici":
        if start_mm is not None:
            raise InputError("start_mm: the MICI starts from its global candidate; "
                             "do not pass a start centre")
        from metro.fit.inscribed import largest_empty_circle

        lec = largest_empty_circle(pts)
        if lec.reason is not None:
            raise InputError(f"mici: {lec.reason}")
        start_mm = lec.center_mm
    if start_mm is None:
        from metro.fit.lsq import fit_lsci

        start_mm = fit_lsci(pts).center_mm
    shift = pts.mean(axis=0)
    q = pts - shift
    c = np.asarray(start_mm, dtype=float).reshape(2) - shift
    scale = float(np.sqrt(np.mean(np.sum(q * q, axis=1))))
    if scale == 0:
        raise InputError("points are all identical: no circle fits them")
    tol = 1e-13 * scale
    box = 0.05 * scale
    d = np.hypot(q[:, 0] - c[0], q[:, 1] - c[1])
    if np.any(d == 0):
        raise ComputationError(f"{kind}: a point coincides with the centre")
    if kind == "mici":
        _check_surrounded(q, c, kind)
    obj = _objective(d, kind)
    work = _extremes(d, kind, _WORKING)
    it = 0
    for it in range(1, _MAX_ITER + 1):  # noqa: B007 - reported
        work = np.unique(np.concatenate([work, _extremes(d, kind, _WORKING)]))
        step, _, slack, idx = _lp(q, c, work, kind, box)
        norm = float(np.max(np.abs(step)))
        if norm <= tol:
            break
        c_new = c + step
        d_new = np.hypot(q[:, 0] - c_new[0], q[:, 1] - c_new[1])
        obj_new = _objective(d_new, kind)
        # keep the support (zero slack) and what became extreme at the trial centre
        active = idx[_tight(slack, len(idx), 1e-9 * scale)]
        work = np.unique(np.concatenate([active, _extremes(d_new, kind, _WORKING)]))
        if obj_new < obj:
            c, d, obj = c_new, d_new, obj_new
            box = max(box, 4 * norm)
        else:
            box = norm / 4
            if box <= tol:
                break
    else:
        raise ComputationError(f"{kind} fit did not converge in {_MAX_ITER} iterations")
    c = _polish(q, c, d, kind)
    d = np.hypot(q[:, 0] - c[0], q[:, 1] - c[1])
    obj = _objective(d, kind)
    # certificate: the programme about c on a working set holding the extremes, in a
    # trust region of 1e-6 x the size of the point set (a wide region would let the
    # linearisation's error along a flat direction of a two-point support pass for a gain)
    work = np.unique(np.concatenate([work, _extremes(d, kind, _WORKING)]))
    step, value, slack, idx = _lp(q, c, work, kind, 1e-6 * scale)
    gap = obj - value
    if gap * 1e3 > 1e-6:
        raise ComputationError(
            f"{kind} fit is not certified optimal (gap {gap * 1e3:.3g} µm)")
    support = idx[_tight(slack, len(idx), 1e-9 * scale)]
    radius = {"mzci": 0.5 * (d.max() + d.min()), "mcci": d.max(), "mici": d.min()}[kind]
    return CircleFit(
        method=kind, center_mm=c + shift, radius_mm=float(radius),
        ront_um=float((d.max() - d.min()) * 1e3), n_points=len(pts), iterations=it,
        support=np.sort(support), certificate_gap_um=float(max(gap, 0.0) * 1e3),
    )


def support_residuals(points: ArrayLike, fit: CircleFit) -> NDArray[np.float64]:
    """Radial distances (mm) of the support points from the fitted centre (for checks)."""
    pts = as_points_2d(points, min_points=1)
    p = pts[fit.support] - fit.center_mm
    return np.hypot(p[:, 0], p[:, 1])
