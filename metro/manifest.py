"""Manifest CSVs of the batch commands (``metro batch``, ``nesting batch``): one row a file.

A header names the columns (case-insensitive; ``file`` required); blank lines and lines
starting with ``#`` are skipped; a cell left empty is not given (the caller's default
applies). Every message names the manifest and the line in the file.
"""

from __future__ import annotations

import csv
from pathlib import Path

__all__ = ["manifest_rows"]


def manifest_rows(path: Path, columns: tuple[str, ...], *, what: str,
                  error: type[Exception]) -> list[tuple[str, dict[str, str]]]:
    """``(where, cells)`` per row of the manifest ``path``: ``where`` is ``"NAME line N"``,
    ``cells`` the row's non-empty cells by column, ``file`` a path (relative to the
    manifest's folder when not absolute). ``what`` names the rows in the message for a
    manifest without any (``"plans"``, ``"parts"``); errors are ``error`` (exit 3)."""
    path = Path(path)
    if not path.is_file():
        raise error(f"{path}: no such manifest file")
    text = path.read_text(encoding="utf-8-sig")
    rows = [(n, r) for n, r in enumerate(csv.reader(text.splitlines()), start=1)
            if any(c.strip() for c in r) and not r[0].lstrip().startswith("#")]
    header = [h.strip().lower() for h in rows[0][1]] if rows else []
    unknown = [h for h in header if h not in columns]
    if not rows or unknown or "file" not in header:
        why = (f"unknown column(s) {', '.join(map(repr, unknown))}" if unknown
               else "no 'file' column" if rows else "empty manifest")
        raise error(f"{path.name} line {rows[0][0] if rows else 1}: {why}; expected "
                    f"columns {', '.join(columns)} (file required)")
    out = []
    for n, row in rows[1:]:
        where = f"{path.name} line {n}"
        if len(row) > len(header):
            raise error(f"{where}: {len(row)} cells, the header has {len(header)}")
        cells = {h: c.strip() for h, c in zip(header, row, strict=False) if c.strip()}
        if "file" not in cells:
            raise error(f"{where}: no file named")
        f = Path(cells["file"])
        cells["file"] = str(f if f.is_absolute() else path.parent / f)
        out.append((where, cells))
    if not out:
        raise error(f"{path.name}: no {what} listed (only a header)")
    return out
