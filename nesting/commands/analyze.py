"""``nesting analyze PLAN``: material utilisation and geometry of a DXF or image plan."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import EXIT_CODES_HELP, json_option, out_options
from metro.cliparams import InputFile, check_output_target
from metro.output import echo_json
from nesting.commands._options import load_plan, plan_options
from nesting.errors import InputError


def _count(n: int, noun: str) -> str:
    """``1 hole``, ``2 holes``, ``0 holes``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def summary_lines(u: Any) -> list[str]:
    """Short human summary of a utilisation result (stdout without --json)."""
    d = u.to_dict()
    s = d["sheet"]
    lines = [f"{d['source']}: g = {d['utilisation_percent']:.3f} %",
             f"  sheet {s['width_mm']:g} x {s['height_mm']:g} mm, S = {s['area_mm2']:.1f} mm2 "
             f"({s['source']})",
             f"  P = {d['parts_area_mm2']:.1f} mm2, G = {d['holes_area_mm2']:.1f} mm2, "
             f"AP = {d['used_area_mm2']:.1f} mm2"
             + (f" (P - G - {d['overlap_area_mm2']:.1f} mm2 of overlapping parts, counted once)"
                if d["overlap_area_mm2"] > 0 else ""),
             f"  {_count(d['part_count'], 'part')}, {_count(d['hole_count'], 'hole')}, cut length "
             f"{d['cut_length_mm']:.1f} mm, {_count(d['pierce_count'], 'pierce')}"]
    if d["scale_px_per_mm"] is not None:
        lines.append(f"  scale {d['scale_px_per_mm']:.4f} px/mm ({d['scale']['method']})")
        if d["utilisation_pixel_ratio_percent"] is not None:
            lines.append(f"  pixel ratio (P - G) / S in pixels: "
                         f"{d['utilisation_pixel_ratio_percent']:.3f} %, scaled g "
                         f"{d['utilisation_scaled_percent']:.3f} % (headline: "
                         f"{d['headline'].replace('_', ' ')}: {d['headline_reason']})")
    fr = d["largest_free_rectangle"]
    if fr:
        lines.append(f"  largest free rectangle {fr['width_mm']:.1f} x {fr['height_mm']:.1f} mm")
    return lines


def warn_problems(plan: Any) -> None:
    """Reader notes and ignored items as warnings on stderr (logging: ``-q`` hides them)."""
    import logging

    log = logging.getLogger("nesting")
    for p in plan.problems:
        where = f" ({p.where})" if p.where else ""
        log.warning("%s: %s: %s%s", plan.source, p.code, p.message, where)
    if plan.ignored:
        log.warning("%s: %d item(s) left out (text, small blobs, open contours; see the report)",
                    plan.source, len(plan.ignored))


def write_report(out_dir: Path, overwrite: bool, u: Any, doc: dict[str, Any],
                 schema: str, quote: Any = None, pdf: tuple[str, dict[str, str], list[Any]]
                 | None = None) -> None:
    """Write report.md, report.json and the plots into ``out_dir``; ``pdf``: the title,
    header and sections of report.pdf (:func:`metro.report.pdf.write_pdf_document`)."""
    from metro.atomic import atomic_write, report_folder, save_figure, use_agg
    from metro.output import json_document

    use_agg()
    import matplotlib.pyplot as plt

    from nesting.report.plot import plot_utilisation
    from nesting.report.report import UNITS, report_markdown

    units = dict(UNITS)
    if quote is not None:
        units["money"] = quote.currency
    with report_folder(out_dir, overwrite=overwrite) as tmp:
        images, figs = {}, []
        fig, ax = plt.subplots(figsize=(9, 6.5))
        plot_utilisation(u, ax=ax)
        figs.append(fig)
        images["plan, parts and free rectangle"] = "plan.png"
        if u.plan.kind == "image":
            from nesting.read.raster import plot_overlay

            fig, ax = plt.subplots(figsize=(9, 6.5))
            plot_overlay(u.plan, ax=ax)
            figs.append(fig)
            images["segmentation overlay: sheet, parts (numbered), holes, ignored blobs"] = \
                "overlay.png"
        if quote is not None:
            from nesting.quote import plot_quote

            fig, ax = plt.subplots(figsize=(7, 4))
            plot_quote(quote, ax=ax)
            figs.append(fig)
            images["price split"] = "quote.png"
        if pdf is not None:
            from metro.report.pdf import write_pdf_document

            title, header, sections = pdf
            write_pdf_document(tmp / "report.pdf", title=title, header=header,
                               sections=sections, figures=figs)
        for fig, name in zip(figs, images.values(), strict=True):
            save_figure(fig, tmp / name)
        atomic_write(tmp / "report.json", json_document(doc, schema=schema, units=units))
        atomic_write(tmp / "report.md", report_markdown(doc, images=images))


@click.command(name="analyze", epilog=EXIT_CODES_HELP)
@click.argument("plan", type=InputFile(InputError))
@plan_options
@click.option("--no-remnant", is_flag=True, help="Skip the largest-free-rectangle search.")
@json_option
@out_options
def command(plan: Path, plan_opts: Any, no_remnant: bool, as_json: bool, out_dir: Path | None,
            overwrite: bool) -> None:
    """Material utilisation of PLAN (a DXF or an image of a nesting plan).

    g = (sum of part outer areas - sum of their holes' areas) / sheet area x 100 %; a part
    inside another part's hole is a part; the sheet is the full sheet.

    Example: nesting analyze plan.dxf --json
    """
    from nesting.report.report import SCHEMA_ANALYZE, UNITS, report_payload
    from nesting.utilisation import utilisation

    check_output_target(out_dir, overwrite)
    p = load_plan(plan, plan_opts)
    u = utilisation(p, remnant=not no_remnant)
    doc = report_payload(u)
    warn_problems(p)
    if out_dir is not None:
        write_report(out_dir, overwrite, u, doc, SCHEMA_ANALYZE)
    if as_json:
        echo_json(doc, schema=SCHEMA_ANALYZE, units=UNITS)
    else:
        for line in summary_lines(u):
            click.echo(line)
        if out_dir is not None:
            click.echo(f"  report written to {out_dir}")
