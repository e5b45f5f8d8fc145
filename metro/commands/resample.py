"""``metro resample POINTS --step 0.01 --out F``: smoothing spline, dense resampling."""

from __future__ import annotations

from pathlib import Path

import click

from metro.clikit import EXIT_CODES_HELP, json_option
from metro.cliparams import check_output_target
from metro.commands._points_options import points_options, warn_skipped
from metro.output import echo_json

SUFFIXES = {".csv": "csv", ".txt": "csv", ".igs": "iges", ".iges": "iges"}


@click.command(name="resample", epilog=EXIT_CODES_HELP)
@points_options
@click.option("--step", "step_mm", type=float, default=None,
              help="Arc-length step of the resampled contour in mm (e.g. 0.01).")
@click.option("--n-points", type=click.IntRange(min=2), default=None,
              help="Number of resampled points (instead of --step).")
@click.option("--noise-um", type=float, default=None,
              help="Measurement noise sigma in µm for the smoothing (default: "
                   "cross-validated).")
@click.option("--closed/--open", "closed", default=None,
              help="Closed or open contour (default: decided from the points).")
@click.option("--keep-outliers", is_flag=True,
              help="Fit the spline through outliers too (they are reported either way).")
@click.option("--out", "out_path", type=click.Path(dir_okay=False, path_type=Path),
              required=True, help="Output file: .csv/.txt (CSV) or .igs/.iges (IGES).")
@click.option("--overwrite", is_flag=True, help="Replace an existing --out file.")
@json_option
def command(points: str, units: str | None, plane: str | None, curve_points: int,
            step_mm: float | None, n_points: int | None, noise_um: float | None,
            closed: bool | None, keep_outliers: bool, out_path: Path, overwrite: bool,
            as_json: bool) -> None:
    """Fit a smoothing spline to POINTS (periodic for a closed contour; outliers reported
    and left out) and write it resampled densely to --out, as CSV or IGES by suffix.
    3-D points are written in their projection plane's coordinates (x, y for points on
    z = const; see the plane in `metro info`).

    Example: metro resample data/samples/hole-d44.igs --step 0.01 --out dense.csv
    """
    suffix = out_path.suffix.lower()
    if suffix not in SUFFIXES:
        raise click.UsageError(f"--out {out_path}: unknown suffix {suffix!r}; expected one of "
                               f"{', '.join(SUFFIXES)}")
    if (step_mm is None) == (n_points is None):
        raise click.UsageError("give exactly one of --step or --n-points")
    if step_mm is not None and not step_mm > 0:
        raise click.UsageError(f"--step must be > 0, got {step_mm}")
    if noise_um is not None and not noise_um > 0:
        raise click.UsageError(f"--noise-um must be > 0, got {noise_um}")
    check_output_target(out_path, overwrite)  # before the fit, not after it
    import logging

    from metro.atomic import atomic_write
    from metro.errors import InputError
    from metro.io import csv_text, read_points
    from metro.points.spline import fit_contour

    cloud = read_points(points, units=units, plane=plane, curve_points=curve_points)
    warn_skipped(cloud)
    if cloud.n_points < 12:
        raise InputError(f"{cloud.source}: fewer than 12 points ({cloud.n_points}): too few "
                         f"for a smoothing spline")
    try:
        contour = fit_contour(cloud.points, closed=closed, noise_um=noise_um,
                              outliers="keep" if keep_outliers else "drop")
    except InputError as exc:  # name the file
        raise InputError(f"{cloud.source}: {exc}") from None
    out = contour.outliers
    if out.n_outliers:
        shown = ", ".join(f"#{i} ({r:+.1f} µm)" for i, r in
                          zip(out.index[:5], out.residual_um[:5], strict=True))
        logging.getLogger("metro").warning(
            "%d outlier(s) %s the spline (threshold %.1f µm): %s", out.n_outliers,
            "kept in" if keep_outliers else "left out of", out.threshold_um, shown)
    dense = contour.resample(step_mm=step_mm, n_points=n_points)
    fmt = SUFFIXES[suffix]
    if fmt == "csv":
        text = csv_text(dense)
    else:
        from metro.io.iges_write import iges_text

        text = iges_text(dense, kind="polyline", units="mm", name=out_path.name, author="metro")
    # the final rename refuses a file another run wrote since the check above (exit 2)
    atomic_write(out_path, text, exclusive=not overwrite)
    seg = len(dense) if contour.closed else len(dense) - 1
    actual_step = contour.length_mm / max(seg, 1)
    payload = {"input": cloud.to_dict(), "contour": contour.to_dict(),
               "output": {"path": str(out_path), "format": fmt, "n_points": int(len(dense)),
                          "step_mm": actual_step}}
    if as_json:
        echo_json(payload, schema="metro.resample/1", units={"length": "mm", "noise": "um"})
        return
    click.echo(f"{cloud.source}: {cloud.n_points} points -> "
               f"{'closed' if contour.closed else 'open'} spline, length "
               f"{contour.length_mm:.4f} mm, smoothing {contour.smoothing} "
               f"(sigma {contour.noise_um:.2f} µm), {out.n_outliers} outlier(s)")
    click.echo(f"wrote {out_path}: {len(dense)} points, step {actual_step:.6g} mm ({fmt})")
