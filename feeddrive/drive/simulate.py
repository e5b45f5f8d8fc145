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

import logging
import sys
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from feeddrive.drive.checks import check_gains
from feeddrive.drive.loop_state import LoopState
from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simresult import Nonlinearities, SimulationResult, compute_metrics
from feeddrive.drive.stepper import AnalogStepper
from feeddrive.drive.vector_loop import run_vector
from feeddrive.errors import ComputationError, InputError

__all__ = ["simulate", "drives_from_machine", "Nonlinearities", "DriveArrays",
           "SimulationResult"]

log = logging.getLogger(__name__)

_ON_DIVERGE = ("raise", "mark")
_ENGINES = ("auto", "compiled", "vector", "scalar")
_SCALAR_MAX_CHANNELS = 4
#: a run of at most this many channel-periods takes the Python engine when numba is not
#: loaded yet: it ends before numba would have imported and loaded its cache (about 1 s
#: against about 5 µs a channel-period; benchmarks/bench_startup.py). The engines agree bit
#: for bit, so the choice changes no number.
SCALAR_WORK = 200_000
_PROGRESS_MIN = 4096   # periods per chunk under a progress bar


def _shape_reference(name: str, value: ArrayLike, b: int, a: int, *,
                     min_samples: int = 2) -> np.ndarray:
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
    if arr.shape[-1] < min_samples:
        raise InputError(f"{name}: expected at least {min_samples} samples, got "
                         f"{arr.shape[-1]}")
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


def _numba_loaded() -> bool:
    """Whether numba is imported already (then the compiled engine costs no start-up)."""
    return "numba" in sys.modules


def _numba_available() -> bool:
    """Whether the compiled engine can run (numba is a dependency; this guards a platform
    it does not support yet, where ``auto`` falls back to the Python engines)."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is installed with the package
        log.warning("numba is not importable: simulations run in the slower Python engines")
        return False
    return True


class _Setup:
    """Everything a run derives from the drives and the options (shared by
    :func:`simulate` and :func:`simulate_chunks`): the stepper, the gains as flat arrays
    (N,), the engine, and one chunk's run from a :class:`LoopState`."""

    def __init__(self, drives: DriveArrays, *, ts_s: float, nonlinear: Nonlinearities | None,
                 ideal: bool, substeps: int, delay_samples: int, on_diverge: str,
                 engine: str, periods: int | None = None) -> None:
        if not isinstance(drives, DriveArrays):
            raise InputError(f"drives: expected DriveArrays, got {type(drives).__name__}")
        if on_diverge not in _ON_DIVERGE:
            raise InputError(f"on_diverge: expected one of {', '.join(_ON_DIVERGE)}, "
                             f"got {on_diverge!r}")
        ts_s = float(ts_s)
        if not np.isfinite(ts_s) or ts_s <= 0:
            raise InputError(f"ts_s: expected a positive period, got {ts_s!r}")
        if isinstance(substeps, bool) or int(substeps) != substeps or substeps < 1:
            raise InputError(f"substeps: expected an integer >= 1, got {substeps!r}")
        if int(delay_samples) != delay_samples or delay_samples < 0:
            raise InputError(f"delay_samples: expected an integer >= 0, got {delay_samples!r}")
        if engine not in _ENGINES:
            raise InputError(f"engine: expected one of {', '.join(_ENGINES)}, got {engine!r}")
        self.drives, self.ts_s, self.on_diverge = drives, ts_s, on_diverge
        self.nl = nl = Nonlinearities.none() if ideal else (nonlinear or Nonlinearities())
        self.nb, self.na = drives.ka.shape
        n = self.n = self.nb * self.na
        self.delay = int(delay_samples)
        self.unstable = check_gains(drives, ts_s=ts_s, nonlinear=nl, delay=self.delay,
                                    on_diverge=on_diverge)
        self.stepper = AnalogStepper(drives, ts_s, substeps=int(substeps),
                                     current_limit=nl.current_limit, friction=nl.friction)

        def flat(name: str) -> np.ndarray:
            return np.ascontiguousarray(getattr(drives, name).ravel())

        kd, kff = flat("kd_v_s_per_m"), flat("kff_v_s_per_m")
        self.blu = flat("blu_m")
        self.kg = flat("kg_m_per_rad")
        self.imax_lim = flat("imax_a") * (1.0 - 1e-12)
        self.gains = {"kp": flat("kp_v_per_m"),
                      "kd_ts": kd / ts_s if np.any(kd) else np.zeros(n),
                      "kff": kff if np.any(kff) else np.zeros(n), "blu": self.blu,
                      "kc": flat("kc_v_per_bit"), "umax": flat("umax_v"),
                      "code_max": 2.0 ** (flat("dac_bits") - 1)}
        has_l = bool(np.any(drives.l_h > 0))
        if engine in ("scalar", "compiled") and has_l:
            raise InputError(f"engine: {engine!r} needs l_h = 0 on every axis; use 'vector'")
        if engine == "auto":
            short = (periods is not None and n * periods <= SCALAR_WORK
                     and not _numba_loaded())
            engine = "vector" if has_l else "scalar" if short else (
                "compiled" if _numba_available() else
                "scalar" if n <= _SCALAR_MAX_CHANNELS else "vector")
        self.engine = engine

    def state(self, r3: np.ndarray) -> LoopState:
        """The state at the start of a run whose first reference row is ``r3[0]`` (m)."""
        r0 = np.broadcast_to(r3[0], (self.nb, self.na)).reshape(self.n)
        state = LoopState(r0, blu_m=self.blu, encoder=self.nl.encoder_quantisation,
                          friction=self.nl.friction, delay=self.delay)
        if self.unstable.any():   # on_diverge="mark": diverged from the start
            state.bad_k[self.unstable] = 0
            state.diverged_k[self.unstable] = 0
            state.alive[self.unstable] = False
        return state

    def run(self, state: LoopState, r3: np.ndarray, v3: np.ndarray, bound: np.ndarray,
            last: bool, rec: dict[str, np.ndarray]) -> tuple[np.ndarray, ...]:
        """One chunk (K rows of ``r3``, ``v3``, (K, B or 1, A) m) into ``rec`` (K, N);
        ``state`` updated (its extremes include this chunk's). Returns the chunk's own
        ``peak_i, a_lo, a_hi, limited``. Raises on a divergence with
        ``on_diverge="raise"``."""
        kw = {"r": r3, "v": v3, "stepper": self.stepper, "nl": self.nl, "gains": self.gains,
              "delay": self.delay, "bound": bound, "state": state, "last": last, "rec": rec}
        with np.errstate(over="ignore", invalid="ignore"):
            if self.engine == "compiled":
                from feeddrive.drive.compiled_loop import run_compiled

                out = run_compiled(**kw)
            elif self.engine == "scalar":
                from feeddrive.drive.scalar_loop import run_scalar

                out = run_scalar(**kw)
            else:
                out = run_vector(**kw, imax_lim=self.imax_lim, on_diverge=self.on_diverge)
        state.merge_extremes(out["peak_i"], out["a_lo"], out["a_hi"], out["limited"])
        state.k_done += rec["x"].shape[0]
        if self.on_diverge == "raise" and state.diverged.any():
            first = int(state.bad_k.min())
            idx = int(np.flatnonzero(state.bad_k == first)[0])
            raise _diverged_error(idx, self.na, self.drives.axes, bound[idx],
                                  first * self.ts_s)
        return out["peak_i"], out["a_lo"], out["a_hi"], out["limited"]

    def result(self, *, rec: dict[str, np.ndarray], ref: np.ndarray, vel: np.ndarray,
               state: LoopState, extremes: tuple, k_off: int,
               settle_band_um: float) -> SimulationResult:
        """The result object of records (K, N) whose first period is ``k_off``."""
        nb, na, n = self.nb, self.na, self.n
        rec_x, rec_w, rec_i, rec_u, rec_a = rec["x"], rec["w"], rec["i"], rec["u"], rec["a"]
        k_n = rec_x.shape[0]
        peak_i, a_lo, a_hi, limited = extremes

        def shaped(arr: np.ndarray) -> np.ndarray:
            # (K, N) -> (B, A, K) as a view (a copy would double the memory of a big batch)
            return arr.T.reshape(nb, na, k_n)

        diverged = state.diverged
        diverged_k = np.where(diverged, state.diverged_k - k_off, k_n)
        ref_mm = ref  # a read-only broadcast view when all sets share the reference
        if diverged.any():  # zero from the detection on, channel by channel (few)
            dead = np.zeros((k_n, n), dtype=bool)
            for c in np.flatnonzero(diverged):
                k0 = max(0, int(diverged_k[c]))
                dead[k0:, c] = True
                for arr in (rec_x, rec_w, rec_i, rec_u, rec_a):
                    arr[k0:, c] = 0.0
            ref_mm = np.where(shaped(dead.astype(float)) > 0, 0.0, ref_mm)
        # unit conversions in place (the records are not used afterwards): same values as
        # ``x * 1000`` etc., without one more (K, N) array each
        rec_x *= 1000.0
        x_mm = shaped(rec_x)
        rec_w *= self.kg[None, :]
        rec_w *= 1000.0
        err_um = np.subtract(ref_mm, x_mm)
        err_um *= 1000.0
        dv = diverged.reshape(nb, na)
        metrics = compute_metrics(
            ts_s=self.ts_s, reference_mm=ref_mm[:1] if ref_mm.strides[0] == 0 else ref_mm,
            position_mm=x_mm, following_error_um=err_um,
            peak_current_a=peak_i.reshape(nb, na), current_limited=limited.reshape(nb, na),
            accel_min=a_lo.reshape(nb, na), accel_max=a_hi.reshape(nb, na),
            settle_band_um=settle_band_um, diverged=dv)
        return SimulationResult(
            t_s=(k_off + np.arange(k_n)) * self.ts_s, axes=self.drives.axes,
            reference_mm=ref_mm, position_mm=x_mm,
            following_error_um=err_um,
            velocity_mm_s=shaped(rec_w),
            reference_velocity_mm_s=vel,
            acceleration_m_s2=shaped(rec_a), current_a=shaped(rec_i), command_v=shaped(rec_u),
            metrics=metrics, diverged=dv,
            diverged_at_s=np.where(dv, (diverged_k + k_off).reshape(nb, na) * self.ts_s,
                                   np.nan),
            nonlinear=self.nl, ts_s=self.ts_s, substeps=self.stepper.ns,
            delay_samples=self.delay, labels=self.drives.labels,
        )


def _per_step(arr: np.ndarray) -> np.ndarray:
    """(B, A, K) mm -> (K, B or 1, A) m, contiguous; a reference shared by all sets stays
    (K, 1, A) and broadcasts (no B-fold copy of a big batch's reference)."""
    base = arr[:1] if arr.strides[0] == 0 else arr
    return np.ascontiguousarray(np.moveaxis(base, -1, 0)) / 1000.0


def _records(k_n: int, n: int) -> dict[str, np.ndarray]:
    return {k: np.empty((k_n, n)) for k in ("x", "w", "i", "u", "a")}


def _bound_m(span_mm: np.ndarray) -> np.ndarray:
    """The divergence bound [m] of each channel from its reference span [mm]."""
    return np.maximum(1.0, 10.0 * np.ravel(span_mm) / 1000.0)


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
    vector; scalar for a short run while numba is not loaded, :data:`SCALAR_WORK`). All run
    the same algorithm. ``progress``: a tqdm bar on stderr (the run is
    then taken in about 100 chunks; the result is the same bit for bit).

    Raises
    ------
    InputError
        Bad shapes, options or periods.
    ComputationError
        A run diverged (with ``on_diverge="raise"``), or its linear loop is unstable
        (:func:`check_gains`).
    """
    shape = np.shape(reference_mm)
    setup = _Setup(drives, ts_s=ts_s, nonlinear=nonlinear, ideal=ideal, substeps=substeps,
                   delay_samples=delay_samples, on_diverge=on_diverge, engine=engine,
                   periods=int(shape[-1]) if shape else None)
    nb, na, n = setup.nb, setup.na, setup.n
    ts_s = setup.ts_s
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
    r3, v3 = _per_step(ref), _per_step(vel)
    bound = _bound_m(np.max(ref, axis=-1) - np.min(ref, axis=-1))
    state = setup.state(r3)
    rec = _records(k_n, n)
    step = k_n if not progress else max(_PROGRESS_MIN, -(-k_n // 100))
    bar = None
    if progress and k_n > step:
        from tqdm import tqdm

        bar = tqdm(total=k_n, file=sys.stderr, unit="step", leave=False)
    try:
        for k0 in range(0, k_n, step):
            k1 = min(k0 + step, k_n)
            setup.run(state, r3[k0:k1], v3[k0:k1], bound, k1 == k_n,
                      {k: a[k0:k1] for k, a in rec.items()})
            if bar is not None:
                bar.update(k1 - k0)
    finally:
        if bar is not None:
            bar.close()
    return setup.result(rec=rec, ref=ref, vel=vel, state=state,
                        extremes=(state.peak_i, state.a_lo, state.a_hi, state.limited),
                        k_off=0, settle_band_um=settle_band_um)


def drives_from_machine(machine: Any, *, axes: tuple[str, ...] | list[str] = ("x",),
                        **kwargs: Any) -> DriveArrays:
    """Build :class:`DriveArrays` (one set) from a :mod:`feeddrive.machine.params` machine.

    Implemented in :mod:`feeddrive.drive.drives` (kept apart so this module does
    not depend on the parameter dataclasses).
    """
    from feeddrive.drive.drives import drives_from_machine as _impl

    return _impl(machine, axes=axes, **kwargs)
