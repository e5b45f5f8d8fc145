"""The fast path of the modal machine: plain motion blocks straight to moves.

Most blocks of CAM output are plain motion blocks (all but a few in a CamBam program, seven
in ten in an Inkscape gcodetools one; :attr:`~feeddrive.cnc.tokens.Block.plain`: constant N,
G0-G3, X, Y, Z, I, J, R and F words, each at most once), such as
``G1 X40.538 Y97.8251`` or ``G3 X38.6741 Y100.845 I-0.4953 J0.0682``. :func:`run_plain` runs
such a block as :meth:`Modal.block <feeddrive.cnc.modal.Modal.block>` would (the program
driver, :mod:`feeddrive.cnc.interpreter`, tries it first), without its general dispatch
over every modal group, and builds the same records through the same
:class:`~feeddrive.cnc.motion.Motion` (beam rule, travel check, arcs of
:mod:`feeddrive.cnc.arc_words`).

It runs a block only in the common state (units known, G94 feed, no cutter compensation,
G17), and only when the block is valid and moves or sets the feed plainly; everything else,
the general path's errors and warnings included, is left to the general path by returning
False before any state has changed (the arcs' own checks and warnings are the shared ones
of :mod:`feeddrive.cnc.arc_words`). ``tests/feeddrive/cnc/test_plain.py`` checks that both
paths give equal records, warnings and errors on random programs and the corpus.
"""

from __future__ import annotations

import math

from feeddrive.cnc.arc_words import arc_from_words, centre_arc
from feeddrive.cnc.limits import MAX_COORDINATE_MM, MIN_FEED, MM_PER_INCH
from feeddrive.cnc.path import Line

__all__ = ["run_plain"]

_G = {0.0: "G0", 1.0: "G1", 2.0: "G2", 3.0: "G3"}
_G_CODES = frozenset(_G.values())


def run_plain(modal, b) -> bool:  # noqa: ANN001 - a Modal, a Block
    """Run the plain motion block ``b`` on ``modal``; False (nothing changed) when the
    general path must run it."""
    mo = modal.mo
    inch = modal.inch
    if inch is None or modal.inverse_time or mo.comp_side is not None:
        return False
    n, g, x, y, z, i, j, r, f = b.plain
    code = _G[g] if g is not None else modal.motion_code
    if f is not None:
        if f < 0 or 0 < f < MIN_FEED:
            return False
        feed = f * MM_PER_INCH if inch else f
    else:
        feed = modal.feed
    arc_words = i is not None or j is not None or r is not None
    if x is None and y is None and z is None:
        if arc_words:
            return False
        modal.feed = feed
        if g is not None:
            modal.motion_code = code
        return True
    if code not in _G_CODES:  # None, or a motion mode of the general path (G5, G5.1)
        return False
    arc = code == "G2" or code == "G3"
    if arc:
        if modal.plane != "G17":
            return False
    elif arc_words:
        return False
    rapid = code == "G0"
    if not rapid and not feed:
        return False
    unit = MM_PER_INCH if inch else 1.0
    pos = mo.position
    if modal.incremental:
        tx = pos[0] if x is None else pos[0] + x * unit
        ty = pos[1] if y is None else pos[1] + y * unit
        tz = pos[2] if z is None else pos[2] + z * unit
    else:
        off = modal.offset()
        tx = pos[0] if x is None else x * unit + off[0]
        ty = pos[1] if y is None else y * unit + off[1]
        tz = pos[2] if z is None else z * unit + off[2]
    if not (-MAX_COORDINATE_MM <= tx <= MAX_COORDINATE_MM and -MAX_COORDINATE_MM <= ty
            <= MAX_COORDINATE_MM and -MAX_COORDINATE_MM <= tz <= MAX_COORDINATE_MM):
        return False
    # the block runs here: from now on as the general path does
    modal.feed = feed
    modal.motion_code = code
    if z is not None:
        mo.z_given = True
    start = mo.tool
    end = (tx, ty)
    if arc and r is None and (i is not None or j is not None):  # the I/J form
        segs = centre_arc(modal, b, "cw" if code == "G2" else "ccw", start, end, pos, i, j, 1,
                          mo.arc_tol, mo)
    elif arc:
        arcw = {}
        if i is not None:
            arcw["I"] = (i, None)
        if j is not None:
            arcw["J"] = (j, None)
        if r is not None:
            arcw["R"] = (r, None)
        segs = arc_from_words(modal, b, code, start, end, pos, arcw, 1, mo.arc_tol, mo)
    else:
        if math.hypot(tx - pos[0], ty - pos[1]) <= 1e-9:  # zero length, as programmed
            mo.position = [tx, ty, tz]
            if x is not None or y is not None:
                mo.warn("zero-length", "zero-length XY moves dropped", b.line)
            return True
        segs = (Line.trusted(start, end, b.line),)
    mo.position = [tx, ty, tz]
    n_number = None if n is None else int(n)
    line = b.line
    feed = feed or 0.0
    for seg in segs:
        mo._emit(modal, seg, rapid, line, n_number, feed, False)
    return True
