"""Sampled-data simulation of one or more feed drives, batched over parameter sets.

Public API (other tools — circle/corner studies, G-code programs, tuning — use this):

``simulate(drives, reference_mm, *, ts_s, velocity_mm_s=None, nonlinear=None,
ideal=False, substeps=4, delay_samples=0, settle_band_um=10.0, on_diverge="raise",
progress=False) -> SimulationResult``

- ``drives``: :class:`feeddrive.plant.DriveArrays`, constants of shape (B, A) —
  B parameter sets x A axes. Build it with :func:`drives_from_machine` (from the
  machine dataclasses of :mod:`feeddrive.params`), :meth:`DriveArrays.from_constants`
  (plain numbers), :meth:`DriveArrays.stack` / ``.replace`` (sweeps).
- ``reference_mm``: sampled reference positions [mm] at ``t_k = k * ts_s``, shape
  (K,) for one axis, (A, K) for A axes (e.g. ``np.stack([x_ref, y_ref])``), or
  (B, A, K) for a different reference per set. Any sampled path works (a profile of
  :mod:`feeddrive.trajectory`, an interpolator's output, a G-code program).
- ``velocity_mm_s``: reference velocity [mm/s] for the velocity feed-forward, same
  shape; ``None``: ``np.gradient`` of the reference.
- ``nonlinear``: :class:`Nonlinearities` (all on by default); ``ideal=True`` switches
  all of them off (the linear sampled-data loop).
- returns :class:`feeddrive.simresult.SimulationResult`: signals of shape (B, A, K)
  (``reference_mm``, ``position_mm``, ``following_error_um``, ``velocity_mm_s``,
  ``acceleration_m_s2``, ``current_a``, ``command_v``), ``metrics``
  (:class:`SimulationMetrics`, arrays (B, A)), ``.signal(name, axis=, set_index=)``,
  ``.to_dict()``, ``.plot()``.
- raises :class:`feeddrive.errors.ComputationError` when a run diverges (following
  error beyond ``max(1 m, 10 x the reference span)`` or non-finite), unless
  ``on_diverge="mark"``: then diverged runs are flagged in ``result.diverged`` and
  their signals are zero from the detection on — never NaN.

The loop (every ``ts_s``, all B x A channels at once as numpy arrays):

1. measure: ``xm = BLU round(x / BLU)`` (encoder quantisation);
2. control law (eq. 3.23 in SI, see :mod:`feeddrive.units` for the panel units):
   ``u = kp e + kd (e_k - e_{k-1}) / Ts + kff v_ref``, ``e = r - xm``;
3. DAC: ``u = Kc round(u / Kc)`` clipped to the codes ``-2^(n-1) .. 2^(n-1) - 1``
   (``Kc = Umax / 2^(n-1)``), held for one period (zero-order hold), optionally
   ``delay_samples`` periods late (computation delay);
4. analog part over ``substeps`` exact sub-steps (see :mod:`feeddrive.plant`).

Friction with stiction: a shaft at rest stays at rest while the drive torque
``|Kt i|`` does not exceed the friction torque (Coulomb + preload + technological);
a moving shaft feels ``friction sign(w)``; when the speed changes sign within a
sub-step it is set to zero (stuck) and the next sub-step decides whether it breaks
away. Sub-steps matter only for friction and the current clamp; without them one
step per period is already exact, so ``substeps`` is then ignored.

Example
-------
>>> import numpy as np
>>> from feeddrive.plant import DriveArrays
>>> from feeddrive.simulate import simulate
>>> d = DriveArrays.from_constants(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18,
...     kt_nm_per_a=0.6, ke_v_s_per_rad=0.2, j_kgm2=53.0884e-4, kg_m_per_rad=0.01/2/np.pi,
...     imax_a=132, blu_m=4e-6, dac_bits=16, umax_v=10, kp_v_per_m=833.3)
>>> t = np.arange(2000) * 1e-3
>>> res = simulate(d, 100.0 * t, ts_s=1e-3, ideal=True)   # 100 mm/s ramp
>>> round(float(res.following_error_um[0, 0, -1]) / (100e3 / float(d.kv_per_s[0, 0])), 6)
1.0
"""

from __future__ import annotations

import collections
import logging
import sys
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from feeddrive.errors import ComputationError, InputError
from feeddrive.plant import DriveArrays, propagators
from feeddrive.simresult import Nonlinearities, SimulationResult, compute_metrics

__all__ = ["simulate", "drives_from_machine", "Nonlinearities", "DriveArrays",
           "SimulationResult"]

log = logging.getLogger(__name__)

_ON_DIVERGE = ("raise", "mark")
_CHECK_EVERY = 16


def _shape_reference(name: str, value: ArrayLike, b: int, a: int) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 1:
        if a != 1:
            raise InputError(f"{name}: a 1-D reference needs one axis, the drives have {a}")
        arr = arr[None, None, :]
    elif arr.ndim == 2:
        arr = arr[None, :, :]
    elif arr.ndim != 3:
        raise InputError(f"{name}: expected shape (K,), (A, K) or (B, A, K), got {arr.shape}")
    if arr.shape[1] != a or arr.shape[0] not in (1, b):
        raise InputError(f"{name}: expected shape (A={a}, K) or (B={b}, A={a}, K), got "
                         f"{arr.shape}")
    if arr.shape[-1] < 2:
        raise InputError(f"{name}: expected at least 2 samples, got {arr.shape[-1]}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: contains non-finite values")
    return np.broadcast_to(arr, (b, a, arr.shape[-1]))


def simulate(drives: DriveArrays, reference_mm: ArrayLike, *, ts_s: float,
             velocity_mm_s: ArrayLike | None = None, nonlinear: Nonlinearities | None = None,
             ideal: bool = False, substeps: int = 4, delay_samples: int = 0,
             settle_band_um: float = 10.0, on_diverge: str = "raise",
             progress: bool = False) -> SimulationResult:
    """Simulate the sampled-data position loops of B parameter sets x A axes.

    See the module docstring for the model, the shapes and the units.

    Raises
    ------
    InputError
        Bad shapes, options or periods.
    ComputationError
        A run diverged (with ``on_diverge="raise"``).
    """
    if not isinstance(drives, DriveArrays):
        raise InputError(f"drives: expected DriveArrays, got {type(drives).__name__}")
    if on_diverge not in _ON_DIVERGE:
        raise InputError(f"on_diverge: expected one of {', '.join(_ON_DIVERGE)}, "
                         f"got {on_diverge!r}")
    ts_s = float(ts_s)
    if not np.isfinite(ts_s) or ts_s <= 0:
        raise InputError(f"ts_s: expected a positive period, got {ts_s!r}")
    if int(substeps) != substeps or substeps < 1:
        raise InputError(f"substeps: expected an integer >= 1, got {substeps!r}")
    if int(delay_samples) != delay_samples or delay_samples < 0:
        raise InputError(f"delay_samples: expected an integer >= 0, got {delay_samples!r}")
    nl = Nonlinearities.none() if ideal else (nonlinear or Nonlinearities())
    nb, na = drives.ka.shape
    ref = _shape_reference("reference_mm", reference_mm, nb, na)
    k_n = ref.shape[-1]
    if velocity_mm_s is None:
        vel = np.gradient(ref, ts_s, axis=-1)
    else:
        vel = _shape_reference("velocity_mm_s", velocity_mm_s, nb, na)
        if vel.shape != ref.shape:
            raise InputError(f"velocity_mm_s: expected the shape of reference_mm {ref.shape}, "
                             f"got {vel.shape}")
    n = nb * na
    r = np.ascontiguousarray(ref.reshape(n, k_n).T) / 1000.0      # (K, N) metres
    v = np.ascontiguousarray(vel.reshape(n, k_n).T) / 1000.0
    nonlin_analog = nl.friction or nl.current_limit
    ns = int(substeps) if nonlin_analog else 1
    prop = propagators(drives, ts_s / ns)

    def flat(name: str) -> np.ndarray:
        return np.ascontiguousarray(getattr(drives, name).ravel())

    kp, kd, kff = flat("kp_v_per_m"), flat("kd_v_s_per_m"), flat("kff_v_s_per_m")
    blu, kc, umax = flat("blu_m"), flat("kc_v_per_bit"), flat("umax_v")
    code_max = 2.0 ** (flat("dac_bits") - 1)
    imax, kt, bv, jt, kg = (flat("imax_a"), flat("kt_nm_per_a"), flat("b_nm_s_per_rad"),
                            flat("j_kgm2"), flat("kg_m_per_rad"))
    tf = flat("friction_nm") if nl.friction else np.zeros(n)
    has_l = prop.has_l
    any_l = bool(has_l.any())
    span = np.max(ref, axis=-1) - np.min(ref, axis=-1)
    bound = np.maximum(1.0, 10.0 * span.reshape(n) / 1000.0)

    # records (K, N); state as separate contiguous arrays x, w, i (struct of arrays:
    # column slices of an (N, 3) array would be strided and cost ~2x per operation)
    rec_x, rec_w, rec_i, rec_u, rec_a = (np.empty((k_n, n)) for _ in range(5))
    x = r[0].copy()
    w = np.zeros(n)
    cur = np.zeros(n)
    peak_i = np.zeros(n)
    limited = np.zeros(n, dtype=bool)
    a_lo = np.full(n, np.inf)
    a_hi = np.full(n, -np.inf)
    stuck = np.full(n, nl.friction)
    diverged = np.zeros(n, dtype=bool)
    diverged_k = np.full(n, k_n, dtype=np.int64)
    pipeline = collections.deque(np.zeros(n) for _ in range(int(delay_samples)))
    e_prev = None
    # propagator entries (N,) per (row, column); columns x, w, i, u0, Ml; x' = x + ...
    fr, cl = prop.free, prop.clamped
    cols = ((0, 1), (0, 2), (0, 3), (0, 4), (1, 1), (1, 2), (1, 3), (1, 4),
            (2, 1), (2, 2), (2, 3), (2, 4))
    coef_free = [np.ascontiguousarray(fr[:, a, b]) for a, b in cols]
    coef_clamp = [np.ascontiguousarray(cl[:, a, b]) for a, b in cols]
    ci_w, ci_u = prop.current[:, 1].copy(), prop.current[:, 3].copy()
    di_w, di_i, di_u = prop.didt[:, 1].copy(), prop.didt[:, 2].copy(), prop.didt[:, 3].copy()
    kg_j = kg / jt
    imax_lim = imax * (1.0 - 1e-12)
    ml = np.zeros(n)

    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=k_n, file=sys.stderr, unit="step", leave=False)
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            for k in range(k_n):
                xm = blu * np.round(x / blu) if nl.encoder_quantisation else x
                e = r[k] - xm
                if e_prev is None:
                    e_prev = e
                u = kp * e + kd * ((e - e_prev) / ts_s) + kff * v[k]
                e_prev = e
                if nl.dac_quantisation:
                    code = np.round(u / kc)
                    if nl.dac_saturation:
                        code = np.clip(code, -code_max, code_max - 1.0)
                    u = code * kc
                elif nl.dac_saturation:
                    u = np.clip(u, -umax, umax)
                if pipeline:
                    pipeline.append(u)
                    u = pipeline.popleft()
                rec_x[k] = x
                rec_w[k] = w
                rec_u[k] = u
                i_u = ci_u * u
                for s in range(ns):
                    u0 = u
                    coef = coef_free
                    i_now = cur if any_l else ci_w * w + i_u
                    if nl.current_limit:
                        if any_l:
                            didt = di_w * w + di_i * cur + di_u * u
                            at_lim = (np.abs(cur) >= imax_lim) & (didt * cur > 0)
                            clamp = np.where(has_l, at_lim, np.abs(i_now) > imax)
                        else:
                            clamp = np.abs(i_now) > imax
                        if clamp.any():
                            ilim = np.sign(i_now) * imax
                            i_now = np.where(clamp, ilim, i_now)
                            u0 = np.where(clamp, ilim, u)
                            limited |= clamp
                            coef = [np.where(clamp, c, f) for c, f in zip(coef_clamp, coef_free,
                                                                        strict=True)]
                    if nl.friction:
                        td = kt * i_now - bv * w
                        hold = stuck & (np.abs(td) <= tf)
                        ml = np.where(hold, td, tf * np.sign(np.where(stuck, td, w)))
                        acc = kg_j * (td - ml)
                    else:
                        acc = kg_j * (kt * i_now - bv * w)
                    if s == 0:
                        rec_i[k] = i_now
                        rec_a[k] = acc
                    if ns > 1:
                        np.maximum(peak_i, np.abs(i_now), out=peak_i)
                        np.minimum(a_lo, acc, out=a_lo)
                        np.maximum(a_hi, acc, out=a_hi)
                    p01, p02, g0, h0, p11, p12, g1, h1, p21, p22, g2, h2 = coef
                    x_new = x + p01 * w + g0 * u0
                    w_new = p11 * w + g1 * u0
                    if any_l:
                        x_new += p02 * cur
                        w_new += p12 * cur
                        cur = p21 * w + p22 * cur + g2 * u0
                    if nl.friction:
                        x_new += h0 * ml
                        w_new += h1 * ml
                        if any_l:
                            cur += h2 * ml
                        stop = hold | (w * w_new < 0)
                        x_new = np.where(hold, x, x_new)
                        w_new = np.where(stop, 0.0, w_new)
                        stuck = stop
                    if nl.current_limit and any_l:
                        np.clip(cur, -imax, imax, out=cur)
                    x, w = x_new, w_new
                if k % _CHECK_EVERY == _CHECK_EVERY - 1 or k == k_n - 1:
                    bad = ~(np.abs(r[k] - x) <= bound) | ~np.isfinite(w)
                    bad &= ~diverged
                    if bad.any():
                        idx = int(np.flatnonzero(bad)[0])
                        if on_diverge == "raise":
                            bset, bax = divmod(idx, na)
                            raise ComputationError(
                                f"simulation diverged: parameter set {bset}, axis "
                                f"{drives.axes[bax]}: following error above "
                                f"{bound[idx] * 1000:.0f} mm at t = {k * ts_s:.4g} s (the "
                                "position loop is unstable; lower kp or kd)")
                        diverged |= bad
                        diverged_k = np.where(bad, max(0, k - _CHECK_EVERY + 1), diverged_k)
                    if diverged.any():
                        x = np.where(diverged, r[k], x)
                        w = np.where(diverged, 0.0, w)
                        cur = np.where(diverged, 0.0, cur)
                if bar is not None and k % 200 == 0:
                    bar.update(min(200, k_n - bar.n))
    finally:
        if bar is not None:
            bar.close()

    if ns == 1:
        peak_i = np.max(np.abs(rec_i), axis=0)
        a_lo, a_hi = np.min(rec_a, axis=0), np.max(rec_a, axis=0)
    kidx = np.arange(k_n)[:, None]
    dead = kidx >= diverged_k[None, :]
    for arr in (rec_x, rec_w, rec_i, rec_u, rec_a):
        arr[dead] = 0.0

    def shaped(arr: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(arr.T).reshape(nb, na, k_n)

    x_mm = shaped(rec_x) * 1000.0
    ref_mm = np.array(ref)
    if diverged.any():
        ref_mm = np.where(shaped(dead.astype(float)) > 0, 0.0, ref_mm)
    dv = diverged.reshape(nb, na)
    metrics = compute_metrics(
        ts_s=ts_s, reference_mm=ref_mm, position_mm=x_mm,
        peak_current_a=peak_i.reshape(nb, na), current_limited=limited.reshape(nb, na),
        accel_min=a_lo.reshape(nb, na), accel_max=a_hi.reshape(nb, na),
        settle_band_um=settle_band_um, diverged=dv)
    return SimulationResult(
        t_s=np.arange(k_n) * ts_s, axes=drives.axes,
        reference_mm=ref_mm, position_mm=x_mm,
        following_error_um=(ref_mm - x_mm) * 1000.0,
        velocity_mm_s=shaped(rec_w * kg[None, :]) * 1000.0,
        reference_velocity_mm_s=np.array(vel),
        acceleration_m_s2=shaped(rec_a), current_a=shaped(rec_i), command_v=shaped(rec_u),
        metrics=metrics, diverged=dv,
        diverged_at_s=np.where(dv, diverged_k.reshape(nb, na) * ts_s, np.nan),
        nonlinear=nl, ts_s=ts_s, substeps=ns, delay_samples=int(delay_samples),
        labels=drives.labels,
    )


def drives_from_machine(machine: Any, *, axes: tuple[str, ...] | list[str] = ("x",),
                        **kwargs: Any) -> DriveArrays:
    """Build :class:`DriveArrays` (one set) from a :mod:`feeddrive.params` machine.

    Implemented in :mod:`feeddrive.machine_drives` (kept apart so this module does
    not depend on the parameter dataclasses).
    """
    from feeddrive.machine_drives import drives_from_machine as _impl

    return _impl(machine, axes=axes, **kwargs)
