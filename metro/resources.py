"""Bundled data files (the repository's ``data/`` folder, installed as ``metro._data``).

Machine presets (``machines/*.toml``), sample inputs (``samples/``) and thesis tables
(``thesis/``) are read through here by all three packages, never relative to the
repository, so they are found after a plain ``pip install .`` from any directory.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def data_path(relative: str) -> Path:
    """Return the path of a bundled data file, e.g. ``data_path("machines/mazak-stx48.toml")``.

    Raises
    ------
    FileNotFoundError
        If no such file is bundled.
    """
    path = Path(str(files("metro._data").joinpath(relative)))
    if not path.exists():
        raise FileNotFoundError(f"no bundled data file {relative!r} (looked in {path.parent})")
    return path


def list_data(folder: str, pattern: str = "*") -> list[Path]:
    """Bundled files in ``folder`` matching ``pattern``, sorted by name."""
    root = Path(str(files("metro._data").joinpath(folder)))
    return sorted(p for p in root.glob(pattern) if p.is_file())
