"""What a command prints and writes: the JSON envelope and the ``--out`` report folder.

:func:`json_document` and :func:`echo_json` give the one JSON document of ``--json``
(``schema``, ``version``, ``units``, strict JSON); :class:`ReportWriter` and
:func:`write_report` the report folder (written through :func:`metro.atomic.report_folder`);
:func:`emit` finishes a command with both.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from metro.atomic import atomic_write, report_folder, save_figure, use_agg
from metro.clikit import toolkit_version

# ----------------------------------------------------------------------------- JSON

def _json_default(obj: Any) -> Any:
    try:
        import numpy as np
    except ImportError:  # pragma: no cover
        np = None
    if np is not None:
        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, np.ndarray):
            return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "to_dict"):
        return obj.to_dict()
    from decimal import Decimal

    if isinstance(obj, Decimal):
        return str(obj)
    raise TypeError(f"cannot write {type(obj).__name__} as JSON")


def _finite(obj: Any) -> Any:
    """Replace non-finite floats by None so that the document is strict JSON."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    return obj


def json_document(payload: dict[str, Any], *, schema: str, units: dict[str, str]) -> str:
    """Serialise ``payload`` with the toolkit's envelope: ``schema``, ``version``, ``units``.

    NumPy scalars and arrays, ``Path``, ``Decimal`` (as a string) and objects with
    ``to_dict()`` are converted; NaN and infinities become ``null``.
    """
    doc = {"schema": schema, "version": toolkit_version(), "units": dict(units)}
    doc.update(payload)
    text = json.dumps(doc, default=_json_default, allow_nan=True)
    return json.dumps(_finite(json.loads(text)), indent=2, allow_nan=False) + "\n"


def echo_json(payload: dict[str, Any], *, schema: str, units: dict[str, str]) -> None:
    """Print one JSON document on stdout (see :func:`json_document`)."""
    click.echo(json_document(payload, schema=schema, units=units), nl=False)


# ----------------------------------------------------------------------------- numbers

def fmt_number(value: float | None, *, resolution: float, digits: int = 4) -> str:
    """``value`` with ``digits`` significant digits (trailing zeros dropped, like ``g``), in
    fixed point and never finer than ``resolution``: below half of it, ``0`` (float
    round-off of an exact zero prints as 0, not as ``4.89e-16``). None or non-finite: ``-``.

    >>> fmt_number(4.89e-16, resolution=1e-3), fmt_number(-245.04, resolution=1e-3)
    ('0', '-245')
    >>> fmt_number(-3.277e-05, resolution=1e-6), fmt_number(12345.6, resolution=1e-3)
    ('-0.000033', '12346')
    """
    if value is None or not math.isfinite(value):
        return "-"
    if abs(value) < resolution / 2:
        return "0"
    finest = max(0, -math.floor(math.log10(resolution)))
    decimals = max(0, min(finest, digits - 1 - math.floor(math.log10(abs(value)))))
    text = f"{value:.{decimals}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "0") else text


# ----------------------------------------------------------------------------- output

class ReportWriter:
    """The temporary report folder handed to the ``write`` callback of :func:`emit`.

    ``folder`` is the temporary folder (it becomes ``--out`` when the command succeeds);
    :meth:`figure` saves and closes a matplotlib figure there, :meth:`text` writes a file,
    :meth:`markdown` writes ``report.md``. ``report.json`` is written by :func:`emit`.
    """

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def figure(self, fig: Any, name: str) -> str:
        """Save ``fig`` as ``name`` in the report folder; return ``name``."""
        save_figure(fig, self.folder / name)
        return name

    def text(self, name: str, data: str | bytes) -> Path:
        """Write ``data`` to the file ``name`` of the report folder."""
        return atomic_write(self.folder / name, data)

    def markdown(self, lines: str | list[str]) -> Path:
        """Write ``report.md`` (a string, or lines joined with newlines)."""
        return self.text("report.md", lines if isinstance(lines, str) else "\n".join(lines))


def write_report(out_dir: str | os.PathLike, doc: dict[str, Any], *, schema: str,
                 units: dict[str, str], overwrite: bool,
                 write: Callable[[ReportWriter], None]) -> Path:
    """Write a report folder: ``write(writer)`` adds plots and Markdown, then ``report.json``.

    Everything is written inside :func:`report_folder`: an exception leaves no folder.
    """
    use_agg()
    with report_folder(out_dir, overwrite=overwrite) as tmp:
        write(ReportWriter(tmp))
        atomic_write(tmp / "report.json", json_document(doc, schema=schema, units=units))
    return Path(out_dir)


def emit(doc: dict[str, Any], *, schema: str, units: dict[str, str], as_json: bool,
         summary_lines: Callable[[dict[str, Any]], list[str]],
         out_dir: str | os.PathLike | None = None, overwrite: bool = False,
         write: Callable[[ReportWriter], None] | None = None) -> None:
    """Finish a command: write the ``--out`` report, then print JSON or the summary.

    With ``out_dir`` the report folder is written first (:func:`write_report`, ``write``
    adds the plots and ``report.md``; ``report.json`` is the same document as ``--json``).
    Then either one JSON document on stdout (``as_json``), or ``summary_lines(doc)`` one
    per line followed by ``report written to OUT`` when a report was written.
    """
    if out_dir is not None:
        if write is None:
            raise TypeError("emit: out_dir needs a write callback")
        write_report(out_dir, doc, schema=schema, units=units, overwrite=overwrite,
                     write=write)
    if as_json:
        echo_json(doc, schema=schema, units=units)
        return
    for line in summary_lines(doc):
        click.echo(line)
    if out_dir is not None:
        click.echo(f"report written to {out_dir}")
