"""The CNC: from a part program to the reference path the drives follow.

:mod:`~feeddrive.cnc.tokens` splits G-code blocks into words, :mod:`~feeddrive.cnc.gcode`
interprets them into :mod:`~feeddrive.cnc.program` records whose geometry is
:mod:`~feeddrive.cnc.path` (lines and paths; arcs in :mod:`~feeddrive.cnc.arc`, checked points
in :mod:`~feeddrive.cnc.points`). :mod:`~feeddrive.cnc.plan` plans the feed and
:mod:`~feeddrive.cnc.reference` samples the plan every Ts; :mod:`~feeddrive.cnc.interpolate`
holds the interpolators, :mod:`~feeddrive.cnc.reference_word` the thesis's reference-word
recursion and :mod:`~feeddrive.cnc.chord_error` its errors on a circle,
:mod:`~feeddrive.cnc.acceldec` the acc/dec filters, :mod:`~feeddrive.cnc.trajectory`
point-to-point profiles and :mod:`~feeddrive.cnc.in_position` the in-position checks. Builds on
:mod:`feeddrive.machine`; knows nothing of the drive loop.

Modules: ``tokens`` · ``gcode`` (:func:`read_gcode`, :func:`parse_gcode`) · ``interpreter`` ·
``modal`` · ``plain`` (the fast path of plain motion blocks) · ``motion`` · ``arc_words`` ·
``spline_words`` · ``kerf`` · ``limits`` (the reader's limits) · ``program`` ·
``plan`` · ``reference`` · ``path`` · ``arc`` · ``points`` · ``interpolate`` ·
``reference_word`` · ``chord_error`` · ``acceldec`` · ``trajectory`` · ``in_position``.
"""
