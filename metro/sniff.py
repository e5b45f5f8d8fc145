"""What kind of file is this? A look at the content, not the suffix, for the CLIs.

:func:`sniff` reads the first bytes of a file and names its kind: ``dxf`` (ASCII DXF by its
group-code/value line pairs, binary DXF by its sentinel), ``iges`` (the ``S`` section mark
in column 73 and a sequence number in columns 74-80), ``gcode`` (lines of RS274 words with
at least one G or M word), ``csv`` (lines of numbers), ``png``, ``tiff``, ``jpeg``, ``bmp``,
``pdf``; ``None`` when it cannot tell (the reader then decides). :func:`check_kind` turns a
file of the wrong kind into one line (``part.dxf: this is a DXF drawing; 'metro report'
reads CMM points (CSV, IGES); use 'nesting analyze' for it``), an
:class:`~metro.errors.InputError` (exit 3).

Only sure answers count: a file the sniffer cannot place is passed on to the reader, so a
reader never loses a file it could read.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path

__all__ = ["sniff", "check_kind", "KIND_NAMES", "READERS"]

#: what each kind is, in an error message
KIND_NAMES = {
    "dxf": "a DXF drawing",
    "iges": "an IGES file",
    "gcode": "a G-code program",
    "csv": "a CSV of numbers (points)",
    "png": "a PNG image",
    "tiff": "a TIFF image",
    "jpeg": "a JPEG image",
    "bmp": "a BMP image",
    "pdf": "a PDF document",
}

#: the command that reads each kind
READERS = {
    "dxf": "nesting analyze",
    "iges": "metro report",
    "gcode": "feeddrive simulate program",
    "csv": "metro report",
    "png": "nesting analyze",
    "tiff": "nesting analyze",
    "jpeg": "nesting analyze",
    "bmp": "nesting analyze",
}

_MAGIC = (
    (b"\x89PNG\r\n\x1a\n", "png"),
    (b"II*\x00", "tiff"),
    (b"MM\x00*", "tiff"),
    (b"\xff\xd8\xff", "jpeg"),
    (b"%PDF-", "pdf"),
    (b"AutoCAD Binary DXF", "dxf"),
)

_HEAD_BYTES = 65536
_MAX_LINES = 200

_NUMBER = r"[-+]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][-+]?\d+)?"
_NUMBER_RE = re.compile(_NUMBER)
_SPLIT_RE = re.compile(r"[,;\s]+")
# one RS274 word: a letter and a number, a parameter (#1) or an expression ([...])
_WORD = rf"[A-Za-z]\s*(?:{_NUMBER}|#\d+|\[[^\]]*\]|=\s*\S+)"
_GCODE_LINE_RE = re.compile(rf"^\s*/?\s*(?:(?:{_WORD}|\([^)]*\)|#\d+\s*=\s*\S+)\s*)+(?:;.*)?$")
_GM_WORD_RE = re.compile(r"(?<![A-Za-z])[GgMm]\s*\d")
_COMMENT_ONLY_RE = re.compile(r"^\s*(?:\([^)]*\)\s*|;.*|%.*|O\d+.*|o\d+.*)$")


def _head(path: str | Path) -> bytes:
    with open(path, "rb") as fh:
        return fh.read(_HEAD_BYTES)


def _is_dxf(lines: list[str]) -> bool:
    """ASCII DXF: group-code lines (integers) alternating with value lines, the first
    ``0`` group a ``SECTION`` (after optional ``999`` comments)."""
    start = next((i for i, ln in enumerate(lines) if ln.strip()), len(lines))
    stripped = [ln.strip() for ln in lines[start:]]
    pairs = list(zip(stripped[0::2], stripped[1::2], strict=False))[:20]
    if len(pairs) < 2:
        return False
    for code, value in pairs:
        if not re.fullmatch(r"-?\d{1,4}", code):
            return False
        if code == "999":
            continue
        return code == "0" and value.upper() == "SECTION"
    return False


def _is_iges(lines: list[str]) -> bool:
    """IGES: the first line's column 73 is the section letter ``S`` and columns 74-80 a
    sequence number."""
    first = next((ln.rstrip("\r\n") for ln in lines if ln.strip()), "")
    return len(first) >= 80 and first[72] == "S" and first[73:80].strip().isdigit()


def _is_gcode(lines: list[str]) -> bool:
    body = [ln for ln in lines if ln.strip() and not _COMMENT_ONLY_RE.match(ln)]
    if not body:
        return False
    words = sum(1 for ln in body if _GCODE_LINE_RE.match(ln))
    return words >= 0.8 * len(body) and any(_GM_WORD_RE.search(ln) for ln in body)


def _is_numbers(lines: list[str]) -> bool:
    body = [ln.strip() for ln in lines if ln.strip() and not ln.lstrip().startswith("#")]
    if not body:
        return False
    rows = 0
    for ln in body:
        fields = [f for f in _SPLIT_RE.split(ln) if f]
        if len(fields) >= 2 and all(_NUMBER_RE.fullmatch(f) for f in fields):
            rows += 1
    # a header line or two (names, units) may stand before the numbers
    return rows >= 1 and rows >= 0.8 * len(body) - 2


def sniff(path: str | Path) -> str | None:
    """Name the kind of the file at ``path`` from its content (see the module docstring);
    ``None`` when it cannot tell or cannot read it.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
    ...     _ = f.write("0\\nSECTION\\n2\\nENTITIES\\n0\\nENDSEC\\n0\\nEOF\\n")
    >>> sniff(f.name)
    'dxf'
    >>> os.unlink(f.name)
    """
    try:
        head = _head(path)
    except OSError:
        return None
    for magic, kind in _MAGIC:
        if head.startswith(magic):
            return kind
    if head.startswith(b"BM") and len(head) >= 26 and head[6:10] == b"\x00\x00\x00\x00":
        return "bmp"
    if b"\x00" in head[:4096]:
        return None
    text = head.decode("latin-1")
    if len(head) == _HEAD_BYTES:  # the last line may be cut
        text = text.rsplit("\n", 1)[0]
    lines = text.splitlines()[:_MAX_LINES]
    if text.startswith("\ufeff") or text.startswith("ï»¿"):
        lines[0] = lines[0].lstrip("\ufeffï»¿")
    for kind, test in (("dxf", _is_dxf), ("iges", _is_iges), ("gcode", _is_gcode),
                       ("csv", _is_numbers)):
        if test(lines):
            return kind
    return None


def check_kind(path: str | Path, accepted: Iterable[str], *, command: str,
               reads: str) -> str | None:
    """Raise :class:`metro.errors.InputError` (exit 3) when ``path`` is surely a kind not in
    ``accepted``; return the sniffed kind (or None).

    Parameters
    ----------
    path : str or Path
        The input file.
    accepted : iterable of str
        Kinds the command reads (keys of :data:`KIND_NAMES`).
    command : str
        The command, e.g. ``"metro report"``.
    reads : str
        What it reads, e.g. ``"CMM points (CSV, IGES)"``.
    """
    kind = sniff(path)
    if kind is None or kind in set(accepted) or kind not in READERS:
        return kind  # unknown, right, or read by none of ours: the command decides
    from metro.errors import InputError

    other = READERS.get(kind)
    hint = f"; use '{other}' for it" if other and other != command else ""
    raise InputError(f"{path}: this is {KIND_NAMES[kind]}, not what '{command}' reads "
                     f"({reads}){hint}")
