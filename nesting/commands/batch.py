"""``nesting batch DIR_OR_GLOB``: utilisation of many plans, one CSV summary."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from metro.clikit import EXIT_CODES_HELP, EXIT_INTERNAL, batch_exit_code, executor_options
from nesting.commands._options import DXF_SUFFIXES, IMAGE_SUFFIXES, load_plan, plan_options

COLUMNS = ("file", "status", "utilisation_percent", "sheet_width_mm", "sheet_height_mm",
           "sheet_area_mm2", "parts_area_mm2", "holes_area_mm2", "part_count", "hole_count",
           "cut_length_mm", "pierce_count", "scrap_area_mm2", "free_rectangle_area_mm2",
           "scale_px_per_mm", "problem_count", "ignored_count", "error")


def find_plans(pattern: str) -> list[Path]:
    """Plans in a folder or matching a glob pattern (DXF and image suffixes, sorted).

    Files with other suffixes (a ``*`` glob over a folder with notes or CSVs) are left
    out, as in a folder; a pattern without wildcards that names nothing is an input
    error (exit 3).
    """
    import glob

    from nesting.errors import InputError

    p = Path(pattern)
    suffixes = DXF_SUFFIXES + IMAGE_SUFFIXES
    if p.is_dir():
        files = [f for f in p.iterdir() if f.is_file() and f.suffix.lower() in suffixes]
    else:
        if not glob.has_magic(pattern) and not p.exists():
            raise InputError(f"{pattern}: no such file or folder")
        files = [Path(f) for f in glob.glob(pattern, recursive=True)
                 if Path(f).is_file() and Path(f).suffix.lower() in suffixes]
    return sorted(files)


def _row(path: Path, u: Any) -> dict[str, Any]:
    d = u.to_dict()
    fr = d["largest_free_rectangle"]
    return {"file": str(path), "status": "ok", "utilisation_percent": d["utilisation_percent"],
            "sheet_width_mm": d["sheet"]["width_mm"], "sheet_height_mm": d["sheet"]["height_mm"],
            "sheet_area_mm2": d["sheet"]["area_mm2"], "parts_area_mm2": d["parts_area_mm2"],
            "holes_area_mm2": d["holes_area_mm2"], "part_count": d["part_count"],
            "hole_count": d["hole_count"], "cut_length_mm": d["cut_length_mm"],
            "pierce_count": d["pierce_count"], "scrap_area_mm2": d["scrap_area_mm2"],
            "free_rectangle_area_mm2": None if fr is None else fr["area_mm2"],
            "scale_px_per_mm": d["scale_px_per_mm"], "problem_count": len(d["problems"]),
            "ignored_count": d["ignored_count"], "error": ""}


MANIFEST_COLUMNS = ("file", "sheet", "units")


def read_manifest(path: Path, opts: Any) -> list[tuple[str, Any]]:
    """The plans of a manifest CSV: one row per file (a path relative to the manifest's
    folder) with its own ``sheet`` (WxH in mm) and DXF ``units``; an empty cell takes the
    option's value. Returns ``(file, PlanOptions)`` pairs; errors name the line."""
    import dataclasses

    from metro.manifest import manifest_rows
    from nesting.commands._options import UNITS, SheetSize
    from nesting.errors import InputError

    plans = []
    for where, cells in manifest_rows(path, MANIFEST_COLUMNS, what="plans", error=InputError):
        f = Path(cells["file"])
        change: dict[str, Any] = {}
        if "sheet" in cells:
            try:
                change["sheet"] = SheetSize().convert(cells["sheet"], None, None)
            except click.BadParameter as exc:
                raise InputError(f"{where}: sheet: {exc.message}") from None
        if "units" in cells:
            if cells["units"].lower() not in UNITS:
                raise InputError(f"{where}: units: expected one of {', '.join(UNITS)}, got "
                                 f"{cells['units']!r}")
            if f.suffix.lower() not in DXF_SUFFIXES:
                raise InputError(f"{where}: units: for DXF plans only, {f.name} is an image")
            change["units"] = cells["units"].lower()
        plans.append((str(f), dataclasses.replace(opts, **change)))
    return plans


def analyse_one(item: tuple[str, Any, bool]) -> tuple[dict[str, Any], int | None]:
    """One plan of a batch: its CSV row, and the exit code of its failure (None if ok).

    Module-level so that the process and Dask backends can pickle it.
    """
    from nesting.utilisation import utilisation

    name, plan_opts, remnant = item
    path = Path(name)
    try:
        return _row(path, utilisation(load_plan(path, plan_opts), remnant=remnant)), None
    except click.UsageError:
        raise
    except Exception as exc:  # noqa: BLE001 - batch goes on past a failed plan
        code = getattr(exc, "exit_code", None)
        if not isinstance(code, int):
            code = 3 if isinstance(exc, OSError) else EXIT_INTERNAL
        message = " ".join(str(exc).split())
        if code == EXIT_INTERNAL:
            message = f"internal error: {type(exc).__name__}: {message}"
        return {"file": name, "status": "failed", "error": message}, code


@click.command(name="batch", epilog=EXIT_CODES_HELP)
@click.argument("pattern", metavar="DIR_OR_GLOB", required=False)
@click.option("--manifest", default=None, metavar="CSV",
              type=click.Path(dir_okay=False, path_type=Path),
              help="Plans listed one per row, each with its own sheet and units: columns "
                   + ", ".join(MANIFEST_COLUMNS) + " (file required, relative to the "
                   "manifest; an empty cell takes the option's value).")
@plan_options
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Write the summary CSV here (default: stdout).")
@click.option("--overwrite", is_flag=True, help="Replace an existing --csv file.")
@click.option("--no-remnant", is_flag=True, help="Skip the largest-free-rectangle search.")
@executor_options(default="auto")
@click.pass_context
def command(ctx: click.Context, pattern: str | None, manifest: Path | None, plan_opts: Any,
            csv_path: Path | None,
            overwrite: bool, no_remnant: bool, backend: str, workers: int | None,
            scheduler: str | None) -> None:
    """Utilisation of every plan in a folder or matching a glob (DXF and images).

    Or the plans a --manifest CSV lists, each with its own sheet size and DXF units.
    Goes on past a plan that fails (its row says why) and exits with the failure's code at
    the end (3 input, 4 computation; the worst one), as metro batch does.
    Example: nesting batch 'plans/*.dxf' --csv summary.csv
    """
    import csv
    import io
    import sys

    from tqdm import tqdm

    from metro.atomic import atomic_write
    from metro.cliparams import check_output_target
    from metro.executor import make_executor

    if (pattern is None) == (manifest is None):
        raise click.UsageError("give either DIR_OR_GLOB or --manifest CSV (one of them)")
    check_output_target(csv_path, overwrite, option="--csv")
    if manifest is not None:
        plans = read_manifest(manifest, plan_opts)
    else:
        plans = [(str(path), plan_opts) for path in find_plans(pattern)]
        if not plans:
            raise click.UsageError(f"no DXF or image plans found in {pattern!r}")
    files = [Path(name) for name, _ in plans]
    quiet = getattr(ctx.obj, "verbosity", 0) < 0
    items = [(name, opts, not no_remnant) for name, opts in plans]
    bar = tqdm(total=len(items), unit="plan", file=sys.stderr,
               disable=quiet or not sys.stderr.isatty())
    with make_executor("dask" if scheduler else backend, n_chunks=len(items),
                       max_workers=workers, scheduler=scheduler,
                       describe=lambda item: item[0]) as ex, bar:
        results = ex.map(analyse_one, items, progress=bar.update)
    rows, codes = [], []
    for (row, code), path in zip(results, files, strict=True):
        rows.append(row)
        if code is not None:
            codes.append(code)
            message = row["error"]
            click.echo(f"nesting: error: {message}" if str(path) in message
                       else f"nesting: error: {path}: {message}", err=True)
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({k: ("" if r.get(k) is None else r.get(k, "")) for k in COLUMNS})
    if csv_path is None:
        click.echo(buf.getvalue(), nl=False)
    else:
        atomic_write(csv_path, buf.getvalue())
    ok = len(rows) - len(codes)
    click.echo(f"nesting: {ok} of {len(rows)} plan(s) analysed"
               + (f", {len(codes)} failed" if codes else ""), err=True)
    code = batch_exit_code(codes)
    if code:
        ctx.exit(code)
