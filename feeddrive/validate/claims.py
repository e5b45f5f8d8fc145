"""The thesis's simulation and experiment claims checked by running the studies.

Part of :func:`feeddrive.validate.report.validate_thesis`. :func:`run_studies` runs the cases
of sec. 4.5-4.7 once; :func:`claim_rows` turns every line of
``data/thesis/simulation-claims.csv`` into a :class:`feeddrive.validate.report.Row` whose
``ours`` is read from those study results (never typed in), with the criterion in the
reason. The measurements (tables 5.4-5.5) are in :mod:`feeddrive.validate.tables`.

The criteria of each claim are in :mod:`feeddrive.validate.evaluators`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from feeddrive.errors import InputError
from feeddrive.validate.evaluators import EVALUATORS, KP_2000, KP_15000
from feeddrive.validate.report import Row, StudyRows, read_thesis_csv, verdict
from feeddrive.validate.tables import QUOTA_KPY, quota_rectangle

__all__ = ["run_studies", "claim_rows", "CORNER_SETTINGS_5_5", "KD_KFF_STUDIES"]


#: sec. 5.5 as printed: settings 1-4 (Kd, Kff); setting 4 has Kd = 0 there (sec. 4.7: 10)
CORNER_SETTINGS_5_5 = ((0.0, 0.0), (10.0, 0.0), (10.0, 0.1), (0.0, 0.08))


def _circle_revolutions(quick: bool) -> float:
    return 0.5 if quick else 1.0


#: the studies whose settings hold a Kd or Kff of the text (run again for a second reading)
KD_KFF_STUDIES = ("positioning", "speed_step", "speed_step_ideal", "speed_step_10",
                  "circle_kd1", "corner_outer", "corner_outer_ideal", "corner_inner")


def run_studies(machine: Any, *, quick: bool = False, progress: bool = False,
                kd_reading: str = "eq-3.23", kff_reading: str = "eq-3.23",
                only: tuple[str, ...] | None = None) -> tuple[dict[str, Any], list[str]]:
    """Run the thesis's cases; returns (name -> study result, notes).

    ``positioning`` (200 mm rapid move, Kp = 20480, Kd = 0 with the Kd = 10 companion),
    ``speed_step`` (1 rad/s; ``speed_step_ideal`` in the linear loop, ``speed_step_10``
    at 10 rad/s), ``circle``, ``circle_kpy15``, ``circle_kd1`` (R = 30 mm,
    F = 2000 mm/min, Kp = 2730.7), ``quota_rectangle`` (dicts of :func:`quota_rectangle`
    for table 5.4's Kpy, ``nonlinear`` and ``ideal``), ``corner_outer`` and
    ``corner_inner`` (F = 15000, Kp = 20480; the outer runs exact stop and continuous mode,
    for the Kff claims; the inner run's requested set is sec. 5.5's
    setting 4, Kd = 0, Kff = 0.08) and ``corner_outer_ideal`` (the outer case, linear
    loop). The corner runs are left out, with a note, when :mod:`feeddrive.studies.corner`
    is missing.

    The text's Kd and Kff (10, 1, 0.1, 0.08) are read with ``kd_reading`` and
    ``kff_reading`` (:mod:`feeddrive.studies.readings`); the result holds them under the
    key ``"readings"``. ``only``: run just these studies (e.g. :data:`KD_KFF_STUDIES`).
    """
    from feeddrive.studies.circle import CircleSettings, circle_study
    from feeddrive.studies.positioning import THESIS, run_positioning
    from feeddrive.studies.readings import panel_for_readings

    def panel(kd: float, kff: float = 0.0) -> tuple[float, float]:
        return panel_for_readings(machine, kd=kd, kff=kff, kd_reading=kd_reading,
                                  kff_reading=kff_reading)

    kd10 = panel(THESIS["kd_removing_oscillation"])[0]
    rev = _circle_revolutions(quick)
    jobs: list[tuple[str, Callable[[], Any]]] = [
        ("positioning", lambda: run_positioning(machine, kp=KP_15000, kd=0.0, kff=0.0,
                                                kd_companion=kd10)),
        ("speed_step", lambda: run_positioning(machine, kp=KP_15000, kd=0.0, kff=0.0,
                                               speed_step_rad_s=1.0, kd_companion=kd10)),
        # the same step in the linear loop, and a step above the encoder's velocity
        # resolution: what the 1 rad/s step's verdict owes to the 4 µm encoder
        ("speed_step_ideal", lambda: run_positioning(
            machine, kp=KP_15000, kd=0.0, kff=0.0, speed_step_rad_s=1.0, ideal=True,
            kd_companion=kd10)),
        ("speed_step_10", lambda: run_positioning(
            machine, kp=KP_15000, kd=0.0, kff=0.0, speed_step_rad_s=10.0, kd_companion=kd10)),
        ("circle", lambda: circle_study(machine, CircleSettings(
            kp=KP_2000, kd=0.0, kff=0.0, revolutions=rev))),
        ("circle_kpy15", lambda: circle_study(machine, CircleSettings(
            kp=KP_2000, kpy=1.5 * KP_2000, kd=0.0, kff=0.0, revolutions=rev))),
        ("circle_kd1", lambda: circle_study(machine, CircleSettings(
            kp=KP_2000, kd=panel(1.0)[0], kff=0.0, revolutions=rev))),
        ("quota_rectangle", lambda: {
            "nonlinear": [quota_rectangle(machine, kpy=k) for k in QUOTA_KPY],
            "ideal": [quota_rectangle(machine, kpy=k, ideal=True) for k in QUOTA_KPY]}),
    ]
    notes: list[str] = []
    try:
        from feeddrive.studies.corner import corner_study
        from feeddrive.studies.corner_settings import CornerSettings
    except ImportError:
        notes.append("corner rows left out: feeddrive.studies.corner is not available")
    else:
        read = {"kd_reading": kd_reading, "kff_reading": kff_reading}
        kd4, kff4 = panel(*CORNER_SETTINGS_5_5[3])
        jobs += [
            ("corner_outer", lambda: corner_study(machine, CornerSettings(
                kp=KP_15000, kd=0.0, kff=0.0, corner="outer", mode="both", **read))),
            ("corner_outer_ideal", lambda: corner_study(machine, CornerSettings(
                kp=KP_15000, kd=0.0, kff=0.0, corner="outer", ideal=True, **read))),
            ("corner_inner", lambda: corner_study(machine, CornerSettings(
                kp=KP_15000, kd=kd4, kff=kff4, corner="inner", **read))),
        ]
    if only is not None:
        jobs = [(name, job) for name, job in jobs if name in only]
    from tqdm import tqdm

    out: dict[str, Any] = {"readings": {"kd": kd_reading, "kff": kff_reading}}
    for name, job in tqdm(jobs, desc="studies", disable=not progress, leave=False):
        out[name] = job()
    return out, notes


_NEEDS = {"positioning": "positioning", "speed step": "speed_step", "circle": "circle",
          "corner": "corner_outer", "interpolation": None}


def _claims(machine: Any, studies: dict[str, Any], notes: list[str]) -> list[dict[str, Any]]:
    """Each claim's CSV record and evaluation (ours, unit, ok, reason) on ``studies``."""
    out = []
    for rec in read_thesis_csv("simulation-claims.csv"):
        cid = rec["id"]
        if cid == "exp-circle":
            continue
        ev = EVALUATORS.get(cid)
        if ev is None:
            raise InputError(f"thesis/simulation-claims.csv: claim {cid!r} has no evaluator "
                             "in feeddrive.validate.claims")
        need = {"exp-corner": "corner_inner", "exp-kpy-model": "quota_rectangle"}.get(
            cid, _NEEDS.get(rec["study"]))
        if need is not None and need not in studies:
            notes.append(f"claim {cid} left out: study {need} was not run")
            continue
        ours, unit, ok, reason = ev(studies, machine)
        if isinstance(ours, float) and not math.isfinite(ours):
            ours = None
        out.append({"rec": rec, "ours": ours, "unit": unit, "ok": bool(ok), "reason": reason})
    return out


def claim_rows(machine: Any, *, quick: bool = False, progress: bool = False,
               studies: dict[str, Any] | None = None,
               second: tuple[str, str] | None = ("x1000", "fraction")) -> StudyRows:
    """One row per claim of ``simulation-claims.csv`` (``studies``: reuse results).

    Kd and Kff are read as eq. 3.23 defines them; with ``second`` = (kd_reading,
    kff_reading), the studies that hold the text's Kd or Kff (:data:`KD_KFF_STUDIES`) run
    again under that reading and every claim row carries its verdict under it too
    (:attr:`Row.second`). ``exp-circle`` is evaluated by :func:`table_5_5_rows`. Claims
    whose study is not available are left out with a note.
    """
    from feeddrive.studies.readings import reading_label

    notes: list[str] = []
    if studies is None:
        studies, notes = run_studies(machine, quick=quick, progress=progress)
    first = _claims(machine, studies, notes)
    other: dict[str, dict[str, Any]] = {}
    if second is not None:
        again, _ = run_studies(machine, quick=quick, progress=progress, kd_reading=second[0],
                               kff_reading=second[1], only=KD_KFF_STUDIES)
        other = {c["rec"]["id"]: c for c in _claims(machine, {**studies, **again}, [])}
    rows = []
    for c in first:
        rec = c["rec"]
        thesis: Any = float(rec["value"]) if rec["value"] else rec["claim"]
        alt = other.get(rec["id"])
        rows.append(Row(id=rec["id"], kind="claim",
                        quantity=f"{rec['claim']} ({rec['setting']})", source=rec["source"],
                        thesis=thesis, ours=c["ours"], unit=rec["unit"] or c["unit"],
                        verdict=verdict(c["ok"]), reason=c["reason"],
                        second=None if alt is None else {
                            "reading": reading_label(*second), "kd_reading": second[0],
                            "kff_reading": second[1], "ours": alt["ours"],
                            "verdict": verdict(alt["ok"]), "reason": alt["reason"]}))
    return StudyRows(rows=rows, studies=studies, notes=notes)
