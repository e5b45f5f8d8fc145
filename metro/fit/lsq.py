"""Geometric least-squares circle (LSCI): Gauss-Newton / Levenberg-Marquardt.

Minimises ``sum((|p_i - c| - R)^2)`` over the centre ``c`` and radius ``R`` (the
orthogonal distances, not the algebraic residuals). The start is the algebraic
(Kasa) fit; the iteration is Gauss-Newton, with Levenberg-Marquardt damping whenever a
full step does not lower the sum of squares. Coordinates are centred and scaled first,
so data far from the origin (NIST sets at x = 800 mm) keep full precision.

References
----------
ASME B89.4.10-2000 and the NIST Algorithm Testing System (reference fits);
ISO 12181-2:2011, 3.3.1 (least-squares reference circle).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from metro.errors import ComputationError, InputError
from metro.fit.circle import CircleFit, as_points_2d

__all__ = ["algebraic_circle", "fit_lsci"]

_MAX_ITER = 200


def _kasa(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    a = np.column_stack([x, y, np.ones_like(x)])
    rhs = x * x + y * y
    sol, _, rank, sv = np.linalg.lstsq(a, rhs, rcond=None)
    if rank < 3 or sv[-1] < 1e-10 * sv[0]:
        raise InputError("points are collinear: no circle fits them")
    cx, cy = sol[0] / 2.0, sol[1] / 2.0
    r2 = sol[2] + cx * cx + cy * cy
    if r2 <= 0:
        raise InputError("points are collinear: no circle fits them")
    return float(cx), float(cy), float(np.sqrt(r2))


def algebraic_circle(points: ArrayLike) -> CircleFit:
    """Algebraic (Kasa) circle: least squares of ``x^2 + y^2 + D x + E y + F``.

    Biased on partial arcs and noisy data; used as the start of :func:`fit_lsci`.
    The returned fit carries ``method="lsci"`` with zero iterations.
    """
    pts = as_points_2d(points)
    shift = pts.mean(axis=0)
    q = pts - shift
    scale = float(np.sqrt(np.mean(np.sum(q * q, axis=1))))
    if scale == 0:
        raise InputError("points are all identical: no circle fits them")
    cx, cy, r = _kasa(q[:, 0] / scale, q[:, 1] / scale)
    return _finish(pts, shift + scale * np.array([cx, cy]), scale * r, iterations=0)


def _finish(pts: np.ndarray, center: np.ndarray, radius: float, *, iterations: int) -> CircleFit:
    e = np.hypot(pts[:, 0] - center[0], pts[:, 1] - center[1]) - radius
    return CircleFit(
        method="lsci", center_mm=center, radius_mm=float(radius),
        ront_um=float((e.max() - e.min()) * 1e3), n_points=len(pts), iterations=iterations,
        ronp_um=float(e.max() * 1e3), ronv_um=float(-e.min() * 1e3),
        ronq_um=float(np.sqrt(np.mean(e * e)) * 1e3),
    )


def fit_lsci(points: ArrayLike) -> CircleFit:
    """Geometric least-squares circle of ``points``.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm, N >= 3, any order, full circle or partial arc.

    Returns
    -------
    CircleFit
        ``method="lsci"`` with ``ront_um``, ``ronp_um``, ``ronv_um``, ``ronq_um``.

    Raises
    ------
    InputError
        Collinear or identical points.
    ComputationError
        No convergence in 200 iterations.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1.5 * np.pi, 50)
    >>> fit = fit_lsci(np.c_[10 + 5 * np.cos(t), 5 * np.sin(t)])
    >>> np.round(fit.center_mm, 9).tolist(), round(fit.radius_mm, 9)
    ([10.0, 0.0], 5.0)
    """
    pts = as_points_2d(points)
    shift = pts.mean(axis=0)
    q = pts - shift
    scale = float(np.sqrt(np.mean(np.sum(q * q, axis=1))))
    if scale == 0:
        raise InputError("points are all identical: no circle fits them")
    x, y = q[:, 0] / scale, q[:, 1] / scale
    cx, cy, r = _kasa(x, y)
    p = np.array([cx, cy, r])

    def residuals(par: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dx, dy = x - par[0], y - par[1]
        d = np.hypot(dx, dy)
        d = np.where(d == 0, np.finfo(float).tiny, d)
        return d - par[2], np.column_stack([-dx / d, -dy / d, -np.ones_like(d)])

    f, jac = residuals(p)
    cost = float(f @ f)
    lam = 0.0
    for it in range(1, _MAX_ITER + 1):  # noqa: B007 - reported
        jtj = jac.T @ jac
        g = jac.T @ f
        while True:
            a = jtj + lam * np.diag(np.diag(jtj))
            try:
                step = -np.linalg.solve(a, g)
            except np.linalg.LinAlgError as exc:
                raise InputError("points are collinear: no circle fits them") from exc
            p_new = p + step
            f_new, jac_new = residuals(p_new)
            cost_new = float(f_new @ f_new)
            if cost_new <= cost or np.max(np.abs(step)) < 1e-15 * (1 + abs(p[2])):
                break
            lam = max(1e-6, 10 * lam)
            if lam > 1e12:
                break
        small = np.max(np.abs(step)) <= 1e-14 * (1 + abs(p[2]))
        if cost_new <= cost:
            p, f, jac, cost = p_new, f_new, jac_new, cost_new
            lam = lam / 10 if lam > 1e-6 else 0.0
        if small or lam > 1e12:
            break
    else:
        raise ComputationError(
            f"least-squares circle did not converge in {_MAX_ITER} iterations")
    if p[2] > 1e6:
        raise InputError("points are collinear: no circle fits them")
    center = shift + scale * p[:2]
    return _finish(pts, center, scale * p[2], iterations=it)
