"""``nesting quote PLAN``: utilisation plus a price quote from a shop config (TOML)."""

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
from metro.cliparams import InputFile, check_output_target
from metro.output import echo_json
from nesting.commands._options import load_plan, plan_options
from nesting.errors import InputError

EXAMPLE_NOTICE = ("EXAMPLE PRICES: the shop file holds the bundled example values, not your "
                  "prices; write your own with 'nesting shop init my-shop.toml' and pass "
                  "--config my-shop.toml")


def is_example_config(config_path: Path | None) -> bool:
    """True when the shop file is the bundled example (no ``--config``, the bundled file or a
    byte-for-byte copy of it, e.g. from ``metro samples copy``) or the untouched template of
    ``nesting shop init``: its prices are example values."""
    if config_path is None:
        return True
    from metro.resources import data_path
    from nesting.commands.shop import TEMPLATE
    from nesting.quote import DEFAULT_CONFIG

    try:
        data = Path(config_path).read_bytes()
    except OSError:
        return False
    return data in (data_path(DEFAULT_CONFIG).read_bytes(), TEMPLATE.encode("utf-8"))


@click.command(name="quote", epilog=EXIT_CODES_HELP)
@click.argument("plan", type=InputFile(InputError))
@plan_options
@click.option("--material", default=None,
              help="Material key in the shop config (default: the config's defaults.material).")
@click.option("--thickness", type=click.FloatRange(min=0, min_open=True), default=None,
              help="Sheet thickness in mm (default: the config's defaults.thickness_mm).")
@click.option("--config", "config_path", type=InputFile(InputError),
              default=None, help="Shop config TOML (default: the bundled example, "
                                 "data/samples/shop-example.toml, example values).")
@click.option("--pricing", type=click.Choice(["auto", "per_kg", "per_sheet"]), default="auto",
              show_default=True, help="Material price per kg of the full sheet or per sheet.")
@pdf_options()
@json_option
@out_options
def command(plan: Path, plan_opts: Any, material: str | None, thickness: float | None,
            config_path: Path | None, pricing: str, pdf: bool, part_name: str | None,
            operator: str, machine: str, as_json: bool, out_dir: Path | None,
            overwrite: bool) -> None:
    """Price quote for cutting PLAN (a DXF or an image): material, machine time, setup, margin.
    --out writes report.md, report.json and the plots; --pdf adds report.pdf, the quote to
    sign and file.

    Example: nesting quote plan.dxf --material steel --thickness 2 --json
    """
    from nesting.commands.analyze import summary_lines, warn_problems, write_report
    from nesting.quote import load_shop_config, quote
    from nesting.report.report import SCHEMA_QUOTE, UNITS, report_payload
    from nesting.utilisation import utilisation

    check_pdf_target(pdf, out_dir)
    check_output_target(out_dir, overwrite)
    config = load_shop_config(config_path)
    p = load_plan(plan, plan_opts)
    u = utilisation(p)
    q = quote(u, config, material=material, thickness_mm=thickness, pricing=pricing)
    doc = report_payload(u, q)
    example = is_example_config(config_path)
    doc["example_prices"] = example
    warn_problems(p)
    if out_dir is not None:
        pdf_doc = None
        if pdf:
            from metro.report.pdf import pdf_header

            header = pdf_header(part=part_name or plan.stem,
                                file=f"{plan.name} ({doc['kind']})", operator=operator,
                                machine=machine or config.machine_name,
                                command="nesting quote",
                                **{"shop file": ("EXAMPLE PRICES (bundled example values) "
                                                 if example else "") + str(q.config)})
            pdf_doc = ("Price quote", header, pdf_sections(doc))
        write_report(out_dir, overwrite, u, doc, SCHEMA_QUOTE, quote=q, pdf=pdf_doc)
    if as_json:
        if example:
            click.echo(f"nesting: warning: {EXAMPLE_NOTICE}", err=True)
        echo_json(doc, schema=SCHEMA_QUOTE, units={**UNITS, "money": q.currency})
        return
    for line in summary_lines(u):
        click.echo(line)
    if example:
        click.echo(f"  {EXAMPLE_NOTICE}")
    t = q.machine_time_s
    click.echo(f"  quote: {q.material} {q.thickness_mm:g} mm, material {q.material_cost}, "
               f"machine {q.machine_cost} ({t / 60:.1f} min), setup {q.setup_cost}, "
               f"margin {q.margin} -> total {q.total} {q.currency}")
    if out_dir is not None:
        click.echo(f"  report written to {out_dir}")


def pdf_sections(doc: dict[str, Any]) -> list[Any]:
    """The body of the quote's report.pdf: utilisation, the quote, the per-part split."""
    from metro.report.pdf import PdfTable, PdfText

    q, s, cur = doc["quote"], doc["sheet"], doc["quote"]["currency"]
    t = q["time"]
    plan = [("utilisation g", f"{doc['utilisation_percent']:.3f} %"),
            ("sheet S", f"{s['width_mm']:g} x {s['height_mm']:g} mm = {s['area_mm2']:.1f} mm² "
                        f"({s['source']})"),
            ("parts P (outer areas)", f"{doc['parts_area_mm2']:.1f} mm²"),
            ("holes G", f"{doc['holes_area_mm2']:.1f} mm²"),
            ("used AP = P - G", f"{doc['used_area_mm2']:.1f} mm²"),
            ("parts / holes / pierces",
             f"{doc['part_count']} / {doc['hole_count']} / {doc['pierce_count']}"),
            ("cut length", f"{doc['cut_length_mm']:.1f} mm")]
    price = [("material", f"{q['material']}, {q['thickness_mm']:g} mm ({q['pricing']})"),
             ("material cost", f"{q['material_cost']} {cur}"),
             ("machine cost (time x rate)", f"{q['machine_cost']} {cur} "
                                            f"({q['rate_per_hour']} {cur}/h)"),
             ("setup", f"{q['setup_cost']} {cur}"), ("subtotal", f"{q['subtotal']} {cur}"),
             (f"margin ({q['margin_percent']} %)", f"{q['margin']} {cur}"),
             ("TOTAL", f"{q['total']} {cur}"),
             ("cutting time", f"{t['cutting_s']:.1f} s at {q['cutting_speed_mm_min']:g} mm/min"),
             ("pierce time", f"{t['pierce_s']:.1f} s ({q['pierce_count']} x "
                             f"{q['pierce_time_s']:g} s)"),
             ("rapid moves", f"{t['rapid_s']:.1f} s ({q['rapid_length_mm']:.1f} mm)"),
             ("machine time", f"{t['total_s'] / 60:.2f} min")]
    notes = ([EXAMPLE_NOTICE] if doc.get("example_prices") else []) + list(q.get("notes", []))
    return [PdfTable(title="Plan", columns=["quantity", "value"], rows=plan, widths=[0.4, 0.6]),
            PdfTable(title="Quote", columns=["item", "value"], rows=price, widths=[0.4, 0.6]),
            PdfTable(title="Per part", columns=["part", f"by net area [{cur}]",
                                                f"by cut length [{cur}]"],
                     rows=[(str(p["id"]), p["price_by_area"], p["price_by_cut_length"])
                           for p in q["parts"]]),
            PdfText(title="Notes", lines=notes)]
