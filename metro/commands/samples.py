"""``metro samples``: list the bundled sample files; ``metro samples copy DIR`` copies them, so
that an installed toolkit (no clone, no ``data/samples/``) can run the README's examples."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import EXIT_CODES_HELP, json_option

SCHEMA = "metro.samples/1"

#: What each bundled sample is (files not listed here are shown without a description).
DESCRIPTIONS = {
    "hole-d44.csv": "CMM scan of a diameter-44 hole, F 2000 mm/min, CCW (metro report)",
    "hole-d44.igs": "the same hole as IGES points (metro info, metro report)",
    "corner-inner.csv": "scan along a 90 degree inner corner, F 15000 mm/min (metro report)",
    "corner-inner.igs": "the same corner as IGES points",
    "thesis-like.dxf": "600 x 400 mm nesting plan, 7 parts (nesting analyze, quote)",
    "thesis-plan.png": "the same plan as an image (nesting analyze --sheet 600x400)",
    "large-plan.dxf": "a larger nesting plan (nesting quote, batch)",
    "shop-example.toml": "example shop file, EXAMPLE prices (nesting quote --config)",
    "testpart1.nc": "G-code of the thesis's test part 1 (feeddrive program, simulate)",
    "testpart2_inch.nc": "G-code in inches, G20 (feeddrive program info)",
    "grbl_nameplate.nc": "a Grbl-style engraving program",
    "plasma_flange.nc": "a plasma-cutting flange program",
}


def bundled_samples() -> list[Path]:
    """The bundled sample files (``data/samples/``), sorted by name."""
    from metro.resources import list_data

    return [p for p in list_data("samples") if not p.name.startswith(".")]


def _rows() -> list[dict[str, Any]]:
    return [{"name": p.name, "size_bytes": p.stat().st_size,
             "description": DESCRIPTIONS.get(p.name, ""), "path": str(p)}
            for p in bundled_samples()]


def _list(as_json: bool) -> None:
    from metro.output import echo_json

    rows = _rows()
    if as_json:
        echo_json({"samples": rows}, schema=SCHEMA, units={"size_bytes": "byte"})
        return
    for r in rows:
        click.echo(f"{r['name']:<20} {r['size_bytes']:>9} bytes  {r['description']}".rstrip())
    click.echo(f"{len(rows)} sample(s); copy them with: metro samples copy data/samples")


@click.group(name="samples", invoke_without_command=True, epilog=EXIT_CODES_HELP, help=(
    "The bundled sample inputs (measured parts, plans, G-code, an example shop file): "
    "without a subcommand, list them; 'metro samples copy DIR' copies them to DIR.\n\n"
    "Example (an installed toolkit, to run the README's examples): "
    "metro samples copy data/samples"))
@json_option
@click.pass_context
def command(ctx: click.Context, as_json: bool) -> None:
    """List the samples when no subcommand is given."""
    if ctx.invoked_subcommand is None:
        _list(as_json)


@command.command(name="list", help="List the bundled sample files.")
@json_option
def list_cmd(as_json: bool) -> None:
    _list(as_json)


@command.command(name="copy", epilog=EXIT_CODES_HELP, help=(
    "Copy the bundled samples into DIR (created if missing). Refuses, before copying "
    "anything, a file that exists in DIR unless --overwrite; each file is written "
    "atomically.\n\nExample: metro samples copy data/samples"))
@click.argument("folder", metavar="DIR", type=click.Path(file_okay=False, path_type=Path))
@click.option("--overwrite", is_flag=True, help="Replace files that exist in DIR.")
@json_option
def copy_cmd(folder: Path, overwrite: bool, as_json: bool) -> None:
    from metro.atomic import atomic_write
    from metro.output import echo_json

    if folder.exists() and not folder.is_dir():
        raise click.UsageError(f"{folder} is not a folder")
    samples = bundled_samples()
    clashes = [p.name for p in samples if (folder / p.name).exists()]
    if clashes and not overwrite:
        raise click.UsageError(f"{len(clashes)} file(s) exist in {folder} "
                               f"({', '.join(clashes[:4])}{', ...' if len(clashes) > 4 else ''})"
                               "; pass --overwrite to replace them")
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for p in samples:
        atomic_write(folder / p.name, p.read_bytes(), exclusive=not overwrite)
        written.append(str(folder / p.name))
    if as_json:
        echo_json({"folder": str(folder), "files": written, "replaced": sorted(clashes)},
                  schema="metro.samples-copy/1", units={})
        return
    click.echo(f"{len(written)} sample(s) copied to {folder}"
               + (f" ({len(clashes)} replaced)" if clashes else ""))
