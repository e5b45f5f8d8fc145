"""Sampled-data simulation of one or more feed drives, batched over parameter sets.

Public API (other tools — circle/corner studies, G-code programs, tuning — use this):

``simulate(drives, reference_mm, *, ts_s, velocity_mm_s=None, nonlinear=None,
ideal=False, substeps=4, delay_samples=0, settle_band_um=10.0, on_diverge="raise",
progress=False, engine="auto") -> SimulationResult``

- ``drives``: :class:`feeddrive.drive.plant.DriveArrays`, constants of shape (B, A) —
  B parameter sets x A axes. Build it with :func:`drives_from_machine` (from the
  machine dataclasses of :mod:`feeddrive.machine.params`), :meth:`DriveArrays.from_constants`
  (plain numbers), :meth:`DriveArrays.stack` / ``.replace`` (sweeps).
- ``reference_mm``: sampled reference positions [mm] at ``t_k = k * ts_s``, shape
  (K,) for one axis, (A, K) for A axes (e.g. ``np.stack([x_ref, y_ref])``), or
  (B, A, K) for a different reference per set. Any sampled path works (a profile of
  :mod:`feeddrive.cnc.trajectory`, an interpolator's output, a G-code program).
- ``velocity_mm_s``: reference velocity [mm/s] for the velocity feed-forward, same
  shape; ``None``: ``np.gradient`` of the reference.
- ``nonlinear``: :class:`Nonlinearities` (all on by default); ``ideal=True`` switches
  all of them off (the linear sampled-data loop).
- returns :class:`feeddrive.drive.simresult.SimulationResult`: signals of shape (B, A, K)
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
2. control law (eq. 3.23 in SI, see :mod:`feeddrive.machine.units` for the panel units):
   ``u = kp e + kd (e_k - e_{k-1}) / Ts + kff v_ref``, ``e = r - xm``;
3. DAC: ``u = Kc round(u / Kc)`` clipped to the codes ``-2^(n-1) .. 2^(n-1) - 1``
   (``Kc = Umax / 2^(n-1)``), held for one period (zero-order hold), optionally
   ``delay_samples`` periods late (computation delay);
4. analog part over the period, exactly (see :mod:`feeddrive.drive.plant` for the
   discretisation and :mod:`feeddrive.drive.stepper` for the scheme): one exact step per
   period; only periods in which a channel changes mode (current clamp engages or
   releases, the speed goes through zero) are redone with ``substeps`` exact
   sub-steps (every period when ``L > 0``).

Friction with stiction: a shaft at rest stays at rest while the drive torque
``|Kt i|`` does not exceed the friction torque (Coulomb + preload + technological);
a moving shaft feels ``friction sign(w)``; when the speed changes sign within a
sub-step it is set to zero (stuck) and the next sub-step decides whether it breaks
away. Without friction and clamp the result is the exact ZOH response and
``substeps`` is ignored. Recorded current and acceleration are the values just after
each sample instant (with ``L = 0`` the current jumps with the DAC voltage); peak
current and acceleration range cover the whole period.

Engines, three implementations of the same operations, equal bit for bit (tests):

- ``"compiled"`` (the default for ``L = 0``): the loop compiled by numba
  (:mod:`feeddrive.drive.compiled_loop`), time outer and channels inner; one 6 s run at 1 ms
  ~2 ms, a batch of 1000 sets x 2 axes ~1.5 s. The first call after installing compiles
  it (a few seconds, cached on disk);
- ``"scalar"``: the same loop on Python floats with fast paths
  (:mod:`feeddrive.drive.scalar_loop`; ~12 ms a run), the reference the compiled one is
  tested against, and the fallback of ``"auto"`` for up to 4 channels should numba not
  import;
- ``"vector"``: numpy over all channels (:mod:`feeddrive.drive.stepper`); the only one for
  ``L > 0``. Only this one shows a progress bar (``progress=True``); the others are fast.

Timings: ``benchmarks/bench_simulate.py``.

Memory: a batch result holds seven (B, A, K) float arrays (1000 x 2 x 6000: ~0.1 GB
each); the unit conversions are done in place and the metrics need two temporaries.

Example
-------
>>> import numpy as np
>>> from feeddrive.drive.plant import DriveArrays
>>> from feeddrive.drive.simulate import simulate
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

from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simresult import Nonlinearities, SimulationResult, compute_metrics
from feeddrive.drive.stepper import AnalogStepper
from feeddrive.errors import ComputationError, InputError

__all__ = ["simulate", "drives_from_machine", "Nonlinearities", "DriveArrays",
           "SimulationResult"]

log = logging.getLogger(__name__)

_ON_DIVERGE = ("raise", "mark")
_ENGINES = ("auto", "compiled", "vector", "scalar")
_SCALAR_MAX_CHANNELS = 4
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


def _diverged_error(idx: int, na: int, axes: tuple[str, ...], bound_m: float,
                    t_s: float) -> ComputationError:
    bset, bax = divmod(idx, na)
    return ComputationError(
        f"simulation diverged: parameter set {bset}, axis {axes[bax]}: following error above "
        f"{bound_m * 1000:.0f} mm at t = {t_s:.4g} s (the position loop is unstable; lower kp "
        "or kd)")


def _numba_available() -> bool:
    """Whether the compiled engine can run (numba is a dependency; this guards a platform
    it does not support yet, where ``auto`` falls back to the Python engines)."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is installed with the package
        log.warning("numba is not importable: simulations run in the slower Python engines")
        return False
    return True


def simulate(drives: DriveArrays, reference_mm: ArrayLike, *, ts_s: float,
             velocity_mm_s: ArrayLike | None = None, nonlinear: Nonlinearities | None = None,
             ideal: bool = False, substeps: int = 4, delay_samples: int = 0,
             settle_band_um: float = 10.0, on_diverge: str = "raise",
             progress: bool = False, engine: str = "auto") -> SimulationResult:
    """Simulate the sampled-data position loops of B parameter sets x A axes.

    See the module docstring for the model, the shapes and the units. ``engine``:
    ``"compiled"`` (numba, :mod:`feeddrive.drive.compiled_loop`; ``L = 0`` only), ``"scalar"``
    (Python floats channel by channel, :mod:`feeddrive.drive.scalar_loop`; ``L = 0`` only),
    ``"vector"`` (numpy over all channels) or ``"auto"`` (compiled for ``L = 0``, else
    vector). All run the same algorithm.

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
    if engine not in _ENGINES:
        raise InputError(f"engine: expected one of {', '.join(_ENGINES)}, got {engine!r}")
    nl = Nonlinearities.none() if ideal else (nonlinear or Nonlinearities())
    nb, na = drives.ka.shape
    ref = _shape_reference("reference_mm", reference_mm, nb, na)
    k_n = ref.shape[-1]
    if velocity_mm_s is None:
        base = ref[:1] if ref.strides[0] == 0 else ref  # one gradient for a shared reference
        vel = np.broadcast_to(np.gradient(base, ts_s, axis=-1), ref.shape)
    else:
        vel = _shape_reference("velocity_mm_s", velocity_mm_s, nb, na)
        if vel.shape != ref.shape:
            raise InputError(f"velocity_mm_s: expected the shape of reference_mm {ref.shape}, "
                             f"got {vel.shape}")
    n = nb * na

    def per_step(arr: np.ndarray) -> np.ndarray:
        # (B, A, K) mm -> (K, B or 1, A) m, contiguous; a reference shared by all sets
        # stays (K, 1, A) and broadcasts (no B-fold copy of a big batch's reference)
        base = arr[:1] if arr.strides[0] == 0 else arr
        return np.ascontiguousarray(np.moveaxis(base, -1, 0)) / 1000.0

    r3, v3 = per_step(ref), per_step(vel)
    rbs = (nb, na)

    def r_at(k: int) -> np.ndarray:
        return np.broadcast_to(r3[k], rbs).reshape(n)
    stepper = AnalogStepper(drives, ts_s, substeps=int(substeps),
                            current_limit=nl.current_limit, friction=nl.friction)

    def flat(name: str) -> np.ndarray:
        return np.ascontiguousarray(getattr(drives, name).ravel())

    kp, kd, kff = flat("kp_v_per_m"), flat("kd_v_s_per_m"), flat("kff_v_s_per_m")
    blu, kc, umax = flat("blu_m"), flat("kc_v_per_bit"), flat("umax_v")
    code_max = 2.0 ** (flat("dac_bits") - 1)
    code_lo, code_hi = -code_max, code_max - 1.0
    kg = flat("kg_m_per_rad")
    use_kd, use_kff = bool(np.any(kd)), bool(np.any(kff))
    imax_lim = flat("imax_a") * (1.0 - 1e-12)
    kd_ts = kd / ts_s
    span = np.max(ref, axis=-1) - np.min(ref, axis=-1)
    bound = np.maximum(1.0, 10.0 * span.reshape(n) / 1000.0)

    # records (K, N); the state as separate contiguous arrays x [m], w [rad/s], i [A]
    rec_x, rec_w, rec_i, rec_u, rec_a = (np.empty((k_n, n)) for _ in range(5))
    x = r_at(0).copy()
    w = np.zeros(n)
    cur = np.zeros(n)
    peak_i = np.zeros(n)
    i1_max = np.zeros(n)
    limited = np.zeros(n, dtype=bool)
    a_lo = np.full(n, np.inf)
    a_hi = np.full(n, -np.inf)
    stuck = np.full(n, nl.friction)
    diverged = np.zeros(n, dtype=bool)
    diverged_k = np.full(n, k_n, dtype=np.int64)
    pipeline = collections.deque(np.zeros(n) for _ in range(int(delay_samples)))
    e_prev = None

    has_l = bool(np.any(drives.l_h > 0))
    if engine in ("scalar", "compiled") and has_l:
        raise InputError(f"engine: {engine!r} needs l_h = 0 on every axis; use 'vector'")
    if engine == "auto" and not has_l:
        engine = "compiled" if _numba_available() else (
            "scalar" if n <= _SCALAR_MAX_CHANNELS else "vector")
    if engine in ("scalar", "compiled"):
        if engine == "compiled":
            from feeddrive.drive.compiled_loop import run_compiled as run_loop
        else:
            from feeddrive.drive.scalar_loop import run_scalar as run_loop

        gains = {"kp": kp, "kd_ts": kd_ts if use_kd else np.zeros(n),
                 "kff": kff if use_kff else np.zeros(n), "blu": blu, "kc": kc, "umax": umax,
                 "code_max": code_max}
        with np.errstate(over="ignore", invalid="ignore"):    # r3, v3: (K, B or 1, A) m
            out = run_loop(r=r3, v=v3, stepper=stepper, nl=nl, gains=gains, ts_s=ts_s,
                           delay=int(delay_samples), bound=bound, check_every=_CHECK_EVERY,
                           rec={"x": rec_x, "w": rec_w, "i": rec_i, "u": rec_u, "a": rec_a})
        bad_k = out["bad_k"]
        if on_diverge == "raise" and np.any(bad_k < k_n):
            first = int(bad_k.min())
            idx = int(np.flatnonzero(bad_k == first)[0])
            raise _diverged_error(idx, na, drives.axes, bound[idx], first * ts_s)
        peak_i, limited, a_lo, a_hi = out["peak_i"], out["limited"], out["a_lo"], out["a_hi"]
        diverged_k = out["diverged_k"]
        diverged = diverged_k < k_n
        k_n_loop = 0
    else:
        k_n_loop = k_n
    bar = None
    if progress and k_n_loop:
        from tqdm import tqdm

        bar = tqdm(total=k_n, file=sys.stderr, unit="step", leave=False)
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            for k in range(k_n_loop):
                # np.rint is what np.round does for decimals = 0, without its wrapper
                xm = blu * np.rint(x / blu) if nl.encoder_quantisation else x
                e = (r3[k] - xm.reshape(rbs)).reshape(n)
                if e_prev is None:
                    e_prev = e
                u = kp * e
                if use_kd:
                    u += kd_ts * (e - e_prev)
                if use_kff:
                    u += kff * np.broadcast_to(v3[k], rbs).reshape(n)
                e_prev = e
                if nl.dac_quantisation:
                    code = np.rint(u / kc)
                    if nl.dac_saturation:   # = np.clip(code, -code_max, code_max - 1)
                        np.minimum(np.maximum(code, code_lo, out=code), code_hi, out=code)
                    u = code * kc
                elif nl.dac_saturation:
                    u = np.clip(u, -umax, umax)
                if pipeline:
                    pipeline.append(u)
                    u = pipeline.popleft()
                rec_x[k] = x
                rec_w[k] = w
                rec_u[k] = u
                x, w, cur, stuck, i0, a0, i1, a1, extra = stepper.step(x, w, cur, stuck, u)
                rec_i[k] = i0
                rec_a[k] = a0
                abs_i1 = np.abs(i1)
                np.maximum(peak_i, abs_i1, out=peak_i)
                np.maximum(i1_max, abs_i1, out=i1_max)   # any(|i1| >= lim) at the end
                np.minimum(a_lo, a1, out=a_lo)
                np.maximum(a_hi, a1, out=a_hi)
                if extra is not None:
                    idx_e, ipk, alo, ahi, cls = extra
                    peak_i[idx_e] = np.maximum(peak_i[idx_e], ipk)
                    a_lo[idx_e] = np.minimum(a_lo[idx_e], alo)
                    a_hi[idx_e] = np.maximum(a_hi[idx_e], ahi)
                    limited[idx_e] |= cls
                if k % _CHECK_EVERY == _CHECK_EVERY - 1 or k == k_n - 1:
                    bad = ~(np.abs(r_at(k) - x) <= bound) | ~np.isfinite(w)
                    bad &= ~diverged
                    if bad.any():
                        idx = int(np.flatnonzero(bad)[0])
                        if on_diverge == "raise":
                            raise _diverged_error(idx, na, drives.axes, bound[idx], k * ts_s)
                        diverged |= bad
                        diverged_k = np.where(bad, max(0, k - _CHECK_EVERY + 1), diverged_k)
                    if diverged.any():
                        x = np.where(diverged, r_at(k), x)
                        w = np.where(diverged, 0.0, w)
                        cur = np.where(diverged, 0.0, cur)
                if bar is not None and k % 200 == 0:
                    bar.update(min(200, k_n - bar.n))
    finally:
        if bar is not None:
            bar.close()
    if k_n_loop:  # extremes at the starts of the (monotone) periods, reduced once
        # max |i| as max(max i, -min i): no (K, N) temporary
        abs_i = np.maximum(rec_i.max(0), -rec_i.min(0))
        peak_i = np.maximum(peak_i, abs_i)
        a_lo = np.minimum(a_lo, rec_a.min(0))
        a_hi = np.maximum(a_hi, rec_a.max(0))
        if nl.current_limit:
            limited |= (abs_i >= imax_lim) | (i1_max >= imax_lim)

    def shaped(arr: np.ndarray) -> np.ndarray:
        # (K, N) -> (B, A, K) as a view (a copy would double the memory of a big batch)
        return arr.T.reshape(nb, na, k_n)

    ref_mm = ref  # a read-only broadcast view when all sets share the reference
    if diverged.any():  # zero from the detection on, channel by channel (few)
        dead = np.zeros((k_n, n), dtype=bool)
        for c in np.flatnonzero(diverged):
            dead[diverged_k[c]:, c] = True
            for arr in (rec_x, rec_w, rec_i, rec_u, rec_a):
                arr[diverged_k[c]:, c] = 0.0
        ref_mm = np.where(shaped(dead.astype(float)) > 0, 0.0, ref_mm)
    # unit conversions in place (the records are not used afterwards): same values as
    # ``x * 1000`` etc., without one more (K, N) array each
    rec_x *= 1000.0
    x_mm = shaped(rec_x)
    rec_w *= kg[None, :]
    rec_w *= 1000.0
    err_um = np.subtract(ref_mm, x_mm)
    err_um *= 1000.0
    dv = diverged.reshape(nb, na)
    metrics = compute_metrics(
        ts_s=ts_s, reference_mm=ref_mm[:1] if ref_mm.strides[0] == 0 else ref_mm,
        position_mm=x_mm, following_error_um=err_um,
        peak_current_a=peak_i.reshape(nb, na), current_limited=limited.reshape(nb, na),
        accel_min=a_lo.reshape(nb, na), accel_max=a_hi.reshape(nb, na),
        settle_band_um=settle_band_um, diverged=dv)
    return SimulationResult(
        t_s=np.arange(k_n) * ts_s, axes=drives.axes,
        reference_mm=ref_mm, position_mm=x_mm,
        following_error_um=err_um,
        velocity_mm_s=shaped(rec_w),
        reference_velocity_mm_s=vel,
        acceleration_m_s2=shaped(rec_a), current_a=shaped(rec_i), command_v=shaped(rec_u),
        metrics=metrics, diverged=dv,
        diverged_at_s=np.where(dv, diverged_k.reshape(nb, na) * ts_s, np.nan),
        nonlinear=nl, ts_s=ts_s, substeps=stepper.ns, delay_samples=int(delay_samples),
        labels=drives.labels,
    )


def drives_from_machine(machine: Any, *, axes: tuple[str, ...] | list[str] = ("x",),
                        **kwargs: Any) -> DriveArrays:
    """Build :class:`DriveArrays` (one set) from a :mod:`feeddrive.machine.params` machine.

    Implemented in :mod:`feeddrive.drive.drives` (kept apart so this module does
    not depend on the parameter dataclasses).
    """
    from feeddrive.drive.drives import drives_from_machine as _impl

    return _impl(machine, axes=axes, **kwargs)
