"""Points: from a raw point cloud to an ordered, smoothed contour.

:mod:`~metro.points.plane` fits and projects onto a plane, :mod:`~metro.points.order` orders
scattered points along the contour, :mod:`~metro.points.outliers` flags outliers (never drops
them silently) and :mod:`~metro.points.spline` fits the smoothing spline and resamples it.
Builds on :mod:`metro.io`.

Modules: ``plane`` · ``order`` · ``outliers`` · ``spline`` (:func:`fit_contour`).
"""
