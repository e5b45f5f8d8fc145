"""The circle report written up: the JSON document and the Markdown text.

:func:`report_document` builds the JSON payload of ``metro report`` (``input`` block,
``features`` list, ``ok``; :data:`SCHEMA` and :data:`UNITS` are its envelope) from the
features :mod:`metro.report.report` evaluates; :func:`markdown_report` writes the same
features as Markdown (``report.md``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from metro.report.report import CircleEvaluation

__all__ = ["SCHEMA", "UNITS", "markdown_report", "report_document"]

SCHEMA = "metro.report/1"
UNITS = {"length": "mm", "deviation": "um", "angle": "deg", "feed": "mm/min", "time": "ms"}


def report_document(features: list[Any], *, input_block: dict[str, Any] | None = None
                    ) -> dict[str, Any]:
    """The report's JSON payload: ``input``, ``features``, ``ok`` (wrap with ``echo_json``).

    ``features`` holds :class:`CircleEvaluation` objects or anything with ``to_dict()``
    (the corner results of :mod:`metro.fit.corner`); ``ok`` is False when a feature failed
    a tolerance check.
    """
    feats = [f.to_dict() if hasattr(f, "to_dict") else dict(f) for f in features]
    return {"input": dict(input_block or {}), "features": feats,
            "ok": all(bool(f.get("ok", True)) for f in feats)}


def _fmt(x: float | None, digits: int = 3) -> str:
    return "—" if x is None else f"{x:.{digits}f}"


def _circle_markdown(ev: CircleEvaluation, plots: dict[str, str]) -> list[str]:
    c = ev.circles
    lines = [f"## {ev.label}", "", f"Reference circles {ev.evaluation_text}.", "",
             "| circle | centre x [mm] | centre y [mm] | radius [mm] | RONt [µm] |",
             "|---|---:|---:|---:|---:|"]
    names = {"lsci": "LSCI (least squares)", "mzci": "MZCI (minimum zone)",
             "mici": "MICI (maximum inscribed)", "mcci": "MCCI (minimum circumscribed)"}
    for m, name in names.items():
        f = getattr(c, m)
        if f is None:
            lines.append(f"| {name} | — | — | — | not defined: {c.undefined.get(m, '')} |")
            continue
        lines.append(f"| {name} | {f.center_mm[0]:.5f} | {f.center_mm[1]:.5f} | "
                     f"{f.radius_mm:.5f} | {f.ront_um:.3f} |")
    lines += ["", f"LSCI: RONp {c.lsci.ronp_um:.3f} µm, RONv {c.lsci.ronv_um:.3f} µm, "
              f"RONq {c.lsci.ronq_um:.3f} µm.", ""]
    if ev.comparison is not None:
        cmp = ev.comparison
        where = ("centre fitted" if ev.nominal.center_mm is None else
                 f"centre ({ev.nominal.center_mm[0]:g}, {ev.nominal.center_mm[1]:g}) mm")
        lines += [f"Nominal: diameter {ev.nominal.diameter_mm:g} mm, {where}. "
                  f"Diameter error {cmp.diameter_error_um:+.2f} µm, centre offset "
                  f"{cmp.center_offset_um:.2f} µm.", ""]
    lines += [f"Quadrants (deviation from the {ev.profile.reference} circle, µm):", "",
              "| quadrant | points | max | min | mean | RMS |", "|---|---:|---:|---:|---:|---:|"]
    for q in ev.quadrants:
        lines.append(f"| {['I', 'II', 'III', 'IV'][q.index - 1]} ({q.start_deg:.0f}-"
                     f"{q.end_deg:.0f}°) | {q.n_points} | {_fmt(q.max_um, 2)} | "
                     f"{_fmt(q.min_um, 2)} | {_fmt(q.mean_um, 2)} | {_fmt(q.rms_um, 2)} |")
    top = np.argsort(ev.harmonics.amplitude_um)[::-1][:8]
    if ev.harmonics.upr.size == 0:
        lines += ["", f"Harmonics: none determinable on {ev.harmonics.coverage_deg:.0f}° of arc "
                      "(the fit's condition number would exceed 10 even at 1 UPR)."]
    else:
        lines += ["", f"Largest harmonics of the deviation from the LSCI "
                      f"(1..{ev.harmonics.upr.max()} UPR, coverage "
                      f"{ev.harmonics.coverage_deg:.0f}°):", "",
                  "| UPR | amplitude [µm] | phase [°] |", "|---:|---:|---:|"]
    for i in sorted(top, key=lambda j: ev.harmonics.upr[j]):
        lines.append(f"| {ev.harmonics.upr[i]} | {ev.harmonics.amplitude_um[i]:.3f} | "
                     f"{ev.harmonics.phase_deg[i]:.1f} |")
    lines += ["", "Diagnosis:", ""]
    lines += [f"- **{d.kind}** ({d.size:.3g} {d.unit}): {d.evidence}" for d in ev.diagnosis] \
        or ["- nothing above the reporting threshold"]
    if ev.checks:
        lines += ["", "| check | value [µm] | limit [µm] | result | rule |",
                  "|---|---:|---:|---|---|"]
        lines += [f"| {k.name} | {k.value_um:.2f} | {k.limit_um:.2f} | "
                  f"{'pass' if k.ok else '**FAIL**'} | {k.rule} |" for k in ev.checks]
    for title, name in plots.items():
        lines += ["", f"![{title}]({name})"]
    lines.append("")
    return lines


def markdown_report(features: list[Any], *, input_block: dict[str, Any] | None = None,
                    plots: dict[str, dict[str, str]] | None = None,
                    title: str = "Measured part") -> str:
    """Markdown text of the report.

    ``plots`` maps a feature label to ``{title: file name}`` of its PNG plots. Features
    without a Markdown writer of their own (corners) are listed from ``to_dict()``.
    """
    plots = plots or {}
    inp = dict(input_block or {})
    lines = [f"# {title}", ""]
    if inp:
        lines += [f"Input: `{inp.get('source', '?')}` ({inp.get('format', '?')}, "
                  f"{inp.get('n_points', '?')} points, units {inp.get('units', '?')}; "
                  f"{len(inp.get('skipped', []))} lines or entities skipped).", ""]
        for p in inp.get("skipped", [])[:20]:
            lines.append(f"- skipped {p.get('where', '')}: {p.get('message', '')}")
        if inp.get("skipped"):
            lines.append("")
    doc = report_document(features, input_block=inp)
    lines += [f"Verdict: **{'pass' if doc['ok'] else 'FAIL'}**", ""]
    for f in features:
        label = getattr(f, "label", None) or "feature"
        if isinstance(f, CircleEvaluation):
            lines += _circle_markdown(f, plots.get(label, {}))
            continue
        d = f.to_dict() if hasattr(f, "to_dict") else dict(f)
        lines += [f"## {d.get('label', d.get('kind', 'feature'))}", ""]
        if d.get("kind") == "corner":
            v = d["vertex_mm"]
            nom = d.get("nominal_vertex_mm")
            lines += [
                f"{(d.get('corner_kind') or '').capitalize() or 'A'} corner (metro.fit.corner): "
                f"fitted vertex ({v[0]:.4f}, {v[1]:.4f}) mm"
                + (f", nominal ({nom[0]:g}, {nom[1]:g}) mm" if nom else ", no nominal vertex")
                + f", angle {d['angle_deg']:.3f}°.", "",
                "| quantity | value |", "|---|---:|",
                f"| bisector deviation [µm] | {d['bisector_deviation_um']:.2f} |",
                f"| rounding radius [mm] | {d['rounding_radius_mm']:.4f} |",
                f"| deviation at the inscribed D{d.get('inscribed_diameter_mm', 4):g} circle "
                f"[µm] | {d['inscribed_d4_deviation_um']:.2f} |"]
            for k, leg in enumerate(d.get("legs", []), start=1):
                lines.append(f"| leg {k}: overshoot / undercut [µm] | "
                             f"{leg['overshoot_um']:.2f} / {leg['undercut_um']:.2f} |")
        else:
            for key, value in d.items():
                lines.append(f"- {key}: {value}")
        for title_, name in plots.get(label, {}).items():
            lines += ["", f"![{title_}]({name})"]
        lines.append("")
    return "\n".join(lines)
