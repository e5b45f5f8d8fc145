"""Feed planning of a part program: speed limits, corners, trapezoidal profile.

:func:`plan_program` turns a :class:`feeddrive.cnc.gcode.Program` into a :class:`Plan`: for each
move the entry, peak and exit path speeds of a trapezoidal (constant-acceleration) feed
profile and its timing, and the program time. :func:`feeddrive.cnc.reference.sample_plan`
samples the plan at the CNC period ``Ts`` into the simulator's reference.

The rules (this project's reading of a Fanuc-type laser CNC; thesis 4.3-4.6)
----------------------------------------------------------------------------
Speed limit of a move, ``v_max`` [mm/s]:

* rapid (G0): each axis at most its rapid feed (``load.rapid_feed_mm_min``); a diagonal
  line may so exceed the axis value by up to sqrt(2) (linear-interpolation rapid);
* feed move: the programmed F, and no axis above its maximum cutting feed
  (``load.cutting_feed_mm_min``); for an arc the smallest axis maximum;
* arc: additionally ``v^2 / R <= a_n`` with ``a_n`` the smaller axis cutting acceleration,
  so that the centripetal acceleration stays within what each axis can give.

Path acceleration ``a`` [mm/s^2]: a line ``min_axis(a_axis / |u_axis|)`` (u: direction),
an arc the smaller axis value; cutting accelerations (``load.cutting_accel_m_s2``) for feed
moves, rapid ones (``load.rapid_accel_m_s2``) for G0.

Junction speed between two moves (their end and start speeds are equal):

* 0 after a move with exact stop (G61 or G9), before and after a rapid move, where the
  beam switches, around a dwell, at the start and the end of the program;
* otherwise the corner model of the machine (``Limits.corners``,
  :mod:`feeddrive.cnc.corners`): by default (``keep``) ``min(v_max)`` of the two moves
  under G64 without P - the feed is kept through the corner, the servo lag rounds it (the
  thesis's continuous mode, figs. 4.35-4.39) - and under G64 P tol the speed of a circle
  of radius ``r`` blending the corner at distance ``tol`` from its vertex, ``v^2 = a r``,
  ``r = tol sin(phi/2) / (1 - sin(phi/2))`` (phi: the inner angle, pi - turning angle;
  ``a``: the smaller acceleration of the two moves); or LinuxCNC's blends, grbl's
  junction deviation, a Fanuc-type speed-step rule, with a look-ahead window. The
  reference path itself keeps the sharp corner. Tangent junctions (turn under 1e-6 rad)
  are never slowed.

The profile: backward and forward passes make every move's exit speed reachable from
its entry speed with its acceleration over its length; each move is then a trapezoid
(accelerate, cruise, decelerate) or a triangle. Closed forms: a move of length ``L`` from
rest to rest with ``L >= v^2/a`` takes ``L/v + v/a``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.corners import junction_speed
from feeddrive.cnc.gcode import Dwell, Move, Program
from feeddrive.cnc.path import Line
from feeddrive.errors import InputError
from feeddrive.machine.program_setup import CornerModel

__all__ = ["Limits", "Plan", "PlannedMove", "plan_program"]

_TANGENT_RAD = 1e-6


@dataclasses.dataclass(frozen=True, kw_only=True)
class Limits:
    """Feed and acceleration limits per axis (X, Y), at the interface units.

    Attributes
    ----------
    rapid_mm_min, cutting_mm_min : (x, y) mm/min
        Rapid traverse and maximum cutting feed of each axis.
    rapid_accel_mm_s2, cutting_accel_mm_s2 : (x, y) mm/s^2
        Acceleration in rapid and in cutting moves.
    corners : CornerModel
        The controller's corner rule and look-ahead window (:mod:`feeddrive.cnc.corners`).
    source : str
        Where they came from (preset name).
    """

    rapid_mm_min: tuple[float, float]
    cutting_mm_min: tuple[float, float]
    rapid_accel_mm_s2: tuple[float, float]
    cutting_accel_mm_s2: tuple[float, float]
    corners: CornerModel = CornerModel()
    source: str = ""

    def __post_init__(self) -> None:
        for f in ("rapid_mm_min", "cutting_mm_min", "rapid_accel_mm_s2", "cutting_accel_mm_s2"):
            v = tuple(float(x) for x in getattr(self, f))
            if len(v) != 2 or not all(math.isfinite(x) and x > 0 for x in v):
                raise InputError(f"Limits.{f}: expected 2 positive numbers (x, y), got "
                                 f"{getattr(self, f)!r}")
            object.__setattr__(self, f, v)

    @classmethod
    def from_machine(cls, machine: Any) -> Limits:
        """Limits from a :class:`feeddrive.machine.params.Machine` (axes ``x`` and ``y``).

        The preset's accelerations are in m/s^2 and become mm/s^2 here.
        """
        loads = [machine.axis(a).load for a in ("x", "y")]
        return cls(
            rapid_mm_min=tuple(ld.rapid_feed_mm_min for ld in loads),
            cutting_mm_min=tuple(ld.cutting_feed_mm_min for ld in loads),
            rapid_accel_mm_s2=tuple(ld.rapid_accel_m_s2 * 1000.0 for ld in loads),
            cutting_accel_mm_s2=tuple(ld.cutting_accel_m_s2 * 1000.0 for ld in loads),
            corners=getattr(machine, "lookahead", None) or CornerModel(),
            source=getattr(machine, "name", ""),
        )

    def to_dict(self) -> dict:
        """JSON-safe form."""
        out = {f.name: list(getattr(self, f.name)) for f in dataclasses.fields(self)
               if f.name not in ("source", "corners")}
        return {**out, "corners": self.corners.to_dict(), "source": self.source}


@dataclasses.dataclass(frozen=True, kw_only=True)
class PlannedMove:
    """One move with its feed profile.

    Attributes
    ----------
    index : int
        Index in ``program.moves``.
    move : Move
        The move as read.
    v_max_mm_s : float
        Speed limit of the move (programmed feed, axis limits, arc limit) [mm/s].
    limited_by : str
        What set ``v_max_mm_s``: ``"feed"``, ``"rapid"``, ``"axis"`` or ``"arc"``.
    accel_mm_s2 : float
        Path acceleration and deceleration [mm/s^2].
    v_entry_mm_s, v_peak_mm_s, v_exit_mm_s : float
        Profile speeds [mm/s].
    t_start_s : float
        Start time [s].
    t_accel_s, t_cruise_s, t_decel_s : float
        Durations of the three phases [s].
    """

    index: int
    move: Move
    v_max_mm_s: float
    limited_by: str
    accel_mm_s2: float
    v_entry_mm_s: float
    v_peak_mm_s: float
    v_exit_mm_s: float
    t_start_s: float
    t_accel_s: float
    t_cruise_s: float
    t_decel_s: float

    @property
    def duration_s(self) -> float:
        """Time of the move [s]."""
        return self.t_accel_s + self.t_cruise_s + self.t_decel_s

    @property
    def t_end_s(self) -> float:
        """End time [s]."""
        return self.t_start_s + self.duration_s

    def to_dict(self) -> dict:
        """JSON-safe form (speeds in mm/min)."""
        m = self.move
        return {"index": self.index, "line": m.line, "kind": "rapid" if m.rapid else
                m.segment.kind, "length_mm": m.length_mm, "feed_mm_min": m.feed_mm_min,
                "v_max_mm_min": self.v_max_mm_s * 60, "limited_by": self.limited_by,
                "v_entry_mm_min": self.v_entry_mm_s * 60,
                "v_peak_mm_min": self.v_peak_mm_s * 60, "v_exit_mm_min": self.v_exit_mm_s * 60,
                "t_start_s": self.t_start_s, "duration_s": self.duration_s}


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class Plan:
    """A planned program: moves with profiles, dwells with start times, the time.

    Attributes
    ----------
    program : Program
    limits : Limits
    moves : tuple of PlannedMove
        In program order.
    dwells : tuple of (t_start_s, Dwell)
        Dwells with their start times.
    total_time_s : float
        Program time estimate [s] (moves, dwells and in-position waits; M0/M1 waits and
        Z-only moves not counted).
    settle_s : float
        Time of the inserted in-position waits [s] (part of ``dwells``).
    """

    program: Program
    limits: Limits
    moves: tuple[PlannedMove, ...]
    dwells: tuple[tuple[float, Dwell], ...]
    total_time_s: float
    settle_s: float = 0.0

    def time_breakdown(self) -> dict[str, float]:
        """Time in rapid moves, feed moves with the beam on, other feed moves, programmed
        dwells and inserted in-position waits (``settle_s``) [s]."""
        out = {"rapid_s": 0.0, "cutting_s": 0.0, "feed_beam_off_s": 0.0,
               "dwell_s": sum(d.seconds for d in self.program.dwells),
               "settle_s": self.settle_s}
        for pm in self.moves:
            key = "rapid_s" if pm.move.rapid else ("cutting_s" if pm.move.beam_on
                                                   else "feed_beam_off_s")
            out[key] += pm.duration_s
        return out

    def to_dict(self) -> dict:
        """JSON-safe summary (not every move)."""
        return {"total_time_s": self.total_time_s, **self.time_breakdown(),
                "n_moves": len(self.moves), "n_dwells": len(self.dwells),
                "limits": self.limits.to_dict()}


# ----------------------------------------------------------------------------- planning

def _axis_limit(u: tuple[float, float], per_axis: tuple[float, float]) -> float:
    return min(lim / abs(c) if abs(c) > 1e-12 else math.inf
               for c, lim in zip(u, per_axis, strict=True))


def _tangents(seg: Line | Arc) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    if isinstance(seg, Line):
        d = seg.direction_vector
        return d, d
    return seg.tangent_at(0.0), seg.tangent_at(seg.length_mm)


def _limits_of(move: Move, lim: Limits) -> tuple[float, str, float]:
    seg = move.segment
    if move.rapid:
        u = tuple(seg.direction_vector)
        v = _axis_limit(u, tuple(r / 60 for r in lim.rapid_mm_min))
        return v, "rapid", _axis_limit(u, lim.rapid_accel_mm_s2)
    feed = move.feed_mm_min / 60.0
    if isinstance(seg, Line):
        u = tuple(seg.direction_vector)
        v_axis = _axis_limit(u, tuple(c / 60 for c in lim.cutting_mm_min))
        a = _axis_limit(u, lim.cutting_accel_mm_s2)
        v_arc = math.inf
    else:
        v_axis = min(lim.cutting_mm_min) / 60
        a = min(lim.cutting_accel_mm_s2)
        v_arc = math.sqrt(a * seg.radius_mm)
    v = min(feed, v_axis, v_arc)
    by = "feed" if v == feed else ("axis" if v == v_axis else "arc")
    return v, by, a


def plan_program(program: Program, limits: Limits | Any, *,
                 in_position_s: float = 0.0,
                 waits_s: dict[int, float] | None = None) -> Plan:
    """Plan the feed profile of a program.

    Parameters
    ----------
    program : Program
        From :func:`feeddrive.cnc.gcode.read_gcode`.
    limits : Limits or Machine
        Axis limits, or a :class:`feeddrive.machine.params.Machine` to take them from.
    in_position_s : float
        Standstill inserted after every rapid move that is followed directly by a feed
        move [s] (a Fanuc-type in-position wait, so that the axes have settled before the
        cut starts); 0: none (the program as written). The inserted waits appear in
        ``Plan.dwells`` with ``line`` of the rapid move and count as ``settle_s``.
    waits_s : dict, optional
        Standstills inserted right after the moves of these indices (in
        ``program.moves``) [s], before any dwell that follows: the in-position waits
        found by :func:`feeddrive.studies.program.in_position_waits` for an in-position band.
        Also in ``Plan.dwells`` (``line`` of the move) and ``settle_s``.

    Returns
    -------
    Plan

    Raises
    ------
    InputError
        A program without moves, or limits of the wrong type.

    Examples
    --------
    >>> from feeddrive.cnc.gcode import parse_gcode
    >>> lim = Limits(rapid_mm_min=(24000, 24000), cutting_mm_min=(15000, 15000),
    ...              rapid_accel_mm_s2=(1500, 1500), cutting_accel_mm_s2=(250, 250))
    >>> p = plan_program(parse_gcode("G21 G1 X100 F6000"), lim)
    >>> round(p.total_time_s, 6)    # L/v + v/a = 100/100 + 100/250
    1.4
    """
    if not (math.isfinite(in_position_s) and in_position_s >= 0):
        raise InputError(f"in_position_s: expected a time >= 0, got {in_position_s!r}")
    waits_s = dict(waits_s or {})
    for key, w in waits_s.items():
        if not (math.isfinite(w) and w >= 0):
            raise InputError(f"waits_s: expected times >= 0, got {w!r} after move {key}")
    if not isinstance(limits, Limits):
        if hasattr(limits, "axis"):
            limits = Limits.from_machine(limits)
        else:
            raise InputError(f"limits: expected Limits or a Machine, got "
                             f"{type(limits).__name__}")
    moves = program.moves
    if not moves:
        raise InputError(f"{program.source}: the program has no XY moves to plan")
    corners = limits.corners
    n = len(moves)
    vmax = np.empty(n)
    acc = np.empty(n)
    length = np.array([m.length_mm for m in moves])
    by: list[str] = []
    for i, m in enumerate(moves):
        v, b, a = _limits_of(m, limits)
        vmax[i], acc[i] = v, a
        by.append(b)

    # stops forced by dwells: a dwell after move i stops the junction i -> i+1
    stop_after = np.zeros(n, dtype=bool)
    k = -1
    for item in program.items:
        if isinstance(item, Move):
            k += 1
        elif k >= 0:
            stop_after[k] = True

    # junction limits: junction[i] is the speed between move i-1 and move i; 0 at both ends
    junction = np.zeros(n + 1)
    for i in range(1, n):
        a_m, b_m = moves[i - 1], moves[i]
        if (stop_after[i - 1] or a_m.exact_stop or a_m.rapid or b_m.rapid
                or a_m.beam_on != b_m.beam_on):
            continue
        _, t_out = _tangents(a_m.segment)
        t_in, _ = _tangents(b_m.segment)
        junction[i] = junction_speed(corners, (float(t_out[0]), float(t_out[1])),
                                    (float(t_in[0]), float(t_in[1])),
                                    v_limit=min(vmax[i - 1], vmax[i]),
                                    accel_mm_s2=min(acc[i - 1], acc[i]),
                                    tolerance_mm=a_m.tolerance_mm,
                                    lengths_mm=(length[i - 1], length[i]))
    if corners.window_blocks:  # a move's entry must stop the axes within the window
        ahead = np.concatenate([[0.0], np.cumsum(length)])
        w = corners.window_blocks
        for i in range(n):
            dist = ahead[min(i + w, n)] - ahead[i]
            junction[i] = min(junction[i], math.sqrt(2 * acc[i] * dist))

    # backward pass: entry of each move reachable down to its exit
    for i in range(n - 1, -1, -1):
        junction[i] = min(junction[i], math.sqrt(junction[i + 1] ** 2 + 2 * acc[i] * length[i]))
    # forward pass: exit reachable up from the entry
    for i in range(n):
        junction[i + 1] = min(junction[i + 1], math.sqrt(junction[i] ** 2
                                                         + 2 * acc[i] * length[i]))

    planned: list[PlannedMove] = []
    dwell_at: list[tuple[float, Dwell]] = []
    t = 0.0
    k = 0
    settle = 0.0
    prev: Move | Dwell | None = None
    for item in program.items:
        if isinstance(item, Dwell):
            dwell_at.append((t, item))
            t += item.seconds
            prev = item
            continue
        if in_position_s > 0 and isinstance(prev, Move) and prev.rapid and not item.rapid:
            wait = Dwell(seconds=in_position_s, position_mm=prev.segment.end_mm,
                         beam_on=False, line=prev.line)
            dwell_at.append((t, wait))
            t += in_position_s
            settle += in_position_s
        prev = item
        v0, v1, a, L, vm = (float(v) for v in (junction[k], junction[k + 1], acc[k],
                                                length[k], vmax[k]))
        vp = min(vm, math.sqrt(max((2 * a * L + v0 * v0 + v1 * v1) / 2, 0.0)))
        vp = max(vp, v0, v1)
        ta = (vp - v0) / a
        td = (vp - v1) / a
        d_ramp = (vp * vp - v0 * v0) / (2 * a) + (vp * vp - v1 * v1) / (2 * a)
        tc = max(L - d_ramp, 0.0) / vp if vp > 0 else 0.0
        planned.append(PlannedMove(index=k, move=item, v_max_mm_s=float(vm),
                                   limited_by=by[k], accel_mm_s2=float(a),
                                   v_entry_mm_s=float(v0), v_peak_mm_s=float(vp),
                                   v_exit_mm_s=float(v1), t_start_s=t, t_accel_s=ta,
                                   t_cruise_s=tc, t_decel_s=td))
        t += ta + tc + td
        if waits_s.get(k, 0.0) > 0:
            w = waits_s[k]
            dwell_at.append((t, Dwell(seconds=w, position_mm=item.segment.end_mm,
                                      beam_on=False, line=item.line)))
            t += w
            settle += w
        k += 1
    return Plan(program=program, limits=limits, moves=tuple(planned), dwells=tuple(dwell_at),
                total_time_s=t, settle_s=settle)
