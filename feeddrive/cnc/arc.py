"""Circular arcs in the XY plane (G2/G3): the :class:`Arc` element of a programmed path.

An arc is stored by its centre, radius, start and end polar angles and its direction
(``"ccw"`` = G3, ``"cw"`` = G2); :meth:`Arc.from_centre` (I/J form) and
:meth:`Arc.from_radius` (R form) build one from end points. The conventions (mm, radians
counter-clockwise from +x, equal angles = a full circle, arc length ``s`` from the start) are
those of :mod:`feeddrive.cnc.path`, which combines arcs and lines into paths.

Examples
--------
>>> from feeddrive.cnc.arc import Arc
>>> arc = Arc.from_centre(start_mm=(10.0, 0.0), end_mm=(20.0, 0.0),
...                       centre_mm=(15.0, 0.0), direction="cw")
>>> round(arc.length_mm, 6), arc.sweep_rad < 0
(15.707963, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.cnc.points import _point, _rotate, slot_setters
from feeddrive.errors import InputError

DIRECTIONS = ("ccw", "cw")
_TWO_PI = 2.0 * math.pi
_FULL_TOL_RAD = 1e-12


def _finite(value: object, name: str) -> float:
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name}: expected a number, got {value!r}") from exc
    if not math.isfinite(v):
        raise InputError(f"{name}: must be finite, got {v}")
    return v


def _check_direction(direction: str) -> str:
    if direction not in DIRECTIONS:
        raise InputError(
            f"direction: expected one of {', '.join(DIRECTIONS)}, got {direction!r}"
        )
    return direction


@dataclass(frozen=True, kw_only=True, slots=True)
class Arc:
    """A circular arc about ``centre_mm`` (G2 = ``"cw"``, G3 = ``"ccw"``).

    Parameters
    ----------
    centre_mm : (x, y) in mm
    radius_mm : float
        Radius [mm], > 0.
    start_angle_rad, end_angle_rad : float
        Polar angles of the start and end points about the centre [rad]; any real
        value (only their difference modulo 2 pi matters). Equal angles (mod 2 pi)
        mean a full circle.
    direction : {"ccw", "cw"}
        Sense of travel.
    source_line : int, optional
        Program line the element came from.

    Notes
    -----
    The signed sweep is ``(end - start) mod 2 pi`` in ``(0, 2 pi]`` for ``"ccw"`` and
    its negative counterpart in ``[-2 pi, 0)`` for ``"cw"``. Use :meth:`from_centre`
    (I/J form) or :meth:`from_radius` (R form) to build an arc from end points.

    Raises
    ------
    InputError
        Non-positive radius, non-finite values, unknown direction.
    """

    centre_mm: tuple[float, float]
    radius_mm: float
    start_angle_rad: float
    end_angle_rad: float
    direction: str
    source_line: int | None = field(default=None, compare=False)

    kind = "arc"

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre_mm", _point(self.centre_mm, "centre_mm"))
        r = _finite(self.radius_mm, "radius_mm")
        if r <= 0.0:
            raise InputError(f"radius_mm: must be > 0, got {r}")
        object.__setattr__(self, "radius_mm", r)
        object.__setattr__(
            self, "start_angle_rad", _finite(self.start_angle_rad, "start_angle_rad")
        )
        object.__setattr__(self, "end_angle_rad", _finite(self.end_angle_rad, "end_angle_rad"))
        _check_direction(self.direction)

    # ------------------------------------------------------------------ factories
    @classmethod
    def from_centre(
        cls,
        *,
        start_mm: ArrayLike,
        end_mm: ArrayLike,
        centre_mm: ArrayLike,
        direction: str,
        radius_tol_mm: float = 0.002,
        source_line: int | None = None,
    ) -> Arc:
        """Arc from start, end and centre points (the I/J form of G2/G3).

        The radius is the start point's distance from the centre; the end point must
        lie on that circle within ``radius_tol_mm`` (its angle is used as given). End
        point equal to the start point gives a full circle.

        Raises
        ------
        InputError
            Start point on the centre, or end radius off by more than the tolerance.
        """
        s = _point(start_mm, "start_mm")
        e = _point(end_mm, "end_mm")
        c = _point(centre_mm, "centre_mm")
        _check_direction(direction)
        r0 = math.hypot(s[0] - c[0], s[1] - c[1])
        r1 = math.hypot(e[0] - c[0], e[1] - c[1])
        if r0 == 0.0:
            raise InputError(f"arc: start point {s} coincides with the centre")
        if abs(r1 - r0) > radius_tol_mm:
            raise InputError(
                f"arc: end point is {r1:.6g} mm from the centre, start point {r0:.6g} mm "
                f"(difference {abs(r1 - r0):.3g} mm > tolerance {radius_tol_mm:g} mm)"
            )
        a0 = math.atan2(s[1] - c[1], s[0] - c[0])
        a1 = a0 if s == e else math.atan2(e[1] - c[1], e[0] - c[0])
        return cls(
            centre_mm=c,
            radius_mm=r0,
            start_angle_rad=a0,
            end_angle_rad=a1,
            direction=direction,
            source_line=source_line,
        )

    @classmethod
    def trusted_from_centre(cls, start_mm: tuple[float, float], end_mm: tuple[float, float],
                            centre_mm: tuple[float, float], radius_mm: float, direction: str,
                            source_line: int | None) -> Arc:
        """:meth:`from_centre` for values checked already (the reader's hot path): points
        that are tuples of finite floats, ``radius_mm`` the start's distance from the centre
        (> 0), the end on the circle within the reader's tolerance, a valid direction."""
        s, e, c = start_mm, end_mm, centre_mm
        a0 = math.atan2(s[1] - c[1], s[0] - c[0])
        a1 = a0 if s == e else math.atan2(e[1] - c[1], e[0] - c[0])
        arc = object.__new__(cls)
        set_c, set_r, set_a0, set_a1, set_dir, set_line = _ARC_SLOTS
        set_c(arc, c)
        set_r(arc, radius_mm)
        set_a0(arc, a0)
        set_a1(arc, a1)
        set_dir(arc, direction)
        set_line(arc, source_line)
        return arc

    @classmethod
    def from_radius(
        cls,
        *,
        start_mm: ArrayLike,
        end_mm: ArrayLike,
        radius_mm: float,
        direction: str,
        source_line: int | None = None,
    ) -> Arc:
        """Arc from start and end points and a signed radius (the R form of G2/G3).

        ``radius_mm > 0`` selects the arc of at most 180 degrees, ``radius_mm < 0`` the
        arc of more than 180 degrees (RS274/NGC and Fanuc convention). A full circle
        cannot be given in R form.

        Raises
        ------
        InputError
            Start = end, ``|R|`` smaller than half the chord (beyond 1e-9 relative), R = 0.
        """
        s = _point(start_mm, "start_mm")
        e = _point(end_mm, "end_mm")
        _check_direction(direction)
        r_signed = _finite(radius_mm, "radius_mm")
        if r_signed == 0.0:
            raise InputError("arc: R = 0 is not a radius")
        if s == e:
            raise InputError("arc: R form cannot describe a full circle (start = end point)")
        r = abs(r_signed)
        dx, dy = e[0] - s[0], e[1] - s[1]
        chord = math.hypot(dx, dy)
        half = chord / 2.0
        if half > r * (1.0 + 1e-9):
            raise InputError(
                f"arc: |R| = {r:g} mm is smaller than half the chord ({half:.6g} mm)"
            )
        h = math.sqrt(max(r * r - half * half, 0.0))
        mx, my = s[0] + dx / 2.0, s[1] + dy / 2.0
        # unit normal to the left of start->end
        nx, ny = -dy / chord, dx / chord
        # For a short (<= 180 deg) ccw arc the centre lies left of the chord.
        left = (direction == "ccw") == (r_signed > 0)
        sign = 1.0 if left else -1.0
        c = (mx + sign * h * nx, my + sign * h * ny)
        a0 = math.atan2(s[1] - c[1], s[0] - c[0])
        a1 = math.atan2(e[1] - c[1], e[0] - c[0])
        return cls(
            centre_mm=c,
            radius_mm=max(r, half),
            start_angle_rad=a0,
            end_angle_rad=a1,
            direction=direction,
            source_line=source_line,
        )

    # ------------------------------------------------------------------ geometry
    @property
    def sign(self) -> float:
        """+1 for ``"ccw"``, -1 for ``"cw"``."""
        return 1.0 if self.direction == "ccw" else -1.0

    @property
    def sweep_rad(self) -> float:
        """Signed swept angle [rad]: in (0, 2 pi] for ccw, in [-2 pi, 0) for cw."""
        sign = 1.0 if self.direction == "ccw" else -1.0
        d = (sign * (self.end_angle_rad - self.start_angle_rad)) % _TWO_PI
        if d < _FULL_TOL_RAD or _TWO_PI - d < _FULL_TOL_RAD:
            d = _TWO_PI
        return sign * d

    @property
    def is_full_circle(self) -> bool:
        """True when the arc sweeps a whole revolution."""
        return abs(self.sweep_rad) == _TWO_PI

    @property
    def length_mm(self) -> float:
        """Arc length [mm]."""
        return self.radius_mm * abs(self.sweep_rad)

    @property
    def start_mm(self) -> tuple[float, float]:
        """Start point (x, y) [mm]."""
        return self._at_angle(self.start_angle_rad)

    @property
    def end_mm(self) -> tuple[float, float]:
        """End point (x, y) [mm] (equal to the start for a full circle)."""
        a = self.start_angle_rad + self.sweep_rad
        c, r = self.centre_mm, self.radius_mm  # _at_angle, inline: the reader's hot path
        return (c[0] + r * math.cos(a), c[1] + r * math.sin(a))

    def _at_angle(self, a: float) -> tuple[float, float]:
        return (
            self.centre_mm[0] + self.radius_mm * math.cos(a),
            self.centre_mm[1] + self.radius_mm * math.sin(a),
        )

    def angle_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Polar angle [rad] at arc length ``s`` [mm] (unwrapped, start + sign s / R)."""
        s = np.asarray(s, dtype=float)
        return self.start_angle_rad + self.sign * s / self.radius_mm

    def point_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Points at arc length ``s`` [mm] from the start, shape ``s.shape + (2,)``."""
        a = self.angle_at(s)
        return np.stack(
            [
                self.centre_mm[0] + self.radius_mm * np.cos(a),
                self.centre_mm[1] + self.radius_mm * np.sin(a),
            ],
            axis=-1,
        )

    def tangent_at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Unit tangent (direction of travel) at ``s``, shape ``s.shape + (2,)``."""
        a = self.angle_at(s)
        return self.sign * np.stack([-np.sin(a), np.cos(a)], axis=-1)

    def reversed(self) -> Arc:
        """The same arc travelled from end to start (opposite direction)."""
        return replace(
            self,
            start_angle_rad=self.start_angle_rad + self.sweep_rad,
            end_angle_rad=self.start_angle_rad,
            direction="cw" if self.direction == "ccw" else "ccw",
        )

    def translated(self, dx_mm: float, dy_mm: float) -> Arc:
        """The arc moved by (dx, dy) mm."""
        return replace(self, centre_mm=(self.centre_mm[0] + dx_mm, self.centre_mm[1] + dy_mm))

    def rotated(self, angle_rad: float, origin_mm: ArrayLike = (0.0, 0.0)) -> Arc:
        """The arc rotated by ``angle_rad`` (counter-clockwise) about ``origin_mm``."""
        return replace(
            self,
            centre_mm=_rotate(self.centre_mm, angle_rad, origin_mm),
            start_angle_rad=self.start_angle_rad + angle_rad,
            end_angle_rad=self.end_angle_rad + angle_rad,
        )

    def to_dict(self) -> dict:
        """JSON-safe description."""
        return {
            "kind": "arc",
            "centre_mm": list(self.centre_mm),
            "radius_mm": self.radius_mm,
            "start_angle_rad": self.start_angle_rad,
            "end_angle_rad": self.end_angle_rad,
            "sweep_rad": self.sweep_rad,
            "direction": self.direction,
            "start_mm": list(self.start_mm),
            "end_mm": list(self.end_mm),
            "length_mm": self.length_mm,
            "source_line": self.source_line,
        }


_ARC_SLOTS = slot_setters(Arc, ("centre_mm", "radius_mm", "start_angle_rad", "end_angle_rad",
                                "direction", "source_line"))
