"""``metro compare MEASURED PREDICTED``: a measured part beside its simulated contour."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import (
    EXIT_CODES_HELP,
    check_pdf_target,
    json_option,
    out_options,
    pdf_options,
)
from metro.cliparams import InputFile

SCHEMA = "metro.compare/1"
UNITS = {
    "radius_error_um": "um", "ront_um": "um", "ront_lsci_um": "um", "ront_mzci_um": "um",
    "ellipse.amplitude_um": "um", "ellipse.major_axis_deg": "deg",
    "corner_deviation_um": "um", "inscribed_d4_deviation_um": "um", "overshoot_um": "um",
    "undercut_um": "um", "straightness_um": "um", "rms_um": "um", "max_um": "um",
    "rotation_deg": "deg", "translation_mm": "mm", "radius_mm": "mm", "center_mm": "mm",
    "vertex_mm": "mm", "band_mm": "mm", "angle_deg": "deg", "coverage_deg": "deg",
}
ALIGN_CHOICES = ("best-fit", "nominal")
ALIGN_TO_CHOICES = ("reference", "predicted")


def _fmt(v: Any, resolution: float = 1e-4) -> str:
    """4 significant digits, fixed point, to ``resolution`` (µm and deg: 0.0001)."""
    from metro.output import fmt_number

    return fmt_number(v, resolution=resolution)


def table_rows(doc: dict[str, Any]) -> list[tuple[str, str, str, str, str]]:
    """(feature, quantity, measured, predicted, measured - predicted) rows of the report."""
    rows = []
    for f in doc["features"]:
        m, p, d = f["measured"] or {}, f["predicted"] or {}, f["difference"]
        if f["kind"] == "circle":
            keys = [("radius error [µm]", "radius_error_um"), ("RONt LSCI [µm]", "ront_um"),
                    ("RONt MZCI [µm]", "ront_mzci_um")]
            for label, k in keys:
                rows.append((f["name"], label, _fmt(m.get(k)), _fmt(p.get(k)), _fmt(d.get(k))))
            me, pe = m.get("ellipse") or {}, p.get("ellipse") or {}
            rows.append((f["name"], "2-lobe amplitude [µm]", _fmt(me.get("amplitude_um")),
                         _fmt(pe.get("amplitude_um")), _fmt(d.get("ellipse_amplitude_um"))))
            rows.append((f["name"], "2-lobe major axis [deg]", _fmt(me.get("major_axis_deg")),
                         _fmt(pe.get("major_axis_deg")), _fmt(d.get("ellipse_major_axis_deg"))))
        elif f["kind"] == "corner":
            for label, k in (("corner deviation [µm]", "corner_deviation_um"),
                             ("inscribed D4 deviation [µm]", "inscribed_d4_deviation_um"),
                             ("overshoot [µm]", "overshoot_um")):
                rows.append((f["name"], label, _fmt(m.get(k)), _fmt(p.get(k)), _fmt(d.get(k))))
        else:
            rows.append((f["name"], "straightness [µm]", _fmt(m.get("straightness_um")),
                         _fmt(p.get("straightness_um")), _fmt(d.get("straightness_um"))))
    return rows


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary: alignment, then the side-by-side table."""
    a = doc["alignment"]
    def moved(al: dict[str, Any], held: bool = True) -> str:  # translation to 1 nm
        t = al["translation_mm"]
        return (f"rotation {_fmt(al['rotation_deg'])} deg"
                + ("" if al["rotation_determined"] or al["method"] == "nominal" or not held
                   else " (not determined by the geometry: held)")
                + f", translation ({_fmt(t[0], 1e-6)}, {_fmt(t[1], 1e-6)}) mm, "
                  f"RMS {_fmt(al['rms_um'])} µm")

    lines = [f"{doc['measured']['source']} against {doc['predicted']['source']}",
             f"alignment {a['method']} to the {a['target']} path: {moved(a)} over "
             f"{a['n_used']}/{a['n_points']} points"]
    pa = doc.get("predicted_alignment")
    if pa is not None:
        lines.append(f"simulated contour, best fit to the same path: {moved(pa, False)}")
    if doc.get("rapid_segments"):
        lines.append("rapid moves left out (segments): "
                     + ", ".join(str(s) for s in doc["rapid_segments"]))
    rows = table_rows(doc)
    w0 = max([len(r[0]) for r in rows] + [7])
    w1 = max([len(r[1]) for r in rows] + [8])
    lines.append(f"{'feature':<{w0}}  {'quantity':<{w1}}  {'measured':>10}  {'predicted':>10}  "
                 f"{'difference':>10}")
    for r in rows:
        lines.append(f"{r[0]:<{w0}}  {r[1]:<{w1}}  {r[2]:>10}  {r[3]:>10}  {r[4]:>10}")
    for f in doc["features"]:
        if f["note"]:
            lines.append(f"note: {f['name']}: {f['note']}")
    return lines


@click.command(
    "compare",
    help="Compare a measured part (MEASURED: CSV/IGES point cloud) with its simulated contour "
         "(PREDICTED: predicted.csv from 'feeddrive simulate program --out' or 'feeddrive "
         "study circle|corner --out'). Aligns the measured points to the programmed path "
         "(--align best-fit: rigid least squares, point-to-curve ICP; --align nominal: both "
         "in machine coordinates), identifies circles, corners and straights from the path's "
         "segments (or --feature circle:D44@X,Y / corner:X,Y) and evaluates each twice with "
         "metro's measured-part functions: radius error, RONt (LSCI, MZCI), 2-lobe ellipse, "
         "corner deviation, straightness, measured beside predicted. --out writes report.md, "
         "report.json, overlay.png and per-feature plots (a polar plot per circle); --pdf adds "
         "report.pdf, the side-by-side table and the plots to sign and file.\n\n"
         "Example: metro compare hole.csv run/predicted.csv --out cmp\n\n" + EXIT_CODES_HELP)
@click.argument("measured_file", metavar="MEASURED",
                type=InputFile())
@click.argument("predicted_file", metavar="PREDICTED", type=InputFile())
@click.option("--align", type=click.Choice(ALIGN_CHOICES), default="best-fit",
              show_default=True, help="Rigid best fit, or none (machine coordinates).")
@click.option("--align-to", type=click.Choice(ALIGN_TO_CHOICES), default="reference",
              show_default=True,
              help="Best fit to the programmed reference path or to the simulated contour.")
@click.option("--feature", "features", multiple=True,
              metavar="circle:D44[@X,Y]|corner:X,Y[:inner|outer]",
              help="A feature to compare (repeatable); default: found from the segments.")
@click.option("--band", "band_mm", type=float, default=0.5, show_default=True, metavar="MM",
              help="Measured points within this distance of a feature's path are its.")
@click.option("--units", type=click.Choice(("mm", "inch", "um")), default=None,
              help="Units of MEASURED's numbers (default: from the file, else mm).")
@click.option("--plane", type=click.Choice(("best", "xy", "yz", "zx", "xz")), default=None,
              help="Projection plane for 3-D measured points (default: best fit).")
@click.option("--magnification", type=float, default=None,
              help="Magnification of the deviations in the overlay plots (default: auto).")
@pdf_options()
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, measured_file: Path, predicted_file: Path, align: str,
            align_to: str, features: tuple[str, ...], band_mm: float, units: str | None,
            plane: str | None, magnification: float | None, pdf: bool,
            part_name: str | None, operator: str, machine: str, as_json: bool,
            out_dir: Path | None, overwrite: bool) -> None:
    """Compare and report."""
    from metro.cliparams import check_output_target

    check_pdf_target(pdf, out_dir)
    check_output_target(out_dir, overwrite)
    from metro.commands._report_common import read_cloud
    from metro.compare.compare import compare
    from metro.io.predicted import read_predicted_csv
    from metro.output import echo_json

    state = ctx.find_root().obj
    quiet = getattr(state, "verbosity", 0) < 0  # warnings go to stderr, also with --json
    cloud = read_cloud(measured_file, units=units, plane=plane, quiet=quiet)
    pred = read_predicted_csv(predicted_file, ordered=True)  # a simulated run: in order
    result = compare(cloud.points, pred, align=align, align_to=align_to,
                     features=list(features) or None, band_mm=band_mm)
    doc = {"measured": cloud.to_dict(), **result.to_dict()}
    doc["predicted"]["source"] = str(predicted_file)
    if out_dir is not None:
        header = None
        if pdf:
            from metro.report.pdf import pdf_header

            m = doc["measured"]
            header = pdf_header(
                part=part_name or measured_file.stem,
                file=f"{measured_file.name} ({m['format']}, {m['n_points']} points, "
                     f"{len(m['skipped'])} skipped)",
                operator=operator, machine=machine, command="metro compare",
                predicted=f"{predicted_file} ({doc['predicted']['n_samples']} samples)")
        _write_report(result, doc, out_dir, overwrite, magnification, pdf_header=header)
    if as_json:
        echo_json(doc, schema=SCHEMA, units=UNITS)
        return
    for line in summary_lines(doc):
        click.echo(line)
    if out_dir is not None:
        click.echo(f"report written to {out_dir}")


def _pdf_sections(doc: dict[str, Any]) -> list[Any]:
    """The body of report.pdf: the alignment, the side-by-side table, the notes."""
    from metro.report.pdf import PdfTable, PdfText

    lines = summary_lines(doc)
    head = [ln for ln in lines[1:] if not ln.startswith(("feature ", "note:")) and "  " not in ln]
    return [PdfText(title="Alignment", lines=head),
            PdfTable(title="Measured beside predicted",
                     columns=["feature", "quantity", "measured", "predicted",
                              "measured - predicted"],
                     rows=table_rows(doc), widths=[0.2, 0.3, 0.16, 0.16, 0.18]),
            PdfText(title="Notes", lines=[ln[len("note: "):] for ln in lines
                                          if ln.startswith("note:")])]


def _write_report(result: Any, doc: dict[str, Any], out_dir: Path, overwrite: bool,
                  magnification: float | None, *,
                  pdf_header: dict[str, str] | None = None) -> None:
    from metro.atomic import atomic_write, report_folder, save_figure, use_agg
    from metro.output import json_document

    use_agg()
    import matplotlib.pyplot as plt

    from metro.report.compare_plots import (
        plot_compare_feature,
        plot_compare_overlay,
        plot_compare_polar,
    )

    with report_folder(out_dir, overwrite=overwrite) as tmp:
        plots, figs = [], []
        fig, ax = plt.subplots(figsize=(8, 7))
        plot_compare_overlay(result, magnification=magnification, ax=ax)
        figs.append(fig)
        plots.append(("overlay", "overlay.png"))
        for i, fc in enumerate(result.features, start=1):
            fig, ax = plt.subplots(figsize=(6, 6))
            plot_compare_feature(result, i - 1, magnification=magnification, ax=ax)
            figs.append(fig)
            plots.append((fc.feature.name, f"feature{i}-overlay.png"))
            if fc.feature.kind == "circle":
                fig = plt.figure(figsize=(6, 6.5))
                plot_compare_polar(fc, ax=fig.add_subplot(projection="polar"))
                figs.append(fig)
                plots.append((f"{fc.feature.name}, polar", f"feature{i}-polar.png"))
        if pdf_header is not None:
            from metro.report.pdf import write_pdf_document

            write_pdf_document(tmp / "report.pdf", title="Measured against predicted",
                               header=pdf_header, sections=_pdf_sections(doc), figures=figs)
        for fig, (_, name) in zip(figs, plots, strict=True):
            save_figure(fig, tmp / name)
        atomic_write(tmp / "report.json", json_document(doc, schema=SCHEMA, units=UNITS))
        lines = summary_lines(doc)
        head = [ln for ln in lines[1:] if not ln.startswith(("feature ", "note:"))
                and "  " not in ln]
        md = [f"# Measured against predicted: {Path(doc['measured']['source']).name}", "",
              *[f"- {ln}" for ln in head], "",
              "| feature | quantity | measured | predicted | measured - predicted |",
              "|---|---|---:|---:|---:|"]
        md += [f"| {' | '.join(r)} |" for r in table_rows(doc)]
        md += [""] + [f"- {line}" for line in lines if line.startswith("note:")]
        md += ["", "Both columns are evaluated with the same metro functions: the measured "
               "points within the band of each feature's reference path and the simulated "
               "positions (x, y) of the feature's samples. Radius error: LSCI radius minus "
               "the nominal (programmed) radius; RONt about the LSCI and the MZCI; 2-lobe "
               "amplitude and major axis from the harmonics of the radial profile about the "
               "LSCI; corner deviation: distance along the bisector from the nominal vertex "
               "to the contour, + into the wedge (metro.fit.corner).", ""]
        md += [f"![{label}]({name})" for label, name in plots]
        atomic_write(tmp / "report.md", "\n".join(md) + "\n")
