"""``feeddrive simulate program PART.nc``: both axes over a whole part program."""

from __future__ import annotations

import math
from typing import Any

import click

from feeddrive.commands._machine_options import (
    check_stable,
    controller_options,
    ideal_option,
    load,
    panel_settings,
    preset_options,
)
from feeddrive.commands.program import (
    gcode_options,
    in_position_option,
    lookahead_option,
    read_program,
    with_lookahead,
)
from metro.atomic import check_new_output
from metro.clikit import (
    check_pdf_target,
    json_option,
    out_options,
    pdf_options,
    progress_wanted,
)
from metro.output import emit

SCHEMA = "feeddrive.simulate.program/1"
UNITS = {"length": "mm", "time": "s", "feed": "mm/min", "contour_error": "µm",
         "following_error": "µm", "deviation": "µm", "radius_error": "µm",
         "roundness": "µm", "current": "A", "kv": "1/s", "angle": "deg"}
SPLITS = ("auto", "none")  # = feeddrive.studies.program.SPLITS (kept light)


def _f(v: Any, fmt: str = ".2f") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    text = format(v, fmt)
    return text[1:] if text.startswith("-") and float(text) == 0 else text  # no "-0.00"


def feature_summary(features: list[dict[str, Any]]) -> dict[str, Any]:
    """Counts and worst values per feature kind."""
    def worst(kind: str, key: str) -> float | None:
        vals = [f[key] for f in features if f["feature"] == kind and not math.isnan(f[key])]
        return max(vals, key=abs) if vals else None

    arcs = [f for f in features if f["feature"] == "arc"]
    # corners of closed contours, in the material convention (+ undercut, - overcut)
    mat = [f["deviation_material_um"] for f in features if f["feature"] == "corner"
           and f.get("corner_kind") in ("outer", "inner")
           and f.get("deviation_material_um") is not None]
    return {
        "n_arcs": len(arcs),
        "n_corners": sum(f["feature"] == "corner" for f in features),
        "n_straights": sum(f["feature"] == "straight" for f in features),
        "worst_arc_radius_error_um": worst("arc", "radius_error_um"),
        "worst_arc_roundness_um": max((f["roundness_um"] for f in arcs
                                       if not math.isnan(f["roundness_um"])), default=None),
        "worst_corner_deviation_um": worst("corner", "deviation_um"),
        "n_outer_corners": sum(f.get("corner_kind") == "outer" for f in features),
        "n_inner_corners": sum(f.get("corner_kind") == "inner" for f in features),
        # the deepest cut into the part at a corner, and the most material left (>= 0 µm)
        "max_corner_overcut_um": max([-m for m in mat if m < 0], default=0.0) if mat
        else None,
        "max_corner_undercut_um": max([m for m in mat if m > 0], default=0.0) if mat
        else None,
        "worst_straight_deviation_um": worst("straight", "max_deviation_um"),
    }


def _feature_value(f: dict[str, Any]) -> float:
    """The deviation a feature is judged by [µm] (arcs: the larger radius extreme)."""
    if f["feature"] == "arc":
        return max(abs(f["radius_min_um"]), abs(f["radius_max_um"]))
    return abs(f["deviation_um"] if f["feature"] == "corner" else f["max_deviation_um"])


def verdict(features: list[dict[str, Any]], simulation: dict[str, Any],
            tolerance_um: float) -> dict[str, Any]:
    """Pass when the contour error of the cut stays within ``tolerance_um``."""
    out = [{"feature": f["feature"], "index": f["index"], "line": f["line"],
            "deviation_um": _feature_value(f)} for f in features
           if not math.isnan(_feature_value(f)) and _feature_value(f) > tolerance_um]
    max_abs = simulation["contour_error_um"]["max_abs"]
    return {"tolerance_um": tolerance_um, "max_abs_um": max_abs,
            "pass": max_abs <= tolerance_um, "out_of_tolerance": out}


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of a simulation document."""
    s = doc["simulation"]
    fs = doc["feature_summary"]
    ce, fe, cur = s["contour_error_um"], s["following_error_um"], s["peak_current_a"]
    return [
        f"{doc['program']['source']} on {doc['machine']}: {s['n_samples']} samples at "
        f"Ts = {s['ts_s'] * 1e3:g} ms ({s['duration_s']:.2f} s, {s['n_pieces']} piece(s)), "
        f"Kv X {s['kv_per_s']['x']:.4g} 1/s, Y {s['kv_per_s']['y']:.4g} 1/s"
        + (", ideal linear model" if s["ideal"] else ""),
        f"  contour error on the cut: max |e| {ce['max_abs']:.2f} µm (max {ce['max']:+.2f}, "
        f"min {ce['min']:+.2f}, rms {ce['rms']:.2f} µm; + left of travel)",
        f"  following error: X {fe['x_max']:.1f} µm, Y {fe['y_max']:.1f} µm (max, incl. "
        f"rapids); peak current X {cur['x']:.2f} A, Y {cur['y']:.2f} A",
        f"  {fs['n_arcs']} arcs (worst radius error {_f(fs['worst_arc_radius_error_um'])} µm,"
        f" roundness {_f(fs['worst_arc_roundness_um'])} µm), {fs['n_corners']} corners "
        f"(worst {_f(fs['worst_corner_deviation_um'])} µm), {fs['n_straights']} straights "
        f"(worst {_f(fs['worst_straight_deviation_um'])} µm)",
    ] + _material_lines(fs) + _verdict_lines(doc.get("verdict"))


def _material_lines(fs: dict[str, Any]) -> list[str]:
    if fs.get("max_corner_overcut_um") is None:
        return []
    return [f"  corners of closed contours: {fs['n_outer_corners']} outer, "
            f"{fs['n_inner_corners']} inner; cut into the part up to "
            f"{fs['max_corner_overcut_um']:.2f} µm, material left up to "
            f"{fs['max_corner_undercut_um']:.2f} µm"]


def _verdict_lines(v: dict[str, Any] | None) -> list[str]:
    if v is None:
        return []
    if v.get("nothing_cut"):
        return [f"  verdict: NOTHING CUT - no move has the beam on under the rule "
                f"'{v['beam']['text']}' ({v['beam']['reason']}); check --beam"]
    if v["pass"]:
        return [f"  verdict: PASS, max |e| {v['max_abs_um']:.2f} µm <= {v['tolerance_um']:g} µm"]
    where = ", ".join(f"{o['feature']} line {o['line']} ({o['deviation_um']:.1f} µm)"
                      for o in v["out_of_tolerance"][:10])
    more = len(v["out_of_tolerance"]) - 10
    return [f"  verdict: FAIL, max |e| {v['max_abs_um']:.2f} µm > {v['tolerance_um']:g} µm: "
            + where + (f" and {more} more" if more > 0 else "")]


def feature_rows(features: list[dict[str, Any]]) -> list[str]:
    """The per-feature table as Markdown rows."""
    rows = ["| # | line | feature | size | deviation [µm] | roundness [µm] |",
            "|---|---|---|---|---|---|"]
    for f in features:
        if f["feature"] == "arc":
            size = f"R {f['radius_mm']:.3f} mm" + (" (full)" if f["full_circle"] else "")
            dev, rnd = _f(f["radius_error_um"]), _f(f["roundness_um"])
        elif f["feature"] == "corner":
            kind = f" {f['corner_kind']}" if f.get("corner_kind") else ""
            size = f"{f['turn_deg']:+.1f}°{kind} at ({f['vertex_mm'][0]:.3f}, " \
                   f"{f['vertex_mm'][1]:.3f})"
            dev, rnd = _f(f["deviation_um"]), ""
        else:
            size = f"{f['length_mm']:.3f} mm"
            dev, rnd = _f(f["max_deviation_um"]), ""
        rows.append(f"| {f['index']} | {f['line']} | {f['feature']} | {size} | {dev} | {rnd} |")
    return rows


@click.command(name="program", help=(
    "Simulate both feed axes over a whole G-code part program: plan the feed (preset "
    "limits, G61/G64 corners, arc acceleration), sample it at the CNC period, simulate X "
    "and Y, compute the contour error of the cut (beam-on feed moves) and report each "
    "feature: arcs (radius error, roundness), corners (deviation), straights (largest "
    "deviation). --out writes report.md, report.json, predicted.csv (t, x_ref, y_ref, x, "
    "y, segment, contour_error) and deviation_map.png / path.png; --pdf adds report.pdf "
    "(header, verdict, the feature table, then the plots) to sign and file."))
@click.argument("program_file", metavar="PART.nc")
@preset_options
@controller_options
@click.option("--kpy", type=float, default=None,
              help="Kp of the Y axis [bit/mm] when it differs from --kp.")
@ideal_option
@click.option("--split", type=click.Choice(SPLITS), default="auto", show_default=True,
              help="Simulate long programs in pieces cut at standstills (dwells), side by "
                   "side; 'none': in one piece.")
@click.option("--substeps", type=click.IntRange(1, 64), default=4, show_default=True,
              help="Analog sub-steps per CNC period (friction, current clamp).")
@click.option("--magnification", type=click.FloatRange(min=1.0), default=None,
              help="Magnification of the deviation map (default: automatic).")
@click.option("--sample-every", type=click.IntRange(min=1), default=1, show_default=True,
              metavar="K",
              help="predicted.csv keeps every K-th CNC period (plus the first and last "
                   "sample of each element and of each stretch of the cut); 1: every "
                   "period.")
@click.option("--tolerance-um", type=click.FloatRange(min=0.0, min_open=True), default=None,
              help="Verdict: exit 1 when the contour error of the cut exceeds this [µm] "
                   "anywhere (the features out of tolerance are listed).")
@gcode_options
@lookahead_option
@in_position_option
@click.option("--in-position-um", type=click.FloatRange(min=0.0, min_open=True), default=None,
              help="In-position check after each rapid move before a feed move: wait until "
                   "both axes are within this band [µm] (found by simulation, two passes).")
@pdf_options(machine=False)
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, program_file: str, preset: str, overrides: tuple[str, ...],
            kp: float | None, kd: float | None, kff: float | None, kv_per_s: float | None,
            td_s: float | None, ff_percent: float | None, kpy: float | None, ideal: bool,
            split: str, substeps: int, magnification: float | None, sample_every: int,
            tolerance_um: float | None,
            dialect: str, beam: Any, params: dict, kerf_mm: float | None,
            dwell_p_units: str | None, lookahead: str, in_position_s: float,
            in_position_um: float | None, pdf: bool, part_name: str | None, operator: str,
            as_json: bool, out_dir: Any, overwrite: bool) -> None:
    from feeddrive.cnc.plan import plan_program
    from feeddrive.cnc.reference import sample_plan
    from feeddrive.studies.program import feature_table, simulate_program

    check_pdf_target(pdf, out_dir)
    check_new_output(out_dir, overwrite)  # fail before the simulation runs
    machine = with_lookahead(load(preset, overrides), lookahead)
    program = read_program(program_file, machine, dialect=dialect, beam=beam, params=params,
                           kerf_mm=kerf_mm, dwell_p_units=dwell_p_units)
    sx = panel_settings(machine, "x", kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s, td_s=td_s,
                        ff_percent=ff_percent)
    if kpy is not None:
        sy = panel_settings(machine, "y", kp=kpy, kd=kd, kff=kff, kv_per_s=None, td_s=td_s,
                            ff_percent=ff_percent)
    else:
        sy = panel_settings(machine, "y", kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s,
                            td_s=td_s, ff_percent=ff_percent)
    gains = {k: {"x": sx[k], "y": sy[k]} for k in ("kp", "kd", "kff")}
    controllers = {}
    for a, st in (("x", sx), ("y", sy)):
        preset_c = machine.axis(a).controller
        controllers[a] = {k: (st[k] if st[k] is not None else getattr(preset_c, k))
                          for k in ("kp", "kd", "kff")}
    check_stable(machine, kp=gains["kp"]["x"], kpy=gains["kp"]["y"], kd=gains["kd"]["x"],
                 kff=gains["kff"]["x"], ideal=ideal)

    def run_plan(plan: Any) -> Any:
        return simulate_program(plan, sample_plan(plan, ts_s=machine.cnc.ts_s), machine,
                                kp=gains["kp"], kd=gains["kd"], kff=gains["kff"], ideal=ideal,
                                split=split, substeps=substeps,
                                progress=progress_wanted(ctx) and not as_json)

    in_position = None
    if in_position_um is not None:
        from feeddrive.cnc.in_position import plan_with_in_position

        plan, in_position = plan_with_in_position(program, machine, band_um=in_position_um,
                                                  simulate=run_plan,
                                                  in_position_s=in_position_s)
    else:
        plan = plan_program(program, machine, in_position_s=in_position_s)
    sim = run_plan(plan)
    features = feature_table(sim)
    doc = {"machine": machine.name, "controller": controllers,
           "program": program.to_dict(), "time": plan.to_dict(),
           "simulation": sim.summary(), "feature_summary": feature_summary(features),
           "features": features}
    if in_position is not None:
        doc["in_position"] = in_position
    if tolerance_um is not None:
        doc["verdict"] = verdict(features, doc["simulation"], tolerance_um)
    if not doc["program"]["beam_on_length_mm"]:  # never a PASS for a program that cuts nothing
        doc["verdict"] = {"tolerance_um": tolerance_um, "pass": False, "nothing_cut": True,
                          "beam": doc["program"]["beam"], "out_of_tolerance": []}
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite,
         write=lambda rep: _write_report(rep, sim, doc, magnification, sample_every,
                                         pdf=_pdf_header(doc, part_name, operator)
                                         if pdf else None))
    if "verdict" in doc and not doc["verdict"]["pass"]:
        ctx.exit(1)


def _pdf_header(doc: dict[str, Any], part_name: str | None, operator: str) -> dict[str, str]:
    from pathlib import Path

    from metro.report.pdf import pdf_header

    prog, c = doc["program"], doc["controller"]
    source = Path(prog["source"])
    gains = ", ".join(f"{a.upper()} Kp {c[a]['kp']:g} Kd {c[a]['kd']:g} Kff {c[a]['kff']:g}"
                      for a in ("x", "y"))
    return pdf_header(part=part_name or source.stem,
                      file=f"{source.name} ({prog['n_moves']} moves, dialect "
                           f"{prog['dialect']}, {prog['units']})",
                      operator=operator, machine=doc["machine"],
                      command="feeddrive simulate program", controller=gains)


def _pdf_verdict(doc: dict[str, Any]) -> str | None:
    v = doc.get("verdict")
    if v is None:
        return None
    return "NOTHING CUT" if v.get("nothing_cut") else ("PASS" if v["pass"] else "FAIL")


def _pdf_sections(doc: dict[str, Any]) -> list[Any]:
    """The body of report.pdf: the summary, the feature table, the reader warnings."""
    from metro.report.pdf import PdfTable, PdfText

    rows = [[c.strip() for c in r.strip("|").split("|")] for r in feature_rows(doc["features"])]
    problems = [f"{'line ' + str(p['line']) if p['line'] is not None else 'program'}: "
                f"{p['message']} [{p['code']}]" for p in doc["program"]["problems"]]
    return [PdfText(title="Simulation", lines=[ln.strip() for ln in summary_lines(doc)]),
            PdfTable(title="Features of the cut", columns=rows[0], rows=rows[2:],
                     widths=[0.05, 0.07, 0.1, 0.4, 0.19, 0.19]),
            PdfText(title="Reader warnings", lines=problems)]


def _write_report(rep: Any, sim: Any, doc: dict[str, Any], magnification: float | None,
                  sample_every: int = 1, pdf: dict[str, str] | None = None) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot.program import plot_deviation_map, plot_program_path
    from metro.io.predicted import PredictedContour, write_predicted_csv

    r = sim.reference
    write_predicted_csv(rep.folder / "predicted.csv", PredictedContour(
        t_s=r.t_s, x_ref_mm=r.x_mm, y_ref_mm=r.y_mm, x_mm=sim.x_mm, y_mm=sim.y_mm,
        segment=r.segment, contour_error_um=sim.contour_error_um, cut=sim.cutting),
        every=sample_every)
    fig, ax = plt.subplots(figsize=(9, 7))
    plot_deviation_map(sim, magnification=magnification, ax=ax)
    fig2, ax = plt.subplots(figsize=(9, 7))
    plot_program_path(sim.plan.program, ax=ax)
    if pdf is not None:
        from metro.report.pdf import write_pdf_document

        write_pdf_document(rep.folder / "report.pdf", title="Program simulation", header=pdf,
                           sections=_pdf_sections(doc), figures=[fig, fig2],
                           verdict=_pdf_verdict(doc))
    rep.figure(fig, "deviation_map.png")
    rep.figure(fig2, "path.png")
    md = [f"# Program simulation: {doc['program']['source']}", "", "```",
          *summary_lines(doc), "```", "",
          "Contour error: signed distance of the simulated tool position to the nearest "
          "programmed element, + left of the direction of travel. `predicted.csv` holds "
          + ("every sample" if sample_every == 1 else
             f"every {sample_every}th sample (and each element's first and last)")
          + " (t, x_ref, y_ref, x, y, segment, contour_error, cut); `segment` is "
          "the move index of the table below.", "",
          "![Deviation map](deviation_map.png)", "", "![Programmed path](path.png)", "",
          "## Features of the cut", "", *feature_rows(doc["features"]), ""]
    if doc["program"]["problems"]:
        md += ["## Reader warnings", ""] + [
            f"- {'line ' + str(p['line']) if p['line'] is not None else 'program'}: "
            f"{p['message']} [{p['code']}]"
            for p in doc["program"]["problems"]] + [""]
    rep.markdown(md)
