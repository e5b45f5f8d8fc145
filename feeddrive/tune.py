"""Recommend Kp, Kd, Kff per axis from simulation (``feeddrive tune``).

Search
------
The settings of X and Y are searched in conventional units (:mod:`feeddrive.units`):
loop gain Kv [1/s], derivative time Td [s] and feed-forward [% of the ideal 1/(K1 Kg)],
inside a box :class:`SearchBounds` (a bound with ``lo == hi`` fixes that parameter;
``matched=True`` gives Y the settings of X). Every set is scored by
:func:`feeddrive.tune_objective.evaluate` (the worst test's contour-error measure [µm]).

1. Grid maps (each one vectorised batch): Kv_x x Kv_y at the current Td, feed-forward;
   then Td x feed-forward (both axes) at the best feasible Kv pair of the first map.
2. :func:`scipy.optimize.differential_evolution` (bounded, ``vectorized=True``: each
   generation is one batch; seeded, so reproducible), started from the best grid
   points, on the objective plus a penalty proportional to the constraint violation;
   then a batch compass search from its result (one batch of 2N neighbours per step).
3. The recommendation is the best **feasible** set of all that were evaluated (grid and
   optimiser alike, so never worse than a grid point) whose stability margins pass.

Constraints (:class:`Floors`): peak motor current <= Imax (and the current clamp never
engaged), no DAC saturation, damping ratio ``(1 + Kv Td) / (2 sqrt(Kv tau))`` >= the
floor on each axis (1.0 by default: no oscillation of the dominant pair), table
acceleration <= the axis's rapid acceleration of the preset, and gain and phase margins
of :func:`feeddrive.model.analyze` (open loop with one CNC period of delay, Pade) above
their floors. The margins cost a python-control analysis (~0.3 s per axis), so they are
checked on the candidates in the order of their objective rather than inside the search;
the damping floor (a closed form) usually binds first.

``binding`` is the constraint with the least relative slack when that slack is below
``binding_tolerance`` (3 %), else ``None`` (then ``at_bounds`` says which search bounds
the recommendation sits on).

References
----------
Thesis sec. 4.6-4.7 and 5.5 (the strategies checked in ``checks``), eq. 3.23 (units).
"""

from __future__ import annotations

import logging
import math
import sys
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import ComputationError, InputError
from feeddrive.tune_objective import (
    OBJECTIVES,
    PARAMS,
    TuneProblem,
    TuneTest,
    build_problem,
    evaluate_chunk,
)

__all__ = ["SearchBounds", "Floors", "TuneSettings", "TuneResult", "tune", "evaluate_sets",
           "to_panel", "fanuc_position_gain"]

log = logging.getLogger(__name__)

AXES = ("x", "y")
#: a column of PARAMS -> (quantity, axis index)
_COLS = {0: ("kv_per_s", 0), 1: ("kv_per_s", 1), 2: ("td_s", 0), 3: ("td_s", 1),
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
        return [getattr(self, _COLS[c][0]) for c in range(len(PARAMS))]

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
    inertia : {"motor", "total"}
        Inertia of the speed loop (``"motor"``: the thesis's tau = 3.0 ms).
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
    inertia: str = "motor"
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
        if self.inertia not in ("motor", "total"):
            raise InputError(f"inertia: expected one of motor, total, got {self.inertia!r}")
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
        """The Kp map (:func:`feeddrive.plot_tune.plot_tune_map`)."""
        from feeddrive.plot_tune import plot_tune_map

        return plot_tune_map(self, which="kp", ax=ax)


# ------------------------------------------------------------------ conversions
def to_panel(machine: Any, settings: NDArray[np.float64]) -> dict[str, dict[str, float]]:
    """Panel and conventional settings per axis of one row (layout :data:`PARAMS`)."""
    from feeddrive import derived, units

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


def _current(machine: Any) -> NDArray[np.float64]:
    from feeddrive import derived, units

    s = np.zeros(len(PARAMS))
    for i, a in enumerate(AXES):
        ax = machine.axis(a)
        conv = units.gains_to_conventional(
            derived.loop_gains(machine, a),
            k1_rad_per_v_s=derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac),
            kg_m_per_rad=derived.kg_m_per_rad(ax.transmission))
        s[i], s[2 + i], s[4 + i] = conv.kv_per_s, conv.td_s, conv.ff_percent
    return s


# ------------------------------------------------------------------ evaluation
def evaluate_sets(problem: TuneProblem, settings: NDArray[np.float64], *,
                  chunk_size: int = 64, executor: Any = None,
                  progress: Any = None) -> dict[str, NDArray]:
    """:func:`feeddrive.tune_objective.evaluate` in chunks through an executor.

    The rows are cut into chunks of ``chunk_size`` (each one simulator batch), run by
    ``executor`` (:mod:`metro.executor`; default in-process) and joined in order.
    """
    from metro.executor import SerialExecutor, chunk_slices

    s = np.atleast_2d(np.asarray(settings, dtype=float))
    slices = chunk_slices(s.shape[0], chunk_size)
    ex = executor or SerialExecutor()

    def tick(_n: int, idx_iter=iter(slices)) -> None:  # noqa: B008 - one iterator per call
        if progress is not None:
            progress(len(next(idx_iter)))

    parts = ex.map(evaluate_chunk, [(problem, s[idx]) for idx in slices], progress=tick)
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def _violation(ev: dict[str, NDArray], problem: TuneProblem, floors: Floors) -> NDArray:
    zmin = max(floors.damping_ratio, 1e-12)
    v = np.maximum(0.0, (floors.damping_ratio - ev["damping_ratio"]) / zmin).sum(axis=1)
    v = v + np.maximum(0.0, ev["peak_current_a"].max(axis=1) / problem.imax_a - 1.0)
    v = v + 0.1 * ev["current_limited"] + 0.1 * ev["dac_saturated"]
    v = v + np.maximum(0.0, ev["accel_m_s2"] / problem.accel_limit_m_s2[None, :] - 1.0).sum(1)
    v = np.where(ev["diverged"] | ~np.isfinite(ev["objective_um"]), 1e6, v)
    return v


# ------------------------------------------------------------------ the search
def tune(machine: Any, settings: TuneSettings | None = None, *, executor: Any = None,
         progress: bool = False) -> TuneResult:
    """Search the controller settings of X and Y (module docstring).

    Parameters
    ----------
    machine : feeddrive.params.Machine
    settings : TuneSettings, optional
    executor : metro.executor.Executor, optional
        Where the sweep chunks run (default: in this process).
    progress : bool
        tqdm progress bar on stderr (parameter sets simulated).

    Returns
    -------
    TuneResult

    Raises
    ------
    InputError
        Bad settings.
    ComputationError
        No evaluated set meets the constraints.

    Example
    -------
    >>> from feeddrive.params import load_machine
    >>> st = TuneSettings(tests=(TuneTest(radius_mm=5, feed_mm_min=3000),), ideal=True,
    ...     bounds=SearchBounds(kv_per_s=(20, 120), td_s=(0, 0), ff_percent=(0, 0),
    ...     matched=True), grid_n=3, maxiter=3, popsize=5)
    >>> r = tune(load_machine("mazak-stx48"), st)
    >>> r.to_dict()["constraints"]["binding"]
    'damping_ratio'
    """
    st = settings or TuneSettings()
    bnd = st.bounds
    problem = build_problem(machine, st.tests, objective=st.objective, ideal=st.ideal,
                            inertia=st.inertia, kv_min_per_s=bnd.kv_per_s[0],
                            accel_max_m_s2=st.floors.accel_max_m_s2)
    current = _current(machine)
    free = bnd.free()
    n_grid = st.grid_n
    n_total = 1 + n_grid * n_grid * 2 + ((st.maxiter + 1) * st.popsize
                                          + st.polish_iter * 2 * len(free)) * bool(free)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n_total, file=sys.stderr, unit="set", leave=False)
    tick = bar.update if bar is not None else None
    store: dict[str, list] = {"s": [], "obj": [], "viol": [], "ev": []}

    def run(s: NDArray[np.float64]) -> dict[str, NDArray]:
        ev = evaluate_sets(problem, s, chunk_size=st.chunk_size, executor=executor,
                           progress=tick)
        store["s"].append(np.asarray(s, dtype=float))
        store["obj"].append(ev["objective_um"])
        store["viol"].append(_violation(ev, problem, st.floors))
        store["ev"].append(ev)
        return ev

    try:
        run(current[None, :])
        maps = _grid_maps(st, current, run, problem)
        if free:
            _optimise(st, free, current, run, store)
    finally:
        if bar is not None:
            bar.close()
    all_s = np.concatenate(store["s"])
    all_obj = np.concatenate(store["obj"])
    all_viol = np.concatenate(store["viol"])
    evs = {k: np.concatenate([e[k] for e in store["ev"]]) for k in store["ev"][0]}
    in_box = bnd.contains(all_s)
    feasible = (all_viol == 0) & np.isfinite(all_obj)
    rec_idx, margins = _pick(machine, st, all_s, all_obj, feasible & in_box)
    summary = _summary(machine, st, problem, all_s, all_obj, evs, rec_idx, margins, free)
    one = to_panel(machine, np.ones(len(PARAMS)))
    base = to_panel(machine, np.array([1.0, 1.0, 0.0, 0.0, 0.0, 0.0]))
    factors = {"kp_per_kv": {a: base[a]["kp"] for a in AXES},
               "kd_per_td_kp": one["x"]["kd"] / one["x"]["kp"],
               "kff_per_ff": {a: one[a]["kff"] for a in AXES}}
    return TuneResult(settings=st, machine=machine.name, maps=maps, panel_factors=factors,
                      recommended_settings=all_s[rec_idx], current_settings=current,
                      evaluated=all_s, evaluated_objective_um=all_obj,
                      evaluated_feasible=feasible & in_box, summary=summary)


def _linspace(lo: float, hi: float, n: int) -> NDArray[np.float64]:
    return np.array([lo]) if hi == lo else np.linspace(lo, hi, n)


def _grid_maps(st: TuneSettings, current: NDArray, run: Any, problem: TuneProblem
               ) -> tuple[TuneMap, ...]:
    bnd = st.bounds
    n = st.grid_n
    td0 = np.clip(current[2:4], *bnd.td_s)
    ff0 = np.clip(current[4:6], *bnd.ff_percent)
    if bnd.matched:
        td0[:] = td0[0]
        ff0[:] = ff0[0]
    kv = _linspace(*bnd.kv_per_s, n)
    gx, gy = np.meshgrid(kv, kv, indexing="ij")
    s1 = np.zeros((gx.size, 6))
    s1[:, 0], s1[:, 1] = gx.ravel(), gy.ravel()
    s1[:, 2:4], s1[:, 4:6] = td0, ff0
    ev1 = run(s1)
    ok1 = (_violation(ev1, problem, st.floors) == 0) & np.isfinite(ev1["objective_um"])
    ok1 &= bnd.contains(s1)
    if ok1.any():
        best = s1[np.flatnonzero(ok1)[np.argmin(ev1["objective_um"][ok1])]]
    else:  # no feasible Kv pair: take the smallest violation
        best = s1[np.argmin(_violation(ev1, problem, st.floors))]
    m1 = TuneMap(name="kp", u_label="kv_x", v_label="kv_y", u=kv, v=kv, settings=s1,
                 objective_um=ev1["objective_um"].reshape(kv.size, kv.size),
                 feasible=ok1.reshape(kv.size, kv.size))
    td = _linspace(*bnd.td_s, n)
    ff = _linspace(*bnd.ff_percent, n)
    gt, gf = np.meshgrid(td, ff, indexing="ij")
    s2 = np.zeros((gt.size, 6))
    s2[:, 0:2] = best[0:2]
    s2[:, 2] = s2[:, 3] = gt.ravel()
    s2[:, 4] = s2[:, 5] = gf.ravel()
    ev2 = run(s2)
    ok2 = (_violation(ev2, problem, st.floors) == 0) & np.isfinite(ev2["objective_um"])
    ok2 &= bnd.contains(s2)
    m2 = TuneMap(name="kd_kff", u_label="td", v_label="ff", u=td, v=ff, settings=s2,
                 objective_um=ev2["objective_um"].reshape(td.size, ff.size),
                 feasible=ok2.reshape(td.size, ff.size))
    return (m1, m2)


def _optimise(st: TuneSettings, free: list, current: NDArray, run: Any,
              store: dict[str, list]) -> None:
    from scipy.optimize import differential_evolution

    bnd = st.bounds
    all_s = np.concatenate(store["s"])
    all_obj = np.concatenate(store["obj"])
    all_viol = np.concatenate(store["viol"])
    ok = (all_viol == 0) & np.isfinite(all_obj) & bnd.contains(all_s)
    finite = np.isfinite(all_obj) & (all_viol < 1e6)
    scale = float(np.median(all_obj[finite])) if finite.any() else 1.0
    penalty = 1e3 * max(scale, 1e-6)
    # fixed columns: the (clipped, matched) current value
    template = np.array([min(max(current[c], lo), hi)
                         for c, (lo, hi) in enumerate(bnd.column_bounds())])
    if bnd.matched:
        template[1], template[3], template[5] = template[0], template[2], template[4]

    def expand(z: NDArray[np.float64]) -> NDArray[np.float64]:  # z (S, N) in [0, 1]
        s = np.repeat(template[None, :], z.shape[0], axis=0)
        for j, (cols, lo, hi) in enumerate(free):
            for c in cols:
                s[:, c] = lo + z[:, j] * (hi - lo)
        return s

    def contract(s: NDArray[np.float64]) -> NDArray[np.float64]:
        z = np.empty((s.shape[0], len(free)))
        for j, (cols, lo, hi) in enumerate(free):
            z[:, j] = (s[:, cols[0]] - lo) / (hi - lo)
        return np.clip(z, 0.0, 1.0)

    def fun(zt: NDArray[np.float64]) -> NDArray[np.float64]:
        z = np.atleast_2d(zt.T) if zt.ndim > 1 else zt[None, :]
        run(expand(z))
        obj, viol = store["obj"][-1], store["viol"][-1]
        return np.where(np.isfinite(obj), obj, penalty) + penalty * viol

    rng = np.random.default_rng(st.seed)
    pop = st.popsize
    seeds = all_s[ok][np.argsort(all_obj[ok])][: max(1, pop // 3)] if ok.any() else all_s[:0]
    init = rng.random((pop, len(free)))
    if seeds.size:
        init[: seeds.shape[0]] = contract(seeds)
    res = differential_evolution(fun, [(0.0, 1.0)] * len(free), vectorized=True,
                                 updating="deferred", maxiter=st.maxiter, popsize=pop,
                                 init=init, tol=1e-4, seed=st.seed, polish=False)
    # batch compass polish (each step one batch of 2N points): DE locates the basin, this
    # walks to the constraint boundary or the minimum to 0.1 % of the range
    z, fz = np.asarray(res.x, dtype=float), float(res.fun)
    step = 0.05
    n = len(free)
    for _ in range(st.polish_iter):
        cand = np.clip(np.concatenate([z + step * np.eye(n), z - step * np.eye(n)]), 0.0, 1.0)
        f = fun(cand.T)
        k = int(np.argmin(f))
        if f[k] < fz:
            z, fz = cand[k], float(f[k])
        else:
            step /= 2.0


def _margins(machine: Any, st: TuneSettings, s: NDArray[np.float64]) -> dict[str, Any]:
    from feeddrive.model import analyze, drive_model

    panel = to_panel(machine, s)
    out: dict[str, Any] = {"gain_margin_db": {}, "phase_margin_deg": {}, "stable": {}}
    for a in AXES:
        p = panel[a]
        an = analyze(drive_model(machine, a, kp=p["kp"], kd=p["kd"], kff=p["kff"], delay=True,
                                 inertia=st.inertia))
        out["gain_margin_db"][a] = float(an.gain_margin_db)
        out["phase_margin_deg"][a] = float(an.phase_margin_deg)
        out["stable"][a] = bool(an.stable)
    gm = min(out["gain_margin_db"].values())
    pm = min(out["phase_margin_deg"].values())
    out["ok"] = bool(all(out["stable"].values()) and gm >= st.floors.gain_margin_db
                     and pm >= st.floors.phase_margin_deg)
    return out


def _pick(machine: Any, st: TuneSettings, all_s: NDArray, all_obj: NDArray,
          ok: NDArray) -> tuple[int, dict[str, Any]]:
    order = np.flatnonzero(ok)[np.argsort(all_obj[ok], kind="stable")]
    checked: dict[tuple, dict[str, Any]] = {}
    for idx in order[:12]:
        key = tuple(np.round(all_s[idx, :4], 12))
        if key not in checked:
            checked[key] = _margins(machine, st, all_s[idx])
        if checked[key]["ok"]:
            return int(idx), checked[key]
    raise ComputationError(
        "tune: no evaluated setting meets the constraints (damping, current, DAC, "
        "acceleration, margins); widen the search bounds or lower the floors")


def _binding(st: TuneSettings, problem: TuneProblem, ev: dict[str, Any],
             margins: dict[str, Any]) -> tuple[str | None, dict[str, float]]:
    fl = st.floors
    slack = {
        "damping_ratio": float(np.min(ev["damping_ratio"]) / fl.damping_ratio - 1.0)
        if fl.damping_ratio > 0 else math.inf,
        "peak_current": float(1.0 - np.max(ev["peak_current_a"]) / problem.imax_a),
        "dac_saturation": 0.0 if ev["dac_saturated"] else 1.0,
        "acceleration": float(np.min(1.0 - ev["accel_m_s2"] / problem.accel_limit_m_s2)),
        "gain_margin": (min(margins["gain_margin_db"].values()) / fl.gain_margin_db - 1.0)
        if fl.gain_margin_db > 0 else math.inf,
        "phase_margin": (min(margins["phase_margin_deg"].values()) / fl.phase_margin_deg - 1.0)
        if fl.phase_margin_deg > 0 else math.inf,
    }
    name = min(slack, key=lambda k: slack[k])
    return (name if slack[name] <= st.binding_tolerance else None), slack


def _summary(machine: Any, st: TuneSettings, problem: TuneProblem, all_s: NDArray,
             all_obj: NDArray, evs: dict[str, NDArray], rec: int, margins: dict[str, Any],
             free: list) -> dict[str, Any]:
    cur = 0  # the current settings were evaluated first
    ev_rec = {k: v[rec] for k, v in evs.items()}
    labels = [t.label for t in st.tests]

    def block(i: int) -> dict[str, Any]:
        d: dict[str, Any] = to_panel(machine, all_s[i])
        d["objective_um"] = float(all_obj[i])
        d["per_test_um"] = {lab: float(evs["per_test_um"][i, j]) for j, lab in enumerate(labels)}
        return d

    binding, slack = _binding(st, problem, ev_rec, margins)
    lo_hi = st.bounds.column_bounds()
    at_bounds = []
    for cols, lo, hi in free:
        c = cols[0]
        name = _COLS[c][0] + ("" if st.bounds.matched else f".{AXES[_COLS[c][1]]}")
        for side, val in (("low", lo), ("high", hi)):
            if abs(all_s[rec, c] - val) <= 0.01 * (hi - lo):
                at_bounds.append(f"{name}:{side}")
    del lo_hi
    cur_obj, rec_obj = float(all_obj[cur]), float(all_obj[rec])
    constraints = {
        "peak_current_a": {a: float(ev_rec["peak_current_a"][i]) for i, a in enumerate(AXES)},
        "imax_a": problem.imax_a,
        "current_limit_reached": bool(ev_rec["current_limited"]),
        "dac_saturated": bool(ev_rec["dac_saturated"]),
        "damping_ratio": {a: float(ev_rec["damping_ratio"][i]) for i, a in enumerate(AXES)},
        "acceleration_m_s2": {a: float(ev_rec["accel_m_s2"][i]) for i, a in enumerate(AXES)},
        "acceleration_limit_m_s2": {a: float(problem.accel_limit_m_s2[i])
                                    for i, a in enumerate(AXES)},
        "gain_margin_db": margins["gain_margin_db"],
        "phase_margin_deg": margins["phase_margin_deg"],
        "floors": st.floors.to_dict(),
        "slack": slack,
        "binding": binding,
        "at_bounds": at_bounds,
    }
    doc: dict[str, Any] = {
        "machine": machine.name,
        "settings": st.to_dict(),
        "objective": st.objective,
        "recommended": block(rec),
        "current": block(cur),
        "improvement_percent": (100.0 * (1.0 - rec_obj / cur_obj)
                                if math.isfinite(cur_obj) and cur_obj > 0 else None),
        "current_feasible": bool(_violation({k: v[cur:cur + 1] for k, v in evs.items()},
                                            problem, st.floors)[0] == 0),
        "constraints": constraints,
        "search": {"n_evaluated": int(all_s.shape[0]),
                   "n_free": len(free), "method": "grid maps + differential_evolution",
                   "tau_s": {a: float(problem.tau_s[i]) for i, a in enumerate(AXES)}},
    }
    doc["checks"] = _checks(st, doc)
    return doc


def _checks(st: TuneSettings, doc: dict[str, Any]) -> list[dict[str, Any]]:
    """The thesis's rules of thumb, set against what the search found."""
    rec, cur = doc["recommended"], doc["current"]
    kinds = {t.kind for t in st.tests}
    b = st.bounds
    out = []
    kd_found = min(rec["x"]["kd"], rec["y"]["kd"])
    out.append({"rule": "Kd > 0 for fast positioning (sec. 4.5)",
                "found": f"Kd x/y = {rec['x']['kd']:.4g}/{rec['y']['kd']:.4g} "
                         f"(Td {rec['x']['td_s'] * 1e3:.3g}/{rec['y']['td_s'] * 1e3:.3g} ms)",
                "applies": b.td_s[1] > b.td_s[0],
                "agree": bool(kd_found > 0)})
    ratio = rec["y"]["kv_per_s"] / rec["x"]["kv_per_s"]
    ratio0 = cur["y"]["kv_per_s"] / cur["x"]["kv_per_s"]
    matched = abs(ratio - 1.0) < 0.05
    adjusted = abs(ratio - ratio0) > 0.05
    out.append({"rule": "matched (or per-axis adjusted) Kp for contouring (sec. 4.6)",
                "found": f"Kv_y/Kv_x = {ratio:.3f} (current {ratio0:.3f}): "
                         + ("matched" if matched else "adjusted" if adjusted else "unchanged"),
                "applies": bool(kinds & {"circle", "program"}) and not b.matched
                and b.kv_per_s[1] > b.kv_per_s[0],
                "agree": bool(matched or adjusted)})
    out.append({"rule": "Kd > 0 and Kff > 0 for corners (sec. 4.7, 5.5)",
                "found": f"Kd x/y = {rec['x']['kd']:.4g}/{rec['y']['kd']:.4g}, "
                         f"Kff x/y = {rec['x']['kff']:.4g}/{rec['y']['kff']:.4g}",
                "applies": "corner" in kinds and b.td_s[1] > b.td_s[0]
                and b.ff_percent[1] > b.ff_percent[0],
                "agree": bool(kd_found > 0 and min(rec["x"]["kff"], rec["y"]["kff"]) > 0)})
    return out
