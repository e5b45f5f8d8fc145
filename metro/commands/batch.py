"""``metro batch DIR_OR_GLOB`` / ``metro batch --manifest parts.csv``: the evaluation of
``metro report`` on many measured parts, one table of per-feature statistics across the
parts (mean, σ, min/max, Cp/Cpk against the tolerance) and a trend plot.

Characteristics of each part's circle and their limits: ``diameter_mm`` (LSCI, nominal ±
``diameter_tol_um``), ``ront_um`` (MZCI RONt ≤ ``tolerance_um``), ``profile_um`` (max
|deviation from the nominal| ≤ t/2), ``center_offset_um`` (no limit). See :func:`capability`.
Of each 90° corner (``--corner X,Y[:inner|outer]``, as ``metro report`` measures it; no
limits, as in ``metro report``): ``angle_deg``, ``bisector_deviation_um``,
``rounding_radius_mm``, ``inscribed_d4_deviation_um`` and ``vertex_offset_um`` (fitted
vertex from the nominal one).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import click

from metro.clikit import (
    EXIT_CODES_HELP,
    batch_exit_code,
    executor_options,
    json_option,
    out_options,
)
from metro.commands._batch_report import csv_text, features, markdown, plot_trend, stat_line

SCHEMA = "metro.batch/1"
UNITS = {"diameter_mm": "mm", "ront_um": "µm", "profile_um": "µm", "center_offset_um": "µm",
         "tolerance_um": "µm", "diameter_tol_um": "µm", "feed_mm_min": "mm/min",
         "angle_deg": "deg", "bisector_deviation_um": "µm", "rounding_radius_mm": "mm",
         "inscribed_d4_deviation_um": "µm", "vertex_offset_um": "µm"}
POINT_SUFFIXES = (".csv", ".txt", ".dat", ".xyz", ".asc", ".igs", ".iges")
#: Columns a manifest may have (``file`` is required; an empty cell takes the option's value).
MANIFEST_COLUMNS = ("file", "part", "circle", "corner", "tolerance_um", "diameter_tol_um",
                    "direction", "feed_mm_min", "filter", "units", "plane")
CHARACTERISTICS = ("diameter_mm", "ront_um", "profile_um", "center_offset_um")
CORNER_CHARACTERISTICS = ("angle_deg", "bisector_deviation_um", "rounding_radius_mm",
                          "inscribed_d4_deviation_um", "vertex_offset_um")
PART_COLUMNS = ("part", "file", "status", *CHARACTERISTICS, "n_points", "failed_checks",
                "error")
STAT_COLUMNS = ("feature", "characteristic", "unit", "n", "mean", "std", "min", "max",
                "nominal", "lsl", "usl", "cp", "cpk")


def capability(values: list[float] | tuple[float, ...], *, lsl: float | None = None,
               usl: float | None = None) -> dict[str, Any]:
    """Mean, sample standard deviation (n − 1), min, max, Cp and Cpk of ``values``.

    Cp = (USL − LSL) / (6 σ) needs both limits; Cpk = min(USL − μ, μ − LSL) / (3 σ) uses
    the limits given (one-sided: that one). Both are None with fewer than 2 values or σ = 0.

    >>> s = capability([1.0, 2.0, 3.0], lsl=0.0, usl=4.0)
    >>> round(s["cp"], 6), round(s["cpk"], 6)
    (0.666667, 0.666667)
    """
    import numpy as np

    x = np.asarray(values, dtype=float)
    n = int(x.size)
    out: dict[str, Any] = dict.fromkeys(("mean", "std", "min", "max", "cp", "cpk"), None)
    out["n"] = n
    if n == 0:
        return out
    mean = float(np.mean(x))
    std = float(np.std(x, ddof=1)) if n >= 2 else None
    out.update(mean=mean, std=std, min=float(np.min(x)), max=float(np.max(x)))
    if std is None or not std > 0:
        return out
    if lsl is not None and usl is not None:
        out["cp"] = (usl - lsl) / (6 * std)
    sides = ([usl - mean] if usl is not None else []) + ([mean - lsl] if lsl is not None else [])
    out["cpk"] = min(sides) / (3 * std) if sides else None
    return out


def _limits(char: str, spec: dict[str, Any], nominal_d: float | None) -> tuple[Any, Any, Any]:
    """(nominal, lsl, usl) of a characteristic for one part's spec."""
    t = spec.get("tolerance_um")
    if char == "diameter_mm":
        dt = spec.get("diameter_tol_um")
        if nominal_d is None or dt is None:
            return nominal_d, None, None
        return nominal_d, nominal_d - dt * 1e-3, nominal_d + dt * 1e-3
    if char == "ront_um":
        return None, None, t
    if char == "profile_um":
        return None, None, None if t is None else t / 2
    return None, None, None


def statistics(parts: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per-feature statistics across the evaluated parts: one row per characteristic and set
    of limits (parts with other nominals or tolerances form their own rows)."""
    groups: dict[tuple, list[float]] = {}
    for p in parts:
        if p["status"] == "failed":
            continue
        for feature, values in features(p):
            for char in (*CHARACTERISTICS, *CORNER_CHARACTERISTICS):
                v = values.get(char)
                if v is None:
                    continue
                key = (feature, char, *_limits(char, p["spec"], p.get("nominal_diameter_mm")))
                groups.setdefault(key, []).append(float(v))
    rows = []
    for (feature, char, nominal, lsl, usl), values in groups.items():
        row = {"feature": feature, "characteristic": char, "unit": UNITS[char],
               "nominal": nominal, "lsl": lsl, "usl": usl}
        row.update(capability(values, lsl=lsl, usl=usl))
        rows.append(row)
    order = {c: i for i, c in enumerate((*CHARACTERISTICS, *CORNER_CHARACTERISTICS))}
    return sorted(rows, key=lambda r: (r["feature"], order[r["characteristic"]]))


def find_point_files(pattern: str) -> list[Path]:
    """Point files in a folder or matching a glob (CSV/TXT/IGES suffixes, sorted)."""
    import glob

    from metro.errors import InputError
    p = Path(pattern)
    if p.is_dir():
        files = [f for f in p.iterdir() if f.is_file() and f.suffix.lower() in POINT_SUFFIXES]
    else:
        if not glob.has_magic(pattern) and not p.exists():
            raise InputError(f"{pattern}: no such file or folder")
        files = [Path(f) for f in glob.glob(pattern, recursive=True)
                 if Path(f).is_file() and Path(f).suffix.lower() in POINT_SUFFIXES]
    return sorted(files)


def _number(text: str, where: str, *, positive: bool = True) -> float:
    from metro.errors import InputError

    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not (math.isfinite(v) and (v > 0 or not positive)):
        raise InputError(f"{where}: expected a {'positive ' if positive else ''}number, "
                         f"got {text!r}")
    return v


def _check_spec(spec: dict[str, Any], where: str) -> dict[str, Any]:
    """Parse and check one part's spec (raises InputError naming ``where``)."""
    from metro.commands._report_common import DIRECTION_CHOICES, PLANE_CHOICES, UNIT_CHOICES
    from metro.errors import InputError
    from metro.evaluate.filter import parse_filter
    from metro.evaluate.roundness import parse_nominal
    from metro.fit.corner import parse_corner_spec

    try:
        if spec.get("circle"):
            parse_nominal(spec["circle"])
        for corner in _corner_specs(spec):
            if corner.lower() != "auto":
                parse_corner_spec(corner)
        parse_filter(spec.get("filter"))
    except InputError as exc:
        raise InputError(f"{where}: {exc}") from None
    for key, valid in (("direction", DIRECTION_CHOICES), ("units", UNIT_CHOICES),
                       ("plane", PLANE_CHOICES)):
        if spec.get(key) is not None and spec[key] not in valid:
            raise InputError(f"{where}: {key}: expected one of {', '.join(valid)}, "
                             f"got {spec[key]!r}")
    if spec.get("diameter_tol_um") is not None and not spec.get("circle"):
        raise InputError(f"{where}: diameter_tol_um needs a nominal circle (circle, e.g. D44)")
    return spec


def _corner_specs(spec: dict[str, Any]) -> list[str]:
    """The corners of a part's spec: ``X,Y[:inner|outer]`` or ``auto``, ``;`` between them."""
    return [c.strip() for c in (spec.get("corner") or "").split(";") if c.strip()]


def read_manifest(path: Path, defaults: dict[str, Any]) -> list[dict[str, Any]]:
    """The parts of a manifest CSV: one row per file (paths relative to the manifest's
    folder), its features and tolerances; an empty cell takes ``defaults``' value."""
    from metro.errors import InputError
    from metro.manifest import manifest_rows

    specs = []
    for where, cells in manifest_rows(path, MANIFEST_COLUMNS, what="parts", error=InputError):
        spec = dict(defaults)
        for key, value in cells.items():
            if key in ("tolerance_um", "diameter_tol_um", "feed_mm_min"):
                spec[key] = _number(value, f"{where}: {key}")
            elif key == "file":
                spec["file"] = value
            else:
                spec[key] = value if key in ("part", "circle", "corner", "filter") \
                    else value.lower()
        specs.append(_check_spec(spec, where))
    return specs


def evaluate_one(spec: dict[str, Any]) -> dict[str, Any]:
    """One part of a batch: the characteristics of ``metro report``'s circle, or why it failed.

    Module-level so that the process and Dask backends can pickle it.
    """
    from metro.clikit import EXIT_INTERNAL

    path = Path(spec["file"])
    row: dict[str, Any] = {"part": spec.get("part") or path.name, "file": str(path),
                           "feature": "circle 1", "spec": spec, "warnings": []}
    try:
        row.update(_evaluate(path, spec))
    except click.UsageError:
        raise
    except Exception as exc:  # noqa: BLE001 - a batch goes on past a failed part
        code = getattr(exc, "exit_code", None)
        if not isinstance(code, int):
            code = 3 if isinstance(exc, OSError) else EXIT_INTERNAL
        message = " ".join(str(exc).split())
        if isinstance(exc, OSError) and exc.filename:
            message = f"{exc.strerror or exc}: {exc.filename}"
        if code == EXIT_INTERNAL:
            message = f"internal error: {type(exc).__name__}: {message}"
        row.update(status="failed", error=message, exit_code=code, ok=False)
    return row


def _evaluate(path: Path, spec: dict[str, Any]) -> dict[str, Any]:
    from metro.commands._report_common import read_cloud
    from metro.evaluate.filter import parse_filter
    from metro.evaluate.roundness import parse_nominal
    from metro.report.report import evaluate_circle

    nominal = parse_nominal(spec["circle"]) if spec.get("circle") else None
    cloud = read_cloud(path, units=spec.get("units"), plane=spec.get("plane"), quiet=True,
                       min_points=4)
    corners = _measure_corners(cloud.points, _corner_specs(spec))
    base = {"n_points": cloud.n_points, "corners": corners, "error": "",
            "warnings": [f"{path.name} {p.where}: {p.message}" for p in cloud.skipped]}
    if nominal is None and corners:  # as metro report: corners only, no circle
        return {**base, "feature": None, "status": "ok", "ok": True, "failed_checks": [],
                **dict.fromkeys((*CHARACTERISTICS, "nominal_diameter_mm"))}
    ev = evaluate_circle(cloud.points, nominal=nominal, filter_upr=parse_filter(spec.get("filter")),
                         tolerance_um=spec.get("tolerance_um"), direction=spec.get("direction"),
                         feed_mm_min=spec.get("feed_mm_min"))
    d = ev.to_dict()
    diameter = 2 * d["lsci"]["radius_mm"]
    failed = [c["name"] for c in d["checks"] if not c["ok"]]
    profile = None if nominal is None else max(abs(v) for v in d["profile"]["deviation_um"])
    dtol = spec.get("diameter_tol_um")
    if nominal is not None and dtol is not None \
            and abs(diameter - nominal.diameter_mm) * 1e3 > dtol:
        failed.append("diameter")
    return {**base, "status": "out_of_tolerance" if failed else "ok", "ok": not failed,
            "diameter_mm": diameter, "ront_um": d["mzci"]["ront_um"], "profile_um": profile,
            "center_offset_um": (d["center_offset_um"] if nominal is not None
                                 and nominal.center_mm is not None else None),
            "nominal_diameter_mm": None if nominal is None else nominal.diameter_mm,
            "failed_checks": failed}


def _measure_corners(points: Any, specs: list[str]) -> list[dict[str, Any]]:
    """The corner characteristics of ``metro report --corner`` for each spec."""
    if not specs:
        return []
    from metro.report.report import measure_corners

    out = []
    for f in measure_corners(points, specs):
        d = f.to_dict()
        nominal = d.get("nominal_vertex_mm")
        offset = None if nominal is None else 1e3 * math.dist(d["vertex_mm"], nominal)
        out.append({"feature": d["label"], "corner_kind": d.get("corner_kind"),
                    "vertex_mm": d["vertex_mm"], "vertex_offset_um": offset,
                    **{k: d[k] for k in CORNER_CHARACTERISTICS[:-1]}})
    return out


@click.command(name="batch", epilog=EXIT_CODES_HELP, help=(
    "Evaluate many measured parts as metro report does (their circle: LSCI diameter, MZCI "
    "RONt, deviation from the nominal, centre offset) and summarise each characteristic "
    "across the parts: mean, standard deviation, min/max, Cp/Cpk against the tolerance. "
    "Parts come from a folder or glob of point files (the same --circle and tolerances for "
    "all) or from --manifest CSV: one row per file with columns "
    + ", ".join(MANIFEST_COLUMNS) + " (file required; empty cells take the options' "
    "values). --corner X,Y[:inner|outer] (repeatable; in a manifest: ';' between corners) "
    "adds each part's 90 degree corners as metro report measures them (angle, bisector "
    "deviation, rounding, D4 deviation, vertex offset; no limits), and without --circle "
    "only the corners are evaluated. "
    "--tolerance-um T: MZCI RONt <= T and |deviation| <= T/2 (as metro report); "
    "--diameter-tol-um T: LSCI diameter within nominal ± T. Goes on past a failed file "
    "(named on stderr) and exits at the end with its code (3 input, 4 computation; the "
    "worst one), else 1 if a part is out of tolerance.\n\n"
    "Example: metro batch 'parts/*.csv' --circle D44@0,0 --tolerance-um 30 "
    "--diameter-tol-um 20 --out parts-batch"))
@click.argument("pattern", metavar="DIR_OR_GLOB", required=False)
@click.option("--manifest", "manifest", default=None, metavar="CSV",
              type=click.Path(dir_okay=False, path_type=Path),
              help="Parts listed one per row with their features and tolerances.")
@click.option("--circle", "circle_spec", default=None, metavar="D44[@X,Y]",
              help="Nominal circle of every part (diameter mm, optional centre).")
@click.option("--corner", "corners", multiple=True, metavar="X,Y[:inner|outer]|auto",
              help="A 90 degree corner of every part (repeatable), as in metro report.")
@click.option("--tolerance-um", type=click.FloatRange(min=0, min_open=True), default=None,
              help="Zone width t, µm: RONt <= t and, with --circle, |deviation| <= t/2.")
@click.option("--diameter-tol-um", type=click.FloatRange(min=0, min_open=True), default=None,
              help="± limit on the LSCI diameter about the nominal, µm (needs --circle).")
@click.option("--filter", "filter_text", default=None, metavar="15upr|50upr|150upr|500upr",
              help="Gaussian filter before the evaluation (default: none).")
@click.option("--direction", type=click.Choice(("ccw", "cw")), default=None,
              help="Direction the circles were cut in (for the diagnosis).")
@click.option("--feed", "feed_mm_min", type=click.FloatRange(min=0, min_open=True),
              default=None, metavar="MM_PER_MIN", help="Cutting feed in mm/min.")
@click.option("--units", type=click.Choice(("mm", "inch", "um")), default=None,
              help="Units of the files' numbers (default: from the file, else mm).")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Write the statistics table as CSV here.")
@executor_options(default="auto")
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, pattern: str | None, manifest: Path | None,
            circle_spec: str | None, corners: tuple[str, ...], tolerance_um: float | None,
            diameter_tol_um: float | None, filter_text: str | None, direction: str | None,
            feed_mm_min: float | None, units: str | None, csv_path: Path | None,
            backend: str, workers: int | None, scheduler: str | None, as_json: bool,
            out_dir: Path | None, overwrite: bool) -> None:
    """Evaluate every part, summarise, exit as :func:`metro.clikit.batch_exit_code` says."""
    import sys

    from tqdm import tqdm

    from metro.atomic import atomic_write
    from metro.cliparams import check_output_target
    from metro.executor import make_executor
    from metro.output import json_document, write_report

    if (pattern is None) == (manifest is None):
        raise click.UsageError("give either DIR_OR_GLOB or --manifest CSV (one of them)")
    check_output_target(out_dir, overwrite)
    check_output_target(csv_path, overwrite, option="--csv")
    defaults = {"circle": circle_spec, "corner": ";".join(corners) or None,
                "tolerance_um": tolerance_um, "plane": None,
                "diameter_tol_um": diameter_tol_um, "filter": filter_text, "units": units,
                "direction": direction, "feed_mm_min": feed_mm_min}
    if manifest is not None:
        specs = read_manifest(manifest, defaults)
    else:
        files = find_point_files(pattern)
        if not files:
            raise click.UsageError(f"no point files ({', '.join(POINT_SUFFIXES)}) found in "
                                   f"{pattern!r}")
        specs = [_check_spec({**defaults, "file": str(f)}, "options") for f in files]
    quiet = getattr(ctx.obj, "verbosity", 0) < 0
    bar = tqdm(total=len(specs), unit="part", file=sys.stderr,
               disable=quiet or not sys.stderr.isatty())
    with make_executor("dask" if scheduler else backend, n_chunks=len(specs),
                       max_workers=workers, scheduler=scheduler,
                       describe=lambda s: s["file"]) as ex, bar:
        parts = ex.map(evaluate_one, specs, progress=bar.update)
    for p in parts:
        if not quiet:
            for w in p.get("warnings", []):
                click.echo(f"metro: warning: {w}", err=True)
        if p["status"] == "failed":
            msg = p["error"]
            click.echo(f"metro: error: {msg}" if p["file"] in msg or Path(p["file"]).name in msg
                       else f"metro: error: {p['file']}: {msg}", err=True)
    stats = statistics(parts)
    n_failed = sum(p["status"] == "failed" for p in parts)
    n_out = sum(p["status"] == "out_of_tolerance" for p in parts)
    public = [{k: v for k, v in p.items() if k not in ("spec", "warnings", "exit_code")}
              | {k: p["spec"].get(k) for k in ("circle", "corner", "tolerance_um",
                                               "diameter_tol_um")}
              for p in parts]
    doc = {"input": {"manifest": None if manifest is None else str(manifest), "pattern": pattern},
           "n_files": len(parts), "n_ok": len(parts) - n_failed - n_out,
           "n_out_of_tolerance": n_out, "n_failed": n_failed,
           "ok": n_failed == 0 and n_out == 0, "statistics": stats, "parts": public}
    stats_csv = csv_text(stats, STAT_COLUMNS)
    if out_dir is not None:
        def write(w: Any) -> None:
            plot = w.figure(plot_trend(doc), "trend.png") if stats else None
            w.text("summary.csv", stats_csv)
            w.text("parts.csv", csv_text(public, PART_COLUMNS))
            w.markdown(markdown(doc, plot))

        write_report(out_dir, doc, schema=SCHEMA, units=UNITS, overwrite=overwrite,
                     write=write)
    if csv_path is not None:
        atomic_write(csv_path, stats_csv)
    if as_json:
        click.echo(json_document(doc, schema=SCHEMA, units=UNITS), nl=False)
    else:
        for p in public:
            if p["status"] == "failed":
                click.echo(f"{p['part']}: FAILED ({p['error']})")
                continue
            line = (f"{p['part']}:" if p["diameter_mm"] is None else
                    f"{p['part']}: D {p['diameter_mm']:.4f} mm, RONt {p['ront_um']:.2f} µm"
                    + ("" if p["profile_um"] is None else f", profile {p['profile_um']:.2f} µm"))
            click.echo(line + (f"  OUT OF TOLERANCE ({', '.join(p['failed_checks'])})"
                               if p["status"] == "out_of_tolerance" else ""))
            for c in p.get("corners", []):
                click.echo(f"  {c['feature']}: angle {c['angle_deg']:.3f} deg, bisector "
                           f"deviation {c['bisector_deviation_um']:+.2f} µm, rounding "
                           f"{c['rounding_radius_mm']:.3f} mm")
        click.echo("")
        for row in stats:
            click.echo(stat_line(row))
        click.echo(f"{doc['n_ok']} of {len(parts)} part(s) in tolerance"
                   + (f", {n_out} out of tolerance" if n_out else "")
                   + (f", {n_failed} failed" if n_failed else ""))
        if out_dir is not None:
            click.echo(f"report written to {out_dir}")
    code = batch_exit_code([p["exit_code"] for p in parts if p["status"] == "failed"],
                           verdict_failed=n_out > 0)
    if code:
        ctx.exit(code)
