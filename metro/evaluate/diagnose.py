"""Ballbar-style machine diagnostics from a measured circle, each with its evidence.

What a measured circle says about the two feed drives that cut it (ISO 230-4 reading):

* **2-lobe ellipse on a 45/135 degree diagonal** — servo mismatch (the two position
  loops lag by different times) or an out-of-square pair of axes. One direction of
  travel cannot tell them apart; with CW and CCW data (:func:`diagnose_pair`) a servo
  mismatch flips the diagonal, squareness does not.
* **2-lobe on the axes** — scale mismatch (the two axes have different scale errors).
* **steps or spikes at the quadrant crossings** — backlash (a step in the radial
  deviation where an axis reverses) and reversal spikes (a short excursion there).
* **centre offset** from the nominal centre.

Servo mismatch, derived from two first-order lags (a P position loop with gain ``Kv``
lags its command by ``1 / Kv`` at low frequency). On a circle of radius ``R`` run at
angular rate ``w`` (``w > 0`` counter-clockwise) with the Y axis lagging the X axis by
``dt``: ``x = R cos p``, ``y = R sin(p - w dt)``, so to first order
``r = R (1 - (w dt / 2) sin 2p)``: the radius is smallest at 45 degrees and largest at
135 degrees. Hence

=========  =======================  =======================
direction  major axis at 135 deg     major axis at 45 deg
=========  =======================  =======================
CCW        Y lags                    X lags
CW         X lags                    Y lags
=========  =======================  =======================

and the 2-lobe amplitude ``a = R |w| dt / 2 = v dt / 2`` gives ``dt = 2 a / v`` for the
path speed ``v`` (the feed). The test suite checks this table against a simulation of
two first-order lags.

References
----------
ISO 230-4:2005, annex A (diagnosis of circular tests). Thesis, section 4.4 (path deviation
of the circle changing sign from quadrant to quadrant; different Kp on X and Y).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from metro.errors import InputError
from metro.evaluate.harmonics import Harmonics, measured_harmonics
from metro.evaluate.roundness import RadialProfile

__all__ = ["DIRECTIONS", "Diagnosis", "diagnose", "diagnose_pair", "ellipse_axis_deg"]

DIRECTIONS = ("ccw", "cw")
_STEP_WINDOW_DEG = 20.0
#: Peak-to-valley deviation above this fraction of the radius: not a circle (the
#: ballbar readings are first-order in deviation / radius).
NOT_A_CIRCLE_FRACTION = 0.05


@dataclass(frozen=True, kw_only=True)
class Diagnosis:
    """One finding: what (``kind``), how big (``size`` in ``unit``), and why (``evidence``)."""

    kind: str
    size: float
    unit: str
    evidence: str
    details: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict: ``kind``, ``size``, ``unit``, ``evidence``, ``details``."""
        return {"kind": self.kind, "size": float(self.size), "unit": self.unit,
                "evidence": self.evidence, "details": dict(self.details)}


def ellipse_axis_deg(h: Harmonics) -> float:
    """Direction of the 2-lobe major axis in [0, 180) degrees (``phase_2 / 2``)."""
    return float(np.mod(h.phase(2) / 2.0, 180.0))


def _check_direction(direction: str | None) -> None:
    if direction is not None and direction not in DIRECTIONS:
        raise InputError(f"direction: expected one of {', '.join(DIRECTIONS)}, got {direction!r}")


def _two_lobe(h: Harmonics, radius_mm: float, direction: str | None,
              feed_mm_min: float | None, threshold_um: float) -> list[Diagnosis]:
    a_um = h.amplitude(2)
    if a_um < threshold_um:
        return []
    axis = ellipse_axis_deg(h)
    to_diag = min(abs(axis - 45.0), abs(axis - 135.0))
    to_axis = min(axis, abs(axis - 90.0), 180.0 - axis)
    base = (f"2 UPR amplitude {a_um:.2f} µm (peak to valley {2 * a_um:.2f} µm), major axis at "
            f"{axis:.1f} degrees")
    ratio_ppm = 2 * a_um / radius_mm * 1e3  # 2 a / R in µm/m
    if to_diag <= 15.0:
        diag = 135.0 if abs(axis - 135.0) < abs(axis - 45.0) else 45.0
        details: dict[str, Any] = {"major_axis_deg": axis, "amplitude_um": a_um,
                                   "squareness_um_per_m": ratio_ppm}
        text = (f"{base}: an ellipse on the {diag:.0f} degree diagonal means servo mismatch or "
                f"squareness (as squareness: {ratio_ppm:.1f} µm/m)")
        if direction is None:
            text += "; direction of travel unknown: give it (and the feed) for the lagging axis"
        else:
            lagging = ("Y" if diag == 135.0 else "X") if direction == "ccw" else \
                ("X" if diag == 135.0 else "Y")
            details.update(lagging_axis=lagging, direction=direction)
            text += f"; {direction.upper()} travel: as servo mismatch the {lagging} axis lags"
            if feed_mm_min is not None:
                dt_s = 2 * a_um * 1e-3 / (feed_mm_min / 60.0)
                details.update(lag_difference_s=dt_s, feed_mm_min=feed_mm_min)
                text += (f" by dt = 2 a / v = 2 x {a_um:.2f} µm / {feed_mm_min:g} mm/min "
                         f"= {dt_s * 1e3:.3f} ms")
                return [Diagnosis(kind="servo_mismatch_or_squareness", size=dt_s * 1e3,
                                  unit="ms", evidence=text, details=details)]
        return [Diagnosis(kind="servo_mismatch_or_squareness", size=a_um, unit="µm",
                          evidence=text, details=details)]
    if to_axis <= 15.0:
        longer = "X" if (axis < 45.0 or axis > 135.0) else "Y"
        text = (f"{base}: an ellipse on the axes means scale mismatch, the {longer} axis "
                f"travels {ratio_ppm:.1f} µm/m further than the other")
        return [Diagnosis(kind="scale_mismatch", size=ratio_ppm, unit="µm/m", evidence=text,
                          details={"major_axis_deg": axis, "amplitude_um": a_um,
                                   "longer_axis": longer})]
    return [Diagnosis(kind="ovality", size=a_um, unit="µm",
                      evidence=f"{base}: between the axes and the diagonals (mixed causes)",
                      details={"major_axis_deg": axis, "amplitude_um": a_um})]


_SPIKE_WIDTHS_DEG = (1.0, 2.0, 4.0)


def _local_fit(deg: np.ndarray, e: np.ndarray, c: float, side: int
               ) -> dict[str, Any] | None:
    """Step and spike about angle ``c`` from a local least-squares model.

    Over ``_STEP_WINDOW_DEG`` each side, two fits: the step ``s`` from
    ``c0 + c1 x + c2 x^2 + c3 x^3 + s H(x)`` (``H`` the unit step) and the spike ``p``
    from ``c0 + c1 x + c2 x^2 + p T(x)`` with the template ``T = exp(-|x| / w)`` on the
    side the tool moves to (``side`` +1 for CCW, -1 for CW, 0 unknown: both sides), for
    each width ``w`` (1, 2, 4 degrees): ``spikes[w] = (p, se)``. Standard errors are for
    unit point noise.
    """
    x = (deg - c + 180.0) % 360.0 - 180.0
    sel = np.abs(x) <= _STEP_WINDOW_DEG
    xs = x[sel]
    if (xs < -1).sum() < 4 or (xs > 1).sum() < 4:
        return None
    xr = np.radians(xs)

    def solve(design: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        gram = design.T @ design
        if np.linalg.cond(gram) > 1e12:
            return None
        inv = np.linalg.inv(gram)
        return inv @ (design.T @ e[sel]), inv

    step_fit = solve(np.c_[np.ones(xs.size), xr, xr**2, xr**3, (xs > 0).astype(float)])
    if step_fit is None:
        return None
    best: dict[str, Any] = {"step": float(step_fit[0][4]),
                            "se_step": float(np.sqrt(step_fit[1][4, 4])), "spikes": {}}
    for w in _SPIKE_WIDTHS_DEG:
        t = np.exp(-np.abs(xs) / w)
        if side > 0:
            t = np.where(xs >= 0, t, 0.0)
        elif side < 0:
            t = np.where(xs <= 0, t, 0.0)
        fit = solve(np.c_[np.ones(xs.size), xr, xr**2, t])
        if fit is None:
            continue
        best["spikes"][w] = (float(fit[0][3]), float(np.sqrt(fit[1][3, 3])))
    return best


def _combine(values: list[float], ses: list[float]) -> tuple[float, float]:
    w = 1.0 / np.square(ses)
    return float(np.sum(w * np.asarray(values)) / np.sum(w)), float(1.0 / np.sqrt(np.sum(w)))


def _reversals(profile: RadialProfile, threshold_um: float, direction: str | None
               ) -> list[Diagnosis]:
    """Steps and spikes where an axis reverses (X at 0 and 180, Y at 90 and 270 degrees).

    About each crossing :func:`_local_fit` estimates a step (backlash) and a spike
    (reversal spike, decaying in the direction of motion). The point noise ``sigma``
    comes from first differences. The same estimates at the four diagonals (45, 135,
    225, 315 degrees, where no axis reverses) are the control. A step is reported when
    it exceeds 5 standard errors, 3 times the controls' RMS and ``threshold_um``. Spikes
    of one sign at all four crossings are combined (weighted mean): reported when the
    mean exceeds 5 standard errors and ``threshold_um`` and the controls' mean is not
    significant; a single crossing's spike is reported when it alone passes those tests.
    """
    a, e = profile.angle_rad, profile.deviation_mm * 1e3
    if a.size < 16:
        return []
    side = {None: 0, "ccw": 1, "cw": -1}[direction]
    sigma = 1.4826 * float(np.median(np.abs(np.diff(e) - np.median(np.diff(e))))) / np.sqrt(2)
    sigma = max(sigma, 1e-9)
    deg = np.degrees(a)
    ctrl = [f for f in (_local_fit(deg, e, c, side) for c in (45.0, 135.0, 225.0, 315.0)) if f]
    ctrl_step = float(np.sqrt(np.mean([f["step"] ** 2 for f in ctrl]))) if ctrl else 0.0
    fits = {}
    for c, axis in ((0.0, "X"), (90.0, "Y"), (180.0, "X"), (270.0, "Y")):
        f = _local_fit(deg, e, c, side)
        if f is not None:
            fits[c] = (axis, f)
    out = []
    for c, (axis, f) in fits.items():
        step, se = f["step"], sigma * f["se_step"]
        if abs(step) > max(5.0 * se, 3.0 * ctrl_step, threshold_um):
            out.append(Diagnosis(
                kind="backlash_step", size=abs(step), unit="µm",
                evidence=(f"step of {step:+.2f} µm at {c:.0f} degrees (the {axis} axis reverses "
                          f"there): local fit over {_STEP_WINDOW_DEG:.0f} degrees each side, "
                          f"standard error {se:.2f} µm; at the diagonals the same estimate is "
                          f"{ctrl_step:.2f} µm RMS"),
                details={"angle_deg": c, "axis": axis, "signed_um": step,
                         "standard_error_um": se, "control_um": ctrl_step}))
    if not fits:
        return out
    # one spike width for all crossings: the one whose combined estimate is most significant
    widths = [w for w in _SPIKE_WIDTHS_DEG if all(w in f["spikes"] for _, f in fits.values())]
    if not widths:
        return out

    def combined(w: float) -> tuple[float, float]:
        return _combine([f["spikes"][w][0] for _, f in fits.values()],
                        [sigma * f["spikes"][w][1] for _, f in fits.values()])

    w_best = max(widths, key=lambda w: abs(combined(w)[0]) / combined(w)[1])
    amps = [f["spikes"][w_best][0] for _, f in fits.values()]
    ses = [sigma * f["spikes"][w_best][1] for _, f in fits.values()]
    mean, se_mean = combined(w_best)
    ctrl_fits = [f for f in ctrl if w_best in f["spikes"]]
    ctrl_mean, ctrl_se = (_combine([f["spikes"][w_best][0] for f in ctrl_fits],
                                   [sigma * f["spikes"][w_best][1] for f in ctrl_fits])
                          if ctrl_fits else (0.0, 1.0))
    ctrl_ok = abs(ctrl_mean) < 3.0 * ctrl_se
    per = ", ".join(f"{c:.0f}°: {v:+.2f}" for c, v in zip(fits, amps, strict=True))
    same_sign = len(fits) == 4 and (all(v > 0 for v in amps) or all(v < 0 for v in amps))
    if same_sign and ctrl_ok and abs(mean) > max(5.0 * se_mean, threshold_um):
        out.append(Diagnosis(
            kind="reversal_spike", size=abs(mean), unit="µm",
            evidence=(f"{'outward' if mean > 0 else 'inward'} spikes at all four quadrant "
                      f"crossings ({per} µm), weighted mean {mean:+.2f} µm = "
                      f"{abs(mean) / se_mean:.0f} standard errors (point noise {sigma:.2f} µm); "
                      f"the diagonals show {ctrl_mean:+.2f} ± {ctrl_se:.2f} µm"),
            details={"axis": "X and Y", "per_crossing_um": amps, "standard_error_um": se_mean,
                     "control_um": ctrl_mean, "width_deg": w_best}))
        return out
    for (c, (axis, _)), amp, se in zip(fits.items(), amps, ses, strict=True):
        if ctrl_ok and abs(amp) > max(5.0 * se, threshold_um):
            out.append(Diagnosis(
                kind="reversal_spike", size=abs(amp), unit="µm",
                evidence=(f"{'outward' if amp > 0 else 'inward'} spike of {amp:+.2f} µm at "
                          f"{c:.0f} degrees (the {axis} axis reverses there), "
                          f"{abs(amp) / se:.0f} standard errors (point noise {sigma:.2f} µm); "
                          f"the diagonals show {ctrl_mean:+.2f} ± {ctrl_se:.2f} µm"),
                details={"angle_deg": c, "axis": axis, "signed_um": amp,
                         "standard_error_um": se, "width_deg": w_best}))
    return out


def diagnose(profile: RadialProfile, *, direction: str | None = None,
             feed_mm_min: float | None = None, center_offset_xy_um: Any = None,
             threshold_um: float = 0.5) -> list[Diagnosis]:
    """Machine diagnostics of one measured circle.

    Parameters
    ----------
    profile : RadialProfile
        Radial deviation about the **least-squares** centre (so that 1 UPR is removed).
    direction : {"ccw", "cw"}, optional
        Direction the circle was cut in (needed to name the lagging axis).
    feed_mm_min : float, optional
        Path feed in mm/min (needed for the lag difference ``dt = 2 a / v``).
    center_offset_xy_um : array_like, shape (2,), optional
        LSCI centre minus nominal centre, µm (reported when above the threshold).
    threshold_um : float
        Smallest effect reported, µm (a 2-lobe must also exceed 4 standard errors).

    Returns
    -------
    list of Diagnosis
        Possibly empty. When the profile's peak-to-valley exceeds 5 % of the radius
        (``NOT_A_CIRCLE_FRACTION``) the only finding is ``not_a_circle``.

    Examples
    --------
    >>> from metro.evaluate.roundness import radial_profile
    >>> t = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    >>> r = 22 + 0.003 * np.cos(2 * (t - np.pi / 4))
    >>> prof = radial_profile(np.c_[r * np.cos(t), r * np.sin(t)], center_mm=[0, 0],
    ...                       radius_mm=22)
    >>> [d.kind for d in diagnose(prof, direction="ccw", feed_mm_min=2000)]
    ['servo_mismatch_or_squareness']
    """
    _check_direction(direction)
    if feed_mm_min is not None and not feed_mm_min > 0:
        raise InputError(f"feed: expected a positive feed in mm/min, got {feed_mm_min}")
    spread_mm = float(np.ptp(profile.deviation_mm)) if len(profile.deviation_mm) else 0.0
    if spread_mm > NOT_A_CIRCLE_FRACTION * profile.radius_mm:
        # the readings below are first order in deviation / radius: meaningless here
        share = 100.0 * spread_mm / profile.radius_mm
        return [Diagnosis(
            kind="not_a_circle", size=share, unit="%",
            evidence=(f"the points deviate from their least-squares circle by {spread_mm:.3f} mm "
                      f"peak to valley, {share:.1f} % of its radius {profile.radius_mm:.3f} mm "
                      f"(limit {100 * NOT_A_CIRCLE_FRACTION:g} %): not a measured circle, so no "
                      "machine diagnosis"),
            details={"peak_to_valley_mm": spread_mm, "radius_mm": float(profile.radius_mm)})]
    h = measured_harmonics(profile.angle_rad, profile.deviation_mm, max_upr=50)
    sigma_a = h.residual_rms_um * np.sqrt(2.0 / max(h.n_points, 1))
    out = _two_lobe(h, profile.radius_mm, direction, feed_mm_min,
                    max(threshold_um, 4.0 * sigma_a))
    out += _reversals(profile, threshold_um, direction)
    if center_offset_xy_um is not None:
        off = np.asarray(center_offset_xy_um, dtype=float).reshape(2)
        size = float(np.hypot(*off))
        if size > threshold_um:
            out.append(Diagnosis(
                kind="centre_offset", size=size, unit="µm",
                evidence=(f"least-squares centre is {size:.2f} µm from the nominal centre "
                          f"(dx {off[0]:+.2f} µm, dy {off[1]:+.2f} µm)"),
                details={"dx_um": float(off[0]), "dy_um": float(off[1])}))
    return out


def diagnose_pair(ccw: RadialProfile, cw: RadialProfile, *, threshold_um: float = 0.5
                  ) -> list[Diagnosis]:
    """Separate servo mismatch from squareness with a CCW and a CW run of the same circle.

    The 2-lobe of a servo mismatch changes diagonal with the direction; squareness keeps
    it. Returns one finding (``servo_mismatch`` or ``squareness``), or none when
    neither run shows a diagonal ellipse.
    """
    h1 = measured_harmonics(ccw.angle_rad, ccw.deviation_mm)
    h2 = measured_harmonics(cw.angle_rad, cw.deviation_mm)
    ax1, ax2 = ellipse_axis_deg(h1), ellipse_axis_deg(h2)
    a1, a2 = h1.amplitude(2), h2.amplitude(2)
    if min(a1, a2) < threshold_um:
        return []
    # decompose the two 2-lobe vectors into a direction-independent part (squareness)
    # and a part that changes sign with the direction (servo mismatch)
    z1 = a1 * np.exp(1j * np.radians(h1.phase(2)))
    z2 = a2 * np.exp(1j * np.radians(h2.phase(2)))
    common, flipping = (z1 + z2) / 2, (z1 - z2) / 2
    text = (f"CCW: 2 UPR {a1:.2f} µm at {ax1:.1f} degrees; CW: {a2:.2f} µm at {ax2:.1f} degrees; "
            f"direction-independent part {abs(common):.2f} µm, reversing part "
            f"{abs(flipping):.2f} µm")
    if abs(flipping) >= abs(common):
        return [Diagnosis(kind="servo_mismatch", size=float(abs(flipping)), unit="µm",
                          evidence=text + ": the ellipse follows the direction (servo mismatch)",
                          details={"ccw_axis_deg": ax1, "cw_axis_deg": ax2})]
    return [Diagnosis(kind="squareness", size=float(2 * abs(common) / ccw.radius_mm * 1e3),
                      unit="µm/m",
                      evidence=text + ": the ellipse stays put (squareness)",
                      details={"ccw_axis_deg": ax1, "cw_axis_deg": ax2})]
