"""The inputs and results of ``feeddrive tune`` (:mod:`feeddrive.tune.search`): the search box,
the constraint floors, the settings of a run, the grid maps and the result.

Conventional units throughout (:mod:`feeddrive.machine.units`): loop gain Kv [1/s], derivative
time Td [s], feed-forward [% of the ideal 1/(K1 Kg)].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, check_inertia
from feeddrive.tune.objective import OBJECTIVES, PARAMS, TuneProblem, TuneTest

__all__ = ["AXES", "CONSTRAINTS", "SearchBounds", "Floors", "TuneSettings", "TuneMap",
           "TuneResult", "fanuc_position_gain", "to_panel", "current_settings", "violation"]

AXES = ("x", "y")
#: a column of PARAMS -> (quantity, axis index)
PARAM_COLUMNS = {0: ("kv_per_s", 0), 1: ("kv_per_s", 1), 2: ("td_s", 0), 3: ("td_s", 1),
         4: ("ff_percent", 0), 5: ("ff_percent", 1)}
CONSTRAINTS = ("damping_ratio", "peak_current", "dac_saturation", "acceleration",
               "gain_margin", "phase_margin")


def fanuc_position_gain(kv_per_s: float) -> float:
    """Fanuc-style position gain [0.01/s]: Kv = 30 1/s is entered as 3000."""
    return float(kv_per_s) * 100.0


def _pair(name: str, value: Any) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected (low, high), got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
        raise InputError(f"{name}: expected 0 <= low <= high, got ({lo:g}, {hi:g})")
    return lo, hi


@dataclass(frozen=True, kw_only=True)
class SearchBounds:
    """The search box in conventional units (``lo == hi`` fixes a parameter).

    Parameters
    ----------
    kv_per_s : (float, float)
        Loop gain Kv [1/s] (> 0).
    td_s : (float, float)
        Derivative time Td = 0.01 s Kd / Kp [s].
    ff_percent : (float, float)
        Velocity feed-forward [% of the ideal 1/(K1 Kg)].
    matched : bool
        Y gets the settings of X (one set of three parameters).
    """

    kv_per_s: tuple[float, float] = (20.0, 300.0)
    td_s: tuple[float, float] = (0.0, 0.003)
    ff_percent: tuple[float, float] = (0.0, 100.0)
    matched: bool = False

    def __post_init__(self) -> None:
        for name in ("kv_per_s", "td_s", "ff_percent"):
            object.__setattr__(self, name, _pair(name, getattr(self, name)))
        if self.kv_per_s[0] <= 0:
            raise InputError(f"kv_per_s: expected a low bound > 0, got {self.kv_per_s[0]:g}")

    def column_bounds(self) -> list[tuple[float, float]]:
        """(lo, hi) of each column of :data:`PARAMS`."""
        return [getattr(self, PARAM_COLUMNS[c][0]) for c in range(len(PARAMS))]

    def free(self) -> list[tuple[list[int], float, float]]:
        """Free variables of the search: (columns, lo, hi)."""
        out = []
        for q, cols in (("kv_per_s", (0, 1)), ("td_s", (2, 3)), ("ff_percent", (4, 5))):
            lo, hi = getattr(self, q)
            if hi == lo:
                continue
            if self.matched:
                out.append((list(cols), lo, hi))
            else:
                out.extend(([c], lo, hi) for c in cols)
        return out

    def contains(self, settings: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Rows of ``settings`` inside the box (and matched when asked)."""
        s = np.atleast_2d(settings)
        ok = np.ones(s.shape[0], dtype=bool)
        for c, (lo, hi) in enumerate(self.column_bounds()):
            tol = 1e-9 * max(1.0, hi)
            ok &= (s[:, c] >= lo - tol) & (s[:, c] <= hi + tol)
        if self.matched:
            for a, b in ((0, 1), (2, 3), (4, 5)):
                ok &= np.isclose(s[:, a], s[:, b], rtol=1e-12, atol=1e-15)
        return ok

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe."""
        return {"kv_per_s": list(self.kv_per_s), "td_s": list(self.td_s),
                "ff_percent": list(self.ff_percent), "matched": self.matched}


@dataclass(frozen=True, kw_only=True)
class Floors:
    """Constraint floors: damping ratio, gain margin [dB], phase margin [deg], and the
    acceleration ceiling [m/s²] (None: each axis's rapid acceleration of the preset)."""

    damping_ratio: float = 1.0
    gain_margin_db: float = 6.0
    phase_margin_deg: float = 45.0
    accel_max_m_s2: float | None = None

    def __post_init__(self) -> None:
        for name in ("damping_ratio", "gain_margin_db", "phase_margin_deg"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v >= 0):
                raise InputError(f"{name}: expected a finite number >= 0, got {v!r}")
        a = self.accel_max_m_s2
        if a is not None and not (isinstance(a, int | float) and a > 0):
            raise InputError(f"accel_max_m_s2: expected a number > 0, got {a!r}")

    def to_dict(self) -> dict[str, float | None]:
        """JSON-safe."""
        return {"damping_ratio": self.damping_ratio, "gain_margin_db": self.gain_margin_db,
                "phase_margin_deg": self.phase_margin_deg,
                "accel_max_m_s2": self.accel_max_m_s2}


@dataclass(frozen=True, kw_only=True)
class TuneSettings:
    """Inputs of :func:`tune`.

    Parameters
    ----------
    tests : tuple of TuneTest
    objective : {"contour", "roundness", "corner"}
    bounds : SearchBounds
    floors : Floors
    ideal : bool
        Linear loop (no quantisation, saturation, current limit, friction).
    inertia : {"total", "motor"}
        Inertia of the mechanics (default ``"total"``: Jt of 3.35; ``"motor"``: the
        thesis's tau = 3.0 ms, :mod:`feeddrive.machine.inertia_rule`).
    grid_n : int
        Points per axis of each grid map (>= 2).
    maxiter, popsize : int
        Generations and population size (total) of the differential evolution.
    polish_iter : int
        Iterations of the batch compass search after it (step 5 % of the range, halved
        when no neighbour improves).
    seed : int
    chunk_size : int
        Parameter sets per simulator call (bounds the memory).
    binding_tolerance : float
        Relative slack under which a constraint counts as binding.
    """

    tests: tuple[TuneTest, ...] = (TuneTest(),)
    objective: str = "contour"
    bounds: SearchBounds = field(default_factory=SearchBounds)
    floors: Floors = field(default_factory=Floors)
    ideal: bool = False
    inertia: str = DEFAULT_INERTIA
    grid_n: int = 7
    maxiter: int = 12
    popsize: int = 24
    seed: int = 0
    polish_iter: int = 8
    chunk_size: int = 64
    binding_tolerance: float = 0.03

    def __post_init__(self) -> None:
        object.__setattr__(self, "tests", tuple(self.tests))
        if self.objective not in OBJECTIVES:
            raise InputError(f"objective: expected one of {', '.join(OBJECTIVES)}, "
                             f"got {self.objective!r}")
        check_inertia(self.inertia)
        for name, low in (("grid_n", 2), ("maxiter", 0), ("popsize", 5), ("chunk_size", 1),
                          ("polish_iter", 0)):
            v = getattr(self, name)
            if not (isinstance(v, int) and v >= low):
                raise InputError(f"{name}: expected an integer >= {low}, got {v!r}")

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe."""
        return {"tests": [t.to_dict() for t in self.tests], "objective": self.objective,
                "bounds": self.bounds.to_dict(), "floors": self.floors.to_dict(),
                "ideal": self.ideal, "inertia": self.inertia, "grid_n": self.grid_n,
                "maxiter": self.maxiter, "popsize": self.popsize, "seed": self.seed,
                "polish_iter": self.polish_iter,
                "chunk_size": self.chunk_size, "binding_tolerance": self.binding_tolerance}


@dataclass(frozen=True, kw_only=True, eq=False)
class TuneMap:
    """A grid map: ``objective_um[i, j]`` at ``(u[i], v[j])`` and its feasibility."""

    name: str
    u_label: str
    v_label: str
    u: NDArray[np.float64]
    v: NDArray[np.float64]
    settings: NDArray[np.float64]  # (nu * nv, 6)
    objective_um: NDArray[np.float64]  # (nu, nv)
    feasible: NDArray[np.bool_]  # (nu, nv)


@dataclass(frozen=True, kw_only=True, eq=False)
class TuneResult:
    """Result of :func:`tune`; ``summary`` is the ``--json`` document."""

    settings: TuneSettings
    machine: str
    maps: tuple[TuneMap, ...]
    recommended_settings: NDArray[np.float64]  # (6,)
    current_settings: NDArray[np.float64]  # (6,)
    evaluated: NDArray[np.float64]  # (n, 6)
    evaluated_objective_um: NDArray[np.float64]  # (n,)
    evaluated_feasible: NDArray[np.bool_]  # (n,)
    panel_factors: dict[str, Any] = field(default_factory=dict)
    summary: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (without the envelope)."""
        return dict(self.summary)

    def plot(self, *, ax=None):  # noqa: ANN001, ANN201
        """The Kp map (:func:`feeddrive.plot.tune.plot_tune_map`)."""
        from feeddrive.plot.tune import plot_tune_map

        return plot_tune_map(self, which="kp", ax=ax)


# ------------------------------------------------------------------ conversions
def to_panel(machine: Any, settings: NDArray[np.float64]) -> dict[str, dict[str, float]]:
    """Panel and conventional settings per axis of one row (layout :data:`PARAMS`)."""
    from feeddrive.machine import derived, units

    s = np.asarray(settings, dtype=float)
    out = {}
    for i, a in enumerate(AXES):
        ax = machine.axis(a)
        k1 = derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac)
        kg = derived.kg_m_per_rad(ax.transmission)
        g = units.conventional_to_gains(kv_per_s=float(s[i]), td_s=float(s[2 + i]),
                                        ff_percent=float(s[4 + i]), k1_rad_per_v_s=k1,
                                        kg_m_per_rad=kg)
        p = units.gains_to_panel(g, kc_v_per_bit=derived.kc_v_per_bit(machine.dac),
                                 umax_v=machine.dac.umax_v, fmax_mm_min=machine.cnc.fmax_mm_min)
        out[a] = {"kp": p.kp, "kd": p.kd, "kff": p.kff, "kv_per_s": float(s[i]),
                  "position_gain_0_01_per_s": fanuc_position_gain(float(s[i])),
                  "td_s": float(s[2 + i]), "ff_percent": float(s[4 + i])}
    return out


def current_settings(machine: Any) -> NDArray[np.float64]:
    """The machine's present controller settings as one row (layout :data:`PARAMS`)."""
    from feeddrive.machine import derived, units

    s = np.zeros(len(PARAMS))
    for i, a in enumerate(AXES):
        ax = machine.axis(a)
        conv = units.gains_to_conventional(
            derived.loop_gains(machine, a),
            k1_rad_per_v_s=derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac),
            kg_m_per_rad=derived.kg_m_per_rad(ax.transmission))
        s[i], s[2 + i], s[4 + i] = conv.kv_per_s, conv.td_s, conv.ff_percent
    return s


def violation(ev: dict[str, NDArray], problem: TuneProblem, floors: Floors) -> NDArray:
    zmin = max(floors.damping_ratio, 1e-12)
    v = np.maximum(0.0, (floors.damping_ratio - ev["damping_ratio"]) / zmin).sum(axis=1)
    v = v + np.maximum(0.0, ev["peak_current_a"].max(axis=1) / problem.imax_a - 1.0)
    v = v + 0.1 * ev["current_limited"] + 0.1 * ev["dac_saturated"]
    v = v + np.maximum(0.0, ev["accel_m_s2"] / problem.accel_limit_m_s2[None, :] - 1.0).sum(1)
    v = np.where(ev["diverged"] | ~np.isfinite(ev["objective_um"]), 1e6, v)
    return v
