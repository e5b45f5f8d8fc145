"""Recommend Kp, Kd, Kff per axis from simulation (``feeddrive tune``).

Search
------
The settings of X and Y are searched in conventional units (:mod:`feeddrive.machine.units`):
loop gain Kv [1/s], derivative time Td [s] and feed-forward [% of the ideal 1/(K1 Kg)],
inside a box :class:`SearchBounds` (a bound with ``lo == hi`` fixes that parameter;
``matched=True`` gives Y the settings of X). Every set is scored by
:func:`feeddrive.tune.objective.evaluate` (the worst test's contour-error measure [µm]).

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
of :func:`feeddrive.drive.model.analyze` (the sampled loop as simulated, ZOH at Ts) above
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
import sys
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.tune.objective import (
    PARAMS,
    TuneProblem,
    build_problem,
    evaluate_chunk,
)
from feeddrive.tune.report import pick_recommendation, summary_document
from feeddrive.tune.settings import (
    AXES,
    Floors,
    SearchBounds,
    TuneMap,
    TuneResult,
    TuneSettings,
    current_settings,
    fanuc_position_gain,
    to_panel,
    violation,
)

# the settings and results live in feeddrive.tune.settings; imported here for the API
__all__ = ["SearchBounds", "Floors", "TuneSettings", "TuneResult", "TuneMap", "tune",
           "evaluate_sets", "to_panel", "fanuc_position_gain"]

log = logging.getLogger(__name__)


# ------------------------------------------------------------------ evaluation
def evaluate_sets(problem: TuneProblem, settings: NDArray[np.float64], *,
                  chunk_size: int = 64, executor: Any = None,
                  progress: Any = None) -> dict[str, NDArray]:
    """:func:`feeddrive.tune.objective.evaluate` in chunks through an executor.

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


# ------------------------------------------------------------------ the search
def tune(machine: Any, settings: TuneSettings | None = None, *, executor: Any = None,
         progress: bool = False) -> TuneResult:
    """Search the controller settings of X and Y (module docstring).

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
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
    >>> from feeddrive.machine.params import load_machine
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
    current = current_settings(machine)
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
        store["viol"].append(violation(ev, problem, st.floors))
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
    rec_idx, margins = pick_recommendation(machine, st, all_s, all_obj, feasible & in_box)
    summary = summary_document(machine, st, problem, all_s, all_obj, evs, rec_idx, margins, free)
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
    ok1 = (violation(ev1, problem, st.floors) == 0) & np.isfinite(ev1["objective_um"])
    ok1 &= bnd.contains(s1)
    if ok1.any():
        best = s1[np.flatnonzero(ok1)[np.argmin(ev1["objective_um"][ok1])]]
    else:  # no feasible Kv pair: take the smallest violation
        best = s1[np.argmin(violation(ev1, problem, st.floors))]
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
    ok2 = (violation(ev2, problem, st.floors) == 0) & np.isfinite(ev2["objective_um"])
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
