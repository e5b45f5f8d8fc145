"""Servo mismatch of the X and Y position loops, read from a measured circle.

A circle of radius ``R`` cut at path speed ``v`` (``w = v / R``) is a pair of sinusoids,
one per axis. A position loop with velocity gain ``Kv`` answers a sinusoid with its
frequency response ``G(jw)``; for a first-order lag ``G = Kv / (s + Kv)``:
gain ``1 / sqrt(1 + (w / Kv)^2)`` and phase lag ``atan(w / Kv)`` (a time lag of about
``1 / Kv``, the steady following error ``v / Kv`` divided by ``v``).

Derivation (the sign)
---------------------
Counter-clockwise (``s = +1``) the command is ``(R cos wt, R sin wt)``; clockwise
(``s = -1``) ``(R cos wt, -R sin wt)``. With phase lags ``p_x``, ``p_y`` and
``D = p_y - p_x`` (``> 0``: Y lags), in the polar angle ``t = s (wt - p_x)`` the path is
``x = R g_x cos t``, ``y = R g_y sin(t - s D)``. To first order in ``D`` and in
``g_x - g_y``, the radial deviation is::

    dr(t) = R (g - 1) + (R (g_x - g_y) / 2) cos 2t - s (R D / 2) sin 2t

so the 2-lobe term ``c2 cos 2t + s2 sin 2t`` has ``s2 = -s R D / 2 = -s v dt / 2`` with
the lag difference ``dt = D / w = 1/Kvy - 1/Kvx``:

=========  =====================  =====================
direction  Y lags (dt > 0)         X lags (dt < 0)
=========  =====================  =====================
CCW        major axis at 135 deg   major axis at 45 deg
CW         major axis at 45 deg    major axis at 135 deg
=========  =====================  =====================

and ``|dt| = 2 |s2| / v = e / v`` with ``e = 2 |s2|`` the peak-to-valley of the
diagonal ellipse (radius at 45 degrees minus radius at 135 degrees).
:func:`servo_mismatch` does not rely on the first-order formula: it inverts the exact
steady response (:func:`metro.evaluate.loop.steady_circle`) with a root finder; the
first-order value is reported beside it (``lag_difference_first_order_ms``). The test suite
checks both against a time-domain simulation of two first-order lags (``scipy.signal.lsim``).

What the data determines
------------------------
* The 2-lobe alone fixes only the difference ``1/Kvy - 1/Kvx``. To name both Kv values
  one axis is anchored at its nominal Kv (from its panel Kp, ``kv_basis = "x_nominal"``).
* The mean radius gives a second equation, ``R (1 - |G|) ~ v^2 / (2 R Kv^2)`` per axis
  for a first-order lag (``(v^2 / (2 R Kv^2)) (1 - 2 Kv tau)`` with a speed-loop lag
  ``tau``), when the nominal diameter is known **and** the cut's kerf (beam offset) was
  compensated: an uncompensated kerf shifts the radius by half its width, far more than
  the servo does (``kerf_compensated=True``, ``kv_basis = "radius_loss"``).
* The gain difference ``g_x - g_y`` adds an axis-aligned 2-lobe of about
  ``(w / 2) (1/Kvx + 1/Kvy)`` times the diagonal one (a tilt of the ellipse by about
  ``w / (2 Kv)`` rad, about 1 degree here): in principle a third handle on the mean Kv,
  but a scale mismatch of a few µm/m gives the same, so it is not used to estimate Kv.
  What remains of the axial 2-lobe after the servo model's share is reported as scale
  mismatch.
* One direction of travel cannot tell a servo mismatch from an out-of-square pair of
  axes (both put the ellipse on a diagonal); this module reads the diagonal ellipse as
  servo mismatch (:func:`metro.evaluate.diagnose.diagnose_pair` separates them from a CCW and a
  CW run).

Recommendation: with the effective gain of each axis proportional to its panel Kp, the
lags match when ``Kpy / Kpx = (Kpy / Kpx)_now * Kvx / Kvy``
(``recommended_kp_ratio_y_over_x``; X kept, Y changed).

References
----------
ISO 230-4:2005, annex A. Thesis sec. 4.6 (circle study: different Kp on X and Y) and
sec. 5 (test part 2, the diameter-44 hole).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from metro.errors import ComputationError, InputError
from metro.evaluate.harmonics import measured_harmonics
from metro.evaluate.loop import _check_direction, _pair, _positive, model_two_lobe
from metro.evaluate.roundness import RadialProfile

__all__ = ["KV_BASES", "ServoMismatch", "servo_mismatch"]

KV_BASES = ("x_nominal", "radius_loss")


@dataclass(frozen=True, kw_only=True, eq=False)
class ServoMismatch:
    """What a measured circle says about the X/Y position loops (see the module doc).

    ``to_dict()`` is the ``servo_mismatch`` block of ``metro diagnose --json``; its
    contract keys are ``lag_difference_ms``, ``lagging_axis``, ``ellipse_axis_deg``,
    ``amplitude_um`` and ``recommended_kp_ratio_y_over_x``.
    """

    direction: str
    feed_mm_min: float
    path_radius_mm: float
    lsci_radius_mm: float
    n_points: int
    amplitude_um: float
    ellipse_axis_deg: float
    c2_um: float
    s2_um: float
    standard_error_um: float
    significant: bool
    lag_y_minus_x_ms: float
    lag_difference_first_order_ms: float
    lagging_axis: str
    kv_per_s: tuple[float, float]
    kv_nominal_per_s: tuple[float, float]
    kv_basis: str
    kp: tuple[float, float]
    recommended_kp_ratio_y_over_x: float
    tau_s: tuple[float, float] = (0.0, 0.0)
    delay_s: float = 0.0
    radius_change_um: float | None = None
    model_c2_um: float = 0.0
    axial_residual_um: float = 0.0
    profile: RadialProfile | None = field(default=None, repr=False)

    @property
    def lag_difference_ms(self) -> float:
        """``|1/Kvy - 1/Kvx|`` in ms."""
        return abs(self.lag_y_minus_x_ms)

    @property
    def scale_mismatch_um_per_m(self) -> float:
        """Axial 2-lobe left after the servo model's share, as ``2 a / R`` in µm/m."""
        return 2.0 * abs(self.axial_residual_um) / self.lsci_radius_mm * 1e3

    @property
    def squareness_um_per_m(self) -> float:
        """The diagonal 2-lobe read as squareness instead, ``2 |s2| / R`` in µm/m."""
        return 2.0 * abs(self.s2_um) / self.lsci_radius_mm * 1e3

    @property
    def recommended_kp(self) -> tuple[float, float]:
        """Panel (Kpx, Kpy) that remove the mismatch (Kpx kept)."""
        return self.kp[0], self.kp[0] * self.recommended_kp_ratio_y_over_x

    def evidence(self) -> str:
        """One paragraph: the numbers and the reasoning behind the finding."""
        v = self.feed_mm_min
        text = (f"2 UPR amplitude {self.amplitude_um:.2f} µm with its major axis at "
                f"{self.ellipse_axis_deg:.1f} degrees; diagonal part s2 = {self.s2_um:+.2f} µm "
                f"(standard error {self.standard_error_um:.2f} µm), axial part c2 = "
                f"{self.c2_um:+.2f} µm. {self.direction.upper()} at {v:g} mm/min: ")
        if not self.significant:
            return text + ("the diagonal 2-lobe is not significant, no measurable lag "
                           "difference; keep the current Kp ratio")
        kvx, kvy = self.kv_per_s
        basis = ("X anchored at its nominal Kv: the 2-lobe gives only 1/Kvy - 1/Kvx"
                 if self.kv_basis == "x_nominal" else
                 f"both from the 2-lobe and the radius change {self.radius_change_um:+.2f} µm "
                 f"(kerf compensated)")
        return text + (
            f"the {self.lagging_axis} axis lags by {self.lag_difference_ms:.4f} ms "
            f"(first order e / v = 2 |s2| / v = {self.lag_difference_first_order_ms:.4f} ms); "
            f"effective Kv X {kvx:.2f} 1/s, Y {kvy:.2f} 1/s ({basis}); matching the lags "
            f"needs Kpy / Kpx = {self.recommended_kp_ratio_y_over_x:.4f}")

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict (the ``servo_mismatch`` block)."""
        kpx, kpy = self.recommended_kp
        return {
            "lag_difference_ms": self.lag_difference_ms,
            "lagging_axis": self.lagging_axis,
            "ellipse_axis_deg": self.ellipse_axis_deg,
            "amplitude_um": self.amplitude_um,
            "recommended_kp_ratio_y_over_x": self.recommended_kp_ratio_y_over_x,
            "lag_y_minus_x_ms": self.lag_y_minus_x_ms,
            "lag_difference_first_order_ms": self.lag_difference_first_order_ms,
            "significant": self.significant,
            "two_lobe_um": {"c2": self.c2_um, "s2": self.s2_um,
                            "standard_error": self.standard_error_um,
                            "model_c2": self.model_c2_um,
                            "axial_residual": self.axial_residual_um},
            "kv_per_s": {"x": self.kv_per_s[0], "y": self.kv_per_s[1]},
            "kv_nominal_per_s": {"x": self.kv_nominal_per_s[0], "y": self.kv_nominal_per_s[1]},
            "kv_basis": self.kv_basis,
            "kp": {"x": self.kp[0], "y": self.kp[1]},
            "recommended_kp": {"x": kpx, "y": kpy},
            "radius_change_um": self.radius_change_um,
            "model": {"loop": "P position loop, L = Kv e^(-s d) / (s (1 + tau s))",
                      "tau_s": {"x": self.tau_s[0], "y": self.tau_s[1]},
                      "delay_s": self.delay_s},
            "direction": self.direction, "feed_mm_min": self.feed_mm_min,
            "path_radius_mm": self.path_radius_mm, "lsci_radius_mm": self.lsci_radius_mm,
            "n_points": self.n_points,
            "evidence": self.evidence(),
        }

    def plot(self, ax: Any = None) -> Any:
        """:func:`metro.report.servo_plots.plot_servo` of this result."""
        from metro.report.servo_plots import plot_servo

        return plot_servo(self, ax=ax)


def _solve_kvy(kvx: float, s2_um: float, dt1_s: float, model: dict[str, Any]) -> float:
    """Kvy that makes the model's s2 equal the measured one, Kvx fixed (brentq)."""
    from scipy.optimize import brentq

    p = 1.0 / kvx
    q0 = p + dt1_s
    if not q0 > 0:
        raise ComputationError(
            f"the X axis lags by {-dt1_s * 1e3:.4f} ms, more than its whole nominal lag "
            f"1/Kvx = {p * 1e3:.4f} ms: no positive Kvy explains it (check --feed, "
            f"--direction and --kp)")

    def f(q: float) -> float:
        return model_two_lobe(kv_per_s=(kvx, 1.0 / q), **model)["s2_um"] - s2_um

    lo, hi = q0 * 0.8, q0 * 1.25
    for _ in range(40):
        if f(lo) * f(hi) <= 0:
            break
        lo, hi = lo * 0.8, hi * 1.25
    else:  # pragma: no cover - s2 is monotonic in q
        raise ComputationError("servo mismatch: the lag difference could not be bracketed")
    return 1.0 / brentq(f, lo, hi, xtol=1e-12, rtol=1e-12)


def _solve_both(s2_um: float, mean_um: float, dt1_s: float, kv_start: tuple[float, float],
                model: dict[str, Any]) -> tuple[float, float]:
    """(Kvx, Kvy) from the 2-lobe s2 and the mean radius change (least squares)."""
    from scipy.optimize import least_squares

    r_mm, v = model["radius_mm"], model["feed_mm_min"] / 60.0
    loss_mm = -mean_um * 1e-3
    # first order (tau = 0): p^2 + q^2 = 4 R L / v^2 with q = p + dt
    disc = 8.0 * r_mm * loss_mm / v**2 - dt1_s**2
    p0 = (-dt1_s + math.sqrt(disc)) / 2.0 if disc > 0 else 0.0
    start = (1.0 / p0, 1.0 / (p0 + dt1_s)) if p0 > 0 and p0 + dt1_s > 0 else kv_start

    def res(u: NDArray[np.float64]) -> NDArray[np.float64]:
        m = model_two_lobe(kv_per_s=np.exp(u), **model)
        return np.array([m["s2_um"] - s2_um, m["mean_um"] - mean_um])

    sol = least_squares(res, np.log(start), xtol=1e-14, ftol=1e-14, gtol=1e-14)
    if not sol.success or np.max(np.abs(sol.fun)) > 1e-3:
        raise ComputationError(
            f"kerf compensated: no pair of Kv values explains a radius change of "
            f"{mean_um:+.2f} µm with a 2-lobe of {s2_um:+.2f} µm (best misfit "
            f"{np.max(np.abs(sol.fun)):.3g} µm); drop --kerf-compensated")
    kv = np.exp(sol.x)
    return float(kv[0]), float(kv[1])


def servo_mismatch(profile: RadialProfile, *, feed_mm_min: float, direction: str = "ccw",
                   kp: ArrayLike = (1.0, 1.0), kv_nominal_per_s: ArrayLike,
                   tau_s: ArrayLike = 0.0, delay_s: float = 0.0,
                   nominal_radius_mm: float | None = None, kerf_compensated: bool = False,
                   threshold_um: float = 0.5) -> ServoMismatch:
    """Lag difference, effective Kv per axis and the Kp ratio that removes the mismatch.

    Parameters
    ----------
    profile : RadialProfile
        Radial deviation about the **least-squares** circle (LSCI), as
        :func:`metro.evaluate.roundness.radial_profile` gives it.
    feed_mm_min : float
        Path feed the circle was cut at, mm/min.
    direction : {"ccw", "cw"}
        Direction of cutting.
    kp : array_like, (Kpx, Kpy)
        Panel Kp of the axes when the part was cut (any consistent unit).
    kv_nominal_per_s : array_like, (Kvx, Kvy)
        Nominal Kv [1/s] of the axes at those Kp (X anchors the Kv estimate unless
        ``kerf_compensated``).
    tau_s : float or (tau_x, tau_y)
        Speed-loop time constants of the model [s] (0: first-order lags).
    delay_s : float
        Dead time of the model's loops [s] (equal on both axes, so it cancels from the lag
        difference; it changes the radius loss).
    nominal_radius_mm : float, optional
        Programmed radius (default: the LSCI radius).
    kerf_compensated : bool
        The radius change from nominal is the servo's alone: estimate both Kv from it and
        the 2-lobe (needs ``nominal_radius_mm``).
    threshold_um : float
        Smallest diagonal 2-lobe taken as a mismatch (it must also exceed 4 standard
        errors).

    Returns
    -------
    ServoMismatch

    Raises
    ------
    InputError
        Bad options; a kerf-compensated circle larger than nominal.
    ComputationError
        No Kv values explain the data.

    Examples
    --------
    >>> from metro.fit.lsq import fit_lsci
    >>> from metro.evaluate.loop import steady_circle
    >>> from metro.evaluate.roundness import radial_profile
    >>> pts = steady_circle(radius_mm=22, feed_mm_min=2000, kv_per_s=(43.67, 40.0))
    >>> fit = fit_lsci(pts)
    >>> prof = radial_profile(pts, center_mm=fit.center_mm, radius_mm=fit.radius_mm)
    >>> sm = servo_mismatch(prof, feed_mm_min=2000, kv_nominal_per_s=(43.67, 43.67),
    ...                     nominal_radius_mm=22)
    >>> sm.lagging_axis, round(sm.lag_difference_ms, 4), round(1e3 * (1 / 40 - 1 / 43.67), 4)
    ('Y', 2.101, 2.101)
    """
    sense = _check_direction(direction)
    feed = _positive("feed_mm_min", feed_mm_min)
    kpx, kpy = _pair("kp", kp, positive=True)
    kvnx, kvny = _pair("kv_nominal_per_s", kv_nominal_per_s, positive=True)
    tx, ty = _pair("tau_s", tau_s, positive=False)
    if not (math.isfinite(delay_s) and delay_s >= 0):
        raise InputError(f"delay_s: expected a number >= 0, got {delay_s!r}")
    if kerf_compensated and nominal_radius_mm is None:
        raise InputError("kerf compensated: the radius loss needs the nominal diameter "
                         "(--circle D44)")
    if profile.coverage_deg < 300.0:
        raise InputError(f"servo mismatch: the points cover only {profile.coverage_deg:.0f} "
                         f"degrees; a 2-lobe needs (nearly) the full circle")
    h = measured_harmonics(profile.angle_rad, profile.deviation_mm, max_upr=50)
    amp, phase = h.amplitude(2), np.radians(h.phase(2))
    c2, s2 = amp * math.cos(phase), amp * math.sin(phase)
    se = h.residual_rms_um * math.sqrt(2.0 / max(h.n_points, 1))
    lsci_r = float(profile.radius_mm + h.mean_um * 1e-3)
    path_r = float(nominal_radius_mm) if nominal_radius_mm is not None else lsci_r
    _positive("nominal_radius_mm", path_r)
    v = feed / 60.0
    dt1 = -2.0 * sense * s2 * 1e-3 / v
    model = {"radius_mm": path_r, "feed_mm_min": feed, "direction": direction,
             "tau_s": (tx, ty), "delay_s": float(delay_s)}
    significant = abs(s2) >= max(threshold_um, 4.0 * se)
    change = None if nominal_radius_mm is None else (lsci_r - path_r) * 1e3
    if kerf_compensated:
        if change >= 0:
            raise InputError(
                f"kerf compensated: the measured radius is {change:.2f} µm larger than nominal, "
                f"but a position loop only shrinks a circle: the kerf (beam offset) is not "
                f"compensated; drop --kerf-compensated")
        kvx, kvy = _solve_both(s2, change, dt1, (kvnx, kvny), model)
        basis = "radius_loss"
    else:
        kvx = kvnx
        kvy = _solve_kvy(kvx, s2, dt1, model) if s2 != 0 else kvnx
        basis = "x_nominal"
    lag = 1.0 / kvy - 1.0 / kvx
    if significant:
        lagging = "Y" if lag > 0 else "X"
        ratio = (kpy / kpx) * (kvx / kvy)
    else:
        lagging, ratio = "none", kpy / kpx
    mc2 = model_two_lobe(kv_per_s=(kvx, kvy), **model)["c2_um"]
    return ServoMismatch(
        direction=direction, feed_mm_min=feed, path_radius_mm=path_r, lsci_radius_mm=lsci_r,
        n_points=h.n_points, amplitude_um=amp,
        ellipse_axis_deg=float(np.mod(np.degrees(phase) / 2.0, 180.0)), c2_um=c2, s2_um=s2,
        standard_error_um=se, significant=bool(significant), lag_y_minus_x_ms=lag * 1e3,
        lag_difference_first_order_ms=abs(dt1) * 1e3, lagging_axis=lagging,
        kv_per_s=(kvx, kvy), kv_nominal_per_s=(kvnx, kvny), kv_basis=basis, kp=(kpx, kpy),
        recommended_kp_ratio_y_over_x=float(ratio), tau_s=(tx, ty), delay_s=float(delay_s),
        radius_change_um=change, model_c2_um=mc2, axial_residual_um=c2 - mc2, profile=profile)
