"""The summary of a ``feeddrive tune`` run (:mod:`feeddrive.tune.search`): the recommendation's
margins, the pick among the evaluated sets, the binding constraint, the ``--json``
document and the thesis's tuning strategies checked against it.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.errors import ComputationError
from feeddrive.tune.objective import TuneProblem
from feeddrive.tune.settings import AXES, PARAM_COLUMNS, TuneSettings, to_panel, violation

__all__ = ["pick_recommendation", "summary_document"]


def _margins(machine: Any, st: TuneSettings, s: NDArray[np.float64]) -> dict[str, Any]:
    from feeddrive.drive.model import analyze, drive_model

    panel = to_panel(machine, s)
    out: dict[str, Any] = {"gain_margin_db": {}, "phase_margin_deg": {}, "stable": {}}
    for a in AXES:
        p = panel[a]
        an = analyze(drive_model(machine, a, kp=p["kp"], kd=p["kd"], kff=p["kff"],
                                 sampled=True, inertia=st.inertia))
        out["gain_margin_db"][a] = float(an.gain_margin_db)
        out["phase_margin_deg"][a] = float(an.phase_margin_deg)
        out["stable"][a] = bool(an.stable)
    gm = min(out["gain_margin_db"].values())
    pm = min(out["phase_margin_deg"].values())
    out["ok"] = bool(all(out["stable"].values()) and gm >= st.floors.gain_margin_db
                     and pm >= st.floors.phase_margin_deg)
    return out


def pick_recommendation(machine: Any, st: TuneSettings, all_s: NDArray, all_obj: NDArray,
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


def summary_document(machine: Any, st: TuneSettings, problem: TuneProblem, all_s: NDArray,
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
        name = PARAM_COLUMNS[c][0] + ("" if st.bounds.matched else f".{AXES[PARAM_COLUMNS[c][1]]}")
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
        "current_feasible": bool(violation({k: v[cur:cur + 1] for k, v in evs.items()},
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
