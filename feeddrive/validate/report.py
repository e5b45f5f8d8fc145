"""The thesis reproduced: every number and claim of chapters 3-5 beside ours.

:func:`validate_thesis` builds one :class:`ValidationReport` with a :class:`Row` for

- every constant of ``data/thesis/chapter4-numbers.csv`` (equations 3.10-4.70 and the
  derived speed-loop and loop-gain values of docs/thesis.md), computed by
  :mod:`feeddrive.machine.derived` and :mod:`feeddrive.machine.moments`. A constant *agrees*
  when our
  value, rounded **or** truncated to the printed decimals, shows the printed digits
  (:func:`printed_agrees`; the thesis truncates some of its hand calculations:
  Ub = 85.5758 V is printed 85.57);
- every claim of ``data/thesis/simulation-claims.csv`` (sec. 4.5-4.7, 5.4-5.6), checked
  by running the studies (:mod:`feeddrive.validate.claims`): the positioning and speed
  step study, the circle study, the corner study;
- the measured quotas of table 5.4 and the table 5.5 excerpt (circle fits with
  :func:`metro.fit.circle.fit_circle`; :mod:`feeddrive.validate.tables`).

The machine data of sec. 4.1/4.3 and table 5.1 (``chapter4-inputs.csv``) are rows
too (kind ``input``): the preset must hold them to the printed digits.

A row's ``verdict`` is ``"agrees"`` or ``"differs"``; ``reason`` says in one line why
we differ (or how a value agrees, e.g. only when truncated).

References
----------
Thesis chapters 3-5 (equation and table numbers in each row's ``source``);
``docs/thesis.md`` for the reading of the units.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal, InvalidOperation
from typing import Any

from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, THESIS_ASSUMPTION, THESIS_INERTIA

__all__ = ["VERDICTS", "THESIS_ORIGINS", "KINDS", "Row", "ValidationReport", "StudyRows",
           "printed_agrees", "printed_shown", "read_thesis_csv", "preset_value", "input_rows",
           "constant_values", "constant_rows", "validate_thesis"]

VERDICTS = ("agrees", "differs")
#: where a row's ``thesis`` value comes from: printed in the text, or derived here from its data
THESIS_ORIGINS = ("printed", "derived")
KINDS = ("input", "constant", "claim", "measurement")
#: the inertia rule of the report (issue 15 item 2): every simulation (the claims) runs with
#: the total inertia; only the constants that are the thesis's own tau are computed under
#: its assumption, and say so
INERTIA_RULE = {"simulations": DEFAULT_INERTIA, "thesis_assumption": THESIS_ASSUMPTION,
                "thesis_assumption_inertia": THESIS_INERTIA,
                "thesis_assumption_rows": ["tau", "zeta_15000"]}
ROW_KEYS = ("quantity", "source", "thesis", "ours", "unit", "verdict", "reason")


# ------------------------------------------------------------------ printed digits
def _quantum(text: str) -> tuple[Decimal, Decimal]:
    try:
        target = Decimal(text.strip())
    except InvalidOperation as exc:
        raise InputError(f"printed value: expected a number, got {text!r}") from exc
    return target, Decimal(1).scaleb(target.as_tuple().exponent)


def printed_shown(value: float, text: str) -> tuple[str, str]:
    """``value`` rounded (half up) and truncated to the decimals of ``text``.

    >>> printed_shown(85.5758, "85.57")
    ('85.58', '85.57')
    """
    _, q = _quantum(text)
    v = Decimal(repr(float(value)))
    return str(v.quantize(q, ROUND_HALF_UP)), str(v.quantize(q, ROUND_DOWN))


def printed_agrees(value: float, text: str) -> bool:
    """True when ``value`` rounded or truncated to the decimals of ``text`` equals it.

    The decimals are those of the printed text, exponent included
    (``"14.9563e-4"`` has 8 decimals). Non-finite values never agree.

    >>> printed_agrees(85.5758, "85.57"), printed_agrees(85.5758, "85.56")
    (True, False)
    """
    if not math.isfinite(float(value)):
        return False
    target, _ = _quantum(text)
    return any(Decimal(s) == target for s in printed_shown(value, text))


# ------------------------------------------------------------------ rows
@dataclass(frozen=True, kw_only=True)
class Row:
    """One number or claim of the thesis beside ours.

    Parameters
    ----------
    id : str
        Stable key (the symbol of a constant, the claim id, ``t54-...``, ``t55-...``).
    kind : {"input", "constant", "claim", "measurement"}
    quantity : str
        What is compared.
    source : str
        Equation, table or section of the thesis.
    thesis : float or str or None
        The thesis's value (a number) or statement.
    ours : float or str or None
        Ours, computed (None: not reproducible).
    unit : str
        Unit of ``thesis`` and ``ours`` when numbers ("" for statements).
    verdict : {"agrees", "differs"}
    reason : str
        One line: why we differ, or how we agree.
    difference : float, optional
        ``ours - thesis`` when both are numbers.
    thesis_origin : {"printed", "derived"}
        ``"printed"``: ``thesis`` is in the text; ``"derived"``: the text prints no such
        value, ``thesis`` is computed here from the text's data (alpha, tau, K1, Kv, zeta;
        the ``origin`` column of ``chapter4-numbers.csv``).
    second : dict, optional
        A claim under the second reading of Kd and Kff (issue 15 item 4): ``reading``
        (``"Kd x1000, Kff fraction"``), ``kd_reading``, ``kff_reading``, ``ours``,
        ``verdict``, ``reason``. The row's own ``ours``/``verdict`` are under eq. 3.23.
    """

    id: str
    kind: str
    quantity: str
    source: str
    thesis: float | str | None
    ours: float | str | None
    unit: str
    verdict: str
    reason: str = ""
    difference: float | None = None
    thesis_origin: str = "printed"
    second: dict[str, Any] | None = None

    def __post_init__(self) -> None:
        if self.second is not None and self.second.get("verdict") not in VERDICTS:
            raise InputError(f"second: verdict expected one of {', '.join(VERDICTS)}, got "
                             f"{self.second.get('verdict')!r}")
        if self.thesis_origin not in THESIS_ORIGINS:
            raise InputError(f"thesis_origin: expected one of {', '.join(THESIS_ORIGINS)}, "
                             f"got {self.thesis_origin!r}")
        if self.verdict not in VERDICTS:
            raise InputError(
                f"verdict: expected one of {', '.join(VERDICTS)}, got {self.verdict!r}")
        if self.kind not in KINDS:
            raise InputError(f"kind: expected one of {', '.join(KINDS)}, got {self.kind!r}")
        if self.difference is None and _is_num(self.thesis) and _is_num(self.ours):
            object.__setattr__(self, "difference", float(self.ours) - float(self.thesis))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe (the keys of ``feeddrive validate thesis --json`` ``rows``)."""
        def conv(x: Any) -> Any:
            return float(x) if _is_num(x) else x

        return {"id": self.id, "kind": self.kind, "quantity": self.quantity,
                "source": self.source, "thesis": conv(self.thesis),
                "thesis_origin": self.thesis_origin, "ours": conv(self.ours),
                "unit": self.unit, "difference": self.difference, "verdict": self.verdict,
                "reason": self.reason, "second": None if self.second is None else {
                    **self.second, "ours": conv(self.second["ours"])}}


def _is_num(x: Any) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def verdict(ok: bool) -> str:
    """``"agrees"`` or ``"differs"``."""
    return "agrees" if ok else "differs"


# ------------------------------------------------------------------ data files
def read_thesis_csv(name: str) -> list[dict[str, str]]:
    """Rows of the bundled ``data/thesis/<name>`` (lines starting with ``#`` skipped).

    Raises
    ------
    InputError
        Missing file, or a line with the wrong number of fields (named by line).
    """
    from metro.resources import data_path

    try:
        path = data_path(f"thesis/{name}")
        text = path.read_text(encoding="utf-8")
    except (OSError, ValueError) as exc:
        raise InputError(f"thesis/{name}: cannot read the bundled file ({exc})") from exc
    lines = [(i + 1, ln) for i, ln in enumerate(text.splitlines())
             if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"thesis/{name}: no header line")
    reader = csv.reader(io.StringIO("\n".join(ln for _, ln in lines)))
    records = list(reader)
    header = records[0]
    out = []
    for (lineno, _), rec in zip(lines[1:], records[1:], strict=True):
        if len(rec) != len(header):
            raise InputError(f"thesis/{name} line {lineno}: expected {len(header)} fields "
                             f"({', '.join(header)}), got {len(rec)}")
        out.append(dict(zip(header, rec, strict=True)))
    return out


# ------------------------------------------------------------------ inputs
def preset_value(machine: Any, field_path: str) -> float:
    """The preset's value at ``field_path`` (``"x.motor.j_kgm2"``, ``"dac.bits"``).

    The first part is an axis name or a top-level section of the machine.

    Raises
    ------
    InputError
        When a part of the path does not exist.
    """
    parts = field_path.split(".")
    try:
        obj = machine.axis(parts[0]) if parts[0] in machine.axes else getattr(machine, parts[0])
        for p in parts[1:]:
            obj = getattr(obj, p)
    except (AttributeError, InputError) as exc:
        raise InputError(f"field {field_path!r}: not in machine {machine.name!r}") from exc
    return float(obj)


def input_rows(machine: Any) -> list[Row]:
    """One row per line of ``chapter4-inputs.csv``: the preset holds the printed data."""
    rows = []
    for rec in read_thesis_csv("chapter4-inputs.csv"):
        v = preset_value(machine, rec["field"])
        ok = printed_agrees(v, rec["value"])
        rows.append(Row(id=f"in-{rec['symbol']}", kind="input", quantity=rec["quantity"],
                        source=rec["source"], thesis=float(rec["value"]), ours=v,
                        unit=rec["unit"], verdict=verdict(ok),
                        reason="" if ok else f"the preset's {rec['field']} is {v:g}"))
    return rows


# ------------------------------------------------------------------ constants
def constant_values(machine: Any) -> dict[str, float]:
    """Our value of every symbol of ``chapter4-numbers.csv`` (X axis of ``machine``)."""
    from feeddrive.machine import derived, moments

    ax = machine.axis("x")
    m, sl, dac = ax.motor, ax.speed_loop, machine.dac
    mo = moments.axis_moments(ax)
    kc = derived.kc_v_per_bit(dac)

    def kp(feed: float) -> float:
        return derived.kp_for_feed(feed, fmax_mm_min=machine.cnc.fmax_mm_min,
                                   umax_v=dac.umax_v, kc_v_per_bit=kc)

    c20480 = derived.axis_constants(machine, "x", kp=20480.0, kd=0.0, kff=0.0,
                                    inertia=THESIS_INERTIA)
    c2730 = derived.axis_constants(machine, "x", kp=2730.7, kd=0.0, kff=0.0)
    return {
        "Ub": derived.ub_v(m), "Ka": derived.ka(m, sl, dac),
        "eps_m": mo.accel_check.motor_only_accel_rad_s2,
        "a_m": mo.accel_check.motor_only_accel_m_s2,
        "Mst_rapid": mo.rapid.static_nm, "Mst_cutting": mo.cutting.static_nm,
        "Jsb": mo.inertia.screw_kgm2, "Jt": mo.inertia.total_kgm2,
        "eps_max": mo.accel_check.max_accel_rad_s2, "a_max": mo.accel_check.max_accel_m_s2,
        "eps_rapid": mo.rapid.accel_rad_s2, "eps_cutting": mo.cutting.accel_rad_s2,
        "Md_rapid": mo.rapid.dynamic_nm, "Md_cutting": mo.cutting.dynamic_nm,
        "Mtot_rapid": mo.rapid.total_nm, "Mtot_cutting": mo.cutting.total_nm,
        "Mtot_rapid_4_5": mo.rapid.total_nm,
        "Kp_15000": kp(15000.0), "Kp_2000": kp(2000.0),
        "alpha": derived.alpha(m, sl, dac), "tau": derived.tau_s(m, sl, dac),
        "K1": derived.k1_rad_per_v_s(m, sl, dac), "Kc": kc, "tau_m": derived.tau_m_s(m),
        "Kv_2000": c2730.kv_per_s, "Kv_15000": c20480.kv_per_s,
        "zeta_15000": c20480.damping_ratio,
    }


def _physics_notes(machine: Any) -> dict[str, str]:
    """The rows computed under :data:`THESIS_ASSUMPTION`: what the total inertia gives."""
    from feeddrive.machine import derived

    c = derived.axis_constants(machine, "x", kp=20480.0, kd=0.0, kff=0.0)
    notes = {"tau": f"τ = {c.tau_s * 1e3:.4g} ms", "zeta_15000": f"ζ = {c.damping_ratio:.3f}"}
    assert set(notes) == set(INERTIA_RULE["thesis_assumption_rows"])
    return notes


def constant_rows(machine: Any) -> list[Row]:
    """One row per line of ``chapter4-numbers.csv`` (verdict to the printed digits).

    tau and zeta_15000 are the thesis's (the rotor's J in tau_m, 3.10, as its model and
    the motor's catalogue tau_m = 0.004 s of sec. 4.1 have it), labelled
    :data:`THESIS_ASSUMPTION`; their reason gives the value with the total inertia Jt,
    which every simulation of the report uses.
    """
    ours = constant_values(machine)
    physics = _physics_notes(machine)
    rows = []
    for rec in read_thesis_csv("chapter4-numbers.csv"):
        sym, text = rec["symbol"], rec["value"]
        if sym not in ours:
            raise InputError(f"thesis/chapter4-numbers.csv: symbol {sym!r} has no "
                             "computation in feeddrive.validate.report.constant_values")
        v = float(ours[sym])
        origin = rec["origin"]
        if origin not in THESIS_ORIGINS:
            raise InputError(f"thesis/chapter4-numbers.csv: symbol {sym!r}: origin expected "
                             f"one of {', '.join(THESIS_ORIGINS)}, got {origin!r}")
        ok = printed_agrees(v, text)
        rounded, truncated = printed_shown(v, text)
        target = Decimal(text)
        if not ok:
            reason = f"ours shows {rounded} (rounded) / {truncated} (truncated), not {text}"
        elif Decimal(rounded) != target:
            reason = f"agrees when truncated (rounded it shows {rounded}): the text truncates"
        else:
            reason = ""
        if origin == "derived":
            reason = "; ".join(x for x in (
                "not printed in the text: derived here from its data (docs/thesis.md)",
                reason) if x)
        if sym in physics:
            reason = "; ".join(x for x in (
                reason, f"{THESIS_ASSUMPTION}; with the total inertia Jt (the physics, "
                f"as every simulation here): {physics[sym]}") if x)
        rows.append(Row(id=sym, kind="constant", quantity=rec["quantity"],
                        source=rec["source"], thesis=float(text), ours=v, unit=rec["unit"],
                        verdict=verdict(ok), reason=reason, thesis_origin=origin))
    return rows


@dataclass(frozen=True, kw_only=True, eq=False)
class StudyRows:
    """Rows plus the study results they came from and notes on what was left out."""

    rows: list[Row]
    studies: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    fits: dict[str, Any] = field(default_factory=dict)


# ------------------------------------------------------------------ the report
@dataclass(frozen=True, kw_only=True, eq=False)
class ValidationReport:
    """Result of :func:`validate_thesis`.

    ``rows`` in the order inputs, constants, claims, table 5.4, table 5.5; ``studies`` the
    study results the claims were computed from (name -> result object), ``circles``
    the table 5.5 fits (outline -> dict), ``notes`` what was left out and why.
    """

    machine: str
    quick: bool
    rows: tuple[Row, ...]
    studies: dict[str, Any] = field(default_factory=dict)
    circles: dict[str, Any] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    def row(self, row_id: str) -> Row:
        """The row with ``id`` ``row_id``."""
        for r in self.rows:
            if r.id == row_id:
                return r
        raise InputError(f"row: no row {row_id!r}; have {', '.join(r.id for r in self.rows)}")

    def counts(self) -> dict[str, dict[str, int]]:
        """Verdict counts per kind."""
        out: dict[str, dict[str, int]] = {}
        for r in self.rows:
            d = out.setdefault(r.kind, {"agrees": 0, "differs": 0})
            d[r.verdict] += 1
        return out

    def counts_by_reading(self) -> dict[str, dict[str, int]]:
        """Verdict counts of the claims under each reading of Kd and Kff (the rows' own
        verdicts are eq. 3.23's, ``second`` the other reading's; a claim without
        ``second`` does not depend on the reading and counts its own verdict in both)."""
        claims = [r for r in self.rows if r.kind == "claim"]
        labels = list(dict.fromkeys(r.second["reading"] for r in claims if r.second))
        if not labels:
            return {}
        out = {"Kd eq-3.23, Kff eq-3.23": {"agrees": 0, "differs": 0}}
        out.update({label: {"agrees": 0, "differs": 0} for label in labels})
        for r in claims:
            out["Kd eq-3.23, Kff eq-3.23"][r.verdict] += 1
            for label in labels:
                v = r.second["verdict"] if r.second and r.second["reading"] == label \
                    else r.verdict
                out[label][v] += 1
        return out

    @property
    def constants_agree(self) -> bool:
        """All input and constant rows agree (the CLI's exit status)."""
        return all(r.verdict == "agrees" for r in self.rows if r.kind in ("input", "constant"))

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (without the envelope)."""
        return {"machine": self.machine, "quick": self.quick, "counts": self.counts(),
                "claim_counts_by_reading": self.counts_by_reading(),
                "inertia": INERTIA_RULE,
                "constants_agree": self.constants_agree,
                "rows": [r.to_dict() for r in self.rows],
                "table_5_5_fits": self.circles, "notes": list(self.notes)}


def validate_thesis(machine: Any = None, *, quick: bool = False,
                    progress: bool = False) -> ValidationReport:
    """Reproduce the thesis: constants, simulation claims, tables 5.4 and 5.5.

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine, optional
        Default: the ``mazak-stx48`` preset (the thesis's machine).
    quick : bool
        Shorter simulations (the circle studies run half a revolution beyond the start
        transient instead of one revolution; the constants are unaffected).
    progress : bool
        tqdm progress bar over the studies on stderr.

    Returns
    -------
    ValidationReport

    Examples
    --------
    >>> rep = validate_thesis(quick=True)
    >>> rep.row("Ub").verdict, rep.constants_agree
    ('agrees', True)
    """
    from feeddrive.machine.params import load_machine
    from feeddrive.validate import claims as validate_claims
    from feeddrive.validate import tables as validate_tables

    if machine is None:
        machine = load_machine("mazak-stx48")
    rows = input_rows(machine) + constant_rows(machine)
    claims = validate_claims.claim_rows(machine, quick=quick, progress=progress)
    rows += claims.rows
    rows += validate_tables.table_5_4_rows()
    t55 = validate_tables.table_5_5_rows(machine, quick=quick)
    rows += t55.rows
    return ValidationReport(machine=machine.name, quick=bool(quick), rows=tuple(rows),
                            studies={**claims.studies, **t55.studies}, circles=t55.fits,
                            notes=tuple(claims.notes) + tuple(t55.notes))
