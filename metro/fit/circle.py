"""Reference circles of ISO 12181-2: LSCI, MZCI, MICI, MCCI.

Each fit takes ``(N, 2)`` points in mm (ordered or not, a full circle or a partial arc)
and returns a :class:`CircleFit` with the centre, the radius and the roundness
deviation ``RONt`` relative to that circle; the least-squares circle also carries
``RONp``, ``RONv`` and ``RONq``.

* ``lsci`` — geometric (orthogonal-distance) least squares: Gauss-Newton with a
  Levenberg-Marquardt safeguard, started from the algebraic (Kasa) fit
  (:mod:`metro.fit.lsq`).
* ``mzci``, ``mici``, ``mcci`` — the Chebyshev fits, solved exactly by sequential
  linear programming: the radial distances are linearised about the current centre,
  the linear programme is solved (HiGHS) on a working set of extreme points, and the
  linearisation is iterated to convergence. The last step is a certificate: the linear
  programme about the final centre has the zero step as its optimum, and its working set
  holds the extreme points of the whole set, so the centre is optimal to first order for
  every point (:mod:`metro.fit.chebyshev`). The points that define the circle are
  reported as ``support``. The MICI is started from the global candidate, the largest
  empty circle whose centre the points enclose (:mod:`metro.fit.inscribed`); on an open
  arc it is undefined.

References
----------
ISO 12181-1:2011 and ISO 12181-2:2011, Geometrical product specifications -
Roundness. ASME B89.4.10-2000 (least-squares circle test data, NIST).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import ComputationError, InputError

METHODS = ("lsci", "mzci", "mici", "mcci")
logger = logging.getLogger(__name__)

__all__ = ["METHODS", "CircleFit", "ReferenceCircles", "as_points_2d", "fit_circle",
           "reference_circles"]


def as_points_2d(points: ArrayLike, *, name: str = "points", min_points: int = 3
                 ) -> NDArray[np.float64]:
    """Convert to a float ``(N, 2)`` array and check it (shape, finiteness, count).

    Raises
    ------
    InputError
        If the array is not ``(N, 2)``, holds NaN or infinities, or has fewer than
        ``min_points`` rows.
    """
    arr = np.asarray(points, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InputError(f"{name}: expected an (N, 2) array of x, y in mm, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(arr), axis=1))[0])
        raise InputError(f"{name}: row {bad} is not finite ({arr[bad].tolist()})")
    if len(arr) < min_points:
        raise InputError(f"{name}: fewer than {min_points} points (got {len(arr)})")
    return arr


@dataclass(frozen=True, kw_only=True, eq=False)
class CircleFit:
    """A reference circle and the roundness deviations relative to it.

    Attributes
    ----------
    method : str
        ``"lsci"``, ``"mzci"``, ``"mici"`` or ``"mcci"``.
    center_mm : ndarray, shape (2,)
        Centre [x, y] in mm.
    radius_mm : float
        Radius in mm (for MZCI the mean of the two zone radii).
    ront_um : float
        Peak-to-valley roundness deviation relative to this circle, µm.
    ronp_um, ronv_um, ronq_um : float or None
        Peak height, valley depth (positive) and RMS deviation, µm; LSCI only.
    n_points : int
        Number of points fitted.
    iterations : int
        Iterations of the solver.
    support : ndarray of int
        Indices of the points that define the circle (Chebyshev fits; empty for LSCI).
    certificate_gap_um : float
        Chebyshev fits: objective at the solution minus the optimum of the final
        linear programme in a trust region of 1e-6 x the point set's size (first-order
        optimality gap; 0 up to rounding, a fit above 1e-6 µm is refused). 0 for LSCI.
    """

    method: str
    center_mm: NDArray[np.float64]
    radius_mm: float
    ront_um: float
    n_points: int
    iterations: int = 0
    ronp_um: float | None = None
    ronv_um: float | None = None
    ronq_um: float | None = None
    support: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    certificate_gap_um: float = 0.0

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise InputError(f"method: expected one of {', '.join(METHODS)}, got {self.method!r}")
        center = np.asarray(self.center_mm, dtype=float).reshape(2)
        object.__setattr__(self, "center_mm", center)
        object.__setattr__(self, "support", np.asarray(self.support, dtype=np.int64))

    def deviations_mm(self, points: ArrayLike) -> NDArray[np.float64]:
        """Radial deviations ``|p - centre| - radius`` of ``points`` in mm."""
        pts = as_points_2d(points, min_points=1)
        return np.hypot(pts[:, 0] - self.center_mm[0], pts[:, 1] - self.center_mm[1]) \
            - self.radius_mm

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (``center_mm``, ``radius_mm``, ``ront_um``, ...)."""
        out: dict[str, Any] = {
            "method": self.method,
            "center_mm": [float(self.center_mm[0]), float(self.center_mm[1])],
            "radius_mm": float(self.radius_mm),
            "ront_um": float(self.ront_um),
        }
        if self.method == "lsci":
            out.update(ronp_um=float(self.ronp_um), ronv_um=float(self.ronv_um),
                       ronq_um=float(self.ronq_um))
        out.update(n_points=int(self.n_points), iterations=int(self.iterations),
                   support=[int(i) for i in self.support],
                   certificate_gap_um=float(self.certificate_gap_um))
        return out


@dataclass(frozen=True, kw_only=True, eq=False)
class ReferenceCircles:
    """The four ISO 12181-2 reference circles of one point set.

    ``mici`` is None when it is not defined (an open arc: the points do not enclose
    their largest empty circle), ``mzci`` when there are only 3 points; ``undefined``
    then says why.
    """

    lsci: CircleFit
    mzci: CircleFit | None
    mici: CircleFit | None
    mcci: CircleFit
    undefined: dict[str, str] = field(default_factory=dict)

    def available(self) -> dict[str, CircleFit]:
        """The defined circles, keyed by method."""
        return {m: getattr(self, m) for m in METHODS if getattr(self, m) is not None}

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict keyed ``lsci``, ``mzci``, ``mici``, ``mcci`` (null if undefined)."""
        out: dict[str, Any] = {m: None if getattr(self, m) is None else getattr(self, m).to_dict()
                               for m in METHODS}
        if self.undefined:
            out["undefined"] = dict(self.undefined)
        return out


def fit_circle(points: ArrayLike, *, method: str = "lsci") -> CircleFit:
    """Fit one ISO 12181-2 reference circle.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points in mm, in any order; N >= 3 (N >= 4 for ``mzci``).
    method : {"lsci", "mzci", "mici", "mcci"}
        Least squares, minimum zone, maximum inscribed or minimum circumscribed.

    Returns
    -------
    CircleFit

    Raises
    ------
    InputError
        Bad shape, non-finite values, too few points, collinear points, unknown method;
        ``mici`` on an open arc (it is undefined there).
    ComputationError
        The iteration did not converge.

    References
    ----------
    ISO 12181-2:2011, 3.3 (reference circles).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 90, endpoint=False)
    >>> pts = np.c_[3 + 22 * np.cos(t), -1 + 22 * np.sin(t)]
    >>> fit = fit_circle(pts, method="mzci")
    >>> round(fit.radius_mm, 9), round(fit.ront_um, 6)
    (22.0, 0.0)
    """
    if method not in METHODS:
        raise InputError(f"method: expected one of {', '.join(METHODS)}, got {method!r}")
    pts = as_points_2d(points, min_points=3)
    if method == "mzci" and len(pts) < 4:
        raise InputError(f"mzci: needs at least 4 points, got {len(pts)} (3 points lie on one "
                         f"circle: a zone of width 0 says nothing about the form)")
    from metro.fit.lsq import fit_lsci

    lsci = fit_lsci(pts)
    if method == "lsci":
        return lsci
    from metro.fit.chebyshev import fit_chebyshev

    if method == "mici":  # global: started from the largest enclosed empty circle
        return fit_chebyshev(pts, kind="mici")
    return fit_chebyshev(pts, kind=method, start_mm=lsci.center_mm)


def reference_circles(points: ArrayLike) -> ReferenceCircles:
    """All four reference circles (LSCI, MZCI, MICI, MCCI) of ``points``.

    The MZCI and MCCI start from the least-squares centre, the MICI from its global
    candidate (see :func:`fit_circle`). A circle that is not defined is None, with the
    reason in ``undefined``: the MICI on an open arc (points that do not enclose their
    largest empty circle), or when its fit fails (logged; the other three are kept), and
    the MZCI of 3 points (any circle through them is a zone of width 0).
    """
    pts = as_points_2d(points, min_points=3)
    from metro.fit.chebyshev import fit_chebyshev
    from metro.fit.lsq import fit_lsci

    lsci = fit_lsci(pts)
    undefined = {}
    mici = mzci = None
    try:
        mici = fit_chebyshev(pts, kind="mici")
    except InputError as exc:
        undefined["mici"] = str(exc).removeprefix("mici: ")
    except ComputationError as exc:
        logger.warning("MICI not computed: %s", exc)
        undefined["mici"] = f"not computed: {exc}"
    if len(pts) >= 4:
        mzci = fit_chebyshev(pts, kind="mzci", start_mm=lsci.center_mm)
    else:
        undefined["mzci"] = ("needs at least 4 points: 3 points lie on one circle, a zone of "
                             "width 0 that says nothing about the form")
    return ReferenceCircles(
        lsci=lsci,
        mzci=mzci,
        mici=mici,
        mcci=fit_chebyshev(pts, kind="mcci", start_mm=lsci.center_mm),
        undefined=undefined,
    )
