"""The planned path sampled at the CNC period: the reference the drives follow.

:func:`sample_plan` samples a :class:`feeddrive.cnc.plan.Plan` at the CNC period ``Ts``
(exact positions of its piecewise-quadratic feed profile) into the reference arrays the
batch simulator takes (:func:`feeddrive.drive.simulate.simulate`): ``x_ref(t)``,
``y_ref(t)``, ``vx_ref``, ``vy_ref`` and the index of the move each sample belongs to.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.plan import Plan, PlannedMove
from feeddrive.errors import InputError

__all__ = ["ReferencePath", "sample_plan"]


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class ReferencePath:
    """The planned path sampled at the CNC period: the simulator's reference.

    Attributes
    ----------
    ts_s : float
        Sampling period [s].
    t_s : (K,) s
        ``k * ts_s``.
    x_mm, y_mm : (K,) mm
        Reference position.
    vx_mm_s, vy_mm_s : (K,) mm/s
        Reference velocity (exact, from the profile; for the feed-forward).
    speed_mm_s : (K,) mm/s
        Path speed.
    segment : (K,) int
        Index of the move (in ``program.moves``) each sample lies on; during a dwell and
        after the end, the last move started (0 before the first).
    beam_on : (K,) bool
        Beam state of that move (or dwell).
    moving : (K,) bool
        False during dwells and the final standstill.
    """

    ts_s: float
    t_s: NDArray[np.float64]
    x_mm: NDArray[np.float64]
    y_mm: NDArray[np.float64]
    vx_mm_s: NDArray[np.float64]
    vy_mm_s: NDArray[np.float64]
    speed_mm_s: NDArray[np.float64]
    segment: NDArray[np.int64]
    beam_on: NDArray[np.bool_]
    moving: NDArray[np.bool_]

    @property
    def n_samples(self) -> int:
        """Number of samples K."""
        return int(self.t_s.size)

    def to_dict(self) -> dict:
        """JSON-safe summary."""
        return {"ts_s": self.ts_s, "n_samples": self.n_samples,
                "duration_s": float(self.t_s[-1]) if self.n_samples else 0.0}


def sample_plan(plan: Plan, *, ts_s: float, settle_s: float = 0.05) -> ReferencePath:
    """Sample a plan at ``ts_s`` (exact positions of the piecewise-quadratic profile).

    Parameters
    ----------
    plan : Plan
    ts_s : float
        CNC period [s] (the preset's ``cnc.ts_s``).
    settle_s : float
        Standstill appended after the last move [s], so that a simulation settles.

    Returns
    -------
    ReferencePath
        ``K = ceil((T + settle_s) / ts_s) + 1`` samples.

    Raises
    ------
    InputError
        Non-positive period or negative settle time.
    """
    ts_s = float(ts_s)
    if not (math.isfinite(ts_s) and ts_s > 0):
        raise InputError(f"ts_s: expected a positive period, got {ts_s!r}")
    if not (math.isfinite(settle_s) and settle_s >= 0):
        raise InputError(f"settle_s: expected a time >= 0, got {settle_s!r}")
    moves = plan.moves
    # pieces: (t0, seg index, s0, v0, a, duration, moving, beam)
    t0s, segs, s0s, v0s, accs, durs, mov, beams = [], [], [], [], [], [], [], []

    def piece(t0, k, s0, v0, a, dur, moving, beam):
        t0s.append(t0), segs.append(k), s0s.append(s0), v0s.append(v0), accs.append(a)
        durs.append(dur), mov.append(moving), beams.append(beam)

    events: list[tuple[float, int, Any]] = [(pm.t_start_s, 1, pm) for pm in moves]
    events += [(t, 0, d) for t, d in plan.dwells]
    events.sort(key=lambda e: (e[0], e[1]))
    last = 0
    last_s = 0.0
    for t, kind, obj in events:
        if kind == 0:
            piece(t, last, last_s, 0.0, 0.0, obj.seconds, False, obj.beam_on)
            continue
        pm: PlannedMove = obj
        a = pm.accel_mm_s2
        L = pm.move.length_mm
        s_acc = pm.v_entry_mm_s * pm.t_accel_s + a * pm.t_accel_s ** 2 / 2
        s_cru = s_acc + pm.v_peak_mm_s * pm.t_cruise_s
        beam = pm.move.beam_on
        piece(t, pm.index, 0.0, pm.v_entry_mm_s, a, pm.t_accel_s, True, beam)
        piece(t + pm.t_accel_s, pm.index, s_acc, pm.v_peak_mm_s, 0.0, pm.t_cruise_s, True, beam)
        piece(t + pm.t_accel_s + pm.t_cruise_s, pm.index, s_cru, pm.v_peak_mm_s, -a,
              pm.t_decel_s, True, beam)
        last, last_s = pm.index, L
    piece(plan.total_time_s, last, last_s, 0.0, 0.0, math.inf, False, False)

    t0a = np.array(t0s)
    from feeddrive.cnc.trajectory import check_sample_count

    n_k = check_sample_count(math.ceil((plan.total_time_s + settle_s) / ts_s - 1e-9) + 1,
                             ts_s=ts_s, what="program")
    t = np.arange(n_k) * ts_s
    idx = np.searchsorted(t0a, t, side="right") - 1
    idx = np.clip(idx, 0, len(t0a) - 1)
    tau = np.minimum(t - t0a[idx], np.array(durs)[idx])
    a_p = np.array(accs)[idx]
    v_p = np.array(v0s)[idx]
    s = np.array(s0s)[idx] + v_p * tau + a_p * tau ** 2 / 2
    speed = np.maximum(v_p + a_p * tau, 0.0)
    seg = np.array(segs, dtype=np.int64)[idx]
    lengths = np.array([pm.move.length_mm for pm in moves])
    s = np.clip(s, 0.0, lengths[seg])
    speed = np.where(np.array(mov)[idx], speed, 0.0)

    # geometry, vectorised over the samples by gathering element parameters
    m = len(moves)
    is_arc = np.zeros(m, dtype=bool)
    p0 = np.zeros((m, 2))
    u = np.zeros((m, 2))
    cen = np.zeros((m, 2))
    rad = np.ones(m)
    a0 = np.zeros(m)
    sgn = np.ones(m)
    for i, pm in enumerate(moves):
        e = pm.move.segment
        if isinstance(e, Arc):
            is_arc[i] = True
            cen[i] = e.centre_mm
            rad[i] = e.radius_mm
            a0[i] = e.start_angle_rad
            sgn[i] = e.sign
        else:
            p0[i] = e.start_mm
            u[i] = e.direction_vector
    arc = is_arc[seg]
    ang = a0[seg] + sgn[seg] * s / rad[seg]
    ca, sa = np.cos(ang), np.sin(ang)
    x = np.where(arc, cen[seg, 0] + rad[seg] * ca, p0[seg, 0] + s * u[seg, 0])
    y = np.where(arc, cen[seg, 1] + rad[seg] * sa, p0[seg, 1] + s * u[seg, 1])
    tx = np.where(arc, -sgn[seg] * sa, u[seg, 0])
    ty = np.where(arc, sgn[seg] * ca, u[seg, 1])
    return ReferencePath(ts_s=ts_s, t_s=t, x_mm=x, y_mm=y, vx_mm_s=speed * tx,
                         vy_mm_s=speed * ty, speed_mm_s=speed, segment=seg,
                         beam_on=np.array(beams, dtype=bool)[idx],
                         moving=np.array(mov, dtype=bool)[idx])
