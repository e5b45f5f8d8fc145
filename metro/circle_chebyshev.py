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
working set without a binding trust region. Its optimum equals the true objective (the
reported ``certificate_gap_um``, zero up to rounding) and the working set holds the
extreme points of the whole set, so the zero step is optimal for the programme over
*all* points: the centre is a first-order (Clarke) stationary point of the exact
objective. For the MCCI the objective is convex and the linearisation bounds it from
below, so the certificate is global. For MZCI and MICI the result is the local optimum
nearest the least-squares centre, which is what ISO 12181-2 evaluation means for
measured, nearly round profiles.

References
----------
ISO 12181-2:2011, 3.3.2-3.3.4. G. T. Anthony, H. M. Anthony et al., "Reference software
for finding Chebyshev best-fit geometric elements", Precision Engineering 19 (1996).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linprog

from metro.circle import CircleFit, as_points_2d
from metro.errors import ComputationError, InputError

__all__ = ["KINDS", "fit_chebyshev"]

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


def _polish(q: np.ndarray, c: np.ndarray, d: np.ndarray, kind: str) -> np.ndarray | None:
    """Centre from the closed form of the support (circumcentre, midpoint, bisectors)."""
    rtol = 1e-9 * float(d.max())
    hi = np.flatnonzero(d >= d.max() - rtol)
    lo = np.flatnonzero(d <= d.min() + rtol)
    if kind == "mzci":
        if len(hi) == 2 and len(lo) == 2:
            return _bisectors(q[hi[0]], q[hi[1]], q[lo[0]], q[lo[1]])
        return None
    sup = hi if kind == "mcci" else lo
    if len(sup) == 2:
        return 0.5 * (q[sup[0]] + q[sup[1]])
    if len(sup) == 3:
        return _circumcentre(q[sup[0]], q[sup[1]], q[sup[2]])
    return None


def _check_surrounded(q: np.ndarray, c: np.ndarray, kind: str) -> None:
    ang = np.sort(np.arctan2(q[:, 1] - c[1], q[:, 0] - c[0]))
    gap = float(np.max(np.diff(np.r_[ang, ang[0] + 2 * np.pi])))
    if gap >= np.pi:
        raise InputError(
            f"{kind}: the points cover less than 180 degrees around the centre "
            f"(largest gap {np.degrees(gap):.1f} degrees); the "
            "maximum inscribed circle is not defined")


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
        Start centre (default: the least-squares centre).

    Returns
    -------
    CircleFit
        With ``support`` (indices of the defining points) and ``certificate_gap_um``.

    Raises
    ------
    InputError
        Unknown kind, bad points.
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
    if start_mm is None:
        from metro.circle_lsq import fit_lsci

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
    polished = _polish(q, c, d, kind)
    if polished is not None:
        d_pol = np.hypot(q[:, 0] - polished[0], q[:, 1] - polished[1])
        if _objective(d_pol, kind) <= obj:
            c, d, obj = polished, d_pol, _objective(d_pol, kind)
    # certificate: the programme about c on a working set holding the extremes,
    # with a trust region far wider than any step it takes
    work = np.unique(np.concatenate([work, _extremes(d, kind, _WORKING)]))
    step, value, slack, idx = _lp(q, c, work, kind, 0.5 * scale)
    gap = obj - (-value if kind == "mici" else value)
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
