"""Circle study (thesis sec. 4.6, figs. 4.23-4.31): biaxial circular contouring.

The CNC interpolates a full circle with the reference-word recursion
(:mod:`feeddrive.cnc.interpolate`); the X and Y drives follow it (:func:`feeddrive.drive.simulate.
simulate`); the study reports the radial and contour errors of the actual path, the
following error and the motor current per axis, and the 2-lobe (ellipse) term of the
radial deviation that unequal axis gains produce.

Definitions (JSON keys of ``feeddrive study circle --json``)
--------------------------------------------------------------
``radial_error_um``
    Actual radius ``sqrt(x² + y²)`` (about the programmed centre) minus R, so a radius
    loss is negative; ``max``, ``min``, ``mean`` over the samples after the start
    transient (``settle_s = 10 / min(Kv)``, plus 10 T1 or T1 with an exponential or
    linear acc/dec filter), ``steady_mean`` the same as ``mean``.
``contour_error_um``
    :func:`feeddrive.contour.error.contour_error` (+ left of travel: on a ccw circle a radius
    loss is positive, on a cw circle negative); ``max_abs`` over the same samples.
``following_error_um``
    Reference minus actual position per axis (the CNC's following error), ``x_max`` and
    ``y_max`` of its magnitude over the whole run (start transient included).
``axis_deviation_um``
    Per-axis components of (actual point - nearest programmed point), max magnitude:
    the geometric error seen on each axis (what the thesis's "following error" figures
    of 10/27 µm most likely show; a P loop lags by v/Kv ~ 760 µm here).
``peak_current_a``
    Largest motor current magnitude per axis (``x``, ``y``); ``imax_a`` the limit.
``ellipse``
    Least-squares fit ``dr(th) = c0 + c1 cos th + s1 sin th + c2 cos 2th + s2 sin 2th``
    of the radial error against the polar angle: ``amplitude_um = hypot(c2, s2)`` (the
    half-difference of the ellipse's radii) and ``major_axis_deg`` in [0, 180) the
    direction of the largest radius.
    ``major_axis_deg`` is meaningless when ``amplitude_um`` is ~0 (equal axes).
``kv_per_s``, ``tau_s`` (``x``, ``y``), ``ts_s``
    The loop as simulated.

Closed forms (``closed_form`` in the document)
----------------------------------------------
The linear sampled-data loop per axis: plant ``P(s) = Kg K1 / (s (1 + tau s))``
discretised with a zero-order hold (the DAC holds ``u`` for Ts), control law
``u = kp e + kd (e_k - e_{k-1}) / Ts + kff v_ref`` (3.23). A circle at ``w = v/R`` is a
pair of sinusoids, so at the samples each axis has the gain
``T(w) = (C(z) + kff jw) P(z) / (1 + C(z) P(z))``, ``z = exp(jwTs)`` — exact for the
ideal (linear) simulation. Equal axes: radius loss ``R (1 - |T|)``. Unequal axes: the
ellipse follows from ``T_x`` and ``T_y``; to first order its half-difference of radii
is ``(v/2) |1/Kvx - 1/Kvy|`` on the 45/135 degree diagonals. An acc/dec filter after
interpolation multiplies both gains by its response ``H(z)``
(:func:`feeddrive.cnc.acceldec.filter_response`). Also given: the continuous loop with a dead
time of Ts/2 (the usual approximation of a digital loop; without the filter).

References
----------
Thesis sec. 4.6-4.7; the text's numbers are compared in ``thesis``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.checks import positive
from feeddrive.errors import InputError
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, THESIS_ASSUMPTION, check_inertia

DIRECTIONS = ("ccw", "cw")
THESIS_KP = 2730.7
#: docs/thesis.md: a first-order-lag P loop (Kv 43.67 1/s, tau 3.0 ms: the thesis's assumption,
#: rotor inertia only) loses about 7.2 µm of a 30 mm radius at 2000 mm/min (a closed form for
#: orientation, not a figure of the text)
THESIS_RADIUS_CHANGE_UM = -7.2


@dataclass(frozen=True, kw_only=True)
class CircleSettings:
    """Inputs of the circle study.

    Parameters
    ----------
    radius_mm, feed_mm_min : float
        Circle radius R [mm] and feed F [mm/min] (thesis: 30, 2000).
    kp, kpy : float, optional
        Panel Kp [bit/mm] of X and of Y (``kpy`` default: ``kp``; ``kp`` default: preset).
    kd, kff : float, optional
        Panel Kd and Kff (both axes; default: preset).
    direction : {"ccw", "cw"}
    ideal : bool
        Linear loop (no quantisation, saturation, current limit, friction).
    inertia : {"total", "motor"}
        ``"total"`` (default): Jt (3.35); ``"motor"``: the rotor's J (the thesis's tau = 3.0 ms).
    method : str
        Reference-word method of the interpolator (:data:`feeddrive.cnc.reference_word.METHODS`).
    revolutions : float
        Length of the evaluated run in revolutions (> 0), after the start transient: the
        simulation starts from rest on the circle and runs ``settle_s`` (10 / min Kv, plus
        the acc/dec filter's settling) longer, like a lead-in.
    accdec : {"none", "exponential", "linear"}
        Acc/dec filter after interpolation, per axis (:mod:`feeddrive.cnc.acceldec`).
    t1_s : float
        Its time constant T1 [s] (required with a filter).
    """

    radius_mm: float = 30.0
    feed_mm_min: float = 2000.0
    kp: float | None = None
    kpy: float | None = None
    kd: float | None = None
    kff: float | None = None
    direction: str = "ccw"
    ideal: bool = False
    inertia: str = DEFAULT_INERTIA
    method: str = "exact"
    revolutions: float = 1.0
    accdec: str = "none"
    t1_s: float = 0.0

    def __post_init__(self) -> None:
        from feeddrive.cnc.acceldec import FILTERS

        if self.accdec not in FILTERS:
            raise InputError(
                f"accdec: expected one of {', '.join(FILTERS)}, got {self.accdec!r}")
        if self.accdec != "none" and not (math.isfinite(self.t1_s) and self.t1_s > 0):
            raise InputError(f"t1_s: must be a finite number > 0 with the {self.accdec} "
                             f"filter, got {self.t1_s!r}")
        if self.direction not in DIRECTIONS:
            raise InputError(
                f"direction: expected one of {', '.join(DIRECTIONS)}, got {self.direction!r}")
        check_inertia(self.inertia)
        for name in ("radius_mm", "feed_mm_min", "revolutions"):
            positive(name, getattr(self, name))
        for name in ("kp", "kpy"):
            positive(name, getattr(self, name), optional=True)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe."""
        return {k: getattr(self, k) for k in (
            "radius_mm", "feed_mm_min", "kp", "kpy", "kd", "kff", "direction", "ideal",
            "inertia", "method", "revolutions", "accdec", "t1_s")}


@dataclass(frozen=True, kw_only=True, eq=False)
class CircleStudy:
    """Result of :func:`circle_study` (signals and the summary document)."""

    settings: CircleSettings
    machine: str
    t_s: NDArray[np.float64]
    reference_mm: NDArray[np.float64]  # (K, 2)
    position_mm: NDArray[np.float64]  # (K, 2)
    following_error_um: NDArray[np.float64]  # (K, 2)
    current_a: NDArray[np.float64]  # (K, 2)
    radial_error_um: NDArray[np.float64]  # (K,)
    contour_error_um: NDArray[np.float64]  # (K,)
    settled: NDArray[np.bool_]  # (K,)
    imax_a: float
    summary: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (without the envelope)."""
        return dict(self.summary)

    def predicted(self):  # noqa: ANN201 - metro.io.predicted.PredictedContour
        """The run as a :class:`metro.io.predicted.PredictedContour` (``predicted.csv``).

        The start from rest (before ``settled``) is marked as not cut: like a lead-in it
        is not part of the hole's contour, and its transient (the servo catching up with
        the reference, ~v/Kv) would dominate the roundness of the predicted part.
        """
        from metro.io.predicted import PredictedContour

        return PredictedContour(
            t_s=self.t_s, x_ref_mm=self.reference_mm[:, 0], y_ref_mm=self.reference_mm[:, 1],
            x_mm=self.position_mm[:, 0], y_mm=self.position_mm[:, 1],
            segment=np.zeros(self.t_s.size, dtype=np.int64),
            contour_error_um=self.contour_error_um, cut=self.settled,
        )


# ------------------------------------------------------------------ closed forms
def axis_gain(*, kp_v_per_m: float, kd_v_s_per_m: float, kff_v_s_per_m: float,
              k1_rad_per_v_s: float, tau_s: float, kg_m_per_rad: float, ts_s: float,
              omega_rad_s: float) -> complex:
    """Gain of the linear sampled-data axis loop at the samples for a sinusoid ``w``.

    ``T = (C(z) + kff jw) P(z) / (1 + C(z) P(z))`` with ``P(z)`` the zero-order-hold
    discretisation of ``Kg K1 / (s (1 + tau s))`` and ``C(z) = kp + kd (1 - 1/z)/Ts``.
    """
    # exact ZOH: P(z) = K ((Ts - tau (1 - a)) z + tau (1 - a) - Ts a) / ((z - 1)(z - a))
    h = ts_s / tau_s
    one_a = -math.expm1(-h)       # 1 - a, a = exp(-Ts / tau), without cancellation
    a = 1.0 - one_a
    b1 = tau_s * (math.expm1(-h) + h)          # Ts - tau (1 - a)
    b0 = tau_s * (one_a - h * a)               # tau (1 - a) - Ts a
    z = np.exp(1j * omega_rad_s * ts_s)
    p = kg_m_per_rad * k1_rad_per_v_s * (b1 * z + b0) / ((z - 1.0) * (z - a))
    c = kp_v_per_m + kd_v_s_per_m * (1.0 - 1.0 / z) / ts_s
    return complex((c + kff_v_s_per_m * 1j * omega_rad_s) * p / (1.0 + c * p))


def continuous_gain_with_delay(*, kv_per_s: float, tau_s: float, delay_s: float,
                               omega_rad_s: float) -> complex:
    """``Kv e^{-sd} / (s (1 + tau s) + Kv e^{-sd})`` at ``s = jw`` (P loop, dead time d)."""
    s = 1j * omega_rad_s
    loop = kv_per_s * np.exp(-s * delay_s) / (s * (1.0 + tau_s * s))
    return complex(loop / (1.0 + loop))


def ellipse_fit(theta_rad: NDArray[np.float64],
                dr_um: NDArray[np.float64]) -> dict[str, float]:
    """Least-squares 0-, 1- and 2-lobe fit of the radial deviation ``dr(theta)``.

    Returns ``amplitude_um`` (hypot of the 2-lobe terms), ``major_axis_deg`` in [0, 180)
    (where the 2-lobe term is largest) and ``mean_um`` (the constant term).
    """
    th = np.asarray(theta_rad, dtype=float)
    a = np.column_stack([np.ones_like(th), np.cos(th), np.sin(th), np.cos(2 * th),
                         np.sin(2 * th)])
    coef, *_ = np.linalg.lstsq(a, np.asarray(dr_um, dtype=float), rcond=None)
    amp = float(math.hypot(coef[3], coef[4]))
    axis = float(np.degrees(math.atan2(coef[4], coef[3]) / 2.0) % 180.0)
    return {"major_axis_deg": axis, "amplitude_um": amp, "mean_um": float(coef[0])}


# ------------------------------------------------------------------ the study
def circle_study(machine: Any, settings: CircleSettings | None = None, *,
                 progress: bool = False) -> CircleStudy:
    """Simulate the circle study on ``machine`` (a :mod:`feeddrive.machine.params` preset).

    Parameters
    ----------
    machine : feeddrive.machine.params.Machine
    settings : CircleSettings, optional
    progress : bool
        tqdm progress bar on stderr for the simulation.

    Returns
    -------
    CircleStudy

    Raises
    ------
    InputError
        Bad settings (see :class:`CircleSettings`).
    ComputationError
        The loop diverged.
    """
    from feeddrive.cnc.interpolate import circular_interpolation
    from feeddrive.cnc.path import circle
    from feeddrive.contour.error import contour_error
    from feeddrive.drive.simulate import drives_from_machine, simulate

    st = settings or CircleSettings()
    ts = float(machine.cnc.ts_s)
    r = st.radius_mm
    v = st.feed_mm_min / 60.0
    omega = v / r
    a = v * ts / r
    kpy = st.kpy if st.kpy is not None else st.kp
    kp_map = None if st.kp is None and kpy is None else {
        "x": st.kp if st.kp is not None else machine.axis("x").controller.kp,
        "y": kpy if kpy is not None else machine.axis("y").controller.kp,
    }
    drives = drives_from_machine(machine, axes=("x", "y"), kp=kp_map, kd=st.kd, kff=st.kff,
                                 duty="cutting", inertia=st.inertia)
    kv = drives.kv_per_s[0]
    tau = drives.tau_s[0]
    # the start transient (from rest): 10 time constants of the slower axis, plus the
    # filter's settling; the run is that much longer than the revolutions asked for
    settle_s = 10.0 / float(np.min(kv)) + {"none": 0.0, "exponential": 10.0 * st.t1_s,
                                            "linear": st.t1_s}[st.accdec]
    n_run_in = int(math.ceil(settle_s / ts))
    n_steps = max(int(round(st.revolutions * 2.0 * math.pi / a)), 2) + n_run_in
    ip = circular_interpolation(radius_mm=r, feed_mm_min=st.feed_mm_min, ts_s=ts,
                                method=st.method, direction=st.direction, n_steps=n_steps)
    ref = ip.points_mm
    sense = 1.0 if st.direction == "ccw" else -1.0
    th_ref = np.arctan2(ref[:, 1], ref[:, 0])
    vel = v * sense * np.column_stack([-np.sin(th_ref), np.cos(th_ref)])
    vel[0] = 0.0  # the CNC starts from rest: no feed-forward before the first step
    if st.accdec != "none":
        from feeddrive.cnc.acceldec import filter_after_interpolation

        # the servo gets the filtered reference; the (linear) filter commutes with the
        # derivative, so the feed-forward velocity is filtered the same way
        ref = filter_after_interpolation(ref, kind=st.accdec, time_constant_s=st.t1_s,
                                         ts_s=ts)
        vel = filter_after_interpolation(vel, kind=st.accdec, time_constant_s=st.t1_s,
                                         ts_s=ts)

    res = simulate(drives, ref.T, ts_s=ts, velocity_mm_s=vel.T, ideal=st.ideal,
                   progress=progress)
    pos = res.position_mm[0].T.copy()
    fe = res.following_error_um[0].T.copy()
    cur = res.current_a[0].T.copy()
    t = res.t_s

    settled = np.arange(t.size) >= n_run_in
    if np.count_nonzero(settled) < 16:
        raise InputError(
            f"revolutions: {st.revolutions:g} gives {np.count_nonzero(settled)} samples after "
            "the start transient, fewer than 16; simulate more revolutions")
    rad = (np.sqrt(pos[:, 0] ** 2 + pos[:, 1] ** 2) - r) * 1000.0
    path = circle(radius_mm=r, direction=st.direction)
    ce = contour_error(pos, path)
    ce_um = ce.error_um
    # per-axis deviation: actual minus the nearest point of the programmed circle
    rho = np.sqrt(pos[:, 0] ** 2 + pos[:, 1] ** 2)
    foot = pos * (r / rho)[:, None]
    dev_um = (pos - foot) * 1000.0
    th = np.arctan2(pos[:, 1], pos[:, 0])
    ell = ellipse_fit(th[settled], rad[settled])
    imax = float(drives.imax_a[0, 0])

    consts = {name: getattr(drives, name)[0] for name in (
        "kp_v_per_m", "kd_v_s_per_m", "kff_v_s_per_m", "k1_rad_per_v_s", "tau_s",
        "kg_m_per_rad")}
    gains = [axis_gain(kp_v_per_m=float(consts["kp_v_per_m"][i]),
                       kd_v_s_per_m=float(consts["kd_v_s_per_m"][i]),
                       kff_v_s_per_m=float(consts["kff_v_s_per_m"][i]),
                       k1_rad_per_v_s=float(consts["k1_rad_per_v_s"][i]),
                       tau_s=float(consts["tau_s"][i]),
                       kg_m_per_rad=float(consts["kg_m_per_rad"][i]), ts_s=ts,
                       omega_rad_s=sense * omega) for i in range(2)]
    from feeddrive.cnc.acceldec import filter_response

    h = filter_response(kind=st.accdec, time_constant_s=st.t1_s or 1.0, ts_s=ts,
                        omega_rad_s=sense * omega)
    gains = [g * h for g in gains]
    # predicted steady path: x = R Re(Tx e^{j th}), y = R Im-part with Ty
    th_c = np.linspace(0.0, 2.0 * math.pi, 720, endpoint=False)
    ph = np.exp(1j * sense * th_c)
    xc = r * (gains[0] * ph).real
    yc = r * (gains[1] * ph).imag
    rad_c = (np.sqrt(xc**2 + yc**2) - r) * 1000.0
    ell_c = ellipse_fit(np.arctan2(yc, xc), rad_c)
    delayed = [continuous_gain_with_delay(kv_per_s=float(kv[i]), tau_s=float(tau[i]),
                                          delay_s=ts / 2.0, omega_rad_s=omega)
               for i in range(2)]
    continuous = [continuous_gain_with_delay(kv_per_s=float(kv[i]), tau_s=float(tau[i]),
                                             delay_s=0.0, omega_rad_s=omega) for i in range(2)]
    closed = {
        "radius_loss_um": float(r * (1.0 - 0.5 * (abs(gains[0]) + abs(gains[1]))) * 1000.0),
        "radius_loss_ts2_delay_um": float(
            r * (1.0 - 0.5 * (abs(delayed[0]) + abs(delayed[1]))) * 1000.0),
        "radius_loss_continuous_um": float(
            r * (1.0 - 0.5 * (abs(continuous[0]) + abs(continuous[1]))) * 1000.0),
        "gain_x": abs(gains[0]), "gain_y": abs(gains[1]),
        "ellipse_major_axis_deg": ell_c["major_axis_deg"],
        "ellipse_amplitude_um": ell_c["amplitude_um"],
        "ellipse_first_order_um": float(v / 2.0 * abs(1.0 / kv[0] - 1.0 / kv[1]) * 1000.0),
        "steady_following_error_um": {"x": float(v / kv[0] * 1000.0),
                                      "y": float(v / kv[1] * 1000.0)},
    }
    s = settled
    summary: dict[str, Any] = {
        "machine": machine.name,
        "settings": st.to_dict(),
        "radial_error_um": {"max": float(rad[s].max()), "min": float(rad[s].min()),
                            "mean": float(rad[s].mean()), "steady_mean": float(rad[s].mean())},
        "contour_error_um": {"max_abs": float(np.max(np.abs(ce_um[s]))),
                             "max": float(ce_um[s].max()), "min": float(ce_um[s].min())},
        "following_error_um": {"x_max": float(np.max(np.abs(fe[:, 0]))),
                               "y_max": float(np.max(np.abs(fe[:, 1])))},
        "axis_deviation_um": {"x_max": float(np.max(np.abs(dev_um[s, 0]))),
                              "y_max": float(np.max(np.abs(dev_um[s, 1])))},
        "peak_current_a": {"x": float(np.max(np.abs(cur[:, 0]))),
                           "y": float(np.max(np.abs(cur[:, 1])))},
        "imax_a": imax,
        "ellipse": {"major_axis_deg": ell["major_axis_deg"],
                    "amplitude_um": ell["amplitude_um"]},
        "kv_per_s": {"x": float(kv[0]), "y": float(kv[1])},
        "tau_s": {"x": float(tau[0]), "y": float(tau[1])},
        "ts_s": ts,
        "settle_s": settle_s,
        "n_samples": int(t.size),
        "nonlinear": res.nonlinear.to_dict(),
        "closed_form": closed,
    }
    summary["thesis"] = thesis_comparison(summary, st)
    return CircleStudy(
        settings=st, machine=machine.name, t_s=t, reference_mm=ref, position_mm=pos,
        following_error_um=fe, current_a=cur, radial_error_um=rad, contour_error_um=ce_um,
        settled=settled, imax_a=imax, summary=summary,
    )


def _entry(quantity: str, ours: float, thesis: str, agree: bool | None, note: str) -> dict:
    return {"quantity": quantity, "ours": ours, "thesis": thesis, "agree": agree, "note": note}


def thesis_comparison(doc: dict[str, Any], st: CircleSettings) -> list[dict[str, Any]]:
    """The text's reported figures beside ours (sec. 4.6.4), where the settings match.

    Each verdict compares ours with the figure the entry names (never with one of our own
    closed forms). The text's circle runs the interpolator's reference words without an
    acc/dec filter: with ``accdec`` on, the entries are listed with no verdict
    (``agree: None``), since the filter adds its own radius reduction and lag.
    """
    out: list[dict[str, Any]] = []
    base = (st.radius_mm == 30.0 and st.feed_mm_min == 2000.0
            and (st.kp is None or abs(st.kp - THESIS_KP) < 0.1))
    if not base:
        return out
    kpy = st.kpy if st.kpy is not None else st.kp
    kd = st.kd or 0.0
    kff = st.kff or 0.0
    ce = doc["contour_error_um"]["max_abs"]
    dev = doc["axis_deviation_um"]
    equal = kpy is None or abs(kpy - (st.kp or THESIS_KP)) < 0.1
    filtered = st.accdec != "none"

    def verdict(ok: bool) -> bool | None:
        return None if filtered else bool(ok)

    def note(text: str) -> str:
        if not filtered:
            return text
        return (f"not compared: the {st.accdec} acc/dec filter (T1 = {st.t1_s * 1e3:g} ms) "
                f"is on and the text's circle has none; {text}")

    if equal and kd == 0 and kff == 0:
        out.append(_entry("path deviation max [µm]", ce, "about 10", verdict(7.0 <= ce <= 13.0),
                          note("max |contour error|; agree within +-30 %")))
        out.append(_entry("X deviation max [µm]", dev["x_max"], "10 (following error X)",
                          verdict(7.0 <= dev["x_max"] <= 13.0),
                          note("the text's 'following error' read as the per-axis path "
                               "deviation; the lag v/Kv is "
                               f"{doc['closed_form']['steady_following_error_um']['x']:.0f} µm")))
        out.append(_entry("Y deviation max [µm]", dev["y_max"], "over 27 (following error Y)",
                          verdict(dev["y_max"] > 27.0),
                          note("the axes differ only in their resistance moments (friction)")))
        ours = doc["radial_error_um"]["mean"]
        sampled = doc["closed_form"]["radius_loss_um"]
        out.append(_entry("steady radius change [µm]", ours,
                          f"about {THESIS_RADIUS_CHANGE_UM:g} (docs/thesis.md closed form, "
                          f"continuous loop, no acc/dec, {THESIS_ASSUMPTION})",
                          verdict(abs(ours - THESIS_RADIUS_CHANGE_UM)
                                  <= 0.2 * abs(THESIS_RADIUS_CHANGE_UM)),
                          note(f"agree within 20 % of {THESIS_RADIUS_CHANGE_UM:g} µm; closed "
                               "forms of these settings: the continuous P loop loses "
                               f"{doc['closed_form']['radius_loss_continuous_um']:.3g} µm, "
                               f"the sampled loop (as a dead time Ts/2) {sampled:.3g} µm")))
    if kpy is not None and abs(kpy / (st.kp or THESIS_KP) - 1.5) < 0.01 and kd == 0:
        out.append(_entry("Y deviation max [µm]", dev["y_max"], "below 22 (following error Y)",
                          verdict(dev["y_max"] < 22.0), note("Kpy = 1.5 Kpx")))
        out.append(_entry("path deviation max [µm]", ce, "about 7", verdict(4.9 <= ce <= 9.1),
                          note("Kpy = 1.5 Kpx; agree within +-30 %")))
    if abs(kd - 1.0) < 1e-9:
        peak = max(doc["peak_current_a"].values())
        out.append(_entry("peak motor current [A]", peak, "over 132 (Imax)",
                          verdict(peak >= doc["imax_a"] * (1 - 1e-9)),
                          note("Kd = 1; with the current limit on, the peak is clamped at "
                               "Imax")))
    return out
