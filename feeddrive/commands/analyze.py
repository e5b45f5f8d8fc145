"""``feeddrive analyze``: linear analysis of one axis's position loop (python-control)."""

from __future__ import annotations

import math
from typing import Any

import click

from feeddrive.commands._machine_options import (
    axis_option,
    controller_options,
    inertia_option,
    load,
    panel_settings,
    preset_options,
    reading_options,
)
from metro.clikit import json_option, out_options
from metro.output import emit

SCHEMA = "feeddrive.analyze/1"
UNITS = {"damping_ratio": "1", "loop_damping_ratio": "1", "gain_margin": "1",
         "poles": "rad/s [re, im]", "poles_z": "1 [re, im]", "kp": "bit/mm",
         "kd": "Kd*Kc V per (1 mm / 10 ms)",
         "kff": "bit/V"}


def _num(v: float, fmt: str = ".4g") -> str:
    return "inf" if math.isinf(v) else ("-" if math.isnan(v) else format(v, fmt))


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """Plain-text summary of an analysis document."""
    a = doc["analysis"]
    m = a["model"]
    poles = ", ".join(f"{re:.4g}{im:+.4g}j" for re, im in a["poles"])
    return [
        f"{doc['machine']} axis {m['axis']}: Kp = {doc['panel']['kp']:g} bit/mm, "
        f"Kd = {doc['panel']['kd']:g}, Kff = {doc['panel']['kff']:g}",
        f"  Kv = {m['kv_per_s']:.4g} 1/s, K1 = {m['k1_rad_per_v_s']:.5g} rad/(V s), "
        f"tau = {m['tau_s'] * 1e3:.4f} ms ({m['inertia']} inertia), "
        f"delay = {m['delay_s'] * 1e3:g} ms",
        f"  closed-loop poles [rad/s]: {poles}",
        f"  stable: {'yes' if a['stable'] else 'NO'}"
        + ("" if "sampled_loop" not in doc else
           f" (sampled-data loop at Ts = {doc['sampled_loop']['ts_s'] * 1e3:g} ms, as "
           f"simulated: {'yes' if doc['sampled_loop']['stable'] else 'NO'})"),
        f"  damping ratio (dominant pole): {_num(a['damping_ratio'], '.4f')}, "
        f"of the loop (1+Kv Td)/(2 sqrt(Kv tau)): {_num(a['loop_damping_ratio'], '.4f')}",
        f"  natural frequency: {_num(a['natural_frequency_rad_s'])} rad/s",
        f"  gain margin: {_num(a['gain_margin_db'])} dB at "
        f"{_num(a['phase_crossover_rad_s'])} rad/s",
        f"  phase margin: {_num(a['phase_margin_deg'])} deg at "
        f"{_num(a['gain_crossover_rad_s'])} rad/s",
        f"  bandwidth (-3 dB): {_num(a['bandwidth_rad_s'])} rad/s "
        f"({_num(a['bandwidth_hz'])} Hz)",
        f"  step: overshoot {_num(a['overshoot_percent'], '.2f')} %, rise "
        f"{_num(a['rise_time_s'] * 1e3)} ms, settling (2 %) {_num(a['settling_time_s'] * 1e3)}"
        " ms",
        f"  loop: {a['loop']}",
    ] + _approximation_lines(a.get("continuous_approximation"))


def _approximation_lines(c: dict[str, Any] | None) -> list[str]:
    if not c:
        return []
    return [f"  continuous approximation (no sampling): phase margin "
            f"{_num(c['phase_margin_deg'])} deg, gain margin {_num(c['gain_margin_db'])} dB, "
            f"overshoot {_num(c['overshoot_percent'], '.2f')} %, damping "
            f"{_num(c['damping_ratio'], '.4f')}"]


@click.command(name="analyze", help=(
    "Linear analysis of an axis's position loop: speed loop K1/(1+tau s) (3.16), "
    "transmission Kg/s, P+D controller and feed-forward (3.23), optional CNC delay Ts "
    "(Pade). Prints closed-loop poles, damping, gain and phase margins, bandwidth and step "
    "figures; --out writes report.md, report.json, bode.png and step.png."))
@preset_options
@axis_option
@controller_options
@reading_options
@click.option("--continuous", is_flag=True, default=False,
              help="Analyse the continuous approximation instead of the sampled loop the "
                   "simulator runs (the CNC law every Ts behind a zero-order hold).")
@click.option("--delay/--no-delay", default=False, show_default=True,
              help="Continuous approximation only: add a pure delay of one CNC period Ts "
                   "(Pade approximation).")
@click.option("--pade-order", type=click.IntRange(1, 10), default=3, show_default=True,
              help="Order of the Pade approximation of the delay.")
@inertia_option()
@json_option
@out_options
def command(preset: str, overrides: tuple[str, ...], axis: str, kp: float | None,
            kd: float | None, kff: float | None, kv_per_s: float | None, td_s: float | None,
            ff_percent: float | None, kd_reading: str, kff_reading: str, continuous: bool,
            delay: bool, pade_order: int, inertia: str, as_json: bool, out_dir: Any,
            overwrite: bool) -> None:
    from feeddrive.drive import model
    from feeddrive.machine import derived, units

    machine = load(preset, overrides)
    ctl = panel_settings(machine, axis, kp=kp, kd=kd, kff=kff, kv_per_s=kv_per_s, td_s=td_s,
                         ff_percent=ff_percent, kd_reading=kd_reading,
                         kff_reading=kff_reading)
    drive = model.drive_model(machine, axis, delay=delay, pade_order=pade_order,
                              inertia=inertia, sampled=not continuous, **ctl)
    result = model.analyze(drive)
    panel = units.gains_to_panel(drive.gains, kc_v_per_bit=derived.kc_v_per_bit(machine.dac),
                                 umax_v=machine.dac.umax_v,
                                 fmax_mm_min=machine.cnc.fmax_mm_min)
    doc = {"machine": machine.name, "source": machine.source, "axis": drive.axis,
           "panel": panel.to_dict(), "analysis": result.to_dict()}
    doc["readings"] = {"kd": kd_reading, "kff": kff_reading}  # of --kd / --kff
    doc["sampled_loop"] = {"ts_s": machine.cnc.ts_s,
                           "stable": _sampled_stable(machine, axis, ctl, inertia)}
    emit(doc, schema=SCHEMA, units=UNITS, as_json=as_json, summary_lines=summary_lines,
         out_dir=out_dir, overwrite=overwrite, write=lambda rep: _write_report(rep, result, doc))
    if not (result.stable and doc["sampled_loop"]["stable"]):
        click.get_current_context().exit(4)  # an unstable loop (exit codes: README)


def _sampled_stable(machine: Any, axis: str, ctl: dict[str, Any], inertia: str) -> bool:
    """Is the digital loop stable as the simulator runs it (step probe, linear loop)?

    The continuous model without ``--delay`` is stable at any Kp; the sampled loop is not
    (P only at Ts = 1 ms, tau = 3 ms: Kv < 2117 1/s).
    """
    from feeddrive.drive.stability import check_loop_stable
    from feeddrive.errors import ComputationError

    try:
        check_loop_stable(machine, axes=(axis,), kp=ctl["kp"], kd=ctl["kd"], kff=ctl["kff"],
                          inertia=inertia)
    except ComputationError:
        return False
    return True


def _write_report(rep: Any, result: Any, doc: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from feeddrive.plot.model import plot_bode, plot_step

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    plot_bode(result, ax=axes)
    rep.figure(fig, "bode.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    plot_step(result, ax=ax)
    rep.figure(fig, "step.png")
    rep.markdown(["# Position-loop analysis", "", "```", *summary_lines(doc), "```", "",
                  "![Bode plot](bode.png)", "", "![Step response](step.png)", ""])
