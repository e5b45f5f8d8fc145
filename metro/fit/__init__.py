"""Fits: reference circles (ISO 12181-2), lines, corners and quotas.

:mod:`~metro.fit.circle` is the entry (:func:`fit_circle` with ``method`` LSCI, MZCI, MICI,
MCCI), computed by :mod:`~metro.fit.lsq` (geometric least squares) and
:mod:`~metro.fit.chebyshev` (exact Chebyshev circles by iterated LP). :mod:`~metro.fit.line`
fits legs, :mod:`~metro.fit.corner` measures 90° corners, :mod:`~metro.fit.quota` linear
dimensions between features. Builds on :mod:`metro.points`.

Modules: ``circle`` · ``lsq`` · ``chebyshev`` · ``line`` · ``corner`` · ``quota``.
"""
