"""Linear transfer-function model of one feed drive (thesis 3.16, fig. 3.3) with python-control.

Blocks (SI)::

    speed loop      S(s) = K1 / (1 + tau s)                 [rad/s per V]   (3.16)
    transmission    Kg / s                                  [m per rad/s]   (3.18)
    controller      C(s) = kp + kd s                        [V per m]       (3.23)
    feed-forward    kff s (on the reference position)       [V per m]
    CNC period      e^(-Td s) ~ Pade(Td, order)             (optional)

    open loop       L(s) = C(s) S(s) Kg / s * delay(s)
    closed loop     T(s) = (C(s) + kff s) S(s) Kg / s * delay(s) / (1 + L(s))

``inertia="total"`` (the default, :mod:`feeddrive.machine.inertia_rule`) puts the axis's
total inertia Jt (3.35) into tau_m, which is what the load really sees (tau = 6.1 ms on the
thesis's X axis); ``inertia="motor"`` uses the thesis's tau = 3.0 ms (the motor's own J in
tau_m, 3.10), the thesis's assumption.

:func:`analyze_axis` returns a :class:`LoopAnalysis` with the closed-loop poles, the
damping and natural frequency of the dominant pair, gain and phase margins, -3 dB
bandwidth, step-response figures and the data the plots need
(:mod:`feeddrive.plot.model`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.drive.loop_analysis import LoopAnalysis
from feeddrive.errors import ComputationError, InputError
from feeddrive.machine import derived, moments, units
from feeddrive.machine.inertia_rule import DEFAULT_INERTIA, check_inertia
from feeddrive.machine.inertia_rule import INERTIAS as INERTIA_CHOICES
from feeddrive.machine.params import Machine

__all__ = [
    "INERTIA_CHOICES", "DriveModel", "LoopAnalysis", "drive_model", "speed_loop",
    "open_loop", "closed_loop", "delay_tf", "analyze", "analyze_axis",
]


@dataclass(frozen=True, kw_only=True)
class DriveModel:
    """Scalar parameters of the linear model of one axis (SI)."""

    axis: str
    k1_rad_per_v_s: float
    tau_s: float
    kg_m_per_rad: float
    gains: units.LoopGains
    delay_s: float = 0.0
    pade_order: int = 3
    inertia: str = DEFAULT_INERTIA
    #: sampling period of the digital position loop [s]; 0: the continuous approximation
    ts_s: float = 0.0
    #: computation delay of the controller in whole periods (the simulator's L)
    delay_periods: int = 0

    def __post_init__(self) -> None:
        for name in ("k1_rad_per_v_s", "tau_s", "kg_m_per_rad"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"{name}: expected a positive number, got {v!r}")
        if not (math.isfinite(self.delay_s) and self.delay_s >= 0):
            raise InputError(f"delay_s: expected a number >= 0, got {self.delay_s!r}")
        if not (math.isfinite(self.ts_s) and self.ts_s >= 0):
            raise InputError(f"ts_s: expected a period >= 0, got {self.ts_s!r}")
        if not (isinstance(self.delay_periods, int) and 0 <= self.delay_periods <= 100):
            raise InputError(f"delay_periods: expected an integer 0..100, "
                             f"got {self.delay_periods!r}")
        if not (isinstance(self.pade_order, int) and 1 <= self.pade_order <= 10):
            raise InputError(f"pade_order: expected an integer from 1 to 10, "
                             f"got {self.pade_order!r}")
        check_inertia(self.inertia)

    @property
    def kv_per_s(self) -> float:
        """Loop gain Kv = kp K1 Kg [1/s]."""
        return self.gains.kp_v_per_m * self.k1_rad_per_v_s * self.kg_m_per_rad

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"axis": self.axis, "k1_rad_per_v_s": self.k1_rad_per_v_s, "tau_s": self.tau_s,
                "kg_m_per_rad": self.kg_m_per_rad, **self.gains.to_dict(),
                "kv_per_s": self.kv_per_s, "delay_s": self.delay_s,
                "pade_order": self.pade_order, "inertia": self.inertia, "ts_s": self.ts_s,
                "delay_periods": self.delay_periods}


def drive_model(machine: Machine, axis: str, *, kp: float | None = None,
                kd: float | None = None, kff: float | None = None, delay: bool = False,
                pade_order: int = 3, inertia: str = DEFAULT_INERTIA, sampled: bool = False,
                delay_periods: int = 0) -> DriveModel:
    """Build the :class:`DriveModel` of ``axis`` (panel kp/kd/kff override the preset).

    ``sampled=True``: the digital loop as the simulator runs it (the CNC law every Ts on the
    sampled position, a zero-order hold, ``delay_periods`` of computation delay);
    otherwise the continuous approximation, where ``delay=True`` adds a pure delay of one
    CNC period Ts (Pade approximation).
    """
    check_inertia(inertia)
    ax = machine.axis(axis)
    j = None if inertia == "motor" else moments.inertia(ax).total_kgm2
    return DriveModel(
        axis=ax.name,
        k1_rad_per_v_s=derived.k1_rad_per_v_s(ax.motor, ax.speed_loop, machine.dac),
        tau_s=derived.tau_s(ax.motor, ax.speed_loop, machine.dac, j_kgm2=j),
        kg_m_per_rad=derived.kg_m_per_rad(ax.transmission),
        gains=derived.loop_gains(machine, axis, kp=kp, kd=kd, kff=kff),
        delay_s=machine.cnc.ts_s if delay and not sampled else 0.0, pade_order=pade_order,
        inertia=inertia, ts_s=machine.cnc.ts_s if sampled else 0.0,
        delay_periods=delay_periods if sampled else 0,
    )


def speed_loop(model: DriveModel):  # noqa: ANN201 - control.TransferFunction
    """Speed loop K1 / (1 + tau s) [rad/s per V] (3.16)."""
    import control

    return control.tf([model.k1_rad_per_v_s], [model.tau_s, 1.0])


def delay_tf(model: DriveModel):  # noqa: ANN201
    """Pade approximation of e^(-delay s) (1 if no delay)."""
    import control

    if model.delay_s == 0:
        return control.tf([1.0], [1.0])
    num, den = control.pade(model.delay_s, model.pade_order)
    return control.tf(num, den)


def _plant(model: DriveModel):  # noqa: ANN202
    import control

    return speed_loop(model) * control.tf([model.kg_m_per_rad], [1.0, 0.0]) * delay_tf(model)


def open_loop(model: DriveModel):  # noqa: ANN201
    """Open position loop L(s) = (kp + kd s) K1 Kg / (s (1 + tau s)) * delay [m/m]."""
    import control

    g = model.gains
    return control.tf([g.kd_v_per_m_s, g.kp_v_per_m], [1.0]) * _plant(model)


def closed_loop(model: DriveModel):  # noqa: ANN201
    """Closed position loop from reference to table position, with feed-forward [m/m]."""
    import control

    g = model.gains
    plant = _plant(model)
    forward = control.tf([g.kd_v_per_m_s + g.kff_v_per_m_s, g.kp_v_per_m], [1.0]) * plant
    loop = open_loop(model)
    return control.minreal(forward / (1 + loop), verbose=False)


def discrete_plant(model: DriveModel):  # noqa: ANN201 - control.TransferFunction (dt = Ts)
    """The analog part K1 Kg / (s (1 + tau s)) behind a zero-order hold, sampled at Ts, with
    the controller's delay of ``delay_periods`` periods [m per V]."""
    import control

    plant = speed_loop(model) * control.tf([model.kg_m_per_rad], [1.0, 0.0])
    gz = control.sample_system(plant, model.ts_s, method="zoh")
    if model.delay_periods:
        gz = gz * control.tf([1.0], [1.0] + [0.0] * model.delay_periods, model.ts_s)
    return gz


def _controller_z(model: DriveModel):  # noqa: ANN202
    """u_k = kp e_k + (kd/Ts) (e_k - e_{k-1}): kp + kd/Ts (1 - z^-1)."""
    import control

    g = model.gains
    kd_ts = g.kd_v_per_m_s / model.ts_s
    return control.tf([g.kp_v_per_m + kd_ts, -kd_ts], [1.0, 0.0], model.ts_s)


def discrete_open_loop(model: DriveModel):  # noqa: ANN201
    """Open loop of the sampled position loop, as the simulator runs it [m/m]."""
    return _controller_z(model) * discrete_plant(model)


def discrete_closed_loop(model: DriveModel):  # noqa: ANN201
    """Reference -> position of the sampled loop; feed-forward on the backward difference of
    the reference, kff (r_k - r_{k-1}) / Ts [m/m]."""
    import control

    g = model.gains
    ts = model.ts_s
    kff = control.tf([g.kff_v_per_m_s / ts, -g.kff_v_per_m_s / ts], [1.0, 0.0], ts)
    gz = discrete_plant(model)
    loop = _controller_z(model) * gz
    return control.minreal((_controller_z(model) + kff) * gz / (1 + loop), verbose=False)


def _smallest(margins: Any, freqs: Any) -> tuple[float, float]:
    """The smallest margin of all crossovers and its frequency (inf, nan if none)."""
    m = np.atleast_1d(np.asarray(margins, dtype=float))
    w = np.atleast_1d(np.asarray(freqs, dtype=float))
    if m.size == 0:
        return math.inf, math.nan
    k = int(np.argmin(m))
    return float(m[k]), float(w[k])


def _dominant(poles: NDArray[np.complex128]) -> tuple[float, float]:
    """Damping and natural frequency of the slowest pole (pair)."""
    if poles.size == 0:
        return math.nan, math.nan
    p = poles[np.argmin(np.abs(poles.real))]
    wn = float(abs(p))
    return (float(-p.real / wn) if wn > 0 else math.nan), wn


def _margins(loop: Any) -> tuple[float, float, float, float, float]:
    """Gain margin, its dB, phase crossover, phase margin and gain crossover of ``loop``."""
    import control

    try:
        gms, pms, _sms, wpcs, wgcs, _wms = control.stability_margins(loop, returnall=True)
    except Exception as exc:  # noqa: BLE001 - python-control raises several kinds
        raise ComputationError(f"stability margins failed: {exc}") from exc
    gm, wpc = _smallest(gms, wpcs)
    pm, wgc = _smallest(pms, wgcs)
    gm_db = 20 * math.log10(gm) if math.isfinite(gm) and gm > 0 else math.inf
    return gm, gm_db, wpc, pm, wgc


def _responses(loop: Any, cl: Any, omega: NDArray[np.float64]) -> tuple[NDArray, NDArray,
                                                                          NDArray]:
    """Open-loop magnitude and unwrapped phase [deg], closed-loop magnitude at ``omega``."""
    import control

    resp = control.frequency_response(loop, omega)
    mag = np.asarray(resp.magnitude, dtype=float).ravel()
    phase = np.degrees(np.unwrap(np.asarray(resp.phase, dtype=float).ravel()))
    cl_mag = np.asarray(control.frequency_response(cl, omega).magnitude, dtype=float).ravel()
    return mag, phase, cl_mag


def analyze(model: DriveModel) -> LoopAnalysis:
    """Analyse the position loop of ``model`` with python-control.

    Returns
    -------
    LoopAnalysis

    Raises
    ------
    ComputationError
        If python-control cannot compute the margins (a degenerate loop).

    Examples
    --------
    >>> from feeddrive.machine.params import load_machine
    >>> a = analyze(drive_model(load_machine("mazak-stx48"), "x", kp=20480))
    >>> round(a.damping_ratio, 2)
    0.5
    """
    try:
        return _analyze_sampled(model) if model.ts_s > 0 else _analyze_continuous(model)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        if isinstance(exc, ComputationError | InputError):
            raise
        raise ComputationError(
            f"the loop cannot be analysed numerically (Kv = {model.kv_per_s:.4g} 1/s, speed "
            f"loop tau = {model.tau_s:.4g} s, Ts = {model.ts_s:g} s): {exc}; check the gains "
            "and the motor and mechanics values for magnitudes no drive has") from None


def _analyze_continuous(model: DriveModel) -> LoopAnalysis:
    import control

    loop = open_loop(model)
    cl = closed_loop(model)
    poles = np.sort_complex(np.asarray(cl.poles(), dtype=complex))
    stable = bool(np.all(poles.real < 0))
    zeta, wn = _dominant(poles)
    gm, gm_db, wpc, pm, wgc = _margins(loop)

    scale = max(wn if math.isfinite(wn) else 1.0, 1.0)
    omega = np.logspace(math.log10(scale) - 3, math.log10(scale) + 2.5, 600)
    mag, phase, cl_mag = _responses(loop, cl, omega)

    if stable:
        try:
            bw = float(control.bandwidth(cl))
        except ValueError:  # its root search found no -3 dB point (an absurdly slow loop)
            bw = math.nan
        sigma = float(np.min(np.abs(poles.real)))
        t = np.linspace(0.0, min(12.0 / sigma, 10.0), 3000)
        step = control.step_response(cl, t)
        y = np.asarray(step.outputs, dtype=float).ravel()
        try:
            info = control.step_info(cl, timepts=t)
            overshoot, rise, settle = (float(info["Overshoot"]), float(info["RiseTime"]),
                                       float(info["SettlingTime"]))
        except IndexError:  # no rise within the 10 s shown (an absurdly slow loop)
            overshoot = rise = settle = math.nan
    else:
        bw = overshoot = rise = settle = math.nan
        t = np.linspace(0.0, 0.1, 200)
        y = np.full_like(t, np.nan)
    return _result(model, poles, stable, zeta, wn, (gm, gm_db, wpc, pm, wgc), bw,
                   (overshoot, rise, settle), (omega, mag, phase, cl_mag), (t, y))


def _result(model: DriveModel, poles: Any, stable: bool, zeta: float, wn: float,
            margins: tuple, bw: float, step_info: tuple, responses: tuple, step: tuple,
            **sampled: Any) -> LoopAnalysis:
    """The :class:`LoopAnalysis` of both analyses (``sampled``: its z poles, the continuous
    approximation)."""
    gm, gm_db, wpc, pm, wgc = margins
    (overshoot, rise, settle), (omega, mag, phase, cl_mag) = step_info, responses
    return LoopAnalysis(
        model=model, poles=poles, stable=stable, damping_ratio=zeta,
        natural_frequency_rad_s=wn,
        loop_damping_ratio=derived.damping_ratio(model.kv_per_s, model.tau_s,
                                                 td_s=model.gains.td_s),
        gain_margin=gm, gain_margin_db=gm_db,
        phase_margin_deg=float(pm), gain_crossover_rad_s=float(wgc),
        phase_crossover_rad_s=float(wpc), bandwidth_rad_s=bw, overshoot_percent=overshoot,
        rise_time_s=rise, settling_time_s=settle, omega_rad_s=omega, open_loop_mag=mag,
        open_loop_phase_deg=phase, closed_loop_mag=cl_mag, step_t_s=step[0],
        step_y=step[1], **sampled)


def _analyze_sampled(model: DriveModel) -> LoopAnalysis:
    """:func:`analyze` of the sampled loop: z-domain poles, margins on the unit circle, the
    step at the sampling instants; the continuous approximation attached for comparison."""
    import warnings

    # L(z) has its pole at z = 1 (the frequency response divides by zero at DC), and
    # python-control notes its switch to the frequency-response method for margins
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        warnings.filterwarnings("ignore", message="stability_margins: Falling back")
        return _sampled_figures(model)


def _sampled_figures(model: DriveModel) -> LoopAnalysis:
    import dataclasses

    import control

    ts = model.ts_s
    loop = discrete_open_loop(model)
    cl = discrete_closed_loop(model)
    zp = np.asarray(cl.poles(), dtype=complex)
    # stability from the characteristic polynomial 1 + L(z) itself: minreal moves a pole at
    # z = 1 - 1e-14 (Kp 1e-9) by its tolerance, to either side
    char = np.asarray(control.feedback(loop, 1).poles(), dtype=complex)
    stable = bool(np.all(np.abs(char) < 1.0))
    with np.errstate(divide="ignore"):
        sp = np.sort_complex(np.log(zp.astype(complex)) / ts)
    zp = zp[np.argsort(np.abs(zp))[::-1]]
    zeta, wn = _dominant(sp[np.isfinite(sp)])
    gm, gm_db, wpc, pm, wgc = _margins(loop)
    nyquist = math.pi / ts
    scale = max(wn if math.isfinite(wn) else 1.0, 1.0)
    omega = np.logspace(math.log10(scale) - 3, math.log10(nyquist * 0.999), 600)
    mag, phase, cl_mag = _responses(loop, cl, omega)
    if stable:
        slowest = float(np.max(np.abs(zp)))
        n = int(min(max(12.0 / max(-math.log(slowest), 1e-9), 50), 20000))
        t = np.arange(n) * ts
        y = np.asarray(control.step_response(cl, t).outputs, dtype=float).ravel()
        info = control.step_info(y, timepts=t)
        overshoot, rise, settle = (float(info["Overshoot"]), float(info["RiseTime"]),
                                   float(info["SettlingTime"]))
        m = cl_mag <= cl_mag[0] / math.sqrt(2)
        bw = float(omega[np.argmax(m)]) if m.any() else math.nan
    else:
        bw = overshoot = rise = settle = math.nan
        t = np.arange(100) * ts
        y = np.full_like(t, np.nan)
    cont = analyze(dataclasses.replace(model, ts_s=0.0, delay_periods=0)).to_dict()
    for key in ("model", "loop", "poles_z", "continuous_approximation"):
        cont.pop(key, None)
    return _result(model, sp, stable, zeta, wn, (gm, gm_db, wpc, pm, wgc), bw,
                   (overshoot, rise, settle), (omega, mag, phase, cl_mag), (t, y),
                   poles_z=zp, continuous=cont)


def analyze_axis(machine: Machine, axis: str, **kwargs: Any) -> LoopAnalysis:
    """:func:`drive_model` then :func:`analyze` (keyword arguments of drive_model)."""
    return analyze(drive_model(machine, axis, **kwargs))
