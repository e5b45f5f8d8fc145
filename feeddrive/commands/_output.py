"""Text shared by the feeddrive study commands: the "ours beside the thesis" lines and table.

The generic end of every command (report folder, ``--json`` or summary, where the report
went) is :func:`metro.output.emit`; this module holds what only the studies print.
Module-level imports: none beyond the standard library (``--help`` stays fast).
"""

from __future__ import annotations

from typing import Any

__all__ = ["agree_word", "fmt_value", "thesis_lines", "thesis_rows"]


def agree_word(value: bool | None) -> str:
    """``agree`` / ``DISAGREE`` / ``-`` (no verdict) for a thesis comparison entry."""
    return "-" if value is None else ("agree" if value else "DISAGREE")


def fmt_value(value: Any) -> str:
    """A float with 4 significant digits; anything else as ``str``."""
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def thesis_lines(entries: list[dict[str, Any]], *, section: str) -> list[str]:
    """Summary lines ``quantity: ours X, thesis Y -> verdict (note)`` under a heading."""
    if not entries:
        return []
    return [f"  thesis ({section}):"] + [
        f"    {e['quantity']}: ours {fmt_value(e['ours'])}, thesis {e['thesis']} -> "
        f"{agree_word(e['agree'])} ({e['note']})" for e in entries]


def thesis_rows(entries: list[dict[str, Any]]) -> list[str]:
    """The same entries as a Markdown table (``|`` in a note becomes ``/``)."""
    rows = ["| quantity | ours | thesis | verdict | note |", "|---|---|---|---|---|"]
    return rows + [f"| {e['quantity']} | {fmt_value(e['ours'])} | {e['thesis']} | "
                   f"{agree_word(e['agree'])} | {e['note'].replace('|', '/')} |"
                   for e in entries]
