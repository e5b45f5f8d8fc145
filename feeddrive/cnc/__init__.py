"""The CNC: from a part program to the reference path the drives follow.

:mod:`~feeddrive.cnc.tokens` splits G-code blocks into words, :mod:`~feeddrive.cnc.gcode`
interprets them into :mod:`~feeddrive.cnc.program` records whose geometry is
:mod:`~feeddrive.cnc.path` (lines and arcs). :mod:`~feeddrive.cnc.plan` plans the feed and
samples the path every Ts; :mod:`~feeddrive.cnc.interpolate` holds the thesis's reference-word
interpolators, :mod:`~feeddrive.cnc.acceldec` the acc/dec filters,
:mod:`~feeddrive.cnc.trajectory` point-to-point profiles and :mod:`~feeddrive.cnc.in_position`
the in-position checks. Builds on :mod:`feeddrive.machine`; knows nothing of the drive loop.

Modules: ``tokens`` · ``gcode`` (:func:`read_gcode`, :func:`parse_gcode`) · ``program`` ·
``plan`` · ``path`` · ``interpolate`` · ``acceldec`` · ``trajectory`` · ``in_position``.
"""
