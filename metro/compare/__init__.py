"""Comparison: a measured part beside a simulated (predicted) contour.

:mod:`~metro.compare.compare` sets the two side by side, :mod:`~metro.compare.align` aligns
the measured points rigidly to the predicted path and :mod:`~metro.compare.features` finds
the predicted path's circles, corners and straights. Builds on the fits and evaluations.

Modules: ``compare`` (:func:`compare`) · ``align`` · ``features``.
"""
