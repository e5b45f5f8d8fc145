"""A simulation taken in time chunks, in bounded memory: :func:`simulate_chunks`.

:func:`feeddrive.drive.simulate.simulate` holds the whole run: seven (B, A, K) signals. A
long program (an hour at 1 ms is 3.6 million periods) needs that memory only if every
sample is kept; a caller that evaluates and writes each stretch as it comes needs only
one chunk at a time. :func:`simulate_chunks` takes the reference as an iterable of chunks
and yields one :class:`~feeddrive.drive.simresult.SimulationResult` per chunk, carrying the
loop's state (:class:`feeddrive.drive.loop_state.LoopState`) from one to the next, so that
the chunks' signals, concatenated, equal the one-piece run **bit for bit**, however the
run is cut (tested, with hypothesis over the cut points).

Per chunk, ``t_s`` is the global time; ``metrics`` are those of the chunk's samples
(the peak current and acceleration range of the whole run are the max/min over the
chunks; settling and overshoot need the whole run).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from feeddrive.drive.plant import DriveArrays
from feeddrive.drive.simresult import Nonlinearities, SimulationResult
from feeddrive.drive.simulate import _bound_m, _per_step, _records, _Setup, _shape_reference
from feeddrive.errors import InputError

__all__ = ["simulate_chunks"]


def simulate_chunks(drives: DriveArrays, chunks: Iterable[tuple[ArrayLike, ArrayLike]], *,
                    ts_s: float, span_mm: ArrayLike | None = None,
                    nonlinear: Nonlinearities | None = None, ideal: bool = False,
                    substeps: int = 4, delay_samples: int = 0, settle_band_um: float = 10.0,
                    engine: str = "auto", periods: int | None = None
                    ) -> Iterator[SimulationResult]:
    """Simulate B sets x A axes over a reference given in time chunks.

    Parameters
    ----------
    drives : DriveArrays
        As for :func:`~feeddrive.drive.simulate.simulate`.
    chunks : iterable of (reference_mm, velocity_mm_s)
        Consecutive stretches of the reference [mm] and its velocity [mm/s], each of
        shape (K_i,) for one axis, (A, K_i) or (B, A, K_i); any lengths >= 1. The
        velocity is required (a gradient of each chunk would differ at the cuts).
    span_mm : array-like, broadcastable to (B, A), optional
        The whole reference's span (max - min) [mm], for the divergence bound
        ``max(1 m, 10 x span)`` of the one-piece run; default: the span of the chunks so
        far (the same bound once the extremes have been reached).
    nonlinear, ideal, substeps, delay_samples, settle_band_um, engine
        As for :func:`~feeddrive.drive.simulate.simulate`; a divergence always raises.
    periods : int, optional
        All chunks' periods together, when known: a short run then takes the Python engine
        (:data:`~feeddrive.drive.simulate.SCALAR_WORK`) and skips numba's start-up.

    Yields
    ------
    SimulationResult
        One per chunk, in order.

    Raises
    ------
    InputError
        Bad shapes or options, a chunk whose number of sets differs from the first's.
    ComputationError
        A run diverged, or a linear loop is unstable.

    Example
    -------
    >>> import math
    >>> d = DriveArrays.from_constants(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18,
    ...     kt_nm_per_a=0.6, ke_v_s_per_rad=0.2, j_kgm2=0.26e-2, kg_m_per_rad=0.01/2/math.pi,
    ...     imax_a=132, blu_m=4e-6, dac_bits=16, umax_v=10, kp_v_per_m=833.3)
    >>> t = np.arange(3000) * 1e-3
    >>> parts = [(100 * t[i:i + 1000], np.full(1000, 100.0)) for i in (0, 1000, 2000)]
    >>> [r.t_s[0] for r in simulate_chunks(d, parts, ts_s=1e-3, span_mm=300)]
    [0.0, 1.0, 2.0]
    """
    setup = _Setup(drives, ts_s=ts_s, nonlinear=nonlinear, ideal=ideal, substeps=substeps,
                   delay_samples=delay_samples, on_diverge="raise", engine=engine,
                   periods=periods)
    return _generate(setup, iter(chunks), span_mm, settle_band_um)


def _shaped(setup: _Setup, pair: Any) -> tuple[np.ndarray, np.ndarray]:
    try:
        ref_in, vel_in = pair
    except (TypeError, ValueError):
        raise InputError("chunks: expected (reference_mm, velocity_mm_s) pairs") from None
    r = _shape_reference("reference_mm", ref_in, setup.nb, setup.na, min_samples=1)
    v = _shape_reference("velocity_mm_s", vel_in, setup.nb, setup.na, min_samples=1)
    if v.shape != r.shape:
        raise InputError(f"velocity_mm_s: expected the shape of reference_mm {r.shape}, "
                         f"got {v.shape}")
    return r, v


def _generate(setup: _Setup, it: Iterator, span_mm: ArrayLike | None,
              settle_band_um: float) -> Iterator[SimulationResult]:
    nxt = next(it, None)
    if nxt is None:
        raise InputError("chunks: expected at least one chunk")
    nxt = _shaped(setup, nxt)
    state = None
    lo = hi = None
    bound = None
    if span_mm is not None:
        span = np.broadcast_to(np.asarray(span_mm, dtype=float), (setup.nb, setup.na))
        if not np.all(np.isfinite(span)) or np.any(span < 0):
            raise InputError(f"span_mm: expected finite values >= 0, got {span_mm!r}")
        bound = _bound_m(span)
    while nxt is not None:
        ref, vel = nxt
        following = next(it, None)
        nxt = None if following is None else _shaped(setup, following)
        r3, v3 = _per_step(ref), _per_step(vel)
        if state is None:
            state = setup.state(r3)
        if span_mm is None:
            c_lo, c_hi = np.min(ref, axis=-1), np.max(ref, axis=-1)
            lo = c_lo if lo is None else np.minimum(lo, c_lo)
            hi = c_hi if hi is None else np.maximum(hi, c_hi)
            bound = _bound_m(np.broadcast_to(hi - lo, (setup.nb, setup.na)))
        k_off = state.k_done
        rec = _records(ref.shape[-1], setup.n)
        chunk = setup.run(state, r3, v3, bound, nxt is None, rec)
        yield setup.result(rec=rec, ref=ref, vel=vel, state=state, extremes=chunk,
                           k_off=k_off, settle_band_um=settle_band_um)
