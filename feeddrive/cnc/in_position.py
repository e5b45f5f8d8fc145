"""In-position checks: how long the CNC waits at the end of a block before the next.

A Fanuc-type CNC ends a rapid (G0) block, and in exact-stop mode (G61, or G09 for one
block) every block, with an *in-position check*: the next block starts only when the
position deviation (following error) of every axis is within the in-position width.
Without it the cut would start while the axes still lag behind the rapid move, and an
exact-stop corner would be turned while the first axis is still arriving.

The wait depends on the servo loop, so it comes from simulation, in two passes
(:func:`plan_with_in_position`):

1. the program is planned with a probe standstill of ``probe_s`` after every checked
   move (:func:`in_position_checks`: a rapid move followed by a feed move, directly or
   after dwells; an exact-stop move followed by another move) and simulated;
2. after each, the wait is the time from the end of its reference until the first CNC
   sample at which both axes are within the band (the next block starts there);
   the program is planned again with those waits (:func:`feeddrive.cnc.plan.plan_program`,
   ``waits_s``).

Every piece of motion before a wait is the same in both passes (the axes start each
rapid at rest), so the second pass reaches the band when the first did. A band the axes
never reach — with Coulomb friction a P position loop stops anywhere inside its dead
band, tens of µm on the thesis machine — is refused (a real CNC would wait forever).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from feeddrive.errors import ComputationError, InputError

__all__ = ["first_in_band", "in_position_checks", "in_position_waits", "plan_with_in_position"]

PROBE_S = 2.0


def in_position_checks(program: Any) -> dict[int, str]:
    """The moves (indices in ``program.moves``) whose end is checked, and why: ``"rapid"``
    (a rapid move whose next move is a feed move) or ``"exact-stop"`` (a feed move in
    G61 or with G09 that another move follows). Rapid moves followed by rapid moves are
    not checked here: their waits change the time, not the cut."""
    moves = program.moves
    out = {}
    for i in range(len(moves) - 1):
        if moves[i].rapid and not moves[i + 1].rapid:
            out[i] = "rapid"
        elif moves[i].exact_stop and not moves[i].rapid:
            out[i] = "exact-stop"
    return out


def first_in_band(following_error_um: Any, band_um: float) -> int | None:
    """Index of the first sample (last axis of ``following_error_um``, (axes, samples)
    µm) at which every axis is within ``band_um``; None when there is none."""
    inside = np.flatnonzero(np.max(np.abs(following_error_um), axis=0) <= band_um)
    return int(inside[0]) if inside.size else None


def _check_band(band_um: float) -> None:
    if not (math.isfinite(band_um) and band_um > 0):
        raise InputError(f"in-position band: expected a number > 0 µm, got {band_um!r}")


def in_position_waits(sim: Any, checks: Any, *, band_um: float,
                      probe_s: float) -> dict[int, float]:
    """The in-position wait after each of the moves ``checks`` [s], from a run probed
    with standstills of ``probe_s`` after them (see the module docstring).

    Raises
    ------
    ComputationError
        An axis does not come within the band during the probe (naming the line and
        where the axes stopped).
    """
    _check_band(band_um)
    t = sim.reference.t_s
    fe = np.abs(sim.following_error_um)            # (2, K)
    waits = {}
    for k in checks:
        pm = sim.plan.moves[k]
        t_end = pm.t_end_s
        window = np.flatnonzero((t >= t_end - 1e-12) & (t <= t_end + probe_s + 1e-12))
        first = first_in_band(fe[:, window], band_um)
        if first is None:
            last = window[-1] if window.size else int(np.searchsorted(t, t_end))
            raise ComputationError(
                f"in-position band {band_um:g} µm not reached within {probe_s:g} s after the "
                f"{'rapid' if pm.move.rapid else 'exact-stop'} move at line {pm.move.line}: "
                f"X stops {fe[0, last]:.1f} µm, Y "
                f"{fe[1, last]:.1f} µm off (the dead band of the P loop with friction); "
                "widen --in-position-um")
        # the next block starts at the sample that found the axes in position
        waits[k] = max(float(t[window[first]] - t_end), 0.0)
    return waits


def plan_with_in_position(program: Any, machine: Any, *, band_um: float,
                          simulate: Any, in_position_s: float = 0.0,
                          probe_s: float = PROBE_S) -> tuple[Any, dict[str, Any]]:
    """Plan ``program`` with the in-position waits for ``band_um`` (two passes).

    ``simulate(plan)`` runs the program simulation of a plan (the caller's settings:
    gains, ideal, split). Returns the plan and a JSON-safe summary: ``band_um``,
    ``probe_s``, ``waits`` (``line``, ``move``, ``after`` = ``"rapid"`` or
    ``"exact-stop"``, ``wait_s`` per checked move) and ``total_wait_s``.
    """
    from feeddrive.cnc.plan import plan_program

    _check_band(band_um)      # before the first pass runs
    checks = in_position_checks(program)
    probe = plan_program(program, machine, in_position_s=in_position_s,
                         waits_s={k: probe_s for k in checks})
    waits = in_position_waits(simulate(probe), checks, band_um=band_um, probe_s=probe_s)
    plan = plan_program(program, machine, in_position_s=in_position_s, waits_s=waits)
    moves = program.moves
    return plan, {"band_um": band_um, "probe_s": probe_s,
                  "waits": [{"line": moves[k].line, "move": k, "after": checks[k],
                             "wait_s": w} for k, w in waits.items()],
                  "total_wait_s": float(sum(waits.values()))}
