"""Corner models of the feed planner: how fast a controller family takes a junction.

A part program's feed profile depends on what the CNC's look-ahead does at each junction
of two moves. :class:`feeddrive.machine.program_setup.CornerModel` holds one of these models
(chosen in the preset, ``[cnc.lookahead] model = ...``, or with ``--lookahead``), and
:func:`junction_speed` gives the junction speed [mm/s] from the two tangents (unit vectors)
at the junction:

``keep`` (the default, the thesis's continuous mode)
    the feed is kept through the corner and the servo lag rounds it; only ``G64 P tol``
    slows it, to the speed of a blend circle within ``tol`` of the vertex (below);
``linuxcnc``
    LinuxCNC's trajectory planner blends the corner with a circular arc tangent to both
    moves, no farther than ``G64 P`` from the vertex (any distance without P) and ending no
    farther along each move than half its length; the speed is that of the arc at the
    allowed normal acceleration, ``v = sqrt(a r)`` (LinuxCNC manual, "Trajectory control",
    "G64 P- Q-" and the circular blends of tp.c);
``junction-deviation`` (grbl)
    ``v^2 = a delta sin(phi/2) / (1 - sin(phi/2))`` with ``phi`` the inner angle of the
    corner and ``delta`` the junction deviation (grbl 1.1 ``$11``, default 0.010 mm;
    planner.c, "junction deviation");
``angle`` (Fanuc-type)
    the speed at which no axis changes its speed by more than the allowed step ``dv``:
    ``v = dv / max_axis |u_in - u_out|`` (Fanuc's "corner deceleration by speed
    difference", parameter 1783 "allowable speed difference for the speed difference
    corner deceleration function").

The blend circle of radius ``r`` tangent to both moves lies ``r (1/sin(phi/2) - 1)`` from the
vertex and touches each move ``r / tan(phi/2)`` from it; so a tolerance ``tol`` allows
``r = tol sin(phi/2) / (1 - sin(phi/2))`` and a move of length ``L`` allows
``r = (L/2) tan(phi/2)``. ``window_blocks`` (> 0) limits the look-ahead: a move's entry
speed is then at most what stops the axes within that many blocks.
"""

from __future__ import annotations

import math

from feeddrive.machine.program_setup import CornerModel

__all__ = ["blend_radius_mm", "corner_speed_mm_s", "junction_speed"]

_TANGENT_RAD = 1e-6


def blend_radius_mm(turn_rad: float, *, tolerance_mm: float = math.inf,
                    lengths_mm: tuple[float, float] = (math.inf, math.inf)) -> float:
    """Radius of the largest circle blending a corner within a tolerance and the move lengths.

    Examples
    --------
    >>> round(blend_radius_mm(math.pi / 2, tolerance_mm=0.01), 6)   # 0.01 / (sqrt(2) - 1)
    0.024142
    >>> round(blend_radius_mm(math.pi / 2, lengths_mm=(2.0, 3.0)), 6)  # half the shorter
    1.0
    """
    s = math.cos(turn_rad / 2.0)  # sin(phi/2), phi the inner angle
    if s >= 1.0:
        return math.inf
    if s <= 0.0:
        return 0.0
    r_tol = tolerance_mm * s / (1.0 - s) if math.isfinite(tolerance_mm) else math.inf
    tan_half = s / math.sin(turn_rad / 2.0)  # tan(phi/2)
    r_len = min(lengths_mm) / 2.0 * tan_half
    return min(r_tol, r_len)


def corner_speed_mm_s(turn_rad: float, *, tolerance_mm: float, accel_mm_s2: float) -> float:
    """Largest speed through a corner that a blend within ``tolerance_mm`` allows [mm/s].

    ``sqrt(a r)`` with ``r = tol sin(phi/2) / (1 - sin(phi/2))``, ``phi = pi - turn``.

    Examples
    --------
    >>> round(corner_speed_mm_s(math.pi / 2, tolerance_mm=0.01, accel_mm_s2=250.0), 4)
    2.4567
    """
    return math.sqrt(accel_mm_s2 * blend_radius_mm(turn_rad, tolerance_mm=tolerance_mm))


def junction_speed(model: CornerModel, t_out: tuple[float, float], t_in: tuple[float, float], *,
          v_limit: float, accel_mm_s2: float, tolerance_mm: float | None,
          lengths_mm: tuple[float, float]) -> float:
    """Junction speed [mm/s] under ``model`` from the tangents before and after the junction.

    ``v_limit``: the smaller speed limit of the two moves; ``tolerance_mm``: the G64 P
    tolerance in effect (None: none given); ``lengths_mm``: the two moves' lengths.
    """
    dot = max(-1.0, min(1.0, t_out[0] * t_in[0] + t_out[1] * t_in[1]))
    turn = math.acos(dot)
    if turn <= _TANGENT_RAD:
        return v_limit
    m = model.model
    if m == "keep":
        if tolerance_mm is None:
            return v_limit
        return min(v_limit, corner_speed_mm_s(turn, tolerance_mm=tolerance_mm,
                                              accel_mm_s2=accel_mm_s2))
    if m == "linuxcnc":
        r = blend_radius_mm(turn, tolerance_mm=math.inf if tolerance_mm is None
                            else tolerance_mm, lengths_mm=lengths_mm)
        return min(v_limit, math.sqrt(accel_mm_s2 * r))
    if m == "junction-deviation":
        return min(v_limit, corner_speed_mm_s(turn, tolerance_mm=model.junction_deviation_mm,
                                              accel_mm_s2=accel_mm_s2))
    step = max(abs(t_in[0] - t_out[0]), abs(t_in[1] - t_out[1]))
    return min(v_limit, model.max_speed_step_mm_min / 60.0 / step)
