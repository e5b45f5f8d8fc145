"""Rational B-spline curves (IGES entity 126): evaluation and arc-length sampling.

An own implementation of the Cox-de Boor recursion (The NURBS Book, algorithm A2.2),
vectorised over the parameters, so that the tests can check it against scipy's
independent :class:`scipy.interpolate.BSpline`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def bspline_points(knots: ArrayLike, weights: ArrayLike, control: ArrayLike, degree: int,
                   t: ArrayLike) -> NDArray[np.float64]:
    """Evaluate a rational B-spline curve at parameters ``t`` (Cox-de Boor basis).

    Parameters
    ----------
    knots : array_like, shape (K + M + 2,)
        Non-decreasing knot sequence T(-M) ... T(N + M), as IGES entity 126 stores it.
    weights : array_like, shape (K + 1,)
        Positive weights.
    control : array_like, shape (K + 1, 3)
        Control points.
    degree : int
        M >= 0.
    t : array_like, shape (m,)
        Parameters in [knots[M], knots[K + 1]].

    Returns
    -------
    ndarray, shape (m, 3)
    """
    knots = np.asarray(knots, dtype=float)
    w = np.asarray(weights, dtype=float)
    cp = np.asarray(control, dtype=float)
    t = np.atleast_1d(np.asarray(t, dtype=float))
    p = int(degree)
    n_ctrl = len(w)
    lo, hi = knots[p], knots[n_ctrl]
    t = np.clip(t, lo, hi)
    span = np.searchsorted(knots, t, side="right") - 1
    span = np.clip(span, p, n_ctrl - 1)
    # basis functions N[span-p .. span] (The NURBS Book, algorithm A2.2), vectorised over t
    basis = np.zeros((len(t), p + 1))
    basis[:, 0] = 1.0
    left = np.zeros((len(t), p + 1))
    right = np.zeros((len(t), p + 1))
    for j in range(1, p + 1):
        left[:, j] = t - knots[span + 1 - j]
        right[:, j] = knots[span + j] - t
        saved = np.zeros(len(t))
        for r in range(j):
            denom = right[:, r + 1] + left[:, j - r]
            with np.errstate(divide="ignore", invalid="ignore"):
                temp = np.where(denom != 0, basis[:, r] / denom, 0.0)
            basis[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        basis[:, j] = saved
    idx = span[:, None] - p + np.arange(p + 1)[None, :]
    wb = basis * w[idx]
    den = wb.sum(axis=1)
    num = np.einsum("mk,mkd->md", wb, cp[idx])
    return num / den[:, None]


def arc_length_samples(curve, t0: float, t1: float, n: int | None,
                        step: float | None) -> NDArray[np.float64]:
    if step is None:
        return curve(np.linspace(t0, t1, n))
    dense_t = np.linspace(t0, t1, 2001)
    dense = curve(dense_t)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    m = max(2, int(np.ceil(s[-1] / step)) + 1)
    return curve(np.interp(np.linspace(0.0, s[-1], m), s, dense_t))
