"""Arcs from a block's words: I/J (G90.1/G91.1), R, full circles and P turns.

RS274/NGC and LinuxCNC rules (LinuxCNC manual, "G2, G3 Arc Move"): the centre is given by
I/J, incremental from the start point (G91.1, the default) or absolute (G90.1, a missing
word meaning the start's coordinate), or by the radius R (R > 0: at most 180 degrees, R < 0:
more); an I/J arc whose end point is its start point is a full circle; ``P`` turns add full
circles. An end point off the circle by more than ``arc_tolerance_mm`` is refused (LinuxCNC:
"Radius to end of arc differs from radius to start"). Within it LinuxCNC (and Fanuc) cut a
spiral about the programmed centre, which ends at the programmed end. Here the arc keeps
the programmed centre and its start radius and ends on the ray from the centre to the
programmed end point, off it by the radius difference (at most the tolerance; CAM output
rounded to 4 decimals puts it at some 0.00001 to 0.0001 mm); the next move starts where the
arc ends, and the programmed position stays exact. Reported as ``arc-radius`` with the
largest difference. (A chord to the programmed end would put two false 90-degree corners
at every such arc, which every corner rule but ``keep`` slows down for.)
"""

from __future__ import annotations

import math

from feeddrive.cnc.limits import MAX_COORDINATE_MM, MM_PER_INCH
from feeddrive.cnc.path import Arc
from feeddrive.cnc.tokens import Block

__all__ = ["arc_from_words"]


def arc_from_words(modal, b: Block, code: str, p0: tuple[float, float],  # noqa: ANN001
                   p1: tuple[float, float], programmed, arcw: dict, turns: int,  # noqa: ANN001
                   tol: float, motion) -> list[Arc]:  # noqa: ANN001
    """The arc elements of one G2/G3 block (``turns - 1`` full circles, then the arc)."""
    direction = "cw" if code == "G2" else "ccw"
    if "K" in arcw:
        arcw.pop("K")
        motion.ignored("K (G17 arc)", b.line)
    if "R" in arcw and ("I" in arcw or "J" in arcw):
        raise modal.err(b, _pos(b, arcw, "R"), "R together with I/J; give one arc form")
    if "R" in arcw:
        full = math.hypot(p1[0] - programmed[0], p1[1] - programmed[1]) <= 1e-9  # as LinuxCNC
        v = arcw["R"][0]
        r = modal.mm(v)
        if full:
            raise modal.err(b, _pos(b, arcw, "R"), "R-form arc with end point = start "
                            "point (a full circle) is undefined; use I/J")
        if r == 0:
            raise modal.err(b, _pos(b, arcw, "R"), "R0 is not a radius")
        half = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) / 2
        if abs(r) < half:
            if half - abs(r) > tol:
                raise modal.err(b, _pos(b, arcw, "R"), f"R{v:g}: |R| = {abs(r):.6g} mm is "
                                f"smaller than half the chord ({half:.6g} mm)")
            motion.warn("arc-radius", f"R is {half - abs(r):.3g} mm short of half the chord: "
                        "taken as a half circle", b.line)
            r = math.copysign(half, r)
        arc = Arc.from_radius(start_mm=p0, end_mm=p1, radius_mm=r, direction=direction,
                              source_line=b.line)
        return _with_turns(arc, turns, b.line)
    if "I" not in arcw and "J" not in arcw:
        raise modal.err(b, None, f"{code} without I/J or R")
    return centre_arc(modal, b, direction, p0, p1, programmed,
                      arcw["I"][0] if "I" in arcw else None,
                      arcw["J"][0] if "J" in arcw else None, turns, tol, motion, arcw)


def centre_arc(modal, b: Block, direction: str, p0: tuple[float, float],  # noqa: ANN001
               p1: tuple[float, float], programmed, i_word: float | None,  # noqa: ANN001
               j_word: float | None, turns: int, tol: float, motion,  # noqa: ANN001
               arcw: dict | None = None) -> list[Arc]:
    """The arc elements of a G2/G3 block in I/J form (at least one of ``i_word``,
    ``j_word`` given, in program units); ``arcw`` holds the words for messages (None:
    found in the block)."""
    unit = MM_PER_INCH if modal.inch else 1.0  # modal.mm, inline: the hot path
    i = None if i_word is None else i_word * unit
    j = None if j_word is None else j_word * unit
    if modal.arc_incremental:
        c = (programmed[0] + (i or 0.0), programmed[1] + (j or 0.0))
    else:  # G90.1: absolute centre in program coordinates
        off = modal.offset()
        c = (programmed[0] if i is None else i + off[0],
             programmed[1] if j is None else j + off[1])
    ij = "I" if i_word is not None else "J"
    if not (-MAX_COORDINATE_MM <= c[0] <= MAX_COORDINATE_MM
            and -MAX_COORDINATE_MM <= c[1] <= MAX_COORDINATE_MM):
        raise modal.err(b, _pos(b, arcw, ij), f"arc centre at X {c[0]:g} Y {c[1]:g} mm: "
                        "beyond 1000 m, not a machine coordinate; check I/J and the units")
    r0 = math.hypot(p0[0] - c[0], p0[1] - c[1])
    # as LinuxCNC: the programmed end is the programmed start (the tool may be off it by an
    # earlier arc's radius difference)
    full = math.hypot(p1[0] - programmed[0], p1[1] - programmed[1]) <= 1e-9
    if r0 <= 1e-9:
        raise modal.err(b, _pos(b, arcw, ij), "arc centre at the start point (radius 0)")
    if full:
        a0 = math.atan2(p0[1] - c[1], p0[0] - c[0])
        circle = Arc(centre_mm=c, radius_mm=r0, start_angle_rad=a0, end_angle_rad=a0,
                     direction=direction, source_line=b.line)
        return [circle] * turns
    r1 = math.hypot(p1[0] - c[0], p1[1] - c[1])
    off = abs(r1 - r0)
    if off > tol:
        raise modal.err(b, _pos(b, arcw, ij), f"arc end point is {r1:.6g} mm from the "
                        f"centre, the start point {r0:.6g} mm (difference {off:.3g} mm > "
                        f"{tol:g} mm); check I/J and G90.1/G91.1")
    arc = Arc.trusted_from_centre(p0, p1, c, r0, direction, b.line)
    if off > 1e-9:
        motion.arc_off_circle(off, b.line)
    return [arc] if turns == 1 else _with_turns(arc, turns, b.line)


def _pos(b: Block, arcw: dict | None, letter: str) -> int:
    """Index of the word ``letter`` in the block's code, for messages (the fast path of
    :mod:`feeddrive.cnc.plain` passes no words)."""
    w = arcw[letter][1] if arcw is not None else None
    return w.pos if w is not None else next(x.pos for x in b.words if x.letter == letter)


def _with_turns(arc: Arc, turns: int, line: int) -> list[Arc]:
    if turns == 1:
        return [arc]
    a0 = arc.start_angle_rad
    circle = Arc(centre_mm=arc.centre_mm, radius_mm=arc.radius_mm, start_angle_rad=a0,
                 end_angle_rad=a0, direction=arc.direction, source_line=line)
    return [circle] * (turns - 1) + [arc]
