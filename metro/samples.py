"""Synthetic but realistic measured samples, generated from stated parameters.

``python -m metro.samples [FOLDER] [--overwrite]`` writes the bundled samples
(default: the repository's ``data/samples/``):

* ``hole-d44.igs`` / ``hole-d44.csv`` — a CMM scan of a diameter-44 hole cut at
  F = 2000 mm/min (the thesis's test part 2): a few hundred points, probing noise, a
  45-degree 2-lobe ellipse from a servo mismatch (the lagging axis trails by
  ``lag_difference_ms``), small reversal spikes after the four quadrant crossings, a
  radius error (kerf compensation) and a small centre offset.
* ``corner-inner.igs`` / ``corner-inner.csv`` — a scan along a 90-degree inner corner
  cut at F = 15000 mm/min: corner rounding, a decaying servo oscillation on the leg after
  the corner, a small offset beyond the leg line before it, probing noise.

The models (exact, so tests know the answer)
--------------------------------------------
Hole, angle theta of a point about the nominal centre, counter-clockwise scan:
``r(theta) = R + dR - a cos(2 (theta - 45 deg)) + spikes(theta) + noise`` for the Y axis
lagging (``+ a`` for X lagging), ``a = v dt / 2`` with ``v = F / 60`` (mm/s) and ``dt`` the lag
difference: a point (R cos wt, R sin w(t - dt)) lies at r = R - (R w dt / 2) sin 2 theta to
first order. Each spike rises to ``spike_um`` at a quadrant crossing (0, 90, 180, 270 deg)
and decays exponentially over ``spike_width_deg`` in the direction of motion.

Corner: nominal vertex V, leg 1 arrives along direction ``-u1`` (from V + L u1 to V), leg 2
leaves along ``u2``; the wedge spanned by u1 and u2 (90 degrees) is the cut-out side for an
inner corner. Normal offsets (positive into the wedge): the rounding arc of radius
``rounding_radius_mm`` tangent to both legs, ``overshoot_um * exp(-s / decay_mm) *
sin(2 pi s / period_mm)`` on leg 2 at distance s from the tangent point (the oscillation),
``leg1_offset_um * exp(-s / decay_mm)`` on leg 1 (negative: beyond the leg line, away from
the wedge), plus noise. The rounding lies inside the wedge for inner and outer corners
alike (``kind`` is a label).
"""

from __future__ import annotations

import argparse
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError


@dataclass(frozen=True, kw_only=True)
class HoleSample:
    """Parameters of the measured diameter-44 hole (lengths mm, deviations µm)."""

    diameter_mm: float = 44.0
    center_mm: tuple[float, float] = (0.004, -0.003)
    radius_error_um: float = 15.0
    n_points: int = 360
    angle_jitter_deg: float = 0.2
    noise_um: float = 1.0
    feed_mm_min: float = 2000.0
    lag_difference_ms: float = 0.3
    lagging_axis: str = "y"
    spike_um: float = 4.0
    spike_width_deg: float = 2.0
    z_mm: float = -5.0
    seed: int = 44

    def __post_init__(self) -> None:
        if self.lagging_axis not in ("x", "y"):
            raise InputError(f"lagging_axis must be one of x, y, got {self.lagging_axis!r}")
        if self.n_points < 12 or not self.diameter_mm > 0:
            raise InputError("need n_points >= 12 and diameter_mm > 0")

    @property
    def lobe_amplitude_um(self) -> float:
        """2-lobe amplitude a = v dt / 2 in µm."""
        return (self.feed_mm_min / 60.0) * self.lag_difference_ms * 1e-3 / 2 * 1e3

    def radial_deviation_um(self, theta: NDArray[np.float64]) -> NDArray[np.float64]:
        """Noise-free radial deviation (µm) from the nominal radius at angles ``theta`` (rad)."""
        sign = -1.0 if self.lagging_axis == "y" else 1.0
        dev = self.radius_error_um + sign * self.lobe_amplitude_um * np.cos(
            2 * (theta - np.pi / 4))
        after = np.degrees(np.mod(theta, np.pi / 2))   # degrees past the last crossing
        return dev + self.spike_um * np.exp(-after / self.spike_width_deg)

    def points(self) -> NDArray[np.float64]:
        """The scan: (N, 3) points in mm, counter-clockwise from 0 degrees."""
        rng = np.random.default_rng(self.seed)
        n = self.n_points
        theta = 2 * np.pi * np.arange(n) / n + np.radians(
            rng.uniform(-self.angle_jitter_deg, self.angle_jitter_deg, n))
        theta = np.mod(theta, 2 * np.pi)
        r = self.diameter_mm / 2 + 1e-3 * (self.radial_deviation_um(theta)
                                           + self.noise_um * rng.normal(size=n))
        cx, cy = self.center_mm
        return np.column_stack([cx + r * np.cos(theta), cy + r * np.sin(theta),
                                np.full(n, self.z_mm)])

    def truth(self) -> dict[str, Any]:
        """The known answers: centre, 2-lobe amplitude and phase, lag, spikes."""
        return {"center_mm": list(self.center_mm), "radius_mm": self.diameter_mm / 2,
                "radius_error_um": self.radius_error_um,
                "lobe_amplitude_um": self.lobe_amplitude_um,
                "lobe_min_deg": 45.0 if self.lagging_axis == "y" else 135.0,
                "lag_difference_s": self.lag_difference_ms * 1e-3,
                "lagging_axis": self.lagging_axis, "spike_um": self.spike_um}


@dataclass(frozen=True, kw_only=True)
class CornerSample:
    """Parameters of the measured 90-degree corner (lengths mm, deviations µm)."""

    vertex_mm: tuple[float, float] = (30.0, 20.0)
    leg1_direction_deg: float = 0.0     # u1: leg 1 lies along V + s u1 (arriving at V)
    leg2_direction_deg: float = 90.0    # u2: leg 2 lies along V + s u2 (leaving V)
    kind: str = "inner"
    leg_length_mm: float = 8.0
    step_mm: float = 0.05
    rounding_radius_mm: float = 0.25
    overshoot_um: float = 8.0
    leg1_offset_um: float = -3.0
    decay_mm: float = 0.8
    period_mm: float = 1.5
    noise_um: float = 1.0
    z_mm: float = -1.0
    seed: int = 90

    def __post_init__(self) -> None:
        if self.kind not in ("inner", "outer"):
            raise InputError(f"kind must be one of inner, outer, got {self.kind!r}")
        diff = np.mod(self.leg2_direction_deg - self.leg1_direction_deg, 360.0)
        if not np.isclose(min(diff, 360 - diff), 90.0):
            raise InputError("legs must be 90 degrees apart")

    def _frame(self):
        u1 = np.array([np.cos(np.radians(self.leg1_direction_deg)),
                       np.sin(np.radians(self.leg1_direction_deg))])
        u2 = np.array([np.cos(np.radians(self.leg2_direction_deg)),
                       np.sin(np.radians(self.leg2_direction_deg))])
        return np.asarray(self.vertex_mm, float), u1, u2

    @property
    def bisector_deviation_um(self) -> float:
        """Exact: the rounding arc crosses the bisector R (sqrt 2 - 1) into the wedge."""
        return self.rounding_radius_mm * (np.sqrt(2) - 1) * 1e3

    def points(self) -> NDArray[np.float64]:
        """The scan (N, 3) in mm along leg 1 towards V, round the corner, along leg 2."""
        rng = np.random.default_rng(self.seed)
        v, u1, u2 = self._frame()
        rr = self.rounding_radius_mm
        # leg 1 from s = L down to the tangent point s = rr; normal into the wedge is u2
        s1 = np.arange(self.leg_length_mm, rr, -self.step_mm)
        d1 = self.leg1_offset_um * np.exp(-(s1 - rr) / self.decay_mm)
        leg1 = v + s1[:, None] * u1 + 1e-3 * d1[:, None] * u2
        # rounding arc about V + rr (u1 + u2), from the leg-1 tangent point to the leg-2 one
        c = v + rr * (u1 + u2)
        n_arc = max(2, int(np.ceil(rr * np.pi / 2 / self.step_mm)))
        phi = np.linspace(0, np.pi / 2, n_arc + 1)[1:-1]
        arc = c - rr * (np.cos(phi)[:, None] * u2 + np.sin(phi)[:, None] * u1)
        s2 = np.arange(rr, self.leg_length_mm, self.step_mm)
        d2 = self.overshoot_um * np.exp(-(s2 - rr) / self.decay_mm) * np.sin(
            2 * np.pi * (s2 - rr) / self.period_mm)
        leg2 = v + s2[:, None] * u2 + 1e-3 * d2[:, None] * u1
        p = np.vstack([leg1, arc, leg2])
        normal = np.zeros_like(p)
        normal[: len(leg1)] = u2
        normal[len(leg1): len(leg1) + len(arc)] = (u1 + u2) / np.sqrt(2)
        normal[len(leg1) + len(arc):] = u1
        p = p + 1e-3 * self.noise_um * rng.normal(size=len(p))[:, None] * normal
        return np.column_stack([p, np.full(len(p), self.z_mm)])

    def truth(self) -> dict[str, Any]:
        """The known answers: vertex, angle, rounding, bisector deviation."""
        return {"vertex_mm": list(self.vertex_mm), "angle_deg": 90.0,
                "rounding_radius_mm": self.rounding_radius_mm,
                "bisector_deviation_um": self.bisector_deviation_um, "kind": self.kind}


@dataclass(frozen=True, kw_only=True)
class SampleFiles:
    """What :func:`write_samples` wrote."""

    paths: tuple[Path, ...] = field(default=())


def _header(name: str, params: Any) -> list[str]:
    lines = [f"# {name}: synthetic measured sample, generated by python -m metro.samples",
             "# units: mm"]
    lines += [f"# {k} = {v}" for k, v in asdict(params).items()]
    return lines


def _write_csv(path: Path, points: NDArray, header: list[str]) -> None:
    from metro.atomic import atomic_write

    body = [",".join(f"{v:.6f}" for v in row) for row in points]
    atomic_write(path, "\n".join([*header, "x,y,z", *body]) + "\n")


def write_samples(folder: str | Path, *, overwrite: bool = False,
                  hole: HoleSample | None = None, corner: CornerSample | None = None
                  ) -> SampleFiles:
    """Write hole-d44.{igs,csv} and corner-inner.{igs,csv} into ``folder``.

    Coordinates are rounded to 1e-6 mm (what a CMM export holds) in both formats, so the
    IGES and CSV files hold the same points.
    """
    from metro.io.iges_write import write_iges

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    hole = hole or HoleSample()
    corner = corner or CornerSample()
    written = []
    for stem, params in (("hole-d44", hole), ("corner-inner", corner)):
        pts = np.round(params.points(), 6)
        for suffix in (".igs", ".csv"):
            path = folder / f"{stem}{suffix}"
            if path.exists() and not overwrite:
                raise InputError(f"{path} exists; pass overwrite=True (--overwrite) to replace it")
            if suffix == ".igs":
                write_iges(path, pts, kind="points", author="metro.samples")
            else:
                _write_csv(path, pts, _header(stem, params))
            written.append(path)
    return SampleFiles(paths=tuple(written))


def default_folder() -> Path:
    """The bundled samples folder (``data/samples`` of the repository)."""
    return Path(__file__).resolve().parent / "_data" / "samples"


def main(argv: list[str] | None = None) -> int:
    """``python -m metro.samples [FOLDER] [--overwrite]``."""
    import click

    parser = argparse.ArgumentParser(prog="python -m metro.samples", description=__doc__
                                     .split("\n\n")[0])
    parser.add_argument("folder", nargs="?", default=None)
    parser.add_argument("--overwrite", action="store_true")
    args = parser.parse_args(argv)
    out = write_samples(args.folder or default_folder(), overwrite=args.overwrite)
    for p in out.paths:
        click.echo(f"wrote {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
