"""Simulation studies of the thesis's chapter 4, one module each.

- :mod:`feeddrive.studies.positioning` — uniaxial fast positioning (4.5) and the speed
  step test (figs. 4.11-4.12).

Each study returns a frozen result with ``to_dict()`` (the ``--json`` document), a list
of comparisons with the numbers the thesis reports, and plot functions.

Modules: ``positioning`` · ``circle`` · ``corner`` (the simulation and its measures) with
``corner_settings`` (inputs), ``corner_result`` (runs and study), ``corner_reference`` and
``corner_thesis`` · ``program``.
"""
