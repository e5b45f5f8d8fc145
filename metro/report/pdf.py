"""Signed PDF reports: a generic A4 document writer and the report of ``metro report --pdf``.

:func:`write_pdf_document` writes what a quality engineer files: a title, the header (part,
file, date, operator, machine, toolkit version, ...), the result (PASS/FAIL, when there is a
verdict), sections of tables (:class:`PdfTable`) and text (:class:`PdfText`) flowing over as
many pages as they need, a signature line, then the plots, one per page. ``metro report``,
``metro compare``, ``nesting quote`` and ``feeddrive simulate program`` use it
(:func:`write_pdf_report` builds the sections of ``metro report``). Written with matplotlib's
``PdfPages`` (no other dependency) into memory, then to the file with
:func:`metro.atomic.atomic_write` (a temporary file and a rename); the text uses the PDF core
fonts so that it can be extracted (searched, copied) from the file.
"""

from __future__ import annotations

import io
import logging
import os
import textwrap
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = ["PdfTable", "PdfText", "feature_rows", "pdf_header", "write_pdf_document",
           "write_pdf_report"]

A4_IN = (8.27, 11.69)
_BLANK = "____________________"
_TOP, _BOTTOM = 0.95, 0.10  # the text area of a page, as fractions of its height
_ROW_H, _LINE_H = 0.015, 0.014
# the core fonts encode Latin-1 only: what the toolkit's texts use beyond it, spelled out
_LATIN1 = {"≤": "<=", "≥": ">=", "−": "-", "–": "-", "—": "-", "→": "->", "σ": "sigma",
           "…": "...", "’": "'", "“": '"', "”": '"', "⁻": "^-", "⁰": "^0", "τ": "tau",
           "ζ": "zeta", "α": "alpha"}


@dataclass(frozen=True, kw_only=True)
class PdfTable:
    """A table section: ``columns`` headings, ``rows`` of strings, relative column
    ``widths`` (default equal); long tables continue on the next page."""

    title: str
    columns: Sequence[str]
    rows: Sequence[Sequence[str]]
    widths: Sequence[float] | None = None

    def __post_init__(self) -> None:
        n = len(self.columns)
        if any(len(r) != n for r in self.rows):
            raise ValueError(f"PdfTable {self.title!r}: every row needs {n} cells")
        if self.widths is not None and len(self.widths) != n:
            raise ValueError(f"PdfTable {self.title!r}: expected {n} widths, "
                             f"got {len(self.widths)}")


@dataclass(frozen=True, kw_only=True)
class PdfText:
    """A text section: ``lines`` wrapped at ``width`` characters (``empty`` when none)."""

    title: str
    lines: Sequence[str] = field(default_factory=list)
    empty: str = "none"
    width: int = 110


def latin1(text: str) -> str:
    """``text`` in the Latin-1 the PDF core fonts can show (see ``_LATIN1``, else ``?``)."""
    text = "".join(_LATIN1.get(c, c) for c in str(text))
    return text.encode("latin-1", "replace").decode("latin-1")


def pdf_header(*, part: str, file: str, operator: str = "", machine: str = "",
               command: str, **more: str) -> dict[str, str]:
    """The header fields in their order: part, file, date (now, local time), operator,
    machine, toolkit (version and ``command``), then ``more``; an empty value is printed as
    a line to fill in by hand."""
    import datetime as dt

    from metro.clikit import toolkit_version

    return {"part": part, "file": file,
            "date": dt.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
            "operator": operator, "machine": machine,
            "toolkit": f"laserkit {toolkit_version()} ({command})", **more}


class _Pages:
    """The text pages being laid out: a cursor ``y`` from the top, a new page when full."""

    def __init__(self, title: str) -> None:
        self.title = title
        self.figures: list[Any] = []
        self.y = 0.0
        self.new_page()

    def new_page(self) -> None:
        import matplotlib.pyplot as plt

        self.fig = plt.figure(figsize=A4_IN)
        self.figures.append(self.fig)
        self.y = _TOP
        if len(self.figures) > 1:
            self.text(0.06, f"{self.title} (continued, page {len(self.figures)})", fontsize=8)
            self.y -= 0.03

    def room(self, height: float) -> None:
        if self.y - height < _BOTTOM:
            self.new_page()

    def text(self, x: float, s: str, **kw: Any) -> None:
        self.fig.text(x, self.y, latin1(s), va="top", **kw)

    def table(self, t: PdfTable) -> None:
        self.room(0.03 + 2 * _ROW_H)
        self.text(0.06, t.title, fontsize=11, weight="bold")
        self.y -= 0.02
        if not t.rows:
            self.text(0.06, "none", fontsize=9)
            self.y -= 0.03
            return
        widths = list(t.widths or [1.0] * len(t.columns))
        widths = [w / sum(widths) for w in widths]
        rows = [[latin1(c) for c in r] for r in t.rows]
        while rows:
            fit = max(1, int((self.y - _BOTTOM) / _ROW_H) - 1)
            chunk, rows = rows[:fit], rows[fit:]
            h = _ROW_H * (len(chunk) + 1)
            ax = self.fig.add_axes((0.04, self.y - h, 0.92, h))
            ax.axis("off")
            table = ax.table(cellText=chunk, colLabels=[latin1(c) for c in t.columns],
                             loc="upper center", cellLoc="left", colWidths=widths)
            table.auto_set_font_size(False)
            table.set_fontsize(7)
            self.y -= h + 0.03
            if rows:
                self.new_page()

    def lines(self, t: PdfText) -> None:
        self.room(0.03 + _LINE_H)
        self.text(0.06, t.title, fontsize=11, weight="bold")
        self.y -= 0.022
        for line in t.lines or [t.empty]:
            for k, part in enumerate(textwrap.wrap(latin1(line), t.width) or [""]):
                self.room(_LINE_H)
                self.text(0.06 if k == 0 else 0.08, part, fontsize=7)
                self.y -= _LINE_H
        self.y -= 0.01


def _layout(title: str, header: dict[str, str], verdict: str | None,
            sections: Iterable[PdfTable | PdfText]) -> list[Any]:
    pages = _Pages(title)
    pages.text(0.06, title, fontsize=16, weight="bold")
    pages.y -= 0.04
    for key, value in header.items():
        pages.text(0.06, f"{key}:", fontsize=9, weight="bold")
        pages.text(0.25, value if value else _BLANK, fontsize=9)
        pages.y -= 0.018
    pages.y -= 0.01
    if verdict is not None:
        pages.text(0.06, f"Result: {verdict}", fontsize=12, weight="bold",
                   color="black" if verdict == "PASS" else "darkred")
        pages.y -= 0.03
    for section in sections:
        (pages.table if isinstance(section, PdfTable) else pages.lines)(section)
    if pages.y < 0.09:  # the signature line sits at the foot of the last text page
        pages.new_page()
    pages.y = 0.07
    pages.text(0.06, f"Checked by: {_BLANK}    Signature: {_BLANK}    Date: {_BLANK}",
               fontsize=9)
    return pages.figures


def write_pdf_document(path: str | os.PathLike, *, title: str, header: dict[str, str],
                       sections: Iterable[PdfTable | PdfText], figures: Iterable[Any] = (),
                       verdict: str | None = None) -> None:
    """Write a report to sign and file as the PDF ``path`` (atomically).

    Parameters
    ----------
    path : path-like
        The PDF file; written through a temporary file and a rename.
    title : str
        The document's title (first line of page 1, the PDF's Title).
    header : dict of str
        Header fields in order (see :func:`pdf_header`); an empty value is printed as a
        line to fill in by hand.
    sections : iterable of PdfTable or PdfText
        The body, in order; it flows over as many pages as it needs.
    figures : iterable of matplotlib figures
        The plots, one page each after the text (not closed here).
    verdict : str, optional
        ``PASS``, ``FAIL`` or another word, printed as ``Result: ...``; None: no line.
    """
    import matplotlib
    from matplotlib.backends.backend_pdf import PdfPages

    from metro.atomic import atomic_write

    # the core fonts' AFM metrics name their weight "medium": matplotlib logs a warning per
    # text for the "normal" weight it then uses; that is no problem of the report
    font_log = logging.getLogger("matplotlib.font_manager")
    level = font_log.level
    font_log.setLevel(logging.ERROR)
    buffer = io.BytesIO()
    pages: list[Any] = []
    try:
        with matplotlib.rc_context({"pdf.use14corefonts": True, "pdf.compression": 6}):
            pages = _layout(title, header, verdict, sections)
            with PdfPages(buffer, metadata={"Title": latin1(f"{title}: {header.get('part')}"),
                                            "Creator": header.get("toolkit", "laserkit")}) as pdf:
                for page in pages:
                    pdf.savefig(page)
                for fig in figures:
                    pdf.savefig(fig, bbox_inches="tight")
    finally:
        import matplotlib.pyplot as plt

        for page in pages:
            plt.close(page)
        font_log.setLevel(level)
    atomic_write(path, buffer.getvalue())


# ------------------------------------------------------------------ metro report's document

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
        Header fields in order (:func:`pdf_header`: ``part``, ``file``, ``date``,
        ``operator``, ``machine``, ``toolkit``, ...).
    figures : iterable of matplotlib figures
        The plots, one page each (not closed here).
    """
    diagnosis = [f"{f['label']}: {d['kind']}: {d['evidence']}"
                 for f in doc["features"] for d in f.get("diagnosis", [])]
    sections = [PdfTable(title="Features",
                         columns=["feature", "characteristic", "nominal", "measured",
                                  "deviation", "tolerance", "result"],
                         rows=feature_rows(doc["features"]),
                         widths=[0.09, 0.25, 0.15, 0.15, 0.12, 0.16, 0.08]),
                PdfText(title="Diagnosis", lines=diagnosis,
                        empty="none above the thresholds")]
    write_pdf_document(path, title="Measured part report", header=header, sections=sections,
                       figures=figures, verdict="PASS" if doc["ok"] else "FAIL")
