"""The G-code reader's unit and limits: what a number must be to be a machine's number.

Used by the modal machine (:mod:`feeddrive.cnc.modal`, :mod:`feeddrive.cnc.motion`), its fast
path (:mod:`feeddrive.cnc.plain`) and the arcs (:mod:`feeddrive.cnc.arc_words`); the user's
guide lists them in ``docs/guide/limits.md``.
"""

__all__ = ["MAX_COORDINATE_MM", "MAX_DWELL_S", "MIN_FEED", "MM_PER_INCH"]

MM_PER_INCH = 25.4
#: the smallest feed taken as a feed (program units/min): a smaller one never ends a move
MIN_FEED = 1e-3
#: a position or an arc centre beyond 1000 m is not a machine coordinate [mm]
MAX_COORDINATE_MM = 1e6
#: the longest dwell [s]
MAX_DWELL_S = 86400.0
