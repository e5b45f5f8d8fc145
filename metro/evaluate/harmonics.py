"""Harmonic content of a radial deviation profile: amplitudes and phases 1..50 UPR.

The profile is fitted by least squares with ``e(t) = a0 + sum_k A_k cos(k t - phi_k)``,
``k = 1..K``. For points equally spaced around the full circle this is exactly the
discrete Fourier transform; for uneven spacing and partial arcs the least-squares fit
is the consistent estimate (on a partial arc the harmonics are not orthogonal, and the
result says how much of the circle was covered). On a partial arc high harmonics are
not separable (on 270 degrees the condition number of the fit passes 1e4 near 13 UPR and
1e15 at 50 UPR), so the fit stops at the highest harmonic that stays well conditioned.

Phase convention: ``phi_k`` (degrees, 0..360) is ``k`` times the angle of the first
maximum of the ``k``-lobe component, so a 2-lobe ellipse with its major axis at 45
degrees has ``phi_2 = 90``.

References
----------
ISO 12181-1:2011, annex (Fourier analysis of roundness profiles, UPR).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import InputError

__all__ = ["MEASUREMENT_MAX_COND", "Harmonics", "harmonics", "measured_harmonics"]


@dataclass(frozen=True, kw_only=True, eq=False)
class Harmonics:
    """Amplitudes (µm) and phases (degrees) of harmonics ``upr = 1..K``."""

    upr: NDArray[np.int64]
    amplitude_um: NDArray[np.float64]
    phase_deg: NDArray[np.float64]
    mean_um: float
    residual_rms_um: float
    n_points: int
    coverage_deg: float

    def amplitude(self, k: int) -> float:
        """Amplitude of harmonic ``k`` in µm (0 when ``k`` was not fitted)."""
        hit = np.flatnonzero(self.upr == k)
        return float(self.amplitude_um[hit[0]]) if hit.size else 0.0

    def phase(self, k: int) -> float:
        """Phase of harmonic ``k`` in degrees (NaN when not fitted)."""
        hit = np.flatnonzero(self.upr == k)
        return float(self.phase_deg[hit[0]]) if hit.size else float("nan")

    def to_list(self) -> list[dict[str, float]]:
        """List of ``{"upr", "amplitude_um", "phase_deg"}`` (the JSON contract)."""
        return [{"upr": int(k), "amplitude_um": float(a), "phase_deg": float(p)}
                for k, a, p in zip(self.upr, self.amplitude_um, self.phase_deg, strict=True)]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"harmonics": self.to_list(), "mean_um": self.mean_um,
                "residual_rms_um": self.residual_rms_um, "n_points": self.n_points,
                "coverage_deg": self.coverage_deg}


def _least_squares(design: np.ndarray, e: np.ndarray) -> np.ndarray:
    """Normal equations by Cholesky (fast; the Fourier columns are well conditioned on
    any arc worth analysing), falling back to an SVD solve when they are not."""
    gram = design.T @ design
    rhs = design.T @ e
    try:
        chol = np.linalg.cholesky(gram)
        coef = np.linalg.solve(chol.T, np.linalg.solve(chol, rhs))
        if np.all(np.isfinite(coef)) and np.linalg.cond(chol) < 1e6:
            return coef
    except np.linalg.LinAlgError:
        pass
    return np.linalg.lstsq(design, e, rcond=None)[0]


_MAX_COND = 1e4
#: Condition limit for amplitudes that are read as measurements (reports, diagnostics):
#: the noise of a coefficient grows with the design's condition number (it is sqrt(2) on
#: the full circle), so 10 keeps it within about 7 times the full circle's. With the
#: numerical limit 1e4, 1 µm of noise on a 270 degree arc gave 2-lobe "amplitudes" of
#: 175 µm for a 5 µm ellipse.
MEASUREMENT_MAX_COND = 10.0


def _determinable(design: np.ndarray, k_max: int, max_cond: float = _MAX_COND) -> int:
    """Largest K <= k_max whose design (columns 1, cos 1..K, sin 1..K) has a condition
    number under ``max_cond``: on a partial arc high harmonics are not separable."""
    gram = design.T @ design
    for kk in range(k_max, 0, -1):
        cols = np.r_[0, 1:kk + 1, k_max + 1:k_max + 1 + kk]
        ev = np.linalg.eigvalsh(gram[np.ix_(cols, cols)])
        if ev[0] > 0 and np.sqrt(ev[-1] / ev[0]) <= max_cond:
            return kk
    raise InputError("harmonics: the points do not determine even the first harmonic "
                     "(the arc is too short)")


def harmonics(angle_rad: ArrayLike, deviation_mm: ArrayLike, *, max_upr: int = 50,
              max_condition: float = _MAX_COND) -> Harmonics:
    """Least-squares harmonic analysis of a radial profile.

    Parameters
    ----------
    angle_rad : array_like, shape (N,)
        Polar angles, rad (any order).
    deviation_mm : array_like, shape (N,)
        Radial deviations, mm.
    max_upr : int
        Highest harmonic; lowered to ``(N - 1) // 2`` when there are too few points, and,
        on partial arcs or very uneven spacing, to the highest one the points determine
        (design condition number at most ``max_condition``; ``upr`` says how far it
        went).
    max_condition : float
        Condition limit of the least-squares design on partial arcs. The default 1e4 is
        numerical (the coefficients are exact for noise-free data); for amplitudes read as
        measurements of noisy points use :data:`MEASUREMENT_MAX_COND` (10).

    Returns
    -------
    Harmonics

    Raises
    ------
    InputError
        Mismatched arrays, fewer than 3 points, ``max_upr < 1``.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    >>> h = harmonics(t, 0.004 * np.cos(2 * t - np.pi / 2))
    >>> round(h.amplitude(2), 9), round(h.phase(2), 6)
    (4.0, 90.0)
    """
    a = np.asarray(angle_rad, dtype=float).ravel()
    e = np.asarray(deviation_mm, dtype=float).ravel()
    if a.shape != e.shape or a.size < 3:
        raise InputError(f"harmonics: expected matching angle and deviation arrays of 3 or more, "
                         f"got {a.size} and {e.size}")
    if int(max_upr) < 1:
        raise InputError(f"harmonics: max_upr must be 1 or more, got {max_upr}")
    if not max_condition >= 1:
        raise InputError(f"harmonics: max_condition must be 1 or more, got {max_condition}")
    k_max = int(min(max_upr, (a.size - 1) // 2))
    k = np.arange(1, k_max + 1)
    order = np.argsort(np.mod(a, 2 * np.pi))
    s = np.mod(a, 2 * np.pi)[order]
    gap = np.max(np.diff(np.r_[s, s[0] + 2 * np.pi]))
    step = 2 * np.pi / a.size
    if a.size > 2 * k_max + 1 and np.max(np.abs(s - s[0] - step * np.arange(a.size))) < 1e-9:
        # equally spaced around the full circle: the least-squares fit is the DFT
        spec = np.fft.rfft(e[order]) * np.exp(-1j * np.outer(s[0], np.arange(a.size // 2 + 1)))[0]
        ca, sa = 2 * spec.real[1:k_max + 1] / a.size, -2 * spec.imag[1:k_max + 1] / a.size
        coef = np.r_[spec.real[0] / a.size, ca, sa]
    else:
        arg = np.outer(a, k)
        design = np.hstack([np.ones((a.size, 1)), np.cos(arg), np.sin(arg)])
        k_max = _determinable(design, k_max, float(max_condition))
        k = k[:k_max]
        design = design[:, np.r_[0, 1:k_max + 1, len(arg[0]) + 1:len(arg[0]) + 1 + k_max]]
        coef = _least_squares(design, e)
        ca, sa = coef[1:k_max + 1], coef[k_max + 1:]
    arg = np.outer(a, k)
    resid = e - coef[0] - np.cos(arg) @ ca - np.sin(arg) @ sa
    phase = np.mod(np.degrees(np.arctan2(sa, ca)), 360.0)
    phase = np.where(phase > 360.0 - 1e-9, 0.0, phase)  # -0 rounds to 360: call it 0
    return Harmonics(upr=k.astype(np.int64), amplitude_um=np.hypot(ca, sa) * 1e3,
                     phase_deg=phase,
                     mean_um=float(coef[0] * 1e3),
                     residual_rms_um=float(np.sqrt(np.mean(resid * resid)) * 1e3),
                     n_points=int(a.size), coverage_deg=float(np.degrees(2 * np.pi - gap)))


def measured_harmonics(angle_rad: ArrayLike, deviation_mm: ArrayLike, *,
                       max_upr: int = 50) -> Harmonics:
    """Harmonics read as measurements: :func:`harmonics` with ``MEASUREMENT_MAX_COND``.

    On an arc too short to determine even 1 UPR at that condition (about 150 degrees or
    less) the result has no harmonics (``upr`` empty: every amplitude reads 0), only the
    mean and the residual RMS about it, instead of amplitudes amplified from the noise.

    Examples
    --------
    >>> t = np.linspace(0, np.pi / 2, 40)
    >>> measured_harmonics(t, 0.001 * np.cos(2 * t)).upr.size
    0
    """
    try:
        return harmonics(angle_rad, deviation_mm, max_upr=max_upr,
                         max_condition=MEASUREMENT_MAX_COND)
    except InputError as exc:
        if "do not determine" not in str(exc):
            raise
    a = np.asarray(angle_rad, dtype=float).ravel()
    e = np.asarray(deviation_mm, dtype=float).ravel()
    s = np.sort(np.mod(a, 2 * np.pi))
    gap = np.max(np.diff(np.r_[s, s[0] + 2 * np.pi]))
    mean = float(np.mean(e))
    return Harmonics(upr=np.zeros(0, dtype=np.int64), amplitude_um=np.zeros(0),
                     phase_deg=np.zeros(0), mean_um=mean * 1e3,
                     residual_rms_um=float(np.sqrt(np.mean((e - mean) ** 2)) * 1e3),
                     n_points=int(a.size), coverage_deg=float(np.degrees(2 * np.pi - gap)))
