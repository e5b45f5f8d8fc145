"""Report documents of ``nesting analyze`` and ``nesting quote``: JSON payload and Markdown.

:func:`report_payload` is the JSON document (``--json`` and ``report.json`` are the same);
:func:`report_markdown` renders it for ``report.md``. Units: mm, mm^2, % for utilisation,
s and min for times, money as decimal strings with the currency code.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

from nesting.utilisation import DEFINITION, Utilisation

SCHEMA_ANALYZE = "nesting.analyze/1"
SCHEMA_QUOTE = "nesting.quote/1"
UNITS = {"length": "mm", "area": "mm2", "utilisation": "%", "time": "s", "scale": "px/mm"}


def report_payload(u: Utilisation, quote: Any = None) -> dict[str, Any]:
    """The JSON payload (without the schema/version/units envelope of ``echo_json``)."""
    doc = u.to_dict()
    if quote is not None:
        doc["quote"] = quote.to_dict()
    return doc


def _f(x: float | None, nd: int = 1) -> str:
    return "-" if x is None else f"{x:,.{nd}f}"


def report_markdown(doc: dict[str, Any], *, images: dict[str, str] | None = None) -> str:
    """Markdown report from a :func:`report_payload` document; ``images``: caption -> file."""
    sheet = doc["sheet"]
    lines = [f"# Material utilisation: `{doc['source']}`", ""]
    lines += [f"**g = {doc['utilisation_percent']:.3f} %**", "", f"Definition: {DEFINITION}.", ""]
    lines += ["| quantity | value |", "|---|---|",
              f"| sheet S | {_f(sheet['width_mm'])} x {_f(sheet['height_mm'])} mm = "
              f"{_f(sheet['area_mm2'])} mm² ({sheet['source']}) |",
              f"| parts P (outer areas) | {_f(doc['parts_area_mm2'])} mm² |",
              f"| holes G | {_f(doc['holes_area_mm2'])} mm² |",
              f"| used AP = P - G | {_f(doc['used_area_mm2'])} mm² |",
              f"| scrap S - AP | {_f(doc['scrap_area_mm2'])} mm² |",
              f"| parts / holes | {doc['part_count']} / {doc['hole_count']} |",
              f"| cut length | {_f(doc['cut_length_mm'])} mm |",
              f"| pierces | {doc['pierce_count']} |"]
    if doc.get("utilisation_pixel_ratio_percent") is not None:
        lines.append(f"| pixel ratio (P - G) / S in pixels | "
                     f"{doc['utilisation_pixel_ratio_percent']:.3f} % |")
        lines.append(f"| scaled g = AP / S | {doc['utilisation_scaled_percent']:.3f} % |")
        lines.append(f"| headline | {doc['headline'].replace('_', ' ')}: "
                     f"{doc['headline_reason']} |")
    if doc.get("scale_px_per_mm") is not None:
        sc = doc["scale"]
        lines.append(f"| scale | {doc['scale_px_per_mm']:.4f} px/mm ({sc['method']}"
                     f"{'; ' + sc['detail'] if sc.get('detail') else ''}) |")
    lines += ["", "Other denominators, for comparison with other tools:", "",
              f"- outer areas only, P / S: {_f(doc['utilisation_outer_only_percent'], 3)} %",
              f"- AP / bounding box of the parts: {_f(doc['utilisation_bbox_percent'], 3)} %",
              f"- AP / used strip (sheet height x used length): "
              f"{_f(doc['utilisation_strip_percent'], 3)} %", ""]
    fr = doc.get("largest_free_rectangle")
    if fr:
        lines += [f"Largest free rectangle (usable remnant): {_f(fr['width_mm'])} x "
                  f"{_f(fr['height_mm'])} mm at x = {_f(fr['x_mm'])}, y = {_f(fr['y_mm'])} mm "
                  f"({fr['method']}{', exact' if fr['exact'] else ', lower bound'}).", ""]
    if doc["ignored"]:
        counts = Counter(i["kind"] for i in doc["ignored"])
        lines += ["Left out: " + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())) + ".", ""]
    if doc["problems"]:
        lines += ["## Reader notes", ""]
        lines += [f"- `{p['code']}`: {p['message']}" + (f" ({p['where']})" if p["where"] else "")
                  for p in doc["problems"][:50]]
        if len(doc["problems"]) > 50:
            lines.append(f"- ... and {len(doc['problems']) - 50} more (see report.json)")
        lines.append("")
    for caption, name in (images or {}).items():
        lines += [f"![{caption}]({name})", ""]
    if "quote" in doc:
        lines += quote_markdown(doc["quote"])
    lines += ["## Parts", "", "| id | outer area mm² | holes | holes area mm² | net area mm² | "
              "perimeter mm |", "|---:|---:|---:|---:|---:|---:|"]
    for p in doc["parts"]:
        lines.append(f"| {p['id']} | {_f(p['area_mm2'], 2)} | {p['hole_count']} | "
                     f"{_f(p['holes_area_mm2'], 2)} | {_f(p['net_area_mm2'], 2)} | "
                     f"{_f(p['perimeter_mm'], 2)} |")
    lines.append("")
    return "\n".join(lines)


def quote_markdown(q: dict[str, Any]) -> list[str]:
    """Markdown lines of the quote section."""
    cur = q["currency"]
    lines = ["## Quote", "", f"Material {q['material']}, {q['thickness_mm']} mm; "
             f"config `{q['config']}`.", "", "| item | value |", "|---|---|"]
    for key, label in (("material_cost", "material"), ("machine_cost", "machine (time x rate)"),
                       ("setup_cost", "setup"), ("subtotal", "subtotal"),
                       ("margin", f"margin ({q['margin_percent']} %)"), ("total", "**total**")):
        lines.append(f"| {label} | {q[key]} {cur} |")
    t = q["time"]
    lines += [f"| cutting time | {t['cutting_s']:.1f} s at {q['cutting_speed_mm_min']} mm/min |",
              f"| pierce time | {t['pierce_s']:.1f} s ({q['pierce_count']} x "
              f"{q['pierce_time_s']} s) |",
              f"| rapid moves | {t['rapid_s']:.1f} s ({_f(q['rapid_length_mm'])} mm) |",
              f"| machine time | {t['total_s'] / 60:.2f} min |", ""]
    lines += ["Per part (by net area / by cut length):", "", f"| id | by area {cur} | "
              f"by cut length {cur} |", "|---:|---:|---:|"]
    for p in q["parts"]:
        lines.append(f"| {p['id']} | {p['price_by_area']} | {p['price_by_cut_length']} |")
    lines += ["", *(f"> {n}" for n in q.get("notes", [])), ""]
    return lines
