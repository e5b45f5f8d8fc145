"""The signed PDF report of ``metro report --pdf``: header, feature table, diagnosis, plots.

Page 1 is what a quality engineer files: the header (part, file, date, operator, machine,
toolkit version, what was read), the feature table (one row per characteristic: nominal,
measured, deviation, tolerance, PASS/FAIL), the diagnosis and a signature line. The plots
follow, one per page. Written with matplotlib's ``PdfPages`` (no other dependency); the
text uses the PDF core fonts so that it can be extracted (searched, copied) from the file.
"""

from __future__ import annotations

import logging
import os
import textwrap
from collections.abc import Iterable
from typing import Any

__all__ = ["feature_rows", "write_pdf_report"]

A4_IN = (8.27, 11.69)
_BLANK = "____________________"


def _f(value: float | None, fmt: str) -> str:
    return "-" if value is None else format(value, fmt)


def feature_rows(features: list[dict[str, Any]]) -> list[list[str]]:
    """Rows ``feature, characteristic, nominal, measured, deviation, tolerance, result`` of
    the report document's features (lengths in mm, deviations and tolerances in µm)."""
    rows: list[list[str]] = []
    for f in features:
        checks = {c["name"]: c for c in f.get("checks", [])}
        if f["kind"] == "circle":
            nom = f.get("nominal")
            d = 2 * f["lsci"]["radius_mm"]
            prof = checks.get("profile")
            rows.append([f["label"], "diameter (LSCI) [mm]",
                         _f(nom and nom["diameter_mm"], ".4f"), f"{d:.4f}",
                         _f(f["diameter_error_um"], "+.2f") + " µm" if nom else "-",
                         f"profile ±{prof['limit_um']:.2f} µm" if prof else "-",
                         ("PASS" if prof["ok"] else "FAIL") if prof else "-"])
            if prof:
                rows.append([f["label"], "profile max |dev| [µm]", "0",
                             f"{prof['value_um']:.2f}", f"{prof['value_um']:.2f} µm",
                             f"<= {prof['limit_um']:.2f} µm",
                             "PASS" if prof["ok"] else "FAIL"])
            ron = checks.get("roundness")
            rows.append([f["label"], "roundness RONt (MZCI) [µm]", "0",
                         f"{f['mzci']['ront_um']:.2f}", f"{f['mzci']['ront_um']:.2f} µm",
                         f"<= {ron['limit_um']:.2f} µm" if ron else "-",
                         ("PASS" if ron["ok"] else "FAIL") if ron else "-"])
            if nom and nom.get("center_mm") is not None and f["center_offset_um"] is not None:
                c = f["lsci"]["center_mm"]
                rows.append([f["label"], "centre (LSCI) [mm]",
                             f"({nom['center_mm'][0]:.4f}, {nom['center_mm'][1]:.4f})",
                             f"({c[0]:.4f}, {c[1]:.4f})",
                             f"{f['center_offset_um']:.2f} µm", "-", "-"])
        elif f["kind"] == "corner":
            v, nv = f["vertex_mm"], f.get("nominal_vertex_mm")
            rows.append([f["label"], "vertex [mm]",
                         "-" if nv is None else f"({nv[0]:.4f}, {nv[1]:.4f})",
                         f"({v[0]:.4f}, {v[1]:.4f})", "-", "-", "-"])
            rows.append([f["label"], "angle [deg]", "90", f"{f['angle_deg']:.3f}",
                         f"{f['angle_deg'] - 90:+.3f} deg", "-", "-"])
            rows.append([f["label"], "bisector deviation [µm]", "0",
                         f"{f['bisector_deviation_um']:+.2f}",
                         f"{f['bisector_deviation_um']:+.2f} µm", "-", "-"])
            rows.append([f["label"], "inscribed D4 deviation [µm]", "0",
                         f"{f['inscribed_d4_deviation_um']:+.2f}",
                         f"{f['inscribed_d4_deviation_um']:+.2f} µm", "-", "-"])
    return rows


def _header_lines(header: dict[str, str]) -> list[tuple[str, str]]:
    return [(k, v if v else _BLANK) for k, v in header.items()]


def _first_page(header: dict[str, str], rows: list[list[str]], diagnosis: list[str],
                verdict: str) -> Any:
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=A4_IN)
    y = 0.95

    def text(x: float, s: str, **kw: Any) -> None:
        fig.text(x, y, s, va="top", **kw)

    text(0.06, "Measured part report", fontsize=16, weight="bold")
    y -= 0.04
    for key, value in _header_lines(header):
        text(0.06, f"{key}:", fontsize=9, weight="bold")
        text(0.25, value, fontsize=9)
        y -= 0.018
    y -= 0.01
    text(0.06, f"Result: {verdict}", fontsize=12, weight="bold",
         color="black" if verdict == "PASS" else "darkred")
    y -= 0.03
    text(0.06, "Features", fontsize=11, weight="bold")
    y -= 0.02
    cols = ["feature", "characteristic", "nominal", "measured", "deviation", "tolerance",
            "result"]
    if rows:
        ax = fig.add_axes((0.04, y - 0.02 * (len(rows) + 1), 0.92, 0.02 * (len(rows) + 1)))
        ax.axis("off")
        table = ax.table(cellText=rows, colLabels=cols, loc="upper center", cellLoc="left",
                         colWidths=[0.09, 0.25, 0.15, 0.15, 0.12, 0.16, 0.08])
        table.auto_set_font_size(False)
        table.set_fontsize(7)
        y -= 0.02 * (len(rows) + 1) + 0.03
    else:
        text(0.06, "no features", fontsize=9)
        y -= 0.03
    text(0.06, "Diagnosis", fontsize=11, weight="bold")
    y -= 0.022
    for line in diagnosis or ["none above the thresholds"]:
        for k, part in enumerate(textwrap.wrap(line, 110) or [""]):
            text(0.06 if k == 0 else 0.08, part, fontsize=7)
            y -= 0.014
        if y < 0.12:
            text(0.06, "(continued in report.md)", fontsize=7)
            y -= 0.014
            break
    y = min(y - 0.02, 0.08)
    text(0.06, f"Checked by: {_BLANK}    Signature: {_BLANK}    Date: {_BLANK}", fontsize=9)
    return fig


def write_pdf_report(path: str | os.PathLike, doc: dict[str, Any], *, header: dict[str, str],
                     figures: Iterable[Any]) -> None:
    """Write the PDF report of the ``metro report`` document ``doc`` to ``path``.

    Parameters
    ----------
    path : path-like
        The PDF file (inside the temporary report folder).
    doc : dict
        The report document (:func:`metro.report.document.report_document`, JSON-safe).
    header : dict of str
        Header fields in order (``part``, ``file``, ``date``, ``operator``, ``machine``,
        ``toolkit``, ...); an empty value is printed as a line to fill in by hand.
    figures : iterable of matplotlib figures
        The plots, one page each (not closed here).
    """
    import matplotlib
    from matplotlib.backends.backend_pdf import PdfPages

    diagnosis = [f"{f['label']}: {d['kind']}: {d['evidence']}"
                 for f in doc["features"] for d in f.get("diagnosis", [])]
    verdict = "PASS" if doc["ok"] else "FAIL"
    # the core fonts' AFM metrics name their weight "medium": matplotlib logs a warning per
    # text for the "normal" weight it then uses; that is no problem of the report
    font_log = logging.getLogger("matplotlib.font_manager")
    level = font_log.level
    font_log.setLevel(logging.ERROR)
    with matplotlib.rc_context({"pdf.use14corefonts": True, "pdf.compression": 6}):
        first = _first_page(header, feature_rows(doc["features"]), diagnosis, verdict)
        try:
            with PdfPages(path, metadata={"Title": f"Measured part report: {header.get('part')}",
                                          "Creator": header.get("toolkit", "laserkit")}) as pdf:
                pdf.savefig(first)
                for fig in figures:
                    pdf.savefig(fig, bbox_inches="tight")
        finally:
            import matplotlib.pyplot as plt

            plt.close(first)
            font_log.setLevel(level)
