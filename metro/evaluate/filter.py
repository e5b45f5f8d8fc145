"""Gaussian profile filter for closed (roundness) profiles, cut-off in UPR.

The ISO 16610-21 Gaussian weighting function ``s(x) = exp(-pi (x / (alpha lc))^2) /
(alpha lc)`` with ``alpha = sqrt(ln 2 / pi)``, applied to a closed profile of
circumference ``2 pi`` with cut-off ``lc = 2 pi / UPR``, is a periodic convolution; its
transmission for the ``k``-th harmonic is exactly

    H(k) = exp(-pi (alpha k / UPR)^2) = 2 ** -((k / UPR) ** 2),

50 % at ``k = UPR`` (ISO 12181-2 filters: 15, 50, 150, 500, 1500 UPR). The filter is
applied to the discrete Fourier transform of the profile. Points equally spaced in angle
are filtered exactly; otherwise the profile — the closed polyline through the points, an
interpolation that cannot overshoot between close noisy points — is sampled onto a
fine uniform grid, filtered, and read back at the measured angles.

References
----------
ISO 16610-21:2011, 4 (Gaussian weighting function); ISO 12181-2:2011, 7.2 (cut-offs in UPR
for roundness). For a closed profile the transmission is applied harmonic by harmonic.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

__all__ = ["UPR_CHOICES", "gaussian_filter_profile", "parse_filter", "transmission"]

UPR_CHOICES = (15, 50, 150, 500, 1500)
_GRID = 8192


def _check_upr(upr: int) -> int:
    if upr not in UPR_CHOICES:
        raise InputError(f"filter: expected a cut-off of {', '.join(map(str, UPR_CHOICES))} UPR, "
                         f"got {upr!r}")
    return int(upr)


def parse_filter(text: str | None) -> int | None:
    """Parse ``--filter`` values such as ``50upr`` or ``50`` (``none`` -> None)."""
    if text is None or text.strip().lower() in ("", "none", "off"):
        return None
    t = text.strip().lower().removesuffix("upr").strip()
    if not t.isdigit():
        raise InputError(f"--filter: expected one of {', '.join(f'{u}upr' for u in UPR_CHOICES)} "
                         f"or none, got {text!r}")
    return _check_upr(int(t))


def transmission(k: ArrayLike, upr: int) -> NDArray[np.float64]:
    """Gaussian transmission ``2 ** -((k / upr) ** 2)`` of harmonic ``k`` (UPR)."""
    _check_upr(upr)
    k = np.asarray(k, dtype=float)
    return np.exp(-np.log(2.0) * (k / upr) ** 2)


def _is_uniform(angle: np.ndarray) -> bool:
    n = len(angle)
    step = 2 * np.pi / n
    expected = angle[0] + step * np.arange(n)
    return bool(np.max(np.abs(angle - expected)) < 1e-9)


def gaussian_filter_profile(angle_rad: ArrayLike, deviation_mm: ArrayLike, *, upr: int
                            ) -> NDArray[np.float64]:
    """Low-pass Gaussian filter of a closed radial profile (the mean line).

    Parameters
    ----------
    angle_rad : array_like, shape (N,)
        Polar angles in [0, 2 pi), ascending (as in
        :class:`metro.evaluate.roundness.RadialProfile`).
    deviation_mm : array_like, shape (N,)
        Radial deviations, mm.
    upr : {15, 50, 150, 500, 1500}
        Cut-off in undulations per revolution.

    Returns
    -------
    ndarray, shape (N,)
        Filtered deviations at the same angles, mm.

    Raises
    ------
    InputError
        Unknown cut-off, mismatched lengths, angles not ascending in [0, 2 pi).

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    >>> out = gaussian_filter_profile(t, np.cos(50 * t), upr=50)
    >>> round(float(out.max()), 6)
    0.5
    """
    upr = _check_upr(upr)
    a = np.asarray(angle_rad, dtype=float).ravel()
    e = np.asarray(deviation_mm, dtype=float).ravel()
    if a.shape != e.shape or a.size < 3:
        raise InputError(f"filter: expected matching angle and deviation arrays of 3 or more, "
                         f"got {a.size} and {e.size}")
    if np.any(np.diff(a) < 0) or a[0] < 0 or a[-1] >= 2 * np.pi:
        raise InputError("filter: angles must be ascending in [0, 2 pi)")
    if _is_uniform(a):
        spec = np.fft.rfft(e)
        k = np.arange(spec.size)
        return np.fft.irfft(spec * transmission(k, upr), n=e.size)
    grid = np.linspace(0.0, 2 * np.pi, _GRID, endpoint=False)
    g = np.interp(grid, np.r_[a[-1] - 2 * np.pi, a, a[0] + 2 * np.pi], np.r_[e[-1], e, e[0]])
    spec = np.fft.rfft(g)
    k = np.arange(spec.size)
    g_f = np.fft.irfft(spec * transmission(k, upr), n=_GRID)
    return np.interp(a, np.r_[grid, 2 * np.pi], np.r_[g_f, g_f[0]])
