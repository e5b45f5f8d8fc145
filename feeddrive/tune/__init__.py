"""Tuning: recommend Kp, Kd, Kff per axis from simulated tests (``feeddrive tune``).

:mod:`~feeddrive.tune.settings` holds the search box and results, :mod:`~feeddrive.tune.objective`
the tests and their measures over a batch of controller sets, :mod:`~feeddrive.tune.search`
the search itself (grid, differential evolution, compass) and :mod:`~feeddrive.tune.report`
its summary. Builds on the studies and the drive loop.

Modules: ``search`` (:func:`tune`) · ``objective`` · ``settings`` · ``report``.
"""
