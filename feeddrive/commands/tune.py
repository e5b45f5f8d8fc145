"""``feeddrive tune``: recommend Kp, Kd, Kff per axis from simulated tests."""

from __future__ import annotations

from typing import Any

import click

from feeddrive.commands._machine_options import (
    ideal_option,
    inertia_option,
    load,
    preset_options,
)
from metro.atomic import check_new_output
from metro.clikit import executor_options, json_option, out_options, progress_wanted
from metro.output import emit

SCHEMA = "feeddrive.tune/1"
UNITS = {
    "objective_um": "um", "per_test_um": "um", "kp": "bit/mm", "kd": "Kd*Kc V per mm/10 ms",
    "kff": "bit/V", "kv_per_s": "1/s", "position_gain_0_01_per_s": "0.01/s", "td_s": "s",
    "ff_percent": "% of 1/(K1 Kg)", "peak_current_a": "A", "imax_a": "A",
    "acceleration_m_s2": "m/s2", "gain_margin_db": "dB", "phase_margin_deg": "deg",
    "improvement_percent": "%", "radius_mm": "mm", "leg_mm": "mm", "feed_mm_min": "mm/min",
}


def describe_chunk(item: tuple[Any, Any]) -> str:
    """Name a failed sweep chunk by its parameter sets (for :class:`metro.executor.ItemError`)."""
    import numpy as np

    from feeddrive.tune.objective import PARAMS

    sets = np.atleast_2d(item[1])
    return (f"parameter sets ({', '.join(PARAMS)}; 1/s, s, %) "
            + np.array2string(sets, threshold=24, separator=", ", max_line_width=10**6,
                              formatter={"float_kind": lambda v: f"{v:.6g}"}))


def _axis_line(name: str, d: dict[str, Any]) -> str:
    return (f"    {name}: Kp {d['kp']:.5g} bit/mm, Kd {d['kd']:.5g}, Kff {d['kff']:.4g}  |  "
            f"Kv {d['kv_per_s']:.4g} 1/s (position gain {d['position_gain_0_01_per_s']:.0f} "
            f"x0.01/s), Td {d['td_s'] * 1e3:.3g} ms, feed-forward {d['ff_percent']:.3g} %")


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of a tune document."""
    rec, cur, con = doc["recommended"], doc["current"], doc["constraints"]
    tests = ", ".join(t["label"] for t in doc["settings"]["tests"])
    imp = doc["improvement_percent"]
    lines = [f"{doc['machine']}: tune for {doc['objective']} over {tests}"
             f"{' (ideal loop)' if doc['settings']['ideal'] else ''}",
             f"  recommended ({rec['objective_um']:.4g} µm):"]
    lines += [_axis_line(a, rec[a]) for a in ("x", "y")]
    lines.append(f"  current ({cur['objective_um']:.4g} µm"
                 f"{'' if doc['current_feasible'] else ', violates a constraint'}):")
    lines += [_axis_line(a, cur[a]) for a in ("x", "y")]
    lines.append("  predicted improvement: "
                 + (f"{imp:.1f} %" if imp is not None else "n/a"))
    pk, dz = con["peak_current_a"], con["damping_ratio"]
    lines.append(
        f"  constraints: peak current x/y {pk['x']:.3g}/{pk['y']:.3g} A (Imax {con['imax_a']:g}),"
        f" damping x/y {dz['x']:.3g}/{dz['y']:.3g} (floor {con['floors']['damping_ratio']:g}),"
        f" GM {min(con['gain_margin_db'].values()):.3g} dB, "
        f"PM {min(con['phase_margin_deg'].values()):.3g} deg, DAC "
        f"{'saturated' if con['dac_saturated'] else 'not saturated'}")
    lines.append(f"  binding constraint: {con['binding'] or 'none'}"
                 + (f"; at search bounds: {', '.join(con['at_bounds'])}"
                    if con["at_bounds"] else ""))
    lines.append("  checks (thesis rules of thumb vs the search):")
    for c in doc["checks"]:
        verdict = ("agree" if c["agree"] else "DIFFERS") if c["applies"] else "n/a"
        lines.append(f"    [{verdict}] {c['rule']}: {c['found']}")
    return lines


def _tests(test: tuple[str, ...], radius_mm: float, feed_mm_min: float, leg_mm: float,
           corner_feed: float | None, corner_mode: str, programs: tuple[str, ...]) -> list[Any]:
    from feeddrive.tune.objective import TuneTest

    out = [TuneTest(kind="program", program_path=str(p)) for p in programs]
    for kind in test or (() if programs else ("circle",)):
        if kind == "circle":
            out.append(TuneTest(kind="circle", radius_mm=radius_mm, feed_mm_min=feed_mm_min))
        else:
            out.append(TuneTest(kind="corner", leg_mm=leg_mm, mode=corner_mode,
                                feed_mm_min=corner_feed or feed_mm_min))
    return out


@click.command(name="tune", help=(
    "Search Kp, Kd, Kff of X and Y (grid maps, then scipy's differential evolution on the "
    "batch simulator) to minimise a contour-error measure over one or more tests, subject "
    "to peak current <= Imax, no DAC saturation, damping ratio >= a floor, acceleration "
    "within the axis limit and gain/phase margins above floors. Prints the recommended "
    "settings in panel units (Kp bit/mm, Kd, Kff) and conventional units (Kv 1/s, position "
    "gain 0.01/s, Td, feed-forward %), the improvement against the current settings, the "
    "binding constraint and the thesis's rules of thumb as checks. --out writes report.md, "
    "report.json and the maps map_kp.png and map_kd_kff.png. Exit codes: 0 ok, 2 usage, "
    "3 input error, 4 no feasible setting or a simulation failed."))
@preset_options
@click.option("--test", "test", multiple=True, type=click.Choice(["circle", "corner"]),
              help="Test to tune for (repeatable; default: circle unless --program).")
@click.option("--program", "programs", multiple=True,
              type=click.Path(exists=True, dir_okay=False),
              help="G-code program to tune for (repeatable): max |contour error| of its cuts.")
@click.option("--radius", "radius_mm", type=float, default=30.0, show_default=True,
              help="Circle radius R [mm].")
@click.option("--feed", "feed_mm_min", type=float, default=2000.0, show_default=True,
              help="Feed F of the circle (and of the corner unless --corner-feed) [mm/min].")
@click.option("--leg-mm", "leg_mm", type=float, default=20.0, show_default=True,
              help="Length of each leg of the corner test [mm] (as 'study corner').")
@click.option("--corner-feed", "corner_feed", type=float, default=None,
              help="Feed of the corner test [mm/min] (default: --feed).")
@click.option("--mode", "corner_mode", type=click.Choice(["exact-stop", "continuous"]),
              default="exact-stop", show_default=True,
              help="Block transition of the corner test, G61 / G64 (as 'study corner').")
@click.option("--objective", type=click.Choice(["contour", "roundness", "corner"]),
              default="contour", show_default=True,
              help="Measure: max |contour error|, roundness (max - min radial error) or the "
                   "corner deviation; the worst test counts.")
@click.option("--kv-range", nargs=2, type=float, default=(20.0, 300.0), show_default=True,
              metavar="LO HI", help="Search range of Kv [1/s] (equal values fix it).")
@click.option("--td-range", nargs=2, type=float, default=(0.0, 0.003), show_default=True,
              metavar="LO HI", help="Search range of the derivative time Td [s].")
@click.option("--ff-range", nargs=2, type=float, default=(0.0, 100.0), show_default=True,
              metavar="LO HI", help="Search range of the feed-forward [% of 1/(K1 Kg)].")
@click.option("--matched", is_flag=True, help="Give Y the settings of X.")
@click.option("--damping-min", type=float, default=1.0, show_default=True,
              help="Floor of the damping ratio (1: no oscillation).")
@click.option("--gm-min", "gm_min_db", type=float, default=6.0, show_default=True,
              help="Floor of the gain margin [dB] (loop with one period of delay).")
@click.option("--pm-min", "pm_min_deg", type=float, default=45.0, show_default=True,
              help="Floor of the phase margin [deg].")
@click.option("--accel-max", "accel_max_m_s2", type=float, default=None,
              help="Acceleration limit of both axes [m/s2] (default: the preset's rapid "
                   "acceleration per axis).")
@ideal_option
@inertia_option()
@click.option("--grid", "grid_n", type=click.IntRange(2, 50), default=7, show_default=True,
              help="Points per axis of each grid map.")
@click.option("--maxiter", type=click.IntRange(0, 1000), default=12, show_default=True,
              help="Generations of the differential evolution.")
@click.option("--popsize", type=click.IntRange(5, 1000), default=24, show_default=True,
              help="Population of the differential evolution.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the search.")
@click.option("--chunk-size", type=click.IntRange(1, 100000), default=64, show_default=True,
              help="Parameter sets per simulator batch (bounds the memory).")
@executor_options(default="serial")
@json_option
@out_options
@click.pass_context
def command(ctx: click.Context, preset: str, overrides: tuple[str, ...], test: tuple[str, ...],
            programs: tuple[str, ...], radius_mm: float, feed_mm_min: float, leg_mm: float,
            corner_feed: float | None, corner_mode: str, objective: str,
            kv_range: tuple[float, float],
            td_range: tuple[float, float], ff_range: tuple[float, float], matched: bool,
            damping_min: float, gm_min_db: float, pm_min_deg: float,
            accel_max_m_s2: float | None, ideal: bool,
            inertia: str, grid_n: int, maxiter: int, popsize: int, seed: int, chunk_size: int,
            backend: str, workers: int | None, scheduler: str | None, as_json: bool,
            out_dir: Any, overwrite: bool) -> None:
    from feeddrive.tune.search import Floors, SearchBounds, TuneSettings, tune
    from metro.executor import make_executor

    check_new_output(out_dir, overwrite)  # fail before the search runs
    machine = load(preset, overrides)
    settings = TuneSettings(
        tests=tuple(_tests(test, radius_mm, feed_mm_min, leg_mm, corner_feed, corner_mode,
                           programs)),
        objective=objective,
        bounds=SearchBounds(kv_per_s=kv_range, td_s=td_range, ff_percent=ff_range,
                            matched=matched),
        floors=Floors(damping_ratio=damping_min, gain_margin_db=gm_min_db,
                      phase_margin_deg=pm_min_deg, accel_max_m_s2=accel_max_m_s2),
        ideal=ideal, inertia=inertia, grid_n=grid_n, maxiter=maxiter, popsize=popsize,
        seed=seed, chunk_size=chunk_size)
    if scheduler:
        backend = "dask"
    with make_executor(backend, max_workers=workers, scheduler=scheduler,
                       describe=describe_chunk) as ex:
        result = tune(machine, settings, executor=ex, progress=progress_wanted(ctx))
    doc = result.to_dict()
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, result, doc))


def _write_report(rep: Any, result: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot.tune import plot_tune_map

    for which in ("kp", "kd_kff"):
        fig, ax = plt.subplots(figsize=(6.5, 5))
        plot_tune_map(result, which=which, ax=ax)
        rep.figure(fig, f"map_{which}.png")
    rep.markdown(["# feeddrive tune", "", "```", *summary_lines(doc), "```", "",
                  "![Kp map](map_kp.png)", "", "![Kd/Kff map](map_kd_kff.png)", ""])
