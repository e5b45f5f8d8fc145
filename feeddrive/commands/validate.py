"""``feeddrive validate``: reproduce the thesis (``validate thesis``)."""

from __future__ import annotations

from typing import Any

import click

from feeddrive.commands._machine_options import load, preset_options
from metro.atomic import check_new_output
from metro.clikit import EXIT_CODES_HELP, EXIT_VERDICT, json_option, out_options, progress_wanted
from metro.output import emit

SCHEMA = "feeddrive.validate.thesis/1"
UNITS = {"rows.thesis": "rows.unit", "rows.ours": "rows.unit",
         "rows.difference": "rows.unit (ours - thesis)",
         "table_5_5_fits.radius_std_error_mm": "mm",
         "table_5_5_fits.radial_deviation_about_origin_um": "um"}
PLOTS = ("verdicts", "constants", "table_5_5", "circle_polar", "circle_kpy15_polar",
         "corner_sets", "corner_sets_ideal")


@click.group(name="validate", help="Check the toolkit against published results.")
def command() -> None:
    """The ``validate`` group."""


def _fmt(x: Any) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.10g}"
    return str(x)


def _unit(unit: str) -> str:
    """A row's unit as printed: the data files and the JSON spell µm ``um``."""
    return "µm" if unit == "um" else unit


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text table of a validation document."""
    lines = [f"{doc['machine']}: the thesis reproduced"
             + (" (quick: shorter circle runs)" if doc["quick"] else "")]
    for kind, c in doc["counts"].items():
        lines.append(f"  {kind}: {c['agrees']} agree, {c['differs']} differ")
    for label, c in doc.get("claim_counts_by_reading", {}).items():
        lines.append(f"  claim, {label}: {c['agrees']} agree, {c['differs']} differ")
    rule = doc.get("inertia")
    if rule:
        lines.append(f"  inertia: {rule['simulations']} (Jt) in every simulation; "
                     f"{', '.join(rule['thesis_assumption_rows'])}: "
                     f"{rule['thesis_assumption']}")
    lines.append("")
    for r in doc["rows"]:
        def val(x: Any, r: dict = r) -> str:
            num = isinstance(x, int | float) and r["unit"]
            return _fmt(x) + (f" {_unit(r['unit'])}" if num else "")

        origin = "derived" if r.get("thesis_origin") == "derived" else "thesis"
        lines.append(f"{r['verdict']:8s} {r['id']:22s} {origin} {val(r['thesis'])}; ours "
                     f"{val(r['ours'])}" + (f"  [{r['reason']}]" if r["reason"] else ""))
        sec = r.get("second")
        if sec:
            lines.append(f"{sec['verdict']:8s} {'':22s} {sec['reading']}: ours "
                         f"{val(sec['ours'])}" + (f"  [{sec['reason']}]" if sec["reason"]
                                                  else ""))
    for n in doc["notes"]:
        lines.append(f"note: {n}")
    return lines


def _md_cell(x: Any) -> str:
    return _fmt(x).replace("|", "\\|")


def _thesis_cell(r: dict[str, Any]) -> str:
    derived = r.get("thesis_origin") == "derived"
    return _md_cell(r["thesis"]) + (" *(derived)*" if derived else "")


def markdown(doc: dict[str, Any]) -> str:
    """``report.md`` of a validation document."""
    out = ["# The thesis reproduced", "",
           f"Machine preset `{doc['machine']}`"
           + (" (quick mode: shorter circle runs)." if doc["quick"] else "."), "",
           "Constants agree when ours, rounded or truncated to the printed decimals, shows the "
           "printed digits; claims are checked by running the studies (criterion in each "
           "reason). `differs` with *not reproducible* marks a measurement or a figure the "
           "text does not contain. A thesis value marked *(derived)* is not printed in the "
           "text: it is computed here from the text's data (docs/thesis.md).", "",
           "| kind | agrees | differs |", "|---|---|---|"]
    out += [f"| {k} | {c['agrees']} | {c['differs']} |" for k, c in doc["counts"].items()]
    out += [f"| claim, {k} | {c['agrees']} | {c['differs']} |"
            for k, c in doc.get("claim_counts_by_reading", {}).items()]
    out += ["", "Claims are judged under two readings of the panel Kd and Kff: as eq. 3.23 "
            "defines them (the columns *ours* and *verdict*), and Kd x1000 with Kff as a "
            "fraction of the ideal feed-forward (the last two columns; "
            "docs/guide/feeddrive-validate.md).", ""]
    rule = doc.get("inertia")
    if rule:
        out += [f"Every simulation (the claims) has the axis's total inertia Jt (eq. 3.35) in "
                f"its mechanics; the constants {', '.join(rule['thesis_assumption_rows'])} "
                f"are computed under {rule['thesis_assumption']}, as the thesis's model "
                "(eq. 3.10, J the motor's) has them.", ""]
    out += ["![verdicts](verdicts.png)", ""]
    titles = {"input": "Machine data (sec. 4.1, 4.3, table 5.1) in the preset",
              "constant": "Constants (chapters 3-4)", "claim": "Claims (chapters 4-5)",
              "measurement": "Measurements (tables 5.4-5.5)"}
    for kind, title in titles.items():
        rows = [r for r in doc["rows"] if r["kind"] == kind]
        if not rows:
            continue
        two = kind == "claim" and any(r.get("second") for r in rows)
        out += [f"## {title}", "",
                "| id | quantity | source | thesis | ours | unit | difference | verdict | "
                "reason |" + (" ours (Kd x1000, Kff fraction) | verdict (Kd x1000, Kff "
                              "fraction) |" if two else ""),
                "|---|---|---|---|---|---|---|---|---|" + ("---|---|" if two else "")]
        out += [f"| {r['id']} | {_md_cell(r['quantity'])} | {r['source']} | "
                f"{_thesis_cell(r)} | {_md_cell(r['ours'])} | {_unit(r['unit'])} | "
                f"{_md_cell(r['difference'])} | {r['verdict']} | {_md_cell(r['reason'])} |"
                + (f" {_md_cell((r.get('second') or {}).get('ours'))} | "
                   f"{(r.get('second') or {}).get('verdict', '-')} |" if two else "")
                for r in rows]
        out.append("")
        if kind == "constant":
            out += ["![constants](constants.png)", ""]
    out += ["## Plots", "", "![table 5.5](table_5_5.png)", "",
            "![circle, Kpy = Kpx](circle_polar.png)", "",
            "![circle, Kpy = 1.5 Kpx](circle_kpy15_polar.png)", "",
            "![corner, four settings](corner_sets.png)", "",
            "![corner, four settings, linear loop](corner_sets_ideal.png)", ""]
    if doc["notes"]:
        out += ["## Notes", "", *[f"- {n}" for n in doc["notes"]], ""]
    return "\n".join(out)


def _write_report(rep: Any, report: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot import path as plot_path
    from feeddrive.plot import validate as plot_validate
    from feeddrive.plot.corner import plot_corner_deviation_sets

    for name, fn in (("verdicts", plot_validate.plot_verdicts),
                     ("constants", plot_validate.plot_constants),
                     ("table_5_5", plot_validate.plot_table_5_5)):
        rep.figure(fn(report).figure, f"{name}.png")
    for key in ("circle", "circle_kpy15"):
        fig = plt.figure(figsize=(6, 6))
        plot_path.plot_circle_polar(report.studies[key], ax=fig.add_subplot(projection="polar"))
        rep.figure(fig, f"{key}_polar.png")
    for key, name in (("corner_outer", "corner_sets"),
                      ("corner_outer_ideal", "corner_sets_ideal")):
        if key in report.studies:
            rep.figure(plot_corner_deviation_sets(report.studies[key]).figure, f"{name}.png")
    rep.markdown(markdown(doc))


@command.command(name="thesis", help=(
    "One report with a row for every number and claim of the thesis's chapters 3-5: the "
    "thesis's value, ours, the difference and a verdict (agrees / differs) with a reason. "
    "Machine data and constants (eqs. 3.10-4.70) must agree to the printed digits; claims "
    "(sec. 4.5-4.7, 5.4-5.6) are checked by running the positioning, circle and corner "
    "studies; tables 5.4 and 5.5 are measurements (table 5.5 fitted with metro's LSCI). "
    "--out writes report.md, report.json and plots. Exit 1 when a machine datum or a "
    "constant differs (claims may differ: that is the finding). " + EXIT_CODES_HELP))
@preset_options
@click.option("--quick", is_flag=True,
              help="Shorter circle simulations (half a revolution); constants unchanged.")
@json_option
@out_options
@click.pass_context
def thesis(ctx: click.Context, preset: str, overrides: tuple[str, ...], quick: bool,
           as_json: bool, out_dir: Any, overwrite: bool) -> None:
    from feeddrive.validate.report import validate_thesis

    check_new_output(out_dir, overwrite)  # fail before the studies run
    machine = load(preset, overrides)
    report = validate_thesis(machine, quick=quick, progress=progress_wanted(ctx))
    doc = report.to_dict()
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, report, doc))
    if not report.constants_agree:
        ctx.exit(EXIT_VERDICT)
