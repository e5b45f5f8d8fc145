"""Planes for 3-D point clouds: best-fit plane and projection onto a plane.

A CMM exports x, y, z; the contour evaluations work in 2-D. :func:`project_to_plane`
maps 3-D points to in-plane coordinates ``(u, v)`` in mm, either on a named coordinate
plane or on the least-squares (total least squares) plane of the points, and returns
the :class:`PlaneFit` that says how (normal, flatness), so the result can be reported
and mapped back with :meth:`PlaneFit.to_3d`.

Conventions
-----------
Named planes give right-handed in-plane axes: ``xy`` -> (x, y), normal +z;
``yz`` -> (y, z), normal +x; ``zx`` -> (z, x), normal +y; ``xz`` -> (x, z), normal -y.
For a points lying exactly on a plane parallel to a coordinate plane (NIST's circle
data), the automatic choice is that coordinate plane and ``(u, v)`` are the original
coordinates. A general best-fit plane has its normal oriented so that its largest
component is positive, ``u`` along the projection of the first coordinate axis that is
not nearly normal to the plane, and ``v = normal x u``; the origin is the plane's point
closest to the coordinate origin, so a plane near z = const gives ``(u, v)`` close to ``(x, y)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

PLANES = ("best", "xy", "yz", "zx", "xz")

_NAMED = {
    "xy": ((0, 1), (0.0, 0.0, 1.0)),
    "yz": ((1, 2), (1.0, 0.0, 0.0)),
    "zx": ((2, 0), (0.0, 1.0, 0.0)),
    "xz": ((0, 2), (0.0, -1.0, 0.0)),
}


@dataclass(frozen=True, kw_only=True, eq=False)
class PlaneFit:
    """A plane with in-plane axes, and how well the points fitted it.

    Attributes
    ----------
    name : str
        ``xy``, ``yz``, ``zx``, ``xz`` for a coordinate plane, ``best`` for a fitted one.
    method : str
        ``named`` (asked for), ``coordinate`` (points lay on a coordinate plane),
        ``total-least-squares`` (fitted).
    origin_mm, normal, u_axis, v_axis : ndarray, shape (3,)
        Point on the plane and orthonormal right-handed frame (u, v, normal).
    flatness_um : float
        Peak-to-valley of the points' signed distances from the plane, in µm.
    rms_um : float
        RMS distance of the points from the plane, in µm.
    tilt_deg : float
        Angle between the normal and the nearest coordinate axis, in degrees.
    """

    name: str
    method: str
    origin_mm: NDArray[np.float64]
    normal: NDArray[np.float64]
    u_axis: NDArray[np.float64]
    v_axis: NDArray[np.float64]
    flatness_um: float
    rms_um: float
    tilt_deg: float

    def to_2d(self, points_3d: ArrayLike) -> NDArray[np.float64]:
        """In-plane coordinates (N, 2) in mm of 3-D points (N, 3) (orthogonal projection)."""
        d = np.asarray(points_3d, dtype=float) - self.origin_mm
        return np.column_stack([d @ self.u_axis, d @ self.v_axis])

    def to_3d(self, points_2d: ArrayLike) -> NDArray[np.float64]:
        """3-D points (N, 3) in mm on the plane from in-plane coordinates (N, 2)."""
        uv = np.asarray(points_2d, dtype=float).reshape(-1, 2)
        return self.origin_mm + uv[:, :1] * self.u_axis + uv[:, 1:] * self.v_axis

    def distances_mm(self, points_3d: ArrayLike) -> NDArray[np.float64]:
        """Signed distances (N,) in mm of 3-D points from the plane (positive along normal)."""
        return (np.asarray(points_3d, dtype=float) - self.origin_mm) @ self.normal

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"name": self.name, "method": self.method,
                "origin_mm": self.origin_mm.tolist(), "normal": self.normal.tolist(),
                "u_axis": self.u_axis.tolist(), "v_axis": self.v_axis.tolist(),
                "flatness_um": self.flatness_um, "rms_um": self.rms_um,
                "tilt_deg": self.tilt_deg}


def _check_points(points_3d: ArrayLike, min_points: int = 3) -> NDArray[np.float64]:
    p = np.asarray(points_3d, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3:
        raise InputError(f"expected 3-D points of shape (N, 3), got shape {p.shape}")
    if p.shape[0] < min_points:
        raise InputError(f"fewer than {min_points} points ({p.shape[0]}): no plane")
    if not np.all(np.isfinite(p)):
        raise InputError("points contain NaN or infinite coordinates")
    return p


def _make(name: str, method: str, origin, normal, u, v, p) -> PlaneFit:
    normal = np.asarray(normal, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):  # near the float range: inf, not a warning
        d = (p - origin) @ normal
        big = float(np.max(np.abs(d))) if len(d) else 0.0
        rms = big * float(np.sqrt(np.mean((d / big) ** 2))) if 0 < big < np.inf else big
        flatness = float(np.ptp(d)) * 1e3
    tilt = float(np.degrees(np.arccos(min(1.0, float(np.max(np.abs(normal)))))))
    return PlaneFit(name=name, method=method, origin_mm=np.asarray(origin, dtype=float),
                    normal=normal, u_axis=np.asarray(u, dtype=float),
                    v_axis=np.asarray(v, dtype=float),
                    flatness_um=flatness, rms_um=rms * 1e3,
                    tilt_deg=tilt)


def named_plane(name: str, points_3d: ArrayLike) -> PlaneFit:
    """The coordinate plane ``name`` (xy, yz, zx, xz) through the points' mean height."""
    if name not in _NAMED:
        raise InputError(f"plane: unknown plane {name!r}; expected one of {', '.join(PLANES)}")
    p = _check_points(points_3d, min_points=1)
    (iu, iv), normal = _NAMED[name]
    normal = np.array(normal)
    k = int(np.argmax(np.abs(normal)))
    origin = np.zeros(3)
    origin[k] = float(np.mean(p[:, k]))
    u = np.zeros(3)
    u[iu] = 1.0
    v = np.zeros(3)
    v[iv] = 1.0
    return _make(name, "named", origin, normal, u, v, p)


def fit_plane(points_3d: ArrayLike) -> PlaneFit:
    """Least-squares (orthogonal) plane of 3-D points.

    Points that lie exactly on a plane parallel to a coordinate plane (one coordinate
    constant to 1e-12 relative) get that coordinate plane, so that the in-plane
    coordinates are the original ones.

    Parameters
    ----------
    points_3d : array_like, shape (N, 3)
        Points in mm, N >= 3.

    Returns
    -------
    PlaneFit

    Raises
    ------
    InputError
        Fewer than 3 points, non-finite values, or the points are collinear.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 20, endpoint=False)
    >>> pts = np.column_stack([np.full(20, 5.0), np.cos(t), np.sin(t)])
    >>> fit_plane(pts).name
    'yz'
    """
    p = _check_points(points_3d)
    scale = max(1.0, float(np.max(np.abs(p))))
    for name, k in (("xy", 2), ("yz", 0), ("zx", 1)):
        if np.ptp(p[:, k]) <= 1e-12 * scale:
            other = [i for i in range(3) if i != k]
            if np.ptp(p[:, other[0]]) == 0 and np.ptp(p[:, other[1]]) == 0:
                break
            fit = named_plane(name, p)
            return PlaneFit(**{**fit.__dict__, "method": "coordinate"})
    q = p / scale  # near the float range p - centroid would overflow
    centroid = q.mean(axis=0) * scale
    try:
        _, s, vt = np.linalg.svd(q - q.mean(axis=0), full_matrices=False)
    except np.linalg.LinAlgError as exc:
        raise InputError(f"no plane: the SVD did not converge ({exc})") from None
    if s[1] <= 1e-12 * max(s[0], 1e-300):
        raise InputError("points are collinear (or coincident): no plane")
    normal = vt[2] / np.linalg.norm(vt[2])
    if normal[int(np.argmax(np.abs(normal)))] < 0:
        normal = -normal
    for axis in np.eye(3):
        if abs(axis @ normal) < 0.9:
            u = axis - (axis @ normal) * normal
            break
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    origin = (centroid @ normal) * normal
    return _make("best", "total-least-squares", origin, normal, u, v, p)


def project_to_plane(points_3d: ArrayLike, *, plane: str = "best"
                     ) -> tuple[NDArray[np.float64], PlaneFit]:
    """Project 3-D points on a plane; return in-plane coordinates (N, 2) in mm and the plane.

    Parameters
    ----------
    points_3d : array_like, shape (N, 3)
    plane : {"best", "xy", "yz", "zx", "xz"}
        ``best`` fits the plane (:func:`fit_plane`); the others are coordinate planes.

    Returns
    -------
    uv : ndarray, shape (N, 2)
    plane : PlaneFit
    """
    if plane not in PLANES:
        raise InputError(f"plane: unknown plane {plane!r}; expected one of {', '.join(PLANES)}")
    fit = fit_plane(points_3d) if plane == "best" else named_plane(plane, points_3d)
    return fit.to_2d(points_3d), fit
